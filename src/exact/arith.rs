//! Field arithmetic on the coordinates of a number in one tower.
//!
//! Every function takes the tower's generators `gens` and coordinate slices of length
//! `1 << gens.len()`, and works by splitting off the top generator g = √r: a number is
//! a + b·g with a, b in the field below, so
//! - (a + bg)(c + dg) = (ac + bd·r) + (ad + bc)g,
//! - 1/(a + bg) = (a − bg)/(a² − b²r), where a² − b²r ≠ 0 because √r is not in the field below,
//! - sign(a + bg) is sign(a) when a and b agree, and otherwise the sign of whichever of
//!   |a| and |b|√r is larger, that is of a² − b²r,
//! - √(a + bg), when it lies in the field, is p + qg with p² = (a ± √(a² − b²r))/2 and
//!   q = b/(2p).
//!
//! Everything is exact; nothing here knows about other towers (see `canonical`).

use std::cmp::Ordering;

use num_traits::{Signed, Zero};

use super::{GenKind, Generator, Rational};

pub(super) fn is_zero(x: &[Rational]) -> bool {
    x.iter().all(Zero::is_zero)
}

fn zeros(n: usize) -> Vec<Rational> {
    vec![Rational::zero(); n]
}

pub(super) fn add(x: &[Rational], y: &[Rational]) -> Vec<Rational> {
    x.iter().zip(y).map(|(a, b)| a + b).collect()
}

pub(super) fn sub(x: &[Rational], y: &[Rational]) -> Vec<Rational> {
    x.iter().zip(y).map(|(a, b)| a - b).collect()
}

pub(super) fn scale(x: &[Rational], k: &Rational) -> Vec<Rational> {
    x.iter().map(|a| rmul(a, k)).collect()
}

/// a·b, skipping the gcd work of num-rational where a factor is 0 or an integer.
pub(super) fn rmul(a: &Rational, b: &Rational) -> Rational {
    if a.is_zero() || b.is_zero() {
        Rational::zero()
    } else if a.is_integer() && b.is_integer() {
        Rational::from_integer(a.numer() * b.numer())
    } else {
        a * b
    }
}

fn concat(mut low: Vec<Rational>, high: Vec<Rational>) -> Vec<Rational> {
    low.extend(high);
    low
}

/// The radicand r of the top generator, as coordinates in the tower below it.
pub(super) fn radicand(top: &Generator, half: usize) -> Vec<Rational> {
    match &top.kind {
        GenKind::Prime(p) => {
            let mut r = zeros(half);
            r[0] = Rational::from_integer(p.clone());
            r
        }
        GenKind::Nested(r) => r.clone(),
    }
}

/// v·r, with r the top generator's radicand.
fn times_radicand(below: &[Generator], top: &Generator, v: &[Rational]) -> Vec<Rational> {
    match &top.kind {
        GenKind::Prime(p) => scale(v, &Rational::from_integer(p.clone())),
        GenKind::Nested(r) => mul(below, v, r),
    }
}

/// The norm a² − b²r of a + b·g over the field below g = √r; zero only when a = b = 0.
pub(super) fn norm(
    below: &[Generator],
    top: &Generator,
    a: &[Rational],
    b: &[Rational],
) -> Vec<Rational> {
    sub(
        &mul(below, a, a),
        &times_radicand(below, top, &mul(below, b, b)),
    )
}

/// x·y.
pub(super) fn mul(gens: &[Generator], x: &[Rational], y: &[Rational]) -> Vec<Rational> {
    let Some((top, below)) = gens.split_last() else {
        return vec![rmul(&x[0], &y[0])];
    };
    if is_zero(x) || is_zero(y) {
        return zeros(x.len());
    }
    // A product of 64 coordinates or more is thousands of rational products: reading the
    // thread's clock beside it costs nothing.
    if x.len() >= 64 {
        super::check_deadline();
    }
    let half = x.len() / 2;
    let (a, b) = x.split_at(half);
    let (c, d) = y.split_at(half);
    match (is_zero(b), is_zero(d)) {
        (true, true) => concat(mul(below, a, c), zeros(half)),
        (true, false) => concat(mul(below, a, c), mul(below, a, d)),
        (false, true) => concat(mul(below, a, c), mul(below, b, c)),
        (false, false) => {
            let ac = mul(below, a, c);
            let bd = mul(below, b, d);
            let low = add(&ac, &times_radicand(below, top, &bd));
            let high = add(&mul(below, a, d), &mul(below, b, c));
            concat(low, high)
        }
    }
}

