//! The two canonical view volumes of script 5.4 and what the 3D line clippers share: the input, the
//! six planes with their outward normals, the 6-bit outcode, the parametric test `CLIPt`, the output
//! and the picture of a volume in space.
//!
//! Coordinates are the script's eye coordinates: x to the right, y up, the eye at the origin looking
//! along -z.
//!
//! - The **parallel** volume is the box `-1 <= x <= 1`, `-1 <= y <= 1`, `-1 <= z <= 0`.
//! - The **perspective** volume is the cut-off pyramid `z <= x <= -z`, `z <= y <= -z`,
//!   `-1 <= z <= zmin` with `-1 < zmin < 0`: its apex is the eye, its front (near) face lies on
//!   `z = zmin`, its back (far) face on `z = -1`.
//!
//! Every plane is stored as `N . P = d` with `N` its outward normal: a point is inside the plane's
//! half-space when `N . P <= d` and outside when `N . P > d`, so a point on a face is inside. The
//! outcode has one bit per plane, set when the point is strictly outside it, in the script's order
//! top, bottom, right, left, back, front; it is written with the top bit first (`100100` is above
//! and to the left).

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::edit::{Choice, Editor, Field, Number};
use stepwise_core::{DVec3, Edit, InputError, Orbit, Role, Scene, Shape3};

use super::{check_coordinate, check_point3, num};

/// Which canonical view volume a 3D clipper clips against.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Volume {
    /// The box `-1 <= x, y <= 1`, `-1 <= z <= 0` of the parallel projection.
    Parallel,
    /// The pyramid `z <= x, y <= -z`, `-1 <= z <= zmin` of the perspective projection.
    Perspective,
}

/// The input of the 3D line clippers (Cohen-Sutherland 3D, Liang-Barsky 3D): a segment in eye
/// coordinates and the volume to clip it against.
///
/// As JSON: `{"volume": "parallel" | "perspective", "zmin": z, "from": [x, y, z], "to": [x, y, z]}`.
/// `zmin` is required for the perspective volume (`-1 < zmin < 0`) and ignored for the parallel one.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Line3ClipInput {
    /// The volume.
    pub volume: Volume,
    /// The front plane `z = zmin` of the perspective volume.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub zmin: Option<f64>,
    /// Start of the segment.
    pub from: [f64; 3],
    /// End of the segment.
    pub to: [f64; 3],
}

impl Choice for Volume {
    const OPTIONS: &'static [(Self, &'static str)] = &[
        (Self::Parallel, "parallel box"),
        (Self::Perspective, "perspective pyramid"),
    ];
}

/// 3D coordinates in the fields: the volumes span [-1, 1], so hundredths.
pub const COORDINATE_3D: Number = Number::range(-super::CLIP_BOUND, super::CLIP_BOUND).speed(0.01);

/// The near plane of the perspective volume: strictly between -1 and 0.
pub const ZMIN: Number = Number::range(-0.99, -0.01).speed(0.005);

impl Edit for Line3ClipInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.choose(
            &Field::new("volume", "volume").key("vol").or_first(),
            &mut self.volume,
        );
        e.option(
            &Field::new("zmin", "zmin (near plane)"),
            &mut self.zmin,
            || -0.25,
            |e, field, zmin| e.real(field, zmin, &ZMIN),
        );
        e.reals(&Field::new("from", "P0"), &mut self.from, &COORDINATE_3D);
        e.reals(&Field::new("to", "P1"), &mut self.to, &COORDINATE_3D);
    }
}

/// The presets of the 3D clippers.
pub fn input_presets() -> Vec<(&'static str, Line3ClipInput)> {
    vec![
        ("through the pyramid", presets::perspective_crossing()),
        ("through the box", presets::parallel_crossing()),
        ("bottom plane y = z", presets::perspective_bottom()),
        ("misses", presets::perspective_miss()),
    ]
}

