//! Test vectors as a pytest file. The tests call a small adapter module the student
//! writes over their own tracer (`raysteps_adapter`, or the module `RAYSTEPS_ADAPTER`
//! names); its functions are listed in the file's header and in the docs' chapter on
//! checking. The file also runs without pytest (`python3 FILE`), each test in turn.

use std::fmt::Write;

use crate::class::catalogue::{capitalised, get};
use crate::document::Strings;

use super::gherkin::description;
use super::{Num, ProblemVectors, Suite, Value, Vector};

/// A number as Python reads it back to the same f64.
fn py(n: &Num) -> String {
    format!("{:?}", n.value)
}

fn list(xs: &[Num]) -> String {
    format!("[{}]", xs.iter().map(py).collect::<Vec<_>>().join(", "))
}

fn rows(r: &[Vec<Num>]) -> String {
    format!(
        "[{}]",
        r.iter().map(|r| list(r)).collect::<Vec<_>>().join(", ")
    )
}

/// The adapter's functions, as the file's header and the docs list them.
pub const ADAPTER: &str = r"    point(x, y, z), vector(x, y, z)   your tuples
    xyz(t)                            a tuple's x, y, z as three numbers
    translation(x, y, z), scaling(x, y, z), shearing(xy, xz, yx, yz, zx, zy)
    rotation_x(r), rotation_y(r), rotation_z(r)   r in radians
    matrix(rows)                      your matrix from 4 rows of 4 numbers
    rows(m)                           a matrix's 4 rows of 4 numbers
    multiply(a, b)                    the product a·b
    inverse(m)
    ray(origin, direction), origin(r), direction(r)
    transform(r, m)                   the ray r carried by m
    shape(kind, minimum=None, maximum=None, closed=None, corners=None)
                                      kind: sphere, plane, cube, cylinder, cone, triangle
                                      (corners: its three points)
    set_transform(s, m)
    local_intersect(s, r), intersect(s, r)   the t of every intersection, a list
    hit(s, ts)                        the t of the hit among intersections of s at ts, or None
    position(r, t)
    local_normal_at(s, p), normal_at(s, p)
  A scene's camera and shading:
    camera(hsize, vsize, field_of_view, transform=None)   field_of_view in radians;
                                      transform: your matrix (None: the identity)
    pixel_size(c)
    view_transform(from_, to, up)     two points and a vector
    ray_for_pixel(c, px, py)          a ray
    material(colour, ambient, diffuse, specular, shininess)   colour: 3 numbers
    point_light(position, intensity)  a point and 3 numbers
    lighting(m, light, position, eyev, normalv, in_shadow)   the colour, 3 numbers
    reflect(v, n)
    refracted_direction(eyev, normalv, n1, n2)   as refracted_color computes it: a
                                      vector, or None under total internal reflection
    schlick(eyev, normalv, n1, n2)    comps' eyev, normalv, n1 and n2";

const HELPERS: &str = r#"
import importlib
import os

rt = importlib.import_module(os.environ.get("RAYSTEPS_ADAPTER", "raysteps_adapter"))


def _near(got, want, tol, what):
    got, want = list(got), list(want)
    assert len(got) == len(want), f"{what}: {got} has {len(got)} numbers, {len(want)} expected"
    for k, (g, w) in enumerate(zip(got, want)):
        assert abs(g - w) <= tol, f"{what}[{k}] = {g!r}, expected {w!r} within {tol:g}"


def _matrix(m, want, tol):
    got = [x for row in rt.rows(m) for x in row]
    _near(got, [x for row in want for x in row], tol, "matrix")


def _distinct(ts, tol):
    out = []
    for t in sorted(ts):
        if not out or abs(t - out[-1]) > tol:
            out.append(t)
    return out


def _ts(got, want, tol):
    _near(_distinct(got, tol), want, tol, "t")


def _shape(kind, **params):
    if "corners" in params:
        params["corners"] = [rt.point(*c) for c in params["corners"]]
    return rt.shape(kind, **params)


def _ray(o, d):
    return rt.ray(rt.point(*o), rt.vector(*d))
"#;

const RUNNER: &str = r#"

if __name__ == "__main__":
    import sys

    failed = 0
    tests = sorted(k for k, f in list(globals().items()) if k.startswith("test_") and callable(f))
    for name in tests:
        try:
            globals()[name]()
            print("PASS", name)
        except AssertionError as e:
            failed += 1
            print("FAIL", name, e)
    print(f"{len(tests) - failed} passed, {failed} failed")
    sys.exit(1 if failed else 0)
"#;

