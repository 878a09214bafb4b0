//! The numerical extremes: exact mode gives the exact answer (each worked by hand in object
//! space, noted beside it), the stable float modes stay within their targets or flag the
//! case as undecided, their rigorous bounds hold, and the textbook float modes fail the
//! way the course warns they do.

use std::time::Duration;

use raysteps::accuracy::{self, ModeRow, Table};
use raysteps::exact::Exact;
use raysteps::geometry::shape::quadratic_roots;
use raysteps::problem::Problem;
use raysteps::solve::{Formulas, solve_with};

fn suite_case(name: &str) -> Problem {
    accuracy::stability_suite()
        .into_iter()
        .find(|(n, _)| *n == name)
        .unwrap()
        .1
}

fn table(name: &str) -> Table {
    accuracy::measure(name, &suite_case(name), Duration::from_micros(200)).unwrap()
}

fn row<'a>(t: &'a Table, mode: &str) -> &'a ModeRow {
    t.rows.iter().find(|r| r.mode == mode).unwrap()
}

fn exact_t(name: &str) -> Exact {
    let s = solve_with::<Exact>(&suite_case(name), Formulas::Textbook).unwrap();
    s.hits[s.first_hit.unwrap()].t.clone()
}

fn x(text: &str) -> Exact {
    Exact::parse(text).unwrap()
}

/// A stable mode on a case it decides: every compared value within `tolerance`.
fn assert_within(t: &Table, mode: &str, tolerance: f64) {
    let r = row(t, mode);
    assert!(r.decision_certain, "{}: {mode} should decide", t.name);
    assert!(r.hit_right, "{}: {mode} hit/miss", t.name);
    assert!(
        r.t_within(tolerance),
        "{}: {mode} t error {:?}",
        t.name,
        r.t_error
    );
    assert!(
        r.point_error.unwrap() <= tolerance,
        "{}: {mode} point error {:?}",
        t.name,
        r.point_error
    );
}

#[test]
fn a_far_origin_ray_is_hit_exactly_and_stably() {
    // Object space: r = (−1e8, 0.95, 0), v = (10, 0, 0); A = 100, B = −2e9,
    // C = 1e16 − 0.0975, Δ = 39, t = (2e9 − √39)/200.
    assert_eq!(exact_t("far-origin-1e7"), x("10000000 - sqrt(39)/200"));
    let t = table("far-origin-1e7");
    assert_within(&t, "f64 stable", 1e-8);
    // The textbook f64 loses the hit point to cancellation (r₀ + t·v with |r₀| = 1e7).
    let naive = row(&t, "f64 textbook");
    assert!(
        naive.point_error.is_none_or(|e| e > 1e-3) || !naive.hit_right,
        "{naive:?}"
    );
    // The same ray at 400 for f32.
    assert_eq!(exact_t("far-origin-400"), x("400 - sqrt(39)/200"));
    let t = table("far-origin-400");
    assert_within(&t, "f32 stable", 1e-3);
    let naive = row(&t, "f32 textbook");
    assert!(
        naive.point_error.is_none_or(|e| e > 1e-3) || !naive.hit_right,
        "{naive:?}"
    );
}

#[test]
fn an_exact_tangent_is_one_root_and_undecidable_in_floats() {
    let s = solve_with::<Exact>(&suite_case("tangent-ellipsoid"), Formulas::Textbook).unwrap();
    let raysteps::geometry::shape::AnyWork::Sphere(q) = &s.work else {
        panic!()
    };
    assert!(q.discriminant.is_zero());
    assert_eq!(q.roots[..], [Exact::from(5)]);
    let t = table("tangent-ellipsoid");
    for mode in ["f32 textbook", "f32 stable", "f64 textbook", "f64 stable"] {
        assert!(
            !row(&t, mode).decision_certain,
            "{mode} claims to decide a tangent"
        );
    }
}

#[test]
fn quarter_turns_are_exact_in_every_mode() {
    // Object space (rotations 90°, 180°, 270° about z of Situation A's ellipsoid, ray aimed
    // at its centre): r = (1, −3, 0)·s, v = −r/s, so t = 1 − 1/|r|: 1 − √10/10 and 3/5.
    for (name, expected) in [
        ("rotate-90", "1 - sqrt(10)/10"),
        ("rotate-180", "3/5"),
        ("rotate-270", "1 - sqrt(10)/10"),
    ] {
        assert_eq!(exact_t(name), x(expected), "{name}");
        let exact = solve_with::<Exact>(&suite_case(name), Formulas::Textbook).unwrap();
        let float = solve_with::<f64>(&suite_case(name), Formulas::Stable).unwrap();
        // cos 90° is 0, not 6.1e-17: every entry of the f64 matrix is the exact one rounded.
        for i in 0..4 {
            for j in 0..4 {
                assert_eq!(
                    float.object_to_world.rows[i][j],
                    exact.object_to_world.rows[i][j].to_f64(),
                    "{name} [{i}][{j}]"
                );
            }
        }
        assert_within(&table(name), "f64 stable", 1e-8);
        assert_within(&table(name), "f32 stable", 1e-3);
    }
}

