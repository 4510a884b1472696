//! Editors that make inputs rather than show them: [`Extreme`] pushes every field to an end of its
//! range and [`Blend`] moves an input part of the way toward another (the benchmarks and the
//! bounded-run test look for each algorithm's largest accepted input with them),
//! and [`Random`] fills every field with a random value, sometimes outside its range (the fuzz
//! targets feed the results to both decoders, the app's links and the CLI's JSON).

use super::{ChoiceOption, Editor, Field, Lines, Number, Polygons};

/// Sets every number to an end of its range: all to the maximum or all to the minimum, or
/// alternating from field to field (so that a line's two end points lie at opposite corners).
/// Choices take their first or last option; optional fields stay as they are (several are
/// alternatives, such as a clipping window or a clipping polygon); polygons are
/// stretched to cover the whole range; lists get their most components.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Extreme {
    /// Start at the maximum (otherwise at the minimum).
    pub toward_max: bool,
    /// Switch ends from one field to the next.
    pub alternate: bool,
    /// Choices take their last option (otherwise their first).
    pub last_choice: bool,
    /// Fields visited so far.
    visited: usize,
}

impl Extreme {
    /// The editor for one combination of ends.
    pub const fn new(toward_max: bool, alternate: bool, last_choice: bool) -> Self {
        Self {
            toward_max,
            alternate,
            last_choice,
            visited: 0,
        }
    }

    /// All eight combinations of [`Extreme::new`]'s flags.
    pub fn all() -> Vec<Self> {
        (0..8_u8)
            .map(|bits| Self::new(bits & 1 != 0, bits & 2 != 0, bits & 4 != 0))
            .collect()
    }

    /// The end the next field takes, counting the field as visited.
    fn next_end(&mut self, number: &Number) -> f64 {
        let flip = self.alternate && self.visited % 2 == 1;
        self.visited += 1;
        if self.toward_max == flip {
            number.min
        } else {
            number.max
        }
    }
}

impl Editor for Extreme {
    fn integers(&mut self, _field: &Field, values: &mut [i64], number: &Number) {
        let end = self.next_end(number);
        // An integer field's range holds whole numbers; truncation keeps a fractional end inside.
        let end = if end >= 0.0 { end.floor() } else { end.ceil() };
        values.fill(end as i64);
    }

    fn reals(&mut self, _field: &Field, values: &mut [f64], number: &Number) {
        let end = self.next_end(number);
        values.fill(end);
    }

    fn real_list(
        &mut self,
        _field: &Field,
        values: &mut Vec<f64>,
        counts: (usize, usize),
        number: &Number,
    ) {
        let end = self.next_end(number);
        values.clear();
        values.resize(counts.1, end);
    }

    fn choice(&mut self, _field: &Field, selected: &mut usize, options: &[ChoiceOption]) {
        *selected = if self.last_choice {
            options.len().saturating_sub(1)
        } else {
            0
        };
    }

    fn flag(&mut self, _field: &Field, value: &mut bool) {
        *value = self.toward_max;
    }

    fn polygons(&mut self, _field: &Field, polygons: &mut Polygons, number: &Number) {
        self.visited += 1;
        stretch(polygons, number.min, number.max);
    }

    fn optional(&mut self, _field: &Field, present: &mut bool) -> bool {
        *present
    }

    /// Records have no range to push to; they stay as they are.
    fn lines(&mut self, _field: &Field, _value: &mut dyn Lines) {}
}

/// Moves every number of an input a fraction of the way toward the numbers of another input of
/// the same type (`targets`, recorded in visiting order by [`Blend::record`]): the inputs between
/// an example and its [`Extreme`], for finding the largest one that validation accepts. Choices,
/// flags and optional fields take the target's; lists take the target's length.
pub struct Blend {
    targets: Vec<Target>,
    next: usize,
    /// How far toward the targets: 0 keeps the input, 1 makes it the target.
    pub fraction: f64,
}

