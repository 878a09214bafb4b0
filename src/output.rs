//! Writing a command's files, all of them or none, safely in a folder others can write.
//!
//! Every command that writes (solve, render, variants, `accuracy --plot`, templates export)
//! hands its whole set of files to [`publish`]. The set is written in full into a staging
//! folder with a random name (created exclusively, never an existing path), each file
//! flushed to disk, and only then moved into place by renames, which neither follow a
//! symbolic link at the target nor need disk space:
//! - a target folder that does not exist yet is the staging folder itself, renamed into
//!   place in one step: a kill or a full disk leaves no folder or the whole new one;
//! - into an existing folder the files are renamed one by one under an exclusive lock on
//!   the folder, after a marker in the staging folder lists the staged set as complete. A
//!   run killed during those renames (renames only, a few milliseconds) can leave some
//!   files new and some old, beside its staging folder marked complete; the next run into
//!   the folder finishes that move first (so the new set is whole), and removes a staging
//!   folder killed before its marker (so the old set stays whole). Parallel runs take
//!   turns: the last one wins, none fails.
//!
//! Only what this user's own runs made is finished or removed: a staging folder is
//! finished only when it, its marker and every file in it are owned by the user running
//! the command, no entry is a link or anything but a regular file or a folder, and the
//! marker names exactly the files it holds; anything else named like a staging folder (a
//! planted one, in a folder others can write) is left alone with a notice.
//!
//! **A set replaces its own earlier set, whole, and nothing else.** A set has a key, what
//! wrote it (`solve situation-a.md`, `variants`, `compare scene-photo-compare.md`). A
//! manifest in the folder ([`MANIFEST`], this user's, never trusted otherwise) lists the
//! sets earlier runs wrote there with their keys; a new set removes the files of the
//! earlier set of its own key that it does not write again (a class of 30 variants
//! written over a class of 300 leaves no variant 31). A file of another set that the new
//! one writes again (with `--force`) passes to the new set, and that set's other files
//! are left alone: `render -o out/prob.png --force` replaces the figure of `solve -o out`
//! and never its correction. A single file (`render`, `accuracy --plot`) is no set: it
//! makes no manifest, and leaves every other file alone.
//!
//! Before anything is moved, an existing target is refused unless `force`, and even then
//! only a regular file or a symbolic link is replaced (the link itself, never what it
//! points to; a device, a FIFO or a socket never); a target that is one of the command's
//! inputs is refused always, and a target that is a folder is refused.

use std::collections::BTreeSet;
use std::fs::{self, File};
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Why a set of files was not written.
#[derive(Debug)]
pub enum WriteError {
    /// A target exists and `force` was not given.
    Exists(PathBuf),
    /// A target is one of the command's input files.
    IsInput(PathBuf),
    /// The output folder is a file, or a target is a folder.
    NotAFolder(PathBuf),
    /// A target is a folder.
    IsAFolder(PathBuf),
    /// A target is a device, a FIFO or a socket: never replaced.
    NotRegular(PathBuf),
    /// The folder's lock stayed held by another process for [`LOCK_WAIT`].
    Locked(PathBuf),
    /// The file system refused (permissions, a full disk).
    Io(PathBuf, io::Error),
}

impl WriteError {
    /// 2 when the command line asks for something refused, 1 when the system failed.
    pub fn exit_code(&self) -> u8 {
        match self {
            WriteError::Io(..) | WriteError::Locked(..) => crate::status::ENVIRONMENT,
            _ => crate::status::BAD_INPUT,
        }
    }
}

