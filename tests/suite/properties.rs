//! Properties of the whole pipeline on random problems (proptest), all checked exactly:
//! M·M⁻¹ = I; t is the same in both spaces (the world hit is M times the object hit); the
//! world normal is perpendicular to the surface's tangent plane in world space; and the f64
//! solution lies within its stated bound of the exact one.

use proptest::prelude::*;
use raysteps::exact::Exact;
use raysteps::geometry::linalg::Vec3;
use raysteps::interval::Interval;
use raysteps::problem::Problem;
use raysteps::solve::{Formulas, solve, solve_with};

prop_compose! {
    fn problems()(
        plane in prop::bool::weighted(0.3),
        scale in prop::array::uniform3(1i64..5),
        turns in prop::array::uniform3(-6i64..7),
        translate in prop::array::uniform3(-3i64..4),
        origin in prop::array::uniform3(-6i64..7),
        direction in prop::array::uniform3(-2i64..3),
        normal in prop::array::uniform3(-1i64..2),
    ) -> Problem {
        let v = |a: [i64; 3]| format!("[{}, {}, {}]", a[0], a[1], a[2]);
        let shape = if plane {
            format!("shape = \"plane\"\npoint = [0, 0, 0]\nnormal = {}\n", v(if normal == [0, 0, 0] { [0, 1, 0] } else { normal }))
        } else {
            "shape = \"sphere\"\n".to_owned()
        };
        let text = format!(
            "[object]\n{shape}scale = {}\nrotate = {}\ntranslate = {}\n[ray]\norigin = {}\ndirection = {}\n",
            v(scale),
            v(turns.map(|k| 15 * k)),
            v(translate),
            v(origin),
            v(if direction == [0, 0, 0] { [1, 0, 0] } else { direction }),
        );
        Problem::from_toml(&text, "property").unwrap()
    }
}

/// A vector perpendicular to `n` (n ≠ 0): n × e for the axis e that gives a non-zero one.
fn perpendicular(n: &Vec3<Exact>) -> Vec3<Exact> {
    let axes = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
        .map(|a| Vec3::new(Exact::from(a[0]), Exact::from(a[1]), Exact::from(a[2])));
    axes.iter()
        .map(|e| {
            Vec3::new(
                &n.y * &e.z - &n.z * &e.y,
                &n.z * &e.x - &n.x * &e.z,
                &n.x * &e.y - &n.y * &e.x,
            )
        })
        .find(|c| !c.is_zero())
        .unwrap()
}

fn cross(a: &Vec3<Exact>, b: &Vec3<Exact>) -> Vec3<Exact> {
    Vec3::new(
        &a.y * &b.z - &a.z * &b.y,
        &a.z * &b.x - &a.x * &b.z,
        &a.x * &b.y - &a.y * &b.x,
    )
}

fn exact_of(v: f64) -> Exact {
    Exact::from_f64(v).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn the_pipeline_holds_exactly(problem in problems()) {
        // Every problem is solved: a ray lying in its plane too (no hit).
        let s = solve_with::<Exact>(&problem, Formulas::Textbook).unwrap();
        prop_assert!(s.inverse_checks);
        prop_assert!(s.object_to_world.mul(&s.world_to_object).is_identity());
        for h in &s.hits {
            // The same t in both spaces: r₀ + v·t = M·(r₀(object) + v(object)·t).
            prop_assert_eq!(&h.point_world, &h.point_world_from_object);
            // The normal is perpendicular to both tangent directions, carried to world space.
            let u = perpendicular(&h.normal_object);
            let w = cross(&h.normal_object, &u);
            for tangent in [u, w] {
                let world_tangent = s.object_to_world.transform_vector(&tangent);
                prop_assert!(h.normal_world_raw.dot(&world_tangent).is_zero());
                prop_assert!(h.normal_world.dot(&world_tangent).is_zero());
            }
            prop_assert_eq!(h.normal_world.dot(&h.normal_world), Exact::one());
        }
    }

    #[test]
    fn f64_lies_within_its_bound(problem in problems()) {
        let (Ok(exact), Ok(float), Ok(twin)) = (
            solve_with::<Exact>(&problem, Formulas::Textbook),
            solve::<f64>(&problem),
            solve::<Interval<f64>>(&problem),
        ) else {
            return Ok(());
        };
        prop_assume!(raysteps::solve::decided(&twin));
        prop_assert_eq!(float.first_hit.is_some(), exact.first_hit.is_some());
        prop_assert_eq!(float.hits.len(), exact.hits.len());
        for ((e, f), i) in exact.hits.iter().zip(&float.hits).zip(&twin.hits) {
            let (lo, hi) = (exact_of(i.t.lo), exact_of(i.t.hi));
            prop_assert!(lo <= e.t && e.t <= hi, "exact t {} outside [{}, {}]", e.t, i.t.lo, i.t.hi);
            prop_assert!(i.t.lo <= f.t && f.t <= i.t.hi, "f64 t {} outside [{}, {}]", f.t, i.t.lo, i.t.hi);
            for (k, (ec, ic)) in e.point_world.to_array().iter().zip(i.point_world.to_array()).enumerate() {
                prop_assert!(exact_of(ic.lo) <= *ec && *ec <= exact_of(ic.hi), "point[{}]", k);
            }
        }
    }
}
