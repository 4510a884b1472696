//! The steps of `subdivide`: clipping, the depth tests, the scan for a piece in front, the
//! recursion, display and return.

use std::rc::Rc;

use stepwise_core::{DVec2, Milestone};

use super::piece::boxes_meet;
use super::stepper::{Clipped, Entry, Frame, Last, Next, Outcome, Status, Verdict};
use super::{Line, Piece, WaItem, WeilerAthertonStepper};

impl WeilerAthertonStepper {
    pub(super) fn step_clip(&mut self) -> (Line, Milestone) {
        let Some(frame) = self.frames.last() else {
            return self.finish();
        };
        let clip = frame.clip;
        let Some(piece) = frame.list.get(frame.clipped).cloned() else {
            self.after_clipping();
            return (Line::Clip, Milestone::Line);
        };
        let piece_name = piece.name();
        let (inside, outside, how) = if piece.id == clip {
            (vec![piece], Vec::new(), Clipped::OfClip)
        } else if !boxes_meet(&piece.points, self.outline(clip)) {
            (Vec::new(), vec![piece], Clipped::Apart)
        } else {
            let (inside, outside) = match self.outcome(|s| s.clip_piece(&piece, clip)) {
                Outcome::Clip { inside, outside } => (inside, outside),
                Outcome::Cut(_) => (Vec::new(), vec![Rc::clone(&piece)]),
            };
            let how = Clipped::Parts {
                inside: inside.iter().map(|p| p.name()).collect(),
                outside: outside.iter().map(|p| p.name()).collect(),
            };
            (inside, outside, how)
        };
        if let Some(frame) = self.frames.last_mut() {
            frame.clipped += 1;
            frame.inside.extend(inside.into_iter().map(|piece| Entry {
                status: if piece.id == clip {
                    Status::OfClip
                } else {
                    Status::Untested
                },
                piece,
            }));
            frame.outside.extend(outside);
        }
        self.last = Last::Clipped {
            piece: piece_name,
            how,
        };
        self.after_clipping();
        (Line::Clip, Milestone::Line)
    }

    /// After a clip: clip the next piece, or go on to the depth tests.
    fn after_clipping(&mut self) {
        let Some(frame) = self.frames.last_mut() else {
            return;
        };
        if frame.clipped < frame.list.len() {
            self.next = Next::Clip;
            return;
        }
        frame.cursor = 0;
        self.next = Next::Test;
        self.advance_test();
    }

    /// Moves the cursor to the next untested inside piece, or on to the scan when none is left.
    fn advance_test(&mut self) {
        let Some(frame) = self.frames.last_mut() else {
            return;
        };
        while frame
            .inside
            .get(frame.cursor)
            .is_some_and(|e| e.status != Status::Untested)
        {
            frame.cursor += 1;
        }
        if frame.cursor >= frame.inside.len() {
            self.next = Next::Scan;
        }
    }

