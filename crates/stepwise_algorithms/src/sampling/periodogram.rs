//! The periodogram of a point set in a `width` x `height` domain:
//! `P(k) = |Σ_j exp(-2πi (kx x_j / width + ky y_j / height))|² / n` for integer frequencies
//! `kx, ky` from `-size/2` to `size/2 - 1` (cycles per width and per height). `P(0) = n`; for
//! points placed independently at random `P(k)` is 1 on average elsewhere (11.33 divided by n: white
//! noise), a regular grid puts spikes of height n at the multiples of its frequency, and a
//! Poisson-disk set leaves a dark disc around the centre.
//!
//! ```
//! use stepwise_algorithms::sampling::periodogram::periodogram;
//!
//! // Four points on a regular 2 x 2 grid: spikes at multiples of 2 cycles, nothing between.
//! let points = [[0.25, 0.25], [0.75, 0.25], [0.25, 0.75], [0.75, 0.75]];
//! let power = periodogram(&points, 1.0, 1.0, 4);
//! assert!((power[2][2] - 4.0).abs() < 1e-9); // DC at the centre: n
//! assert!((power[2][0] - 4.0).abs() < 1e-9); // kx = -2
//! assert!(power[2][3].abs() < 1e-9); // kx = 1
//! ```

use stepwise_core::{DVec2, Image, Panel, Pixels, Plot, Role, Scene, Series, Shape, WorldRect};

/// The largest periodogram, in frequencies per side.
pub const MAX_SIZE: usize = 128;

/// `size` x `size` powers, row `j` for `ky = j - size/2` and column `i` for `kx = i - size/2`, so
/// that DC is at `[size/2][size/2]`. Empty without points.
pub fn periodogram(points: &[[f64; 2]], width: f64, height: f64, size: usize) -> Vec<Vec<f64>> {
    let mut re = vec![0.0; size * size];
    let mut im = vec![0.0; size * size];
    if points.is_empty() {
        return vec![vec![0.0; size]; size];
    }
    let half = (size / 2) as f64;
    for &[x, y] in points {
        // exp(-2πi k x / width) for k = -size/2, -size/2 + 1, ...: the first, then a factor per
        // step, and the same along y: one complex product per frequency.
        let turn = |t: f64| {
            let angle = -std::f64::consts::TAU * t;
            (angle.cos(), angle.sin())
        };
        let (step_x, step_y) = (turn(x / width), turn(y / height));
        let first_x = turn(-half * x / width);
        let mut row = turn(-half * y / height);
        for j in 0..size {
            let mut column = first_x;
            for i in 0..size {
                let index = j * size + i;
                re[index] += row.0 * column.0 - row.1 * column.1;
                im[index] += row.0 * column.1 + row.1 * column.0;
                column = (
                    column.0 * step_x.0 - column.1 * step_x.1,
                    column.0 * step_x.1 + column.1 * step_x.0,
                );
            }
            row = (
                row.0 * step_y.0 - row.1 * step_y.1,
                row.0 * step_y.1 + row.1 * step_y.0,
            );
        }
    }
    let n = points.len() as f64;
    (0..size)
        .map(|j| {
            (0..size)
                .map(|i| {
                    let index = j * size + i;
                    (re[index] * re[index] + im[index] * im[index]) / n
                })
                .collect()
        })
        .collect()
}

/// The radially averaged periodogram: for each ring `ρ - 1/2 ≤ |k| < ρ + 1/2` (ρ = 1, 2, ... up
/// to the largest full ring) the mean power, as `[ρ, mean]`. DC is left out.
pub fn radial_average(power: &[Vec<f64>]) -> Vec<[f64; 2]> {
    let size = power.len();
    let half = (size / 2) as f64;
    let rings = size / 2;
    let mut sums = vec![(0.0, 0usize); rings + 1];
    for (j, row) in power.iter().enumerate() {
        for (i, value) in row.iter().enumerate() {
            let radius = (i as f64 - half).hypot(j as f64 - half);
            let ring = radius.round() as usize;
            if ring >= 1 && ring <= rings {
                sums[ring].0 += value;
                sums[ring].1 += 1;
            }
        }
    }
    sums.iter()
        .enumerate()
        .skip(1)
        .filter(|(_, (_, count))| *count > 0)
        .map(|(ring, (sum, count))| [ring as f64, sum / *count as f64])
        .collect()
}

/// The periodogram as an image of `size` x `size` pixels with pixel (i, j) at `origin + (i, j)`,
/// shaded by `log(1 + P) / log(1 + max P)` so that both the DC spike and the noise are seen.
pub fn image(power: &[Vec<f64>], origin: DVec2) -> Image {
    let size = power.len();
    let largest = power
        .iter()
        .flatten()
        .fold(0.0_f64, |m, &v| m.max(v))
        .max(1e-12);
    let scale = largest.ln_1p();
    let values = power
        .iter()
        .flat_map(|row| row.iter().map(|v| (v.ln_1p() / scale) as f32))
        .collect();
    Image::new(
        origin,
        size,
        size,
        Pixels::Shades {
            role: Role::Series(0),
            values,
        },
    )
}

/// The periodogram beside a picture as two panels: the image, and its radial average as a plot
/// with `reference` (what theory expects) beside the measured curve.
pub fn add_panels(scene: &mut Scene, power: &[Vec<f64>], title: String, reference: Series) {
    let size = power.len();
    let half = (size / 2) as f64;
    let mut spectrum = Scene::new(WorldRect::from_corners(
        DVec2::splat(-half - 1.5),
        DVec2::splat(half + 1.0),
    ))
    .titled("periodogram, DC at the centre");
    spectrum.push(Shape::Image(image(power, DVec2::splat(-half))));
    scene.add_panel(Panel::Scene(Box::new(spectrum)));
    scene.add_panel(Panel::Plot(Plot {
        title,
        x_label: "|k| (cycles per side)".to_owned(),
        y_label: "mean power".to_owned(),
        series: vec![
            Series {
                name: "measured".to_owned(),
                points: radial_average(power),
                role: Role::Series(0),
                filled: false,
                dashed: false,
            },
            reference,
        ],
    }));
}

/// The flat line of white noise (points placed independently at random, (11.33)) out to the
/// periodogram's edge, as a reference curve.
pub fn white_noise(size: usize) -> Series {
    Series {
        name: "uniform random: 1 (11.33)".to_owned(),
        points: vec![[1.0, 1.0], [(size / 2) as f64, 1.0]],
        role: Role::Guide,
        filled: false,
        dashed: true,
    }
}
