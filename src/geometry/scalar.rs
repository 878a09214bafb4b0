//! The small trait the solver is generic over, with its four implementations: [`Exact`]
//! (the default, every decision exact), `f64` and `f32` (a student's own ray tracer), and
//! [`Interval`] (a float mode's rigorous enclosure, whose arithmetic is `crate::interval`'s).
//!
//! Laws: for `Exact` the field laws hold exactly and `sign` is the true sign; for the
//! floats every operation is the correctly rounded IEEE one and `sign` is the sign of the
//! rounded value. Problem inputs are always exact ([`Scalar::from_exact`] rounds them once),
//! so the three modes start from the same numbers.

use std::cmp::Ordering;
use std::fmt;
use std::ops::{Add, Mul, Neg, Sub};

use num_traits::ToPrimitive;

use crate::exact::{ArithError, Exact, NoExactForm, Rational};
use crate::interval::{Float, Interval};

/// A number the solver can compute with.
pub trait Scalar:
    Clone
    + Send
    + Sync
    + 'static
    + fmt::Debug
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Neg<Output = Self>
    + for<'a> Add<&'a Self, Output = Self>
    + for<'a> Sub<&'a Self, Output = Self>
    + for<'a> Mul<&'a Self, Output = Self>
{
    /// The mode's name in output: `exact`, `f64`, `f32`.
    const NAME: &'static str;

    /// Whether arithmetic is exact (then the textbook formulas are already exact).
    const EXACT: bool = false;

    /// The unit roundoff of the mode's arithmetic: 2⁻⁵³ for f64, 2⁻²⁴ for f32, 0 for
    /// `Exact`.
    const ROUNDOFF: f64 = 0.0;

    /// The mode's rigorous twin, from which a float's rounding error is read: the interval
    /// enclosure of the same computation for the floats, the mode itself for `Exact` and
    /// for the intervals.
    type Twin: Scalar;

    /// The value as its twin (a float as a one-point interval).
    fn twin(&self) -> Self::Twin;

    /// The width of the value's enclosure: hi − lo for an interval, 0 for a number.
    fn width(&self) -> f64 {
        0.0
    }

    /// An exact input in this mode (rounded once for the floats).
    fn from_exact(x: &Exact) -> Self;

    /// A small integer.
    fn from_i64(n: i64) -> Self;

    /// A binary64 value in this mode: exactly for `Exact` (a float is a dyadic rational),
    /// rounded once for the floats, enclosed for the intervals. A non-finite one is 0.
    fn from_f64(x: f64) -> Self {
        Self::from_exact(&Exact::from_f64(x).unwrap_or_default())
    }

    /// The sign: exact for `Exact`, of the rounded value for the floats.
    fn sign(&self) -> Ordering;

    /// x = 0 (exactly, for `Exact`).
    fn is_zero(&self) -> bool {
        self.sign() == Ordering::Equal
    }

    /// √x, or an error for x < 0 (never a NaN).
    fn sqrt(&self) -> Result<Self, ArithError>;

    /// x / y, or an error for y = 0 (never an infinity).
    fn checked_div(&self, rhs: &Self) -> Result<Self, ArithError>;

    /// cos and sin of an angle in degrees; the floats are exact at multiples of 90°
    /// (cos 90° is 0, not 6.1e-17), `Exact` at multiples of 1.5° and of its halves.
    fn cos_sin_deg(degrees: &Exact) -> Result<(Self, Self), NoExactForm>;

    /// The value as the nearest f64.
    fn to_f64(&self) -> f64;

    /// The exact value, in exact mode.
    fn as_exact(&self) -> Option<&Exact> {
        None
    }

    /// ⌊log₂|x|⌋ for a float (0 for zero), so that scaling by 2^-e brings x near 1;
    /// 0 for `Exact`, which needs no scaling.
    fn exponent2(&self) -> i32;

    /// x·2^e, exact in every mode (away from a float's overflow and underflow).
    fn mul_pow2(&self, e: i32) -> Self;

    /// x·a + b with one rounding (fused multiply-add); exact for `Exact`.
    fn mul_add(&self, a: &Self, b: &Self) -> Self;

    /// Neither infinite nor NaN (always, for `Exact`).
    fn is_finite(&self) -> bool {
        true
    }
}

impl Scalar for Exact {
    const NAME: &'static str = "exact";
    const EXACT: bool = true;
    type Twin = Exact;

