//! The viewing transformation (script 4.1.3, 4.1.4, 4.2.4, corrected): from world coordinates
//! to the left-handed camera system, M = M_LR · M_R · M_T. M_T moves the eye to the origin,
//! M_R turns the camera's axes h_x, h_y, h_z onto x, y, z, and M_LR = diag(1, 1, -1, 1) flips z
//! so that the viewing direction becomes +z and z grows with the depth.
//!
//! The axes: h_z = -look / |look| (the right-handed camera looks along -h_z), h_x = (up × h_z)
//! normalized, and h_y = h_z × h_x, which is the part of `up` perpendicular to the viewing
//! direction (the script's h_y = up / |up| is not perpendicular to h_z unless up is perpendicular to look).
//! Every point is followed through the three matrices and a pinhole projection with d = 1.
//! Then the view volume (near, far, field of view) is normalized into chapter 5's canonical
//! perspective volume x, y ∈ [z, -z], -1 ≤ z ≤ z_min.
//!
//! ```
//! use stepwise_algorithms::projection::view::view_matrix;
//! use stepwise_core::DVec3;
//!
//! // At the origin looking down -z with y up, M is the flip diag(1, 1, -1, 1).
//! let m = view_matrix(DVec3::ZERO, DVec3::NEG_Z, DVec3::Y);
//! assert_eq!(m.apply([1.0, 2.0, -5.0, 1.0]), [1.0, 2.0, 5.0, 1.0]);
//! ```

use serde::{Deserialize, Serialize};
use serde_json::Value;
use stepwise_core::edit::{Editor, Field, Number};
use stepwise_core::{AlgorithmSpec, DVec2, DVec3, Edit, InputError, Listing, Meta, Milestone};

use super::{
    COORDINATE, apply, check_direction, check_vector, cross, cross_text, dot, flip_z, point_name,
    scaling, translation, vector_text,
};
use crate::clip::volume::{ViewVolume, Volume};
use crate::color::num;
use crate::trace::{Recorder, TraceStepper};
use crate::transform::matrix::{Matrix, PartialProduct, clean, homogeneous};
use crate::transform::{check_points, check_value};

/// The registry entry.
pub struct View;

/// The camera and the points to transform, with the view volume's near and far planes and field
/// of view (defaults 1, 10 and 60°).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ViewInput {
    /// The eye (the camera's position).
    pub eye: [f64; 3],
    /// The viewing direction (not a point: the eye looks along it).
    pub look: [f64; 3],
    /// Which way is up, roughly.
    pub up: [f64; 3],
    /// The points, in world coordinates.
    pub points: Vec<[f64; 3]>,
    /// The near plane's distance from the eye.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub near: Option<f64>,
    /// The far plane's distance from the eye.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub far: Option<f64>,
    /// The field of view in degrees (both across and up: the window is square).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fov: Option<f64>,
}

/// The near plane when none is given.
pub const DEFAULT_NEAR: f64 = 1.0;
/// The far plane when none is given.
pub const DEFAULT_FAR: f64 = 10.0;
/// The field of view when none is given, in degrees.
pub const DEFAULT_FOV: f64 = 60.0;

/// Distances of the near and far planes.
const DISTANCE: Number = Number::range(0.01, 1000.0).speed(0.05);
/// Fields of view.
const FOV: Number = Number::range(1.0, 179.0).speed(0.5);

impl Edit for ViewInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.reals(&Field::new("eye", "eye"), &mut self.eye, &COORDINATE);
        e.reals(
            &Field::new("look", "look (a direction)"),
            &mut self.look,
            &COORDINATE,
        );
        e.reals(&Field::new("up", "up"), &mut self.up, &COORDINATE);
        e.polygon_3d(
            &Field::new("points", "points"),
            &mut self.points,
            &COORDINATE,
        );
        for (name, label, value, default, number) in [
            (
                "near",
                "near plane",
                &mut self.near,
                DEFAULT_NEAR,
                &DISTANCE,
            ),
            ("far", "far plane", &mut self.far, DEFAULT_FAR, &DISTANCE),
            ("fov", "field of view (°)", &mut self.fov, DEFAULT_FOV, &FOV),
        ] {
            e.option(
                &Field::new(name, label),
                value,
                || default,
                |e, field, v| e.real(field, v, number),
            );
        }
    }
}

