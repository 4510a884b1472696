//! Signals (script 11.1): what antialiasing is built from. Convolution (11.1.1) slides one
//! signal, mirrored, over another and sums the products; the Fourier transform (11.1.2) and the
//! filters of 11.3.1 come after it.

pub mod convolution;
