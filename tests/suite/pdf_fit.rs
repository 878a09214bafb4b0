//! Corrections fit the page: every example, every test problem and every problem of the
//! stability suite, in both languages, compiled by pdflatex without an overfull line wider
//! than 1 pt (read from the .log, as a teacher's TeX would report it).

use crate::common;

use raysteps::document::{self, Format};
use raysteps::problem::{Input, Lang, Problem};

fn problems() -> Vec<(String, Input)> {
    let mut out = common::test_problems();
    // Long exact forms everywhere: a shear and three rotations.
    let unusual = "[object]\nshape = \"sphere\"\ntransform = [{ scale = [2, 1, 3] }, \
        { shear = [1, 0, 0, 0.5, 0, 0] }, { rotate_x = 30 }, { rotate_y = 45 }, { rotate_z = 15 }, \
        { translate = [0, 1, 0] }]\n[ray]\norigin = [5, 4, 3]\ndirection = [-1, \"-sqrt(2)/2\", \"-1/3\"]\n";
    out.push((
        "shear-and-three-rotations".into(),
        Problem::from_toml(unusual, "unusual").unwrap().into(),
    ));
    out.extend(
        raysteps::accuracy::stability_suite()
            .into_iter()
            .map(|(name, p)| (name.to_owned(), p.into())),
    );
    out
}

/// `tex` written as `stem.tex` in `dir` and compiled by pdflatex: its log, or none when it
/// does not compile.
fn compile(dir: &std::path::Path, stem: &str, tex: &str) -> Option<String> {
    std::fs::write(dir.join(format!("{stem}.tex")), tex).unwrap();
    let status = std::process::Command::new("pdflatex")
        .args([
            "-interaction=nonstopmode",
            "-halt-on-error",
            "-no-shell-escape",
        ])
        .arg(format!("{stem}.tex"))
        .current_dir(dir)
        .output()
        .unwrap();
    let log = std::fs::read(dir.join(format!("{stem}.log"))).unwrap();
    status
        .status
        .success()
        .then(|| String::from_utf8_lossy(&log).into_owned())
}

/// The widths, in pt, of the overfull lines pdflatex reports in `log`.
fn overfull(log: &str) -> Vec<f64> {
    log.lines()
        .filter_map(|l| l.strip_prefix("Overfull \\hbox ("))
        .filter_map(|rest| rest.split_once("pt too wide"))
        .filter_map(|(width, _)| width.parse().ok())
        .collect()
}

