//! The share-link editors: an input's fields written as `key=value` parameters and read back.

use super::text::{parse_polygons, parse_reals, polygons_text, reals_text, shorten};
use super::{ChoiceOption, Edit, Editor, Field, Lines, Missing, Number, Polygons};

/// Writes an input's share-link parameters, in the order of its fields.
#[derive(Debug, Default)]
pub struct LinkWriter {
    /// The parameters written so far.
    pub params: Vec<(String, String)>,
}

impl LinkWriter {
    fn push(&mut self, field: &Field, value: String) {
        self.params.push((field.key.to_owned(), value));
    }
}

impl Editor for LinkWriter {
    fn integers(&mut self, field: &Field, values: &mut [i64], _: &Number) {
        let text = values
            .iter()
            .map(i64::to_string)
            .collect::<Vec<_>>()
            .join(",");
        self.push(field, text);
    }

    fn reals(&mut self, field: &Field, values: &mut [f64], _: &Number) {
        self.push(field, reals_text(values));
    }

    fn real_list(&mut self, field: &Field, values: &mut Vec<f64>, _: (usize, usize), _: &Number) {
        self.push(field, reals_text(values));
    }

    fn choice(&mut self, field: &Field, selected: &mut usize, options: &[ChoiceOption]) {
        if field.omit_first && *selected == 0 {
            return;
        }
        if let Some(option) = options.get(*selected) {
            self.push(field, option.name.clone());
        }
    }

    fn flag(&mut self, field: &Field, value: &mut bool) {
        self.push(field, if *value { "1" } else { "0" }.to_owned());
    }

    fn polygons(&mut self, field: &Field, polygons: &mut Polygons, _: &Number) {
        self.push(field, polygons_text(polygons, "|"));
    }

    fn optional(&mut self, _: &Field, present: &mut bool) -> bool {
        *present
    }

    /// Lines joined by `|`, their words by `,`: a link holds no spaces, which would end it where
    /// it is pasted.
    fn lines(&mut self, field: &Field, value: &mut dyn Lines) {
        let lines: Vec<String> = value
            .lines()
            .iter()
            .map(|line| line.split_whitespace().collect::<Vec<_>>().join(","))
            .collect();
        self.push(field, lines.join("|"));
    }
}

/// Reads an input's fields from share-link parameters into an input that starts as the
/// example input. The first problem is kept in `error`; fields after it are left alone.
#[derive(Debug)]
pub struct LinkReader<'a> {
    params: &'a [(String, String)],
    /// Keys read so far, to report keys that belong to no field.
    used: Vec<&'static str>,
    /// The first problem found.
    pub error: Option<String>,
}

impl<'a> LinkReader<'a> {
    /// A reader of `params`.
    pub fn new(params: &'a [(String, String)]) -> Self {
        Self {
            params,
            used: Vec::new(),
            error: None,
        }
    }

    /// Reads `input` from the parameters; fails on the first bad or unknown parameter.
    pub fn read(params: &[(String, String)], input: &mut dyn Edit) -> Result<(), String> {
        let mut reader = LinkReader::new(params);
        input.edit(&mut reader);
        if let Some(error) = reader.error {
            return Err(error);
        }
        if let Some((key, _)) = params
            .iter()
            .find(|(key, _)| !reader.used.contains(&key.as_str()))
        {
            return Err(format!(
                "the link has `{}`, which this algorithm does not take",
                shorten(key)
            ));
        }
        Ok(())
    }

    /// The value of the field's key; records a missing required key as the error.
    fn value(&mut self, field: &Field) -> Option<&'a str> {
        if self.error.is_some() {
            return None;
        }
        self.used.push(field.key);
        let found = self
            .params
            .iter()
            .find(|(key, _)| key == field.key)
            .map(|(_, value)| value.as_str());
        if found.is_none() && field.missing == Missing::Refused {
            self.error = Some(format!("the link lacks `{}` ({})", field.key, field.label));
        }
        found
    }

    fn fail(&mut self, field: &Field, text: &str, expected: &str) {
        self.error = Some(format!(
            "`{}={}` is not {expected}",
            field.key,
            shorten(text)
        ));
    }
}

/// "2 whole numbers x,y" and the like, for messages.
fn expected(count: usize, kind: &str, field: &Field) -> String {
    let names = field
        .components
        .iter()
        .take(count)
        .copied()
        .collect::<Vec<_>>()
        .join(",");
    if count == 1 {
        format!("a {kind}")
    } else {
        format!("{count} {kind}s {names}")
    }
}

impl Editor for LinkReader<'_> {
    fn integers(&mut self, field: &Field, values: &mut [i64], _: &Number) {
        let Some(text) = self.value(field) else {
            return;
        };
        let parsed: Option<Vec<i64>> = text.split(',').map(|s| s.trim().parse().ok()).collect();
        match parsed {
            Some(parsed) if parsed.len() == values.len() => values.copy_from_slice(&parsed),
            _ => self.fail(field, text, &expected(values.len(), "whole number", field)),
        }
    }

    fn reals(&mut self, field: &Field, values: &mut [f64], _: &Number) {
        let Some(text) = self.value(field) else {
            return;
        };
        match parse_reals(text) {
            Some(parsed) if parsed.len() == values.len() => values.copy_from_slice(&parsed),
            _ => self.fail(field, text, &expected(values.len(), "number", field)),
        }
    }

    fn real_list(
        &mut self,
        field: &Field,
        values: &mut Vec<f64>,
        (fewest, most): (usize, usize),
        _: &Number,
    ) {
        let Some(text) = self.value(field) else {
            return;
        };
        match parse_reals(text) {
            Some(parsed) if (fewest..=most).contains(&parsed.len()) => *values = parsed,
            _ => self.fail(
                field,
                text,
                &format!("{fewest} to {most} numbers separated by commas"),
            ),
        }
    }

    fn choice(&mut self, field: &Field, selected: &mut usize, options: &[ChoiceOption]) {
        let Some(text) = self.value(field) else {
            if field.missing == Missing::FirstOption {
                *selected = 0;
            }
            return;
        };
        if let Some(index) = options.iter().position(|option| option.name == text) {
            *selected = index;
        } else {
            let names: Vec<&str> = options.iter().map(|o| o.name.as_str()).collect();
            self.fail(field, text, &format!("one of {}", names.join(", ")));
        }
    }

    fn flag(&mut self, field: &Field, value: &mut bool) {
        let Some(text) = self.value(field) else {
            return;
        };
        match text {
            "1" | "true" => *value = true,
            "0" | "false" => *value = false,
            _ => self.fail(field, text, "1 or 0"),
        }
    }

    fn polygons(&mut self, field: &Field, polygons: &mut Polygons, _: &Number) {
        let Some(text) = self.value(field) else {
            return;
        };
        match parse_polygons(text, polygons.dim) {
            Ok(parsed) => *polygons = parsed,
            Err(message) => {
                self.error = Some(format!("`{}`: {message}", field.key));
            }
        }
    }

    fn optional(&mut self, field: &Field, present: &mut bool) -> bool {
        if self.error.is_some() {
            return false;
        }
        *present = self.params.iter().any(|(key, _)| key == field.key);
        if !*present {
            self.used.push(field.key);
        }
        *present
    }

    fn lines(&mut self, field: &Field, value: &mut dyn Lines) {
        let Some(text) = self.value(field) else {
            return;
        };
        let text = text.replace(',', " ");
        let lines: Vec<&str> = text.split(['|', '\n']).collect();
        if let Err(message) = value.set_lines(&lines) {
            self.error = Some(format!("`{}`: {message}", field.key));
        }
    }
}