#[test]
fn a_near_singular_scale() {
    // Object space: r = (0.3, 0.2, 5e7), v = (0, 0, −1e7): z = √0.87, t = 5 − √0.87·1e-7.
    assert_eq!(exact_t("near-singular-scale"), x("5 - sqrt(87)/100000000"));
    let t = table("near-singular-scale");
    assert_within(&t, "f64 stable", 1e-8);
    assert!(
        !row(&t, "f32 textbook").hit_right,
        "the textbook f32 is expected to miss"
    );
}

#[test]
fn scales_whose_squares_leave_f32() {
    // Object space: r = (0.5, 0.3, 5), v = (0, 0, ∓1e∓20): t = (5 − √0.66)·1e±20.
    assert_eq!(
        exact_t("scale-1e20"),
        x("500000000000000000000 - 10000000000000000000*sqrt(66)")
    );
    assert_eq!(
        exact_t("scale-1e-20"),
        x("1/20000000000000000000 - sqrt(66)/1000000000000000000000")
    );
    for name in ["scale-1e20", "scale-1e-20"] {
        let t = table(name);
        assert_within(&t, "f64 stable", 1e-8);
        assert_within(&t, "f32 stable", 1e-3);
    }
    assert!(
        !row(&table("scale-1e-20"), "f32 textbook").hit_right,
        "v·v underflows in f32"
    );
}

#[test]
fn a_tiny_sphere_far_from_the_origin() {
    // Object space: r = (0.3, 0.2, 1000), v = (0, 0, −1000): t = 1 − √0.87/1000.
    assert_eq!(exact_t("tiny-sphere-far"), x("1 - sqrt(87)/10000"));
    let t = table("tiny-sphere-far");
    assert_within(&t, "f64 stable", 1e-8);
    // f32 cannot place a 1e-3 sphere at 1e6 (an ulp of 1e6 is 0.06): it says so.
    assert!(!row(&t, "f32 stable").decision_certain);
}

#[test]
fn an_origin_just_outside_the_sphere() {
    assert_eq!(exact_t("origin-1e-6-outside"), x("1/1000000"));
    let t = table("origin-1e-6-outside");
    assert_within(&t, "f64 stable", 1e-8);
    // 1.000001 rounds to 1.00000095 in f32: the f32 problem itself is 5% off, and the
    // bound says so rather than hiding it.
    let f32_row = row(&t, "f32 stable");
    assert!(f32_row.t_error.unwrap() <= f32_row.t_bound.unwrap());
    assert!(f32_row.t_bound.unwrap() > 1e-2);
}

#[test]
fn a_direction_of_length_1e_25() {
    // Object space: r = (0.3, 0.2, 5), v = (0, 0, −1e-25): t = (5 − √0.87)·1e25.
    assert_eq!(
        exact_t("direction-1e-25"),
        x("50000000000000000000000000 - 1000000000000000000000000*sqrt(87)")
    );
    let t = table("direction-1e-25");
    assert_within(&t, "f64 stable", 1e-8);
    // v·v = 1e-50 underflows to 0 in f32: the textbook formula divides by zero; the stable
    // one scales the direction by a power of two first.
    assert!(row(&t, "f32 textbook").failure.is_some());
    assert!(row(&t, "f32 stable").t_within(1e-3));
}

#[test]
fn kahans_quadratic() {
    let (a, b, c) = (94906265.625f64, -2.0 * 94906267.0, 94906268.375f64);
    let (naive_disc, naive_roots) = quadratic_roots(&a, &b, &c, Formulas::Textbook).unwrap();
    assert_eq!(
        naive_disc, 0.0,
        "the textbook f64 discriminant cancels to a false double root"
    );
    assert_eq!(naive_roots.len(), 1);
    // b² − 4ac = 7.5625 exactly; the roots are 1 and 1.0000000289759583.
    let (disc, roots) = quadratic_roots(&a, &b, &c, Formulas::Stable).unwrap();
    assert_eq!(disc, 7.5625);
    assert_eq!(roots.len(), 2);
    assert!(
        (roots[0] - 1.0).abs() < 1e-15 && (roots[1] - 1.0000000289759583).abs() < 1e-15,
        "{roots:?}"
    );
    let (exact_disc, exact_roots) = quadratic_roots(
        &x("94906265.625"),
        &x("-189812534"),
        &x("94906268.375"),
        Formulas::Textbook,
    )
    .unwrap();
    assert_eq!(exact_disc, x("121/16"));
    assert_eq!(exact_roots[..], [Exact::one(), x("759250147/759250125")]);
}

