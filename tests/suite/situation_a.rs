//! The slides' Situation A, solved exactly. The expected values are worked by hand from
//! the slides' formulas (section 6) and were cross-checked with SymPy:
//! r₀(object) = (3√2/2, −3√2/4, 0), v(object) = (−√2/2, √2/4, 0), A = 5/8, B = −15/4,
//! C = 37/8, Δ = 5/2, t = (15/4 ∓ √(5/2))/(5/4) = 3 ∓ 2√10/5.

use raysteps::exact::Exact;
use raysteps::geometry::linalg::{Mat4, Vec3};
use raysteps::geometry::shape::AnyWork;
use raysteps::problem::Problem;
use raysteps::solve::{Solution, solve};

fn x(text: &str) -> Exact {
    Exact::parse(text).unwrap()
}

fn v(texts: [&str; 3]) -> Vec3<Exact> {
    Vec3::new(x(texts[0]), x(texts[1]), x(texts[2]))
}

fn m(rows: [[&str; 4]; 4]) -> Mat4<Exact> {
    Mat4 {
        rows: rows.map(|r| r.map(x)),
    }
}

fn solution() -> Solution<Exact> {
    solve::<Exact>(&Problem::situation_a()).unwrap()
}

#[test]
fn part_a_object_to_world_matrix() {
    // Tr·Rz(45°)·Sc(3, 2, 1): the columns of Rz scaled by 3 and 2, then the translation.
    let expected = m([
        ["3*sqrt(2)/2", "-sqrt(2)", "0", "-3"],
        ["3*sqrt(2)/2", "sqrt(2)", "0", "1"],
        ["0", "0", "1", "0"],
        ["0", "0", "0", "1"],
    ]);
    assert_eq!(solution().object_to_world, expected);
}

#[test]
fn part_a_world_to_object_matrix() {
    // Sc⁻¹·Rz(−45°)·Tr(3, −1, 0): rows of Rz(−45°) divided by 3 and 2, then applied to (3, −1, 0).
    let expected = m([
        ["sqrt(2)/6", "sqrt(2)/6", "0", "sqrt(2)/3"],
        ["-sqrt(2)/4", "sqrt(2)/4", "0", "-sqrt(2)"],
        ["0", "0", "1", "0"],
        ["0", "0", "0", "1"],
    ]);
    let s = solution();
    assert_eq!(s.world_to_object, expected);
    assert!(s.inverse_checks);
    // The closed-form inverse agrees with elimination.
    assert_eq!(s.object_to_world.try_inverse().unwrap(), expected);
}

#[test]
fn step_1_the_ray_in_object_space() {
    let s = solution();
    assert_eq!(s.ray_object.origin, v(["3*sqrt(2)/2", "-3*sqrt(2)/4", "0"]));
    assert_eq!(s.ray_object.direction, v(["-sqrt(2)/2", "sqrt(2)/4", "0"]));
    // The slides' images: M⁻¹·o = (√2/3, −√2, 0) and M⁻¹·v = M⁻¹·o + v(object).
    assert_eq!(
        s.ray_object.world_origin_image,
        v(["sqrt(2)/3", "-sqrt(2)", "0"])
    );
    assert_eq!(
        s.ray_object.direction_image,
        v(["sqrt(2)/3 - sqrt(2)/2", "-sqrt(2) + sqrt(2)/4", "0"])
    );
}

#[test]
fn step_2_the_quadratic_and_its_roots() {
    let s = solution();
    let AnyWork::Sphere(q) = &s.work else {
        panic!("a sphere")
    };
    assert_eq!(
        (q.a.clone(), q.b.clone(), q.c.clone()),
        (x("5/8"), x("-15/4"), x("37/8"))
    );
    assert_eq!(q.discriminant, x("5/2"));
    assert_eq!(q.roots[..], [x("3 - 2*sqrt(10)/5"), x("3 + 2*sqrt(10)/5")]);
    assert_eq!(s.first_hit, Some(0));
    assert_eq!(q.roots[0].to_plain(), "3 - 2*sqrt(10)/5");
    assert_eq!(q.roots[0].to_decimal(7).to_string(), "1.735089");
}

#[test]
fn step_2_the_hit_point_in_object_space() {
    // (3√2/2, −3√2/4) + t·(−√2/2, √2/4) at t = 3 − 2√10/5: (√2/2·2√10/5, −√2/4·2√10/5).
    let hit = &solution().hits[0];
    assert_eq!(hit.point_object, v(["2*sqrt(5)/5", "-sqrt(5)/5", "0"]));
    assert_eq!(hit.point_object.dot(&hit.point_object), Exact::one());
}

#[test]
fn step_3_the_normal_by_the_inverse_transpose() {
    let hit = &solution().hits[0];
    assert_eq!(hit.normal_object, v(["2*sqrt(5)/5", "-sqrt(5)/5", "0"]));
    // (M⁻¹)ᵀ·n = (√2/6·2√5/5 + √2/4·√5/5, √2/6·2√5/5 − √2/4·√5/5) = (7√10/60, √10/60),
    // normalised by |·| = √10·√50/60: (7√2/10, √2/10).
    assert_eq!(
        hit.normal_world_raw,
        v(["7*sqrt(10)/60", "sqrt(10)/60", "0"])
    );
    assert_eq!(hit.normal_world, v(["7*sqrt(2)/10", "sqrt(2)/10", "0"]));
}

#[test]
fn step_3_the_slides_normal_differs_by_18_43_degrees() {
    let hit = &solution().hits[0];
    // M·n = (3√2/2·2√5/5 + √2·√5/5, 3√2/2·2√5/5 − √2·√5/5) = (4√10/5, 2√10/5) → (2√5/5, √5/5).
    assert_eq!(hit.normal_slides, v(["2*sqrt(5)/5", "sqrt(5)/5", "0"]));
    // cos θ = n·n' = 14√10/50 + √10/50 = 3√10/10; θ = acos(0.948683…) = 18.4349°.
    let cos = hit.normal_world.dot(&hit.normal_slides);
    assert_eq!(cos, x("3*sqrt(10)/10"));
    assert!((cos.to_f64().acos().to_degrees() - 18.4349488).abs() < 1e-6);
}

#[test]
fn part_c_t_is_the_same_in_both_spaces() {
    for hit in &solution().hits {
        assert_eq!(hit.point_world, hit.point_world_from_object);
    }
    let first = &solution().hits[0];
    // (3, 4, 0) + (3 − 2√10/5)·(−2, −1, 0).
    assert_eq!(
        first.point_world,
        v(["-3 + 4*sqrt(10)/5", "1 + 2*sqrt(10)/5", "0"])
    );
}

#[test]
fn the_same_solver_in_f64_agrees() {
    let exact = solution();
    let float = solve::<f64>(&Problem::situation_a()).unwrap();
    let close = |a: f64, b: &Exact| (a - b.to_f64()).abs() <= 1e-12 * b.to_f64().abs().max(1.0);
    assert_eq!(float.hits.len(), 2);
    for (hf, he) in float.hits.iter().zip(&exact.hits) {
        assert!(close(hf.t, &he.t));
        for (a, b) in hf
            .normal_world
            .to_array()
            .iter()
            .zip(he.normal_world.to_array().iter())
        {
            assert!(close(*a, b));
        }
    }
}
