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
//!   the folder, after a marker says the staged set is complete. A run killed during those
//!   renames leaves its staging folder, marked and unlocked; the next run into the folder
//!   finishes the move (so the new set is whole), and removes a staging folder killed
//!   before its marker (so the old set stays whole). Parallel runs take turns: the last
//!   one wins, none fails.
//!
//! Before anything is moved, an existing target (a file, a symbolic link, a dangling one)
//! is refused unless `force`, a target that is one of the command's inputs is refused
//! always, and a target that is a folder is refused.

use std::fs::{self, File};
use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// Why a set of files was not written.
#[derive(Debug)]
pub enum WriteError {
    /// A target exists and `force` was not given.
    Exists(PathBuf),
    /// A target is one of the command's input files.
    IsInput(PathBuf),
    /// The output folder is a file, or a target is a folder.
    NotAFolder(PathBuf),
    IsAFolder(PathBuf),
    /// The file system refused (permissions, a full disk).
    Io(PathBuf, io::Error),
}

impl WriteError {
    /// 2 when the command line asks for something refused, 1 when the system failed.
    pub fn exit_code(&self) -> u8 {
        match self {
            WriteError::Io(..) => 1,
            _ => 2,
        }
    }
}

impl std::fmt::Display for WriteError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            WriteError::Exists(p) => write!(
                f,
                "{} already exists; use --force to replace it, or another -o",
                p.display()
            ),
            WriteError::IsInput(p) => write!(
                f,
                "{} is an input of this command; choose another -o so it is not overwritten",
                p.display()
            ),
            WriteError::NotAFolder(p) => write!(
                f,
                "{} is a file, not a folder; -o names the folder to write into",
                p.display()
            ),
            WriteError::IsAFolder(p) => write!(
                f,
                "{} is a folder; remove it or choose another -o",
                p.display()
            ),
            WriteError::Io(p, e) => write!(f, "{}: cannot write ({e})", p.display()),
        }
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

/// One file of a set: its name relative to the output folder (at most one sub-folder
/// level, `strings/fr.toml`) and its bytes.
pub struct OutputFile<'a> {
    pub name: String,
    pub bytes: &'a [u8],
}

/// What a command writes and how.
pub struct Publish<'a> {
    /// The folder the files go into; created when missing.
    pub dir: &'a Path,
    /// Replace existing files (and symbolic links, never followed).
    pub force: bool,
    /// The command's input files, which are never replaced.
    pub inputs: &'a [&'a Path],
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
/// In a staging folder: the staged set is complete and may be moved into place.
const COMPLETE_MARKER: &str = ".complete";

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
        parent_lock.lock().map_err(io_at(&parent))?;
        remove_abandoned(&parent, false)?;
        Staging::new(&parent)?
    };
    staging.write(files)?;
    match fs::rename(staging.path(), dir) {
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

fn publish_into_existing(how: &Publish<'_>, files: &[OutputFile<'_>]) -> Result<(), WriteError> {
    let dir = how.dir;
    // One publisher at a time in a folder: checks and renames are one step for the others.
    let lock = File::open(dir).map_err(io_at(dir))?;
    lock.lock().map_err(io_at(dir))?;
    remove_abandoned(dir, true)?;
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
        if !how.force {
            return Err(WriteError::Exists(target));
        }
    }
    let staging = Staging::new(dir)?;
    staging.write(files)?;
    staging.mark_complete()?;
    move_into_place(staging.path(), dir)?;
    staging.finish()?;
    sync_dir(dir);
    drop(lock);
    Ok(())
}

/// Moves every staged file (depth-first) from `staging` into `dir`, then the marker.
fn move_into_place(staging: &Path, dir: &Path) -> Result<(), WriteError> {
    for entry in fs::read_dir(staging).map_err(io_at(staging))? {
        let entry = entry.map_err(io_at(staging))?;
        let name = entry.file_name();
        if name == COMPLETE_MARKER {
            continue;
        }
        let from = entry.path();
        let to = dir.join(&name);
        if entry.file_type().map_err(io_at(&from))?.is_dir() {
            match fs::create_dir(&to) {
                Ok(()) => {}
                Err(e) if e.kind() == io::ErrorKind::AlreadyExists => {}
                Err(e) => return Err(WriteError::Io(to, e)),
            }
            if !fs::symlink_metadata(&to).is_ok_and(|m| m.is_dir()) {
                return Err(WriteError::NotAFolder(to));
            }
            move_into_place(&from, &to)?;
        } else {
            fs::rename(&from, &to).map_err(io_at(&to))?;
        }
    }
    Ok(())
}

/// Staging folders left by killed runs: a complete one is moved into place (when
/// `roll_forward`: the caller holds the folder's lock), an incomplete one removed. A
/// staging folder still locked is a live run's and is left alone.
fn remove_abandoned(dir: &Path, roll_forward: bool) -> Result<(), WriteError> {
    let Ok(entries) = fs::read_dir(dir) else {
        return Ok(());
    };
    for entry in entries.flatten() {
        let name = entry.file_name();
        if !name.to_string_lossy().starts_with(STAGING_PREFIX) {
            continue;
        }
        let path = entry.path();
        if !entry.file_type().is_ok_and(|t| t.is_dir()) {
            continue;
        }
        let Ok(lock) = File::open(&path) else {
            continue;
        };
        if lock.try_lock().is_err() {
            continue;
        }
        if path.join(COMPLETE_MARKER).exists() {
            if !roll_forward {
                // Only a run holding the folder's lock may finish another's move.
                continue;
            }
            move_into_place(&path, dir)?;
        }
        let _ = fs::remove_dir_all(&path);
    }
    Ok(())
}

/// A staging folder with a random name, locked while this run uses it, removed on drop
/// unless it was renamed into place.
struct Staging {
    dir: Option<tempfile::TempDir>,
    _lock: File,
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
        let dir = builder.tempdir_in(parent).map_err(io_at(parent))?;
        let lock = File::open(dir.path()).map_err(io_at(dir.path()))?;
        lock.lock().map_err(io_at(dir.path()))?;
        Ok(Staging {
            dir: Some(dir),
            _lock: lock,
        })
    }

    fn path(&self) -> &Path {
        self.dir.as_ref().expect("staging folder present").path()
    }

    /// Every file created anew (never an existing path), written and flushed to disk.
    fn write(&self, files: &[OutputFile<'_>]) -> Result<(), WriteError> {
        for file in files {
            let path = self.path().join(&file.name);
            if let Some(sub) = path.parent() {
                fs::create_dir_all(sub).map_err(io_at(sub))?;
            }
            let mut f = fs::OpenOptions::new()
                .write(true)
                .create_new(true)
                .open(&path)
                .map_err(io_at(&path))?;
            f.write_all(file.bytes)
                .and_then(|()| f.sync_all())
                .map_err(io_at(&path))?;
        }
        sync_dir(self.path());
        Ok(())
    }

    fn mark_complete(&self) -> Result<(), WriteError> {
        let marker = self.path().join(COMPLETE_MARKER);
        File::create_new(&marker)
            .and_then(|f| f.sync_all())
            .map_err(io_at(&marker))?;
        sync_dir(self.path());
        Ok(())
    }

    /// The files were moved out: the folder is removed.
    fn finish(mut self) -> Result<(), WriteError> {
        let dir = self.dir.take().expect("staging folder present");
        let path = dir.path().to_path_buf();
        dir.close().map_err(io_at(&path))
    }

    /// The folder was renamed into place: nothing is left to remove.
    fn release(mut self) {
        if let Some(dir) = self.dir.take() {
            let _ = dir.keep();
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
