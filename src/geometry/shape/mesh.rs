//! A triangle mesh of object space: the slides' "modèle 3D (obj)", its triangles met through
//! a bounding volume hierarchy, each by Möller–Trumbore's test (the triangle's own code,
//! `shape::triangle`), the hit carrying the triangle's index as its face.
//!
//! The hierarchy is built once from the triangles' centroids: a node's box is the min and
//! max of its triangles' vertices, exact in exact arithmetic; a node of more than
//! [`LEAF_SIZE`] triangles is split at the middle of its box's longest axis (at the median
//! when the middle leaves one side empty). A ray meets a box by the slab method (as the
//! cube, with the box's bounds): per axis t = (lo − o)/d and (hi − o)/d, or, on an axis the
//! ray is parallel to, inside when lo ≤ o ≤ hi (on the boundary counts); the box is hit
//! when max t_min ≤ min t_max (no t > 0 condition, as the cube). A box the ray misses
//! culls every triangle under it. In a float mode each box is widened by a few units of
//! roundoff, so that a rounded box never culls a triangle the ray meets.
//!
//! Flat triangle normal: normalise(e2 × e1), e1 = p2 − p1, e2 = p3 − p1 (the book's). Smooth
//! triangle (normals given, one per corner, obj `vn`): n = n2·u + n3·v + n1·(1 − u − v),
//! with u, v the hit's barycentric coordinates, normalised. A mesh is an open surface: it
//! has no inside (a ray meets the back of a triangle from outside).
//!
//! Problem file: `vertices = [[x, y, z], …]`, `faces = [[1, 2, 3], …]` (1-based, as in obj;
//! a polygon of more than three fan-triangulated), optional `normals = [[x, y, z], …]`
//! (one per vertex: smooth); or `file = "model.obj"`, read by the problem's reader.

use std::cmp::Ordering;
use std::sync::Arc;

use serde_json::json;

use crate::exact::{ArithError, Exact};
use crate::geometry::linalg::Vec3;
use crate::geometry::scalar::Scalar;
pub use crate::geometry::shape::params::{
    BuiltMesh, CornerNormals, MeshData, MeshInput, MeshSource,
};
use crate::geometry::shape::params::{ParamError, ShapeParams};
use crate::geometry::shape::triangle::{Barycentric, Triangle};
use crate::geometry::shape::{
    Bounds, Face, Formulas, Hits, NormalPart, Ray, Record, Shape, ShapeError, ShapeHit, ShapeSpec,
    ShowNumbers, Silent, Work,
};

/// The most triangles in a leaf of the hierarchy.
pub const LEAF_SIZE: usize = 8;

/// Coordinate-wise `f(a, b)`.
trait Map2 {
    fn map2(self, other: Self, f: impl Fn(f64, f64) -> f64) -> Self;
}

impl Map2 for [f64; 3] {
    fn map2(self, other: [f64; 3], f: impl Fn(f64, f64) -> f64) -> [f64; 3] {
        std::array::from_fn(|k| f(self[k], other[k]))
    }
}

/// The most triangles a mesh may have.
pub const MAX_TRIANGLES: usize = 1_000_000;

/// The most vertices, and the most normals, a mesh may have: a closed model of a million
/// triangles has about half a million vertices, and each exact point costs some 600 bytes
/// with its share of the hierarchy, so that a model at every limit fits the memory limit.
pub const MAX_POINTS: usize = 520_000;

/// The most rows of tested triangles and boxes a correction shows; the rest are counted.
pub const SHOWN_ROWS: usize = 16;

/// A node of the hierarchy: its box, and its two children or its run of triangles (in the
/// hierarchy's order, [`Mesh::order`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Node<S> {
    /// The box's lower corner.
    pub min: Vec3<S>,
    /// The box's upper corner.
    pub max: Vec3<S>,
    /// A leaf's triangles, or an inner node's children.
    pub kind: NodeKind,
}

/// What a node of the hierarchy holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NodeKind {
    /// A run of triangles in the hierarchy's order.
    Leaf {
        /// The run's first position in [`Mesh::order`].
        first: u32,
        /// How many triangles it holds.
        count: u32,
    },
    /// Two children.
    Inner {
        /// The left child's index in the nodes.
        left: u32,
        /// The right child's index in the nodes.
        right: u32,
    },
}

/// A triangle mesh with its hierarchy. The large parts are shared: cloning a mesh (a scene
/// cloned for another pixel) copies no triangle.
#[derive(Clone, Debug, PartialEq)]
pub struct Mesh<S = Exact> {
    /// The vertices, indexed from 0.
    pub vertices: Arc<Vec<Vec3<S>>>,
    /// Each triangle's three vertex indices.
    pub triangles: Arc<Vec<[u32; 3]>>,
    /// The corners' normals, when the mesh is smooth somewhere.
    pub normals: Option<Arc<CornerNormals<S>>>,
    /// The obj file's group and object names (`g`, `o`), each with the first triangle it names.
    pub names: Arc<Vec<(u32, String)>>,
    /// The obj file the mesh was read from, if any.
    pub source: Option<Arc<MeshSource>>,
    /// The bounding-volume hierarchy, its root first.
    pub nodes: Arc<Vec<Node<S>>>,
    /// The triangles' indices in the order the leaves hold them.
    pub order: Arc<Vec<u32>>,
    /// The mesh in each precision it was asked in, shared by its clones: the objects that
    /// name one obj file convert it once a mode.
    pub(crate) converted: Converted,
}

