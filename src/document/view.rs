//! The display-ready form of a solution: what the JSON output and the document templates
//! receive, never the solver's own types.
//!
//! A number is shown as {value, exact, latex}: its nearest f64, its exact plain text
//! (SymPy-readable; null outside exact mode) and its LaTeX. The JSON keys are a contract
//! with test suites: `precision`, `object_to_world`, `world_to_object`, `ray_object`,
//! the shape's work under its key (`quadratic` for the sphere, `plane` for the plane),
//! `hits`, `first_hit`.

use serde::Serialize;

use crate::document::escape::TextEscaper;
use crate::exact::{Decimal, Exact};
use crate::geometry::linalg::{Mat4, Vec3};
use crate::geometry::scalar::Scalar;
use crate::geometry::shape::{Named, Work};
use crate::geometry::transform::Elementary;
use crate::problem::{Lang, Problem, Text};
use crate::solve::SlidesAgreement;
use crate::solve::{Hit, Solution};

/// One number in every form a reader needs.
#[derive(Clone, Debug, PartialEq, Serialize, schemars::JsonSchema)]
pub struct NumberView {
    /// The nearest f64 (in a float mode, the value computed).
    pub value: f64,
    /// Plain exact text, as `Exact::parse` and SymPy read it (`3 - 2*sqrt(10)/5`); null
    /// in a float mode.
    pub exact: Option<String>,
    /// The number as LaTeX: the exact form, or the float's shortest decimal.
    pub latex: String,
}

impl NumberView {
    /// The number `x` of any precision in its three forms.
    pub fn of<S: Scalar>(x: &S) -> NumberView {
        let value = x.to_f64();
        match x.as_exact() {
            Some(e) => NumberView {
                value,
                exact: Some(e.to_plain()),
                latex: e.to_latex(),
            },
            // Rust's shortest round-trip form of the float, never "-0".
            None => NumberView {
                value,
                exact: None,
                latex: format!("{}", if value == 0.0 { 0.0 } else { value }),
            },
        }
    }
}

pub(crate) fn vec_view<S: Scalar>(v: &Vec3<S>) -> [NumberView; 3] {
    v.to_array().map(|c| NumberView::of(&c))
}

pub(crate) fn mat_view<S: Scalar>(m: &Mat4<S>) -> [[NumberView; 4]; 4] {
    std::array::from_fn(|i| std::array::from_fn(|j| NumberView::of(&m.rows[i][j])))
}

/// A ray: its origin (a point) and its direction (not normalised).
#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct RayView {
    /// x, y, z of the origin.
    pub origin: [NumberView; 3],
    /// x, y, z of the direction.
    pub direction: [NumberView; 3],
}

/// One intersection of the ray with the object.
#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct HitView {
    /// The ray's parameter, the same in world and object space.
    pub t: NumberView,
    /// r₀ + v·t in object space.
    pub point_object: [NumberView; 3],
    /// r₀ + v·t in world space.
    pub point_world: [NumberView; 3],
    /// The shape's own unit normal at the point (outward for a closed shape).
    pub normal_object: [NumberView; 3],
    /// (M(world→object))ᵀ·n normalised: the world normal.
    pub normal_world: [NumberView; 3],
    /// The slides' M(object→world)·n, normalised.
    pub normal_slides: [NumberView; 3],
    /// The face hit, for a shape that has faces.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub face: Option<&'static str>,
    /// [u, v], for a triangle.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub barycentric: Option<[NumberView; 2]>,
    /// The triangle hit (from 0), for a mesh.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub triangle: Option<u32>,
    /// `true` at a point with no normal (a cone's apex): the normals are then the book's
    /// zero vector, no direction. Left out where there is one.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub no_normal: bool,
}

/// One entry of a shape's work in the JSON output: a quantity, or a group of numbers
/// (null where the shape has none, as for an axis the ray is parallel to).
#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
#[serde(untagged)]
pub enum WorkEntry {
    Number(NumberView),
    Group(Option<Vec<NumberView>>),
}

/// The schema of the keys a shape adds beside the common ones: which keys depends on the
/// shape (its work under its own key, `quadratic`, `plane`, `slabs`, `mesh`, … and its
/// details, a mesh's `triangles`, `bounding_box`, `tested`), so they are any further keys.
#[derive(schemars::JsonSchema)]
#[allow(dead_code)] // only its schema is used
struct ShapeKeys(std::collections::BTreeMap<String, serde_json::Value>);

/// The JSON output of `solve`.
#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct SolutionJson {
    /// The precision the numbers were computed in: `exact`, `f64`, `f32` or `interval`.
    pub precision: &'static str,
    /// M(object→world) = Tr·Rz·Ry·Rx·Sc, row by row.
    pub object_to_world: [[NumberView; 4]; 4],
    /// Its inverse, M(world→object), row by row.
    pub world_to_object: [[NumberView; 4]; 4],
    /// The ray carried into object space by M(world→object), its direction not normalised.
    pub ray_object: RayView,
    /// The shape's work under its key: `"quadratic": {"a": …, "b": …, "c": …,
    /// "discriminant": …}` for the sphere; its groups beside the quantities (the cube's
    /// `"slabs": {"t_min": …, "t_max": …, "x": [t_enter, t_exit] | null, …}`).
    #[serde(flatten)]
    #[schemars(with = "ShapeKeys")]
    pub work: Named<Option<Named<WorkEntry>>>,
    /// The shape's keys beside its work (a mesh's `triangles`, `bounding_box`, …).
    #[serde(flatten)]
    #[schemars(with = "ShapeKeys")]
    pub details: Named<serde_json::Value>,
    pub hits: Vec<HitView>,
    /// Whether the ray meets the object at t > 0: the answers file's and check's `hit`.
    pub hit: bool,
    /// The index in `hits` of the smallest t > 0.
    pub first_hit: Option<usize>,
    /// What the document warns its reader of ([`crate::document::warnings`]).
    pub warnings: Vec<crate::document::warnings::Warning>,
}

