//! Reading exact numbers from text, as a problem file writes them.
//!
//! Grammar (whitespace allowed between tokens):
//! ```text
//! expr    := term (('+' | '-') term)*
//! term    := unary (('*' | '/') unary)*
//! unary   := ('+' | '-') unary | power
//! power   := atom ('^' ['+' | '-'] integer)?
//! atom    := number | 'sqrt' '(' expr ')' | '(' expr ')'
//! number  := digits ['.' digits] [('e' | 'E') ['+' | '-'] digits]   (or '.' digits …)
//! ```
//! Decimals are taken exactly (0.1 is 1/10, 1e-7 is 1/10⁷). Errors carry the 1-based
//! column of the offending character, so a problem file can point at it.

use std::fmt;

use num_bigint::BigInt;
use num_traits::{One, Zero};

use super::{ArithError, Exact, Rational};

/// Why a text is not an exact number, and where (1-based column, in characters).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ParseError {
    /// From 1, in characters.
    pub column: usize,
    /// The sentence.
    pub message: String,
    /// The text is a number, too large to read within the limits (more than 10,000
    /// digits, an exponent past its bound, a field of more than 16 square roots), rather
    /// than one that is not written as a number.
    pub too_large: bool,
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "column {}: {}", self.column, self.message)
    }
}

impl std::error::Error for ParseError {}

/// Limits that keep a hostile expression from exhausting time or memory.
const MAX_EXPONENT: u32 = 10_000;
const MAX_DIGITS: usize = 10_000;
const MAX_DEPTH: usize = 64;
/// The largest value an expression may build, in bits (about 10,000 digits): so that
/// whatever is read can be printed and read again.
const MAX_BITS: u64 = 33_220;

pub(super) fn parse(text: &str) -> Result<Exact, ParseError> {
    read::<Exact>(text)
}

/// The value of `text` in floating point, each operation rounded: the same grammar and
/// the same errors as [`parse`], for an input that exact arithmetic refuses (a field of
/// more than 16 square roots) in a problem asked in f64.
pub(super) fn parse_f64(text: &str) -> Result<f64, ParseError> {
    read::<f64>(text)
}

fn read<V: Value>(text: &str) -> Result<V, ParseError> {
    let mut p = Parser::<V> {
        chars: text.chars().collect(),
        pos: 0,
        depth: 0,
        value: std::marker::PhantomData,
    };
    p.skip_space();
    if p.at_end() {
        return Err(p.error_here(&tr!("expected a number, found nothing")));
    }
    let value = p.expr()?;
    p.skip_space();
    if !p.at_end() {
        return Err(p.error_here(&tr!("unexpected '{c}'", c = p.chars[p.pos])));
    }
    Ok(value)
}

/// What an expression is evaluated in: exact numbers, or f64.
trait Value:
    Sized
    + std::ops::Add<Output = Self>
    + std::ops::Sub<Output = Self>
    + std::ops::Mul<Output = Self>
    + std::ops::Neg<Output = Self>
{
    /// `digits` × 10^`exponent` (the digits of a decimal without its point).
    fn decimal(digits: &str, exponent: i64) -> Self;
    fn checked_div(&self, rhs: &Self) -> Result<Self, ArithError>;
    fn pow(&self, n: i32) -> Result<Self, ArithError>;
    fn sqrt(&self) -> Result<Self, ArithError>;
    /// Larger than any input may be (an exact number of more than 10,000 digits, a float
    /// past its range).
    fn too_large(&self) -> bool;
    /// `self^n` would be, before it is computed.
    fn power_too_large(&self, n: u32) -> bool;
}

impl Value for Exact {
    fn decimal(digits: &str, exponent: i64) -> Exact {
        let mantissa: BigInt = digits.parse().unwrap_or_else(|_| BigInt::zero());
        let ten = BigInt::from(10);
        let scale = num_traits::pow(ten, exponent.unsigned_abs() as usize);
        Exact::from(if exponent < 0 {
            Rational::new(mantissa, scale)
        } else {
            Rational::new(mantissa * scale, BigInt::one())
        })
    }

    fn checked_div(&self, rhs: &Exact) -> Result<Exact, ArithError> {
        Exact::checked_div(self, rhs)
    }

    fn pow(&self, n: i32) -> Result<Exact, ArithError> {
        Exact::pow(self, n)
    }

    fn sqrt(&self) -> Result<Exact, ArithError> {
        Exact::sqrt(self)
    }

    fn too_large(&self) -> bool {
        self.max_bits() > MAX_BITS
    }

    fn power_too_large(&self, n: u32) -> bool {
        self.max_bits().saturating_mul(u64::from(n)) > 2 * MAX_BITS
    }
}

impl Value for f64 {
    fn decimal(digits: &str, exponent: i64) -> f64 {
        // Rust reads a decimal correctly rounded.
        format!("{digits}e{exponent}").parse().unwrap_or(f64::NAN)
    }