impl std::fmt::Display for WriteError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let shown = |p: &Path| p.display().to_string();
        let text = match self {
            WriteError::Exists(p) => tr!(
                "{path} already exists; use --force to replace it, or another -o",
                path = shown(p)
            ),
            WriteError::IsInput(p) => tr!(
                "{path} is an input of this command; choose another -o so it is not overwritten",
                path = shown(p)
            ),
            WriteError::NotAFolder(p) => tr!(
                "{path} is a file, not a folder; -o names the folder to write into",
                path = shown(p)
            ),
            WriteError::IsAFolder(p) => tr!(
                "{path} is a folder; remove it or choose another -o",
                path = shown(p)
            ),
            WriteError::NotRegular(p) => tr!(
                "{path} is a device, a FIFO or a socket, not a regular file; raysteps replaces only regular files, even with --force: choose another -o",
                path = shown(p)
            ),
            WriteError::Locked(p) => tr!(
                "{path} stayed locked by another process for {seconds} s (another raysteps run writing there, or someone holding its lock); try again once it has finished, or choose another -o",
                path = shown(p),
                seconds = LOCK_WAIT.as_secs()
            ),
            WriteError::Io(p, e) => tr!(
                "{path}: cannot write ({reason})",
                path = shown(p),
                reason = e
            ),
        };
        f.write_str(&text)
    }
}

impl std::error::Error for WriteError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            WriteError::Io(_, e) => Some(e),
            _ => None,
        }
    }
}

/// What the publisher tells the user while it works, through [`Publish::notify`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Notice {
    /// Another process holds the folder's lock: the run waits, at most [`LOCK_WAIT`].
    Waiting(PathBuf),
    /// A folder named like a staging folder that this user's runs did not make, or that
    /// holds more or other than its marker says: neither finished nor removed.
    LeftAlone(PathBuf, &'static str),
}

impl std::fmt::Display for Notice {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let shown = |p: &Path| p.display().to_string();
        let text = match self {
            Notice::Waiting(p) => tr!(
                "{path} is locked by another process (another raysteps run writing there?); waiting for it, at most {seconds} s",
                path = shown(p),
                seconds = LOCK_WAIT.as_secs()
            ),
            Notice::LeftAlone(p, why) => tr!(
                "left alone {path}: {why}; it was neither finished nor removed",
                path = shown(p),
                why = why_text(why)
            ),
        };
        f.write_str(&text)
    }
}

/// Why a folder was left alone, in the messages' language.
fn why_text(why: &str) -> String {
    match why {
        "it is not a folder" => tr!("it is not a folder"),
        "another user made it" => tr!("another user made it"),
        "its marker is unreadable" => tr!("its marker is unreadable"),
        "it holds files its marker does not name" => tr!("it holds files its marker does not name"),
        "it cannot be read" => tr!("it cannot be read"),
        "it holds another user's file" => tr!("it holds another user's file"),
        "it holds a link or a special file" => tr!("it holds a link or a special file"),
        other => other.to_owned(),
    }
}

/// One file of a set: its name relative to the output folder (at most one sub-folder
/// level, `strings/fr.toml`) and its bytes.
pub struct OutputFile<'a> {
    /// Its name relative to the output folder.
    pub name: String,
    /// Its bytes.
    pub bytes: &'a [u8],
}

/// What a command writes and how.
pub struct Publish<'a> {
    /// The folder the files go into; created when missing.
    pub dir: &'a Path,
    /// The set's key (what wrote it: the command and its main file), or none for a
    /// single file that forms no set.
    pub set: Option<&'a str>,
    /// Replace existing regular files (and symbolic links, never followed).
    pub force: bool,
    /// The command's input files, which are never replaced.
    pub inputs: &'a [&'a Path],
    /// Told what the user should know while the set is published.
    pub notify: &'a dyn Fn(&Notice),
}

/// A file name made from `stem` that the document formats and their tools take as it
/// is: letters, digits, `-` and `_` kept (only ASCII ones when `ascii`), anything else (a
/// brace, a backslash, a percent sign, a space) written `-`, and no leading `-` (which a
/// tool would read as an option). A document is named so because `pdflatex NAME.tex`
/// reads its argument as TeX; its figure is also named inside the document
/// (`\includegraphics{…}`, where only ASCII is safe).
pub fn portable_stem(stem: &str, ascii: bool) -> String {
    let name: String = stem
        .chars()
        .map(|c| {
            let letter = if ascii {
                c.is_ascii_alphanumeric()
            } else {
                c.is_alphanumeric()
            };
            if letter || c == '-' || c == '_' {
                c
            } else {
                '-'
            }
        })
        .collect();
    let name = name.trim_start_matches('-');
    if name.is_empty() {
        "problem".to_owned()
    } else {
        name.to_owned()
    }
}