/// Numbers written as the JSON writes them ([`NumberView`]), for a shape's own keys.
struct JsonNumbers;

impl crate::geometry::shape::ShowNumbers for JsonNumbers {
    fn number<S: Scalar>(&self, x: &S) -> serde_json::Value {
        serde_json::to_value(NumberView::of(x)).unwrap_or_default()
    }

    fn vector<S: Scalar>(&self, v: &Vec3<S>) -> serde_json::Value {
        serde_json::to_value(vec_view(v)).unwrap_or_default()
    }

    fn tex<S: Scalar>(&self, x: &S) -> String {
        NumberView::of(x).latex
    }

    /// JSON is escaped by its writer: the text as read.
    fn text(&self, raw: &str) -> serde_json::Value {
        serde_json::Value::String(raw.to_owned())
    }
}

fn hit_view<S: Scalar>(h: &Hit<S>, triangle: Option<u32>) -> HitView {
    HitView {
        t: NumberView::of(&h.t),
        point_object: vec_view(&h.point_object),
        point_world: vec_view(&h.point_world),
        normal_object: vec_view(&h.normal_object),
        normal_world: vec_view(&h.normal_world),
        normal_slides: vec_view(&h.normal_slides),
        face: h.face_name,
        barycentric: h
            .barycentric
            .as_ref()
            .map(|[u, v]| [NumberView::of(u), NumberView::of(v)]),
        triangle,
        no_normal: !h.has_normal(),
    }
}

impl SolutionJson {
    pub fn of<S: Scalar>(s: &Solution<S>) -> SolutionJson {
        let mut work: Vec<(&'static str, WorkEntry)> = s
            .work
            .quantities()
            .into_iter()
            .map(|(k, x)| (k, WorkEntry::Number(NumberView::of(x))))
            .collect();
        work.extend(s.work.groups().into_iter().map(|(k, group)| {
            let numbers = group.map(|xs| xs.into_iter().map(NumberView::of).collect());
            (k, WorkEntry::Group(numbers))
        }));
        let work = s.work.quantities_apply().then_some(Named(work));
        SolutionJson {
            precision: S::NAME,
            object_to_world: mat_view(&s.object_to_world),
            world_to_object: mat_view(&s.world_to_object),
            ray_object: RayView {
                origin: vec_view(&s.ray_object.origin),
                direction: vec_view(&s.ray_object.direction),
            },
            work: Named(vec![(s.shape.work_key(), work)]),
            details: Named(s.work.details(&JsonNumbers)),
            hits: s
                .hits
                .iter()
                .map(|h| hit_view(h, s.shape.element(h.face)))
                .collect(),
            hit: s.first_hit.is_some(),
            first_hit: s.first_hit,
            warnings: Vec::new(),
        }
    }
}

// ------------------------------------------------------------------ the document view

/// How numbers are written in a document.
#[derive(Clone, Copy, Debug)]
pub struct DisplayPolicy {
    /// Significant digits of decimals.
    pub digits: usize,
    /// An exact form longer than this (in plain-text characters) is shown as a decimal.
    pub max_exact_len: usize,
    /// The decimal mark: ',' in French, '.' in English.
    pub decimal_comma: bool,
}

/// A shape writes its steps' numbers through the display policy and its file's text
/// through the format's escaper, knowing no document.
struct ShapeShow<'a> {
    policy: &'a DisplayPolicy,
    text: fn(&str) -> String,
}

impl crate::geometry::shape::ShowNumbers for ShapeShow<'_> {
    fn number<S: Scalar>(&self, x: &S) -> serde_json::Value {
        serde_json::to_value(self.policy.shown(x)).expect("a number's view serialises")
    }

    fn vector<S: Scalar>(&self, v: &Vec3<S>) -> serde_json::Value {
        serde_json::to_value(DisplayPolicy::vector(self.policy, v))
            .expect("a vector's view serialises")
    }

    fn tex<S: Scalar>(&self, x: &S) -> String {
        self.policy.shown(x).tex
    }

    fn text(&self, raw: &str) -> serde_json::Value {
        serde_json::Value::String((self.text)(raw))
    }
}

impl DisplayPolicy {
    /// The policy of a language's documents (its decimal mark).
    pub fn for_lang(lang: Lang) -> DisplayPolicy {
        DisplayPolicy {
            digits: 4,
            max_exact_len: 48,
            decimal_comma: lang == Lang::Fr,
        }
    }

