//! Test vectors as the book's Gherkin scenarios: `Given m ← translation(-3, 1, 0) *
//! rotation_z(π / 4) * scaling(3, 2, 1)` … `Then xs[0].t = 1.7350889359326484, within
//! 2.3e-13`. English keywords and the book's names in the steps; the feature's description
//! and the comments (each scenario's exact values and the mistakes it catches) in the run's
//! language. A suite is one feature with a `Rule` per problem.

use std::fmt::Write;

use crate::class::catalogue::get;
use crate::document::Strings;

use super::{
    Num, ProblemVectors, SceneVectors, ShapeGiven, Suite, Value, Vector, args_text, book_number,
};

/// A number as a Gherkin step writes it: its shortest f64 decimal.
fn num(n: &Num) -> String {
    format!("{}", n.value)
}

fn tuple(kind: &str, xyz: &[Num]) -> String {
    format!(
        "{kind}({})",
        xyz.iter().map(num).collect::<Vec<_>>().join(", ")
    )
}

fn exact_tuple(xyz: &[Num]) -> String {
    xyz.iter()
        .map(|n| book_number(&n.exact))
        .collect::<Vec<_>>()
        .join(", ")
}

fn ray_text(v: &Value) -> String {
    match v {
        Value::Ray { origin, direction } => {
            format!(
                "ray({}, {})",
                tuple("point", origin),
                tuple("vector", direction)
            )
        }
        _ => String::new(),
    }
}

fn table(out: &mut String, indent: &str, rows: &[Vec<Num>]) {
    for r in rows {
        let cells: Vec<String> = r.iter().map(num).collect();
        let _ = writeln!(out, "{indent}| {} |", cells.join(" | "));
    }
}

fn exact_rows(rows: &[Vec<Num>]) -> String {
    rows.iter()
        .map(|r| exact_tuple(r))
        .collect::<Vec<_>>()
        .join("; ")
}

/// The shape's Given lines.
pub(crate) fn shape_lines(shape: &ShapeGiven) -> Vec<String> {
    let mut lines = vec![match &shape.corners {
        Some(c) => format!(
            "s ← triangle({}, {}, {})",
            tuple("point", &c[0]),
            tuple("point", &c[1]),
            tuple("point", &c[2])
        ),
        None => format!("s ← {}()", shape.kind),
    }];
    if let Some(m) = &shape.minimum {
        lines.push(format!("s.minimum ← {}", num(m)));
    }
    if let Some(m) = &shape.maximum {
        lines.push(format!("s.maximum ← {}", num(m)));
    }
    if let Some(c) = shape.closed {
        lines.push(format!("s.closed ← {c}"));
    }
    lines
}

/// Given, And, And…
fn givens(out: &mut String, lines: &[String]) {
    for (k, l) in lines.iter().enumerate() {
        let word = if k == 0 { "Given" } else { "And" };
        let _ = writeln!(out, "    {word} {l}");
    }
}

/// The object's Given lines, its matrix as a table when the vector gives one, then `more`.
fn object_givens(out: &mut String, p: &ProblemVectors, v: &Vector, more: &[String]) {
    let mut lines = shape_lines(&p.shape);
    match matrix_input(v, "m") {
        Some(m) => {
            lines.push("set_transform(s, m), m the following 4x4 matrix:".to_owned());
            givens(out, &lines);
            table(out, "      ", &m);
            for line in more {
                let _ = writeln!(out, "    And {line}");
            }
        }
        None => {
            lines.extend(more.iter().cloned());
            givens(out, &lines);
        }
    }
}

fn matrix_input(v: &Vector, name: &str) -> Option<Vec<Vec<Num>>> {
    v.inputs
        .iter()
        .find_map(|i| match (&i.value, i.name == name) {
            (Value::Matrix { rows }, true) => Some(rows.clone()),
            _ => None,
        })
}

fn input<'a>(v: &'a Vector, name: &str) -> Option<&'a Value> {
    v.inputs.iter().find(|i| i.name == name).map(|i| &i.value)
}

