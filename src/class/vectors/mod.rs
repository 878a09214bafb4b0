//! Test vectors for a student's own ray tracer: one problem's steps as the book's
//! functions compute them (The Ray Tracer Challenge's `translation`, `rotation_z`,
//! `inverse`, `transform`, `local_intersect`, `intersect`, `hit`, `position`,
//! `local_normal_at`, `normal_at`), each value exact and as a decimal with an honest
//! tolerance, and beside it the catalogue's mistakes that change it.
//!
//! Each vector tests one function on given inputs, as the book's scenarios do: the normal's
//! vector gives the world point and the matrix, not the hit a student's own intersection
//! found, so that a vector fails for a mistake in the function it names and not for one
//! upstream. The mistakes a vector names ([`Catch`]) are those of the catalogue a tracer's
//! own code can make (a sign of B, the caps forgotten, the normal carried by M, …), each
//! reproduced on the vector's inputs (`slips`) and kept when it moves a value past the
//! tolerance; the mistakes of setting up an exercise (degrees taken as radians, triangles
//! counted from 0) cannot happen in a function given radians and are not named.
//!
//! The tolerance of a value is 64 times the interval mode's bound on an f64 evaluation of
//! it (the rounding of one order of operations; another order rounds by a like amount),
//! and never less than 2⁻⁴⁰ ≈ 9·10⁻¹³ of its size (at least 1): what any f64 tracer can
//! reach. Where the interval mode cannot bound a value (a sign it cannot decide), the
//! floor is 10⁻⁹ of the value's size.
//!
//! Formats: the book's Gherkin ([`gherkin`]), a pytest file over an adapter module the
//! student writes ([`pytest`]), and JSON with its schema (`raysteps schema vectors`).
//! [`random`] draws suites of problems, their degenerate cases named.

use num_traits::{One, Signed, Zero};
use schemars::JsonSchema;
use serde::Serialize;

use crate::exact::{Exact, Rational};
use crate::geometry::linalg::{Mat4, Vec3};
use crate::geometry::shape::{AnyShape, Formulas, Work};
use crate::geometry::transform::Elementary;
use crate::interval::Interval;
use crate::problem::{Lang, Problem};
use crate::solve::{Solution, SolveError, solve_with};

use super::check::Mistake;

pub mod gherkin;
pub mod pytest;
pub mod random;
pub mod scene;
mod slips;

pub use scene::SceneVectors;

/// The most problems one suite may hold.
pub const MAX_PROBLEMS: u64 = 100_000;

/// A number, exact and as the nearest f64.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
pub struct Num {
    /// Plain exact text, as SymPy reads it: `3 - 2*sqrt(10)/5`, `pi/4`.
    pub exact: String,
    /// The value in f64.
    pub value: f64,
}

impl Num {
    fn of(x: &Exact) -> Num {
        Num {
            exact: x.to_plain(),
            value: x.to_f64(),
        }
    }

    fn three(v: &Vec3<Exact>) -> Vec<Num> {
        v.to_array().iter().map(Num::of).collect()
    }

    fn rows(m: &Mat4<Exact>) -> Vec<Vec<Num>> {
        m.rows
            .iter()
            .map(|r| r.iter().map(Num::of).collect())
            .collect()
    }
}

/// One factor of M(object→world) as the book writes it: `rotation_z(π/4)`.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
pub struct Factor {
    /// `translation`, `scaling`, `rotation_x`, `rotation_y`, `rotation_z` or `shearing`.
    pub function: &'static str,
    /// Its arguments; a rotation's angle in radians.
    pub args: Vec<Num>,
}

