//! The geometry every step is computed in, generic over the scalar: the [`scalar::Scalar`]
//! trait (its four implementations: exact, f64, f32 and intervals), vectors and 4×4
//! matrices ([`linalg`]), the slides' elementary transformations ([`transform`]) and the
//! unit shapes of object space ([`shape`]).

pub mod linalg;
pub mod scalar;
pub mod shape;
pub mod transform;
