//! The Markdown correction, read back with pulldown-cmark's math extension: every formula
//! is found as math, every brace and \left … \right balanced, no stray dollar left in the
//! text, in both languages, for every example.

use pulldown_cmark::{Event, Options, Parser};
use raysteps::document::{self, Format};
use raysteps::problem::{EXAMPLES, Input, Lang, Problem};

fn markdown(problem: &Problem, lang: Lang) -> String {
    let options = document::Options {
        lang: Some(lang),
        ..document::Options::new(Format::Markdown)
    };
    document::render_text(problem, &options).unwrap()
}

fn check_formula(tex: &str) {
    let mut depth = 0i32;
    for c in tex.chars() {
        match c {
            '{' => depth += 1,
            '}' => depth -= 1,
            _ => {}
        }
        assert!(depth >= 0, "unbalanced braces in {tex}");
    }
    assert_eq!(depth, 0, "unbalanced braces in {tex}");
    assert_eq!(
        tex.matches("\\left").count(),
        tex.matches("\\right").count(),
        "{tex}"
    );
    assert_eq!(
        tex.matches("\\begin{pmatrix}").count(),
        tex.matches("\\end{pmatrix}").count(),
        "{tex}"
    );
}

/// The formulas of a document, after checking that no dollar sign is left outside them.
fn formulas(md: &str) -> Vec<String> {
    let mut out = Vec::new();
    for event in Parser::new_ext(md, Options::ENABLE_MATH) {
        match event {
            Event::InlineMath(t) | Event::DisplayMath(t) => {
                check_formula(&t);
                out.push(t.into_string());
            }
            Event::Text(t) => assert!(!t.contains('$'), "a stray $ in {t:?}"),
            _ => {}
        }
    }
    out
}

#[test]
fn every_example_has_balanced_math_in_both_languages() {
    for (name, text) in EXAMPLES {
        let input = Input::from_toml(text, name).unwrap();
        for lang in [Lang::Fr, Lang::En] {
            let options = document::Options {
                lang: Some(lang),
                ..document::Options::new(Format::Markdown)
            };
            let md = document::render_input_text(&input, &options).unwrap();
            let found = formulas(&md);
            assert!(
                found.len() >= 10,
                "{name} {lang:?}: {} formulas",
                found.len()
            );
        }
    }
}

#[test]
fn situation_a_follows_the_slides_structure() {
    let md = markdown(&Problem::situation_a(), Lang::Fr);
    let headings: Vec<&str> = md.lines().filter(|l| l.starts_with('#')).collect();
    assert_eq!(
        headings,
        [
            "# Correction — Situation A",
            "## Énoncé",
            "## (a) Les matrices de transformation",
            "## (b) Le temps d'intersection",
            "### Étape 1 : transformation du rayon de l'espace monde vers l'espace objet",
            "### Étape 2 : réalisation du test de l'intersection",
            "### Étape 3 : transformation de la normale à la surface",
            "## (c) Vérification : $t$ est un invariant",
            "## Réponse",
        ]
    );
    // The slides' sub-steps, labelled as slides section 5 labels them: 1 a) b), 2 a) b) c) d),
    // 3 a) b).
    let labels: Vec<String> = md
        .lines()
        .filter_map(|l| {
            if l.starts_with("### ") {
                Some(l[4..13].to_owned())
            } else {
                l.strip_prefix("**")
                    .and_then(|r| r.split_once(")**"))
                    .map(|(x, _)| x.to_owned())
            }
        })
        .collect();
    assert_eq!(
        labels,
        [
            "Étape 1 ",
            "a",
            "b",
            "Étape 2 ",
            "a",
            "b",
            "c",
            "d",
            "Étape 3 ",
            "a",
            "b"
        ]
    );
    // The working students lose: 4D vectors, the partial product Rz·Sc, the slides' 3a.
    assert!(md.contains(r"\vec r_0 = \left(3 ;\; 4 ;\; 0 ;\; 1\right)"));
    assert!(md.contains(r"\vec v = \left(-2 ;\; -1 ;\; 0 ;\; 0\right)"));
    assert!(md.contains(
        r"$$R_z \cdot \mathrm{Sc} = \begin{pmatrix} \frac{3\sqrt{2}}{2} & -\sqrt{2} & 0 & 0"
    ));
    assert!(md.contains(
        r"\vec n_{o \to m} - \vec o_{o \to m} = \left(\frac{4\sqrt{10}}{5} ;\; \frac{2\sqrt{10}}{5} ;\; 0\right)"
    ));
    // The identity factors are named, not multiplied.
    assert!(md.contains("$R_x(0^\\circ)$ est la matrice identité"));
    // The slides' normal and the angle between it and the right one (18.43°, worked by hand
    // in tests/situation_a.rs).
    assert!(md.contains("\\theta = 18{,}43^\\circ"));
    assert!(md.contains("\\approx 1{,}735"));
}

