//! Checking a student's answers step by step against the problem's answer key: each given
//! value judged on its own, each wrong step named by the classic mistake that reproduces
//! it, every message in the problem's language.
//!
//! An answers file holds any subset of the steps under the names of the JSON output:
//! `object_to_world`, `world_to_object` (rows), `ray_object = { origin, direction }`, `a`,
//! `b`, `c`, `discriminant` (the sphere's quadratic; each shape names its own quantities),
//! `hit` (true or false), `t` (the first hit), `point_object`, `point_world`,
//! `normal_object`, `normal_world` (of the first hit); a scene adds `first_hit`, each
//! object's steps under `[objects.N]` and, when lit, the illumination's `shading.…`. How
//! values are read is [`answer`]'s; how they are judged and which mistakes are known,
//! `key`'s and [`mistake`]'s (`shading`'s for the illumination); what a file asks and
//! its key, one object or a scene alike, `input`'s, from which the exercise page and the
//! Moodle quiz judge too.

pub mod answer;
pub(crate) mod carried;
pub(crate) mod input;
pub(crate) mod key;
pub mod mistake;
pub mod scene;
pub(crate) mod shading;

use serde::Serialize;

use crate::document::Strings;
use crate::geometry::shape::AnyShape;
use crate::problem::{Input, Lang, Problem, ProblemError};

use answer::{Given, say};
pub use input::InputKey;
pub use key::{AnswerKey, Judging, KeyStep};
pub use mistake::Mistake;

/// A step of the correction a student may give, in the correction's order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Step {
    /// M(object→world).
    ObjectToWorld,
    /// M(world→object).
    WorldToObject,
    /// The ray in object space (origin and direction).
    RayObject,
    /// A quantity of the shape's intersection test: its rank and name (`a`, `discriminant`).
    Work(usize, &'static str),
    /// A mesh's hit triangle, by its number from 1 as the correction numbers it.
    Triangle,
    /// The hit point's barycentric coordinates on its triangle (Möller–Trumbore's u, v).
    U,
    /// The barycentric v.
    V,
    /// Whether the ray meets a group's bounding box (`[groups.N]`).
    BoxHit,
    /// Whether the ray meets the object at t > 0.
    Hit,
    /// A scene's visible object, by its number from 1 (none when the ray sees nothing).
    FirstHit,
    /// The first hit's t.
    T,
    /// The hit point in object space.
    PointObject,
    /// The hit point in the world.
    PointWorld,
    /// The object-space normal.
    NormalObject,
    /// The world normal.
    NormalWorld,
    /// A step of a lit scene's illumination, `shading.…`.
    Shade(shading::ShadeStep),
}

impl Step {
    /// The step's name in answers files and in the JSON output.
    pub fn name(self) -> &'static str {
        match self {
            Step::ObjectToWorld => "object_to_world",
            Step::WorldToObject => "world_to_object",
            Step::RayObject => "ray_object",
            Step::Work(_, name) => name,
            Step::Triangle => "triangle",
            Step::U => "u",
            Step::V => "v",
            Step::BoxHit => "box_hit",
            Step::Hit => "hit",
            Step::FirstHit => "first_hit",
            Step::T => "t",
            Step::PointObject => "point_object",
            Step::PointWorld => "point_world",
            Step::NormalObject => "normal_object",
            Step::NormalWorld => "normal_world",
            Step::Shade(s) => s.name(),
        }
    }

    /// How many numbers the step has.
    pub fn size(self) -> usize {
        match self {
            Step::ObjectToWorld | Step::WorldToObject => 16,
            Step::RayObject => 6,
            Step::Work(..)
            | Step::Triangle
            | Step::U
            | Step::V
            | Step::BoxHit
            | Step::Hit
            | Step::FirstHit
            | Step::T => 1,
            Step::PointObject | Step::PointWorld | Step::NormalObject | Step::NormalWorld => 3,
            Step::Shade(s) => s.size(),
        }
    }

    /// Whether the step is a colour a student may give on 8 bits (`#c32727`): the colour
    /// seen.
    pub fn takes_rgb8(self) -> bool {
        self == Step::Shade(shading::ShadeStep::Colour)
    }

    /// Whether the step is a yes or no (`hit`, `box_hit`): answered `true` / `false`,
    /// "oui" / "non".
    pub fn is_boolean(self) -> bool {
        matches!(self, Step::Hit | Step::BoxHit)
    }
}

