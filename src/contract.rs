//! The JSON contract with programs: every JSON raysteps writes (solve, check, compare,
//! accuracy, an error, a folder's manifest) begins with `schema_version`, and each has a
//! JSON Schema generated from the Rust types that write it (`raysteps schema NAME`,
//! published in `docs/schema/`).
//!
//! The compatibility rule: within one `schema_version`, a release may add a key (an
//! object's new field, an enum's new value where the schema says values may be added), and
//! never removes, renames or changes the type of one; anything else raises the version. A
//! reader that ignores the keys it does not know keeps working across a version's releases.

use schemars::JsonSchema;
use serde::Serialize;

/// The version of every JSON output's shape. Raised when a key is removed, renamed or
/// changes its type (see the module's compatibility rule).
pub const SCHEMA_VERSION: u32 = 1;

/// A JSON output, its `schema_version` first and its own keys after.
#[derive(Serialize, JsonSchema)]
pub struct Versioned<T> {
    /// The version of this output's shape ([`SCHEMA_VERSION`]).
    pub schema_version: u32,
    /// The output's own keys, beside the version.
    #[serde(flatten)]
    pub body: T,
}

impl<T: Serialize> Versioned<T> {
    /// `body` under the current version.
    pub fn new(body: T) -> Versioned<T> {
        Versioned {
            schema_version: SCHEMA_VERSION,
            body,
        }
    }

    /// The output as indented JSON, ending in a newline.
    pub fn pretty(&self) -> Result<String, serde_json::Error> {
        serde_json::to_string_pretty(self).map(|s| s + "\n")
    }
}

/// The generator of the published schemas: JSON Schema 2020-12, describing what raysteps
/// writes (serialisation), not what it would read.
pub fn schema_generator() -> schemars::SchemaGenerator {
    schemars::generate::SchemaSettings::draft2020_12()
        .for_serialize()
        .into_generator()
}
