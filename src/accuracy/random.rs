//! The trade over many problems (`accuracy --random N`): N problems drawn from a seed —
//! teacher-like (small integers, multiples of 15°, non-uniform scales, rays aimed near the
//! object) or extreme (far origins, tiny and huge scales, near-tangent rays, rays almost
//! parallel to a plane) — each solved exactly and in f32 and f64 with the textbook and the
//! stable formulas, every float result beside its interval twin. Per mode: the median time
//! of the correction's solve and of the silent trace (a picture's pixel), the relative error of t and of the hit point and the normal's angle
//! (median, p99, max), how often hit or miss disagrees with exact, how often the twin
//! certifies the decision, and how often a certified result was wrong — the decision
//! against exact, or the exact t outside the twin's enclosure. That last count must be 0.
//!
//! Problems are drawn sequentially from the seed and solved on every core (rayon); the
//! report depends on the seed only, except the times.

use std::time::Instant;

use rayon::prelude::*;
use serde::Serialize;

use crate::exact::Exact;
use crate::geometry::linalg::Vec3;
use crate::geometry::scalar::FloatMode;
use crate::geometry::shape::Hits;
use crate::interval::Interval;
use crate::problem::Problem;
use crate::rng::SplitMix64;
use crate::solve::{Formulas, Prepared, Solution, first_hit, solve_with, vec3};

/// Which problems are drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Family {
    /// Problems like a teacher's: small integers and common angles.
    Teacher,
    /// Extreme problems: far origins, tiny and huge scales, near tangents.
    Extreme,
    /// Half of each, alternately.
    All,
}

impl Family {
    /// Its name in reports: `teacher`, `extreme` or `all`.
    pub fn name(self) -> &'static str {
        match self {
            Family::Teacher => "teacher",
            Family::Extreme => "extreme",
            Family::All => "all",
        }
    }
}

/// The float modes compared, in the report's order.
const MODES: [(&str, bool, Formulas); 4] = [
    ("f32 textbook", false, Formulas::Textbook),
    ("f32 stable", false, Formulas::Stable),
    ("f64 textbook", true, Formulas::Textbook),
    ("f64 stable", true, Formulas::Stable),
];

/// Median, 99th percentile and maximum of a sample.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, schemars::JsonSchema)]
pub struct Spread {
    /// The median.
    pub median: f64,
    /// The 99th percentile.
    pub p99: f64,
    /// The largest.
    pub max: f64,
}

impl Spread {
    fn of(values: &mut [f64]) -> Option<Spread> {
        if values.is_empty() {
            return None;
        }
        values.sort_by(f64::total_cmp);
        let at = |q: f64| values[((values.len() - 1) as f64 * q).round() as usize];
        Some(Spread {
            median: at(0.5),
            p99: at(0.99),
            max: values[values.len() - 1],
        })
    }
}

/// One mode's line of the report.
#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct ModeSummary {
    /// The mode's name (`f64 stable`).
    pub mode: String,
    /// The median time of the correction's solve (every step it shows), in ns.
    pub time_ns: f64,
    /// The median time of the silent trace (the first hit on the problem converted once,
    /// nothing recorded: a picture's pixel), in ns.
    pub trace_ns: f64,
    /// Over the problems both the mode and exact hit.
    pub t_error: Option<Spread>,
    /// The world point's relative error.
    pub point_error: Option<Spread>,
    /// The world normal's angle to exact's, in degrees.
    pub normal_angle_deg: Option<Spread>,
    /// Hit where exact misses, or miss where exact hits (a failed solve counts).
    pub disagreements: usize,
    /// The interval twin decides hit or miss.
    pub certified: usize,
    /// Certified, yet the decision differs from exact's or the exact t lies outside the
    /// twin's enclosure of t.
    pub certified_wrong: usize,
    /// Every t error, for the plot (not in the JSON).
    #[serde(skip)]
    pub t_errors: Vec<f64>,
}

