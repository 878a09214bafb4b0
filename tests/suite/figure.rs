//! The figure's pixels against geometry computed here, independently of the renderer:
//! points are projected with glam's own `look_at_rh` and `perspective_rh` from the camera
//! each panel reports, the ellipsoid is tested as a quadric in f64 built from the slides'
//! matrices, and the Situation A points are the values worked by hand in situation_a.rs.

use crate::common::threads;
use glam::camera::rh;
use glam::{DMat4, DVec3, Vec2, Vec3};
use raysteps::figure::{self, BACKGROUND, Camera, Figure, HIT, Scene};
use raysteps::problem::{EXAMPLES, Problem};
use raysteps::solve::solve;

const W: u32 = 960;
const H: u32 = 360;

fn figure_of(problem: &Problem) -> Figure {
    let s = solve::<f64>(problem).unwrap();
    figure::render(&Scene::from_solution(&s), W, H, &figure::Labels::default())
}

/// The pixel where a point appears, by glam's view and projection matrices.
fn project(camera: &Camera, x0: u32, p: Vec3) -> Vec2 {
    let view = rh::view::look_at_mat4(camera.eye, camera.eye + camera.forward, camera.up);
    let fov = 2.0 * camera.tan_half_fov.atan();
    let aspect = camera.width as f32 / camera.height as f32;
    let ndc = rh::proj::opengl::perspective(fov, aspect, 0.01, 1000.0)
        .project_point3(view.transform_point3(p));
    Vec2::new(
        (ndc.x + 1.0) * 0.5 * camera.width as f32 + x0 as f32,
        (1.0 - ndc.y) * 0.5 * camera.height as f32,
    )
}

fn pixel(f: &Figure, at: Vec2) -> [u8; 3] {
    f.pixel(at.x as u32, at.y as u32)
}

fn to_u8(c: [f32; 3]) -> [u8; 3] {
    c.map(|v| (v * 255.0 + 0.5) as u8)
}

fn is_ray(c: [u8; 3]) -> bool {
    c[0] > 150 && c[1] < 90 && c[2] < 90
}

fn is_object(c: [u8; 3]) -> bool {
    u16::from(c[2]) > u16::from(c[0]) + 40 && c[2] >= c[1]
}

/// Situation A's M(object→world) = Tr(−3, 1, 0)·Rz(45°)·Sc(3, 2, 1), in f64 with glam.
fn situation_a_matrix() -> DMat4 {
    DMat4::from_translation(DVec3::new(-3.0, 1.0, 0.0))
        * DMat4::from_rotation_z(45f64.to_radians())
        * DMat4::from_scale(DVec3::new(3.0, 2.0, 1.0))
}

/// Whether a camera ray through a pixel meets the ellipsoid M·(unit sphere).
fn sees_ellipsoid(camera: &Camera, x0: u32, at: Vec2, m: DMat4) -> bool {
    let (x, y) = (at.x as f64 - x0 as f64, at.y as f64);
    let aspect = camera.width as f64 / camera.height as f64;
    let t = camera.tan_half_fov as f64;
    let sx = (2.0 * x / camera.width as f64 - 1.0) * t * aspect;
    let sy = (1.0 - 2.0 * y / camera.height as f64) * t;
    let d = camera.forward.as_dvec3() + camera.right.as_dvec3() * sx + camera.up.as_dvec3() * sy;
    let inv = m.inverse();
    let (o, d) = (
        inv.transform_point3(camera.eye.as_dvec3()),
        inv.transform_vector3(d),
    );
    let (a, b, c) = (d.dot(d), 2.0 * o.dot(d), o.dot(o) - 1.0);
    b * b - 4.0 * a * c >= 0.0 && (-b + (b * b - 4.0 * a * c).sqrt()) > 0.0
}