    fn twin(&self) -> Exact {
        self.clone()
    }

    fn from_exact(x: &Exact) -> Exact {
        x.clone()
    }

    fn from_i64(n: i64) -> Exact {
        Exact::from(n)
    }

    fn sign(&self) -> Ordering {
        Exact::sign(self)
    }

    fn sqrt(&self) -> Result<Exact, ArithError> {
        Exact::sqrt(self)
    }

    fn checked_div(&self, rhs: &Exact) -> Result<Exact, ArithError> {
        Exact::checked_div(self, rhs)
    }

    fn cos_sin_deg(degrees: &Exact) -> Result<(Exact, Exact), NoExactForm> {
        Exact::cos_sin_deg(degrees)
    }

    fn to_f64(&self) -> f64 {
        Exact::to_f64(self)
    }

    fn as_exact(&self) -> Option<&Exact> {
        Some(self)
    }

    fn exponent2(&self) -> i32 {
        0
    }

    fn mul_pow2(&self, e: i32) -> Exact {
        let two = Exact::from(2);
        self * &two.pow(e).expect("2 is not zero")
    }

    fn mul_add(&self, a: &Exact, b: &Exact) -> Exact {
        self * a + b
    }
}

/// The angle reduced to q·90° + r with r in [−45°, 45°], so that the floating sine and
/// cosine are taken of a small angle and multiples of 90° come out exact: exactly for a
/// rational angle, in f64 for an irrational one (`"sqrt(2)"` degrees).
fn quarter_turns(degrees: &Exact) -> (i64, f64) {
    // n/d degrees with both within 2^53 (every angle a file writes): the same division in
    // machine integers, no big number made. The rest, (n − 90·d·turns)/d, is one IEEE
    // division of two integers that f64 holds exactly, so correctly rounded as the big
    // rational's conversion below is.
    if let Some((n, d)) = degrees.small_ratio() {
        let (n, d) = (i128::from(n), i128::from(d));
        let quarter = 90 * d;
        let mut turns = n / quarter;
        // Half-way cases away from zero, as Rational::round.
        if 2 * (n - turns * quarter).abs() >= quarter {
            turns += n.signum();
        }
        let rest = n - turns * quarter;
        if rest.unsigned_abs() <= 1 << 53 {
            return ((turns.rem_euclid(4)) as i64, rest as f64 / d as f64);
        }
    }
    let Some(q) = degrees.to_rational() else {
        let d = degrees.to_f64();
        let turns = (d / 90.0).round();
        return ((turns.rem_euclid(4.0)) as i64, d - turns * 90.0);
    };
    quarter_turns_of(q)
}

/// [`quarter_turns`] of a rational number of degrees, in big numbers.
fn quarter_turns_of(q: &Rational) -> (i64, f64) {
    let ninety = Rational::from_integer(90.into());
    let turns = (q / &ninety).round();
    let rest = q - &turns * &ninety;
    let turns = (turns.to_integer() % 4i32)
        .to_i64()
        .unwrap_or(0)
        .rem_euclid(4);
    (turns, rest.to_f64().unwrap_or(0.0))
}

/// The layout of an IEEE binary float, for exponent2 and mul_pow2.
trait Layout {
    const EXP_SHIFT: u32;
    const EXP_MASK: i32;
    const EXP_BIAS: i32;
}

impl Layout for f64 {
    const EXP_SHIFT: u32 = 52;
    const EXP_MASK: i32 = 0x7ff;
    const EXP_BIAS: i32 = 1023;
}

impl Layout for f32 {
    const EXP_SHIFT: u32 = 23;
    const EXP_MASK: i32 = 0xff;
    const EXP_BIAS: i32 = 127;
}

