//! What a student wrote, read as they write it: integers and exact expressions ("3 − 2√10/5",
//! "7√2/10", "sqrt(2)/2"), decimals with a point or a comma, quoted or not ("1,735"),
//! "none" / "aucune" for no intersection, and `hit = false`. A value that reads as no
//! number is kept as written, to be reported unreadable while the others are judged.
//!
//! The exercise page reads its fields with the same rules (`exercise.js` mirrors
//! [`read_value`]); the corpus test runs the same answers through both. And the one rule
//! for "the value the student wrote" (`agrees`): within the margin, or correctly rounded
//! to the figures written, with at least `--sig-figs` of them, which a mistake's
//! reproduction and an error carried forward both use.

use std::collections::BTreeMap;
use std::ops::Range;

use toml::Spanned;

use crate::document::Strings;
use crate::exact::Exact;
use crate::problem::{Place, ProblemError};

use super::Step;

/// One number as the student gave it.
#[derive(Clone, Debug, PartialEq)]
pub enum Given {
    /// An integer or an exact expression ("3 - 2√10/5").
    Exact(Exact),
    /// A decimal, its exact value and how many significant figures it was written with.
    Decimal {
        /// The decimal's exact value.
        value: Exact,
        /// Its significant figures.
        figures: usize,
    },
    /// "none", "aucune", `hit = false`: no intersection.
    NoHit,
    /// `hit = true`.
    Hit,
    /// Something that reads as no number; the text as written.
    Unreadable(String),
    /// An expression whose exact value takes more than [`ANSWER_CPU_TIME`] to work out or
    /// to judge (`(1 + √2 + … + √47)^64`); the text as written.
    TooLarge(String),
    /// A colour channel given on 8 bits (`#c32727`, `[195, 39, 39]`, `rgb(195, 39, 39)`):
    /// right when it is the channel × 255, rounded and clamped, as the correction's 8-bit
    /// colour.
    Rgb8(u8),
    /// An exact expression and its decimal written together (`3 − 2√10/5 ≈ 1,735`): both
    /// are judged, and the step is right only when both are.
    Both {
        /// The exact expression's value.
        exact: Exact,
        /// The decimal's exact value.
        decimal: Exact,
        /// The decimal's significant figures.
        figures: usize,
    },
    /// A step written in a form it cannot have (two numbers for a point): the sentence
    /// saying what to write. The step is unreadable; the others are judged.
    Malformed(String),
}

/// Whether an 8-bit channel is the channel `value` in [0, 1] on 8 bits: value × 255
/// (clamped) rounded to it, either way at a half (25.5 is 25 or 26, as renderers round
/// either way).
pub fn rgb8_agrees(byte: u8, value: f64) -> bool {
    value.is_finite() && (f64::from(byte) - value.clamp(0.0, 1.0) * 255.0).abs() <= 0.5 + 1e-9
}

/// A colour as students write it on 8 bits: `#rrggbb` (or `rrggbb`), or three integers
/// of which one at least is above 1 (three of 0 and 1 are the [0, 1] scale).
fn rgb8_of(value: &toml::Value) -> Option<Vec<Given>> {
    match value {
        toml::Value::String(text) if rgb_function(text).is_some() => {
            rgb_function(text).map(|c| c.into_iter().map(Given::Rgb8).collect())
        }
        toml::Value::String(text) => {
            let hex = text.trim();
            let hex = hex.strip_prefix('#').unwrap_or(hex);
            (hex.len() == 6 && hex.chars().all(|c| c.is_ascii_hexdigit())).then(|| {
                (0..3)
                    .map(|k| {
                        Given::Rgb8(u8::from_str_radix(&hex[2 * k..2 * k + 2], 16).unwrap_or(0))
                    })
                    .collect()
            })
        }
        toml::Value::Array(items) if items.len() == 3 => {
            let ints: Vec<i64> = items.iter().filter_map(toml::Value::as_integer).collect();
            (ints.len() == 3
                && ints.iter().any(|&i| i > 1)
                && ints.iter().all(|&i| (0..=255).contains(&i)))
            .then(|| ints.iter().map(|&i| Given::Rgb8(i as u8)).collect())
        }
        _ => None,
    }
}

/// A colour written as CSS writes it, `rgb(67, 34, 13)` (or `rgb(67 34 13)`): its three
/// 8-bit channels. The function's name says the scale, so `rgb(1, 0, 0)` is 1/255.
pub fn rgb_function(text: &str) -> Option<[u8; 3]> {
    let lower = text.trim().to_lowercase();
    let inner = lower
        .strip_prefix("rgb")?
        .trim()
        .strip_prefix('(')?
        .strip_suffix(')')?;
    let parts: Vec<&str> = inner
        .split(|c: char| c == ',' || c.is_whitespace())
        .filter(|p| !p.is_empty())
        .collect();
    let bytes: Vec<u8> = parts.iter().filter_map(|p| p.parse::<u8>().ok()).collect();
    (parts.len() == 3 && bytes.len() == 3).then(|| [bytes[0], bytes[1], bytes[2]])
}

/// The CPU time one answer may take to be read and judged: a student's expression is
/// worked out in milliseconds; one far larger is "too large to judge", and the others
/// are judged.
pub const ANSWER_CPU_TIME: std::time::Duration = std::time::Duration::from_secs(1);

