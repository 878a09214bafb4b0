//! Scenes: several objects, the camera's ray through a pixel, the visible hit. The
//! expected values are The Ray Tracer Challenge's (chapters 7 and 8), worked by hand from
//! its formulas, or an f64 brute force written here with glam.

use crate::common::threads;
use raysteps::Exact;
use raysteps::problem::{Input, Scene};
use raysteps::solve::scene::{HitRef, solve_scene};

fn scene(toml: &str) -> Scene {
    match Input::from_toml(toml, "scene.toml").unwrap() {
        Input::Scene(s) => *s,
        Input::Problem(_) => panic!("a one-object problem, not a scene"),
    }
}

fn exact(text: &str) -> Exact {
    Exact::parse(text).unwrap()
}

/// The book's default world: a unit sphere, and a sphere scaled by 0.5 inside it.
const DEFAULT_WORLD: &str = r#"
[[objects]]
shape = "sphere"
[[objects]]
shape = "sphere"
scale = 0.5
"#;

fn camera_scene(camera: &str) -> Scene {
    scene(&format!("{DEFAULT_WORLD}\n[camera]\n{camera}"))
}

#[test]
fn intersect_a_world_with_a_ray() {
    // "Intersect a world with a ray": 4 intersections, t = 4, 4.5, 5.5, 6.
    let s = solve_scene::<Exact>(&scene(&format!(
        "{DEFAULT_WORLD}\n[ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n"
    )))
    .unwrap();
    let ts: Vec<Exact> = s.order.iter().map(|r| s.t(*r).clone()).collect();
    assert_eq!(ts, ["4", "9/2", "11/2", "6"].map(exact));
    let objects: Vec<usize> = s.order.iter().map(|r| r.object).collect();
    assert_eq!(objects, [0, 1, 1, 0]);
    assert_eq!(s.first_hit, Some(HitRef { object: 0, hit: 0 }));
    assert!(s.ties.is_empty());
}

#[test]
fn the_pixel_size_for_a_horizontal_canvas() {
    // 200×125, fov π/2: pixel size 0.01.
    let c = solve_scene::<Exact>(&camera_scene(
        "from = [0, 0, 0]\nto = [0, 0, -1]\nup = [0, 1, 0]\nfov = 90\nsize = [200, 125]\npixel = [0, 0]\n",
    ))
    .unwrap()
    .camera
    .unwrap();
    assert_eq!(c.pixel_size, exact("1/100"));
    assert_eq!(c.half_width, exact("1"));
    assert_eq!(c.half_height, exact("5/8"));
}

#[test]
fn the_pixel_size_for_a_vertical_canvas() {
    // 125×200, fov π/2: pixel size 0.01.
    let c = solve_scene::<Exact>(&camera_scene(
        "from = [0, 0, 0]\nto = [0, 0, -1]\nup = [0, 1, 0]\nfov = 90\nsize = [125, 200]\npixel = [0, 0]\n",
    ))
    .unwrap()
    .camera
    .unwrap();
    assert_eq!(c.pixel_size, exact("1/100"));
    assert_eq!(c.half_width, exact("5/8"));
    assert_eq!(c.half_height, exact("1"));
}

fn ray_of(camera: &str) -> ([Exact; 3], [Exact; 3]) {
    let c = solve_scene::<Exact>(&camera_scene(camera))
        .unwrap()
        .camera
        .unwrap();
    (c.origin.to_array(), c.direction.to_array())
}

#[test]
fn a_ray_through_the_center_of_the_canvas() {
    let (origin, direction) = ray_of(
        "from = [0, 0, 0]\nto = [0, 0, -1]\nup = [0, 1, 0]\nfov = 90\nsize = [201, 101]\npixel = [100, 50]\n",
    );
    assert_eq!(origin, ["0", "0", "0"].map(exact));
    assert_eq!(direction, ["0", "0", "-1"].map(exact));
}

#[test]
fn a_ray_through_a_corner_of_the_canvas() {
    // The book: direction (0.66519, 0.33259, -0.66851). By hand: the pixel's centre is
    // (1 − 0.5·2/201, 101/201 − 0.5·2/201, −1) = (200/201, 100/201, −1), and its direction
    // that point divided by its length √(200² + 100² + 201²)/201 = √90401/201.
    let (origin, direction) = ray_of(
        "from = [0, 0, 0]\nto = [0, 0, -1]\nup = [0, 1, 0]\nfov = 90\nsize = [201, 101]\npixel = [0, 0]\n",
    );
    assert_eq!(origin, ["0", "0", "0"].map(exact));
    let n = exact("sqrt(90401)");
    assert_eq!(
        direction,
        [exact("200") / &n, exact("100") / &n, exact("-201") / &n,]
    );
    let book = [0.66519, 0.33259, -0.66851];
    for (d, b) in direction.iter().zip(book) {
        assert!((d.to_f64() - b).abs() < 5e-6);
    }
}

