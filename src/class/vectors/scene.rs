//! A scene's test vectors: the camera's functions (`pixel_size`, `view_transform`,
//! `ray_for_pixel`) and, at the visible hit, the shading's (`lighting` for each light,
//! `reflect`, the refracted direction, `schlick`), each on given inputs as the book's
//! scenarios give them, beside each object's own vectors on the scene's world ray.
//!
//! The mistakes a vector names are reproduced on its inputs in f64 (the book's formulas
//! with the slip, written here once for the vectors): the ambient term forgotten, ℓ not
//! normalised, the light's reflection taken as reflect(ℓ, n), n1 and n2 swapped; and the
//! camera's, from `compare`'s catalogue: the ray through the pixel's corner, the field of
//! view across the shorter side, the book's view transform whose left is not normalised.
//! A slip whose effect is within a few tolerances of rounding is `undecided`; a vector whose
//! own branch f64 decides (a light grazing the surface, total internal reflection at its
//! limit) is left out, and the scene's vectors say why.

use crate::class::check::Mistake;
use crate::class::compare::ImageMistake;
use crate::exact::Exact;
use crate::geometry::linalg::Vec3;
use crate::interval::Interval;
use crate::problem::{Lang, Problem, Scene, Sight};
use crate::solve::Formulas;
use crate::solve::camera::CameraRay;
use crate::solve::scene::{SceneError, solve_scene_with};
use crate::solve::shading::{Channel, LightShading, Shading};

use super::{
    Caught, Input, Num, ProblemVectors, Value, Vector, VectorsError, Widths, catches_of, f3,
    mesh_vectors, radians, tolerance, width,
};

/// The vectors of a scene's camera and of its visible hit's shading.
#[derive(Clone, Debug, PartialEq, serde::Serialize, schemars::JsonSchema)]
pub struct SceneVectors {
    /// The scene's name: the example's or the file's.
    pub name: String,
    /// Its title in the run's language, when the file gives one.
    pub title: Option<String>,
    /// The degenerate case a random scene was drawn as (`total internal reflection`).
    pub case: Option<String>,
    /// The vectors: the camera's, then each light's lighting, the reflected and refracted
    /// directions and Schlick's reflectance at the visible hit.
    pub vectors: Vec<Vector>,
    /// What has no vector, and why, in the run's language.
    pub left_out: Vec<String>,
}

/// The scene's vectors: each object's on the world ray (a mesh's, its hit triangle's: left out when the ray misses it), then the
/// camera's and the shading's.
pub fn scene_vectors(
    scene: &Scene,
    name: &str,
    lang: Lang,
) -> Result<(Vec<ProblemVectors>, SceneVectors), SceneError> {
    let exact = solve_scene_with::<Exact>(scene, Formulas::Textbook)?;
    let twin = solve_scene_with::<Interval<f64>>(scene, Formulas::Textbook).ok();
    let t = crate::document::strings(lang, None).unwrap_or_default();
    let say = |key: &str| crate::class::catalogue::get(&t, key);
    let mut left_out = Vec::new();
    let ray = crate::problem::Ray {
        origin: exact.ray_origin.to_array(),
        direction: exact.ray_direction.to_array(),
    };
    let mut problems = Vec::new();
    for (k, object) in scene.objects.iter().enumerate() {
        let problem = Problem {
            title: None,
            statement: None,
            lang: scene.lang,
            object: object.clone(),
            ray: ray.clone(),
            ray_place: None,
            unlit_material: false,
            far: Default::default(),
            read_in_f64: None,
        };
        let object_name = say("vectors_scene_object").replace("{n}", &(k + 1).to_string());
        match mesh_vectors(&problem, &format!("{name}, {object_name}"), lang) {
            Ok(v) => problems.push(v),
            Err(VectorsError::Mesh | VectorsError::MeshMissed) => {
                left_out.push(say("vectors_left_out_mesh").replace("{object}", &object_name))
            }
            Err(VectorsError::Angle(a)) => left_out.push(
                say("vectors_left_out_angle")
                    .replace("{object}", &object_name)
                    .replace("{angle}", &a),
            ),
            Err(VectorsError::Solve(error)) => {
                return Err(SceneError {
                    object: Some(k),
                    error,
                });
            }
        }
    }
    let mut vectors = Vec::new();
    if let (Sight::Camera(camera), Some(c)) = (&scene.sight, &exact.camera) {
        match radians(&camera.fov) {
            Ok(fov) => camera_vectors(
                camera,
                c,
                twin.as_ref().and_then(|s| s.camera.as_ref()),
                fov,
                &t,
                &mut vectors,
            ),
            Err(_) => left_out.push(say("vectors_left_out_fov")),
        }
    }
    if let Some(sh) = &exact.shading {
        let twin = twin
            .as_ref()
            .and_then(|s| s.shading.as_ref())
            .filter(|s| s.object == sh.object && s.lights.len() == sh.lights.len());
        shading_vectors(scene, sh, twin, &t, &mut vectors, &mut left_out);
    }
    Ok((
        problems,
        SceneVectors {
            name: name.to_owned(),
            title: scene
                .title
                .as_ref()
                .map(|x| x.in_lang_or_any(lang).to_owned()),
            case: None,
            vectors,
            left_out,
        },
    ))
}

