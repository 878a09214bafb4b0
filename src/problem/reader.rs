//! The problem file validated into the model: every key checked, every number made exact,
//! every error one sentence naming the file, the line and the column, and what to do. The
//! keys of an `[object]` table left for its shape are [`Params`], which the shape reads
//! through `ShapeParams`.

use std::ops::Range;

use toml::Spanned;

use num_traits::ToPrimitive;

use crate::exact::{Exact, NoExactForm, Rational};
use crate::geometry::linalg::Vec3;
use crate::geometry::shape::{AnyShape, SHAPES};
use crate::geometry::transform::{self, Elementary};

use super::examples::SITUATION_A_TOML;
use super::model::*;
use crate::geometry::shape::mesh::{BuiltMesh, Mesh, MeshData, MeshInput};
use crate::geometry::shape::{ParamError, Point, ShapeParams};

use super::raw::*;

mod mesh;
pub use mesh::MAX_MODEL_BYTES;

// ------------------------------------------------------------------ validation

/// An object as read, with where its material is (a material without a light is noted).
#[derive(Clone)]
pub(super) struct ReadObject {
    pub(super) object: Object,
    pub(super) material_place: Option<Place>,
}

pub(super) struct Reader<'a> {
    pub(super) text: &'a str,
    pub(super) file: &'a str,
    /// The obj models read so far, by path, built: a model named by many objects is read
    /// and built once, and its triangles and hierarchy are shared.
    pub(super) models: std::cell::RefCell<Vec<(std::path::PathBuf, Mesh)>>,
    /// The first numbers read beyond each float mode's range.
    pub(super) far: std::cell::RefCell<FarNumbers>,
    /// The first expression exact arithmetic refused, read in floating point.
    pub(super) read_in_f64: std::cell::RefCell<Option<ReadInF64>>,
    /// Where each line of `text` starts: a place is found in log n, so that a file of
    /// 12,000 models is not read in quadratic time by its own error positions.
    pub(super) line_starts: Vec<usize>,
    /// The last place found (byte offset, column): the next on the same line, further on,
    /// counts its column from there (a file's places are mostly asked in order, and one
    /// line of 25,000 inline tables would count its characters 25,000 times).
    pub(super) last_place: std::cell::Cell<(usize, usize)>,
}

impl Input {
    /// The language a problem file asks for (`lang = "fr"` at its top), read before the
    /// rest so that its errors are in that language; `None` when the file says nothing,
    /// or is not TOML enough to say.
    pub fn asked_lang(text: &str) -> Option<Lang> {
        let table: toml::Table = toml::from_str(text).ok()?;
        match table.get("lang")?.as_str()? {
            "fr" => Some(Lang::Fr),
            "en" => Some(Lang::En),
            _ => None,
        }
    }
}

/// What a value is, as an error names it (the file's raw reader names a table).
fn kind_text(kind: &str) -> String {
    match kind {
        "a table" => tr!("a table"),
        other => other.to_owned(),
    }
}

