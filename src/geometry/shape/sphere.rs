//! The unit sphere centred at the origin of object space, intersected by the slides'
//! quadratic A·t² + B·t + C = 0 with A = v·v, B = 2·r₀·v, C = r₀·r₀ − 1.
//!
//! Two ways to solve it. The textbook one, Δ = B² − 4AC and t = (−B ∓ √Δ)/(2A), is exact in
//! exact arithmetic and is what the correction shows. The stable one, for floats (after
//! pbrt-v4 and Ray Tracing Gems ch. 7): the direction is first scaled by a power of two
//! (exactly) so that A is near 1, the discriminant comes from the closest-approach vector
//! f = r₀ − (r₀·v / v·v)·v as Δ = 4A(1 − |f|)(1 + |f|), which does not cancel when the
//! origin is far, the roots from q = −(B + sign(B)√Δ)/2 as q/A and C/q, and each hit point
//! is the closest-approach point plus its signed half chord, so a huge origin and a huge
//! t·v do not cancel either.

use std::cmp::Ordering;

use crate::exact::ArithError;
use crate::geometry::linalg::Vec3;
use crate::geometry::scalar::Scalar;
use crate::solve::Formulas;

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
    /// With the stable formulas, the hit points built from the closest approach.
    pub stable_points: Option<Vec<Vec3<S>>>,
}

fn largest_exponent<S: Scalar>(v: &Vec3<S>) -> i32 {
    [&v.x, &v.y, &v.z]
        .into_iter()
        .filter(|c| !c.is_zero())
        .map(Scalar::exponent2)
        .max()
        .unwrap_or(0)
}

/// The discriminant and the real roots, ascending, of a·t² + b·t + c = 0 (a ≠ 0).
///
/// Textbook: Δ = b² − 4ac and t = (−b ∓ √Δ)/(2a). Stable: Δ by Kahan's compensated form,
/// each product's rounding error recovered exactly with a fused multiply-add, so that
/// nearly equal b² and 4ac do not cancel; the roots as q/a and c/q with
/// q = −(b + sign(b)√Δ)/2, so that −b ± √Δ does not cancel either.
pub fn quadratic_roots<S: Scalar>(
    a: &S,
    b: &S,
    c: &S,
    formulas: Formulas,
) -> Result<(S, Vec<S>), ArithError> {
    let four_a = S::from_i64(4) * a;
    let discriminant = match formulas {
        Formulas::Textbook => b.clone() * b - &(four_a.clone() * c),
        Formulas::Stable => {
            let p = b.clone() * b;
            let dp = b.mul_add(b, &-p.clone());
            let q = four_a.clone() * c;
            let dq = four_a.mul_add(c, &-q.clone());
            (p - &q) + &(dp - &dq)
        }
    };
    let two_a = S::from_i64(2) * a;
    let roots = match discriminant.sign() {
        Ordering::Less => Vec::new(),
        Ordering::Equal => vec![(-b.clone()).checked_div(&two_a)?],
        Ordering::Greater => {
            let root = discriminant.sqrt()?;
            match formulas {
                Formulas::Textbook => vec![
                    (-b.clone() - &root).checked_div(&two_a)?,
                    (-b.clone() + &root).checked_div(&two_a)?,
                ],
                Formulas::Stable => {
                    let signed = if b.sign() == Ordering::Less {
                        -root
                    } else {
                        root
                    };
                    let q = -(b.clone() + &signed).mul_pow2(-1);
                    let (t0, t1) = (q.checked_div(a)?, c.checked_div(&q)?);
                    if (t0.clone() - &t1).sign() == Ordering::Greater {
                        vec![t1, t0]
                    } else {
                        vec![t0, t1]
                    }
                }
            }
        }
    };
    Ok((discriminant, roots))
}

impl Sphere {
    /// The quadratic of the ray r₀ + v·t (v ≠ 0) and its roots.
    pub fn intersect<S: Scalar>(
        &self,
        origin: &Vec3<S>,
        direction: &Vec3<S>,
        formulas: Formulas,
    ) -> Result<Quadratic<S>, ArithError> {
        let a = direction.dot(direction);
        let b = S::from_i64(2) * &origin.dot(direction);
        let c = origin.dot(origin) - S::from_i64(1);
        let discriminant = b.clone() * &b - &(S::from_i64(4) * &a * &c);
        match formulas {
            Formulas::Textbook => {
                let (_, roots) = quadratic_roots(&a, &b, &c, Formulas::Textbook)?;
                Ok(Quadratic {
                    a,
                    b,
                    c,
                    discriminant,
                    roots,
                    stable_points: None,
                })
            }
            Formulas::Stable => {
                // u = v·2^-e, exactly; t = t_u·2^-e since r₀ + t·v = r₀ + t_u·u.
                let e = largest_exponent(direction);
                let u = Vec3::new(
                    direction.x.mul_pow2(-e),
                    direction.y.mul_pow2(-e),
                    direction.z.mul_pow2(-e),
                );
                let a_u = u.dot(&u);
                let t_closest = (-origin.dot(&u)).checked_div(&a_u)?;
                let f = origin.add(&u.scale(&t_closest));
                let len_f = f.length()?;
                let one = S::from_i64(1);
                let disc_u = S::from_i64(4) * &a_u * &(one.clone() - &len_f) * &(one + &len_f);
                let b_u = S::from_i64(2) * &origin.dot(&u);
                let (roots_u, offsets) = match disc_u.sign() {
                    Ordering::Less => (Vec::new(), Vec::new()),
                    Ordering::Equal => (vec![t_closest.clone()], vec![S::from_i64(0)]),
                    Ordering::Greater => {
                        let root = disc_u.sqrt()?;
                        let signed_root = if b_u.sign() == Ordering::Less {
                            -root.clone()
                        } else {
                            root.clone()
                        };
                        let q = -(b_u + &signed_root).mul_pow2(-1);
                        let (t0, t1) = (q.checked_div(&a_u)?, c.checked_div(&q)?);
                        let (lo, hi) = if (t0.clone() - &t1).sign() == Ordering::Greater {
                            (t1, t0)
                        } else {
                            (t0, t1)
                        };
                        let half_chord = root.checked_div(&(S::from_i64(2) * &a_u))?;
                        (vec![lo, hi], vec![-half_chord.clone(), half_chord])
                    }
                };
                let stable_points = offsets.iter().map(|s| f.add(&u.scale(s))).collect();
                Ok(Quadratic {
                    // Δ scales as |v|²: B² − 4AC = Δ_u·4^e.
                    discriminant: disc_u.mul_pow2(2 * e),
                    roots: roots_u.iter().map(|t| t.mul_pow2(-e)).collect(),
                    stable_points: Some(stable_points),
                    a,
                    b,
                    c,
                })
            }
        }
    }

    /// The outward unit normal at a point of the unit sphere: the point itself (normalised
    /// again with the stable formulas, where rounding moves it off the sphere).
    pub fn normal_at<S: Scalar>(
        &self,
        point: &Vec3<S>,
        formulas: Formulas,
    ) -> Result<Vec3<S>, ArithError> {
        match formulas {
            Formulas::Textbook => Ok(point.clone()),
            Formulas::Stable => point.normalized(),
        }
    }
}
