//! The set of milestone steps of a run, kept as one bit per step.

use crate::Milestone;

/// Which steps of a run are milestones. Every step costs one bit (a million-pixel line costs
/// 375 KB instead of a list entry per pixel); the rare [`Milestone::Phase`] steps are listed apart.
#[derive(Debug, Clone, Default)]
pub struct Milestones {
    /// Bit `k` is set when step `k` (1-based) has a level of at least [`Milestone::Write`].
    bits: Vec<u64>,
    /// Steps of level [`Milestone::Phase`], ascending.
    phases: Vec<usize>,
    /// How many bits are set.
    count: usize,
}

impl Milestones {
    /// Makes room for steps up to `last_step`, so that [`Milestones::mark`] need not grow the set.
    pub(crate) fn reserve_through(&mut self, last_step: usize) {
        let words = last_step / 64 + 1;
        if self.bits.len() < words {
            self.bits.resize(words, 0);
        }
    }

    /// Records the level of `step`, counting it; steps must come in ascending order, and after a
    /// [`Milestones::reserve_through`] that covers them. Runs are built through
    /// [`Milestones::record`]; the tests mark single steps with this as its reference.
    #[cfg(test)]
    pub(crate) fn mark(&mut self, step: usize, level: Milestone) {
        if level >= Milestone::Write {
            if let Some(bits) = self.bits.get_mut(step / 64) {
                *bits |= 1 << (step % 64);
                self.count += 1;
            }
            if level == Milestone::Phase {
                self.phases.push(step);
            }
        }
    }

    /// Marks the steps after `first` as `run` runs them, one call of the recorder it is given per
    /// step, in order; returns what `run` returns. The step and its word of bits stay in locals
    /// (registers), and the word is stored once per 64 steps: a run of a million pixels marks a
    /// million steps, and with the word and the count in memory each mark waited for the store of
    /// the one before it.
    #[inline]
    pub(crate) fn record<R>(
        &mut self,
        first: usize,
        run: impl FnOnce(&mut Recorder<'_>) -> R,
    ) -> R {
        let word_index = (first + 1) / 64;
        let word = self.bits.get(word_index).copied().unwrap_or(0);
        let mut recorder = Recorder {
            milestones: self,
            step: first,
            word_index,
            word,
        };
        let result = run(&mut recorder);
        recorder.store();
        result
    }

    /// Stores `word` as the bits of word `index`, counting the bits it adds (it holds the stored
    /// ones too); a word past the reserved ones is dropped, like a single mark past them.
    #[inline]
    fn store_word(&mut self, index: usize, word: u64) {
        if let Some(stored) = self.bits.get_mut(index) {
            self.count += (word.count_ones().saturating_sub(stored.count_ones())) as usize;
            *stored |= word;
        }
    }

    /// Drops the room reserved past `last_step`.
    pub(crate) fn finish(&mut self, last_step: usize) {
        self.bits.truncate(last_step / 64 + 1);
        self.bits.shrink_to_fit();
    }

    /// Number of milestone steps.
    pub fn len(&self) -> usize {
        self.count
    }

    /// Whether the run has no milestones.
    pub fn is_empty(&self) -> bool {
        self.count == 0
    }

    /// Whether `step` is a milestone.
    pub fn contains(&self, step: usize) -> bool {
        self.bits
            .get(step / 64)
            .is_some_and(|bits| bits & (1 << (step % 64)) != 0)
    }

    /// The level of `step`: [`Milestone::Line`] for ordinary steps.
    pub fn level(&self, step: usize) -> Milestone {
        if !self.contains(step) {
            Milestone::Line
        } else if self.phases.binary_search(&step).is_ok() {
            Milestone::Phase
        } else {
            Milestone::Write
        }
    }

    /// The first milestone step after `step`.
    pub fn next_after(&self, step: usize) -> Option<usize> {
        let start = step + 1;
        let mut word_index = start / 64;
        let mut bits = self.bits.get(word_index)? & (u64::MAX << (start % 64));
        loop {
            if bits != 0 {
                return Some(word_index * 64 + bits.trailing_zeros() as usize);
            }
            word_index += 1;
            bits = *self.bits.get(word_index)?;
        }
    }

    /// The last milestone step before `step`.
    pub fn previous_before(&self, step: usize) -> Option<usize> {
        let end = step.checked_sub(1)?;
        let last_word = self.bits.len().checked_sub(1)?;
        let (mut word_index, mut bits) = if end / 64 > last_word {
            (last_word, *self.bits.get(last_word)?)
        } else {
            // Keep only the bits of steps up to `end` in its word.
            let shift = 63 - end % 64;
            let word = self
                .bits
                .get(end / 64)
                .map_or(0, |bits| (bits << shift) >> shift);
            (end / 64, word)
        };
        loop {
            if bits != 0 {
                return Some(word_index * 64 + 63 - bits.leading_zeros() as usize);
            }
            word_index = word_index.checked_sub(1)?;
            bits = *self.bits.get(word_index)?;
        }
    }

    /// The first [`Milestone::Phase`] step after `step` (a polygon, a region, the end of a run):
    /// the coarse level a lecturer moves through a long run by.
    pub fn next_phase_after(&self, step: usize) -> Option<usize> {
        let index = self.phases.partition_point(|&phase| phase <= step);
        self.phases.get(index).copied()
    }

    /// The last [`Milestone::Phase`] step before `step`.
    pub fn previous_phase_before(&self, step: usize) -> Option<usize> {
        let index = self.phases.partition_point(|&phase| phase < step);
        index
            .checked_sub(1)
            .and_then(|index| self.phases.get(index).copied())
    }

    /// Every milestone step in `first..=last` with its level, ascending.
    pub fn in_range(
        &self,
        first: usize,
        last: usize,
    ) -> impl Iterator<Item = (usize, Milestone)> + '_ {
        let mut next = if self.contains(first) {
            Some(first)
        } else {
            self.next_after(first)
        };
        std::iter::from_fn(move || {
            let step = next.filter(|&step| step <= last)?;
            next = self.next_after(step);
            Some((step, self.level(step)))
        })
    }

