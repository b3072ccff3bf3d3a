//! modelDescription.xml for FMI 2.0 and FMI 3.0 (arrays, and one scalar per element),
//! generated from [`Model::info`] and [`Model::variables`], with start values read from a
//! default instance. Output is deterministic (table order, no timestamps) so the committed
//! copies can be compared.

use std::collections::BTreeSet;
use std::ffi::{c_char, c_int, CString};
use std::path::Path;
use std::sync::OnceLock;

use crate::logger::CATEGORIES;
use crate::model::{InstanceContext, Model};
use crate::rules::{check_combination, default_initial, effective_initial, has_start, RuleError};
use crate::units;
use crate::value_refs::{element_name, ValueRefs, FMI3_SCALAR_BASE};
use crate::variable::{Causality, Initial, VarType, Variability, Variable};
use quadfmi_fmi_types::xml::{document, Element};

const GENERATION_TOOL: &str = "quadfmi-fmi-export";

/// One start value element.
#[derive(Clone, Debug, PartialEq)]
enum Start {
    Float(f64),
    Int(i32),
    Bool(bool),
    Text(String),
}

impl Start {
    fn attr(&self) -> String {
        match self {
            // Debug formatting is the shortest text that reads back to the same double.
            Start::Float(x) => format!("{x:?}"),
            Start::Int(i) => i.to_string(),
            Start::Bool(b) => b.to_string(),
            Start::Text(s) => s.clone(),
        }
    }
}

/// Why a model's table or its committed descriptions are refused.
#[derive(Debug)]
pub enum DescriptionError {
    /// The table or info breaks a rule of the standard's XML schema or of this layer (the
    /// message names the culprit).
    Invalid(String),
    /// A causality, variability or `initial` the standard does not allow.
    Rule(RuleError),
    /// The default instance cannot give a start value (the message names the element).
    Start(String),
    /// A committed description could not be written.
    Write(std::path::PathBuf, std::io::Error),
    /// Committed descriptions that differ from the generated ones, or cannot be read.
    Stale(Vec<String>),
}

impl std::fmt::Display for DescriptionError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            DescriptionError::Invalid(why) | DescriptionError::Start(why) => f.write_str(why),
            DescriptionError::Rule(e) => write!(f, "{e}"),
            DescriptionError::Write(path, e) => write!(f, "writing {}: {e}", path.display()),
            DescriptionError::Stale(files) => {
                write!(f, "{}; run the test again with UPDATE_MODEL_DESCRIPTION=1 to regenerate", files.join("; "))
            }
        }
    }
}

impl std::error::Error for DescriptionError {}

impl From<RuleError> for DescriptionError {
    fn from(e: RuleError) -> Self {
        DescriptionError::Rule(e)
    }
}

/// Start values of every variable that declares one, read from `M::new(default)`.
fn start_values<M: Model>() -> Result<Vec<Option<Vec<Start>>>, DescriptionError> {
    let mut model = M::new(&InstanceContext::default())
        .map_err(|e| DescriptionError::Start(format!("creating the default instance: {e}")))?;
    let mut all = Vec::new();
    for var in M::variables() {
        if !has_start(var) {
            all.push(None);
            continue;
        }
        let mut values = Vec::with_capacity(var.len());
        for i in 0..var.len() {
            let read =
                |e: crate::ModelError| DescriptionError::Start(format!("start of '{}': {e}", element_name(var, i)));
            let value = match var.ty {
                VarType::Float64 => Start::Float(model.get_f64(var.id, i).map_err(read)?),
                VarType::Int32 => Start::Int(model.get_i32(var.id, i).map_err(read)?),
                VarType::Boolean => Start::Bool(model.get_bool(var.id, i).map_err(read)?),
                VarType::String => Start::Text(model.get_string(var.id, i).map_err(read)?),
            };
            if let Start::Float(x) = value {
                if !x.is_finite() {
                    return Err(DescriptionError::Start(format!("start of '{}' is {x}", element_name(var, i))));
                }
            }
            values.push(value);
        }
        all.push(Some(values));
    }
    Ok(all)
}

