//! `compare`: a student's image read and compared with the scene's camera image, the report printed or written with its pictures.

use super::*;
use crate::class::compare;

pub(super) fn run(args: cli::CompareArgs) -> Result<(), Failure> {
    let cli::CompareArgs {
        scene,
        image,
        output,
        pixels,
        format,
        lang,
        templates,
        force,
    } = args;
    let (input, stem, shown) = load_input(Some(&scene))?;
    let image_shown = image.display().to_string();
    let bytes = if image == Path::new("-") {
        input::stdin_bytes(input::MAX_IMAGE_BYTES)
    } else {
        input::read_bytes(&image, input::MAX_IMAGE_BYTES)
    }
    .map_err(|e| bad_input(e.message(&image_shown, "image")))?;
    let student = crate::figure::raster::Raster::read(&bytes)
        .map_err(|e| bad_input(format!("{image_shown}: {e}")))?;
    // The file's bytes go before the comparison's images are made.
    drop(bytes);
    let lang = lang.or(input.lang()).unwrap_or_default();
    let comparison = compare::compare(compare::Request {
        input: &input,
        file: &shown,
        student,
        image_file: &image_shown,
        pixels: &pixels,
        format: format.format(),
        lang,
        templates: templates.clone(),
    })?;
    let names = compare::Names {
        scene: shown.clone(),
        image: image_shown,
    };
    // The report is the scene's and the image's: two students' images of one scene
    // compared into one folder keep each their report and pictures.
    let image_stem = match image.file_stem() {
        Some(s) if image != Path::new("-") => output::portable_stem(&s.to_string_lossy(), true),
        _ => "image".to_owned(),
    };
    let report_stem = format!("{stem}-{image_stem}-compare");
    let (report, pictures) = compare::report(
        &comparison,
        format.format(),
        lang,
        &names,
        templates.as_deref(),
        output.is_some().then_some(report_stem.as_str()),
    )?;
    match &output {
        None if format == cli::CompareFormat::Md => say_raw!("{}", terminal_lines(&report)),
        None => say_raw!("{report}"),
        Some(dir) => {
            let name = format!("{report_stem}.{}", format.extension());
            let mut files: Vec<(String, &[u8])> = vec![(name.clone(), report.as_bytes())];
            files.extend(pictures.iter().map(|(n, b)| (n.clone(), b.as_slice())));
            let keep = [scene.as_path(), image.as_path()];
            write_all(dir, &format!("compare {name}"), &files, force, &keep)?;
        }
    }
    if comparison.differing == 0 {
        Ok(())
    } else {
        Err(Failure::new(crate::status::WRONG, String::new()))
    }
}
