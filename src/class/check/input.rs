//! What a problem file asks a student, and the key every class tool judges it by — one
//! object and a ray, or a scene, alike. A one-object problem is one section of steps (its
//! own, `Of::Problem`); a scene is its own steps, then each group's and each object's, every
//! object's section judged exactly as a one-object problem's (errors carried forward
//! within it, [`super::carried`], and a mistake its other right answers rule out not
//! named, [`super::rule_out_contradicted`]). `check`, the exercise page and the Moodle quiz take what
//! a file holds through this module, so none of them matches on it.

use crate::document::Strings;
use crate::problem::{Input, Lang, ProblemError};
use crate::solve::SolveError;
use crate::solve::scene::SceneError;

use super::answer::{Answers, Given, read_answers, read_scene_answers, units_in};
use super::key::{AnswerKey, Judging, KeyStep};
use super::scene::{GROUP_STEPS, SCENE_STEPS, SceneKey};
use super::shading::{ShadeStep, shading_steps};
use super::{Of, Report, Step, StepResult, carried, judge_steps, steps};

/// Every step of a file a student may answer, each with what it is of, and the ones a page
/// asks unless told.
pub struct Asked {
    pub known: Vec<(Step, Of)>,
    pub default: Vec<(Step, Of)>,
}

/// What a page asks of one object unless told: the shape's quantities, t, the world hit
/// point and the world normal.
fn object_default(step: &Step) -> bool {
    matches!(
        step,
        Step::Work(..) | Step::T | Step::PointWorld | Step::NormalWorld
    )
}

/// The steps a file asks. A scene's page asks by default each group's box, each object's
/// t, then the visible object, its t, point and normal, and when lit the colour seen.
pub fn asked(input: &Input) -> Asked {
    match input {
        Input::Problem(p) => {
            let known: Vec<(Step, Of)> = steps(&p.object.shape)
                .into_iter()
                .map(|s| (s, Of::Problem))
                .collect();
            let default = known
                .iter()
                .filter(|(s, _)| object_default(s))
                .copied()
                .collect();
            Asked { known, default }
        }
        Input::Scene(s) => {
            let mut known: Vec<(Step, Of)> =
                SCENE_STEPS.iter().map(|s| (*s, Of::Problem)).collect();
            let mut default = Vec::new();
            for g in 0..s.groups.len() {
                known.extend(GROUP_STEPS.iter().map(|s| (*s, Of::Group(g + 1))));
                default.push((Step::BoxHit, Of::Group(g + 1)));
            }
            for (k, o) in s.objects.iter().enumerate() {
                known.extend(steps(&o.shape).into_iter().map(|s| (s, Of::Object(k + 1))));
                default.push((Step::T, Of::Object(k + 1)));
            }
            default.extend(SCENE_STEPS.iter().map(|s| (*s, Of::Problem)));
            if !s.lights.is_empty() {
                known.extend(
                    shading_steps(s.lights.len())
                        .into_iter()
                        .map(|step| (step, Of::Problem)),
                );
                default.push((Step::Shade(ShadeStep::Colour), Of::Problem));
            }
            Asked { known, default }
        }
    }
}

/// The name the file gives what a step is of (a scene's object or group), as written.
pub fn named(input: &Input, of: Of) -> Option<&str> {
    let Input::Scene(scene) = input else {
        return None;
    };
    match of {
        Of::Problem => None,
        Of::Object(k) => scene.objects[k - 1].name.as_deref(),
        Of::Group(g) => scene.groups[g - 1].name.as_deref(),
    }
}

/// One section of an answers file as read: what it is of, its steps' values, and the
/// units written after their numbers (read past, and said in the report).
pub struct ReadSection {
    pub of: Of,
    pub answers: Answers,
    pub units: Vec<(Step, Vec<String>)>,
}

/// The units written in the answers of `table` (one section's keys), by step.
fn units(table: Option<&toml::Table>, answers: &Answers) -> Vec<(Step, Vec<String>)> {
    let Some(table) = table else {
        return Vec::new();
    };
    answers
        .iter()
        .filter_map(|(step, _)| {
            let found = table.get(step.name()).map(units_in).unwrap_or_default();
            (!found.is_empty()).then_some((*step, found))
        })
        .collect()
}

