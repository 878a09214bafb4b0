//! Checking a lit scene's illumination: the steps under `shading.` in an answers file
//! (`shading.normalv`, `shading.lights.0.diffuse`, `shading.refracted.n1`,
//! `shading.colour`, …, the names of the JSON output), judged against the exact shading of
//! the visible point, with the slips teachers see in Phong and Snell: the light's
//! direction not normalised, the normal not turned round inside, the shadow ray counting
//! the point's own surface at u = 0, the light reflected without its sign (reflect(ℓ, n)
//! for reflect(−ℓ, n)), n1 and n2 swapped, the ambient term left out.
//!
//! Each slip is worked again from the exact solution's own parts, so that a value is named
//! only when the mistaken computation gives it.
//!
//! A student's later illumination steps are also judged against their own earlier ones
//! ([`carry_shading`]: ℓ·n from their ℓ and n, the diffuse term from their ℓ·n, the colour
//! from their terms), with the helpers of [`super::carried`].

use std::cmp::Ordering;
use std::sync::OnceLock;

use crate::exact::Exact;
use crate::geometry::linalg::Vec3;
use crate::problem::{Lang, MAX_LIGHTS, Material};
use crate::solve::shading::{Channel, Shading};

use super::answer::Given;
use super::carried::{agrees, given, mark, one, vector, vector_agrees, wrong};
use super::key::KeyStep;
use super::{Mistake, Step, StepResult};

/// One light's steps.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum LightPart {
    Lightv,
    LightDotNormal,
    Ambient,
    Diffuse,
    Specular,
}

impl LightPart {
    pub const ALL: [LightPart; 5] = [
        LightPart::Lightv,
        LightPart::LightDotNormal,
        LightPart::Ambient,
        LightPart::Diffuse,
        LightPart::Specular,
    ];

    pub fn name(self) -> &'static str {
        match self {
            LightPart::Lightv => "lightv",
            LightPart::LightDotNormal => "light_dot_normal",
            LightPart::Ambient => "ambient",
            LightPart::Diffuse => "diffuse",
            LightPart::Specular => "specular",
        }
    }
}

/// A step of the illumination, in the correction's order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum ShadeStep {
    Point,
    Eyev,
    Normalv,
    /// A light's step: the light's index (from 0, as in the JSON) and the part.
    Light(u8, LightPart),
    Surface,
    ReflectedDirection,
    ReflectedColour,
    N1,
    N2,
    CosI,
    Sin2T,
    RefractedDirection,
    RefractedColour,
    Schlick,
    Colour,
}

impl ShadeStep {
    /// Its name in answers files: the JSON's path under `shading`.
    pub fn name(self) -> &'static str {
        match self {
            ShadeStep::Point => "shading.point",
            ShadeStep::Eyev => "shading.eyev",
            ShadeStep::Normalv => "shading.normalv",
            ShadeStep::Light(k, part) => light_step_name(k, part),
            ShadeStep::Surface => "shading.surface",
            ShadeStep::ReflectedDirection => "shading.reflected.direction",
            ShadeStep::ReflectedColour => "shading.reflected.colour",
            ShadeStep::N1 => "shading.refracted.n1",
            ShadeStep::N2 => "shading.refracted.n2",
            ShadeStep::CosI => "shading.refracted.cos_i",
            ShadeStep::Sin2T => "shading.refracted.sin2_t",
            ShadeStep::RefractedDirection => "shading.refracted.direction",
            ShadeStep::RefractedColour => "shading.refracted.colour",
            ShadeStep::Schlick => "shading.schlick",
            ShadeStep::Colour => "shading.colour",
        }
    }

    /// The catalogue key of its field's label on the exercise page (`field_shading_colour`,
    /// a light's part without its number: `field_shading_ambient`), and the light's number
    /// from 1 for a light's step.
    pub fn label_key(self) -> (String, Option<usize>) {
        match self {
            ShadeStep::Light(k, part) => (
                format!("field_shading_{}", part.name()),
                Some(usize::from(k) + 1),
            ),
            other => (format!("field_{}", other.name().replace('.', "_")), None),
        }
    }

    /// How many numbers it has.
    pub fn size(self) -> usize {
        match self {
            ShadeStep::Light(_, LightPart::LightDotNormal)
            | ShadeStep::N1
            | ShadeStep::N2
            | ShadeStep::CosI
            | ShadeStep::Sin2T
            | ShadeStep::Schlick => 1,
            _ => 3,
        }
    }
}

