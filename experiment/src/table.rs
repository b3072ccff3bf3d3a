//! Table 5.2 side by side with the thesis: one cell per index and run, ours, the thesis' and
//! their ratio; as plain text for the terminal and as Markdown for the report; and the list of
//! cells that differ by more than a factor.

use quadfmi_quadrotor::metrics::Table52Row;

use crate::scenario::Scenario;
use crate::thesis::{thesis_row, ThesisRow};

/// One cell of the comparison.
#[derive(Clone, Debug, PartialEq)]
pub struct Cell {
    /// The index, e.g. `IAE x`, `IAES`, `TPG 1`.
    pub index: String,
    /// Unit of the index.
    pub unit: &'static str,
    /// Our value.
    pub ours: f64,
    /// The thesis' value, if it gives one.
    pub thesis: Option<f64>,
}

impl Cell {
    /// ours / thesis, if the thesis gives a non-zero value.
    pub fn ratio(&self) -> Option<f64> {
        self.thesis.filter(|t| *t != 0.0).map(|t| self.ours / t)
    }

    /// Whether ours and the thesis' differ by more than `factor` either way (or ours is not
    /// finite).
    pub fn differs_by_more_than(&self, factor: f64) -> bool {
        match self.ratio() {
            Some(r) => !(r.is_finite() && r > 0.0) || r > factor || r < 1.0 / factor,
            None => false,
        }
    }
}

/// The cells of one run, in table order: per-axis IAE, ISE, MAE, then IAES, ISES, then TPG
/// and TV per rotor.
pub fn cells(ours: &Table52Row, thesis: &ThesisRow) -> Vec<Cell> {
    let mut out = Vec::new();
    let axes = ["x", "y", "z"];
    let mut push = |index: String, unit, ours, thesis| out.push(Cell { index, unit, ours, thesis });
    for (i, a) in axes.iter().enumerate() {
        push(format!("IAE {a}"), "m s", ours.axes[i].iae, thesis.iae[i]);
    }
    for (i, a) in axes.iter().enumerate() {
        push(format!("ISE {a}"), "m² s", ours.axes[i].ise, thesis.ise[i]);
    }
    for (i, a) in axes.iter().enumerate() {
        push(format!("MAE {a}"), "m", ours.axes[i].mae, thesis.mae[i]);
    }
    push("IAES".into(), "m s", ours.iaes(), Some(thesis.iaes));
    push("ISES".into(), "m² s", ours.ises(), Some(thesis.ises));
    for i in 0..4 {
        push(format!("TPG {}", i + 1), "N s", ours.rotors[i].tpg, Some(thesis.tpg[i]));
    }
    for i in 0..4 {
        push(format!("TV {}", i + 1), "N²", ours.rotors[i].tv, Some(thesis.tv[i]));
    }
    out
}

/// Our Table 5.2 rows next to the thesis'.
#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    /// Per run: the scenario and its cells.
    pub runs: Vec<(Scenario, Vec<Cell>)>,
}

/// A cell that differs from the thesis by more than the chosen factor.
#[derive(Clone, Debug, PartialEq)]
pub struct Outlier {
    /// The run.
    pub run: Scenario,
    /// The cell.
    pub cell: Cell,
}

fn number(v: f64) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    let a = v.abs();
    if a != 0.0 && !(1e-3..1e5).contains(&a) {
        format!("{v:.3e}")
    } else if a >= 100.0 {
        format!("{v:.2}")
    } else {
        format!("{v:.4}")
    }
}

fn optional(v: Option<f64>) -> String {
    v.map(number).unwrap_or_default()
}

impl Comparison {
    /// Compares each run's indices with the thesis' row for it.
    pub fn new(runs: &[(Scenario, Table52Row)]) -> Self {
        Comparison { runs: runs.iter().map(|(s, row)| (*s, cells(row, &thesis_row(s)))).collect() }
    }

    /// Every cell, of every run, that differs by more than `factor`.
    pub fn outliers(&self, factor: f64) -> Vec<Outlier> {
        self.runs
            .iter()
            .flat_map(|(s, cells)| {
                cells.iter().filter(|c| c.differs_by_more_than(factor)).map(|c| Outlier { run: *s, cell: c.clone() })
            })
            .collect()
    }

    fn index_names(&self) -> Vec<(String, &'static str)> {
        self.runs.first().map(|(_, c)| c.iter().map(|c| (c.index.clone(), c.unit)).collect()).unwrap_or_default()
    }

    /// The table for a terminal: one line per index, for each run ours | thesis | ratio.
    pub fn to_text(&self) -> String {
        let mut s = format!("{:<8} {:<5}", "index", "unit");
        for (run, _) in &self.runs {
            s.push_str(&format!(" | {:^31}", run.label()));
        }
        s.push('\n');
        s.push_str(&format!("{:<14}", ""));
        for _ in &self.runs {
            s.push_str(&format!(" | {:>10} {:>10} {:>9}", "ours", "thesis", "ratio"));
        }
        s.push('\n');
        for (k, (name, unit)) in self.index_names().iter().enumerate() {
            s.push_str(&format!("{name:<8} {unit:<5}"));
            for (_, cells) in &self.runs {
                let c = &cells[k];
                let ratio = c.ratio().map(|r| format!("{r:.2}")).unwrap_or_default();
                s.push_str(&format!(" | {:>10} {:>10} {:>9}", number(c.ours), optional(c.thesis), ratio));
            }
            s.push('\n');
        }
        s
    }

