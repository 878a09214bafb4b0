//! From a problem to a finished document, by one pipeline for a one-object problem and a
//! scene alike ([`pipeline`] over what is [`Worked`]): the precision mode is chosen once
//! ([`precision`]), the solver runs, a float mode's interval twin decides or not, the solution becomes a view (`view`, the values the templates read), the figure is drawn and
//! placed, and the format's backend (`backend`, one per format) renders the view through
//! its template ([`templates`]). HTML is the Markdown turned into a page with MathML
//! ([`html`]), PDF the LaTeX run through pdflatex ([`pdflatex`]); [`escape`] makes the
//! problem's own text inert in every format. A scene's document is [`scene`]'s: its view,
//! each object's section from the same templates, and its JSON.
//!
//! The class documents (sheet and answer key) are `class::sheet`'s; they use the same
//! templates, catalogues and backends' pieces.

pub(crate) mod backend;
pub(crate) mod boxes;
pub mod escape;
pub mod html;
pub(crate) mod levels;
pub mod pdflatex;
pub mod pixels;
pub mod precision;
pub mod scene;
pub(crate) mod scene_view;
pub mod templates;
pub(crate) mod view;
pub mod warnings;

use std::fmt;
use std::path::PathBuf;

use crate::exact::Exact;
use crate::geometry::scalar::FloatMode;
use crate::geometry::scalar::Scalar;
use crate::interval::Interval;
use crate::problem::{Input, Lang, Problem, ProblemError};
use crate::solve::scene::SceneSolution;
use crate::solve::{Solution, solve};
use backend::{Backend, FigurePlace, Job};
pub use precision::Precision;
pub use templates::{Strings, Templates, strings, template_files};
pub use view::DisplayPolicy;
use view::{DocumentView, FigureView, SolutionJson};

/// The output formats.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// The correction in Markdown, math in $…$ and $$…$$.
    #[value(name = "md")]
    Markdown,
    /// A complete LaTeX document (article, amsmath, babel).
    #[value(name = "tex")]
    Latex,
    /// One self-contained HTML page, formulas in MathML.
    Html,
    /// The LaTeX document run through pdflatex.
    Pdf,
    /// Every step as JSON: {value, exact, latex} for each number.
    Json,
}

impl Format {
    /// The file extension of the format's output.
    pub fn extension(self) -> &'static str {
        match self {
            Format::Markdown => "md",
            Format::Latex => "tex",
            Format::Html => "html",
            Format::Pdf => "pdf",
            Format::Json => "json",
        }
    }
}

/// What the caller asks for.
#[derive(Clone, Debug)]
pub struct Options {
    /// Markdown, LaTeX, PDF, HTML or JSON.
    pub format: Format,
    /// Overrides the problem file's `lang`.
    pub lang: Option<Lang>,
    /// Exact, a float mode, or auto.
    pub precision: Precision,
    /// Whether the command takes `--precision` (only `solve` does): an error's advice
    /// names the option only then.
    pub precision_option: bool,
    /// The problem's name in errors (its file name).
    pub file: String,
    /// Significant digits of the decimals in documents.
    pub digits: usize,
    /// Exact forms longer than this many characters are shown as decimals.
    pub max_exact_len: usize,
    /// LaTeX: the body only, to `\input` into another document.
    pub fragment: bool,
    /// A folder whose templates and catalogues replace the built-in ones.
    pub templates: Option<PathBuf>,
    /// Draw the figure: embedded in HTML and PDF, and in Markdown and LaTeX when
    /// `figure_file` names the file written beside the document.
    pub figure: bool,
    /// The figure's file name beside a Markdown or LaTeX document.
    pub figure_file: Option<String>,
    /// The figure's size in pixels, both panels.
    pub figure_size: (u32, u32),
    /// A scene's camera image worked pixel by pixel ([`pixels`]).
    pub pixels: bool,
}

impl Options {
    /// The defaults of the command line for one format.
    pub fn new(format: Format) -> Options {
        Options {
            format,
            lang: None,
            precision: Precision::Auto,
            precision_option: false,
            file: "problem".to_owned(),
            digits: 4,
            max_exact_len: 48,
            fragment: false,
            templates: None,
            figure: true,
            figure_file: None,
            figure_size: (960, 360),
            pixels: false,
        }
    }
}

