//! The `raysteps` binary: parse the command line, run the library, print errors once.
//! Exit status: 0 on success, 2 for bad input or usage, 1 for anything else.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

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
            .read_to_end(&mut bytes)
            .map_err(|e| input(format!("<stdin>: cannot read the problem: {e}")))?;
        (bytes, "<stdin>".to_owned(), "problem".to_owned())
    } else {
        let shown = path.display().to_string();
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

/// Writes `text` to `dir/name` through a temporary file, so a failure leaves no partial file.
fn write_output(dir: &Path, name: &str, bytes: &[u8]) -> Result<(), Failure> {
    let fail = |e: std::io::Error| Failure {
        status: 1,
        message: format!("{}: cannot write ({e})", dir.join(name).display()),
    };
    std::fs::create_dir_all(dir).map_err(fail)?;
    let tmp = dir.join(format!(".{name}.tmp"));
    let mut f = std::fs::File::create(&tmp).map_err(fail)?;
    f.write_all(bytes)
        .and_then(|()| f.sync_all())
        .map_err(fail)?;
    std::fs::rename(&tmp, dir.join(name)).map_err(fail)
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
            if let Some(dir) = &output {
                for (file, bytes) in &rendered.files {
                    write_output(dir, file, bytes)?;
                }
            }
            match (rendered.document, output) {
                (Document::Text(text), Some(dir)) => write_output(&dir, &name, text.as_bytes()),
                (Document::Text(text), None) => {
                    print!("{text}");
                    Ok(())
                }
                (Document::Binary(bytes), dir) => {
                    let dir = dir.unwrap_or_else(|| PathBuf::from("."));
                    write_output(&dir, &name, &bytes)?;
                    eprintln!("raysteps: wrote {}", dir.join(&name).display());
                    Ok(())
                }
            }
        }
        Command::Render {
            file,
            output,
            size,
            lang,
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
            let dir = output
                .parent()
                .filter(|p| !p.as_os_str().is_empty())
                .unwrap_or(Path::new("."));
            let name = output
                .file_name()
                .map_or("figure.png".into(), |n| n.to_string_lossy().into_owned());
            write_output(dir, &name, &png)
        }
        Command::Accuracy {
            file,
            suite,
            format,
            plot,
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
                        let dir = path
                            .parent()
                            .filter(|p| !p.as_os_str().is_empty())
                            .unwrap_or(Path::new("."));
                        let name = path
                            .file_name()
                            .map_or("plot.svg".into(), |n| n.to_string_lossy().into_owned());
                        write_output(dir, &name, svg.as_bytes())?;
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
        Command::Templates {
            action: TemplatesAction::Export { dir },
        } => {
            let written = report::export_templates(&dir).map_err(|e| Failure {
                status: 1,
                message: format!("{}: cannot write the templates ({e})", dir.display()),
            })?;
            for path in written {
                println!("{}", path.display());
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
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => {
            eprintln!("raysteps: {}", f.message);
            ExitCode::from(f.status)
        }
    }
}
