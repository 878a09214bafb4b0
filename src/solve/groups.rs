//! The groups of a scene met by its ray: each group's box in its own space, the world ray
//! carried into that space, and the slab test that culls every object under a box the
//! ray misses.
//!
//! A group's box is the union of its children's boxes carried by the children's own
//! placements (each box's 8 corners carried, then their min and max): a leaf's box is its
//! shape's exact extent ([`crate::geometry::shape::AnyShape::extent`]), a child group's the box found for it. An
//! unbounded child (a plane, an open-ended cylinder or cone) makes the box unbounded and the
//! box is then met; an empty group has no box and is not met. The ray in the group's space
//! is M(group→world)⁻¹ applied to the world ray (the direction not normalised, so t is the
//! world's). The test is the cube's slab method with the box's bounds (no t > 0 condition).

use crate::geometry::linalg::{Mat4, Vec3, max_corner, min_corner};
use crate::geometry::scalar::Scalar;
use crate::geometry::shape::mesh::{BoxTest, slab_test};
use crate::geometry::shape::{Full, Ray, Record, Silent};
use crate::geometry::transform::{self, Elementary};
use crate::problem::Scene;
use crate::solve::SolveError;

/// A group's box and its test.
#[derive(Clone, Debug, PartialEq)]
pub struct GroupBox<S> {
    /// M(group→world) and its inverse: its placement, then its parents', innermost first.
    pub object_to_world: Mat4<S>,
    /// M(world→group), its inverse.
    pub world_to_object: Mat4<S>,
    /// The box in the group's own space, `None` when unbounded or empty.
    pub bounds: Option<[Vec3<S>; 2]>,
    /// The group holds no object.
    pub empty: bool,
    /// The world ray in the group's space.
    pub ray: Ray<S>,
    /// The slab test, when the box is bounded.
    pub test: Option<BoxTest<S>>,
    /// Whether the ray meets the box (an unbounded box is met, an empty group is not).
    pub hit: bool,
    /// Whether this box or an enclosing one culls the group's objects.
    pub culled: bool,
}

/// The matrices of `steps` applied first to last.
fn matrices<S: Scalar>(steps: &[Elementary]) -> Result<(Mat4<S>, Mat4<S>), SolveError> {
    match transform::compose::<S>(steps) {
        Ok(Some(pair)) => Ok((pair.forward, pair.inverse)),
        Ok(None) => Err(SolveError::Singular),
        Err(_) => Err(SolveError::Degenerate(
            "a group's rotation has no exact form in this precision",
        )),
    }
}

/// The box `bounds` carried by `m`: its 8 corners carried, then their min and max.
fn carried<S: Scalar>(bounds: &[Vec3<S>; 2], m: &Mat4<S>) -> [Vec3<S>; 2] {
    let [lo, hi] = bounds;
    let mut corners = (0..8).map(|k| {
        let pick = |bit: usize, a: &S, b: &S| if k & bit == 0 { a.clone() } else { b.clone() };
        m.transform_point(&Vec3::new(
            pick(1, &lo.x, &hi.x),
            pick(2, &lo.y, &hi.y),
            pick(4, &lo.z, &hi.z),
        ))
    });
    let first = corners.next().expect("eight corners");
    corners.fold([first.clone(), first], |[min, max], c| {
        [min_corner(&min, &c), max_corner(&max, &c)]
    })
}

/// A group's frame, which no ray changes: its matrices and its box in its own space.
#[derive(Clone, Debug, PartialEq)]
pub struct GroupFrame<S> {
    /// M(group→world) and its inverse: its placement, then its parents', innermost first.
    pub object_to_world: Mat4<S>,
    /// M(world→group), its inverse.
    pub world_to_object: Mat4<S>,
    /// The box in the group's own space, `None` when unbounded or empty.
    pub bounds: Option<[Vec3<S>; 2]>,
    /// The group holds no object.
    pub empty: bool,
    /// The groups it is in, from the top down.
    pub parents: Vec<usize>,
    /// The objects under it, at any depth.
    pub leaves: std::ops::Range<usize>,
}