#[test]
fn the_first_hit_carries_the_hit_marker_in_both_panels() {
    let f = figure_of(&Problem::situation_a());
    let r10 = 10f32.sqrt();
    // World: (3, 4, 0) + (3 − 2√10/5)(−2, −1, 0). Object: (2√5/5, −√5/5, 0).
    let world_hit = Vec3::new(-3.0 + 4.0 * r10 / 5.0, 1.0 + 2.0 * r10 / 5.0, 0.0);
    let r5 = 5f32.sqrt();
    let object_hit = Vec3::new(2.0 * r5 / 5.0, -r5 / 5.0, 0.0);
    for (panel, hit) in f.panels.iter().zip([world_hit, object_hit]) {
        let at = project(&panel.camera, panel.x, hit);
        assert_eq!(pixel(&f, at), to_u8(HIT), "at {at}");
    }
}

#[test]
fn the_ellipsoid_fills_its_silhouette_and_nothing_else() {
    let f = figure_of(&Problem::situation_a());
    let m = situation_a_matrix();
    let panel = &f.panels[0];
    // Inside: halfway up the ellipsoid's own y axis, away from the ray through its centre.
    let inside = m.transform_point3(DVec3::new(0.2, 0.55, 0.0)).as_vec3();
    let at = project(&panel.camera, panel.x, inside);
    assert!(sees_ellipsoid(&panel.camera, panel.x, at, m));
    assert!(is_object(pixel(&f, at)), "{:?} at {at}", pixel(&f, at));
    // Outside: every pixel of a grid over the world panel whose camera ray misses the
    // ellipsoid, away from the drawn ray and the label, shows the scene's background
    // (sky or ground), never the object.
    let ray_a = project(&panel.camera, panel.x, Vec3::new(3.0, 4.0, 0.0));
    let ray_b = project(
        &panel.camera,
        panel.x,
        Vec3::new(3.0, 4.0, 0.0) + Vec3::new(-2.0, -1.0, 0.0) * 5.1,
    );
    let mut checked = 0;
    for gy in (40..H).step_by(7) {
        for gx in (5..W / 2 - 5).step_by(11) {
            let at = Vec2::new(gx as f32 + 0.5, gy as f32 + 0.5);
            let far_from_ray = distance_to_segment(at, ray_a, ray_b) > 20.0;
            if far_from_ray && !sees_ellipsoid(&panel.camera, panel.x, at, m) {
                assert!(!is_object(pixel(&f, at)), "{:?} at {at}", pixel(&f, at));
                checked += 1;
            }
        }
    }
    // Far away the ground fades into the background colour itself.
    let top = pixel(&f, Vec2::new(W as f32 / 2.0 - 3.0, 2.0));
    let bg = to_u8(BACKGROUND);
    assert!(
        (0..3).all(|i| top[i].abs_diff(bg[i]) <= 3),
        "{top:?} vs {bg:?}"
    );
    assert!(checked > 50, "only {checked} background pixels checked");
}

fn distance_to_segment(p: Vec2, a: Vec2, b: Vec2) -> f32 {
    let ab = b - a;
    let t = ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0);
    p.distance(a + ab * t)
}

/// Every ray-coloured pixel of a panel lies on the projected segment (within the line's
/// half width and the arrow head's), and the segment's pixels away from the marks are
/// ray-coloured.
fn check_ray(f: &Figure, panel: usize, origin: Vec3, direction: Vec3, end: f32, samples: &[f32]) {
    let p = &f.panels[panel];
    let a = project(&p.camera, p.x, origin);
    let b = project(&p.camera, p.x, origin + direction * end);
    let mut red = 0;
    // The panel is the camera's picture; the legend band under it has its own ray sample.
    for y in 0..p.camera.height {
        for x in p.x..p.x + p.camera.width {
            if is_ray(f.pixel(x, y)) {
                let at = Vec2::new(x as f32 + 0.5, y as f32 + 0.5);
                let allowed = if at.distance(b) < 14.0 { 9.0 } else { 3.0 };
                assert!(
                    distance_to_segment(at, a, b) <= allowed,
                    "panel {panel}: a ray pixel at {at}, off the line"
                );
                red += 1;
            }
        }
    }
    // At least the visible third of the segment (inside the object it is drawn faint).
    assert!(
        red as f32 > a.distance(b) / 3.0,
        "panel {panel}: only {red} ray pixels"
    );
    for t in samples {
        let at = project(&p.camera, p.x, origin + direction * *t);
        assert!(
            is_ray(pixel(f, at)),
            "panel {panel}, t = {t}: {:?} at {at}",
            pixel(f, at)
        );
    }
}

