//! What the cylinder and the cone share (The Ray Tracer Challenge, ch. 13): a side given
//! by a quadratic At² + Bt + C = 0 whose roots are kept only between the bounds
//! (minimum < y < maximum, strictly), and, for a closed shape, a cap at each finite bound:
//! t = (y_cap − o_y)/v_y, kept when the point is on the cap's disk (x² + z² ≤ r², the
//! rim included). Every decision is a sign, exact in exact mode; the hits are every kept
//! t, ascending, each with the face it lies on (`side`, `minimum`, `maximum`).

use std::cmp::Ordering;

use serde_json::json;

use crate::exact::{ArithError, Exact};
use crate::geometry::linalg::Vec3;
use crate::geometry::scalar::Scalar;
use crate::geometry::shape::ShowNumbers;
use crate::geometry::shape::params::{ParamError, ShapeParams};
use arrayvec::ArrayVec;

use crate::geometry::shape::{
    Bounds, Face, Formulas, Hits, NormalPart, Ray, Record, Roots, ShapeError, ShapeHit, Slipped,
    Work, quadratic_roots,
};

/// The side of a shape of revolution, and its caps at the minimum and the maximum.
pub const SIDE: Face = Face(0);
/// The cap at the minimum.
pub const MINIMUM: Face = Face(1);
/// The cap at the maximum.
pub const MAXIMUM: Face = Face(2);

/// The name the documents give a face of a shape of revolution.
pub fn face_name(face: Face) -> Option<&'static str> {
    match face {
        SIDE => Some("side"),
        MINIMUM => Some("minimum"),
        MAXIMUM => Some("maximum"),
        _ => None,
    }
}

/// The face a cap's `end` names.
fn cap_face(end: &str) -> Face {
    if end == "minimum" { MINIMUM } else { MAXIMUM }
}

/// The caps of a closed cylinder or cone, as one part of the surface whose normal is
/// along y ([`crate::geometry::shape::Shape::normal_parts`]); none when open or unbounded.
pub fn caps_part<S: Scalar>(extent: &Extent<S>) -> Option<NormalPart<S>> {
    let mut faces = Vec::new();
    if extent.closed {
        if extent.minimum.is_some() {
            faces.push(MINIMUM);
        }
        if extent.maximum.is_some() {
            faces.push(MAXIMUM);
        }
    }
    (!faces.is_empty()).then(|| {
        NormalPart::flat(
            faces,
            Vec3::new(S::from_i64(0), S::from_i64(1), S::from_i64(0)),
        )
    })
}

/// The bounds and caps of a cylinder or a cone.
#[derive(Clone, Debug, PartialEq)]
pub struct Extent<S = Exact> {
    /// y > minimum on the side; unbounded below when `None`.
    pub minimum: Option<S>,
    /// y < maximum; unbounded above when `None`.
    pub maximum: Option<S>,
    /// Caps at the finite bounds.
    pub closed: bool,
}

impl<S: Scalar> Extent<S> {
    /// The same bounds with each number mapped by `f` (to another precision).
    pub fn map<T: Scalar>(&self, f: &dyn Fn(&S) -> T) -> Extent<T> {
        Extent {
            minimum: self.minimum.as_ref().map(f),
            maximum: self.maximum.as_ref().map(f),
            closed: self.closed,
        }
    }

    /// Whether every end is capped or unbounded: the surface then bounds a solid (see
    /// [`crate::geometry::shape::Shape::encloses`]).
    pub fn encloses(&self) -> bool {
        self.closed || (self.minimum.is_none() && self.maximum.is_none())
    }

    /// The finite bounds with their face names, minimum first.
    fn ends(&self) -> Vec<(&'static str, &S)> {
        let mut out = Vec::new();
        if let Some(m) = &self.minimum {
            out.push(("minimum", m));
        }
        if let Some(m) = &self.maximum {
            out.push(("maximum", m));
        }
        out
    }
}

