//! The shapes of issue 14, each against The Ray Tracer Challenge's published scenarios,
//! against its own independent f64 computation with glam on random problems, on the
//! surface exactly, and on edge cases worked by hand; each edge case's correction renders
//! and says what the numbers say.

use glam::{DMat4, DVec3};
use proptest::prelude::*;
use raysteps::document::{Format, Options, render_text};
use raysteps::exact::Exact;
use raysteps::geometry::linalg::Vec3;
use raysteps::geometry::shape::{Cube, Cylinder, Extent, Formulas, Full, Shape, revolved};
use raysteps::problem::Problem;
use raysteps::solve::{Solution, solve};

/// A problem whose `[object]` holds `object` (its shape and keys) and no transformation:
/// object space is world space, as in the book's scenarios. The ray's numbers are exact
/// strings ("0.5", "1/sqrt(3)").
fn scenario(object: &str, origin: [&str; 3], direction: [&str; 3]) -> Problem {
    let v = |a: [&str; 3]| format!("[\"{}\", \"{}\", \"{}\"]", a[0], a[1], a[2]);
    let text = format!(
        "[object]\n{object}\n\n[ray]\norigin = {}\ndirection = {}\n",
        v(origin),
        v(direction)
    );
    Problem::from_toml(&text, "scenario.toml").unwrap()
}

/// A bare shape without keys.
fn bare(shape: &str, origin: [&str; 3], direction: [&str; 3]) -> Problem {
    scenario(&format!("shape = \"{shape}\""), origin, direction)
}

fn ts(s: &Solution<Exact>) -> Vec<Exact> {
    s.hits.iter().map(|h| h.t.clone()).collect()
}

fn e(text: &str) -> Exact {
    Exact::parse(text).unwrap()
}

/// cubes.feature, "A ray intersects a cube": each face, and from inside.
#[test]
fn the_books_cube_intersections() {
    let rows = [
        (["5", "0.5", "0"], ["-1", "0", "0"], "4", "6"),
        (["-5", "0.5", "0"], ["1", "0", "0"], "4", "6"),
        (["0.5", "5", "0"], ["0", "-1", "0"], "4", "6"),
        (["0.5", "-5", "0"], ["0", "1", "0"], "4", "6"),
        (["0.5", "0", "5"], ["0", "0", "-1"], "4", "6"),
        (["0.5", "0", "-5"], ["0", "0", "1"], "4", "6"),
        (["0", "0.5", "0"], ["0", "0", "1"], "-1", "1"),
    ];
    for (origin, direction, t1, t2) in rows {
        let s = solve::<Exact>(&bare("cube", origin, direction)).unwrap();
        assert_eq!(ts(&s), [e(t1), e(t2)], "{origin:?}");
    }
}

/// cubes.feature, "A ray misses a cube".
#[test]
fn the_books_cube_misses() {
    let rows = [
        (["-2", "0", "0"], ["0.2673", "0.5345", "0.8018"]),
        (["0", "-2", "0"], ["0.8018", "0.2673", "0.5345"]),
        (["0", "0", "-2"], ["0.5345", "0.8018", "0.2673"]),
        (["2", "0", "2"], ["0", "0", "-1"]),
        (["0", "2", "2"], ["0", "-1", "0"]),
        (["2", "2", "0"], ["-1", "0", "0"]),
    ];
    for (origin, direction) in rows {
        let s = solve::<Exact>(&bare("cube", origin, direction)).unwrap();
        assert!(s.hits.is_empty(), "{origin:?} {direction:?}");
    }
}

/// cubes.feature, "The normal on the surface of a cube" (corners: x first).
#[test]
fn the_books_cube_normals() {
    let rows = [
        (["1", "0.5", "-0.8"], [1, 0, 0]),
        (["-1", "-0.2", "0.9"], [-1, 0, 0]),
        (["-0.4", "1", "-0.1"], [0, 1, 0]),
        (["0.3", "-1", "-0.7"], [0, -1, 0]),
        (["-0.6", "0.3", "1"], [0, 0, 1]),
        (["0.4", "0.4", "-1"], [0, 0, -1]),
        (["1", "1", "1"], [1, 0, 0]),
        (["-1", "-1", "-1"], [-1, 0, 0]),
    ];
    for (point, normal) in rows {
        let p = Vec3::new(e(point[0]), e(point[1]), e(point[2]));
        let n = Shape::<Exact>::normal_at(&Cube, &p, None, Formulas::Textbook).unwrap();
        assert_eq!(n.to_array(), normal.map(Exact::from), "{point:?}");
    }
}

/// The correction of a problem, in Markdown, French.
fn correction(problem: &Problem) -> String {
    let options = Options {
        figure: false,
        ..Options::new(Format::Markdown)
    };
    render_text(problem, &options).unwrap()
}

fn says(text: &str, key: &str) -> bool {
    let t = raysteps::document::strings(raysteps::problem::Lang::Fr, None).unwrap();
    text.contains(&t[key].replace("BOOK", &t["book_md"]))
}

/// Edge cases worked by hand, each with its sentence.
#[test]
fn cube_edge_cases() {
    // Along the diagonal through two corners: x = y = z = −2 + t, in the cube for
    // 1 ≤ t ≤ 3; both corners are on the −x and +x faces (x first).
    let s = solve::<Exact>(&bare("cube", ["-2", "-2", "-2"], ["1", "1", "1"])).unwrap();
    assert_eq!(ts(&s), [e("1"), e("3")]);
    assert_eq!(s.hits[0].face_name, Some("-x"));
    assert_eq!(s.hits[1].face_name, Some("+x"));
    assert!(says(
        &correction(&bare("cube", ["-2", "-2", "-2"], ["1", "1", "1"])),
        "cube_through"
    ));
    // Touching the edge x = y = 1 only: x = 2 − t ≤ 1 needs t ≥ 1, y = t ≤ 1 needs t ≤ 1.
    let grazing = bare("cube", ["2", "0", "0"], ["-1", "1", "0"]);
    let s = solve::<Exact>(&grazing).unwrap();
    assert_eq!(ts(&s), [e("1")]);
    assert_eq!(s.hits[0].face_name, Some("+x"));
    assert!(says(&correction(&grazing), "cube_touch"));
    // Along the face x = 1 (parallel to x, o_x = 1 on the slab's edge): in for 1 ≤ t ≤ 3.
    let along = bare("cube", ["1", "-2", "0"], ["0", "1", "0"]);
    let s = solve::<Exact>(&along).unwrap();
    assert_eq!(ts(&s), [e("1"), e("3")]);
    assert!(says(&correction(&along), "cube_parallel_inside"));
    // From inside: t = −1 behind, the hit t = 1 on the +z face, from within.
    let inside = bare("cube", ["0", "0", "0"], ["0", "0", "1"]);
    let s = solve::<Exact>(&inside).unwrap();
    assert_eq!(ts(&s), [e("-1"), e("1")]);
    assert_eq!(s.first_hit, Some(1));
    assert_eq!(s.hits[1].face_name, Some("+z"));
    assert!(says(&correction(&inside), "back_face_cube"));
    // Parallel to x outside its slab: o_x = 2.
    let outside = bare("cube", ["2", "0", "0"], ["0", "1", "0"]);
    let s = solve::<Exact>(&outside).unwrap();
    assert!(s.hits.is_empty());
    let text = correction(&outside);
    assert!(says(&text, "cube_parallel_outside") && says(&text, "cube_outside"));
    // Leaving the x slab before entering the y slab: x = −2 + t in [−1, 1] for 1..3,
    // y = −5 + t in [−1, 1] for 4..6.
    let miss = bare("cube", ["-2", "-5", "0"], ["1", "1", "0"]);
    assert!(solve::<Exact>(&miss).unwrap().hits.is_empty());
    assert!(says(&correction(&miss), "cube_miss"));
}

