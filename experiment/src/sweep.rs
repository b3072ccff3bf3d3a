//! The robustness sweep: the SR runs repeated over wind and noise seeds, and optionally over
//! a range of model error (the controller's mass and inertia scale), in parallel threads.
//! Every index of Table 5.2 is summarised over the runs that did not diverge, and the
//! diverged runs are counted (see [`crate::run`] for the rule).

use std::sync::Arc;

use quadfmi_isolation::Channel;
use quadfmi_system::System;

use crate::error::Result;
use crate::run::{fly_with, Outcome, RunOptions};
use crate::scenario::{Condition, Controller, Scenario};
use crate::stats::Summary;
use crate::table::cells;
use crate::thesis::thesis_row;

/// The true vehicle's mass and inertia (the plant's defaults), which the model-error scale
/// multiplies for the controller.
const TRUE_MASS: f64 = 1.5;
const TRUE_INERTIA: [f64; 3] = [0.082, 0.082, 0.149];

/// What to sweep.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepPlan {
    /// Seeds of the plant's wind and noise streams.
    pub seeds: Vec<i64>,
    /// Controller mass and inertia as multiples of the true ones; empty keeps the
    /// scenario's (1.2).
    pub model_scales: Vec<f64>,
    /// Stop time instead of the scenarios' 30 s.
    pub stop: Option<f64>,
    /// Worker threads.
    pub threads: usize,
}

/// One job of the sweep.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SweepCase {
    /// The scenario.
    pub scenario: Scenario,
    /// The seed.
    pub seed: i64,
    /// The model-error scale, if swept.
    pub model_scale: Option<f64>,
}

impl SweepCase {
    /// The start values that make this case.
    pub fn options(&self, stop: Option<f64>) -> RunOptions {
        let mut o = RunOptions { stop, ..RunOptions::default() }.with_i32("plant.seed", self.seed);
        if let Some(k) = self.model_scale {
            let [jx, jy, jz] = TRUE_INERTIA.map(|j| j * k);
            o = o.with_f64("ctrl.m", &[TRUE_MASS * k]).with_f64("ctrl.J", &[jx, 0.0, 0.0, 0.0, jy, 0.0, 0.0, 0.0, jz]);
        }
        o
    }
}

/// The statistics of one scenario (and model scale) over the seeds.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepGroup {
    /// The scenario.
    pub scenario: Scenario,
    /// The model-error scale, if swept.
    pub model_scale: Option<f64>,
    /// Runs in the group.
    pub runs: usize,
    /// Runs that diverged, with their seeds and reasons.
    pub diverged: Vec<(i64, String)>,
    /// Runs that failed for another reason than the flight (an FMU crashed, hung or a run
    /// could not be set up), with their seeds and messages.
    pub failed: Vec<(i64, String)>,
    /// Per index (Table 5.2 order), its name, unit and summary over the runs that flew.
    pub indices: Vec<(String, &'static str, Summary)>,
}

/// The SR scenarios the sweep repeats.
pub fn sr_scenarios() -> [Scenario; 2] {
    [
        Scenario::find(Controller::Geometric, Condition::SimulatedReality),
        Scenario::find(Controller::Pid, Condition::SimulatedReality),
    ]
}

/// Every case of a plan, grouped by scenario and model scale, seeds innermost.
pub fn cases(plan: &SweepPlan) -> Vec<SweepCase> {
    let scales: Vec<Option<f64>> =
        if plan.model_scales.is_empty() { vec![None] } else { plan.model_scales.iter().map(|k| Some(*k)).collect() };
    let mut out = Vec::new();
    for scenario in sr_scenarios() {
        for &model_scale in &scales {
            for &seed in &plan.seeds {
                out.push(SweepCase { scenario, seed, model_scale });
            }
        }
    }
    out
}

/// What one case gives the summary.
#[derive(Clone, Debug, PartialEq)]
pub enum CaseResult {
    /// It flew: its indices in Table 5.2 order.
    Flew(Vec<f64>),
    /// It diverged (see [`crate::run`]), for this reason.
    Diverged(String),
    /// It could not be flown: an FMU crashed or hung, or the run could not be set up.
    Failed(String),
}

impl CaseResult {
    /// Bytes to send from a worker process ([`CaseResult::decode`] reads them).
    pub fn encode(&self) -> Vec<u8> {
        match self {
            CaseResult::Flew(indices) => {
                std::iter::once(0).chain(indices.iter().flat_map(|v| v.to_le_bytes())).collect()
            }
            CaseResult::Diverged(reason) => std::iter::once(1).chain(reason.bytes()).collect(),
            CaseResult::Failed(message) => std::iter::once(2).chain(message.bytes()).collect(),
        }
    }

    /// Reads [`CaseResult::encode`]; anything malformed is a failed case saying so.
    pub fn decode(bytes: &[u8]) -> CaseResult {
        let text = |b: &[u8]| String::from_utf8_lossy(b).into_owned();
        match bytes.split_first() {
            Some((0, values)) if values.len() % 8 == 0 => CaseResult::Flew(
                values.chunks_exact(8).map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes"))).collect(),
            ),
            Some((1, reason)) => CaseResult::Diverged(text(reason)),
            Some((2, message)) => CaseResult::Failed(text(message)),
            _ => CaseResult::Failed(format!("a worker sent a malformed result of {} bytes", bytes.len())),
        }
    }
}

