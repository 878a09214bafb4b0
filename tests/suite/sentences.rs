//! Every explanatory sentence a correction prints is true for its problem.
//!
//! About five hundred problems (seeded random ones and edge families: rays from inside, on
//! the surface, tangent, behind, parallel to a plane, the unit plane, uniform and
//! non-uniform scales; cubes through a face, an edge, along a face, from inside, parallel
//! outside; cylinders open and closed, along the axis, through and grazing the side, onto a
//! rim) are rendered in both languages; each catalogue sentence found in a document is
//! checked against its condition evaluated here, independently of raysteps' solver, with
//! glam in f64 on the problem's own numbers. The problems use integers and quarter turns,
//! so every quantity is a small rational: a tolerance of 1e-9 tells zero from non-zero.

use glam::{DMat4, DVec3};
use raysteps::document::{self, Format, strings};
use raysteps::problem::{Lang, Problem};
use raysteps::rng::SplitMix64;

const EPS: f64 = 1e-9;

/// A problem as the test knows it: the shape, the slides' factors and the ray.
#[derive(Clone, Debug)]
pub(crate) struct Case {
    /// `None` for the sphere; `Some(None)` for the unit plane; `Some(Some((point, normal)))`.
    plane: Option<Option<([i64; 3], [i64; 3])>>,
    /// The cube [−1, 1]³ (then `plane` is `None`).
    cube: bool,
    /// The cylinder −1 < y < 2, closed or not (then `plane` is `None`).
    cylinder: Option<bool>,
    scale: [i64; 3],
    quarter_turns: [i64; 3],
    translate: [i64; 3],
    origin: [i64; 3],
    direction: [i64; 3],
}

fn v(a: [i64; 3]) -> String {
    format!("[{}, {}, {}]", a[0], a[1], a[2])
}

fn d(a: [i64; 3]) -> DVec3 {
    DVec3::new(a[0] as f64, a[1] as f64, a[2] as f64)
}

impl Case {
    pub(crate) fn toml(&self) -> String {
        let shape = match self.plane {
            None if self.cube => "shape = \"cube\"\n".to_owned(),
            None if self.cylinder.is_some() => format!(
                "shape = \"cylinder\"\nminimum = -1\nmaximum = 2\nclosed = {}\n",
                self.cylinder == Some(true)
            ),
            None => "shape = \"sphere\"\n".to_owned(),
            Some(None) => "shape = \"plane\"\n".to_owned(),
            Some(Some((p, n))) => {
                format!("shape = \"plane\"\npoint = {}\nnormal = {}\n", v(p), v(n))
            }
        };
        format!(
            "[object]\n{shape}scale = {}\nrotate = {}\ntranslate = {}\n[ray]\norigin = {}\ndirection = {}\n",
            v(self.scale),
            v(self.quarter_turns.map(|k| 90 * k)),
            v(self.translate),
            v(self.origin),
            v(self.direction)
        )
    }

    /// M(object→world) = Tr·Rz·Ry·Rx·Sc, from glam.
    fn object_to_world(&self) -> DMat4 {
        let angle = |k: i64| (90.0 * k as f64).to_radians();
        DMat4::from_translation(d(self.translate))
            * DMat4::from_rotation_z(angle(self.quarter_turns[2]))
            * DMat4::from_rotation_y(angle(self.quarter_turns[1]))
            * DMat4::from_rotation_x(angle(self.quarter_turns[0]))
            * DMat4::from_scale(d(self.scale))
    }
}

/// What the conditions of the sentences are, computed here.
#[derive(Debug)]
struct Facts {
    sphere: bool,
    plane: bool,
    cube: bool,
    unit_plane: bool,
    /// Cube: t_max − t_min, and whether an axis the ray is parallel to has its origin
    /// within the slab (|o| ≤ 1) or outside it.
    gap: f64,
    parallel_inside: bool,
    /// Cube: an axis the ray is parallel to has its origin on a face (|o| = 1): the ray
    /// lies in that face's plane.
    in_face_plane: bool,
    parallel_outside: bool,
    /// Cylinder: A and C of the side, its roots' places (below, between, above), closed,
    /// v_y = 0.
    cylinder: bool,
    a: f64,
    places: Vec<&'static str>,
    closed: bool,
    dy_zero: bool,
    /// The first hit's normal is the same all over its face (a plane, a cube's face, a
    /// cap), not turning from point to point (a sphere, a cylinder's side).
    flat: bool,
    /// Sphere: A, B, C, Δ in object space.
    c: f64,
    disc: f64,
    /// Every t, ascending.
    ts: Vec<f64>,
    first: Option<f64>,
    /// At the first hit: the object normal's dot with the object direction, and the angle
    /// between the inverse transpose's world normal and M·n.
    back_face: bool,
    /// Some t is 0: the ray starts on the surface.
    on_surface: bool,
    /// Plane: the ray lies in it (n·v = 0 and n·(r_P − r₀) = 0).
    in_plane: bool,
    normals_agree: bool,
    /// The slides' method agrees with the inverse transpose all over the first hit's part
    /// of the surface (its cube face pair, the cylinder's side or caps, the whole sphere
    /// or plane), and on the other parts (`None` when there are none), each decided here
    /// by LᵀL's eigenvectors, the curved parts sampled every 5°.
    own_part_agrees: bool,
    other_parts_agree: Option<bool>,
    similarity: bool,
    /// Every factor of M(object→world) is the identity (no scale, each rotation a whole
    /// number of turns, no translation): the object is not moved.
    unmoved: bool,
}

