//! The axis-aligned cube [−1, 1]³ of object space, intersected by the slab method (Kay and
//! Kajiya, 1986; The Ray Tracer Challenge, ch. 12): for each axis a the ray crosses the
//! slab −1 ≤ a ≤ 1 between t = (−1 − o_a)/v_a and t = (1 − o_a)/v_a, ordered; it is inside
//! the cube from the largest entry t_min to the smallest exit t_max, a hit when
//! t_min ≤ t_max (one hit, an edge or a corner, when they are equal). An axis the ray is
//! parallel to (v_a = 0) is a slab it never leaves when −1 ≤ o_a ≤ 1, else a miss. The
//! normal is the hit face's: the axis of the point's largest |coordinate|, with its sign
//! (x before y before z at an edge or a corner).
//!
//! Problem file: `shape = "cube"`, no other key.

use std::cmp::Ordering;

use serde_json::json;

use crate::exact::ArithError;
use crate::geometry::linalg::Vec3;
use crate::geometry::scalar::Scalar;
use crate::geometry::shape::ShowNumbers;
use crate::geometry::shape::params::{ParamError, ShapeParams};
use crate::geometry::shape::{
    Bounds, Face, Formulas, Hits, NormalPart, Ray, Record, Shape, ShapeError, ShapeHit, ShapeSpec,
    Work,
};

/// The cube [−1, 1]³.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Cube;

/// One axis of the slab method.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis<S> {
    /// o_a and v_a, the ray's coordinates along the axis.
    pub origin: S,
    /// v_a.
    pub direction: S,
    /// (t_enter, t_exit), ordered; `None` when the ray is parallel to the axis's faces.
    pub slab: Option<(S, S)>,
    /// For a parallel axis, 1 − |o_a|: the origin is within the slab when it is ≥ 0.
    pub margin: Option<S>,
}

/// The three slabs and where the ray is inside all of them.
#[derive(Clone, Debug, PartialEq)]
pub struct Slabs<S> {
    /// The x, y and z slabs.
    pub axes: [Axis<S>; 3],
    /// The largest entry and the smallest exit over the axes the ray crosses.
    pub t_min: S,
    /// The smallest exit.
    pub t_max: S,
    /// t_max − t_min: the ray meets the cube when it is ≥ 0 and no parallel axis's margin
    /// is negative.
    pub gap: S,
}

const AXES: [&str; 3] = ["x", "y", "z"];

impl<S: Scalar> Work<S> for Slabs<S> {
    const NAMES: &'static [&'static str] = &["t_min", "t_max"];

    fn values(&self) -> Vec<&S> {
        vec![&self.t_min, &self.t_max]
    }

    fn deciding(&self) -> Vec<&S> {
        let mut out = vec![&self.gap];
        out.extend(self.axes.iter().filter_map(|a| a.margin.as_ref()));
        out
    }

    fn is_finite(&self, _: Formulas) -> bool {
        self.t_min.is_finite() && self.t_max.is_finite()
    }

    /// Each axis's (t_enter, t_exit), or none for an axis the ray is parallel to.
    fn groups(&self) -> Vec<(&'static str, Option<Vec<&S>>)> {
        self.axes
            .iter()
            .zip(AXES)
            .map(|(a, name)| (name, a.slab.as_ref().map(|(lo, hi)| vec![lo, hi])))
            .collect()
    }
}

impl<S: Scalar> Slabs<S> {
    /// Whether the ray meets the cube.
    pub fn meets(&self) -> bool {
        self.gap.sign() != Ordering::Less
            && self
                .axes
                .iter()
                .all(|a| a.margin.as_ref().is_none_or(|m| m.sign() != Ordering::Less))
    }
}

fn abs<S: Scalar>(x: &S) -> S {
    if x.sign() == Ordering::Less {
        -x.clone()
    } else {
        x.clone()
    }
}

/// The index of the largest |coordinate|, x before y before z on a tie.
fn face_axis<S: Scalar>(point: &Vec3<S>) -> usize {
    let [x, y, z] = point.to_array().map(|c| abs(&c));
    let at_least = |a: &S, b: &S| (a.clone() - b).sign() != Ordering::Less;
    if at_least(&x, &y) && at_least(&x, &z) {
        0
    } else if at_least(&y, &z) {
        1
    } else {
        2
    }
}

/// The cube's faces by their [`Face`] number: 2·axis, plus one on the negative side.
const FACE_NAMES: [&str; 6] = ["+x", "-x", "+y", "-y", "+z", "-z"];

