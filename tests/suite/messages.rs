//! The command line's own messages in the user's language (#29): every message the code
//! writes in English (`tr!`) has its French in `src/lang/messages.fr.toml`, with the same
//! `{names}`, and the catalogue holds nothing else; the language is `--lang`, else the
//! problem file's `lang`, else, for a command that writes a document, the documents'
//! French, and for any other the locale as gettext reads it, else English.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// Every `tr!("…")` literal of the sources, read from the files themselves.
fn messages_in_code() -> BTreeSet<String> {
    fn walk(dir: &Path, out: &mut BTreeSet<String>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                walk(&path, out);
            } else if path.extension().is_some_and(|e| e == "rs") {
                let text = std::fs::read_to_string(&path).unwrap();
                let code: String = text
                    .lines()
                    .filter(|l| !l.trim_start().starts_with("//"))
                    .collect::<Vec<_>>()
                    .join("\n");
                let mut rest = code.as_str();
                while let Some(at) = rest.find("tr!(") {
                    let before = rest[..at].chars().last();
                    rest = &rest[at + 4..];
                    if before.is_some_and(|c| c.is_alphanumeric() || c == '_') {
                        continue;
                    }
                    let trimmed = rest.trim_start();
                    let Some(body) = trimmed.strip_prefix('"') else {
                        continue;
                    };
                    // The literal up to its closing quote, escapes read.
                    let mut literal = String::new();
                    let mut chars = body.chars();
                    while let Some(c) = chars.next() {
                        match c {
                            '\\' => literal.push(chars.next().unwrap()),
                            '"' => break,
                            c => literal.push(c),
                        }
                    }
                    out.insert(literal);
                }
            }
        }
    }
    let mut out = BTreeSet::new();
    walk(&Path::new(env!("CARGO_MANIFEST_DIR")).join("src"), &mut out);
    out
}

fn names(text: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let mut rest = text;
    while let Some(open) = rest.find('{') {
        rest = &rest[open + 1..];
        if let Some(close) = rest.find('}') {
            let name = &rest[..close];
            if !name.is_empty() && name.chars().all(|c| c.is_alphanumeric() || c == '_') {
                out.insert(name.to_owned());
            }
        }
    }
    out
}

#[test]
fn every_message_has_its_french_with_the_same_names() {
    let code = messages_in_code();
    assert!(code.len() > 150, "{} messages", code.len());
    let french: BTreeMap<String, String> =
        toml::from_str(raysteps::lang::FRENCH).expect("the French catalogue is TOML");
    for message in &code {
        let fr = french
            .get(message)
            .unwrap_or_else(|| panic!("no French for {message:?}"));
        assert_eq!(names(message), names(fr), "{message:?} → {fr:?}");
        assert_ne!(message, fr, "not translated: {message:?}");
    }
    for message in french.keys() {
        assert!(
            code.contains(message),
            "the catalogue's {message:?} is in no code"
        );
    }
}

#[test]
fn the_locale_is_read_as_gettext_reads_it() {
    use raysteps::lang::{Lang, of_environment};
    let env = |pairs: &'static [(&'static str, &'static str)]| {
        move |name: &str| {
            pairs
                .iter()
                .find(|(n, _)| *n == name)
                .map(|(_, v)| (*v).to_owned())
        }
    };
    assert_eq!(
        of_environment(env(&[("LANG", "fr_FR.UTF-8")])),
        Some(Lang::Fr)
    );
    assert_eq!(of_environment(env(&[("LANG", "fr_CA")])), Some(Lang::Fr));
    assert_eq!(
        of_environment(env(&[("LANG", "en_GB.UTF-8")])),
        Some(Lang::En)
    );
    // LC_ALL before LANG; LANGUAGE's list before the locale's own language.
    assert_eq!(
        of_environment(env(&[("LANG", "fr_FR.UTF-8"), ("LC_ALL", "en_US.UTF-8")])),
        Some(Lang::En)
    );
    assert_eq!(
        of_environment(env(&[("LANG", "de_DE.UTF-8"), ("LANGUAGE", "de:fr:en")])),
        Some(Lang::Fr)
    );
    // The C locale is English whatever LANGUAGE says; a language not written is none.
    assert_eq!(
        of_environment(env(&[("LC_ALL", "C.UTF-8"), ("LANGUAGE", "fr")])),
        None
    );
    assert_eq!(of_environment(env(&[("LANG", "de_DE.UTF-8")])), None);
    assert_eq!(of_environment(env(&[])), None);
}

