//! A study's output folder: `results.csv` and `results.parquet` (the table), `summary.md`,
//! `figures/` (an SVG per metric and factor), `series/` (the kept cases' time series),
//! `study-info.toml` (the study's hash and columns, so that shards can be checked and merged
//! without the study), and while a run goes `results.partial.csv`, a journal of the rows
//! finished so far, appended and flushed one by one, which `--resume` reads after an
//! interruption of any kind.

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use quadfmi_orchestrator::{Error, ErrorKind, Result};
use serde::Deserialize;

use crate::run::{CaseOptions, Workers};
use crate::selection::Cases;
use crate::study::Study;
use crate::table::{Columns, Kind, Row, Table};

/// The table, CSV.
pub const RESULTS_CSV: &str = "results.csv";
/// The table, Parquet.
pub const RESULTS_PARQUET: &str = "results.parquet";
/// Rows finished by a run that has not ended.
pub const JOURNAL: &str = "results.partial.csv";
/// The study's hash, case count and columns.
pub const INFO: &str = "study-info.toml";
/// The Markdown summary.
pub const SUMMARY: &str = "summary.md";

/// What a run into a folder did.
pub struct Finished {
    /// The rows of the folder now, old and new.
    pub table: Table,
    /// Rows found from an earlier run and not run again.
    pub resumed: usize,
    /// The signal that stopped the run, if one did.
    pub interrupted: Option<i32>,
}

#[derive(Deserialize)]
struct Info {
    hash: String,
    cases: u64,
    columns: Vec<String>,
    kinds: Vec<String>,
}

fn info_text(study: &Study) -> String {
    let columns = study.columns();
    let list = |v: Vec<String>| v.iter().map(|s| format!("{s:?}")).collect::<Vec<_>>().join(", ");
    format!(
        "# Written by a study run: what its rows belong to.\nstudy = {:?}\nhash = \"{:016x}\"\ncases = {}\ncolumns = [{}]\nkinds = [{}]\nmetrics = [{}]\n",
        study.path().display().to_string(),
        study.hash(),
        study.case_count(),
        list(columns.factors.iter().map(|(n, _)| n.clone()).collect()),
        list(columns.factors.iter().map(|(_, k)| k.name().to_string()).collect()),
        list(columns.metrics.clone()),
    )
}

/// The hash, case count and columns recorded in folder `dir`.
fn read_info(dir: &Path) -> Result<(u64, u64, Columns)> {
    let path = dir.join(INFO);
    let text = std::fs::read_to_string(&path).map_err(|e| Error::io(&path, "cannot read", e))?;
    #[derive(Deserialize)]
    struct WithMetrics {
        #[serde(flatten)]
        info: Info,
        metrics: Vec<String>,
    }
    let raw: WithMetrics = toml::from_str(&text).map_err(|e| Error::config(&path, None, e.message().to_string()))?;
    let bad = |m: &str| Error::config(&path, None, m.to_string());
    let hash = u64::from_str_radix(&raw.info.hash, 16).map_err(|_| bad("hash is not hexadecimal"))?;
    if raw.info.columns.len() != raw.info.kinds.len() {
        return Err(bad("columns and kinds differ in length"));
    }
    let factors = raw
        .info
        .columns
        .into_iter()
        .zip(&raw.info.kinds)
        .map(|(n, k)| Kind::parse(k).map(|k| (n, k)).ok_or_else(|| bad(&format!("unknown kind '{k}'"))))
        .collect::<Result<Vec<_>>>()?;
    Ok((hash, raw.info.cases, Columns { factors, metrics: raw.metrics }))
}

/// The rows in folder `dir` (its table and its journal).
fn read_rows(dir: &Path, columns: &Columns) -> Result<Vec<Row>> {
    let mut rows = Vec::new();
    for name in [RESULTS_CSV, JOURNAL] {
        let path = dir.join(name);
        if let Ok(text) = std::fs::read_to_string(&path) {
            rows.extend(Table::read_rows(&path, &text, columns)?);
        }
    }
    Ok(rows)
}

/// Writes the table, its Parquet twin, the summary and the figures into `dir`.
pub fn write_outputs(table: &Table, dir: &Path, title: &str) -> Result<()> {
    table.write_csv(&dir.join(RESULTS_CSV))?;
    table.write_parquet(&dir.join(RESULTS_PARQUET))?;
    std::fs::write(dir.join(SUMMARY), crate::summary::markdown(table, title))
        .map_err(|e| Error::io(&dir.join(SUMMARY), "cannot write", e))?;
    crate::figure::write_all(table, &dir.join("figures"))?;
    Ok(())
}

