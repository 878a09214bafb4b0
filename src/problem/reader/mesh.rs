//! A mesh's geometry in a problem file: the table's `vertices`, `faces` and `normals`, or
//! the obj model its `file` names, which must lie in the problem's folder, read within
//! [`MAX_MODEL_BYTES`], and built once for every object that names it.

use toml::Spanned;

use super::*;

/// The model named `name` in the folder `base` (the problem file's): a relative path
/// that stays inside that folder, through links too. Refused before the file is read, and
/// with one sentence whether or not what it names exists, so that a problem file cannot
/// read (or learn of) a file elsewhere.
fn model_inside(base: &std::path::Path, name: &str) -> Result<std::path::PathBuf, String> {
    use std::path::{Component, Path};
    let outside = || {
        tr!(
            "the model \"{name}\" must be a file in the problem file's folder or below it (a relative path without \"..\", and no link leading out); copy the model there",
            name
        )
    };
    let relative = Path::new(name);
    if name.is_empty()
        || !relative
            .components()
            .all(|c| matches!(c, Component::Normal(_) | Component::CurDir))
    {
        return Err(outside());
    }
    let folder = if base.as_os_str().is_empty() {
        Path::new(".")
    } else {
        base
    };
    // Every link on the way must lead inside the folder (resolved, it is compared with
    // the folder resolved).
    let Ok(root) = std::fs::canonicalize(folder) else {
        return Ok(base.join(name));
    };
    let mut at = root.clone();
    for part in relative.components() {
        at.push(part);
        match std::fs::symlink_metadata(&at) {
            Ok(meta) if meta.file_type().is_symlink() => match std::fs::canonicalize(&at) {
                Ok(target) if target.starts_with(&root) => at = target,
                _ => return Err(outside()),
            },
            // Missing: reported as such when it is read, inside the folder.
            _ => {}
        }
    }
    Ok(base.join(name))
}

/// The most bytes an obj model may have: a model of a million triangles as an exporter
/// writes it (texture coordinates and normals beside the vertices, some 100 MB), with room.
pub const MAX_MODEL_BYTES: u64 = 160 << 20;