/// A value a vector gives or expects.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Value {
    /// A 4×4 matrix, row by row.
    Matrix {
        /// Its four rows of four numbers.
        rows: Vec<Vec<Num>>,
    },
    /// A product of factors, leftmost first: M = F₁·F₂⋯Fₙ.
    Product {
        /// The factors, leftmost first.
        factors: Vec<Factor>,
    },
    /// A point (w = 1).
    Point {
        /// x, y, z.
        xyz: Vec<Num>,
    },
    /// A vector (w = 0).
    Vector {
        /// x, y, z.
        xyz: Vec<Num>,
    },
    /// A ray: its origin (a point) and direction (a vector).
    Ray {
        /// The origin's x, y, z.
        origin: Vec<Num>,
        /// The direction's x, y, z.
        direction: Vec<Num>,
    },
    /// The t of a list of intersections, ascending; a double root once (`double_root`: a
    /// tangent's, which the book's intersect lists twice).
    Ts {
        /// The t's, ascending.
        ts: Vec<Num>,
        /// The one t is a double root (a tangent).
        double_root: bool,
    },
    /// The hit's t, or none.
    Hit {
        /// The hit's t; none when the ray misses or every t is ≤ 0.
        t: Option<Num>,
    },
    /// One number.
    Number {
        /// The number.
        x: Num,
    },
    /// A colour (or an intensity): red, green, blue.
    Colour {
        /// Red, green, blue.
        rgb: Vec<Num>,
    },
    /// A boolean (the book's in_shadow).
    Flag {
        /// true or false.
        value: bool,
    },
    /// Nothing: the function returns none (no refracted ray under total internal
    /// reflection).
    Nothing {},
}

/// A named input of a vector.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
pub struct Input {
    /// Its name in the scenario: `m`, `r`, `xs`, `p`, `t`; a scene's `hsize`, `vsize`,
    /// `field_of_view`, `transform`, `px`, `py`, `from`, `to`, `up`, the material's `colour`,
    /// `ambient`, `diffuse`, `specular`, `shininess`, the light's `light_position` and
    /// `intensity`, `position`, `eyev`, `normalv`, `in_shadow`, `v`, `n`, `n1`, `n2`.
    pub name: &'static str,
    /// Its value.
    pub value: Value,
}

/// A mistake of either catalogue (`raysteps mistakes`): a step's, or an image's (a
/// camera's slips, which `compare` names in a student's image).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Caught {
    /// A step's mistake.
    Step(Mistake),
    /// An image's mistake.
    Image(crate::class::compare::ImageMistake),
}

impl Caught {
    /// Its id: `mistake_…` for a step's, the image mistake's name for an image's.
    pub fn id(self) -> &'static str {
        match self {
            Caught::Step(m) => m.key(),
            Caught::Image(m) => m.name(),
        }
    }

    /// Its catalogue key for its name.
    fn name_key(self) -> String {
        match self {
            Caught::Step(m) => format!("name_{}", m.key()),
            Caught::Image(m) => format!("image_mistake_{}", m.name()),
        }
    }
}

impl Serialize for Caught {
    fn serialize<Z: serde::Serializer>(&self, s: Z) -> Result<Z::Ok, Z::Error> {
        s.serialize_str(self.id())
    }
}

/// A caught mistake is written as its id in one of the two catalogues.
impl JsonSchema for Caught {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "CaughtMistake".into()
    }

    fn json_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
        let mut ids: Vec<&str> = Mistake::EVERY.iter().map(|m| m.key()).collect();
        ids.extend(crate::class::compare::CATALOGUE.iter().map(|m| m.name()));
        schemars::json_schema!({
            "type": "string",
            "description": "A mistake's id in `raysteps mistakes`: a step's (mistake_…) or an image's.",
            "enum": ids,
        })
    }
}

/// One mistake a vector catches.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
pub struct Catch {
    /// Its id in the catalogue (`raysteps mistakes`).
    pub mistake: Caught,
    /// Its name, in the run's language.
    pub name: String,
}

/// One test vector: a function of the book on given inputs, and the value it must give.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
pub struct Vector {
    /// The function tested: `translation`, `rotation_z`, `transform` (M's product),
    /// `inverse`, `ray_object` (transform(r, inverse(m))), `local_intersect`, `intersect`,
    /// `hit`, `position`, `local_normal_at`, `normal_at`.
    pub id: &'static str,
    /// The call as the book writes it: `transform(r, inverse(m))`.
    pub call: String,
    /// Its inputs; the shape is the problem's.
    pub inputs: Vec<Input>,
    /// The value the function must return.
    pub expected: Value,
    /// How far each number may be from the expected one (absolute).
    pub tolerance: f64,
    /// The catalogue's mistakes, among the 17 a tracer's own functions can make and these
    /// vectors reproduce, that move this value past the tolerance; none: a sanity check.
    pub catches: Vec<Catch>,
    /// The mistakes whose effect here f64's rounding decides (their t's are a tangent or
    /// at a bound within rounding): a tracer making one may pass or fail.
    pub undecided: Vec<Catch>,
}

