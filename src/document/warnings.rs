//! What a document warns its reader of, as data: each warning a stable id, the step it
//! concerns and the sentence the document prints, in its language, for the JSON's
//! `warnings` list, so that a program reading the JSON is told what a reader is told.
//!
//! The ids, stable across versions:
//! - `uncertain_decision`: in a float mode, the interval twin does not decide hit or miss
//!   (of a scene: which object is seen first); the answer may be wrong.
//! - `inexact_angle`: an angle without an exact cosine and sine sent the problem to f64.
//! - `exact_limits`: the exact numbers went past the exact engine's limits (`auto`): f64.
//! - `unlit_material`: a material is given and no light: it is not used.
//! - `below_f64`: a colour channel (a highlight far below 1) lies below f64's range; its
//!   JSON value is 0 and its `latex` its decimal.

use serde::Serialize;

use crate::document::precision::Fallback;

/// One warning of a document.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, schemars::JsonSchema)]
pub struct Warning {
    /// Its stable id (see the module's list).
    pub id: &'static str,
    /// The step it concerns, as the JSON names it (`hits`, `shading.lights[0].specular`),
    /// or none for the whole document.
    pub step: Option<String>,
    /// The sentence the document prints, in its language, as plain text.
    pub message: String,
}

/// A document's catalogue of sentences, by key (`templates::Strings`, named here by its
/// type so that the warnings stand below the templates that render the views).
type Catalogue = std::collections::BTreeMap<String, String>;

/// What a document warns of: the fallback to f64 (`note`), an undecided float answer
/// (`uncertain`: the step it concerns and the catalogue's key), a material without light.
pub(crate) fn warnings(
    t: &Catalogue,
    precision: &str,
    note: Option<&Fallback>,
    uncertain: Option<(&str, &str)>,
    unlit_material: bool,
) -> Vec<Warning> {
    let say = |key: &str| t.get(key).cloned().unwrap_or_default();
    let precision_name = say(&format!("precision_{precision}"));
    let mut out = Vec::new();
    match note {
        Some(Fallback::Angle(degrees, constructible)) => out.push(Warning {
            id: "inexact_angle",
            step: Some("object_to_world".into()),
            message: say(if *constructible {
                "precision_note_constructible"
            } else {
                "precision_note"
            })
            .replace("ANGLE", &format!("{degrees}°")),
        }),
        Some(Fallback::ExactLimits(what)) => out.push(Warning {
            id: "exact_limits",
            step: None,
            message: say("precision_note_limits")
                .replace("WHAT", &crate::exact::too_large_text(what)),
        }),
        None => {}
    }
    if let Some((step, key)) = uncertain {
        out.push(Warning {
            id: "uncertain_decision",
            step: Some(step.to_owned()),
            message: say(key).replace("PRECISION", &precision_name),
        });
    }
    if unlit_material {
        out.push(Warning {
            id: "unlit_material",
            step: None,
            message: say("unlit_material"),
        });
    }
    out
}

/// The warning of a colour channel below f64's range, at `step`.
pub(crate) fn below_f64(t: &Catalogue, step: String) -> Warning {
    Warning {
        id: "below_f64",
        step: Some(step),
        message: t.get("warning_below_f64").cloned().unwrap_or_default(),
    }
}
