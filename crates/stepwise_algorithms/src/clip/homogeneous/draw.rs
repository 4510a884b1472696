//! The scene: the box, the plane being clipped against, the segment's image and the pieces.

use stepwise_core::{DVec3, Role, Scene};

use super::region::divided;
use super::stepper::{Last, end_name};
use super::{HomogeneousStepper, Point4, Region};
use crate::clip::volume::{PlaneName, ViewVolume, plane_patch, volume_scene};

impl HomogeneousStepper {
    /// The box, the plane of the last `CLIPt` call, the segment's image and the pieces kept.
    pub(super) fn picture(&self) -> Scene {
        let fixed = &self.fixed;
        let volume = ViewVolume::parallel();
        let mut scene = volume_scene(&volume);
        let shown = self.transformed();
        if let Last::Called { region, index } = self.last {
            let name = PlaneName::CLIP3D_ORDER[index];
            let call = self.calls[region.index()][index];
            let cut = call
                .t
                .filter(|t| (0.0..=1.0).contains(t))
                .map(|t| fixed.at(t))
                .filter(|p| p[3] * region.sign() > 0.0)
                .and_then(divided);
            plane_patch(&mut scene, &volume, name, cut.as_slice(), Role::Candidate);
            if let Some(at) = cut {
                scene.point3(
                    at,
                    format!("{} {}", name.name(), call.cut.name()),
                    Role::Current,
                );
            }
        }
        if shown == 2 {
            for (from, to) in image_parts(fixed.clip[0], fixed.clip[1]) {
                scene.segment3(from, to, Role::Guide, true);
            }
        }
        // The intervals kept so far, drawn in space; the written pieces on top.
        for (region, interval) in self.kept() {
            if let Some([a, b]) = fixed.piece(interval) {
                let written = self.pieces.contains(&[a, b]);
                let role = if written { Role::Chosen } else { Role::Ideal };
                scene.segment3(a, b, role, false);
                scene.point3(a, "", role);
                scene.point3(b, region_label(region), role);
            }
        }
        for end in 0..shown {
            if let Some(p) = divided(fixed.clip[end]) {
                let label = format!("{} / W{end}", end_name(end));
                scene.point3(p, label, Role::Set);
            }
        }
        scene
    }
}

fn region_label(region: Region) -> &'static str {
    match region {
        Region::A => "piece of A",
        Region::B => "piece of B",
    }
}

/// The 3D image of the homogeneous segment, as finite pieces to draw dashed: the segment between
/// the ends' 3D points when their `W` have one sign, the two rays beyond them when the signs differ,
/// the ray from the finite end toward the point at infinity when one `W` is 0.
fn image_parts(a: Point4, b: Point4) -> Vec<(DVec3, DVec3)> {
    const RAY: f64 = 2.0;
    let direction = |p: Point4, w_other: f64| {
        let d = DVec3::new(p[0], p[1], p[2]) * w_other.signum();
        d.try_normalize()
    };
    match (divided(a), divided(b)) {
        (Some(p), Some(q)) if a[3] * b[3] > 0.0 => vec![(p, q)],
        (Some(p), Some(q)) => match (p - q).try_normalize() {
            Some(away) => vec![(p, p + away * RAY), (q, q - away * RAY)],
            None => Vec::new(),
        },
        (Some(p), None) => direction(b, a[3]).map_or_else(Vec::new, |d| vec![(p, p + d * RAY)]),
        (None, Some(q)) => direction(a, b[3]).map_or_else(Vec::new, |d| vec![(q, q + d * RAY)]),
        (None, None) => Vec::new(),
    }
}
