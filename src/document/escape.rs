//! Text from a problem file made safe for each output format: nothing a title or a
//! statement says can run a LaTeX command, open an HTML element or break the document.
//!
//! Titles are plain text in every format. Statements are Markdown: kept as Markdown (raw
//! HTML shown, not run), or translated to LaTeX (paragraphs, emphasis, code, lists); the
//! math they contain is kept only when it uses a known set of math commands, and is
//! otherwise shown as text.

use pulldown_cmark::{Event, Options, Parser, Tag, TagEnd};

/// How one output format writes a problem's title and statement.
pub struct TextEscaper {
    /// The title, escaped for the format.
    pub title: fn(&str) -> String,
    /// The statement (Markdown), converted and escaped for the format.
    pub statement: fn(&str) -> String,
    /// A teacher's catalogue sentence (key, text) as this format takes it, when it is not
    /// taken as it is.
    pub sentence: Option<fn(&str, &str) -> String>,
}

/// Markdown (and so HTML, which is made from it, where raw HTML is shown as text).
pub const MARKDOWN: TextEscaper = TextEscaper {
    title: markdown_title,
    statement: markdown_statement,
    sentence: None,
};

/// LaTeX.
pub const LATEX: TextEscaper = TextEscaper {
    title: latex_text,
    statement: latex_statement,
    sentence: Some(latex_sentence),
};

/// A title for a Markdown heading: one line, Markdown punctuation and HTML made literal.
pub fn markdown_title(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in one_line(text).chars() {
        match c {
            '\\' | '`' | '*' | '_' | '[' | ']' | '#' | '$' | '!' | '|' | '~' => {
                out.push('\\');
                out.push(c);
            }
            _ => push_html_char(&mut out, c),
        }
    }
    out
}

/// A Markdown statement kept as Markdown, with its raw HTML made literal, its math kept
/// only where it is safe, and no heading of its own (it sits under the document's).
pub fn markdown_statement(text: &str) -> String {
    let text: String = text
        .lines()
        .map(|line| {
            let body = line.trim_start();
            if body.starts_with('#') {
                format!("{}\\{body}", &line[..line.len() - body.len()])
            } else {
                line.to_owned()
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    let mut out = String::with_capacity(text.len());
    let chars: Vec<char> = text.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if c == '$' {
            // A formula: from this dollar (or pair) to the matching one.
            let display = chars.get(i + 1) == Some(&'$');
            let open = if display { 2 } else { 1 };
            let body_start = i + open;
            let close = (body_start..chars.len())
                .find(|&j| chars[j] == '$' && (!display || chars.get(j + 1) == Some(&'$')));
            if let Some(end) = close {
                let body: String = chars[body_start..end].iter().collect();
                if math_is_safe(&body) {
                    let fence = if display { "$$" } else { "$" };
                    out.push_str(fence);
                    out.push_str(&body);
                    out.push_str(fence);
                } else {
                    out.push_str("\\$");
                    for b in body.chars() {
                        push_html_char(&mut out, b);
                    }
                    out.push_str("\\$");
                }
                i = end + open;
                continue;
            }
            out.push_str("\\$");
        } else {
            push_html_char(&mut out, c);
        }
        i += 1;
    }
    out
}

/// One character of text for Markdown or HTML: `<`, `>`, `&` as entities, and a control
/// character (ESC, BEL, NUL…, but not a line break or a tab) shown as `\u{1b}`, which
/// neither a terminal nor a browser acts on.
fn push_html_char(out: &mut String, c: char) {
    match c {
        '<' => out.push_str("&lt;"),
        '>' => out.push_str("&gt;"),
        '&' => out.push_str("&amp;"),
        '\n' | '\t' => out.push(c),
        _ => push_visible(out, c),
    }
}

/// A character, or one that would act instead of showing as the text `\u{1b}`: a
/// control character (ESC, BEL, NUL…), a bidirectional override or isolate (which
/// reverses the text shown around it), and U+FFFE and U+FFFF (which XML 1.0 forbids).
fn push_visible(out: &mut String, c: char) {
    if acts_unseen(c) {
        out.extend(c.escape_unicode());
    } else {
        out.push(c);
    }
}

/// Whether a character changes how text around it is shown, or breaks a format, instead
/// of showing as a glyph: see `push_visible`.
pub fn acts_unseen(c: char) -> bool {
    c.is_control()
        || matches!(
            c,
            '\u{061c}'
                | '\u{200e}'
                | '\u{200f}'
                | '\u{202a}'..='\u{202e}'
                | '\u{2066}'..='\u{2069}'
                | '\u{fffe}'
                | '\u{ffff}'
        )
}

/// A message for a terminal: every control character from a file shown as `\u{1b}`,
/// never sent raw (no escape sequence, bell, carriage return or title change reaches the
/// terminal), and bidirectional overrides likewise (see [`acts_unseen`]). Line breaks are
/// escaped too: a message is one line; a report of several lines escapes each piece of
/// text from a file with [`terminal_text`] before it joins them.
pub fn terminal_text(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        push_visible(&mut out, c);
    }
    out
}

/// A report of several lines for a terminal: as [`terminal_text`], but its line breaks
/// kept (each piece of text from a file already escaped on its own, line breaks included).
pub fn terminal_lines(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        if c == '\n' {
            out.push(c);
        } else {
            push_visible(&mut out, c);
        }
    }
    out
}

