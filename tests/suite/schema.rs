//! The JSON contract (#41 item 1): every JSON output carries `schema_version`, and validates
//! against its published schema (docs/schema/), read by an independent validator (the
//! jsonschema crate), on every example, in exact and in f64, on every answers file of the
//! checker's tests, on a comparison, on the accuracy tables and on an error. The schemas
//! refuse what is not the contract: a number's type changed, the version left out, an
//! unknown mistake id.

use std::path::{Path, PathBuf};

use crate::common::raysteps_command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

const NAMES: [&str; 9] = [
    "solve",
    "check",
    "compare",
    "accuracy",
    "accuracy-random",
    "error",
    "manifest",
    "mistakes",
    "vectors",
];

fn published(name: &str) -> serde_json::Value {
    let path = root().join(format!("docs/schema/{name}.schema.json"));
    serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap()
}

fn validator(name: &str) -> jsonschema::Validator {
    jsonschema::validator_for(&published(name)).unwrap()
}

fn run(args: &[&str]) -> std::process::Output {
    raysteps_command().args(args).output().unwrap()
}

/// `output`'s standard output, valid for `schema`, with the current version first.
fn valid(schema: &jsonschema::Validator, what: &str, output: &std::process::Output) {
    let text = String::from_utf8_lossy(&output.stdout);
    let value: serde_json::Value =
        serde_json::from_str(&text).unwrap_or_else(|e| panic!("{what}: not JSON ({e}): {text}"));
    assert_eq!(value["schema_version"], 1, "{what}");
    assert!(
        text.trim_start().starts_with("{\n  \"schema_version\""),
        "{what}: the version comes first"
    );
    let errors: Vec<String> = schema
        .iter_errors(&value)
        .map(|e| format!("{} at {}", e, e.instance_path()))
        .collect();
    assert!(errors.is_empty(), "{what}: {errors:#?}");
}

#[test]
fn the_published_schemas_are_the_ones_the_types_generate() {
    for name in NAMES {
        let o = run(&["schema", name]);
        assert!(o.status.success(), "{name}");
        let path = root().join(format!("docs/schema/{name}.schema.json"));
        if std::env::var_os("RAYSTEPS_UPDATE_SNAPSHOTS").is_some() {
            std::fs::write(&path, &o.stdout).unwrap();
        }
        assert_eq!(
            String::from_utf8_lossy(&o.stdout),
            std::fs::read_to_string(&path).unwrap(),
            "docs/schema/{name}.schema.json is not what `raysteps schema {name}` writes: \
             run the tests with RAYSTEPS_UPDATE_SNAPSHOTS=1"
        );
        // Each is a schema of the draft it names (the validator's own meta-schema).
        let schema = published(name);
        assert_eq!(
            schema["$schema"],
            "https://json-schema.org/draft/2020-12/schema"
        );
        assert!(jsonschema::meta::is_valid(&schema), "{name}");
    }
}

