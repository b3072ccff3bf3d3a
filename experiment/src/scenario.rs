//! The thesis' four runs of Table 5.2 and how each is named, filed and labelled.

/// Which controller flies.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Controller {
    /// The geometric SE(3) tracking controller (thesis chapter 3).
    Geometric,
    /// The QuadSim cascaded PID (thesis section 5.4).
    Pid,
}

/// The flight condition.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Condition {
    /// No wind, disturbance, model error or noise.
    Ideal,
    /// The simulated-reality condition of section 5.5.
    SimulatedReality,
}

/// What a run adds to the published law (each an FMU parameter of the geometric controller).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Augmentation {
    /// None: the thesis' run.
    None,
    /// The integral terms of Goodarzi, Lee and Lee 2013.
    Integral,
    /// The moment-priority allocation in place of the thesis' clipping.
    MomentPriority,
}

impl Augmentation {
    /// How the report and the Python rows name it.
    pub fn name(&self) -> &'static str {
        match self {
            Augmentation::None => "none",
            Augmentation::Integral => "integral",
            Augmentation::MomentPriority => "moment priority",
        }
    }
}

/// One of the thesis' runs: a system file in the scenarios folder.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Scenario {
    /// Short name, also the file stem: `geometric_ideal`.
    pub name: &'static str,
    /// The controller.
    pub controller: Controller,
    /// The condition.
    pub condition: Condition,
    /// What the run adds to the published law (`None` for the thesis' runs).
    pub augmentation: Augmentation,
}

impl Scenario {
    /// The system file's name in the scenarios folder.
    pub fn file_name(&self) -> String {
        format!("{}.toml", self.name)
    }

    /// The label of Table 5.2: "geometric, ideal".
    pub fn label(&self) -> &'static str {
        match (self.augmentation, self.condition) {
            (Augmentation::None, _) => {}
            (Augmentation::Integral, Condition::Ideal) => return "geometric + integral, ideal",
            (Augmentation::Integral, Condition::SimulatedReality) => return "geometric + integral, SR",
            (Augmentation::MomentPriority, Condition::Ideal) => return "geometric + moment priority, ideal",
            (Augmentation::MomentPriority, Condition::SimulatedReality) => return "geometric + moment priority, SR",
        }
        match (self.controller, self.condition) {
            (Controller::Geometric, Condition::Ideal) => "geometric, ideal",
            (Controller::Pid, Condition::Ideal) => "PID, ideal",
            (Controller::Geometric, Condition::SimulatedReality) => "geometric, SR",
            (Controller::Pid, Condition::SimulatedReality) => "PID, SR",
        }
    }

    /// The run with the same controller in the other condition.
    pub fn find(controller: Controller, condition: Condition) -> Scenario {
        let found = THESIS_RUNS.iter().find(|s| s.controller == controller && s.condition == condition);
        // THESIS_RUNS holds every combination, so the fallback is never taken.
        *found.unwrap_or(&THESIS_RUNS[0])
    }
}

/// The four runs in the order of Table 5.2.
pub const THESIS_RUNS: [Scenario; 4] = [
    Scenario {
        name: "geometric_ideal",
        controller: Controller::Geometric,
        condition: Condition::Ideal,
        augmentation: Augmentation::None,
    },
    Scenario {
        name: "pid_ideal",
        controller: Controller::Pid,
        condition: Condition::Ideal,
        augmentation: Augmentation::None,
    },
    Scenario {
        name: "geometric_sr",
        controller: Controller::Geometric,
        condition: Condition::SimulatedReality,
        augmentation: Augmentation::None,
    },
    Scenario {
        name: "pid_sr",
        controller: Controller::Pid,
        condition: Condition::SimulatedReality,
        augmentation: Augmentation::None,
    },
];

/// The geometric runs again with one augmentation each, as extra columns of Table 5.2,
/// compared with the thesis' geometric runs: integral action (Goodarzi, Lee and Lee 2013), and
/// the moment-priority allocation.
pub const EXTRA_RUNS: [Scenario; 4] = [
    Scenario {
        name: "geometric_ideal_integral",
        controller: Controller::Geometric,
        condition: Condition::Ideal,
        augmentation: Augmentation::Integral,
    },
    Scenario {
        name: "geometric_sr_integral",
        controller: Controller::Geometric,
        condition: Condition::SimulatedReality,
        augmentation: Augmentation::Integral,
    },
    Scenario {
        name: "geometric_ideal_priority",
        controller: Controller::Geometric,
        condition: Condition::Ideal,
        augmentation: Augmentation::MomentPriority,
    },
    Scenario {
        name: "geometric_sr_priority",
        controller: Controller::Geometric,
        condition: Condition::SimulatedReality,
        augmentation: Augmentation::MomentPriority,
    },
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_combination_is_found_once() {
        for c in [Controller::Geometric, Controller::Pid] {
            for k in [Condition::Ideal, Condition::SimulatedReality] {
                let s = Scenario::find(c, k);
                assert_eq!((s.controller, s.condition), (c, k));
                assert_eq!(THESIS_RUNS.iter().filter(|r| **r == s).count(), 1);
            }
        }
        assert_eq!(THESIS_RUNS[2].file_name(), "geometric_sr.toml");
    }
}