    /// Between the coordinates of a tuple: a semicolon where the decimal mark is a comma.
    pub fn separator(&self) -> &'static str {
        if self.decimal_comma {
            " ;\\; "
        } else {
            ",\\; "
        }
    }

    /// A decimal as LaTeX, to `digits` significant figures: `0{,}05270` in French (the
    /// trailing zeros kept, they are significant), `1{,}25` when the decimal is the value
    /// itself (`exact`: no zeros to pad), positional from 10⁻⁴ to 10⁶ and
    /// `3{,}162 \cdot 10^{-8}` beyond, `10^{20}` for an exact power of ten.
    fn decimal_tex(&self, d: &Decimal, exact: bool) -> String {
        let digits = if exact {
            let trimmed = d.digits.trim_end_matches('0');
            if trimmed.is_empty() { "0" } else { trimmed }
        } else {
            d.digits.as_str()
        };
        let sign = if d.negative { "-" } else { "" };
        let mark = if self.decimal_comma { "{,}" } else { "." };
        if digits == "0" {
            return "0".to_owned();
        }
        let e = d.exponent;
        if (-4..6).contains(&e) {
            let (int, frac) = if e < 0 {
                (
                    "0".to_owned(),
                    format!("{}{digits}", "0".repeat((-e - 1) as usize)),
                )
            } else {
                let e = e as usize;
                if digits.len() > e + 1 {
                    (digits[..=e].to_owned(), digits[e + 1..].to_owned())
                } else {
                    (
                        format!("{digits}{}", "0".repeat(e + 1 - digits.len())),
                        String::new(),
                    )
                }
            };
            return if frac.is_empty() {
                format!("{sign}{int}")
            } else {
                format!("{sign}{int}{mark}{frac}")
            };
        }
        let (first, rest) = digits.split_at(1);
        match (exact, rest.is_empty(), first) {
            (true, true, "1") => format!("{sign}10^{{{e}}}"),
            (_, true, _) => format!("{sign}{first} \\cdot 10^{{{e}}}"),
            _ => format!("{sign}{first}{mark}{rest} \\cdot 10^{{{e}}}"),
        }
    }

    /// An approximation's decimal alone, to `digits` significant figures, as LaTeX.
    pub(crate) fn decimal_of(&self, x: &Exact, digits: usize) -> String {
        self.decimal_tex(&x.to_decimal(digits), false)
    }

    /// One number for the text: exact when short enough, with its decimal beside it.
    pub fn shown<S: Scalar>(&self, x: &S) -> Shown {
        match x.as_exact() {
            Some(e) => {
                let decimal = e.to_decimal(self.digits);
                // A rational that the decimal writes exactly: "=", and no zeros padded.
                let decimal_is_exact = e.is_rational()
                    && Exact::parse(&decimal.format(true, '.')).is_ok_and(|d| d == *e);
                let decimal_tex = self.decimal_tex(&decimal, decimal_is_exact);
                // For a decimal that is the value, 10^exponent ≤ |x| < 10^(exponent + 1)
                // exactly: outside 10⁻⁴ ≤ |x| < 10⁶ it is written in scientific form.
                let scientific = !e.is_zero() && !(-4..6).contains(&decimal.exponent);
                if decimal_is_exact && scientific {
                    // 10^{20}, not 100000000000000000000: the decimal is the exact form.
                    return Shown::exact(decimal_tex.clone(), decimal_tex, false);
                }
                if e.to_plain().chars().count() > self.max_exact_len {
                    return Shown::decimal(decimal_tex);
                }
                Shown::exact(
                    compress_powers_of_ten(&e.to_latex()),
                    decimal_tex,
                    !decimal_is_exact,
                )
            }
            None => {
                let v = x.to_f64();
                if !v.is_finite() {
                    return Shown::decimal(format!("{v}"));
                }
                let parsed = Exact::parse(&format!("{v:e}")).unwrap_or_default();
                let decimal = parsed.to_decimal(self.digits);
                let short = Exact::parse(&decimal.format(true, '.')).is_ok_and(|d| d == parsed);
                let tex = self.decimal_tex(&decimal, short);
                // A float whose binary value is the decimal written (10, 0,5, −4: data given
                // in the file, most often) is that decimal: "=", not "≈". One whose value
                // the decimal only rounds (0,1 is not a binary number) keeps "≈".
                if short && Exact::from_f64(v).is_some_and(|b| b == parsed) {
                    Shown::exact(tex.clone(), tex, false)
                } else {
                    Shown::decimal(tex)
                }
            }
        }
    }

    /// A vector in the slides' notation, `3\\vec i + 4\\vec j` (zero components left
    /// out, a coefficient ±1 written as a sign, a sum in parentheses), `\\vec 0` for zero.
    pub fn ijk<S: Scalar>(&self, v: &Vec3<S>) -> String {
        let mut out = String::new();
        for (c, unit) in v.to_array().iter().zip(["\\vec i", "\\vec j", "\\vec k"]) {
            if c.is_zero() {
                continue;
            }
            let tex = self.shown(c).tex;
            let (negative, magnitude) = match tex.strip_prefix('-') {
                Some(rest) if !rest.contains(['+', '-']) => (true, rest.trim().to_owned()),
                _ => (false, tex.clone()),
            };
            let compound = magnitude.contains(['+', '-']) && !magnitude.starts_with("\\left(");
            let coefficient = match magnitude.as_str() {
                "1" => String::new(),
                _ if compound => format!("\\left({magnitude}\\right)"),
                _ => magnitude,
            };
            let sign = match (negative, out.is_empty()) {
                (true, true) => "-",
                (true, false) => " - ",
                (false, true) => "",
                (false, false) => " + ",
            };
            out.push_str(&format!("{sign}{coefficient}{unit}"));
        }
        if out.is_empty() {
            "\\vec 0".to_owned()
        } else {
            out
        }
    }

    /// A point (w = 1) or a vector (w = 0) as a 4D homogeneous column, written as a row:
    /// `\\left(3 ;\\; 4 ;\\; 0 ;\\; 1\\right)`.
    pub fn homogeneous<S: Scalar>(&self, v: &Vec3<S>, w: i64) -> String {
        let mut items: Vec<String> = v.to_array().iter().map(|c| self.shown(c).tex).collect();
        items.push(w.to_string());
        format!("\\left({}\\right)", items.join(self.separator()))
    }

    /// A vector for the text, as [`DisplayPolicy::shown`] does a number.
    pub fn vector<S: Scalar>(&self, v: &Vec3<S>) -> VectorShown {
        let parts: Vec<Shown> = v.to_array().iter().map(|c| self.shown(c)).collect();
        let tuple = |items: Vec<&str>| format!("\\left({}\\right)", items.join(self.separator()));
        let decimals = tuple(parts.iter().map(|p| p.decimal.as_str()).collect());
        if parts.iter().all(|p| p.exact) {
            let items: Vec<&str> = parts.iter().map(|p| p.tex.as_str()).collect();
            // A tuple too long for a line with its decimals is written as a column.
            let length: usize = v
                .to_array()
                .iter()
                .filter_map(|c| c.as_exact().map(|e| e.to_plain().chars().count()))
                .sum();
            let tex = if length > LONG_TUPLE {
                format!(
                    "\\begin{{pmatrix}} {} \\end{{pmatrix}}",
                    items.join(" \\\\ ")
                )
            } else {
                tuple(items)
            };
            let approx = parts.iter().any(|p| p.approx.is_some()).then_some(decimals);
            VectorShown {
                eq: relation(&tex, true, approx.as_deref()),
                tex,
                approx,
                exact: true,
            }
        } else {
            VectorShown {
                eq: relation(&decimals, false, None),
                tex: decimals,
                approx: None,
                exact: false,
            }
        }
    }

    /// An enclosure [lo, hi] of a value, its ends rounded outwards, in LaTeX.
    pub fn enclosure_bounds(&self, t: (f64, f64)) -> String {
        crate::document::precision::enclosure_bounds_tex(
            t,
            self.digits,
            self.decimal_comma,
            self.separator(),
        )
    }

    /// A matrix after its name: `= (exact entries)`, or `\\approx (decimals)` when the
    /// exact entries are too wide for a line.
    pub fn matrix_eq<S: Scalar>(&self, m: &Mat4<S>) -> String {
        let shown: Vec<Vec<Shown>> = m
            .rows
            .iter()
            .map(|r| r.iter().map(|c| self.shown(c)).collect())
            .collect();
        let width: usize = (0..4)
            .map(|j| {
                shown
                    .iter()
                    .map(|r| tex_width(&r[j].tex))
                    .max()
                    .unwrap_or(0)
                    + 2
            })
            .sum();
        let exact = shown.iter().flatten().all(|c| c.exact);
        let pick = |decimals: bool| {
            pmatrix(shown.iter().map(|r| {
                r.iter()
                    .map(|c| {
                        if decimals {
                            c.decimal.clone()
                        } else {
                            c.tex.clone()
                        }
                    })
                    .collect()
            }))
        };
        match (exact, width <= WIDE_MATRIX) {
            (true, true) => format!("= {}", pick(false)),
            (false, true) => format!("\\approx {}", pick(false)),
            (_, false) => format!("\\approx {}", pick(true)),
        }
    }

    /// The relation a matrix's entries are written after: `=` when each is exact, `\approx`
    /// when one is rounded (`=` joins only equal values).
    pub fn matrix_relation<S: Scalar>(&self, m: &Mat4<S>) -> &'static str {
        if m.rows.iter().flatten().all(|c| self.shown(c).exact) {
            "="
        } else {
            "\\approx"
        }
    }

    /// A matrix in LaTeX, its numbers as the policy shows them.
    pub fn matrix<S: Scalar>(&self, m: &Mat4<S>) -> String {
        pmatrix(
            m.rows
                .iter()
                .map(|r| r.iter().map(|c| self.shown(c).tex).collect()),
        )
    }
}