macro_rules! float_scalar {
    ($t:ty, $bits:ty, $name:literal) => {
        impl Scalar for $t {
            const NAME: &'static str = $name;
            const ROUNDOFF: f64 = <$t>::EPSILON as f64 / 2.0;
            type Twin = crate::interval::Interval<$t>;

            fn twin(&self) -> crate::interval::Interval<$t> {
                crate::interval::Interval::point(*self)
            }

            fn from_exact(x: &Exact) -> $t {
                x.to_f64() as $t
            }

            fn from_i64(n: i64) -> $t {
                n as $t
            }

            fn from_f64(x: f64) -> $t {
                // As `from_exact` of the float's exact value would give, without building it.
                if x.is_finite() { x as $t } else { 0.0 }
            }

            fn sign(&self) -> Ordering {
                self.partial_cmp(&0.0).unwrap_or(Ordering::Equal)
            }

            fn sqrt(&self) -> Result<$t, ArithError> {
                if *self < 0.0 {
                    Err(ArithError::NegativeSqrt)
                } else {
                    Ok(<$t>::sqrt(*self))
                }
            }

            fn checked_div(&self, rhs: &$t) -> Result<$t, ArithError> {
                if *rhs == 0.0 {
                    Err(ArithError::DivisionByZero)
                } else {
                    Ok(self / rhs)
                }
            }

            fn cos_sin_deg(degrees: &Exact) -> Result<($t, $t), NoExactForm> {
                let (turns, rest) = quarter_turns(degrees);
                let rest = rest as $t;
                let (s, c) = rest.to_radians().sin_cos();
                Ok(match turns {
                    0 => (c, s),
                    1 => (-s, c),
                    2 => (-c, -s),
                    _ => (s, -c),
                })
            }

            fn to_f64(&self) -> f64 {
                f64::from(*self)
            }

            fn exponent2(&self) -> i32 {
                if *self == 0.0 || !self.is_finite() {
                    return 0;
                }
                // The biased exponent field, for a normal number; a subnormal through log₂.
                let bits = self.to_bits();
                let field = (bits >> <$t>::EXP_SHIFT) as i32 & <$t>::EXP_MASK;
                if field == 0 {
                    self.abs().log2().floor() as i32
                } else {
                    field - <$t>::EXP_BIAS
                }
            }

            fn mul_add(&self, a: &$t, b: &$t) -> $t {
                <$t>::mul_add(*self, *a, *b)
            }

            fn is_finite(&self) -> bool {
                <$t>::is_finite(*self)
            }

            #[inline]
            fn mul_pow2(&self, e: i32) -> $t {
                if e == 0 {
                    return *self;
                }
                // In steps that cannot overflow the factor itself, each factor 2^step built
                // from its exponent field (a normal number for |step| ≤ 100).
                let (mut x, mut e) = (*self, e);
                while e != 0 {
                    let step = e.clamp(-100, 100);
                    let field = (step + <$t>::EXP_BIAS) as $bits;
                    x *= <$t>::from_bits(field << <$t>::EXP_SHIFT);
                    e -= step;
                }
                x
            }
        }
    };
}

float_scalar!(f64, u64, "f64");
float_scalar!(f32, u32, "f32");

/// A float mode: a float the solver computes with that an interval can be made of.
pub trait FloatMode: Scalar + Float {}

impl FloatMode for f32 {}
impl FloatMode for f64 {}

impl<F: FloatMode> Scalar for Interval<F> {
    const NAME: &'static str = "interval";
    const ROUNDOFF: f64 = F::ROUNDOFF;
    type Twin = Interval<F>;

    fn twin(&self) -> Interval<F> {
        *self
    }

    fn width(&self) -> f64 {
        (self.hi.to_f64_value() - self.lo.to_f64_value()).next_up()
    }

    fn from_exact(x: &Exact) -> Interval<F> {
        let v = F::from_exact(x);
        // A point only when the float is exactly the value (not merely its shortest decimal).
        let exact = match x.small_ratio() {
            // r = n/d rounded; its residual r·d − n is an f64 exactly (a correctly rounded
            // quotient's remainder is), so the fused multiply-add gives it without rounding.
            Some((n, d)) => {
                let r = n as f64 / d as f64;
                r.mul_add(d as f64, -(n as f64)) == 0.0 && v.to_f64_value() == r
            }
            None => x.is_rational() && Exact::from_f64(v.to_f64_value()).is_some_and(|f| f == *x),
        };
        if exact {
            Interval::point(v)
        } else {
            Interval::widened(v, v)
        }
    }

    fn from_i64(n: i64) -> Interval<F> {
        Interval::point(F::from_i64(n))
    }

    /// The sign of the midpoint: the branch the plain float solver most likely takes. Where
    /// the interval contains zero the decision is not certain; see [`Interval::contains_zero`].
    fn sign(&self) -> Ordering {
        if self.lo > F::zero() {
            Ordering::Greater
        } else if self.hi < F::zero() {
            Ordering::Less
        } else if self.lo == F::zero() && self.hi == F::zero() {
            Ordering::Equal
        } else {
            self.mid().partial_cmp(&0.0).unwrap_or(Ordering::Equal)
        }
    }