/// glam's slab method, written here: (t_min, t_max), or `None` when an axis the ray is
/// parallel to has its origin outside the slab by more than rounding.
fn glam_slabs(o: DVec3, d: DVec3) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    for a in 0..3 {
        if d[a].abs() < 1e-12 {
            if o[a].abs() > 1.0 + 1e-9 {
                return None;
            }
            continue;
        }
        let (t1, t2) = ((-1.0 - o[a]) / d[a], (1.0 - o[a]) / d[a]);
        lo = lo.max(t1.min(t2));
        hi = hi.min(t1.max(t2));
    }
    Some((lo, hi))
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0)
}

/// A random placement and ray: scale, rotations in steps of 15° (their count), translation,
/// origin, direction.
type Placed = ([i64; 3], [i64; 3], [i64; 3], [i64; 3], [i64; 3]);

prop_compose! {
    fn placed()(
        scale in prop::array::uniform3(1i64..4),
        turns in prop::array::uniform3(-6i64..6),
        translate in prop::array::uniform3(-3i64..4),
        origin in prop::array::uniform3(-8i64..9),
        direction in prop::array::uniform3(-3i64..4),
    ) -> Placed {
        (scale, turns, translate, origin, direction)
    }
}

/// A problem whose `[object]` holds `object` (its shape and keys), placed and aimed as `p`.
fn placed_problem(object: &str, p: &Placed) -> Problem {
    let (s, k, t, o, d) = p;
    let text = format!(
        "[object]\n{object}\nscale = {s:?}\nrotate = [{}, {}, {}]\ntranslate = {t:?}\n\n[ray]\norigin = {o:?}\ndirection = {d:?}\n",
        15 * k[0],
        15 * k[1],
        15 * k[2]
    );
    Problem::from_toml(&text, "random.toml").unwrap()
}

/// glam's M(world→object) of `p`, and the ray carried into object space with it.
fn object_ray(p: &Placed) -> (DMat4, DVec3, DVec3) {
    let inv = glam_matrix(p).inverse();
    let f = |a: &[i64; 3]| DVec3::new(a[0] as f64, a[1] as f64, a[2] as f64);
    let (o, d) = (
        inv.transform_point3(f(&p.3)),
        inv.transform_vector3(f(&p.4)),
    );
    (inv, o, d)
}

fn glam_matrix(p: &Placed) -> DMat4 {
    let (s, k, t, _, _) = p;
    let f = |a: &[i64; 3]| DVec3::new(a[0] as f64, a[1] as f64, a[2] as f64);
    let rad = |k: i64| (15.0 * k as f64).to_radians();
    DMat4::from_translation(f(t))
        * DMat4::from_rotation_z(rad(k[2]))
        * DMat4::from_rotation_y(rad(k[1]))
        * DMat4::from_rotation_x(rad(k[0]))
        * DMat4::from_scale(f(s))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    /// The exact cube against glam: t, the world point and normal; and every exact hit
    /// point on the cube's surface exactly (its largest |coordinate| is 1).
    #[test]
    fn the_cube_against_glam(p in placed()) {
        prop_assume!(p.4 != [0, 0, 0]);
        let problem = placed_problem("shape = \"cube\"", &p);
        let (inv, o, d) = object_ray(&p);
        let f = |a: &[i64; 3]| DVec3::new(a[0] as f64, a[1] as f64, a[2] as f64);
        let (r0, v) = (f(&p.3), f(&p.4));
        let exact = solve::<Exact>(&problem).unwrap();
        for h in &exact.hits {
            let [x, y, z] = h.point_object.to_array().map(|c| c.abs());
            let largest = [x.clone(), y.clone(), z.clone()]
                .into_iter()
                .reduce(|a, b| if (a.clone() - b.clone()).to_f64() >= 0.0 { a } else { b })
                .unwrap();
            prop_assert_eq!(largest, Exact::from(1));
        }
        // Decide only where glam's own decision is clear of rounding.
        match glam_slabs(o, d) {
            None => prop_assert!(exact.hits.is_empty()),
            Some((lo, hi)) if hi - lo < -1e-6 => prop_assert!(exact.hits.is_empty()),
            Some((lo, hi)) if hi - lo > 1e-6 => {
                prop_assert_eq!(exact.hits.len(), 2);
                prop_assert!(close(lo, exact.hits[0].t.to_f64()));
                prop_assert!(close(hi, exact.hits[1].t.to_f64()));
                if let Some(i) = exact.first_hit {
                    let t = exact.hits[i].t.to_f64();
                    let point = o + d * t;
                    let a = (0..3)
                        .max_by(|&i, &j| point[i].abs().total_cmp(&point[j].abs()))
                        .unwrap();
                    let mut n = DVec3::ZERO;
                    n[a] = point[a].signum();
                    let world = inv.transpose().transform_vector3(n).normalize();
                    let got = exact.hits[i].normal_world.to_array().map(|c| c.to_f64());
                    let pw = r0 + v * t;
                    let gp = exact.hits[i].point_world.to_array().map(|c| c.to_f64());
                    // At an edge glam's rounding may pick the other face: compare the
                    // normal only where the largest |coordinate| is clear.
                    let mut sizes = [point.x.abs(), point.y.abs(), point.z.abs()];
                    sizes.sort_by(f64::total_cmp);
                    let face_clear = sizes[2] - sizes[1] > 1e-6;
                    for k in 0..3 {
                        prop_assert!(!face_clear || close(world[k], got[k]), "{} {:?}", world, got);
                        prop_assert!(close(pw[k], gp[k]));
                    }
                }
            }
            Some(_) => {}
        }
    }
}

/// A cylinder with the `[object]` lines `extra` and no transformation.
fn cylinder(extra: &str, origin: [&str; 3], direction: [&str; 3]) -> Problem {
    scenario(
        &format!(
            "shape = \"cylinder\"
{extra}"
        ),
        origin,
        direction,
    )
}

