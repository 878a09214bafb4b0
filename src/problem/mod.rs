//! The typed problem: one unit object moved into the world, and one ray. Every input is
//! exact, as the teacher wrote it; each precision mode converts from here.
//!
//! The folder owns the problem file format: the model here, the file's types as written
//! (`raw`, read with serde), the reader that validates them into a typed [`Problem`] or
//! [`Scene`] (`reader`), the shapes' view of their keys (`params`), the obj models a mesh
//! reads (`obj`), and the built-in examples (`examples`). Every error names the file, the line
//! and the column, and says what to do.
//!
//! ```toml
//! title = "Situation A"          # optional
//! statement = "..."              # optional Markdown
//! lang = "fr"                    # optional: "fr" (default) or "en"
//! [object]
//! shape = "sphere"               # or "plane": point = [..] and normal = [..], both or
//!                                # neither (the plane y = 0)
//! scale = [3, 2, 1]              # or one number; default [1, 1, 1]
//! rotate = [0, 0, 45]            # degrees about x, y, z; default [0, 0, 0]
//! translate = [-3, 1, 0]         # default [0, 0, 0]
//! # or: transform = [{ scale = [2, 1, 1] }, { shear = [1, 0, 0, 0, 0, 0] }, { rotate_x = 90 }]
//! [ray]
//! origin = [3, 4, 0]
//! direction = [-2, -1, 0]
//! ```
//! A number is an integer, a decimal (taken exactly, from its text), or a string holding an
//! exact expression ("1/3", "sqrt(2)/2").

mod examples;
mod model;
pub mod obj;
mod raw;
mod reader;

pub use crate::geometry::shape::Point;
pub use examples::{EXAMPLES, SITUATION_A_TOML};
pub use model::*;
pub use reader::{MAX_MODEL_BYTES, Params};
