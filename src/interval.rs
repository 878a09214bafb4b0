//! Rigorous error bounds for the floating modes: an interval [lo, hi] of f64 or f32 whose
//! every operation rounds outward, run through the same generic solver.
//!
//! Inputs are enclosed from their exact values; each + − × ÷ √ computes the float result of
//! each end and widens it by one ulp each way, which contains the exact result since IEEE
//! operations are correctly rounded. By induction the interval of every quantity contains
//! both its true value and the value the plain float solver computes with the same
//! formulas, so its width bounds that solver's error. Sine and cosine come from the
//! platform's libm, whose error is below one ulp; their enclosure is widened by two.

use std::cmp::Ordering;
use std::fmt;
use std::ops::{Add, Mul, Neg, Sub};

use crate::exact::{ArithError, Exact, NoExactForm};
use crate::geometry::scalar::Scalar;

/// The float types an interval can be made of.
pub trait Float: Scalar + Copy + PartialOrd + fmt::Debug {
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
    fn widened(lo: F, hi: F) -> Interval<F> {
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
    fn hull([a, b, c, d]: [F; 4]) -> Interval<F> {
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

impl<F: Float> Scalar for Interval<F> {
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
        if x.is_rational() && Exact::from_f64(v.to_f64_value()).is_some_and(|f| f == *x) {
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