#[test]
fn the_ray_lies_on_its_projected_line() {
    let problem = Problem::situation_a();
    let f = figure_of(&problem);
    let end = Scene::from_solution(&solve::<f64>(&problem).unwrap()).ray_end();
    // Outside the ellipsoid: before t₁ ≈ 1.735 and after t₂ ≈ 4.265, away from the marks.
    check_ray(
        &f,
        0,
        Vec3::new(3.0, 4.0, 0.0),
        Vec3::new(-2.0, -1.0, 0.0),
        end,
        &[0.45, 0.8, 1.1, 4.6],
    );
    // In object space, the same t on the transformed ray (3√2/2, −3√2/4) + t(−√2/2, √2/4).
    let s = std::f32::consts::SQRT_2;
    check_ray(
        &f,
        1,
        Vec3::new(1.5 * s, -0.75 * s, 0.0),
        Vec3::new(-0.5 * s, 0.25 * s, 0.0),
        end,
        &[0.3, 4.6],
    );
}

#[test]
fn a_miss_still_draws_the_ray() {
    let text = EXAMPLES.iter().find(|(n, _)| *n == "miss").unwrap().1;
    let problem = Problem::from_toml(text, "miss").unwrap();
    let f = figure_of(&problem);
    // From (3, 4, 0) along (−1, 1, 0), as far as the drawn segment goes.
    let end = Scene::from_solution(&solve::<f64>(&problem).unwrap()).ray_end();
    for k in 1..4 {
        let t = end * k as f32 / 5.0;
        let at = project(
            &f.panels[0].camera,
            f.panels[0].x,
            Vec3::new(3.0 - t, 4.0 + t, 0.0),
        );
        assert!(is_ray(pixel(&f, at)), "t = {t}: {:?}", pixel(&f, at));
    }
}

#[test]
fn the_same_problem_gives_the_same_bytes() {
    let a = figure_of(&Problem::situation_a()).png();
    let b = figure_of(&Problem::situation_a()).png();
    assert_eq!(a, b);
    let decoder = png::Decoder::new(std::io::Cursor::new(a));
    let reader = decoder.read_info().unwrap();
    assert_eq!((reader.info().width, reader.info().height), (W, H));
}

/// The legend under the panels shows every mark and the hits' t in the document's words:
/// Situation A's t₁ ≈ 1.735 and t₂ ≈ 4.265 (tests/situation_a.rs), the first one kept.
#[test]
fn the_legend_names_the_marks_and_the_hits() {
    let problem = Problem::situation_a();
    let f = figure_of(&problem);
    let band_top = f.panels[0].camera.height;
    assert!(band_top + 40 <= H, "a legend band of {} px", H - band_top);
    // The legend's text is dark on the background (antialiased: its strokes' cores are
    // under 120 in every channel); count its dark pixels per row band.
    let dark = |y0: u32, y1: u32| {
        (y0..y1)
            .flat_map(|y| (0..W).map(move |x| (x, y)))
            .filter(|&(x, y)| f.pixel(x, y).iter().all(|c| *c < 120))
            .count()
    };
    assert!(dark(band_top, band_top + 24) > 500, "no first legend row");
    assert!(dark(band_top + 24, H) > 300, "no second legend row");
    let scene = Scene::from_solution(&solve::<f64>(&problem).unwrap());
    let texts: Vec<String> = figure::hit_legend(&scene, &figure::Labels::default())
        .into_iter()
        .map(|h| h.text)
        .collect();
    assert_eq!(texts, ["t1 = 1.735 (kept)", "t2 = 4.265"]);
    // From the centre of the unit sphere along x: t = -1 is a root behind the origin,
    // drawn hollow and named rejected; t = 1 is kept.
    let inside = Problem::from_toml(
        "[object]\nshape = \"sphere\"\n[ray]\norigin = [0, 0, 0]\ndirection = [1, 0, 0]\n",
        "inside",
    )
    .unwrap();
    let scene = Scene::from_solution(&solve::<f64>(&inside).unwrap());
    let legend = figure::hit_legend(&scene, &figure::Labels::default());
    assert_eq!(legend[0].text, "t1 = -1.000 (rejected)");
    assert!(legend[0].hollow && !legend[0].kept);
    assert_eq!(legend[1].text, "t2 = 1.000 (kept)");
    assert!(legend[1].kept && !legend[1].hollow);
}

