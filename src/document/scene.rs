//! A scene's document: the statement, the camera's ray (when there is a camera), each
//! object's whole correction as a one-object problem's (from `solution.<fmt>`, one section
//! each), and the visible hit, every t of every object in one ascending table
//! (`scene.<fmt>`). HTML puts each object's section in a collapsible block
//! (`scene.html`); LaTeX in an appendix. JSON is `scene_view`'s `SceneJson`.
//!
//! It is the scene's side of the one pipeline ([`crate::document::pipeline`], which
//! chooses the precision for a problem and a scene alike): the scene's solve, its interval
//! twin's verdict, its view for a backend and its figure; the view's types are `scene_view`'s,
//! one object's view is `view`'s `DocumentView`, its numbers
//! [`crate::document::DisplayPolicy`]'s.

use crate::document::backend::{Backend, Context, SceneJob};
use crate::document::boxes::{GroupShown, boxes_summary, group_name, group_sections};
use crate::document::escape;
use crate::document::precision::Twin;
use crate::document::scene_view::{
    LightGiven, MaterialShown, Names, ObjectShown, OrderShown, SceneJson, SceneView, VisibleShown,
    bounces, camera_shown, plain_name, shading_shown,
};
use crate::document::templates::{Strings, Templates, strings};
use crate::document::view::{DocumentView, HeadView};
use crate::document::{
    Document, Format, Options, ReportError, Worked, figure_file, policy, precision,
};
use crate::exact::Exact;
use crate::exact::NoExactForm;
use crate::geometry::scalar::FloatMode;
use crate::geometry::scalar::Scalar;
use crate::interval::Interval;
use crate::problem::{Place, ProblemError, Ray, Scene, Sight};
use crate::solve::scene::{SceneError, SceneSolution, solve_scene};

impl Worked for Scene {
    type Solution<S: Scalar> = SceneSolution<S>;

    fn inexact(&self) -> Option<(Option<Place>, NoExactForm)> {
        self.inexact_angles().into_iter().next()
    }

    fn far(&self) -> &crate::problem::FarNumbers {
        &self.far
    }

    fn read_in_f64(&self) -> Option<&crate::problem::ReadInF64> {
        self.read_in_f64.as_ref()
    }

    fn solve_in<S: Scalar>(
        &self,
        options: &Options,
    ) -> Result<SceneSolution<S>, crate::document::Refusal> {
        solve_scene::<S>(self).map_err(|e| crate::document::Refusal {
            past_exact_limits: match &e.error {
                crate::solve::SolveError::Arith(crate::exact::ArithError::TooLarge(what)) => {
                    Some((*what).to_owned())
                }
                _ => None,
            },
            error: scene_error(self, options, e),
        })
    }

    /// The interval twin decides the visible hit, the geometry alone.
    fn twin_in<F: FloatMode>(&self) -> Twin {
        let unlit = Scene {
            lights: Vec::new(),
            ..self.clone()
        };
        match solve_scene::<Interval<F>>(&unlit) {
            Ok(s) => Twin {
                decided: decided(&s),
                t: s.first_hit.map(|r| {
                    let t = &s.objects[r.object].hits[r.hit].t;
                    (t.lo.to_f64_value(), t.hi.to_f64_value())
                }),
            },
            Err(_) => Twin {
                decided: false,
                t: None,
            },
        }
    }

