//! The camera's ray through one pixel, with The Ray Tracer Challenge's pinhole camera
//! (chapter 7): the view transform from `from`, `to` and `up`, the image plane at z = −1 in
//! camera space, the pixel's centre carried back to the world, and the ray from the eye
//! through it. The image's left is normalised, as pbrt-v4's LookAt does: the book's
//! view_transform leaves it of length sin(forward, up), so that when `up` is not
//! perpendicular to the line of sight its orientation is not a rotation (the image plane
//! grows by 1/|left| across and along); the book's matrices are kept beside (`book`), for
//! the document to show and for the student's mistake `book_left` to be reproduced. Generic over the scalar like the rest of the solver, exact where the half
//! field of view has an exact tangent (every multiple of 1.5° and of its halves).
//!
//! It owns the camera's steps only; the ray it finds is worked against each object by the
//! object solver (`solve_object`, the one-object correction).

use crate::exact::{Exact, Rational};
use crate::geometry::linalg::{Mat4, Vec3};
use crate::geometry::scalar::Scalar;
use crate::problem::Camera;
use crate::solve::{SolveError, vec3};

/// Every quantity of the camera's ray, in the order the correction shows them.
#[derive(Clone, Debug, PartialEq)]
pub struct CameraRay<S> {
    /// to − from, before normalisation.
    pub forward_raw: Vec3<S>,
    /// normalise(to − from): where the camera looks.
    pub forward: Vec3<S>,
    /// normalise(up).
    pub up: Vec3<S>,
    /// forward × normalise(up), the book's left, of length sin(forward, up).
    pub left_raw: Vec3<S>,
    /// normalise(forward × normalise(up)): the image's left, a unit vector.
    pub left: Vec3<S>,
    /// left × forward: the image's vertical, a unit vector.
    pub true_up: Vec3<S>,
    /// The rows left, true_up, −forward: the world's axes turned onto the camera's, a
    /// rotation.
    pub orientation: Mat4<S>,
    /// The translation by −from, which brings the eye to the origin.
    pub translation: Mat4<S>,
    /// orientation · translation: M(world→camera).
    pub view: Mat4<S>,
    /// M(camera→world) = Tr(from) · orientationᵀ (its rows are orthonormal).
    pub view_inverse: Mat4<S>,
    /// |forward × normalise(up)|², which is 1 exactly when `up` is perpendicular to the
    /// line of sight.
    pub left_length2: S,
    /// The book's view, whose left is not normalised, when it differs (|left_raw| ≠ 1).
    pub book: Option<BookView<S>>,
    /// view · view⁻¹ is the identity.
    pub inverse_checks: bool,
    /// tan(fov/2): half the image plane's width (or height) at distance 1.
    pub half_view: S,
    /// width / height.
    pub aspect: S,
    /// Half the image plane's width at distance 1.
    pub half_width: S,
    /// Half its height.
    pub half_height: S,
    /// The side of one pixel on the image plane: 2·half_width / width.
    pub pixel_size: S,
    /// The pixel's centre on the image plane, in camera space: (half_width − (px + ½)·size,
    /// half_height − (py + ½)·size, −1).
    pub pixel_camera: Vec3<S>,
    /// The same point in the world: view⁻¹ · pixel_camera.
    pub pixel_world: Vec3<S>,
    /// The eye in the world: view⁻¹ · (0, 0, 0), which is `from`.
    pub origin: Vec3<S>,
    /// pixel_world − origin, before normalisation.
    pub direction_raw: Vec3<S>,
    /// normalise(pixel_world − origin): the ray's direction, a unit vector.
    pub direction: Vec3<S>,
}

/// The book's view_transform, whose left (forward × normalise(up)) is not normalised.
#[derive(Clone, Debug, PartialEq)]
pub struct BookView<S> {
    /// left × forward, of the same length as the book's left.
    pub true_up: Vec3<S>,
    /// The rows left_raw, true_up, −forward: orthogonal, not orthonormal.
    pub orientation: Mat4<S>,
    /// orientation · translation.
    pub view: Mat4<S>,
    /// Its inverse, Tr(from) · orientationᵀ with the first two columns divided by |left|².
    pub view_inverse: Mat4<S>,
}

fn half() -> Exact {
    Exact::from(Rational::new(1.into(), 2.into()))
}

