//! The contract programs rely on (#41): an exit status for each kind of ending, the
//! manual page that lists them, shell completions and `--version`, all from the command
//! line's own definitions. The statuses are written here as the documented contract
//! (0, 1, 2, 3, 4, 70), not read from the code under test.

use crate::common::raysteps_command;

fn run(args: &[&str]) -> std::process::Output {
    raysteps_command().args(args).output().unwrap()
}

fn root() -> std::path::PathBuf {
    std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn each_kind_of_ending_has_its_own_exit_status() {
    let dir = tempfile::tempdir().unwrap();
    // 0: a correction written.
    assert_eq!(run(&["solve"]).status.code(), Some(0));
    // 1: a wrong answer (check).
    let answers = dir.path().join("answers.toml");
    std::fs::write(&answers, "t = 7\n").unwrap();
    let situation_a = root().join("examples/situation-a.toml");
    let o = run(&[
        "check",
        situation_a.to_str().unwrap(),
        answers.to_str().unwrap(),
    ]);
    assert_eq!(
        o.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    // 2: bad input, with its place.
    let bad = dir.path().join("bad.toml");
    std::fs::write(
        &bad,
        "[object]\nshape = \"sphere\"\n[ray]\norigin = [0, 0, 0]\ndirection = [0, 0, 0]\n",
    )
    .unwrap();
    let o = run(&["solve", bad.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("bad.toml:5:"),
        "{o:?}"
    );
    // 3: a limit: the CPU time, and a number too large for exact arithmetic.
    let o = run(&["--time-limit", "1", "accuracy", "--random", "100000"]);
    assert_eq!(
        o.status.code(),
        Some(3),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let roots: Vec<String> = [
        2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53, 59,
    ]
    .iter()
    .map(|p| format!("sqrt({p})"))
    .collect();
    let large = dir.path().join("large.toml");
    std::fs::write(
        &large,
        format!("[object]\nshape = \"sphere\"\n[ray]\norigin = [\"{}\", 0, 0]\ndirection = [-1, 0, 0]\n", roots.join("+")),
    )
    .unwrap();
    let o = run(&["solve", large.to_str().unwrap(), "--precision", "exact"]);
    assert_eq!(
        o.status.code(),
        Some(3),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    // 4: the environment: a folder that cannot be written.
    let o = run(&["solve", "-o", "/proc/raysteps-cannot-write-here/"]);
    assert_eq!(
        o.status.code(),
        Some(4),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
}

#[test]
fn the_manual_page_lists_the_commands_and_the_exit_statuses() {
    let o = run(&["man"]);
    assert!(o.status.success());
    let page = String::from_utf8(o.stdout).unwrap();
    assert!(
        page.starts_with(".ie") || page.contains(".TH raysteps"),
        "{page}"
    );
    for command in ["solve", "check", "variants", "completions"] {
        assert!(page.contains(command), "{command}");
    }
    let statuses = page
        .split(".SH \"EXIT STATUS\"")
        .nth(1)
        .expect("an EXIT STATUS section");
    for status in ["0", "1", "2", "3", "4", "70"] {
        assert!(
            statuses.contains(&format!(".TP\n{status}\n")),
            "{status}: {statuses}"
        );
    }
    // man reads it, where man is installed.
    if std::process::Command::new("man")
        .arg("--version")
        .output()
        .is_ok()
    {
        let file = tempfile::NamedTempFile::new().unwrap();
        std::fs::write(file.path(), &page).unwrap();
        let shown = std::process::Command::new("man")
            .args(["-l", file.path().to_str().unwrap()])
            .env("MANPAGER", "cat")
            .env("MANWIDTH", "80")
            .output()
            .unwrap();
        // A minimised system's man may be a stub that formats nothing: checked where it
        // formats a page.
        let text = String::from_utf8_lossy(&shown.stdout);
        if shown.status.success() && text.contains("raysteps") {
            assert!(
                text.contains("EXIT STATUS") && text.contains("A bug in raysteps"),
                "{text}"
            );
        }
    }
}

#[test]
fn completions_load_in_bash_and_are_made_for_each_shell() {
    for shell in ["bash", "zsh", "fish", "powershell", "elvish"] {
        let o = run(&["completions", shell]);
        assert!(o.status.success(), "{shell}");
        assert!(
            String::from_utf8_lossy(&o.stdout).contains("raysteps"),
            "{shell}"
        );
    }
    let script = tempfile::NamedTempFile::new().unwrap();
    std::fs::write(script.path(), run(&["completions", "bash"]).stdout).unwrap();
    // Loaded, the function completes the commands after `raysteps `.
    let test = format!(
        "source {} && COMP_WORDS=(raysteps so) COMP_CWORD=1 COMP_LINE='raysteps so' COMP_POINT=11 \
         && _raysteps raysteps so raysteps && printf '%s\\n' \"${{COMPREPLY[@]}}\"",
        script.path().display()
    );
    let o = std::process::Command::new("bash")
        .args(["-c", &test])
        .output()
        .unwrap();
    let words = String::from_utf8_lossy(&o.stdout);
    assert!(
        words.lines().any(|w| w == "solve"),
        "{words}{}",
        String::from_utf8_lossy(&o.stderr)
    );
}

#[test]
fn the_version_names_its_commit() {
    let o = run(&["--version"]);
    let text = String::from_utf8(o.stdout).unwrap();
    // `raysteps 0.1.0 (4d34eca 2026-12-25)`, or "unknown" built outside a clone.
    let inside = text
        .split('(')
        .nth(1)
        .and_then(|r| r.split(')').next())
        .unwrap();
    let commit = inside.split(' ').next().unwrap();
    assert!(
        commit == "unknown" || (commit.len() == 7 && commit.chars().all(|c| c.is_ascii_hexdigit())),
        "{text}"
    );
    if root().join(".git").exists() {
        assert_ne!(commit, "unknown", "{text}");
    }
}

#[test]
fn asked_for_json_an_error_is_json_on_standard_output() {
    let dir = tempfile::tempdir().unwrap();
    // A zero direction at line 5, column 13 of the file (`[0, 0, 0]` starts there).
    let bad = dir.path().join("bad.toml");
    std::fs::write(
        &bad,
        "[object]\nshape = \"sphere\"\n[ray]\norigin = [0, 0, 0]\ndirection = [0, 0, 0]\n",
    )
    .unwrap();
    let o = run(&[
        "solve",
        bad.to_str().unwrap(),
        "--format",
        "json",
        "--lang",
        "en",
    ]);
    assert_eq!(o.status.code(), Some(2));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["schema_version"], 1);
    let e = &v["error"];
    assert_eq!(e["kind"], "bad_input");
    assert_eq!(e["status"], 2);
    assert!(e["file"].as_str().unwrap().ends_with("bad.toml"), "{v}");
    assert_eq!(
        (e["line"].as_u64(), e["column"].as_u64()),
        (Some(5), Some(13)),
        "{v}"
    );
    assert!(
        e["message"].as_str().unwrap().contains("zero vector"),
        "{v}"
    );
    // The one sentence is still on standard error, for a person.
    assert!(String::from_utf8_lossy(&o.stderr).contains("bad.toml:5:13:"));
    // A limit, in check's JSON: the answers of a problem past exact arithmetic.
    let roots: Vec<String> = [
        2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53, 59,
    ]
    .iter()
    .map(|p| format!("sqrt({p})"))
    .collect();
    let large = dir.path().join("large.toml");
    std::fs::write(
        &large,
        format!("[object]\nshape = \"sphere\"\n[ray]\norigin = [\"{}\", 0, 0]\ndirection = [-1, 0, 0]\n", roots.join("+")),
    )
    .unwrap();
    let o = run(&[
        "solve",
        large.to_str().unwrap(),
        "--precision",
        "exact",
        "--format",
        "json",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(
        (v["error"]["kind"].as_str(), v["error"]["status"].as_u64()),
        (Some("limit"), Some(3)),
        "{v}"
    );
    // Not asked for JSON: nothing on standard output.
    let o = run(&["solve", bad.to_str().unwrap()]);
    assert!(o.stdout.is_empty());
}

/// A scene of `n` spheres in a row, each met by nothing in particular.
fn spheres(n: usize) -> String {
    let mut text = String::from("[ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n");
    for k in 0..n {
        text += &format!(
            "[[objects]]\nshape = \"sphere\"\ntranslate = [{}, 0, 0]\n",
            3 * k
        );
    }
    text
}

#[test]
fn a_file_past_what_raysteps_works_is_a_limit_not_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    // 33 objects, one past the 32 a scene holds: exit 3, at the 33rd object's line, and
    // JSON says "limit".
    let many = dir.path().join("many.toml");
    std::fs::write(&many, spheres(33)).unwrap();
    let o = run(&["solve", many.to_str().unwrap(), "--format", "json"]);
    assert_eq!(
        o.status.code(),
        Some(3),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["error"]["kind"], "limit");
    // The 33rd [[objects]] header is line 4 + 3·32 = 100.
    assert_eq!(v["error"]["line"], 100, "{v}");
    // 32 are worked.
    let enough = dir.path().join("enough.toml");
    std::fs::write(&enough, spheres(32)).unwrap();
    let o = run(&["solve", enough.to_str().unwrap(), "--precision", "f64"]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    // A file past 1 MiB: a limit too.
    let big = dir.path().join("big.toml");
    std::fs::write(&big, format!("# {}\n", "x".repeat(1 << 20))).unwrap();
    let o = run(&["solve", big.to_str().unwrap()]);
    assert_eq!(
        o.status.code(),
        Some(3),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
}

#[test]
fn every_file_written_is_said_unless_quiet() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let o = run(&["solve", "-o", out.to_str().unwrap(), "--lang", "en"]);
    assert!(o.status.success());
    let said = String::from_utf8_lossy(&o.stderr);
    for name in ["situation-a.md", "situation-a.png"] {
        assert!(
            said.lines()
                .any(|l| l.starts_with("raysteps: wrote ") && l.ends_with(name)),
            "{said}"
        );
    }
    let figure = dir.path().join("figure.png");
    let o = run(&["render", "-o", figure.to_str().unwrap(), "--lang", "en"]);
    assert!(o.status.success());
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("wrote "),
        "{o:?}"
    );
    // A single file has no manifest beside it.
    assert!(!dir.path().join(".raysteps-manifest.json").exists());
    // --quiet: nothing on standard error, the same files.
    let quiet = dir.path().join("quiet");
    let o = run(&["-q", "solve", "-o", quiet.to_str().unwrap()]);
    assert!(o.status.success());
    assert!(
        o.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(quiet.join("situation-a.md").exists());
    // Errors are still said.
    let o = run(&["--quiet", "solve", "/no/such/file.toml"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(!o.stderr.is_empty());
}

#[test]
fn a_misspelt_key_shape_step_or_example_is_met_with_what_it_meant() {
    let dir = tempfile::tempdir().unwrap();
    let file = |name: &str, text: &str| {
        let path = dir.path().join(name);
        std::fs::write(&path, text).unwrap();
        path.display().to_string()
    };
    let cases = [
        (
            file(
                "rya.toml",
                "[object]\nshape = \"sphere\"\n[rya]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n",
            ),
            "rya.toml:3:2: unknown key `rya` (did you mean `ray`?)",
        ),
        (
            file(
                "orign.toml",
                "[object]\nshape = \"sphere\"\n[ray]\norign = [0, 0, -5]\ndirection = [0, 0, 1]\n",
            ),
            "orign.toml:4:1: unknown key `orign` (did you mean `origin`?); the keys here are origin, direction",
        ),
        (
            file(
                "spher.toml",
                "[object]\nshape = \"spher\"\n[ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n",
            ),
            "spher.toml:2:9: unknown shape \"spher\" (did you mean `sphere`?)",
        ),
        (
            file(
                "scal.toml",
                "[object]\nshape = \"sphere\"\nscal = [1, 2, 3]\n[ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n",
            ),
            "scal.toml:3:1: unknown field `scal` (did you mean `scale`?)",
        ),
    ];
    for (path, said) in &cases {
        let o = run(&["solve", path, "--lang", "en"]);
        assert_eq!(o.status.code(), Some(2));
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert!(stderr.contains(said), "{stderr}");
    }
    let answers = file("answers.toml", "tt = 1\n");
    let situation_a = root().join("examples/situation-a.toml");
    let o = run(&[
        "check",
        situation_a.to_str().unwrap(),
        &answers,
        "--lang",
        "en",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("unknown step `tt` (did you mean `t`?)"),
        "{o:?}"
    );
    let o = run(&["example", "situation"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("`situation-a`"),
        "{o:?}"
    );
    // And nothing is suggested when nothing is near.
    let far = file(
        "far.toml",
        "[object]\nshape = \"teapot\"\n[ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n",
    );
    let o = run(&["solve", &far, "--lang", "en"]);
    assert!(
        !String::from_utf8_lossy(&o.stderr).contains("did you mean"),
        "{o:?}"
    );
}

#[test]
fn a_run_speaks_its_documents_language_and_counts_in_it() {
    // No --lang, no lang in the file, an English locale: the correction is French, and so
    // is the error.
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.toml");
    std::fs::write(
        &bad,
        "[object]\nshape = \"sphere\"\n[ray]\norigin = [0, 0]\ndirection = [0, 0, 1]\n",
    )
    .unwrap();
    let o = raysteps_command()
        .args(["solve", bad.to_str().unwrap()])
        .env("LC_ALL", "en_US.UTF-8")
        .output()
        .unwrap();
    let said = String::from_utf8_lossy(&o.stderr);
    // origin needs 3 numbers and has 2: French, and "2 trouvés" in the plural.
    assert!(said.contains("2 trouvés"), "{said}");
    // One number found: the singular in French ("1 trouvé"), and in English "found 1".
    std::fs::write(
        &bad,
        "[object]\nshape = \"sphere\"\n[ray]\norigin = [0]\ndirection = [0, 0, 1]\n",
    )
    .unwrap();
    let o = run(&["solve", bad.to_str().unwrap()]);
    let said = String::from_utf8_lossy(&o.stderr);
    assert!(
        said.contains("1 trouvé") && !said.contains("1 trouvés"),
        "{said}"
    );
    let o = run(&["solve", bad.to_str().unwrap(), "--lang", "en"]);
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("found 1"),
        "{o:?}"
    );
}