impl Line3ClipInput {
    /// The validated view volume, naming `zmin` when the perspective volume lacks a usable one.
    pub fn view_volume(&self) -> Result<ViewVolume, InputError> {
        match self.volume {
            Volume::Parallel => Ok(ViewVolume::parallel()),
            Volume::Perspective => {
                let zmin = self.zmin.ok_or_else(|| {
                    InputError::field(
                        "zmin",
                        "is missing: the perspective volume needs its front plane z = zmin, with -1 < zmin < 0",
                    )
                })?;
                ViewVolume::perspective(zmin)
            }
        }
    }

    /// The segment's endpoints, checked.
    pub fn endpoints(&self) -> Result<(DVec3, DVec3), InputError> {
        Ok((
            check_point3("from", self.from)?,
            check_point3("to", self.to)?,
        ))
    }
}

/// Checks the front plane of the perspective volume: a finite number strictly between -1 and 0.
pub(crate) fn check_zmin(zmin: f64) -> Result<f64, InputError> {
    check_coordinate("zmin", zmin)?;
    if zmin <= -1.0 || zmin >= 0.0 {
        return Err(InputError::field(
            "zmin",
            format!(
                "{} is not between -1 and 0: the front plane z = zmin must lie strictly between the eye (z = 0) and the back plane (z = -1)",
                num(zmin)
            ),
        ));
    }
    Ok(zmin)
}

/// The six bounding planes, in the order of the outcode's bits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PlaneName {
    /// `y = 1` (parallel) or `y = -z` (perspective); outside above.
    Top,
    /// `y = -1` or `y = z`; outside below.
    Bottom,
    /// `x = 1` or `x = -z`; outside to the right.
    Right,
    /// `x = -1` or `x = z`; outside to the left.
    Left,
    /// The far plane `z = -1`; outside behind it.
    Back,
    /// The near plane `z = 0` or `z = zmin`; outside in front of it (toward the eye).
    Front,
}

impl PlaneName {
    /// The planes in the order of the outcode's bits (first bit first).
    pub const OUTCODE_ORDER: [Self; 6] = [
        Self::Top,
        Self::Bottom,
        Self::Right,
        Self::Left,
        Self::Back,
        Self::Front,
    ];

    /// The planes in the order the script's `Clip3D` calls `CLIPt`.
    pub const CLIP3D_ORDER: [Self; 6] = [
        Self::Right,
        Self::Left,
        Self::Bottom,
        Self::Top,
        Self::Front,
        Self::Back,
    ];

    /// The plane's name as the panels show it.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Top => "top",
            Self::Bottom => "bottom",
            Self::Right => "right",
            Self::Left => "left",
            Self::Back => "back",
            Self::Front => "front",
        }
    }

    /// The plane's position in the outcode, 0 for the first (top) bit.
    pub const fn index(self) -> usize {
        match self {
            Self::Top => 0,
            Self::Bottom => 1,
            Self::Right => 2,
            Self::Left => 3,
            Self::Back => 4,
            Self::Front => 5,
        }
    }

    /// The plane's bit in an [`Outcode`] (`0b100000` for top, `0b000001` for front).
    pub const fn bit(self) -> u8 {
        1 << (5 - self.index())
    }
}

/// A 6-bit outcode, the first (top) bit as the highest.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Outcode(pub u8);

impl Outcode {
    /// Whether the code has the plane's bit.
    pub const fn has(self, plane: PlaneName) -> bool {
        self.0 & plane.bit() != 0
    }

    /// Whether no bit is set (the point is inside the volume).
    pub const fn is_zero(self) -> bool {
        self.0 == 0
    }

    /// The bitwise AND.
    #[must_use]
    pub const fn and(self, other: Self) -> Self {
        Self(self.0 & other.0)
    }

    /// The bitwise OR.
    #[must_use]
    pub const fn or(self, other: Self) -> Self {
        Self(self.0 | other.0)
    }

    /// The first set bit in the order top, bottom, right, left, back, front.
    pub fn first(self) -> Option<PlaneName> {
        PlaneName::OUTCODE_ORDER
            .into_iter()
            .find(|plane| self.has(*plane))
    }

