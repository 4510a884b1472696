//! The general projection matrix (script 4.2.3, Eq. 4.5, corrected): the plane z = zp, a centre
//! of projection COP = (0, 0, zp) + Q·d at distance Q from the plane's point (0, 0, zp) along the
//! unit direction d, or Q = ∞ for a parallel projection along d. One matrix covers the
//! orthographic, both perspective, the cavalier and the cabinet projections.
//!
//! Each point is projected twice, to show that the matrix is the geometry: once by intersecting
//! its projector (the line through P and the COP, or along d) with the plane, once as
//! M · (x, y, z, 1) and a division by W. With a cube, its edge directions give the vanishing
//! points: a direction e has one when M · (e, 0) has W ≠ 0.
//!
//! ```
//! use stepwise_algorithms::projection::general::general_matrix;
//! use stepwise_core::DVec3;
//!
//! // M_per with d = 2 (COP at the origin, plane z = 2): (2, 4, 8) goes to (0.5, 1, 2).
//! let m = general_matrix(2.0, Some(2.0), DVec3::new(0.0, 0.0, -1.0));
//! assert_eq!(m.apply([2.0, 4.0, 8.0, 1.0]), [2.0, 4.0, 8.0, 4.0]);
//! ```

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::edit::{Editor, Field, Number};
use stepwise_core::{AlgorithmSpec, DVec2, DVec3, Edit, InputError, Listing, Meta, Milestone};

use super::{
    COORDINATE, apply, check_direction, check_vector, homogenize, point_name, term, vector_text,
};
use crate::color::num;
use crate::trace::{Recorder, TraceStepper};
use crate::transform::matrix::{Matrix, clean, homogeneous};
use crate::transform::{TRANSFORM_BOUND, check_angle, check_points, check_value, counted};

/// The registry entry.
pub struct General;

/// The projection's parameters and the points to project.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GeneralInput {
    /// The projection plane z = zp.
    pub zp: f64,
    /// The distance Q of the COP from (0, 0, zp); `null` for Q = ∞ (a parallel projection).
    pub q: Option<f64>,
    /// The direction d from (0, 0, zp) toward the COP (normalized before use).
    pub direction: [f64; 3],
    /// The points to project.
    pub points: Vec<[f64; 3]>,
    /// A cube whose corners are projected after the points and whose edges give the vanishing
    /// points.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cube: Option<Cube>,
}

/// A cube: its centre, edge length, and a turn of its edges about y, then about x.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Cube {
    /// The centre.
    pub center: [f64; 3],
    /// The edge length.
    pub size: f64,
    /// `[about y, about x]` in degrees: the cube is turned about x first, then about y.
    #[serde(default)]
    pub turn: [f64; 2],
}

impl Default for Cube {
    fn default() -> Self {
        Self {
            center: [0.0, 0.0, 6.0],
            size: 2.0,
            turn: [30.0, 0.0],
        }
    }
}

/// The cube's fields as the editor shows them, in one row.
const CUBE_COMPONENTS: &[&str] = &["x", "y", "z", "size", "about y°", "about x°"];
/// Bounds of the cube's fields.
const CUBE_NUMBERS: &[Number] = &[
    COORDINATE,
    COORDINATE,
    COORDINATE,
    Number::range(0.01, TRANSFORM_BOUND).speed(0.05),
    Number::range(-360.0, 360.0).speed(1.0),
    Number::range(-360.0, 360.0).speed(1.0),
];

impl Edit for GeneralInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.real(&Field::new("zp", "plane z = zp"), &mut self.zp, &COORDINATE);
        e.option(
            &Field::new("q", "Q, distance of the COP (off: ∞)"),
            &mut self.q,
            || 2.0,
            |e, field, q| e.real(field, q, &COORDINATE),
        );
        e.reals(
            &Field::new("direction", "direction d"),
            &mut self.direction,
            &COORDINATE,
        );
        e.polygon_3d(
            &Field::new("points", "points"),
            &mut self.points,
            &COORDINATE,
        );
        e.option(
            &Field::new("cube", "cube: centre, size, turn")
                .components(CUBE_COMPONENTS)
                .per_component(CUBE_NUMBERS),
            &mut self.cube,
            Cube::default,
            |e, field, cube| {
                let [x, y, z] = cube.center;
                let mut values = [x, y, z, cube.size, cube.turn[0], cube.turn[1]];
                e.reals(field, &mut values, &COORDINATE);
                *cube = Cube {
                    center: [values[0], values[1], values[2]],
                    size: values[3],
                    turn: [values[4], values[5]],
                };
            },
        );
    }
}

