//! What each precision costs and loses on a problem: f32 and f64, each with the textbook
//! and the stable formulas, against the exact solution — time per solve, relative error of
//! t, distance of the hit point, angle of the normal, and whether hit or miss is right —
//! with each float mode's rigorous bound (its interval twin through the same solver), and
//! the built-in suite of numerical extremes.

use std::cmp::Ordering;
use std::time::{Duration, Instant};

use serde::Serialize;

use crate::exact::Exact;
use crate::geometry::linalg::Vec3;
use crate::geometry::scalar::Scalar;
use crate::geometry::shape::sphere::quadratic_roots;
use crate::interval::{Float, Interval};
use crate::problem::Problem;
use crate::solve::{Formulas, Intersection, Solution, SolveError, solve_with};

/// One mode's line of the table.
#[derive(Clone, Debug, Serialize)]
pub struct ModeRow {
    /// `f32 textbook`, `f64 stable`, `exact`, …
    pub mode: String,
    /// Median time of one solve, in nanoseconds.
    pub time_ns: f64,
    /// Whether the mode finds a hit (t > 0).
    pub hit: Option<bool>,
    /// Whether that agrees with the exact solution.
    pub hit_right: bool,
    /// |t − t_exact| / |t_exact| of the first hit.
    pub t_error: Option<f64>,
    /// |p − p_exact| / |p_exact| of the world hit point.
    pub point_error: Option<f64>,
    /// The angle between the world normals, in degrees.
    pub normal_angle_deg: Option<f64>,
    /// The rigorous bound on |t − t_exact| / |t_exact| from the mode's interval twin.
    pub t_bound: Option<f64>,
    /// The hit/miss decision is outside the mode's own error bound.
    pub decision_certain: bool,
    /// Why the mode has no answer (a division by zero, an overflow …).
    pub failure: Option<String>,
    /// For a bare quadratic: how many distinct real roots the mode finds.
    pub roots: Option<usize>,
}

/// The table for one problem.
#[derive(Clone, Debug, Serialize)]
pub struct Table {
    pub name: String,
    /// The exact first t, as plain text, or null for a miss.
    pub t_exact: Option<String>,
    pub rows: Vec<ModeRow>,
}

/// The median wall time of `f`, over batches filling about `budget`.
fn time<T>(budget: Duration, mut f: impl FnMut() -> T) -> f64 {
    let start = Instant::now();
    std::hint::black_box(f());
    let once = start.elapsed().max(Duration::from_nanos(20));
    let per_batch = ((budget.as_secs_f64() / 9.0) / once.as_secs_f64()).clamp(1.0, 1e6) as u32;
    let mut samples: Vec<f64> = (0..9)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..per_batch {
                std::hint::black_box(f());
            }
            t.elapsed().as_nanos() as f64 / f64::from(per_batch)
        })
        .collect();
    samples.sort_by(f64::total_cmp);
    samples[4]
}

/// |a − b|/|b|, exactly, as f64 (b ≠ 0; |a − b| when b = 0).
fn relative(a: f64, b: &Exact) -> Option<f64> {
    let diff = (&Exact::from_f64(a)? - b).abs();
    Some(if b.is_zero() {
        diff.to_f64()
    } else {
        (&diff / &b.abs()).to_f64()
    })
}

fn point_error<S: Scalar>(p: &Vec3<S>, e: &Vec3<Exact>) -> Option<f64> {
    let mut d2 = Exact::zero();
    let mut n2 = Exact::zero();
    for (x, y) in p.to_array().iter().zip(e.to_array().iter()) {
        let d = &Exact::from_f64(x.to_f64())? - y;
        d2 = d2 + &d * &d;
        n2 = n2 + y * y;
    }
    Some(if n2.is_zero() {
        d2.to_f64().sqrt()
    } else {
        (d2.to_f64() / n2.to_f64()).sqrt()
    })
}

fn angle_deg<S: Scalar>(n: &Vec3<S>, e: &Vec3<Exact>) -> f64 {
    let a = n.to_array().map(|c| c.to_f64());
    let b = e.to_array().map(|c| c.to_f64());
    let cross = [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ];
    let sin = cross.iter().map(|c| c * c).sum::<f64>().sqrt();
    let cos = a.iter().zip(&b).map(|(x, y)| x * y).sum::<f64>();
    sin.atan2(cos).to_degrees()
}

/// Whether the interval twin decides hit or miss: the discriminant's sign (sphere), the
/// denominator's (plane) and the first t's sign lie outside their enclosures' zero.
pub fn decided<F: Float>(s: &Solution<Interval<F>>) -> bool {
    let sign_clear = match &s.intersection {
        Intersection::Sphere(q) => !q.discriminant.contains_zero(),
        Intersection::Plane(p) => !p.denominator.contains_zero(),
    };
    sign_clear && s.hits.iter().all(|h| !h.t.contains_zero())
}

