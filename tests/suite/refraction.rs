//! Refraction at the visible point: The Ray Tracer Challenge's chapter 11 scenarios —
//! the containers rule for n1 and n2, total internal reflection, the refracted colour,
//! Schlick's reflectance — with the book's published values, and Snell's law and the
//! refracted direction checked against an f64 computation written here. Exact arithmetic
//! starts the refracted ray at the hit itself (the book offsets it by 1e-4 below the
//! surface); where that moves the book's fifth digit, the test says so.

use crate::common::lit;
use lit::{document, say};
use raysteps::Exact;
use raysteps::problem::{Input, Scene};
use raysteps::solve::scene::solve_scene;
use raysteps::solve::shading::{Media, Shading};

fn scene(toml: &str) -> Scene {
    match Input::from_toml(toml, "glass.toml").unwrap() {
        Input::Scene(s) => *s,
        Input::Problem(_) => panic!("a scene"),
    }
}

fn shading(toml: &str) -> Shading<Exact> {
    solve_scene::<Exact>(&scene(toml)).unwrap().shading.unwrap()
}

fn close(got: [f64; 3], book: [f64; 3], tolerance: f64) {
    for (g, b) in got.iter().zip(book) {
        assert!(
            (g - b).abs() < tolerance,
            "{got:?} against the book's {book:?}"
        );
    }
}

fn colour(s: &Shading<Exact>) -> [f64; 3] {
    std::array::from_fn(|k| s.colour[k].value())
}

/// The book's "glass sphere": transparency 1, refractive index 1.5.
const GLASS: &str = "material = { transparency = 1.0, refractive_index = 1.5 }";

#[test]
fn n1_and_n2_at_every_crossing_of_three_glass_spheres() {
    // A: scale 2, index 1.5; B: translated (0, 0, −0.25), index 2; C: (0, 0, 0.25), 2.5;
    // the ray from (0, 0, −4) along +z crosses A at t = 2, B at 2.75, C at 3.25, B at
    // 4.75, C at 5.25, A at 6.
    let toml = "[[objects]]\nname = \"A\"\nshape = \"sphere\"\nscale = 2\nmaterial = { refractive_index = 1.5 }\n\
        [[objects]]\nname = \"B\"\nshape = \"sphere\"\ntranslate = [0, 0, -0.25]\nmaterial = { refractive_index = 2.0 }\n\
        [[objects]]\nname = \"C\"\nshape = \"sphere\"\ntranslate = [0, 0, 0.25]\nmaterial = { refractive_index = 2.5 }\n\
        [[lights]]\nposition = [0, 0, -10]\n\
        [ray]\norigin = [0, 0, -4]\ndirection = [0, 0, 1]\n";
    let sc = scene(toml);
    let s = solve_scene::<Exact>(&sc).unwrap();
    let t: Vec<f64> = s.order.iter().map(|r| s.t(*r).to_f64()).collect();
    assert_eq!(t, [2.0, 2.75, 3.25, 4.75, 5.25, 6.0]);
    let crossings: Vec<usize> = s.order.iter().map(|r| r.object).collect();
    let book = [
        (1.0, 1.5),
        (1.5, 2.0),
        (2.0, 2.5),
        (2.5, 2.5),
        (2.5, 1.5),
        (1.5, 1.0),
    ];
    let world = raysteps::solve::world::World::<Exact>::new(
        &sc.objects,
        &sc.lights,
        raysteps::solve::Formulas::Textbook,
        raysteps::solve::world::Offset::ErrorBound,
    )
    .unwrap();
    for (at, (n1, n2)) in book.into_iter().enumerate() {
        let m = Media::<Exact>::at(&crossings, at, &world);
        assert_eq!((m.n1.to_f64(), m.n2.to_f64()), (n1, n2), "crossing {at}");
    }
    // The visible hit is the first crossing: from empty space into A.
    let sh = s.shading.unwrap();
    assert_eq!((sh.media.left, sh.media.entered), (None, Some(0)));
}

fn sphere_ray(origin: &str, direction: &str, material: &str, depth: u32) -> String {
    format!(
        "[[objects]]\nshape = \"sphere\"\n{material}\n\
         [[lights]]\nposition = [-10, 10, -10]\n[trace]\ndepth = {depth}\n\
         [ray]\norigin = {origin}\ndirection = {direction}\n"
    )
}

#[test]
fn total_internal_reflection_inside_a_glass_sphere() {
    // The book: a ray from (0, 0, √2/2) along +y meets the sphere from inside at 45°,
    // beyond glass's critical angle arcsin(1/1.5) ≈ 41.81°.
    let s = shading(&sphere_ray("[0, 0, \"sqrt(2)/2\"]", "[0, 1, 0]", GLASS, 5));
    assert!(s.inside);
    let r = s.refracted.as_ref().unwrap();
    assert_eq!((s.media.n1.to_f64(), s.media.n2.to_f64()), (1.5, 1.0));
    assert!(r.total_internal_reflection && r.ray.is_none() && r.cos_t.is_none());
    // sin²θt = 1.5²·(1 − 1/2) = 9/8 exactly.
    assert_eq!(r.sin2_t, Exact::parse("9/8").unwrap());
    assert!((r.incidence_deg() - 45.0).abs() < 1e-12);
    // refracted_color under total internal reflection is black.
    assert!(r.colour.iter().all(|c| c.is_exact() && c.exact.is_zero()));
}