impl GeneralInput {
    /// Checks every field, naming the one at fault; returns the normalized direction.
    pub fn validated(&self) -> Result<DVec3, InputError> {
        check_value("zp", self.zp)?;
        if let Some(q) = self.q {
            check_value("q", q)?;
            // Below this the matrix's 1/(Q dz) entries overflow to no number at all.
            if q.abs() < 1e-9 {
                return Err(InputError::field(
                    "q",
                    "Q = 0 puts the COP on the plane, where every projector meets it in one point; use null for Q = ∞",
                ));
            }
        }
        let d = check_direction("direction", self.direction)?;
        let d = d / d.length();
        if d.z.abs() < 1e-6 {
            return Err(InputError::field(
                "direction",
                "is parallel to the plane z = zp (dz = 0): the projectors would never meet the plane",
            ));
        }
        check_points("points", &self.points)?;
        if let Some(cube) = &self.cube {
            check_vector("cube.center", cube.center)?;
            check_value("cube.size", cube.size)?;
            if cube.size <= 0.0 {
                return Err(InputError::field("cube.size", "must be positive"));
            }
            check_angle("cube.turn[0]", cube.turn[0])?;
            check_angle("cube.turn[1]", cube.turn[1])?;
        }
        Ok(d)
    }
}

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// The direction made a unit vector.
        Normalize => "d = direction / |direction|",
        /// The centre of projection.
        Cop => "COP = (0, 0, zp) + Q·d              -- Q = ∞: no COP, project along d",
        /// Row 1 of M_general.
        Row1 => "row 1 = (1, 0, -dx/dz, zp·dx/dz)",
        /// Row 2.
        Row2 => "row 2 = (0, 1, -dy/dz, zp·dy/dz)     -- the script prints zp - dy/dz",
        /// Row 3.
        Row3 => "row 3 = (0, 0, -zp/(Q·dz), zp²/(Q·dz) + zp)",
        /// Row 4.
        Row4 => "row 4 = (0, 0, -1/(Q·dz), zp/(Q·dz) + 1)      -- 1/Q = 0 for Q = ∞",
        /// The projector through the COP.
        Central => "for each P: COP + t·(P - COP) meets z = zp at t = (zp - (zp + Q·dz)) / (z - (zp + Q·dz))   -- the script prints z + (zp + Q·dz)",
        /// The projector along d.
        Parallel => "for each P: P + s·d meets z = zp at s = (zp - z) / dz",
        /// The point through the matrix.
        Homogeneous => "  (X, Y, Z, W) = M · (x, y, z, 1)",
        /// The division.
        Divide => "  P_p = (X/W, Y/W, Z/W)             -- W = 0: no image",
        /// A corner of the cube.
        Corner => "for each corner C of the cube: C_p = M · (C, 1), divided by its W",
        /// An edge direction's vanishing point.
        Vanishing => "for each edge direction e: M · (e, 0) = (X, Y, Z, W); W ≠ 0: vanishing point",
        /// How many there are.
        Count => "count the vanishing points: 1-, 2- or 3-point perspective",
        /// The result.
        Return => "return M and the projected points",
    }
}

/// What is written for good.
#[derive(Debug, Clone, PartialEq)]
pub enum Written {
    /// The matrix M_general.
    Matrix(Matrix<4>),
    /// A projected point, `None` when its W is 0.
    Point(Option<[f64; 3]>),
    /// A vanishing point of one of the cube's edge directions, `None` when it has none.
    Vanishing(Option<[f64; 3]>),
}

