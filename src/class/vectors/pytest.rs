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
    local_normal_at(s, p), normal_at(s, p)";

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

/// The suite as one pytest file.
pub fn file(suite: &Suite, t: &Strings) -> String {
    let mut out = String::from("\"\"\"");
    match (suite.problems.len(), suite.seed) {
        (1, _) => {
            let p = &suite.problems[0];
            let _ = writeln!(
                out,
                "{}",
                get(t, "vectors_feature").replace("{name}", &super::gherkin::problem_title(p))
            );
            let _ = writeln!(out, "\n{}", description(p, t));
        }
        (n, seed) => {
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
        if suite.problems.len() > 1 {
            let _ = writeln!(out, "\n\n# {}: {}", p.name, description(p, t));
        }
        for (j, v) in p.vectors.iter().enumerate() {
            let _ = writeln!(out, "\n\ndef test_{:04}_{:02}_{}():", k + 1, j + 1, v.id);
            let doc = if v.catches.is_empty() {
                get(t, "vectors_sanity")
            } else {
                get(t, "vectors_fails_with").replace(
                    "{names}",
                    &v.catches
                        .iter()
                        .map(|c| format!("{} ({})", c.name, c.mistake.key()))
                        .collect::<Vec<_>>()
                        .join("; "),
                )
            };
            let mut doc = format!("{}. {}.", v.call, capitalised(&doc));
            if !v.undecided.is_empty() {
                let names: Vec<String> = v
                    .undecided
                    .iter()
                    .map(|c| format!("{} ({})", c.name, c.mistake.key()))
                    .collect();
                doc += &format!(
                    " {}.",
                    capitalised(&get(t, "vectors_undecided").replace("{names}", &names.join("; ")))
                );
            }
            let _ = writeln!(out, "    {doc:?}");
            body(&mut out, p, v);
        }
    }
    out += RUNNER;
    out
}