    /// The six bits, first bit first (`100100`).
    pub fn bits(self) -> String {
        PlaneName::OUTCODE_ORDER
            .iter()
            .map(|plane| if self.has(*plane) { '1' } else { '0' })
            .collect()
    }

    /// The bits with the planes they name: `100100 (top, left)`, or `000000 (inside)`.
    pub fn spelled(self) -> String {
        let names: Vec<&str> = PlaneName::OUTCODE_ORDER
            .iter()
            .filter(|plane| self.has(**plane))
            .map(|plane| plane.name())
            .collect();
        if names.is_empty() {
            format!("{} (inside)", self.bits())
        } else {
            format!("{} ({})", self.bits(), names.join(", "))
        }
    }
}

/// One bounding plane `N . P = d` of a view volume.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plane {
    /// Which plane.
    pub name: PlaneName,
    /// The outward normal `N` (not normalised: the script's `(0, 1, 1)` for `y = -z`).
    pub normal: DVec3,
    /// `d`: the plane is `N . P = d`, its inside `N . P <= d`.
    pub offset: f64,
    /// The volume the plane bounds.
    pub volume: Volume,
}

impl Plane {
    /// `N . P - d`: positive outside, zero on the plane, negative inside. For a segment's start this
    /// is `N . (P0 - PE)`, the numerator `num` of `CLIPt`.
    pub fn excess(&self, p: DVec3) -> f64 {
        self.normal.dot(p) - self.offset
    }

    /// Whether `p` lies strictly outside (its outcode bit).
    pub fn outside(&self, p: DVec3) -> bool {
        self.excess(p) > 0.0
    }

    /// The plane's equation: `y = 1`, `x = -z`, `z = -0.25`.
    pub fn equation(&self) -> String {
        let text = match (self.volume, self.name) {
            (Volume::Parallel, PlaneName::Top) => "y = 1",
            (Volume::Parallel, PlaneName::Bottom) => "y = -1",
            (Volume::Parallel, PlaneName::Right) => "x = 1",
            (Volume::Parallel, PlaneName::Left) => "x = -1",
            (Volume::Parallel, PlaneName::Front) => "z = 0",
            (Volume::Perspective, PlaneName::Top) => "y = -z",
            (Volume::Perspective, PlaneName::Bottom) => "y = z",
            (Volume::Perspective, PlaneName::Right) => "x = -z",
            (Volume::Perspective, PlaneName::Left) => "x = z",
            (Volume::Perspective, PlaneName::Front) => {
                return format!("z = zmin = {}", num(self.offset));
            }
            (_, PlaneName::Back) => "z = -1",
        };
        text.to_owned()
    }

    /// The half-space outside the plane, as the outcode's bit means it: `y > 1`, `x < z`.
    pub fn outside_text(&self) -> String {
        let text = match (self.volume, self.name) {
            (Volume::Parallel, PlaneName::Top) => "y > 1",
            (Volume::Parallel, PlaneName::Bottom) => "y < -1",
            (Volume::Parallel, PlaneName::Right) => "x > 1",
            (Volume::Parallel, PlaneName::Left) => "x < -1",
            (Volume::Parallel, PlaneName::Front) => "z > 0",
            (Volume::Perspective, PlaneName::Top) => "y > -z",
            (Volume::Perspective, PlaneName::Bottom) => "y < z",
            (Volume::Perspective, PlaneName::Right) => "x > -z",
            (Volume::Perspective, PlaneName::Left) => "x < z",
            (Volume::Perspective, PlaneName::Front) => "z > zmin",
            (_, PlaneName::Back) => "z < -1",
        };
        text.to_owned()
    }