/// The checked input.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// The eye.
    pub eye: DVec3,
    /// The viewing direction.
    pub look: DVec3,
    /// Up.
    pub up: DVec3,
    /// The near plane's distance.
    pub near: f64,
    /// The far plane's distance.
    pub far: f64,
    /// The field of view in degrees.
    pub fov: f64,
}

impl ViewInput {
    /// Checks every field, naming the one at fault.
    pub fn validated(&self) -> Result<Camera, InputError> {
        let eye = check_vector("eye", self.eye)?;
        let look = check_direction("look", self.look)?;
        let up = check_direction("up", self.up)?;
        if cross(up / up.length(), look / look.length()).length() < 1e-6 {
            return Err(InputError::field(
                "up",
                "is parallel to look: then no direction across the view is singled out, and h_x = up × h_z is 0",
            ));
        }
        check_points("points", &self.points)?;
        let near = self.near.unwrap_or(DEFAULT_NEAR);
        let far = self.far.unwrap_or(DEFAULT_FAR);
        let fov = self.fov.unwrap_or(DEFAULT_FOV);
        check_value("near", near)?;
        if near <= 0.0 {
            return Err(InputError::field(
                "near",
                "must be positive: the near plane lies in front of the eye",
            ));
        }
        check_value("far", far)?;
        if far <= near {
            let (field, problem) = if self.far.is_some() {
                ("far", format!("must be farther than near = {}", num(near)))
            } else {
                (
                    "near",
                    format!("must be nearer than far = {} (the default)", num(far)),
                )
            };
            return Err(InputError::field(field, problem));
        }
        if !(fov.is_finite() && (1.0..=179.0).contains(&fov)) {
            return Err(InputError::field(
                "fov",
                "must be between 1° and 179°: the view is a cone narrower than a half-space",
            ));
        }
        Ok(Camera {
            eye,
            look,
            up,
            near,
            far,
            fov,
        })
    }
}

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// The camera's z axis.
        Hz => "h_z = -look / |look|                 -- the camera looks along -h_z",
        /// Its x axis.
        Hx => "h_x = (up × h_z) / |up × h_z|         -- = -(up × look) / |up × look|",
        /// Its y axis.
        Hy => "h_y = h_z × h_x                       -- the script prints up / |up|",
        /// The translation.
        Translate => "M_T = T(-eye)                  -- the script prints a -1 at row 3, column 3",
        /// The rotation.
        Rotate => "M_R = the rows h_x, h_y, h_z",
        /// One entry of M_R · M_T.
        Entry => "  (M_R · M_T)[i][j] = row i of M_R · column j of M_T",
        /// The right-handed camera.
        Camera => "M_k = M_R · M_T                      -- translate first, then turn",
        /// The flip.
        Flip => "M_LR = diag(1, 1, -1, 1)             -- to the left-handed camera: look along +z",
        /// The whole transformation.
        Full => "M = M_LR · M_R · M_T                 -- the script prints M_LR · M_T · M_R",
        /// A point: the eye to the origin.
        PointT => "for each P = (x, y, z, 1):  P_T = M_T · P",
        /// A point: turned.
        PointR => "  P_R = M_R · P_T",
        /// A point: flipped.
        PointLr => "  P_c = M_LR · P_R = M · P        -- the script applies M_RL to P itself",
        /// A point: the pinhole.
        Pinhole => "  (x_p, y_p) = (x_c·d / z_c, y_c·d / z_c), W = z_c / d, d = 1",
        /// Back to right-handed.
        NormFlip => "N_1 = M_LR                       -- back to looking along -z, as chapter 5 does",
        /// The sides to 45°.
        NormScale => "N_2 = S(1/tan(fov/2), 1/tan(fov/2), 1)   -- the sides to x = ±z, y = ±z",
        /// The far plane to z = -1.
        NormFar => "N_3 = S(1/far, 1/far, 1/far)     -- far to z = -1, near to z_min = -near/far",
        /// The product.
        Normalize => "N = N_3 · N_2 · N_1",
        /// A point into the canonical volume.
        NormPoint => "for each P_c:  P_n = N · P_c      -- inside: z ≤ x, y ≤ -z, -1 ≤ z ≤ z_min",
        /// The result.
        Return => "return M and the camera coordinates",
    }
}

