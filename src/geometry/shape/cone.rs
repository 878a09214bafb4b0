//! The double cone x² + z² = y² about the y axis of object space, for minimum < y < maximum
//! (The Ray Tracer Challenge, ch. 13). The side: A = v_x² − v_y² + v_z²,
//! B = 2(o_x v_x − o_y v_y + o_z v_z), C = o_x² − o_y² + o_z²; A = 0 is a ray parallel to
//! one nappe: with B ≠ 0 its one hit is t = −C/B (the book prints −C/(2B), a misprint: its
//! own scenario's t = 0.35355 puts the point off the cone, √2/2 is right); A = B = 0 meets
//! no side. A closed cone's caps are the disks x² + z² ≤ y² at y = minimum and y = maximum.
//! Side normal (x, y′, z) normalised, with y′ = −√(x² + z²) when y > 0, else +√(x² + z²);
//! at the apex there is none. Caps as the cylinder's.
//!
//! Problem file: `minimum`, `maximum` (each optional, unbounded when absent; any number
//! form), `closed` (true or false, default false).

use crate::exact::ArithError;
use crate::geometry::linalg::Vec3;
use crate::geometry::scalar::Scalar;
use crate::geometry::shape::ShowNumbers;
use crate::geometry::shape::params::{ParamError, ShapeParams};
use crate::geometry::shape::revolved::{self, Extent, Revolved};
use crate::geometry::shape::{
    Bounds, Face, Formulas, Hits, NormalPart, Ray, Record, Shape, ShapeError, ShapeHit, ShapeSpec,
};

/// The double cone about y between its bounds.
#[derive(Clone, Debug, PartialEq)]
pub struct Cone<S = crate::exact::Exact> {
    /// Its bounds along y, and whether it has its caps.
    pub extent: Extent<S>,
}

/// A cap's r² at height y: y².
fn square<S: Scalar>(y: &S) -> S {
    y.clone() * y
}

impl<S: Scalar> Shape<S> for Cone<S> {
    type Work = Revolved<S>;
    type In<T: Scalar> = Cone<T>;
    const NAME: &'static str = "cone";
    const WORK_KEY: &'static str = "quadratic";

    fn intersect<R: Record>(
        &self,
        ray: &Ray<S>,
        formulas: Formulas,
        hits: &mut Hits<ShapeHit<S>>,
    ) -> Result<Option<Revolved<S>>, ShapeError> {
        let (o, d) = (&ray.origin, &ray.direction);
        let a = d.x.clone() * &d.x - &(d.y.clone() * &d.y) + &(d.z.clone() * &d.z);
        let b =
            S::from_i64(2) * &(o.x.clone() * &d.x - &(o.y.clone() * &d.y) + &(o.z.clone() * &d.z));
        let c = o.x.clone() * &o.x - &(o.y.clone() * &o.y) + &(o.z.clone() * &o.z);
        revolved::intersect::<S, R>(ray, (a, b, c), &self.extent, square, formulas, hits)
    }

    /// (0, ∓1, 0) on a cap; on the side (x, ∓√(x² + z²), z) normalised; none at the apex
    /// (a division by zero, which the solver reports as such).
    fn normal_at(
        &self,
        point: &Vec3<S>,
        face: Option<Face>,
        _: Formulas,
    ) -> Result<Vec3<S>, ArithError> {
        let face = face.unwrap_or_else(|| revolved::face_of(point, &self.extent, square));
        if let Some(n) = revolved::cap_normal(face) {
            return Ok(n);
        }
        let r = (point.x.clone() * &point.x + &(point.z.clone() * &point.z)).sqrt()?;
        if r.is_zero() {
            // The apex: the surface has no normal there. The book's is the zero vector
            // (x, ∓√(x² + z²), z) = 0, which the correction says is no normal.
            return Ok(Vec3::zero());
        }
        let y = if point.y.sign() == std::cmp::Ordering::Greater {
            -r
        } else {
            r
        };
        Vec3::new(point.x.clone(), y, point.z.clone()).normalized()
    }

