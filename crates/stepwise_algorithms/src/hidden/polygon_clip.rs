//! Clipping a simple polygon against another simple polygon, either of them concave, in the image
//! plane: the boundary tracing of Weiler and Atherton, which the Weiler-Atherton hidden-surface
//! algorithm (script 7.2.5) needs because the pieces of earlier clips are concave.
//!
//! [`clip_polygon`] returns the parts of the subject inside the clip polygon and the parts outside,
//! each a list of simple counter-clockwise polygons. Holes are never returned: when the outside
//! part would have one (a clip polygon lying inside the subject), the subject is cut through the
//! hole by a vertical line and each half is clipped again, so the outside comes back as several
//! simple polygons whose union has the hole.
//!
//! How the boundary is traced. Both boundaries are cut at every point where they meet, into
//! fragments; each fragment of the subject lies inside or outside the clip polygon (tested at its
//! midpoint), or on its boundary, running the same way or the opposite way, and each fragment of the
//! clip polygon likewise against the subject. The inside part is bounded by the subject's inside
//! fragments, the clip polygon's inside fragments and the fragments shared in the same direction;
//! the outside part by the subject's outside fragments, the clip polygon's inside fragments reversed
//! and the fragments shared in opposite directions. Following those fragments from meeting point to
//! meeting point, always taking the sharpest turn to the right, traces each part once around with
//! its interior on the left (Weiler and Atherton's walk, which switches from one boundary to the
//! other at each intersection, is this walk for the case without shared fragments).
//!
//! Degenerate cases are handled, not perturbed: vertices on the other polygon's edges, shared or
//! overlapping edges and coincident vertices are common between pieces of the same polygons. With a
//! tolerance of `1e-9` of the largest coordinate magnitude, a vertex within the tolerance of an edge
//! (across it and from its ends) lies on it and cuts it, and points closer than twice the tolerance
//! are one point (twice, so that the two tests never disagree); so overlapping edges are cut at the
//! same points and their fragments are recognised as shared. Parts whose area is below the
//! tolerance times the magnitude (slivers of rounding) are dropped.

use stepwise_core::DVec2;

/// The parts of a subject polygon inside and outside a clip polygon.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ClipParts {
    /// The parts inside the clip polygon: simple polygons, counter-clockwise.
    pub inside: Vec<Vec<DVec2>>,
    /// The parts outside it: simple polygons, counter-clockwise.
    pub outside: Vec<Vec<DVec2>>,
}

/// The signed area of a polygon (shoelace formula), positive when counter-clockwise.
pub fn signed_area(points: &[DVec2]) -> f64 {
    let count = points.len();
    if count < 3 {
        return 0.0;
    }
    // Relative to the first vertex, so that large coordinates lose no precision.
    let origin = points[0];
    let mut twice = 0.0;
    for i in 1..count - 1 {
        twice += (points[i] - origin).perp_dot(points[i + 1] - origin);
    }
    twice / 2.0
}

/// Whether a point lies inside a polygon (crossing number; a point on the boundary may go either
/// way).
pub fn contains_point(polygon: &[DVec2], point: DVec2) -> bool {
    let count = polygon.len();
    let mut inside = false;
    for i in 0..count {
        let (a, b) = (polygon[i], polygon[(i + 1) % count]);
        // Half-open in y, so a vertex at the point's height counts once.
        if (a.y > point.y) != (b.y > point.y) {
            let x = a.x + (point.y - a.y) * (b.x - a.x) / (b.y - a.y);
            if point.x < x {
                inside = !inside;
            }
        }
    }
    inside
}