    fn sqrt(&self) -> Result<Interval<F>, ArithError> {
        if self.hi < F::zero() {
            return Err(ArithError::NegativeSqrt);
        }
        let lo = self.lo.max_of(F::zero());
        Ok(Interval {
            lo: lo.raw_sqrt().down().max_of(F::zero()),
            hi: self.hi.raw_sqrt().up(),
        })
    }

    fn checked_div(&self, o: &Interval<F>) -> Result<Interval<F>, ArithError> {
        if o.contains_zero() {
            return Err(ArithError::DivisionByZero);
        }
        Ok(Interval::hull([
            self.lo.raw_div(o.lo),
            self.lo.raw_div(o.hi),
            self.hi.raw_div(o.lo),
            self.hi.raw_div(o.hi),
        ]))
    }

    fn cos_sin_deg(degrees: &Exact) -> Result<(Interval<F>, Interval<F>), NoExactForm> {
        let (c, s) = F::cos_sin_deg(degrees)?;
        let wide = |x: F| {
            if x == F::zero() || x == F::from_i64(1) || x == F::from_i64(-1) {
                // Multiples of 90° are reduced exactly before the float sine is taken.
                Interval::point(x)
            } else {
                Interval {
                    lo: x.down().down(),
                    hi: x.up().up(),
                }
            }
        };
        Ok((wide(c), wide(s)))
    }

    fn to_f64(&self) -> f64 {
        self.mid()
    }

    fn exponent2(&self) -> i32 {
        F::exponent2(&self.hi.max_of(-self.lo))
    }

    fn mul_add(&self, a: &Interval<F>, b: &Interval<F>) -> Interval<F> {
        // Two rounded operations enclose the fused one.
        *self * *a + *b
    }

    fn mul_pow2(&self, e: i32) -> Interval<F> {
        let (lo, hi) = (self.lo.mul_pow2(e), self.hi.mul_pow2(e));
        // Scaling by a power of two is exact where the result is a normal float (or the
        // end was zero); a subnormal, zero or infinite result was rounded, and is widened.
        let exact = |from: F, to: F| to.is_normal_value() || from == F::zero();
        if exact(self.lo, lo) && exact(self.hi, hi) {
            Interval { lo, hi }
        } else {
            Interval::widened(lo, hi)
        }
    }

    fn is_finite(&self) -> bool {
        self.lo.is_finite() && self.hi.is_finite()
    }
}

impl Interval<f64> {
    /// An exact value's enclosure, rounded outward; for a float its value as a point (the
    /// shading that uses it runs in exact mode, where every channel is enclosed).
    pub fn from_exact_scalar<S: Scalar>(x: &S) -> Interval<f64> {
        match x.as_exact() {
            Some(e) => Interval::from_exact(e),
            None => {
                let v = x.to_f64();
                Interval { lo: v, hi: v }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The machine-integer path of quarter_turns gives what the big rationals give, on
    /// angles of every sign, near every half-way case and with large denominators.
    #[test]
    fn quarter_turns_in_machine_integers_is_the_big_rationals() {
        let mut rng = crate::rng::SplitMix64::new(20261225);
        let dens = [
            1i64,
            2,
            3,
            4,
            5,
            7,
            8,
            10,
            16,
            90,
            100,
            180,
            1000,
            1 << 20,
            (1 << 40) + 7,
        ];
        for k in 0..200_000 {
            let d = dens[k % dens.len()];
            let span = 4000i64.saturating_mul(d).min(1 << 52);
            let n = (rng.next_u64() % (2 * span as u64 + 1)) as i64 - span;
            // Every tenth near a half-way case, 45·(2m + 1)·d ± 1.
            let n = if k % 10 == 0 {
                45 * d * (2 * (n % 9) + 1) + (k as i64 % 3 - 1)
            } else {
                n
            };
            let q = Rational::new(n.into(), d.into());
            let fast = quarter_turns(&Exact::from(q.clone()));
            let big = quarter_turns_of(&q);
            assert_eq!(fast.0, big.0, "{n}/{d}");
            assert_eq!(fast.1.to_bits(), big.1.to_bits(), "{n}/{d}");
        }
    }
}
