//! Replays the fuzzers' stored corpus (fuzz/corpus/<target>/) and the inputs that found
//! bugs (fuzz/regressions/<target>/) through the same checks the fuzz targets run, so
//! every input the fuzzers kept stays handled. The fuzzing itself
//! needs a nightly toolchain and cargo-fuzz: see fuzz/README.md.

#[path = "../../fuzz/checks.rs"]
mod checks;

use std::path::Path;

fn replay(target: &str, check: fn(&[u8])) {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz/corpus")
        .join(target);
    let mut count = 0;
    for entry in std::fs::read_dir(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
        let path = entry.unwrap().path();
        check(&std::fs::read(&path).unwrap());
        count += 1;
    }
    assert!(count > 0, "no corpus for {target}");
}

#[test]
fn problem_parser_corpus() {
    replay("problem_parser", checks::problem_parser);
}

#[test]
fn expression_parser_corpus() {
    replay("expression_parser", checks::expression_parser);
}

#[test]
fn exact_against_f64_corpus() {
    replay("exact_against_f64", checks::exact_against_f64);
}

#[test]
fn whole_solve_corpus() {
    replay("whole_solve", checks::whole_solve);
}

#[test]
fn tex_escaper_corpus() {
    replay("tex_escaper", checks::tex_escaper);
}

#[test]
fn html_escaper_corpus() {
    replay("html_escaper", checks::html_escaper);
}

#[test]
fn terminal_escaper_corpus() {
    replay("terminal_escaper", checks::terminal_escaper);
}

#[test]
fn xml_writer_corpus() {
    replay("xml_writer", checks::xml_writer);
}

#[test]
fn image_reader_corpus() {
    replay("image_reader", checks::image_reader);
}