/// A mesh's conversions to other precisions, by the precision's type (see
/// [`Mesh::in_precision`]). Not part of the mesh's value: two meshes are equal whatever
/// they have been converted to.
#[derive(Clone, Default)]
pub(crate) struct Converted(Arc<std::sync::Mutex<Vec<(std::any::TypeId, AnyMesh)>>>);

/// A mesh in some precision, for [`Converted`] to hold meshes of several.
type AnyMesh = Arc<dyn std::any::Any + Send + Sync>;

impl PartialEq for Converted {
    fn eq(&self, _: &Converted) -> bool {
        true
    }
}

impl std::fmt::Debug for Converted {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Converted")
    }
}

/// A box met by the slab method: per axis (t_min, t_max), or None for an axis the ray is
/// parallel to with whether the origin lies within the slab there.
#[derive(Clone, Debug, PartialEq)]
pub struct BoxTest<S> {
    /// The node tested.
    pub node: u32,
    /// Per axis: the slab's (t_min, t_max), or for an axis the ray is parallel to, whether the origin lies within the slab.
    pub axes: [Result<(S, S), bool>; 3],
    /// max t_min and min t_max over the axes the ray crosses (None when it crosses none).
    pub enter: Option<S>,
    /// The smallest exit over the crossed axes.
    pub exit: Option<S>,
    /// Whether the ray meets the box.
    pub hit: bool,
}

/// One triangle tested: its index and Möller–Trumbore's work.
#[derive(Clone, Debug, PartialEq)]
pub struct TriangleTest<S> {
    /// Its index, from 0.
    pub triangle: u32,
    /// Möller–Trumbore's steps.
    pub work: Barycentric<S>,
}

/// What meeting the mesh computed: the boxes tested (the whole mesh's first), the
/// triangles tested, in the order tested, and how many triangles the boxes culled.
#[derive(Clone, Debug, PartialEq)]
pub struct MeshWork<S> {
    /// The mesh's triangles and its box (its vertices' min and max).
    pub triangles: usize,
    /// The mesh's box: its lower corner.
    pub box_min: Vec3<S>,
    /// Its upper corner.
    pub box_max: Vec3<S>,
    /// The boxes tested, the whole mesh's first.
    pub boxes: Vec<BoxTest<S>>,
    /// The triangles tested, in order.
    pub tested: Vec<TriangleTest<S>>,
    /// How many triangles the missed boxes culled.
    pub culled: usize,
    /// exit − enter of each box tested, det and the barycentric margins of each triangle:
    /// the signs the decision rests on.
    margins: Vec<S>,
}

impl<S: Scalar> Work<S> for MeshWork<S> {
    const NAMES: &'static [&'static str] = &[];

    fn values(&self) -> Vec<&S> {
        Vec::new()
    }

    fn deciding(&self) -> Vec<&S> {
        self.margins
            .iter()
            .chain(self.tested.iter().flat_map(|t| t.work.margins.iter()))
            .collect()
    }

    fn is_finite(&self, _: Formulas) -> bool {
        self.tested.iter().all(|t| t.work.det.is_finite())
    }

    fn details(&self, show: &impl ShowNumbers) -> Vec<(&'static str, serde_json::Value)> {
        let option = |x: &Option<S>| x.as_ref().map(|x| show.number(x));
        vec![
            ("triangles", json!(self.triangles)),
            (
                "bounding_box",
                json!({"min": show.vector(&self.box_min), "max": show.vector(&self.box_max)}),
            ),
            ("box_hit", json!(self.boxes.first().is_some_and(|b| b.hit))),
            (
                "tested",
                self.tested
                    .iter()
                    .map(|t| {
                        json!({
                            "triangle": t.triangle,
                            "det": show.number(&t.work.det),
                            "u": option(&t.work.u),
                            "v": option(&t.work.v),
                            "t": option(&t.work.t),
                        })
                    })
                    .collect(),
            ),
        ]
    }
}