fn float_row<F: Float>(
    problem: &Problem,
    exact: &Solution<Exact>,
    formulas: Formulas,
    budget: Duration,
) -> ModeRow {
    let mode = format!("{} {}", F::NAME, formulas.name());
    let exact_first = exact.first_hit.map(|i| &exact.hits[i]);
    let result = solve_with::<F>(problem, formulas);
    let twin = solve_with::<Interval<F>>(problem, formulas);
    let decision_certain = twin.as_ref().is_ok_and(decided);
    let s = match result {
        Ok(s) => s,
        Err(e) => {
            return ModeRow {
                mode,
                time_ns: time(budget, || solve_with::<F>(problem, formulas).is_ok()),
                hit: None,
                hit_right: false,
                t_error: None,
                point_error: None,
                normal_angle_deg: None,
                t_bound: None,
                decision_certain,
                failure: Some(e.to_string()),
                roots: None,
            };
        }
    };
    let first = s.first_hit.map(|i| &s.hits[i]);
    let hit = first.is_some();
    let (t_error, point_err, normal_angle, t_bound) = match (first, exact_first) {
        (Some(h), Some(e)) => {
            let t_bound = twin.as_ref().ok().and_then(|tw| {
                let th = tw.first_hit.map(|i| &tw.hits[i])?;
                let bound = th.t.bound_around(h.t.to_f64());
                Some(bound / e.t.to_f64().abs().max(f64::MIN_POSITIVE))
            });
            (
                relative(h.t.to_f64(), &e.t),
                point_error(&h.point_world, &e.point_world),
                Some(angle_deg(&h.normal_world, &e.normal_world)),
                t_bound,
            )
        }
        _ => (None, None, None, None),
    };
    let nonfinite = first.is_some_and(|h| !h.t.to_f64().is_finite());
    ModeRow {
        mode,
        time_ns: time(budget, || solve_with::<F>(problem, formulas).is_ok()),
        hit: Some(hit),
        hit_right: hit == exact_first.is_some() && !nonfinite,
        t_error,
        point_error: point_err,
        normal_angle_deg: normal_angle,
        t_bound,
        decision_certain,
        failure: nonfinite.then(|| "t is not finite (overflow)".to_owned()),
        roots: None,
    }
}

/// The table of one problem; `budget` is the time spent timing each mode.
pub fn measure(name: &str, problem: &Problem, budget: Duration) -> Result<Table, SolveError> {
    let exact = solve_with::<Exact>(problem, Formulas::Textbook)?;
    let mut rows = Vec::new();
    for formulas in [Formulas::Textbook, Formulas::Stable] {
        rows.push(float_row::<f32>(problem, &exact, formulas, budget));
    }
    for formulas in [Formulas::Textbook, Formulas::Stable] {
        rows.push(float_row::<f64>(problem, &exact, formulas, budget));
    }
    rows.push(ModeRow {
        mode: "exact".into(),
        time_ns: time(budget, || {
            solve_with::<Exact>(problem, Formulas::Textbook).is_ok()
        }),
        hit: Some(exact.first_hit.is_some()),
        hit_right: true,
        t_error: exact.first_hit.map(|_| 0.0),
        point_error: exact.first_hit.map(|_| 0.0),
        normal_angle_deg: exact.first_hit.map(|_| 0.0),
        t_bound: exact.first_hit.map(|_| 0.0),
        decision_certain: true,
        failure: None,
        roots: None,
    });
    let t_exact = exact.first_hit.map(|i| exact.hits[i].t.to_plain());
    Ok(Table {
        name: name.to_owned(),
        t_exact,
        rows,
    })
}

