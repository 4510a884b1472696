//! Errors for input that a user typed, pasted or dragged.

/// Why an input was refused. Every variant names what was wrong so that the CLI can print one line
/// and the app can show the message beside the field.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum InputError {
    /// The text is not JSON at all.
    #[error("malformed JSON: {0}")]
    Syntax(String),

    /// A field is missing, has the wrong type, or holds a value outside its documented range.
    #[error("field `{field}`: {problem}")]
    Field {
        /// Path of the field, e.g. `from[0]` or `radius`; `input` for the object as a whole.
        field: String,
        /// What is wrong with it, in plain words.
        problem: String,
    },

    /// A share link that cannot be read (a missing or malformed parameter).
    #[error("{0}")]
    Link(String),

    /// The input is valid but would run for more steps than a timeline keeps.
    #[error("the input needs more than {limit} steps; choose smaller coordinates")]
    TooManySteps {
        /// The step limit that was hit.
        limit: usize,
    },
}

impl InputError {
    /// A problem with one named field.
    pub fn field(field: impl Into<String>, problem: impl Into<String>) -> Self {
        Self::Field {
            field: field.into(),
            problem: problem.into(),
        }
    }

    /// Checks that `value` lies within `-bound..=bound`, naming `field` otherwise.
    pub fn check_bound(field: &str, value: i64, bound: i64) -> Result<(), Self> {
        if (-bound..=bound).contains(&value) {
            Ok(())
        } else {
            Err(Self::field(
                field,
                format!("{value} is outside the allowed range -{bound}..={bound}"),
            ))
        }
    }

    /// Checks that `value` lies within `0..=bound`, naming `field` otherwise.
    pub fn check_non_negative(field: &str, value: i64, bound: i64) -> Result<(), Self> {
        if value < 0 {
            Err(Self::field(
                field,
                format!("{value} is negative; it must be at least 0"),
            ))
        } else if value > bound {
            Err(Self::field(
                field,
                format!("{value} is larger than the allowed maximum {bound}"),
            ))
        } else {
            Ok(())
        }
    }
}
