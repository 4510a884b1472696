//! Back-face culling (script 7.1.1): a face of a closed polyhedron whose outward normal points away
//! from the viewer cannot be seen.
//!
//! `R` is the projection direction, from the viewer into the scene; in the script's left-handed
//! camera system the orthographic view onto the xy plane looks along +z, so `R = (0, 0, 1)` by
//! default. A face with outward normal `N` is front-facing when `N . R < 0` (its outside turns
//! towards the viewer) and back-facing when `N . R > 0`. A face with `N . R = 0` (within rounding:
//! `|N . R| <= 1e-12 |N| |R|`) is seen edge-on: it projects to a line, covers no area, and is
//! culled with the back faces.
//!
//! The steps go through the faces in input order, one step per face. The test alone decides
//! visibility for one convex solid; with several solids, or a solid that is not convex, front faces
//! can still hide each other (the `boxes` and `l_block` presets show this).

use std::rc::Rc;

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::Edit;
use stepwise_core::edit::{Editor, Field, Number};
use stepwise_core::{
    AlgorithmSpec, DVec3, InputError, Listing, Meta, Milestone, Orbit, Role, Scene, Shape3,
    StepEvent, StepInfo, Stepper, Table,
};

use super::PolygonSpec;
use super::face_name;
use super::polyhedra::{Mesh, Polyhedron, edit_solid, mesh_of};
use crate::clip::{num, point3_text, windowed_rows};

/// The registry entry.
pub struct Backface;

/// The input: the solids and the projection direction.
///
/// `{"polyhedron": "icosahedron", "direction": [0.3, 0.5, 1]}`, or your own closed polyhedra as
/// `{"faces": [{"vertices": [[x, y, z], ...]}, ...]}` with every face's normal pointing out of its
/// solid (see [`super::polyhedra`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BackfaceInput {
    /// A built-in set of solids; give this or `faces`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub polyhedron: Option<Polyhedron>,
    /// Your own closed, outward-oriented polyhedra; give this or `polyhedron`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub faces: Option<Vec<PolygonSpec>>,
    /// The projection direction R, from the viewer into the scene; `[0, 0, 1]` (the view along +z)
    /// when absent. Any non-zero length.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub direction: Option<[f64; 3]>,
}

impl Edit for BackfaceInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        edit_solid(e, &mut self.polyhedron, &mut self.faces);
        let field = Field::new("direction", "projection direction R").key("r");
        e.option(
            &field,
            &mut self.direction,
            || [0.0, 0.0, 1.0],
            |e, field, r| {
                e.reals(field, r, &Number::range(-1e3, 1e3).speed(0.02).decimals(3));
            },
        );
    }
}

/// Which way a face turns.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Facing {
    /// `N . R < 0`: towards the viewer.
    Front,
    /// `N . R > 0`: away from the viewer.
    Back,
    /// `N . R = 0`: seen edge-on (culled with the back faces).
    EdgeOn,
}

impl Facing {
    fn text(self) -> &'static str {
        match self {
            Self::Front => "front",
            Self::Back => "back",
            Self::EdgeOn => "edge-on (culled)",
        }
    }
}

/// What a step writes: one face's verdict.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Culled {
    /// The face's index in the input.
    pub face: usize,
    /// Its verdict.
    pub facing: Facing,
}

/// The largest absolute component of the direction.
const DIRECTION_BOUND: f64 = 1e6;

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// The projection direction.
        Direction => "R = projection direction, from the viewer into the scene",
        /// The face loop: the face's normal.
        #[allow(dead_code, reason = "each face is the step of its verdict")]
        Normal => "for each face F:  N = outward normal of F (Newell's normal of its vertex order)",
        /// Keep a front face.
        Keep => "  if N . R < 0:  F is front-facing (its outside turns to the viewer): keep it",
        /// Cull a back or edge-on face.
        Cull => "  else:  F is back-facing (N . R > 0) or edge-on (N . R = 0): cull it",
        /// Draw the front faces.
        Draw => "draw only the front faces",
    }
}

/// The face's unit normal and `N . R`, with its verdict.
fn classify(mesh: &Mesh, face: usize, r: DVec3) -> (DVec3, f64, Facing) {
    let normal = mesh.faces[face].plane.normal;
    let unit = normal / normal.length();
    (unit, unit.dot(r), facing(unit, r))
}

/// Which way a face with outward normal `normal` turns for the projection direction `r`, with the
/// tolerance of the stepper (for algorithms that cull first, such as Appel's).
pub fn facing(normal: DVec3, r: DVec3) -> Facing {
    let s = normal.dot(r);
    if s.abs() <= 1e-12 * normal.length() * r.length() {
        Facing::EdgeOn
    } else if s < 0.0 {
        Facing::Front
    } else {
        Facing::Back
    }
}

