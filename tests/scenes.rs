//! Scenes: several objects, the camera's ray through a pixel, the visible hit. The
//! expected values are The Ray Tracer Challenge's (chapters 7 and 8), worked by hand from
//! its formulas, or an f64 brute force written here with glam.

use raysteps::Exact;
use raysteps::problem::{Input, Scene};
use raysteps::solve::scene::{HitRef, solve_scene};

fn scene(toml: &str) -> Scene {
    match Input::from_toml(toml, "scene.toml").unwrap() {
        Input::Scene(s) => *s,
        Input::Problem(_) => panic!("a one-object problem, not a scene"),
    }
}

fn exact(text: &str) -> Exact {
    Exact::parse(text).unwrap()
}

/// The book's default world: a unit sphere, and a sphere scaled by 0.5 inside it.
const DEFAULT_WORLD: &str = r#"
[[objects]]
shape = "sphere"
[[objects]]
shape = "sphere"
scale = 0.5
"#;

fn camera_scene(camera: &str) -> Scene {
    scene(&format!("{DEFAULT_WORLD}\n[camera]\n{camera}"))
}

#[test]
fn intersect_a_world_with_a_ray() {
    // "Intersect a world with a ray": 4 intersections, t = 4, 4.5, 5.5, 6.
    let s = solve_scene::<Exact>(&scene(&format!(
        "{DEFAULT_WORLD}\n[ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n"
    )))
    .unwrap();
    let ts: Vec<Exact> = s.order.iter().map(|r| s.t(*r).clone()).collect();
    assert_eq!(ts, ["4", "9/2", "11/2", "6"].map(exact));
    let objects: Vec<usize> = s.order.iter().map(|r| r.object).collect();
    assert_eq!(objects, [0, 1, 1, 0]);
    assert_eq!(s.first_hit, Some(HitRef { object: 0, hit: 0 }));
    assert!(s.ties.is_empty());
}

#[test]
fn the_pixel_size_for_a_horizontal_canvas() {
    // 200×125, fov π/2: pixel size 0.01.
    let c = solve_scene::<Exact>(&camera_scene(
        "from = [0, 0, 0]\nto = [0, 0, -1]\nup = [0, 1, 0]\nfov = 90\nsize = [200, 125]\npixel = [0, 0]\n",
    ))
    .unwrap()
    .camera
    .unwrap();
    assert_eq!(c.pixel_size, exact("1/100"));
    assert_eq!(c.half_width, exact("1"));
    assert_eq!(c.half_height, exact("5/8"));
}

#[test]
fn the_pixel_size_for_a_vertical_canvas() {
    // 125×200, fov π/2: pixel size 0.01.
    let c = solve_scene::<Exact>(&camera_scene(
        "from = [0, 0, 0]\nto = [0, 0, -1]\nup = [0, 1, 0]\nfov = 90\nsize = [125, 200]\npixel = [0, 0]\n",
    ))
    .unwrap()
    .camera
    .unwrap();
    assert_eq!(c.pixel_size, exact("1/100"));
    assert_eq!(c.half_width, exact("5/8"));
    assert_eq!(c.half_height, exact("1"));
}

fn ray_of(camera: &str) -> ([Exact; 3], [Exact; 3]) {
    let c = solve_scene::<Exact>(&camera_scene(camera))
        .unwrap()
        .camera
        .unwrap();
    (c.origin.to_array(), c.direction.to_array())
}

#[test]
fn a_ray_through_the_center_of_the_canvas() {
    let (origin, direction) = ray_of(
        "from = [0, 0, 0]\nto = [0, 0, -1]\nup = [0, 1, 0]\nfov = 90\nsize = [201, 101]\npixel = [100, 50]\n",
    );
    assert_eq!(origin, ["0", "0", "0"].map(exact));
    assert_eq!(direction, ["0", "0", "-1"].map(exact));
}

