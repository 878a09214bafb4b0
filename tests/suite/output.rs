//! How raysteps writes its files, tried as an attacker sharing the folder and as an
//! unlucky user would: planted symbolic links are never followed, an existing file is
//! replaced only with `--force`, an input never, parallel runs all succeed, a killed run
//! or a full disk leaves the old set of files or the new one (or, killed during its
//! renames, a mix beside the staged set the next run finishes), a staging folder someone
//! else planted is never installed, and a smaller set replaces the set it replaces whole.

use std::collections::BTreeMap;
use std::os::unix::fs::symlink;
use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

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

/// The files under `dir` a teacher sees: without the hidden manifest.
fn visible(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    let mut files = contents(dir);
    files.remove(".raysteps-manifest.json");
    files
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
    let o = raysteps_en(&args);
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
    let o = raysteps_en(&["solve", "-o", dir.path().to_str().unwrap()]);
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
        // The example asks for French, messages included: English asked here.
        "--lang",
        "en",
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
    let o = raysteps_en(&["solve", "-o", file.to_str().unwrap()]);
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
            crate::common::raysteps_command()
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
    // One file, which forms no set: no manifest beside it.
    assert_eq!(files.keys().collect::<Vec<_>>(), ["situation-a.html"]);
    let expected = raysteps(&["solve", "--format", "html"]).stdout;
    assert_eq!(files["situation-a.html"], expected);
}

/// The class folder after `variants --seed SEED` (22 files and the manifest), made once, and how long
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
    // 20 variants, the sheet and the key, and the manifest.
    assert_eq!(old.len(), 23);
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
        let mut child = crate::common::raysteps_command()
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
    assert_eq!(visible(&out).len(), 2, "{:?}", before.keys());
    // A 16 KiB limit on any file written: the document fits, the figure does not.
    let script = format!(
        "trap '' XFSZ; ulimit -f 16; exec {} solve --lang fr --force -o {}",
        env!("CARGO_BIN_EXE_raysteps"),
        out.display()
    );
    let o = Command::new("sh").arg("-c").arg(&script).output().unwrap();
    // The environment failed (a file could not be written): status 4.
    assert_eq!(o.status.code(), Some(4), "{}", stderr(&o));
    // In the language --lang asks for (#29).
    assert!(stderr(&o).contains("écriture impossible"), "{}", stderr(&o));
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
        std::fs::write(
            staging.join(".complete"),
            r#"{"files": ["notes.md", "situation-a.md"], "obsolete": []}"#,
        )
        .unwrap();
    }
    (dir, out)
}

