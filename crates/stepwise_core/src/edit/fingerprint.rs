//! An input's every value, exactly: the app tells whether an edit changed its input by comparing
//! fingerprints, without the input's JSON form (whose serializers the web module leaves out).

use super::{ChoiceOption, Edit, Editor, Field, Lines, Number, Polygons};

/// Every value an input's fields hold, in field order: integers, the bits of reals (so that
/// `0.1 + 0.2` and `0.3` differ, and any drag counts), choices by index, flags, the presence of
/// optional fields, list lengths and the text of line lists. Two inputs of one algorithm are the
/// same exactly when their fingerprints are.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Fingerprint {
    words: Vec<u64>,
    text: String,
}

impl Fingerprint {
    /// The fingerprint of `input`.
    pub fn of(input: &mut dyn Edit) -> Self {
        let mut fingerprint = Self::default();
        input.edit(&mut fingerprint);
        fingerprint
    }

    fn reals<'a>(&mut self, values: impl IntoIterator<Item = &'a f64>) {
        self.words
            .extend(values.into_iter().map(|value| value.to_bits()));
    }
}

impl Editor for Fingerprint {
    fn integers(&mut self, _: &Field, values: &mut [i64], _: &Number) {
        self.words.extend(
            values
                .iter()
                .map(|&value| u64::from_ne_bytes(value.to_ne_bytes())),
        );
    }

    fn reals(&mut self, _: &Field, values: &mut [f64], _: &Number) {
        self.reals(values.iter());
    }

    fn real_list(&mut self, _: &Field, values: &mut Vec<f64>, _: (usize, usize), _: &Number) {
        self.words.push(values.len() as u64);
        self.reals(values.iter());
    }

    fn choice(&mut self, _: &Field, selected: &mut usize, _: &[ChoiceOption]) {
        self.words.push(*selected as u64);
    }

    fn flag(&mut self, _: &Field, value: &mut bool) {
        self.words.push(u64::from(*value));
    }

    fn polygons(&mut self, _: &Field, polygons: &mut Polygons, _: &Number) {
        self.words.push(polygons.polygons.len() as u64);
        for polygon in &polygons.polygons {
            self.words.push(polygon.len() as u64);
            self.reals(polygon.iter().flatten());
        }
    }

    fn optional(&mut self, _: &Field, present: &mut bool) -> bool {
        self.words.push(u64::from(*present));
        *present
    }

    fn lines(&mut self, _: &Field, value: &mut dyn Lines) {
        let lines = value.lines();
        self.words.push(lines.len() as u64);
        for line in lines {
            self.text.push_str(&line);
            self.text.push('\n');
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A point, an optional radius and a list of rotations written as lines.
    #[derive(Clone)]
    struct Input {
        at: [f64; 2],
        radius: Option<f64>,
        steps: Vec<String>,
    }

    struct Steps<'a>(&'a mut Vec<String>);

    impl Lines for Steps<'_> {
        fn syntax(&self) -> &'static str {
            "rotate degrees"
        }
        fn lines(&self) -> Vec<String> {
            self.0.clone()
        }
        fn set_lines(&mut self, lines: &[&str]) -> Result<(), String> {
            *self.0 = lines.iter().map(|line| (*line).to_owned()).collect();
            Ok(())
        }
    }

    impl Edit for Input {
        fn edit(&mut self, editor: &mut dyn Editor) {
            const AT: Field = Field::new("at", "at");
            const RADIUS: Field = Field::new("radius", "radius");
            const STEPS: Field = Field::new("steps", "steps");
            let number = Number::range(-10.0, 10.0);
            editor.reals(&AT, &mut self.at, &number);
            let mut present = self.radius.is_some();
            if editor.optional(&RADIUS, &mut present) {
                let mut radius = self.radius.unwrap_or(1.0);
                editor.real(&RADIUS, &mut radius, &number);
                self.radius = Some(radius);
            }
            editor.lines(&STEPS, &mut Steps(&mut self.steps));
        }
    }

    #[test]
    fn any_change_of_a_value_changes_the_fingerprint_and_a_copy_does_not() {
        let mut input = Input {
            at: [0.3, 1.0],
            radius: None,
            steps: vec!["rotate 90".to_owned()],
        };
        let original = Fingerprint::of(&mut input);
        assert_eq!(Fingerprint::of(&mut input.clone()), original);
        let changes: [fn(&mut Input); 5] = [
            |input| input.at[0] = 0.1 + 0.2,
            |input| input.at[1] = -1.0,
            |input| input.radius = Some(1.0),
            |input| input.steps[0].push('0'),
            |input| input.steps.push(String::new()),
        ];
        for (index, change) in changes.iter().enumerate() {
            let mut edited = input.clone();
            change(&mut edited);
            assert_ne!(Fingerprint::of(&mut edited), original, "change {index}");
        }
    }
}
