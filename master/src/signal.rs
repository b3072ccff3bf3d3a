//! Input signals from CSV files: a unit without inputs whose outputs are the file's columns,
//! interpolated linearly or held, at the unit's current time. Before the first row and after the
//! last one the end values are held.
//!
//! The file has a header line of distinct column names; the time column is the first one unless
//! named otherwise. Lines starting with `#` and empty lines are skipped, and so is a UTF-8 byte
//! order mark at the start. Cells are read by the `csv` crate and trimmed; a cell may be quoted
//! as in RFC 4180 (`"speed, m/s"`, `""` for a quote inside), but not span lines. Times must not
//! decrease; two rows with the same time make a jump (the later row holds from that time on).

use std::path::Path;

use quadfmi_fmi_import::description::{
    Causality, CoSimulation, DefaultExperiment, FmiVersion, ModelDescription, VarType, Variability, Variable,
};
use quadfmi_fmi_import::error::{Error, ErrorKind, Result};
use quadfmi_fmi_import::slave::{Slave, StateId, StepOutcome};

/// How values between two rows are obtained.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interpolation {
    /// Straight line between neighbouring rows.
    Linear,
    /// The value of the last row at or before the time (zero-order hold).
    Hold,
}

impl Interpolation {
    /// Parses `linear` or `hold`.
    pub fn parse(s: &str) -> Option<Interpolation> {
        match s {
            "linear" => Some(Interpolation::Linear),
            "hold" => Some(Interpolation::Hold),
            _ => None,
        }
    }
}

/// A CSV file as a unit with one output per column.
#[derive(Debug, Clone)]
pub struct CsvSignal {
    name: String,
    description: ModelDescription,
    times: Vec<f64>,
    columns: Vec<Vec<f64>>,
    interpolation: Interpolation,
    time: f64,
    saved: Vec<f64>,
}

fn signal_error(path: &Path, line: usize, message: impl std::fmt::Display) -> Error {
    Error::new(ErrorKind::Signal, format!("{}:{line}: {message}", path.display()))
}

/// How the cells of a signal file are read: records of the `csv` crate, lines starting with `#`
/// skipped, rows of any length (the caller counts them). Cells are trimmed as they are read
/// ([`cell`]): the reader's own trimming copies every record.
fn csv_reader(text: &str) -> csv::Reader<&[u8]> {
    csv::ReaderBuilder::new().has_headers(false).flexible(true).comment(Some(b'#')).from_reader(text.as_bytes())
}

/// Cell `bytes` of a record of `text` (valid UTF-8, split at ASCII bytes), trimmed.
fn cell(bytes: &[u8]) -> &str {
    std::str::from_utf8(bytes).unwrap_or_default().trim()
}

/// Reads the next row of `text` that is not blank or a comment into `record`, and returns the
/// number of its line; `None` at the end. A quoted cell that runs past its line is an error
/// ("unterminated quote") at the line it starts on.
fn next_row(
    path: &Path,
    text: &str,
    reader: &mut csv::Reader<&[u8]>,
    record: &mut csv::ByteRecord,
) -> Result<Option<usize>> {
    loop {
        let read = reader.read_byte_record(record).map_err(|e| {
            let line = e.position().map_or(1, |p| p.line() as usize);
            signal_error(path, line, e)
        })?;
        if !read {
            return Ok(None);
        }
        let (mut line, start) = record.position().map_or((1, 0), |p| (p.line() as usize, p.byte() as usize));
        // The record's position is where the reader began: before the empty and comment lines
        // it skipped (and, after a CRLF line, at its LF). Its own line is the first other one.
        let mut raw = "";
        for piece in text[start..].split('\n') {
            let piece = piece.strip_suffix('\r').unwrap_or(piece);
            if piece.is_empty() || piece.starts_with('#') {
                line += 1;
                continue;
            }
            raw = piece.trim_start();
            break;
        }
        // A line of blanks, or a comment after blanks, is no row.
        if raw.is_empty() || raw.starts_with('#') {
            continue;
        }
        if record.iter().any(|cell| cell.contains(&b'\n')) {
            return Err(signal_error(path, line, "unterminated quote"));
        }
        return Ok(Some(line));
    }
}

