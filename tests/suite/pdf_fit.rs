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
            std::fs::write(dir.path().join(format!("{stem}.tex")), tex).unwrap();
            let status = std::process::Command::new("pdflatex")
                .args([
                    "-interaction=nonstopmode",
                    "-halt-on-error",
                    "-no-shell-escape",
                ])
                .arg(format!("{stem}.tex"))
                .current_dir(dir.path())
                .output()
                .unwrap();
            let log = std::fs::read_to_string(dir.path().join(format!("{stem}.log"))).unwrap();
            assert!(status.status.success(), "{name} {lang:?} does not compile");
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
