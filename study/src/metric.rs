//! Metrics: one number per case from the recorded signals (here from whole series; a case's
//! run computes them as its rows arrive, in `streaming.rs`, to the same bits). Integrals and
//! averages use the trapezoidal rule on the recorded times (which need not be uniform), as the thesis'
//! indices do; a sample that is not finite makes min, max, mean, RMS and the integral NaN.

use quadfmi_experiment::flight::Record;

use crate::thesis::ThesisIndex as Index;
pub use crate::thesis::ThesisIndex;

/// What a metric computes from its signal x(t).
#[derive(Clone, Debug, PartialEq)]
pub enum MetricKind {
    /// x at the last recorded time.
    Final,
    /// The smallest recorded x.
    Min,
    /// The largest recorded x.
    Max,
    /// The time average (1/T) ∫ x dt.
    Mean,
    /// sqrt((1/T) ∫ x² dt).
    Rms,
    /// ∫ |x| dt.
    IntegralAbs,
    /// The first recorded time at which the condition holds; NaN if it never does.
    FirstTime(Condition),
    /// One of the thesis' Table 5.2 indices, from the flight's named columns.
    Thesis(Index),
}

/// A comparison of a signal with a number: `plant.x[3] < -5`.
#[derive(Clone, Debug, PartialEq)]
pub struct Condition {
    /// The recorded column.
    pub signal: String,
    /// The comparison.
    pub op: Comparison,
    /// The number compared with.
    pub threshold: f64,
}

/// `<`, `<=`, `>`, `>=`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Comparison {
    /// `<`
    Less,
    /// `<=`
    LessOrEqual,
    /// `>`
    Greater,
    /// `>=`
    GreaterOrEqual,
}

impl Condition {
    /// Reads `SIGNAL OP NUMBER`.
    pub fn parse(text: &str) -> Result<Condition, String> {
        // Two-character operators first, so that `<=` is not read as `<` and `= 5`.
        for (token, op) in [
            ("<=", Comparison::LessOrEqual),
            (">=", Comparison::GreaterOrEqual),
            ("<", Comparison::Less),
            (">", Comparison::Greater),
        ] {
            if let Some((signal, number)) = text.split_once(token) {
                let threshold: f64 =
                    number.trim().parse().map_err(|_| format!("'{}' in '{text}' is not a number", number.trim()))?;
                let signal = signal.trim();
                if signal.is_empty() {
                    return Err(format!("'{text}' names no signal"));
                }
                return Ok(Condition { signal: signal.to_string(), op, threshold });
            }
        }
        Err(format!("'{text}' is not a condition like 'plant.x[3] < -5' (<, <=, > or >=)"))
    }

    /// Whether the condition holds for `x` (never for NaN).
    pub fn holds(&self, x: f64) -> bool {
        match self.op {
            Comparison::Less => x < self.threshold,
            Comparison::LessOrEqual => x <= self.threshold,
            Comparison::Greater => x > self.threshold,
            Comparison::GreaterOrEqual => x >= self.threshold,
        }
    }
}

/// A named metric of a study.
#[derive(Clone, Debug, PartialEq)]
pub struct Metric {
    /// Its column in the results.
    pub name: String,
    /// The recorded column it reads (empty for a thesis index, which reads several).
    pub signal: String,
    /// What it computes.
    pub kind: MetricKind,
    /// Its line in the study file.
    pub line: usize,
}

impl Metric {
    /// The metric of a recorded run, or why it cannot be computed (a column not recorded).
    pub fn of(&self, run: &Record, thesis: &mut crate::thesis::Cache) -> Result<f64, String> {
        if let MetricKind::Thesis(index) = &self.kind {
            return thesis.index(run, *index);
        }
        let x = run.series(&self.signal).ok_or_else(|| self.missing_column())?;
        let t = &run.times;
        Ok(match &self.kind {
            MetricKind::Final => x.last().copied().unwrap_or(f64::NAN),
            MetricKind::Min => nan_or(&x, || x.iter().copied().fold(f64::INFINITY, f64::min)),
            MetricKind::Max => nan_or(&x, || x.iter().copied().fold(f64::NEG_INFINITY, f64::max)),
            MetricKind::Mean => nan_or(&x, || average(t, &x, |v| v)),
            MetricKind::Rms => nan_or(&x, || average(t, &x, |v| v * v).sqrt()),
            MetricKind::IntegralAbs => nan_or(&x, || trapezoid(t, &x, f64::abs)),
            MetricKind::FirstTime(c) => t.iter().zip(&x).find(|(_, v)| c.holds(**v)).map_or(f64::NAN, |(t, _)| *t),
            MetricKind::Thesis(_) => unreachable!("handled above"),
        })
    }

