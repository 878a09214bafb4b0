//! Every explanatory sentence a correction prints is true for its problem.
//!
//! A few hundred problems (seeded random ones and edge families: rays from inside, on the
//! surface, tangent, behind, parallel to a plane, the unit plane, uniform and non-uniform
//! scales; cubes through a face, an edge, along a face, from inside, parallel outside) are rendered in both languages; each catalogue sentence found in a document is
//! checked against its condition evaluated here, independently of raysteps' solver, with
//! glam in f64 on the problem's own numbers. The problems use integers and quarter turns,
//! so every quantity is a small rational: a tolerance of 1e-9 tells zero from non-zero.

use glam::{DMat4, DVec3};
use raysteps::class::variants::SplitMix64;
use raysteps::document::{self, Format, strings};
use raysteps::problem::{Lang, Problem};

const EPS: f64 = 1e-9;

/// A problem as the test knows it: the shape, the slides' factors and the ray.
#[derive(Clone, Debug)]
struct Case {
    /// `None` for the sphere; `Some(None)` for the unit plane; `Some(Some((point, normal)))`.
    plane: Option<Option<([i64; 3], [i64; 3])>>,
    /// The cube [−1, 1]³ (then `plane` is `None`).
    cube: bool,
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
    fn toml(&self) -> String {
        let shape = match self.plane {
            None if self.cube => "shape = \"cube\"\n".to_owned(),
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
    parallel_outside: bool,
    /// Sphere: A, B, C, Δ in object space.
    c: f64,
    disc: f64,
    /// Every t, ascending.
    ts: Vec<f64>,
    first: Option<f64>,
    /// At the first hit: the object normal's dot with the object direction, and the angle
    /// between the inverse transpose's world normal and M·n.
    back_face: bool,
    normals_agree: bool,
    similarity: bool,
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
        sphere: case.plane.is_none() && !case.cube,
        plane: case.plane.is_some(),
        cube: case.cube,
        gap: 0.0,
        parallel_inside: false,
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
        normals_agree: false,
        similarity: {
            let s = case.scale.map(i64::abs);
            s[0] == s[1] && s[1] == s[2]
        },
    };
    let normal_at = |p: DVec3| -> DVec3 {
        match case.plane {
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
        None if case.cube => {
            let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
            for a in 0..3 {
                if zero(dir[a]) {
                    if o[a].abs() <= 1.0 + EPS {
                        f.parallel_inside = true;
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
        }
    }
    f.first = f.ts.iter().copied().find(|t| *t > EPS);
    if let Some(t) = f.first {
        let n_o = normal_at(o + dir * t);
        f.back_face = n_o.dot(dir) > EPS;
        let by_inverse_transpose = inv.transpose().transform_vector3(n_o).normalize();
        let by_slides = m.transform_vector3(n_o).normalize();
        f.normals_agree = by_inverse_transpose.dot(by_slides) > 1.0 - 1e-12;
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
            f.sphere && f.first.is_some() && !f.similarity && f.normals_agree
        }),
        ("slides_normal_agree_flat", |f| {
            !f.sphere && f.first.is_some() && !f.similarity && f.normals_agree
        }),
        ("slides_normal_differs", |f| {
            f.first.is_some() && !f.normals_agree
        }),
        ("slides_normal_why", |f| !f.similarity && !f.normals_agree),
        ("back_face_plane", |f| f.plane && f.back_face),
        ("back_face_cube", |f| f.cube && f.back_face),
        ("generated_statement_cube", |f| f.cube),
        ("cube_through", |f| {
            f.cube && !f.parallel_outside && f.gap > EPS && f.ts.len() == 2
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
        ("back_face_sphere", |f| f.sphere && f.back_face),
        ("generated_statement_unit_plane", |f| f.unit_plane),
        ("generated_statement_plane", |f| f.plane && !f.unit_plane),
        ("generated_statement_sphere", |f| f.sphere),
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
        scale,
        quarter_turns: [0, 0, 0],
        translate: [0, 0, 0],
        origin: [0, 0, 0],
        direction: [1, 0, 0],
    }
}

/// The problems: edge families first, then random ones.
fn cases() -> Vec<Case> {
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
        // Planes: the unit plane from above and below, a given plane, a parallel ray.
        for (origin, dir) in [
            ([0, 3, 0], [1, -1, 0]),
            ([0, -3, 0], [1, -1, 0]),
            ([0, 2, 0], [1, 0, 1]),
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
    let mut rng = SplitMix64::new(20261214);
    for _ in 0..80 {
        let scale = triple(&mut rng, 1, 3);
        out.push(Case {
            plane: None,
            cube: true,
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
            let Ok(md) = document::render_text(&problem, &options) else {
                // Only a ray lying in its plane is refused.
                assert!(case.plane.is_some(), "{}", case.toml());
                continue;
            };
            problems += 1;
            let f = facts(&case);
            for (key, holds) in &claims {
                let sentence = &t[*key];
                if md.contains(sentence.as_str()) {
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
    for case in cases().into_iter().filter(|c| c.plane.is_none() && !c.cube) {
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