fn zero(x: f64) -> bool {
    x.abs() < EPS
}

fn facts(case: &Case) -> Facts {
    let m = case.object_to_world();
    let inv = m.inverse();
    let (o, dir) = (
        inv.transform_point3(d(case.origin)),
        inv.transform_vector3(d(case.direction)),
    );
    let mut f = Facts {
        sphere: case.plane.is_none() && !case.cube && case.cylinder.is_none(),
        cylinder: case.cylinder.is_some(),
        a: 0.0,
        places: Vec::new(),
        closed: case.cylinder == Some(true),
        dy_zero: false,
        flat: false,
        plane: case.plane.is_some(),
        cube: case.cube,
        gap: 0.0,
        parallel_inside: false,
        in_face_plane: false,
        parallel_outside: false,
        // The plane y = 0: no parameters, or any point with y = 0 and the normal (0, 1, 0).
        unit_plane: match case.plane {
            Some(None) => true,
            Some(Some((p, n))) => p[1] == 0 && n == [0, 1, 0],
            None => false,
        },
        c: 0.0,
        disc: 0.0,
        ts: Vec::new(),
        first: None,
        back_face: false,
        on_surface: false,
        in_plane: false,
        normals_agree: false,
        own_part_agrees: false,
        other_parts_agree: None,
        similarity: {
            let s = case.scale.map(i64::abs);
            s[0] == s[1] && s[1] == s[2]
        },
        unmoved: {
            let angle = |k: i64| (90.0 * k as f64).to_radians();
            let identity = |m: DMat4| m.abs_diff_eq(DMat4::IDENTITY, EPS);
            identity(DMat4::from_scale(d(case.scale)))
                && identity(DMat4::from_rotation_x(angle(case.quarter_turns[0])))
                && identity(DMat4::from_rotation_y(angle(case.quarter_turns[1])))
                && identity(DMat4::from_rotation_z(angle(case.quarter_turns[2])))
                && case.translate == [0, 0, 0]
        },
    };
    let normal_at = |p: DVec3| -> DVec3 {
        match case.plane {
            None if case.cylinder.is_some() => {
                let r2 = p.x * p.x + p.z * p.z;
                if zero(p.y - 2.0) && r2 <= 1.0 + EPS {
                    DVec3::Y
                } else if zero(p.y + 1.0) && r2 <= 1.0 + EPS {
                    -DVec3::Y
                } else {
                    DVec3::new(p.x, 0.0, p.z)
                }
            }
            None if case.cube => {
                // The face of the largest |coordinate|, x before y before z.
                let a = if p.x.abs() >= p.y.abs() - EPS && p.x.abs() >= p.z.abs() - EPS {
                    0
                } else if p.y.abs() >= p.z.abs() - EPS {
                    1
                } else {
                    2
                };
                let mut n = DVec3::ZERO;
                n[a] = p[a].signum();
                n
            }
            None => p,
            Some(None) => DVec3::Y,
            Some(Some((_, n))) => d(n).normalize(),
        }
    };
    match case.plane {
        None if case.cylinder.is_some() => {
            let (lo, hi) = (-1.0, 2.0);
            let a = dir.x * dir.x + dir.z * dir.z;
            let b = 2.0 * (o.x * dir.x + o.z * dir.z);
            let c = o.x * o.x + o.z * o.z - 1.0;
            (f.a, f.c) = (a, c);
            let mut kept = Vec::new();
            if !zero(a) {
                f.disc = b * b - 4.0 * a * c;
                let roots = if zero(f.disc) {
                    vec![-b / (2.0 * a)]
                } else if f.disc > 0.0 {
                    let r = f.disc.sqrt();
                    vec![(-b - r) / (2.0 * a), (-b + r) / (2.0 * a)]
                } else {
                    Vec::new()
                };
                for t in roots {
                    let y = o.y + dir.y * t;
                    let place = if y <= lo + EPS {
                        "below"
                    } else if y >= hi - EPS {
                        "above"
                    } else {
                        kept.push(t);
                        "between"
                    };
                    f.places.push(place);
                }
            }
            f.dy_zero = zero(dir.y);
            if f.closed && !f.dy_zero {
                for cap in [lo, hi] {
                    let t = (cap - o.y) / dir.y;
                    let (x, z) = (o.x + dir.x * t, o.z + dir.z * t);
                    if x * x + z * z <= 1.0 + EPS {
                        kept.push(t);
                    }
                }
            }
            kept.sort_by(f64::total_cmp);
            f.ts = kept;
        }
        None if case.cube => {
            let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
            for a in 0..3 {
                if zero(dir[a]) {
                    if o[a].abs() <= 1.0 + EPS {
                        f.parallel_inside = true;
                        f.in_face_plane |= zero(o[a].abs() - 1.0);
                    } else {
                        f.parallel_outside = true;
                    }
                    continue;
                }
                let (t1, t2) = ((-1.0 - o[a]) / dir[a], (1.0 - o[a]) / dir[a]);
                lo = lo.max(t1.min(t2));
                hi = hi.min(t1.max(t2));
            }
            f.gap = hi - lo;
            if !f.parallel_outside && f.gap > EPS {
                f.ts = vec![lo, hi];
            } else if !f.parallel_outside && zero(f.gap) {
                f.ts = vec![lo];
            }
        }
        None => {
            let (a, b, c) = (dir.dot(dir), 2.0 * o.dot(dir), o.dot(o) - 1.0);
            f.c = c;
            f.disc = b * b - 4.0 * a * c;
            if zero(f.disc) {
                f.ts = vec![-b / (2.0 * a)];
            } else if f.disc > 0.0 {
                let r = f.disc.sqrt();
                f.ts = vec![(-b - r) / (2.0 * a), (-b + r) / (2.0 * a)];
            }
        }
        Some(plane) => {
            let (p, n) = plane.map_or((DVec3::ZERO, DVec3::Y), |(p, n)| (d(p), d(n)));
            let den = n.dot(dir);
            if !zero(den) {
                f.ts = vec![n.dot(p - o) / den];
            }
            f.in_plane = zero(den) && zero(n.dot(p - o));
        }
    }
    f.first = f.ts.iter().copied().find(|t| *t > EPS);
    f.on_surface = f.ts.iter().any(|t| zero(*t));
    if let Some(t) = f.first {
        let n_o = normal_at(o + dir * t);
        f.flat = case.plane.is_some()
            || case.cube
            || (case.cylinder.is_some() && n_o.x == 0.0 && n_o.z == 0.0);
        f.back_face = n_o.dot(dir) > EPS;
        let by_inverse_transpose = inv.transpose().transform_vector3(n_o).normalize();
        let by_slides = m.transform_vector3(n_o).normalize();
        f.normals_agree = by_inverse_transpose.dot(by_slides) > 1.0 - 1e-12;
        // n is carried the same way by both when it is an eigenvector of LᵀL.
        let l = glam::DMat3::from_mat4(m);
        let gram = l.transpose() * l;
        let eigen = |n: DVec3| (gram * n).cross(n).length() <= 1e-9 * (gram * n).length();
        let circle = |plane: fn(f64, f64) -> DVec3| {
            (0..72).all(|k| {
                let a = (5.0 * k as f64).to_radians();
                eigen(plane(a.cos(), a.sin()))
            })
        };
        let sphere_all = || {
            (0..36).all(|i| {
                let polar = (5.0 * i as f64).to_radians();
                (0..72).all(|k| {
                    let a = (5.0 * k as f64).to_radians();
                    eigen(DVec3::new(
                        polar.sin() * a.cos(),
                        polar.cos(),
                        polar.sin() * a.sin(),
                    ))
                })
            })
        };
        let side = || circle(|c, s| DVec3::new(c, 0.0, s));
        (f.own_part_agrees, f.other_parts_agree) = if case.cube {
            let axis = (0..3)
                .max_by(|&i, &j| n_o[i].abs().total_cmp(&n_o[j].abs()))
                .unwrap();
            let others = (0..3).filter(|&j| j != axis).all(|j| eigen(DVec3::AXES[j]));
            (eigen(DVec3::AXES[axis]), Some(others))
        } else if case.cylinder.is_some() {
            let caps = f.closed.then(|| eigen(DVec3::Y));
            if f.flat {
                (eigen(DVec3::Y), Some(side()))
            } else {
                (side(), caps)
            }
        } else if case.plane.is_some() {
            (f.normals_agree, None)
        } else {
            (sphere_all(), None)
        };
    }
    f
}