impl Given {
    /// The number's value in f64, when it is one.
    pub fn to_f64(&self) -> Option<f64> {
        match self {
            Given::Exact(x) | Given::Decimal { value: x, .. } | Given::Both { exact: x, .. } => {
                Some(x.to_f64())
            }
            Given::NoHit
            | Given::Hit
            | Given::Unreadable(_)
            | Given::TooLarge(_)
            | Given::Malformed(_)
            | Given::Rgb8(_) => None,
        }
    }

    /// Whether the value could not be read or judged: unreadable, too large, malformed.
    pub fn is_unreadable(&self) -> bool {
        matches!(
            self,
            Given::Unreadable(_) | Given::TooLarge(_) | Given::Malformed(_)
        )
    }
}

/// The words that answer "no intersection", lower case (`ø` is the letter students type
/// for the empty set ∅).
pub const NO_HIT_WORDS: [&str; 22] = [
    "none",
    "aucune",
    "aucun",
    "no",
    "non",
    "∅",
    "ø",
    "{}",
    "pas de solution",
    "aucune solution",
    "no solution",
    "pas de racine",
    "aucune racine",
    "aucune intersection",
    "pas d'intersection",
    "pas d’intersection",
    "no intersection",
    "no hit",
    "rien",
    "nothing",
    "false",
    "faux",
];

/// Whether `lower` says "no intersection" with its reason after it: a word of
/// [`NO_HIT_WORDS`] of two letters or more, then a reason in parentheses or after a
/// colon, a comma, a dash or "car" / "because" (`aucune (Δ < 0)`, `none: Δ < 0`, `pas de
/// solution car Δ < 0`).
pub fn no_hit_with_reason(lower: &str) -> bool {
    NO_HIT_WORDS
        .iter()
        .filter(|w| w.chars().count() >= 2)
        .any(|w| {
            lower.strip_prefix(w).is_some_and(|rest| {
                let rest = rest.trim_start();
                rest.starts_with(['(', ':', ',', ';', '—', '–', '-'])
                    || ["car ", "because ", "since ", "puisque ", "parce "]
                        .iter()
                        .any(|c| rest.starts_with(c))
            })
        })
}

/// The words that answer yes to a yes-or-no step (`hit`, `box_hit`), lower case.
pub const YES_WORDS: [&str; 5] = ["yes", "oui", "true", "vrai", "hit"];

/// A value as students decorate it, bare: a leading `≈`, `~` or `=`, a step's name before
/// `=` or `≈` (`t = 1,735`), a space after a minus sign (`− 3,75`), `÷` for a division.
pub fn bare(text: &str) -> String {
    let mut t = text.trim();
    // "t = 1,735", "B=−3,75", "t ≈ 1,735": the name of the step, then the value.
    if let Some((name, rest)) = t.split_once(['=', '≈'])
        && !name.trim().is_empty()
        && name
            .trim()
            .chars()
            .all(|c| c.is_alphanumeric() || matches!(c, '_' | '.' | ' ' | '\''))
        && name.trim().chars().next().is_some_and(char::is_alphabetic)
    {
        t = rest.trim();
    }
    let t = t.trim_start_matches(['≈', '~', '=']).trim();
    let mut out = String::with_capacity(t.len());
    let mut chars = t.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '÷' => out.push('/'),
            '−' | '-' if out.trim().is_empty() => {
                out.clear();
                out.push(c);
                while chars.peek().is_some_and(|d| d.is_whitespace()) {
                    chars.next();
                }
            }
            other => out.push(other),
        }
    }
    out
}

/// A vector or a matrix row typed in one string — `(−0,470 ; 2,265 ; 0)`,
/// `[−0.470 2.265 0]`, `−0,470;2,265;0`, `(1, 2, 3)` — as its `n` items; `None` when it
/// does not split into `n`.
pub fn split_vector(text: &str, n: usize) -> Option<Vec<String>> {
    let inner = text
        .trim()
        .trim_start_matches(['(', '[', '{'])
        .trim_end_matches([')', ']', '}'])
        .trim();
    let parts: Vec<String> = if inner.contains(';') {
        inner.split(';').map(|p| p.trim().to_owned()).collect()
    } else {
        let by_space: Vec<String> = inner
            .split_whitespace()
            .map(|p| p.trim_end_matches(',').to_owned())
            .filter(|p| !p.is_empty())
            .collect();
        if by_space.len() == n {
            by_space
        } else {
            inner.split(',').map(|p| p.trim().to_owned()).collect()
        }
    };
    (parts.len() == n && parts.iter().all(|p| !p.is_empty())).then_some(parts)
}

/// How many significant figures a decimal literal is written with (`0.990` has 3).
pub fn figures(literal: &str) -> usize {
    let mantissa = literal
        .trim_start_matches(['+', '-'])
        .split(['e', 'E'])
        .next()
        .unwrap_or("");
    let digits: String = mantissa.chars().filter(char::is_ascii_digit).collect();
    let significant = digits.trim_start_matches('0');
    significant.len().max(1)
}

