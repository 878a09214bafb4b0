//! The templates and catalogues documents are rendered from: the built-in ones, embedded
//! with `include_str!`, each replaceable by the file of the same path in a teacher's folder
//! (`--templates DIR`), as zola's templates are.
//!
//! One template per document and format (`solution.md`, `solution.tex`, `page.html`,
//! `exercise.html`, `sheet.*`, `key.*`; `statement.md` is the statement both the
//! correction and the exercise page include), one partial per shape and format (`shape/<name>.<fmt>`, owned by
//! the shape), one catalogue of sentences per language (`strings/<lang>.toml`). A
//! template only ever receives a serialisable view.
//!
//! Templates are compiled on first use, each with the templates it includes (a template
//! includes only its own format's): a JSON solve compiles none, a one-object Markdown
//! correction `solution.md`, `statement.md` and its shape's partial, not the scene's
//! templates. A teacher's broken template is reported by the first command that uses it.

use std::borrow::Cow;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, OnceLock};

use serde::Serialize;

use crate::document::ReportError;
use crate::document::view::{DocumentView, ShapeText};
use crate::geometry::shape::SHAPES;
use crate::problem::Lang;

/// The built-in templates: (name, file in a templates folder, text).
pub const TEMPLATES: &[(&str, &str, &str)] = &[
    (
        "statement.md",
        "statement.md.tera",
        include_str!("../../templates/statement.md.tera"),
    ),
    (
        "solution.md",
        "solution.md.tera",
        include_str!("../../templates/solution.md.tera"),
    ),
    (
        "solution.tex",
        "solution.tex.tera",
        include_str!("../../templates/solution.tex.tera"),
    ),
    (
        "page.html",
        "page.html.tera",
        include_str!("../../templates/page.html.tera"),
    ),
    (
        "scene_statement.md",
        "scene_statement.md.tera",
        include_str!("../../templates/scene_statement.md.tera"),
    ),
    (
        "scene_statement.tex",
        "scene_statement.tex.tera",
        include_str!("../../templates/scene_statement.tex.tera"),
    ),
    (
        "scene.md",
        "scene.md.tera",
        include_str!("../../templates/scene.md.tera"),
    ),
    (
        "scene.tex",
        "scene.tex.tera",
        include_str!("../../templates/scene.tex.tera"),
    ),
    (
        "scene.html",
        "scene.html.tera",
        include_str!("../../templates/scene.html.tera"),
    ),
    (
        "shape/revolved.md",
        "shape/revolved.md.tera",
        include_str!("../../templates/shape/revolved.md.tera"),
    ),
    (
        "shape/revolved.tex",
        "shape/revolved.tex.tera",
        include_str!("../../templates/shape/revolved.tex.tera"),
    ),
    (
        "exercise.html",
        "exercise.html.tera",
        include_str!("../../templates/exercise.html.tera"),
    ),
    (
        "image.html",
        "image.html.tera",
        include_str!("../../templates/image.html.tera"),
    ),
    (
        "sheet.md",
        "sheet.md.tera",
        include_str!("../../templates/sheet.md.tera"),
    ),
    (
        "key.md",
        "key.md.tera",
        include_str!("../../templates/key.md.tera"),
    ),
    (
        "sheet.tex",
        "sheet.tex.tera",
        include_str!("../../templates/sheet.tex.tera"),
    ),
    (
        "key.tex",
        "key.tex.tera",
        include_str!("../../templates/key.tex.tera"),
    ),
];

/// The built-in catalogues: (language, file in a templates folder, text).
pub const CATALOGUES: &[(Lang, &str, &str)] = &[
    (
        Lang::Fr,
        "strings/fr.toml",
        include_str!("../../templates/strings/fr.toml"),
    ),
    (
        Lang::En,
        "strings/en.toml",
        include_str!("../../templates/strings/en.toml"),
    ),
];

/// Every built-in template (documents, then shape partials): (name, file, text).
fn all_templates() -> Vec<(String, String, &'static str)> {
    let documents = TEMPLATES
        .iter()
        .map(|(name, file, text)| ((*name).to_owned(), (*file).to_owned(), *text));
    let partials = SHAPES.iter().flat_map(|shape| {
        shape.templates.iter().map(|(fmt, text)| {
            let name = format!("shape/{}.{fmt}", shape.name);
            (name.clone(), format!("{name}.tera"), *text)
        })
    });
    documents.chain(partials).collect()
}

