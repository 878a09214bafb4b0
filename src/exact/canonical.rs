//! Keeping every number in its canonical tower: merging two towers, dropping unused
//! generators, and taking square roots (which is where generators are born).
//!
//! The invariants that make zero tests and printing trustworthy:
//! 1. each generator's radicand is not a square in the field below it (checked exactly
//!    with `arith::sqrt_in_field` whenever a generator is adjoined or two towers merge);
//! 2. generators are ordered flat (√p by prime p), then nested by depth and value, so the
//!    tower of a set of numbers does not depend on the order they were combined in;
//! 3. a number's tower holds only the generators it uses (and those their radicands use).
//!
//! Square roots are simplified in three steps: a root already in the field is found
//! there; otherwise √(a + b·g) denests to √((a+s)/2) ± √((a−s)/2) when s = √(a² − b²r)
//! lies below g (Borodin, Fagin, Hopcroft and Tompa's criterion, complete for depth two);
//! otherwise the radicand, freed of its square rational factor, becomes a new generator.

use std::borrow::Cow;
use std::cmp::Ordering;

use num_bigint::{BigInt, BigUint, Sign};
use num_integer::Integer;
use num_traits::{One, ToPrimitive, Zero};

use super::arith;
use super::{ArithError, Exact, GenKind, Generator, Rational, Tower};

/// The two numbers' coordinates in one common tower.
pub(super) fn unify<'a>(
    x: &'a Exact,
    y: &'a Exact,
) -> (Tower, Cow<'a, [Rational]>, Cow<'a, [Rational]>) {
    if x.tower.same(&y.tower) {
        return (
            x.tower.clone(),
            Cow::Borrowed(&x.coeffs),
            Cow::Borrowed(&y.coeffs),
        );
    }
    if x.tower.len() == 0 {
        let lifted = lift(&x.coeffs[0], y.coeffs.len());
        return (
            y.tower.clone(),
            Cow::Owned(lifted),
            Cow::Borrowed(&y.coeffs),
        );
    }
    if y.tower.len() == 0 {
        let lifted = lift(&y.coeffs[0], x.coeffs.len());
        return (
            x.tower.clone(),
            Cow::Borrowed(&x.coeffs),
            Cow::Owned(lifted),
        );
    }
    let merged = Merge::new([x.tower.gens(), y.tower.gens()]);
    let a = merged.embed(0, &x.coeffs);
    let b = merged.embed(1, &y.coeffs);
    (Tower::from_gens(merged.gens), Cow::Owned(a), Cow::Owned(b))
}

/// A rational as coordinates in a tower with `len` coordinates.
fn lift(q: &Rational, len: usize) -> Vec<Rational> {
    let mut v = vec![Rational::zero(); len];
    v[0] = q.clone();
    v
}

/// Where a generator of one input tower went in the merged tower.
#[derive(Clone)]
enum Image {
    /// It is the merged tower's generator with this index.
    Gen(usize),
    /// It turned out to lie in the field below (coordinates in a prefix of the merged tower).
    Value(Vec<Rational>),
}

/// The union of two towers, built in canonical generator order.
struct Merge {
    gens: Vec<Generator>,
    images: [Vec<Option<Image>>; 2],
}

/// The canonical order of generators: flat before nested, primes by value, nested
/// generators by depth then value. A radicand only uses generators of lower depth,
/// so this order is also a valid order to build a tower in.
fn gen_order(a: &Generator, b: &Generator) -> Ordering {
    a.depth
        .cmp(&b.depth)
        .then_with(|| match (&a.kind, &b.kind) {
            (GenKind::Prime(p), GenKind::Prime(q)) => p.cmp(q),
            _ => a.approx.total_cmp(&b.approx),
        })
}

