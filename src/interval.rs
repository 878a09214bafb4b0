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
    fn down(self) -> Self;
    fn up(self) -> Self;
    fn max_of(self, o: Self) -> Self;
    fn zero() -> Self;
    fn raw_sqrt(self) -> Self;
    fn raw_div(self, o: Self) -> Self;
    fn to_f64_value(self) -> f64;
    /// The largest finite value.
    fn max_finite() -> Self;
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
    pub lo: F,
    pub hi: F,
}

impl<F: Float> Interval<F> {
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
