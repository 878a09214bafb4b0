//! Reading a command's input files with a bound on size and time, whatever they are.
//!
//! A problem file, a variants template, an answers file or a teacher's template is at
//! most [`MAX_INPUT_BYTES`]; a student's image (`compare`) at most [`MAX_IMAGE_BYTES`]. A regular file is checked by its size before it is read; a
//! device, a FIFO or standard input (`/dev/zero`, `<(…)`, a pipe) is read with the same
//! cap, and a device or FIFO that gives no end within [`NON_REGULAR_WAIT`] is refused, so no
//! input can fill the memory or hold a command until its time budget runs out.

use std::fmt;
use std::io::{self, Read};
use std::path::Path;
use std::time::Duration;

/// The largest input read: far more than any exercise needs.
pub const MAX_INPUT_BYTES: u64 = 1 << 20;

/// The largest image read: the PPM P3 of the largest camera image (4096 × 4096) as
/// raysteps and the book's canvas_to_ppm write it (8-bit values, at most four characters
/// each with its separator), and a MiB for a header and comments.
pub const MAX_IMAGE_BYTES: u64 = 4096 * 4096 * 3 * 4 + (1 << 20);

/// How long a device, FIFO or pipe may take to give its whole content.
pub const NON_REGULAR_WAIT: Duration = Duration::from_secs(3);

/// Why an input was not read.
#[derive(Debug)]
pub enum InputError {
    /// More than this many bytes.
    TooLarge(u64),
    /// A device, FIFO or pipe that did not end in time.
    NoEnd,
    /// Not text in UTF-8: the offset of the first bad byte.
    NotUtf8(usize),
    /// The system refused (no such file, permissions).
    Io(io::Error),
}

impl InputError {
    /// The sentence for a user: `shown` names the file, `what` says what it is ("problem
    /// file", "template").
    pub fn message(&self, shown: &str, what: &str) -> String {
        let kind = kind_text(what);
        match self {
            InputError::TooLarge(cap) => {
                let help = match what {
                    "problem file" | "variants template" => {
                        tr!("a problem file holds one exercise")
                    }
                    "answers file" => tr!("an answers file holds one student's answers"),
                    "template" | "catalogue" => {
                        tr!("a template or a catalogue is text of one document")
                    }
                    "image" => {
                        tr!(
                            "the PPM P3 of a 4096 × 4096 image with 8-bit values is smaller; give the image at the camera's size, as PNG (smaller than PPM)"
                        )
                    }
                    _ => tr!("give a smaller file"),
                };
                tr!(
                    "{shown}: {kind} is larger than {size} KiB; {help}",
                    shown,
                    kind,
                    size = cap / 1024,
                    help
                )
            }
            InputError::NoEnd => tr!(
                "{shown}: {kind} gave no end of file within {seconds} s; give a regular file",
                shown,
                kind,
                seconds = NON_REGULAR_WAIT.as_secs()
            ),
            InputError::NotUtf8(at) => {
                tr!(
                    "{shown}: byte {at} is not UTF-8; save the file as UTF-8 text",
                    shown,
                    at
                )
            }
            InputError::Io(e) => tr!(
                "{shown}: cannot read {kind} ({reason}); check the path",
                shown,
                kind,
                reason = io_reason(e)
            ),
        }
    }
}

/// What a file is, as a message names it, with its article.
fn kind_text(what: &str) -> String {
    match what {
        "problem file" => tr!("the problem file"),
        "variants template" => tr!("the variants template"),
        "answers file" => tr!("the answers file"),
        "template" => tr!("the template"),
        "catalogue" => tr!("the catalogue"),
        "image" => tr!("the image"),
        "obj model" => tr!("the obj model"),
        _ => tr!("the file"),
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message(&tr!("the input"), "file"))
    }
}

impl std::error::Error for InputError {}

/// An I/O error's reason without its "(os error N)" suffix.
fn io_reason(e: &io::Error) -> String {
    let text = e.to_string();
    match text.find(" (os error") {
        Some(at) => text[..at].to_owned(),
        None => text,
    }
}

/// At most `cap + 1` bytes of `reader`, so that "too large" can be told.
fn read_capped(reader: impl Read, cap: u64) -> io::Result<Vec<u8>> {
    let mut bytes = Vec::new();
    reader.take(cap + 1).read_to_end(&mut bytes)?;
    Ok(bytes)
}

/// Reads `reader` on its own thread, waiting at most [`NON_REGULAR_WAIT`] for its end.
fn read_with_deadline<R: Read + Send + 'static>(
    reader: R,
    cap: u64,
) -> Result<Vec<u8>, InputError> {
    let (send, receive) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = send.send(read_capped(reader, cap));
    });
    match receive.recv_timeout(NON_REGULAR_WAIT) {
        Ok(read) => read.map_err(InputError::Io),
        Err(_) => Err(InputError::NoEnd),
    }
}

fn checked(bytes: Vec<u8>) -> Result<String, InputError> {
    String::from_utf8(bytes).map_err(|e| InputError::NotUtf8(e.utf8_error().valid_up_to()))
}

/// The text of the file at `path`, bounded in size and time.
pub fn read_text(path: &Path) -> Result<String, InputError> {
    checked(read_bytes(path, MAX_INPUT_BYTES)?)
}

/// The bytes of the file at `path`, at most `cap` of them, bounded in time.
pub fn read_bytes(path: &Path, cap: u64) -> Result<Vec<u8>, InputError> {
    let meta = std::fs::metadata(path).map_err(InputError::Io)?;
    if meta.is_dir() {
        return Err(InputError::Io(io::Error::new(
            io::ErrorKind::IsADirectory,
            tr!("it is a folder"),
        )));
    }
    let bytes = if meta.is_file() {
        if meta.len() > cap {
            return Err(InputError::TooLarge(cap));
        }
        let file = std::fs::File::open(path).map_err(InputError::Io)?;
        read_capped(file, cap).map_err(InputError::Io)?
    } else {
        // Opening a FIFO waits for a writer: the open is on the reading thread too.
        read_with_deadline(OpenLater(path.to_path_buf(), None), cap)?
    };
    if bytes.len() as u64 > cap {
        return Err(InputError::TooLarge(cap));
    }
    Ok(bytes)
}

/// Standard input, bounded in size (in time by the command's budget: a pipe may be slow).
pub fn read_stdin() -> Result<String, InputError> {
    checked(stdin_bytes(MAX_INPUT_BYTES)?)
}

/// Standard input's bytes, at most `cap` of them.
pub fn stdin_bytes(cap: u64) -> Result<Vec<u8>, InputError> {
    let bytes = read_capped(io::stdin().lock(), cap).map_err(InputError::Io)?;
    if bytes.len() as u64 > cap {
        return Err(InputError::TooLarge(cap));
    }
    Ok(bytes)
}

/// A file opened at its first read, on the thread that reads it.
struct OpenLater(std::path::PathBuf, Option<std::fs::File>);

impl Read for OpenLater {
    fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        if self.1.is_none() {
            self.1 = Some(std::fs::File::open(&self.0)?);
        }
        self.1.as_mut().expect("opened above").read(buf)
    }
}
