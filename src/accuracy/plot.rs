//! The plot of the distance family: error against the ray origin's distance, as an SVG.

use crate::accuracy::Table;
use crate::exact::Exact;

/// An SVG document's opening, `w` × `h`, on white.
pub(super) fn svg_start(w: f64, h: f64) -> String {
    format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" font-family=\"sans-serif\" font-size=\"12\">\n\
         <rect width=\"{w}\" height=\"{h}\" fill=\"white\"/>\n"
    )
}

/// The radius of the distance family's sphere.
pub const FAMILY_RADIUS: f64 = 0.1;

/// The plot of the distance family: how far along the ray each float mode puts the hit,
/// in radii of the sphere (|t − t_exact|·|v| / R, with |v| = 1), against the distance of
/// the ray's origin, log–log; a wrong hit/miss is drawn as a cross at the top. (The relative
/// error of t alone hides the failure: at 1e9 a hit off by the whole sphere is still 3e-11
/// of t.)
pub fn plot_svg(points: &[(f64, Table)]) -> String {
    const W: f64 = 720.0;
    const H: f64 = 420.0;
    let (left, right, top, bottom) = (70.0, 160.0, 30.0, 50.0);
    let (x_min, x_max) = (0.0, 9.0);
    let (y_min, y_max) = (-18.0, 1.0);
    let x = |d: f64| left + (d.log10() - x_min) / (x_max - x_min) * (W - left - right);
    let y = |e: f64| {
        top + (y_max - e.max(1e-18).log10().clamp(y_min, y_max)) / (y_max - y_min)
            * (H - top - bottom)
    };
    let colors = ["#d62728", "#ff7f0e", "#1f77b4", "#2ca02c"];
    let mut svg = svg_start(W, H);
    for k in (y_min as i32..=y_max as i32).step_by(3) {
        let py = y(10f64.powi(k));
        svg.push_str(&format!(
            "<line x1=\"{left}\" y1=\"{py:.1}\" x2=\"{:.1}\" y2=\"{py:.1}\" stroke=\"#e4e4e4\"/><text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\">1e{k}</text>\n",
            W - right,
            left - 6.0,
            py + 4.0
        ));
    }
    for k in 0..=9 {
        let px = x(10f64.powi(k));
        svg.push_str(&format!(
            "<line x1=\"{px:.1}\" y1=\"{top}\" x2=\"{px:.1}\" y2=\"{:.1}\" stroke=\"#e4e4e4\"/><text x=\"{px:.1}\" y=\"{:.1}\" text-anchor=\"middle\">1e{k}</text>\n",
            H - bottom,
            H - bottom + 16.0
        ));
    }
    svg.push_str(&format!(
        "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\">distance of the ray's origin (sphere of radius 0.1)</text>\n\
         <text x=\"16\" y=\"{:.1}\" transform=\"rotate(-90 16 {:.1})\" text-anchor=\"middle\">error of the hit along the ray, in radii</text>\n",
        (left + W - right) / 2.0,
        H - 12.0,
        (top + H - bottom) / 2.0,
        (top + H - bottom) / 2.0
    ));
    let modes = ["f32 textbook", "f32 stable", "f64 textbook", "f64 stable"];
    for (m, mode) in modes.iter().enumerate() {
        let mut path = String::new();
        for (d, table) in points {
            let Some(row) = table.rows.iter().find(|r| r.mode == *mode) else {
                continue;
            };
            let px = x(*d);
            let t_exact = table
                .t_exact
                .as_deref()
                .and_then(|t| Exact::parse(t).ok())
                .map_or(*d, |t| t.to_f64());
            if row.hit_right {
                let py = y(row.t_error.unwrap_or(0.0) * t_exact / FAMILY_RADIUS);
                path.push_str(&format!(
                    "{}{px:.1},{py:.1} ",
                    if path.is_empty() { "M" } else { "L" }
                ));
                svg.push_str(&format!(
                    "<circle cx=\"{px:.1}\" cy=\"{py:.1}\" r=\"3\" fill=\"{}\"/>\n",
                    colors[m]
                ));
            } else {
                let py = top + 6.0 + m as f64 * 7.0;
                svg.push_str(&format!(
                    "<path d=\"M{:.1},{:.1}l8,8m0,-8l-8,8\" stroke=\"{}\" stroke-width=\"2\"/>\n",
                    px - 4.0,
                    py - 4.0,
                    colors[m]
                ));
            }
        }
        if !path.is_empty() {
            svg.push_str(&format!(
                "<path d=\"{path}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\"/>\n",
                colors[m]
            ));
        }
        let ly = top + 20.0 + m as f64 * 20.0;
        svg.push_str(&format!(
            "<line x1=\"{:.1}\" y1=\"{ly:.1}\" x2=\"{:.1}\" y2=\"{ly:.1}\" stroke=\"{}\" stroke-width=\"2\"/><text x=\"{:.1}\" y=\"{:.1}\">{mode}</text>\n",
            W - right + 12.0,
            W - right + 32.0,
            colors[m],
            W - right + 38.0,
            ly + 4.0
        ));
    }
    svg.push_str(&format!(
        "<text x=\"{:.1}\" y=\"{:.1}\">× wrong hit/miss</text>\n</svg>\n",
        W - right + 12.0,
        top + 110.0
    ));
    svg
}
