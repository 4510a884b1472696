//! The three-step polygon fill (script 6.4.1): for every scanline, intersect every edge, sort the
//! intersections, and fill between them by parity. It uses no coherence between scanlines, which is
//! what the edge table of `polygon.scanline` adds; both follow the same span rules.

use std::rc::Rc;

use serde_json::Value;
use stepwise_core::{
    AlgorithmSpec, DVec2, InputError, Listing, Meta, Milestone, Role, Scene, StepEvent, StepInfo,
    Stepper, Table,
};

use super::{Edge, Fraction, PolygonInput, Span, edges, fill_output, polygon_scene, presets};

/// The registry entry.
pub struct ParityFill;

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// The scanline loop.
        Loop => "for y = lowest to highest scanline:",
        /// Step I: intersect an edge with the scanline.
        Intersect => "  I.   for each edge with ymin <= y < ymax:  x = intersection with scanline y",
        /// Step II: sort the intersections.
        Sort => "  II.  sort the intersections by x (per polygon)",
        /// Step III: fill between pairs.
        Fill => "  III. fill between intersections 0-1, 2-3, ...:  ceil(xl) <= x < ceil(xr)",
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Next {
    Test,
    Intersect,
    Sort,
    Fill,
    Done,
}

#[derive(Debug, Clone, PartialEq, Eq)]
enum Last {
    Nothing,
    Test {
        more: bool,
    },
    Intersected {
        edge: usize,
        x: Option<Fraction>,
    },
    Sorted,
    Filled {
        span: Option<Span>,
        xl: Fraction,
        xr: Fraction,
    },
}

#[derive(Debug)]
struct Fixed {
    polygons: Rc<Vec<Vec<[i64; 2]>>>,
    /// Every edge meeting some scanline.
    edges: Vec<Edge>,
    first_y: i64,
    last_y: i64,
}

/// The state of a three-step fill.
#[derive(Debug, Clone)]
pub struct ParityStepper {
    fixed: Rc<Fixed>,
    y: i64,
    edge: usize,
    /// Intersections on this scanline: (polygon, x).
    crossings: Vec<(usize, Fraction)>,
    pair: usize,
    next: Next,
    last: Last,
}

impl ParityStepper {
    /// A stepper at step 0 for validated polygons (scaled by [`super::SCALE`]).
    pub fn new(polygons: Vec<Vec<[i64; 2]>>) -> Self {
        let edges: Vec<Edge> = edges(&polygons)
            .into_iter()
            .filter_map(|(_, e)| e)
            .collect();
        let first_y = edges.iter().map(|e| e.first_y).min().unwrap_or(0);
        let last_y = edges.iter().map(|e| e.end_y - 1).max().unwrap_or(-1);
        Self {
            fixed: Rc::new(Fixed {
                polygons: Rc::new(polygons),
                edges,
                first_y,
                last_y,
            }),
            y: first_y,
            edge: 0,
            crossings: Vec::new(),
            pair: 0,
            next: Next::Test,
            last: Last::Nothing,
        }
    }

    /// Pairs of crossings to fill, per polygon.
    fn pairs(&self) -> Vec<(Fraction, Fraction)> {
        super::pairs_by_polygon(self.crossings.iter().copied())
    }
}

impl Stepper for ParityStepper {
    type Item = Span;