#[test]
fn schlick_under_total_internal_reflection_is_one() {
    let material = "material = { transparency = 1.0, reflective = 0.5, refractive_index = 1.5 }";
    let s = shading(&sphere_ray(
        "[0, 0, \"sqrt(2)/2\"]",
        "[0, 1, 0]",
        material,
        1,
    ));
    let sc = s.schlick.unwrap();
    assert_eq!(sc.reflectance, Exact::from(1));
    assert!(sc.cos.is_none());
}

#[test]
fn schlick_with_a_perpendicular_viewing_angle() {
    // From the centre along +y: n1 = 1.5 inside, n2 = 1; cos = 1, R = r0 = (0.5/2.5)² = 0.04.
    let material = "material = { transparency = 1.0, reflective = 0.5, refractive_index = 1.5 }";
    let s = shading(&sphere_ray("[0, 0, 0]", "[0, 1, 0]", material, 1));
    let sc = s.schlick.unwrap();
    assert_eq!(sc.r0, Exact::parse("1/25").unwrap());
    assert_eq!(sc.reflectance, Exact::parse("1/25").unwrap());
}

#[test]
fn schlick_with_a_small_angle_and_n2_greater_than_n1() {
    let material = "material = { transparency = 1.0, reflective = 0.5, refractive_index = 1.5 }";
    let s = shading(&sphere_ray("[0, 0.99, -2]", "[0, 0, 1]", material, 1));
    let sc = s.schlick.unwrap();
    // n1 = 1 < n2 = 1.5: cos = cos θi = √(1 − 0.99²) = √199/100.
    assert_eq!(sc.cos, Some(Exact::parse("sqrt(199)/100").unwrap()));
    // The book prints 0.48873 and compares within its EPSILON 1e-4; the exact value is
    // 0.488814…, 8e-5 from the printed one, so the book's value holds to its own tolerance.
    assert!((sc.reflectance.to_f64() - 0.48873).abs() < 1e-4);
    // Independently: r0 + (1 − r0)(1 − cos)⁵ in f64.
    let cos = (1.0f64 - 0.99 * 0.99).sqrt();
    let expected = 0.04 + 0.96 * (1.0 - cos).powi(5);
    assert!((sc.reflectance.to_f64() - expected).abs() < 1e-12);
}

/// The book's default world with a glass floor (transparency 0.5, index 1.5, and the
/// material's reflectivity `reflective`) and a red ball below it (ambient 0.5).
fn glass_floor(reflective: &str) -> String {
    format!(
        "[[objects]]\nshape = \"sphere\"\nmaterial = {{ colour = [0.8, 1.0, 0.6], diffuse = 0.7, specular = 0.2 }}\n\
         [[objects]]\nshape = \"sphere\"\nscale = 0.5\n\
         [[objects]]\nname = \"floor\"\nshape = \"plane\"\ntranslate = [0, -1, 0]\n\
         material = {{ transparency = 0.5, refractive_index = 1.5{reflective} }}\n\
         [[objects]]\nname = \"ball\"\nshape = \"sphere\"\ntranslate = [0, -3.5, -0.5]\n\
         material = {{ colour = [1, 0, 0], ambient = 0.5 }}\n\
         [[lights]]\nposition = [-10, 10, -10]\n\
         [ray]\norigin = [0, 0, -3]\ndirection = [0, \"-sqrt(2)/2\", \"sqrt(2)/2\"]\n"
    )
}

#[test]
fn shade_hit_with_a_transparent_material() {
    let s = shading(&glass_floor(""));
    let r = s.refracted.as_ref().unwrap();
    assert_eq!((s.media.n1.to_f64(), s.media.n2.to_f64()), (1.0, 1.5));
    let ray = r.ray.as_ref().unwrap();
    // The refracted ray sees the ball, in the floor's shadow: ambient alone, (0.5, 0, 0),
    // times the transparency 0.5.
    assert_eq!(ray.seen.as_ref().map(|(k, _)| *k), Some(3));
    let ball = ray.shading.as_ref().unwrap();
    assert!(ball.lights[0].shadowed);
    assert_eq!(
        ball.media.left,
        Some(2),
        "the ray leaves the floor's medium"
    );
    close(
        std::array::from_fn(|k| r.colour[k].value()),
        [0.25, 0.0, 0.0],
        1e-12,
    );
    assert!(s.schlick.is_none());
    // The book's (0.93642, 0.68642, 0.68642).
    close(colour(&s), [0.93642, 0.68642, 0.68642], 5e-5);
}

#[test]
fn shade_hit_with_a_reflective_transparent_material() {
    let s = shading(&glass_floor(", reflective = 0.5"));
    assert!(s.schlick.is_some());
    // The book's (0.93391, 0.69643, 0.69243).
    close(colour(&s), [0.93391, 0.69643, 0.69243], 5e-5);
}