impl Extent {
    /// `minimum`, `maximum` (any number form, each optional) and `closed` (default false),
    /// refused when the bounds leave nothing (minimum ≥ maximum) or a cap has no bound.
    pub fn read(params: &mut dyn ShapeParams, shape: &str) -> Result<Extent, ParamError> {
        let cone = shape == "cone";
        let (lowest, highest, ends) = if cone {
            (
                tr!("the cone's minimum"),
                tr!("the cone's maximum"),
                tr!("the cone's `closed`"),
            )
        } else {
            (
                tr!("the cylinder's minimum"),
                tr!("the cylinder's maximum"),
                tr!("the cylinder's `closed`"),
            )
        };
        let minimum = params.number("minimum", &lowest)?;
        let maximum = params.number("maximum", &highest)?;
        let closed = params.boolean("closed", &ends)?;
        if let (Some(lo), Some(hi)) = (&minimum, &maximum)
            && (hi.get_ref().clone() - lo.get_ref().clone()).sign() != Ordering::Greater
        {
            return Err(params.error_at(
                &hi.span(),
                &if cone {
                    tr!("the cone's maximum must be greater than its minimum, or it has no side")
                } else {
                    tr!(
                        "the cylinder's maximum must be greater than its minimum, or it has no side"
                    )
                },
            ));
        }
        Ok(Extent {
            minimum: minimum.map(|m| m.into_inner()),
            maximum: maximum.map(|m| m.into_inner()),
            closed: closed.is_some_and(|c| c.into_inner()),
        })
    }
}

/// A root of the side's quadratic, and whether it lies between the bounds.
#[derive(Clone, Debug, PartialEq)]
pub struct SideRoot<S> {
    /// The root.
    pub t: S,
    /// o_y + v_y·t.
    pub y: S,
    /// `below`, `above` or `between` the bounds.
    pub place: &'static str,
}

/// A cap's test.
#[derive(Clone, Debug, PartialEq)]
pub struct Cap<S> {
    /// `minimum` or `maximum`.
    pub end: &'static str,
    /// y_cap.
    pub y: S,
    /// (y_cap − o_y) / v_y.
    pub t: S,
    /// The point in the cap's plane, y = y_cap exactly.
    pub point: Vec3<S>,
    /// x² + z² at the point, against `radius2`, the disk's r².
    pub distance2: S,
    /// The disk's r² (the cylinder's 1, the cone's y_cap²).
    pub radius2: S,
    /// x² + z² ≤ r²: the cap is hit.
    pub kept: bool,
}

/// The side's quadratic, its roots against the bounds, and the caps.
#[derive(Clone, Debug, PartialEq)]
pub struct Revolved<S> {
    /// The side's quadratic A.
    pub a: S,
    /// B.
    pub b: S,
    /// C.
    pub c: S,
    /// B² − 4AC (B² when A = 0).
    pub discriminant: S,
    /// Every real root, ascending, each against the bounds (none when A = 0 and B = 0).
    pub roots: ArrayVec<SideRoot<S>, 2>,
    /// The caps, when the shape is closed and the ray is not parallel to them.
    pub caps: ArrayVec<Cap<S>, 2>,
    /// Whether the shape has its caps.
    pub closed: bool,
    /// v_y = 0: the ray is parallel to the caps.
    pub parallel_to_caps: bool,
    /// The signs every decision rests on: Δ, each root's y against its bounds, each cap's
    /// r² − (x² + z²): at most 1 + 2·2 + 2.
    pub margins: ArrayVec<S, 7>,
}

impl<S: Scalar> Work<S> for Revolved<S> {
    const NAMES: &'static [&'static str] = &["a", "b", "c", "discriminant"];

    fn values(&self) -> Vec<&S> {
        vec![&self.a, &self.b, &self.c, &self.discriminant]
    }

    fn deciding(&self) -> Vec<&S> {
        self.margins.iter().collect()
    }

    fn is_finite(&self, _: Formulas) -> bool {
        [&self.a, &self.b, &self.c, &self.discriminant]
            .into_iter()
            .all(Scalar::is_finite)
    }

    /// A = 0: no quadratic (the JSON's `quadratic` is null; the checker still knows A, B, C).
    fn quantities_apply(&self) -> bool {
        !self.a.is_zero()
    }

    /// The side's roots beyond the bounds.
    fn rejected_roots(&self) -> Vec<&S> {
        self.roots
            .iter()
            .filter(|r| r.place != "between")
            .map(|r| &r.t)
            .collect()
    }

    /// −B for B: the side's roots negated, as for the sphere.
    fn wrong_sign_of_b(&self) -> Option<Slipped<S>> {
        Some(Slipped {
            quantities: vec![("b", -self.b.clone())],
            roots: self.roots.iter().rev().map(|r| -r.t.clone()).collect(),
        })
    }
}

/// Where y lies against the bounds: strictly between them, or below or above.
fn place<S: Scalar>(y: &S, extent: &Extent<S>, margins: &mut ArrayVec<S, 7>) -> &'static str {
    if let Some(lo) = &extent.minimum {
        let m = y.clone() - lo;
        let below = m.sign() != Ordering::Greater;
        margins.push(m);
        if below {
            return "below";
        }
    }
    if let Some(hi) = &extent.maximum {
        let m = hi.clone() - y;
        let above = m.sign() != Ordering::Greater;
        margins.push(m);
        if above {
            return "above";
        }
    }
    "between"
}

