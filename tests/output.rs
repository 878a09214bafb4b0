//! How raysteps writes its files, tried as an attacker sharing the folder and as an
//! unlucky user would: planted symbolic links are never followed, an existing file is
//! replaced only with `--force`, an input never, parallel runs all succeed, and a killed
//! run or a full disk leaves the old set of files or the new one, never a mix.

use std::collections::BTreeMap;
use std::os::unix::fs::symlink;
use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::Duration;

fn raysteps(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_raysteps"))
        .args(args)
        .output()
        .unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn template() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/variants-template.toml")
        .display()
        .to_string()
}

/// `variants` on the example template: 300 variants of `seed` into `out`, without the
/// key's figures (what is tested is how a set is published, and 300 figures in a debug
/// build would take most of a minute a run).
fn class_args<'a>(seed: &'a str, out: &'a str, force: bool) -> Vec<String> {
    let mut args: Vec<String> = [
        "variants",
        &template(),
        "--count",
        "300",
        "--seed",
        seed,
        "-o",
        out,
        "--no-figure",
    ]
    .map(str::to_owned)
    .to_vec();
    if force {
        args.push("--force".into());
    }
    args
}

fn run_class(seed: &str, out: &str, force: bool) {
    let args = class_args(seed, out, force);
    let o = raysteps(&args.iter().map(String::as_str).collect::<Vec<_>>());
    assert!(o.status.success(), "{}", stderr(&o));
}

/// Every file under `dir` (hidden ones too) with its bytes.
fn contents(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    let mut out = BTreeMap::new();
    if let Ok(entries) = std::fs::read_dir(dir) {
        for e in entries.flatten() {
            let name = e.file_name().to_string_lossy().into_owned();
            if e.file_type().unwrap().is_dir() {
                for (k, v) in contents(&e.path()) {
                    out.insert(format!("{name}/{k}"), v);
                }
            } else {
                out.insert(name, std::fs::read(e.path()).unwrap_or_default());
            }
        }
    }
    out
}

#[test]
fn a_planted_symlink_is_refused_and_never_followed() {
    let dir = tempfile::tempdir().unwrap();
    let victim = dir.path().join("victim.txt");
    std::fs::write(&victim, "precious").unwrap();
    let shared = dir.path().join("shared");
    std::fs::create_dir(&shared).unwrap();
    // At the target's name, and at the names a predictable writer would use.
    for name in [
        "sheet.md",
        ".sheet.md.tmp",
        ".key.md.tmp",
        ".variant-01.toml.tmp",
    ] {
        symlink(&victim, shared.join(name)).unwrap();
    }
    let s = shared.to_str().unwrap();
    let args = [
        "variants",
        &template(),
        "--count",
        "2",
        "--seed",
        "1",
        "-o",
        s,
    ];
    let o = raysteps(&args);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("sheet.md already exists; use --force"),
        "{}",
        stderr(&o)
    );
    assert_eq!(std::fs::read_to_string(&victim).unwrap(), "precious");
    assert!(!shared.join("key.md").exists(), "a partial set was written");

    // With --force the link itself is replaced; what it pointed to is untouched.
    let mut forced = args.to_vec();
    forced.push("--force");
    let o = raysteps(&forced);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&victim).unwrap(), "precious");
    let sheet = std::fs::symlink_metadata(shared.join("sheet.md")).unwrap();
    assert!(sheet.file_type().is_file(), "sheet.md is still a link");
    assert!(
        std::fs::read_to_string(shared.join("sheet.md"))
            .unwrap()
            .contains("Exercice 1")
    );
}

