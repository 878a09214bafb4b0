//! A scene's view and JSON: what its templates receive (the camera's steps, each object's
//! section, the visible hit, the shading and its bounces, shown in the document's words and
//! numbers) and the scene contract of `--format json` ([`SceneJson`]). It builds them from
//! a solved scene and knows no backend: the pipeline in `document::scene` chooses the
//! format and renders.

use serde::Serialize;

use crate::document::boxes::{GroupSection, GroupShown, group_name};
use crate::document::templates::Strings;
use crate::document::view::{
    DisplayPolicy, HeadView, NumberView, RayView, Shown, SolutionJson, VectorShown, mat_view,
    vec_view,
};
use crate::exact::Exact;
use crate::geometry::linalg::Vec3;
use crate::geometry::scalar::Scalar;
use crate::interval::WideInterval;
use crate::problem::{Scene, Sight};
use crate::solve::camera::CameraRay;
use crate::solve::scene::{HitRef, SceneSolution};
use crate::solve::shading::{Channel, Refraction, Shading};

/// The camera's steps as the correction shows them.
/// The book's view matrix, shown beside the normalised one when its left is not a unit
/// vector.
#[derive(Clone, Debug, Serialize)]
pub struct BookShown {
    pub left: VectorShown,
    pub true_up: VectorShown,
    pub view_eq: String,
}

#[derive(Clone, Debug, Serialize)]
pub struct CameraShown {
    pub from: VectorShown,
    pub to: VectorShown,
    pub up_given: VectorShown,
    /// The field of view and its half, in degrees (LaTeX).
    pub fov: String,
    pub half_fov: String,
    /// The image's size and the pixel, as the sentences and formulas write them.
    pub width: String,
    pub height: String,
    pub column: String,
    pub row: String,
    pub forward_raw: VectorShown,
    pub forward: VectorShown,
    pub up: VectorShown,
    pub left: VectorShown,
    pub true_up: VectorShown,
    pub orientation: String,
    pub translation: String,
    pub view_eq: String,
    pub view_inverse_eq: String,
    /// |f × û|², the book's left's length squared.
    pub left_length2: Shown,
    /// The book's left f × û, its vertical and its view matrix, when |f × û| ≠ 1 (the book
    /// does not normalise its left).
    pub book: Option<BookShown>,
    pub inverse_checks: bool,
    pub half_view: Shown,
    pub aspect: Shown,
    /// width ≥ height: the field of view is across the width.
    pub wide: bool,
    pub half_width: Shown,
    pub half_height: Shown,
    pub pixel_size: Shown,
    pub pixel_camera: VectorShown,
    pub pixel_world: VectorShown,
    pub origin: VectorShown,
    pub direction_raw: VectorShown,
    pub direction: VectorShown,
    /// Between a tuple's coordinates in the document's language.
    pub sep: &'static str,
}

/// One object of the scene as the document shows it.
#[derive(Clone, Debug, Serialize)]
pub struct ObjectShown {
    /// 1, 2, …: the object's place in the scene.
    pub number: String,
    /// Its name, escaped for the format: as the file gives it, or "objet 2".
    pub name: String,
    /// The same for an HTML summary, escaped for HTML.
    pub summary: String,
    pub named: bool,
    pub shape: &'static str,
    /// The generated sentence that states the shape, and its placement.
    pub statement: String,
    pub placement: Vec<String>,
    /// Its whole correction (parts a, b, c), in the document's format.
    pub section: String,
    pub hit_count: usize,
    /// Its material, stated in a lit scene.
    pub material: Option<MaterialShown>,
    /// The groups it is in, innermost first, each with its own placement: applied after
    /// the object's, in this order.
    pub groups: Vec<GroupShown>,
    /// Their names, innermost first, joined as the sentence says them ("côté, in hexagone").
    pub group_path: String,
}

/// A material as the statement gives it (LaTeX).
#[derive(Clone, Debug, Serialize)]
pub struct MaterialShown {
    pub colour: String,
    pub ambient: String,
    pub diffuse: String,
    pub specular: String,
    pub shininess: String,
    /// The reflectivity, when the material reflects.
    pub reflective: Option<String>,
    /// The transparency, when the material lets light through.
    pub transparency: Option<String>,
    /// The refractive index, when the material is transparent or its index is not 1.
    pub refractive_index: Option<String>,
}

/// A light as the statement gives it (LaTeX).
#[derive(Clone, Debug, Serialize)]
pub struct LightGiven {
    pub number: String,
    pub position: String,
    pub intensity: String,
}

/// One row of the table of every t.
#[derive(Clone, Debug, Serialize)]
pub struct OrderShown {
    pub object: usize,
    pub name: String,
    /// "2. sphère B" for a named object, "objet 2" for another: the object in a table.
    pub label: String,
    pub face: Option<String>,
    pub t: Shown,
    pub positive: bool,
    pub visible: bool,
    /// Another object's hit at exactly the visible t.
    pub tie: bool,
}

