//! Lights, shadows and Phong shading at the visible point: The Ray Tracer Challenge's
//! scenarios (chapters 6 and 8) with the book's published values, each problem written as
//! a scene. Exact arithmetic needs no epsilon offset for the shadow ray; where that makes a
//! value differ from the book's, the test says why.

use crate::common::lit;
use lit::{document, say};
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
    let (lo, hi) = s.lights[0].power.unwrap().to_f64_bounds();
    assert!(lo <= 2f64.powi(-100) && 2f64.powi(-100) <= hi);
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
    let (lo, hi) = s.colour[0].specular.to_f64_bounds();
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
        blocker.values,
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
    assert_eq!(
        own.values,
        ["-18/281", "0"].map(|x| Exact::parse(x).unwrap())
    );
    assert!(own.kept.is_none() && !s.lights[0].shadowed);
}

/// The `lit` example shaded again by an f64 Phong written here with glam: the ellipsoid
/// M = Tr(−3, 1, 0)·Rz(45°)·Sc(3, 2, 1) and the floor y = −2, the slides' ray, two lights.
#[test]
fn the_lit_example_matches_an_f64_phong_written_here() {
    use glam::{DMat4, DVec3};
    let m = DMat4::from_translation(DVec3::new(-3.0, 1.0, 0.0))
        * DMat4::from_rotation_z(std::f64::consts::FRAC_PI_4)
        * DMat4::from_scale(DVec3::new(3.0, 2.0, 1.0));
    let inv = m.inverse();
    // Every t > 1e-9 of a ray with the two objects.
    let hits = |o: DVec3, d: DVec3| -> Vec<(f64, usize)> {
        let (oo, dd) = (inv.transform_point3(o), inv.transform_vector3(d));
        let (a, b, c) = (dd.dot(dd), 2.0 * oo.dot(dd), oo.dot(oo) - 1.0);
        let disc = b * b - 4.0 * a * c;
        let mut out = Vec::new();
        if disc >= 0.0 {
            out.push(((-b - disc.sqrt()) / (2.0 * a), 0));
            out.push(((-b + disc.sqrt()) / (2.0 * a), 0));
        }
        if d.y != 0.0 {
            out.push(((-2.0 - o.y) / d.y, 1));
        }
        out.retain(|(t, _)| *t > 1e-9);
        out.sort_by(|x, y| x.0.total_cmp(&y.0));
        out
    };
    let (o, v) = (DVec3::new(3.0, 4.0, 0.0), DVec3::new(-2.0, -1.0, 0.0));
    let (t, k) = hits(o, v)[0];
    assert_eq!(k, 0, "the ellipsoid is seen");
    let p = o + v * t;
    let n = (inv.transpose().transform_vector3(inv.transform_point3(p))).normalize();
    let eye = -v.normalize();
    let colour = DVec3::new(1.0, 0.2, 0.2);
    let (ka, kd, ks, shininess) = (0.1, 0.7, 0.3, 50);
    let mut total = DVec3::ZERO;
    for (light, intensity) in [
        (DVec3::new(10.0, 10.0, 0.0), 1.0),
        (DVec3::new(0.0, -10.0, 0.0), 0.5),
    ] {
        let effective = colour * intensity;
        total += effective * ka;
        // Hidden when the ray toward the light meets an object before it (u in (ε, 1)).
        let shadowed = hits(p + (light - p) * 1e-9, light - p)
            .iter()
            .any(|(u, _)| *u < 1.0);
        let l = (light - p).normalize();
        let ldn = l.dot(n);
        if shadowed || ldn <= 0.0 {
            continue;
        }
        total += effective * kd * ldn;
        let r = n * 2.0 * ldn - l;
        let rde = r.dot(eye);
        if rde > 0.0 {
            total += DVec3::splat(intensity * ks * rde.powi(shininess));
        }
    }
    let text = raysteps::problem::EXAMPLES
        .iter()
        .find(|(n, _)| *n == "lit")
        .unwrap()
        .1;
    let s = shading(text);
    assert!(
        !s.lights[0].shadowed && s.lights[1].shadowed,
        "the light under the floor is hidden"
    );
    for (k, want) in total.to_array().into_iter().enumerate() {
        let (lo, hi) = s.colour[k].bounds();
        assert!(
            (s.colour[k].value() - want).abs() < 1e-9,
            "channel {k}: {} against {want}",
            s.colour[k].value()
        );
        assert!(lo <= s.colour[k].value() && s.colour[k].value() <= hi);
    }
}

#[test]
fn the_illumination_sentences_follow_the_numbers() {
    // The light behind the surface: ℓ·n = −1 (light at (0, 0, 10), normal (0, 0, −1)).
    let behind = document(&surface("[0, 0, -1]", "[0, 0, 1]", "[0, 0, 10]"));
    assert!(behind.contains(&say("light_behind")));
    assert!(!behind.contains(&say("diffuse_term")));
    // Light at (0, 10, −10), eye at (0, 1, −1): r = (0, −√2/2, −√2/2) and
    // e = (0, √2/2, −√2/2), so r·e = 0 exactly: no highlight.
    let grazing = document(&surface("[0, 1, -1]", "[0, -1, 1]", "[0, 10, -10]"));
    assert!(grazing.contains(&say("diffuse_term")));
    assert!(grazing.contains(&say("no_highlight")), "{grazing}");
    assert!(grazing.contains("\\vec r \\cdot \\vec e = 0"));
    // The eye between the light and the surface: r·e = 1, a highlight.
    let facing = document(&surface("[0, 0, -1]", "[0, 0, 1]", "[0, 0, -10]"));
    assert!(facing.contains(&say("specular_term").replace("SHININESS", "200")));
    assert!(facing.contains(&say("shading_outside")));
    assert!(facing.contains(&say("not_shadowed")));
    // From inside the small sphere of the default world: the normal is turned round.
    let inside = document(&default_world(
        "[ray]\norigin = [0, 0, 0]\ndirection = [0, 0, 1]\n",
        "[0, 0.25, 0]",
    ));
    assert!(inside.contains(&say("shading_inside")));
    // A ray that sees nothing is black.
    let nothing = document(&surface("[0, 0, -1]", "[0, 0, -1]", "[0, 0, -10]"));
    assert!(nothing.contains(&say("shading_black")));
    // In shadow: the book's second sphere behind the first.
    let shadow = document(
        "[[objects]]\nshape = \"sphere\"\n[[objects]]\nshape = \"sphere\"\ntranslate = [0, 0, 10]\n\
         [[lights]]\nposition = [0, 0, -10]\n[ray]\norigin = [0, 0, 5]\ndirection = [0, 0, 1]\n",
    );
    assert!(
        shadow.contains(&say("shadowed").replace("OBJECT", "object 1")),
        "{shadow}"
    );
    assert!(shadow.contains(&say("shadow_only_ambient")));
}

