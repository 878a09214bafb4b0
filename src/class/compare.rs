//! `compare`: a student's image of a scene against the camera image of the correction's
//! model, pixel by pixel, with the mistake that explains it named only when reproduced.
//!
//! The reference is the scene's camera image as `render --camera` traces it (the one
//! tracer, in f32, one ray through each pixel's centre), at the camera's size. A pixel
//! differs when some channel is off by more than one 8-bit step, the float image's own
//! tolerance against the exact colour. Each differing pixel is classed: one image sees the
//! background where the other sees an object; the student's colour is that of another
//! object seen nearby in the reference (within [`NEIGHBOURHOOD`] pixels); or the same object
//! in another colour.
//!
//! Mistakes are named by reproduction: the scene is rendered again with each mistake of
//! [`CATALOGUE`] (the same world, prepared once, traced with a student's departures from
//! the book's model, on every core), and a mistake is named only when its image matches
//! the student's on at least [`EXPLAINS`] of the pixels, within one step, and on more
//! pixels than the correct image does; of several, the one that explains most. Shadow acne
//! is noise: its image is the colour with the surface shadowing its own point, and a pixel
//! is explained by it when it is either that colour or the correct one.
//!
//! The worked pixels (the largest difference, or those asked) are corrected as `solve`
//! works a camera's pixel, the exact colour beside the student's.
//!
//! A scene without a light has no colour in the book's model: the images are then compared
//! as silhouettes (an object wherever a pixel is not black, the first picture a student's
//! ray tracer makes), and only the camera's mistakes can be named.

use rayon::prelude::*;
use serde::Serialize;

use crate::document::{self, CameraImage, Format, Options, ReportError, Strings};
use crate::exact::Exact;
use crate::figure::image::Aim;
use crate::figure::raster::Raster;
use crate::problem::{Input, Lang, Scene, Sight};
use crate::solve::world::Departures;

/// How far, in 8-bit steps, a channel may be from the reference and the pixel agree.
pub const TOLERANCE: u8 = 1;

/// The share of the pixels a mistake's image must match for the mistake to be named.
pub const EXPLAINS: f64 = 0.99;

/// How far around a differing pixel another object's colour is looked for, in pixels.
pub const NEIGHBOURHOOD: i64 = 3;

/// The most pixels worked in full (`--pixel` given more often is refused).
pub const MAX_WORKED: usize = 8;

/// A mistake of a student's ray tracer that `compare` reproduces; its name in JSON is
/// [`ImageMistake::name`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImageMistake {
    /// The normal carried by M·n instead of the inverse transpose.
    NormalMN,
    /// No offset for shadow rays: the surface shadows its own points.
    ShadowAcne,
    /// The ambient term forgotten.
    NoAmbient,
    /// The light vector not normalised.
    LightNotNormalised,
    /// The image's rows written from the bottom.
    FlippedRows,
    /// The ray through the pixel's corner instead of its centre.
    PixelCorner,
    /// The field of view across the shorter side.
    FovShorterSide,
    /// The book's view transform, its left not normalised.
    BookLeft,
    /// Reflection and refraction not followed.
    NoBounce,
    /// Schlick's weights forgotten.
    NoSchlick,
}

/// Every mistake `compare` tries, in the order the report lists them.
pub const CATALOGUE: [ImageMistake; 10] = [
    ImageMistake::NormalMN,
    ImageMistake::ShadowAcne,
    ImageMistake::NoAmbient,
    ImageMistake::LightNotNormalised,
    ImageMistake::FlippedRows,
    ImageMistake::PixelCorner,
    ImageMistake::FovShorterSide,
    ImageMistake::BookLeft,
    ImageMistake::NoBounce,
    ImageMistake::NoSchlick,
];

