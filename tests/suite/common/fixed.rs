//! An independent high-precision evaluator for the expected values of the exact tests.
//!
//! It shares no code with `raysteps::exact`: it reads the plain text form (numbers,
//! `+ - * / ^`, parentheses, `sqrt`) and evaluates it in fixed point with
//! 2^-`FRACTION_BITS` resolution on plain `BigInt`s, each operation rounding down. Its
//! error after a few dozen operations is far below 1e-100, so agreement to 1e-60 is a
//! meaningful check of the exact code's value, its printed form and its decimals.
#![allow(dead_code)]

use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};

pub const FRACTION_BITS: u32 = 512;

/// A fixed-point value v · 2^-FRACTION_BITS.
#[derive(Clone, Debug)]
pub struct Fixed(pub BigInt);

impl Fixed {
    fn one() -> BigInt {
        BigInt::one() << FRACTION_BITS
    }

    fn from_int(n: BigInt) -> Fixed {
        Fixed(n << FRACTION_BITS)
    }

    fn mul(&self, o: &Fixed) -> Fixed {
        Fixed((&self.0 * &o.0) >> FRACTION_BITS)
    }

    fn div(&self, o: &Fixed) -> Fixed {
        assert!(
            !o.0.is_zero(),
            "division by zero in the reference evaluator"
        );
        Fixed((&self.0 << FRACTION_BITS) / &o.0)
    }

    fn sqrt(&self) -> Fixed {
        assert!(
            !self.0.is_negative(),
            "sqrt of a negative in the reference evaluator"
        );
        Fixed((&self.0 << FRACTION_BITS).sqrt())
    }

    /// |self − other| ≤ 10^-digits · max(1, |self|).
    pub fn close_to(&self, other: &Fixed, digits: u32) -> bool {
        let diff = (&self.0 - &other.0).abs();
        let scale = self.0.abs().max(Fixed::one());
        diff * num_traits::pow(BigInt::from(10), digits as usize) <= scale
    }

    /// The value as f64 (only for messages).
    pub fn approx(&self) -> f64 {
        let shift = self.0.bits().saturating_sub(60);
        let top: i64 = (&self.0 >> shift).try_into().unwrap_or(0);
        top as f64 * 2f64.powi(shift as i32 - FRACTION_BITS as i32)
    }

    /// The sign.
    pub fn signum(&self) -> i32 {
        if self.0.is_positive() {
            1
        } else if self.0.is_negative() {
            -1
        } else {
            0
        }
    }

    /// The value of a finite f64, exactly.
    pub fn from_f64(x: f64) -> Fixed {
        let bits = x.to_bits();
        let sign = if bits >> 63 == 1 { -1 } else { 1 };
        let exp = ((bits >> 52) & 0x7ff) as i32;
        let frac = bits & ((1 << 52) - 1);
        let (mantissa, e) = if exp == 0 {
            (frac, -1074)
        } else {
            (frac | (1 << 52), exp - 1075)
        };
        let m = BigInt::from(mantissa) * sign;
        let shift = e + FRACTION_BITS as i32;
        Fixed(if shift >= 0 {
            m << shift as u32
        } else {
            m >> (-shift) as u32
        })
    }
}

/// Evaluates the plain text form; panics on text it does not understand.
pub fn eval(text: &str) -> Fixed {
    let tokens: Vec<char> = text.chars().filter(|c| !c.is_whitespace()).collect();
    let mut p = 0;
    let v = expr(&tokens, &mut p);
    assert_eq!(p, tokens.len(), "trailing text in {text:?}");
    v
}

fn expr(t: &[char], p: &mut usize) -> Fixed {
    let mut v = term(t, p);
    while *p < t.len() && (t[*p] == '+' || t[*p] == '-') {
        let op = t[*p];
        *p += 1;
        let r = term(t, p);
        v = Fixed(if op == '+' { v.0 + r.0 } else { v.0 - r.0 });
    }
    v
}

fn term(t: &[char], p: &mut usize) -> Fixed {
    let mut v = unary(t, p);
    while *p < t.len() && (t[*p] == '*' || t[*p] == '/') {
        let op = t[*p];
        *p += 1;
        let r = unary(t, p);
        v = if op == '*' { v.mul(&r) } else { v.div(&r) };
    }
    v
}

fn unary(t: &[char], p: &mut usize) -> Fixed {
    if t[*p] == '-' {
        *p += 1;
        return Fixed(-unary(t, p).0);
    }
    let base = atom(t, p);
    if *p < t.len() && t[*p] == '^' {
        *p += 1;
        let neg = t[*p] == '-';
        if neg {
            *p += 1;
        }
        let start = *p;
        while *p < t.len() && t[*p].is_ascii_digit() {
            *p += 1;
        }
        let n: u32 = t[start..*p].iter().collect::<String>().parse().unwrap();
        let mut r = Fixed(Fixed::one());
        for _ in 0..n {
            r = r.mul(&base);
        }
        return if neg { Fixed(Fixed::one()).div(&r) } else { r };
    }
    base
}

fn atom(t: &[char], p: &mut usize) -> Fixed {
    if t[*p] == '(' {
        *p += 1;
        let v = expr(t, p);
        assert_eq!(t[*p], ')');
        *p += 1;
        return v;
    }
    if t[*p..].starts_with(&['s', 'q', 'r', 't', '(']) {
        *p += 5;
        let v = expr(t, p);
        assert_eq!(t[*p], ')');
        *p += 1;
        return v.sqrt();
    }
    let start = *p;
    while *p < t.len() && (t[*p].is_ascii_digit() || t[*p] == '.') {
        *p += 1;
    }
    let text: String = t[start..*p].iter().collect();
    let (int, frac) = text.split_once('.').unwrap_or((&text, ""));
    let mut v: BigInt = format!("{int}{frac}").parse().unwrap();
    let mut scale = BigInt::one();
    for _ in 0..frac.len() {
        scale *= 10;
    }
    if *p < t.len() && t[*p] == 'e' {
        *p += 1;
        let neg = t[*p] == '-';
        if neg || t[*p] == '+' {
            *p += 1;
        }
        let s = *p;
        while *p < t.len() && t[*p].is_ascii_digit() {
            *p += 1;
        }
        let e: usize = t[s..*p].iter().collect::<String>().parse().unwrap();
        let pow = num_traits::pow(BigInt::from(10), e);
        if neg {
            scale *= pow;
        } else {
            v *= pow;
        }
    }
    Fixed::from_int(v).div(&Fixed::from_int(scale))
}
