//! What the ray sees at its visible point: The Ray Tracer Challenge's Phong model (chapter
//! 6) with its shadows (chapter 8), worked for each light. At the hit: the point, eyev (the
//! way back to the eye, normalised) and normalv (the world normal, turned toward the eye
//! when the ray starts inside). For each light: the shadow ray from the point to the light,
//! met by every object (the light is hidden when some object is met with 0 < s < 1 along
//! it, decided exactly: the point's own surface, at s = 0, does not count, and needs no
//! offset); then the ambient, diffuse and specular terms. The sum over the lights is the
//! surface colour.
//!
//! Every quantity is exact (rationals and square roots) except the specular power
//! (reflect·eye)^shininess, which is given as a rigorous enclosure of the exact base's
//! power (outward-rounded interval arithmetic), so the colour's channels are exact when no
//! specular highlight reaches them and rigorously rounded decimals otherwise.

use std::cmp::Ordering;

use crate::geometry::linalg::Vec3;
use crate::geometry::scalar::Scalar;
use crate::interval::Interval;
use crate::problem::{Light, Material, Object};
use crate::solve::{Formulas, SolveError, solve_object, vec3};

/// A colour channel: its exact part (ambient and diffuse), and the specular part as an
/// enclosure [lo, hi] (both 0 when no highlight reaches it).
#[derive(Clone, Debug, PartialEq)]
pub struct Channel<S> {
    pub exact: S,
    pub specular: (f64, f64),
}

impl<S: Scalar> Channel<S> {
    fn exact(x: S) -> Channel<S> {
        Channel {
            exact: x,
            specular: (0.0, 0.0),
        }
    }

    /// Whether the channel is exact: no specular part.
    pub fn is_exact(&self) -> bool {
        self.specular == (0.0, 0.0)
    }

    /// An enclosure of the channel's value.
    pub fn bounds(&self) -> (f64, f64) {
        let e = Interval::<f64>::from_exact_scalar(&self.exact);
        (down(e.lo + self.specular.0), up(e.hi + self.specular.1))
    }

    /// The channel's value, the middle of its enclosure.
    pub fn value(&self) -> f64 {
        if self.is_exact() {
            return self.exact.to_f64();
        }
        let (lo, hi) = self.bounds();
        0.5 * (lo + hi)
    }

    /// The channel times k ≥ 0.
    fn scale(&self, k: &S) -> Channel<S> {
        let factor = Interval::<f64>::from_exact_scalar(k);
        let specular = factor
            * Interval {
                lo: self.specular.0,
                hi: self.specular.1,
            };
        Channel {
            exact: self.exact.clone() * k,
            specular: if self.is_exact() {
                (0.0, 0.0)
            } else {
                (specular.lo.max(0.0), specular.hi)
            },
        }
    }

    fn add(&self, o: &Channel<S>) -> Channel<S> {
        Channel {
            exact: self.exact.clone() + &o.exact,
            specular: (
                down(self.specular.0 + o.specular.0),
                up(self.specular.1 + o.specular.1),
            ),
        }
    }
}

fn up(x: f64) -> f64 {
    if x == 0.0 { 0.0 } else { x.next_up() }
}

fn down(x: f64) -> f64 {
    if x == 0.0 { 0.0 } else { x.next_down() }
}

/// One object met by a secondary ray's line (a shadow ray, a reflected ray): its values
/// of the ray's parameter, ascending, and the one that counts if any — for a shadow ray
/// the first in (0, 1), where the object stands between the point and the light; for a
/// reflected ray the first > 0.
#[derive(Clone, Debug, PartialEq)]
pub struct LineHits<S> {
    pub object: usize,
    pub values: Vec<S>,
    pub kept: Option<usize>,
}

/// One light's part of the colour.
#[derive(Clone, Debug, PartialEq)]
pub struct LightShading<S> {
    pub position: Vec3<S>,
    pub intensity: [S; 3],
    /// light − point: the shadow ray's direction, so that s = 1 is the light.
    pub to_light: Vec3<S>,
    /// The objects the shadow ray's line meets (those with a root).
    pub shadow: Vec<LineHits<S>>,
    /// Some object stands between the point and the light.
    pub shadowed: bool,
    /// colour × intensity, per channel.
    pub effective: [S; 3],
    pub ambient: [S; 3],
    /// normalise(light − point).
    pub lightv: Vec3<S>,
    pub light_dot_normal: S,
    /// Zero when the light is behind the surface or hidden.
    pub diffuse: [S; 3],
    /// reflect(−lightv, normalv) and its dot product with eyev, when the light reaches
    /// the surface.
    pub reflectv: Option<Vec3<S>>,
    pub reflect_dot_eye: Option<S>,
    /// (reflect·eye)^shininess, as an enclosure, when reflect·eye > 0.
    pub power: Option<(f64, f64)>,
    pub specular: [Channel<S>; 3],
    /// ambient + diffuse + specular.
    pub total: [Channel<S>; 3],
}