/// A LaTeX `pmatrix` of rows of entries.
fn pmatrix(rows: impl Iterator<Item = Vec<String>>) -> String {
    let rows: Vec<String> = rows.map(|r| r.join(" & ")).collect();
    format!(
        "\\begin{{pmatrix}} {} \\end{{pmatrix}}",
        rows.join(" \\\\ ")
    )
}

/// The printed width, in characters, past which a matrix is shown by its decimals.
const WIDE_MATRIX: usize = 44;

/// The length of an exact tuple's coordinates, in plain-text characters, past which it is
/// written as a column: about what a line holds beside its name and its decimals.
const LONG_TUPLE: usize = 44;

/// About how many characters wide a LaTeX formula prints: a fraction as wide as its
/// wider part, commands and braces not counted.
fn tex_width(tex: &str) -> usize {
    fn group(s: &str) -> (&str, &str) {
        // `{…}rest` → (inside, rest), braces balanced.
        let mut depth = 0;
        for (i, c) in s.char_indices() {
            match c {
                '{' => depth += 1,
                '}' => {
                    depth -= 1;
                    if depth == 0 {
                        return (&s[1..i], &s[i + 1..]);
                    }
                }
                _ => {}
            }
        }
        (s, "")
    }
    let mut width = 0;
    let mut rest = tex;
    while let Some(c) = rest.chars().next() {
        if let Some(after) = rest.strip_prefix("\\frac") {
            let (num, after) = group(after);
            let (den, after) = group(after);
            width += tex_width(num).max(tex_width(den));
            rest = after;
        } else if c == '\\' {
            let name_len = rest[1..]
                .find(|ch: char| !ch.is_ascii_alphabetic())
                .map_or(rest.len() - 1, |n| n.max(1));
            let name = &rest[1..1 + name_len];
            width += usize::from(matches!(name, "cdot" | "sqrt" | "pi" | "theta" | "," | ";"));
            rest = &rest[1 + name_len..];
        } else {
            width += usize::from(!matches!(c, '{' | '}' | ' ' | '^' | '_'));
            rest = &rest[c.len_utf8()..];
        }
    }
    width
}