fn one_line(text: &str) -> String {
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// Plain text for HTML content or attributes.
pub fn html_text(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            _ => push_html_char(&mut out, c),
        }
    }
    out
}

/// The math commands a statement may use: letters, operators and layout, none that reads
/// files, defines macros or changes the document.
const SAFE_MATH_COMMANDS: &[&str] = &[
    "alpha",
    "beta",
    "gamma",
    "delta",
    "epsilon",
    "varepsilon",
    "zeta",
    "eta",
    "theta",
    "vartheta",
    "iota",
    "kappa",
    "lambda",
    "ell",
    "arcsin",
    "det",
    "mu",
    "nu",
    "xi",
    "pi",
    "rho",
    "sigma",
    "tau",
    "upsilon",
    "phi",
    "varphi",
    "chi",
    "psi",
    "omega",
    "Gamma",
    "Delta",
    "Theta",
    "Lambda",
    "Xi",
    "Pi",
    "Sigma",
    "Phi",
    "Psi",
    "Omega",
    "vec",
    "hat",
    "bar",
    "dot",
    "frac",
    "dfrac",
    "tfrac",
    "sqrt",
    "cdot",
    "times",
    "pm",
    "mp",
    "le",
    "ge",
    "leq",
    "geq",
    "neq",
    "approx",
    "to",
    "rightarrow",
    "leftarrow",
    "infty",
    "circ",
    "cos",
    "sin",
    "tan",
    "left",
    "right",
    "lvert",
    "rvert",
    "lVert",
    "rVert",
    "langle",
    "rangle",
    "quad",
    "qquad",
    "text",
    "mathrm",
    "mathbf",
    "mathit",
    "ldots",
    "cdots",
    "in",
    "perp",
    "parallel",
    "partial",
    "nabla",
    "sum",
    "int",
    "lim",
    "min",
    "max",
    "exp",
    "log",
    "ln",
    "degree",
    "prime",
    "vert",
    "mid",
    "cap",
    "cup",
    "subset",
    "forall",
    "exists",
];

/// One token of a formula as TeX reads it with the document's category codes (plain
/// LaTeX, `inputenc` utf8 making every byte past ASCII active): a control sequence, or a
/// character with its category.
#[derive(Clone, Debug, PartialEq, Eq)]
enum TexToken {
    /// `\name` (letters) or `\c` (one other character).
    Command(String),
    /// A character of category 1 (`{`), 2 (`}`), 7 (`^`), 8 (`_`), 10 (space), 11
    /// (letter) or 12 (other).
    Char(char),
}

/// Why TeX would read a formula as something other than math.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum NotMath {
    /// `^^` followed by anything: TeX's notation for an arbitrary character (`^^5c` is a
    /// backslash), the way around every other check.
    CaretNotation,
    /// A character whose category makes TeX do something other than typeset it: `$`
    /// (3), `&` (4), end of line (5), `#` (6), NUL (9), `%` (14), DEL (15), and the active
    /// characters (13): `~` and every non-ASCII character under `inputenc`.
    Category,
}

