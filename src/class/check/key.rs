//! The answer key of one problem as data, and the judgement of a given value against it:
//! every step's expected values (exact, in f64, shown in the document's language, and
//! correctly rounded to 1 … [`ROUNDED_FIGURES`] significant figures) with each value's
//! margin, and for every classic mistake that changes a step, the values it gives there.
//!
//! One judgement for every channel: `raysteps check` judges from this key, the exercise
//! page carries it as JSON and judges with the same rules (`exercise.js`), and the Moodle
//! quiz turns its values, margins and mistakes into answers and feedback.

use serde::Serialize;

use crate::exact::Exact;
use crate::problem::{Lang, Problem};
use crate::solve::{Formulas, Solution, SolveError, solve_with};

use super::answer::{Given, agrees, rounded};
use super::mistake::{Mistake, Values, mistaken, step_values};
use super::{Step, Verdict, steps};

/// The roundings the key carries: a decimal written with more figures is judged by the
/// tolerance alone (it is then within 10⁻¹⁵ of the value when it is a correct rounding).
pub const ROUNDED_FIGURES: usize = 15;

/// How given decimals are judged.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, schemars::JsonSchema)]
pub struct Judging {
    /// A decimal within this relative tolerance is right.
    pub tolerance: f64,
    /// A correct rounding is right from this many significant figures; with fewer it is
    /// "rounded too far".
    pub sig_figs: usize,
}

impl Default for Judging {
    fn default() -> Judging {
        Judging {
            tolerance: 1e-3,
            sig_figs: 3,
        }
    }
}

/// One expected number.
#[derive(Clone, Debug, Serialize)]
pub struct KeyValue {
    #[serde(skip)]
    pub exact: Exact,
    /// Plain exact text, as [`Exact::parse`] and SymPy read it: `3 - 2*sqrt(10)/5`.
    pub exact_text: String,
    /// The value in f64.
    pub value: f64,
    /// How far a decimal may be from the value: the tolerance times |value|, or times the
    /// step's scale (its largest |value|, else 1) for a zero value.
    pub margin: f64,
    /// How far any answer, an exact one too, may be from the value and be right: zero, or
    /// for a quantity of a known scale (a colour channel) the tolerance times that scale,
    /// so that 0 is right for a specular term of 1,83·10⁻⁹.
    pub negligible: f64,
    /// As the report shows it: `3 − 2√10/5 ≈ 1,73509`.
    pub shown: String,
    /// `rounded[k]`: the value correctly rounded (half away from zero) to k + 1
    /// significant figures, with a point.
    pub rounded: Vec<String>,
}

/// The values a mistake gives a step where they differ from the expected ones, with every
/// mistake that gives the same values (a ray through the centre has opposite normals at
/// its two hits: the second root and the flipped normal are then one answer).
#[derive(Clone, Debug, Serialize)]
pub struct KeyMistake {
    pub mistakes: Vec<Mistake>,
    pub values: Vec<f64>,
    /// Each value's margin, as [`KeyValue::margin`].
    pub margins: Vec<f64>,
    /// Each value correctly rounded to 1 … [`MISTAKE_ROUNDED_FIGURES`] significant
    /// figures: a student who made the mistake writes one of these (beyond, the margin
    /// holds every rounding).
    pub rounded: Vec<Vec<String>>,
}

/// Orders the mistakes that give a step the same value by likelihood: the one whose slip
/// lies nearest the step first. A mistake's origin is the first step of the correction
/// whose value it changes; of two mistakes reproducing a t, the one that changes nothing
/// before t (the second root, a cap forgotten) is a slip in t's own working, while one that
/// changes the object-space ray (the orientation carried as a point) reproduces t only by
/// a coincidence of the numbers after several steps made wrong. Ties keep the order of
/// [`Mistake::ALL`].
fn rank_by_origin(steps: &mut [KeyStep]) {
    let origin = |mistake: Mistake, steps: &[KeyStep]| {
        steps
            .iter()
            .find(|s| s.mistakes.iter().any(|m| m.mistakes.contains(&mistake)))
            .map(|s| s.step)
    };
    let origins: Vec<(Mistake, Option<Step>)> = steps
        .iter()
        .flat_map(|s| s.mistakes.iter().flat_map(|m| m.mistakes.iter().copied()))
        .map(|m| (m, origin(m, steps)))
        .collect();
    let origin_of = |m: &Mistake| origins.iter().find(|(k, _)| k == m).and_then(|(_, o)| *o);
    for step in steps.iter_mut() {
        for entry in &mut step.mistakes {
            entry
                .mistakes
                .sort_by_key(|m| std::cmp::Reverse(origin_of(m)));
        }
    }
}

