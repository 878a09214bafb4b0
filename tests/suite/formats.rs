//! Documents checked by the tools that render them: pdflatex compiles every LaTeX document,
//! Chromium lays out every MathML formula of the HTML page, and hostile titles and
//! statements come out as text in every format. pdflatex, pdftotext and Chromium are
//! installed by `.ci/run`; where one is missing outside CI, its test says so and passes.

use crate::common;

use std::path::Path;
use std::process::Command;

use pulldown_cmark::{Event, Options, Parser};
use raysteps::document::{self, Format};
use raysteps::problem::{EXAMPLES, Input, Lang, Problem};

fn render(problem: &Problem, format: Format, lang: Lang) -> String {
    render_input(&problem.clone().into(), format, lang)
}

fn render_input(input: &Input, format: Format, lang: Lang) -> String {
    let options = document::Options {
        lang: Some(lang),
        // Markdown links the figure (and its caption) as HTML embeds it; the LaTeX tests
        // compile without the file.
        figure_file: (format == Format::Markdown).then(|| "figure.png".into()),
        ..document::Options::new(format)
    };
    document::render_input_text(input, &options).unwrap()
}

/// Every built-in example, one-object problems and scenes.
fn examples() -> Vec<(&'static str, Input)> {
    EXAMPLES
        .iter()
        .map(|(n, t)| (*n, Input::from_toml(t, n).unwrap()))
        .collect()
}

/// Compiles a LaTeX file in `dir`, shell escape off; the log's first error on failure.
fn pdflatex(dir: &Path, file: &str) -> Result<(), String> {
    let out = Command::new("pdflatex")
        .args([
            "-interaction=nonstopmode",
            "-halt-on-error",
            "-no-shell-escape",
            file,
        ])
        .current_dir(dir)
        .output()
        .unwrap();
    if out.status.success() {
        Ok(())
    } else {
        let log = String::from_utf8_lossy(&out.stdout);
        Err(log
            .lines()
            .skip_while(|l| !l.starts_with('!'))
            .take(6)
            .collect::<Vec<_>>()
            .join("\n"))
    }
}

/// Writes each problem's LaTeX in both languages and compiles it.
fn compile_all(problems: &[(String, Input)]) {
    let dir = tempfile::tempdir().unwrap();
    for (name, problem) in problems {
        for lang in [Lang::Fr, Lang::En] {
            let file = format!("{name}-{}.tex", lang.code());
            std::fs::write(
                dir.path().join(&file),
                render_input(problem, Format::Latex, lang),
            )
            .unwrap();
            if let Err(e) = pdflatex(dir.path(), &file) {
                panic!("{file} does not compile:\n{e}");
            }
        }
    }
}

/// A problem whose title and statement try every way into the document.
fn hostile() -> Problem {
    let mut p = Problem::situation_a();
    p.title = Some(
        r#"\input{/etc/passwd} \write18{touch pwned} 100% & #1 $x$ a_b c^d ~ {x} \ <script>alert("t")</script> 'q' θ₀ ≈ 😀"#
            .into(),
    );
    p.statement = Some(
        "# Not a heading\n\nText with $\\input{/etc/hostname}$ and safe $\\theta_z = 45^\\circ$ math.\n\n\
         <img src=x onerror=alert(1)> **bold** `code \\end{document}` [link](javascript:alert(1))\n\n\
         - item & 50%\n- $$x}$$ \\begin{document}\n"
            .into(),
    );
    p
}

#[test]
fn every_example_compiles_with_pdflatex_in_both_languages() {
    if !common::tool("pdflatex") {
        return;
    }
    let problems: Vec<(String, Input)> = examples()
        .into_iter()
        .map(|(n, p)| (n.to_owned(), p))
        .collect();
    compile_all(&problems);
}

#[test]
fn french_latex_uses_the_decimal_comma_and_babel() {
    let tex = render(&Problem::situation_a(), Format::Latex, Lang::Fr);
    assert!(tex.contains("\\usepackage[french]{babel}"));
    assert!(tex.contains("3 - \\frac{2\\sqrt{10}}{5} \\approx 1{,}735"));
    let en = render(&Problem::situation_a(), Format::Latex, Lang::En);
    assert!(en.contains("\\usepackage[english]{babel}") && en.contains("\\approx 1.735"));
}

#[test]
fn a_fragment_inputs_into_the_teachers_document() {
    let options = document::Options {
        fragment: true,
        ..document::Options::new(Format::Latex)
    };
    let body = document::render_text(&Problem::situation_a(), &options).unwrap();
    assert!(!body.contains("\\documentclass") && !body.contains("\\begin{document}"));
    if !common::tool("pdflatex") {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("correction.tex"), body).unwrap();
    let host = "\\documentclass{article}\n\\usepackage[T1]{fontenc}\n\\usepackage[french]{babel}\n\
                \\usepackage{amsmath,amssymb,graphicx}\n\\begin{document}\nMy course.\n\\input{correction}\n\\end{document}\n";
    std::fs::write(dir.path().join("course.tex"), host).unwrap();
    pdflatex(dir.path(), "course.tex").unwrap();
}

