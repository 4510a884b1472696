//! The input: the pyramid's front plane and a segment given as points or homogeneous points, its
//! fields and its checks.

use serde::{Deserialize, Serialize};
use stepwise_core::edit::{Editor, Field};
use stepwise_core::{Edit, InputError};

use crate::clip::{check_coordinate, volume};

/// The input: the front plane of the perspective pyramid and a segment of eye space, each end with
/// three components (a point, `W = 1`) or four (a homogeneous point).
///
/// As JSON: `{"zmin": z, "from": [x, y, z] or [X, Y, Z, W], "to": [x, y, z] or [X, Y, Z, W]}`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HomogeneousClipInput {
    /// The pyramid's front plane `z = zmin`, `-1 < zmin < 0`.
    pub zmin: f64,
    /// Start of the segment: `[x, y, z]` or `[X, Y, Z, W]`.
    pub from: Vec<f64>,
    /// End of the segment: `[x, y, z]` or `[X, Y, Z, W]`.
    pub to: Vec<f64>,
}

impl Edit for HomogeneousClipInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.real(
            &Field::new("zmin", "zmin (near plane)"),
            &mut self.zmin,
            &volume::ZMIN,
        );
        for (name, label, end) in [("from", "P0", &mut self.from), ("to", "P1", &mut self.to)] {
            e.real_list(
                &Field::new(name, label),
                end,
                (3, 4),
                &volume::COORDINATE_3D,
            );
        }
    }
}

/// A homogeneous point `(X, Y, Z, W)`.
pub type Point4 = [f64; 4];

/// Checks one end: three or four finite components in range, not all zero.
pub(super) fn check_end(field: &str, components: &[f64]) -> Result<(Point4, bool), InputError> {
    if !(3..=4).contains(&components.len()) {
        return Err(InputError::field(
            field,
            format!(
                "has {} components; give a point [x, y, z] or a homogeneous point [X, Y, Z, W]",
                components.len()
            ),
        ));
    }
    for (index, value) in components.iter().enumerate() {
        check_coordinate(&format!("{field}[{index}]"), *value)?;
    }
    match *components {
        [x, y, z] => Ok(([x, y, z, 1.0], true)),
        [x, y, z, w] if [x, y, z, w].iter().any(|c| *c != 0.0) => Ok(([x, y, z, w], false)),
        _ => Err(InputError::field(
            field,
            "(0, 0, 0, 0) is no homogeneous point: at least one component must not be 0",
        )),
    }
}