/// cylinders.feature: misses, strikes (the book normalises the direction: so do these
/// files, exactly), the normals, a constrained cylinder, a closed one's caps and their
/// normals.
#[test]
fn the_books_cylinder_scenarios() {
    let misses = [
        (["1", "0", "0"], ["0", "1", "0"]),
        (["0", "0", "0"], ["0", "1", "0"]),
        (["0", "0", "-5"], ["1", "1", "1"]),
    ];
    for (o, d) in misses {
        assert!(
            solve::<Exact>(&cylinder("", o, d)).unwrap().hits.is_empty(),
            "{o:?}"
        );
    }
    // A tangent is one hit (the book lists t = 5 twice).
    let s = solve::<Exact>(&cylinder("", ["1", "0", "-5"], ["0", "0", "1"])).unwrap();
    assert_eq!(ts(&s), [e("5")]);
    let s = solve::<Exact>(&cylinder("", ["0", "0", "-5"], ["0", "0", "1"])).unwrap();
    assert_eq!(ts(&s), [e("4"), e("6")]);
    let n = "sqrt(2.01)";
    let (dx, dy) = (format!("0.1/{n}"), format!("1/{n}"));
    let s = solve::<Exact>(&cylinder("", ["0.5", "0", "-5"], [&dx, &dy, &dy])).unwrap();
    let got: Vec<f64> = ts(&s).iter().map(Exact::to_f64).collect();
    assert!(
        (got[0] - 6.80798).abs() < 1e-5 && (got[1] - 7.08872).abs() < 1e-5,
        "{got:?}"
    );

    let normals = [
        (["1", "0", "0"], [1, 0, 0]),
        (["0", "5", "-1"], [0, 0, -1]),
        (["0", "-2", "1"], [0, 0, 1]),
        (["-1", "1", "0"], [-1, 0, 0]),
    ];
    let shape = Cylinder {
        extent: Extent {
            minimum: None,
            maximum: None,
            closed: false,
        },
    };
    for (p, n) in normals {
        let p = Vec3::new(e(p[0]), e(p[1]), e(p[2]));
        let got = Shape::<Exact>::normal_at(&shape, &p, None, Formulas::Textbook).unwrap();
        assert_eq!(got.to_array(), n.map(Exact::from));
    }

    let constrained = [
        (["0", "1.5", "0"], ["0.1", "1", "0"], 0),
        (["0", "3", "-5"], ["0", "0", "1"], 0),
        (["0", "0", "-5"], ["0", "0", "1"], 0),
        (["0", "2", "-5"], ["0", "0", "1"], 0),
        (["0", "1", "-5"], ["0", "0", "1"], 0),
        (["0", "1.5", "-2"], ["0", "0", "1"], 2),
    ];
    for (o, d, count) in constrained {
        let s = solve::<Exact>(&cylinder("minimum = 1\nmaximum = 2", o, d)).unwrap();
        assert_eq!(s.hits.len(), count, "{o:?} {d:?}");
    }
    let caps = [
        (["0", "3", "0"], ["0", "-1", "0"]),
        (["0", "3", "-2"], ["0", "-1", "2"]),
        (["0", "4", "-2"], ["0", "-1", "1"]),
        (["0", "0", "-2"], ["0", "1", "2"]),
        (["0", "-1", "-2"], ["0", "1", "1"]),
    ];
    for (o, d) in caps {
        let s = solve::<Exact>(&cylinder("minimum = 1\nmaximum = 2\nclosed = true", o, d)).unwrap();
        assert_eq!(s.hits.len(), 2, "{o:?} {d:?}");
    }
    let closed = Cylinder {
        extent: Extent {
            minimum: Some(e("1")),
            maximum: Some(e("2")),
            closed: true,
        },
    };
    let cap_normals = [
        (["0", "1", "0"], [0, -1, 0]),
        (["0.5", "1", "0"], [0, -1, 0]),
        (["0", "1", "0.5"], [0, -1, 0]),
        (["0", "2", "0"], [0, 1, 0]),
        (["0.5", "2", "0"], [0, 1, 0]),
        (["0", "2", "0.5"], [0, 1, 0]),
    ];
    for (p, n) in cap_normals {
        let p = Vec3::new(e(p[0]), e(p[1]), e(p[2]));
        let got = Shape::<Exact>::normal_at(&closed, &p, None, Formulas::Textbook).unwrap();
        assert_eq!(got.to_array(), n.map(Exact::from));
    }
}

/// Edge cases worked by hand.
#[test]
fn cylinder_edge_cases() {
    let closed = "minimum = 1\nmaximum = 2\nclosed = true";
    // Parallel to the axis inside: A = 0, the caps only, at y = 1 (t = 1) and y = 2 (t = 2).
    let p = cylinder(closed, ["0.5", "0", "0"], ["0", "1", "0"]);
    let s = solve::<Exact>(&p).unwrap();
    assert_eq!(ts(&s), [e("1"), e("2")]);
    assert_eq!(s.hits[0].face_name, Some("minimum"));
    let text = correction(&p);
    assert!(says(&text, "side_parallel_cylinder") && says(&text, "kept_hits"));
    // Grazing the side: x = 1 all along, Δ = 0, one double root t = 5 at y = 1.5.
    let p = cylinder(closed, ["1", "1.5", "-5"], ["0", "0", "1"]);
    let s = solve::<Exact>(&p).unwrap();
    assert_eq!(ts(&s), [e("5")]);
    assert_eq!(s.hits[0].face_name, Some("side"));
    assert!(says(&correction(&p), "side_zero"));
    // The top cap's rim exactly: from (0, 3, −2) along (0, −1, 1), y = 2 at t = 1 where
    // z = −1, x² + z² = 1: on the disk (the rim counts); the side root there has y = 2,
    // not strictly inside: the rim is the cap's. Then y = 1 at t = 2, z = 0: the bottom.
    let p = cylinder(closed, ["0", "3", "-2"], ["0", "-1", "1"]);
    let s = solve::<Exact>(&p).unwrap();
    assert_eq!(ts(&s), [e("1"), e("2")]);
    assert_eq!(s.hits[0].face_name, Some("maximum"));
    assert_eq!(
        s.hits[0].normal_object.to_array(),
        [0, 1, 0].map(Exact::from)
    );
    // The side's roots: A = 1, B = −4, C = 3, t = 1 (y = 2, the top: not inside) and t = 3
    // (y = 0, below).
    let text = correction(&p);
    assert!(says(&text, "side_root_above") && says(&text, "side_root_below"));
    assert!(!says(&text, "side_root_between"));
    assert!(text.contains("le point est sur le disque, c'est une intersection"));
    // Bounds that leave nothing are refused.
    let bad = "[object]\nshape = \"cylinder\"\nminimum = 2\nmaximum = 1\n[ray]\norigin = [0, 0, 0]\ndirection = [1, 0, 0]\n";
    let err = Problem::from_toml(bad, "bad.toml").unwrap_err().to_string();
    assert!(
        err.starts_with("bad.toml:4:11: the cylinder's maximum must be greater"),
        "{err}"
    );
}

