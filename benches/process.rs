//! Whole processes, as a teacher or a test suite runs them: `solve --format html` (the
//! correction with its figure inside), `solve --format json` (every number, no text), and
//! a class of 300 variants with the answer key in LaTeX and each correction's figure. Each
//! iteration starts the release binary afresh, so start-up, template compilation and the
//! thread pool are counted.

use std::process::{Command, Stdio};

use criterion::{Criterion, criterion_group, criterion_main};

const BIN: &str = env!("CARGO_BIN_EXE_raysteps");

/// Runs the binary with `args`, its output thrown away, and checks it succeeded.
fn run(args: &[&str]) {
    let status = Command::new(BIN)
        .args(args)
        .stdout(Stdio::null())
        .status()
        .expect("the raysteps binary runs");
    assert!(status.success(), "raysteps {args:?} failed");
}

fn process(c: &mut Criterion) {
    let mut group = c.benchmark_group("process");
    group.sample_size(30);
    group.bench_function("solve_html", |b| {
        b.iter(|| run(&["solve", "--format", "html"]))
    });
    group.bench_function("solve_json", |b| {
        b.iter(|| run(&["solve", "--format", "json"]))
    });
    group.finish();

    let template = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/variants-template.toml"
    );
    let dir = tempfile::tempdir().expect("a temporary folder");
    let out = dir.path().join("class");
    let out = out.to_str().expect("a UTF-8 path");
    let mut group = c.benchmark_group("class");
    group.sample_size(10);
    for (name, figures) in [
        ("variants_300_tex", true),
        ("variants_300_tex_no_figure", false),
    ] {
        group.bench_function(name, |b| {
            b.iter(|| {
                let mut args = vec![
                    "variants", template, "--count", "300", "--seed", "2026", "-o", out,
                    "--format", "tex", "--force",
                ];
                if !figures {
                    args.push("--no-figure");
                }
                run(&args);
            })
        });
    }
    group.finish();
}

criterion_group!(benches, process);
criterion_main!(benches);
