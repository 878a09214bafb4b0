//! The command line: clap's derive, whose doc comments are the help text. The domain's
//! enums (format, precision, language) are clap's `ValueEnum`s themselves, so each is
//! mapped once. No arithmetic here: each command's arguments are one struct, which
//! `commands` resolves and runs.

// The doc comments below are the terminal's help text, written for a terminal: `<name>`
// and `[variants]` there are words, not HTML or links.
#![allow(
    rustdoc::invalid_html_tags,
    rustdoc::broken_intra_doc_links,
    reason = "doc comments here are clap's help text"
)]

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};

pub use crate::class::exercise::Reveal;
pub use crate::document::{Format, Precision};
pub use crate::problem::Lang;

/// Step-by-step worked solutions for ray-tracing exercises with 4×4 matrices.
#[derive(Debug, Parser)]
#[command(
    name = "raysteps",
    version = concat!(env!("CARGO_PKG_VERSION"), " (", env!("RAYSTEPS_COMMIT"), ")"),
    about
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
    /// The CPU time the command may use, in seconds, all its threads together (default:
    /// 10, more for a class, a random accuracy run or a large render, in proportion to
    /// the work asked). A machine that is only busy never stops a command: waiting for
    /// the processor counts nothing.
    #[arg(long, global = true, value_name = "SECONDS", value_parser = clap::value_parser!(u64).range(1..=86_400))]
    pub time_limit: Option<u64>,
    /// Say nothing but errors: no "wrote FILE" lines, no notices, no progress bar.
    #[arg(short, long, global = true)]
    pub quiet: bool,
}

impl Command {
    /// Whether the command was asked for JSON (`--format json`): its errors are then JSON
    /// on standard output too.
    pub fn json(&self) -> bool {
        match self {
            Command::Solve(a) => a.format == Format::Json,
            Command::Accuracy(a) => a.format == TableFormat::Json,
            Command::Mistakes { format, .. } => *format == TableFormat::Json,
            Command::Compare(a) => a.format == CompareFormat::Json,
            Command::Check(a) => a.format == ReportFormat::Json,
            Command::Vectors(a) => a.format == VectorsFormat::Json,
            _ => false,
        }
    }

    /// Whether the command writes a document in a language (a correction, a report, a
    /// page, a class): its messages are then in the document's language.
    pub fn writes_document(&self) -> bool {
        matches!(
            self,
            Command::Solve(_)
                | Command::Render(_)
                | Command::Compare(_)
                | Command::Check(_)
                | Command::Exercise(_)
                | Command::Variants(_)
                | Command::Vectors(_)
        )
    }