    fn document<S: Scalar>(
        &self,
        solution: &SceneSolution<S>,
        options: &Options,
        backend: &dyn Backend,
        note: Option<crate::document::precision::Fallback>,
        twin: Twin,
    ) -> Result<Document, ReportError> {
        let decision_uncertain = !twin.decided;
        let lang = options.lang.or(self.lang).unwrap_or_default();
        let dir = options.templates.as_deref();
        let t = crate::document::templates::strings_for(lang, dir, backend.escaper())?;
        let templates = Templates::load(dir);
        let mut view = scene_view(
            self,
            solution,
            options,
            backend,
            note.clone(),
            &templates,
            &t,
        )?;
        view.head.decision_uncertain = decision_uncertain;
        view.head.t_bound = note
            .as_ref()
            .and(twin.t)
            .map(|t| policy(lang, options).enclosure_bounds(t));
        let mut files = Vec::new();
        if options.figure
            && let Some(file) = figure_file(backend.figure_place(), options)
        {
            let png = crate::document::draw_scene_figure(solution, &t, lang, options.figure_size);
            view.head.figure = Some(crate::document::place_figure(png, file, &mut files));
        }
        let mut json = SceneJson::of(self, solution, &t);
        if options.pixels {
            if let Some(refused) = crate::document::pixels::refusal(Some(self), &options.file) {
                return Err(refused);
            }
            let worked = crate::document::pixels::work::<S>(self)
                .map_err(|e| scene_error(self, options, e))?;
            let mut shown = crate::document::pixels::shown(self, &worked);
            if options.figure
                && let Some(file) = figure_file(backend.figure_place(), options)
            {
                let input = crate::problem::Input::Scene(Box::new(self.clone()));
                let png = crate::document::camera_image_png(&input, options)?;
                let file = file.map(|f| {
                    f.strip_suffix(".png")
                        .map_or_else(|| format!("{f}-image"), |stem| format!("{stem}-image.png"))
                });
                shown.image = Some(crate::document::place_figure(png, file, &mut files));
            }
            view.pixels = Some(shown);
            json.pixels = Some(worked);
        }
        json.warnings = crate::document::warnings::warnings(
            &t,
            S::NAME,
            note.as_ref(),
            decision_uncertain.then_some(("first_hit", "uncertain_visible")),
            self.unlit_material,
        );
        if let Some(Some(shading)) = &json.shading {
            let below: Vec<String> = shading.below_f64_steps();
            json.warnings.extend(
                below
                    .into_iter()
                    .map(|step| crate::document::warnings::below_f64(&t, step)),
            );
        }
        backend.render(crate::document::backend::Render::Scene(SceneJob {
            json,
            view,
            t,
            templates: &templates,
            fragment: options.fragment && options.format == Format::Latex,
            headings: backend.scene_headings(),
            files,
        }))
    }
}

/// The scene solved in f64, for a figure that cannot be drawn from the exact solution
/// (an angle without an exact form).
pub fn solve_for_figure(
    scene: &Scene,
    options: &Options,
) -> Result<SceneSolution<f64>, ReportError> {
    solve_scene::<f64>(scene).map_err(|e| scene_error(scene, options, e))
}

/// The scene solved in f32 for the camera's image: its geometry and camera, without its
/// lights (the image shades every pixel itself, [`crate::figure::image`]).
pub fn solve_f32(scene: &Scene, options: &Options) -> Result<SceneSolution<f32>, ReportError> {
    let unlit = Scene {
        lights: Vec::new(),
        ..scene.clone()
    };
    solve_scene::<f32>(&unlit).map_err(|e| scene_error(scene, options, e))
}

/// Whether a float mode's interval twin decides the visible hit: every object's hit or
/// miss, and the visible t apart from every other positive t.
pub fn decided<F: FloatMode>(s: &SceneSolution<Interval<F>>) -> bool {
    s.objects.iter().all(crate::solve::decided)
        && s.first_hit.is_none_or(|first| {
            s.order
                .iter()
                .filter(|r| **r != first && s.t(**r).sign() == std::cmp::Ordering::Greater)
                .all(|r| !(*s.t(*r) - s.t(first)).contains_zero())
        })
}

/// A scene the solver refused: the object at fault named first, its place in the file.
pub fn scene_error(scene: &Scene, options: &Options, e: SceneError) -> ReportError {
    let lang = options.lang.or(scene.lang).unwrap_or_default();
    // The error being reported comes first: with a teacher's broken catalogue its words
    // are the built-in ones (the catalogue's own error comes with the next run).
    let t = strings(lang, options.templates.as_deref())
        .or_else(|_| strings(lang, None))
        .unwrap_or_default();
    let placeholder = Ray {
        origin: Default::default(),
        direction: Default::default(),
    };
    let exact_possible = scene.inexact_angles().is_empty();
    let range = precision::range_error(&e.error, &scene.far, exact_possible, options);
    match e.object {
        Some(k) => {
            let problem = scene.object_problem(k, placeholder);
            let error = match range {
                Some((place, message)) => ProblemError {
                    limit: false,
                    file: options.file.clone(),
                    place: place.or(problem.object.place),
                    message,
                }
                .into(),
                None => precision::solve_error(&problem, options, e.error),
            };
            match error {
                ReportError::Problem(p) => ReportError::Problem(ProblemError {
                    message: format!("{}: {}", plain_name(scene, k, &t), p.message),
                    ..p
                }),
                ReportError::Limit(p) => ReportError::Limit(ProblemError {
                    message: format!("{}: {}", plain_name(scene, k, &t), p.message),
                    ..p
                }),
                other => other,
            }
        }
        None => {
            let (place, message) = range.unwrap_or_else(|| {
                (
                    None,
                    match &scene.sight {
                        Sight::Camera(_) => tr!("{reason}; check the camera", reason = e.error),
                        _ => e.error.to_string(),
                    },
                )
            });
            ReportError::Problem(ProblemError {
                limit: false,
                file: options.file.clone(),
                place: place
                    .or(match &e.error {
                        crate::solve::SolveError::ReadInF64(r) => Some(r.place),
                        _ => None,
                    })
                    .or(scene.sight_place()),
                message,
            })
        }
    }
}