/// The side and caps of a shape of revolution about y: its quadratic's A, B, C, and r² of
/// its cap at height y (1 for the cylinder, y² for the cone). A = 0 with B ≠ 0 has the one
/// root −C/B; A = B = 0, none — even when C = 0 too, a ray that runs along the side, whose
/// grazing contact The Ray Tracer Challenge does not count (the correction says so).
pub fn intersect<S: Scalar, R: Record>(
    ray: &Ray<S>,
    (a, b, c): (S, S, S),
    extent: &Extent<S>,
    cap_radius2: impl Fn(&S) -> S,
    formulas: Formulas,
    hits: &mut Hits<ShapeHit<S>>,
) -> Result<Option<Revolved<S>>, ShapeError> {
    let mut margins = ArrayVec::new();
    let (discriminant, ts) = if !a.is_zero() {
        let (d, roots) = quadratic_roots(&a, &b, &c, formulas)?;
        margins.push(d.clone());
        (d, roots)
    } else if !b.is_zero() {
        (
            b.clone() * &b,
            Roots::from_iter([(-c.clone()).checked_div(&b)?]),
        )
    } else {
        (b.clone() * &b, Roots::new())
    };
    let (o, d) = (&ray.origin, &ray.direction);
    let roots: ArrayVec<SideRoot<S>, 2> = ts
        .into_iter()
        .map(|t| {
            let y = o.y.clone() + &(d.y.clone() * &t);
            let place = place(&y, extent, &mut margins);
            SideRoot { t, y, place }
        })
        .collect();
    let parallel_to_caps = d.y.is_zero();
    let mut caps = ArrayVec::new();
    if extent.closed && !parallel_to_caps {
        for (end, y_cap) in extent.ends() {
            let t = (y_cap.clone() - &o.y).checked_div(&d.y)?;
            let x = o.x.clone() + &(d.x.clone() * &t);
            let z = o.z.clone() + &(d.z.clone() * &t);
            let distance2 = x.clone() * &x + &(z.clone() * &z);
            let radius2 = cap_radius2(y_cap);
            let margin = radius2.clone() - &distance2;
            let kept = margin.sign() != Ordering::Less;
            margins.push(margin);
            caps.push(Cap {
                end,
                y: y_cap.clone(),
                point: Vec3::new(x, y_cap.clone(), z),
                t,
                distance2,
                radius2,
                kept,
            });
        }
    }
    hits.extend(
        roots
            .iter()
            .filter(|r| r.place == "between")
            .map(|r| ShapeHit::on(r.t.clone(), SIDE))
            .chain(caps.iter().filter(|c| c.kept).map(|c| ShapeHit {
                t: c.t.clone(),
                face: cap_face(c.end),
                point: Some(c.point.clone()),
                barycentric: None,
            })),
    );
    hits.sort_by(|p, q| (p.t.clone() - &q.t).sign());
    Ok(R::keep(|| Revolved {
        a,
        b,
        c,
        discriminant,
        roots,
        caps,
        closed: extent.closed,
        parallel_to_caps,
        margins,
    }))
}

/// A cap's outward normal: (0, −1, 0) at the minimum, (0, 1, 0) at the maximum.
pub fn cap_normal<S: Scalar>(face: Face) -> Option<Vec3<S>> {
    let (zero, one) = (S::from_i64(0), S::from_i64(1));
    match face {
        MINIMUM => Some(Vec3::new(zero.clone(), -one, zero)),
        MAXIMUM => Some(Vec3::new(zero.clone(), one, zero)),
        _ => None,
    }
}

/// The face of a point found without its test: a cap when y is a finite bound and the
/// point is on the disk, else the side.
pub fn face_of<S: Scalar>(
    point: &Vec3<S>,
    extent: &Extent<S>,
    cap_radius2: impl Fn(&S) -> S,
) -> Face {
    let distance2 = point.x.clone() * &point.x + &(point.z.clone() * &point.z);
    for (end, y_cap) in extent.ends() {
        if (point.y.clone() - y_cap).is_zero()
            && (cap_radius2(y_cap) - &distance2).sign() != Ordering::Less
        {
            return cap_face(end);
        }
    }
    SIDE
}

