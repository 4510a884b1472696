//! Comparing pictures with a tolerance, for golden-image tests.

use image::RgbaImage;

/// How two pictures differ.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Mismatch {
    /// The sizes differ.
    Size {
        /// Expected width and height.
        expected: (u32, u32),
        /// Actual width and height.
        actual: (u32, u32),
    },
    /// Some pixels differ by more than the tolerance in at least one channel.
    Pixels {
        /// How many pixels.
        count: usize,
        /// The first of them.
        first: (u32, u32),
        /// The largest channel difference seen.
        largest: u8,
    },
}

impl std::fmt::Display for Mismatch {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Size { expected, actual } => write!(f, "size {actual:?} instead of {expected:?}"),
            Self::Pixels {
                count,
                first,
                largest,
            } => write!(
                f,
                "{count} pixels differ (first at {first:?}, largest channel difference {largest})"
            ),
        }
    }
}

/// Compares two pictures pixel by pixel. A channel may differ by up to `tolerance` (anti-aliasing
/// noise between platforms); any larger difference, which is what a changed colour makes, is a
/// mismatch.
pub fn compare_images(
    expected: &RgbaImage,
    actual: &RgbaImage,
    tolerance: u8,
) -> Result<(), Mismatch> {
    if expected.dimensions() != actual.dimensions() {
        return Err(Mismatch::Size {
            expected: expected.dimensions(),
            actual: actual.dimensions(),
        });
    }
    let mut count = 0;
    let mut first = None;
    let mut largest = 0;
    for ((x, y, a), b) in expected.enumerate_pixels().zip(actual.pixels()) {
        let difference =
            a.0.iter()
                .zip(b.0.iter())
                .map(|(p, q)| p.abs_diff(*q))
                .max()
                .unwrap_or(0);
        if difference > tolerance {
            count += 1;
            first.get_or_insert((x, y));
            largest = largest.max(difference);
        }
    }
    match first {
        None => Ok(()),
        Some(first) => Err(Mismatch::Pixels {
            count,
            first,
            largest,
        }),
    }
}
