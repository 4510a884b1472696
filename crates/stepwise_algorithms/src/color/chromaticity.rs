//! The CIE chart's geometry (2.4.2, 2.4.3): the spectral locus, the purple line, the Planckian
//! locus, dominant and complementary wavelengths with excitation purity, and the gamut triangles of
//! the script's phosphors.
//!
//! ```
//! use stepwise_algorithms::color::chromaticity;
//!
//! let locus = chromaticity::chart_spectral_locus();
//! assert_eq!(locus.len(), 81); // 380, 385, ..., 780 nm
//! let d65 = [0.3127, 0.3290];
//! let green = chromaticity::dominant_wavelength([0.3, 0.5], d65).expect("a hue");
//! assert!(!green.complementary && (540.0..560.0).contains(&green.wavelength_nm));
//! ```

use std::sync::LazyLock;

use super::data;

/// First wavelength of the chart's spectral locus, nm.
pub const CHART_FIRST_NM: u32 = 380;
/// Last wavelength of the chart's spectral locus, nm; the purple line joins it to the first.
pub const CHART_LAST_NM: u32 = 780;
/// Distance between the chart's locus points, nm.
pub const CHART_STEP_NM: u32 = 5;

/// The chromaticity of the spectral colour at `nm` (360-830 nm).
pub fn locus_xy(nm: f64) -> Option<[f64; 2]> {
    data::chromaticity(data::cmf(nm)?)
}

/// The spectral locus as `[nm, x, y]` from `first_nm` to `last_nm` (inclusive, both within
/// 360-830) every `step_nm` nm; empty for a zero step or an empty range.
pub fn spectral_locus(first_nm: u32, last_nm: u32, step_nm: u32) -> Vec<[f64; 3]> {
    if step_nm == 0 {
        return Vec::new();
    }
    (first_nm..=last_nm)
        .step_by(step_nm as usize)
        .filter_map(|nm| {
            let nm = f64::from(nm);
            locus_xy(nm).map(|[x, y]| [nm, x, y])
        })
        .collect()
}

/// The chart's spectral locus: every 5 nm from 380 to 780 nm (81 points).
pub fn chart_spectral_locus() -> Vec<[f64; 3]> {
    spectral_locus(CHART_FIRST_NM, CHART_LAST_NM, CHART_STEP_NM)
}

/// The boundary of the chart at 1 nm, 380-780 nm: the horseshoe that the purple line closes.
static BOUNDARY: LazyLock<Vec<[f64; 3]>> =
    LazyLock::new(|| spectral_locus(CHART_FIRST_NM, CHART_LAST_NM, 1));

/// The ends of the purple line: the chromaticities of 380 nm and 780 nm.
pub fn purple_line() -> [[f64; 2]; 2] {
    let first = BOUNDARY.first().copied().unwrap_or([0.0; 3]);
    let last = BOUNDARY.last().copied().unwrap_or([0.0; 3]);
    [[first[1], first[2]], [last[1], last[2]]]
}

/// Whether `xy` lies inside the horseshoe closed by the purple line (on the boundary counts as
/// inside), by the even-odd rule over the 1 nm boundary.
pub fn inside_spectral_locus(xy: [f64; 2]) -> bool {
    let points = &*BOUNDARY;
    let [px, py] = xy;
    let mut inside = false;
    for (i, a) in points.iter().enumerate() {
        let b = points[(i + 1) % points.len()];
        let (ax, ay, bx, by) = (a[1], a[2], b[1], b[2]);
        // On the segment: inside.
        let cross = (bx - ax) * (py - ay) - (by - ay) * (px - ax);
        let within = (px - ax) * (px - bx) <= 0.0 && (py - ay) * (py - by) <= 0.0;
        if cross.abs() < 1e-12 && within {
            return true;
        }
        if (ay > py) != (by > py) {
            let x_cross = ax + (py - ay) / (by - ay) * (bx - ax);
            if px < x_cross {
                inside = !inside;
            }
        }
    }
    inside
}