#[test]
fn the_figure_is_the_same_on_one_thread_and_on_all() {
    // Rows are traced in parallel and a pixel gets its 2×2 samples only at an edge; each
    // pixel's colour depends on its own rays, so the bytes do not depend on the threads.
    let problem = Problem::situation_a();
    let draw = || figure_of(&problem).png();
    let (one, many) = threads::on_one_and_four_threads(draw);
    assert_eq!(one, many);
}

/// The legend in either language fits in the figure (nothing written over its right
/// edge), and it names the faint ray only when a part of the ray is hidden, and the normal
/// only when one is drawn: Situation A's ray runs inside the ellipsoid between its two
/// hits t > 0; `miss.toml`'s ray has no root and passes beside its sphere in both panels.
#[test]
fn the_legend_fits_and_names_only_what_is_drawn() {
    use raysteps::document::{self, Format};
    use raysteps::problem::Lang;
    // The PNG's pixels as RGB rows of W.
    let decode = |png: Vec<u8>| {
        let mut reader = png::Decoder::new(std::io::Cursor::new(png))
            .read_info()
            .unwrap();
        let info = reader.info();
        assert_eq!((info.width, info.height), (W, H));
        assert_eq!(info.color_type, png::ColorType::Rgb);
        let mut rgb = vec![0; reader.output_buffer_size().unwrap()];
        reader.next_frame(&mut rgb).unwrap();
        rgb
    };
    let miss = Problem::from_toml(include_str!("../../examples/miss.toml"), "miss.toml").unwrap();
    for problem in [&Problem::situation_a(), &miss] {
        for lang in [Lang::Fr, Lang::En] {
            let options = document::Options {
                lang: Some(lang),
                ..document::Options::new(Format::Markdown)
            };
            let rgb = decode(document::figure_png(problem, &options).unwrap());
            let dark_at_edge = (H - 48..H)
                .flat_map(|y| (W - 3..W).map(move |x| ((y * W + x) * 3) as usize))
                .filter(|&i| rgb[i..i + 3].iter().all(|c| *c < 60))
                .count();
            assert_eq!(
                dark_at_edge, 0,
                "{lang:?}: the legend runs over the right edge"
            );
        }
    }
    let labels = figure::Labels::default();
    let names = |problem: &Problem| figure_of(problem).legend;
    let a = names(&Problem::situation_a());
    assert_eq!(
        a[..4],
        [&labels.origin, &labels.ray, &labels.hidden, &labels.normal].map(|s| s.clone())
    );
    let m = names(&miss);
    assert_eq!(m, [labels.origin.clone(), labels.ray.clone()]);
}