/// glam's cylinder, written here: the side roots kept strictly between the bounds and
/// the caps' t kept on the disk; every kept t, ascending.
fn glam_cylinder(o: DVec3, d: DVec3, lo: f64, hi: f64) -> Vec<f64> {
    let mut out = Vec::new();
    let a = d.x * d.x + d.z * d.z;
    if a.abs() > 1e-12 {
        let b = 2.0 * (o.x * d.x + o.z * d.z);
        let c = o.x * o.x + o.z * o.z - 1.0;
        let disc = b * b - 4.0 * a * c;
        if disc >= 0.0 {
            for t in [
                (-b - disc.sqrt()) / (2.0 * a),
                (-b + disc.sqrt()) / (2.0 * a),
            ] {
                let y = o.y + d.y * t;
                if lo < y && y < hi {
                    out.push(t);
                }
            }
        }
    }
    if d.y.abs() > 1e-12 {
        for cap in [lo, hi] {
            let t = (cap - o.y) / d.y;
            let (x, z) = (o.x + d.x * t, o.z + d.z * t);
            if x * x + z * z <= 1.0 {
                out.push(t);
            }
        }
    }
    out.sort_by(f64::total_cmp);
    out
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    /// The exact closed cylinder −1 < y < 2 against glam, where glam's decisions are clear
    /// of rounding: the same hits, and every side hit exactly on x² + z² = 1.
    #[test]
    fn the_cylinder_against_glam(p in placed()) {
        prop_assume!(p.4 != [0, 0, 0]);
        let closed = "shape = \"cylinder\"
minimum = -1
maximum = 2
closed = true";
        let problem = placed_problem(closed, &p);
        let (_, o, d) = object_ray(&p);
        let exact = solve::<Exact>(&problem).unwrap();
        for h in &exact.hits {
            if h.face == revolved::SIDE {
                let q = &h.point_object;
                prop_assert_eq!(q.x.clone() * q.x.clone() + q.z.clone() * q.z.clone(), Exact::from(1));
            }
        }
        let glam = glam_cylinder(o, d, -1.0, 2.0);
        // Skip rays whose decisions sit within rounding of a boundary.
        let near = |x: f64| x.abs() < 1e-6;
        let a = d.x * d.x + d.z * d.z;
        let b = 2.0 * (o.x * d.x + o.z * d.z);
        let c = o.x * o.x + o.z * o.z - 1.0;
        let disc = b * b - 4.0 * a * c;
        let mut clear = !near(a) && !near(disc) && !near(d.y);
        if a.abs() > 1e-12 && disc > 0.0 {
            for t in [(-b - disc.sqrt()) / (2.0 * a), (-b + disc.sqrt()) / (2.0 * a)] {
                let y = o.y + d.y * t;
                clear &= !near(y + 1.0) && !near(y - 2.0);
            }
        }
        if d.y.abs() > 1e-12 {
            for cap in [-1.0, 2.0] {
                let t = (cap - o.y) / d.y;
                let (x, z) = (o.x + d.x * t, o.z + d.z * t);
                clear &= !near(x * x + z * z - 1.0);
            }
        }
        if clear {
            let got: Vec<f64> = exact.hits.iter().map(|h| h.t.to_f64()).collect();
            prop_assert_eq!(got.len(), glam.len(), "{:?} vs {:?}", got, glam);
            for (x, y) in got.iter().zip(&glam) {
                prop_assert!(close(*x, *y), "{:?} vs {:?}", got, glam);
            }
        }
    }
}

/// A cone with the `[object]` lines `extra` and no transformation.
fn cone(extra: &str, origin: [&str; 3], direction: [&str; 3]) -> Problem {
    scenario(
        &format!(
            "shape = \"cone\"
{extra}"
        ),
        origin,
        direction,
    )
}

/// cones.feature: intersections (directions normalised exactly, as the book does), the
/// ray parallel to a nappe (t = √2/2: the book's 0.35355 is its −C/(2B) misprint, whose
/// point is off the cone), the caps, and the normals (normalised here; none at the apex).
#[test]
fn the_books_cone_scenarios() {
    // Along z through the apex: the double root t = 5 is the apex (the book's local
    // intersection, which needs no normal); a correction refuses it, saying why.
    let apex = raysteps::geometry::shape::Cone {
        extent: Extent {
            minimum: None,
            maximum: None,
            closed: false,
        },
    };
    let ray = raysteps::geometry::shape::Ray {
        origin: Vec3::new(e("0"), e("0"), e("-5")),
        direction: Vec3::new(e("0"), e("0"), e("1")),
    };
    let mut hits = raysteps::geometry::shape::Hits::new();
    Shape::<Exact>::intersect::<Full>(&apex, &ray, Formulas::Textbook, &mut hits).unwrap();
    let found: Vec<Exact> = hits.into_iter().map(|h| h.t).collect();
    assert_eq!(found, [e("5")]);
    // The hit at the apex is kept, with no normal there.
    let s = solve::<Exact>(&cone("", ["0", "0", "-5"], ["0", "0", "1"])).unwrap();
    assert_eq!(ts(&s), [e("5")]);
    assert!(!s.hits[0].has_normal());
    let d = "1/sqrt(3)";
    let s = solve::<Exact>(&cone("", ["0", "0", "-5"], [d, d, d])).unwrap();
    let got: Vec<f64> = ts(&s).iter().map(Exact::to_f64).collect();
    assert_eq!(got.len(), 1);
    assert!((got[0] - 8.66025).abs() < 1e-5, "{got:?}");
    let s = solve::<Exact>(&cone("", ["1", "1", "-5"], ["-1/3", "-2/3", "2/3"])).unwrap();
    let got: Vec<f64> = ts(&s).iter().map(Exact::to_f64).collect();
    assert!(
        (got[0] - 4.55006).abs() < 1e-5 && (got[1] - 49.44994).abs() < 1e-5,
        "{got:?}"
    );
    // Parallel to a nappe: A = 0, t = −C/B = 1/√2.
    let h = "1/sqrt(2)";
    let p = cone("", ["0", "0", "-1"], ["0", h, h]);
    let s = solve::<Exact>(&p).unwrap();
    assert_eq!(ts(&s), [e("sqrt(2)/2")]);
    let q = &s.hits[0].point_object;
    assert_eq!(
        q.x.clone() * q.x.clone() + q.z.clone() * q.z.clone(),
        q.y.clone() * q.y.clone()
    );
    assert!(says(&correction(&p), "side_single_root_cone"));
    let closed = "minimum = -0.5\nmaximum = 0.5\nclosed = true";
    for (o, d, count) in [
        (["0", "0", "-5"], ["0", "1", "0"], 0),
        (["0", "0", "-0.25"], ["0", "1", "1"], 2),
        (["0", "0", "-0.25"], ["0", "1", "0"], 4),
    ] {
        let s = solve::<Exact>(&cone(closed, o, d)).unwrap();
        assert_eq!(s.hits.len(), count, "{o:?} {d:?}");
    }
    let shape = raysteps::geometry::shape::Cone {
        extent: Extent {
            minimum: None,
            maximum: None,
            closed: false,
        },
    };
    let normal = |p: [&str; 3]| {
        let p = Vec3::new(e(p[0]), e(p[1]), e(p[2]));
        Shape::<Exact>::normal_at(&shape, &p, None, Formulas::Textbook)
    };
    // (1, −√2, 1)/2 and (−1, 1, 0)/√2.
    assert_eq!(
        normal(["1", "1", "1"]).unwrap().to_array(),
        [e("1/2"), e("-sqrt(2)/2"), e("1/2")]
    );
    assert_eq!(
        normal(["-1", "-1", "0"]).unwrap().to_array(),
        [e("-sqrt(2)/2"), e("sqrt(2)/2"), e("0")]
    );
    // The book's third normal scenario: at the apex, vector(0, 0, 0), which is no normal.
    assert!(normal(["0", "0", "0"]).unwrap().is_zero());
}

