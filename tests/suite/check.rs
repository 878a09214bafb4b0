//! Checking a student's answers: right answers pass, wrong ones fail with the expected
//! value, and each classic mistake — made here independently, with glam in f64 on the
//! slides' Situation A — gets its diagnosis.

use glam::{DMat4, DVec3};
use raysteps::class::check::check;
use raysteps::problem::Problem;

const SQRT10: f64 = 3.1622776601683795;

/// Situation A's pieces, in f64: Sc(3, 2, 1), Rz(45°), Tr(−3, 1, 0), r₀ = (3, 4, 0), v = (−2, −1, 0).
fn sc() -> DMat4 {
    DMat4::from_scale(DVec3::new(3.0, 2.0, 1.0))
}
fn rz(degrees: f64) -> DMat4 {
    DMat4::from_rotation_z(degrees.to_radians())
}
fn tr() -> DMat4 {
    DMat4::from_translation(DVec3::new(-3.0, 1.0, 0.0))
}
const R0: DVec3 = DVec3::new(3.0, 4.0, 0.0);
const V: DVec3 = DVec3::new(-2.0, -1.0, 0.0);

fn rows(m: DMat4) -> String {
    let r: Vec<String> = (0..4)
        .map(|i| {
            format!(
                "[{}, {}, {}, {}]",
                m.col(0)[i],
                m.col(1)[i],
                m.col(2)[i],
                m.col(3)[i]
            )
        })
        .collect();
    format!("[{}]", r.join(", "))
}

fn v3(v: DVec3) -> String {
    format!("[{}, {}, {}]", v.x, v.y, v.z)
}

fn diagnosis(answers: &str) -> Option<String> {
    let report = check(&Problem::situation_a(), answers, "answers.toml", 1e-3).unwrap();
    assert!(!report.all_correct(), "{answers}");
    report
        .steps
        .iter()
        .find(|s| !s.correct)
        .and_then(|s| s.diagnosis.first())
        .map(|m| m.key().to_owned())
}

#[test]
fn right_answers_pass_exactly_or_within_the_tolerance() {
    let answers = format!(
        "t = \"3 - 2*sqrt(10)/5\"\na = \"5/8\"\nb = -3.75\ndiscriminant = 2.5\npoint_world = {}\nnormal_world = [\"7*sqrt(2)/10\", 0.14142, 0]\n",
        v3(R0 + V * (3.0 - 2.0 * SQRT10 / 5.0))
    );
    let report = check(&Problem::situation_a(), &answers, "answers.toml", 1e-3).unwrap();
    assert!(report.all_correct(), "{report:?}");
    assert_eq!(report.steps.len(), 6);
}

#[test]
fn a_wrong_value_fails_with_the_expected_one() {
    // An exact expression must be exactly right; a decimal within 1e-3 relative.
    let report = check(
        &Problem::situation_a(),
        "t = \"3 - sqrt(10)/5\"\n",
        "a.toml",
        1e-3,
    )
    .unwrap();
    assert!(!report.steps[0].correct);
    assert_eq!(report.steps[0].expected, ["3 - 2*sqrt(10)/5"]);
    // t = 3 − 2√10/5 = 1.7350889…: 1.73 is 0.29 % off, wrong at 1e-3, right at 1e-2.
    let report = check(&Problem::situation_a(), "t = 1.73\n", "a.toml", 1e-3).unwrap();
    assert!(!report.steps[0].correct);
    let report = check(&Problem::situation_a(), "t = 1.73\n", "a.toml", 1e-2).unwrap();
    assert!(report.steps[0].correct);
    // 1.74 is the value correctly rounded to 3 significant figures: right; 1.7, rounded
    // correctly to 2, is "rounded too far"; "1,735" with a decimal comma is right.
    use raysteps::class::check::Verdict;
    let verdict = |answers: &str| {
        check(&Problem::situation_a(), answers, "a.toml", 1e-3)
            .unwrap()
            .steps[0]
            .verdict
    };
    assert_eq!(verdict("t = 1.74\n"), Verdict::Right);
    assert_eq!(verdict("t = 1.7\n"), Verdict::Rounded);
    assert_eq!(verdict("t = \"1,735\"\n"), Verdict::Right);
    assert_eq!(verdict("t = \"1.735\"\n"), Verdict::Right);
    assert_eq!(verdict("t = \"3 − 2√10/5\"\n"), Verdict::Right);
    assert_eq!(verdict("t = 1.75\n"), Verdict::Wrong);
    // Three figures written with a trailing zero: 0.990 is √2·7/10 = 0.98995 rounded.
    let report = check(
        &Problem::situation_a(),
        "normal_world = [0.990, 0.141, 0]\n",
        "a.toml",
        1e-3,
    )
    .unwrap();
    assert_eq!(report.steps[0].verdict, Verdict::Right);
}