impl Serialize for Step {
    fn serialize<Z: serde::Serializer>(&self, s: Z) -> Result<Z::Ok, Z::Error> {
        s.serialize_str(self.name())
    }
}

/// A step is written as its name, the same as in an answers file and as the key of its values in solve's JSON (docs/contract.md).
impl schemars::JsonSchema for Step {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "Step".into()
    }

    fn json_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
        schemars::json_schema!({
            "description": "The step's name, as an answers file names it and solve's JSON keys its values (docs/contract.md): object_to_world, world_to_object, ray_object, the shape's quantities (a, b, c, discriminant, …), triangle, u, v, box_hit, hit, first_hit, t, point_object, point_world, normal_object, normal_world, or a lit scene's shading.… step.",
            "type": "string",
            "pattern": "^[a-z_0-9]+(\\.[a-z_0-9]+)*$",
        })
    }
}

impl std::fmt::Display for Step {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// The steps of a problem with this shape, in the order of the correction: a triangle
/// adds the hit's u and v, a mesh its hit triangle before them.
pub fn steps(shape: &AnyShape) -> Vec<Step> {
    let mut out = vec![Step::ObjectToWorld, Step::WorldToObject, Step::RayObject];
    out.extend(
        shape
            .quantity_names()
            .iter()
            .enumerate()
            .map(|(k, name)| Step::Work(k, name)),
    );
    if shape.has_elements() {
        out.push(Step::Triangle);
    }
    if shape.barycentric() {
        out.extend([Step::U, Step::V]);
    }
    out.extend([
        Step::Hit,
        Step::T,
        Step::PointObject,
        Step::PointWorld,
        Step::NormalObject,
        Step::NormalWorld,
    ]);
    out
}

/// What a step is of: the problem itself (or a scene's visible hit), a scene's object,
/// or a scene's group, each by its number from 1 as the documents number them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Of {
    /// The problem itself, or a scene's visible hit.
    #[default]
    Problem,
    /// A scene's object, by its number from 1.
    Object(usize),
    /// A scene's group, by its number from 1.
    Group(usize),
}

impl Of {
    /// The step's name under what it is of: `t`, `objects.2.t`, `groups.1.box_hit`.
    pub fn name(self, step: Step) -> String {
        format!("{}{step}", self.prefix())
    }

    /// What a step's name starts with: nothing, `objects.2.`, `groups.1.`.
    pub fn prefix(self) -> String {
        match self {
            Of::Problem => String::new(),
            Of::Object(k) => format!("objects.{k}."),
            Of::Group(k) => format!("groups.{k}."),
        }
    }
}

/// In the JSON report, `"object": N` or `"group": N` beside the step; nothing for the
/// problem's own.
impl Serialize for Of {
    fn serialize<Z: serde::Serializer>(&self, s: Z) -> Result<Z::Ok, Z::Error> {
        use serde::ser::SerializeMap as _;
        let mut map = s.serialize_map(None)?;
        match self {
            Of::Problem => {}
            Of::Object(k) => map.serialize_entry("object", k)?,
            Of::Group(k) => map.serialize_entry("group", k)?,
        }
        map.end()
    }
}

/// Beside a step, `object` or `group` (from 1), or neither for the problem's own.
impl schemars::JsonSchema for Of {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "Of".into()
    }

    fn json_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
        schemars::json_schema!({
            "type": "object",
            "properties": {
                "object": {"description": "The scene's object the step is of, from 1.", "type": "integer", "minimum": 1},
                "group": {"description": "The scene's group the step is of, from 1.", "type": "integer", "minimum": 1},
            },
        })
    }
}

/// The judgement of one value, from best to worst.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// Exactly right, within the tolerance, or correctly rounded to enough figures.
    Right,
    /// Correctly rounded, but to fewer significant figures than asked.
    Rounded,
    /// Neither right nor rounded right.
    Wrong,
    /// Not a number raysteps can read.
    Unreadable,
}

