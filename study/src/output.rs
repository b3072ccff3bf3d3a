//! A study's output folder: `results.csv` and `results.parquet` (the table), `summary.md`,
//! `figures/` (an SVG per metric and factor), `series/` (the kept cases' time series),
//! `index.html` (the table's scatters, histograms and failures, and the kept series in a 3D
//! replay; opens offline), `study-info.toml` (the study's hash and columns, so that shards can be checked and merged
//! without the study), and while a run goes `results.partial.csv`, a journal of the rows
//! finished so far, appended and flushed one by one, which `--resume` reads after an
//! interruption of any kind.

use std::collections::{BTreeMap, BTreeSet};
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use quadfmi_fmi_import::{Error, ErrorKind, Result};
use serde::Deserialize;

use crate::csv::complete_records;
use crate::run::{CaseOptions, Workers};
use crate::selection::Cases;
use crate::study::{first_difference, Input, Study};
use crate::table::{Columns, Kind, Row, Status, Table};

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
/// The page of the results and the kept series.
pub const INDEX: &str = "index.html";

/// What a run into a folder did.
pub struct Finished {
    /// The rows of the folder now, old and new.
    pub table: Table,
    /// Rows found from an earlier run and not run again.
    pub resumed: usize,
    /// The signal that stopped the run, if one did.
    pub interrupted: Option<i32>,
    /// What the run found and mended, for its user: a last line of the journal cut short
    /// (dropped, its case run again).
    pub notes: Vec<String>,
}

#[derive(Deserialize)]
struct Info {
    hash: String,
    cases: u64,
    columns: Vec<String>,
    kinds: Vec<String>,
    metrics: Vec<String>,
    /// The files the rows were made from (absent in folders of older versions).
    #[serde(default)]
    inputs: Vec<InfoInput>,
    /// The cases the run that wrote the folder was to run: first, end, step.
    selection: Option<[u64; 3]>,
}

#[derive(Deserialize)]
struct InfoInput {
    what: String,
    path: String,
    hash: String,
}

/// What a folder's `study-info.toml` records.
struct Recorded {
    hash: u64,
    cases: u64,
    columns: Columns,
    inputs: Vec<Input>,
    selection: Option<Cases>,
}

fn toml_string(s: &str) -> String {
    toml::Value::String(s.to_string()).to_string()
}

fn info_text(study: &Study, cases: Cases) -> String {
    let columns = study.columns();
    let list = |v: Vec<String>| v.iter().map(|s| toml_string(s)).collect::<Vec<_>>().join(", ");
    let inputs: String = study
        .inputs()
        .iter()
        .map(|i| {
            format!(
                "  {{ what = {}, path = {}, hash = \"{:016x}\" }},\n",
                toml_string(&i.what),
                toml_string(&i.path.display().to_string()),
                i.hash
            )
        })
        .collect();
    let (first, end, step) = cases.bounds();
    format!(
        "# Written by a study run: what its rows belong to.\nstudy = {}\nhash = \"{:016x}\"\ncases = {}\ncolumns = [{}]\nkinds = [{}]\nmetrics = [{}]\n# The cases this run was to run: first, end (excluded), step.\nselection = [{first}, {end}, {step}]\n# Every file a case reads; the hash above is of these.\ninputs = [\n{inputs}]\n",
        toml_string(&study.path().display().to_string()),
        study.hash(),
        study.case_count(),
        list(columns.factors.iter().map(|(n, _)| n.clone()).collect()),
        list(columns.factors.iter().map(|(_, k)| k.name().to_string()).collect()),
        list(columns.metrics.clone()),
    )
}

