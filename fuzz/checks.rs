//! The properties the fuzz targets check, shared with `tests/suite/fuzz_corpus.rs`, which replays
//! the stored corpus through them on every `cargo test` (no nightly toolchain needed).
//! Each check panics on a violation; returning normally means the input was handled.

use raysteps::exact::Exact;
use raysteps::geometry::scalar::Scalar;
use raysteps::interval::Interval;
use raysteps::problem::Problem;
use raysteps::solve::{Formulas, solve, solve_with};

/// Any text: the problem reader answers a problem or an error with a place, never panics.
pub fn problem_parser(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Err(e) = Problem::from_toml(text, "fuzz.toml") {
        assert!(!e.message.is_empty());
        assert!(
            !e.message.contains('\n') || e.message.lines().count() < 4,
            "{e}"
        );
    }
}

/// Any text: the expression reader answers a value or an error with its column; a value's
/// plain text reads back as the same value.
pub fn expression_parser(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if text.len() > 200 {
        return;
    }
    match Exact::parse(text) {
        Ok(v) => {
            if v.field_size() <= 4 {
                let back = Exact::parse(&v.to_plain()).expect("printed text reads back");
                assert_eq!(back, v, "{text} printed as {}", v.to_plain());
            }
        }
        Err(e) => assert!(
            e.column >= 1 && e.column <= text.chars().count() + 1,
            "{text}: {e}"
        ),
    }
}

/// A small program of exact operations: its value lies in the interval that outward-rounded
/// f64 computes for the same program, and its sign agrees wherever the interval excludes 0.
pub fn exact_against_f64(data: &[u8]) {
    let mut stack: Vec<(Exact, Interval<f64>)> = Vec::new();
    for chunk in data.chunks(2).take(16) {
        let (op, arg) = (chunk[0] % 6, i64::from(*chunk.get(1).unwrap_or(&1)) - 128);
        match op {
            0 | 1 => {
                let d = (arg.rem_euclid(9)) + 1;
                let q = Exact::ratio(arg, d);
                let i = Interval::<f64>::from_exact(&q);
                stack.push((q, i));
            }
            2..=4 if stack.len() >= 2 => {
                let (b, ib) = stack.pop().unwrap();
                let (a, ia) = stack.pop().unwrap();
                stack.push(match op {
                    2 => (&a + &b, ia + ib),
                    3 => (&a - &b, ia - ib),
                    _ => (&a * &b, ia * ib),
                });
            }
            5 if !stack.is_empty() => {
                let (a, ia) = stack.pop().unwrap();
                let ia = if ia.lo >= 0.0 {
                    ia
                } else if ia.hi <= 0.0 {
                    Interval {
                        lo: -ia.hi,
                        hi: -ia.lo,
                    }
                } else {
                    Interval {
                        lo: 0.0,
                        hi: ia.hi.max(-ia.lo),
                    }
                };
                let a = a.abs();
                if a.field_size() >= 3 {
                    stack.push((a, ia));
                    continue;
                }
                let (Ok(r), Ok(ir)) = (a.sqrt(), ia.sqrt()) else {
                    continue;
                };
                stack.push((r, ir));
            }
            _ => {}
        }
    }
    for (x, i) in &stack {
        let (Some(lo), Some(hi)) = (exact_f64(i.lo), exact_f64(i.hi)) else {
            continue;
        };
        assert!(lo <= *x && *x <= hi, "{x} outside [{}, {}]", i.lo, i.hi);
        if !i.contains_zero() {
            assert_eq!(x.sign(), i.sign(), "{x}");
        }
    }
}

fn exact_f64(v: f64) -> Option<Exact> {
    Exact::from_f64(v)
}

