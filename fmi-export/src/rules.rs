//! The standard's rules on causality, variability and `initial`: which combinations exist,
//! what `initial` defaults to, and when the importer may set a variable.
//!
//! FMI 2.0 section 2.2.7 and FMI 3.0 section 2.4.7.4 give the same table for the causalities
//! and variabilities this layer uses.

use std::fmt;

use crate::variable::{Causality, Initial, Variability, Variable};

/// A table entry the standard (or this layer) does not allow; each names the variable.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum RuleError {
    /// A causality this layer does not export (`independent`, `structuralParameter`).
    Unsupported(&'static str, Causality),
    /// A causality/variability pair that does not exist in FMI.
    NoSuchPair(&'static str, Causality, Variability),
    /// A continuous variable that is not Float64.
    ContinuousNotFloat(&'static str),
    /// An `initial` the pair does not allow.
    InitialNotAllowed(&'static str, Initial, Causality, Variability),
}

impl fmt::Display for RuleError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RuleError::Unsupported(name, c) => {
                write!(f, "variable '{name}': causality {c:?} is not exported by this layer")
            }
            RuleError::NoSuchPair(name, c, v) => {
                write!(f, "variable '{name}': causality {c:?} with variability {v:?} does not exist in FMI")
            }
            RuleError::ContinuousNotFloat(name) => {
                write!(f, "variable '{name}': only Float64 variables can be continuous")
            }
            RuleError::InitialNotAllowed(name, i, c, v) => {
                write!(f, "variable '{name}': initial {i:?} is not allowed for causality {c:?}, variability {v:?}")
            }
        }
    }
}

impl std::error::Error for RuleError {}

/// The phase of an instance as far as setting values is concerned.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SetPhase {
    /// After instantiate, before initialisation.
    Instantiated,
    /// Inside initialisation mode.
    Initialization,
    /// Stepping (FMI 2.0 stepComplete, FMI 3.0 Step Mode).
    Stepping,
}

/// The `initial` the standard assumes when the attribute is absent, or `None` where the
/// attribute must not be written at all (inputs, the independent variable).
pub fn default_initial(causality: Causality, variability: Variability) -> Option<Initial> {
    use Causality::*;
    use Variability::*;
    match (causality, variability) {
        (Input | Independent, _) => None,
        (_, Constant) => Some(Initial::Exact),
        (Parameter | StructuralParameter, _) => Some(Initial::Exact),
        (CalculatedParameter, _) => Some(Initial::Calculated),
        (Output | Local, _) => Some(Initial::Calculated),
    }
}

/// The `initial` values the standard allows for a causality/variability pair.
pub fn allowed_initials(causality: Causality, variability: Variability) -> &'static [Initial] {
    use Causality::*;
    use Initial::*;
    use Variability::*;
    match (causality, variability) {
        (Input | Independent, _) => &[],
        (_, Constant) => &[Exact],
        (Parameter | StructuralParameter, _) => &[Exact],
        (CalculatedParameter, _) => &[Approx, Calculated],
        (Local, Fixed | Tunable) => &[Approx, Calculated],
        (Output | Local, _) => &[Exact, Approx, Calculated],
    }
}

/// Checks that the pair exists in the standard; the message names the variable.
pub fn check_combination<V>(var: &Variable<V>) -> Result<(), RuleError> {
    use Causality::*;
    use Variability::*;
    if matches!(var.causality, Independent | StructuralParameter) {
        // The layer declares `time` itself and has no arrays of variable size.
        return Err(RuleError::Unsupported(var.name, var.causality));
    }
    let ok = match (var.causality, var.variability) {
        (Parameter | CalculatedParameter, Fixed | Tunable) => true,
        (Parameter | CalculatedParameter, _) => false,
        (Input, Discrete | Continuous) => true,
        (Input, _) => false,
        (Output, Constant | Discrete | Continuous) => true,
        (Output, _) => false,
        (Local, _) => true,
        (Independent | StructuralParameter, _) => false,
    };
    if !ok {
        return Err(RuleError::NoSuchPair(var.name, var.causality, var.variability));
    }
    if var.variability == Continuous && var.ty != crate::VarType::Float64 {
        return Err(RuleError::ContinuousNotFloat(var.name));
    }
    if let Some(initial) = var.initial {
        if !allowed_initials(var.causality, var.variability).contains(&initial) {
            return Err(RuleError::InitialNotAllowed(var.name, initial, var.causality, var.variability));
        }
    }
    Ok(())
}

