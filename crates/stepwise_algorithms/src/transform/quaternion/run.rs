//! The recorded run: the listing, the state after each line and its tables.

use std::fmt::Write;

use stepwise_core::{Milestone, Scene, StepInfo, Table};

use super::algebra::{
    HamiltonTerms, Move, Quaternion, add, cross, dot, length, scale, vector_text,
};
use super::{QuaternionInput, Rotation};
use crate::color::num;
use crate::trace::{Recorder, Snapshot, TraceStepper};
use crate::transform::matrix::{Matrix, clean};
use crate::transform::vector::term;

stepwise_core::listing! {
    /// The lines of the listing.
    pub enum Line {
        /// The running rotation starts as 1.
        Start => "q = 1;  t = 0                 -- nothing turned (or moved) yet",
        /// The next rotation's unit axis.
        Axis => "for i = 1 .. k:  n = axis_i / |axis_i|",
        /// Its unit quaternion.
        Half => "  q_i = cos(θ_i / 2) + sin(θ_i / 2) n      -- half the angle: q p q* uses q twice",
        /// The product's real part.
        Real => "  real part:    c c' - u · u'       -- (3.30): q_i · q, or q · q_i on a path",
        /// The product's vector part.
        Vector => "  vector part:  u × u' + c u' + c' u",
        /// Rotations only: the newer rotation on the left.
        Concat => "  if no path:  q = q_i · q          -- q_i acts after the rotations before it",
        /// A camera path: the newer move on the right.
        Chain => "  else:  (t, q) = (t + q t_i q*, q · q_i)   -- M · M(t_i, q_i); the script prints r r-bar",
        /// The point as a pure quaternion.
        Pure => "p = 0 + v                     -- the point as a pure quaternion",
        /// The first product's real part.
        FirstReal => "real part of q p:  c · 0 - u · v",
        /// The first product's vector part.
        FirstVector => "vector part of q p:  u × v + c v + 0 u",
        /// The second product's real part.
        SecondReal => "real part of (q p) q*:  a0 c - a · (-u)     -- q p = a0 + a, q* = c - u",
        /// The second product's vector part.
        SecondVector => "vector part of (q p) q*:  a × (-u) + a0 (-u) + c a",
        /// The real part vanishes.
        RealZero => "p' = vector part of q p q*     -- its real part is 0",
        /// A camera path adds its translation.
        Image => "if path:  p' = q p q* + t      -- M(t, q) = M(t, 1) · M(0, q); the script prints M(0,r) · M(t,1)",
        /// The three terms of (3.50).
        Terms => "p' = (c² - u · u) v + 2 (v · u) u + 2c (u × v)     -- (3.50), the same point",
        /// The rotation matrix.
        Matrix => "R(q) from w, x, y, z           -- for column vectors: (3.48) transposed",
        /// The matrix applied.
        Apply => "P' = R(q) · v  (+ t on a path)",
        /// The result.
        Return => "return q, R(q) and P'",
    }
}

/// What is written for good.
#[derive(Debug, Clone, PartialEq)]
pub enum Written {
    /// The concatenated rotation q.
    Quaternion(Quaternion),
    /// A camera path's total translation t.
    Translation([f64; 3]),
    /// The rotation matrix R(q).
    Matrix(Matrix<3>),
    /// The image P'.
    Point([f64; 3]),
}

/// Which terms of a product being formed are known.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Known {
    /// The real part.
    Real,
    /// The real and the vector part.
    Both,
}

/// A Hamilton product being formed.
#[derive(Debug, Clone, PartialEq)]
pub struct Forming {
    /// Its name: `q_2 · q`, `q p`, `(q p) q*`.
    pub name: String,
    /// Its terms.
    pub terms: HamiltonTerms,
    /// How far it is.
    pub known: Known,
}

