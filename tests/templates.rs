//! A teacher's own templates and catalogues, the display options, and the PDF output,
//! through the command line.

mod common;

use std::process::{Command, Output};

fn raysteps(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_raysteps"))
        .args(args)
        .output()
        .unwrap()
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

#[test]
fn export_writes_every_template_and_catalogue() {
    let dir = tempfile::tempdir().unwrap();
    let o = raysteps(&["templates", "export", dir.path().to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    for file in [
        "solution.md.tera",
        "solution.tex.tera",
        "page.html.tera",
        "strings/fr.toml",
        "strings/en.toml",
    ] {
        assert!(dir.path().join(file).is_file(), "{file}");
    }
    // The exported files are the built-in ones: the documents do not change.
    let builtin = raysteps(&["solve"]).stdout;
    let exported = raysteps(&["solve", "--templates", dir.path().to_str().unwrap()]).stdout;
    assert_eq!(text(&builtin), text(&exported));
}

#[test]
fn a_teachers_catalogue_and_template_replace_the_built_in_ones() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().to_str().unwrap();
    raysteps(&["templates", "export", d]);
    let en = dir.path().join("strings/en.toml");
    let catalogue = std::fs::read_to_string(&en)
        .unwrap()
        .replace("answer = \"Answer\"", "answer = \"Final answer\"");
    std::fs::write(&en, catalogue).unwrap();
    let md = text(&raysteps(&["solve", "--lang", "en", "--templates", d]).stdout);
    assert!(md.contains("## Final answer"), "{md}");
    // Only the files the folder has are replaced: a folder with one template.
    let only = tempfile::tempdir().unwrap();
    std::fs::write(
        only.path().join("solution.md.tera"),
        "t = {{ first_hit.t.tex }} ({{ t.answer }})\n",
    )
    .unwrap();
    let o = raysteps(&["solve", "--templates", only.path().to_str().unwrap()]);
    assert_eq!(
        text(&o.stdout),
        "t = 3 - \\frac{2\\sqrt{10}}{5} (Réponse)\n"
    );
}

#[test]
fn a_template_error_names_the_template_and_line() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("solution.md.tera"),
        "# Title\n\n{% if first_hit %}\nno end\n",
    )
    .unwrap();
    let o = raysteps(&["solve", "--templates", dir.path().to_str().unwrap()]);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("solution.md.tera"), "{err}");
    assert!(
        err.contains(":3") || err.contains(":4") || err.contains(":5"),
        "no line in: {err}"
    );
    // A variable the context does not have.
    std::fs::write(
        dir.path().join("solution.md.tera"),
        "{{ no_such_value.tex }}\n",
    )
    .unwrap();
    let o = raysteps(&["solve", "--templates", dir.path().to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("no_such_value"),
        "{}",
        text(&o.stderr)
    );
}

#[test]
fn digits_and_the_exact_length_threshold() {
    let six = text(&raysteps(&["solve", "--lang", "en", "--digits", "6"]).stdout);
    // t = 3 − 2√10/5 = 1.7350889…
    assert!(six.contains("\\approx 1.73509"), "{six}");
    let short = text(&raysteps(&["solve", "--lang", "en", "--max-exact", "5"]).stdout);
    assert!(short.contains("t_{\\text{int}} \\approx 1.735$"), "{short}");
    assert!(short.contains("A = \\vec v_o \\cdot \\vec v_o = \\frac{5}{8}"));
    assert_eq!(raysteps(&["solve", "--digits", "0"]).status.code(), Some(2));
}

#[test]
fn pdf_output_is_a_pdf() {
    if !common::tool("pdflatex") {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let o = raysteps(&[
        "solve",
        "--format",
        "pdf",
        "-o",
        dir.path().to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let pdf = std::fs::read(dir.path().join("situation-a.pdf")).unwrap();
    assert!(pdf.starts_with(b"%PDF-"));
}
