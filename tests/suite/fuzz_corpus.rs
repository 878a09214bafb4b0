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

#[test]
fn obj_reader_corpus() {
    replay("obj_reader", checks::obj_reader);
}

// The obj reader's fuzz check on random models drawn from obj's own grammar, within the
// test suite's time, so that every run of CI tries names and lines no corpus holds: `v`,
// `vn`, faces of every index form (negative, out of range, missing), and `g`/`o` names of
// TeX's and HTML's special characters, escapes and controls.
proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig { cases: 96, ..Default::default() })]

    #[test]
    fn obj_reader_on_random_models(lines in proptest::collection::vec(obj_line(), 1..14)) {
        // Three vertices first, so that most models reach their mesh and documents.
        let model = format!("v 0 0 0\nv 1 0 0\nv 0 1 0\n{}", lines.concat());
        checks::obj_reader(model.as_bytes());
    }
}

fn obj_line() -> impl proptest::strategy::Strategy<Value = String> {
    use proptest::prelude::*;
    let coordinate = prop_oneof![
        (-3i32..4).prop_map(|n| n.to_string()),
        Just("0.5".to_owned()),
        Just("-1e-3".to_owned()),
    ];
    let index = prop_oneof![
        6 => (1i32..5).prop_map(|n| n.to_string()),
        2 => (-3i32..0).prop_map(|n| n.to_string()),
    ];
    let normal_index = prop_oneof![
        Just("1//1 2//1 3//1"),
        Just("1//1 2 3//1"),
        Just("3//1 1//1 2//1")
    ];
    let name = prop_oneof![
        Just("Cube_Cube.001"),
        Just("x\\def\\a{\\a\\a}\\a"),
        Just("<script>alert(1)</script>"),
        Just("\u{1b}[2J\u{1b}]0;t\u{7}"),
        Just("we_ird_%&$^~{}"),
        Just("\u{202e}droW"),
        Just("née"),
    ];
    // Mostly well-formed lines, so that most models reach their documents; a bad line
    // now and then (a wrong count, a word, an index out of range, a fourth coordinate).
    let bad = prop_oneof![
        Just("v 1 2\n"),
        Just("v 1e400 0 0\n"),
        Just("v x 0 0\n"),
        Just("v 0 0 1 2\n"),
        Just("f 1 2\n"),
        Just("f 1 2 9\n"),
        Just("f 1/ 2/ 3/\n"),
        Just("f 1//7 2//7 3//7\n"),
    ];
    prop_oneof![
        20 => proptest::collection::vec(coordinate.clone(), 3..4).prop_map(|c| format!("v {}\n", c.join(" "))),
        4 => proptest::collection::vec(coordinate, 3..4).prop_map(|c| format!("vn {}\n", c.join(" "))),
        4 => proptest::collection::vec(index, 3..6).prop_map(|i| format!("f {}\n", i.join(" "))),
        8 => prop_oneof![Just("f 1 2 3\n"), Just("f 3 2 1\n"), Just("f 1/1 2/1 3/1\n"), Just("f 2 3 1\n")].prop_map(str::to_owned),
        4 => normal_index.prop_map(|i| format!("vn 0 0 1\nf {i}\n")),
        6 => (prop_oneof![Just("g"), Just("o")], name).prop_map(|(k, n)| format!("{k} {n}\n")),
        2 => Just("vt 0 0\ns 1\n# a comment\n".to_owned()),
        1 => bad.prop_map(str::to_owned),
    ]
}