/// A teacher's catalogue may name the marks at any length: the legend then draws its text at
/// half size, and shortens the longest labels (ending in "..") until each row fits the
/// figure's width; labels that fit at the usual size are drawn whole.
#[test]
fn long_labels_are_fitted_to_the_legend() {
    let s = solve::<f64>(&Problem::situation_a()).unwrap();
    let scene = Scene::from_solution(&s);
    let dark_at_right_edge = |f: &Figure| {
        (H - 48..H)
            .flat_map(|y| (W - 3..W).map(move |x| (x, y)))
            .filter(|&(x, y)| f.pixel(x, y).iter().all(|c| *c < 60))
            .count()
    };
    let ink = |f: &Figure| {
        (H - 48..H)
            .flat_map(|y| (0..W).map(move |x| (x, y)))
            .filter(|&(x, y)| f.pixel(x, y).iter().all(|c| *c < 60))
            .count()
    };
    let usual = figure::render(&scene, W, H, &figure::Labels::default());
    // Four marks of 60 characters, mostly "m" (DejaVu Sans's "m" is 0.97 em: 8.8 px at
    // half size, 17.5 at the usual): some 4 × 530 = 2100 px even at half size, too wide for
    // 960, so the labels are shortened.
    let long = |word: &str| format!("{word} {}", "m".repeat(59 - word.len()));
    let labels = figure::Labels {
        origin: long("origin"),
        ray: long("ray"),
        hidden: long("hidden"),
        normal: long("normal"),
        ..figure::Labels::default()
    };
    let fitted = figure::render(&scene, W, H, &labels);
    assert_eq!(dark_at_right_edge(&fitted), 0, "{:?}", fitted.legend);
    for (drawn, asked) in
        fitted.legend[..4]
            .iter()
            .zip([&labels.origin, &labels.ray, &labels.hidden, &labels.normal])
    {
        let kept = drawn
            .strip_suffix("..")
            .unwrap_or_else(|| panic!("{drawn:?} not shortened"));
        assert!(
            asked.starts_with(kept) && kept.len() > 5,
            "{drawn:?} from {asked:?}"
        );
    }
    // The hits' row is the usual one, at half size.
    assert_eq!(fitted.legend[4..], usual.legend[4..]);
    assert!(ink(&fitted) > 0);
    // Labels a little too long for the usual size fit at half size, whole.
    let labels = figure::Labels {
        origin: long("origin"),
        ..figure::Labels::default()
    };
    let half = figure::render(&scene, W, H, &labels);
    assert_eq!(half.legend[0], labels.origin);
    assert_eq!(dark_at_right_edge(&half), 0);
}

/// The figure counts the camera rays it traced: one for each panel pixel, and four more
/// for each pixel on an edge between regions — Situation A has outlines, so some, and no
/// more than every pixel's four.
#[test]
fn the_figure_counts_its_camera_rays() {
    let f = figure_of(&Problem::situation_a());
    let pixels: u64 = f
        .panels
        .iter()
        .map(|p| u64::from(p.camera.width) * u64::from(p.camera.height))
        .sum();
    let extra = f.camera_rays - pixels;
    assert!(
        extra > 0 && extra.is_multiple_of(4) && extra <= 4 * pixels,
        "{extra} of {pixels}"
    );
}

/// The figure of a built-in example, a one-object problem or a scene, in f64.
fn example_figure(name: &str) -> (figure::World, Figure) {
    example_figure_at(name, W, H)
}

/// The figure of example `name` at `w` × `h` pixels, with its world.
fn example_figure_at(name: &str, w: u32, h: u32) -> (figure::World, Figure) {
    let text = EXAMPLES.iter().find(|(n, _)| *n == name).unwrap().1;
    let world = match raysteps::problem::Input::from_toml(text, name).unwrap() {
        raysteps::problem::Input::Problem(p) => {
            figure::World::single(Scene::from_solution(&solve::<f64>(&p).unwrap()))
        }
        raysteps::problem::Input::Scene(s) => {
            figure::World::from_scene(&raysteps::solve::scene::solve_scene::<f64>(&s).unwrap())
        }
    };
    let f = figure::render_world(&world, w, h, &figure::Labels::default());
    (world, f)
}

/// Whether some pixel within `r` of `at` passes `test`.
fn near(f: &Figure, at: Vec2, r: i32, test: impl Fn([u8; 3]) -> bool) -> bool {
    (-r..=r).any(|dy| {
        (-r..=r).any(|dx| {
            let (x, y) = (at.x as i32 + dx, at.y as i32 + dy);
            x >= 0 && y >= 0 && test(f.pixel(x as u32, y as u32))
        })
    })
}