/// Checks the model's table and info against the standard; the message names the culprit.
pub fn validate<M: Model>() -> Result<(), DescriptionError> {
    let invalid = DescriptionError::Invalid;
    let info = M::info();
    if info.model_identifier.is_empty() || !info.model_identifier.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
    {
        return Err(invalid(format!("modelIdentifier '{}' must be a C identifier", info.model_identifier)));
    }
    let variables = M::variables();
    let elements: usize = variables.iter().map(|v| v.len()).sum();
    if variables.len() >= FMI3_SCALAR_BASE as usize || elements >= (u32::MAX - FMI3_SCALAR_BASE) as usize {
        return Err(invalid(format!(
            "{} variables with {elements} elements do not fit the value-reference ranges",
            variables.len()
        )));
    }
    let mut names = BTreeSet::from(["time"]);
    for var in variables {
        let valid_name = var.name.chars().next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
            && var.name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
        if !valid_name {
            return Err(invalid(format!("variable name '{}' is not a structured-convention identifier", var.name)));
        }
        if !names.insert(var.name) {
            return Err(invalid(format!("variable name '{}' is used twice (or is 'time')", var.name)));
        }
        if var.is_empty() {
            return Err(invalid(format!("variable '{}' has no elements", var.name)));
        }
        check_combination(var)?;
        match (var.ty, var.unit, var.display_unit) {
            (VarType::Float64, Some(unit), display) => {
                let known = units::find(unit).ok_or_else(|| {
                    invalid(format!("variable '{}': unit '{unit}' is not in the catalogue", var.name))
                })?;
                if let Some(display) = display {
                    if !known.display.iter().any(|d| d.name == display) {
                        return Err(invalid(format!(
                            "variable '{}': '{display}' is not a display unit of '{unit}'",
                            var.name
                        )));
                    }
                }
            }
            (_, None, Some(display)) => {
                return Err(invalid(format!("variable '{}': display unit '{display}' without a unit", var.name)))
            }
            (VarType::Float64, None, None) => {}
            (_, Some(unit), _) => {
                return Err(invalid(format!("variable '{}': only Float64 variables carry a unit ('{unit}')", var.name)))
            }
            (_, None, None) => {}
        }
        for dep in var.depends_on {
            let Some(input) = variables.iter().find(|v| v.id == *dep) else {
                return Err(invalid(format!("variable '{}' depends on {dep:?}, which is not in the table", var.name)));
            };
            if input.causality != Causality::Input {
                return Err(invalid(format!(
                    "variable '{}' depends on '{}', which is not an input",
                    var.name, input.name
                )));
            }
        }
        if !var.depends_on.is_empty() && var.causality != Causality::Output {
            return Err(invalid(format!("variable '{}' declares dependencies but is not an output", var.name)));
        }
    }
    start_values::<M>()?;
    Ok(())
}

/// The `initial` attribute to write: only when declared and different from the default.
fn initial_attr<V>(var: &Variable<V>) -> Option<&'static str> {
    let default = default_initial(var.causality, var.variability);
    match var.initial {
        Some(initial) if Some(initial) != default && default.is_some() => Some(initial.as_str()),
        _ => None,
    }
}

fn quantity(unit: &str) -> Option<&'static str> {
    Some(match unit {
        "s" => "Time",
        "kg" => "Mass",
        "m" => "Length",
        "m/s" => "Velocity",
        "m/s2" => "Acceleration",
        "m/s3" => "Jerk",
        "m/s4" => "Snap",
        "rad" => "Angle",
        "rad/s" => "AngularVelocity",
        "rad/s2" => "AngularAcceleration",
        "N" => "Force",
        "N.m" => "Torque",
        "N.s" => "Impulse",
        "kg.m2" => "MomentOfInertia",
        _ => return None,
    })
}

/// A Float64 type definition: one per (unit, display unit) pair in use.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
struct FloatType {
    unit: &'static str,
    display: Option<&'static str>,
}

impl FloatType {
    fn name(&self) -> String {
        let base = quantity(self.unit).map(str::to_string).unwrap_or_else(|| self.unit.to_string());
        match self.display {
            Some(display) => format!("{base}.{display}"),
            None => base,
        }
    }

    fn of<V>(var: &Variable<V>) -> Option<FloatType> {
        match (var.ty, var.unit) {
            (VarType::Float64, Some(unit)) => Some(FloatType { unit, display: var.display_unit }),
            _ => None,
        }
    }
}

const TIME_TYPE: FloatType = FloatType { unit: "s", display: None };

