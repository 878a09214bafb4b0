//! The Moodle quiz read as Moodle reads it: `tests/page/cloze.mjs` ports the cloze
//! parser of Moodle's multianswer question type (its ANSWER_REGEX and
//! NUMERICAL_ALTERNATIVE_REGEX), and every field is checked against glam's f64 answer of
//! its variant: the right value first with a margin that is never zero, the slides' M·n
//! normal offered as a mistake with its feedback wherever it differs, the feedback text
//! intact through Moodle's escaping, the question in French without identity factors.

use crate::common;

use std::path::{Path, PathBuf};
use std::process::Command;

use glam::{DMat4, DVec3};
use serde_json::Value;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A number of a variant file: an integer, or a fraction "-1/2".
fn number(v: &toml::Value) -> f64 {
    match v {
        toml::Value::Integer(i) => *i as f64,
        toml::Value::Float(f) => *f,
        toml::Value::String(s) => match s.split_once('/') {
            Some((n, d)) => n.trim().parse::<f64>().unwrap() / d.trim().parse::<f64>().unwrap(),
            None => s.parse().unwrap(),
        },
        other => panic!("{other}"),
    }
}

fn vec3(v: &toml::Value) -> DVec3 {
    let a = v.as_array().unwrap();
    DVec3::new(number(&a[0]), number(&a[1]), number(&a[2]))
}

/// glam's answer for a variant: t, the world point, the world normal, and the slides'
/// normal M·n normalised.
fn glam_answer(file: &Path) -> Option<(f64, DVec3, DVec3, DVec3)> {
    let v: toml::Value = toml::from_str(&std::fs::read_to_string(file).unwrap()).unwrap();
    let object = &v["object"];
    let angles = vec3(&object["rotate"]);
    let m = DMat4::from_translation(vec3(&object["translate"]))
        * DMat4::from_rotation_z(angles.z.to_radians())
        * DMat4::from_rotation_y(angles.y.to_radians())
        * DMat4::from_rotation_x(angles.x.to_radians())
        * DMat4::from_scale(vec3(&object["scale"]));
    let (r0, dir) = (vec3(&v["ray"]["origin"]), vec3(&v["ray"]["direction"]));
    let inverse = m.inverse();
    let (o, d) = (inverse.transform_point3(r0), inverse.transform_vector3(dir));
    let (a, b, c) = (d.dot(d), 2.0 * o.dot(d), o.dot(o) - 1.0);
    let delta = b * b - 4.0 * a * c;
    if delta < 0.0 {
        return None;
    }
    let roots = [
        (-b - delta.sqrt()) / (2.0 * a),
        (-b + delta.sqrt()) / (2.0 * a),
    ];
    let t = roots.into_iter().find(|t| *t > 1e-12)?;
    let n_object = o + d * t;
    let normal = inverse.transpose().transform_vector3(n_object).normalize();
    let slides = m.transform_vector3(n_object).normalize();
    Some((t, r0 + dir * t, normal, slides))
}

/// Agreement with glam: within 1e-6, for a tangent variant's double root comes out of
/// glam's √Δ of a Δ that rounding left at about 1e-15 instead of 0 (t = 5 ± 3e-8).
fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-6 * a.abs().max(b.abs()).max(1.0)
}

/// The quiz's questions, as Moodle's parser reads them.
fn parse(quiz: &Path) -> Vec<Value> {
    let out = Command::new("node")
        .arg(root().join("tests/page/cloze.mjs"))
        .arg(quiz)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice::<Value>(&out.stdout)
        .unwrap()
        .as_array()
        .unwrap()
        .clone()
}

fn f(v: &Value) -> f64 {
    v.as_str().unwrap().parse().unwrap()
}