fn ts_then(out: &mut String, ts: &[Num], double_root: bool, tol: &str, t: &Strings) {
    if double_root {
        let _ = writeln!(out, "    # {}", get(t, "vectors_double_root"));
        let _ = writeln!(
            out,
            "    Then xs.count = {}, a double root counted once",
            ts.len()
        );
    } else {
        let _ = writeln!(out, "    Then xs.count = {}", ts.len());
    }
    for (k, x) in ts.iter().enumerate() {
        let _ = writeln!(out, "    And xs[{k}].t = {}, within {tol}", num(x));
    }
}

/// A scenario's comments: what it catches, what rounding decides, the exact value.
fn head(out: &mut String, v: &Vector, t: &Strings) {
    if v.catches.is_empty() {
        let _ = writeln!(out, "  # {}", get(t, "vectors_sanity"));
    } else {
        let names: Vec<&str> = v.catches.iter().map(|c| c.name.as_str()).collect();
        let _ = writeln!(
            out,
            "  # {}",
            get(t, "vectors_fails_with").replace("{names}", &names.join("; "))
        );
    }
    if !v.undecided.is_empty() {
        let names: Vec<&str> = v.undecided.iter().map(|c| c.name.as_str()).collect();
        let _ = writeln!(
            out,
            "  # {}",
            get(t, "vectors_undecided").replace("{names}", &names.join("; "))
        );
    }
    let shown = match &v.expected {
        Value::Matrix { rows } => Some(exact_rows(rows)),
        Value::Point { xyz } | Value::Vector { xyz } => Some(format!("({})", exact_tuple(xyz))),
        Value::Ray { origin, direction } => Some(format!(
            "({}), ({})",
            exact_tuple(origin),
            exact_tuple(direction)
        )),
        Value::Ts { ts, .. } if !ts.is_empty() => Some(format!("t = {}", exact_tuple(ts))),
        Value::Hit { t: Some(x) } | Value::Number { x } => Some(book_number(&x.exact)),
        Value::Colour { rgb } => Some(format!("({})", exact_tuple(rgb))),
        _ => None,
    };
    if let Some(shown) = shown {
        let _ = writeln!(
            out,
            "  # {}",
            get(t, "vectors_exact").replace("{value}", &shown)
        );
    }
    let _ = writeln!(out, "  Scenario: {} — {}", v.id, v.call);
}

/// The Then lines of a ray: its origin, then its direction.
fn ray_then(out: &mut String, name: &str, origin: &[Num], direction: &[Num], tol: &str) {
    let _ = writeln!(
        out,
        "    Then {name}.origin = {}, within {tol}",
        tuple("point", origin)
    );
    let _ = writeln!(
        out,
        "    And {name}.direction = {}, within {tol}",
        tuple("vector", direction)
    );
}

