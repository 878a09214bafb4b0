//! The figure: the default two-panel Situation A picture (960×360, traced on every core,
//! one sample a pixel and 2×2 where neighbouring pixels see different regions), and the
//! PNG encoding on its own; with the camera rays (and the pixels) per second. And the
//! camera image of a triangle mesh (a UV sphere of about 1,000 and 100,000 triangles,
//! 640×480, no lights), the model read and its hierarchy built outside the timing: the
//! render's growth with the triangle count.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use raysteps::figure::{self, Scene};
use raysteps::problem::Problem;
use raysteps::solve::solve;

fn figure(c: &mut Criterion) {
    let problem = Problem::situation_a();
    let scene = Scene::from_solution(&solve::<f64>(&problem).unwrap());
    let labels = figure::Labels::default();
    let rendered = figure::render(&scene, 960, 360, &labels);
    let mut group = c.benchmark_group("figure");
    group.sample_size(20);
    // Criterion reports the camera rays traced per second beside the time.
    group.throughput(Throughput::Elements(rendered.camera_rays));
    group.bench_function("render_960x360", |b| {
        b.iter(|| figure::render(black_box(&scene), 960, 360, &labels))
    });
    group.throughput(Throughput::Elements(u64::from(
        rendered.width * rendered.height,
    )));
    group.bench_function("png_960x360", |b| b.iter(|| black_box(&rendered).png()));
    group.finish();
}

/// An obj UV sphere of `rings` × `segments` quads (about 2·rings·segments triangles).
fn sphere_obj(rings: usize, segments: usize) -> String {
    let mut text = String::new();
    for i in 0..=rings {
        let theta = std::f64::consts::PI * i as f64 / rings as f64;
        for j in 0..segments {
            let phi = 2.0 * std::f64::consts::PI * j as f64 / segments as f64;
            text += &format!(
                "v {:.6} {:.6} {:.6}\n",
                theta.sin() * phi.cos(),
                theta.cos(),
                theta.sin() * phi.sin()
            );
        }
    }
    for i in 0..rings {
        for j in 0..segments {
            let (a, b) = (i * segments + j + 1, i * segments + (j + 1) % segments + 1);
            let (c, d) = (a + segments, b + segments);
            if i > 0 {
                text += &format!("f {a} {b} {d}\n");
            }
            if i + 1 < rings {
                text += &format!("f {a} {d} {c}\n");
            }
        }
    }
    text
}

fn mesh(c: &mut Criterion) {
    let dir = std::env::temp_dir().join(format!("raysteps-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut group = c.benchmark_group("mesh_camera");
    group.sample_size(10);
    for (name, rings) in [("1k", 23), ("100k", 224)] {
        std::fs::write(dir.join(format!("{name}.obj")), sphere_obj(rings, rings)).unwrap();
        let toml = format!(
            "[[objects]]\nshape = \"mesh\"\nfile = \"{name}.obj\"\nscale = 1.5\n\
             [camera]\nfrom = [0, 1, -5]\nto = [0, 0, 0]\nup = [0, 1, 0]\nfov = 60\nsize = [640, 480]\npixel = [320, 240]\n"
        );
        let file = dir.join(format!("{name}.toml"));
        let input = raysteps::problem::Input::from_toml(&toml, file.to_str().unwrap()).unwrap();
        let options = raysteps::document::Options::new(raysteps::document::Format::Json);
        let image = raysteps::document::CameraImage::of(&input, &options).unwrap();
        group.throughput(Throughput::Elements(640 * 480));
        group.bench_function(format!("render_640x480_{name}"), |b| {
            b.iter(|| {
                black_box(&image).raster(
                    raysteps::figure::image::Aim::BOOK,
                    raysteps::solve::world::Departures::NONE,
                    None,
                )
            })
        });
    }
    group.finish();
    let _ = std::fs::remove_dir_all(&dir);
}

criterion_group!(benches, figure, mesh);
criterion_main!(benches);