/// The report of a random run.
#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct Report {
    /// The family drawn (`teacher`, `extreme`, `all`).
    pub family: &'static str,
    /// How many problems were drawn.
    pub count: usize,
    /// The seed they were drawn from.
    pub seed: u64,
    /// Problems the exact solver could not work (within its limits); left out.
    pub skipped: usize,
    /// The exact correction's median solve time, in ns.
    pub exact_time_ns: f64,
    /// The exact silent trace's median time, in ns.
    pub exact_trace_ns: f64,
    /// Each float mode's line, in the report's order.
    pub modes: Vec<ModeSummary>,
}

fn pick(rng: &mut SplitMix64, lo: i64, hi: i64) -> i64 {
    lo + rng.below((hi - lo + 1) as u64) as i64
}

/// One teacher-like problem: a sphere, cube, cylinder or plane, scale 1–4 per axis, a
/// rotation about one axis at a multiple of 15° (as the slides' exercises turn about one
/// axis), translation and origin small integers, the ray aimed at the object's centre give
/// or take one.
fn teacher(rng: &mut SplitMix64) -> String {
    let shape = ["sphere", "sphere", "cube", "cylinder", "plane"][pick(rng, 0, 4) as usize];
    let scale = [pick(rng, 1, 4), pick(rng, 1, 4), pick(rng, 1, 4)];
    let mut rotate = [0i64; 3];
    rotate[pick(rng, 0, 2) as usize] = 15 * pick(rng, 0, 23);
    let translate = [pick(rng, -5, 5), pick(rng, -5, 5), pick(rng, -5, 5)];
    let origin = [pick(rng, -9, 9), pick(rng, -9, 9), pick(rng, -9, 9)];
    let mut direction: [i64; 3] =
        std::array::from_fn(|k| translate[k] - origin[k] + pick(rng, -1, 1));
    if direction == [0, 0, 0] {
        direction = [1, 0, 0];
    }
    format!(
        "[object]\nshape = \"{shape}\"\nscale = {scale:?}\nrotate = {rotate:?}\ntranslate = {translate:?}\n\
         [ray]\norigin = {origin:?}\ndirection = {direction:?}\n"
    )
}

/// One extreme problem, as the stability suite's, with drawn mantissas and exponents: a
/// sphere seen from far away, a tiny or huge sphere, a ray grazing an ellipsoid's rim, or a
/// ray almost parallel to a plane.
fn extreme(rng: &mut SplitMix64) -> String {
    let m = pick(rng, 10, 99);
    match pick(rng, 0, 3) {
        0 => {
            // The unit sphere from m·10^k (k from 2 to 7) along x, aimed off-centre by
            // 0 … 0.95 of its radius per unit of distance… scaled to the distance.
            let k = pick(rng, 2, 7);
            let off = pick(rng, 0, 95);
            format!(
                "[object]\nshape = \"sphere\"\n[ray]\norigin = [\"{m}e{k}\", 0, 0]\ndirection = [\"-{m}e{k}\", \"{off}/100\", 0]\n"
            )
        }
        1 => {
            // A sphere of radius m·10^k (k from −8 to 6) seen from three radii away.
            let k = pick(rng, -8, 6);
            let y = pick(rng, -9, 9);
            format!(
                "[object]\nshape = \"sphere\"\nscale = \"{m}e{k}\"\n[ray]\norigin = [\"{}e{k}\", \"{y}e{}\", 0]\ndirection = [-1, 0, 0]\n",
                3 * m,
                k
            )
            .replace(&format!("\"{y}e{k}\""), &format!("\"{}e{}\"", y * m / 10, k))
        }
        2 => {
            // A ray passing m·10^-k inside an ellipsoid's rim (k from 3 to 13).
            let k = pick(rng, 3, 13);
            format!(
                "[object]\nshape = \"sphere\"\nscale = [3, 2, 1]\n[ray]\norigin = [-5, \"2 - {m}e-{k}\", 0]\ndirection = [1, 0, 0]\n"
            )
        }
        _ => {
            // A ray at a slope of m·10^-k to the plane y = 0 (k from 4 to 13), from a height
            // of 1 to 9.
            let k = pick(rng, 4, 13);
            let h = pick(rng, 1, 9);
            format!(
                "[object]\nshape = \"plane\"\n[ray]\norigin = [0, {h}, 0]\ndirection = [1, \"-{m}e-{k}\", 0]\n"
            )
        }
    }
}