#[test]
fn a_groups_box_is_drawn_faint_and_the_hit_triangle_outlined() {
    // The instances example (worked in tests/answers/instances-boxes-en.toml): chair 2's
    // box in the world is x in [1/2, 3/2], y in [9/20, 3/2], z in [−1/2, 1/2], met; chair
    // 1's is x in [−3/2, −1/2], missed. Two groups (each instance holding the model's
    // objects), each bounded.
    let (world, f) = example_figure("instances");
    assert_eq!(world.boxes.len(), 2);
    let hits: Vec<bool> = world.boxes.iter().map(|b| b.hit).collect();
    assert_eq!(hits, [false, true]);
    let (lo, hi) = world.boxes[1].corners.iter().fold(
        (Vec3::splat(f32::MAX), Vec3::splat(f32::MIN)),
        |(lo, hi), c| (lo.min(*c), hi.max(*c)),
    );
    assert!(lo.distance(Vec3::new(0.5, 0.45, -0.5)) < 1e-5, "{lo}");
    assert!(hi.distance(Vec3::new(1.5, 1.5, 0.5)) < 1e-5, "{hi}");
    assert_eq!(world.boxes[0].edges().count(), 12);
    // The top front edge of each chair's box, drawn blue over the ground.
    let camera = f.panels[0].camera;
    let bluish = |c: [u8; 3]| u16::from(c[2]) > u16::from(c[0]) + 25;
    for x in [-1.0, 1.0] {
        let at = project(&camera, 0, Vec3::new(x, 1.5, -0.5));
        assert!(near(&f, at, 2, bluish), "no box edge near {at}");
    }
    assert!(f.legend.iter().any(|l| l == "group box"), "{:?}", f.legend);
    assert!(!f.legend.iter().any(|l| l == "hit triangle"));
    // The mesh example (tests/answers/mesh-right.toml): the ray hits triangle 4, (0, 1, 0),
    // (1, 0, 0), (0, 0, −1) in object space; its edge from (0, 1, 0) to (0, 0, −1) is
    // outlined in yellow in the object panel.
    let (world, f) = example_figure("mesh");
    let corners = world.objects[0].hit_triangle.unwrap();
    assert_eq!(
        corners,
        [
            Vec3::new(0.0, 1.0, 0.0),
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(0.0, 0.0, -1.0)
        ]
    );
    let panel = f.panels[1];
    let yellow = |c: [u8; 3]| c[0] > 200 && c[1] > 185 && c[2] < 120;
    let at = project(&panel.camera, panel.x, Vec3::new(0.0, 0.5, -0.5));
    assert!(near(&f, at, 2, yellow), "no outline near {at}");
    assert!(
        f.legend.iter().any(|l| l == "hit triangle"),
        "{:?}",
        f.legend
    );
    // Situation A has neither.
    let (_, f) = example_figure("situation-a");
    assert!(
        !f.legend
            .iter()
            .any(|l| l == "group box" || l == "hit triangle")
    );
}

#[test]
fn the_legend_names_every_mark_drawn_and_only_those() {
    let names = |f: &Figure| -> Vec<String> { f.legend.clone() };
    let has = |f: &Figure, label: &str| names(f).iter().any(|l| l == label);
    // The camera example: its camera, no light.
    let (world, f) = example_figure("camera");
    assert!(world.camera.is_some());
    assert!(has(&f, "camera") && !has(&f, "light"), "{:?}", f.legend);
    // The glass example: a light, a reflected and a refracted ray, no camera.
    let (world, f) = example_figure("glass");
    assert!(
        world.bounces.iter().any(|b| b.refracted) && world.bounces.iter().any(|b| !b.refracted)
    );
    for label in ["light", "reflected", "refracted"] {
        assert!(has(&f, label), "{label}: {:?}", f.legend);
    }
    assert!(!has(&f, "camera") && !has(&f, "shadow ray blocked"));
    // A floor lit by a light at its own height, hidden by a sphere standing on it between
    // the point (3, 0, 0) and the light (−10, 0, 0): the blocked shadow ray is named.
    let text = "[[objects]]\nshape = \"plane\"\n[[objects]]\nshape = \"sphere\"\ntranslate = [0, 1, 0]\n\
        [[lights]]\nposition = [-10, 0, 0]\n[ray]\norigin = [3, 5, 0]\ndirection = [0, -1, 0]\n";
    let raysteps::problem::Input::Scene(scene) =
        raysteps::problem::Input::from_toml(text, "s.toml").unwrap()
    else {
        panic!("a scene")
    };
    let world =
        figure::World::from_scene(&raysteps::solve::scene::solve_scene::<f64>(&scene).unwrap());
    assert!(world.lights[0].shadowed);
    let f = figure::render_world(&world, W, H, &figure::Labels::default());
    assert!(
        has(&f, "shadow ray blocked") && has(&f, "light"),
        "{:?}",
        f.legend
    );
    assert!(!has(&f, "reflected") && !has(&f, "refracted"));
    // Situation A: none of them.
    let (_, f) = example_figure("situation-a");
    for label in [
        "camera",
        "light",
        "shadow ray blocked",
        "reflected",
        "refracted",
    ] {
        assert!(!has(&f, label), "{label}: {:?}", f.legend);
    }
}

