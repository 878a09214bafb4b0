//! The HTML page's body: the Markdown correction through pulldown-cmark, each formula
//! turned into MathML by pulldown-latex, so a browser shows it with no script and no
//! network. Raw HTML in the Markdown is shown as text, never passed through.

use pulldown_cmark::{CowStr, Event, Options, Parser};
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

/// The correction's body as HTML.
pub fn from_markdown(markdown: &str) -> String {
    let events =
        Parser::new_ext(markdown, Options::ENABLE_MATH | Options::ENABLE_TABLES).map(|event| {
            match event {
                Event::InlineMath(m) => Event::InlineHtml(CowStr::from(mathml(&m, false))),
                Event::DisplayMath(m) => Event::InlineHtml(CowStr::from(mathml(&m, true))),
                Event::Html(h) | Event::InlineHtml(h) => Event::Text(h),
                other => other,
            }
        });
    let mut html = String::new();
    pulldown_cmark::html::push_html(&mut html, events);
    html
}
