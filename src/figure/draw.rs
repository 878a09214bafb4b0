//! Drawing on top of a traced panel: antialiased segments, discs and arrows, and text in
//! the 8×8 public-domain bitmap font of the `font8x8` crate.

use font8x8::{BASIC_FONTS, LATIN_FONTS, UnicodeFonts};
use glam::Vec2;

use super::Rgb;

/// A rectangle of RGB pixels (0..1), row by row.
pub struct Canvas {
    pub width: u32,
    pub height: u32,
    pub pixels: Vec<Rgb>,
}

impl Canvas {
    pub fn new(width: u32, height: u32, fill: Rgb) -> Canvas {
        Canvas {
            width,
            height,
            pixels: vec![fill; (width * height) as usize],
        }
    }

    fn blend(&mut self, x: i64, y: i64, color: Rgb, alpha: f32) {
        if x < 0
            || y < 0
            || x >= i64::from(self.width)
            || y >= i64::from(self.height)
            || alpha <= 0.0
        {
            return;
        }
        let p = &mut self.pixels[(y as u32 * self.width + x as u32) as usize];
        let a = alpha.min(1.0);
        for i in 0..3 {
            p[i] = p[i] * (1.0 - a) + color[i] * a;
        }
    }

    /// Pixels whose centre lies within `reach` of the shape, with the coverage `f` gives.
    fn fill_around(
        &mut self,
        lo: Vec2,
        hi: Vec2,
        color: Rgb,
        alpha: f32,
        coverage: impl Fn(Vec2) -> f32,
    ) {
        let (x0, y0) = ((lo.x.floor() as i64).max(0), (lo.y.floor() as i64).max(0));
        let (x1, y1) = (
            (hi.x.ceil() as i64).min(i64::from(self.width) - 1),
            (hi.y.ceil() as i64).min(i64::from(self.height) - 1),
        );
        for y in y0..=y1 {
            for x in x0..=x1 {
                let c = coverage(Vec2::new(x as f32 + 0.5, y as f32 + 0.5));
                self.blend(x, y, color, c * alpha);
            }
        }
    }

    /// A segment `width` pixels wide.
    pub fn segment(&mut self, a: Vec2, b: Vec2, width: f32, color: Rgb, alpha: f32) {
        let pad = Vec2::splat(width + 1.0);
        let ab = b - a;
        let len2 = ab.length_squared().max(1e-12);
        self.fill_around(a.min(b) - pad, a.max(b) + pad, color, alpha, |p| {
            let t = ((p - a).dot(ab) / len2).clamp(0.0, 1.0);
            let d = p.distance(a + ab * t);
            (width * 0.5 + 0.5 - d).clamp(0.0, 1.0)
        });
    }

    /// A filled disc.
    pub fn disc(&mut self, center: Vec2, radius: f32, color: Rgb) {
        let pad = Vec2::splat(radius + 1.0);
        self.fill_around(center - pad, center + pad, color, 1.0, |p| {
            (radius + 0.5 - p.distance(center)).clamp(0.0, 1.0)
        });
    }

    /// An arrow from `a` to `b` with a head of `head` pixels.
    pub fn arrow(&mut self, a: Vec2, b: Vec2, width: f32, head: f32, color: Rgb) {
        self.segment(a, b, width, color, 1.0);
        let dir = (b - a).normalize_or_zero();
        if dir == Vec2::ZERO {
            return;
        }
        let side = Vec2::new(-dir.y, dir.x);
        let back = b - dir * head;
        self.segment(b, back + side * head * 0.5, width, color, 1.0);
        self.segment(b, back - side * head * 0.5, width, color, 1.0);
    }

    /// Text with its top-left corner at (x, y), each font pixel drawn `scale`×`scale`.
    pub fn text(&mut self, x: i64, y: i64, text: &str, scale: i64, color: Rgb) {
        for (k, c) in text.chars().enumerate() {
            let glyph = BASIC_FONTS
                .get(c)
                .or_else(|| LATIN_FONTS.get(c))
                .unwrap_or([0; 8]);
            let left = x + k as i64 * 8 * scale;
            for (row, bits) in glyph.iter().enumerate() {
                for col in 0..8 {
                    if bits & (1 << col) != 0 {
                        for dy in 0..scale {
                            for dx in 0..scale {
                                self.blend(
                                    left + col * scale + dx,
                                    y + row as i64 * scale + dy,
                                    color,
                                    1.0,
                                );
                            }
                        }
                    }
                }
            }
        }
    }
}
