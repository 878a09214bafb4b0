//! `schema`: the JSON Schema of each JSON output, generated from the very types that write
//! it (schemars), so that the schema cannot drift from the output. docs/schema/ holds the
//! same files; a test keeps them equal and validates every example's output against them.

use schemars::JsonSchema;

use super::*;
use crate::cli::SchemaName;
use crate::contract::Versioned;

/// What `solve --format json` writes: a problem's solution or a scene's, told apart by
/// their keys (a scene has `objects`, a problem `object_to_world`).
#[derive(JsonSchema)]
#[serde(untagged)]
#[allow(dead_code)] // only its schema is used: the outputs are written by their own types
enum SolveOutput {
    /// One object and a ray.
    Problem(Box<Versioned<crate::document::view::SolutionJson>>),
    /// A scene: its objects, the visible hit, its shading.
    Scene(Box<Versioned<crate::document::scene_view::SceneJson>>),
}

/// The schema of `output`, as the JSON text published in docs/schema/.
pub fn text(output: SchemaName) -> String {
    let generator = crate::contract::schema_generator();
    let schema = match output {
        SchemaName::Solve => generator.into_root_schema_for::<SolveOutput>(),
        SchemaName::Check => {
            generator.into_root_schema_for::<Versioned<crate::class::check::Report>>()
        }
        SchemaName::Compare => {
            generator.into_root_schema_for::<Versioned<crate::class::compare::Comparison>>()
        }
        SchemaName::Accuracy => {
            generator.into_root_schema_for::<Versioned<crate::accuracy::Tables>>()
        }
        SchemaName::AccuracyRandom => {
            generator.into_root_schema_for::<Versioned<crate::accuracy::random::Report>>()
        }
        SchemaName::Error => generator.into_root_schema_for::<Versioned<ErrorJson>>(),
        SchemaName::Manifest => crate::output::manifest_schema(),
        SchemaName::Mistakes => {
            generator.into_root_schema_for::<Versioned<crate::class::catalogue::Catalogue>>()
        }
        SchemaName::Vectors => {
            generator.into_root_schema_for::<Versioned<crate::class::vectors::Suite>>()
        }
    };
    let mut value = schema.to_value();
    if let Some(map) = value.as_object_mut() {
        map.insert(
            "$id".to_owned(),
            serde_json::Value::String(format!(
                "https://raysteps.invalid/schema/v{}/{}.schema.json",
                crate::contract::SCHEMA_VERSION,
                output.name()
            )),
        );
    }
    serde_json::to_string_pretty(&value).unwrap_or_default() + "\n"
}

/// `mistakes`: the catalogue, as Markdown or JSON.
pub(super) fn mistakes(
    lang: Option<crate::problem::Lang>,
    format: cli::TableFormat,
) -> Result<(), Failure> {
    let lang = lang.unwrap_or_default();
    match format {
        cli::TableFormat::Md => {
            let text = crate::class::catalogue::markdown(lang, None)?;
            say_raw!("{text}");
        }
        cli::TableFormat::Json => {
            let t = crate::document::strings(lang, None)?;
            let json = Versioned::new(crate::class::catalogue::catalogue(&t))
                .pretty()
                .map_err(|e| internal(e.to_string()))?;
            say_raw!("{json}");
        }
    }
    Ok(())
}

pub(super) fn print(output: SchemaName) -> Result<(), Failure> {
    say_raw!("{}", text(output));
    Ok(())
}