impl ImageMistake {
    /// Its name in JSON and in the catalogue's keys (`image_mistake_<name>`).
    pub fn name(self) -> &'static str {
        match self {
            ImageMistake::NormalMN => "normal_m_n",
            ImageMistake::ShadowAcne => "shadow_acne",
            ImageMistake::NoAmbient => "no_ambient",
            ImageMistake::LightNotNormalised => "light_not_normalised",
            ImageMistake::FlippedRows => "flipped_rows",
            ImageMistake::PixelCorner => "pixel_corner",
            ImageMistake::FovShorterSide => "fov_shorter_side",
            ImageMistake::BookLeft => "book_left",
            ImageMistake::NoBounce => "no_bounce",
            ImageMistake::NoSchlick => "no_schlick",
        }
    }

    /// How the scene is rendered with the mistake: the camera's aim, the trace's
    /// departures, the depth when it changes.
    fn render(self) -> (Aim, Departures, Option<u32>) {
        let (mut aim, mut departures, mut depth) = (Aim::BOOK, Departures::NONE, None);
        match self {
            ImageMistake::NormalMN => departures.normal_m_n = true,
            ImageMistake::ShadowAcne => departures.self_shadow = true,
            ImageMistake::NoAmbient => departures.no_ambient = true,
            ImageMistake::LightNotNormalised => departures.light_not_normalised = true,
            ImageMistake::FlippedRows => aim.flipped_rows = true,
            ImageMistake::PixelCorner => aim.pixel_corner = true,
            ImageMistake::FovShorterSide => aim.fov_shorter_side = true,
            ImageMistake::BookLeft => aim.book_left = true,
            ImageMistake::NoBounce => depth = Some(0),
            ImageMistake::NoSchlick => departures.no_schlick = true,
        }
        (aim, departures, depth)
    }
}

/// The scene's image as the correction renders it (`None`) or with a mistake, at the
/// camera's size: its colours when the scene is lit, else its silhouette (white where an
/// object is seen, black elsewhere), which only a camera's mistake changes.
fn rendered(image: &CameraImage<'_>, mistake: Option<ImageMistake>) -> Raster {
    let (aim, departures, depth) =
        mistake.map_or((Aim::BOOK, Departures::NONE, None), |m| m.render());
    if image.lit() {
        return image.raster(aim, departures, depth);
    }
    let [width, height] = image.size;
    Raster {
        width,
        height,
        rgb: image
            .objects_seen(aim)
            .iter()
            .flat_map(|o| if o.is_some() { [255; 3] } else { [0; 3] })
            .collect(),
    }
}

/// How a differing pixel differs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Class {
    /// One image sees the background where the other sees an object.
    Background,
    /// The student's colour is another object's, seen nearby in the reference.
    AnotherObject,
    /// The same object, in another colour.
    OtherColour,
}

/// How many differing pixels fall in each class.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, schemars::JsonSchema)]
pub struct Classes {
    /// Where the reference sees nothing.
    pub background: u64,
    /// Where the student's image shows another object than the reference's.
    pub another_object: u64,
    /// The same object, in another colour.
    pub other_colour: u64,
}

/// How well one mistake's image explains the student's.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, schemars::JsonSchema)]
pub struct MistakeFit {
    /// Its name in JSON (`raysteps mistakes`).
    pub name: &'static str,
    /// The pixels where the mistake's image matches the student's within one step.
    pub explained: u64,
    /// Whether it is the mistake named.
    pub named: bool,
    /// The mistake.
    #[serde(skip)]
    pub mistake: ImageMistake,
}

/// One pixel worked in full.
#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct WorkedPixel {
    /// Column, row from the top left.
    pub pixel: [u32; 2],
    /// The exact colour, in 8 bits.
    pub expected_rgb8: [u8; 3],
    /// The student's colour, in 8 bits.
    pub student_rgb8: [u8; 3],
    /// The pixel's correction (Markdown or HTML, as the report), not in the JSON.
    #[serde(skip)]
    pub correction: String,
}

/// The comparison of a student's image with the scene's.
#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct Comparison {
    /// The scene has no light: the images are compared as silhouettes (an object wherever
    /// a pixel is not black), the reference drawn white on black.
    pub silhouettes: bool,
    /// In pixels.
    pub width: u32,
    /// In pixels.
    pub height: u32,
    /// width × height.
    pub pixels: u64,
    /// Pixels with some channel more than one step from the reference.
    pub differing: u64,
    /// The differing pixels by class.
    pub classes: Classes,
    /// The largest difference per channel, in 8-bit steps, over every pixel.
    pub max_difference: [u8; 3],
    /// The mean difference per channel, in 8-bit steps, over the differing pixels (0 when
    /// none differs).
    pub mean_difference: [f64; 3],
    /// The pixels where the correct image matches the student's (pixels − differing).
    pub correct: u64,
    /// Each catalogue mistake's fit, in the catalogue's order.
    pub mistakes: Vec<MistakeFit>,
    /// The mistake named, if one explains the image.
    pub named: Option<&'static str>,
    /// The pixels worked in full.
    pub worked: Vec<WorkedPixel>,
    /// The reference image.
    #[serde(skip)]
    pub reference: Raster,
    /// The student's image.
    #[serde(skip)]
    pub student: Raster,
    /// Each pixel's class, None where it agrees.
    #[serde(skip)]
    pub class_of: Vec<Option<Class>>,
}

