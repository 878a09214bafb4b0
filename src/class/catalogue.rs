//! The catalogue of mistakes as a reader sees it (`raysteps mistakes`, docs/mistakes.md):
//! every mistake `check` names in a step ([`Mistake::EVERY`]) and every one `compare` names
//! in an image ([`crate::class::compare::CATALOGUE`]), each with its stable id, its name,
//! what the correction says of it and, for a step's, the steps it can explain. Made from
//! the code's own lists and the language catalogues, so it cannot leave one out.

use serde::Serialize;

use crate::class::check::Mistake;
use crate::class::check::mistake::mistake_text;
use crate::class::compare::CATALOGUE;
use crate::document::{ReportError, Strings};
use crate::problem::Lang;

/// One mistake of the catalogue.
#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct Entry {
    /// The stable id the JSON writes.
    pub id: String,
    /// Its short name, in the run's language.
    pub name: String,
    /// What the correction says of it.
    pub says: String,
    /// The steps it can explain (empty for an image's mistake).
    pub steps: Vec<&'static str>,
}

/// The whole catalogue: the steps' mistakes, then the images'.
#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct Catalogue {
    /// The mistakes `check`, the exercise page and the quiz name in a step.
    pub steps: Vec<Entry>,
    /// The mistakes `compare` names in an image.
    pub images: Vec<Entry>,
}

/// The catalogue string `key`, or the key itself where the catalogue has none.
pub(crate) fn get(t: &Strings, key: &str) -> String {
    t.get(key).cloned().unwrap_or_else(|| key.to_owned())
}

/// The catalogue in the language of `t`.
pub fn catalogue(t: &Strings) -> Catalogue {
    let steps = Mistake::EVERY
        .iter()
        .map(|m| Entry {
            id: m.key().to_owned(),
            name: get(t, &format!("name_{}", m.key())),
            says: mistake_text(t, *m, ""),
            steps: m.steps().to_vec(),
        })
        .collect();
    let images = CATALOGUE
        .iter()
        .map(|m| {
            let text = get(t, &format!("image_mistake_{}", m.name()));
            Entry {
                id: m.name().to_owned(),
                name: text.clone(),
                says: text,
                steps: Vec::new(),
            }
        })
        .collect();
    Catalogue { steps, images }
}

/// A cell of a Markdown table: its text with the table's separator escaped.
fn cell(text: &str) -> String {
    text.replace('|', "\\|")
}

/// `text` with its first letter in capitals.
pub(crate) fn capitalised(text: &str) -> String {
    let mut chars = text.chars();
    chars.next().map_or_else(String::new, |c| {
        c.to_uppercase().collect::<String>() + chars.as_str()
    })
}

/// The catalogue as a Markdown document in `lang`: a table of the steps' mistakes, then
/// one of the images'.
pub fn markdown(lang: Lang, templates: Option<&std::path::Path>) -> Result<String, ReportError> {
    let t = crate::document::strings(lang, templates)?;
    let c = catalogue(&t);
    let mut out = format!(
        "# {}\n\n{}\n\n## {}\n\n",
        get(&t, "catalogue_title"),
        get(&t, "catalogue_intro"),
        get(&t, "catalogue_steps_heading")
    );
    out += &format!(
        "`quantities`: {}. {}\n\n",
        get(&t, "catalogue_quantities"),
        get(&t, "catalogue_light_star")
    );
    out += &format!(
        "| {} | {} | {} | {} |\n|---|---|---|---|\n",
        capitalised(&get(&t, "catalogue_id")),
        capitalised(&get(&t, "catalogue_name")),
        capitalised(&get(&t, "catalogue_explains")),
        capitalised(&get(&t, "catalogue_says")),
    );
    for e in &c.steps {
        let steps: Vec<String> = e.steps.iter().map(|s| format!("`{s}`")).collect();
        out += &format!(
            "| `{}` | {} | {} | {} |\n",
            e.id,
            cell(&capitalised(&e.name)),
            steps.join(", "),
            cell(&capitalised(&e.says)),
        );
    }
    out += &format!(
        "\n## {}\n\n| {} | {} |\n|---|---|\n",
        get(&t, "catalogue_images_heading"),
        capitalised(&get(&t, "catalogue_id")),
        capitalised(&get(&t, "catalogue_name")),
    );
    for e in &c.images {
        out += &format!("| `{}` | {} |\n", e.id, cell(&capitalised(&e.name)));
    }
    Ok(out)
}
