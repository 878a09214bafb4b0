//! Helpers for the tests of lit scenes: a scene's English Markdown correction without its
//! figure, and a sentence of the English catalogue.

use raysteps::problem::Input;

/// The English Markdown correction of the problem file `toml`, without its figure.
pub fn document(toml: &str) -> String {
    let input = Input::from_toml(toml, "lit.toml").unwrap();
    let options = raysteps::document::Options {
        lang: Some(raysteps::problem::Lang::En),
        figure: false,
        ..raysteps::document::Options::new(raysteps::document::Format::Markdown)
    };
    raysteps::document::render_input_text(&input, &options).unwrap()
}

/// The English catalogue's sentence `key`.
pub fn say(key: &str) -> String {
    raysteps::document::strings(raysteps::problem::Lang::En, None).unwrap()[key].clone()
}