#[test]
fn the_normal_carried_by_m_instead_of_its_inverse_transpose() {
    let m = tr() * rz(45.0) * sc();
    let r = (
        m.inverse().transform_point3(R0),
        m.inverse().transform_vector3(V),
    );
    let t = 3.0 - 2.0 * SQRT10 / 5.0;
    let n_object = r.0 + r.1 * t;
    let wrong = m.transform_vector3(n_object).normalize();
    let d = diagnosis(&format!("t = {t}\nnormal_world = {}\n", v3(wrong)));
    assert_eq!(d.as_deref(), Some("mistake_normal_not_inverse_transpose"));
}

#[test]
fn the_direction_normalised_in_object_space() {
    let m = tr() * rz(45.0) * sc();
    let (o, v) = (
        m.inverse().transform_point3(R0),
        m.inverse().transform_vector3(V).normalize(),
    );
    // The student's own quadratic with |v| = 1: t² + 2(o·v)t + o·o − 1 = 0.
    let (b, c) = (2.0 * o.dot(v), o.dot(o) - 1.0);
    let t = (-b - (b * b - 4.0 * c).sqrt()) / 2.0;
    let d = diagnosis(&format!("t = {t}\n"));
    assert_eq!(d.as_deref(), Some("mistake_direction_normalised"));
}

#[test]
fn the_product_in_the_wrong_order() {
    let d = diagnosis(&format!(
        "object_to_world = {}\n",
        rows(sc() * rz(45.0) * tr())
    ));
    assert_eq!(d.as_deref(), Some("mistake_wrong_order"));
}

#[test]
fn a_rotation_with_the_wrong_sign() {
    let d = diagnosis(&format!(
        "object_to_world = {}\n",
        rows(tr() * rz(-45.0) * sc())
    ));
    assert_eq!(d.as_deref(), Some("mistake_rotation_sign"));
}

#[test]
fn the_direction_transformed_as_a_point() {
    let inv = (tr() * rz(45.0) * sc()).inverse();
    let answers = format!(
        "ray_object = {{ origin = {}, direction = {} }}\n",
        v3(inv.transform_point3(R0)),
        v3(inv.transform_point3(V))
    );
    assert_eq!(
        diagnosis(&answers).as_deref(),
        Some("mistake_direction_as_point")
    );
}

#[test]
fn degrees_taken_as_radians() {
    let m = tr() * DMat4::from_rotation_z(45.0) * sc();
    let d = diagnosis(&format!("object_to_world = {}\n", rows(m)));
    assert_eq!(d.as_deref(), Some("mistake_degrees_as_radians"));
}