/// Where a colour's hue points in the chart, seen from a white point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dominant {
    /// The dominant wavelength, or for a purple the complementary one, nm (interpolated between
    /// the 1 nm samples).
    pub wavelength_nm: f64,
    /// True for a purple: the ray from the white point through the colour leaves the chart across
    /// the purple line, and `wavelength_nm` is where the opposite ray meets the spectral locus.
    pub complementary: bool,
    /// Excitation purity: the distance from the white point to the colour over the distance from
    /// the white point to `boundary` (0 at the white point, 1 on the boundary, above 1 outside).
    pub purity: f64,
    /// Where the ray from the white point through the colour leaves the chart (on the spectral
    /// locus, or on the purple line for a purple).
    pub boundary: [f64; 2],
    /// The spectral colour at `wavelength_nm`.
    pub locus: [f64; 2],
}

/// The farthest crossing of the ray `from + t d` (t > 0) with the boundary's segments: `(t, point,
/// nm)` where `nm` is `None` on the purple line.
fn farthest_crossing(from: [f64; 2], d: [f64; 2]) -> Option<(f64, [f64; 2], Option<f64>)> {
    let points = &*BOUNDARY;
    let cross = |u: [f64; 2], v: [f64; 2]| u[0] * v[1] - u[1] * v[0];
    let mut best: Option<(f64, [f64; 2], Option<f64>)> = None;
    for (i, a) in points.iter().enumerate() {
        let purple = i + 1 == points.len();
        let b = points[(i + 1) % points.len()];
        let e = [b[1] - a[1], b[2] - a[2]];
        let denominator = cross(d, e);
        if denominator.abs() < 1e-15 {
            continue;
        }
        let offset = [a[1] - from[0], a[2] - from[1]];
        let t = cross(offset, e) / denominator;
        let s = cross(offset, d) / denominator;
        // A ray through a sample point meets both segments there at s = 1 and s = 0; rounding may
        // put those just outside [0, 1], so allow a little slack and clamp.
        if t <= 0.0 || !(-1e-9..=1.0 + 1e-9).contains(&s) {
            continue;
        }
        let s = s.clamp(0.0, 1.0);
        let point = [a[1] + s * e[0], a[2] + s * e[1]];
        let nm = (!purple).then(|| a[0] + s * (b[0] - a[0]));
        if best.is_none_or(|(best_t, _, _)| t > best_t) {
            best = Some((t, point, nm));
        }
    }
    best
}

/// The dominant wavelength and excitation purity of `xy` seen from `white`, or for a purple the
/// complementary wavelength (the chart's boundary is the 1 nm locus from 380 to 780 nm and the
/// purple line). `None` when the colour is the white point, a coordinate is not finite, or the
/// white point lies outside the chart.
pub fn dominant_wavelength(xy: [f64; 2], white: [f64; 2]) -> Option<Dominant> {
    if !(xy.iter().chain(&white).all(|v| v.is_finite()) && inside_spectral_locus(white)) {
        return None;
    }
    let d = [xy[0] - white[0], xy[1] - white[1]];
    let distance = d[0].hypot(d[1]);
    if distance < 1e-12 {
        return None;
    }
    let (t, boundary, nm) = farthest_crossing(white, d)?;
    let purity = 1.0 / t;
    if let Some(nm) = nm {
        return Some(Dominant {
            wavelength_nm: nm,
            complementary: false,
            purity,
            boundary,
            locus: boundary,
        });
    }
    let (_, locus, nm) = farthest_crossing(white, [-d[0], -d[1]])?;
    Some(Dominant {
        wavelength_nm: nm?,
        complementary: true,
        purity,
        boundary,
        locus,
    })
}

/// A named triangle of primaries in the chart.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gamut {
    /// What the primaries are.
    pub name: &'static str,
    /// Chromaticities of red, green and blue.
    pub primaries: [[f64; 2]; 3],
}

