//! A grouped object's placement taught level by level: each level's elementary matrices
//! under its name (the object's own, then each enclosing group's, innermost first), its
//! matrix as a labelled product, M(object→world) as the product of the levels' matrices
//! (M_bras · M_main · M_doigt), M(world→object) the same in reverse, and the normal carried
//! back level by level beside the whole product's inverse transpose.

use serde::Serialize;

use crate::document::boxes::group_name;
use crate::document::templates::Strings;
use crate::document::view::{DisplayPolicy, PartialShown, StepShown, VectorShown};
use crate::geometry::scalar::Scalar;
use crate::problem::Scene;
use crate::solve::Solution;
use crate::solve::groups::{Level, levels, levels_product, normal_by_levels};

/// The most characters of a name written inside a matrix's symbol (`M_{\text{bras}}`);
/// a longer one, or one with a character outside plain letters, digits, spaces, `'`, `-`
/// and `.`, is numbered instead (`M_{(2)}`) and named in the text beside it.
const SYMBOL_NAME_CHARS: usize = 14;

/// One level as the correction shows it.
#[derive(Clone, Debug, Serialize)]
pub struct LevelShown {
    /// 1 for the object's own placement, then 2, 3, … outwards.
    pub number: String,
    /// `object`, `group` or `instance` (the catalogue's `level_<kind>`).
    pub kind: &'static str,
    /// Its name, escaped for the format: the object's, the group's or the instance's.
    pub name: String,
    /// The model an instance places, escaped for the format (empty for another level).
    pub model: String,
    /// Its matrix's symbol, `M_{\text{bras}}`, or `M_{(2)}` for a name a formula cannot
    /// carry.
    pub symbol: String,
    /// Its elementary factors, applied first to last.
    pub steps: Vec<StepShown>,
    /// The level moves nothing (no factor, or only identity ones): left out of the product.
    pub identity: bool,
    /// Its matrix as the product of its factors' symbols, and its inverse's.
    pub product: String,
    pub inverse_product: String,
    /// Its matrix and its inverse after their names (`= …` or `\approx …`).
    pub forward_eq: String,
    pub inverse_eq: String,
}

/// The normal after one level, carried by that level's inverse transpose.
#[derive(Clone, Debug, Serialize)]
pub struct NormalLevelShown {
    /// The level's matrix symbol.
    pub symbol: String,
    /// The vector it carries (`\vec n_o`, or the previous level's `\vec n_{(1)}`).
    pub from: String,
    /// This level's result, `\vec n_{(2)}`.
    pub to: String,
    pub carried: VectorShown,
}

/// A grouped object's placement level by level.
#[derive(Clone, Debug, Serialize)]
pub struct LevelsShown {
    pub levels: Vec<LevelShown>,
    /// M(object→world) as the product of the moving levels' symbols, the outermost on the
    /// left, and M(world→object) as their inverses in reverse.
    pub product: String,
    pub inverse_product: String,
    /// The products of the first levels, when more than two levels move.
    pub partials: Vec<PartialShown>,
    /// The kept hit's normal carried level by level, the levels that move nothing left out
    /// (empty without a normal).
    pub normal: Vec<NormalLevelShown>,
    /// The last of them equals the whole product's (M(world→object))ᵀ·n exactly
    /// (`equal`), or up to the float mode's rounding (`rounding`).
    pub normal_agrees: &'static str,
    /// The largest difference of a coordinate, when they differ by rounding.
    pub normal_difference: Option<String>,
}

/// Whether a name can be written inside a formula as it is: letters and digits of Latin-1
/// and Latin Extended-A, spaces, `'`, `-` and `.`, which neither TeX nor Markdown reads
/// as markup, and short enough for a product of several.
fn fits_a_symbol(name: &str) -> bool {
    !name.trim().is_empty()
        && name.chars().count() <= SYMBOL_NAME_CHARS
        && name.chars().all(|c| {
            (c.is_alphanumeric() && (c as u32) < 0x180) || matches!(c, ' ' | '\'' | '-' | '.')
        })
}

/// A level's matrix symbol.
fn symbol(name: &str, number: usize) -> String {
    if fits_a_symbol(name) {
        format!("M_{{\\text{{{}}}}}", name.trim())
    } else {
        format!("M_{{({number})}}")
    }
}

