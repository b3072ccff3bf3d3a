//! CSV results streamed to disk: a header `time,<columns>` and one line per record instant,
//! written through a `BufWriter` and flushed at the end, also when the run failed.

mod float_text;

use std::borrow::Cow;
use std::io::Write;
use std::path::{Path, PathBuf};

use crate::error::{Error, Result};
use crate::observer::Observer;

/// Writes rows to a CSV file as they come.
pub struct CsvRecorder {
    path: PathBuf,
    out: std::io::BufWriter<std::fs::File>,
    line: String,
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
        })
    }

    /// The file being written.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

/// `name` as a CSV field, borrowed unless it needs quoting (saves a copy per column).
fn quote(name: &str) -> Cow<'_, str> {
    if name.contains(',') || name.contains('"') {
        Cow::Owned(format!("\"{}\"", name.replace('"', "\"\"")))
    } else {
        Cow::Borrowed(name)
    }
}

impl Observer for CsvRecorder {
    fn start(&mut self, columns: &[String]) -> Result<()> {
        let mut header = String::from("time");
        for c in columns {
            header.push(',');
            header.push_str(&quote(c));
        }
        header.push('\n');
        self.out.write_all(header.as_bytes()).map_err(|e| Error::io(&self.path, "cannot write", e))
    }

    fn record(&mut self, time: f64, values: &[f64]) -> Result<()> {
        self.line.clear();
        // The shortest text that reads back to the same double, as `{}` prints it.
        float_text::push(&mut self.line, time);
        for &v in values {
            self.line.push(',');
            float_text::push(&mut self.line, v);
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
    use crate::import::temp_dir::TempDir;

    #[test]
    fn header_and_rows_round_trip_exactly() {
        let dir = TempDir::new("recorder-test").expect("dir");
        let path = dir.path().join("out.csv");
        let mut rec = CsvRecorder::create(&path).expect("create");
        rec.start(&["a.x".into(), "b,y".into()]).expect("start");
        rec.record(0.1, &[1.0 / 3.0, -2.5]).expect("row");
        rec.finish().expect("finish");
        let text = std::fs::read_to_string(&path).expect("read");
        let mut lines = text.lines();
        assert_eq!(lines.next(), Some("time,a.x,\"b,y\""));
        let row: Vec<f64> = lines.next().expect("row").split(',').map(|s| s.parse().expect("num")).collect();
        assert_eq!(row, vec![0.1, 1.0 / 3.0, -2.5]);
    }
}