/// The figures a mistake's roundings are kept to: from 4 on, a correct rounding is within
/// the margin (10⁻³ of the value).
pub const MISTAKE_ROUNDED_FIGURES: usize = 4;

/// One step of the key.
#[derive(Clone, Debug, Serialize)]
pub struct KeyStep {
    /// The step.
    pub step: Step,
    /// The expected numbers; none where the solution has no such value (a miss has no t).
    pub values: Vec<KeyValue>,
    /// The mistakes whose values differ from the expected ones by more than a margin,
    /// in the order they are tried; mistakes giving the same values share one entry.
    pub mistakes: Vec<KeyMistake>,
}

/// The whole key.
#[derive(Clone, Debug, Serialize)]
pub struct AnswerKey {
    /// How decimals are judged.
    pub judging: Judging,
    /// Every step, in the correction's order.
    pub steps: Vec<KeyStep>,
    /// The rays, to judge a later step from a student's own earlier values
    /// (`carried`).
    #[serde(skip)]
    pub carry: Option<super::carried::Carry>,
    /// The shape, whose words some mistakes take.
    #[serde(skip)]
    pub shape: &'static str,
}

fn margins(values: &[f64], tolerance: f64) -> Vec<f64> {
    let scale = values.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let scale = if scale > 0.0 { scale } else { 1.0 };
    values
        .iter()
        .map(|v| tolerance * if *v != 0.0 { v.abs() } else { scale })
        .collect()
}

/// Whether every number is within its margin of the value.
fn within(numbers: &[f64], values: &[f64], margins: &[f64]) -> bool {
    numbers.len() == values.len()
        && numbers
            .iter()
            .zip(values.iter().zip(margins))
            .all(|(x, (v, m))| (x - v).abs() <= *m)
}

impl KeyMistake {
    /// Whether the given numbers are what the mistake gives, by the rule that accepts a
    /// right answer: each within its margin, or a decimal that is the mistake's value
    /// correctly rounded to the figures written, with at least `sig_figs` of them (a
    /// student who took the second root of Situation A writes 4,26, not 4,2649).
    fn reproduces(&self, given: &[Given], sig_figs: usize) -> bool {
        given.len() == self.values.len()
            && given
                .iter()
                .enumerate()
                .all(|(k, g)| agrees(g, self.values[k], self.margins[k], sig_figs))
    }
}

/// A value's correct roundings to 1 … [`MISTAKE_ROUNDED_FIGURES`] figures.
fn mistake_roundings(v: f64) -> Vec<String> {
    (1..=MISTAKE_ROUNDED_FIGURES)
        .map(|k| rounded(v, k))
        .collect()
}

impl KeyValue {
    fn new(exact: Exact, margin: f64, negligible: f64, lang: Lang) -> KeyValue {
        let mark = if lang == Lang::Fr { ',' } else { '.' };
        let decimal = exact.to_decimal(6).format(false, mark).replace('-', "−");
        let shown = if exact.is_rational() && exact.to_unicode() == decimal {
            decimal
        } else {
            format!("{exact:#} ≈ {decimal}")
        };
        KeyValue {
            exact_text: exact.to_plain(),
            value: exact.to_f64(),
            margin,
            negligible,
            shown,
            rounded: (1..=ROUNDED_FIGURES)
                .map(|k| exact.to_decimal(k).format(true, '.'))
                .collect(),
            exact,
        }
    }

    /// Shown by its decimal alone, "≈ 0,380661": a value with no exact form, read back
    /// from its float (whose exact fraction is no answer to show).
    pub fn approximate(&mut self, lang: Lang) {
        let mark = if lang == Lang::Fr { ',' } else { '.' };
        let decimal = self
            .exact
            .to_decimal(6)
            .format(false, mark)
            .replace('-', "−");
        self.shown = format!("≈ {decimal}");
    }

