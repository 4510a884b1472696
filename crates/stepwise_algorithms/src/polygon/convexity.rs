//! Identification of convex polygons (script 5.3.1) from the cross products of neighbouring edges.
//!
//! All cross products zero: collinear; both signs: concave; one sign: convex. Zero products beside
//! one sign (a vertex on a straight stretch) do not break convexity. A self-intersecting polygon such
//! as a five-pointed star turns the same way at every vertex, so the sign test alone would call it
//! convex; one more test counts how often the edges turn around (twice for the star) and calls such
//! polygons concave (see `docs/errata.md`).

use std::rc::Rc;

use serde_json::Value;
use stepwise_core::{
    AlgorithmSpec, Anchor, InputError, Listing, Meta, Milestone, Role, Scene, StepEvent, StepInfo,
    Stepper,
};

use super::{PolygonInput, SCALE, polygon_scene, presets, vertex_name, world};

/// The registry entry.
pub struct Convexity;

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// A vertex's cross product.
        Cross => "for each vertex P[i]:  cross[i] = (P[i] - P[i-1]) x (P[i+1] - P[i])   -- z of the 3D cross product",
        /// The collinear test.
        Collinear => "if every cross[i] = 0:  collinear",
        /// The test for turns both ways.
        Concave => "else if some cross[i] > 0 and some cross[i] < 0:  concave",
        /// The test for turning around more than once.
        SelfIntersecting => "else if the edges turn around more than once:  self-intersecting, concave",
        /// Otherwise convex.
        Convex => "else:  convex",
    }
}

/// The verdict.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// Every turn the same way, once around.
    Convex,
    /// Turns both ways, or around more than once.
    Concave,
    /// No turn at all.
    Collinear,
}

impl Kind {
    fn name(self) -> &'static str {
        match self {
            Self::Convex => "convex",
            Self::Concave => "concave",
            Self::Collinear => "collinear",
        }
    }
}

/// What the algorithm writes: a cross product, or the verdict.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Finding {
    /// The cross product at a vertex, in square pixels.
    Cross(f64),
    /// The verdict.
    Verdict(Kind),
}

#[derive(Debug)]
struct Fixed {
    polygon: Rc<Vec<Vec<[i64; 2]>>>,
    /// Exact cross products at each vertex (scaled by SCALE^2).
    cross: Vec<i128>,
    /// Signed turning angles at each vertex, radians.
    turn: Vec<f64>,
}

/// The state of a convexity test.
#[derive(Debug, Clone)]
pub struct ConvexityStepper {
    fixed: Rc<Fixed>,
    /// Vertices whose cross product is computed.
    done: usize,
    /// The test line about to run (`Collinear` to `Convex`) once every cross product is known.
    test: Line,
    verdict: Option<Kind>,
    last_line: Option<Line>,
}

impl ConvexityStepper {
    /// A stepper at step 0 for one validated polygon (scaled by [`SCALE`]).
    pub fn new(polygon: Vec<[i64; 2]>) -> Self {
        let count = polygon.len();
        let mut cross = Vec::with_capacity(count);
        let mut turn = Vec::with_capacity(count);
        for (index, here) in polygon.iter().enumerate() {
            let before = polygon[(index + count - 1) % count];
            let after = polygon[(index + 1) % count];
            let incoming = [
                i128::from(here[0] - before[0]),
                i128::from(here[1] - before[1]),
            ];
            let outgoing = [
                i128::from(after[0] - here[0]),
                i128::from(after[1] - here[1]),
            ];
            let z = incoming[0] * outgoing[1] - incoming[1] * outgoing[0];
            let dot = incoming[0] * outgoing[0] + incoming[1] * outgoing[1];
            cross.push(z);
            turn.push((z as f64).atan2(dot as f64));
        }
        Self {
            fixed: Rc::new(Fixed {
                polygon: Rc::new(vec![polygon]),
                cross,
                turn,
            }),
            done: 0,
            test: Line::Collinear,
            verdict: None,
            last_line: None,
        }
    }

    fn n(&self) -> usize {
        self.fixed.cross.len()
    }

    /// Times the edges turn around: 1 for a simple polygon.
    fn windings(&self) -> f64 {
        (self.fixed.turn.iter().sum::<f64>() / std::f64::consts::TAU).abs()
    }
}

/// A cross product in square pixels.
fn square_pixels(z: i128) -> f64 {
    z as f64 / (SCALE as f64 * SCALE as f64)
}

impl Stepper for ConvexityStepper {
    type Item = Finding;