/// The visible hit.
#[derive(Clone, Debug, Serialize)]
pub struct VisibleShown {
    pub object: usize,
    pub name: String,
    pub label: String,
    /// "l'objet 2 (petite sphère)", "l'objet 2": the object in a sentence.
    pub called: String,
    pub face: Option<String>,
    pub t: Shown,
    pub point_world: VectorShown,
    pub normal_world: VectorShown,
    /// The surface has a normal there (not a cone's apex): the point can be shaded.
    pub has_normal: bool,
}

/// One colour, per channel: exact where no highlight reaches it, else a decimal of its
/// rigorous enclosure; and its 8-bit RGB.
#[derive(Clone, Debug, Serialize)]
pub struct ColourShown {
    /// `\left(r ;\; g ;\; b\right)` in the document's numbers.
    pub tex: String,
    /// Every channel is exact.
    pub exact: bool,
    /// Each channel × 255, rounded and clamped to 0 … 255.
    pub rgb8: [u8; 3],
    /// `#rrggbb`.
    pub hex: String,
}

/// One object the shadow ray's line meets.
#[derive(Clone, Debug, Serialize)]
pub struct ShadowShown {
    pub label: String,
    /// Its values of s, in LaTeX, ascending.
    pub s: Vec<String>,
    pub blocking: bool,
}

/// One light's part of the colour, as the correction shows it.
#[derive(Clone, Debug, Serialize)]
pub struct LightShown {
    pub number: String,
    pub position: VectorShown,
    pub intensity: VectorShown,
    /// The shadow ray's origin, in a float mode (the point moved off the surface).
    pub origin: VectorShown,
    pub to_light: VectorShown,
    pub shadow: Vec<ShadowShown>,
    /// Each group whose box the shadow ray's line misses, in a sentence.
    pub culled: Vec<String>,
    pub shadowed: bool,
    /// The first object standing between the point and the light, in a sentence.
    pub blocker: Option<String>,
    pub effective: VectorShown,
    pub ambient: VectorShown,
    pub lightv: VectorShown,
    pub light_dot_normal: Shown,
    /// light·normal < 0: the light is behind the surface.
    pub behind: bool,
    /// light·normal = 0: the light lies in the surface's tangent plane and grazes it.
    pub grazing: bool,
    pub diffuse: VectorShown,
    pub reflectv: Option<VectorShown>,
    pub reflect_dot_eye: Option<Shown>,
    /// reflect·eye > 0: a highlight, (reflect·eye)^shininess.
    pub highlight: bool,
    /// The power's enclosure's decimal.
    pub power: Option<String>,
    /// The power's exact form, (exact r·e)^shininess, when r·e has a short exact form.
    pub power_form: Option<String>,
    pub specular: ColourShown,
    pub total: ColourShown,
}

/// The illumination at the visible point.
#[derive(Clone, Debug, Serialize)]
pub struct ShadingShown {
    pub point: VectorShown,
    /// In a float mode, how far the secondary rays start off the surface (a decimal).
    pub offset: Option<String>,
    pub eyev: VectorShown,
    pub normal: VectorShown,
    /// The ray meets the surface from behind: the normal is turned.
    pub inside: bool,
    /// The surface bounds a solid: met from behind, the ray is inside it; else it meets
    /// the back face of a surface with no inside.
    pub solid: bool,
    pub normalv: VectorShown,
    pub shininess: String,
    pub lights: Vec<LightShown>,
    /// The sum over the lights.
    pub surface: ColourShown,
    /// What the surface reflects, when it does.
    pub reflect: Option<ReflectShown>,
    /// What the surface lets through, when it does.
    pub refract: Option<RefractShown>,
    /// Schlick's reflectance, when the surface both reflects and refracts.
    pub schlick: Option<SchlickShown>,
    /// surface + reflected + refracted (weighed by Schlick's R when both).
    pub colour: ColourShown,
}

/// A transparent surface's refraction, as one bounce shows it.
#[derive(Clone, Debug, Serialize)]
pub struct RefractShown {
    pub transparency: Shown,
    /// The media left and entered, in words.
    pub left: String,
    pub entered: String,
    pub n1: Shown,
    pub n2: Shown,
    pub n_ratio: Shown,
    pub cos_i: Shown,
    pub sin2_t: Shown,
    /// θi in degrees, a decimal.
    pub theta_i: String,
    pub total: bool,
    /// arcsin(n2/n1) in degrees, when n1 > n2.
    pub critical: Option<String>,
    pub cos_t: Option<Shown>,
    /// θt in degrees, when there is a refracted ray.
    pub theta_t: Option<String>,
    /// n1 sin θi = n2 sin θt, a decimal.
    pub snell: Option<String>,
    pub direction: Option<VectorShown>,
    /// The refracted ray is followed (there is one and the depth was not spent).
    pub followed: bool,
    /// The bounce that works what the refracted ray sees.
    pub next: String,
    /// transparency × the colour the refracted ray sees.
    pub colour: ColourShown,
}