/// A cube's corners and edge directions.
#[derive(Debug, Clone, PartialEq)]
pub struct CubeShape {
    /// The corners; bit k of the index picks the + side along direction k.
    pub corners: [DVec3; 8],
    /// The three edge directions (unit vectors).
    pub directions: [DVec3; 3],
}

impl CubeShape {
    /// The cube's corners and directions (the turn is not the lesson: glam turns it).
    pub fn new(cube: &Cube) -> Self {
        let turn = glam::DMat3::from_rotation_y(cube.turn[0].to_radians())
            * glam::DMat3::from_rotation_x(cube.turn[1].to_radians());
        // Cleaned so that a quarter turn gives exact zeros, and with them exact W = 0.
        let directions = [DVec3::X, DVec3::Y, DVec3::Z].map(|axis| {
            let v = turn * axis;
            DVec3::new(clean(v.x), clean(v.y), clean(v.z))
        });
        let center = DVec3::from_array(cube.center);
        let corners = std::array::from_fn(|index| {
            (0..3).fold(center, |p, k| {
                let side = if index >> k & 1 == 1 { 0.5 } else { -0.5 };
                p + directions[k] * (side * cube.size)
            })
        });
        Self {
            corners,
            directions,
        }
    }

    /// The twelve edges as corner pairs, each with its direction's index.
    pub fn edges() -> impl Iterator<Item = (usize, usize, usize)> {
        (0..8).flat_map(|a: usize| {
            (0..3)
                .filter(move |k| a >> k & 1 == 0)
                .map(move |k| (a, a | 1 << k, k))
        })
    }
}

/// The values known after a line.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct GeneralState {
    /// The plane z = zp.
    pub zp: f64,
    /// Q, `None` for ∞.
    pub q: Option<f64>,
    /// The direction as given.
    pub direction: DVec3,
    /// The unit direction, once normalized.
    pub d: Option<DVec3>,
    /// Whether the COP has been found (it is `cop`, or at infinity when that is `None`).
    pub cop_known: bool,
    /// The COP for a finite Q.
    pub cop: Option<DVec3>,
    /// The matrix's rows found so far.
    pub rows: [Option<[f64; 4]>; 4],
    /// The points.
    pub points: Vec<DVec3>,
    /// The point (or corner, after the points) being projected.
    pub current: Option<usize>,
    /// Its projector's parameter (t or s) and image, when the projector meets the plane.
    pub projector: Option<(f64, DVec3)>,
    /// Each point's (X, Y, Z, W) so far.
    pub homogeneous: Vec<[f64; 4]>,
    /// Each point's image after the division.
    pub images: Vec<Option<DVec3>>,
    /// The cube, if any.
    pub cube: Option<CubeShape>,
    /// Each corner's image so far.
    pub corner_images: Vec<Option<DVec3>>,
    /// Each edge direction's M · (e, 0) and vanishing point so far.
    pub vanishing: Vec<([f64; 4], Option<DVec3>)>,
    /// Everything the plane picture will show, for a frame that stays put.
    pub extent: Vec<DVec2>,
}

/// M_general (4.5) with the corrected row 2, for the unit direction `d` (`q = None` is Q = ∞).
pub fn general_matrix(zp: f64, q: Option<f64>, d: DVec3) -> Matrix<4> {
    Matrix(general_rows(zp, q, d))
}

/// The four rows of M_general.
fn general_rows(zp: f64, q: Option<f64>, d: DVec3) -> [[f64; 4]; 4] {
    let (ax, ay) = (d.x / d.z, d.y / d.z);
    // 1/(Q dz), zero for Q = ∞.
    let k = q.map_or(0.0, |q| 1.0 / (q * d.z));
    [
        [1.0, 0.0, -ax, zp * ax],
        [0.0, 1.0, -ay, zp * ay],
        [0.0, 0.0, -zp * k, zp * zp * k + zp],
        [0.0, 0.0, -k, zp * k + 1.0],
    ]
    .map(|row| row.map(clean))
}

