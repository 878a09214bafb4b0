//! Exact cosine and sine of angles in degrees.
//!
//! Every multiple of 1.5° (π/120, a constructible angle) has cosine and sine in square
//! roots. They are built from a few classical values, in units u of 1.5°:
//! - the table: 0°, 15°, 18°, 30°, 36°, 45° (√2, √3, √6, √5, √(10 ± 2√5));
//! - odd multiples of 7.5° by the half-angle formulas from multiples of 15°;
//! - multiples of 3° as j·3° = j·18° − j·15° (gcd(18, 15) = 3);
//! - the rest as 7.5° + a multiple of 3°;
//!
//! folded into 0°–45° by the symmetries of the circle, so the familiar angles come out in
//! their familiar form. An angle k·1.5°/2ᵐ (0.75°, 11.25° = 45°/4, 0.1875°) is halved m
//! times from a multiple of 1.5° by the half-angle formulas, cos(θ/2) = ±√((1 + cos θ)/2)
//! (cos 11.25° = √(2 + √(2 + √2))/2), up to [`MAX_HALVINGS`] times. Other angles answer
//! [`NoExactForm`], saying why: 37° and the irrational angles have no cosine in square
//! roots at all; an angle such as 360°/17, which has one (Gauss), is not among those
//! raysteps builds.

use std::fmt;

use num_integer::Integer;
use num_traits::ToPrimitive;

use super::{Exact, Rational};

/// The most times a multiple of 1.5° is halved for an exact angle: 1.5°/2⁶ = 0.0234375°.
pub const MAX_HALVINGS: u32 = 6;

/// The angle has no exact cosine and sine here; the caller falls back to floating point.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NoExactForm {
    /// The angle as written, in degrees.
    pub degrees: String,
    /// Whether its cosine has a form in square roots at all (a constructible angle:
    /// a rational number of degrees whose fraction of a turn has a denominator of a power
    /// of 2 times distinct Fermat primes), only not one raysteps builds.
    pub constructible: bool,
}

impl fmt::Display for NoExactForm {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&if self.constructible {
            tr!(
                "{degrees}° has a cosine in square roots, but not one raysteps builds (it builds the multiples of 1.5°, halved at most {MAX_HALVINGS} times)",
                degrees = self.degrees,
                MAX_HALVINGS
            )
        } else {
            tr!(
                "{degrees}° has no exact cosine and sine in square roots",
                degrees = self.degrees
            )
        })
    }
}

/// Whether an angle of `q` degrees is constructible: q/360 = a/b in lowest terms with b a
/// power of 2 times distinct Fermat primes (3, 5, 17, 257, 65537).
fn constructible(q: &Rational) -> bool {
    let turn = q / Rational::from_integer(360.into());
    let mut b = turn.denom().clone();
    while (&b % 2u32) == 0u32.into() {
        b /= 2u32;
    }
    for p in [3u32, 5, 17, 257, 65537] {
        if (&b % p) == 0u32.into() {
            b /= p;
        }
    }
    b == 1u32.into()
}

impl std::error::Error for NoExactForm {}

/// Units of 1.5° in a full turn.
const TURN: i64 = 240;

pub(super) fn cos_sin_deg(degrees: &Exact) -> Result<(Exact, Exact), NoExactForm> {
    let no_form = |constructible| NoExactForm {
        degrees: degrees.to_unicode(),
        constructible,
    };
    let q = degrees.to_rational().ok_or_else(|| no_form(false))?;
    // q = k·1.5°/2ᵐ: the units of 1.5°, a fraction whose denominator is 2ᵐ.
    let units = q * Rational::new(2.into(), 3.into());
    let mut halvings = 0;
    let mut denominator = units.denom().clone();
    while (&denominator % 2u32) == 0u32.into() && halvings <= MAX_HALVINGS {
        denominator /= 2u32;
        halvings += 1;
    }
    if denominator != 1u32.into() || halvings > MAX_HALVINGS {
        return Err(no_form(constructible(q)));
    }
    // k·1.5° reduced to a turn of 240·2ᵐ units of 1.5°/2ᵐ, then halved m times.
    let scale = 1i64 << halvings;
    let k = (units * Rational::from_integer(scale.into()))
        .to_integer()
        .mod_floor(&(TURN * scale).into())
        .to_i64()
        .expect("reduced modulo a full turn");
    crate::exact::within_limits(|| halved(k, halvings))
        .ok()
        .flatten()
        .ok_or_else(|| no_form(true))
}

