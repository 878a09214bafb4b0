//! The typed problem, as the rest of raysteps sees it: one object or a scene (objects
//! with their materials, lights, a ray or a camera), every number exact as the teacher
//! wrote it, and the error every reading step reports (file, line, column, what to do).

use std::fmt;

use crate::exact::{Exact, NoExactForm, Rational};
use crate::geometry::linalg::Vec3;
use crate::geometry::shape::AnyShape;
use crate::geometry::transform::Elementary;

/// A line and column (1-based, in characters) of a problem file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Place {
    /// From 1.
    pub line: usize,
    /// From 1, in characters.
    pub column: usize,
}

impl Place {
    /// The place of a byte offset in `text`.
    pub(crate) fn of(text: &str, offset: usize) -> Place {
        let before = &text[..offset.min(text.len())];
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        Place {
            line: before.matches('\n').count() + 1,
            column: before[line_start..].chars().count() + 1,
        }
    }
}

/// Why a problem file cannot be used: where, and what to do about it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ProblemError {
    /// The file's name, as messages show it.
    pub file: String,
    /// Where in the file, when the error has a place.
    pub place: Option<Place>,
    /// The sentence: what is wrong and what to do.
    pub message: String,
    /// The file asks for more than raysteps works (objects, lights, triangles, nesting):
    /// a limit reached (exit 3), not bad input.
    pub limit: bool,
}

impl ProblemError {
    /// The same refusal, as a limit reached (exit 3): the file asks for more than raysteps
    /// works.
    pub fn as_limit(self) -> ProblemError {
        ProblemError {
            limit: true,
            ..self
        }
    }
}

impl fmt::Display for ProblemError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.place {
            Some(p) => write!(f, "{}:{}:{}: {}", self.file, p.line, p.column, self.message),
            None => write!(f, "{}: {}", self.file, self.message),
        }
    }
}

impl std::error::Error for ProblemError {}

pub use crate::lang::Lang;

/// A text of the problem file: one string, as written, or one per language
/// (`statement = { fr = "…", en = "…" }`), so that a document is in one language.
#[derive(Clone, Debug, PartialEq)]
pub enum Text {
    /// One string, whatever the language.
    Plain(String),
    /// One string per language.
    Languages(Vec<(Lang, String)>),
}

impl From<&str> for Text {
    fn from(text: &str) -> Text {
        Text::Plain(text.to_owned())
    }
}

impl From<String> for Text {
    fn from(text: String) -> Text {
        Text::Plain(text)
    }
}

impl Text {
    /// The text for a document in `lang`: the plain text, or that language's; `None` when
    /// the file gives other languages only.
    pub fn in_lang(&self, lang: Lang) -> Option<&str> {
        match self {
            Text::Plain(text) => Some(text),
            Text::Languages(texts) => texts
                .iter()
                .find(|(l, _)| *l == lang)
                .map(|(_, t)| t.as_str()),
        }
    }

    /// The text in `lang`, else in any language the file gives (a title is a name).
    pub fn in_lang_or_any(&self, lang: Lang) -> &str {
        match (self.in_lang(lang), self) {
            (Some(text), _) => text,
            (None, Text::Languages(texts)) => texts.first().map_or("", |(_, t)| t.as_str()),
            (None, Text::Plain(text)) => text,
        }
    }
}

/// A problem: one object, its placement, the ray. The unit every correction works, alone
/// or as one object of a [`Scene`].
#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    /// The exercise's title, if the file gives one.
    pub title: Option<Text>,
    /// Markdown text of the exercise.
    pub statement: Option<Text>,
    /// The language the file asks for, if it does.
    pub lang: Option<Lang>,
    /// The object and its placement.
    pub object: Object,
    /// The world ray.
    pub ray: Ray,
    /// Where the file gives the ray, for errors found while solving.
    pub ray_place: Option<Place>,
    /// The file gives a material but no light: nothing is lit, the material is not used,
    /// and the correction says so.
    pub unlit_material: bool,
    /// The file's first numbers beyond each float mode's range, for the error that names
    /// them.
    pub far: FarNumbers,
    /// The file's first expression that exact arithmetic refused, read in floating point.
    pub read_in_f64: Option<ReadInF64>,
}

