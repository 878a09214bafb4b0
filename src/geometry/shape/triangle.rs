//! A triangle of object space with vertices p1, p2, p3, intersected by Möller and
//! Trumbore's test (1997; The Ray Tracer Challenge, ch. 15): e1 = p2 − p1, e2 = p3 − p1,
//! p = v × e2, det = e1 · p (zero: the ray is parallel to the triangle's plane, a miss);
//! s = o − p1, u = (s · p)/det (a miss unless 0 ≤ u ≤ 1), q = s × e1, v = (v · q)/det (a
//! miss unless v ≥ 0 and u + v ≤ 1), t = (e2 · q)/det. Edges and vertices count as hits.
//! The normal is e2 × e1 normalised, the same all over the triangle; the hit carries (u, v).
//!
//! Problem file: `vertices = [[x, y, z], [x, y, z], [x, y, z]]`, three points not on one
//! line.

use std::cmp::Ordering;

use serde_json::json;

use crate::exact::{ArithError, Exact};
use crate::geometry::linalg::Vec3;
use crate::geometry::scalar::Scalar;
use crate::geometry::shape::ShowNumbers;
use crate::geometry::shape::params::{ParamError, ShapeParams};
use crate::geometry::shape::{
    Bounds, Face, Formulas, Hits, NormalPart, Ray, Record, Shape, ShapeError, ShapeHit, ShapeSpec,
    Work, plain_vector,
};

/// The triangle p1 p2 p3.
#[derive(Clone, Debug, PartialEq)]
pub struct Triangle<S = Exact> {
    /// The corners p1, p2, p3; the normal is e2 × e1 normalised, as the book's.
    pub vertices: [Vec3<S>; 3],
}

/// What Möller–Trumbore computed, as far as it went.
#[derive(Clone, Debug, PartialEq)]
pub struct Barycentric<S> {
    /// p2 − p1.
    pub e1: Vec3<S>,
    /// p3 − p1.
    pub e2: Vec3<S>,
    /// v × e2.
    pub p: Vec3<S>,
    /// e1 · p.
    pub det: S,
    /// s, u, q, v and t, when det ≠ 0; q, v and t only when u is within [0, 1].
    pub s: Option<Vec3<S>>,
    /// s·p / det.
    pub u: Option<S>,
    /// s × e1.
    pub q: Option<Vec3<S>>,
    /// v·q / det.
    pub v: Option<S>,
    /// e2·q / det.
    pub t: Option<S>,
    /// Where the test stopped: `parallel` (det = 0), `in_plane` (and the origin in the
    /// plane), `parallel_rounding` (in floating point, |det| within its own rounding
    /// error), `u_outside`, `v_outside`, `inside`, or `edge_rounding` (in floating point,
    /// inside with a margin below zero by less than its rounding error: on the edge).
    pub case: &'static str,
    /// For `parallel_rounding`: the bound on det's rounding error that |det| is within.
    pub rounding: Option<S>,
    /// The signs the decision rests on: det, u, 1 − u, v, 1 − u − v.
    pub margins: Vec<S>,
}

impl<S: Scalar> Work<S> for Barycentric<S> {
    const NAMES: &'static [&'static str] = &["det"];

    fn values(&self) -> Vec<&S> {
        vec![&self.det]
    }

    fn deciding(&self) -> Vec<&S> {
        self.margins.iter().collect()
    }

    fn is_finite(&self, _: Formulas) -> bool {
        self.det.is_finite()
    }
}

/// A bound on the rounding error of det = e1 · (v × e2) computed in floating point with
/// unit roundoff `u`: 32u·|e1|·|v|·|e2|. Not only the triple product's own roundings: its
/// inputs carry the rounding of the ray's transformation into object space, a relative
/// error of a few u on each, which a zero coordinate does not protect (a ray parallel to
/// an edge has v × e2 made of that rounding alone), hence the norms' product and its 32.
pub fn det_rounding_floor<S: Scalar>(e1: &Vec3<S>, v: &Vec3<S>, e2: &Vec3<S>, u: f64) -> f64 {
    32.0 * u * e1.norm_f64() * v.norm_f64() * e2.norm_f64()
}

impl<S: Scalar> Triangle<S> {
    fn edges(&self) -> (Vec3<S>, Vec3<S>) {
        let [p1, p2, p3] = &self.vertices;
        (p2.sub(p1), p3.sub(p1))
    }
}

impl<S: Scalar> Shape<S> for Triangle<S> {
    type Work = Barycentric<S>;
    type In<T: Scalar> = Triangle<T>;
    const NAME: &'static str = "triangle";
    const WORK_KEY: &'static str = "moller_trumbore";
    const BARYCENTRIC: bool = true;