    fn checked_div(&self, rhs: &f64) -> Result<f64, ArithError> {
        if *rhs == 0.0 {
            Err(ArithError::DivisionByZero)
        } else {
            Ok(self / rhs)
        }
    }

    fn pow(&self, n: i32) -> Result<f64, ArithError> {
        if *self == 0.0 && n < 0 {
            Err(ArithError::DivisionByZero)
        } else {
            Ok(self.powi(n))
        }
    }

    fn sqrt(&self) -> Result<f64, ArithError> {
        if *self < 0.0 {
            Err(ArithError::NegativeSqrt)
        } else {
            Ok(f64::sqrt(*self))
        }
    }

    fn too_large(&self) -> bool {
        !self.is_finite()
    }

    fn power_too_large(&self, _: u32) -> bool {
        false
    }
}

struct Parser<V> {
    chars: Vec<char>,
    pos: usize,
    depth: usize,
    value: std::marker::PhantomData<V>,
}

impl<V: Value> Parser<V> {
    fn at_end(&self) -> bool {
        self.pos >= self.chars.len()
    }

    fn peek(&self) -> Option<char> {
        self.chars.get(self.pos).copied()
    }

    fn skip_space(&mut self) {
        while self.peek().is_some_and(char::is_whitespace) {
            self.pos += 1;
        }
    }

    fn error_at(&self, pos: usize, message: &str) -> ParseError {
        ParseError {
            column: pos + 1,
            message: message.to_owned(),
            too_large: false,
        }
    }

    /// An error for a number too large to read (see [`ParseError::too_large`]).
    fn too_large_at(&self, pos: usize, message: &str) -> ParseError {
        ParseError {
            too_large: true,
            ..self.error_at(pos, message)
        }
    }

    fn error_here(&self, message: &str) -> ParseError {
        self.error_at(self.pos, message)
    }

    fn arith_error(&self, pos: usize, e: ArithError) -> ParseError {
        match e {
            ArithError::TooLarge(_) => self.too_large_at(pos, &e.to_string()),
            _ => self.error_at(pos, &e.to_string()),
        }
    }

    /// Consumes `c` (after whitespace) if it is next.
    fn eat(&mut self, c: char) -> bool {
        self.skip_space();
        if self.peek() == Some(c) {
            self.pos += 1;
            true
        } else {
            false
        }
    }

    fn nested<T>(
        &mut self,
        f: impl FnOnce(&mut Parser<V>) -> Result<T, ParseError>,
    ) -> Result<T, ParseError> {
        if self.depth >= MAX_DEPTH {
            return Err(self.error_here(&tr!(
                "expression nested deeper than {MAX_DEPTH} levels",
                MAX_DEPTH
            )));
        }
        self.depth += 1;
        let result = f(self);
        self.depth -= 1;
        result
    }

    /// The value, unless it is larger than any input may be.
    fn bounded(&self, at: usize, value: V) -> Result<V, ParseError> {
        if value.too_large() {
            Err(self.too_large_at(
                at,
                &tr!(
                    "this makes a number longer than {MAX_DIGITS} digits",
                    MAX_DIGITS
                ),
            ))
        } else {
            Ok(value)
        }
    }

    fn expr(&mut self) -> Result<V, ParseError> {
        let mut value = self.term()?;
        loop {
            let at = self.pos;
            if self.eat('+') {
                let rhs = self.term()?;
                value = self.bounded(at, value + rhs)?;
            } else if self.eat('-') {
                let rhs = self.term()?;
                value = self.bounded(at, value - rhs)?;
            } else {
                return Ok(value);
            }
        }
    }

    fn term(&mut self) -> Result<V, ParseError> {
        let mut value = self.unary()?;
        loop {
            let at = self.pos;
            if self.eat('*') {
                let rhs = self.unary()?;
                value = self.bounded(at, value * rhs)?;
            } else if self.eat('/') {
                self.skip_space();
                let at = self.pos;
                let divisor = self.unary()?;
                let quotient = value
                    .checked_div(&divisor)
                    .map_err(|e| self.arith_error(at, e))?;
                value = self.bounded(at, quotient)?;
            } else {
                return Ok(value);
            }
        }
    }

    fn unary(&mut self) -> Result<V, ParseError> {
        if self.eat('-') {
            return self.nested(|p| p.unary()).map(|v| -v);
        }
        if self.eat('+') {
            return self.nested(|p| p.unary());
        }
        self.power()
    }