/// Where the projector of `p` meets the plane, found without the matrix: the parameter (t of
/// COP + t (P - COP), or s of P + s d) and the image, `None` when the projector is parallel to it.
pub fn projector(zp: f64, cop: Option<DVec3>, d: DVec3, p: DVec3) -> Option<(f64, DVec3)> {
    if let Some(cop) = cop {
        let denominator = p.z - cop.z;
        (denominator.abs() > 1e-12).then(|| {
            let t = (zp - cop.z) / denominator;
            (t, cop + (p - cop) * t)
        })
    } else {
        let s = (zp - p.z) / d.z;
        Some((s, p + d * s))
    }
}

/// Records the projection line by line.
pub fn run(input: &GeneralInput, d: DVec3) -> TraceStepper<GeneralState> {
    let mut st = GeneralState {
        zp: input.zp,
        q: input.q,
        direction: DVec3::from_array(input.direction),
        points: input.points.iter().map(|p| DVec3::from_array(*p)).collect(),
        cube: input.cube.as_ref().map(CubeShape::new),
        ..GeneralState::default()
    };
    st.extent = extent(&st, d);
    let kind = if input.q.is_some() {
        "perspective"
    } else {
        "parallel"
    };
    let mut rec = Recorder::new(
        format!(
            "A {kind} projection of {} points onto the plane z = {}.",
            st.points.len(),
            num(input.zp)
        ),
        &st,
    );
    matrix_steps(&mut rec, &mut st, d);
    point_steps(&mut rec, &mut st, d);
    if st.cube.is_some() {
        cube_steps(&mut rec, &mut st);
    }
    st.current = None;
    st.projector = None;
    let lost = st.images.iter().filter(|i| i.is_none()).count();
    rec.write(
        Line::Return,
        Milestone::Phase,
        if lost == 0 {
            "Done: every point has its image on the plane z = zp.".to_owned()
        } else {
            format!(
                "Done: {} no image (W = 0).",
                counted(lost, "point has", "points have")
            )
        },
        &st,
        Vec::new(),
    );
    rec.finish()
}

/// What the plane picture will show by the end, so that its frame does not move.
fn extent(st: &GeneralState, d: DVec3) -> Vec<DVec2> {
    let m = general_matrix(st.zp, st.q, d);
    let mut points: Vec<DVec3> = st
        .points
        .iter()
        .filter_map(|p| homogenize(apply(&m, *p, 1.0)))
        .collect();
    if let Some(cube) = &st.cube {
        points.extend(
            cube.corners
                .iter()
                .filter_map(|c| homogenize(apply(&m, *c, 1.0))),
        );
        points.extend(
            cube.directions
                .iter()
                .filter_map(|e| homogenize(apply(&m, *e, 0.0))),
        );
    }
    // A point next to the plane through the COP projects far away: leave it out of the frame.
    points
        .into_iter()
        .filter(|p| p.x.abs().max(p.y.abs()) < 1e4)
        .map(|p| DVec2::new(p.x, p.y))
        .collect()
}

