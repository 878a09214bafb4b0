//! The command line's runs, one file per command: each resolves its arguments once (the
//! problem read, the language, the precision, the templates, the format's backend), calls
//! the library, and prints or writes what it made, all or none. [`supervise`] runs one
//! around it: the command line parsed, the limits set from [`work_of`], a failure printed.
//!
//! Failures carry their exit status ([`crate::status`]): bad input or usage, a limit, the
//! environment, a bug, and for a `check` or `compare` that found something wrong, with no
//! message, [`crate::status::WRONG`].

use std::path::{Path, PathBuf};
use std::time::Duration;

use crate::cli::{
    self, AccuracyArgs, Cli, Command, RenderArgs, ReportFormat, SolveArgs, TemplatesAction,
    VariantsArgs,
};
use crate::document::escape::{terminal_lines, terminal_text};
use crate::document::{self, Options, ReportError};
use crate::input;
use crate::output::{self, OutputFile, Publish};
use crate::problem::{EXAMPLES, Input, Problem};

macro_rules! say {
    ($($arg:tt)*) => { emit(&format!("{}\n", format_args!($($arg)*))) };
}

macro_rules! say_raw {
    ($($arg:tt)*) => { emit(&format!($($arg)*)) };
}

mod accuracy;
mod check;
mod compare;
mod exercise;
mod manual;
mod render;
mod schema;
mod solve;
pub(crate) mod supervise;
mod templates;
mod variants;
mod vectors;

/// The CPU time one command may use, unless it asks for more work or `--time-limit`.
pub const TIME_BUDGET: Duration = Duration::from_secs(10);

/// A failure and its exit status.
pub struct Failure {
    pub status: u8,
    pub message: String,
    /// The problem file's error itself, when the failure is the file's: its file, place
    /// and message apart, for a JSON error.
    pub place: Option<crate::problem::ProblemError>,
}

impl From<ReportError> for Failure {
    fn from(e: ReportError) -> Failure {
        let place = match &e {
            ReportError::Problem(p) | ReportError::Limit(p) => Some(p.clone()),
            _ => None,
        };
        Failure {
            status: e.exit_code(),
            message: e.to_string(),
            place,
        }
    }
}

impl Failure {
    /// A failure of `status` saying `message`, at no place of a file.
    pub fn new(status: u8, message: String) -> Failure {
        Failure {
            status,
            message,
            place: None,
        }
    }

    /// The failure as the JSON a program reads on standard output with `--format json`:
    /// `{"schema_version": 1, "error": {"kind", "status", "file", "line", "column",
    /// "message"}}` (file, line and column null when the failure has no place).
    pub fn json(&self) -> crate::contract::Versioned<ErrorJson> {
        let kind = match self.status {
            crate::status::WRONG => ErrorKind::Wrong,
            crate::status::BAD_INPUT => ErrorKind::BadInput,
            crate::status::LIMIT => ErrorKind::Limit,
            crate::status::ENVIRONMENT => ErrorKind::Environment,
            _ => ErrorKind::Bug,
        };
        let (file, at, message) = match &self.place {
            Some(p) => (
                Some(p.file.clone()),
                p.place.map(|at| (at.line, at.column)),
                p.message.clone(),
            ),
            None => (None, None, self.message.clone()),
        };
        crate::contract::Versioned::new(ErrorJson {
            error: ErrorBody {
                kind,
                status: self.status,
                file,
                line: at.map(|(l, _)| l),
                column: at.map(|(_, c)| c),
                message,
            },
        })
    }
}

/// The JSON of a command that failed, asked with `--format json`.
#[derive(serde::Serialize, schemars::JsonSchema)]
pub struct ErrorJson {
    /// What went wrong.
    pub error: ErrorBody,
}