/// Reads `tex` the way TeX's eyes and mouth do (The TeXbook, chapters 7 and 8), refusing
/// every input that could change what is read next.
fn tex_tokens(tex: &str) -> Result<Vec<TexToken>, NotMath> {
    if tex.contains("^^") {
        return Err(NotMath::CaretNotation);
    }
    let chars: Vec<char> = tex.chars().collect();
    let mut tokens = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        match c {
            '\\' => {
                let start = i + 1;
                let mut end = start;
                while end < chars.len() && chars[end].is_ascii_alphabetic() {
                    end += 1;
                }
                if end == start {
                    // A control symbol: one character, which must itself be harmless.
                    match chars.get(start) {
                        Some(&s) if s.is_ascii_graphic() || s == ' ' => {
                            tokens.push(TexToken::Command(s.to_string()));
                            i = start + 1;
                        }
                        _ => return Err(NotMath::Category),
                    }
                } else {
                    tokens.push(TexToken::Command(chars[start..end].iter().collect()));
                    i = end;
                }
                continue;
            }
            '$' | '&' | '#' | '%' | '~' | '\u{7f}' => return Err(NotMath::Category),
            ' ' | '\t' => tokens.push(TexToken::Char(' ')),
            c if c.is_ascii_graphic() => tokens.push(TexToken::Char(c)),
            // End of line, NUL and the other control characters, and every active byte.
            _ => return Err(NotMath::Category),
        }
        i += 1;
    }
    Ok(tokens)
}

/// The control symbols a statement may use: thin, medium and negative spaces, and the
/// escaped braces and bar.
const SAFE_CONTROL_SYMBOLS: &[&str] = &[",", ";", "!", "{", "}", "|", " "];

/// Whether a formula from a problem file may be kept as math: TeX reads it as tokens of
/// harmless categories only (no `^^` notation, no active character, nothing that leaves
/// math mode), every control sequence is a known math command, and braces balance.
pub fn math_is_safe(tex: &str) -> bool {
    let Ok(tokens) = tex_tokens(tex) else {
        return false;
    };
    let mut depth = 0i32;
    for token in &tokens {
        match token {
            TexToken::Char('{') => depth += 1,
            TexToken::Char('}') => {
                depth -= 1;
                if depth < 0 {
                    return false;
                }
            }
            TexToken::Command(name) => {
                if !SAFE_MATH_COMMANDS.contains(&name.as_str())
                    && !SAFE_CONTROL_SYMBOLS.contains(&name.as_str())
                {
                    return false;
                }
            }
            TexToken::Char(_) => {}
        }
    }
    depth == 0
}

/// Plain text for LaTeX: every special character and every character outside the fonts'
/// range written so that pdflatex prints it and runs nothing.
pub fn latex_text(text: &str) -> String {
    let mut out = String::with_capacity(text.len() + 16);
    for c in text.chars() {
        push_latex_char(&mut out, c);
    }
    out
}

fn push_latex_char(out: &mut String, c: char) {
    let s: &str = match c {
        '\\' => "\\textbackslash{}",
        '{' => "\\{",
        '}' => "\\}",
        '$' => "\\$",
        '&' => "\\&",
        '#' => "\\#",
        '%' => "\\%",
        '_' => "\\_",
        '^' => "\\textasciicircum{}",
        '~' => "\\textasciitilde{}",
        '<' => "\\textless{}",
        '>' => "\\textgreater{}",
        '|' => "\\textbar{}",
        '"' => "\\textquotedbl{}",
        '\n' | '\r' | '\t' => " ",
        '°' => "\\textdegree{}",
        '−' => "\\textminus{}",
        '×' => "$\\times$",
        '·' => "$\\cdot$",
        '≈' => "$\\approx$",
        '≤' => "$\\leq$",
        '≥' => "$\\geq$",
        '≠' => "$\\neq$",
        '√' => "$\\surd$",
        '∞' => "$\\infty$",
        '→' => "$\\rightarrow$",
        '±' => "$\\pm$",
        '∓' => "$\\mp$",
        '′' => "$'$",
        _ => {
            if let Some(greek) = greek_command(c) {
                out.push_str("$\\");
                out.push_str(greek);
                out.push('$');
            } else if let Some(d) = subscript_digit(c) {
                out.push_str(&format!("$_{d}$"));
            } else if let Some(d) = superscript_digit(c) {
                out.push_str(&format!("$^{d}$"));
            } else if acts_unseen(c) {
                out.push(' ');
            } else if (c as u32) < 0x180
                || matches!(c, '–' | '—' | '‘' | '’' | '“' | '”' | '…' | '«' | '»' | '€')
            {
                // Latin-1, Latin Extended-A and common punctuation are in T1 with utf8.
                out.push(c);
            } else {
                // No glyph in the document's fonts: shown as its code point.
                out.push_str(&format!("[U+{:04X}]", c as u32));
            }
            return;
        }
    };
    out.push_str(s);
}

