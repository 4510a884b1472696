//! Pseudocode listings.

/// An algorithm's pseudocode, one entry per line, indented with two spaces per level.
///
/// A [`crate::StepEvent`] names the line it executed by its index in [`Listing::lines`]. The text is
/// Stepwise's own wording; variable names follow the lecture script (`d`, `incE`, `incNE`, ...).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Listing {
    /// The lines, top to bottom.
    pub lines: &'static [&'static str],
}

impl Listing {
    /// A listing from its lines.
    pub const fn new(lines: &'static [&'static str]) -> Self {
        Self { lines }
    }

    /// The number of lines.
    pub const fn len(&self) -> usize {
        self.lines.len()
    }

    /// Whether the listing has no lines.
    pub const fn is_empty(&self) -> bool {
        self.lines.is_empty()
    }
}
