//! Random problems for a suite of test vectors, reproducible by seed: an object of one of
//! the kinds asked, scaled, turned about one or two axes by multiples of 15° and moved by
//! small integers, and a ray from a point of small integers aimed near its centre. About
//! one problem in four is drawn as a degenerate case and named: a sphere's tangent, a ray
//! in a plane, a ray starting inside, a ray through a cone's apex, a ray parallel to a
//! cube's faces. The `glass` kind is a lit scene: a sphere of glass that also reflects,
//! under one light, met from outside or, as its degenerate case, from inside at a slant
//! past the critical angle (total internal reflection).

use crate::problem::Input;
use crate::rng::SplitMix64;

/// The kinds a suite may draw.
pub const KINDS: [&str; 7] = [
    "sphere", "plane", "cube", "cylinder", "cone", "triangle", "glass",
];

fn pick(rng: &mut SplitMix64, lo: i64, hi: i64) -> i64 {
    lo + rng.below((hi - lo + 1) as u64) as i64
}

fn triple(rng: &mut SplitMix64, lo: i64, hi: i64) -> [i64; 3] {
    [pick(rng, lo, hi), pick(rng, lo, hi), pick(rng, lo, hi)]
}

/// A glass sphere that also reflects, its refractive index, and one light.
fn glass_scene(rng: &mut SplitMix64, scale: i64, translate: [i64; 3]) -> String {
    let index = ["1.5", "1.25", "2"][pick(rng, 0, 2) as usize];
    let light = triple(rng, -9, 9);
    format!(
        "[[objects]]\nshape = \"sphere\"\nscale = {scale}\ntranslate = {translate:?}\n\
         material = {{ transparency = 0.9, reflective = 0.5, refractive_index = {index} }}\n\
         [[lights]]\nposition = {light:?}\nintensity = [1, 1, 1]\n"
    )
}

/// The object's keys beyond its shape, and the ray aimed at its centre.
fn ordinary(rng: &mut SplitMix64, kind: &str) -> String {
    if kind == "glass" {
        let translate = triple(rng, -3, 3);
        let scale = pick(rng, 1, 2);
        let scene = glass_scene(rng, scale, translate);
        let origin: [i64; 3] = std::array::from_fn(|k| translate[k] + pick(rng, -6, 6));
        let mut direction: [i64; 3] =
            std::array::from_fn(|k| translate[k] - origin[k] + pick(rng, -1, 1));
        if direction == [0, 0, 0] {
            direction = [1, 0, 0];
        }
        return format!("{scene}[ray]\norigin = {origin:?}\ndirection = {direction:?}\n");
    }
    let scale = triple(rng, 1, 3);
    let mut rotate = [0i64; 3];
    for _ in 0..pick(rng, 1, 2) {
        rotate[pick(rng, 0, 2) as usize] = 15 * pick(rng, -11, 12);
    }
    let translate = triple(rng, -4, 4);
    let origin = triple(rng, -9, 9);
    let mut direction: [i64; 3] =
        std::array::from_fn(|k| translate[k] - origin[k] + pick(rng, -1, 1));
    if direction == [0, 0, 0] {
        direction = [1, 0, 0];
    }
    format!(
        "[object]\nshape = \"{kind}\"\n{}scale = {scale:?}\nrotate = {rotate:?}\ntranslate = {translate:?}\n\
         [ray]\norigin = {origin:?}\ndirection = {direction:?}\n",
        extent(rng, kind)
    )
}

/// A cylinder's or cone's bounds, a triangle's corners.
fn extent(rng: &mut SplitMix64, kind: &str) -> String {
    match kind {
        "cylinder" | "cone" => {
            let lo = pick(rng, -2, 0);
            let hi = pick(rng, 1, 3);
            let closed = rng.below(2) == 0;
            format!("minimum = {lo}\nmaximum = {hi}\nclosed = {closed}\n")
        }
        "triangle" => {
            let mut corners = [triple(rng, -2, 2), triple(rng, -2, 2), triple(rng, -2, 2)];
            // Three corners in a line are no triangle: move the third off the line.
            let [a, b, c] = corners;
            let e1: [i64; 3] = std::array::from_fn(|k| b[k] - a[k]);
            let e2: [i64; 3] = std::array::from_fn(|k| c[k] - a[k]);
            let cross = [
                e1[1] * e2[2] - e1[2] * e2[1],
                e1[2] * e2[0] - e1[0] * e2[2],
                e1[0] * e2[1] - e1[1] * e2[0],
            ];
            if cross == [0, 0, 0] {
                corners = [[0, 1, 0], [-1, 0, 0], [1, 0, 0]];
            }
            format!("vertices = {corners:?}\n")
        }
        _ => String::new(),
    }
}

