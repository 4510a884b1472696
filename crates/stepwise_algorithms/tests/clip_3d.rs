//! The 3D line clippers (Cohen-Sutherland 3D, Liang-Barsky 3D) against each other and against an exact
//! rational clip of the segment by the volume's half-spaces; clipping in homogeneous coordinates
//! against `M` applied to the Liang-Barsky result and against an exact clip of the homogeneous
//! segment by regions A and B; and the script's worked formulas, including the corrected rows of
//! Table 5.2.
//!
//! Random segments use coordinates on a grid of quarters in [-3, 3], so the exact visible part is a
//! rational interval of the parameter. Where the exact visible part is a single point (a segment that
//! touches the volume at a corner, along an edge from outside, ...), a clipper may report that point
//! or nothing: rounding decides, and both answers are right to within it. Everywhere else the verdicts
//! must agree and the endpoints lie within 1e-9 of the exact ones.

#![allow(
    clippy::many_single_char_names,
    reason = "points, parameters and coordinates are named as in the script: a, b, p, q, t, x, y, z, w"
)]
#![allow(
    clippy::float_cmp,
    reason = "grid coordinates and the script's examples are exact in f64; exact comparisons are meant"
)]

use std::cmp::Ordering;
use std::ops::{Add, Div, Mul, Neg, Sub};

use stepwise_algorithms::clip::cohen_sutherland_3d::CohenSutherland3d;
use stepwise_algorithms::clip::homogeneous::{
    Homogeneous, HomogeneousClipInput, HomogeneousItem, Region, perspective_to_parallel,
    presets as homogeneous_presets,
};
use stepwise_algorithms::clip::liang_barsky_3d::LiangBarsky3d;
use stepwise_algorithms::clip::volume::{
    Line3ClipInput, PlaneName, Verdict3, ViewVolume, Volume, presets,
};
use stepwise_core::{AlgorithmSpec, DVec3, Registered, Run, Stepper};

const TOLERANCE: f64 = 1e-9;

// ---------------------------------------------------------------------------------------------
// Exact rationals.

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Q {
    n: i128,
    d: i128,
}

fn gcd(mut a: i128, mut b: i128) -> i128 {
    a = a.abs();
    b = b.abs();
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a.max(1)
}

impl Q {
    fn new(n: i128, d: i128) -> Self {
        assert!(d != 0, "division by zero");
        let sign = if d < 0 { -1 } else { 1 };
        let g = gcd(n, d);
        Self {
            n: sign * n / g,
            d: sign * d / g,
        }
    }
    fn int(n: i128) -> Self {
        Self::new(n, 1)
    }
    fn quarters(k: i64) -> Self {
        Self::new(i128::from(k), 4)
    }
    fn zero() -> Self {
        Self::int(0)
    }
    fn one() -> Self {
        Self::int(1)
    }
    fn f(self) -> f64 {
        self.n as f64 / self.d as f64
    }
    fn is_zero(self) -> bool {
        self.n == 0
    }
}

