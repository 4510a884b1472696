//! The z-buffer (script 7.2.1).
//!
//! Beside the frame buffer of polygon ids there is a depth buffer, set at the start to the far value
//! R at every pixel. The polygons are scan-converted one after the other in input order, each on the
//! pixels [`super::covered_pixels`] gives it (the rule every hidden-surface algorithm here shares), and
//! a pixel takes the polygon's id and depth when the polygon's z there is smaller (nearer, in the
//! left-handed camera system) than the depth stored.
//!
//! R is `+infinity`: farther than anything, so the first polygon at a pixel always wins. The script
//! takes the rear clipping plane's distance; a scene clipped to that plane gives the same image, and
//! infinity needs no clipping.
//!
//! Depth is computed incrementally, as the script derives it: at the first covered pixel of a
//! polygon from the plane equation, `z = (-D - A x - B y) / C` (7.1); from one pixel of a scanline to
//! the next, `z -= A/C` (7.2); at the first pixel of the next covered scanline, `z` changes by `-B/C`
//! per scanline and by `-A/C` per pixel the span's start moved. A polygon seen edge-on (`C = 0`)
//! covers no pixel and is skipped.
//!
//! The picture shows the frame buffer (cells in the polygons' colours) and, from `x = W + 2` on,
//! the depth buffer as shades: the nearer, the stronger (darker on the light themes, lighter on
//! the dark ones); R is left blank.

use std::rc::Rc;

use serde_json::{Value, json};
use stepwise_core::{
    AlgorithmSpec, DEFAULT_MAX_STEPS, DVec2, Image, InputError, Listing, Meta, Milestone, Panel,
    Pixels, Role, Scene, Shape, StepEvent, StepInfo, Stepper, Table, WorldRect,
};

use super::{Face, IdBuffer, SceneInput, covered_pixels, face_name, id_image};
use crate::clip::{draw_outline, num, outline_cell};

/// The registry entry.
pub struct ZBuffer;

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// Clear both buffers.
        Clear => "zbuffer[x, y] = R = +infinity and frame[x, y] = background, at every pixel",
        /// The next polygon and its plane.
        Polygon => "for each polygon P in input order, with plane A x + B y + C z + D = 0:",
        /// The first covered pixel's depth (7.1).
        FirstRow => "  first covered scanline y, first covered x:  z = (-D - A x - B y) / C      (7.1)",
        /// The next scanline's first depth.
        NextRow => "  next covered scanline, first covered x:  z = zrow - (B/C) dy - (A/C) dx",
        /// The loop along the scanline (7.2).
        #[allow(dead_code, reason = "each pixel is the step of its depth test")]
        Span => "    for each covered x of the scanline, z -= A/C from one to the next   (7.2):",
        /// The depth test and the write.
        Pixel => "      if z < zbuffer[x, y]:  zbuffer[x, y] = z;  frame[x, y] = P",
        /// Every polygon is scan-converted.
        Done => "every polygon is scan-converted: the frame buffer shows the nearest one per pixel",
    }
}

/// What the z-buffer writes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ZBufferItem {
    /// Pixel `(x, y)` takes polygon `id` at depth `z` (a later write to the same pixel replaces it).
    Write {
        /// Column.
        x: usize,
        /// Row.
        y: usize,
        /// The polygon.
        id: usize,
        /// Its depth there.
        z: f64,
    },
    /// Every polygon is scan-converted.
    Finished,
}

/// A run of covered pixels on one scanline: `x0..=x1` on row `y`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Run {
    y: usize,
    x0: usize,
    x1: usize,
}

/// One polygon as the z-buffer sees it.
#[derive(Debug)]
struct Converted {
    face: Face,
    /// `A/C` and `B/C`, or `None` for a polygon seen edge-on.
    slopes: Option<(f64, f64)>,
    runs: Vec<Run>,
    pixels: usize,
}