/// Types and units in order of first use (time first).
fn float_types<V>(variables: &[Variable<V>]) -> (Vec<FloatType>, Vec<&'static units::Unit>) {
    let mut types = vec![TIME_TYPE];
    for ty in variables.iter().filter_map(FloatType::of) {
        if !types.contains(&ty) {
            types.push(ty);
        }
    }
    let mut used = Vec::new();
    for ty in &types {
        if let Some(unit) = units::find(ty.unit) {
            if !used.iter().any(|u: &&units::Unit| u.name == unit.name) {
                used.push(unit);
            }
        }
    }
    (types, used)
}

fn unit_definitions(units: &[&units::Unit]) -> Element {
    const BASE: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];
    let mut defs = Element::new("UnitDefinitions");
    for unit in units {
        let mut base = Element::new("BaseUnit");
        for (name, &exponent) in BASE.iter().zip(&unit.base) {
            if exponent != 0 {
                base = base.attr(name, exponent);
            }
        }
        let mut element = Element::new("Unit").attr("name", unit.name).child(base);
        for display in unit.display {
            element.push(
                Element::new("DisplayUnit")
                    .attr("name", display.name)
                    .attr("factor", format!("{:?}", display.factor))
                    .attr("offset", format!("{:?}", display.offset)),
            );
        }
        defs.push(element);
    }
    defs
}

fn log_categories() -> Element {
    let mut cats = Element::new("LogCategories");
    for (name, description) in CATEGORIES {
        cats.push(Element::new("Category").attr("name", name).attr("description", description));
    }
    cats
}

fn default_experiment(info: &crate::ModelInfo) -> Element {
    Element::new("DefaultExperiment")
        .attr("startTime", format!("{:?}", info.default_start))
        .attr("stopTime", format!("{:?}", info.default_stop))
        .attr("stepSize", format!("{:?}", info.default_step))
}

fn is_initial_unknown<V>(var: &Variable<V>) -> bool {
    let calculated = matches!(effective_initial(var), Some(Initial::Approx | Initial::Calculated));
    match var.causality {
        Causality::Output => calculated,
        Causality::CalculatedParameter => calculated,
        _ => false,
    }
}