#[test]
fn english_uses_the_decimal_point_and_commas_between_coordinates() {
    let md = markdown(&Problem::situation_a(), Lang::En);
    assert!(md.contains("# Worked solution — Situation A"));
    assert!(md.contains("\\approx 1.735"));
    assert!(md.contains("\\left(0.9899,\\; 0.1414,\\; 0\\right)"));
    assert!(!md.contains("{,}"));
}

#[test]
fn a_miss_and_a_tangent_say_so() {
    let text = |name: &str| EXAMPLES.iter().find(|(n, _)| *n == name).unwrap().1;
    let miss = markdown(&Problem::from_toml(text("miss"), "miss").unwrap(), Lang::En);
    assert!(miss.contains("The discriminant is negative"));
    assert!(miss.contains("> The ray misses the object."));
    let tangent = markdown(
        &Problem::from_toml(text("tangent"), "tangent").unwrap(),
        Lang::En,
    );
    assert!(tangent.contains("The discriminant is zero"));
    assert!(tangent.contains("t_{\\text{int}} = 5$"));
}

#[test]
fn the_title_cannot_inject_html() {
    let mut problem = Problem::situation_a();
    problem.title = Some("<script>alert(1)</script> & co".into());
    let md = markdown(&problem, Lang::En);
    assert!(md.contains("&lt;script&gt;alert(1)&lt;/script&gt; &amp; co"));
    assert!(!md.contains("<script>"));
}

/// Significant figures: `digits` of them, trailing zeros kept when the value is rounded;
/// "=" and no padding when the decimal is the value; scientific notation beyond 10⁻⁴..10⁶,
/// exact forms included. Expected strings written by hand.
#[test]
fn numbers_keep_their_significant_figures() {
    use raysteps::document::DisplayPolicy;
    use raysteps::exact::Exact;
    let fr = DisplayPolicy::for_lang(Lang::Fr);
    let en = DisplayPolicy::for_lang(Lang::En);
    let x = |s: &str| Exact::parse(s).unwrap();
    // √10/60 = 0.052704627…
    assert_eq!(fr.shown(&x("sqrt(10)/60")).decimal, "0{,}05270");
    // 1.10999 rounds to 1.110: the zero is significant.
    assert_eq!(en.shown(&x("1.10999")).decimal, "1.110");
    // 5/4 is 1.25 exactly.
    assert_eq!(fr.shown(&x("5/4")).eq, "= \\frac{5}{4} = 1{,}25");
    assert_eq!(en.shown(&x("1/3")).eq, "= \\frac{1}{3} \\approx 0.3333");
    assert_eq!(en.shown(&x("3")).eq, "= 3");
    // Beyond 10⁶ and below 10⁻⁴: powers of ten, exact or rounded.
    assert_eq!(en.shown(&x("10^20")).eq, "= 10^{20}");
    assert_eq!(en.shown(&x("3/10^8")).eq, "= 3 \\cdot 10^{-8}");
    assert_eq!(
        fr.shown(&x("sqrt(10)/10^8")).decimal,
        "3{,}162 \\cdot 10^{-8}"
    );
    assert_eq!(en.shown(&x("123456789")).decimal, "1.235 \\cdot 10^{8}");
    assert_eq!(en.shown(&x("0.0001")).eq, "= \\frac{1}{10000} = 0.0001");
    // Floats: the same figures, "≈" unless the float is the decimal written: 1.25 = 5/4
    // and 10 are binary numbers, 0.1 and 2.5·10⁻⁹ are not (their float only rounds them).
    assert_eq!(en.shown(&0.052704627_f64).eq, "\\approx 0.05270");
    assert_eq!(en.shown(&1.25_f64).eq, "= 1.25");
    assert_eq!(en.shown(&10.0_f64).eq, "= 10");
    assert_eq!(fr.shown(&-4.0_f32).eq, "= -4");
    assert_eq!(en.shown(&0.1_f64).eq, "\\approx 0.1");
    assert_eq!(en.shown(&2.5e-9_f64).eq, "\\approx 2.5 \\cdot 10^{-9}");
}
