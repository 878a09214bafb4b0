//! What the ray sees at its visible point: The Ray Tracer Challenge's Phong model (chapter
//! 6) with its shadows (chapter 8), worked for each light. At the hit: the point, eyev (the
//! way back to the eye, normalised) and normalv (the world normal, turned toward the eye
//! when the ray starts inside). For each light: the shadow ray from the point to the light,
//! met by every object (the light is hidden when some object is met with 0 < s < 1 along
//! it, decided exactly: the point's own surface, at s = 0, does not count, and needs no
//! offset); then the ambient, diffuse and specular terms. The sum over the lights is the
//! surface colour. A reflective surface adds what its reflected ray sees (chapter 11), a
//! transparent one what its refracted ray sees, the media's indices found by the book's
//! containers rule, Snell's law as the book writes it, total internal reflection, and
//! Schlick's reflectance weighing the two when a surface both reflects and refracts.
//!
//! This is the one trace of raysteps: the correction's scene, its secondary rays and the
//! camera's image all shade through [`shade`] and [`follow`] over a prepared
//! [`World`], each ray met by every object ([`crate::solve::meet`]: the t's, the kept hit
//! alone carried back to the world with its normal); the correction records
//! every step ([`crate::solve::world::Full`]), a picture nothing but the colour
//! ([`crate::solve::world::Silent`]).
//!
//! Every quantity is exact (rationals and square roots) except the specular power
//! (reflect·eye)^shininess, which is given as a rigorous enclosure of the exact base's
//! power (outward-rounded interval arithmetic), so the colour's channels are exact when no
//! specular highlight reaches them and rigorously rounded decimals otherwise. Schlick's
//! (1 − cos)⁵ is a whole power of an exact number, and stays exact.

use std::cmp::Ordering;

use crate::geometry::linalg::Vec3;
use crate::geometry::scalar::Scalar;
use crate::geometry::shape::{Face, Ray};
use crate::geometry::transform::normal_to_world;
use crate::interval::{Interval, WideInterval};
use crate::problem::Object;
use crate::solve::groups::culling;
use crate::solve::world::{Offset, Record, Silent, Surface, World, relative_error};
use crate::solve::{Formulas, SolveError, meet, solve_object};

/// A colour channel: its exact part (ambient and diffuse), and the specular part as an
/// enclosure of any magnitude (exactly zero when no highlight reaches it): a highlight's
/// power may lie far below f64's range, and is carried there, never as a subnormal.
#[derive(Clone, Debug, PartialEq)]
pub struct Channel<S> {
    /// The ambient and diffuse part, exact in exact mode.
    pub exact: S,
    /// The specular part, an enclosure of any magnitude.
    pub specular: WideInterval,
}

impl<S: Scalar> Channel<S> {
    fn exact(x: S) -> Channel<S> {
        Channel {
            exact: x,
            specular: WideInterval::ZERO,
        }
    }

    /// Whether the channel is exact: no specular part.
    pub fn is_exact(&self) -> bool {
        self.specular.is_zero()
    }

    /// An enclosure of the channel's value, of any magnitude. The exact part is never
    /// negative (colours, intensities and coefficients are not).
    pub fn wide_bounds(&self) -> WideInterval {
        enclosure(&self.exact) + self.specular
    }

    /// An enclosure of the channel's value in f64 (see [`WideInterval::to_f64_bounds`]).
    pub fn bounds(&self) -> (f64, f64) {
        self.wide_bounds().to_f64_bounds()
    }

    /// The channel's value: the exact part's, or the middle of its enclosure; 0 for a
    /// value below f64's normal range (never a subnormal).
    pub fn value(&self) -> f64 {
        if self.is_exact() {
            return self.exact.to_f64();
        }
        let w = self.wide_bounds();
        if w.below_f64() {
            return 0.0;
        }
        let (lo, hi) = w.to_f64_bounds();
        0.5 * (lo + hi)
    }

