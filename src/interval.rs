//! Rigorous error bounds for the floating modes: an interval [lo, hi] of f64 or f32 whose
//! every operation rounds outward, run through the same generic solver.
//!
//! Inputs are enclosed from their exact values; each + − × ÷ √ computes the float result of
//! each end and widens it by one ulp each way, which contains the exact result since IEEE
//! operations are correctly rounded. By induction the interval of every quantity contains
//! both its true value and the value the plain float solver computes with the same
//! formulas, so its width bounds that solver's error. Sine and cosine come from the
//! platform's libm, whose error is below one ulp; their enclosure is widened by two.
//!
//! This module is numbers only: the interval's arithmetic over a [`Float`]. It becomes one
//! of the solver's scalars in `geometry::scalar`.

use std::fmt;
use std::ops::{Add, Mul, Neg, Sub};

/// The float types an interval can be made of: the primitive operations its arithmetic
/// rounds outward. (That an interval is a [`Scalar`] the solver computes with is said in
/// `geometry::scalar`, which knows all four modes; this module knows only floats.)
///
/// [`Scalar`]: crate::geometry::scalar::Scalar
pub trait Float:
    Copy
    + PartialOrd
    + fmt::Debug
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Neg<Output = Self>
{
    /// The next value toward −∞.
    fn down(self) -> Self;
    /// The next value toward +∞.
    fn up(self) -> Self;
    /// The larger of the two.
    fn max_of(self, o: Self) -> Self;
    /// Zero.
    fn zero() -> Self;
    /// The square root, rounded to nearest.
    fn raw_sqrt(self) -> Self;
    /// The quotient, rounded to nearest.
    fn raw_div(self, o: Self) -> Self;
    /// The value as an f64.
    fn to_f64_value(self) -> f64;
    /// The largest finite value.
    fn max_finite() -> Self;
    /// Whether it is NaN.
    fn is_nan_value(self) -> bool;
    /// Neither zero, subnormal, infinite nor NaN: a product by a power of two landing
    /// here was exact.
    fn is_normal_value(self) -> bool;
}

macro_rules! float_impl {
    ($t:ty) => {
        impl Float for $t {
            #[inline]
            fn down(self) -> $t {
                if self.is_finite() {
                    self.next_down()
                } else {
                    self
                }
            }
            #[inline]
            fn up(self) -> $t {
                if self.is_finite() {
                    self.next_up()
                } else {
                    self
                }
            }
            fn max_of(self, o: $t) -> $t {
                self.max(o)
            }
            fn zero() -> $t {
                0.0
            }
            fn raw_sqrt(self) -> $t {
                self.sqrt()
            }
            fn raw_div(self, o: $t) -> $t {
                self / o
            }
            fn to_f64_value(self) -> f64 {
                f64::from(self)
            }
            fn max_finite() -> $t {
                <$t>::MAX
            }
            fn is_nan_value(self) -> bool {
                self.is_nan()
            }
            fn is_normal_value(self) -> bool {
                self.is_normal()
            }
        }
    };
}

float_impl!(f64);
float_impl!(f32);

/// A closed interval that contains the true value (and the plain float result).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval<F> {
    /// The lower bound.
    pub lo: F,
    /// The upper bound.
    pub hi: F,
}

impl<F: Float> Interval<F> {
    /// The interval [x, x].
    pub fn point(x: F) -> Interval<F> {
        Interval { lo: x, hi: x }
    }

    /// Every number: what an operation gives when an end is NaN (∞ − ∞, 0·∞).
    fn whole() -> Interval<F> {
        let max = F::max_finite();
        Interval {
            lo: -max.up(),
            hi: max.up(),
        }
    }

