//! Numbers and polygons as text, for links and text fields.

use super::Polygons;

/// Formats a real for links and text fields: integers without a fraction, others in Rust's
/// shortest round-trip form; -0 as 0.
pub fn real_text(value: f64) -> String {
    let value = if value == 0.0 { 0.0 } else { value };
    if value.fract() == 0.0 && value.abs() < 1e15 {
        format!("{value:.0}")
    } else {
        format!("{value}")
    }
}

/// Reals separated by commas.
pub fn reals_text(values: &[f64]) -> String {
    values
        .iter()
        .map(|v| real_text(*v))
        .collect::<Vec<_>>()
        .join(",")
}

/// Polygons as text: vertices' components separated by `,`, vertices by `;`, polygons by
/// `separator` (`|` in links, a new line in the editor).
pub fn polygons_text(polygons: &Polygons, separator: &str) -> String {
    polygons
        .polygons
        .iter()
        .map(|polygon| {
            polygon
                .iter()
                .map(|vertex| reals_text(&vertex[..polygons.dim.min(3)]))
                .collect::<Vec<_>>()
                .join(";")
        })
        .collect::<Vec<_>>()
        .join(separator)
}

/// Parses finite reals separated by commas.
pub fn parse_reals(text: &str) -> Option<Vec<f64>> {
    text.split(',')
        .map(|s| s.trim().parse::<f64>().ok().filter(|v| v.is_finite()))
        .collect()
}

/// At most 40 characters of `text`, for messages.
pub(crate) fn shorten(text: &str) -> String {
    let mut short: String = text.chars().take(40).collect();
    if text.chars().count() > 40 {
        short.push('…');
    }
    short
}

/// Reads polygons written by [`polygons_text`]: polygons separated by `|` or new lines.
pub fn parse_polygons(text: &str, dim: usize) -> Result<Polygons, String> {
    let names = if dim == 3 { "x,y,z" } else { "x,y" };
    let polygons = text
        .split(['\n', '|'])
        .map(str::trim)
        .filter(|line| !line.is_empty())
        .enumerate()
        .map(|(index, line)| {
            line.split(';')
                .map(str::trim)
                .filter(|v| !v.is_empty())
                .map(|vertex| {
                    parse_reals(vertex)
                        .filter(|v| v.len() == dim)
                        .map(|v| [v[0], v[1], v.get(2).copied().unwrap_or(0.0)])
                        .ok_or_else(|| {
                            format!(
                                "polygon {index}: vertex `{}` is not {dim} numbers {names}",
                                shorten(vertex)
                            )
                        })
                })
                .collect::<Result<Vec<_>, _>>()
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Polygons { dim, polygons })
}
