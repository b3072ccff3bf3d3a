//! The results table: a row per case with its parameters, metrics, status, message and wall
//! time. A row is also a line of CSV, so that rows cross process and machine boundaries (pool
//! workers, Dask tasks) as text and are read back unchanged.
//!
//! Numbers are written in Rust's shortest round-trip form (`{:?}`: `0.1`, `1e-7`, `NaN`), so
//! a number read back is the same bits. Everything but the wall time is a function of the
//! study and the case number; the wall time is the last column, which identity checks leave
//! out (`Table::to_csv_without_wall_time`).

use std::collections::BTreeSet;
use std::fmt::Write as _;
use std::path::Path;

use quadfmi_fmi_import::variables::Value;
use quadfmi_fmi_import::{Error, ErrorKind, Result};

use crate::csv::{quote, records};
use crate::factor::{Factor, Levels, Target};

/// The type of a factor's column.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Numbers with a fraction (written `{:?}`).
    Float,
    /// Integers.
    Int,
    /// `true` / `false`.
    Bool,
    /// Text.
    Str,
}

impl Kind {
    /// The column type of a factor: integers only for integer levels.
    pub fn of(factor: &Factor) -> Kind {
        match (&factor.levels, &factor.target) {
            (_, Target::System) => Kind::Str,
            (Levels::Random(crate::distribution::Distribution::Integers { .. }), _) => Kind::Int,
            (Levels::Random(_), _) => Kind::Float,
            (Levels::Grid(values), _) => {
                if values.iter().all(|v| matches!(v, Value::Int(_))) {
                    Kind::Int
                } else if values.iter().all(|v| matches!(v, Value::Bool(_))) {
                    Kind::Bool
                } else if values.iter().all(|v| v.as_f64().is_some()) {
                    Kind::Float
                } else {
                    Kind::Str
                }
            }
        }
    }

    /// Its name in the table's description file.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Float => "float",
            Kind::Int => "int",
            Kind::Bool => "bool",
            Kind::Str => "string",
        }
    }

    /// The kind called `name`.
    pub fn parse(name: &str) -> Option<Kind> {
        [Kind::Float, Kind::Int, Kind::Bool, Kind::Str].into_iter().find(|k| k.name() == name)
    }

    fn format(self, v: &Value) -> String {
        match (self, v) {
            (Kind::Float, v) => format!("{:?}", v.as_f64().unwrap_or(f64::NAN)),
            (_, Value::Float(x)) => format!("{x:?}"),
            (_, Value::Int(i)) => i.to_string(),
            (_, Value::Bool(b)) => b.to_string(),
            (_, Value::Str(s)) => quote(s).into_owned(),
        }
    }

    fn read(self, text: &str) -> Option<Value> {
        match self {
            Kind::Float => text.parse().ok().map(Value::Float),
            Kind::Int => text.parse().ok().map(Value::Int),
            Kind::Bool => text.parse().ok().map(Value::Bool),
            Kind::Str => Some(Value::Str(text.to_string())),
        }
    }
}

/// The columns of a table: `case`, the factors, the metrics, `status`, `message`, `wall_time`.
#[derive(Clone, Debug, PartialEq)]
pub struct Columns {
    /// Factor names and types.
    pub factors: Vec<(String, Kind)>,
    /// Metric names.
    pub metrics: Vec<String>,
}

impl Columns {
    /// The header line.
    pub fn header(&self) -> String {
        let names = std::iter::once("case".to_string())
            .chain(self.factors.iter().map(|(n, _)| n.clone()))
            .chain(self.metrics.iter().cloned())
            .chain(["status", "message", "wall_time"].map(String::from));
        names.map(|n| quote(&n).into_owned()).collect::<Vec<_>>().join(",")
    }
}

impl Columns {
    /// The number of fields of a row.
    pub fn width(&self) -> usize {
        4 + self.factors.len() + self.metrics.len()
    }

    /// Each factor value as the table writes it.
    pub(crate) fn parameter_texts(&self, values: &[Value]) -> Vec<String> {
        self.factors.iter().zip(values).map(|((_, kind), v)| kind.format(v)).collect()
    }
}

/// How a case ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    /// It ran and its metrics are computed.
    Ok,
    /// It erred or crashed; the message says how.
    Failed,
    /// It exceeded its time limit and was stopped.
    Timeout,
    /// A value left its limit (the system's `[limits]`): the flight diverged.
    Limit,
}

impl Status {
    /// `ok`, `failed`, `timeout` or `limit`.
    pub fn as_str(self) -> &'static str {
        match self {
            Status::Ok => "ok",
            Status::Failed => "failed",
            Status::Timeout => "timeout",
            Status::Limit => "limit",
        }
    }

    fn parse(text: &str) -> Option<Status> {
        [Status::Ok, Status::Failed, Status::Timeout, Status::Limit].into_iter().find(|s| s.as_str() == text)
    }
}

