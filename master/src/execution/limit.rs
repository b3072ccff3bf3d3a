//! Limits on variables: a run where a limited value, looked at with every recorded row, leaves
//! its range (or is NaN) ends with an error at that row, after the row is recorded, so that a
//! diverging system that stays finite (a vehicle flying off to -100 km) is not reported as a
//! success. The limited variables need not be recorded.

use super::layout::Columns;
use quadfmi_fmi_import::error::{Error, ErrorKind, Result};

/// The range a variable must stay in, both ends included.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limit {
    /// The lowest value allowed.
    pub min: f64,
    /// The highest value allowed.
    pub max: f64,
}

impl Limit {
    /// `[min, max]`: an error unless `min <= max` and neither is NaN (either may be infinite).
    pub fn new(min: f64, max: f64) -> std::result::Result<Limit, String> {
        if min.is_nan() || max.is_nan() || min > max {
            return Err(format!("a limit is [min, max] with min <= max, got [{min:?}, {max:?}]"));
        }
        Ok(Limit { min, max })
    }

    /// `[-bound, bound]`: an error unless `bound` is positive (or infinite).
    pub fn symmetric(bound: f64) -> std::result::Result<Limit, String> {
        if bound.is_nan() || bound <= 0.0 {
            return Err(format!("a limit given as one number is a bound on the magnitude, > 0, got {bound:?}"));
        }
        Ok(Limit { min: -bound, max: bound })
    }

    /// Whether `value` lies in the range (NaN never does).
    #[inline]
    pub fn holds(&self, value: f64) -> bool {
        value >= self.min && value <= self.max
    }
}

impl std::fmt::Display for Limit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "[{:?}, {:?}]", self.min, self.max)
    }
}

/// A limit on one element of a unit, where the run finds its value at a recorded row.
#[derive(Debug, Clone)]
pub(super) struct ElementLimit {
    /// The element's value: one value of one of its unit's buffers.
    pub(super) at: Columns,
    /// `instance.element`.
    pub(super) name: String,
    pub(super) limit: Limit,
}

impl ElementLimit {
    /// An error naming the element, its value `value` at time `t` and the limit, unless the
    /// value is within it.
    pub(super) fn check(&self, value: f64, t: f64) -> Result<()> {
        if self.limit.holds(value) {
            return Ok(());
        }
        let instance = self.name.split_once('.').map_or(self.name.as_str(), |(i, _)| i);
        Err(Error::new(
            ErrorKind::Limit,
            format!("'{}' = {value:?} left its limit {}; the run stops at this row", self.name, self.limit),
        )
        .with_instance(instance)
        .at_time(t))
    }
}

#[cfg(test)]
mod tests {
    use super::super::layout::{Place, Ty};
    use super::*;

    #[test]
    fn a_limit_holds_inside_its_range_ends_included_and_never_for_nan() {
        let l = Limit::new(-1.0, 2.0).expect("limit");
        assert!(l.holds(-1.0) && l.holds(2.0) && l.holds(0.0));
        assert!(!l.holds(-1.0 - f64::EPSILON) && !l.holds(2.0000000000000004) && !l.holds(f64::NAN));
        assert!(Limit::new(1.0, 0.0).is_err() && Limit::new(f64::NAN, 0.0).is_err());
        assert!(Limit::new(f64::NEG_INFINITY, f64::INFINITY).is_ok_and(|l| !l.holds(f64::NAN) && l.holds(1e308)));
        assert_eq!(Limit::symmetric(3.0), Ok(Limit { min: -3.0, max: 3.0 }));
        assert!(
            Limit::symmetric(0.0).is_err() && Limit::symmetric(-1.0).is_err() && Limit::symmetric(f64::NAN).is_err()
        );
    }

    #[test]
    fn a_value_outside_its_limit_is_named_with_its_value_instance_and_time() {
        let at = Columns { unit: 0, place: Place::Out, ty: Ty::F64, from: 0, len: 1 };
        let l = ElementLimit { at, name: "plant.x[3]".into(), limit: Limit::symmetric(10.0).unwrap() };
        assert!(l.check(-10.0, 0.5).is_ok());
        let err = l.check(-10.5, 0.5).expect_err("outside");
        assert_eq!(err.kind(), ErrorKind::Limit);
        assert_eq!(
            err.to_string(),
            "instance 'plant' at t = 0.5: 'plant.x[3]' = -10.5 left its limit [-10.0, 10.0]; the run stops at this row"
        );
    }
}
