//! Composite 2D transformations in homogeneous coordinates (script 3.2): each operation's 3x3
//! matrix, the running product M = M_k ··· M_1 formed entry by entry, then every vertex
//! multiplied as a column vector (x, y, 1) and homogenized.
//!
//! The order is the lesson: `ops[0]` acts first, so its matrix stands rightmost, and every
//! further matrix multiplies the product from the left. The last step says which neighbouring
//! operations commute, so swapping two of them in the editor can be predicted before it is seen.
//!
//! ```
//! use stepwise_algorithms::transform::compose_2d::compose;
//! use stepwise_algorithms::transform::ops::Op2d;
//!
//! // Rotation about P1 = (2, 1) by 90° as T(2, 1) · R(90°) · T(-2, -1).
//! let m = compose(&[
//!     Op2d::Translate([-2.0, -1.0]),
//!     Op2d::Rotate { degrees: 90.0, about: None },
//!     Op2d::Translate([2.0, 1.0]),
//! ]);
//! assert_eq!(m.apply([3.0, 1.0, 1.0]).map(|v| v.round()), [2.0, 2.0, 1.0]);
//! ```

use serde::{Deserialize, Serialize};
use serde_json::Value;
use stepwise_core::edit::{Editor, Field, Number, Place};
use stepwise_core::{AlgorithmSpec, DVec2, Edit, InputError, Listing, Meta, Milestone};

use super::composition::{Composition, FoldLines, record_fold};
use super::matrix::{Matrix, clean, homogeneous};
use super::ops::{Op2d, Ops2d};
use super::{MAX_OPS, check_count, check_points};
use crate::color::num;
use crate::trace::{Recorder, TraceStepper};

/// The registry entry.
pub struct Compose2d;

/// A shape and the operations applied to it, `ops[0]` first.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Compose2dInput {
    /// The shape's vertices.
    pub shape: Vec<[f64; 2]>,
    /// The operations, first applied first.
    pub ops: Ops2d,
}

/// Coordinates a vertex may be dragged to.
const COORDINATE: Number = Number::range(-100.0, 100.0).snap(0.5);

impl Edit for Compose2dInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.polygon_2d(
            &Field::new("shape", "shape").placed(Place::Vertices { prefix: "" }),
            &mut self.shape,
            &COORDINATE,
        );
        e.lines(
            &Field::new("ops", "operations (first applied first)"),
            &mut self.ops,
        );
    }
}

impl Compose2dInput {
    /// Checks the shape and the operations, naming the field at fault.
    pub fn validated(&self) -> Result<(), InputError> {
        check_points("shape", &self.shape)?;
        check_count("ops", self.ops.0.len(), MAX_OPS, "operations")?;
        for (index, op) in self.ops.0.iter().enumerate() {
            op.check(&format!("ops[{index}]"))?;
        }
        Ok(())
    }
}

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// The product starts as the identity.
        Start => "M = I                                   -- nothing done yet",
        /// The next operation's matrix.
        OpMatrix => "for k = 1 .. n:  M_k = matrix of operation k",
        /// One entry of the product.
        Entry => "    (M_k · M)[i][j] = row i of M_k · column j of M",
        /// The product complete.
        Product => "    M = M_k · M                         -- M_k acts after all before it",
        /// A vertex multiplied.
        Vertex => "for each vertex P = (x, y, 1):  P' = M · P = (X, Y, W)",
        /// Back to the plane W = 1.
        Homogenize => "    P' = (X / W, Y / W)                 -- homogenize",
        /// The result.
        Return => "return M and the moved shape",
    }
}

/// What is written for good: the final matrix, then each moved vertex.
pub type Written = crate::transform::Written<3, [f64; 2]>;

/// The values known after a line.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ComposeState {
    /// The shape's vertices.
    pub shape: Vec<DVec2>,
    /// The operations.
    pub ops: Vec<Op2d>,
    /// The running product and the operation being folded into it.
    pub composition: Composition<3>,
    /// The vertex being moved, if any.
    pub vertex: Option<usize>,
    /// Each vertex moved so far, as (X, Y, W) before homogenizing.
    pub moved: Vec<[f64; 3]>,
    /// Whether the result has been returned.
    pub returned: bool,
}