    /// Heap bytes held.
    pub fn heap_bytes(&self) -> usize {
        self.bits.capacity() * size_of::<u64>() + self.phases.capacity() * size_of::<usize>()
    }
}

/// Marks consecutive steps for [`Milestones::record`].
pub(crate) struct Recorder<'a> {
    milestones: &'a mut Milestones,
    /// The last step marked.
    step: usize,
    /// The word the next step's bit goes to, and its bits so far.
    word_index: usize,
    word: u64,
}

impl Recorder<'_> {
    /// Records the level of the next step.
    #[inline]
    pub(crate) fn mark_next(&mut self, level: Milestone) {
        self.step += 1;
        if self.step.is_multiple_of(64) {
            self.milestones.store_word(self.word_index, self.word);
            self.word_index = self.step / 64;
            self.word = self
                .milestones
                .bits
                .get(self.word_index)
                .copied()
                .unwrap_or(0);
        }
        if level >= Milestone::Write {
            self.word |= 1 << (self.step % 64);
            if level == Milestone::Phase {
                self.milestones.phases.push(self.step);
            }
        }
    }

    fn store(&mut self) {
        self.milestones.store_word(self.word_index, self.word);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Recording in runs of any length, starting at any step (word boundaries included), sets the
    /// same bits, phases and count as marking step by step.
    #[test]
    fn recorded_runs_match_steps_marked_one_by_one() {
        let mut state = 0x2545_f491_u64;
        let mut next = |below: u64| {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (state >> 33) % below
        };
        for _ in 0..200 {
            let total = 1 + usize::try_from(next(700)).expect("small");
            let levels: Vec<Milestone> = (0..total)
                .map(|_| match next(10) {
                    0 => Milestone::Phase,
                    1..=3 => Milestone::Write,
                    _ => Milestone::Line,
                })
                .collect();
            let mut one_by_one = Milestones::default();
            one_by_one.reserve_through(total);
            for (k, level) in levels.iter().enumerate() {
                one_by_one.mark(k + 1, *level);
            }
            let mut recorded = Milestones::default();
            let mut done = 0;
            while done < total {
                let length = usize::try_from(next(140)).expect("small").min(total - done);
                recorded.reserve_through(done + length);
                recorded.record(done, |recorder| {
                    for level in &levels[done..done + length] {
                        recorder.mark_next(*level);
                    }
                });
                done += length;
            }
            assert_eq!(recorded.bits, one_by_one.bits);
            assert_eq!(recorded.phases, one_by_one.phases);
            assert_eq!(recorded.count, one_by_one.count);
        }
    }

    #[test]
    fn navigation_matches_a_plain_list() {
        let steps = [1_usize, 2, 63, 64, 65, 127, 128, 500, 1000];
        let mut milestones = Milestones::default();
        milestones.reserve_through(1000);
        for step in 1..=1000 {
            let level = match step {
                500 => Milestone::Phase,
                _ if steps.contains(&step) => Milestone::Write,
                _ => Milestone::Line,
            };
            milestones.mark(step, level);
        }
        milestones.finish(1000);
        assert_eq!(milestones.len(), steps.len());
        for probe in 0..1100 {
            let next = steps.iter().copied().find(|&s| s > probe);
            let previous = steps.iter().rev().copied().find(|&s| s < probe);
            assert_eq!(milestones.next_after(probe), next, "after {probe}");
            assert_eq!(
                milestones.previous_before(probe),
                previous,
                "before {probe}"
            );
        }
        let listed: Vec<usize> = milestones.in_range(0, 2000).map(|(s, _)| s).collect();
        assert_eq!(listed, steps);
        let some: Vec<(usize, Milestone)> = milestones.in_range(64, 500).collect();
        assert_eq!(
            some,
            [
                (64, Milestone::Write),
                (65, Milestone::Write),
                (127, Milestone::Write),
                (128, Milestone::Write),
                (500, Milestone::Phase)
            ]
        );
        assert_eq!(milestones.level(3), Milestone::Line);
    }

    #[test]
    fn phases_are_a_coarser_level() {
        let phases = [10_usize, 11, 300, 999];
        let mut milestones = Milestones::default();
        milestones.reserve_through(1000);
        for step in 1..=1000 {
            let level = if phases.contains(&step) {
                Milestone::Phase
            } else if step % 2 == 0 {
                Milestone::Write
            } else {
                Milestone::Line
            };
            milestones.mark(step, level);
        }
        for probe in 0..1100 {
            let next = phases.iter().copied().find(|&s| s > probe);
            let previous = phases.iter().rev().copied().find(|&s| s < probe);
            assert_eq!(milestones.next_phase_after(probe), next, "after {probe}");
            assert_eq!(
                milestones.previous_phase_before(probe),
                previous,
                "before {probe}"
            );
        }
    }
}
