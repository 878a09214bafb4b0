//! The elementary transformations of the slides and their closed-form inverses, and their
//! composition into M(object→world) and M(world→object).
//!
//! Conventions: rotations are right-handed, in degrees, with the slides' matrices
//! Rx, Ry, Rz; the slides' order is M(object→world) = Tr·Rz·Ry·Rx·Sc, so a sequence
//! T₁, …, Tₙ applied first to last composes as M = Tₙ⋯T₁ and
//! M(world→object) = T₁⁻¹⋯Tₙ⁻¹. Shear [xy, xz, yx, yz, zx, zy] is the matrix
//! [[1, xy, xz, 0], [yx, 1, yz, 0], [zx, zy, 1, 0], [0, 0, 0, 1]].

use crate::exact::{Exact, NoExactForm};
use crate::geometry::linalg::{Mat4, Vec3};
use crate::geometry::scalar::Scalar;

/// One elementary transformation, with exact parameters as the problem gives them.
#[derive(Clone, Debug, PartialEq)]
pub enum Elementary {
    /// A translation by (x, y, z).
    Translate([Exact; 3]),
    /// A scaling by (x, y, z).
    Scale([Exact; 3]),
    /// A rotation about x, in degrees.
    RotateX(Exact),
    /// A rotation about y, in degrees.
    RotateY(Exact),
    /// A rotation about z, in degrees.
    RotateZ(Exact),
    /// The book's shearing (xy, xz, yx, yz, zx, zy).
    Shear([Exact; 6]),
}

/// A matrix and its inverse.
#[derive(Clone, Debug, PartialEq)]
pub struct MatrixPair<S> {
    /// The matrix.
    pub forward: Mat4<S>,
    /// Its inverse, in closed form.
    pub inverse: Mat4<S>,
}

fn from_rows<S: Scalar>(rows: [[S; 4]; 4]) -> Mat4<S> {
    Mat4 { rows }
}

fn translation<S: Scalar>(t: [S; 3]) -> Mat4<S> {
    let mut m = Mat4::identity();
    let [x, y, z] = t;
    m.rows[0][3] = x;
    m.rows[1][3] = y;
    m.rows[2][3] = z;
    m
}

fn scaling<S: Scalar>(s: [S; 3]) -> Mat4<S> {
    let mut m = Mat4::identity();
    let [x, y, z] = s;
    m.rows[0][0] = x;
    m.rows[1][1] = y;
    m.rows[2][2] = z;
    m
}

/// The rotation by (cos θ, sin θ) about `axis` (0 = x, 1 = y, 2 = z), right-handed.
fn rotation<S: Scalar>(axis: usize, c: S, s: S) -> Mat4<S> {
    let mut m = Mat4::identity();
    // The plane the rotation turns, in the right-handed order (y→z, z→x, x→y).
    let (i, j) = [(1, 2), (2, 0), (0, 1)][axis];
    m.rows[i][i] = c.clone();
    m.rows[j][j] = c;
    m.rows[i][j] = -s.clone();
    m.rows[j][i] = s;
    m
}

impl Elementary {
    /// Whether the factor changes nothing (a scale by 1, a rotation by 0°, …), exactly:
    /// the documents and the quiz leave such a factor out.
    pub fn is_identity(&self) -> bool {
        matches!(self.matrices::<Exact>(), Ok(Some(pair)) if pair.forward.is_identity())
    }