impl Mesh {
    /// The mesh of `data` with its hierarchy. Refuses an index past the vertices and a
    /// triangle whose corners are on one line, naming the triangle (from 1), or, for a
    /// model read from an obj file, that file and the face's line.
    pub fn new(data: MeshData) -> Result<Mesh, ParamError> {
        let plain = |message: String| ParamError {
            file: None,
            at: None,
            message,
        };
        if data.triangles.is_empty() {
            return Err(plain(tr!(
                "the mesh has no face; give at least one triangle"
            )));
        }
        if data.triangles.len() > MAX_TRIANGLES {
            return Err(plain(tr!(
                "the mesh has {count} triangles, more than the {MAX_TRIANGLES} raysteps reads",
                count = data.triangles.len(),
                MAX_TRIANGLES
            )));
        }
        // A triangle's error: at its face's line in the obj file, else by its number.
        let at_face = |k: usize, in_file: String, numbered: String| match data
            .source
            .as_ref()
            .and_then(|s| Some((s, *s.lines.get(k)?)))
        {
            Some((source, line)) => ParamError {
                file: Some(source.shown.clone()),
                at: Some((line as usize, 1)),
                message: in_file,
            },
            None => plain(numbered),
        };
        let approx: Vec<[f64; 3]> = data
            .vertices
            .iter()
            .map(|v| [v.x.to_f64(), v.y.to_f64(), v.z.to_f64()])
            .collect();
        for (k, t) in data.triangles.iter().enumerate() {
            if let Some(i) = t.iter().find(|&&i| i as usize >= data.vertices.len()) {
                return Err(plain(tr!(
                    "face {face} names vertex {vertex}, and there {count?is|are} {count} {count?vertex|vertices}",
                    face = k + 1,
                    vertex = i + 1,
                    count = data.vertices.len()
                )));
            }
            // Far from zero in f64 (whose rounding is some 10⁻¹⁶ of the sizes), the cross
            // product is not zero exactly; near it, it is decided exactly.
            let [fa, fb, fc] = t.map(|i| approx[i as usize]);
            let (e1, e2) = (fb.map2(fa, |x, y| x - y), fc.map2(fa, |x, y| x - y));
            let cross = [
                e1[1] * e2[2] - e1[2] * e2[1],
                e1[2] * e2[0] - e1[0] * e2[2],
                e1[0] * e2[1] - e1[1] * e2[0],
            ];
            let scale = e1.iter().map(|x| x.abs()).fold(0.0, f64::max)
                * e2.iter().map(|x| x.abs()).fold(0.0, f64::max);
            let clearly = cross.iter().any(|x| x.abs() > 1e-9 * scale);
            let [a, b, c] = t.map(|i| &data.vertices[i as usize]);
            if !clearly && b.sub(a).cross(&c.sub(a)).is_zero() {
                let [a, b, c] = t.map(|i| i + 1);
                return Err(at_face(
                    k,
                    tr!(
                        "this face has its corners on one line (vertices {a}, {b}, {c}); remove it or move a vertex",
                        a,
                        b,
                        c
                    ),
                    tr!(
                        "face {face} has its corners on one line (vertices {a}, {b}, {c}); remove it or move a vertex",
                        face = k + 1,
                        a,
                        b,
                        c
                    ),
                ));
            }
        }
        if let Some((normals, corners)) = &data.normals {
            for (k, c) in corners.iter().enumerate() {
                let Some(c) = c else { continue };
                if let Some(i) = c.iter().find(|&&i| i as usize >= normals.len()) {
                    return Err(plain(tr!(
                        "face {face} names normal {normal}, and there {count?is|are} {count} {count?normal|normals}",
                        face = k + 1,
                        normal = i + 1,
                        count = normals.len()
                    )));
                }
                if c.iter().any(|&i| normals[i as usize].is_zero()) {
                    return Err(at_face(
                        k,
                        tr!(
                            "this face has a zero normal at a corner; give each vertex a normal of nonzero length"
                        ),
                        tr!(
                            "face {face} has a zero normal at a corner; give each vertex a normal of nonzero length",
                            face = k + 1
                        ),
                    ));
                }
            }
        }
        let (nodes, order) = hierarchy(&data.vertices, &data.triangles);
        Ok(Mesh {
            vertices: Arc::new(data.vertices),
            triangles: Arc::new(data.triangles),
            normals: data.normals.map(Arc::new),
            names: Arc::new(data.names),
            source: data.source.map(Arc::new),
            nodes: Arc::new(nodes),
            order: Arc::new(order),
            converted: Converted::default(),
        })
    }

    /// The mesh in the precision `S`, converted once for all the mesh's clones (32 objects
    /// naming one model of 100,000 triangles hold one copy of it in each mode); the exact
    /// mesh is itself.
    pub fn in_precision<S: Scalar>(&self) -> Mesh<S> {
        if let Some(same) = (self as &dyn std::any::Any).downcast_ref::<Mesh<S>>() {
            return same.clone();
        }
        let key = std::any::TypeId::of::<S>();
        let mut converted = self.converted.0.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(mesh) = converted
            .iter()
            .find(|(k, _)| *k == key)
            .and_then(|(_, m)| m.downcast_ref::<Mesh<S>>())
        {
            return mesh.clone();
        }
        let mesh = Shape::<Exact>::map_scalars(self, &S::from_exact);
        converted.push((key, Arc::new(mesh.clone())));
        mesh
    }
}

/// A point's coordinate `k` (0: x, 1: y, 2: z), borrowed.
fn axis<S>(v: &Vec3<S>, k: usize) -> &S {
    match k {
        0 => &v.x,
        1 => &v.y,
        _ => &v.z,
    }
}

/// `a < b` for exact numbers, by their nearest f64 first (rounding is monotone: distinct
/// f64 values order the numbers), exactly when those are equal.
fn less(a: &Exact, b: &Exact, fa: f64, fb: f64) -> bool {
    if fa != fb {
        return fa < fb;
    }
    (b.clone() - a).sign() == Ordering::Greater
}