/// Clips `subject` against `clip`: the parts of the subject inside the clip polygon and the parts
/// outside it. Both must be simple polygons (either orientation, convex or concave; repeated and
/// collinear vertices are fine). A degenerate subject (no area) has no parts; against a degenerate
/// clip polygon the whole subject is outside.
///
/// ```
/// use stepwise_algorithms::hidden::polygon_clip::{clip_polygon, signed_area};
/// use stepwise_core::DVec2;
///
/// let square = |x: f64, y: f64, size: f64| {
///     vec![
///         DVec2::new(x, y),
///         DVec2::new(x + size, y),
///         DVec2::new(x + size, y + size),
///         DVec2::new(x, y + size),
///     ]
/// };
/// // A 4 x 4 square against a 4 x 4 square moved by (2, 2): they share a 2 x 2 corner.
/// let parts = clip_polygon(&square(0.0, 0.0, 4.0), &square(2.0, 2.0, 4.0));
/// let inside: f64 = parts.inside.iter().map(|p| signed_area(p)).sum();
/// let outside: f64 = parts.outside.iter().map(|p| signed_area(p)).sum();
/// assert!((inside - 4.0).abs() < 1e-9 && (outside - 12.0).abs() < 1e-9);
/// ```
pub fn clip_polygon(subject: &[DVec2], clip: &[DVec2]) -> ClipParts {
    let tolerance = Tolerance::of(subject, clip);
    clip_with(subject, clip, tolerance, 0)
}

/// How often the outside part may be cut through a hole before the clipper gives up on holes (each
/// cut removes at least one; a clip polygon of n vertices makes at most n / 3 holes).
const MAX_CUTS: usize = 32;

fn clip_with(subject: &[DVec2], clip: &[DVec2], tolerance: Tolerance, depth: usize) -> ClipParts {
    let Some(subject) = prepare(subject, tolerance) else {
        return ClipParts::default();
    };
    let Some(clip) = prepare(clip, tolerance) else {
        return ClipParts {
            inside: Vec::new(),
            outside: vec![subject],
        };
    };
    let (s_min, s_max) = bounds(&subject);
    let (c_min, c_max) = bounds(&clip);
    let eps = tolerance.eps;
    if s_max.x < c_min.x - eps
        || c_max.x < s_min.x - eps
        || s_max.y < c_min.y - eps
        || c_max.y < s_min.y - eps
    {
        return ClipParts {
            inside: Vec::new(),
            outside: vec![subject],
        };
    }
    let overlay = Overlay::new(&subject, &clip, tolerance);
    let inside = overlay
        .trace(Part::Inside)
        .into_iter()
        .filter(|p| signed_area(p) > 0.0)
        .collect();
    let mut outside = Vec::new();
    let mut holes = Vec::new();
    for piece in overlay.trace(Part::Outside) {
        if signed_area(&piece) > 0.0 {
            outside.push(piece);
        } else {
            holes.push(piece);
        }
    }
    if holes.is_empty() || depth >= MAX_CUTS {
        return ClipParts { inside, outside };
    }
    ClipParts {
        inside,
        outside: cut_through_hole(&subject, &clip, &holes, tolerance, depth),
    }
}

/// The outside part of `subject` when it has holes: the subject is cut by the vertical line through
/// the middle of the largest hole, which opens that hole to both halves' outlines, and each half is
/// clipped again.
fn cut_through_hole(
    subject: &[DVec2],
    clip: &[DVec2],
    holes: &[Vec<DVec2>],
    tolerance: Tolerance,
    depth: usize,
) -> Vec<Vec<DVec2>> {
    let largest = holes
        .iter()
        .max_by(|a, b| signed_area(b).total_cmp(&signed_area(a)))
        .map_or(&[][..], Vec::as_slice);
    let (hole_min, hole_max) = bounds(largest);
    let x = f64::midpoint(hole_min.x, hole_max.x);
    let (min, max) = bounds(subject);
    let margin = 1.0 + (max - min).max_element();
    let left = [
        DVec2::new(min.x - margin, min.y - margin),
        DVec2::new(x, min.y - margin),
        DVec2::new(x, max.y + margin),
        DVec2::new(min.x - margin, max.y + margin),
    ];
    let halves = clip_with(subject, &left, tolerance, depth + 1);
    halves
        .inside
        .iter()
        .chain(&halves.outside)
        .flat_map(|half| clip_with(half, clip, tolerance, depth + 1).outside)
        .collect()
}