fn shape_call(p: &ProblemVectors) -> String {
    let s = &p.shape;
    let mut args = vec![format!("{:?}", s.kind)];
    if let Some(m) = &s.minimum {
        args.push(format!("minimum={}", py(m)));
    }
    if let Some(m) = &s.maximum {
        args.push(format!("maximum={}", py(m)));
    }
    if let Some(c) = s.closed {
        args.push(format!("closed={}", if c { "True" } else { "False" }));
    }
    if let Some(c) = &s.corners {
        args.push(format!(
            "corners=[{}]",
            c.iter().map(|p| list(p)).collect::<Vec<_>>().join(", ")
        ));
    }
    format!("_shape({})", args.join(", "))
}

fn ray_call(v: &Value) -> String {
    match v {
        Value::Ray { origin, direction } => format!("_ray({}, {})", list(origin), list(direction)),
        _ => "None".to_owned(),
    }
}

fn input<'a>(v: &'a Vector, name: &str) -> Option<&'a Value> {
    v.inputs.iter().find(|i| i.name == name).map(|i| &i.value)
}

/// The object with the vector's matrix `m`, if it gives one.
fn object(out: &mut String, p: &ProblemVectors, v: &Vector) {
    let _ = writeln!(out, "    s = {}", shape_call(p));
    if let Some(Value::Matrix { rows: m }) = input(v, "m") {
        let _ = writeln!(out, "    rt.set_transform(s, rt.matrix({}))", rows(m));
    }
}

fn body(out: &mut String, p: &ProblemVectors, v: &Vector) {
    let tol = format!("{:e}", v.tolerance);
    match (v.id, &v.expected) {
        ("transform", Value::Matrix { rows: want }) => {
            let mut factors = Vec::new();
            if let Some(Value::Product { factors: f }) = input(v, "m") {
                for f in f {
                    let args: Vec<String> = f.args.iter().map(py).collect();
                    factors.push(format!("rt.{}({})", f.function, args.join(", ")));
                }
            }
            let mut m = factors.first().cloned().unwrap_or_default();
            for f in factors.iter().skip(1) {
                m = format!("rt.multiply({m}, {f})");
            }
            let _ = writeln!(out, "    m = {m}");
            let _ = writeln!(out, "    _matrix(m, {}, {tol})", rows(want));
        }
        ("inverse", Value::Matrix { rows: want }) => {
            if let Some(Value::Matrix { rows: m }) = input(v, "m") {
                let _ = writeln!(out, "    m = rt.matrix({})", rows(m));
            }
            let _ = writeln!(out, "    _matrix(rt.inverse(m), {}, {tol})", rows(want));
        }
        ("ray_object", Value::Ray { origin, direction }) => {
            let r = input(v, "r").map(ray_call).unwrap_or_default();
            if let Some(Value::Matrix { rows: m }) = input(v, "minv") {
                let _ = writeln!(out, "    minv = rt.matrix({})", rows(m));
            }
            let _ = writeln!(out, "    r2 = rt.transform({r}, minv)");
            let _ = writeln!(
                out,
                "    _near(rt.xyz(rt.origin(r2)), {}, {tol}, \"origin\")",
                list(origin)
            );
            let _ = writeln!(
                out,
                "    _near(rt.xyz(rt.direction(r2)), {}, {tol}, \"direction\")",
                list(direction)
            );
        }
        ("local_intersect" | "intersect", Value::Ts { ts, .. }) => {
            object(out, p, v);
            let r = input(v, "r").map(ray_call).unwrap_or_default();
            let _ = writeln!(out, "    _ts(rt.{}(s, {r}), {}, {tol})", v.id, list(ts));
        }
        ("hit", Value::Hit { t }) => {
            let _ = writeln!(out, "    s = {}", shape_call(p));
            let xs = match input(v, "xs") {
                Some(Value::Ts { ts, .. }) => list(ts),
                _ => "[]".to_owned(),
            };
            let _ = writeln!(out, "    i = rt.hit(s, {xs})");
            match t {
                Some(x) => {
                    let _ = writeln!(out, "    assert i is not None, \"a hit expected\"");
                    let _ = writeln!(out, "    _near([i], [{}], {tol}, \"t\")", py(x));
                }
                None => {
                    let _ = writeln!(
                        out,
                        "    assert i is None, f\"no hit expected, got {{i!r}}\""
                    );
                }
            }
        }
        ("position", Value::Point { xyz }) => {
            let r = ray_call(&p.ray);
            let t = match input(v, "t") {
                Some(Value::Number { x }) => py(x),
                _ => "0.0".to_owned(),
            };
            let _ = writeln!(
                out,
                "    _near(rt.xyz(rt.position({r}, {t})), {}, {tol}, \"point\")",
                list(xyz)
            );
        }
        ("local_normal_at" | "normal_at", Value::Vector { xyz }) => {
            object(out, p, v);
            let at = match input(v, "p") {
                Some(Value::Point { xyz }) => list(xyz),
                _ => "[0.0, 0.0, 0.0]".to_owned(),
            };
            let _ = writeln!(
                out,
                "    _near(rt.xyz(rt.{}(s, rt.point(*{at}))), {}, {tol}, \"normal\")",
                v.id,
                list(xyz)
            );
        }
        (_, Value::Matrix { rows: want }) => {
            // A factor, with its arguments' values.
            if let Some(Value::Product { factors }) = input(v, "f")
                && let Some(f) = factors.first()
            {
                let args: Vec<String> = f.args.iter().map(py).collect();
                let _ = writeln!(
                    out,
                    "    _matrix(rt.{}({}), {}, {tol})",
                    f.function,
                    args.join(", "),
                    rows(want)
                );
            }
        }
        _ => {}
    }
}