/// The hierarchy of the triangles: nodes (the root first) and the triangles' order. The
/// split is chosen on f64 centroids (any split is a valid hierarchy); the boxes are exact,
/// computed bottom-up: a leaf's from its triangles' vertices, an inner node's from its
/// children's.
fn hierarchy(vertices: &[Vec3<Exact>], triangles: &[[u32; 3]]) -> (Vec<Node<Exact>>, Vec<u32>) {
    let approx: Vec<[f64; 3]> = vertices
        .iter()
        .map(|v| v.to_array().map(|c| c.to_f64()))
        .collect();
    let centroids: Vec<[f64; 3]> = triangles
        .iter()
        .map(|t| {
            std::array::from_fn(|k| t.iter().map(|&i| approx[i as usize][k]).sum::<f64>() / 3.0)
        })
        .collect();
    let mut order: Vec<u32> = (0..triangles.len() as u32).collect();
    let mut kinds = vec![NodeKind::Leaf {
        first: 0,
        count: triangles.len() as u32,
    }];
    let mut pending = vec![0usize];
    while let Some(n) = pending.pop() {
        let NodeKind::Leaf { first, count } = kinds[n] else {
            continue;
        };
        let (first, count) = (first as usize, count as usize);
        if count <= LEAF_SIZE {
            continue;
        }
        let run = &mut order[first..first + count];
        // The longest axis of the centroids' extent, split at its middle.
        let lo: [f64; 3] = std::array::from_fn(|k| {
            run.iter()
                .map(|&t| centroids[t as usize][k])
                .fold(f64::INFINITY, f64::min)
        });
        let hi: [f64; 3] = std::array::from_fn(|k| {
            run.iter()
                .map(|&t| centroids[t as usize][k])
                .fold(f64::NEG_INFINITY, f64::max)
        });
        let axis = (0..3)
            .max_by(|&a, &b| (hi[a] - lo[a]).total_cmp(&(hi[b] - lo[b])))
            .unwrap_or(0);
        let middle = (lo[axis] + hi[axis]) / 2.0;
        run.sort_by(|&a, &b| centroids[a as usize][axis].total_cmp(&centroids[b as usize][axis]));
        let mut split = run.partition_point(|&t| centroids[t as usize][axis] < middle);
        if split == 0 || split == count {
            split = count / 2;
        }
        let left = kinds.len() as u32;
        kinds.push(NodeKind::Leaf {
            first: first as u32,
            count: split as u32,
        });
        kinds.push(NodeKind::Leaf {
            first: (first + split) as u32,
            count: (count - split) as u32,
        });
        kinds[n] = NodeKind::Inner {
            left,
            right: left + 1,
        };
        pending.push(left as usize);
        pending.push(left as usize + 1);
    }
    // The boxes, children before parents (a child's index is above its parent's), as
    // vertex indices of each coordinate's minimum and maximum.
    let mut extremes: Vec<[[u32; 3]; 2]> = vec![[[0; 3]; 2]; kinds.len()];
    let pick = |a: u32, b: u32, k: usize, low: bool| -> u32 {
        let (ex, ey) = (
            axis(&vertices[a as usize], k),
            axis(&vertices[b as usize], k),
        );
        let (fx, fy) = (approx[a as usize][k], approx[b as usize][k]);
        let b_wins = if low {
            less(ey, ex, fy, fx)
        } else {
            less(ex, ey, fx, fy)
        };
        if b_wins { b } else { a }
    };
    for n in (0..kinds.len()).rev() {
        extremes[n] = match kinds[n] {
            NodeKind::Leaf { first, count } => {
                let run = &order[first as usize..(first + count) as usize];
                let start = triangles[run[0] as usize][0];
                let [mut lo, mut hi] = [[start; 3]; 2];
                for &t in run {
                    for &i in &triangles[t as usize] {
                        lo = std::array::from_fn(|k| pick(lo[k], i, k, true));
                        hi = std::array::from_fn(|k| pick(hi[k], i, k, false));
                    }
                }
                [lo, hi]
            }
            NodeKind::Inner { left, right } => {
                let (l, r) = (extremes[left as usize], extremes[right as usize]);
                let mut e = l;
                for k in 0..3 {
                    e[0][k] = pick(l[0][k], r[0][k], k, true);
                    e[1][k] = pick(l[1][k], r[1][k], k, false);
                }
                e
            }
        };
    }
    let coordinate = |i: u32, k: usize| axis(&vertices[i as usize], k).clone();
    let nodes = kinds
        .into_iter()
        .zip(extremes)
        .map(|(kind, [lo, hi])| Node {
            min: Vec3::new(
                coordinate(lo[0], 0),
                coordinate(lo[1], 1),
                coordinate(lo[2], 2),
            ),
            max: Vec3::new(
                coordinate(hi[0], 0),
                coordinate(hi[1], 1),
                coordinate(hi[2], 2),
            ),
            kind,
        })
        .collect();
    (nodes, order)
}

impl<S: Scalar> Mesh<S> {
    /// Triangle `k` as a triangle shape.
    pub fn triangle(&self, k: u32) -> Triangle<S> {
        let t = self.triangles[k as usize];
        Triangle {
            vertices: t.map(|i| self.vertices[i as usize].clone()),
        }
    }

    /// Whether the statement lists the mesh, a teaching mesh: at most [`SHOWN_ROWS`]
    /// triangles, on at most three times as many vertices.
    fn listed(&self) -> bool {
        self.triangles.len() <= SHOWN_ROWS && self.vertices.len() <= 3 * SHOWN_ROWS
    }

    /// The indices of triangle `k`'s corner normals, when it is smooth.
    fn corner_normals(&self, k: u32) -> Option<[u32; 3]> {
        self.normals.as_ref().and_then(|n| n.1[k as usize])
    }

    /// Whether each corner's normal is its vertex's (normal k at vertex k), or there are
    /// none: the statement then gives one normal a vertex.
    fn normals_by_vertex(&self) -> bool {
        self.normals.as_ref().is_none_or(|n| {
            n.1.iter()
                .zip(self.triangles.iter())
                .all(|(c, t)| c.as_ref() == Some(t))
        })
    }

    /// How many triangles the subtree of `node` holds.
    fn count(&self, node: u32) -> usize {
        match self.nodes[node as usize].kind {
            NodeKind::Leaf { count, .. } => count as usize,
            NodeKind::Inner { left, right } => self.count(left) + self.count(right),
        }
    }

