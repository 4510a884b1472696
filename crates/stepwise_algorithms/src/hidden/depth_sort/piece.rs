//! The pieces of the list, the tests of P against Q, and the evidence and splits they record.

use std::rc::Rc;

use stepwise_core::{DVec2, DVec3};

use super::{Apart, Line};
use crate::hidden::{Plane, face_name};

/// A polygon of the list: a whole input polygon or a piece cut from one.
#[derive(Debug, Clone, PartialEq)]
pub struct Piece {
    /// The input polygon it belongs to (its id in the output).
    pub id: usize,
    /// 0 for the whole polygon; pieces of polygon `id` are numbered 1, 2, ... as they are cut.
    pub number: usize,
    /// The vertices, a convex planar polygon.
    pub vertices: Vec<DVec3>,
    /// The original polygon's plane.
    pub plane: Plane,
    pub(super) lo: DVec3,
    pub(super) hi: DVec3,
}

impl Piece {
    pub(super) fn new(id: usize, number: usize, vertices: Vec<DVec3>, plane: Plane) -> Self {
        let lo = vertices
            .iter()
            .fold(DVec3::splat(f64::INFINITY), |m, p| m.min(*p));
        let hi = vertices
            .iter()
            .fold(DVec3::splat(f64::NEG_INFINITY), |m, p| m.max(*p));
        Self {
            id,
            number,
            vertices,
            plane,
            lo,
            hi,
        }
    }

    /// `P2` for a whole polygon, `P2.1` for its first piece.
    pub fn name(&self) -> String {
        if self.number == 0 {
            face_name(self.id)
        } else {
            format!("{}.{}", face_name(self.id), self.number)
        }
    }

    /// The smallest coordinates of the vertices.
    pub fn min(&self) -> DVec3 {
        self.lo
    }

    /// The largest coordinates of the vertices.
    pub fn max(&self) -> DVec3 {
        self.hi
    }

    /// The projection onto the image plane.
    pub fn projected(&self) -> Vec<DVec2> {
        self.vertices.iter().map(|p| p.truncate()).collect()
    }

    pub(super) fn centroid(&self) -> DVec3 {
        self.vertices.iter().copied().sum::<DVec3>() / self.vertices.len().max(1) as f64
    }
}

/// What depth sort writes.
#[derive(Debug, Clone, PartialEq)]
pub enum DepthSortItem {
    /// A polygon or piece drawn over the frame buffer, in drawing order.
    Drawn(Rc<Piece>),
    /// The list is empty.
    Finished,
}

/// The tests, in the order they run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TestKind {
    /// 1: P lies entirely beyond Q in depth.
    Depth,
    /// 2: the x extents do not overlap.
    XExtent,
    /// 3: the y extents do not overlap.
    YExtent,
    /// 4: P entirely on the far side of Q's plane.
    PBehindQ,
    /// 5: Q entirely on the viewer's side of P's plane.
    QBeforeP,
    /// 6: the projections do not overlap.
    Projections,
    /// 4': Q entirely on the far side of P's plane.
    QBehindP,
    /// 5': P entirely on the viewer's side of Q's plane.
    PBeforeQ,
}

impl TestKind {
    pub(super) const ALL: [Self; 8] = [
        Self::Depth,
        Self::XExtent,
        Self::YExtent,
        Self::PBehindQ,
        Self::QBeforeP,
        Self::Projections,
        Self::QBehindP,
        Self::PBeforeQ,
    ];

    /// The test's number as the script counts: `1` to `6`, `4'`, `5'`.
    pub fn label(self) -> &'static str {
        match self {
            Self::Depth => "1",
            Self::XExtent => "2",
            Self::YExtent => "3",
            Self::PBehindQ => "4",
            Self::QBeforeP => "5",
            Self::Projections => "6",
            Self::QBehindP => "4'",
            Self::PBeforeQ => "5'",
        }
    }

    pub(super) fn question(self) -> &'static str {
        match self {
            Self::Depth => "P.zmin >= Q.zmax",
            Self::XExtent => "x extents apart",
            Self::YExtent => "y extents apart",
            Self::PBehindQ => "P beyond Q's plane",
            Self::QBeforeP => "Q on the viewer's side of P's plane",
            Self::Projections => "projections apart",
            Self::QBehindP => "Q beyond P's plane",
            Self::PBeforeQ => "P on the viewer's side of Q's plane",
        }
    }

    pub(super) fn line(self) -> Line {
        match self {
            Self::Depth => Line::Depth,
            Self::XExtent => Line::XExtent,
            Self::YExtent => Line::YExtent,
            Self::PBehindQ => Line::PBehindQ,
            Self::QBeforeP => Line::QBeforeP,
            Self::Projections => Line::Projections,
            Self::QBehindP => Line::QBehindP,
            Self::PBeforeQ => Line::PBeforeQ,
        }
    }
}

/// One entry of the list.
#[derive(Debug, Clone)]
pub(super) struct Entry {
    pub(super) piece: Rc<Piece>,
    pub(super) marked: bool,
}

/// What a plane test evaluated: the plane of one polygon at the vertices of the other.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct PlaneValues {
    /// Whose plane (its name and equation).
    pub(super) owner: String,
    pub(super) equation: String,
    /// Whose vertices.
    pub(super) subject: String,
    pub(super) vertices: Vec<DVec3>,
    pub(super) values: Vec<f64>,
    /// The sign the viewer's side has (0 for a plane seen edge-on).
    pub(super) viewer_sign: f64,
    pub(super) tolerance: f64,
}

impl PlaneValues {
    pub(super) fn side(&self, value: f64) -> Side {
        if value.abs() <= self.tolerance || self.viewer_sign == 0.0 {
            Side::On
        } else if (value > 0.0) == (self.viewer_sign > 0.0) {
            Side::Viewer
        } else {
            Side::Far
        }
    }

    pub(super) fn all_on(&self, wanted: Side) -> bool {
        self.viewer_sign != 0.0
            && self
                .values
                .iter()
                .all(|v| matches!(self.side(*v), Side::On) || self.side(*v) == wanted)
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Side {
    Viewer,
    Far,
    On,
}

impl Side {
    pub(super) fn text(self) -> &'static str {
        match self {
            Self::Viewer => "viewer's side",
            Self::Far => "far side",
            Self::On => "on the plane",
        }
    }
}

/// The evidence a test looked at.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Evidence {
    /// Two intervals of one axis: P's and Q's.
    Extents {
        axis: &'static str,
        p: (f64, f64),
        q: (f64, f64),
    },
    Plane(PlaneValues),
    /// Why the projections are apart, or `None` when they overlap.
    Separation {
        apart: Option<Apart>,
    },
}

/// How a cycle or a crossing was resolved.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct SplitRecord {
    pub(super) cut: String,
    pub(super) by: String,
    pub(super) pieces: [String; 2],
    /// The cut line's endpoints.
    pub(super) chord: Option<[DVec3; 2]>,
    pub(super) reason: SplitReason,
}

/// Why a polygon was split.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum SplitReason {
    /// P and Q cross each other's planes: neither order is safe.
    Crossing,
    /// Q was marked: a cycle, and P crosses Q's plane or Q crosses P's.
    Cycle,
    /// A cycle in which neither P nor Q crosses the other's plane: another polygon of the cycle
    /// crosses the plane of another.
    ElsewhereInCycle,
}