/// Why a comparison could not be made: one sentence for the user.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CompareError(pub String);

impl std::fmt::Display for CompareError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for CompareError {}

/// Whether every channel of `a` is within one step of `b`'s.
fn agrees(a: [u8; 3], b: [u8; 3]) -> bool {
    (0..3).all(|k| a[k].abs_diff(b[k]) <= TOLERANCE)
}

/// The pixels of `student` that `image` explains (within one step), or, for acne, that
/// `image` or the correct `reference` explains.
fn explained(student: &Raster, image: &Raster, or: Option<&Raster>) -> u64 {
    (0..student.rgb.len() / 3)
        .filter(|&i| {
            let s = [
                student.rgb[3 * i],
                student.rgb[3 * i + 1],
                student.rgb[3 * i + 2],
            ];
            let at = |r: &Raster| [r.rgb[3 * i], r.rgb[3 * i + 1], r.rgb[3 * i + 2]];
            agrees(s, at(image)) || or.is_some_and(|r| agrees(s, at(r)))
        })
        .count() as u64
}

/// The class of the differing pixel (x, y).
fn class(reference: &Raster, objects: &[Option<u8>], student: [u8; 3], x: u32, y: u32) -> Class {
    let seen = objects[(y * reference.width + x) as usize];
    let dark = agrees(student, [0; 3]);
    match seen {
        None if !dark => return Class::Background,
        Some(_) if dark => return Class::Background,
        _ => {}
    }
    let (w, h) = (i64::from(reference.width), i64::from(reference.height));
    for dy in -NEIGHBOURHOOD..=NEIGHBOURHOOD {
        for dx in -NEIGHBOURHOOD..=NEIGHBOURHOOD {
            let (qx, qy) = (i64::from(x) + dx, i64::from(y) + dy);
            if qx < 0 || qy < 0 || qx >= w || qy >= h {
                continue;
            }
            let (qx, qy) = (qx as u32, qy as u32);
            let other = objects[(qy * reference.width + qx) as usize];
            if other != seen && agrees(student, reference.pixel(qx, qy)) {
                return Class::AnotherObject;
            }
        }
    }
    Class::OtherColour
}

/// The scene of `input` with its camera's worked pixel moved to `pixel`.
fn at_pixel(scene: &Scene, pixel: [u32; 2]) -> Scene {
    let mut moved = scene.clone();
    if let Sight::Camera(camera) = &mut moved.sight {
        camera.pixel = pixel;
    }
    moved
}

/// The exact colour of the scene's worked pixel in 8 bits (f64's where exact arithmetic
/// cannot finish).
fn exact_rgb8(scene: &Scene) -> [u8; 3] {
    fn rgb8<S: crate::geometry::scalar::Scalar>(
        s: &crate::solve::scene::SceneSolution<S>,
    ) -> [u8; 3] {
        s.shading.as_ref().map_or([0; 3], |sh| {
            sh.colour
                .each_ref()
                .map(|c| (c.value().clamp(0.0, 1.0) * 255.0).round() as u8)
        })
    }
    match crate::solve::scene::solve_scene::<Exact>(scene) {
        Ok(s) => rgb8(&s),
        Err(_) => crate::solve::scene::solve_scene::<f64>(scene).map_or([0; 3], |s| rgb8(&s)),
    }
}

/// What `compare` is asked.
pub struct Request<'a> {
    /// The scene (its problem file's contents) and its name in messages.
    pub input: &'a Input,
    /// The scene's name in messages.
    pub file: &'a str,
    /// The student's image and its name in messages.
    pub student: Raster,
    /// The image's name in messages.
    pub image_file: &'a str,
    /// The pixels to work (none: the one with the largest difference, when one differs).
    pub pixels: &'a [[u32; 2]],
    /// The report's format (Markdown, HTML or JSON) and language.
    pub format: Format,
    /// The report's language.
    pub lang: Lang,
    /// A folder whose templates and catalogues replace the built-in ones.
    pub templates: Option<std::path::PathBuf>,
}