#[test]
fn every_correction_fits_its_page() {
    if !common::tool("pdflatex") {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let mut compiled = 0;
    let mut wide = Vec::new();
    for (k, (name, problem)) in problems().into_iter().enumerate() {
        for lang in [Lang::Fr, Lang::En] {
            let options = document::Options {
                lang: Some(lang),
                figure: false,
                ..document::Options::new(Format::Latex)
            };
            let Ok(tex) = document::render_input_text(&problem, &options) else {
                continue;
            };
            let stem = format!("p{k}-{}", lang.code());
            let log = compile(dir.path(), &stem, &tex)
                .unwrap_or_else(|| panic!("{name} {lang:?} does not compile"));
            compiled += 1;
            for width in overfull(&log) {
                if width > 1.0 {
                    wide.push(format!("{name} {lang:?}: {width} pt"));
                }
            }
        }
    }
    assert!(compiled >= 30, "{compiled} documents");
    assert!(wide.is_empty(), "overfull lines:\n{}", wide.join("\n"));
}

/// A random problem of kind `k % 8`, as a teacher's new set has them: angles such as
/// 37.5° and 22.5°, fractions and roots in the placement and the ray, nested groups, a
/// listed mesh, a scene with three lights. Drawn by SplitMix64, so the same every run.
fn random_problem(rng: &mut raysteps::rng::SplitMix64, k: usize) -> String {
    let angles = ["37.5", "22.5", "52.5", "-67.5", "7.5", "112.5", "15", "-45"];
    let values = [
        "\"7/3\"",
        "\"-5/4\"",
        "\"sqrt(2)\"",
        "\"3/7\"",
        "\"-sqrt(3)/2\"",
        "2.5",
        "-3",
        "\"11/6\"",
    ];
    let mut pick = |list: &[&'static str]| list[rng.below(list.len() as u64) as usize];
    let placement = format!(
        "scale = [{}, {}, 1.5]\nrotate = [{}, {}, {}]\ntranslate = [{}, {}, {}]\n",
        pick(&["2", "\"3/2\"", "\"5/3\""]),
        pick(&["1", "\"7/4\"", "3"]),
        pick(&angles),
        pick(&angles),
        pick(&angles),
        pick(&values),
        pick(&values),
        pick(&values)
    );
    let ray = format!(
        "[ray]\norigin = [{}, {}, -9]\ndirection = [{}, {}, 1]\n",
        pick(&values),
        pick(&values),
        pick(&["\"1/9\"", "\"-1/7\"", "0", "\"sqrt(2)/11\""]),
        pick(&["\"1/8\"", "\"-1/6\"", "0", "\"sqrt(3)/13\""])
    );
    let object = |shape: &str| format!("[object]\nshape = \"{shape}\"\n");
    match k % 8 {
        0 => format!("{}{placement}{ray}", object("sphere")),
        1 => format!("{}{placement}{ray}", object("cube")),
        2 => format!(
            "{}minimum = -1\nmaximum = 2\nclosed = true\n{placement}{ray}",
            object("cylinder")
        ),
        3 => format!(
            "{}minimum = -1\nmaximum = 0\nclosed = true\n{placement}{ray}",
            object("cone")
        ),
        4 => format!(
            "{}vertices = [[\"-7/3\", \"-sqrt(2)\", 0.5], [\"11/4\", \"-5/7\", 1], [\"1/3\", \"13/5\", \"-sqrt(3)\"]]\n{placement}{ray}",
            object("triangle")
        ),
        5 => format!(
            "{}vertices = [[\"-7/3\", \"-sqrt(2)\", 0], [\"11/4\", \"-5/7\", 1], [\"1/3\", \"13/5\", \"-3/7\"], [\"-2/9\", \"1/11\", \"5/3\"]]\n\
             faces = [[1, 2, 3], [1, 3, 4], [2, 4, 3]]\n{placement}{ray}",
            object("mesh")
        ),
        6 => format!(
            "[[objects]]\nname = \"boule\"\nshape = \"sphere\"\n{placement}material = {{ reflective = 0.5, transparency = 0.5, refractive_index = 1.5, shininess = 300 }}\n\
             [[objects]]\nname = \"sol\"\nshape = \"plane\"\ntranslate = [0, -3, 0]\n\
             [[lights]]\nposition = [{}, 10, -10]\n[[lights]]\nposition = [-7, {}, -3]\nintensity = [0.5, \"1/3\", 0.25]\n\
             [[lights]]\nposition = [\"sqrt(2)\", 4, -8]\n[trace]\ndepth = 2\n{ray}",
            pick(&values),
            pick(&values)
        ),
        _ => format!(
            "[[objects]]\nname = \"bras\"\nshape = \"group\"\nrotate = [0, {}, 0]\ntranslate = [{}, 0, 0]\n\
             [[objects.children]]\nname = \"main\"\nshape = \"group\"\nrotate = [0, 0, {}]\ntranslate = [0, {}, 0]\n\
             [[objects.children.children]]\nname = \"doigt\"\nshape = \"sphere\"\n{placement}{ray}",
            pick(&angles),
            pick(&values),
            pick(&angles),
            pick(&values)
        ),
    }
}

#[test]
fn random_problems_of_every_kind_fit_their_page() {
    if !common::tool("pdflatex") {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let mut rng = raysteps::rng::SplitMix64::new(20261225);
    let (mut compiled, mut wide) = (0, Vec::new());
    for k in 0..16 {
        let toml = random_problem(&mut rng, k);
        let input = Input::from_toml(&toml, "random.toml")
            .unwrap_or_else(|e| panic!("problem {k}: {e}\n{toml}"));
        let lang = if k % 2 == 0 { Lang::Fr } else { Lang::En };
        let options = document::Options {
            lang: Some(lang),
            figure: false,
            ..document::Options::new(Format::Latex)
        };
        let tex = document::render_input_text(&input, &options)
            .unwrap_or_else(|e| panic!("problem {k}: {e}\n{toml}"));
        let stem = format!("r{k}");
        let log = compile(dir.path(), &stem, &tex)
            .unwrap_or_else(|| panic!("problem {k} does not compile:\n{toml}"));
        compiled += 1;
        wide.extend(
            overfull(&log)
                .into_iter()
                .filter(|w| *w > 1.0)
                .map(|w| format!("problem {k}: {w} pt\n{toml}")),
        );
    }
    assert_eq!(compiled, 16);
    assert!(wide.is_empty(), "overfull lines:\n{}", wide.join("\n"));
}
