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
//! their familiar form. Other angles (37°, irrational ones) answer [`NoExactForm`].

use std::fmt;

use num_integer::Integer;
use num_traits::ToPrimitive;

use super::{Exact, Rational};

/// The angle has no exact cosine and sine here; the caller falls back to floating point.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NoExactForm {
    /// The angle as written, in degrees.
    pub degrees: String,
}

impl fmt::Display for NoExactForm {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&tr!(
            "{degrees}° has no exact cosine and sine in square roots (exact angles are the multiples of 1.5°)",
            degrees = self.degrees
        ))
    }
}

impl std::error::Error for NoExactForm {}

/// Units of 1.5° in a full turn.
const TURN: i64 = 240;

pub(super) fn cos_sin_deg(degrees: &Exact) -> Result<(Exact, Exact), NoExactForm> {
    let no_form = || NoExactForm {
        degrees: degrees.to_unicode(),
    };
    let q = degrees.to_rational().ok_or_else(no_form)?;
    let units = q * Rational::new(2.into(), 3.into());
    if !units.is_integer() {
        return Err(no_form());
    }
    let k = units
        .to_integer()
        .mod_floor(&TURN.into())
        .to_i64()
        .expect("reduced modulo a full turn");
    Ok(cos_sin_units(k))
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
