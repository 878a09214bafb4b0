//! The exact real number type: rationals and square roots, nested to any depth.
//!
//! An [`Exact`] is an element of a tower of quadratic fields
//! Q ⊂ Q(g₁) ⊂ Q(g₁, g₂) ⊂ … ⊂ Q(g₁, …, gₙ), where each generator gᵢ is the positive
//! square root of a radicand that lives in the field below it and is *not* a square there.
//! Because every step of the tower has degree exactly two, the 2ⁿ products of distinct
//! generators form a basis, and a number is stored as its 2ⁿ rational coordinates in that
//! basis (index bit i set ⇔ the basis monomial contains gᵢ). A number has one
//! representation in its tower: zero is all coordinates zero, equality is coordinate
//! equality, and the sign follows from exact rational arithmetic (see `arith`).
//!
//! Generators are of two kinds, always in this order in a tower:
//! - *flat*: √p for a prime p, sorted by p (the square roots of distinct primes are linearly
//!   independent, so √6 is stored as √2·√3 and printed as √6);
//! - *nested*: √r for r in the field below, sorted by nesting depth, then by value.
//!
//! This module owns the type, its public API and operator impls. It does not own the
//! tower bookkeeping (`canonical`), the field arithmetic on coordinates (`arith`), text
//! (`parse`, `print`) or angles (`trig`).

mod arith;
mod canonical;
mod parse;
mod print;
mod trig;

use std::cmp::Ordering;
use std::fmt;
use std::iter::{Product, Sum};
use std::ops::{Add, Div, Mul, Neg, Sub};
use std::sync::Arc;

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Zero};

pub use parse::ParseError;
pub use print::Decimal;
pub use trig::NoExactForm;

/// Arbitrary-size rational, the coordinates of every exact number.
pub type Rational = BigRational;

/// An exact real number: a rational, or a combination of (nested) square roots with rational
/// coefficients. See the module documentation for the representation.
#[derive(Clone)]
pub struct Exact {
    tower: Tower,
    /// `1 << tower.len()` coordinates; index bit i set ⇔ the basis monomial contains gᵢ.
    coeffs: Vec<Rational>,
}

/// Why an arithmetic operation could not produce a value (shared by every [`crate::geometry::scalar::Scalar`]).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ArithError {
    /// √x was asked of a negative x.
    NegativeSqrt,
    /// x / 0.
    DivisionByZero,
    /// The value would exceed the documented size budget (see [`Exact::MAX_RADICAND_BITS`]).
    TooLarge(&'static str),
}

/// What ran past the exact engine's limits ([`ArithError::TooLarge`]), in the messages'
/// language.
pub fn too_large_text(what: &str) -> String {
    match what {
        "the work this value asks" => tr!("the work this value asks"),
        "a field of more than 16 square roots" => tr!("a field of more than 16 square roots"),
        "a radicand" => tr!("a radicand"),
        "a number with this many nested square roots" => {
            tr!("a number with this many nested square roots")
        }
        "a radicand with this many distinct prime factors" => {
            tr!("a radicand with this many distinct prime factors")
        }
        "a radicand with large composite factors" => tr!("a radicand with large composite factors"),
        other => other.to_owned(),
    }
}

impl fmt::Display for ArithError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ArithError::NegativeSqrt => f.write_str(&tr!("square root of a negative number")),
            ArithError::DivisionByZero => f.write_str(&tr!("division by zero")),
            ArithError::TooLarge(what) => f.write_str(&tr!(
                "{what} is too large for exact arithmetic",
                what = too_large_text(what)
            )),
        }
    }
}

impl std::error::Error for ArithError {}

/// What exact arithmetic unwinds with when two numbers would meet in a field of more than
/// [`Exact::MAX_GENERATORS`] square roots. The operators (`+`, `−`, `×`) cannot return an
/// error by the [`crate::geometry::scalar::Scalar`] contract, so the limit is raised where the field is
/// merged, before its 2^n coordinates are allocated, and caught by [`within_limits`]
/// at every entry point of the library that computes on a problem's numbers.
struct FieldTooLarge;

/// Unwinds with [`FieldTooLarge`], without the panic hook's message.
pub(crate) fn field_too_large() -> ! {
    std::panic::resume_unwind(Box::new(FieldTooLarge))
}