impl<'a> Reader<'a> {
    /// The reader of `text`, which errors name `file`.
    pub(super) fn new(text: &'a str, file: &'a str) -> Reader<'a> {
        Reader {
            text,
            file,
            models: Default::default(),
            far: Default::default(),
            read_in_f64: Default::default(),
            line_starts: std::iter::once(0)
                .chain(text.match_indices('\n').map(|(i, _)| i + 1))
                .collect(),
            last_place: std::cell::Cell::new((usize::MAX, 0)),
        }
    }

    pub(super) fn place(&self, span: &Range<usize>) -> Place {
        let offset = span.start.min(self.text.len());
        let line = self.line_starts.partition_point(|&start| start <= offset);
        let start = self.line_starts[line - 1];
        let (last, last_column) = self.last_place.get();
        let column = if (start..=offset).contains(&last) {
            last_column + self.text[last..offset].chars().count()
        } else {
            self.text[start..offset].chars().count() + 1
        };
        self.last_place.set((offset, column));
        Place { line, column }
    }

    pub(super) fn error(&self, span: Option<Range<usize>>, message: &str) -> ProblemError {
        ProblemError {
            limit: false,
            file: self.file.to_owned(),
            place: span.map(|s| self.place(&s)),
            message: message.to_owned(),
        }
    }

    pub(super) fn at(&self, span: &Range<usize>, message: &str) -> ProblemError {
        self.error(Some(span.clone()), message)
    }

    fn number(&self, n: &Spanned<Number>, what: &str) -> Result<Exact, ProblemError> {
        self.number_at(n.get_ref(), &n.span(), what)
    }

    pub(super) fn number_at(
        &self,
        n: &Number,
        span: &Range<usize>,
        what: &str,
    ) -> Result<Exact, ProblemError> {
        let x = self.read_number(n, span, what)?;
        self.note_range(&x, span, what);
        Ok(x)
    }

    /// Keeps `x` as the file's first number beyond f64's (or f32's) range, if it is.
    fn note_range(&self, x: &Exact, span: &Range<usize>, what: &str) {
        let f = x.to_f64().abs();
        let beyond = |max: f64, min: f64| !x.is_zero() && !(min..=max).contains(&f);
        let beyond_f64 = beyond(f64::MAX, f64::MIN_POSITIVE);
        let beyond_f32 = beyond(f64::from(f32::MAX), f64::from(f32::MIN_POSITIVE));
        if !beyond_f32 {
            return;
        }
        let text = self.text[span.clone()].trim_matches('"');
        let written = match text.char_indices().nth(40) {
            Some((end, _)) => format!("{}…", &text[..end]),
            None => text.to_owned(),
        };
        let number = FarNumber {
            place: self.place(span),
            what: what.to_owned(),
            written,
        };
        let mut far = self.far.borrow_mut();
        if beyond_f64 && far.f64.is_none() {
            far.f64 = Some(number.clone());
        }
        if far.f32.is_none() {
            far.f32 = Some(number);
        }
    }

    fn read_number(
        &self,
        n: &Number,
        span: &Range<usize>,
        what: &str,
    ) -> Result<Exact, ProblemError> {
        match n {
            Number::Int(i) => Ok(Exact::from(*i)),
            Number::Float => {
                let literal: String = self.text[span.clone()].chars().filter(|&c| c != '_').collect();
                if literal.contains("inf") || literal.contains("nan") {
                    return Err(self.at(span, &tr!("{what} must be a finite number, not {literal}", what, literal)));
                }
                Exact::parse(&literal).map_err(|e| self.at(span, &tr!("{what}: {reason}", what, reason = e.message)))
            }
            Number::Text(t) => Exact::parse(t).or_else(|e| {
                // Too large for exact arithmetic, not miswritten: read in floating point,
                // for f64 to compute the problem (exact refuses it, auto says why).
                match Exact::parse_f64(t).ok().and_then(Exact::from_f64) {
                    Some(x) if e.too_large => {
                        self.read_in_f64.borrow_mut().get_or_insert(ReadInF64 {
                            // The expression, after its opening quote.
                            place: self.place(&(span.start + 1..span.start + 1)),
                            what: what.to_owned(),
                            reason: e.message,
                        });
                        Ok(x)
                    }
                    _ => Err(e),
                }
            }).map_err(|e| {
                // The expression starts after the opening quote.
                let start = span.start + 1 + t.char_indices().nth(e.column - 1).map_or(t.len(), |(i, _)| i);
                self.at(
                    &(start..start),
                    &tr!("{what}: {reason} in \"{t}\"; write a number or an expression such as \"sqrt(2)/2\"", what, reason = e.message, t),
                )
            }),
        }
    }

    pub(super) fn vec3(
        &self,
        v: &Spanned<Vec<Spanned<Number>>>,
        what: &str,
    ) -> Result<[Exact; 3], ProblemError> {
        self.vec3_at(v.get_ref(), &v.span(), what)
    }

    pub(super) fn vec3_at(
        &self,
        items: &[Spanned<Number>],
        span: &Range<usize>,
        what: &str,
    ) -> Result<[Exact; 3], ProblemError> {
        if items.len() != 3 {
            return Err(self.at(
                span,
                &tr!(
                    "{what} needs 3 numbers [x, y, z], found {count}",
                    what,
                    count = items.len()
                ),
            ));
        }
        Ok([
            self.number(&items[0], what)?,
            self.number(&items[1], what)?,
            self.number(&items[2], what)?,
        ])
    }

    pub(super) fn scale(
        &self,
        spec: &ScaleSpec,
        span: &Range<usize>,
    ) -> Result<[Exact; 3], ProblemError> {
        let factors = match spec {
            ScaleSpec::Uniform(n) => {
                let k = self.number_at(n, span, "scale")?;
                [k.clone(), k.clone(), k]
            }
            ScaleSpec::Axes(items) => self.vec3_at(items, span, "scale")?,
        };
        if factors.iter().any(Exact::is_zero) {
            return Err(self.at(span, &tr!("a zero scale flattens the object and makes the matrix singular; use non-zero factors")));
        }
        Ok(factors)
    }

    pub(super) fn angle(
        &self,
        n: &Spanned<Number>,
        what: &str,
        inexact: &mut Vec<(Option<Place>, NoExactForm)>,
    ) -> Result<Exact, ProblemError> {
        let a = self.number(n, what)?;
        if let Err(e) = Exact::cos_sin_deg(&a) {
            inexact.push((Some(self.place(&n.span())), e));
        }
        Ok(a)
    }

    /// A title or statement: a string, or one per language (`fr`, `en`).
    pub(super) fn text(&self, raw: Spanned<RawText>) -> Result<Text, ProblemError> {
        let span = raw.span();
        match raw.into_inner() {
            RawText::Plain(text) => Ok(Text::Plain(text)),
            RawText::Languages(texts) => {
                let mut out = Vec::new();
                for (code, text) in texts {
                    let lang = match code.as_str() {
                        "fr" => Lang::Fr,
                        "en" => Lang::En,
                        _ => {
                            return Err(self.at(
                                &span,
                                &tr!("unknown language \"{code}\" in this text; use fr = \"…\" and en = \"…\"", code),
                            ));
                        }
                    };
                    out.push((lang, text));
                }
                if out.is_empty() {
                    return Err(self.at(
                        &span,
                        &tr!("this text is empty; give fr = \"…\" and/or en = \"…\", or a string"),
                    ));
                }
                Ok(Text::Languages(out))
            }
        }
    }

    /// The shape named by `shape = "…"`, reading its own keys; any key left is refused.
    pub(super) fn shape(
        &self,
        object: &mut RawObject,
        table: &Range<usize>,
    ) -> Result<AnyShape, ProblemError> {
        let names = || {
            let names: Vec<String> = SHAPES.iter().map(|e| format!("\"{}\"", e.name)).collect();
            names.join(", ")
        };
        let Some(name) = &object.shape else {
            return Err(self.at(
                table,
                &tr!(
                    "missing field `shape`; give the shape, one of {names} (shape = \"sphere\")",
                    names = names()
                ),
            ));
        };
        let Some(entry) = SHAPES.iter().find(|e| e.name == name.get_ref()) else {
            return Err(self.at(
                &name.span(),
                &tr!(
                    "unknown shape \"{name}\"{hint}; use one of {names}",
                    name = name.get_ref(),
                    hint = crate::lang::hint(
                        name.get_ref(),
                        &SHAPES.iter().map(|e| e.name).collect::<Vec<_>>()
                    ),
                    names = names()
                ),
            ));
        };
        let mut params = Params {
            reader: self,
            keys: std::mem::take(&mut object.params),
            shape: name.span(),
        };
        let shape = entry.read(&mut params).map_err(|e| ProblemError {
            limit: false,
            file: e.file.unwrap_or_else(|| self.file.to_owned()),
            place: e.at.map(|(line, column)| Place { line, column }),
            message: e.message,
        })?;
        if let Some((key, _)) = params.keys.first() {
            let key_name = key.get_ref();
            let message = match SHAPES.iter().find(|e| e.keys.contains(&key_name.as_str())) {
                Some(owner) => tr!(
                    "`{key_name}` is a key of the {owner}, not of the {shape}; remove it, or set shape = \"{owner}\"",
                    key_name,
                    owner = owner.name,
                    shape = entry.name
                ),
                None => {
                    let mut keys = vec!["shape", "scale", "rotate", "translate", "transform"];
                    keys.extend(entry.keys);
                    tr!(
                        "unknown field `{key_name}`{hint}; the keys of the {shape} are {keys}",
                        key_name,
                        hint = crate::lang::hint(key_name, &keys),
                        shape = entry.name,
                        keys = keys.join(", ")
                    )
                }
            };
            return Err(self.at(&key.span(), &message));
        }
        Ok(shape)
    }

    pub(super) fn input(&self, raw: RawProblem) -> Result<Input, ProblemError> {
        let lang = match &raw.lang {
            None => None,
            Some(l) => Some(match l.get_ref().as_str() {
                "fr" => Lang::Fr,
                "en" => Lang::En,
                other => {
                    return Err(self.at(
                        &l.span(),
                        &tr!("unknown language \"{other}\"; use \"fr\" or \"en\"", other),
                    ));
                }
            }),
        };
        let title = raw.title.map(|t| self.text(t)).transpose()?;
        let statement = raw.statement.map(|t| self.text(t)).transpose()?;
        let listed = raw.objects.is_some();
        let (mut groups, mut own_steps) = (Vec::new(), Vec::new());
        let raw_models = raw.models;
        if let (Some(models), None) = (&raw_models, &raw.objects) {
            return Err(self.at(&models.span(), &tr!("[[models]] are placed by [[objects]] with `model = \"…\"`; add them, or remove the models")));
        }
        let objects = match (raw.object, raw.objects) {
            (Some(object), None) => vec![self.object(object, false)?],
            (None, Some(objects)) => {
                let span = objects.span();
                let objects = objects.into_inner();
                if objects.is_empty() {
                    return Err(self.at(
                        &span,
                        &tr!("a scene needs at least one object; add an [[objects]] table"),
                    ));
                }
                if objects.len() > MAX_OBJECTS {
                    return Err(self.at(
                        &objects[MAX_OBJECTS].span(),
                        &tr!("a scene holds at most {MAX_OBJECTS} objects, each worked in full; split it into several problems", MAX_OBJECTS),
                    ).as_limit());
                }
                let models = match raw_models {
                    Some(models) => models
                        .into_inner()
                        .into_iter()
                        .map(|m| {
                            let name = m.get_ref().name.clone();
                            let Some(name) = name else {
                                return Err(self.at(
                                    &m.span(),
                                    &tr!("a model needs a name (`name = \"…\"`), by which `model = \"…\"` places it"),
                                ));
                            };
                            Ok((name.into_inner(), self.node(m, 1)?))
                        })
                        .collect::<Result<Vec<_>, _>>()?,
                    None => Vec::new(),
                };
                self.distinct_group_names(&objects)?;
                let mut tree = Tree::default();
                for o in objects {
                    let node = self.node(o, 1)?;
                    self.expand(&node, &models, &mut tree, &mut Vec::new())?;
                }
                if tree.leaves.is_empty() {
                    return Err(self.at(
                        &span,
                        &tr!("the scene's groups hold no object; give a group at least one child"),
                    ));
                }
                groups = tree.groups;
                own_steps = tree.own_steps;
                tree.leaves
            }
            (Some(_), Some(objects)) => {
                return Err(self.at(
                    &objects.span(),
                    &tr!("give either one [object] or a list of [[objects]], not both"),
                ));
            }
            (None, None) => {
                return Err(self.at(
                    &(0..0),
                    &tr!("missing [object]; give an [object] with its shape, or [[objects]] for a scene"),
                ));
            }
        };
        let sight = match (raw.ray, raw.camera) {
            (Some(ray), None) => {
                Sight::Ray(self.ray(ray.get_ref())?, Some(self.place(&ray.span())))
            }
            (None, Some(camera)) => Sight::Camera(self.camera(&camera)?),
            (Some(_), Some(camera)) => {
                return Err(self.at(
                    &camera.span(),
                    &tr!("give either a [ray] or a [camera], not both"),
                ));
            }
            (None, None) => {
                return Err(self.at(
                    &(0..0),
                    &tr!("missing [ray]; give a [ray] with origin and direction, or a [camera]"),
                ));
            }
        };
        let lights = match raw.lights {
            None => Vec::new(),
            Some(lights) => {
                let span = lights.span();
                let lights = lights.into_inner();
                if lights.is_empty() {
                    return Err(self.at(
                        &span,
                        &tr!("[[lights]] holds no light; give each a position, or remove it"),
                    ));
                }
                if lights.len() > MAX_LIGHTS {
                    return Err(self
                        .at(
                            &lights[MAX_LIGHTS].span(),
                            &tr!(
                                "a scene holds at most {MAX_LIGHTS} lights; remove some",
                                MAX_LIGHTS
                            ),
                        )
                        .as_limit());
                }
                lights
                    .iter()
                    .map(|l| self.light(l))
                    .collect::<Result<_, _>>()?
            }
        };
        // A material without a light is noted, not refused: nothing is lit (#29).
        let unlit_material =
            lights.is_empty() && objects.iter().any(|o| o.material_place.is_some());
        let objects: Vec<Object> = objects.into_iter().map(|o| o.object).collect();
        let objects_steps: Vec<usize> = objects.iter().map(|o| o.transform.len()).collect();
        let bounces = objects
            .iter()
            .any(|o| !o.material.reflective.is_zero() || !o.material.transparency.is_zero());
        let depth = match &raw.trace {
            None => u32::from(bounces),
            Some(trace) => {
                if lights.is_empty() {
                    return Err(self.at(&trace.span(), &tr!("[trace] follows reflections and refractions of lit scenes, and this scene has no light; add [[lights]] or remove [trace]")));
                }
                let d = &trace.get_ref().depth;
                self.number(d, &tr!("the depth"))?
                    .to_rational()
                    .filter(|q| q.is_integer())
                    .and_then(|q| q.to_integer().to_u32())
                    .filter(|k| *k <= MAX_DEPTH)
                    .ok_or_else(|| {
                        self.at(
                            &d.span(),
                            &tr!(
                                "the depth is a whole number of bounces from 0 to {MAX_DEPTH}",
                                MAX_DEPTH
                            ),
                        )
                    })?
            }
        };
        let scene = listed || matches!(sight, Sight::Camera(_)) || !lights.is_empty();
        if scene {
            return Ok(Input::Scene(Box::new(Scene {
                title,
                statement,
                lang,
                objects,
                sight,
                lights,
                depth,
                unlit_material,
                own_steps: if own_steps.is_empty() {
                    objects_steps
                } else {
                    own_steps
                },
                groups,
                far: self.far.take(),
                read_in_f64: self.read_in_f64.take(),
            })));
        }
        let (Some(object), Sight::Ray(ray, ray_place)) = (objects.into_iter().next(), sight) else {
            unreachable!("a file that is not a scene has one object and a ray");
        };
        Ok(Input::Problem(Box::new(Problem {
            title,
            statement,
            lang,
            object,
            ray,
            ray_place,
            unlit_material,
            far: self.far.take(),
            read_in_f64: self.read_in_f64.take(),
        })))
    }

    /// One object: `[object]`, or an entry of `[[objects]]` (`in_scene`), which may be named.
    pub(super) fn object(
        &self,
        raw: Spanned<RawObject>,
        in_scene: bool,
    ) -> Result<ReadObject, ProblemError> {
        let object_span = raw.span();
        let mut object = raw.into_inner();
        let mut inexact = Vec::new();
        let material_place = object.material.as_ref().map(|m| self.place(&m.span()));
        let material = match object.material.take() {
            Some(m) => self.material(m.get_ref())?,
            None => Material::default(),
        };
        let name = match object.name.take() {
            Some(name) if !in_scene => {
                return Err(self.at(
                    &name.span(),
                    &tr!("`name` names an object of a scene; remove it, or write the object as [[objects]]"),
                ));
            }
            Some(name) if name.get_ref().trim().is_empty() => {
                return Err(self.at(
                    &name.span(),
                    &tr!("this object's name is empty; give it a name or remove `name`"),
                ));
            }
            other => other.map(Spanned::into_inner),
        };

        let shape = self.shape(&mut object, &object_span)?;

        let (transform, slides_order) = self.placement(&object, &mut inexact)?;

        Ok(ReadObject {
            object: Object {
                name,
                shape,
                transform,
                slides_order,
                inexact_angles: inexact,
                place: Some(self.place(&object_span)),
                material,
            },
            material_place,
        })
    }

    /// An object's or a group's placement: `transform`, applied first to last, or
    /// scale/rotate/translate in the slides' order (with whether it is that order).
    pub(super) fn placement(
        &self,
        object: &RawObject,
        inexact: &mut Vec<(Option<Place>, NoExactForm)>,
    ) -> Result<(Vec<Elementary>, bool), ProblemError> {
        Ok(if let Some(steps) = &object.transform {
            if let Some(span) = [
                object.scale.as_ref().map(|s| s.span()),
                object.rotate.as_ref().map(|s| s.span()),
                object.translate.as_ref().map(|s| s.span()),
            ]
            .into_iter()
            .flatten()
            .next()
            {
                return Err(self.at(
                    &span,
                    &tr!("give either `transform` or scale/rotate/translate, not both"),
                ));
            }
            let mut out = Vec::new();
            for step in steps.get_ref() {
                let span = step.span();
                let elementary = match step.get_ref() {
                    RawStep::Scale(s) => Elementary::Scale(self.scale(s, &span)?),
                    RawStep::Translate(t) => {
                        Elementary::Translate(self.vec3_at(t, &span, "translate")?)
                    }
                    RawStep::RotateX(a) => Elementary::RotateX(self.angle(a, "rotate_x", inexact)?),
                    RawStep::RotateY(a) => Elementary::RotateY(self.angle(a, "rotate_y", inexact)?),
                    RawStep::RotateZ(a) => Elementary::RotateZ(self.angle(a, "rotate_z", inexact)?),
                    RawStep::Shear(h) => {
                        if h.len() != 6 {
                            return Err(self.at(
                                &span,
                                &tr!(
                                    "shear needs 6 numbers [xy, xz, yx, yz, zx, zy], found {count}",
                                    count = h.len()
                                ),
                            ));
                        }
                        let mut v = Vec::with_capacity(6);
                        for n in h {
                            v.push(self.number(n, "shear")?);
                        }
                        let shear = Elementary::Shear(std::array::from_fn(|k| v[k].clone()));
                        if matches!(shear.matrices::<Exact>(), Ok(None)) {
                            return Err(self.at(&span, &tr!("this shear is singular (its matrix has no inverse); change its factors")));
                        }
                        shear
                    }
                };
                out.push(elementary);
            }
            (out, false)
        } else {
            let scale = match &object.scale {
                Some(s) => self.scale(s.get_ref(), &s.span())?,
                None => ints([1, 1, 1]),
            };
            let rotate = match &object.rotate {
                Some(r) => {
                    let items = r.get_ref();
                    if items.len() != 3 {
                        return Err(self.at(
                            &r.span(),
                            &tr!(
                                "rotate needs 3 angles [x, y, z] in degrees, found {count}",
                                count = items.len()
                            ),
                        ));
                    }
                    [
                        self.angle(&items[0], "rotate", inexact)?,
                        self.angle(&items[1], "rotate", inexact)?,
                        self.angle(&items[2], "rotate", inexact)?,
                    ]
                }
                None => ints([0, 0, 0]),
            };
            let translate = match &object.translate {
                Some(t) => self.vec3(t, "translate")?,
                None => ints([0, 0, 0]),
            };
            (transform::slides_order(scale, rotate, translate), true)
        })
    }

    /// A number of a material between `lo` and `hi` (`hi` none: no upper bound).
    pub(super) fn coefficient(
        &self,
        n: &Option<Spanned<Number>>,
        what: &str,
        default: Exact,
        hi: Option<i64>,
    ) -> Result<Exact, ProblemError> {
        let Some(n) = n else { return Ok(default) };
        let x = self.number(n, what)?;
        let below_zero = x.sign() == std::cmp::Ordering::Less;
        let above =
            hi.is_some_and(|h| (&x - &Exact::from(h)).sign() == std::cmp::Ordering::Greater);
        if below_zero || above {
            let range = match hi {
                Some(h) => tr!("from 0 to {h}", h),
                None => tr!("0 or more"),
            };
            return Err(self.at(
                &n.span(),
                &tr!("the material's {what} is a number {range}", what, range),
            ));
        }
        Ok(x)
    }

    pub(super) fn material(&self, m: &RawMaterial) -> Result<Material, ProblemError> {
        let d = Material::default();
        let colour = match &m.colour {
            None => d.colour,
            Some(c) => {
                let colour = self.vec3(c, &tr!("the material's colour"))?;
                if colour.iter().any(|x| x.sign() == std::cmp::Ordering::Less) {
                    return Err(self.at(
                        &c.span(),
                        &tr!("a colour's red, green and blue are 0 or more (1 is full)"),
                    ));
                }
                colour
            }
        };
        let shininess = match &m.shininess {
            None => d.shininess,
            Some(n) => self
                .number(n, &tr!("the material's shininess"))?
                .to_rational()
                .filter(|q| q.is_integer())
                .and_then(|q| q.to_integer().to_u32())
                .filter(|k| (1..=10_000).contains(k))
                .ok_or_else(|| {
                    self.at(
                        &n.span(),
                        &tr!("the material's shininess is a whole number from 1 to 10000"),
                    )
                })?,
        };
        let refractive_index = match &m.refractive_index {
            None => d.refractive_index,
            Some(n) => {
                let x = self.number(n, &tr!("the material's refractive_index"))?;
                if x.sign() != std::cmp::Ordering::Greater {
                    return Err(self.at(
                        &n.span(),
                        &tr!("a refractive index is a positive number (1 for air, 1.5 for glass)"),
                    ));
                }
                x
            }
        };
        let material = Material {
            colour,
            ambient: self.coefficient(&m.ambient, "ambient", d.ambient, None)?,
            diffuse: self.coefficient(&m.diffuse, "diffuse", d.diffuse, None)?,
            specular: self.coefficient(&m.specular, "specular", d.specular, None)?,
            shininess,
            reflective: self.coefficient(&m.reflective, "reflective", d.reflective, Some(1))?,
            transparency: self.coefficient(
                &m.transparency,
                "transparency",
                d.transparency,
                Some(1),
            )?,
            refractive_index,
        };
        Ok(material)
    }

    pub(super) fn light(&self, raw: &Spanned<RawLight>) -> Result<Light, ProblemError> {
        let l = raw.get_ref();
        let intensity = match &l.intensity {
            None => ints([1, 1, 1]),
            Some(i) => {
                let intensity = self.vec3(i, &tr!("the light's intensity"))?;
                if intensity
                    .iter()
                    .any(|x| x.sign() == std::cmp::Ordering::Less)
                {
                    return Err(self.at(
                        &i.span(),
                        &tr!("a light's intensity is 0 or more in red, green and blue"),
                    ));
                }
                intensity
            }
        };
        Ok(Light {
            position: self.vec3(&l.position, &tr!("the light's position"))?,
            intensity,
            place: Some(self.place(&raw.span())),
        })
    }

    pub(super) fn ray(&self, ray: &RawRay) -> Result<Ray, ProblemError> {
        let origin = self.vec3(&ray.origin, &tr!("the ray's origin"))?;
        let direction = self.vec3(&ray.direction, &tr!("the ray's direction"))?;
        if direction.iter().all(Exact::is_zero) {
            return Err(self.at(
                &ray.direction.span(),
                &tr!("the ray's direction is the zero vector; give a non-zero direction"),
            ));
        }
        Ok(Ray { origin, direction })
    }

    /// A positive whole number of pixels, at most `max`.
    pub(super) fn pixels(
        &self,
        n: &Spanned<Number>,
        what: &str,
        max: u32,
    ) -> Result<u32, ProblemError> {
        let value = self.number(n, what)?;
        value
            .to_rational()
            .filter(|q| q.is_integer())
            .and_then(|q| q.to_integer().to_u32())
            .filter(|&k| k <= max)
            .ok_or_else(|| {
                self.at(
                    &n.span(),
                    &tr!("{what} must be a whole number from 0 to {max}", what, max),
                )
            })
    }

    pub(super) fn pair(
        &self,
        v: &Spanned<Vec<Spanned<Number>>>,
        what: &str,
        names: &str,
    ) -> Result<[Spanned<Number>; 2], ProblemError> {
        match v.get_ref().as_slice() {
            [a, b] => Ok([a.clone(), b.clone()]),
            items => Err(self.at(
                &v.span(),
                &tr!(
                    "{what} needs 2 numbers [{names}], found {count}",
                    what,
                    names,
                    count = items.len()
                ),
            )),
        }
    }

    pub(super) fn camera(&self, raw: &Spanned<RawCamera>) -> Result<Camera, ProblemError> {
        let c = raw.get_ref();
        let from = self.vec3(&c.from, &tr!("the camera's from"))?;
        let to = self.vec3(&c.to, &tr!("the camera's to"))?;
        let up = self.vec3(&c.up, &tr!("the camera's up"))?;
        let forward: Vec3<Exact> = vec3(&to).sub(&vec3(&from));
        if forward.is_zero() {
            return Err(self.at(
                &c.to.span(),
                &tr!("the camera looks at its own position (to = from); give a point `to` away from `from`"),
            ));
        }
        if forward.cross(&vec3(&up)).is_zero() {
            return Err(self.at(
                &c.up.span(),
                &tr!("the camera's up is zero or along its line of sight, so the image has no vertical; give an up across it"),
            ));
        }
        let fov = self.number(&c.fov, &tr!("the camera's fov"))?;
        if fov.sign() != std::cmp::Ordering::Greater
            || (&fov - &Exact::from(180)).sign() != std::cmp::Ordering::Less
        {
            return Err(self.at(
                &c.fov.span(),
                &tr!("the camera's fov is an angle in degrees strictly between 0 and 180"),
            ));
        }
        let half = fov.clone() * &Exact::from(Rational::new(1.into(), 2.into()));
        let inexact_fov = Exact::cos_sin_deg(&half)
            .err()
            .map(|e| (Some(self.place(&c.fov.span())), e));
        let [w, h] = self.pair(&c.size, &tr!("the camera's size"), &tr!("width, height"))?;
        let size = [
            self.pixels(&w, &tr!("the image's width"), MAX_IMAGE_SIDE)?,
            self.pixels(&h, &tr!("the image's height"), MAX_IMAGE_SIDE)?,
        ];
        if size.contains(&0) {
            return Err(self.at(
                &c.size.span(),
                &tr!("the image needs at least one pixel each way; give a size such as [11, 11]"),
            ));
        }
        let [px, py] = self.pair(&c.pixel, &tr!("the camera's pixel"), &tr!("column, row"))?;
        let pixel = [
            self.pixels(&px, &tr!("the pixel's column"), size[0] - 1)?,
            self.pixels(&py, &tr!("the pixel's row"), size[1] - 1)?,
        ];
        Ok(Camera {
            from,
            to,
            up,
            fov,
            size,
            pixel,
            inexact_fov,
            place: Some(self.place(&raw.span())),
        })
    }
}