/// Names of staging folders start with this; the rest of the name is random.
const STAGING_PREFIX: &str = ".raysteps-staging-";
/// In a staging folder: the staged set is complete and may be moved into place. It holds
/// a [`Marker`]: the files staged, and those of the sets they replace.
const COMPLETE_MARKER: &str = ".complete";
/// In an output folder: the sets this user's runs wrote there (a `Manifest`).
pub const MANIFEST: &str = ".raysteps-manifest.json";
/// How long a run waits for another process to release an output folder's lock.
pub const LOCK_WAIT: Duration = Duration::from_secs(20);

/// A staging folder's marker: what a run killed during its renames leaves for the next
/// run to finish.
#[derive(serde::Serialize, serde::Deserialize)]
struct Marker {
    /// Every file staged, relative to the staging folder, sorted.
    files: Vec<String>,
    /// Files of the replaced sets to remove once the staged ones are in place.
    obsolete: Vec<String>,
}

/// The sets of files raysteps wrote into a folder, each with its key.
#[derive(serde::Serialize, serde::Deserialize, Default, schemars::JsonSchema)]
struct Manifest {
    /// The version of the manifest's shape ([`crate::contract::SCHEMA_VERSION`]); a
    /// manifest written before it had one reads as version 1.
    #[serde(default = "current_version")]
    schema_version: u32,
    /// Every set in the folder.
    sets: Vec<Set>,
}

fn current_version() -> u32 {
    crate::contract::SCHEMA_VERSION
}

/// The JSON Schema of `.raysteps-manifest.json`.
pub fn manifest_schema() -> schemars::Schema {
    crate::contract::schema_generator().into_root_schema_for::<Manifest>()
}

/// One set of a manifest: its key and its files' names, sorted. A manifest written
/// before sets had keys lists names alone: such a set has the empty key, which no run
/// has, so that it is never removed as a whole, only left its files no run rewrote.
#[derive(serde::Serialize, serde::Deserialize, schemars::JsonSchema)]
#[serde(from = "StoredSet")]
struct Set {
    /// What identifies the set: the command and its input, so that a run replaces its own
    /// set and no other.
    key: String,
    /// The set's files, relative to the folder, sorted.
    files: Vec<String>,
}

#[derive(serde::Deserialize, schemars::JsonSchema)]
#[serde(untagged)]
enum StoredSet {
    Keyed { key: String, files: Vec<String> },
    Names(Vec<String>),
}

impl From<StoredSet> for Set {
    fn from(s: StoredSet) -> Set {
        match s {
            StoredSet::Keyed { key, files } => Set { key, files },
            StoredSet::Names(files) => Set {
                key: String::new(),
                files,
            },
        }
    }
}

fn io_at(path: &Path) -> impl FnOnce(io::Error) -> WriteError + '_ {
    move |e| WriteError::Io(path.to_path_buf(), e)
}

