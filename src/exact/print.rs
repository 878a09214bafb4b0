//! Exact numbers as text: plain (SymPy-readable), LaTeX and Unicode forms, and correctly
//! rounded decimals and f64.
//!
//! The written form follows the coordinates: one term per basis monomial, flat roots
//! merged into one radical (√2·√5 is written √10), terms that share nested roots grouped
//! ((1 + √2)·√(2 + √2)), the rational term first, then terms by increasing radicand.
//! Since a number has one set of coordinates in its canonical tower, equal numbers print
//! the same.
//!
//! Decimals and f64 come from rigorous rational interval enclosures, refined until both
//! ends round to the same result; a rational is rounded directly. So every digit printed
//! is right, at any magnitude (1e-400 included), and ties round half away from zero.

use std::collections::BTreeMap;
use std::fmt;

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, ToPrimitive, Zero};

use super::{Exact, GenKind, Generator, Rational};

/// The three written forms.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(super) enum Style {
    Plain,
    Latex,
    Unicode,
}

impl Style {
    fn root(self, inner: &str, simple: bool) -> String {
        match self {
            Style::Plain => format!("sqrt({inner})"),
            Style::Latex => format!("\\sqrt{{{inner}}}"),
            Style::Unicode if simple => format!("√{inner}"),
            Style::Unicode => format!("√({inner})"),
        }
    }

    fn minus(self) -> &'static str {
        match self {
            Style::Unicode => "−",
            _ => "-",
        }
    }
}

pub(super) fn render(x: &Exact, style: Style) -> String {
    render_coords(x.tower.gens(), &x.coeffs, style)
}

/// One term's magnitude: |c|·√flat·(nested roots), the sign kept apart for joining.
struct Piece {
    negative: bool,
    body: String,
}

fn render_coords(gens: &[Generator], coeffs: &[Rational], style: Style) -> String {
    // Terms grouped by the nested generators they contain; within a group, by flat radicand.
    let mut groups: BTreeMap<Vec<usize>, Vec<(BigInt, &Rational)>> = BTreeMap::new();
    for (mask, c) in coeffs.iter().enumerate() {
        if c.is_zero() {
            continue;
        }
        let mut flat = BigInt::one();
        let mut nested = Vec::new();
        for (i, g) in gens.iter().enumerate() {
            if mask & (1 << i) != 0 {
                match &g.kind {
                    GenKind::Prime(p) => flat *= p,
                    GenKind::Nested(_) => nested.push(i),
                }
            }
        }
        groups.entry(nested).or_default().push((flat, c));
    }
    if groups.is_empty() {
        return "0".to_owned();
    }
    let mut pieces = Vec::new();
    for (nested, mut terms) in groups {
        terms.sort_by(|a, b| a.0.cmp(&b.0));
        let nested_root = |i: usize, factor: &BigInt| match &gens[i].kind {
            GenKind::Nested(r) => {
                let r = super::arith::scale(r, &Rational::from_integer(factor.clone()));
                style.root(&render_coords(&gens[..i], &r, style), false)
            }
            GenKind::Prime(_) => unreachable!("grouped as nested"),
        };
        let roots: Vec<String> = nested
            .iter()
            .map(|&i| nested_root(i, &BigInt::one()))
            .collect();
        if let ([i], [(flat, c)]) = (nested.as_slice(), terms.as_slice()) {
            // c·√f·√r is written c·√(f·r): √(10 + 2√5)/4 rather than √2·√(5 + √5)/4.
            pieces.push(Piece {
                negative: c.is_negative(),
                body: term(&c.abs(), &BigInt::one(), &[nested_root(*i, flat)], style),
            });
        } else if roots.is_empty() || terms.len() == 1 {
            for (flat, c) in terms {
                pieces.push(Piece {
                    negative: c.is_negative(),
                    body: term(&c.abs(), &flat, &roots, style),
                });
            }
        } else {
            let negative = terms[0].1.is_negative();
            let inner: Vec<Piece> = terms
                .iter()
                .map(|(flat, c)| Piece {
                    negative: c.is_negative() != negative,
                    body: term(&c.abs(), flat, &[], style),
                })
                .collect();
            let inner = join(&inner, style);
            let body = match style {
                Style::Plain => format!("({inner})*{}", roots.join("*")),
                Style::Latex => format!("\\left({inner}\\right){}", roots.join("")),
                Style::Unicode => format!("({inner})·{}", roots.join("·")),
            };
            pieces.push(Piece { negative, body });
        }
    }
    join(&pieces, style)
}

fn join(pieces: &[Piece], style: Style) -> String {
    let mut out = String::new();
    for (k, p) in pieces.iter().enumerate() {
        match (k, p.negative) {
            (0, false) => {}
            (0, true) => out.push_str(style.minus()),
            (_, false) => out.push_str(" + "),
            (_, true) => {
                out.push(' ');
                out.push_str(style.minus());
                out.push(' ');
            }
        }
        out.push_str(&p.body);
    }
    out
}