/// Compares the student's image with the scene's.
pub fn compare(request: Request<'_>) -> Result<Comparison, ReportError> {
    let bad = |message: String| {
        ReportError::Problem(crate::problem::ProblemError {
            limit: false,
            file: request.file.to_owned(),
            place: None,
            message,
        })
    };
    let Input::Scene(scene) = request.input else {
        return Err(bad(tr!(
            "compare needs a scene with a [camera], and this file has none; add one"
        )));
    };
    let options = Options {
        lang: Some(request.lang),
        file: request.file.to_owned(),
        templates: request.templates.clone(),
        ..Options::new(Format::Json)
    };
    let image = CameraImage::of(request.input, &options)?;
    let lit = image.lit();
    let [width, height] = image.size;
    let shown_student = request.student;
    if [shown_student.width, shown_student.height] != image.size {
        return Err(bad(tr!(
            "{file}: the image is {w} × {h} pixels and the scene's camera {width} × {height}; render it at the camera's size",
            file = request.image_file,
            w = shown_student.width,
            h = shown_student.height,
            width,
            height
        )));
    }
    for p in request.pixels {
        if p[0] >= width || p[1] >= height {
            return Err(bad(tr!(
                "--pixel {x},{y} is outside the {width} × {height} image; columns go from 0 to {last_x} and rows from 0 to {last_y}",
                x = p[0],
                y = p[1],
                width,
                height,
                last_x = width - 1,
                last_y = height - 1
            )));
        }
    }
    if request.pixels.len() > MAX_WORKED {
        return Err(bad(tr!(
            "{count} pixels asked; --pixel works at most {MAX_WORKED} pixels in full",
            count = request.pixels.len(),
            MAX_WORKED
        )));
    }
    // Without a light the book's model gives no colour: the images are compared as
    // silhouettes, an object wherever a pixel is not black (the first exercise of a
    // student's ray tracer, chapter 5's), and only the camera's mistakes can show.
    let silhouette;
    let student = if lit {
        &shown_student
    } else {
        silhouette = Raster {
            width,
            height,
            rgb: shown_student
                .rgb
                .chunks(3)
                .flat_map(|p| {
                    if p.iter().all(|&c| c <= TOLERANCE) {
                        [0; 3]
                    } else {
                        [255; 3]
                    }
                })
                .collect(),
        };
        &silhouette
    };
    // Every render shares the prepared world: the correct image, then each mistake's on
    // every core, each kept only while the pixels it explains are counted, so that a
    // 4096 × 4096 comparison holds a few images, not twelve.
    let reference = &rendered(&image, None);
    let explains: Vec<u64> = CATALOGUE
        .par_iter()
        .map(|&m| {
            let acne = (m == ImageMistake::ShadowAcne).then_some(reference);
            explained(student, &rendered(&image, Some(m)), acne)
        })
        .collect();
    let objects = image.objects();
    let pixels = u64::from(width) * u64::from(height);
    let mut class_of = vec![None; pixels as usize];
    let (mut classes, mut max_difference, mut sum) = (Classes::default(), [0u8; 3], [0u64; 3]);
    let mut largest: Option<(u8, [u32; 2])> = None;
    let mut differing = 0;
    for y in 0..height {
        for x in 0..width {
            let (r, s) = (reference.pixel(x, y), student.pixel(x, y));
            let d: [u8; 3] = std::array::from_fn(|k| r[k].abs_diff(s[k]));
            for k in 0..3 {
                max_difference[k] = max_difference[k].max(d[k]);
            }
            if agrees(r, s) {
                continue;
            }
            differing += 1;
            for k in 0..3 {
                sum[k] += u64::from(d[k]);
            }
            let most = d.into_iter().max().unwrap_or(0);
            if largest.is_none_or(|(m, _)| most > m) {
                largest = Some((most, [x, y]));
            }
            let c = class(reference, &objects, s, x, y);
            match c {
                Class::Background => classes.background += 1,
                Class::AnotherObject => classes.another_object += 1,
                Class::OtherColour => classes.other_colour += 1,
            }
            class_of[(y * width + x) as usize] = Some(c);
        }
    }
    let correct = pixels - differing;
    let mut mistakes: Vec<MistakeFit> = CATALOGUE
        .iter()
        .zip(explains)
        .map(|(&mistake, explained)| MistakeFit {
            name: mistake.name(),
            explained,
            named: false,
            mistake,
        })
        .collect();
    let threshold = (EXPLAINS * pixels as f64).ceil() as u64;
    let best = mistakes
        .iter()
        .enumerate()
        .filter(|(_, m)| differing > 0 && m.explained >= threshold && m.explained > correct)
        .max_by_key(|(k, m)| (m.explained, std::cmp::Reverse(*k)))
        .map(|(k, _)| k);
    if let Some(k) = best {
        mistakes[k].named = true;
    }
    let named = best.map(|k| mistakes[k].name);
    let worked_at: Vec<[u32; 2]> = if request.pixels.is_empty() {
        largest.map(|(_, p)| p).into_iter().collect()
    } else {
        request.pixels.to_vec()
    };
    let worked = worked_at
        .into_iter()
        .map(|p| {
            let moved = at_pixel(scene, p);
            let correction = match request.format {
                Format::Json => String::new(),
                format => {
                    let options = Options {
                        lang: Some(request.lang),
                        file: request.file.to_owned(),
                        templates: request.templates.clone(),
                        figure: false,
                        fragment: true,
                        ..Options::new(if format == Format::Html {
                            Format::Html
                        } else {
                            Format::Markdown
                        })
                    };
                    let input = Input::Scene(Box::new(moved.clone()));
                    if format == Format::Html {
                        // The correction's body alone, its headings one level down, to
                        // sit inside the report's page.
                        let part = document::render_input_with(
                            &input,
                            &options,
                            &crate::document::backend::CORRECTION_PART,
                        )?;
                        String::from_utf8(part.body)
                            .map_err(|e| ReportError::Internal(e.to_string()))?
                    } else {
                        document::render_input_text(&input, &options)?
                    }
                }
            };
            Ok(WorkedPixel {
                pixel: p,
                expected_rgb8: if lit {
                    exact_rgb8(&moved)
                } else {
                    reference.pixel(p[0], p[1])
                },
                student_rgb8: shown_student.pixel(p[0], p[1]),
                correction,
            })
        })
        .collect::<Result<Vec<_>, ReportError>>()?;
    let mean_difference = sum.map(|s| {
        if differing == 0 {
            0.0
        } else {
            s as f64 / differing as f64
        }
    });
    Ok(Comparison {
        silhouettes: !lit,
        width,
        height,
        pixels,
        differing,
        classes,
        max_difference,
        mean_difference,
        correct,
        mistakes,
        named,
        worked,
        reference: reference.clone(),
        student: shown_student,
        class_of,
    })
}