fn examples() -> Vec<PathBuf> {
    let mut out: Vec<PathBuf> = std::fs::read_dir(root().join("examples"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| {
            p.extension().is_some_and(|e| e == "toml")
                && !p
                    .file_name()
                    .unwrap()
                    .to_string_lossy()
                    .contains("template")
        })
        .collect();
    out.sort();
    out
}

#[test]
fn every_examples_solution_validates_in_exact_and_in_f64() {
    let schema = validator("solve");
    let examples = examples();
    assert!(examples.len() >= 20, "{examples:?}");
    for path in &examples {
        for precision in ["exact", "f64"] {
            let o = run(&[
                "solve",
                path.to_str().unwrap(),
                "--format",
                "json",
                "--precision",
                precision,
            ]);
            assert!(
                o.status.success(),
                "{path:?} {precision}: {}",
                String::from_utf8_lossy(&o.stderr)
            );
            valid(&schema, &format!("{path:?} {precision}"), &o);
        }
    }
}

/// The problem an answers file of tests/answers/ names in its first line.
fn problem_of(answers: &Path) -> PathBuf {
    let text = std::fs::read_to_string(answers).unwrap();
    let name = text
        .lines()
        .find_map(|l| l.strip_prefix("# problem: "))
        .unwrap_or_else(|| panic!("{answers:?} names no problem"));
    let name = name.trim();
    if !name.ends_with(".toml") {
        return root().join(format!("examples/{name}.toml"));
    }
    let in_tests = root().join("tests/answers").join(name);
    if in_tests.exists() {
        in_tests
    } else {
        root().join(name)
    }
}

#[test]
fn every_check_report_validates_right_or_wrong() {
    let schema = validator("check");
    let mut seen = 0;
    let mut wrong = 0;
    for entry in std::fs::read_dir(root().join("tests/answers")).unwrap() {
        let answers = entry.unwrap().path();
        if answers.extension().is_none_or(|e| e != "toml") {
            continue;
        }
        let problem = problem_of(&answers);
        let o = run(&[
            "check",
            problem.to_str().unwrap(),
            answers.to_str().unwrap(),
            "--format",
            "json",
        ]);
        assert!(
            matches!(o.status.code(), Some(0 | 1)),
            "{answers:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        wrong += usize::from(o.status.code() == Some(1));
        valid(&schema, &format!("{answers:?}"), &o);
        seen += 1;
    }
    // Right and wrong reports both, mistakes named among them.
    assert!(seen >= 40 && wrong >= 20, "{seen} files, {wrong} wrong");
}

#[test]
fn a_comparison_the_accuracy_tables_an_error_and_a_manifest_validate() {
    let dir = tempfile::tempdir().unwrap();
    let camera = root().join("examples/camera.toml");
    // The image at the camera's own size, as a student's ray tracer writes it.
    let image = dir.path().join("mine.ppm");
    let o = run(&[
        "render",
        "--camera",
        camera.to_str().unwrap(),
        "-o",
        image.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let o = run(&[
        "compare",
        camera.to_str().unwrap(),
        image.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert_eq!(o.status.code(), Some(0));
    valid(&validator("compare"), "compare", &o);

    let o = run(&["accuracy", "--format", "json"]);
    assert!(o.status.success());
    valid(&validator("accuracy"), "accuracy", &o);
    let o = run(&[
        "accuracy", "--random", "6", "--seed", "2", "--format", "json",
    ]);
    assert!(o.status.success());
    valid(&validator("accuracy-random"), "accuracy --random", &o);
    for args in [
        &["vectors", "--format", "json"][..],
        &["vectors", "--random", "30", "--format", "json"],
    ] {
        let o = run(args);
        assert!(o.status.success());
        valid(&validator("vectors"), "vectors", &o);
    }
    // A scene's: its objects', its camera's and its shading's, colours and flags among them.
    for example in ["glass", "image", "mesh"] {
        let path = dir.path().join(format!("{example}.toml"));
        std::fs::write(&path, run(&["example", example]).stdout).unwrap();
        let o = run(&["vectors", path.to_str().unwrap(), "--format", "json"]);
        assert!(o.status.success());
        valid(&validator("vectors"), "vectors of a scene", &o);
    }

    let bad = dir.path().join("bad.toml");
    std::fs::write(
        &bad,
        "[object]\nshape = \"sphere\"\n[ray]\norigin = [0, 0]\n",
    )
    .unwrap();
    let o = run(&["solve", bad.to_str().unwrap(), "--format", "json"]);
    assert_eq!(o.status.code(), Some(2));
    valid(&validator("error"), "error", &o);

    let class = dir.path().join("class");
    let template = root().join("examples/variants-template.toml");
    let o = run(&[
        "variants",
        template.to_str().unwrap(),
        "--count",
        "2",
        "-o",
        class.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let manifest = std::fs::read(class.join(".raysteps-manifest.json")).unwrap();
    valid(
        &validator("manifest"),
        "manifest",
        &std::process::Output {
            status: o.status,
            stdout: manifest,
            stderr: Vec::new(),
        },
    );
}

#[test]
fn the_schemas_refuse_what_is_not_the_contract() {
    let o = run(&["solve", "--format", "json"]);
    let good: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let solve = validator("solve");
    assert!(solve.is_valid(&good));
    let mut t_as_text = good.clone();
    t_as_text["hits"][0]["t"]["value"] = "1.735".into();
    assert!(!solve.is_valid(&t_as_text));
    let mut unversioned = good.clone();
    unversioned
        .as_object_mut()
        .unwrap()
        .remove("schema_version");
    assert!(!solve.is_valid(&unversioned));
    let mut short_matrix = good.clone();
    short_matrix["object_to_world"]
        .as_array_mut()
        .unwrap()
        .pop();
    assert!(!solve.is_valid(&short_matrix));

    let situation_a = root().join("examples/situation-a.toml");
    let dir = tempfile::tempdir().unwrap();
    let answers = dir.path().join("a.toml");
    // Situation A's normal carried by M(object→world): a named mistake.
    std::fs::write(&answers, "normal_world = [0.8944, 0.4472, 0]\n").unwrap();
    let o = run(&[
        "check",
        situation_a.to_str().unwrap(),
        answers.to_str().unwrap(),
        "--format",
        "json",
    ]);
    let report: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let check = validator("check");
    assert!(check.is_valid(&report));
    let text = report.to_string();
    assert!(
        text.contains("\"mistake_normal_not_inverse_transpose\""),
        "{text}"
    );
    let unknown: serde_json::Value = serde_json::from_str(
        &text.replace("mistake_normal_not_inverse_transpose", "mistake_of_my_own"),
    )
    .unwrap();
    assert!(!check.is_valid(&unknown));
}

/// Every value under a key named `name`, anywhere in `json`, in document order, as exact
/// text: a number by its `exact` field, a yes/no as 1/0, a count as itself.
fn values_named(json: &serde_json::Value, name: &str, out: &mut Vec<String>) {
    fn flatten(v: &serde_json::Value, out: &mut Vec<String>) {
        match v {
            serde_json::Value::Object(m) if m.contains_key("exact") => {
                out.push(m["exact"].as_str().unwrap().to_owned());
            }
            // serde_json's map is sorted by key: a ray's parts, a box's and a point's
            // coordinates are put back in the order the steps give them.
            serde_json::Value::Object(m) => {
                let rank = |k: &str| {
                    ["origin", "direction", "min", "max", "u", "v"]
                        .iter()
                        .position(|r| *r == k)
                        .unwrap_or(usize::MAX)
                };
                let mut keys: Vec<&String> = m.keys().collect();
                keys.sort_by_key(|k| (rank(k), k.to_string()));
                keys.into_iter().for_each(|k| flatten(&m[k], out));
            }
            serde_json::Value::Array(a) => a.iter().for_each(|v| flatten(v, out)),
            serde_json::Value::Bool(b) => out.push(if *b { "1" } else { "0" }.to_owned()),
            serde_json::Value::Number(n) => out.push(n.to_string()),
            _ => {}
        }
    }
    match json {
        serde_json::Value::Object(m) => {
            for (key, v) in m {
                if key == name {
                    flatten(v, out);
                } else {
                    values_named(v, name, out);
                }
            }
        }
        serde_json::Value::Array(a) => a.iter().for_each(|v| values_named(v, name, out)),
        _ => {}
    }
}

/// One vocabulary (#41 item 1): each step an answers file names and check's JSON reports is
/// found in solve's JSON under a key of the same name (at the top, in the shape's test, or
/// in a hit), with the same exact values, on every single-object example.
#[test]
fn a_steps_name_is_the_same_in_solves_json_as_in_an_answers_file() {
    use raysteps::class::check::{AnswerKey, Judging};
    use raysteps::problem::{Lang, Problem};
    let mut checked = 0;
    for path in examples() {
        let text = std::fs::read_to_string(&path).unwrap();
        let Ok(problem) = Problem::from_toml(&text, "example.toml") else {
            continue; // a scene: its objects' steps are checked object by object
        };
        let key = AnswerKey::new(&problem, Judging::default(), Lang::En).unwrap();
        let o = run(&["solve", path.to_str().unwrap(), "--format", "json"]);
        let json: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        for step in &key.steps {
            let name = step.step.name();
            let want: Vec<String> = step.values.iter().map(|v| v.exact_text.clone()).collect();
            if want.is_empty() {
                continue;
            }
            let mut found = Vec::new();
            values_named(&json, name, &mut found);
            if name == "u" || name == "v" {
                // A hit's [u, v] are its `barycentric` pair.
                let mut pairs = Vec::new();
                values_named(&json, "barycentric", &mut pairs);
                let at = usize::from(name == "v");
                found.extend(pairs.chunks(2).map(|p| p[at].clone()));
            }
            if name == "triangle" {
                // JSON counts from 0 as its arrays do; the correction and answers from 1.
                for n in &mut found {
                    *n = (n.parse::<u64>().unwrap() + 1).to_string();
                }
            }
            assert!(
                found.windows(want.len()).any(|w| w == want.as_slice()),
                "{path:?}: the step `{name}` is {want:?} for check, and solve's JSON has {found:?} under `{name}`"
            );
            checked += 1;
        }
    }
    assert!(checked >= 60, "{checked} steps compared");
}