/// The direction, the COP and the matrix row by row.
fn matrix_steps(rec: &mut Recorder<GeneralState>, st: &mut GeneralState, d: DVec3) {
    st.d = Some(d);
    rec.line(
        Line::Normalize,
        format!(
            "|direction| = {}, so d = {} / {} = {}.",
            num(st.direction.length()),
            vector_text(st.direction),
            num(st.direction.length()),
            vector_text(d)
        ),
        st,
    );
    st.cop_known = true;
    st.cop = st.q.map(|q| DVec3::new(0.0, 0.0, st.zp) + d * q);
    let narration = match (st.q, st.cop) {
        (Some(q), Some(cop)) => format!(
            "COP = (0, 0, {}) + {} · {} = {}: every projector passes through it.",
            num(st.zp),
            num(q),
            vector_text(d),
            vector_text(cop)
        ),
        _ => "Q = ∞: the COP is at infinity along d, so the projectors are parallel to d: a parallel projection.".to_owned(),
    };
    rec.line(Line::Cop, narration, st);
    let rows = general_rows(st.zp, st.q, d);
    let (ax, ay) = (clean(d.x / d.z), clean(d.y / d.z));
    st.rows[0] = Some(rows[0]);
    rec.line(
        Line::Row1,
        format!(
            "dx/dz = {}: X = x - z·dx/dz + zp·dx/dz (x_p = X/W), so row 1 = (1, 0, {}, {}).",
            num(ax),
            num(rows[0][2]),
            num(rows[0][3])
        ),
        st,
    );
    st.rows[1] = Some(rows[1]);
    rec.line(
        Line::Row2,
        format!(
            "dy/dz = {}: Y = y - z·dy/dz + zp·dy/dz (y_p = Y/W), so row 2 = (0, 1, {}, {}).",
            num(ay),
            num(rows[1][2]),
            num(rows[1][3])
        ),
        st,
    );
    st.rows[2] = Some(rows[2]);
    let third = match st.q {
        Some(q) => format!(
            "Q·dz = {}: row 3 = (0, 0, {}, {}), so that Z/W = zp for every point.",
            num(clean(q * d.z)),
            num(rows[2][2]),
            num(rows[2][3])
        ),
        None => format!(
            "1/Q = 0: row 3 = (0, 0, 0, {}), so Z = zp for every point.",
            num(rows[2][3])
        ),
    };
    rec.line(Line::Row3, third, st);
    st.rows[3] = Some(rows[3]);
    let fourth = if st.q.is_some() {
        format!(
            "Row 4 = (0, 0, {}, {}): W = (zp - z)/(Q·dz) + 1 depends on z, so farther points shrink: perspective.",
            num(rows[3][2]),
            num(rows[3][3])
        )
    } else {
        "Row 4 = (0, 0, 0, 1): W = 1 for every point, the matrix is affine: a parallel projection."
            .to_owned()
    };
    rec.write(
        Line::Row4,
        Milestone::Write,
        fourth,
        st,
        vec![Written::Matrix(Matrix(rows))],
    );
}

/// Each point: its projector, then the matrix and the division.
fn point_steps(rec: &mut Recorder<GeneralState>, st: &mut GeneralState, d: DVec3) {
    let m = st.matrix();
    for index in 0..st.points.len() {
        let p = st.points[index];
        let name = point_name(index);
        st.current = Some(index);
        st.projector = projector(st.zp, st.cop, d, p);
        let (line, narration) = match (st.cop, st.projector) {
            (Some(_), Some((t, image))) => (
                Line::Central,
                format!(
                    "{name} = {}: t = {}, so COP + t·({name} - COP) = {}{}.",
                    vector_text(p),
                    num(clean(t)),
                    vector_text(image),
                    if t < 0.0 {
                        " (t < 0: P lies behind the COP, its image is turned upside down)"
                    } else {
                        ""
                    }
                ),
            ),
            (Some(_), None) => (
                Line::Central,
                format!(
                    "{name} = {}: z = zp + Q·dz, the denominator of t is 0: {name} lies in the plane through the COP parallel to z = zp, and its projector never meets the plane.",
                    vector_text(p)
                ),
            ),
            (None, projected) => (
                Line::Parallel,
                projected.map_or_else(String::new, |(s, image)| {
                    format!(
                        "{name} = {}: s = ({} - {}) / {} = {}, so {name} + s·d = {}.",
                        vector_text(p),
                        num(st.zp),
                        term(p.z),
                        term(d.z),
                        num(clean(s)),
                        vector_text(image)
                    )
                }),
            ),
        };
        rec.line(line, narration, st);
        let h = apply(&m, p, 1.0);
        st.homogeneous.push(h);
        rec.line(
            Line::Homogeneous,
            format!(
                "M · {} = {}: W = {}.",
                homogeneous([p.x, p.y, p.z, 1.0]),
                homogeneous(h),
                num(clean(h[3]))
            ),
            st,
        );
        let image = homogenize(h);
        st.images.push(image);
        let narration = match image {
            Some(q) => format!(
                "{name}_p = ({} / {w}, {} / {w}, {} / {w}) = {}: the point the projector gave{}.",
                num(clean(h[0])),
                num(clean(h[1])),
                num(clean(h[2])),
                vector_text(q),
                if st.cop.is_some() { ", as W = 1/t" } else { "" },
                w = num(clean(h[3]))
            ),
            None => format!(
                "W = 0: {} is a direction, not a point; {name} has no image (null).",
                homogeneous(h)
            ),
        };
        rec.write(
            Line::Divide,
            Milestone::Write,
            narration,
            st,
            vec![Written::Point(image.map(|p| p.to_array()))],
        );
    }
}