/// An expression exact arithmetic refused (more than 16 square roots, more than 10,000
/// digits), read in floating point instead: a problem that holds one is computed in f64
/// (`--precision auto` says why; `exact` refuses it at its place).
#[derive(Clone, Debug, PartialEq)]
pub struct ReadInF64 {
    /// Where the file writes it.
    pub place: Place,
    /// What it is (`translate`, `radius`).
    pub what: String,
    /// Why exact arithmetic refused it, as its error says.
    pub reason: String,
}

/// The first number of a problem file that lies beyond the range of f64, and of f32
/// (a magnitude past the type's largest, or a non-zero one under its smallest normal):
/// a float mode that under- or overflows names it rather than "a value on the way".
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FarNumbers {
    /// The first number beyond f64's range, if any.
    pub f64: Option<FarNumber>,
    /// The first number beyond f32's range, if any.
    pub f32: Option<FarNumber>,
}

/// A number of the file, where it is, what it is (`translate`, `radius`) and how it is
/// written (shortened past 40 characters).
#[derive(Clone, Debug, PartialEq)]
pub struct FarNumber {
    /// Where the file writes it.
    pub place: Place,
    /// What it is (`translate`, `radius`).
    pub what: String,
    /// How it is written (shortened past 40 characters).
    pub written: String,
}

/// One object: its unit shape and its placement in the world.
#[derive(Clone, Debug, PartialEq)]
pub struct Object {
    /// The name a scene gives it (`name = "…"` in `[[objects]]`), as written.
    pub name: Option<String>,
    /// The unit geometry in object space, exact.
    pub shape: AnyShape,
    /// Applied first to last: M(object→world) = Tₙ⋯T₁.
    pub transform: Vec<Elementary>,
    /// Whether `transform` came from scale/rotate/translate (the slides' order).
    pub slides_order: bool,
    /// Angles without an exact cosine and sine, with where the file gives them.
    pub inexact_angles: Vec<(Option<Place>, NoExactForm)>,
    /// Where the file gives the object.
    pub place: Option<Place>,
    /// How it is lit (`material = { … }`), in a scene with lights; the book's defaults
    /// otherwise.
    pub material: Material,
}

/// The Ray Tracer Challenge's material: a colour (RGB, 0 … 1 each) and the Phong
/// coefficients, how much it reflects and lets through, and its refractive index.
#[derive(Clone, Debug, PartialEq)]
pub struct Material {
    /// RGB, each from 0 to 1.
    pub colour: [Exact; 3],
    /// The ambient coefficient.
    pub ambient: Exact,
    /// The diffuse coefficient.
    pub diffuse: Exact,
    /// The specular coefficient.
    pub specular: Exact,
    /// The specular exponent: a whole number from 1 to 10,000.
    pub shininess: u32,
    /// How much the surface reflects, from 0 to 1.
    pub reflective: Exact,
    /// How much light passes through it, from 0 to 1.
    pub transparency: Exact,
    /// The refractive index (1 for air).
    pub refractive_index: Exact,
}

impl Default for Material {
    /// The book's: white, ambient 0.1, diffuse 0.9, specular 0.9, shininess 200, neither
    /// reflective nor transparent, refractive index 1.
    fn default() -> Material {
        let tenth = |k: i64| Exact::from(Rational::new(k.into(), 10.into()));
        Material {
            colour: ints([1, 1, 1]),
            ambient: tenth(1),
            diffuse: tenth(9),
            specular: tenth(9),
            shininess: 200,
            reflective: Exact::from(0),
            transparency: Exact::from(0),
            refractive_index: Exact::from(1),
        }
    }
}

/// A point light: its position and its intensity (RGB).
#[derive(Clone, Debug, PartialEq)]
pub struct Light {
    /// Its position in the world.
    pub position: [Exact; 3],
    /// Its intensity, RGB.
    pub intensity: [Exact; 3],
    /// Where the file gives it, for errors.
    pub place: Option<Place>,
}