/// Every group's frame, in the scene's order of groups.
pub fn group_frames<S: Scalar>(scene: &Scene) -> Result<Vec<GroupFrame<S>>, SolveError> {
    let groups = &scene.groups;
    // Each group's box in its own space, children before parents (a child's index is
    // above its parent's); `Err(())` for unbounded, `Ok(None)` for empty.
    type Extent<S> = Result<Option<[Vec3<S>; 2]>, ()>;
    let mut extents: Vec<Extent<S>> = vec![Ok(None); groups.len()];
    let union = |a: Extent<S>, b: Extent<S>| -> Extent<S> {
        match (a, b) {
            (Err(()), _) | (_, Err(())) => Err(()),
            (Ok(None), x) | (x, Ok(None)) => x,
            (Ok(Some([a0, a1])), Ok(Some([b0, b1]))) => {
                Ok(Some([min_corner(&a0, &b0), max_corner(&a1, &b1)]))
            }
        }
    };
    for g in (0..groups.len()).rev() {
        let mut extent: Extent<S> = Ok(None);
        for k in groups[g].leaves.clone() {
            // A direct child: a leaf whose innermost group is g.
            if scene.groups_of(k).last() != Some(&g) {
                continue;
            }
            let object = &scene.objects[k];
            let own = &object.transform[..scene.own_steps[k]];
            let shape = object.shape.in_precision::<S>();
            let child = match shape.extent() {
                None => Err(()),
                Some(b) => Ok(Some(carried(&b, &matrices::<S>(own)?.0))),
            };
            extent = union(extent, child);
        }
        for c in g + 1..groups.len() {
            if groups[c].parents.last() != Some(&g) {
                continue;
            }
            let child = match &extents[c] {
                Err(()) => Err(()),
                Ok(None) => Ok(None),
                Ok(Some(b)) => Ok(Some(carried(b, &matrices::<S>(&groups[c].transform)?.0))),
            };
            extent = union(extent, child);
        }
        extents[g] = extent;
    }
    groups
        .iter()
        .enumerate()
        .map(|(g, group)| {
            let (object_to_world, world_to_object) = matrices::<S>(&scene.group_to_world_steps(g))?;
            let (bounds, empty) = match &extents[g] {
                Err(()) => (None, false),
                Ok(None) => (None, true),
                Ok(Some(b)) => (Some(b.clone()), false),
            };
            Ok(GroupFrame {
                object_to_world,
                world_to_object,
                bounds,
                empty,
                parents: group.parents.clone(),
                leaves: group.leaves.clone(),
            })
        })
        .collect()
}

/// A ray met with a group's box.
pub struct BoxMet<S> {
    /// Whether the ray meets the box (an unbounded box is met, an empty group is not).
    pub hit: bool,
    /// The ray in the group's space.
    pub ray: Ray<S>,
    /// The slab test, when recorded and the box is bounded.
    pub test: Option<BoxTest<S>>,
}

/// The world ray `ray` carried into `frame`'s space and met with its box, the slab test
/// kept when `R` records it.
pub fn meet_box<S: Scalar, R: Record>(
    frame: &GroupFrame<S>,
    ray: &Ray<S>,
    g: usize,
) -> Result<BoxMet<S>, SolveError> {
    let ray_group = Ray {
        origin: frame.world_to_object.transform_point(&ray.origin),
        direction: frame.world_to_object.transform_vector(&ray.direction),
    };
    match &frame.bounds {
        Some([lo, hi]) => {
            let (hit, test) = slab_test::<S, R>(lo, hi, &ray_group, g as u32)
                .map_err(|_| SolveError::Degenerate("a group's box cannot be tested"))?;
            Ok(BoxMet {
                hit,
                ray: ray_group,
                test,
            })
        }
        None => Ok(BoxMet {
            hit: !frame.empty,
            ray: ray_group,
            test: None,
        }),
    }
}

/// Every group's box and test, in the scene's order of groups, for the world ray `ray`.
pub fn group_boxes<S: Scalar>(scene: &Scene, ray: &Ray<S>) -> Result<Vec<GroupBox<S>>, SolveError> {
    let frames = group_frames::<S>(scene)?;
    let mut out: Vec<GroupBox<S>> = Vec::with_capacity(frames.len());
    for (g, frame) in frames.into_iter().enumerate() {
        let BoxMet {
            hit,
            ray: ray_group,
            test,
        } = meet_box::<S, Full>(&frame, ray, g)?;
        let culled = !hit || frame.parents.iter().any(|&p| out[p].culled);
        out.push(GroupBox {
            object_to_world: frame.object_to_world,
            world_to_object: frame.world_to_object,
            bounds: frame.bounds,
            empty: frame.empty,
            ray: ray_group,
            test,
            hit,
            culled,
        });
    }
    Ok(out)
}