#[test]
fn bad_answers_files_name_the_place() {
    let e = check(
        &Problem::situation_a(),
        "t = 1\nnormal = [1, 0, 0]\n",
        "ans.toml",
        1e-3,
    )
    .unwrap_err();
    assert_eq!(
        e.to_string(),
        format!(
            "ans.toml:2:10: unknown step `normal`; the steps are {}",
            raysteps::class::check::steps(&Problem::situation_a().object.shape)
                .iter()
                .map(|s| s.name())
                .collect::<Vec<_>>()
                .join(", ")
        )
    );
    // A step written in a form it cannot have is that step's verdict, said with what to
    // write; the other steps are judged (t = 3 − 2√10/5 ≈ 1.73509 to 3 figures).
    let report = check(
        &Problem::situation_a(),
        "point_world = [1, 2]\nt = 1.74\nray_object = 3\n",
        "ans.toml",
        1e-3,
    )
    .unwrap();
    use raysteps::class::check::Verdict;
    let verdicts: Vec<_> = report
        .steps
        .iter()
        .map(|s| (s.step.name(), s.verdict, s.malformed.clone()))
        .collect();
    assert_eq!(
        verdicts,
        [
            (
                "ray_object",
                Verdict::Unreadable,
                Some("ray_object is { origin = [x, y, z], direction = [x, y, z] }".to_owned())
            ),
            ("t", Verdict::Right, None),
            (
                "point_world",
                Verdict::Unreadable,
                Some("point_world needs 3 numbers, found 2".to_owned())
            ),
        ]
    );
    // A decimal comma inside brackets makes two numbers of one: the advice says so.
    let report = check(
        &Problem::situation_a(),
        "point_world = [-0,470, 2,26, 0]\n",
        "ans.toml",
        1e-3,
    )
    .unwrap();
    let said = report.steps[0].malformed.as_deref().unwrap();
    assert!(
        said.starts_with("point_world needs 3 numbers, found 5: inside brackets a comma")
            && said.contains(r#"["-0,470", "2,26", 0]"#),
        "{said}"
    );
    // An unquoted decimal comma is not TOML: the line as it should be written.
    let e = check(&Problem::situation_a(), "b = -3,75\n", "ans.toml", 1e-3).unwrap_err();
    assert!(
        e.to_string().starts_with("ans.toml:1:")
            && e.to_string()
                .contains(r#"write the value in quotes, b = "-3,75""#),
        "{e}"
    );
    // An unreadable value is judged unreadable; the other steps are still judged.
    let report = check(
        &Problem::situation_a(),
        "t = \"3 -\"\na = \"5/8\"\n",
        "ans.toml",
        1e-3,
    )
    .unwrap();
    let verdicts: Vec<_> = report
        .steps
        .iter()
        .map(|s| (s.step.name(), s.verdict))
        .collect();
    assert_eq!(
        verdicts,
        [("a", Verdict::Right), ("t", Verdict::Unreadable)]
    );
    assert_eq!(report.steps[1].unreadable, ["3 -"]);
}

/// A ray that misses: "aucune" / "none" is the right answer for t, a number is wrong and
/// the report says the ray misses, in the problem's language.
#[test]
fn no_intersection_is_an_answer() {
    use raysteps::class::check::Verdict;
    use raysteps::problem::{EXAMPLES, Lang};
    let text = EXAMPLES.iter().find(|(n, _)| *n == "miss").unwrap().1;
    let problem = Problem::from_toml(text, "miss").unwrap();
    for none in ["aucune", "none", "Aucun"] {
        let report = check(&problem, &format!("t = \"{none}\"\n"), "a.toml", 1e-3).unwrap();
        assert_eq!(report.steps[0].verdict, Verdict::Right, "{none}");
    }
    let report = check(&problem, "t = 1.5\n", "a.toml", 1e-3).unwrap();
    assert_eq!(report.steps[0].verdict, Verdict::Wrong);
    assert!(report.steps[0].expected.is_empty());
    let t = raysteps::document::strings(Lang::Fr, None).unwrap();
    let text = report.to_text(&t, "a.toml", true);
    assert!(text.contains("le rayon ne touche pas l'objet"), "{text}");
    // Held back, the miss is not given away either: the step is only wrong.
    let text = report.to_text(&t, "a.toml", false);
    assert!(!text.contains("ne touche pas"), "{text}");
    assert!(text.contains(&t["check_reveal_hint"]), "{text}");
    // And on a problem with a hit, "none" is wrong.
    let report = check(&Problem::situation_a(), "t = \"none\"\n", "a.toml", 1e-3).unwrap();
    assert_eq!(report.steps[0].verdict, Verdict::Wrong);
}

/// Situation A in object space, by glam: the ray (o, d) and the quadratic's A, B, C.
fn situation_a_object(origin: DVec3) -> (DMat4, DVec3, DVec3, f64, f64, f64) {
    let m = tr() * rz(45.0) * sc();
    let (o, d) = (
        m.inverse().transform_point3(origin),
        m.inverse().transform_vector3(V),
    );
    (m, o, d, d.dot(d), 2.0 * o.dot(d), o.dot(o) - 1.0)
}

fn diagnosis_on(problem: &Problem, answers: &str) -> Option<String> {
    let report = check(problem, answers, "answers.toml", 1e-3).unwrap();
    assert!(!report.all_correct(), "{answers}");
    let wrong: Vec<_> = report.steps.iter().filter(|s| !s.correct).collect();
    assert_eq!(wrong.len(), 1, "{report:?}");
    wrong[0].diagnosis.first().map(|m| m.key().to_owned())
}

/// The slides' Situation A with the ray starting at (−2, 1, 0), inside the ellipsoid but
/// off its centre (at the centre B = 0 and its sign would not show): one root behind.
fn from_inside() -> Problem {
    let mut text = raysteps::problem::EXAMPLES
        .iter()
        .find(|(n, _)| *n == "situation-a")
        .unwrap()
        .1
        .to_owned();
    text = text.replace("origin = [3, 4, 0]", "origin = [-2, 1, 0]");
    assert!(text.contains("origin = [-2, 1, 0]"));
    Problem::from_toml(&text, "inside.toml").unwrap()
}

#[test]
fn the_sign_of_b() {
    let (_, _, _, _, b, _) = situation_a_object(R0);
    let d = diagnosis(&format!("b = {}\n", -b));
    assert_eq!(d.as_deref(), Some("mistake_sign_of_b"));
    // From inside: roots t₁ < 0 < t₂; with −B they are −t₂ < 0 < −t₁, and the
    // student takes −t₁.
    let (_, _, _, a, b, c) = situation_a_object(DVec3::new(-2.0, 1.0, 0.0));
    let t1 = (-b - (b * b - 4.0 * a * c).sqrt()) / (2.0 * a);
    assert!(t1 < 0.0);
    let d = diagnosis_on(&from_inside(), &format!("t = {}\n", -t1));
    assert_eq!(d.as_deref(), Some("mistake_sign_of_b"));
}

#[test]
fn the_second_root_and_a_negative_root() {
    let (m, o, dir, a, b, c) = situation_a_object(R0);
    let t2 = (-b + (b * b - 4.0 * a * c).sqrt()) / (2.0 * a);
    assert_eq!(
        diagnosis(&format!("t = {t2}\n")).as_deref(),
        Some("mistake_second_root")
    );
    // The point and normal of the second root are that mistake too.
    let p = o + dir * t2;
    let n = m.inverse().transpose().transform_vector3(p).normalize();
    assert_eq!(
        diagnosis(&format!("point_world = {}\n", v3(R0 + V * t2))).as_deref(),
        Some("mistake_second_root")
    );
    // Situation A's ray passes through the centre (−3, 1, 0) at t = 3: the two normals are
    // opposite, and the second root's normal is also the first one flipped. Both are named.
    let report = check(
        &Problem::situation_a(),
        &format!("normal_world = {}\n", v3(n)),
        "a.toml",
        1e-3,
    )
    .unwrap();
    let named: Vec<&str> = report.steps[0].diagnosis.iter().map(|m| m.key()).collect();
    assert_eq!(named, ["mistake_normal_flipped", "mistake_second_root"]);
    let (_, _, _, a, b, c) = situation_a_object(DVec3::new(-2.0, 1.0, 0.0));
    let t1 = (-b - (b * b - 4.0 * a * c).sqrt()) / (2.0 * a);
    let d = diagnosis_on(&from_inside(), &format!("t = {t1}\n"));
    assert_eq!(d.as_deref(), Some("mistake_negative_root"));
}

#[test]
fn the_world_normal_unnormalised_flipped_or_left_in_object_space() {
    let (m, o, dir, a, b, c) = situation_a_object(R0);
    let t = (-b - (b * b - 4.0 * a * c).sqrt()) / (2.0 * a);
    let n_object = o + dir * t;
    let raw = m.inverse().transpose().transform_vector3(n_object);
    let cases = [
        (raw, "mistake_normal_not_normalised"),
        (-raw.normalize(), "mistake_normal_flipped"),
        (n_object, "mistake_object_normal_as_world"),
    ];
    for (given, key) in cases {
        let d = diagnosis(&format!("normal_world = {}\n", v3(given)));
        assert_eq!(d.as_deref(), Some(key), "{given}");
    }
    let d = diagnosis(&format!("normal_object = {}\n", v3(-n_object)));
    assert_eq!(d.as_deref(), Some("mistake_normal_flipped"));
}

#[test]
fn the_direction_normalised_in_world_space() {
    // With u = v/|v| = v/√5 the same point is reached at t·√5.
    let (_, _, _, a, b, c) = situation_a_object(R0);
    let t = (-b - (b * b - 4.0 * a * c).sqrt()) / (2.0 * a);
    let d = diagnosis(&format!("t = {}\n", t * 5f64.sqrt()));
    assert_eq!(d.as_deref(), Some("mistake_world_direction_normalised"));
    // Its quadratic: A = |M⁻¹u|² = A/5.
    let d = diagnosis(&format!("a = {}\n", a / 5.0));
    assert_eq!(d.as_deref(), Some("mistake_world_direction_normalised"));
}

/// A diagnosis is named only for the step whose value the mistake reproduces: the slides'
/// M·n normal given as t is wrong, with no diagnosis.
#[test]
fn no_diagnosis_for_another_step() {
    let (m, o, dir, a, b, c) = situation_a_object(R0);
    let t = (-b - (b * b - 4.0 * a * c).sqrt()) / (2.0 * a);
    let slides = m.transform_vector3(o + dir * t).normalize();
    assert_eq!(diagnosis(&format!("t = {}\n", slides.x)), None);
    assert_eq!(diagnosis("t = 2.5\n"), None);
}

/// A mistake takes its shape's words: on a cube the second hit is the exit, not a root.
#[test]
fn a_cube_says_exit_not_second_root() {
    use raysteps::problem::{EXAMPLES, Lang};
    let text = EXAMPLES.iter().find(|(n, _)| *n == "cube").unwrap().1;
    let problem = Problem::from_toml(text, "cube").unwrap();
    // The cube example: the ray enters at t = 3/8 and leaves at t = 7/8 (worked by hand
    // in tests/shapes.rs's terms: x = −5/2 + 4t in [−1, 1] for 3/8 ≤ t ≤ 7/8).
    let report = check(&problem, "t = 0.875\n", "a.toml", 1e-3).unwrap();
    let named: Vec<&str> = report.steps[0].diagnosis.iter().map(|m| m.key()).collect();
    assert_eq!(named, ["mistake_second_root"]);
    let t = raysteps::document::strings(Lang::Fr, None).unwrap();
    let out = report.to_text(&t, "a.toml", false);
    assert!(out.contains("c'est la sortie du cube"), "{out}");
    assert!(!out.contains("seconde racine"), "{out}");
}

// ------------------------------------------------------------------ scenes

mod scenes {
    use crate::common::check_scene;
    use raysteps::class::check::{Judging, Mistake, Report, Step, Verdict};
    use raysteps::problem::{Input, Lang, Scene};

    fn scene(toml: &str) -> Scene {
        match Input::from_toml(toml, "scene.toml").unwrap() {
            Input::Scene(s) => *s,
            Input::Problem(_) => unreachable!(),
        }
    }

    fn check(scene_toml: &str, answers: &str) -> Report {
        check_scene(
            &scene(scene_toml),
            answers,
            "answers.toml",
            Judging::default(),
            Lang::En,
        )
        .unwrap()
    }

    fn result(r: &Report, step: Step, object: Option<usize>) -> (Verdict, Vec<Mistake>) {
        let s = r
            .steps
            .iter()
            .find(|s| {
                s.step == step
                    && s.of
                        == object.map_or(raysteps::class::check::Of::Problem, |k| {
                            raysteps::class::check::Of::Object(k)
                        })
            })
            .unwrap();
        (s.verdict, s.diagnosis.clone())
    }

    /// A big sphere (radius 4, centre (0, 0, 8)) met first at t = 4, and a small one
    /// nearer the origin (centre (0, 1/2, 6)) met later, at t = 6 − √3/2 ≈ 5.134 (from
    /// (t − 6)² + 1/4 = 1), along the z axis from the origin.
    const NEAR_CENTRE: &str = "[[objects]]\nshape = \"sphere\"\nscale = 4\ntranslate = [0, 0, 8]\n\
        [[objects]]\nshape = \"sphere\"\ntranslate = [0, 0.5, 6]\n\
        [ray]\norigin = [0, 0, 0]\ndirection = [0, 0, 1]\n";

    #[test]
    fn the_right_scene_answers_are_right() {
        let r = check(
            NEAR_CENTRE,
            "first_hit = 1\nt = 4\npoint_world = [0, 0, 4]\nnormal_world = [0, 0, -1]\n\
             [objects.2]\nt = \"6 - √3/2\"\nhit = true\n",
        );
        assert!(r.all_correct(), "{r:?}");
        assert_eq!(r.steps.len(), 6);
        assert_eq!(result(&r, Step::T, Some(2)).0, Verdict::Right);
    }

    #[test]
    fn the_object_nearest_the_origin_is_not_the_one_seen() {
        let r = check(NEAR_CENTRE, "first_hit = 2\nt = 5.134\n");
        let (v, why) = result(&r, Step::FirstHit, None);
        assert_eq!(v, Verdict::Wrong);
        assert!(why.contains(&Mistake::NearestCentre), "{why:?}");
        let (v, why) = result(&r, Step::T, None);
        assert_eq!(v, Verdict::Wrong);
        assert!(why.contains(&Mistake::NearestCentre), "{why:?}");
        assert!(why.contains(&Mistake::OtherObject), "{why:?}");
    }

    /// From (0, 0, 3) along z: the sphere at the origin is met at t = −4 and −2 (behind),
    /// the sphere at (0, 0, 6) at t = 2 and 4.
    const BEHIND: &str = "[[objects]]\nshape = \"sphere\"\n[[objects]]\nshape = \"sphere\"\ntranslate = [0, 0, 6]\n\
        [ray]\norigin = [0, 0, 3]\ndirection = [0, 0, 1]\n";

    #[test]
    fn the_smallest_t_of_the_scene_is_kept_although_negative() {
        let r = check(BEHIND, "first_hit = 1\nt = -4\n");
        assert_eq!(
            result(&r, Step::FirstHit, None),
            (Verdict::Wrong, vec![Mistake::SceneNegativeRoot])
        );
        assert_eq!(
            result(&r, Step::T, None),
            (Verdict::Wrong, vec![Mistake::SceneNegativeRoot])
        );
        let right = check(BEHIND, "first_hit = 2\nt = 2\n[objects.1]\nhit = false\n");
        assert!(right.all_correct(), "{right:?}");
    }

    #[test]
    fn a_ray_that_sees_nothing_has_no_first_hit() {
        let away = BEHIND.replace("direction = [0, 0, 1]", "direction = [0, 1, 0]");
        let r = check(&away, "first_hit = \"none\"\nt = \"none\"\n");
        assert!(r.all_correct(), "{r:?}");
        let r = check(&away, "first_hit = 1\n");
        assert_eq!(result(&r, Step::FirstHit, None).0, Verdict::Wrong);
    }

    #[test]
    fn an_object_number_out_of_the_scene_is_refused_at_its_place() {
        let e = check_scene(
            &scene(BEHIND),
            "t = 2\n[objects.3]\nt = 1\n",
            "answers.toml",
            Judging::default(),
            Lang::En,
        )
        .unwrap_err();
        assert!(e.message.contains("from 1 to 2"), "{}", e.message);
        assert_eq!(e.place.map(|p| p.line), Some(2));
    }
}

/// Every mistake's explanation fits the shape it is said about (#29: a cylinder's checker
/// said "the sphere's outward normal at P is P itself"): for every shape and every
/// mistake, in both languages, the text names no other shape.
#[test]
fn every_mistake_text_fits_its_shape() {
    use raysteps::class::check::mistake::{Mistake, mistake_text};
    let nouns = |lang: raysteps::problem::Lang| -> Vec<(&str, &str)> {
        match lang {
            raysteps::problem::Lang::Fr => vec![
                ("sphere", "sphère"),
                ("cube", "cube"),
                ("cylinder", "cylindre"),
                ("cone", "cône"),
                ("plane", "plan"),
                ("triangle", "triangle"),
            ],
            raysteps::problem::Lang::En => vec![
                ("sphere", "sphere"),
                ("cube", "cube"),
                ("cylinder", "cylinder"),
                ("cone", "cone"),
                ("plane", "plane"),
                ("triangle", "triangle"),
            ],
        }
    };
    for lang in [raysteps::problem::Lang::Fr, raysteps::problem::Lang::En] {
        let t = raysteps::document::strings(lang, None).unwrap();
        for entry in raysteps::geometry::shape::SHAPES {
            for mistake in Mistake::ALL {
                // The slips of a triangle's u, v and of a mesh's numbering are made only on
                // those shapes (their steps are asked only there).
                let made_on: &[&str] = match mistake {
                    Mistake::TriangleFromZero => &["mesh"],
                    Mistake::BarycentricSwapped => &["triangle", "mesh"],
                    Mistake::CWithoutMinusOne => &["sphere"],
                    _ => &[],
                };
                if !made_on.is_empty() && !made_on.contains(&entry.name) {
                    continue;
                }
                let text = mistake_text(&t, mistake, entry.name);
                let words: Vec<String> = text
                    .split(|c: char| !c.is_alphanumeric())
                    .map(str::to_lowercase)
                    .collect();
                for (shape, noun) in nouns(lang) {
                    // A mesh is made of triangles: its texts may name them.
                    let its_own =
                        shape == entry.name || (entry.name == "mesh" && shape == "triangle");
                    if !its_own {
                        assert!(
                            !words.iter().any(|w| w == noun),
                            "{lang:?} {}: {:?} names the {shape}: {text}",
                            entry.name,
                            mistake
                        );
                    }
                }
            }
        }
    }
}

/// A value negligible at the student's precision is right (#30): in the lit example the
/// first light's specular term is (r·e)^200 ≈ 1,83·10⁻⁹ in each channel (the JSON's own
/// value), which a student writes 0, exact or decimal; it was judged wrong and blamed on
/// shadow acne. A colour channel is on the scale of 1: 0 is within 10⁻³ of it. A wrong
/// value, 0,5, stays wrong.
#[test]
fn a_colour_negligible_at_the_students_precision_is_right() {
    let lit = raysteps::problem::EXAMPLES
        .iter()
        .find(|(n, _)| *n == "lit")
        .unwrap()
        .1;
    let input = raysteps::problem::Input::from_toml(lit, "lit.toml").unwrap();
    let judging = raysteps::class::check::Judging::default();
    for (answer, right) in [
        ("[0, 0, 0]", true),
        ("[\"0,000\", \"0,000\", \"0,000\"]", true),
        ("[0.5, 0, 0]", false),
    ] {
        let text = format!("[shading.lights.0]\nspecular = {answer}\n");
        let report = raysteps::class::check::check_input(
            &input,
            &text,
            "answers.toml",
            judging,
            raysteps::problem::Lang::Fr,
        )
        .unwrap();
        assert_eq!(report.all_correct(), right, "{answer}: {report:?}");
    }
}

/// Errors carried forward within each object of a scene (#30), as in a one-object problem:
/// the example scene's sphere B (a unit sphere moved by (1, 2.5, 0)) meets the ray in
/// object space from (2, 1.5, 0) along (−2, −1, 0): A = 5, B = −11, C = 21/4, Δ = 16,
/// t = 7/10. A student who wrote C = 5,5 and went on correctly has, by hand,
/// Δ = 121 − 110 = 11 and t = (11 − √11)/10 ≈ 0,7683: wrong, and consistent with their own
/// steps; the scene's own t, the visible hit's, is judged on its own.
#[test]
fn a_scenes_object_carries_errors_forward_like_a_problem() {
    let text = std::fs::read_to_string("examples/scene.toml").unwrap();
    let input = raysteps::problem::Input::from_toml(&text, "scene.toml").unwrap();
    let report = raysteps::class::check::check_input(
        &input,
        "t = 0.7683\n[objects.2]\na = 5\nb = -11\nc = 5.5\ndiscriminant = 11\nt = 0.7683\n",
        "answers.toml",
        raysteps::class::check::Judging::default(),
        raysteps::problem::Lang::En,
    )
    .unwrap();
    let json = serde_json::to_value(&report).unwrap();
    let step = |name: &str, object: Option<u64>| {
        json["steps"]
            .as_array()
            .unwrap()
            .iter()
            .find(|s| s["step"] == name && s["object"].as_u64() == object)
            .unwrap_or_else(|| panic!("{name} {object:?} in {json}"))
            .clone()
    };
    let consistent = |s: &serde_json::Value| -> Vec<String> {
        s["consistent_with"]
            .as_array()
            .map(|a| a.iter().map(|x| x.as_str().unwrap().to_owned()).collect())
            .unwrap_or_default()
    };
    assert_eq!(step("a", Some(2))["verdict"], "right");
    assert_eq!(step("c", Some(2))["verdict"], "wrong");
    assert_eq!(consistent(&step("discriminant", Some(2))), ["a", "b", "c"]);
    assert_eq!(consistent(&step("t", Some(2))), ["a", "b", "discriminant"]);
    assert_eq!(step("t", Some(2))["verdict"], "wrong");
    // The scene's t is the visible hit's (sphere B's 7/10): wrong, with nothing carried.
    assert_eq!(step("t", None)["verdict"], "wrong");
    assert!(consistent(&step("t", None)).is_empty());
    // The scene's point from the student's own t along the world ray: with t = 1,735
    // (the ellipsoid's, another object's), (3, 4, 0) + 1,735·(−2, −1, 0) = (−0,470 ;
    // 2,265 ; 0), wrong (the visible point is (8/5, 33/10, 0)) and consistent with t.
    let report = raysteps::class::check::check_input(
        &input,
        "t = 1.735\npoint_world = [-0.470, 2.265, 0]\n",
        "answers.toml",
        raysteps::class::check::Judging::default(),
        raysteps::problem::Lang::En,
    )
    .unwrap();
    let json = serde_json::to_value(&report).unwrap();
    let point = json["steps"]
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s["step"] == "point_world")
        .unwrap();
    assert_eq!(point["verdict"], "wrong");
    assert_eq!(point["consistent_with"], serde_json::json!(["t"]));
    assert_eq!(json["consistent"], 1);
    // The visible hit from the student's own objects' t's: with 1,735, 1,9 (sphere B's
    // wrong) and 6, their smallest is the ellipsoid's 1,735, so their scene t = 1,735 and
    // first hit 1 are wrong but consistent with them — and name no slip of their own
    // ("another object's t" would blame the scene's step, where the error is sphere B's).
    let report = raysteps::class::check::check_input(
        &input,
        "t = 1.735\nfirst_hit = 1\n[objects.1]\nt = 1.735\n[objects.2]\nt = 1.9\n[objects.3]\nt = 6\n",
        "answers.toml",
        raysteps::class::check::Judging::default(),
        raysteps::problem::Lang::En,
    )
    .unwrap();
    let json = serde_json::to_value(&report).unwrap();
    let all = serde_json::json!(["objects.1.t", "objects.2.t", "objects.3.t"]);
    for name in ["t", "first_hit"] {
        let s = json["steps"]
            .as_array()
            .unwrap()
            .iter()
            .find(|s| s["step"] == name && s["object"].is_null())
            .unwrap();
        assert_eq!(s["verdict"], "wrong", "{s}");
        assert_eq!(s["consistent_with"], all, "{s}");
        assert_eq!(s["diagnosis"], serde_json::json!([]), "{s}");
    }
}

/// Errors carried forward (#30), on Situation A (A = 5/8, B = −15/4, C = 37/8, Δ = 5/2):
/// a student who found C = 4,5 and went on correctly has, by hand, Δ = 225/16 − 4·(5/8)·4,5
/// = 2,8125, t = (15/4 − √2,8125)/(5/4) ≈ 1,658, and the world point
/// (3, 4, 0) + t·(−2, −1, 0) ≈ (−0,3167 ; 2,342 ; 0). Each is wrong, and consistent with
/// the student's own earlier steps; a t that follows from nothing they wrote is not.
#[test]
fn a_later_step_is_judged_against_the_students_own_earlier_values() {
    let problem = Problem::situation_a();
    let input = raysteps::problem::Input::Problem(Box::new(problem));
    let judging = raysteps::class::check::Judging::default();
    let judge = |text: &str| {
        raysteps::class::check::check_input(
            &input,
            text,
            "answers.toml",
            judging,
            raysteps::problem::Lang::Fr,
        )
        .unwrap()
    };
    let report = judge(
        "a = \"5/8\"\nb = -3.75\nc = 4.5\ndiscriminant = 2.8125\nt = 1.658\n\
         point_world = [-0.3167, 2.342, 0]\n",
    );
    let json = serde_json::to_value(&report).unwrap();
    let consistent = |step: &str| -> Vec<String> {
        json["steps"]
            .as_array()
            .unwrap()
            .iter()
            .find(|s| s["step"] == step)
            .unwrap()["consistent_with"]
            .as_array()
            .map(|a| a.iter().map(|x| x.as_str().unwrap().to_owned()).collect())
            .unwrap_or_default()
    };
    assert_eq!(consistent("c"), Vec::<String>::new());
    assert_eq!(consistent("discriminant"), ["a", "b", "c"]);
    assert_eq!(consistent("t"), ["a", "b", "discriminant"]);
    assert_eq!(consistent("point_world"), ["t"]);
    // The mark counts them: Δ, t and the point are wrong and consistent.
    assert_eq!(json["consistent"], 3);
    for s in json["steps"].as_array().unwrap() {
        if s["step"] != "a" && s["step"] != "b" {
            assert_eq!(s["verdict"], "wrong", "{s}");
        }
    }
    // 1,9 follows from no quadratic the student wrote: not consistent.
    let report = judge("a = \"5/8\"\nb = -3.75\nc = 4.5\nt = 1.9\n");
    let json = serde_json::to_value(&report).unwrap();
    let t = json["steps"]
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s["step"] == "t")
        .unwrap();
    assert!(t.get("consistent_with").is_none(), "{t}");
}