/// The product M_n ··· M_1 of `ops`' matrices, `ops[0]` acting first.
pub fn compose(ops: &[Op2d]) -> Matrix<3> {
    ops.iter()
        .fold(Matrix::identity(), |m, op| op.matrix().mul(&m))
}

/// Records the composition and the moved shape line by line.
#[allow(
    clippy::too_many_lines,
    reason = "one block per listing line, in listing order, reads like the listing"
)]
pub fn run(input: &Compose2dInput) -> TraceStepper<ComposeState> {
    let mut st = ComposeState {
        shape: input.shape.iter().map(|p| DVec2::from_array(*p)).collect(),
        ops: input.ops.0.clone(),
        ..ComposeState::default()
    };
    let mut rec = Recorder::new(
        format!(
            "Compose {} and apply them to a shape of {}.",
            super::counted(st.ops.len(), "operation", "operations"),
            super::counted(st.shape.len(), "vertex", "vertices")
        ),
        &st,
    );
    rec.line(
        Line::Start,
        "M = I, the identity: the product of no operations moves nothing.",
        &st,
    );
    for k in 0..st.ops.len() {
        let op = st.ops[k];
        let m = op.matrix();
        st.composition.k = Some(k);
        st.composition.op_matrix = Some(m);
        rec.line(
            Line::OpMatrix,
            format!("M_{} = {}: {}.", k + 1, op.formula(), op.meaning()),
            &st,
        );
        let count = st.ops.len();
        record_fold(
            &mut rec,
            &mut st,
            |st| &mut st.composition,
            (k, count, m),
            FoldLines {
                entry: Line::Entry,
                product: Line::Product,
            },
            Written::Matrix,
        );
    }
    st.composition.k = None;
    st.composition.op_matrix = None;
    for index in 0..st.shape.len() {
        let p = st.shape[index];
        let [x, y, w] = st.composition.product.apply([p.x, p.y, 1.0]);
        st.vertex = Some(index);
        st.moved.push([x, y, w]);
        let name = stepwise_core::edit::vertex_name("", index);
        rec.line(
            Line::Vertex,
            format!(
                "{name}' = M · {} = {}: each row of M times the column (x, y, 1).",
                homogeneous([p.x, p.y, 1.0]),
                homogeneous([x, y, w])
            ),
            &st,
        );
        let moved = [clean(x / w), clean(y / w)];
        rec.write(
            Line::Homogenize,
            Milestone::Write,
            format!(
                "{name}' = ({} / {}, {} / {}) = ({}, {}){}.",
                num(clean(x)),
                num(clean(w)),
                num(clean(y)),
                num(clean(w)),
                num(moved[0]),
                num(moved[1]),
                if (w - 1.0).abs() < 1e-12 {
                    ": an affine M keeps W = 1"
                } else {
                    ""
                }
            ),
            &st,
            vec![Written::Point(moved)],
        );
    }
    st.vertex = None;
    st.returned = true;
    rec.write(
        Line::Return,
        Milestone::Phase,
        format!("Done. {}", commuting_note(&st.ops)),
        &st,
        Vec::new(),
    );
    rec.finish()
}

/// Which neighbouring operations commute: swapping those leaves M as it is.
pub fn commuting_note(ops: &[Op2d]) -> String {
    if ops.len() < 2 {
        return "With one operation there is no order to change.".to_owned();
    }
    let pairs: Vec<String> = ops
        .windows(2)
        .enumerate()
        .map(|(k, pair)| {
            let (a, b) = (pair[0].matrix(), pair[1].matrix());
            let commute = b.mul(&a).approx_eq(&a.mul(&b), 1e-9);
            format!(
                "{} and {} {}",
                k + 1,
                k + 2,
                if commute { "commute" } else { "do not commute" }
            )
        })
        .collect();
    format!(
        "Neighbouring operations {}: swap a pair that does not commute and M changes.",
        pairs.join(", ")
    )
}

impl AlgorithmSpec for Compose2d {
    type Input = Compose2dInput;
    type Stepper = TraceStepper<ComposeState>;

    const META: Meta = Meta {
        id: "transform.compose_2d",
        title: "Composite 2D transformations",
        section: "3.2",
        chapter: crate::chapters::TRANSFORMATIONS,
    };