/// One scenario.
fn scenario(out: &mut String, p: &ProblemVectors, v: &Vector, t: &Strings) {
    let tol = format!("{:.2e}", v.tolerance);
    head(out, v, t);
    let ray = ray_text(&p.ray);
    match v.id {
        "transform" => {
            let _ = writeln!(out, "    Given m ← {}", v.call);
            if let Value::Matrix { rows } = &v.expected {
                let _ = writeln!(out, "    Then m = the following 4x4 matrix, within {tol}:");
                table(out, "      ", rows);
            }
        }
        "inverse" => {
            let _ = writeln!(out, "    Given m ← the following 4x4 matrix:");
            table(out, "      ", &matrix_input(v, "m").unwrap_or_default());
            if let Value::Matrix { rows } = &v.expected {
                let _ = writeln!(
                    out,
                    "    Then inverse(m) = the following 4x4 matrix, within {tol}:"
                );
                table(out, "      ", rows);
            }
        }
        "ray_object" => {
            let _ = writeln!(out, "    Given r ← {ray}");
            let _ = writeln!(out, "    And minv ← the following 4x4 matrix:");
            table(out, "      ", &matrix_input(v, "minv").unwrap_or_default());
            let _ = writeln!(out, "    When r2 ← transform(r, minv)");
            if let Value::Ray { origin, direction } = &v.expected {
                ray_then(out, "r2", origin, direction, &tol);
            }
        }
        "local_intersect" | "intersect" => {
            let r = match input(v, "r") {
                Some(r) => ray_text(r),
                None => ray.clone(),
            };
            object_givens(out, p, v, &[format!("r ← {r}")]);
            let _ = writeln!(out, "    When xs ← {}", v.call);
            if let Value::Ts { ts, double_root } = &v.expected {
                ts_then(out, ts, *double_root, &tol, t);
            }
        }
        "hit" => {
            let mut lines = shape_lines(&p.shape);
            if let Some(Value::Ts { ts, .. }) = input(v, "xs") {
                let list: Vec<String> = ts
                    .iter()
                    .map(|x| format!("intersection({}, s)", num(x)))
                    .collect();
                lines.push(format!("xs ← intersections({})", list.join(", ")));
            }
            givens(out, &lines);
            let _ = writeln!(out, "    When i ← hit(xs)");
            match &v.expected {
                Value::Hit { t: Some(x) } => {
                    let _ = writeln!(out, "    Then i.t = {}, within {tol}", num(x));
                }
                _ => {
                    let _ = writeln!(out, "    Then i is nothing");
                }
            }
        }
        "position" => {
            let _ = writeln!(out, "    Given r ← {ray}");
            if let (Some(Value::Number { x }), Value::Point { xyz }) = (input(v, "t"), &v.expected)
            {
                let _ = writeln!(
                    out,
                    "    Then position(r, {}) = {}, within {tol}",
                    num(x),
                    tuple("point", xyz)
                );
            }
        }
        "local_normal_at" | "normal_at" => {
            object_givens(out, p, v, &[]);
            if let Some(Value::Point { xyz }) = input(v, "p") {
                let _ = writeln!(out, "    When n ← {}(s, {})", v.id, tuple("point", xyz));
            }
            if let Value::Vector { xyz } = &v.expected {
                let _ = writeln!(out, "    Then n = {}, within {tol}", tuple("vector", xyz));
            }
        }
        // A factor: translation, scaling, a rotation, a shear.
        _ => {
            let _ = writeln!(out, "    Given f ← {}", v.call);
            if let Value::Matrix { rows } = &v.expected {
                let _ = writeln!(out, "    Then f = the following 4x4 matrix, within {tol}:");
                table(out, "      ", rows);
            }
        }
    }
    out.push('\n');
}

fn colour_text(rgb: &[Num]) -> String {
    tuple("color", rgb)
}

fn number_input(v: &Vector, name: &str) -> String {
    match input(v, name) {
        Some(Value::Number { x }) => num(x),
        _ => String::new(),
    }
}

fn tuple_input(v: &Vector, name: &str) -> String {
    match input(v, name) {
        Some(Value::Point { xyz }) => tuple("point", xyz),
        Some(Value::Vector { xyz }) => tuple("vector", xyz),
        Some(Value::Colour { rgb }) => colour_text(rgb),
        _ => String::new(),
    }
}

/// The camera's Given lines: `c ← camera(hsize, vsize, field_of_view)`.
fn camera_given(v: &Vector) -> String {
    format!(
        "c ← camera({}, {}, {})",
        number_input(v, "hsize"),
        number_input(v, "vsize"),
        number_input(v, "field_of_view")
    )
}

/// The Given lines of the refracted direction and of Schlick: eyev, normalv, n1, n2.
fn indices_given(v: &Vector, prefix: &str) -> Vec<String> {
    vec![
        format!("{prefix}eyev ← {}", tuple_input(v, "eyev")),
        format!("{prefix}normalv ← {}", tuple_input(v, "normalv")),
        format!("{prefix}n1 ← {}", number_input(v, "n1")),
        format!("{prefix}n2 ← {}", number_input(v, "n2")),
    ]
}