/// The unit normal of a side normal `n`: exact when `n` is already unit (the cylinder's on
/// its surface), normalised with the stable formulas.
pub fn unit<S: Scalar>(n: Vec3<S>, formulas: Formulas) -> Result<Vec3<S>, ArithError> {
    match formulas {
        Formulas::Textbook => Ok(n),
        Formulas::Stable => n.normalized(),
    }
}

/// The box of the bounds for the figure, as wide as the shape's radius at either end
/// (`radius` at a height); an unbounded end is drawn to 2 units from the origin.
pub fn bounds<S: Scalar>(extent: &Extent<S>, radius: impl Fn(f32) -> f32) -> Bounds {
    let f = |x: &Option<S>, default: f32| x.as_ref().map_or(default, |v| v.to_f64() as f32);
    let (lo, hi) = (f(&extent.minimum, -2.0), f(&extent.maximum, 2.0));
    let r = radius(lo).max(radius(hi));
    let half = (hi - lo) / 2.0;
    Bounds::Bounded {
        min: [-r, lo, -r],
        max: [r, hi, r],
        radius: (r * r + half * half).sqrt(),
    }
}

/// The parameters for a one-line statement: `VARIANT` (`open` or `closed`), `MINIMUM` and
/// `MAXIMUM` (−∞ and +∞ when unbounded).
pub fn parameters(extent: &Extent) -> Vec<(&'static str, String)> {
    let shown = |x: &Option<Exact>, none: &str| {
        x.as_ref()
            .map_or_else(|| none.to_owned(), Exact::to_unicode)
    };
    let variant = if extent.closed { "closed" } else { "open" };
    vec![
        ("VARIANT", variant.to_owned()),
        ("MINIMUM", shown(&extent.minimum, "−∞")),
        ("MAXIMUM", shown(&extent.maximum, "+∞")),
    ]
}

/// The bounds as math: `1 < y < 2`, `y > 0`, `-\infty < y < +\infty`.
fn bounds_tex<S: Scalar>(extent: &Extent<S>, policy: &impl ShowNumbers) -> String {
    let tex = |x: &S| policy.tex(x);
    match (&extent.minimum, &extent.maximum) {
        (Some(lo), Some(hi)) => format!("{} < y < {}", tex(lo), tex(hi)),
        (Some(lo), None) => format!("y > {}", tex(lo)),
        (None, Some(hi)) => format!("y < {}", tex(hi)),
        (None, None) => "-\\infty < y < +\\infty".to_owned(),
    }
}

/// The view of the side, bounds and caps for a shape's partial.
pub fn view<S: Scalar>(
    work: &Revolved<S>,
    extent: &Extent<S>,
    policy: &impl ShowNumbers,
) -> serde_json::Value {
    json!({
        "a": policy.number(&work.a),
        "b": policy.number(&work.b),
        "c": policy.number(&work.c),
        "discriminant": policy.number(&work.discriminant),
        "a_zero": work.a.is_zero(),
        // A < 0 (a cone, whose A = v_x² + v_z² − v_y² can be): (−B − √Δ)/2A is then the
        // larger root, and the roots, numbered ascending, swap their formulas.
        "a_negative": work.a.sign() == Ordering::Less,
        "b_zero": work.b.is_zero(),
        // A = B = C = 0: the ray runs along the side.
        "in_surface": work.a.is_zero() && work.b.is_zero() && work.c.is_zero(),
        "discriminant_sign": match work.discriminant.sign() {
            Ordering::Greater => "positive",
            Ordering::Equal => "zero",
            Ordering::Less => "negative",
        },
        "roots": work.roots.iter().map(|r| json!({
            "t": policy.number(&r.t),
            "y": policy.number(&r.y),
            "place": r.place,
        })).collect::<Vec<_>>(),
        "bounded": extent.minimum.is_some() || extent.maximum.is_some(),
        "bounds": bounds_tex(extent, policy),
        "minimum": extent.minimum.as_ref().map(|m| policy.number(m)),
        "maximum": extent.maximum.as_ref().map(|m| policy.number(m)),
        "closed": work.closed,
        "open_end": extent.closed && (extent.minimum.is_none() || extent.maximum.is_none()),
        "parallel_to_caps": work.parallel_to_caps,
        "caps": work.caps.iter().map(|c| json!({
            "end": c.end,
            "y": policy.number(&c.y),
            "t": policy.number(&c.t),
            "distance2": policy.number(&c.distance2),
            "radius2": policy.number(&c.radius2),
            "kept": c.kept,
        })).collect::<Vec<_>>(),
    })
}
