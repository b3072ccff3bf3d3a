//! The results folder's `index.html`: each metric against each numeric factor (a scatter, a
//! click on a kept case opens its series), each metric's histogram, the cases that failed,
//! timed out or left a limit with their messages, and the kept cases' series in the 3D replay
//! and plots of `quadfmi-viewer`.

use std::fmt::Write as _;
use std::path::Path;

use quadfmi_experiment::report_page::plant_vehicles;
use quadfmi_viewer::{Chart, ChartKind, Flight, Page};

use crate::table::{Kind, Status, Table};

/// Bins of a histogram.
const BINS: usize = 20;

fn escape(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

/// A histogram of the finite `values`: bin left edges and counts.
pub fn histogram(values: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let finite: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
    let (lo, hi) = finite.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| (lo.min(v), hi.max(v)));
    if finite.is_empty() {
        return (Vec::new(), Vec::new());
    }
    let width = if hi > lo { (hi - lo) / BINS as f64 } else { 1.0 };
    let mut counts = vec![0.0; BINS];
    for v in finite {
        counts[(((v - lo) / width) as usize).min(BINS - 1)] += 1.0;
    }
    ((0..BINS).map(|i| lo + width * i as f64).collect(), counts)
}

/// The page of `table`, with the kept series found in `series_dir` (`case-<i>.csv`).
pub fn results_page(table: &Table, title: &str, series_dir: &Path) -> Page {
    let mut flights = Vec::new();
    let mut flight_of_case = std::collections::BTreeMap::new();
    let mut unreadable = Vec::new();
    for row in &table.rows {
        let path = series_dir.join(format!("case-{}.csv", row.case));
        if !path.is_file() {
            continue;
        }
        match quadfmi_viewer::read_csv(&path) {
            Ok(series) => {
                flight_of_case.insert(row.case, flights.len());
                let vehicles = plant_vehicles(&series);
                flights.push(Flight {
                    name: format!("case {} ({})", row.case, row.status.as_str()),
                    table: series,
                    vehicles,
                });
            }
            Err(e) => unreadable.push(e.to_string()),
        }
    }
    let ok: Vec<_> = table.rows.iter().filter(|r| r.status == Status::Ok).collect();
    let mut charts = Vec::new();
    for (m, metric) in table.columns.metrics.iter().enumerate() {
        for (f, (factor, kind)) in table.columns.factors.iter().enumerate() {
            if *kind == Kind::Str {
                continue;
            }
            let points: Vec<_> = ok
                .iter()
                .filter_map(|r| {
                    Some((r.parameters.get(f)?.as_f64()?, *r.metrics.get(m)?, flight_of_case.get(&r.case).copied()))
                })
                .collect();
            charts.push(Chart {
                title: format!("{metric} against {factor}"),
                kind: ChartKind::Scatter,
                x_label: factor.clone(),
                y_label: metric.clone(),
                x: points.iter().map(|p| p.0).collect(),
                y: points.iter().map(|p| p.1).collect(),
                flight_of_point: points.iter().map(|p| p.2).collect(),
            });
        }
        let values: Vec<f64> = ok.iter().filter_map(|r| r.metrics.get(m).copied()).collect();
        let (x, y) = histogram(&values);
        charts.push(Chart {
            title: format!("{metric}: histogram of the ok cases"),
            kind: ChartKind::Histogram,
            x_label: metric.clone(),
            y_label: "cases".into(),
            flight_of_point: vec![None; x.len()],
            x,
            y,
        });
    }
    let mut summary = format!("<p id=\"counts\">{}</p>\n", crate::summary::counts(table));
    let bad: Vec<_> = table.rows.iter().filter(|r| r.status != Status::Ok).collect();
    if !bad.is_empty() {
        summary.push_str("<h2>Cases that did not end ok</h2>\n<table id=\"failed\"><thead><tr><th>case</th>");
        for (factor, _) in &table.columns.factors {
            let _ = write!(summary, "<th>{}</th>", escape(factor));
        }
        summary.push_str("<th>status</th><th>message</th></tr></thead><tbody>\n");
        for r in bad {
            let _ = write!(summary, "<tr><td>{}</td>", r.case);
            for p in &r.parameters {
                let _ = write!(summary, "<td>{}</td>", escape(&p.brief()));
            }
            let _ = writeln!(
                summary,
                "<td>{}</td><td style=\"text-align:left\">{}</td></tr>",
                r.status.as_str(),
                escape(&r.message)
            );
        }
        summary.push_str("</tbody></table>\n");
    }
    if flights.is_empty() {
        summary.push_str("<p>No case's series was kept (the study's <code>keep_series</code>).</p>\n");
    } else {
        summary.push_str("<p>The kept cases' series are below (pick one, or click a point of a scatter).</p>\n");
    }
    for e in unreadable {
        let _ = writeln!(summary, "<p class=\"message error\">{}</p>", escape(&e));
    }
    Page { title: title.into(), summary_html: summary, charts, flights }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::{Columns, Row};
    use quadfmi_fmi_import::variables::Value;

    #[test]
    fn the_page_has_a_scatter_per_metric_and_factor_the_failures_and_the_kept_series() {
        let columns = Columns {
            factors: vec![("gain".into(), Kind::Float), ("system".into(), Kind::Str)],
            metrics: vec!["iaes".into()],
        };
        let rows = vec![
            Row {
                case: 0,
                parameters: vec![Value::Float(1.0), Value::Str("a".into())],
                metrics: vec![0.5],
                status: Status::Ok,
                message: String::new(),
                wall_time: None,
            },
            Row {
                case: 1,
                parameters: vec![Value::Float(2.0), Value::Str("a".into())],
                metrics: vec![0.7],
                status: Status::Ok,
                message: String::new(),
                wall_time: None,
            },
            Row::failed(
                2,
                vec![Value::Float(3.0), Value::Str("b".into())],
                Status::Limit,
                "plant.x[1] = 1001 <beyond> 1000".into(),
                None,
            ),
        ];
        let table = Table::from_rows(columns, 7, 3, rows).unwrap();
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(
            dir.path().join("case-1.csv"),
            "time,plant.x[1],plant.x[2],plant.x[3]\n0,1,2,-3\n0.1,1.5,2,-3\n",
        )
        .unwrap();
        let page = results_page(&table, "study", dir.path());
        assert_eq!(page.charts.len(), 2, "one scatter (the text factor has none) and one histogram");
        let scatter = &page.charts[0];
        assert_eq!((scatter.x.clone(), scatter.y.clone()), (vec![1.0, 2.0], vec![0.5, 0.7]));
        assert_eq!(scatter.flight_of_point, [None, Some(0)]);
        assert_eq!(page.charts[1].y.iter().sum::<f64>(), 2.0);
        assert_eq!(page.flights.len(), 1);
        assert_eq!(page.flights[0].table.columns[1], [1.0, 1.5]);
        assert!(page
            .summary_html
            .contains("<td>limit</td><td style=\"text-align:left\">plant.x[1] = 1001 &lt;beyond&gt; 1000</td>"));
        assert!(page.summary_html.contains("3 of 3 cases in this table: 2 ok, 0 failed, 0 timed out, 1 left a limit."));
    }

    #[test]
    fn a_histogram_counts_every_finite_value_once() {
        let (edges, counts) = histogram(&[0.0, 1.0, 1.0, 2.0, f64::NAN]);
        assert_eq!(edges.len(), BINS);
        assert_eq!(counts.iter().sum::<f64>(), 4.0);
        assert_eq!((counts[0], counts[BINS / 2], counts[BINS - 1]), (1.0, 2.0, 1.0));
    }
}
