//! The unit sphere centred at the origin of object space, intersected by the slides'
//! quadratic A·t² + B·t + C = 0 with A = v·v, B = 2·r₀·v, C = r₀·r₀ − 1.

use crate::exact::ArithError;
use crate::linalg::Vec3;
use crate::scalar::Scalar;

/// The unit sphere (R = 1, centre r_S = 0).
#[derive(Clone, Debug, PartialEq)]
pub struct Sphere;

/// The quadratic of a ray against the unit sphere, and its real roots in ascending order.
#[derive(Clone, Debug, PartialEq)]
pub struct Quadratic<S> {
    pub a: S,
    pub b: S,
    pub c: S,
    /// B² − 4AC.
    pub discriminant: S,
    /// Two roots when Δ > 0, one (the tangent) when Δ = 0, none when Δ < 0.
    pub roots: Vec<S>,
}

impl Sphere {
    /// The quadratic of the ray r₀ + v·t (v ≠ 0, so A > 0) and its roots, by the textbook
    /// formula t = (−B ∓ √Δ)/(2A).
    pub fn intersect<S: Scalar>(
        &self,
        origin: &Vec3<S>,
        direction: &Vec3<S>,
    ) -> Result<Quadratic<S>, ArithError> {
        let a = direction.dot(direction);
        let b = S::from_i64(2) * &origin.dot(direction);
        let c = origin.dot(origin) - S::from_i64(1);
        let discriminant = b.clone() * &b - &(S::from_i64(4) * &a * &c);
        let two_a = S::from_i64(2) * &a;
        let minus_b = -b.clone();
        let roots = match discriminant.sign() {
            std::cmp::Ordering::Less => Vec::new(),
            std::cmp::Ordering::Equal => vec![minus_b.checked_div(&two_a)?],
            std::cmp::Ordering::Greater => {
                let root = discriminant.sqrt()?;
                vec![
                    (minus_b.clone() - &root).checked_div(&two_a)?,
                    (minus_b + &root).checked_div(&two_a)?,
                ]
            }
        };
        Ok(Quadratic {
            a,
            b,
            c,
            discriminant,
            roots,
        })
    }

    /// The outward unit normal at a point of the unit sphere: the point itself.
    pub fn normal_at<S: Scalar>(&self, point: &Vec3<S>) -> Vec3<S> {
        point.clone()
    }
}