#[test]
fn the_refracted_colour_at_depth_zero_is_black() {
    let s = shading(&sphere_ray("[0, 0, -5]", "[0, 0, 1]", GLASS, 0));
    let r = s.refracted.as_ref().unwrap();
    let ray = r.ray.as_ref().unwrap();
    assert!(!ray.followed && ray.shading.is_none());
    assert!(r.colour.iter().all(|c| c.exact.is_zero()));
}

/// Snell's law and the refracted direction against an f64 computation from the vector
/// form of Snell's law (Heckbert's), for rays entering a glass sphere at many angles.
#[test]
fn snells_law_holds_and_the_direction_is_the_vector_form() {
    for k in 0..20 {
        // The ray from (0, h, −5) along +z, h from 0 to 0.95.
        let h = f64::from(k) * 0.05;
        let toml = sphere_ray(&format!("[0, \"{k}/20\", -5]"), "[0, 0, 1]", GLASS, 1);
        let s = shading(&toml);
        let r = s.refracted.as_ref().unwrap();
        // Independently: the point (0, h, −√(1 − h²)), normal = the point, eye = (0, 0, −1).
        let n = [0.0, h, -(1.0 - h * h).sqrt()];
        let cos_i = -n[2];
        let eta = 1.0 / 1.5;
        let cos_t = (1.0 - eta * eta * (1.0 - cos_i * cos_i)).sqrt();
        let direction: Vec<f64> = (0..3)
            .map(|c| eta * [0.0, 0.0, 1.0][c] + (eta * cos_i - cos_t) * n[c])
            .collect();
        let got: Vec<f64> = r
            .ray
            .as_ref()
            .unwrap()
            .direction
            .to_array()
            .iter()
            .map(|x| x.to_f64())
            .collect();
        for c in 0..3 {
            assert!(
                (got[c] - direction[c]).abs() < 1e-12,
                "h = {h}: {got:?} against {direction:?}"
            );
        }
        // n1 sin θ1 = n2 sin θ2, with the angles the document prints.
        let (t1, t2) = (
            r.incidence_deg().to_radians(),
            r.refraction_deg().unwrap().to_radians(),
        );
        assert!((t1.sin() - 1.5 * t2.sin()).abs() < 1e-12, "h = {h}");
        // A unit refracted direction: the exact length is 1.
        let d = &r.ray.as_ref().unwrap().direction;
        assert_eq!(d.dot(d), Exact::from(1), "h = {h}");
    }
}

#[test]
fn the_refraction_sentences_follow_the_numbers() {
    // 45° from inside glass: sin²θt = 9/8 > 1, worked by hand above.
    let total = document(&sphere_ray("[0, 0, \"sqrt(2)/2\"]", "[0, 1, 0]", GLASS, 1));
    let tir = say("total_internal_reflection");
    let tir_start = &tir[..tir.find("THETA").unwrap()];
    assert!(total.contains(tir_start), "{total}");
    assert!(!total.contains(&say("refracted_direction")));
    assert!(total.contains(&say("colour_refracted")));
    // The critical angle arcsin(1/1.5) ≈ 41.81°, and θi = 45°.
    assert!(
        total.contains("41.81^\\circ") && total.contains("45^\\circ"),
        "{total}"
    );
    // Head-on into glass: sin²θt = 0 ≤ 1, the ray passes and is followed.
    let passes = document(&sphere_ray("[0, 0, -5]", "[0, 0, 1]", GLASS, 1));
    assert!(passes.contains(&say("refracted_direction")));
    assert!(passes.contains(&say("refracts_followed").replace("NUMBER", "1")));
    assert!(passes.contains(&say("bounce_heading_refracted").replace("NUMBER", "1")));
    // The containers: from the empty space into the sphere, then out of it (the second
    // bounce's point is on the sphere's far side, reached from inside).
    assert!(passes.contains(&say("empty_space")));
    // Depth 0: the refracted ray is not followed.
    let spent = document(&sphere_ray("[0, 0, -5]", "[0, 0, 1]", GLASS, 0));
    assert!(spent.contains(&say("refracts_depth_spent")));
    assert!(!spent.contains(&say("bounce_heading_refracted").replace("NUMBER", "1")));
    // Schlick: the glass floor both reflects and refracts.
    let both = document(&glass_floor(", reflective = 0.5"));
    let schlick = say("schlick");
    assert!(both.contains(&schlick[..schlick.find("BOOK").unwrap()]));
    assert!(both.contains(&say("colour_both")));
    let total_both = document(&sphere_ray(
        "[0, 0, \"sqrt(2)/2\"]",
        "[0, 1, 0]",
        "material = { transparency = 1.0, reflective = 0.5, refractive_index = 1.5 }",
        1,
    ));
    let schlick_total = say("schlick_total");
    assert!(total_both.contains(&schlick_total[..schlick_total.find("BOOK").unwrap()]));
}