    /// The error of a metric whose column was not recorded.
    pub fn missing_column(&self) -> String {
        format!("metric '{}': '{}' is not recorded (add it to the system's record list)", self.name, self.signal)
    }
}

/// NaN when there are no samples or one is not finite, else `f()`.
fn nan_or(x: &[f64], f: impl FnOnce() -> f64) -> f64 {
    if x.is_empty() || x.iter().any(|v| !v.is_finite()) {
        f64::NAN
    } else {
        f()
    }
}

/// ∫ f(x) dt by the trapezoidal rule on the samples.
fn trapezoid(t: &[f64], x: &[f64], f: impl Fn(f64) -> f64) -> f64 {
    t.windows(2).zip(x.windows(2)).map(|(t, x)| 0.5 * (t[1] - t[0]) * (f(x[0]) + f(x[1]))).sum()
}

/// (1/T) ∫ f(x) dt; f(x) itself for a single sample.
fn average(t: &[f64], x: &[f64], f: impl Fn(f64) -> f64) -> f64 {
    let duration = t.last().copied().unwrap_or(0.0) - t.first().copied().unwrap_or(0.0);
    if duration > 0.0 {
        trapezoid(t, x, f) / duration
    } else {
        f(x[0])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// x = sin(2π t) sampled at 1 ms for 2 s.
    fn sine() -> Record {
        let times: Vec<f64> = (0..=2000).map(|k| k as f64 / 1000.0).collect();
        let x = times.iter().map(|t| (2.0 * std::f64::consts::PI * t).sin()).collect();
        Record { columns: vec!["a.x".into()], times, values: vec![x] }
    }

    fn metric(kind: MetricKind) -> f64 {
        let m = Metric { name: "m".into(), signal: "a.x".into(), kind, line: 1 };
        m.of(&sine(), &mut Default::default()).unwrap()
    }

    #[test]
    fn metrics_of_a_sine_match_their_closed_forms() {
        // Over whole periods: mean 0, RMS 1/√2, ∫|sin| = 2 · 2/π; the trapezoid rule's error
        // at 1000 samples a period is below 1e-5 here.
        assert!(metric(MetricKind::Mean).abs() < 1e-12);
        assert!((metric(MetricKind::Rms) - 0.5f64.sqrt()).abs() < 1e-6);
        assert!((metric(MetricKind::IntegralAbs) - 4.0 / std::f64::consts::PI).abs() < 1e-5);
        assert!((metric(MetricKind::Max) - 1.0).abs() < 1e-12 && (metric(MetricKind::Min) + 1.0).abs() < 1e-12);
        assert!(metric(MetricKind::Final).abs() < 1e-12);
        // sin(2π t) < -0.5 first holds just after t = 7/12 s.
        let c = Condition::parse("a.x < -0.5").unwrap();
        let first = metric(MetricKind::FirstTime(c));
        assert!(first > 7.0 / 12.0 && first <= 7.0 / 12.0 + 0.001, "{first}");
        assert!(metric(MetricKind::FirstTime(Condition::parse("a.x >= 2").unwrap())).is_nan(), "never: NaN");
    }

    #[test]
    fn conditions_parse_and_bad_ones_say_why() {
        let c = Condition::parse(" plant.x[3] <= -5e0 ").unwrap();
        assert_eq!((c.signal.as_str(), c.op, c.threshold), ("plant.x[3]", Comparison::LessOrEqual, -5.0));
        assert!(Condition::parse("plant.x[3] = 1").unwrap_err().contains("not a condition"));
        assert!(Condition::parse("plant.x[3] < high").unwrap_err().contains("'high'"));
    }

    #[test]
    fn a_missing_column_is_named() {
        let m = Metric { name: "z".into(), signal: "a.y".into(), kind: MetricKind::Final, line: 1 };
        assert!(m.of(&sine(), &mut Default::default()).unwrap_err().contains("'a.y' is not recorded"));
    }
}
