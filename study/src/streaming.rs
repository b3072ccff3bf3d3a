//! A case's metrics computed as its rows arrive: the run's observer keeps a few numbers per
//! metric, read from the columns the metric names, and no series. Every sum adds its terms in
//! the order of the samples, from the value `Iterator::sum` starts at, with the very
//! expressions of [`Metric::of`] and of the thesis' indices over whole series, so that the
//! results are theirs bit for bit (the tests here run both on the same rows).

use quadfmi_experiment::error::ExperimentError;
use quadfmi_experiment::table::cells;
use quadfmi_fmi_import::Result;
use quadfmi_master::{ColumnNames, Observer};
use quadfmi_quadrotor::metrics::{AxisIndices, RotorIndices, Table52Row};

use crate::metric::{Condition, Metric, MetricKind};
use crate::thesis::NO_THESIS;

/// What a sum of no terms is: the value `Iterator::sum` starts at (its sign shows in an
/// integral over fewer than two samples).
fn empty_sum() -> f64 {
    std::iter::empty::<f64>().sum()
}

/// ∫ y dt by the trapezoidal rule, one sample (t, y) at a time.
#[derive(Clone, Copy, Debug)]
struct Trapezoid {
    sum: f64,
    previous: Option<(f64, f64)>,
}

impl Trapezoid {
    fn new() -> Trapezoid {
        Trapezoid { sum: empty_sum(), previous: None }
    }

    #[inline]
    fn push(&mut self, t: f64, y: f64) {
        if let Some((t0, y0)) = self.previous {
            self.sum += 0.5 * (t - t0) * (y0 + y);
        }
        self.previous = Some((t, y));
    }
}

/// The state of one signal metric.
#[derive(Clone, Debug)]
enum Accumulator {
    Final(f64),
    Min(f64),
    Max(f64),
    /// The integral of x (mean) or x² (RMS), and f(x) at the first sample.
    Average {
        integral: Trapezoid,
        first: Option<f64>,
        square: bool,
    },
    IntegralAbs(Trapezoid),
    FirstTime {
        condition: Condition,
        at: Option<f64>,
    },
}

/// A signal metric bound to its column, with whether every sample so far was finite.
#[derive(Clone, Debug)]
struct Signal {
    column: usize,
    finite: bool,
    accumulator: Accumulator,
}

impl Signal {
    #[inline]
    fn push(&mut self, t: f64, x: f64) {
        self.finite &= x.is_finite();
        match &mut self.accumulator {
            Accumulator::Final(last) => *last = x,
            Accumulator::Min(m) => *m = m.min(x),
            Accumulator::Max(m) => *m = m.max(x),
            Accumulator::Average { integral, first, square } => {
                let y = if *square { x * x } else { x };
                first.get_or_insert(y);
                integral.push(t, y);
            }
            Accumulator::IntegralAbs(integral) => integral.push(t, x.abs()),
            Accumulator::FirstTime { condition, at } => {
                if at.is_none() && condition.holds(x) {
                    *at = Some(t);
                }
            }
        }
    }

    /// The metric's value over `rows` samples from `first_time` to `last_time`.
    fn value(&self, rows: u64, first_time: f64, last_time: f64) -> f64 {
        // As `nan_or`: no samples or one not finite make NaN (except Final and FirstTime).
        let nan = rows == 0 || !self.finite;
        match &self.accumulator {
            Accumulator::Final(last) => *last,
            Accumulator::FirstTime { at, .. } => at.unwrap_or(f64::NAN),
            _ if nan => f64::NAN,
            Accumulator::Min(m) | Accumulator::Max(m) => *m,
            Accumulator::Average { integral, first, square } => {
                let duration = last_time - first_time;
                let mean = if duration > 0.0 { integral.sum / duration } else { first.unwrap_or(f64::NAN) };
                if *square {
                    mean.sqrt()
                } else {
                    mean
                }
            }
            Accumulator::IntegralAbs(integral) => integral.sum,
        }
    }
}

/// The thesis' indices as the rows arrive: the position errors' integrals and maximum per
/// axis, the thrusts' integrals per rotor.
#[derive(Clone, Debug)]
struct Thesis {
    /// Columns of x[i] and xd[i] per axis, and of each rotor's thrust.
    x: [usize; 3],
    xd: [usize; 3],
    thrust: [usize; 4],
    iae: [Trapezoid; 3],
    ise: [Trapezoid; 3],
    mae: [f64; 3],
    tpg: [Trapezoid; 4],
    thrust_squared: [Trapezoid; 4],
}

