//! Polygon scan conversion with the Edge Table and the Active Edge Table (script 6.4.5).
//!
//! The ET holds every edge that meets a scanline, bucketed by its first scanline and sorted by x
//! there; each entry keeps `ymax`, the current `x` and the increment `1/m` as exact fractions. Per
//! scanline the entries whose bucket is reached move into the AET (keeping x order), entries with
//! `y = ymax` leave, spans are filled between pairs by parity, `y` grows by one, every `x` grows by
//! its `1/m`, and an insertion sort restores x order, one swap per step.
//!
//! The stepper computes the sorted ET once when it starts (kept behind an `Rc`, so keyframes stay
//! small) and its building steps show the edges entering their buckets in input order.

use std::rc::Rc;

use serde_json::Value;
use stepwise_core::{
    AlgorithmSpec, DVec2, InputError, Listing, Meta, Milestone, Role, Scene, StepEvent, StepInfo,
    Stepper, Table,
};

use super::{Edge, Fraction, PolygonInput, Span, edges, fill_output, polygon_scene, presets};

/// The registry entry.
pub struct PolygonScanline;

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// Build the edge table.
        Build => "for each edge meeting a scanline: insert it into bucket ET[ceil(ymin)], in x order",
        /// Start at the first bucket.
        Start => "y = first non-empty bucket;  AET = empty",
        /// The scanline loop.
        Loop => "while AET or ET is not empty:",
        /// Move the bucket's entries into the AET.
        Move => "  move the entries of ET[y] into the AET, keeping x order",
        /// Remove the finished entries.
        Remove => "  remove the AET entries with ymax = y",
        /// Fill between pairs.
        Fill => "  fill each pair (xl, xr) of the AET:  ceil(xl) <= x < ceil(xr)",
        /// The next scanline.
        NextY => "  y += 1",
        /// Step each entry's x.
        Increment => "  for each AET entry:  x += 1/m",
        /// Re-sort the AET.
        Sort => "  re-sort the AET by x (insertion sort, one swap at a time)",
    }
}

/// An ET entry: an edge with its first scanline, `ymax` and exact `x` and `1/m`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct EtEntry {
    /// The edge.
    pub edge: Edge,
    /// `x` at the edge's first scanline.
    pub x: Fraction,
    /// `1/m`, over the same denominator.
    pub inc: Fraction,
}

/// An AET entry: which ET entry, its `x` now, and copies of what each step reads of its ET entry
/// (`1/m`, `ymax`, the polygon), so that a step touches only the AET. A seek replays thousands of
/// steps over an AET of thousands of entries; reading the ET (an entry with its edge's name) for
/// each of them was most of a step's time.
///
/// The numbers fit `i64`: vertices lie within ±2^16 pixels, so a scaled coordinate is at most 2^26
/// in magnitude, a difference at most 2^27, the denominator `SCALE * dy` at most 2^37, and `x` stays
/// within one increment of the edge's x range: its numerator stays within 2^16 * 2^37 + 2^10 * 2^27
/// < 2^54. [`Active::new`] checks both ends of each edge's run all the same, since the stepper's
/// constructor is public.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Active {
    /// Numerator of `x` now, over `den`.
    x_num: i64,
    /// Numerator of `1/m`, over `den`.
    inc_num: i64,
    /// The common denominator, positive.
    den: i64,
    /// The scanline where the edge ends (its `ymax`).
    end_y: i32,
    /// Index of the ET entry.
    et: u32,
    /// The polygon of the edge.
    polygon: u32,
}

impl Active {
    /// The AET entry of ET entry `et` at its first scanline; `None` if a number of its run does not
    /// fit (never for validated input, see the bounds above).
    fn new(et: usize, entry: &EtEntry) -> Option<Self> {
        // `x` and `1/m` are built over the same denominator (`Edge::x_at`, `Edge::increment`).
        (entry.x.den == entry.inc.den).then_some(())?;
        // `x` moves one way, so its value after the last increment (at `ymax`) bounds the rest.
        let increments = i128::from(entry.edge.end_y - entry.edge.first_y);
        i64::try_from(
            entry
                .x
                .num
                .checked_add(increments.checked_mul(entry.inc.num)?)?,
        )
        .ok()?;
        Some(Self {
            x_num: i64::try_from(entry.x.num).ok()?,
            inc_num: i64::try_from(entry.inc.num).ok()?,
            den: i64::try_from(entry.x.den).ok()?,
            end_y: i32::try_from(entry.edge.end_y).ok()?,
            et: u32::try_from(et).ok()?,
            polygon: u32::try_from(entry.edge.polygon).ok()?,
        })
    }

