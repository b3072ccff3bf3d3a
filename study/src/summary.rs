//! The Markdown summary of a table: per metric, over the cases that ended ok, the number of
//! finite values, mean, standard deviation, 5/50/95 % (`quadfmi_experiment::stats`, numpy's default
//! percentile rule), a table per system (per level of the text factors); then the cases that failed or timed out, with their messages.

use std::fmt::Write as _;

use quadfmi_experiment::stats::Summary;

use quadfmi_fmi_import::variables::Value;

use crate::table::{Kind, Row, Status, Table};

/// Failed cases listed by name; the rest are counted.
const LISTED: usize = 20;

/// How many cases the table holds and how they ended, in one sentence.
pub(crate) fn counts(table: &Table) -> String {
    let count = |s: Status| table.rows.iter().filter(|r| r.status == s).count();
    format!(
        "{} of {} cases in this table: {} ok, {} failed, {} timed out, {} left a limit.",
        table.rows.len(),
        table.case_count,
        count(Status::Ok),
        count(Status::Failed),
        count(Status::Timeout),
        count(Status::Limit)
    )
}

/// The summary of `table` as Markdown; `title` heads it.
pub fn markdown(table: &Table, title: &str) -> String {
    let ok: Vec<_> = table.rows.iter().filter(|r| r.status == Status::Ok).collect();
    let mut s = format!("# {title}\n\n{}\n\n", counts(table));
    // One table per combination of text levels (the system, when there are several): metrics
    // of different systems pooled would mean little.
    let text: Vec<usize> =
        table.columns.factors.iter().enumerate().filter(|(_, (_, k))| *k == Kind::Str).map(|(i, _)| i).collect();
    let mut groups: Vec<(String, Vec<&Row>)> = Vec::new();
    for r in &ok {
        let label: Vec<String> = text
            .iter()
            .map(|&i| {
                format!(
                    "{} = {}",
                    table.columns.factors[i].0,
                    r.parameters.get(i).map(Value::brief).unwrap_or_default()
                )
            })
            .collect();
        let label = label.join(", ");
        match groups.iter_mut().find(|(l, _)| *l == label) {
            Some((_, rows)) => rows.push(r),
            None => groups.push((label, vec![r])),
        }
    }
    for (label, rows) in &groups {
        if !label.is_empty() {
            let _ = writeln!(s, "## {label}\n");
        }
        s.push_str("| metric | n | mean | std | p5 | p50 | p95 |\n|---|---:|---:|---:|---:|---:|---:|\n");
        for (k, name) in table.columns.metrics.iter().enumerate() {
            let values: Vec<f64> =
                rows.iter().filter_map(|r| r.metrics.get(k).copied()).filter(|v| v.is_finite()).collect();
            let m = Summary::of(&values);
            let _ = writeln!(
                s,
                "| {name} | {} | {:.6} | {:.6} | {:.6} | {:.6} | {:.6} |",
                m.n, m.mean, m.std, m.p5, m.p50, m.p95
            );
        }
        s.push('\n');
    }
    let bad: Vec<_> = table.rows.iter().filter(|r| r.status != Status::Ok).collect();
    if !bad.is_empty() {
        s.push_str("## Cases that did not end ok\n\n");
        for r in bad.iter().take(LISTED) {
            let _ = writeln!(s, "- case {} {}: {}", r.case, r.status.as_str(), r.message.lines().next().unwrap_or(""));
        }
        if bad.len() > LISTED {
            let _ = writeln!(s, "- and {} more (see the table)", bad.len() - LISTED);
        }
    }
    if table.rows.len() as u64 != table.case_count {
        let _ = writeln!(
            s,
            "\n{} cases have no row yet (not run, or interrupted).",
            table.case_count - table.rows.len() as u64
        );
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::Columns;

    #[test]
    fn statistics_are_over_ok_cases_and_failures_are_listed() {
        let columns = Columns { factors: vec![], metrics: vec!["z".into()] };
        let mut rows: Vec<Row> = (1..=10)
            .map(|k| Row {
                case: k - 1,
                parameters: vec![],
                metrics: vec![k as f64],
                status: Status::Ok,
                message: String::new(),
                wall_time: None,
            })
            .collect();
        rows.push(Row::failed(10, Vec::<Value>::new(), Status::Failed, "boom\nmore".into(), None));
        rows.push(Row::failed(11, Vec::<Value>::new(), Status::Limit, "'a.x' = 11 left its limit".into(), None));
        let t = Table::from_rows(columns, 0, 13, rows).unwrap();
        let md = markdown(&t, "T");
        // numpy.percentile(range(1, 11), [5, 50, 95]) = 1.45, 5.5, 9.55; std (n-1) = 3.02765.
        assert!(md.contains("| z | 10 | 5.500000 | 3.027650 | 1.450000 | 5.500000 | 9.550000 |"), "{md}");
        assert!(md.contains("12 of 13 cases in this table: 10 ok, 1 failed, 0 timed out, 1 left a limit."), "{md}");
        assert!(md.contains("- case 10 failed: boom\n"));
        assert!(md.contains("- case 11 limit: 'a.x' = 11 left its limit\n"), "{md}");
        assert!(md.contains("1 cases have no row yet"));
    }
}
