//! The thesis' Table 5.2 indices as metrics: the only part of a study that knows about
//! quadrotors. The flight's columns are found by name (`plant.x`, `ref.xd`, `plant.rpy`,
//! `plant.rotor_thrust`, and `ctrl.Rc` or `ctrl.rpy_cmd`) and handed to the experiment's own
//! index functions, so a study computes exactly what `quadfmi thesis` reports.

use quadfmi_experiment::flight::{Flight, Record};
use quadfmi_experiment::table::cells;
use quadfmi_experiment::thesis::ThesisRow;

/// One cell of Table 5.2, by its position in the table's order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ThesisIndex(usize);

/// `cells` pairs our values with the thesis' printed ones; only ours are read here.
pub(crate) const NO_THESIS: ThesisRow =
    ThesisRow { iae: [None; 3], ise: [None; 3], mae: [None; 3], iaes: 0.0, ises: 0.0, tpg: [0.0; 4], tv: [0.0; 4] };

/// The names of the indices in Table 5.2 order (`IAE x`, ..., `IAES`, ..., `TV 4`).
pub fn names() -> Vec<String> {
    cells(&Default::default(), &NO_THESIS).into_iter().map(|c| c.index).collect()
}

impl ThesisIndex {
    /// The index called `name`, as Table 5.2 names it.
    pub fn parse(name: &str) -> Result<ThesisIndex, String> {
        let all = names();
        all.iter()
            .position(|n| n == name)
            .map(ThesisIndex)
            .ok_or_else(|| format!("'{name}' is not an index of Table 5.2 (one of: {})", all.join(", ")))
    }
}

impl ThesisIndex {
    /// Its position in Table 5.2's order.
    pub fn position(self) -> usize {
        self.0
    }
}

/// The indices of one run, computed at most once however many metrics ask.
#[derive(Default)]
pub struct Cache(Option<Result<Vec<f64>, String>>);

impl Cache {
    /// The value of `index` for the run `recorded`.
    pub fn index(&mut self, recorded: &Record, index: ThesisIndex) -> Result<f64, String> {
        let values = self.0.get_or_insert_with(|| {
            let flight = Flight::from_record(recorded, "case").map_err(|e| format!("thesis index: {e}"))?;
            Ok(cells(&flight.indices(), &NO_THESIS).into_iter().map(|c| c.ours).collect())
        });
        values.clone().map(|v| v[index.0])
    }
}