    pub(super) fn step_test(&mut self) -> (Line, Milestone) {
        let Some(frame) = self.frames.last() else {
            return self.finish();
        };
        let (clip, index) = (frame.clip, frame.cursor);
        let Some(entry) = frame.inside.get(index).cloned() else {
            self.next = Next::Scan;
            return (Line::DeleteBehind, Milestone::Line);
        };
        let piece = entry.piece;
        let points: Vec<(DVec2, f64)> = piece
            .points
            .iter()
            .map(|p| (*p, self.depth(piece.id, *p) - self.depth(clip, *p)))
            .collect();
        let (low, high) = points
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), (_, dz)| {
                (lo.min(*dz), hi.max(*dz))
            });
        let tolerance = self.fixed.tolerance;
        // Equal depths count as behind: the clip polygon wins ties.
        let (verdict, replacement) = if low >= -tolerance {
            (Verdict::Behind, Vec::new())
        } else if high <= tolerance {
            (Verdict::InFront, vec![Rc::clone(&piece)])
        } else {
            let front = match self.outcome(|s| s.cut_piece(&piece, clip)) {
                Outcome::Cut(front) => front,
                Outcome::Clip { .. } => Vec::new(),
            };
            (
                Verdict::Cut(front.iter().map(|p| p.name()).collect()),
                front,
            )
        };
        if let Some(frame) = self.frames.last_mut() {
            let kept = replacement.len();
            frame.inside.splice(
                index..=index,
                replacement.into_iter().map(|piece| Entry {
                    piece,
                    status: Status::InFront,
                }),
            );
            frame.cursor = index + kept;
        }
        self.last = Last::Tested {
            piece: piece.name(),
            points,
            verdict,
        };
        self.next = Next::Test;
        self.advance_test();
        (Line::DeleteBehind, Milestone::Line)
    }

    pub(super) fn step_scan(&mut self) -> (Line, Milestone) {
        let stack: Vec<usize> = self.stack().collect();
        let Some(frame) = self.frames.last_mut() else {
            return self.finish();
        };
        let mut found = None;
        let mut stacked = Vec::new();
        for (index, entry) in frame.inside.iter_mut().enumerate() {
            match entry.status {
                Status::InFront if stack.contains(&entry.piece.id) => {
                    entry.status = Status::Stacked;
                    stacked.push(entry.piece.name());
                }
                Status::InFront if found.is_none() => found = Some(index),
                Status::Stacked => stacked.push(entry.piece.name()),
                _ => {}
            }
        }
        let found_name = found
            .and_then(|i| frame.inside.get(i))
            .map(|e| e.piece.name());
        if let Some(index) = found {
            self.next = Next::Push(index);
        } else {
            frame.cursor = 0;
            self.next = if frame.inside.is_empty() {
                Next::Return
            } else {
                Next::Display
            };
        }
        self.last = Last::Scanned {
            found: found_name,
            stacked,
        };
        (Line::Scan, Milestone::Line)
    }

    pub(super) fn step_push(&mut self, index: usize) -> (Line, Milestone) {
        let Some(frame) = self.frames.last_mut() else {
            return self.finish();
        };
        let pushed = frame.clip;
        let Some(entry) = frame.inside.get(index) else {
            self.next = Next::Scan;
            return (Line::Push, Milestone::Line);
        };
        let (clip, piece) = (entry.piece.id, entry.piece.name());
        let list: Vec<Rc<Piece>> = frame.inside.drain(..).map(|e| e.piece).collect();
        frame.cursor = 0;
        self.frames.push(Frame {
            clip,
            list,
            clipped: 0,
            inside: Vec::new(),
            outside: Vec::new(),
            cursor: 0,
        });
        self.last = Last::Pushed { pushed, piece };
        self.next = Next::Enter;
        (Line::Push, Milestone::Line)
    }

    pub(super) fn step_display(&mut self, out: &mut Vec<WaItem>) -> (Line, Milestone) {
        let Some(frame) = self.frames.last_mut() else {
            return self.finish();
        };
        let Some(entry) = frame.inside.get(frame.cursor).cloned() else {
            self.next = Next::Return;
            return (Line::Display, Milestone::Line);
        };
        frame.cursor += 1;
        if frame.cursor >= frame.inside.len() {
            self.next = Next::Return;
        }
        out.push(WaItem::Drawn(Rc::clone(&entry.piece)));
        self.drawn += 1;
        self.last = Last::Displayed {
            piece: entry.piece,
            status: entry.status,
        };
        (Line::Display, Milestone::Write)
    }

    pub(super) fn step_return(&mut self) -> (Line, Milestone) {
        let Some(frame) = self.frames.pop() else {
            return self.finish();
        };
        self.last = Last::Returned {
            clip: frame.clip,
            outside: frame.outside.len(),
        };
        if let Some(parent) = self.frames.last_mut() {
            // The caller's in list is this call's out list.
            let parent_clip = parent.clip;
            parent.inside = frame
                .outside
                .into_iter()
                .map(|piece| Entry {
                    status: if piece.id == parent_clip {
                        Status::OfClip
                    } else {
                        Status::InFront
                    },
                    piece,
                })
                .collect();
            parent.cursor = 0;
            self.next = Next::Pop;
        } else {
            self.list = frame.outside;
            self.next = Next::Loop;
        }
        (Line::Return, Milestone::Phase)
    }

    /// Ends a run whose state went wrong (never expected): nothing more happens.
    pub(super) fn finish(&mut self) -> (Line, Milestone) {
        self.next = Next::Done;
        self.last = Last::Done;
        (Line::Loop, Milestone::Phase)
    }
}