    /// The language the command line asks for (`--lang`), where the command has one.
    pub fn lang(&self) -> Option<Lang> {
        match self {
            Command::Solve(a) => a.lang,
            Command::Render(a) => a.lang,
            Command::Compare(a) => a.lang,
            Command::Check(a) => a.lang,
            Command::Exercise(a) => a.lang,
            Command::Variants(a) => a.lang,
            Command::Vectors(a) => a.lang,
            Command::Accuracy(_)
            | Command::Templates { .. }
            | Command::Example(_)
            | Command::Completions { .. }
            | Command::Man
            | Command::Schema { .. } => None,
            Command::Mistakes { lang, .. } => *lang,
        }
    }
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Solve a problem step by step (the slides' Situation A when no FILE is given).
    Solve(SolveArgs),
    /// Draw the figure of a problem: world space beside object space, as a PNG; or with
    /// --camera the whole image a scene's camera sees.
    Render(RenderArgs),
    /// Compare f32, f64 (textbook and stable formulas) and exact on a problem: time,
    /// errors against exact, hit/miss, and each float mode's rigorous bound.
    Accuracy(AccuracyArgs),
    /// Compare a student's image of a scene with its camera image, pixel by pixel: which
    /// pixels differ (by more than one 8-bit step), how, the mistake that explains them
    /// when one of the catalogue reproduces the image, and the worst pixel worked in full.
    /// Exit status 0 when no pixel differs, 1 otherwise.
    Compare(CompareArgs),
    /// Check a student's answers step by step against the exact solution, and name the
    /// classic mistake behind the first wrong step. Exit status 0 when every given step is
    /// right, 1 otherwise.
    Check(CheckArgs),
    /// Write a self-check page: the student types each step's answer and the page judges
    /// it as `check` does, naming the mistake it recognises, with the correction behind a
    /// button. One HTML file that makes no network request; it holds the answers, so it is
    /// for practice, not for graded work.
    Exercise(ExerciseArgs),
    /// Draw seeded variants of a template problem (numbers given as { pick = [...] } or
    /// { range = [lo, hi] }): one problem file each, an exercise sheet and an answer key,
    /// or a Moodle quiz.
    Variants(VariantsArgs),
    /// Work with the document templates.
    Templates {
        #[command(subcommand)]
        action: TemplatesAction,
    },
    /// Print a built-in example problem file to start from.
    Example(ExampleArgs),
    /// Print the shell completion script for bash, zsh, fish, elvish or PowerShell, from
    /// the same definitions as the help (`source <(raysteps completions bash)`).
    Completions {
        /// The shell.
        #[arg(value_enum)]
        shell: clap_complete::Shell,
    },
    /// Print the manual page (roff, for `man -l -`), from the same definitions as the
    /// help, with the exit statuses.
    Man,
    /// Print the catalogue of the mistakes check, the exercise page, the quiz and compare
    /// name: each one's stable id, its name, what the correction says and the steps it
    /// can explain.
    Mistakes {
        /// Language of the catalogue (default: French).
        #[arg(long, value_enum)]
        lang: Option<Lang>,
        /// Output format.
        #[arg(long, value_enum, default_value_t = TableFormat::Md)]
        format: TableFormat,
    },
    /// Write test vectors for your own ray tracer: the problem's steps as the book's
    /// functions compute them (transforms, inverse, the ray in object space, intersect,
    /// hit, position, normal_at), each exact, as a decimal with an honest tolerance, and
    /// with the catalogue's mistakes that change it. Situation A when no FILE is given.
    Vectors(VectorsArgs),
    /// Print the JSON Schema of one of the JSON outputs, generated from the types that
    /// write it (the same files as docs/schema/).
    Schema {
        /// The output.
        #[arg(value_enum)]
        output: SchemaName,
    },
}

/// The JSON outputs that have a schema.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SchemaName {
    /// `solve --format json`: a problem's solution, or a scene's.
    Solve,
    /// `check --format json`: each step's verdict.
    Check,
    /// `compare --format json`: the images' comparison.
    Compare,
    /// `accuracy --format json` on a problem or a suite: one table per problem.
    Accuracy,
    /// `accuracy --random N --format json`: the random run's summary.
    AccuracyRandom,
    /// Any command's error with `--format json`.
    Error,
    /// The `.raysteps-manifest.json` of a folder raysteps writes sets into.
    Manifest,
    /// `mistakes --format json`: the catalogue of mistakes.
    Mistakes,
    /// `vectors --format json`: test vectors.
    Vectors,
}

impl SchemaName {
    /// The name on the command line and of its file in docs/schema/ (`NAME.schema.json`).
    pub fn name(self) -> &'static str {
        match self {
            SchemaName::Solve => "solve",
            SchemaName::Check => "check",
            SchemaName::Compare => "compare",
            SchemaName::Accuracy => "accuracy",
            SchemaName::AccuracyRandom => "accuracy-random",
            SchemaName::Error => "error",
            SchemaName::Manifest => "manifest",
            SchemaName::Mistakes => "mistakes",
            SchemaName::Vectors => "vectors",
        }
    }
}