#[test]
fn cone_edge_cases() {
    // Through the apex along the axis of x: o = (−2, 0, 0), v = (1, 0, 0): A = 1, B = −4,
    // C = 4, Δ = 0: the double root t = 2 is the apex, where there is no normal.
    let p = cone("", ["-2", "0", "0"], ["1", "0", "0"]);
    let s = solve::<Exact>(&p).unwrap();
    assert_eq!(ts(&s), [e("2")]);
    assert!(!s.hits[0].has_normal());
    assert!(says(&correction(&p), "side_zero_apex"));
    assert!(says(&correction(&p), "no_normal_apex"));
    // Along a line of the cone: o = (−1, −1, 0), v = (1, 1, 0): A = B = C = 0, no side hit.
    let p = cone("", ["-1", "-1", "0"], ["1", "1", "0"]);
    assert!(solve::<Exact>(&p).unwrap().hits.is_empty());
    assert!(says(&correction(&p), "side_in_surface_cone"));
    // Parallel to a nappe through the apex: o = (0, 0, 0) + (0, −1, −1)… A = 0, B = 0,
    // C ≠ 0: o = (0, 1, 0), v = (1, 1, 0): A = 0, B = 2(0 − 1) = −2: one root t = −C/B
    // with C = −1: t = −1/2, behind.
    let p = cone("", ["0", "1", "0"], ["1", "1", "0"]);
    let s = solve::<Exact>(&p).unwrap();
    assert_eq!(ts(&s), [e("-1/2")]);
    assert_eq!(s.first_hit, None);
}

/// glam's cone: side roots kept strictly between the bounds, caps on the disks of radius
/// |y|; every kept t, ascending.
fn glam_cone(o: DVec3, d: DVec3, lo: f64, hi: f64) -> (Vec<f64>, bool) {
    let mut out = Vec::new();
    let near = |x: f64| x.abs() < 1e-6;
    let a = d.x * d.x - d.y * d.y + d.z * d.z;
    let b = 2.0 * (o.x * d.x - o.y * d.y + o.z * d.z);
    let c = o.x * o.x - o.y * o.y + o.z * o.z;
    let mut clear = !near(a) && !near(d.y);
    let mut roots = Vec::new();
    if a.abs() > 1e-12 {
        let disc = b * b - 4.0 * a * c;
        clear &= !near(disc);
        if disc >= 0.0 {
            roots = vec![
                (-b - disc.sqrt()) / (2.0 * a),
                (-b + disc.sqrt()) / (2.0 * a),
            ];
        }
    }
    for t in roots {
        let y = o.y + d.y * t;
        clear &= !near(y - lo) && !near(y - hi) && !near(y);
        if lo < y && y < hi {
            out.push(t);
        }
    }
    if d.y.abs() > 1e-12 {
        for cap in [lo, hi] {
            let t = (cap - o.y) / d.y;
            let (x, z) = (o.x + d.x * t, o.z + d.z * t);
            clear &= !near(x * x + z * z - cap * cap);
            if x * x + z * z <= cap * cap {
                out.push(t);
            }
        }
    }
    out.sort_by(f64::total_cmp);
    (out, clear)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    /// The exact closed cone −1 < y < 2 against glam where glam's decisions are clear of
    /// rounding; every exact side hit exactly on x² + z² = y².
    #[test]
    fn the_cone_against_glam(p in placed()) {
        prop_assume!(p.4 != [0, 0, 0]);
        let closed = "shape = \"cone\"
minimum = -1
maximum = 2
closed = true";
        let problem = placed_problem(closed, &p);
        let (_, o, d) = object_ray(&p);
        // A first hit at the apex has no normal and is refused.
        let Ok(exact) = solve::<Exact>(&problem) else { return Ok(()) };
        for h in &exact.hits {
            if h.face == revolved::SIDE {
                let q = &h.point_object;
                prop_assert_eq!(
                    q.x.clone() * q.x.clone() + q.z.clone() * q.z.clone(),
                    q.y.clone() * q.y.clone()
                );
            }
        }
        let (glam, clear) = glam_cone(o, d, -1.0, 2.0);
        if clear {
            let got: Vec<f64> = exact.hits.iter().map(|h| h.t.to_f64()).collect();
            prop_assert_eq!(got.len(), glam.len(), "{:?} vs {:?}", got, glam);
            for (x, y) in got.iter().zip(&glam) {
                prop_assert!(close(*x, *y), "{:?} vs {:?}", got, glam);
            }
        }
    }
}

/// The book's triangle (0, 1, 0), (−1, 0, 0), (1, 0, 0) with a ray of object space.
fn triangle(origin: [&str; 3], direction: [&str; 3]) -> Problem {
    scenario(TRIANGLE, origin, direction)
}

const TRIANGLE: &str = "shape = \"triangle\"\nvertices = [[0, 1, 0], [-1, 0, 0], [1, 0, 0]]";

