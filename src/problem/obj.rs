//! The obj reader: a Wavefront obj model read exactly, its decimals as the rationals they
//! write (0.1 is 1/10), so that a model is solved exactly like any other object.
//!
//! Read: `v x y z` (a fourth coordinate, w, is refused unless 1), `vn x y z`,
//! `f` with `i`, `i/t`, `i//n` or `i/t/n` (1-based; negative indices count back from the
//! vertices or normals read so far), polygons fan-triangulated (1-2-3, 1-3-4, …), and
//! `g NAME` / `o NAME`, which name the triangles that follow. Every other line (`vt`, `s`,
//! `usemtl`, `mtllib`, comments aside) is ignored and counted by its keyword. A face that
//! gives a normal at every corner is smooth; one that gives none is flat, and so is one
//! that gives normals at some corners only (its line is kept, for the document to say so):
//! one model may mix both. A bad line is one sentence with the obj file, line and column;
//! at most [`MAX_TRIANGLES`] triangles, refused when the file has more before they are
//! stored, and coordinates of at most [`MAX_COORDINATE_DIGITS`] digits.

use num_bigint::BigInt;

use crate::exact::{Exact, Rational};
use crate::geometry::linalg::Vec3;
use crate::geometry::shape::mesh::{MAX_POINTS, MAX_TRIANGLES, MeshData, MeshSource};
use crate::problem::{Place, ProblemError};

/// The most digits an obj coordinate may have, as a problem file's numbers.
pub const MAX_COORDINATE_DIGITS: usize = 10_000;
/// The largest power of ten an obj coordinate may carry (`1e400`): beyond it no float mode
/// could work with it either.
pub const MAX_COORDINATE_EXPONENT: i32 = 400;

/// Why a word is not a coordinate.
#[derive(Debug, PartialEq, Eq)]
enum NotDecimal {
    /// Not written as a decimal number.
    Form,
    /// More digits than [`MAX_COORDINATE_DIGITS`].
    Digits(usize),
    /// A power of ten beyond [`MAX_COORDINATE_EXPONENT`].
    Exponent,
}

/// A decimal number read exactly: `-12.5`, `3`, `1e-3`, `.5`, `2.5E+2`.
fn decimal(text: &str) -> Result<Exact, NotDecimal> {
    let (mantissa, exponent) = match text.find(['e', 'E']) {
        Some(at) => {
            let written = &text[at + 1..];
            let digits = written.trim_start_matches(['+', '-']);
            if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
                return Err(NotDecimal::Form);
            }
            // Past an i32 is past the range too.
            let exponent = written.parse::<i32>().map_err(|_| NotDecimal::Exponent)?;
            (&text[..at], exponent)
        }
        None => (text, 0),
    };
    let (negative, digits) = match mantissa.strip_prefix('-') {
        Some(rest) => (true, rest),
        None => (false, mantissa.strip_prefix('+').unwrap_or(mantissa)),
    };
    let (whole, fraction) = digits.split_once('.').unwrap_or((digits, ""));
    if whole.is_empty() && fraction.is_empty()
        || !whole
            .bytes()
            .chain(fraction.bytes())
            .all(|b| b.is_ascii_digit())
    {
        return Err(NotDecimal::Form);
    }
    let digits_count = whole.len() + fraction.len();
    if digits_count > MAX_COORDINATE_DIGITS {
        return Err(NotDecimal::Digits(digits_count));
    }
    if exponent.abs() > MAX_COORDINATE_EXPONENT {
        return Err(NotDecimal::Exponent);
    }
    let scale = exponent - fraction.len() as i32;
    // The common case, a few digits: reduced in machine integers.
    if digits_count <= 18 && (-18..=0).contains(&scale) {
        let mut n: u64 = 0;
        for b in whole.bytes().chain(fraction.bytes()) {
            n = n * 10 + u64::from(b - b'0');
        }
        let mut d: u64 = 10u64.pow((-scale) as u32);
        let g = num_integer::gcd(n, d).max(1);
        (n, d) = (n / g, d / g);
        let n = if negative {
            -BigInt::from(n)
        } else {
            BigInt::from(n)
        };
        return Ok(Exact::from(Rational::new_raw(n, BigInt::from(d))));
    }
    let all = format!("{whole}{fraction}");
    let mut value: BigInt = all.parse().map_err(|_| NotDecimal::Form)?;
    if negative {
        value = -value;
    }
    let ten = BigInt::from(10);
    let r = if scale >= 0 {
        Rational::from_integer(value * num_traits::pow(ten, scale as usize))
    } else {
        Rational::new(value, num_traits::pow(ten, (-scale) as usize))
    };
    Ok(Exact::from(r))
}