/// The verdict on one step.
#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct StepResult {
    /// The step judged.
    pub step: Step,
    /// In a scene, the object or group the step is of.
    #[serde(flatten)]
    pub of: Of,
    /// The shape the step is about, whose words some mistakes take (in a scene, the
    /// visible object's for the scene's steps).
    #[serde(skip)]
    pub shape: &'static str,
    /// Every value of the step is right.
    pub correct: bool,
    /// The step's verdict: its worst value's.
    pub verdict: Verdict,
    /// Each value's verdict (x, y, z; a matrix row by row).
    pub values: Vec<Verdict>,
    /// The values that could not be read, as written.
    pub unreadable: Vec<String>,
    /// Whether a value was too large to work out or judge within its CPU time.
    pub too_large: bool,
    /// The step written in a form it cannot have (two numbers for a point): what to
    /// write, in the run's language. The step is unreadable and the others are judged.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub malformed: Option<String>,
    /// The expected value, as plain exact text per component.
    pub expected: Vec<String>,
    /// The expected value as the report shows it, per component.
    #[serde(skip)]
    pub shown: Vec<String>,
    /// The mistakes that reproduce the step's wrong value (usually one, none when no
    /// known mistake does).
    pub diagnosis: Vec<Mistake>,
    /// A wrong step worked correctly from the student's own earlier values: those steps
    /// (their A, B, C for Δ; their t for the point). Errors carried forward, as STACK and
    /// Numbas judge them (`carried`).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub consistent_with: Vec<String>,
    /// The units written after the step's numbers ("s", "cm"): not expected, read past.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub units: Vec<String>,
}

/// Every given step, in order.
#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct Report {
    /// Each step the answers give, in the correction's order.
    pub steps: Vec<StepResult>,
    /// How decimals were judged.
    pub judging: Judging,
    /// How many wrong steps are consistent with the student's own earlier values: the
    /// mark's count of errors carried forward.
    pub consistent: usize,
}

impl Report {
    /// Whether every step given is right.
    pub fn all_correct(&self) -> bool {
        self.steps.iter().all(|s| s.correct)
    }
}

/// Checks the answers with the default judging; errors in English.
pub fn check(
    problem: &Problem,
    answers_text: &str,
    answers_file: &str,
    tolerance: f64,
) -> Result<Report, ProblemError> {
    let judging = Judging {
        tolerance,
        ..Judging::default()
    };
    check_input(
        &Input::from(problem.clone()),
        answers_text,
        answers_file,
        judging,
        Lang::En,
    )
}

/// Checks the answers to what a problem file holds, one object or a scene, the messages in
/// `lang`: the answers read (`read`), the key built ([`InputKey`]), each section
/// judged.
pub fn check_input(
    input: &Input,
    answers_text: &str,
    answers_file: &str,
    judging: Judging,
    lang: Lang,
) -> Result<Report, ProblemError> {
    checking(answers_file, lang, |t, error| {
        let answers = input::read(input, answers_text, answers_file, t)?;
        let key = InputKey::new(input, judging, lang).map_err(|e| {
            error(say(
                t,
                "check_error_no_exact",
                &[("REASON", &e.to_string())],
            ))
        })?;
        Ok(key.judge(answers))
    })
}

/// Runs a check with the catalogue of `lang` and an error maker for the answers file,
/// within the exact engine's limits: a key too large for exact arithmetic is an error in
/// that language, never a panic.
pub(crate) fn checking(
    answers_file: &str,
    lang: Lang,
    check: impl FnOnce(&Strings, &dyn Fn(String) -> ProblemError) -> Result<Report, ProblemError>,
) -> Result<Report, ProblemError> {
    let error = |message: String| ProblemError {
        limit: false,
        file: answers_file.to_owned(),
        place: None,
        message,
    };
    let t = crate::document::strings(lang, None).map_err(|e| error(e.to_string()))?;
    crate::exact::within_limits(|| check(&t, &error)).unwrap_or_else(|e| {
        Err(error(say(
            &t,
            "check_error_too_large",
            &[("REASON", &e.to_string())],
        )))
    })
}

