//! The thesis' open questions, measured with the same FMUs:
//!
//! 1. the `filtered` (thesis' third-order filter) and `smooth` (C⁴ polynomial) references
//!    against `linear`: tracking (IAES, ISES) and thrust variance;
//! 2. analytic desired rates (from jerk, snap and the heading's derivatives) against rates
//!    from Rc across samples: through the attitude command filter (`finite_difference`) and
//!    the thesis' raw differences (`raw_difference`);
//! 3. the position and velocity noise level at which each controller first diverges, in
//!    the SR condition (the thesis found 0.1 on the position and velocity errors destabilised
//!    its geometric controller).
//!
//! Every variant is one run of a thesis scenario with a few start values changed; they run
//! in parallel threads.

use quadfmi_system::System;

use crate::error::{ExperimentError, Result};
use crate::run::{fly, Outcome, RunOptions};
use crate::scenario::{Condition, Controller, Scenario, THESIS_RUNS};

/// Position and velocity noise amplitudes tried, m and m/s.
pub const NOISE_LEVELS: [f64; 9] = [0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0];

/// The question a variant belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Question {
    /// Reference trajectory.
    Reference,
    /// Desired angular rates.
    DesiredRates,
    /// Sensor noise on position and velocity.
    Noise,
}

/// One variant: a scenario with changed start values.
#[derive(Clone, Debug, PartialEq)]
pub struct Variant {
    /// The question.
    pub question: Question,
    /// The scenario it modifies.
    pub scenario: Scenario,
    /// What is changed, e.g. `trajectory = filtered`.
    pub label: String,
    /// The noise amplitude (noise question only).
    pub noise: Option<f64>,
    /// The changes.
    pub options: RunOptions,
}

/// What a variant measured.
#[derive(Clone, Debug, PartialEq)]
pub struct Answer {
    /// The variant.
    pub variant: Variant,
    /// IAES, ISES, mean TV over the rotors and the largest MAE; `None` if it diverged.
    pub indices: Option<[f64; 4]>,
    /// Why and when it diverged.
    pub diverged: Option<(String, Option<f64>)>,
}

fn geometric_config(desired_rates: &str) -> String {
    format!("geometric, desired_rates = {desired_rates}")
}

/// Every variant, for runs stopping at `stop` (None: the scenarios' 30 s).
pub fn variants(stop: Option<f64>) -> Vec<Variant> {
    let base = RunOptions { stop, ..RunOptions::default() };
    let mut out = Vec::new();
    for s in THESIS_RUNS {
        for trajectory in ["linear", "filtered", "smooth"] {
            out.push(Variant {
                question: Question::Reference,
                scenario: s,
                label: format!("trajectory = {trajectory}"),
                noise: None,
                options: base.clone().with_str("ref.trajectory", trajectory),
            });
        }
    }
    for s in THESIS_RUNS.iter().filter(|s| s.controller == Controller::Geometric) {
        for rates in ["analytic", "finite_difference", "raw_difference"] {
            out.push(Variant {
                question: Question::DesiredRates,
                scenario: *s,
                label: format!("desired_rates = {rates}"),
                noise: None,
                options: base.clone().with_str("ctrl.desired_rates", rates),
            });
        }
    }
    let geometric_sr = Scenario::find(Controller::Geometric, Condition::SimulatedReality);
    let pid_sr = Scenario::find(Controller::Pid, Condition::SimulatedReality);
    let configs: [(Scenario, String, Option<&str>); 3] = [
        (geometric_sr, geometric_config("analytic"), Some("analytic")),
        (geometric_sr, geometric_config("finite_difference"), Some("finite_difference")),
        (pid_sr, "PID".to_string(), None),
    ];
    for (scenario, label, rates) in configs {
        for a in NOISE_LEVELS {
            let mut o = base.clone().with_f64("plant.noise_x", &[a; 3]).with_f64("plant.noise_v", &[a; 3]);
            if let Some(r) = rates {
                o = o.with_str("ctrl.desired_rates", r);
            }
            out.push(Variant { question: Question::Noise, scenario, label: label.clone(), noise: Some(a), options: o });
        }
    }
    out
}

/// Runs the variants on the loaded thesis scenarios.
pub fn answer(systems: &[(Scenario, System)], variants: Vec<Variant>, threads: usize) -> Result<Vec<Answer>> {
    let jobs: Vec<_> = variants
        .iter()
        .map(|v| {
            let system = systems.iter().find(|(s, _)| *s == v.scenario).map(|(_, sys)| sys);
            move || -> quadfmi_fmi_import::Result<std::result::Result<Outcome, String>> {
                Ok(match system {
                    Some(system) => fly(system, v.scenario.name, &v.options).map_err(|e| e.to_string()),
                    None => Err(format!("scenario '{}' was not loaded", v.scenario.name)),
                })
            }
        })
        .collect();
    let results = quadfmi_master::sweep::run_parallel(jobs, threads);
    let mut out = Vec::with_capacity(variants.len());
    for (variant, r) in variants.into_iter().zip(results) {
        let outcome = match r {
            Ok(Ok(o)) => o,
            Ok(Err(message)) => return Err(ExperimentError::Sweep { message }),
            Err(source) => return Err(ExperimentError::Simulation { run: variant.label, source }),
        };
        out.push(match outcome {
            Outcome::Flew(f) => {
                let row = f.indices();
                let tv = row.rotors.iter().map(|r| r.tv).sum::<f64>() / 4.0;
                let mae = row.axes.iter().map(|a| a.mae).fold(0.0, f64::max);
                Answer { variant, indices: Some([row.iaes(), row.ises(), tv, mae]), diverged: None }
            }
            Outcome::Diverged { reason, time } => Answer { variant, indices: None, diverged: Some((reason, time)) },
        });
    }
    Ok(out)
}

