//! Cutting a polygon by a plane, and the separating-axis test of two outlines.

use stepwise_core::{DVec2, DVec3, WorldRect};

use crate::hidden::Plane;

/// The two pieces of a polygon cut by a plane.
#[derive(Debug, Clone, PartialEq)]
pub struct Cut {
    /// The piece where the plane's value is negative (or zero).
    pub negative: Vec<DVec3>,
    /// The piece where it is positive (or zero).
    pub positive: Vec<DVec3>,
    /// The cut line, from one crossing of the outline to the other (for a convex polygon).
    pub chord: Option<[DVec3; 2]>,
}

/// Cuts a convex polygon by a plane (Sutherland-Hodgman against both half-spaces at once):
/// vertices within `tolerance` of the plane go to both pieces, and each edge whose ends lie
/// strictly on opposite sides contributes its crossing to both, so that the pieces share the cut
/// exactly. `None` when the polygon does not cross the plane.
pub fn cut_by_plane(vertices: &[DVec3], plane: &Plane, tolerance: f64) -> Option<Cut> {
    let values: Vec<f64> = vertices.iter().map(|v| plane.value(*v)).collect();
    let class = |v: f64| {
        if v > tolerance {
            1
        } else if v < -tolerance {
            -1
        } else {
            0
        }
    };
    let (mut negative, mut positive, mut on) = (Vec::new(), Vec::new(), Vec::new());
    let count = vertices.len();
    for i in 0..count {
        let j = (i + 1) % count;
        let (a, b) = (vertices[i], vertices[j]);
        let (ca, cb) = (class(values[i]), class(values[j]));
        if ca >= 0 {
            positive.push(a);
        }
        if ca <= 0 {
            negative.push(a);
        }
        if ca == 0 {
            on.push(a);
        }
        if ca * cb < 0 {
            let t = values[i] / (values[i] - values[j]);
            let crossing = a + (b - a) * t;
            positive.push(crossing);
            negative.push(crossing);
            on.push(crossing);
        }
    }
    if negative.len() < 3 || positive.len() < 3 {
        return None;
    }
    let chord = (on.len() == 2).then(|| [on[0], on[1]]);
    Some(Cut {
        negative,
        positive,
        chord,
    })
}

/// Why two convex outlines do not overlap.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Apart {
    /// The line through edge `edge` of the first outline (`of_first`) or of the second has one
    /// outline on each side: a separating axis.
    Axis {
        /// Whether the edge belongs to the first outline.
        of_first: bool,
        /// Its index (from vertex `edge` to the next).
        edge: usize,
    },
    /// The first outline (`first`) or the second has no area: a polygon seen edge-on, which
    /// covers no pixel.
    NoArea {
        /// Whether it is the first outline.
        first: bool,
    },
}

/// Whether two convex outlines are apart, and why: a degenerate outline (no area) or a separating
/// axis among the edges' normals. Outlines that only touch (overlap by at most `tolerance` along
/// an axis) count as apart. `None` when they overlap.
pub fn separating_axis(a: &[DVec2], b: &[DVec2], tolerance: f64) -> Option<Apart> {
    for (first, outline) in [(true, a), (false, b)] {
        let count = outline.len();
        let twice_area: f64 = (0..count)
            .map(|i| outline[i].perp_dot(outline[(i + 1) % count]))
            .sum();
        let extent = WorldRect::around(outline.iter().copied()).map_or(0.0, |r| r.size().length());
        if twice_area.abs() <= tolerance * extent {
            return Some(Apart::NoArea { first });
        }
    }
    for (of_first, outline) in [(true, a), (false, b)] {
        let count = outline.len();
        for i in 0..count {
            let edge = outline[(i + 1) % count] - outline[i];
            if edge.length_squared() == 0.0 {
                continue;
            }
            let axis = edge.perp();
            let range = |points: &[DVec2]| {
                points
                    .iter()
                    .map(|p| axis.dot(*p))
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                        (lo.min(v), hi.max(v))
                    })
            };
            let ((alo, ahi), (blo, bhi)) = (range(a), range(b));
            let slack = tolerance * axis.length();
            if ahi <= blo + slack || bhi <= alo + slack {
                return Some(Apart::Axis { of_first, edge: i });
            }
        }
    }
    None
}