/// A floor is the ground (#29): the example scene's floor, the plane y = −2 under every
/// object's centre and every mark, is drawn as the ground at its height — grey, with its
/// grid — not as a blue patch floating over a ground of its own (its patch was centred on
/// the hit (−9, −2, 0), the ray (3, 4, 0) + t·(−2, −1, 0) at t = 6, half a side of at
/// least 0.6 of the ray's length): around the hit the pixels are ground.
/// A scene whose ray bounces is seen from the side its ray comes from: the mirror's ray
/// starts at z = −3, so its world panel's eye is on the −z side; Situation A's, in the
/// xy-plane, keeps the front view (+z).
#[test]
fn a_floor_is_the_ground_and_a_mirror_is_seen_from_the_rays_side() {
    let (_, f) = example_figure("scene");
    let camera = f.panels[0].camera;
    for p in [
        Vec3::new(-6.0, -2.0, 2.0),
        Vec3::new(-11.0, -2.0, -2.0),
        Vec3::new(-9.0, -2.0, 3.0),
    ] {
        let at = project(&camera, 0, p);
        let c = pixel(&f, at);
        assert!(!is_object(c), "the floor at {p} drawn as an object: {c:?}");
        let spread = c.iter().max().unwrap() - c.iter().min().unwrap();
        assert!(spread < 40, "not the ground's grey at {p}: {c:?}");
    }
    let (_, mirror) = example_figure("mirror");
    assert!(
        mirror.panels[0].camera.eye.z < 0.0,
        "{:?}",
        mirror.panels[0].camera
    );
    let (_, a) = example_figure("situation-a");
    assert!(a.panels[0].camera.eye.z > 0.0);
}

#[test]
fn the_axes_names_are_placed_where_they_cover_no_object() {
    // The mesh example: the world's z axis ends inside the blue pyramid's outline, where
    // its name, drawn at the arrow's tip, covered the pyramid. Each name is now beside its
    // arrow where no pixel under it is the pyramid's blue (the ground and the sky are
    // grey, the names grey).
    // The arm: in the finger's own space the cube holds the whole of its axes.
    for name in ["mesh", "arm"] {
        for (w, h) in [(W, H), (480, 180), (1920, 720)] {
            check_labels(&example_figure_at(name, w, h).1, w);
        }
    }
}

/// Six names (x, y, z in each panel), none over a blue pixel.
fn check_labels(f: &Figure, w: u32) {
    let names: Vec<&str> = f.labels.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(names, ["x", "y", "z", "x", "y", "z"], "at {w} px");
    // The objects' blue (not the normal's green, whose blue also exceeds its red).
    let blue = |c: [u8; 3]| {
        i32::from(c[2]) > i32::from(c[0]) + 40 && i32::from(c[2]) > i32::from(c[1]) + 20
    };
    for (name, [x, y, bw, bh]) in &f.labels {
        for py in (*y as u32)..((y + bh) as u32).min(f.height) {
            for px in (*x as u32)..((x + bw) as u32).min(f.width) {
                assert!(
                    !blue(f.pixel(px, py)),
                    "at {w} px, {name} at ({x}, {y}) covers the object at ({px}, {py})"
                );
            }
        }
    }
}