/// A decimal as students write it — `1.735`, `1,735`, `-2.5e-3`, `−0,5` — as text with a
/// point; `None` for an integer (an exact value) or anything else.
pub fn as_decimal(text: &str) -> Option<String> {
    let text = text.trim().replace('−', "-").replace(',', ".");
    let (mantissa, exponent) = match text.split_once(['e', 'E']) {
        Some((m, e)) => (m, Some(e)),
        None => (text.as_str(), None),
    };
    let body = mantissa.strip_prefix(['+', '-']).unwrap_or(mantissa);
    let (int, frac) = match body.split_once('.') {
        Some((int, frac)) => (int, Some(frac)),
        None => (body, None),
    };
    if frac.is_none() && exponent.is_none() {
        return None;
    }
    let frac = frac.unwrap_or("");
    let digits_ok = |s: &str| s.chars().all(|c| c.is_ascii_digit());
    let exponent_ok = exponent.is_none_or(|e| {
        let e = e.strip_prefix(['+', '-']).unwrap_or(e);
        !e.is_empty() && digits_ok(e)
    });
    (!(int.is_empty() && frac.is_empty()) && digits_ok(int) && digits_ok(frac) && exponent_ok)
        .then_some(text)
}

/// An expression as students type it, in raysteps' syntax: `√10` → `sqrt(10)`, `−` → `-`,
/// `×` and `·` → `*`; `7√2` is 7·√2; a power ½ is a square root (`10^(1/2)`, `10^0.5`,
/// `10**0.5`, `(x)^½` → `sqrt(10)`, as a calculator's syntax writes it).
pub fn as_expression(text: &str) -> String {
    let mut out = String::new();
    let mut chars = text.trim().chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '−' => out.push('-'),
            '×' | '·' => out.push('*'),
            '*' if chars.peek() == Some(&'*') => {
                chars.next();
                out.push('^');
            }
            '√' => {
                if out.ends_with(|p: char| p.is_ascii_digit() || p == ')') {
                    out.push('*');
                }
                out.push_str("sqrt");
                if chars.peek() != Some(&'(') {
                    out.push('(');
                    while let Some(d) = chars
                        .peek()
                        .copied()
                        .filter(|d| d.is_ascii_alphanumeric() || *d == '.')
                    {
                        out.push(d);
                        chars.next();
                    }
                    out.push(')');
                }
            }
            other => out.push(other),
        }
    }
    half_powers(out)
}

/// The powers ½ of `text` written as square roots: `B^(1/2)`, `B^0.5`, `B^(0.5)`, `B^½`
/// become `sqrt(B)`, B a number or a parenthesised group (with the function before it).
fn half_powers(mut text: String) -> String {
    const HALVES: [&str; 5] = ["^(1/2)", "^(0.5)", "^0.5", "^½", "^(½)"];
    loop {
        let found = HALVES
            .iter()
            .filter_map(|h| text.find(h).map(|at| (at, h.len())))
            .min();
        let Some((at, len)) = found else {
            return text;
        };
        // `^0.5` must not be the start of `^0.55`.
        if text[at + len..].starts_with(|c: char| c.is_ascii_digit()) {
            return text;
        }
        let head = &text[..at];
        let start = if head.ends_with(')') {
            // The matching parenthesis, then the name of a function before it.
            let mut depth = 0usize;
            let mut open = None;
            for (i, c) in head.char_indices().rev() {
                match c {
                    ')' => depth += 1,
                    '(' => {
                        depth -= 1;
                        if depth == 0 {
                            open = Some(i);
                            break;
                        }
                    }
                    _ => {}
                }
            }
            let Some(open) = open else {
                return text;
            };
            head[..open]
                .char_indices()
                .rev()
                .take_while(|(_, c)| c.is_ascii_alphabetic())
                .last()
                .map_or(open, |(i, _)| i)
        } else {
            let digits = head
                .char_indices()
                .rev()
                .take_while(|(_, c)| c.is_ascii_digit() || *c == '.')
                .last()
                .map(|(i, _)| i);
            let Some(start) = digits else {
                return text;
            };
            start
        };
        text = format!(
            "{}sqrt({}){}",
            &text[..start],
            &text[start..at],
            &text[at + len..]
        );
    }
}

/// A vector written with the unit vectors, as the slides write r₀ = 3i + 4j:
/// `7√2/10 i + √2/10 j`, `3i − 2k`, `-i + 2·j`: each term a coefficient and then i, j or
/// k (î, ĵ, k̂), each axis at most once, a missing one 0. Its three components' texts;
/// `None` when the text is not such a sum.
pub fn split_unit_vectors(text: &str) -> Option<Vec<String>> {
    let text = text.trim();
    let mut terms: Vec<String> = Vec::new();
    let mut current = String::new();
    let mut depth = 0usize;
    for c in text.chars() {
        let operator_before = current
            .trim_end()
            .ends_with(['*', '/', '^', '(', '×', '·', 'e', 'E']);
        match c {
            '(' => depth += 1,
            ')' => depth = depth.checked_sub(1)?,
            '+' | '-' | '−' if depth == 0 && !current.trim().is_empty() && !operator_before => {
                terms.push(std::mem::take(&mut current));
            }
            _ => {}
        }
        current.push(c);
    }
    terms.push(current);
    let mut out: [Option<String>; 3] = [None, None, None];
    for term in &terms {
        let term = term.trim();
        let (axis, unit_len) = [("i", 0), ("j", 1), ("k", 2), ("î", 0), ("ĵ", 1), ("k̂", 2)]
            .iter()
            .find(|(u, _)| term.ends_with(u))
            .map(|(u, axis)| (*axis, u.len()))?;
        let coefficient = term[..term.len() - unit_len].trim_end();
        // The unit is a word of its own: not the end of a longer one ("pi").
        if coefficient.ends_with(|c: char| c.is_alphabetic()) {
            return None;
        }
        let coefficient = coefficient.trim_end_matches(['*', '·', '×']).trim();
        let coefficient = match coefficient.replace('−', "-").replace(' ', "").as_str() {
            "" | "+" => "1".to_owned(),
            "-" => "-1".to_owned(),
            _ => coefficient.trim_start_matches('+').trim().to_owned(),
        };
        if out[axis].replace(coefficient).is_some() {
            return None;
        }
    }
    Some(out.map(|c| c.unwrap_or_else(|| "0".to_owned())).to_vec())
}