impl Merge {
    fn new(sides: [&[Generator]; 2]) -> Merge {
        let mut order: Vec<(usize, usize)> = (0..2)
            .flat_map(|s| (0..sides[s].len()).map(move |i| (s, i)))
            .collect();
        order.sort_by(|&(s, i), &(t, j)| gen_order(&sides[s][i], &sides[t][j]));
        let mut merge = Merge {
            gens: Vec::with_capacity(order.len()),
            images: [vec![None; sides[0].len()], vec![None; sides[1].len()]],
        };
        for (s, i) in order {
            let image = match &sides[s][i].kind {
                GenKind::Prime(p) => {
                    let existing = merge
                        .gens
                        .iter()
                        .position(|g| matches!(&g.kind, GenKind::Prime(q) if q == p));
                    Image::Gen(existing.unwrap_or_else(|| {
                        merge.check_room();
                        merge.gens.push(sides[s][i].clone());
                        merge.gens.len() - 1
                    }))
                }
                GenKind::Nested(r) => {
                    let here = embed_with(&merge.images[s][..i], r, &merge.gens);
                    match arith::sqrt_in_field(&merge.gens, &here) {
                        Some(root) => Image::Value(root),
                        None => {
                            merge.check_room();
                            let depth = 1 + depth_of(&merge.gens, &here);
                            merge.gens.push(Generator {
                                kind: GenKind::Nested(here),
                                depth,
                                approx: sides[s][i].approx,
                            });
                            Image::Gen(merge.gens.len() - 1)
                        }
                    }
                }
            };
            merge.images[s][i] = Some(image);
        }
        merge
    }

    /// One more generator would pass [`Exact::MAX_GENERATORS`]: unwind before the
    /// merged field's coordinates are allocated.
    fn check_room(&self) {
        if self.gens.len() >= Exact::MAX_GENERATORS {
            super::field_too_large();
        }
    }

    fn embed(&self, side: usize, coeffs: &[Rational]) -> Vec<Rational> {
        embed_with(&self.images[side], coeffs, &self.gens)
    }
}

/// Coordinates over a source tower, rewritten in `gens` through the images of the source
/// generators (only those the coordinates use need to be known).
fn embed_with(images: &[Option<Image>], coeffs: &[Rational], gens: &[Generator]) -> Vec<Rational> {
    let len = 1 << gens.len();
    let mut out = vec![Rational::zero(); len];
    for (mask, c) in coeffs.iter().enumerate() {
        if c.is_zero() {
            continue;
        }
        let mut target = 0usize;
        let mut product: Option<Vec<Rational>> = None;
        for (bit, image) in images.iter().enumerate() {
            if mask & (1 << bit) == 0 {
                continue;
            }
            match image
                .as_ref()
                .expect("a radicand uses only generators below it")
            {
                Image::Gen(j) => target |= 1 << j,
                Image::Value(v) => {
                    let v = padded(v, len);
                    product = Some(match product {
                        None => v,
                        Some(p) => arith::mul(gens, &p, &v),
                    });
                }
            }
        }
        match product {
            None => out[target] += c,
            Some(p) => {
                let mut monomial = vec![Rational::zero(); len];
                monomial[target] = c.clone();
                for (o, t) in out.iter_mut().zip(arith::mul(gens, &monomial, &p)) {
                    *o += t;
                }
            }
        }
    }
    out
}

fn padded(v: &[Rational], len: usize) -> Vec<Rational> {
    let mut out = v.to_vec();
    out.resize(len, Rational::zero());
    out
}

/// The depth of the deepest generator the coordinates use; 0 for a rational.
fn depth_of(gens: &[Generator], coeffs: &[Rational]) -> u32 {
    let used = coeffs
        .iter()
        .enumerate()
        .filter(|(_, c)| !c.is_zero())
        .fold(0usize, |m, (mask, _)| m | mask);
    (0..gens.len())
        .filter(|i| used & (1 << i) != 0)
        .map(|i| gens[i].depth)
        .max()
        .unwrap_or(0)
}

