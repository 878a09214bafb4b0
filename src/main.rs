//! The `raysteps` binary: parse the command line, run the library, print errors once.
//! Exit status: 0 on success, 2 for bad input or usage, 1 for anything else.
//!
//! Limits, so that no input can exhaust the machine: every input is read through
//! `raysteps::input` (at most 1 MiB, a device or FIFO at most 3 s); a command has
//! `TIME_BUDGET` of CPU time to finish (more in proportion to the work it asks, or
//! `--time-limit`) and `MEMORY_CEILING` bytes of memory, past which it stops with a
//! message naming what ran out and what helps; output files are written through `raysteps::output`, all or none, and never
//! over an existing file without `--force`.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Duration;

use clap::Parser;
use raysteps::accuracy;
use raysteps::class::{check, compare, exercise, moodle, sheet, variants};
use raysteps::cli::{self, Cli, Command, ReportFormat, TemplatesAction};
use raysteps::document::escape::{terminal_lines, terminal_text};
use raysteps::document::{self, Options, ReportError};
use raysteps::input;
use raysteps::output::{self, OutputFile, Publish};
use raysteps::problem::{EXAMPLES, Input, Problem};

/// A failure and its exit status.
struct Failure {
    status: u8,
    message: String,
}

impl From<ReportError> for Failure {
    fn from(e: ReportError) -> Failure {
        Failure {
            status: e.exit_code(),
            message: e.to_string(),
        }
    }
}

fn bad_input(message: String) -> Failure {
    Failure { status: 2, message }
}

fn internal(message: String) -> Failure {
    Failure { status: 1, message }
}

/// Writes to standard output; a reader that went away (`| head`) ends the command
/// quietly, with status 0, instead of a panic.
fn emit(text: &str) {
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

macro_rules! say {
    ($($arg:tt)*) => { emit(&format!("{}\n", format_args!($($arg)*))) };
}

macro_rules! say_raw {
    ($($arg:tt)*) => { emit(&format!($($arg)*)) };
}

/// The CPU time one command may use, unless it asks for more work or `--time-limit`.
const TIME_BUDGET: Duration = Duration::from_secs(10);

/// The most memory one command may use.
const MEMORY_CEILING: usize = 1 << 30;

#[global_allocator]
static ALLOCATOR: raysteps::limits::Ceiling =
    raysteps::limits::Ceiling::new(MEMORY_CEILING, MEMORY_OTHER);

/// The text of an input file (`-` for standard input), bounded in size and time.
fn read_input(path: &Path, what: &str) -> Result<(String, String), Failure> {
    let (text, shown) = if path == Path::new("-") {
        (input::read_stdin(), "<stdin>".to_owned())
    } else {
        (input::read_text(path), path.display().to_string())
    };
    let text = text.map_err(|e| bad_input(e.message(&shown, what)))?;
    Ok((text, shown))
}

/// Reads the problem named on the command line: a file, `-` for standard input, or none
/// for the built-in Situation A. Returns the problem, its name for output files and its
/// name in messages.
fn load(file: Option<&Path>) -> Result<(Problem, String, String), Failure> {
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
    let problem = Problem::from_toml(&text, &shown).map_err(|e| bad_input(e.to_string()))?;
    Ok((problem, stem, shown))
}

/// Writes every file into `dir`, or none (see `raysteps::output`); `inputs` are never
/// replaced.
fn write_all(
    dir: &Path,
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
        eprintln!("raysteps: {}", terminal_text(&notice.to_string()));
    };
    let how = Publish {
        dir,
        force,
        inputs,
        notify: &notify,
    };
    output::publish(&how, &files).map_err(|e| Failure {
        status: e.exit_code(),
        message: e.to_string(),
    })
}

