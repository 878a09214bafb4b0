//! The HTML page's body: the Markdown correction through pulldown-cmark, each formula
//! turned into MathML by pulldown-latex, so a browser shows it with no script and no
//! network. Raw HTML in the Markdown is shown as text, never passed through.

use pulldown_cmark::{CowStr, Event, LinkType, Options, Parser, Tag, TagEnd};
use pulldown_latex::config::DisplayMode;
use pulldown_latex::{RenderConfig, Storage};

/// One formula as a `<math>` element, its LaTeX kept as an annotation.
///
/// pulldown-latex writes operators, identifiers and the annotation as given (`<mo><</mo>`),
/// so its output is not trusted: it is read again by [`clean_mathml`], which keeps only
/// well-nested MathML elements with known attributes and escapes every other `<`, `>` and
/// `&`, and the annotation is written here, escaped.
pub fn mathml(tex: &str, display: bool) -> String {
    // The French decimal comma {,} would be spaced as punctuation; as text it is not.
    let source = tex.replace("{,}", "\\text{,}");
    let storage = Storage::new();
    let parser = pulldown_latex::Parser::new(&source, &storage);
    let config = RenderConfig {
        display_mode: if display {
            DisplayMode::Block
        } else {
            DisplayMode::Inline
        },
        annotation: Some(ANNOTATION_MARK),
        ..RenderConfig::default()
    };
    let mut raw = String::new();
    // Writing to a String cannot fail; an unknown command is rendered as an error in red.
    let _ = pulldown_latex::push_mathml(&mut raw, parser, config);
    // pulldown-latex writes the control space `\ ` as an escaped entity, shown literally
    // ("&nbsp;"): the space itself instead.
    let clean = clean_mathml(&raw).replace("<mtext>&amp;nbsp;</mtext>", "<mtext>\u{a0}</mtext>");
    let empty = format!("{ANNOTATION_OPEN}{ANNOTATION_MARK}</annotation>");
    match clean.rfind(&empty) {
        Some(at) => format!(
            "{}{ANNOTATION_OPEN}{}</annotation>{}",
            &clean[..at],
            crate::document::escape::html_text(tex),
            &clean[at + empty.len()..]
        ),
        None => clean,
    }
}

/// A stand-in annotation for pulldown-latex, replaced by the escaped LaTeX source.
const ANNOTATION_MARK: &str = "RAYSTEPS-ANNOTATION";
const ANNOTATION_OPEN: &str = "<annotation encoding=\"application/x-tex\">";

/// The MathML elements a formula may contain (MathML Core and the layout ones
/// pulldown-latex writes).
const MATHML_ELEMENTS: &[&str] = &[
    "math",
    "semantics",
    "annotation",
    "mrow",
    "mi",
    "mo",
    "mn",
    "ms",
    "mtext",
    "mspace",
    "msup",
    "msub",
    "msubsup",
    "mfrac",
    "msqrt",
    "mroot",
    "munder",
    "mover",
    "munderover",
    "mtable",
    "mtr",
    "mtd",
    "mstyle",
    "mpadded",
    "mphantom",
    "menclose",
    "merror",
    "mmultiscripts",
    "mprescripts",
    "none",
];

/// Their attributes: presentation only, none that links, loads or runs anything.
const MATHML_ATTRIBUTES: &[&str] = &[
    "display",
    "encoding",
    "mathvariant",
    "stretchy",
    "fence",
    "separator",
    "lspace",
    "rspace",
    "minsize",
    "maxsize",
    "movablelimits",
    "largeop",
    "symmetric",
    "accent",
    "accentunder",
    "linethickness",
    "displaystyle",
    "scriptlevel",
    "width",
    "height",
    "depth",
    "columnalign",
    "rowalign",
    "columnspacing",
    "rowspacing",
    "columnlines",
    "rowlines",
    "notation",
    "form",
    "class",
    "style",
    "xmlns",
];

/// An attribute value kept as written: lengths, names, colours (`rgb(…)`, `#abc`), and
/// in `style` declarations of those, never a `url(`, an escape or an at-rule.
fn safe_attribute_value(name: &str, value: &str) -> bool {
    let charset = value
        .chars()
        .all(|c| c.is_ascii_alphanumeric() || " .:;#%(),-/".contains(c));
    let lower = value.to_ascii_lowercase();
    let xmlns = name != "xmlns" || value == "http://www.w3.org/1998/Math/MathML";
    charset && xmlns && !lower.contains("url") && !lower.contains("expression")
}

/// One tag as read from the converter's output.
struct RawTag<'a> {
    closing: bool,
    name: &'a str,
    attributes: Vec<(&'a str, &'a str)>,
    self_closing: bool,
    len: usize,
}