/// 1/x, for x ≠ 0.
pub(super) fn inv(gens: &[Generator], x: &[Rational]) -> Vec<Rational> {
    let Some((top, below)) = gens.split_last() else {
        return vec![x[0].recip()];
    };
    let half = x.len() / 2;
    let (a, b) = x.split_at(half);
    if is_zero(b) {
        return concat(inv(below, a), zeros(half));
    }
    let norm_inv = inv(below, &norm(below, top, a, b));
    let high = mul(below, b, &norm_inv).into_iter().map(|c| -c).collect();
    concat(mul(below, a, &norm_inv), high)
}

/// The exact sign of x.
pub(super) fn sign(gens: &[Generator], x: &[Rational]) -> Ordering {
    let Some((top, below)) = gens.split_last() else {
        return sign_of(&x[0]);
    };
    let half = x.len() / 2;
    let (a, b) = x.split_at(half);
    let sa = sign(below, a);
    let sb = sign(below, b);
    if sb == Ordering::Equal || sa == sb {
        return sa;
    }
    if sa == Ordering::Equal {
        return sb;
    }
    // a and b of opposite signs: the larger of |a| and |b|·√r wins.
    match sign(below, &norm(below, top, a, b)) {
        Ordering::Greater => sa,
        _ => sb,
    }
}

pub(super) fn sign_of(q: &Rational) -> Ordering {
    if q.is_positive() {
        Ordering::Greater
    } else if q.is_negative() {
        Ordering::Less
    } else {
        Ordering::Equal
    }
}

/// The non-negative square root of a non-negative rational, when it is rational.
fn sqrt_rational(q: &Rational) -> Option<Rational> {
    if q.is_negative() {
        return None;
    }
    let (n, d) = (q.numer(), q.denom());
    let (rn, rd) = (n.sqrt(), d.sqrt());
    (&rn * &rn == *n && &rd * &rd == *d).then(|| Rational::new(rn, rd))
}

/// The non-negative square root of x when it lies in the field of `gens`; `None` when x
/// is negative or its root needs a new generator.
pub(super) fn sqrt_in_field(gens: &[Generator], x: &[Rational]) -> Option<Vec<Rational>> {
    let Some((top, below)) = gens.split_last() else {
        return sqrt_rational(&x[0]).map(|r| vec![r]);
    };
    if sign(gens, x) == Ordering::Less {
        return None;
    }
    let half = x.len() / 2;
    let (a, b) = x.split_at(half);
    if is_zero(b) {
        // x = a lies below: its root is either below too, or s·g with s² = a/r.
        if let Some(s) = sqrt_in_field(below, a) {
            return Some(concat(s, zeros(half)));
        }
        let r = radicand(top, half);
        let a_over_r = mul(below, a, &inv(below, &r));
        return sqrt_in_field(below, &a_over_r).map(|s| concat(zeros(half), s));
    }
    let s = sqrt_in_field(below, &norm(below, top, a, b))?;
    let half_of = Rational::new(1.into(), 2.into());
    for p2 in [scale(&add(a, &s), &half_of), scale(&sub(a, &s), &half_of)] {
        let Some(p) = sqrt_in_field(below, &p2) else {
            continue;
        };
        if is_zero(&p) {
            continue;
        }
        let q = mul(
            below,
            b,
            &inv(below, &scale(&p, &Rational::from_integer(2.into()))),
        );
        let root = concat(p, q);
        return Some(if sign(gens, &root) == Ordering::Less {
            root.into_iter().map(|c| -c).collect()
        } else {
            root
        });
    }
    None
}