    /// The channel times k ≥ 0.
    fn scale(&self, k: &S) -> Channel<S> {
        let factor = enclosure(k);
        Channel {
            exact: self.exact.clone() * k,
            specular: factor * self.specular,
        }
    }

    fn add(&self, o: &Channel<S>) -> Channel<S> {
        Channel {
            exact: self.exact.clone() + &o.exact,
            specular: self.specular + o.specular,
        }
    }
}

/// One object met by a secondary ray's line (a shadow ray, a reflected ray): its values
/// of the ray's parameter, ascending, and the one that counts if any — for a shadow ray
/// the first in (0, 1), where the object stands between the point and the light; for a
/// reflected ray the first > 0.
#[derive(Clone, Debug, PartialEq)]
pub struct LineHits<S> {
    /// The object's index in the scene.
    pub object: usize,
    /// Its values of the line's parameter, ascending.
    pub values: Vec<S>,
    /// The index in `values` of the one that counts, if any.
    pub kept: Option<usize>,
}

/// One light's part of the colour.
#[derive(Clone, Debug, PartialEq)]
pub struct LightShading<S> {
    /// The light's position.
    pub position: Vec3<S>,
    /// Its intensity, RGB.
    pub intensity: [S; 3],
    /// Where the shadow ray starts: the point itself in exact mode, moved off the surface
    /// by its rounding-error bound in a float mode.
    pub origin: Vec3<S>,
    /// light − origin: the shadow ray's direction, so that u = 1 is the light.
    pub to_light: Vec3<S>,
    /// The objects the shadow ray's line meets (those with a root).
    pub shadow: Vec<LineHits<S>>,
    /// The groups whose box the shadow ray's line misses (the topmost of them, in order):
    /// their objects are not tested.
    pub culled: Vec<usize>,
    /// Some object stands between the point and the light.
    pub shadowed: bool,
    /// colour × intensity, per channel.
    pub effective: [S; 3],
    /// effective × ambient, per channel.
    pub ambient: [S; 3],
    /// normalise(light − point).
    pub lightv: Vec3<S>,
    /// ℓ·n: the cosine of the light's angle to the normal.
    pub light_dot_normal: S,
    /// Zero when the light is behind the surface (ℓ·n < 0), grazes it (ℓ·n = 0) or is
    /// hidden.
    pub diffuse: [S; 3],
    /// reflect(−lightv, normalv) and its dot product with eyev, when the light reaches
    /// the surface.
    pub reflectv: Option<Vec3<S>>,
    /// reflectv · eyev, when the light reaches the surface.
    pub reflect_dot_eye: Option<S>,
    /// (reflect·eye)^shininess, as an enclosure of any magnitude, when reflect·eye > 0.
    pub power: Option<WideInterval>,
    /// specular × intensity × the power, per channel.
    pub specular: [Channel<S>; 3],
    /// ambient + diffuse + specular.
    pub total: [Channel<S>; 3],
}

/// The colour seen at the visible point.
#[derive(Clone, Debug, PartialEq)]
pub struct Shading<S> {
    /// The visible point, in the world.
    pub point: Vec3<S>,
    /// How far a float mode's secondary rays start off the surface, along the normal (0
    /// in exact mode).
    pub offset: f64,
    /// −direction, normalised.
    pub eyev: Vec3<S>,
    /// The world normal, normalised, as the solver found it.
    pub normal: Vec3<S>,
    /// normalv · eyev < 0: the ray meets the surface from behind, and normalv is −normal.
    pub inside: bool,
    /// The object shaded (its index in the scene).
    pub object: usize,
    /// The surface bounds a solid ([`crate::geometry::shape::Shape::encloses`]): met from
    /// behind, the ray is inside the object; else (a plane, a triangle, an open tube) it
    /// meets the surface's back face from outside.
    pub solid: bool,
    /// The normal used for shading: turned toward the eye when the ray meets the surface from behind.
    pub normalv: Vec3<S>,
    /// The material's specular exponent.
    pub shininess: u32,
    /// Each light's part, in the scene's order.
    pub lights: Vec<LightShading<S>>,
    /// The sum over the lights: the surface's own colour.
    pub surface: [Channel<S>; 3],
    /// The media on either side of the surface, by the containers rule.
    pub media: Media<S>,
    /// What the surface reflects, when its material is reflective.
    pub reflected: Option<Box<FollowedRay<S>>>,
    /// What the surface lets through, when its material is transparent.
    pub refracted: Option<Box<Refraction<S>>>,
    /// Schlick's reflectance R, when the material both reflects and refracts.
    pub schlick: Option<Schlick<S>>,
    /// surface + reflected + refracted, or surface + R·reflected + (1 − R)·refracted.
    pub colour: [Channel<S>; 3],
}

