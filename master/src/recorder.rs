//! CSV results streamed to disk: a header `time,<columns>` and one line per record instant,
//! written through a `BufWriter` and flushed at the end, also when the run failed.

mod float_text;

use std::borrow::Cow;
use std::io::Write;
use std::path::{Path, PathBuf};

use crate::column_names::ColumnNames;
use crate::observer::Observer;
use quadfmi_fmi_import::error::{Error, Result};

/// Writes rows to a CSV file as they come.
pub struct CsvRecorder {
    path: PathBuf,
    out: std::io::BufWriter<std::fs::File>,
    line: String,
    // The second half of a long row, written on another thread.
    second_half: String,
}

impl CsvRecorder {
    /// Creates (or truncates) `path`, creating its folder if needed.
    pub fn create(path: &Path) -> Result<CsvRecorder> {
        if let Some(parent) = path.parent().filter(|p| !p.as_os_str().is_empty()) {
            std::fs::create_dir_all(parent).map_err(|e| Error::io(parent, "cannot create folder", e))?;
        }
        let file = std::fs::File::create(path).map_err(|e| Error::io(path, "cannot create", e))?;
        Ok(CsvRecorder {
            path: path.to_path_buf(),
            out: std::io::BufWriter::with_capacity(1 << 16, file),
            line: String::new(),
            second_half: String::new(),
        })
    }

    /// The file being written.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Appends the fields of a long row, the second half written on another thread (saves
    /// 0.1 s of 0.2 s of writing 4 rows of 10^6 values).
    fn push_fields_in_halves(&mut self, values: &[f64]) {
        let (first, second) = values.split_at(values.len() / 2);
        std::thread::scope(|scope| {
            let mut text = std::mem::take(&mut self.second_half);
            let write_second = move || {
                text.clear();
                push_fields(&mut text, second);
                text
            };
            let writer = std::thread::Builder::new().name("csv".into()).spawn_scoped(scope, write_second);
            push_fields(&mut self.line, first);
            match writer {
                Ok(writer) => {
                    self.second_half = writer.join().unwrap_or_else(|panic| std::panic::resume_unwind(panic));
                    self.line.push_str(&self.second_half);
                }
                // Without a thread to spare, written here.
                Err(_) => push_fields(&mut self.line, second),
            }
        });
    }
}

/// Rows of this many values and more are written in two halves on two threads (a thread's
/// start costs about what writing 1000 values does).
const SPLIT_ROWS_OF: usize = 1 << 16;

/// Appends `,v` for each of `values`: the shortest text that reads back to the same double, as
/// `{}` prints it.
fn push_fields(line: &mut String, values: &[f64]) {
    for &v in values {
        line.push(',');
        float_text::push(line, v);
    }
}

/// `field` as a field of the results' CSV (RFC 4180): quoted, with its quotes doubled, when it
/// holds a comma, a quote or a line break or begins or ends with a space (which readers trim).
pub fn quote(field: &str) -> Cow<'_, str> {
    let special = field.bytes().any(|b| matches!(b, b',' | b'"' | b'\n' | b'\r'));
    let space = |c: Option<char>| c.is_some_and(char::is_whitespace);
    if special || space(field.chars().next()) || space(field.chars().next_back()) {
        Cow::Owned(format!("\"{}\"", field.replace('"', "\"\"")))
    } else {
        Cow::Borrowed(field)
    }
}

impl Observer for CsvRecorder {
    fn start(&mut self, columns: &ColumnNames) -> Result<()> {
        let (text, _) = columns.as_parts();
        let mut header = String::with_capacity(text.len() + columns.len() + 6);
        header.push_str("time");
        for name in columns {
            header.push(',');
            header.push_str(&quote(name));
        }
        header.push('\n');
        self.out.write_all(header.as_bytes()).map_err(|e| Error::io(&self.path, "cannot write", e))
    }

    fn record(&mut self, time: f64, values: &[f64]) -> Result<()> {
        self.line.clear();
        float_text::push(&mut self.line, time);
        if values.len() < SPLIT_ROWS_OF {
            push_fields(&mut self.line, values);
        } else {
            self.push_fields_in_halves(values);
        }
        self.line.push('\n');
        self.out.write_all(self.line.as_bytes()).map_err(|e| Error::io(&self.path, "cannot write", e))
    }

    fn finish(&mut self) -> Result<()> {
        self.out.flush().map_err(|e| Error::io(&self.path, "cannot write", e))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use quadfmi_fmi_import::temp_dir::TempDir;

    #[test]
    fn header_and_rows_round_trip_exactly() {
        let dir = TempDir::new("recorder-test").expect("dir");
        let path = dir.path().join("out.csv");
        let mut rec = CsvRecorder::create(&path).expect("create");
        rec.start(&["a.x", "b,y"].into_iter().collect()).expect("start");
        rec.record(0.1, &[1.0 / 3.0, -2.5]).expect("row");
        rec.finish().expect("finish");
        let text = std::fs::read_to_string(&path).expect("read");
        let mut lines = text.lines();
        assert_eq!(lines.next(), Some("time,a.x,\"b,y\""));
        let row: Vec<f64> = lines.next().expect("row").split(',').map(|s| s.parse().expect("num")).collect();
        assert_eq!(row, vec![0.1, 1.0 / 3.0, -2.5]);
    }

    #[test]
    fn names_with_quotes_line_breaks_or_edge_spaces_are_quoted() {
        let dir = TempDir::new("recorder-test").expect("dir");
        let path = dir.path().join("out.csv");
        let mut rec = CsvRecorder::create(&path).expect("create");
        rec.start(&["say \"hi\"", "two\nlines", "cr\r", " padded", "plain"].into_iter().collect()).expect("start");
        rec.finish().expect("finish");
        let text = std::fs::read_to_string(&path).expect("read");
        assert_eq!(text, "time,\"say \"\"hi\"\"\",\"two\nlines\",\"cr\r\",\" padded\",plain\n");
    }

    #[test]
    fn a_long_row_written_in_two_halves_reads_as_one() {
        let dir = TempDir::new("recorder-test").expect("dir");
        let path = dir.path().join("out.csv");
        let mut rec = CsvRecorder::create(&path).expect("create");
        let rows: Vec<Vec<f64>> = [SPLIT_ROWS_OF + 3, SPLIT_ROWS_OF, SPLIT_ROWS_OF - 1, 1]
            .into_iter()
            .map(|n| (0..n).map(|i| i as f64 * 0.1 - 7.0).collect())
            .collect();
        let columns: ColumnNames = (0..rows[0].len()).map(|i| format!("y{i}")).collect();
        rec.start(&columns).expect("start");
        for (k, row) in rows.iter().enumerate() {
            rec.record(k as f64, row).expect("row");
        }
        rec.finish().expect("finish");
        let text = std::fs::read_to_string(&path).expect("read");
        for (k, (line, row)) in text.lines().skip(1).zip(&rows).enumerate() {
            let expected: String =
                std::iter::once(format!("{k}")).chain(row.iter().map(|v| format!("{v}"))).collect::<Vec<_>>().join(",");
            assert!(line == expected, "row {k} of {} values", row.len());
        }
        assert_eq!(text.lines().count(), 1 + rows.len());
    }
}