/// `shading.lights.K.PART`, made once for every light a scene may have.
fn light_step_name(k: u8, part: LightPart) -> &'static str {
    static NAMES: OnceLock<Vec<String>> = OnceLock::new();
    let names = NAMES.get_or_init(|| {
        (0..MAX_LIGHTS)
            .flat_map(|k| {
                LightPart::ALL
                    .iter()
                    .map(move |p| format!("shading.lights.{k}.{}", p.name()))
            })
            .collect()
    });
    let index = usize::from(k) * LightPart::ALL.len() + part as usize;
    names.get(index).map_or("shading.lights", String::as_str)
}

/// Every illumination step an answers file may give for a scene with `lights` lights.
pub fn shading_steps(lights: usize) -> Vec<Step> {
    let mut out = vec![ShadeStep::Point, ShadeStep::Eyev, ShadeStep::Normalv];
    for k in 0..lights.min(MAX_LIGHTS) {
        let k = u8::try_from(k).unwrap_or(u8::MAX);
        out.extend(LightPart::ALL.iter().map(|&p| ShadeStep::Light(k, p)));
    }
    out.extend([
        ShadeStep::Surface,
        ShadeStep::ReflectedDirection,
        ShadeStep::ReflectedColour,
        ShadeStep::N1,
        ShadeStep::N2,
        ShadeStep::CosI,
        ShadeStep::Sin2T,
        ShadeStep::RefractedDirection,
        ShadeStep::RefractedColour,
        ShadeStep::Schlick,
        ShadeStep::Colour,
    ]);
    out.into_iter().map(Step::Shade).collect()
}

/// A colour channel as the key's exact value: itself when exact, else its enclosure's
/// middle read back as a decimal (the specular power is never exact).
fn channel_value(c: &Channel<Exact>) -> Exact {
    if c.is_exact() {
        c.exact.clone()
    } else {
        Exact::parse(&format!("{:e}", c.value())).unwrap_or_default()
    }
}