/// A material in a scene without lights is a note, not an error (#29): nothing is lit, the
/// correction stops at the visible point and says the material is not used; the same for
/// a one-object problem. A scene with a light uses it and says nothing of the kind.
#[test]
fn a_material_without_a_light_is_noted_not_refused() {
    for toml in [
        "[[objects]]\nshape = \"sphere\"\nmaterial = { diffuse = 0.5 }\n[ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n",
        "[object]\nshape = \"sphere\"\nmaterial = { diffuse = 0.5 }\n[ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n",
    ] {
        let doc = document(toml);
        assert!(doc.contains(&say("unlit_material")), "{doc}");
        assert!(!doc.contains(&say("diffuse_term")), "{doc}");
    }
    let lit = document(&surface("[0, 0, -1]", "[0, 0, 1]", "[0, 0, -10]"));
    assert!(!lit.contains(&say("unlit_material")));
}

/// The book's values in f64 and f32: the shading's secondary rays start off the surface by
/// the point's rounding-error bound (pbrt-v4's offset), never by a fixed epsilon.
#[test]
fn the_float_modes_shade_the_books_scenarios() {
    let cases = [
        (
            surface("[0, 0, -1]", "[0, 0, 1]", "[0, 0, -10]"),
            [1.9, 1.9, 1.9],
        ),
        (
            default_world(
                "[ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n",
                "[-10, 10, -10]",
            ),
            [0.38066, 0.47583, 0.2855],
        ),
        (
            default_world(
                "[ray]\norigin = [0, 0, 0]\ndirection = [0, 0, 1]\n",
                "[0, 0.25, 0]",
            ),
            [0.90498, 0.90498, 0.90498],
        ),
        (reflective_world(""), [0.87677, 0.92436, 0.82918]),
    ];
    for (toml, book) in cases {
        let sc = scene(&toml);
        let s64 = solve_scene::<f64>(&sc).unwrap().shading.unwrap();
        close(std::array::from_fn(|k| s64.colour[k].value()), book);
        let s32 = solve_scene::<f32>(&sc).unwrap().shading.unwrap();
        close(std::array::from_fn(|k| s32.colour[k].value()), book);
        // The offset is the point's rounding-error bound: tiny, and not zero.
        assert!(s64.offset > 0.0 && s64.offset < 1e-12, "{}", s64.offset);
        assert!(s32.offset > 0.0 && s32.offset < 1e-4, "{}", s32.offset);
        // No light is hidden by the point's own surface: the float decisions are exact's.
        let exact = shading(&toml);
        for (l, e) in s64.lights.iter().zip(&exact.lights) {
            assert_eq!(l.shadowed, e.shadowed);
        }
    }
}

#[test]
fn the_json_gives_the_shading() {
    let input = Input::from_toml(
        &surface("[0, 0, -1]", "[0, 0, 1]", "[0, 10, -10]"),
        "lit.toml",
    )
    .unwrap();
    let options = raysteps::document::Options::new(raysteps::document::Format::Json);
    let v: serde_json::Value =
        serde_json::from_str(&raysteps::document::render_input_text(&input, &options).unwrap())
            .unwrap();
    let sh = &v["shading"];
    assert_eq!(sh["inside"], false);
    assert_eq!(sh["lights"][0]["shadowed"], false);
    // 0.1 + 0.9·√2/2 (the book's 0.7364) plus a highlight of 0.9·2^-100.
    let c = &sh["colour"][0];
    assert!((c["value"].as_f64().unwrap() - 0.736396).abs() < 1e-6);
    assert_eq!(sh["lights"][0]["diffuse"][0]["exact"], "9*sqrt(2)/20");
    assert_eq!(sh["rgb8"], serde_json::json!([188, 188, 188]));
    // A scene without lights has no `shading` key at all.
    let unlit = Input::from_toml(
        "[[objects]]\nshape = \"sphere\"\n[ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n",
        "s.toml",
    )
    .unwrap();
    let v: serde_json::Value =
        serde_json::from_str(&raysteps::document::render_input_text(&unlit, &options).unwrap())
            .unwrap();
    assert!(v.get("shading").is_none());
}

// ------------------------------------------------------------------ against a brute force

use glam::{DMat4, DVec3};
use raysteps::rng::SplitMix64;

/// A random sphere or plane: shape, uniform-or-not scale, rotation, translation.
#[derive(Clone, Debug)]
struct Thing {
    sphere: bool,
    scale: [i64; 3],
    rotate: [i64; 3],
    translate: [i64; 3],
}

impl Thing {
    fn to_world(&self) -> DMat4 {
        let f = |v: [i64; 3]| DVec3::new(v[0] as f64, v[1] as f64, v[2] as f64);
        let r = f(self.rotate) * std::f64::consts::PI / 180.0;
        DMat4::from_translation(f(self.translate))
            * DMat4::from_rotation_z(r.z)
            * DMat4::from_rotation_y(r.y)
            * DMat4::from_rotation_x(r.x)
            * DMat4::from_scale(f(self.scale))
    }

    /// Every root of the line o + t·d with the object, and the world normal at a point.
    fn roots(&self, o: DVec3, d: DVec3) -> Vec<f64> {
        let inv = self.to_world().inverse();
        let (oo, dd) = (inv.transform_point3(o), inv.transform_vector3(d));
        if self.sphere {
            let (a, b, c) = (dd.dot(dd), 2.0 * oo.dot(dd), oo.dot(oo) - 1.0);
            let disc = b * b - 4.0 * a * c;
            if disc < 0.0 {
                return vec![];
            }
            vec![
                (-b - disc.sqrt()) / (2.0 * a),
                (-b + disc.sqrt()) / (2.0 * a),
            ]
        } else if dd.y.abs() > 1e-12 {
            vec![-oo.y / dd.y]
        } else {
            vec![]
        }
    }

    fn normal(&self, p: DVec3) -> DVec3 {
        let inv = self.to_world().inverse();
        let n = if self.sphere {
            inv.transform_point3(p)
        } else {
            DVec3::Y
        };
        inv.transpose().transform_vector3(n).normalize()
    }

    fn toml(&self, material: &str) -> String {
        format!(
            "[[objects]]\nshape = \"{}\"\nscale = {:?}\nrotate = {:?}\ntranslate = {:?}\nmaterial = {material}\n",
            if self.sphere { "sphere" } else { "plane" },
            self.scale,
            self.rotate,
            self.translate
        )
    }
}

