//! Antialiasing by supersampling (script 11.3.3, 11.3.4): more than one ray per pixel, spent where
//! the picture needs them.

pub mod adaptive;
pub mod filter;
pub mod stochastic;
pub mod supersample;

use crate::ray::world::{World, clamped};

/// The colour of the ray cast through image point `at` of a `size` image (pixel (x, y) spans
/// x ± 1/2, y ± 1/2; y upwards): the local model with shadows at the nearest hit, as `ray.cast`
/// shades its pixels, or the background.
pub fn color_at(world: &World, size: [u32; 2], at: [f64; 2]) -> [f64; 3] {
    let direction = world.primary_at(size[0], size[1], at[0], at[1]);
    match world.nearest(world.camera.eye, direction) {
        Some((index, hit)) => clamped(world.local(index, &hit, direction, true).intensity),
        None => world.background,
    }
}