/// One case's results.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// The case number.
    pub case: u64,
    /// One value per factor.
    pub parameters: Vec<Value>,
    /// One value per metric; empty when the case did not end `ok`.
    pub metrics: Vec<f64>,
    /// How it ended.
    pub status: Status,
    /// Why it failed (empty when ok).
    pub message: String,
    /// Seconds of wall time, when known (not for a worker that died in the case).
    pub wall_time: Option<f64>,
}

impl Row {
    /// A row for a case that did not end ok.
    pub fn failed(case: u64, parameters: Vec<Value>, status: Status, message: String, wall_time: Option<f64>) -> Row {
        Row { case, parameters, metrics: Vec::new(), status, message, wall_time }
    }

    /// The row as one CSV record (no line break at the end; the message may hold quoted ones).
    pub fn to_csv(&self, columns: &Columns) -> String {
        let mut s = self.case.to_string();
        for ((_, kind), v) in columns.factors.iter().zip(&self.parameters) {
            s.push(',');
            s.push_str(&kind.format(v));
        }
        for k in 0..columns.metrics.len() {
            s.push(',');
            if let Some(m) = self.metrics.get(k) {
                let _ = write!(s, "{m:?}");
            }
        }
        let _ = write!(s, ",{},{},", self.status.as_str(), quote(&self.message));
        if let Some(w) = self.wall_time {
            let _ = write!(s, "{w:?}");
        }
        s
    }

    /// Reads [`Row::to_csv`].
    pub fn from_csv(text: &str, columns: &Columns) -> std::result::Result<Row, String> {
        let mut parsed = records(text)?;
        if parsed.len() != 1 {
            return Err(format!("expected one CSV record, found {}", parsed.len()));
        }
        Row::from_fields(&parsed.remove(0).1, columns)
    }

    pub(crate) fn from_fields(fields: &[String], columns: &Columns) -> std::result::Result<Row, String> {
        let (nf, nm) = (columns.factors.len(), columns.metrics.len());
        if fields.len() != 4 + nf + nm {
            return Err(format!("a row has {} fields, not {}", fields.len(), 4 + nf + nm));
        }
        let case = fields[0].parse().map_err(|_| format!("case '{}' is not a number", fields[0]))?;
        let mut parameters = Vec::new();
        for ((name, kind), text) in columns.factors.iter().zip(&fields[1..=nf]) {
            parameters.push(kind.read(text).ok_or_else(|| format!("{name} = '{text}' is not a {}", kind.name()))?);
        }
        let metric_fields = &fields[1 + nf..1 + nf + nm];
        let metrics = if metric_fields.iter().all(String::is_empty) && nm > 0 {
            Vec::new()
        } else {
            metric_fields
                .iter()
                .map(|t| t.parse::<f64>().map_err(|_| format!("metric '{t}' is not a number")))
                .collect::<std::result::Result<_, _>>()?
        };
        let status = Status::parse(&fields[1 + nf + nm])
            .ok_or_else(|| format!("status '{}' is unknown", fields[1 + nf + nm]))?;
        let message = fields[2 + nf + nm].clone();
        let wall = &fields[3 + nf + nm];
        let wall_time =
            if wall.is_empty() { None } else { Some(wall.parse().map_err(|_| format!("wall time '{wall}'"))?) };
        Ok(Row { case, parameters, metrics, status, message, wall_time })
    }
}

/// A results table: the rows of some or all cases of one study, ordered by case.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    /// Its columns.
    pub columns: Columns,
    /// The study's hash ([`crate::Study::hash`]).
    pub study_hash: u64,
    /// The number of cases of the whole study.
    pub case_count: u64,
    /// The rows, by case number, at most one per case.
    pub rows: Vec<Row>,
}

fn table_error(m: impl Into<String>) -> Error {
    Error::new(ErrorKind::Usage, m)
}

impl Table {
    /// A table of `rows` (in any order) of a study; errs on a duplicate case.
    pub fn from_rows(columns: Columns, study_hash: u64, case_count: u64, mut rows: Vec<Row>) -> Result<Table> {
        rows.sort_by_key(|r| r.case);
        if let Some(w) = rows.windows(2).find(|w| w[0].case == w[1].case) {
            return Err(table_error(format!("case {} appears twice", w[0].case)));
        }
        if let Some(r) = rows.iter().find(|r| r.case >= case_count) {
            return Err(table_error(format!("case {} is outside the study's {case_count} cases", r.case)));
        }
        Ok(Table { columns, study_hash, case_count, rows })
    }

    /// The case numbers the table holds.
    pub fn cases(&self) -> BTreeSet<u64> {
        self.rows.iter().map(|r| r.case).collect()
    }

    /// The table as CSV: a header and a line per row.
    pub fn to_csv(&self) -> String {
        let mut s = self.columns.header();
        s.push('\n');
        for r in &self.rows {
            s.push_str(&r.to_csv(&self.columns));
            s.push('\n');
        }
        s
    }

