//! Units of `ssd:Units` (and an SSV's own `ssv:Units`): what a value in one unit is in another.

use std::collections::BTreeMap;

/// The SI base units of `ssc:BaseUnit`, in the order of [`BaseUnit::exponents`].
pub const BASE_UNITS: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];

/// A unit: value_SI = factor * value + offset, in the SI units of `exponents`.
#[derive(Debug, Clone, PartialEq)]
pub struct BaseUnit {
    /// The powers of [`BASE_UNITS`].
    pub exponents: [i64; 8],
    /// Multiplies a value into SI.
    pub factor: f64,
    /// Added after the multiplication.
    pub offset: f64,
}

/// Units by name.
pub type Units = BTreeMap<String, BaseUnit>;

impl BaseUnit {
    /// The SI units, as `m.s-1` (`1` for none).
    pub fn si(&self) -> String {
        let parts: Vec<String> = BASE_UNITS
            .iter()
            .zip(self.exponents)
            .filter(|(_, e)| *e != 0)
            .map(|(u, e)| if e == 1 { u.to_string() } else { format!("{u}{e}") })
            .collect();
        if parts.is_empty() {
            "1".into()
        } else {
            parts.join(".")
        }
    }

    /// The (factor, offset) taking a value in `self` to one in `to`, if both have the same
    /// base units: value_SI = f_a·v + o_a = f_b·w + o_b, solved for w.
    pub fn conversion_to(&self, to: &BaseUnit) -> Option<(f64, f64)> {
        (self.exponents == to.exponents).then(|| (self.factor / to.factor, (self.offset - to.offset) / to.factor))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit(exponents: [i64; 8], factor: f64, offset: f64) -> BaseUnit {
        BaseUnit { exponents, factor, offset }
    }

    #[test]
    fn conversions_follow_the_base_unit_definitions() {
        let kg = unit([1, 0, 0, 0, 0, 0, 0, 0], 1.0, 0.0);
        let g = unit([1, 0, 0, 0, 0, 0, 0, 0], 1e-3, 0.0);
        assert_eq!(g.conversion_to(&kg), Some((1e-3, 0.0)));
        assert_eq!(kg.conversion_to(&g), Some((1e3, 0.0)));
        // Celsius to Fahrenheit through kelvin: 100 °C is 212 °F.
        let k = [0, 0, 0, 0, 1, 0, 0, 0];
        let (c, f) = (unit(k, 1.0, 273.15), unit(k, 5.0 / 9.0, 273.15 - 32.0 * 5.0 / 9.0));
        let (factor, offset) = c.conversion_to(&f).expect("same base units");
        assert!((factor * 100.0 + offset - 212.0).abs() < 1e-9);
        assert_eq!(unit([0, 1, -1, 0, 0, 0, 0, 0], 1.0, 0.0).si(), "m.s-1");
        assert_eq!(kg.conversion_to(&unit([0, 1, 0, 0, 0, 0, 0, 0], 1.0, 0.0)), None);
    }
}
