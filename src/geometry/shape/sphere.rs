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

use serde_json::json;

use crate::exact::ArithError;
use crate::geometry::linalg::Vec3;
use crate::geometry::scalar::Scalar;
use crate::geometry::shape::ShowNumbers;
use crate::geometry::shape::params::{ParamError, ShapeParams};
use crate::geometry::shape::{
    Bounds, Face, Formulas, Hits, NormalPart, Ray, Record, Roots, Shape, ShapeError, ShapeHit,
    ShapeSpec, Slipped, Work, quadratic_roots,
};

/// The unit sphere (R = 1, centre r_S = 0).
#[derive(Clone, Debug, PartialEq)]
pub struct Sphere;

/// The quadratic of a ray against the unit sphere, and its real roots in ascending order.
#[derive(Clone, Debug, PartialEq)]
pub struct Quadratic<S> {
    /// A = v·v.
    pub a: S,
    /// B = 2·o·v.
    pub b: S,
    /// C = o·o − 1.
    pub c: S,
    /// B² − 4AC.
    pub discriminant: S,
    /// Two roots when Δ > 0, one (the tangent) when Δ = 0, none when Δ < 0.
    pub roots: Roots<S>,
}

fn largest_exponent<S: Scalar>(v: &Vec3<S>) -> i32 {
    [&v.x, &v.y, &v.z]
        .into_iter()
        .filter(|c| !c.is_zero())
        .map(Scalar::exponent2)
        .max()
        .unwrap_or(0)
}

impl<S: Scalar> Work<S> for Quadratic<S> {
    const NAMES: &'static [&'static str] = &["a", "b", "c", "discriminant"];

    fn values(&self) -> Vec<&S> {
        vec![&self.a, &self.b, &self.c, &self.discriminant]
    }

    fn deciding(&self) -> Vec<&S> {
        vec![&self.discriminant]
    }

    fn is_finite(&self, formulas: Formulas) -> bool {
        // The textbook decision is taken on Δ itself; the stable one on the scaled Δ_u,
        // and its A, B, C and Δ are shown for the correction only.
        formulas == Formulas::Stable
            || [&self.a, &self.b, &self.c, &self.discriminant]
                .into_iter()
                .all(Scalar::is_finite)
    }

    /// −B for B: At² − Bt + C = 0 has the true roots negated, in reverse order; Δ is
    /// unchanged.
    fn wrong_sign_of_b(&self) -> Option<Slipped<S>> {
        Some(Slipped {
            quantities: vec![("b", -self.b.clone())],
            roots: self.roots.iter().rev().map(|t| -t.clone()).collect(),
        })
    }

    /// C + 1 for C: Δ − 4A for Δ, and its roots (−B ∓ √(Δ − 4A))/(2A), A > 0.
    fn radius_forgotten(&self) -> Option<Slipped<S>> {
        let c = self.c.clone() + &S::from_i64(1);
        let discriminant = self.discriminant.clone() - &(S::from_i64(4) * &self.a);
        let roots = match discriminant.sign() {
            std::cmp::Ordering::Less => Vec::new(),
            _ => {
                let root = discriminant.sqrt().ok()?;
                let two_a = S::from_i64(2) * &self.a;
                let minus_b = -self.b.clone();
                let low = (minus_b.clone() - &root).checked_div(&two_a).ok()?;
                let high = (minus_b + &root).checked_div(&two_a).ok()?;
                if discriminant.is_zero() {
                    vec![low]
                } else {
                    vec![low, high]
                }
            }
        };
        Some(Slipped {
            quantities: vec![("c", c), ("discriminant", discriminant)],
            roots,
        })
    }
}

impl<S: Scalar> Shape<S> for Sphere {
    type Work = Quadratic<S>;
    type In<T: Scalar> = Sphere;
    const NAME: &'static str = "sphere";
    const WORK_KEY: &'static str = "quadratic";

