//! The unit geometries of object space and their ray intersections, found in object space
//! where they are simple (the slides' "calcul de l'intersection : implémenté").
//!
//! This module finds where a ray meets a shape and the shape's own normal there; carrying
//! rays and normals between spaces belongs to `solve`.

pub mod plane;
pub mod sphere;

pub use plane::{Plane, PlaneIntersection};
pub use sphere::{Quadratic, Sphere};
