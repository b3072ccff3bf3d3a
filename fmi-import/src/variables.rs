//! Naming variables the way a system file does: `x` (a scalar, an FMI 3.0 array, or all FMI 2.0
//! structured elements `x[1]`, `x[2]`, ...), `x[2]` and `R[1,3]` (one element), and the typed
//! values a system file can give them.

use crate::description::{ModelDescription, VarType};

/// One scalar element of a variable.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ElementRef {
    /// Index of the variable in the description.
    pub var: usize,
    /// Index of the element within the variable's values (0 for a scalar).
    pub element: usize,
    /// Display name, e.g. `x[2]`.
    pub name: String,
}

fn array_dims(md: &ModelDescription, var: usize) -> Result<Vec<usize>, String> {
    let v = &md.variables[var];
    let total = md.element_count(var).map_err(|e| e.message().to_string())?;
    let mut dims = Vec::new();
    for d in v.dimensions() {
        dims.push(match *d {
            crate::description::Dimension::Fixed(n) => n,
            crate::description::Dimension::Parameter(_) => {
                // Only one parameter-sized dimension can be inferred from the total.
                let fixed: usize = v
                    .dimensions()
                    .iter()
                    .filter_map(|d| match d {
                        crate::description::Dimension::Fixed(n) => Some(*n),
                        _ => None,
                    })
                    .product();
                total / fixed.max(1)
            }
        });
    }
    Ok(dims)
}

fn element_name(base: &str, dims: &[usize], mut flat: usize) -> String {
    let mut idx = vec![0usize; dims.len()];
    for (k, d) in dims.iter().enumerate().rev() {
        idx[k] = flat % d.max(&1) + 1;
        flat /= d.max(&1);
    }
    let parts: Vec<String> = idx.iter().map(|i| i.to_string()).collect();
    format!("{base}[{}]", parts.join(","))
}

/// All elements of variable `var`.
pub fn elements_of(md: &ModelDescription, var: usize) -> Result<Vec<ElementRef>, String> {
    let v = &md.variables[var];
    if v.dimensions().is_empty() {
        return Ok(vec![ElementRef { var, element: 0, name: v.name.to_string() }]);
    }
    let dims = array_dims(md, var)?;
    let total: usize = dims.iter().product();
    Ok((0..total).map(|e| ElementRef { var, element: e, name: element_name(&v.name, &dims, e) }).collect())
}

/// Resolves a variable name as written in a system file to its scalar elements.
pub fn resolve(md: &ModelDescription, name: &str) -> Result<Vec<ElementRef>, String> {
    if let Some((i, _)) = md.variable(name) {
        return elements_of(md, i);
    }
    // `base[i,j]` into an FMI 3.0 array.
    if let Some(open) = name.find('[') {
        if name.ends_with(']') {
            let base = &name[..open];
            if let Some((i, v)) = md.variable(base) {
                if v.dimensions().is_empty() {
                    return Err(format!("variable '{base}' is a scalar and cannot be indexed"));
                }
                let dims = array_dims(md, i)?;
                let indices: Result<Vec<usize>, _> =
                    name[open + 1..name.len() - 1].split(',').map(|s| s.trim().parse::<usize>()).collect();
                let indices = indices.map_err(|_| format!("bad index in '{name}'"))?;
                if indices.len() != dims.len() {
                    return Err(format!("'{name}' needs {} indices", dims.len()));
                }
                let mut flat = 0usize;
                for (idx, d) in indices.iter().zip(&dims) {
                    if *idx < 1 || idx > d {
                        return Err(format!("index {idx} in '{name}' is outside 1..{d}"));
                    }
                    flat = flat * d + (idx - 1);
                }
                return Ok(vec![ElementRef { var: i, element: flat, name: element_name(base, &dims, flat) }]);
            }
        }
    }
    // FMI 2.0 structured names: `x` means every `x[...]`, in document order.
    let found: Vec<ElementRef> = md
        .structured(name)
        .iter()
        .map(|&i| ElementRef { var: i, element: 0, name: md.variables[i].name.to_string() })
        .collect();
    if found.is_empty() {
        Err(format!("unknown variable '{name}'"))
    } else {
        Ok(found)
    }
}

/// A value given in a system file.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A real number.
    Float(f64),
    /// An integer.
    Int(i64),
    /// A Boolean.
    Bool(bool),
    /// A string.
    Str(String),
}