/// The problem's object, as the book's functions build it.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
pub struct ShapeGiven {
    /// `sphere`, `plane`, `cube`, `cylinder`, `cone` or `triangle`.
    pub kind: &'static str,
    /// A cylinder's or cone's bounds, none when unbounded.
    pub minimum: Option<Num>,
    /// A cylinder's or cone's upper bound, none when unbounded.
    pub maximum: Option<Num>,
    /// Whether a cylinder or cone has its caps.
    pub closed: Option<bool>,
    /// A triangle's corners.
    pub corners: Option<Vec<Vec<Num>>>,
}

/// One problem's vectors.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
pub struct ProblemVectors {
    /// The problem's name: the example's, the file's, or `random-N`.
    pub name: String,
    /// Its title in the run's language, when the file gives one.
    pub title: Option<String>,
    /// The degenerate case a random problem was drawn as (`tangent`, `ray in the plane`,
    /// `start inside`, `through the apex`, `parallel to a face`), if any.
    pub case: Option<String>,
    /// The object.
    pub shape: ShapeGiven,
    /// M(object→world) as its factors, leftmost first.
    pub transform: Vec<Factor>,
    /// The world ray.
    pub ray: Value,
    /// Whether the t's vectors (`local_intersect`, `intersect`, `hit`) are left out:
    /// f64's rounding decides whether this ray meets the object there (a tangent, a root
    /// at a bound, a rim), so that two right tracers may differ.
    pub ts_left_out: bool,
    /// For a mesh, the hit triangle's number (from 1) whose vectors these are.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mesh_triangle: Option<u32>,
    /// The hit triangle is smooth: its normals' vectors are left out.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub smooth_normals_left_out: bool,
    /// The vectors, in the order a tracer's functions are written.
    pub vectors: Vec<Vector>,
}

/// A suite: the vectors of one or many problems (`raysteps vectors`' JSON).
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
pub struct Suite {
    /// The seed a random suite was drawn from.
    pub seed: Option<u64>,
    /// Each problem's vectors: one object and a ray (a scene's objects each on its ray).
    pub problems: Vec<ProblemVectors>,
    /// A scene's camera and shading vectors.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub scenes: Vec<SceneVectors>,
}

/// Why a problem has no vectors.
#[derive(Clone, Debug, PartialEq)]
pub enum VectorsError {
    /// The problem cannot be solved (its reason).
    Solve(SolveError),
    /// An obj mesh: its triangles are a mesh's, not the book's functions'.
    Mesh,
    /// A mesh the ray misses: no hit triangle to give as the book's.
    MeshMissed,
    /// An angle with no exact value in radians (not a rational number of degrees).
    Angle(String),
}

/// The f64 of an exact triple.
fn f3(v: &Vec3<Exact>) -> [f64; 3] {
    v.to_array().map(|x| x.to_f64())
}

/// An angle in degrees as radians, exact text and value: `pi/4` for 45.
fn radians(degrees: &Exact) -> Result<Num, VectorsError> {
    let r = degrees
        .to_rational()
        .ok_or_else(|| VectorsError::Angle(degrees.to_plain()))?;
    let k: Rational = r / Rational::from_integer(180.into());
    let (p, q) = (k.numer().clone(), k.denom().clone());
    let exact = if p.is_zero() {
        "0".to_owned()
    } else {
        let sign = if p.is_negative() { "-" } else { "" };
        let p = p.abs();
        let head = if p.is_one() {
            format!("{sign}pi")
        } else {
            format!("{sign}{p}*pi")
        };
        if q.is_one() {
            head
        } else {
            format!("{head}/{q}")
        }
    };
    Ok(Num {
        exact,
        value: degrees.to_f64().to_radians(),
    })
}

/// A factor as the book writes it, with its matrix.
fn factor(e: &Elementary) -> Result<Factor, VectorsError> {
    let three = |v: &[Exact; 3]| v.iter().map(Num::of).collect();
    Ok(match e {
        Elementary::Translate(t) => Factor {
            function: "translation",
            args: three(t),
        },
        Elementary::Scale(s) => Factor {
            function: "scaling",
            args: three(s),
        },
        Elementary::RotateX(a) => Factor {
            function: "rotation_x",
            args: vec![radians(a)?],
        },
        Elementary::RotateY(a) => Factor {
            function: "rotation_y",
            args: vec![radians(a)?],
        },
        Elementary::RotateZ(a) => Factor {
            function: "rotation_z",
            args: vec![radians(a)?],
        },
        Elementary::Shear(h) => Factor {
            function: "shearing",
            args: h.iter().map(Num::of).collect(),
        },
    })
}