#[test]
fn the_next_run_finishes_a_complete_set_a_killed_run_left() {
    let (_dir, out) = killed_during_renames(true);
    let o = raysteps(&["solve", "--format", "json", "-o", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let files = visible(&out);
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
    let files = visible(&out);
    assert_eq!(
        files.keys().collect::<Vec<_>>(),
        ["situation-a.json", "situation-a.md"]
    );
    assert_eq!(files["situation-a.md"], before);
}

/// Whether this test runs as root, the only user that can make files of another user.
fn root() -> bool {
    // SAFETY: geteuid has no preconditions.
    unsafe { libc::geteuid() == 0 }
}

/// A staging folder as someone sharing `out` could plant it: a fake key, the sheet a
/// link to a file of the teacher's, and a marker naming both.
fn plant_staging(out: &Path, victim: &Path) -> std::path::PathBuf {
    let staging = out.join(".raysteps-staging-planted");
    std::fs::create_dir(&staging).unwrap();
    std::fs::write(staging.join("key.md"), "the other user's key\n").unwrap();
    symlink(victim, staging.join("sheet.md")).unwrap();
    std::fs::write(
        staging.join(".complete"),
        r#"{"files": ["key.md", "sheet.md"], "obsolete": []}"#,
    )
    .unwrap();
    staging
}

#[test]
fn a_staging_folder_another_user_planted_is_left_alone() {
    if !root() {
        eprintln!("skipped: only root can make another user's files here");
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let shared = dir.path().join("shared");
    std::fs::create_dir(&shared).unwrap();
    std::fs::set_permissions(
        &shared,
        std::os::unix::fs::PermissionsExt::from_mode(0o1777),
    )
    .unwrap();
    let victim = dir.path().join("passwd");
    std::fs::write(&victim, "root:x:0:0\n").unwrap();
    let staging = plant_staging(&shared, &victim);
    // Everything in it made by another user (uid 65534, "nobody").
    for p in [
        staging.join("key.md"),
        staging.join("sheet.md"),
        staging.join(".complete"),
        staging.clone(),
    ] {
        std::os::unix::fs::lchown(&p, Some(65534), Some(65534)).unwrap();
    }
    let o = raysteps_en(&["solve", "--no-figure", "-o", shared.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("left alone") && stderr(&o).contains("another user made it"),
        "{}",
        stderr(&o)
    );
    let files = visible(&shared);
    assert!(
        !files.contains_key("key.md"),
        "the planted key was installed"
    );
    assert!(std::fs::symlink_metadata(shared.join("sheet.md")).is_err());
    assert!(files.contains_key("situation-a.md"));
    assert!(
        staging.join("key.md").exists(),
        "another user's folder was removed"
    );
    assert_eq!(std::fs::read_to_string(&victim).unwrap(), "root:x:0:0\n");
}

#[test]
fn a_staging_folder_holding_a_link_is_neither_finished_nor_removed() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    std::fs::create_dir(&out).unwrap();
    let victim = dir.path().join("precious.txt");
    std::fs::write(&victim, "precious").unwrap();
    let staging = plant_staging(&out, &victim);
    let o = raysteps_en(&["solve", "--no-figure", "-o", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("left alone") && stderr(&o).contains("a link"),
        "{}",
        stderr(&o)
    );
    assert!(std::fs::symlink_metadata(out.join("sheet.md")).is_err());
    assert!(!out.join("key.md").exists());
    assert!(staging.join("key.md").exists());
    assert_eq!(std::fs::read_to_string(&victim).unwrap(), "precious");
}

#[test]
fn a_staging_folder_holding_files_its_marker_does_not_name_is_left_alone() {
    let (_dir, out) = killed_during_renames(true);
    let staging = out.join(".raysteps-staging-killed");
    std::fs::write(staging.join("extra.md"), "slipped in\n").unwrap();
    let o = raysteps_en(&["solve", "--format", "json", "-o", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("its marker does not name"),
        "{}",
        stderr(&o)
    );
    assert!(!out.join("extra.md").exists());
    assert!(!out.join("notes.md").exists());
}

#[test]
fn force_replaces_only_regular_files_never_a_fifo() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("figure.png");
    let made = Command::new("mkfifo").arg(&fifo).status().unwrap();
    assert!(made.success());
    let o = raysteps_en(&["render", "-o", fifo.to_str().unwrap(), "--force"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("not a regular file"), "{}", stderr(&o));
    assert!(std::os::unix::fs::FileTypeExt::is_fifo(
        &std::fs::symlink_metadata(&fifo).unwrap().file_type()
    ));
    if root() {
        // As root, the device every program writes to.
        let o = raysteps_en(&["render", "-o", "/dev/null", "--force"]);
        assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
        let null = std::fs::symlink_metadata("/dev/null").unwrap();
        assert!(std::os::unix::fs::FileTypeExt::is_char_device(
            &null.file_type()
        ));
    }
}

fn variants_into(out: &Path, count: &str, force: bool) -> Output {
    let mut args = vec![
        "variants".to_owned(),
        template(),
        "--count".into(),
        count.into(),
        "--seed".into(),
        "3".into(),
        "--no-figure".into(),
        "-o".into(),
        out.display().to_string(),
    ];
    if force {
        args.push("--force".into());
    }
    raysteps(&args.iter().map(String::as_str).collect::<Vec<_>>())
}

#[test]
fn a_smaller_class_replaces_the_larger_one_whole_and_leaves_other_files_alone() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("class");
    let o = variants_into(&out, "5", false);
    assert!(o.status.success(), "{}", stderr(&o));
    // The teacher's own file, and another command's set beside the class.
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    let o = raysteps(&["solve", "--no-figure", "-o", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = variants_into(&out, "2", true);
    assert!(o.status.success(), "{}", stderr(&o));
    let names: Vec<String> = visible(&out).into_keys().collect();
    assert_eq!(
        names,
        [
            "key.md",
            "notes.txt",
            "sheet.md",
            "situation-a.md",
            "variant-01.toml",
            "variant-02.toml"
        ]
    );
    assert_eq!(
        std::fs::read_to_string(out.join("notes.txt")).unwrap(),
        "mine"
    );
}

#[test]
fn a_lock_held_by_another_process_is_waited_for_and_said() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    std::fs::create_dir(&out).unwrap();
    let lock = std::fs::File::open(&out).unwrap();
    lock.lock().unwrap();
    let child = crate::common::raysteps_command()
        .args(["solve", "--no-figure", "--lang", "en", "-o"])
        .arg(&out)
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_millis(1500));
    lock.unlock().unwrap();
    let o = child.wait_with_output().unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("is locked by another process") && stderr(&o).contains("waiting"),
        "{}",
        stderr(&o)
    );
    assert!(!stderr(&o).contains("exact arithmetic"), "{}", stderr(&o));
    assert!(out.join("situation-a.md").exists());
}

#[test]
fn sets_of_different_commands_keep_each_others_files() {
    // The issue's case: a correction with its figure, then the figure alone rendered over
    // it, then the LaTeX correction into the same folder: the Markdown correction stays.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let outs = out.to_str().unwrap();
    let o = raysteps(&["solve", "-o", outs]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(out.join("situation-a.md").is_file() && out.join("situation-a.png").is_file());
    let png = out.join("situation-a.png");
    let o = raysteps(&["render", "-o", png.to_str().unwrap(), "--force"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        out.join("situation-a.md").is_file(),
        "render removed the correction"
    );
    let o = raysteps(&["solve", "--format", "tex", "-o", outs, "--force"]);
    assert!(o.status.success(), "{}", stderr(&o));
    for f in ["situation-a.md", "situation-a.tex", "situation-a.png"] {
        assert!(out.join(f).is_file(), "{f}");
    }
    // The Markdown correction again, without its figure: its own earlier set is replaced
    // (the figure, now the LaTeX set's, stays for the LaTeX correction that shows it).
    let o = raysteps(&["solve", "--no-figure", "-o", outs, "--force"]);
    assert!(o.status.success(), "{}", stderr(&o));
    for f in ["situation-a.md", "situation-a.tex", "situation-a.png"] {
        assert!(out.join(f).is_file(), "{f}");
    }
}

#[test]
fn a_single_file_leaves_no_manifest() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("figure.png");
    let o = raysteps(&["render", "-o", png.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(png.is_file());
    assert!(!dir.path().join(".raysteps-manifest.json").exists());
    let names: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names, ["figure.png"]);
}

#[test]
fn sigterm_while_a_class_is_written_removes_its_staging_folder() {
    // A class of 300 variants is staged file by file, each flushed to disk, for some tens
    // of milliseconds: the folder is watched for the staging folder, and SIGTERM sent as
    // soon as it appears. The run ends at once, as a terminated process (143), and
    // leaves neither the class nor a hidden partial staging folder.
    let dir = tempfile::tempdir().unwrap();
    let class = dir.path().join("class");
    let staging = || {
        std::fs::read_dir(dir.path()).unwrap().flatten().any(|e| {
            e.file_name()
                .to_string_lossy()
                .starts_with(".raysteps-staging-")
        })
    };
    // A staging folder left unfinished: one not marked complete. A complete one, ended
    // during its renames, is left on purpose for the next run to finish.
    let unfinished = || {
        std::fs::read_dir(dir.path()).unwrap().flatten().any(|e| {
            e.file_name()
                .to_string_lossy()
                .starts_with(".raysteps-staging-")
                && !e.path().join(".complete").exists()
        })
    };
    let mut caught = 0;
    for _ in 0..6 {
        let _ = std::fs::remove_dir_all(&class);
        let mut child = crate::common::raysteps_command()
            .args(["variants", &template(), "--count", "300", "--seed", "5"])
            .args(["--no-figure", "-o"])
            .arg(&class)
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        let start = Instant::now();
        let mut seen = false;
        while start.elapsed() < Duration::from_secs(120) {
            if staging() {
                seen = true;
                // SAFETY: kill has no memory preconditions.
                unsafe {
                    libc::kill(child.id() as i32, libc::SIGTERM);
                }
                break;
            }
            if child.try_wait().unwrap().is_some() {
                break;
            }
        }
        let status = child.wait().unwrap();
        if !seen {
            continue;
        }
        eprintln!("SIGTERM sent while staging: {status:?}");
        caught += 1;
        use std::os::unix::process::ExitStatusExt;
        // Terminated in the midst of writing: 143; or it had just finished its renames.
        if status.code() == Some(143) {
            let left: Vec<_> = std::fs::read_dir(dir.path())
                .unwrap()
                .flatten()
                .map(|e| {
                    let inside = std::fs::read_dir(e.path()).map_or(0, |d| d.count());
                    (e.file_name(), inside)
                })
                .collect();
            assert!(
                !unfinished(),
                "an unfinished staging folder was left after SIGTERM: {left:?}"
            );
            // Ended before its renames, no class; ended after them (the signal came as the
            // emptied staging folder was being removed), the whole class.
            if class.exists() {
                assert!(class.join("key.md").exists() || class.join("key.tex").exists());
            }
        } else {
            assert!(status.success() || status.signal().is_none(), "{status:?}");
        }
        if caught >= 2 {
            break;
        }
    }
    assert!(
        caught >= 1,
        "the staging folder was never seen while the class was written"
    );
}