fn f(v: &Vec3<Exact>) -> [f64; 3] {
    v.to_array().map(|x| x.to_f64())
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// The key's illumination steps, with the slips that change them; `material` is the
/// visible object's.
pub fn shading_key(
    s: &Shading<Exact>,
    material: &Material,
    tolerance: f64,
    lang: Lang,
) -> Vec<KeyStep> {
    let (diffuse_k, specular_k) = (material.diffuse.to_f64(), material.specular.to_f64());
    // A colour's channels are on the scale of 1: a channel negligible at the student's
    // precision (a specular term of 10⁻⁹ written 0) is right.
    let step = |st: ShadeStep, values: Vec<Exact>| {
        let colour = matches!(
            st,
            ShadeStep::Light(
                _,
                LightPart::Ambient | LightPart::Diffuse | LightPart::Specular
            ) | ShadeStep::Surface
                | ShadeStep::ReflectedColour
                | ShadeStep::RefractedColour
                | ShadeStep::Colour
        );
        let scale = if colour { 1.0 } else { 0.0 };
        KeyStep::of_values_on_scale(Step::Shade(st), values, tolerance, scale, lang)
    };
    let vector = |v: &Vec3<Exact>| v.to_array().to_vec();
    let channels = |c: &[Channel<Exact>; 3]| c.iter().map(channel_value).collect::<Vec<_>>();
    // A colour step: a channel with no exact form (a specular power) is shown by its
    // decimal alone, "≈ 0.380661", not by the long fraction it is read back as.
    let colour_step = |st: ShadeStep, c: &[Channel<Exact>; 3]| {
        let mut out = step(st, channels(c));
        for (value, channel) in out.values.iter_mut().zip(c) {
            if !channel.is_exact() {
                value.approximate(lang);
            }
        }
        out
    };
    let mut normalv = step(ShadeStep::Normalv, vector(&s.normalv));
    if s.inside {
        normalv.add_mistake(Mistake::NormalNotFlippedInside, &f(&s.normal), tolerance);
    }
    let mut out = vec![
        step(ShadeStep::Point, vector(&s.point)),
        step(ShadeStep::Eyev, vector(&s.eyev)),
        normalv,
    ];
    let normalv = f(&s.normalv);
    // The slip "the shadow ray meets the point's own surface at u = 0" shadows every
    // light: only the ambient terms are left.
    let mut self_shadow_loss = [0.0; 3];
    for (k, l) in s.lights.iter().enumerate() {
        let k = u8::try_from(k).unwrap_or(u8::MAX);
        let light = |p: LightPart, values: Vec<Exact>| step(ShadeStep::Light(k, p), values);
        let effective = l.effective.each_ref().map(Exact::to_f64);
        // diffuse with light·normal = x, as the correction would compute it.
        let diffuse_for = |x: f64| -> Vec<f64> {
            if l.shadowed || x <= 0.0 {
                vec![0.0; 3]
            } else {
                effective.iter().map(|e| e * diffuse_k * x).collect()
            }
        };
        let mut lightv = light(LightPart::Lightv, vector(&l.lightv));
        let mut ldn = light(LightPart::LightDotNormal, vec![l.light_dot_normal.clone()]);
        let mut diffuse = light(LightPart::Diffuse, l.diffuse.to_vec());
        let mut specular = colour_step(ShadeStep::Light(k, LightPart::Specular), &l.specular);
        // ℓ = L − P, not normalised.
        let raw = f(&l.to_light);
        lightv.add_mistake(Mistake::LightvNotNormalised, &raw, tolerance);
        ldn.add_mistake(
            Mistake::LightvNotNormalised,
            &[dot(raw, normalv)],
            tolerance,
        );
        if diffuse_k > 0.0 {
            diffuse.add_mistake(
                Mistake::LightvNotNormalised,
                &diffuse_for(dot(raw, normalv)),
                tolerance,
            );
        }
        // The normal kept although the ray is inside.
        if s.inside {
            let x = dot(f(&l.lightv), f(&s.normal));
            ldn.add_mistake(Mistake::NormalNotFlippedInside, &[x], tolerance);
            if diffuse_k > 0.0 {
                diffuse.add_mistake(Mistake::NormalNotFlippedInside, &diffuse_for(x), tolerance);
            }
        }
        // The light's own surface counted by its shadow ray.
        let lit = !l.shadowed && l.light_dot_normal.sign() != Ordering::Less;
        if lit {
            diffuse.add_mistake(Mistake::ShadowSelfHit, &[0.0; 3], tolerance);
            specular.add_mistake(Mistake::ShadowSelfHit, &[0.0; 3], tolerance);
            for (c, loss) in self_shadow_loss.iter_mut().enumerate() {
                *loss += l.diffuse[c].to_f64() + l.specular[c].value();
            }
        }
        // reflect(ℓ, n) = −reflect(−ℓ, n): r·e changes sign.
        if let Some(rde) = &l.reflect_dot_eye {
            let wrong = -rde.to_f64();
            let values: Vec<f64> = l
                .intensity
                .iter()
                .map(|i| {
                    if wrong > 0.0 {
                        i.to_f64() * specular_k * wrong.powi(s.shininess as i32)
                    } else {
                        0.0
                    }
                })
                .collect();
            specular.add_mistake(Mistake::ReflectedLightv, &values, tolerance);
        }
        out.extend([
            lightv,
            ldn,
            light(LightPart::Ambient, l.ambient.to_vec()),
            diffuse,
            specular,
        ]);
    }
    let less = |c: &[Channel<Exact>; 3]| -> Vec<f64> {
        (0..3).map(|k| c[k].value() - self_shadow_loss[k]).collect()
    };
    let mut surface = colour_step(ShadeStep::Surface, &s.surface);
    let mut colour = colour_step(ShadeStep::Colour, &s.colour);
    if self_shadow_loss.iter().any(|x| *x != 0.0) {
        surface.add_mistake(Mistake::ShadowSelfHit, &less(&s.surface), tolerance);
        colour.add_mistake(Mistake::ShadowSelfHit, &less(&s.colour), tolerance);
    }
    // The ambient terms left out: the surface's colour without them, and the colour seen
    // too when it is the surface's alone.
    let ambient: Vec<f64> = (0..3)
        .map(|c| s.lights.iter().map(|l| l.ambient[c].to_f64()).sum())
        .collect();
    if ambient.iter().any(|a| *a != 0.0) {
        let without = |c: &[Channel<Exact>; 3]| -> Vec<f64> {
            (0..3).map(|k| c[k].value() - ambient[k]).collect()
        };
        surface.add_mistake(Mistake::AmbientForgotten, &without(&s.surface), tolerance);
        if s.reflected.is_none() && s.refracted.is_none() {
            colour.add_mistake(Mistake::AmbientForgotten, &without(&s.colour), tolerance);
        }
    }
    out.push(surface);
    if let Some(r) = &s.reflected {
        out.push(step(ShadeStep::ReflectedDirection, vector(&r.direction)));
        out.push(colour_step(ShadeStep::ReflectedColour, &r.colour));
    }
    if let Some(r) = &s.refracted {
        let (n1, n2) = (s.media.n1.to_f64(), s.media.n2.to_f64());
        let mut first = step(ShadeStep::N1, vec![s.media.n1.clone()]);
        let mut second = step(ShadeStep::N2, vec![s.media.n2.clone()]);
        first.add_mistake(Mistake::IndicesInverted, &[n2], tolerance);
        second.add_mistake(Mistake::IndicesInverted, &[n1], tolerance);
        let cos_i = r.cos_i.to_f64();
        let ratio = n2 / n1;
        let sin2_t = ratio * ratio * (1.0 - cos_i * cos_i);
        let mut sin2 = step(ShadeStep::Sin2T, vec![r.sin2_t.clone()]);
        sin2.add_mistake(Mistake::IndicesInverted, &[sin2_t], tolerance);
        out.extend([
            first,
            second,
            step(ShadeStep::CosI, vec![r.cos_i.clone()]),
            sin2,
        ]);
        if let Some(ray) = &r.ray {
            let mut direction = step(ShadeStep::RefractedDirection, vector(&ray.direction));
            if sin2_t <= 1.0 {
                let cos_t = (1.0 - sin2_t).sqrt();
                let eyev = f(&s.eyev);
                let wrong: Vec<f64> = (0..3)
                    .map(|c| normalv[c] * (ratio * cos_i - cos_t) - eyev[c] * ratio)
                    .collect();
                direction.add_mistake(Mistake::IndicesInverted, &wrong, tolerance);
            }
            out.push(direction);
        }
        out.push(colour_step(ShadeStep::RefractedColour, &r.colour));
    }
    if let Some(sc) = &s.schlick {
        out.push(step(ShadeStep::Schlick, vec![sc.reflectance.clone()]));
    }
    out.push(colour);
    out
}

/// One light as the shading's errors carried forward need it: its effective colour (the
/// intensity times the surface's colour) and whether the point is in its shadow.
#[derive(Clone, Debug, serde::Serialize)]
pub struct LightCarry {
    pub effective: [f64; 3],
    pub shadowed: bool,
}

/// What the key knows of a lit scene's shading to redo a step from a student's values, in
/// f64: the material's diffuse coefficient, each light, and whether the colour seen is the
/// surface's own (no reflected or refracted ray adds to it).
#[derive(Clone, Debug, serde::Serialize)]
pub struct ShadeCarry {
    pub diffuse: f64,
    pub lights: Vec<LightCarry>,
    pub colour_is_surface: bool,
}

/// Marks each wrong illumination step that follows from the student's own earlier values,
/// as Phong computes it: a light's ℓ·n from their ℓ and n; its diffuse term from their
/// ℓ·n (black in shadow or behind the surface); the surface's colour from their terms of
/// every light (ambient + diffuse + specular); the colour seen from their surface colour
/// (or their terms) when nothing is reflected or refracted.
pub fn carry_shading(
    results: &mut [StepResult],
    answers: &[(Step, Vec<Given>)],
    carry: &ShadeCarry,
    tolerance: f64,
    sig_figs: usize,
) {
    let shade = |s: ShadeStep| Step::Shade(s);
    let light = |k: usize, part: LightPart| {
        shade(ShadeStep::Light(u8::try_from(k).unwrap_or(u8::MAX), part))
    };
    let given_of = |step: Step| given(answers, step);
    let mut consistent: Vec<(Step, Vec<Step>)> = Vec::new();
    let normalv = given_of(shade(ShadeStep::Normalv)).and_then(|g| vector(g));
    for (k, l) in carry.lights.iter().enumerate() {
        let ldn_step = light(k, LightPart::LightDotNormal);
        // ℓ·n from the student's ℓ and n, as written.
        if let (Some(n), Some(lv)) = (
            normalv,
            given_of(light(k, LightPart::Lightv)).and_then(|g| vector(g)),
        ) && wrong(results, ldn_step)
            && let Some((g, _)) = one(answers, ldn_step)
            && agrees(
                g,
                n[0] * lv[0] + n[1] * lv[1] + n[2] * lv[2],
                tolerance,
                sig_figs,
            )
        {
            consistent.push((
                ldn_step,
                vec![light(k, LightPart::Lightv), shade(ShadeStep::Normalv)],
            ));
        }
        // The diffuse term from the student's ℓ·n.
        let diffuse_step = light(k, LightPart::Diffuse);
        if let Some((_, x)) = one(answers, ldn_step)
            && wrong(results, diffuse_step)
            && let Some(given) = given_of(diffuse_step)
        {
            let lit = !l.shadowed && x > 0.0;
            let expected = l
                .effective
                .map(|e| if lit { e * carry.diffuse * x } else { 0.0 });
            if vector_agrees(given, expected, tolerance, sig_figs) {
                consistent.push((diffuse_step, vec![ldn_step]));
            }
        }
    }
    // The surface's colour from the student's terms of every light.
    let terms: Option<(Vec<Step>, [f64; 3])> = (0..carry.lights.len())
        .flat_map(|k| {
            [LightPart::Ambient, LightPart::Diffuse, LightPart::Specular].map(|p| light(k, p))
        })
        .map(|step| given_of(step).and_then(|g| vector(g)).map(|v| (step, v)))
        .try_fold((Vec::new(), [0.0; 3]), |(mut steps, sum), term| {
            let (step, v) = term?;
            steps.push(step);
            Some((steps, std::array::from_fn(|c| sum[c] + v[c])))
        });
    let surface_step = shade(ShadeStep::Surface);
    if let Some((steps, sum)) = &terms
        && wrong(results, surface_step)
        && let Some(given) = given_of(surface_step)
        && vector_agrees(given, *sum, tolerance, sig_figs)
    {
        consistent.push((surface_step, steps.clone()));
    }
    // The colour seen: the surface's alone, when nothing is reflected or refracted.
    let colour_step = shade(ShadeStep::Colour);
    if carry.colour_is_surface
        && wrong(results, colour_step)
        && let Some(given) = given_of(colour_step)
    {
        let from = match (given_of(surface_step).and_then(|g| vector(g)), &terms) {
            (Some(surface), _) => Some((surface, vec![surface_step])),
            (None, Some((steps, sum))) => Some((*sum, steps.clone())),
            (None, None) => None,
        };
        if let Some((expected, steps)) = from
            && vector_agrees(given, expected, tolerance, sig_figs)
        {
            consistent.push((colour_step, steps));
        }
    }
    mark(results, consistent);
}
