//! The tools the document and page tests need: pdflatex and pdftotext (the LaTeX and PDF
//! documents), Chromium with Node's playwright-core (the HTML pages, the exercise page),
//! Node's Moodle and Cucumber parsers, python3 (the test vectors' pytest files). A test
//! whose tool is missing passes without running outside CI; this test says which are
//! missing, which tests they skip and how to install them, and nextest shows what it says
//! (`.config/nextest.toml` prints this test's output even when it passes). In CI every one
//! must be there.

use std::path::Path;

/// Whether a program answers `--version`.
fn runs(program: &str) -> bool {
    std::process::Command::new(program)
        .arg("--version")
        .output()
        .is_ok()
}

#[test]
fn the_document_and_page_tools_are_there_or_said_missing_with_how_to_install_them() {
    let page = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/page/node_modules");
    let checks: [(&str, bool, &str); 7] = [
        ("pdflatex", runs("pdflatex"), "the LaTeX and PDF documents"),
        ("pdftotext", runs("pdftotext"), "the PDFs' text"),
        (
            "chromium",
            runs("chromium"),
            "the HTML pages and the exercise page",
        ),
        (
            "node",
            runs("node"),
            "the pages, the Moodle quiz and the Gherkin",
        ),
        ("python3", runs("python3"), "the test vectors' pytest files"),
        (
            "playwright-core",
            page.join("playwright-core").exists(),
            "the exercise page driven as a student would",
        ),
        (
            "@cucumber/gherkin",
            page.join("@cucumber/gherkin").exists(),
            "the test vectors' Gherkin",
        ),
    ];
    let missing: Vec<String> = checks
        .iter()
        .filter(|(_, here, _)| !here)
        .map(|(name, _, what)| format!("{name} ({what})"))
        .collect();
    if missing.is_empty() {
        eprintln!("every tool the document and page tests use is installed: none skipped");
        return;
    }
    let message = format!(
        "SKIPPED, tools missing: {}. Install them (Debian) with `apt-get install \
         texlive-latex-base texlive-latex-recommended texlive-lang-french lmodern \
         poppler-utils chromium nodejs python3` and `npm ci --prefix tests/page`; .ci/run \
         does both.",
        missing.join(", ")
    );
    assert!(std::env::var_os("CI").is_none(), "{message}");
    eprintln!("{message}");
}