/// Why no document was produced.
#[derive(Debug)]
pub enum ReportError {
    /// The problem is at fault (where, and what to do): exit status 2.
    Problem(ProblemError),
    /// The teacher's templates or catalogues are at fault: exit status 2.
    Template(String),
    /// The problem is past a limit of the arithmetic asked (a number or a field too large
    /// for exact arithmetic): where, and what to do; exit status 3.
    Limit(ProblemError),
    /// A tool raysteps runs (pdflatex) is missing or failed: exit status 4.
    Environment(String),
    /// A bug (its own output could not be made): exit status 70.
    Internal(String),
}

impl ReportError {
    /// The exit status of the command that failed so ([`crate::status`]).
    pub fn exit_code(&self) -> u8 {
        match self {
            ReportError::Problem(p) if p.limit => crate::status::LIMIT,
            ReportError::Problem(_) | ReportError::Template(_) => crate::status::BAD_INPUT,
            ReportError::Limit(_) => crate::status::LIMIT,
            ReportError::Environment(_) => crate::status::ENVIRONMENT,
            ReportError::Internal(_) => crate::status::BUG,
        }
    }
}

impl fmt::Display for ReportError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReportError::Problem(e) | ReportError::Limit(e) => e.fmt(f),
            ReportError::Template(m) | ReportError::Environment(m) | ReportError::Internal(m) => {
                f.write_str(m)
            }
        }
    }
}

impl std::error::Error for ReportError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            ReportError::Problem(e) | ReportError::Limit(e) => Some(e),
            _ => None,
        }
    }
}

impl From<ProblemError> for ReportError {
    fn from(e: ProblemError) -> ReportError {
        ReportError::Problem(e)
    }
}

/// A finished document and the files it refers to, to be written beside it.
pub struct Document {
    /// The document's bytes.
    pub body: Vec<u8>,
    /// Whether `body` is UTF-8 text that may be printed (every format but PDF).
    pub text: bool,
    /// (file name, bytes): the figure, when the document links to it.
    pub files: Vec<(String, Vec<u8>)>,
}

/// The document for `problem`, with the files it refers to.
pub fn render(problem: &Problem, options: &Options) -> Result<Document, ReportError> {
    pipeline(problem, options, backend::backend(options.format))
}

/// What a document is written about — one object and a ray ([`Problem`]), or a scene —
/// as the one pipeline sees it: solved in any precision, its float result decided or not
/// by its interval twin, and its solution written by a backend. [`pipeline`] chooses the
/// precision once for both.
pub trait Worked {
    /// The solution in the precision `S`.
    type Solution<S: Scalar>;

    /// The first angle without an exact cosine and sine, which sends `auto` to f64.
    fn inexact(&self) -> Option<(Option<crate::problem::Place>, crate::exact::NoExactForm)>;

    /// The file's first numbers beyond each float mode's range.
    fn far(&self) -> &crate::problem::FarNumbers;

    /// The file's first expression exact arithmetic refused, read in floating point.
    fn read_in_f64(&self) -> Option<&crate::problem::ReadInF64>;

    /// Solved in `S`; a refusal is an error naming the file and the part at fault, and says
    /// whether exact arithmetic ran past its limits (which `auto` answers in f64).
    fn solve_in<S: Scalar>(&self, options: &Options) -> Result<Self::Solution<S>, Refusal>;

    /// What the interval twin of the float mode `F` says: whether it decides what the
    /// document says (hit or miss, and for a scene which hit is seen), and its enclosure
    /// of the kept t.
    fn twin_in<F: FloatMode>(&self) -> crate::document::precision::Twin;

    /// The document of a solution; `note` is the fallback to f64's reason, and `twin`
    /// the interval twin's verdict ([`precision::Twin::EXACT`] for an exact solution).
    fn document<S: Scalar>(
        &self,
        solution: &Self::Solution<S>,
        options: &Options,
        backend: &dyn Backend,
        note: Option<crate::document::precision::Fallback>,
        twin: crate::document::precision::Twin,
    ) -> Result<Document, ReportError>;
}