fn number(name: &'static str, x: &Exact) -> Input {
    Input {
        name,
        value: Value::Number { x: Num::of(x) },
    }
}

fn point(name: &'static str, v: &Vec3<Exact>) -> Input {
    Input {
        name,
        value: Value::Point { xyz: Num::three(v) },
    }
}

fn vector(name: &'static str, v: &Vec3<Exact>) -> Input {
    Input {
        name,
        value: Value::Vector { xyz: Num::three(v) },
    }
}

/// How a slip's values compare with the expected ones: caught (past twice the tolerance),
/// undecided (within a factor of two of it either way: rounding may decide), or not.
fn sort_slips(
    slips: Vec<(Caught, Option<Vec<f64>>)>,
    expected: Option<&[f64]>,
    tol: f64,
) -> (Vec<Caught>, Vec<Caught>) {
    let (mut caught, mut undecided) = (Vec::new(), Vec::new());
    for (mistake, got) in slips {
        let gap = match (&got, expected) {
            (Some(g), Some(e)) if g.len() == e.len() => g
                .iter()
                .zip(e)
                .map(|(a, b)| (a - b).abs())
                .fold(
                    0f64,
                    |m, d| if d.is_nan() { f64::INFINITY } else { m.max(d) },
                ),
            (None, None) => 0.0,
            _ => f64::INFINITY,
        };
        if gap > 2.0 * tol {
            caught.push(mistake);
        } else if gap > tol / 2.0 {
            undecided.push(mistake);
        }
    }
    (caught, undecided)
}

// ------------------------------------------------------------------ the camera

/// Half the image plane's width and height in f64: the field of view across the longer
/// side, or with `fov_shorter_side` across the shorter one (the longer then the aspect
/// times longer).
fn halves(size: [u32; 2], half_view: f64, slip: Option<ImageMistake>) -> (f64, f64) {
    let aspect = f64::from(size[0]) / f64::from(size[1]);
    let longer_across = size[0] >= size[1];
    match (slip == Some(ImageMistake::FovShorterSide), longer_across) {
        (false, true) | (true, false) => (half_view, half_view / aspect),
        (false, false) | (true, true) => (half_view * aspect, half_view),
    }
}

/// The book's camera in f64, with a slip: half the image's width and height, the pixel's
/// size, and the ray through the pixel's centre (its corner with `pixel_corner`).
fn ray_for_pixel_f64(
    size: [u32; 2],
    half_view: f64,
    view_inverse: &[[f64; 4]; 4],
    pixel: [u32; 2],
    slip: Option<ImageMistake>,
) -> Vec<f64> {
    let (half_width, half_height) = halves(size, half_view, slip);
    let pixel_size = 2.0 * half_width / f64::from(size[0]);
    let within = if slip == Some(ImageMistake::PixelCorner) {
        0.0
    } else {
        0.5
    };
    let x = half_width - (f64::from(pixel[0]) + within) * pixel_size;
    let y = half_height - (f64::from(pixel[1]) + within) * pixel_size;
    let apply = |p: [f64; 4]| -> [f64; 3] {
        std::array::from_fn(|i| (0..4).map(|j| view_inverse[i][j] * p[j]).sum())
    };
    let at = apply([x, y, -1.0, 1.0]);
    let origin = apply([0.0, 0.0, 0.0, 1.0]);
    let d: [f64; 3] = std::array::from_fn(|i| at[i] - origin[i]);
    let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    let mut out = origin.to_vec();
    out.extend(d.iter().map(|c| c / n));
    out
}