/// One random lit scene and its ray, aimed near the first object's centre so that most
/// scenes have a visible point; None when the brute force cannot decide it.
fn compare_one(rng: &mut SplitMix64) -> Option<Result<(), String>> {
    let mut pick = |lo: i64, hi: i64| lo + rng.below((hi - lo + 1) as u64) as i64;
    let count = pick(1, 3) as usize;
    let angles = [0, 0, 30, 45, 90];
    let things: Vec<Thing> = (0..count)
        .map(|_| Thing {
            sphere: pick(0, 3) > 0,
            scale: [pick(1, 3), pick(1, 3), pick(1, 3)],
            rotate: [0, 0, 0].map(|_: i64| angles[pick(0, 4) as usize]),
            translate: [pick(-5, 5), pick(-5, 5), pick(-5, 5)],
        })
        .collect();
    let lights: Vec<[i64; 3]> = (0..pick(1, 2))
        .map(|_| [pick(-9, 9), pick(-9, 9), pick(-9, 9)])
        .collect();
    let origin = [pick(-9, 9), pick(-9, 9), pick(-9, 9)];
    let aim = things[0].translate;
    let direction: [i64; 3] = std::array::from_fn(|i| aim[i] - origin[i] + pick(-1, 1));
    let shininess = [1u32, 2, 10, 50, 200][pick(0, 4) as usize];
    if direction == [0, 0, 0] {
        return None;
    }
    let material = format!(
        "{{ colour = [1, 0.5, 0.25], ambient = 0.1, diffuse = 0.9, specular = 0.9, shininess = {shininess} }}"
    );
    let mut toml: String = things.iter().map(|t| t.toml(&material)).collect();
    for l in &lights {
        toml += &format!("[[lights]]\nposition = {l:?}\n");
    }
    toml += &format!("[ray]\norigin = {origin:?}\ndirection = {direction:?}\n");
    let Input::Scene(sc) = Input::from_toml(&toml, "random.toml").ok()? else {
        unreachable!()
    };
    let s = solve_scene::<Exact>(&sc).ok()?;
    let f = |v: [i64; 3]| DVec3::new(v[0] as f64, v[1] as f64, v[2] as f64);
    let (o, d) = (f(origin), f(direction));
    let mut all: Vec<(f64, usize)> = things
        .iter()
        .enumerate()
        .flat_map(|(k, t)| t.roots(o, d).into_iter().map(move |r| (r, k)))
        .filter(|(r, _)| *r > 1e-9)
        .collect();
    all.sort_by(|a, b| a.0.total_cmp(&b.0));
    let &(t, k) = all.first()?;
    // Too close to call: two objects within 1e-6, or a hit at t ≈ 0.
    if all.iter().any(|(u, j)| *j != k && (u - t).abs() < 1e-6) || t < 1e-6 {
        return None;
    }
    let sh = s.shading.as_ref()?;
    let p = o + d * t;
    let mut n = things[k].normal(p);
    let eye = -d.normalize();
    if n.dot(eye) < 0.0 {
        n = -n;
    }
    let mut colour = DVec3::ZERO;
    let base = DVec3::new(1.0, 0.5, 0.25);
    for l in &lights {
        let lp = f(*l);
        let to = lp - p;
        let us: Vec<f64> = things.iter().flat_map(|t| t.roots(p, to)).collect();
        // A shadow decision within 1e-9 of 0 or 1 is too close to call, but the point's
        // own root is an exact zero, which never shadows.
        if us
            .iter()
            .any(|u| (u.abs() < 1e-9 && u.abs() > 1e-12) || (u - 1.0).abs() < 1e-9)
        {
            return None;
        }
        let shadowed = us.iter().any(|u| *u > 1e-9 && *u < 1.0);
        colour += base * 0.1;
        let lv = to.normalize();
        let ldn = lv.dot(n);
        if ldn.abs() < 1e-9 {
            return None;
        }
        if shadowed || ldn < 0.0 {
            continue;
        }
        colour += base * 0.9 * ldn;
        let r = n * 2.0 * ldn - lv;
        let rde = r.dot(eye);
        if rde.abs() < 1e-9 {
            return None;
        }
        if rde > 0.0 {
            colour += DVec3::splat(0.9 * rde.powi(shininess as i32));
        }
    }
    for (c, want) in sh.colour.iter().zip(colour.to_array()) {
        if (c.value() - want).abs() > 1e-9 * want.abs().max(1.0) {
            return Some(Err(format!("{} against {want}\n{toml}", c.value())));
        }
    }
    // The f64 mode, its shadow rays offset by the point's error bound, agrees too.
    let Some(s64) = solve_scene::<f64>(&sc).ok().and_then(|s| s.shading) else {
        return Some(Err(format!("no f64 shading\n{toml}")));
    };
    for (c, want) in s64.colour.iter().zip(colour.to_array()) {
        if (c.value() - want).abs() > 1e-7 * want.abs().max(1.0) {
            return Some(Err(format!("f64 {} against {want}\n{toml}", c.value())));
        }
    }
    Some(Ok(()))
}

/// The exact colour equals an f64 Phong shader written here (the book's model, shadows by
/// a brute-force shadow ray) to 1e-9, and the f64 mode's to 1e-7, on 200 random lit
/// scenes (SplitMix64, seed 16) where no decision is within 1e-9 of its threshold.
#[test]
fn the_colour_is_the_brute_force_phong_on_200_random_scenes() {
    let mut rng = SplitMix64::new(16);
    let mut compared = 0;
    for _ in 0..20_000 {
        if compared == 200 {
            break;
        }
        if let Some(result) = compare_one(&mut rng) {
            result.unwrap();
            compared += 1;
        }
    }
    assert_eq!(compared, 200);
}

// ------------------------------------------------------------------ reflection

/// The book's default world with a plane y = −1 of reflectivity 0.5 (chapter 11), seen
/// from (0, 0, −3) along (0, −√2/2, √2/2): the plane is met at t = √2.
fn reflective_world(extra: &str) -> String {
    default_world(
        &format!(
            "[[objects]]\nshape = \"plane\"\ntranslate = [0, -1, 0]\nmaterial = {{ reflective = 0.5 }}\n{extra}\
             [ray]\norigin = [0, 0, -3]\ndirection = [0, \"-sqrt(2)/2\", \"sqrt(2)/2\"]\n"
        ),
        "[-10, 10, -10]",
    )
}