    /// Where the line `P0 + t (P1 - P0)` meets the plane, solved for t in the endpoints'
    /// coordinates (for `y = z`: `t = (z0 - y0) / ((y1 - y0) - (z1 - z0))`).
    pub fn t_formula(&self) -> &'static str {
        match (self.volume, self.name) {
            (Volume::Parallel, PlaneName::Top) => "t = (1 - y0) / (y1 - y0)",
            (Volume::Parallel, PlaneName::Bottom) => "t = (-1 - y0) / (y1 - y0)",
            (Volume::Parallel, PlaneName::Right) => "t = (1 - x0) / (x1 - x0)",
            (Volume::Parallel, PlaneName::Left) => "t = (-1 - x0) / (x1 - x0)",
            (Volume::Parallel, PlaneName::Front) => "t = -z0 / (z1 - z0)",
            (Volume::Perspective, PlaneName::Top) => "t = -(y0 + z0) / ((y1 - y0) + (z1 - z0))",
            (Volume::Perspective, PlaneName::Bottom) => "t = (z0 - y0) / ((y1 - y0) - (z1 - z0))",
            (Volume::Perspective, PlaneName::Right) => "t = -(x0 + z0) / ((x1 - x0) + (z1 - z0))",
            (Volume::Perspective, PlaneName::Left) => "t = (z0 - x0) / ((x1 - x0) - (z1 - z0))",
            (Volume::Perspective, PlaneName::Front) => "t = (zmin - z0) / (z1 - z0)",
            (_, PlaneName::Back) => "t = (-1 - z0) / (z1 - z0)",
        }
    }

    /// The parameter where the line through `p0` and `p1` meets the plane, `None` when it runs
    /// parallel to it: `N . (P0 - PE) / (-N . D)`.
    pub fn t(&self, p0: DVec3, p1: DVec3) -> Option<f64> {
        let denom = -self.normal.dot(p1 - p0);
        (denom != 0.0).then(|| self.excess(p0) / denom)
    }

    /// The normal as the panels show it: `(0, 1, 1)`.
    pub fn normal_text(&self) -> String {
        super::point3_text(self.normal)
    }

    /// Two coordinates that parametrise the plane (x and z for top and bottom, y and z for right and
    /// left, x and y for back and front): the plane patches drawn in the scene are rectangles in
    /// them.
    fn chart_coordinates(&self, p: DVec3) -> [f64; 2] {
        match self.name {
            PlaneName::Top | PlaneName::Bottom => [p.x, p.z],
            PlaneName::Right | PlaneName::Left => [p.y, p.z],
            PlaneName::Back | PlaneName::Front => [p.x, p.y],
        }
    }

    /// The point of the plane with chart coordinates `(a, b)`: the remaining coordinate solved from
    /// `N . P = d` (its normal component is 1 or -1).
    fn chart_point(&self, a: f64, b: f64) -> DVec3 {
        let (n, d) = (self.normal, self.offset);
        match self.name {
            PlaneName::Top | PlaneName::Bottom => DVec3::new(a, (d - n.x * a - n.z * b) / n.y, b),
            PlaneName::Right | PlaneName::Left => DVec3::new((d - n.y * a - n.z * b) / n.x, a, b),
            PlaneName::Back | PlaneName::Front => DVec3::new(a, b, (d - n.x * a - n.y * b) / n.z),
        }
    }
}

/// A validated view volume: the parallel box, or the perspective pyramid with its front plane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViewVolume {
    /// Which volume.
    pub volume: Volume,
    /// The z of the front plane: 0 for the box, `zmin` for the pyramid.
    pub front: f64,
}

impl ViewVolume {
    /// The box of the parallel projection.
    pub const fn parallel() -> Self {
        Self {
            volume: Volume::Parallel,
            front: 0.0,
        }
    }

    /// The pyramid of the perspective projection, cut at `z = zmin` (checked: `-1 < zmin < 0`).
    pub fn perspective(zmin: f64) -> Result<Self, InputError> {
        Ok(Self {
            volume: Volume::Perspective,
            front: check_zmin(zmin)?,
        })
    }

