//! Lights, shadows and Phong shading at the visible point: The Ray Tracer Challenge's
//! scenarios (chapters 6 and 8) with the book's published values, each problem written as
//! a scene. Exact arithmetic needs no epsilon offset for the shadow ray; where that makes a
//! value differ from the book's, the test says why.

use raysteps::Exact;
use raysteps::problem::{Input, Scene};
use raysteps::solve::scene::solve_scene;
use raysteps::solve::shading::Shading;

fn scene(toml: &str) -> Scene {
    match Input::from_toml(toml, "lit.toml").unwrap() {
        Input::Scene(s) => *s,
        Input::Problem(_) => panic!("a scene"),
    }
}

fn shading(toml: &str) -> Shading<Exact> {
    solve_scene::<Exact>(&scene(toml)).unwrap().shading.unwrap()
}

fn colour(s: &Shading<Exact>) -> [f64; 3] {
    std::array::from_fn(|k| s.colour[k].value())
}

fn close(got: [f64; 3], book: [f64; 3]) {
    for (g, b) in got.iter().zip(book) {
        assert!((g - b).abs() < 5e-5, "{got:?} against the book's {book:?}");
    }
}

/// The plane z = 0 facing −z (the unit plane y = 0 turned by −90° about x, so that its
/// normal (0, 1, 0) becomes (0, 0, −1)), seen along +z through the origin: the book's
/// "position = point(0, 0, 0), normalv = vector(0, 0, −1)" with the default material.
fn surface(eye: &str, direction: &str, light: &str) -> String {
    format!(
        "[[objects]]\nshape = \"plane\"\nrotate = [-90, 0, 0]\n\
         [ray]\norigin = {eye}\ndirection = {direction}\n\
         [[lights]]\nposition = {light}\n"
    )
}

#[test]
fn lighting_with_the_eye_between_the_light_and_the_surface() {
    let s = shading(&surface("[0, 0, -1]", "[0, 0, 1]", "[0, 0, -10]"));
    // ambient 0.1 + diffuse 0.9 + specular 0.9 (reflect·eye = 1, 1^200 = 1).
    close(colour(&s), [1.9, 1.9, 1.9]);
    assert!(!s.inside && !s.lights[0].shadowed);
}

#[test]
fn lighting_with_the_eye_offset_45_degrees() {
    // eyev = (0, √2/2, −√2/2): the eye on the ray back from the origin.
    let s = shading(&surface("[0, 1, -1]", "[0, -1, 1]", "[0, 0, -10]"));
    close(colour(&s), [1.0, 1.0, 1.0]);
    // reflect·eye = √2/2, and (√2/2)^200 = 2^-100: the specular term is 0.9·2^-100.
    let p = s.lights[0].power.unwrap();
    assert!(p.0 <= 2f64.powi(-100) && 2f64.powi(-100) <= p.1);
}

#[test]
fn lighting_with_the_eye_opposite_the_surface_and_the_light_offset_45_degrees() {
    let s = shading(&surface("[0, 0, -1]", "[0, 0, 1]", "[0, 10, -10]"));
    // 0.1 + 0.9·√2/2 = 0.7364 exactly from ambient and diffuse; reflectv =
    // (0, −√2/2, −√2/2) gives reflect·eye = √2/2, so the highlight 0.9·2^-100 is there,
    // far below the book's fifth digit.
    close(colour(&s), [0.7364, 0.7364, 0.7364]);
    assert_eq!(
        s.colour[0].exact,
        Exact::parse("1/10 + 9*sqrt(2)/20").unwrap()
    );
    let (lo, hi) = s.colour[0].specular;
    assert!(lo <= 0.9 * 2f64.powi(-100) && 0.9 * 2f64.powi(-100) <= hi && hi < 1e-30);
}

#[test]
fn lighting_with_the_eye_in_the_path_of_the_reflection_vector() {
    let s = shading(&surface("[0, -1, -1]", "[0, 1, 1]", "[0, 10, -10]"));
    close(colour(&s), [1.6364, 1.6364, 1.6364]);
}