/// A number with a unit after it, as a student may write it ("1,735 s", "2,265 cm",
/// "4 u"): the number's text and the unit, when the text ends with a word of letters
/// (and ², ³, °, /) after a space or a digit and what comes before it reads as a number.
/// Units are not expected: the value is read without it, and the report says so.
pub fn unit_of(written: &str) -> Option<(String, String)> {
    let text = written.trim();
    let unit_char = |c: char| c.is_alphabetic() || matches!(c, '²' | '³' | '°' | '/' | 'µ' | '.');
    let start = text
        .char_indices()
        .rev()
        .take_while(|(_, c)| unit_char(*c))
        .last()
        .map(|(i, _)| i)?;
    let (number, unit) = (text[..start].trim_end(), &text[start..]);
    let before = number.chars().last()?;
    // A word of the expression syntax (sqrt) or a bare answer word is not a unit, and the
    // number must end as numbers do.
    if unit.chars().count() > 12
        || !unit.starts_with(|c: char| c.is_alphabetic() || c == 'µ' || c == '°')
        || unit.to_lowercase().starts_with("sqrt")
        || !(before.is_ascii_digit() || before == ')')
    {
        return None;
    }
    let reads = !matches!(
        read_value(number),
        Given::Unreadable(_) | Given::TooLarge(_) | Given::NoHit | Given::Hit
    );
    reads.then(|| (number.to_owned(), unit.to_owned()))
}

/// The units written after the numbers of an answer's strings (a vector typed in one
/// string, or item by item), in order.
pub fn units_in(value: &toml::Value) -> Vec<String> {
    match value {
        toml::Value::String(s) => {
            let items = split_vector(s, 3)
                .or_else(|| split_unit_vectors(s))
                .or_else(|| split_vector(s, 6))
                .unwrap_or_else(|| vec![s.clone()]);
            items
                .iter()
                .filter_map(|item| unit_of(item).map(|(_, unit)| unit))
                .collect()
        }
        toml::Value::Array(items) => items.iter().flat_map(units_in).collect(),
        toml::Value::Table(table) => table.values().flat_map(units_in).collect(),
        _ => Vec::new(),
    }
}

/// A value typed as text: a field of the exercise page, or a quoted TOML string. A unit
/// after the number is read past ([`unit_of`]).
pub fn read_value(written: &str) -> Given {
    if let Some((number, _)) = unit_of(written) {
        return read_value(&number);
    }
    let lower = written.trim().trim_end_matches('.').to_lowercase();
    if NO_HIT_WORDS.contains(&lower.as_str()) || no_hit_with_reason(&lower) {
        return Given::NoHit;
    }
    if YES_WORDS.contains(&lower.as_str()) {
        return Given::Hit;
    }
    let bare = bare(written);
    let text = bare.as_str();
    // An exact value and its decimal together, "3 − 2√10/5 ≈ 1,735": both judged.
    if let Some((left, right)) = text.rsplit_once('≈')
        && !left.trim().is_empty()
        && let (Given::Exact(exact), Given::Decimal { value, figures }) =
            (read_value(left), read_value(right))
    {
        return Given::Both {
            exact,
            decimal: value,
            figures,
        };
    }
    if let Some(decimal) = as_decimal(text)
        && let Ok(value) = Exact::parse(&decimal)
    {
        return Given::Decimal {
            figures: figures(&decimal),
            value,
        };
    }
    match crate::exact::within_cpu_time(ANSWER_CPU_TIME, || Exact::parse(&as_expression(text))) {
        Ok(Ok(x)) => Given::Exact(x),
        Ok(Err(e)) if e.too_large => Given::TooLarge(written.to_owned()),
        Ok(Err(_)) => Given::Unreadable(written.to_owned()),
        Err(_) => Given::TooLarge(written.to_owned()),
    }
}

/// A given value from its TOML value and, for a float, the literal as written.
fn given_of(value: &toml::Value, literal: Option<&str>) -> Given {
    match value {
        toml::Value::Integer(i) => Given::Exact(Exact::from(*i)),
        toml::Value::Float(f) if f.is_finite() => {
            let text = literal.map_or_else(|| f.to_string(), |l| l.replace('_', ""));
            match Exact::parse(&text) {
                Ok(value) => Given::Decimal {
                    figures: figures(&text),
                    value,
                },
                Err(_) => Given::Unreadable(text),
            }
        }
        toml::Value::String(s) => read_value(s),
        toml::Value::Boolean(true) => Given::Hit,
        toml::Value::Boolean(false) => Given::NoHit,
        other => Given::Unreadable(other.to_string()),
    }
}