/// What exact arithmetic unwinds with when one evaluation run by [`within_cpu_time`]
/// passes its CPU time.
struct OutOfTime;

thread_local! {
    /// The thread CPU time past which the evaluation under way stops (see
    /// [`within_cpu_time`]); none outside one.
    static DEADLINE: std::cell::Cell<Option<std::time::Duration>> =
        const { std::cell::Cell::new(None) };
}

/// Runs `f` with at most `limit` of this thread's CPU time for its exact arithmetic:
/// past it, the next large product unwinds and this returns [`ArithError::TooLarge`]
/// (a field past its square roots likewise, as [`within_limits`]). One student's answer
/// `(1 + √2 + … + √47)^64` is then judged too large, and the others are judged.
pub fn within_cpu_time<T>(
    limit: std::time::Duration,
    f: impl FnOnce() -> T,
) -> Result<T, ArithError> {
    let outer = DEADLINE.get();
    let deadline = crate::limits::thread_cpu_time() + limit;
    DEADLINE.set(Some(outer.map_or(deadline, |o| o.min(deadline))));
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(f));
    DEADLINE.set(outer);
    result.map_err(|payload| {
        if payload.is::<OutOfTime>() {
            ArithError::TooLarge("the work this value asks")
        } else if payload.is::<FieldTooLarge>() {
            ArithError::TooLarge("a field of more than 16 square roots")
        } else {
            std::panic::resume_unwind(payload)
        }
    })
}

/// Unwinds with [`OutOfTime`] when the evaluation under way has spent its CPU time. Called
/// before products large enough that reading the clock costs nothing beside them.
pub(crate) fn check_deadline() {
    if let Some(deadline) = DEADLINE.get()
        && crate::limits::thread_cpu_time() > deadline
    {
        std::panic::resume_unwind(Box::new(OutOfTime))
    }
}

/// Runs `f`, turning a field grown past [`Exact::MAX_GENERATORS`] into
/// [`ArithError::TooLarge`]; any other panic goes on unwinding.
pub fn within_limits<T>(f: impl FnOnce() -> T) -> Result<T, ArithError> {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).map_err(|payload| {
        if payload.is::<FieldTooLarge>() {
            ArithError::TooLarge("a field of more than 16 square roots")
        } else {
            std::panic::resume_unwind(payload)
        }
    })
}

/// The generators of a tower, bottom first. `None` is the field Q itself.
#[derive(Clone, Default)]
pub(crate) struct Tower(Option<Arc<[Generator]>>);

/// One step of a tower: g = √radicand, with radicand > 0 not a square in the field below.
#[derive(Clone, Debug)]
pub(crate) struct Generator {
    kind: GenKind,
    /// 1 for √p; 1 + the deepest generator its radicand uses, for a nested root.
    depth: u32,
    /// The generator's value, the sort key among nested generators of one depth.
    approx: f64,
}

#[derive(Clone, Debug, PartialEq)]
pub(crate) enum GenKind {
    /// √p, p prime.
    Prime(BigInt),
    /// √r, with r's coordinates in the tower below this generator (`1 << index` of them).
    Nested(Vec<Rational>),
}

impl Generator {
    fn same(&self, other: &Generator) -> bool {
        self.kind == other.kind
    }
}

impl Tower {
    fn from_gens(gens: Vec<Generator>) -> Tower {
        if gens.is_empty() {
            Tower(None)
        } else {
            Tower(Some(gens.into()))
        }
    }

    pub(crate) fn gens(&self) -> &[Generator] {
        self.0.as_deref().unwrap_or(&[])
    }

    fn len(&self) -> usize {
        self.gens().len()
    }

    /// Same generators, in the same order: then coordinates can be compared directly.
    fn same(&self, other: &Tower) -> bool {
        match (&self.0, &other.0) {
            (None, None) => true,
            (Some(a), Some(b)) => {
                Arc::ptr_eq(a, b)
                    || (a.len() == b.len() && a.iter().zip(b.iter()).all(|(x, y)| x.same(y)))
            }
            _ => false,
        }
    }
}

