//! The catalogue of mistakes (#41 item 2): docs/mistakes.md is what `raysteps mistakes`
//! prints; every id is there, named in both languages, once; and the steps it says each
//! mistake can explain are not fewer than the answer keys of every test problem find the
//! mistake changing.

use std::collections::{BTreeMap, BTreeSet};
use std::path::PathBuf;

use raysteps::class::check::{InputKey, Judging, Mistake};
use raysteps::problem::Lang;

use crate::common::{raysteps_command, test_problems};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn run(args: &[&str]) -> std::process::Output {
    raysteps_command().args(args).output().unwrap()
}

#[test]
fn the_published_catalogue_is_the_one_the_code_prints() {
    for (lang, file) in [("en", "docs/mistakes.md"), ("fr", "docs/mistakes.fr.md")] {
        let o = run(&["mistakes", "--lang", lang]);
        assert!(o.status.success());
        let path = root().join(file);
        if std::env::var_os("RAYSTEPS_UPDATE_SNAPSHOTS").is_some() {
            std::fs::write(&path, &o.stdout).unwrap();
        }
        assert_eq!(
            String::from_utf8_lossy(&o.stdout),
            std::fs::read_to_string(&path).unwrap(),
            "{file} is not what `raysteps mistakes --lang {lang}` prints: run the tests with \
             RAYSTEPS_UPDATE_SNAPSHOTS=1"
        );
    }
}

/// The catalogue's JSON in `lang`.
fn catalogue(lang: &str) -> serde_json::Value {
    let o = run(&["mistakes", "--lang", lang, "--format", "json"]);
    assert!(o.status.success());
    serde_json::from_slice(&o.stdout).unwrap()
}

#[test]
fn every_mistake_is_in_the_catalogue_once_named_in_both_languages() {
    let (en, fr) = (catalogue("en"), catalogue("fr"));
    let ids = |c: &serde_json::Value, part: &str| -> Vec<String> {
        c[part]
            .as_array()
            .unwrap()
            .iter()
            .map(|e| e["id"].as_str().unwrap().to_owned())
            .collect()
    };
    // The counts the issue gives: 31 mistakes in a step, 10 in an image.
    assert_eq!(ids(&en, "steps").len(), 31);
    assert_eq!(ids(&en, "images").len(), 10);
    for part in ["steps", "images"] {
        let list = ids(&en, part);
        assert_eq!(
            list.iter().collect::<BTreeSet<_>>().len(),
            list.len(),
            "{list:?}"
        );
        assert_eq!(list, ids(&fr, part));
        for (e, f) in en[part]
            .as_array()
            .unwrap()
            .iter()
            .zip(fr[part].as_array().unwrap())
        {
            let (name_en, name_fr) = (e["name"].as_str().unwrap(), f["name"].as_str().unwrap());
            let id = e["id"].as_str().unwrap();
            // A name missing from a catalogue would fall back to its key.
            assert!(
                !name_en.contains("mistake_") && !name_fr.contains("mistake_"),
                "{id}"
            );
            assert_ne!(name_en, name_fr, "{id}: the French name is the English one");
            assert!(!e["says"].as_str().unwrap().is_empty(), "{id}");
        }
    }
    // Every mistake the language catalogue explains (but a shape's own words for one) is
    // in the catalogue: none added to the strings and left out of the list.
    let strings = std::fs::read_to_string(root().join("templates/strings/en.toml")).unwrap();
    let listed: BTreeSet<String> = ids(&en, "steps").into_iter().collect();
    let shapes = [
        "sphere", "plane", "cube", "cylinder", "cone", "triangle", "mesh",
    ];
    for line in strings.lines() {
        let Some((key, _)) = line.split_once(" = ") else {
            continue;
        };
        if key.starts_with("mistake_") && !shapes.iter().any(|s| key.ends_with(&format!("_{s}"))) {
            assert!(listed.contains(key), "{key} is not in the catalogue");
        }
    }
    // The JSON's schema lists the same ids.
    let schema: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(root().join("docs/schema/check.schema.json")).unwrap(),
    )
    .unwrap();
    let in_schema: BTreeSet<String> = schema["$defs"]["Mistake"]["enum"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap().to_owned())
        .collect();
    assert_eq!(in_schema, listed);
}

/// Whether the catalogue's `declared` name covers the key's step `name`.
fn covers(declared: &str, name: &str) -> bool {
    const QUANTITIES: [&str; 9] = [
        "a",
        "b",
        "c",
        "discriminant",
        "numerator",
        "denominator",
        "t_min",
        "t_max",
        "det",
    ];
    if declared == "quantities" {
        return QUANTITIES.contains(&name);
    }
    // `*` is a light's number.
    let pattern: Vec<&str> = declared.split('.').collect();
    let parts: Vec<&str> = name.split('.').collect();
    pattern.len() == parts.len()
        && pattern
            .iter()
            .zip(&parts)
            .all(|(p, n)| p == n || (*p == "*" && n.chars().all(|c| c.is_ascii_digit())))
}

#[test]
fn each_mistake_changes_only_the_steps_the_catalogue_says() {
    let mut problems = test_problems();
    for dir in ["tests/answers/problems"] {
        for entry in std::fs::read_dir(root().join(dir)).unwrap() {
            let path = entry.unwrap().path();
            let text = std::fs::read_to_string(&path).unwrap();
            if let Ok(input) = raysteps::problem::Input::from_toml(&text, "p.toml") {
                problems.push((path.display().to_string(), input));
            }
        }
    }
    let judging = Judging {
        tolerance: 1e-3,
        sig_figs: 3,
    };
    let mut seen: BTreeMap<&'static str, BTreeSet<String>> = BTreeMap::new();
    for (name, input) in &problems {
        let Ok(key) = InputKey::new(input, judging, Lang::En) else {
            continue;
        };
        for section in key.sections() {
            for step in section.steps {
                for found in &step.mistakes {
                    for mistake in &found.mistakes {
                        let step_name = step.step.to_string();
                        assert!(
                            mistake.steps().iter().any(|d| covers(d, &step_name)),
                            "{name}: {} changes {step_name}, which the catalogue does not list",
                            mistake.key()
                        );
                        seen.entry(mistake.key()).or_default().insert(step_name);
                    }
                }
            }
        }
    }
    // The test problems reach most of the catalogue: the check above is not vacuous.
    assert!(seen.len() >= 28, "{} mistakes seen: {seen:?}", seen.len());
    let never: Vec<&str> = Mistake::EVERY
        .iter()
        .map(|m| m.key())
        .filter(|k| !seen.contains_key(k))
        .collect();
    eprintln!("mistakes no test problem reaches: {never:?}");
}