    /// The matrix and its inverse by the slides' closed forms: Tr(−t), Sc(1/s), R(−θ);
    /// a shear is inverted by elimination, as it has no such short form.
    pub fn matrices<S: Scalar>(&self) -> Result<Option<MatrixPair<S>>, NoExactForm> {
        let conv = |v: &[Exact; 3]| -> [S; 3] { std::array::from_fn(|k| S::from_exact(&v[k])) };
        Ok(Some(match self {
            Elementary::Translate(t) => {
                let t = conv(t);
                let neg = std::array::from_fn(|k| -t[k].clone());
                MatrixPair {
                    forward: translation(t),
                    inverse: translation(neg),
                }
            }
            Elementary::Scale(s) => {
                let s = conv(s);
                let mut inv = Vec::with_capacity(3);
                for v in &s {
                    match S::from_i64(1).checked_div(v) {
                        Ok(r) => inv.push(r),
                        Err(_) => return Ok(None),
                    }
                }
                let inv: [S; 3] = std::array::from_fn(|k| inv[k].clone());
                MatrixPair {
                    forward: scaling(s),
                    inverse: scaling(inv),
                }
            }
            Elementary::RotateX(a) | Elementary::RotateY(a) | Elementary::RotateZ(a) => {
                let axis = match self {
                    Elementary::RotateX(_) => 0,
                    Elementary::RotateY(_) => 1,
                    _ => 2,
                };
                let (c, s) = S::cos_sin_deg(a)?;
                MatrixPair {
                    forward: rotation(axis, c.clone(), s.clone()),
                    inverse: rotation(axis, c, -s),
                }
            }
            Elementary::Shear(h) => {
                let h: [S; 6] = std::array::from_fn(|k| S::from_exact(&h[k]));
                let [xy, xz, yx, yz, zx, zy] = h;
                let (one, zero) = (S::from_i64(1), S::from_i64(0));
                let forward = from_rows([
                    [one.clone(), xy, xz, zero.clone()],
                    [yx, one.clone(), yz, zero.clone()],
                    [zx, zy, one.clone(), zero.clone()],
                    [zero.clone(), zero.clone(), zero, one],
                ]);
                match forward.try_inverse() {
                    Some(inverse) => MatrixPair { forward, inverse },
                    None => return Ok(None),
                }
            }
        }))
    }
}

/// M(object→world) and M(world→object) of a sequence applied first to last, or `None`
/// when a step is singular (a zero scale, a degenerate shear).
pub fn compose<S: Scalar>(steps: &[Elementary]) -> Result<Option<MatrixPair<S>>, NoExactForm> {
    let mut pairs = Vec::with_capacity(steps.len());
    for step in steps {
        let Some(pair) = step.matrices::<S>()? else {
            return Ok(None);
        };
        pairs.push(pair);
    }
    Ok(Some(compose_pairs(pairs.iter())))
}

/// The product of elementary matrix pairs, applied in order: Tₙ⋯T₁ and T₁⁻¹⋯Tₙ⁻¹.
pub fn compose_pairs<'a, S: Scalar + 'a>(
    pairs: impl Iterator<Item = &'a MatrixPair<S>>,
) -> MatrixPair<S> {
    let mut total = MatrixPair {
        forward: Mat4::identity(),
        inverse: Mat4::identity(),
    };
    for pair in pairs {
        // An identity factor (θ = 0, a unit scale) is named in the correction, not multiplied.
        if pair.forward.is_identity() {
            continue;
        }
        total = MatrixPair {
            forward: pair.forward.mul(&total.forward),
            inverse: total.inverse.mul(&pair.inverse),
        };
    }
    total
}

/// The slides' sequence: Sc, then Rx, Ry, Rz, then Tr (M = Tr·Rz·Ry·Rx·Sc).
pub fn slides_order(
    scale: [Exact; 3],
    rotate: [Exact; 3],
    translate: [Exact; 3],
) -> Vec<Elementary> {
    let [rx, ry, rz] = rotate;
    vec![
        Elementary::Scale(scale),
        Elementary::RotateX(rx),
        Elementary::RotateY(ry),
        Elementary::RotateZ(rz),
        Elementary::Translate(translate),
    ]
}

/// The world normal by the inverse transpose: (M(world→object))ᵀ·n, not normalised.
pub fn normal_to_world<S: Scalar>(world_to_object: &Mat4<S>, normal_object: &Vec3<S>) -> Vec3<S> {
    world_to_object.transpose_transform_vector(normal_object)
}