impl Exact {
    /// The budget on the size of a radicand's integer part, in bits: past it, `sqrt`
    /// answers [`ArithError::TooLarge`] instead of trying to factor it.
    pub const MAX_RADICAND_BITS: u64 = 4096;

    /// The most square roots one number's field may hold (2^16 coordinates): past it,
    /// `sqrt` answers [`ArithError::TooLarge`], and an operation whose operands' fields
    /// would merge past it unwinds to the nearest [`within_limits`].
    pub const MAX_GENERATORS: usize = 16;

    /// The exact value of a finite float (every f64 is a dyadic rational); `None` for
    /// infinities and NaN.
    pub fn from_f64(x: f64) -> Option<Exact> {
        BigRational::from_float(x).map(Exact::from)
    }

    /// 0.
    pub fn zero() -> Exact {
        Exact::from(Rational::zero())
    }

    /// 1.
    pub fn one() -> Exact {
        Exact::from(Rational::one())
    }

    /// n / d. Panics if d is zero, like integer division.
    pub fn ratio(n: i64, d: i64) -> Exact {
        Exact::from(Rational::new(n.into(), d.into()))
    }

    fn from_parts(tower: Tower, coeffs: Vec<Rational>) -> Exact {
        debug_assert_eq!(coeffs.len(), 1 << tower.len());
        Exact { tower, coeffs }
    }

    /// Exactly zero.
    pub fn is_zero(&self) -> bool {
        self.coeffs.iter().all(Zero::is_zero)
    }

    /// The sign, decided exactly: `Less` for a negative number, `Equal` for zero.
    pub fn sign(&self) -> Ordering {
        arith::sign(self.tower.gens(), &self.coeffs)
    }

    /// Whether the number is rational (no square root left after simplification).
    pub fn is_rational(&self) -> bool {
        self.to_rational().is_some()
    }

    /// The number as a rational, if it is one.
    pub fn to_rational(&self) -> Option<&Rational> {
        (self.tower.len() == 0).then(|| &self.coeffs[0])
    }

    /// The value as n/d (d > 0, reduced) when it is rational and both are within 2^53 in
    /// magnitude: each is then an f64 exactly, and one IEEE division of them is the value
    /// correctly rounded (a decimal of an obj file, at once).
    pub(crate) fn small_ratio(&self) -> Option<(i64, i64)> {
        const EXACT_IN_F64: u64 = 1 << 53;
        let q = self.to_rational()?;
        use num_traits::ToPrimitive;
        let (n, d) = (q.numer().to_i64()?, q.denom().to_i64()?);
        (n.unsigned_abs() <= EXACT_IN_F64 && d.unsigned_abs() <= EXACT_IN_F64).then_some((n, d))
    }

    /// |x|.
    pub fn abs(&self) -> Exact {
        if self.sign() == Ordering::Less {
            -self
        } else {
            self.clone()
        }
    }

    /// 1 / x, or `DivisionByZero`.
    pub fn recip(&self) -> Result<Exact, ArithError> {
        if self.is_zero() {
            return Err(ArithError::DivisionByZero);
        }
        Ok(Exact::from_parts(
            self.tower.clone(),
            arith::inv(self.tower.gens(), &self.coeffs),
        ))
    }

    /// x / y, or `DivisionByZero`.
    pub fn checked_div(&self, rhs: &Exact) -> Result<Exact, ArithError> {
        Ok(self * &rhs.recip()?)
    }

    /// xⁿ for any integer n (x ≠ 0 when n < 0).
    pub fn pow(&self, n: i32) -> Result<Exact, ArithError> {
        let base = if n < 0 { self.recip()? } else { self.clone() };
        let mut result = Exact::one();
        let mut square = base;
        let mut e = n.unsigned_abs();
        while e > 0 {
            if e & 1 == 1 {
                result = &result * &square;
            }
            e >>= 1;
            if e > 0 {
                square = &square * &square;
            }
        }
        Ok(result)
    }

    /// The non-negative square root, simplified: square factors leave the radical
    /// (√8 = 2√2), a root that lies in the number's own field is found there
    /// (√(3 + 2√2) = 1 + √2), and a root that denests into simpler radicals does
    /// (√(2 + √3) = (√6 + √2)/2).
    pub fn sqrt(&self) -> Result<Exact, ArithError> {
        canonical::sqrt(self)
    }