#[test]
fn the_reflected_colour_for_a_reflective_material() {
    let s = shading(&reflective_world(""));
    let r = s.reflected.as_ref().unwrap();
    assert!(r.followed);
    // reflectv = (0, √2/2, √2/2): the book's "Precomputing the reflection vector".
    assert_eq!(
        r.direction.to_array(),
        ["0", "sqrt(2)/2", "sqrt(2)/2"].map(|x| Exact::parse(x).unwrap())
    );
    // The book's reflected_color, with its over_point offset of 1e-4 along the normal; the
    // exact point is on the plane, so the fifth digit may differ.
    close(
        std::array::from_fn(|k| r.colour[k].value()),
        [0.19032, 0.2379, 0.14274],
    );
}

#[test]
fn shade_hit_with_a_reflective_material() {
    let s = shading(&reflective_world(""));
    close(colour(&s), [0.87677, 0.92436, 0.82918]);
}

#[test]
fn the_reflected_colour_at_the_maximum_recursive_depth() {
    // depth 0: the reflected ray is not followed, its colour black.
    let s = shading(&reflective_world("[trace]\ndepth = 0\n"));
    let r = s.reflected.as_ref().unwrap();
    assert!(!r.followed && r.shading.is_none());
    assert!(
        r.colour
            .iter()
            .all(|c| c.is_exact() && c.exact == Exact::from(0))
    );
    // The JSON's reflected ray is null: not followed, it is not there (#29).
    let input = Input::from_toml(&reflective_world("[trace]\ndepth = 0\n"), "d.toml").unwrap();
    let json = raysteps::document::render_input_text(
        &input,
        &raysteps::document::Options::new(raysteps::document::Format::Json),
    )
    .unwrap();
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert!(v["shading"]["reflected"].is_null(), "{}", v["shading"]);
    assert!(v["shading"]["refracted"].is_null());
    let followed = Input::from_toml(&reflective_world(""), "d.toml").unwrap();
    let json = raysteps::document::render_input_text(
        &followed,
        &raysteps::document::Options::new(raysteps::document::Format::Json),
    )
    .unwrap();
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert!(v["shading"]["reflected"]["direction"].is_array());
}

#[test]
fn mutually_reflective_surfaces_stop_at_the_depth() {
    // The book's two facing mirrors (planes y = −1 and y = 1, reflective 1) with a light
    // between them: the bounces stop after `depth`, each one worked.
    let text = "[[objects]]\nshape = \"plane\"\ntranslate = [0, -1, 0]\nmaterial = { reflective = 1 }\n\
                [[objects]]\nshape = \"plane\"\nrotate = [180, 0, 0]\ntranslate = [0, 1, 0]\nmaterial = { reflective = 1 }\n\
                [[lights]]\nposition = [0, 0, 0]\n[trace]\ndepth = 4\n\
                [ray]\norigin = [0, 0, 0]\ndirection = [0, 1, 0]\n";
    let mut s = &shading(text);
    let mut bounces = 0;
    while let Some(r) = &s.reflected {
        if !r.followed {
            break;
        }
        bounces += 1;
        s = r.shading.as_ref().unwrap();
    }
    assert_eq!(bounces, 4);
}

#[test]
fn the_reflection_sentences_follow_the_bounces() {
    let followed = document(&reflective_world(""));
    assert!(followed.contains(&say("reflects").replace("NUMBER", "1")));
    assert!(followed.contains(&say("bounce_heading_reflected").replace("NUMBER", "1")));
    assert!(followed.contains(&say("reflected_seen").replace("OBJECT", "object 1")));
    assert!(followed.contains(&say("colour_reflected")));
    let spent = document(&reflective_world("[trace]\ndepth = 0\n"));
    assert!(spent.contains(&say("reflects_depth_spent")));
    assert!(!spent.contains(&say("bounce_heading_reflected").replace("NUMBER", "1")));
    // The mirror seen from above, reflecting the empty sky: the reflected ray meets nothing.
    let sky = document(
        "[[objects]]\nshape = \"plane\"\nmaterial = { reflective = 0.5 }\n[[lights]]\nposition = [0, 10, 0]\n\
         [ray]\norigin = [0, 5, -5]\ndirection = [0, -1, 1]\n",
    );
    assert!(sky.contains(&say("reflected_nothing")), "{sky}");
}

#[test]
fn the_json_gives_the_reflection() {
    let input = Input::from_toml(&reflective_world(""), "mirror.toml").unwrap();
    let options = raysteps::document::Options::new(raysteps::document::Format::Json);
    let v: serde_json::Value =
        serde_json::from_str(&raysteps::document::render_input_text(&input, &options).unwrap())
            .unwrap();
    let r = &v["shading"]["reflected"];
    assert_eq!(r["direction"][1]["exact"], "sqrt(2)/2");
    assert!((r["colour"][0]["value"].as_f64().unwrap() - 0.19032).abs() < 5e-5);
    // colour = surface + reflected, channel by channel.
    for k in 0..3 {
        let sum = v["shading"]["surface"][k]["value"].as_f64().unwrap()
            + r["colour"][k]["value"].as_f64().unwrap();
        assert!((v["shading"]["colour"][k]["value"].as_f64().unwrap() - sum).abs() < 1e-12);
    }
}

#[test]
fn a_lit_scenes_statement_gives_its_lights_and_materials() {
    let text = raysteps::problem::EXAMPLES
        .iter()
        .find(|(n, _)| *n == "lit")
        .unwrap()
        .1;
    let lit = document(text);
    let question = lit.split("## Object 1").next().unwrap();
    assert!(
        question.contains("Light 1: $\\vec L = \\left(10,\\; 10,\\; 0\\right)$"),
        "{question}"
    );
    assert!(question.contains("Light 2:"));
    // The ellipsoid's colour (1, 0.2, 0.2), its diffuse 0.7 and its shininess 50.
    assert!(question.contains("Its material: $c = \\left(1,\\; \\frac{1}{5},\\; \\frac{1}{5}\\right)$, $k_a = \\frac{1}{10}$, $k_d = \\frac{7}{10}$"), "{question}");
    assert!(question.contains("shininess 50"));
    // No light, no material and no light in the statement.
    let unlit = document(
        "[[objects]]\nshape = \"sphere\"\n[ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n",
    );
    assert!(!unlit.contains("Its material") && !unlit.contains("Light 1"));
}

// ------------------------------------------------------------------ checking the shading

use crate::common::check_scene;
use raysteps::class::check::{Judging, Mistake, Report};

fn checked(toml: &str, answers: &str) -> Report {
    check_scene(
        &scene(toml),
        answers,
        "answers.toml",
        Judging::default(),
        raysteps::problem::Lang::En,
    )
    .unwrap()
}

