//! The picture: the signal, the basis wave, the spectrum so far in bands over one axis (n for
//! samples, k for bins); beside it, in one panel, the basis on the unit circle and the products
//! walking head to tail to X(k). With a kernel the bands turn to g, its spectrum, the product
//! and x * g.

use glam::DVec2;
use stepwise_core::{Anchor, Panel, Role, Scene, Shape, WorldRect};

use super::run::{FourierState, Phase, Stage, signed_frequency};
use super::{Complex64, basis};
use crate::signal::stems::{BAND, Band, band_top, bands_height, baselines, stems, ticks};

/// Curve points per sample on the continuous basis wave.
const CURVE_STEPS: usize = 8;

/// The bands shown: their names and how many, fixed for a run so the view never moves.
fn band_names(st: &FourierState) -> Vec<&'static str> {
    let later = st.stage >= Stage::Kernel;
    let mut names = vec![if st.is_complex() { "Re x(n)" } else { "x(n)" }];
    if st.is_complex() {
        names.push("Im x(n)");
    }
    if later {
        names.extend(["Re g(n), padded", "|G(k)|"]);
    } else if st.stage >= Stage::Compared {
        names.extend(["Re X(k)", "Im X(k)"]);
    } else {
        names.extend(["Re w(n)", "Im w(n)"]);
    }
    names.push(if st.stage >= Stage::Multiplied {
        "|Y(k)| = |X(k) G(k)|"
    } else {
        "|X(k)|"
    });
    if st.theorem.is_some() {
        names.push("Re (x * g)(n)");
    }
    names
}

/// The main picture and its two panels.
pub(super) fn draw(st: &FourierState) -> Scene {
    let len = st.len();
    let names = band_names(st);
    let count = names.len();
    let height = bands_height(count);
    let right = len as f64 - 0.5;
    let title = match (st.at, st.stage) {
        (Some((k, _)), _) => format!("bin k = {k}: the signal, the basis wave, X so far"),
        (None, Stage::Kernel) => "the kernel g and its spectrum G".to_owned(),
        (None, Stage::Multiplied) => "the spectra multiplied: Y = X · G".to_owned(),
        (None, Stage::Inverted | Stage::Returned) if st.theorem.is_some() => {
            "x * g (circular) from X · G; the dots summed directly".to_owned()
        }
        _ => "the signal and its spectrum".to_owned(),
    };
    let mut scene = Scene::new(WorldRect::from_corners(
        DVec2::new(-6.0, -1.4),
        DVec2::new(right + 0.8, height + 1.5),
    ))
    .titled(title);
    let top = |i: usize| band_top(height, i);
    let mut bands: Vec<Band> = Vec::with_capacity(count);
    let mut next = 0;
    let mut band = |values: &[f64]| {
        let made = Band::new(top(next), values);
        next += 1;
        bands.push(made);
        made
    };
    let re: Vec<f64> = st.x.iter().map(|v| v.re).collect();
    let signal = band(&re);
    stems(&mut scene, &signal, indexed(&re), Role::Series(0));
    if st.is_complex() {
        let im: Vec<f64> = st.x.iter().map(|v| v.im).collect();
        let imaginary = band(&im);
        stems(&mut scene, &imaginary, indexed(&im), Role::Series(1));
    }
    match &st.theorem {
        Some(theorem) if st.stage >= Stage::Kernel => {
            let g: Vec<f64> = theorem.g.iter().map(|v| v.re).collect();
            let kernel = band(&g);
            stems(&mut scene, &kernel, indexed(&g), Role::Series(2));
            let sizes = norms(&theorem.kernel_spectrum);
            let spectrum = band(&sizes);
            stems(&mut scene, &spectrum, indexed(&sizes), Role::Series(3));
        }
        _ if st.stage >= Stage::Compared => {
            // The spectrum's real and imaginary parts, where the basis wave was.
            let re: Vec<f64> = st.spectrum.iter().map(|v| v.re).collect();
            let im: Vec<f64> = st.spectrum.iter().map(|v| v.im).collect();
            let scale: Vec<f64> = re.iter().chain(&im).copied().collect();
            let (re_band, im_band) = (band(&scale), band(&scale));
            stems(&mut scene, &re_band, indexed(&re), Role::Series(2));
            stems(&mut scene, &im_band, indexed(&im), Role::Series(3));
        }
        _ => {
            let re_band = band(&[-1.0, 1.0]);
            let im_band = band(&[-1.0, 1.0]);
            if let Some((k, _)) = st.at {
                basis_bands(&mut scene, [&re_band, &im_band], k, len);
            }
        }
    }
    spectrum_band(&mut scene, st, &mut band);
    if let Some(theorem) = &st.theorem {
        let direct: Vec<f64> = theorem.direct.iter().map(|v| v.re).collect();
        let result = band(&direct);
        if st.stage >= Stage::Inverted {
            let inverse: Vec<f64> = theorem.inverse.iter().map(|v| v.re).collect();
            stems(&mut scene, &result, indexed(&inverse), Role::Chosen);
            for (n, value) in indexed(&direct) {
                scene.point(result.at(n, value), "", Role::Ideal);
            }
        }
    }
    baselines(&mut scene, &bands, &names, [-0.5, right]);
    // Sample numbers under the signal's band, bin numbers under the spectrum's.
    let below = |band: &Band, top: f64| Band {
        base: band.base.min(top - BAND),
        scale: 0.0,
        step: 1.0,
    };
    ticks(&mut scene, &below(&bands[0], top(0)), len, 1.0);
    let spectrum_index = count - 1 - usize::from(st.theorem.is_some());
    ticks(
        &mut scene,
        &below(&bands[spectrum_index], top(spectrum_index)),
        len,
        1.0,
    );
    // The complex plane belongs to the bins; once they are summed the bands get the room.
    if st.stage == Stage::Bins {
        scene.add_panel(Panel::Scene(Box::new(complex_panel(st))));
    }
    scene
}