/// The literals of a TOML array or value, in order: numbers and strings, not the
/// brackets, commas and spaces around them.
fn literals(text: &str) -> Vec<String> {
    let separator = |c: char| matches!(c, '[' | ']' | ',' | ' ' | '\t' | '\n' | '\r');
    let mut out = Vec::new();
    let mut chars = text.char_indices().peekable();
    while let Some((i, c)) = chars.next() {
        match c {
            c if separator(c) => {}
            '"' | '\'' => {
                let mut end = i + 1;
                while let Some((j, d)) = chars.next() {
                    end = j;
                    if d == '\\' {
                        chars.next();
                    } else if d == c {
                        break;
                    }
                }
                out.push(text[i..=end.min(text.len() - 1)].to_owned());
            }
            _ => {
                let mut end = i + c.len_utf8();
                while let Some(&(j, d)) = chars.peek() {
                    if separator(d) {
                        break;
                    }
                    end = j + d.len_utf8();
                    chars.next();
                }
                out.push(text[i..end].to_owned());
            }
        }
    }
    out
}

/// A catalogue sentence with its capital-letter placeholders filled, and its plural forms
/// `{NAME?one|many}` chosen by the number NAME stands for, by the catalogue's
/// `plural_rule` (`one`: only 1 takes the singular, as in English; `zero_one`: 0 and 1
/// do, as in French).
pub fn say(t: &Strings, key: &str, fill: &[(&str, &str)]) -> String {
    let mut sentence = t.get(key).cloned().unwrap_or_else(|| key.to_owned());
    let zero_one = t.get("plural_rule").is_some_and(|r| r == "zero_one");
    for (name, value) in fill {
        let open = format!("{{{name}?");
        while let Some(at) = sentence.find(&open) {
            let after = at + open.len();
            let Some(close) = sentence[after..].find('}').map(|c| after + c) else {
                break;
            };
            let singular = value
                .parse::<u64>()
                .is_ok_and(|n| n == 1 || (zero_one && n == 0));
            let forms = sentence[after..close].to_owned();
            let (one, many) = forms.split_once('|').unwrap_or((&forms, ""));
            let chosen = if singular { one } else { many }.to_owned();
            sentence.replace_range(at..=close, &chosen);
        }
        sentence = sentence.replace(name, value);
    }
    sentence
}

/// One step's values as read from an answers file.
pub type Answers = Vec<(Step, Vec<Given>)>;

/// Reads an answers file for a problem with these steps; `file` names it in errors,
/// written in the language of `t` (the catalogue's `check_error_*` sentences).
pub fn read_answers(
    text: &str,
    file: &str,
    known: &[Step],
    t: &Strings,
) -> Result<Answers, ProblemError> {
    let table: BTreeMap<String, Spanned<toml::Value>> =
        toml::from_str(text).map_err(|e| syntax_error(text, file, e.span(), t))?;
    if table.is_empty() {
        return Err(answers_error(
            text,
            file,
            None,
            say(t, "check_error_empty", &[]),
        ));
    }
    read_steps(text, file, &table, known, t)
}