/// Kahan's quadratic, fed straight to the quadratic solver: the larger root's relative
/// error and whether the two roots are told apart, for each float mode.
pub fn kahan_table(budget: Duration) -> Table {
    let (a, b, c) = (
        Exact::parse("94906265.625").unwrap(),
        Exact::from(-2 * 94_906_267i64),
        Exact::parse("94906268.375").unwrap(),
    );
    let (_, exact_roots) =
        quadratic_roots(&a, &b, &c, Formulas::Textbook).expect("Kahan's quadratic has real roots");
    fn row<F: Float>(
        a: &Exact,
        b: &Exact,
        c: &Exact,
        exact: &[Exact],
        formulas: Formulas,
        budget: Duration,
    ) -> ModeRow {
        let (fa, fb, fc) = (F::from_exact(a), F::from_exact(b), F::from_exact(c));
        let solved = quadratic_roots(&fa, &fb, &fc, formulas);
        let twin = quadratic_roots(
            &Interval::<F>::from_exact(a),
            &Interval::from_exact(b),
            &Interval::from_exact(c),
            formulas,
        );
        let roots = solved.as_ref().map(|(_, r)| r.clone()).unwrap_or_default();
        let larger = roots.last().map(|t| t.to_f64());
        ModeRow {
            mode: format!("{} {}", F::NAME, formulas.name()),
            time_ns: time(budget, || quadratic_roots(&fa, &fb, &fc, formulas).is_ok()),
            hit: None,
            hit_right: roots.len() == exact.len(),
            t_error: larger.and_then(|t| relative(t, &exact[1])),
            point_error: None,
            normal_angle_deg: None,
            t_bound: twin
                .as_ref()
                .ok()
                .and_then(|(_, r)| Some(r.last()?.bound_around(larger?) / exact[1].to_f64())),
            decision_certain: twin.is_ok_and(|(d, _)| !d.contains_zero()),
            failure: solved.err().map(|e| e.to_string()),
            roots: Some(roots.len()),
        }
    }
    let mut rows = Vec::new();
    for formulas in [Formulas::Textbook, Formulas::Stable] {
        rows.push(row::<f32>(&a, &b, &c, &exact_roots, formulas, budget));
    }
    for formulas in [Formulas::Textbook, Formulas::Stable] {
        rows.push(row::<f64>(&a, &b, &c, &exact_roots, formulas, budget));
    }
    rows.push(ModeRow {
        mode: "exact".into(),
        time_ns: time(budget, || {
            quadratic_roots(&a, &b, &c, Formulas::Textbook).is_ok()
        }),
        hit: Some(true),
        hit_right: true,
        t_error: Some(0.0),
        point_error: None,
        normal_angle_deg: None,
        t_bound: Some(0.0),
        decision_certain: true,
        failure: None,
        roots: Some(exact_roots.len()),
    });
    // "t" here is the larger root of the quadratic.
    Table {
        name: "kahan-quadratic".into(),
        t_exact: Some(exact_roots[1].to_plain()),
        rows,
    }
}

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

fn sci(x: Option<f64>) -> String {
    match x {
        None => "—".into(),
        Some(0.0) => "0".into(),
        Some(v) => format!("{v:.1e}"),
    }
}

fn duration(ns: f64) -> String {
    if ns < 1e3 {
        format!("{ns:.0} ns")
    } else if ns < 1e6 {
        format!("{:.1} µs", ns / 1e3)
    } else {
        format!("{:.1} ms", ns / 1e6)
    }
}

impl Table {
    /// The table as Markdown.
    pub fn markdown(&self) -> String {
        let mut out = format!("### {}\n\n", self.name);
        if let Some(t) = &self.t_exact {
            out.push_str(&format!("Exact t = `{t}`\n\n"));
        } else {
            out.push_str("Exact: no hit.\n\n");
        }
        out.push_str("| mode | time | hit | hit/miss right | rel. error of t | bound on it | rel. error of the point | normal angle (°) | decision certain |\n");
        out.push_str("|---|---:|:-:|:-:|---:|---:|---:|---:|:-:|\n");
        for r in &self.rows {
            let hit = match (&r.failure, r.hit) {
                (Some(f), _) => format!("failed: {f}"),
                (None, _) if r.roots.is_some() => match r.roots {
                    Some(1) => "1 root (false double root)".into(),
                    Some(n) => format!("{n} roots"),
                    None => unreachable!(),
                },
                (None, Some(true)) => "hit".into(),
                (None, Some(false)) => "miss".into(),
                (None, None) => "—".into(),
            };
            out.push_str(&format!(
                "| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                r.mode,
                duration(r.time_ns),
                hit,
                if r.hit_right { "yes" } else { "**no**" },
                sci(r.t_error),
                sci(r.t_bound),
                sci(r.point_error),
                sci(r.normal_angle_deg),
                if r.decision_certain { "yes" } else { "no" },
            ));
        }
        out
    }
}

/// The radius of the distance family's sphere.
pub const FAMILY_RADIUS: f64 = 0.1;