    fn intersect<R: Record>(
        &self,
        ray: &Ray<S>,
        _: Formulas,
        hits: &mut Hits<ShapeHit<S>>,
    ) -> Result<Option<Barycentric<S>>, ShapeError> {
        let (e1, e2) = self.edges();
        if e1.cross(&e2).is_zero() {
            return Err(ShapeError::Degenerate(
                "the triangle's vertices are on one line",
            ));
        }
        let p = ray.direction.cross(&e2);
        let det = e1.dot(&p);
        // The steps as far as the test goes, built only when they are recorded.
        let mut work = R::keep(|| Barycentric {
            e1: e1.clone(),
            e2: e2.clone(),
            p: p.clone(),
            det: det.clone(),
            s: None,
            u: None,
            q: None,
            v: None,
            t: None,
            case: "parallel",
            rounding: None,
            margins: vec![det.clone()],
        });
        if det.is_zero() {
            // The ray lies in the triangle's plane when its origin does too: seen edge-on,
            // the triangle is not hit, as the book has it (and as a plane is not).
            if let Some(w) = &mut work {
                let n = e1.cross(&e2);
                if n.dot(&ray.origin.sub(&self.vertices[0])).is_zero() {
                    w.case = "in_plane";
                }
            }
            return Ok(work);
        }
        // In floating point, a det within the rounding error of its own computation has no
        // sign to trust: the ray is taken as parallel, as the book does for a det under its
        // EPSILON, and the decision is marked uncertain for the interval twin (a zero
        // margin). Exact arithmetic has no rounding (ROUNDOFF = 0).
        if S::ROUNDOFF > 0.0 {
            let floor = det_rounding_floor(&e1, &ray.direction, &e2, S::ROUNDOFF);
            if det.to_f64().abs() <= floor {
                if let Some(w) = &mut work {
                    w.case = "parallel_rounding";
                    w.rounding = Some(S::from_f64(floor));
                    w.margins.push(S::from_i64(0));
                }
                return Ok(work);
            }
        }
        let one = S::from_i64(1);
        let s = ray.origin.sub(&self.vertices[0]);
        let u = s.dot(&p).checked_div(&det)?;
        let u_rest = one.clone() - &u;
        // In floating point a barycentric margin below zero by less than its rounding
        // error counts as on the edge (as exact arithmetic counts a shared edge for both
        // triangles); exact arithmetic has no tolerance (ROUNDOFF = 0). The tolerance is
        // worked out only for a margin below zero.
        let over_det = 1.0 / det.to_f64().abs();
        let tol_u = || 32.0 * S::ROUNDOFF * (s.norm_f64() * p.norm_f64() * over_det + 1.0);
        let mut on_edge = false;
        let mut below = |m: &S, tol: &dyn Fn() -> f64| {
            if m.sign() != Ordering::Less {
                return false;
            }
            let within = S::ROUNDOFF > 0.0 && m.to_f64() >= -tol();
            on_edge |= within;
            !within
        };
        let u_outside = below(&u, &tol_u) | below(&u_rest, &tol_u);
        if let Some(w) = &mut work {
            w.margins.extend([u.clone(), u_rest]);
            w.s = Some(s.clone());
            w.u = Some(u.clone());
            if u_outside {
                w.case = "u_outside";
            }
        }
        if u_outside {
            return Ok(work);
        }
        let q = s.cross(&e1);
        let v = ray.direction.dot(&q).checked_div(&det)?;
        let rest = one - &u - &v;
        let tol_v =
            || 32.0 * S::ROUNDOFF * (ray.direction.norm_f64() * q.norm_f64() * over_det + 1.0);
        let v_outside = below(&v, &tol_v) | below(&rest, &|| tol_u() + tol_v());
        if let Some(w) = &mut work {
            w.margins.extend([v.clone(), rest]);
            w.q = Some(q.clone());
            w.v = Some(v.clone());
            if v_outside {
                w.case = "v_outside";
            }
        }
        if v_outside {
            return Ok(work);
        }
        let t = e2.dot(&q).checked_div(&det)?;
        if let Some(w) = &mut work {
            w.t = Some(t.clone());
            w.case = if on_edge { "edge_rounding" } else { "inside" };
        }
        hits.push(ShapeHit {
            t,
            face: Face::SURFACE,
            point: None,
            barycentric: Some([u, v]),
        });
        Ok(work)
    }

    /// e2 × e1, normalised: the same all over the triangle.
    // Not inlined: the normal is the same for every hit, so an optimiser that inlines it
    // into a caller's loop over hits hoists it out of the loop and computes it, square
    // root and division, on every call whatever the shape (seen in the f64 solve of a
    // sphere).
    #[inline(never)]
    fn normal_at(&self, _: &Vec3<S>, _: Option<Face>, _: Formulas) -> Result<Vec3<S>, ArithError> {
        let (e1, e2) = self.edges();
        e2.cross(&e1).normalized()
    }