/// The object as the book's functions build it.
fn shape_given(shape: &AnyShape) -> Result<ShapeGiven, VectorsError> {
    let plain = |kind| ShapeGiven {
        kind,
        minimum: None,
        maximum: None,
        closed: None,
        corners: None,
    };
    Ok(match shape {
        AnyShape::Sphere(_) => plain("sphere"),
        AnyShape::Plane(_) => plain("plane"),
        AnyShape::Cube(_) => plain("cube"),
        AnyShape::Cylinder(c) => ShapeGiven {
            minimum: c.extent.minimum.as_ref().map(Num::of),
            maximum: c.extent.maximum.as_ref().map(Num::of),
            closed: Some(c.extent.closed),
            ..plain("cylinder")
        },
        AnyShape::Cone(c) => ShapeGiven {
            minimum: c.extent.minimum.as_ref().map(Num::of),
            maximum: c.extent.maximum.as_ref().map(Num::of),
            closed: Some(c.extent.closed),
            ..plain("cone")
        },
        AnyShape::Triangle(t) => ShapeGiven {
            corners: Some(t.vertices.iter().map(Num::three).collect()),
            ..plain("triangle")
        },
        AnyShape::Mesh(_) => return Err(VectorsError::Mesh),
    })
}

/// The tolerances of one solve: each value's interval width where the interval mode
/// bounds it.
struct Widths {
    solution: Option<Solution<Interval<f64>>>,
}

/// The floor of a tolerance: 2⁻⁴⁰ of the value's size, at least 1.
fn floor(x: f64) -> f64 {
    (2f64).powi(-40) * x.abs().max(1.0)
}

/// A tolerance from interval widths: 64 times the largest, never below the floor of the
/// largest value; where no bound is known, 10⁻⁹ of the largest value.
fn tolerance(values: &[f64], widths: Option<Vec<f64>>) -> f64 {
    let size = values.iter().fold(0f64, |m, x| m.max(x.abs()));
    match widths {
        Some(w) if w.iter().all(|x| x.is_finite()) => {
            let width = w.iter().fold(0f64, |m, x| m.max(*x));
            (64.0 * width).max(floor(size))
        }
        _ => 1e-9 * size.max(1.0),
    }
}

fn width(x: &Interval<f64>) -> f64 {
    x.hi - x.lo
}

impl Widths {
    fn of_vec(v: &Vec3<Interval<f64>>) -> Vec<f64> {
        v.to_array().iter().map(width).collect()
    }

    fn matrix(&self, world_to_object: bool) -> Option<Vec<f64>> {
        let s = self.solution.as_ref()?;
        let m = if world_to_object {
            &s.world_to_object
        } else {
            &s.object_to_world
        };
        Some(m.rows.iter().flatten().map(width).collect())
    }

    fn ray_object(&self) -> Option<Vec<f64>> {
        let s = self.solution.as_ref()?;
        let mut w = Widths::of_vec(&s.ray_object.origin);
        w.extend(Widths::of_vec(&s.ray_object.direction));
        Some(w)
    }

    /// The widths of every t, when the interval mode found the same hits.
    fn ts(&self, count: usize) -> Option<Vec<f64>> {
        let s = self.solution.as_ref()?;
        (s.hits.len() == count).then(|| s.hits.iter().map(|h| width(&h.t)).collect())
    }

    fn hit(
        &self,
        i: usize,
        count: usize,
        f: impl Fn(&crate::solve::Hit<Interval<f64>>) -> Vec<f64>,
    ) -> Option<Vec<f64>> {
        let s = self.solution.as_ref()?;
        (s.hits.len() == count).then(|| f(&s.hits[i]))
    }
}

/// The words a vector's catches are named with, in the run's language.
fn catches(found: Vec<Mistake>, t: &crate::document::Strings) -> Vec<Catch> {
    catches_of(found.into_iter().map(Caught::Step).collect(), t)
}

/// The same, of either catalogue.
fn catches_of(found: Vec<Caught>, t: &crate::document::Strings) -> Vec<Catch> {
    let mut seen: Vec<Caught> = Vec::new();
    found
        .into_iter()
        .filter(|m| {
            let new = !seen.contains(m);
            seen.push(*m);
            new
        })
        .map(|m| Catch {
            mistake: m,
            name: t
                .get(&m.name_key())
                .cloned()
                .unwrap_or_else(|| m.id().to_owned()),
        })
        .collect()
}