#[test]
fn a_ray_through_a_corner_of_the_canvas() {
    // The book: direction (0.66519, 0.33259, -0.66851). By hand: the pixel's centre is
    // (1 − 0.5·2/201, 101/201 − 0.5·2/201, −1) = (200/201, 100/201, −1), and its direction
    // that point divided by its length √(200² + 100² + 201²)/201 = √90401/201.
    let (origin, direction) = ray_of(
        "from = [0, 0, 0]\nto = [0, 0, -1]\nup = [0, 1, 0]\nfov = 90\nsize = [201, 101]\npixel = [0, 0]\n",
    );
    assert_eq!(origin, ["0", "0", "0"].map(exact));
    let n = exact("sqrt(90401)");
    assert_eq!(
        direction,
        [exact("200") / &n, exact("100") / &n, exact("-201") / &n,]
    );
    let book = [0.66519, 0.33259, -0.66851];
    for (d, b) in direction.iter().zip(book) {
        assert!((d.to_f64() - b).abs() < 5e-6);
    }
}

#[test]
fn a_ray_when_the_camera_is_transformed() {
    // The book's camera transform rotation_y(π/4)·translation(0, −2, 5) puts the eye at
    // (0, 2, −5) looking along (√2/2, 0, −√2/2); the centre pixel's ray is that.
    let (origin, direction) = ray_of(
        "from = [0, 2, -5]\nto = [\"sqrt(2)/2\", 2, \"-5 - sqrt(2)/2\"]\nup = [0, 1, 0]\nfov = 90\nsize = [201, 101]\npixel = [100, 50]\n",
    );
    assert_eq!(origin, ["0", "2", "-5"].map(exact));
    assert_eq!(direction, ["sqrt(2)/2", "0", "-sqrt(2)/2"].map(exact));
}

#[test]
fn an_arbitrary_view_transformation() {
    // from (1, 3, 2) to (4, −2, 8), up (1, 1, 0): the book's matrix to 5 decimals.
    let c = solve_scene::<Exact>(&camera_scene(
        "from = [1, 3, 2]\nto = [4, -2, 8]\nup = [1, 1, 0]\nfov = 90\nsize = [10, 10]\npixel = [0, 0]\n",
    ))
    .unwrap()
    .camera
    .unwrap();
    let book = [
        [-0.50709, 0.50709, 0.67612, -2.36643],
        [0.76772, 0.60609, 0.12122, -2.82843],
        [-0.35857, 0.59761, -0.71714, 0.00000],
        [0.00000, 0.00000, 0.00000, 1.00000],
    ];
    for (row, book_row) in c.view.rows.iter().zip(book) {
        for (x, b) in row.iter().zip(book_row) {
            assert!((x.to_f64() - b).abs() < 5e-6, "{} against {b}", x.to_f64());
        }
    }
    assert!(c.inverse_checks);
    // up is not perpendicular to the line of sight: |left|² = 1 − (f·û)² = 1 − 4/140.
    assert_eq!(c.left_length2, exact("34/35"));
}

#[test]
fn the_view_transform_looking_in_positive_z_direction() {
    // The book: scaling(−1, 1, −1).
    let c = solve_scene::<Exact>(&camera_scene(
        "from = [0, 0, 0]\nto = [0, 0, 1]\nup = [0, 1, 0]\nfov = 90\nsize = [10, 10]\npixel = [0, 0]\n",
    ))
    .unwrap()
    .camera
    .unwrap();
    let expected = [
        ["-1", "0", "0", "0"],
        ["0", "1", "0", "0"],
        ["0", "0", "-1", "0"],
        ["0", "0", "0", "1"],
    ];
    for (row, e) in c.view.rows.iter().zip(expected) {
        assert_eq!(row.clone(), e.map(exact));
    }
}

#[test]
fn the_view_transform_moves_the_world() {
    // The book: from (0, 0, 8) to (0, 0, 0) gives translation(0, 0, −8).
    let c = solve_scene::<Exact>(&camera_scene(
        "from = [0, 0, 8]\nto = [0, 0, 0]\nup = [0, 1, 0]\nfov = 90\nsize = [10, 10]\npixel = [0, 0]\n",
    ))
    .unwrap()
    .camera
    .unwrap();
    let expected = [
        ["1", "0", "0", "0"],
        ["0", "1", "0", "0"],
        ["0", "0", "1", "-8"],
        ["0", "0", "0", "1"],
    ];
    for (row, e) in c.view.rows.iter().zip(expected) {
        assert_eq!(row.clone(), e.map(exact));
    }
}