/// A scene: several objects seen along one ray, given or from a camera's pixel. A file
/// with `[[objects]]` or `[camera]` is one, even with a single object.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// The exercise's title, if the file gives one.
    pub title: Option<Text>,
    /// Markdown text of the exercise.
    pub statement: Option<Text>,
    /// The language the file asks for, if it does.
    pub lang: Option<Lang>,
    /// The objects, in the file's order (numbered from 1 in the documents).
    pub objects: Vec<Object>,
    /// The ray: given, or a camera's pixel's.
    pub sight: Sight,
    /// The point lights (`[[lights]]`); none: the correction stops at the visible point.
    pub lights: Vec<Light>,
    /// How many bounces of a reflected ray are followed (`[trace] depth`; 1 by default
    /// when some material reflects, else 0).
    pub depth: u32,
    /// A material is given but no light: nothing is lit, the material is not used, and
    /// the correction says so.
    pub unlit_material: bool,
    /// The groups the objects are in (`shape = "group"` and the instances of
    /// `[[models]]`), depth first; `objects` are the leaves, each placed by its own
    /// transformations then its groups', innermost first.
    pub groups: Vec<Group>,
    /// How many of each object's `transform` steps are its own; the rest are its groups'.
    pub own_steps: Vec<usize>,
    /// The file's first numbers beyond each float mode's range.
    pub far: FarNumbers,
    /// The file's first expression exact arithmetic refused, read in floating point.
    pub read_in_f64: Option<ReadInF64>,
}

/// A group of a scene: objects moved together by one placement, or a model placed by an
/// instance (whose own placement then applies after the model's).
#[derive(Clone, Debug, PartialEq)]
pub struct Group {
    /// The name the file gives it, as written (an instance's name).
    pub name: Option<String>,
    /// Its own placement, applied to its objects after theirs: M(group→parent).
    pub transform: Vec<Elementary>,
    /// Whether `transform` came from scale/rotate/translate (the slides' order).
    pub slides_order: bool,
    /// The groups it is in, from the top down (indices into `Scene::groups`).
    pub parents: Vec<usize>,
    /// The objects under it, at any depth (indices into `Scene::objects`).
    pub leaves: std::ops::Range<usize>,
    /// The model it places, for an instance.
    pub model: Option<String>,
    /// Where the file gives it.
    pub place: Option<Place>,
}

impl Scene {
    /// The factors of M(group→world) for group `g`, applied first to last: its own
    /// placement, then each enclosing group's, innermost first.
    pub fn group_to_world_steps(&self, g: usize) -> Vec<Elementary> {
        let group = &self.groups[g];
        group
            .transform
            .iter()
            .chain(
                group
                    .parents
                    .iter()
                    .rev()
                    .flat_map(|&p| &self.groups[p].transform),
            )
            .cloned()
            .collect()
    }

    /// The groups object `k` is in, from the top down.
    pub fn groups_of(&self, k: usize) -> Vec<usize> {
        (0..self.groups.len())
            .filter(|&g| self.groups[g].leaves.contains(&k))
            .collect()
    }
}

/// Where a scene's ray comes from.
#[derive(Clone, Debug, PartialEq)]
#[allow(
    clippy::large_enum_variant,
    reason = "a scene holds one, read once from its file"
)]
pub enum Sight {
    /// Given in `[ray]`, with its place.
    Ray(Ray, Option<Place>),
    /// Through one pixel of `[camera]`.
    Camera(Camera),
}

