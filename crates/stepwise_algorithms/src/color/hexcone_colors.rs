//! The HSV hexcone's colours (script 2.5.3), computed pixel by pixel on a slice of constant value
//! V (the top face for V = 1): each cell of the hexagon gets its hue from the rim edge the ray from
//! the axis points to (the sector k and how far along the edge, f, so h = 60 (k + f)), its
//! saturation from how far out it lies (0 on the axis, 1 on the rim), and its colour from the
//! script's HSV-to-RGB conversion ([`hsv_to_rgb`]).
//!
//! HSV's r, g, b are what the display is driven with, so unlike the CIE chart's colours they need
//! no transfer function. The face for V = 1 is the RGB cube seen along its grey diagonal from
//! white: a point a fraction s of the way from the centre to the rim point of hue h is the mix of
//! white and that rim colour.
//!
//! Cell (i, j) is the unit cell centred on (i, j); the hexagon's corners lie `resolution` cells
//! from the centre, red at the right and the hues counter-clockwise.
//!
//! ```
//! use stepwise_algorithms::color::hexcone_colors::hexcone_hs;
//!
//! assert_eq!(hexcone_hs([1.0, 0.0]), Some([0.0, 1.0])); // the red corner
//! assert_eq!(hexcone_hs([0.0, 0.0]), Some([-1.0, 0.0])); // the axis: no hue
//! assert_eq!(hexcone_hs([1.0, 1.0]), None); // outside the hexagon
//! ```

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::Edit;
use stepwise_core::edit::{Editor, Field, Number};
use stepwise_core::{
    AlgorithmSpec, Anchor, DVec2, InputError, Listing, Meta, Milestone, Role, Scene, StepEvent,
    StepInfo, Stepper, VarValue, WorldRect,
};

use super::hsv_to_rgb::hsv_to_rgb;
use super::{check_finite, num, to_byte, triple};

/// The registry entry.
pub struct HexconeColors;

/// The largest resolution (cells from the centre to a corner).
pub const MAX_RESOLUTION: i64 = 60;

/// √3 / 2: the hexagon's inner radius when its corners lie at distance 1.
const HALF_SQRT_3: f64 = 0.866_025_403_784_438_6;

/// Input: how fine the cells are and which slice of the hexcone.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HexconeColorsInput {
    /// Cells from the centre to a corner of the hexagon, 2 to 60 (12 when left out).
    #[serde(default = "default_resolution")]
    pub resolution: i64,
    /// The value V of the slice, in (0, 1] (1, the top face, when left out).
    #[serde(default = "default_value")]
    pub value: f64,
}

impl Edit for HexconeColorsInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        let cells = Field::new("resolution", "cells across")
            .key("n")
            .or_example();
        e.integer(
            &cells,
            &mut self.resolution,
            &Number::range(2.0, 60.0).snap(1.0).slider(),
        );
        let value = Field::new("value", "value V").key("v").or_example();
        e.real(&value, &mut self.value, &Number::range(0.01, 1.0).slider());
    }
}

const fn default_resolution() -> i64 {
    12
}

const fn default_value() -> f64 {
    1.0
}

impl Default for HexconeColorsInput {
    fn default() -> Self {
        Self {
            resolution: default_resolution(),
            value: default_value(),
        }
    }
}