/// The media a ray passes between at a surface (The Ray Tracer Challenge's containers
/// rule): walking the ray's line by ascending t, each object's surface is entered the
/// first time and left the next; n1 is the index of the innermost object containing the
/// ray before the hit, n2 after it, 1 outside every object.
#[derive(Clone, Debug, PartialEq)]
pub struct Media<S> {
    /// The index of the medium the ray leaves.
    pub n1: S,
    /// The index of the medium it enters.
    pub n2: S,
    /// The object whose medium is left (n1); none: the empty space.
    pub left: Option<usize>,
    /// The object whose medium is entered (n2); none: the empty space.
    pub entered: Option<usize>,
}

impl<S: Scalar> Media<S> {
    /// The media at the `at`-th crossing of a line whose crossings are the objects
    /// `line`, by ascending t, in `world`.
    pub fn at(line: &[usize], at: usize, world: &World<'_, S>) -> Media<S> {
        let mut containers: Vec<usize> = Vec::new();
        let mut left = None;
        for (i, &k) in line.iter().enumerate().take(at + 1) {
            if i == at {
                left = containers.last().copied();
            }
            match containers.iter().position(|&c| c == k) {
                Some(j) => {
                    containers.remove(j);
                }
                None => containers.push(k),
            }
        }
        let entered = containers.last().copied();
        Media {
            n1: world.index(left),
            n2: world.index(entered),
            left,
            entered,
        }
    }
}

/// The refracted ray of a transparent surface (The Ray Tracer Challenge, chapter 11).
#[derive(Clone, Debug, PartialEq)]
pub struct Refraction<S> {
    /// The material's transparency.
    pub transparency: S,
    /// n1 / n2.
    pub n_ratio: S,
    /// cos θi = eyev · normalv.
    pub cos_i: S,
    /// sin²θt = (n1/n2)² (1 − cos²θi).
    pub sin2_t: S,
    /// sin²θt > 1: no refracted ray.
    pub total_internal_reflection: bool,
    /// cos θt = √(1 − sin²θt), when there is a refracted ray.
    pub cos_t: Option<S>,
    /// The refracted ray, when there is one: direction normalv·(n1/n2·cos θi − cos θt)
    /// − eyev·n1/n2, followed as a reflected ray is.
    pub ray: Option<FollowedRay<S>>,
    /// transparency × the colour the refracted ray sees (black under total internal
    /// reflection).
    pub colour: [Channel<S>; 3],
}

impl<S: Scalar> Refraction<S> {
    /// θi, in degrees.
    pub fn incidence_deg(&self) -> f64 {
        self.cos_i.to_f64().clamp(-1.0, 1.0).acos().to_degrees()
    }

    /// θt, in degrees, when there is a refracted ray.
    pub fn refraction_deg(&self) -> Option<f64> {
        self.cos_t
            .as_ref()
            .map(|c| c.to_f64().clamp(-1.0, 1.0).acos().to_degrees())
    }
}

/// Schlick's approximation of the Fresnel reflectance.
#[derive(Clone, Debug, PartialEq)]
pub struct Schlick<S> {
    /// r0 = ((n1 − n2)/(n1 + n2))².
    pub r0: S,
    /// The cosine it uses: cos θt when n1 > n2, else cos θi; none under total internal
    /// reflection (R = 1).
    pub cos: Option<S>,
    /// R = r0 + (1 − r0)(1 − cos)⁵.
    pub reflectance: S,
}

