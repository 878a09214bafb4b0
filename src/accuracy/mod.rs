//! What each precision costs and loses on a problem: f32 and f64, each with the textbook
//! and the stable formulas, against the exact solution — the time of the correction's
//! solve and of the silent trace a picture runs (the first hit alone, on the problem
//! converted once; the conversion timed apart), relative error of
//! t, distance of the hit point, angle of the normal, and whether hit or miss is right —
//! with each float mode's rigorous bound (its interval twin through the same solver), and
//! the built-in suite of numerical extremes ([`suite`]) and its plot ([`plot`]).

use std::cmp::Ordering;
use std::time::{Duration, Instant};

use serde::Serialize;

use crate::exact::Exact;
use crate::geometry::linalg::Vec3;
use crate::geometry::scalar::FloatMode;
use crate::geometry::scalar::Scalar;
use crate::geometry::shape::Hits;
use crate::geometry::shape::quadratic_roots;
use crate::interval::Interval;
use crate::problem::Problem;
use crate::solve::{
    Formulas, Prepared, Solution, SolveError, decided, first_hit, solve_with, vec3,
};

pub mod plot;
pub mod random;
pub mod suite;

pub use plot::{FAMILY_RADIUS, plot_svg};
pub use suite::{distance_family, stability_suite};
/// One mode's line of the table.
#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct ModeRow {
    /// `f32 textbook`, `f64 stable`, `exact`, …
    pub mode: String,
    /// The median time of the correction's solve (every step it shows), in nanoseconds.
    pub time_ns: f64,
    /// The median time of the silent trace on the problem converted once (the first hit,
    /// its world point and normal, no step recorded: what a picture's pixel costs), in
    /// nanoseconds; none for a bare quadratic or a problem the mode cannot convert.
    pub trace_ns: Option<f64>,
    /// The median time of converting the problem into the mode once (its matrices and
    /// shape), apart from the solve; none for a bare quadratic.
    pub prepare_ns: Option<f64>,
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
#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct Table {
    /// The problem's name.
    pub name: String,
    /// The exact first t, as plain text, or null for a miss.
    pub t_exact: Option<String>,
    /// One row per mode: exact, then the float modes.
    pub rows: Vec<ModeRow>,
}

/// The JSON of `accuracy` on problems or a suite: one table per problem.
#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct Tables {
    /// The tables, in the problems' order.
    pub tables: Vec<Table>,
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

/// A mode's times on a problem: the correction's solve, the silent trace and the
/// conversion, each a median in nanoseconds.
struct Times {
    solve_ns: f64,
    trace_ns: Option<f64>,
    prepare_ns: Option<f64>,
}

/// The median times of the correction's solve ([`solve_with`]), of the silent trace on
/// the problem converted once ([`first_hit`], its hits' buffer reused as a picture reuses
/// it) and of that conversion ([`Prepared::new`]); no trace where the conversion fails.
fn times<S: Scalar>(problem: &Problem, formulas: Formulas, budget: Duration) -> Times {
    let origin: Vec3<S> = vec3(&problem.ray.origin);
    let direction: Vec3<S> = vec3(&problem.ray.direction);
    let solve_ns = time(budget, || solve_with::<S>(problem, formulas).is_ok());
    match Prepared::<S>::new(&problem.object) {
        Ok(prepared) => {
            let mut hits = Hits::new();
            Times {
                solve_ns,
                trace_ns: Some(time(budget, || {
                    first_hit(&prepared, &origin, &direction, formulas, &mut hits).is_ok()
                })),
                prepare_ns: Some(time(budget, || Prepared::<S>::new(&problem.object).is_ok())),
            }
        }
        Err(_) => Times {
            solve_ns,
            trace_ns: None,
            prepare_ns: None,
        },
    }
}