/// The arguments of `solve`.
#[derive(Debug, Args)]
pub struct SolveArgs {
    /// The problem file (TOML); `-` reads it from standard input.
    pub file: Option<PathBuf>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Markdown)]
    pub format: Format,
    /// Language of the correction (default: the file's `lang`, else French).
    #[arg(long, value_enum)]
    pub lang: Option<Lang>,
    /// Exact arithmetic, f64, or exact when every input has an exact form (else f64).
    #[arg(long, value_enum, default_value_t = Precision::Auto)]
    pub precision: Precision,
    /// Write DIR/<name>.<ext> instead of standard output (a PDF goes to the current
    /// folder when no DIR is given).
    #[arg(short = 'o', long = "output", value_name = "DIR")]
    pub output: Option<PathBuf>,
    /// LaTeX: write the body only, to \input into your own document.
    #[arg(long)]
    pub fragment: bool,
    /// Significant digits of the decimals in the text.
    #[arg(long, default_value_t = 4, value_parser = clap::value_parser!(u8).range(1..=30))]
    pub digits: u8,
    /// Exact forms longer than this many characters are shown as decimals.
    #[arg(long, default_value_t = 48, value_name = "CHARS")]
    pub max_exact: usize,
    /// Use the templates and catalogues of DIR where it has them (see `templates export`).
    #[arg(long, value_name = "DIR")]
    pub templates: Option<PathBuf>,
    /// Leave the figure out (it is embedded in HTML and PDF, and written beside
    /// Markdown and LaTeX with -o).
    #[arg(long)]
    pub no_figure: bool,
    /// Work a scene's whole camera image, pixel by pixel (a camera of at most 16 × 12
    /// pixels): each pixel's visible object and colour in a grid, the image beside it, and
    /// each pixel's ray, t and colour in the JSON.
    #[arg(long)]
    pub pixels: bool,
    /// Replace output files that already exist.
    #[arg(long)]
    pub force: bool,
}

/// The arguments of `render`.
#[derive(Debug, Args)]
pub struct RenderArgs {
    /// The problem file (TOML); `-` reads it from standard input; none for Situation A.
    pub file: Option<PathBuf>,
    /// The file to write: PNG; with --camera, a name ending in .ppm writes the image at
    /// the camera's size as PPM P3, as the book's canvas_to_ppm does (no enlargement,
    /// no outline: what a student's ray tracer should write).
    #[arg(
        short = 'o',
        long = "output",
        value_name = "FILE",
        default_value = "figure.png"
    )]
    pub output: PathBuf,
    /// The size of the whole figure, two panels side by side.
    #[arg(long, default_value = "960x360", value_parser = parse_size, conflicts_with = "camera")]
    pub size: (u32, u32),
    /// Language of the panel labels (default: the file's `lang`, else French).
    #[arg(long, value_enum)]
    pub lang: Option<Lang>,
    /// Draw the scene as its [camera] sees it, one ray per pixel at the camera's size
    /// (a small image enlarged), the worked pixel outlined.
    #[arg(long)]
    pub camera: bool,
    /// Replace the output file if it exists.
    #[arg(long)]
    pub force: bool,
}

/// The arguments of `accuracy`.
#[derive(Debug, Args)]
#[command(group = clap::ArgGroup::new("plot_source").args(["suite", "random"]))]
pub struct AccuracyArgs {
    /// The problem file (TOML); `-` reads it from standard input; none for Situation A.
    pub file: Option<PathBuf>,
    /// Run a built-in suite instead: `stability`, the numerical extremes.
    #[arg(long, value_name = "NAME", conflicts_with_all = ["file", "random"])]
    pub suite: Option<String>,
    /// Draw N problems instead and report each mode over all of them (time, errors'
    /// median, p99 and max, hit/miss disagreements, certified decisions, certified
    /// but wrong).
    #[arg(long, value_name = "N", conflicts_with = "file", value_parser = clap::value_parser!(u32).range(1..=1_000_000))]
    pub random: Option<u32>,
    /// With --random: the seed (the same seed draws the same problems).
    #[arg(long, default_value_t = 1, requires = "random")]
    pub seed: u64,
    /// With --random: teacher-like problems, extreme ones, or half of each.
    #[arg(long, value_enum, default_value_t = FamilyArg::Teacher, requires = "random")]
    pub family: FamilyArg,
    /// Output format: a Markdown table or JSON.
    #[arg(long, value_enum, default_value_t = TableFormat::Md)]
    pub format: TableFormat,
    /// With --suite: also write the plot of error against the problem's scale; with
    /// --random: the cumulative distribution of each mode's error of t (SVG).
    #[arg(long, value_name = "FILE", requires = "plot_source")]
    pub plot: Option<PathBuf>,
    /// Replace the plot file if it exists.
    #[arg(long)]
    pub force: bool,
}

