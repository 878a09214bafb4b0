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
        .and_then(|s| s.diagnosis)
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
            raysteps::class::check::steps(&Problem::situation_a().shape)
                .iter()
                .map(|s| s.name())
                .collect::<Vec<_>>()
                .join(", ")
        )
    );
    let e = check(
        &Problem::situation_a(),
        "point_world = [1, 2]\n",
        "ans.toml",
        1e-3,
    )
    .unwrap_err();
    assert!(
        e.to_string()
            .starts_with("ans.toml:1:15: point_world needs 3 numbers, found 2"),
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
    use raysteps::class::check::Verdict;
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
    let text = report.to_text(&t, Lang::Fr, "a.toml");
    assert!(text.contains("le rayon ne touche pas l'objet"), "{text}");
    // And on a problem with a hit, "none" is wrong.
    let report = check(&Problem::situation_a(), "t = \"none\"\n", "a.toml", 1e-3).unwrap();
    assert_eq!(report.steps[0].verdict, Verdict::Wrong);
}
