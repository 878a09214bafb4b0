//! `solve`: a problem file (or Situation A) read, its correction written in the format asked, to the terminal or into a folder.

use super::*;

pub(super) fn run(args: cli::SolveArgs) -> Result<(), Failure> {
    let cli::SolveArgs {
        file,
        format,
        lang,
        precision,
        output,
        fragment,
        digits,
        max_exact,
        templates,
        no_figure,
        pixels,
        force,
    } = args;
    let (input, stem, shown) = load_input(file.as_deref())?;
    if pixels {
        let scene = match &input {
            Input::Scene(scene) => Some(scene.as_ref()),
            Input::Problem(_) => None,
        };
        if let Some(refused) = document::pixels::refusal(scene, &shown) {
            return Err(refused.into());
        }
    }
    let options = Options {
        lang,
        precision,
        precision_option: true,
        file: shown,
        digits: usize::from(digits),
        max_exact_len: max_exact,
        fragment,
        templates,
        figure: !no_figure,
        pixels,
        figure_file: output
            .is_some()
            .then(|| format!("{}.png", output::portable_stem(&stem, true))),
        ..Options::new(format)
    };
    let document = document::render_input(&input, &options)?;
    if document.text && output.is_none() {
        say_raw!("{}", String::from_utf8_lossy(&document.body));
        return Ok(());
    }
    // A PDF is never printed to the terminal: without -o it goes to this folder.
    let dir = output.unwrap_or_else(|| PathBuf::from("."));
    let name = format!("{stem}.{}", format.extension());
    let mut files: Vec<(String, &[u8])> = vec![(name.clone(), &document.body)];
    files.extend(
        document
            .files
            .iter()
            .map(|(n, b)| (n.clone(), b.as_slice())),
    );
    write_all(
        &dir,
        &format!("solve {name}"),
        &files,
        force,
        &inputs(file.as_deref()),
    )?;
    Ok(())
}