/// A ray followed from a surface — its reflected or its refracted ray — through the
/// scene, and the colour it brings back.
#[derive(Clone, Debug, PartialEq)]
pub struct FollowedRay<S> {
    /// The material's reflectivity or transparency: what the colour it sees is scaled by.
    pub weight: S,
    /// Whether the ray is followed: depth was left (the `[trace]` depth).
    pub followed: bool,
    /// A reflected ray's is reflectv = d − 2(d·n)·n, d the ray's unit direction; a
    /// refracted ray's is Snell's.
    pub direction: Vec3<S>,
    /// Every object the reflected ray's line meets, with its values of t.
    pub hits: Vec<LineHits<S>>,
    /// The first object met at t > 0 and its t.
    pub seen: Option<(usize, S)>,
    /// The colour there, worked the same way with one bounce less.
    pub shading: Option<Shading<S>>,
    /// weight × that colour (black when nothing is met or the ray is not followed).
    pub colour: [Channel<S>; 3],
}

fn channels<S: Scalar>(v: &[S; 3], f: impl Fn(&S) -> S) -> [S; 3] {
    std::array::from_fn(|k| f(&v[k]))
}

impl<S> Shading<S> {
    /// Whether a reflected ray and whether a refracted ray is followed anywhere in this
    /// shading's tree of rays (from this point, and from every point they see): what the
    /// figure draws and its caption names.
    pub fn followed_kinds(&self) -> (bool, bool) {
        let mut kinds = (false, false);
        let mut visit = |ray: &FollowedRay<S>, refracted: bool| {
            if ray.followed {
                if refracted {
                    kinds.1 = true;
                } else {
                    kinds.0 = true;
                }
                if let Some(next) = &ray.shading {
                    let (reflected, refracted) = next.followed_kinds();
                    kinds.0 |= reflected;
                    kinds.1 |= refracted;
                }
            }
        };
        if let Some(ray) = self.reflected.as_deref() {
            visit(ray, false);
        }
        if let Some(ray) = self.refracted.as_ref().and_then(|r| r.ray.as_ref()) {
            visit(ray, true);
        }
        kinds
    }
}

/// An enclosure of xⁿ for x > 0, of any magnitude: the base enclosed from its exact
/// value (or its float), raised by squaring with every product rounded outward.
fn power_enclosure<S: Scalar>(x: &S, n: u32) -> WideInterval {
    enclosure(x).pow(n)
}

/// An enclosure of x ≥ 0 of any magnitude: exactly zero for a zero, else its exact value's
/// (or its float's) enclosure.
fn enclosure<S: Scalar>(x: &S) -> WideInterval {
    if x.is_zero() {
        WideInterval::ZERO
    } else {
        WideInterval::from_interval(Interval::<f64>::from_exact_scalar(x))
    }
}