/// Whether two lists of numbers differ past `tolerance` (in length or in a number).
pub(crate) fn differ(a: &[f64], b: &[f64], tolerance: f64) -> bool {
    a.len() != b.len()
        || a.iter().zip(b).any(|(x, y)| {
            // A NaN differs from everything.
            !matches!(
                (x - y).abs().partial_cmp(&tolerance),
                Some(std::cmp::Ordering::Less | std::cmp::Ordering::Equal)
            )
        })
}

/// A mesh's vectors: those of the triangle the ray hits, as the book's
/// `triangle(p1, p2, p3)` with the mesh's placement (the book's obj meshes are groups of
/// triangles, each met on its own). A smooth triangle's normal is interpolated with the
/// hit's u and v, which the book's `normal_at(s, p)` is not given: its normals' vectors are
/// left out, and its description says so.
pub fn mesh_vectors(
    problem: &Problem,
    name: &str,
    lang: Lang,
) -> Result<ProblemVectors, VectorsError> {
    let AnyShape::Mesh(mesh) = &problem.object.shape else {
        return problem_vectors(problem, name, None, lang);
    };
    let exact = solve_with::<Exact>(problem, Formulas::Textbook).map_err(VectorsError::Solve)?;
    let hit = exact
        .first_hit
        .map(|i| exact.hits[i].face)
        .ok_or(VectorsError::MeshMissed)?;
    let corners = problem
        .object
        .shape
        .triangle_corners(hit)
        .ok_or(VectorsError::MeshMissed)?;
    let smooth = mesh
        .normals
        .as_ref()
        .is_some_and(|n| n.1.get(hit.0 as usize).is_some_and(Option::is_some));
    let mut triangle = problem.clone();
    triangle.object.shape =
        AnyShape::Triangle(crate::geometry::shape::Triangle { vertices: corners });
    let t = crate::document::strings(lang, None).unwrap_or_default();
    let label = crate::class::catalogue::get(&t, "vectors_mesh_triangle")
        .replace("{n}", &(hit.0 + 1).to_string());
    let mut v = problem_vectors(&triangle, &format!("{name}, {label}"), None, lang)?;
    v.mesh_triangle = Some(hit.0 + 1);
    if smooth {
        v.vectors.retain(|v| !v.id.ends_with("normal_at"));
        v.smooth_normals_left_out = true;
    }
    Ok(v)
}