/// A sentence's catalogue key and the condition that makes it true.
type Claim = (&'static str, fn(&Facts) -> bool);

/// Each sentence a correction may print, and its condition.
fn claims() -> Vec<Claim> {
    vec![
        ("roots_ahead", |f| {
            f.sphere && f.c > EPS && f.disc > EPS && f.ts.iter().all(|t| *t > EPS)
        }),
        ("roots_behind", |f| {
            f.sphere && f.c > EPS && f.disc > EPS && f.ts.iter().all(|t| *t < -EPS)
        }),
        ("roots_inside", |f| {
            f.sphere && f.c < -EPS && f.ts[0] < -EPS && f.ts[1] > EPS
        }),
        ("roots_on_surface", |f| {
            f.sphere && zero(f.c) && f.ts.iter().any(|t| zero(*t))
        }),
        ("roots_tangent", |f| {
            f.sphere && zero(f.disc) && f.ts.len() == 1
        }),
        ("roots_miss", |f| {
            f.sphere && f.disc < -EPS && f.ts.is_empty()
        }),
        ("roots", |f| f.ts.len() == 2),
        ("double_root", |f| f.ts.len() == 1 && f.sphere),
        ("first_hit", |f| f.ts.len() == 2 && f.first.is_some()),
        ("first_hit_single", |f| f.ts.len() == 1 && f.first.is_some()),
        ("no_positive", |f| f.ts.len() == 2 && f.first.is_none()),
        ("no_positive_single", |f| {
            f.ts.len() == 1 && f.first.is_none()
        }),
        ("parallel", |f| f.plane && f.ts.is_empty()),
        ("answer_none", |f| f.first.is_none()),
        ("slides_normal_same", |f| {
            f.first.is_some() && f.similarity && f.normals_agree
        }),
        ("slides_normal_agree_curved", |f| {
            !f.flat && f.first.is_some() && !f.similarity && f.normals_agree && !f.own_part_agrees
        }),
        ("slides_normal_agree_flat", |f| {
            f.flat
                && f.first.is_some()
                && !f.similarity
                && f.normals_agree
                && f.own_part_agrees
                && f.other_parts_agree == Some(false)
        }),
        ("slides_normal_agree_everywhere", |f| {
            f.first.is_some()
                && !f.similarity
                && f.normals_agree
                && f.own_part_agrees
                && f.other_parts_agree == Some(true)
        }),
        ("slides_normal_agree_single", |f| {
            f.first.is_some()
                && !f.similarity
                && f.normals_agree
                && f.own_part_agrees
                && f.other_parts_agree.is_none()
        }),
        ("slides_normal_differs", |f| {
            f.first.is_some() && !f.normals_agree
        }),
        ("slides_normal_why", |f| !f.similarity && !f.normals_agree),
        ("back_side_plane", |f| f.plane && f.back_face),
        ("ray_in_plane", |f| f.plane && f.in_plane),
        ("back_face_cube", |f| f.cube && f.back_face && !f.on_surface),
        ("back_face_from_surface", |f| {
            (f.sphere || f.cube || f.closed) && f.back_face && f.on_surface
        }),
        ("generated_statement_cube", |f| f.cube),
        ("cube_through", |f| {
            f.cube && !f.parallel_outside && f.gap > EPS && f.ts.len() == 2 && !f.in_face_plane
        }),
        ("cube_along", |f| {
            f.cube && !f.parallel_outside && f.gap > EPS && f.in_face_plane && f.ts[0] > EPS
        }),
        ("cube_along_from_face", |f| {
            f.cube && !f.parallel_outside && f.gap > EPS && f.in_face_plane && f.ts[0] < EPS
        }),
        ("cube_touch", |f| {
            f.cube && !f.parallel_outside && zero(f.gap) && f.ts.len() == 1
        }),
        ("cube_miss", |f| {
            f.cube && !f.parallel_outside && f.gap < -EPS && f.ts.is_empty()
        }),
        ("cube_outside", |f| {
            f.cube && f.parallel_outside && f.ts.is_empty()
        }),
        ("cube_parallel_inside", |f| f.cube && f.parallel_inside),
        ("cube_parallel_outside", |f| f.cube && f.parallel_outside),
        ("side_parallel_cylinder", |f| {
            f.cylinder && zero(f.a) && !zero(f.c)
        }),
        ("side_in_surface_cylinder", |f| {
            f.cylinder && zero(f.a) && zero(f.c)
        }),
        ("side_positive", |f| {
            f.cylinder && !zero(f.a) && f.disc > EPS
        }),
        ("side_zero", |f| f.cylinder && !zero(f.a) && zero(f.disc)),
        ("side_negative", |f| {
            f.cylinder && !zero(f.a) && f.disc < -EPS
        }),
        ("side_root_between", |f| f.places.contains(&"between")),
        ("side_root_below", |f| f.places.contains(&"below")),
        ("side_root_above", |f| f.places.contains(&"above")),
        ("caps_parallel", |f| f.closed && f.dy_zero),
        ("caps_cylinder", |f| f.closed && !f.dy_zero),
        ("statement_closed", |f| f.closed),
        ("kept_hits", |f| f.cylinder && f.ts.len() >= 2),
        ("kept_hit", |f| f.cylinder && f.ts.len() == 1),
        ("revolved_none_cylinder", |f| f.cylinder && f.ts.is_empty()),
        ("back_face_cylinder", |f| {
            f.cylinder && f.closed && f.back_face && !f.on_surface
        }),
        ("back_side_cylinder", |f| {
            f.cylinder && !f.closed && f.back_face
        }),
        ("back_face_sphere", |f| {
            f.sphere && f.back_face && !f.on_surface
        }),
        ("generated_statement_unit_plane", |f| f.unit_plane),
        ("generated_statement_plane", |f| f.plane && !f.unit_plane),
        ("generated_statement_sphere", |f| f.sphere),
        ("placed_unmoved", |f| f.unmoved),
        ("placed_by_transformations", |f| !f.unmoved),
    ]
}

fn pick(rng: &mut SplitMix64, lo: i64, hi: i64) -> i64 {
    lo + rng.below((hi - lo + 1) as u64) as i64
}

fn triple(rng: &mut SplitMix64, lo: i64, hi: i64) -> [i64; 3] {
    [pick(rng, lo, hi), pick(rng, lo, hi), pick(rng, lo, hi)]
}

fn nonzero(mut a: [i64; 3]) -> [i64; 3] {
    if a == [0, 0, 0] {
        a[0] = 1;
    }
    a
}

fn placed(plane: Option<Option<([i64; 3], [i64; 3])>>, scale: [i64; 3]) -> Case {
    Case {
        plane,
        cube: false,
        cylinder: None,
        scale,
        quarter_turns: [0, 0, 0],
        translate: [0, 0, 0],
        origin: [0, 0, 0],
        direction: [1, 0, 0],
    }
}

/// The problems: edge families first, then random ones.
pub(crate) fn cases() -> Vec<Case> {
    let mut out = Vec::new();
    for scale in [[1, 1, 1], [2, 2, 2], [1, 2, 3], [3, 2, 1], [2, 1, 1]] {
        let s = scale;
        // From inside, along each axis.
        for dir in [[1, 0, 0], [0, 1, 0], [0, 0, -1], [1, 1, 0]] {
            out.push(Case {
                direction: dir,
                ..placed(None, s)
            });
        }
        // On the surface, leaving and entering.
        for dir in [[1, 0, 0], [-1, 0, 0], [-1, 1, 0]] {
            out.push(Case {
                origin: [s[0], 0, 0],
                direction: dir,
                ..placed(None, s)
            });
        }
        // Tangent, ahead and behind.
        out.push(Case {
            origin: [-10, s[1], 0],
            direction: [1, 0, 0],
            ..placed(None, s)
        });
        out.push(Case {
            origin: [10, s[1], 0],
            direction: [1, 0, 0],
            ..placed(None, s)
        });
        // Through the centre, ahead and behind; a miss.
        out.push(Case {
            origin: [-9, 0, 0],
            direction: [1, 0, 0],
            ..placed(None, s)
        });
        out.push(Case {
            origin: [9, 0, 0],
            direction: [1, 0, 0],
            ..placed(None, s)
        });
        out.push(Case {
            origin: [-9, 5, 0],
            direction: [1, 0, 0],
            ..placed(None, s)
        });
        // Planes: the unit plane from above and below, a given plane, a parallel ray, a
        // ray lying in the unit plane (and parallel to the given one).
        for (origin, dir) in [
            ([0, 3, 0], [1, -1, 0]),
            ([0, -3, 0], [1, -1, 0]),
            ([0, 2, 0], [1, 0, 1]),
            ([0, 0, 0], [1, 0, 1]),
        ] {
            out.push(Case {
                origin,
                direction: dir,
                ..placed(Some(None), s)
            });
            out.push(Case {
                origin,
                direction: dir,
                ..placed(Some(Some(([0, 1, 0], [1, 1, 0]))), s)
            });
        }
    }
    // Cubes: through a face, touching an edge, along a face, from inside, parallel outside,
    // leaving one slab before entering another; under each scale.
    for scale in [[1, 1, 1], [2, 2, 2], [1, 2, 3]] {
        for (origin, direction) in [
            ([-5, 0, 0], [1, 0, 0]),
            ([2, 0, 0], [-1, 1, 0]),
            ([1, -2, 0], [0, 1, 0]),
            ([0, 0, 0], [0, 0, 1]),
            ([2, 0, 0], [0, 1, 0]),
            ([-2, -5, 0], [1, 1, 0]),
            ([-2, -2, -2], [1, 1, 1]),
        ] {
            let s = scale;
            out.push(Case {
                cube: true,
                origin: [origin[0] * s[0], origin[1] * s[1], origin[2] * s[2]],
                direction,
                ..placed(None, s)
            });
        }
    }
    // Cylinders, open and closed: along the axis inside and outside, through the side,
    // grazing it, onto the rim, from inside; under each scale; then seeded placements.
    for scale in [[1, 1, 1], [2, 1, 2], [1, 2, 3]] {
        for closed in [false, true] {
            for (origin, direction) in [
                ([0, -5, 0], [0, 1, 0]),
                ([3, -5, 0], [0, 1, 0]),
                ([1, -5, 0], [0, 1, 0]),
                ([-5, 0, 0], [1, 0, 0]),
                ([-5, 1, 1], [1, 0, 0]),
                ([0, 3, -2], [0, -1, 1]),
                ([0, 0, 0], [1, 1, 0]),
                ([-5, 5, 0], [1, -1, 0]),
            ] {
                let s = scale;
                out.push(Case {
                    cylinder: Some(closed),
                    origin: [origin[0] * s[0], origin[1] * s[1], origin[2] * s[2]],
                    direction,
                    ..placed(None, s)
                });
            }
        }
    }
    let mut rng = SplitMix64::new(20261214);
    for k in 0..60 {
        out.push(Case {
            plane: None,
            cube: false,
            cylinder: Some(k % 2 == 0),
            scale: triple(&mut rng, 1, 3),
            quarter_turns: triple(&mut rng, -2, 2),
            translate: triple(&mut rng, -3, 3),
            origin: triple(&mut rng, -6, 6),
            direction: nonzero(triple(&mut rng, -2, 2)),
        });
    }
    for _ in 0..80 {
        let scale = triple(&mut rng, 1, 3);
        out.push(Case {
            plane: None,
            cube: true,
            cylinder: None,
            scale,
            quarter_turns: triple(&mut rng, -2, 2),
            translate: triple(&mut rng, -3, 3),
            origin: triple(&mut rng, -6, 6),
            direction: nonzero(triple(&mut rng, -2, 2)),
        });
    }
    for k in 0..200 {
        let plane = match k % 4 {
            0 => Some(None),
            1 => Some(Some((
                triple(&mut rng, -2, 2),
                nonzero(triple(&mut rng, -1, 1)),
            ))),
            _ => None,
        };
        let scale = if k % 3 == 0 {
            let s = pick(&mut rng, 1, 3);
            [s, s, s]
        } else {
            triple(&mut rng, 1, 3)
        };
        out.push(Case {
            plane,
            cube: false,
            cylinder: None,
            scale,
            quarter_turns: triple(&mut rng, -2, 2),
            translate: triple(&mut rng, -3, 3),
            origin: triple(&mut rng, -6, 6),
            direction: nonzero(triple(&mut rng, -2, 2)),
        });
    }
    out
}

#[test]
fn every_sentence_printed_is_true_for_its_problem() {
    let claims = claims();
    let (mut problems, mut checked) = (0, 0);
    let mut seen = std::collections::BTreeSet::new();
    for lang in [Lang::Fr, Lang::En] {
        let t = strings(lang, None).unwrap();
        for case in cases() {
            let Ok(problem) = Problem::from_toml(&case.toml(), "case.toml") else {
                panic!("{}", case.toml());
            };
            let options = document::Options {
                lang: Some(lang),
                figure: false,
                ..document::Options::new(Format::Markdown)
            };
            // Every problem is solved: a ray lying in its plane too (no hit).
            let md = document::render_text(&problem, &options).unwrap();
            problems += 1;
            let f = facts(&case);
            for (key, holds) in &claims {
                // A sentence with blanks (PLACED, FACES, KEPT, BOOK) is found by its words
                // between them, every piece of it.
                let mut pieces = vec![t[*key].as_str()];
                for blank in ["PLACED", "FACES", "KEPT", "BOOK"] {
                    pieces = pieces.iter().flat_map(|p| p.split(blank)).collect();
                }
                if pieces.iter().all(|p| md.contains(p)) {
                    checked += 1;
                    seen.insert(*key);
                    assert!(
                        holds(&f),
                        "{lang:?}: \"{key}\" printed but false for\n{}\n{f:?}",
                        case.toml()
                    );
                }
            }
        }
    }
    eprintln!(
        "{problems} documents, {checked} claims checked, {} kinds",
        seen.len()
    );
    // Every kind of sentence was met at least once, so each condition was exercised.
    let missing: Vec<&str> = claims
        .iter()
        .map(|(k, _)| *k)
        .filter(|k| !seen.contains(k))
        .collect();
    assert!(missing.is_empty(), "never printed: {missing:?}");
}

/// The converse for the sentences that choose between cases: a document always says which
/// case its problem is in.
#[test]
fn each_sphere_document_names_its_case() {
    let t = strings(Lang::En, None).unwrap();
    for case in cases()
        .into_iter()
        .filter(|c| c.plane.is_none() && !c.cube && c.cylinder.is_none())
    {
        let problem = Problem::from_toml(&case.toml(), "case.toml").unwrap();
        let options = document::Options {
            lang: Some(Lang::En),
            figure: false,
            ..document::Options::new(Format::Markdown)
        };
        let md = document::render_text(&problem, &options).unwrap();
        let named = [
            "roots_ahead",
            "roots_behind",
            "roots_inside",
            "roots_on_surface",
            "roots_tangent",
            "roots_miss",
        ]
        .iter()
        .filter(|k| md.contains(t[**k].as_str()))
        .count();
        assert_eq!(named, 1, "{}", case.toml());
    }
}

/// The figure's caption names the marks the figure draws and no other: the kept
/// intersection and its normal, other intersections ahead, roots at or behind the origin,
/// no root at all — each sentence printed exactly when the roots' signs, found here with
/// glam, call for it.
#[test]
fn the_figure_caption_names_exactly_the_marks_drawn() {
    type Mark = (&'static str, fn(&Facts) -> bool);
    let marks: [Mark; 4] = [
        ("figure_caption_kept", |f| f.first.is_some()),
        ("figure_caption_others", |f| {
            f.ts.iter().filter(|t| **t > EPS).count() > usize::from(f.first.is_some())
        }),
        ("figure_caption_behind", |f| f.ts.iter().any(|t| *t < EPS)),
        ("figure_caption_no_root", |f| f.ts.is_empty()),
    ];
    let mut seen = [0usize; 4];
    for (k, case) in cases().into_iter().enumerate() {
        let lang = if k % 2 == 0 { Lang::Fr } else { Lang::En };
        let t = strings(lang, None).unwrap();
        let problem = Problem::from_toml(&case.toml(), "case.toml").unwrap();
        let options = document::Options {
            lang: Some(lang),
            figure: true,
            figure_file: Some("case.png".to_owned()),
            // The caption does not depend on the picture: a small one is quick.
            figure_size: (64, 24),
            ..document::Options::new(Format::Markdown)
        };
        let md = document::render_text(&problem, &options).unwrap();
        assert!(md.contains(t["figure_caption"].as_str()), "{md}");
        let f = facts(&case);
        for (n, (key, holds)) in marks.iter().enumerate() {
            let printed = md.contains(t[*key].as_str());
            assert_eq!(
                printed,
                holds(&f),
                "{lang:?}: \"{key}\" printed: {printed}, for\n{}\n{f:?}",
                case.toml()
            );
            seen[n] += usize::from(printed);
        }
    }
    assert!(
        seen.iter().all(|&n| n > 0),
        "each caption sentence met: {seen:?}"
    );
}

#[test]
fn the_steps_letters_run_on_without_a_gap() {
    // On every problem of the families above, hit or miss, in both languages: the bold
    // letters of a step's parts are a), b), c), … in order, none skipped (a miss has no
    // choice of t, so its normal's part is c), not d)).
    let (mut documents, mut misses) = (0, 0);
    for lang in [Lang::Fr, Lang::En] {
        for case in cases() {
            let problem = Problem::from_toml(&case.toml(), "case.toml").unwrap();
            let options = document::Options {
                lang: Some(lang),
                figure: false,
                ..document::Options::new(Format::Markdown)
            };
            let md = document::render_text(&problem, &options).unwrap();
            documents += 1;
            for section in md.split("\n### ").skip(1) {
                let letters: Vec<char> = section
                    .lines()
                    .filter_map(|l| l.strip_prefix("**"))
                    .filter_map(|l| {
                        let mut c = l.chars();
                        let letter = c.next()?;
                        (c.next() == Some(')') && letter.is_ascii_lowercase()).then_some(letter)
                    })
                    .collect();
                let expected: Vec<char> = ('a'..).take(letters.len()).collect();
                assert_eq!(letters, expected, "{lang:?}:\n{}\n{section}", case.toml());
            }
            misses += usize::from(md.contains("**c)** ") && !md.contains("**d)** "));
        }
    }
    assert!(
        documents > 500 && misses > 20,
        "{documents} documents, {misses} misses"
    );
}

#[test]
fn a_box_behind_the_origin_and_a_parallel_slab_say_what_they_mean() {
    // The group's box, the unit sphere's moved to z = −10, lies behind the origin: its slab
    // along z gives t in [−11, −9], so the line meets it and nothing in it is ahead. Along
    // x and y the ray is parallel, its origin inside both slabs: they set no bound.
    let toml = "[[objects]]\nname = \"g\"\nshape = \"group\"\ntranslate = [0, 0, -10]\n\
                [[objects.children]]\nname = \"s\"\nshape = \"sphere\"\n\
                [ray]\norigin = [0, 0, 0]\ndirection = [0, 0, 1]\n";
    let input = raysteps::problem::Input::from_toml(toml, "behind.toml").unwrap();
    for lang in [Lang::En, Lang::Fr] {
        let t = strings(lang, None).unwrap();
        let options = document::Options {
            lang: Some(lang),
            figure: false,
            ..document::Options::new(Format::Markdown)
        };
        let md = document::render_input_text(&input, &options).unwrap();
        assert!(md.contains(&t["box_behind"]), "{md}");
        assert!(!md.contains(&t["mesh_box_hit"]), "{md}");
        assert!(md.contains(&t["mesh_axis_inside"]), "{md}");
    }
}

/// `=` joins only equal values (#39 sentence 6): an elementary matrix with a rounded entry
/// is written with `\approx`, one whose entries are all exact with `=`, in every mode, for
/// the matrix and its inverse each. The condition, checked here independently: an angle's
/// cosine and sine are exact in a float mode only at multiples of 90°, and a scale's
/// inverse only where 1/k is a binary fraction.
#[test]
fn a_rounded_elementary_matrix_is_written_approximately() {
    let cases: [(&str, &str, &str, [bool; 2]); 6] = [
        ("rotate = [0, 37, 0]", "auto", "R_y", [false, false]),
        ("rotate = [0, 0, 45]", "f64", "R_z", [false, false]),
        ("rotate = [0, 0, 45]", "exact", "R_z", [true, true]),
        ("rotate = [0, 0, 90]", "f64", "R_z", [true, true]),
        ("scale = [2, 4, 1]", "f32", "\\mathrm{Sc}", [true, true]),
        ("scale = [3, 2, 1]", "f64", "\\mathrm{Sc}", [true, false]),
    ];
    for (placement, precision, symbol, exact) in cases {
        let toml = format!(
            "[object]\nshape = \"sphere\"\n{placement}\n[ray]\norigin = [0, 0, -5]\ndirection = [0, 0.1, 1]\n"
        );
        let problem = Problem::from_toml(&toml, "p.toml").unwrap();
        let options = document::Options {
            lang: Some(Lang::En),
            figure: false,
            precision: match precision {
                "auto" => document::Precision::Auto,
                "exact" => document::Precision::Exact,
                "f64" => document::Precision::F64,
                _ => document::Precision::F32,
            },
            ..document::Options::new(Format::Markdown)
        };
        let md = String::from_utf8(document::render(&problem, &options).unwrap().body).unwrap();
        let line = md
            .lines()
            .find(|l| {
                l.starts_with(&format!("$${symbol}("))
                    || l.starts_with(&format!("$${symbol}\\left("))
            })
            .unwrap_or_else(|| panic!("{placement} {precision}: no {symbol} line\n{md}"));
        let (forward, inverse) = line.split_once("\\qquad").unwrap();
        for (part, exact) in [(forward, exact[0]), (inverse, exact[1])] {
            let relation = if exact {
                " = \\begin{pmatrix}"
            } else {
                " \\approx \\begin{pmatrix}"
            };
            assert!(part.contains(relation), "{placement} {precision}: {line}");
        }
    }
}