impl Thesis {
    /// Finds the columns the flight's extraction asks for, in its order (the attitude and its
    /// command too, which the indices do not read: a record without them errs as it does
    /// there), or the error it gives.
    fn bind(columns: &ColumnNames) -> std::result::Result<Thesis, String> {
        let find = |name: String| {
            columns.position(&name).ok_or_else(|| {
                let e = ExperimentError::MissingColumn { run: "case".into(), column: name };
                format!("thesis index: {e}")
            })
        };
        let triple = |base: &str| -> std::result::Result<[usize; 3], String> {
            Ok([find(format!("{base}[1]"))?, find(format!("{base}[2]"))?, find(format!("{base}[3]"))?])
        };
        let x = triple("plant.x")?;
        let xd = triple("ref.xd")?;
        triple("plant.rpy")?;
        let mut thrust = [0; 4];
        for (i, c) in thrust.iter_mut().enumerate() {
            *c = find(format!("plant.rotor_thrust[{}]", i + 1))?;
        }
        if columns.position("ctrl.Rc[1,1]").is_some() {
            for e in 0..9 {
                find(format!("ctrl.Rc[{},{}]", e / 3 + 1, e % 3 + 1))?;
            }
        } else {
            triple("ctrl.rpy_cmd")?;
        }
        Ok(Thesis {
            x,
            xd,
            thrust,
            iae: [Trapezoid::new(); 3],
            ise: [Trapezoid::new(); 3],
            mae: [0.0; 3],
            tpg: [Trapezoid::new(); 4],
            thrust_squared: [Trapezoid::new(); 4],
        })
    }

    #[inline]
    fn push(&mut self, t: f64, values: &[f64]) {
        for i in 0..3 {
            let e = at(values, self.x[i]) - at(values, self.xd[i]);
            self.iae[i].push(t, e.abs());
            self.ise[i].push(t, e * e);
            self.mae[i] = self.mae[i].max(e.abs());
        }
        for j in 0..4 {
            let th = at(values, self.thrust[j]);
            self.tpg[j].push(t, th);
            self.thrust_squared[j].push(t, th * th);
        }
    }

    /// Table 5.2's cells in its order, as `quadfmi thesis` computes them.
    fn cells(&self, rows: u64, first_time: f64, last_time: f64) -> Vec<f64> {
        let tv = |j: usize| {
            // As the thesis' TV: no variance unless the run lasted.
            if !(rows > 0 && last_time > first_time) {
                return 0.0;
            }
            let duration = last_time - first_time;
            let mean = self.tpg[j].sum / duration;
            let mean_square = self.thrust_squared[j].sum / duration;
            (mean_square - mean * mean).max(0.0)
        };
        let row = Table52Row {
            axes: [0, 1, 2].map(|i| AxisIndices { iae: self.iae[i].sum, ise: self.ise[i].sum, mae: self.mae[i] }),
            rotors: [0, 1, 2, 3].map(|j| RotorIndices { tpg: self.tpg[j].sum, tv: tv(j) }),
        };
        cells(&row, &NO_THESIS).into_iter().map(|c| c.ours).collect()
    }
}

/// Value `c` of a row (NaN past its end, as the recording observer keeps it).
#[inline]
fn at(values: &[f64], c: usize) -> f64 {
    values.get(c).copied().unwrap_or(f64::NAN)
}

/// How a metric reads the rows: its own accumulator, the shared thesis indices, or the error
/// it will give (a column not recorded).
#[derive(Clone, Debug)]
enum Binding {
    Signal(Signal),
    Thesis(usize),
    Missing(String),
}

/// The observer that computes a study's metrics for one run.
#[derive(Clone, Debug)]
pub struct StreamingMetrics<'a> {
    metrics: &'a [Metric],
    bindings: Vec<Binding>,
    /// The thesis' indices, when a metric asks for one, or why they cannot be computed.
    thesis: Option<std::result::Result<Thesis, String>>,
    rows: u64,
    first_time: f64,
    last_time: f64,
}