    /// The smallest integer not below `x` (the first pixel centre at or right of it).
    fn ceil(self) -> i64 {
        -((-self.x_num).div_euclid(self.den))
    }

    fn x(self) -> Fraction {
        Fraction {
            num: i128::from(self.x_num),
            den: i128::from(self.den),
        }
    }

    fn inc(self) -> Fraction {
        Fraction {
            num: i128::from(self.inc_num),
            den: i128::from(self.den),
        }
    }

    fn et(self) -> usize {
        self.et as usize
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Next {
    Build,
    Start,
    Test,
    Move,
    Remove,
    Fill,
    NextY,
    Increment,
    Sort,
    Done,
}

#[derive(Debug, Clone, PartialEq, Eq)]
enum Last {
    Nothing,
    Built { input: usize },
    Start,
    Test { more: bool },
    Moved { aet: Option<usize> },
    Removed { name: Option<String> },
    Filled { pair: usize, span: Option<Span> },
    NextY,
    Incremented { aet: Option<usize> },
    Swapped { at: Option<usize> },
}

/// Everything computed once at the start and shared by all clones.
#[derive(Debug)]
struct Fixed {
    polygons: Rc<Vec<Vec<[i64; 2]>>>,
    /// Edges in input order: name, and the ET index if the edge meets a scanline.
    input_edges: Vec<(String, Option<usize>)>,
    /// The ET entries, sorted by (first scanline, x, 1/m).
    et: Vec<EtEntry>,
    /// For each ET entry, its edge's index in the input.
    et_input: Vec<usize>,
    /// For each ET entry, its AET entry at its first scanline.
    active: Vec<Active>,
}

/// The state of an ET/AET run.
#[derive(Debug, Clone)]
pub struct ScanlineStepper {
    fixed: Rc<Fixed>,
    /// Edges of the input processed by the building phase.
    built: usize,
    /// The next ET entry to move into the AET.
    et_next: usize,
    aet: Vec<Active>,
    y: i64,
    /// Index within the current phase's loop (pair, entry, removal scan).
    cursor: usize,
    /// The AET index pairs to fill on this scanline, per polygon in x order.
    pairs: Vec<(u32, u32)>,
    /// Insertion sort position: element `sort_i`, currently at `sort_j`.
    sort_i: usize,
    sort_j: usize,
    next: Next,
    last: Last,
}

impl ScanlineStepper {
    /// A stepper at step 0 for validated polygons (scaled by [`super::SCALE`]); an error for
    /// coordinates far beyond [`super::POLYGON_BOUND`], whose numbers the AET does not hold.
    pub fn new(polygons: Vec<Vec<[i64; 2]>>) -> Result<Self, InputError> {
        let all = edges(&polygons);
        let mut et: Vec<(usize, EtEntry)> = all
            .iter()
            .enumerate()
            .filter_map(|(i, (_, edge))| {
                edge.as_ref().map(|edge| {
                    (
                        i,
                        EtEntry {
                            x: edge.x_at(edge.first_y),
                            inc: edge.increment(),
                            edge: edge.clone(),
                        },
                    )
                })
            })
            .collect();
        et.sort_by(|(_, a), (_, b)| {
            a.edge
                .first_y
                .cmp(&b.edge.first_y)
                .then(a.x.cmp_exact(b.x))
                .then(a.inc.cmp_exact(b.inc))
        });
        let mut position = vec![None; all.len()];
        for (sorted, (input, _)) in et.iter().enumerate() {
            position[*input] = Some(sorted);
        }
        let input_edges = all
            .into_iter()
            .map(|(name, _)| name)
            .zip(position)
            .collect();
        let et_input = et.iter().map(|(input, _)| *input).collect();
        let et: Vec<EtEntry> = et.into_iter().map(|(_, entry)| entry).collect();
        let active = et
            .iter()
            .enumerate()
            .map(|(i, entry)| Active::new(i, entry))
            .collect::<Option<Vec<Active>>>()
            .ok_or_else(|| {
                InputError::field(
                    "polygons",
                    format!("coordinates must lie within ±{}", super::POLYGON_BOUND),
                )
            })?;
        Ok(Self {
            fixed: Rc::new(Fixed {
                polygons: Rc::new(polygons),
                input_edges,
                et,
                et_input,
                active,
            }),
            built: 0,
            et_next: 0,
            aet: Vec::new(),
            y: 0,
            cursor: 0,
            pairs: Vec::new(),
            sort_i: 1,
            sort_j: 1,
            next: Next::Build,
            last: Last::Nothing,
        })
    }

    fn et(&self) -> &[EtEntry] {
        &self.fixed.et
    }

    /// Whether ET entry `i` is in its bucket now (during building, only edges already inserted).
    fn inserted(&self, i: usize) -> bool {
        self.fixed
            .et_input
            .get(i)
            .is_some_and(|input| *input < self.built)
    }

    /// The position in the AET where `entry` belongs (after equal ones, by `x`, then `1/m`).
    fn insertion_point(&self, entry: Active) -> usize {
        let (x, inc) = (entry.x(), entry.inc());
        self.aet
            .partition_point(|a| a.x().cmp_exact(x).then(a.inc().cmp_exact(inc)).is_le())
    }

    /// Sets `pairs` to consecutive pairs of AET entries of the same polygon: each polygon fills by
    /// its own parity, and the spans of several polygons accumulate.
    fn fill_pairs(&mut self) {
        self.pairs.clear();
        let first = self.aet.first().map(|a| a.polygon);
        if self.aet.iter().all(|a| Some(a.polygon) == first) {
            // One polygon (the common case, once per scanline): consecutive entries, no sort.
            let entries = u32::try_from(self.aet.len()).unwrap_or(u32::MAX);
            self.pairs
                .extend((0..entries / 2).map(|k| (2 * k, 2 * k + 1)));
        } else {
            self.pairs.extend(super::pairs_by_polygon(
                self.aet
                    .iter()
                    .zip(0..)
                    .map(|(active, i)| (active.polygon as usize, i)),
            ));
        }
    }

    /// Whether a later AET entry is left of an earlier one at `j - 1`, `j`.
    fn out_of_order(&self, j: usize) -> bool {
        match (self.aet.get(j - 1), self.aet.get(j)) {
            (Some(a), Some(b)) => a.x().cmp_exact(b.x()).is_gt(),
            _ => false,
        }
    }

    fn name(&self, aet_index: usize) -> String {
        self.aet
            .get(aet_index)
            .map_or_else(String::new, |a| self.et()[a.et()].edge.name.clone())
    }
}

impl Stepper for ScanlineStepper {
    type Item = Span;

    #[allow(
        clippy::too_many_lines,
        reason = "one arm per listing line reads best as one match"
    )]
    fn step(&mut self, out: &mut Vec<Span>) -> Option<StepEvent> {
        let (line, milestone) = match self.next {
            Next::Build => {
                let input = self.built;
                self.built += 1;
                if self.built >= self.fixed.input_edges.len() {
                    self.next = Next::Start;
                }
                self.last = Last::Built { input };
                (Line::Build, Milestone::Line)
            }
            Next::Start => {
                self.y = self.et().first().map_or(0, |e| e.edge.first_y);
                self.next = Next::Test;
                self.last = Last::Start;
                (Line::Start, Milestone::Line)
            }
            Next::Test => {
                let more = !self.aet.is_empty() || self.et_next < self.et().len();
                self.next = if more { Next::Move } else { Next::Done };
                self.last = Last::Test { more };
                (
                    Line::Loop,
                    if more {
                        Milestone::Line
                    } else {
                        Milestone::Phase
                    },
                )
            }
            Next::Move => {
                let due = self
                    .et()
                    .get(self.et_next)
                    .is_some_and(|e| e.edge.first_y == self.y);
                if let Some(entry) = self.fixed.active.get(self.et_next).copied().filter(|_| due) {
                    let at = self.insertion_point(entry);
                    self.aet.insert(at, entry);
                    self.et_next += 1;
                    self.last = Last::Moved { aet: Some(at) };
                } else {
                    self.last = Last::Moved { aet: None };
                }
                // Stay on this line while the bucket has more entries.
                let more_due = self
                    .et()
                    .get(self.et_next)
                    .is_some_and(|e| e.edge.first_y == self.y);
                if !more_due {
                    self.next = Next::Remove;
                    self.cursor = 0;
                }
                (Line::Move, Milestone::Line)
            }
            Next::Remove => {
                let y = self.y;
                let ends_here = |a: &Active| i64::from(a.end_y) == y;
                let found = self.aet.iter().position(ends_here);
                if let Some(at) = found {
                    let removed = self.aet.remove(at);
                    self.last = Last::Removed {
                        name: Some(self.et()[removed.et()].edge.name.clone()),
                    };
                } else {
                    self.last = Last::Removed { name: None };
                }
                // Entries before the removed one were scanned already.
                let more = self
                    .aet
                    .get(found.unwrap_or(self.aet.len())..)
                    .is_some_and(|rest| rest.iter().any(ends_here));
                if !more {
                    self.next = Next::Fill;
                    self.cursor = 0;
                    self.fill_pairs();
                }
                (Line::Remove, Milestone::Line)
            }
            Next::Fill => {
                let pair = self.cursor;
                let Some(&(left, right)) = self.pairs.get(pair) else {
                    // Nothing to pair (an empty AET): go on to the next scanline.
                    self.next = Next::NextY;
                    self.last = Last::Filled { pair, span: None };
                    return Some(StepEvent::new(Line::Fill, Milestone::Line));
                };
                let (start, end) = (
                    self.aet[left as usize].ceil(),
                    self.aet[right as usize].ceil() - 1,
                );
                let span = (start <= end).then_some(Span {
                    y: self.y,
                    x_start: start,
                    x_end: end,
                });
                if let Some(span) = span {
                    out.push(span);
                }
                self.cursor += 1;
                if self.cursor >= self.pairs.len() {
                    self.next = Next::NextY;
                }
                self.last = Last::Filled { pair, span };
                (
                    Line::Fill,
                    if span.is_some() {
                        Milestone::Write
                    } else {
                        Milestone::Line
                    },
                )
            }
            Next::NextY => {
                self.y += 1;
                self.next = Next::Increment;
                self.cursor = 0;
                self.last = Last::NextY;
                (Line::NextY, Milestone::Phase)
            }
            Next::Increment => {
                let at = self.cursor;
                if let Some(active) = self.aet.get_mut(at) {
                    active.x_num += active.inc_num;
                    self.last = Last::Incremented { aet: Some(at) };
                } else {
                    self.last = Last::Incremented { aet: None };
                }
                self.cursor += 1;
                if self.cursor >= self.aet.len() {
                    self.next = Next::Sort;
                    self.sort_i = 1;
                    self.sort_j = 1;
                }
                (Line::Increment, Milestone::Line)
            }
            Next::Sort => {
                // Advance the insertion sort to its next swap: one swap per step, then one step
                // that finds the AET in order.
                let mut swapped = None;
                while self.sort_i < self.aet.len() {
                    if self.sort_j > 0 && self.out_of_order(self.sort_j) {
                        self.aet.swap(self.sort_j - 1, self.sort_j);
                        swapped = Some(self.sort_j - 1);
                        self.sort_j -= 1;
                        break;
                    }
                    self.sort_i += 1;
                    self.sort_j = self.sort_i;
                }
                if swapped.is_none() {
                    self.next = Next::Test;
                }
                self.last = Last::Swapped { at: swapped };
                (Line::Sort, Milestone::Line)
            }
            Next::Done => return None,
        };
        Some(StepEvent::new(line, milestone))
    }