/// The arguments of `compare`.
#[derive(Debug, Args)]
pub struct CompareArgs {
    /// The scene (TOML), with a [camera] and lights.
    pub scene: PathBuf,
    /// The student's image: PPM (P3 or P6) or PNG, at the camera's size.
    pub image: PathBuf,
    /// Write the report SCENE-IMAGE-compare.md and its pictures (…-diff.png,
    /// …-side-by-side.png) into DIR
    /// instead of printing the report.
    #[arg(short = 'o', long = "output", value_name = "DIR")]
    pub output: Option<PathBuf>,
    /// A pixel to work in full, as COLUMN,ROW from the top left (default: the one
    /// with the largest difference); may be given up to 8 times.
    #[arg(long = "pixel", value_name = "X,Y", value_parser = parse_pixel)]
    pub pixels: Vec<[u32; 2]>,
    /// The report's format.
    #[arg(long, value_enum, default_value_t = CompareFormat::Md)]
    pub format: CompareFormat,
    /// Language of the report (default: the scene's `lang`, else French).
    #[arg(long, value_enum)]
    pub lang: Option<Lang>,
    /// Use the templates and catalogues of DIR where it has them.
    #[arg(long, value_name = "DIR")]
    pub templates: Option<PathBuf>,
    /// Replace output files that already exist.
    #[arg(long)]
    pub force: bool,
}

/// The arguments of `check`.
#[derive(Debug, Args)]
pub struct CheckArgs {
    /// The problem file (TOML).
    pub problem: PathBuf,
    /// The answers (TOML): any of object_to_world, world_to_object, ray_object, a, b, c,
    /// discriminant, t, point_object, point_world, normal_object, normal_world; decimals
    /// with "." or ",", expressions with √ and −, t = "none" for a miss.
    pub answers: PathBuf,
    #[command(flatten)]
    pub judging: JudgingArgs,
    /// Language of the messages (default: the problem's `lang`, else French).
    #[arg(long, value_enum)]
    pub lang: Option<Lang>,
    /// The report as text, or as JSON (each step's verdicts, expected values and
    /// diagnosis).
    #[arg(long, value_enum, default_value_t = ReportFormat::Text)]
    pub format: ReportFormat,
    /// Give each wrong step's expected value in the text report. Without it a wrong step
    /// says which values are wrong, the likely mistake and the steps it agrees with, so
    /// that the student can try again; the JSON report, read by programs, always has them.
    #[arg(long)]
    pub reveal: bool,
}

/// The arguments of `vectors`.
#[derive(Debug, Args)]
pub struct VectorsArgs {
    /// The problem file (TOML), one object and a ray; `-` reads it from standard input;
    /// none for Situation A.
    #[arg(conflicts_with = "random")]
    pub file: Option<PathBuf>,
    /// The vectors as Gherkin scenarios in the book's style, as JSON, or as a pytest file
    /// over an adapter module you write.
    #[arg(long, value_enum, default_value_t = VectorsFormat::Gherkin)]
    pub format: VectorsFormat,
    /// A suite of N random problems instead of a file, degenerate cases among them.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..=crate::class::vectors::MAX_PROBLEMS))]
    pub random: Option<u64>,
    /// The seed of --random: the same seed gives the same suite.
    #[arg(long, default_value_t = 1, requires = "random")]
    pub seed: u64,
    /// The kinds --random draws from, separated by commas (default: all of sphere, plane,
    /// cube, cylinder, cone, triangle, and glass: a lit scene of a glass sphere).
    #[arg(long, value_name = "LIST", value_delimiter = ',', requires = "random")]
    pub kinds: Option<Vec<String>>,
    /// Language of the comments and descriptions (default: the file's `lang`, else
    /// French); the code's names are the book's, in English.
    #[arg(long, value_enum)]
    pub lang: Option<Lang>,
    /// Write the vectors to FILE instead of standard output.
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// Replace FILE if it exists.
    #[arg(long)]
    pub force: bool,
}

