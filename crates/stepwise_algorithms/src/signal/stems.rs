//! Stem plots in bands, the picture every discrete signal of this chapter is drawn as: one band
//! per signal, stacked over a shared sample axis, each with its baseline and its name; a finely
//! sampled function is drawn as a curve instead.

use glam::DVec2;
use stepwise_core::{Anchor, Role, Scene, Shape};

/// Band height in world units (one unit per sample along the axis).
pub const BAND: f64 = 3.0;
/// The gap between two bands.
pub const GAP: f64 = 1.6;

/// One band: a baseline at `base`, stems scaled so that the largest value in size reaches the
/// band's edge (half the band each way when there are negative values).
#[derive(Debug, Clone, Copy)]
pub struct Band {
    /// The baseline's height.
    pub base: f64,
    /// World units per unit of value.
    pub scale: f64,
    /// World units from one sample to the next along the axis (1, or less for a function
    /// sampled finely, which would otherwise be very wide).
    pub step: f64,
}

impl Band {
    /// A band whose top edge is at `top`, scaled to hold every value of `values`.
    pub fn new(top: f64, values: &[f64]) -> Self {
        let extent = values.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
        // A rounding residue (-1e-16 for a zero bin) does not make a band signed.
        let negative = values.iter().any(|v| *v < -1e-9 * extent);
        let reach = if negative { BAND / 2.0 } else { BAND };
        Self {
            base: if negative {
                top - BAND / 2.0
            } else {
                top - BAND
            },
            scale: if extent > 0.0 { reach / extent } else { 0.0 },
            step: 1.0,
        }
    }

    /// The band with `step` world units between samples.
    #[must_use]
    pub fn stepped(self, step: f64) -> Self {
        Self { step, ..self }
    }

    /// The point of value `value` above sample position `m`.
    pub fn at(&self, m: f64, value: f64) -> DVec2 {
        DVec2::new(m * self.step, self.base + value * self.scale)
    }
}

/// The top edge of band `k` (0 at the top) of a picture `height` high.
pub fn band_top(height: f64, k: usize) -> f64 {
    height - k as f64 * (BAND + GAP)
}

/// The height of `count` bands with the gaps between them.
pub fn bands_height(count: usize) -> f64 {
    count as f64 * BAND + count.saturating_sub(1) as f64 * GAP
}

/// A stem (a segment up from the baseline and a dot) for each `(position, value)`.
pub fn stems(
    scene: &mut Scene,
    band: &Band,
    samples: impl Iterator<Item = (f64, f64)>,
    role: Role,
) {
    for (m, value) in samples {
        let top = band.at(m, value);
        scene.segment(band.at(m, 0.0), top, role);
        scene.point(top, "", role);
    }
}

/// Each band's baseline from `left` to `right` (world units) and its name left of it.
pub fn baselines(scene: &mut Scene, bands: &[Band], names: &[&str], [left, right]: [f64; 2]) {
    for (band, name) in bands.iter().zip(names) {
        scene.segment(
            DVec2::new(left, band.base),
            DVec2::new(right, band.base),
            Role::Guide,
        );
        scene.text(
            DVec2::new(left - 0.4, band.base),
            *name,
            Anchor::Right,
            Role::Label,
        );
    }
}

/// Sample positions under `band`, about eight of them over `0..count`: the sample numbers, or
/// with a spacing other than 1 the positions `m · spacing` of a sampled function.
pub fn ticks(scene: &mut Scene, band: &Band, count: usize, spacing: f64) {
    // At least two world units apart, so that labels like 0.875 do not run into each other,
    // and for a sampled function at round positions (multiples of 1, 2 or 5 times a power of
    // ten) when the spacing allows.
    let mut every = (count / 8).max(1);
    if spacing < 1.0 {
        every = every.max((2.0 / band.step).ceil() as usize);
        let least = every as f64 * spacing;
        let decade = 10_f64.powf(least.log10().floor());
        if let Some(round) = [1.0, 2.0, 5.0, 10.0]
            .iter()
            .map(|factor| factor * decade)
            .find(|round| *round >= least - 1e-9)
        {
            let samples = round / spacing;
            if (samples - samples.round()).abs() < 1e-9 {
                every = samples.round() as usize;
            }
        }
    }
    for m in (0..count).step_by(every.max(1)) {
        scene.text(
            band.at(m as f64, 0.0) - DVec2::Y * 0.5,
            stepwise_core::edit::real_text(m as f64 * spacing),
            Anchor::Center,
            Role::Label,
        );
    }
}

/// A sampled function: a curve through `(position, value)` in order of position; with
/// `zero_beyond` down to zero one sample beyond each end (the function is zero where it has no
/// samples, so a box keeps its edges), otherwise ending at its last sample (a result so far).
pub fn curve(
    scene: &mut Scene,
    band: &Band,
    samples: impl Iterator<Item = (f64, f64)>,
    role: Role,
    zero_beyond: bool,
) {
    let mut samples: Vec<(f64, f64)> = samples.collect();
    stepwise_core::sort_by_number(&mut samples, |&(m, _)| m);
    let (Some(&(first, _)), Some(&(last, _))) = (samples.first(), samples.last()) else {
        return;
    };
    let mut points: Vec<DVec2> = samples
        .iter()
        .map(|&(m, value)| band.at(m, value))
        .collect();
    if zero_beyond {
        points.insert(0, band.at(first - 1.0, 0.0));
        points.push(band.at(last + 1.0, 0.0));
    }
    if points.len() == 1 {
        scene.point(points[0], "", role);
    } else {
        scene.push(Shape::Polyline {
            points,
            role,
            dashed: false,
        });
    }
}

/// The area between the baseline and a sampled function (an integrand), filled.
pub fn area(scene: &mut Scene, band: &Band, samples: impl Iterator<Item = (f64, f64)>, role: Role) {
    let tops: Vec<DVec2> = samples.map(|(m, value)| band.at(m, value)).collect();
    let (Some(first), Some(last)) = (tops.first(), tops.last()) else {
        return;
    };
    let mut points = vec![DVec2::new(first.x, band.base)];
    points.extend(tops.iter().copied());
    points.push(DVec2::new(last.x, band.base));
    scene.push(Shape::Polygon { points, role });
    scene.push(Shape::Polyline {
        points: tops,
        role,
        dashed: false,
    });
}