/// Every preset with its name.
pub fn input_presets() -> [(&'static str, HexconeColorsInput); 3] {
    [
        ("top face", HexconeColorsInput::default()),
        (
            "half value",
            HexconeColorsInput {
                resolution: 12,
                value: 0.5,
            },
        ),
        (
            "fine",
            HexconeColorsInput {
                resolution: 30,
                value: 1.0,
            },
        ),
    ]
}

/// The rim corner of sector `k` (0 red, 1 yellow, ... 5 magenta) on the unit hexagon.
fn corner(k: usize) -> DVec2 {
    let angle = (k % 6) as f64 * std::f64::consts::FRAC_PI_3;
    DVec2::new(angle.cos(), angle.sin())
}

/// Whether `p` lies in the unit hexagon (corners at distance 1, one at (1, 0)).
fn inside_hexagon(p: [f64; 2]) -> bool {
    let [u, v] = p;
    v.abs() <= HALF_SQRT_3 + 1e-12
        && u.abs() * 2.0 * HALF_SQRT_3 + v.abs() <= 2.0 * HALF_SQRT_3 + 1e-12
}

/// The sector k of the direction of `p`, the fraction f along that rim edge where the ray from the
/// centre through `p` meets it, and the rim point.
fn rim(p: [f64; 2]) -> (usize, f64, DVec2) {
    let p = DVec2::from_array(p);
    let degrees = p.y.atan2(p.x).to_degrees().rem_euclid(360.0);
    let k = ((degrees / 60.0).floor() as usize).min(5);
    let (a, b) = (corner(k), corner(k + 1));
    let edge = b - a;
    // p x (a + f edge) = 0.
    let f = (-p.perp_dot(a) / p.perp_dot(edge)).clamp(0.0, 1.0);
    (k, f, a + edge * f)
}

/// Hue (degrees, -1 on the axis) and saturation of the point `p` of the unit hexagon, or `None`
/// outside it.
pub fn hexcone_hs(p: [f64; 2]) -> Option<[f64; 2]> {
    if !inside_hexagon(p) {
        return None;
    }
    let length = p[0].hypot(p[1]);
    if length == 0.0 {
        return Some([-1.0, 0.0]);
    }
    let (k, f, at) = rim(p);
    let h = 60.0 * (k as f64 + f);
    Some([
        if h >= 360.0 { 0.0 } else { h },
        (length / at.length()).min(1.0),
    ])
}

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// The row loop.
        Row => "for each row j:                               -- v = j / R",
        /// The column loop: the point of the slice.
        Cell => "  for each column i:  (u, v) = (i, j) / R     -- a point of the slice",
        /// Skip points outside the hexagon.
        Inside => "    if (u, v) is outside the hexagon:  skip   -- background",
        /// The hue from the direction.
        Hue => "    k = sector of the direction (u, v);  f = where the ray meets rim edge k;  h = 60 (k + f)",
        /// The saturation from the distance.
        Saturation => "    s = |(u, v)| / |rim point|                -- 0 on the axis, 1 on the rim",
        /// Convert to RGB.
        Convert => "    (r, g, b) = hsv_to_rgb(h, s, V)           -- the script's conversion",
        /// Write the pixel.
        Write => "    write the pixel (r, g, b) in 8 bits       -- display values already",
        /// The slice is done.
        Done => "done",
    }
}

/// A written pixel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HexconePixel {
    /// The cell (i, j).
    pub cell: [i64; 2],
    /// Hue (degrees, -1 on the axis), saturation and value.
    pub hsv: [f64; 3],
    /// The 8-bit colour.
    pub rgb: [u8; 3],
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Next {
    Row,
    Cell,
    Inside,
    Hue,
    Saturation,
    Convert,
    Write,
    Done,
    Finished,
}

/// The work on the current cell.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Work {
    cell: [i64; 2],
    /// Steps done on it: 1 (u, v), 2 inside, 3 hue, 4 saturation, 5 rgb, 6 written.
    stage: u8,
    inside: bool,
    k: usize,
    f: f64,
    rim: DVec2,
    hs: [f64; 2],
    rgb: [f64; 3],
}

/// The state of a run.
#[derive(Debug, Clone)]
pub struct HexconeColorsStepper {
    r: i64,
    rows: i64,
    value: f64,
    i: i64,
    j: i64,
    next: Next,
    work: Option<Work>,
    row_started: bool,
    done: bool,
    written: usize,
}