impl Problem {
    /// The slides' worked example (section 6, "Un exemple"): a unit sphere scaled by
    /// (3, 2, 1), rotated 45° about z, translated by (−3, 1, 0); a ray from (3, 4, 0)
    /// with direction (−2, −1, 0).
    pub fn situation_a() -> Problem {
        Problem::from_toml(SITUATION_A_TOML, "situation-a.toml")
            .expect("the built-in example is valid")
    }

    /// Reads a file of one `[object]` and a `[ray]`; `file` names it in errors. A scene
    /// is refused: see [`Input::from_toml`] for a command that takes both.
    pub fn from_toml(text: &str, file: &str) -> Result<Problem, ProblemError> {
        match Input::from_toml(text, file)? {
            Input::Problem(p) => Ok(*p),
            Input::Scene(_) => Err(ProblemError {
                limit: false,
                file: file.to_owned(),
                place: None,
                message: tr!(
                    "this file is a scene ([[objects]] or [camera]), and this command takes one [object] and a [ray]; `raysteps solve` works scenes"
                ),
            }),
        }
    }
}

impl Input {
    /// Reads a problem file, one object or a scene; `file` names it in errors.
    pub fn from_toml(text: &str, file: &str) -> Result<Input, ProblemError> {
        let reader = Reader::new(text, file);
        let raw: RawProblem = toml::from_str(text).map_err(|e| {
            let message = e.message().trim_end().trim_end_matches('.').to_owned();
            // serde's own "unknown field `x`, expected one of …" in the run's language,
            // with the key it most likely meant.
            if let Some(said) = unknown_named(&message) {
                return reader.error(e.span(), &said);
            }
            // TOML's own floats stop at f64's range; raysteps reads any number exactly
            // from a string.
            let help = if message.contains("overflowed") {
                tr!("a number beyond 1.8e308 is written as a string, such as \"1e309\", which raysteps reads exactly")
            } else {
                tr!("see `raysteps example` for the format")
            };
            reader.error(e.span(), &tr!("{message}; {help}", message, help))
        })?;
        reader.input(raw)
    }
}

