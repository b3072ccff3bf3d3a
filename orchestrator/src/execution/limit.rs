//! Limits on recorded values: a run whose recorded value leaves its range (or is NaN) ends with
//! an error at that row, after the row is recorded, so that a diverging system that stays
//! finite (a vehicle flying off to -100 km) is not reported as a success.

use crate::error::{Error, ErrorKind, Result};

/// The range a recorded variable must stay in, both ends included.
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

/// A limit on one column of the recorded row.
#[derive(Debug, Clone, Copy)]
pub(super) struct ColumnLimit {
    pub(super) column: usize,
    pub(super) limit: Limit,
}

/// The first column of `row` (recorded at `t`) outside its limit, as an error naming it; the
/// columns are named by `names`.
pub(super) fn check(limits: &[ColumnLimit], row: &[f64], names: &[String], t: f64) -> Result<()> {
    match limits.iter().find(|l| !l.limit.holds(row[l.column])) {
        None => Ok(()),
        Some(l) => {
            let name = &names[l.column];
            let instance = name.split_once('.').map_or(name.as_str(), |(i, _)| i);
            Err(Error::new(
                ErrorKind::Limit,
                format!("'{name}' = {:?} left its limit {}; the run stops at this row", row[l.column], l.limit),
            )
            .with_instance(instance)
            .at_time(t))
        }
    }
}

#[cfg(test)]
mod tests {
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
    fn the_first_column_outside_its_limit_is_named_with_its_value_instance_and_time() {
        let names = vec!["plant.x[1]".to_string(), "plant.x[3]".to_string()];
        let limits = [
            ColumnLimit { column: 0, limit: Limit::symmetric(10.0).unwrap() },
            ColumnLimit { column: 1, limit: Limit::symmetric(10.0).unwrap() },
        ];
        assert!(check(&limits, &[10.0, -10.0], &names, 0.5).is_ok());
        let err = check(&limits, &[1.0, -10.5], &names, 0.5).expect_err("outside");
        assert_eq!(err.kind(), ErrorKind::Limit);
        assert_eq!(
            err.to_string(),
            "instance 'plant' at t = 0.5: 'plant.x[3]' = -10.5 left its limit [-10.0, 10.0]; the run stops at this row"
        );
    }
}