#[test]
fn a_ray_when_the_camera_is_transformed() {
    // The book's camera transform rotation_y(π/4)·translation(0, −2, 5) puts the eye at
    // (0, 2, −5) looking along (√2/2, 0, −√2/2); the centre pixel's ray is that.
    let (origin, direction) = ray_of(
        "from = [0, 2, -5]\nto = [\"sqrt(2)/2\", 2, \"-5 - sqrt(2)/2\"]\nup = [0, 1, 0]\nfov = 90\nsize = [201, 101]\npixel = [100, 50]\n",
    );
    assert_eq!(origin, ["0", "2", "-5"].map(exact));
    assert_eq!(direction, ["sqrt(2)/2", "0", "-sqrt(2)/2"].map(exact));
}

#[test]
fn an_arbitrary_view_transformation() {
    // from (1, 3, 2) to (4, −2, 8), up (1, 1, 0): the book's matrix to 5 decimals.
    let c = solve_scene::<Exact>(&camera_scene(
        "from = [1, 3, 2]\nto = [4, -2, 8]\nup = [1, 1, 0]\nfov = 90\nsize = [10, 10]\npixel = [0, 0]\n",
    ))
    .unwrap()
    .camera
    .unwrap();
    let book = [
        [-0.50709, 0.50709, 0.67612, -2.36643],
        [0.76772, 0.60609, 0.12122, -2.82843],
        [-0.35857, 0.59761, -0.71714, 0.00000],
        [0.00000, 0.00000, 0.00000, 1.00000],
    ];
    let book_view = &c.book.as_ref().expect("up is not perpendicular").view;
    for (row, book_row) in book_view.rows.iter().zip(book) {
        for (x, b) in row.iter().zip(book_row) {
            assert!((x.to_f64() - b).abs() < 5e-6, "{} against {b}", x.to_f64());
        }
    }
    // Normalised, the left and the vertical rows are the book's divided by |left| =
    // √(34/35); the line of sight's row is the same.
    let length = (34.0f64 / 35.0).sqrt();
    for (r, (row, book_row)) in c.view.rows.iter().zip(book).enumerate() {
        for (x, b) in row.iter().zip(book_row) {
            let expected = if r < 2 { b / length } else { b };
            assert!(
                (x.to_f64() - expected).abs() < 1e-5,
                "{} against {expected}",
                x.to_f64()
            );
        }
    }
    assert!(c.inverse_checks);
    // up is not perpendicular to the line of sight: |left|² = 1 − (f·û)² = 1 − 4/140.
    assert_eq!(c.left_length2, exact("34/35"));
}

#[test]
fn the_view_transform_looking_in_positive_z_direction() {
    // The book: scaling(−1, 1, −1).
    let c = solve_scene::<Exact>(&camera_scene(
        "from = [0, 0, 0]\nto = [0, 0, 1]\nup = [0, 1, 0]\nfov = 90\nsize = [10, 10]\npixel = [0, 0]\n",
    ))
    .unwrap()
    .camera
    .unwrap();
    let expected = [
        ["-1", "0", "0", "0"],
        ["0", "1", "0", "0"],
        ["0", "0", "-1", "0"],
        ["0", "0", "0", "1"],
    ];
    for (row, e) in c.view.rows.iter().zip(expected) {
        assert_eq!(row.clone(), e.map(exact));
    }
}

#[test]
fn the_view_transform_moves_the_world() {
    // The book: from (0, 0, 8) to (0, 0, 0) gives translation(0, 0, −8).
    let c = solve_scene::<Exact>(&camera_scene(
        "from = [0, 0, 8]\nto = [0, 0, 0]\nup = [0, 1, 0]\nfov = 90\nsize = [10, 10]\npixel = [0, 0]\n",
    ))
    .unwrap()
    .camera
    .unwrap();
    let expected = [
        ["1", "0", "0", "0"],
        ["0", "1", "0", "0"],
        ["0", "0", "1", "-8"],
        ["0", "0", "0", "1"],
    ];
    for (row, e) in c.view.rows.iter().zip(expected) {
        assert_eq!(row.clone(), e.map(exact));
    }
}

// ------------------------------------------------------------------ against a brute force

use glam::{DMat4, DVec3};
use proptest::prelude::*;

/// One random object: its shape, scale, rotation (degrees) and translation.
#[derive(Clone, Debug)]
struct Placed {
    shape: &'static str,
    scale: [i64; 3],
    rotate: [i64; 3],
    translate: [i64; 3],
}

impl Placed {
    fn toml(&self) -> String {
        format!(
            "[[objects]]\nshape = \"{}\"\nscale = {:?}\nrotate = {:?}\ntranslate = {:?}\n",
            self.shape, self.scale, self.rotate, self.translate
        )
    }

    /// M(object→world) = Tr·Rz·Ry·Rx·Sc, by glam.
    fn object_to_world(&self) -> DMat4 {
        let f = |v: [i64; 3]| DVec3::new(v[0] as f64, v[1] as f64, v[2] as f64);
        let r = f(self.rotate) * std::f64::consts::PI / 180.0;
        DMat4::from_translation(f(self.translate))
            * DMat4::from_rotation_z(r.z)
            * DMat4::from_rotation_y(r.y)
            * DMat4::from_rotation_x(r.x)
            * DMat4::from_scale(f(self.scale))
    }