/// The plot of the distance family: how far along the ray each float mode puts the hit,
/// in radii of the sphere (|t − t_exact|·|v| / R, with |v| = 1), against the distance of
/// the ray's origin, log–log; a wrong hit/miss is drawn as a cross at the top. (The relative
/// error of t alone hides the failure: at 1e9 a hit off by the whole sphere is still 3e-11
/// of t.)
pub fn plot_svg(points: &[(f64, Table)]) -> String {
    const W: f64 = 720.0;
    const H: f64 = 420.0;
    let (left, right, top, bottom) = (70.0, 160.0, 30.0, 50.0);
    let (x_min, x_max) = (0.0, 9.0);
    let (y_min, y_max) = (-18.0, 1.0);
    let x = |d: f64| left + (d.log10() - x_min) / (x_max - x_min) * (W - left - right);
    let y = |e: f64| {
        top + (y_max - e.max(1e-18).log10().clamp(y_min, y_max)) / (y_max - y_min)
            * (H - top - bottom)
    };
    let colors = ["#d62728", "#ff7f0e", "#1f77b4", "#2ca02c"];
    let mut svg = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{W}\" height=\"{H}\" viewBox=\"0 0 {W} {H}\" font-family=\"sans-serif\" font-size=\"12\">\n\
         <rect width=\"{W}\" height=\"{H}\" fill=\"white\"/>\n"
    );
    for k in (y_min as i32..=y_max as i32).step_by(3) {
        let py = y(10f64.powi(k));
        svg.push_str(&format!(
            "<line x1=\"{left}\" y1=\"{py:.1}\" x2=\"{:.1}\" y2=\"{py:.1}\" stroke=\"#e4e4e4\"/><text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\">1e{k}</text>\n",
            W - right,
            left - 6.0,
            py + 4.0
        ));
    }
    for k in 0..=9 {
        let px = x(10f64.powi(k));
        svg.push_str(&format!(
            "<line x1=\"{px:.1}\" y1=\"{top}\" x2=\"{px:.1}\" y2=\"{:.1}\" stroke=\"#e4e4e4\"/><text x=\"{px:.1}\" y=\"{:.1}\" text-anchor=\"middle\">1e{k}</text>\n",
            H - bottom,
            H - bottom + 16.0
        ));
    }
    svg.push_str(&format!(
        "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\">distance of the ray's origin (sphere of radius 0.1)</text>\n\
         <text x=\"16\" y=\"{:.1}\" transform=\"rotate(-90 16 {:.1})\" text-anchor=\"middle\">error of the hit along the ray, in radii</text>\n",
        (left + W - right) / 2.0,
        H - 12.0,
        (top + H - bottom) / 2.0,
        (top + H - bottom) / 2.0
    ));
    let modes = ["f32 textbook", "f32 stable", "f64 textbook", "f64 stable"];
    for (m, mode) in modes.iter().enumerate() {
        let mut path = String::new();
        for (d, table) in points {
            let Some(row) = table.rows.iter().find(|r| r.mode == *mode) else {
                continue;
            };
            let px = x(*d);
            let t_exact = table
                .t_exact
                .as_deref()
                .and_then(|t| Exact::parse(t).ok())
                .map_or(*d, |t| t.to_f64());
            if row.hit_right {
                let py = y(row.t_error.unwrap_or(0.0) * t_exact / FAMILY_RADIUS);
                path.push_str(&format!(
                    "{}{px:.1},{py:.1} ",
                    if path.is_empty() { "M" } else { "L" }
                ));
                svg.push_str(&format!(
                    "<circle cx=\"{px:.1}\" cy=\"{py:.1}\" r=\"3\" fill=\"{}\"/>\n",
                    colors[m]
                ));
            } else {
                let py = top + 6.0 + m as f64 * 7.0;
                svg.push_str(&format!(
                    "<path d=\"M{:.1},{:.1}l8,8m0,-8l-8,8\" stroke=\"{}\" stroke-width=\"2\"/>\n",
                    px - 4.0,
                    py - 4.0,
                    colors[m]
                ));
            }
        }
        if !path.is_empty() {
            svg.push_str(&format!(
                "<path d=\"{path}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\"/>\n",
                colors[m]
            ));
        }
        let ly = top + 20.0 + m as f64 * 20.0;
        svg.push_str(&format!(
            "<line x1=\"{:.1}\" y1=\"{ly:.1}\" x2=\"{:.1}\" y2=\"{ly:.1}\" stroke=\"{}\" stroke-width=\"2\"/><text x=\"{:.1}\" y=\"{:.1}\">{mode}</text>\n",
            W - right + 12.0,
            W - right + 32.0,
            colors[m],
            W - right + 38.0,
            ly + 4.0
        ));
    }
    svg.push_str(&format!(
        "<text x=\"{:.1}\" y=\"{:.1}\">× wrong hit/miss</text>\n</svg>\n",
        W - right + 12.0,
        top + 110.0
    ));
    svg
}

impl ModeRow {
    /// Whether this row's t is within `tolerance` relative of the exact t.
    pub fn t_within(&self, tolerance: f64) -> bool {
        self.t_error
            .is_some_and(|e| e.partial_cmp(&tolerance) != Some(Ordering::Greater))
    }
}