/// Schlick's reflectance, as the correction shows it.
#[derive(Clone, Debug, Serialize)]
pub struct SchlickShown {
    pub r0: Shown,
    /// The cosine used (none under total internal reflection, R = 1).
    pub cos: Option<Shown>,
    /// The cosine is cos θt (n1 > n2).
    pub uses_cos_t: bool,
    pub reflectance: Shown,
    pub rest: Shown,
}

/// A reflective surface's reflection, as one bounce shows it.
#[derive(Clone, Debug, Serialize)]
pub struct ReflectShown {
    pub reflective: Shown,
    /// The reflected ray is followed (the depth was not spent).
    pub followed: bool,
    /// The bounce that works what the reflected ray sees.
    pub next: String,
    /// reflective × the colour the reflected ray sees.
    pub colour: ColourShown,
}

/// A reflected or refracted ray, as the next bounce shows it: its direction, every object
/// its line meets, the one seen.
#[derive(Clone, Debug, Serialize)]
pub struct ReflectedRayShown {
    /// `reflected` or `refracted`.
    pub kind: &'static str,
    /// The bounce whose surface it leaves.
    pub from: String,
    /// In a float mode, how far off that surface it starts (a decimal).
    pub offset: Option<String>,
    pub direction: VectorShown,
    pub hits: Vec<ShadowShown>,
    /// The object seen, in a sentence, and its t; none: the reflected ray sees nothing.
    pub seen: Option<String>,
    pub t: Option<Shown>,
}

/// One point where the colour is worked: the visible point (bounce 0), then each point
/// a reflected or refracted ray sees, depth first (a surface's reflected ray and what
/// follows it before its refracted ray).
#[derive(Clone, Debug, Serialize)]
pub struct BounceShown {
    pub number: String,
    /// The ray that reached this point (none for the visible point).
    pub ray: Option<ReflectedRayShown>,
    /// The point's shading; none when the reflected ray sees nothing.
    pub sh: Option<ShadingShown>,
}

/// Everything the scene templates receive (besides `t`).
#[derive(Clone, Debug, Serialize)]
pub struct SceneView {
    #[serde(flatten)]
    pub head: HeadView,
    /// Which part a template renders: `all`, or `head` and `tail` around the objects when
    /// a backend places the objects itself (HTML).
    pub part: &'static str,
    pub camera: Option<CameraShown>,
    pub ray_origin: VectorShown,
    pub ray_direction: VectorShown,
    pub ray_origin_ijk: String,
    pub ray_direction_ijk: String,
    /// Each group's box and its test, depth first (empty without groups).
    pub groups: Vec<GroupSection>,
    /// The boxes' outcome in words, a sentence each.
    pub groups_summary: Vec<String>,
    pub objects: Vec<ObjectShown>,
    /// How many objects, for the sentences.
    pub count: String,
    pub order: Vec<OrderShown>,
    /// Some hit lies on a named face (the table gets a face column).
    pub faces: bool,
    pub first_hit: Option<VisibleShown>,
    /// The names of the objects tied with the visible one.
    pub ties: Vec<String>,
    /// Some hit has t ≤ 0 (then the table says such hits are behind the ray).
    pub behind: bool,
    /// The scene has lights: the correction goes on to the colour.
    pub lit: bool,
    pub shading: Option<ShadingShown>,
    /// The visible point's shading, then each point its reflections see.
    pub bounces: Vec<BounceShown>,
    /// Whether a reflected and whether a refracted ray is followed (the figure draws them,
    /// its caption names them).
    pub reflected_followed: bool,
    pub refracted_followed: bool,
    /// The lights, as the statement gives them.
    pub lights_given: Vec<LightGiven>,
    /// The camera's image worked pixel by pixel (`solve --pixels`).
    pub pixels: Option<PixelsShown>,
}

/// The scene JSON, a contract with test suites: `precision`, `ray`, `camera` (null for a
/// given ray), `objects` (each with `name`, `shape` and the one-object JSON's keys), and
/// `first_hit` = `{"object": i, "hit": j}` (j indexes that object's `hits`) or null,
/// `ties` the other objects' hits at the same t.
#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct SceneJson {
    pub precision: &'static str,
    pub ray: RayView,
    pub camera: Option<CameraJson>,
    pub objects: Vec<ObjectJson>,
    /// The groups, depth first (empty without groups).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub groups: Vec<GroupJson>,
    pub first_hit: Option<HitJson>,
    pub ties: Vec<HitJson>,
    /// The colour at the visible point, in a scene with lights (absent without; null
    /// when the ray sees nothing, which is black).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shading: Option<Option<ShadingJson>>,
    /// What the document warns its reader of ([`crate::document::warnings`]).
    pub warnings: Vec<crate::document::warnings::Warning>,
    /// Every pixel of the camera's image, row by row from the top (`solve --pixels`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pixels: Option<Vec<PixelJson>>,
}

/// A colour channel in JSON: exact ones as every number, the others as their enclosure
/// with its middle as the value.
#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct ChannelJson {
    pub value: f64,
    pub exact: Option<String>,
    pub latex: String,
    /// [lo, hi], a rigorous enclosure of the channel's exact value (in f64: a lower end
    /// below f64's normal range is 0, an upper one f64's least normal value).
    pub bounds: [f64; 2],
    /// The value is not zero and lies below f64's normal range (about 2.2·10⁻³⁰⁸): `value`
    /// is 0 and `latex` its decimal (a highlight's power far below 1).
    pub below_f64: bool,
}