/// The built-in templates and catalogues as (path in a templates folder, text), to write
/// into a folder as a starting point.
pub fn template_files() -> Vec<(String, &'static str)> {
    all_templates()
        .into_iter()
        .map(|(_, file, text)| (file, text))
        .chain(CATALOGUES.iter().map(|(_, f, t)| ((*f).to_owned(), *t)))
        .collect()
}

/// The text of a template or catalogue: the teacher's file when the folder has one.
fn source(
    dir: Option<&Path>,
    file: &str,
    builtin: &'static str,
) -> Result<(String, Cow<'static, str>), ReportError> {
    if let Some(dir) = dir {
        let path = dir.join(file);
        if std::fs::symlink_metadata(&path).is_ok() {
            let shown = path.display().to_string();
            inside_folder(dir, &path, &shown)?;
            let text = crate::input::read_text(&path)
                .map_err(|e| ReportError::Template(e.message(&shown, "template")))?;
            return Ok((shown, Cow::Owned(text)));
        }
    }
    Ok((format!("built-in {file}"), Cow::Borrowed(builtin)))
}

/// Refuses a template or catalogue that is, or lies under, a symbolic link leading out of
/// the templates folder (`solution.md.tera → /etc/passwd`, a linked `shape/` folder): a
/// template pack is read as what it holds, never as a way to read the machine's files.
fn inside_folder(dir: &Path, path: &Path, shown: &str) -> Result<(), ReportError> {
    let outside = || {
        ReportError::Template(format!(
            "{shown}: a link to a file outside the templates folder {}; copy the file into \
             the folder instead of linking to it",
            dir.display()
        ))
    };
    let (Ok(root), Ok(real)) = (std::fs::canonicalize(dir), std::fs::canonicalize(path)) else {
        // A dangling link, or one the system will not resolve.
        return Err(outside());
    };
    if real.starts_with(&root) {
        Ok(())
    } else {
        Err(outside())
    }
}

/// The catalogue of `lang` for a document written by `escaper`: a teacher's sentences
/// made safe for its format (see `escape::latex_sentence`); the built-in ones as they are.
pub fn strings_for(
    lang: Lang,
    dir: Option<&Path>,
    escaper: &crate::document::escape::TextEscaper,
) -> Result<Strings, ReportError> {
    let t = strings(lang, dir)?;
    match (dir, escaper.sentence) {
        (Some(_), Some(sentence)) => Ok(t
            .into_iter()
            .map(|(k, v)| {
                let v = sentence(&k, &v);
                (k, v)
            })
            .collect()),
        _ => Ok(t),
    }
}

/// The sentences of one language, by key.
pub type Strings = BTreeMap<String, String>;

/// The language catalogue: the teacher's file in `dir` when there is one.
pub fn strings(lang: Lang, dir: Option<&Path>) -> Result<Strings, ReportError> {
    let index = CATALOGUES
        .iter()
        .position(|(l, _, _)| *l == lang)
        .expect("a catalogue per language");
    let (_, file, builtin) = CATALOGUES[index];
    let (shown, text) = source(dir, file, builtin)?;
    let parse = |text: &str| {
        toml::from_str::<Strings>(text).map_err(|e| {
            let message = e.message().trim_end().trim_end_matches('.').to_owned();
            let at = e.span().map_or_else(
                || shown.clone(),
                |span| {
                    let place = crate::problem::Place::of(text, span.start);
                    format!("{shown}:{}:{}", place.line, place.column)
                },
            );
            ReportError::Template(tr!(
                "{at}: {message}; a catalogue is `key = \"sentence\"` lines",
                at,
                message
            ))
        })
    };
    if let Cow::Owned(text) = &text {
        let strings = parse(text)?;
        // Every sentence the documents may print: a key left out would print nothing.
        let built_in = strings_built_in(index, &parse)?;
        let missing: Vec<&String> = built_in
            .keys()
            .filter(|k| !strings.contains_key(*k))
            .collect();
        if !missing.is_empty() {
            const NAMED: usize = 5;
            let mut keys: Vec<String> = missing
                .iter()
                .take(NAMED)
                .map(|k| format!("`{k}`"))
                .collect();
            if missing.len() > NAMED {
                keys.push(format!("{} more", missing.len() - NAMED));
            }
            let (them, keys) = match keys.len() {
                1 => ("it", keys.join("")),
                _ => ("them", keys.join(", ")),
            };
            return Err(ReportError::Template(format!(
                "{shown}: no sentence for {keys}; add {them} (the built-in catalogue, which \
                 `raysteps templates export DIR` writes, has every key), or remove the file to \
                 use the built-in one"
            )));
        }
        return Ok(strings);
    }
    strings_built_in(index, &parse)
}