impl CsvSignal {
    /// Reads `path`; `time_column` names the time column (default: the first).
    pub fn load(name: &str, path: &Path, time_column: Option<&str>, interpolation: Interpolation) -> Result<CsvSignal> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, "cannot read signal file", e))?;
        CsvSignal::parse(name, path, &text, time_column, interpolation)
    }

    /// Parses CSV text; `path` is only used in messages.
    pub fn parse(
        name: &str,
        path: &Path,
        text: &str,
        time_column: Option<&str>,
        interpolation: Interpolation,
    ) -> Result<CsvSignal> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let mut reader = csv_reader(text);
        let mut record = csv::ByteRecord::new();
        let header_line =
            next_row(path, text, &mut reader, &mut record)?.ok_or_else(|| signal_error(path, 1, "no header line"))?;
        let header: Vec<String> = record.iter().map(|c| cell(c).to_string()).collect();
        for (i, h) in header.iter().enumerate() {
            if let Some(first) = header[..i].iter().position(|g| g == h) {
                return Err(signal_error(
                    path,
                    header_line,
                    format!("column '{h}' appears twice (columns {} and {})", first + 1, i + 1),
                ));
            }
        }
        let time_index = match time_column {
            None => 0,
            Some(t) => header
                .iter()
                .position(|h| h == t)
                .ok_or_else(|| signal_error(path, header_line, format!("no column '{t}'")))?,
        };
        let names: Vec<String> =
            header.iter().enumerate().filter(|(i, _)| *i != time_index).map(|(_, h)| h.clone()).collect();
        if names.is_empty() {
            return Err(signal_error(path, header_line, "no signal column besides time"));
        }
        let mut times = Vec::new();
        let mut columns = vec![Vec::new(); names.len()];
        while let Some(n) = next_row(path, text, &mut reader, &mut record)? {
            let cells = &record;
            if cells.len() != header.len() {
                return Err(signal_error(
                    path,
                    n,
                    format!("{} values, but the header has {} columns", cells.len(), header.len()),
                ));
            }
            let mut c = 0;
            for (i, cell) in cells.iter().map(cell).enumerate() {
                let x: f64 = cell.parse().map_err(|_| signal_error(path, n, format!("'{cell}' is not a number")))?;
                if !x.is_finite() {
                    return Err(signal_error(path, n, format!("'{cell}' is not finite")));
                }
                if i == time_index {
                    if times.last().is_some_and(|&last| x < last) {
                        return Err(signal_error(path, n, format!("time {x} goes backwards")));
                    }
                    times.push(x);
                } else {
                    columns[c].push(x);
                    c += 1;
                }
            }
        }
        if times.is_empty() {
            return Err(signal_error(path, header_line, "no data rows"));
        }
        let variability = match interpolation {
            Interpolation::Linear => Variability::Continuous,
            Interpolation::Hold => Variability::Discrete,
        };
        let variables: Vec<Variable> = names
            .iter()
            .enumerate()
            .map(|(i, n)| {
                Variable::new(n, i as u32, VarType::Float64, Causality::Output, variability)
                    .with_start([columns[i][0].to_string()])
                    .with_description(format!("column '{n}' of {}", path.display()))
            })
            .collect();
        let outputs = (0..variables.len()).map(|i| (i, Some(Vec::new()))).collect();
        let description = ModelDescription {
            fmi_version: FmiVersion::Fmi3,
            model_name: format!("CSV signal {}", path.display()),
            token: String::new(),
            description: None,
            generation_tool: None,
            co_simulation: Some(CoSimulation {
                can_handle_variable_step_size: true,
                can_get_and_set_state: true,
                can_serialize_state: true,
                ..CoSimulation::default()
            }),
            default_experiment: DefaultExperiment::default(),
            log_categories: Vec::new(),
            variables,
            outputs,
            index: Default::default(),
        };
        Ok(CsvSignal {
            name: name.to_string(),
            description,
            times,
            columns,
            interpolation,
            time: 0.0,
            saved: Vec::new(),
        })
    }

    /// Value of column `c` at time `t`.
    pub fn value(&self, c: usize, t: f64) -> f64 {
        let col = &self.columns[c];
        // Index of the first row strictly after t.
        let after = self.times.partition_point(|&x| x <= t);
        if after == 0 {
            return col[0];
        }
        if after == self.times.len() {
            return col[after - 1];
        }
        let (i, j) = (after - 1, after);
        match self.interpolation {
            Interpolation::Hold => col[i],
            Interpolation::Linear => {
                let (t0, t1) = (self.times[i], self.times[j]);
                let w = (t - t0) / (t1 - t0);
                col[i] + w * (col[j] - col[i])
            }
        }
    }
}

impl Slave for CsvSignal {
    fn name(&self) -> &str {
        &self.name
    }

    fn description(&self) -> &ModelDescription {
        &self.description
    }

    fn enter_initialization(&mut self, start: f64, _stop: Option<f64>, _tolerance: Option<f64>) -> Result<()> {
        self.time = start;
        Ok(())
    }