#[test]
fn the_json_gives_the_refraction() {
    let input = Input::from_toml(&glass_floor(", reflective = 0.5"), "glass.toml").unwrap();
    let options = raysteps::document::Options::new(raysteps::document::Format::Json);
    let v: serde_json::Value =
        serde_json::from_str(&raysteps::document::render_input_text(&input, &options).unwrap())
            .unwrap();
    let sh = &v["shading"];
    let r = &sh["refracted"];
    assert_eq!(r["n1"]["exact"], "1");
    assert_eq!(r["n2"]["exact"], "3/2");
    assert_eq!(r["cos_i"]["exact"], "sqrt(2)/2");
    // sin²θt = (2/3)²·(1 − 1/2) = 2/9, by hand.
    assert_eq!(r["sin2_t"]["exact"], "2/9");
    assert_eq!(r["total_internal_reflection"], false);
    // cos θt = √7/3: direction = (2/3·√2/2 − √7/3)·(0, 1, 0) − 2/3·(0, −√2/2, −√2/2)... as
    // (0, −√7/3, √2/3).
    assert_eq!(r["direction"][1]["exact"], "-sqrt(7)/3");
    assert_eq!(r["direction"][2]["exact"], "sqrt(2)/3");
    // Schlick by hand: r0 = 1/25, cos = √2/2, R = 1/25 + 24/25·(1 − √2/2)⁵.
    let expected = 0.04 + 0.96 * (1.0 - 0.5f64.sqrt()).powi(5);
    assert!((sh["schlick"]["value"].as_f64().unwrap() - expected).abs() < 1e-12);
    // colour = surface + R·reflected + (1 − R)·refracted, channel by channel.
    for k in 0..3 {
        let sum = sh["surface"][k]["value"].as_f64().unwrap()
            + expected * sh["reflected"]["colour"][k]["value"].as_f64().unwrap()
            + (1.0 - expected) * r["colour"][k]["value"].as_f64().unwrap();
        assert!((sh["colour"][k]["value"].as_f64().unwrap() - sum).abs() < 1e-12);
    }
}

// ------------------------------------------------------------------ against a brute force

use glam::DVec3;
use raysteps::rng::SplitMix64;

/// A sphere of centre `c` and radius `r` with its material, met in world space directly
/// (no matrices): |o + t·d − c|² = r².
struct Ball {
    c: DVec3,
    r: f64,
    colour: DVec3,
    reflective: f64,
    transparency: f64,
    index: f64,
}

/// Why the brute force declines a scene: some decision is within its rounding of its
/// threshold.
struct TooClose;

struct World {
    balls: Vec<Ball>,
    light: DVec3,
}

impl World {
    /// Every crossing of the line o + t·d, (t, ball), ascending.
    fn crossings(&self, o: DVec3, d: DVec3) -> Result<Vec<(f64, usize)>, TooClose> {
        let mut out = Vec::new();
        for (k, b) in self.balls.iter().enumerate() {
            let oc = o - b.c;
            let (a, h, c) = (d.dot(d), oc.dot(d), oc.dot(oc) - b.r * b.r);
            let disc = h * h - a * c;
            if disc.abs() < 1e-9 {
                return Err(TooClose);
            }
            if disc > 0.0 {
                out.push(((-h - disc.sqrt()) / a, k));
                out.push(((-h + disc.sqrt()) / a, k));
            }
        }
        out.sort_by(|x, y| x.0.total_cmp(&y.0));
        if out
            .windows(2)
            .any(|w| w[0].1 != w[1].1 && (w[1].0 - w[0].0).abs() < 1e-6)
        {
            return Err(TooClose);
        }
        Ok(out)
    }