/// Reads an answers file for what `input` holds: each section's answers with what it is
/// of (a scene's own steps first, then its groups', then its objects'). A scene's visible
/// object may be answered by its name, as the statement writes it ("sphère B", "2. sol").
pub fn read(
    input: &Input,
    text: &str,
    file: &str,
    t: &Strings,
) -> Result<Vec<ReadSection>, ProblemError> {
    let sections = read_sections(input, text, file, t)?;
    // The same file as a table, for the units its strings carry.
    let table: Option<toml::Table> = toml::from_str(text).ok();
    let numbered = |kind: &str, n: usize| {
        table
            .as_ref()?
            .get(kind)?
            .as_table()?
            .get(&n.to_string())?
            .as_table()
    };
    Ok(sections
        .into_iter()
        .map(|(of, answers)| {
            let section = match of {
                Of::Problem => table.as_ref(),
                Of::Object(k) => numbered("objects", k),
                Of::Group(g) => numbered("groups", g),
            };
            let units = units(section, &answers);
            ReadSection { of, answers, units }
        })
        .collect())
}

fn read_sections(
    input: &Input,
    text: &str,
    file: &str,
    t: &Strings,
) -> Result<Vec<(Of, Answers)>, ProblemError> {
    match input {
        Input::Problem(p) => Ok(vec![(
            Of::Problem,
            read_answers(text, file, &steps(&p.object.shape), t)?,
        )]),
        Input::Scene(scene) => {
            let object_steps: Vec<Vec<Step>> =
                scene.objects.iter().map(|o| steps(&o.shape)).collect();
            let mut known = SCENE_STEPS.to_vec();
            if !scene.lights.is_empty() {
                known.extend(shading_steps(scene.lights.len()));
            }
            let group_steps = vec![GROUP_STEPS.to_vec(); scene.groups.len()];
            let answers = read_scene_answers(text, file, &known, &object_steps, &group_steps, t)?;
            let mut own = answers.scene;
            for (step, given) in &mut own {
                if *step != Step::FirstHit {
                    continue;
                }
                for g in given.iter_mut() {
                    if let Given::Unreadable(text) = g
                        && let Some(k) = super::scene::object_named(scene, text, t)
                    {
                        *g = Given::Exact(crate::exact::Exact::from(k as i64 + 1));
                    }
                }
            }
            let mut out = vec![(Of::Problem, own)];
            out.extend(answers.groups.into_iter().map(|(n, a)| (Of::Group(n), a)));
            out.extend(answers.objects.into_iter().map(|(n, a)| (Of::Object(n), a)));
            Ok(out)
        }
    }
}

/// The key of what a problem file holds.
#[derive(Clone, Debug)]
pub enum InputKey {
    /// One object and a ray.
    One(AnswerKey),
    /// A scene.
    Scene(SceneKey),
}

/// Why a file has no key: its exact solve's error.
#[derive(Clone, Debug)]
pub enum KeyError {
    One(SolveError),
    Scene(SceneError),
}

impl std::fmt::Display for KeyError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            KeyError::One(e) => e.fmt(f),
            KeyError::Scene(e) => e.error.fmt(f),
        }
    }
}

impl KeyError {
    /// The error as a document reports it: naming the file and the part at fault.
    pub fn report(
        self,
        input: &Input,
        options: &crate::document::Options,
    ) -> crate::document::ReportError {
        match (self, input) {
            (KeyError::One(e), Input::Problem(p)) => {
                crate::document::precision::solve_error(p, options, e)
            }
            (KeyError::Scene(e), Input::Scene(s)) => {
                crate::document::scene::scene_error(s, options, e)
            }
            (e, _) => crate::document::ReportError::Internal(e.to_string()),
        }
    }
}

/// One section of a key: its steps, what they are of, the shape whose words its mistakes
/// take, and the key that carries a student's errors forward within it.
pub struct Section<'a> {
    pub steps: &'a [KeyStep],
    pub of: Of,
    pub shape: &'static str,
    pub carried: Option<&'a AnswerKey>,
    /// A lit scene's own section: what carries errors forward in its illumination.
    pub shade: Option<&'a super::shading::ShadeCarry>,
}