impl Add for Q {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Self::new(self.n * o.d + o.n * self.d, self.d * o.d)
    }
}
impl Sub for Q {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        self + -o
    }
}
impl Neg for Q {
    type Output = Self;
    fn neg(self) -> Self {
        Self::new(-self.n, self.d)
    }
}
impl Mul for Q {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        Self::new(self.n * o.n, self.d * o.d)
    }
}
impl Div for Q {
    type Output = Self;
    fn div(self, o: Self) -> Self {
        Self::new(self.n * o.d, self.d * o.n)
    }
}
impl PartialOrd for Q {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Q {
    fn cmp(&self, o: &Self) -> Ordering {
        (self.n * o.d).cmp(&(o.n * self.d))
    }
}

type P3 = [Q; 3];
type P4 = [Q; 4];

fn f3(p: P3) -> DVec3 {
    DVec3::new(p[0].f(), p[1].f(), p[2].f())
}

fn lerp3(a: P3, b: P3, t: Q) -> P3 {
    std::array::from_fn(|i| a[i] + t * (b[i] - a[i]))
}

fn lerp4(a: P4, b: P4, t: Q) -> P4 {
    std::array::from_fn(|i| a[i] + t * (b[i] - a[i]))
}

fn dot3(a: P3, b: P3) -> Q {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// The half-spaces `n . p <= d` of a volume, written out here from the script's inequalities.
fn half_spaces(volume: Volume, zmin: Q) -> Vec<(P3, Q)> {
    let (o, l, m) = (Q::zero(), Q::one(), -Q::one());
    match volume {
        Volume::Parallel => vec![
            ([l, o, o], l), // x <= 1
            ([m, o, o], l), // -1 <= x
            ([o, l, o], l), // y <= 1
            ([o, m, o], l), // -1 <= y
            ([o, o, l], o), // z <= 0
            ([o, o, m], l), // -1 <= z
        ],
        Volume::Perspective => vec![
            ([l, o, l], o),    // x <= -z
            ([m, o, l], o),    // z <= x
            ([o, l, l], o),    // y <= -z
            ([o, m, l], o),    // z <= y
            ([o, o, l], zmin), // z <= zmin
            ([o, o, m], l),    // -1 <= z
        ],
    }
}

/// The exact parameter interval of the visible part, or `None`.
fn exact_interval(p0: P3, p1: P3, spaces: &[(P3, Q)]) -> Option<(Q, Q)> {
    let d: P3 = std::array::from_fn(|i| p1[i] - p0[i]);
    let (mut lo, mut hi) = (Q::zero(), Q::one());
    for (n, offset) in spaces {
        // n . (p0 + t d) <= offset  <=>  a + t b <= 0
        let a = dot3(*n, p0) - *offset;
        let b = dot3(*n, d);
        if b.is_zero() {
            if a > Q::zero() {
                return None;
            }
        } else if b > Q::zero() {
            hi = hi.min(-a / b);
        } else {
            lo = lo.max(-a / b);
        }
    }
    (lo <= hi).then_some((lo, hi))
}

// ---------------------------------------------------------------------------------------------
// Random segments on the quarter grid.

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        // splitmix64
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// An integer in `lo..=hi`.
    fn range(&mut self, lo: i64, hi: i64) -> i64 {
        lo + (self.next() % (hi - lo + 1) as u64) as i64
    }
    /// A multiple of 1/4 in `[lo/4, hi/4]`.
    fn quarter(&mut self, lo: i64, hi: i64) -> Q {
        Q::quarters(self.range(lo, hi))
    }
    fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.next() as usize % items.len()]
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
enum Kind {
    Random,
    Inside,
    OnFace,
    InFacePlane,
    ParallelToFace,
    ThroughEdgeOrCorner,
    Degenerate,
}

const KINDS: [Kind; 7] = [
    Kind::Random,
    Kind::Inside,
    Kind::OnFace,
    Kind::InFacePlane,
    Kind::ParallelToFace,
    Kind::ThroughEdgeOrCorner,
    Kind::Degenerate,
];

fn grid_point(rng: &mut Rng) -> P3 {
    std::array::from_fn(|_| rng.quarter(-12, 12))
}

/// A grid point inside the closed volume.
fn inside_point(rng: &mut Rng, volume: Volume, zmin: Q) -> P3 {
    match volume {
        Volume::Parallel => [rng.quarter(-4, 4), rng.quarter(-4, 4), rng.quarter(-4, 0)],
        Volume::Perspective => {
            let z = rng.quarter(-4, (zmin * Q::int(4)).n as i64);
            let reach = (-z * Q::int(4)).n as i64;
            [rng.quarter(-reach, reach), rng.quarter(-reach, reach), z]
        }
    }
}

/// A grid point on the plane of one face (`face` 0..6 in the order of `half_spaces`), anywhere on
/// the plane when `anywhere`, else on the face itself.
fn on_plane(rng: &mut Rng, volume: Volume, zmin: Q, face: usize, anywhere: bool) -> P3 {
    let spread = if anywhere { 12 } else { 4 };
    let mut p = inside_point(rng, volume, zmin);
    if anywhere {
        p = grid_point(rng);
    }
    match (volume, face) {
        (Volume::Parallel, 0) => p[0] = Q::one(),
        (Volume::Parallel, 1) => p[0] = -Q::one(),
        (Volume::Parallel, 2) => p[1] = Q::one(),
        (Volume::Parallel, 3) => p[1] = -Q::one(),
        (_, 4) if volume == Volume::Parallel => p[2] = Q::zero(),
        (Volume::Perspective, 4) => {
            p[2] = zmin;
            if !anywhere {
                let reach = (-zmin * Q::int(4)).n as i64;
                p[0] = rng.quarter(-reach, reach);
                p[1] = rng.quarter(-reach, reach);
            }
        }
        (_, 5) => {
            p[2] = -Q::one();
            if !anywhere {
                p[0] = rng.quarter(-spread, spread);
                p[1] = rng.quarter(-spread, spread);
            }
        }
        (Volume::Perspective, 0) => p[0] = -p[2],
        (Volume::Perspective, 1) => p[0] = p[2],
        (Volume::Perspective, 2) => p[1] = -p[2],
        (Volume::Perspective, 3) => p[1] = p[2],
        _ => unreachable!(),
    }
    p
}

/// The volume's corners (and, for the pyramid, its apex at the eye) and edge midpoints.
fn special_points(volume: Volume, zmin: Q) -> Vec<P3> {
    let mut corners = Vec::new();
    for front in [true, false] {
        for (sx, sy) in [(1, 1), (1, -1), (-1, 1), (-1, -1)] {
            let (sx, sy) = (Q::int(sx), Q::int(sy));
            corners.push(match volume {
                Volume::Parallel => [sx, sy, if front { Q::zero() } else { -Q::one() }],
                Volume::Perspective => {
                    let z = if front { zmin } else { -Q::one() };
                    [-sx * z, -sy * z, z]
                }
            });
        }
    }
    let mut points = corners.clone();
    for (i, a) in corners.iter().enumerate() {
        for b in &corners[i + 1..] {
            // Midpoints of edges (and of some diagonals: also fine special points).
            points.push(std::array::from_fn(|k| (a[k] + b[k]) / Q::int(2)));
        }
    }
    if volume == Volume::Perspective {
        points.push([Q::zero(); 3]);
    }
    points
}

fn segment(rng: &mut Rng, kind: Kind, volume: Volume, zmin: Q) -> (P3, P3) {
    match kind {
        Kind::Random => (grid_point(rng), grid_point(rng)),
        Kind::Inside => {
            let a = inside_point(rng, volume, zmin);
            let b = if rng.next().is_multiple_of(2) {
                inside_point(rng, volume, zmin)
            } else {
                grid_point(rng)
            };
            if rng.next().is_multiple_of(2) {
                (a, b)
            } else {
                (b, a)
            }
        }
        Kind::OnFace => {
            let face = rng.range(0, 5) as usize;
            let a = on_plane(rng, volume, zmin, face, false);
            (a, grid_point(rng))
        }
        Kind::InFacePlane => {
            let face = rng.range(0, 5) as usize;
            let anywhere = rng.next().is_multiple_of(2);
            (
                on_plane(rng, volume, zmin, face, anywhere),
                on_plane(rng, volume, zmin, face, true),
            )
        }
        Kind::ParallelToFace => {
            let face = rng.range(0, 5) as usize;
            let (n, _) = half_spaces(volume, zmin)[face];
            let a = if rng.next().is_multiple_of(2) {
                inside_point(rng, volume, zmin)
            } else {
                grid_point(rng)
            };
            // A direction with n . d = 0: two free components, the third (where n is not 0) solved.
            loop {
                let mut d: P3 = std::array::from_fn(|_| rng.quarter(-12, 12));
                let k = (0..3).rev().find(|k| !n[*k].is_zero()).unwrap_or(2);
                let rest = dot3(n, d) - n[k] * d[k];
                d[k] = -rest / n[k];
                if d.iter().any(|c| !c.is_zero()) {
                    let b: P3 = std::array::from_fn(|i| a[i] + d[i]);
                    return (a, b);
                }
            }
        }
        Kind::ThroughEdgeOrCorner => {
            let points = special_points(volume, zmin);
            let c = rng.pick(&points);
            let d: P3 = std::array::from_fn(|_| rng.quarter(-8, 8));
            let s = Q::new(i128::from(rng.range(0, 4)), 2);
            let u = Q::new(i128::from(rng.range(0, 4)), 2);
            let a: P3 = std::array::from_fn(|i| c[i] - s * d[i]);
            let b: P3 = std::array::from_fn(|i| c[i] + u * d[i]);
            (a, b)
        }
        Kind::Degenerate => {
            let a = match rng.range(0, 2) {
                0 => grid_point(rng),
                1 => inside_point(rng, volume, zmin),
                _ => {
                    let face = rng.range(0, 5) as usize;
                    let anywhere = rng.next().is_multiple_of(2);
                    on_plane(rng, volume, zmin, face, anywhere)
                }
            };
            (a, a)
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Running the clippers.

fn run_items<T: AlgorithmSpec>(input: &T::Input) -> Vec<<T::Stepper as Stepper>::Item> {
    let mut stepper = T::stepper(input).expect("valid input");
    let mut out = Vec::new();
    let mut steps = 0;
    while stepper.step(&mut out).is_some() {
        steps += 1;
        assert!(steps < 200, "runaway run");
    }
    out
}

fn line_result<T: AlgorithmSpec<Input = Line3ClipInput>>(
    input: &Line3ClipInput,
) -> Option<[DVec3; 2]>
where
    T::Stepper: Stepper<Item = Verdict3>,
{
    let items = run_items::<T>(input);
    assert_eq!(items.len(), 1, "one verdict");
    items[0].segment
}

fn line_input(volume: Volume, zmin: Q, a: P3, b: P3) -> Line3ClipInput {
    Line3ClipInput {
        volume,
        zmin: (volume == Volume::Perspective).then(|| zmin.f()),
        from: f3(a).to_array(),
        to: f3(b).to_array(),
    }
}

fn close(a: DVec3, b: DVec3) -> bool {
    (a - b).abs().max_element() <= TOLERANCE
}

/// Checks one clipper's answer against the exact interval.
fn check_against_exact(
    name: &str,
    got: Option<[DVec3; 2]>,
    exact: Option<(Q, Q)>,
    a: P3,
    b: P3,
    single_points: &mut usize,
) {
    match exact {
        None => assert!(
            got.is_none(),
            "{name}: {:?} -> {:?} is invisible, got {got:?}",
            f3(a),
            f3(b)
        ),
        Some((lo, hi)) => {
            let (p, q) = (f3(lerp3(a, b, lo)), f3(lerp3(a, b, hi)));
            if lo == hi {
                *single_points += 1;
                if let Some([g0, g1]) = got {
                    assert!(
                        close(g0, p) && close(g1, p),
                        "{name}: single point {p:?}, got {got:?}"
                    );
                }
                return;
            }
            let [g0, g1] = got.unwrap_or_else(|| {
                panic!(
                    "{name}: {:?} -> {:?} is visible from {p:?} to {q:?}, got rejected",
                    f3(a),
                    f3(b)
                )
            });
            assert!(
                close(g0, p) && close(g1, q),
                "{name}: {:?} -> {:?}: exact {p:?} to {q:?}, got {g0:?} to {g1:?}",
                f3(a),
                f3(b)
            );
        }
    }
}

/// `M` applied to a point of the pyramid, divided by W, written out independently.
fn m_point(p: DVec3, zmin: f64) -> DVec3 {
    let w = -p.z;
    DVec3::new(p.x / w, p.y / w, (p.z - zmin) / ((1.0 + zmin) * w))
}

fn homogeneous_result(input: &HomogeneousClipInput) -> (Vec<[DVec3; 2]>, Vec<HomogeneousItem>) {
    let items = run_items::<Homogeneous>(input);
    let pieces = items
        .iter()
        .filter_map(|item| match item {
            HomogeneousItem::Piece(piece) => Some(*piece),
            _ => None,
        })
        .collect();
    (pieces, items)
}

#[test]
fn the_3d_clippers_agree_with_each_other_and_with_exact_clipping() {
    let mut rng = Rng(0x005E_ED3D);
    let mut counts = std::collections::BTreeMap::new();
    let mut single_points = 0;
    // (Cohen-Sutherland accepted, Liang-Barsky accepted) where the exact visible part is one point.
    let mut single_verdicts = std::collections::BTreeMap::new();
    let mut accepted = 0;
    let mut cross_checked = 0;
    for (volume, zmin) in [
        (Volume::Parallel, Q::new(-1, 2)),
        (Volume::Perspective, Q::new(-1, 4)),
        (Volume::Perspective, Q::new(-1, 2)),
    ] {
        let spaces = half_spaces(volume, zmin);
        for round in 0..7000 {
            let kind = KINDS[round % KINDS.len()];
            let (a, b) = segment(&mut rng, kind, volume, zmin);
            let input = line_input(volume, zmin, a, b);
            let exact = exact_interval(a, b, &spaces);
            let cs = line_result::<CohenSutherland3d>(&input);
            let lb = line_result::<LiangBarsky3d>(&input);
            let mut singles = 0;
            check_against_exact("Cohen-Sutherland 3D", cs, exact, a, b, &mut singles);
            check_against_exact("Liang-Barsky 3D", lb, exact, a, b, &mut singles);
            if singles > 0 {
                single_points += 1;
                *single_verdicts
                    .entry((cs.is_some(), lb.is_some()))
                    .or_insert(0) += 1;
            }
            *counts
                .entry((volume == Volume::Parallel, kind))
                .or_insert(0) += 1;
            if let (Some(_), Some(_)) = (cs, lb) {
                accepted += 1;
            }
            if volume == Volume::Perspective {
                // Homogeneous clipping of the same segment, divided, is M of the Liang-Barsky
                // result.
                let (pieces, _) = homogeneous_result(&HomogeneousClipInput {
                    zmin: zmin.f(),
                    from: input.from.to_vec(),
                    to: input.to.to_vec(),
                });
                match (exact, lb) {
                    (Some((lo, hi)), Some([p, q])) if lo < hi => {
                        assert_eq!(pieces.len(), 1, "{input:?}: {pieces:?}");
                        let [g, h] = pieces[0];
                        let (mp, mq) = (m_point(p, zmin.f()), m_point(q, zmin.f()));
                        assert!(
                            close(g, mp) && close(h, mq),
                            "{input:?}: M(LB) = {mp:?} to {mq:?}, homogeneous {g:?} to {h:?}"
                        );
                        cross_checked += 1;
                    }
                    (None, _) => assert!(pieces.is_empty(), "{input:?}: {pieces:?}"),
                    _ => assert!(pieces.len() <= 1, "{input:?}: {pieces:?}"),
                }
            }
        }
    }
    println!(
        "segments per (parallel?, kind): {counts:?}; accepted by both: {accepted}; \
         single-point visible parts: {single_points}, verdicts (CS, LB) there: {single_verdicts:?}; \
         homogeneous = M(LB) on {cross_checked}"
    );
    assert!(accepted > 3000 && single_points > 50 && cross_checked > 2000);
}

// ---------------------------------------------------------------------------------------------
// Homogeneous clipping of homogeneous ends.

fn m_exact(zmin: Q, e: P4) -> P4 {
    let s = Q::one() / (Q::one() + zmin);
    [e[0], e[1], s * e[2] - zmin * s * e[3], -e[2]]
}

/// Region A's inside functions (right, left, bottom, top, front, back), written out from (5.15).
fn region_functions(p: P4) -> [Q; 6] {
    let [x, y, z, w] = p;
    [w - x, w + x, w + y, w - y, -z, w + z]
}

/// The exact interval of the homogeneous segment inside region A (`sign` 1) or B (`sign` -1).
fn exact_region(a: P4, b: P4, sign: i128) -> Option<(Q, Q)> {
    let (fa, fb) = (region_functions(a), region_functions(b));
    let (mut lo, mut hi) = (Q::zero(), Q::one());
    for i in 0..6 {
        // sign (fa + t (fb - fa)) >= 0
        let c0 = Q::int(sign) * fa[i];
        let c1 = Q::int(sign) * (fb[i] - fa[i]);
        if c1.is_zero() {
            if c0 < Q::zero() {
                return None;
            }
        } else if c1 > Q::zero() {
            lo = lo.max(-c0 / c1);
        } else {
            hi = hi.min(-c0 / c1);
        }
    }
    (lo <= hi).then_some((lo, hi))
}

fn divide_exact(p: P4) -> Option<DVec3> {
    (!p[3].is_zero()).then(|| f3([p[0] / p[3], p[1] / p[3], p[2] / p[3]]))
}

fn proportional_exact(a: P4, b: P4) -> bool {
    (0..4).all(|i| (i + 1..4).all(|j| (a[i] * b[j] - a[j] * b[i]).is_zero()))
}

fn same_pieces(a: &[[DVec3; 2]], b: &[[DVec3; 2]]) -> bool {
    a.len() == b.len()
        && a.iter()
            .all(|[p, q]| b.iter().any(|[r, s]| close(*p, *r) && close(*q, *s)))
}

fn homogeneous_point(rng: &mut Rng) -> P4 {
    loop {
        let p: P4 = [
            rng.quarter(-12, 12),
            rng.quarter(-12, 12),
            rng.quarter(-12, 12),
            rng.pick(&[-2, -1, 0, 1, 2, 4]).into(),
        ];
        if p.iter().any(|c| !c.is_zero()) {
            return p;
        }
    }
}

/// An eye-space homogeneous point whose image under `M` is `w (q, 1)` for a grid point `q` near the
/// box (or strictly inside it) and a weight `w` of either sign (or a point at infinity when `w` is 0).
fn near_box_point(rng: &mut Rng, zmin: Q, in_box: bool, weights: &[i32]) -> P4 {
    loop {
        let q = if in_box {
            [rng.quarter(-3, 3), rng.quarter(-3, 3), rng.quarter(-3, -1)]
        } else {
            [rng.quarter(-6, 6), rng.quarter(-6, 6), rng.quarter(-6, 2)]
        };
        let w: Q = rng.pick(weights).into();
        let h: P4 = if w.is_zero() {
            [q[0], q[1], q[2], Q::zero()]
        } else {
            [w * q[0], w * q[1], w * q[2], w]
        };
        // Invert M: x = X, y = Y, z = -W, w_eye = (z - Z (1 + zmin)) / zmin.
        let z = -h[3];
        let e = [h[0], h[1], z, (z - h[2] * (Q::one() + zmin)) / zmin];
        if e.iter().any(|c| !c.is_zero()) {
            assert_eq!(m_exact(zmin, e), h);
            return e;
        }
    }
}

impl From<i32> for Q {
    fn from(v: i32) -> Self {
        Q::int(i128::from(v))
    }
}

/// Ends of a random homogeneous segment: anywhere, near the box with W of any sign, or with both 3D
/// points in the box and W of opposite signs.
fn random_homogeneous_segment(rng: &mut Rng, round: usize, zmin: Q) -> (P4, P4) {
    match round % 3 {
        0 => (homogeneous_point(rng), homogeneous_point(rng)),
        1 => {
            let weights = [-2, -1, 1, 2, 0];
            (
                near_box_point(rng, zmin, false, &weights),
                near_box_point(rng, zmin, false, &weights),
            )
        }
        _ => {
            // The segment passes through infinity.
            let first_in_box = rng.next().is_multiple_of(2);
            (
                near_box_point(rng, zmin, first_in_box, &[1, 2]),
                near_box_point(rng, zmin, true, &[-1, -2]),
            )
        }
    }
}

/// The exact 3D pieces of a homogeneous segment (after `M`): region A's, then region B's when an
/// end has W < 0; pieces that are a single point apart, as `maybe`.
fn exact_pieces(ma: P4, mb: P4) -> (Vec<[DVec3; 2]>, Vec<[DVec3; 2]>) {
    let (mut expected, mut maybe) = (Vec::new(), Vec::new());
    let regions: &[i128] = if ma[3] < Q::zero() || mb[3] < Q::zero() {
        &[1, -1]
    } else {
        &[1]
    };
    for sign in regions {
        if let Some((lo, hi)) = exact_region(ma, mb, *sign) {
            let p = divide_exact(lerp4(ma, mb, lo)).expect("W != 0 inside a region");
            let q = divide_exact(lerp4(ma, mb, hi)).expect("W != 0 inside a region");
            if lo == hi {
                maybe.push([p, q]);
            } else {
                expected.push([p, q]);
            }
        }
    }
    (expected, maybe)
}

#[test]
fn homogeneous_ends_are_clipped_against_both_regions_exactly() {
    let mut rng = Rng(0x0407_0004);
    let mut two_pieces = 0;
    let mut only_b = 0;
    let mut compared = 0;
    let mut single_points = 0;
    for round in 0..6000 {
        let zmin = if round % 2 == 0 {
            Q::new(-1, 2)
        } else {
            Q::new(-1, 4)
        };
        let (a, b) = random_homogeneous_segment(&mut rng, round, zmin);
        let (ma, mb) = (m_exact(zmin, a), m_exact(zmin, b));
        if proportional_exact(ma, mb) {
            continue;
        }
        let to_vec = |p: P4| p.iter().map(|c| c.f()).collect::<Vec<_>>();
        let input = HomogeneousClipInput {
            zmin: zmin.f(),
            from: to_vec(a),
            to: to_vec(b),
        };
        let (pieces, items) = homogeneous_result(&input);
        let (expected, maybe) = exact_pieces(ma, mb);
        let uncertain = !maybe.is_empty();
        single_points += maybe.len();
        if uncertain {
            // Every sure piece is there, and anything else is one of the single points.
            let sure = expected
                .iter()
                .all(|[p, q]| pieces.iter().any(|[r, s]| close(*p, *r) && close(*q, *s)));
            let rest = pieces.iter().all(|[r, s]| {
                expected
                    .iter()
                    .chain(&maybe)
                    .any(|[p, q]| close(*p, *r) && close(*q, *s))
            });
            assert!(
                sure && rest && pieces.len() <= expected.len() + maybe.len(),
                "{input:?}: expected {expected:?}, maybe {maybe:?}, got {pieces:?}"
            );
        } else {
            assert!(
                same_pieces(&pieces, &expected),
                "{input:?}: expected {expected:?}, got {pieces:?}"
            );
            compared += 1;
        }
        if expected.len() == 2 {
            two_pieces += 1;
        }
        let a_rejected = items.contains(&HomogeneousItem::Region {
            region: Region::A,
            interval: None,
        });
        if a_rejected && !pieces.is_empty() {
            only_b += 1;
        }
        // The negated ends name the same 3D points: the same pieces, regions A and B swapped.
        let negated = HomogeneousClipInput {
            zmin: zmin.f(),
            from: input.from.iter().map(|c| -c).collect(),
            to: input.to.iter().map(|c| -c).collect(),
        };
        let (negated_pieces, _) = homogeneous_result(&negated);
        if !uncertain {
            assert!(
                same_pieces(&pieces, &negated_pieces),
                "{input:?}: {pieces:?} but negated {negated_pieces:?}"
            );
        }
        // Both ends in front of the eye (W > 0 after M): the ordinary 3D segment, as Liang-Barsky
        // clips it against the box.
        if ma[3] > Q::zero() && mb[3] > Q::zero() && !uncertain {
            let (p, q) = (
                divide_exact(ma).expect("W > 0"),
                divide_exact(mb).expect("W > 0"),
            );
            let lb = line_result::<LiangBarsky3d>(&Line3ClipInput {
                volume: Volume::Parallel,
                zmin: None,
                from: p.to_array(),
                to: q.to_array(),
            });
            assert!(same_pieces(&pieces, &lb.into_iter().collect::<Vec<_>>()));
        }
    }
    println!(
        "homogeneous: {compared} compared exactly, {two_pieces} with two pieces, {only_b} kept only by region B, {single_points} single-point pieces"
    );
    assert!(compared > 4000 && two_pieces > 50 && only_b > 200);
}

#[test]
fn the_scripts_pair_p_and_minus_p_is_one_visible_point() {
    // P1 = (1, 3, -4, 6) in eye space: M P1 = (1, 3, -2, 4), the 3D point (0.25, 0.75, -0.5) of the
    // box. P2 = -P1 is the same point with W < 0 after M.
    let point = DVec3::new(0.25, 0.75, -0.5);
    let m = perspective_to_parallel(-0.5);
    assert_eq!(m[2], [0.0, 0.0, 2.0, 1.0]);
    let p1 = vec![1.0, 3.0, -4.0, 6.0];
    let p2: Vec<f64> = p1.iter().map(|c| -c).collect();
    let preset = homogeneous_presets::negative_w_point();
    assert_eq!(preset.from, p2);
    for ends in [&p1, &p2] {
        let (pieces, items) = homogeneous_result(&HomogeneousClipInput {
            zmin: -0.5,
            from: ends.clone(),
            to: ends.clone(),
        });
        assert_eq!(pieces, [[point, point]], "{ends:?}");
        // Region A alone keeps P1 and loses P2, which only region B finds.
        let a_kept = items.iter().any(|item| {
            matches!(
                item,
                HomogeneousItem::Region {
                    region: Region::A,
                    interval: Some(_)
                }
            )
        });
        assert_eq!(a_kept, ends[3] > 0.0);
    }
    // The segment from P1 to P2 runs through the homogeneous origin: every point of it is the same
    // 3D point, which is written once.
    let (pieces, _) = homogeneous_result(&HomogeneousClipInput {
        zmin: -0.5,
        from: p1.clone(),
        to: p2,
    });
    assert_eq!(pieces, [[point, point]]);
    // A segment from P2 to another point with W < 0 is the same 3D segment as from P1 to the
    // other point negated.
    let preset = homogeneous_presets::negative_w_segment();
    let (pieces, items) = homogeneous_result(&preset);
    assert!(items.contains(&HomogeneousItem::Region {
        region: Region::A,
        interval: None
    }));
    let twin = HomogeneousClipInput {
        zmin: preset.zmin,
        from: preset.from.iter().map(|c| -c).collect(),
        to: preset.to.iter().map(|c| -c).collect(),
    };
    let (twin_pieces, _) = homogeneous_result(&twin);
    assert_eq!(pieces.len(), 1);
    assert!(same_pieces(&pieces, &twin_pieces));
    assert!(close(pieces[0][0], point) && close(pieces[0][1], DVec3::new(1.0, 0.0, -0.2)));
}

#[test]
fn a_segment_through_infinity_gives_two_pieces() {
    let (pieces, _) = homogeneous_result(&homogeneous_presets::through_infinity());
    let expected = [
        [DVec3::new(0.5, 0.0, -0.5), DVec3::new(1.0, 0.0, -0.5)],
        [DVec3::new(-1.0, 0.0, -0.5), DVec3::new(-0.5, 0.0, -0.5)],
    ];
    assert_eq!(pieces, expected);
    // Flipping the sign of one end gives the other way around the line: the segment between the
    // two 3D points.
    let mut input = homogeneous_presets::through_infinity();
    input.to = input.to.iter().map(|c| -c).collect();
    let (pieces, _) = homogeneous_result(&input);
    assert_eq!(
        pieces,
        [[DVec3::new(0.5, 0.0, -0.5), DVec3::new(-0.5, 0.0, -0.5)]]
    );
}

// ---------------------------------------------------------------------------------------------
// The script's formulas.

#[test]
fn the_y_equals_1_example_of_5_4_1() {
    // t = (1 - y0) / (y1 - y0), then (5.11): x = x0 + (1 - y0)(x1 - x0)/(y1 - y0), same for z.
    let box_volume = ViewVolume::parallel();
    let top = box_volume.plane(PlaneName::Top);
    let mut rng = Rng(11);
    for _ in 0..200 {
        let (a, b) = (f3(grid_point(&mut rng)), f3(grid_point(&mut rng)));
        if a.y == b.y {
            assert_eq!(top.t(a, b), None);
            continue;
        }
        let t = top.t(a, b).expect("not parallel");
        assert!((t - (1.0 - a.y) / (b.y - a.y)).abs() < 1e-12);
        let x = a.x + (1.0 - a.y) * (b.x - a.x) / (b.y - a.y);
        let z = a.z + (1.0 - a.y) * (b.z - a.z) / (b.y - a.y);
        let at = a + t * (b - a);
        assert!(close(at, DVec3::new(x, 1.0, z)), "{a:?} {b:?}");
    }
    // Cohen-Sutherland moves the end above the box onto y = 1 with these values.
    let input = Line3ClipInput {
        volume: Volume::Parallel,
        zmin: None,
        from: [0.0, 0.0, -0.5],
        to: [0.5, 2.0, -1.0],
    };
    let segment = line_result::<CohenSutherland3d>(&input).expect("visible");
    assert_eq!(segment[1], DVec3::new(0.25, 1.0, -0.75));
}

#[test]
fn the_y_equals_z_example_of_5_4_1() {
    // In y = z: t = (z0 - y0) / ((y1 - y0) - (z1 - z0)).
    let pyramid = ViewVolume::perspective(-0.25).expect("valid");
    let bottom = pyramid.plane(PlaneName::Bottom);
    let mut rng = Rng(12);
    for _ in 0..200 {
        let (a, b) = (f3(grid_point(&mut rng)), f3(grid_point(&mut rng)));
        let denominator = (b.y - a.y) - (b.z - a.z);
        let Some(t) = bottom.t(a, b) else {
            assert_eq!(denominator, 0.0);
            continue;
        };
        assert!((t - (a.z - a.y) / denominator).abs() < 1e-12);
        let at = a + t * (b - a);
        assert!((at.y - at.z).abs() < 1e-9, "{at:?} is on y = z");
    }
    // The preset: Cohen-Sutherland cuts at y = z and says which formula it used.
    let mut run =
        Registered::<CohenSutherland3d>::run(presets::perspective_bottom()).expect("valid");
    let events = run.events();
    assert!(events.iter().any(|e| {
        e.narration
            .starts_with("t = (z0 - y0) / ((y1 - y0) - (z1 - z0)) = ")
    }));
    run.seek(run.total_steps());
    let segment = &run.output()["segment"];
    assert!(
        (segment[0][1].as_f64().expect("y") - segment[0][2].as_f64().expect("z")).abs() < 1e-12
    );
}

/// The corrected Table 5.2 (right, left, bottom, top, front, back): t = num / denom per plane.
fn table_5_2(p0: DVec3, p1: DVec3, zmin: f64) -> [(f64, f64); 6] {
    let d = p1 - p0;
    [
        (p0.x + p0.z, -d.x - d.z),
        (-p0.x + p0.z, d.x - d.z),
        (-p0.y + p0.z, d.y - d.z),
        (p0.y + p0.z, -d.y - d.z),
        (p0.z - zmin, -d.z),
        (-p0.z - 1.0, d.z),
    ]
}

#[test]
fn table_5_2_corrected_gives_points_on_the_planes_and_the_misprints_do_not() {
    let zmin = -0.25;
    let pyramid = ViewVolume::perspective(zmin).expect("valid");
    let on_plane = |name: PlaneName, p: DVec3| pyramid.plane(name).excess(p).abs() < 1e-9;
    let mut rng = Rng(13);
    for _ in 0..500 {
        let (a, b) = (f3(grid_point(&mut rng)), f3(grid_point(&mut rng)));
        for (name, (num, denom)) in PlaneName::CLIP3D_ORDER.iter().zip(table_5_2(a, b, zmin)) {
            if denom == 0.0 {
                continue;
            }
            let t = num / denom;
            assert!(on_plane(*name, a + t * (b - a)), "{name:?} {a:?} {b:?}");
            assert!((pyramid.plane(*name).t(a, b).expect("not parallel") - t).abs() < 1e-12);
        }
    }
    // The script's misprinted right-hand sides, on a segment from (0.1, 0.2, -0.5) to
    // (0.3, -0.2, -2): each gives a point off its plane.
    let (a, b) = (DVec3::new(0.1, 0.2, -0.5), DVec3::new(0.3, -0.2, -2.0));
    let d = b - a;
    let front_misprint = (a.z + zmin) / d.z;
    let back_misprint = (a.z - 1.0) / d.z;
    let top_middle_misprint = ((a.y) + (a.z)) / -(d.y - d.z);
    assert!(!on_plane(PlaneName::Front, a + front_misprint * d));
    assert!(!on_plane(PlaneName::Back, a + back_misprint * d));
    assert!(!on_plane(PlaneName::Top, a + top_middle_misprint * d));
}

#[test]
fn the_visible_start_is_recomputed_when_te_is_above_0() {
    // The script's Clip3D recomputes P0 only if tmin > 1, which never holds; tmin > 0 is meant.
    let input = presets::perspective_crossing();
    let mut stepper = LiangBarsky3d::stepper(&input).expect("valid");
    let mut out = Vec::new();
    while stepper.step(&mut out).is_some() {}
    let [p0, _] = out[0].segment.expect("visible");
    assert_ne!(p0.to_array(), input.from);
    assert!(
        ViewVolume::perspective(-0.25)
            .expect("valid")
            .contains(p0 + DVec3::new(0.0, 0.0, 1e-12))
    );
    assert!(
        (p0.z + 1.0).abs() < 1e-12,
        "moved onto the back plane: {p0:?}"
    );
}

#[test]
fn m_maps_the_pyramid_onto_the_box() {
    for zmin in [-0.25, -0.5, -0.9] {
        let pyramid = ViewVolume::perspective(zmin).expect("valid");
        let parallel = ViewVolume::parallel();
        for front in [true, false] {
            for (sx, sy) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
                let image = m_point(pyramid.corner(sx, sy, front), zmin);
                assert!(
                    close(image, parallel.corner(sx, sy, front)),
                    "{zmin} {image:?}"
                );
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Inputs, presets and pictures.

#[test]
fn bad_inputs_name_their_field() {
    let cs = Registered::<CohenSutherland3d>::boxed();
    let homogeneous = Registered::<Homogeneous>::boxed();
    let error = |algorithm: &dyn stepwise_core::Algorithm, text: &str| {
        algorithm
            .start_text(text)
            .err()
            .unwrap_or_else(|| panic!("{text} refused"))
            .to_string()
    };
    for (text, field) in [
        (
            r#"{"volume": "perspective", "from": [0, 0, -1], "to": [0, 0, 0]}"#,
            "`zmin`",
        ),
        (
            r#"{"volume": "perspective", "zmin": 0, "from": [0, 0, -1], "to": [0, 0, 0]}"#,
            "`zmin`",
        ),
        (
            r#"{"volume": "perspective", "zmin": -1, "from": [0, 0, -1], "to": [0, 0, 0]}"#,
            "`zmin`",
        ),
        (
            r#"{"volume": "perspective", "zmin": 0.5, "from": [0, 0, -1], "to": [0, 0, 0]}"#,
            "`zmin`",
        ),
        (
            r#"{"volume": "cube", "from": [0, 0, -1], "to": [0, 0, 0]}"#,
            "`volume`",
        ),
        (
            r#"{"volume": "parallel", "from": [0, 0], "to": [0, 0, 0]}"#,
            "`from`",
        ),
        (
            r#"{"volume": "parallel", "from": [0, 0, 2e7], "to": [0, 0, 0]}"#,
            "`from[2]`",
        ),
        (
            r#"{"volume": "parallel", "from": [0, 0, 0], "to": [0, 0, 0], "w": 1}"#,
            "`w`",
        ),
    ] {
        let message = error(cs.as_ref(), text);
        assert!(message.contains(field), "{text}: {message}");
    }
    assert!(
        cs.start_text(r#"{"volume": "parallel", "zmin": 7, "from": [0, 0, -1], "to": [0, 0, 0]}"#)
            .is_ok(),
        "zmin is ignored for the box"
    );
    for (text, field) in [
        (r#"{"from": [0, 0, -1], "to": [0, 0, 0]}"#, "`zmin`"),
        (
            r#"{"zmin": -1, "from": [0, 0, -1], "to": [0, 0, 0]}"#,
            "`zmin`",
        ),
        (
            r#"{"zmin": -0.5, "from": [0, 0], "to": [0, 0, 0]}"#,
            "`from`",
        ),
        (
            r#"{"zmin": -0.5, "from": [0, 0, 0], "to": [1, 2, 3, 4, 5]}"#,
            "`to`",
        ),
        (
            r#"{"zmin": -0.5, "from": [0, 0, 0, 0], "to": [0, 0, 0]}"#,
            "`from`",
        ),
        (
            r#"{"zmin": -0.5, "from": [0, 0, 0, 1e9], "to": [0, 0, 0]}"#,
            "`from[3]`",
        ),
    ] {
        let message = error(homogeneous.as_ref(), text);
        assert!(message.contains(field), "{text}: {message}");
    }
    // Non-finite numbers cannot come through JSON; typed inputs are checked too.
    let nan = Line3ClipInput {
        volume: Volume::Parallel,
        zmin: None,
        from: [f64::NAN, 0.0, 0.0],
        to: [0.0; 3],
    };
    assert!(CohenSutherland3d::stepper(&nan).is_err());
    assert!(LiangBarsky3d::stepper(&nan).is_err());
    let nan = HomogeneousClipInput {
        zmin: f64::NAN,
        from: vec![0.0; 3],
        to: vec![0.0; 3],
    };
    assert!(Homogeneous::stepper(&nan).is_err());
}

#[test]
fn every_step_of_the_presets_draws_and_describes_itself() {
    fn walk(mut run: Box<dyn Run>) -> serde_json::Value {
        let total = run.total_steps();
        let lines = run.listing().len();
        assert!(run.events().iter().all(|e| usize::from(e.line) < lines));
        let mut decided_at = None;
        for step in 0..=total {
            run.seek(step);
            let info = run.info();
            assert!(!info.narration.is_empty());
            let scene = run.scene();
            let flat = scene.flattened(None);
            assert!(!flat.shapes.is_empty());
            let output = run.output();
            if output["accepted"].is_null() {
                assert!(decided_at.is_none(), "decided, then undecided");
            } else {
                decided_at.get_or_insert(step);
            }
        }
        assert_eq!(decided_at, Some(total), "decided by the last step");
        run.output()
    }
    let line_presets = [
        presets::perspective_crossing(),
        presets::parallel_crossing(),
        presets::perspective_bottom(),
        presets::perspective_miss(),
    ];
    for input in &line_presets {
        let value = serde_json::to_value(input).expect("serialisable");
        let cs = walk(
            Registered::<CohenSutherland3d>::boxed()
                .start(&value)
                .expect("valid"),
        );
        let lb = walk(
            Registered::<LiangBarsky3d>::boxed()
                .start(&value)
                .expect("valid"),
        );
        assert_eq!(cs["accepted"], lb["accepted"]);
    }
    for input in [
        homogeneous_presets::perspective_segment(),
        homogeneous_presets::negative_w_point(),
        homogeneous_presets::negative_w_segment(),
        homogeneous_presets::through_infinity(),
    ] {
        let value = serde_json::to_value(&input).expect("serialisable");
        let output = walk(
            Registered::<Homogeneous>::boxed()
                .start(&value)
                .expect("valid"),
        );
        assert_eq!(output["accepted"], true, "{input:?}");
    }
    // The homogeneous example is the pyramid's preset segment, as Liang-Barsky clips it.
    let example = Homogeneous::example_input();
    let (pieces, _) = homogeneous_result(&example);
    let lb = line_result::<LiangBarsky3d>(&Line3ClipInput {
        volume: Volume::Perspective,
        zmin: Some(example.zmin),
        from: [example.from[0], example.from[1], example.from[2]],
        to: [example.to[0], example.to[1], example.to[2]],
    })
    .expect("visible");
    let image = lb.map(|p| m_point(p, example.zmin));
    assert!(same_pieces(&pieces, &[image]));
}