/// The values known after a line.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct QuaternionState {
    /// The rotations.
    pub rotations: Vec<Rotation>,
    /// A camera path's translations, if any.
    pub translations: Option<Vec<[f64; 3]>>,
    /// The point P.
    pub point: [f64; 3],
    /// The rotation being folded in (0-based).
    pub i: Option<usize>,
    /// Its unit axis n.
    pub axis: Option<[f64; 3]>,
    /// The unit quaternions `q_i` known so far.
    pub factors: Vec<Quaternion>,
    /// The running rotation q.
    pub q: Quaternion,
    /// The running translation t (a camera path).
    pub t: [f64; 3],
    /// How many rotations q holds.
    pub folded: usize,
    /// A camera path's (t, q) after each step.
    pub frames: Vec<Move>,
    /// The product being formed.
    pub forming: Option<Forming>,
    /// p = 0 + v, once formed.
    pub p: Option<Quaternion>,
    /// q p, once formed.
    pub qp: Option<Quaternion>,
    /// q p q*, once formed.
    pub qpq: Option<Quaternion>,
    /// P', once known.
    pub image: Option<[f64; 3]>,
    /// The three terms of (3.50).
    pub terms: Option<[[f64; 3]; 3]>,
    /// R(q), once formed.
    pub matrix: Option<Matrix<3>>,
    /// R(q) · v (+ t).
    pub applied: Option<[f64; 3]>,
    /// Whether the result has been returned.
    pub returned: bool,
}

impl QuaternionState {
    /// Whether this is a camera path.
    pub fn is_path(&self) -> bool {
        self.translations.is_some()
    }

    /// The unit axis of rotation `index` (validation refuses zero axes; a missing or zero one
    /// reads as the z axis).
    pub fn unit_axis(&self, index: usize) -> [f64; 3] {
        self.rotations
            .get(index)
            .map(|rotation| rotation.axis)
            .filter(|axis| length(*axis) > 0.0)
            .map_or([0.0, 0.0, 1.0], |axis| scale(1.0 / length(axis), axis))
    }

    /// The concatenation's name so far: `q_2 · q_1`, or `q_1 · q_2` on a path.
    fn product_name(&self) -> String {
        let mut names: Vec<String> = (1..=self.folded).map(|i| format!("q_{i}")).collect();
        if !self.is_path() {
            names.reverse();
        }
        if names.is_empty() {
            "1".to_owned()
        } else {
            names.join(" · ")
        }
    }
}

/// A quaternion's row of a table: its name and w, x, y, z.
fn quaternion_row(name: String, q: &Quaternion) -> Vec<String> {
    let mut row = vec![name];
    row.extend(q.to_array().iter().map(|v| num(clean(*v))));
    row
}

/// A 3x3 matrix as a table: columns x, y, z (what it multiplies), rows x', y', z'.
fn matrix_table(title: String, m: &Matrix<3>) -> Table {
    let rows =
        m.0.iter()
            .zip(["x'", "y'", "z'"])
            .map(|(row, name)| {
                let mut cells = vec![name.to_owned()];
                cells.extend(row.iter().map(|v| num(clean(*v))));
                cells
            })
            .collect();
    Table {
        title,
        columns: vec!["", "x", "y", "z"],
        rows,
        highlight: None,
    }
}

impl Forming {
    /// The terms as a table, the vector part as `.` until it is known.
    fn table(&self) -> Table {
        let t = &self.terms;
        let vector = |v: [f64; 3]| {
            if self.known == Known::Both {
                vector_text(v)
            } else {
                ".".to_owned()
            }
        };
        let row = |term: &str, value: String| vec![term.to_owned(), value];
        let rows = vec![
            row("left  c + u", t.left.text()),
            row("right c' + u'", t.right.text()),
            row("c c'", num(clean(t.reals))),
            row("u · u'", num(clean(t.dot))),
            row("real: c c' - u · u'", num(clean(t.real()))),
            row("u × u'", vector(t.cross)),
            row("c u'", vector(t.right_scaled)),
            row("c' u", vector(t.left_scaled)),
            row("vector: u × u' + c u' + c' u", vector(t.vector())),
        ];
        Table {
            title: format!("{}, term by term (3.30)", self.name),
            columns: vec!["term", "value"],
            rows,
            highlight: Some(if self.known == Known::Both { 8 } else { 4 }),
        }
    }
}

