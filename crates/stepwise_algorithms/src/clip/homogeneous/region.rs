//! The matrix `M`, homogeneous points, and the regions A and B with their inside conditions.

use stepwise_core::DVec3;

use super::Point4;
use crate::clip::num;
use crate::clip::volume::{PlaneName, tidy};

/// The matrix `M` of (5.12) for the front plane `zmin` (`zmin != -1`).
pub fn perspective_to_parallel(zmin: f64) -> [[f64; 4]; 4] {
    let scale = 1.0 / (1.0 + zmin);
    [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, scale, -zmin * scale],
        [0.0, 0.0, -1.0, 0.0],
    ]
}

pub(super) fn apply(m: &[[f64; 4]; 4], p: Point4) -> Point4 {
    m.map(|row| row[0] * p[0] + row[1] * p[1] + row[2] * p[2] + row[3] * p[3])
}

pub(super) fn point4_text(p: Point4) -> String {
    format!(
        "({}, {}, {}, {})",
        num(p[0]),
        num(p[1]),
        num(p[2]),
        num(p[3])
    )
}

/// The 3D point of a homogeneous one, unless `W = 0` (a point at infinity) or the division overflows.
pub(super) fn divided(p: Point4) -> Option<DVec3> {
    if p[3] == 0.0 {
        return None;
    }
    let q = tidy(DVec3::new(p[0] / p[3], p[1] / p[3], p[2] / p[3]));
    q.is_finite().then_some(q)
}

/// The two regions of (5.15) and (5.16).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Region {
    /// `W > 0`: `-W <= X <= W`, `-W <= Y <= W`, `-W <= Z <= 0`.
    A,
    /// `W < 0`: `-W >= X >= W`, `-W >= Y >= W`, `-W >= Z >= 0`.
    B,
}

impl Region {
    pub(super) const fn index(self) -> usize {
        match self {
            Self::A => 0,
            Self::B => 1,
        }
    }

    pub(super) const fn title(self) -> &'static str {
        match self {
            Self::A => "region A (W > 0)",
            Self::B => "region B (W < 0)",
        }
    }

    /// +1 for region A (conditions `f >= 0`), -1 for region B (`-f >= 0`).
    pub(super) const fn sign(self) -> f64 {
        match self {
            Self::A => 1.0,
            Self::B => -1.0,
        }
    }
}

/// The inside function `f` of region A for a plane (`f >= 0` inside); region B uses `-f`.
#[allow(clippy::many_single_char_names, reason = "the script's X, Y, Z, W")]
fn condition(name: PlaneName, p: Point4) -> f64 {
    let [x, y, z, w] = p;
    0.0 + match name {
        PlaneName::Right => w - x,
        PlaneName::Left => w + x,
        PlaneName::Bottom => w + y,
        PlaneName::Top => w - y,
        PlaneName::Front => -z,
        PlaneName::Back => w + z,
    }
}

/// The inside function of `region` for a plane at `p`: `f` for region A, `-f` for region B.
pub(super) fn inside(region: Region, name: PlaneName, p: Point4) -> f64 {
    region.sign() * condition(name, p) + 0.0
}

pub(super) fn condition_text(region: Region, name: PlaneName) -> &'static str {
    match (region, name) {
        (Region::A, PlaneName::Right) => "W - X",
        (Region::A, PlaneName::Left) => "W + X",
        (Region::A, PlaneName::Bottom) => "W + Y",
        (Region::A, PlaneName::Top) => "W - Y",
        (Region::A, PlaneName::Front) => "-Z",
        (Region::A, PlaneName::Back) => "W + Z",
        (Region::B, PlaneName::Right) => "X - W",
        (Region::B, PlaneName::Left) => "-W - X",
        (Region::B, PlaneName::Bottom) => "-W - Y",
        (Region::B, PlaneName::Top) => "Y - W",
        (Region::B, PlaneName::Front) => "Z",
        (Region::B, PlaneName::Back) => "-W - Z",
    }
}

pub(super) fn plane_equation(name: PlaneName) -> &'static str {
    match name {
        PlaneName::Right => "X = W",
        PlaneName::Left => "X = -W",
        PlaneName::Bottom => "Y = -W",
        PlaneName::Top => "Y = W",
        PlaneName::Front => "Z = 0",
        PlaneName::Back => "Z = -W",
    }
}