/// One scenario of a scene's camera or shading.
fn scene_scenario(out: &mut String, v: &Vector, t: &Strings) {
    let tol = format!("{:.2e}", v.tolerance);
    match v.id {
        "refracted_direction" => {
            let _ = writeln!(out, "  # {}", get(t, "vectors_refract_note"));
        }
        "lighting" => {
            if let Value::Colour { rgb } = &v.expected
                && rgb.iter().any(|c| c.exact.contains("**"))
            {
                let _ = writeln!(out, "  # {}", get(t, "vectors_specular_note"));
            }
        }
        _ => {}
    }
    head(out, v, t);
    match (v.id, &v.expected) {
        ("pixel_size", Value::Number { x }) => {
            let _ = writeln!(out, "    Given {}", camera_given(v));
            let _ = writeln!(out, "    Then c.pixel_size = {}, within {tol}", num(x));
        }
        ("view_transform", Value::Matrix { rows }) => {
            givens(
                out,
                &[
                    format!("from ← {}", tuple_input(v, "from")),
                    format!("to ← {}", tuple_input(v, "to")),
                    format!("up ← {}", tuple_input(v, "up")),
                ],
            );
            let _ = writeln!(out, "    When t ← view_transform(from, to, up)");
            let _ = writeln!(out, "    Then t = the following 4x4 matrix, within {tol}:");
            table(out, "      ", rows);
        }
        ("ray_for_pixel", Value::Ray { origin, direction }) => {
            let _ = writeln!(out, "    Given {}", camera_given(v));
            let _ = writeln!(out, "    And c.transform ← the following 4x4 matrix:");
            table(
                out,
                "      ",
                &matrix_input(v, "transform").unwrap_or_default(),
            );
            let _ = writeln!(
                out,
                "    When r ← ray_for_pixel(c, {}, {})",
                number_input(v, "px"),
                number_input(v, "py")
            );
            ray_then(out, "r", origin, direction, &tol);
        }
        ("lighting", Value::Colour { rgb }) => {
            let shadow = matches!(input(v, "in_shadow"), Some(Value::Flag { value: true }));
            givens(
                out,
                &[
                    "m ← material()".to_owned(),
                    format!("m.color ← {}", tuple_input(v, "colour")),
                    format!("m.ambient ← {}", number_input(v, "ambient")),
                    format!("m.diffuse ← {}", number_input(v, "diffuse")),
                    format!("m.specular ← {}", number_input(v, "specular")),
                    format!("m.shininess ← {}", number_input(v, "shininess")),
                    format!(
                        "light ← point_light({}, {})",
                        tuple_input(v, "light_position"),
                        tuple_input(v, "intensity")
                    ),
                    format!("position ← {}", tuple_input(v, "position")),
                    format!("eyev ← {}", tuple_input(v, "eyev")),
                    format!("normalv ← {}", tuple_input(v, "normalv")),
                    format!("in_shadow ← {shadow}"),
                ],
            );
            let _ = writeln!(
                out,
                "    When result ← lighting(m, light, position, eyev, normalv, in_shadow)"
            );
            let _ = writeln!(out, "    Then result = {}, within {tol}", colour_text(rgb));
        }
        ("reflect", Value::Vector { xyz }) => {
            givens(
                out,
                &[
                    format!("v ← {}", tuple_input(v, "v")),
                    format!("n ← {}", tuple_input(v, "n")),
                ],
            );
            let _ = writeln!(out, "    When r ← reflect(v, n)");
            let _ = writeln!(out, "    Then r = {}, within {tol}", tuple("vector", xyz));
        }
        ("refracted_direction", expected) => {
            givens(out, &indices_given(v, ""));
            let _ = writeln!(
                out,
                "    When direction ← refracted_direction(eyev, normalv, n1, n2)"
            );
            match expected {
                Value::Vector { xyz } => {
                    let _ = writeln!(
                        out,
                        "    Then direction = {}, within {tol}",
                        tuple("vector", xyz)
                    );
                }
                _ => {
                    let _ = writeln!(out, "    Then direction is nothing");
                }
            }
        }
        ("schlick", Value::Number { x }) => {
            givens(out, &indices_given(v, "comps."));
            let _ = writeln!(out, "    When reflectance ← schlick(comps)");
            let _ = writeln!(out, "    Then reflectance = {}, within {tol}", num(x));
        }
        _ => {}
    }
    out.push('\n');
}

/// A scene's own vectors as a feature's body: what is left out, then the scenarios.
fn scene_body(s: &SceneVectors, t: &Strings) -> String {
    let mut body = String::new();
    for note in &s.left_out {
        let _ = writeln!(body, "  # {note}");
    }
    if !s.left_out.is_empty() {
        body.push('\n');
    }
    for v in &s.vectors {
        scene_scenario(&mut body, v, t);
    }
    body
}