fn number_input(v: &Vector, name: &str) -> String {
    match input(v, name) {
        Some(Value::Number { x }) => py(x),
        _ => "None".to_owned(),
    }
}

fn tuple_input(v: &Vector, name: &str) -> String {
    match input(v, name) {
        Some(Value::Point { xyz }) => format!("rt.point(*{})", list(xyz)),
        Some(Value::Vector { xyz }) => format!("rt.vector(*{})", list(xyz)),
        Some(Value::Colour { rgb }) => list(rgb),
        _ => "None".to_owned(),
    }
}

fn indices_args(v: &Vector) -> String {
    format!(
        "{}, {}, {}, {}",
        tuple_input(v, "eyev"),
        tuple_input(v, "normalv"),
        number_input(v, "n1"),
        number_input(v, "n2")
    )
}

/// The body of a scene's camera or shading test.
fn scene_body(out: &mut String, v: &Vector) {
    let tol = format!("{:e}", v.tolerance);
    let camera = |transform: &str| {
        format!(
            "rt.camera(int({}), int({}), {}, {transform})",
            number_input(v, "hsize"),
            number_input(v, "vsize"),
            number_input(v, "field_of_view")
        )
    };
    match (v.id, &v.expected) {
        ("pixel_size", Value::Number { x }) => {
            let _ = writeln!(out, "    c = {}", camera("None"));
            let _ = writeln!(
                out,
                "    _near([rt.pixel_size(c)], [{}], {tol}, \"pixel_size\")",
                py(x)
            );
        }
        ("view_transform", Value::Matrix { rows: want }) => {
            let _ = writeln!(
                out,
                "    t = rt.view_transform({}, {}, {})",
                tuple_input(v, "from"),
                tuple_input(v, "to"),
                tuple_input(v, "up")
            );
            let _ = writeln!(out, "    _matrix(t, {}, {tol})", rows(want));
        }
        ("ray_for_pixel", Value::Ray { origin, direction }) => {
            if let Some(Value::Matrix { rows: m }) = input(v, "transform") {
                let _ = writeln!(
                    out,
                    "    c = {}",
                    camera(&format!("rt.matrix({})", rows(m)))
                );
            }
            let _ = writeln!(
                out,
                "    r = rt.ray_for_pixel(c, int({}), int({}))",
                number_input(v, "px"),
                number_input(v, "py")
            );
            let _ = writeln!(
                out,
                "    _near(rt.xyz(rt.origin(r)), {}, {tol}, \"origin\")",
                list(origin)
            );
            let _ = writeln!(
                out,
                "    _near(rt.xyz(rt.direction(r)), {}, {tol}, \"direction\")",
                list(direction)
            );
        }
        ("lighting", Value::Colour { rgb }) => {
            let shadow = matches!(input(v, "in_shadow"), Some(Value::Flag { value: true }));
            let _ = writeln!(
                out,
                "    m = rt.material({}, {}, {}, {}, int({}))",
                tuple_input(v, "colour"),
                number_input(v, "ambient"),
                number_input(v, "diffuse"),
                number_input(v, "specular"),
                number_input(v, "shininess")
            );
            let _ = writeln!(
                out,
                "    light = rt.point_light({}, {})",
                tuple_input(v, "light_position"),
                tuple_input(v, "intensity")
            );
            let _ = writeln!(
                out,
                "    result = rt.lighting(m, light, {}, {}, {}, {})",
                tuple_input(v, "position"),
                tuple_input(v, "eyev"),
                tuple_input(v, "normalv"),
                if shadow { "True" } else { "False" }
            );
            let _ = writeln!(out, "    _near(result, {}, {tol}, \"colour\")", list(rgb));
        }
        ("reflect", Value::Vector { xyz }) => {
            let _ = writeln!(
                out,
                "    _near(rt.xyz(rt.reflect({}, {})), {}, {tol}, \"reflect\")",
                tuple_input(v, "v"),
                tuple_input(v, "n"),
                list(xyz)
            );
        }
        ("refracted_direction", expected) => {
            let _ = writeln!(out, "    d = rt.refracted_direction({})", indices_args(v));
            match expected {
                Value::Vector { xyz } => {
                    let _ = writeln!(
                        out,
                        "    assert d is not None, \"a refracted ray expected\""
                    );
                    let _ = writeln!(
                        out,
                        "    _near(rt.xyz(d), {}, {tol}, \"direction\")",
                        list(xyz)
                    );
                }
                _ => {
                    let _ = writeln!(
                        out,
                        "    assert d is None, f\"total internal reflection expected, got {{d!r}}\""
                    );
                }
            }
        }
        ("schlick", Value::Number { x }) => {
            let _ = writeln!(
                out,
                "    _near([rt.schlick({})], [{}], {tol}, \"reflectance\")",
                indices_args(v),
                py(x)
            );
        }
        _ => {}
    }
}

