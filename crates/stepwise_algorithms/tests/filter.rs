//! Band limitation by filtering (11.3.1), `aa.filter`: the B-splines built by convolution against
//! their piecewise polynomials and `sincⁿ`, their convergence to the Gaussian, the bands, the
//! script's 7 x 7 kernels, and the filtered image against a direct sum written here.

#![allow(
    clippy::many_single_char_names,
    clippy::needless_range_loop,
    reason = "the kernel's indices m, n and the pixel's i, j as the script writes them"
)]

mod common;

use common::{assert_refusals_name_fields, run_json};
use serde_json::json;
use stepwise_algorithms::aa::filter::{
    DX, Kernel, MAX_FREQUENCY, bands, bspline, gaussian, response, sinc, spectrum,
};
use stepwise_algorithms::texture::Texture;

/// The algorithm these tests run.
const ID: &str = "aa.filter";

#[test]
fn b_splines_by_convolution_are_the_piecewise_polynomials_and_integrate_to_one() {
    // The tent and the quadratic B-spline in closed form.
    let tent = |x: f64| (1.0 - x.abs()).max(0.0);
    let quadratic = |x: f64| {
        let a = x.abs();
        if a <= 0.5 {
            0.75 - a * a
        } else if a <= 1.5 {
            (1.5 - a).powi(2) / 2.0
        } else {
            0.0
        }
    };
    for (order, closed) in [(2, &tent as &dyn Fn(f64) -> f64), (3, &quadratic)] {
        let g = bspline(order);
        for (k, value) in g.values.iter().enumerate() {
            let x = g.x(k);
            assert!(
                (value - closed(x)).abs() < 0.02,
                "g{order}({x}) = {value}, closed form {}",
                closed(x)
            );
        }
    }
    for order in 1..=6 {
        let g = bspline(order);
        let area: f64 = g.values.iter().sum::<f64>() * DX;
        assert!((area - 1.0).abs() < 1e-9, "g{order} integrates to {area}");
        // Support [-n/2, n/2], sampled at the midpoints: n half-steps in from each end.
        let (half, inset) = (f64::from(order) / 2.0, f64::from(order) * DX / 2.0);
        assert!((g.x(0) + half - inset).abs() < 1e-9);
        assert!((g.x(g.values.len() - 1) - half + inset).abs() < 1e-9);
    }
}

#[test]
fn their_responses_are_sinc_to_the_n_and_the_gaussian_is_the_limit() {
    for order in 1..=6 {
        let g = bspline(order);
        for m in 0..=160 {
            let f = f64::from(m) / 40.0;
            let closed = sinc(f).powi(order as i32);
            assert!(
                (response(&g, f) - closed).abs() < 2e-3,
                "order {order}, f = {f}: {} against {closed}",
                response(&g, f)
            );
        }
    }
    // The largest gap to the Gaussian of the same variance n/12 shrinks as n grows.
    let mut previous = f64::INFINITY;
    for order in [1, 2, 4, 8] {
        let g = bspline(order);
        let normal = gaussian(f64::from(order) / 12.0, 6.0);
        let gap = g
            .values
            .iter()
            .enumerate()
            .map(|(k, v)| (v - normal.at(g.x(k))).abs())
            .fold(0.0, f64::max);
        assert!(gap < previous, "order {order}: {gap} after {previous}");
        previous = gap;
    }
    assert!(previous < 0.01, "g8 is {previous} from the Gaussian");
}

#[test]
fn higher_orders_narrow_the_pass_band_and_reach_the_stop_band_sooner() {
    let mut last = bands(&spectrum(&bspline(1)));
    // The box: brute force over the closed form on a fine grid, the last f ≤ 4 where
    // |sinc f| > 0.1 (in the side lobe between 2 and 3; the next lobe peaks below 0.1).
    let last_above = (0..=40_000)
        .map(|m| f64::from(m) / 10_000.0)
        .filter(|f| sinc(*f).abs() > 0.1)
        .fold(0.0, f64::max);
    let stop = last.stop_start.expect("within f ≤ 4");
    assert!(
        stop > last_above && stop - last_above < 2.0 / 64.0,
        "box stop band from {stop}, closed form above 0.1 up to {last_above}"
    );
    for order in 2..=6 {
        let now = bands(&spectrum(&bspline(order)));
        assert!(now.pass_end <= last.pass_end, "order {order}");
        let (a, b) = (
            now.stop_start.expect("stop band"),
            last.stop_start.expect("stop band"),
        );
        assert!(a < b, "order {order}: stop band from {a} after {b}");
        // sincⁿ f = 0.9 where the pass band ends, on the grid of 1/64.
        let f = now.pass_end;
        assert!(sinc(f).powi(order as i32) < 0.9 && sinc(f - 1.0 / 64.0).powi(order as i32) >= 0.9);
        last = now;
    }
    assert!(last.stop_start.is_some_and(|f| f < MAX_FREQUENCY));
}