/// The smallest side, in output pixels, below which the pictures are enlarged.
const READABLE: u32 = 320;

/// A class's colour in the difference image.
fn class_colour(c: Class) -> [f32; 3] {
    match c {
        Class::Background => [0.25, 0.55, 1.0],
        Class::AnotherObject => [0.95, 0.25, 0.9],
        Class::OtherColour => [1.0, 0.35, 0.1],
    }
}

/// A raster enlarged `scale` times by whole pixels.
fn enlarged(r: &Raster, scale: u32) -> Raster {
    let mut out = Raster::new(r.width * scale, r.height * scale);
    for y in 0..out.height {
        for x in 0..out.width {
            out.set(x, y, r.pixel(x / scale, y / scale));
        }
    }
    out
}

impl Comparison {
    fn scale(&self) -> u32 {
        (READABLE / self.width.max(self.height)).max(1)
    }

    /// The difference image: the reference in dim grey, each differing pixel in its
    /// class's colour, brighter the larger its difference; enlarged when small.
    pub fn diff_image(&self) -> Raster {
        let mut out = Raster::new(self.width, self.height);
        for y in 0..self.height {
            for x in 0..self.width {
                let r = self.reference.pixel(x, y);
                let c = match self.class_of[(y * self.width + x) as usize] {
                    None => {
                        let luma = 0.299 * f32::from(r[0])
                            + 0.587 * f32::from(r[1])
                            + 0.114 * f32::from(r[2]);
                        [(40.0 + 0.35 * luma) as u8; 3]
                    }
                    Some(class) => {
                        let s = self.student.pixel(x, y);
                        let most = (0..3).map(|k| r[k].abs_diff(s[k])).max().unwrap_or(0);
                        let strength = 0.45 + 0.55 * f32::from(most) / 255.0;
                        class_colour(class).map(|v| (v * strength * 255.0 + 0.5) as u8)
                    }
                };
                out.set(x, y, c);
            }
        }
        enlarged(&out, self.scale())
    }