/// Writes every file of `files` into `how.dir`, or none of them.
pub fn publish(how: &Publish<'_>, files: &[OutputFile<'_>]) -> Result<(), WriteError> {
    let dir = how.dir;
    match fs::metadata(dir) {
        Ok(m) if !m.is_dir() => return Err(WriteError::NotAFolder(dir.to_path_buf())),
        Ok(_) => return publish_into_existing(how, files),
        Err(e) if e.kind() != io::ErrorKind::NotFound => {
            return Err(WriteError::Io(dir.to_path_buf(), e));
        }
        Err(_) => {}
    }
    // A new folder: staged beside it and renamed into place whole.
    let parent = match dir.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    fs::create_dir_all(&parent).map_err(io_at(&parent))?;
    // Under the parent's lock, as every run that cleans it up takes it: a staging folder
    // is locked before another run can see it unlocked and take it for an abandoned one.
    let staging = {
        let parent_lock = File::open(&parent).map_err(io_at(&parent))?;
        lock_within(&parent_lock, &parent, how.notify)?;
        remove_abandoned(&parent, false, how.notify)?;
        Staging::new(&parent)?
    };
    staging.write(files)?;
    if let Some(key) = how.set {
        staging.write_manifest(&Manifest {
            schema_version: crate::contract::SCHEMA_VERSION,
            sets: vec![Set {
                key: key.to_owned(),
                files: set_names(files),
            }],
        })?;
    }
    // Renamed under the registry's lock, as a signal's clean-up removes staging folders
    // under it: never a folder half removed and renamed into place.
    let renamed = {
        let _live = live();
        fs::rename(staging.path(), dir)
    };
    match renamed {
        Ok(()) => {
            staging.release();
            sync_dir(&parent);
            Ok(())
        }
        // Another run made the folder meanwhile: publish into it as into any folder.
        Err(_) if fs::metadata(dir).is_ok_and(|m| m.is_dir()) => {
            drop(staging);
            publish_into_existing(how, files)
        }
        Err(e) => Err(WriteError::Io(dir.to_path_buf(), e)),
    }
}

/// The names of a set, sorted.
fn set_names(files: &[OutputFile<'_>]) -> Vec<String> {
    let names: BTreeSet<&str> = files.iter().map(|f| f.name.as_str()).collect();
    names.into_iter().map(str::to_owned).collect()
}

fn publish_into_existing(how: &Publish<'_>, files: &[OutputFile<'_>]) -> Result<(), WriteError> {
    let dir = how.dir;
    // One publisher at a time in a folder: checks and renames are one step for the others.
    let lock = File::open(dir).map_err(io_at(dir))?;
    lock_within(&lock, dir, how.notify)?;
    remove_abandoned(dir, true, how.notify)?;
    let inputs: Vec<FileId> = how.inputs.iter().filter_map(|p| FileId::of(p)).collect();
    for file in files {
        let target = dir.join(&file.name);
        if let Some(sub) = Path::new(&file.name)
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
        {
            let sub = dir.join(sub);
            if fs::symlink_metadata(&sub).is_ok_and(|m| !m.is_dir()) {
                return Err(WriteError::NotAFolder(sub));
            }
        }
        let Ok(meta) = fs::symlink_metadata(&target) else {
            continue;
        };
        if meta.is_dir() {
            return Err(WriteError::IsAFolder(target));
        }
        if FileId::of(&target).is_some_and(|id| inputs.contains(&id)) {
            return Err(WriteError::IsInput(target));
        }
        if !meta.is_file() && !meta.file_type().is_symlink() {
            return Err(WriteError::NotRegular(target));
        }
        if !how.force {
            return Err(WriteError::Exists(target));
        }
    }
    // The earlier set of this key is replaced: its files this set does not write again
    // are removed. Another set keeps its files, less those this one writes again.
    let names = set_names(files);
    let had_manifest = fs::symlink_metadata(dir.join(MANIFEST)).is_ok();
    let earlier = read_manifest(dir);
    let mut obsolete: BTreeSet<String> = BTreeSet::new();
    let mut sets: Vec<Set> = Vec::new();
    for mut set in earlier.sets {
        if how
            .set
            .is_some_and(|key| !set.key.is_empty() && set.key == key)
        {
            obsolete.extend(
                set.files
                    .into_iter()
                    .filter(|n| names.binary_search(n).is_err())
                    .filter(|n| FileId::of(&dir.join(n)).is_none_or(|id| !inputs.contains(&id))),
            );
        } else {
            set.files.retain(|n| names.binary_search(n).is_err());
            if !set.files.is_empty() {
                sets.push(set);
            }
        }
    }
    if let Some(key) = how.set {
        sets.push(Set {
            key: key.to_owned(),
            files: names,
        });
    }
    let manifest = (how.set.is_some() || had_manifest).then_some(Manifest {
        schema_version: crate::contract::SCHEMA_VERSION,
        sets,
    });
    let staging = Staging::new(dir)?;
    staging.write(files)?;
    if let Some(manifest) = &manifest {
        staging.write_manifest(manifest)?;
    }
    staging.mark_complete(obsolete.into_iter().collect())?;
    finish_move(staging.path(), dir)?;
    staging.finish()?;
    sync_dir(dir);
    drop(lock);
    Ok(())
}