/// A problem built from bytes: exact and f64 solve it, M·M⁻¹ = I exactly, the world hit is
/// M times the object hit exactly, and where the interval twin decides, f64 agrees with
/// exact on hit or miss and every exact t lies in its enclosure.
pub fn whole_solve(data: &[u8]) {
    if data.len() < 14 {
        return;
    }
    let small = |b: u8| i64::from(b % 9) - 4;
    let nonzero = |b: u8| i64::from(b % 4) + 1;
    let text = format!(
        "[object]\nshape = \"{}\"\nscale = [{}, {}, {}]\nrotate = [{}, {}, {}]\ntranslate = [{}, {}, {}]\n\
         [ray]\norigin = [{}, {}, {}]\ndirection = [{}, {}, {}]\n",
        if data[0].is_multiple_of(4) {
            "plane"
        } else {
            "sphere"
        },
        nonzero(data[1]),
        nonzero(data[2]),
        nonzero(data[3]),
        15 * small(data[4]),
        15 * small(data[5]),
        15 * small(data[6]),
        small(data[7]),
        small(data[8]),
        small(data[9]),
        small(data[10]) * 3,
        small(data[11]) * 3,
        small(data[12]) * 3,
        small(data[13]),
        small(*data.get(14).unwrap_or(&1)),
        small(*data.get(15).unwrap_or(&2)),
    );
    let Ok(problem) = Problem::from_toml(&text, "fuzz.toml") else {
        return;
    };
    // A refusal (a ray lying in its plane) is an answer; floats may round past it.
    let Ok(exact) = solve_with::<Exact>(&problem, Formulas::Textbook) else {
        return;
    };
    assert!(exact.inverse_checks, "{text}");
    for h in &exact.hits {
        assert_eq!(h.point_world, h.point_world_from_object, "{text}");
    }
    let twin = solve::<Interval<f64>>(&problem);
    let float = solve::<f64>(&problem);
    if let (Ok(twin), Ok(float)) = (twin, float)
        && raysteps::solve::decided(&twin)
        && twin.hits.len() == exact.hits.len()
    {
        assert_eq!(
            float.first_hit.is_some(),
            exact.first_hit.is_some(),
            "{text}"
        );
        for (e, i) in exact.hits.iter().zip(&twin.hits) {
            let (lo, hi) = (exact_f64(i.t.lo).unwrap(), exact_f64(i.t.hi).unwrap());
            assert!(
                lo <= e.t && e.t <= hi,
                "{text}: t = {} outside [{}, {}]",
                e.t,
                i.t.lo,
                i.t.hi
            );
        }
    }
}

/// The control sequences the LaTeX escapers write themselves; any other in their output
/// came from the input.
const ESCAPER_COMMANDS: &[&str] = &[
    "textbackslash",
    "textasciicircum",
    "textasciitilde",
    "textless",
    "textgreater",
    "textbar",
    "textquotedbl",
    "textdegree",
    "textminus",
    "times",
    "cdot",
    "approx",
    "leq",
    "geq",
    "neq",
    "surd",
    "infty",
    "rightarrow",
    "pm",
    "mp",
    "emph",
    "textbf",
    "texttt",
    "begin",
    "end",
    "item",
    "{",
    "}",
    "$",
    "&",
    "#",
    "%",
    "_",
    "\\",
];

/// Any text: the LaTeX title escaper and the statement translator write no `^^`, no
/// active `~`, no comment or parameter character, and no control sequence but their own,
/// outside the math they kept, which the math filter accepts.
pub fn tex_escaper(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    for (out, statement) in [
        (raysteps::document::escape::latex_text(text), false),
        (raysteps::document::escape::latex_statement(text), true),
    ] {
        // The escapers' own math: one symbol between dollars ($\theta$, $_0$).
        let mut prose = String::new();
        let mut math = String::new();
        let mut in_math = false;
        let chars: Vec<char> = out.chars().collect();
        let mut i = 0;
        while i < chars.len() {
            let c = chars[i];
            if c == '\\' && i + 1 < chars.len() {
                let target = if in_math { &mut math } else { &mut prose };
                target.push(c);
                target.push(chars[i + 1]);
                i += 2;
                continue;
            }
            if c == '$' {
                if in_math {
                    assert!(
                        raysteps::document::escape::math_is_safe(&math)
                            || (!statement && math.chars().count() < 12),
                        "unsafe math ${math}$ from {text:?}"
                    );
                    math.clear();
                }
                in_math = !in_math;
            } else if in_math {
                math.push(c);
            } else {
                prose.push(c);
            }
            i += 1;
        }
        assert!(!in_math, "an unclosed formula from {text:?}: {out}");
        assert!(!prose.contains("^^"), "^^ from {text:?}: {out}");
        let chars: Vec<char> = prose.chars().collect();
        for (k, &c) in chars.iter().enumerate() {
            let escaped = k > 0 && chars[k - 1] == '\\';
            if matches!(c, '~' | '%' | '#' | '&' | '^') {
                assert!(escaped, "a raw {c:?} from {text:?}: {out}");
            }
            if c == '\\' && !escaped {
                let name: String = chars[k + 1..]
                    .iter()
                    .take_while(|c| c.is_ascii_alphabetic())
                    .collect();
                let name = if name.is_empty() {
                    chars.get(k + 1).map(|c| c.to_string()).unwrap_or_default()
                } else {
                    name
                };
                assert!(
                    ESCAPER_COMMANDS.contains(&name.as_str()),
                    "\\{name} from {text:?}: {out}"
                );
            }
        }
    }
}

