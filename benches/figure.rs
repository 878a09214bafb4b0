//! The figure: the default two-panel Situation A picture (960×360, traced on every core,
//! one sample a pixel and 2×2 where neighbouring pixels see different regions), and the
//! PNG encoding on its own; with the camera rays (and the pixels) per second.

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

criterion_group!(benches, figure);
criterion_main!(benches);