fn greek_command(c: char) -> Option<&'static str> {
    const LOWER: &[&str] = &[
        "alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa",
        "lambda", "mu", "nu", "xi", "o", "pi", "rho", "varsigma", "sigma", "tau", "upsilon", "phi",
        "chi", "psi", "omega",
    ];
    let code = c as u32;
    if (0x3B1..=0x3C9).contains(&code) {
        let name = LOWER[(code - 0x3B1) as usize];
        return (name != "o").then_some(name);
    }
    match c {
        'Γ' => Some("Gamma"),
        'Δ' => Some("Delta"),
        'Θ' => Some("Theta"),
        'Λ' => Some("Lambda"),
        'Ξ' => Some("Xi"),
        'Π' => Some("Pi"),
        'Σ' => Some("Sigma"),
        'Φ' => Some("Phi"),
        'Ψ' => Some("Psi"),
        'Ω' => Some("Omega"),
        _ => None,
    }
}

fn subscript_digit(c: char) -> Option<u32> {
    let code = c as u32;
    (0x2080..=0x2089).contains(&code).then(|| code - 0x2080)
}

fn superscript_digit(c: char) -> Option<u32> {
    match c {
        '¹' => Some(1),
        '²' => Some(2),
        '³' => Some(3),
        _ => {
            let code = c as u32;
            (code == 0x2070 || (0x2074..=0x2079).contains(&code)).then(|| code - 0x2070)
        }
    }
}

/// A Markdown statement as LaTeX: paragraphs, emphasis, strong, code, lists and safe math
/// are kept; everything else becomes literal text.
pub fn latex_statement(markdown: &str) -> String {
    let mut out = String::new();
    for event in Parser::new_ext(markdown, Options::ENABLE_MATH) {
        match event {
            Event::Text(t) => out.push_str(&latex_text(&t)),
            Event::Code(t) => {
                out.push_str("\\texttt{");
                out.push_str(&latex_text(&t));
                out.push('}');
            }
            Event::InlineMath(m) | Event::DisplayMath(m) if math_is_safe(&m) => {
                out.push('$');
                out.push_str(&m);
                out.push('$');
            }
            Event::InlineMath(m) | Event::DisplayMath(m) => {
                out.push_str(&latex_text(&format!("${m}$")));
            }
            Event::Html(h) | Event::InlineHtml(h) => out.push_str(&latex_text(&h)),
            Event::SoftBreak => out.push('\n'),
            Event::HardBreak => out.push_str("\\\\\n"),
            Event::Start(Tag::Emphasis) => out.push_str("\\emph{"),
            Event::Start(Tag::Strong) => out.push_str("\\textbf{"),
            Event::End(TagEnd::Emphasis | TagEnd::Strong) => out.push('}'),
            Event::Start(Tag::List(Some(_))) => out.push_str("\\begin{enumerate}\n"),
            Event::Start(Tag::List(None)) => out.push_str("\\begin{itemize}\n"),
            Event::End(TagEnd::List(true)) => out.push_str("\\end{enumerate}\n"),
            Event::End(TagEnd::List(false)) => out.push_str("\\end{itemize}\n"),
            Event::Start(Tag::Item) => out.push_str("\\item "),
            Event::End(TagEnd::Item) => out.push('\n'),
            Event::End(
                TagEnd::Paragraph | TagEnd::Heading(_) | TagEnd::CodeBlock | TagEnd::BlockQuote(_),
            ) => out.push_str("\n\n"),
            _ => {}
        }
    }
    out.trim_end().to_owned()
}

