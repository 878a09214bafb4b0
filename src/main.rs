//! The `raysteps` binary: parse the command line, run the library, print errors once.
//! Exit status: 0 on success, 2 for bad input or usage, 1 for anything else.
//!
//! Limits, so that no input can exhaust the machine: a problem file is at most
//! `MAX_PROBLEM_BYTES`; a command has `TIME_BUDGET` to finish, after which it stops with a
//! message that suggests floating point; output files are written only when every one of
//! them is ready, each through a temporary file, and never over an existing file without
//! `--force`.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Duration;

use clap::Parser;
use raysteps::cli::{self, Cli, Command, TemplatesAction};
use raysteps::problem::{EXAMPLES, Lang, Problem};
use raysteps::report::{self, Document, Options, ReportError};

/// A failure and its exit status.
struct Failure {
    status: u8,
    message: String,
}

impl From<ReportError> for Failure {
    fn from(e: ReportError) -> Failure {
        let status = if matches!(e, ReportError::Input(_)) {
            2
        } else {
            1
        };
        Failure {
            status,
            message: e.to_string(),
        }
    }
}

fn input(message: String) -> Failure {
    Failure { status: 2, message }
}

/// The largest problem file read: far more than any exercise needs.
const MAX_PROBLEM_BYTES: u64 = 1 << 20;

/// How long one command may run.
const TIME_BUDGET: Duration = Duration::from_secs(10);

fn too_big(shown: &str) -> Failure {
    input(format!(
        "{shown}: the problem is larger than {} KiB; a problem file holds one exercise",
        MAX_PROBLEM_BYTES / 1024
    ))
}

/// Reads the problem named on the command line: a file, `-` for standard input, or none
/// for the built-in Situation A. Returns the problem and its name for output files.
fn load(file: Option<&Path>) -> Result<(Problem, String, String), Failure> {
    let Some(path) = file else {
        return Ok((
            Problem::situation_a(),
            "situation-a".into(),
            "situation-a.toml".into(),
        ));
    };
    let (text, shown, stem) = if path == Path::new("-") {
        let mut bytes = Vec::new();
        std::io::stdin()
            .take(MAX_PROBLEM_BYTES + 1)
            .read_to_end(&mut bytes)
            .map_err(|e| input(format!("<stdin>: cannot read the problem: {e}")))?;
        if bytes.len() as u64 > MAX_PROBLEM_BYTES {
            return Err(too_big("<stdin>"));
        }
        (bytes, "<stdin>".to_owned(), "problem".to_owned())
    } else {
        let shown = path.display().to_string();
        if std::fs::metadata(path).is_ok_and(|m| m.len() > MAX_PROBLEM_BYTES) {
            return Err(too_big(&shown));
        }
        let bytes = std::fs::read(path).map_err(|e| {
            input(format!(
                "{shown}: cannot read the problem file ({e}); check the path"
            ))
        })?;
        let stem = path
            .file_stem()
            .map_or("problem".into(), |s| s.to_string_lossy().into_owned());
        (bytes, shown, stem)
    };
    let text = String::from_utf8(text).map_err(|e| {
        let at = e.utf8_error().valid_up_to();
        input(format!(
            "{shown}: byte {at} is not UTF-8; save the file as UTF-8 text"
        ))
    })?;
    let problem = Problem::from_toml(&text, &shown).map_err(|e| input(e.to_string()))?;
    Ok((problem, stem, shown))
}