    /// The quadratic of the ray r₀ + v·t (v ≠ 0) and its roots.
    fn intersect<R: Record>(
        &self,
        ray: &Ray<S>,
        formulas: Formulas,
        hits: &mut Hits<ShapeHit<S>>,
    ) -> Result<Option<Quadratic<S>>, ShapeError> {
        let (origin, direction) = (&ray.origin, &ray.direction);
        let c = origin.dot(origin) - S::from_i64(1);
        match formulas {
            Formulas::Textbook => {
                let a = direction.dot(direction);
                let b = S::from_i64(2) * &origin.dot(direction);
                let (discriminant, roots) = quadratic_roots(&a, &b, &c, Formulas::Textbook)?;
                hits.extend(roots.iter().map(|t| ShapeHit::at(t.clone())));
                Ok(R::keep(|| Quadratic {
                    a,
                    b,
                    c,
                    discriminant,
                    roots,
                }))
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
                // Each root t_u with its offset s from the closest point f along u: the
                // point is f + s·u, where rounding keeps it nearest the sphere.
                let mut roots = Roots::new();
                let mut push = |t_u: S, s: S| {
                    hits.push(ShapeHit {
                        t: t_u.mul_pow2(-e),
                        face: Face::SURFACE,
                        point: Some(f.add(&u.scale(&s))),
                        barycentric: None,
                    });
                    if R::KEEPS {
                        roots.push(hits[hits.len() - 1].t.clone());
                    }
                };
                match disc_u.sign() {
                    Ordering::Less => {}
                    Ordering::Equal => push(t_closest.clone(), S::from_i64(0)),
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
                        push(lo, -half_chord.clone());
                        push(hi, half_chord);
                    }
                }
                // The unscaled quadratic is the correction's alone: the roots came from u.
                Ok(R::keep(|| Quadratic {
                    // Δ scales as |v|²: B² − 4AC = Δ_u·4^e.
                    discriminant: disc_u.mul_pow2(2 * e),
                    roots,
                    a: direction.dot(direction),
                    b: S::from_i64(2) * &origin.dot(direction),
                    c,
                }))
            }
        }
    }

    /// The outward unit normal at a point of the unit sphere: the point itself (normalised
    /// again with the stable formulas, where rounding moves it off the sphere).
    fn normal_at(
        &self,
        point: &Vec3<S>,
        _: Option<Face>,
        formulas: Formulas,
    ) -> Result<Vec3<S>, ArithError> {
        match formulas {
            Formulas::Textbook => Ok(point.clone()),
            Formulas::Stable => point.normalized(),
        }
    }

    fn normal_parts(&self) -> Vec<NormalPart<S>> {
        vec![NormalPart::every_direction(vec![Face::SURFACE])]
    }

    fn encloses(&self) -> bool {
        true
    }

    fn extent(&self) -> Option<[Vec3<S>; 2]> {
        super::unit_box()
    }

    fn bounds(&self) -> Bounds {
        Bounds::Bounded {
            min: [-1.0; 3],
            max: [1.0; 3],
            radius: 1.0,
        }
    }

    fn map_scalars<T: Scalar>(&self, _: &dyn Fn(&S) -> T) -> Sphere {
        Sphere
    }

    fn view(&self, work: &Quadratic<S>, policy: &impl ShowNumbers) -> serde_json::Value {
        json!({
            "a": policy.number(&work.a),
            "b": policy.number(&work.b),
            "c": policy.number(&work.c),
            "discriminant": policy.number(&work.discriminant),
            "discriminant_sign": match work.discriminant.sign() {
                Ordering::Greater => "positive",
                Ordering::Equal => "zero",
                Ordering::Less => "negative",
            },
            "case": case(work),
            "roots": work.roots.iter().map(|r| policy.number(r)).collect::<Vec<_>>(),
        })
    }
}

/// What the roots say, from the signs of Δ, C and the roots (C = |r₀|² − 1 < 0 puts the
/// origin inside): `miss` (Δ < 0), `tangent` (Δ = 0, a double root), `inside`
/// (t₁ < 0 < t₂), `on_surface` (C = 0: a root is t = 0), `ahead` (both roots > 0),
/// `behind` (both < 0). The sentence of each is the catalogue's `roots_<case>`.
fn case<S: Scalar>(work: &Quadratic<S>) -> &'static str {
    match (work.discriminant.sign(), work.c.sign(), work.roots.first()) {
        (Ordering::Less, ..) | (_, _, None) => "miss",
        (Ordering::Equal, ..) => "tangent",
        (Ordering::Greater, Ordering::Less, _) => "inside",
        (Ordering::Greater, Ordering::Equal, _) => "on_surface",
        (Ordering::Greater, Ordering::Greater, Some(t1)) => {
            if t1.sign() == Ordering::Greater {
                "ahead"
            } else {
                "behind"
            }
        }
    }
}

impl ShapeSpec for Sphere {
    const KEYS: &'static [&'static str] = &[];
    const TEMPLATES: &'static [(&'static str, &'static str)] = &[
        (
            "md",
            include_str!("../../../templates/shape/sphere.md.tera"),
        ),
        (
            "tex",
            include_str!("../../../templates/shape/sphere.tex.tera"),
        ),
    ];

    fn read(_: &mut dyn ShapeParams) -> Result<Sphere, ParamError> {
        Ok(Sphere)
    }

    fn parameters(&self) -> Vec<(&'static str, String)> {
        Vec::new()
    }
}