/// cos and sin of k·1.5°/2ᵐ for 0 ≤ k < 240·2ᵐ: of 2k·1.5°/2ᵐ halved, the signs by the
/// angle's quadrant; `None` when a root grows past the exact engine's limits.
fn halved(k: i64, m: u32) -> Option<(Exact, Exact)> {
    if m == 0 {
        return Some(cos_sin_units(k));
    }
    // The double angle, in units of 1.5°/2^(m−1), and its cosine.
    let (cos_double, _) = halved(k % (TURN << (m - 1)), m - 1)?;
    let half = Exact::ratio(1, 2);
    let c = ((Exact::one() + &cos_double) * &half).sqrt().ok()?;
    let s = ((Exact::one() - &cos_double) * &half).sqrt().ok()?;
    // The angle k·1.5°/2ᵐ in [0°, 360°): its quadrant, in quarters of 60·2ᵐ units.
    let quarter = 60i64 << m;
    let (c, s) = match k / quarter {
        0 => (c, s),
        1 => (-c, s),
        2 => (-c, -s),
        _ => (c, -s),
    };
    Some((c, s))
}

/// cos and sin of k·1.5°, any integer k.
fn cos_sin_units(k: i64) -> (Exact, Exact) {
    let k = k.rem_euclid(TURN);
    let (quadrant, r) = (k / 60, k % 60);
    let (c, s) = if r <= 30 {
        first_octant(r)
    } else {
        let (c, s) = first_octant(60 - r);
        (s, c)
    };
    match quadrant {
        0 => (c, s),
        1 => (-s, c),
        2 => (-c, -s),
        _ => (s, -c),
    }
}

fn constant(text: &str) -> Exact {
    Exact::parse(text).expect("a well-formed constant")
}

/// cos and sin of m·1.5° for 0 ≤ m ≤ 30 (0° to 45°).
fn first_octant(m: i64) -> (Exact, Exact) {
    match m {
        0 => (Exact::one(), Exact::zero()),
        10 => (
            constant("(sqrt(6) + sqrt(2))/4"),
            constant("(sqrt(6) - sqrt(2))/4"),
        ),
        12 => (
            constant("sqrt(10 + 2*sqrt(5))/4"),
            constant("(sqrt(5) - 1)/4"),
        ),
        20 => (constant("sqrt(3)/2"), constant("1/2")),
        24 => (
            constant("(1 + sqrt(5))/4"),
            constant("sqrt(10 - 2*sqrt(5))/4"),
        ),
        30 => (constant("sqrt(2)/2"), constant("sqrt(2)/2")),
        _ if m % 5 == 0 => {
            // m·1.5° is an odd multiple of 7.5°, half of 2m·1.5° ≤ 90°: both halves positive.
            let (cos_double, _) = cos_sin_units(2 * m);
            let half = Exact::ratio(1, 2);
            let c = ((Exact::one() + &cos_double) * &half).sqrt();
            let s = ((Exact::one() - &cos_double) * &half).sqrt();
            (c.expect("1 + cos θ ≥ 0"), s.expect("1 − cos θ ≥ 0"))
        }
        _ if m % 2 == 0 => {
            // j·3° = j·18° − j·15°.
            let j = m / 2;
            difference(cos_sin_units(12 * j), cos_sin_units(10 * j))
        }
        _ => {
            // An odd m: 7.5° + (m − 5)·1.5°, the second a multiple of 3°.
            let (ca, sa) = cos_sin_units(5);
            let (cb, sb) = cos_sin_units(m - 5);
            (&ca * &cb - &sa * &sb, &sa * &cb + &ca * &sb)
        }
    }
}

/// cos and sin of a − b from those of a and b.
fn difference((ca, sa): (Exact, Exact), (cb, sb): (Exact, Exact)) -> (Exact, Exact) {
    (&ca * &cb + &sa * &sb, &sa * &cb - &ca * &sb)
}