    fn flat(&self, face: Option<Face>) -> bool {
        face.is_some_and(|f| f != revolved::SIDE)
    }

    /// The side, whose normals take every direction at 45° to the axis, and the caps.
    fn normal_parts(&self) -> Vec<NormalPart<S>> {
        let mut parts = vec![NormalPart::every_direction(vec![revolved::SIDE])];
        parts.extend(revolved::caps_part(&self.extent));
        parts
    }

    fn encloses(&self) -> bool {
        self.extent.encloses()
    }

    fn face_name(&self, face: Face) -> Option<&'static str> {
        revolved::face_name(face)
    }

    fn is_cap(&self, face: Face) -> bool {
        face == revolved::MINIMUM || face == revolved::MAXIMUM
    }

    /// The side's normal with y′ = +√(x² + z²) where the book takes −√(x² + z²) (y > 0),
    /// and the other way, normalised: the sign chosen by y taken backwards.
    fn slipped_normal(&self, point: &Vec3<S>, face: Face) -> Option<Vec3<S>> {
        if face != revolved::SIDE {
            return None;
        }
        let r = (point.x.clone() * &point.x + &(point.z.clone() * &point.z))
            .sqrt()
            .ok()?;
        if r.is_zero() {
            return None;
        }
        let y = if point.y.sign() == std::cmp::Ordering::Greater {
            r
        } else {
            -r
        };
        Vec3::new(point.x.clone(), y, point.z.clone())
            .normalized()
            .ok()
    }

    /// x and z in [−r, r] with r = max(|minimum|, |maximum|), y between the bounds;
    /// unbounded when a bound is missing.
    fn extent(&self) -> Option<[Vec3<S>; 2]> {
        let (min, max) = (self.extent.minimum.clone()?, self.extent.maximum.clone()?);
        let abs = |x: &S| {
            if x.sign() == std::cmp::Ordering::Less {
                S::from_i64(0) - x
            } else {
                x.clone()
            }
        };
        let (a, b) = (abs(&min), abs(&max));
        let r = if (b.clone() - &a).sign() == std::cmp::Ordering::Greater {
            b
        } else {
            a
        };
        let minus_r = S::from_i64(0) - &r;
        Some([
            Vec3::new(minus_r.clone(), min, minus_r),
            Vec3::new(r.clone(), max, r),
        ])
    }

    fn bounds(&self) -> Bounds {
        revolved::bounds(&self.extent, f32::abs)
    }

    fn map_scalars<T: Scalar>(&self, f: &dyn Fn(&S) -> T) -> Cone<T> {
        Cone {
            extent: self.extent.map(f),
        }
    }

    fn view(&self, work: &Revolved<S>, policy: &impl ShowNumbers) -> serde_json::Value {
        let mut view = revolved::view(work, &self.extent, policy);
        // A double root at y = 0 is the apex (x² + z² = y² = 0): the ray's line passes
        // through it, which it meets alone, not tangent to the side.
        let through_apex = work.discriminant.is_zero()
            && !work.a.is_zero()
            && work.roots.first().is_some_and(|r| r.y.is_zero());
        view["through_apex"] = serde_json::json!(through_apex);
        view
    }
}

impl ShapeSpec for Cone {
    const KEYS: &'static [&'static str] = &["minimum", "maximum", "closed"];
    const TEMPLATES: &'static [(&'static str, &'static str)] = &[
        ("md", include_str!("../../../templates/shape/cone.md.tera")),
        (
            "tex",
            include_str!("../../../templates/shape/cone.tex.tera"),
        ),
    ];

    fn read(params: &mut dyn ShapeParams) -> Result<Cone, ParamError> {
        Ok(Cone {
            extent: Extent::read(params, "cone")?,
        })
    }

    fn parameters(&self) -> Vec<(&'static str, String)> {
        revolved::parameters(&self.extent)
    }
}