    /// The colour seen along o + t·d, `depth` bounces left (the book's shade_hit,
    /// reflected_color, refracted_color and schlick, in f64).
    fn colour(&self, o: DVec3, d: DVec3, depth: u32) -> Result<DVec3, TooClose> {
        let xs = self.crossings(o, d)?;
        // The ray's own surface is at t = 0 up to rounding: a hit is t > 1e-9.
        if xs.iter().any(|(t, _)| *t > 1e-12 && *t < 1e-6) {
            return Err(TooClose);
        }
        let Some(at) = xs.iter().position(|(t, _)| *t > 1e-6) else {
            return Ok(DVec3::ZERO);
        };
        let (t, k) = xs[at];
        // The containers rule.
        let mut containers: Vec<usize> = Vec::new();
        let (mut n1, mut n2) = (1.0, 1.0);
        for (i, (_, j)) in xs.iter().enumerate().take(at + 1) {
            if i == at {
                n1 = containers.last().map_or(1.0, |c| self.balls[*c].index);
            }
            match containers.iter().position(|c| c == j) {
                Some(p) => {
                    containers.remove(p);
                }
                None => containers.push(*j),
            }
            if i == at {
                n2 = containers.last().map_or(1.0, |c| self.balls[*c].index);
            }
        }
        let b = &self.balls[k];
        let p = o + d * t;
        let eye = -d.normalize();
        let mut n = (p - b.c) / b.r;
        if n.dot(eye) < 0.0 {
            n = -n;
        }
        // Phong with one light and its shadow.
        let to = self.light - p;
        let us = self.crossings(p, to)?;
        if us
            .iter()
            .any(|(u, _)| (u.abs() > 1e-12 && u.abs() < 1e-6) || (u - 1.0).abs() < 1e-9)
        {
            return Err(TooClose);
        }
        let shadowed = us.iter().any(|(u, _)| *u > 1e-6 && *u < 1.0);
        let mut surface = b.colour * 0.1;
        let lv = to.normalize();
        let ldn = lv.dot(n);
        if ldn.abs() < 1e-9 {
            return Err(TooClose);
        }
        if !shadowed && ldn > 0.0 {
            surface += b.colour * 0.9 * ldn;
            let rde = (n * 2.0 * ldn - lv).dot(eye);
            if rde.abs() < 1e-9 {
                return Err(TooClose);
            }
            if rde > 0.0 {
                surface += DVec3::splat(0.9 * rde.powi(10));
            }
        }
        let mut reflected = DVec3::ZERO;
        if b.reflective > 0.0 && depth > 0 {
            let dir = -eye - n * 2.0 * (-eye).dot(n);
            reflected = self.colour(p, dir, depth - 1)? * b.reflective;
        }
        let mut refracted = DVec3::ZERO;
        let ratio = n1 / n2;
        let cos_i = eye.dot(n);
        let sin2_t = ratio * ratio * (1.0 - cos_i * cos_i);
        if b.transparency > 0.0 {
            if (sin2_t - 1.0).abs() < 1e-9 {
                return Err(TooClose);
            }
            if sin2_t < 1.0 && depth > 0 {
                let cos_t = (1.0 - sin2_t).sqrt();
                let dir = n * (ratio * cos_i - cos_t) - eye * ratio;
                refracted = self.colour(p, dir, depth - 1)? * b.transparency;
            }
        }
        if b.reflective > 0.0 && b.transparency > 0.0 {
            let r0 = ((n1 - n2) / (n1 + n2)).powi(2);
            let reflectance = if n1 > n2 && sin2_t > 1.0 {
                1.0
            } else {
                let cos = if n1 > n2 {
                    (1.0 - sin2_t).sqrt()
                } else {
                    cos_i
                };
                r0 + (1.0 - r0) * (1.0 - cos).powi(5)
            };
            return Ok(surface + reflected * reflectance + refracted * (1.0 - reflectance));
        }
        Ok(surface + reflected + refracted)
    }
}

/// What a compared scene went through at its visible point: a refracted ray followed,
/// total internal reflection, Schlick's weighing.
#[derive(Default)]
struct Seen {
    refracted: usize,
    total: usize,
    schlick: usize,
}

fn glass_compare_one(rng: &mut SplitMix64, seen: &mut Seen) -> Option<Result<(), String>> {
    let mut pick = |lo: i64, hi: i64| lo + rng.below((hi - lo + 1) as u64) as i64;
    let f = |v: [i64; 3]| DVec3::new(v[0] as f64, v[1] as f64, v[2] as f64);
    let count = pick(1, 3) as usize;
    let mut toml = String::new();
    let mut balls = Vec::new();
    for _ in 0..count {
        let c = [pick(-3, 3), pick(-3, 3), pick(-3, 3)];
        let r = pick(1, 3);
        let colour = [pick(0, 4), pick(0, 4), pick(0, 4)];
        let reflective = [0, 0, 1][pick(0, 2) as usize];
        let transparency = [0, 1, 2][pick(0, 2) as usize];
        let index = [2, 3, 4][pick(0, 2) as usize];
        toml += &format!(
            "[[objects]]\nshape = \"sphere\"\nscale = {r}\ntranslate = {c:?}\n\
             material = {{ colour = [\"{}/4\", \"{}/4\", \"{}/4\"], shininess = 10, reflective = \"{reflective}/2\", transparency = \"{transparency}/2\", refractive_index = \"{index}/2\" }}\n",
            colour[0], colour[1], colour[2]
        );
        balls.push(Ball {
            c: f(c),
            r: r as f64,
            colour: f(colour) / 4.0,
            reflective: reflective as f64 / 2.0,
            transparency: transparency as f64 / 2.0,
            index: index as f64 / 2.0,
        });
    }
    let light = [pick(-9, 9), pick(-9, 9), pick(-9, 9)];
    // Half the rays start near the middle, often inside a sphere.
    let far = pick(0, 1) * 8 + 1;
    let origin = [pick(-far, far), pick(-far, far), pick(-far, far)];
    let aim = [pick(-2, 2), pick(-2, 2), pick(-2, 2)];
    let direction: [i64; 3] = std::array::from_fn(|i| aim[i] - origin[i]);
    if direction == [0, 0, 0] {
        return None;
    }
    let depth = pick(1, 2) as u32;
    toml += &format!(
        "[[lights]]\nposition = {light:?}\n[trace]\ndepth = {depth}\n\
         [ray]\norigin = {origin:?}\ndirection = {direction:?}\n"
    );
    let world = World {
        balls,
        light: f(light),
    };
    let want = world.colour(f(origin), f(direction), depth).ok()?;
    let Input::Scene(sc) = Input::from_toml(&toml, "random.toml").ok()? else {
        unreachable!()
    };
    let s = match solve_scene::<Exact>(&sc) {
        Ok(s) => s,
        Err(e) => return Some(Err(format!("{e:?}\n{toml}"))),
    };
    let got: [f64; 3] = match &s.shading {
        Some(sh) => std::array::from_fn(|k| sh.colour[k].value()),
        None => [0.0; 3],
    };
    for (g, w) in got.iter().zip(want.to_array()) {
        if (g - w).abs() > 1e-9 {
            return Some(Err(format!("{got:?} against {want}\n{toml}")));
        }
    }
    // The f64 mode, its secondary rays offset by the point's error bound, agrees too.
    let f64_colour: [f64; 3] = match solve_scene::<f64>(&sc) {
        Ok(s) => s
            .shading
            .as_ref()
            .map_or([0.0; 3], |sh| std::array::from_fn(|k| sh.colour[k].value())),
        Err(e) => return Some(Err(format!("f64: {e:?}\n{toml}"))),
    };
    for (g, w) in f64_colour.iter().zip(want.to_array()) {
        if (g - w).abs() > 1e-7 {
            return Some(Err(format!("f64 {f64_colour:?} against {want}\n{toml}")));
        }
    }
    if let Some(sh) = &s.shading {
        seen.count(sh);
    }
    Some(Ok(()))
}