#[test]
fn lighting_with_the_light_behind_the_surface() {
    let s = shading(&surface("[0, 0, -1]", "[0, 0, 1]", "[0, 0, 10]"));
    // Only the ambient term: 0.1, exactly.
    assert_eq!(s.colour[0].exact, Exact::parse("1/10").unwrap());
    assert!(s.colour[0].is_exact());
    assert!(s.lights[0].light_dot_normal.to_f64() < 0.0);
}

/// The book's default world: a light at (−10, 10, −10), a sphere of colour (0.8, 1, 0.6)
/// (diffuse 0.7, specular 0.2) and a sphere of radius 0.5 inside it.
fn default_world(ray: &str, light: &str) -> String {
    format!(
        "[[objects]]\nshape = \"sphere\"\nmaterial = {{ colour = [0.8, 1.0, 0.6], diffuse = 0.7, specular = 0.2 }}\n\
         [[objects]]\nshape = \"sphere\"\nscale = 0.5\n\
         [[lights]]\nposition = {light}\n{ray}"
    )
}

#[test]
fn shading_an_intersection() {
    let s = shading(&default_world(
        "[ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n",
        "[-10, 10, -10]",
    ));
    close(colour(&s), [0.38066, 0.47583, 0.2855]);
}

#[test]
fn shading_an_intersection_from_the_inside() {
    // The book shades the inner sphere's hit at t = 0.5 with the light at (0, 0.25, 0).
    let s = shading(&default_world(
        "[ray]\norigin = [0, 0, 0]\ndirection = [0, 0, 1]\n",
        "[0, 0.25, 0]",
    ));
    assert!(s.inside, "the eye is inside the small sphere");
    close(colour(&s), [0.90498, 0.90498, 0.90498]);
}

#[test]
fn the_shadow_when_an_object_is_between_the_point_and_the_light() {
    // The book's "shade_hit() is given an intersection in shadow": a light at (0, 0, −10),
    // a sphere at the origin and one at (0, 0, 10); the ray from (0, 0, 5) meets the second
    // at t = 4, whose light is hidden by the first: only the ambient 0.1.
    let s = shading(
        "[[objects]]\nshape = \"sphere\"\n[[objects]]\nshape = \"sphere\"\ntranslate = [0, 0, 10]\n\
         [[lights]]\nposition = [0, 0, -10]\n\
         [ray]\norigin = [0, 0, 5]\ndirection = [0, 0, 1]\n",
    );
    assert!(s.lights[0].shadowed);
    close(colour(&s), [0.1, 0.1, 0.1]);
    // The first sphere blocks at s = 10/19 and 11/19... of the way (worked by hand: from
    // (0, 0, 9) toward (0, 0, −10), z = 9 − 19s meets |z| = 1 at s = 8/19 and 10/19).
    let blocker = s.lights[0].shadow.iter().find(|h| h.object == 0).unwrap();
    assert_eq!(
        blocker.s,
        ["8/19", "10/19"].map(|x| Exact::parse(x).unwrap())
    );
}

#[test]
fn the_surface_itself_does_not_shadow_its_point() {
    // The point is on the sphere: its own root s = 0 is not a shadow (the book needs an
    // epsilon offset for this; exact arithmetic does not).
    let s = shading(
        "[[objects]]\nshape = \"sphere\"\n[[lights]]\nposition = [-10, 10, -10]\n\
         [ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n",
    );
    // Its roots along P + s(L − P): s = 0, the point itself, and s = −18/281 behind it
    // (|P + s(L − P)|² = 1 with P = (0, 0, −1), L − P = (−10, 10, −9): 281s² + 18s = 0).
    let own = &s.lights[0].shadow[0];
    assert_eq!(own.s, ["-18/281", "0"].map(|x| Exact::parse(x).unwrap()));
    assert!(own.blocking.is_none() && !s.lights[0].shadowed);
}