/// A pinhole camera, The Ray Tracer Challenge's: an eye at `from` looking at `to`, `up`
/// giving the image's vertical, `fov` degrees across the image's longer side, an image of
/// `size` pixels (width, height), and the pixel whose ray is worked (column, row from the
/// top left).
#[derive(Clone, Debug, PartialEq)]
pub struct Camera {
    /// The eye's position.
    pub from: [Exact; 3],
    /// The point it looks at.
    pub to: [Exact; 3],
    /// The image's vertical, before it is made perpendicular to the line of sight.
    pub up: [Exact; 3],
    /// The field of view, in degrees, strictly between 0 and 180.
    pub fov: Exact,
    /// The image's width and height, in pixels.
    pub size: [u32; 2],
    /// The worked pixel: its column and row from the top left.
    pub pixel: [u32; 2],
    /// Half the field of view has no exact tangent (then only a float mode solves it).
    pub inexact_fov: Option<(Option<Place>, NoExactForm)>,
    /// Where the file gives the camera, for errors.
    pub place: Option<Place>,
}

/// What a problem file holds: one object and a ray, or a scene.
#[derive(Clone, Debug, PartialEq)]
pub enum Input {
    /// One object and a ray.
    Problem(Box<Problem>),
    /// Several objects, or a camera.
    Scene(Box<Scene>),
}

impl From<Problem> for Input {
    fn from(p: Problem) -> Input {
        Input::Problem(Box::new(p))
    }
}

impl Input {
    /// The language the file asks for (`lang = "en"`), if it asks.
    pub fn lang(&self) -> Option<Lang> {
        match self {
            Input::Problem(p) => p.lang,
            Input::Scene(s) => s.lang,
        }
    }

    /// The one-object problem, when the file holds one.
    pub fn problem(&self) -> Option<&Problem> {
        match self {
            Input::Problem(p) => Some(p),
            Input::Scene(_) => None,
        }
    }

    /// The scene, when the file holds one.
    pub fn scene(&self) -> Option<&Scene> {
        match self {
            Input::Scene(s) => Some(s),
            Input::Problem(_) => None,
        }
    }

    /// The title the file gives, if it gives one.
    pub fn title(&self) -> Option<&Text> {
        match self {
            Input::Problem(p) => p.title.as_ref(),
            Input::Scene(s) => s.title.as_ref(),
        }
    }
}

/// The most objects a scene may hold: every one is worked in full.
pub const MAX_OBJECTS: usize = 32;

/// The most lights a scene may hold: each casts a shadow ray through every object.
pub const MAX_LIGHTS: usize = 8;

/// The largest image side a camera may have, in pixels.
pub const MAX_IMAGE_SIDE: u32 = 4096;

impl Scene {
    /// Every angle of the scene without an exact cosine and sine: the objects', then the
    /// camera's half field of view.
    pub fn inexact_angles(&self) -> Vec<(Option<Place>, NoExactForm)> {
        let mut all: Vec<_> = self
            .objects
            .iter()
            .flat_map(|o| o.inexact_angles.iter().cloned())
            .collect();
        if let Sight::Camera(camera) = &self.sight
            && let Some(e) = &camera.inexact_fov
        {
            all.push(e.clone());
        }
        all
    }

    /// Object `k` with the world ray `ray`, as a problem of its own.
    pub fn object_problem(&self, k: usize, ray: Ray) -> Problem {
        Problem {
            title: None,
            statement: None,
            lang: self.lang,
            object: self.objects[k].clone(),
            ray,
            ray_place: self.sight_place(),
            unlit_material: false,
            far: self.far.clone(),
            read_in_f64: self.read_in_f64.clone(),
        }
    }

    /// Where the file gives the ray or the camera.
    pub fn sight_place(&self) -> Option<Place> {
        match &self.sight {
            Sight::Ray(_, place) => *place,
            Sight::Camera(c) => c.place,
        }
    }
}

/// The world-space ray r(t) = origin + direction·t.
#[derive(Clone, Debug, PartialEq)]
pub struct Ray {
    /// r₀, a point.
    pub origin: [Exact; 3],
    /// v, not necessarily a unit vector.
    pub direction: [Exact; 3],
}

pub(crate) fn vec3(v: &[Exact; 3]) -> Vec3<Exact> {
    Vec3::new(v[0].clone(), v[1].clone(), v[2].clone())
}

pub(crate) fn ints(v: [i64; 3]) -> [Exact; 3] {
    v.map(Exact::from)
}