    /// The reference, the student's image and the difference side by side, enlarged when
    /// small, 8 pixels apart on white.
    pub fn side_by_side(&self) -> Raster {
        let scale = self.scale();
        let parts = [
            enlarged(&self.reference, scale),
            enlarged(&self.student, scale),
            self.diff_image(),
        ];
        let gap = 8;
        let (w, h) = (parts[0].width, parts[0].height);
        let mut out = Raster {
            width: 3 * w + 4 * gap,
            height: h + 2 * gap,
            rgb: vec![255; ((3 * w + 4 * gap) * (h + 2 * gap) * 3) as usize],
        };
        for (k, part) in parts.iter().enumerate() {
            let left = gap + k as u32 * (w + gap);
            for y in 0..h {
                for x in 0..w {
                    out.set(left + x, gap + y, part.pixel(x, y));
                }
            }
        }
        out
    }

    /// The report as Markdown: the summary, the mistakes tried, each worked pixel (its
    /// correction when made for Markdown), the pictures linked when `pictures` names them.
    pub fn markdown(
        &self,
        t: &Strings,
        lang: Lang,
        names: &Names,
        pictures: Option<(&str, &str)>,
        corrections: bool,
    ) -> String {
        let say = |k: &str| t.get(k).cloned().unwrap_or_default();
        // One decimal, with the document's decimal mark.
        let decimal = |x: f64| {
            let text = format!("{x:.1}");
            if lang == Lang::Fr {
                text.replace('.', ",")
            } else {
                text
            }
        };
        let mut md = format!(
            "# {}\n\n",
            say("compare_title")
                .replace(
                    "IMAGE",
                    &crate::document::escape::markdown_title(&names.image)
                )
                .replace(
                    "SCENE",
                    &crate::document::escape::markdown_title(&names.scene)
                )
        );
        if self.silhouettes {
            md += &say("compare_silhouettes");
            md += "\n\n";
        }
        let percent = |n: u64| decimal(100.0 * n as f64 / self.pixels as f64);
        if self.differing == 0 {
            md += &say("compare_same")
                .replace("PIXELS", &self.pixels.to_string())
                .replace("WIDTH", &self.width.to_string())
                .replace("HEIGHT", &self.height.to_string());
            md += "\n\n";
        } else {
            md += &say("compare_differ")
                .replace("DIFFERING", &self.differing.to_string())
                .replace("PIXELS", &self.pixels.to_string())
                .replace("WIDTH", &self.width.to_string())
                .replace("HEIGHT", &self.height.to_string())
                .replace("PERCENT", &percent(self.differing));
            md += "\n\n";
            md += &format!(
                "| {} | {} |\n|---|---:|\n| {} | {} |\n| {} | {} |\n| {} | {} |\n\n",
                say("compare_class"),
                say("compare_pixels"),
                say("compare_class_background"),
                self.classes.background,
                say("compare_class_another_object"),
                self.classes.another_object,
                say("compare_class_other_colour"),
                self.classes.other_colour
            );
            // French separates decimals with commas by semicolons, as the documents do.
            let sep = if lang == Lang::Fr { " ; " } else { ", " };
            let triple = |v: [String; 3]| format!("({})", v.join(sep));
            md += &say("compare_difference")
                .replace("MAX", &triple(self.max_difference.map(|d| d.to_string())))
                .replace("MEAN", &triple(self.mean_difference.map(decimal)));
            md += "\n\n";
        }
        if let Some((diff, sides)) = pictures {
            md += &format!(
                "![{}]({sides})\n\n{}\n\n![{}]({diff})\n\n",
                say("compare_sides"),
                say("compare_legend"),
                say("compare_diff")
            );
        }
        md += &format!("## {}\n\n", say("compare_mistakes"));
        md += &say("compare_mistakes_intro")
            .replace("PERCENT", &format!("{}", (EXPLAINS * 100.0).round()))
            .replace("CORRECT", &self.correct.to_string());
        md += "\n\n";
        md += &format!(
            "| {} | {} | |\n|---|---:|---|\n",
            say("compare_mistake"),
            say("compare_explained")
        );
        for m in &self.mistakes {
            md += &format!(
                "| {} | {} ({} %) | {} |\n",
                say(&format!("image_mistake_{}", m.name)),
                m.explained,
                percent(m.explained),
                if m.named {
                    say("compare_named_mark")
                } else {
                    String::new()
                }
            );
        }
        md += "\n";
        match self.mistakes.iter().find(|m| m.named) {
            Some(m) => {
                md += &say("compare_verdict")
                    .replace("MISTAKE", &say(&format!("image_mistake_{}", m.name)))
                    .replace("EXPLAINED", &m.explained.to_string())
                    .replace("PIXELS", &self.pixels.to_string())
                    .replace("PERCENT", &percent(m.explained))
                    .replace("CORRECT", &self.correct.to_string())
            }
            None if self.differing == 0 => md += &say("compare_verdict_same"),
            None => md += &say("compare_verdict_none"),
        }
        md += "\n\n";
        for w in &self.worked {
            md += &format!(
                "## {}\n\n{}\n\n",
                say("compare_pixel_heading")
                    .replace("COLUMN", &w.pixel[0].to_string())
                    .replace("ROW", &w.pixel[1].to_string()),
                say("compare_pixel_colours")
                    .replace("EXPECTED", &rgb_text(w.expected_rgb8))
                    .replace("STUDENT", &rgb_text(w.student_rgb8))
            );
            if corrections {
                // The pixel's correction, its headings under the report's.
                md += &demote(&w.correction);
                md += "\n";
            }
        }
        md
    }
}