/// One visited field's values.
#[derive(Debug, Clone)]
enum Target {
    Numbers(Vec<f64>),
    Choice(usize),
    Flag(bool),
    Polygons(Polygons),
    Present(bool),
    Lines(Vec<String>),
}

impl Blend {
    /// Records `target`'s values, to blend other inputs toward them.
    pub fn record(target: &mut dyn super::Edit, fraction: f64) -> Self {
        let mut recorder = Self {
            targets: Vec::new(),
            next: usize::MAX,
            fraction,
        };
        target.edit(&mut recorder);
        recorder.next = 0;
        recorder
    }

    fn recording(&self) -> bool {
        self.next == usize::MAX
    }

    fn take(&mut self) -> Option<Target> {
        let target = self.targets.get(self.next).cloned();
        self.next += 1;
        target
    }

    fn blend(&self, value: f64, target: f64) -> f64 {
        value + (target - value) * self.fraction
    }
}

impl Editor for Blend {
    fn integers(&mut self, _field: &Field, values: &mut [i64], _number: &Number) {
        if self.recording() {
            self.targets
                .push(Target::Numbers(values.iter().map(|v| *v as f64).collect()));
        } else if let Some(Target::Numbers(targets)) = self.take() {
            for (value, target) in values.iter_mut().zip(targets) {
                *value = self.blend(*value as f64, target).round() as i64;
            }
        }
    }

    fn reals(&mut self, _field: &Field, values: &mut [f64], _number: &Number) {
        if self.recording() {
            self.targets.push(Target::Numbers(values.to_vec()));
        } else if let Some(Target::Numbers(targets)) = self.take() {
            for (value, target) in values.iter_mut().zip(targets) {
                *value = self.blend(*value, target);
            }
        }
    }

    fn real_list(
        &mut self,
        _field: &Field,
        values: &mut Vec<f64>,
        _counts: (usize, usize),
        _number: &Number,
    ) {
        if self.recording() {
            self.targets.push(Target::Numbers(values.clone()));
        } else if let Some(Target::Numbers(targets)) = self.take() {
            let last = values.last().copied().unwrap_or(0.0);
            values.resize(targets.len(), last);
            for (value, target) in values.iter_mut().zip(targets) {
                *value = self.blend(*value, target);
            }
        }
    }

    fn choice(&mut self, _field: &Field, selected: &mut usize, _options: &[ChoiceOption]) {
        if self.recording() {
            self.targets.push(Target::Choice(*selected));
        } else if let Some(Target::Choice(target)) = self.take() {
            *selected = target;
        }
    }

    fn flag(&mut self, _field: &Field, value: &mut bool) {
        if self.recording() {
            self.targets.push(Target::Flag(*value));
        } else if let Some(Target::Flag(target)) = self.take() {
            *value = target;
        }
    }

    fn polygons(&mut self, _field: &Field, polygons: &mut Polygons, _number: &Number) {
        if self.recording() {
            self.targets.push(Target::Polygons(polygons.clone()));
        } else if let Some(Target::Polygons(target)) = self.take() {
            let same_shape = target.polygons.len() == polygons.polygons.len()
                && target
                    .polygons
                    .iter()
                    .zip(&polygons.polygons)
                    .all(|(a, b)| a.len() == b.len());
            if !same_shape {
                *polygons = target;
                return;
            }
            for (polygon, target) in polygons.polygons.iter_mut().zip(&target.polygons) {
                for (vertex, target) in polygon.iter_mut().zip(target) {
                    for (value, target) in vertex.iter_mut().zip(target) {
                        *value = self.blend(*value, *target);
                    }
                }
            }
        }
    }

    fn optional(&mut self, _field: &Field, present: &mut bool) -> bool {
        if self.recording() {
            self.targets.push(Target::Present(*present));
        } else if let Some(Target::Present(target)) = self.take() {
            *present = target;
        }
        *present
    }