/// What is written for good.
pub type Written = crate::transform::Written<4, [f64; 3]>;

/// The values known after a line.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ViewState {
    /// The camera as given.
    pub camera: Option<Camera>,
    /// h_z, h_x, h_y as far as known.
    pub h: [Option<DVec3>; 3],
    /// M_T, M_R as far as known.
    pub mt: Option<Matrix<4>>,
    /// M_R.
    pub mr: Option<Matrix<4>>,
    /// M_R · M_T being formed.
    pub partial: Option<PartialProduct<4>>,
    /// M_k = M_R · M_T.
    pub mk: Option<Matrix<4>>,
    /// M_LR, once used.
    pub mlr: Option<Matrix<4>>,
    /// M.
    pub m: Option<Matrix<4>>,
    /// The points.
    pub points: Vec<DVec3>,
    /// The point being followed.
    pub current: Option<usize>,
    /// Its stages: P, P_T, P_R, P_c as far as known.
    pub stages: Vec<[f64; 4]>,
    /// Camera coordinates of the points done.
    pub camera_points: Vec<DVec3>,
    /// Their pinhole images (none behind the eye).
    pub pinholes: Vec<Option<DVec2>>,
    /// N_1, N_2, N_3 as far as known.
    pub normalizing: [Option<Matrix<4>>; 3],
    /// The near top-right corner of the view volume through N_1, N_2, N_3.
    pub followed: Vec<[f64; 4]>,
    /// N.
    pub n: Option<Matrix<4>>,
    /// The points in the canonical volume.
    pub normalized: Vec<DVec3>,
}

/// The camera's axes h_z, h_x, h_y.
pub fn camera_axes(look: DVec3, up: DVec3) -> [DVec3; 3] {
    let hz = -look / look.length();
    let c = cross(up, hz);
    let hx = c / c.length();
    [hz, hx, cross(hz, hx)]
}

/// The rotation M_R with the rows h_x, h_y, h_z.
fn rotation(hx: DVec3, hy: DVec3, hz: DVec3) -> Matrix<4> {
    let row = |h: DVec3| [h.x, h.y, h.z, 0.0];
    Matrix([row(hx), row(hy), row(hz), [0.0, 0.0, 0.0, 1.0]])
}

/// M = M_LR · M_R · M_T: world to the left-handed camera.
pub fn view_matrix(eye: DVec3, look: DVec3, up: DVec3) -> Matrix<4> {
    let [hz, hx, hy] = camera_axes(look, up);
    flip_z().mul(&rotation(hx, hy, hz)).mul(&translation(-eye))
}

/// The three normalizing matrices N_1, N_2, N_3, from the left-handed camera to the canonical
/// perspective volume.
pub fn normalizing_factors(far: f64, fov: f64) -> [Matrix<4>; 3] {
    let cot = 1.0 / (fov / 2.0).to_radians().tan();
    [
        flip_z(),
        scaling(DVec3::new(cot, cot, 1.0)),
        scaling(DVec3::splat(1.0 / far)),
    ]
}

/// N = N_3 · N_2 · N_1 (the near plane needs no matrix: it lands on z_min = -near/far).
pub fn normalizing(far: f64, fov: f64) -> Matrix<4> {
    let [n1, n2, n3] = normalizing_factors(far, fov);
    n3.mul(&n2).mul(&n1)
}

/// Records the transformation line by line.
pub fn run(camera: Camera, points: &[[f64; 3]]) -> TraceStepper<ViewState> {
    let mut st = ViewState {
        camera: Some(camera),
        points: points.iter().map(|p| DVec3::from_array(*p)).collect(),
        ..ViewState::default()
    };
    let mut rec = Recorder::new(
        format!(
            "Camera at {} looking along {}, up {}: {} points to camera coordinates.",
            vector_text(camera.eye),
            vector_text(camera.look),
            vector_text(camera.up),
            st.points.len()
        ),
        &st,
    );
    axis_steps(&mut rec, &mut st, camera);
    point_steps(&mut rec, &mut st);
    normalizing_steps(&mut rec, &mut st, camera);
    st.current = None;
    st.stages.clear();
    rec.write(
        Line::Return,
        Milestone::Phase,
        "Done: the points in camera coordinates (the eye at the origin, looking along +z).",
        &st,
        Vec::new(),
    );
    rec.finish()
}

