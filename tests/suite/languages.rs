//! One language per document: a correction in French holds no sentence of the English
//! catalogue and no common English word outside its formulas, and the other way round,
//! for every example and every test problem, in Markdown and LaTeX.

use crate::common;

use raysteps::document::{self, Format, strings};
use raysteps::problem::{Input, Lang};

fn problems() -> Vec<(String, Input)> {
    common::test_problems()
}

/// The text outside `$…$` formulas.
fn prose(doc: &str) -> String {
    doc.split('$').step_by(2).collect::<Vec<_>>().join(" ")
}

const ENGLISH: &[&str] = &[
    " the ", " is ", " with ", " and ", " of the ", " has ", " which ",
];
const FRENCH: &[&str] = &[
    " le ", " la ", " les ", " est ", " avec ", " et ", " une ", " des ",
];

#[test]
fn every_document_is_in_one_language() {
    let (fr, en) = (
        strings(Lang::Fr, None).unwrap(),
        strings(Lang::En, None).unwrap(),
    );
    let mut documents = 0;
    for (name, problem) in problems() {
        for format in [Format::Markdown, Format::Latex] {
            for (lang, other, words) in [(Lang::Fr, &en, ENGLISH), (Lang::En, &fr, FRENCH)] {
                let options = document::Options {
                    lang: Some(lang),
                    figure: false,
                    ..document::Options::new(format)
                };
                let Ok(doc) = document::render_input_text(&problem, &options) else {
                    continue;
                };
                documents += 1;
                let own = if lang == Lang::Fr { &fr } else { &en };
                for (key, sentence) in other.iter() {
                    // Short strings (":", "Tr") and those both catalogues share say nothing.
                    if sentence.chars().count() < 12 || own.values().any(|s| s == sentence) {
                        continue;
                    }
                    assert!(
                        !doc.contains(sentence.as_str()),
                        "{name} {lang:?} {format:?}: the other language's `{key}`"
                    );
                }
                let text = prose(&doc).to_lowercase();
                for word in words {
                    assert!(
                        !text.contains(word),
                        "{name} {lang:?} {format:?}: \"{word}\" in\n{text}"
                    );
                }
            }
        }
    }
    assert!(documents >= 24, "{documents} documents");
}
