//! The real roots of a quadratic a·t² + b·t + c = 0, the textbook way and the stable way:
//! the tests of the sphere, the cylinder and the cone rest on it.

use std::cmp::Ordering;

use crate::exact::ArithError;
use crate::geometry::scalar::Scalar;
use crate::geometry::shape::{Formulas, Roots};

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
) -> Result<(S, Roots<S>), ArithError> {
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
        Ordering::Less => Roots::new(),
        Ordering::Equal => Roots::from_iter([(-b.clone()).checked_div(&two_a)?]),
        Ordering::Greater => {
            let root = discriminant.sqrt()?;
            match formulas {
                Formulas::Textbook => Roots::from([
                    (-b.clone() - &root).checked_div(&two_a)?,
                    (-b.clone() + &root).checked_div(&two_a)?,
                ]),
                Formulas::Stable => {
                    let signed = if b.sign() == Ordering::Less {
                        -root
                    } else {
                        root
                    };
                    let q = -(b.clone() + &signed).mul_pow2(-1);
                    let (t0, t1) = (q.checked_div(a)?, c.checked_div(&q)?);
                    if (t0.clone() - &t1).sign() == Ordering::Greater {
                        Roots::from([t1, t0])
                    } else {
                        Roots::from([t0, t1])
                    }
                }
            }
        }
    };
    Ok((discriminant, roots))
}