/// A test's docstring: the call, what it catches, what rounding decides.
fn docstring(v: &Vector, t: &Strings) -> String {
    let doc = if v.catches.is_empty() {
        get(t, "vectors_sanity")
    } else {
        get(t, "vectors_fails_with").replace(
            "{names}",
            &v.catches
                .iter()
                .map(|c| format!("{} ({})", c.name, c.mistake.id()))
                .collect::<Vec<_>>()
                .join("; "),
        )
    };
    let mut doc = format!("{}. {}.", v.call, capitalised(&doc));
    if !v.undecided.is_empty() {
        let names: Vec<String> = v
            .undecided
            .iter()
            .map(|c| format!("{} ({})", c.name, c.mistake.id()))
            .collect();
        doc += &format!(
            " {}.",
            capitalised(&get(t, "vectors_undecided").replace("{names}", &names.join("; ")))
        );
    }
    doc
}

/// The suite as one pytest file.
pub fn file(suite: &Suite, t: &Strings) -> String {
    let mut out = String::from("\"\"\"");
    match (suite.scenes.first(), suite.problems.len(), suite.seed) {
        (Some(scene), _, None) => {
            let name = scene.title.clone().unwrap_or_else(|| scene.name.clone());
            let _ = writeln!(
                out,
                "{}",
                get(t, "vectors_feature").replace("{name}", &name)
            );
        }
        (None, 1, _) => {
            let p = &suite.problems[0];
            let _ = writeln!(
                out,
                "{}",
                get(t, "vectors_feature").replace("{name}", &super::gherkin::problem_title(p))
            );
            let _ = writeln!(out, "\n{}", description(p, t));
        }
        (_, n, seed) => {
            let _ = writeln!(
                out,
                "{}",
                get(t, "vectors_suite")
                    .replace("{count}", &n.to_string())
                    .replace(
                        "{seed}",
                        &seed.map_or_else(|| "—".to_owned(), |s| s.to_string())
                    )
            );
        }
    }
    let _ = writeln!(out, "\n{}\n", get(t, "vectors_tolerance"));
    let _ = writeln!(
        out,
        "Run: pytest THIS_FILE (or python3 THIS_FILE), beside raysteps_adapter.py, which\n\
         wraps your tracer in these functions (RAYSTEPS_ADAPTER names another module):\n\n{ADAPTER}\n\"\"\""
    );
    out += HELPERS;
    for (k, p) in suite.problems.iter().enumerate() {
        if suite.problems.len() > 1 || !suite.scenes.is_empty() {
            let _ = writeln!(out, "\n\n# {}: {}", p.name, description(p, t));
        }
        for (j, v) in p.vectors.iter().enumerate() {
            let _ = writeln!(out, "\n\ndef test_{:04}_{:02}_{}():", k + 1, j + 1, v.id);
            let doc = docstring(v, t);
            let _ = writeln!(out, "    {doc:?}");
            body(&mut out, p, v);
        }
    }
    for (k, scene) in suite.scenes.iter().enumerate() {
        let case = scene.case.as_ref().map_or_else(String::new, |c| {
            format!(" ({})", get(t, "vectors_case").replace("{case}", c))
        });
        let _ = writeln!(
            out,
            "\n\n# {}: {}{case}",
            get(t, "vectors_scene_rule").replace("{name}", &scene.name),
            get(t, "vectors_scene_description")
        );
        for note in &scene.left_out {
            let _ = writeln!(out, "# {note}");
        }
        for (j, v) in scene.vectors.iter().enumerate() {
            let _ = writeln!(
                out,
                "\n\ndef test_scene_{:02}_{:02}_{}():",
                k + 1,
                j + 1,
                v.id
            );
            let _ = writeln!(out, "    {:?}", docstring(v, t));
            scene_body(&mut out, v);
        }
    }
    out += RUNNER;
    out
}