#[test]
fn every_field_is_read_by_moodle_as_meant() {
    if !common::tool("node") {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    // A teacher's catalogue whose sentences hold every character the cloze syntax or
    // Moodle's decoding would read.
    let templates = dir.path().join("templates");
    std::fs::create_dir_all(templates.join("strings")).unwrap();
    let catalogue = raysteps::document::template_files()
        .into_iter()
        .find(|(f, _)| f == "strings/fr.toml")
        .unwrap()
        .1;
    let hostile = r#"juste } # ~ \ " <b> &amp; {1:NUMERICAL:=9}"#;
    let catalogue = catalogue
        .replace(
            "check_correct = \"juste\"",
            &format!("check_correct = {}", toml::Value::from(hostile)),
        )
        .replace(
            "mistake_normal_not_inverse_transpose = \"",
            "mistake_normal_not_inverse_transpose = \"M·n } ~ # \\\\ ; ",
        );
    assert!(catalogue.contains("juste } #"));
    std::fs::write(templates.join("strings/fr.toml"), catalogue).unwrap();
    let out = dir.path().join("quiz");
    let status = crate::common::raysteps_command()
        .args([
            "variants", "--count", "12", "--seed", "5", "--format", "moodle",
        ])
        .arg(root().join("examples/variants-template.toml"))
        .arg("-o")
        .arg(&out)
        .arg("--templates")
        .arg(&templates)
        .status()
        .unwrap();
    assert!(status.success());
    let questions = parse(&out.join("quiz.xml"));
    assert_eq!(questions.len(), 12);
    let mut slides_offered = 0;
    for (k, q) in questions.iter().enumerate() {
        let (t, point, normal, slides) =
            glam_answer(&out.join(format!("variant-{:02}.toml", k + 1))).expect("a hit");
        let text = q["text"].as_str().unwrap();
        assert!(text.starts_with("<p>Une sphère unitaire"), "{text}");
        assert!(
            !text.contains("(0°)") && !text.contains("Sc(1, 1, 1)"),
            "{text}"
        );
        // Nothing but the fields read as fields: the rest has no brace left.
        let rest = (1..=7).fold(text.to_owned(), |s, n| s.replace(&format!("{{#{n}}}"), ""));
        assert!(!rest.contains('{') && !rest.contains('}'), "{rest}");
        let fields = q["fields"].as_array().unwrap();
        assert_eq!(fields.len(), 7, "{q}");
        let expected = [t, point.x, point.y, point.z, normal.x, normal.y, normal.z];
        for (n, (field, want)) in fields.iter().zip(expected).enumerate() {
            assert_eq!(field["type"], "numerical");
            let answers = field["answers"].as_array().unwrap();
            let right = &answers[0];
            assert_eq!(right["fraction"], 1);
            assert!(close(f(&right["answer"]), want), "{right} vs {want}");
            assert_eq!(
                right["feedback"].as_str().unwrap(),
                r#"juste } # ~ \ " &lt;b&gt; &amp;amp; {1:NUMERICAL:=9}"#
            );
            for a in answers {
                assert!(f(&a["margin"]) > 0.0, "a zero margin: {a}");
            }
            let margin = f(&right["margin"]);
            // Relative to the value (glam's rounding leaves a trace where it is 0).
            let answer = f(&right["answer"]);
            if answer != 0.0 {
                assert!(close(margin, 1e-3 * answer.abs()), "{margin} for {answer}");
            }
            if n >= 4 {
                let wrong = slides[n - 4];
                let offered = answers.iter().find(|a| {
                    a["fraction"] == 0 && a["feedback"].as_str().unwrap().contains("M·n } ~ #")
                });
                if (wrong - want).abs() > margin {
                    let offered = offered.expect("the slides' normal is offered");
                    assert!(close(f(&offered["answer"]), wrong), "{offered}");
                    assert!(
                        offered["feedback"]
                            .as_str()
                            .unwrap()
                            .starts_with("Erreur probable : M·n } ~ # \\ ; la normale"),
                        "{offered}"
                    );
                    // Typed to 3 significant figures, as students type it, the mistake
                    // is named too (#30): its rounding is an alternative of its own.
                    let three: f64 = format!("{wrong:.2e}").parse().unwrap();
                    if (three - wrong).abs() > margin {
                        assert!(
                            answers.iter().any(|a| {
                                a["fraction"] == 0
                                    && a["feedback"].as_str().unwrap().contains("M·n } ~ #")
                                    && close(f(&a["answer"]), three)
                            }),
                            "{three} not offered: {answers:?}"
                        );
                    }
                    slides_offered += 1;
                } else {
                    assert!(offered.is_none(), "{offered:?}");
                }
            }
        }
    }
    assert!(slides_offered >= 6, "{slides_offered}");
}

/// A variant whose ray misses asks whether it hits, with the right choice "non".
#[test]
fn a_miss_asks_whether_the_ray_hits() {
    if !common::tool("node") {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let template = dir.path().join("miss.toml");
    let miss = raysteps::problem::EXAMPLES
        .iter()
        .find(|(n, _)| *n == "miss")
        .unwrap()
        .1
        .replace("origin = [3, 4, 0]", "origin = [3, { pick = [4, 5] }, 0]");
    assert!(miss.contains("pick"));
    std::fs::write(&template, miss).unwrap();
    let out = dir.path().join("quiz");
    let status = crate::common::raysteps_command()
        .args(["variants", "--count", "2", "--format", "moodle"])
        .arg(&template)
        .arg("-o")
        .arg(&out)
        .status()
        .unwrap();
    assert!(status.success());
    for (k, q) in parse(&out.join("quiz.xml")).iter().enumerate() {
        assert!(glam_answer(&out.join(format!("variant-{:02}.toml", k + 1))).is_none());
        let fields = q["fields"].as_array().unwrap();
        assert_eq!(fields.len(), 1);
        assert_eq!(fields[0]["type"], "multichoice");
        let answers = fields[0]["answers"].as_array().unwrap();
        assert_eq!(answers[0]["fraction"], 1);
        assert_eq!(answers[0]["answer"], "non");
        assert_eq!(answers[1]["answer"], "oui");
    }
}

/// The quiz of `problem` (one variant), as Moodle reads it.
fn quiz_of(problem: &Path, lang: &str) -> Vec<Value> {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("quiz");
    let status = crate::common::raysteps_command()
        .args([
            "variants", "--count", "1", "--format", "moodle", "--lang", lang,
        ])
        .arg(problem)
        .arg("-o")
        .arg(&out)
        .status()
        .unwrap();
    assert!(status.success());
    parse(&out.join("quiz.xml"))
}

#[test]
fn a_scene_with_groups_asks_each_box_and_a_mesh_its_triangle() {
    if !common::tool("node") {
        return;
    }
    // The instances example, worked by hand in tests/answers/instances-boxes-en.toml:
    // chair 1's box is missed, chair 2's met, each instance one group holding the model's
    // objects. Object 3 (chair 2's seat) is seen.
    let q = &quiz_of(&root().join("examples/instances.toml"), "en")[0];
    let text = q["text"].as_str().unwrap();
    assert!(text.contains("The group “chaise 2” (objects 3 and 4) is placed by the transformations Ry(90°), Tr(1, 0, 0)"), "{text}");
    assert!(text.contains("by the transformations Sc(1/2, 1/20, 1/2), Tr(0, 1/2, 0), applied in this order, then by those of its groups"), "{text}");
    let fields = q["fields"].as_array().unwrap();
    let choices: Vec<&Value> = fields
        .iter()
        .filter(|f| f["type"] == "multichoice")
        .collect();
    assert_eq!(choices.len(), 3, "{fields:?}");
    let right = |f: &Value| {
        f["answers"]
            .as_array()
            .unwrap()
            .iter()
            .find(|a| a["fraction"] == 1)
            .unwrap()["answer"]
            .as_str()
            .unwrap()
            .to_owned()
    };
    assert_eq!(right(choices[0]), "Object 3 (assise)");
    assert_eq!(right(choices[1]), "no");
    assert_eq!(right(choices[2]), "yes");
    // The ray from z = 3 (tests/answers/box-behind.toml): chair 2's box is behind its
    // origin and met all the same; "no" is the slip of a t > 0 condition.
    let q = &quiz_of(&root().join("tests/answers/problems/box-behind.toml"), "en")[0];
    let fields = q["fields"].as_array().unwrap();
    let chair_2 = &fields
        .iter()
        .filter(|f| f["type"] == "multichoice")
        .nth(2)
        .unwrap()["answers"];
    let no = chair_2
        .as_array()
        .unwrap()
        .iter()
        .find(|a| a["answer"] == "no")
        .unwrap();
    assert_eq!(no["fraction"], 0);
    assert!(
        no["feedback"]
            .as_str()
            .unwrap()
            .contains("no t &gt; 0 condition"),
        "{no}"
    );
    // The mesh example (tests/answers/mesh-right.toml): triangle 4; 3 counts from 0. Its
    // vertices and faces are in the question, to solve it from the page.
    let q = &quiz_of(&root().join("examples/mesh.toml"), "en")[0];
    let text = q["text"].as_str().unwrap();
    assert!(
        text.contains("with vertices (0, 1, 0), (1, 0, 0), (0, 0, 1), (−1, 0, 0), (0, 0, −1)"),
        "{text}"
    );
    assert!(
        text.contains("triangles (1, 3, 2), (1, 4, 3), (1, 5, 4), (1, 2, 5)"),
        "{text}"
    );
    let triangle = fields_after(q, "Which triangle");
    let answers = triangle["answers"].as_array().unwrap();
    assert_eq!(f(&answers[0]["answer"]), 4.0);
    assert_eq!(answers[0]["fraction"], 1);
    assert_eq!(f(&answers[1]["answer"]), 3.0);
    assert!(
        answers[1]["feedback"]
            .as_str()
            .unwrap()
            .contains("counted from 0")
    );
}

/// The number (from 1) of the first field after `words` in the question's text.
fn field_after(q: &Value, words: &str) -> usize {
    let text = q["text"].as_str().unwrap();
    let at = text.find(words).unwrap();
    text[at..]
        .split("{#")
        .nth(1)
        .unwrap()
        .split('}')
        .next()
        .unwrap()
        .parse()
        .unwrap()
}

/// The first field after `words`.
fn fields_after(q: &Value, words: &str) -> Value {
    q["fields"][field_after(q, words) - 1].clone()
}

#[test]
fn a_lit_scene_states_its_materials_and_lights_and_asks_the_colour() {
    if !common::tool("node") {
        return;
    }
    // The book's default world (tests/answers/problems/book-world.toml): its "shading an
    // intersection" colour is (0.38066, 0.47583, 0.2855).
    let q = &quiz_of(&root().join("tests/answers/problems/book-world.toml"), "en")[0];
    let text = q["text"].as_str().unwrap();
    assert!(
        text.contains("A point light is at (−10, 10, −10), with intensity (1, 1, 1)."),
        "{text}"
    );
    assert!(
        text.contains("Its material: colour (4/5, 1, 3/5), ambient 1/10, diffuse 7/10, specular 1/5, shininess 200."),
        "{text}"
    );
    let first = field_after(q, "The colour the ray sees");
    for (k, book) in [0.38066, 0.47583, 0.2855].into_iter().enumerate() {
        let field = &q["fields"][first - 1 + k];
        let right = &field["answers"][0];
        assert_eq!(right["fraction"], 1);
        assert!((f(&right["answer"]) - book).abs() < 1e-5, "{field}");
    }
}
