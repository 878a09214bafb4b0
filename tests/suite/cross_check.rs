//! The exact pipeline against an independent f64 computation with glam on random problems:
//! glam builds M = T·Rz·Ry·Rx·S with its own constructors, inverts it with its own general
//! inverse, and solves the slides' quadratic. Every value agrees within 1e-9 relative, and
//! hit or miss agrees wherever glam's discriminant is clear of zero.

use glam::{DMat4, DVec3};
use proptest::prelude::*;
use raysteps::exact::Exact;
use raysteps::geometry::shape::AnyWork;
use raysteps::geometry::shape::{AnyShape, Sphere};
use raysteps::geometry::transform;
use raysteps::problem::{Object, Problem, Ray};
use raysteps::solve::solve;

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0)
}

fn close3(a: DVec3, b: [f64; 3]) -> bool {
    close(a.x, b[0]) && close(a.y, b[1]) && close(a.z, b[2])
}

prop_compose! {
    fn problems()(
        scale in prop::array::uniform3(1i64..5),
        turns in prop::array::uniform3(-8i64..8),
        translate in prop::array::uniform3(-4i64..5),
        origin in prop::array::uniform3(-9i64..10),
        direction in prop::array::uniform3(-3i64..4),
    ) -> (Problem, [f64; 12]) {
        let problem = Problem {
            title: None,
            statement: None,
            lang: None,
            object: Object {
                name: None,
                shape: AnyShape::Sphere(Sphere),
                transform: transform::slides_order(
                    scale.map(Exact::from),
                    turns.map(|k| Exact::from(15 * k)),
                    translate.map(Exact::from),
                ),
                slides_order: true,
                inexact_angles: Vec::new(),
                place: None,
                material: Default::default(),
            },
            ray: Ray { origin: origin.map(Exact::from), direction: direction.map(Exact::from) },
            ray_place: None,
            unlit_material: false,
            far: Default::default(),
            read_in_f64: None,
        };
        let mut raw = [0.0; 12];
        for (k, v) in scale.iter().chain(&turns).chain(&translate).chain(&direction).enumerate() {
            raw[k] = *v as f64;
        }
        (problem, raw)
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 120, ..ProptestConfig::default() })]

    #[test]
    fn exact_and_glam_agree((problem, raw) in problems()) {
        prop_assume!(raw[9..12].iter().any(|&d| d != 0.0));
        let f = |v: &[Exact; 3]| DVec3::new(v[0].to_f64(), v[1].to_f64(), v[2].to_f64());
        let (s, k, t) = (DVec3::new(raw[0], raw[1], raw[2]), [raw[3], raw[4], raw[5]], DVec3::new(raw[6], raw[7], raw[8]));
        let rad = |turns: f64| (15.0 * turns).to_radians();
        let m = DMat4::from_translation(t)
            * DMat4::from_rotation_z(rad(k[2]))
            * DMat4::from_rotation_y(rad(k[1]))
            * DMat4::from_rotation_x(rad(k[0]))
            * DMat4::from_scale(s);
        let inv = m.inverse();
        let (r0, v) = (f(&problem.ray.origin), f(&problem.ray.direction));
        let (ro, vo) = (inv.transform_point3(r0), inv.transform_vector3(v));
        let (a, b, c) = (vo.dot(vo), 2.0 * ro.dot(vo), ro.dot(ro) - 1.0);
        let disc = b * b - 4.0 * a * c;

        let exact = solve::<Exact>(&problem).unwrap();
        let AnyWork::Sphere(q) = &exact.work else { unreachable!() };
        prop_assert!(close(a, q.a.to_f64()) && close(b, q.b.to_f64()) && close(c, q.c.to_f64()));
        prop_assert!(close(disc, q.discriminant.to_f64()));
        for i in 0..4 {
            for j in 0..4 {
                prop_assert!(close(m.col(j)[i], exact.object_to_world.rows[i][j].to_f64()));
                prop_assert!(close(inv.col(j)[i], exact.world_to_object.rows[i][j].to_f64()));
            }
        }
        if disc.abs() > 1e-6 * (b * b).max(1.0) {
            prop_assert_eq!(disc > 0.0, !exact.hits.is_empty());
        }
        if disc > 1e-6 * (b * b).max(1.0) {
            let t1 = (-b - disc.sqrt()) / (2.0 * a);
            let hit = &exact.hits[0];
            prop_assert!(close(t1, hit.t.to_f64()));
            let p_world = r0 + v * t1;
            let n_world = (inv.transpose().transform_vector3(ro + vo * t1)).normalize();
            let to = |v: &raysteps::geometry::linalg::Vec3<Exact>| v.to_array().map(|c| c.to_f64());
            prop_assert!(close3(p_world, to(&hit.point_world)));
            prop_assert!(close3(n_world, to(&hit.normal_world)));
        }
    }
}