fn float_row<F: FloatMode>(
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
            let times = times::<F>(problem, formulas, budget);
            return ModeRow {
                mode,
                time_ns: times.solve_ns,
                trace_ns: times.trace_ns,
                prepare_ns: times.prepare_ns,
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
    let times = times::<F>(problem, formulas, budget);
    ModeRow {
        mode,
        time_ns: times.solve_ns,
        trace_ns: times.trace_ns,
        prepare_ns: times.prepare_ns,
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
    let times = times::<Exact>(problem, Formulas::Textbook, budget);
    rows.push(ModeRow {
        mode: "exact".into(),
        time_ns: times.solve_ns,
        trace_ns: times.trace_ns,
        prepare_ns: times.prepare_ns,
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
    fn row<F: FloatMode>(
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
            trace_ns: None,
            prepare_ns: None,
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
        trace_ns: None,
        prepare_ns: None,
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
        out.push_str("| mode | solve | trace | conversion | hit | hit/miss right | rel. error of t | bound on it | rel. error of the point | normal angle (°) | decision certain |\n");
        out.push_str("|---|---:|---:|---:|:-:|:-:|---:|---:|---:|---:|:-:|\n");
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
                "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                r.mode,
                duration(r.time_ns),
                r.trace_ns.map_or("—".to_owned(), duration),
                r.prepare_ns.map_or("—".to_owned(), duration),
                hit,
                if r.hit_right { "yes" } else { "**no**" },
                sci(r.t_error),
                sci(r.t_bound),
                sci(r.point_error),
                sci(r.normal_angle_deg),
                if r.decision_certain { "yes" } else { "no" },
            ));
        }
        if let Some(ratio) = self.exact_over_f64_trace() {
            out.push_str(&format!(
                "\nThe exact trace takes {} times the f64 stable trace's time.\n",
                times_ratio(ratio)
            ));
        }
        out
    }

    /// The exact silent trace's time over the f64 stable one's, where both were timed.
    pub fn exact_over_f64_trace(&self) -> Option<f64> {
        let of = |mode: &str| self.rows.iter().find(|r| r.mode == mode)?.trace_ns;
        Some(of("exact")? / of("f64 stable")?)
    }
}

/// A ratio of times, to three significant figures ("1650", "12.5", "3.14").
fn times_ratio(r: f64) -> String {
    if r >= 100.0 {
        let rounded = (r / 10f64.powi(r.log10().floor() as i32 - 2)).round()
            * 10f64.powi(r.log10().floor() as i32 - 2);
        format!("{rounded:.0}")
    } else if r >= 10.0 {
        format!("{r:.1}")
    } else {
        format!("{r:.2}")
    }
}

impl ModeRow {
    /// Whether this row's t is within `tolerance` relative of the exact t.
    pub fn t_within(&self, tolerance: f64) -> bool {
        self.t_error
            .is_some_and(|e| e.partial_cmp(&tolerance) != Some(Ordering::Greater))
    }
}

/// The tables of a built-in suite (`stability`: the numerical extremes, then Kahan's
/// quadratic), each mode timed for about `budget`.
pub fn run_suite(name: &str, budget: Duration) -> Result<Vec<Table>, String> {
    if name != "stability" {
        return Err(format!(
            "no suite named \"{name}\"; the suite is \"stability\""
        ));
    }
    let mut tables = Vec::new();
    for (name, problem) in stability_suite() {
        tables.push(measure(name, &problem, budget).map_err(|e| format!("{name}: {e}"))?);
    }
    tables.push(kahan_table(budget));
    Ok(tables)
}

/// The SVG plot of the distance family (see [`plot_svg`]).
pub fn distance_plot() -> Result<String, String> {
    let points: Vec<_> = distance_family()
        .into_iter()
        .map(|(d, p)| measure(&format!("d={d:e}"), &p, Duration::from_millis(5)).map(|t| (d, t)))
        .collect::<Result<_, _>>()
        .map_err(|e| e.to_string())?;
    Ok(plot_svg(&points))
}