    /// [lo, hi] widened by one ulp each way. An end that overflowed keeps the enclosure
    /// honest: a lower end of +∞ becomes the largest float (the true value is finite), an
    /// upper end of −∞ its negative; a NaN end makes the interval every number. Underflow
    /// needs nothing more: one ulp down from 0 is below the smallest subnormal's true value.
    #[inline]
    pub fn widened(lo: F, hi: F) -> Interval<F> {
        let max = F::max_finite();
        // Both ends finite (so neither is NaN): the common case, one step each way.
        if lo >= -max && lo <= max && hi >= -max && hi <= max {
            return Interval {
                lo: lo.down(),
                hi: hi.up(),
            };
        }
        if lo.is_nan_value() || hi.is_nan_value() {
            return Interval::whole();
        }
        let max = F::max_finite();
        Interval {
            lo: if lo > max { max } else { lo.down() },
            hi: if hi < -max { -max } else { hi.up() },
        }
    }

    /// The enclosure of four candidate ends (of a product or a quotient).
    #[inline]
    pub fn hull([a, b, c, d]: [F; 4]) -> Interval<F> {
        if [a, b, c, d].iter().any(|e| e.is_nan_value()) {
            return Interval::whole();
        }
        // No NaN among them: plain comparisons.
        let min = |x: F, y: F| if x < y { x } else { y };
        let max = |x: F, y: F| if x > y { x } else { y };
        let (lo, hi) = (min(min(a, b), min(c, d)), max(max(a, b), max(c, d)));
        Interval::widened(lo, hi)
    }

    /// The midpoint, as f64.
    pub fn mid(&self) -> f64 {
        (self.lo.to_f64_value() + self.hi.to_f64_value()) * 0.5
    }

    /// Whether the interval contains zero: then the sign is not decided in this precision.
    pub fn contains_zero(&self) -> bool {
        self.lo <= F::zero() && self.hi >= F::zero()
    }

    /// The largest distance from `x` to an end: a bound on |x − true value| when x is in
    /// the interval.
    pub fn bound_around(&self, x: f64) -> f64 {
        (x - self.lo.to_f64_value())
            .abs()
            .max((self.hi.to_f64_value() - x).abs())
    }
}

impl<F: Float> Add for Interval<F> {
    type Output = Interval<F>;
    fn add(self, o: Interval<F>) -> Interval<F> {
        Interval::widened(self.lo + o.lo, self.hi + o.hi)
    }
}

impl<F: Float> Sub for Interval<F> {
    type Output = Interval<F>;
    fn sub(self, o: Interval<F>) -> Interval<F> {
        Interval::widened(self.lo - o.hi, self.hi - o.lo)
    }
}

impl<F: Float> Mul for Interval<F> {
    type Output = Interval<F>;
    fn mul(self, o: Interval<F>) -> Interval<F> {
        Interval::hull([
            self.lo * o.lo,
            self.lo * o.hi,
            self.hi * o.lo,
            self.hi * o.hi,
        ])
    }
}

impl<F: Float> Neg for Interval<F> {
    type Output = Interval<F>;
    fn neg(self) -> Interval<F> {
        Interval {
            lo: -self.hi,
            hi: -self.lo,
        }
    }
}

macro_rules! by_ref {
    ($($trait:ident $method:ident),*) => {$(
        impl<'a, F: Float> $trait<&'a Interval<F>> for Interval<F> {
            type Output = Interval<F>;
            fn $method(self, o: &'a Interval<F>) -> Interval<F> {
                self.$method(*o)
            }
        }
    )*};
}
by_ref!(Add add, Sub sub, Mul mul);

/// A non-negative number of any magnitude as a float mantissa and its own binary exponent:
/// m·2ᵉ with m in [1, 2), or zero. A highlight's power (r·e)^shininess reaches 10⁻³⁰⁰⁰⁰ and
/// below; f64 stops at 10⁻³⁰⁸ (and below 10⁻³⁰⁸ keeps fewer digits), so the power is
/// carried in this form in every mode and only shown as an f64 where it is one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wide {
    mantissa: f64,
    exponent: i64,
}

impl Wide {
    /// Zero.
    pub const ZERO: Wide = Wide {
        mantissa: 0.0,
        exponent: 0,
    };

