//! The cylinder x² + z² = 1 about the y axis of object space, for minimum < y < maximum
//! (The Ray Tracer Challenge, ch. 13). The side: A = v_x² + v_z², B = 2(o_x v_x + o_z v_z),
//! C = o_x² + o_z² − 1; A = 0 is a ray parallel to the axis, which never meets the side;
//! otherwise the quadratic's roots, kept between the bounds. A closed cylinder's caps are
//! the disks x² + z² ≤ 1 at y = minimum and y = maximum. Normals: (x, 0, z) on the side,
//! (0, ∓1, 0) on the caps. The bounds and caps are [`revolved`]'s.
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

/// The unit cylinder about y between its bounds.
#[derive(Clone, Debug, PartialEq)]
pub struct Cylinder<S = crate::exact::Exact> {
    /// Its bounds along y, and whether it has its caps.
    pub extent: Extent<S>,
}

fn one<S: Scalar>(_: &S) -> S {
    S::from_i64(1)
}

impl<S: Scalar> Shape<S> for Cylinder<S> {
    type Work = Revolved<S>;
    type In<T: Scalar> = Cylinder<T>;
    const NAME: &'static str = "cylinder";
    const WORK_KEY: &'static str = "quadratic";

    fn intersect<R: Record>(
        &self,
        ray: &Ray<S>,
        formulas: Formulas,
        hits: &mut Hits<ShapeHit<S>>,
    ) -> Result<Option<Revolved<S>>, ShapeError> {
        let (o, d) = (&ray.origin, &ray.direction);
        let a = d.x.clone() * &d.x + &(d.z.clone() * &d.z);
        let b = S::from_i64(2) * &(o.x.clone() * &d.x + &(o.z.clone() * &d.z));
        let c = o.x.clone() * &o.x + &(o.z.clone() * &o.z) - S::from_i64(1);
        revolved::intersect::<S, R>(ray, (a, b, c), &self.extent, one, formulas, hits)
    }

    /// (0, ∓1, 0) on a cap, (x, 0, z) on the side (unit there; normalised again with the
    /// stable formulas).
    fn normal_at(
        &self,
        point: &Vec3<S>,
        face: Option<Face>,
        formulas: Formulas,
    ) -> Result<Vec3<S>, ArithError> {
        let face = face.unwrap_or_else(|| revolved::face_of(point, &self.extent, one));
        if let Some(n) = revolved::cap_normal(face) {
            return Ok(n);
        }
        revolved::unit(
            Vec3::new(point.x.clone(), S::from_i64(0), point.z.clone()),
            formulas,
        )
    }

    fn flat(&self, face: Option<Face>) -> bool {
        face.is_some_and(|f| f != revolved::SIDE)
    }

    /// The side, whose normals (x, 0, z) span the xz plane, and the caps, along y.
    fn normal_parts(&self) -> Vec<NormalPart<S>> {
        let (o, i) = (S::from_i64(0), S::from_i64(1));
        let mut parts = vec![NormalPart {
            faces: vec![revolved::SIDE],
            samples: vec![
                Vec3::new(i.clone(), o.clone(), o.clone()),
                Vec3::new(o.clone(), o.clone(), i.clone()),
                Vec3::new(i.clone(), o.clone(), i.clone()),
            ],
        }];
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

    /// x and z in [−1, 1], y between the bounds; unbounded when a bound is missing.
    fn extent(&self) -> Option<[Vec3<S>; 2]> {
        let (min, max) = (self.extent.minimum.clone()?, self.extent.maximum.clone()?);
        let (lo, hi) = (S::from_i64(-1), S::from_i64(1));
        Some([
            Vec3::new(lo.clone(), min, lo),
            Vec3::new(hi.clone(), max, hi),
        ])
    }

    fn bounds(&self) -> Bounds {
        revolved::bounds(&self.extent, |_| 1.0)
    }

    fn map_scalars<T: Scalar>(&self, f: &dyn Fn(&S) -> T) -> Cylinder<T> {
        Cylinder {
            extent: self.extent.map(f),
        }
    }

    fn view(&self, work: &Revolved<S>, policy: &impl ShowNumbers) -> serde_json::Value {
        revolved::view(work, &self.extent, policy)
    }
}

impl ShapeSpec for Cylinder {
    const KEYS: &'static [&'static str] = &["minimum", "maximum", "closed"];
    const TEMPLATES: &'static [(&'static str, &'static str)] = &[
        (
            "md",
            include_str!("../../../templates/shape/cylinder.md.tera"),
        ),
        (
            "tex",
            include_str!("../../../templates/shape/cylinder.tex.tera"),
        ),
    ];

    fn read(params: &mut dyn ShapeParams) -> Result<Cylinder, ParamError> {
        Ok(Cylinder {
            extent: Extent::read(params, "cylinder")?,
        })
    }

    fn parameters(&self) -> Vec<(&'static str, String)> {
        revolved::parameters(&self.extent)
    }
}