    fn lines(&mut self, _field: &Field, value: &mut dyn Lines) {
        if self.recording() {
            self.targets.push(Target::Lines(value.lines()));
        } else if let Some(Target::Lines(target)) = self.take() {
            let lines: Vec<&str> = target.iter().map(String::as_str).collect();
            // The target's lines were written by the same type, so they read back.
            let _ = value.set_lines(&lines);
        }
    }
}

/// Maps the polygons' bounding box onto `[min, max]` on every axis they use.
fn stretch(polygons: &mut Polygons, min: f64, max: f64) {
    let dim = polygons.dim.min(3);
    for axis in 0..dim {
        let values = polygons
            .polygons
            .iter()
            .flatten()
            .map(|vertex| vertex[axis]);
        let low = values.clone().fold(f64::INFINITY, f64::min);
        let high = values.fold(f64::NEG_INFINITY, f64::max);
        if !(low.is_finite() && high.is_finite()) || high <= low {
            continue;
        }
        for vertex in polygons.polygons.iter_mut().flatten() {
            vertex[axis] = min + (vertex[axis] - low) / (high - low) * (max - min);
        }
    }
}

/// Fills every field with random values from `next` (any source of random 64-bit words): mostly
/// inside the field's range, sometimes at an end, sometimes outside it or not a finite number, so
/// that validation is exercised too. Polygons get random vertex counts, including too few.
pub struct Random<'a> {
    next: &'a mut dyn FnMut() -> u64,
}

impl<'a> Random<'a> {
    /// The editor drawing its randomness from `next`.
    pub fn new(next: &'a mut dyn FnMut() -> u64) -> Self {
        Self { next }
    }

    /// A uniform real in [0, 1).
    fn unit(&mut self) -> f64 {
        ((self.next)() >> 11) as f64 / (1_u64 << 53) as f64
    }

    /// A number for a field of `number`'s range.
    fn value(&mut self, number: &Number) -> f64 {
        let span = number.max - number.min;
        match (self.next)() % 16 {
            0 => number.min,
            1 => number.max,
            2 => number.max + span.abs().max(1.0) * self.unit(),
            3 => number.min - span.abs().max(1.0) * self.unit(),
            4 => [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e300][((self.next)() % 4) as usize],
            _ => number.min + span * self.unit(),
        }
    }
}