/// The face a point of the cube lies on, by [`face_axis`] and its sign.
fn face_of<S: Scalar>(point: &Vec3<S>) -> Face {
    let axis = face_axis(point);
    let negative = point.to_array()[axis].sign() == Ordering::Less;
    Face(2 * axis as u32 + u32::from(negative))
}

impl<S: Scalar> Shape<S> for Cube {
    type Work = Slabs<S>;
    type In<T: Scalar> = Cube;
    const NAME: &'static str = "cube";
    const WORK_KEY: &'static str = "slabs";

    /// The slabs, each t a division by v_a (the stable form divides once: 1/v_a, then
    /// two products, as pbrt's bounding boxes do).
    fn intersect<R: Record>(
        &self,
        ray: &Ray<S>,
        formulas: Formulas,
        hits: &mut Hits<ShapeHit<S>>,
    ) -> Result<Option<Slabs<S>>, ShapeError> {
        let one = S::from_i64(1);
        let origin = ray.origin.to_array();
        let direction = ray.direction.to_array();
        let mut axes = arrayvec::ArrayVec::<Axis<S>, 3>::new();
        for (o, d) in origin.into_iter().zip(direction) {
            if d.is_zero() {
                axes.push(Axis {
                    margin: Some(one.clone() - &abs(&o)),
                    origin: o,
                    direction: d,
                    slab: None,
                });
                continue;
            }
            let (near, far) = (-one.clone() - &o, one.clone() - &o);
            let (t1, t2) = match formulas {
                Formulas::Textbook => (near.checked_div(&d)?, far.checked_div(&d)?),
                Formulas::Stable => {
                    let inverse = one.checked_div(&d)?;
                    (near * &inverse, far * &inverse)
                }
            };
            let slab = if (t1.clone() - &t2).sign() == Ordering::Greater {
                (t2, t1)
            } else {
                (t1, t2)
            };
            axes.push(Axis {
                origin: o,
                direction: d,
                slab: Some(slab),
                margin: None,
            });
        }
        let mut crossed = axes.iter().filter_map(|a| a.slab.as_ref());
        let Some(first) = crossed.next() else {
            return Err(ShapeError::Degenerate("the ray's direction is zero"));
        };
        let (mut t_min, mut t_max) = (first.0.clone(), first.1.clone());
        for (enter, exit) in crossed {
            if (enter.clone() - &t_min).sign() == Ordering::Greater {
                t_min = enter.clone();
            }
            if (exit.clone() - &t_max).sign() == Ordering::Less {
                t_max = exit.clone();
            }
        }
        let gap = t_max.clone() - &t_min;
        let work = Slabs {
            axes: axes
                .into_inner()
                .unwrap_or_else(|_| unreachable!("three axes")),
            t_min,
            t_max,
            gap,
        };
        if work.meets() {
            let hit = |t: &S| ShapeHit::on(t.clone(), face_of(&ray.at(t)));
            hits.push(hit(&work.t_min));
            if !work.gap.is_zero() {
                hits.push(hit(&work.t_max));
            }
        }
        Ok(R::keep(|| work))
    }

    /// The hit face's outward normal: ±1 along the axis of the largest |coordinate|.
    fn normal_at(
        &self,
        point: &Vec3<S>,
        _: Option<Face>,
        _: Formulas,
    ) -> Result<Vec3<S>, ArithError> {
        let axis = face_axis(point);
        let c = &point.to_array()[axis];
        let sign = S::from_i64(if c.sign() == Ordering::Less { -1 } else { 1 });
        let mut n = [S::from_i64(0), S::from_i64(0), S::from_i64(0)];
        n[axis] = sign;
        let [x, y, z] = n;
        Ok(Vec3::new(x, y, z))
    }

    fn flat(&self, _: Option<Face>) -> bool {
        true
    }