    /// The plane with this name.
    pub fn plane(&self, name: PlaneName) -> Plane {
        let (normal, offset) = match (self.volume, name) {
            (Volume::Parallel, PlaneName::Top) => (DVec3::Y, 1.0),
            (Volume::Parallel, PlaneName::Bottom) => (DVec3::NEG_Y, 1.0),
            (Volume::Parallel, PlaneName::Right) => (DVec3::X, 1.0),
            (Volume::Parallel, PlaneName::Left) => (DVec3::NEG_X, 1.0),
            (Volume::Perspective, PlaneName::Top) => (DVec3::new(0.0, 1.0, 1.0), 0.0),
            (Volume::Perspective, PlaneName::Bottom) => (DVec3::new(0.0, -1.0, 1.0), 0.0),
            (Volume::Perspective, PlaneName::Right) => (DVec3::new(1.0, 0.0, 1.0), 0.0),
            (Volume::Perspective, PlaneName::Left) => (DVec3::new(-1.0, 0.0, 1.0), 0.0),
            (_, PlaneName::Back) => (DVec3::NEG_Z, 1.0),
            (_, PlaneName::Front) => (DVec3::Z, self.front),
        };
        Plane {
            name,
            normal,
            offset,
            volume: self.volume,
        }
    }

    /// The six planes in the order of the outcode's bits.
    pub fn planes(&self) -> [Plane; 6] {
        PlaneName::OUTCODE_ORDER.map(|name| self.plane(name))
    }

    /// The outcode of a point: one bit per plane it lies strictly outside.
    pub fn outcode(&self, p: DVec3) -> Outcode {
        Outcode(
            self.planes()
                .iter()
                .filter(|plane| plane.outside(p))
                .fold(0, |code, plane| code | plane.name.bit()),
        )
    }

    /// Whether a point lies in the closed volume.
    pub fn contains(&self, p: DVec3) -> bool {
        self.outcode(p).is_zero()
    }

    /// The volume's name with its extent: `parallel box -1 <= x, y <= 1, -1 <= z <= 0`.
    pub fn describe(&self) -> String {
        match self.volume {
            Volume::Parallel => "the parallel box -1 <= x, y <= 1, -1 <= z <= 0".to_owned(),
            Volume::Perspective => format!(
                "the perspective pyramid z <= x, y <= -z, -1 <= z <= zmin = {}",
                num(self.front)
            ),
        }
    }

    /// A corner: `sx`, `sy` pick the side (+1 right / top, -1 left / bottom), `front` the face.
    pub fn corner(&self, sx: f64, sy: f64, front: bool) -> DVec3 {
        let z = if front { self.front } else { -1.0 };
        match self.volume {
            Volume::Parallel => DVec3::new(sx, sy, z),
            Volume::Perspective => DVec3::new(-sx * z, -sy * z, z),
        }
    }

    /// The four corners of the face on a plane, in order around the face.
    pub fn face(&self, name: PlaneName) -> [DVec3; 4] {
        let c = |sx: f64, sy: f64, front: bool| self.corner(sx, sy, front);
        match name {
            PlaneName::Top => [
                c(-1.0, 1.0, true),
                c(1.0, 1.0, true),
                c(1.0, 1.0, false),
                c(-1.0, 1.0, false),
            ],
            PlaneName::Bottom => [
                c(-1.0, -1.0, true),
                c(1.0, -1.0, true),
                c(1.0, -1.0, false),
                c(-1.0, -1.0, false),
            ],
            PlaneName::Right => [
                c(1.0, -1.0, true),
                c(1.0, 1.0, true),
                c(1.0, 1.0, false),
                c(1.0, -1.0, false),
            ],
            PlaneName::Left => [
                c(-1.0, -1.0, true),
                c(-1.0, 1.0, true),
                c(-1.0, 1.0, false),
                c(-1.0, -1.0, false),
            ],
            PlaneName::Back | PlaneName::Front => {
                let front = name == PlaneName::Front;
                [
                    c(-1.0, -1.0, front),
                    c(1.0, -1.0, front),
                    c(1.0, 1.0, front),
                    c(-1.0, 1.0, front),
                ]
            }
        }
    }
}

/// Whether a `CLIPt` call found an entering point, a leaving point, or a line parallel to the plane.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Cut {
    /// `denom > 0`: the line enters the half-space at t (a potential entering point PE).
    Enter,
    /// `denom < 0`: the line leaves at t (a potential leaving point PL).
    Leave,
    /// `denom = 0`: the line runs parallel to the plane.
    Parallel,
}