impl<'a> StreamingMetrics<'a> {
    /// An observer for `metrics`, bound to the columns when the run starts.
    pub fn new(metrics: &'a [Metric]) -> StreamingMetrics<'a> {
        StreamingMetrics {
            metrics,
            bindings: Vec::new(),
            thesis: None,
            rows: 0,
            first_time: f64::NAN,
            last_time: f64::NAN,
        }
    }

    /// The time of the last row, if there was one.
    pub fn last_time(&self) -> Option<f64> {
        (self.rows > 0).then_some(self.last_time)
    }

    /// Each metric's value over the rows seen, or the first metric's error (in the order of
    /// the metrics), as [`Metric::of`] gives them for the recorded run.
    pub fn values(&self) -> std::result::Result<Vec<f64>, String> {
        let thesis = match &self.thesis {
            Some(Ok(t)) => Some(Ok(t.cells(self.rows, self.first_time, self.last_time))),
            Some(Err(e)) => Some(Err(e.clone())),
            None => None,
        };
        self.bindings
            .iter()
            .map(|b| match b {
                Binding::Signal(s) => Ok(s.value(self.rows, self.first_time, self.last_time)),
                Binding::Thesis(index) => match &thesis {
                    Some(Ok(cells)) => Ok(cells[*index]),
                    Some(Err(e)) => Err(e.clone()),
                    None => unreachable!("bound with the thesis' indices"),
                },
                Binding::Missing(e) => Err(e.clone()),
            })
            .collect()
    }
}

impl Observer for StreamingMetrics<'_> {
    fn start(&mut self, columns: &ColumnNames) -> Result<()> {
        let mut thesis = None;
        self.bindings = self
            .metrics
            .iter()
            .map(|m| {
                let accumulator = match &m.kind {
                    MetricKind::Thesis(index) => {
                        thesis.get_or_insert_with(|| Thesis::bind(columns));
                        return Binding::Thesis(index.position());
                    }
                    MetricKind::Final => Accumulator::Final(f64::NAN),
                    MetricKind::Min => Accumulator::Min(f64::INFINITY),
                    MetricKind::Max => Accumulator::Max(f64::NEG_INFINITY),
                    MetricKind::Mean => Accumulator::Average { integral: Trapezoid::new(), first: None, square: false },
                    MetricKind::Rms => Accumulator::Average { integral: Trapezoid::new(), first: None, square: true },
                    MetricKind::IntegralAbs => Accumulator::IntegralAbs(Trapezoid::new()),
                    MetricKind::FirstTime(c) => Accumulator::FirstTime { condition: c.clone(), at: None },
                };
                match columns.position(&m.signal) {
                    Some(column) => Binding::Signal(Signal { column, finite: true, accumulator }),
                    None => Binding::Missing(m.missing_column()),
                }
            })
            .collect();
        self.thesis = thesis;
        Ok(())
    }

    fn record(&mut self, time: f64, values: &[f64]) -> Result<()> {
        if self.rows == 0 {
            self.first_time = time;
        }
        self.rows += 1;
        self.last_time = time;
        for b in &mut self.bindings {
            if let Binding::Signal(s) = b {
                s.push(time, at(values, s.column));
            }
        }
        if let Some(Ok(thesis)) = &mut self.thesis {
            thesis.push(time, values);
        }
        Ok(())
    }

    fn finish(&mut self) -> Result<()> {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::thesis::ThesisIndex;
    use quadfmi_experiment::flight::Record;

    /// The metrics of `rows` through the streaming observer and through the recorded run.
    fn both(metrics: &[Metric], columns: &[&str], times: &[f64], rows: &[Vec<f64>]) -> [Result2; 2] {
        let names: Vec<String> = columns.iter().map(|c| c.to_string()).collect();
        let column_names: ColumnNames = names.iter().collect();
        let mut streaming = StreamingMetrics::new(metrics);
        let mut record = Record::default();
        for o in [&mut streaming as &mut dyn Observer, &mut record] {
            o.start(&column_names).unwrap();
            for (t, r) in times.iter().zip(rows) {
                o.record(*t, r).unwrap();
            }
            o.finish().unwrap();
        }
        let mut cache = crate::thesis::Cache::default();
        let recorded: Result2 = metrics.iter().map(|m| m.of(&record, &mut cache)).collect();
        [streaming.values(), recorded]
    }

    type Result2 = std::result::Result<Vec<f64>, String>;

    fn bits(r: &Result2) -> std::result::Result<Vec<u64>, String> {
        r.clone().map(|v| v.iter().map(|x| x.to_bits()).collect())
    }

    fn signal_metrics(signal: &str) -> Vec<Metric> {
        let kinds = [
            MetricKind::Final,
            MetricKind::Min,
            MetricKind::Max,
            MetricKind::Mean,
            MetricKind::Rms,
            MetricKind::IntegralAbs,
            MetricKind::FirstTime(Condition::parse(&format!("{signal} > 0.3")).unwrap()),
        ];
        kinds.into_iter().map(|kind| Metric { name: "m".into(), signal: signal.into(), kind, line: 1 }).collect()
    }

    /// A pseudo-random but fixed signal on non-uniform times.
    fn wiggly(n: usize) -> (Vec<f64>, Vec<Vec<f64>>) {
        let mut t = 0.0;
        let mut times = Vec::new();
        let mut rows = Vec::new();
        for k in 0..n {
            times.push(t);
            t += 0.001 * (1.0 + (k % 7) as f64 / 3.0);
            let k = k as f64;
            rows.push(vec![(0.37 * k).sin() * 1.3 + 0.1, (0.011 * k).cos() - 0.2 * (1.7 * k).sin()]);
        }
        (times, rows)
    }

    #[test]
    fn signal_metrics_equal_those_of_the_recorded_series_bit_for_bit() {
        let mut metrics = signal_metrics("a");
        metrics.extend(signal_metrics("b"));
        for n in [0, 1, 2, 3, 1000, 30001] {
            let (times, rows) = wiggly(n);
            let [streamed, recorded] = both(&metrics, &["a", "b"], &times, &rows);
            assert_eq!(bits(&streamed), bits(&recorded), "{n} rows");
        }
        // One sample at one time: the mean is the sample, the integral the empty sum.
        let [streamed, recorded] = both(&metrics, &["a", "b"], &[0.5, 0.5], &[vec![-0.0, 2.0], vec![-0.0, 3.0]]);
        assert_eq!(bits(&streamed), bits(&recorded));
    }

    #[test]
    fn a_sample_that_is_not_finite_gives_what_the_recorded_series_gives() {
        let metrics = signal_metrics("a");
        let (times, mut rows) = wiggly(50);
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            rows[20][0] = bad;
            let [streamed, recorded] = both(&metrics, &["a", "b"], &times, &rows);
            assert_eq!(bits(&streamed), bits(&recorded));
            let v = streamed.unwrap();
            assert!(v[1].is_nan() && v[3].is_nan() && v[5].is_nan(), "min, mean, integral: {v:?}");
            assert!(v[0].is_finite(), "the final value is the last sample's");
        }
    }