/// Why a solve was refused: the error to report, and what ran out when exact arithmetic
/// went past its limits (`ArithError::TooLarge`), for `--precision auto` to fall back to
/// f64 with a note rather than stop.
pub struct Refusal {
    /// The error to report.
    pub error: ReportError,
    /// What ran out, when exact arithmetic went past its limits.
    pub past_exact_limits: Option<String>,
}

impl Refusal {
    /// The refusal of a solver error, reported by `report`.
    fn of(
        e: crate::solve::SolveError,
        report: impl FnOnce(crate::solve::SolveError) -> ReportError,
    ) -> Refusal {
        let past_exact_limits = match &e {
            crate::solve::SolveError::Arith(crate::exact::ArithError::TooLarge(what)) => {
                Some((*what).to_owned())
            }
            _ => None,
        };
        Refusal {
            error: report(e),
            past_exact_limits,
        }
    }
}

/// The one pipeline: the precision chosen ([`precision::choose_for`]), the solve, for a
/// float mode the interval twin's verdict, and the document by `backend`.
pub fn pipeline<W: Worked>(
    worked: &W,
    options: &Options,
    backend: &dyn Backend,
) -> Result<Document, ReportError> {
    fn float<F: FloatMode, W: Worked>(
        worked: &W,
        options: &Options,
        backend: &dyn Backend,
        note: Option<crate::document::precision::Fallback>,
    ) -> Result<Document, ReportError> {
        let s = worked.solve_in::<F>(options).map_err(|r| r.error)?;
        worked.document(&s, options, backend, note, worked.twin_in::<F>())
    }
    let (precision, note) = precision::choose_for(
        worked.inexact().as_ref(),
        worked.far(),
        worked.read_in_f64(),
        options,
    )?;
    match precision {
        Precision::F64 => float::<f64, W>(worked, options, backend, note),
        Precision::F32 => float::<f32, W>(worked, options, backend, note),
        Precision::Exact | Precision::Auto => match worked.solve_in::<Exact>(options) {
            Ok(s) => worked.document(&s, options, backend, note, precision::Twin::EXACT),
            // `auto` past the exact engine's limits: f64, with a note saying why — unless
            // f64 cannot do it either (a number past its range), when the exact refusal and
            // its advice stand.
            Err(Refusal {
                past_exact_limits: Some(what),
                error,
            }) if options.precision == Precision::Auto => float::<f64, W>(
                worked,
                options,
                backend,
                Some(precision::Fallback::ExactLimits(what)),
            )
            .or(Err(error)),
            Err(r) => Err(r.error),
        },
    }
}

impl Worked for Problem {
    type Solution<S: Scalar> = Solution<S>;

    fn inexact(&self) -> Option<(Option<crate::problem::Place>, crate::exact::NoExactForm)> {
        self.object.inexact_angles.first().cloned()
    }

    fn far(&self) -> &crate::problem::FarNumbers {
        &self.far
    }

    fn read_in_f64(&self) -> Option<&crate::problem::ReadInF64> {
        self.read_in_f64.as_ref()
    }

    fn solve_in<S: Scalar>(&self, options: &Options) -> Result<Solution<S>, Refusal> {
        solve::<S>(self).map_err(|e| Refusal::of(e, |e| precision::solve_error(self, options, e)))
    }

    fn twin_in<F: FloatMode>(&self) -> precision::Twin {
        match solve::<Interval<F>>(self) {
            Ok(s) => precision::Twin {
                decided: crate::solve::decided(&s),
                t: s.first_hit.map(|i| {
                    let t = &s.hits[i].t;
                    (t.lo.to_f64_value(), t.hi.to_f64_value())
                }),
            },
            Err(_) => precision::Twin {
                decided: false,
                t: None,
            },
        }
    }