/// The FMI 2.0 modelDescription.xml.
pub fn fmi2_xml<M: Model>() -> String {
    let info = M::info();
    let variables = M::variables();
    let refs = ValueRefs::new(variables);
    let starts = start_values::<M>().unwrap_or_else(|_| vec![None; variables.len()]);
    let (types, units) = float_types(variables);

    let mut root = Element::new("fmiModelDescription")
        .attr("fmiVersion", "2.0")
        .attr("modelName", info.model_name)
        .attr("guid", info.instantiation_token)
        .opt_attr("description", (!info.description.is_empty()).then_some(info.description))
        .attr("author", info.provenance.author)
        .attr("version", info.provenance.version)
        .attr("copyright", info.provenance.copyright)
        .attr("license", info.provenance.license)
        .attr("generationTool", GENERATION_TOOL)
        .attr("variableNamingConvention", "structured")
        .attr("numberOfEventIndicators", 0);
    root.push(
        Element::new("CoSimulation")
            .attr("modelIdentifier", info.model_identifier)
            .attr("needsExecutionTool", "false")
            .attr("canHandleVariableCommunicationStepSize", "true")
            .attr("canInterpolateInputs", "false")
            .attr("maxOutputDerivativeOrder", 0)
            .attr("canRunAsynchronuously", "false")
            .attr("canBeInstantiatedOnlyOncePerProcess", "false")
            .attr("canNotUseMemoryManagementFunctions", "true")
            .attr("canGetAndSetFMUstate", "true")
            .attr("canSerializeFMUstate", "true")
            .attr("providesDirectionalDerivative", "false"),
    );
    root.push(unit_definitions(&units));
    let mut type_defs = Element::new("TypeDefinitions");
    for ty in &types {
        type_defs.push(
            Element::new("SimpleType").attr("name", ty.name()).child(
                Element::new("Real")
                    .opt_attr("quantity", quantity(ty.unit))
                    .attr("unit", ty.unit)
                    .opt_attr("displayUnit", ty.display),
            ),
        );
    }
    root.push(type_defs);
    root.push(log_categories());
    root.push(default_experiment(info));

    let mut model_variables = Element::new("ModelVariables");
    model_variables.push(
        Element::new("ScalarVariable")
            .attr("name", "time")
            .attr("valueReference", 0)
            .attr("description", "Simulation time")
            .attr("causality", "independent")
            .attr("variability", "continuous")
            .child(Element::new("Real").attr("declaredType", TIME_TYPE.name()).attr("unit", "s")),
    );
    for (index, var) in variables.iter().enumerate() {
        for element in 0..var.len() {
            let start = starts[index].as_ref().and_then(|s| s.get(element)).map(Start::attr);
            let typed = match var.ty {
                VarType::Float64 => {
                    let declared = FloatType::of(var);
                    Element::new("Real")
                        .opt_attr("declaredType", declared.as_ref().map(FloatType::name))
                        .opt_attr("unit", var.unit)
                        .opt_attr("displayUnit", var.display_unit)
                        .opt_attr("min", var.min.map(|x| format!("{x:?}")))
                        .opt_attr("max", var.max.map(|x| format!("{x:?}")))
                        .opt_attr("start", start)
                }
                VarType::Int32 => Element::new("Integer")
                    .opt_attr("min", var.min.map(|x| x as i64))
                    .opt_attr("max", var.max.map(|x| x as i64))
                    .opt_attr("start", start),
                VarType::Boolean => Element::new("Boolean").opt_attr("start", start),
                VarType::String => Element::new("String").opt_attr("start", start),
            };
            model_variables.push(
                Element::new("ScalarVariable")
                    .attr("name", element_name(var, element))
                    .attr("valueReference", refs.fmi2_vr(index, element))
                    .opt_attr("description", (!var.description.is_empty()).then_some(var.description))
                    .attr("causality", Causality::as_str(var.causality))
                    .attr("variability", Variability::as_str(var.variability))
                    .opt_attr("initial", initial_attr(var))
                    .child(typed),
            );
        }
    }
    root.push(model_variables);

    // FMI 2.0 indices are 1-based positions in ModelVariables: time is 1, so index = VR + 1.
    let indices_of = |var_index: usize| -> Vec<String> {
        (0..variables[var_index].len()).map(|e| (refs.fmi2_vr(var_index, e) + 1).to_string()).collect()
    };
    let position = |id| variables.iter().position(|v| v.id == id);
    let mut outputs = Element::new("Outputs");
    let mut initial_unknowns = Element::new("InitialUnknowns");
    for (index, var) in variables.iter().enumerate() {
        if var.causality == Causality::Output {
            let deps: Vec<String> = var.depends_on.iter().filter_map(|&d| position(d)).flat_map(indices_of).collect();
            for i in indices_of(index) {
                outputs.push(Element::new("Unknown").attr("index", i).attr("dependencies", deps.join(" ")));
            }
        }
        if is_initial_unknown(var) {
            for i in indices_of(index) {
                initial_unknowns.push(Element::new("Unknown").attr("index", i));
            }
        }
    }
    let mut structure = Element::new("ModelStructure");
    if !variables.iter().all(|v| v.causality != Causality::Output) {
        structure.push(outputs);
    }
    if variables.iter().any(is_initial_unknown) {
        structure.push(initial_unknowns);
    }
    root.push(structure);
    document(&root)
}

/// The two shapes of the FMI 3.0 description; one library serves both
/// (see [`crate::value_refs`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fmi3Flavour {
    /// One variable per table entry, vectors and matrices as arrays (`<Dimension>`).
    Arrays,
    /// One scalar variable per element with structured names (`x[1]`, `R[1,1]`), for importers
    /// without array support; VRs from [`crate::value_refs::FMI3_SCALAR_BASE`].
    Scalars,
}

/// The FMI 3.0 modelDescription.xml with arrays.
pub fn fmi3_xml<M: Model>() -> String {
    fmi3_flavour_xml::<M>(Fmi3Flavour::Arrays)
}

/// The FMI 3.0 modelDescription.xml with one scalar per element.
pub fn fmi3_scalar_xml<M: Model>() -> String {
    fmi3_flavour_xml::<M>(Fmi3Flavour::Scalars)
}