/// Takes `lock`'s exclusive lock, waiting for another holder at most [`LOCK_WAIT`] (and
/// saying so once).
fn lock_within(lock: &File, path: &Path, notify: &dyn Fn(&Notice)) -> Result<(), WriteError> {
    let start = Instant::now();
    let mut told = false;
    loop {
        match lock.try_lock() {
            Ok(()) => return Ok(()),
            Err(fs::TryLockError::WouldBlock) => {}
            Err(fs::TryLockError::Error(e)) => return Err(WriteError::Io(path.to_path_buf(), e)),
        }
        if start.elapsed() >= LOCK_WAIT {
            return Err(WriteError::Locked(path.to_path_buf()));
        }
        if !told {
            notify(&Notice::Waiting(path.to_path_buf()));
            told = true;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// The manifest of `dir`, when it is a regular file of this user's; none otherwise (a
/// manifest someone else planted could name the teacher's own files).
fn read_manifest(dir: &Path) -> Manifest {
    let path = dir.join(MANIFEST);
    let Ok(meta) = fs::symlink_metadata(&path) else {
        return Manifest::default();
    };
    if !meta.is_file() || !owned_by_user(&meta) || meta.len() > crate::input::MAX_INPUT_BYTES {
        return Manifest::default();
    }
    fs::read(&path)
        .ok()
        .and_then(|bytes| serde_json::from_slice::<Manifest>(&bytes).ok())
        .map(|m| Manifest {
            schema_version: crate::contract::SCHEMA_VERSION,
            sets: m
                .sets
                .into_iter()
                .map(|set| Set {
                    key: set.key,
                    files: set.files.into_iter().filter(|n| safe_name(n)).collect(),
                })
                .collect(),
        })
        .unwrap_or_default()
}

/// A name a set may hold: relative, without `..`, at most one sub-folder deep.
fn safe_name(name: &str) -> bool {
    let path = Path::new(name);
    let parts: Vec<_> = path.components().collect();
    !parts.is_empty()
        && parts.len() <= 2
        && parts
            .iter()
            .all(|c| matches!(c, std::path::Component::Normal(_)))
}

/// Moves a complete staging folder's files into `dir` (each a rename, which replaces a
/// file or a link and never follows one), then removes the files of the sets it replaces.
fn finish_move(staging: &Path, dir: &Path) -> Result<(), WriteError> {
    let marker = read_marker(staging).ok_or_else(|| {
        WriteError::Io(
            staging.join(COMPLETE_MARKER),
            io::Error::new(io::ErrorKind::InvalidData, "unreadable marker"),
        )
    })?;
    for name in &marker.files {
        let from = staging.join(name);
        let to = dir.join(name);
        if let Some(sub) = Path::new(name)
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
        {
            let sub = dir.join(sub);
            match fs::create_dir(&sub) {
                Ok(()) => {}
                Err(e) if e.kind() == io::ErrorKind::AlreadyExists => {}
                Err(e) => return Err(WriteError::Io(sub, e)),
            }
            if !fs::symlink_metadata(&sub).is_ok_and(|m| m.is_dir()) {
                return Err(WriteError::NotAFolder(sub));
            }
        }
        match fs::rename(&from, &to) {
            Ok(()) => {}
            // Moved already, by the run that was killed.
            Err(e) if e.kind() == io::ErrorKind::NotFound && fs::symlink_metadata(&to).is_ok() => {}
            Err(e) => return Err(WriteError::Io(to, e)),
        }
    }
    for name in &marker.obsolete {
        let path = dir.join(name);
        // Only a regular file of this user's: never a link, a folder or another's file.
        if fs::symlink_metadata(&path).is_ok_and(|m| m.is_file() && owned_by_user(&m)) {
            let _ = fs::remove_file(&path);
        }
    }
    Ok(())
}

fn read_marker(staging: &Path) -> Option<Marker> {
    let path = staging.join(COMPLETE_MARKER);
    let meta = fs::symlink_metadata(&path).ok()?;
    if !meta.is_file() || meta.len() > crate::input::MAX_INPUT_BYTES {
        return None;
    }
    let marker: Marker = serde_json::from_slice(&fs::read(&path).ok()?).ok()?;
    (marker
        .files
        .iter()
        .chain(&marker.obsolete)
        .all(|n| safe_name(n)))
    .then_some(marker)
}

/// Staging folders left by killed runs: a complete one is moved into place (when
/// `roll_forward`: the caller holds the folder's lock), an incomplete one removed; only
/// this user's, made as a staging folder is made (see the module's summary). A staging
/// folder still locked is a live run's and is left alone.
fn remove_abandoned(
    dir: &Path,
    roll_forward: bool,
    notify: &dyn Fn(&Notice),
) -> Result<(), WriteError> {
    let Ok(entries) = fs::read_dir(dir) else {
        return Ok(());
    };
    for entry in entries.flatten() {
        let name = entry.file_name();
        if !name.to_string_lossy().starts_with(STAGING_PREFIX) {
            continue;
        }
        let path = entry.path();
        let Ok(meta) = fs::symlink_metadata(&path) else {
            continue;
        };
        if !meta.is_dir() {
            notify(&Notice::LeftAlone(path, "it is not a folder"));
            continue;
        }
        if !owned_by_user(&meta) {
            notify(&Notice::LeftAlone(path, "another user made it"));
            continue;
        }
        let Ok(lock) = File::open(&path) else {
            continue;
        };
        if lock.try_lock().is_err() {
            continue;
        }
        let held = match staged_files(&path) {
            Ok(held) => held,
            Err(why) => {
                notify(&Notice::LeftAlone(path, why));
                continue;
            }
        };
        if held.contains(COMPLETE_MARKER) {
            if !roll_forward {
                // Only a run holding the folder's lock may finish another's move.
                continue;
            }
            let Some(marker) = read_marker(&path) else {
                notify(&Notice::LeftAlone(path, "its marker is unreadable"));
                continue;
            };
            // Files the killed run moved already are gone from it; none may be added.
            let listed: BTreeSet<&str> = marker.files.iter().map(String::as_str).collect();
            if held
                .iter()
                .any(|n| n != COMPLETE_MARKER && !listed.contains(n.as_str()))
            {
                notify(&Notice::LeftAlone(
                    path,
                    "it holds files its marker does not name",
                ));
                continue;
            }
            finish_move(&path, dir)?;
        }
        let _ = fs::remove_dir_all(&path);
    }
    Ok(())
}

/// The files under a staging folder (relative names), when every entry is a regular file
/// or a folder owned by this user; why not otherwise.
fn staged_files(staging: &Path) -> Result<BTreeSet<String>, &'static str> {
    fn walk(
        dir: &Path,
        prefix: &str,
        depth: usize,
        out: &mut BTreeSet<String>,
    ) -> Result<(), &'static str> {
        let entries = fs::read_dir(dir).map_err(|_| "it cannot be read")?;
        for entry in entries {
            let entry = entry.map_err(|_| "it cannot be read")?;
            let meta = fs::symlink_metadata(entry.path()).map_err(|_| "it cannot be read")?;
            if !owned_by_user(&meta) {
                return Err("it holds another user's file");
            }
            let name = format!("{prefix}{}", entry.file_name().to_string_lossy());
            if meta.is_dir() && depth == 0 {
                walk(&entry.path(), &format!("{name}/"), 1, out)?;
            } else if meta.is_file() {
                out.insert(name);
            } else {
                return Err("it holds a link or a special file");
            }
        }
        Ok(())
    }
    let mut out = BTreeSet::new();
    walk(staging, "", 0, &mut out)?;
    Ok(out)
}

/// Whether a file (its metadata, from `lstat`) belongs to the user running this process.
fn owned_by_user(meta: &fs::Metadata) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        // SAFETY: geteuid has no preconditions and cannot fail.
        meta.uid() == unsafe { libc::geteuid() }
    }
    #[cfg(not(unix))]
    {
        let _ = meta;
        true
    }
}