/// What folder `dir` records: the hash, case count, columns, inputs and selection.
fn read_info(dir: &Path) -> Result<Recorded> {
    let path = dir.join(INFO);
    let text = std::fs::read_to_string(&path).map_err(|e| Error::io(&path, "cannot read", e))?;
    let raw: Info = toml::from_str(&text).map_err(|e| Error::config(&path, None, e.message().to_string()))?;
    let bad = |m: &str| Error::config(&path, None, m.to_string());
    let hex = |h: &str| u64::from_str_radix(h, 16).map_err(|_| bad(&format!("hash '{h}' is not hexadecimal")));
    let hash = hex(&raw.hash)?;
    if raw.columns.len() != raw.kinds.len() {
        return Err(bad("columns and kinds differ in length"));
    }
    let factors = raw
        .columns
        .into_iter()
        .zip(&raw.kinds)
        .map(|(n, k)| Kind::parse(k).map(|k| (n, k)).ok_or_else(|| bad(&format!("unknown kind '{k}'"))))
        .collect::<Result<Vec<_>>>()?;
    let inputs = raw
        .inputs
        .into_iter()
        .map(|i| Ok(Input { hash: hex(&i.hash)?, what: i.what, path: PathBuf::from(i.path) }))
        .collect::<Result<Vec<_>>>()?;
    let selection = raw.selection.map(|[first, end, step]| Cases::from_bounds(first, end, step));
    Ok(Recorded { hash, cases: raw.cases, columns: Columns { factors, metrics: raw.metrics }, inputs, selection })
}

/// The rows of `path` (a table or a journal), with the line each starts on. A last record
/// cut short (no line break after it, or too few fields: the file was being written when
/// the run was killed or the power went) is dropped, and `notes` says so; any other record
/// that is not a row of these columns is an error naming the file and the line.
fn read_file(path: &Path, columns: &Columns, notes: &mut Vec<String>) -> Result<Vec<(usize, Row)>> {
    let text = match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(Error::io(path, "cannot read", e)),
    };
    let (records, mut torn) = complete_records(&text);
    let mut rows = Vec::new();
    let last = records.len().saturating_sub(1);
    for (k, (line, fields)) in records.iter().enumerate() {
        if *line == 1 && fields.first().map(String::as_str) == Some("case") {
            if fields.join(",") != columns.header() {
                return Err(Error::config(path, Some(1), "the columns are not those of the study"));
            }
            continue;
        }
        if fields.len() == 1 && fields[0].is_empty() {
            continue;
        }
        if k == last && torn.is_none() && fields.len() < columns.width() {
            torn = Some(*line);
            continue;
        }
        let row = Row::from_fields(fields, columns).map_err(|m| Error::config(path, Some(*line), m))?;
        check_row(&row, columns).map_err(|m| Error::config(path, Some(*line), m))?;
        rows.push((*line, row));
    }
    if let Some(line) = torn {
        notes.push(format!(
            "{}: the last line (line {line}) was cut short while it was written; it is dropped and its case runs again",
            path.display()
        ));
    }
    Ok(rows)
}

/// What any row of a run is: an `ok` row has every metric and no message, any other row no
/// metric (a row edited by hand is seldom both).
fn check_row(row: &Row, columns: &Columns) -> std::result::Result<(), String> {
    match row.status {
        Status::Ok if row.metrics.len() != columns.metrics.len() => {
            Err(format!("case {} is ok but lacks its metrics: the row was edited or cut", row.case))
        }
        Status::Ok if !row.message.is_empty() => Err(format!("case {} is ok but has a message", row.case)),
        Status::Ok => Ok(()),
        _ if !row.metrics.is_empty() => {
            Err(format!("case {} is {} but has metrics: the row was edited", row.case, row.status.as_str()))
        }
        _ => Ok(()),
    }
}

/// The rows of folder `dir` (its table and its journal), each case once: a case in both with
/// the same row (a run stopped after writing its table) is taken once, with two different
/// rows it is an error. With `study`, each row's factor values must be those the study gives
/// its case (a row edited, or of another study, is an error naming the file and the line).
fn read_rows(dir: &Path, columns: &Columns, study: Option<&Study>, notes: &mut Vec<String>) -> Result<Vec<Row>> {
    let mut rows: BTreeMap<u64, (PathBuf, usize, Row)> = BTreeMap::new();
    for name in [RESULTS_CSV, JOURNAL] {
        let path = dir.join(name);
        for (line, row) in read_file(&path, columns, notes)? {
            if let Some(study) = study {
                check_planned(study, columns, &row).map_err(|m| Error::config(&path, Some(line), m))?;
            }
            match rows.get(&row.case) {
                Some((p, l, other)) if !same_but_wall_time(other, &row, columns) => {
                    return Err(Error::config(
                        &path,
                        Some(line),
                        format!("case {} has another row in {} (line {l})", row.case, p.display()),
                    ));
                }
                Some(_) => {}
                None => {
                    rows.insert(row.case, (path.clone(), line, row));
                }
            }
        }
    }
    Ok(rows.into_values().map(|(_, _, row)| row).collect())
}