/// serde's "unknown field `x`, expected one of `a`, `b`" (or "expected `a` or `b`", or
/// "unknown variant …") said in the run's language, with the name it most likely meant.
fn unknown_named(message: &str) -> Option<String> {
    let (field, rest) = message
        .strip_prefix("unknown field `")
        .map(|r| (true, r))
        .or_else(|| {
            message
                .strip_prefix("unknown variant `")
                .map(|r| (false, r))
        })?;
    let (word, expected) = rest.split_once('`')?;
    let names: Vec<&str> = expected.split('`').skip(1).step_by(2).collect();
    if names.is_empty() {
        return None;
    }
    let hint = crate::lang::hint(word, &names);
    let list = names.join(", ");
    Some(if field {
        tr!(
            "unknown key `{key}`{hint}; the keys here are {keys}",
            key = word,
            hint,
            keys = list
        )
    } else {
        tr!(
            "unknown value `{value}`{hint}; the values here are {values}",
            value = word,
            hint,
            values = list
        )
    })
}

/// The keys of the `[object]` table left for the shape, which takes those it reads.
pub struct Params<'a> {
    pub(super) reader: &'a Reader<'a>,
    pub(super) keys: Vec<(Spanned<String>, Spanned<Value>)>,
    /// Where the file names the shape, for a required key that is missing.
    pub(super) shape: Range<usize>,
}

