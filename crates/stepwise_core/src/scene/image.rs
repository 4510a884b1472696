//! Rasters drawn as one picture: frame and depth buffers, colour charts.

use glam::DVec2;
use serde::Serialize;

use super::{Palette, Rgba, Role, WorldRect};

/// The pixels of an [`Image`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum Pixels {
    /// True colours (the content is the colour); alpha 0 leaves a pixel empty.
    Colors(Vec<Rgba>),
    /// A themed colour per pixel (polygon ids in a frame buffer); `None` is empty.
    Roles(Vec<Option<Role>>),
    /// Shades of one role, 0 (faint) to 1 (strong); NaN is empty (a depth buffer).
    Shades {
        /// The role shaded.
        role: Role,
        /// One value per pixel.
        values: Vec<f32>,
    },
}

/// A raster of `width` x `height` unit pixels, row 0 at the bottom, pixel (i, j) centred on
/// `origin + (i, j)`; drawn with nearest-neighbour filtering so pixels stay crisp at any zoom.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Image {
    /// World position of pixel (0, 0)'s centre.
    pub origin: DVec2,
    /// Pixels across.
    pub width: usize,
    /// Pixels up.
    pub height: usize,
    /// The pixels, row by row from the bottom.
    pub pixels: Pixels,
    /// A digest of the pixels: the app uploads a new texture only when it changes.
    pub revision: u64,
}

impl Image {
    /// An image, its revision computed from its pixels. Missing pixels are empty; extra ones are
    /// dropped.
    pub fn new(origin: DVec2, width: usize, height: usize, mut pixels: Pixels) -> Self {
        let count = width * height;
        match &mut pixels {
            Pixels::Colors(colors) => colors.resize(count, [0; 4]),
            Pixels::Roles(roles) => roles.resize(count, None),
            Pixels::Shades { values, .. } => values.resize(count, f32::NAN),
        }
        let mut digest = Digest::new();
        digest.add(width as u64);
        digest.add(height as u64);
        match &pixels {
            Pixels::Colors(colors) => {
                for c in colors {
                    digest.add(u64::from(u32::from_le_bytes(*c)));
                }
            }
            Pixels::Roles(roles) => {
                for role in roles {
                    digest.add(role.map_or(u64::MAX, |r| u64::from(r.index())));
                }
            }
            Pixels::Shades { role, values } => {
                digest.add(u64::from(role.index()));
                for v in values {
                    digest.add(u64::from(v.to_bits()));
                }
            }
        }
        Self {
            origin,
            width,
            height,
            pixels,
            revision: digest.finish(),
        }
    }

    /// The image of true-colour unit cells at integer centres (a chart's colours): as large as the
    /// cells' bounding box, the cells not given left empty. `None` without cells.
    pub fn from_cells(cells: &[[i64; 2]], colors: &[Rgba]) -> Option<Self> {
        let (mut lo, mut hi) = ([i64::MAX; 2], [i64::MIN; 2]);
        for cell in cells {
            for axis in 0..2 {
                lo[axis] = lo[axis].min(cell[axis]);
                hi[axis] = hi[axis].max(cell[axis]);
            }
        }
        if cells.is_empty() {
            return None;
        }
        let width = usize::try_from(hi[0] - lo[0] + 1).ok()?;
        let height = usize::try_from(hi[1] - lo[1] + 1).ok()?;
        let mut pixels = vec![[0; 4]; width.checked_mul(height)?];
        for (cell, color) in cells.iter().zip(colors) {
            let (x, y) = ((cell[0] - lo[0]) as usize, (cell[1] - lo[1]) as usize);
            pixels[y * width + x] = *color;
        }
        let origin = DVec2::new(lo[0] as f64, lo[1] as f64);
        Some(Self::new(origin, width, height, Pixels::Colors(pixels)))
    }

    /// The colour of pixel `index` (row-major from the bottom) with `palette`; `None` if empty.
    pub fn color(&self, palette: &Palette, index: usize) -> Option<Rgba> {
        match &self.pixels {
            Pixels::Colors(colors) => colors.get(index).copied().filter(|c| c[3] > 0),
            Pixels::Roles(roles) => roles
                .get(index)
                .copied()
                .flatten()
                .map(|role| palette.color(role)),
            Pixels::Shades { role, values } => values
                .get(index)
                .filter(|v| !v.is_nan())
                .map(|v| palette.shade(*role, *v)),
        }
    }

    /// Every pixel's colour, rows from the top (the order pictures are stored in); empty pixels
    /// transparent.
    pub fn rows_from_top(&self, palette: &Palette) -> Vec<Rgba> {
        let mut out = Vec::with_capacity(self.width * self.height);
        for row in (0..self.height).rev() {
            for column in 0..self.width {
                out.push(
                    self.color(palette, row * self.width + column)
                        .unwrap_or([0; 4]),
                );
            }
        }
        out
    }

    /// The world rectangle the image covers.
    pub fn bounds(&self) -> WorldRect {
        let half = DVec2::splat(0.5);
        WorldRect::from_corners(
            self.origin - half,
            self.origin + DVec2::new(self.width as f64, self.height as f64) - half,
        )
    }

    /// The pixel under a world point, if any.
    pub fn pixel_at(&self, world: DVec2) -> Option<[usize; 2]> {
        let local = (world - self.origin + DVec2::splat(0.5)).floor();
        (local.x >= 0.0
            && local.y >= 0.0
            && (local.x as usize) < self.width
            && (local.y as usize) < self.height)
            .then_some([local.x as usize, local.y as usize])
    }
}

/// FNV-1a over 64-bit words: a cheap digest for image revisions (not for security).
struct Digest(u64);

impl Digest {
    fn new() -> Self {
        Self(0xcbf2_9ce4_8422_2325)
    }

    fn add(&mut self, word: u64) {
        for byte in word.to_le_bytes() {
            self.0 ^= u64::from(byte);
            self.0 = self.0.wrapping_mul(0x0100_0000_01b3);
        }
    }

    fn finish(&self) -> u64 {
        self.0
    }
}