#[test]
fn the_scripts_kernels_sum_as_printed_and_are_symmetric() {
    assert_eq!(Kernel::Box.sum(), 49);
    assert_eq!(Kernel::Bilinear.sum(), 256);
    // The printed Gauss kernel sums to 999.
    assert_eq!(Kernel::Gauss.sum(), 999);
    assert_eq!(Kernel::Bilinear.weights()[3], [4, 8, 12, 16, 12, 8, 4]);
    for kernel in [Kernel::Gauss, Kernel::Box, Kernel::Bilinear] {
        let w = kernel.weights();
        for n in 0..7 {
            for m in 0..7 {
                assert_eq!(w[n][m], w[m][n]);
                assert_eq!(w[n][m], w[6 - n][m]);
            }
        }
    }
    // The bilinear kernel along u: [1 2 3 4 3 2 1] / 16 is a box of 4 convolved with itself,
    // so its response is the square of the box's, sin(4πf) / (4 sin πf).
    for m in 1..50 {
        let f = f64::from(m) / 100.0;
        let dirichlet =
            (4.0 * std::f64::consts::PI * f).sin() / (4.0 * (std::f64::consts::PI * f).sin());
        assert!((Kernel::Bilinear.response(f) - dirichlet * dirichlet).abs() < 1e-12);
    }
}

#[test]
fn the_filtered_image_is_the_direct_sum_with_edges_clamped() {
    let texture = Texture::Lines(16);
    let texels = texture.texels();
    let (output, steps) = run_json(
        ID,
        &json!({"order": 2, "kernel": "gauss", "texture": {"lines": 16}}),
    );
    // Box, g2, Gauss, low pass, the kernel, 256 pixels, the return.
    assert_eq!(steps, 2 + 2 + 1 + 256 + 1);
    assert_eq!(
        (output["width"].as_u64(), output["height"].as_u64()),
        (Some(16), Some(16))
    );
    let filtered: Vec<[f64; 3]> = serde_json::from_value(output["filtered"].clone()).expect("rgb");
    let weights = Kernel::Gauss.weights();
    for (index, got) in filtered.iter().enumerate() {
        let (i, j) = ((index % 16) as i64, (index / 16) as i64);
        let mut sum = [0.0; 3];
        for n in -3..=3_i64 {
            for m in -3..=3_i64 {
                let x = (i + m).clamp(0, 15) as usize;
                let y = (j + n).clamp(0, 15) as usize;
                let w = f64::from(weights[(n + 3) as usize][(m + 3) as usize]);
                for c in 0..3 {
                    sum[c] += w * f64::from(texels.values[y * 16 + x][c]);
                }
            }
        }
        for c in 0..3 {
            assert!((got[c] - sum[c] / 999.0).abs() < 2e-6, "pixel ({i}, {j})");
        }
    }
    // A flat image stays flat.
    let (flat, _) = run_json(
        ID,
        &json!({"order": 1, "kernel": "box", "texture": {"checker": 1}}),
    );
    let pixels: Vec<[f64; 3]> = serde_json::from_value(flat["filtered"].clone()).expect("rgb");
    assert!(pixels.iter().all(|p| (p[0] - pixels[0][0]).abs() < 1e-6));
}

#[test]
fn bad_inputs_name_their_field() {
    assert_refusals_name_fields(
        ID,
        &[
            (
                json!({"order": 0, "kernel": "box", "texture": {"checker": 4}}),
                "order",
            ),
            (
                json!({"order": 9, "kernel": "box", "texture": {"checker": 4}}),
                "order",
            ),
            (
                json!({"order": 2, "kernel": "box", "texture": {"lines": 200}}),
                "texture",
            ),
            (
                json!({"order": 2, "kernel": "box", "texture": {"image": "nowhere.png"}}),
                "texture.image",
            ),
            (
                json!({"order": 2, "kernel": "lanczos", "texture": {"checker": 4}}),
                "kernel",
            ),
        ],
    );
}