/// A staging folder with a random name, locked while this run uses it, removed on drop
/// unless it was renamed into place.
struct Staging {
    dir: Option<tempfile::TempDir>,
    _lock: File,
    /// The files written, in their order.
    written: std::cell::RefCell<Vec<String>>,
}

impl Staging {
    fn new(parent: &Path) -> Result<Staging, WriteError> {
        #[cfg(unix)]
        let permissions = {
            use std::os::unix::fs::PermissionsExt;
            // The usual folder mode (the umask applies), as `mkdir` would give it.
            fs::Permissions::from_mode(0o777)
        };
        let mut builder = tempfile::Builder::new();
        builder.prefix(STAGING_PREFIX);
        #[cfg(unix)]
        builder.permissions(permissions);
        // Created and registered under the registry's lock: a signal handled meanwhile
        // (abandon_staging) waits for the lock and finds the folder registered, never a
        // folder that exists but is not yet listed.
        let mut registry = live();
        let dir = builder.tempdir_in(parent).map_err(io_at(parent))?;
        registry.push((dir.path().to_path_buf(), false));
        drop(registry);
        let lock = File::open(dir.path()).map_err(io_at(dir.path()))?;
        lock.lock().map_err(io_at(dir.path()))?;
        Ok(Staging {
            dir: Some(dir),
            _lock: lock,
            written: Default::default(),
        })
    }