fn camera_vectors(
    camera: &crate::problem::Camera,
    c: &CameraRay<Exact>,
    twin: Option<&CameraRay<Interval<f64>>>,
    fov: Num,
    t: &crate::document::Strings,
    out: &mut Vec<Vector>,
) {
    let [w, h] = camera.size;
    let size_inputs = || {
        vec![
            number("hsize", &Exact::from(i64::from(w))),
            number("vsize", &Exact::from(i64::from(h))),
            Input {
                name: "field_of_view",
                value: Value::Number { x: fov.clone() },
            },
        ]
    };
    let size = c.pixel_size.to_f64();
    let tol = tolerance(&[size], twin.map(|c| vec![width(&c.pixel_size)]));
    let (half_width, _) = halves(
        camera.size,
        c.half_view.to_f64(),
        Some(ImageMistake::FovShorterSide),
    );
    let (caught, undecided) = sort_slips(
        vec![(
            Caught::Image(ImageMistake::FovShorterSide),
            Some(vec![2.0 * half_width / f64::from(w)]),
        )],
        Some(&[size]),
        tol,
    );
    out.push(Vector {
        id: "pixel_size",
        call: "c.pixel_size".to_owned(),
        inputs: size_inputs(),
        expected: Value::Number {
            x: Num::of(&c.pixel_size),
        },
        tolerance: tol,
        catches: catches_of(caught, t),
        undecided: catches_of(undecided, t),
    });

    // view_transform: the left normalised, as raysteps renders (the book's leaves it of
    // length sin(forward, up), the image mistake `book_left`).
    let view: Vec<f64> = c.view.rows.iter().flatten().map(Exact::to_f64).collect();
    let tol = tolerance(
        &view,
        twin.map(|c| c.view.rows.iter().flatten().map(width).collect()),
    );
    let book = c.book.as_ref().map(|b| {
        b.view
            .rows
            .iter()
            .flatten()
            .map(Exact::to_f64)
            .collect::<Vec<_>>()
    });
    // The product in the other order: the translation first, then the orientation.
    let reversed: Vec<f64> = c
        .translation
        .mul(&c.orientation)
        .rows
        .iter()
        .flatten()
        .map(Exact::to_f64)
        .collect();
    let mut slips = vec![(Caught::Step(Mistake::WrongOrder), Some(reversed))];
    slips.extend(book.map(|b| (Caught::Image(ImageMistake::BookLeft), Some(b))));
    let (caught, undecided) = sort_slips(slips, Some(&view), tol);
    out.push(Vector {
        id: "view_transform",
        call: "view_transform(from, to, up)".to_owned(),
        inputs: vec![
            point("from", &crate::solve::vec3(&camera.from)),
            point("to", &crate::solve::vec3(&camera.to)),
            vector("up", &crate::solve::vec3(&camera.up)),
        ],
        expected: Value::Matrix {
            rows: Num::rows(&c.view),
        },
        tolerance: tol,
        catches: catches_of(caught, t),
        undecided: catches_of(undecided, t),
    });

    // ray_for_pixel, the camera's transform given (the normalised view).
    let mut ray: Vec<f64> = f3(&c.origin).to_vec();
    ray.extend(f3(&c.direction));
    let tol = tolerance(
        &ray,
        twin.map(|c| {
            let mut w = Widths::of_vec(&c.origin);
            w.extend(Widths::of_vec(&c.direction));
            w
        }),
    );
    let inverse: [[f64; 4]; 4] =
        std::array::from_fn(|i| std::array::from_fn(|j| c.view_inverse.rows[i][j].to_f64()));
    let half_view = c.half_view.to_f64();
    let slips = [ImageMistake::PixelCorner, ImageMistake::FovShorterSide]
        .into_iter()
        .map(|m| {
            (
                Caught::Image(m),
                Some(ray_for_pixel_f64(
                    camera.size,
                    half_view,
                    &inverse,
                    camera.pixel,
                    Some(m),
                )),
            )
        })
        .collect();
    let (caught, undecided) = sort_slips(slips, Some(&ray), tol);
    let mut inputs = size_inputs();
    inputs.push(Input {
        name: "transform",
        value: Value::Matrix {
            rows: Num::rows(&c.view),
        },
    });
    inputs.push(number("px", &Exact::from(i64::from(camera.pixel[0]))));
    inputs.push(number("py", &Exact::from(i64::from(camera.pixel[1]))));
    out.push(Vector {
        id: "ray_for_pixel",
        call: "ray_for_pixel(c, px, py)".to_owned(),
        inputs,
        expected: Value::Ray {
            origin: Num::three(&c.origin),
            direction: Num::three(&c.direction),
        },
        tolerance: tol,
        catches: catches_of(caught, t),
        undecided: catches_of(undecided, t),
    });
}