/// A failure, for a program: its kind, its exit status, its place and its sentence.
#[derive(serde::Serialize, schemars::JsonSchema)]
pub struct ErrorBody {
    /// The kind of ending, named as the exit status's.
    pub kind: ErrorKind,
    /// The exit status the command ends with.
    pub status: u8,
    /// The file refused, when a file was.
    pub file: Option<String>,
    /// Its line, from 1, when the place is known.
    pub line: Option<usize>,
    /// Its column, from 1, when the place is known.
    pub column: Option<usize>,
    /// The one sentence also written to standard error, in the run's language.
    pub message: String,
}

/// The kinds of ending a failure can have, one per exit status ([`crate::status`]).
#[derive(serde::Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ErrorKind {
    /// A wrong answer or a differing image (exit 1).
    Wrong,
    /// Bad input or usage (exit 2).
    BadInput,
    /// A limit reached: time, memory or size (exit 3).
    Limit,
    /// The environment failed: a tool missing, a file that could not be written (exit 4).
    Environment,
    /// A bug in raysteps (exit 70).
    Bug,
}

/// A problem file refused at its place: bad input, with the place kept for JSON.
pub(crate) fn problem_failure(e: crate::problem::ProblemError) -> Failure {
    Failure::from(ReportError::Problem(e))
}

pub(crate) fn bad_input(message: String) -> Failure {
    Failure::new(crate::status::BAD_INPUT, message)
}

pub(crate) fn internal(message: String) -> Failure {
    Failure::new(crate::status::BUG, message)
}

/// Writes to standard output; a reader that went away (`| head`) ends the command
/// quietly, with status 0, instead of a panic.
pub(crate) fn emit(text: &str) {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    if out
        .write_all(text.as_bytes())
        .and_then(|()| out.flush())
        .is_err()
    {
        std::process::exit(0);
    }
}

/// The text of an input file (`-` for standard input), bounded in size and time.
pub(crate) fn read_input(path: &Path, what: &str) -> Result<(String, String), Failure> {
    let (text, shown) = if path == Path::new("-") {
        (input::read_stdin(), "<stdin>".to_owned())
    } else {
        (input::read_text(path), path.display().to_string())
    };
    let text = text.map_err(|e| {
        // A file past the size raysteps reads is a limit reached; any other, bad input.
        let status = if matches!(e, input::InputError::TooLarge(_)) {
            crate::status::LIMIT
        } else {
            crate::status::BAD_INPUT
        };
        Failure::new(status, e.message(&shown, what))
    })?;
    // A problem file's own `lang` writes the rest of the messages, unless the command
    // line chose one.
    if matches!(what, "problem file" | "variants template")
        && let Some(lang) = Input::asked_lang(&text)
    {
        crate::lang::file_asks(lang);
    }
    Ok((text, shown))
}

/// Reads the problem named on the command line: a file, `-` for standard input, or none
/// for the built-in Situation A. Returns the problem, its name for output files and its
/// name in messages.
pub(crate) fn load(file: Option<&Path>) -> Result<(Problem, String, String), Failure> {
    let Some(path) = file else {
        return Ok((
            Problem::situation_a(),
            "situation-a".into(),
            "situation-a.toml".into(),
        ));
    };
    let (text, shown) = read_input(path, "problem file")?;
    let stem = match path.file_stem() {
        Some(s) if path != Path::new("-") => output::portable_stem(&s.to_string_lossy(), false),
        _ => "problem".to_owned(),
    };
    let problem = Problem::from_toml(&text, &shown).map_err(problem_failure)?;
    Ok((problem, stem, shown))
}

/// Writes every file into `dir`, or none (see `crate::output`); `inputs` are never
/// replaced. `set` is the set's key (the command and its main file): several files form a
/// set that a later run of the same key replaces whole; a single file forms none.
pub(crate) fn write_all(
    dir: &Path,
    set: &str,
    files: &[(String, &[u8])],
    force: bool,
    inputs: &[&Path],
) -> Result<(), Failure> {
    let files: Vec<OutputFile> = files
        .iter()
        .map(|(name, bytes)| OutputFile {
            name: name.clone(),
            bytes,
        })
        .collect();
    let notify = |notice: &output::Notice| {
        note(&notice.to_string());
    };
    let how = Publish {
        dir,
        set: (files.len() > 1).then_some(set),
        force,
        inputs,
        notify: &notify,
    };
    output::publish(&how, &files).map_err(|e| Failure::new(e.exit_code(), e.to_string()))?;
    // What was written, each file named, or counted when there are many (a class).
    if files.len() <= MAX_NAMED_WRITES {
        for file in &files {
            note(&tr!(
                "wrote {path}",
                path = shown_path(&dir.join(&file.name))
            ));
        }
    } else {
        note(&tr!(
            "wrote {count} files in {dir}",
            count = files.len(),
            dir = shown_path(dir)
        ));
    }
    Ok(())
}