    fn exit_initialization(&mut self) -> Result<()> {
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome> {
        self.time = t + h;
        Ok(StepOutcome::Complete)
    }

    fn terminate(&mut self) -> Result<()> {
        Ok(())
    }

    fn get_f64(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<()> {
        for (vr, v) in vrs.iter().zip(values.iter_mut()) {
            let c = *vr as usize;
            if c >= self.columns.len() {
                return Err(Error::new(
                    ErrorKind::Usage,
                    format!("signal '{}' has no value reference {vr}", self.name),
                ));
            }
            *v = self.value(c, self.time);
        }
        Ok(())
    }

    fn set_f64(&mut self, _vrs: &[u32], _values: &[f64]) -> Result<()> {
        Err(Error::new(ErrorKind::Usage, format!("signal '{}' has only outputs: its values cannot be set", self.name)))
    }

    fn save_state(&mut self) -> Result<StateId> {
        self.saved.push(self.time);
        Ok(StateId(self.saved.len() - 1))
    }

    fn restore_state(&mut self, state: StateId) -> Result<()> {
        self.time = *self
            .saved
            .get(state.0)
            .ok_or_else(|| Error::new(ErrorKind::Usage, format!("no saved state #{}", state.0)))?;
        Ok(())
    }

    fn release_state(&mut self, _state: StateId) -> Result<()> {
        Ok(())
    }

    // A signal's state is its time: eight bytes.
    fn serialize_state(&mut self, state: StateId) -> Result<Vec<u8>> {
        let time = self
            .saved
            .get(state.0)
            .ok_or_else(|| Error::new(ErrorKind::Usage, format!("no saved state #{}", state.0)))?;
        Ok(time.to_le_bytes().to_vec())
    }

    fn deserialize_state(&mut self, bytes: &[u8]) -> Result<StateId> {
        let time = <[u8; 8]>::try_from(bytes).map(f64::from_le_bytes).map_err(|_| {
            let message = format!("signal '{}': a saved state is 8 bytes, not {}", self.name, bytes.len());
            Error::new(ErrorKind::Usage, message)
        })?;
        self.saved.push(time);
        Ok(StateId(self.saved.len() - 1))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const CSV: &str = "# wind\ntime,speed,dir\n0,0,1\n1,2,1\n1,4,2\n3,8,2\n";

    #[test]
    fn a_saved_state_goes_to_bytes_and_back() {
        let mut a = CsvSignal::parse("w", Path::new("w.csv"), CSV, None, Interpolation::Linear).expect("parse");
        a.do_step(0.0, 0.5).expect("step");
        let id = a.save_state().expect("save");
        let bytes = a.serialize_state(id).expect("serialize");
        let mut b = CsvSignal::parse("w", Path::new("w.csv"), CSV, None, Interpolation::Linear).expect("parse");
        let id = b.deserialize_state(&bytes).expect("deserialize");
        b.restore_state(id).expect("restore");
        let (mut x, mut y) = ([0.0], [0.0]);
        a.get_f64(&[0], &mut x).expect("get");
        b.get_f64(&[0], &mut y).expect("get");
        assert_eq!((x, y), ([1.0], [1.0]));
        assert!(b.deserialize_state(&bytes[..7]).is_err());
    }

    #[test]
    fn linear_and_hold_between_rows_with_jumps_and_ends_held() {
        let lin = CsvSignal::parse("w", Path::new("w.csv"), CSV, None, Interpolation::Linear).expect("parse");
        assert_eq!(lin.value(0, -1.0), 0.0);
        assert_eq!(lin.value(0, 0.5), 1.0);
        // At the jump the later row holds.
        assert_eq!(lin.value(0, 1.0), 4.0);
        assert_eq!(lin.value(0, 2.0), 6.0);
        assert_eq!(lin.value(0, 10.0), 8.0);
        let hold = CsvSignal::parse("w", Path::new("w.csv"), CSV, Some("time"), Interpolation::Hold).expect("parse");
        assert_eq!(hold.value(0, 0.99), 0.0);
        assert_eq!(hold.value(1, 2.5), 2.0);
    }

    #[test]
    fn malformed_files_name_the_line() {
        let e =
            CsvSignal::parse("w", Path::new("w.csv"), "t,a\n0,1\n1,x\n", None, Interpolation::Linear).expect_err("bad");
        assert!(e.message().contains("w.csv:3"), "{e}");
        let e =
            CsvSignal::parse("w", Path::new("w.csv"), "t,a\n1,1\n0,1\n", None, Interpolation::Linear).expect_err("bad");
        assert!(e.message().contains("backwards"), "{e}");
    }
}