/// One FMI 3.0 variable element: an array of extents `shape`, or a scalar (`shape` empty);
/// `start` holds its start values (every element of an array, one for a scalar).
fn fmi3_variable<V>(var: &Variable<V>, name: &str, vr: u32, shape: &[usize], start: Option<&[Start]>) -> Element {
    let joined = start.map(|values| values.iter().map(Start::attr).collect::<Vec<_>>().join(" "));
    let tag = match var.ty {
        VarType::Float64 => "Float64",
        VarType::Int32 => "Int32",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    };
    let mut element = Element::new(tag)
        .attr("name", name)
        .attr("valueReference", vr)
        .opt_attr("description", (!var.description.is_empty()).then_some(var.description))
        .attr("causality", Causality::as_str(var.causality))
        .attr("variability", Variability::as_str(var.variability))
        .opt_attr("initial", initial_attr(var));
    element = match var.ty {
        VarType::Float64 => element
            .opt_attr("declaredType", FloatType::of(var).map(|t| t.name()))
            .opt_attr("min", var.min.map(|x| format!("{x:?}")))
            .opt_attr("max", var.max.map(|x| format!("{x:?}")))
            .opt_attr("start", joined),
        VarType::Int32 => element
            .opt_attr("min", var.min.map(|x| x as i64))
            .opt_attr("max", var.max.map(|x| x as i64))
            .opt_attr("start", joined),
        VarType::Boolean => element.opt_attr("start", joined),
        VarType::String => element,
    };
    for &extent in shape {
        element.push(Element::new("Dimension").attr("start", extent));
    }
    if var.ty == VarType::String {
        for value in start.into_iter().flatten() {
            element.push(Element::new("Start").attr("value", value.attr()));
        }
    }
    element
}

/// The FMI 3.0 modelDescription.xml of one flavour.
pub fn fmi3_flavour_xml<M: Model>(flavour: Fmi3Flavour) -> String {
    let info = M::info();
    let variables = M::variables();
    let refs = ValueRefs::new(variables);
    let starts = start_values::<M>().unwrap_or_else(|_| vec![None; variables.len()]);
    let (types, units) = float_types(variables);

    let mut root = Element::new("fmiModelDescription")
        .attr("fmiVersion", "3.0")
        .attr("modelName", info.model_name)
        .attr("instantiationToken", info.instantiation_token)
        .opt_attr("description", (!info.description.is_empty()).then_some(info.description))
        .attr("author", info.provenance.author)
        .attr("version", info.provenance.version)
        .attr("copyright", info.provenance.copyright)
        .attr("license", info.provenance.license)
        .attr("generationTool", GENERATION_TOOL)
        .attr("variableNamingConvention", "structured");
    root.push(
        Element::new("CoSimulation")
            .attr("modelIdentifier", info.model_identifier)
            .attr("needsExecutionTool", "false")
            .attr("canBeInstantiatedOnlyOncePerProcess", "false")
            .attr("canGetAndSetFMUState", "true")
            .attr("canSerializeFMUState", "true")
            .attr("providesDirectionalDerivatives", "false")
            .attr("providesAdjointDerivatives", "false")
            .attr("canHandleVariableCommunicationStepSize", "true")
            .attr("maxOutputDerivativeOrder", 0)
            .attr("providesIntermediateUpdate", "false")
            .attr("canReturnEarlyAfterIntermediateUpdate", "false")
            .attr("hasEventMode", "false")
            .opt_attr("fixedInternalStepSize", info.fixed_internal_step.map(|h| format!("{h:?}"))),
    );
    root.push(unit_definitions(&units));
    let mut type_defs = Element::new("TypeDefinitions");
    for ty in &types {
        type_defs.push(
            Element::new("Float64Type")
                .attr("name", ty.name())
                .opt_attr("quantity", quantity(ty.unit))
                .attr("unit", ty.unit)
                .opt_attr("displayUnit", ty.display),
        );
    }
    root.push(type_defs);
    root.push(log_categories());
    root.push(default_experiment(info));

    let mut model_variables = Element::new("ModelVariables");
    model_variables.push(
        Element::new("Float64")
            .attr("name", "time")
            .attr("valueReference", 0)
            .attr("description", "Simulation time")
            .attr("causality", "independent")
            .attr("variability", "continuous")
            .attr("declaredType", TIME_TYPE.name()),
    );
    for (index, var) in variables.iter().enumerate() {
        let start = starts[index].as_deref();
        match flavour {
            Fmi3Flavour::Arrays => {
                model_variables.push(fmi3_variable(var, var.name, ValueRefs::fmi3_vr(index), var.shape, start))
            }
            Fmi3Flavour::Scalars => {
                for e in 0..var.len() {
                    model_variables.push(fmi3_variable(
                        var,
                        &element_name(var, e),
                        refs.fmi3_scalar_vr(index, e),
                        &[],
                        start.and_then(|s| s.get(e..=e)),
                    ));
                }
            }
        }
    }
    root.push(model_variables);

    // The VRs a table entry stands for in this flavour.
    let vrs_of = |index: usize| -> Vec<u32> {
        match flavour {
            Fmi3Flavour::Arrays => vec![ValueRefs::fmi3_vr(index)],
            Fmi3Flavour::Scalars => (0..refs.len(index)).map(|e| refs.fmi3_scalar_vr(index, e)).collect(),
        }
    };
    let position = |id| variables.iter().position(|v| v.id == id);
    let mut structure = Element::new("ModelStructure");
    for (index, var) in variables.iter().enumerate() {
        if var.causality == Causality::Output {
            let deps: Vec<String> =
                var.depends_on.iter().filter_map(|&d| position(d)).flat_map(vrs_of).map(|vr| vr.to_string()).collect();
            for vr in vrs_of(index) {
                structure.push(Element::new("Output").attr("valueReference", vr).attr("dependencies", deps.join(" ")));
            }
        }
    }
    for (index, var) in variables.iter().enumerate() {
        if is_initial_unknown(var) {
            for vr in vrs_of(index) {
                structure.push(Element::new("InitialUnknown").attr("valueReference", vr));
            }
        }
    }
    root.push(structure);
    document(&root)
}