/// Reads `<name a="v" …>`, `</name>` or `<name …/>` at the start of `s`, strictly.
fn read_tag(s: &str) -> Option<RawTag<'_>> {
    let bytes = s.as_bytes();
    let mut i = 1;
    let closing = bytes.get(i) == Some(&b'/');
    if closing {
        i += 1;
    }
    let name_start = i;
    while i < bytes.len() && bytes[i].is_ascii_alphanumeric() {
        i += 1;
    }
    let name = &s[name_start..i];
    if name.is_empty() {
        return None;
    }
    let mut attributes = Vec::new();
    loop {
        match bytes.get(i)? {
            b'>' => {
                return Some(RawTag {
                    closing,
                    name,
                    attributes,
                    self_closing: false,
                    len: i + 1,
                });
            }
            b'/' if bytes.get(i + 1) == Some(&b'>') && !closing => {
                return Some(RawTag {
                    closing,
                    name,
                    attributes,
                    self_closing: true,
                    len: i + 2,
                });
            }
            b' ' if !closing => {
                i += 1;
                // `<mspace width="…" />`: the space before the self-closing slash.
                if bytes.get(i) == Some(&b'/') {
                    continue;
                }
                let key_start = i;
                while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'-') {
                    i += 1;
                }
                let key = &s[key_start..i];
                if key.is_empty() || bytes.get(i) != Some(&b'=') || bytes.get(i + 1) != Some(&b'"')
                {
                    return None;
                }
                i += 2;
                let value_start = i;
                while i < bytes.len() && !matches!(bytes[i], b'"' | b'<' | b'>') {
                    i += 1;
                }
                if bytes.get(i) != Some(&b'"') {
                    return None;
                }
                attributes.push((key, &s[value_start..i]));
                i += 1;
            }
            _ => return None,
        }
    }
}

/// MathML as it may appear in a page: well-nested elements of `MATHML_ELEMENTS` with
/// safe attributes, and text in which every `<`, `>` and stray `&` is escaped. Whatever
/// the input, the output opens no other element and closes every element it opens.
pub fn clean_mathml(raw: &str) -> String {
    let mut out = String::with_capacity(raw.len() + 16);
    let mut open: Vec<&str> = Vec::new();
    let mut rest = raw;
    while let Some(c) = rest.chars().next() {
        if c == '<'
            && let Some(tag) = read_tag(rest)
        {
            let known = MATHML_ELEMENTS.contains(&tag.name)
                && tag
                    .attributes
                    .iter()
                    .all(|(k, v)| MATHML_ATTRIBUTES.contains(k) && safe_attribute_value(k, v));
            let nests = !tag.closing || open.last() == Some(&tag.name);
            if known && nests {
                if tag.closing {
                    open.pop();
                    out.push_str("</");
                    out.push_str(tag.name);
                    out.push('>');
                } else {
                    out.push('<');
                    out.push_str(tag.name);
                    for (k, v) in &tag.attributes {
                        out.push_str(&format!(" {k}=\"{v}\""));
                    }
                    if tag.self_closing {
                        out.push_str("/>");
                    } else {
                        out.push('>');
                        open.push(tag.name);
                    }
                }
                rest = &rest[tag.len..];
                continue;
            }
        }
        match c {
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '&' if !starts_with_entity(rest) => out.push_str("&amp;"),
            _ => out.push(c),
        }
        rest = &rest[c.len_utf8()..];
    }
    while let Some(name) = open.pop() {
        out.push_str("</");
        out.push_str(name);
        out.push('>');
    }
    out
}

/// `&name;`, `&#123;` or `&#x1F;` at the start of `s`.
fn starts_with_entity(s: &str) -> bool {
    let body = &s[1..];
    let end = body.find(';').unwrap_or(0);
    let name = &body[..end];
    end > 0
        && end <= 10
        && (name.chars().all(|c| c.is_ascii_alphanumeric())
            || name.strip_prefix('#').is_some_and(|n| {
                n.strip_prefix('x').map_or_else(
                    || n.chars().all(|c| c.is_ascii_digit()),
                    |h| !h.is_empty() && h.chars().all(|c| c.is_ascii_hexdigit()),
                ) && !n.is_empty()
            }))
}

/// Link targets a page may follow: the web, mail, places in the page, and another page of
/// the same folder (`exercise-01.html`, as a set of exercise pages links them).
fn safe_link(url: &str) -> bool {
    let lower = url.trim().to_ascii_lowercase();
    let sibling_page = lower.ends_with(".html")
        && !lower.starts_with('.')
        && lower
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.'));
    sibling_page
        || ["https://", "http://", "mailto:", "#"]
            .iter()
            .any(|p| lower.starts_with(p))
}

/// Images a self-contained page may show: embedded PNG only (the figure).
fn safe_image(url: &str) -> bool {
    url.starts_with("data:image/png;base64,")
}

/// The correction's body as HTML.
pub fn from_markdown(markdown: &str) -> String {
    // A link or image that fails its check loses its target and keeps its text.
    let mut dropped: Vec<bool> = Vec::new();
    let events = Parser::new_ext(markdown, Options::ENABLE_MATH | Options::ENABLE_TABLES)
        .filter_map(|event| {
            let keep = match &event {
                Event::Start(Tag::Link { dest_url, .. }) => {
                    dropped.push(!safe_link(dest_url));
                    !dropped[dropped.len() - 1]
                }
                Event::Start(Tag::Image {
                    dest_url,
                    link_type,
                    ..
                }) => {
                    dropped.push(!safe_image(dest_url) || *link_type == LinkType::Email);
                    !dropped[dropped.len() - 1]
                }
                Event::End(TagEnd::Link | TagEnd::Image) => !dropped.pop().unwrap_or(false),
                _ => true,
            };
            keep.then(|| match event {
                Event::InlineMath(m) => Event::InlineHtml(CowStr::from(mathml(&m, false))),
                Event::DisplayMath(m) => Event::InlineHtml(CowStr::from(mathml(&m, true))),
                Event::Html(h) | Event::InlineHtml(h) => Event::Text(h),
                other => other,
            })
        });
    let mut html = String::new();
    pulldown_cmark::html::push_html(&mut html, events);
    html
}
