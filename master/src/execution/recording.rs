//! The recorded columns: which element each records and its name `instance.element`, each
//! element recorded once and no two columns of one name, in time linear in the number of
//! columns and without a map of every column name.
//!
//! Within a unit, an element's name is its variable's name for a scalar (names are unique in a
//! description) and `name[i,j]` for an element of an FMI 3.0 array. Two elements of arrays
//! cannot share a name either (the last `[` starts the index of both, so the arrays would
//! share a name), which leaves one clash: an array element and a scalar named like it (`x[1]`).
//! Scalars are therefore kept in a table by variable index, and only array elements by name.
//! Across units, columns differ by the instance name, which holds no `.`.

use super::setup::{Recorded, UnitId};
use crate::column_names::ColumnNames;
use quadfmi_fmi_import::description::ModelDescription;
use quadfmi_fmi_import::error::{Error, ErrorKind, Result};
use rustc_hash::FxHashMap;

/// The recorded columns, in the order they were added.
#[derive(Debug, Default)]
pub(super) struct Recording {
    pub(super) records: Vec<Recorded>,
    pub(super) column_names: ColumnNames,
    units: Vec<UnitRecords>,
}

#[derive(Debug, Default)]
struct UnitRecords {
    /// Whether each scalar variable is recorded, by variable index (empty until one is).
    scalars: Vec<bool>,
    /// The recorded array elements, (variable, element) by element name.
    elements: FxHashMap<String, (usize, usize)>,
}

impl Recording {
    /// Room for `columns` more columns.
    pub(super) fn reserve(&mut self, columns: usize) {
        self.records.reserve(columns);
        self.column_names.reserve(columns);
    }

    /// Records element `element` (named `name`) of variable `var` of unit `unit`, the instance
    /// `instance` described by `md`, unless it is recorded already; an error if another
    /// variable has its column name.
    pub(super) fn add(
        &mut self,
        instance: &str,
        md: &ModelDescription,
        unit: UnitId,
        var: usize,
        element: usize,
        name: &str,
    ) -> Result<()> {
        match self.insert(md, unit.0, var, element, name) {
            Ok(false) => Ok(()),
            Ok(true) => {
                self.records.push(Recorded { unit, var, element });
                self.column_names.push_joined(&[instance, ".", name]);
                Ok(())
            }
            Err(other) => Err(Error::new(
                ErrorKind::Config,
                format!(
                    "column '{instance}.{name}' would be recorded twice: variables '{}' and '{}' both give it",
                    md.variables[other].name, md.variables[var].name
                ),
            )),
        }
    }

    /// Notes element `element` of variable `var` of unit `unit` (described by `md`), whose
    /// name is `name`: whether it is new, or the variable recorded before under that name.
    fn insert(
        &mut self,
        md: &ModelDescription,
        unit: usize,
        var: usize,
        element: usize,
        name: &str,
    ) -> std::result::Result<bool, usize> {
        if self.units.len() <= unit {
            self.units.resize_with(unit + 1, UnitRecords::default);
        }
        let records = &mut self.units[unit];
        let is_scalar = |i: usize| md.variables[i].dimensions().is_empty();
        if is_scalar(var) {
            if records.scalars.is_empty() {
                records.scalars = vec![false; md.variables.len()];
            }
            if records.scalars[var] {
                return Ok(false);
            }
            if let Some(&(other, _)) = records.elements.get(name) {
                return Err(other);
            }
            records.scalars[var] = true;
            return Ok(true);
        }
        match records.elements.get(name) {
            Some(&known) if known == (var, element) => Ok(false),
            Some(&(other, _)) => Err(other),
            None => {
                if let Some((other, _)) = md.variable(name).filter(|&(i, _)| is_scalar(i)) {
                    if records.scalars.get(other) == Some(&true) {
                        return Err(other);
                    }
                }
                records.elements.insert(name.to_string(), (var, element));
                Ok(true)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const FMI3: &str = r#"<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="t"><ModelVariables>
    <Float64 name="x" valueReference="1" causality="output"><Dimension start="2"/></Float64>
    <Float64 name="x[2]" valueReference="2" causality="output"/>
    <Float64 name="y" valueReference="3" causality="output"/>
    </ModelVariables></fmiModelDescription>"#;

    #[test]
    fn an_element_is_recorded_once_and_a_scalar_named_like_an_array_element_clashes() {
        let md = ModelDescription::parse(FMI3).expect("md");
        let mut recording = Recording::default();
        recording.add("a", &md, UnitId(0), 2, 0, "y").expect("y");
        recording.add("a", &md, UnitId(0), 2, 0, "y").expect("y again");
        recording.add("a", &md, UnitId(0), 0, 0, "x[1]").expect("x[1]");
        recording.add("a", &md, UnitId(0), 0, 0, "x[1]").expect("x[1] again");
        // Another instance has its own columns.
        recording.add("b", &md, UnitId(1), 1, 0, "x[2]").expect("b.x[2]");
        assert_eq!(recording.column_names.to_vec(), ["a.y", "a.x[1]", "b.x[2]"]);
        // Element 2 of array x after scalar x[2], and the other way round.
        recording.add("a", &md, UnitId(0), 1, 0, "x[2]").expect("scalar x[2]");
        let err = recording.add("a", &md, UnitId(0), 0, 1, "x[2]").expect_err("clash");
        assert!(err.message().contains("'a.x[2]' would be recorded twice: variables 'x[2]' and 'x'"), "{err}");
        let err = recording.add("b", &md, UnitId(1), 0, 1, "x[2]").expect_err("clash");
        assert!(err.message().contains("'b.x[2]' would be recorded twice: variables 'x[2]' and 'x'"), "{err}");
        recording.add("c", &md, UnitId(2), 0, 1, "x[2]").expect("c.x[2] of x");
        let err = recording.add("c", &md, UnitId(2), 1, 0, "x[2]").expect_err("clash");
        assert!(err.message().contains("'c.x[2]' would be recorded twice: variables 'x' and 'x[2]'"), "{err}");
        assert_eq!(recording.records.len(), 5);
    }
}