/// What one problem gives each mode.
struct Outcome {
    exact_time_ns: f64,
    exact_trace_ns: f64,
    modes: Vec<ModeOutcome>,
}

struct ModeOutcome {
    time_ns: f64,
    trace_ns: f64,
    /// t, point and normal errors, when both hit.
    errors: Option<(f64, f64, f64)>,
    disagrees: bool,
    certified: bool,
    certified_wrong: bool,
}

/// The mean times, in ns over `runs` runs, of the correction's solve and of the silent
/// trace on the problem converted once (NaN where the mode cannot convert it).
fn times<S: crate::geometry::scalar::Scalar>(
    problem: &Problem,
    formulas: Formulas,
    runs: u32,
) -> (f64, f64) {
    let mean = |f: &mut dyn FnMut()| {
        let start = Instant::now();
        for _ in 0..runs {
            f();
        }
        start.elapsed().as_nanos() as f64 / f64::from(runs)
    };
    let solve_ns = mean(&mut || {
        std::hint::black_box(solve_with::<S>(problem, formulas).is_ok());
    });
    let origin: Vec3<S> = vec3(&problem.ray.origin);
    let direction: Vec3<S> = vec3(&problem.ray.direction);
    let Ok(prepared) = Prepared::<S>::new(&problem.object) else {
        return (solve_ns, f64::NAN);
    };
    let mut hits = Hits::new();
    let trace_ns = mean(&mut || {
        std::hint::black_box(
            first_hit(&prepared, &origin, &direction, formulas, &mut hits).is_ok(),
        );
    });
    (solve_ns, trace_ns)
}

fn mode_outcome<F: FloatMode>(
    problem: &Problem,
    exact: &Solution<Exact>,
    formulas: Formulas,
) -> ModeOutcome {
    let exact_hit = exact.first_hit.map(|i| &exact.hits[i]);
    let solved = solve_with::<F>(problem, formulas).ok();
    let twin = solve_with::<Interval<F>>(problem, formulas).ok();
    let first = solved
        .as_ref()
        .and_then(|s| s.first_hit.map(|i| &s.hits[i]))
        .filter(|h| h.t.to_f64().is_finite());
    let hit = first.is_some();
    let certified = twin.as_ref().is_some_and(crate::solve::decided);
    // The twin's decision, and whether its enclosure of the first t holds the exact one.
    let twin_first = twin.as_ref().and_then(|s| s.first_hit.map(|i| &s.hits[i]));
    let twin_hit = twin_first.is_some();
    let encloses = match (twin_first, exact_hit) {
        (Some(tw), Some(e)) => {
            let t = e.t.to_f64();
            tw.t.lo.to_f64_value() <= t && t <= tw.t.hi.to_f64_value()
        }
        (None, None) => true,
        _ => false,
    };
    let errors = match (first, exact_hit) {
        (Some(h), Some(e)) => Some((
            super::relative(h.t.to_f64(), &e.t).unwrap_or(f64::INFINITY),
            super::point_error(&h.point_world, &e.point_world).unwrap_or(f64::INFINITY),
            super::angle_deg(&h.normal_world, &e.normal_world),
        )),
        _ => None,
    };
    // Sixteen runs: a float trace is tens of ns, near the clock's own cost.
    let (time_ns, trace_ns) = times::<F>(problem, formulas, 16);
    ModeOutcome {
        time_ns,
        trace_ns,
        errors,
        disagrees: hit != exact_hit.is_some(),
        certified,
        certified_wrong: certified && (twin_hit != exact_hit.is_some() || !encloses),
    }
}

/// The problem's outcome in every mode; the exact solve and trace are timed on one problem
/// in eight (`timed`), once: they take a tenth of a millisecond or more, which the clock
/// reads well, and timing them on every problem would double the run.
fn outcome(problem: &Problem, timed: bool) -> Option<Outcome> {
    let exact = solve_with::<Exact>(problem, Formulas::Textbook).ok()?;
    let modes = MODES
        .iter()
        .map(|&(_, double, formulas)| {
            if double {
                mode_outcome::<f64>(problem, &exact, formulas)
            } else {
                mode_outcome::<f32>(problem, &exact, formulas)
            }
        })
        .collect();
    let (exact_time_ns, exact_trace_ns) = if timed {
        times::<Exact>(problem, Formulas::Textbook, 1)
    } else {
        (f64::NAN, f64::NAN)
    };
    Some(Outcome {
        exact_time_ns,
        exact_trace_ns,
        modes,
    })
}