/// The shading at `point` with world normal `normal`, seen along `direction`, of a
/// surface of `surface` between the media `media`, lit by the world's lights, its objects
/// casting shadows; the reflected and refracted rays followed while `depth` is left.
/// `error` bounds the point's rounding error per coordinate (zero in exact mode), by which
/// a float mode's secondary rays leave the surface. `R` says what is recorded besides the
/// colour: every step for the correction, nothing for a picture.
#[allow(
    clippy::too_many_arguments,
    reason = "the hit's parts, named as the book names them"
)]
pub fn shade<S: Scalar, R: Record>(
    point: &Vec3<S>,
    (normal, face): (&Vec3<S>, Face),
    direction: &Vec3<S>,
    object: usize,
    media: &Media<S>,
    error: [f64; 3],
    world: &World<'_, S>,
    depth: u32,
) -> Result<Shading<S>, SolveError> {
    let object_index = object;
    let surface_of: &Surface<S> = &world.objects[object].surface;
    let eyev = Vec3::<S>::zero().sub(&direction.normalized()?);
    let inside = normal.dot(&eyev).sign() == Ordering::Less;
    let normalv = if inside {
        Vec3::<S>::zero().sub(normal)
    } else {
        normal.clone()
    };
    // The normal secondary rays leave along in a float mode: the surface's own where it
    // differs from the shading normal (a smooth triangle's plane), else normalv.
    let leave_along = if S::EXACT {
        None
    } else {
        let prepared = &world.objects[object].prepared;
        prepared.shape.geometric_normal(Some(face)).and_then(|n| {
            normal_to_world(&prepared.world_to_object, &n)
                .normalized()
                .ok()
        })
    };
    let leave_along = leave_along.as_ref().unwrap_or(&normalv);
    let colour = &surface_of.colour;
    let (ambient_k, diffuse_k, specular_k) = (
        &surface_of.ambient,
        &surface_of.diffuse,
        &surface_of.specular,
    );
    let mut out = Vec::with_capacity(if R::KEEPS { world.lights.len() } else { 0 });
    let mut surface: [Channel<S>; 3] = std::array::from_fn(|_| Channel::exact(S::from_i64(0)));
    for light in &world.lights {
        let position = light.position.clone();
        let intensity = light.intensity.clone();
        let origin = offset_origin(point, leave_along, error, &position.sub(point));
        let to_light = position.sub(&origin);
        let mut shadow = Vec::new();
        let mut shadowed = false;
        let one = S::from_i64(1);
        // A group's box the shadow line misses culls its objects, as for the main ray.
        let culled = if world.groups.is_empty() {
            Vec::new()
        } else {
            culling(
                &world.groups,
                &Ray {
                    origin: origin.clone(),
                    direction: to_light.clone(),
                },
            )?
        };
        let is_culled = |k: usize| culled.iter().any(|&g| world.groups[g].leaves.contains(&k));
        for (k, object) in world.objects.iter().enumerate() {
            if is_culled(k) {
                continue;
            }
            // The t's alone: where the shadow ray meets an object, not what is built there.
            // A shadow ray lying in a plane (a light at the floor's height) meets it nowhere:
            // seen edge-on, a plane is not hit, and the shading goes on.
            if world.departures.self_shadow && k == object_index {
                // A student's shadow ray that meets the surface it leaves.
                shadowed = true;
                if !R::KEEPS {
                    break;
                }
            }
            let s = meet::<S, Silent>(&object.prepared, &origin, &to_light, world.formulas)?;
            if s.hits.is_empty() {
                continue;
            }
            let kept = s.hits.iter().position(|h| {
                h.t.sign() == Ordering::Greater && (h.t.clone() - &one).sign() == Ordering::Less
            });
            shadowed |= kept.is_some();
            if R::KEEPS {
                shadow.push(LineHits {
                    object: k,
                    values: s.hits.into_iter().map(|h| h.t).collect(),
                    kept,
                });
            } else if shadowed {
                // Nothing recorded: one object between the point and the light is enough.
                break;
            }
        }
        let effective: [S; 3] = std::array::from_fn(|k| colour[k].clone() * &intensity[k]);
        let ambient = if world.departures.no_ambient {
            channels(&effective, |_| S::from_i64(0))
        } else {
            channels(&effective, |e| e.clone() * ambient_k)
        };
        let lightv = if world.departures.light_not_normalised {
            position.sub(point)
        } else {
            position.sub(point).normalized()?
        };
        let light_dot_normal = lightv.dot(&normalv);
        let zero = || S::from_i64(0);
        // The book's rule: only ℓ·n < 0 puts the light behind the surface. At ℓ·n = 0 the
        // light grazes it: the diffuse term is 0 and the specular term is computed.
        let lit = !shadowed && light_dot_normal.sign() != Ordering::Less;
        let (diffuse, reflectv, reflect_dot_eye, power, specular) = if lit {
            let diffuse = channels(&effective, |e| e.clone() * diffuse_k * &light_dot_normal);
            // reflect(−lightv, normalv) = −lightv + 2(lightv·normalv)·normalv.
            let two_ldn = light_dot_normal.clone() + &light_dot_normal;
            let reflectv = normalv.scale(&two_ldn).sub(&lightv);
            let rde = reflectv.dot(&eyev);
            let (power, specular) = if rde.sign() == Ordering::Greater {
                let p = power_enclosure(&rde, surface_of.shininess);
                // I·k_s·power; a zero factor (k_s = 0, a black light) gives an exact 0.
                let specular = std::array::from_fn(|k| Channel {
                    exact: zero(),
                    specular: enclosure(&(intensity[k].clone() * specular_k)) * p,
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
        surface = std::array::from_fn(|k| surface[k].add(&total[k]));
        if !R::KEEPS {
            continue;
        }
        out.push(LightShading {
            position,
            intensity,
            origin,
            to_light,
            shadow,
            culled,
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
    let zero = || S::from_i64(0);
    let one = || S::from_i64(1);
    let reflective = surface_of.reflective.clone();
    let reflected = if reflective.is_zero() {
        None
    } else {
        // reflectv = d − 2(d·n)·n with d = −eyev, the ray's unit direction.
        let d = Vec3::<S>::zero().sub(&eyev);
        let dn = d.dot(&normalv);
        let reflectv = d.sub(&normalv.scale(&(dn.clone() + &dn)));
        let origin = offset_origin(point, leave_along, error, &reflectv);
        Some(Box::new(follow::<S, R>(
            &origin, reflectv, reflective, world, depth,
        )?))
    };
    let transparency = surface_of.transparency.clone();
    let refracted = if transparency.is_zero() {
        None
    } else {
        let n_ratio = media.n1.checked_div(&media.n2)?;
        let cos_i = eyev.dot(&normalv);
        let sin2_t = n_ratio.clone() * &n_ratio * &(one() - &(cos_i.clone() * &cos_i));
        let total = (sin2_t.clone() - &one()).sign() == Ordering::Greater;
        let (cos_t, ray) = if total {
            (None, None)
        } else {
            let cos_t = (one() - &sin2_t).sqrt()?;
            // direction = normalv·(n_ratio·cos_i − cos_t) − eyev·n_ratio.
            let direction = normalv
                .scale(&(n_ratio.clone() * &cos_i - &cos_t))
                .sub(&eyev.scale(&n_ratio));
            let origin = offset_origin(point, leave_along, error, &direction);
            let ray = follow::<S, R>(&origin, direction, transparency.clone(), world, depth)?;
            (Some(cos_t), Some(ray))
        };
        let colour = match &ray {
            Some(r) => r.colour.clone(),
            None => std::array::from_fn(|_| Channel::exact(zero())),
        };
        Some(Box::new(Refraction {
            transparency,
            n_ratio,
            cos_i,
            sin2_t,
            total_internal_reflection: total,
            cos_t,
            ray,
            colour,
        }))
    };
    let schlick = match (&reflected, &refracted) {
        (Some(_), Some(_)) if world.departures.no_schlick => None,
        (Some(_), Some(r)) => Some(schlick(media, r)?),
        _ => None,
    };
    let colour = std::array::from_fn(|k| {
        let mut c = surface[k].clone();
        match &schlick {
            Some(sc) => {
                let rest = one() - &sc.reflectance;
                if let Some(r) = &reflected {
                    c = c.add(&r.colour[k].scale(&sc.reflectance));
                }
                if let Some(r) = &refracted {
                    c = c.add(&r.colour[k].scale(&rest));
                }
            }
            None => {
                if let Some(r) = &reflected {
                    c = c.add(&r.colour[k]);
                }
                if let Some(r) = &refracted {
                    c = c.add(&r.colour[k]);
                }
            }
        }
        c
    });
    Ok(Shading {
        point: point.clone(),
        offset: offset_distance(leave_along, error),
        eyev,
        normal: normal.clone(),
        inside,
        object,
        solid: world.objects[object].prepared.shape.encloses(),
        normalv,
        shininess: surface_of.shininess,
        lights: out,
        surface,
        media: media.clone(),
        reflected,
        refracted,
        schlick,
        colour,
    })
}

/// Schlick's reflectance at a surface between the media `media`: R = 1 under total
/// internal reflection, else r0 + (1 − r0)(1 − cos)⁵ with cos = cos θt when n1 > n2 and
/// cos θi otherwise.
fn schlick<S: Scalar>(media: &Media<S>, r: &Refraction<S>) -> Result<Schlick<S>, SolveError> {
    let one = S::from_i64(1);
    let ratio = (media.n1.clone() - &media.n2).checked_div(&(media.n1.clone() + &media.n2))?;
    let r0 = ratio.clone() * &ratio;
    let cos = if r.total_internal_reflection {
        None
    } else if (media.n1.clone() - &media.n2).sign() == Ordering::Greater {
        r.cos_t.clone()
    } else {
        Some(r.cos_i.clone())
    };
    let reflectance = match &cos {
        None => one.clone(),
        Some(c) => {
            let x = one.clone() - c;
            let x2 = x.clone() * &x;
            r0.clone() + &((one - &r0) * &(x2.clone() * &x2 * &x))
        }
    };
    Ok(Schlick {
        r0,
        cos,
        reflectance,
    })
}

/// A bound on the rounding error of the point where the ray from `origin` along
/// `direction` meets `object` at `t`, per coordinate: the width of the point's interval
/// twin, which holds both the float point and the exact one (0 in exact mode). When the
/// twin cannot be worked (an interval square root straddling 0 at a near-tangent hit),
/// 2¹⁰ units of roundoff of the point's size.
pub fn point_error<S: Scalar>(
    object: &Object,
    origin: &Vec3<S>,
    direction: &Vec3<S>,
    t: &S,
    formulas: Formulas,
) -> [f64; 3] {
    if S::EXACT {
        return [0.0; 3];
    }
    let twin = |v: &Vec3<S>| {
        let [x, y, z] = v.to_array();
        Vec3::new(x.twin(), y.twin(), z.twin())
    };
    let t = t.to_f64();
    let found = solve_object::<S::Twin>(object, twin(origin), twin(direction), formulas)
        .ok()
        .and_then(|s| {
            s.hits.into_iter().min_by(|a, b| {
                (a.t.to_f64() - t)
                    .abs()
                    .total_cmp(&(b.t.to_f64() - t).abs())
            })
        });
    match found {
        Some(hit) => hit.point_world.to_array().map(|c| c.width()),
        None => {
            let p = origin.add(&direction.scale(&S::from_f64(t)));
            p.to_array()
                .map(|c| 1024.0 * S::ROUNDOFF * (c.to_f64().abs() + 1.0))
        }
    }
}

/// How far a float mode's secondary rays start off the surface: d = Σ|nᵢ|·errorᵢ (0 in
/// exact mode, whose error is 0).
fn offset_distance<S: Scalar>(normal: &Vec3<S>, error: [f64; 3]) -> f64 {
    normal
        .to_array()
        .iter()
        .zip(error)
        .map(|(n, e)| n.to_f64().abs() * e)
        .sum()
}

/// A secondary ray's origin, as pbrt-v4's OffsetRayOrigin has it: the point moved along
/// the normal by d = Σ|nᵢ|·errorᵢ, to the side the ray leaves toward, so that the surface
/// it leaves cannot be met again. pbrt rounds each coordinate away from the point;
/// the generic arithmetic rounds to nearest, so each step grows by two units of roundoff
/// of the coordinate, which the rounding of the sum cannot take back. The point itself in
/// exact mode.
fn offset_origin<S: Scalar>(
    point: &Vec3<S>,
    normal: &Vec3<S>,
    error: [f64; 3],
    toward: &Vec3<S>,
) -> Vec3<S> {
    if S::EXACT {
        return point.clone();
    }
    let n = normal.to_array().map(|c| c.to_f64());
    let d = offset_distance(normal, error);
    let side = if toward.dot(normal).sign() == Ordering::Less {
        -1.0
    } else {
        1.0
    };
    let p = point.to_array();
    let moved: [S; 3] = std::array::from_fn(|i| {
        let step = side * d * n[i];
        if step == 0.0 {
            return p[i].clone();
        }
        let margin = 4.0 * S::ROUNDOFF * (p[i].to_f64().abs() + step.abs());
        let step = step + step.signum() * margin;
        p[i].clone() + &S::from_f64(step)
    });
    let [x, y, z] = moved;
    Vec3::new(x, y, z)
}

/// A ray from `origin` along `direction` — a reflected or a refracted ray: the first
/// object it meets at t > 0 (exactly: the point's own surface, at t = 0, does not count),
/// shaded with one bounce less, the media there found by the containers rule along the
/// ray's whole line.
pub fn follow<S: Scalar, R: Record>(
    origin: &Vec3<S>,
    direction: Vec3<S>,
    weight: S,
    world: &World<'_, S>,
    depth: u32,
) -> Result<FollowedRay<S>, SolveError> {
    let black = || std::array::from_fn(|_| Channel::exact(S::from_i64(0)));
    if depth == 0 {
        return Ok(FollowedRay {
            weight,
            followed: false,
            direction,
            hits: Vec::new(),
            seen: None,
            shading: None,
            colour: black(),
        });
    }
    let mut hits = Vec::new();
    // Every crossing of the line, (object, t, the solver's hit), for the containers rule.
    let mut line: Vec<(usize, S, usize)> = Vec::new();
    let mut solutions = Vec::new();
    for object in &world.objects {
        // Every object's t's, for the containers rule; the kept hit is carried back below.
        let s = meet::<S, Silent>(&object.prepared, origin, &direction, world.formulas)?;
        let k = solutions.len();
        if !s.hits.is_empty() {
            line.extend(s.hits.iter().enumerate().map(|(i, h)| (k, h.t.clone(), i)));
            if R::KEEPS {
                hits.push(LineHits {
                    object: k,
                    values: s.hits.iter().map(|h| h.t.clone()).collect(),
                    kept: s.first_hit,
                });
            }
        }
        solutions.push(s);
    }
    // A stable sort: equal t keep the scene's order, as the primary ray's do.
    line.sort_by(|a, b| (a.1.clone() - &b.1).sign());
    let at = line.iter().position(|c| c.1.sign() == Ordering::Greater);
    let (shading, colour, seen) = match at {
        Some(at) => {
            let (k, ref t, i) = line[at];
            let crossings: Vec<usize> = line.iter().map(|c| c.0).collect();
            let media = Media::at(&crossings, at, world);
            let mut hit = solutions[k].surface(
                &world.objects[k].prepared,
                i,
                origin,
                &direction,
                world.formulas,
            )?;
            if world.departures.normal_m_n {
                // A student's normal: M(object→world)·n, normalised.
                hit.normal_world = world.objects[k]
                    .prepared
                    .object_to_world
                    .transform_vector(&hit.normal_object)
                    .normalized()?;
            }
            let error = match world.offset {
                Offset::ErrorBound => {
                    point_error(&world.source[k], origin, &direction, t, world.formulas)
                }
                Offset::Relative(fraction) => relative_error(fraction, &hit.point_world, origin, t),
            };
            let there = shade::<S, R>(
                &hit.point_world,
                (&hit.normal_world, solutions[k].hits[i].face),
                &direction,
                k,
                &media,
                error,
                world,
                depth - 1,
            )?;
            let colour = std::array::from_fn(|c| there.colour[c].scale(&weight));
            (R::KEEPS.then_some(there), colour, Some((k, t.clone())))
        }
        None => (None, black(), None),
    };
    Ok(FollowedRay {
        weight,
        followed: true,
        direction,
        hits,
        seen,
        shading,
        colour,
    })
}