impl Snapshot for QuaternionState {
    type Item = Written;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let dash = || "-".to_owned();
        let i = self.i.map_or_else(dash, |i| (i + 1).to_string());
        let theta = self
            .i
            .map_or_else(dash, |i| format!("{}°", num(self.rotations[i].deg)));
        let n = self.axis.map_or_else(dash, vector_text);
        let q_i = self
            .i
            .and_then(|i| self.factors.get(i))
            .map_or_else(dash, Quaternion::text);
        let info = info
            .var("i", i)
            .var("θ_i", theta)
            .var("n", n)
            .var("q_i", q_i)
            .var("q", self.q.text());
        let info = if self.is_path() {
            info.var("t", vector_text(self.t))
        } else {
            info
        };
        info.var("p", self.p.map_or_else(dash, |p| p.text()))
            .var("P'", self.image.map_or_else(dash, vector_text))
    }

    fn tables(&self) -> Vec<Table> {
        let mut tables = Vec::new();
        let mut rows: Vec<Vec<String>> = self
            .factors
            .iter()
            .enumerate()
            .map(|(index, q)| quaternion_row(format!("q_{}", index + 1), q))
            .collect();
        rows.push(quaternion_row(
            format!("q = {}", self.product_name()),
            &self.q,
        ));
        tables.push(Table {
            title: "unit quaternions".to_owned(),
            columns: vec!["", "w", "x", "y", "z"],
            rows,
            highlight: self.i,
        });
        if self.is_path() && !self.frames.is_empty() {
            let rows = self
                .frames
                .iter()
                .enumerate()
                .map(|(index, m)| {
                    let name = (1..=index + 1)
                        .map(|j| format!("M_{j}"))
                        .collect::<Vec<_>>()
                        .join(" · ");
                    vec![name, vector_text(m.t), m.r.text()]
                })
                .collect();
            tables.push(Table {
                title: "camera path: (t, q) after each step".to_owned(),
                columns: vec!["M", "t", "q"],
                rows,
                highlight: Some(self.frames.len() - 1),
            });
        }
        if let Some(forming) = &self.forming {
            tables.push(forming.table());
        }
        if let Some(terms) = self.terms {
            let names = ["(c² - u · u) v", "2 (v · u) u", "2c (u × v)"];
            let mut rows: Vec<Vec<String>> = names
                .iter()
                .zip(terms)
                .map(|(name, v)| vec![(*name).to_owned(), vector_text(v)])
                .collect();
            let sum = terms.iter().fold([0.0; 3], |s, v| add(s, *v));
            rows.push(vec!["sum".to_owned(), vector_text(sum)]);
            tables.push(Table {
                title: "(3.50): the three terms".to_owned(),
                columns: vec!["term", "vector"],
                rows,
                highlight: Some(3),
            });
        }
        if let Some(m) = &self.matrix {
            tables.push(matrix_table("R(q)".to_owned(), m));
        }
        tables
    }

    fn scene(&self, _items: &[Written]) -> Scene {
        super::scene::scene(self)
    }
}

/// The real-part narration of a product.
fn real_narration(name: &str, t: &HamiltonTerms) -> String {
    format!(
        "Real part of {name} (c + u = {}, c' + u' = {}): c c' - u · u' = {} · {} - {} = {}.",
        t.left.text(),
        t.right.text(),
        term(t.left.w),
        term(t.right.w),
        term(t.dot),
        num(clean(t.real()))
    )
}

/// The vector-part narration of a product.
fn vector_narration(name: &str, t: &HamiltonTerms) -> String {
    format!(
        "Vector part of {name}: u × u' = {}, c u' = {}, c' u = {}; their sum is {}, so {name} = {}.",
        vector_text(t.cross),
        vector_text(t.right_scaled),
        vector_text(t.left_scaled),
        vector_text(t.vector()),
        t.product().text()
    )
}

/// Records the two steps of a product, `name` = `left · right`, and returns it.
fn record_product(
    rec: &mut Recorder<QuaternionState>,
    st: &mut QuaternionState,
    lines: (Line, Line),
    name: &str,
    (left, right): (Quaternion, Quaternion),
) -> Quaternion {
    let terms = HamiltonTerms::of(left, right);
    st.forming = Some(Forming {
        name: name.to_owned(),
        terms,
        known: Known::Real,
    });
    rec.line(lines.0, real_narration(name, &terms), st);
    st.forming = Some(Forming {
        name: name.to_owned(),
        terms,
        known: Known::Both,
    });
    rec.line(lines.1, vector_narration(name, &terms), st);
    terms.product()
}