/// The verdict on the step named `name`, and its diagnosis.
fn verdict(report: &Report, name: &str) -> (bool, Vec<Mistake>) {
    let s = report
        .steps
        .iter()
        .find(|s| s.step.name() == name)
        .unwrap_or_else(|| panic!("{name} judged"));
    (s.correct, s.diagnosis.clone())
}

#[test]
fn check_names_the_phong_slips() {
    let world = default_world(
        "[ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n",
        "[-10, 10, -10]",
    );
    // By hand: P = (0, 0, −1), n = (0, 0, −1), L − P = (−10, 10, −9), |L − P| = √281,
    // ℓ·n = 9/√281, diffuse = (0.8, 1, 0.6)·0.7·9/√281.
    let ldn = 9.0 / 281f64.sqrt();
    let answers = format!(
        "shading.point = [0, 0, -1]\n\
         shading.lights.0.lightv = [-10, 10, -9]\n\
         shading.lights.0.light_dot_normal = 9\n\
         shading.lights.0.diffuse = [{}, {}, {}]\n\
         shading.colour = [0, 0, 0]\n",
        0.8 * 0.7 * ldn,
        0.7 * ldn,
        0.6 * 0.7 * ldn
    );
    let r = checked(&world, &answers);
    assert_eq!(verdict(&r, "shading.point"), (true, vec![]));
    assert_eq!(
        verdict(&r, "shading.lights.0.lightv"),
        (false, vec![Mistake::LightvNotNormalised])
    );
    assert_eq!(
        verdict(&r, "shading.lights.0.light_dot_normal"),
        (false, vec![Mistake::LightvNotNormalised])
    );
    assert!(verdict(&r, "shading.lights.0.diffuse").0);
    assert!(!verdict(&r, "shading.colour").0);
    // The shadow ray's u = 0 counted: no diffuse, no highlight; the colour is the
    // ambient (0.8, 1, 0.6)·0.1.
    let r = checked(
        &world,
        "shading.lights.0.diffuse = [0, 0, 0]\nshading.colour = [0.08, 0.1, 0.06]\n",
    );
    assert_eq!(
        verdict(&r, "shading.lights.0.diffuse"),
        (false, vec![Mistake::ShadowSelfHit])
    );
    assert_eq!(
        verdict(&r, "shading.colour"),
        (false, vec![Mistake::ShadowSelfHit])
    );
    // The book's colour, to its five figures, is right.
    let r = checked(&world, "shading.colour = [0.38066, 0.47583, 0.2855]\n");
    assert!(r.all_correct());
    // On 8 bits, as a student's image holds it: (0.38066, 0.47583, 0.2855) × 255 =
    // (97.07, 121.34, 72.80), rounded (97, 121, 73), #617949; one step off is wrong, and
    // 8-bit values of the self-shadowed ambient (0.08, 0.1, 0.06) × 255 → (20, 26, 15)
    // are that slip's.
    for right in [
        "shading.colour = [97, 121, 73]\n",
        "shading.colour = \"#617949\"\n",
        "shading.colour = \"617949\"\n",
    ] {
        assert!(checked(&world, right).all_correct(), "{right}");
    }
    assert!(!checked(&world, "shading.colour = [97, 122, 73]\n").all_correct());
    assert_eq!(
        verdict(
            &checked(&world, "shading.colour = \"#141a0f\"\n"),
            "shading.colour"
        ),
        (false, vec![Mistake::ShadowSelfHit])
    );
}

#[test]
fn check_names_the_normal_kept_inside_and_the_light_reflected_without_its_sign() {
    // The book's "shading an intersection from the inside": the inner sphere met at
    // (0, 0, 0.5) with n = (0, 0, 1) while e = (0, 0, −1), so n is turned round.
    let inside = default_world(
        "[ray]\norigin = [0, 0, 0]\ndirection = [0, 0, 1]\n",
        "[0, 0.25, 0]",
    );
    let r = checked(&inside, "shading.normalv = [0, 0, 1]\n");
    assert_eq!(
        verdict(&r, "shading.normalv"),
        (false, vec![Mistake::NormalNotFlippedInside])
    );
    assert!(checked(&inside, "shading.normalv = [0, 0, -1]\n").all_correct());
    // The eye in the path of the light's reflection: r·e = 1, specular 0.9 each; with
    // reflect(ℓ, n), r·e = −1 and no highlight.
    let mirror = surface("[0, -1, -1]", "[0, 1, 1]", "[0, 10, -10]");
    let r = checked(&mirror, "shading.lights.0.specular = [0, 0, 0]\n");
    let (correct, diagnosis) = verdict(&r, "shading.lights.0.specular");
    assert!(!correct && diagnosis.contains(&Mistake::ReflectedLightv));
    assert!(checked(&mirror, "shading.lights.0.specular = [0.9, 0.9, 0.9]\n").all_correct());
}

#[test]
fn an_unknown_shading_step_is_refused_at_its_place() {
    let world = default_world(
        "[ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n",
        "[-10, 10, -10]",
    );
    let e = check_scene(
        &scene(&world),
        "t = 4\nshading.glow = [1, 2, 3]\n",
        "answers.toml",
        Judging::default(),
        raysteps::problem::Lang::En,
    )
    .unwrap_err();
    assert_eq!(e.place.map(|p| p.line), Some(2));
    assert!(e.message.contains("shading.colour"), "{}", e.message);
    // A light the scene does not have.
    let e = check_scene(
        &scene(&world),
        "shading.lights.1.diffuse = [1, 2, 3]\n",
        "answers.toml",
        Judging::default(),
        raysteps::problem::Lang::En,
    )
    .unwrap_err();
    assert!(
        e.message.contains("shading.lights.1.diffuse"),
        "{}",
        e.message
    );
}

#[test]
fn a_float_document_says_where_its_shadow_rays_start() {
    let toml = default_world(
        "[ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n",
        "[-10, 10, -10]",
    );
    let input = Input::from_toml(&toml, "lit.toml").unwrap();
    let options = raysteps::document::Options {
        lang: Some(raysteps::problem::Lang::En),
        figure: false,
        precision: raysteps::document::precision::Precision::F64,
        ..raysteps::document::Options::new(raysteps::document::Format::Markdown)
    };
    let f64_doc = raysteps::document::render_input_text(&input, &options).unwrap();
    let float_start = say("shadow_ray_float");
    let float_start = float_start.split("PRECISION").nth(1).unwrap();
    let float_start = &float_start[..float_start.find("OFFSET").unwrap()];
    assert!(f64_doc.contains(float_start) && f64_doc.contains("In double precision the point"));
    assert!(f64_doc.contains(&say("not_shadowed_float")));
    assert!(!f64_doc.contains(&say("not_shadowed")));
    // The exact correction needs no offset, and says so.
    let exact_doc = document(&toml);
    assert!(exact_doc.contains(&say("not_shadowed")));
    assert!(!exact_doc.contains(float_start));
}

