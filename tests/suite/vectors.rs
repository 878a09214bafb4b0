//! Test vectors for a student's own ray tracer (#42): `raysteps vectors` in its three
//! formats, run against an independent small tracer written for these tests from the
//! book's formulas (tests/vectors/tracer.py, not raysteps' code), with every vector
//! passing; the same tracer with one catalogue mistake planted at a time fails exactly the
//! vectors that name it (and perhaps those that say f64's rounding decides); the Gherkin
//! parses with Cucumber's own parser and carries the JSON's numbers; Situation A's values
//! are the slides', worked by hand; bad input is one sentence, exit 2.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::Output;

use crate::common::{raysteps_command, tool};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn run(args: &[&str]) -> Output {
    raysteps_command().args(args).output().unwrap()
}

/// Whether python3 is here; in CI it must be.
fn python() -> bool {
    let here = tool("python3");
    assert!(
        here || std::env::var_os("CI").is_none(),
        "python3 is needed in CI to run the generated pytest files"
    );
    if !here {
        eprintln!("skipped: python3 runs the generated test files");
    }
    here
}

/// The single-object examples, and a random suite with its degenerate cases.
fn corpus(dir: &Path) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    for name in [
        "situation-a",
        "plane",
        "cube",
        "cylinder",
        "cone",
        "triangle",
        "miss",
        "tangent",
        "two-rotations",
        // A mesh: its hit triangle's (smooth: no normal vectors).
        "mesh",
        // Scenes: each object on the world ray, the camera's functions, the shading.
        "scene",
        "camera",
        "lit",
        "image",
        "mirror",
        "glass",
        "group",
        "instances",
        "arm",
    ] {
        let o = run(&["example", name]);
        assert!(o.status.success(), "{name}");
        let path = dir.join(format!("{name}.toml"));
        std::fs::write(&path, &o.stdout).unwrap();
        out.push(vec![path.to_string_lossy().into_owned()]);
    }
    // A camera whose up is not perpendicular to its line of sight (the book's left is then
    // of length 1/√2: the image mistake book_left), inside a lit glass sphere seen at a
    // slant (refraction leaving glass, Schlick past the critical angle) and off a mirror.
    let slant = dir.join("slant.toml");
    std::fs::write(
        &slant,
        "[[objects]]\nshape = \"sphere\"\nscale = 2\n\
         material = { transparency = 0.9, refractive_index = 1.5, reflective = 0.5 }\n\
         [[objects]]\nshape = \"plane\"\ntranslate = [0, -3, 0]\nmaterial = { reflective = 0.5 }\n\
         [[lights]]\nposition = [-10, 10, -10]\nintensity = [1, 1, 1]\n\
         [camera]\nfrom = [0, 0, -1]\nto = [0, 0, 0]\nup = [0, 1, 1]\nfov = 90\nsize = [8, 6]\npixel = [1, 1]\n",
    )
    .unwrap();
    out.push(vec![slant.to_string_lossy().into_owned()]);
    out.push(
        ["--random", "150", "--seed", "20261225"]
            .map(str::to_owned)
            .to_vec(),
    );
    out
}