#[test]
fn every_decided_bound_holds() {
    for (name, problem) in accuracy::stability_suite() {
        let t = accuracy::measure(name, &problem, Duration::from_micros(100)).unwrap();
        for r in &t.rows {
            if let (Some(e), Some(b), true) = (r.t_error, r.t_bound, r.decision_certain) {
                assert!(
                    e <= b * 1.000001 + 1e-300,
                    "{name} {}: error {e} above its bound {b}",
                    r.mode
                );
            }
        }
    }
}

/// The Situation A shape at 10^k, for k across the whole range of f64 and past it: a hit
/// at t = 3 − √0.75 − … in object space whatever k (origin (3, 0.5, 0)·10^k, direction −x).
fn scaled(k: i32) -> Problem {
    let text = format!(
        "[object]\nshape = \"sphere\"\nscale = \"10^{k}\"\n[ray]\norigin = [\"3*10^{k}\", \"10^{k}/2\", 0]\ndirection = [-1, 0, 0]\n"
    );
    Problem::from_toml(&text, "scaled").unwrap()
}

/// Situation A with its object (scale, translation) at 10^k, and the ray at 10^k too, at
/// unit size, or from Situation A's own origin: the squares of object-space values leave
/// the range of f64 around k = ±150 and of f32 around k = ±19.
fn situation_a_at(k: i32, ray: usize) -> Problem {
    let (origin, direction) = [
        (
            format!("[\"3*10^{k}\", \"4*10^{k}\", 0]"),
            format!("[\"-2*10^{k}\", \"-10^{k}\", 0]"),
        ),
        ("[3, 4, 0]".to_owned(), "[-2, -1, 0]".to_owned()),
        (
            format!("[\"3*10^{k}\", \"4*10^{k}\", 0]"),
            "[-2, -1, 0]".to_owned(),
        ),
    ][ray]
        .clone();
    let text = format!(
        "[object]\nshape = \"sphere\"\nscale = [\"3*10^{k}\", \"2*10^{k}\", \"10^{k}\"]\nrotate = [0, 0, 45]\n\
         translate = [\"-3*10^{k}\", \"10^{k}\", 0]\n[ray]\norigin = {origin}\ndirection = {direction}\n"
    );
    Problem::from_toml(&text, "scaled").unwrap()
}

#[test]
fn a_certain_decision_is_right_at_every_scale() {
    let problems = (-320..=320).step_by(10).map(|k| (k, scaled(k))).chain(
        (-320..=320)
            .step_by(10)
            .flat_map(|k| (0..3).map(move |r| (k, situation_a_at(k, r)))),
    );
    for (k, problem) in problems {
        let table = accuracy::measure("scaled", &problem, Duration::from_micros(20)).unwrap();
        for r in &table.rows {
            if r.decision_certain {
                assert!(r.hit_right, "10^{k}, {}: certain and wrong", r.mode);
            }
        }
        // Exact mode is right at every scale.
        assert!(row(&table, "exact").hit_right, "10^{k}");
    }
}

#[test]
fn f64_past_its_range_says_so() {
    for k in [-300, -200, 200, 300] {
        match solve_with::<f64>(&scaled(k), Formulas::Stable) {
            Ok(s) => {
                assert!(s.is_finite());
                let t = s.hits[s.first_hit.unwrap()].t;
                assert!(
                    (t - (3.0 - 0.75f64.sqrt())).abs() < 1e-12,
                    "10^{k}: t = {t}"
                );
            }
            Err(e) => assert_eq!(e, raysteps::solve::SolveError::OutOfRange("f64"), "10^{k}"),
        }
    }
}

// ------------------------------------------------------------------ the trade over many problems

use raysteps::accuracy::random::{Family, run};