    /// Every t at which the world ray meets the object, by the textbook formulas in f64:
    /// the unit sphere's quadratic, the plane y = 0, the cube [−1, 1]³'s slabs.
    fn ts(&self, origin: DVec3, direction: DVec3) -> Vec<f64> {
        let inverse = self.object_to_world().inverse();
        let o = inverse.transform_point3(origin);
        let v = inverse.transform_vector3(direction);
        match self.shape {
            "sphere" => {
                let (a, b, c) = (v.dot(v), 2.0 * o.dot(v), o.dot(o) - 1.0);
                // A tangent ray has Δ = 0 exactly, within rounding here.
                let d = b * b - 4.0 * a * c;
                if d < -1e-9 * b * b {
                    vec![]
                } else {
                    let r = d.max(0.0).sqrt();
                    vec![(-b - r) / (2.0 * a), (-b + r) / (2.0 * a)]
                }
            }
            // A component of v under 1e-12 is the rounding of a rotation's exact zero: the
            // ray is parallel to that plane or slab.
            "plane" if v.y.abs() > 1e-12 => vec![-o.y / v.y],
            "plane" => vec![],
            "cube" => {
                let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
                for k in 0..3 {
                    if v[k].abs() <= 1e-12 {
                        if o[k].abs() > 1.0 + 1e-9 {
                            return vec![];
                        }
                        continue;
                    }
                    let (t1, t2) = ((-1.0 - o[k]) / v[k], (1.0 - o[k]) / v[k]);
                    lo = lo.max(t1.min(t2));
                    hi = hi.min(t1.max(t2));
                }
                // A ray through an edge or a corner meets it at lo = hi, within rounding.
                if lo <= hi + 1e-9 {
                    vec![lo, hi]
                } else {
                    vec![]
                }
            }
            other => unreachable!("{other}"),
        }
    }
}

