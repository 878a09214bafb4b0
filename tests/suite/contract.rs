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
    let o = run(&["solve", bad.to_str().unwrap(), "--format", "json"]);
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