/// Any text, as a statement's Markdown and as a formula: the page's HTML holds no element
/// or attribute that runs or loads anything.
pub fn html_escaper(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let markdown = raysteps::document::escape::markdown_statement(text);
    for html in [
        raysteps::document::html::from_markdown(&markdown),
        raysteps::document::html::mathml(text, false),
        raysteps::document::html::clean_mathml(text),
    ] {
        let lower = html.to_ascii_lowercase();
        for bad in [
            "<script", "<img", "<iframe", "<object", "<embed", "<svg", "<style", "<link", "<meta",
            "<base",
        ] {
            assert!(!lower.contains(bad), "{bad} from {text:?}: {html}");
        }
        // Inside every tag: no event handler, no source to load.
        let mut rest = lower.as_str();
        while let Some(at) = rest.find('<') {
            let tag = &rest[at..rest[at..].find('>').map_or(rest.len(), |e| at + e)];
            assert!(
                !tag.contains(" on") && !tag.contains(" src="),
                "{tag} from {text:?}"
            );
            rest = &rest[at + 1..];
        }
    }
}

/// Whether a character would act on a terminal instead of showing: a control (C0, C1,
/// DEL) or a bidirectional override or isolate.
fn acts_on_a_terminal(c: char) -> bool {
    c.is_control()
        || matches!(
            c,
            '\u{061c}' | '\u{200e}' | '\u{200f}' | '\u{202a}'..='\u{202e}' | '\u{2066}'..='\u{2069}'
        )
}

/// Any text, as a message or a report's line for the terminal: nothing in it acts on the
/// terminal (no escape sequence, carriage return, bell, or override); a report keeps its
/// line breaks and nothing else.
pub fn terminal_escaper(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let line = raysteps::document::escape::terminal_text(text);
    assert!(
        !line.chars().any(acts_on_a_terminal),
        "{text:?} printed as {line:?}"
    );
    let report = raysteps::document::escape::terminal_lines(text);
    assert!(
        !report.chars().any(|c| c != '\n' && acts_on_a_terminal(c)),
        "{text:?} printed as {report:?}"
    );
    assert_eq!(report.lines().count(), text.lines().count(), "{text:?}");
}

/// Whether XML 1.0 allows a character in a document.
fn xml_char(c: char) -> bool {
    matches!(c, '\t' | '\n' | '\r' | '\u{20}'..='\u{d7ff}' | '\u{e000}'..='\u{fffd}' | '\u{10000}'..)
}

/// Any text, as the Moodle quiz writes a title, a question's text and a feedback: only
/// characters XML allows, every `<` and `>` escaped, every `&` an entity's start, and no
/// feedback that ends its cloze field early (an unescaped `}` or `~`).
pub fn xml_writer(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let html = raysteps::document::escape::html_text(text);
    let feedback = raysteps::class::moodle::cloze_feedback(text);
    for written in [&html, &feedback] {
        assert!(
            written.chars().all(xml_char),
            "{text:?} written as {written:?}"
        );
        assert!(
            !written.contains('<') && !written.contains('>'),
            "{written:?}"
        );
        for (at, _) in written.match_indices('&') {
            let entity = &written[at..];
            assert!(
                entity.find(';').is_some_and(|end| end <= 10
                    && entity[1..end]
                        .chars()
                        .all(|c| c.is_ascii_alphanumeric() || c == '#')),
                "a bare & in {written:?}"
            );
        }
    }
    // A feedback ends at an unescaped `}` or `~`: none is left raw.
    assert!(
        !feedback.contains('}') && !feedback.contains('~'),
        "{feedback:?}"
    );
}

