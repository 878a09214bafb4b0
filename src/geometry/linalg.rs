//! 3-vectors and 4×4 matrices over any [`Scalar`], in the slides' conventions: column
//! vectors (M·v), homogeneous coordinates with w = 1 for points and w = 0 for vectors,
//! matrices stored and displayed row by row.
//!
//! Kinds are kept apart by the operation, as glam does: [`Mat4::transform_point`] applies
//! the translation, [`Mat4::transform_vector`] does not, and normals are carried by the
//! inverse transpose (see `transform`). This module knows nothing of rays or shapes.

use crate::exact::ArithError;
use crate::geometry::scalar::Scalar;

/// A point, a direction or a normal in 3D; the operation applied says which.
#[derive(Clone, Debug, PartialEq)]
pub struct Vec3<S> {
    /// The x coordinate.
    pub x: S,
    /// The y coordinate.
    pub y: S,
    /// The z coordinate.
    pub z: S,
}

impl<S: Scalar> Vec3<S> {
    /// (x, y, z).
    pub fn new(x: S, y: S, z: S) -> Vec3<S> {
        Vec3 { x, y, z }
    }

    /// (0, 0, 0).
    pub fn zero() -> Vec3<S> {
        Vec3::new(S::from_i64(0), S::from_i64(0), S::from_i64(0))
    }

    /// [x, y, z].
    pub fn to_array(&self) -> [S; 3] {
        [self.x.clone(), self.y.clone(), self.z.clone()]
    }

    /// The dot product.
    pub fn dot(&self, o: &Vec3<S>) -> S {
        self.x.clone() * &o.x + &(self.y.clone() * &o.y) + &(self.z.clone() * &o.z)
    }

    /// The cross product self × o.
    pub fn cross(&self, o: &Vec3<S>) -> Vec3<S> {
        Vec3::new(
            self.y.clone() * &o.z - &(self.z.clone() * &o.y),
            self.z.clone() * &o.x - &(self.x.clone() * &o.z),
            self.x.clone() * &o.y - &(self.y.clone() * &o.x),
        )
    }

    /// The sum.
    pub fn add(&self, o: &Vec3<S>) -> Vec3<S> {
        Vec3::new(
            self.x.clone() + &o.x,
            self.y.clone() + &o.y,
            self.z.clone() + &o.z,
        )
    }

    /// self − o.
    pub fn sub(&self, o: &Vec3<S>) -> Vec3<S> {
        Vec3::new(
            self.x.clone() - &o.x,
            self.y.clone() - &o.y,
            self.z.clone() - &o.z,
        )
    }

    /// self·k.
    pub fn scale(&self, k: &S) -> Vec3<S> {
        Vec3::new(self.x.clone() * k, self.y.clone() * k, self.z.clone() * k)
    }

    /// Whether every coordinate is zero.
    pub fn is_zero(&self) -> bool {
        self.x.is_zero() && self.y.is_zero() && self.z.is_zero()
    }

    /// |v|.
    pub fn length(&self) -> Result<S, ArithError> {
        self.dot(self).sqrt()
    }

    /// |v| in f64, from the coordinates' nearest doubles: a magnitude for a rounding bound,
    /// never an exact length.
    pub fn norm_f64(&self) -> f64 {
        let [x, y, z] = [self.x.to_f64(), self.y.to_f64(), self.z.to_f64()];
        (x * x + y * y + z * z).sqrt()
    }

    /// v/|v|, or an error for the zero vector.
    pub fn normalized(&self) -> Result<Vec3<S>, ArithError> {
        let inv = S::from_i64(1).checked_div(&self.length()?)?;
        Ok(self.scale(&inv))
    }
}

/// A 4×4 matrix, `rows[i][j]` in row i, column j.
#[derive(Clone, Debug, PartialEq)]
pub struct Mat4<S> {
    /// Row by row.
    pub rows: [[S; 4]; 4],
}

impl<S: Scalar> Mat4<S> {
    /// The 4×4 identity.
    pub fn identity() -> Mat4<S> {
        Mat4 {
            rows: std::array::from_fn(|i| std::array::from_fn(|j| S::from_i64(i64::from(i == j)))),
        }
    }

    /// self · o.
    pub fn mul(&self, o: &Mat4<S>) -> Mat4<S> {
        Mat4 {
            rows: std::array::from_fn(|i| {
                std::array::from_fn(|j| {
                    (1..4).fold(self.rows[i][0].clone() * &o.rows[0][j], |acc, k| {
                        acc + &(self.rows[i][k].clone() * &o.rows[k][j])
                    })
                })
            }),
        }
    }