/// Long runs of digits that are a few digits times a power of ten, written as such:
/// `1000000000000000000000` → `10^{21}`, `30000000` → `3 \cdot 10^{7}`.
fn compress_powers_of_ten(tex: &str) -> String {
    let mut out = String::with_capacity(tex.len());
    let bytes = tex.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i].is_ascii_digit() && (i == 0 || !bytes[i - 1].is_ascii_digit()) {
            let end = (i..bytes.len())
                .find(|&j| !bytes[j].is_ascii_digit())
                .unwrap_or(bytes.len());
            let run = &tex[i..end];
            let significant = run.trim_end_matches('0');
            let zeros = run.len() - significant.len();
            let exponent_follows = tex[end..].starts_with('^');
            if zeros >= 6 && significant.len() <= 3 && !significant.is_empty() && !exponent_follows
            {
                if significant == "1" {
                    out.push_str(&format!("10^{{{zeros}}}"));
                } else {
                    out.push_str(&format!("{significant} \\cdot 10^{{{zeros}}}"));
                }
            } else {
                out.push_str(run);
            }
            i = end;
        } else {
            let c = tex[i..].chars().next().unwrap_or(' ');
            out.push(c);
            i += c.len_utf8();
        }
    }
    out
}

/// A number ready for a template: `tex` is its LaTeX (the exact form when short enough,
/// else the decimal), `decimal` its rounded decimal, `approx` the decimal when `tex` is an
/// exact form the decimal does not write exactly; `eq` is what follows the name of the
/// quantity: `= 3 - \frac{2\sqrt{10}}{5} \approx 1{,}735`, or `\approx 2{,}261`.
#[derive(Clone, Debug, Serialize)]
pub struct Shown {
    pub tex: String,
    pub decimal: String,
    pub approx: Option<String>,
    pub exact: bool,
    pub eq: String,
}

/// "= exact ≈ decimal", "= exact" or "≈ decimal".
fn relation(tex: &str, exact: bool, approx: Option<&str>) -> String {
    match (exact, approx) {
        (true, Some(a)) => format!("= {tex} \\approx {a}"),
        (true, None) => format!("= {tex}"),
        (false, _) => format!("\\approx {tex}"),
    }
}

impl Shown {
    /// An exact form; `approx` when its decimal is rounded. A decimal that is the value
    /// itself and reads differently (5/4 and 1,25) follows with "=".
    fn exact(tex: String, decimal: String, approx: bool) -> Shown {
        let eq = match (approx, tex == decimal) {
            (false, false) => format!("= {tex} = {decimal}"),
            (false, true) => relation(&tex, true, None),
            (true, _) => relation(&tex, true, Some(&decimal)),
        };
        let approx = approx.then_some(decimal.clone());
        Shown {
            eq,
            tex,
            decimal,
            approx,
            exact: true,
        }
    }

    fn decimal(decimal: String) -> Shown {
        Shown {
            eq: relation(&decimal, false, None),
            tex: decimal.clone(),
            decimal,
            approx: None,
            exact: false,
        }
    }
}

/// A vector as a LaTeX tuple: exact when every coordinate is, with its decimals; else the
/// decimals alone. `eq` as for [`Shown`].
#[derive(Clone, Debug, Serialize)]
pub struct VectorShown {
    pub tex: String,
    pub approx: Option<String>,
    pub exact: bool,
    pub eq: String,
}

/// One elementary transformation as the correction shows it.
#[derive(Clone, Debug, Serialize)]
pub struct StepShown {
    /// `translation`, `scale`, `rotation_x`, … (a key of the language catalogue).
    pub kind: &'static str,
    /// `Tr`, `Sc`, `R_x`, …
    pub symbol: &'static str,
    /// The parameters, `(3, 2, 1)` or `(45^\circ)`.
    pub params: String,
    /// The factor as the slides state it: `\mathrm{Sc} = (3 ;\; 2 ;\; 1)`,
    /// `\theta_z = 45^\circ`.
    pub given: String,
    pub identity: bool,
    pub matrix: String,
    pub inverse: String,
    /// `=`, or `\approx` when an entry of the matrix (of its inverse) is rounded.
    pub relation: &'static str,
    pub inverse_relation: &'static str,
}

#[derive(Clone, Debug, Serialize)]
pub struct HitShown {
    pub t: Shown,
    pub point_object: VectorShown,
    pub point_world: VectorShown,
    pub point_world_from_object: VectorShown,
    pub normal_object: VectorShown,
    pub normal_world_raw: VectorShown,
    pub normal_world: VectorShown,
    pub normal_slides: VectorShown,
    /// The slides' step 3a: M(object→world)·n with n as a point, and minus the image of
    /// the object origin.
    pub normal_slides_image: VectorShown,
    pub normal_slides_raw: VectorShown,
    /// How the slides' M(object→world)·n compares with the inverse transpose's normal:
    /// `preserved` (the transformation preserves angles, so they always agree), or, when
    /// it does not but they agree here (n_o an eigenvector of LᵀL, a scale axis; see
    /// [`SlidesAgreement`]): `agree_everywhere` (on every part of the surface),
    /// `agree_single` (all over a surface of one part), `agree_flat` (all over this face,
    /// not on some face of another orientation), `agree_part` (the same for a curved
    /// part), `agree_curved` (here only: not where the normal turns away); else `differ`.
    pub slides: &'static str,
    /// cos of the angle between the two normals, and the angle in degrees.
    pub slides_cos: Shown,
    pub slides_angle: String,
    /// The ray meets the surface from the side opposite the shape's normal:
    /// n_o · v_o > 0 (the back of a plane, a sphere from the inside).
    pub back_face: bool,
    /// The surface has a normal at the point (not at a cone's apex, where the book's
    /// normal is the zero vector, nor where a mesh's interpolated normal vanishes).
    pub has_normal: bool,
    /// On a triangle of a mesh: its number from 1, and its barycentric coordinates as
    /// LaTeX `\left(u ; v\right)` (empty otherwise), for the sentence saying where a
    /// smooth mesh's interpolated normal is zero.
    pub triangle_number: String,
    pub barycentric: String,
}