/// triangles.feature: the normal, a parallel ray, a miss past each edge, a strike; and an
/// edge and a vertex, which count as hits, by hand.
#[test]
fn the_books_triangle_scenarios() {
    let s = solve::<Exact>(&triangle(["0", "0.5", "-2"], ["0", "0", "1"])).unwrap();
    assert_eq!(ts(&s), [e("2")]);
    assert_eq!(
        s.hits[0].normal_object.to_array(),
        [0, 0, -1].map(Exact::from)
    );
    for (o, d) in [
        (["0", "-1", "-2"], ["0", "1", "0"]),
        (["1", "1", "-2"], ["0", "0", "1"]),
        (["-1", "1", "-2"], ["0", "0", "1"]),
        (["0", "-1", "-2"], ["0", "0", "1"]),
    ] {
        assert!(
            solve::<Exact>(&triangle(o, d)).unwrap().hits.is_empty(),
            "{o:?}"
        );
    }
    let parallel = triangle(["0", "-1", "-2"], ["0", "1", "0"]);
    assert!(says(&correction(&parallel), "triangle_parallel"));
    // On the edge p1–p3 (x + y = 1): u = 0, v = 1/2… an edge counts.
    let edge = triangle(["0.5", "0.5", "-2"], ["0", "0", "1"]);
    let s = solve::<Exact>(&edge).unwrap();
    assert_eq!(ts(&s), [e("2")]);
    assert!(says(&correction(&edge), "triangle_inside"));
    // On the vertex p1.
    let s = solve::<Exact>(&triangle(["0", "1", "-2"], ["0", "0", "1"])).unwrap();
    assert_eq!(ts(&s), [e("2")]);
    // Past the p2–p3 edge (y < 0): p = (1, 1, 0), det = −2, s = (0, −2, −2), u = 1 (on
    // the edge of the range), q = (−2, 2, −2), v = 1: u + v = 2 > 1, a miss by v.
    let text = correction(&triangle(["0", "-1", "-2"], ["0", "0", "1"]));
    assert!(says(&text, "triangle_v_outside") && !says(&text, "triangle_u_outside"));
    // Vertices on one line are refused where the file gives them.
    let bad = "[object]\nshape = \"triangle\"\nvertices = [[0, 0, 0], [1, 1, 1], [2, 2, 2]]\n[ray]\norigin = [0, 0, -1]\ndirection = [0, 0, 1]\n";
    let err = Problem::from_toml(bad, "bad.toml").unwrap_err().to_string();
    assert!(
        err.starts_with("bad.toml:3:12: the triangle's three vertices are on one line"),
        "{err}"
    );
    let missing =
        "[object]\nshape = \"triangle\"\n[ray]\norigin = [0, 0, -1]\ndirection = [0, 0, 1]\n";
    let err = Problem::from_toml(missing, "bad.toml")
        .unwrap_err()
        .to_string();
    assert!(
        err.starts_with("bad.toml:2:9: a triangle needs `vertices"),
        "{err}"
    );
}

/// glam's Möller–Trumbore on the book's triangle: t, and whether every decision is clear
/// of rounding.
fn glam_triangle(o: DVec3, d: DVec3) -> (Option<f64>, bool) {
    let (p1, p2, p3) = (
        DVec3::new(0.0, 1.0, 0.0),
        DVec3::new(-1.0, 0.0, 0.0),
        DVec3::new(1.0, 0.0, 0.0),
    );
    let (e1, e2) = (p2 - p1, p3 - p1);
    let p = d.cross(e2);
    let det = e1.dot(p);
    let near = |x: f64| x.abs() < 1e-6;
    if near(det) {
        return (None, false);
    }
    let s = o - p1;
    let u = s.dot(p) / det;
    let q = s.cross(e1);
    let v = d.dot(q) / det;
    let clear = !near(u) && !near(1.0 - u) && !near(v) && !near(1.0 - u - v);
    let inside = (0.0..=1.0).contains(&u) && v >= 0.0 && u + v <= 1.0;
    (inside.then(|| e2.dot(q) / det), clear)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    /// The exact triangle against glam where glam's decisions are clear of rounding; every
    /// exact hit exactly in the triangle's plane z = 0.
    #[test]
    fn the_triangle_against_glam(p in placed()) {
        prop_assume!(p.4 != [0, 0, 0]);
        let problem = placed_problem(TRIANGLE, &p);
        let (_, o, d) = object_ray(&p);
        // A ray lying in the triangle's plane is refused, as for a plane.
        let Ok(exact) = solve::<Exact>(&problem) else { return Ok(()) };
        for h in &exact.hits {
            prop_assert_eq!(h.point_object.z.clone(), Exact::from(0));
        }
        let (glam, clear) = glam_triangle(o, d);
        if clear {
            prop_assert_eq!(exact.hits.len(), usize::from(glam.is_some()));
            if let Some(t) = glam {
                prop_assert!(close(t, exact.hits[0].t.to_f64()));
            }
        }
    }
}

/// In f64 the interval twin flags the decisions that rest on an edge: a ray grazing a
/// cube's edge, through a triangle's edge, onto a cap's rim; off the edge, no flag.
#[test]
fn float_modes_flag_the_edges() {
    let flagged = |p: &Problem| {
        let options = Options {
            figure: false,
            precision: raysteps::document::Precision::F64,
            ..Options::new(Format::Markdown)
        };
        let text = render_text(p, &options).unwrap();
        let t = raysteps::document::strings(raysteps::problem::Lang::Fr, None).unwrap();
        let warning = t["uncertain_decision"]
            .split("PRECISION")
            .next()
            .unwrap()
            .to_owned();
        text.contains(&warning)
    };
    assert!(flagged(&bare("cube", ["2", "0", "0"], ["-1", "1", "0"])));
    assert!(!flagged(&bare("cube", ["5", "0.5", "0"], ["-1", "0", "0"])));
    assert!(flagged(&triangle(["0.5", "0.5", "-2"], ["0", "0", "1"])));
    assert!(!flagged(&triangle(["0", "0.5", "-2"], ["0", "0", "1"])));
    let closed = "minimum = 1\nmaximum = 2\nclosed = true";
    assert!(flagged(&cylinder(
        closed,
        ["0", "3", "-2"],
        ["0", "-1", "1"]
    )));
    assert!(!flagged(&cylinder(
        closed,
        ["0", "3", "0"],
        ["0", "-1", "0"]
    )));
}

/// The JSON of the new shapes: a cube's slabs (null for a parallel axis) and faces, a
/// cylinder's quadratic null when A = 0, a triangle's barycentric (u, v).
#[test]
fn the_json_of_the_shapes() {
    let json = |p: &Problem| -> serde_json::Value {
        let options = Options::new(Format::Json);
        serde_json::from_str(&render_text(p, &options).unwrap()).unwrap()
    };
    let along = json(&bare("cube", ["1", "-2", "0"], ["0", "1", "0"]));
    assert!(along["slabs"]["x"].is_null() && along["slabs"]["z"].is_null());
    assert_eq!(along["slabs"]["y"][0]["exact"], "1");
    assert_eq!(along["slabs"]["y"][1]["exact"], "3");
    assert_eq!(along["hits"][0]["face"], "+x");
    let parallel = json(&cylinder(
        "minimum = 1\nmaximum = 2\nclosed = true",
        ["0", "3", "0"],
        ["0", "-1", "0"],
    ));
    assert!(parallel["quadratic"].is_null());
    assert_eq!(parallel["hits"][0]["face"], "maximum");
    let side = json(&cylinder("", ["0", "0", "-5"], ["0", "0", "1"]));
    assert_eq!(side["quadratic"]["a"]["exact"], "1");
    let hit = json(&triangle(["0", "0.5", "-2"], ["0", "0", "1"]));
    // p = (0, 0, 1) × (1, −1, 0) = (1, 1, 0), det = −2, s = (0, −1/2, −2): u = 1/4, v = 1/4.
    assert_eq!(hit["hits"][0]["barycentric"][0]["exact"], "1/4");
    assert_eq!(hit["hits"][0]["barycentric"][1]["exact"], "1/4");
    assert_eq!(hit["moller_trumbore"]["det"]["exact"], "-2");
}

