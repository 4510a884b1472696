//! What one step did.

use serde::Serialize;

/// How much a step matters for navigation: the player's "next milestone" skips to the next step whose
/// level is at least [`Milestone::Write`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Milestone {
    /// One line of pseudocode executed, nothing written.
    Line = 0,
    /// Something written to the output (a pixel, a span, a clipped edge).
    Write = 1,
    /// A phase of the algorithm begins or ends (a region switch, the end of the run).
    Phase = 2,
}

impl Milestone {
    /// The level as a small number (0, 1, 2), as printed by the CLI.
    pub const fn level(self) -> u8 {
        self as u8
    }
}

/// The compact record a [`crate::Stepper`] returns from every step: which line ran and how important
/// the step is. Everything wordier is computed on demand by [`crate::Stepper::info`], so a run to the
/// end does no formatting.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StepEvent {
    /// Index into the algorithm's [`crate::Listing`] of the line executed.
    pub line: u16,
    /// The step's milestone level.
    pub milestone: Milestone,
}

impl StepEvent {
    /// A step that executed `line` (a line named by [`crate::listing!`], or its index) at level
    /// `milestone`.
    pub fn new(line: impl Into<u16>, milestone: Milestone) -> Self {
        Self {
            line: line.into(),
            milestone,
        }
    }
}

/// A variable's value as shown in the variables table and printed by the CLI.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum VarValue {
    /// An integer.
    Int(i64),
    /// A real number.
    Real(f64),
    /// A truth value.
    Bool(bool),
    /// Anything else, already formatted (a point, a choice such as `E`).
    Text(String),
}

impl std::fmt::Display for VarValue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Int(v) => write!(f, "{v}"),
            Self::Real(v) => write!(f, "{}", format_real(*v)),
            Self::Bool(v) => write!(f, "{v}"),
            Self::Text(v) => f.write_str(v),
        }
    }
}

/// Formats a real number compactly: integers without a fraction, others with up to four decimals.
pub(crate) fn format_real(value: f64) -> String {
    // -0 (from a product with a negative zero) reads as a different number; show 0.
    let value = if value == 0.0 { 0.0 } else { value };
    if value.fract() == 0.0 && value.abs() < 1e15 {
        format!("{value:.0}")
    } else {
        let text = format!("{value:.4}");
        let text = text.trim_end_matches('0').trim_end_matches('.');
        // A tiny negative number rounds to "-0".
        if text == "-0" { "0" } else { text }.to_owned()
    }
}

impl From<i64> for VarValue {
    fn from(v: i64) -> Self {
        Self::Int(v)
    }
}
impl From<i32> for VarValue {
    fn from(v: i32) -> Self {
        Self::Int(i64::from(v))
    }
}
impl From<f64> for VarValue {
    fn from(v: f64) -> Self {
        Self::Real(v)
    }
}
impl From<bool> for VarValue {
    fn from(v: bool) -> Self {
        Self::Bool(v)
    }
}
impl From<&str> for VarValue {
    fn from(v: &str) -> Self {
        Self::Text(v.to_owned())
    }
}
impl From<String> for VarValue {
    fn from(v: String) -> Self {
        Self::Text(v)
    }
}

/// One row of the variables table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Var {
    /// The variable's name as in the listing (`d`, `incNE`, `x`).
    pub name: &'static str,
    /// Its value after the step.
    pub value: VarValue,
    /// Whether the step changed it (filled in by the [`crate::Timeline`]).
    pub changed: bool,
}

/// A data table shown beside the listing (an edge table, an outcode table), with the row the step
/// changed highlighted.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct Table {
    /// What the table holds, e.g. `AET (y = 8)`.
    pub title: String,
    /// Column headings.
    pub columns: Vec<&'static str>,
    /// The rows, each with one cell per column.
    pub rows: Vec<Vec<String>>,
    /// The row the last step wrote, read or removed.
    pub highlight: Option<usize>,
}

impl Table {
    /// `rows` (the first of `total`) with a last row `... n more` when some were left out: long
    /// tables show their head and a count, so a step's info stays small.
    pub fn capped(mut rows: Vec<Vec<String>>, total: usize) -> Vec<Vec<String>> {
        if total > rows.len() {
            let columns = rows.first().map_or(1, Vec::len);
            let mut last = vec![format!("... {} more", total - rows.len())];
            last.resize(columns, String::new());
            rows.push(last);
        }
        rows
    }
}

/// A plot of curves (a spectrum, the eye's efficiency): a scene panel, which the app draws with
/// `egui_plot` and exports draw as a scene ([`Plot::to_scene`]).
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct Plot {
    /// What the plot shows.
    pub title: String,
    /// The horizontal axis, e.g. `λ / nm`.
    pub x_label: String,
    /// The vertical axis.
    pub y_label: String,
    /// The curves, drawn in order.
    pub series: Vec<Series>,
}

/// One curve of a [`Plot`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Series {
    /// Its name in the legend.
    pub name: String,
    /// The points, in order of x.
    pub points: Vec<[f64; 2]>,
    /// Its colour.
    pub role: crate::Role,
    /// Whether the area under the curve is filled (an integral's part so far).
    pub filled: bool,
    /// Dashed rather than solid (a curve not in use).
    pub dashed: bool,
}

/// The wordy description of the state after a step: narration, variables and tables.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct StepInfo {
    /// One sentence saying what the step did and why, e.g. `d = -3 <= 0, so choose E`.
    pub narration: String,
    /// The algorithm's variables in listing order.
    pub vars: Vec<Var>,
    /// Data tables, if the algorithm keeps any.
    pub tables: Vec<Table>,
}

impl StepInfo {
    /// Info with a narration and no variables yet.
    pub fn new(narration: impl Into<String>) -> Self {
        Self {
            narration: narration.into(),
            vars: Vec::new(),
            tables: Vec::new(),
        }
    }

    /// Adds a variable (builder style).
    #[must_use]
    pub fn var(mut self, name: &'static str, value: impl Into<VarValue>) -> Self {
        self.vars.push(Var {
            name,
            value: value.into(),
            changed: false,
        });
        self
    }

    /// Marks every variable whose value differs from the same-named one in `before` (or that
    /// `before` lacks) as changed.
    pub fn mark_changed_since(&mut self, before: &Self) {
        for var in &mut self.vars {
            var.changed = before
                .vars
                .iter()
                .find(|old| old.name == var.name)
                .is_none_or(|old| old.value != var.value);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reals_print_compactly() {
        assert_eq!(format_real(-3.0), "-3");
        assert_eq!(format_real(1.25), "1.25");
        assert_eq!(format_real(0.1 + 0.2), "0.3");
    }

    #[test]
    fn changed_marks_follow_values() {
        let before = StepInfo::new("a").var("d", 1).var("x", 0);
        let mut after = StepInfo::new("b").var("d", 3).var("x", 0).var("y", 2);
        after.mark_changed_since(&before);
        let changed: Vec<bool> = after.vars.iter().map(|v| v.changed).collect();
        assert_eq!(changed, [true, false, true]);
    }
}
