//! Signals (script 11.1): what antialiasing is built from. Convolution (11.1.1) slides one
//! signal, mirrored, over another and sums the products; the discrete Fourier transform (11.1.2)
//! takes a signal apart into waves, and turns convolution into multiplication (11.15). Both are
//! drawn as stems in bands over a shared axis ([`stems`]).

pub mod convolution;
pub mod fourier;
pub mod stems;

/// The normalized sinc, `sin(πt) / (πt)` (1 at 0): the box's spectrum (11.26), shared by every
/// filter and pattern of chapter 11.
pub fn sinc(t: f64) -> f64 {
    if t.abs() < 1e-12 {
        1.0
    } else {
        (std::f64::consts::PI * t).sin() / (std::f64::consts::PI * t)
    }
}