/// Whether two rows are one, but for their wall time (compared as text: NaN is NaN).
fn same_but_wall_time(a: &Row, b: &Row, columns: &Columns) -> bool {
    let text = |r: &Row| Row { wall_time: None, ..r.clone() }.to_csv(columns);
    text(a) == text(b)
}

/// Whether `row` has the factor values the study plans for its case.
fn check_planned(study: &Study, columns: &Columns, row: &Row) -> std::result::Result<(), String> {
    let case = study.case(row.case).map_err(|e| e.message().to_string())?;
    let (got, want) = (columns.parameter_texts(&row.parameters), columns.parameter_texts(&case.values));
    match got.iter().zip(&want).zip(&columns.factors).find(|((g, w), _)| g != w) {
        Some(((g, w), (name, _))) => Err(format!(
            "case {} has {name} = {g}, but the study's case {} has {name} = {w}: the row was edited or is of another study (remove the line to run the case again)",
            row.case, row.case
        )),
        None => Ok(()),
    }
}

/// Says how the inputs recorded in `dir` differ from `ours`.
fn how_inputs_differ(ours: &[Input], recorded: &Recorded) -> String {
    if recorded.inputs.is_empty() {
        return "its study-info.toml names no inputs (an older version wrote it)".to_string();
    }
    first_difference(ours, &recorded.inputs).unwrap_or_else(|| "the study hashes differ".to_string())
}