/// How `q_i`'s half angle reads.
fn half_narration(i: usize, rotation: &Rotation, q: &Quaternion) -> String {
    let half = rotation.deg / 2.0;
    let mut text = format!(
        "q_{} = cos({}°) + sin({}°) n = {}: half of {}°, because q p q* multiplies by q twice.",
        i + 1,
        num(half),
        num(half),
        q.text(),
        num(rotation.deg)
    );
    if q.w < 0.0 {
        let _ = write!(
            text,
            " Its real part is negative: q_{} = -({}), and -q turns every point as q does.",
            i + 1,
            q.neg().text()
        );
    }
    text
}

/// What the total rotation is, in words.
fn rotation_words(q: &Quaternion) -> String {
    match q.axis_angle() {
        Some((degrees, axis)) => format!(
            "q = cos({}°) + sin({}°) N turns by Θ = {}° about N = {}",
            num(degrees / 2.0),
            num(degrees / 2.0),
            num(degrees),
            vector_text(axis)
        ),
        None => "q = ±1 turns nothing".to_owned(),
    }
}

/// Folds rotation `i` into a plain concatenation `q = q_i · q`.
fn fold_rotation(
    rec: &mut Recorder<QuaternionState>,
    st: &mut QuaternionState,
    i: usize,
    q_i: Quaternion,
    last: bool,
) {
    let narration = if i == 0 {
        st.q = q_i;
        format!("q = q_1 · 1 = q_1 = {}.", q_i.text())
    } else {
        let before = st.q;
        let name = format!("q_{} · q", i + 1);
        st.q = record_product(rec, st, (Line::Real, Line::Vector), &name, (q_i, before));
        let other = before.mul(&q_i);
        let point = st.point;
        let same = other
            .to_array()
            .iter()
            .zip(st.q.to_array())
            .all(|(a, b)| (a - b).abs() < 1e-9)
            || other
                .to_array()
                .iter()
                .zip(st.q.neg().to_array())
                .all(|(a, b)| (a - b).abs() < 1e-9);
        let comparison = if same {
            format!(
                " The other order, q · q_{} = {}, is the same rotation here: these two commute.",
                i + 1,
                other.text()
            )
        } else {
            format!(
                " The other order, q · q_{} = {}, is another rotation: it would take P to {} \
                 instead of {}. The product does not commute.",
                i + 1,
                other.text(),
                vector_text(other.rotate(point)),
                vector_text(st.q.rotate(point))
            )
        };
        format!(
            "q = q_{} · q = {}: q_{} stands on the left because it acts after the rotations \
             before it.{comparison}",
            i + 1,
            st.q.text(),
            i + 1
        )
    };
    st.folded = i + 1;
    st.forming = None;
    if last {
        let text = format!(
            "{narration} All rotations are in q: {}.",
            rotation_words(&st.q)
        );
        let items = vec![Written::Quaternion(st.q)];
        rec.write(Line::Concat, Milestone::Write, text, st, items);
    } else {
        rec.line(Line::Concat, narration, st);
    }
}

