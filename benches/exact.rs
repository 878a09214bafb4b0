//! The cost of exact arithmetic: the whole of Situation A in each mode, the arithmetic on
//! its quantities, and deep nested cases.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use raysteps::document;
use raysteps::exact::Exact;
use raysteps::geometry::linalg::Vec3;
use raysteps::problem::Problem;
use raysteps::solve::{Formulas, Prepared, first_hit, solve, solve_with, trace};

fn situation_a(c: &mut Criterion) {
    let problem = Problem::situation_a();
    let mut group = c.benchmark_group("situation_a");
    group.bench_function("exact", |b| {
        b.iter(|| solve::<Exact>(black_box(&problem)).unwrap())
    });
    group.bench_function("f64", |b| {
        b.iter(|| solve::<f64>(black_box(&problem)).unwrap())
    });
    group.bench_function("f32", |b| {
        b.iter(|| solve::<f32>(black_box(&problem)).unwrap())
    });
    group.bench_function("f64_textbook", |b| {
        b.iter(|| solve_with::<f64>(black_box(&problem), Formulas::Textbook).unwrap())
    });
    group.bench_function("f32_textbook", |b| {
        b.iter(|| solve_with::<f32>(black_box(&problem), Formulas::Textbook).unwrap())
    });
    // The lean solve on a problem converted once (the conversion timed apart): the
    // matrices applied to the ray, the quadratic, both roots, the points, the normals.
    fn lean<S: raysteps::geometry::scalar::Scalar>(
        group: &mut criterion::BenchmarkGroup<criterion::measurement::WallTime>,
        name: &str,
        problem: &Problem,
    ) {
        let prepared = Prepared::<S>::new(&problem.object).unwrap();
        let origin: Vec3<S> = raysteps::solve::vec3(&problem.ray.origin);
        let direction: Vec3<S> = raysteps::solve::vec3(&problem.ray.direction);
        let formulas = Formulas::default_for::<S>();
        group.bench_function(format!("{name}_trace"), |b| {
            b.iter(|| trace(black_box(&prepared), &origin, &direction, formulas).unwrap())
        });
        // The first hit only, as a shadow ray or a camera pixel asks: no step recorded,
        // the hits written into a buffer the caller keeps.
        let mut hits = raysteps::geometry::shape::Hits::new();
        group.bench_function(format!("{name}_first_hit"), |b| {
            b.iter(|| {
                first_hit(
                    black_box(&prepared),
                    &origin,
                    &direction,
                    formulas,
                    &mut hits,
                )
                .unwrap()
            })
        });
        group.bench_function(format!("{name}_prepare"), |b| {
            b.iter(|| Prepared::<S>::new(black_box(&problem.object)).unwrap())
        });
    }
    lean::<f64>(&mut group, "f64", &problem);
    lean::<f32>(&mut group, "f32", &problem);
    lean::<raysteps::interval::Interval<f64>>(&mut group, "interval_f64", &problem);
    lean::<Exact>(&mut group, "exact", &problem);
    let options = document::Options::new(document::Format::Markdown);
    group.bench_function("markdown_document", |b| {
        b.iter(|| document::render_text(black_box(&problem), &options).unwrap())
    });
    group.finish();
}

fn arithmetic(c: &mut Criterion) {
    let x = |t: &str| Exact::parse(t).unwrap();
    let (t, r2, r5) = (x("3 - 2*sqrt(10)/5"), x("sqrt(2)/2"), x("2*sqrt(5)/5"));
    let mut group = c.benchmark_group("arithmetic");
    group.bench_function("add_same_field", |b| {
        b.iter(|| black_box(&t) + black_box(&t))
    });
    group.bench_function("mul_merging_fields", |b| {
        b.iter(|| black_box(&r2) * black_box(&r5))
    });
    group.bench_function("div", |b| b.iter(|| black_box(&t) / black_box(&r5)));
    group.bench_function("sqrt_rational", |b| {
        b.iter(|| black_box(&x("5/2")).sqrt().unwrap())
    });
    group.bench_function("to_decimal_10", |b| b.iter(|| black_box(&t).to_decimal(10)));
    group.bench_function("to_latex", |b| b.iter(|| black_box(&t).to_latex()));
    group.finish();
}

fn nested(c: &mut Criterion) {
    let x = |t: &str| Exact::parse(t).unwrap();
    let deep = x("sqrt(1 + sqrt(2 + sqrt(3 + sqrt(5))))");
    let near = x("sqrt(2 + sqrt(2)) - sqrt(2 + sqrt(2) + 1e-30)");
    let mut group = c.benchmark_group("nested");
    group.bench_function("parse_depth_4", |b| {
        b.iter(|| x(black_box("sqrt(1 + sqrt(2 + sqrt(3 + sqrt(5))))")))
    });
    group.bench_function("square_depth_4", |b| {
        b.iter(|| black_box(&deep) * black_box(&deep))
    });
    group.bench_function("sign_near_cancellation", |b| {
        b.iter(|| black_box(&near).sign())
    });
    group.bench_function("cos_sin_1.5deg", |b| {
        b.iter(|| Exact::cos_sin_deg(black_box(&x("1.5"))).unwrap())
    });
    // A sequence with a shear and 22.5°: a four-level tower and 27-digit coefficients.
    let heavy = Problem::from_toml(
        "[object]\nshape = \"sphere\"\ntransform = [{ scale = [2, 1, 3] }, { shear = [1, 0, 0, 0.5, 0, 0] }, \
         { rotate_x = 30 }, { rotate_y = 22.5 }, { translate = [0, 1, 0] }]\n\
         [ray]\norigin = [5, 4, 3]\ndirection = [-1, \"-sqrt(2)/2\", \"-1/3\"]\n",
        "heavy",
    )
    .unwrap();
    group.sample_size(10);
    group.bench_function("solve_shear_30_22.5deg", |b| {
        b.iter(|| solve::<Exact>(black_box(&heavy)).unwrap())
    });
    group.bench_function("cos_sin_22.5deg", |b| {
        b.iter(|| Exact::cos_sin_deg(black_box(&x("22.5"))).unwrap())
    });
    group.finish();
}

criterion_group!(benches, situation_a, arithmetic, nested);
criterion_main!(benches);