/// The description of one problem: its object and ray.
pub(crate) fn description(p: &ProblemVectors, t: &Strings) -> String {
    let shape = shape_lines(&p.shape).join(", ");
    let ray = ray_text(&p.ray);
    let mut text = if p.transform.is_empty() {
        get(t, "vectors_object_unmoved")
    } else {
        get(t, "vectors_object").replace(
            "{transform}",
            &p.transform
                .iter()
                .map(|f| format!("{}({})", f.function, args_text(&f.args)))
                .collect::<Vec<_>>()
                .join(" * "),
        )
    }
    .replace("{shape}", &shape)
    .replace("{ray}", &ray);
    if let Some(case) = &p.case {
        text += &format!(" ({})", get(t, "vectors_case").replace("{case}", case));
    }
    if p.ts_left_out {
        text += " ";
        text += &get(t, "vectors_ts_left_out");
    }
    if let Some(n) = p.mesh_triangle {
        text = format!(
            "{}: {text}",
            super::super::catalogue::capitalised(
                &get(t, "vectors_mesh_triangle").replace("{n}", &n.to_string())
            )
        );
    }
    if p.smooth_normals_left_out {
        text += " ";
        text += &get(t, "vectors_smooth_left_out");
    }
    text
}

/// A problem's name in a title: its own title, else its name.
pub(crate) fn problem_title(p: &ProblemVectors) -> String {
    p.title.clone().unwrap_or_else(|| p.name.clone())
}

/// The suite as one Gherkin feature.
pub fn feature(suite: &Suite, t: &Strings) -> String {
    let mut out = String::new();
    if let (Some(scene), None) = (suite.scenes.first(), suite.seed) {
        let name = scene.title.clone().unwrap_or_else(|| scene.name.clone());
        let _ = writeln!(
            out,
            "Feature: {}",
            get(t, "vectors_feature").replace("{name}", &name)
        );
        let _ = writeln!(out, "  {}\n", get(t, "vectors_tolerance"));
        for p in &suite.problems {
            rule(&mut out, &p.name, &description(p, t), &problem_body(p, t));
        }
        scene_rules(&mut out, suite, t);
        return out;
    }
    let single = suite.problems.len() == 1 && suite.scenes.is_empty();
    let title = match (single, suite.seed) {
        (true, _) => {
            get(t, "vectors_feature").replace("{name}", &problem_title(&suite.problems[0]))
        }
        (false, seed) => get(t, "vectors_suite")
            .replace("{count}", &suite.problems.len().to_string())
            .replace(
                "{seed}",
                &seed.map_or_else(|| "—".to_owned(), |s| s.to_string()),
            ),
    };
    let _ = writeln!(out, "Feature: {title}");
    if single {
        let _ = writeln!(out, "  {}", description(&suite.problems[0], t));
    }
    let _ = writeln!(out, "  {}\n", get(t, "vectors_tolerance"));
    for p in &suite.problems {
        let body = problem_body(p, t);
        if single {
            out += &body;
        } else {
            rule(&mut out, &p.name, &description(p, t), &body);
        }
    }
    scene_rules(&mut out, suite, t);
    out
}

/// Each scene's camera and shading vectors, a `Rule` each.
fn scene_rules(out: &mut String, suite: &Suite, t: &Strings) {
    for s in &suite.scenes {
        let mut description = get(t, "vectors_scene_description");
        if let Some(case) = &s.case {
            description += &format!(" ({})", get(t, "vectors_case").replace("{case}", case));
        }
        rule(
            out,
            &get(t, "vectors_scene_rule").replace("{name}", &s.name),
            &description,
            &scene_body(s, t),
        );
    }
}

/// One problem's scenarios.
fn problem_body(p: &ProblemVectors, t: &Strings) -> String {
    let mut body = String::new();
    for v in &p.vectors {
        scenario(&mut body, p, v, t);
    }
    body
}

/// A `Rule` of the feature: its name, its description, its scenarios indented under it.
fn rule(out: &mut String, name: &str, description: &str, body: &str) {
    let _ = writeln!(out, "Rule: {name}\n  {description}\n");
    for line in body.lines() {
        if line.is_empty() {
            out.push('\n');
        } else {
            let _ = writeln!(out, "  {line}");
        }
    }
}