/// Compares the generated XML with `dir/fmi2/modelDescription.xml`,
/// `dir/fmi3/modelDescription.xml` (arrays) and `dir/fmi3-scalar/modelDescription.xml` (one
/// scalar per element); with `UPDATE_MODEL_DESCRIPTION=1` rewrites them instead.
/// Also validates the table ([`validate`]).
pub fn check_committed<M: Model>(dir: &Path) -> Result<(), DescriptionError> {
    validate::<M>()?;
    let update = std::env::var("UPDATE_MODEL_DESCRIPTION").is_ok_and(|v| v == "1");
    let mut stale = Vec::new();
    let all = [("fmi2", fmi2_xml::<M>()), ("fmi3", fmi3_xml::<M>()), ("fmi3-scalar", fmi3_scalar_xml::<M>())];
    for (version, xml) in all {
        let path = dir.join(version).join("modelDescription.xml");
        if update {
            std::fs::create_dir_all(dir.join(version))
                .and_then(|()| std::fs::write(&path, &xml))
                .map_err(|e| DescriptionError::Write(path.clone(), e))?;
            continue;
        }
        match std::fs::read_to_string(&path) {
            Ok(committed) if committed == xml => {}
            Ok(_) => stale.push(format!("{} differs from the generated XML", path.display())),
            Err(e) => stale.push(format!("{} cannot be read: {e}", path.display())),
        }
    }
    if stale.is_empty() {
        Ok(())
    } else {
        Err(DescriptionError::Stale(stale))
    }
}

/// `fmi_export_model_description` code of the FMI 2.0 description.
pub const DESCRIPTION_FMI2: c_int = 2;
/// `fmi_export_model_description` code of the FMI 3.0 description with arrays.
pub const DESCRIPTION_FMI3: c_int = 3;
/// `fmi_export_model_description` code of the FMI 3.0 description with one scalar per element
/// ("3", flavour "0": a code no FMI version will take).
pub const DESCRIPTION_FMI3_SCALAR: c_int = 30;

/// Backs `fmi_export_model_description`: the XML for [`DESCRIPTION_FMI2`],
/// [`DESCRIPTION_FMI3`] or [`DESCRIPTION_FMI3_SCALAR`], built once per library (one slot each,
/// in that order); NULL for any other code.
pub fn model_description_ptr<M: Model>(code: c_int, slots: &'static [OnceLock<Option<CString>>; 3]) -> *const c_char {
    let outcome = std::panic::catch_unwind(|| {
        let (slot, make): (_, fn() -> String) = match code {
            DESCRIPTION_FMI2 => (&slots[0], fmi2_xml::<M>),
            DESCRIPTION_FMI3 => (&slots[1], fmi3_xml::<M>),
            DESCRIPTION_FMI3_SCALAR => (&slots[2], fmi3_scalar_xml::<M>),
            _ => return std::ptr::null(),
        };
        let text = slot.get_or_init(|| CString::new(make()).ok());
        text.as_ref().map_or(std::ptr::null(), |s| s.as_ptr())
    });
    outcome.unwrap_or(std::ptr::null())
}