// ------------------------------------------------------------------ the shading

/// The book's lighting in f64 on the vector's inputs, with a slip.
struct Lighting {
    colour: [f64; 3],
    ambient: f64,
    diffuse: f64,
    specular: f64,
    shininess: i32,
    position: [f64; 3],
    intensity: [f64; 3],
    point: [f64; 3],
    eyev: [f64; 3],
    normalv: [f64; 3],
    in_shadow: bool,
}

fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn reflect_f64(v: &[f64; 3], n: &[f64; 3]) -> [f64; 3] {
    let k = 2.0 * dot(v, n);
    std::array::from_fn(|i| v[i] - n[i] * k)
}

impl Lighting {
    fn colour(&self, slip: Option<Mistake>) -> Vec<f64> {
        let effective: [f64; 3] = std::array::from_fn(|k| self.colour[k] * self.intensity[k]);
        let raw: [f64; 3] = std::array::from_fn(|i| self.position[i] - self.point[i]);
        let lightv = if slip == Some(Mistake::LightvNotNormalised) {
            raw
        } else {
            let n = dot(&raw, &raw).sqrt();
            raw.map(|c| c / n)
        };
        let ambient = if slip == Some(Mistake::AmbientForgotten) {
            0.0
        } else {
            self.ambient
        };
        let mut out: Vec<f64> = effective.iter().map(|e| e * ambient).collect();
        let light_dot_normal = dot(&lightv, &self.normalv);
        if self.in_shadow || light_dot_normal <= 0.0 {
            return out;
        }
        let reflectv = if slip == Some(Mistake::ReflectedLightv) {
            reflect_f64(&lightv, &self.normalv)
        } else {
            reflect_f64(&lightv.map(|c| -c), &self.normalv)
        };
        let reflect_dot_eye = dot(&reflectv, &self.eyev);
        let power = if reflect_dot_eye > 0.0 {
            reflect_dot_eye.powi(self.shininess)
        } else {
            0.0
        };
        for k in 0..3 {
            out[k] += effective[k] * self.diffuse * light_dot_normal
                + self.intensity[k] * self.specular * power;
        }
        out
    }
}

/// A channel as a number: exact where no highlight reaches it; else the exact sum of its
/// exact part and of specular × intensity × (reflect·eye)^shininess, as SymPy reads it,
/// and the value of its enclosure.
fn channel(c: &Channel<Exact>, coefficient: &Exact, base: Option<&Exact>, shininess: u32) -> Num {
    match base {
        Some(base) if !c.is_exact() => {
            let head = if c.exact.is_zero() {
                String::new()
            } else {
                format!("{} + ", c.exact.to_plain())
            };
            Num {
                exact: format!(
                    "{head}{}*({})**{shininess}",
                    coefficient.to_plain(),
                    base.to_plain()
                ),
                value: c.value(),
            }
        }
        _ => Num::of(&c.exact),
    }
}

fn channel_width(c: &Channel<Interval<f64>>) -> f64 {
    let (lo, hi) = c.bounds();
    hi - lo
}