    fn path(&self) -> &Path {
        self.dir.as_ref().expect("staging folder present").path()
    }

    /// Every file created anew (never an existing path), written and flushed to disk.
    fn write(&self, files: &[OutputFile<'_>]) -> Result<(), WriteError> {
        for file in files {
            self.write_one(&file.name, file.bytes)?;
        }
        sync_dir(self.path());
        Ok(())
    }

    fn write_one(&self, name: &str, bytes: &[u8]) -> Result<(), WriteError> {
        let path = self.path().join(name);
        // The folders inside it, one by one, never the staging folder itself: a signal's
        // clean-up may have removed it meanwhile, and `create_dir_all` would make it again,
        // empty, for no run to remove.
        let mut sub = self.path().to_path_buf();
        for part in Path::new(name)
            .parent()
            .into_iter()
            .flat_map(Path::components)
        {
            sub.push(part);
            match fs::create_dir(&sub) {
                Ok(()) => {}
                Err(e) if e.kind() == io::ErrorKind::AlreadyExists && sub.is_dir() => {}
                Err(e) => return Err(WriteError::Io(sub, e)),
            }
        }
        let mut f = fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&path)
            .map_err(io_at(&path))?;
        f.write_all(bytes)
            .and_then(|()| f.sync_all())
            .map_err(io_at(&path))?;
        self.written.borrow_mut().push(name.to_owned());
        Ok(())
    }

    fn write_manifest(&self, manifest: &Manifest) -> Result<(), WriteError> {
        let json = serde_json::to_vec_pretty(manifest).expect("a manifest serialises");
        self.write_one(MANIFEST, &json)?;
        sync_dir(self.path());
        Ok(())
    }

    /// The marker naming every file staged and the replaced sets' files to remove.
    fn mark_complete(&self, obsolete: Vec<String>) -> Result<(), WriteError> {
        let mut files = self.written.borrow().clone();
        files.sort();
        let marker = Marker { files, obsolete };
        let path = self.path().join(COMPLETE_MARKER);
        let json = serde_json::to_vec(&marker).expect("a marker serialises");
        // Marked complete under the registry's lock: a signal's clean-up either removes
        // the folder before its marker (the old set stays) or leaves it marked.
        let mut live = live();
        File::create_new(&path)
            .and_then(|mut f| f.write_all(&json).and_then(|()| f.sync_all()))
            .map_err(io_at(&path))?;
        sync_dir(self.path());
        let here = self.path().to_path_buf();
        for (p, complete) in live.iter_mut() {
            if *p == here {
                *complete = true;
            }
        }
        Ok(())
    }