impl Seen {
    /// Counts what every point of the bounce tree went through.
    fn count(&mut self, sh: &Shading<Exact>) {
        self.schlick += usize::from(sh.schlick.is_some());
        if let Some(r) = &sh.refracted {
            self.total += usize::from(r.total_internal_reflection);
            if let Some(ray) = r.ray.as_ref().filter(|r| r.followed) {
                self.refracted += 1;
                if let Some(next) = &ray.shading {
                    self.count(next);
                }
            }
        }
        if let Some(next) = sh.reflected.as_ref().and_then(|r| r.shading.as_ref()) {
            self.count(next);
        }
    }
}

/// The exact colour equals the book's recursive shader written here in f64 (spheres met
/// in world space without matrices, the containers rule, Snell, total internal reflection,
/// Schlick) to 1e-9, and the f64 mode's to 1e-7, on 100 random scenes of glass, mirror and plain spheres (SplitMix64,
/// seed 14) where no decision is within the f64 shader's rounding of its threshold.
#[test]
fn the_colour_is_a_brute_force_glass_shader_on_100_random_scenes() {
    let mut rng = SplitMix64::new(14);
    let (mut compared, mut seen) = (0, Seen::default());
    for _ in 0..20_000 {
        if compared == 100 {
            break;
        }
        if let Some(result) = glass_compare_one(&mut rng, &mut seen) {
            result.unwrap();
            compared += 1;
        }
    }
    assert_eq!(compared, 100);
    // The scenes exercise what they are for.
    assert!(
        seen.refracted >= 20 && seen.total >= 1 && seen.schlick >= 10,
        "refracted {}, total internal reflection {}, Schlick {}",
        seen.refracted,
        seen.total,
        seen.schlick
    );
}

// ------------------------------------------------------------------ the figure

use raysteps::figure::{Labels, REFLECTED, REFRACTED, render_world};

#[test]
fn the_figure_draws_the_reflected_and_the_refracted_ray() {
    let sc = scene(&glass_floor(", reflective = 0.5"));
    let s = solve_scene::<Exact>(&sc).unwrap();
    let world = raysteps::figure::World::from_scene(&s);
    assert_eq!(world.bounces.len(), 2);
    let (reflected, refracted) = (&world.bounces[0], &world.bounces[1]);
    assert!(!reflected.refracted && refracted.refracted);
    // Both leave the visible point (0, −1, −2).
    for b in &world.bounces {
        assert!(b.from.distance(glam::Vec3::new(0.0, -1.0, -2.0)) < 1e-6);
    }
    // The reflected ray (0, 1, 1)/√2 meets the unit sphere at (0, 0, −1), by hand.
    assert!(
        reflected
            .to
            .unwrap()
            .distance(glam::Vec3::new(0.0, 0.0, -1.0))
            < 1e-6
    );
    // The refracted ray (0, −√7, √2)/3 meets the ball (centre (0, −3.5, −0.5), radius 1):
    // solved here in f64.
    let d = DVec3::new(0.0, -(7f64.sqrt()), 2f64.sqrt()) / 3.0;
    let oc = DVec3::new(0.0, -1.0, -2.0) - DVec3::new(0.0, -3.5, -0.5);
    let h = oc.dot(d);
    let t = -h - (h * h - (oc.dot(oc) - 1.0)).sqrt();
    let p = DVec3::new(0.0, -1.0, -2.0) + d * t;
    assert!(refracted.to.unwrap().as_dvec3().distance(p) < 1e-5);
    // Both are drawn: pixels of their colours in the world panel (the light moved near, so
    // that the panel frames the floor closely; the reflected ray, behind the big sphere,
    // shows only where it leaves the floor).
    let near_light = glass_floor(", reflective = 0.5").replace("[-10, 10, -10]", "[-2, 2, -4]");
    let s = solve_scene::<Exact>(&scene(&near_light)).unwrap();
    let figure = render_world(
        &raysteps::figure::World::from_scene(&s),
        1440,
        540,
        &Labels::default(),
    );
    let near = |c: [u8; 3], want: [f32; 3]| {
        (0..3).all(|k| (f32::from(c[k]) / 255.0 - want[k]).abs() < 0.04)
    };
    for colour in [REFLECTED, REFRACTED] {
        let count = (0..480)
            .flat_map(|y| (0..720).map(move |x| (x, y)))
            .filter(|&(x, y)| near(figure.pixel(x, y), colour))
            .count();
        assert!(count >= 5, "{count} pixels of {colour:?}");
    }
    // A scene without a reflective or transparent surface has none.
    let plain = scene(&sphere_ray("[0, 0, -5]", "[0, 0, 1]", "", 0));
    assert!(
        raysteps::figure::World::from_scene(&solve_scene::<Exact>(&plain).unwrap())
            .bounces
            .is_empty()
    );
}

