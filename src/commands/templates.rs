//! `templates export` and `example`: the built-in templates and catalogues written into a
//! folder for a teacher to edit, and a built-in example problem file printed.

use super::*;

pub(super) fn export(dir: PathBuf, force: bool) -> Result<(), Failure> {
    // A teacher's edited templates are never replaced without --force.
    let exported = document::template_files();
    let files: Vec<(String, &[u8])> = exported
        .iter()
        .map(|(file, text)| (file.clone(), text.as_bytes()))
        .collect();
    write_all(&dir, "templates export", &files, force, &[])?;
    for (file, _) in &files {
        say!("{}", shown_path(&dir.join(file)));
    }
    Ok(())
}

pub(super) fn example(args: cli::ExampleArgs) -> Result<(), Failure> {
    let cli::ExampleArgs { name, list } = args;
    if list {
        for (name, _) in EXAMPLES {
            say!("{name}");
        }
        return Ok(());
    }
    match EXAMPLES.iter().find(|(n, _)| *n == name) {
        Some((_, text)) => {
            say_raw!("{text}");
            Ok(())
        }
        None => {
            let names: Vec<&str> = EXAMPLES.iter().map(|(n, _)| *n).collect();
            Err(bad_input(tr!(
                "no example named \"{name}\"{hint}; the examples are {names}",
                hint = crate::lang::hint(&name, &names),
                name,
                names = names.join(", ")
            )))
        }
    }
}
