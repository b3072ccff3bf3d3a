//! What the importer's value references stand for in an instance, checked for type, and the
//! names that failures give them.

use quadfmi_fmi_types::FmiVersion;

use super::Instance;
use crate::failure::{CallResult, Failure};
use crate::logger::Status;
use crate::model::{Model, ModelError};
use crate::resolved::Span;
use crate::value_refs::{element_name, Target, ValueRefs};
use crate::variable::{VarType, Variable};

/// The name of elements `first..first + count` of `var`: the element's name for one, the
/// variable's for several.
pub(super) fn span_name<V: Copy>(var: &Variable<V>, first: usize, count: usize) -> String {
    if count == 1 {
        element_name(var, first)
    } else {
        var.name.to_string()
    }
}

/// A model call for a whole get or set (`what`: "reading" or "setting") that failed.
#[cold]
pub(super) fn list_failed<M: Model>(what: &str, spans: &[Span], e: ModelError) -> Failure {
    let variables = M::variables();
    let names: Vec<String> = spans
        .iter()
        .filter_map(|span| match *span {
            Span::Time => None,
            Span::Elements { var, first, count } => Some(format!("'{}'", span_name(&variables[var], first, count))),
        })
        .collect();
    Failure {
        status: if e.discard { Status::Discard } else { Status::Error },
        message: format!("{what} {}: {e}", names.join(", ")),
    }
}

/// What `vr` stands for in an instance of `M` created through `version`, checked to be of
/// type `ty`. Runs for every value reference of every get and set: the failures are built
/// out of line.
#[inline]
pub(super) fn span_of<M: Model>(refs: &ValueRefs, version: FmiVersion, vr: u32, ty: VarType) -> CallResult<Span> {
    let variables = M::variables();
    let target = match version {
        FmiVersion::Fmi2 => refs.fmi2(vr),
        FmiVersion::Fmi3 => refs.fmi3(vr),
    };
    let (actual, span) = match target {
        None => return Err(unknown_reference(vr)),
        Some(Target::Time) => (VarType::Float64, Span::Time),
        Some(Target::Element { var, element }) => (variables[var].ty, Span::Elements { var, first: element, count: 1 }),
        Some(Target::Whole { var }) => (variables[var].ty, Span::Elements { var, first: 0, count: refs.len(var) }),
    };
    if actual != ty {
        return Err(wrong_type::<M>(version, vr, span, actual, ty));
    }
    Ok(span)
}

#[cold]
pub(super) fn unknown_reference(vr: u32) -> Failure {
    Failure::error(format!("unknown value reference {vr}"))
}

#[cold]
pub(super) fn wrong_type<M: Model>(version: FmiVersion, vr: u32, span: Span, actual: VarType, ty: VarType) -> Failure {
    let name = match span {
        Span::Time => "time",
        Span::Elements { var, .. } => M::variables()[var].name,
    };
    Failure::error(format!(
        "value reference {vr} ('{name}') is of type {}, not {}",
        type_name(version, actual),
        type_name(version, ty)
    ))
}

/// The standard's name of a value type.
pub(super) fn type_name(version: FmiVersion, ty: VarType) -> &'static str {
    match version {
        FmiVersion::Fmi2 => ty.fmi2_name(),
        FmiVersion::Fmi3 => ty.fmi3_name(),
    }
}

impl<M: Model> Instance<M> {
    pub(super) fn resolve(&self, vr: u32) -> CallResult<Target> {
        let target = match self.version {
            FmiVersion::Fmi2 => self.refs.fmi2(vr),
            FmiVersion::Fmi3 => self.refs.fmi3(vr),
        };
        target.ok_or_else(|| Failure::error(format!("unknown value reference {vr}")))
    }

    /// What `vr` stands for, checked to be of type `ty`.
    pub(super) fn span(&self, vr: u32, ty: VarType) -> CallResult<Span> {
        span_of::<M>(&self.refs, self.version, vr, ty)
    }

    /// Refuses value references of a type this layer does not export (FMI 3.0 Float32, ...).
    pub fn refuse_type(&self, vrs: &[u32], type_name: &str) -> CallResult<Status> {
        match vrs.first() {
            None => Ok(Status::Ok),
            Some(&vr) => {
                self.resolve(vr)?;
                Err(Failure::error(format!(
                    "value reference {vr} is not of type {type_name}: this FMU has no {type_name} variables"
                )))
            }
        }
    }

    /// Number of elements behind `vrs` of type `ty` (FMI 3.0 `nValues`).
    pub fn element_count(&self, vrs: &[u32], ty: VarType) -> CallResult<usize> {
        let mut count = 0;
        for &vr in vrs {
            count += match self.span(vr, ty)? {
                Span::Time => 1,
                Span::Elements { count, .. } => count,
            };
        }
        Ok(count)
    }
}