/// The camera's axes and the matrices.
fn axis_steps(rec: &mut Recorder<ViewState>, st: &mut ViewState, c: Camera) {
    let [hz, hx, hy] = camera_axes(c.look, c.up);
    st.h[0] = Some(hz);
    rec.line(
        Line::Hz,
        format!(
            "|look| = {}: h_z = -{} / {} = {}, pointing from the scene back to the eye.",
            num(c.look.length()),
            vector_text(c.look),
            num(c.look.length()),
            vector_text(hz)
        ),
        st,
    );
    let cx = cross(c.up, hz);
    st.h[1] = Some(hx);
    rec.line(
        Line::Hx,
        format!(
            "up × h_z = {}, of length {}: h_x = {}, perpendicular to both.",
            cross_text(c.up, hz),
            num(cx.length()),
            vector_text(hx)
        ),
        st,
    );
    st.h[2] = Some(hy);
    let up = c.up / c.up.length();
    let tilt = if (hy - up).length() < 1e-9 {
        "it equals up / |up|, because up is perpendicular to look".to_owned()
    } else {
        format!(
            "up / |up| = {} would not do: its dot product with h_z is {}, not 0",
            vector_text(up),
            num(clean(dot(up, hz)))
        )
    };
    rec.line(
        Line::Hy,
        format!("h_y = h_z × h_x = {}: {tilt}.", cross_text(hz, hx)),
        st,
    );
    matrix_steps(rec, st, c, [hz, hx, hy]);
}

/// M_T, M_R, their product entry by entry, M_LR and M.
fn matrix_steps(
    rec: &mut Recorder<ViewState>,
    st: &mut ViewState,
    c: Camera,
    [hz, hx, hy]: [DVec3; 3],
) {
    let mt = translation(-c.eye);
    st.mt = Some(mt);
    rec.line(
        Line::Translate,
        format!(
            "M_T = T{}: the eye {} goes to the origin.",
            vector_text(-c.eye),
            vector_text(c.eye)
        ),
        st,
    );
    let mr = rotation(hx, hy, hz);
    st.mr = Some(mr);
    rec.line(
        Line::Rotate,
        "M_R has the rows h_x, h_y, h_z: it takes h_x to x, h_y to y, h_z to z (its rows are orthonormal, so it is a rotation).",
        st,
    );
    st.partial = Some(PartialProduct::new(mr, mt));
    for i in 0..4 {
        for j in 0..4 {
            let sum = st
                .partial
                .as_mut()
                .map(|partial| partial.compute(i, j))
                .unwrap_or_default();
            rec.line(
                Line::Entry,
                format!(
                    "Entry ({}, {}): row {} of M_R times column {} of M_T: {sum}.",
                    i + 1,
                    j + 1,
                    i + 1,
                    j + 1
                ),
                st,
            );
        }
    }
    st.partial = None;
    let mk = mr.mul(&mt);
    st.mk = Some(mk);
    rec.line(
        Line::Camera,
        format!(
            "M_k = M_R · M_T: the last column is -(h_x·eye, h_y·eye, h_z·eye) = ({}, {}, {}), the eye seen from the turned axes.",
            num(clean(mk.0[0][3])),
            num(clean(mk.0[1][3])),
            num(clean(mk.0[2][3]))
        ),
        st,
    );
    st.mlr = Some(flip_z());
    rec.line(
        Line::Flip,
        "M_LR = diag(1, 1, -1, 1) mirrors z: the right-handed camera looked along -z, the left-handed one looks along +z.",
        st,
    );
    let m = flip_z().mul(&mk);
    st.m = Some(m);
    rec.write(
        Line::Full,
        Milestone::Write,
        "M = M_LR · M_k: row 3 changes sign, the rest stays.",
        st,
        vec![Written::Matrix(m)],
    );
}