/// The number in the smallest tower that holds it: generators it does not use, and that
/// no used generator's radicand uses, are dropped.
pub(super) fn shrink(x: Exact) -> Exact {
    let gens = x.tower.gens();
    let n = gens.len();
    if n == 0 {
        return x;
    }
    let mut used = x
        .coeffs
        .iter()
        .enumerate()
        .filter(|(_, c)| !c.is_zero())
        .fold(0usize, |m, (mask, _)| m | mask);
    for i in (0..n).rev() {
        if used & (1 << i) != 0
            && let GenKind::Nested(r) = &gens[i].kind
        {
            for (mask, c) in r.iter().enumerate() {
                if !c.is_zero() {
                    used |= mask;
                }
            }
        }
    }
    if used == (1 << n) - 1 {
        return x;
    }
    let kept: Vec<usize> = (0..n).filter(|i| used & (1 << i) != 0).collect();
    let compress = |mask: usize| -> usize {
        kept.iter()
            .enumerate()
            .filter(|&(_, &old)| mask & (1 << old) != 0)
            .fold(0, |m, (new, _)| m | (1 << new))
    };
    let compress_coeffs = |coeffs: &[Rational], new_len: usize| -> Vec<Rational> {
        let mut out = vec![Rational::zero(); new_len];
        for (mask, c) in coeffs.iter().enumerate() {
            if !c.is_zero() {
                out[compress(mask)] = c.clone();
            }
        }
        out
    };
    let new_gens: Vec<Generator> = kept
        .iter()
        .enumerate()
        .map(|(new, &old)| {
            let g = &gens[old];
            match &g.kind {
                GenKind::Prime(_) => g.clone(),
                GenKind::Nested(r) => Generator {
                    kind: GenKind::Nested(compress_coeffs(r, 1 << new)),
                    ..g.clone()
                },
            }
        })
        .collect();
    let coeffs = compress_coeffs(&x.coeffs, 1 << kept.len());
    Exact::from_parts(Tower::from_gens(new_gens), coeffs)
}

/// √x, simplified; see the module documentation for the three steps.
pub(super) fn sqrt(x: &Exact) -> Result<Exact, ArithError> {
    match x.sign() {
        Ordering::Less => return Err(ArithError::NegativeSqrt),
        Ordering::Equal => return Ok(Exact::zero()),
        Ordering::Greater => {}
    }
    if let Some(q) = x.to_rational() {
        return sqrt_rational(q);
    }
    let gens = x.tower.gens();
    if let Some(root) = arith::sqrt_in_field(gens, &x.coeffs) {
        return Ok(shrink(Exact::from_parts(x.tower.clone(), root)));
    }
    let (top, below) = gens
        .split_last()
        .expect("an irrational number has a generator");
    let half = x.coeffs.len() / 2;
    let (a, b) = x.coeffs.split_at(half);
    if let Some(s) = arith::sqrt_in_field(below, &arith::norm(below, top, a, b)) {
        let below_tower = Tower::from_gens(below.to_vec());
        let half_of = Rational::new(1.into(), 2.into());
        let part = |v: Vec<Rational>| shrink(Exact::from_parts(below_tower.clone(), v));
        let p = sqrt(&part(arith::scale(&arith::add(a, &s), &half_of)))?;
        let q = sqrt(&part(arith::scale(&arith::sub(a, &s), &half_of)))?;
        return Ok(if arith::sign(below, b) == Ordering::Greater {
            p + q
        } else {
            p - q
        });
    }
    adjoin(x)
}

/// √x as a new generator on top of x's tower, with x's rational content taken out so that
/// radicands equal up to a rational factor give one generator:
/// √x = (k/L)·√f·√y, where x·L² has integer coordinates of gcd k²·f (f square-free) and
/// y = x·L²/(k²f) is primitive.
fn adjoin(x: &Exact) -> Result<Exact, ArithError> {
    let gens = x.tower.gens();
    if gens.len() >= Exact::MAX_GENERATORS {
        return Err(ArithError::TooLarge(
            "a number with this many nested square roots",
        ));
    }
    let lcm = x.coeffs.iter().fold(BigInt::one(), |l, c| l.lcm(c.denom()));
    let l2 = Rational::from_integer(&lcm * &lcm);
    let content = x
        .coeffs
        .iter()
        .map(|c| (c * &l2).to_integer())
        .fold(BigInt::zero(), |g, n| g.gcd(&n));
    let (k, primes) = square_part(&content)?;
    let free: BigInt = primes.iter().product();
    let divisor = Rational::from_integer(&k * &k * &free);
    let radicand: Vec<Rational> = x.coeffs.iter().map(|c| c * &l2 / &divisor).collect();
    let depth = 1 + depth_of(gens, &radicand);
    let approx = Exact::from_parts(x.tower.clone(), radicand.clone())
        .to_f64()
        .sqrt();
    let mut new_gens = gens.to_vec();
    new_gens.push(Generator {
        kind: GenKind::Nested(radicand),
        depth,
        approx,
    });
    let mut coeffs = vec![Rational::zero(); x.coeffs.len() * 2];
    coeffs[x.coeffs.len()] = Rational::new(k, lcm);
    let root = Exact::from_parts(Tower::from_gens(new_gens), coeffs);
    Ok(if free.is_one() {
        root
    } else {
        root * sqrt_rational(&Rational::from_integer(free))?
    })
}