/// The built-in catalogue of `CATALOGUES[index]`, parsed once a process (a document asks for
/// it several times; parsing it was a tenth of a correction's time).
fn strings_built_in(
    index: usize,
    parse: &dyn Fn(&str) -> Result<Strings, ReportError>,
) -> Result<Strings, ReportError> {
    static BUILT_IN: [OnceLock<Strings>; CATALOGUES.len()] =
        [const { OnceLock::new() }; CATALOGUES.len()];
    let slot = &BUILT_IN[index];
    if let Some(strings) = slot.get() {
        return Ok(strings.clone());
    }
    let strings: Strings = parse(CATALOGUES[index].2)?;
    Ok(slot.get_or_init(|| strings).clone())
}

/// The formats templates are written in; a template includes only its own format's.
const FORMATS: [&str; 3] = ["md", "tex", "html"];

/// The format of a template: what its name ends with (`shape/cone.tex` is `tex`).
fn format_of(name: &str) -> &str {
    name.rsplit('.').next().unwrap_or("")
}

/// The names a template's text includes: each `{% include "name" %}` (with or without the
/// whitespace-trimming dashes).
fn included_names(text: &str) -> Vec<&str> {
    text.split("{%")
        .skip(1)
        .filter_map(|tag| {
            let tag = tag.split("%}").next()?.trim_start_matches('-').trim_start();
            let rest = tag.strip_prefix("include")?.trim_start();
            let rest = rest.strip_prefix('"')?;
            rest.split('"').next()
        })
        .collect()
}

/// One template compiled with the templates it includes, and for each the name errors show
/// (the teacher's file, or "built-in …").
struct Compiled {
    tera: tera::Tera,
    shown: BTreeMap<String, String>,
}

