//! `exercise`: a self-check page of a problem (or the image task of a scene), printed or written into a folder.

use super::*;
use crate::class::{compare, exercise};

pub(super) fn run(args: cli::ExerciseArgs) -> Result<(), Failure> {
    let cli::ExerciseArgs {
        file,
        output,
        lang,
        steps,
        image,
        reveal,
        judging,
        templates,
        force,
    } = args;
    let (input, stem, shown) = load_input(file.as_deref())?;
    let options = Options {
        lang,
        file: shown,
        templates,
        ..Options::new(document::Format::Html)
    };
    let page = if image {
        compare::image_page(&input, &options)?
    } else {
        let spec = exercise::Exercise {
            steps,
            reveal,
            judging: judging.judging(),
        };
        exercise::exercise_page_of(&input, &spec, &options, None)?
    };
    match output {
        None => say_raw!("{page}"),
        Some(dir) => write_all(
            &dir,
            "exercise",
            &[(format!("{stem}.html"), page.as_bytes())],
            force,
            &inputs(file.as_deref()),
        )?,
    }
    Ok(())
}
