//! The cost of a scene: the built-in `scene` (three objects along a given ray), `camera`
//! (three objects seen through a pixel), `lit` (two lights and their shadow rays),
//! `mirror` (one reflection) and `glass` (reflection, refraction, Schlick) solved exactly
//! and in f64, their Markdown documents, and the camera's whole image (`render --camera`,
//! 11 × 11 rays enlarged to 440 × 440, a 400 × 400 image of the same scene, and a lit
//! 300 × 150 image of a glass ball over a mirror floor, depth 4) on every core.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use raysteps::document::{self, Format, Options};
use raysteps::exact::Exact;
use raysteps::problem::{EXAMPLES, Input, Scene, Sight};
use raysteps::solve::scene::solve_scene;

fn example(name: &str) -> Scene {
    let text = EXAMPLES.iter().find(|(n, _)| *n == name).unwrap().1;
    match Input::from_toml(text, name).unwrap() {
        Input::Scene(s) => *s,
        Input::Problem(_) => unreachable!("{name} is a scene"),
    }
}

fn scenes(c: &mut Criterion) {
    let mut group = c.benchmark_group("scenes");
    for name in ["scene", "camera", "lit", "mirror", "glass"] {
        let scene = example(name);
        group.bench_function(format!("{name}/exact"), |b| {
            b.iter(|| solve_scene::<Exact>(black_box(&scene)).unwrap())
        });
        group.bench_function(format!("{name}/f64"), |b| {
            b.iter(|| solve_scene::<f64>(black_box(&scene)).unwrap())
        });
        let input = Input::Scene(Box::new(scene.clone()));
        let options = Options {
            figure: false,
            ..Options::new(Format::Markdown)
        };
        group.bench_function(format!("{name}/markdown"), |b| {
            b.iter(|| document::render_input_text(black_box(&input), &options).unwrap())
        });
    }
    let mut camera = example("camera");
    for (label, size) in [("11x11", [11, 11]), ("400x400", [400, 400])] {
        if let Sight::Camera(c) = &mut camera.sight {
            c.size = size;
            c.pixel = [size[0] / 2, size[1] / 2];
        }
        let s = solve_scene::<f32>(&camera).unwrap();
        let world = raysteps::figure::World::from_scene(&s);
        let steps = s.camera.clone().unwrap();
        let pixel = [size[0] / 2, size[1] / 2];
        group.bench_function(format!("camera-image/{label}"), |b| {
            b.iter(|| raysteps::figure::image::render(black_box(&world), &steps, size, pixel, None))
        });
    }
    let glass = match Input::from_toml(GLASS_CAMERA, "glass-camera.toml").unwrap() {
        Input::Scene(s) => *s,
        Input::Problem(_) => unreachable!("a scene"),
    };
    let Sight::Camera(c) = &glass.sight else {
        unreachable!("a camera")
    };
    let (size, pixel) = (c.size, c.pixel);
    let options = Options::new(Format::Markdown);
    let s = document::scene::solve_f32(&glass, &options).unwrap();
    let world = raysteps::figure::World::from_scene(&s);
    let steps = s.camera.clone().unwrap();
    let lighting = raysteps::figure::image::Lighting::of(&glass).unwrap();
    group.bench_function("camera-image/glass-300x150-lit", |b| {
        b.iter(|| {
            raysteps::figure::image::render(
                black_box(&world),
                &steps,
                size,
                pixel,
                lighting.as_ref(),
            )
        })
    });
    group.finish();
}

/// A glass ball over a mirror floor, a green ball beside it, seen by a 300 × 150 camera.
const GLASS_CAMERA: &str = r#"
[[objects]]
shape = "sphere"
translate = [-0.5, 1, 0.5]
material = { colour = [0.1, 0.1, 0.1], diffuse = 0.1, specular = 1, shininess = 300, reflective = 0.9, transparency = 0.9, refractive_index = 1.5 }
[[objects]]
shape = "sphere"
translate = [1.5, 0.5, -0.5]
scale = 0.5
material = { colour = [0.1, 1, 0.5], diffuse = 0.7, specular = 0.3 }
[[objects]]
shape = "plane"
material = { colour = [1, 0.9, 0.9], specular = 0, reflective = 0.2 }
[[lights]]
position = [-10, 10, -10]
[trace]
depth = 4
[camera]
from = [0, 1.5, -5]
to = [0, 1, 0]
up = [0, 1, 0]
fov = 60
size = [300, 150]
pixel = [150, 75]
"#;

criterion_group!(benches, scenes);
criterion_main!(benches);