/// Reads what the problem file named on the command line holds, one object or a scene
/// (none: the built-in Situation A), with its name for output files and in messages.
fn load_input(file: Option<&Path>) -> Result<(Input, String, String), Failure> {
    let Some(path) = file else {
        let (problem, stem, shown) = load(None)?;
        return Ok((Input::Problem(Box::new(problem)), stem, shown));
    };
    let (text, shown) = read_input(path, "problem file")?;
    let stem = match path.file_stem() {
        Some(s) if path != Path::new("-") => output::portable_stem(&s.to_string_lossy(), false),
        _ => "problem".to_owned(),
    };
    let input = Input::from_toml(&text, &shown).map_err(|e| bad_input(e.to_string()))?;
    Ok((input, stem, shown))
}

/// The problem file named on the command line, as the inputs a command must not overwrite.
fn inputs(file: Option<&Path>) -> Vec<&Path> {
    file.filter(|p| *p != Path::new("-")).into_iter().collect()
}

/// A path as the terminal shows it: a control or bidirectional character in a file name
/// written visibly (`\u{1b}`), never sent raw.
fn shown_path(path: &Path) -> String {
    terminal_text(&path.display().to_string())
}

/// The folder and file name of an output path.
fn split_path(path: &Path, default: &str) -> (PathBuf, String) {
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

fn run(cli: Cli) -> Result<(), Failure> {
    match cli.command {
        Command::Solve {
            file,
            format,
            lang,
            precision,
            output,
            fragment,
            digits,
            max_exact,
            templates,
            no_figure,
            force,
        } => {
            let (input, stem, shown) = load_input(file.as_deref())?;
            let options = Options {
                lang,
                precision,
                file: shown,
                digits: usize::from(digits),
                max_exact_len: max_exact,
                fragment,
                templates,
                figure: !no_figure,
                figure_file: output
                    .is_some()
                    .then(|| format!("{}.png", output::portable_stem(&stem, true))),
                ..Options::new(format)
            };
            let document = document::render_input(&input, &options)?;
            if document.text && output.is_none() {
                say_raw!("{}", String::from_utf8_lossy(&document.body));
                return Ok(());
            }
            // A PDF is never printed to the terminal: without -o it goes to this folder.
            let dir = output.unwrap_or_else(|| PathBuf::from("."));
            let name = format!("{stem}.{}", format.extension());
            let mut files: Vec<(String, &[u8])> = vec![(name.clone(), &document.body)];
            files.extend(
                document
                    .files
                    .iter()
                    .map(|(n, b)| (n.clone(), b.as_slice())),
            );
            write_all(&dir, &files, force, &inputs(file.as_deref()))?;
            if !document.text {
                eprintln!("raysteps: wrote {}", shown_path(&dir.join(&name)));
            }
            Ok(())
        }
        Command::Render {
            file,
            output,
            size,
            lang,
            camera,
            force,
        } => {
            let (input, _, shown) = load_input(file.as_deref())?;
            let options = Options {
                lang,
                file: shown,
                figure_size: size,
                ..Options::new(document::Format::Json)
            };
            let ppm = output
                .extension()
                .is_some_and(|e| e.eq_ignore_ascii_case("ppm"));
            let bytes = match (camera, ppm) {
                (true, true) => document::CameraImage::of(&input, &options)?
                    .raster(
                        raysteps::figure::image::Aim::BOOK,
                        raysteps::solve::world::Departures::NONE,
                        None,
                    )
                    .to_ppm(),
                (true, false) => document::camera_image_png(&input, &options)?,
                (false, true) => {
                    return Err(bad_input(
                        "a .ppm file holds a camera's image: add --camera, or name the figure .png"
                            .into(),
                    ));
                }
                (false, false) => document::input_figure_png(&input, &options)?,
            };
            let (dir, name) = split_path(&output, "figure.png");
            write_all(&dir, &[(name, &bytes)], force, &inputs(file.as_deref()))
        }
        Command::Accuracy {
            file,
            suite,
            random,
            seed,
            family,
            format,
            plot,
            force,
        } => {
            if let Some(count) = random {
                let family = match family {
                    cli::FamilyArg::Teacher => accuracy::random::Family::Teacher,
                    cli::FamilyArg::Extreme => accuracy::random::Family::Extreme,
                    cli::FamilyArg::All => accuracy::random::Family::All,
                };
                let report = accuracy::random::run(count as usize, seed, family);
                if let Some(path) = &plot {
                    let svg = report.plot_svg();
                    let (dir, name) = split_path(path, "plot.svg");
                    write_all(&dir, &[(name, svg.as_bytes())], force, &[])?;
                }
                match format {
                    cli::TableFormat::Md => say!("{}", report.markdown()),
                    cli::TableFormat::Json => {
                        let json = serde_json::to_string_pretty(&report)
                            .map_err(|e| internal(e.to_string()))?;
                        say!("{json}");
                    }
                }
                return Ok(());
            }
            let budget = Duration::from_millis(60);
            let tables = match suite.as_deref() {
                None => {
                    let (problem, stem, shown) = load(file.as_deref())?;
                    let table = accuracy::measure(&stem, &problem, budget)
                        .map_err(|e| bad_input(format!("{shown}: {e}")))?;
                    vec![table]
                }
                Some(name) => accuracy::run_suite(name, budget).map_err(bad_input)?,
            };
            if let Some(path) = &plot {
                let svg = accuracy::distance_plot().map_err(bad_input)?;
                let (dir, name) = split_path(path, "plot.svg");
                write_all(&dir, &[(name, svg.as_bytes())], force, &[])?;
            }
            match format {
                cli::TableFormat::Md => {
                    for t in &tables {
                        say!("{}", t.markdown());
                    }
                }
                cli::TableFormat::Json => {
                    let json = serde_json::to_string_pretty(&tables)
                        .map_err(|e| internal(e.to_string()))?;
                    say!("{json}");
                }
            }
            Ok(())
        }
        Command::Exercise {
            file,
            output,
            lang,
            steps,
            image,
            reveal,
            judging,
            templates,
            force,
        } => {
            let (input, stem, shown) = load_input(file.as_deref())?;
            let options = Options {
                lang,
                file: shown,
                templates,
                ..Options::new(document::Format::Html)
            };
            let page = if image {
                compare::image_page(&input, &options)?
            } else {
                let spec = exercise::Exercise {
                    steps,
                    reveal,
                    judging: judging.judging(),
                };
                exercise::exercise_page_of(&input, &spec, &options, None)?
            };
            match output {
                None => say_raw!("{page}"),
                Some(dir) => write_all(
                    &dir,
                    &[(format!("{stem}.html"), page.as_bytes())],
                    force,
                    &inputs(file.as_deref()),
                )?,
            }
            Ok(())
        }
        Command::Check {
            problem,
            answers,
            judging,
            lang,
            format,
        } => {
            let (input, _, _) = load_input(Some(&problem))?;
            let (text, shown) = read_input(&answers, "answers file")?;
            let lang = lang.or(input.lang()).unwrap_or_default();
            let report = check::check_input(&input, &text, &shown, judging.judging(), lang)
                .map_err(|e| bad_input(e.to_string()))?;
            match format {
                ReportFormat::Text => {
                    let t = document::strings(lang, None)?;
                    say_raw!("{}", terminal_lines(&report.to_text(&t, &shown)));
                }
                ReportFormat::Json => {
                    let json = serde_json::to_string_pretty(&report)
                        .map_err(|e| bad_input(e.to_string()))?;
                    say_raw!("{json}\n");
                }
            }
            if report.all_correct() {
                Ok(())
            } else {
                Err(Failure {
                    status: 1,
                    message: String::new(),
                })
            }
        }
        Command::Compare {
            scene,
            image,
            output,
            pixels,
            format,
            lang,
            templates,
            force,
        } => {
            let (input, stem, shown) = load_input(Some(&scene))?;
            let image_shown = image.display().to_string();
            let bytes = if image == Path::new("-") {
                input::stdin_bytes(input::MAX_IMAGE_BYTES)
            } else {
                input::read_bytes(&image, input::MAX_IMAGE_BYTES)
            }
            .map_err(|e| bad_input(e.message(&image_shown, "image")))?;
            let student = raysteps::figure::raster::Raster::read(&bytes)
                .map_err(|e| bad_input(format!("{image_shown}: {e}")))?;
            let lang = lang.or(input.lang()).unwrap_or_default();
            let comparison = compare::compare(compare::Request {
                input: &input,
                file: &shown,
                student,
                image_file: &image_shown,
                pixels: &pixels,
                format: format.format(),
                lang,
                templates: templates.clone(),
            })?;
            let names = compare::Names {
                scene: shown.clone(),
                image: image_shown,
            };
            let (report, pictures) = compare::report(
                &comparison,
                format.format(),
                lang,
                &names,
                templates.as_deref(),
                output.is_some(),
            )?;
            match &output {
                None if format == cli::CompareFormat::Md => say_raw!("{}", terminal_lines(&report)),
                None => say_raw!("{report}"),
                Some(dir) => {
                    let name = format!("{stem}-compare.{}", format.extension());
                    let mut files: Vec<(String, &[u8])> = vec![(name.clone(), report.as_bytes())];
                    files.extend(pictures.iter().map(|(n, b)| (n.clone(), b.as_slice())));
                    let keep = [scene.as_path(), image.as_path()];
                    write_all(dir, &files, force, &keep)?;
                    eprintln!("raysteps: wrote {}", shown_path(&dir.join(&name)));
                }
            }
            if comparison.differing == 0 {
                Ok(())
            } else {
                Err(Failure {
                    status: 1,
                    message: String::new(),
                })
            }
        }
        Command::Variants {
            template,
            count,
            seed,
            output,
            format,
            lang,
            judging,
            templates,
            no_figure,
            force,
        } => {
            let (text, shown) = read_input(&template, "variants template")?;
            let variants = variants::generate(&text, &shown, count as usize, seed)
                .map_err(|e| bad_input(e.to_string()))?;
            let title = variants
                .first()
                .and_then(|v| v.title(lang.unwrap_or_default()));
            let mut files: Vec<(String, Vec<u8>)> = variants
                .iter()
                .map(|v| {
                    (
                        format!("variant-{:02}.toml", v.number),
                        v.toml.clone().into_bytes(),
                    )
                })
                .collect();
            let class_format = match format {
                cli::VariantsFormat::Moodle | cli::VariantsFormat::Exercise => None,
                cli::VariantsFormat::Md => Some(document::Format::Markdown),
                cli::VariantsFormat::Tex => Some(document::Format::Latex),
                cli::VariantsFormat::Html => Some(document::Format::Html),
            };
            let options = Options {
                lang,
                file: shown.clone(),
                templates,
                figure: !no_figure,
                ..Options::new(class_format.unwrap_or(document::Format::Html))
            };
            let judging = judging.judging();
            match (format, class_format) {
                (_, Some(_)) => {
                    let class = sheet::sheet_and_key(&variants, title.as_deref(), &options)?;
                    let ext = options.format.extension();
                    files.push((format!("sheet.{ext}"), class.sheet.into_bytes()));
                    files.push((format!("key.{ext}"), class.key.into_bytes()));
                    files.extend(class.figures);
                }
                (cli::VariantsFormat::Exercise, None) => {
                    let spec = exercise::Exercise {
                        steps: None,
                        reveal: exercise::Reveal::default(),
                        judging,
                    };
                    let pages =
                        exercise::variant_pages(&variants, title.as_deref(), &spec, &options)?;
                    files.extend(pages.into_iter().map(|(n, p)| (n, p.into_bytes())));
                }
                (_, None) => {
                    let quiz = moodle::moodle_xml(
                        &variants,
                        title.as_deref().unwrap_or("raysteps"),
                        judging,
                        &options,
                    )?;
                    files.push(("quiz.xml".into(), quiz.into_bytes()));
                }
            }
            let refs: Vec<(String, &[u8])> = files
                .iter()
                .map(|(n, b)| (n.clone(), b.as_slice()))
                .collect();
            write_all(&output, &refs, force, &[&template])?;
            for (name, _) in &files {
                say!("{}", shown_path(&output.join(name)));
            }
            Ok(())
        }
        Command::Templates {
            action: TemplatesAction::Export { dir, force },
        } => {
            // A teacher's edited templates are never replaced without --force.
            let exported = document::template_files();
            let files: Vec<(String, &[u8])> = exported
                .iter()
                .map(|(file, text)| (file.clone(), text.as_bytes()))
                .collect();
            write_all(&dir, &files, force, &[])?;
            for (file, _) in &files {
                say!("{}", shown_path(&dir.join(file)));
            }
            Ok(())
        }
        Command::Example { name, list } => {
            if list {
                for (name, _) in EXAMPLES {
                    say!("{name}");
                }
                return Ok(());
            }
            match EXAMPLES.iter().find(|(n, _)| *n == name) {
                Some((_, text)) => {
                    say_raw!("{text}");
                    Ok(())
                }
                None => {
                    let names: Vec<&str> = EXAMPLES.iter().map(|(n, _)| *n).collect();
                    Err(bad_input(format!(
                        "no example named \"{name}\"; the examples are {}",
                        names.join(", ")
                    )))
                }
            }
        }
    }
}

/// What a command is doing, for the sentence that stops it at a limit: the CPU time it
/// may use, what it is, and what helps.
struct Work {
    /// The CPU time the command may use, all threads together.
    budget: Duration,
    /// "the correction", "the class of 300 variants": what did not finish.
    what: String,
    /// What helps for this command, besides `--time-limit`.
    helps: &'static str,
    /// The memory ceiling's sentence for this command.
    memory: &'static &'static str,
}

static MEMORY_EXACT: &str = "raysteps: the computation needs more than 1 GiB of memory and was \
    stopped (exact arithmetic on these numbers grows too large); use smaller numbers, or \
    --precision f64\n";
static MEMORY_RENDER: &str = "raysteps: the image needs more than 1 GiB of memory and was \
    stopped; use a smaller --size, or a smaller camera\n";
static MEMORY_CLASS: &str = "raysteps: the class needs more than 1 GiB of memory and was \
    stopped; use a smaller --count, or --no-figure\n";
static MEMORY_CHECK: &str = "raysteps: judging the answers needs more than 1 GiB of memory \
    and was stopped; an answer is too large to judge: write it shorter\n";
static MEMORY_OTHER: &str = "raysteps: the command needs more than 1 GiB of memory and was \
    stopped; use smaller numbers, or fewer problems\n";

/// The work `command` asks, before any input is read (the library grants more for what it
/// finds, see `raysteps::limits::grant`). A command asked for many problems gets a budget
/// in proportion: 20 ms a problem of a random accuracy run, 100 ms a variant of a class
/// and 400 ms more for each figure of its key (a debug build on one core draws one in
/// 0.3 s), 5 µs a pixel of a figure (a debug build draws 4096×4096 in some 30 s of CPU).
fn work_of(command: &Command, time_limit: Option<u64>) -> Work {
    let base = TIME_BUDGET;
    let (budget, what, helps, memory) = match command {
        Command::Solve { precision, .. } => (
            base,
            "the correction".to_owned(),
            if *precision == document::Precision::F64 {
                "use smaller numbers"
            } else {
                "exact arithmetic on these numbers may grow too large: use --precision f64"
            },
            &MEMORY_EXACT,
        ),
        Command::Render { size, camera, .. } => {
            let pixels = u64::from(size.0) * u64::from(size.1);
            (
                base.max(Duration::from_micros(5 * pixels)),
                if *camera {
                    "the camera's image".to_owned()
                } else {
                    format!("the {}×{} figure", size.0, size.1)
                },
                "use a smaller --size, or a smaller camera",
                &MEMORY_RENDER,
            )
        }
        Command::Accuracy {
            random: Some(n), ..
        } => (
            base.max(Duration::from_millis(20 * u64::from(*n))),
            format!("the accuracy run of {n} problems"),
            "use a smaller --random",
            &MEMORY_OTHER,
        ),
        Command::Accuracy { .. } => (
            base,
            "the accuracy tables".to_owned(),
            "use smaller numbers",
            &MEMORY_EXACT,
        ),
        Command::Variants {
            count, no_figure, ..
        } => {
            let each = if *no_figure { 100 } else { 500 };
            (
                base.max(Duration::from_millis(each * u64::from(*count))),
                format!("the class of {count} variants"),
                "use a smaller --count, or --no-figure",
                &MEMORY_CLASS,
            )
        }
        Command::Compare { .. } => (
            base,
            "the comparison (eleven renders of the camera's image and its worked pixel)".to_owned(),
            "use a smaller camera, or fewer lights, objects or bounces",
            &MEMORY_RENDER,
        ),
        Command::Check { .. } => (
            base,
            "judging the answers".to_owned(),
            "an answer may be too large to judge: write it shorter",
            &MEMORY_CHECK,
        ),
        Command::Exercise { .. } => (
            base,
            "the exercise page".to_owned(),
            "exact arithmetic on these numbers may grow too large: use smaller numbers",
            &MEMORY_EXACT,
        ),
        Command::Templates { .. } | Command::Example { .. } => {
            (base, "the command".to_owned(), "", &MEMORY_OTHER)
        }
    };
    Work {
        budget: time_limit.map_or(budget, Duration::from_secs),
        what,
        helps,
        memory,
    }
}

/// How long a command may wait, in wall-clock time, for all its budget of CPU time: a
/// command that waits (for a pipe that gives no end, on a machine that starves it) is
/// stopped only past this many times its budget.
const WALL_FACTOR: u32 = 30;

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let status = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(status);
        }
    };
    // The work runs beside a clock of the process's CPU time: past the budget the process
    // stops, before any file has been written (files are written last, all at once). A
    // busy machine, which only slows the work, never stops it.
    // Long work shows its progress where someone watches it.
    if std::io::IsTerminal::is_terminal(&std::io::stderr()) {
        raysteps::progress::enable();
    }
    let work = work_of(&cli.command, cli.time_limit);
    let fixed = cli.time_limit.is_some();
    ALLOCATOR.say(work.memory);
    raysteps::limits::set_budget(work.budget, fixed);
    let (done, finished) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        // A field grown past the limit where no entry point caught it still ends cleanly.
        let outcome = raysteps::exact::within_limits(|| run(cli)).unwrap_or_else(|e| {
            Err(bad_input(format!(
                "{e}; use smaller numbers, or --precision f64"
            )))
        });
        let _ = done.send(outcome);
    });
    let started = std::time::Instant::now();
    let outcome = loop {
        let budget = raysteps::limits::budget().unwrap_or(work.budget);
        match finished.recv_timeout(Duration::from_millis(50)) {
            Ok(outcome) => break outcome,
            // The worker ended without an answer: it panicked, and its message is printed.
            Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => {
                break Err(internal(
                    "an internal error stopped the computation; please report it with the \
                     problem file"
                        .into(),
                ));
            }
            Err(std::sync::mpsc::RecvTimeoutError::Timeout) => {}
        }
        let helps = if work.helps.is_empty() {
            String::new()
        } else {
            format!("{}, or ", work.helps)
        };
        if raysteps::limits::process_cpu_time() > budget {
            break Err(bad_input(format!(
                "{} did not finish within its {} s of CPU time; {helps}give it more with \
                 --time-limit SECONDS",
                work.what,
                budget.as_secs()
            )));
        }
        if started.elapsed() > budget * WALL_FACTOR {
            break Err(bad_input(format!(
                "{} waited {} s without finishing (for its input, or on a machine too busy to \
                 run it); give the input as a file, or try again later",
                work.what,
                started.elapsed().as_secs()
            )));
        }
    };
    // Nothing started for this command outlives it: pdflatex's process groups end and
    // their folders go, whether the work finished or was stopped.
    raysteps::document::pdflatex::end_all();
    match outcome {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => {
            if !f.message.is_empty() {
                eprintln!("raysteps: {}", terminal_text(&f.message));
            }
            ExitCode::from(f.status)
        }
    }
}
