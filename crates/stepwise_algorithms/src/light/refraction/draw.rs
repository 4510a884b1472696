//! The plane of incidence: the two media, the normal, the rays and their angles.

use stepwise_core::{Anchor, DVec2, Role, Scene, Shape, WorldRect};

use super::run::RefractionState;
use super::{RefractionInput, critical_angle, degrees, index_text};
use crate::transform::vector::{add, cross, dot, length, normalized, scale};

/// The drawing's plane: the unit surface direction u along which the ray travels and the unit
/// normal n (up). A vector v is drawn at (v · u, v · n).
fn plane_basis(input: &RefractionInput) -> Option<([f64; 3], [f64; 3])> {
    let i = normalized(input.incident)?;
    let n = normalized(input.normal)?;
    let along = add(i, scale(-dot(i, n), n));
    let u = if length(along) > 1e-9 {
        normalized(along)?
    } else {
        // Normal incidence: every plane through N is a plane of incidence; take one.
        let axis = if n[0].abs() < 0.9 {
            [1.0, 0.0, 0.0]
        } else {
            [0.0, 0.0, 1.0]
        };
        normalized(cross(cross(n, axis), n))?
    };
    Some((u, n))
}

/// Half the width of the drawing, in world units.
const EXTENT: f64 = 10.0;
/// How long the rays are drawn.
const RAY: f64 = 8.0;

/// An arc about the origin from angle `from` to `to` (radians) at `radius`.
fn arc(from: f64, to: f64, radius: f64) -> Vec<DVec2> {
    (0..=24)
        .map(|k| {
            let a = from + (to - from) * f64::from(k) / 24.0;
            DVec2::new(a.cos(), a.sin()) * radius
        })
        .collect()
}

/// Where an angle's label goes: inside a wide wedge, or beside the arc's end on the ray's side
/// (away from the normal) when the wedge is too narrow to hold it.
#[derive(Clone, Copy)]
enum LabelAt {
    /// In the wedge, or past the end at angle `to` on the left of the normal.
    Left,
    /// In the wedge, or past the end at angle `from` on the right of the normal.
    Right,
    /// Left of the normal below the surface, where nothing else is drawn.
    BelowLeft,
}

/// An angle's arc between the directions at `from` and `to` (radians) and its label.
fn angle_mark(
    scene: &mut Scene,
    (from, to): (f64, f64),
    radius: f64,
    label: String,
    role: Role,
    at: LabelAt,
) {
    scene.push(Shape::Polyline {
        points: arc(from, to, radius),
        role,
        dashed: false,
    });
    let polar = |angle: f64, r: f64| DVec2::new(angle.cos(), angle.sin()) * r;
    let wide = (to - from).abs() >= 30_f64.to_radians();
    let (position, anchor) = match at {
        LabelAt::BelowLeft => (DVec2::new(-0.4, -radius - 0.3), Anchor::Right),
        _ if wide => (polar(f64::midpoint(from, to), radius + 1.6), Anchor::Center),
        LabelAt::Left => (polar(to, radius) - DVec2::new(0.4, 0.0), Anchor::Right),
        LabelAt::Right => (polar(from, radius) + DVec2::new(0.4, 0.0), Anchor::Left),
    };
    scene.text(position, label, anchor, role);
}

/// A ray leaving the point of incidence along `direction` (in the plane), named at its tip.
fn outgoing(scene: &mut Scene, direction: DVec2, name: &str, role: Role) {
    let tip = direction * RAY;
    scene.push(Shape::Arrow {
        from: DVec2::ZERO,
        to: tip,
        role,
    });
    scene.text(tip + DVec2::new(0.5, 0.0), name, Anchor::Left, role);
}