fn run(args: &[&str], locale: &str) -> (i32, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_raysteps"))
        .args(args)
        .env_remove("LANGUAGE")
        .env_remove("LC_MESSAGES")
        .env("LC_ALL", locale)
        .output()
        .unwrap();
    (
        out.status.code().unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

/// A problem file whose ray has no direction: the reader's error, in each language.
#[test]
fn a_problem_files_error_is_in_the_users_language() {
    let dir = tempfile::tempdir().unwrap();
    let bad = |lang: &str| {
        let path = dir.path().join(format!("bad{lang}.toml"));
        std::fs::write(
            &path,
            format!(
                "{lang}[object]\nshape = \"sphere\"\n[ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 0]\n"
            ),
        )
        .unwrap();
        path.display().to_string()
    };
    let plain = bad("");
    let french_file = bad("lang = \"fr\"\n");
    let english = "the ray's direction is the zero vector; give a non-zero direction";
    let french = "la direction du rayon est le vecteur nul ; donner une direction non nulle";
    // A command that writes a document speaks its language: no --lang and no lang in the
    // file, the documents' French, whatever the locale (one language per run).
    let (code, text) = run(&["solve", &plain], "C.UTF-8");
    assert_eq!(code, 2);
    assert!(text.contains(french) && text.contains(":5:"), "{text}");
    let (code, text) = run(&["solve", &plain, "--lang", "en"], "fr_FR.UTF-8");
    assert_eq!(code, 2);
    assert!(text.contains(english), "{text}");
    // The file's own lang; --lang before it.
    let english_file = bad("lang = \"en\"\n");
    let (_, text) = run(&["solve", &english_file], "fr_FR.UTF-8");
    assert!(text.contains(english), "{text}");
    let (_, text) = run(&["solve", &french_file], "C.UTF-8");
    assert!(text.contains(french), "{text}");
    let (_, text) = run(&["solve", &french_file, "--lang", "en"], "fr_FR.UTF-8");
    assert!(text.contains(english), "{text}");
    // A command that writes no document speaks the locale's language.
    let (_, text) = run(&["example", "nope"], "fr_FR.UTF-8");
    assert!(text.contains("aucun exemple"), "{text}");
    let (_, text) = run(&["example", "nope"], "C.UTF-8");
    assert!(text.contains("no example"), "{text}");
    // A missing file, in French.
    let (code, text) = run(&["solve", "/no/such/file.toml"], "fr_FR.UTF-8");
    assert_eq!(code, 2);
    assert!(
        text.contains("impossible de lire le fichier du problème"),
        "{text}"
    );
}

/// What a run wrote (a PDF, which is not printed), said in the user's language.
#[test]
fn wrote_is_said_in_the_users_language() {
    if !crate::common::tool("pdflatex") {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().display().to_string();
    let (code, text) = run(&["solve", "--format", "pdf", "-o", &out], "fr_FR.UTF-8");
    assert_eq!(code, 0, "{text}");
    assert!(text.contains("situation-a.pdf écrit"), "{text}");
    let (code, text) = run(
        &[
            "solve", "--format", "pdf", "-o", &out, "--force", "--lang", "en",
        ],
        "C.UTF-8",
    );
    assert_eq!(code, 0, "{text}");
    assert!(
        text.contains("wrote ") && text.contains("situation-a.pdf"),
        "{text}"
    );
}