/// Reads a scene's answers file: the scene's own steps (`known`) at the top, and each
/// object's (`objects[k]` for object k + 1) in its table `[objects.N]`. Returns the
/// scene's answers, and each answered object's number with its answers.
/// A lit scene's `shading` table as TOML reads it, each value with its place.
#[derive(serde::Deserialize)]
struct ShadingTables {
    shading: ShadingTable,
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct ShadingTable {
    point: Option<Spanned<toml::Value>>,
    eyev: Option<Spanned<toml::Value>>,
    normalv: Option<Spanned<toml::Value>>,
    surface: Option<Spanned<toml::Value>>,
    schlick: Option<Spanned<toml::Value>>,
    colour: Option<Spanned<toml::Value>>,
    #[serde(default)]
    lights: BTreeMap<Spanned<String>, BTreeMap<String, Spanned<toml::Value>>>,
    #[serde(default)]
    reflected: BTreeMap<String, Spanned<toml::Value>>,
    #[serde(default)]
    refracted: BTreeMap<String, Spanned<toml::Value>>,
}

/// A scene's answers: its own steps, and each object's and each group's that were given,
/// by their numbers from 1.
pub struct SceneAnswers {
    /// The scene's own steps.
    pub scene: Answers,
    /// Each object's, by its number from 1.
    pub objects: Vec<(usize, Answers)>,
    /// Each group's, by its number from 1.
    pub groups: Vec<(usize, Answers)>,
}

/// Reads a scene's answers: its own steps (`known`), each object's under `[objects.N]`
/// and each group's under `[groups.N]`, `objects[k]` and `groups[k]` the steps each may
/// give.
pub fn read_scene_answers(
    text: &str,
    file: &str,
    known: &[Step],
    objects: &[Vec<Step>],
    groups: &[Vec<Step>],
    t: &Strings,
) -> Result<SceneAnswers, ProblemError> {
    type Numbered = BTreeMap<Spanned<String>, BTreeMap<String, Spanned<toml::Value>>>;
    #[derive(serde::Deserialize)]
    struct Tables {
        #[serde(default)]
        objects: Numbered,
        #[serde(default)]
        groups: Numbered,
    }
    let error = |span, message| answers_error(text, file, span, message);
    let mut table: BTreeMap<String, Spanned<toml::Value>> =
        toml::from_str(text).map_err(|e| syntax_error(text, file, e.span(), t))?;
    let tables: Tables = toml::from_str(text).map_err(|e| {
        error(
            e.span(),
            say(
                t,
                "check_error_objects",
                &[("COUNT", &objects.len().to_string())],
            ),
        )
    })?;
    table.remove("objects");
    if !groups.is_empty() {
        table.remove("groups");
    }
    if table.is_empty() && tables.objects.is_empty() && tables.groups.is_empty() {
        return Err(error(None, say(t, "check_error_empty", &[])));
    }
    // The illumination's steps, `shading.…`: TOML reads them as nested tables, put back
    // under their dotted names.
    if table.remove("shading").is_some() {
        let names: Vec<&str> = known.iter().map(|s| s.name()).collect();
        let unknown = |span| {
            error(
                span,
                say(
                    t,
                    "check_error_step",
                    &[
                        ("KEY", "shading"),
                        ("HINT", ""),
                        ("STEPS", &names.join(", ")),
                    ],
                ),
            )
        };
        let shading: ShadingTables = toml::from_str(text).map_err(|e| unknown(e.span()))?;
        let s = shading.shading;
        let leaves = [
            ("point", s.point),
            ("eyev", s.eyev),
            ("normalv", s.normalv),
            ("surface", s.surface),
            ("schlick", s.schlick),
            ("colour", s.colour),
        ];
        for (name, value) in leaves {
            if let Some(v) = value {
                table.insert(format!("shading.{name}"), v);
            }
        }
        for (k, parts) in s.lights {
            for (part, v) in parts {
                table.insert(format!("shading.lights.{}.{part}", k.get_ref()), v);
            }
        }
        for (name, entries) in [("reflected", s.reflected), ("refracted", s.refracted)] {
            for (part, v) in entries {
                table.insert(format!("shading.{name}.{part}"), v);
            }
        }
    }
    let scene = read_steps(text, file, &table, known, t)?;
    // Each numbered table, its number checked against how many there are.
    let numbered = |tables: &Numbered, steps: &[Vec<Step>], message: &str| {
        let mut out = Vec::new();
        for (number, given) in tables {
            let k = number
                .get_ref()
                .parse::<usize>()
                .ok()
                .filter(|k| (1..=steps.len()).contains(k))
                .ok_or_else(|| {
                    error(
                        Some(number.span()),
                        say(t, message, &[("COUNT", &steps.len().to_string())]),
                    )
                })?;
            out.push((k, read_steps(text, file, given, &steps[k - 1], t)?));
        }
        Ok::<_, ProblemError>(out)
    };
    Ok(SceneAnswers {
        scene,
        objects: numbered(&tables.objects, objects, "check_error_objects")?,
        groups: numbered(&tables.groups, groups, "check_error_groups")?,
    })
}

/// A TOML syntax error at `span`: what to write, with the line as it should be when the
/// error is an unquoted decimal comma (`b = -3,75` → `b = "-3,75"`).
fn syntax_error(text: &str, file: &str, span: Option<Range<usize>>, t: &Strings) -> ProblemError {
    let line = span.as_ref().and_then(|s| {
        let start = text[..s.start.min(text.len())]
            .rfind('\n')
            .map_or(0, |i| i + 1);
        let end = text[start..].find('\n').map_or(text.len(), |i| start + i);
        quote_advice(&text[start..end])
    });
    let message = match line {
        Some(quoted) => say(t, "check_error_decimal_comma", &[("LINE", &quoted)]),
        None => say(t, "check_error_syntax", &[]),
    };
    answers_error(text, file, span, message)
}

fn answers_error(
    text: &str,
    file: &str,
    span: Option<Range<usize>>,
    message: String,
) -> ProblemError {
    ProblemError {
        limit: false,
        file: file.to_owned(),
        place: span.map(|s| Place::of(text, s.start)),
        message,
    }
}

/// Whether an array's text has a decimal comma TOML read as two numbers: a digit, a
/// comma and a digit with no space between (`[-0,470, 2,26, 0]`).
fn decimal_comma_in_array(literal: &str) -> bool {
    let b = literal.as_bytes();
    (1..b.len().saturating_sub(1))
        .any(|i| b[i] == b',' && b[i - 1].is_ascii_digit() && b[i + 1].is_ascii_digit())
}

/// The advice for an unquoted decimal comma at the start of `line` (`b = -3,75`): the
/// line as it should be written, `b = "-3,75"`; `None` when the line is not such a value.
fn quote_advice(line: &str) -> Option<String> {
    let (name, value) = line.split_once('=')?;
    let (name, value) = (name.trim(), value.trim());
    let digits = value.trim_start_matches(['-', '+', '−']);
    let (int, frac) = digits.split_once(',')?;
    let numeric = |s: &str| !s.is_empty() && s.chars().all(|c| c.is_ascii_digit());
    let named = !name.is_empty()
        && name
            .chars()
            .all(|c| c.is_alphanumeric() || c == '_' || c == '.');
    (named && numeric(int) && numeric(frac)).then(|| format!("{name} = \"{value}\""))
}

/// The steps of one table of an answers file, each value with its literal from `text`.
fn read_steps(
    text: &str,
    file: &str,
    table: &BTreeMap<String, Spanned<toml::Value>>,
    known: &[Step],
    t: &Strings,
) -> Result<Answers, ProblemError> {
    let error =
        |span: Option<Range<usize>>, message: String| answers_error(text, file, span, message);
    // The numbers of an array (a matrix's rows one after the other), each with its literal.
    let list = |v: &toml::Value, span: &Range<usize>, n: usize, what: &str| {
        // "none" for a vector (a point with no normal, a miss's point): no value.
        if let toml::Value::String(one) = v
            && read_value(one) == Given::NoHit
        {
            return Ok(vec![Given::NoHit]);
        }
        // A vector typed in one string, "(−0,470 ; 2,265 ; 0)": its items, read as typed.
        if let toml::Value::String(one) = v
            && n > 1
            && let Some(parts) =
                split_vector(one, n).or_else(|| (n == 3).then(|| split_unit_vectors(one))?)
        {
            return Ok(parts.iter().map(|p| read_value(p)).collect::<Vec<Given>>());
        }
        let items: Vec<&toml::Value> = match v {
            toml::Value::Array(a) => a
                .iter()
                .flat_map(|x| match x {
                    toml::Value::Array(row) => row.iter().collect::<Vec<_>>(),
                    other => vec![other],
                })
                .collect(),
            _ => Vec::new(),
        };
        if items.len() != n {
            // This step is unreadable, said with what to write; the others are judged.
            let (n, found) = (n.to_string(), items.len().to_string());
            let key = if decimal_comma_in_array(&text[span.clone()]) {
                "check_error_count_comma"
            } else {
                "check_error_count"
            };
            let sentence = say(t, key, &[("WHAT", what), ("COUNT", &n), ("FOUND", &found)]);
            return Ok(vec![Given::Malformed(sentence)]);
        }
        let written = literals(&text[span.clone()]);
        let written = (written.len() == n).then_some(written);
        Ok(items
            .into_iter()
            .enumerate()
            .map(|(k, x)| given_of(x, written.as_ref().map(|w| w[k].as_str())))
            .collect::<Vec<Given>>())
    };
    let mut out = Vec::new();
    for (key, value) in table {
        let span = value.span();
        let Some(step) = known.iter().copied().find(|s| s.name() == key) else {
            let names: Vec<&str> = known.iter().map(|s| s.name()).collect();
            return Err(error(
                Some(span),
                say(
                    t,
                    "check_error_step",
                    &[
                        ("KEY", key),
                        ("HINT", &crate::lang::hint(key, &names)),
                        ("STEPS", &names.join(", ")),
                    ],
                ),
            ));
        };
        let v = value.get_ref();
        let given = match step {
            Step::RayObject => 'ray: {
                let malformed = || vec![Given::Malformed(say(t, "check_error_ray_object", &[]))];
                let toml::Value::Table(table) = v else {
                    break 'ray malformed();
                };
                if table.len() != 2 {
                    break 'ray malformed();
                }
                // The inline table again, with the spans of its two arrays.
                let spans: Option<BTreeMap<String, BTreeMap<String, Spanned<toml::Value>>>> =
                    toml::from_str(&format!("v = {}", &text[span.clone()])).ok();
                let mut g = Vec::new();
                for part in ["origin", "direction"] {
                    let Some(toml::Value::Array(items)) = table.get(part) else {
                        break 'ray malformed();
                    };
                    if items.len() != 3 {
                        break 'ray malformed();
                    }
                    let written = spans
                        .as_ref()
                        .and_then(|s| s.get("v")?.get(part).map(Spanned::span))
                        .map(|s| literals(&text[span.start + s.start - 4..span.start + s.end - 4]))
                        .filter(|w| w.len() == 3);
                    g.extend(
                        items
                            .iter()
                            .enumerate()
                            .map(|(k, x)| given_of(x, written.as_ref().map(|w| w[k].as_str()))),
                    );
                }
                g
            }
            Step::Hit
            | Step::BoxHit
            | Step::Work(..)
            | Step::Triangle
            | Step::U
            | Step::V
            | Step::FirstHit
            | Step::T => {
                vec![given_of(v, Some(&text[span.clone()]))]
            }
            // The colour seen, on 8 bits.
            _ if step.takes_rgb8() && rgb8_of(v).is_some() => rgb8_of(v).unwrap_or_default(),
            // A one-number illumination step may be written bare, as t is.
            Step::Shade(s) if s.size() == 1 && !matches!(v, toml::Value::Array(_)) => {
                vec![given_of(v, Some(&text[span.clone()]))]
            }
            _ => list(v, &span, step.size(), key)?,
        };
        out.push((step, given));
    }
    out.sort_by_key(|(s, _)| *s);
    Ok(out)
}