#[test]
fn hostile_text_compiles_as_text_in_latex() {
    let tex = render(&hostile(), Format::Latex, Lang::En);
    assert!(!tex.contains("\\input{/etc"), "an \\input survived");
    assert!(!tex.contains("\\write18{"));
    if !common::tool("pdflatex") {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("hostile.tex"), &tex).unwrap();
    pdflatex(dir.path(), "hostile.tex").unwrap();
    assert!(!dir.path().join("pwned").exists());
    if !common::tool("pdftotext") {
        return;
    }
    let out = Command::new("pdftotext")
        .args(["hostile.pdf", "-"])
        .current_dir(dir.path())
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    // The title is printed, characters and all (pdftotext writes the dash ligature apart).
    assert!(text.contains("\\input{/etc/passwd}"), "{text}");
    assert!(text.contains("100% & #1 $x$ a_b"), "{text}");
    assert!(text.contains("<script>"), "{text}");
}

/// The formulas of a Markdown document.
fn formula_count(md: &str) -> usize {
    Parser::new_ext(md, Options::ENABLE_MATH)
        .filter(|e| matches!(e, Event::InlineMath(_) | Event::DisplayMath(_)))
        .count()
}

/// Every element opened is closed in order (HTML void elements aside).
fn assert_well_formed(html: &str) {
    const VOID: &[&str] = &[
        "meta",
        "img",
        "br",
        "hr",
        "link",
        "input",
        "col",
        "mspace",
        "none",
        "mprescripts",
    ];
    let mut stack: Vec<String> = Vec::new();
    let mut rest = html;
    while let Some(start) = rest.find('<') {
        rest = &rest[start + 1..];
        let end = rest.find('>').expect("a tag closes");
        let tag = &rest[..end];
        rest = &rest[end + 1..];
        if tag.starts_with('!') {
            continue;
        }
        let self_closing = tag.ends_with('/');
        let name: String = tag
            .trim_start_matches('/')
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric())
            .collect();
        if tag.starts_with('/') {
            assert_eq!(
                stack.pop().as_deref(),
                Some(name.as_str()),
                "unbalanced </{name}>"
            );
        } else if !self_closing && !VOID.contains(&name.as_str()) {
            stack.push(name);
        }
    }
    assert!(stack.is_empty(), "unclosed: {stack:?}");
}

#[test]
fn html_is_well_formed_with_mathml_for_every_formula() {
    for (name, problem) in examples() {
        for lang in [Lang::Fr, Lang::En] {
            let md = render_input(&problem, Format::Markdown, lang);
            let html = render_input(&problem, Format::Html, lang);
            assert_well_formed(&html);
            assert!(
                !html.contains("&amp;nbsp;"),
                "{name} {lang:?}: a space shown as text"
            );
            assert_eq!(
                html.matches("<math").count(),
                formula_count(&md),
                "{name} {lang:?}"
            );
            assert!(
                !html.contains("<merror"),
                "{name} {lang:?}: a formula MathML could not render"
            );
            // Every element the converter wrote is kept, none shown as text: the spaces
            // `\;` and `\quad` are `<mspace width="…" />`, whose slash follows a space.
            for element in ["mspace", "mrow", "mi", "mo", "mn", "mfrac", "msub", "mtext"] {
                assert!(
                    !html.contains(&format!("&lt;{element} "))
                        && !html.contains(&format!("&lt;{element}&gt;")),
                    "{name} {lang:?}: <{element}> shown as text"
                );
            }
            assert!(
                !html.contains("http://")
                    && !html.contains("https://")
                    && !html.contains("<script"),
                "{name}: not self-contained"
            );
            assert!(html.contains(&format!("<html lang=\"{}\">", lang.code())));
        }
    }
}

/// Situation A's statement writes Sc = (3 ;\; 2 ;\; 1): the thick space `\;` after each
/// semicolon (5/18 em, TeX's \thickmuskip) is in the page, and the matrices' pairs are
/// apart by `\quad` (1 em) or more, as in the PDF.
#[test]
fn latex_spaces_are_kept_in_mathml() {
    let html = render_input(
        &raysteps::problem::Input::from(raysteps::problem::Problem::situation_a()),
        Format::Html,
        Lang::Fr,
    );
    assert!(
        html.contains("<mspace width=\"0.2777778em\""),
        "no thick space"
    );
    assert!(html.matches("<mspace").count() >= 10);
}

#[test]
fn hostile_text_is_shown_literally_in_html_and_markdown() {
    let html = render(&hostile(), Format::Html, Lang::En);
    assert_well_formed(&html);
    assert!(!html.contains("<script"), "markup got through");
    // The only image is the figure, embedded.
    assert_eq!(
        html.matches("<img").count(),
        html.matches("<img src=\"data:image/png;base64,").count()
    );
    assert_eq!(html.matches("<img").count(), 1);
    assert!(!html.contains("href=\"javascript"));
    assert!(html.contains("&lt;script&gt;alert("));
    assert!(html.contains("&lt;img src=x onerror=alert(1)&gt;"));
    // Unsafe math is text; safe math is MathML.
    assert!(html.contains("$\\input{/etc/hostname}$"));
    assert!(html.contains("annotation encoding=\"application/x-tex\">\\theta_z = 45^\\circ"));
    assert!(!html.contains("<h1>Not a heading"));
    let md = render(&hostile(), Format::Markdown, Lang::En);
    assert!(!md.contains("<script") && !md.contains("<img"));
    assert_eq!(
        md.lines().filter(|l| l.starts_with("# ")).count(),
        1,
        "a second title"
    );
}