impl HexconeColorsStepper {
    /// A stepper at step 0 for a validated input.
    pub fn new(input: &HexconeColorsInput) -> Result<Self, InputError> {
        if !(2..=MAX_RESOLUTION).contains(&input.resolution) {
            return Err(InputError::field(
                "resolution",
                format!(
                    "{} is outside 2..={MAX_RESOLUTION} (cells from the centre to a corner)",
                    input.resolution
                ),
            ));
        }
        check_finite("value", input.value)?;
        if !(input.value > 0.0 && input.value <= 1.0) {
            return Err(InputError::field(
                "value",
                format!(
                    "{} is outside (0, 1]; V = 0 is the black apex, a single point",
                    num(input.value)
                ),
            ));
        }
        let r = input.resolution;
        let rows = (r as f64 * HALF_SQRT_3).floor() as i64;
        Ok(Self {
            r,
            rows,
            value: input.value,
            i: -r,
            j: -rows,
            next: Next::Row,
            work: None,
            row_started: false,
            done: false,
            written: 0,
        })
    }

    fn uv(&self, cell: [i64; 2]) -> [f64; 2] {
        [
            cell[0] as f64 / self.r as f64,
            cell[1] as f64 / self.r as f64,
        ]
    }

    fn advance(&mut self) {
        self.i += 1;
        if self.i > self.r {
            self.i = -self.r;
            self.j += 1;
            self.next = Next::Row;
        } else {
            self.next = Next::Cell;
        }
    }

    fn stage(&mut self, stage: u8, next: Next, line: Line) -> (Line, Milestone) {
        if let Some(work) = &mut self.work {
            work.stage = stage;
        }
        self.next = next;
        (line, Milestone::Line)
    }

    fn narration(&self) -> String {
        if self.done {
            return format!(
                "All {} pixels of the hexagon at V = {} are written.",
                self.written,
                num(self.value)
            );
        }
        let Some(w) = self.work else {
            return if self.row_started {
                format!(
                    "Row j = {}: v = {}.",
                    self.j,
                    num(self.j as f64 / self.r as f64)
                )
            } else {
                format!(
                    "Colour the hexcone's slice V = {} cell by cell, {} cells from the centre to \
                     a corner.",
                    num(self.value),
                    self.r
                )
            };
        };
        let [u, v] = self.uv(w.cell);
        let [h, s] = w.hs;
        match w.stage {
            1 => format!(
                "Pixel ({}, {}) is the point (u, v) = ({}, {}).",
                w.cell[0],
                w.cell[1],
                num(u),
                num(v)
            ),
            2 if w.inside => "Inside the hexagon.".to_owned(),
            2 => "Outside the hexagon: the pixel stays background.".to_owned(),
            3 if h < 0.0 => "On the axis: no direction, so no hue (h = -1).".to_owned(),
            3 => format!(
                "The ray points into sector k = {} and meets its rim edge at f = {}: h = 60 ({} + \
                 {}) = {}°.",
                w.k,
                num(w.f),
                w.k,
                num(w.f),
                num(h)
            ),
            4 => format!(
                "s = |(u, v)| / |rim point| = {} / {} = {}.",
                num(u.hypot(v)),
                num(w.rim.length()),
                num(s)
            ),
            5 => format!(
                "hsv_to_rgb({}, {}, {}) = {}.",
                num(h),
                num(s),
                num(self.value),
                triple(w.rgb)
            ),
            _ => {
                let bytes = w.rgb.map(to_byte);
                format!(
                    "Write pixel ({}, {}) as ({}, {}, {}).",
                    w.cell[0], w.cell[1], bytes[0], bytes[1], bytes[2]
                )
            }
        }
    }
}

impl Stepper for HexconeColorsStepper {
    type Item = HexconePixel;