#[test]
fn a_shadow_ray_lying_in_the_floor_meets_it_nowhere() {
    // The visible point is on the floor y = 0 at (0, 0, −4) and the light at the floor's
    // height: the shadow ray lies in the plane, which the book counts as no intersection
    // (a plane seen edge-on). The correction goes on: ℓ·n = 0, so the colour is the
    // ambient term alone, 0.1 × (1, 1, 1).
    let toml = "[[objects]]\nshape = \"sphere\"\ntranslate = [0, 1, 0]\n\
                [[objects]]\nshape = \"plane\"\n\
                [[lights]]\nposition = [-10, 0, -10]\n\
                [ray]\norigin = [0, 1, -5]\ndirection = [0, -1, 1]\n";
    let scene = match raysteps::problem::Input::from_toml(toml, "floor.toml").unwrap() {
        raysteps::problem::Input::Scene(s) => *s,
        raysteps::problem::Input::Problem(_) => panic!("a scene"),
    };
    let exact = raysteps::solve::scene::solve_scene::<Exact>(&scene).unwrap();
    let sh = exact.shading.unwrap();
    assert_eq!(sh.point.to_array().map(|c| c.to_plain()), ["0", "0", "-4"]);
    assert!(!sh.lights[0].shadowed);
    assert!(
        sh.lights[0].shadow.iter().all(|h| h.object != 1),
        "the floor is not met"
    );
    assert_eq!(sh.lights[0].light_dot_normal.to_plain(), "0");
    for c in &sh.colour {
        assert_eq!(c.value(), 0.1);
    }
    let f64s = raysteps::solve::scene::solve_scene::<f64>(&scene).unwrap();
    let colour = f64s.shading.unwrap().colour.map(|c| c.value());
    assert!(colour.iter().all(|c| (c - 0.1).abs() < 1e-12), "{colour:?}");
}

/// A float document's highlight power is taken of the float r·e, and says so; only the
/// exact correction says the power is taken of the exact value (#29: "calculée sur la
/// valeur exacte" was printed in f64 documents).
#[test]
fn a_float_document_does_not_call_its_r_dot_e_exact() {
    // The eye between the light and the surface: r·e = 1, a highlight.
    let toml = surface("[0, 0, -1]", "[0, 0, 1]", "[0, 0, -10]");
    let input = Input::from_toml(&toml, "lit.toml").unwrap();
    for lang in [raysteps::problem::Lang::En, raysteps::problem::Lang::Fr] {
        let t = raysteps::document::strings(lang, None).unwrap();
        let exact_words = t["specular_term"].replace("SHININESS", "200");
        let float_words = t["specular_term_float"]
            .replace("SHININESS", "200")
            .replace("PRECISION", &t["precision_f64"]);
        let options = raysteps::document::Options {
            lang: Some(lang),
            figure: false,
            precision: raysteps::document::precision::Precision::F64,
            ..raysteps::document::Options::new(raysteps::document::Format::Markdown)
        };
        let f64_doc = raysteps::document::render_input_text(&input, &options).unwrap();
        assert!(f64_doc.contains(&float_words), "{f64_doc}");
        assert!(!f64_doc.contains(&exact_words));
        let exact_doc = raysteps::document::render_input_text(
            &input,
            &raysteps::document::Options {
                precision: raysteps::document::precision::Precision::Exact,
                ..options
            },
        )
        .unwrap();
        assert!(exact_doc.contains(&exact_words));
        assert!(!exact_doc.contains(&float_words));
    }
}

/// A surface with no inside met from behind is not said to hold the ray (#29, false
/// sentence 2): the floor seen from below and an open tube seen through its open end are
/// back faces met from outside; a sphere met from inside holds the ray. Each normal turned
/// round, n·e < 0, by hand: the floor's (0, 1, 0) against e = (0, −1, −1)/√2; the tube's
/// outward (1, 0, 0) at (1, 0, 0), the ray from (0, 5, 0) along (1, −5, 0) entering by the
/// open top (y = 1 at x = 4/5 < 1), against e = (−1, 5, 0)/√26.
#[test]
fn a_back_face_of_a_surface_with_no_inside_is_not_the_inside_of_an_object() {
    let light = "[[lights]]\nposition = [-10, 10, -10]\n";
    let floor = format!(
        "[[objects]]\nshape = \"plane\"\n{light}[ray]\norigin = [0, -1, -5]\ndirection = [0, 1, 1]\n"
    );
    let tube = format!(
        "[[objects]]\nshape = \"cylinder\"\nminimum = -1\nmaximum = 1\n{light}\
         [ray]\norigin = [0, 5, 0]\ndirection = [1, -5, 0]\n"
    );
    let ball = format!(
        "[[objects]]\nshape = \"sphere\"\n{light}[ray]\norigin = [0, 0, 0]\ndirection = [0, 0, 1]\n"
    );
    for (toml, solid) in [(floor, false), (tube, false), (ball, true)] {
        let sh = shading(&toml);
        assert!(sh.inside, "{toml}");
        assert_eq!(sh.solid, solid, "{toml}");
        let doc = document(&toml);
        assert_eq!(doc.contains(&say("shading_inside")), solid, "{doc}");
        assert_eq!(doc.contains(&say("shading_back_face")), !solid, "{doc}");
    }
}