/// The view of a solved scene for `backend`: each object's section rendered in its format,
/// no figure yet.
pub fn scene_view<S: Scalar>(
    scene: &Scene,
    s: &SceneSolution<S>,
    options: &Options,
    backend: &dyn Backend,
    note: Option<crate::document::precision::Fallback>,
    templates: &Templates,
    t: &Strings,
) -> Result<SceneView, ReportError> {
    let lang = options.lang.or(scene.lang).unwrap_or_default();
    let t = t.clone();
    let escaper = backend.escaper();
    let policy = policy(lang, options);
    let ray = s.world_ray();
    let boxes = &s.groups;
    let mut objects = Vec::with_capacity(s.objects.len());
    for (k, solution) in s.objects.iter().enumerate() {
        let name = plain_name(scene, k, &t);
        let mut object = ObjectShown {
            number: (k + 1).to_string(),
            name: (escaper.title)(&name),
            summary: escape::html_text(&name),
            named: scene.objects[k].name.is_some(),
            shape: solution.shape.name(),
            statement: String::new(),
            placement: Vec::new(),
            groups: Vec::new(),
            group_path: String::new(),
            section: String::new(),
            hit_count: solution.hits.len(),
            material: (!scene.lights.is_empty()).then(|| {
                let m = &scene.objects[k].material;
                let tex = |x: &Exact| policy.shown(x).tex;
                MaterialShown {
                    colour: policy.vector(&crate::solve::vec3::<Exact>(&m.colour)).tex,
                    ambient: tex(&m.ambient),
                    diffuse: tex(&m.diffuse),
                    specular: tex(&m.specular),
                    shininess: m.shininess.to_string(),
                    reflective: (!m.reflective.is_zero()).then(|| tex(&m.reflective)),
                    transparency: (!m.transparency.is_zero()).then(|| tex(&m.transparency)),
                    refractive_index: (!m.transparency.is_zero()
                        || m.refractive_index != Exact::from(1))
                    .then(|| tex(&m.refractive_index)),
                }
            }),
        };
        if let Some(ext) = backend.partials() {
            let problem = scene.object_problem(k, ray.clone());
            let mut view = DocumentView::of(&problem, solution, lang, &policy, None, escaper);
            view.in_scene = true;
            let levels = crate::document::levels::levels_shown(
                scene,
                k,
                solution,
                &name,
                &view.steps,
                &policy,
                &t,
                &|n: &str| (escaper.title)(n),
            );
            view.shape_text = templates.shape_text(&view, &t, ext, true)?;
            let section = templates.render(
                &format!("solution.{ext}"),
                &Context {
                    view: &view,
                    levels: levels.as_ref(),
                    t: &t,
                    fragment: true,
                    // Its parts one level under the object's heading.
                    headings: &backend.scene_headings()[1..],
                },
            )?;
            object.statement = view.shape_text.statement;
            object.placement = view.placement;
            let enclosing = scene.groups_of(k);
            if !enclosing.is_empty() {
                // Its own factors, then each group's, innermost first.
                let given = |range: std::ops::Range<usize>| -> Vec<String> {
                    view.steps[range]
                        .iter()
                        .filter(|st| !st.identity)
                        .map(|st| st.given.clone())
                        .collect()
                };
                let own = scene.own_steps[k];
                object.placement = given(0..own);
                let mut at = own;
                for &g in enclosing.iter().rev() {
                    let n = scene.groups[g].transform.len();
                    object.groups.push(GroupShown {
                        name: (escaper.title)(&group_name(scene, g, &t)),
                        placement: given(at..at + n),
                    });
                    at += n;
                }
                let within = t.get("group_within").cloned().unwrap_or_default();
                object.group_path = object
                    .groups
                    .iter()
                    .map(|g| g.name.clone())
                    .collect::<Vec<_>>()
                    .join(&within);
            }
            object.section = section.trim_end().to_owned();
            if let Some(g) = crate::solve::groups::culled(scene, boxes, k) {
                // Culled by a group's box: not tested, said in one line.
                object.section = t
                    .get("object_culled")
                    .cloned()
                    .unwrap_or_default()
                    .replace("GROUP", &(escaper.title)(&group_name(scene, g, &t)));
            }
        }
        objects.push(object);
    }
    let name = |k: usize| objects[k].name.clone();
    let label = |k: usize| {
        if objects[k].named {
            format!("{}. {}", objects[k].number, objects[k].name)
        } else {
            objects[k].name.clone()
        }
    };
    let called = |k: usize| {
        let key = if objects[k].named {
            "object_called_named"
        } else {
            "object_called"
        };
        t.get(key)
            .cloned()
            .unwrap_or_default()
            .replace("NUMBER", &objects[k].number)
            .replace("NAME", &objects[k].name)
    };
    let culled = |g: usize| {
        let count = scene.groups[g].leaves.len();
        let key = if count == 1 {
            "shadow_box_culled_one"
        } else {
            "shadow_box_culled"
        };
        t.get(key)
            .cloned()
            .unwrap_or_default()
            .replace("GROUP", &(escaper.title)(&group_name(scene, g, &t)))
            .replace("COUNT", &count.to_string())
    };
    let names = Names {
        label: &label,
        called: &called,
        culled: &culled,
        space: t.get("empty_space").cloned().unwrap_or_default(),
    };
    let order: Vec<OrderShown> = s
        .order
        .iter()
        .map(|r| {
            let hit = &s.objects[r.object].hits[r.hit];
            OrderShown {
                object: r.object + 1,
                name: name(r.object),
                label: label(r.object),
                face: hit.face_name.map(|f| face_shown(f, &t)),
                t: policy.shown(&hit.t),
                positive: hit.t.sign() == std::cmp::Ordering::Greater,
                visible: Some(*r) == s.first_hit,
                tie: s.ties.contains(r),
            }
        })
        .collect();
    let first_hit = s.first_hit.map(|r| {
        let hit = &s.objects[r.object].hits[r.hit];
        VisibleShown {
            object: r.object + 1,
            name: name(r.object),
            label: label(r.object),
            called: called(r.object),
            face: hit.face_name.map(|f| face_shown(f, &t)),
            t: policy.shown(&hit.t),
            point_world: policy.vector(&hit.point_world),
            normal_world: policy.vector(&hit.normal_world),
            has_normal: hit.has_normal(),
        }
    });
    let head = HeadView {
        unlit_material: scene.unlit_material,
        ..HeadView::of(
            scene.title.as_ref(),
            scene.statement.as_ref(),
            lang,
            S::NAME,
            note,
            escaper,
        )
    };
    let (reflected_followed, refracted_followed) = s
        .shading
        .as_ref()
        .map_or((false, false), |sh| sh.followed_kinds());
    let groups = group_sections(scene, boxes, &policy, &t, &|n: &str| (escaper.title)(n));
    let view = SceneView {
        head,
        part: "all",
        groups_summary: boxes_summary(
            &groups,
            (0..scene.objects.len())
                .filter(|&k| crate::solve::groups::culled(scene, boxes, k).is_some())
                .count(),
            scene.objects.len(),
            &t,
        ),
        groups,
        camera: s
            .camera
            .as_ref()
            .and_then(|c| camera_shown(scene, c, &policy)),
        ray_origin: policy.vector(&s.ray_origin),
        ray_direction: policy.vector(&s.ray_direction),
        ray_origin_ijk: policy.ijk(&s.ray_origin),
        ray_direction_ijk: policy.ijk(&s.ray_direction),
        ties: s.ties.iter().map(|r| called(r.object)).collect(),
        behind: order.iter().any(|o| !o.positive),
        count: objects.len().to_string(),
        lit: !scene.lights.is_empty(),
        shading: s
            .shading
            .as_ref()
            .map(|sh| shading_shown(sh, &policy, &names)),
        lights_given: scene
            .lights
            .iter()
            .enumerate()
            .map(|(k, l)| LightGiven {
                number: (k + 1).to_string(),
                position: policy.vector(&crate::solve::vec3::<Exact>(&l.position)).tex,
                intensity: policy
                    .vector(&crate::solve::vec3::<Exact>(&l.intensity))
                    .tex,
            })
            .collect(),
        bounces: s
            .shading
            .as_ref()
            .map_or_else(Vec::new, |sh| bounces(sh, &policy, &names)),
        reflected_followed,
        refracted_followed,
        pixels: None,
        faces: order.iter().any(|o| o.face.is_some()),
        objects,
        order,
        first_hit,
    };
    Ok(view)
}

/// A face as the documents name it: in words where the catalogue has them (a cylinder's
/// or cone's `side`, `minimum` and `maximum` caps: "côté", "disque du bas"), else as math
/// (a cube's `$+x$`).
fn face_shown(face: &str, t: &Strings) -> String {
    t.get(&format!("face_{face}"))
        .cloned()
        .unwrap_or_else(|| format!("${face}$"))
}