impl Value {
    /// A short name of the value's type for messages.
    pub fn type_name(&self) -> &'static str {
        match self {
            Value::Float(_) => "float",
            Value::Int(_) => "integer",
            Value::Bool(_) => "boolean",
            Value::Str(_) => "string",
        }
    }

    /// The value as the given variable type, if it fits.
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Value::Float(x) => Some(*x),
            Value::Int(i) => Some(*i as f64),
            _ => None,
        }
    }

    /// The value as Int32, if it is an integer in range.
    pub fn as_i32(&self) -> Option<i32> {
        match self {
            Value::Int(i) => i32::try_from(*i).ok(),
            _ => None,
        }
    }

    /// Why the value cannot be given to a variable of type `ty`, if it cannot: the value as a
    /// message shows it and what is wrong with it.
    pub fn misfit(&self, ty: VarType) -> Option<String> {
        let fits = match ty {
            VarType::Float64 => self.as_f64().is_some_and(f64::is_finite),
            VarType::Int32 => self.as_i32().is_some(),
            VarType::Boolean => matches!(self, Value::Bool(_)),
            VarType::String => matches!(self, Value::Str(s) if !s.contains('\0')),
            VarType::Unsupported(_) => false,
        };
        if fits {
            return None;
        }
        Some(match (self, ty) {
            (Value::Float(x), VarType::Float64) => format!("the value {x} is not finite"),
            (Value::Int(i), VarType::Int32) => format!("the value {i} is outside the Int32 range"),
            (Value::Str(_), VarType::String) => format!("the value {} contains a NUL character", self.brief()),
            _ => format!("the value {} is a {}", self.brief(), self.type_name()),
        })
    }

    /// The value as a message shows it: a long string cut, with its length.
    pub fn brief(&self) -> String {
        const SHOWN: usize = 40;
        match self {
            Value::Float(x) => format!("{x:?}"),
            Value::Int(i) => i.to_string(),
            Value::Bool(b) => b.to_string(),
            Value::Str(s) if s.len() <= SHOWN => format!("{s:?}"),
            Value::Str(s) => {
                let cut = (0..=SHOWN).rev().find(|&i| s.is_char_boundary(i)).unwrap_or(0);
                format!("{:?}... ({} bytes)", &s[..cut], s.len())
            }
        }
    }
}

/// Parses a start attribute text as the variable's type, for initial buffer contents.
pub fn parse_start_f64(text: Option<&String>) -> f64 {
    text.and_then(|s| s.trim().parse().ok()).unwrap_or(0.0)
}

/// Parses an Int32 start text (0 when absent or malformed).
pub fn parse_start_i32(text: Option<&String>) -> i32 {
    text.and_then(|s| s.trim().parse().ok()).unwrap_or(0)
}

/// Parses a Boolean start text (false when absent).
pub fn parse_start_bool(text: Option<&String>) -> bool {
    matches!(text.map(|s| s.trim()), Some("true") | Some("1"))
}

#[cfg(test)]
mod tests {
    use super::*;

    const FMI3: &str = r#"<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="t">
  <ModelVariables>
    <Float64 name="R" valueReference="1" causality="output"><Dimension start="3"/><Dimension start="3"/></Float64>
    <Float64 name="k" valueReference="2" causality="parameter" variability="fixed" start="1"/>
  </ModelVariables></fmiModelDescription>"#;

    const FMI2: &str = r#"<fmiModelDescription fmiVersion="2.0" modelName="M" guid="g"><ModelVariables>
    <ScalarVariable name="x[1]" valueReference="1" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="x[2]" valueReference="2" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="x[3]" valueReference="3" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="x_meas[1]" valueReference="4" causality="output"><Real/></ScalarVariable>
    </ModelVariables></fmiModelDescription>"#;

    #[test]
    fn fmi3_arrays_are_row_major_and_one_based() {
        let md = ModelDescription::parse(FMI3).expect("md");
        let all = resolve(&md, "R").expect("R");
        assert_eq!(all.len(), 9);
        assert_eq!(all[1].name, "R[1,2]");
        let one = resolve(&md, "R[2,3]").expect("R[2,3]");
        assert_eq!(one[0].element, 5);
        assert!(resolve(&md, "R[4,1]").is_err());
        assert!(resolve(&md, "k[1]").is_err());
    }

    #[test]
    fn fmi2_structured_names_group_without_catching_longer_names() {
        let md = ModelDescription::parse(FMI2).expect("md");
        let x = resolve(&md, "x").expect("x");
        assert_eq!(x.iter().map(|e| e.name.as_str()).collect::<Vec<_>>(), ["x[1]", "x[2]", "x[3]"]);
        assert_eq!(resolve(&md, "x[2]").expect("x[2]")[0].var, 1);
        assert!(resolve(&md, "y").is_err());
    }
}
