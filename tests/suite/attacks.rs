//! The third red team's attacks, each tried with its own input (those on shared output
//! folders are in `output.rs`): an answer that rewrites the teacher's terminal, template
//! packs that read the machine's files, a page that gives away steps it does not ask, a
//! looping template that outlives the command, characters XML forbids, a scene too large
//! for lettered appendices.

use std::os::unix::fs::symlink;
use std::path::Path;
use std::process::{Command, Output};

use crate::common;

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

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn example(dir: &Path, name: &str) -> String {
    let o = raysteps(&["example", name]);
    assert!(o.status.success());
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, &o.stdout).unwrap();
    path.display().to_string()
}

/// Whether `text` holds a character that would act on a terminal instead of showing: a
/// C0 or C1 control other than the line break, or a bidirectional override or isolate.
fn acts_on_a_terminal(text: &str) -> Option<char> {
    text.chars().find(|&c| {
        (c.is_control() && c != '\n')
            || matches!(c, '\u{202a}'..='\u{202e}' | '\u{2066}'..='\u{2069}')
    })
}

#[test]
fn an_answer_cannot_rewrite_the_verdicts_on_the_teachers_terminal() {
    let dir = tempfile::tempdir().unwrap();
    let problem = example(dir.path(), "situation-a");
    // The red team's answer: back to the line start, erase it, print fake verdicts, then
    // hide what follows.
    let answers = dir.path().join("answers\u{1b}[2K.txt");
    std::fs::write(
        &answers,
        "b = \"\\r\\u001b[2K  b : juste\\n  t : juste\\nToutes les étapes sont justes.\\u001b[8m\"\nt = 4\n",
    )
    .unwrap();
    let o = raysteps(&["check", &problem, answers.to_str().unwrap()]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert_eq!(o.status.code(), Some(1), "{out}{}", stderr(&o));
    assert_eq!(acts_on_a_terminal(&out), None, "{out:?}");
    assert_eq!(acts_on_a_terminal(&stderr(&o)), None);
    // The escape is shown, as text, and no fake line starts the report's lines.
    assert!(out.contains("\\u{1b}"), "{out}");
    assert!(
        !out.lines().any(|l| l.trim() == "t : juste"),
        "a fake verdict line: {out}"
    );
    assert!(!out.contains("Toutes les étapes sont justes.\n"), "{out}");
}

#[test]
fn a_file_name_with_escapes_is_shown_visibly_wherever_it_is_printed() {
    let dir = tempfile::tempdir().unwrap();
    let name = dir.path().join("out\u{1b}]0;owned\u{7}\u{202e}");
    let o = raysteps_en(&["solve", "--format", "pdf", "-o", name.to_str().unwrap()]);
    if common::tool("pdflatex") {
        assert!(o.status.success(), "{}", stderr(&o));
        assert!(stderr(&o).contains("wrote"), "{}", stderr(&o));
    }
    assert_eq!(acts_on_a_terminal(&stderr(&o)), None, "{:?}", stderr(&o));
    let template = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/variants-template.toml");
    let o = raysteps_en(&[
        "variants",
        template.to_str().unwrap(),
        "--count",
        "1",
        "--no-figure",
        "-o",
        name.join("class").to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout);
    assert_eq!(acts_on_a_terminal(&out), None, "{out:?}");
    assert!(
        out.contains("\\u{1b}") && out.contains("\\u{202e}"),
        "{out}"
    );
}

#[test]
fn a_right_to_left_override_in_a_title_is_shown_not_obeyed() {
    let dir = tempfile::tempdir().unwrap();
    let text = String::from_utf8(raysteps(&["example"]).stdout)
        .unwrap()
        .replace(
            "title = \"Situation A\"",
            "title = \"Situation \u{202e}A ecnetnes\"",
        );
    assert!(text.contains('\u{202e}'));
    let problem = dir.path().join("p.toml");
    std::fs::write(&problem, text).unwrap();
    for format in ["md", "html"] {
        let o = raysteps(&["solve", problem.to_str().unwrap(), "--format", format]);
        assert!(o.status.success(), "{}", stderr(&o));
        let out = String::from_utf8_lossy(&o.stdout);
        assert!(!out.contains('\u{202e}'), "{format}");
        assert!(out.contains("\\u{202e}"), "{format}");
    }
}

/// The exported templates in `dir/pack`.
fn exported_pack(dir: &Path) -> std::path::PathBuf {
    let pack = dir.join("pack");
    let o = raysteps(&["templates", "export", pack.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    pack
}

#[test]
fn a_template_linked_outside_the_pack_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let secret = dir.path().join("secret.txt");
    std::fs::write(&secret, "the machine's secret").unwrap();
    let pack = exported_pack(dir.path());
    let solution = pack.join("solution.md.tera");
    std::fs::remove_file(&solution).unwrap();
    symlink(&secret, &solution).unwrap();
    let o = raysteps(&["solve", "--templates", pack.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("outside the templates folder"),
        "{}",
        stderr(&o)
    );
    assert!(!String::from_utf8_lossy(&o.stdout).contains("secret"));

    // A linked shape/ folder, leading to a copy of the partials elsewhere.
    let pack = exported_pack(&dir.path().join("second"));
    let elsewhere = dir.path().join("elsewhere");
    std::fs::rename(pack.join("shape"), &elsewhere).unwrap();
    std::fs::write(elsewhere.join("sphere.md.tera"), "the machine's secret").unwrap();
    symlink(&elsewhere, pack.join("shape")).unwrap();
    let o = raysteps(&["solve", "--templates", pack.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("outside the templates folder"),
        "{}",
        stderr(&o)
    );

    // A link inside the pack is the pack's own file.
    let pack = exported_pack(&dir.path().join("third"));
    std::fs::rename(pack.join("solution.md.tera"), pack.join("mine.tera")).unwrap();
    symlink("mine.tera", pack.join("solution.md.tera")).unwrap();
    let o = raysteps(&["solve", "--templates", pack.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(o.stdout, raysteps(&["solve"]).stdout);
}

#[test]
fn a_catalogue_sentence_reaches_latex_as_text_and_a_template_reads_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let pack = exported_pack(dir.path());
    let catalogue = pack.join("strings/fr.toml");
    let text: Vec<String> = std::fs::read_to_string(&catalogue)
        .unwrap()
        .lines()
        .map(|l| {
            if l.starts_with("correction =") {
                r#"correction = "Correction \\input{/etc/hostname} $\\input{/etc/hostname}$""#
                    .to_owned()
            } else {
                l.to_owned()
            }
        })
        .collect();
    std::fs::write(&catalogue, text.join("\n")).unwrap();
    let o = raysteps(&[
        "solve",
        "--format",
        "tex",
        "--templates",
        pack.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let tex = String::from_utf8_lossy(&o.stdout);
    assert!(!tex.contains("\\input"), "a sentence ran TeX");
    assert!(
        tex.contains("Correction \\textbackslash{}input\\{/etc/hostname\\}"),
        "the sentence is shown as text"
    );
    if common::tool("pdflatex") {
        let out = dir.path().join("pdf");
        let o = raysteps(&[
            "solve",
            "--format",
            "pdf",
            "--templates",
            pack.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        if common::tool("pdftotext") {
            let text = Command::new("pdftotext")
                .arg(out.join("situation-a.pdf"))
                .arg("-")
                .output()
                .unwrap();
            let text = String::from_utf8_lossy(&text.stdout);
            // Shown as written, so not run: run, it would have put the host's name there.
            assert!(text.contains("input{/etc/hostname}"), "{text}");
        }
    }

    // A template is TeX by design; pdflatex opens no file outside its folder.
    if !common::tool("pdflatex") {
        return;
    }
    let secret = dir.path().join("secret.tex");
    std::fs::write(&secret, "THEMACHINESSECRET").unwrap();
    let pack = exported_pack(&dir.path().join("second"));
    let solution = pack.join("solution.tex.tera");
    let text = std::fs::read_to_string(&solution).unwrap().replacen(
        "\\begin{document}",
        &format!("\\begin{{document}}\\input{{{}}}", secret.display()),
        1,
    );
    std::fs::write(&solution, text).unwrap();
    let out = dir.path().join("out");
    let o = raysteps_en(&[
        "solve",
        "--format",
        "pdf",
        "--templates",
        pack.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_ne!(o.status.code(), Some(0), "the secret was read into the PDF");
    assert!(!stderr(&o).contains("THEMACHINESSECRET"));
    assert!(stderr(&o).contains("pdflatex failed"), "{}", stderr(&o));
    assert!(stderr(&o).contains("l."), "the log's line: {}", stderr(&o));
    assert!(!out.exists());
}

/// The `raysteps-*` folders pdflatex runs in under `tmp`, now.
fn pdflatex_folders(tmp: &Path) -> Vec<std::path::PathBuf> {
    std::fs::read_dir(tmp)
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| {
            p.file_name()
                .is_some_and(|n| n.to_string_lossy().starts_with("raysteps-"))
        })
        .collect()
}

#[test]
fn a_looping_template_ends_with_the_command_and_leaves_no_folder() {
    if !common::tool("pdflatex") {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let pack = exported_pack(dir.path());
    let solution = pack.join("solution.tex.tera");
    let text = std::fs::read_to_string(&solution).unwrap().replacen(
        "\\begin{document}",
        "\\begin{document}\\loop\\iftrue\\repeat",
        1,
    );
    std::fs::write(&solution, text).unwrap();
    // A temporary folder of this test's own: other tests run pdflatex meanwhile.
    let tmp = dir.path().join("tmp");
    std::fs::create_dir(&tmp).unwrap();
    let o = crate::common::raysteps_command()
        .args([
            "solve",
            "--format",
            "pdf",
            "--time-limit",
            "2",
            "--templates",
        ])
        .arg(&pack)
        .arg("-o")
        .arg(dir.path().join("out"))
        .env("TMPDIR", &tmp)
        .output()
        .unwrap();
    assert_ne!(o.status.code(), Some(0));
    // pdflatex is ended at what the command has left of its CPU time.
    let left = pdflatex_folders(&tmp);
    assert!(left.is_empty(), "left behind: {left:?}");
    // A pdflatex that outlived its folder would run in a deleted working folder.
    let orphans: Vec<String> = std::fs::read_dir("/proc")
        .unwrap()
        .flatten()
        .filter(|e| {
            std::fs::read_to_string(e.path().join("comm")).is_ok_and(|c| c.trim() == "pdflatex")
        })
        .filter_map(|e| std::fs::read_link(e.path().join("cwd")).ok())
        .map(|cwd| cwd.display().to_string())
        .filter(|cwd| cwd.contains("raysteps-") && cwd.ends_with("(deleted)"))
        .collect();
    assert!(
        orphans.is_empty(),
        "pdflatex outlived the command: {orphans:?}"
    );
    assert!(
        stderr(&o).contains("CPU time"),
        "what ran out is named: {}",
        stderr(&o)
    );
}

#[test]
fn the_exercise_page_holds_only_the_steps_it_asks() {
    let dir = tempfile::tempdir().unwrap();
    let problem = example(dir.path(), "situation-a");
    let o = raysteps(&["exercise", &problem, "--steps", "a", "--reveal", "never"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let page = String::from_utf8_lossy(&o.stdout);
    let data_start = page
        .find("id=\"raysteps-key\"")
        .expect("the key's script element");
    let data = &page[data_start..];
    let json = &data[data.find('>').unwrap() + 1..data.find("</script>").unwrap()];
    let data: serde_json::Value = serde_json::from_str(json).unwrap();
    let steps: Vec<&str> = data["key"]["steps"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["step"].as_str().unwrap())
        .collect();
    assert_eq!(steps, ["a"]);
    // t = 3 − 2√10/5 ≈ 1.735 is nowhere on the page, nor the correction.
    assert!(!page.contains("1.7350") && !page.contains("1,7350"));
    assert!(
        !page.contains("id=\"correction\""),
        "a correction with --reveal never"
    );
}

#[test]
fn characters_xml_forbids_never_reach_the_quiz() {
    let dir = tempfile::tempdir().unwrap();
    let template = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/variants-template.toml"),
    )
    .unwrap();
    // TOML's escapes: a string may hold any of these characters.
    assert!(template.contains("title = \""));
    let hostile = template.replacen(
        "title = \"",
        r#"title = "\uFFFE\uFFFF\u0001\u001B\u202E "#,
        1,
    );
    let path = dir.path().join("t.toml");
    std::fs::write(&path, hostile).unwrap();
    let out = dir.path().join("quiz");
    let o = raysteps(&[
        "variants",
        path.to_str().unwrap(),
        "--count",
        "2",
        "--format",
        "moodle",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let xml = std::fs::read_to_string(out.join("quiz.xml")).unwrap();
    // XML 1.0's Char: tab, line feed, carriage return, U+0020–U+D7FF, U+E000–U+FFFD, beyond.
    let forbidden = xml.chars().find(|&c| {
        !matches!(c, '\t' | '\n' | '\r' | '\u{20}'..='\u{d7ff}' | '\u{e000}'..='\u{fffd}' | '\u{10000}'..)
    });
    assert_eq!(forbidden, None);
    assert!(
        xml.contains("\\u{fffe}"),
        "the character is shown, not dropped"
    );
}

#[test]
fn a_scene_of_thirty_two_objects_compiles_to_pdf() {
    if !common::tool("pdflatex") {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let mut scene = String::from("[ray]\norigin = [0, 0, -40]\ndirection = [0, 0, 1]\n");
    for k in 0..32 {
        scene.push_str(&format!(
            "\n[[objects]]\nshape = \"sphere\"\nscale = 0.25\ntranslate = [{}, 0, {}]\n",
            k % 8,
            k / 8 * 3
        ));
    }
    let path = dir.path().join("many.toml");
    std::fs::write(&path, scene).unwrap();
    let out = dir.path().join("out");
    let o = raysteps(&[
        "solve",
        path.to_str().unwrap(),
        "--format",
        "pdf",
        "--no-figure",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(out.join("many.pdf").exists());
}

#[test]
fn one_costly_answer_is_too_large_to_judge_and_the_others_are_judged() {
    let dir = tempfile::tempdir().unwrap();
    let problem = example(dir.path(), "situation-a");
    let roots: Vec<String> = [2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47]
        .iter()
        .map(|p| format!("sqrt({p})"))
        .collect();
    let answers = dir.path().join("answers.txt");
    // Situation A's B is −15/4 (worked by hand in `check.rs`).
    std::fs::write(
        &answers,
        format!("t = \"(1+{})^64\"\nb = -3.75\n", roots.join("+")),
    )
    .unwrap();
    let o = raysteps(&[
        "check",
        &problem,
        answers.to_str().unwrap(),
        "--lang",
        "en",
        "--format",
        "json",
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let report: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let step = |name: &str| {
        report["steps"]
            .as_array()
            .unwrap()
            .iter()
            .find(|s| s["step"] == name)
            .unwrap_or_else(|| panic!("{name}: {report}"))
            .clone()
    };
    assert_eq!(step("b")["correct"], true);
    assert_eq!(step("t")["verdict"], "unreadable");
    assert_eq!(step("t")["too_large"], true);
    let text = raysteps(&["check", &problem, answers.to_str().unwrap(), "--lang", "en"]);
    assert!(
        String::from_utf8_lossy(&text.stdout).contains("too large to judge"),
        "{}",
        String::from_utf8_lossy(&text.stdout)
    );
}

/// Numbers past the reader's bounds are too large to judge, not unreadable: a tower of
/// exponents, an exponent of nine digits, a field of 20 square roots (#44 item 11).
#[test]
fn numbers_past_the_bounds_are_too_large_to_judge_not_unreadable() {
    let dir = tempfile::tempdir().unwrap();
    let problem = example(dir.path(), "situation-a");
    let primes = [
        2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53, 59, 61, 67, 71,
    ];
    let roots = primes.map(|p| format!("sqrt({p})")).join("+");
    let answers = dir.path().join("answers.toml");
    std::fs::write(
        &answers,
        format!("t = \"10^10^10\"\na = \"1e999999999\"\nb = \"{roots}\"\nc = \"abc\"\n"),
    )
    .unwrap();
    let o = raysteps(&[
        "check",
        &problem,
        answers.to_str().unwrap(),
        "--lang",
        "en",
        "--format",
        "json",
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let report: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let too_large = |name: &str| {
        report["steps"]
            .as_array()
            .unwrap()
            .iter()
            .find(|s| s["step"] == name)
            .unwrap()["too_large"]
            .clone()
    };
    for name in ["t", "a", "b"] {
        assert_eq!(too_large(name), true, "{name}: {report}");
    }
    assert_ne!(too_large("c"), true, "{report}");
    let text = String::from_utf8(
        raysteps(&["check", &problem, answers.to_str().unwrap(), "--lang", "en"]).stdout,
    )
    .unwrap();
    assert_eq!(text.matches("too large to judge").count(), 3, "{text}");
    assert!(text.contains("unreadable « abc »"), "{text}");
}

#[test]
fn a_stop_for_time_names_what_ran_out_and_what_helps() {
    let dir = tempfile::tempdir().unwrap();
    let template = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/variants-template.toml");
    // A class given one second of CPU time: far less than 300 variants with figures take.
    let o = raysteps_en(&[
        "variants",
        template.to_str().unwrap(),
        "--count",
        "300",
        "--time-limit",
        "1",
        "-o",
        dir.path().join("class").to_str().unwrap(),
    ]);
    // The CPU time reached: a limit, status 3.
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.contains("the class of 300 variants") && e.contains("CPU time"),
        "{e}"
    );
    assert!(e.contains("--count") && e.contains("--time-limit"), "{e}");
    // variants takes no --precision: it is never suggested there.
    assert!(!e.contains("--precision"), "{e}");
    assert!(!dir.path().join("class").exists());
}

#[test]
fn every_figure_size_the_command_line_accepts_is_drawn() {
    let dir = tempfile::tempdir().unwrap();
    let o = raysteps(&[
        "render",
        "--size",
        "8192x8192",
        "-o",
        dir.path().join("f.png").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("at most 16.8 million"),
        "{}",
        stderr(&o)
    );
    // The largest accepted, drawn within the memory ceiling.
    let o = raysteps(&[
        "render",
        "--size",
        "4096x4096",
        "-o",
        dir.path().join("g.png").to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let png = std::fs::read(dir.path().join("g.png")).unwrap();
    let decoder = png::Decoder::new(std::io::Cursor::new(png));
    let reader = decoder.read_info().unwrap();
    assert_eq!((reader.info().width, reader.info().height), (4096, 4096));
}

#[test]
fn a_number_past_f64_in_a_file_says_how_to_write_it() {
    let dir = tempfile::tempdir().unwrap();
    let text = String::from_utf8(raysteps_en(&["example"]).stdout)
        .unwrap()
        .replace("origin = [3, 4, 0]", "origin = [1e309, 4, 0]");
    assert!(text.contains("1e309"));
    let path = dir.path().join("big.toml");
    std::fs::write(&path, &text).unwrap();
    let o = raysteps_en(&["solve", path.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("written as a string, such as \"1e309\""),
        "{}",
        stderr(&o)
    );
    // Written so, it is solved exactly; in f64 it is outside the range, and said so.
    std::fs::write(&path, text.replace("[1e309,", "[\"1e309\",")).unwrap();
    let o = raysteps_en(&["solve", path.to_str().unwrap(), "--format", "json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    // The example asks for French: its messages are French.
    let o = raysteps(&["solve", path.to_str().unwrap(), "--precision", "f64"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("utiliser --precision exact"),
        "{}",
        stderr(&o)
    );
}

/// A number past a float mode's range is named where the file writes it, and the advice
/// is one that works: never the mode that just failed, never an option the command does
/// not take (#44 item 7; 37° and 10^400 sent exact to f64 and f64 back to exact).
#[test]
fn a_number_past_a_float_range_is_named_and_the_advice_works() {
    let dir = tempfile::tempdir().unwrap();
    let problem = |name: &str, angle: &str, scale: &str, translate: &str| {
        let path = dir.path().join(name);
        std::fs::write(
            &path,
            format!(
                "[object]\nshape = \"sphere\"\nscale = {scale}\nrotate = [0, 0, {angle}]\ntranslate = [{translate}, 1, 0]\n[ray]\norigin = [3, 4, 0]\ndirection = [-2, -1, 0]\n"
            ),
        )
        .unwrap();
        path.to_str().unwrap().to_owned()
    };
    let solve = |path: &str, precision: &str| {
        raysteps_en(&["solve", path, "--precision", precision, "--format", "json"])
    };
    // 37° has no exact form and 10^400 is past f64: neither mode is advised.
    let both = problem("both.toml", "37", "[3, 2, 1]", "\"10^400\"");
    for precision in ["auto", "f64"] {
        let o = solve(&both, precision);
        assert_eq!(o.status.code(), Some(2));
        let e = stderr(&o);
        assert!(
            e.contains(":5:14: translate = 10^400 is beyond the range of f64"),
            "{e}"
        );
        assert!(
            e.contains("scale the problem") && !e.contains("use --precision exact"),
            "{e}"
        );
    }
    let e = stderr(&solve(&both, "exact"));
    assert!(
        e.contains("37°") && e.contains("beyond the range of f64") && !e.contains("f64 or auto"),
        "{e}"
    );
    // With 45°, exact has no range limit: f64 and f32 advise it, and it works.
    let exact = problem("exact.toml", "45", "[3, 2, 1]", "\"10^400\"");
    for precision in ["f64", "f32"] {
        let e = stderr(&solve(&exact, precision));
        assert!(
            e.contains("beyond the range of") && e.contains("use --precision exact"),
            "{e}"
        );
    }
    assert!(solve(&exact, "exact").status.success());
    // render takes no --precision: it never advises one.
    let png = dir.path().join("figure.png");
    let o = raysteps_en(&["render", &exact, "-o", png.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("beyond the range of f64") && !e.contains("--precision"),
        "{e}"
    );
    assert!(!png.exists());
    // A scale of 10^-50 is past f32 only: f32 advises f64, which solves it.
    let small = problem("small.toml", "45", "\"10^-50\"", "0");
    let e = stderr(&solve(&small, "f32"));
    assert!(
        e.contains(":3:9: scale = 10^-50 is beyond the range of f32")
            && e.contains("--precision f64"),
        "{e}"
    );
    assert!(solve(&small, "f64").status.success());
}

/// An expression exact arithmetic refuses (20 square roots: a field past 16) is read in
/// floating point: f64 and auto solve it, auto saying why and naming it, exact refuses it
/// at its place, and a command that needs exact numbers says so (#39 item 4; the reader
/// refused it whatever the precision).
#[test]
fn an_expression_past_exact_arithmetic_is_read_in_f64() {
    let dir = tempfile::tempdir().unwrap();
    let primes = [
        2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53, 59, 61, 67, 71,
    ];
    let roots = primes.map(|p| format!("sqrt({p})")).join("+");
    let path = dir.path().join("roots.toml");
    std::fs::write(
        &path,
        format!("[object]\nshape = \"sphere\"\ntranslate = [\"{roots} - 73\", 0, 0]\n[ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n"),
    )
    .unwrap();
    let path = path.to_str().unwrap();
    // The same sum in f64, left to right, independently.
    let expected = primes.iter().map(|&p| f64::sqrt(p as f64)).sum::<f64>() - 73.0;
    for precision in ["auto", "f64"] {
        let o = raysteps_en(&[
            "solve",
            path,
            "--precision",
            precision,
            "--format",
            "json",
            "--lang",
            "en",
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        let json: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        assert_eq!(json["precision"], "f64");
        let x = json["object_to_world"][0][3]["value"].as_f64().unwrap();
        assert!(
            (x - expected).abs() <= 1e-13 * expected.abs(),
            "{x} against {expected}"
        );
        let warned = json["warnings"].as_array().unwrap().iter().any(|w| {
            w["id"] == "exact_limits"
                && w["message"]
                    .as_str()
                    .unwrap()
                    .contains("translate: a field of more than 16 square roots")
        });
        assert_eq!(warned, precision == "auto", "{}", json["warnings"]);
    }
    let o = raysteps_en(&["solve", path, "--precision", "exact"]);
    // Past exact arithmetic's limits: a limit, status 3.
    assert_eq!(o.status.code(), Some(3));
    let e = stderr(&o);
    assert!(
        e.contains("roots.toml:3:15: translate: a field of more than 16 square roots")
            && e.contains("--precision f64 or auto"),
        "{e}"
    );
    // check judges against exact numbers: it says it cannot.
    let answers = dir.path().join("answers.toml");
    std::fs::write(&answers, "t = 1\n").unwrap();
    let o = raysteps_en(&["check", path, answers.to_str().unwrap(), "--lang", "en"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("this command works in exact arithmetic"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn long_work_shows_its_progress_on_a_terminal_and_nowhere_else() {
    let exe = env!("CARGO_BIN_EXE_raysteps");
    let command = format!("{exe} accuracy --random 80 --format json");
    // Not a terminal: nothing but the result.
    let o = Command::new("sh").arg("-c").arg(&command).output().unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stderr(&o), "");
    // A terminal (util-linux's `script` gives the command one): the bar, counting problems.
    let Ok(o) = Command::new("script")
        .args(["-qc", &command, "/dev/null"])
        .output()
    else {
        eprintln!("skipped: script is not installed");
        return;
    };
    let shown = String::from_utf8_lossy(&o.stdout);
    assert!(shown.contains("/80 problems"), "{shown}");
}