/// Errors carried forward in the illumination (#30), on the book's default world seen
/// from (0, 0, −5) along +z: P = (0, 0, −1), n = (0, 0, −1), ℓ = (−10, 10, −9)/√281 ≈
/// (−0,5966 ; 0,5966 ; −0,5369), ambient (0,08 ; 0,1 ; 0,06), the colour (0,38066 ;
/// 0,47583 ; 0,2855). A student who took n = (0, 0, 1) has, by hand, ℓ·n = −9/√281 ≈
/// −0,5369 (wrong, consistent with their ℓ and n), a black diffuse term (the light behind
/// their surface: consistent with their ℓ·n), and the colour ambient + 0 + 0 = (0,08 ;
/// 0,1 ; 0,06) (consistent with their three terms). A diffuse term following from nothing
/// they wrote is not consistent.
#[test]
fn the_illumination_carries_a_students_errors_forward() {
    let world = default_world(
        "[ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n",
        "[-10, 10, -10]",
    );
    let r = checked(
        &world,
        "shading.normalv = [0, 0, 1]\n\
         shading.lights.0.lightv = [-0.5966, 0.5966, -0.5369]\n\
         shading.lights.0.light_dot_normal = -0.5369\n\
         shading.lights.0.ambient = [0.08, 0.1, 0.06]\n\
         shading.lights.0.diffuse = [0, 0, 0]\n\
         shading.lights.0.specular = [0, 0, 0]\n\
         shading.colour = [0.08, 0.1, 0.06]\n",
    );
    let consistent = |name: &str| -> Vec<String> {
        let s = r.steps.iter().find(|s| s.step.name() == name).unwrap();
        s.consistent_with.clone()
    };
    assert!(!verdict(&r, "shading.normalv").0);
    assert_eq!(
        consistent("shading.lights.0.light_dot_normal"),
        ["shading.lights.0.lightv", "shading.normalv"]
    );
    assert_eq!(
        consistent("shading.lights.0.diffuse"),
        ["shading.lights.0.light_dot_normal"]
    );
    assert_eq!(
        consistent("shading.colour"),
        [
            "shading.lights.0.ambient",
            "shading.lights.0.diffuse",
            "shading.lights.0.specular"
        ]
    );
    for step in ["shading.lights.0.ambient", "shading.lights.0.specular"] {
        assert!(verdict(&r, step).0, "{step}");
    }
    // A diffuse term of 0,1 in every channel follows from no ℓ·n they wrote.
    let r = checked(
        &world,
        "shading.lights.0.light_dot_normal = -0.5369\nshading.lights.0.diffuse = [0.1, 0.1, 0.1]\n",
    );
    let s = r
        .steps
        .iter()
        .find(|s| s.step.name() == "shading.lights.0.diffuse")
        .unwrap();
    assert!(!s.correct && s.consistent_with.is_empty(), "{s:?}");
}

/// The surface of [`surface`] with a material's shininess and specular coefficient.
fn surface_with(eye: &str, direction: &str, light: &str, material: &str) -> String {
    format!(
        "[[objects]]\nshape = \"plane\"\nrotate = [-90, 0, 0]\nmaterial = {{ {material} }}\n\
         [ray]\norigin = {eye}\ndirection = {direction}\n\
         [[lights]]\nposition = {light}\n"
    )
}

#[test]
fn a_highlight_far_below_f64s_range_keeps_its_value() {
    // reflect·eye = √2/2 as in the book's eye-offset scenario, and shininess 4000:
    // (√2/2)^4000 = 2^-2000 ≈ 8.7098·10⁻⁶⁰³ (by hand: 2000·log10 2 = 602.0600, and
    // 10^0.94 = 8.7098), far below f64's least value (4.9·10⁻³²⁴).
    let toml = surface_with(
        "[0, 0, -1]",
        "[0, 0, 1]",
        "[0, 10, -10]",
        "shininess = 4000",
    );
    let s = shading(&toml);
    let p = s.lights[0].power.unwrap();
    let exact = Exact::from(2).pow(-2000).unwrap();
    assert!(p.lo.to_exact().cmp_exact(&exact).is_le());
    assert!(p.hi.to_exact().cmp_exact(&exact).is_ge());
    // The specular term is 0.9 times it, enclosed to 10 digits at least (the base's one-ulp
    // enclosure, raised to the 4000th power, widens by some 4000 ulps).
    let spec = s.lights[0].specular[0].specular;
    let (lo, hi) = (spec.lo.to_exact(), spec.hi.to_exact());
    let nine_tenths = Exact::parse("9/10").unwrap() * &exact;
    assert!(lo.cmp_exact(&nine_tenths).is_le() && hi.cmp_exact(&nine_tenths).is_ge());
    let width = (hi - &lo) * &nine_tenths.recip().unwrap();
    assert!(width.to_f64() < 1e-10, "{}", width.to_f64());
    // Never a subnormal: its value is 0 (below f64), the document gives its decimal.
    assert_eq!(s.lights[0].specular[0].value(), 0.0);
    let md = document(&toml);
    assert!(md.contains("8.710 \\cdot 10^{-603}"), "{md}");
    assert!(
        md.contains("7.839 \\cdot 10^{-603}"),
        "the specular term 0.9·2^-2000: {md}"
    );
    let options = raysteps::document::Options::new(raysteps::document::Format::Json);
    let text = raysteps::document::render_input_text(
        &Input::from_toml(&toml, "lit.toml").unwrap(),
        &options,
    )
    .unwrap();
    let json: serde_json::Value = serde_json::from_str(&text).unwrap();
    let channel = &json["shading"]["lights"][0]["specular"][0];
    assert_eq!(channel["value"], 0.0);
    assert_eq!(channel["below_f64"], true);
}

#[test]
fn a_light_in_the_surfaces_plane_grazes_it_and_keeps_its_highlight() {
    // The light at (0, 10, 0) lies in the plane z = 0 of the point (0, 0, 0): ℓ = (0, 1, 0),
    // ℓ·n = 0. The book's rule puts the light behind only for ℓ·n < 0: the diffuse term is
    // 0, reflect(−ℓ, n) = −ℓ = (0, −1, 0), and the eye at (0, −1, −1) (eyev =
    // (0, −√2/2, −√2/2)) has r·e = √2/2: the specular term is 0.9·(√2/2)^200 = 0.9·2^-100.
    let toml = surface("[0, -1, -1]", "[0, 1, 1]", "[0, 10, 0]");
    let s = shading(&toml);
    let l = &s.lights[0];
    assert!(l.light_dot_normal.is_zero());
    assert!(l.diffuse.iter().all(|d| d.is_zero()));
    assert_eq!(
        l.reflect_dot_eye.clone().unwrap(),
        Exact::parse("sqrt(2)/2").unwrap()
    );
    let (lo, hi) = l.specular[0].specular.to_f64_bounds();
    let want = 0.9 * 2f64.powi(-100);
    assert!(lo <= want && want <= hi && (hi - lo) < 1e-12 * want);
    assert!(!l.shadowed);
    let md = document(&toml);
    assert!(md.contains("grazes it"), "{md}");
    assert!(!md.contains("the light is behind the surface"), "{md}");
}

#[test]
fn a_zero_specular_coefficient_gives_an_exact_zero() {
    // k_s = 0: I·k_s·(r·e)^n is 0 whatever the power; the colour stays exact
    // (0.1 + 0.9 = 1 in the eye-between scenario).
    let s = shading(&surface_with(
        "[0, 0, -1]",
        "[0, 0, 1]",
        "[0, 0, -10]",
        "specular = 0, shininess = 1000",
    ));
    assert!(
        s.lights[0]
            .specular
            .iter()
            .all(|c| c.is_exact() && c.exact.is_zero())
    );
    assert!(s.colour[0].is_exact());
    assert_eq!(s.colour[0].exact, Exact::from(1));
}