/// Folds step i of a camera path into `(t, q) = (t + q t_i q*, q · q_i)`.
fn fold_move(
    rec: &mut Recorder<QuaternionState>,
    st: &mut QuaternionState,
    i: usize,
    step: Move,
    last: bool,
) {
    let narration = if i == 0 {
        st.q = step.r;
        st.t = step.t;
        format!(
            "M = M_1 = M(t_1, q_1): t = {}, q = q_1 = {}. The camera's first frame sits at t, its \
             axes turned by q_1.",
            vector_text(st.t),
            st.q.text()
        )
    } else {
        let (t_before, q_before) = (st.t, st.q);
        let name = format!("q · q_{}", i + 1);
        let q = record_product(
            rec,
            st,
            (Line::Real, Line::Vector),
            &name,
            (q_before, step.r),
        );
        let shifted = q_before.rotate(step.t);
        st.t = add(t_before, shifted);
        st.q = q;
        format!(
            "M = M · M_{}: t_{} = {} is in camera coordinates, so it turns with the current q first: \
             q t_{} q* = {}, and t = {} + {} = {}. The new rotation multiplies on the right: \
             q = q · q_{} = {} (the script's r r* would be 1).",
            i + 1,
            i + 1,
            vector_text(step.t),
            i + 1,
            vector_text(shifted),
            vector_text(t_before),
            vector_text(shifted),
            vector_text(st.t),
            i + 1,
            st.q.text()
        )
    };
    st.folded = i + 1;
    st.forming = None;
    st.frames.push(Move { t: st.t, r: st.q });
    if last {
        let text = format!(
            "{narration} All steps are in M = M(t, q): {}.",
            rotation_words(&st.q)
        );
        let items = vec![Written::Quaternion(st.q), Written::Translation(st.t)];
        rec.write(Line::Chain, Milestone::Write, text, st, items);
    } else {
        rec.line(Line::Chain, narration, st);
    }
}

/// Records the rotation line by line.
pub fn run(input: &QuaternionInput) -> TraceStepper<QuaternionState> {
    let mut st = QuaternionState {
        rotations: input.rotations.0.clone(),
        translations: input.translations.as_ref().map(|t| t.0.clone()),
        point: input.point,
        q: Quaternion::ONE,
        ..QuaternionState::default()
    };
    let path = st.is_path();
    let count = st.rotations.len();
    let intro = if path {
        format!(
            "Play a camera path of {count} steps M(t_i, q_i) and find where the point {} of the \
             last camera frame lies in the world.",
            vector_text(st.point)
        )
    } else {
        format!(
            "Turn the point {} by {count} rotation{} with unit quaternions.",
            vector_text(st.point),
            if count == 1 { "" } else { "s" }
        )
    };
    let mut rec = Recorder::new(intro, &st);
    rec.line(
        Line::Start,
        if path {
            "(t, q) = (0, 1): M(0, 1) leaves every point where it is."
        } else {
            "q = 1 = 1 + (0, 0, 0), the unit of the product: no rotation yet."
        },
        &st,
    );
    for i in 0..count {
        let rotation = st.rotations[i];
        let n = st.unit_axis(i);
        st.i = Some(i);
        st.axis = Some(n);
        rec.line(
            Line::Axis,
            format!(
                "Rotation {}: the axis {} has length {}, so n = {}.",
                i + 1,
                vector_text(rotation.axis),
                num(length(rotation.axis)),
                vector_text(n)
            ),
            &st,
        );
        let q_i = Quaternion::rotation(n, rotation.deg);
        st.factors.push(q_i);
        rec.line(Line::Half, half_narration(i, &rotation, &q_i), &st);
        let last = i + 1 == count;
        // Validation gives a path one translation per rotation; a missing one would be a move by 0.
        match st
            .translations
            .as_ref()
            .map(|t| t.get(i).copied().unwrap_or_default())
        {
            Some(t) => fold_move(&mut rec, &mut st, i, Move { t, r: q_i }, last),
            None => fold_rotation(&mut rec, &mut st, i, q_i, last),
        }
    }
    st.i = None;
    st.axis = None;
    turn_point(&mut rec, &mut st);
    rec.finish()
}