    fn example_input() -> Compose2dInput {
        presets::rotation_about_p1()
    }

    fn presets() -> Vec<(&'static str, Compose2dInput)> {
        vec![
            ("rotation about P1", presets::rotation_about_p1()),
            ("T R S T", presets::trst()),
            ("R then S (non-uniform)", presets::rotate_then_scale()),
            ("S and R (uniform)", presets::uniform_scale_and_rotation()),
            ("T and R", presets::translate_and_rotate()),
            ("shears", presets::shears()),
        ]
    }

    fn listing(_input: &Compose2dInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &Compose2dInput) -> Result<Self::Stepper, InputError> {
        input.validated()?;
        Ok(run(input))
    }

    fn output(input: &Compose2dInput, items: &[Written]) -> Value {
        Written::output(items, input.shape.len(), "shape")
    }
}

/// The presets: the script's examples of 3.2.4 to 3.2.7 and the commuting pairs.
pub mod presets {
    use super::{Compose2dInput, Op2d, Ops2d};

    /// A triangle with its first vertex at P1 = (2, 1).
    const TRIANGLE: [[f64; 2]; 3] = [[2.0, 1.0], [5.0, 1.0], [4.0, 3.0]];
    /// The unit square.
    const SQUARE: [[f64; 2]; 4] = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];

    /// Rotation about P1 (3.2.7): T(-x1, -y1), then R(θ), then T(x1, y1).
    pub fn rotation_about_p1() -> Compose2dInput {
        Compose2dInput {
            shape: TRIANGLE.to_vec(),
            ops: Ops2d(vec![
                Op2d::Translate([-2.0, -1.0]),
                Op2d::Rotate {
                    degrees: 90.0,
                    about: None,
                },
                Op2d::Translate([2.0, 1.0]),
            ]),
        }
    }

    /// T(x2, y2) · R(θ) · S(sx, sy) · T(-x1, -y1) (3.2.7): from P1 to the origin, scale, turn,
    /// and on to P2.
    pub fn trst() -> Compose2dInput {
        Compose2dInput {
            shape: TRIANGLE.to_vec(),
            ops: Ops2d(vec![
                Op2d::Translate([-2.0, -1.0]),
                Op2d::Scale {
                    factors: [2.0, 0.5],
                    about: None,
                },
                Op2d::Rotate {
                    degrees: 30.0,
                    about: None,
                },
                Op2d::Translate([6.0, 4.0]),
            ]),
        }
    }

    /// The unit square turned 45° and then scaled in x only (3.2.4): parallel lines stay
    /// parallel, right angles do not.
    pub fn rotate_then_scale() -> Compose2dInput {
        Compose2dInput {
            shape: SQUARE.to_vec(),
            ops: Ops2d(vec![
                Op2d::Rotate {
                    degrees: 45.0,
                    about: None,
                },
                Op2d::Scale {
                    factors: [2.0, 1.0],
                    about: None,
                },
            ]),
        }
    }

    /// Uniform scaling and a rotation, which commute.
    pub fn uniform_scale_and_rotation() -> Compose2dInput {
        Compose2dInput {
            shape: SQUARE.to_vec(),
            ops: Ops2d(vec![
                Op2d::Scale {
                    factors: [2.0, 2.0],
                    about: None,
                },
                Op2d::Rotate {
                    degrees: 45.0,
                    about: None,
                },
            ]),
        }
    }

    /// A translation and a rotation, which do not commute.
    pub fn translate_and_rotate() -> Compose2dInput {
        Compose2dInput {
            shape: SQUARE.to_vec(),
            ops: Ops2d(vec![
                Op2d::Translate([3.0, 0.0]),
                Op2d::Rotate {
                    degrees: 90.0,
                    about: None,
                },
            ]),
        }
    }

    /// Shear in x, then shear in y (3.2.5).
    pub fn shears() -> Compose2dInput {
        Compose2dInput {
            shape: SQUARE.to_vec(),
            ops: Ops2d(vec![Op2d::ShearX(1.0), Op2d::ShearY(0.5)]),
        }
    }
}

mod drawing;

#[cfg(test)]
mod tests;
