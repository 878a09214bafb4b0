//! A scene's groups as the correction shows them: each group's box and its slab test in
//! the group's space, the boxes' outcome in words (which the ray meets, misses, or meets
//! only behind its origin, and the tests that spares), and a group's name.

use serde::Serialize;

use crate::document::templates::Strings;
use crate::document::view::{DisplayPolicy, VectorShown};
use crate::geometry::scalar::Scalar;
use crate::problem::Scene;

/// A group's box tested by the ray, as the correction shows it.
#[derive(Clone, Debug, Serialize)]
pub struct GroupSection {
    /// Its name and path ("côté, itself in hexagone"), escaped for the format.
    pub name: String,
    pub path: String,
    /// The model it places, for an instance, escaped for the format (else empty).
    pub model: String,
    /// M(group→world), as an equation's right side.
    pub object_to_world_eq: String,
    /// The ray in the group's space.
    pub ray_origin: VectorShown,
    pub ray_direction: VectorShown,
    /// The box in the group's space: `bounded`, `unbounded` or `empty`.
    pub kind: &'static str,
    pub box_min: Option<VectorShown>,
    pub box_max: Option<VectorShown>,
    /// Each axis: `[t_min, t_max]` in LaTeX, or none for an axis the ray is parallel to,
    /// with whether the origin is within that slab.
    pub axes: Vec<AxisShown>,
    pub enter: Option<String>,
    pub exit: Option<String>,
    pub hit: bool,
    /// The ray's line meets the box only behind its origin (min t_max < 0): nothing in it
    /// can be hit at t > 0.
    pub behind: bool,
    /// Its objects, and whether an enclosing group's box culled them already.
    pub objects: String,
    pub culled_above: bool,
}

/// One axis of a slab test.
#[derive(Clone, Debug, Serialize)]
pub struct AxisShown {
    pub name: &'static str,
    pub t_min: Option<String>,
    pub t_max: Option<String>,
    pub inside: bool,
}

/// The sections of a scene's groups for the ray `ray` (in the solution's precision).
pub(crate) fn group_sections<S: Scalar>(
    scene: &Scene,
    boxes: &[crate::solve::groups::GroupBox<S>],
    policy: &DisplayPolicy,
    t: &Strings,
    title: &dyn Fn(&str) -> String,
) -> Vec<GroupSection> {
    let within = t.get("group_within").cloned().unwrap_or_default();
    boxes
        .iter()
        .enumerate()
        .map(|(g, b)| {
            let group = &scene.groups[g];
            let path: Vec<String> = group
                .parents
                .iter()
                .rev()
                .map(|&p| title(&group_name(scene, p, t)))
                .collect();
            let axes = match &b.test {
                Some(test) => test
                    .axes
                    .iter()
                    .zip(["x", "y", "z"])
                    .map(|(a, name)| match a {
                        Ok((lo, hi)) => AxisShown {
                            name,
                            t_min: Some(policy.shown(lo).tex),
                            t_max: Some(policy.shown(hi).tex),
                            inside: true,
                        },
                        Err(inside) => AxisShown {
                            name,
                            t_min: None,
                            t_max: None,
                            inside: *inside,
                        },
                    })
                    .collect(),
                None => Vec::new(),
            };
            GroupSection {
                name: title(&group_name(scene, g, t)),
                path: path.join(&within),
                model: group.model.as_deref().map(title).unwrap_or_default(),
                object_to_world_eq: policy.matrix_eq(&b.object_to_world),
                ray_origin: policy.vector(&b.ray.origin),
                ray_direction: policy.vector(&b.ray.direction),
                kind: match (&b.bounds, b.empty) {
                    (Some(_), _) => "bounded",
                    (None, true) => "empty",
                    (None, false) => "unbounded",
                },
                box_min: b.bounds.as_ref().map(|[lo, _]| policy.vector(lo)),
                box_max: b.bounds.as_ref().map(|[_, hi]| policy.vector(hi)),
                axes,
                enter: b
                    .test
                    .as_ref()
                    .and_then(|x| x.enter.as_ref())
                    .map(|e| policy.shown(e).tex),
                exit: b
                    .test
                    .as_ref()
                    .and_then(|x| x.exit.as_ref())
                    .map(|e| policy.shown(e).tex),
                hit: b.hit,
                behind: b.hit
                    && b.test
                        .as_ref()
                        .and_then(|x| x.exit.as_ref())
                        .is_some_and(|e| e.sign() == std::cmp::Ordering::Less),
                objects: group.leaves.len().to_string(),
                culled_above: group.parents.iter().any(|&p| boxes[p].culled),
            }
        })
        .collect()
}