/// The vectors of one problem.
pub fn problem_vectors(
    problem: &Problem,
    name: &str,
    case: Option<&str>,
    lang: Lang,
) -> Result<ProblemVectors, VectorsError> {
    let shape = shape_given(&problem.object.shape)?;
    let exact = solve_with::<Exact>(problem, Formulas::Textbook).map_err(VectorsError::Solve)?;
    let widths = Widths {
        solution: solve_with::<Interval<f64>>(problem, Formulas::Textbook).ok(),
    };
    let t = crate::document::strings(lang, None).unwrap_or_default();
    // The factors that change something, in the book's order: M = Tr·Rz·Ry·Rx·Sc.
    let steps: Vec<&Elementary> = problem
        .object
        .transform
        .iter()
        .filter(|e| !e.is_identity())
        .collect();
    let mut transform = steps
        .iter()
        .map(|e| factor(e))
        .collect::<Result<Vec<_>, _>>()?;
    transform.reverse();
    let origin = crate::problem::vec3(&problem.ray.origin);
    let direction = crate::problem::vec3(&problem.ray.direction);
    let ray = Value::Ray {
        origin: Num::three(&origin),
        direction: Num::three(&direction),
    };
    let mut vectors = Vec::new();

    // The factors, one by one.
    for (e, f) in steps.iter().rev().zip(&transform) {
        let Ok(Some(pair)) = e.matrices::<Exact>() else {
            continue;
        };
        let values: Vec<f64> = pair
            .forward
            .rows
            .iter()
            .flatten()
            .map(Exact::to_f64)
            .collect();
        let tol = tolerance(&values, Some(vec![0.0]));
        let found = slips::factor(e, &values, tol);
        vectors.push(Vector {
            id: f.function,
            call: format!("{}({})", f.function, args_text(&f.args)),
            inputs: vec![Input {
                name: "f",
                value: Value::Product {
                    factors: vec![f.clone()],
                },
            }],
            expected: Value::Matrix {
                rows: Num::rows(&pair.forward),
            },
            tolerance: tol,
            catches: catches(found, &t),
            undecided: Vec::new(),
        });
    }

    // Their product, M(object→world).
    let m_values: Vec<f64> = exact
        .object_to_world
        .rows
        .iter()
        .flatten()
        .map(Exact::to_f64)
        .collect();
    if steps.len() > 1 {
        let tol = tolerance(&m_values, widths.matrix(false));
        vectors.push(Vector {
            id: "transform",
            call: transform
                .iter()
                .map(|f| format!("{}({})", f.function, args_text(&f.args)))
                .collect::<Vec<_>>()
                .join(" * "),
            inputs: vec![Input {
                name: "m",
                value: Value::Product {
                    factors: transform.clone(),
                },
            }],
            expected: Value::Matrix {
                rows: Num::rows(&exact.object_to_world),
            },
            tolerance: tol,
            catches: catches(slips::product(problem, &m_values, tol), &t),
            undecided: Vec::new(),
        });
    }
    let m_given = Input {
        name: "m",
        value: Value::Matrix {
            rows: Num::rows(&exact.object_to_world),
        },
    };

    // M(world→object) = inverse(M).
    if !steps.is_empty() {
        let values: Vec<f64> = exact
            .world_to_object
            .rows
            .iter()
            .flatten()
            .map(Exact::to_f64)
            .collect();
        vectors.push(Vector {
            id: "inverse",
            call: "inverse(m)".to_owned(),
            inputs: vec![m_given.clone()],
            expected: Value::Matrix {
                rows: Num::rows(&exact.world_to_object),
            },
            tolerance: tolerance(&values, widths.matrix(true)),
            catches: Vec::new(),
            undecided: Vec::new(),
        });
    }

    // The ray carried into object space.
    let minv = Input {
        name: "minv",
        value: Value::Matrix {
            rows: Num::rows(&exact.world_to_object),
        },
    };
    let r_given = Input {
        name: "r",
        value: ray.clone(),
    };
    let mut ray_values = f3(&exact.ray_object.origin).to_vec();
    ray_values.extend(f3(&exact.ray_object.direction));
    let ray_tol = tolerance(&ray_values, widths.ray_object());
    let carried = slips::carried(problem, &exact);
    vectors.push(Vector {
        id: "ray_object",
        call: "transform(r, minv)".to_owned(),
        inputs: vec![r_given.clone(), minv],
        expected: Value::Ray {
            origin: Num::three(&exact.ray_object.origin),
            direction: Num::three(&exact.ray_object.direction),
        },
        tolerance: ray_tol,
        catches: catches(
            carried
                .iter()
                .filter(|(_, ray)| differ(&ray.flat(), &ray_values, ray_tol))
                .map(|(m, _)| *m)
                .collect(),
            &t,
        ),
        undecided: Vec::new(),
    });

    // The object-space intersection, then the world one, and the hit among their t's:
    // written where the interval mode decides the t's (f64 tracers may otherwise rightly
    // differ: a tangent or a root at a bound within rounding), and away from a rim, where
    // a cap meets the side at the same t.
    let decided = widths.solution.as_ref().is_some_and(|s| {
        s.hits.len() == exact.hits.len()
            && s.first_hit == exact.first_hit
            && slips::decides(&s.work)
    }) && !(0..exact.hits.len()).any(|i| on_rim(&exact, i));
    if decided {
        ts_vectors(
            problem,
            &exact,
            &widths,
            &r_given,
            &m_given,
            !steps.is_empty(),
            &t,
            &mut vectors,
        );
    }

    // The hit's point and its normals.
    if let Some(i) = exact.first_hit {
        let h = &exact.hits[i];
        let count = exact.hits.len();
        let point = f3(&h.point_world);
        let t_given = Input {
            name: "t",
            value: Value::Number { x: Num::of(&h.t) },
        };
        let tol = tolerance(
            &point,
            widths.hit(i, count, |h| Widths::of_vec(&h.point_world)),
        );
        vectors.push(Vector {
            id: "position",
            call: "position(r, t)".to_owned(),
            inputs: vec![r_given.clone(), t_given],
            expected: Value::Point {
                xyz: Num::three(&h.point_world),
            },
            tolerance: tol,
            catches: catches(slips::position(problem, &h.t, &point, tol), &t),
            undecided: Vec::new(),
        });
        if has_one_normal(&exact, i) {
            let n = f3(&h.normal_object);
            let tol = tolerance(
                &n,
                widths.hit(i, count, |h| Widths::of_vec(&h.normal_object)),
            );
            vectors.push(Vector {
                id: "local_normal_at",
                call: "local_normal_at(s, p)".to_owned(),
                inputs: vec![Input {
                    name: "p",
                    value: Value::Point {
                        xyz: Num::three(&h.point_object),
                    },
                }],
                expected: Value::Vector {
                    xyz: Num::three(&h.normal_object),
                },
                tolerance: tol,
                catches: catches(slips::local_normal(&exact, h, &n, tol), &t),
                undecided: Vec::new(),
            });
            let n = f3(&h.normal_world);
            let tol = tolerance(
                &n,
                widths.hit(i, count, |h| Widths::of_vec(&h.normal_world)),
            );
            let mut inputs = vec![Input {
                name: "p",
                value: Value::Point {
                    xyz: Num::three(&h.point_world),
                },
            }];
            if !steps.is_empty() {
                inputs.push(m_given.clone());
            }
            vectors.push(Vector {
                id: "normal_at",
                call: "normal_at(s, p)".to_owned(),
                inputs,
                expected: Value::Vector {
                    xyz: Num::three(&h.normal_world),
                },
                tolerance: tol,
                catches: catches(slips::world_normal(&exact, h, &n, tol), &t),
                undecided: Vec::new(),
            });
        }
    }
    Ok(ProblemVectors {
        name: name.to_owned(),
        title: problem
            .title
            .as_ref()
            .map(|t| t.in_lang_or_any(lang).to_owned()),
        case: case.map(str::to_owned),
        shape,
        transform,
        ray,
        ts_left_out: !decided,
        mesh_triangle: None,
        smooth_normals_left_out: false,
        vectors,
    })
}