/// The shape's part of the text, rendered from its partial `shape/<name>.<fmt>`.
#[derive(Clone, Debug, Default, Serialize)]
pub struct ShapeText {
    /// The exercise's generated statement: the shape and its parameters.
    pub statement: String,
    /// Step 2: the intersection test.
    pub intersection: String,
}

/// A partial product of M(object→world), and the matching one of M(world→object).
#[derive(Clone, Debug, Serialize)]
pub struct PartialShown {
    /// `R_z \cdot \mathrm{Sc}`, and `\mathrm{Sc}^{-1} \cdot R_z^{-1}`.
    pub forward_symbols: String,
    pub inverse_symbols: String,
    pub forward: String,
    pub inverse: String,
    /// The matrices after their names, `= …` or `\approx …` (see `object_to_world_eq`).
    pub forward_eq: String,
    pub inverse_eq: String,
}

/// The figure as documents embed it: a file beside the document, or a data URI.
#[derive(Clone, Debug, Serialize)]
pub struct FigureView {
    pub file: String,
    pub data_uri: Option<String>,
}

/// What heads every document, of one object or of a scene: its language, title,
/// statement, figure and the notes on its precision.
#[derive(Clone, Debug, Serialize)]
pub struct HeadView {
    pub lang: &'static str,
    /// The problem's title and statement, escaped for the output format.
    pub title: Option<String>,
    /// The title as the file gives it, for a page's `<title>` (never shown to a template).
    #[serde(skip)]
    pub plain_title: Option<String>,
    pub statement: Option<String>,
    /// The figure beside the correction, when there is one.
    pub figure: Option<FigureView>,
    pub precision: &'static str,
    /// When exact mode was not possible: the angle (in degrees, as LaTeX or escaped for
    /// the format) that has no exact cosine and sine; the catalogue's `precision_note`
    /// says why.
    pub precision_note: Option<String>,
    /// That angle has a cosine in square roots, only not one raysteps builds
    /// (`precision_note_constructible`); else it has none.
    pub angle_constructible: bool,
    /// When exact mode ran past its limits under `--precision auto`: what ran out; the
    /// catalogue's `precision_note_limits` says the document is in f64 for it.
    pub exact_limits: Option<String>,
    /// In a float mode: hit or miss (or tangency) lies within the computation's own
    /// rounding error, so the answer may be wrong.
    pub decision_uncertain: bool,
    /// The file gives a material but no light: the catalogue's `unlit_material` says it
    /// is not used.
    pub unlit_material: bool,
    /// With a fallback note: the interval twin's enclosure of the kept t, in LaTeX
    /// (`\left[2.749 ;\; 2.751\right]`), which bounds what the f64 values are worth.
    pub t_bound: Option<String>,
}

impl HeadView {
    /// The head of a document in `lang` computed in `precision`; `note` is the angle as
    /// the file writes it that sent the document to f64.
    pub fn of(
        title: Option<&Text>,
        statement: Option<&Text>,
        lang: Lang,
        precision: &'static str,
        note: Option<crate::document::precision::Fallback>,
        escape: &TextEscaper,
    ) -> HeadView {
        use crate::document::precision::Fallback;
        let (angle, limits) = match note {
            Some(Fallback::Angle(a, constructible)) => (Some((a, constructible)), None),
            // What ran out, in the document's language.
            Some(Fallback::ExactLimits(what)) => (
                None,
                Some((escape.title)(&crate::lang::in_lang(lang, true, || {
                    crate::exact::too_large_text(&what)
                }))),
            ),
            None => (None, None),
        };
        HeadView {
            lang: lang.code(),
            title: title.map(|t| (escape.title)(t.in_lang_or_any(lang))),
            plain_title: title.map(|t| t.in_lang_or_any(lang).to_owned()),
            statement: statement
                .and_then(|t| t.in_lang(lang))
                .map(escape.statement),
            figure: None,
            precision,
            exact_limits: limits,
            angle_constructible: angle.as_ref().is_some_and(|(_, c)| *c),
            precision_note: angle.map(|(degrees, _)| match Exact::parse(&degrees) {
                Ok(angle) => format!("${}$", angle_tex(&angle, lang == Lang::Fr)),
                Err(_) => format!("{}°", (escape.title)(&degrees)),
            }),
            decision_uncertain: false,
            unlit_material: false,
            t_bound: None,
        }
    }
}