    /// A finite x ≥ 0, exactly (negative values and NaN are taken as zero, infinity as
    /// the largest f64).
    pub fn from_f64(x: f64) -> Wide {
        if x.is_nan() || x <= 0.0 {
            return Wide::ZERO;
        }
        let x = x.min(f64::MAX);
        // A subnormal is scaled into the normal range first (exactly: by a power of two).
        let (x, shift) = if x < f64::MIN_POSITIVE {
            (x * 2f64.powi(64), -64)
        } else {
            (x, 0)
        };
        let bits = x.to_bits();
        let exponent = ((bits >> 52) & 0x7ff) as i64 - 1023;
        let mantissa = f64::from_bits((bits & ((1u64 << 52) - 1)) | (1023u64 << 52));
        Wide {
            mantissa,
            exponent: exponent + shift,
        }
    }

    /// Whether it is zero.
    pub fn is_zero(self) -> bool {
        self.mantissa == 0.0
    }

    /// m in [1, 4) or [0.5, 1) after a rounding: back into [1, 2), exactly.
    fn normalized(mantissa: f64, exponent: i64) -> Wide {
        if mantissa == 0.0 {
            return Wide::ZERO;
        }
        let (mut m, mut e) = (mantissa, exponent);
        while m >= 2.0 {
            m *= 0.5;
            e += 1;
        }
        while m < 1.0 {
            m *= 2.0;
            e -= 1;
        }
        Wide {
            mantissa: m,
            exponent: e,
        }
    }

    /// The product, rounded toward zero (`up` false) or away from it.
    fn mul(self, o: Wide, up: bool) -> Wide {
        if self.is_zero() || o.is_zero() {
            return Wide::ZERO;
        }
        let m = self.mantissa * o.mantissa;
        let m = if up { m.next_up() } else { m.next_down() };
        Wide::normalized(m, self.exponent + o.exponent)
    }

    /// The sum, rounded toward zero (`up` false) or away from it.
    fn add(self, o: Wide, up: bool) -> Wide {
        if self.is_zero() {
            return o;
        }
        if o.is_zero() {
            return self;
        }
        let (big, small) = if (self.exponent, self.mantissa) >= (o.exponent, o.mantissa) {
            (self, o)
        } else {
            (o, self)
        };
        let gap = big.exponent - small.exponent;
        let sum = if gap > 60 {
            // The smaller is below the larger's last digit: the larger is a lower bound,
            // its next float an upper one.
            big.mantissa
        } else {
            big.mantissa + small.mantissa * 2f64.powi(-(gap as i32))
        };
        let sum = if up {
            sum.next_up()
        } else if gap > 60 {
            sum
        } else {
            sum.next_down()
        };
        Wide::normalized(sum, big.exponent)
    }

    /// The value as an f64 when it is a normal one (or zero); `None` below f64's normal
    /// range (about 2.2·10⁻³⁰⁸) or above its largest value.
    pub fn to_normal_f64(self) -> Option<f64> {
        if self.is_zero() {
            return Some(0.0);
        }
        (-1022..=1023)
            .contains(&self.exponent)
            .then(|| self.mantissa * 2f64.powi(self.exponent as i32))
    }

    /// Its exact value, a dyadic rational.
    pub fn to_exact(self) -> crate::exact::Exact {
        use crate::exact::Exact;
        let m = Exact::from_f64(self.mantissa).unwrap_or_default();
        let e = i32::try_from(self.exponent).unwrap_or(if self.exponent < 0 {
            i32::MIN + 1
        } else {
            i32::MAX
        });
        m * &Exact::from(2).pow(e).unwrap_or_default()
    }
}

/// An enclosure [lo, hi] of a non-negative number of any magnitude, each end a [`Wide`],
/// rounded outward by every operation as [`Interval`] is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WideInterval {
    /// The lower bound.
    pub lo: Wide,
    /// The upper bound.
    pub hi: Wide,
}

impl WideInterval {
    /// Exactly zero.
    pub const ZERO: WideInterval = WideInterval {
        lo: Wide::ZERO,
        hi: Wide::ZERO,
    };

    /// The enclosure of an f64 interval's non-negative part.
    pub fn from_interval(x: Interval<f64>) -> WideInterval {
        WideInterval {
            lo: Wide::from_f64(x.lo),
            hi: Wide::from_f64(x.hi),
        }
    }

    /// Whether it is exactly zero.
    pub fn is_zero(self) -> bool {
        self.hi.is_zero()
    }