    fn face_name(&self, face: Face) -> Option<&'static str> {
        FACE_NAMES.get(face.0 as usize).copied()
    }

    /// Three parts, one an axis: the faces ±x, ±y, ±z, each pair's normal along its axis.
    fn normal_parts(&self) -> Vec<NormalPart<S>> {
        (0..3u32)
            .map(|axis| {
                let mut n = [S::from_i64(0), S::from_i64(0), S::from_i64(0)];
                n[axis as usize] = S::from_i64(1);
                let [x, y, z] = n;
                NormalPart::flat(vec![Face(2 * axis), Face(2 * axis + 1)], Vec3::new(x, y, z))
            })
            .collect()
    }

    fn encloses(&self) -> bool {
        true
    }

    fn extent(&self) -> Option<[Vec3<S>; 2]> {
        super::unit_box()
    }

    fn bounds(&self) -> Bounds {
        Bounds::Bounded {
            min: [-1.0; 3],
            max: [1.0; 3],
            radius: 3f32.sqrt(),
        }
    }

    fn map_scalars<T: Scalar>(&self, _: &dyn Fn(&S) -> T) -> Cube {
        Cube
    }

    fn view(&self, work: &Slabs<S>, policy: &impl ShowNumbers) -> serde_json::Value {
        let axes: Vec<serde_json::Value> = work
            .axes
            .iter()
            .zip(AXES)
            .map(|(a, name)| {
                json!({
                    "name": name,
                    "origin": policy.number(&a.origin),
                    "direction": policy.number(&a.direction),
                    "parallel": a.slab.is_none(),
                    "inside": a.margin.as_ref().is_some_and(|m| m.sign() != Ordering::Less),
                    "enter": a.slab.as_ref().map(|(lo, _)| policy.number(lo)),
                    "exit": a.slab.as_ref().map(|(_, hi)| policy.number(hi)),
                    // Which of the two t is the entry: the face at −1 when v_a > 0.
                    "enter_face": if a.direction.sign() == Ordering::Less { "1" } else { "-1" },
                })
            })
            .collect();
        let parallel_outside = work.axes.iter().any(|a| {
            a.margin
                .as_ref()
                .is_some_and(|m| m.sign() == Ordering::Less)
        });
        let crossed: Vec<&str> = work
            .axes
            .iter()
            .zip(AXES)
            .filter(|(a, _)| a.slab.is_some())
            .map(|(_, name)| name)
            .collect();
        // The face planes the ray lies in: an axis it is parallel to, its origin on ±1.
        let along: Vec<String> = work
            .axes
            .iter()
            .zip(AXES)
            .filter(|(a, _)| a.margin.as_ref().is_some_and(Scalar::is_zero))
            .map(|(a, name)| {
                let side = if a.origin.sign() == Ordering::Less {
                    "-1"
                } else {
                    "1"
                };
                format!("{name} = {side}")
            })
            .collect();
        // The face the kept hit is given (see `face_of`): where the ray runs along a face,
        // the segment's start lies on an edge, or its end when the origin is on the face
        // (t_min ≤ 0), and the tie is broken there.
        let at = |t: &S| {
            let c = |k: usize| work.axes[k].origin.clone() + work.axes[k].direction.clone() * t;
            FACE_NAMES[face_of(&Vec3::new(c(0), c(1), c(2))).0 as usize]
        };
        let starts_on_face = work.t_min.sign() != Ordering::Greater;
        json!({
            "axes": axes,
            "crossed": crossed,
            "t_min": policy.number(&work.t_min),
            "t_max": policy.number(&work.t_max),
            "along": along,
            "kept_face": at(if starts_on_face { &work.t_max } else { &work.t_min }),
            "case": if parallel_outside {
                "outside"
            } else {
                match work.gap.sign() {
                    Ordering::Greater if along.is_empty() => "through",
                    Ordering::Greater if starts_on_face => "along_from_face",
                    Ordering::Greater => "along",
                    Ordering::Equal => "touch",
                    Ordering::Less => "miss",
                }
            },
        })
    }
}

impl ShapeSpec for Cube {
    const KEYS: &'static [&'static str] = &[];
    const TEMPLATES: &'static [(&'static str, &'static str)] = &[
        ("md", include_str!("../../../templates/shape/cube.md.tera")),
        (
            "tex",
            include_str!("../../../templates/shape/cube.tex.tera"),
        ),
    ];

    fn read(_: &mut dyn ShapeParams) -> Result<Cube, ParamError> {
        Ok(Cube)
    }

    fn parameters(&self) -> Vec<(&'static str, String)> {
        Vec::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::Exact;

    fn ray(o: [i64; 3], d: [i64; 3]) -> Ray<Exact> {
        let v = |a: [i64; 3]| Vec3::new(Exact::from(a[0]), Exact::from(a[1]), Exact::from(a[2]));
        Ray {
            origin: v(o),
            direction: v(d),
        }
    }

    /// The Ray Tracer Challenge's "A ray intersects a cube" (+x face): t = 4 and 6.
    #[test]
    fn the_books_first_scenario() {
        let mut hits = Hits::new();
        Cube.intersect::<crate::geometry::shape::Silent>(
            &ray([5, 0, 0], [-1, 0, 0]),
            Formulas::Textbook,
            &mut hits,
        )
        .unwrap();
        let ts: Vec<Exact> = hits.into_iter().map(|h| h.t).collect();
        assert_eq!(ts, [Exact::from(4), Exact::from(6)]);
    }
}
