//! Colours for roles: the light, dark and presenter themes.

use super::{Rgba, Role};

/// Colours for each [`Role`], plus the background; shared by every backend so that an export looks
/// like the screen.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Palette {
    /// Canvas background.
    pub background: Rgba,
    /// Grid lines.
    pub grid: Rgba,
    /// Ideal geometry.
    pub ideal: Rgba,
    /// Pixels written.
    pub set: Rgba,
    /// Candidate pixels.
    pub candidate: Rgba,
    /// The current pixel.
    pub current: Rgba,
    /// The chosen candidate.
    pub chosen: Rgba,
    /// Midpoints.
    pub midpoint: Rgba,
    /// Positive decision values.
    pub positive: Rgba,
    /// Negative or zero decision values.
    pub negative: Rgba,
    /// Construction lines.
    pub guide: Rgba,
    /// Text.
    pub label: Rgba,
    /// Colours of [`Role::Series`], distinct for the common colour-vision deficiencies.
    pub series: [Rgba; 8],
}

impl Palette {
    /// Dark text on white, for print and light rooms. Colours are chosen to stay apart for the common
    /// colour-vision deficiencies (blue/orange rather than red/green for the decision's sign).
    pub const LIGHT: Self = Self {
        background: [255, 255, 255, 255],
        grid: [200, 204, 212, 255],
        ideal: [20, 20, 20, 255],
        set: [52, 101, 164, 255],
        candidate: [252, 204, 120, 255],
        current: [30, 60, 110, 255],
        chosen: [230, 140, 20, 255],
        midpoint: [200, 40, 120, 255],
        positive: [0, 114, 178, 255],
        negative: [213, 94, 0, 255],
        guide: [120, 120, 130, 255],
        label: [25, 25, 30, 255],
        // Okabe-Ito's colour-blind-safe set (with a grey), darkened a little for white paper.
        series: [
            [0, 114, 178, 255],
            [213, 94, 0, 255],
            [0, 158, 115, 255],
            [204, 121, 167, 255],
            [86, 180, 233, 255],
            [230, 159, 0, 255],
            [120, 120, 120, 255],
            [180, 160, 0, 255],
        ],
    };

    /// Light text on near-black, for dark rooms.
    pub const DARK: Self = Self {
        background: [24, 26, 30, 255],
        grid: [70, 74, 82, 255],
        ideal: [240, 240, 240, 255],
        set: [90, 150, 230, 255],
        candidate: [140, 100, 30, 255],
        current: [180, 210, 255, 255],
        chosen: [255, 170, 40, 255],
        midpoint: [255, 90, 170, 255],
        positive: [86, 180, 233, 255],
        negative: [240, 128, 40, 255],
        guide: [150, 150, 160, 255],
        label: [235, 235, 240, 255],
        // Okabe-Ito's colour-blind-safe set (with a grey), as is on dark backgrounds.
        series: [
            [86, 180, 233, 255],
            [230, 159, 0, 255],
            [0, 158, 115, 255],
            [204, 121, 167, 255],
            [0, 114, 178, 255],
            [213, 94, 0, 255],
            [170, 170, 170, 255],
            [240, 228, 66, 255],
        ],
    };

    /// High contrast on white, for projectors: black lines, saturated fills, darker grid.
    pub const LIGHT_HIGH_CONTRAST: Self = Self {
        background: [255, 255, 255, 255],
        grid: [150, 155, 165, 255],
        ideal: [0, 0, 0, 255],
        set: [20, 70, 160, 255],
        candidate: [255, 190, 70, 255],
        current: [0, 25, 80, 255],
        chosen: [215, 100, 0, 255],
        midpoint: [190, 0, 100, 255],
        positive: [0, 90, 170, 255],
        negative: [200, 70, 0, 255],
        guide: [70, 70, 80, 255],
        label: [0, 0, 0, 255],
        // Okabe-Ito's colour-blind-safe set (with a grey), darkened a little for white paper.
        series: [
            [0, 114, 178, 255],
            [213, 94, 0, 255],
            [0, 158, 115, 255],
            [204, 121, 167, 255],
            [86, 180, 233, 255],
            [230, 159, 0, 255],
            [120, 120, 120, 255],
            [180, 160, 0, 255],
        ],
    };

    /// High contrast on black, for dark rooms with a projector.
    pub const DARK_HIGH_CONTRAST: Self = Self {
        background: [0, 0, 0, 255],
        grid: [110, 115, 125, 255],
        ideal: [255, 255, 255, 255],
        set: [80, 160, 255, 255],
        candidate: [170, 120, 20, 255],
        current: [210, 230, 255, 255],
        chosen: [255, 185, 0, 255],
        midpoint: [255, 80, 200, 255],
        positive: [110, 200, 255, 255],
        negative: [255, 140, 40, 255],
        guide: [200, 200, 210, 255],
        label: [255, 255, 255, 255],
        // Okabe-Ito's colour-blind-safe set (with a grey), as is on dark backgrounds.
        series: [
            [86, 180, 233, 255],
            [230, 159, 0, 255],
            [0, 158, 115, 255],
            [204, 121, 167, 255],
            [0, 114, 178, 255],
            [213, 94, 0, 255],
            [170, 170, 170, 255],
            [240, 228, 66, 255],
        ],
    };

    /// The colour of a role.
    pub const fn color(&self, role: Role) -> Rgba {
        match role {
            Role::Grid => self.grid,
            Role::Ideal => self.ideal,
            Role::Set => self.set,
            Role::Candidate => self.candidate,
            Role::Current => self.current,
            Role::Chosen => self.chosen,
            Role::Midpoint => self.midpoint,
            Role::Positive => self.positive,
            Role::Negative => self.negative,
            Role::Guide => self.guide,
            Role::Label => self.label,
            Role::Series(n) => self.series[n as usize % 8],
            Role::Rgb([r, g, b]) => [r, g, b, 255],
        }
    }

    /// The colour `value` of the way from the background to `role`'s colour (clamped to `[0, 1]`).
    pub fn shade(&self, role: Role, value: f32) -> Rgba {
        let value = value.clamp(0.0, 1.0);
        let (from, to) = (self.background, self.color(role));
        let mix =
            |a: u8, b: u8| (f32::from(a) + (f32::from(b) - f32::from(a)) * value).round() as u8;
        [
            mix(from[0], to[0]),
            mix(from[1], to[1]),
            mix(from[2], to[2]),
            255,
        ]
    }
}