/// A degenerate case of `kind`, and its name; none for a kind without one.
fn degenerate(rng: &mut SplitMix64, kind: &str) -> Option<(String, &'static str)> {
    let translate = triple(rng, -3, 3);
    let [x, y, z] = translate;
    let at = |dx: i64, dy: i64, dz: i64| [x + dx, y + dy, z + dz];
    Some(match kind {
        "sphere" => {
            // The unit sphere moved by t, the ray along x at height 1 above its centre.
            let o = at(-5, 1, 0);
            (
                format!(
                    "[object]\nshape = \"sphere\"\ntranslate = {translate:?}\n[ray]\norigin = {o:?}\ndirection = [{}, 0, 0]\n",
                    pick(rng, 1, 3)
                ),
                "tangent",
            )
        }
        "plane" => {
            let o = at(-4, 0, pick(rng, -2, 2));
            (
                format!(
                    "[object]\nshape = \"plane\"\ntranslate = {translate:?}\n[ray]\norigin = {o:?}\ndirection = [1, 0, {}]\n",
                    pick(rng, -1, 1)
                ),
                "ray in the plane",
            )
        }
        "cube" => {
            if rng.below(2) == 0 {
                let d = triple(rng, -2, 2);
                let d = if d == [0, 0, 0] { [0, 0, 1] } else { d };
                (
                    format!(
                        "[object]\nshape = \"cube\"\nscale = {:?}\ntranslate = {translate:?}\n[ray]\norigin = {translate:?}\ndirection = {d:?}\n",
                        triple(rng, 1, 3)
                    ),
                    "start inside",
                )
            } else {
                let o = at(-5, 0, 0);
                (
                    format!(
                        "[object]\nshape = \"cube\"\ntranslate = {translate:?}\n[ray]\norigin = {o:?}\ndirection = [1, 0, 0]\n"
                    ),
                    "parallel to a face",
                )
            }
        }
        "cylinder" => (
            format!(
                "[object]\nshape = \"cylinder\"\nminimum = -1\nmaximum = 1\nclosed = true\ntranslate = {translate:?}\n[ray]\norigin = {translate:?}\ndirection = [{}, {}, 0]\n",
                pick(rng, 1, 3),
                pick(rng, -2, 2)
            ),
            "start inside",
        ),
        "cone" => {
            let o = at(-4, pick(rng, -4, 4), 0);
            let d: [i64; 3] = std::array::from_fn(|k| translate[k] - o[k]);
            (
                format!(
                    "[object]\nshape = \"cone\"\nminimum = -2\nmaximum = 2\ntranslate = {translate:?}\n[ray]\norigin = {o:?}\ndirection = {d:?}\n"
                ),
                "through the apex",
            )
        }
        "glass" => {
            // The unit sphere of glass at t, the ray from inside at height 9/10 above its
            // centre along ±x: it meets the surface at cos θi = √0.19, past every
            // index's critical angle here (n²·0.81 > 1 for n ≥ 1.25).
            let scene = glass_scene(rng, 1, translate);
            let sign = if rng.below(2) == 0 { 1 } else { -1 };
            (
                format!(
                    "{scene}[ray]\norigin = [{x}, \"{y} + 9/10\", {z}]\ndirection = [{sign}, 0, 0]\n"
                ),
                "total internal reflection",
            )
        }
        _ => return None,
    })
}

/// Problem `index` of a suite drawn from `seed` over `kinds`: its file's text and the
/// degenerate case it was drawn as.
pub fn draw(seed: u64, index: usize, kinds: &[&str]) -> (String, Option<&'static str>) {
    let mut rng = SplitMix64::new(seed ^ (index as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15));
    let kind = kinds[index % kinds.len()];
    if rng.below(4) == 0
        && let Some((text, case)) = degenerate(&mut rng, kind)
    {
        return (text, Some(case));
    }
    (ordinary(&mut rng, kind), None)
}

/// Problem `index` of a suite, read: one object and a ray, or a glass scene.
pub fn problem(seed: u64, index: usize, kinds: &[&str]) -> Option<(Input, Option<&'static str>)> {
    let (text, case) = draw(seed, index, kinds);
    Input::from_toml(&text, "random.toml")
        .ok()
        .map(|p| (p, case))
}