/// `v` correctly rounded to `figures` significant figures, as text with a point.
pub(super) fn rounded(v: f64, figures: usize) -> String {
    Exact::from_f64(v)
        .unwrap_or_default()
        .to_decimal(figures)
        .format(true, '.')
}

/// Whether `given` is `value` by the rule that accepts a right answer: within `margin`, or
/// a decimal that is `value` correctly rounded to the figures written, with at least
/// `sig_figs` of them. A mistake is named by it, and an error carried forward.
pub(super) fn agrees(given: &Given, value: f64, margin: f64, sig_figs: usize) -> bool {
    if let Given::Rgb8(b) = given {
        return rgb8_agrees(*b, value);
    }
    let Some(x) = given.to_f64() else {
        return false;
    };
    if (x - value).abs() <= margin {
        return true;
    }
    match given {
        Given::Decimal {
            value: written,
            figures,
        } if *figures >= sig_figs && value.is_finite() => {
            Exact::parse(&rounded(value, *figures)).is_ok_and(|r| r == *written)
        }
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_calculators_forms_and_the_slides_unit_vectors() {
        let exact = |s: &str| Given::Exact(Exact::parse(s).unwrap());
        assert_eq!(read_value("3-2*10^(1/2)/5"), exact("3 - 2*sqrt(10)/5"));
        assert_eq!(read_value("10**0.5"), exact("sqrt(10)"));
        assert_eq!(read_value("(2+3)^0.5"), exact("sqrt(5)"));
        assert_eq!(read_value("sqrt(4)^½"), exact("sqrt(2)"));
        // A power that only starts as ½ is not one.
        assert!(matches!(read_value("2^0.55"), Given::Unreadable(_)));
        let split = |s: &str| split_unit_vectors(s);
        assert_eq!(
            split("7√2/10 i + √2/10 j").unwrap(),
            ["7√2/10", "√2/10", "0"]
        );
        assert_eq!(split("3i + 4j").unwrap(), ["3", "4", "0"]);
        assert_eq!(split("-i + 2·j − k").unwrap(), ["-1", "2", "-1"]);
        assert_eq!(
            split("(1 - 2)k + 1e-3 i").unwrap(),
            ["1e-3", "0", "(1 - 2)"]
        );
        assert_eq!(split("3i + 4i"), None, "an axis twice");
        assert_eq!(split("pi"), None, "a word ending in i");
        assert_eq!(split("3 + 4j"), None, "a term without its vector");
        assert_eq!(
            read_value("3 − 2√10/5 ≈ 1,735"),
            Given::Both {
                exact: Exact::parse("3 - 2*sqrt(10)/5").unwrap(),
                decimal: Exact::parse("1.735").unwrap(),
                figures: 4
            }
        );
        for none in ["Ø", "ø", "pas de solution", "aucune (Δ < 0)", "none: Δ < 0"] {
            assert_eq!(read_value(none), Given::NoHit, "{none}");
        }
        // "non" followed by a number is no reason: unreadable, not "none".
        assert!(matches!(read_value("non 3"), Given::Unreadable(_)));
        assert_eq!(rgb_function("rgb(67, 34, 13)"), Some([67, 34, 13]));
        assert_eq!(rgb_function("RGB(1 0 0)"), Some([1, 0, 0]));
        assert_eq!(rgb_function("rgb(256, 0, 0)"), None);
        assert_eq!(quote_advice("b = -3,75").as_deref(), Some("b = \"-3,75\""));
        assert_eq!(quote_advice("b = \"-3,75\""), None);
    }

    #[test]
    fn the_forms_students_type() {
        let exact = |s: &str| Given::Exact(Exact::parse(s).unwrap());
        assert_eq!(read_value("3 − 2√10/5"), exact("3 - 2*sqrt(10)/5"));
        assert_eq!(read_value("7√2/10"), exact("7*sqrt(2)/10"));
        assert_eq!(read_value("2"), exact("2"));
        assert_eq!(read_value(" Aucune "), Given::NoHit);
        assert_eq!(
            read_value("1,735"),
            Given::Decimal {
                value: Exact::parse("1.735").unwrap(),
                figures: 4
            }
        );
        assert_eq!(
            read_value("−0,0140"),
            Given::Decimal {
                value: Exact::parse("-0.014").unwrap(),
                figures: 3
            }
        );
        assert!(matches!(read_value("3 -"), Given::Unreadable(_)));
        assert_eq!(as_decimal("12"), None);
        assert_eq!(as_decimal("1e-3").as_deref(), Some("1e-3"));
        assert_eq!(figures("0.990"), 3);
        assert_eq!(figures("1.20e5"), 3);
    }

    #[test]
    fn decorations_and_vectors_in_one_string() {
        assert_eq!(bare("t = 1,735"), "1,735");
        assert_eq!(bare("t ≈ 1,735"), "1,735");
        assert_eq!(bare("≈1,735"), "1,735");
        assert_eq!(bare(" − 3,75"), "−3,75");
        assert_eq!(bare("3−2√10÷5"), "3−2√10/5");
        // An expression is not a step's name.
        assert_eq!(bare("2*3 = 6"), "2*3 = 6");
        let v = |s: &str| split_vector(s, 3);
        let items = |a: [&str; 3]| Some(a.map(str::to_owned).to_vec());
        assert_eq!(v("(−0,470 ; 2,265 ; 0)"), items(["−0,470", "2,265", "0"]));
        assert_eq!(v("[−0.470 2.265 0]"), items(["−0.470", "2.265", "0"]));
        assert_eq!(v("−0,470;2,265;0"), items(["−0,470", "2,265", "0"]));
        assert_eq!(v("(1, 2, 3)"), items(["1", "2", "3"]));
        assert_eq!(v("1,5"), None);
        assert_eq!(read_value("Pas d'intersection."), Given::NoHit);
        assert_eq!(read_value("∅"), Given::NoHit);
    }
}