    fn document<S: Scalar>(
        &self,
        solution: &Solution<S>,
        options: &Options,
        backend: &dyn Backend,
        note: Option<crate::document::precision::Fallback>,
        twin: precision::Twin,
    ) -> Result<Document, ReportError> {
        let decision_uncertain = !twin.decided;
        let lang = options.lang.or(self.lang).unwrap_or_default();
        let dir = options.templates.as_deref();
        let t = templates::strings_for(lang, dir, backend.escaper())?;
        let mut json = SolutionJson::of(solution);
        json.warnings = warnings::warnings(
            &t,
            S::NAME,
            note.as_ref(),
            decision_uncertain.then_some(("hits", "uncertain_decision")),
            self.unlit_material,
        );
        if let Some(numbers) = backend.render_numbers(&json) {
            return numbers;
        }
        let templates = Templates::load(dir);
        let policy = policy(lang, options);
        let bound = note
            .as_ref()
            .and(twin.t)
            .map(|t| policy.enclosure_bounds(t));
        let mut view = DocumentView::of(self, solution, lang, &policy, note, backend.escaper());
        view.head.decision_uncertain = decision_uncertain;
        view.head.t_bound = bound;
        if let Some(ext) = backend.partials() {
            view.shape_text =
                templates.shape_text(&view, &t, ext, view.head.statement.is_none())?;
        }
        let mut files = Vec::new();
        if options.figure
            && let Some(file) = figure_file(backend.figure_place(), options)
        {
            let png = draw_figure(solution, &t, lang, options.figure_size);
            view.head.figure = Some(place_figure(png, file, &mut files));
        }
        backend.render(backend::Render::Problem(Job {
            json,
            view,
            t,
            templates: &templates,
            fragment: options.fragment && options.format == Format::Latex,
            files,
        }))
    }
}

/// The document of what a problem file holds: one object and a ray, or a scene.
pub fn render_input(input: &Input, options: &Options) -> Result<Document, ReportError> {
    render_input_with(input, options, backend::backend(options.format))
}

/// The document of what a problem file holds by `backend`, which may be one of a page's
/// parts (`CORRECTION_PART`, `STATEMENT_PART`) rather than a
/// format's.
pub fn render_input_with(
    input: &Input,
    options: &Options,
    backend: &dyn Backend,
) -> Result<Document, ReportError> {
    match input {
        Input::Problem(problem) => pipeline(&**problem, options, backend),
        Input::Scene(scene) => pipeline(&**scene, options, backend),
    }
}

/// The figure of what a problem file holds, as a PNG, labelled in the options' language.
pub fn input_figure_png(input: &Input, options: &Options) -> Result<Vec<u8>, ReportError> {
    match input {
        Input::Problem(problem) => figure_png(problem, options),
        Input::Scene(s) => {
            let lang = options.lang.or(s.lang).unwrap_or_default();
            let t = strings(lang, options.templates.as_deref())?;
            // Exactly when the scene allows it (its lights need exact mode), else in f64.
            match crate::solve::scene::solve_scene::<crate::exact::Exact>(s) {
                Ok(solution) => Ok(draw_scene_figure(&solution, &t, lang, options.figure_size)),
                Err(_) => {
                    let solution = scene::solve_for_figure(s, options)?;
                    Ok(draw_scene_figure(&solution, &t, lang, options.figure_size))
                }
            }
        }
    }
}

/// A scene's camera image, prepared once in f32 for every render of it: the correction's
/// figure (`render --camera`), the image at the camera's own size (`.ppm`), and a
/// student's mistakes rendered by `compare`.
pub struct CameraImage<'a> {
    world: crate::figure::World,
    steps: crate::solve::camera::CameraRay<f32>,
    /// The image's width and height, in pixels.
    pub size: [u32; 2],
    /// The worked pixel: its column and row from the top left.
    pub pixel: [u32; 2],
    lighting: Option<crate::figure::image::Lighting<'a>>,
}