    fn info(&self) -> StepInfo {
        let narration = self.narration();
        StepInfo::new(narration)
            .var("y", self.y)
            .var("AET entries", self.aet.len() as i64)
            .var("ET entries left", (self.et().len() - self.et_next) as i64)
    }

    fn tables(&self) -> Vec<Table> {
        vec![self.et_table(), self.aet_table()]
    }

    fn state_bytes(&self) -> usize {
        size_of::<Self>()
            + self.aet.capacity() * size_of::<Active>()
            + self.pairs.capacity() * size_of::<(u32, u32)>()
    }

    fn scene(&self, items: &[Span]) -> Scene {
        let mut scene = polygon_scene(&self.fixed.polygons, items);
        let building = matches!(self.last, Last::Built { .. } | Last::Nothing);
        if let Last::Built { input } = self.last
            && let Some((_, Some(at))) = self.fixed.input_edges.get(input)
        {
            let edge = &self.et()[*at].edge;
            scene.segment(
                super::world(edge.low),
                super::world(edge.high),
                Role::Chosen,
            );
        }
        if !building && self.next != Next::Done {
            let view = scene.view;
            let y = self.y as f64;
            scene.dashed(
                DVec2::new(view.min.x, y),
                DVec2::new(view.max.x, y),
                Role::Guide,
            );
            for active in &self.aet {
                let label = format!("x = {}", active.x());
                scene.point(DVec2::new(active.x().to_f64(), y), label, Role::Midpoint);
            }
        }
        if let Last::Filled {
            span: Some(span), ..
        } = self.last
        {
            scene.cells(
                (span.x_start..=span.x_end).map(|x| [x, span.y]).collect(),
                Role::Chosen,
            );
        }
        scene
    }
}