/// The `initial` in effect (declared or default); `None` for inputs.
pub fn effective_initial<V>(var: &Variable<V>) -> Option<Initial> {
    var.initial.or(default_initial(var.causality, var.variability))
}

/// Whether the variable carries a start value in modelDescription.xml.
pub fn has_start<V>(var: &Variable<V>) -> bool {
    var.causality == Causality::Input || matches!(effective_initial(var), Some(Initial::Exact | Initial::Approx))
}

/// Whether the importer may set `var` in `phase`, and if not, why (without the variable's
/// name, so that the check costs nothing on the success path).
pub fn settable<V>(var: &Variable<V>, phase: SetPhase) -> Result<(), &'static str> {
    use Causality::*;
    match var.causality {
        Output => return Err("it is an output"),
        CalculatedParameter => return Err("it is a calculated parameter"),
        _ => {}
    }
    if var.variability == Variability::Constant {
        return Err("it is a constant");
    }
    let initial = effective_initial(var);
    match phase {
        SetPhase::Instantiated => {
            if var.causality == Input || matches!(initial, Some(Initial::Exact | Initial::Approx)) {
                Ok(())
            } else {
                Err("it has no start value")
            }
        }
        SetPhase::Initialization => {
            if var.causality == Input || initial == Some(Initial::Exact) {
                Ok(())
            } else {
                Err("only inputs and variables with initial=\"exact\" may be set during initialisation")
            }
        }
        SetPhase::Stepping => match (var.causality, var.variability) {
            (Input, _) => Ok(()),
            (Parameter, Variability::Tunable) => Ok(()),
            (Parameter, _) => Err("it is a fixed parameter and initialisation is over"),
            _ => Err("only inputs and tunable parameters may be set after initialisation"),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variable::{Causality, VarType};

    fn var(causality: Causality) -> Variable<u8> {
        Variable::float64(0, "v", causality)
    }

    #[test]
    fn defaults_follow_the_standard_table() {
        assert_eq!(effective_initial(&var(Causality::Parameter)), Some(Initial::Exact));
        assert_eq!(effective_initial(&var(Causality::Output)), Some(Initial::Calculated));
        assert_eq!(effective_initial(&var(Causality::CalculatedParameter)), Some(Initial::Calculated));
        assert_eq!(effective_initial(&var(Causality::Input)), None);
        assert!(has_start(&var(Causality::Input)));
        assert!(has_start(&var(Causality::Parameter)));
        assert!(!has_start(&var(Causality::Output)));
    }

    #[test]
    fn who_may_be_set_when() {
        let fixed = var(Causality::Parameter);
        let tunable = var(Causality::Parameter).variability(Variability::Tunable);
        let input = var(Causality::Input);
        let output = var(Causality::Output);
        let calculated = var(Causality::CalculatedParameter);
        let constant = var(Causality::Output).variability(Variability::Constant);
        use SetPhase::*;
        for phase in [Instantiated, Initialization, Stepping] {
            assert!(settable(&input, phase).is_ok());
            assert!(settable(&tunable, phase).is_ok());
            assert!(settable(&output, phase).is_err());
            assert!(settable(&calculated, phase).is_err());
            assert!(settable(&constant, phase).is_err());
        }
        assert!(settable(&fixed, Instantiated).is_ok());
        assert!(settable(&fixed, Initialization).is_ok());
        let err = settable(&fixed, Stepping).unwrap_err();
        assert!(err.contains("fixed parameter"), "{err}");
    }

    #[test]
    fn impossible_combinations_are_refused() {
        assert!(check_combination(&var(Causality::Input).variability(Variability::Fixed)).is_err());
        assert!(check_combination(&var(Causality::Parameter).variability(Variability::Continuous)).is_err());
        assert!(check_combination(&var(Causality::Parameter).initial(Initial::Approx)).is_err());
        let int_cont =
            Variable::of_type(0u8, "n", VarType::Int32, Causality::Output).variability(Variability::Continuous);
        assert!(check_combination(&int_cont).is_err());
        assert!(check_combination(&var(Causality::Output).initial(Initial::Exact)).is_ok());
    }
}
