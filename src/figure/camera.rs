//! The pinhole camera of a panel, placed automatically to frame what the panel shows.
//!
//! Convention: the camera looks at the scene from the front-right and slightly above
//! (+z toward the viewer, +y up), so a problem drawn in the xy-plane reads as the slides
//! draw it; a scene whose ray bounces is seen from the side its ray comes from, so that
//! what the bounce reaches shows.

use glam::{Vec2, Vec3};

/// The direction from the scene's centre toward the eye.
const VIEW_FROM: Vec3 = Vec3::new(0.35, 0.4, 1.0);
/// Vertical field of view, in degrees.
const VERTICAL_FOV: f32 = 40.0;

/// A pinhole camera and the size of the image it makes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// Where the camera is.
    pub eye: Vec3,
    /// Unit vectors: where the camera looks, its right and its up.
    pub forward: Vec3,
    /// Its right.
    pub right: Vec3,
    /// Its up.
    pub up: Vec3,
    /// tan(vertical field of view / 2).
    pub tan_half_fov: f32,
    /// In pixels.
    pub width: u32,
    /// In pixels.
    pub height: u32,
}

impl Camera {
    /// The camera that frames every point with a margin, for an image of this size, from
    /// the front-right.
    pub fn framing(points: &[Vec3], width: u32, height: u32) -> Camera {
        Camera::framing_from(points, width, height, VIEW_FROM)
    }

    /// The same, from the back-left: the default view turned half a turn about y, for a
    /// panel seen from the side its ray comes from.
    pub fn framing_from_behind(points: &[Vec3], width: u32, height: u32) -> Camera {
        Camera::framing_from(
            points,
            width,
            height,
            Vec3::new(-VIEW_FROM.x, VIEW_FROM.y, -VIEW_FROM.z),
        )
    }

    fn framing_from(points: &[Vec3], width: u32, height: u32, view_from: Vec3) -> Camera {
        let (lo, hi) = points.iter().fold(
            (Vec3::splat(f32::MAX), Vec3::splat(f32::MIN)),
            |(lo, hi), p| (lo.min(*p), hi.max(*p)),
        );
        let center = (lo + hi) * 0.5;
        let radius = points
            .iter()
            .map(|p| p.distance(center))
            .fold(1e-3, f32::max);
        let tan_half_fov = (VERTICAL_FOV.to_radians() * 0.5).tan();
        let aspect = width as f32 / height.max(1) as f32;
        // The narrower of the two fields of view must hold the bounding sphere.
        let half_fov = tan_half_fov.min(tan_half_fov * aspect).atan();
        let distance = radius / half_fov.sin() * 1.08;
        let toward_eye = view_from.normalize();
        let forward = -toward_eye;
        let right = forward.cross(Vec3::Y).normalize();
        let up = right.cross(forward);
        Camera {
            eye: center + toward_eye * distance,
            forward,
            right,
            up,
            tan_half_fov,
            width,
            height,
        }
    }

    fn aspect(&self) -> f32 {
        self.width as f32 / self.height.max(1) as f32
    }

    /// The direction of the ray through the image point (x, y), in pixels from the top left.
    pub fn ray(&self, x: f32, y: f32) -> Vec3 {
        self.toward(x, y).normalize()
    }

    /// The same direction, not normalised: the point (x, y) of the image plane at distance
    /// 1 in front of the eye, less the eye. What a plane's intersection needs, at no square
    /// root.
    pub fn toward(&self, x: f32, y: f32) -> Vec3 {
        let sx = (2.0 * x / self.width as f32 - 1.0) * self.tan_half_fov * self.aspect();
        let sy = (1.0 - 2.0 * y / self.height as f32) * self.tan_half_fov;
        self.forward + self.right * sx + self.up * sy
    }

    /// Where a point appears in the image, in pixels; `None` behind the camera.
    pub fn project(&self, p: Vec3) -> Option<Vec2> {
        let v = p - self.eye;
        let depth = v.dot(self.forward);
        if depth <= 1e-6 {
            return None;
        }
        let sx = v.dot(self.right) / (depth * self.tan_half_fov * self.aspect());
        let sy = v.dot(self.up) / (depth * self.tan_half_fov);
        Some(Vec2::new(
            (sx + 1.0) * 0.5 * self.width as f32,
            (1.0 - sy) * 0.5 * self.height as f32,
        ))
    }
}