fn placed() -> impl Strategy<Value = Placed> {
    (
        prop::sample::select(vec!["sphere", "sphere", "plane", "cube"]),
        prop::array::uniform3(1i64..4),
        prop::array::uniform3(prop::sample::select(vec![0i64, 0, 30, 45, 90, -60])),
        prop::array::uniform3(-6i64..7),
    )
        .prop_map(|(shape, scale, rotate, translate)| Placed {
            shape,
            scale,
            rotate,
            translate,
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    /// The visible hit is the brute force's nearest positive t wherever the nearest t of
    /// two different objects are clearly apart; an object written twice ties with itself,
    /// exactly.
    #[test]
    fn the_visible_hit_is_the_nearest_positive_t(
        objects in prop::collection::vec(placed(), 2..7),
        twice in prop::option::of(0usize..6),
        origin in prop::array::uniform3(-12i64..13),
        direction in prop::array::uniform3(-3i64..4),
    ) {
        prop_assume!(direction.iter().any(|&d| d != 0));
        let mut objects = objects;
        if let Some(k) = twice {
            let copy = objects[k % objects.len()].clone();
            objects.push(copy);
        }
        let mut toml: String = objects.iter().map(Placed::toml).collect();
        toml += &format!("[ray]\norigin = {origin:?}\ndirection = {direction:?}\n");
        let s = solve_scene::<Exact>(&scene(&toml));
        // A ray in a plane is refused; the brute force cannot say better.
        let Ok(s) = s else { return Ok(()); };
        let f = |v: [i64; 3]| DVec3::new(v[0] as f64, v[1] as f64, v[2] as f64);
        let all: Vec<(f64, usize)> = objects
            .iter()
            .enumerate()
            .flat_map(|(k, o)| o.ts(f(origin), f(direction)).into_iter().map(move |t| (t, k)))
            .collect();
        // A root within f64's reach of 0 (a ray from a surface point; at a tangency there
        // f64 finds t only to about √ε, 1.5e-8) has a sign the brute force cannot decide:
        // the case says nothing about the exact decision, which the tangency tests check.
        if all.iter().any(|(t, _)| t.abs() <= 1e-6) {
            return Ok(());
        }
        let mut positive: Vec<(f64, usize)> = all.into_iter().filter(|(t, _)| *t > 0.0).collect();
        positive.sort_by(|a, b| a.0.total_cmp(&b.0));
        match (positive.first(), s.first_hit) {
            (None, None) => {}
            (Some(&(t, k)), Some(first)) => {
                // At a tangency f64 finds t only to about √ε (the discriminant's rounding
                // under a square root), so values agree to 1e-6, and the object is compared
                // where the two nearest t of different objects are further apart than that.
                let exact_t = s.t(first).to_f64();
                let near = 1e-6 * t.abs().max(1.0);
                prop_assert!((exact_t - t).abs() <= near, "t {exact_t} against {t}");
                let gap = positive.iter().find(|(_, j)| *j != k).map(|(u, _)| u - t);
                if gap.is_none_or(|g| g > near) {
                    prop_assert_eq!(first.object, k);
                }
            }
            (expected, found) => prop_assert!(false, "brute force {expected:?}, exact {found:?}"),
        }
        // The copy of an object that is hit ties with it, exactly.
        if let (Some(k), Some(first)) = (twice, s.first_hit) {
            let (original, copy) = (k % (objects.len() - 1), objects.len() - 1);
            if first.object == original || first.object == copy {
                let other = if first.object == original { copy } else { original };
                prop_assert!(s.ties.iter().any(|r| r.object == other), "{:?}", s.ties);
            }
        }
        // No tie without an equal t.
        for r in &s.ties {
            prop_assert!(s.t(*r).clone() - s.t(s.first_hit.unwrap()) == Exact::from(0));
        }
    }
}

// ------------------------------------------------------------------ bad scene files

/// The error a scene file gets, with its line and column.
fn refused(toml: &str) -> (String, Option<(usize, usize)>) {
    let e = Input::from_toml(toml, "bad.toml").unwrap_err();
    (e.message, e.place.map(|p| (p.line, p.column)))
}

const SPHERE: &str = "[[objects]]\nshape = \"sphere\"\n";
const CAMERA: &str = "from = [0, 0, -5]\nto = [0, 0, 0]\nup = [0, 1, 0]\nfov = 90\nsize = [11, 11]\npixel = [5, 5]\n";

fn with_camera(line: &str) -> String {
    // The camera with one of its lines replaced by `line` (same key).
    let key = line.split(" =").next().unwrap();
    let camera: String = CAMERA
        .lines()
        .map(|l| if l.starts_with(key) { line } else { l })
        .map(|l| format!("{l}\n"))
        .collect();
    format!("{SPHERE}[camera]\n{camera}")
}

#[test]
fn a_camera_with_a_bad_key_is_refused_at_that_key() {
    // The camera's keys are on lines 4 (from) to 9 (pixel).
    let cases = [
        ("to = [0, 0, -5]", "looks at its own position", 5),
        ("up = [0, 0, 2]", "along its line of sight", 6),
        ("up = [0, 0, 0]", "along its line of sight", 6),
        ("fov = 0", "strictly between 0 and 180", 7),
        ("fov = 180", "strictly between 0 and 180", 7),
        ("fov = -30", "strictly between 0 and 180", 7),
        ("size = [0, 10]", "at least one pixel", 8),
        ("size = [11]", "needs 2 numbers [width, height], found 1", 8),
        (
            "size = [5000, 10]",
            "the image's width must be a whole number from 0 to 4096",
            8,
        ),
        (
            "size = [2.5, 10]",
            "the image's width must be a whole number",
            8,
        ),
        (
            "pixel = [11, 0]",
            "the pixel's column must be a whole number from 0 to 10",
            9,
        ),
        (
            "pixel = [0, -1]",
            "the pixel's row must be a whole number from 0 to 10",
            9,
        ),
    ];
    for (line, message, row) in cases {
        let (got, place) = refused(&with_camera(line));
        assert!(got.contains(message), "{line}: {got}");
        assert_eq!(place.map(|p| p.0), Some(row), "{line}: {got}");
    }
}

#[test]
fn a_scene_names_its_parts_once() {
    let (m, place) = refused(&format!(
        "[object]\nshape = \"sphere\"\n{SPHERE}[ray]\norigin = [0, 0, 0]\ndirection = [1, 0, 0]\n"
    ));
    assert!(
        m.contains("either one [object] or a list of [[objects]]"),
        "{m}"
    );
    assert_eq!(place, Some((3, 1)));
    let (m, place) = refused(&format!(
        "{SPHERE}[ray]\norigin = [0, 0, 0]\ndirection = [1, 0, 0]\n[camera]\n{CAMERA}"
    ));
    assert!(m.contains("either a [ray] or a [camera]"), "{m}");
    assert_eq!(place.map(|p| p.0), Some(6));
    let (m, _) = refused(
        "[object]\nshape = \"sphere\"\nname = \"A\"\n[ray]\norigin = [0, 0, 0]\ndirection = [1, 0, 0]\n",
    );
    assert!(m.contains("`name` names an object of a scene"), "{m}");
    let (m, place) = refused(&format!(
        "[[objects]]\nshape = \"sphere\"\nname = \" \"\n[camera]\n{CAMERA}"
    ));
    assert!(m.contains("name is empty"), "{m}");
    assert_eq!(place, Some((3, 8)));
    let many: String = std::iter::repeat_n(SPHERE, 33).collect();
    let (m, place) = refused(&format!("{many}[camera]\n{CAMERA}"));
    assert!(m.contains("at most 32 objects"), "{m}");
    assert_eq!(place.map(|p| p.0), Some(65));
}

#[test]
fn a_one_object_command_refuses_a_scene_and_says_which_takes_it() {
    let text = format!("{SPHERE}[camera]\n{CAMERA}");
    let e = raysteps::problem::Problem::from_toml(&text, "scene.toml").unwrap_err();
    assert!(
        e.message.contains("`raysteps solve` works scenes"),
        "{}",
        e.message
    );
}

// ------------------------------------------------------------------ what the document says

fn markdown(toml: &str, lang: raysteps::problem::Lang) -> String {
    let input = Input::from_toml(toml, "scene.toml").unwrap();
    let options = raysteps::document::Options {
        lang: Some(lang),
        figure: false,
        ..raysteps::document::Options::new(raysteps::document::Format::Markdown)
    };
    raysteps::document::render_input_text(&input, &options).unwrap()
}

fn say(key: &str, lang: raysteps::problem::Lang) -> String {
    raysteps::document::strings(lang, None).unwrap()[key].clone()
}

#[test]
fn the_visible_sentence_follows_the_hits() {
    use raysteps::problem::Lang::En;
    let ray = |o: &str, d: &str| format!("[ray]\norigin = {o}\ndirection = {d}\n");
    let two = "[[objects]]\nshape = \"sphere\"\n[[objects]]\nshape = \"sphere\"\ntranslate = [-2, 0, 0]\n";
    // Both spheres touch at (−1, 0, 0): the ray along z through that point is tangent to
    // both at t = 5 (worked by hand: x = −1 gives z² = 0 for each).
    let tie = markdown(&format!("{two}{}", ray("[-1, 0, -5]", "[0, 0, 1]")), En);
    assert!(
        tie.contains(
            &say("visible_tie", En)
                .replace("OTHERS", "object 2")
                .replace("NAME", "object 1")
        ),
        "{tie}"
    );
    assert!(tie.contains("| object 2 | $5$ | $5$ | tied |"), "{tie}");
    // Along x from x = 5 the first sphere is met at t = 4, the second at t = 6: no tie.
    let ahead = markdown(&format!("{two}{}", ray("[5, 0, 0]", "[-1, 0, 0]")), En);
    assert!(
        ahead.contains(&say("visible_first", En).replace("NAME", "object 1")),
        "{ahead}"
    );
    assert!(!ahead.contains(&say("visible_tie", En)[..20]), "{ahead}");
    // Away from both: every t is negative (the first sphere at −6 and −4, the second at
    // −8 and −6).
    let behind = markdown(&format!("{two}{}", ray("[5, 0, 0]", "[1, 0, 0]")), En);
    assert!(behind.contains(&say("visible_none_behind", En)), "{behind}");
    assert_eq!(behind.matches("behind the origin").count(), 4, "{behind}");
    // Above both: no t at all.
    let none = markdown(&format!("{two}{}", ray("[0, 5, 0]", "[1, 0, 0]")), En);
    assert!(none.contains(&say("visible_none", En)), "{none}");
    assert!(!none.contains("| Object |"), "{none}");
}

#[test]
fn the_camera_sentences_follow_its_numbers() {
    use raysteps::problem::Lang::En;
    let doc = |camera: &str| markdown(&format!("{SPHERE}[camera]\n{camera}"), En);
    // up = (0, 1, 0) is perpendicular to the line of sight (0, 0, 5): |g|² = 1.
    let square = doc(CAMERA);
    assert!(square.contains(&say("camera_inverse", En)));
    assert!(!square.contains(&say("camera_left_book", En)), "{square}");
    assert!(square.contains(&say("camera_wide", En)));
    // up = (0, 1, 1) is not: f·û = 1/√2, so |g|² = 1 − 1/2 = 1/2. A 4 × 6 image is tall.
    let tilted = doc(&CAMERA
        .replace("up = [0, 1, 0]", "up = [0, 1, 1]")
        .replace("size = [11, 11]", "size = [4, 6]")
        .replace("pixel = [5, 5]", "pixel = [1, 1]"));
    // f = (0, 0, 1), û = (0, 1, 1)/√2: f × û = (−1/√2, 0, 0), |f × û|² = 1/2; normalised,
    // g = (−1, 0, 0) and h = g × f = (0, 1, 0); the book's h = (0, 1/√2, 0).
    assert!(
        tilted.contains(&format!(
            "{} $\\lvert \\vec f \\times \\hat u \\rvert^2 = \\frac{{1}}{{2}}",
            say("camera_left_book", En)
        )),
        "{tilted}"
    );
    assert!(tilted.contains("\\rvert} = \\left(-1,\\; 0,\\; 0\\right), \\qquad \\vec h = \\vec g \\times \\vec f = \\left(0,\\; 1,\\; 0\\right)"), "{tilted}");
    assert!(tilted.contains("\\vec h_{\\text{book}} = \\vec g_{\\text{book}} \\times \\vec f = \\left(0,\\; \\frac{\\sqrt{2}}{2},\\; 0\\right)"), "{tilted}");
    assert!(tilted.contains(&say("camera_inverse", En)));
    assert!(tilted.contains(&say("camera_tall", En)));
    // The JSON: `view` normalised, `view_book` the book's, null when the two agree.
    let json = |camera: &str| -> serde_json::Value {
        let input = Input::from_toml(&format!("{SPHERE}[camera]\n{camera}"), "c.toml").unwrap();
        let options = raysteps::document::Options::new(raysteps::document::Format::Json);
        serde_json::from_str(&raysteps::document::render_input_text(&input, &options).unwrap())
            .unwrap()
    };
    assert!(json(CAMERA)["camera"]["view_book"].is_null());
    let v = json(&CAMERA.replace("up = [0, 1, 0]", "up = [0, 1, 1]"));
    assert_eq!(v["camera"]["view"][0][0]["exact"], "-1");
    assert_eq!(v["camera"]["view"][1][1]["exact"], "1");
    assert_eq!(v["camera"]["view_book"][0][0]["exact"], "-sqrt(2)/2");
    assert_eq!(v["camera"]["view_book"][1][1]["exact"], "sqrt(2)/2");
    assert_eq!(v["camera"]["view_book"][2][3]["exact"], "-5");
}

// ------------------------------------------------------------------ the JSON contract

fn json(example: &str) -> serde_json::Value {
    let text = raysteps::problem::EXAMPLES
        .iter()
        .find(|(n, _)| *n == example)
        .unwrap()
        .1;
    let input = Input::from_toml(text, example).unwrap();
    let options = raysteps::document::Options::new(raysteps::document::Format::Json);
    serde_json::from_str(&raysteps::document::render_input_text(&input, &options).unwrap()).unwrap()
}

#[test]
fn the_scene_json_names_each_object_and_the_visible_hit() {
    let v = json("scene");
    assert_eq!(v["precision"], "exact");
    assert!(v["camera"].is_null());
    let names: Vec<&str> = v["objects"]
        .as_array()
        .unwrap()
        .iter()
        .map(|o| o["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["ellipsoïde A", "sphère B", "sol"]);
    assert_eq!(v["objects"][2]["shape"], "plane");
    // Sphère B, the unit sphere at (1, 5/2, 0): |(2 − 2t, 3/2 − t, 0)|² = 1 gives
    // 5t² − 11t + 21/4 = 0, t = 7/10 or 3/2; the ellipsoid's t is 3 − 2√10/5 ≈ 1.735 and
    // the floor y = −2 is met at t = 6.
    assert_eq!(v["first_hit"], serde_json::json!({"object": 1, "hit": 0}));
    assert_eq!(v["objects"][1]["hits"][0]["t"]["exact"], "7/10");
    assert_eq!(v["objects"][1]["hits"][1]["t"]["exact"], "3/2");
    assert_eq!(v["objects"][0]["hits"][0]["t"]["exact"], "3 - 2*sqrt(10)/5");
    assert_eq!(v["objects"][2]["hits"][0]["t"]["exact"], "6");
    // Each object carries today's one-object keys.
    for key in [
        "object_to_world",
        "world_to_object",
        "ray_object",
        "hits",
        "first_hit",
    ] {
        assert!(v["objects"][0].get(key).is_some(), "{key}");
    }
    assert_eq!(v["ties"], serde_json::json!([]));
}

#[test]
fn the_camera_json_gives_the_view_and_the_pixels_ray() {
    let v = json("camera");
    let c = &v["camera"];
    // Looking from (0, 0, −5) at the origin with up y: the view is diag(−1, 1, −1) with the
    // translation (0, 0, −5) (its third row is −z − 5).
    assert_eq!(c["view"][2][3]["exact"], "-5");
    assert_eq!(c["view"][0][0]["exact"], "-1");
    assert_eq!(c["pixel_size"]["exact"], "2/11");
    assert_eq!(c["ray"]["origin"][2]["exact"], "-5");
    // Pixel (5, 6): the centre (0, −2/11, −1) in camera space, (0, −2/11, −4) in the world;
    // direction (0, −2, 11)/√125 = (0, −2√5/25, 11√5/25).
    assert_eq!(c["ray"]["direction"][1]["exact"], "-2*sqrt(5)/25");
    assert_eq!(c["ray"]["direction"][2]["exact"], "11*sqrt(5)/25");
    assert_eq!(v["ray"], c["ray"]);
    // The unit sphere is met at t = 2√5 (t² − (22/√5)t + 24 = 0, worked by hand).
    assert_eq!(v["first_hit"], serde_json::json!({"object": 0, "hit": 0}));
    assert_eq!(v["objects"][0]["hits"][0]["t"]["exact"], "2*sqrt(5)");
}

// ------------------------------------------------------------------ the camera's image

fn camera_example() -> Scene {
    let text = raysteps::problem::EXAMPLES
        .iter()
        .find(|(n, _)| *n == "camera")
        .unwrap()
        .1;
    scene(text)
}

#[test]
fn every_pixel_of_the_camera_image_sees_what_the_exact_solver_finds() {
    // The image traces one f32 ray per pixel through the shapes' code; the exact solver
    // works each pixel's ray on its own. They agree on the object seen, pixel by pixel.
    let base = camera_example();
    let raysteps::problem::Sight::Camera(camera) = &base.sight else {
        unreachable!()
    };
    let [w, h] = camera.size;
    let s32 = solve_scene::<f32>(&base).unwrap();
    let world = raysteps::figure::World::from_scene(&s32);
    let seen = raysteps::figure::image::visible_objects(
        &world,
        s32.camera.as_ref().unwrap(),
        [w, h],
        raysteps::figure::image::Aim::BOOK,
    );
    let mut hits = 0;
    for py in 0..h {
        for px in 0..w {
            let mut one = base.clone();
            if let raysteps::problem::Sight::Camera(c) = &mut one.sight {
                c.pixel = [px, py];
            }
            let exact = solve_scene::<Exact>(&one)
                .unwrap()
                .first_hit
                .map(|r| r.object);
            assert_eq!(
                seen[(py * w + px) as usize].map(usize::from),
                exact,
                "pixel ({px}, {py})"
            );
            hits += usize::from(exact.is_some());
        }
    }
    // The sphere and the floor are both in view, and the sky too.
    assert!(hits > 0 && hits < (w * h) as usize);
    assert!(seen.contains(&Some(0)) && seen.contains(&Some(2)));
}

#[test]
fn the_camera_image_is_the_same_on_one_thread_and_on_all() {
    let base = camera_example();
    let raysteps::problem::Sight::Camera(camera) = &base.sight else {
        unreachable!()
    };
    let s32 = solve_scene::<f32>(&base).unwrap();
    let world = raysteps::figure::World::from_scene(&s32);
    let steps = s32.camera.as_ref().unwrap();
    let draw =
        || raysteps::figure::image::render(&world, steps, camera.size, camera.pixel, None).png();
    let (one, many) = threads::on_one_and_four_threads(draw);
    assert_eq!(one, many);
    // An 11 × 11 image is enlarged by 40 to 440 × 440.
    let f = raysteps::figure::image::render(&world, steps, camera.size, camera.pixel, None);
    assert_eq!((f.width, f.height), (440, 440));
}

#[test]
fn a_scene_exercise_page_asks_without_answering_before_its_correction() {
    use raysteps::class::exercise::{Exercise, Reveal, exercise_page_of};
    let input = Input::from_toml(
        raysteps::problem::EXAMPLES
            .iter()
            .find(|(n, _)| *n == "camera")
            .unwrap()
            .1,
        "camera.toml",
    )
    .unwrap();
    let spec = Exercise {
        steps: None,
        reveal: Reveal::default(),
        judging: raysteps::class::check::Judging::default(),
    };
    let options = raysteps::document::Options {
        lang: Some(raysteps::problem::Lang::En),
        ..raysteps::document::Options::new(raysteps::document::Format::Html)
    };
    let page = exercise_page_of(&input, &spec, &options, None).unwrap();
    let (question, rest) = page.split_once("id=\"answers\"").unwrap();
    assert!(question.contains("A camera looks at the scene"));
    for answer in ["The visible point", "Visible object:", "2√5"] {
        assert!(!question.contains(answer), "{answer} before the fields");
    }
    // The default fields: each object's t, then the visible object, its t, point, normal.
    for name in [
        "objects.1.t",
        "objects.2.t",
        "objects.3.t",
        "first_hit",
        "t",
        "point_world.0",
        "normal_world.2",
    ] {
        assert!(rest.contains(&format!("name=\"{name}\"")), "{name}");
    }
    assert!(
        rest.contains("The visible point"),
        "the correction, behind its button"
    );
}

#[test]
fn an_objects_name_is_inert_in_every_format() {
    let name = r#"<script>alert(1)</script> \input{/etc/hostname} $x$ ^^5c & 50% #1 `c` **b**"#;
    let toml = format!(
        "[[objects]]\nname = '{name}'\nshape = \"sphere\"\n[[objects]]\nshape = \"plane\"\ntranslate = [0, -2, 0]\n[ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n"
    );
    let input = Input::from_toml(&toml, "hostile.toml").unwrap();
    let text = |format| {
        let options = raysteps::document::Options {
            figure: false,
            ..raysteps::document::Options::new(format)
        };
        raysteps::document::render_input_text(&input, &options).unwrap()
    };
    use raysteps::document::Format;
    let html = text(Format::Html);
    assert!(!html.contains("<script>alert"), "a script in the page");
    assert!(
        html.contains("&lt;script&gt;alert(1)&lt;/script&gt;"),
        "the name, shown"
    );
    let tex = text(Format::Latex);
    assert!(!tex.contains("\\input{/etc"), "a LaTeX command");
    assert!(!tex.contains("^^5c"), "a TeX escape");
    let md = text(Format::Markdown);
    assert!(!md.contains("<script>"), "raw HTML in Markdown");
    let json: serde_json::Value = serde_json::from_str(&text(Format::Json)).unwrap();
    assert_eq!(
        json["objects"][0]["name"], name,
        "JSON keeps the name as written"
    );
}

#[test]
fn a_float_scene_says_when_its_bounds_cannot_order_the_nearest_two() {
    use raysteps::document::precision::Precision;
    use raysteps::document::{Format, Options};
    // Two planes 1e-20 apart, met at t = 1 − 1e-20 and t = 1 (worked by hand): f64
    // rounds both to 1, and its interval twin cannot order them; exact mode can.
    let toml = "[[objects]]\nshape = \"plane\"\n[[objects]]\nshape = \"plane\"\ntranslate = [0, \"1e-20\", 0]\n\
                [ray]\norigin = [0, 1, 0]\ndirection = [0, -1, 0]\n";
    let input = Input::from_toml(toml, "close.toml").unwrap();
    let doc = |precision| {
        let options = Options {
            precision,
            lang: Some(raysteps::problem::Lang::En),
            figure: false,
            ..Options::new(Format::Markdown)
        };
        raysteps::document::render_input_text(&input, &options).unwrap()
    };
    let en = raysteps::problem::Lang::En;
    let warning = say("uncertain_visible", en).replace("PRECISION", &say("precision_f64", en));
    let f64_doc = doc(Precision::F64);
    assert!(f64_doc.contains(&warning), "{f64_doc}");
    // Rounded, the two t are one value: said as rounding's tie, not as a true one.
    let tie = say("visible_tie_float", en)
        .replace("PRECISION", &say("precision_f64", en))
        .replace("OTHERS", "object 2")
        .replace("NAME", "object 1");
    assert!(f64_doc.contains(&tie), "{f64_doc}");
    let exact_doc = doc(Precision::Exact);
    assert!(!exact_doc.contains(&warning));
    assert!(!exact_doc.contains("tied"), "{exact_doc}");
    // Exactly, the second plane is met first.
    let s = solve_scene::<Exact>(&scene(toml)).unwrap();
    assert_eq!(s.first_hit.map(|r| r.object), Some(1));
    assert_eq!(s.t(s.first_hit.unwrap()).clone(), exact("1 - 1e-20"));
}

/// The scene figure's caption names the kinds of followed rays the figure draws, and no
/// other (#29: "en cyan les rayons réfractés" in a scene with no refraction). The mirror
/// example has a reflective floor and nothing transparent: reflected rays only. The glass
/// example's sphere reflects and refracts (transparency 1/2): both.
#[test]
fn the_scene_caption_names_only_the_followed_rays_drawn() {
    for lang in [raysteps::problem::Lang::Fr, raysteps::problem::Lang::En] {
        let t = raysteps::document::strings(lang, None).unwrap();
        let caption = |name: &str| {
            let text = raysteps::problem::EXAMPLES
                .iter()
                .find(|(n, _)| *n == name)
                .unwrap()
                .1;
            let input = raysteps::problem::Input::from_toml(text, "example.toml").unwrap();
            let options = raysteps::document::Options {
                lang: Some(lang),
                figure_file: Some("figure.png".to_owned()),
                figure_size: (64, 24),
                ..raysteps::document::Options::new(raysteps::document::Format::Markdown)
            };
            raysteps::document::render_input_text(&input, &options).unwrap()
        };
        let mirror = caption("mirror");
        assert!(mirror.contains(&t["scene_figure_reflected"]), "{mirror}");
        assert!(!mirror.contains(&t["scene_figure_refracted"]));
        assert!(!mirror.contains(&t["scene_figure_bounces"]));
        let glass = caption("glass");
        assert!(glass.contains(&t["scene_figure_bounces"]), "{glass}");
    }
}

/// A scene whose ray runs along its floor is solved (#29: it was refused as a whole): the
/// floor y = 0 seen edge-on is not hit, and the sphere at the origin is, at t = 4 (the ray
/// from (0, 0, −5) along z meets the unit sphere at z = −1). A triangle whose plane holds
/// the ray is likewise a miss with its reason.
#[test]
fn a_ray_along_the_floor_or_in_a_triangles_plane_is_a_miss_not_a_refusal() {
    use raysteps::problem::Lang::En;
    let toml = "[[objects]]\nshape = \"sphere\"\n[[objects]]\nshape = \"plane\"\n\
                [ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n";
    let scene = match raysteps::problem::Input::from_toml(toml, "floor.toml").unwrap() {
        raysteps::problem::Input::Scene(s) => *s,
        raysteps::problem::Input::Problem(_) => panic!("a scene"),
    };
    let s = raysteps::solve::scene::solve_scene::<raysteps::Exact>(&scene).unwrap();
    let first = s.first_hit.unwrap();
    assert_eq!(first.object, 0);
    assert_eq!(s.t(first).to_plain(), "4");
    assert!(s.objects[1].hits.is_empty());
    let triangle = raysteps::problem::Problem::from_toml(
        "[object]\nshape = \"triangle\"\nvertices = [[0, 1, 0], [-1, 0, 0], [1, 0, 0]]\n\
         [ray]\norigin = [-5, 0.5, 0]\ndirection = [1, 0, 0]\n",
        "triangle.toml",
    )
    .unwrap();
    let md = raysteps::document::render_text(
        &triangle,
        &raysteps::document::Options {
            lang: Some(En),
            figure: false,
            ..raysteps::document::Options::new(raysteps::document::Format::Markdown)
        },
    )
    .unwrap();
    let reason = say("triangle_in_plane", En).replace("BOOK", &say("book_md", En));
    assert!(md.contains(&reason), "{md}");
}

/// The scene's table of hits marks a rounded value with ≈, never "=" to a rounding (#39
/// sentence 6): in the example scene, the decimal column of t = 3 ± 2√10/5 is "≈ 1.735"
/// and "≈ 4.265", while 7/10, 3/2 and 6 are written as they are.
#[test]
fn the_scene_table_marks_rounded_values() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/scene.toml"))
        .unwrap();
    let input = raysteps::problem::Input::from_toml(&text, "scene.toml").unwrap();
    let options = raysteps::document::Options {
        lang: Some(raysteps::problem::Lang::En),
        figure: false,
        ..raysteps::document::Options::new(raysteps::document::Format::Markdown)
    };
    let md = raysteps::document::render_input_text(&input, &options).unwrap();
    let rows: Vec<&str> = md
        .lines()
        .filter(|l| l.starts_with("| ") && l.contains(". "))
        .collect();
    assert_eq!(rows.len(), 5, "{md}");
    for row in rows {
        let cells: Vec<&str> = row.split(" | ").collect();
        let (t, decimal) = (cells[1], cells[2]);
        assert_eq!(decimal.contains("\\approx"), t.contains("\\sqrt"), "{row}");
        assert!(!t.contains("\\approx"), "{row}");
    }
}