    fn flat(&self, _: Option<Face>) -> bool {
        true
    }

    fn normal_parts(&self) -> Vec<NormalPart<S>> {
        let (e1, e2) = self.edges();
        vec![NormalPart::flat(vec![Face::SURFACE], e2.cross(&e1))]
    }

    fn triangle_corners(&self, _face: Face) -> Option<[Vec3<S>; 3]> {
        Some(self.vertices.clone())
    }

    fn extent(&self) -> Option<[Vec3<S>; 2]> {
        let [p1, p2, p3] = &self.vertices;
        Some([
            crate::geometry::linalg::min_corner(&crate::geometry::linalg::min_corner(p1, p2), p3),
            crate::geometry::linalg::max_corner(&crate::geometry::linalg::max_corner(p1, p2), p3),
        ])
    }

    fn bounds(&self) -> Bounds {
        let v = self
            .vertices
            .iter()
            .map(|p| p.to_array().map(|c| c.to_f64() as f32))
            .collect::<Vec<_>>();
        let min = [0, 1, 2].map(|k| v.iter().map(|p| p[k]).fold(f32::INFINITY, f32::min));
        let max = [0, 1, 2].map(|k| v.iter().map(|p| p[k]).fold(f32::NEG_INFINITY, f32::max));
        let centre = [0, 1, 2].map(|k| (min[k] + max[k]) / 2.0);
        let radius = v
            .iter()
            .map(|p| {
                (0..3)
                    .map(|k| (p[k] - centre[k]).powi(2))
                    .sum::<f32>()
                    .sqrt()
            })
            .fold(0.0, f32::max);
        Bounds::Bounded { min, max, radius }
    }

    fn map_scalars<T: Scalar>(&self, f: &dyn Fn(&S) -> T) -> Triangle<T> {
        let map = |v: &Vec3<S>| Vec3::new(f(&v.x), f(&v.y), f(&v.z));
        Triangle {
            vertices: [
                map(&self.vertices[0]),
                map(&self.vertices[1]),
                map(&self.vertices[2]),
            ],
        }
    }

    fn view(&self, work: &Barycentric<S>, policy: &impl ShowNumbers) -> serde_json::Value {
        let [p1, p2, p3] = &self.vertices;
        json!({
            "p1": policy.vector(p1),
            "p2": policy.vector(p2),
            "p3": policy.vector(p3),
            "e1": policy.vector(&work.e1),
            "e2": policy.vector(&work.e2),
            "p": policy.vector(&work.p),
            "det": policy.number(&work.det),
            "s": work.s.as_ref().map(|s| policy.vector(s)),
            "u": work.u.as_ref().map(|u| policy.number(u)),
            "q": work.q.as_ref().map(|q| policy.vector(q)),
            "v": work.v.as_ref().map(|v| policy.number(v)),
            "t": work.t.as_ref().map(|t| policy.number(t)),
            "u_plus_v": match (&work.u, &work.v) {
                (Some(u), Some(v)) => Some(policy.number(&(u.clone() + v))),
                _ => None,
            },
            "case": work.case,
            "rounding": work.rounding.as_ref().map(|r| policy.number(r)),
        })
    }
}

impl ShapeSpec for Triangle {
    const KEYS: &'static [&'static str] = &["vertices"];
    const TEMPLATES: &'static [(&'static str, &'static str)] = &[
        (
            "md",
            include_str!("../../../templates/shape/triangle.md.tera"),
        ),
        (
            "tex",
            include_str!("../../../templates/shape/triangle.tex.tera"),
        ),
    ];

    /// `vertices`, required: three points not on one line.
    fn read(params: &mut dyn ShapeParams) -> Result<Triangle, ParamError> {
        let Some(points) = params.points("vertices", 3, &tr!("the triangle's `vertices`"))? else {
            return Err(params.missing(&tr!(
                "a triangle needs `vertices = [[x, y, z], [x, y, z], [x, y, z]]`"
            )));
        };
        let span = points.span();
        let v: Vec<Vec3<Exact>> = points
            .into_inner()
            .into_iter()
            .map(|p| p.into_inner())
            .collect();
        let triangle = Triangle {
            vertices: [v[0].clone(), v[1].clone(), v[2].clone()],
        };
        let (e1, e2) = triangle.edges();
        if e1.cross(&e2).is_zero() {
            return Err(params.error_at(
                &span,
                &tr!("the triangle's three vertices are on one line; give three points that make a triangle"),
            ));
        }
        Ok(triangle)
    }

    fn parameters(&self) -> Vec<(&'static str, String)> {
        let [p1, p2, p3] = &self.vertices;
        vec![
            ("P1", plain_vector(p1)),
            ("P2", plain_vector(p2)),
            ("P3", plain_vector(p3)),
        ]
    }
}