impl Cut {
    /// `PE`, `PL` or `parallel`.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Enter => "PE",
            Self::Leave => "PL",
            Self::Parallel => "parallel",
        }
    }
}

/// What one `CLIPt` call did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClipCall {
    /// `denom = -N . D`.
    pub denom: f64,
    /// `num = N . (P0 - PE)`.
    pub num: f64,
    /// `t = num / denom`, unless parallel.
    pub t: Option<f64>,
    /// The kind of cut.
    pub cut: Cut,
    /// `false` when the call rejects the segment.
    pub accept: bool,
    /// `tE` after the call.
    pub t_enter: f64,
    /// `tL` after the call.
    pub t_leave: f64,
    /// Whether the call moved `tE` or `tL`.
    pub moved: bool,
}

/// The script's `CLIPt` (5.2.3): narrows `[tE, tL]` by one half-space, given `denom = -N . D` and
/// `num = N . (P0 - PE)`; rejects when the interval becomes empty or the line runs parallel outside.
pub fn clip_t(denom: f64, num: f64, t_enter: f64, t_leave: f64) -> ClipCall {
    // Adding 0 turns a negative zero into 0, which the panels would show as `-0`.
    let (denom, num) = (denom + 0.0, num + 0.0);
    let mut call = ClipCall {
        denom,
        num,
        t: None,
        cut: Cut::Parallel,
        accept: true,
        t_enter,
        t_leave,
        moved: false,
    };
    if denom > 0.0 {
        let t = num / denom + 0.0;
        call.t = Some(t);
        call.cut = Cut::Enter;
        if t > t_leave {
            call.accept = false;
        } else if t > t_enter {
            call.t_enter = t;
            call.moved = true;
        }
    } else if denom < 0.0 {
        let t = num / denom + 0.0;
        call.t = Some(t);
        call.cut = Cut::Leave;
        if t < t_enter {
            call.accept = false;
        } else if t < t_leave {
            call.t_leave = t;
            call.moved = true;
        }
    } else if num > 0.0 {
        call.accept = false;
    }
    call
}

/// The point with every negative zero made 0, so that neither the panels nor the JSON show `-0`.
pub(crate) fn tidy(p: DVec3) -> DVec3 {
    p + DVec3::ZERO
}

/// What a 3D line clipper writes once it has decided: the visible part, or nothing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Verdict3 {
    /// The clipped segment from the `from` side to the `to` side, or `None` when rejected.
    pub segment: Option<[DVec3; 2]>,
}

/// The JSON output of a 3D line clipper: `{"accepted": bool, "segment": [[x, y, z], [x, y, z]]}`,
/// both `null` until it decides.
pub(crate) fn line3_output(items: &[Verdict3]) -> Value {
    match items.last() {
        None => json!({"accepted": null, "segment": null}),
        Some(Verdict3 { segment: None }) => json!({"accepted": false, "segment": null}),
        Some(Verdict3 {
            segment: Some([a, b]),
        }) => json!({"accepted": true, "segment": [a.to_array(), b.to_array()]}),
    }
}

/// The direction the 3D clipping scenes are first seen from: from the right of the eye and a little
/// above, so that the pyramid's faces do not hide each other and the eye sits at the front.
pub(crate) const VIEW: Orbit = Orbit {
    yaw: -0.6,
    pitch: 0.35,
};

