//! Pseudocode listings.

/// Declares an algorithm's listing with a name for each line: an enum of the lines (each
/// converts to its index, for [`crate::StepEvent::new`]) and its `LISTING`, in the same order, so
/// no step names its line by a bare number.
///
/// ```
/// stepwise_core::listing! {
///     /// The lines of a counter.
///     pub enum Line {
///         /// Start at zero.
///         Init => "n = 0",
///         /// Count one up.
///         Step => "n += 1",
///     }
/// }
/// assert_eq!(Line::LISTING.lines, ["n = 0", "n += 1"]);
/// assert_eq!(u16::from(Line::Step), 1);
/// let event = stepwise_core::StepEvent::new(Line::Step, stepwise_core::Milestone::Line);
/// assert_eq!(event.line, 1);
/// ```
#[macro_export]
macro_rules! listing {
    (
        $(#[$meta:meta])*
        $vis:vis enum $name:ident {
            $($(#[$line_meta:meta])* $line:ident => $text:expr),+ $(,)?
        }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        #[repr(u16)]
        $vis enum $name {
            $($(#[$line_meta])* $line),+
        }

        impl $name {
            /// The listing, one entry per line, in the enum's order.
            $vis const LISTING: $crate::Listing = $crate::Listing::new(&[$($text),+]);
        }

        impl ::core::convert::From<$name> for u16 {
            fn from(line: $name) -> u16 {
                line as u16
            }
        }
    };
}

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