/// Everything a document template receives (besides the language strings `t`).
#[derive(Clone, Debug, Serialize)]
pub struct DocumentView {
    #[serde(flatten)]
    pub head: HeadView,
    /// The shape's name: its template partial is `shape/<name>.<fmt>`.
    pub shape: &'static str,
    /// The shape bounds a solid ([`crate::geometry::shape::Shape::encloses`]): a hit on its
    /// back face is the ray leaving it (`back_face_<shape>`); on a surface with no inside,
    /// the ray meets its back side from outside (`back_side_<shape>`).
    pub encloses: bool,
    /// A hit is at t = 0: the ray starts on the surface (`back_face_from_surface` when it
    /// then crosses a solid and leaves it).
    pub origin_on_surface: bool,
    pub ray_origin: VectorShown,
    pub ray_direction: VectorShown,
    /// The ray as 4D homogeneous vectors: the origin a point (w = 1), the direction a
    /// vector (w = 0), and the direction as the slides carry it, as a point (w = 1).
    pub ray_origin_4d: String,
    pub ray_direction_4d: String,
    pub ray_direction_point_4d: String,
    /// The origin o as a point, (0; 0; 0; 1).
    pub origin_4d: String,
    /// M(object→world)·o (the slides' step 3a).
    pub object_origin_image: VectorShown,
    /// The partial products of the two matrices, when there are more than two factors.
    pub partial_products: Vec<PartialShown>,
    /// The ray in the slides' notation: `3\\vec i + 4\\vec j`, `-2\\vec i - \\vec j`.
    pub ray_origin_ijk: String,
    pub ray_direction_ijk: String,
    pub steps: Vec<StepShown>,
    /// The factors that move the object, as the slides state them, in the order applied
    /// (identity factors left out).
    pub placement: Vec<String>,
    /// M(object→world) as a product of symbols, `Tr \cdot R_z \cdot … \cdot Sc`.
    pub product: String,
    /// M(world→object) as a product of inverses.
    pub inverse_product: String,
    pub object_to_world: String,
    pub world_to_object: String,
    /// The two matrices after their names: `= (exact)`, or `\\approx (decimals)` when the
    /// exact entries are too wide for the page.
    pub object_to_world_eq: String,
    pub world_to_object_eq: String,
    pub inverse_checks: bool,
    pub ray_object_origin: VectorShown,
    pub world_origin_image: VectorShown,
    pub direction_image: VectorShown,
    pub ray_object_direction: VectorShown,
    /// The shape's parameters and work, as its partial shows them.
    pub work: serde_json::Value,
    /// The shape's partial, rendered (filled in by the backend).
    pub shape_text: ShapeText,
    pub hits: Vec<HitShown>,
    pub first_hit: Option<HitShown>,
    /// What the figure marks on the ray, for its caption to name only what it shows.
    pub figure_marks: FigureMarks,
    /// One object's section of a scene: no title, statement, figure or answer of its own.
    pub in_scene: bool,
}

/// The marks the figure draws on the ray of a one-object problem, from the signs of the
/// roots: the kept intersection (a large disc and the normal), other intersections ahead
/// (small discs), roots at or behind the origin (rings), or no root at all.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct FigureMarks {
    pub kept: bool,
    pub others_ahead: bool,
    pub behind: bool,
    pub no_root: bool,
}

impl FigureMarks {
    pub fn of<S: Scalar>(hits: &[Hit<S>], first_hit: Option<usize>) -> FigureMarks {
        let ahead = hits
            .iter()
            .filter(|h| h.t.sign() == std::cmp::Ordering::Greater)
            .count();
        FigureMarks {
            kept: first_hit.is_some(),
            others_ahead: ahead > usize::from(first_hit.is_some()),
            behind: ahead < hits.len(),
            no_root: hits.is_empty(),
        }
    }
}

/// An angle in degrees as LaTeX: a decimal when it is one exactly (`22{,}5^\circ`, not
/// `\frac{45}{2}^\circ`), else its exact form.
fn angle_tex(a: &Exact, decimal_comma: bool) -> String {
    format!("{}^\\circ", angle_number(a, decimal_comma))
}

/// A number of degrees as LaTeX: its decimal when the decimal is the value.
fn angle_number(a: &Exact, decimal_comma: bool) -> String {
    if a.is_rational() {
        let d = a.to_decimal(24);
        let text = d.format(false, '.');
        if !text.contains('e') && Exact::parse(&text).is_ok_and(|x| x == *a) {
            return if decimal_comma {
                text.replace('.', "{,}")
            } else {
                text
            };
        }
    }
    a.to_latex()
}

fn triple_tex(v: &[Exact], policy: &DisplayPolicy) -> String {
    let items: Vec<String> = v.iter().map(|x| policy.shown(x).tex).collect();
    format!("\\left({}\\right)", items.join(policy.separator()))
}

