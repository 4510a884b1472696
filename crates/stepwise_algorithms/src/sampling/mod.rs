//! Sample patterns for stochastic supersampling (script 11.3.5) and how to judge them: a pattern's
//! periodogram shows whether it aliases (spikes away from the centre) or trades aliasing for noise
//! (a dark disc around the centre, a flat field beyond it).

pub mod aliasing;
pub mod jitter;
pub mod periodogram;
pub mod poisson_disk;
pub mod spectrum;

use stepwise_core::{DVec2, Role, Scene, Shape};

/// The domain `[0, width] x [0, height]` outlined, as every pattern's picture shows it.
pub(crate) fn outline(scene: &mut Scene, width: f64, height: f64) {
    scene.push(Shape::Polyline {
        points: vec![
            DVec2::ZERO,
            DVec2::new(width, 0.0),
            DVec2::new(width, height),
            DVec2::new(0.0, height),
            DVec2::ZERO,
        ],
        role: Role::Label,
        dashed: false,
    });
}