/// Flies one case of `plan`; `systems` holds the loaded SR scenarios (geometric, PID), and
/// `watch`, in a supervised worker, the channel its calls are noted in.
pub fn fly_case(
    systems: &[(Scenario, System)],
    plan: &SweepPlan,
    case: &SweepCase,
    watch: Option<Arc<Channel>>,
) -> CaseResult {
    let Some((_, system)) = systems.iter().find(|(s, _)| *s == case.scenario) else {
        return CaseResult::Failed(format!("scenario '{}' was not loaded", case.scenario.name));
    };
    match fly_with(system, case.scenario.name, &case.options(plan.stop), watch) {
        Ok(Outcome::Flew(flight)) => {
            CaseResult::Flew(cells(&flight.indices(), &thesis_row(&case.scenario)).iter().map(|c| c.ours).collect())
        }
        Ok(Outcome::Diverged { reason, .. }) => CaseResult::Diverged(reason),
        Err(e) => CaseResult::Failed(e.to_string()),
    }
}

/// Summarises the results of `cases` (same order) into groups.
pub fn summarise(cases: &[SweepCase], outcomes: &[CaseResult]) -> Vec<SweepGroup> {
    let mut groups: Vec<SweepGroup> = Vec::new();
    let mut samples: Vec<Vec<Vec<f64>>> = Vec::new();
    for (case, outcome) in cases.iter().zip(outcomes) {
        let at = match groups.iter().position(|g| g.scenario == case.scenario && g.model_scale == case.model_scale) {
            Some(i) => i,
            None => {
                groups.push(SweepGroup {
                    scenario: case.scenario,
                    model_scale: case.model_scale,
                    runs: 0,
                    diverged: Vec::new(),
                    failed: Vec::new(),
                    indices: Vec::new(),
                });
                samples.push(Vec::new());
                groups.len() - 1
            }
        };
        groups[at].runs += 1;
        match outcome {
            CaseResult::Flew(indices) => samples[at].push(indices.clone()),
            CaseResult::Diverged(reason) => groups[at].diverged.push((case.seed, reason.clone())),
            CaseResult::Failed(message) => groups[at].failed.push((case.seed, message.clone())),
        }
    }
    let names: Vec<(String, &'static str)> =
        cells(&Default::default(), &thesis_row(&sr_scenarios()[0])).into_iter().map(|c| (c.index, c.unit)).collect();
    for (g, rows) in groups.iter_mut().zip(&samples) {
        g.indices = names
            .iter()
            .enumerate()
            .map(|(k, (name, unit))| {
                let column: Vec<f64> = rows.iter().map(|r| r[k]).collect();
                (name.clone(), *unit, Summary::of(&column))
            })
            .collect();
    }
    groups
}

/// Runs the plan in threads of this process: `systems` holds the loaded SR scenarios
/// (geometric, PID); `progress` is called with (done, total) after each case, from the worker
/// threads. A case that fails is a result, not the end of the sweep.
pub fn run_sweep(
    systems: &[(Scenario, System)],
    plan: &SweepPlan,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Vec<SweepGroup>> {
    let all = cases(plan);
    let total = all.len();
    let done = std::sync::atomic::AtomicUsize::new(0);
    let jobs: Vec<_> = all
        .iter()
        .map(|case| {
            let done = &done;
            move || -> quadfmi_fmi_import::Result<CaseResult> {
                let result = fly_case(systems, plan, case, None);
                progress(done.fetch_add(1, std::sync::atomic::Ordering::SeqCst) + 1, total);
                Ok(result)
            }
        })
        .collect();
    let outcomes: Vec<CaseResult> = quadfmi_master::sweep::run_parallel(jobs, plan.threads)
        .into_iter()
        .map(|r| r.unwrap_or_else(|e| CaseResult::Failed(e.to_string())))
        .collect();
    Ok(summarise(&all, &outcomes))
}

/// The groups as Markdown: one table per group, one line per index.
pub fn to_markdown(groups: &[SweepGroup]) -> String {
    let mut s = String::new();
    for g in groups {
        let scale =
            g.model_scale.map(|k| format!(", controller model at {k:.3}x mass and inertia")).unwrap_or_default();
        s.push_str(&format!(
            "### {}{scale}\n\n{} runs, {} diverged{}, {} failed{}\n\n",
            g.scenario.label(),
            g.runs,
            g.diverged.len(),
            seeds(&g.diverged),
            g.failed.len(),
            seeds(&g.failed),
        ));
        for (seed, message) in &g.failed {
            s.push_str(&format!("- seed {seed} failed: {}\n", message.lines().next().unwrap_or("")));
        }
        if !g.failed.is_empty() {
            s.push('\n');
        }
        s.push_str("| index | unit | mean | std | p5 | p50 | p95 |\n|---|---|---:|---:|---:|---:|---:|\n");
        for (name, unit, m) in &g.indices {
            s.push_str(&format!(
                "| {name} | {unit} | {:.4} | {:.4} | {:.4} | {:.4} | {:.4} |\n",
                m.mean, m.std, m.p5, m.p50, m.p95
            ));
        }
        s.push('\n');
    }
    s
}

/// ` (seeds 1, 5)` for a non-empty list of seeds.
fn seeds(list: &[(i64, String)]) -> String {
    if list.is_empty() {
        return String::new();
    }
    format!(" (seeds {})", list.iter().map(|(s, _)| s.to_string()).collect::<Vec<_>>().join(", "))
}

/// The groups as CSV: one line per group and index.
pub fn to_csv(groups: &[SweepGroup]) -> String {
    let mut s = String::from("run,model_scale,runs,diverged,failed,index,unit,mean,std,p5,p50,p95\n");
    for g in groups {
        let scale = g.model_scale.map(|k| k.to_string()).unwrap_or_default();
        for (name, unit, m) in &g.indices {
            s.push_str(&format!(
                "{},{scale},{},{},{},{name},{unit},{},{},{},{},{}\n",
                g.scenario.name,
                g.runs,
                g.diverged.len(),
                g.failed.len(),
                m.mean,
                m.std,
                m.p5,
                m.p50,
                m.p95
            ));
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::flight::Flight;

    fn flight_with_x_error(e: f64) -> Flight {
        let t = vec![0.0, 1.0];
        let z = vec![0.0, 0.0];
        Flight {
            t,
            x: [vec![e, e], z.clone(), z.clone()],
            xd: [z.clone(), z.clone(), z.clone()],
            rpy: [z.clone(), z.clone(), z.clone()],
            rpy_cmd: [z.clone(), z.clone(), z.clone()],
            psi: z.clone(),
            thrust: [vec![3.0, 3.0], z.clone(), z.clone(), z],
        }
    }

    #[test]
    fn cases_cover_scenarios_scales_and_seeds() {
        let plan = SweepPlan { seeds: vec![1, 2, 3], model_scales: vec![1.0, 1.4], stop: None, threads: 2 };
        let c = cases(&plan);
        assert_eq!(c.len(), 2 * 2 * 3);
        assert_eq!(c[0].scenario.name, "geometric_sr");
        assert_eq!(c[11].scenario.name, "pid_sr");
        let o = c[5].options(Some(5.0));
        assert_eq!(o.stop, Some(5.0));
        assert_eq!(o.starts.len(), 3);
        assert_eq!(o.starts[1].1, vec![quadfmi_fmi_import::variables::Value::Float(1.5 * 1.4)]);
    }

    #[test]
    fn groups_summarise_flights_and_count_divergence() {
        let plan = SweepPlan { seeds: vec![1, 2, 3], model_scales: vec![], stop: None, threads: 1 };
        let c = cases(&plan);
        let outcomes: Vec<CaseResult> = c
            .iter()
            .enumerate()
            .map(|(i, case)| match i {
                4 => CaseResult::Diverged("boom".into()),
                5 => CaseResult::Failed("instance 'plant' in fmi3DoStep at t = 1: the process crashed".into()),
                _ => {
                    let flight = flight_with_x_error(0.1 * (i % 3 + 1) as f64);
                    CaseResult::Flew(
                        cells(&flight.indices(), &thesis_row(&case.scenario)).iter().map(|c| c.ours).collect(),
                    )
                }
            })
            .collect();
        for o in &outcomes {
            assert_eq!(&CaseResult::decode(&o.encode()), o, "results cross a process boundary unchanged");
        }
        let g = summarise(&c, &outcomes);
        assert_eq!(g.len(), 2);
        assert_eq!((g[0].runs, g[0].diverged.len(), g[0].failed.len()), (3, 0, 0));
        assert_eq!(g[1].diverged, vec![(2, "boom".to_string())]);
        assert_eq!(g[1].failed.len(), 1);
        // IAE x of the geometric group: 0.1, 0.2, 0.3 m s.
        let (name, _, iae) = &g[0].indices[0];
        assert_eq!(name, "IAE x");
        assert!((iae.mean - 0.2).abs() < 1e-12 && (iae.p50 - 0.2).abs() < 1e-12 && iae.n == 3);
        // The PID group's statistics use its one flight only.
        assert_eq!(g[1].indices[0].2.n, 1);
        let tpg1 = g[0].indices.iter().find(|(n, _, _)| n == "TPG 1").expect("TPG 1");
        assert!((tpg1.2.mean - 3.0).abs() < 1e-12);
        assert!(to_markdown(&g).contains("3 runs, 1 diverged (seeds 2), 1 failed (seeds 3)"), "{}", to_markdown(&g));
        assert!(
            to_markdown(&g).contains("- seed 3 failed: instance 'plant' in fmi3DoStep at t = 1: the process crashed")
        );
        assert_eq!(to_csv(&g).lines().count(), 1 + 2 * 19);
    }
}