#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct LightJson {
    pub lightv: [NumberView; 3],
    pub shadowed: bool,
    /// The groups (indices into `groups`) whose box the shadow ray's line misses.
    pub culled_groups: Vec<usize>,
    pub ambient: [NumberView; 3],
    pub diffuse: [NumberView; 3],
    pub specular: [ChannelJson; 3],
}

#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct ShadingJson {
    pub point: [NumberView; 3],
    pub eyev: [NumberView; 3],
    pub normalv: [NumberView; 3],
    pub inside: bool,
    pub lights: Vec<LightJson>,
    /// The surface's own colour, the sum over the lights.
    pub surface: [ChannelJson; 3],
    /// The reflected ray's direction and reflective × the colour it sees, or null (the
    /// material does not reflect, or the depth is spent: the ray is not followed).
    pub reflected: Option<ReflectedJson>,
    /// The refraction's steps and transparency × the colour the refracted ray sees, or
    /// null (the material is opaque, or the depth is spent: the ray is not followed).
    pub refracted: Option<RefractedJson>,
    /// Schlick's reflectance R, when the material both reflects and refracts, or null.
    pub schlick: Option<NumberView>,
    pub colour: [ChannelJson; 3],
    /// The colour as 8-bit RGB.
    pub rgb8: [u8; 3],
}

#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct ReflectedJson {
    pub direction: [NumberView; 3],
    pub colour: [ChannelJson; 3],
}

#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct RefractedJson {
    pub n1: NumberView,
    pub n2: NumberView,
    pub cos_i: NumberView,
    pub sin2_t: NumberView,
    pub total_internal_reflection: bool,
    /// The refracted ray's unit direction, null under total internal reflection.
    pub direction: Option<[NumberView; 3]>,
    pub colour: [ChannelJson; 3],
}

pub(crate) fn channel_json<S: Scalar>(c: &Channel<S>) -> ChannelJson {
    let (lo, hi) = c.bounds();
    if c.is_exact() {
        let n = NumberView::of(&c.exact);
        return ChannelJson {
            value: n.value,
            exact: n.exact,
            latex: n.latex,
            bounds: [lo, hi],
            below_f64: false,
        };
    }
    let value = c.value();
    let wide = c.wide_bounds();
    let below_f64 = wide.below_f64();
    ChannelJson {
        value,
        exact: None,
        latex: if below_f64 {
            let policy = DisplayPolicy {
                digits: 6,
                ..DisplayPolicy::for_lang(crate::problem::Lang::En)
            };
            enclosure_tex(wide, &policy)
        } else {
            format!("{value}")
        },
        bounds: [lo, hi],
        below_f64,
    }
}

impl ShadingJson {
    /// The steps whose channels lie below f64's range, as the JSON names them.
    pub(crate) fn below_f64_steps(&self) -> Vec<String> {
        let below = |c: &[ChannelJson; 3]| c.iter().any(|c| c.below_f64);
        let mut out: Vec<String> = self
            .lights
            .iter()
            .enumerate()
            .filter(|(_, l)| below(&l.specular))
            .map(|(k, _)| format!("shading.lights[{k}].specular"))
            .collect();
        for (name, c) in [("surface", &self.surface), ("colour", &self.colour)] {
            if below(c) {
                out.push(format!("shading.{name}"));
            }
        }
        out
    }

    fn of<S: Scalar>(s: &Shading<S>) -> ShadingJson {
        let triple = |v: &[S; 3]| v.clone().map(|c| NumberView::of(&c));
        let colour: [ChannelJson; 3] = s.colour.each_ref().map(channel_json);
        ShadingJson {
            point: vec_view(&s.point),
            eyev: vec_view(&s.eyev),
            normalv: vec_view(&s.normalv),
            inside: s.inside,
            lights: s
                .lights
                .iter()
                .map(|l| LightJson {
                    lightv: vec_view(&l.lightv),
                    shadowed: l.shadowed,
                    culled_groups: l.culled.clone(),
                    ambient: triple(&l.ambient),
                    diffuse: triple(&l.diffuse),
                    specular: l.specular.each_ref().map(channel_json),
                })
                .collect(),
            rgb8: s
                .colour
                .each_ref()
                .map(|c| (c.value().clamp(0.0, 1.0) * 255.0).round() as u8),
            surface: s.surface.each_ref().map(channel_json),
            // A ray the spent depth does not follow is not there (the document says so).
            reflected: s
                .reflected
                .as_ref()
                .filter(|r| r.followed)
                .map(|r| ReflectedJson {
                    direction: vec_view(&r.direction),
                    colour: r.colour.each_ref().map(channel_json),
                }),
            refracted: s
                .refracted
                .as_ref()
                .filter(|r| r.ray.as_ref().is_none_or(|ray| ray.followed))
                .map(|r| RefractedJson {
                    n1: NumberView::of(&s.media.n1),
                    n2: NumberView::of(&s.media.n2),
                    cos_i: NumberView::of(&r.cos_i),
                    sin2_t: NumberView::of(&r.sin2_t),
                    total_internal_reflection: r.total_internal_reflection,
                    direction: r.ray.as_ref().map(|ray| vec_view(&ray.direction)),
                    colour: r.colour.each_ref().map(channel_json),
                }),
            schlick: s.schlick.as_ref().map(|r| NumberView::of(&r.reflectance)),
            colour,
        }
    }
}