/// 2,000 drawn problems, half teacher-like and half extreme: no certified result is wrong
/// in any mode (its decision against exact, and exact's t inside its enclosure), the
/// stable f64 formulas get hit or miss wrong only where the twin does not certify it and
/// rarely (at most 0.2 % of the problems: README's 100,000-problem run measured 0.11 %),
/// and the report holds what it says.
#[test]
fn no_certified_result_is_wrong_over_2000_random_problems() {
    let report = run(2000, 2, Family::All);
    assert_eq!(report.count, 2000);
    // The exact engine leaves out only problems past its limits (a radicand too large to
    // factor, at a near-tangent extreme): at most a tenth.
    assert!(report.skipped < 200, "{} left out", report.skipped);
    assert_eq!(report.modes.len(), 4);
    for m in &report.modes {
        assert_eq!(m.certified_wrong, 0, "{}", m.mode);
        assert!(m.certified > 0, "{}", m.mode);
        let t = m.t_error.unwrap();
        assert!(t.median <= t.p99 && t.p99 <= t.max, "{}", m.mode);
        assert!(m.time_ns.is_finite() && m.time_ns > 0.0);
        assert!(m.trace_ns.is_finite() && m.trace_ns > 0.0);
    }
    let f64_stable = &report.modes[3];
    assert_eq!(f64_stable.mode, "f64 stable");
    // Where the stable f64 formulas get hit or miss wrong, the twin did not certify it: a
    // ray lying exactly in a plane (a miss, seen edge-on) that rounding tilts into a hit.
    let solved = report.count - report.skipped;
    assert!(f64_stable.disagreements <= solved - f64_stable.certified);
    assert!(
        f64_stable.disagreements * 500 <= solved,
        "{}",
        f64_stable.disagreements
    );
    assert!(f64_stable.t_error.unwrap().median < 1e-14);
    // f32 with the textbook formulas does get hit or miss wrong on the extremes.
    assert!(report.modes[0].disagreements > 0);
    // The same seed draws the same problems: the same errors.
    let again = run(200, 2, Family::All);
    let first = run(200, 2, Family::All);
    for (a, b) in again.modes.iter().zip(&first.modes) {
        assert_eq!(a.t_error, b.t_error);
        assert_eq!(a.disagreements, b.disagreements);
    }
}

#[test]
fn the_random_run_from_the_command_line_writes_json_rows_and_a_plot() {
    let dir = tempfile::tempdir().unwrap();
    let plot = dir.path().join("cdf.svg");
    let o = crate::common::raysteps_command()
        .args([
            "accuracy", "--random", "40", "--seed", "3", "--format", "json", "--plot",
        ])
        .arg(&plot)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["count"], 40);
    assert_eq!(v["family"], "teacher");
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 4);
    for m in modes {
        for key in [
            "mode",
            "time_ns",
            "trace_ns",
            "t_error",
            "point_error",
            "normal_angle_deg",
            "disagreements",
            "certified",
            "certified_wrong",
        ] {
            assert!(m.get(key).is_some(), "{key}");
        }
    }
    let svg = std::fs::read_to_string(&plot).unwrap();
    assert!(svg.starts_with("<svg") && svg.matches("<polyline").count() == 4);
}

/// Every row of a problem's table times the correction's solve and the silent trace, and
/// the Markdown says how many times the f64 stable trace the exact trace takes: the ratio
/// of the two rows' own times.
#[test]
fn the_table_times_the_solve_and_the_silent_trace_and_gives_their_ratio() {
    let t = accuracy::measure(
        "situation-a",
        &raysteps::problem::Problem::situation_a(),
        Duration::from_micros(200),
    )
    .unwrap();
    for r in &t.rows {
        assert!(r.time_ns.is_finite() && r.time_ns > 0.0, "{}", r.mode);
        let trace = r.trace_ns.unwrap();
        assert!(trace.is_finite() && trace > 0.0, "{}", r.mode);
    }
    let ratio = row(&t, "exact").trace_ns.unwrap() / row(&t, "f64 stable").trace_ns.unwrap();
    let md = t.markdown();
    assert!(md.contains("| mode | solve | trace | conversion |"), "{md}");
    let said = md
        .split("The exact trace takes ")
        .nth(1)
        .and_then(|rest| rest.split(" times").next())
        .unwrap_or_else(|| panic!("{md}"));
    let said: f64 = said.replace(' ', "").parse().unwrap();
    assert!(
        (said - ratio).abs() <= 0.01 * ratio,
        "{said} against {ratio}"
    );
}

/// A scene file's JSON in `precision`, in English.
fn scene_json(toml: &str, precision: raysteps::document::Precision) -> serde_json::Value {
    let input = raysteps::problem::Input::from_toml(toml, "float.toml").unwrap();
    let options = raysteps::document::Options {
        lang: Some(raysteps::problem::Lang::En),
        precision,
        figure: false,
        ..raysteps::document::Options::new(raysteps::document::Format::Json)
    };
    serde_json::from_str(&raysteps::document::render_input_text(&input, &options).unwrap()).unwrap()
}