    /// Exact three-way comparison.
    pub fn cmp_exact(&self, other: &Exact) -> Ordering {
        (self - other).sign()
    }

    /// The nearest f64 (correctly rounded for values in the normal range).
    pub fn to_f64(&self) -> f64 {
        print::to_f64(self)
    }

    /// The value correctly rounded to `digits` significant decimal digits (half away from
    /// zero), for any magnitude, including those outside the f64 range.
    pub fn to_decimal(&self, digits: usize) -> Decimal {
        print::to_decimal(self, digits)
    }

    /// Plain text that SymPy (and [`Exact::parse`]) read back as the same value:
    /// `3 - 2*sqrt(10)/5`, `sqrt(2 + sqrt(2))/2`.
    pub fn to_plain(&self) -> String {
        print::render(self, print::Style::Plain)
    }

    /// LaTeX math: `3 - \frac{2\sqrt{10}}{5}`.
    pub fn to_latex(&self) -> String {
        print::render(self, print::Style::Latex)
    }

    /// Text for a terminal: `3 − 2√10/5`, `√(2 + √2)/2`.
    pub fn to_unicode(&self) -> String {
        print::render(self, print::Style::Unicode)
    }

    /// Reads an integer, an exact decimal (`0.1`, `1e-7`), a fraction or a small
    /// expression with `+ - * / ^`, parentheses and `sqrt(…)`.
    pub fn parse(text: &str) -> Result<Exact, ParseError> {
        within_limits(|| parse::parse(text)).unwrap_or_else(|e| {
            Err(ParseError {
                column: 1,
                message: e.to_string(),
                too_large: true,
            })
        })
    }

    /// The value of an expression [`Exact::parse`] reads, in floating point, each
    /// operation rounded: for an input exact arithmetic refuses (a field of more than 16
    /// square roots) in a problem computed in f64.
    pub fn parse_f64(text: &str) -> Result<f64, ParseError> {
        parse::parse_f64(text)
    }

    /// The largest bit length of the numerators and denominators of its coordinates: the
    /// size of the number's text, roughly 0.3 digits per bit.
    pub fn max_bits(&self) -> u64 {
        self.coeffs
            .iter()
            .map(|c| c.numer().bits().max(c.denom().bits()))
            .max()
            .unwrap_or(0)
    }

    /// How many square roots the number's field is built from (0 for a rational): its
    /// cost, since a number has 2^n coordinates.
    pub fn field_size(&self) -> usize {
        self.tower.len()
    }

    /// Exact cosine and sine of an angle in degrees, for every multiple of 1.5° (which
    /// includes every multiple of 3°, 7.5°, 15°, 22.5°) and of its halves down to
    /// 1.5°/2⁶; other angles answer [`NoExactForm`], which says whether they have a form
    /// in square roots at all.
    pub fn cos_sin_deg(degrees: &Exact) -> Result<(Exact, Exact), NoExactForm> {
        trig::cos_sin_deg(degrees)
    }
}

impl From<Rational> for Exact {
    fn from(q: Rational) -> Exact {
        Exact::from_parts(Tower::default(), vec![q])
    }
}

impl From<BigInt> for Exact {
    fn from(n: BigInt) -> Exact {
        Exact::from(Rational::from_integer(n))
    }
}

impl From<i64> for Exact {
    fn from(n: i64) -> Exact {
        Exact::from(BigInt::from(n))
    }
}

impl From<i32> for Exact {
    fn from(n: i32) -> Exact {
        Exact::from(BigInt::from(n))
    }
}

impl Default for Exact {
    fn default() -> Exact {
        Exact::zero()
    }
}

impl PartialEq for Exact {
    fn eq(&self, other: &Exact) -> bool {
        let (_, a, b) = canonical::unify(self, other);
        a == b
    }
}

impl Eq for Exact {}

impl PartialOrd for Exact {
    fn partial_cmp(&self, other: &Exact) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Exact {
    fn cmp(&self, other: &Exact) -> Ordering {
        self.cmp_exact(other)
    }
}

impl fmt::Display for Exact {
    /// The plain form; `{:#}` gives the Unicode form.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if f.alternate() {
            f.write_str(&self.to_unicode())
        } else {
            f.write_str(&self.to_plain())
        }
    }
}