fn lighting_vector(
    scene: &Scene,
    sh: &Shading<Exact>,
    ls: &LightShading<Exact>,
    twin: Option<&LightShading<Interval<f64>>>,
    t: &crate::document::Strings,
) -> Option<Vector> {
    let material = &scene.objects[sh.object].material;
    let shininess = sh.shininess;
    let expected: Vec<Num> = (0..3)
        .map(|k| {
            let coefficient = material.specular.clone() * &ls.intensity[k];
            channel(
                &ls.total[k],
                &coefficient,
                ls.reflect_dot_eye.as_ref(),
                shininess,
            )
        })
        .collect();
    let values: Vec<f64> = expected.iter().map(|n| n.value).collect();
    let tol = tolerance(
        &values,
        twin.map(|l| l.total.iter().map(channel_width).collect()),
    );
    // A light that grazes the surface, or whose ℓ·n f64 cannot sign, takes a branch f64
    // decides: no vector.
    let ldn = ls.light_dot_normal.to_f64();
    let ldn_tol = tolerance(&[ldn], twin.map(|l| vec![width(&l.light_dot_normal)]));
    if !ls.shadowed && (ls.light_dot_normal.is_zero() || ldn.abs() <= ldn_tol) {
        return None;
    }
    let e3 = |x: &[Exact; 3]| x.clone().map(|c| c.to_f64());
    let inputs_f64 = Lighting {
        colour: e3(&material.colour),
        ambient: material.ambient.to_f64(),
        diffuse: material.diffuse.to_f64(),
        specular: material.specular.to_f64(),
        shininess: shininess as i32,
        position: f3(&ls.position),
        intensity: e3(&ls.intensity),
        point: f3(&sh.point),
        eyev: f3(&sh.eyev),
        normalv: f3(&sh.normalv),
        in_shadow: ls.shadowed,
    };
    let slips = [
        Mistake::AmbientForgotten,
        Mistake::LightvNotNormalised,
        Mistake::ReflectedLightv,
    ]
    .into_iter()
    .map(|m| (Caught::Step(m), Some(inputs_f64.colour(Some(m)))))
    .collect();
    let (caught, undecided) = sort_slips(slips, Some(&values), tol);
    let colour = |name, c: &[Exact; 3]| Input {
        name,
        value: Value::Colour {
            rgb: c.iter().map(Num::of).collect(),
        },
    };
    Some(Vector {
        id: "lighting",
        call: "lighting(m, light, position, eyev, normalv, in_shadow)".to_owned(),
        inputs: vec![
            colour("colour", &material.colour),
            number("ambient", &material.ambient),
            number("diffuse", &material.diffuse),
            number("specular", &material.specular),
            number("shininess", &Exact::from(i64::from(shininess))),
            point("light_position", &ls.position),
            colour("intensity", &ls.intensity),
            point("position", &sh.point),
            vector("eyev", &sh.eyev),
            vector("normalv", &sh.normalv),
            Input {
                name: "in_shadow",
                value: Value::Flag { value: ls.shadowed },
            },
        ],
        expected: Value::Colour { rgb: expected },
        tolerance: tol,
        catches: catches_of(caught, t),
        undecided: catches_of(undecided, t),
    })
}

/// The refracted direction in f64 as refracted_color computes it, none under total
/// internal reflection.
fn refract_f64(eyev: &[f64; 3], normalv: &[f64; 3], n1: f64, n2: f64) -> Option<Vec<f64>> {
    let n_ratio = n1 / n2;
    let cos_i = dot(eyev, normalv);
    let sin2_t = n_ratio * n_ratio * (1.0 - cos_i * cos_i);
    if sin2_t > 1.0 {
        return None;
    }
    let cos_t = (1.0 - sin2_t).sqrt();
    Some(
        (0..3)
            .map(|i| normalv[i] * (n_ratio * cos_i - cos_t) - eyev[i] * n_ratio)
            .collect(),
    )
}

/// Schlick's reflectance in f64, as the book computes it.
fn schlick_f64(eyev: &[f64; 3], normalv: &[f64; 3], n1: f64, n2: f64) -> f64 {
    let mut cos = dot(eyev, normalv);
    if n1 > n2 {
        let n = n1 / n2;
        let sin2_t = n * n * (1.0 - cos * cos);
        if sin2_t > 1.0 {
            return 1.0;
        }
        cos = (1.0 - sin2_t).sqrt();
    }
    let r0 = ((n1 - n2) / (n1 + n2)).powi(2);
    r0 + (1.0 - r0) * (1.0 - cos).powi(5)
}