/// A word of the file as a message quotes it: at most 40 characters.
fn quoted(word: &str) -> String {
    const SHOWN: usize = 40;
    if word.chars().count() <= SHOWN {
        word.to_owned()
    } else {
        let head: String = word.chars().take(SHOWN).collect();
        format!("{head}…")
    }
}

/// Reads the obj text of the file named `file` (as the problem file gives it) and shown
/// as `shown` in messages. A byte order mark at its start is skipped, as the text editors
/// that write one do.
pub fn read_obj(text: &str, file: &str, shown: &str) -> Result<MeshData, ProblemError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let error = |line: usize, column: usize, message: String| ProblemError {
        limit: false,
        file: shown.to_owned(),
        place: Some(Place { line, column }),
        message,
    };
    let mut vertices: Vec<Vec3<Exact>> = Vec::new();
    let mut normals: Vec<Vec3<Exact>> = Vec::new();
    let mut triangles: Vec<[u32; 3]> = Vec::new();
    let mut corners: Vec<Option<[u32; 3]>> = Vec::new();
    let mut lines: Vec<u32> = Vec::new();
    let mut partial_normals: Vec<u32> = Vec::new();
    let mut names: Vec<(u32, String)> = Vec::new();
    let mut ignored: Vec<(String, usize)> = Vec::new();
    // Where each ignored keyword is counted: one look-up a line, however many keywords.
    let mut ignored_at: std::collections::HashMap<String, usize> = Default::default();
    for (n, line) in text.lines().enumerate() {
        let number = n + 1;
        let content = line.split('#').next().unwrap_or("");
        // Each word with its column (from 1, in characters).
        let words: Vec<(usize, &str)> = content
            .split_whitespace()
            .map(|w| {
                let byte = w.as_ptr() as usize - line.as_ptr() as usize;
                (line[..byte].chars().count() + 1, w)
            })
            .collect();
        let Some(&(_, keyword)) = words.first() else {
            continue;
        };
        match keyword {
            "v" | "vn" => {
                let coordinates: Vec<Exact> = words[1..]
                    .iter()
                    .map(|&(column, w)| {
                        decimal(w).map_err(|why| {
                            let w = quoted(w);
                            error(
                                number,
                                column,
                                match why {
                                    NotDecimal::Form => tr!("\"{w}\" is not a decimal number; write coordinates such as -0.5 or 1.25e-2", w),
                                    NotDecimal::Digits(digits) => tr!(
                                        "this coordinate has {digits} digits, more than the {MAX_COORDINATE_DIGITS} raysteps reads; round it",
                                        digits,
                                        MAX_COORDINATE_DIGITS
                                    ),
                                    NotDecimal::Exponent => tr!(
                                        "\"{w}\" is out of range: a coordinate's power of ten is at most {MAX_COORDINATE_EXPONENT} either way; scale the model",
                                        w,
                                        MAX_COORDINATE_EXPONENT
                                    ),
                                },
                            )
                        })
                    })
                    .collect::<Result<_, _>>()?;
                let fine = match (keyword, coordinates.len()) {
                    (_, 3) => true,
                    ("v", 4) => coordinates[3] == Exact::from(1),
                    _ => false,
                };
                if !fine {
                    return Err(error(
                        number,
                        words[0].0,
                        tr!(
                            "`{keyword}` needs three coordinates x y z, found {count}",
                            keyword,
                            count = coordinates.len()
                        ),
                    ));
                }
                let point = Vec3::new(
                    coordinates[0].clone(),
                    coordinates[1].clone(),
                    coordinates[2].clone(),
                );
                let list = if keyword == "v" {
                    &mut vertices
                } else {
                    &mut normals
                };
                if list.len() == MAX_POINTS {
                    return Err(error(
                        number,
                        words[0].0,
                        if keyword == "v" {
                            tr!(
                                "the model has more than {MAX_POINTS} vertices, the most raysteps reads; give a simpler model",
                                MAX_POINTS
                            )
                        } else {
                            tr!(
                                "the model has more than {MAX_POINTS} normals, the most raysteps reads; give a simpler model, or one without normals",
                                MAX_POINTS
                            )
                        },
                    ).as_limit());
                }
                list.push(point);
            }
            "f" => {
                if words.len() < 4 {
                    return Err(error(
                        number,
                        words[0].0,
                        tr!(
                            "a face needs at least three corners, found {count}",
                            count = words.len() - 1
                        ),
                    ));
                }
                let mut face: Vec<(u32, Option<u32>)> = Vec::new();
                for &(column, w) in &words[1..] {
                    let mut parts = w.split('/');
                    let w = quoted(w);
                    let index = |part: Option<&str>, count: usize, what: &str, required: bool| {
                        match part.filter(|p| !p.is_empty()) {
                            None if required => Err(error(
                                number,
                                column,
                                if what == "vertex" {
                                    tr!(
                                        "\"{w}\" has no vertex index; write i, i/t, i//n or i/t/n",
                                        w
                                    )
                                } else {
                                    tr!(
                                        "\"{w}\" has no normal index; write i, i/t, i//n or i/t/n",
                                        w
                                    )
                                },
                            )),
                            None => Ok(None),
                            Some(p) => {
                                let i: i64 = p.parse().map_err(|_| {
                                    let p = quoted(p);
                                    error(
                                        number,
                                        column,
                                        tr!("\"{p}\" in \"{w}\" is not a whole number", p, w),
                                    )
                                })?;
                                let at = if i < 0 { count as i64 + i } else { i - 1 };
                                if i == 0 || at < 0 || at >= count as i64 {
                                    return Err(error(
                                        number,
                                        column,
                                        if what == "vertex" {
                                            tr!(
                                                "vertex index {i} is out of range: {count} {count?vertex is|vertices are} read so far",
                                                i,
                                                count
                                            )
                                        } else {
                                            tr!(
                                                "normal index {i} is out of range: {count} {count?normal is|normals are} read so far",
                                                i,
                                                count
                                            )
                                        },
                                    ));
                                }
                                Ok(Some(at as u32))
                            }
                        }
                    };
                    let v = index(parts.next(), vertices.len(), "vertex", true)?.expect("required");
                    let _texture = parts.next();
                    let normal = index(parts.next(), normals.len(), "normal", false)?;
                    face.push((v, normal));
                }
                if triangles.len() + face.len() - 2 > MAX_TRIANGLES {
                    return Err(error(
                        number,
                        words[0].0,
                        tr!(
                            "the model has more than {MAX_TRIANGLES} triangles, the most raysteps reads; give a simpler model",
                            MAX_TRIANGLES
                        ),
                    ).as_limit());
                }
                // A face is smooth when every corner gives a normal, flat otherwise; one
                // giving normals at some corners only is read flat, and the document says so.
                let with_normals = face.iter().filter(|c| c.1.is_some()).count();
                let smooth = with_normals == face.len();
                if with_normals != 0 && !smooth {
                    partial_normals.push(number as u32);
                }
                for k in 1..face.len() - 1 {
                    triangles.push([face[0].0, face[k].0, face[k + 1].0]);
                    lines.push(number as u32);
                    corners.push(
                        smooth
                            .then(|| [face[0].1, face[k].1, face[k + 1].1])
                            .map(|c| c.map(|i| i.expect("every corner has a normal"))),
                    );
                }
            }
            "g" | "o" => {
                let name = words[1..]
                    .iter()
                    .map(|(_, w)| *w)
                    .collect::<Vec<_>>()
                    .join(" ");
                if !name.is_empty() {
                    names.push((triangles.len() as u32, name));
                }
            }
            other => match ignored_at.get(other) {
                Some(&at) => ignored[at].1 += 1,
                None => {
                    ignored_at.insert(other.to_owned(), ignored.len());
                    ignored.push((other.to_owned(), 1));
                }
            },
        }
    }
    let any_smooth = corners.iter().any(Option::is_some);
    Ok(MeshData {
        vertices,
        triangles,
        normals: any_smooth.then_some((normals, corners)),
        names,
        source: Some(MeshSource {
            file: file.to_owned(),
            shown: shown.to_owned(),
            ignored,
            lines,
            partial_normals,
        }),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimals_are_read_exactly() {
        let q = |n: i64, d: i64| Exact::from(Rational::new(n.into(), d.into()));
        assert_eq!(decimal("0.1"), Ok(q(1, 10)));
        assert_eq!(decimal("-12.5"), Ok(q(-25, 2)));
        assert_eq!(decimal(".5"), Ok(q(1, 2)));
        assert_eq!(decimal("2.5E+2"), Ok(q(250, 1)));
        assert_eq!(decimal("1e-3"), Ok(q(1, 1000)));
        assert_eq!(decimal("3"), Ok(q(3, 1)));
        for bad in [
            "", "-", ".", "1.2.3", "x", "1e", "nan", "inf", "1e+", "1e1.5",
        ] {
            assert_eq!(decimal(bad), Err(NotDecimal::Form), "{bad}");
        }
        for far in ["1e9999", "1e401", "-2.5e-401", "1e99999999999"] {
            assert_eq!(decimal(far), Err(NotDecimal::Exponent), "{far}");
        }
        assert_eq!(decimal("1e400").map(|x| x.to_f64()), Ok(f64::INFINITY));
        let long = format!("0.{}", "3".repeat(MAX_COORDINATE_DIGITS));
        assert_eq!(
            decimal(&long),
            Err(NotDecimal::Digits(MAX_COORDINATE_DIGITS + 1))
        );
    }
}