/// The most files a command names one by one as it writes them; more are counted.
const MAX_NAMED_WRITES: usize = 12;

/// A line for the user on standard error, `raysteps: …`, unless the run is `--quiet`.
pub(crate) fn note(text: &str) {
    if !crate::progress::is_quiet() {
        eprintln!("raysteps: {}", terminal_text(text));
    }
}

/// Reads what the problem file named on the command line holds, one object or a scene
/// (none: the built-in Situation A), with its name for output files and in messages.
pub(crate) fn load_input(file: Option<&Path>) -> Result<(Input, String, String), Failure> {
    let Some(path) = file else {
        let (problem, stem, shown) = load(None)?;
        return Ok((Input::Problem(Box::new(problem)), stem, shown));
    };
    let (text, shown) = read_input(path, "problem file")?;
    let stem = match path.file_stem() {
        Some(s) if path != Path::new("-") => output::portable_stem(&s.to_string_lossy(), false),
        _ => "problem".to_owned(),
    };
    let input = Input::from_toml(&text, &shown).map_err(problem_failure)?;
    Ok((input, stem, shown))
}

/// The problem file named on the command line, as the inputs a command must not overwrite.
pub(crate) fn inputs(file: Option<&Path>) -> Vec<&Path> {
    file.filter(|p| *p != Path::new("-")).into_iter().collect()
}

/// A path as the terminal shows it: a control or bidirectional character in a file name
/// written visibly (`\u{1b}`), never sent raw.
pub(crate) fn shown_path(path: &Path) -> String {
    terminal_text(&path.display().to_string())
}

/// The folder and file name of an output path.
pub(crate) fn split_path(path: &Path, default: &str) -> (PathBuf, String) {
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."))
        .to_path_buf();
    let name = path
        .file_name()
        .map_or(default.into(), |n| n.to_string_lossy().into_owned());
    (dir, name)
}

/// Runs the command the command line names.
pub fn run(cli: Cli) -> Result<(), Failure> {
    match cli.command {
        Command::Solve(args) => solve::run(args),
        Command::Render(args) => render::run(args),
        Command::Accuracy(args) => accuracy::run(args),
        Command::Compare(args) => compare::run(args),
        Command::Check(args) => check::run(args),
        Command::Exercise(args) => exercise::run(args),
        Command::Variants(args) => variants::run(args),
        Command::Templates {
            action: TemplatesAction::Export { dir, force },
        } => templates::export(dir, force),
        Command::Example(args) => templates::example(args),
        Command::Completions { shell } => manual::completions(shell),
        Command::Man => manual::man(),
        Command::Schema { output } => schema::print(output),
        Command::Mistakes { lang, format } => schema::mistakes(lang, format),
        Command::Vectors(args) => vectors::run(args),
    }
}

/// What a command is doing, for the sentence that stops it at a limit: the CPU time it
/// may use, what it is, and what helps.
pub struct Work {
    /// The CPU time the command may use, all threads together.
    pub budget: Duration,
    /// "the correction", "the class of 300 variants": what did not finish.
    pub what: String,
    /// What helps for this command, besides `--time-limit`.
    pub helps: String,
    /// The memory ceiling's sentence for this command.
    pub memory: &'static &'static str,
}

pub static MEMORY_EXACT: &str = "raysteps: the computation needs more than 1 GiB of memory and was \
    stopped (exact arithmetic on these numbers grows too large); use smaller numbers, or \
    --precision f64\n";