/// Each point through M_T, M_R, M_LR and the pinhole.
fn point_steps(rec: &mut Recorder<ViewState>, st: &mut ViewState) {
    let (Some(mt), Some(mr), Some(mlr)) = (st.mt, st.mr, st.mlr) else {
        return;
    };
    let t = st.half_window();
    for index in 0..st.points.len() {
        let p = st.points[index];
        let name = point_name(index);
        st.current = Some(index);
        let start = [p.x, p.y, p.z, 1.0];
        let pt = mt.apply(start);
        st.stages = vec![start, pt];
        rec.line(
            Line::PointT,
            format!(
                "{name}_T = M_T · {} = {}: the eye is the origin now.",
                homogeneous(start),
                homogeneous(pt)
            ),
            st,
        );
        let pr = mr.apply(pt);
        st.stages.push(pr);
        rec.line(
            Line::PointR,
            format!(
                "{name}_R = M_R · {name}_T = {}: its coordinates along h_x, h_y, h_z; the right-handed camera sees it at z = {}.",
                homogeneous(pr),
                num(clean(pr[2]))
            ),
            st,
        );
        let pc = mlr.apply(pr);
        st.stages.push(pc);
        let camera = DVec3::new(clean(pc[0]), clean(pc[1]), clean(pc[2]));
        st.camera_points.push(camera);
        rec.write(
            Line::PointLr,
            Milestone::Write,
            format!(
                "{name}_c = M_LR · {name}_R = {}, W = {}: depth z_c = {}.",
                homogeneous(pc),
                num(clean(pc[3])),
                num(camera.z)
            ),
            st,
            vec![Written::Point(camera.to_array())],
        );
        let pinhole =
            (camera.z > 1e-12).then(|| DVec2::new(camera.x / camera.z, camera.y / camera.z));
        st.pinholes.push(pinhole);
        let narration = match pinhole {
            Some(q) => format!(
                "W = z_c / d = {}: (x_p, y_p) = ({} / W, {} / W) = ({}, {}), {}.",
                num(camera.z),
                num(camera.x),
                num(camera.y),
                num(clean(q.x)),
                num(clean(q.y)),
                if q.abs().max_element() <= t {
                    "inside the window: the camera sees it"
                } else {
                    "outside the window ±tan(fov/2): out of view"
                }
            ),
            None => format!(
                "z_c = {} ≤ 0: {name} lies behind the eye (or beside it), so there is no image.",
                num(camera.z)
            ),
        };
        rec.line(Line::Pinhole, narration, st);
    }
}

/// The normalizing transformation into the canonical perspective volume.
fn normalizing_steps(rec: &mut Recorder<ViewState>, st: &mut ViewState, c: Camera) {
    st.current = None;
    st.stages.clear();
    let [n1, n2, n3] = normalizing_factors(c.far, c.fov);
    let t = st.half_window();
    let corner = [c.near * t, c.near * t, c.near, 1.0];
    st.normalizing[0] = Some(n1);
    st.followed = vec![corner, n1.apply(corner)];
    rec.line(
        Line::NormFlip,
        format!(
            "N_1 = M_LR: the near top-right corner {} becomes {}, W = 1; the volume lies along -z again.",
            homogeneous(corner),
            homogeneous(st.followed[1])
        ),
        st,
    );
    st.normalizing[1] = Some(n2);
    st.followed.push(n2.apply(st.followed[1]));
    rec.line(
        Line::NormScale,
        format!(
            "tan({}°/2) = {}: N_2 scales x and y by {}, so the sides become x = ±z, y = ±z; the corner is {}.",
            num(c.fov),
            num(t),
            num(1.0 / t),
            homogeneous(st.followed[2])
        ),
        st,
    );
    st.normalizing[2] = Some(n3);
    st.followed.push(n3.apply(st.followed[2]));
    let zmin = -c.near / c.far;
    rec.line(
        Line::NormFar,
        format!(
            "N_3 scales by 1/far = {}: the far plane lands on z = -1, the near one on z_min = -{} / {} = {}; the corner is {} = (-z_min, -z_min, z_min), W = 1.",
            num(1.0 / c.far),
            num(c.near),
            num(c.far),
            num(zmin),
            homogeneous(st.followed[3])
        ),
        st,
    );
    let n = n3.mul(&n2).mul(&n1);
    st.n = Some(n);
    rec.line(
        Line::Normalize,
        "N = N_3 · N_2 · N_1 is affine (W stays 1): the view volume's 8 corners go to the canonical volume's 8 corners.",
        st,
    );
    let volume = ViewVolume {
        volume: Volume::Perspective,
        front: zmin,
    };
    for index in 0..st.camera_points.len() {
        let p = st.camera_points[index];
        let h = apply(&n, p, 1.0);
        let q = DVec3::new(clean(h[0]), clean(h[1]), clean(h[2]));
        st.normalized.push(q);
        rec.line(
            Line::NormPoint,
            format!(
                "{}_n = N · {} = {}: {}.",
                point_name(index),
                homogeneous([p.x, p.y, p.z, 1.0]),
                homogeneous(h),
                if volume.contains(q) {
                    "inside the canonical volume"
                } else {
                    "outside: clipping (chapter 5) removes it"
                }
            ),
            st,
        );
    }
}