/// The distances below which points are one point, and areas nothing.
#[derive(Debug, Clone, Copy)]
struct Tolerance {
    /// A vertex this close to an edge (perpendicular and along it) lies on it.
    eps: f64,
    /// Points this close are one point (twice `eps`, so that a point on an edge within `eps` of an
    /// end is also within this of the end: the two tests never disagree).
    snap: f64,
    /// Parts with less area are slivers of rounding.
    area: f64,
}

impl Tolerance {
    fn of(subject: &[DVec2], clip: &[DVec2]) -> Self {
        let scale = subject
            .iter()
            .chain(clip)
            .fold(1.0_f64, |m, p| m.max(p.x.abs()).max(p.y.abs()));
        let eps = 1e-9 * scale;
        Self {
            eps,
            snap: 2.0 * eps,
            area: eps * scale,
        }
    }
}

fn bounds(points: &[DVec2]) -> (DVec2, DVec2) {
    points.iter().fold(
        (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    )
}

/// The polygon without repeated vertices, collinear vertices and spikes, counter-clockwise; `None`
/// when nothing with an area is left or a coordinate is not finite.
fn prepare(points: &[DVec2], tolerance: Tolerance) -> Option<Vec<DVec2>> {
    if points.iter().any(|p| !p.is_finite()) {
        return None;
    }
    let mut cleaned = simplify(points.to_vec(), tolerance);
    let area = signed_area(&cleaned);
    if cleaned.len() < 3 || area.abs() <= tolerance.area {
        return None;
    }
    if area < 0.0 {
        cleaned.reverse();
    }
    Some(cleaned)
}

/// Removes vertices that coincide with the next one, and vertices within the tolerance of the line
/// through their neighbours (collinear vertices and spikes, which bound no area), until none is left.
fn simplify(mut points: Vec<DVec2>, tolerance: Tolerance) -> Vec<DVec2> {
    loop {
        let count = points.len();
        if count < 3 {
            return points;
        }
        let removable = (0..count).find(|&i| {
            let (before, here, after) = (
                points[(i + count - 1) % count],
                points[i],
                points[(i + 1) % count],
            );
            if here.distance(after) <= tolerance.snap || before.distance(after) <= tolerance.snap {
                return true;
            }
            let base = after - before;
            base.perp_dot(here - before).abs() <= tolerance.eps * base.length()
        });
        match removable {
            Some(i) => {
                points.remove(i);
            }
            None => return points,
        }
    }
}

/// Where a fragment of one boundary lies relative to the other polygon.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Place {
    Inside,
    Outside,
    /// On the other's boundary, running the same way.
    SharedSame,
    /// On the other's boundary, running the opposite way.
    SharedOpposite,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Part {
    Inside,
    Outside,
}

/// Both boundaries cut into fragments between their meeting points, each classified.
struct Overlay {
    nodes: Vec<DVec2>,
    /// Subject fragments (from node, to node) and where they lie relative to the clip polygon.
    subject: Vec<((usize, usize), Place)>,
    /// Clip fragments and where they lie relative to the subject.
    clip: Vec<((usize, usize), Place)>,
    tolerance: Tolerance,
}

impl Overlay {
    fn new(subject: &[DVec2], clip: &[DVec2], tolerance: Tolerance) -> Self {
        let mut nodes = Nodes {
            points: Vec::new(),
            snap: tolerance.snap,
        };
        let s_ids: Vec<usize> = subject.iter().map(|p| nodes.insert(*p)).collect();
        let c_ids: Vec<usize> = clip.iter().map(|p| nodes.insert(*p)).collect();
        let s_edges = edges_of(&s_ids);
        let c_edges = edges_of(&c_ids);
        let mut s_cuts: Vec<Vec<usize>> = vec![Vec::new(); s_edges.len()];
        let mut c_cuts: Vec<Vec<usize>> = vec![Vec::new(); c_edges.len()];
        for (i, &subject_edge) in s_edges.iter().enumerate() {
            for (j, &clip_edge) in c_edges.iter().enumerate() {
                meet(
                    &mut nodes,
                    tolerance.eps,
                    (subject_edge, clip_edge),
                    &mut s_cuts[i],
                    &mut c_cuts[j],
                );
            }
        }
        let s_fragments = fragments(&nodes.points, &s_edges, &s_cuts);
        let c_fragments = fragments(&nodes.points, &c_edges, &c_cuts);
        let find = |list: &[(usize, usize)], edge: (usize, usize)| list.contains(&edge);
        let points = &nodes.points;
        let midpoint = |(u, v): (usize, usize)| (points[u] + points[v]) / 2.0;
        let subject_places = s_fragments
            .iter()
            .map(|&(u, v)| {
                let place = if find(&c_fragments, (u, v)) {
                    Place::SharedSame
                } else if find(&c_fragments, (v, u)) {
                    Place::SharedOpposite
                } else if contains_point(clip, midpoint((u, v))) {
                    Place::Inside
                } else {
                    Place::Outside
                };
                ((u, v), place)
            })
            .collect();
        let clip_places = c_fragments
            .iter()
            .map(|&(u, v)| {
                let place = if find(&s_fragments, (u, v)) {
                    Place::SharedSame
                } else if find(&s_fragments, (v, u)) {
                    Place::SharedOpposite
                } else if contains_point(subject, midpoint((u, v))) {
                    Place::Inside
                } else {
                    Place::Outside
                };
                ((u, v), place)
            })
            .collect();
        Self {
            nodes: nodes.points,
            subject: subject_places,
            clip: clip_places,
            tolerance,
        }
    }

    /// The fragments that bound one part, directed with the part on their left.
    fn boundary(&self, part: Part) -> Vec<(usize, usize)> {
        let from_subject = self.subject.iter().filter_map(|&(edge, place)| {
            let keep = match part {
                Part::Inside => matches!(place, Place::Inside | Place::SharedSame),
                Part::Outside => matches!(place, Place::Outside | Place::SharedOpposite),
            };
            keep.then_some(edge)
        });
        let from_clip = self
            .clip
            .iter()
            .filter(|(_, place)| *place == Place::Inside)
            .map(|&((u, v), _)| match part {
                Part::Inside => (u, v),
                // Outside the clip polygon lies to the right of its boundary.
                Part::Outside => (v, u),
            });
        from_subject.chain(from_clip).collect()
    }

    /// The part's outlines: closed walks along its boundary fragments, each split at the points it
    /// visits twice, without collinear vertices and slivers. Outlines of holes come out clockwise.
    fn trace(&self, part: Part) -> Vec<Vec<DVec2>> {
        let edges = self.boundary(part);
        let mut outgoing: Vec<Vec<usize>> = vec![Vec::new(); self.nodes.len()];
        for (index, &(u, _)) in edges.iter().enumerate() {
            outgoing[u].push(index);
        }
        let mut used = vec![false; edges.len()];
        let mut outlines = Vec::new();
        for start in 0..edges.len() {
            if used[start] {
                continue;
            }
            let mut walk = Vec::new();
            let mut current = start;
            loop {
                used[current] = true;
                walk.push(edges[current].0);
                match self.next_edge(&edges, &outgoing, &used, current) {
                    Some(next) => current = next,
                    // Back at the start (or, after a rounding accident, stuck): close the walk.
                    None => break,
                }
            }
            for simple in split_at_repeats(&walk) {
                let points: Vec<DVec2> = simple.iter().map(|&n| self.nodes[n]).collect();
                let points = simplify(points, self.tolerance);
                if points.len() >= 3 && signed_area(&points).abs() > self.tolerance.area {
                    outlines.push(points);
                }
            }
        }
        outlines
    }

    /// The unused edge leaving where `current` ends that makes the sharpest right turn (the first
    /// one clockwise from the way back), so that the part stays on the left and parts touching at a
    /// point come out separately.
    fn next_edge(
        &self,
        edges: &[(usize, usize)],
        outgoing: &[Vec<usize>],
        used: &[bool],
        current: usize,
    ) -> Option<usize> {
        let (from, at) = edges[current];
        let here = self.nodes[at];
        let back = self.nodes[from] - here;
        let back_angle = back.y.atan2(back.x);
        let mut best: Option<(f64, usize)> = None;
        for &candidate in &outgoing[at] {
            if used[candidate] {
                continue;
            }
            let direction = self.nodes[edges[candidate].1] - here;
            let mut turn =
                (back_angle - direction.y.atan2(direction.x)).rem_euclid(std::f64::consts::TAU);
            // Straight back is the last choice, not the first.
            if turn <= 0.0 {
                turn = std::f64::consts::TAU;
            }
            if best.is_none_or(|(angle, _)| turn < angle) {
                best = Some((turn, candidate));
            }
        }
        best.map(|(_, candidate)| candidate)
    }
}

/// The nodes met so far; a point within `snap` of one is that node.
struct Nodes {
    points: Vec<DVec2>,
    snap: f64,
}

impl Nodes {
    fn insert(&mut self, point: DVec2) -> usize {
        let nearest = self
            .points
            .iter()
            .enumerate()
            .map(|(index, p)| (p.distance(point), index))
            .filter(|(distance, _)| *distance <= self.snap)
            .min_by(|a, b| a.0.total_cmp(&b.0));
        if let Some((_, index)) = nearest {
            return index;
        }
        self.points.push(point);
        self.points.len() - 1
    }
}

/// The edges of a closed walk of node ids, leaving out edges whose ends became one node.
fn edges_of(ids: &[usize]) -> Vec<(usize, usize)> {
    let count = ids.len();
    (0..count)
        .map(|i| (ids[i], ids[(i + 1) % count]))
        .filter(|(a, b)| a != b)
        .collect()
}

/// Records where a subject edge and a clip edge (node pairs) meet: a vertex of one on the other
/// (which also covers overlapping collinear edges) cuts the other there; a proper crossing cuts both
/// at a new node.
fn meet(
    nodes: &mut Nodes,
    eps: f64,
    (subject, clip): ((usize, usize), (usize, usize)),
    s_cuts: &mut Vec<usize>,
    c_cuts: &mut Vec<usize>,
) {
    let (s_from, s_to) = (nodes.points[subject.0], nodes.points[subject.1]);
    let (c_from, c_to) = (nodes.points[clip.0], nodes.points[clip.1]);
    let (s_min, s_max) = (s_from.min(s_to), s_from.max(s_to));
    let (c_min, c_max) = (c_from.min(c_to), c_from.max(c_to));
    if s_max.x < c_min.x - eps
        || c_max.x < s_min.x - eps
        || s_max.y < c_min.y - eps
        || c_max.y < s_min.y - eps
    {
        return;
    }
    let (s_dir, c_dir) = (s_to - s_from, c_to - c_from);
    let (s_len, c_len) = (s_dir.length(), c_dir.length());
    // Signed distances of each end from the other edge's line.
    let clip_ends = [
        s_dir.perp_dot(c_from - s_from) / s_len,
        s_dir.perp_dot(c_to - s_from) / s_len,
    ];
    let subject_ends = [
        c_dir.perp_dot(s_from - c_from) / c_len,
        c_dir.perp_dot(s_to - c_from) / c_len,
    ];
    let mut touched = false;
    for (node, distance) in [clip.0, clip.1].into_iter().zip(clip_ends) {
        if distance.abs() <= eps {
            touched = true;
            cut_if_within(nodes, eps, node, subject, s_cuts);
        }
    }
    for (node, distance) in [subject.0, subject.1].into_iter().zip(subject_ends) {
        if distance.abs() <= eps {
            touched = true;
            cut_if_within(nodes, eps, node, clip, c_cuts);
        }
    }
    if touched
        || clip_ends[0].signum() == clip_ends[1].signum()
        || subject_ends[0].signum() == subject_ends[1].signum()
    {
        return;
    }
    let along = subject_ends[0] / (subject_ends[0] - subject_ends[1]);
    let node = nodes.insert(s_from + along * s_dir);
    if node != subject.0 && node != subject.1 {
        s_cuts.push(node);
    }
    if node != clip.0 && node != clip.1 {
        c_cuts.push(node);
    }
}

/// Cuts edge `(a, b)` at `node` when the node lies between its ends (more than `eps` from both).
fn cut_if_within(
    nodes: &Nodes,
    eps: f64,
    node: usize,
    (a, b): (usize, usize),
    cuts: &mut Vec<usize>,
) {
    if node == a || node == b {
        return;
    }
    let (pa, pb, point) = (nodes.points[a], nodes.points[b], nodes.points[node]);
    let direction = pb - pa;
    let length = direction.length();
    let along = direction.dot(point - pa) / length;
    if along > eps && along < length - eps {
        cuts.push(node);
    }
}

/// Every edge cut at its nodes in order along it: the fragments.
fn fragments(
    points: &[DVec2],
    edges: &[(usize, usize)],
    cuts: &[Vec<usize>],
) -> Vec<(usize, usize)> {
    let mut result = Vec::new();
    for (&(a, b), cuts) in edges.iter().zip(cuts) {
        let direction = points[b] - points[a];
        let mut along: Vec<(f64, usize)> = cuts
            .iter()
            .map(|&n| (direction.dot(points[n] - points[a]), n))
            .collect();
        // By distance along the edge, then by point (two stable sorts, the last by the first key).
        stepwise_core::sort_by_number(&mut along, |&(_, point)| point as f64);
        stepwise_core::sort_by_number(&mut along, |&(distance, _)| distance);
        let mut previous = a;
        for (_, node) in along.into_iter().chain(std::iter::once((0.0, b))) {
            if node != previous {
                result.push((previous, node));
                previous = node;
            }
        }
    }
    result
}

/// Splits a closed walk of nodes that visits a node twice into closed walks that do not.
fn split_at_repeats(walk: &[usize]) -> Vec<Vec<usize>> {
    let mut result = Vec::new();
    let mut stack: Vec<usize> = Vec::new();
    for &node in walk {
        if let Some(at) = stack.iter().position(|&n| n == node) {
            // The stretch since the first visit is a closed walk of its own.
            let loop_nodes = stack.split_off(at);
            result.push(loop_nodes);
        }
        stack.push(node);
    }
    if !stack.is_empty() {
        result.push(stack);
    }
    result
}

#[cfg(test)]
mod tests {
    use super::*;

    fn poly(points: &[[f64; 2]]) -> Vec<DVec2> {
        points.iter().map(|p| DVec2::from_array(*p)).collect()
    }

    fn total(parts: &[Vec<DVec2>]) -> f64 {
        parts.iter().map(|p| signed_area(p)).sum()
    }

    #[test]
    fn a_hole_is_cut_open() {
        let big = poly(&[[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]]);
        let small = poly(&[[4.0, 4.0], [6.0, 4.0], [6.0, 6.0], [4.0, 6.0]]);
        let parts = clip_polygon(&big, &small);
        assert_eq!(parts.inside.len(), 1);
        assert!((total(&parts.inside) - 4.0).abs() < 1e-9);
        assert!(parts.outside.len() >= 2, "{:?}", parts.outside);
        assert!((total(&parts.outside) - 96.0).abs() < 1e-9);
        assert!(parts.outside.iter().all(|p| signed_area(p) > 0.0));
    }

    #[test]
    fn identical_polygons_are_all_inside() {
        let square = poly(&[[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]]);
        let parts = clip_polygon(&square, &square);
        assert!((total(&parts.inside) - 16.0).abs() < 1e-9);
        assert!(parts.outside.is_empty());
        // The same square in the other orientation, with a vertex on an edge.
        let reversed = poly(&[[0.0, 4.0], [4.0, 4.0], [4.0, 2.0], [4.0, 0.0], [0.0, 0.0]]);
        let parts = clip_polygon(&square, &reversed);
        assert!((total(&parts.inside) - 16.0).abs() < 1e-9);
        assert!(parts.outside.is_empty());
    }

    #[test]
    fn walks_split_where_they_touch_themselves() {
        assert_eq!(
            split_at_repeats(&[0, 1, 2, 0, 3, 4]),
            vec![vec![0, 1, 2], vec![0, 3, 4]]
        );
    }
}