/// c·√flat·roots for c > 0.
fn term(c: &Rational, flat: &BigInt, roots: &[String], style: Style) -> String {
    let (n, d) = (c.numer(), c.denom());
    let mut radicals: Vec<String> = Vec::new();
    if !flat.is_one() {
        radicals.push(style.root(&flat.to_string(), true));
    }
    radicals.extend(roots.iter().cloned());
    let show_n = !n.is_one() || radicals.is_empty();
    match style {
        Style::Plain => {
            let mut factors = Vec::new();
            if show_n {
                factors.push(n.to_string());
            }
            factors.extend(radicals);
            let num = factors.join("*");
            if d.is_one() {
                num
            } else {
                format!("{num}/{d}")
            }
        }
        Style::Latex => {
            let num = format!(
                "{}{}",
                if show_n { n.to_string() } else { String::new() },
                radicals.concat()
            );
            if d.is_one() {
                num
            } else {
                format!("\\frac{{{num}}}{{{d}}}")
            }
        }
        Style::Unicode => {
            let num = format!(
                "{}{}",
                if show_n { n.to_string() } else { String::new() },
                radicals.join("·")
            );
            if d.is_one() {
                num
            } else {
                format!("{num}/{d}")
            }
        }
    }
}

/// A decimal rounded to a number of significant digits: ±d₁.d₂d₃… × 10^exponent.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Decimal {
    /// Whether it is below zero.
    pub negative: bool,
    /// The significant digits, as many as asked (a zero value has one digit, "0").
    pub digits: String,
    /// The power of ten of the first digit.
    pub exponent: i64,
}

impl Decimal {
    /// Positional notation for exponents in −5..15, scientific beyond; trailing zeros
    /// dropped unless `keep_zeros`; `separator` is the decimal mark ('.' or ',').
    pub fn format(&self, keep_zeros: bool, separator: char) -> String {
        let mut digits = self.digits.as_str();
        if !keep_zeros {
            digits = digits.trim_end_matches('0');
            if digits.is_empty() {
                digits = "0";
            }
        }
        let sign = if self.negative { "-" } else { "" };
        let (int, frac): (String, String) = if (-5..15).contains(&self.exponent) {
            if self.exponent < 0 {
                let zeros = "0".repeat((-self.exponent - 1) as usize);
                ("0".to_owned(), format!("{zeros}{digits}"))
            } else {
                let e = self.exponent as usize;
                if digits.len() > e + 1 {
                    (digits[..=e].to_owned(), digits[e + 1..].to_owned())
                } else {
                    (
                        format!("{digits}{}", "0".repeat(e + 1 - digits.len())),
                        String::new(),
                    )
                }
            }
        } else {
            let (first, rest) = digits.split_at(1);
            let mantissa = if rest.is_empty() {
                first.to_owned()
            } else {
                format!("{first}{separator}{rest}")
            };
            return format!("{sign}{mantissa}e{}", self.exponent);
        };
        if frac.is_empty() {
            format!("{sign}{int}")
        } else {
            format!("{sign}{int}{separator}{frac}")
        }
    }
}

impl fmt::Display for Decimal {
    /// `{}` drops trailing zeros; `{:#}` keeps every significant digit.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.format(f.alternate(), '.'))
    }
}

/// The most bits an enclosure is refined to; far more than any problem needs.
const MAX_BITS: u64 = 1 << 16;

pub(super) fn to_f64(x: &Exact) -> f64 {
    if let Some((n, d)) = x.small_ratio() {
        return n as f64 / d as f64;
    }
    if let Some(q) = x.to_rational() {
        return q.to_f64().unwrap_or(f64::NAN);
    }
    let mut bits = 64;
    loop {
        let (lo, hi) = enclosure(x, bits);
        // The ends as n/2^bits, not reduced: the conversion rounds the quotient as it is.
        let scale = BigInt::one() << bits;
        let (a, b) = (
            Rational::new_raw(lo, scale.clone())
                .to_f64()
                .unwrap_or(f64::NAN),
            Rational::new_raw(hi, scale).to_f64().unwrap_or(f64::NAN),
        );
        if a == b || bits >= MAX_BITS {
            return a;
        }
        bits *= 2;
    }
}

pub(super) fn to_decimal(x: &Exact, digits: usize) -> Decimal {
    let digits = digits.max(1);
    if let Some(q) = x.to_rational() {
        return round_quotient(q.numer(), q.denom(), digits);
    }
    let mut bits = 64;
    loop {
        let (lo, hi) = enclosure(x, bits);
        let scale = BigInt::one() << bits;
        let (a, b) = (
            round_quotient(&lo, &scale, digits),
            round_quotient(&hi, &scale, digits),
        );
        if a == b || bits >= MAX_BITS {
            return a;
        }
        bits *= 2;
    }
}