#[test]
fn a_dangling_symlink_counts_as_an_existing_file() {
    let dir = tempfile::tempdir().unwrap();
    symlink(
        dir.path().join("nowhere"),
        dir.path().join("situation-a.md"),
    )
    .unwrap();
    let o = raysteps(&["solve", "-o", dir.path().to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("already exists"));
    assert!(!dir.path().join("nowhere").exists());
}

#[test]
fn an_input_is_never_overwritten_even_with_force() {
    let dir = tempfile::tempdir().unwrap();
    // A problem file named like the document it would produce.
    let problem = dir.path().join("exercise.md");
    let text = raysteps(&["example"]).stdout;
    std::fs::write(&problem, &text).unwrap();
    let o = raysteps(&[
        "solve",
        problem.to_str().unwrap(),
        "-o",
        dir.path().to_str().unwrap(),
        "--force",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("is an input of this command"),
        "{}",
        stderr(&o)
    );
    assert_eq!(std::fs::read(&problem).unwrap(), text);
}

#[test]
fn output_naming_a_file_is_a_usage_error() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("notes.txt");
    std::fs::write(&file, "x").unwrap();
    let o = raysteps(&["solve", "-o", file.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("is a file, not a folder"),
        "{}",
        stderr(&o)
    );
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "x");
}

#[test]
fn parallel_runs_into_one_folder_all_succeed() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let children: Vec<_> = (0..8)
        .map(|_| {
            Command::new(env!("CARGO_BIN_EXE_raysteps"))
                .args(["solve", "--format", "html", "--force", "-o"])
                .arg(&out)
                .stderr(Stdio::piped())
                .spawn()
                .unwrap()
        })
        .collect();
    for child in children {
        let o = child.wait_with_output().unwrap();
        assert!(o.status.success(), "{}", stderr(&o));
    }
    let files = contents(&out);
    assert_eq!(files.keys().collect::<Vec<_>>(), ["situation-a.html"]);
    let expected = raysteps(&["solve", "--format", "html"]).stdout;
    assert_eq!(files["situation-a.html"], expected);
}

/// The class folder after `variants --seed SEED` (302 files), made once.
fn reference(seed: &str, dir: &Path) -> BTreeMap<String, Vec<u8>> {
    let out = dir.join(format!("ref-{seed}"));
    run_class(seed, out.to_str().unwrap(), false);
    contents(&out)
}

#[test]
fn a_killed_run_leaves_the_old_set_or_the_new_one() {
    let dir = tempfile::tempdir().unwrap();
    let old = reference("1", dir.path());
    let new = reference("2", dir.path());
    assert_eq!(old.len(), 302);
    let class = dir.path().join("class");
    let c = class.to_str().unwrap();
    // Kills spread over the run: during the solving, the staging and the renames.
    for (k, wait_ms) in [0u64, 50, 200, 400, 600, 800, 1000, 1200, 1400, 1600, 2000]
        .into_iter()
        .enumerate()
    {
        // Every other try starts from the old set (published with --force), else from none.
        let from_old = k % 2 == 1;
        let _ = std::fs::remove_dir_all(&class);
        if from_old {
            run_class("1", c, false);
        }
        let mut child = Command::new(env!("CARGO_BIN_EXE_raysteps"))
            .args(class_args("2", c, true))
            .stdout(Stdio::null())
            .spawn()
            .unwrap();
        std::thread::sleep(Duration::from_millis(wait_ms));
        let _ = child.kill();
        let _ = child.wait();
        let visible: BTreeMap<_, _> = contents(&class)
            .into_iter()
            .filter(|(name, _)| !name.starts_with(".raysteps-staging-"))
            .collect();
        let none = visible.is_empty() && !from_old;
        assert!(
            none || visible == old || visible == new,
            "killed after {wait_ms} ms: a mix of {} files",
            visible.len()
        );
        // The next run finds no half-written set in its way, and leaves no staging folder.
        run_class("2", c, true);
        assert_eq!(contents(&class), new, "after the rerun");
        let strays: Vec<_> = std::fs::read_dir(dir.path())
            .unwrap()
            .flatten()
            .filter(|e| {
                e.file_name()
                    .to_string_lossy()
                    .starts_with(".raysteps-staging-")
            })
            .collect();
        assert!(
            strays.is_empty(),
            "killed after {wait_ms} ms: stray staging folders beside the class"
        );
    }
}

#[test]
fn a_full_disk_leaves_the_old_files() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let o = raysteps(&["solve", "--lang", "en", "-o", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let before = contents(&out);
    assert_eq!(before.len(), 2, "{:?}", before.keys());
    // A 16 KiB limit on any file written: the document fits, the figure does not.
    let script = format!(
        "trap '' XFSZ; ulimit -f 16; exec {} solve --lang fr --force -o {}",
        env!("CARGO_BIN_EXE_raysteps"),
        out.display()
    );
    let o = Command::new("sh").arg("-c").arg(&script).output().unwrap();
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("cannot write"), "{}", stderr(&o));
    assert_eq!(contents(&out), before, "the old set was changed");
}