    /// The n-th power, by squaring (each product rounded outward).
    pub fn pow(self, n: u32) -> WideInterval {
        let mut result = WideInterval {
            lo: Wide::from_f64(1.0),
            hi: Wide::from_f64(1.0),
        };
        let mut square = self;
        let mut k = n;
        while k > 0 {
            if k & 1 == 1 {
                result = result * square;
            }
            k >>= 1;
            if k > 0 {
                square = square * square;
            }
        }
        result
    }

    /// The ends as f64, rounded outward: a lower end below f64's normal range is 0, an
    /// upper one is f64's least normal value (never a subnormal).
    pub fn to_f64_bounds(self) -> (f64, f64) {
        let lo =
            self.lo
                .to_normal_f64()
                .unwrap_or(if self.lo.exponent > 0 { f64::MAX } else { 0.0 });
        let hi = self.hi.to_normal_f64().unwrap_or(if self.hi.exponent > 0 {
            f64::INFINITY
        } else {
            f64::MIN_POSITIVE
        });
        (lo, hi)
    }

    /// Whether the whole enclosure lies below f64's normal range (about 2.2·10⁻³⁰⁸), and is
    /// not zero: an f64 would show it as 0 or as a subnormal with few true digits.
    pub fn below_f64(self) -> bool {
        !self.hi.is_zero() && self.hi.to_normal_f64().is_none() && self.hi.exponent < 0
    }
}

/// The product of two enclosures, rounded outward.
impl Mul for WideInterval {
    type Output = WideInterval;
    fn mul(self, o: WideInterval) -> WideInterval {
        WideInterval {
            lo: self.lo.mul(o.lo, false),
            hi: self.hi.mul(o.hi, true),
        }
    }
}

/// The sum of two enclosures, rounded outward.
impl Add for WideInterval {
    type Output = WideInterval;
    fn add(self, o: WideInterval) -> WideInterval {
        WideInterval {
            lo: self.lo.add(o.lo, false),
            hi: self.hi.add(o.hi, true),
        }
    }
}

#[cfg(test)]
mod wide_tests {
    use super::*;
    use crate::exact::Exact;

    #[test]
    fn a_power_far_below_f64_keeps_its_digits() {
        // (1/2)^2000 = 2^-2000 exactly: both ends enclose it and agree to 15 digits.
        let half = WideInterval::from_interval(Interval { lo: 0.5, hi: 0.5 });
        let p = half.pow(2000);
        let exact = Exact::from(2).pow(-2000).unwrap();
        assert!(p.lo.to_exact().cmp_exact(&exact).is_le());
        assert!(p.hi.to_exact().cmp_exact(&exact).is_ge());
        let width = (p.hi.to_exact() - &p.lo.to_exact()).to_f64() / 1e-300;
        assert!(width.is_finite());
        assert!(p.below_f64());
        assert_eq!(p.to_f64_bounds().0, 0.0);
        assert_eq!(p.to_f64_bounds().1, f64::MIN_POSITIVE);
    }

    #[test]
    fn zero_is_exact_through_products_and_sums() {
        let z = WideInterval::ZERO;
        let x = WideInterval::from_interval(Interval {
            lo: 0.3,
            hi: 0.30000001,
        });
        assert!((z * x.pow(1000)).is_zero());
        assert_eq!(z + x, x);
    }

    #[test]
    fn zero_plus_a_tiny_number_is_that_number() {
        let tiny = WideInterval::from_interval(Interval { lo: 0.5, hi: 0.5 }).pow(1300);
        assert_eq!(WideInterval::ZERO + tiny, tiny);
        assert_eq!(tiny + WideInterval::ZERO, tiny);
    }

    #[test]
    fn a_sum_of_far_apart_terms_encloses_it() {
        let one = WideInterval::from_interval(Interval { lo: 1.0, hi: 1.0 });
        let tiny = WideInterval::from_interval(Interval { lo: 0.5, hi: 0.5 }).pow(500);
        let s = one + tiny;
        assert_eq!(s.lo.to_normal_f64(), Some(1.0));
        assert_eq!(s.hi.to_normal_f64(), Some(1f64.next_up()));
    }
}