/// Variants, their sheet and key, the Moodle quiz and the exercise pages work for every
/// shape: each example with a picked ray origin.
#[test]
fn every_shape_makes_a_class_set() {
    use raysteps::class::{check::Judging, exercise, moodle, sheet, variants};
    for name in ["cube", "cylinder", "cone", "triangle"] {
        let text = raysteps::problem::EXAMPLES
            .iter()
            .find(|(n, _)| *n == name)
            .unwrap()
            .1;
        let mut value: toml::Value = toml::from_str(text).unwrap();
        let origin = value["ray"]["origin"].as_array_mut().unwrap();
        let x = origin[0].as_integer().unwrap();
        let mut pick = toml::map::Map::new();
        pick.insert(
            "pick".into(),
            toml::Value::Array(vec![x.into(), (x - 1).into()]),
        );
        origin[0] = toml::Value::Table(pick);
        let template = toml::to_string(&value).unwrap();
        let set = variants::generate(&template, "t.toml", 2, 1).unwrap();
        assert_eq!(set.len(), 2, "{name}");
        let html = Options::new(Format::Html);
        sheet::sheet_and_key(&set, Some(name), &Options::new(Format::Markdown)).unwrap();
        sheet::sheet_and_key(&set, Some(name), &Options::new(Format::Latex)).unwrap();
        let quiz = moodle::moodle_xml(&set, name, Judging::default(), &html).unwrap();
        assert_eq!(
            quiz.matches("<question type=\"cloze\">").count(),
            2,
            "{name}"
        );
        let spec = exercise::Exercise {
            steps: None,
            reveal: exercise::Reveal::default(),
            judging: Judging::default(),
        };
        let pages = exercise::variant_pages(&set, Some(name), &spec, &html).unwrap();
        assert_eq!(pages.len(), 3, "{name}");
    }
}

/// #29's open tube: M = Rz(90°)·Sc(0.8, 2, 1.2), the ray from (5, 0, 0) along (−2, 0.3, 0),
/// in object space from (0, −5/2, 0) along (3/8, 1, 0) (by hand: Rz(−90°) takes (x, y) to
/// (y, −x), then the inverse scale). It enters the tube −1 < y < 1 by its open bottom
/// (y = −1 at t = 3/2, x = 9/16 inside the radius) and meets the side x = 1 from inside at
/// t = 8/3 (y = 1/6). The origin is outside the tube: the document must not say the ray
/// starts inside the cylinder, and says it reaches the side from inside the tube.
#[test]
fn a_ray_entering_an_open_tube_by_its_end_does_not_start_inside_it() {
    let problem = Problem::from_toml(
        "[object]\nshape = \"cylinder\"\nminimum = -1\nmaximum = 1\n\
         scale = [0.8, 2, 1.2]\nrotate = [0, 0, 90]\n\
         [ray]\norigin = [5, 0, 0]\ndirection = [-2, 0.3, 0]\n",
        "tube.toml",
    )
    .unwrap();
    let s = solve::<Exact>(&problem).unwrap();
    let first = &s.hits[s.first_hit.unwrap()];
    assert_eq!(first.t.to_plain(), "8/3");
    assert_eq!(first.face, revolved::SIDE);
    let options = Options {
        lang: Some(raysteps::problem::Lang::Fr),
        figure: false,
        ..Options::new(Format::Markdown)
    };
    let md = render_text(&problem, &options).unwrap();
    assert!(says(&md, "back_side_cylinder"), "{md}");
    assert!(!says(&md, "back_face_cylinder"), "{md}");
}

/// #29's cube: under M = Tr·R·Sc the linear part is L = R·Sc and LᵀL = Sc² is diagonal,
/// so every face normal (an axis) is carried the same way by the slides' M·n and by the
/// inverse transpose: the correction says they agree on every face, not "but not on a
/// face of another orientation". With a shear the other faces' normals are no longer
/// eigenvectors of LᵀL (Sh(x by y) turns e_x·e_y's Gram entry non-zero), and it says so.
#[test]
fn the_slides_normal_on_a_cube_is_decided_face_by_face() {
    let options = Options {
        lang: Some(raysteps::problem::Lang::Fr),
        figure: false,
        ..Options::new(Format::Markdown)
    };
    let placed = Problem::from_toml(
        "[object]\nshape = \"cube\"\nscale = [2, 1, 1]\nrotate = [0, 30, 0]\n\
         [ray]\norigin = [0, 5, 0]\ndirection = [0, -1, 0]\n",
        "cube.toml",
    )
    .unwrap();
    let md = render_text(&placed, &options).unwrap();
    assert!(says(&md, "slides_normal_agree_everywhere"), "{md}");
    assert!(!says(&md, "slides_normal_agree_flat"), "{md}");
    // L = Sh·Sc with Sh taking x by y (x' = x + y): LᵀL's (x, y) entry is 2·1 ≠ 0, so the
    // ±x and ±y faces' normals are not eigenvectors; the ±z faces' still are. The ray
    // meets the −z face from (0, 0, −5): there the two agree, on the other faces not.
    let sheared = Problem::from_toml(
        "[object]\nshape = \"cube\"\ntransform = [{ scale = [2, 1, 1] }, { shear = [1, 0, 0, 0, 0, 0] }]\n\
         [ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n",
        "sheared.toml",
    )
    .unwrap();
    let md = render_text(&sheared, &options).unwrap();
    assert!(says(&md, "slides_normal_agree_flat"), "{md}");
}

/// #29's ray in a face's plane: a cube scaled (2, 1, 1) and turned 30° about y, the ray
/// from (−5, 1, −5√3/3) along (1, 0, √3/3). In object space (by hand: Ry(−30°), then the
/// inverse scale) it starts at (−5√3/6, 1, −5) along (√3/6, 0, 1): o_y = 1 and v_y = 0, it
/// lies in the plane of the face y = 1. The z slab gives t from 4 to 6, the x slab a wider
/// range, so it runs along the face from t = 4 to t = 6 and never crosses the cube. At
/// t = 4 the point (−√3/6, 1, −1) has |y| = |z| = 1: the book's tie rule (x before y
/// before z) gives the face +y.
#[test]
fn a_ray_in_a_face_plane_runs_along_the_cube_and_does_not_cross_it() {
    let problem = Problem::from_toml(
        "[object]\nshape = \"cube\"\nscale = [2, 1, 1]\nrotate = [0, 30, 0]\n\
         [ray]\norigin = [-5, 1, \"-5*sqrt(3)/3\"]\ndirection = [1, 0, \"sqrt(3)/3\"]\n",
        "along.toml",
    )
    .unwrap();
    let s = solve::<Exact>(&problem).unwrap();
    let t: Vec<String> = s.hits.iter().map(|h| h.t.to_plain()).collect();
    assert_eq!(t, ["4", "6"]);
    assert_eq!(s.hits[0].face_name, Some("+y"));
    for lang in [raysteps::problem::Lang::Fr, raysteps::problem::Lang::En] {
        let strings = raysteps::document::strings(lang, None).unwrap();
        let md = render_text(
            &problem,
            &Options {
                lang: Some(lang),
                figure: false,
                ..Options::new(Format::Markdown)
            },
        )
        .unwrap();
        let along = strings["cube_along"]
            .replace("BOOK", &strings["book_md"])
            .replace("FACES", "y = 1")
            .replace("KEPT", "+y");
        assert!(md.contains(&along), "{md}");
        assert!(!md.contains(&strings["cube_through"]), "{md}");
    }
}