    /// The slab test of node `node`'s box.
    fn box_test<R: Record>(
        &self,
        node: u32,
        ray: &Ray<S>,
    ) -> Result<(bool, Option<BoxTest<S>>), ShapeError> {
        let n = &self.nodes[node as usize];
        slab_test::<S, R>(&n.min, &n.max, ray, node)
    }
}

impl<S: Scalar> Shape<S> for Mesh<S> {
    type Work = MeshWork<S>;
    type In<T: Scalar> = Mesh<T>;
    const NAME: &'static str = "mesh";
    const WORK_KEY: &'static str = "mesh";
    const BARYCENTRIC: bool = true;

    fn intersect<R: Record>(
        &self,
        ray: &Ray<S>,
        formulas: Formulas,
        hits: &mut Hits<ShapeHit<S>>,
    ) -> Result<Option<MeshWork<S>>, ShapeError> {
        let mut work = R::keep(|| MeshWork {
            triangles: self.triangles.len(),
            box_min: self.nodes[0].min.clone(),
            box_max: self.nodes[0].max.clone(),
            boxes: Vec::new(),
            tested: Vec::new(),
            culled: 0,
            margins: Vec::new(),
        });
        let mut stack: smallvec::SmallVec<[u32; 64]> = smallvec::smallvec![0];
        let mut found: Hits<ShapeHit<S>> = Hits::new();
        while let Some(node) = stack.pop() {
            let (hit, test) = self.box_test::<R>(node, ray)?;
            if let (Some(w), Some(test)) = (&mut work, test) {
                if let (Some(e), Some(x)) = (&test.enter, &test.exit) {
                    w.margins.push(x.clone() - e);
                }
                if !hit {
                    w.culled += self.count(node);
                }
                w.boxes.push(test);
            }
            if !hit {
                continue;
            }
            match self.nodes[node as usize].kind {
                NodeKind::Inner { left, right } => {
                    stack.push(right);
                    stack.push(left);
                }
                NodeKind::Leaf { first, count } => {
                    for &k in &self.order[first as usize..(first + count) as usize] {
                        let before = found.len();
                        let tested = self.triangle(k).intersect::<R>(ray, formulas, &mut found)?;
                        for h in &mut found[before..] {
                            h.face = Face(k);
                        }
                        if let (Some(w), Some(tested)) = (&mut work, tested) {
                            w.tested.push(TriangleTest {
                                triangle: k,
                                work: tested,
                            });
                        }
                    }
                }
            }
        }
        // By ascending t; at equal t, the lower triangle index.
        found.sort_by(|a, b| match (a.t.clone() - &b.t).sign() {
            Ordering::Equal => a.face.cmp(&b.face),
            other => other,
        });
        hits.extend(found);
        if let Some(w) = &mut work {
            w.tested.sort_by_key(|t| t.triangle);
        }
        Ok(work)
    }

    fn normal_at(
        &self,
        point: &Vec3<S>,
        face: Option<Face>,
        formulas: Formulas,
    ) -> Result<Vec3<S>, ArithError> {
        let k = face.map_or(0, |f| f.0);
        let triangle = self.triangle(k);
        let Some((normals, Some(corners))) = self.normals.as_ref().map(|n| (&n.0, n.1[k as usize]))
        else {
            return triangle.normal_at(point, None, formulas);
        };
        // The point's barycentric coordinates: point − p1 = u·e1 + v·e2.
        let [p1, p2, p3] = &triangle.vertices;
        let (e1, e2, w) = (p2.sub(p1), p3.sub(p1), point.sub(p1));
        let (d00, d01, d11) = (e1.dot(&e1), e1.dot(&e2), e2.dot(&e2));
        let (d20, d21) = (w.dot(&e1), w.dot(&e2));
        let denominator = d00.clone() * &d11 - &(d01.clone() * &d01);
        let u = (d11 * &d20 - &(d01.clone() * &d21)).checked_div(&denominator)?;
        let v = (d00 * &d21 - &(d01 * &d20)).checked_div(&denominator)?;
        let [n1, n2, n3] = corners.map(|i| &normals[i as usize]);
        let rest = S::from_i64(1) - &u - &v;
        let n = n2.scale(&u).add(&n3.scale(&v)).add(&n1.scale(&rest));
        // Corner normals that cancel at the point: no normal there, the zero vector as for
        // the cone's apex, which the correction says in words.
        if n.is_zero() {
            return Ok(n);
        }
        n.normalized()
    }

    fn geometric_normal(&self, face: Option<Face>) -> Option<Vec3<S>> {
        let k = face?.0;
        self.corner_normals(k)?;
        let [p1, p2, p3] = self.triangle(k).vertices;
        Some(p3.sub(&p1).cross(&p2.sub(&p1)))
    }

    fn flat(&self, face: Option<Face>) -> bool {
        match face {
            Some(Face(k)) => self.corner_normals(k).is_none(),
            None => self.normals.is_none(),
        }
    }

    fn normal_parts(&self) -> Vec<NormalPart<S>> {
        // The smooth triangles' interpolated normals turn from point to point; each flat
        // triangle has its one normal.
        let (smooth, flat): (Vec<u32>, Vec<u32>) =
            (0..self.triangles.len() as u32).partition(|&k| self.corner_normals(k).is_some());
        let mut parts: Vec<NormalPart<S>> = flat
            .into_iter()
            .map(|k| {
                let [p1, p2, p3] = self.triangle(k).vertices;
                NormalPart::flat(vec![Face(k)], p3.sub(&p1).cross(&p2.sub(&p1)))
            })
            .collect();
        if !smooth.is_empty() {
            parts.push(NormalPart::every_direction(
                smooth.into_iter().map(Face).collect(),
            ));
        }
        parts
    }