impl RefractionState {
    /// The media as two shaded half-planes, the denser one in colour, with their indices.
    fn draw_media(&self, scene: &mut Scene) {
        let (eta_i, eta_t) = (self.input.eta_i, self.input.eta_t);
        let half = |top: f64| {
            vec![
                DVec2::new(-EXTENT, 0.0),
                DVec2::new(EXTENT, 0.0),
                DVec2::new(EXTENT, top),
                DVec2::new(-EXTENT, top),
            ]
        };
        let role = |mine: f64, other: f64| {
            if mine > other {
                Role::Series(4)
            } else {
                Role::Grid
            }
        };
        scene.push(Shape::Polygon {
            points: half(EXTENT),
            role: role(eta_i, eta_t),
        });
        scene.push(Shape::Polygon {
            points: half(-EXTENT),
            role: role(eta_t, eta_i),
        });
        scene.text(
            DVec2::new(-EXTENT + 0.4, EXTENT - 0.7),
            index_text("η_i", eta_i),
            Anchor::Left,
            Role::Label,
        );
        scene.text(
            DVec2::new(-EXTENT + 0.4, -EXTENT + 0.7),
            index_text("η_t", eta_t),
            Anchor::Left,
            Role::Label,
        );
        scene.segment(
            DVec2::new(-EXTENT, 0.0),
            DVec2::new(EXTENT, 0.0),
            Role::Ideal,
        );
    }

    /// The plane of incidence with what is known so far.
    pub(super) fn picture(&self) -> Scene {
        let mut scene = Scene::new(WorldRect::from_corners(
            DVec2::splat(-EXTENT - 0.5),
            DVec2::splat(EXTENT + 0.5),
        ))
        .titled("plane of incidence: the surface across, N up");
        self.draw_media(&mut scene);
        let Some((u, n)) = plane_basis(&self.input) else {
            return scene;
        };
        let flat = |v: [f64; 3]| DVec2::new(dot(v, u), dot(v, n));
        let Some(i) = normalized(self.input.incident) else {
            return scene;
        };
        let incoming = -flat(i);
        let up = std::f64::consts::FRAC_PI_2;
        // The normal, and its continuation below the surface that θ_t is measured from.
        outgoing(&mut scene, DVec2::new(0.0, 0.8), "N", Role::Ideal);
        scene.dashed(DVec2::ZERO, DVec2::new(0.0, -RAY * 0.8), Role::Guide);
        // The incoming ray, from the side -I points to.
        scene.push(Shape::Arrow {
            from: incoming * RAY,
            to: DVec2::ZERO,
            role: Role::Current,
        });
        scene.text(
            incoming * (RAY * 0.6) + DVec2::new(-0.4, -0.6),
            "I",
            Anchor::Right,
            Role::Current,
        );
        if let Some(c_i) = self.c_i {
            let theta_i = c_i.clamp(-1.0, 1.0).acos();
            angle_mark(
                &mut scene,
                (up, up + theta_i),
                2.5,
                format!("θ_i {}", degrees(theta_i.to_degrees())),
                Role::Current,
                LabelAt::Left,
            );
        }
        if self.total.is_some()
            && let Some(critical) = critical_angle(&self.input)
        {
            let at = up + critical.to_radians();
            let tip = DVec2::new(at.cos(), at.sin()) * RAY;
            scene.dashed(DVec2::ZERO, tip, Role::Negative);
            scene.text(
                tip + DVec2::new(0.0, 0.6),
                format!("θ_c {}", degrees(critical)),
                Anchor::Right,
                Role::Negative,
            );
        }
        if let Some(t) = self.t {
            // Where the ray would go without bending, to compare.
            scene.dashed(DVec2::ZERO, -incoming * (RAY * 0.7), Role::Guide);
            outgoing(&mut scene, flat(t), "T", Role::Chosen);
            let theta_t = flat(t).x.atan2(-flat(t).y);
            angle_mark(
                &mut scene,
                (-up, -up + theta_t),
                2.5,
                format!("θ_t {}", degrees(theta_t.to_degrees())),
                Role::Chosen,
                LabelAt::BelowLeft,
            );
        }
        if let Some(r) = self.r {
            outgoing(&mut scene, flat(r), "R", Role::Series(2));
            let theta_r = flat(r).x.atan2(flat(r).y);
            angle_mark(
                &mut scene,
                (up - theta_r, up),
                3.6,
                format!("θ_r {}", degrees(theta_r.to_degrees())),
                Role::Series(2),
                LabelAt::Right,
            );
        }
        if self.total == Some(true) {
            scene.text(
                DVec2::new(EXTENT * 0.5, -EXTENT * 0.5),
                "total internal reflection: no T",
                Anchor::Center,
                Role::Negative,
            );
        }
        scene
    }
}