/// The normals carried forward (#30), on Situation A, worked by hand: the unit sphere's
/// object-space normal at a point is the point normalised, so a wrong point (0,6 ; 0,8 ; 0)
/// with the normal (0,6 ; 0,8 ; 0) is wrong but consistent with it; the world normal is
/// normalise(Wᵀ·n) with W = M(world→object)'s linear part = Sc⁻¹·Rz(−45°), rows
/// (√2/6, √2/6, 0), (−√2/4, √2/4, 0), (0, 0, 1): from a wrong n_o = (1, 0, 0), Wᵀ·n_o =
/// (√2/6, √2/6, 0), normalised (0,7071 ; 0,7071 ; 0), consistent; (0, 1, 0) is not.
#[test]
fn the_normals_are_judged_against_the_students_own_point_and_normal() {
    let input = raysteps::problem::Input::Problem(Box::new(Problem::situation_a()));
    let judge = |text: &str| {
        let report = raysteps::class::check::check_input(
            &input,
            text,
            "answers.toml",
            raysteps::class::check::Judging::default(),
            raysteps::problem::Lang::Fr,
        )
        .unwrap();
        serde_json::to_value(&report).unwrap()
    };
    let consistent = |json: &serde_json::Value, step: &str| -> (String, Vec<String>) {
        let s = json["steps"]
            .as_array()
            .unwrap()
            .iter()
            .find(|s| s["step"] == step)
            .unwrap();
        (
            s["verdict"].as_str().unwrap().to_owned(),
            s["consistent_with"]
                .as_array()
                .map(|a| a.iter().map(|x| x.as_str().unwrap().to_owned()).collect())
                .unwrap_or_default(),
        )
    };
    let json = judge(
        "point_object = [0.6, 0.8, 0]
normal_object = [0.6, 0.8, 0]
",
    );
    assert_eq!(
        consistent(&json, "normal_object"),
        ("wrong".to_owned(), vec!["point_object".to_owned()])
    );
    let json = judge(
        "normal_object = [1, 0, 0]
normal_world = [0.7071, 0.7071, 0]
",
    );
    assert_eq!(
        consistent(&json, "normal_world"),
        ("wrong".to_owned(), vec!["normal_object".to_owned()])
    );
    let json = judge(
        "normal_object = [1, 0, 0]
normal_world = [0, 1, 0]
",
    );
    assert_eq!(
        consistent(&json, "normal_world"),
        ("wrong".to_owned(), Vec::new())
    );
}