fn shading_vectors(
    scene: &Scene,
    sh: &Shading<Exact>,
    twin: Option<&Shading<Interval<f64>>>,
    t: &crate::document::Strings,
    out: &mut Vec<Vector>,
    left_out: &mut Vec<String>,
) {
    let say = |key: &str| crate::class::catalogue::get(t, key);
    for (k, ls) in sh.lights.iter().enumerate() {
        match lighting_vector(scene, sh, ls, twin.map(|s| &s.lights[k]), t) {
            Some(v) => out.push(v),
            None => {
                left_out.push(say("vectors_left_out_grazing").replace("{n}", &(k + 1).to_string()))
            }
        }
    }
    let (eyev, normalv) = (f3(&sh.eyev), f3(&sh.normalv));
    if let Some(r) = &sh.reflected {
        // reflect(d, normalv), d the ray's unit direction: −eyev.
        let d = Vec3::<Exact>::zero().sub(&sh.eyev);
        let values = f3(&r.direction).to_vec();
        out.push(Vector {
            id: "reflect",
            call: "reflect(v, n)".to_owned(),
            inputs: vec![vector("v", &d), vector("n", &sh.normalv)],
            expected: Value::Vector {
                xyz: Num::three(&r.direction),
            },
            tolerance: tolerance(
                &values,
                twin.and_then(|s| s.reflected.as_ref())
                    .map(|r| Widths::of_vec(&r.direction)),
            ),
            catches: Vec::new(),
            undecided: Vec::new(),
        });
    }
    let (n1, n2) = (&sh.media.n1, &sh.media.n2);
    // sin²θt within rounding of 1: whether the light is totally reflected is f64's to say.
    let critical = sh
        .refracted
        .as_ref()
        .is_some_and(|rf| (rf.sin2_t.to_f64() - 1.0).abs() <= 1e-9);
    let indices = || {
        vec![
            vector("eyev", &sh.eyev),
            vector("normalv", &sh.normalv),
            number("n1", n1),
            number("n2", n2),
        ]
    };
    if let Some(rf) = &sh.refracted {
        // At the limit of total internal reflection f64 decides: no vector.
        if critical {
            left_out.push(say("vectors_left_out_critical"));
        } else {
            let twin_dir = twin
                .and_then(|s| s.refracted.as_ref())
                .and_then(|r| r.ray.as_ref())
                .map(|r| Widths::of_vec(&r.direction));
            let (expected, values) = match &rf.ray {
                Some(r) => (
                    Value::Vector {
                        xyz: Num::three(&r.direction),
                    },
                    Some(f3(&r.direction).to_vec()),
                ),
                None => (Value::Nothing {}, None),
            };
            let tol = match &values {
                Some(v) => tolerance(v, twin_dir),
                None => tolerance(&[1.0], None),
            };
            let slip = refract_f64(&eyev, &normalv, n2.to_f64(), n1.to_f64());
            let (caught, undecided) = sort_slips(
                vec![(Caught::Step(Mistake::IndicesInverted), slip)],
                values.as_deref(),
                tol,
            );
            out.push(Vector {
                id: "refracted_direction",
                call: "refracted_direction(eyev, normalv, n1, n2)".to_owned(),
                inputs: indices(),
                expected,
                tolerance: tol,
                catches: catches_of(caught, t),
                undecided: catches_of(undecided, t),
            });
        }
    }
    if let Some(s) = sh.schlick.as_ref().filter(|_| !critical) {
        let value = s.reflectance.to_f64();
        let tol = tolerance(
            &[value],
            twin.and_then(|s| s.schlick.as_ref())
                .map(|s| vec![width(&s.reflectance)]),
        );
        let slip = schlick_f64(&eyev, &normalv, n2.to_f64(), n1.to_f64());
        let (caught, undecided) = sort_slips(
            vec![(Caught::Step(Mistake::IndicesInverted), Some(vec![slip]))],
            Some(&[value]),
            tol,
        );
        out.push(Vector {
            id: "schlick",
            call: "schlick(comps)".to_owned(),
            inputs: indices(),
            expected: Value::Number {
                x: Num::of(&s.reflectance),
            },
            tolerance: tol,
            catches: catches_of(caught, t),
            undecided: catches_of(undecided, t),
        });
    }
}