impl AlgorithmSpec for View {
    type Input = ViewInput;
    type Stepper = TraceStepper<ViewState>;

    const META: Meta = Meta {
        id: "projection.view",
        title: "Viewing transformation",
        section: "4.2.4",
        chapter: crate::chapters::PROJECTIONS,
    };

    fn example_input() -> ViewInput {
        presets::worked_example()
    }

    fn presets() -> Vec<(&'static str, ViewInput)> {
        vec![
            ("looking down -z", presets::down_z()),
            ("worked example", presets::worked_example()),
            ("up oblique to look", presets::tilted_up()),
            ("eye above the scene", presets::above()),
        ]
    }

    fn listing(_input: &ViewInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &ViewInput) -> Result<Self::Stepper, InputError> {
        let camera = input.validated()?;
        Ok(run(camera, &input.points))
    }

    fn output(input: &ViewInput, items: &[Written]) -> Value {
        Written::output(items, input.points.len(), "points")
    }
}

/// The presets.
pub mod presets {
    use super::ViewInput;

    /// The camera the script starts from: at the origin, looking down -z, y up.
    pub fn down_z() -> ViewInput {
        ViewInput {
            eye: [0.0, 0.0, 0.0],
            look: [0.0, 0.0, -1.0],
            up: [0.0, 1.0, 0.0],
            points: vec![[1.0, 1.0, -5.0], [-2.0, 0.5, -3.0], [0.0, -1.0, -8.0]],
            near: None,
            far: None,
            fov: None,
        }
    }

    /// The errata's worked example: eye (3, 1, 4), look (1, -0.3, -2), up (0.2, 1, 0.1).
    pub fn worked_example() -> ViewInput {
        ViewInput {
            eye: [3.0, 1.0, 4.0],
            look: [1.0, -0.3, -2.0],
            up: [0.2, 1.0, 0.1],
            points: vec![[4.0, 0.7, 2.0], [5.0, 0.0, 0.0], [2.0, 2.0, 0.0]],
            near: None,
            far: Some(6.0),
            fov: None,
        }
    }

    /// Looking down at a slant with up = y: h_y leans back from up.
    pub fn tilted_up() -> ViewInput {
        ViewInput {
            eye: [0.0, 3.0, 6.0],
            look: [0.0, -0.5, -1.0],
            up: [0.0, 1.0, 0.0],
            points: vec![
                [-1.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [1.0, 2.0, 0.0],
                [-1.0, 2.0, 0.0],
            ],
            near: None,
            far: None,
            fov: Some(50.0),
        }
    }

    /// A top view: the eye above the ground looking straight down, up along -z.
    pub fn above() -> ViewInput {
        ViewInput {
            eye: [0.0, 8.0, 0.0],
            look: [0.0, -1.0, 0.0],
            up: [0.0, 0.0, -1.0],
            points: vec![
                [-2.0, 0.0, -2.0],
                [2.0, 0.0, -2.0],
                [2.0, 0.0, 2.0],
                [-2.0, 0.0, 2.0],
                [0.0, 1.0, 0.0],
            ],
            near: Some(2.0),
            far: Some(12.0),
            fov: None,
        }
    }
}

mod scene;
#[cfg(test)]
mod tests;