/// Any bytes: the image reader answers an image of the size its header gives, or an error,
/// never a panic; no header makes it store more than its pixels; an image it reads writes
/// back as PPM and PNG that read as the same image.
pub fn image_reader(data: &[u8]) {
    use raysteps::figure::raster::{MAX_PIXELS, Raster};
    match Raster::read(data) {
        Ok(image) => {
            let pixels = u64::from(image.width) * u64::from(image.height);
            assert!(pixels <= MAX_PIXELS);
            assert_eq!(image.rgb.len() as u64, 3 * pixels);
            if pixels <= 4096 {
                assert_eq!(Raster::read(&image.to_ppm()).as_ref(), Ok(&image));
                assert_eq!(Raster::read(&image.to_png()).as_ref(), Ok(&image));
            }
        }
        Err(e) => assert!(!e.to_string().is_empty()),
    }
}

/// Any text as an obj model: the reader answers a mesh whose indices stay within its
/// points, or an error at the model's own line; a mesh is built or refused with a
/// sentence naming the model; and a small one's correction, in every text format, holds
/// its `g`/`o` names as text: no control character, no tag and no TeX command of the file.
pub fn obj_reader(data: &[u8]) {
    use raysteps::document::{Format, Options};
    use raysteps::geometry::shape::AnyShape;
    use raysteps::geometry::shape::mesh::Mesh;
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let data = match raysteps::problem::obj::read_obj(text, "fuzz.obj", "fuzz.obj") {
        Ok(data) => data,
        Err(e) => {
            assert_eq!(e.file, "fuzz.obj", "{e}");
            assert!(e.place.is_some() && !e.message.is_empty(), "{e}");
            return;
        }
    };
    let count = data.vertices.len();
    assert!(
        data.triangles
            .iter()
            .flatten()
            .all(|&i| (i as usize) < count)
    );
    if let Some((normals, corners)) = &data.normals {
        assert_eq!(corners.len(), data.triangles.len());
        assert!(
            corners
                .iter()
                .flatten()
                .flatten()
                .all(|&i| (i as usize) < normals.len())
        );
    }
    let names: Vec<String> = data.names.iter().map(|(_, n)| n.clone()).collect();
    let mesh = match Mesh::new(data) {
        Ok(mesh) => mesh,
        Err(e) => {
            assert!(!e.message.is_empty());
            assert!(
                e.file.is_none() || e.file.as_deref() == Some("fuzz.obj"),
                "{e:?}"
            );
            return;
        }
    };
    if mesh.triangles.len() > 16 {
        return;
    }
    let mut problem = Problem::situation_a();
    problem.statement = None;
    problem.object.shape = AnyShape::Mesh(mesh);
    problem.object.transform.clear();
    problem.object.inexact_angles.clear();
    for format in [Format::Markdown, Format::Latex, Format::Html] {
        let options = Options {
            figure: false,
            ..Options::new(format)
        };
        let Ok(document) = raysteps::document::render(&problem, &options) else {
            continue;
        };
        let out = String::from_utf8(document.body).expect("text formats are UTF-8");
        assert!(
            !out.chars()
                .any(|c| c.is_control() && c != '\n' && c != '\t' && c != '\r'),
            "a control character in the {format:?} document"
        );
        for name in &names {
            let raw = |s: &str| name.contains(s) && out.contains(name.as_str());
            match format {
                Format::Html | Format::Markdown => assert!(!raw("<"), "{name:?} raw in {format:?}"),
                Format::Latex => {
                    assert!(!raw("\\") && !raw("#") && !raw("$"), "{name:?} raw in TeX")
                }
                _ => {}
            }
        }
    }
}