    fn power(&mut self) -> Result<V, ParseError> {
        self.skip_space();
        let at = self.pos;
        let base = self.atom()?;
        if !self.eat('^') {
            return Ok(base);
        }
        let negative = if self.eat('-') {
            true
        } else {
            self.eat('+');
            false
        };
        self.skip_space();
        let start = self.pos;
        let n = self.exponent()?;
        let n = u32::try_from(n)
            .ok()
            .filter(|&n| n <= MAX_EXPONENT)
            .ok_or_else(|| {
                // Digits past the bound are a number too large, not a mistake of writing.
                self.too_large_at(
                    start,
                    &tr!(
                        "expected an integer exponent up to {MAX_EXPONENT}",
                        MAX_EXPONENT
                    ),
                )
            })?;
        let n = if negative { -(n as i32) } else { n as i32 };
        // Refuse before computing what could not be kept anyway.
        if base.power_too_large(n.unsigned_abs()) {
            return Err(self.too_large_at(
                at,
                &tr!(
                    "this power makes a number longer than {MAX_DIGITS} digits",
                    MAX_DIGITS
                ),
            ));
        }
        let value = base.pow(n).map_err(|e| self.arith_error(at, e))?;
        self.bounded(at, value)
    }

    /// An exponent: whole digits, or a tower of them read from the right as in
    /// mathematics (`10^10^10` is 10^(10^10)), its value saturated at `u64::MAX`, for the
    /// caller to refuse past its bound as a number too large.
    fn exponent(&mut self) -> Result<u64, ParseError> {
        self.skip_space();
        let start = self.pos;
        while self.peek().is_some_and(|c| c.is_ascii_digit()) {
            self.pos += 1;
        }
        if start == self.pos {
            return Err(self.error_at(
                start,
                &tr!(
                    "expected an integer exponent up to {MAX_EXPONENT}",
                    MAX_EXPONENT
                ),
            ));
        }
        let n = self.chars[start..self.pos].iter().fold(0u64, |n, c| {
            n.saturating_mul(10)
                .saturating_add(u64::from(*c as u8 - b'0'))
        });
        if !self.eat('^') {
            return Ok(n);
        }
        let m = self.nested(|p| p.exponent())?;
        Ok(n.checked_pow(u32::try_from(m).unwrap_or(u32::MAX))
            .unwrap_or(u64::MAX))
    }

    fn atom(&mut self) -> Result<V, ParseError> {
        self.skip_space();
        match self.peek() {
            Some(c) if c.is_ascii_digit() || c == '.' => self.number(),
            Some('(') => {
                self.pos += 1;
                let value = self.nested(|p| p.expr())?;
                if !self.eat(')') {
                    return Err(self.error_here(&tr!("expected ')'")));
                }
                Ok(value)
            }
            Some(c) if c.is_alphabetic() => {
                let start = self.pos;
                while self.peek().is_some_and(|c| c.is_alphanumeric() || c == '_') {
                    self.pos += 1;
                }
                let name: String = self.chars[start..self.pos].iter().collect();
                if name != "sqrt" {
                    return Err(self.error_at(
                        start,
                        &tr!("unknown name '{name}' (only sqrt(…) is known)", name),
                    ));
                }
                if !self.eat('(') {
                    return Err(self.error_here(&tr!("expected '(' after sqrt")));
                }
                self.skip_space();
                let inner_at = self.pos;
                let inner = self.nested(|p| p.expr())?;
                if !self.eat(')') {
                    return Err(self.error_here(&tr!("expected ')'")));
                }
                inner.sqrt().map_err(|e| self.arith_error(inner_at, e))
            }
            Some(c) => Err(self.error_here(&tr!("expected a number, found '{c}'", c))),
            None => Err(self.error_here(&tr!("expected a number, found the end"))),
        }
    }

    fn digits(&mut self) -> String {
        let start = self.pos;
        while self.peek().is_some_and(|c| c.is_ascii_digit()) {
            self.pos += 1;
        }
        self.chars[start..self.pos].iter().collect()
    }

    fn number(&mut self) -> Result<V, ParseError> {
        let start = self.pos;
        let int = self.digits();
        let frac = if self.peek() == Some('.') {
            self.pos += 1;
            self.digits()
        } else {
            String::new()
        };
        if int.is_empty() && frac.is_empty() {
            return Err(self.error_at(start, &tr!("expected digits")));
        }
        if int.len() + frac.len() > MAX_DIGITS {
            return Err(self.too_large_at(
                start,
                &tr!("a number longer than {MAX_DIGITS} digits", MAX_DIGITS),
            ));
        }
        let mut exponent: i64 = 0;
        if matches!(self.peek(), Some('e' | 'E')) {
            self.pos += 1;
            let negative = match self.peek() {
                Some('-') => {
                    self.pos += 1;
                    true
                }
                Some('+') => {
                    self.pos += 1;
                    false
                }
                _ => false,
            };
            let at = self.pos;
            let written = self.digits();
            let e: i64 = written
                .parse()
                .ok()
                .filter(|&e| e <= i64::from(MAX_EXPONENT))
                .ok_or_else(|| {
                    let message = tr!("expected an exponent up to {MAX_EXPONENT}", MAX_EXPONENT);
                    if written.is_empty() {
                        self.error_at(at, &message)
                    } else {
                        self.too_large_at(at, &message)
                    }
                })?;
            exponent = if negative { -e } else { e };
        }
        Ok(V::decimal(
            &format!("{int}{frac}"),
            exponent - frac.len() as i64,
        ))
    }
}
