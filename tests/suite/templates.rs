//! A teacher's own templates and catalogues, the display options, and the PDF output,
//! through the command line.

use crate::common;

use std::process::Output;

fn raysteps(args: &[&str]) -> Output {
    crate::common::raysteps_command()
        .args(args)
        .output()
        .unwrap()
}

/// `raysteps` with its messages in English (`common::english`).
fn raysteps_en(args: &[&str]) -> Output {
    raysteps(&crate::common::english(args))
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
    let o = raysteps_en(&["solve", "--templates", dir.path().to_str().unwrap()]);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    // One line, as a compiler's: the file, where the unclosed `if` ran out (the end of its
    // four lines), what is wrong and what to do.
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(!err.contains("\\u{a}"), "{err}");
    assert!(err.contains("solution.md.tera:5:1: "), "{err}");
    assert!(err.contains("correct the template"), "{err}");
    // A variable the context does not have.
    std::fs::write(
        dir.path().join("solution.md.tera"),
        "{{ no_such_value.tex }}\n",
    )
    .unwrap();
    let o = raysteps_en(&["solve", "--templates", dir.path().to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let err = text(&o.stderr);
    assert!(err.contains("solution.md.tera:1:4: "), "{err}");
    assert!(err.contains("no_such_value"), "{err}");
    // An error in a template the correction includes names that template's file.
    std::fs::write(
        dir.path().join("solution.md.tera"),
        "{% include \"statement.md\" %}\n",
    )
    .unwrap();
    std::fs::write(dir.path().join("statement.md.tera"), "ok\n{{ nope.x }}\n").unwrap();
    let o = raysteps_en(&["solve", "--templates", dir.path().to_str().unwrap()]);
    let err = text(&o.stderr);
    assert!(err.contains("statement.md.tera:2:4: "), "{err}");
}

/// A teacher's template that does not end is named when the time or the memory runs out,
/// in the problem's language, never "exact arithmetic" (#44 item 6); nothing is written.
#[test]
fn a_templates_endless_loop_is_named_when_a_limit_stops_it() {
    let dir = tempfile::tempdir().unwrap();
    let folder = dir.path().join("mine");
    std::fs::create_dir(&folder).unwrap();
    let template = folder.join("solution.md.tera");
    let out = dir.path().join("out");
    let run = |lang: &str, seconds: &str| {
        raysteps(&[
            "solve",
            "--templates",
            folder.to_str().unwrap(),
            "--lang",
            lang,
            "--time-limit",
            seconds,
            "-o",
            out.to_str().unwrap(),
        ])
    };
    // 10^10 turns: the time limit.
    std::fs::write(
        &template,
        "{% for i in range(end=100000) %}{% for j in range(end=100000) %}{% endfor %}{% endfor %}",
    )
    .unwrap();
    let o = run("en", "1");
    // The CPU time reached: a limit, status 3.
    assert_eq!(o.status.code(), Some(3));
    let e = text(&o.stderr);
    assert!(
        e.contains("the template ") && e.contains("solution.md.tera did not finish within 1 s"),
        "{e}"
    );
    assert!(
        e.contains("a loop that does not end") && !e.contains("exact"),
        "{e}"
    );
    let o = run("fr", "1");
    assert!(
        text(&o.stderr).contains("le gabarit "),
        "{}",
        text(&o.stderr)
    );
    // 10^10 lines of text: the memory.
    std::fs::write(
        &template,
        "{% for i in range(end=100000) %}{% for j in range(end=100000) %}a line of text that grows{% endfor %}{% endfor %}",
    )
    .unwrap();
    let o = run("en", "120");
    // The memory ceiling reached: a limit, status 3.
    assert_eq!(o.status.code(), Some(3));
    let e = text(&o.stderr);
    assert!(
        e.contains("solution.md.tera needs more than 1024 MiB of memory"),
        "{e}"
    );
    assert!(!e.contains("exact"), "{e}");
    assert!(!out.exists() || std::fs::read_dir(&out).unwrap().next().is_none());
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

#[test]
fn only_the_templates_a_document_uses_are_compiled() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().to_str().unwrap();
    // A scene's template that does not compile (line 2 opens a block it never closes).
    std::fs::write(
        dir.path().join("scene.md.tera"),
        "# Scene\n{% for o in objects %}\n",
    )
    .unwrap();
    // A one-object correction does not use it: it is not compiled, and not in the way.
    let one = raysteps(&["solve", "--templates", d]);
    assert!(one.status.success(), "{}", text(&one.stderr));
    assert_eq!(text(&one.stdout), text(&raysteps(&["solve"]).stdout));
    // A scene's correction uses it: the error names it.
    let scene = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/scene.toml");
    let o = raysteps(&["solve", scene, "--templates", d]);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("scene.md.tera"), "{err}");
}

#[test]
fn a_teachers_template_is_compiled_with_the_ones_it_includes() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().to_str().unwrap();
    // The correction includes the statement, which the folder replaces too, and a shape's
    // partial the built-in one.
    std::fs::write(
        dir.path().join("solution.md.tera"),
        "{%- include \"statement.md\" -%}\n[{{ shape_text.intersection | length > 0 }}]\n",
    )
    .unwrap();
    std::fs::write(
        dir.path().join("statement.md.tera"),
        "Statement of my own.\n",
    )
    .unwrap();
    let o = raysteps(&["solve", "--templates", d]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_eq!(text(&o.stdout), "Statement of my own.\n[true]\n");
}

#[test]
fn a_teachers_catalogue_must_have_every_sentence_and_be_toml() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().to_str().unwrap();
    raysteps(&["templates", "export", d]);
    let en = dir.path().join("strings/en.toml");
    // Two keys left out: the correction's answer heading and the figure's ray label, which
    // would have printed nothing. (A JSON solve prints no sentence and reads no catalogue.)
    let kept: String = std::fs::read_to_string(&en)
        .unwrap()
        .lines()
        .filter(|l| !l.starts_with("answer = ") && !l.starts_with("figure_ray = "))
        .map(|l| format!("{l}\n"))
        .collect();
    std::fs::write(&en, kept).unwrap();
    for format in ["md", "html", "tex"] {
        let o = raysteps(&[
            "solve",
            "--lang",
            "en",
            "--format",
            format,
            "--templates",
            d,
        ]);
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{format}: {err}");
        assert!(o.stdout.is_empty(), "{format}");
        assert!(
            err.contains("strings/en.toml: no sentence for `answer`, `figure_ray`; add them"),
            "{format}: {err}"
        );
    }
    // The other language's catalogue is the exported one, whole.
    assert!(
        raysteps(&["solve", "--lang", "fr", "--templates", d])
            .status
            .success()
    );
    // Not TOML: the line, and the column where the unclosed string's `"` is missing (just
    // past `answer = "Answer`, 16 characters).
    std::fs::write(&en, "title = \"x\"\nanswer = \"Answer\n").unwrap();
    let err = text(&raysteps(&["solve", "--lang", "en", "--templates", d]).stderr);
    assert!(err.contains("strings/en.toml:2:17: "), "{err}");
    assert!(err.contains("`key = \"sentence\"` lines"), "{err}");
}