/// Each given step judged against `steps`, of `of`.
pub fn judge_steps(
    steps: &[KeyStep],
    judging: &Judging,
    answers: Vec<(Step, Vec<Given>)>,
    of: Of,
    shape: &'static str,
) -> Vec<StepResult> {
    answers
        .into_iter()
        .filter_map(|(step, given)| {
            let entry = steps.iter().find(|s| s.step == step)?;
            // Each step within its own CPU time: one costly answer is too large to judge,
            // and the others are judged.
            let judged = crate::exact::within_cpu_time(answer::ANSWER_CPU_TIME, || {
                entry.judge(&given, judging)
            });
            let (given, (values, diagnosis)) = match judged {
                Ok(judged) => (given, judged),
                Err(_) => {
                    let texts: Vec<Given> = given
                        .iter()
                        .map(|g| match g {
                            Given::Unreadable(text) | Given::TooLarge(text) => {
                                Given::TooLarge(text.clone())
                            }
                            // Its value is what takes too long to write out.
                            _ => Given::TooLarge("…".to_owned()),
                        })
                        .collect();
                    let verdicts = vec![Verdict::Unreadable; texts.len()];
                    (texts, (verdicts, Vec::new()))
                }
            };
            let verdict = values.iter().copied().max().unwrap_or(Verdict::Wrong);
            Some(StepResult {
                step,
                of,
                shape,
                correct: verdict == Verdict::Right,
                verdict,
                unreadable: given
                    .iter()
                    .filter_map(|g| match g {
                        Given::Unreadable(text) | Given::TooLarge(text) => Some(text.clone()),
                        _ => None,
                    })
                    .collect(),
                too_large: given.iter().any(|g| matches!(g, Given::TooLarge(_))),
                malformed: given.iter().find_map(|g| match g {
                    Given::Malformed(sentence) => Some(sentence.clone()),
                    _ => None,
                }),
                values,
                expected: entry.values.iter().map(|v| v.exact_text.clone()).collect(),
                shown: entry.values.iter().map(|v| v.shown.clone()).collect(),
                diagnosis,
                consistent_with: Vec::new(),
                units: Vec::new(),
            })
        })
        .collect()
}

/// Drops from each diagnosis the mistakes the student's own right answers rule out: a
/// mistake that would have changed an earlier step they got right (or rounded right) did
/// not happen there, and its value at the later step is a coincidence. A t reproduced by
/// the orientation carried as a point is not that slip when the object-space ray is given
/// right. A later right step rules nothing out: a student who wrote ℓ unnormalised may
/// still normalise it for the diffuse term. Only the steps of one section (`steps`, its
/// key, in the correction's order) count.
pub fn rule_out_contradicted(results: &mut [StepResult], steps: &[KeyStep]) {
    let position = |step: Step| steps.iter().position(|s| s.step == step);
    let right: Vec<Step> = results
        .iter()
        .filter(|r| matches!(r.verdict, Verdict::Right | Verdict::Rounded))
        .map(|r| r.step)
        .collect();
    let changes = |mistake: Mistake, step: Step| {
        steps
            .iter()
            .find(|s| s.step == step)
            .is_some_and(|s| s.mistakes.iter().any(|m| m.mistakes.contains(&mistake)))
    };
    for result in results.iter_mut() {
        let at = position(result.step);
        let earlier = |s: &Step| position(*s) < at;
        result
            .diagnosis
            .retain(|m| !right.iter().any(|s| earlier(s) && changes(*m, *s)));
    }
}

/// The name of a step's k-th value: x, y, z for a vector; origin x … direction z for the
/// object-space ray; (row, column) for a matrix, from 1.
pub fn component_name(step: Step, k: usize) -> String {
    const XYZ: [&str; 3] = ["x", "y", "z"];
    match step.size() {
        16 => format!("({}, {})", k / 4 + 1, k % 4 + 1),
        6 => format!("{} {}", if k < 3 { "r0o" } else { "vo" }, XYZ[k % 3]),
        3 => XYZ[k].to_owned(),
        _ => String::new(),
    }
}