/// Runs `cases` of `study` on `workers` into folder `out` (see the module). With `resume`,
/// the cases that already have a row there (of the same study) are not run again. `progress`
/// gets (finished, to run) after each case.
pub fn run_into(
    study: &Study,
    cases: Cases,
    workers: &Workers,
    options: &CaseOptions,
    out: &Path,
    resume: bool,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Finished> {
    std::fs::create_dir_all(out).map_err(|e| Error::io(out, "cannot create", e))?;
    let columns = study.columns();
    let mut old = Vec::new();
    if resume && out.join(INFO).is_file() {
        let (hash, _, _) = read_info(out)?;
        if hash != study.hash() {
            return Err(Error::new(
                ErrorKind::Usage,
                format!(
                    "{} holds results of another study (or the study or a system file changed): cannot resume",
                    out.display()
                ),
            ));
        }
        old = read_rows(out, &columns)?;
    }
    let done: std::collections::BTreeSet<u64> = old.iter().map(|r| r.case).collect();
    // Rows of the journal that the table has too (a run that ended between the two writes).
    old.dedup_by_key(|r| r.case);
    let mut seen = std::collections::BTreeSet::new();
    old.retain(|r| seen.insert(r.case));
    let total = (cases.len() as usize).saturating_sub(done.iter().filter(|c| cases.contains(**c)).count());
    let to_run = cases.filter(|c| !done.contains(c));
    std::fs::write(out.join(INFO), info_text(study)).map_err(|e| Error::io(&out.join(INFO), "cannot write", e))?;
    let journal_path = out.join(JOURNAL);
    let mut journal = std::fs::OpenOptions::new()
        .create(true)
        .append(resume)
        .write(true)
        .truncate(!resume)
        .open(&journal_path)
        .map_err(|e| Error::io(&journal_path, "cannot open", e))?;
    if !resume {
        let _ = std::fs::remove_file(out.join(RESULTS_CSV));
    }
    if journal.metadata().map(|m| m.len() == 0).unwrap_or(true) {
        writeln!(journal, "{}", columns.header()).map_err(|e| Error::io(&journal_path, "cannot write", e))?;
    }
    let new: Mutex<(Vec<Row>, std::fs::File)> = Mutex::new((Vec::new(), journal));
    let interrupted = study.run_cases(to_run, workers, options, &|row| {
        let finished = match new.lock() {
            Ok(mut guard) => {
                let (rows, file) = &mut *guard;
                // A journal that cannot be written costs only the ability to resume.
                let _ = writeln!(file, "{}", row.to_csv(&columns)).and_then(|()| file.flush());
                rows.push(row);
                rows.len()
            }
            Err(_) => return,
        };
        progress(finished, total);
    })?;
    let (new_rows, _) = new.into_inner().map_err(|_| Error::new(ErrorKind::Usage, "a worker thread panicked"))?;
    let resumed = old.len();
    let rows: Vec<Row> = old.into_iter().chain(new_rows).collect();
    let table = Table::from_rows(columns, study.hash(), study.case_count(), rows)?;
    write_outputs(&table, out, &format!("Study {}", study.path().display()))?;
    if interrupted.is_none() {
        let _ = std::fs::remove_file(&journal_path);
    }
    Ok(Finished { table, resumed, interrupted })
}

/// Merges the output folders of the shards of one study into `out`: checks that they are
/// of one study, with no case twice and none missing.
pub fn merge_into(out: &Path, shards: &[PathBuf]) -> Result<Table> {
    let mut tables = Vec::new();
    for dir in shards {
        let (hash, count, columns) = read_info(dir)?;
        let rows = read_rows(dir, &columns)?;
        let t =
            Table::from_rows(columns, hash, count, rows).map_err(|e| e.with_prefix(&format!("{}: ", dir.display())))?;
        tables.push(t);
    }
    let table = Table::merge(tables, true)?;
    std::fs::create_dir_all(out).map_err(|e| Error::io(out, "cannot create", e))?;
    let info = std::fs::read_to_string(shards[0].join(INFO)).map_err(|e| Error::io(&shards[0], "cannot read", e))?;
    std::fs::write(out.join(INFO), info).map_err(|e| Error::io(&out.join(INFO), "cannot write", e))?;
    write_outputs(&table, out, &format!("Study merged from {} shards", shards.len()))?;
    Ok(table)
}
