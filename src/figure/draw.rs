//! Drawing on top of a traced panel: antialiased segments, discs and arrows, and text in
//! DejaVu Sans (a subset embedded from `assets/fonts`, see its LICENSE), its outlines
//! rasterised with coverage by `ab_glyph`, kerned.

use ab_glyph::{Font, FontRef, PxScale, ScaleFont};
use glam::Vec2;

use super::Rgb;

/// A rectangle of RGB pixels (0..1), row by row.
pub struct Canvas {
    pub width: u32,
    pub height: u32,
    pub pixels: Vec<Rgb>,
    /// The labels placed among the drawing (the axes' names), each with its box
    /// [x, y, width, height] in pixels, so that where they went can be checked.
    pub labels: Vec<(String, [f32; 4])>,
}

impl Canvas {
    pub fn new(width: u32, height: u32, fill: Rgb) -> Canvas {
        Canvas {
            width,
            height,
            pixels: vec![fill; (width * height) as usize],
            labels: Vec::new(),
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

    /// Text with its top-left corner at (x, y), `scale` sizing it as the old 8-pixel
    /// grid did: capitals about 6.6 × `scale` pixels tall, the line 8 × `scale` from its
    /// top to the baseline's descenders' start.
    pub fn text(&mut self, x: i64, y: i64, text: &str, scale: i64, color: Rgb) {
        let font = font().as_scaled(px(scale));
        let baseline = y as f32 + font.ascent();
        let mut pen = x as f32;
        let mut previous = None;
        for c in text.chars() {
            let id = font.glyph_id(c);
            if let Some(before) = previous {
                pen += font.kern(before, id);
            }
            let glyph = id.with_scale_and_position(font.scale(), ab_glyph::point(pen, baseline));
            pen += font.h_advance(id);
            previous = Some(id);
            let Some(outline) = font.outline_glyph(glyph) else {
                continue;
            };
            let bounds = outline.px_bounds();
            outline.draw(|gx, gy, coverage| {
                self.blend(
                    bounds.min.x as i64 + i64::from(gx),
                    bounds.min.y as i64 + i64::from(gy),
                    color,
                    coverage,
                );
            });
        }
    }
}

/// The figures' typeface.
fn font() -> &'static FontRef<'static> {
    static FONT: std::sync::OnceLock<FontRef<'static>> = std::sync::OnceLock::new();
    FONT.get_or_init(|| {
        FontRef::try_from_slice(include_bytes!("../../assets/fonts/DejaVuSans-subset.ttf"))
            .expect("the embedded font is a TrueType font")
    })
}

/// The font size, in pixels, of text at `scale`.
fn px(scale: i64) -> PxScale {
    PxScale::from(9.0 * scale as f32)
}

/// The width, in pixels, of `text` drawn at `scale`: its glyphs' advances and kerning.
pub fn text_width(text: &str, scale: i64) -> f32 {
    let font = font().as_scaled(px(scale));
    let mut width = 0.0;
    let mut previous = None;
    for c in text.chars() {
        let id = font.glyph_id(c);
        if let Some(before) = previous {
            width += font.kern(before, id);
        }
        width += font.h_advance(id);
        previous = Some(id);
    }
    width
}