    fn step(&mut self, out: &mut Vec<HexconePixel>) -> Option<StepEvent> {
        let (line, milestone) = match self.next {
            Next::Row => {
                if self.j > self.rows {
                    self.next = Next::Done;
                    return self.step(out);
                }
                self.work = None;
                self.row_started = true;
                self.next = Next::Cell;
                (Line::Row, Milestone::Phase)
            }
            Next::Cell => {
                self.work = Some(Work {
                    cell: [self.i, self.j],
                    stage: 1,
                    inside: false,
                    k: 0,
                    f: 0.0,
                    rim: DVec2::ZERO,
                    hs: [0.0; 2],
                    rgb: [0.0; 3],
                });
                self.next = Next::Inside;
                (Line::Cell, Milestone::Line)
            }
            Next::Inside => {
                let uv = self.uv([self.i, self.j]);
                let hs = hexcone_hs(uv);
                if let Some(work) = &mut self.work {
                    work.stage = 2;
                    work.inside = hs.is_some();
                    if let Some(hs) = hs {
                        work.hs = hs;
                        if hs[0] >= 0.0 {
                            let (k, f, rim) = rim(uv);
                            (work.k, work.f, work.rim) = (k, f, rim);
                        }
                        work.rgb = hsv_to_rgb([hs[0], hs[1], self.value]);
                    }
                }
                if hs.is_some() {
                    self.next = Next::Hue;
                } else {
                    self.advance();
                }
                (Line::Inside, Milestone::Line)
            }
            Next::Hue => self.stage(3, Next::Saturation, Line::Hue),
            Next::Saturation => self.stage(4, Next::Convert, Line::Saturation),
            Next::Convert => self.stage(5, Next::Write, Line::Convert),
            Next::Write => {
                if let Some(work) = &mut self.work {
                    work.stage = 6;
                    out.push(HexconePixel {
                        cell: work.cell,
                        hsv: [work.hs[0], work.hs[1], self.value],
                        rgb: work.rgb.map(to_byte),
                    });
                    self.written += 1;
                }
                self.advance();
                (Line::Write, Milestone::Write)
            }
            Next::Done => {
                self.work = None;
                self.done = true;
                self.next = Next::Finished;
                (Line::Done, Milestone::Phase)
            }
            Next::Finished => return None,
        };
        Some(StepEvent::new(line, milestone))
    }

    fn info(&self) -> StepInfo {
        let unknown = || VarValue::Text("?".to_owned());
        let work = self.work;
        let stage = work.map_or(0, |w| w.stage);
        let at = |min: u8, value: &dyn Fn(&Work) -> VarValue| {
            work.filter(|w| w.stage >= min && (min <= 2 || w.inside))
                .map_or_else(unknown, |w| value(&w))
        };
        let uv = work.map(|w| self.uv(w.cell));
        let chromatic = work.is_some_and(|w| w.hs[0] >= 0.0);
        StepInfo::new(self.narration())
            .var(
                "j",
                if self.row_started && !self.done {
                    VarValue::Int(self.j.min(self.rows))
                } else {
                    unknown()
                },
            )
            .var("i", at(1, &|w| VarValue::Int(w.cell[0])))
            .var("u", at(1, &|_| VarValue::Real(uv.map_or(0.0, |p| p[0]))))
            .var("v", at(1, &|_| VarValue::Real(uv.map_or(0.0, |p| p[1]))))
            .var("inside", at(2, &|w| VarValue::Bool(w.inside)))
            .var(
                "k",
                if chromatic && stage >= 3 {
                    at(3, &|w| VarValue::Int(w.k as i64))
                } else {
                    unknown()
                },
            )
            .var(
                "f",
                if chromatic && stage >= 3 {
                    at(3, &|w| VarValue::Real(w.f))
                } else {
                    unknown()
                },
            )
            .var("h", at(3, &|w| VarValue::Real(w.hs[0])))
            .var("s", at(4, &|w| VarValue::Real(w.hs[1])))
            .var("V", self.value)
            .var("rgb", at(5, &|w| VarValue::Text(triple(w.rgb))))
            .var("pixels", self.written as i64)
    }