/// The vectors of the t's: `local_intersect` on the object-space ray, `intersect` on the
/// world ray with the object's matrix, and `hit` among the t's (left out where a t is 0:
/// the book's hit takes t ≥ 0, the correction t > 0).
#[allow(clippy::too_many_arguments)]
fn ts_vectors(
    problem: &Problem,
    exact: &Solution<Exact>,
    widths: &Widths,
    r_given: &Input,
    m_given: &Input,
    moved: bool,
    t: &crate::document::Strings,
    vectors: &mut Vec<Vector>,
) {
    let ts: Vec<f64> = exact.hits.iter().map(|h| h.t.to_f64()).collect();
    // A tangent: the quadratic's Δ is 0, or a cube touched along an edge (one t).
    let double_root = exact
        .work
        .quantities()
        .iter()
        .any(|(name, x)| *name == "discriminant" && x.is_zero() && !exact.hits.is_empty())
        || (matches!(exact.shape, AnyShape::Cube(_)) && exact.hits.len() == 1);
    let ts_given = Value::Ts {
        ts: exact.hits.iter().map(|h| Num::of(&h.t)).collect(),
        double_root,
    };
    let ts_tol = tolerance(&ts, widths.ts(exact.hits.len()));
    let shape_slips = slips::shape(exact);
    // A slip of the ray: the t's it gives, when the interval mode decides them.
    let judge = |rays: Vec<(Mistake, slips::FloatRay)>| {
        let (mut caught, mut undecided) = (Vec::new(), Vec::new());
        for (m, ray) in rays {
            match slips::intersect(&problem.object.shape, &ray) {
                Some(v) if slips::ts_differ(&v, &ts, ts_tol) => caught.push(m),
                Some(_) => {}
                None => undecided.push(m),
            }
        }
        caught.extend(
            shape_slips
                .iter()
                .filter(|(_, v)| slips::ts_differ(v, &ts, ts_tol))
                .map(|(m, _)| *m),
        );
        (caught, undecided)
    };
    let r_object = Input {
        name: "r",
        value: Value::Ray {
            origin: Num::three(&exact.ray_object.origin),
            direction: Num::three(&exact.ray_object.direction),
        },
    };
    let (caught, undecided) = judge(slips::made(exact));
    vectors.push(Vector {
        id: "local_intersect",
        call: "local_intersect(s, r)".to_owned(),
        inputs: vec![r_object],
        expected: ts_given.clone(),
        tolerance: ts_tol,
        catches: catches(caught, t),
        undecided: catches(undecided, t),
    });
    let (caught, undecided) = judge(slips::carried(problem, exact));
    let mut inputs = vec![r_given.clone()];
    if moved {
        inputs.push(m_given.clone());
    }
    vectors.push(Vector {
        id: "intersect",
        call: "intersect(s, r)".to_owned(),
        inputs,
        expected: ts_given.clone(),
        tolerance: ts_tol,
        catches: catches(caught, t),
        undecided: catches(undecided, t),
    });
    if exact.hits.iter().all(|h| !h.t.is_zero()) {
        let hit_t = exact.first_hit.map(|i| exact.hits[i].t.to_f64());
        vectors.push(Vector {
            id: "hit",
            call: "hit(xs)".to_owned(),
            inputs: vec![Input {
                name: "xs",
                value: ts_given,
            }],
            expected: Value::Hit {
                t: exact.first_hit.map(|i| Num::of(&exact.hits[i].t)),
            },
            tolerance: ts_tol,
            catches: catches(slips::hit(&ts, exact.first_hit, hit_t, ts_tol), t),
            undecided: Vec::new(),
        });
    }
}