/// The vectors of `args` in `format`, written to `file`.
fn write(args: &[String], format: &str, file: &Path) {
    let mut all: Vec<&str> = vec!["vectors", "--lang", "en", "-q", "--format", format, "-o"];
    all.push(file.to_str().unwrap());
    all.extend(args.iter().map(String::as_str));
    let o = run(&all);
    assert!(
        o.status.success(),
        "{args:?} {format}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
}

/// Runs a generated pytest file against the tracer, right and with each of `plants`
/// made on purpose, in one python3 process (tests/vectors/plants.py): the tests that
/// failed each time, and how many ran.
fn failures(
    file: &Path,
    plants: &[&str],
) -> (std::collections::BTreeMap<String, BTreeSet<String>>, u64) {
    let o = std::process::Command::new("python3")
        .arg(root().join("tests/vectors/plants.py"))
        .arg(file)
        .args(plants)
        .output()
        .unwrap();
    assert!(
        o.status.success() && o.stderr.is_empty(),
        "{file:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let ran = json["ran"].as_u64().unwrap();
    let failed = json
        .as_object()
        .unwrap()
        .iter()
        .filter(|(k, _)| *k != "ran")
        .map(|(k, v)| {
            let names = v
                .as_array()
                .unwrap()
                .iter()
                .map(|n| n.as_str().unwrap().to_owned())
                .collect();
            (k.clone(), names)
        })
        .collect();
    (failed, ran)
}

/// The generated file also runs on its own, as `python3 FILE`, each test in turn.
fn runs_alone(file: &Path) -> String {
    let o = std::process::Command::new("python3")
        .arg(file)
        .env("PYTHONPATH", root().join("tests/vectors"))
        .env("RAYSTEPS_ADAPTER", "tracer")
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "{file:?}: {}",
        String::from_utf8_lossy(&o.stdout)
    );
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// Each vector's test name in the pytest file, with the mistakes it names and those it
/// says rounding decides.
fn named(json: &serde_json::Value) -> Vec<(String, BTreeSet<String>, BTreeSet<String>)> {
    let ids = |v: &serde_json::Value| -> BTreeSet<String> {
        v.as_array()
            .unwrap()
            .iter()
            .map(|c| c["mistake"].as_str().unwrap().to_owned())
            .collect()
    };
    let mut out = Vec::new();
    let none = Vec::new();
    let scenes = json
        .get("scenes")
        .and_then(|s| s.as_array())
        .unwrap_or(&none);
    for (k, s) in scenes.iter().enumerate() {
        for (j, v) in s["vectors"].as_array().unwrap().iter().enumerate() {
            out.push((
                format!(
                    "test_scene_{:02}_{:02}_{}",
                    k + 1,
                    j + 1,
                    v["id"].as_str().unwrap()
                ),
                ids(&v["catches"]),
                ids(&v["undecided"]),
            ));
        }
    }
    for (k, p) in json["problems"].as_array().unwrap().iter().enumerate() {
        for (j, v) in p["vectors"].as_array().unwrap().iter().enumerate() {
            out.push((
                format!(
                    "test_{:04}_{:02}_{}",
                    k + 1,
                    j + 1,
                    v["id"].as_str().unwrap()
                ),
                ids(&v["catches"]),
                ids(&v["undecided"]),
            ));
        }
    }
    out
}

/// The mistakes the tracer can make on purpose (tests/vectors/tracer.py).
const PLANTS: [&str; 24] = [
    "mistake_ambient_forgotten",
    "mistake_lightv_not_normalised",
    "mistake_reflected_lightv",
    "mistake_indices_inverted",
    "pixel_corner",
    "fov_shorter_side",
    "book_left",
    "mistake_rotation_sign",
    "mistake_wrong_order",
    "mistake_direction_as_point",
    "mistake_translation_forgotten",
    "mistake_direction_normalised",
    "mistake_world_direction_normalised",
    "mistake_sign_of_b",
    "mistake_c_without_minus_one",
    "mistake_cap_forgotten",
    "mistake_root_outside_bounds",
    "mistake_second_root",
    "mistake_negative_root",
    "mistake_normal_flipped",
    "mistake_normal_not_inverse_transpose",
    "mistake_inverse_not_transposed",
    "mistake_normal_not_normalised",
    "mistake_object_normal_as_world",
];

#[test]
fn every_vector_passes_an_independent_tracer_and_a_planted_mistake_fails_exactly_those_naming_it() {
    if !python() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let mut reached: std::collections::BTreeMap<&str, usize> =
        PLANTS.iter().map(|p| (*p, 0)).collect();
    let mut vectors = 0;
    for (n, args) in corpus(dir.path()).iter().enumerate() {
        let py = dir.path().join(format!("test_{n}.py"));
        let json = dir.path().join(format!("v{n}.json"));
        write(args, "pytest", &py);
        write(args, "json", &json);
        let json: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
        let names = named(&json);
        vectors += names.len();
        let (failed, ran) = failures(&py, &PLANTS);
        assert_eq!(ran as usize, names.len(), "{args:?}");
        assert!(
            failed[""].is_empty(),
            "{args:?}: the right tracer fails {:?}",
            failed[""]
        );
        if n == 0 {
            let stdout = runs_alone(&py);
            assert!(
                stdout.contains(&format!("{} passed, 0 failed", names.len())),
                "{stdout}"
            );
        }
        for plant in PLANTS {
            let failed = &failed[plant];
            let must: BTreeSet<String> = names
                .iter()
                .filter(|(_, c, _)| c.contains(plant))
                .map(|(n, _, _)| n.clone())
                .collect();
            let may: BTreeSet<String> = names
                .iter()
                .filter(|(_, _, u)| u.contains(plant))
                .map(|(n, _, _)| n.clone())
                .collect();
            let missed: Vec<&String> = must.difference(failed).collect();
            let unnamed: Vec<&String> = failed
                .difference(&must)
                .filter(|n| !may.contains(*n))
                .collect();
            assert!(
                missed.is_empty() && unnamed.is_empty(),
                "{args:?} with {plant}: named but passing {missed:?}, failing but not named {unnamed:?}"
            );
            *reached.get_mut(plant).unwrap() += must.len();
        }
    }
    assert!(vectors > 1000, "{vectors} vectors");
    // Every planted mistake is named by some vector: none of these checks is empty.
    let unreached: Vec<&&str> = reached
        .iter()
        .filter(|(_, n)| **n == 0)
        .map(|(p, _)| p)
        .collect();
    assert!(unreached.is_empty(), "never named: {unreached:?}");
}

/// The decimal numbers of a Gherkin step's text after its `=`, its `, within …` left out.
fn numbers_after_equals(text: &str) -> Vec<f64> {
    let Some((_, value)) = text.rsplit_once(" = ") else {
        return Vec::new();
    };
    let value = value.split(", within").next().unwrap();
    value
        .split(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-' || c == 'e'))
        .filter_map(|w| w.parse::<f64>().ok())
        .collect()
}

/// The numbers of a JSON value of a vector (`expected`), in order.
fn json_numbers(v: &serde_json::Value, out: &mut Vec<f64>) {
    match v {
        serde_json::Value::Object(m) if m.contains_key("exact") => {
            out.push(m["value"].as_f64().unwrap());
        }
        serde_json::Value::Object(m) => {
            for key in ["rows", "xyz", "origin", "direction", "ts", "t", "x", "rgb"] {
                if let Some(x) = m.get(key) {
                    json_numbers(x, out);
                }
            }
        }
        serde_json::Value::Array(a) => a.iter().for_each(|x| json_numbers(x, out)),
        _ => {}
    }
}

#[test]
fn the_gherkin_parses_with_cucumbers_parser_and_carries_the_jsons_values() {
    if !crate::common::gherkin_parser() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let mut runs = vec![vec![], vec!["--random".to_owned(), "40".to_owned()]];
    // Scenes: their objects' rules, then the camera's and the shading's.
    for example in ["image", "glass", "mirror"] {
        let path = dir.path().join(format!("{example}.toml"));
        std::fs::write(&path, run(&["example", example]).stdout).unwrap();
        runs.push(vec![path.to_string_lossy().into_owned()]);
    }
    for (n, args) in runs.iter().enumerate() {
        let feature = dir.path().join(format!("v{n}.feature"));
        let json = dir.path().join(format!("v{n}.json"));
        write(args, "gherkin", &feature);
        write(args, "json", &json);
        let json: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
        let o = std::process::Command::new("node")
            .arg(root().join("tests/page/gherkin.mjs"))
            .arg(&feature)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let parsed: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        let scenarios = parsed["scenarios"].as_array().unwrap();
        let none = Vec::new();
        let scenes = json
            .get("scenes")
            .and_then(|s| s.as_array())
            .unwrap_or(&none);
        let vectors: Vec<&serde_json::Value> = json["problems"]
            .as_array()
            .unwrap()
            .iter()
            .chain(scenes)
            .flat_map(|p| p["vectors"].as_array().unwrap())
            .collect();
        assert_eq!(scenarios.len(), vectors.len(), "{args:?}");
        for (s, v) in scenarios.iter().zip(&vectors) {
            // What the scenario's Then part asserts, in order: step texts and tables.
            let mut then = Vec::new();
            let mut after_then = false;
            for step in s["steps"].as_array().unwrap() {
                after_then |= step["keyword"] == "Then";
                let text = step["text"].as_str().unwrap();
                if !after_then || text.starts_with("xs.count") {
                    continue;
                }
                if !text.contains("the following 4x4 matrix") {
                    then.extend(numbers_after_equals(text));
                }
                if let Some(table) = step["table"].as_array() {
                    for row in table {
                        for cell in row.as_array().unwrap() {
                            then.push(cell.as_str().unwrap().parse::<f64>().unwrap());
                        }
                    }
                }
            }
            let mut want = Vec::new();
            json_numbers(&v["expected"], &mut want);
            assert_eq!(then, want, "{args:?}: {}", s["name"]);
        }
    }
}

/// Situation A's vectors are the slides' values, worked by hand: M = T(−3, 1, 0)·Rz(45°)·S(3,
/// 2, 1), its inverse's first row (1/3)(cos 45°, sin 45°, 0, …), the ray in object space
/// (3√2/2, −3√2/4, 0) + t(−√2/2, √2/4, 0), t = 3 ∓ 2√10/5, the object normal at the
/// first (2√5/5, −√5/5, 0); and the mistakes each catches, reasoned from the formulas.
#[test]
fn situation_as_vectors_are_the_slides_values_and_name_what_they_catch() {
    let o = run(&["vectors", "--format", "json", "--lang", "en"]);
    assert!(o.status.success());
    let json: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let vectors = json["problems"][0]["vectors"].as_array().unwrap();
    let by = |id: &str| vectors.iter().find(|v| v["id"] == id).unwrap();
    let exact = |v: &serde_json::Value| v["exact"].as_str().unwrap().to_owned();
    let m = &by("transform")["expected"]["rows"];
    assert_eq!(exact(&m[0][0]), "3*sqrt(2)/2");
    assert_eq!(exact(&m[0][1]), "-sqrt(2)");
    assert_eq!(exact(&m[1][3]), "1");
    let inverse = &by("inverse")["expected"]["rows"];
    assert_eq!(exact(&inverse[0][0]), "sqrt(2)/6");
    assert_eq!(exact(&inverse[0][1]), "sqrt(2)/6");
    let r = &by("ray_object")["expected"];
    assert_eq!(
        [0, 1].map(|k| exact(&r["origin"][k])),
        ["3*sqrt(2)/2", "-3*sqrt(2)/4"]
    );
    assert_eq!(
        [0, 1].map(|k| exact(&r["direction"][k])),
        ["-sqrt(2)/2", "sqrt(2)/4"]
    );
    let ts = &by("local_intersect")["expected"]["ts"];
    assert_eq!(exact(&ts[0]), "3 - 2*sqrt(10)/5");
    assert_eq!(exact(&ts[1]), "3 + 2*sqrt(10)/5");
    assert!((ts[0]["value"].as_f64().unwrap() - 1.735_088_935_932_648).abs() < 1e-15);
    let n = &by("local_normal_at")["expected"]["xyz"];
    assert_eq!(
        [0, 1, 2].map(|k| exact(&n[k])),
        ["2*sqrt(5)/5", "-sqrt(5)/5", "0"]
    );
    let catches = |id: &str| -> Vec<String> {
        by(id)["catches"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| {
                c["mistake"]
                    .as_str()
                    .unwrap()
                    .trim_start_matches("mistake_")
                    .to_owned()
            })
            .collect()
    };
    // A translation and a scaling have no mistake of the catalogue; a rotation of 45° its
    // sign; the product its sign and its order.
    assert!(catches("translation").is_empty() && catches("scaling").is_empty());
    assert_eq!(catches("rotation_z"), ["rotation_sign"]);
    assert_eq!(catches("transform"), ["rotation_sign", "wrong_order"]);
    assert!(catches("inverse").is_empty());
    // Both t's are positive: the second root changes the hit, a negative root cannot.
    assert_eq!(catches("hit"), ["second_root"]);
    // |v(object)|² = 1/2 + 1/8 ≠ 1: normalising the direction moves t.
    assert!(catches("local_intersect").contains(&"world_direction_normalised".to_owned()));
    assert!(catches("local_intersect").contains(&"sign_of_b".to_owned()));
    // M·n differs from (M⁻¹)ᵀ·n: the scaling (3, 2, 1) does not preserve angles.
    assert!(catches("normal_at").contains(&"normal_not_inverse_transpose".to_owned()));
    // The tolerance is at least f64's floor and far below the slides' 5 figures.
    for v in vectors {
        let tol = v["tolerance"].as_f64().unwrap();
        assert!((9e-13..1e-8).contains(&tol), "{}: {tol}", v["id"]);
    }
}

#[test]
fn a_suite_is_reproducible_by_seed_and_names_its_degenerate_cases() {
    let a = run(&[
        "vectors", "--random", "200", "--seed", "3", "--format", "json",
    ]);
    let b = run(&[
        "vectors", "--random", "200", "--seed", "3", "--format", "json",
    ]);
    let c = run(&[
        "vectors", "--random", "200", "--seed", "4", "--format", "json",
    ]);
    assert!(a.status.success(), "{}", String::from_utf8_lossy(&a.stderr));
    assert_eq!(a.stdout, b.stdout);
    assert_ne!(a.stdout, c.stdout);
    let json: serde_json::Value = serde_json::from_slice(&a.stdout).unwrap();
    assert_eq!(json["seed"], 3);
    let problems = json["problems"].as_array().unwrap();
    assert!(problems.len() >= 95, "{}", problems.len());
    let cases: BTreeSet<&str> = problems.iter().filter_map(|p| p["case"].as_str()).collect();
    for case in [
        "tangent",
        "ray in the plane",
        "start inside",
        "through the apex",
        "parallel to a face",
    ] {
        assert!(cases.contains(case), "{case} not drawn: {cases:?}");
    }
    // The glass scenes: one in seven; drawn as total internal reflection, the ray from
    // inside the unit sphere at height 9/10 meets its surface at cos θi = √0.19, and
    // sin²θt = n²·0.81 > 1 for each index drawn: the refracted direction is nothing.
    let scenes = json["scenes"].as_array().unwrap();
    assert!(scenes.len() >= 20, "{} glass scenes", scenes.len());
    let total: Vec<&serde_json::Value> = scenes
        .iter()
        .filter(|s| s["case"] == "total internal reflection")
        .collect();
    assert!(!total.is_empty(), "no total internal reflection drawn");
    for s in total {
        let refracted = s["vectors"]
            .as_array()
            .unwrap()
            .iter()
            .find(|v| v["id"] == "refracted_direction")
            .expect("a refracted direction's vector");
        assert_eq!(refracted["expected"]["kind"], "nothing", "{}", s["name"]);
    }
    // --kinds draws only those.
    let o = run(&[
        "vectors",
        "--random",
        "20",
        "--kinds",
        "cone,triangle",
        "--format",
        "json",
    ]);
    let json: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    for p in json["problems"].as_array().unwrap() {
        assert!(["cone", "triangle"].contains(&p["shape"]["kind"].as_str().unwrap()));
    }
}

#[test]
fn a_problem_with_nothing_to_vectorise_is_one_sentence_and_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    // An obj mesh, and a camera whose half field of view has no exact tangent (every
    // vector is exact).
    let camera = String::from_utf8(run(&["example", "camera"]).stdout)
        .unwrap()
        .replace("fov = 90", "fov = 37");
    let missed = String::from_utf8(run(&["example", "mesh"]).stdout)
        .unwrap()
        .replace("direction = [0, -1, 1]", "direction = [0, 1, 0]");
    for (example, says) in [
        ("fov-37", "no exact cosine"),
        ("mesh-missed", "misses every triangle"),
    ] {
        let path = dir.path().join(format!("{example}.toml"));
        match example {
            "fov-37" => std::fs::write(&path, &camera).unwrap(),
            _ => std::fs::write(&path, &missed).unwrap(),
        }
        let o = run(&["vectors", path.to_str().unwrap(), "--lang", "en"]);
        assert_eq!(o.status.code(), Some(2), "{example}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(says), "{err}");
    }
    let o = run(&[
        "vectors", "--random", "3", "--kinds", "sphre", "--lang", "en",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("did you mean `sphere`"));
    let o = run(&["vectors", "--format", "rust"]);
    assert_eq!(o.status.code(), Some(2));
    let o = run(&["vectors", "--seed", "3"]);
    assert_eq!(o.status.code(), Some(2), "--seed asks for --random");
}

/// A scene's vectors, worked by hand. The camera example: an 11 × 11 image, 90° (half
/// view tan 45° = 1), so the pixel's side is 2/11; from (0, 0, −5) toward the origin with
/// up y the book's orientation has rows left (−1, 0, 0), up (0, 1, 0), −forward (0, 0, −1),
/// translated by (0, 0, 5); pixel (5, 6)'s centre is (1 − 5.5·2/11, 1 − 6.5·2/11, −1) =
/// (0, −2/11, −1) in camera space, (0, −2/11, −4) in the world, so the ray leaves (0, 0, −5)
/// along (0, −2/11, 1)/(5√5/11) = (0, −2√5/25, 11√5/25). The lit example's second light
/// is hidden: its lighting is the ambient term alone, 0.1 × (1, 0.2, 0.2) × 0.5 = (1/20,
/// 1/100, 1/100), which only forgetting the ambient term changes.
#[test]
fn a_scenes_camera_and_lighting_vectors_are_the_values_worked_by_hand() {
    let dir = tempfile::tempdir().unwrap();
    let json = |example: &str| -> serde_json::Value {
        let path = dir.path().join(format!("{example}.toml"));
        std::fs::write(&path, run(&["example", example]).stdout).unwrap();
        let o = run(&["vectors", path.to_str().unwrap(), "--format", "json"]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        serde_json::from_slice(&o.stdout).unwrap()
    };
    let exact = |v: &serde_json::Value| -> Vec<String> {
        let mut out = Vec::new();
        fn walk(v: &serde_json::Value, out: &mut Vec<String>) {
            match v {
                serde_json::Value::Object(m) if m.contains_key("exact") => {
                    out.push(m["exact"].as_str().unwrap().to_owned());
                }
                serde_json::Value::Object(m) => m
                    .iter()
                    .filter(|(k, _)| *k != "kind")
                    .for_each(|(_, x)| walk(x, out)),
                serde_json::Value::Array(a) => a.iter().for_each(|x| walk(x, out)),
                _ => {}
            }
        }
        walk(v, &mut out);
        out
    };
    let camera = json("camera");
    let scene = &camera["scenes"][0]["vectors"];
    let by_id = |id: &str| {
        scene
            .as_array()
            .unwrap()
            .iter()
            .find(|v| v["id"] == id)
            .unwrap()
            .clone()
    };
    assert_eq!(exact(&by_id("pixel_size")["expected"]), ["2/11"]);
    assert_eq!(
        exact(&by_id("view_transform")["expected"]),
        [
            "-1", "0", "0", "0", "0", "1", "0", "0", "0", "0", "-1", "-5", "0", "0", "0", "1"
        ]
        .map(str::to_owned)
    );
    assert_eq!(
        exact(&by_id("ray_for_pixel")["expected"]["origin"]),
        ["0", "0", "-5"].map(str::to_owned)
    );
    assert_eq!(
        exact(&by_id("ray_for_pixel")["expected"]["direction"]),
        ["0", "-2*sqrt(5)/25", "11*sqrt(5)/25"].map(str::to_owned)
    );
    // A square image: the field of view across either side is the same; the pixel's
    // corner moves the ray.
    let ids = |v: &serde_json::Value| -> Vec<String> {
        v.as_array()
            .unwrap()
            .iter()
            .map(|c| c["mistake"].as_str().unwrap().to_owned())
            .collect()
    };
    assert_eq!(ids(&by_id("ray_for_pixel")["catches"]), ["pixel_corner"]);
    assert!(ids(&by_id("pixel_size")["catches"]).is_empty());
    let lit = json("lit");
    let hidden = lit["scenes"][0]["vectors"]
        .as_array()
        .unwrap()
        .iter()
        .find(|v| v["id"] == "lighting" && v["inputs"][10]["value"]["value"] == true)
        .expect("the lit example's second light is hidden")
        .clone();
    assert_eq!(
        exact(&hidden["expected"]),
        ["1/20", "1/100", "1/100"].map(str::to_owned)
    );
    assert_eq!(ids(&hidden["catches"]), ["mistake_ambient_forgotten"]);
}