impl DocumentView {
    /// The view of a solution; `escape` makes the problem's own text safe for the format.
    pub fn of<S: Scalar>(
        problem: &Problem,
        s: &Solution<S>,
        lang: Lang,
        policy: &DisplayPolicy,
        precision_note: Option<crate::document::precision::Fallback>,
        escape: &TextEscaper,
    ) -> DocumentView {
        let steps: Vec<StepShown> = s
            .steps
            .iter()
            .map(|(e, pair)| {
                // A factor with a tuple (Sc = (3 ; 2 ; 1)) or an angle (θz = 45°).
                let triple = |kind, symbol, v: &[Exact]| {
                    let p = triple_tex(v, policy);
                    (kind, symbol, p.clone(), format!("{symbol} = {p}"))
                };
                let rotation = |kind, symbol, angle_name: &str, a: &Exact| {
                    let a = angle_tex(a, policy.decimal_comma);
                    (
                        kind,
                        symbol,
                        format!("({a})"),
                        format!("{angle_name} = {a}"),
                    )
                };
                let (kind, symbol, params, given) = match e {
                    Elementary::Translate(t) => triple("translation", "\\mathrm{Tr}", t),
                    Elementary::Scale(k) => triple("scale", "\\mathrm{Sc}", k),
                    Elementary::RotateX(a) => rotation("rotation_x", "R_x", "\\theta_x", a),
                    Elementary::RotateY(a) => rotation("rotation_y", "R_y", "\\theta_y", a),
                    Elementary::RotateZ(a) => rotation("rotation_z", "R_z", "\\theta_z", a),
                    Elementary::Shear(h) => triple("shear", "\\mathrm{Sh}", h),
                };
                StepShown {
                    kind,
                    symbol,
                    params,
                    given,
                    identity: pair.forward.is_identity(),
                    matrix: policy.matrix(&pair.forward),
                    inverse: policy.matrix(&pair.inverse),
                    relation: policy.matrix_relation(&pair.forward),
                    inverse_relation: policy.matrix_relation(&pair.inverse),
                }
            })
            .collect();
        let product = steps
            .iter()
            .rev()
            .map(|st| st.symbol)
            .collect::<Vec<_>>()
            .join(" \\cdot ");
        let inverse_product = steps
            .iter()
            .map(|st| format!("{}^{{-1}}", st.symbol))
            .collect::<Vec<_>>()
            .join(" \\cdot ");

        let hits: Vec<HitShown> = s
            .hits
            .iter()
            .enumerate()
            .map(|(k, h)| {
                let cos = h.normal_world.dot(&h.normal_slides);
                let angle = cos.to_f64().clamp(-1.0, 1.0).acos().to_degrees();
                let same = h.normal_world.sub(&h.normal_slides).is_zero() || angle < 1e-7;
                let angle_text = format!("{angle:.2}");
                HitShown {
                    t: policy.shown(&h.t),
                    point_object: policy.vector(&h.point_object),
                    point_world: policy.vector(&h.point_world),
                    point_world_from_object: policy.vector(&h.point_world_from_object),
                    normal_object: policy.vector(&h.normal_object),
                    normal_world_raw: policy.vector(&h.normal_world_raw),
                    normal_world: policy.vector(&h.normal_world),
                    normal_slides: policy.vector(&h.normal_slides),
                    normal_slides_image: policy.vector(&h.normal_slides_image),
                    normal_slides_raw: policy.vector(&h.normal_slides_raw),
                    slides: match (s.preserves_angles, same) {
                        (true, _) => "preserved",
                        (false, false) => "differ",
                        (false, true) => match s.slides_agreement(k) {
                            SlidesAgreement::Everywhere => "agree_everywhere",
                            SlidesAgreement::Single => "agree_single",
                            SlidesAgreement::ThisPart if s.shape.flat(Some(h.face)) => "agree_flat",
                            SlidesAgreement::ThisPart => "agree_part",
                            // Agreeing at the hit by the angle's rounding alone: as here.
                            SlidesAgreement::HereOnly
                            | SlidesAgreement::Differs
                            | SlidesAgreement::Preserved => "agree_curved",
                        },
                    },
                    back_face: h.normal_object.dot(&s.ray_object.direction).sign()
                        == std::cmp::Ordering::Greater,
                    has_normal: h.has_normal(),
                    triangle_number: if s.shape.name() == "mesh" {
                        (h.face.0 + 1).to_string()
                    } else {
                        String::new()
                    },
                    barycentric: h
                        .barycentric
                        .as_ref()
                        .map(|[u, v]| {
                            format!(
                                "\\left({}{}{}\\right)",
                                policy.shown(u).tex,
                                policy.separator(),
                                policy.shown(v).tex
                            )
                        })
                        .unwrap_or_default(),
                    slides_cos: policy.shown(&cos),
                    slides_angle: if policy.decimal_comma {
                        angle_text.replace('.', "{,}")
                    } else {
                        angle_text
                    },
                }
            })
            .collect();
        DocumentView {
            head: HeadView {
                unlit_material: problem.unlit_material,
                ..HeadView::of(
                    problem.title.as_ref(),
                    problem.statement.as_ref(),
                    lang,
                    S::NAME,
                    precision_note,
                    escape,
                )
            },
            shape: s.shape.name(),
            encloses: s.shape.encloses(),
            origin_on_surface: s.hits.iter().any(|h| h.t.is_zero()),
            ray_origin_4d: policy.homogeneous(&s.ray_origin, 1),
            ray_direction_4d: policy.homogeneous(&s.ray_direction, 0),
            ray_direction_point_4d: policy.homogeneous(&s.ray_direction, 1),
            origin_4d: policy.homogeneous(&Vec3::<S>::zero(), 1),
            object_origin_image: policy.vector(&s.object_origin_image),
            partial_products: s
                .partial_products
                .iter()
                .map(|(factors, forward, inverse)| PartialShown {
                    forward_symbols: factors
                        .iter()
                        .rev()
                        .map(|&k| steps[k].symbol)
                        .collect::<Vec<_>>()
                        .join(" \\cdot "),
                    inverse_symbols: factors
                        .iter()
                        .map(|&k| format!("{}^{{-1}}", steps[k].symbol))
                        .collect::<Vec<_>>()
                        .join(" \\cdot "),
                    forward: policy.matrix(forward),
                    inverse: policy.matrix(inverse),
                    forward_eq: policy.matrix_eq(forward),
                    inverse_eq: policy.matrix_eq(inverse),
                })
                .collect(),
            ray_origin_ijk: policy.ijk(&s.ray_origin),
            ray_direction_ijk: policy.ijk(&s.ray_direction),
            ray_origin: policy.vector(&s.ray_origin),
            ray_direction: policy.vector(&s.ray_direction),
            placement: steps
                .iter()
                .filter(|st| !st.identity)
                .map(|st| st.given.clone())
                .collect(),
            steps,
            product,
            inverse_product,
            object_to_world: policy.matrix(&s.object_to_world),
            world_to_object: policy.matrix(&s.world_to_object),
            object_to_world_eq: policy.matrix_eq(&s.object_to_world),
            world_to_object_eq: policy.matrix_eq(&s.world_to_object),
            inverse_checks: s.inverse_checks,
            ray_object_origin: policy.vector(&s.ray_object.origin),
            world_origin_image: policy.vector(&s.ray_object.world_origin_image),
            direction_image: policy.vector(&s.ray_object.direction_image),
            ray_object_direction: policy.vector(&s.ray_object.direction),
            work: s
                .shape
                .view(
                    &s.work,
                    &ShapeShow {
                        policy,
                        text: escape.title,
                    },
                )
                .expect("a solution's work comes from its shape"),
            shape_text: ShapeText::default(),
            first_hit: s.first_hit.map(|i| hits[i].clone()),
            figure_marks: FigureMarks::of(&s.hits, s.first_hit),
            hits,
            in_scene: false,
        }
    }
}
