//! The command line as a user meets it: the built-in Situation A, problem files, standard
//! input, output folders, exit statuses and error sentences.

use std::io::Write;
use std::process::{Output, Stdio};

fn raysteps(args: &[&str], stdin: Option<&str>) -> Output {
    let mut child = crate::common::raysteps_command()
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    if let Some(text) = stdin {
        child
            .stdin
            .take()
            .unwrap()
            .write_all(text.as_bytes())
            .unwrap();
    }
    drop(child.stdin.take());
    child.wait_with_output().unwrap()
}

/// `raysteps` with its messages in English (`common::english`).
fn raysteps_en(args: &[&str], stdin: Option<&str>) -> Output {
    raysteps(&crate::common::english(args), stdin)
}

fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).unwrap()
}

fn fixture(name: &str) -> String {
    format!("{}/tests/cli/{name}", env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn solve_without_a_file_solves_situation_a_in_french() {
    let o = raysteps(&["solve"], None);
    assert!(o.status.success(), "{}", stderr(&o));
    let md = stdout(&o);
    assert!(md.starts_with("# Correction — Situation A"));
    assert!(md.contains("t_{\\text{int}} = 3 - \\frac{2\\sqrt{10}}{5} \\approx 1{,}735"));
    assert!(md.contains("espace objet"));
}

#[test]
fn json_output_keeps_the_contract_keys() {
    let o = raysteps(&["solve", "--format", "json"], None);
    assert!(o.status.success());
    let json: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    for key in [
        "precision",
        "object_to_world",
        "world_to_object",
        "ray_object",
        "quadratic",
        "hits",
        "first_hit",
    ] {
        assert!(json.get(key).is_some(), "missing {key}");
    }
    assert_eq!(json["precision"], "exact");
    assert_eq!(json["first_hit"], 0);
    assert_eq!(json["quadratic"]["a"]["exact"], "5/8");
    assert_eq!(json["hits"][0]["t"]["exact"], "3 - 2*sqrt(10)/5");
    assert!((json["hits"][0]["t"]["value"].as_f64().unwrap() - 1.7350889359326482).abs() < 1e-15);
}

#[test]
fn every_example_prints_and_solves() {
    let list = stdout(&raysteps(&["example", "--list"], None));
    let names: Vec<&str> = list.lines().collect();
    assert!(names.len() >= 5, "{names:?}");
    for name in names {
        let text = stdout(&raysteps(&["example", name], None));
        let o = raysteps(&["solve", "-", "--format", "json"], Some(&text));
        assert!(o.status.success(), "{name}: {}", stderr(&o));
    }
}

#[test]
fn standard_input_and_language_override() {
    let text = stdout(&raysteps(&["example", "plane"], None));
    let o = raysteps(&["solve", "-", "--lang", "fr"], Some(&text));
    assert!(o.status.success());
    assert!(stdout(&o).contains("Étape 1"));
}

#[test]
fn output_folder_receives_the_named_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("nested/out");
    let o = raysteps(
        &[
            "solve",
            &fixture("sphere.toml"),
            "-o",
            out.to_str().unwrap(),
        ],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let written = std::fs::read_to_string(out.join("sphere.md")).unwrap();
    assert!(written.contains("## (a)"));
    let mut files: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    files.sort();
    assert_eq!(
        files,
        [".raysteps-manifest.json", "sphere.md", "sphere.png"],
        "the document, its figure, the manifest of what was written, and no temporary file"
    );
    assert!(written.contains("![") && written.contains("](sphere.png)"));
    let bare = dir.path().join("bare");
    let o = raysteps(
        &[
            "solve",
            &fixture("sphere.toml"),
            "--no-figure",
            "-o",
            bare.to_str().unwrap(),
        ],
        None,
    );
    assert!(o.status.success());
    assert!(!bare.join("sphere.png").exists());
    assert!(
        !std::fs::read_to_string(bare.join("sphere.md"))
            .unwrap()
            .contains("](")
    );
}

#[test]
fn an_angle_without_exact_form_falls_back_to_f64_with_a_note() {
    let o = raysteps(
        &["solve", &fixture("angle-37.toml"), "--format", "json"],
        None,
    );
    assert!(o.status.success());
    let json: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(json["precision"], "f64");
    let md = stdout(&raysteps(
        &["solve", &fixture("angle-37.toml"), "--lang", "en"],
        None,
    ));
    assert!(md.contains("Computed in double precision: the angle $37^\\circ$ has no exact"));
    assert!(!md.contains("(f64)"), "no code word in the document: {md}");
    // 360°/17 has a cosine in square roots (Gauss), not one raysteps builds: the note says
    // that, not that it has none.
    let dir = tempfile::tempdir().unwrap();
    let gauss = dir.path().join("gauss.toml");
    std::fs::write(
        &gauss,
        std::fs::read_to_string(fixture("angle-37.toml"))
            .unwrap()
            .replace("37", "\"360/17\""),
    )
    .unwrap();
    let md = stdout(&raysteps(
        &["solve", gauss.to_str().unwrap(), "--lang", "en"],
        None,
    ));
    assert!(
        md.contains(
            "has a cosine and a sine in square roots, but not among those raysteps writes exactly"
        ),
        "{md}"
    );
    // In French, the note is French too.
    let md = stdout(&raysteps(&["solve", &fixture("angle-37.toml")], None));
    assert!(
        md.contains("l'angle $37^\\circ$ n'a pas de cosinus ni de sinus exacts"),
        "{md}"
    );
    assert!(!md.contains("has no exact"), "{md}");
    let exact = raysteps_en(
        &["solve", &fixture("angle-37.toml"), "--precision", "exact"],
        None,
    );
    assert_eq!(exact.status.code(), Some(2));
    assert!(
        stderr(&exact).contains("angle-37.toml:4:14: 37° has no exact cosine"),
        "{}",
        stderr(&exact)
    );
}

/// A ray lying in its plane is a correction, not a refusal (#29): the plane seen edge-on
/// is not hit, as the book has it; the document says why, in exit 0, and the JSON has no
/// hit and no error.
#[test]
fn a_ray_lying_in_its_plane_is_a_miss_with_its_reason() {
    let md = raysteps(&["solve", &fixture("ray-in-plane.toml")], None);
    assert!(md.status.success(), "{}", stderr(&md));
    let t = raysteps::document::strings(raysteps::problem::Lang::Fr, None).unwrap();
    let reason = t["ray_in_plane"].replace("BOOK", &t["book_md"]);
    assert!(stdout(&md).contains(&reason), "{}", stdout(&md));
    let json = raysteps(
        &["solve", &fixture("ray-in-plane.toml"), "--format", "json"],
        None,
    );
    assert!(json.status.success());
    let v: serde_json::Value = serde_json::from_str(&stdout(&json)).unwrap();
    assert_eq!(v["hits"].as_array().unwrap().len(), 0);
    assert!(v["first_hit"].is_null());
}

/// Each bad file: exit 2, one line on standard error naming the file, line and column.
#[test]
fn bad_problem_files_name_the_place() {
    let cases = [
        (
            "unknown-key.toml",
            "unknown-key.toml:4:1: unknown field `scal`",
        ),
        ("zero-scale.toml", "zero-scale.toml:3:9: a zero scale"),
        (
            "zero-direction.toml",
            "zero-direction.toml:5:13: the ray's direction is the zero vector",
        ),
        ("bad-expression.toml", "bad-expression.toml:5:"),
        (
            "two-numbers.toml",
            "two-numbers.toml:5:10: the ray's origin needs 3 numbers",
        ),
        (
            "plane-zero-normal.toml",
            "plane-zero-normal.toml:3:10: the plane's normal is the zero vector",
        ),
        (
            "plane-point-only.toml",
            "plane-point-only.toml:3:9: a plane with a `point` needs its `normal` too",
        ),
        (
            "plane-normal-only.toml",
            "plane-normal-only.toml:3:10: a plane with a `normal` needs its `point` too",
        ),
        (
            "cylinder-closed-number.toml",
            "cylinder-closed-number.toml:3:10: the cylinder's `closed` is true or false",
        ),
        (
            "cylinder-maximum-list.toml",
            "cylinder-maximum-list.toml:3:11: the cylinder's maximum needs one number, not a list",
        ),
        (
            "cone-empty-bounds.toml",
            "cone-empty-bounds.toml:4:11: the cone's maximum must be greater than its minimum",
        ),
        (
            "triangle-two-points.toml",
            "triangle-two-points.toml:3:12: the triangle's `vertices` needs 3 points [[x, y, z], …], found 2",
        ),
        (
            "unknown-shape.toml",
            "unknown-shape.toml:2:9: unknown shape \"torus\"",
        ),
        ("truncated.toml", "truncated.toml:4:"),
        ("nan.toml", "must be a finite number"),
        (
            "singular-shear.toml",
            "singular-shear.toml:3:14: this shear is singular",
        ),
    ];
    for (file, expected) in cases {
        let o = raysteps_en(&["solve", &fixture(file)], None);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{file}: {err}");
        assert!(err.contains(expected), "{file}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{file}: {err}");
        assert!(!err.contains("panicked"), "{file}: {err}");
        assert!(stdout(&o).is_empty(), "{file}");
    }
}

#[test]
fn missing_files_and_usage_errors_exit_2() {
    let o = raysteps_en(&["solve", "no/such/problem.toml"], None);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("no/such/problem.toml: cannot read the problem file"));
    assert_eq!(
        raysteps_en(&["solve", "--format", "pdfx"], None)
            .status
            .code(),
        Some(2)
    );
    assert_eq!(
        raysteps_en(&["example", "nope"], None).status.code(),
        Some(2)
    );
    assert_eq!(raysteps_en(&["--help"], None).status.code(), Some(0));
}

#[test]
fn f32_precision_and_the_accuracy_table() {
    let o = raysteps(&["solve", "--precision", "f32", "--format", "json"], None);
    assert!(o.status.success());
    let json: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(json["precision"], "f32");
    assert!((json["hits"][0]["t"]["value"].as_f64().unwrap() - 1.7350889359326482).abs() < 1e-6);
    let table = stdout(&raysteps(&["accuracy"], None));
    for mode in [
        "f32 textbook",
        "f32 stable",
        "f64 textbook",
        "f64 stable",
        "exact",
    ] {
        assert!(table.contains(&format!("| {mode} |")), "{table}");
    }
    let json: serde_json::Value =
        serde_json::from_str(&stdout(&raysteps(&["accuracy", "--format", "json"], None))).unwrap();
    assert_eq!(json["schema_version"], 1);
    assert_eq!(json["tables"][0]["rows"].as_array().unwrap().len(), 5);
    assert_eq!(
        raysteps(&["accuracy", "--suite", "nope"], None)
            .status
            .code(),
        Some(2)
    );
}

#[test]
fn the_stability_suite_writes_its_plot() {
    let dir = tempfile::tempdir().unwrap();
    let plot = dir.path().join("plot.svg");
    let o = raysteps(
        &[
            "accuracy",
            "--suite",
            "stability",
            "--plot",
            plot.to_str().unwrap(),
        ],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    for case in [
        "far-origin-1e7",
        "tangent-ellipsoid",
        "direction-1e-25",
        "kahan-quadratic",
    ] {
        assert!(out.contains(&format!("### {case}")), "{case}");
    }
    let svg = std::fs::read_to_string(plot).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("f64 stable"));
}

#[test]
fn check_exits_0_when_right_and_1_when_wrong() {
    let dir = tempfile::tempdir().unwrap();
    let problem = fixture("../../examples/situation-a.toml");
    let right = dir.path().join("right.toml");
    std::fs::write(
        &right,
        "t = \"3 - 2*sqrt(10)/5\"\nnormal_world = [0.98995, 0.141421, 0]\n",
    )
    .unwrap();
    let o = raysteps(
        &["check", &problem, right.to_str().unwrap(), "--lang", "en"],
        None,
    );
    assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));
    assert!(stdout(&o).contains("Every step given is right."));
    let wrong = dir.path().join("wrong.toml");
    // The slides' normal: M·n normalised, (2√5/5, √5/5, 0).
    std::fs::write(&wrong, "normal_world = [0.894427, 0.447214, 0]\n").unwrap();
    let o = raysteps(
        &["check", &problem, wrong.to_str().unwrap(), "--lang", "en"],
        None,
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stdout(&o).contains("Likely mistake: the normal was carried with M(object→world)"),
        "{}",
        stdout(&o)
    );
    // The expected normal, (7√2/10, √2/10, 0) ≈ (0.98995, 0.141421, 0), is held back so
    // that the student can try again; which values are wrong is said; --reveal gives it,
    // and the JSON always does.
    let text = stdout(&o);
    assert!(
        !text.contains("7√2/10") && !text.contains("0.98995"),
        "{text}"
    );
    assert!(
        text.contains("normal_world: wrong (wrong values: x, y)"),
        "{text}"
    );
    assert!(text.contains("--reveal"), "{text}");
    let args = ["check", &problem, wrong.to_str().unwrap(), "--lang", "en"];
    let o = raysteps(&[&args[..], &["--reveal"]].concat(), None);
    assert_eq!(o.status.code(), Some(1));
    let text = stdout(&o);
    assert!(text.contains("wrong; expected 7√2/10 ≈ 0.989949"), "{text}");
    assert!(!text.contains("--reveal"), "{text}");
    let o = raysteps(&[&args[..], &["--format", "json"]].concat(), None);
    let json: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(json["steps"][0]["expected"][0], "7*sqrt(2)/10");
    let bad = dir.path().join("bad.toml");
    std::fs::write(&bad, "tee = 1\n").unwrap();
    assert_eq!(
        raysteps(&["check", &problem, bad.to_str().unwrap()], None)
            .status
            .code(),
        Some(2)
    );
}

#[test]
fn a_scene_is_solved_and_its_camera_image_rendered_from_the_command_line() {
    let camera = raysteps_en(&["example", "camera"], None);
    let camera = stdout(&camera);
    let md = raysteps(
        &["solve", "-", "--no-figure", "--lang", "en"],
        Some(&camera),
    );
    assert_eq!(md.status.code(), Some(0));
    assert!(stdout(&md).contains("## The camera's ray"));
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("image.png");
    let out = raysteps(
        &["render", "-", "--camera", "-o", png.to_str().unwrap()],
        Some(&camera),
    );
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(std::fs::read(&png).unwrap().starts_with(b"\x89PNG"));
    // A file without a camera: exit 2, one sentence, nothing written.
    let scene = stdout(&raysteps_en(&["example", "scene"], None));
    let none = dir.path().join("none.png");
    let out = raysteps_en(
        &["render", "-", "--camera", "-o", none.to_str().unwrap()],
        Some(&scene),
    );
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("has no [camera]"));
    assert!(!none.exists());
}