/// Writes every file into `dir`, or none: existing files are refused without `force`
/// before anything is written, and each file goes through a temporary file and a rename,
/// so a failure leaves no partial file.
fn write_all(dir: &Path, files: &[(String, &[u8])], force: bool) -> Result<(), Failure> {
    if !force && let Some((name, _)) = files.iter().find(|(name, _)| dir.join(name).exists()) {
        return Err(input(format!(
            "{} already exists; use --force to replace it, or another -o",
            dir.join(name).display()
        )));
    }
    for (name, bytes) in files {
        let fail = |e: std::io::Error| Failure {
            status: 1,
            message: format!("{}: cannot write ({e})", dir.join(name).display()),
        };
        std::fs::create_dir_all(dir).map_err(fail)?;
        let tmp = dir.join(format!(".{name}.tmp"));
        let written = std::fs::File::create(&tmp)
            .and_then(|mut f| f.write_all(bytes).and_then(|()| f.sync_all()))
            .and_then(|()| std::fs::rename(&tmp, dir.join(name)));
        if let Err(e) = written {
            let _ = std::fs::remove_file(&tmp);
            return Err(fail(e));
        }
    }
    Ok(())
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
            let (problem, stem, shown) = load(file.as_deref())?;
            let format = match format {
                cli::Format::Md => report::Format::Markdown,
                cli::Format::Tex => report::Format::Latex,
                cli::Format::Html => report::Format::Html,
                cli::Format::Pdf => report::Format::Pdf,
                cli::Format::Json => report::Format::Json,
            };
            let options = Options {
                lang: lang.map(|l| match l {
                    cli::LangArg::Fr => Lang::Fr,
                    cli::LangArg::En => Lang::En,
                }),
                precision: match precision {
                    cli::Precision::Auto => report::Precision::Auto,
                    cli::Precision::Exact => report::Precision::Exact,
                    cli::Precision::F64 => report::Precision::F64,
                    cli::Precision::F32 => report::Precision::F32,
                },
                file: shown,
                digits: usize::from(digits),
                max_exact_len: max_exact,
                fragment,
                templates,
                ..Options::new(format)
            };
            let name = format!("{stem}.{}", format.extension());
            let options = Options {
                figure: !no_figure,
                figure_file: output.is_some().then(|| format!("{stem}.png")),
                ..options
            };
            let rendered = report::render(&problem, &options)?;
            let document: &[u8] = match &rendered.document {
                Document::Text(text) if output.is_none() => {
                    print!("{text}");
                    return Ok(());
                }
                Document::Text(text) => text.as_bytes(),
                Document::Binary(bytes) => bytes,
            };
            // A PDF is never printed to the terminal: without -o it goes to this folder.
            let dir = output.unwrap_or_else(|| PathBuf::from("."));
            let mut files: Vec<(String, &[u8])> = vec![(name.clone(), document)];
            files.extend(
                rendered
                    .files
                    .iter()
                    .map(|(n, b)| (n.clone(), b.as_slice())),
            );
            write_all(&dir, &files, force)?;
            if matches!(rendered.document, Document::Binary(_)) {
                eprintln!("raysteps: wrote {}", dir.join(&name).display());
            }
            Ok(())
        }
        Command::Render {
            file,
            output,
            size,
            lang,
            force,
        } => {
            let (problem, _, shown) = load(file.as_deref())?;
            let lang = lang.map(|l| match l {
                cli::LangArg::Fr => Lang::Fr,
                cli::LangArg::En => Lang::En,
            });
            let options = Options {
                lang,
                file: shown,
                figure_size: size,
                ..Options::new(report::Format::Json)
            };
            let png = report::figure_png(&problem, &options)?;
            let (dir, name) = split_path(&output, "figure.png");
            write_all(&dir, &[(name, &png)], force)
        }
        Command::Accuracy {
            file,
            suite,
            format,
            plot,
            force,
        } => {
            let budget = std::time::Duration::from_millis(60);
            let fail = |e: String| Failure {
                status: 2,
                message: e,
            };
            let tables = match suite.as_deref() {
                None => {
                    let (problem, stem, shown) = load(file.as_deref())?;
                    let table = raysteps::accuracy::measure(&stem, &problem, budget)
                        .map_err(|e| fail(format!("{shown}: {e}")))?;
                    vec![table]
                }
                Some("stability") => {
                    let mut tables = Vec::new();
                    for (name, problem) in raysteps::accuracy::stability_suite() {
                        tables.push(
                            raysteps::accuracy::measure(name, &problem, budget)
                                .map_err(|e| fail(format!("{name}: {e}")))?,
                        );
                    }
                    tables.push(raysteps::accuracy::kahan_table(budget));
                    if let Some(path) = &plot {
                        let points: Vec<_> = raysteps::accuracy::distance_family()
                            .into_iter()
                            .map(|(d, p)| {
                                raysteps::accuracy::measure(
                                    &format!("d={d:e}"),
                                    &p,
                                    std::time::Duration::from_millis(5),
                                )
                                .map(|t| (d, t))
                            })
                            .collect::<Result<_, _>>()
                            .map_err(|e| fail(e.to_string()))?;
                        let svg = raysteps::accuracy::plot_svg(&points);
                        let (dir, name) = split_path(path, "plot.svg");
                        write_all(&dir, &[(name, svg.as_bytes())], force)?;
                    }
                    tables
                }
                Some(other) => {
                    return Err(input(format!(
                        "no suite named \"{other}\"; the suite is \"stability\""
                    )));
                }
            };
            match format {
                cli::TableFormat::Md => {
                    for t in &tables {
                        println!("{}", t.markdown());
                    }
                }
                cli::TableFormat::Json => {
                    let json = serde_json::to_string_pretty(&tables).map_err(|e| Failure {
                        status: 1,
                        message: e.to_string(),
                    })?;
                    println!("{json}");
                }
            }
            Ok(())
        }
        Command::Check {
            problem,
            answers,
            tolerance,
            lang,
        } => {
            let (problem, _, _) = load(Some(&problem))?;
            let shown = answers.display().to_string();
            let text = std::fs::read_to_string(&answers).map_err(|e| {
                input(format!(
                    "{shown}: cannot read the answers ({e}); check the path"
                ))
            })?;
            let report = raysteps::check::check(&problem, &text, &shown, tolerance)
                .map_err(|e| input(e.to_string()))?;
            let lang = lang
                .map(|l| match l {
                    cli::LangArg::Fr => Lang::Fr,
                    cli::LangArg::En => Lang::En,
                })
                .or(problem.lang)
                .unwrap_or_default();
            let t = report::strings(lang, None)?;
            let say = |k: &str| t.get(k).cloned().unwrap_or_else(|| k.to_owned());
            println!("{} — {shown}", say("check_title"));
            for step in &report.steps {
                if step.correct {
                    println!("  {}{} {}", step.step, say("colon"), say("check_correct"));
                } else {
                    let expected: Vec<String> = step
                        .expected
                        .iter()
                        .map(|e| {
                            let x = raysteps::exact::Exact::parse(e)
                                .expect("printed exact text reads back");
                            let mark = if lang == Lang::Fr { ',' } else { '.' };
                            let decimal = x.to_decimal(6).format(false, mark);
                            if x.is_rational() && x.to_unicode() == decimal {
                                decimal
                            } else {
                                format!("{:#} ≈ {decimal}", x)
                            }
                        })
                        .collect();
                    println!(
                        "  {}{} {} {}",
                        step.step,
                        say("colon"),
                        say("check_wrong"),
                        expected.join(" ; ")
                    );
                    if let Some(d) = &step.diagnosis {
                        println!("    {}{} {}", say("check_likely"), say("colon"), say(d));
                    }
                }
            }
            let all = report.all_correct();
            println!(
                "{}",
                say(if all {
                    "check_all_correct"
                } else {
                    "check_some_wrong"
                })
            );
            if all {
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
            tolerance,
            force,
        } => {
            let shown = template.display().to_string();
            if std::fs::metadata(&template).is_ok_and(|m| m.len() > MAX_PROBLEM_BYTES) {
                return Err(too_big(&shown));
            }
            let text = std::fs::read_to_string(&template).map_err(|e| {
                input(format!(
                    "{shown}: cannot read the template ({e}); check the path"
                ))
            })?;
            let variants = raysteps::variants::generate(&text, &shown, count as usize, seed)
                .map_err(|e| input(e.to_string()))?;
            let title = variants.first().and_then(|v| v.problem.title.clone());
            let mut files: Vec<(String, Vec<u8>)> = variants
                .iter()
                .map(|v| {
                    (
                        format!("variant-{:02}.toml", v.number),
                        v.toml.clone().into_bytes(),
                    )
                })
                .collect();
            let lang = lang.map(|l| match l {
                cli::LangArg::Fr => Lang::Fr,
                cli::LangArg::En => Lang::En,
            });
            match format {
                cli::VariantsFormat::Moodle => {
                    let quiz = raysteps::variants::moodle_xml(
                        &variants,
                        title.as_deref().unwrap_or("raysteps"),
                        tolerance,
                    );
                    files.push(("quiz.xml".into(), quiz.into_bytes()));
                }
                cli::VariantsFormat::Md | cli::VariantsFormat::Tex | cli::VariantsFormat::Html => {
                    let (report_format, ext) = match format {
                        cli::VariantsFormat::Html => (report::Format::Html, "html"),
                        cli::VariantsFormat::Tex => (report::Format::Latex, "tex"),
                        _ => (report::Format::Markdown, "md"),
                    };
                    let options = Options {
                        lang,
                        file: shown.clone(),
                        ..Options::new(report_format)
                    };
                    let (sheet, key) =
                        report::sheet_and_key(&variants, title.as_deref(), &options)?;
                    files.push((format!("sheet.{ext}"), sheet.into_bytes()));
                    files.push((format!("key.{ext}"), key.into_bytes()));
                }
            }
            let refs: Vec<(String, &[u8])> = files
                .iter()
                .map(|(n, b)| (n.clone(), b.as_slice()))
                .collect();
            write_all(&output, &refs, force)?;
            for (name, _) in &files {
                println!("{}", output.join(name).display());
            }
            Ok(())
        }
        Command::Templates {
            action: TemplatesAction::Export { dir, force },
        } => {
            // A teacher's edited templates are never replaced without --force.
            let files = report::template_files();
            if !force && let Some((file, _)) = files.iter().find(|(f, _)| dir.join(f).exists()) {
                return Err(input(format!(
                    "{} already exists; use --force to replace the templates, or another folder",
                    dir.join(file).display()
                )));
            }
            for (file, text) in files {
                let (sub, name) = split_path(&dir.join(file), file);
                write_all(&sub, &[(name, text.as_bytes())], true)?;
                println!("{}", dir.join(file).display());
            }
            Ok(())
        }
        Command::Example { name, list } => {
            if list {
                for (name, _) in EXAMPLES {
                    println!("{name}");
                }
                return Ok(());
            }
            match EXAMPLES.iter().find(|(n, _)| *n == name) {
                Some((_, text)) => {
                    print!("{text}");
                    Ok(())
                }
                None => {
                    let names: Vec<&str> = EXAMPLES.iter().map(|(n, _)| *n).collect();
                    Err(input(format!(
                        "no example named \"{name}\"; the examples are {}",
                        names.join(", ")
                    )))
                }
            }
        }
    }
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let status = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(status);
        }
    };
    // The work runs beside a clock: past the budget the process stops, before any file
    // has been written (files are written last, all at once).
    let (done, finished) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = done.send(run(cli));
    });
    let outcome = match finished.recv_timeout(TIME_BUDGET) {
        Ok(outcome) => outcome,
        Err(_) => Err(input(format!(
            "the computation did not finish within {} s (exact arithmetic on these numbers grows too large); \
             use --precision f64",
            TIME_BUDGET.as_secs()
        ))),
    };
    match outcome {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => {
            if !f.message.is_empty() {
                eprintln!("raysteps: {}", f.message);
            }
            ExitCode::from(f.status)
        }
    }
}