impl Compiled {
    /// `root` and, before it, every template it includes, transitively; where that fails
    /// (a teacher's template includes one the scan above cannot see) every template of
    /// `root`'s format.
    fn parse(dir: Option<&Path>, root: &str) -> Result<Compiled, String> {
        let all = all_templates();
        let mut order: Vec<(String, String, Cow<'static, str>)> = Vec::new();
        let mut pending = vec![(root.to_owned(), false)];
        // The templates whose includes are being added: one met again includes itself.
        let mut expanding: Vec<String> = Vec::new();
        // Depth first, each template after the ones it includes (tera checks an include
        // when the template is added).
        while let Some((name, expanded)) = pending.pop() {
            if order.iter().any(|(n, ..)| *n == name) {
                continue;
            }
            if let Some(at) = expanding
                .iter()
                .position(|n| *n == name)
                .filter(|_| !expanded)
            {
                let chain = expanding[at..].join("\" includes \"");
                let shown = all
                    .iter()
                    .find(|(n, ..)| *n == name)
                    .and_then(|(_, file, builtin)| source(dir, file, builtin).ok())
                    .map_or_else(|| name.clone(), |(shown, _)| shown);
                return Err(format!(
                    "{shown}: \"{chain}\" includes \"{name}\" again: a template cannot include itself; \
                     remove one of these includes"
                ));
            }
            let Some((_, file, builtin)) = all.iter().find(|(n, ..)| *n == name) else {
                return Compiled::parse_format(dir, format_of(root));
            };
            let (shown, text) = source(dir, file, builtin).map_err(|e| e.to_string())?;
            let includes: Vec<String> = included_names(&text)
                .into_iter()
                .filter(|n| !order.iter().any(|(done, ..)| done == n))
                .map(str::to_owned)
                .collect();
            if expanded || includes.is_empty() {
                order.push((name, shown, text));
            } else {
                expanding.push(name.clone());
                pending.push((name, true));
                pending.extend(includes.into_iter().map(|n| (n, false)));
            }
        }
        let mut tera = tera::Tera::new();
        let mut shown_names = BTreeMap::new();
        for (name, shown, text) in order {
            if let Err(e) = tera.add_raw_template(&name, &text) {
                // The whole format, in case the template includes one the scan cannot see;
                // if that fails too, the error is this template's.
                return Compiled::parse_format(dir, format_of(root))
                    .map_err(|_| template_error(&shown, &shown_names, &e));
            }
            shown_names.insert(name, shown);
        }
        Ok(Compiled {
            tera,
            shown: shown_names,
        })
    }

    /// Every template of one format.
    fn parse_format(dir: Option<&Path>, format: &str) -> Result<Compiled, String> {
        let mut tera = tera::Tera::new();
        let mut shown_names = BTreeMap::new();
        for (name, file, builtin) in all_templates() {
            if format_of(&name) != format {
                continue;
            }
            let (shown, text) = source(dir, &file, builtin).map_err(|e| e.to_string())?;
            tera.add_raw_template(&name, &text)
                .map_err(|e| template_error(&shown, &shown_names, &e))?;
            shown_names.insert(name, shown);
        }
        Ok(Compiled {
            tera,
            shown: shown_names,
        })
    }
}

/// The templates: the built-in ones, each replaced by the file of its path in a teacher's
/// folder, each compiled (with what it includes) when it is first rendered.
pub struct Templates {
    dir: Option<PathBuf>,
    compiled: Mutex<BTreeMap<String, Arc<Result<Compiled, String>>>>,
}

impl Templates {
    /// The built-in templates, each replaced by the file in `dir` that has its path. They
    /// are kept for the whole process, the built-ins and each folder's, so that each
    /// template is compiled at most once (a class's hundreds of documents compile a
    /// teacher's templates once, as one document does): a folder's template is read when
    /// it is first used, and an edit after that is seen by the next process. Nothing is read
    /// yet: a template's error comes with its first use.
    pub fn load(dir: Option<&Path>) -> Arc<Templates> {
        static BUILT_IN: OnceLock<Arc<Templates>> = OnceLock::new();
        static FOLDERS: Mutex<BTreeMap<PathBuf, Arc<Templates>>> = Mutex::new(BTreeMap::new());
        let new = || Templates {
            dir: dir.map(Path::to_path_buf),
            compiled: Mutex::default(),
        };
        match dir {
            None => Arc::clone(BUILT_IN.get_or_init(|| Arc::new(new()))),
            Some(dir) => Arc::clone(
                FOLDERS
                    .lock()
                    .unwrap_or_else(|e| e.into_inner())
                    .entry(dir.to_path_buf())
                    .or_insert_with(|| Arc::new(new())),
            ),
        }
    }

    /// The compiled template `name`, compiling it on first use.
    fn compiled(&self, name: &str) -> Result<Arc<Result<Compiled, String>>, ReportError> {
        if !FORMATS.contains(&format_of(name)) {
            return Err(ReportError::Internal(format!(
                "no template format for {name}"
            )));
        }
        // Compiled under the lock: parallel documents wait for the first to compile it
        // rather than each compiling it again.
        let mut compiled = self.compiled.lock().unwrap_or_else(|e| e.into_inner());
        Ok(Arc::clone(compiled.entry(name.to_owned()).or_insert_with(
            || Arc::new(Compiled::parse(self.dir.as_deref(), name)),
        )))
    }

    /// Renders the template `name` with `context`.
    pub fn render(&self, name: &str, context: &impl Serialize) -> Result<String, ReportError> {
        let compiled = self.compiled(name)?;
        let compiled = compiled
            .as_ref()
            .as_ref()
            .map_err(|e| ReportError::Template(e.clone()))?;
        let context = tera::Context::from_serialize(context)
            .map_err(|e| ReportError::Internal(error_chain(&e)))?;
        let shown = compiled.shown.get(name).map_or(name, String::as_str);
        let rendered = match &self.dir {
            // A teacher's folder: a limit reached while rendering names the template.
            Some(_) => crate::limits::in_template(shown, || compiled.tera.render(name, &context)),
            None => compiled.tera.render(name, &context),
        };
        rendered.map_err(|e| ReportError::Template(template_error(shown, &compiled.shown, &e)))
    }