/// A group an object is in, as the statement gives it.
#[derive(Clone, Debug, Serialize)]
pub struct GroupShown {
    /// Its name, escaped for the format.
    pub name: String,
    /// Its own factors (identity factors left out).
    pub placement: Vec<String>,
}

/// A group's name as written, or the catalogue's "groupe N".
pub(crate) fn group_name(scene: &Scene, g: usize, t: &Strings) -> String {
    match &scene.groups[g].name {
        Some(name) => name.clone(),
        None => t
            .get("group_default")
            .cloned()
            .unwrap_or_default()
            .replace("NUMBER", &(g + 1).to_string()),
    }
}

/// The boxes' outcome in words, one sentence each, from the sections' own flags: the boxes
/// the ray meets, those it misses and how many objects' tests that spares (of `total`),
/// those met only behind its origin, those inside a missed one, and the groups with no box.
/// `culled` is how many objects a missed box keeps from being tested.
pub(crate) fn boxes_summary(
    sections: &[GroupSection],
    culled: usize,
    total: usize,
    t: &Strings,
) -> Vec<String> {
    let get = |key: &str| t.get(key).cloned().unwrap_or_default();
    let list = |names: &[&GroupSection]| -> String {
        let names: Vec<&str> = names.iter().map(|g| g.name.as_str()).collect();
        match names.split_last() {
            None => String::new(),
            Some((last, [])) => (*last).to_owned(),
            Some((last, rest)) => format!("{}{}{last}", rest.join(", "), get("words_and")),
        }
    };
    // One sentence for a list of groups, the `_one` form for a single one.
    let sentence = |key: &str, groups: &[&GroupSection]| -> Option<String> {
        let key = if groups.len() == 1 {
            format!("{key}_one")
        } else {
            key.to_owned()
        };
        (!groups.is_empty()).then(|| get(&key).replace("NAMES", &list(groups)))
    };
    let tested: Vec<&GroupSection> = sections.iter().filter(|g| !g.culled_above).collect();
    let of = |pick: &dyn Fn(&GroupSection) -> bool| -> Vec<&GroupSection> {
        tested.iter().copied().filter(|g| pick(g)).collect()
    };
    let met = of(&|g| g.kind == "bounded" && g.hit && !g.behind);
    let behind = of(&|g| g.kind == "bounded" && g.hit && g.behind);
    let missed = of(&|g| g.kind == "bounded" && !g.hit);
    let unbounded = of(&|g| g.kind == "unbounded");
    let inside: Vec<&GroupSection> = sections.iter().filter(|g| g.culled_above).collect();
    let mut out = Vec::new();
    out.extend(sentence("boxes_met", &met));
    out.extend(sentence("boxes_behind", &behind));
    if missed.is_empty() {
        if !met.is_empty() || !behind.is_empty() {
            out.push(get("boxes_missed_none"));
        }
    } else {
        let spared = if culled == 1 {
            get("boxes_spared_one")
        } else {
            get("boxes_spared")
        };
        let spared = spared
            .replace("COUNT", &culled.to_string())
            .replace("TOTAL", &total.to_string());
        out.extend(sentence("boxes_missed", &missed).map(|s| s.replace("SPARED", &spared)));
    }
    out.extend(sentence("boxes_inside", &inside));
    out.extend(sentence("boxes_unbounded", &unbounded));
    out
}