/// Everything computed once at the start and shared by all clones.
#[derive(Debug)]
struct Fixed {
    width: usize,
    height: usize,
    polygons: Vec<Converted>,
    /// The nearest and farthest z of the scene, for shading the depth buffer.
    z_range: (f64, f64),
    viewer_given: bool,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Next {
    Init,
    Polygon(usize),
    RowStart,
    Pixel,
    Finish,
    Done,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Last {
    Nothing,
    Init,
    Polygon,
    RowStart {
        /// `(dy, dx, zrow before)` for a later scanline; `None` for the first.
        from: Option<(usize, isize, f64)>,
    },
    Pixel {
        /// The z the previous pixel had, when this one was reached by (7.2).
        previous: Option<f64>,
        /// The depth buffer's value before the comparison.
        stored: f64,
        written: bool,
    },
    Finished,
}

/// The state of a z-buffer run.
#[derive(Debug)]
pub struct ZBufferStepper {
    fixed: Rc<Fixed>,
    /// The depth buffer, row by row.
    depth: Vec<f64>,
    /// The frame buffer of polygon ids, row by row, -1 for the background.
    frame: Vec<i32>,
    /// The polygon being converted.
    polygon: usize,
    /// Its current run.
    run: usize,
    x: usize,
    z: f64,
    /// The z at the first pixel of the current run.
    zrow: f64,
    writes: usize,
    next: Next,
    last: Last,
}

impl Clone for ZBufferStepper {
    fn clone(&self) -> Self {
        Self {
            fixed: Rc::clone(&self.fixed),
            depth: self.depth.clone(),
            frame: self.frame.clone(),
            ..*self
        }
    }

    /// Copies into the buffers already allocated: the timeline restores keyframes into its
    /// cursor, and a fresh allocation of two buffers per seek would cost more than the copy.
    fn clone_from(&mut self, source: &Self) {
        self.fixed = Rc::clone(&source.fixed);
        self.depth.clone_from(&source.depth);
        self.frame.clone_from(&source.frame);
        self.polygon = source.polygon;
        self.run = source.run;
        self.x = source.x;
        self.z = source.z;
        self.zrow = source.zrow;
        self.writes = source.writes;
        self.next = source.next;
        self.last = source.last;
    }
}

impl ZBufferStepper {
    /// A stepper at step 0 for a validated scene.
    pub fn new(faces: Vec<Face>, width: usize, height: usize, viewer_given: bool) -> Self {
        let mut z_range = (f64::INFINITY, f64::NEG_INFINITY);
        for face in &faces {
            let (lo, hi) = face.z_range();
            z_range = (z_range.0.min(lo), z_range.1.max(hi));
        }
        let polygons = faces
            .into_iter()
            .map(|face| {
                let normal = face.plane.normal;
                let slopes = (normal.z != 0.0).then(|| (normal.x / normal.z, normal.y / normal.z));
                let runs = if slopes.is_some() {
                    runs_of(&covered_pixels(&face.projected(), width, height))
                } else {
                    Vec::new()
                };
                let pixels = runs.iter().map(|r| r.x1 - r.x0 + 1).sum();
                Converted {
                    face,
                    slopes,
                    runs,
                    pixels,
                }
            })
            .collect();
        Self {
            fixed: Rc::new(Fixed {
                width,
                height,
                polygons,
                z_range,
                viewer_given,
            }),
            depth: vec![f64::INFINITY; width * height],
            frame: vec![-1; width * height],
            polygon: 0,
            run: 0,
            x: 0,
            z: 0.0,
            zrow: 0.0,
            writes: 0,
            next: Next::Init,
            last: Last::Nothing,
        }
    }

    /// The number of steps a run takes: one to initialise, one per polygon, one per covered
    /// scanline, one per covered pixel, one to finish.
    pub fn total_steps(&self) -> usize {
        2 + self
            .fixed
            .polygons
            .iter()
            .map(|p| 1 + p.runs.len() + p.pixels)
            .sum::<usize>()
    }

    /// The depth buffer now, row by row (`+infinity` where nothing was written).
    pub fn depth_buffer(&self) -> &[f64] {
        &self.depth
    }

    /// The frame buffer now.
    pub fn frame_buffer(&self) -> IdBuffer {
        IdBuffer {
            width: self.fixed.width,
            height: self.fixed.height,
            ids: self.frame.clone(),
        }
    }

    fn current(&self) -> Option<&Converted> {
        self.fixed.polygons.get(self.polygon)
    }

    fn current_run(&self) -> Option<Run> {
        self.current().and_then(|p| p.runs.get(self.run).copied())
    }

    /// The next polygon (from `from`) in input order, or the end.
    fn polygon_or_finish(from: usize, count: usize) -> Next {
        if from < count {
            Next::Polygon(from)
        } else {
            Next::Finish
        }
    }

    /// Where to go after the pixel `self.x` of the current run.
    fn after_pixel(&mut self) -> Next {
        let Some(run) = self.current_run() else {
            return Self::polygon_or_finish(self.polygon + 1, self.fixed.polygons.len());
        };
        if self.x < run.x1 {
            return Next::Pixel;
        }
        let more_runs = self.current().is_some_and(|p| self.run + 1 < p.runs.len());
        if more_runs {
            Next::RowStart
        } else {
            Self::polygon_or_finish(self.polygon + 1, self.fixed.polygons.len())
        }
    }

    fn slopes(&self) -> (f64, f64) {
        self.current().and_then(|p| p.slopes).unwrap_or((0.0, 0.0))
    }

    fn index(&self, x: usize, y: usize) -> usize {
        y * self.fixed.width + x
    }
}

impl ZBufferStepper {
    /// Starts the next run of the current polygon; returns the listing line (7.1 or the step
    /// between scanlines).
    fn row_start(&mut self) -> Line {
        let count = self.fixed.polygons.len();
        let first = self.last == Last::Polygon;
        if !first {
            self.run += 1;
        }
        let Some(run) = self.current_run() else {
            self.next = Self::polygon_or_finish(self.polygon + 1, count);
            return Line::NextRow;
        };
        let (a_c, b_c) = self.slopes();
        let line = if first {
            let plane = self.current().map(|p| p.face.plane);
            self.zrow = plane
                .and_then(|plane| plane.depth_at(run.x0 as f64, run.y as f64))
                .unwrap_or(f64::INFINITY);
            self.last = Last::RowStart { from: None };
            Line::FirstRow
        } else {
            let previous = self.current().and_then(|p| p.runs.get(self.run - 1));
            let (dy, dx) = previous.map_or((0, 0), |prev| {
                (run.y - prev.y, run.x0 as isize - prev.x0 as isize)
            });
            let before = self.zrow;
            self.zrow = before - b_c * dy as f64 - a_c * dx as f64;
            self.last = Last::RowStart {
                from: Some((dy, dx, before)),
            };
            Line::NextRow
        };
        self.x = run.x0;
        self.z = self.zrow;
        self.next = Next::Pixel;
        line
    }

    /// Compares (and perhaps writes) the current pixel, reached from the previous one by (7.2).
    fn pixel(&mut self, out: &mut Vec<ZBufferItem>) -> Milestone {
        let Some(run) = self.current_run() else {
            self.next = Self::polygon_or_finish(self.polygon + 1, self.fixed.polygons.len());
            return Milestone::Line;
        };
        let previous = if matches!(self.last, Last::Pixel { .. }) {
            // The next pixel of the span: one subtraction (7.2).
            let before = self.z;
            self.x += 1;
            self.z = before - self.slopes().0;
            Some(before)
        } else {
            None
        };
        let at = self.index(self.x, run.y);
        let stored = self.depth[at];
        let written = self.z < stored;
        if written {
            self.depth[at] = self.z;
            self.frame[at] = self.polygon as i32;
            self.writes += 1;
            out.push(ZBufferItem::Write {
                x: self.x,
                y: run.y,
                id: self.polygon,
                z: self.z,
            });
        }
        self.last = Last::Pixel {
            previous,
            stored,
            written,
        };
        self.next = self.after_pixel();
        if written {
            Milestone::Write
        } else {
            Milestone::Line
        }
    }
}

/// Groups covered pixels (scanline by scanline, x ascending) into runs of consecutive x.
fn runs_of(pixels: &[[usize; 2]]) -> Vec<Run> {
    let mut runs: Vec<Run> = Vec::new();
    for &[x, y] in pixels {
        match runs.last_mut() {
            Some(run) if run.y == y && run.x1 + 1 == x => run.x1 = x,
            _ => runs.push(Run { y, x0: x, x1: x }),
        }
    }
    runs
}

impl Stepper for ZBufferStepper {
    type Item = ZBufferItem;

    fn step(&mut self, out: &mut Vec<ZBufferItem>) -> Option<StepEvent> {
        let count = self.fixed.polygons.len();
        let (line, milestone) = match self.next {
            Next::Done => return None,
            Next::Init => {
                self.last = Last::Init;
                self.next = Self::polygon_or_finish(0, count);
                (Line::Clear, Milestone::Phase)
            }
            Next::Polygon(index) => {
                self.polygon = index;
                self.run = 0;
                self.last = Last::Polygon;
                let has_runs = self.current().is_some_and(|p| !p.runs.is_empty());
                self.next = if has_runs {
                    Next::RowStart
                } else {
                    Self::polygon_or_finish(index + 1, count)
                };
                (Line::Polygon, Milestone::Phase)
            }
            Next::RowStart => (self.row_start(), Milestone::Line),
            Next::Pixel => (Line::Pixel, self.pixel(out)),
            Next::Finish => {
                out.push(ZBufferItem::Finished);
                self.last = Last::Finished;
                self.next = Next::Done;
                (Line::Done, Milestone::Phase)
            }
        };
        Some(StepEvent::new(line, milestone))
    }

    fn info(&self) -> StepInfo {
        let in_polygon = !matches!(self.last, Last::Nothing | Last::Init | Last::Finished);
        let (a_c, b_c) = self.slopes();
        let at_pixel = matches!(self.last, Last::RowStart { .. } | Last::Pixel { .. });
        let y = self.current_run().map_or(0, |r| r.y);
        let stored = match self.last {
            Last::Pixel { stored, .. } => stored,
            Last::RowStart { .. } => self.depth[self.index(self.x, y)],
            _ => f64::INFINITY,
        };
        let dash = || "-".to_owned();
        let real = |value: f64, shown: bool| if shown { real_text(value) } else { dash() };
        StepInfo::new(self.narration())
            .var(
                "P",
                if in_polygon {
                    face_name(self.polygon)
                } else {
                    dash()
                },
            )
            .var("A/C", real(a_c, in_polygon))
            .var("B/C", real(b_c, in_polygon))
            .var("y", if at_pixel { y.to_string() } else { dash() })
            .var("x", if at_pixel { self.x.to_string() } else { dash() })
            .var("zrow", real(self.zrow, at_pixel))
            .var("z", real(self.z, at_pixel))
            .var("zbuffer[x, y]", real(stored, at_pixel))
            .var("writes", self.writes as i64)
    }

    fn tables(&self) -> Vec<Table> {
        let fixed = &self.fixed;
        let converting = !matches!(self.last, Last::Nothing | Last::Init | Last::Finished);
        let rows = fixed
            .polygons
            .iter()
            .enumerate()
            .take(MAX_ROWS)
            .map(|(index, p)| {
                let status = if self.last == Last::Finished || index < self.polygon {
                    "done"
                } else if index == self.polygon && converting {
                    "converting"
                } else {
                    "waiting"
                };
                let (a_c, b_c) = p.slopes.map_or((dash(), dash()), |(a, b)| (num(a), num(b)));
                vec![
                    face_name(index),
                    p.face.plane.reduced().equation(),
                    a_c,
                    b_c,
                    p.pixels.to_string(),
                    status.to_owned(),
                ]
            })
            .collect();
        vec![Table {
            title: "Polygons in input order".to_owned(),
            columns: vec!["polygon", "plane", "A/C", "B/C", "pixels", "status"],
            rows: Table::capped(rows, fixed.polygons.len()),
            highlight: (converting && self.polygon < MAX_ROWS).then_some(self.polygon),
        }]
    }

    fn scene(&self, _items: &[ZBufferItem]) -> Scene {
        let fixed = &self.fixed;
        let (w, h) = (fixed.width as i64, fixed.height as i64);
        // Room below the buffers for the legend, under the grid's coordinate labels.
        let view = WorldRect::from_corners(
            DVec2::new(-1.5, -4.0),
            DVec2::new(w as f64 + 0.5, h as f64 + 0.5),
        );
        // Two panels of the same size: the frame buffer, and the depth buffer beside it.
        let mut frame = Scene::new(view).titled("frame buffer");
        frame.push(Shape::Image(id_image(&self.frame_buffer(), DVec2::ZERO)));
        frame.push(Shape::Grid {
            min: [0, 0],
            max: [w - 1, h - 1],
        });
        super::polygon_legend(
            &mut frame,
            fixed.polygons.len(),
            DVec2::new(0.0, -3.2),
            w as f64,
        );
        let mut depth = Scene::new(view).titled("z-buffer (nearer = stronger shade; blank = R)");
        let (near, far) = fixed.z_range;
        let values = self
            .depth
            .iter()
            .map(|z| {
                if z.is_finite() {
                    shade(*z, near, far)
                } else {
                    f32::NAN
                }
            })
            .collect();
        let shades = Pixels::Shades {
            role: Role::Ideal,
            values,
        };
        depth.push(Shape::Image(Image::new(
            DVec2::ZERO,
            fixed.width,
            fixed.height,
            shades,
        )));
        depth.push(Shape::Grid {
            min: [0, 0],
            max: [w - 1, h - 1],
        });
        let converting = !matches!(self.last, Last::Nothing | Last::Init | Last::Finished);
        if converting && let Some(polygon) = self.current() {
            let points = polygon.face.projected();
            for panel in [&mut frame, &mut depth] {
                draw_outline(panel, &points, Role::Chosen, false);
            }
        }
        if matches!(self.last, Last::RowStart { .. } | Last::Pixel { .. })
            && let Some(run) = self.current_run()
        {
            let role = match self.last {
                Last::Pixel { written: true, .. } => Role::Positive,
                Last::Pixel { written: false, .. } => Role::Negative,
                _ => Role::Current,
            };
            let at = [self.x as i64, run.y as i64];
            outline_cell(&mut frame, at, role);
            outline_cell(&mut depth, at, role);
            depth.point(
                DVec2::new(at[0] as f64, at[1] as f64),
                format!("z = {}", num(self.z)),
                Role::Current,
            );
        }
        frame.add_panel(Panel::Scene(Box::new(depth)));
        frame
    }

    fn state_bytes(&self) -> usize {
        size_of::<Self>()
            + self.depth.capacity() * size_of::<f64>()
            + self.frame.capacity() * size_of::<i32>()
    }
}

impl ZBufferStepper {
    fn narration(&self) -> String {
        let name = face_name(self.polygon);
        let (a_c, b_c) = self.slopes();
        match self.last {
            Last::Nothing => {
                let note = if self.fixed.viewer_given {
                    " The viewer field is not used: the image is the orthographic view along +z."
                } else {
                    ""
                };
                format!(
                    "Ready: {} polygons on a {} x {} buffer.{note}",
                    self.fixed.polygons.len(),
                    self.fixed.width,
                    self.fixed.height
                )
            }
            Last::Init => "Every pixel gets depth R = +infinity, farther than any polygon, and \
                           the background colour."
                .to_owned(),
            Last::Polygon => {
                let Some(polygon) = self.current() else {
                    return String::new();
                };
                let plane = polygon.face.plane.reduced().equation();
                match polygon.slopes {
                    None => format!(
                        "{name}: plane {plane} has C = 0, so it is seen edge-on and covers no \
                         pixel: skipped."
                    ),
                    Some(_) if polygon.runs.is_empty() => {
                        format!("{name}: plane {plane}; it covers no pixel centre: skipped.")
                    }
                    Some(_) => format!(
                        "{name}: plane {plane}, so A/C = {} and B/C = {}; it covers {} pixels \
                         on {} scanlines.",
                        num(a_c),
                        num(b_c),
                        polygon.pixels,
                        polygon.runs.len()
                    ),
                }
            }
            Last::RowStart { from: None } => {
                let y = self.current_run().map_or(0, |r| r.y);
                format!(
                    "First covered pixel ({}, {y}): z = (-D - A x - B y) / C = {} (7.1).",
                    self.x,
                    num(self.z)
                )
            }
            Last::RowStart {
                from: Some((dy, dx, before)),
            } => {
                let y = self.current_run().map_or(0, |r| r.y);
                format!(
                    "Scanline y = {y} starts at x = {} ({dx:+} from the last start): z = {} - \
                     ({}) * {dy} - ({}) * {dx} = {}.",
                    self.x,
                    num(before),
                    num(b_c),
                    num(a_c),
                    num(self.z)
                )
            }
            Last::Pixel {
                previous,
                stored,
                written,
            } => self.pixel_narration(previous, stored, written),
            Last::Finished => format!(
                "All {} polygons are scan-converted with {} writes: each pixel shows its nearest \
                 polygon.",
                self.fixed.polygons.len(),
                self.writes
            ),
        }
    }

    fn pixel_narration(&self, previous: Option<f64>, stored: f64, written: bool) -> String {
        let name = face_name(self.polygon);
        let a_c = self.slopes().0;
        let y = self.current_run().map_or(0, |r| r.y);
        let reached = previous.map_or_else(String::new, |before| {
            format!(
                "x = {}: z = {} - ({}) = {}; ",
                self.x,
                num(before),
                num(a_c),
                num(self.z)
            )
        });
        let verdict = if written {
            format!(
                "{} < zbuffer[{}, {y}] = {}: {name} is nearer, so it takes the pixel.",
                num(self.z),
                self.x,
                real_text(stored)
            )
        } else {
            let owner = self.frame[self.index(self.x, y)];
            let owner = usize::try_from(owner).map_or_else(|_| "?".to_owned(), face_name);
            format!(
                "{} >= zbuffer[{}, {y}] = {}: {owner} is nearer, the pixel stays.",
                num(self.z),
                self.x,
                real_text(stored)
            )
        };
        let then = match self.next {
            Next::Pixel => format!(" Next x = {}.", self.x + 1),
            Next::RowStart => " Next: the next scanline.".to_owned(),
            _ => format!(" {name} is done."),
        };
        format!("{reached}{verdict}{then}")
    }
}

/// Depth `z` as a shade: nearer is stronger, from 1 at the scene's nearest z to 0.2 at its farthest
/// (so the farthest polygon stays visible against the blank background).
fn shade(z: f64, near: f64, far: f64) -> f32 {
    if far > near {
        (0.2 + 0.8 * (far - z) / (far - near)).clamp(0.0, 1.0) as f32
    } else {
        0.6
    }
}

fn real_text(value: f64) -> String {
    if value == f64::INFINITY {
        "+infinity".to_owned()
    } else {
        num(value)
    }
}

fn dash() -> String {
    "-".to_owned()
}

/// Tables longer than this show their first rows and a count of the rest.
const MAX_ROWS: usize = 64;

/// The id buffer the writes leave (the last write to a pixel wins).
pub fn ids_of(items: &[ZBufferItem], width: usize, height: usize) -> IdBuffer {
    let mut buffer = IdBuffer::new(width, height);
    for item in items {
        if let ZBufferItem::Write { x, y, id, .. } = *item
            && x < width
            && y < height
        {
            buffer.set(x, y, id as i32);
        }
    }
    buffer
}

impl AlgorithmSpec for ZBuffer {
    type Input = SceneInput;
    type Stepper = ZBufferStepper;

    const META: Meta = Meta {
        id: "hidden.zbuffer",
        title: "Z-buffer",
        section: "7.2.1",
        chapter: crate::chapters::HIDDEN,
    };

    fn presets() -> Vec<(&'static str, SceneInput)> {
        presets::all()
    }

    fn example_input() -> SceneInput {
        presets::overlapping()
    }

    fn listing(_input: &SceneInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &SceneInput) -> Result<ZBufferStepper, InputError> {
        let faces = input.faces()?;
        input.viewer()?;
        let stepper = ZBufferStepper::new(
            faces,
            input.width as usize,
            input.height as usize,
            input.viewer.is_some(),
        );
        if stepper.total_steps() > DEFAULT_MAX_STEPS {
            return Err(InputError::TooManySteps {
                limit: DEFAULT_MAX_STEPS,
            });
        }
        Ok(stepper)
    }

    /// `{"ids": null}` until the last step, then `{"ids": H rows of W ids}`.
    fn output(input: &SceneInput, items: &[ZBufferItem]) -> Value {
        if items.last() == Some(&ZBufferItem::Finished) {
            let buffer = ids_of(items, input.width as usize, input.height as usize);
            json!({ "ids": buffer.to_json() })
        } else {
            json!({ "ids": null })
        }
    }
}

/// Scenes that show the z-buffer's cases.
pub mod presets {
    use crate::hidden::{PolygonSpec, SceneInput};

    /// A polygon whose vertices have `z = z0 + gx x + gy y` (planar by construction).
    fn sloped(points: &[[f64; 2]], z0: f64, gx: f64, gy: f64) -> PolygonSpec {
        PolygonSpec {
            vertices: points
                .iter()
                .map(|&[x, y]| [x, y, z0 + gx * x + gy * y])
                .collect(),
        }
    }

    /// Four polygons on 24 x 16: a tilted quad far back, a triangle in front of it whose depth
    /// range overlaps the quad's, a quad behind the triangle that loses where they overlap (drawn
    /// later, yet rejected), and a small triangle in front of everything.
    pub fn overlapping() -> SceneInput {
        SceneInput {
            width: 24,
            height: 16,
            polygons: vec![
                sloped(
                    &[[1.0, 1.0], [14.0, 2.0], [13.0, 13.0], [2.0, 12.0]],
                    6.0,
                    0.5,
                    0.0,
                ),
                sloped(&[[6.0, 3.0], [22.0, 5.0], [12.0, 15.0]], 5.0, 0.25, 0.125),
                sloped(
                    &[[15.0, 1.0], [23.0, 2.0], [23.0, 11.0], [16.0, 10.0]],
                    14.0,
                    0.125,
                    0.0,
                ),
                sloped(&[[3.0, 8.0], [10.0, 9.0], [5.0, 14.0]], 2.0, 0.125, 0.0),
            ],
            viewer: None,
        }
    }

    /// Like the script's Fig. 7.4: a rectangle of constant depth, then a triangle that pierces it;
    /// along the line where they cross, the nearer one changes from pixel to pixel.
    pub fn penetrating() -> SceneInput {
        SceneInput {
            width: 16,
            height: 12,
            polygons: vec![
                sloped(
                    &[[1.0, 1.0], [11.0, 1.0], [11.0, 9.0], [1.0, 9.0]],
                    5.0,
                    0.0,
                    0.0,
                ),
                PolygonSpec {
                    vertices: vec![[3.0, 2.0, 2.0], [14.0, 4.0, 10.0], [6.0, 11.0, 2.0]],
                },
            ],
            viewer: None,
        }
    }

    /// The presets with names, for the app.
    pub fn all() -> Vec<(&'static str, SceneInput)> {
        vec![
            ("four polygons", overlapping()),
            ("penetrating (Fig. 7.4)", penetrating()),
        ]
    }
}
