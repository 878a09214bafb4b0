//! The cost of each shape's worked solution: the built-in example of every shape
//! (sphere: Situation A), solved exactly and in f64.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use raysteps::exact::Exact;
use raysteps::problem::{EXAMPLES, Problem};
use raysteps::solve::solve;

fn shapes(c: &mut Criterion) {
    let mut group = c.benchmark_group("shapes");
    for name in [
        "situation-a",
        "plane",
        "cube",
        "cylinder",
        "cone",
        "triangle",
    ] {
        let text = EXAMPLES.iter().find(|(n, _)| *n == name).unwrap().1;
        let problem = Problem::from_toml(text, name).unwrap();
        group.bench_function(format!("{name}/exact"), |b| {
            b.iter(|| solve::<Exact>(black_box(&problem)).unwrap())
        });
        group.bench_function(format!("{name}/f64"), |b| {
            b.iter(|| solve::<f64>(black_box(&problem)).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, shapes);
criterion_main!(benches);
