//! `variants`: seeded variants of a template, with their sheet, key, figures, pages or Moodle quiz, written into a folder.

use super::*;
use crate::class::{exercise, moodle, sheet, variants};

pub(super) fn run(args: cli::VariantsArgs) -> Result<(), Failure> {
    let cli::VariantsArgs {
        template,
        count,
        seed,
        output,
        format,
        lang,
        judging,
        templates,
        no_figure,
        force,
    } = args;
    let (text, shown) = read_input(&template, "variants template")?;
    let variants = variants::generate(&text, &shown, count as usize, seed)
        .map_err(|e| bad_input(e.to_string()))?;
    let title = variants
        .first()
        .and_then(|v| v.title(lang.unwrap_or_default()));
    let mut files: Vec<(String, Vec<u8>)> = variants
        .iter()
        .map(|v| {
            (
                format!("variant-{:02}.toml", v.number),
                v.toml.clone().into_bytes(),
            )
        })
        .collect();
    // The obj models the variants read, copied beside them: each variant's `file` names
    // its model relative to itself, as it did beside the template.
    let base = template.parent().unwrap_or(Path::new(""));
    let mut models: Vec<String> = Vec::new();
    for v in &variants {
        for file in v.model_files() {
            if !models.contains(&file) {
                models.push(file);
            }
        }
    }
    for file in models {
        let normal = Path::new(&file)
            .components()
            .filter(|c| !matches!(c, std::path::Component::CurDir))
            .collect::<PathBuf>();
        let shown = base.join(&normal).display().to_string();
        let bytes = input::read_bytes(&base.join(&normal), crate::problem::MAX_MODEL_BYTES)
            .map_err(|e| bad_input(e.message(&shown, "obj model")))?;
        files.push((normal.display().to_string(), bytes));
    }
    let class_format = match format {
        cli::VariantsFormat::Moodle | cli::VariantsFormat::Exercise => None,
        cli::VariantsFormat::Md => Some(document::Format::Markdown),
        cli::VariantsFormat::Tex => Some(document::Format::Latex),
        cli::VariantsFormat::Html => Some(document::Format::Html),
    };
    let options = Options {
        lang,
        file: shown.clone(),
        templates,
        figure: !no_figure,
        ..Options::new(class_format.unwrap_or(document::Format::Html))
    };
    let judging = judging.judging();
    match (format, class_format) {
        (_, Some(_)) => {
            let class = sheet::sheet_and_key(&variants, title.as_deref(), &options)?;
            let ext = options.format.extension();
            files.push((format!("sheet.{ext}"), class.sheet.into_bytes()));
            files.push((format!("key.{ext}"), class.key.into_bytes()));
            files.extend(class.figures);
        }
        (cli::VariantsFormat::Exercise, None) => {
            let spec = exercise::Exercise {
                steps: None,
                reveal: exercise::Reveal::default(),
                judging,
            };
            let pages = exercise::variant_pages(&variants, title.as_deref(), &spec, &options)?;
            files.extend(pages.into_iter().map(|(n, p)| (n, p.into_bytes())));
        }
        (_, None) => {
            let quiz = moodle::moodle_xml(
                &variants,
                title.as_deref().unwrap_or("raysteps"),
                judging,
                &options,
            )?;
            files.push(("quiz.xml".into(), quiz.into_bytes()));
        }
    }
    let refs: Vec<(String, &[u8])> = files
        .iter()
        .map(|(n, b)| (n.clone(), b.as_slice()))
        .collect();
    // One set per format: a class's Markdown key and its Moodle quiz side by side; the
    // variants' problem files, which both write, go with the latest.
    let set = format!(
        "variants {}",
        clap::ValueEnum::to_possible_value(&format)
            .map_or_else(String::new, |v| v.get_name().to_owned())
    );
    write_all(&output, &set, &refs, force, &[&template])?;
    for (name, _) in &files {
        say!("{}", shown_path(&output.join(name)));
    }
    Ok(())
}
