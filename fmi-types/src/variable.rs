//! The attributes of a model variable, as both standards name them.

/// The value type of a variable, named as in FMI 3.0: the types the project exchanges.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum VarType {
    /// `Real` in FMI 2.0, `Float64` in FMI 3.0.
    Float64,
    /// `Integer` in FMI 2.0, `Int32` in FMI 3.0.
    Int32,
    /// `Boolean` in both.
    Boolean,
    /// `String` in both.
    String,
}

impl VarType {
    /// The element name in an FMI 2.0 `ScalarVariable` (`Real`, `Integer`, ...).
    pub fn fmi2_name(self) -> &'static str {
        match self {
            VarType::Float64 => "Real",
            VarType::Int32 => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        }
    }

    /// The element name of an FMI 3.0 variable (`Float64`, `Int32`, ...).
    pub fn fmi3_name(self) -> &'static str {
        match self {
            VarType::Float64 => "Float64",
            VarType::Int32 => "Int32",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        }
    }

    /// The type named so in FMI 2.0, if it is one of these.
    pub fn from_fmi2_name(name: &str) -> Option<VarType> {
        [VarType::Float64, VarType::Int32, VarType::Boolean, VarType::String]
            .into_iter()
            .find(|t| t.fmi2_name() == name)
    }

    /// The type named so in FMI 3.0, if it is one of these.
    pub fn from_fmi3_name(name: &str) -> Option<VarType> {
        [VarType::Float64, VarType::Int32, VarType::Boolean, VarType::String]
            .into_iter()
            .find(|t| t.fmi3_name() == name)
    }
}

/// FMI causality.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Causality {
    /// Set by the importer before initialisation (or while stepping, if tunable).
    Parameter,
    /// Computed from parameters during initialisation.
    CalculatedParameter,
    /// Set by the importer at any time.
    Input,
    /// Computed by the model; read by the importer.
    Output,
    /// Internal, exposed for inspection only.
    Local,
    /// The independent variable (time).
    Independent,
    /// FMI 3.0 structural parameter (e.g. an array size).
    StructuralParameter,
}

impl Causality {
    const ALL: [Causality; 7] = [
        Causality::Parameter,
        Causality::CalculatedParameter,
        Causality::Input,
        Causality::Output,
        Causality::Local,
        Causality::Independent,
        Causality::StructuralParameter,
    ];

    /// The attribute value in modelDescription.xml.
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
            Causality::StructuralParameter => "structuralParameter",
        }
    }

    /// The causality an attribute value names.
    pub fn from_name(name: &str) -> Option<Causality> {
        Causality::ALL.into_iter().find(|c| c.as_str() == name)
    }
}

/// FMI variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Fixed after initialisation.
    Fixed,
    /// Changes only at communication points when the importer sets it.
    Tunable,
    /// Changes only at discrete instants (sampled outputs, integer modes).
    Discrete,
    /// Changes continuously with time.
    Continuous,
}

impl Variability {
    const ALL: [Variability; 5] = [
        Variability::Constant,
        Variability::Fixed,
        Variability::Tunable,
        Variability::Discrete,
        Variability::Continuous,
    ];

    /// The attribute value in modelDescription.xml.
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }

    /// The variability an attribute value names.
    pub fn from_name(name: &str) -> Option<Variability> {
        Variability::ALL.into_iter().find(|v| v.as_str() == name)
    }
}

/// FMI `initial` attribute.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Initial {
    /// The start value is used as given.
    Exact,
    /// The start value is a guess.
    Approx,
    /// Computed by the model; no start value is declared.
    Calculated,
}

impl Initial {
    /// The attribute value in modelDescription.xml.
    pub fn as_str(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_name_reads_back_as_what_wrote_it() {
        for c in Causality::ALL {
            assert_eq!(Causality::from_name(c.as_str()), Some(c));
        }
        for v in Variability::ALL {
            assert_eq!(Variability::from_name(v.as_str()), Some(v));
        }
        for t in [VarType::Float64, VarType::Int32, VarType::Boolean, VarType::String] {
            assert_eq!(VarType::from_fmi2_name(t.fmi2_name()), Some(t));
            assert_eq!(VarType::from_fmi3_name(t.fmi3_name()), Some(t));
        }
        assert_eq!(Causality::from_name("Input"), None, "names are case-sensitive");
        assert_eq!(VarType::from_fmi3_name("Real"), None);
    }
}