impl Editor for Random<'_> {
    fn integers(&mut self, _field: &Field, values: &mut [i64], number: &Number) {
        for value in values {
            let real = self.value(number);
            // Saturating: NaN becomes 0, infinities the ends of i64.
            *value = real.round() as i64;
        }
    }

    fn reals(&mut self, _field: &Field, values: &mut [f64], number: &Number) {
        for value in values {
            *value = self.value(number);
        }
    }

    fn real_list(
        &mut self,
        _field: &Field,
        values: &mut Vec<f64>,
        counts: (usize, usize),
        number: &Number,
    ) {
        let count = counts.0 + (self.next)() as usize % (counts.1 - counts.0 + 2);
        values.clear();
        for _ in 0..count {
            let value = self.value(number);
            values.push(value);
        }
    }

    fn choice(&mut self, _field: &Field, selected: &mut usize, options: &[ChoiceOption]) {
        *selected = (self.next)() as usize % options.len().max(1);
    }

    fn flag(&mut self, _field: &Field, value: &mut bool) {
        *value = (self.next)().is_multiple_of(2);
    }

    fn polygons(&mut self, _field: &Field, polygons: &mut Polygons, number: &Number) {
        let count = 1 + (self.next)() as usize % 3;
        let dim = polygons.dim.min(3);
        polygons.polygons = (0..count)
            .map(|_| {
                let vertices = (self.next)() as usize % 9;
                (0..vertices)
                    .map(|_| {
                        let mut vertex = [0.0; 3];
                        for component in vertex.iter_mut().take(dim) {
                            *component = self.value(number);
                        }
                        vertex
                    })
                    .collect()
            })
            .collect();
    }

    fn optional(&mut self, _field: &Field, present: &mut bool) -> bool {
        *present = (self.next)().is_multiple_of(2);
        *present
    }

    /// Up to five lines, each a keyword of the current lines (or garbage) followed by up to four
    /// random numbers: some read as records, most are refused, as typed text would be.
    fn lines(&mut self, _field: &Field, value: &mut dyn Lines) {
        let current = value.lines();
        let words: Vec<&str> = current
            .iter()
            .filter_map(|line| line.split_whitespace().next())
            .chain(["about", "axis", "%", ""])
            .collect();
        let number = Number::range(-1000.0, 1000.0);
        let count = (self.next)() as usize % 6;
        let lines: Vec<String> = (0..count)
            .map(|_| {
                let word = words[(self.next)() as usize % words.len()];
                let numbers = (self.next)() as usize % 5;
                let mut line = word.to_owned();
                for _ in 0..numbers {
                    line.push(' ');
                    line.push_str(&self.value(&number).to_string());
                }
                line
            })
            .collect();
        let lines: Vec<&str> = lines.iter().map(String::as_str).collect();
        // A refused line leaves the records as they were, which is what a fuzz target wants too.
        let _ = value.set_lines(&lines);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::edit::Edit;

    struct Line {
        from: [i64; 2],
        to: [i64; 2],
        kind: bool,
    }

    impl Edit for Line {
        fn edit(&mut self, e: &mut dyn Editor) {
            let pixel = Number::range(-100.0, 100.0);
            e.integers(&Field::new("from", "from").point(), &mut self.from, &pixel);
            e.integers(&Field::new("to", "to").point(), &mut self.to, &pixel);
            e.flag(&Field::new("kind", "kind"), &mut self.kind);
        }
    }

    #[test]
    fn alternating_extremes_put_a_line_corner_to_corner() {
        let mut line = Line {
            from: [1, 2],
            to: [3, 4],
            kind: false,
        };
        line.edit(&mut Extreme::new(false, true, false));
        assert_eq!((line.from, line.to), ([-100, -100], [100, 100]));
        line.edit(&mut Extreme::new(true, false, false));
        assert_eq!(
            (line.from, line.to, line.kind),
            ([100, 100], [100, 100], true)
        );
        assert_eq!(Extreme::all().len(), 8);
    }

    #[test]
    fn a_blend_moves_each_number_part_of_the_way() {
        let mut target = Line {
            from: [-100, -100],
            to: [100, 100],
            kind: true,
        };
        let mut line = Line {
            from: [0, 0],
            to: [10, 20],
            kind: false,
        };
        let mut blend = Blend::record(&mut target, 0.5);
        line.edit(&mut blend);
        assert_eq!(
            (line.from, line.to, line.kind),
            ([-50, -50], [55, 60], true)
        );
    }

    #[test]
    fn polygons_are_stretched_over_the_range() {
        let mut polygons = Polygons::from_2d([&[[0.0, 0.0], [2.0, 1.0], [1.0, 4.0]][..]]);
        stretch(&mut polygons, -10.0, 10.0);
        let close = |a: [f64; 3], b: [f64; 3]| a.iter().zip(b).all(|(a, b)| (a - b).abs() < 1e-12);
        assert!(close(polygons.polygons[0][1], [10.0, -5.0, 0.0]));
        assert!(close(polygons.polygons[0][2], [0.0, 10.0, 0.0]));
    }

    #[test]
    fn random_values_cover_inside_ends_and_outside() {
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let mut random = Random::new(&mut next);
        let number = Number::range(0.0, 1.0);
        let values: Vec<f64> = (0..1000).map(|_| random.value(&number)).collect();
        assert!(values.iter().any(|v| (0.0..1.0).contains(v) && *v != 0.0));
        assert!(values.iter().any(|v| *v > 1.0));
        assert!(values.iter().any(|v| *v < 0.0));
        assert!(values.iter().any(|v| v.is_nan()));
    }
}