impl fmt::Debug for Exact {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Exact({})", self.to_plain())
    }
}

impl Neg for &Exact {
    type Output = Exact;
    fn neg(self) -> Exact {
        Exact::from_parts(self.tower.clone(), self.coeffs.iter().map(|c| -c).collect())
    }
}

impl Neg for Exact {
    type Output = Exact;
    fn neg(mut self) -> Exact {
        for c in &mut self.coeffs {
            *c = -std::mem::take(c);
        }
        self
    }
}

impl Add<&Exact> for &Exact {
    type Output = Exact;
    fn add(self, rhs: &Exact) -> Exact {
        if let (Some(p), Some(q)) = (self.to_rational(), rhs.to_rational()) {
            return Exact::from(p + q);
        }
        if rhs.is_zero() {
            return self.clone();
        }
        if self.is_zero() {
            return rhs.clone();
        }
        let (tower, a, b) = canonical::unify(self, rhs);
        let sum = a.iter().zip(b.iter()).map(|(x, y)| x + y).collect();
        canonical::shrink(Exact::from_parts(tower, sum))
    }
}

impl Sub<&Exact> for &Exact {
    type Output = Exact;
    fn sub(self, rhs: &Exact) -> Exact {
        if let (Some(p), Some(q)) = (self.to_rational(), rhs.to_rational()) {
            return Exact::from(p - q);
        }
        if rhs.is_zero() {
            return self.clone();
        }
        let (tower, a, b) = canonical::unify(self, rhs);
        let diff = a.iter().zip(b.iter()).map(|(x, y)| x - y).collect();
        canonical::shrink(Exact::from_parts(tower, diff))
    }
}

impl Mul<&Exact> for &Exact {
    type Output = Exact;
    fn mul(self, rhs: &Exact) -> Exact {
        // A rational factor scales the coordinates and keeps the tower: no merge needed.
        match (self.to_rational(), rhs.to_rational()) {
            (Some(p), Some(q)) => return Exact::from(p * q),
            (Some(k), None) | (None, Some(k)) => {
                if k.is_zero() {
                    return Exact::zero();
                }
                let other = if self.to_rational().is_some() {
                    rhs
                } else {
                    self
                };
                return Exact::from_parts(other.tower.clone(), arith::scale(&other.coeffs, k));
            }
            (None, None) => {}
        }
        let (tower, a, b) = canonical::unify(self, rhs);
        let product = arith::mul(tower.gens(), &a, &b);
        canonical::shrink(Exact::from_parts(tower, product))
    }
}

impl Div<&Exact> for &Exact {
    type Output = Exact;
    /// Panics on division by zero, as integer division does; see [`Exact::checked_div`].
    fn div(self, rhs: &Exact) -> Exact {
        match self.checked_div(rhs) {
            Ok(q) => q,
            Err(e) => panic!("{e}"),
        }
    }
}

/// The owned and mixed forms of each operator, all delegating to `&Exact op &Exact`.
macro_rules! forward_binop {
    ($($trait:ident $method:ident),*) => {$(
        impl $trait<Exact> for Exact {
            type Output = Exact;
            fn $method(self, rhs: Exact) -> Exact { (&self).$method(&rhs) }
        }
        impl $trait<&Exact> for Exact {
            type Output = Exact;
            fn $method(self, rhs: &Exact) -> Exact { (&self).$method(rhs) }
        }
        impl $trait<Exact> for &Exact {
            type Output = Exact;
            fn $method(self, rhs: Exact) -> Exact { self.$method(&rhs) }
        }
    )*};
}
forward_binop!(Add add, Sub sub, Mul mul, Div div);

impl Sum for Exact {
    fn sum<I: Iterator<Item = Exact>>(iter: I) -> Exact {
        iter.fold(Exact::zero(), |acc, x| acc + x)
    }
}

impl Product for Exact {
    fn product<I: Iterator<Item = Exact>>(iter: I) -> Exact {
        iter.fold(Exact::one(), |acc, x| acc * x)
    }
}