// ------------------------------------------------------------------ the camera's image

/// The camera's image of a lit scene, as `render --camera` draws it: each camera pixel's
/// 8-bit colour (an image this small is enlarged by whole pixels; the centre of each is
/// read, away from the worked pixel's outline).
fn lit_image(sc: &Scene) -> Vec<[u8; 3]> {
    let raysteps::problem::Sight::Camera(camera) = &sc.sight else {
        panic!("a camera")
    };
    let options = raysteps::document::Options::new(raysteps::document::Format::Markdown);
    let s32 = raysteps::document::scene::solve_f32(sc, &options).unwrap();
    let world = raysteps::figure::World::from_scene(&s32);
    let lighting = raysteps::figure::image::Lighting::of(sc).unwrap();
    let f = raysteps::figure::image::render(
        &world,
        s32.camera.as_ref().unwrap(),
        camera.size,
        camera.pixel,
        lighting.as_ref(),
    );
    let [w, h] = camera.size;
    let scale = f.width / w;
    (0..h)
        .flat_map(|py| (0..w).map(move |px| (px, py)))
        .map(|(px, py)| f.pixel(px * scale + scale / 2, py * scale + scale / 2))
        .collect()
}

#[test]
fn the_camera_image_of_the_books_world_has_its_published_pixel() {
    // Chapter 7, "Rendering a world with a camera": 11 × 11, fov π/2, from (0, 0, −5);
    // pixel (5, 5) is (0.38066, 0.47583, 0.2855), 8-bit (97, 121, 73).
    let sc = scene(
        "[[objects]]\nshape = \"sphere\"\nmaterial = { colour = [0.8, 1.0, 0.6], diffuse = 0.7, specular = 0.2 }\n\
         [[objects]]\nshape = \"sphere\"\nscale = 0.5\n[[lights]]\nposition = [-10, 10, -10]\n\
         [camera]\nfrom = [0, 0, -5]\nto = [0, 0, 0]\nup = [0, 1, 0]\nfov = 90\nsize = [11, 11]\npixel = [5, 5]\n",
    );
    assert_eq!(lit_image(&sc)[5 * 11 + 5], [97, 121, 73]);
}

#[test]
fn every_pixel_of_a_lit_camera_image_is_the_exact_colour() {
    // A glass ball over a mirror floor, a green ball beside: shadows, reflection,
    // refraction and Schlick in every pixel's colour, depth 1.
    let toml = |px: u32, py: u32| {
        format!(
            "[[objects]]\nshape = \"sphere\"\ntranslate = [0, 1, 0]\n\
             material = {{ colour = [0.1, 0.1, 0.1], diffuse = 0.1, shininess = 50, reflective = 0.5, transparency = 0.9, refractive_index = 1.5 }}\n\
             [[objects]]\nshape = \"sphere\"\ntranslate = [2, 0.5, 1]\nscale = 0.5\n\
             material = {{ colour = [0.1, 1, 0.5], specular = 0.3, shininess = 10 }}\n\
             [[objects]]\nshape = \"plane\"\nmaterial = {{ specular = 0, reflective = 0.25 }}\n\
             [[lights]]\nposition = [-10, 10, -10]\n[trace]\ndepth = 1\n\
             [camera]\nfrom = [0, 1.5, -2.5]\nto = [0, 1, 0]\nup = [0, 1, 0]\nfov = 90\nsize = [8, 6]\npixel = [{px}, {py}]\n"
        )
    };
    let image = lit_image(&scene(&toml(0, 0)));
    let (mut agree, mut total, mut seen) = (0, 0, Seen::default());
    for py in 0..6 {
        for px in 0..8 {
            let s = solve_scene::<Exact>(&scene(&toml(px, py))).unwrap();
            if let Some(sh) = &s.shading {
                seen.count(sh);
            }
            let exact = s.shading.as_ref().map_or([0; 3], |sh| {
                sh.colour
                    .each_ref()
                    .map(|c| (c.value().clamp(0.0, 1.0) * 255.0).round() as u8)
            });
            let got = image[(py * 8 + px) as usize];
            total += 1;
            // One 8-bit step for f32's rounding of the colour.
            agree += usize::from((0..3).all(|k| got[k].abs_diff(exact[k]) <= 1));
        }
    }
    assert_eq!(
        agree, total,
        "{agree} of {total} pixels within one 8-bit step"
    );
    // The glass ball fills much of the image: many pixels refract.
    assert!(
        seen.refracted >= 8 && seen.schlick >= 8,
        "{} refracted, {} Schlick",
        seen.refracted,
        seen.schlick
    );
}