/// The scene of a smooth triangle in the plane z = 0 (its own normal −z), lit by `light`,
/// its corner normals all `normal`, seen along +z through (x, y, 0).
fn smooth_triangle(normal: &str, light: &str, (x, y): (&str, &str)) -> String {
    format!(
        "[[objects]]\nshape = \"mesh\"\nvertices = [[0, 0, 0], [4, 0, 0], [0, 4, 0]]\nfaces = [[1, 2, 3]]\n\
         normals = [{normal}, {normal}, {normal}]\n\
         [[lights]]\nposition = {light}\n[ray]\norigin = [{x}, {y}, -5]\ndirection = [0, 0, 1]\n"
    )
}

#[test]
fn a_smooth_triangle_does_not_shadow_itself_in_f64() {
    // The shading normal (1, 0, −0.2) faces the light at (10, 1, 0.5) (ℓ·n > 0: lit), but
    // the light is beyond the triangle's own plane z = 0, seen from the eye's side. Exactly,
    // the shadow ray leaves the plane at s = 0 and meets nothing: lit. Moved off the surface
    // along the shading normal, f64's shadow ray started behind the plane and met the
    // triangle itself at s ≈ 10⁻¹³; along the triangle's own normal it cannot.
    let toml = smooth_triangle("[1, 0, -0.2]", "[10, 1, 0.5]", ("1", "1"));
    let exact = shading(&toml);
    assert!(!exact.lights[0].shadowed);
    let f64_shading = solve_scene::<f64>(&scene(&toml)).unwrap().shading.unwrap();
    assert!(
        !f64_shading.lights[0].shadowed,
        "f64 shadows the triangle by itself"
    );
    let (e, f) = (exact.colour[0].value(), f64_shading.colour[0].value());
    assert!((e - f).abs() < 1e-9 * e.abs().max(1.0), "{e} against {f}");
}

#[test]
fn f64_agrees_with_exact_on_the_shadows_of_random_smooth_triangles() {
    // Random corner normals tilted off the plane z = 0 and random lights on both sides of
    // it: wherever exact arithmetic decides lit or shadowed with a margin (no blocker's s
    // within 10⁻⁹ of 0 or 1), f64 decides alike.
    let mut rng = raysteps::rng::SplitMix64::new(20261225);
    let mut small = |lo: i64, hi: i64| lo + rng.below((hi - lo + 1) as u64) as i64;
    let (mut compared, mut self_facing) = (0, 0);
    for _ in 0..150 {
        let normal = format!("[{}, {}, {}]", small(-3, 3), small(-3, 3), small(-3, 3));
        if normal == "[0, 0, 0]" {
            continue;
        }
        let light = format!("[{}, {}, {}]", small(-9, 9), small(-9, 9), small(-4, 4));
        let (x, y) = (small(1, 2), small(1, 2));
        let toml = smooth_triangle(&normal, &light, (&x.to_string(), &y.to_string()));
        let Ok(exact) = solve_scene::<Exact>(&scene(&toml)) else {
            continue;
        };
        let Some(exact) = exact.shading else { continue };
        let l = &exact.lights[0];
        let near_edge = l.shadow.iter().flat_map(|h| h.values.iter()).any(|s| {
            let s = s.to_f64();
            (s.abs() < 1e-9 || (s - 1.0).abs() < 1e-9) && s != 0.0
        });
        if near_edge {
            continue;
        }
        let f = solve_scene::<f64>(&scene(&toml)).unwrap().shading.unwrap();
        assert_eq!(f.lights[0].shadowed, l.shadowed, "{toml}");
        compared += 1;
        self_facing += usize::from(!l.shadowed && l.light_dot_normal.to_f64() > 0.0);
    }
    assert!(
        compared >= 100 && self_facing >= 20,
        "{compared} compared, {self_facing} lit"
    );
}

#[test]
fn the_json_warns_of_what_the_document_warns() {
    let json = |toml: &str, precision| {
        let options = raysteps::document::Options {
            lang: Some(raysteps::problem::Lang::En),
            precision,
            ..raysteps::document::Options::new(raysteps::document::Format::Json)
        };
        let input = Input::from_toml(toml, "w.toml").unwrap();
        let text = raysteps::document::render_input_text(&input, &options).unwrap();
        serde_json::from_str::<serde_json::Value>(&text).unwrap()
    };
    let ids = |v: &serde_json::Value| -> Vec<String> {
        v["warnings"]
            .as_array()
            .unwrap()
            .iter()
            .map(|w| w["id"].as_str().unwrap().to_owned())
            .collect()
    };
    use raysteps::document::precision::Precision;
    // A highlight far below f64's range (2^-2000): its channel is 0, and the JSON says so.
    let far = surface_with(
        "[0, 0, -1]",
        "[0, 0, 1]",
        "[0, 10, -10]",
        "shininess = 4000",
    );
    let v = json(&far, Precision::Exact);
    assert_eq!(ids(&v), ["below_f64"]);
    assert_eq!(v["warnings"][0]["step"], "shading.lights[0].specular");
    assert!(
        v["warnings"][0]["message"]
            .as_str()
            .unwrap()
            .contains("below double precision")
    );
    // An ordinary one: no warning.
    let v = json(
        &surface("[0, 0, -1]", "[0, 0, 1]", "[0, 0, -10]"),
        Precision::Exact,
    );
    assert_eq!(ids(&v), Vec::<String>::new());
    // An angle of 37°: computed in f64, which the JSON says with the document's sentence.
    let angle = "[object]\nshape = \"sphere\"\nrotate = [0, 37, 0]\n[ray]\norigin = [0, 0, 5]\ndirection = [0, 0, -1]\n";
    let v = json(angle, Precision::Auto);
    assert_eq!(ids(&v), ["inexact_angle"]);
    assert!(
        v["warnings"][0]["message"]
            .as_str()
            .unwrap()
            .contains("37°"),
        "{v}"
    );
    // A tangent ray in f64: the interval twin does not decide hit or miss.
    let tangent =
        "[object]\nshape = \"sphere\"\n[ray]\norigin = [1, 0, -5]\ndirection = [0, 0, 1]\n";
    let v = json(tangent, Precision::F64);
    assert_eq!(ids(&v), ["uncertain_decision"]);
    assert_eq!(v["warnings"][0]["step"], "hits");
    // A material and no light.
    let unlit = "[[objects]]\nshape = \"sphere\"\nmaterial = { colour = [1, 0, 0] }\n[ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n";
    assert_eq!(ids(&json(unlit, Precision::Exact)), ["unlit_material"]);
}