/// `(index, value)` pairs for [`stems`].
fn indexed(values: &[f64]) -> impl Iterator<Item = (f64, f64)> + '_ {
    values.iter().enumerate().map(|(n, v)| (n as f64, *v))
}

fn norms(values: &[Complex64]) -> Vec<f64> {
    values.iter().map(|v| v.norm()).collect()
}

/// The basis wave of bin `k`: its samples as stems over the continuous wave of the lowest
/// frequency through them (k, or k - N above N/2).
fn basis_bands(scene: &mut Scene, [re_band, im_band]: [&Band; 2], k: usize, len: usize) {
    let frequency = signed_frequency(k, len) as f64;
    let steps = (len - 1).max(1) * CURVE_STEPS;
    let curve = |part: fn(f64) -> f64, band: &Band| -> Vec<DVec2> {
        (0..=steps)
            .map(|i| {
                let t = i as f64 / CURVE_STEPS as f64;
                band.at(t, part(std::f64::consts::TAU * frequency * t / len as f64))
            })
            .collect()
    };
    scene.push(Shape::Polyline {
        points: curve(f64::cos, re_band),
        role: Role::Guide,
        dashed: false,
    });
    scene.push(Shape::Polyline {
        points: curve(|angle| -angle.sin(), im_band),
        role: Role::Guide,
        dashed: false,
    });
    let wave: Vec<Complex64> = (0..len).map(|n| basis(k, n, len)).collect();
    let re: Vec<f64> = wave.iter().map(|v| v.re).collect();
    let im: Vec<f64> = wave.iter().map(|v| v.im).collect();
    stems(scene, re_band, indexed(&re), Role::Series(2));
    stems(scene, im_band, indexed(&im), Role::Series(3));
}

/// |X(k)| so far over the FFT's magnitudes as dots; from the product on, |Y(k)|.
fn spectrum_band(scene: &mut Scene, st: &FourierState, band: &mut impl FnMut(&[f64]) -> Band) {
    match &st.theorem {
        Some(theorem) if st.stage >= Stage::Multiplied => {
            let sizes = norms(&theorem.product);
            let product = band(&sizes);
            stems(scene, &product, indexed(&sizes), Role::Chosen);
        }
        _ => {
            let guide = norms(&st.fft);
            let spectrum = band(&guide);
            let sizes = norms(&st.spectrum);
            stems(scene, &spectrum, indexed(&sizes), Role::Chosen);
            for (k, size) in indexed(&guide) {
                scene.point(spectrum.at(k, size), "", Role::Ideal);
            }
            if let Some((k, Phase::Summed)) = st.at {
                scene.point(
                    spectrum.at(k as f64, sizes[k]),
                    format!("|X({k})|"),
                    Role::Current,
                );
            }
        }
    }
}