pub static MEMORY_RENDER: &str = "raysteps: the figure needs more than 1 GiB of memory and was \
    stopped; use a smaller --size\n";
pub static MEMORY_FLOAT: &str = "raysteps: the computation needs more than 1 GiB of memory and \
    was stopped; use a smaller model, or fewer objects\n";
pub static MEMORY_CAMERA: &str = "raysteps: the camera's image needs more than 1 GiB of memory \
    and was stopped; use a smaller camera, or fewer objects\n";
pub static MEMORY_COMPARE: &str = "raysteps: the comparison needs more than 1 GiB of memory and \
    was stopped; use a smaller camera, or fewer objects\n";
pub static MEMORY_CLASS: &str = "raysteps: the class needs more than 1 GiB of memory and was \
    stopped; use a smaller --count, or --no-figure\n";
pub static MEMORY_CHECK: &str = "raysteps: judging the answers needs more than 1 GiB of memory \
    and was stopped; an answer is too large to judge: write it shorter\n";
pub const MEMORY_OTHER: &str = "raysteps: the command needs more than 1 GiB of memory and was \
    stopped; use smaller numbers, or fewer problems\n";

pub static MEMORY_EXACT_FR: &str = "raysteps : le calcul demande plus de 1 Gio de mémoire et a \
    été arrêté (l'arithmétique exacte sur ces nombres grandit trop) ; utiliser de plus petits \
    nombres, ou --precision f64\n";
pub static MEMORY_RENDER_FR: &str = "raysteps : la figure demande plus de 1 Gio de mémoire et a été \
    arrêtée ; utiliser une --size plus petite\n";
pub static MEMORY_FLOAT_FR: &str = "raysteps : le calcul demande plus de 1 Gio de mémoire et a été \
    arrêté ; utiliser un modèle plus petit, ou moins d'objets\n";
pub static MEMORY_CAMERA_FR: &str = "raysteps : l'image de la caméra demande plus de 1 Gio de \
    mémoire et a été arrêtée ; utiliser une caméra plus petite, ou moins d'objets\n";
pub static MEMORY_COMPARE_FR: &str = "raysteps : la comparaison demande plus de 1 Gio de mémoire et \
    a été arrêtée ; utiliser une caméra plus petite, ou moins d'objets\n";
pub static MEMORY_CLASS_FR: &str = "raysteps : la classe demande plus de 1 Gio de mémoire et a été \
    arrêtée ; utiliser un --count plus petit, ou --no-figure\n";
pub static MEMORY_CHECK_FR: &str = "raysteps : juger les réponses demande plus de 1 Gio de mémoire \
    et a été arrêté ; une réponse est trop grande pour être jugée : l'écrire plus court\n";
pub static MEMORY_OTHER_FR: &str = "raysteps : la commande demande plus de 1 Gio de mémoire et a \
    été arrêtée ; utiliser de plus petits nombres, ou moins de problèmes\n";

/// The memory ceiling's sentence in the messages' language.
fn memory(en: &'static &'static str, fr: &'static &'static str) -> &'static &'static str {
    match crate::lang::current() {
        crate::lang::Lang::En => en,
        crate::lang::Lang::Fr => fr,
    }
}

