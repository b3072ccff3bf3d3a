//! Value references. VR 0 is the independent variable `time` in both versions.
//! FMI 2.0 numbers every scalar element: the variables of the table follow one another, element
//! by element (row-major), from VR 1. FMI 3.0 numbers whole variables: table entry `i` is VR `i + 1`.
//!
//! The FMI 3.0 scalar flavour (one scalar variable per element, for importers without arrays)
//! reaches single elements through the same `fmi3*` functions, in a second range that no other
//! VR uses: element VR = [`FMI3_SCALAR_BASE`] + the element's FMI 2.0 VR. Both FMI 3.0 flavours
//! are served by every instance, so the array VRs keep their numbers and an element VR and the
//! array VR of the same variable address the same values.

use crate::variable::Variable;

/// What a value reference points at.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    /// The independent variable `time`.
    Time,
    /// Element `element` (0 for scalars, row-major) of table entry `var`.
    Element {
        /// Index into [`crate::Model::variables`].
        var: usize,
        /// Element index.
        element: usize,
    },
    /// The whole table entry `var` (FMI 3.0 only).
    Whole {
        /// Index into [`crate::Model::variables`].
        var: usize,
    },
}

/// The VR of `time`.
pub const TIME_VR: u32 = 0;

/// First VR of the FMI 3.0 scalar flavour: element VR = `FMI3_SCALAR_BASE` + FMI 2.0 VR, so
/// the last digits repeat the FMI 2.0 number (`x[1]` of FMI 2.0 VR 7 is 1000007). Array VRs
/// (one per table entry) stay below it; [`crate::description::validate`] checks the table fits.
pub const FMI3_SCALAR_BASE: u32 = 1_000_000;

/// The value-reference maps of one variable table, laid out once so that resolving a VR is
/// one indexed load.
#[derive(Clone, Debug)]
pub struct ValueRefs {
    /// FMI 2.0 VR of the first element of each variable; one more entry holds the end.
    fmi2_first: Vec<u32>,
    /// FMI 2.0: (variable, element) of VR `i + 1`.
    fmi2_targets: Vec<(u32, u32)>,
}

impl ValueRefs {
    /// Builds the maps for a table.
    pub fn new<V: Copy>(variables: &[Variable<V>]) -> Self {
        let mut fmi2_first = Vec::with_capacity(variables.len() + 1);
        let mut fmi2_targets = Vec::new();
        let mut next = 1u32;
        for (index, var) in variables.iter().enumerate() {
            fmi2_first.push(next);
            let len = u32::try_from(var.len()).unwrap_or(u32::MAX);
            next = next.saturating_add(len);
            let index = u32::try_from(index).unwrap_or(u32::MAX);
            fmi2_targets.extend((0..len).map(|element| (index, element)));
        }
        fmi2_first.push(next);
        ValueRefs { fmi2_first, fmi2_targets }
    }

    /// FMI 2.0 VR of one element.
    pub fn fmi2_vr(&self, var: usize, element: usize) -> u32 {
        self.fmi2_first[var] + element as u32
    }

    /// Number of elements of variable `var`.
    #[inline]
    pub fn len(&self, var: usize) -> usize {
        match (self.fmi2_first.get(var), self.fmi2_first.get(var + 1)) {
            (Some(first), Some(end)) => (end - first) as usize,
            _ => 0,
        }
    }

    /// FMI 3.0 VR of one variable.
    pub fn fmi3_vr(var: usize) -> u32 {
        var as u32 + 1
    }

    /// FMI 3.0 scalar-flavour VR of one element.
    pub fn fmi3_scalar_vr(&self, var: usize, element: usize) -> u32 {
        FMI3_SCALAR_BASE + self.fmi2_vr(var, element)
    }

    /// Resolves an FMI 2.0 VR.
    #[inline]
    pub fn fmi2(&self, vr: u32) -> Option<Target> {
        if vr == TIME_VR {
            return Some(Target::Time);
        }
        let &(var, element) = self.fmi2_targets.get(vr as usize - 1)?;
        Some(Target::Element { var: var as usize, element: element as usize })
    }

