//! The display-ready form of a solution: what the JSON output and the document templates
//! receive, never the solver's own types.
//!
//! A number is shown as {value, exact, latex}: its nearest f64, its exact plain text
//! (SymPy-readable; null outside exact mode) and its LaTeX. The JSON keys are a contract
//! with test suites: `precision`, `object_to_world`, `world_to_object`, `ray_object`,
//! `quadratic` (sphere only), `hits`, `first_hit`.

use serde::Serialize;

use crate::linalg::{Mat4, Vec3};
use crate::scalar::Scalar;
use crate::solve::{Hit, Intersection, Solution};

/// One number in every form a reader needs.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct NumberView {
    pub value: f64,
    pub exact: Option<String>,
    pub latex: String,
}

impl NumberView {
    pub fn of<S: Scalar>(x: &S) -> NumberView {
        let value = x.to_f64();
        match x.as_exact() {
            Some(e) => NumberView {
                value,
                exact: Some(e.to_plain()),
                latex: e.to_latex(),
            },
            // Rust's shortest round-trip form of the float, never "-0".
            None => NumberView {
                value,
                exact: None,
                latex: format!("{}", if value == 0.0 { 0.0 } else { value }),
            },
        }
    }
}

fn vec_view<S: Scalar>(v: &Vec3<S>) -> [NumberView; 3] {
    v.to_array().map(|c| NumberView::of(&c))
}

fn mat_view<S: Scalar>(m: &Mat4<S>) -> [[NumberView; 4]; 4] {
    std::array::from_fn(|i| std::array::from_fn(|j| NumberView::of(&m.rows[i][j])))
}

#[derive(Clone, Debug, Serialize)]
pub struct RayView {
    pub origin: [NumberView; 3],
    pub direction: [NumberView; 3],
}

#[derive(Clone, Debug, Serialize)]
pub struct QuadraticView {
    pub a: NumberView,
    pub b: NumberView,
    pub c: NumberView,
    pub discriminant: NumberView,
}

#[derive(Clone, Debug, Serialize)]
pub struct PlaneView {
    /// n·(r_P − r₀).
    pub numerator: NumberView,
    /// n·v.
    pub denominator: NumberView,
}

#[derive(Clone, Debug, Serialize)]
pub struct HitView {
    pub t: NumberView,
    pub point_object: [NumberView; 3],
    pub point_world: [NumberView; 3],
    pub normal_object: [NumberView; 3],
    pub normal_world: [NumberView; 3],
    /// The slides' M(object→world)·n, normalised.
    pub normal_slides: [NumberView; 3],
}

/// The JSON output of `solve`.
#[derive(Clone, Debug, Serialize)]
pub struct SolutionJson {
    pub precision: &'static str,
    pub object_to_world: [[NumberView; 4]; 4],
    pub world_to_object: [[NumberView; 4]; 4],
    pub ray_object: RayView,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub quadratic: Option<QuadraticView>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub plane: Option<PlaneView>,
    pub hits: Vec<HitView>,
    pub first_hit: Option<usize>,
}

fn hit_view<S: Scalar>(h: &Hit<S>) -> HitView {
    HitView {
        t: NumberView::of(&h.t),
        point_object: vec_view(&h.point_object),
        point_world: vec_view(&h.point_world),
        normal_object: vec_view(&h.normal_object),
        normal_world: vec_view(&h.normal_world),
        normal_slides: vec_view(&h.normal_slides),
    }
}

impl SolutionJson {
    pub fn of<S: Scalar>(s: &Solution<S>) -> SolutionJson {
        let (quadratic, plane) = match &s.intersection {
            Intersection::Sphere(q) => (
                Some(QuadraticView {
                    a: NumberView::of(&q.a),
                    b: NumberView::of(&q.b),
                    c: NumberView::of(&q.c),
                    discriminant: NumberView::of(&q.discriminant),
                }),
                None,
            ),
            Intersection::Plane(p) => (
                None,
                Some(PlaneView {
                    numerator: NumberView::of(&p.numerator),
                    denominator: NumberView::of(&p.denominator),
                }),
            ),
        };
        SolutionJson {
            precision: S::NAME,
            object_to_world: mat_view(&s.object_to_world),
            world_to_object: mat_view(&s.world_to_object),
            ray_object: RayView {
                origin: vec_view(&s.ray_object.origin),
                direction: vec_view(&s.ray_object.direction),
            },
            quadratic,
            plane,
            hits: s.hits.iter().map(hit_view).collect(),
            first_hit: s.first_hit,
        }
    }
}