#[test]
fn check_names_n1_and_n2_swapped() {
    use crate::common::check_scene;
    use raysteps::class::check::{Judging, Mistake};
    let glass = scene(&glass_floor(", reflective = 0.5"));
    // From the air into the floor: n1 = 1, n2 = 3/2; swapped, sin²θt = (3/2)²·(1/2) = 9/8.
    let r = check_scene(
        &glass,
        "shading.refracted.n1 = 1.5\nshading.refracted.n2 = 1\nshading.refracted.sin2_t = 1.125\n\
         shading.refracted.cos_i = \"√2/2\"\nshading.schlick = 0.04207\n",
        "answers.toml",
        Judging::default(),
        raysteps::problem::Lang::En,
    )
    .unwrap();
    for name in [
        "shading.refracted.n1",
        "shading.refracted.n2",
        "shading.refracted.sin2_t",
    ] {
        let s = r.steps.iter().find(|s| s.step.name() == name).unwrap();
        assert!(
            !s.correct && s.diagnosis == [Mistake::IndicesInverted],
            "{name}"
        );
    }
    for name in ["shading.refracted.cos_i", "shading.schlick"] {
        assert!(
            r.steps
                .iter()
                .find(|s| s.step.name() == name)
                .unwrap()
                .correct
        );
    }
}

/// The scene of the shadow-acne report: Situation A's ellipsoid lit from (10, 10, 0), seen
/// from about 17 units, where f32 puts hit points some 10⁻⁵ off the surface (a field of
/// view of 90°, whose pixels' rays the exact solver works in a fraction of a second).
fn acne_scene(px: u32, py: u32) -> String {
    format!(
        "[[objects]]\nshape = \"sphere\"\nscale = [3, 2, 1]\nrotate = [0, 0, 45]\ntranslate = [-3, 1, 0]\n\
         material = {{ colour = [1, 0.2, 0.2], diffuse = 0.7, specular = 0.3, shininess = 50 }}\n\
         [[lights]]\nposition = [10, 10, 0]\n\
         [camera]\nfrom = [8, 6, -14]\nto = [-2, 0, 0]\nup = [0, 1, 0]\nfov = 90\nsize = [120, 90]\npixel = [{px}, {py}]\n"
    )
}

fn eight_bit(sh: Option<&Shading<impl raysteps::Scalar>>) -> [u8; 3] {
    sh.map_or([0; 3], |sh| {
        sh.colour
            .each_ref()
            .map(|c| (c.value().clamp(0.0, 1.0) * 255.0).round() as u8)
    })
}

#[test]
fn no_pixel_of_a_float_image_shadows_itself() {
    let image = lit_image(&scene(&acne_scene(0, 0)));
    let (mut agree, mut object, mut grazing) = (0usize, 0usize, Vec::new());
    let mut object_off = 0usize;
    for py in 0..90u32 {
        for px in 0..120u32 {
            // The correction in f64, whose secondary rays leave the surface by the point's
            // rounding-error bound (its interval twin's): certified against acne.
            let s = solve_scene::<f64>(&scene(&acne_scene(px, py))).unwrap();
            let expected = eight_bit(s.shading.as_ref());
            let got = image[(py * 120 + px) as usize];
            if let Some(sh) = &s.shading {
                object += 1;
                let ldn = sh.lights[0].light_dot_normal;
                if !sh.lights[0].shadowed && ldn > 0.0 && ldn < 0.15 {
                    grazing.push((px, py));
                }
            }
            let within = (0..3).all(|k| got[k].abs_diff(expected[k]) <= 1);
            agree += usize::from(within);
            object_off += usize::from(!within && s.shading.is_some());
        }
    }
    let total = 120 * 90;
    // Acne darkens lit pixels of the object itself: at most one in a hundred may differ (a
    // silhouette pixel where f32 and f64 part ways on hit or miss).
    assert!(
        object_off * 100 <= object,
        "{object_off} of the object's {object} pixels off by more than one step"
    );
    assert!(object > 100, "the ellipsoid is seen: {object} pixels");
    assert!(
        agree * 1000 >= total * 999,
        "{agree} of {total} pixels within one 8-bit step of the correction's colour"
    );
    // Where the light grazes the surface (ℓ·n < 0.15), acne's pixels: against the exact
    // colour itself, a few of them.
    assert!(grazing.len() >= 4, "{} grazing pixels", grazing.len());
    let step = grazing.len() / 4;
    for &(px, py) in grazing.iter().step_by(step).take(4) {
        let s = solve_scene::<Exact>(&scene(&acne_scene(px, py))).unwrap();
        let expected = eight_bit(s.shading.as_ref());
        let got = image[(py * 120 + px) as usize];
        assert!(
            (0..3).all(|k| got[k].abs_diff(expected[k]) <= 1),
            "pixel ({px}, {py}): {got:?} against the exact {expected:?}"
        );
    }
}
