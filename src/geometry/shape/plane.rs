//! A plane of object space through `point` with normal `normal`, intersected by the
//! slides' t = n·(r_P − r₀)/(n·v).

use crate::exact::ArithError;
use crate::geometry::linalg::Vec3;
use crate::geometry::scalar::Scalar;

/// The plane through `point` with normal `normal` (non-zero).
#[derive(Clone, Debug, PartialEq)]
pub struct Plane<S> {
    pub point: Vec3<S>,
    pub normal: Vec3<S>,
}

/// The two dot products of the plane formula, and t when the ray is not parallel.
#[derive(Clone, Debug, PartialEq)]
pub struct PlaneIntersection<S> {
    /// n·(r_P − r₀).
    pub numerator: S,
    /// n·v; zero when the ray is parallel to the plane.
    pub denominator: S,
    /// `None` when parallel (then the ray lies in the plane iff the numerator is zero too).
    pub t: Option<S>,
}

impl<S: Scalar> Plane<S> {
    pub fn intersect(
        &self,
        origin: &Vec3<S>,
        direction: &Vec3<S>,
    ) -> Result<PlaneIntersection<S>, ArithError> {
        let numerator = self.normal.dot(&self.point.sub(origin));
        let denominator = self.normal.dot(direction);
        let t = if denominator.is_zero() {
            None
        } else {
            Some(numerator.checked_div(&denominator)?)
        };
        Ok(PlaneIntersection {
            numerator,
            denominator,
            t,
        })
    }

    /// The plane's own unit normal (the same everywhere; never flipped toward the ray).
    pub fn unit_normal(&self) -> Result<Vec3<S>, ArithError> {
        self.normal.normalized()
    }
}