/// The colour seen at the visible point.
#[derive(Clone, Debug, PartialEq)]
pub struct Shading<S> {
    pub point: Vec3<S>,
    /// −direction, normalised.
    pub eyev: Vec3<S>,
    /// The world normal, normalised, as the solver found it.
    pub normal: Vec3<S>,
    /// normalv · eyev < 0: the ray is inside the object, and normalv is −normal.
    pub inside: bool,
    pub normalv: Vec3<S>,
    pub shininess: u32,
    pub lights: Vec<LightShading<S>>,
    /// The sum over the lights: the surface's own colour.
    pub surface: [Channel<S>; 3],
    /// What the surface reflects, when its material is reflective.
    pub reflected: Option<Box<Reflection<S>>>,
    /// surface + reflected.
    pub colour: [Channel<S>; 3],
}

/// The reflected ray of a reflective surface (The Ray Tracer Challenge, chapter 11).
#[derive(Clone, Debug, PartialEq)]
pub struct Reflection<S> {
    /// The material's reflectivity.
    pub reflective: S,
    /// Whether the ray is followed: depth was left (the `[trace]` depth).
    pub followed: bool,
    /// reflectv = d − 2(d·n)·n, d the ray's unit direction.
    pub direction: Vec3<S>,
    /// Every object the reflected ray's line meets, with its values of t.
    pub hits: Vec<LineHits<S>>,
    /// The first object met at t > 0 and its t.
    pub seen: Option<(usize, S)>,
    /// The colour there, worked the same way with one bounce less.
    pub shading: Option<Shading<S>>,
    /// reflective × that colour (black when nothing is met or the ray is not followed).
    pub colour: [Channel<S>; 3],
}

fn channels<S: Scalar>(v: &[S; 3], f: impl Fn(&S) -> S) -> [S; 3] {
    std::array::from_fn(|k| f(&v[k]))
}

/// x^n enclosed, by squaring in outward-rounded f64 intervals, for 0 < x ≤ 1 (the cosine
/// of an angle).
fn power_enclosure<S: Scalar>(x: &S, n: u32) -> (f64, f64) {
    let base = Interval::<f64>::from_exact_scalar(x);
    let mut result = Interval { lo: 1.0, hi: 1.0 };
    let mut square = base;
    let mut k = n;
    while k > 0 {
        if k & 1 == 1 {
            result = result * square;
        }
        square = square * square;
        k >>= 1;
    }
    (result.lo.max(0.0), result.hi)
}