impl Report {
    /// The report as the terminal shows it, in the language of `t` (the key chose the
    /// decimal mark); `answers_file` names the answers. A wrong step gives its expected
    /// value only when `reveal` says so; otherwise it says what is wrong (the components,
    /// the likely mistake, the steps it agrees with), so that the student can try again,
    /// and the report ends by saying how to see the values.
    pub fn to_text(&self, t: &Strings, answers_file: &str, reveal: bool) -> String {
        use std::fmt::Write as _;
        let say = |k: &str| say(t, k, &[]);
        let mut out = String::new();
        // Text from the answers file (its name, what a student typed) reaches the
        // terminal only escaped: a carriage return or an escape sequence there could
        // rewrite the verdicts shown above it.
        let shown = crate::document::escape::terminal_text;
        let _ = writeln!(out, "{} — {}", say("check_title"), shown(answers_file));
        for step in &self.steps {
            let name = step.of.name(step.step);
            // Units after the numbers are read past, and said once under the step.
            let units_note = |out: &mut String| {
                if !step.units.is_empty() {
                    let mut units = step.units.clone();
                    units.dedup();
                    let _ = writeln!(
                        out,
                        "    {}",
                        say("check_unit_ignored").replace("UNIT", &shown(&units.join(", ")))
                    );
                }
            };
            if step.correct {
                let _ = writeln!(out, "  {name}{} {}", say("colon"), say("check_correct"));
                units_note(&mut out);
                continue;
            }
            let expected = &step.shown;
            let colon = say("colon");
            let line = match step.verdict {
                Verdict::Unreadable if step.malformed.is_some() => {
                    step.malformed.clone().unwrap_or_default()
                }
                Verdict::Unreadable => format!(
                    "{} « {} »{colon} {}",
                    say(if step.too_large {
                        "check_too_large"
                    } else {
                        "check_unreadable"
                    }),
                    step.unreadable
                        .iter()
                        .map(|u| shown(u))
                        .collect::<Vec<_>>()
                        .join(" », « "),
                    say(if step.too_large {
                        "check_too_large_help"
                    } else {
                        "check_unreadable_help"
                    })
                ),
                Verdict::Rounded if !reveal => {
                    say("check_rounded_hidden").replace("N", &self.judging.sig_figs.to_string())
                }
                Verdict::Rounded => format!(
                    "{} {}",
                    say("check_rounded").replace("N", &self.judging.sig_figs.to_string()),
                    expected.join(" ; ")
                ),
                _ if step.step.is_boolean() => {
                    let yes = step.expected == ["1"];
                    say(match (step.step, yes) {
                        (Step::BoxHit, true) => "check_box_hit_true",
                        (Step::BoxHit, false) => "check_box_hit_false",
                        (_, true) => "check_hit_true",
                        (_, false) => "check_hit_false",
                    })
                }
                _ if expected.is_empty() && reveal => say("check_no_hit_expected"),
                _ => {
                    let mut text = if reveal && !expected.is_empty() {
                        format!("{} {}", say("check_wrong"), expected.join(" ; "))
                    } else {
                        say("check_wrong_hidden")
                    };
                    let wrong: Vec<String> = step
                        .values
                        .iter()
                        .enumerate()
                        .filter(|(_, v)| **v != Verdict::Right)
                        .map(|(k, _)| component_name(step.step, k))
                        .collect();
                    if step.values.len() > 1 && wrong.len() < step.values.len() {
                        text = format!(
                            "{text} ({}{colon} {})",
                            say("check_wrong_components"),
                            wrong.join(", ")
                        );
                    }
                    text
                }
            };
            let _ = writeln!(out, "  {name}{colon} {line}");
            units_note(&mut out);
            if !step.consistent_with.is_empty() {
                let names: Vec<&str> = step.consistent_with.iter().map(String::as_str).collect();
                let _ = writeln!(
                    out,
                    "    {}",
                    say("check_consistent").replace("STEPS", &names.join(", "))
                );
            }
            for (k, d) in step.diagnosis.iter().enumerate() {
                let lead = if k == 0 {
                    "check_likely"
                } else {
                    "check_likely_or"
                };
                let text = mistake::mistake_text(t, *d, step.shape);
                let _ = writeln!(out, "    {}{colon} {text}", say(lead));
            }
        }
        let consistent = self.consistent;
        let verdict = if self.all_correct() {
            say("check_all_correct")
        } else if consistent == 1 {
            say("check_some_wrong_consistent_one")
        } else if consistent > 1 {
            say("check_some_wrong_consistent").replace("CONSISTENT", &consistent.to_string())
        } else {
            say("check_some_wrong")
        };
        let _ = writeln!(out, "{verdict}");
        // Said only when a value was held back: a wrong value, or one rounded too far.
        let held_back = self.steps.iter().any(|s| {
            !s.correct
                && !s.step.is_boolean()
                && matches!(s.verdict, Verdict::Wrong | Verdict::Rounded)
        });
        if !reveal && held_back {
            let _ = writeln!(out, "{}", say("check_reveal_hint"));
        }
        out
    }
}
