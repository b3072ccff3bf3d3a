//! Recorded series in memory, column by column, and their reading from a results CSV: a header
//! line of distinct names, the first one the time, then one line of numbers per recorded
//! instant. `NaN` and `inf` cells are read as recorded (a diverged run writes them): the page
//! says where they are rather than refusing the file.

use std::fmt;
use std::path::{Path, PathBuf};

/// Recorded series: `names[0]` is the time, `columns[i]` holds the values of `names[i]`, one per
/// row; `lines[r]` is the file line row `r` came from (1-based; 0 when not read from a file).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Table {
    /// Column names, the time first.
    pub names: Vec<String>,
    /// One vector per column, all of the same length.
    pub columns: Vec<Vec<f64>>,
    /// The file line of each row.
    pub lines: Vec<usize>,
}

impl Table {
    /// A table of `names` and `rows` (each as long as `names`), as a run in memory has it.
    pub fn from_rows(names: Vec<String>, rows: &[Vec<f64>]) -> Table {
        let mut columns = vec![Vec::with_capacity(rows.len()); names.len()];
        for row in rows {
            for (column, &value) in columns.iter_mut().zip(row) {
                column.push(value);
            }
        }
        Table { names, columns, lines: vec![0; rows.len()] }
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.columns.first().map_or(0, Vec::len)
    }

    /// The index of column `name`.
    pub fn index(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    /// The recorded times.
    pub fn times(&self) -> &[f64] {
        self.columns.first().map_or(&[], Vec::as_slice)
    }
}

/// A results file that cannot be read, with the file and, where there is one, the line.
#[derive(Debug)]
pub struct TableError {
    /// The file.
    pub path: PathBuf,
    /// The line (1-based), 0 for the file as a whole.
    pub line: usize,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for TableError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            0 => write!(f, "{}: {}", self.path.display(), self.message),
            line => write!(f, "{}:{line}: {}", self.path.display(), self.message),
        }
    }
}

impl std::error::Error for TableError {}

/// Reads the results CSV at `path`.
pub fn read_csv(path: &Path) -> Result<Table, TableError> {
    let error = |line: usize, message: String| TableError { path: path.to_path_buf(), line, message };
    let bytes = std::fs::read(path).map_err(|e| error(0, format!("cannot read: {e}")))?;
    let text = String::from_utf8(bytes).map_err(|e| {
        let line = 1 + e.as_bytes()[..e.utf8_error().valid_up_to()].iter().filter(|&&b| b == b'\n').count();
        error(line, "not UTF-8 text".into())
    })?;
    parse_csv(path, &text)
}

/// Parses results CSV `text`; `path` is only used in messages.
pub fn parse_csv(path: &Path, text: &str) -> Result<Table, TableError> {
    let error = |line: usize, message: String| TableError { path: path.to_path_buf(), line, message };
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut reader = csv::ReaderBuilder::new().has_headers(false).flexible(true).from_reader(text.as_bytes());
    let mut record = csv::StringRecord::new();
    let line_of = |record: &csv::StringRecord| record.position().map_or(0, |p| p.line() as usize);
    let read = |reader: &mut csv::Reader<&[u8]>, record: &mut csv::StringRecord| {
        reader.read_record(record).map_err(|e| error(e.position().map_or(0, |p| p.line() as usize), e.to_string()))
    };
    if !read(&mut reader, &mut record)? {
        return Err(error(0, "empty: no header line".into()));
    }
    let header_line = line_of(&record);
    let names: Vec<String> = record.iter().map(|c| c.trim().to_string()).collect();
    for (i, name) in names.iter().enumerate() {
        if name.is_empty() {
            return Err(error(header_line, format!("column {} has no name", i + 1)));
        }
        if let Some(first) = names[..i].iter().position(|n| n == name) {
            return Err(error(
                header_line,
                format!("column '{name}' appears twice (columns {} and {})", first + 1, i + 1),
            ));
        }
    }
    let mut table = Table { columns: vec![Vec::new(); names.len()], names, lines: Vec::new() };
    while read(&mut reader, &mut record)? {
        let line = line_of(&record);
        if record.len() == 1 && record[0].trim().is_empty() {
            continue;
        }
        if record.len() != table.names.len() {
            return Err(error(line, format!("{} cells, the header has {}", record.len(), table.names.len())));
        }
        for (i, cell) in record.iter().enumerate() {
            let value: f64 = cell.trim().parse().map_err(|_| {
                error(line, format!("'{}' in column '{}' is not a number", cell.trim(), table.names[i]))
            })?;
            table.columns[i].push(value);
        }
        let times = &table.columns[0];
        let [.., before, now] = times.as_slice() else {
            table.lines.push(line);
            continue;
        };
        if now.is_nan() || now < before {
            return Err(error(line, format!("time {now} is not after the previous row's {before}")));
        }
        table.lines.push(line);
    }
    Ok(table)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Table, TableError> {
        parse_csv(Path::new("run.csv"), text)
    }

    #[test]
    fn columns_hold_the_cells_as_written_non_finite_included() {
        let table = parse("time,\"a.x[1]\",b.y\n0,1.5,NaN\n0.001,-2e-300,inf\n").unwrap();
        assert_eq!(table.names, ["time", "a.x[1]", "b.y"]);
        assert_eq!(table.columns[0], [0.0, 0.001]);
        assert_eq!(table.columns[1], [1.5, -2e-300]);
        assert!(table.columns[2][0].is_nan() && table.columns[2][1] == f64::INFINITY);
        assert_eq!(table.lines, [2, 3]);
    }

    #[test]
    fn a_file_it_cannot_read_names_the_file_and_line() {
        let message = |text: &str| parse(text).unwrap_err().to_string();
        assert_eq!(message("time,a\n0,1\n0.1,x\n"), "run.csv:3: 'x' in column 'a' is not a number");
        assert_eq!(message("time,a\n0,1\n0.1\n"), "run.csv:3: 1 cells, the header has 2");
        assert_eq!(message("time,a,a\n"), "run.csv:1: column 'a' appears twice (columns 2 and 3)");
        assert_eq!(message("time,a\n1,1\n0.5,1\n"), "run.csv:3: time 0.5 is not after the previous row's 1");
        assert_eq!(message(""), "run.csv: empty: no header line");
        let missing = read_csv(Path::new("no/such/results.csv")).unwrap_err();
        assert!(missing.to_string().starts_with("no/such/results.csv: cannot read"), "{missing}");
    }
}