impl Params<'_> {
    /// Every point under `key` (`[[x, y, z], …]`, at least one), with the list's span.
    fn take_point_list(
        &mut self,
        key: &str,
        what: &str,
    ) -> Result<Option<Spanned<Vec<Vec3<Exact>>>>, ProblemError> {
        let Some(value) = self.take(key) else {
            return Ok(None);
        };
        let span = value.span();
        let Value::List(items) = value.into_inner() else {
            return Err(self.reader.at(
                &span,
                &tr!("{what} is a list of points [[x, y, z], …]", what),
            ));
        };
        if items.is_empty() {
            return Err(self.reader.at(
                &span,
                &tr!("{what} is empty; give at least one point", what),
            ));
        }
        let each = tr!("each point of {what}", what);
        let points = items
            .into_iter()
            .map(|item| self.vector_of(item, &each).map(Spanned::into_inner))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Some(Spanned::new(span, points)))
    }

    /// The faces under `key`: lists of at least three 1-based vertex indices, each polygon
    /// fan-triangulated; indices into `count` vertices, checked here at their place.
    fn take_faces(
        &mut self,
        key: &str,
        count: usize,
    ) -> Result<Option<Spanned<Vec<[u32; 3]>>>, ProblemError> {
        let Some(value) = self.take(key) else {
            return Ok(None);
        };
        let span = value.span();
        let Value::List(faces) = value.into_inner() else {
            return Err(self.reader.at(
                &span,
                &tr!("the mesh's `faces` is a list of faces [[1, 2, 3], …]"),
            ));
        };
        let mut triangles = Vec::new();
        for face in faces {
            let face_span = face.span();
            let Value::List(corners) = face.into_inner() else {
                return Err(self.reader.at(
                    &face_span,
                    &tr!("each face is a list of vertex numbers [1, 2, 3]"),
                ));
            };
            if corners.len() < 3 {
                return Err(self.reader.at(
                    &face_span,
                    &tr!(
                        "a face needs at least three vertices, found {count}",
                        count = corners.len()
                    ),
                ));
            }
            let mut indices = Vec::new();
            for corner in corners {
                let at = corner.span();
                let index = match corner.into_inner() {
                    Value::Number(Number::Int(i)) => i,
                    _ => {
                        return Err(self
                            .reader
                            .at(&at, &tr!("a face's vertex is a whole number, from 1")));
                    }
                };
                if index < 1 || index as usize > count {
                    return Err(self.reader.at(
                        &at,
                        &tr!("vertex {index} is out of range: the mesh has {count} {count?vertex, numbered|vertices, numbered} from 1", index, count),
                    ));
                }
                indices.push(index as u32 - 1);
            }
            for k in 1..indices.len() - 1 {
                triangles.push([indices[0], indices[k], indices[k + 1]]);
            }
        }
        if triangles.is_empty() {
            return Err(self.reader.at(
                &span,
                &tr!("the mesh's `faces` is empty; give at least one face"),
            ));
        }
        Ok(Some(Spanned::new(span, triangles)))
    }

    /// A mesh from the table (`vertices`, `faces`, `normals`) or from its obj `file`.
    pub(super) fn take_mesh(
        &mut self,
        what: &str,
    ) -> Result<Option<Spanned<MeshInput>>, ProblemError> {
        if let Some(file) = self.take("file") {
            let span = file.span();
            let Value::Number(Number::Text(name)) = file.into_inner() else {
                return Err(self.reader.at(
                    &span,
                    &tr!("the mesh's `file` is a file name in quotes, such as \"model.obj\""),
                ));
            };
            for key in ["vertices", "faces", "normals"] {
                if let Some(v) = self.take(key) {
                    return Err(self.reader.at(
                        &v.span(),
                        &tr!(
                            "{what} is read from its `file`; remove `{key}`, or remove `file`",
                            what,
                            key
                        ),
                    ));
                }
            }
            let base = std::path::Path::new(self.reader.file)
                .parent()
                .unwrap_or(std::path::Path::new(""));
            let path =
                model_inside(base, &name).map_err(|message| self.reader.at(&span, &message))?;
            if let Some((_, mesh)) = self.reader.models.borrow().iter().find(|(p, _)| *p == path) {
                return Ok(Some(Spanned::new(
                    span,
                    MeshInput::Built(BuiltMesh::new(mesh.clone())),
                )));
            }
            let shown = path.display().to_string();
            let bytes = crate::input::read_bytes(&path, MAX_MODEL_BYTES)
                .map_err(|e| self.reader.at(&span, &e.message(&shown, "obj model")))?;
            let text = String::from_utf8(bytes).map_err(|e| {
                self.reader.at(
                    &span,
                    &tr!(
                        "{shown}: byte {at} is not UTF-8; save the model as UTF-8 text",
                        shown,
                        at = e.utf8_error().valid_up_to()
                    ),
                )
            })?;
            // The model's own errors are at its own lines: "pyramid.obj:7:3: …".
            let data = crate::problem::obj::read_obj(&text, &name, &shown)?;
            // The file's text goes before the hierarchy is built.
            drop(text);
            // A triangle's error is at its face's line in the obj file.
            let mesh = Mesh::new(data).map_err(|e| match (e.file, e.at) {
                (Some(file), at) => ProblemError {
                    limit: false,
                    file,
                    place: at.map(|(line, column)| Place { line, column }),
                    message: e.message,
                },
                (None, _) => self.reader.at(&span, &e.message),
            })?;
            self.reader.models.borrow_mut().push((path, mesh.clone()));
            return Ok(Some(Spanned::new(
                span,
                MeshInput::Built(BuiltMesh::new(mesh)),
            )));
        }
        let Some(vertices) = self.take_point_list("vertices", &tr!("{what}'s `vertices`", what))?
        else {
            return Ok(None);
        };
        let count = vertices.get_ref().len();
        let Some(faces) = self.take_faces("faces", count)? else {
            return Err(self.reader.at(
                &vertices.span(),
                &tr!(
                    "{what} needs `faces = [[1, 2, 3], …]` beside its vertices",
                    what
                ),
            ));
        };
        let span = faces.span();
        let triangles = faces.into_inner();
        let normals = match self.take_point_list("normals", &tr!("{what}'s `normals`", what))? {
            None => None,
            Some(n) if n.get_ref().len() != count => {
                return Err(self.reader.at(
                    &n.span(),
                    &tr!("{what} has {count} {count?vertex|vertices} and {normals} {normals?normal|normals}; give one normal per vertex", what, count, normals = n.get_ref().len()),
                ));
            }
            Some(n) => Some((
                n.into_inner(),
                triangles.iter().copied().map(Some).collect(),
            )),
        };
        Ok(Some(Spanned::new(
            span,
            MeshInput::Data(Box::new(MeshData {
                vertices: vertices.into_inner(),
                triangles,
                normals,
                names: Vec::new(),
                source: None,
            })),
        )))
    }
}