impl Params<'_> {
    /// The value under `key`, taken out of the keys left for the shape.
    pub(super) fn take(&mut self, key: &str) -> Option<Spanned<Value>> {
        let i = self.keys.iter().position(|(k, _)| k.get_ref() == key)?;
        Some(self.keys.remove(i).1)
    }

    /// The vector under `key`, with its span, when the file gives one; `what` names it in
    /// errors ("the plane's normal").
    pub(super) fn take_vector(
        &mut self,
        key: &str,
        what: &str,
    ) -> Result<Option<Spanned<Vec3<Exact>>>, ProblemError> {
        match self.take(key) {
            None => Ok(None),
            Some(value) => self.vector_of(value, what).map(Some),
        }
    }

    /// The `count` points under `key` (`[[x, y, z], …]`), with the list's span.
    pub(super) fn take_points(
        &mut self,
        key: &str,
        count: usize,
        what: &str,
    ) -> Result<Option<Spanned<Vec<Point>>>, ProblemError> {
        let Some(value) = self.take(key) else {
            return Ok(None);
        };
        let span = value.span();
        let need = || tr!("{what} needs {count} points [[x, y, z], …]", what, count);
        let Value::List(items) = value.into_inner() else {
            return Err(self.reader.at(&span, &need()));
        };
        if items.len() != count {
            return Err(self.reader.at(
                &span,
                &tr!("{need}, found {count}", need = need(), count = items.len()),
            ));
        }
        let each = tr!("each point of {what}", what);
        let points = items
            .into_iter()
            .map(|item| self.vector_of(item, &each))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Some(Spanned::new(span, points)))
    }

    /// A vector from its value: three numbers.
    pub(super) fn vector_of(
        &self,
        value: Spanned<Value>,
        what: &str,
    ) -> Result<Spanned<Vec3<Exact>>, ProblemError> {
        let span = value.span();
        let not = |kind: &str| {
            self.reader.at(
                &span,
                &tr!("{what} needs 3 numbers [x, y, z], not {kind}", what, kind),
            )
        };
        let items = match value.into_inner() {
            Value::List(items) => items
                .into_iter()
                .map(|item| {
                    let span = item.span();
                    match item.into_inner() {
                        Value::Number(n) => Ok(Spanned::new(span, n)),
                        _ => Err(self.reader.at(&span, &tr!("{what} needs numbers", what))),
                    }
                })
                .collect::<Result<Vec<_>, _>>()?,
            Value::Number(_) => return Err(not(&tr!("one number"))),
            Value::Other(kind) => return Err(not(&kind_text(kind))),
            Value::Bool(_) => return Err(not(&tr!("a boolean"))),
        };
        let [x, y, z] = self.reader.vec3_at(&items, &span, what)?;
        Ok(Spanned::new(span, Vec3::new(x, y, z)))
    }

    /// The number under `key` (an integer, a decimal or an exact expression string), with
    /// its span, when the file gives one; `what` names it in errors.
    pub(super) fn take_number(
        &mut self,
        key: &str,
        what: &str,
    ) -> Result<Option<Spanned<Exact>>, ProblemError> {
        let Some(value) = self.take(key) else {
            return Ok(None);
        };
        let span = value.span();
        match value.into_inner() {
            Value::Number(n) => {
                let x = self.reader.number_at(&n, &span, what)?;
                Ok(Some(Spanned::new(span, x)))
            }
            Value::List(_) => Err(self
                .reader
                .at(&span, &tr!("{what} needs one number, not a list", what))),
            Value::Bool(_) => Err(self
                .reader
                .at(&span, &tr!("{what} needs a number, not a boolean", what))),
            Value::Other(kind) => Err(self.reader.at(
                &span,
                &tr!(
                    "{what} needs a number, not {kind}",
                    what,
                    kind = kind_text(kind)
                ),
            )),
        }
    }

    /// The boolean under `key`, with its span, when the file gives one.
    pub(super) fn take_boolean(
        &mut self,
        key: &str,
        what: &str,
    ) -> Result<Option<Spanned<bool>>, ProblemError> {
        let Some(value) = self.take(key) else {
            return Ok(None);
        };
        let span = value.span();
        match value.into_inner() {
            Value::Bool(b) => Ok(Some(Spanned::new(span, b))),
            _ => Err(self.reader.at(&span, &tr!("{what} is true or false", what))),
        }
    }
}