/// Draws `count` problems of `family` from `seed` and measures every mode on them.
pub fn run(count: usize, seed: u64, family: Family) -> Report {
    let mut rng = SplitMix64::new(seed);
    let texts: Vec<String> = (0..count)
        .map(|k| match family {
            Family::Teacher => teacher(&mut rng),
            Family::Extreme => extreme(&mut rng),
            Family::All if k % 2 == 0 => teacher(&mut rng),
            Family::All => extreme(&mut rng),
        })
        .collect();
    let progress = crate::progress::Progress::start(count as u64, "problems");
    let outcomes: Vec<Option<Outcome>> = texts
        .par_iter()
        .enumerate()
        .map(|(k, text)| {
            let problem = Problem::from_toml(text, "random.toml").ok();
            let found = problem.and_then(|problem| {
                crate::exact::within_limits(|| outcome(&problem, k % 8 == 0))
                    .ok()
                    .flatten()
            });
            progress.step();
            found
        })
        .collect();
    drop(progress);
    let solved: Vec<&Outcome> = outcomes.iter().flatten().collect();
    let median = |mut v: Vec<f64>| {
        v.retain(|x| x.is_finite());
        Spread::of(&mut v).map_or(f64::NAN, |s| s.median)
    };
    let modes = MODES
        .iter()
        .enumerate()
        .map(|(m, &(name, _, _))| {
            let of = |f: fn(&(f64, f64, f64)) -> f64| -> Vec<f64> {
                solved
                    .iter()
                    .filter_map(|o| o.modes[m].errors.as_ref().map(f))
                    .collect()
            };
            let t_errors = of(|e| e.0);
            ModeSummary {
                mode: name.to_owned(),
                time_ns: median(solved.iter().map(|o| o.modes[m].time_ns).collect()),
                trace_ns: median(solved.iter().map(|o| o.modes[m].trace_ns).collect()),
                t_error: Spread::of(&mut t_errors.clone()),
                point_error: Spread::of(&mut of(|e| e.1)),
                normal_angle_deg: Spread::of(&mut of(|e| e.2)),
                disagreements: solved.iter().filter(|o| o.modes[m].disagrees).count(),
                certified: solved.iter().filter(|o| o.modes[m].certified).count(),
                certified_wrong: solved.iter().filter(|o| o.modes[m].certified_wrong).count(),
                t_errors,
            }
        })
        .collect();
    Report {
        family: family.name(),
        count,
        seed,
        skipped: outcomes.iter().filter(|o| o.is_none()).count(),
        exact_time_ns: median(solved.iter().map(|o| o.exact_time_ns).collect()),
        exact_trace_ns: median(solved.iter().map(|o| o.exact_trace_ns).collect()),
        modes,
    }
}

fn sci(x: f64) -> String {
    if x == 0.0 {
        "0".to_owned()
    } else {
        format!("{x:.1e}")
    }
}

fn spread(s: &Option<Spread>) -> String {
    s.map_or("—".to_owned(), |s| {
        format!("{} / {} / {}", sci(s.median), sci(s.p99), sci(s.max))
    })
}