/// The work `command` asks, before any input is read (the library grants more for what it
/// finds, see `crate::limits::grant`). A command asked for many problems gets a budget
/// in proportion: 20 ms a problem of a random accuracy run, 100 ms a variant of a class
/// and 400 ms more for each figure of its key (a debug build on one core draws one in
/// 0.3 s), 5 µs a pixel of a figure (a debug build draws 4096×4096 in some 30 s of CPU).
pub fn work_of(command: &Command, time_limit: Option<u64>) -> Work {
    let base = TIME_BUDGET;
    let (budget, what, helps, memory) = match command {
        Command::Solve(SolveArgs { precision, .. }) => (
            base,
            tr!("the correction"),
            if matches!(
                precision,
                document::Precision::F64 | document::Precision::F32
            ) {
                tr!("use a smaller model, or fewer objects")
            } else {
                tr!("exact arithmetic on these numbers may grow too large: use --precision f64")
            },
            if matches!(
                precision,
                document::Precision::F64 | document::Precision::F32
            ) {
                memory(&MEMORY_FLOAT, &MEMORY_FLOAT_FR)
            } else {
                memory(&MEMORY_EXACT, &MEMORY_EXACT_FR)
            },
        ),
        Command::Render(RenderArgs { size, camera, .. }) => {
            let pixels = u64::from(size.0) * u64::from(size.1);
            (
                base.max(Duration::from_micros(5 * pixels)),
                if *camera {
                    tr!("the camera's image")
                } else {
                    tr!(
                        "the {width}×{height} figure",
                        width = size.0,
                        height = size.1
                    )
                },
                if *camera {
                    tr!("use a smaller camera, or fewer objects")
                } else {
                    tr!("use a smaller --size")
                },
                if *camera {
                    memory(&MEMORY_CAMERA, &MEMORY_CAMERA_FR)
                } else {
                    memory(&MEMORY_RENDER, &MEMORY_RENDER_FR)
                },
            )
        }
        Command::Accuracy(AccuracyArgs {
            random: Some(n), ..
        }) => (
            base.max(Duration::from_millis(20 * u64::from(*n))),
            tr!("the accuracy run of {n} problems", n),
            tr!("use a smaller --random"),
            memory(&MEMORY_OTHER, &MEMORY_OTHER_FR),
        ),
        Command::Accuracy(_) => (
            base,
            tr!("the accuracy tables"),
            tr!("use smaller numbers"),
            memory(&MEMORY_EXACT, &MEMORY_EXACT_FR),
        ),
        Command::Variants(VariantsArgs {
            count, no_figure, ..
        }) => {
            let each = if *no_figure { 100 } else { 500 };
            (
                base.max(Duration::from_millis(each * u64::from(*count))),
                tr!("the class of {count} {count?variant|variants}", count),
                tr!("use a smaller --count, or --no-figure"),
                memory(&MEMORY_CLASS, &MEMORY_CLASS_FR),
            )
        }
        Command::Compare(_) => (
            base,
            tr!("the comparison (eleven renders of the camera's image and its worked pixel)"),
            tr!("use a smaller camera, or fewer lights, objects or bounces"),
            memory(&MEMORY_COMPARE, &MEMORY_COMPARE_FR),
        ),
        Command::Check(_) => (
            base,
            tr!("judging the answers"),
            tr!("an answer may be too large to judge: write it shorter"),
            memory(&MEMORY_CHECK, &MEMORY_CHECK_FR),
        ),
        Command::Exercise(_) => (
            base,
            tr!("the exercise page"),
            tr!("exact arithmetic on these numbers may grow too large: use smaller numbers"),
            memory(&MEMORY_EXACT, &MEMORY_EXACT_FR),
        ),
        Command::Vectors(crate::cli::VectorsArgs {
            random: Some(n), ..
        }) => (
            base.max(Duration::from_millis(50 * *n)),
            tr!("the suite of {n} problems' vectors", n),
            tr!("use a smaller --random"),
            memory(&MEMORY_OTHER, &MEMORY_OTHER_FR),
        ),
        Command::Vectors(_) => (
            base,
            tr!("the test vectors"),
            tr!("use smaller numbers"),
            memory(&MEMORY_EXACT, &MEMORY_EXACT_FR),
        ),
        Command::Templates { .. }
        | Command::Example(_)
        | Command::Completions { .. }
        | Command::Man
        | Command::Mistakes { .. }
        | Command::Schema { .. } => (
            base,
            tr!("the command"),
            String::new(),
            memory(&MEMORY_OTHER, &MEMORY_OTHER_FR),
        ),
    };
    Work {
        budget: time_limit.map_or(budget, Duration::from_secs),
        what,
        helps,
        memory,
    }
}
