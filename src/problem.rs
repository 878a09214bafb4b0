//! The typed problem: one unit object moved into the world, and one ray. Every input is
//! exact, as the teacher wrote it; each precision mode converts from here.
//!
//! This module owns the problem's meaning and the built-in Situation A of the slides.
//! Reading problem files into it comes with the TOML format.

use crate::exact::Exact;
use crate::transform::{self, Elementary};

/// A problem: the object, its placement, the ray.
#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    pub title: Option<String>,
    /// Markdown text of the exercise.
    pub statement: Option<String>,
    pub shape: Shape,
    /// Applied first to last: M(object→world) = Tₙ⋯T₁.
    pub transform: Vec<Elementary>,
    pub ray: Ray,
}

/// The unit geometry in object space.
#[derive(Clone, Debug, PartialEq)]
#[expect(
    clippy::large_enum_variant,
    reason = "one per problem; boxing buys nothing"
)]
pub enum Shape {
    /// The unit sphere centred at the origin.
    Sphere,
    /// The plane through `point` with normal `normal`.
    Plane {
        point: [Exact; 3],
        normal: [Exact; 3],
    },
}

/// The world-space ray r(t) = origin + direction·t.
#[derive(Clone, Debug, PartialEq)]
pub struct Ray {
    pub origin: [Exact; 3],
    pub direction: [Exact; 3],
}

fn ints(v: [i64; 3]) -> [Exact; 3] {
    v.map(Exact::from)
}

impl Problem {
    /// The slides' worked example (section 6, "Un exemple"): a unit sphere scaled by
    /// (3, 2, 1), rotated 45° about z, translated by (−3, 1, 0); a ray from (3, 4, 0)
    /// with direction (−2, −1, 0).
    pub fn situation_a() -> Problem {
        Problem {
            title: Some("Situation A".to_owned()),
            statement: None,
            shape: Shape::Sphere,
            transform: transform::slides_order(ints([3, 2, 1]), ints([0, 0, 45]), ints([-3, 1, 0])),
            ray: Ray {
                origin: ints([3, 4, 0]),
                direction: ints([-2, -1, 0]),
            },
        }
    }
}