/// n/d (d > 0) rounded to `digits` significant digits, half away from zero, in integers:
/// no fraction is reduced (a gcd per operation was most of a correction's display time).
fn round_quotient(n: &BigInt, d: &BigInt, digits: usize) -> Decimal {
    if n.is_zero() {
        return Decimal {
            negative: false,
            digits: "0".to_owned(),
            exponent: 0,
        };
    }
    let a = n.abs();
    // 10^e ≤ a/d < 10^(e+1), starting from the estimate log10(a/d) ≈ (bits(a) − bits(d))·log10 2.
    let at_least = |e: i64| {
        if e >= 0 {
            pow10(e) * d <= a
        } else {
            *d <= &a * pow10(-e)
        }
    };
    let estimate = (a.bits() as f64 - d.bits() as f64) * std::f64::consts::LOG10_2;
    let mut e = estimate.floor() as i64;
    while !at_least(e) {
        e -= 1;
    }
    while at_least(e + 1) {
        e += 1;
    }
    // k = a/d·10^shift rounded half up, with shift = digits − 1 − e.
    let shift = digits as i64 - 1 - e;
    let (numerator, denominator) = if shift >= 0 {
        (a * pow10(shift), d.clone())
    } else {
        (a, d * pow10(-shift))
    };
    let (mut k, remainder) = numerator.div_rem(&denominator);
    if remainder * 2 >= denominator {
        k += 1;
    }
    if k == pow10(digits as i64) {
        k /= 10;
        e += 1;
    }
    Decimal {
        negative: n.is_negative(),
        digits: k.to_string(),
        exponent: e,
    }
}

/// 10^e for e ≥ 0.
fn pow10(e: i64) -> BigInt {
    num_traits::pow(BigInt::from(10), e as usize)
}

/// An interval [lo·2^-bits, hi·2^-bits] that contains x, found in fixed point: every
/// generator and every partial result is an integer multiple of 2^-bits, rounded outward.
/// The integers lo and hi are returned.
fn enclosure(x: &Exact, bits: u64) -> (BigInt, BigInt) {
    let gens = x.tower.gens();
    let mut gen_bounds: Vec<(BigInt, BigInt)> = Vec::with_capacity(gens.len());
    for g in gens {
        let (lo, hi) = match &g.kind {
            GenKind::Prime(p) => (p << bits, p << bits),
            GenKind::Nested(r) => eval_fixed(&gen_bounds, r, bits),
        };
        gen_bounds.push((sqrt_fixed_floor(&lo, bits), sqrt_fixed_ceil(&hi, bits)));
    }
    eval_fixed(&gen_bounds, &x.coeffs, bits)
}

/// Σ c_mask·∏ gᵢ, as fixed-point bounds (value·2^bits) from those of the generators (> 0).
fn eval_fixed(gen_bounds: &[(BigInt, BigInt)], coeffs: &[Rational], bits: u64) -> (BigInt, BigInt) {
    let mut lo = BigInt::zero();
    let mut hi = BigInt::zero();
    for (mask, c) in coeffs.iter().enumerate() {
        if c.is_zero() {
            continue;
        }
        let mut m_lo = BigInt::one() << bits;
        let mut m_hi = m_lo.clone();
        for (i, (g_lo, g_hi)) in gen_bounds.iter().enumerate() {
            if mask & (1 << i) != 0 {
                m_lo = (m_lo * g_lo) >> bits;
                m_hi = ceil_shift(&(m_hi * g_hi), bits);
            }
        }
        let (n, d) = (c.numer(), c.denom());
        let (low_factor, high_factor) = if n.is_negative() {
            (&m_hi, &m_lo)
        } else {
            (&m_lo, &m_hi)
        };
        lo += (n * low_factor).div_floor(d);
        hi += (n * high_factor).div_ceil(d);
    }
    (lo, hi)
}

/// ⌈v / 2^bits⌉.
fn ceil_shift(v: &BigInt, bits: u64) -> BigInt {
    -((-v) >> bits)
}

/// A lower bound of √(v·2^-bits)·2^bits (0 for v ≤ 0).
fn sqrt_fixed_floor(v: &BigInt, bits: u64) -> BigInt {
    if v.is_positive() {
        (v << bits).sqrt()
    } else {
        BigInt::zero()
    }
}

/// An upper bound of √(v·2^-bits)·2^bits.
fn sqrt_fixed_ceil(v: &BigInt, bits: u64) -> BigInt {
    if !v.is_positive() {
        return BigInt::zero();
    }
    let scaled = v << bits;
    let r = scaled.sqrt();
    if &r * &r == scaled { r } else { r + 1 }
}