/// The formats of `vectors`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum VectorsFormat {
    Gherkin,
    Json,
    Pytest,
}

/// The arguments of `exercise`.
#[derive(Debug, Args)]
pub struct ExerciseArgs {
    /// The problem file (TOML); `-` reads it from standard input; none for Situation A.
    pub file: Option<PathBuf>,
    /// Write DIR/<name>.html instead of standard output.
    #[arg(short = 'o', long = "output", value_name = "DIR")]
    pub output: Option<PathBuf>,
    /// Language of the page (default: the file's `lang`, else French).
    #[arg(long, value_enum)]
    pub lang: Option<Lang>,
    /// The steps asked, by their answers-file names, separated by commas (default: the
    /// shape's quantities, t, point_world, normal_world).
    #[arg(long, value_name = "LIST", value_delimiter = ',')]
    pub steps: Option<Vec<String>>,
    /// The image task instead of the steps: a scene's page where the student gives
    /// the image their ray tracer wrote (PPM or PNG) and sees it compared offline as
    /// `compare` compares it, the mistake that reproduces it named.
    #[arg(long, conflicts_with_all = ["steps", "reveal"])]
    pub image: bool,
    /// When the page shows expected values and the correction: never (whatever is
    /// typed, and no correction on the page), after:N (a step's expected value after N
    /// tries of it; the correction when asked, once checked) or always.
    #[arg(long, value_name = "POLICY", default_value = "after:3")]
    pub reveal: Reveal,
    #[command(flatten)]
    pub judging: JudgingArgs,
    /// Use the templates and catalogues of DIR where it has them.
    #[arg(long, value_name = "DIR")]
    pub templates: Option<PathBuf>,
    /// Replace the page if it exists.
    #[arg(long)]
    pub force: bool,
}

/// The arguments of `variants`.
#[derive(Debug, Args)]
pub struct VariantsArgs {
    /// The template problem file (TOML), with an optional [variants] table of constraints.
    pub template: PathBuf,
    /// How many variants.
    #[arg(long, default_value_t = 30, value_parser = clap::value_parser!(u32).range(1..=500))]
    pub count: u32,
    /// The seed: the same seed gives the same variants.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// The folder to write into.
    #[arg(short = 'o', long = "output", value_name = "DIR")]
    pub output: PathBuf,
    /// The sheet and key as Markdown, LaTeX or HTML, or a Moodle XML quiz.
    #[arg(long, value_enum, default_value_t = VariantsFormat::Md)]
    pub format: VariantsFormat,
    /// Language of the sheet and key (default: French).
    #[arg(long, value_enum)]
    pub lang: Option<Lang>,
    /// How the quiz and the pages judge decimals.
    #[command(flatten)]
    pub judging: JudgingArgs,
    /// Use the templates and catalogues of DIR where it has them (see `templates export`).
    #[arg(long, value_name = "DIR")]
    pub templates: Option<PathBuf>,
    /// Leave out the figures of the answer key's corrections (each written beside a
    /// Markdown or LaTeX key as figure-NN.png, inside an HTML key).
    #[arg(long)]
    pub no_figure: bool,
    /// Replace files that already exist.
    #[arg(long)]
    pub force: bool,
}

/// The arguments of `example`.
#[derive(Debug, Args)]
pub struct ExampleArgs {
    /// The example's name; `raysteps example --list` lists them.
    #[arg(default_value = "situation-a")]
    pub name: String,
    /// List the examples instead.
    #[arg(long)]
    pub list: bool,
}

/// How decimal answers are judged (`check`, `exercise`, the quiz and pages of `variants`).
#[derive(Debug, Clone, Copy, Args)]
pub struct JudgingArgs {
    /// Relative tolerance for answers given as decimals (exact expressions are compared
    /// exactly; a zero value takes the step's scale).
    #[arg(long, default_value_t = 1e-3, value_parser = tolerance)]
    pub tolerance: f64,
    /// A decimal that is the value correctly rounded is right from this many significant
    /// figures; with fewer it is "rounded too far".
    #[arg(long, default_value_t = 3, value_parser = clap::value_parser!(u8).range(1..=15))]
    pub sig_figs: u8,
}

