//! What a shape reads from its table in a problem file, without knowing the file: the
//! shape asks [`ShapeParams`] for its keys by name and gets exact values with the spans
//! where the file gives them, and refuses a degenerate one at its span. The problem's
//! reader implements it (and so the file format stays the problem's); a shape's error
//! comes back as a [`ParamError`], to which the reader adds the file's name. A mesh's
//! geometry comes as [`MeshData`], from the table or an obj model the reader reads.

use std::ops::Range;

use toml::Spanned;

use crate::exact::Exact;
use crate::geometry::linalg::Vec3;

/// A point of a shape's parameters, with where the file gives it.
pub type Point = Spanned<Vec3<Exact>>;

/// Why a shape's parameters are refused: one sentence, at a line and column of the file
/// when it has one.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParamError {
    /// The file the place is in, when it is not the problem file (a mesh's obj model).
    pub file: Option<String>,
    /// (line, column), from 1.
    pub at: Option<(usize, usize)>,
    /// The sentence.
    pub message: String,
}

/// The keys of a shape's table left for the shape, which takes those it reads. `what`
/// names a value in error sentences ("the plane's normal").
pub trait ShapeParams {
    /// The vector under `key` (three numbers), with its span, when the file gives one.
    fn vector(&mut self, key: &str, what: &str) -> Result<Option<Point>, ParamError>;

    /// The `count` points under `key` (`[[x, y, z], …]`), with the list's span.
    fn points(
        &mut self,
        key: &str,
        count: usize,
        what: &str,
    ) -> Result<Option<Spanned<Vec<Point>>>, ParamError>;

    /// The number under `key` (an integer, a decimal or an exact expression string), with
    /// its span, when the file gives one.
    fn number(&mut self, key: &str, what: &str) -> Result<Option<Spanned<Exact>>, ParamError>;

    /// The boolean under `key`, with its span, when the file gives one.
    fn boolean(&mut self, key: &str, what: &str) -> Result<Option<Spanned<bool>>, ParamError>;

    /// A mesh's geometry: `vertices`, `faces` and `normals` from the table, or the obj model
    /// under `file`, read (relative to the problem file, within the input limits) and built
    /// by the problem's reader once for all the objects that name it; with the span of the
    /// faces or of the file's name.
    fn mesh(&mut self, what: &str) -> Result<Option<Spanned<MeshInput>>, ParamError>;

    /// An error for a required key the shape does not find: at the file's `shape = …`.
    fn missing(&self, message: &str) -> ParamError;

    /// An error at `span` of the problem file.
    fn error_at(&self, span: &Range<usize>, message: &str) -> ParamError;
}

/// Normals given at the corners: the normals, and for each triangle its three corners'
/// indices into them, or none for a triangle read flat (an obj face without normals, or
/// with normals at some corners only). A mesh may mix smooth and flat triangles.
pub type CornerNormals<S> = (Vec<Vec3<S>>, Vec<Option<[u32; 3]>>);

/// A mesh as [`ShapeParams::mesh`] gives it: the geometry of a table, or the mesh an obj
/// file was built into, whose triangles and hierarchy every object naming the file shares.
#[derive(Clone, Debug)]
pub enum MeshInput {
    /// The geometry of a problem file's table.
    Data(Box<MeshData>),
    /// An obj file's mesh, built once.
    Built(BuiltMesh),
}

/// A mesh the reader built (a `mesh::Mesh`), handed to the mesh shape as it is: held
/// opaquely, so that this module, which every shape reads its keys through, stands below
/// the shapes and names none of them.
#[derive(Clone)]
pub struct BuiltMesh(std::sync::Arc<dyn std::any::Any + Send + Sync>);

impl BuiltMesh {
    /// A built mesh, held opaquely.
    pub fn new<M: std::any::Any + Send + Sync>(mesh: M) -> BuiltMesh {
        BuiltMesh(std::sync::Arc::new(mesh))
    }

    /// The mesh, if it is an `M`.
    pub fn get<M: Clone + 'static>(&self) -> Option<M> {
        self.0.downcast_ref::<M>().cloned()
    }
}

impl std::fmt::Debug for BuiltMesh {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("BuiltMesh")
    }
}

/// A mesh's geometry as a problem file or an obj file gives it, before its hierarchy.
#[derive(Clone, Debug, PartialEq)]
pub struct MeshData {
    /// The vertices, indexed from 0.
    pub vertices: Vec<Vec3<Exact>>,
    /// 0-based vertex indices.
    pub triangles: Vec<[u32; 3]>,
    /// The normals at the triangles' corners, when any triangle gives them.
    pub normals: Option<CornerNormals<Exact>>,
    /// The names of runs of triangles (obj `g` and `o`): the first triangle of each run.
    pub names: Vec<(u32, String)>,
    /// Where it was read from, and what of it was not geometry.
    pub source: Option<MeshSource>,
}

/// The obj file a mesh was read from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MeshSource {
    /// The file's name as the problem file gives it.
    pub file: String,
    /// The file as messages name it (its path from the working folder).
    pub shown: String,
    /// Lines ignored, by their keyword, in the order first met: ("vt", 12), ("s", 1).
    pub ignored: Vec<(String, usize)>,
    /// The line (from 1) of the face each triangle comes from, in the triangles' order.
    pub lines: Vec<u32>,
    /// The lines of the faces that give normals at some corners and not at others, read
    /// flat.
    pub partial_normals: Vec<u32>,
}