/// An 8-bit colour as the report writes it: (r, g, b), #rrggbb.
fn rgb_text(c: [u8; 3]) -> String {
    format!(
        "({}, {}, {}), #{:02x}{:02x}{:02x}",
        c[0], c[1], c[2], c[0], c[1], c[2]
    )
}

/// A picture written beside a Markdown report: its file name and PNG bytes.
pub type Picture = (String, Vec<u8>);

/// The files' names as the report shows them.
pub struct Names {
    /// The scene's file name.
    pub scene: String,
    /// The image's file name.
    pub image: String,
}

/// The whole report in `format`, and the picture files written beside it (names and
/// bytes): for Markdown when `files` names the report's stem in a folder to write them in
/// (`scene-photo-compare`: the pictures `scene-photo-compare-diff.png` and
/// `…-side-by-side.png`, one report's own, so that two reports in one folder keep each
/// their pictures), linked from the report; none for HTML, which embeds them, and JSON.
pub fn report(
    c: &Comparison,
    format: Format,
    lang: Lang,
    names: &Names,
    templates: Option<&std::path::Path>,
    files: Option<&str>,
) -> Result<(String, Vec<Picture>), ReportError> {
    let t = document::strings(lang, templates)?;
    match format {
        Format::Json => Ok((
            crate::contract::Versioned::new(c)
                .pretty()
                .map_err(|e| ReportError::Internal(e.to_string()))?,
            Vec::new(),
        )),
        Format::Html => {
            use base64::Engine;
            let data = |r: &Raster| {
                format!(
                    "data:image/png;base64,{}",
                    base64::engine::general_purpose::STANDARD.encode(r.to_png())
                )
            };
            let md = c.markdown(
                &t,
                lang,
                names,
                Some((&data(&c.diff_image()), &data(&c.side_by_side()))),
                false,
            );
            let mut body = crate::document::html::from_markdown(&md);
            for w in &c.worked {
                body += &format!(
                    "<details class=\"object\">\n<summary>{}</summary>\n{}\n</details>\n",
                    crate::document::escape::html_text(
                        &t.get("compare_pixel_correction")
                            .cloned()
                            .unwrap_or_default()
                            .replace("COLUMN", &w.pixel[0].to_string())
                            .replace("ROW", &w.pixel[1].to_string())
                    ),
                    w.correction
                );
            }
            let templates = crate::document::templates::Templates::load(templates);
            let title = t
                .get("compare_title")
                .cloned()
                .unwrap_or_default()
                .replace("IMAGE", &names.image)
                .replace("SCENE", &names.scene);
            let page =
                crate::document::backend::page_of_html(&templates, lang.code(), &title, body)?;
            Ok((page, Vec::new()))
        }
        _ => {
            let pictures = files.map(|stem| {
                (
                    format!("{stem}-diff.png"),
                    format!("{stem}-side-by-side.png"),
                )
            });
            let md = c.markdown(
                &t,
                lang,
                names,
                pictures.as_ref().map(|(d, s)| (d.as_str(), s.as_str())),
                true,
            );
            let pictures = match pictures {
                Some((diff, side)) => vec![
                    (diff, c.diff_image().to_png()),
                    (side, c.side_by_side().to_png()),
                ],
                None => Vec::new(),
            };
            Ok((md, pictures))
        }
    }
}