    /// The shape's partial `shape/<name>.<ext>`, rendered for each of its parts (the
    /// statement only when `statement` asks for it: a correction whose problem has a
    /// statement of its own does not show the generated one). The partial receives the
    /// shape's `work`, the `hits`, the sentences `t` and `part`.
    pub fn shape_text(
        &self,
        view: &DocumentView,
        t: &Strings,
        ext: &str,
        statement: bool,
    ) -> Result<ShapeText, ReportError> {
        #[derive(Serialize)]
        struct Partial<'a> {
            work: &'a serde_json::Value,
            hits: &'a [crate::document::view::HitShown],
            t: &'a Strings,
            part: &'static str,
            /// The shape's name, for the sentences shared by shapes (`caps_<shape>`).
            shape: &'a str,
            /// How the statement says the object is placed (its `PLACED`): by the
            /// transformations listed after it, or not moved when none is given (every
            /// step the identity: M = I).
            placed: &'a str,
        }
        let placed = t
            .get(if view.placement.is_empty() {
                "placed_unmoved"
            } else {
                "placed_by_transformations"
            })
            .map_or("", String::as_str);
        let name = format!("shape/{}.{ext}", view.shape);
        // Each part ends where its text ends; the document template lays out what follows.
        let part = |part: &'static str| {
            let context = Partial {
                work: &view.work,
                hits: &view.hits,
                t,
                part,
                shape: view.shape,
                placed,
            };
            Ok::<_, ReportError>(self.render(&name, &context)?.trim_end().to_owned())
        };
        Ok(ShapeText {
            statement: if statement {
                part("statement")?
            } else {
                String::new()
            },
            intersection: part("intersection")?,
        })
    }
}

/// A template's error on one line, as a compiler's: `file:line:column: what`, and what to do.
/// Tera reports it on several lines (the message, ` --> name:line:column`, the source line
/// underlined), which a terminal would show with its line breaks escaped.
/// `shown` is the file of the template being compiled or rendered; an error located in a
/// template it includes names that one's file, from `files`.
fn template_error(shown: &str, files: &BTreeMap<String, String>, e: &tera::Error) -> String {
    let text = error_chain(e);
    let mut message = Vec::new();
    let mut place = None;
    let mut file = shown;
    for line in text.lines() {
        let line = line.trim();
        if let Some(at) = line.strip_prefix("-->") {
            // `name:line:column`; the name is the template's, the file is `shown`.
            let mut parts = at.trim().rsplitn(3, ':');
            if let (Some(column), Some(row)) = (parts.next(), parts.next()) {
                place = Some(format!("{row}:{column}"));
            }
            if let Some(name) = parts.next().and_then(|name| files.get(name)) {
                file = name;
            }
            break;
        }
        if !line.is_empty() {
            message.push(line.strip_prefix("error:").unwrap_or(line).trim());
        }
    }
    let message = message.join(" ");
    let message = message.trim_end_matches('.');
    let at = place.map_or_else(|| file.to_owned(), |p| format!("{file}:{p}"));
    tr!(
        "{at}: {message}; correct the template, or remove it from the templates folder to use the built-in one",
        at,
        message
    )
}

/// An error and its sources, on one line.
pub fn error_chain(e: &dyn std::error::Error) -> String {
    let mut text = e.to_string();
    let mut source = e.source();
    while let Some(s) = source {
        text.push_str(": ");
        text.push_str(&s.to_string());
        source = s.source();
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_includes_of_a_template_are_found_and_nothing_else() {
        let text = "{% include \"statement.md\" %}\n{%- include \"shape/revolved.md\" -%}\n\
                    \\includegraphics{x} {{ include }} {% if a %}{% endif %}\n{%include \"c\"%}";
        assert_eq!(
            included_names(text),
            ["statement.md", "shape/revolved.md", "c"]
        );
        assert!(included_names("no tags at all").is_empty());
    }

    #[test]
    fn every_built_in_template_compiles_alone_with_its_includes() {
        for (name, ..) in all_templates() {
            let compiled = Compiled::parse(None, &name).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert!(compiled.shown.contains_key(&name), "{name}");
            // Only its own includes: the scene's templates are not in a correction's.
            if name == "solution.md" {
                let names: Vec<&String> = compiled.shown.keys().collect();
                assert_eq!(names, ["solution.md", "statement.md"]);
            }
        }
    }
}