    #[test]
    fn a_column_not_recorded_errs_as_the_recorded_run_does() {
        let mut metrics = signal_metrics("a");
        metrics.push(Metric { name: "z".into(), signal: "nope".into(), kind: MetricKind::Max, line: 3 });
        metrics.push(Metric { name: "w".into(), signal: "other".into(), kind: MetricKind::Max, line: 4 });
        let (times, rows) = wiggly(10);
        let [streamed, recorded] = both(&metrics, &["a", "b"], &times, &rows);
        assert!(streamed.as_ref().unwrap_err().contains("'nope' is not recorded"), "{streamed:?}");
        assert_eq!(streamed, recorded);
    }

    /// The columns of a flight: position, reference, attitude, thrusts and `command`.
    fn flight_columns(command: &str) -> Vec<String> {
        let mut c = Vec::new();
        for base in ["plant.x", "ref.xd", "plant.rpy"] {
            c.extend((1..=3).map(|i| format!("{base}[{i}]")));
        }
        c.extend((1..=4).map(|i| format!("plant.rotor_thrust[{i}]")));
        match command {
            "Rc" => c.extend((0..9).map(|e| format!("ctrl.Rc[{},{}]", e / 3 + 1, e % 3 + 1))),
            "rpy_cmd" => c.extend((1..=3).map(|i| format!("ctrl.rpy_cmd[{i}]"))),
            _ => {}
        }
        c
    }

    fn thesis_metrics() -> Vec<Metric> {
        crate::thesis::names()
            .iter()
            .map(|n| Metric {
                name: n.clone(),
                signal: String::new(),
                kind: MetricKind::Thesis(ThesisIndex::parse(n).unwrap()),
                line: 1,
            })
            .collect()
    }

    #[test]
    fn thesis_indices_equal_those_of_the_recorded_flight_bit_for_bit() {
        let mut metrics = thesis_metrics();
        metrics.extend(signal_metrics("plant.x[3]"));
        for command in ["Rc", "rpy_cmd"] {
            let columns = flight_columns(command);
            let names: Vec<&str> = columns.iter().map(String::as_str).collect();
            for n in [0, 1, 2, 5000] {
                let (times, _) = wiggly(n);
                let rows: Vec<Vec<f64>> = (0..n)
                    .map(|k| {
                        let k = k as f64;
                        (0..columns.len()).map(|c| (0.01 * k * (c + 1) as f64).sin() + 0.5 * c as f64).collect()
                    })
                    .collect();
                let [streamed, recorded] = both(&metrics, &names, &times, &rows);
                assert!(recorded.is_ok(), "{recorded:?}");
                assert_eq!(bits(&streamed), bits(&recorded), "{command}, {n} rows");
            }
        }
    }

    #[test]
    fn a_flight_without_its_attitude_command_errs_as_the_recorded_flight_does() {
        let columns = flight_columns("none");
        let names: Vec<&str> = columns.iter().map(String::as_str).collect();
        let (times, _) = wiggly(3);
        let rows = vec![vec![0.0; columns.len()]; 3];
        let [streamed, recorded] = both(&thesis_metrics(), &names, &times, &rows);
        assert!(streamed.as_ref().unwrap_err().contains("'ctrl.rpy_cmd[1]'"), "{streamed:?}");
        assert_eq!(streamed, recorded);
    }
}
