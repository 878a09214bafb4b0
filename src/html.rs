//! The HTML page's body: the Markdown correction through pulldown-cmark, each formula
//! turned into MathML by pulldown-latex, so a browser shows it with no script and no
//! network. Raw HTML in the Markdown is shown as text, never passed through.

use pulldown_cmark::{CowStr, Event, LinkType, Options, Parser, Tag, TagEnd};
use pulldown_latex::config::DisplayMode;
use pulldown_latex::{RenderConfig, Storage};

/// One formula as a `<math>` element, its LaTeX kept as an annotation.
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
        annotation: Some(tex),
        ..RenderConfig::default()
    };
    let mut out = String::new();
    // Writing to a String cannot fail; an unknown command is rendered as an error in red.
    let _ = pulldown_latex::push_mathml(&mut out, parser, config);
    out
}

/// Link targets a page may follow: the web, mail, and places in the page.
fn safe_link(url: &str) -> bool {
    let lower = url.trim().to_ascii_lowercase();
    ["https://", "http://", "mailto:", "#"]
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