/// A correction's Markdown headings moved two levels down, under the report's.
fn demote(md: &str) -> String {
    md.lines()
        .map(|l| {
            if l.starts_with('#') {
                format!("##{l}")
            } else {
                l.to_owned()
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// The script of the image task's page.
pub const SCRIPT: &str = include_str!("compare.js");

/// One mistake's image, as the page holds it.
#[derive(Serialize)]
struct PageMistake {
    name: &'static str,
    text: String,
    /// Its 8-bit pixels, base64.
    rgb: String,
    /// A pixel is explained by the correct colour too (acne).
    or_reference: bool,
}

/// What the image task's script receives.
#[derive(Serialize)]
struct PageData<'a> {
    width: u32,
    height: u32,
    reference: String,
    /// The object each pixel sees, 255 for the background.
    objects: String,
    mistakes: Vec<PageMistake>,
    /// No light: the student's image is compared as a silhouette.
    silhouettes: bool,
    tolerance: u8,
    explains: f64,
    neighbourhood: i64,
    /// French writes 99,4 %.
    decimal_comma: bool,
    strings: &'a Strings,
}

/// What `image.html` receives.
#[derive(Serialize)]
struct ImagePage<'a> {
    lang: &'a str,
    title: String,
    heading: String,
    statement: String,
    intro: String,
    data: String,
    script: &'static str,
    script_hash: String,
    t: &'a Strings,
}

/// The exercise page of a scene's image: the statement, a file input where the student
/// gives the image their ray tracer wrote (PPM or PNG), and the comparison made by the page
/// itself, offline, as `compare` makes it (the correction's image and each mistake's are
/// held by the page; the worked pixel is named with its colours, not worked).
pub fn image_page(input: &Input, options: &Options) -> Result<String, ReportError> {
    use base64::Engine as _;
    use sha2::Digest as _;
    let Input::Scene(scene) = input else {
        return Err(ReportError::Problem(crate::problem::ProblemError {
            limit: false,
            file: options.file.clone(),
            place: None,
            message: tr!(
                "--image asks for a camera's image, and this file has no [camera]; add one"
            ),
        }));
    };
    let lang = options.lang.or(scene.lang).unwrap_or_default();
    let dir = options.templates.as_deref();
    let t = document::strings(lang, dir)?;
    let image = CameraImage::of(input, options)?;
    let lit = image.lit();
    let b64 = |bytes: &[u8]| base64::engine::general_purpose::STANDARD.encode(bytes);
    let reference = rendered(&image, None).rgb;
    let objects: Vec<u8> = image
        .objects()
        .into_iter()
        .map(|o| o.map_or(255, |k| k.min(254)))
        .collect();
    let mistakes = CATALOGUE
        .par_iter()
        .map(|&m| PageMistake {
            name: m.name(),
            text: t
                .get(&format!("image_mistake_{}", m.name()))
                .cloned()
                .unwrap_or_default(),
            rgb: b64(&rendered(&image, Some(m)).rgb),
            or_reference: m == ImageMistake::ShadowAcne,
        })
        .collect();
    let statement = {
        let options = Options {
            format: Format::Html,
            lang: Some(lang),
            figure: false,
            ..options.clone()
        };
        let document = document::render_input_with(
            input,
            &options,
            &crate::document::backend::STATEMENT_PART,
        )?;
        String::from_utf8(document.body).map_err(|e| ReportError::Internal(e.to_string()))?
    };
    let heading = scene
        .title
        .as_ref()
        .map(|title| {
            title
                .in_lang_or_any(lang)
                .split_whitespace()
                .collect::<Vec<_>>()
                .join(" ")
        })
        .unwrap_or_else(|| t.get("exercise").cloned().unwrap_or_default());
    let data = PageData {
        width: image.size[0],
        height: image.size[1],
        reference: b64(&reference),
        silhouettes: !lit,
        objects: b64(&objects),
        mistakes,
        tolerance: TOLERANCE,
        explains: EXPLAINS,
        neighbourhood: NEIGHBOURHOOD,
        decimal_comma: lang == Lang::Fr,
        strings: &t,
    };
    let data = crate::class::exercise::script_json(&data)?;
    let page = ImagePage {
        lang: lang.code(),
        title: crate::document::escape::html_text(&heading),
        heading: crate::document::escape::html_text(&heading),
        statement,
        intro: t
            .get("image_task_intro")
            .cloned()
            .unwrap_or_default()
            .replace("WIDTH", &image.size[0].to_string())
            .replace("HEIGHT", &image.size[1].to_string()),
        data,
        script: SCRIPT,
        script_hash: format!("sha256-{}", b64(&sha2::Sha256::digest(SCRIPT.as_bytes()))),
        t: &t,
    };
    crate::document::templates::Templates::load(dir).render("image.html", &page)
}