#[derive(Debug)]
struct Fixed {
    mesh: Mesh,
    r: DVec3,
}

/// What the last step did.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Last {
    Nothing,
    Direction,
    Face {
        face: usize,
        normal: DVec3,
        s: f64,
        facing: Facing,
    },
    Done,
}

/// The state of a back-face culling run.
#[derive(Debug, Clone)]
pub struct BackfaceStepper {
    fixed: Rc<Fixed>,
    /// Faces classified so far (the next face's index).
    done: usize,
    front: usize,
    back: usize,
    edge_on: usize,
    last: Last,
}

impl BackfaceStepper {
    /// A stepper at step 0 for a validated mesh and a non-zero direction.
    pub fn new(mesh: Mesh, r: DVec3) -> Self {
        Self {
            fixed: Rc::new(Fixed { mesh, r }),
            done: 0,
            front: 0,
            back: 0,
            edge_on: 0,
            last: Last::Nothing,
        }
    }

    fn mesh(&self) -> &Mesh {
        &self.fixed.mesh
    }
}

impl Stepper for BackfaceStepper {
    type Item = Culled;

    fn step(&mut self, out: &mut Vec<Culled>) -> Option<StepEvent> {
        let count = self.mesh().faces.len();
        let (line, milestone) = match self.last {
            Last::Done => return None,
            Last::Nothing => {
                self.last = Last::Direction;
                (Line::Direction, Milestone::Line)
            }
            _ if self.done < count => {
                let face = self.done;
                let (normal, s, facing) = classify(self.mesh(), face, self.fixed.r);
                match facing {
                    Facing::Front => self.front += 1,
                    Facing::Back => self.back += 1,
                    Facing::EdgeOn => self.edge_on += 1,
                }
                out.push(Culled { face, facing });
                self.done += 1;
                self.last = Last::Face {
                    face,
                    normal,
                    s,
                    facing,
                };
                (
                    if facing == Facing::Front {
                        Line::Keep
                    } else {
                        Line::Cull
                    },
                    Milestone::Write,
                )
            }
            _ => {
                self.last = Last::Done;
                (Line::Draw, Milestone::Phase)
            }
        };
        Some(StepEvent::new(line, milestone))
    }

    fn info(&self) -> StepInfo {
        let r = self.fixed.r;
        let count = self.mesh().faces.len();
        let narration = match self.last {
            Last::Nothing => format!(
                "Ready to test the {count} faces of {} against the projection direction.",
                solids_text(self.mesh().solids)
            ),
            Last::Direction => format!(
                "R = {}: the viewer looks along R, so a face is front-facing when its outward \
                 normal N has N . R < 0. Next: {}.",
                point3_text(r),
                face_name(0)
            ),
            Last::Face {
                face, s, facing, ..
            } => {
                let verdict = match facing {
                    Facing::Front => {
                        "< 0: the normal points back towards the viewer, so the face is front-facing"
                    }
                    Facing::Back => {
                        "> 0: the normal points away from the viewer, so the face is back-facing and culled"
                    }
                    Facing::EdgeOn => {
                        "= 0: the face is seen edge-on, covers no area and is culled with the back faces"
                    }
                };
                let next = if face + 1 < count {
                    format!(" Next: {}.", face_name(face + 1))
                } else {
                    " Every face is classified.".to_owned()
                };
                format!("{}: N . R = {} {verdict}.{next}", face_name(face), num(s))
            }
            Last::Done => format!(
                "{} front-facing, {} culled ({} back-facing, {} edge-on): {} of the {count} faces \
                 remain to be drawn.",
                self.front,
                self.back + self.edge_on,
                self.back,
                self.edge_on,
                self.front
            ),
        };
        let mut info = StepInfo::new(narration).var("R", point3_text(r));
        if let Last::Face {
            face,
            normal,
            s,
            facing,
        } = self.last
        {
            info = info
                .var("F", face_name(face))
                .var("N", point3_text(normal))
                .var("N . R", s)
                .var("F is", facing.text());
        }
        info.var("front", self.front as i64)
            .var("back", self.back as i64)
            .var("edge-on", self.edge_on as i64)
    }