    fn face_name(&self, _: Face) -> Option<&'static str> {
        None
    }

    fn element(&self, face: Face) -> Option<u32> {
        Some(face.0)
    }

    fn triangle_corners(&self, face: Face) -> Option<[Vec3<S>; 3]> {
        (face.0 < self.triangles.len() as u32).then(|| self.triangle(face.0).vertices)
    }

    fn extent(&self) -> Option<[Vec3<S>; 2]> {
        Some([self.nodes[0].min.clone(), self.nodes[0].max.clone()])
    }

    fn bounds(&self) -> Bounds {
        let root = &self.nodes[0];
        let min = root.min.to_array().map(|c| c.to_f64() as f32);
        let max = root.max.to_array().map(|c| c.to_f64() as f32);
        let radius = (0..3)
            .map(|k| ((max[k] - min[k]) / 2.0).powi(2))
            .sum::<f32>()
            .sqrt();
        Bounds::Bounded { min, max, radius }
    }

    fn map_scalars<T: Scalar>(&self, f: &dyn Fn(&S) -> T) -> Mesh<T> {
        let map = |v: &Vec3<S>| Vec3::new(f(&v.x), f(&v.y), f(&v.z));
        // A rounded box is widened by a few units of roundoff of its size, so that it
        // never culls a triangle the ray meets.
        let widen = |v: &Vec3<S>, side: f64| {
            let c = map(v);
            if T::EXACT {
                return c;
            }
            let grow = |x: &T| {
                let size = x.to_f64().abs() + 1.0;
                x.clone() + &T::from_f64(side * 8.0 * T::ROUNDOFF * size)
            };
            Vec3::new(grow(&c.x), grow(&c.y), grow(&c.z))
        };
        Mesh {
            vertices: Arc::new(self.vertices.iter().map(map).collect()),
            triangles: self.triangles.clone(),
            normals: self
                .normals
                .as_ref()
                .map(|n| Arc::new((n.0.iter().map(map).collect(), n.1.clone()))),
            names: self.names.clone(),
            source: self.source.clone(),
            nodes: Arc::new(
                self.nodes
                    .iter()
                    .map(|n| Node {
                        min: widen(&n.min, -1.0),
                        max: widen(&n.max, 1.0),
                        kind: n.kind,
                    })
                    .collect(),
            ),
            order: self.order.clone(),
            converted: Converted::default(),
        }
    }

    fn view(&self, work: &MeshWork<S>, policy: &impl ShowNumbers) -> serde_json::Value {
        let root = &self.nodes[0];
        let box_view = |b: &BoxTest<S>| {
            json!({
                "node": (b.node + 1).to_string(),
                "axes": b.axes.iter().map(|a| match a {
                    Ok((lo, hi)) => json!({"t_min": policy.number(lo), "t_max": policy.number(hi)}),
                    Err(inside) => json!({"parallel": true, "inside": inside}),
                }).collect::<Vec<_>>(),
                "enter": b.enter.as_ref().map(|e| policy.number(e)),
                "exit": b.exit.as_ref().map(|e| policy.number(e)),
                "hit": b.hit,
                // The line meets the box behind the origin only: nothing in it is ahead.
                "behind": b.hit && b.exit.as_ref().is_some_and(|e| e.sign() == Ordering::Less),
                "triangles": self.count(b.node).to_string(),
            })
        };
        // The nearest hit ahead of the ray's origin (t > 0), as the visible hit is.
        let ahead = |t: &TriangleTest<S>| {
            t.work
                .t
                .as_ref()
                .is_some_and(|x| x.sign() == Ordering::Greater)
        };
        let behind = work.tested.iter().any(|t| t.work.t.is_some() && !ahead(t));
        let hit_triangle = work.tested.iter().filter(|t| ahead(t)).min_by(|a, b| {
            let (ta, tb) = (a.work.t.as_ref(), b.work.t.as_ref());
            match (ta, tb) {
                (Some(x), Some(y)) => match (x.clone() - y).sign() {
                    Ordering::Equal => a.triangle.cmp(&b.triangle),
                    other => other,
                },
                _ => Ordering::Equal,
            }
        });
        // The other triangles met ahead at the hit's very t (its rounded value, in a float
        // mode): the point is common to them, and the lowest number is kept.
        let ties: Vec<String> = hit_triangle
            .and_then(|h| h.work.t.as_ref().map(|th| (h.triangle, th)))
            .map(|(kept, th)| {
                work.tested
                    .iter()
                    .filter(|t| ahead(t) && t.triangle != kept)
                    .filter(|t| {
                        t.work
                            .t
                            .as_ref()
                            .is_some_and(|x| (x.clone() - th).sign() == Ordering::Equal)
                    })
                    .map(|t| (t.triangle + 1).to_string())
                    .collect()
            })
            .unwrap_or_default();
        let row = |t: &TriangleTest<S>| {
            json!({
                "triangle": t.triangle,
                "number": (t.triangle + 1).to_string(),
                "det": policy.number(&t.work.det),
                "u": t.work.u.as_ref().map(|u| policy.number(u)),
                "v": t.work.v.as_ref().map(|v| policy.number(v)),
                "t": t.work.t.as_ref().map(|x| policy.number(x)),
                "case": t.work.case,
            })
        };
        let name_of = |k: u32| {
            self.names
                .iter()
                .rev()
                .find(|(first, _)| *first <= k)
                .map(|(_, n)| policy.text(n))
        };
        let ignored_lines = self
            .source
            .as_ref()
            .map_or(0, |s| s.ignored.iter().map(|(_, n)| n).sum::<usize>());
        // A teaching mesh is listed in the statement, so that a handout can be solved
        // from the page: its vertices, faces and corner normals, numbered from 1.
        let listed = self.listed();
        let corners = |t: &[u32; 3]| {
            t.iter()
                .map(|i| (i + 1).to_string())
                .collect::<Vec<_>>()
                .join(", ")
        };
        let numbered = |points: &[Vec3<S>]| {
            points
                .iter()
                .enumerate()
                .map(|(k, p)| json!({"number": (k + 1).to_string(), "point": policy.vector(p)}))
                .collect::<Vec<_>>()
        };
        let by_vertex = self.normals_by_vertex();
        let smooth_count = (0..self.triangles.len() as u32)
            .filter(|&k| self.corner_normals(k).is_some())
            .count();
        let mixed = smooth_count != 0 && smooth_count != self.triangles.len();
        let partial: Vec<String> = self
            .source
            .as_ref()
            .map(|s| s.partial_normals.iter().map(u32::to_string).collect())
            .unwrap_or_default();
        let listing = listed.then(|| {
            json!({
                "vertices": numbered(&self.vertices),
                "faces": self.triangles.iter().enumerate().map(|(k, t)| json!({
                    "number": (k + 1).to_string(),
                    "corners": corners(t),
                    "normals": self.corner_normals(k as u32).filter(|_| !by_vertex).map(|c| corners(&c)),
                    "flat": mixed && self.corner_normals(k as u32).is_none(),
                })).collect::<Vec<_>>(),
                "normals": self.normals.as_ref().map(|n| numbered(&n.0)),
                "normals_by_vertex": by_vertex,
            })
        });
        let mut view = json!({
            "listing": listing,
            "triangles": self.triangles.len().to_string(),
            "vertices": self.vertices.len().to_string(),
            "smooth": smooth_count == self.triangles.len(),
            "file": self.source.as_ref().map(|s| policy.text(&s.file)),
            "ignored": self.source.as_ref().map(|s| s.ignored.iter().map(|(k, n)| json!({"keyword": policy.text(k), "lines": n})).collect::<Vec<_>>()),
            "ignored_lines": ignored_lines.to_string(),
            "has_ignored": ignored_lines > 0,
            "box_min": policy.vector(&root.min),
            "box_max": policy.vector(&root.max),
            "nodes": self.nodes.len(),
            "boxes": work.boxes.iter().take(SHOWN_ROWS).map(box_view).collect::<Vec<_>>(),
            "boxes_more": work.boxes.len().saturating_sub(SHOWN_ROWS).to_string(),
            "has_more_boxes": work.boxes.len() > SHOWN_ROWS,
            "box_hit": work.boxes.first().is_some_and(|b| b.hit),
            "culled": work.culled.to_string(),
            "tested": work.tested.iter().take(SHOWN_ROWS).map(row).collect::<Vec<_>>(),
            "tested_count": work.tested.len().to_string(),
            "tested_more": work.tested.len().saturating_sub(SHOWN_ROWS).to_string(),
            "has_more_tested": work.tested.len() > SHOWN_ROWS,
            "hit_behind": behind,
            "ties": ties,
            "tie_float": !S::EXACT,
            "tie_precision": S::NAME,
            "hit": hit_triangle.map(|t| {
                let tri = self.triangle(t.triangle);
                let w = &t.work;
                json!({
                    "triangle": t.triangle,
                    "number": (t.triangle + 1).to_string(),
                    "name": name_of(t.triangle),
                    "p1": policy.vector(&tri.vertices[0]),
                    "p2": policy.vector(&tri.vertices[1]),
                    "p3": policy.vector(&tri.vertices[2]),
                    "e1": policy.vector(&w.e1),
                    "e2": policy.vector(&w.e2),
                    "p": policy.vector(&w.p),
                    "det": policy.number(&w.det),
                    "s": w.s.as_ref().map(|s| policy.vector(s)),
                    "u": w.u.as_ref().map(|u| policy.number(u)),
                    "q": w.q.as_ref().map(|q| policy.vector(q)),
                    "v": w.v.as_ref().map(|v| policy.number(v)),
                    "t": w.t.as_ref().map(|x| policy.number(x)),
                })
            }),
        });
        // How the triangles' normals are given (smooth, flat, or both kinds).
        view["mixed"] = json!(mixed);
        view["smooth_count"] = json!(smooth_count.to_string());
        view["flat_count"] = json!((self.triangles.len() - smooth_count).to_string());
        view["partial_lines"] = json!(partial.join(", "));
        view["partial_count"] = json!(partial.len());
        view
    }
}

