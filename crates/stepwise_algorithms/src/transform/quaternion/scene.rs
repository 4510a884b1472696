//! The picture: the axes, each rotation's axis through the origin, the point P, its path under
//! the rotations (arcs of partial quaternions cos(sθ/2) + sin(sθ/2) n for s from 0 to 1) and its
//! image P'; on a camera path the camera frames after each step instead.

use stepwise_core::{DVec3, Orbit, Role, Scene};

use super::algebra::{Quaternion, length, scale};
use super::run::QuaternionState;

/// Segments per arc.
const ARC_SEGMENTS: u32 = 24;

/// A point as glam's vector.
fn v3(p: [f64; 3]) -> DVec3 {
    DVec3::from_array(p)
}

/// The arc of `from` turned about the unit axis `n` by 0 to `degrees`, as segments.
fn arc(scene: &mut Scene, from: [f64; 3], n: [f64; 3], degrees: f64, role: Role, dashed: bool) {
    let at = |s: u32| {
        let fraction = f64::from(s) / f64::from(ARC_SEGMENTS);
        v3(Quaternion::rotation(n, degrees * fraction).rotate(from))
    };
    for s in 0..ARC_SEGMENTS {
        scene.segment3(at(s), at(s + 1), role, dashed);
    }
}

/// The `index`-th series colour.
fn series(index: usize) -> Role {
    Role::Series(u8::try_from(index % 8).unwrap_or(0))
}

/// How far the picture reaches from the origin.
fn reach(st: &QuaternionState) -> f64 {
    let mut far = length(st.point);
    if let Some(image) = st.image {
        far = far.max(length(image));
    }
    for frame in &st.frames {
        far = far.max(length(frame.t));
    }
    far.max(1.0) * 1.15
}

/// The picture of the state.
pub fn scene(st: &QuaternionState) -> Scene {
    let mut scene = Scene::new_space(Orbit {
        yaw: 0.6,
        pitch: 0.35,
    })
    .titled(if st.is_path() {
        "space: the camera frames of the path"
    } else {
        "space: the axes n_i and the point's path"
    });
    let reach = reach(st);
    crate::transform::space_axes(&mut scene, DVec3::ZERO, DVec3::splat(reach));
    if st.is_path() {
        path(&mut scene, st, reach);
    } else {
        rotations(&mut scene, st, reach);
    }
    scene
}

/// Rotations only: the axes, P's path rotation by rotation, and the single rotation q.
fn rotations(scene: &mut Scene, st: &QuaternionState, reach: f64) {
    let current = st.i;
    for index in 0..st.rotations.len() {
        let n = st.unit_axis(index);
        let role = if current == Some(index) {
            Role::Current
        } else {
            series(index)
        };
        scene.segment3(v3(scale(-reach, n)), v3(scale(reach, n)), role, false);
        scene.point3(v3(scale(reach, n)), format!("n_{}", index + 1), role);
    }
    scene.point3(v3(st.point), "P", Role::Label);
    // P after each rotation whose quaternion is known: the arc about its own axis.
    let mut at = st.point;
    for (index, q_i) in st.factors.iter().enumerate() {
        let n = st.unit_axis(index);
        let folded = index < st.folded;
        let role = if folded { series(index) } else { Role::Current };
        arc(scene, at, n, st.rotations[index].deg, role, !folded);
        at = q_i.rotate(at);
        if index + 1 < st.rotations.len() {
            scene.point3(v3(at), "", role);
        }
    }
    // The concatenation is one rotation: its axis and P's arc about it.
    let done = st.folded == st.rotations.len();
    if done
        && st.rotations.len() > 1
        && let Some((degrees, axis)) = st.q.axis_angle()
    {
        scene.segment3(
            v3(scale(-reach, axis)),
            v3(scale(reach, axis)),
            Role::Ideal,
            true,
        );
        scene.point3(v3(scale(reach, axis)), "axis of q", Role::Ideal);
        arc(scene, st.point, axis, degrees, Role::Chosen, false);
    }
    if let Some(image) = st.image {
        scene.point3(v3(image), "P'", Role::Chosen);
    } else if done {
        scene.point3(v3(at), "", Role::Chosen);
    }
}

/// A camera path: the frames after each step, the path of their origins, P and P' = M(P).
fn path(scene: &mut Scene, st: &QuaternionState, reach: f64) {
    let size = (reach * 0.25).max(0.5);
    let mut previous = DVec3::ZERO;
    for (index, frame) in st.frames.iter().enumerate() {
        let origin = v3(frame.t);
        scene.segment3(previous, origin, Role::Guide, true);
        previous = origin;
        for axis in 0..3 {
            let mut e = [0.0; 3];
            e[axis] = size;
            scene.segment3(origin, origin + v3(frame.r.rotate(e)), series(axis), false);
        }
        let last = index + 1 == st.frames.len();
        let role = if last { Role::Current } else { Role::Set };
        scene.point3(origin, format!("C_{}", index + 1), role);
    }
    // The step being folded in turns about n_i in the current camera frame, through its origin.
    if let Some(index) = st.i {
        let (origin, turn) = st
            .frames
            .last()
            .map_or((DVec3::ZERO, Quaternion::ONE), |m| (v3(m.t), m.r));
        let n = v3(turn.rotate(st.unit_axis(index)));
        scene.segment3(
            origin - n * size * 2.0,
            origin + n * size * 2.0,
            Role::Current,
            true,
        );
        scene.point3(
            origin + n * size * 2.0,
            format!("n_{}", index + 1),
            Role::Current,
        );
    }
    scene.point3(v3(st.point), "P", Role::Label);
    if let (Some(image), Some(last)) = (st.image, st.frames.last()) {
        scene.segment3(v3(last.t), v3(image), Role::Guide, true);
        scene.point3(v3(image), "P' = M(P)", Role::Chosen);
    }
}