    /// Resolves an FMI 3.0 VR of either flavour: a whole variable, or one element.
    #[inline]
    pub fn fmi3(&self, vr: u32) -> Option<Target> {
        if vr == TIME_VR {
            return Some(Target::Time);
        }
        if vr > FMI3_SCALAR_BASE {
            // `vr - base >= 1`: never `time`, which keeps VR 0 in the scalar flavour too.
            return self.fmi2(vr - FMI3_SCALAR_BASE);
        }
        let var = vr as usize - 1;
        (var + 1 < self.fmi2_first.len()).then_some(Target::Whole { var })
    }
}

/// The name of one element in the structured naming convention: `x`, `x[2]`, `R[1,3]`
/// (1-based, row-major).
pub fn element_name<V: Copy>(var: &Variable<V>, element: usize) -> String {
    if var.shape.is_empty() {
        return var.name.to_string();
    }
    let mut index = Vec::with_capacity(var.shape.len());
    let mut rest = element;
    for &extent in var.shape.iter().rev() {
        index.push(rest % extent.max(1) + 1);
        rest /= extent.max(1);
    }
    index.reverse();
    let index: Vec<String> = index.iter().map(|i| i.to_string()).collect();
    format!("{}[{}]", var.name, index.join(","))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variable::Causality;

    fn table() -> Vec<Variable<u8>> {
        vec![
            Variable::float64(0, "k", Causality::Parameter),
            Variable::float64(1, "R", Causality::Output).shape(&[3, 3]),
            Variable::float64(2, "x", Causality::Output).shape(&[3]),
        ]
    }

    #[test]
    fn fmi2_numbers_every_element_after_time() {
        let refs = ValueRefs::new(&table());
        assert_eq!(refs.fmi2(0), Some(Target::Time));
        assert_eq!(refs.fmi2(1), Some(Target::Element { var: 0, element: 0 }));
        assert_eq!(refs.fmi2(2), Some(Target::Element { var: 1, element: 0 }));
        assert_eq!(refs.fmi2(10), Some(Target::Element { var: 1, element: 8 }));
        assert_eq!(refs.fmi2(11), Some(Target::Element { var: 2, element: 0 }));
        assert_eq!(refs.fmi2(13), Some(Target::Element { var: 2, element: 2 }));
        assert_eq!(refs.fmi2(14), None);
        assert_eq!(refs.fmi2(u32::MAX), None);
        assert_eq!(refs.fmi2_vr(2, 1), 12);
    }

    #[test]
    fn fmi3_numbers_whole_variables() {
        let refs = ValueRefs::new(&table());
        assert_eq!(refs.fmi3(0), Some(Target::Time));
        assert_eq!(refs.fmi3(2), Some(Target::Whole { var: 1 }));
        assert_eq!(refs.fmi3(4), None);
        assert_eq!(refs.fmi3(u32::MAX), None);
    }

    #[test]
    fn fmi3_scalar_vrs_are_the_fmi2_numbers_above_the_base() {
        let refs = ValueRefs::new(&table());
        assert_eq!(refs.fmi3_scalar_vr(0, 0), 1_000_001);
        assert_eq!(refs.fmi3_scalar_vr(1, 4), 1_000_006);
        assert_eq!(refs.fmi3_scalar_vr(2, 2), 1_000_013);
        for (var, element) in [(0, 0), (1, 0), (1, 8), (2, 1)] {
            let vr = refs.fmi3_scalar_vr(var, element);
            assert_eq!(refs.fmi3(vr), Some(Target::Element { var, element }));
            assert_eq!(refs.fmi3(vr), refs.fmi2(refs.fmi2_vr(var, element)));
        }
        // The base itself would be FMI 2.0 `time`: not an element, and not time either.
        assert_eq!(refs.fmi3(FMI3_SCALAR_BASE), None);
        assert_eq!(refs.fmi3(FMI3_SCALAR_BASE - 1), None);
        assert_eq!(refs.fmi3(1_000_014), None);
    }

    #[test]
    fn structured_names_are_one_based_row_major() {
        let t = table();
        assert_eq!(element_name(&t[0], 0), "k");
        assert_eq!(element_name(&t[1], 0), "R[1,1]");
        assert_eq!(element_name(&t[1], 1), "R[1,2]");
        assert_eq!(element_name(&t[1], 3), "R[2,1]");
        assert_eq!(element_name(&t[1], 8), "R[3,3]");
        assert_eq!(element_name(&t[2], 2), "x[3]");
    }
}
