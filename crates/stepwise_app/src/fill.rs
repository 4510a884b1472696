//! Triangles that fill a polygon on screen. egui fills only convex paths, and clipped, concave
//! and self-crossing polygons are common here, so a polygon that is not convex is triangulated
//! with a constrained Delaunay triangulation (spade, the project's one triangulation library):
//! its edges become constraints (split where they cross), and a triangle is kept when its
//! centroid lies inside the polygon by the even-odd rule, the rule the exports fill with.

use egui::Pos2;
use spade::{ConstrainedDelaunayTriangulation, Point2, Triangulation as _};

/// The vertices and the triangles (three indices each) that cover `points`; empty when the
/// polygon has no area or a coordinate is not finite.
pub fn fill_triangles(points: &[Pos2]) -> (Vec<Pos2>, Vec<u32>) {
    if points.len() < 3 || points.iter().any(|p| !p.x.is_finite() || !p.y.is_finite()) {
        return (Vec::new(), Vec::new());
    }
    if is_convex(points) {
        let indices = (1..points.len() as u32 - 1)
            .flat_map(|i| [0, i, i + 1])
            .collect();
        return (points.to_vec(), indices);
    }
    constrained(points).unwrap_or_default()
}

/// Whether every turn goes the same way (collinear vertices allowed) and the polygon winds once.
fn is_convex(points: &[Pos2]) -> bool {
    let count = points.len();
    // The sign of the first turn that is not straight, and the exterior angles summed.
    let mut turning: Option<bool> = None;
    let mut winding = 0.0_f32;
    for i in 0..count {
        let corner = points[(i + 1) % count];
        let incoming = corner - points[i];
        let outgoing = points[(i + 2) % count] - corner;
        let turn = incoming.x * outgoing.y - incoming.y * outgoing.x;
        if turn != 0.0 {
            let left = turn > 0.0;
            if turning.is_some_and(|first| first != left) {
                return false;
            }
            turning = Some(left);
        }
        // The exterior angle at the corner, in (-pi, pi].
        winding += turn.atan2(incoming.x * outgoing.x + incoming.y * outgoing.y);
    }
    // The exterior angles of a simple convex polygon add up to one turn; a star's to more.
    let turns = winding.abs() / std::f32::consts::TAU;
    turning.is_some() && turns < 1.5
}

fn constrained(points: &[Pos2]) -> Option<(Vec<Pos2>, Vec<u32>)> {
    let mut cdt = ConstrainedDelaunayTriangulation::<Point2<f64>>::new();
    let handles = points
        .iter()
        .map(|p| cdt.insert(Point2::new(f64::from(p.x), f64::from(p.y))))
        .collect::<Result<Vec<_>, _>>()
        .ok()?;
    for (i, from) in handles.iter().enumerate() {
        let to = handles[(i + 1) % handles.len()];
        if *from != to {
            cdt.add_constraint_and_split(*from, to, |p| p);
        }
    }
    let vertices: Vec<Pos2> = cdt
        .vertices()
        .map(|v| {
            let p = v.position();
            Pos2::new(p.x as f32, p.y as f32)
        })
        .collect();
    let mut indices = Vec::new();
    for face in cdt.inner_faces() {
        let corners = face.vertices().map(|v| v.fix().index());
        let centroid = corners
            .iter()
            .fold(Pos2::ZERO, |sum, i| sum + vertices[*i].to_vec2() / 3.0);
        if inside(points, centroid) {
            indices.extend(corners.iter().map(|i| *i as u32));
        }
    }
    Some((vertices, indices))
}

/// The even-odd rule: a ray to the right crosses the outline an odd number of times.
fn inside(points: &[Pos2], at: Pos2) -> bool {
    let mut odd = false;
    for (a, b) in points.iter().zip(points.iter().cycle().skip(1)) {
        if (a.y > at.y) != (b.y > at.y) && at.x < a.x + (at.y - a.y) * (b.x - a.x) / (b.y - a.y) {
            odd = !odd;
        }
    }
    odd
}

#[cfg(test)]
mod tests {
    use super::*;

    fn area((vertices, indices): &(Vec<Pos2>, Vec<u32>)) -> f32 {
        indices
            .chunks_exact(3)
            .map(|t| {
                let [a, b, c] = [0, 1, 2].map(|k| vertices[t[k] as usize]);
                ((b - a).x * (c - a).y - (b - a).y * (c - a).x).abs() / 2.0
            })
            .sum()
    }

    fn polygon(points: &[[f32; 2]]) -> Vec<Pos2> {
        points.iter().map(|[x, y]| Pos2::new(*x, *y)).collect()
    }

    #[test]
    fn convex_and_concave_polygons_are_covered_exactly() {
        let square = polygon(&[[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]]);
        assert!((area(&fill_triangles(&square)) - 16.0).abs() < 1e-4);
        // An L of three unit-4 squares, wound either way.
        let mut l = polygon(&[
            [0.0, 0.0],
            [8.0, 0.0],
            [8.0, 4.0],
            [4.0, 4.0],
            [4.0, 8.0],
            [0.0, 8.0],
        ]);
        assert!((area(&fill_triangles(&l)) - 48.0).abs() < 1e-3);
        l.reverse();
        assert!((area(&fill_triangles(&l)) - 48.0).abs() < 1e-3);
        // A comb with a collinear vertex and a repeated one.
        let comb = polygon(&[
            [0.0, 0.0],
            [3.0, 0.0],
            [6.0, 0.0],
            [6.0, 6.0],
            [4.0, 6.0],
            [4.0, 2.0],
            [2.0, 2.0],
            [2.0, 2.0],
            [2.0, 6.0],
            [0.0, 6.0],
        ]);
        assert!((area(&fill_triangles(&comb)) - 28.0).abs() < 1e-3);
    }

    #[test]
    fn a_self_crossing_polygon_fills_by_the_even_odd_rule() {
        // A bow tie: two triangles of area 4 meeting at (2, 2).
        let bow = polygon(&[[0.0, 0.0], [4.0, 4.0], [4.0, 0.0], [0.0, 4.0]]);
        assert!((area(&fill_triangles(&bow)) - 8.0).abs() < 1e-3);
        // A pentagram: the even-odd rule leaves the pentagon in the middle empty.
        let star: Vec<Pos2> = (0..5)
            .map(|k| {
                let angle = std::f32::consts::TAU * (2 * k) as f32 / 5.0;
                Pos2::new(10.0 * angle.cos(), 10.0 * angle.sin())
            })
            .collect();
        let (vertices, indices) = fill_triangles(&star);
        let filled = area(&(vertices, indices));
        // The filled star would be 112; its tips alone are about 77.
        assert!(filled > 70.0 && filled < 85.0, "{filled}");
    }

    #[test]
    fn degenerate_polygons_fill_nothing() {
        let line = polygon(&[[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]]);
        assert!(area(&fill_triangles(&line)) < 1e-6);
        let bad = polygon(&[[0.0, 0.0], [f32::NAN, 1.0], [2.0, 0.0]]);
        assert!(fill_triangles(&bad).1.is_empty());
        assert!(fill_triangles(&[]).1.is_empty());
    }
}