#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct ObjectJson {
    pub name: String,
    /// Names from the top down, its own last (its name alone outside groups).
    pub path: Vec<String>,
    pub shape: &'static str,
    /// Its placement level by level, its own first, then each enclosing group's, innermost
    /// first (empty outside groups): `object_to_world` is the product of their matrices,
    /// the last on the left.
    pub levels: Vec<LevelJson>,
    #[serde(flatten)]
    pub solution: SolutionJson,
}

/// One level of an object's placement in the JSON output.
#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct LevelJson {
    /// The object's name for its own placement, else the group's.
    pub name: String,
    /// `object`, `group`, or `instance` (a group placing a model).
    pub kind: &'static str,
    /// The group's number in `groups` (from 0), none for the object's own placement.
    pub group: Option<usize>,
    /// M(level): the product of the level's own factors.
    pub matrix: [[NumberView; 4]; 4],
    pub inverse: [[NumberView; 4]; 4],
}

/// A group in the JSON output: its name, its path, its composed M(group→world), and the
/// objects under it.
#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct GroupJson {
    pub name: String,
    pub path: Vec<String>,
    pub object_to_world: Option<[[NumberView; 4]; 4]>,
    /// The objects under it (indices into `objects`).
    pub objects: Vec<usize>,
    /// The model it places, for an instance.
    pub model: Option<String>,
    /// Its box in its own space, `{min, max}`; null when unbounded or empty.
    pub bounding_box: Option<BoxJson>,
    /// Whether the ray meets the box (an unbounded box is met, an empty group is not).
    pub box_hit: bool,
}

/// A box's corners.
#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct BoxJson {
    pub min: [NumberView; 3],
    pub max: [NumberView; 3],
}

#[derive(Clone, Copy, Debug, Serialize, schemars::JsonSchema)]
pub struct HitJson {
    pub object: usize,
    pub hit: usize,
}

impl From<HitRef> for HitJson {
    fn from(r: HitRef) -> HitJson {
        HitJson {
            object: r.object,
            hit: r.hit,
        }
    }
}

#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct CameraJson {
    /// M(world→camera), its left normalised.
    pub view: [[NumberView; 4]; 4],
    /// The book's view_transform, whose left is not normalised; null when the two agree.
    pub view_book: Option<[[NumberView; 4]; 4]>,
    pub half_width: NumberView,
    pub half_height: NumberView,
    pub pixel_size: NumberView,
    pub ray: RayView,
}

/// An object's name as written, or the catalogue's "objet N".
pub(crate) fn plain_name(scene: &Scene, k: usize, t: &Strings) -> String {
    match &scene.objects[k].name {
        Some(name) => name.clone(),
        None => t
            .get("object_default")
            .cloned()
            .unwrap_or_default()
            .replace("NUMBER", &(k + 1).to_string()),
    }
}

impl SceneJson {
    pub fn of<S: Scalar>(scene: &Scene, s: &SceneSolution<S>, t: &Strings) -> SceneJson {
        SceneJson {
            precision: S::NAME,
            ray: RayView {
                origin: vec_view(&s.ray_origin),
                direction: vec_view(&s.ray_direction),
            },
            camera: s.camera.as_ref().map(|c| CameraJson {
                view: mat_view(&c.view),
                view_book: c.book.as_ref().map(|b| mat_view(&b.view)),
                half_width: NumberView::of(&c.half_width),
                half_height: NumberView::of(&c.half_height),
                pixel_size: NumberView::of(&c.pixel_size),
                ray: RayView {
                    origin: vec_view(&c.origin),
                    direction: vec_view(&c.direction),
                },
            }),
            objects: s
                .objects
                .iter()
                .enumerate()
                .map(|(k, o)| ObjectJson {
                    name: plain_name(scene, k, t),
                    path: scene
                        .groups_of(k)
                        .into_iter()
                        .map(|g| group_name(scene, g, t))
                        .chain([plain_name(scene, k, t)])
                        .collect(),
                    shape: o.shape.name(),
                    levels: crate::solve::groups::levels(scene, k, &o.steps)
                        .iter()
                        .map(|level| LevelJson {
                            name: level.group.map_or_else(
                                || plain_name(scene, k, t),
                                |g| group_name(scene, g, t),
                            ),
                            kind: level.kind(scene),
                            group: level.group,
                            matrix: mat_view(&level.matrices.forward),
                            inverse: mat_view(&level.matrices.inverse),
                        })
                        .collect(),
                    solution: SolutionJson::of(o),
                })
                .collect(),
            groups: (0..scene.groups.len())
                .map(|g| {
                    let group = &scene.groups[g];
                    let b = s.groups.get(g);
                    GroupJson {
                        name: group_name(scene, g, t),
                        path: group
                            .parents
                            .iter()
                            .chain([&g])
                            .map(|&p| group_name(scene, p, t))
                            .collect(),
                        // M(group→world): its placement, then its parents', innermost first.
                        object_to_world: b.map(|b| mat_view(&b.object_to_world)),
                        objects: group.leaves.clone().collect(),
                        model: group.model.clone(),
                        bounding_box: b.and_then(|b| b.bounds.as_ref()).map(|[lo, hi]| BoxJson {
                            min: vec_view(lo),
                            max: vec_view(hi),
                        }),
                        box_hit: b.is_none_or(|b| b.hit),
                    }
                })
                .collect(),
            first_hit: s.first_hit.map(HitJson::from),
            ties: s.ties.iter().copied().map(HitJson::from).collect(),
            shading: (!scene.lights.is_empty()).then(|| s.shading.as_ref().map(ShadingJson::of)),
            warnings: Vec::new(),
            pixels: None,
        }
    }
}

