//! Appel's hidden-line algorithm (script 7.1.2): quantitative invisibility propagated along the
//! edges of the front faces of closed polyhedra.
//!
//! The view is the orthographic one along +z (`R = (0, 0, 1)`), so the image plane is the xy plane.
//! The quantitative invisibility (QI) of a point is the number of front faces that cover it and lie
//! in front of it; the point is visible when it is 0. Faces are culled as in back-face culling
//! ([`super::backface::facing`]; edge-on faces count as back faces). Only edges of front faces are
//! followed. A contour line is an edge between a front and a back face (the solids are closed, so
//! no front-face edge is unshared). The QI along an edge changes only where the edge's projection
//! crosses a contour line's projection and the contour line is nearer there: by +1 when the edge
//! moves onto the side of the contour's front face (behind it), by -1 when it moves off.
//!
//! A run starts at a vertex of a contour line whose QI it counts by brute force, then walks the
//! edges depth first (a stack of edges waiting with the QI at their start vertex). Where an edge
//! leaves a vertex, the front faces at that vertex can hide its start (possible only at a vertex
//! where the solid is not convex): each such face adds 1 (the script's special case). The same
//! test at the far vertex takes its faces off again, since a vertex lies on their boundary and is
//! not hidden by them. When the stack runs dry while edges remain (another solid, or a separate
//! group of front faces), a new start is picked.
//!
//! Crossings are found exactly as the image-plane intersections of segments, in general position:
//! a contour line through an endpoint of the edge, or a contour vertex exactly on the edge, is
//! handled consistently (a contour vertex on the edge's line counts as lying on its left) but
//! configurations where projections overlap along a stretch are not resolved.

mod draw;
mod geometry;
mod input;
mod narration;
mod stepper;

use serde_json::{Value, json};
use stepwise_core::{AlgorithmSpec, DEFAULT_MAX_STEPS, InputError, Listing, Meta};

pub use input::{AppelInput, Piece};
pub use stepper::AppelStepper;

use super::polyhedra::{Polyhedron, mesh_of};

/// The registry entry.
pub struct Appel;

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// Front and back faces.
        Classify => "classify the faces: front-facing if N . R < 0 (R = +z), else back-facing",
        /// The contour lines.
        Contours => "contour lines = edges between a front and a back face",
        /// A start vertex, its QI by brute force.
        Start => "pick a vertex V of an unvisited contour line:  QI(V) = front faces in front of V (brute force);  push V's edges with QI(V)",
        /// Take an edge off the stack.
        Take => "take an edge e from V to W off the stack:  QI = QI(V)",
        /// The special case at the start vertex.
        Retest => "  re-test at V:  QI += front faces at V that hide the start of e",
        /// Pass a contour line in front.
        Cross => "  e passes a contour line running in front of it:  draw the stretch so far if QI = 0;  QI += 1 going behind its face, QI -= 1 coming out",
        /// Reach the far vertex.
        Arrive => "  at W:  draw the last stretch if QI = 0;  QI(W) = QI - front faces at W hiding the end of e;  push W's unvisited edges with QI(W)",
        /// Every edge is done.
        Finish => "every edge of a front face is done",
    }
}

/// Inputs that show the algorithm, named for the app.
pub fn presets() -> Vec<(&'static str, AppelInput)> {
    let input = |polyhedron| AppelInput {
        polyhedron: Some(polyhedron),
        faces: None,
    };
    vec![
        ("three boxes, partly hidden", input(Polyhedron::Boxes)),
        (
            "L-block: the vertex special case",
            input(Polyhedron::LBlock),
        ),
        (
            "icosahedron (one convex solid)",
            input(Polyhedron::Icosahedron),
        ),
        ("cube along an axis", input(Polyhedron::Cube)),
    ]
}

impl AlgorithmSpec for Appel {
    type Input = AppelInput;
    type Stepper = AppelStepper;

    const META: Meta = Meta {
        id: "hidden.appel",
        title: "Appel's algorithm (quantitative invisibility)",
        section: "7.1.2",
        chapter: crate::chapters::HIDDEN,
    };

    fn presets() -> Vec<(&'static str, AppelInput)> {
        presets()
    }

    fn example_input() -> AppelInput {
        AppelInput {
            polyhedron: Some(Polyhedron::Boxes),
            faces: None,
        }
    }

    fn listing(_input: &AppelInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &AppelInput) -> Result<AppelStepper, InputError> {
        let mesh = mesh_of(input.polyhedron, input.faces.as_deref())?;
        let stepper = AppelStepper::new(mesh);
        let bound = stepper.step_bound();
        if bound > DEFAULT_MAX_STEPS {
            return Err(InputError::field(
                "faces",
                format!(
                    "could need {bound} steps, more than the {DEFAULT_MAX_STEPS} a run may have: \
                     use fewer faces"
                ),
            ));
        }
        Ok(stepper)
    }

    fn output(_input: &AppelInput, items: &[Piece]) -> Value {
        let visible: Vec<Value> = items
            .iter()
            .filter(|p| p.qi == 0)
            .map(|p| json!([[p.from.x, p.from.y], [p.to.x, p.to.y]]))
            .collect();
        json!({ "visible": visible })
    }
}

#[cfg(test)]
mod tests {
    use stepwise_core::Stepper;

    use super::*;

    fn run(input: &AppelInput) -> (Vec<Piece>, usize) {
        let mut stepper = Appel::stepper(input).expect("valid");
        let mut out = Vec::new();
        let mut steps = 0;
        while stepper.step(&mut out).is_some() {
            let _ = stepper.info();
            let _ = stepper.tables();
            let _ = stepper.scene(&out);
            steps += 1;
        }
        (out, steps)
    }

    #[test]
    fn presets_run_and_walk_every_edge_once() {
        for (name, input) in presets() {
            let (out, steps) = run(&input);
            let stepper = Appel::stepper(&input).expect("valid");
            assert!(steps <= stepper.step_bound(), "{name}");
            let mut walked: Vec<usize> = out.iter().map(|p| p.edge).collect();
            walked.dedup();
            let mut sorted = walked.clone();
            sorted.sort_unstable();
            sorted.dedup();
            assert_eq!(walked.len(), sorted.len(), "{name}: an edge walked twice");
            assert_eq!(sorted.len(), stepper.fixed.followed, "{name}");
            assert!(out.iter().all(|p| p.qi >= 0), "{name}");
        }
    }

    #[test]
    fn a_convex_solid_shows_every_front_edge() {
        let (out, _) = run(&presets()[2].1);
        assert!(out.iter().all(|p| p.qi == 0));
    }
}