impl InputKey {
    /// The key of `input`, from its exact solution.
    pub fn new(input: &Input, judging: Judging, lang: Lang) -> Result<InputKey, KeyError> {
        match input {
            Input::Problem(p) => AnswerKey::new(p, judging, lang)
                .map(InputKey::One)
                .map_err(KeyError::One),
            Input::Scene(s) => SceneKey::new(s, judging, lang)
                .map(InputKey::Scene)
                .map_err(KeyError::Scene),
        }
    }

    /// How decimals are judged.
    pub fn judging(&self) -> Judging {
        match self {
            InputKey::One(k) => k.judging,
            InputKey::Scene(k) => k.judging,
        }
    }

    /// Every section, in the order a page asks them: a scene's own steps, its groups',
    /// its objects'.
    pub fn sections(&self) -> Vec<Section<'_>> {
        match self {
            InputKey::One(key) => vec![Section {
                steps: &key.steps,
                of: Of::Problem,
                shape: key.shape,
                carried: Some(key),
                shade: None,
            }],
            InputKey::Scene(key) => {
                let visible = key.visible.map_or("", |k| key.shapes[k]);
                // The scene's own steps are the visible hit's: its point is carried from
                // the student's own t along the world ray, as the visible object's is.
                let mut out = vec![Section {
                    steps: &key.steps,
                    of: Of::Problem,
                    shape: visible,
                    carried: key.visible.map(|k| &key.objects[k]),
                    shade: key.shade_carry.as_ref(),
                }];
                out.extend(key.groups.iter().enumerate().map(|(g, steps)| Section {
                    steps,
                    of: Of::Group(g + 1),
                    shape: "group",
                    carried: None,
                    shade: None,
                }));
                out.extend(key.objects.iter().enumerate().map(|(k, object)| Section {
                    steps: &object.steps,
                    of: Of::Object(k + 1),
                    shape: key.shapes[k],
                    carried: Some(object),
                    shade: None,
                }));
                out
            }
        }
    }

    /// Each given step judged against its section, a wrong one then worked again from
    /// the student's own earlier values of that section.
    pub fn judge(&self, answers: Vec<ReadSection>) -> Report {
        let judging = self.judging();
        let sections = self.sections();
        let mut out: Vec<StepResult> = Vec::new();
        // Each object's t as the student gave it: a number, "none", or not given.
        let objects = match self {
            InputKey::Scene(key) => key.objects.len(),
            InputKey::One(_) => 0,
        };
        let mut objects_t: Vec<Option<Option<f64>>> = vec![None; objects];
        let mut own: Answers = Vec::new();
        for section in &answers {
            match section.of {
                Of::Object(k) if k <= objects => {
                    objects_t[k - 1] = section
                        .answers
                        .iter()
                        .find(|(s, _)| *s == Step::T)
                        .and_then(|(_, g)| match g.as_slice() {
                            [Given::NoHit] => Some(None),
                            [g] => g.to_f64().map(Some),
                            _ => None,
                        });
                }
                Of::Problem => own.clone_from(&section.answers),
                _ => {}
            }
        }
        for ReadSection {
            of,
            answers: given,
            units,
        } in answers
        {
            let Some(section) = sections.iter().find(|s| s.of == of) else {
                continue;
            };
            let mut judged = judge_steps(section.steps, &judging, given.clone(), of, section.shape);
            if let Some(shade) = section.shade {
                super::shading::carry_shading(
                    &mut judged,
                    &given,
                    shade,
                    judging.tolerance,
                    judging.sig_figs,
                );
            }
            super::rule_out_contradicted(&mut judged, section.steps);
            for result in &mut judged {
                if let Some((_, found)) = units.iter().find(|(s, _)| *s == result.step) {
                    result.units.clone_from(found);
                }
            }
            if let Some(carry) = section.carried.and_then(|k| k.carry.as_ref()) {
                carried::carry_forward(
                    &mut judged,
                    &given,
                    carry,
                    judging.tolerance,
                    judging.sig_figs,
                );
            }
            out.extend(judged);
        }
        if objects > 0 {
            carried::carry_visible(
                &mut out,
                &own,
                &objects_t,
                judging.tolerance,
                judging.sig_figs,
            );
        }
        carried::upstream_mistakes_only(&mut out);
        let consistent = out
            .iter()
            .filter(|s| !s.correct && !s.consistent_with.is_empty())
            .count();
        Report {
            steps: out,
            judging,
            consistent,
        }
    }
}