impl ScanlineStepper {
    fn narration(&self) -> String {
        match &self.last {
            Last::Nothing => format!(
                "Ready: {} edges, {} of them meet a scanline.",
                self.fixed.input_edges.len(),
                self.et().len()
            ),
            Last::Built { input } => {
                let (name, at) = &self.fixed.input_edges[*input];
                match at {
                    Some(at) => {
                        let entry = &self.et()[*at];
                        format!(
                            "Edge {name} goes into bucket ET[{}]: ymax = {}, x = {}, 1/m = {}.",
                            entry.edge.first_y, entry.edge.end_y, entry.x, entry.inc
                        )
                    }
                    None => format!(
                        "Edge {name} meets no scanline (horizontal, or between two): it is left out."
                    ),
                }
            }
            Last::Start => format!(
                "Start at the first non-empty bucket, y = {}, with an empty AET.",
                self.y
            ),
            Last::Test { more: true } => format!("Scanline y = {}.", self.y),
            Last::Test { more: false } => "AET and ET are empty: the polygon is filled.".to_owned(),
            Last::Moved { aet: Some(at) } => format!(
                "{} moves from ET[{}] into the AET at position {at}.",
                self.name(*at),
                self.y
            ),
            Last::Moved { aet: None } => format!("ET[{}] is empty: nothing to move.", self.y),
            Last::Removed { name: Some(name) } => {
                format!("{name} ends at ymax = {}: removed from the AET.", self.y)
            }
            Last::Removed { name: None } => format!("No AET entry ends at y = {}.", self.y),
            Last::Filled { pair, span } => {
                // The AET is the same during the whole fill, so the pair's x values are still there.
                let xs = self.pairs.get(*pair).and_then(|&(left, right)| {
                    Some((
                        self.aet.get(left as usize)?.x(),
                        self.aet.get(right as usize)?.x(),
                    ))
                });
                match (xs, span) {
                    (Some((xl, xr)), Some(span)) => format!(
                        "Span between x = {xl} and x = {xr}: pixels {}..{} on y = {}.",
                        span.x_start, span.x_end, span.y
                    ),
                    (Some((xl, xr)), None) => {
                        format!("Span between x = {xl} and x = {xr} holds no pixel centre.")
                    }
                    (None, _) => "No pair of AET entries to fill.".to_owned(),
                }
            }
            Last::NextY => format!("Next scanline: y = {}.", self.y),
            Last::Incremented { aet: Some(at) } => {
                let active = self.aet[*at];
                format!(
                    "{}: x += {} gives x = {}.",
                    self.et()[active.et()].edge.name,
                    active.inc(),
                    active.x()
                )
            }
            Last::Incremented { aet: None } => "The AET is empty: nothing to increment.".to_owned(),
            Last::Swapped { at: Some(at) } => format!(
                "{} is left of {}: swapped.",
                self.name(*at),
                self.name(*at + 1)
            ),
            Last::Swapped { at: None } => "The AET is in x order.".to_owned(),
        }
    }

