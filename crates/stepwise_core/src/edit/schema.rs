//! The schema editor: an input's fields as `stepwise describe` prints them.

use serde::Serialize;

use super::{ChoiceOption, Edit, Editor, Field, Lines, Missing, Number, Place, Polygons};

/// The kind of a field, as the schema names it.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum FieldKind {
    /// Whole numbers.
    Integers {
        /// How many.
        count: usize,
    },
    /// Reals.
    Reals {
        /// How many.
        count: usize,
    },
    /// A variable number of reals.
    RealList {
        /// Fewest.
        fewest: usize,
        /// Most.
        most: usize,
    },
    /// One of some options.
    Choice {
        /// The options.
        options: Vec<ChoiceOption>,
    },
    /// Yes or no.
    Flag,
    /// Polygons.
    Polygons {
        /// Components per vertex.
        dim: usize,
    },
    /// A list of records, one per line (`|` between them in links).
    Lines {
        /// How a line is written.
        syntax: &'static str,
    },
}

/// One field as `stepwise describe` prints it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FieldSchema {
    /// Path in the JSON input.
    pub name: &'static str,
    /// Share-link key.
    pub key: &'static str,
    /// Label.
    pub label: &'static str,
    /// What it holds.
    #[serde(flatten)]
    pub kind: FieldKind,
    /// Component names, where it has several.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub components: Vec<&'static str>,
    /// The range of its numbers.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub range: Option<[f64; 2]>,
    /// Dragged values (fields and handles) round to multiples of this; absent: not rounded.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub snap: Option<f64>,
    /// Whether the input may leave it out.
    pub optional: bool,
    /// Where its drag handles sit.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub handle: Option<Place>,
}

/// Collects an input's fields.
#[derive(Debug, Default)]
pub struct Schema {
    /// The fields, in order.
    pub fields: Vec<FieldSchema>,
    optional_next: bool,
}

impl Schema {
    /// The fields of `input`.
    pub fn of(input: &mut dyn Edit) -> Vec<FieldSchema> {
        let mut schema = Self::default();
        input.edit(&mut schema);
        schema.fields
    }

    fn push(&mut self, field: &Field, kind: FieldKind, count: usize, number: Option<&Number>) {
        let optional = std::mem::take(&mut self.optional_next) || field.missing != Missing::Refused;
        self.fields.push(FieldSchema {
            name: field.name,
            key: field.key,
            label: field.label,
            kind,
            components: if count > 1 {
                field.components.iter().take(count).copied().collect()
            } else {
                Vec::new()
            },
            range: number.map(|n| [n.min, n.max]),
            snap: number.map(|n| n.snap).filter(|snap| *snap > 0.0),
            optional,
            handle: field.handle,
        });
    }
}

impl Editor for Schema {
    fn integers(&mut self, field: &Field, values: &mut [i64], number: &Number) {
        let count = values.len();
        self.push(field, FieldKind::Integers { count }, count, Some(number));
    }

    fn reals(&mut self, field: &Field, values: &mut [f64], number: &Number) {
        let count = values.len();
        self.push(field, FieldKind::Reals { count }, count, Some(number));
    }

    fn real_list(
        &mut self,
        field: &Field,
        _: &mut Vec<f64>,
        counts: (usize, usize),
        number: &Number,
    ) {
        let kind = FieldKind::RealList {
            fewest: counts.0,
            most: counts.1,
        };
        self.push(field, kind, counts.1, Some(number));
    }

    fn choice(&mut self, field: &Field, _: &mut usize, options: &[ChoiceOption]) {
        let kind = FieldKind::Choice {
            options: options.to_vec(),
        };
        self.push(field, kind, 1, None);
    }

    fn flag(&mut self, field: &Field, _: &mut bool) {
        self.push(field, FieldKind::Flag, 1, None);
    }

    fn polygons(&mut self, field: &Field, polygons: &mut Polygons, number: &Number) {
        let kind = FieldKind::Polygons { dim: polygons.dim };
        self.push(field, kind, polygons.dim, Some(number));
    }

    fn optional(&mut self, _: &Field, present: &mut bool) -> bool {
        // Describe the value even when the example input leaves it out.
        *present = true;
        self.optional_next = true;
        true
    }

    fn lines(&mut self, field: &Field, value: &mut dyn Lines) {
        let kind = FieldKind::Lines {
            syntax: value.syntax(),
        };
        self.push(field, kind, 1, None);
    }
}