    /// The CSV without the wall time, the one column that differs between runs of a study.
    pub fn to_csv_without_wall_time(&self) -> String {
        let mut copy = self.clone();
        copy.rows.iter_mut().for_each(|r| r.wall_time = None);
        copy.to_csv()
    }

    /// Writes [`Table::to_csv`] to `path`.
    pub fn write_csv(&self, path: &Path) -> Result<()> {
        std::fs::write(path, self.to_csv()).map_err(|e| Error::io(path, "cannot write", e))
    }

    /// Reads the rows of a CSV written by [`Table::to_csv`] (or appended line by line);
    /// `path` names it in errors.
    pub fn read_rows(path: &Path, text: &str, columns: &Columns) -> Result<Vec<Row>> {
        let parsed = records(text).map_err(|m| Error::config(path, None, m))?;
        let mut rows = Vec::new();
        for (line, fields) in parsed {
            if line == 1 && fields.first().map(String::as_str) == Some("case") {
                if fields.join(",") != columns.header() {
                    return Err(Error::config(path, Some(1), "the columns are not those of the study"));
                }
                continue;
            }
            if fields.len() == 1 && fields[0].is_empty() {
                continue;
            }
            rows.push(Row::from_fields(&fields, columns).map_err(|m| Error::config(path, Some(line), m))?);
        }
        Ok(rows)
    }

    /// One table of the rows of `tables` (shards of one study): errs if they are of
    /// different studies or a case is in two of them. `complete` also errs if a case is in
    /// none, naming the first missing ones.
    pub fn merge(tables: Vec<Table>, complete: bool) -> Result<Table> {
        let first = tables.first().ok_or_else(|| table_error("nothing to merge"))?;
        let (columns, hash, count) = (first.columns.clone(), first.study_hash, first.case_count);
        if let Some(t) = tables.iter().find(|t| t.study_hash != hash || t.columns != columns || t.case_count != count) {
            return Err(table_error(format!(
                "the tables are of different studies (study hash {:016x} and {:016x})",
                hash, t.study_hash
            )));
        }
        let merged = Table::from_rows(columns, hash, count, tables.into_iter().flat_map(|t| t.rows).collect())?;
        if complete && merged.rows.len() as u64 != count {
            let have = merged.cases();
            let missing: Vec<String> =
                (0..count).filter(|c| !have.contains(c)).take(10).map(|c| c.to_string()).collect();
            return Err(table_error(format!(
                "{} of {count} cases are missing (first: {})",
                count - merged.rows.len() as u64,
                missing.join(", ")
            )));
        }
        Ok(merged)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn columns() -> Columns {
        Columns {
            factors: vec![("a.m".into(), Kind::Float), ("a.seed".into(), Kind::Int)],
            metrics: vec!["z".into(), "t".into()],
        }
    }

    #[test]
    fn rows_round_trip_through_csv_bit_for_bit() {
        let rows = [
            Row {
                case: 3,
                parameters: vec![Value::Float(0.1 + 0.2), Value::Int(-7)],
                metrics: vec![1e-300, f64::NAN],
                status: Status::Ok,
                message: String::new(),
                wall_time: Some(0.25),
            },
            Row::failed(
                4,
                vec![Value::Float(1.5), Value::Int(2)],
                Status::Failed,
                "instance 'a' in fmi2DoStep, \"crashed\"\nFMU log:\n  x".into(),
                None,
            ),
        ];
        for r in &rows {
            let back = Row::from_csv(&r.to_csv(&columns()), &columns()).unwrap();
            assert_eq!(back.to_csv(&columns()), r.to_csv(&columns()));
            assert_eq!(back.parameters[0].as_f64().unwrap().to_bits(), r.parameters[0].as_f64().unwrap().to_bits());
        }
        assert_eq!(rows[0].to_csv(&columns()), "3,0.30000000000000004,-7,1e-300,NaN,ok,,0.25");
    }

    #[test]
    fn merging_refuses_duplicates_other_studies_and_gaps() {
        let row = |case| Row::failed(case, vec![Value::Float(1.0), Value::Int(1)], Status::Failed, "x".into(), None);
        let shard = |cases: &[u64], hash| {
            Table::from_rows(columns(), hash, 4, cases.iter().map(|c| row(*c)).collect()).unwrap()
        };
        let merged = Table::merge(vec![shard(&[0, 2], 1), shard(&[3, 1], 1)], true).unwrap();
        assert_eq!(merged.cases().into_iter().collect::<Vec<_>>(), vec![0, 1, 2, 3]);
        assert!(Table::merge(vec![shard(&[0, 2], 1), shard(&[2], 1)], false)
            .unwrap_err()
            .to_string()
            .contains("case 2 appears twice"));
        assert!(Table::merge(vec![shard(&[0], 1), shard(&[1], 2)], false)
            .unwrap_err()
            .to_string()
            .contains("different studies"));
        assert!(Table::merge(vec![shard(&[0], 1), shard(&[3], 1)], true)
            .unwrap_err()
            .to_string()
            .contains("2 of 4 cases are missing (first: 1, 2)"));
    }
}