    fn scene(&self, items: &[HexconePixel]) -> Scene {
        let r = self.r as f64;
        let margin = 0.3 * r + 2.0;
        let mut scene = Scene::new(WorldRect::from_corners(
            DVec2::splat(-r - margin),
            DVec2::splat(r + margin),
        ));
        super::push_colour_cells(&mut scene, items.iter().map(|p| (p.cell, p.rgb)));
        let names = [
            "R 0°",
            "yellow 60°",
            "G 120°",
            "cyan 180°",
            "B 240°",
            "magenta 300°",
        ];
        for (k, name) in names.iter().enumerate() {
            let a = corner(k) * r;
            scene.segment(a, corner(k + 1) * r, Role::Ideal);
            let direction = corner(k);
            let anchor = if direction.x > 0.3 {
                Anchor::Left
            } else if direction.x < -0.3 {
                Anchor::Right
            } else {
                Anchor::Center
            };
            scene.text(a + direction * (0.06 * r + 1.0), *name, anchor, Role::Label);
        }
        scene.point(
            DVec2::ZERO,
            format!("V = {}", num(self.value)),
            Role::Midpoint,
        );
        if let Some(w) = self.work {
            let at = DVec2::new(w.cell[0] as f64, w.cell[1] as f64);
            let corners = [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)]
                .map(|(dx, dy)| at + DVec2::new(dx, dy));
            for k in 0..4 {
                scene.segment(corners[k], corners[(k + 1) % 4], Role::Current);
            }
            if w.inside && w.stage >= 3 && w.hs[0] >= 0.0 {
                let rim = w.rim * r;
                scene.dashed(DVec2::ZERO, rim, Role::Guide);
                scene.point(rim, format!("h = {}°", num(w.hs[0])), Role::Chosen);
            }
            let label = if w.inside && w.stage >= 4 {
                format!("s = {}", num(w.hs[1]))
            } else {
                String::new()
            };
            scene.point(at, label, Role::Current);
        }
        scene
    }

    fn items_hint(&self) -> usize {
        // The hexagon covers three quarters of its bounding box.
        ((2 * self.r + 1) * (2 * self.rows + 1) * 3 / 4) as usize
    }
}

impl AlgorithmSpec for HexconeColors {
    type Input = HexconeColorsInput;
    type Stepper = HexconeColorsStepper;

    const META: Meta = Meta {
        id: "color.hexcone_colors",
        title: "The hexcone's colours",
        section: "2.5.3",
        chapter: crate::chapters::COLOUR,
    };

    fn presets() -> Vec<(&'static str, HexconeColorsInput)> {
        input_presets().into()
    }

    fn example_input() -> HexconeColorsInput {
        HexconeColorsInput::default()
    }

    fn listing(_input: &HexconeColorsInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &HexconeColorsInput) -> Result<Self::Stepper, InputError> {
        HexconeColorsStepper::new(input)
    }

    fn output(input: &HexconeColorsInput, items: &[HexconePixel]) -> Value {
        let pixels: Vec<Value> = items
            .iter()
            .map(|p| json!({"cell": p.cell, "hsv": p.hsv, "rgb": p.rgb}))
            .collect();
        json!({
            "cells_per_unit": input.resolution,
            "value": input.value,
            "pixels": pixels,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::color::hexcone_point;

    #[test]
    fn hue_and_saturation_invert_the_hexcones_geometry() {
        // The 3D hexcone puts hue h, saturation s at (x, V, z) with the top face seen from above
        // as (x, -z); the face's (u, v) are those over the rim's size.
        for step in 0..72 {
            let h = f64::from(step) * 5.0;
            for s in [0.25, 0.6, 1.0] {
                let p = hexcone_point(h, s, 1.0);
                let size = hexcone_point(0.0, 1.0, 1.0).x;
                let uv = [p.x / size, -p.z / size];
                let [h2, s2] = hexcone_hs(uv).expect("inside");
                let difference = (h2 - h).rem_euclid(360.0);
                assert!(
                    !(1e-9..=360.0 - 1e-9).contains(&difference),
                    "{h} {s}: {h2}"
                );
                assert!((s2 - s).abs() < 1e-12, "{h} {s}: {s2}");
            }
        }
        assert_eq!(hexcone_hs([0.0, 0.0]), Some([-1.0, 0.0]));
        assert_eq!(hexcone_hs([0.0, 0.9]), None);
        assert!(hexcone_hs([0.5, HALF_SQRT_3]).is_some());
    }
}