    fn tables(&self) -> Vec<Table> {
        let mesh = self.mesh();
        let count = mesh.faces.len();
        let highlight = match self.last {
            Last::Face { face, .. } => Some(face),
            Last::Direction => Some(0),
            _ => None,
        };
        let (rows, highlight) = windowed_rows(count, highlight, 5, |face| {
            let (normal, s, facing) = classify(mesh, face, self.fixed.r);
            let decided = face < self.done;
            vec![
                face_name(face),
                point3_text(mesh.centroid(face)),
                point3_text(normal),
                if decided { num(s) } else { String::new() },
                if decided {
                    facing.text().to_owned()
                } else {
                    String::new()
                },
            ]
        });
        vec![Table {
            title: format!("Faces (R = {})", point3_text(self.fixed.r)),
            columns: vec!["face", "centroid", "N (unit)", "N . R", "facing"],
            rows,
            highlight,
        }]
    }

    fn scene(&self, items: &[Culled]) -> Scene {
        let mesh = self.mesh();
        let r = self.fixed.r;
        let mut scene = Scene::new_space(view_orbit(r));
        let current = match self.last {
            Last::Face { face, .. } => Some(face),
            _ => None,
        };
        let facing_of = |face: usize| items.iter().find(|c| c.face == face).map(|c| c.facing);
        for (index, face) in mesh.faces.iter().enumerate() {
            let points: Vec<DVec3> = face.vertices.iter().map(|p| shown(*p)).collect();
            let facing = facing_of(index);
            let role = match facing {
                None => Role::Guide,
                Some(Facing::Front) => Role::Positive,
                Some(Facing::Back | Facing::EdgeOn) => Role::Negative,
            };
            scene.push3(Shape3::Polygon {
                points: points.clone(),
                role,
            });
            let outline = if current == Some(index) {
                Role::Current
            } else {
                role
            };
            let dashed = facing.is_some_and(|f| f != Facing::Front) && current != Some(index);
            for i in 0..points.len() {
                scene.segment3(points[i], points[(i + 1) % points.len()], outline, dashed);
            }
            let centroid = mesh.centroid(index);
            let normal = face.plane.normal;
            // A normal as long as a good part of the face is wide.
            let length = 0.6 * (normal.length() / 2.0).sqrt();
            let tip = centroid + normal / normal.length() * length;
            let normal_role = if current == Some(index) {
                Role::Current
            } else {
                role
            };
            scene.segment3(shown(centroid), shown(tip), normal_role, false);
            scene.point3(shown(tip), "", normal_role);
            scene.push3(Shape3::Text {
                at: shown(centroid),
                text: face_name(index),
                role: Role::Label,
            });
        }
        draw_direction(&mut scene, mesh, r);
        scene
    }
}

fn solids_text(solids: usize) -> String {
    if solids == 1 {
        "one solid".to_owned()
    } else {
        format!("{solids} solids")
    }
}

/// A point of the script's left-handed space as the scene's right-handed space shows it: z
/// mirrored, so that the view along `R = +z` shows x to the right and y up, as the script draws it.
fn shown(p: DVec3) -> DVec3 {
    DVec3::new(p.x, p.y, -p.z)
}

/// An orbit looking roughly along `r` (in the script's space), turned a little so the solids look
/// solid.
fn view_orbit(r: DVec3) -> Orbit {
    let d = shown(r / r.length());
    // The scene's view direction for (yaw, pitch) is (-cos p sin yaw, sin p, -cos p cos yaw).
    let pitch = d.y.clamp(-1.0, 1.0).asin();
    let yaw = (-d.x).atan2(-d.z);
    Orbit { yaw, pitch }.turned(0.8, -0.35)
}

/// R as an arrow pointing into the solids from the viewer's side, labelled.
fn draw_direction(scene: &mut Scene, mesh: &Mesh, r: DVec3) {
    let (center, radius) = mesh.bounds();
    let unit = r / r.length();
    let tail = center - unit * radius * 1.5;
    let head = center - unit * radius * 1.1;
    let side = if unit.cross(DVec3::Y).length() > 0.1 {
        unit.cross(DVec3::Y).normalize()
    } else {
        unit.cross(DVec3::X).normalize()
    };
    scene.segment3(shown(tail), shown(head), Role::Ideal, false);
    for sign in [1.0, -1.0] {
        let barb = head - unit * radius * 0.15 + side * sign * radius * 0.07;
        scene.segment3(shown(head), shown(barb), Role::Ideal, false);
    }
    scene.push3(Shape3::Text {
        at: shown(tail - unit * radius * 0.1),
        text: "R".to_owned(),
        role: Role::Label,
    });
}