/// The slab test of the box `min`..`max` (the cube's, with the box's bounds): per axis
/// t = (lo − o)/d and (hi − o)/d, or, on an axis the ray is parallel to, inside when
/// lo ≤ o ≤ hi; hit when max t_min ≤ min t_max (no t > 0 condition). `node` names the box
/// in the work (a hierarchy's node, a scene's group).
pub fn slab_test<S: Scalar, R: Record>(
    min: &Vec3<S>,
    max: &Vec3<S>,
    ray: &Ray<S>,
    node: u32,
) -> Result<(bool, Option<BoxTest<S>>), ShapeError> {
    let (lo, hi) = (min.to_array(), max.to_array());
    let (o, d) = (ray.origin.to_array(), ray.direction.to_array());
    let mut enter: Option<S> = None;
    let mut exit: Option<S> = None;
    let mut inside = true;
    let mut axes: [Result<(S, S), bool>; 3] = [Err(true), Err(true), Err(true)];
    for k in 0..3 {
        if d[k].is_zero() {
            let within = (o[k].clone() - &lo[k]).sign() != Ordering::Less
                && (hi[k].clone() - &o[k]).sign() != Ordering::Less;
            inside &= within;
            axes[k] = Err(within);
            continue;
        }
        let a = (lo[k].clone() - &o[k]).checked_div(&d[k])?;
        let b = (hi[k].clone() - &o[k]).checked_div(&d[k])?;
        let (a, b) = if (b.clone() - &a).sign() == Ordering::Less {
            (b, a)
        } else {
            (a, b)
        };
        if enter
            .as_ref()
            .is_none_or(|e| (a.clone() - e).sign() == Ordering::Greater)
        {
            enter = Some(a.clone());
        }
        if exit
            .as_ref()
            .is_none_or(|e| (b.clone() - e).sign() == Ordering::Less)
        {
            exit = Some(b.clone());
        }
        if R::KEEPS {
            axes[k] = Ok((a, b));
        }
    }
    let hit = inside
        && match (&enter, &exit) {
            (Some(e), Some(x)) => (x.clone() - e).sign() != Ordering::Less,
            _ => true,
        };
    let test = R::keep(|| BoxTest {
        node,
        axes,
        enter,
        exit,
        hit,
    });
    Ok((hit, test))
}

