//! The camera's whole image worked pixel by pixel (`solve --pixels`), for a scene whose
//! camera is at most [`MAX_PIXELS`]: each pixel's ray solved as the correction solves the
//! chosen pixel's, in the document's precision, its visible object, t and colour. The
//! document shows the pixels in a grid, each cell the visible object's number and its
//! colour, beside the camera's image; the JSON gives each pixel's ray, object, t and
//! colour.

use crate::document::ReportError;
use crate::document::scene_view::{
    CellShown, PixelJson, PixelsShown, RowShown, channel_json, rgb8,
};
use crate::document::view::{NumberView, RayView, vec_view};
use crate::geometry::scalar::Scalar;
use crate::problem::{ProblemError, Scene, Sight};
use crate::solve::scene::solve_scene;

/// The largest image worked pixel by pixel: 16 × 12 pixels.
pub const MAX_PIXELS: [u32; 2] = [16, 12];

/// Why a file cannot be worked pixel by pixel: one sentence, exit status 2.
pub fn refusal(scene: Option<&Scene>, file: &str) -> Option<ReportError> {
    let message = match scene.map(|s| &s.sight) {
        Some(Sight::Camera(c)) if c.size[0] > MAX_PIXELS[0] || c.size[1] > MAX_PIXELS[1] => {
            tr!(
                "--pixels works an image of at most {w} × {h} pixels, and this camera's is {cw} × {ch}; give the camera a smaller size",
                w = MAX_PIXELS[0],
                h = MAX_PIXELS[1],
                cw = c.size[0],
                ch = c.size[1]
            )
        }
        Some(Sight::Camera(_)) => return None,
        _ => tr!(
            "--pixels works a camera's image, and this file has no [camera]; add one, or leave out --pixels"
        ),
    };
    Some(ReportError::Problem(ProblemError {
        limit: false,
        file: file.to_owned(),
        place: None,
        message,
    }))
}

/// Every pixel of `scene`'s camera worked in `S`, row by row from the top.
pub fn work<S: Scalar>(scene: &Scene) -> Result<Vec<PixelJson>, crate::solve::scene::SceneError> {
    let Sight::Camera(camera) = &scene.sight else {
        return Ok(Vec::new());
    };
    let [width, height] = camera.size;
    // Each pixel is one more solve of the scene: its time is granted with it.
    crate::limits::grant(std::time::Duration::from_millis(
        1000 * u64::from(width) * u64::from(height),
    ));
    let mut out = Vec::with_capacity((width * height) as usize);
    for y in 0..height {
        for x in 0..width {
            let mut one = scene.clone();
            if let Sight::Camera(c) = &mut one.sight {
                c.pixel = [x, y];
            }
            let s = solve_scene::<S>(&one)?;
            let colour = s
                .shading
                .as_ref()
                .map(|sh| sh.colour.each_ref().map(channel_json));
            let rgb8 = (!scene.lights.is_empty())
                .then(|| s.shading.as_ref().map_or([0; 3], |sh| rgb8(&sh.colour)));
            out.push(PixelJson {
                x,
                y,
                ray: RayView {
                    origin: vec_view(&s.ray_origin),
                    direction: vec_view(&s.ray_direction),
                },
                object: s.first_hit.map(|r| r.object),
                t: s.first_hit.map(|r| NumberView::of(s.t(r))),
                colour,
                rgb8,
            });
        }
    }
    Ok(out)
}

/// The grid of `pixels` for the templates.
pub fn shown(scene: &Scene, pixels: &[PixelJson]) -> PixelsShown {
    let (width, height) = match &scene.sight {
        Sight::Camera(c) => (c.size[0], c.size[1]),
        Sight::Ray(..) => (0, 0),
    };
    let lit = !scene.lights.is_empty();
    let mut seen = vec![0usize; scene.objects.len()];
    let mut background = 0;
    let rows = (0..height)
        .map(|y| RowShown {
            y,
            cells: pixels
                .iter()
                .filter(|p| p.y == y)
                .map(|p| {
                    match p.object {
                        Some(k) => seen[k] += 1,
                        None => background += 1,
                    }
                    CellShown {
                        object: p.object.map_or_else(String::new, |k| (k + 1).to_string()),
                        // The background is black, said once in the legend.
                        hex: match (p.object, p.rgb8) {
                            (Some(_), Some(c)) => format!("#{:02x}{:02x}{:02x}", c[0], c[1], c[2]),
                            _ => String::new(),
                        },
                    }
                })
                .collect(),
        })
        .collect();
    PixelsShown {
        width: width.to_string(),
        height: height.to_string(),
        columns: (0..width).collect(),
        rows,
        lit,
        seen: seen
            .into_iter()
            .enumerate()
            .map(|(k, n)| ((k + 1).to_string(), n))
            .collect(),
        background,
        image: None,
    }
}