/// Whether hit `i` lies where the surface has one normal: not a cone's apex, not a rim
/// where a cap meets the side (two hits at the same t), not a cube's edge or corner. At
/// those the book's `local_normal_at` and the correction may choose differently, and no
/// vector is written.
fn has_one_normal(exact: &Solution<Exact>, i: usize) -> bool {
    let h = &exact.hits[i];
    let rim = exact
        .hits
        .iter()
        .enumerate()
        .any(|(k, o)| k != i && (o.t.clone() - h.t.clone()).is_zero());
    let edge = matches!(exact.shape, AnyShape::Cube(_))
        && h.point_object
            .to_array()
            .iter()
            .filter(|c| ((*c).clone() * (*c).clone() - Exact::one()).is_zero())
            .count()
            > 1;
    let rim = rim || on_rim(exact, i);
    h.has_normal() && !rim && !edge
}

/// Whether hit `i` is on a cylinder's or cone's rim, where a cap meets the side.
fn on_rim(exact: &Solution<Exact>, i: usize) -> bool {
    let h = &exact.hits[i];
    let [x, y, z] = h.point_object.to_array();
    let radius2 = |cone: bool| {
        if cone {
            y.clone() * y.clone()
        } else {
            Exact::one()
        }
    };
    let on_rim = |extent: &crate::geometry::shape::Extent, cone: bool| {
        let on_side = (x.clone() * x.clone() + z.clone() * z.clone() - radius2(cone)).is_zero();
        let at_bound = [&extent.minimum, &extent.maximum]
            .into_iter()
            .flatten()
            .any(|b| (y.clone() - b.clone()).is_zero());
        on_side && at_bound
    };
    match &exact.shape {
        AnyShape::Cylinder(c) => on_rim(&c.extent, false),
        AnyShape::Cone(c) => on_rim(&c.extent, true),
        _ => false,
    }
}

/// Arguments as the book writes them: `-3, 1, 0`, `π / 4`.
pub(crate) fn args_text(args: &[Num]) -> String {
    args.iter()
        .map(|a| book_number(&a.exact))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Exact text in the book's notation: `7*sqrt(2)/10` as `7√2 / 10`, `pi/4` as `π / 4`.
pub(crate) fn book_number(exact: &str) -> String {
    let text = exact
        .replace("*sqrt(", "√(")
        .replace("sqrt(", "√(")
        .replace("*pi", "π")
        .replace("pi", "π");
    // √(2) as √2: the parentheses only around a sum.
    let mut out = String::new();
    let mut rest = text.as_str();
    while let Some(at) = rest.find("√(") {
        out += &rest[..at];
        let after = &rest[at + "√(".len()..];
        let digits = after.chars().take_while(char::is_ascii_digit).count();
        if digits > 0 && after[digits..].starts_with(')') {
            out += "√";
            out += &after[..digits];
            rest = &after[digits + 1..];
        } else {
            out += "√(";
            rest = after;
        }
    }
    out += rest;
    out.replace('/', " / ")
}