/// `steps` without the factors that do not move (a zero translation, a zero angle, a
/// scale of 1), as a product of several levels lists them.
fn drop_identities(steps: &mut Vec<Elementary>) {
    steps.retain(|e| !e.is_identity());
}

/// The most levels of groups, one inside another.
pub const MAX_NESTING: usize = 8;

/// The most groups a scene's groups and models may make once every instance is placed.
pub const MAX_GROUPS: usize = 256;

/// An entry of `[[objects]]` or `[[models]]` as read: an object, a group of entries, or an
/// instance of a model.
#[derive(Clone)]
#[allow(
    clippy::large_enum_variant,
    reason = "a tree read once from its file, its entries few"
)]
pub(super) enum Node {
    Leaf(Box<ReadObject>),
    Group {
        name: Option<String>,
        transform: Vec<Elementary>,
        slides_order: bool,
        inexact: Vec<(Option<Place>, NoExactForm)>,
        place: Place,
        children: Vec<Node>,
    },
    Instance {
        name: Option<String>,
        transform: Vec<Elementary>,
        slides_order: bool,
        inexact: Vec<(Option<Place>, NoExactForm)>,
        material: Option<(Material, Option<Place>)>,
        model: Spanned<String>,
        place: Place,
    },
}

/// The leaves and groups of a scene's objects, as they are expanded.
#[derive(Default)]
pub(super) struct Tree {
    pub(super) leaves: Vec<ReadObject>,
    pub(super) groups: Vec<Group>,
    pub(super) own_steps: Vec<usize>,
}