    /// The verdict on one given number.
    pub fn judge(&self, given: &Given, judging: &Judging) -> Verdict {
        match given {
            Given::Exact(x) if *x == self.exact => Verdict::Right,
            Given::Exact(x) if (x.to_f64() - self.value).abs() <= self.negligible => Verdict::Right,
            Given::Rgb8(b) if super::answer::rgb8_agrees(*b, self.value) => Verdict::Right,
            Given::Exact(_) | Given::NoHit | Given::Hit | Given::Rgb8(_) => Verdict::Wrong,
            Given::Unreadable(_) | Given::TooLarge(_) | Given::Malformed(_) => Verdict::Unreadable,
            // Both judged: the worse verdict of the two.
            Given::Both {
                exact,
                decimal,
                figures,
            } => self
                .judge(&Given::Exact(exact.clone()), judging)
                .max(self.judge(
                    &Given::Decimal {
                        value: decimal.clone(),
                        figures: *figures,
                    },
                    judging,
                )),
            Given::Decimal { value, figures } => {
                if (value.to_f64() - self.value).abs() <= self.margin {
                    return Verdict::Right;
                }
                let rounded = self
                    .rounded
                    .get(figures - 1)
                    .and_then(|r| Exact::parse(r).ok());
                match rounded {
                    Some(r) if r == *value && *figures >= judging.sig_figs => Verdict::Right,
                    Some(r) if r == *value => Verdict::Rounded,
                    _ => Verdict::Wrong,
                }
            }
        }
    }
}

impl KeyStep {
    /// A step of these exact values, with no mistake yet.
    pub fn of_values(step: Step, exact: Vec<Exact>, tolerance: f64, lang: Lang) -> KeyStep {
        KeyStep::of_values_on_scale(step, exact, tolerance, 0.0, lang)
    }

    /// The same for a quantity of a known `scale` (a colour channel's is 1): each margin is
    /// at least `tolerance × scale`, so that a value negligible at the student's precision
    /// (a specular term of 1,83·10⁻⁹ written 0) is right.
    pub fn of_values_on_scale(
        step: Step,
        exact: Vec<Exact>,
        tolerance: f64,
        scale: f64,
        lang: Lang,
    ) -> KeyStep {
        let floats: Vec<f64> = exact.iter().map(Exact::to_f64).collect();
        let negligible = tolerance * scale;
        let step_margins: Vec<f64> = margins(&floats, tolerance)
            .into_iter()
            .map(|m| m.max(negligible))
            .collect();
        KeyStep {
            step,
            values: exact
                .into_iter()
                .zip(&step_margins)
                .map(|(x, m)| KeyValue::new(x, *m, negligible, lang))
                .collect(),
            mistakes: Vec::new(),
        }
    }

    /// Records the values `mistake` gives this step, unless they are not finite or are
    /// the expected ones within their margins; mistakes giving the same values share an
    /// entry.
    pub fn add_mistake(&mut self, mistake: Mistake, v: &[f64], tolerance: f64) {
        if v.iter().any(|x| !x.is_finite()) {
            return;
        }
        let floats: Vec<f64> = self.values.iter().map(|x| x.value).collect();
        let step_margins: Vec<f64> = self.values.iter().map(|x| x.margin).collect();
        if within(v, &floats, &step_margins) {
            return;
        }
        match self
            .mistakes
            .iter_mut()
            .find(|m| within(v, &m.values, &m.margins))
        {
            Some(known) => {
                if !known.mistakes.contains(&mistake) {
                    known.mistakes.push(mistake);
                }
            }
            None => self.mistakes.push(KeyMistake {
                mistakes: vec![mistake],
                margins: margins(v, tolerance),
                rounded: v.iter().map(|x| mistake_roundings(*x)).collect(),
                values: v.to_vec(),
            }),
        }
    }