/// A decimal of an enclosure [lo, hi] of any magnitude, to the policy's digits (more when
/// the two ends round apart, at most 15), as LaTeX: `4{,}433 \cdot 10^{-601}`.
pub(crate) fn enclosure_tex(w: WideInterval, policy: &DisplayPolicy) -> String {
    if w.is_zero() {
        return "0".to_owned();
    }
    let (lo, hi) = (w.lo.to_exact(), w.hi.to_exact());
    let mid = (lo.clone() + &hi) * &Exact::ratio(1, 2);
    let mut digits = policy.digits;
    while digits < 15 && lo.to_decimal(digits) != hi.to_decimal(digits) {
        digits += 1;
    }
    policy.decimal_of(&mid, digits)
}

/// A colour in 8 bits, as an image has it: each channel × 255, rounded, capped at 255.
pub(crate) fn rgb8<S: Scalar>(channels: &[Channel<S>; 3]) -> [u8; 3] {
    std::array::from_fn(|k| (channels[k].value().clamp(0.0, 1.0) * 255.0).round() as u8)
}

pub(crate) fn colour_shown<S: Scalar>(
    channels: &[Channel<S>; 3],
    policy: &DisplayPolicy,
) -> ColourShown {
    let exact = channels.iter().all(Channel::is_exact);
    let items: Vec<String> = channels
        .iter()
        .map(|c| {
            if c.is_exact() {
                policy.shown(&c.exact).tex
            } else {
                enclosure_tex(c.wide_bounds(), policy)
            }
        })
        .collect();
    let rgb8 = rgb8(channels);
    ColourShown {
        tex: format!("\\left({}\\right)", items.join(policy.separator())),
        exact,
        hex: format!("#{:02x}{:02x}{:02x}", rgb8[0], rgb8[1], rgb8[2]),
        rgb8,
    }
}

/// How the correction names an object: in a table (`label`), in a sentence (`called`),
/// and the medium outside every object (`space`).
pub(crate) struct Names<'a> {
    pub(crate) label: &'a dyn Fn(usize) -> String,
    pub(crate) called: &'a dyn Fn(usize) -> String,
    /// The sentence of a group whose box a shadow ray's line misses.
    pub(crate) culled: &'a dyn Fn(usize) -> String,
    pub(crate) space: String,
}

/// An angle in degrees, as a decimal.
pub(crate) fn degrees(x: f64, policy: &DisplayPolicy) -> String {
    policy.shown(&x).tex
}

pub(crate) fn refract_shown<S: Scalar>(
    s: &Shading<S>,
    r: &Refraction<S>,
    policy: &DisplayPolicy,
    names: &Names,
) -> RefractShown {
    let medium = |o: Option<usize>| match o {
        Some(k) => (names.called)(k),
        None => names.space.clone(),
    };
    let (n1, n2) = (s.media.n1.to_f64(), s.media.n2.to_f64());
    let sin_i = (1.0 - r.cos_i.to_f64().powi(2)).max(0.0).sqrt();
    RefractShown {
        transparency: policy.shown(&r.transparency),
        left: medium(s.media.left),
        entered: medium(s.media.entered),
        n1: policy.shown(&s.media.n1),
        n2: policy.shown(&s.media.n2),
        n_ratio: policy.shown(&r.n_ratio),
        cos_i: policy.shown(&r.cos_i),
        sin2_t: policy.shown(&r.sin2_t),
        theta_i: degrees(r.incidence_deg(), policy),
        total: r.total_internal_reflection,
        critical: (s.media.n1.clone() - &s.media.n2)
            .sign()
            .is_gt()
            .then(|| degrees((n2 / n1).asin().to_degrees(), policy)),
        cos_t: r.cos_t.as_ref().map(|c| policy.shown(c)),
        theta_t: r.refraction_deg().map(|d| degrees(d, policy)),
        snell: r.cos_t.as_ref().map(|_| degrees(n1 * sin_i, policy)),
        direction: r.ray.as_ref().map(|ray| policy.vector(&ray.direction)),
        followed: r.ray.as_ref().is_some_and(|ray| ray.followed),
        next: String::new(),
        colour: colour_shown(&r.colour, policy),
    }
}