/// The visible object answered by its name, as the statement writes it (#30): the camera
/// example's objects are "sphère", "petite sphère" and "sol", and the pixel's ray sees the
/// sphère first (its t = 2√5 is the smallest, by the example's own file: the floor's is
/// 5√5/2). A name is read as the object's number, whatever its case.
#[test]
fn the_visible_object_may_be_answered_by_its_name() {
    let camera = raysteps::problem::EXAMPLES
        .iter()
        .find(|(n, _)| *n == "camera")
        .unwrap()
        .1;
    let input = raysteps::problem::Input::from_toml(camera, "camera.toml").unwrap();
    let judging = raysteps::class::check::Judging::default();
    for (answer, right) in [
        ("\"Sphère\"", true),
        ("\"1. sphère\"", true),
        ("1", true),
        ("\"sol\"", false),
    ] {
        let report = raysteps::class::check::check_input(
            &input,
            &format!("first_hit = {answer}\n"),
            "answers.toml",
            judging,
            raysteps::problem::Lang::Fr,
        )
        .unwrap();
        assert_eq!(report.all_correct(), right, "{answer}: {report:?}");
    }
}

/// A unit after a number is read past and said (#30): Situation A's t ≈ 1,735 typed
/// "1,735 s" is right, with a note; the point typed in one string with "cm" after each
/// number is right; JSON names the units. A word of the syntax or an answer word is no
/// unit ("sqrt(2)", "aucune intersection").
#[test]
fn a_unit_after_a_number_is_read_past_and_said() {
    use raysteps::class::check::answer::unit_of;
    let input = raysteps::problem::Input::from(Problem::situation_a());
    let report = raysteps::class::check::check_input(
        &input,
        "t = \"1,735 s\"\npoint_world = \"(-0,470 cm ; 2,265 cm ; 0 cm)\"\n",
        "answers.toml",
        raysteps::class::check::Judging::default(),
        raysteps::problem::Lang::En,
    )
    .unwrap();
    assert!(report.all_correct(), "{report:?}");
    let json = serde_json::to_value(&report).unwrap();
    assert_eq!(json["steps"][0]["units"], serde_json::json!(["s"]));
    assert_eq!(
        json["steps"][1]["units"],
        serde_json::json!(["cm", "cm", "cm"])
    );
    let t = raysteps::document::strings(raysteps::problem::Lang::En, None).unwrap();
    let text = report.to_text(&t, "answers.toml", false);
    assert!(text.contains("the unit “s” is not expected"), "{text}");
    assert!(text.contains("the unit “cm” is not expected"), "{text}");
    assert_eq!(unit_of("1,735 s"), Some(("1,735".into(), "s".into())));
    assert_eq!(unit_of("4,26u"), Some(("4,26".into(), "u".into())));
    assert_eq!(unit_of("sqrt(2)"), None);
    assert_eq!(unit_of("aucune intersection"), None);
    assert_eq!(unit_of("1.735"), None);
    assert_eq!(unit_of("3 - 2√10/5"), None);
}