    /// Each given number's verdict, and the mistakes that reproduce them when the step is
    /// wrong.
    pub fn judge(&self, given: &[Given], judging: &Judging) -> (Vec<Verdict>, Vec<Mistake>) {
        let verdicts: Vec<Verdict> = if given.iter().any(|g| matches!(g, Given::Malformed(_))) {
            // A step written in a form it cannot have: unreadable as a whole.
            vec![Verdict::Unreadable; self.values.len().max(1)]
        } else if self.step.is_boolean() {
            let hit = self.values.first().is_some_and(|v| v.value == 1.0);
            given
                .iter()
                .map(|g| match g {
                    Given::Hit if hit => Verdict::Right,
                    Given::NoHit if !hit => Verdict::Right,
                    Given::Unreadable(_) | Given::TooLarge(_) => Verdict::Unreadable,
                    _ => Verdict::Wrong,
                })
                .collect()
        } else if self.values.is_empty() {
            // No such value (a miss has no t): "none" is the right answer.
            given
                .iter()
                .map(|g| match g {
                    Given::NoHit => Verdict::Right,
                    Given::Unreadable(_) | Given::TooLarge(_) => Verdict::Unreadable,
                    _ => Verdict::Wrong,
                })
                .collect()
        } else if given.len() == self.values.len() {
            given
                .iter()
                .zip(&self.values)
                .map(|(g, v)| v.judge(g, judging))
                .collect()
        } else {
            // "none" for a step that has a value.
            vec![Verdict::Wrong; self.values.len()]
        };
        let wrong = verdicts.contains(&Verdict::Wrong) && !verdicts.contains(&Verdict::Unreadable);
        // A yes or no is 1 or 0 to the mistakes (a box behind the ray taken as missed).
        let as_number: Vec<Given>;
        let given = if self.step.is_boolean() {
            as_number = given
                .iter()
                .map(|g| match g {
                    Given::Hit => Given::Exact(Exact::from(1)),
                    Given::NoHit => Given::Exact(Exact::from(0)),
                    other => other.clone(),
                })
                .collect();
            &as_number
        } else {
            given
        };
        let mistakes = self
            .mistakes
            .iter()
            .find(|m| wrong && m.reproduces(given, judging.sig_figs))
            .map(|m| m.mistakes.clone())
            .unwrap_or_default();
        (verdicts, mistakes)
    }
}

impl AnswerKey {
    /// The key of a problem: its exact solution, and each mistake made on purpose.
    pub fn new(problem: &Problem, judging: Judging, lang: Lang) -> Result<AnswerKey, SolveError> {
        let exact = solve_with::<Exact>(problem, Formulas::Textbook)?;
        Ok(AnswerKey::of_solution(problem, &exact, judging, lang))
    }

    /// The key from a problem's exact solution.
    pub fn of_solution(
        problem: &Problem,
        exact: &Solution<Exact>,
        judging: Judging,
        lang: Lang,
    ) -> AnswerKey {
        let mut expected: std::collections::BTreeMap<Step, Vec<Exact>> =
            step_values(exact, Exact::clone).into_iter().collect();
        let wrongs: Vec<(Mistake, Values)> = Mistake::ALL
            .into_iter()
            .filter_map(|m| mistaken(problem, exact, m).map(|v| (m, v)))
            .collect();
        let mut steps: Vec<KeyStep> = steps(&problem.object.shape)
            .into_iter()
            .map(|step| {
                let exact_values = expected.remove(&step).unwrap_or_default();
                let mut entry = KeyStep::of_values(step, exact_values, judging.tolerance, lang);
                for (mistake, alt) in &wrongs {
                    if let Some(v) = alt.get(&step) {
                        entry.add_mistake(*mistake, v, judging.tolerance);
                    }
                }
                entry
            })
            .collect();
        rank_by_origin(&mut steps);
        let f = |v: &crate::geometry::linalg::Vec3<Exact>| v.to_array().map(|x| x.to_f64());
        let g = |v: &[Exact; 3]| v.each_ref().map(Exact::to_f64);
        let carry = super::carried::Carry {
            origin_world: g(&problem.ray.origin),
            direction_world: g(&problem.ray.direction),
            origin_object: f(&exact.ray_object.origin),
            direction_object: f(&exact.ray_object.direction),
            normal_to_world: std::array::from_fn(|r| {
                std::array::from_fn(|c| exact.world_to_object.rows[c][r].to_f64())
            }),
            shape: Some(exact.shape.map_scalars(&|x: &Exact| x.to_f64())),
        };
        AnswerKey {
            judging,
            steps,
            carry: Some(carry),
            shape: problem.object.shape.name(),
        }
    }

    /// The key's entry for `step`, if it has one.
    pub fn step(&self, step: Step) -> Option<&KeyStep> {
        self.steps.iter().find(|s| s.step == step)
    }
}