impl Reader<'_> {
    /// An entry of `[[objects]]` (or `[[models]]`, or a group's children) at nesting
    /// `depth` (1 at the top).
    /// Refuses two groups (or instances, which are groups of the model's objects) of one
    /// level with the same name: the correction names each level by its name, and two of
    /// them would read as one. Objects of one level may share a name (each is numbered).
    pub(super) fn distinct_group_names(
        &self,
        siblings: &[Spanned<RawObject>],
    ) -> Result<(), ProblemError> {
        let mut seen: Vec<(&str, Place)> = Vec::new();
        for raw in siblings {
            let object = raw.get_ref();
            let grouping = object.model.is_some()
                || object
                    .shape
                    .as_ref()
                    .is_some_and(|s| s.get_ref() == "group");
            let Some(name) = object.name.as_ref().filter(|_| grouping) else {
                continue;
            };
            if let Some((_, first)) = seen.iter().find(|(n, _)| *n == name.get_ref().as_str()) {
                return Err(self.at(
                    &name.span(),
                    &tr!(
                        "the group name \"{name}\" is given twice at this level (first on line {line}); give each group of a level its own name",
                        name = name.get_ref(),
                        line = first.line
                    ),
                ));
            }
            seen.push((name.get_ref(), self.place(&name.span())));
        }
        Ok(())
    }

    pub(super) fn node(&self, raw: Spanned<RawObject>, depth: usize) -> Result<Node, ProblemError> {
        let span = raw.span();
        if depth > MAX_NESTING {
            return Err(self.at(
                &span,
                &tr!(
                    "groups are nested more than {MAX_NESTING} levels deep here; flatten the scene",
                    MAX_NESTING
                ),
            ).as_limit());
        }
        let is_group = raw
            .get_ref()
            .shape
            .as_ref()
            .is_some_and(|s| s.get_ref() == "group");
        if let Some(model) = raw.get_ref().model.clone() {
            let mut object = raw.into_inner();
            if let Some(shape) = &object.shape {
                return Err(self.at(&shape.span(), &tr!("an instance places a model (`model = \"…\"`) and has no shape of its own; remove `shape`, or `model`")));
            }
            if let Some(children) = &object.children {
                return Err(self.at(&children.span(), &tr!("an instance places a model and has no children of its own; put them in the model")));
            }
            if let Some((key, _)) = object.params.first() {
                return Err(self.at(&key.span(), &tr!("unknown key `{key}` for an instance (name, model, material and the placement)", key = key.get_ref())));
            }
            let mut inexact = Vec::new();
            let (transform, slides_order) = self.placement(&object, &mut inexact)?;
            let material = match object.material.take() {
                Some(m) => Some((self.material(m.get_ref())?, Some(self.place(&m.span())))),
                None => None,
            };
            return Ok(Node::Instance {
                name: object.name.map(Spanned::into_inner),
                transform,
                slides_order,
                inexact,
                material,
                model,
                place: self.place(&span),
            });
        }
        if !is_group {
            if let Some(children) = &raw.get_ref().children {
                return Err(self.at(&children.span(), &tr!("only a group (`shape = \"group\"`) has children; make this object a group, or remove `children`")));
            }
            return Ok(Node::Leaf(Box::new(self.object(raw, true)?)));
        }
        let object = raw.into_inner();
        if let Some(m) = &object.material {
            return Err(self.at(&m.span(), &tr!("a group has no material (materials are not inherited); give each of its objects its own")));
        }
        if let Some((key, _)) = object.params.first() {
            return Err(self.at(
                &key.span(),
                &tr!(
                    "unknown key `{key}` for a group (name, children and the placement)",
                    key = key.get_ref()
                ),
            ));
        }
        let mut inexact = Vec::new();
        let (transform, slides_order) = self.placement(&object, &mut inexact)?;
        if let Some(children) = &object.children {
            self.distinct_group_names(children.get_ref())?;
        }
        let children = match object.children {
            Some(children) => children
                .into_inner()
                .into_iter()
                .map(|c| self.node(c, depth + 1))
                .collect::<Result<Vec<_>, _>>()?,
            None => Vec::new(),
        };
        Ok(Node::Group {
            name: object.name.map(Spanned::into_inner),
            transform,
            slides_order,
            inexact,
            place: self.place(&span),
            children,
        })
    }

    /// `node` expanded into `tree`: its leaves placed by their own transformations, then
    /// each enclosing group's (`frames`, indices into `tree.groups`, from the top down),
    /// an instance's model found by name (`visiting`: the models being placed, to refuse
    /// one that contains itself).
    pub(super) fn expand(
        &self,
        node: &Node,
        models: &[(String, Node)],
        tree: &mut Tree,
        frames: &mut Vec<usize>,
    ) -> Result<(), ProblemError> {
        self.expand_in(node, models, tree, frames, &mut Vec::new())
    }

    fn expand_in(
        &self,
        node: &Node,
        models: &[(String, Node)],
        tree: &mut Tree,
        frames: &mut Vec<usize>,
        visiting: &mut Vec<String>,
    ) -> Result<(), ProblemError> {
        // The limits are checked as the tree grows, before the work they bound: a model
        // placed ten times in each of eight levels stops at its 33rd object, not after 10⁸.
        let refuse = |place: Option<Place>, message: String| ProblemError {
            limit: false,
            file: self.file.to_owned(),
            place,
            message,
        };
        match node {
            Node::Leaf(read) => {
                if tree.leaves.len() >= MAX_OBJECTS {
                    return Err(refuse(
                        read.object.place,
                        tr!(
                            "the scene's groups and models place more than {MAX_OBJECTS} objects, and a scene holds at most {MAX_OBJECTS}, each worked in full; place fewer instances, or split the scene into several problems",
                            MAX_OBJECTS
                        ),
                    ).as_limit());
                }
                let mut read = (**read).clone();
                tree.own_steps.push(read.object.transform.len());
                for &g in frames.iter().rev() {
                    read.object
                        .transform
                        .extend(tree.groups[g].transform.iter().cloned());
                }
                if !frames.is_empty() {
                    read.object.slides_order = false;
                }
                tree.leaves.push(read);
            }
            Node::Group {
                name,
                transform,
                slides_order,
                inexact,
                place,
                children,
            } => {
                if frames.len() >= MAX_NESTING {
                    return Err(refuse(
                        Some(*place),
                        tr!(
                            "groups are nested more than {MAX_NESTING} levels deep here, counting the levels of the models placed; flatten the scene",
                            MAX_NESTING
                        ),
                    ).as_limit());
                }
                if tree.groups.len() >= MAX_GROUPS {
                    return Err(refuse(
                        Some(*place),
                        tr!(
                            "the scene's groups and models make more than {MAX_GROUPS} groups, the most raysteps works; place fewer instances, or split the scene",
                            MAX_GROUPS
                        ),
                    ).as_limit());
                }
                let index = tree.groups.len();
                let mut transform = transform.clone();
                drop_identities(&mut transform);
                tree.groups.push(Group {
                    name: name.clone(),
                    transform,
                    slides_order: *slides_order,
                    parents: frames.clone(),
                    leaves: tree.leaves.len()..tree.leaves.len(),
                    model: None,
                    place: Some(*place),
                });
                frames.push(index);
                let first = tree.leaves.len();
                for child in children {
                    self.expand_in(child, models, tree, frames, visiting)?;
                }
                frames.pop();
                for leaf in &mut tree.leaves[first..] {
                    leaf.object.inexact_angles.extend(inexact.iter().cloned());
                }
                tree.groups[index].leaves = first..tree.leaves.len();
            }
            Node::Instance {
                name,
                transform,
                slides_order,
                inexact,
                material,
                model,
                place,
            } => {
                let Some((_, found)) = models.iter().find(|(n, _)| n == model.get_ref()) else {
                    let names: Vec<&str> = models.iter().map(|(n, _)| n.as_str()).collect();
                    return Err(self.at(
                        &model.span(),
                        &if names.is_empty() {
                            tr!(
                                "no model named \"{model}\"; define it in [[models]]",
                                model = model.get_ref()
                            )
                        } else {
                            tr!(
                                "no model named \"{model}\"; the models are {names}",
                                model = model.get_ref(),
                                names = names.join(", ")
                            )
                        },
                    ));
                };
                if visiting.contains(model.get_ref()) {
                    return Err(self.at(
                        &model.span(),
                        &tr!("the model \"{model}\" contains itself (through its instances); a model cannot place itself", model = model.get_ref()),
                    ));
                }
                visiting.push(model.get_ref().clone());
                match found {
                    // A model of one object: the instance is that object, with its own name
                    // and material, placed by the model's placement then the instance's.
                    Node::Leaf(read) => {
                        let mut read = (**read).clone();
                        read.object.transform.extend(transform.iter().cloned());
                        read.object.slides_order = false;
                        read.object.inexact_angles.extend(inexact.iter().cloned());
                        if name.is_some() {
                            read.object.name = name.clone();
                        }
                        if let Some((m, at)) = material {
                            read.object.material = m.clone();
                            read.material_place = *at;
                        }
                        read.object.place = Some(*place);
                        self.expand_in(
                            &Node::Leaf(Box::new(read)),
                            models,
                            tree,
                            frames,
                            visiting,
                        )?;
                    }
                    // A model of several: one group, the instance (named after it, else
                    // after the model), holding the model's objects and placed by the
                    // model's own placement then the instance's, so that each instance
                    // is one level of the correction, not a level and a model inside it.
                    Node::Group {
                        name: model_name,
                        transform: model_transform,
                        slides_order: model_slides_order,
                        inexact: model_inexact,
                        children,
                        ..
                    } => {
                        let mut own = model_transform.clone();
                        drop_identities(&mut own);
                        let (steps, slides) = if own.is_empty() {
                            (transform.clone(), *slides_order)
                        } else if transform.iter().all(Elementary::is_identity) {
                            (own, *model_slides_order)
                        } else {
                            (
                                own.into_iter().chain(transform.iter().cloned()).collect(),
                                false,
                            )
                        };
                        let wrapper = Node::Group {
                            name: name.clone().or_else(|| model_name.clone()),
                            transform: steps,
                            slides_order: slides,
                            inexact: model_inexact.iter().chain(inexact).cloned().collect(),
                            place: *place,
                            children: children.clone(),
                        };
                        let index = tree.groups.len();
                        self.expand_in(&wrapper, models, tree, frames, visiting)?;
                        tree.groups[index].model = Some(model.get_ref().clone());
                    }
                    // A model placing another model: a group named after the instance,
                    // holding it.
                    other => {
                        let wrapper = Node::Group {
                            name: name.clone(),
                            transform: transform.clone(),
                            slides_order: *slides_order,
                            inexact: inexact.clone(),
                            place: *place,
                            children: vec![other.clone()],
                        };
                        let index = tree.groups.len();
                        self.expand_in(&wrapper, models, tree, frames, visiting)?;
                        tree.groups[index].model = Some(model.get_ref().clone());
                    }
                }
                visiting.pop();
            }
        }
        Ok(())
    }
}