pub(crate) fn shading_shown<S: Scalar>(
    s: &Shading<S>,
    policy: &DisplayPolicy,
    names: &Names,
) -> ShadingShown {
    let (label, called, culled) = (names.label, names.called, names.culled);
    let triple = |v: &[S; 3]| policy.vector(&Vec3::new(v[0].clone(), v[1].clone(), v[2].clone()));
    ShadingShown {
        point: policy.vector(&s.point),
        offset: (!S::EXACT).then(|| policy.shown(&s.offset).tex),
        eyev: policy.vector(&s.eyev),
        normal: policy.vector(&s.normal),
        inside: s.inside,
        solid: s.solid,
        normalv: policy.vector(&s.normalv),
        shininess: s.shininess.to_string(),
        lights: s
            .lights
            .iter()
            .enumerate()
            .map(|(k, l)| LightShown {
                number: (k + 1).to_string(),
                position: policy.vector(&l.position),
                intensity: triple(&l.intensity),
                origin: policy.vector(&l.origin),
                to_light: policy.vector(&l.to_light),
                shadow: l
                    .shadow
                    .iter()
                    .map(|h| ShadowShown {
                        label: label(h.object),
                        s: h.values.iter().map(|x| policy.shown(x).tex).collect(),
                        blocking: h.kept.is_some(),
                    })
                    .collect(),
                culled: l.culled.iter().map(|&g| culled(g)).collect(),
                shadowed: l.shadowed,
                blocker: l
                    .shadow
                    .iter()
                    .find(|h| h.kept.is_some())
                    .map(|h| called(h.object)),
                effective: triple(&l.effective),
                ambient: triple(&l.ambient),
                lightv: policy.vector(&l.lightv),
                light_dot_normal: policy.shown(&l.light_dot_normal),
                behind: l.light_dot_normal.sign() == std::cmp::Ordering::Less,
                grazing: l.light_dot_normal.sign() == std::cmp::Ordering::Equal,
                diffuse: triple(&l.diffuse),
                reflectv: l.reflectv.as_ref().map(|r| policy.vector(r)),
                reflect_dot_eye: l.reflect_dot_eye.as_ref().map(|r| policy.shown(r)),
                highlight: l.power.is_some(),
                power: l.power.map(|p| enclosure_tex(p, policy)),
                power_form: l
                    .power
                    .and(l.reflect_dot_eye.as_ref())
                    .map(|r| policy.shown(r))
                    .filter(|r| r.exact)
                    .map(|r| format!("\\left({}\\right)^{{{}}}", r.tex, s.shininess)),
                specular: colour_shown(&l.specular, policy),
                total: colour_shown(&l.total, policy),
            })
            .collect(),
        surface: colour_shown(&s.surface, policy),
        reflect: s.reflected.as_ref().map(|r| ReflectShown {
            reflective: policy.shown(&r.weight),
            followed: r.followed,
            next: String::new(),
            colour: colour_shown(&r.colour, policy),
        }),
        refract: s
            .refracted
            .as_ref()
            .map(|r| refract_shown(s, r, policy, names)),
        schlick: s.schlick.as_ref().map(|sc| SchlickShown {
            r0: policy.shown(&sc.r0),
            cos: sc.cos.as_ref().map(|c| policy.shown(c)),
            uses_cos_t: (s.media.n1.clone() - &s.media.n2).sign().is_gt(),
            reflectance: policy.shown(&sc.reflectance),
            rest: policy.shown(&(S::from_i64(1) - &sc.reflectance)),
        }),
        colour: colour_shown(&s.colour, policy),
    }
}

/// The bounces from the visible point: each followed reflected or refracted ray and what
/// it sees, depth first.
pub(crate) fn bounces<S: Scalar>(
    s: &Shading<S>,
    policy: &DisplayPolicy,
    names: &Names,
) -> Vec<BounceShown> {
    let mut out = Vec::new();
    walk(s, None, policy, names, &mut out);
    out
}