    fn step(&mut self, out: &mut Vec<Span>) -> Option<StepEvent> {
        let (line, milestone) = match self.next {
            Next::Test => {
                let more = self.y <= self.fixed.last_y;
                self.next = if more { Next::Intersect } else { Next::Done };
                self.edge = 0;
                self.crossings.clear();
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
            Next::Intersect => {
                let index = self.edge;
                let x = self.fixed.edges.get(index).and_then(|edge| {
                    (edge.first_y <= self.y && self.y < edge.end_y).then(|| edge.x_at(self.y))
                });
                if let (Some(x), Some(edge)) = (x, self.fixed.edges.get(index)) {
                    self.crossings.push((edge.polygon, x));
                }
                self.edge += 1;
                if self.edge >= self.fixed.edges.len() {
                    self.next = Next::Sort;
                }
                self.last = Last::Intersected { edge: index, x };
                (Line::Intersect, Milestone::Line)
            }
            Next::Sort => {
                self.crossings
                    .sort_by(|a, b| a.0.cmp(&b.0).then(a.1.cmp_exact(b.1)));
                self.pair = 0;
                self.next = Next::Fill;
                self.last = Last::Sorted;
                (Line::Sort, Milestone::Line)
            }
            Next::Fill => {
                let pairs = self.pairs();
                let Some(&(xl, xr)) = pairs.get(self.pair) else {
                    self.y += 1;
                    self.next = Next::Test;
                    let zero = Fraction { num: 0, den: 1 };
                    self.last = Last::Filled {
                        span: None,
                        xl: zero,
                        xr: zero,
                    };
                    return Some(StepEvent::new(Line::Fill, Milestone::Line));
                };
                let (start, end) = (xl.ceil(), xr.ceil() - 1);
                let span = (start <= end).then_some(Span {
                    y: self.y,
                    x_start: start,
                    x_end: end,
                });
                if let Some(span) = span {
                    out.push(span);
                }
                self.pair += 1;
                if self.pair >= pairs.len() {
                    self.y += 1;
                    self.next = Next::Test;
                }
                self.last = Last::Filled { span, xl, xr };
                (
                    Line::Fill,
                    if span.is_some() {
                        Milestone::Write
                    } else {
                        Milestone::Line
                    },
                )
            }
            Next::Done => return None,
        };
        Some(StepEvent::new(line, milestone))
    }

    fn info(&self) -> StepInfo {
        let edges = &self.fixed.edges;
        let narration = match &self.last {
            Last::Nothing => format!(
                "Ready: {} edges meet scanlines {} to {}.",
                edges.len(),
                self.fixed.first_y,
                self.fixed.last_y
            ),
            Last::Test { more: true } => format!("Scanline y = {}.", self.y),
            Last::Test { more: false } => "Every scanline is done.".to_owned(),
            Last::Intersected { edge, x: Some(x) } => format!(
                "Edge {} crosses y = {} at x = {x}.",
                edges[*edge].name, self.y
            ),
            Last::Intersected { edge, .. } => format!(
                "Edge {} spans y {}..{}: it misses scanline {} (tested anyway: no coherence).",
                edges[*edge].name, edges[*edge].first_y, edges[*edge].end_y, self.y
            ),
            Last::Sorted => format!("{} intersections sorted by x.", self.crossings.len()),
            Last::Filled {
                span: Some(span),
                xl,
                xr,
            } => {
                format!(
                    "Between x = {xl} and x = {xr}: pixels {}..{} on y = {}.",
                    span.x_start, span.x_end, span.y
                )
            }
            Last::Filled { span: None, .. } => {
                "No (further) pixel centre between the intersections.".to_owned()
            }
        };
        StepInfo::new(narration)
            .var("y", self.y)
            .var("intersections", self.crossings.len() as i64)
    }

    fn tables(&self) -> Vec<Table> {
        vec![Table {
            title: format!("Intersections on y = {}", self.y),
            columns: vec!["#", "x"],
            rows: self
                .crossings
                .iter()
                .enumerate()
                .take(64)
                .map(|(i, (_, x))| vec![i.to_string(), x.to_string()])
                .collect(),
            highlight: match self.last {
                Last::Intersected { x: Some(_), .. } => self.crossings.len().checked_sub(1),
                _ => None,
            },
        }]
    }

    fn scene(&self, items: &[Span]) -> Scene {
        let mut scene = polygon_scene(&self.fixed.polygons, items);
        if self.next != Next::Done && self.last != Last::Nothing {
            let view = scene.view;
            let y = self.y as f64;
            scene.dashed(
                DVec2::new(view.min.x, y),
                DVec2::new(view.max.x, y),
                Role::Guide,
            );
            if let Last::Intersected { edge, .. } = self.last
                && let Some(edge) = self.fixed.edges.get(edge)
            {
                scene.segment(
                    super::world(edge.low),
                    super::world(edge.high),
                    Role::Chosen,
                );
            }
            for (_, x) in &self.crossings {
                scene.point(DVec2::new(x.to_f64(), y), format!("{x}"), Role::Midpoint);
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

impl AlgorithmSpec for ParityFill {
    type Input = PolygonInput;
    type Stepper = ParityStepper;

    const META: Meta = Meta {
        id: "polygon.parity_fill",
        title: "Polygon fill, three steps per scanline",
        section: "6.4.1",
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

    fn stepper(input: &PolygonInput) -> Result<ParityStepper, InputError> {
        Ok(ParityStepper::new(input.to_exact()?))
    }

    fn output(_input: &PolygonInput, items: &[Span]) -> Value {
        fill_output(items)
    }
}
