//! The integration tests, one crate: each file a module, linked once (thirty separately
//! linked test binaries took most of CI's build), run in parallel by `cargo nextest run`.
//! The memory ceiling's test stays its own crate: it installs a global allocator.

mod attacks;
mod book;
mod check;
mod cli;
mod common;
mod compare;
mod contract;
mod cross_check;
mod documents;
mod exact;
mod exact_laws;
mod exact_trig;
mod exercise;
mod figure;
mod formats;
mod fuzz_corpus;
mod groups;
mod hardening;
mod hostile;
mod interval;
mod languages;
mod levels;
mod meshes;
mod messages;
mod mistakes;
mod moodle;
mod output;
mod pdf_fit;
mod pixels;
mod properties;
mod refraction;
mod scenes;
mod schema;
mod sentences;
mod shading;
mod shapes;
mod situation_a;
mod snapshots;
mod stability;
mod templates;
mod tools;
mod variants;
mod vectors;