impl BackfaceInput {
    /// The validated direction R.
    pub fn r(&self) -> Result<DVec3, InputError> {
        let raw = self.direction.unwrap_or([0.0, 0.0, 1.0]);
        for (axis, value) in raw.iter().enumerate() {
            if !value.is_finite() || value.abs() > DIRECTION_BOUND {
                return Err(InputError::field(
                    format!("direction[{axis}]"),
                    format!(
                        "must be a finite number within -{DIRECTION_BOUND:e}..={DIRECTION_BOUND:e}"
                    ),
                ));
            }
        }
        let r = DVec3::from_array(raw);
        if r.length() < 1e-12 {
            return Err(InputError::field(
                "direction",
                "is the zero vector: a projection direction needs a length",
            ));
        }
        Ok(r)
    }
}

/// Inputs that show the cases, named for the app.
pub fn presets() -> Vec<(&'static str, BackfaceInput)> {
    let input = |polyhedron, direction| BackfaceInput {
        polyhedron: Some(polyhedron),
        faces: None,
        direction,
    };
    vec![
        (
            "icosahedron, oblique view",
            input(Polyhedron::Icosahedron, Some([0.3, 0.5, 1.0])),
        ),
        (
            "cube along +z (side faces edge-on)",
            input(Polyhedron::Cube, None),
        ),
        (
            "cube, oblique view",
            input(Polyhedron::Cube, Some([1.0, -2.0, 3.0])),
        ),
        ("three boxes along +z", input(Polyhedron::Boxes, None)),
        (
            "L-block (not convex) along +z",
            input(Polyhedron::LBlock, None),
        ),
    ]
}

impl AlgorithmSpec for Backface {
    type Input = BackfaceInput;
    type Stepper = BackfaceStepper;

    const META: Meta = Meta {
        id: "hidden.backface",
        title: "Back-face culling",
        section: "7.1.1",
        chapter: crate::chapters::HIDDEN,
    };

    fn presets() -> Vec<(&'static str, BackfaceInput)> {
        presets()
    }

    fn example_input() -> BackfaceInput {
        BackfaceInput {
            polyhedron: Some(Polyhedron::Icosahedron),
            faces: None,
            direction: Some([0.3, 0.5, 1.0]),
        }
    }

    fn listing(_input: &BackfaceInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &BackfaceInput) -> Result<BackfaceStepper, InputError> {
        let mesh = mesh_of(input.polyhedron, input.faces.as_deref())?;
        let r = input.r()?;
        Ok(BackfaceStepper::new(mesh, r))
    }

    fn output(input: &BackfaceInput, items: &[Culled]) -> Value {
        let count = match (&input.faces, input.polyhedron) {
            (Some(faces), _) => faces.len(),
            (None, Some(preset)) => preset.faces().len(),
            (None, None) => 0,
        };
        if items.len() < count || count == 0 {
            return json!({"front": null, "back": null});
        }
        let pick = |front: bool| -> Vec<usize> {
            items
                .iter()
                .filter(|c| (c.facing == Facing::Front) == front)
                .map(|c| c.face)
                .collect()
        };
        json!({"front": pick(true), "back": pick(false)})
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(input: &BackfaceInput) -> (Vec<Culled>, usize) {
        let mut stepper = Backface::stepper(input).expect("valid");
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
    fn presets_run() {
        for (name, input) in presets() {
            let (out, steps) = run(&input);
            let faces = input.polyhedron.map_or(0, |p| p.faces().len());
            assert_eq!(out.len(), faces, "{name}");
            assert_eq!(steps, faces + 2, "{name}");
        }
    }

    #[test]
    fn the_cube_along_z_has_one_front_face() {
        let (out, _) = run(&presets()[1].1);
        let count = |f: Facing| out.iter().filter(|c| c.facing == f).count();
        assert_eq!(
            (
                count(Facing::Front),
                count(Facing::Back),
                count(Facing::EdgeOn)
            ),
            (1, 1, 4)
        );
    }

    #[test]
    fn zero_direction_is_refused() {
        let mut input = Backface::example_input();
        input.direction = Some([0.0, 0.0, 0.0]);
        let error = Backface::stepper(&input).expect_err("refused");
        assert!(error.to_string().contains("direction"), "{error}");
    }

    #[test]
    fn the_orbit_looks_along_r() {
        for r in [
            DVec3::Z,
            DVec3::new(0.3, 0.5, 1.0),
            DVec3::new(-1.0, 0.2, -0.4),
        ] {
            let orbit = view_orbit(r);
            let (_, near) = orbit.project(shown(DVec3::ZERO));
            let (_, far) = orbit.project(shown(r.normalize()));
            assert!(far - near > 0.5, "{r}: {near} {far}");
        }
    }
}
