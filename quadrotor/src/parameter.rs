//! The one error of a refused parameter, shared by the plant and the controllers and named as
//! the FMUs name the variable.

/// A refused parameter: its name, its value as text and why it was refused.
#[derive(Clone, Debug, PartialEq)]
pub struct InvalidParameter {
    /// The parameter's name (FMU variable name, 1-based element index for vectors), e.g. `"m"`.
    pub name: String,
    /// The refused value, as text.
    pub value: String,
    /// The rule it broke.
    pub why: &'static str,
}

impl InvalidParameter {
    /// A refusal of `value` for `name`.
    pub fn new(name: impl Into<String>, value: impl std::fmt::Display, why: &'static str) -> Self {
        InvalidParameter { name: name.into(), value: value.to_string(), why }
    }
}

impl std::fmt::Display for InvalidParameter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "parameter '{}' = {}: {}", self.name, self.value, self.why)
    }
}

impl std::error::Error for InvalidParameter {}