/// The cube's corners and the vanishing points of its edge directions.
fn cube_steps(rec: &mut Recorder<GeneralState>, st: &mut GeneralState) {
    let m = st.matrix();
    let Some(cube) = st.cube.clone() else {
        return;
    };
    st.projector = None;
    for (k, corner) in cube.corners.iter().enumerate() {
        st.current = Some(st.points.len() + k);
        let h = apply(&m, *corner, 1.0);
        let image = homogenize(h);
        st.corner_images.push(image);
        rec.line(
            Line::Corner,
            format!(
                "Corner {} = {}: M · (C, 1) = {} gives {}.",
                k + 1,
                vector_text(*corner),
                homogeneous(h),
                image.map_or_else(|| "no image (W = 0)".to_owned(), vector_text)
            ),
            st,
        );
    }
    st.current = None;
    for (k, e) in cube.directions.iter().enumerate() {
        let h = apply(&m, *e, 0.0);
        let point = homogenize(h);
        st.vanishing.push((h, point));
        let narration = match point {
            Some(v) => format!(
                "e{} = {}: M · (e, 0) = {}, W = {} ≠ 0: the images of the four edges along e{} meet in V{} = {}.",
                k + 1,
                vector_text(*e),
                homogeneous(h),
                num(clean(h[3])),
                k + 1,
                k + 1,
                vector_text(v)
            ),
            None if st.q.is_none() => format!(
                "e{} = {}: M · (e, 0) = {}, W = 0: a parallel projection keeps parallel edges parallel.",
                k + 1,
                vector_text(*e),
                homogeneous(h)
            ),
            None => format!(
                "e{} = {}: M · (e, 0) = {}, W = 0: e{} is parallel to the plane (ez = 0), so its edges stay parallel in the image.",
                k + 1,
                vector_text(*e),
                homogeneous(h),
                k + 1
            ),
        };
        rec.write(
            Line::Vanishing,
            Milestone::Write,
            narration,
            st,
            vec![Written::Vanishing(point.map(|p| p.to_array()))],
        );
    }
    let count = st.vanishing.iter().filter(|(_, v)| v.is_some()).count();
    let narration = if st.q.is_none() {
        "No vanishing points: a parallel projection.".to_owned()
    } else {
        format!(
            "{}: a {count}-point perspective. Each edge direction with ez ≠ 0 crosses the plane and has one; turn the cube (cube.turn) and the count changes between 1, 2 and 3.",
            counted(count, "vanishing point", "vanishing points")
        )
    };
    rec.line(Line::Count, narration, st);
}

impl AlgorithmSpec for General {
    type Input = GeneralInput;
    type Stepper = TraceStepper<GeneralState>;

    const META: Meta = Meta {
        id: "projection.general",
        title: "General projection matrix",
        section: "4.2.3",
        chapter: crate::chapters::PROJECTIONS,
    };

    fn example_input() -> GeneralInput {
        presets::perspective()
    }

    fn presets() -> Vec<(&'static str, GeneralInput)> {
        vec![
            ("orthographic", presets::orthographic()),
            ("M_per, d = 2", presets::perspective()),
            ("M'_per, d = 2", presets::perspective_z0()),
            ("cavalier, α = 30°", presets::cavalier()),
            ("cabinet, α = 30°", presets::cabinet()),
            ("two-point cube", presets::two_point()),
        ]
    }

    fn listing(_input: &GeneralInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &GeneralInput) -> Result<Self::Stepper, InputError> {
        let d = input.validated()?;
        Ok(run(input, d))
    }