/// A mesh's hit triangle and its barycentric coordinates, for the JSON.
pub fn hit_triangle<S: Scalar>(hit: &ShapeHit<S>) -> (u32, Option<[f64; 2]>) {
    (
        hit.face.0,
        hit.barycentric
            .as_ref()
            .map(|[u, v]| [u.to_f64(), v.to_f64()]),
    )
}

impl ShapeSpec for Mesh {
    const KEYS: &'static [&'static str] = &["vertices", "faces", "normals", "file"];
    const TEMPLATES: &'static [(&'static str, &'static str)] = &[
        ("md", include_str!("../../../templates/shape/mesh.md.tera")),
        (
            "tex",
            include_str!("../../../templates/shape/mesh.tex.tera"),
        ),
    ];

    /// `vertices` and `faces`, or `file`; `normals` optional.
    fn read(params: &mut dyn ShapeParams) -> Result<Mesh, ParamError> {
        let Some(data) = params.mesh(&tr!("the mesh"))? else {
            return Err(params.missing(&tr!(
                "a mesh needs `vertices = [[x, y, z], …]` and `faces = [[1, 2, 3], …]`, or `file = \"model.obj\"`"
            )));
        };
        let span = data.span();
        match data.into_inner() {
            MeshInput::Built(built) => built
                .get::<Mesh>()
                .ok_or_else(|| params.error_at(&span, "internal: a built mesh that is not a mesh")),
            MeshInput::Data(data) => Mesh::new(*data).map_err(|e| match e.file {
                Some(_) => e,
                None => params.error_at(&span, &e.message),
            }),
        }
    }

    /// The counts, and for a teaching mesh (as the statement lists it) its vertices, its
    /// faces by their vertices' numbers from 1 and its vertex normals: the variant
    /// `listed` or `listed_smooth`; `given` for a mesh the statement does not list.
    fn parameters(&self) -> Vec<(&'static str, String)> {
        let (listed, by_vertex) = (self.listed(), self.normals_by_vertex());
        let list = |points: &[Vec3<Exact>]| {
            points
                .iter()
                .map(crate::geometry::shape::plain_vector)
                .collect::<Vec<_>>()
                .join(", ")
        };
        let faces = self
            .triangles
            .iter()
            .map(|t| format!("({}, {}, {})", t[0] + 1, t[1] + 1, t[2] + 1))
            .collect::<Vec<_>>()
            .join(", ");
        let variant = match (&self.normals, listed && by_vertex) {
            (_, false) => "given",
            (None, true) => "listed",
            (Some(_), true) => "listed_smooth",
        };
        vec![
            ("VARIANT", variant.to_owned()),
            ("TRIANGLES", self.triangles.len().to_string()),
            ("VERTICES", self.vertices.len().to_string()),
            ("VERTEX_LIST", list(&self.vertices)),
            ("FACE_LIST", faces),
            (
                "NORMAL_LIST",
                self.normals
                    .as_ref()
                    .map_or_else(String::new, |n| list(&n.0)),
            ),
        ]
    }
}

/// The silent first hit of a ray with a mesh's triangles, every one tested without the
/// hierarchy: the brute-force reference of the tests.
pub fn brute_force<S: Scalar>(
    mesh: &Mesh<S>,
    ray: &Ray<S>,
    formulas: Formulas,
) -> Result<Option<ShapeHit<S>>, ShapeError> {
    let mut best: Option<ShapeHit<S>> = None;
    for k in 0..mesh.triangles.len() as u32 {
        let mut hits = Hits::new();
        mesh.triangle(k)
            .intersect::<Silent>(ray, formulas, &mut hits)?;
        for mut h in hits {
            h.face = Face(k);
            if h.t.sign() != Ordering::Greater {
                continue;
            }
            if best
                .as_ref()
                .is_none_or(|b| (h.t.clone() - &b.t).sign() == Ordering::Less)
            {
                best = Some(h);
            }
        }
    }
    Ok(best)
}