/// Object `k`'s placement level by level, for its correction's view; `None` for an object
/// in no group. `object_name` is the object's name as the file gives it (or the
/// catalogue's), `title` escapes a name for the format, `steps` are the correction's
/// elementary factors (one per step of the object's placement).
#[allow(
    clippy::too_many_arguments,
    reason = "the view's parts, each needed once"
)]
pub(crate) fn levels_shown<S: Scalar>(
    scene: &Scene,
    k: usize,
    s: &Solution<S>,
    object_name: &str,
    steps: &[StepShown],
    policy: &DisplayPolicy,
    t: &Strings,
    title: &dyn Fn(&str) -> String,
) -> Option<LevelsShown> {
    let levels: Vec<Level<S>> = levels(scene, k, &s.steps);
    if levels.is_empty() {
        return None;
    }
    let shown: Vec<LevelShown> = levels
        .iter()
        .enumerate()
        .map(|(j, level)| {
            let (name, model) = match level.group {
                None => (object_name.to_owned(), None),
                Some(g) => (group_name(scene, g, t), scene.groups[g].model.clone()),
            };
            let kind = level.kind(scene);
            let factors = &steps[level.steps.clone()];
            let moving: Vec<&StepShown> = factors.iter().filter(|st| !st.identity).collect();
            LevelShown {
                number: (j + 1).to_string(),
                kind,
                symbol: symbol(&name, j + 1),
                name: title(&name),
                model: model.map(|m| title(&m)).unwrap_or_default(),
                steps: factors.to_vec(),
                identity: level.is_identity(),
                product: moving
                    .iter()
                    .rev()
                    .map(|st| st.symbol)
                    .collect::<Vec<_>>()
                    .join(" \\cdot "),
                inverse_product: moving
                    .iter()
                    .map(|st| format!("{}^{{-1}}", st.symbol))
                    .collect::<Vec<_>>()
                    .join(" \\cdot "),
                forward_eq: policy.matrix_eq(&level.matrices.forward),
                inverse_eq: policy.matrix_eq(&level.matrices.inverse),
            }
        })
        .collect();
    let moving: Vec<usize> = (0..levels.len())
        .filter(|&j| !levels[j].is_identity())
        .collect();
    let forward_symbols = |upto: &[usize]| {
        upto.iter()
            .rev()
            .map(|&j| shown[j].symbol.clone())
            .collect::<Vec<_>>()
            .join(" \\cdot ")
    };
    let inverse_symbols = |upto: &[usize]| {
        upto.iter()
            .map(|&j| format!("{}^{{-1}}", shown[j].symbol))
            .collect::<Vec<_>>()
            .join(" \\cdot ")
    };
    // The products of the first moving levels, from two up to all but the last.
    let partials = (2..moving.len())
        .map(|n| {
            let pair = levels_product(&levels, moving[n - 1]);
            PartialShown {
                forward_symbols: forward_symbols(&moving[..n]),
                inverse_symbols: inverse_symbols(&moving[..n]),
                forward: policy.matrix(&pair.forward),
                inverse: policy.matrix(&pair.inverse),
                forward_eq: policy.matrix_eq(&pair.forward),
                inverse_eq: policy.matrix_eq(&pair.inverse),
            }
        })
        .collect();
    let (product, inverse_product) = if moving.is_empty() {
        ("I".to_owned(), "I".to_owned())
    } else {
        (forward_symbols(&moving), inverse_symbols(&moving))
    };
    let hit = s.first_hit.map(|i| &s.hits[i]).filter(|h| h.has_normal());
    let (normal, normal_agrees, normal_difference) = match hit {
        None => (Vec::new(), "equal", None),
        Some(h) => {
            let carried = normal_by_levels(&levels, &h.normal_object);
            let mut from = "\\vec n_o".to_owned();
            let mut rows = Vec::new();
            // A level that moves nothing carries nothing: not shown.
            for (j, v) in carried
                .iter()
                .enumerate()
                .filter(|(j, _)| !levels[*j].is_identity())
            {
                let to = format!("\\vec n_{{({})}}", j + 1);
                rows.push(NormalLevelShown {
                    symbol: shown[j].symbol.clone(),
                    from: std::mem::replace(&mut from, to.clone()),
                    to,
                    carried: policy.vector(v),
                });
            }
            let last = carried.last().expect("an object in a group has levels");
            let difference = last.sub(&h.normal_world_raw);
            if difference.is_zero() {
                (rows, "equal", None)
            } else {
                let largest = difference
                    .to_array()
                    .iter()
                    .map(|d| d.to_f64().abs())
                    .fold(0.0, f64::max);
                let text = scientific_tex(largest, policy.decimal_comma);
                (rows, "rounding", Some(text))
            }
        }
    };
    Some(LevelsShown {
        levels: shown,
        product,
        inverse_product,
        partials,
        normal,
        normal_agrees,
        normal_difference,
    })
}

/// A small positive number in LaTeX as a mantissa of two digits times a power of ten,
/// `3{,}3 \times 10^{-16}` with the French decimal comma.
fn scientific_tex(x: f64, decimal_comma: bool) -> String {
    let text = format!("{x:.1e}");
    let (mantissa, exponent) = text.split_once('e').unwrap_or((&text, "0"));
    let mantissa = if decimal_comma {
        mantissa.replace('.', "{,}")
    } else {
        mantissa.to_owned()
    };
    format!("{mantissa} \\times 10^{{{exponent}}}")
}