/// A scene in space showing a view volume: the axes from the eye labelled x, y, z, the volume's
/// faces faintly and its edges (for the pyramid also its sides continued to the eye, dashed).
pub(crate) fn volume_scene(volume: &ViewVolume) -> Scene {
    let mut scene = Scene::new_space(VIEW);
    let origin = DVec3::ZERO;
    for (axis, tip, label) in [
        (DVec3::X, 1.45, "x"),
        (DVec3::Y, 1.45, "y"),
        (DVec3::Z, 0.6, "z"),
    ] {
        scene.segment3(origin, axis * tip, Role::Guide, false);
        scene.push3(Shape3::Text {
            at: axis * (tip + 0.12),
            text: label.to_owned(),
            role: Role::Label,
        });
    }
    scene.segment3(origin, DVec3::new(0.0, 0.0, -1.25), Role::Grid, true);
    for name in PlaneName::OUTCODE_ORDER {
        scene.push3(Shape3::Polygon {
            points: volume.face(name).to_vec(),
            role: Role::Grid,
        });
    }
    for front in [true, false] {
        let face = volume.face(if front {
            PlaneName::Front
        } else {
            PlaneName::Back
        });
        for index in 0..4 {
            scene.segment3(face[index], face[(index + 1) % 4], Role::Ideal, false);
        }
    }
    for (sx, sy) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        let near = volume.corner(sx, sy, true);
        scene.segment3(near, volume.corner(sx, sy, false), Role::Ideal, false);
        if volume.volume == Volume::Perspective {
            scene.segment3(origin, near, Role::Grid, true);
        }
    }
    if volume.volume == Volume::Perspective {
        scene.point3(origin, "eye", Role::Guide);
    }
    scene
}

/// Draws a patch of a plane, translucent: the volume's face on it grown to take in `extra` points
/// (an intersection outside the face), with a small margin.
pub(crate) fn plane_patch(
    scene: &mut Scene,
    volume: &ViewVolume,
    name: PlaneName,
    extra: &[DVec3],
    role: Role,
) {
    let plane = volume.plane(name);
    let mut min = [f64::INFINITY; 2];
    let mut max = [f64::NEG_INFINITY; 2];
    for p in volume.face(name).iter().chain(extra) {
        let c = plane.chart_coordinates(*p);
        for axis in 0..2 {
            min[axis] = min[axis].min(c[axis]);
            max[axis] = max[axis].max(c[axis]);
        }
    }
    if !(min[0].is_finite() && min[1].is_finite() && max[0].is_finite() && max[1].is_finite()) {
        return;
    }
    let margin = 0.08 * (max[0] - min[0]).max(max[1] - min[1]);
    let (a0, a1) = (min[0] - margin, max[0] + margin);
    let (b0, b1) = (min[1] - margin, max[1] + margin);
    scene.push3(Shape3::Polygon {
        points: vec![
            plane.chart_point(a0, b0),
            plane.chart_point(a1, b0),
            plane.chart_point(a1, b1),
            plane.chart_point(a0, b1),
        ],
        role,
    });
}

/// Ready-made inputs for the 3D line clippers.
pub mod presets {
    use super::{Line3ClipInput, Volume};

    /// A segment through the perspective pyramid that leaves it through a slanted side and the
    /// front plane, with its start beyond two planes.
    pub fn perspective_crossing() -> Line3ClipInput {
        Line3ClipInput {
            volume: Volume::Perspective,
            zmin: Some(-0.25),
            from: [-1.25, 0.5, -1.25],
            to: [0.75, -0.25, 0.0],
        }
    }

    /// A segment through the parallel box, entering through the left face and leaving through the
    /// top.
    pub fn parallel_crossing() -> Line3ClipInput {
        Line3ClipInput {
            volume: Volume::Parallel,
            zmin: None,
            from: [-2.0, -0.5, -0.25],
            to: [1.0, 1.75, -0.75],
        }
    }

    /// The script's example of a slanted plane: a segment cut by the bottom plane `y = z` of the
    /// pyramid.
    pub fn perspective_bottom() -> Line3ClipInput {
        Line3ClipInput {
            volume: Volume::Perspective,
            zmin: Some(-0.5),
            from: [0.25, -1.5, -0.75],
            to: [0.0, 0.25, -0.75],
        }
    }

    /// A segment that passes beside a corner of the pyramid: no trivial rejection, yet nothing is
    /// visible.
    pub fn perspective_miss() -> Line3ClipInput {
        Line3ClipInput {
            volume: Volume::Perspective,
            zmin: Some(-0.25),
            from: [1.5, 0.25, -0.5],
            to: [0.25, 1.5, -0.5],
        }
    }
}