/// The cone's quadratic when A ≤ 0 (#29), by hand. From (0, −2, 1/2) along (0, 1, 0):
/// A = 0 + 0 − 1 = −1, B = 2(0 − (−2)(1) + 0) = 4, C = 0 − 4 + 1/4 = −15/4, Δ = 16 − 15
/// = 1, so (−B − √Δ)/2A = 5/2 is the larger root and (−B + √Δ)/2A = 3/2 the smaller: the
/// correction says why and numbers them ascending with their own formulas (y = −1/2 and
/// 1/2, both on x² + z² = y²). Along (1, 1, 0): A = 1 − 1 = 0 and B = 4, the ray is
/// parallel to a generator, one root t = −C/B = 15/16.
#[test]
fn the_cones_quadratic_with_a_negative_or_zero_says_why() {
    let cone = |direction: &str| {
        Problem::from_toml(
            &format!(
                "[object]\nshape = \"cone\"\n[ray]\norigin = [0, -2, 0.5]\ndirection = {direction}\n"
            ),
            "cone.toml",
        )
        .unwrap()
    };
    let options = Options {
        lang: Some(raysteps::problem::Lang::Fr),
        figure: false,
        ..Options::new(Format::Markdown)
    };
    let steep = cone("[0, 1, 0]");
    let s = solve::<Exact>(&steep).unwrap();
    let t: Vec<String> = s.hits.iter().map(|h| h.t.to_plain()).collect();
    assert_eq!(t, ["3/2", "5/2"]);
    let md = render_text(&steep, &options).unwrap();
    assert!(says(&md, "side_a_negative"), "{md}");
    assert!(
        md.contains("t_1 = \\frac{-B + \\sqrt{\\Delta}}{2A} = \\frac{3}{2}"),
        "{md}"
    );
    let along = cone("[1, 1, 0]");
    let s = solve::<Exact>(&along).unwrap();
    let t: Vec<String> = s.hits.iter().map(|h| h.t.to_plain()).collect();
    assert_eq!(t, ["15/16"]);
    let md = render_text(&along, &options).unwrap();
    assert!(says(&md, "side_single_root_cone"), "{md}");
}

/// A document of `toml` in English, in `format`.
fn document_of(toml: &str, format: Format) -> String {
    let input = raysteps::problem::Input::from_toml(toml, "apex.toml").unwrap();
    let options = Options {
        lang: Some(raysteps::problem::Lang::En),
        figure: false,
        ..Options::new(format)
    };
    raysteps::document::render_input_text(&input, &options).unwrap()
}

#[test]
fn a_ray_through_the_cones_apex_is_a_correction_with_no_normal() {
    // Worked by hand: the cone moved up by 2; in object space the ray is (−3, 1, 0) +
    // (3, −1, 0)t, A = 9 − 1 = 8, B = 2(−9 + 1) = −16, C = 9 − 1 = 8, Δ = 0: the double
    // root t = 1 is the point (0, 0, 0), the apex, (0, 2, 0) in the world. The side's
    // normal (x, ∓√(x² + z²), z) is the zero vector there: no normal.
    let problem = "[object]\nshape = \"cone\"\nminimum = -1\nmaximum = 1\ntranslate = [0, 2, 0]\n\
        [ray]\norigin = [-3, 3, 0]\ndirection = [3, -1, 0]\n";
    let v: serde_json::Value = serde_json::from_str(&document_of(problem, Format::Json)).unwrap();
    let hit = &v["hits"][0];
    assert_eq!(hit["t"]["exact"], "1");
    assert_eq!(hit["no_normal"], true);
    let p: Vec<&str> = (0..3)
        .map(|k| hit["point_world"][k]["exact"].as_str().unwrap())
        .collect();
    assert_eq!(p, ["0", "2", "0"]);
    let say = crate::common::lit::say;
    for format in [Format::Markdown, Format::Latex] {
        let text = document_of(problem, format);
        assert!(text.contains(&say("side_zero_apex")), "{text}");
        assert!(!text.contains(&say("side_zero")), "{text}");
        assert!(text.contains(&say("no_normal_apex")), "{text}");
        assert!(text.contains(&say("answer_no_normal")), "{text}");
        assert!(
            !text.contains("\\frac{\\vec n_m}"),
            "no normal is normalised: {text}"
        );
    }
    // The checker: "none" is the normal's answer, and the zero vector is no normal.
    let p = Problem::from_toml(problem, "apex.toml").unwrap();
    let report =
        |answers: &str| raysteps::class::check::check(&p, answers, "answers.toml", 1e-3).unwrap();
    assert!(report("t = 1\nnormal_world = \"none\"\n").all_correct());
    assert!(!report("normal_world = [0, 0, 0]\n").all_correct());
    // Lit, in a scene: the apex is seen and cannot be shaded; no colour is asked.
    let scene = "[[objects]]\nshape = \"cone\"\nminimum = -1\nmaximum = 1\ntranslate = [0, 2, 0]\n\
        [[objects]]\nshape = \"plane\"\n[[lights]]\nposition = [-5, 10, -5]\n\
        [ray]\norigin = [-3, 3, 0]\ndirection = [3, -1, 0]\n";
    let v: serde_json::Value = serde_json::from_str(&document_of(scene, Format::Json)).unwrap();
    assert_eq!(v["first_hit"]["object"], 0);
    assert!(v["shading"].is_null(), "{}", v["shading"]);
    let md = document_of(scene, Format::Markdown);
    assert!(md.contains(&say("shading_no_normal")), "{md}");
    assert!(!md.contains(&say("shading_black")), "{md}");
    let raysteps::problem::Input::Scene(s) =
        raysteps::problem::Input::from_toml(scene, "s.toml").unwrap()
    else {
        panic!("a scene")
    };
    let key = raysteps::class::check::scene::SceneKey::new(
        &s,
        Default::default(),
        raysteps::problem::Lang::En,
    )
    .unwrap();
    assert!(
        key.steps
            .iter()
            .all(|k| !matches!(k.step, raysteps::class::check::Step::Shade(_)))
    );
    // Both compile to PDF, in both languages (their sentences are TeX-safe).
    if crate::common::tool("pdflatex") {
        let dir = tempfile::tempdir().unwrap();
        for (name, text) in [("apex", problem), ("apex-scene", scene)] {
            let file = dir.path().join(format!("{name}.toml"));
            std::fs::write(&file, text).unwrap();
            for lang in ["fr", "en"] {
                let out = crate::common::raysteps_command()
                    .args(["solve", "--format", "pdf", "--lang", lang, "--force", "-o"])
                    .arg(dir.path().join(lang))
                    .arg(&file)
                    .output()
                    .unwrap();
                assert!(
                    out.status.success(),
                    "{name} {lang}: {}",
                    String::from_utf8_lossy(&out.stderr)
                );
            }
        }
    }
}