    fn et_table(&self) -> Table {
        let current = match self.last {
            Last::Built { input } => self.fixed.input_edges.get(input).and_then(|(_, at)| *at),
            _ => None,
        };
        let waiting = (self.et_next..self.et().len()).filter(|&i| self.inserted(i));
        // Once every edge is built, all entries from `et_next` on are waiting: no need to test
        // each of them (10,000 for a large polygon) at every step shown.
        let waiting_count = if self.built >= self.fixed.input_edges.len() {
            self.et().len() - self.et_next
        } else {
            waiting.clone().count()
        };
        let highlight = current.and_then(|c| waiting.clone().take(MAX_ROWS).position(|i| i == c));
        let rows = waiting
            .take(MAX_ROWS)
            .map(|i| {
                let entry = &self.et()[i];
                vec![
                    entry.edge.first_y.to_string(),
                    entry.edge.name.clone(),
                    entry.edge.end_y.to_string(),
                    entry.x.to_string(),
                    entry.inc.to_string(),
                ]
            })
            .collect();
        Table {
            title: "ET (bucket = first scanline)".to_owned(),
            columns: vec!["bucket", "edge", "ymax", "x at bucket", "1/m"],
            rows: Table::capped(rows, waiting_count),
            highlight,
        }
    }

    fn aet_table(&self) -> Table {
        let highlight = match &self.last {
            Last::Moved { aet: Some(at) } | Last::Incremented { aet: Some(at) } => Some(*at),
            Last::Swapped { at: Some(at) } => Some(*at + 1),
            Last::Filled {
                pair,
                span: Some(_),
                ..
            } => self.pairs.get(*pair).map(|p| p.0 as usize),
            _ => None,
        };
        let rows = self
            .aet
            .iter()
            .take(MAX_ROWS)
            .map(|a| {
                vec![
                    self.et()[a.et()].edge.name.clone(),
                    a.end_y.to_string(),
                    a.x().to_string(),
                    a.inc().to_string(),
                ]
            })
            .collect();
        Table {
            title: format!("AET (y = {})", self.y),
            columns: vec!["edge", "ymax", "x", "1/m"],
            rows: Table::capped(rows, self.aet.len()),
            highlight: highlight.filter(|h| *h < MAX_ROWS),
        }
    }