/// A teacher's catalogue sentence as a LaTeX document takes it: text, with math between
/// `$…$` kept where [`math_is_safe`] keeps a statement's (else shown as text); every TeX
/// special character of the text made literal, so that no sentence runs a command
/// (`Correction \input{/etc/hostname}` would put the host's name into the PDF). A `*_tex`
/// key (the book's title, set in italics) is TeX: it is kept when it uses only `\emph`,
/// `\textit` and `\textbf` on plain text, and made literal otherwise. Every built-in
/// sentence a LaTeX document prints is unchanged by it (the exported catalogue writes the
/// built-in documents, a test).
///
pub fn latex_sentence(key: &str, sentence: &str) -> String {
    if key.ends_with("_tex") && tex_markup_is_safe(sentence) {
        return sentence.to_owned();
    }
    let push_text = |out: &mut String, c: char| match c {
        '\\' => out.push_str("\\textbackslash{}"),
        '{' | '}' | '#' | '%' | '&' | '_' | '$' => {
            out.push('\\');
            out.push(c);
        }
        '~' => out.push_str("\\textasciitilde{}"),
        '^' => out.push_str("\\textasciicircum{}"),
        c if acts_unseen(c) => out.push(' '),
        c => out.push(c),
    };
    let chars: Vec<char> = sentence.chars().collect();
    let mut out = String::with_capacity(sentence.len());
    let mut i = 0;
    while i < chars.len() {
        if chars[i] != '$' {
            push_text(&mut out, chars[i]);
            i += 1;
            continue;
        }
        // A formula: from this dollar (or pair) to the matching one.
        let display = chars.get(i + 1) == Some(&'$');
        let open = if display { 2 } else { 1 };
        let close = (i + open..chars.len())
            .find(|&j| chars[j] == '$' && (!display || chars.get(j + 1) == Some(&'$')));
        let Some(end) = close else {
            push_text(&mut out, '$');
            i += 1;
            continue;
        };
        let body: String = chars[i + open..end].iter().collect();
        let fence = if display { "$$" } else { "$" };
        if math_is_safe(&body) {
            out.push_str(fence);
            out.push_str(&body);
            out.push_str(fence);
        } else {
            // Shown as text, between literal dollars.
            out.push_str("\\$");
            body.chars().for_each(|c| push_text(&mut out, c));
            out.push_str("\\$");
        }
        i = end + open;
    }
    out
}

/// Whether a `*_tex` sentence is text under `\emph`, `\textit`, `\textbf`, `\text` or
/// `\vec` only: markup that reads no file and defines nothing.
fn tex_markup_is_safe(sentence: &str) -> bool {
    if sentence.contains("^^") || sentence.contains(['$', '#', '%', '&', '~', '^', '_']) {
        return false;
    }
    let mut rest = sentence;
    while let Some(at) = rest.find('\\') {
        let name: String = rest[at + 1..]
            .chars()
            .take_while(char::is_ascii_alphabetic)
            .collect();
        if !["emph", "textit", "textbf", "vec", "text"].contains(&name.as_str()) {
            return false;
        }
        rest = &rest[at + 1 + name.len()..];
    }
    !sentence.chars().any(acts_unseen)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn latex_specials_become_text() {
        assert_eq!(
            latex_text("50% & #1_x^2 {a} \\input"),
            "50\\% \\& \\#1\\_x\\textasciicircum{}2 \\{a\\} \\textbackslash{}input"
        );
        assert_eq!(
            latex_text("θz = 45°, r₀"),
            "$\\theta$z = 45\\textdegree{}, r$_0$"
        );
    }

    #[test]
    fn only_known_math_is_kept() {
        assert!(math_is_safe("\\theta_z = 45^\\circ"));
        assert!(math_is_safe("\\vec v = -2\\vec i - \\vec j"));
        assert!(!math_is_safe("\\input{/etc/passwd}"));
        assert!(!math_is_safe("\\write18{rm -rf /}"));
        assert!(!math_is_safe("x} \\end{document"));
        assert!(!math_is_safe("a % comment"));
        assert!(!math_is_safe("\\def\\x{1}"));
    }

    #[test]
    fn markdown_title_is_one_literal_line() {
        assert_eq!(
            markdown_title("A *b*\n# c <i>"),
            "A \\*b\\* \\# c &lt;i&gt;"
        );
    }

    #[test]
    fn a_sentence_that_would_run_tex_is_made_text() {
        let made = |key: &str, sentence: &str| latex_sentence(key, sentence);
        assert_eq!(
            made("correction", "Correction \\input{/etc/hostname}"),
            "Correction \\textbackslash{}input\\{/etc/hostname\\}"
        );
        assert_eq!(
            made("correction", "Correction $\\input{x}$"),
            "Correction \\$\\textbackslash{}input\\{x\\}\\$"
        );
        assert_eq!(
            made("correction", "^^5cinput{x}"),
            "\\textasciicircum{}\\textasciicircum{}5cinput\\{x\\}"
        );
        assert_eq!(
            made("book_tex", "\\input{x}"),
            "\\textbackslash{}input\\{x\\}"
        );
        assert_eq!(
            made("c", "100 % & t_min #1 ~"),
            "100 \\% \\& t\\_min \\#1 \\textasciitilde{}"
        );
        // Kept: safe math, and the book's title in italics.
        let kept = [
            (
                "correction",
                "Correction : $t = \\dfrac{1}{2}$ et $$x^2$$ ; $\\vec \\ell$",
            ),
            ("book_tex", "\\emph{Le lancer de rayons}"),
        ];
        for (key, sentence) in kept {
            assert_eq!(made(key, sentence), sentence, "{sentence}");
        }
    }
}