/// Turns the point with the two products q p q* (and adds t on a path), then checks it.
fn turn_point(rec: &mut Recorder<QuaternionState>, st: &mut QuaternionState) {
    let (q, point) = (st.q, st.point);
    let pure = Quaternion::pure(point);
    st.p = Some(pure);
    rec.line(
        Line::Pure,
        format!(
            "p = 0 + v = {}: the point as a quaternion whose real part is 0.",
            pure.text()
        ),
        st,
    );
    let qp = record_product(
        rec,
        st,
        (Line::FirstReal, Line::FirstVector),
        "q p",
        (q, pure),
    );
    st.qp = Some(qp);
    let qpq = record_product(
        rec,
        st,
        (Line::SecondReal, Line::SecondVector),
        "(q p) q*",
        (qp, q.conjugate()),
    );
    st.qpq = Some(qpq);
    let rotated = qpq.vector();
    let real = if qpq.w == 0.0 {
        "exactly 0".to_owned()
    } else {
        format!("{:.1e}, 0 up to rounding", qpq.w)
    };
    let zero = format!(
        "The real part of q p q* is {real}: with q p = a0 + a it is a0 c + a · u = -c (u · v) + \
         (u × v) · u + c (v · u) = 0 for every v. So q p q* = 0 + {} is a point again.",
        vector_text(rotated)
    );
    st.forming = None;
    if st.is_path() {
        rec.line(Line::RealZero, zero, st);
        let image = add(rotated, st.t);
        st.image = Some(image);
        rec.write(
            Line::Image,
            Milestone::Write,
            format!(
                "P' = q p q* + t = {} + {} = {}: M(t, q) turns first and then moves, \
                 M(t, 1) · M(0, q).",
                vector_text(rotated),
                vector_text(st.t),
                vector_text(image)
            ),
            st,
            vec![Written::Point(image)],
        );
    } else {
        st.image = Some(rotated);
        rec.write(
            Line::RealZero,
            Milestone::Write,
            format!("{zero} P' = {}.", vector_text(rotated)),
            st,
            vec![Written::Point(rotated)],
        );
    }
    check_point(rec, st);
}

/// The same point from the three terms of (3.50) and from the matrix R(q); then returns.
fn check_point(rec: &mut Recorder<QuaternionState>, st: &mut QuaternionState) {
    let (q, point) = (st.q, st.point);
    let (real, vector) = (q.w, q.vector());
    let terms = [
        scale(real * real - dot(vector, vector), point),
        scale(2.0 * dot(point, vector), vector),
        scale(2.0 * real, cross(vector, point)),
    ];
    st.terms = Some(terms);
    let sum = terms.iter().fold([0.0; 3], |total, term| add(total, *term));
    rec.line(
        Line::Terms,
        format!(
            "(c² - u · u) v = {}, 2 (v · u) u = {}, 2c (u × v) = {}; the sum {} is q p q* again, \
             with no quaternion product at all.",
            vector_text(terms[0]),
            vector_text(terms[1]),
            vector_text(terms[2]),
            vector_text(sum)
        ),
        st,
    );
    let matrix = q.matrix();
    st.matrix = Some(matrix);
    let meaning = match q.axis_angle() {
        Some((degrees, axis)) => format!(
            " With Θ = {}° and N = {} it is cos Θ I + (1 - cos Θ) N N^T + sin Θ [N]×, the \
             transpose of the script's (3.48), which multiplies the row vector P from the left.",
            num(degrees),
            vector_text(axis)
        ),
        None => " q = ±1: the identity.".to_owned(),
    };
    rec.write(
        Line::Matrix,
        Milestone::Write,
        format!(
            "R(q) = [w² + x² - y² - z², 2 (xy - wz), 2 (xz + wy); 2 (xy + wz), w² - x² + y² - z², \
             2 (yz - wx); 2 (xz - wy), 2 (yz + wx), w² - x² - y² + z²] with q = {}: (3.50) as a \
             matrix for column vectors.{meaning}",
            q.text()
        ),
        st,
        vec![Written::Matrix(matrix)],
    );
    let turned = matrix.apply(point);
    let path = st.is_path();
    let applied = if path { add(turned, st.t) } else { turned };
    st.applied = Some(applied);
    rec.line(
        Line::Apply,
        if path {
            format!(
                "R(q) · v + t = {} + {} = {}: the same point P' as q p q* + t.",
                vector_text(turned),
                vector_text(st.t),
                vector_text(applied)
            )
        } else {
            format!(
                "R(q) · v = {}: the same point P' as q p q*.",
                vector_text(applied)
            )
        },
        st,
    );
    st.returned = true;
    let done = if path {
        format!(
            "Done: M = M(t, q) with t = {}, q = {}; P' = {}. Four numbers for q and three for t \
             describe the whole path, no 4x4 matrix needed.",
            vector_text(st.t),
            q.text(),
            vector_text(applied)
        )
    } else {
        format!(
            "Done: {}, and P' = {}.",
            rotation_words(&q),
            vector_text(applied)
        )
    };
    rec.write(Line::Return, Milestone::Phase, done, st, Vec::new());
}