    /// The AET's `x` values now (for the invariant tests).
    pub fn aet_xs(&self) -> Vec<Fraction> {
        self.aet.iter().map(|a| a.x()).collect()
    }

    /// The AET's entries as (ymax, x) pairs with the current scanline (for the invariant tests).
    pub fn aet_state(&self) -> (i64, Vec<(i64, Fraction)>) {
        (
            self.y,
            self.aet
                .iter()
                .map(|a| (i64::from(a.end_y), a.x()))
                .collect(),
        )
    }

    /// Whether the stepper is at the start of a scanline's fill (after moves and removals).
    pub fn about_to_fill(&self) -> bool {
        self.next == Next::Fill
    }
}

/// Tables longer than this show their first rows and a count of the rest: a projector shows no more.
const MAX_ROWS: usize = 64;

impl AlgorithmSpec for PolygonScanline {
    type Input = PolygonInput;
    type Stepper = ScanlineStepper;

    const META: Meta = Meta {
        id: "polygon.scanline",
        title: "Polygon fill with edge table and AET",
        section: "6.4.5",
        chapter: crate::chapters::SCAN_CONVERSION,
    };

    fn presets() -> Vec<(&'static str, PolygonInput)> {
        super::input_presets()
    }

    fn example_input() -> PolygonInput {
        PolygonInput::single(presets::concave())
    }

    fn listing(_input: &PolygonInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &PolygonInput) -> Result<ScanlineStepper, InputError> {
        ScanlineStepper::new(input.to_exact()?)
    }

    fn output(_input: &PolygonInput, items: &[Span]) -> Value {
        fill_output(items)
    }
}