    /// The table as Markdown, the same layout.
    pub fn to_markdown(&self) -> String {
        let mut s = String::from("| index | unit |");
        for (run, _) in &self.runs {
            s.push_str(&format!(" {0} ours | {0} thesis | ratio |", run.label()));
        }
        s.push_str("\n|---|---|");
        for _ in &self.runs {
            s.push_str("---:|---:|---:|");
        }
        s.push('\n');
        for (k, (name, unit)) in self.index_names().iter().enumerate() {
            s.push_str(&format!("| {name} | {unit} |"));
            for (_, cells) in &self.runs {
                let c = &cells[k];
                let ratio = c.ratio().map(|r| format!("{r:.2}")).unwrap_or_default();
                let flag = if c.differs_by_more_than(2.0) { " **>2x**" } else { "" };
                s.push_str(&format!(" {} | {} | {}{} |", number(c.ours), optional(c.thesis), ratio, flag));
            }
            s.push('\n');
        }
        s
    }

    /// Results as CSV: one line per run and index.
    pub fn to_csv(&self) -> String {
        let mut s = String::from("run,index,unit,ours,thesis,ratio\n");
        for (run, cells) in &self.runs {
            for c in cells {
                let thesis = c.thesis.map(|t| t.to_string()).unwrap_or_default();
                let ratio = c.ratio().map(|r| r.to_string()).unwrap_or_default();
                s.push_str(&format!("{},{},{},{},{},{}\n", run.name, c.index, c.unit, c.ours, thesis, ratio));
            }
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::THESIS_RUNS;
    use quadfmi_quadrotor::metrics::{AxisIndices, RotorIndices};

    fn row(scale: f64) -> Table52Row {
        // The thesis' geometric ideal row, scaled.
        let t = thesis_row(&THESIS_RUNS[0]);
        let axis = |i: usize| AxisIndices {
            iae: t.iae[i].unwrap_or(0.0) * scale,
            ise: t.ise[i].unwrap_or(0.0) * scale,
            mae: t.mae[i].unwrap_or(0.05) * scale,
        };
        Table52Row {
            axes: [axis(0), axis(1), axis(2)],
            rotors: [0, 1, 2, 3].map(|i| RotorIndices { tpg: t.tpg[i] * scale, tv: t.tv[i] * scale }),
        }
    }

    #[test]
    fn ratios_blanks_and_outliers() {
        let cmp = Comparison::new(&[(THESIS_RUNS[0], row(1.0)), (THESIS_RUNS[0], row(2.5))]);
        let first = &cmp.runs[0].1;
        assert_eq!(first.len(), 9 + 2 + 8);
        // The thesis gives no MAE z for this run: no ratio, never an outlier.
        let mae_z = first.iter().find(|c| c.index == "MAE z").expect("cell");
        assert_eq!(mae_z.thesis, None);
        assert_eq!(mae_z.ratio(), None);
        for c in first.iter().filter(|c| c.thesis.is_some()) {
            assert!((c.ratio().expect("ratio") - 1.0).abs() < 1e-3, "{}", c.index);
        }
        // 2.5x: every cell with a thesis value is an outlier at factor 2, none at factor 3.
        assert_eq!(cmp.outliers(2.0).len(), 18);
        assert!(cmp.outliers(2.0).iter().all(|o| o.cell.index != "MAE z"));
        assert_eq!(cmp.outliers(3.0).len(), 0);
        let below = Cell { index: "x".into(), unit: "m", ours: 0.3, thesis: Some(1.0) };
        assert!(below.differs_by_more_than(2.0));
        let nan = Cell { index: "x".into(), unit: "m", ours: f64::NAN, thesis: Some(1.0) };
        assert!(nan.differs_by_more_than(2.0));
    }

    #[test]
    fn text_markdown_and_csv_carry_every_cell() {
        let cmp = Comparison::new(&[(THESIS_RUNS[0], row(1.0)), (THESIS_RUNS[3], row(3.0))]);
        let text = cmp.to_text();
        assert_eq!(text.lines().count(), 2 + 19);
        assert!(text.contains("geometric, ideal") && text.contains("PID, SR"));
        assert!(text.lines().any(|l| l.starts_with("IAES") && l.contains("0.8130")));
        let md = cmp.to_markdown();
        assert_eq!(md.lines().count(), 2 + 19);
        assert!(md.contains("**>2x**"));
        let csv = cmp.to_csv();
        assert_eq!(csv.lines().count(), 1 + 2 * 19);
        assert!(csv.contains("geometric_ideal,IAES,m s,"));
    }
}