    /// The transpose.
    pub fn transpose(&self) -> Mat4<S> {
        Mat4 {
            rows: std::array::from_fn(|i| std::array::from_fn(|j| self.rows[j][i].clone())),
        }
    }

    /// Row i of M·(x, y, z, w) for w = 1 (a point: the translation added, with no product
    /// by one) or w = 0 (a vector).
    fn row_times(&self, i: usize, v: &Vec3<S>, point: bool) -> S {
        let r = &self.rows[i];
        let xyz = r[0].clone() * &v.x + &(r[1].clone() * &v.y) + &(r[2].clone() * &v.z);
        if point { xyz + &r[3] } else { xyz }
    }

    /// M·(p, 1), the homogeneous row dropped: for the affine matrices of a scene, whose
    /// last row is (0, 0, 0, 1).
    pub fn transform_point(&self, p: &Vec3<S>) -> Vec3<S> {
        Vec3::new(
            self.row_times(0, p, true),
            self.row_times(1, p, true),
            self.row_times(2, p, true),
        )
    }

    /// Mᵀ·(v, 0), without building Mᵀ: the same sums in the same order.
    pub fn transpose_transform_vector(&self, v: &Vec3<S>) -> Vec3<S> {
        let column = |j: usize| {
            let r = &self.rows;
            r[0][j].clone() * &v.x + &(r[1][j].clone() * &v.y) + &(r[2][j].clone() * &v.z)
        };
        Vec3::new(column(0), column(1), column(2))
    }

    /// M·(v, 0): no translation.
    pub fn transform_vector(&self, v: &Vec3<S>) -> Vec3<S> {
        Vec3::new(
            self.row_times(0, v, false),
            self.row_times(1, v, false),
            self.row_times(2, v, false),
        )
    }

    /// Whether this is the identity matrix (exactly, for `Exact`).
    pub fn is_identity(&self) -> bool {
        (0..4).all(|i| {
            (0..4).all(|j| (self.rows[i][j].clone() - S::from_i64(i64::from(i == j))).is_zero())
        })
    }

    /// M⁻¹ by Gauss–Jordan elimination with partial pivoting, or `None` when M is
    /// singular (exactly, for `Exact`). The solver builds inverses from the closed forms of
    /// the elementary matrices; this general inverse is their independent check.
    pub fn try_inverse(&self) -> Option<Mat4<S>> {
        let mut a = self.rows.clone();
        let mut inv = Mat4::<S>::identity().rows;
        for col in 0..4 {
            let pivot = (col..4).max_by(|&i, &j| {
                let (x, y) = (a[i][col].to_f64().abs(), a[j][col].to_f64().abs());
                x.total_cmp(&y)
            })?;
            if a[pivot][col].is_zero() {
                return None;
            }
            a.swap(col, pivot);
            inv.swap(col, pivot);
            let p = a[col][col].clone();
            for j in 0..4 {
                a[col][j] = a[col][j].checked_div(&p).ok()?;
                inv[col][j] = inv[col][j].checked_div(&p).ok()?;
            }
            for i in (0..4).filter(|&i| i != col) {
                let f = a[i][col].clone();
                if f.is_zero() {
                    continue;
                }
                for j in 0..4 {
                    a[i][j] = a[i][j].clone() - &(f.clone() * &a[col][j]);
                    inv[i][j] = inv[i][j].clone() - &(f.clone() * &inv[col][j]);
                }
            }
        }
        Some(Mat4 { rows: inv })
    }
}

/// The corner of the smallest coordinates of `a` and `b`, decided exactly.
pub fn min_corner<S: Scalar>(a: &Vec3<S>, b: &Vec3<S>) -> Vec3<S> {
    let pick = |x: &S, y: &S| {
        if (y.clone() - x).sign() == std::cmp::Ordering::Less {
            y.clone()
        } else {
            x.clone()
        }
    };
    Vec3::new(pick(&a.x, &b.x), pick(&a.y, &b.y), pick(&a.z, &b.z))
}

/// The corner of the largest coordinates of `a` and `b`, decided exactly.
pub fn max_corner<S: Scalar>(a: &Vec3<S>, b: &Vec3<S>) -> Vec3<S> {
    let pick = |x: &S, y: &S| {
        if (y.clone() - x).sign() == std::cmp::Ordering::Greater {
            y.clone()
        } else {
            x.clone()
        }
    };
    Vec3::new(pick(&a.x, &b.x), pick(&a.y, &b.y), pick(&a.z, &b.z))
}