/// Where the two planes of the complex panel are centred: the unit circle left, the sum right.
const CIRCLE_CENTER: DVec2 = DVec2::new(-1.55, 0.0);
const SUM_CENTER: DVec2 = DVec2::new(1.55, 0.0);

/// The real and imaginary axes through `center`, `half` each way, named.
fn complex_axes(scene: &mut Scene, center: DVec2, half: f64) {
    scene.segment(
        center - DVec2::X * half,
        center + DVec2::X * half,
        Role::Guide,
    );
    scene.segment(
        center - DVec2::Y * half,
        center + DVec2::Y * half,
        Role::Guide,
    );
    scene.text(
        center + DVec2::new(half * 1.02, 0.0),
        "Re",
        Anchor::Left,
        Role::Label,
    );
    scene.text(
        center + DVec2::new(half * 0.04, half),
        "Im",
        Anchor::Left,
        Role::Label,
    );
}

/// The complex plane twice, side by side: the basis samples w(n) of the current bin on the unit
/// circle, and the products head to tail from 0 to X(k) with the bins summed so far as dots.
/// The sum's plane is scaled so that the run's largest partial sum reaches the circle's radius
/// (so both read alike, in the app and in exports); a tick names that size.
fn complex_panel(st: &FourierState) -> Scene {
    let mut scene = Scene::new(WorldRect::from_corners(
        DVec2::new(-3.05, -1.45),
        DVec2::new(3.15, 1.45),
    ))
    .titled("w(n) on the unit circle;   Σ p(n) head to tail to X(k)");
    circle_plane(&mut scene, st);
    sum_plane(&mut scene, st);
    scene
}

fn circle_plane(scene: &mut Scene, st: &FourierState) {
    complex_axes(scene, CIRCLE_CENTER, 1.2);
    scene.push(Shape::Ellipse {
        center: CIRCLE_CENTER,
        radii: DVec2::ONE,
        role: Role::Guide,
    });
    let Some((k, _)) = st.at else {
        return;
    };
    let len = st.len();
    let at = |n: usize| {
        let w = basis(k, n, len);
        CIRCLE_CENTER + DVec2::new(w.re, w.im)
    };
    for n in 0..len {
        scene.point(at(n), "", Role::Series(2));
    }
    // The first step round the circle: its size is k/N of a turn, clockwise (the minus sign).
    if len > 1 && k != 0 && 2 * k != len {
        scene.push(Shape::Arrow {
            from: at(0),
            to: at(1),
            role: Role::Current,
        });
    }
    scene.point(at(0), "w(0)", Role::Current);
    if len > 1 && at(1).distance(at(0)) > 0.2 {
        scene.point(at(1), "w(1)", Role::Current);
    }
}

fn sum_plane(scene: &mut Scene, st: &FourierState) {
    let per_unit = 1.0 / st.reach;
    complex_axes(scene, SUM_CENTER, 1.2);
    scene.segment(
        SUM_CENTER + DVec2::new(1.0, -0.04),
        SUM_CENTER + DVec2::new(1.0, 0.04),
        Role::Label,
    );
    scene.text(
        SUM_CENTER + DVec2::new(1.0, -0.14),
        crate::color::num(st.reach),
        Anchor::Center,
        Role::Label,
    );
    let point = |v: Complex64| SUM_CENTER + DVec2::new(v.re, v.im) * per_unit;
    for (k, value) in st.spectrum.iter().enumerate() {
        let current = st.at.is_some_and(|(at, _)| at == k);
        if !current {
            // Named while few enough to read; the table names every bin.
            let label = if st.len() <= 16 && k + 8 > st.spectrum.len() {
                format!("X({k})")
            } else {
                String::new()
            };
            scene.point(point(*value), label, Role::Set);
        }
    }
    let Some((k, phase)) = st.at else {
        return;
    };
    if phase == Phase::Basis {
        return;
    }
    let mut sum = Complex64::new(0.0, 0.0);
    for (i, product) in st.products(k).into_iter().enumerate() {
        if product.norm() > 0.0 {
            scene.push(Shape::Arrow {
                from: point(sum),
                to: point(sum + product),
                role: if i % 2 == 0 {
                    Role::Candidate
                } else {
                    Role::Series(2)
                },
            });
        }
        sum += product;
    }
    if phase == Phase::Summed {
        scene.push(Shape::Arrow {
            from: SUM_CENTER,
            to: point(sum),
            role: Role::Current,
        });
        scene.point(point(sum), format!("X({k})"), Role::Current);
    }
}