#[test]
fn a_class_from_exported_templates_is_the_built_in_class() {
    // The exported folder's templates, compiled once for the whole class, write the same
    // sheet, key and variants as the built-in ones.
    let dir = tempfile::tempdir().unwrap();
    let folder = dir.path().join("templates");
    let f = folder.to_str().unwrap();
    raysteps(&["templates", "export", f]);
    let template = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/variants-template.toml"
    );
    let class = |out: &str, extra: &[&str]| {
        let out = dir.path().join(out);
        let mut args = vec![
            "variants",
            template,
            "--count",
            "6",
            "--seed",
            "4",
            "--no-figure",
        ];
        args.extend_from_slice(extra);
        args.extend_from_slice(&["-o", out.to_str().unwrap()]);
        let o = raysteps(&args);
        assert!(o.status.success(), "{}", text(&o.stderr));
        let mut files: Vec<(String, Vec<u8>)> = std::fs::read_dir(&out)
            .unwrap()
            .flatten()
            .map(|e| {
                (
                    e.file_name().to_string_lossy().into_owned(),
                    std::fs::read(e.path()).unwrap(),
                )
            })
            .collect();
        files.sort();
        files
    };
    let built_in = class("built-in", &[]);
    // Six variants, the sheet, the key and the manifest.
    assert_eq!(built_in.len(), 9);
    assert_eq!(class("exported", &["--templates", f]), built_in);
    // In LaTeX a teacher's sentences are made text (no sentence runs TeX): the built-in
    // ones, exported, are unchanged by it.
    assert_eq!(
        class("exported-tex", &["--templates", f, "--format", "tex"]),
        class("built-in-tex", &["--format", "tex"])
    );
    let list = raysteps(&["example", "--list"]);
    for name in text(&list.stdout).lines() {
        let problem = dir.path().join(format!("{name}.toml"));
        std::fs::write(&problem, raysteps(&["example", name]).stdout).unwrap();
        let p = problem.to_str().unwrap();
        let built_in = raysteps(&["solve", p, "--format", "tex", "--no-figure"]);
        let exported = raysteps(&[
            "solve",
            p,
            "--format",
            "tex",
            "--no-figure",
            "--templates",
            f,
        ]);
        assert!(
            built_in.status.success(),
            "{name}: {}",
            text(&built_in.stderr)
        );
        assert_eq!(text(&exported.stdout), text(&built_in.stdout), "{name}");
    }
}

#[test]
fn templates_that_include_each_other_are_an_error_not_a_hang() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("solution.md.tera"),
        "{% include \"statement.md\" %}\n",
    )
    .unwrap();
    std::fs::write(
        dir.path().join("statement.md.tera"),
        "{% include \"solution.md\" %}\n",
    )
    .unwrap();
    let o = raysteps(&["solve", "--templates", dir.path().to_str().unwrap()]);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("solution.md.tera: "), "{err}");
    assert!(
        err.contains("\"solution.md\" includes \"statement.md\" includes \"solution.md\" again"),
        "{err}"
    );
}