#[test]
fn chromium_lays_out_every_formula() {
    if !common::tool("chromium") {
        return;
    }
    let html = render(&Problem::situation_a(), Format::Html, Lang::Fr);
    let expected = html.matches("<math").count();
    // The test's own script, added to a copy of the page, reports the boxes through the DOM.
    let probe = "<script>const m=[...document.querySelectorAll('math')];\
                 const z=m.filter(e=>{const r=e.getBoundingClientRect();return r.width<1||r.height<1;}).length;\
                 document.body.setAttribute('data-math',m.length+':'+z);</script></body>";
    let dir = tempfile::tempdir().unwrap();
    let page = dir.path().join("page.html");
    // The page forbids every script (its Content-Security-Policy); the copy drops that line.
    let html = html
        .lines()
        .filter(|l| !l.contains("Content-Security-Policy"))
        .collect::<Vec<_>>()
        .join("\n");
    std::fs::write(&page, html.replace("</body>", probe)).unwrap();
    let dom = common::chromium_dom(&page, &dir.path().join("profile"));
    assert!(
        dom.contains(&format!("data-math=\"{expected}:0\"")),
        "expected {expected} laid-out formulas: {}",
        &dom[..dom.len().min(400)]
    );
}

#[test]
fn unusual_problems_compile_too() {
    if !common::tool("pdflatex") {
        return;
    }
    let problems = [
        // f64 fallback with its note, a plane, decimals in scientific notation.
        "[object]\nshape = \"plane\"\npoint = [0, 0, 0]\nnormal = [1, 2, 3]\nrotate = [37, 0, 0]\ntranslate = [1e17, 0, 0]\n\
         [ray]\norigin = [0.000001, 5, 2]\ndirection = [1, -2, -1]\n",
        // A sequence with a shear, long exact forms shown as decimals.
        "[object]\nshape = \"sphere\"\ntransform = [{ scale = [2, 1, 3] }, { shear = [1, 0, 0, 0.5, 0, 0] }, \
         { rotate_x = 30 }, { rotate_y = 45 }, { translate = [0, 1, 0] }]\n\
         [ray]\norigin = [5, 4, 3]\ndirection = [-1, \"-sqrt(2)/2\", \"-1/3\"]\n",
        // A ray parallel to a plane, and a title full of specials.
        "title = \"50% of {x} & $y$ \\\\ ~ #1\"\n[object]\nshape = \"plane\"\n[ray]\norigin = [0, 1, 0]\ndirection = [1, 0, 1]\n",
        // A scene whose camera's half field of view has no exact tangent (f64 with its
        // note), a tall image, an up vector across the line of sight, names of specials.
        "[[objects]]\nname = \"50% & #1 {x} $y$ \\\\ ~\"\nshape = \"cube\"\n[[objects]]\nname = \"<b>plan</b>\"\nshape = \"plane\"\ntranslate = [0, -1, 0]\n\
         [camera]\nfrom = [1, 3, -6]\nto = [0, 0, 0]\nup = [1, 1, 0]\nfov = 50\nsize = [5, 9]\npixel = [2, 4]\n",
        // Two spheres that touch where the ray meets them: a tie.
        "[[objects]]\nshape = \"sphere\"\n[[objects]]\nshape = \"sphere\"\ntranslate = [-2, 0, 0]\n[ray]\norigin = [-1, 0, -5]\ndirection = [0, 0, 1]\n",
        // Every object behind the ray's origin, the up vector tilted, an exact camera.
        "[[objects]]\nshape = \"cylinder\"\nclosed = true\n[[objects]]\nshape = \"sphere\"\ntranslate = [0, 0, 3]\n\
         [camera]\nfrom = [0, 0, -5]\nto = [0, 0, -9]\nup = [0, 1, 1]\nfov = 60\nsize = [4, 3]\npixel = [1, 1]\n",
    ];
    let problems: Vec<(String, Input)> = problems
        .iter()
        .enumerate()
        .map(|(k, text)| {
            (
                format!("unusual-{k}"),
                Input::from_toml(text, "unusual").unwrap(),
            )
        })
        .collect();
    compile_all(&problems);
}

#[test]
fn a_control_space_in_a_formula_is_a_space_in_mathml() {
    // `\ ` is LaTeX's interword space: a space in the page, not the text "&nbsp;".
    let m = raysteps::document::html::mathml("[3,\\ 4]", false);
    assert!(!m.contains("nbsp"), "{m}");
    assert!(m.contains("<mtext>\u{a0}</mtext>"), "{m}");
}
