//! How raysteps writes its files, tried as an attacker sharing the folder and as an
//! unlucky user would: planted symbolic links are never followed, an existing file is
//! replaced only with `--force`, an input never, parallel runs all succeed, and a killed
//! run or a full disk leaves the old set of files or the new one, never a mix.

use std::collections::BTreeMap;
use std::os::unix::fs::symlink;
use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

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

/// `variants` on the example template: 20 variants of `seed` into `out`, without the
/// key's figures (what is tested is how a set is published, not how fast it is made).
fn class_args<'a>(seed: &'a str, out: &'a str, force: bool) -> Vec<String> {
    let mut args: Vec<String> = [
        "variants",
        &template(),
        "--count",
        "20",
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

/// The class folder after `variants --seed SEED` (22 files), made once, and how long
/// making it took.
fn reference(seed: &str, dir: &Path) -> (BTreeMap<String, Vec<u8>>, Duration) {
    let out = dir.join(format!("ref-{seed}"));
    let start = Instant::now();
    run_class(seed, out.to_str().unwrap(), false);
    (contents(&out), start.elapsed())
}

/// What a reader of `class` will find once the staged set a killed run marked complete
/// is moved into place (as the next run does): the visible files with the staged ones
/// over them. `None` when no staging folder is marked complete.
fn rolled_forward(
    all: &BTreeMap<String, Vec<u8>>,
    visible: &BTreeMap<String, Vec<u8>>,
) -> Option<BTreeMap<String, Vec<u8>>> {
    let staged = || {
        all.iter()
            .filter(|(k, _)| k.starts_with(".raysteps-staging-"))
            .filter_map(|(k, v)| k.split_once('/').map(|(folder, name)| (folder, name, v)))
    };
    let complete: Vec<&str> = staged()
        .filter(|(_, name, _)| *name == ".complete")
        .map(|(folder, _, _)| folder)
        .collect();
    let [folder] = complete.as_slice() else {
        return None;
    };
    let mut set = visible.clone();
    for (_, name, bytes) in staged().filter(|(f, name, _)| f == folder && *name != ".complete") {
        set.insert(name.to_owned(), bytes.clone());
    }
    Some(set)
}

#[test]
fn a_killed_run_leaves_the_old_set_or_the_new_one() {
    let dir = tempfile::tempdir().unwrap();
    let (old, _) = reference("1", dir.path());
    let (new, took) = reference("2", dir.path());
    assert_eq!(old.len(), 22);
    let class = dir.path().join("class");
    let c = class.to_str().unwrap();
    // Kills spread over a run as long as the one just measured (so over the solving, the
    // staging and the renames, in a debug build or a release one, on a busy machine or not).
    for (k, fraction) in [
        0.0, 0.05, 0.15, 0.3, 0.45, 0.6, 0.75, 0.85, 0.92, 0.97, 1.0, 1.1,
    ]
    .into_iter()
    .enumerate()
    {
        let wait = took.mul_f64(fraction);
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
        std::thread::sleep(wait);
        let _ = child.kill();
        let _ = child.wait();
        let all = contents(&class);
        let visible: BTreeMap<_, _> = all
            .iter()
            .filter(|(name, _)| !name.starts_with(".raysteps-staging-"))
            .map(|(k, v)| (k.clone(), v.clone()))
            .collect();
        let none = visible.is_empty() && !from_old;
        // Killed during the renames into an existing folder: a mix is visible, but only
        // beside a staged set marked complete that makes it the new set.
        let finishing = rolled_forward(&all, &visible).is_some_and(|set| set == new);
        assert!(
            none || visible == old || visible == new || finishing,
            "killed after {wait:?}: a mix of {} files and no complete staged set to finish it",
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
            "killed after {wait:?}: stray staging folders beside the class"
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

/// A class folder as a run killed during its renames leaves it: `situation-a.md` from an
/// earlier run, and a staging folder holding what the killed run had not moved yet (a new
/// `situation-a.md` and `notes.md`), marked complete or not.
fn killed_during_renames(complete: bool) -> (tempfile::TempDir, std::path::PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let o = raysteps(&["solve", "--no-figure", "-o", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let staging = out.join(".raysteps-staging-killed");
    std::fs::create_dir(&staging).unwrap();
    std::fs::write(
        staging.join("situation-a.md"),
        "the killed run's correction\n",
    )
    .unwrap();
    std::fs::write(staging.join("notes.md"), "the killed run's notes\n").unwrap();
    if complete {
        std::fs::write(staging.join(".complete"), "").unwrap();
    }
    (dir, out)
}

#[test]
fn the_next_run_finishes_a_complete_set_a_killed_run_left() {
    let (_dir, out) = killed_during_renames(true);
    let o = raysteps(&["solve", "--format", "json", "-o", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let files = contents(&out);
    assert_eq!(
        files.keys().collect::<Vec<_>>(),
        ["notes.md", "situation-a.json", "situation-a.md"]
    );
    assert_eq!(files["situation-a.md"], b"the killed run's correction\n");
    assert_eq!(files["notes.md"], b"the killed run's notes\n");
}

#[test]
fn the_next_run_discards_an_incomplete_set_a_killed_run_left() {
    let (_dir, out) = killed_during_renames(false);
    let before = raysteps(&["solve"]).stdout;
    let o = raysteps(&["solve", "--format", "json", "-o", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let files = contents(&out);
    assert_eq!(
        files.keys().collect::<Vec<_>>(),
        ["situation-a.json", "situation-a.md"]
    );
    assert_eq!(files["situation-a.md"], before);
}