    fn step(&mut self, out: &mut Vec<Finding>) -> Option<StepEvent> {
        if self.verdict.is_some() {
            return None;
        }
        if self.done < self.n() {
            out.push(Finding::Cross(square_pixels(self.fixed.cross[self.done])));
            self.done += 1;
            self.last_line = Some(Line::Cross);
            return Some(StepEvent::new(Line::Cross, Milestone::Write));
        }
        let cross = &self.fixed.cross;
        let line = self.test;
        let decided = match line {
            Line::Collinear => cross.iter().all(|z| *z == 0).then_some(Kind::Collinear),
            Line::Concave => (cross.iter().any(|z| *z > 0) && cross.iter().any(|z| *z < 0))
                .then_some(Kind::Concave),
            Line::SelfIntersecting => (self.windings() > 1.5).then_some(Kind::Concave),
            _ => Some(Kind::Convex),
        };
        self.last_line = Some(line);
        self.test = match line {
            Line::Cross | Line::Collinear => Line::Concave,
            Line::Concave => Line::SelfIntersecting,
            Line::SelfIntersecting | Line::Convex => Line::Convex,
        };
        if let Some(kind) = decided {
            self.verdict = Some(kind);
            out.push(Finding::Verdict(kind));
            return Some(StepEvent::new(line, Milestone::Phase));
        }
        Some(StepEvent::new(line, Milestone::Line))
    }

    fn info(&self) -> StepInfo {
        let narration = match (self.last_line, self.verdict) {
            (None, _) => format!("Ready: {} vertices.", self.n()),
            (Some(Line::Cross), _) => {
                let i = self.done - 1;
                let z = square_pixels(self.fixed.cross[i]);
                let turn = if z > 0.0 {
                    "left"
                } else if z < 0.0 {
                    "right"
                } else {
                    "not at all"
                };
                format!(
                    "At {}: cross = {}, the boundary turns {turn}.",
                    vertex_name(i),
                    stepwise_core::VarValue::Real(z)
                )
            }
            (Some(line), Some(kind)) => match line {
                Line::SelfIntersecting => format!(
                    "The edges turn around {:.0} times: self-intersecting, so {}.",
                    self.windings(),
                    kind.name()
                ),
                Line::Concave => "Cross products of both signs: concave.".to_owned(),
                _ => format!("The polygon is {}.", kind.name()),
            },
            (Some(Line::Collinear), None) => "Not every cross product is zero.".to_owned(),
            (Some(Line::Concave), None) => "All non-zero cross products have one sign.".to_owned(),
            (Some(_), None) => "The edges turn around once.".to_owned(),
        };
        let positive = self.fixed.cross[..self.done]
            .iter()
            .filter(|z| **z > 0)
            .count();
        let negative = self.fixed.cross[..self.done]
            .iter()
            .filter(|z| **z < 0)
            .count();
        StepInfo::new(narration)
            .var("i", self.done as i64)
            .var("cross > 0", positive as i64)
            .var("cross < 0", negative as i64)
            .var("cross = 0", (self.done - positive - negative) as i64)
            .var("verdict", self.verdict.map_or("?", Kind::name))
    }

    fn scene(&self, _items: &[Finding]) -> Scene {
        let mut scene = polygon_scene(&self.fixed.polygon, &[]);
        let polygon = &self.fixed.polygon[0];
        for (vertex, z) in polygon.iter().zip(&self.fixed.cross).take(self.done) {
            let (text, role) = match z.signum() {
                1 => ("+", Role::Positive),
                -1 => ("-", Role::Negative),
                _ => ("0", Role::Guide),
            };
            let at = world(*vertex) + stepwise_core::DVec2::new(0.0, -0.6);
            scene.text(at, text, Anchor::Center, role);
        }
        if self.last_line == Some(Line::Cross) && self.done > 0 {
            let count = polygon.len();
            let index = self.done - 1;
            let before = world(polygon[(index + count - 1) % count]);
            let here = world(polygon[index]);
            let after = world(polygon[(index + 1) % count]);
            for (from, to) in [(before, here), (here, after)] {
                scene.push(stepwise_core::Shape::Arrow {
                    from,
                    to,
                    role: Role::Chosen,
                });
            }
        }
        scene
    }
}

impl AlgorithmSpec for Convexity {
    type Input = PolygonInput;
    type Stepper = ConvexityStepper;

    const META: Meta = Meta {
        id: "polygon.convexity",
        title: "Convexity from cross products",
        section: "5.3.1",
        chapter: crate::chapters::CLIPPING,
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

    fn stepper(input: &PolygonInput) -> Result<ConvexityStepper, InputError> {
        if input.polygons.is_some() {
            return Err(InputError::field(
                "polygons",
                "the convexity test takes one polygon: give `vertices`",
            ));
        }
        let mut polygons = input.to_exact()?;
        Ok(ConvexityStepper::new(polygons.remove(0)))
    }

    fn output(_input: &PolygonInput, items: &[Finding]) -> Value {
        let cross: Vec<f64> = items
            .iter()
            .filter_map(|f| match f {
                Finding::Cross(z) => Some(*z),
                Finding::Verdict(_) => None,
            })
            .collect();
        let verdict = items.iter().find_map(|f| match f {
            Finding::Verdict(kind) => Some(*kind),
            Finding::Cross(_) => None,
        });
        serde_json::json!({
            "convex": verdict.map(|k| k == Kind::Convex),
            "kind": verdict.map(Kind::name),
            "cross": cross,
        })
    }
}