/// The shading at `point` with world normal `normal`, seen along `direction`, lit by
/// `lights`, the objects casting shadows.
#[allow(
    clippy::too_many_arguments,
    reason = "the hit's parts, named as the book names them"
)]
pub fn shade<S: Scalar>(
    point: &Vec3<S>,
    normal: &Vec3<S>,
    direction: &Vec3<S>,
    material: &Material,
    lights: &[Light],
    objects: &[Object],
    depth: u32,
    formulas: Formulas,
) -> Result<Shading<S>, SolveError> {
    if !S::EXACT {
        return Err(SolveError::ExactOnly(S::NAME));
    }
    let eyev = Vec3::<S>::zero().sub(&direction.normalized()?);
    let inside = normal.dot(&eyev).sign() == Ordering::Less;
    let normalv = if inside {
        Vec3::<S>::zero().sub(normal)
    } else {
        normal.clone()
    };
    let colour: [S; 3] = vec3(&material.colour).to_array();
    let (ambient_k, diffuse_k, specular_k) = (
        S::from_exact(&material.ambient),
        S::from_exact(&material.diffuse),
        S::from_exact(&material.specular),
    );
    let mut out = Vec::with_capacity(lights.len());
    for light in lights {
        let position: Vec3<S> = vec3(&light.position);
        let intensity: [S; 3] = vec3(&light.intensity).to_array();
        let to_light = position.sub(point);
        let mut shadow = Vec::new();
        for (k, object) in objects.iter().enumerate() {
            let s = solve_object(object, point.clone(), to_light.clone(), formulas)?;
            if s.hits.is_empty() {
                continue;
            }
            let values: Vec<S> = s.hits.into_iter().map(|h| h.t).collect();
            let one = S::from_i64(1);
            let kept = values.iter().position(|s| {
                s.sign() == Ordering::Greater && (s.clone() - &one).sign() == Ordering::Less
            });
            shadow.push(LineHits {
                object: k,
                values,
                kept,
            });
        }
        let shadowed = shadow.iter().any(|h| h.kept.is_some());
        let effective: [S; 3] = std::array::from_fn(|k| colour[k].clone() * &intensity[k]);
        let ambient = channels(&effective, |e| e.clone() * &ambient_k);
        let lightv = to_light.normalized()?;
        let light_dot_normal = lightv.dot(&normalv);
        let zero = || S::from_i64(0);
        let lit = !shadowed && light_dot_normal.sign() == Ordering::Greater;
        let (diffuse, reflectv, reflect_dot_eye, power, specular) = if lit {
            let diffuse = channels(&effective, |e| e.clone() * &diffuse_k * &light_dot_normal);
            // reflect(−lightv, normalv) = −lightv + 2(lightv·normalv)·normalv.
            let two_ldn = light_dot_normal.clone() + &light_dot_normal;
            let reflectv = normalv.scale(&two_ldn).sub(&lightv);
            let rde = reflectv.dot(&eyev);
            let (power, specular) = if rde.sign() == Ordering::Greater {
                let p = power_enclosure(&rde, material.shininess);
                let specular = std::array::from_fn(|k| {
                    let factor =
                        Interval::<f64>::from_exact_scalar(&(intensity[k].clone() * &specular_k));
                    let product = factor * Interval { lo: p.0, hi: p.1 };
                    let (lo, hi) = (product.lo, product.hi);
                    Channel {
                        exact: zero(),
                        specular: (lo.max(0.0), hi),
                    }
                });
                (Some(p), specular)
            } else {
                (None, std::array::from_fn(|_| Channel::exact(zero())))
            };
            (diffuse, Some(reflectv), Some(rde), power, specular)
        } else {
            (
                std::array::from_fn(|_| zero()),
                None,
                None,
                None,
                std::array::from_fn(|_| Channel::exact(zero())),
            )
        };
        let total: [Channel<S>; 3] = std::array::from_fn(|k| {
            Channel::exact(ambient[k].clone() + &diffuse[k]).add(&specular[k])
        });
        out.push(LightShading {
            position,
            intensity,
            to_light,
            shadow,
            shadowed,
            effective,
            ambient,
            lightv,
            light_dot_normal,
            diffuse,
            reflectv,
            reflect_dot_eye,
            power,
            specular,
            total,
        });
    }
    let surface: [Channel<S>; 3] = std::array::from_fn(|k| {
        out.iter().fold(Channel::exact(S::from_i64(0)), |sum, l| {
            sum.add(&l.total[k])
        })
    });
    let reflective = S::from_exact(&material.reflective);
    let reflected = if reflective.is_zero() {
        None
    } else {
        // reflectv = d − 2(d·n)·n with d = −eyev, the ray's unit direction.
        let d = Vec3::<S>::zero().sub(&eyev);
        let dn = d.dot(&normalv);
        let reflectv = d.sub(&normalv.scale(&(dn.clone() + &dn)));
        Some(Box::new(reflect(
            point, reflectv, reflective, lights, objects, depth, formulas,
        )?))
    };
    let colour = std::array::from_fn(|k| match &reflected {
        Some(r) => surface[k].add(&r.colour[k]),
        None => surface[k].clone(),
    });
    Ok(Shading {
        point: point.clone(),
        eyev,
        normal: normal.clone(),
        inside,
        normalv,
        shininess: material.shininess,
        lights: out,
        surface,
        reflected,
        colour,
    })
}

/// The reflected ray from `point` along `direction`: the first object it meets at t > 0
/// (exactly: the point's own surface, at t = 0, does not count), shaded with one bounce
/// less.
#[allow(
    clippy::too_many_arguments,
    reason = "the reflection's parts, as the book names them"
)]
fn reflect<S: Scalar>(
    point: &Vec3<S>,
    direction: Vec3<S>,
    reflective: S,
    lights: &[Light],
    objects: &[Object],
    depth: u32,
    formulas: Formulas,
) -> Result<Reflection<S>, SolveError> {
    let black = || std::array::from_fn(|_| Channel::exact(S::from_i64(0)));
    if depth == 0 {
        return Ok(Reflection {
            reflective,
            followed: false,
            direction,
            hits: Vec::new(),
            seen: None,
            shading: None,
            colour: black(),
        });
    }
    let mut hits = Vec::new();
    let mut seen: Option<(usize, S, Vec3<S>, Vec3<S>)> = None;
    for (k, object) in objects.iter().enumerate() {
        let s = solve_object(object, point.clone(), direction.clone(), formulas)?;
        if s.hits.is_empty() {
            continue;
        }
        if let Some(i) = s.first_hit {
            let h = &s.hits[i];
            let nearer = seen
                .as_ref()
                .is_none_or(|(_, t, _, _)| (h.t.clone() - t).sign() == Ordering::Less);
            if nearer {
                seen = Some((
                    k,
                    h.t.clone(),
                    h.point_world.clone(),
                    h.normal_world.clone(),
                ));
            }
        }
        hits.push(LineHits {
            object: k,
            values: s.hits.iter().map(|h| h.t.clone()).collect(),
            kept: s.first_hit,
        });
    }
    let (shading, colour, seen) = match seen {
        Some((k, t, p, n)) => {
            let there = shade(
                &p,
                &n,
                &direction,
                &objects[k].material,
                lights,
                objects,
                depth - 1,
                formulas,
            )?;
            let colour = std::array::from_fn(|c| there.colour[c].scale(&reflective));
            (Some(there), colour, Some((k, t)))
        }
        None => (None, black(), None),
    };
    Ok(Reflection {
        reflective,
        followed: true,
        direction,
        hits,
        seen,
        shading,
        colour,
    })
}
