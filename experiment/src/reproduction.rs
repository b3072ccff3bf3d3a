//! The four thesis runs, one after the other, and what the report states about them: the
//! comparison with the thesis, the thrust variance by the thesis' own arithmetic, and the
//! expected shape of the results.

use std::time::{Duration, Instant};

use quadfmi_quadrotor::metrics::Table52Row;
use quadfmi_system::System;

use crate::error::{ExperimentError, Result};
use crate::flight::Flight;
use crate::run::{fly, Outcome, RunOptions};
use crate::scenario::{Condition, Controller, Scenario, EXTRA_RUNS, THESIS_RUNS};
use crate::setup::Setup;
use crate::table::Comparison;

/// The four runs' flights and indices.
#[derive(Clone, Debug)]
pub struct Reproduction {
    /// Per run, Table 5.2 order: the scenario, its flight and its indices.
    pub runs: Vec<(Scenario, Flight, Table52Row)>,
    /// Our table next to the thesis'.
    pub comparison: Comparison,
    /// Wall-clock time of the four runs.
    pub wall_time: Duration,
}

/// Loads the four scenarios and the geometric runs with an augmentation.
pub fn load_all(setup: &Setup) -> Result<Vec<(Scenario, System)>> {
    THESIS_RUNS.iter().chain(EXTRA_RUNS.iter()).map(|s| setup.load(s).map(|sys| (*s, sys))).collect()
}

/// Runs the four scenarios (stopping at `stop`, if given). A run that diverges is an error:
/// the table needs all four.
pub fn reproduce(systems: &[(Scenario, System)], stop: Option<f64>) -> Result<Reproduction> {
    let start = Instant::now();
    let options = RunOptions { stop, ..RunOptions::default() };
    let mut runs = Vec::new();
    for (scenario, system) in systems {
        match fly(system, scenario.name, &options)? {
            Outcome::Flew(flight) => {
                let row = flight.indices();
                runs.push((*scenario, *flight, row));
            }
            Outcome::Diverged { reason, time } => {
                let when = time.map(|t| format!(" at t = {t} s")).unwrap_or_default();
                return Err(ExperimentError::Sweep {
                    message: format!("run '{}' diverged{when}: {reason}", scenario.name),
                });
            }
        }
    }
    let rows: Vec<(Scenario, Table52Row)> = runs.iter().map(|(s, _, r)| (*s, *r)).collect();
    Ok(Reproduction { comparison: Comparison::new(&rows), runs, wall_time: start.elapsed() })
}

/// E\[T²\] − E\[T\] per rotor: what the thesis' TV numbers match (its TV of a constant hover
/// thrust T would be T² − T, not 0), from our TPG and TV over `duration` seconds.
pub fn thesis_style_tv(row: &Table52Row, duration: f64) -> [f64; 4] {
    row.rotors.map(|r| {
        let mean = r.tpg / duration;
        r.tv + mean * mean - mean
    })
}

/// One statement about the shape of the results and whether it holds.
#[derive(Clone, Debug, PartialEq)]
pub struct ShapeCheck {
    /// The statement.
    pub claim: String,
    /// Whether our runs bear it out.
    pub holds: bool,
}

/// The shape the thesis' Table 5.2 has: the geometric controller beats PID in IAES and ISES
/// in both conditions, and SR degrades both controllers (IAES and ISES).
pub fn shape(rows: &[(Scenario, Table52Row)]) -> Vec<ShapeCheck> {
    let find = |c, k| rows.iter().find(|(s, _)| s.controller == c && s.condition == k).map(|(_, r)| *r);
    let mut out = Vec::new();
    for k in [Condition::Ideal, Condition::SimulatedReality] {
        let (Some(g), Some(p)) = (find(Controller::Geometric, k), find(Controller::Pid, k)) else { continue };
        let name = if k == Condition::Ideal { "ideal" } else { "SR" };
        out.push(ShapeCheck {
            claim: format!("{name}: geometric IAES < PID IAES ({:.4} vs {:.4})", g.iaes(), p.iaes()),
            holds: g.iaes() < p.iaes(),
        });
        out.push(ShapeCheck {
            claim: format!("{name}: geometric ISES < PID ISES ({:.4} vs {:.4})", g.ises(), p.ises()),
            holds: g.ises() < p.ises(),
        });
    }
    for c in [Controller::Geometric, Controller::Pid] {
        let (Some(i), Some(s)) = (find(c, Condition::Ideal), find(c, Condition::SimulatedReality)) else { continue };
        let name = if c == Controller::Geometric { "geometric" } else { "PID" };
        out.push(ShapeCheck {
            claim: format!(
                "{name}: SR degrades IAES and ISES ({:.4} → {:.4}, {:.4} → {:.4})",
                i.iaes(),
                s.iaes(),
                i.ises(),
                s.ises()
            ),
            holds: s.iaes() > i.iaes() && s.ises() > i.ises(),
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use quadfmi_quadrotor::metrics::{AxisIndices, RotorIndices};

    fn row(iae: f64, ise: f64) -> Table52Row {
        let a = AxisIndices { iae, ise, mae: 0.0 };
        Table52Row { axes: [a; 3], rotors: [RotorIndices::default(); 4] }
    }

    #[test]
    fn shape_checks_compare_the_right_runs() {
        let rows = [
            (THESIS_RUNS[0], row(0.1, 0.01)),
            (THESIS_RUNS[1], row(1.0, 0.1)),
            (THESIS_RUNS[2], row(0.5, 0.2)),
            (THESIS_RUNS[3], row(2.0, 0.05)),
        ];
        let checks = shape(&rows);
        assert_eq!(checks.len(), 6);
        let holds: Vec<bool> = checks.iter().map(|c| c.holds).collect();
        // SR: geometric ISES 0.6 > PID 0.15; PID SR ISES 0.15 < ideal 0.3.
        assert_eq!(holds, vec![true, true, true, false, true, false]);
    }

    #[test]
    fn thesis_style_tv_of_a_constant_hover_thrust() {
        // T = 3.68 N for 30 s: TV = 0, E\[T²\] − E\[T\] = 3.68² − 3.68.
        let r = Table52Row { axes: Default::default(), rotors: [RotorIndices { tpg: 3.68 * 30.0, tv: 0.0 }; 4] };
        let tv = thesis_style_tv(&r, 30.0);
        assert!((tv[0] - (3.68 * 3.68 - 3.68)).abs() < 1e-12);
    }
}