/// Writes the table, its Parquet twin, the summary and the figures into `dir`.
pub fn write_outputs(table: &Table, dir: &Path, title: &str) -> Result<()> {
    table.write_csv(&dir.join(RESULTS_CSV))?;
    table.write_parquet(&dir.join(RESULTS_PARQUET))?;
    std::fs::write(dir.join(SUMMARY), crate::summary::markdown(table, title))
        .map_err(|e| Error::io(&dir.join(SUMMARY), "cannot write", e))?;
    crate::figure::write_all(table, &dir.join("figures"))?;
    let page = crate::page::results_page(table, title, &dir.join("series"));
    std::fs::write(dir.join(INDEX), page.html().0).map_err(|e| Error::io(&dir.join(INDEX), "cannot write", e))?;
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
    let mut notes = Vec::new();
    if resume && out.join(INFO).is_file() {
        let recorded = read_info(out)?;
        if recorded.hash != study.hash() {
            return Err(Error::new(
                ErrorKind::Usage,
                format!(
                    "{} holds results of other inputs: {}: cannot resume",
                    out.display(),
                    how_inputs_differ(study.inputs(), &recorded)
                ),
            ));
        }
        old = read_rows(out, &columns, Some(study), &mut notes)?;
    }
    let done: BTreeSet<u64> = old.iter().map(|r| r.case).collect();
    let total = (cases.len() as usize).saturating_sub(done.iter().filter(|c| cases.contains(**c)).count());
    let to_run = cases.filter(|c| !done.contains(c));
    std::fs::write(out.join(INFO), info_text(study, cases))
        .map_err(|e| Error::io(&out.join(INFO), "cannot write", e))?;
    let journal_path = out.join(JOURNAL);
    if resume {
        // The journal starts again from the rows kept, so that a line cut short in it is gone
        // and the new rows go after whole lines; written aside and renamed, so that a run
        // stopped now loses nothing.
        let mut text = columns.header();
        text.push('\n');
        for row in &old {
            text.push_str(&row.to_csv(&columns));
            text.push('\n');
        }
        let aside = out.join(format!("{JOURNAL}.new"));
        std::fs::write(&aside, text).map_err(|e| Error::io(&aside, "cannot write", e))?;
        std::fs::rename(&aside, &journal_path).map_err(|e| Error::io(&journal_path, "cannot replace", e))?;
    }
    let mut journal = std::fs::OpenOptions::new()
        .create(true)
        .append(resume)
        .write(true)
        .truncate(!resume)
        .open(&journal_path)
        .map_err(|e| Error::io(&journal_path, "cannot open", e))?;
    if !resume {
        let _ = std::fs::remove_file(out.join(RESULTS_CSV));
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
    Ok(Finished { table, resumed, interrupted, notes })
}

/// Merges the output folders of the shards of one study into `out`: checks that they are of
/// one study made from the same inputs (each file a case reads), that each is complete (its
/// run ended, every case it was to run has a row) and that no case is in two of them, naming
/// the shard each time; then that no case of the study is missing.
pub fn merge_into(out: &Path, shards: &[PathBuf]) -> Result<Table> {
    let mut tables = Vec::new();
    let mut first: Option<(&PathBuf, Recorded)> = None;
    let mut owner: BTreeMap<u64, usize> = BTreeMap::new();
    for (k, dir) in shards.iter().enumerate() {
        let recorded = read_info(dir)?;
        let refuse = |m: String| Error::new(ErrorKind::Usage, format!("{}: {m}", dir.display()));
        if let Some((d0, r0)) = &first {
            if r0.columns != recorded.columns || r0.cases != recorded.cases {
                return Err(refuse(format!(
                    "it is of another study than {} (other columns or case count)",
                    d0.display()
                )));
            }
            if r0.hash != recorded.hash {
                let why = if r0.inputs.is_empty() || recorded.inputs.is_empty() {
                    format!("study hash {:016x}, {}'s {:016x}", recorded.hash, d0.display(), r0.hash)
                } else {
                    first_difference(&recorded.inputs, &r0.inputs).unwrap_or_default()
                };
                return Err(refuse(format!("it was made from other inputs than {}: {why}", d0.display())));
            }
        }
        let mut notes = Vec::new();
        let rows = read_rows(dir, &recorded.columns, None, &mut notes)?;
        let have: BTreeSet<u64> = rows.iter().map(|r| r.case).collect();
        let stopped = dir.join(JOURNAL).exists();
        let missing: Vec<u64> = match recorded.selection {
            Some(selection) => selection.filter(|c| !have.contains(c)).collect(),
            None => Vec::new(),
        };
        if !missing.is_empty() || (stopped && recorded.selection.is_none()) {
            let of = recorded.selection.map(|s| format!(" of its {}", s.len())).unwrap_or_default();
            let listed: Vec<String> = missing.iter().take(10).map(u64::to_string).collect();
            let how = if stopped { "its run was stopped before it ended" } else { "rows were lost from its table" };
            return Err(refuse(format!(
                "the shard is incomplete: {} cases{of} have no row{} ({how}; `quadfmi study` with its arguments and --resume runs them)",
                missing.len(),
                if listed.is_empty() { String::new() } else { format!(" (first: {})", listed.join(", ")) },
            )));
        }
        for r in &rows {
            if let Some(other) = owner.insert(r.case, k) {
                return Err(refuse(format!("case {} is in {} too", r.case, shards[other].display())));
            }
        }
        let t = Table::from_rows(recorded.columns.clone(), recorded.hash, recorded.cases, rows)
            .map_err(|e| e.with_prefix(&format!("{}: ", dir.display())))?;
        tables.push(t);
        if first.is_none() {
            first = Some((dir, recorded));
        }
    }
    let table = Table::merge(tables, true)?;
    std::fs::create_dir_all(out).map_err(|e| Error::io(out, "cannot create", e))?;
    let info = std::fs::read_to_string(shards[0].join(INFO)).map_err(|e| Error::io(&shards[0], "cannot read", e))?;
    // The merged folder holds every case.
    let info = match info.lines().position(|l| l.starts_with("selection = ")) {
        Some(_) => {
            info.lines()
                .map(|l| {
                    if l.starts_with("selection = ") {
                        format!("selection = [0, {}, 1]", table.case_count)
                    } else {
                        l.to_string()
                    }
                })
                .collect::<Vec<_>>()
                .join("\n")
                + "\n"
        }
        None => info,
    };
    std::fs::write(out.join(INFO), info).map_err(|e| Error::io(&out.join(INFO), "cannot write", e))?;
    write_outputs(&table, out, &format!("Study merged from {} shards", shards.len()))?;
    Ok(table)
}
