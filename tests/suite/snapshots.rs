//! Whole documents compared byte for byte with the ones kept under `tests/snapshots/`:
//! every example in Markdown, LaTeX, HTML and JSON, in French and in English (without
//! their figures, which are kept as SHA-256 digests beside them, with the camera images),
//! and the correction of each of the sentence test's problems, in both languages, as
//! digests. They prove that a change left the outputs as they were; they are not where
//! the numbers' truth comes from (the other tests are). A change meant to change an output
//! writes the snapshots anew, in the commit that means it:
//!
//! ```sh
//! RAYSTEPS_UPDATE_SNAPSHOTS=1 cargo nextest run -E 'test(/^snapshots::/)'
//! ```

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use raysteps::document::{self, Format};
use raysteps::problem::{EXAMPLES, Input, Lang};
use sha2::{Digest, Sha256};

fn folder() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/snapshots")
}

fn updating() -> bool {
    std::env::var_os("RAYSTEPS_UPDATE_SNAPSHOTS").is_some()
}

const UPDATE: &str = "RAYSTEPS_UPDATE_SNAPSHOTS=1 cargo nextest run -E 'test(/^snapshots::/)'";

/// Compares `text` with the snapshot `name`, or writes it when updating. A difference
/// names the first line that differs.
fn compare(name: &str, text: &str) -> Result<(), String> {
    let path = folder().join(name);
    if updating() {
        std::fs::create_dir_all(folder()).unwrap();
        std::fs::write(&path, text).unwrap();
        return Ok(());
    }
    let Ok(kept) = std::fs::read_to_string(&path) else {
        return Err(format!("{name}: no snapshot; write them with {UPDATE}"));
    };
    if kept == text {
        return Ok(());
    }
    let line = kept
        .lines()
        .zip(text.lines())
        .position(|(a, b)| a != b)
        .unwrap_or_else(|| kept.lines().count().min(text.lines().count()));
    Err(format!(
        "{name} changed at line {}:\n  kept: {}\n  now:  {}\n(if the change is meant, {UPDATE})",
        line + 1,
        kept.lines().nth(line).unwrap_or("(end)"),
        text.lines().nth(line).unwrap_or("(end)")
    ))
}

fn digest(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .fold(String::new(), |mut s, b| {
            let _ = write!(s, "{b:02x}");
            s
        })
}

fn lang_code(lang: Lang) -> &'static str {
    match lang {
        Lang::Fr => "fr",
        Lang::En => "en",
    }
}

fn examples() -> Vec<(&'static str, Input)> {
    EXAMPLES
        .iter()
        .map(|(n, t)| (*n, Input::from_toml(t, n).unwrap()))
        .collect()
}

#[test]
fn every_example_in_every_format_and_language_is_as_kept() {
    let mut failures = Vec::new();
    for (name, input) in examples() {
        for lang in [Lang::Fr, Lang::En] {
            for format in [Format::Markdown, Format::Latex, Format::Html, Format::Json] {
                let options = document::Options {
                    lang: Some(lang),
                    figure: false,
                    file: format!("{name}.toml"),
                    ..document::Options::new(format)
                };
                let text = document::render_input_text(&input, &options).unwrap();
                let file = format!("{name}.{}.{}", lang_code(lang), format.extension());
                if let Err(e) = compare(&file, &text) {
                    failures.push(e);
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn every_example_figure_and_camera_image_is_as_kept() {
    let mut digests = BTreeMap::new();
    for (name, input) in examples() {
        for lang in [Lang::Fr, Lang::En] {
            let options = document::Options {
                lang: Some(lang),
                file: format!("{name}.toml"),
                ..document::Options::new(Format::Json)
            };
            let png = document::input_figure_png(&input, &options).unwrap();
            digests.insert(format!("{name}.{}.png", lang_code(lang)), digest(&png));
        }
        let options = document::Options::new(Format::Json);
        if let Ok(png) = document::camera_image_png(&input, &options) {
            digests.insert(format!("{name}.camera.png"), digest(&png));
        }
    }
    let text: String = digests.iter().map(|(k, v)| format!("{v}  {k}\n")).collect();
    compare("figures.sha256", &text).unwrap_or_else(|e| panic!("{e}"));
}

#[test]
fn every_sentence_test_correction_is_as_kept() {
    let mut text = String::new();
    for (k, case) in crate::sentences::cases().iter().enumerate() {
        let input = Input::from_toml(&case.toml(), "case.toml").unwrap();
        for lang in [Lang::Fr, Lang::En] {
            let options = document::Options {
                lang: Some(lang),
                figure: false,
                ..document::Options::new(Format::Markdown)
            };
            let shown = match document::render_input_text(&input, &options) {
                Ok(md) => digest(md.as_bytes()),
                Err(e) => format!("error: {e}"),
            };
            let _ = writeln!(text, "{shown}  case-{k:03}.{}.md", lang_code(lang));
        }
    }
    compare("sentences.sha256", &text).unwrap_or_else(|e| panic!("{e}"));
}
