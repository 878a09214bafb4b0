//! The cost of a scene: the built-in `scene` (three objects along a given ray), `camera`
//! (three objects seen through a pixel), `lit` (two lights and their shadow rays) and
//! `mirror` (one reflection) solved exactly (and in f64 where there is no light), their
//! Markdown documents, and the camera's whole image (`render --camera`, 11 × 11 rays enlarged to
//! 440 × 440, and a 400 × 400 image of the same scene) on every core.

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
    for name in ["scene", "camera", "lit", "mirror"] {
        let scene = example(name);
        group.bench_function(format!("{name}/exact"), |b| {
            b.iter(|| solve_scene::<Exact>(black_box(&scene)).unwrap())
        });
        // Lights are worked in exact mode only.
        if scene.lights.is_empty() {
            group.bench_function(format!("{name}/f64"), |b| {
                b.iter(|| solve_scene::<f64>(black_box(&scene)).unwrap())
            });
        }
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
    group.finish();
}

criterion_group!(benches, scenes);
criterion_main!(benches);
