//! Running one scenario, possibly with a shorter stop time and extra start values, and
//! classifying the outcome: a flight, or a divergence.
//!
//! Divergence: the run failed (an FMU returned Error, e.g. the plant refusing a non-finite
//! state, or the master stopped), a value left a limit of the system, a recorded value
//! is not finite, or the position error norm exceeded [`DIVERGENCE_ERROR`] at some sample.

use std::sync::Arc;

use quadfmi_fmi_import::variables::Value;
use quadfmi_isolation::Channel;
use quadfmi_master::Observer;
use quadfmi_system::BuildOptions;
use quadfmi_system::System;

use crate::error::{ExperimentError, Result};
use crate::flight::{Flight, Record};

/// Position error beyond which a run counts as diverged, m.
pub const DIVERGENCE_ERROR: f64 = 10.0;

/// Changes to a scenario for one run.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RunOptions {
    /// Stop time instead of the file's, s.
    pub stop: Option<f64>,
    /// Extra start values, `instance.variable` → values.
    pub starts: Vec<(String, Vec<Value>)>,
}

impl RunOptions {
    /// Adds a Float64 start value (a scalar, or one value per element).
    pub fn with_f64(mut self, path: &str, values: &[f64]) -> Self {
        self.starts.push((path.to_string(), values.iter().map(|v| Value::Float(*v)).collect()));
        self
    }

    /// Adds an Int32 start value.
    pub fn with_i32(mut self, path: &str, value: i64) -> Self {
        self.starts.push((path.to_string(), vec![Value::Int(value)]));
        self
    }

    /// Adds a String start value.
    pub fn with_str(mut self, path: &str, value: &str) -> Self {
        self.starts.push((path.to_string(), vec![Value::Str(value.to_string())]));
        self
    }
}

/// How a run ended.
#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    /// The run completed and stayed within bounds.
    Flew(Box<Flight>),
    /// The run diverged; why, and when if known.
    Diverged {
        /// What happened.
        reason: String,
        /// Simulation time of the failure, s, if known.
        time: Option<f64>,
    },
}

impl Outcome {
    /// The flight, if the run did not diverge.
    pub fn flight(&self) -> Option<&Flight> {
        match self {
            Outcome::Flew(f) => Some(f.as_ref()),
            Outcome::Diverged { .. } => None,
        }
    }
}

/// Runs `system` with `options` and returns the record, or the master's error with the
/// rows recorded until then.
pub fn record(system: &System, options: &RunOptions) -> (Record, Option<quadfmi_fmi_import::Error>) {
    record_with(system, options, None)
}

/// [`record`], noting every call in `watch`'s breadcrumb (in a supervised worker process).
pub fn record_with(
    system: &System,
    options: &RunOptions,
    watch: Option<Arc<Channel>>,
) -> (Record, Option<quadfmi_fmi_import::Error>) {
    let build = BuildOptions {
        stop: options.stop,
        starts: options.starts.clone(),
        watch,
        threads: Some(1),
        ..BuildOptions::default()
    };
    let mut record = Record::default();
    let result = system.instantiate(&build).and_then(|execution| {
        let mut observers: [&mut dyn Observer; 1] = [&mut record];
        execution.run(&mut observers)
    });
    (record, result.err())
}

/// Runs a scenario and classifies the outcome. Errors that are not the flight's fault (a
/// start value the FMU does not have, a record without a needed column) are returned as
/// errors, not as divergence.
pub fn fly(system: &System, run: &str, options: &RunOptions) -> Result<Outcome> {
    fly_with(system, run, options, None)
}

/// [`fly`], noting every call in `watch`'s breadcrumb (in a supervised worker process).
pub fn fly_with(system: &System, run: &str, options: &RunOptions, watch: Option<Arc<Channel>>) -> Result<Outcome> {
    let (record, error) = record_with(system, options, watch);
    if let Some(e) = error {
        let diverged = Outcome::Diverged { reason: e.to_string(), time: e.time() };
        return match e.kind() {
            quadfmi_fmi_import::ErrorKind::Fmu => Ok(diverged),
            // A limit of the system stopped the flight: it diverged where the rule says if it
            // did so before (the rule's time, as for a flight that ran to its end).
            quadfmi_fmi_import::ErrorKind::Limit => match Flight::from_record(&record, run).map(classify) {
                Ok(by_rule @ Outcome::Diverged { .. }) => Ok(by_rule),
                _ => Ok(diverged),
            },
            _ => Err(ExperimentError::Simulation { run: run.to_string(), source: e }),
        };
    }
    let flight = Flight::from_record(&record, run)?;
    Ok(classify(flight))
}

/// Applies the divergence rule to a completed flight.
pub fn classify(flight: Flight) -> Outcome {
    let bad_row = (0..flight.t.len()).find(|&k| {
        let e: f64 = (0..3).map(|i| (flight.x[i][k] - flight.xd[i][k]).powi(2)).sum::<f64>().sqrt();
        !e.is_finite() || e > DIVERGENCE_ERROR || flight.thrust.iter().any(|t| !t[k].is_finite())
    });
    match bad_row {
        None => Outcome::Flew(Box::new(flight)),
        Some(k) => Outcome::Diverged {
            reason: format!("position error above {DIVERGENCE_ERROR} m or a non-finite signal"),
            time: Some(flight.t[k]),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hover(offset_at: impl Fn(usize) -> f64) -> Flight {
        let n = 5;
        let zeros = vec![0.0; n];
        let x: Vec<f64> = (0..n).map(offset_at).collect();
        Flight {
            t: (0..n).map(|k| k as f64).collect(),
            x: [x, zeros.clone(), zeros.clone()],
            xd: [zeros.clone(), zeros.clone(), zeros.clone()],
            rpy: [zeros.clone(), zeros.clone(), zeros.clone()],
            rpy_cmd: [zeros.clone(), zeros.clone(), zeros.clone()],
            psi: zeros.clone(),
            thrust: [zeros.clone(), zeros.clone(), zeros.clone(), zeros],
        }
    }

    #[test]
    fn divergence_is_a_large_or_non_finite_error() {
        assert!(matches!(classify(hover(|k| k as f64)), Outcome::Flew(_)));
        match classify(hover(|k| if k >= 3 { 10.5 } else { 0.0 })) {
            Outcome::Diverged { time, .. } => assert_eq!(time, Some(3.0)),
            other => panic!("expected divergence, got {other:?}"),
        }
        assert!(matches!(classify(hover(|k| if k == 2 { f64::NAN } else { 0.0 })), Outcome::Diverged { .. }));
    }
}