/// The gamuts the chart shows: the script's phosphors (2.4.3 and the NTSC table of 2.5.4) and sRGB
/// (IEC 61966-2-1).
pub const GAMUTS: [Gamut; 4] = [
    Gamut {
        name: "sRGB",
        primaries: [[0.64, 0.33], [0.30, 0.60], [0.15, 0.06]],
    },
    Gamut {
        name: "NTSC",
        primaries: [[0.67, 0.33], [0.21, 0.71], [0.14, 0.08]],
    },
    Gamut {
        name: "short-persistence phosphors",
        primaries: [[0.61, 0.35], [0.29, 0.59], [0.15, 0.063]],
    },
    Gamut {
        name: "long-persistence phosphors",
        primaries: [[0.62, 0.33], [0.21, 0.685], [0.15, 0.063]],
    },
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_locus_runs_around_the_white_points() {
        assert!(inside_spectral_locus([0.3127, 0.3290]));
        assert!(inside_spectral_locus([0.4476, 0.4074]));
        assert!(!inside_spectral_locus([0.05, 0.9]));
        assert!(inside_spectral_locus([0.1, 0.8]));
        assert!(!inside_spectral_locus([0.6, 0.1]));
        assert!(!inside_spectral_locus([-0.1, 0.3]));
        // A locus point is on the boundary.
        let [_, x, y] = chart_spectral_locus()[40];
        assert!(inside_spectral_locus([x, y]));
    }

    #[test]
    fn spectral_colours_are_their_own_dominant_wavelength() {
        let white = [0.3127, 0.3290];
        for nm in [450.0, 480.0, 505.0, 530.0, 575.0, 600.0, 650.0] {
            let xy = locus_xy(nm).expect("in range");
            let dominant = dominant_wavelength(xy, white).expect("a hue");
            assert!(!dominant.complementary, "{nm}");
            assert!(
                (dominant.wavelength_nm - nm).abs() < 1e-6,
                "{nm}: {dominant:?}"
            );
            assert!((dominant.purity - 1.0).abs() < 1e-9, "{nm}");
            // Halfway to the white point: half the purity.
            let half = [
                f64::midpoint(xy[0], white[0]),
                f64::midpoint(xy[1], white[1]),
            ];
            let half = dominant_wavelength(half, white).expect("a hue");
            assert!((half.purity - 0.5).abs() < 1e-9, "{nm}");
        }
    }

    #[test]
    fn a_ray_through_a_sample_point_finds_it() {
        // The ray from D65 through a point on the way to the 520 nm sample passes exactly
        // through the sample, where two boundary segments meet.
        let white = [0.3127, 0.3290];
        for nm in [470.0, 490.0, 505.0, 520.0, 540.0, 570.0, 600.0] {
            let locus = locus_xy(nm).expect("in range");
            for fraction in [0.05, 0.1, 0.5, 0.9] {
                let xy = [
                    locus[0] + fraction * (white[0] - locus[0]),
                    locus[1] + fraction * (white[1] - locus[1]),
                ];
                let dominant = dominant_wavelength(xy, white).expect("a hue");
                assert!(
                    (dominant.wavelength_nm - nm).abs() < 1e-6,
                    "{nm} {fraction}"
                );
                assert!(
                    (dominant.purity - (1.0 - fraction)).abs() < 1e-9,
                    "{nm} {fraction}"
                );
            }
        }
    }

    #[test]
    fn purples_have_a_complementary_wavelength() {
        let white = [0.3127, 0.3290];
        let magenta = [0.35, 0.2];
        let dominant = dominant_wavelength(magenta, white).expect("a hue");
        assert!(dominant.complementary);
        assert!(
            (490.0..570.0).contains(&dominant.wavelength_nm),
            "{dominant:?}"
        );
        assert!(dominant.purity > 0.0 && dominant.purity < 1.0);
        assert_eq!(dominant_wavelength(white, white), None);
        assert_eq!(dominant_wavelength([f64::NAN, 0.3], white), None);
        assert_eq!(dominant_wavelength([0.3, 0.3], [0.9, 0.9]), None);
    }
}