    /// The files were moved out: the folder is removed.
    fn finish(mut self) -> Result<(), WriteError> {
        let dir = self.dir.take().expect("staging folder present");
        let path = dir.path().to_path_buf();
        // Removed under the registry's lock, then unlisted: a signal handled meanwhile
        // waits, and never finds a listed folder gone nor an unlisted one still there.
        let mut registry = live();
        let closed = dir.close();
        registry.retain(|(p, _)| *p != path);
        drop(registry);
        closed.map_err(io_at(&path))
    }

    /// The folder was renamed into place: nothing is left to remove.
    fn release(mut self) {
        if let Some(dir) = self.dir.take() {
            let path = dir.path().to_path_buf();
            live().retain(|(p, _)| *p != path);
            let _ = dir.keep();
        }
    }
}

/// The staging folders this process is writing, each with whether it is marked complete.
static LIVE: std::sync::Mutex<Vec<(PathBuf, bool)>> = std::sync::Mutex::new(Vec::new());

/// Removes the staging folders this process is still filling, before it ends on a signal
/// (SIGTERM, SIGINT, SIGHUP): a folder marked complete is left for the next run to finish
/// (its renames may be under way), unless they are done and it is empty. No other staging folder is made or marked complete
/// after this returns: the registry stays locked until the process ends.
pub fn abandon_staging() {
    let live = LIVE.lock().unwrap_or_else(|e| e.into_inner());
    for (path, complete) in live.iter() {
        if *complete {
            // Its renames done and its marker gone, it only waited to be removed: an empty
            // folder goes (remove_dir removes nothing else).
            let _ = fs::remove_dir(path);
        } else {
            // Renamed first, so that a file the work is still creating by its path cannot
            // appear in it while it is removed (remove_dir_all would then leave the folder,
            // not empty); a file already open lives on only until the process ends.
            let gone = path.with_file_name(format!(
                ".raysteps-abandoned-{}",
                path.file_name()
                    .map_or_else(String::new, |n| n.to_string_lossy().into_owned())
            ));
            let target = if fs::rename(path, &gone).is_ok() {
                gone
            } else {
                path.clone()
            };
            for _ in 0..3 {
                if fs::remove_dir_all(&target).is_ok() || !target.exists() {
                    break;
                }
            }
        }
    }
    // Held until the process ends: a run between its marker and its renames waits here.
    std::mem::forget(live);
}

fn live() -> std::sync::MutexGuard<'static, Vec<(PathBuf, bool)>> {
    LIVE.lock().unwrap_or_else(|e| e.into_inner())
}

impl Drop for Staging {
    fn drop(&mut self) {
        if let Some(dir) = self.dir.take() {
            let path = dir.path().to_path_buf();
            // As in `finish`: removed, then unlisted, under the registry's lock.
            let mut registry = live();
            drop(dir);
            registry.retain(|(p, _)| *p != path);
        }
    }
}

/// Flushes a folder's entries (new names) to disk, where the platform allows it.
fn sync_dir(dir: &Path) {
    if let Ok(d) = File::open(dir) {
        let _ = d.sync_all();
    }
}

/// A file's identity (device and inode on Unix, the canonical path elsewhere).
#[derive(PartialEq, Eq)]
struct FileId(#[cfg(unix)] (u64, u64), #[cfg(not(unix))] PathBuf);

impl FileId {
    fn of(path: &Path) -> Option<FileId> {
        #[cfg(unix)]
        {
            use std::os::unix::fs::MetadataExt;
            fs::metadata(path).ok().map(|m| FileId((m.dev(), m.ino())))
        }
        #[cfg(not(unix))]
        {
            fs::canonicalize(path).ok().map(FileId)
        }
    }
}