pub(crate) fn walk<S: Scalar>(
    s: &Shading<S>,
    ray: Option<ReflectedRayShown>,
    policy: &DisplayPolicy,
    names: &Names,
    out: &mut Vec<BounceShown>,
) {
    let here = out.len();
    out.push(BounceShown {
        number: here.to_string(),
        ray,
        sh: Some(shading_shown(s, policy, names)),
    });
    let followed = [
        ("reflected", s.reflected.as_deref()),
        (
            "refracted",
            s.refracted.as_ref().and_then(|r| r.ray.as_ref()),
        ),
    ];
    for (kind, r) in followed {
        let Some(r) = r.filter(|r| r.followed) else {
            continue;
        };
        let next = out.len().to_string();
        if let Some(sh) = out[here].sh.as_mut() {
            match kind {
                "reflected" => sh.reflect.iter_mut().for_each(|x| x.next.clone_from(&next)),
                _ => sh.refract.iter_mut().for_each(|x| x.next.clone_from(&next)),
            }
        }
        let shown = ReflectedRayShown {
            kind,
            from: here.to_string(),
            offset: (!S::EXACT).then(|| policy.shown(&s.offset).tex),
            direction: policy.vector(&r.direction),
            hits: r
                .hits
                .iter()
                .map(|h| ShadowShown {
                    label: (names.label)(h.object),
                    s: h.values.iter().map(|x| policy.shown(x).tex).collect(),
                    blocking: r.seen.as_ref().is_some_and(|(k, _)| *k == h.object),
                })
                .collect(),
            seen: r.seen.as_ref().map(|(k, _)| (names.called)(*k)),
            t: r.seen.as_ref().map(|(_, t)| policy.shown(t)),
        };
        match &r.shading {
            Some(next) => walk(next, Some(shown), policy, names, out),
            None => out.push(BounceShown {
                number: out.len().to_string(),
                ray: Some(shown),
                sh: None,
            }),
        }
    }
}

pub(crate) fn camera_shown<S: Scalar>(
    scene: &Scene,
    c: &CameraRay<S>,
    policy: &DisplayPolicy,
) -> Option<CameraShown> {
    let Sight::Camera(given) = &scene.sight else {
        return None;
    };
    let exact3 = |v: &[Exact; 3]| policy.vector(&crate::solve::vec3::<Exact>(v));
    let half = given.fov.clone() * &Exact::from(crate::exact::Rational::new(1.into(), 2.into()));
    Some(CameraShown {
        from: exact3(&given.from),
        to: exact3(&given.to),
        up_given: exact3(&given.up),
        fov: format!("{}^\\circ", given.fov.to_latex()),
        half_fov: format!("{}^\\circ", half.to_latex()),
        width: given.size[0].to_string(),
        height: given.size[1].to_string(),
        column: given.pixel[0].to_string(),
        row: given.pixel[1].to_string(),
        forward_raw: policy.vector(&c.forward_raw),
        forward: policy.vector(&c.forward),
        up: policy.vector(&c.up),
        left: policy.vector(&c.left),
        true_up: policy.vector(&c.true_up),
        orientation: policy.matrix(&c.orientation),
        translation: policy.matrix(&c.translation),
        view_eq: policy.matrix_eq(&c.view),
        view_inverse_eq: policy.matrix_eq(&c.view_inverse),
        left_length2: policy.shown(&c.left_length2),
        book: c.book.as_ref().map(|b| BookShown {
            left: policy.vector(&c.left_raw),
            true_up: policy.vector(&b.true_up),
            view_eq: policy.matrix_eq(&b.view),
        }),
        inverse_checks: c.inverse_checks,
        half_view: policy.shown(&c.half_view),
        aspect: policy.shown(&c.aspect),
        wide: given.size[0] >= given.size[1],
        half_width: policy.shown(&c.half_width),
        half_height: policy.shown(&c.half_height),
        pixel_size: policy.shown(&c.pixel_size),
        pixel_camera: policy.vector(&c.pixel_camera),
        pixel_world: policy.vector(&c.pixel_world),
        origin: policy.vector(&c.origin),
        direction_raw: policy.vector(&c.direction_raw),
        direction: policy.vector(&c.direction),
        sep: policy.separator(),
    })
}

/// One pixel worked, for the JSON.
#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct PixelJson {
    /// The column, from 0 at the left.
    pub x: u32,
    /// The row, from 0 at the top.
    pub y: u32,
    /// The ray through the pixel's centre, in world space.
    pub ray: RayView,
    /// The visible object's index in `objects`, none for the background.
    pub object: Option<usize>,
    /// The visible hit's t.
    pub t: Option<NumberView>,
    /// The colour, in a scene with lights (black for the background).
    pub colour: Option<[ChannelJson; 3]>,
    /// The colour in 8 bits, as the camera's image has it.
    pub rgb8: Option<[u8; 3]>,
}

/// One cell of the document's grid.
#[derive(Clone, Debug, Serialize)]
pub struct CellShown {
    /// The visible object's number from 1, empty for the background.
    pub object: String,
    /// `#617949`, in a scene with lights (empty for the background, black).
    pub hex: String,
}

/// One row of the grid.
#[derive(Clone, Debug, Serialize)]
pub struct RowShown {
    pub y: u32,
    pub cells: Vec<CellShown>,
}

/// The grid, for the templates.
#[derive(Clone, Debug, Serialize)]
pub struct PixelsShown {
    pub width: String,
    pub height: String,
    pub columns: Vec<u32>,
    pub rows: Vec<RowShown>,
    /// The scene has lights: the cells give colours.
    pub lit: bool,
    /// How many pixels see each object, by its number.
    pub seen: Vec<(String, usize)>,
    pub background: usize,
    /// The camera's image beside the table.
    pub image: Option<crate::document::view::FigureView>,
}
