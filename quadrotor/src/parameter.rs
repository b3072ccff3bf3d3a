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

/// A number as a message shows it: plainly from 1e-5 to 1e16, in scientific notation outside
/// (so that 1e-300 reads as such, not as 300 zeros).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Number(pub f64);

impl std::fmt::Display for Number {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let v = self.0;
        if v == 0.0 || !v.is_finite() || (1e-5..1e16).contains(&v.abs()) {
            write!(f, "{v}")
        } else {
            write!(f, "{v:e}")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Number;

    #[test]
    fn numbers_far_from_one_are_shown_in_scientific_notation() {
        let shown = |v: f64| Number(v).to_string();
        assert_eq!(shown(-1.0), "-1");
        assert_eq!(shown(0.02), "0.02");
        assert_eq!(shown(0.0), "0");
        assert_eq!(shown(2e6), "2000000");
        assert_eq!(shown(1e-300), "1e-300");
        assert_eq!(shown(1e-9), "1e-9");
        assert_eq!(shown(-3.5e297), "-3.5e297");
        assert_eq!(shown(f64::NAN), "NaN");
    }
}