impl From<ProblemError> for ParamError {
    fn from(e: ProblemError) -> ParamError {
        ParamError {
            file: Some(e.file),
            at: e.place.map(|p| (p.line, p.column)),
            message: e.message,
        }
    }
}

impl ShapeParams for Params<'_> {
    fn vector(&mut self, key: &str, what: &str) -> Result<Option<Point>, ParamError> {
        Ok(self.take_vector(key, what)?)
    }

    fn points(
        &mut self,
        key: &str,
        count: usize,
        what: &str,
    ) -> Result<Option<Spanned<Vec<Point>>>, ParamError> {
        Ok(self.take_points(key, count, what)?)
    }

    fn number(&mut self, key: &str, what: &str) -> Result<Option<Spanned<Exact>>, ParamError> {
        Ok(self.take_number(key, what)?)
    }

    fn boolean(&mut self, key: &str, what: &str) -> Result<Option<Spanned<bool>>, ParamError> {
        Ok(self.take_boolean(key, what)?)
    }

    fn mesh(&mut self, what: &str) -> Result<Option<Spanned<MeshInput>>, ParamError> {
        Ok(self.take_mesh(what)?)
    }

    fn missing(&self, message: &str) -> ParamError {
        self.reader.at(&self.shape, message).into()
    }

    fn error_at(&self, span: &Range<usize>, message: &str) -> ParamError {
        self.reader.at(span, message).into()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The reader's places (a line index, and columns counted on from the last place) are
    /// `Place::of`'s, counted from the start of the text, asked in any order.
    #[test]
    fn places_are_counted_as_from_the_start() {
        let text =
            "é = 1\n[object]\nshape = \"sphère\" # ∑ x\n\n[[a]]\nk = [{ é = 1 }, { è = 2 }]\n";
        let reader = Reader::new(text, "p.toml");
        let offsets: Vec<usize> = (0..=text.len())
            .filter(|&i| text.is_char_boundary(i))
            .collect();
        let mut rng = crate::rng::SplitMix64::new(7);
        let order = offsets
            .iter()
            .chain(offsets.iter().rev())
            .copied()
            .chain((0..400).map(|_| offsets[rng.below(offsets.len() as u64) as usize]));
        for offset in order {
            assert_eq!(
                reader.place(&(offset..offset)),
                Place::of(text, offset),
                "{offset}"
            );
        }
    }
}