#[test]
fn in_floating_point_a_sign_within_its_own_rounding_is_not_trusted() {
    use raysteps::document::Precision::{Exact, F64};
    // A pyramid whose base is y = 0 in its object space, turned by Rz(45°), and a floor
    // turned the same way: the ray's direction (1, 1, −2) lies in both planes, exactly
    // (Rz(45°)⁻¹ sends it to (√2, 0, −2), y = 0; the floor's normal (−√2/2, √2/2, 0)
    // is orthogonal to it). f64 computes the base's det and the floor's n·v as about
    // 10⁻¹⁶, not zero: taken as parallel, as exact arithmetic finds them, not as a hit at
    // t ≈ 10¹⁶ or a u ≈ 10¹⁶.
    let pyramid = "[[objects]]\nname = \"pyramid\"\nshape = \"mesh\"\n\
        vertices = [[-1, 0, -1], [1, 0, -1], [1, 0, 1], [-1, 0, 1], [0, 1.5, 0]]\n\
        faces = [[1, 2, 3], [1, 3, 4], [1, 5, 2], [2, 5, 3], [3, 5, 4], [4, 5, 1]]\n\
        scale = [1, 2, 2]\nrotate = [0, 0, 45]\ntranslate = [1.5, -0.5, -1]\n\
        [[objects]]\nname = \"sol\"\nshape = \"plane\"\nscale = 0.75\nrotate = [0, 0, 45]\ntranslate = [0, -3, 0]\n\
        [ray]\norigin = [-2.0625, -1.1875, 2.375]\ndirection = [1, 1, -2]\n";
    for precision in [Exact, F64] {
        let v = scene_json(pyramid, precision);
        let tested = v["objects"][0]["tested"].as_array().unwrap();
        for base in &tested[..2] {
            assert!(base["u"].is_null(), "{precision:?}: {base}");
            assert!(
                base["det"]["value"].as_f64().unwrap().abs() < 1e-15,
                "{base}"
            );
        }
        assert!(
            v["objects"][1]["hits"].as_array().unwrap().is_empty(),
            "{precision:?}"
        );
    }
    let md = crate::common::lit::document(pyramid);
    assert!(!md.contains(&crate::common::lit::say("parallel_rounding")[..20]));
    let input = raysteps::problem::Input::from_toml(pyramid, "float.toml").unwrap();
    let options = raysteps::document::Options {
        lang: Some(raysteps::problem::Lang::En),
        precision: F64,
        figure: false,
        ..raysteps::document::Options::new(raysteps::document::Format::Markdown)
    };
    let md = raysteps::document::render_input_text(&input, &options).unwrap();
    let opening = |key: &str| {
        crate::common::lit::say(key)
            .split("BOUND")
            .next()
            .unwrap()
            .to_owned()
    };
    assert!(md.contains(&opening("parallel_rounding")), "{md}");
    assert!(
        md.contains(&crate::common::lit::say("mesh_row_parallel_rounding")),
        "{md}"
    );

    // An octahedron the ray leaves through an edge: exact arithmetic counts the edge for
    // both triangles that share it (t = 25/8 twice, after the entry at 169/56); f64, whose
    // u or v there is below zero by a rounding, counts it for both too.
    let octahedron = "[[objects]]\nname = \"octahedron\"\nshape = \"mesh\"\n\
        vertices = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]]\n\
        faces = [[1, 3, 5], [3, 2, 5], [2, 4, 5], [4, 1, 5], [3, 1, 6], [2, 3, 6], [4, 2, 6], [1, 4, 6]]\n\
        scale = [2, 1.5, 2]\nrotate = [0, 180, 0]\ntranslate = [2, -1, -1]\n\
        [ray]\norigin = [3.25, -4.125, 5.125]\ndirection = [-1, 1, -2]\n";
    for precision in [Exact, F64] {
        let v = scene_json(octahedron, precision);
        let t: Vec<f64> = v["objects"][0]["hits"]
            .as_array()
            .unwrap()
            .iter()
            .map(|h| h["t"]["value"].as_f64().unwrap())
            .collect();
        assert_eq!(t.len(), 3, "{precision:?}: {t:?}");
        for (got, want) in t.iter().zip([169.0 / 56.0, 3.125, 3.125]) {
            assert!((got - want).abs() < 1e-12, "{precision:?}: {t:?}");
        }
    }
}