/// The translation by `v` as a matrix.
fn translation<S: Scalar>(v: &Vec3<S>) -> Mat4<S> {
    let mut m = Mat4::identity();
    for (row, c) in v.to_array().into_iter().enumerate() {
        m.rows[row][3] = c;
    }
    m
}

/// The matrix whose rows (`rows = true`) or columns are `a`, `b`, `c`.
fn frame<S: Scalar>(a: &Vec3<S>, b: &Vec3<S>, c: &Vec3<S>, rows: bool) -> Mat4<S> {
    let mut m = Mat4::identity();
    for (k, v) in [a, b, c].into_iter().enumerate() {
        for (j, x) in v.to_array().into_iter().enumerate() {
            if rows {
                m.rows[k][j] = x;
            } else {
                m.rows[j][k] = x;
            }
        }
    }
    m
}

/// The ray of the camera's worked pixel, every step of it.
pub fn camera_ray<S: Scalar>(camera: &Camera) -> Result<CameraRay<S>, SolveError> {
    let from: Vec3<S> = vec3(&camera.from);
    let forward_raw = vec3::<S>(&camera.to).sub(&from);
    let forward = forward_raw.normalized()?;
    let up = vec3::<S>(&camera.up).normalized()?;
    let left_raw = forward.cross(&up);
    let left_length2 = left_raw.dot(&left_raw);
    if left_length2.is_zero() {
        // Refused with the problem in exact mode; a float's rounding can still get here.
        return Err(SolveError::Degenerate(
            "the camera's up is along its line of sight",
        ));
    }
    let left = left_raw.normalized()?;
    let true_up = left.cross(&forward);
    let back = Vec3::<S>::zero().sub(&forward);
    let orientation = frame(&left, &true_up, &back, true);
    let translation_matrix = translation(&Vec3::<S>::zero().sub(&from));
    let view = orientation.mul(&translation_matrix);
    let view_inverse = translation(&from).mul(&frame(&left, &true_up, &back, false));
    let inverse_checks = view.mul(&view_inverse).is_identity();
    let book = if (left_length2.clone() - &S::from_i64(1)).is_zero() {
        None
    } else {
        let true_up = left_raw.cross(&forward);
        let orientation = frame(&left_raw, &true_up, &back, true);
        let inverse_scale = S::from_i64(1).checked_div(&left_length2)?;
        let orientation_inverse = frame(
            &left_raw.scale(&inverse_scale),
            &true_up.scale(&inverse_scale),
            &back,
            false,
        );
        Some(BookView {
            view: orientation.mul(&translation_matrix),
            view_inverse: translation(&from).mul(&orientation_inverse),
            true_up,
            orientation,
        })
    };

    let (cos, sin) = S::cos_sin_deg(&(camera.fov.clone() * &half()))?;
    let half_view = sin.checked_div(&cos)?;
    let [width, height] = camera.size.map(|n| S::from_i64(i64::from(n)));
    let aspect = width.checked_div(&height)?;
    let (half_width, half_height) = if camera.size[0] >= camera.size[1] {
        (half_view.clone(), half_view.checked_div(&aspect)?)
    } else {
        (half_view.clone() * &aspect, half_view.clone())
    };
    let pixel_size = (half_width.clone() + &half_width).checked_div(&width)?;
    let [px, py] = camera
        .pixel
        .map(|n| S::from_i64(i64::from(n)) + &S::from_exact(&half()));
    let pixel_camera = Vec3::new(
        half_width.clone() - &(px * &pixel_size),
        half_height.clone() - &(py * &pixel_size),
        S::from_i64(-1),
    );
    let pixel_world = view_inverse.transform_point(&pixel_camera);
    let origin = view_inverse.transform_point(&Vec3::zero());
    let direction_raw = pixel_world.sub(&origin);
    let direction = direction_raw.normalized()?;
    Ok(CameraRay {
        forward_raw,
        forward,
        up,
        left_raw,
        left,
        true_up,
        orientation,
        translation: translation_matrix,
        view,
        view_inverse,
        left_length2,
        book,
        inverse_checks,
        half_view,
        aspect,
        half_width,
        half_height,
        pixel_size,
        pixel_camera,
        pixel_world,
        origin,
        direction_raw,
        direction,
    })
}