impl Report {
    /// The report as a Markdown table, one row per mode.
    pub fn markdown(&self) -> String {
        let solved = self.count - self.skipped;
        let mut out = format!(
            "### {} random {} problems (seed {})\n\n{solved} solved exactly{}; the exact correction's solve takes {} and its silent trace {} (medians), {} times the f64 stable trace's.\n\n",
            self.count,
            self.family,
            self.seed,
            if self.skipped > 0 {
                format!(
                    ", {} beyond the exact engine's limits left out",
                    self.skipped
                )
            } else {
                String::new()
            },
            super::duration(self.exact_time_ns),
            super::duration(self.exact_trace_ns),
            self.modes
                .iter()
                .find(|m| m.mode == "f64 stable")
                .map_or("—".to_owned(), |m| super::times_ratio(
                    self.exact_trace_ns / m.trace_ns
                )),
        );
        out.push_str("| mode | solve | trace | rel. error of t (median / p99 / max) | rel. error of the point | normal angle (°) | hit/miss wrong | certified | certified but wrong |\n");
        out.push_str("|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
        for m in &self.modes {
            out.push_str(&format!(
                "| {} | {} | {} | {} | {} | {} | {} | {:.1} % | {} |\n",
                m.mode,
                super::duration(m.time_ns),
                super::duration(m.trace_ns),
                spread(&m.t_error),
                spread(&m.point_error),
                spread(&m.normal_angle_deg),
                m.disagreements,
                100.0 * m.certified as f64 / solved.max(1) as f64,
                m.certified_wrong,
            ));
        }
        out
    }

    /// The cumulative distribution of each mode's relative error of t, log scale, as an
    /// SVG.
    pub fn plot_svg(&self) -> String {
        const W: f64 = 720.0;
        const H: f64 = 420.0;
        let (left, right, top, bottom) = (70.0, 160.0, 30.0, 50.0);
        let (x_min, x_max) = (-20.0, 0.0);
        let x = |e: f64| {
            left + (e.max(1e-20).log10().clamp(x_min, x_max) - x_min) / (x_max - x_min)
                * (W - left - right)
        };
        let y = |q: f64| top + (1.0 - q) * (H - top - bottom);
        let colours = ["#d62728", "#ff7f0e", "#1f77b4", "#2ca02c"];
        let mut svg = super::plot::svg_start(W, H);
        for k in (x_min as i32..=x_max as i32).step_by(4) {
            let px = x(10f64.powi(k));
            svg.push_str(&format!(
                "<line x1=\"{px:.1}\" y1=\"{top}\" x2=\"{px:.1}\" y2=\"{:.1}\" stroke=\"#e4e4e4\"/><text x=\"{px:.1}\" y=\"{:.1}\" text-anchor=\"middle\">1e{k}</text>\n",
                H - bottom,
                H - bottom + 16.0
            ));
        }
        for q in [0.0, 0.25, 0.5, 0.75, 1.0] {
            let py = y(q);
            svg.push_str(&format!(
                "<line x1=\"{left}\" y1=\"{py:.1}\" x2=\"{:.1}\" y2=\"{py:.1}\" stroke=\"#e4e4e4\"/><text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\">{q}</text>\n",
                W - right,
                left - 6.0,
                py + 4.0
            ));
        }
        svg.push_str(&format!(
            "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\">relative error of t (an exact 0 at the left edge) — each mode's share of problems at or below it</text>\n",
            (left + W - right) / 2.0,
            H - 12.0
        ));
        for (k, m) in self.modes.iter().enumerate() {
            let mut errors = m.t_errors.clone();
            errors.sort_by(f64::total_cmp);
            let n = errors.len().max(1) as f64;
            let points: Vec<String> = errors
                .iter()
                .enumerate()
                .map(|(i, e)| format!("{:.1},{:.1}", x(*e), y((i + 1) as f64 / n)))
                .collect();
            let colour = colours[k % colours.len()];
            if !points.is_empty() {
                svg.push_str(&format!(
                    "<polyline fill=\"none\" stroke=\"{colour}\" stroke-width=\"1.5\" points=\"{}\"/>\n",
                    points.join(" ")
                ));
            }
            let ly = top + 16.0 * k as f64 + 8.0;
            svg.push_str(&format!(
                "<line x1=\"{:.1}\" y1=\"{ly:.1}\" x2=\"{:.1}\" y2=\"{ly:.1}\" stroke=\"{colour}\" stroke-width=\"2\"/><text x=\"{:.1}\" y=\"{:.1}\">{}</text>\n",
                W - right + 10.0,
                W - right + 30.0,
                W - right + 34.0,
                ly + 4.0,
                m.mode
            ));
        }
        svg.push_str("</svg>\n");
        svg
    }
}