/// The smallest noise level at which each noise configuration diverged (None: never).
pub fn first_divergence(answers: &[Answer]) -> Vec<(String, Option<f64>)> {
    let mut out: Vec<(String, Option<f64>)> = Vec::new();
    for a in answers.iter().filter(|a| a.variant.question == Question::Noise) {
        let entry = match out.iter().position(|(l, _)| *l == a.variant.label) {
            Some(i) => i,
            None => {
                out.push((a.variant.label.clone(), None));
                out.len() - 1
            }
        };
        if a.diverged.is_some() {
            let level = a.variant.noise.unwrap_or(f64::NAN);
            let first = &mut out[entry].1;
            if first.is_none_or(|f| level < f) {
                *first = Some(level);
            }
        }
    }
    out
}

fn row(a: &Answer, first: &str) -> String {
    match (&a.indices, &a.diverged) {
        (Some([iaes, ises, tv, mae]), _) => format!("| {first} | {iaes:.4} | {ises:.4} | {tv:.4} | {mae:.4} | no |\n"),
        (None, Some((_, t))) => {
            let when = t.map(|t| format!(" at t = {t:.2} s")).unwrap_or_default();
            format!("| {first} | | | | | yes{when} |\n")
        }
        _ => format!("| {first} | | | | | |\n"),
    }
}

const HEADER: &str = "| IAES (m s) | ISES (m² s) | mean TV (N²) | max MAE (m) | diverged |\n";
const RULE: &str = "|---:|---:|---:|---:|---|\n";

/// The answers as Markdown tables, one per question, and the divergence levels.
pub fn to_markdown(answers: &[Answer]) -> String {
    let mut s = String::from("### Reference trajectory\n\n| run | trajectory ");
    s.push_str(HEADER);
    s.push_str("|---|---");
    s.push_str(RULE);
    for a in answers.iter().filter(|a| a.variant.question == Question::Reference) {
        let t = a.variant.label.trim_start_matches("trajectory = ");
        s.push_str(&row(a, &format!("{} | {t}", a.variant.scenario.label())));
    }
    s.push_str("\n### Desired angular rates (geometric controller)\n\n| run | desired_rates ");
    s.push_str(HEADER);
    s.push_str("|---|---");
    s.push_str(RULE);
    for a in answers.iter().filter(|a| a.variant.question == Question::DesiredRates) {
        let r = a.variant.label.trim_start_matches("desired_rates = ");
        s.push_str(&row(a, &format!("{} | {r}", a.variant.scenario.label())));
    }
    s.push_str("\n### Position and velocity noise (SR condition otherwise)\n\n| controller | noise amplitude ");
    s.push_str(HEADER);
    s.push_str("|---|---:");
    s.push_str(RULE);
    for a in answers.iter().filter(|a| a.variant.question == Question::Noise) {
        s.push_str(&row(a, &format!("{} | {}", a.variant.label, a.variant.noise.unwrap_or(f64::NAN))));
    }
    s.push_str("\nFirst noise level (m on position, m/s on velocity) at which a run diverged:\n\n");
    for (label, level) in first_divergence(answers) {
        match level {
            Some(l) => s.push_str(&format!("- {label}: {l}\n")),
            None => s.push_str(&format!("- {label}: none up to {}\n", NOISE_LEVELS[NOISE_LEVELS.len() - 1])),
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn noise_answer(label: &str, level: f64, diverged: bool) -> Answer {
        let scenario = THESIS_RUNS[2];
        Answer {
            variant: Variant {
                question: Question::Noise,
                scenario,
                label: label.into(),
                noise: Some(level),
                options: RunOptions::default(),
            },
            indices: if diverged { None } else { Some([1.0, 0.1, 0.5, 0.2]) },
            diverged: if diverged { Some(("x".into(), Some(3.0))) } else { None },
        }
    }

    #[test]
    fn the_variant_list_covers_the_three_questions() {
        let v = variants(Some(5.0));
        assert_eq!(v.iter().filter(|v| v.question == Question::Reference).count(), 12);
        assert_eq!(v.iter().filter(|v| v.question == Question::DesiredRates).count(), 6);
        assert_eq!(v.iter().filter(|v| v.question == Question::Noise).count(), 3 * NOISE_LEVELS.len());
        assert!(v.iter().all(|v| v.options.stop == Some(5.0)));
        let noisy = v.iter().find(|v| v.noise == Some(0.1)).expect("0.1");
        assert!(noisy.options.starts.iter().any(|(p, vals)| p == "plant.noise_v" && vals.len() == 3));
    }

    #[test]
    fn first_divergence_is_the_lowest_diverged_level() {
        let answers = [
            noise_answer("a", 0.5, true),
            noise_answer("a", 0.1, true),
            noise_answer("a", 0.05, false),
            noise_answer("b", 0.1, false),
        ];
        assert_eq!(first_divergence(&answers), vec![("a".to_string(), Some(0.1)), ("b".to_string(), None)]);
        let md = to_markdown(&answers);
        assert!(md.contains("- a: 0.1") && md.contains("- b: none up to"));
        assert!(md.contains("yes at t = 3.00 s"));
    }
}
