//! The built-in problems at the numerical extremes (the `stability` suite), and the
//! family of the plot: one sphere seen from further and further away.

use crate::accuracy::plot::FAMILY_RADIUS;
use crate::problem::Problem;

/// The built-in problems at the numerical extremes, by name.
pub fn stability_suite() -> Vec<(&'static str, Problem)> {
    let sphere = |scale: &str, rotate: &str, translate: &str, origin: &str, direction: &str| {
        let text = format!(
            "[object]\nshape = \"sphere\"\nscale = {scale}\nrotate = {rotate}\ntranslate = {translate}\n\
             [ray]\norigin = {origin}\ndirection = {direction}\n"
        );
        Problem::from_toml(&text, "suite").expect("a valid built-in problem")
    };
    let tangent = crate::problem::EXAMPLES
        .iter()
        .find(|(n, _)| *n == "tangent")
        .expect("the tangent example")
        .1;
    vec![
        (
            "far-origin-1e7",
            sphere(
                "0.1",
                "[0, 0, 0]",
                "[0, 0, 0]",
                "[-1e7, 0.095, 0]",
                "[1, 0, 0]",
            ),
        ),
        (
            "far-origin-400",
            sphere(
                "0.1",
                "[0, 0, 0]",
                "[0, 0, 0]",
                "[-400, 0.095, 0]",
                "[1, 0, 0]",
            ),
        ),
        (
            "tangent-ellipsoid",
            Problem::from_toml(tangent, "tangent").expect("the tangent example"),
        ),
        (
            "rotate-90",
            sphere(
                "[3, 2, 1]",
                "[0, 0, 90]",
                "[-3, 1, 0]",
                "[3, 4, 0]",
                "[-6, -3, 0]",
            ),
        ),
        (
            "rotate-180",
            sphere(
                "[3, 2, 1]",
                "[0, 0, 180]",
                "[-3, 1, 0]",
                "[3, 4, 0]",
                "[-6, -3, 0]",
            ),
        ),
        (
            "rotate-270",
            sphere(
                "[3, 2, 1]",
                "[0, 0, 270]",
                "[-3, 1, 0]",
                "[3, 4, 0]",
                "[-6, -3, 0]",
            ),
        ),
        (
            "near-singular-scale",
            sphere(
                "[1, 1, 1e-7]",
                "[0, 0, 0]",
                "[0, 0, 0]",
                "[0.3, 0.2, 5]",
                "[0, 0, -1]",
            ),
        ),
        (
            "scale-1e20",
            sphere(
                "1e20",
                "[0, 0, 0]",
                "[0, 0, 0]",
                "[0.5e20, 0.3e20, 5e20]",
                "[0, 0, -1]",
            ),
        ),
        (
            "scale-1e-20",
            sphere(
                "1e-20",
                "[0, 0, 0]",
                "[0, 0, 0]",
                "[0.5e-20, 0.3e-20, 5e-20]",
                "[0, 0, -1]",
            ),
        ),
        (
            "tiny-sphere-far",
            sphere(
                "1e-3",
                "[0, 0, 0]",
                "[1e6, 0, 0]",
                "[1000000.0003, 0.0002, 1]",
                "[0, 0, -1]",
            ),
        ),
        (
            "origin-1e-6-outside",
            sphere(
                "1",
                "[0, 0, 0]",
                "[0, 0, 0]",
                "[1.000001, 0, 0]",
                "[-1, 0, 0]",
            ),
        ),
        (
            "direction-1e-25",
            sphere(
                "1",
                "[0, 0, 0]",
                "[0, 0, 0]",
                "[0.3, 0.2, 5]",
                "[0, 0, -1e-25]",
            ),
        ),
    ]
}

/// The family of the plot: a sphere of radius 0.1 seen from 10^k along x, k = 0..=9.
pub fn distance_family() -> Vec<(f64, Problem)> {
    (0..=9)
        .map(|k| {
            let text = format!(
                "[object]\nshape = \"sphere\"\nscale = {FAMILY_RADIUS}\n[ray]\norigin = [\"-10^{k}\", 0.095, 0]\ndirection = [1, 0, 0]\n"
            );
            (10f64.powi(k), Problem::from_toml(&text, "family").expect("a valid family problem"))
        })
        .collect()
}