/// The groups whose box a line misses, by the silent slab test, each culling the objects
/// under it: the topmost of them (one under a culled group is not tested), in order.
pub fn culling<S: Scalar>(
    frames: &[GroupFrame<S>],
    ray: &Ray<S>,
) -> Result<Vec<usize>, SolveError> {
    let mut culled = vec![false; frames.len()];
    let mut topmost = Vec::new();
    for (g, frame) in frames.iter().enumerate() {
        if frame.parents.iter().any(|&p| culled[p]) {
            culled[g] = true;
            continue;
        }
        if !meet_box::<S, Silent>(frame, ray, g)?.hit {
            culled[g] = true;
            topmost.push(g);
        }
    }
    Ok(topmost)
}

/// Whether object `k` is culled by the box of a group it is in.
pub fn culled<S>(scene: &Scene, boxes: &[GroupBox<S>], k: usize) -> Option<usize> {
    scene
        .groups_of(k)
        .into_iter()
        .find(|&g| boxes.get(g).is_some_and(|b| !b.hit))
}

/// One level of a grouped object's placement, as the correction teaches it: the object's
/// own factors, or one enclosing group's, innermost first. M(object→world) is the product
/// of the levels' matrices, the outermost on the left.
#[derive(Clone, Debug, PartialEq)]
pub struct Level<S> {
    /// The group, or `None` for the object's own placement.
    pub group: Option<usize>,
    /// Its factors, as indices into the object's steps (applied first to last).
    pub steps: std::ops::Range<usize>,
    /// M(level), its factors' product, and its inverse (the identity for a level that
    /// moves nothing).
    pub matrices: transform::MatrixPair<S>,
}

impl<S: Scalar> Level<S> {
    /// The level moves nothing: no factor, or only identity ones.
    pub fn is_identity(&self) -> bool {
        self.matrices.forward.is_identity()
    }

    /// What the level is: `object` (the object's own placement), `instance` (a group that
    /// places a model) or `group`.
    pub fn kind(&self, scene: &Scene) -> &'static str {
        match self.group {
            None => "object",
            Some(g) if scene.groups[g].model.is_some() => "instance",
            Some(_) => "group",
        }
    }
}

/// The levels of object `k`'s placement, from its own up to its outermost group, each with
/// its matrices from `steps`, the object's elementary matrices (own factors first, then
/// each group's, innermost first). Empty for an object in no group.
pub fn levels<S: Scalar>(
    scene: &Scene,
    k: usize,
    steps: &[(Elementary, transform::MatrixPair<S>)],
) -> Vec<Level<S>> {
    let enclosing = scene.groups_of(k);
    if enclosing.is_empty() {
        return Vec::new();
    }
    let own = scene.own_steps[k].min(steps.len());
    let mut spans = vec![(None, 0..own)];
    let mut at = own;
    for &g in enclosing.iter().rev() {
        let end = (at + scene.groups[g].transform.len()).min(steps.len());
        spans.push((Some(g), at..end));
        at = end;
    }
    spans
        .into_iter()
        .map(|(group, range)| Level {
            group,
            matrices: transform::compose_pairs(steps[range.clone()].iter().map(|(_, p)| p)),
            steps: range,
        })
        .collect()
}

/// The product of the levels' matrices after level `upto` (inclusive), from the object's:
/// M(upto)⋯M(first) and its inverse M(first)⁻¹⋯M(upto)⁻¹.
pub fn levels_product<S: Scalar>(levels: &[Level<S>], upto: usize) -> transform::MatrixPair<S> {
    transform::compose_pairs(levels[..=upto].iter().map(|l| &l.matrices))
}

/// A normal `n` of object space carried to world space level by level, as The Ray Tracer
/// Challenge's `normal_to_world` does: through each level's inverse transpose
/// (M(level)⁻¹)ᵀ, from the object's up to the outermost group's. The book normalises after
/// each level, which changes only the length; these are not normalised, so the last is
/// (M(world→object))ᵀ·n itself, the whole product's.
pub fn normal_by_levels<S: Scalar>(levels: &[Level<S>], n: &Vec3<S>) -> Vec<Vec3<S>> {
    let mut carried = Vec::with_capacity(levels.len());
    let mut v = n.clone();
    for level in levels {
        v = level.matrices.inverse.transpose_transform_vector(&v);
        carried.push(v.clone());
    }
    carried
}