    fn output(input: &GeneralInput, items: &[Written]) -> Value {
        let matrix = items.iter().find_map(|item| match item {
            Written::Matrix(m) => Some(m.to_json()),
            _ => None,
        });
        let points: Vec<Option<[f64; 3]>> = items
            .iter()
            .filter_map(|item| match item {
                Written::Point(p) => Some(*p),
                _ => None,
            })
            .collect();
        let points = (points.len() == input.points.len()).then_some(points);
        if input.cube.is_none() {
            return json!({ "matrix": matrix, "points": points });
        }
        let vanishing: Vec<Option<[f64; 3]>> = items
            .iter()
            .filter_map(|item| match item {
                Written::Vanishing(p) => Some(*p),
                _ => None,
            })
            .collect();
        let vanishing = (vanishing.len() == 3).then_some(vanishing);
        json!({ "matrix": matrix, "points": points, "vanishing_points": vanishing })
    }
}

/// The presets: the rows of the script's two tables (corrected) and a cube in two-point
/// perspective.
pub mod presets {
    use super::{Cube, GeneralInput};

    /// A few points beyond the plane.
    fn points() -> Vec<[f64; 3]> {
        vec![[2.0, 4.0, 8.0], [-1.0, 1.0, 4.0], [1.0, -2.0, 5.0]]
    }

    /// M_ort: zp = 0, Q = ∞, d = (0, 0, -1): drop z.
    pub fn orthographic() -> GeneralInput {
        GeneralInput {
            zp: 0.0,
            q: None,
            direction: [0.0, 0.0, -1.0],
            points: points(),
            cube: None,
        }
    }

    /// M_per with d = 2: COP at the origin, plane z = 2; a cube facing the viewer has one
    /// vanishing point.
    pub fn perspective() -> GeneralInput {
        GeneralInput {
            zp: 2.0,
            q: Some(2.0),
            direction: [0.0, 0.0, -1.0],
            points: points(),
            cube: Some(Cube {
                center: [1.0, -1.5, 6.0],
                size: 2.0,
                turn: [0.0, 0.0],
            }),
        }
    }

    /// M'_per with d = 2: COP at z = -2, plane z = 0.
    pub fn perspective_z0() -> GeneralInput {
        GeneralInput {
            zp: 0.0,
            q: Some(2.0),
            direction: [0.0, 0.0, -1.0],
            points: points(),
            cube: None,
        }
    }

    /// The unit cube (the points are its far face) for the oblique projections.
    fn unit_cube() -> (Vec<[f64; 3]>, Option<Cube>) {
        (
            vec![
                [0.0, 0.0, 1.0],
                [1.0, 0.0, 1.0],
                [1.0, 1.0, 1.0],
                [0.0, 1.0, 1.0],
            ],
            Some(Cube {
                center: [0.5, 0.5, 0.5],
                size: 1.0,
                turn: [0.0, 0.0],
            }),
        )
    }

    /// Cavalier, α = 30°: d = (cos α, sin α, -1), depth kept at full length (the script's table
    /// prints dz = +1, which sends the receding axis to α + 180°).
    pub fn cavalier() -> GeneralInput {
        let (points, cube) = unit_cube();
        GeneralInput {
            zp: 0.0,
            q: None,
            direction: [0.86603, 0.5, -1.0],
            points,
            cube,
        }
    }

    /// Cabinet, α = 30°: d = (cos α / 2, sin α / 2, -1), depth halved.
    pub fn cabinet() -> GeneralInput {
        let (points, cube) = unit_cube();
        GeneralInput {
            zp: 0.0,
            q: None,
            direction: [0.43301, 0.25, -1.0],
            points,
            cube,
        }
    }

    /// M_per with a cube turned 30° about y: two of its edge directions cross the plane.
    pub fn two_point() -> GeneralInput {
        GeneralInput {
            zp: 2.0,
            q: Some(2.0),
            direction: [0.0, 0.0, -1.0],
            points: vec![[0.0, 0.0, 6.0]],
            cube: Some(Cube {
                center: [0.0, -1.5, 6.0],
                size: 2.0,
                turn: [30.0, 0.0],
            }),
        }
    }
}

mod scene;
#[cfg(test)]
mod tests;