impl JudgingArgs {
    pub fn judging(self) -> crate::class::check::Judging {
        crate::class::check::Judging {
            tolerance: self.tolerance,
            sig_figs: usize::from(self.sig_figs),
        }
    }
}

#[derive(Debug, Subcommand)]
pub enum TemplatesAction {
    /// Write the built-in templates and language catalogues into DIR, to edit.
    Export {
        /// The folder to write into (created if needed).
        dir: PathBuf,
        /// Replace templates that already exist there.
        #[arg(long)]
        force: bool,
    },
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum VariantsFormat {
    Md,
    Tex,
    Html,
    Moodle,
    /// One self-check page per variant, and an index page.
    Exercise,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ReportFormat {
    Text,
    Json,
}

/// The problems `accuracy --random` draws.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FamilyArg {
    Teacher,
    Extreme,
    All,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum TableFormat {
    Md,
    Json,
}

/// `WxH`, each from 32 to 8192 pixels, at most [`MAX_FIGURE_PIXELS`] in all.
/// The formats of `compare`'s report.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum CompareFormat {
    Md,
    Html,
    Json,
}

impl CompareFormat {
    /// The document format it is written in.
    pub fn format(self) -> crate::document::Format {
        match self {
            CompareFormat::Md => crate::document::Format::Markdown,
            CompareFormat::Html => crate::document::Format::Html,
            CompareFormat::Json => crate::document::Format::Json,
        }
    }

    pub fn extension(self) -> &'static str {
        match self {
            CompareFormat::Md => "md",
            CompareFormat::Html => "html",
            CompareFormat::Json => "json",
        }
    }
}

/// A pixel as COLUMN,ROW.
fn parse_pixel(text: &str) -> Result<[u32; 2], String> {
    let (x, y) = text
        .split_once(',')
        .ok_or("expected COLUMN,ROW, such as 12,40")?;
    let parse = |s: &str| -> Result<u32, String> {
        s.trim()
            .parse()
            .map_err(|_| format!("\"{s}\" is not a whole number of pixels"))
    };
    Ok([parse(x)?, parse(y)?])
}

fn parse_size(text: &str) -> Result<(u32, u32), String> {
    let (w, h) = text
        .split_once(['x', 'X'])
        .ok_or("expected WIDTHxHEIGHT, such as 960x360")?;
    let parse = |s: &str| -> Result<u32, String> {
        let v: u32 = s
            .trim()
            .parse()
            .map_err(|_| format!("\"{s}\" is not a whole number of pixels"))?;
        if (32..=8192).contains(&v) {
            Ok(v)
        } else {
            Err(format!("{v} pixels is outside 32..8192"))
        }
    };
    let (w, h) = (parse(w)?, parse(h)?);
    // Every size accepted renders within the memory ceiling: a figure's pixel is some
    // 25 bytes while it is drawn (4096×4096 takes about 460 MB).
    if u64::from(w) * u64::from(h) > MAX_FIGURE_PIXELS {
        return Err(format!(
            "{w}x{h} is {:.1} million pixels; a figure has at most {:.1} million (4096x4096, \
             or 8192x2048), which it draws within the 1 GiB memory limit",
            (u64::from(w) * u64::from(h)) as f64 / 1e6,
            MAX_FIGURE_PIXELS as f64 / 1e6
        ));
    }
    Ok((w, h))
}

/// The most pixels a figure may have (see `parse_size`).
pub const MAX_FIGURE_PIXELS: u64 = 4096 * 4096;

/// A relative tolerance: a finite number in (0, 1).
fn tolerance(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(t) if t.is_finite() && t > 0.0 && t < 1.0 => Ok(t),
        _ => Err(format!(
            "\"{text}\" is not a relative tolerance; give a number between 0 and 1, such as 1e-3"
        )),
    }
}