/// √q for a rational q > 0: √(n/d) = √(nd)/d = (s/d)·√p₁⋯√pₖ with nd = s²·p₁⋯pₖ.
fn sqrt_rational(q: &Rational) -> Result<Exact, ArithError> {
    let (s, primes) = square_part(&(q.numer() * q.denom()))?;
    if primes.len() > Exact::MAX_GENERATORS {
        return Err(ArithError::TooLarge(
            "a radicand with this many distinct prime factors",
        ));
    }
    let gens: Vec<Generator> = primes
        .into_iter()
        .map(|p| Generator {
            approx: p.to_f64().unwrap_or(f64::INFINITY).sqrt(),
            kind: GenKind::Prime(p),
            depth: 1,
        })
        .collect();
    let mut coeffs = vec![Rational::zero(); 1 << gens.len()];
    let last = coeffs.len() - 1;
    coeffs[last] = Rational::new(s, q.denom().clone());
    Ok(Exact::from_parts(Tower::from_gens(gens), coeffs))
}

/// The prime factorisation of m, with bounded effort: complete up to 2⁶⁴ (num-prime);
/// beyond, the primes below 2¹⁶ by trial division, then a cofactor that fits in 64 bits,
/// is a prime, or is a square (kept whole as a "factor" of exponent 2, which is all the
/// square-free part needs). Anything else (a product of two large primes) would cost
/// hours to split and answers `TooLarge`.
fn factor_bounded(m: &BigUint) -> Result<Vec<(BigUint, usize)>, ArithError> {
    let small = |n: u64| -> Vec<(BigUint, usize)> {
        num_prime::nt_funcs::factorize64(n)
            .into_iter()
            .map(|(p, e)| (BigUint::from(p), e))
            .collect()
    };
    if let Some(n) = m.to_u64() {
        return Ok(small(n));
    }
    let mut rest = m.clone();
    let mut factors = Vec::new();
    for p in num_prime::nt_funcs::primes(1 << 16) {
        let p = BigUint::from(p);
        let mut e = 0;
        while (&rest % &p).is_zero() {
            rest /= &p;
            e += 1;
        }
        if e > 0 {
            factors.push((p, e));
        }
        if rest.bits() <= 64 {
            break;
        }
    }
    if rest.is_one() {
        return Ok(factors);
    }
    if let Some(n) = rest.to_u64() {
        factors.extend(small(n));
        factors.sort();
        return Ok(factors);
    }
    let prime = |n: &BigUint| num_prime::nt_funcs::is_prime(n, None).probably();
    if prime(&rest) {
        factors.push((rest, 1));
        return Ok(factors);
    }
    // A square needs no splitting: only the square-free part becomes a radical.
    let root = rest.sqrt();
    if &root * &root == rest {
        factors.push((root, 2));
        return Ok(factors);
    }
    Err(ArithError::TooLarge(
        "a radicand with large composite factors",
    ))
}

/// m = s²·p₁⋯pₖ with the pᵢ distinct primes in ascending order: (s, [p₁, …, pₖ]).
fn square_part(m: &BigInt) -> Result<(BigInt, Vec<BigInt>), ArithError> {
    let m = m.magnitude();
    if m.is_zero() {
        return Ok((BigInt::zero(), Vec::new()));
    }
    if m.bits() > Exact::MAX_RADICAND_BITS {
        return Err(ArithError::TooLarge("a radicand"));
    }
    let factors = factor_bounded(m)?;
    let mut s = BigUint::one();
    let mut primes = Vec::new();
    for (p, e) in factors {
        s *= num_traits::pow(p.clone(), e / 2);
        if e % 2 == 1 {
            primes.push(BigInt::from_biguint(Sign::Plus, p));
        }
    }
    Ok((BigInt::from_biguint(Sign::Plus, s), primes))
}