impl<'a> CameraImage<'a> {
    /// The image of the scene in `input`, which must have a camera.
    pub fn of(input: &'a Input, options: &Options) -> Result<CameraImage<'a>, ReportError> {
        let Input::Scene(s) = input else {
            return Err(no_camera(options));
        };
        let crate::problem::Sight::Camera(camera) = &s.sight else {
            return Err(no_camera(options));
        };
        // The time a large image takes is the image's, not a runaway's: a whole ray tree
        // per pixel (each bounce may both reflect and refract, 2^(depth+1) − 1 rays at
        // most), at a generous 40 µs a ray (a debug build's).
        let pixels = u64::from(camera.size[0]) * u64::from(camera.size[1]);
        let rays = pixels.saturating_mul((2u64 << s.depth.min(16)) - 1);
        crate::limits::grant(std::time::Duration::from_micros(rays.saturating_mul(40)));
        let mut solution = scene::solve_f32(s, options)?;
        let world = crate::figure::World::from_scene(&solution);
        let steps = solution
            .camera
            .take()
            .expect("a camera's scene has its steps");
        let lighting = crate::figure::image::Lighting::of(s).map_err(|e| {
            scene::scene_error(
                s,
                options,
                crate::solve::scene::SceneError {
                    object: None,
                    error: e,
                },
            )
        })?;
        Ok(CameraImage {
            world,
            steps,
            size: camera.size,
            pixel: camera.pixel,
            lighting,
        })
    }

    /// Whether the scene has lights (else the image is a drawing, each object in its own
    /// colour lit from the eye).
    pub fn lit(&self) -> bool {
        self.lighting.is_some()
    }

    /// The figure `render --camera` draws: enlarged when small, the worked pixel outlined.
    pub fn figure(&self) -> crate::figure::Figure {
        crate::figure::image::render(
            &self.world,
            &self.steps,
            self.size,
            self.pixel,
            self.lighting.as_ref(),
        )
    }

    /// The image at the camera's size, traced with the book's model, or with a student's
    /// departures from it (`aim` for the camera, `departures` and `depth` for the trace).
    pub fn raster(
        &self,
        aim: crate::figure::image::Aim,
        departures: crate::solve::world::Departures,
        depth: Option<u32>,
    ) -> crate::figure::raster::Raster {
        let departed = self
            .lighting
            .as_ref()
            .map(|l| l.departing(departures, depth));
        crate::figure::image::raster(&self.world, &self.steps, self.size, departed.as_ref(), aim)
    }

    /// The image at the camera's size with the book's model: what a student's ray tracer
    /// should write (`render --camera -o image.ppm`).
    pub fn image(&self) -> crate::figure::raster::Raster {
        self.raster(
            crate::figure::image::Aim::BOOK,
            crate::solve::world::Departures::NONE,
            None,
        )
    }

    /// The object each pixel sees first (none for the background), row by row.
    pub fn objects(&self) -> Vec<Option<u8>> {
        self.objects_seen(crate::figure::image::Aim::BOOK)
    }

    /// The object each pixel sees, the camera aimed as `aim` (a student's mistake).
    pub fn objects_seen(&self, aim: crate::figure::image::Aim) -> Vec<Option<u8>> {
        crate::figure::image::visible_objects(&self.world, &self.steps, self.size, aim)
    }
}

/// The camera's image of a scene, as PNG (the figure: enlarged when small, the worked
/// pixel outlined).
pub fn camera_image_png(input: &Input, options: &Options) -> Result<Vec<u8>, ReportError> {
    Ok(CameraImage::of(input, options)?.figure().png())
}

fn no_camera(options: &Options) -> ReportError {
    ReportError::Problem(ProblemError {
        limit: false,
        file: options.file.clone(),
        place: None,
        message: tr!(
            "--camera draws a camera's image, and this file has no [camera]; add one, or leave out --camera for the figure"
        ),
    })
}

/// The document as text; an error for PDF.
pub fn render_text(problem: &Problem, options: &Options) -> Result<String, ReportError> {
    document_text(render(problem, options)?)
}

/// The document of a problem file's contents as text; an error for PDF.
pub fn render_input_text(input: &Input, options: &Options) -> Result<String, ReportError> {
    document_text(render_input(input, options)?)
}

fn document_text(document: Document) -> Result<String, ReportError> {
    if !document.text {
        return Err(ReportError::Internal("a PDF is not text".into()));
    }
    String::from_utf8(document.body).map_err(|e| ReportError::Internal(e.to_string()))
}

/// The figure's words from the catalogue.
fn figure_labels(t: &Strings, lang: Lang) -> crate::figure::Labels {
    let say = |k: &str| t.get(k).cloned().unwrap_or_default();
    crate::figure::Labels {
        world: say("world_space"),
        object: say("object_space"),
        object_number: say("object_heading"),
        origin: say("figure_origin"),
        ray: say("figure_ray"),
        hidden: say("figure_hidden"),
        normal: say("figure_normal"),
        kept: say("figure_kept"),
        rejected: say("figure_rejected"),
        group_box: say("figure_group_box"),
        hit_triangle: say("figure_hit_triangle"),
        camera: say("figure_camera"),
        light: say("figure_light"),
        shadowed: say("figure_shadowed"),
        reflected: say("figure_reflected"),
        refracted: say("figure_refracted"),
        decimal_comma: DisplayPolicy::for_lang(lang).decimal_comma,
    }
}

/// The figure of a solution as a PNG, its panels labelled from the catalogue.
pub fn draw_figure<S: Scalar>(
    solution: &Solution<S>,
    t: &Strings,
    lang: Lang,
    size: (u32, u32),
) -> Vec<u8> {
    let scene = crate::figure::Scene::from_solution(solution);
    crate::figure::render(&scene, size.0, size.1, &figure_labels(t, lang)).png()
}

/// The figure of a scene as a PNG: every object and the ray in the world (the camera too),
/// the objects the ray meets in their own spaces.
pub fn draw_scene_figure<S: Scalar>(
    solution: &SceneSolution<S>,
    t: &Strings,
    lang: Lang,
    size: (u32, u32),
) -> Vec<u8> {
    let world = crate::figure::World::from_scene(solution);
    crate::figure::render_world(&world, size.0, size.1, &figure_labels(t, lang)).png()
}

/// The figure of `problem` as a PNG, labelled in the options' language.
pub fn figure_png(problem: &Problem, options: &Options) -> Result<Vec<u8>, ReportError> {
    let lang = options.lang.or(problem.lang).unwrap_or_default();
    let t = strings(lang, options.templates.as_deref())?;
    // The figure is drawn in f32 whatever the document's precision; f64 solves it.
    let s = solve::<f64>(problem).map_err(|e| precision::solve_error(problem, options, e))?;
    Ok(draw_figure(&s, &t, lang, options.figure_size))
}

/// Where a format puts the figure: `Some(Some(file))` in a file (beside Markdown and
/// LaTeX when the caller names one, pdflatex's for PDF), `Some(None)` inside the document
/// (HTML), `None` nowhere.
pub(crate) fn figure_file(place: FigurePlace, options: &Options) -> Option<Option<String>> {
    match place {
        FigurePlace::None => None,
        FigurePlace::Beside => options.figure_file.clone().map(Some),
        FigurePlace::Tool(name) => Some(Some(name.to_owned())),
        FigurePlace::Inline => Some(None),
    }
}

/// The figure's view: a file written beside the document (added to `files`), or the PNG
/// inside it as a data URI.
pub(crate) fn place_figure(
    png: Vec<u8>,
    file: Option<String>,
    files: &mut Vec<(String, Vec<u8>)>,
) -> FigureView {
    match file {
        Some(file) => {
            files.push((file.clone(), png));
            FigureView {
                file,
                data_uri: None,
            }
        }
        None => {
            use base64::Engine as _;
            let uri = format!(
                "data:image/png;base64,{}",
                base64::engine::general_purpose::STANDARD.encode(&png)
            );
            FigureView {
                file: uri.clone(),
                data_uri: Some(uri),
            }
        }
    }
}

/// The display policy of a language with the options' digits and exact-form length.
pub fn policy(lang: Lang, options: &Options) -> DisplayPolicy {
    DisplayPolicy {
        digits: options.digits.max(1),
        max_exact_len: options.max_exact_len,
        ..DisplayPolicy::for_lang(lang)
    }
}
