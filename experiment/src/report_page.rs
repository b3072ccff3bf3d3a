//! The report's `index.html`: Table 5.2 with the ratios, and each run's 3D replay and plots
//! (`quadfmi-viewer`), from the same signals as the report's CSV files (every 10th recorded
//! sample, as recorded).

use quadfmi_quadrotor::vehicle::{Layout, Vehicle};
use quadfmi_viewer::{Flight as ViewedFlight, Page, Table, VehicleInfo};

use crate::flight::Flight;
use crate::table::Comparison;

fn escape(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

/// Table 5.2 as an HTML table: per run ours, the thesis' and the ratio; cells off by more than
/// 2x are marked.
pub fn table_html(comparison: &Comparison) -> String {
    let mut s = String::from("<table id=\"table52\"><thead><tr><th>index</th><th>unit</th>");
    for (run, _) in &comparison.runs {
        s.push_str(&format!("<th colspan=\"3\">{}</th>", escape(run.label())));
    }
    s.push_str("</tr><tr><th></th><th></th>");
    for _ in &comparison.runs {
        s.push_str("<th>ours</th><th>thesis</th><th>ratio</th>");
    }
    s.push_str("</tr></thead><tbody>\n");
    let rows = comparison.runs.first().map_or(0, |(_, c)| c.len());
    for k in 0..rows {
        let first = &comparison.runs[0].1[k];
        s.push_str(&format!("<tr><td>{}</td><td>{}</td>", escape(&first.index), first.unit));
        for (_, cells) in &comparison.runs {
            let c = &cells[k];
            let thesis = c.thesis.map(|t| format!("{t:.4}")).unwrap_or_default();
            let ratio = c.ratio().map(|r| format!("{r:.2}")).unwrap_or_default();
            let mark =
                if c.differs_by_more_than(2.0) { " style=\"background:#fdebd0\" title=\"more than 2x\"" } else { "" };
            s.push_str(&format!("<td>{:.4}</td><td>{thesis}</td><td{mark}>{ratio}</td>", c.ours));
        }
        s.push_str("</tr>\n");
    }
    s.push_str("</tbody></table>\n");
    s
}

/// A run's signals as the master names them (`plant.x[1]`, `ref.xd[1]`, `ctrl.Psi`, ...).
pub fn flight_table(f: &Flight) -> Table {
    let mut names = vec!["time".to_string()];
    let mut columns = vec![f.t.clone()];
    let mut add = |prefix: &str, series: &[Vec<f64>]| {
        for (i, s) in series.iter().enumerate() {
            names.push(format!("{prefix}[{}]", i + 1));
            columns.push(s.clone());
        }
    };
    add("plant.x", &f.x);
    add("ref.xd", &f.xd);
    add("plant.rpy", &f.rpy);
    add("ctrl.rpy_cmd", &f.rpy_cmd);
    add("plant.rotor_thrust", &f.thrust);
    names.push("ctrl.Psi".into());
    columns.push(f.psi.clone());
    let lines = vec![0; f.t.len()];
    Table { names, columns, lines }
}

/// The plant's default vehicle (the thesis') as the viewer draws it, for `instance`: what a
/// page shows when it knows no other build.
pub fn plant_vehicle(instance: &str) -> VehicleInfo {
    let v = Vehicle::default();
    VehicleInfo {
        instance: instance.into(),
        layout: if v.layout == Layout::X { quadfmi_viewer::Layout::X } else { quadfmi_viewer::Layout::Plus },
        arm: v.arm,
        thrust_range: Some((v.c_t * v.w_min * v.w_min, v.c_t * v.w_max * v.w_max)),
        desired: None,
    }
}

/// The default vehicle for each instance of `table` with a position (`NAME.x[1]`).
pub fn plant_vehicles(table: &Table) -> Vec<VehicleInfo> {
    table.names.iter().filter_map(|n| n.strip_suffix(".x[1]")).map(plant_vehicle).collect()
}

/// The thesis vehicle, following `ref`.
pub fn thesis_vehicle() -> VehicleInfo {
    VehicleInfo { desired: Some("ref".into()), ..plant_vehicle("plant") }
}

/// The page: `intro` (HTML) and the table above, then the runs (`(label, flight)`) to pick from.
pub fn index_page(title: &str, intro: &str, comparison: &Comparison, runs: &[(String, &Flight)]) -> Page {
    Page {
        title: title.into(),
        summary_html: format!("{intro}<h2>Table 5.2: ours, the thesis', ratio</h2>\n{}", table_html(comparison)),
        charts: Vec::new(),
        flights: runs
            .iter()
            .map(|(label, f)| ViewedFlight {
                name: label.clone(),
                table: flight_table(f),
                vehicles: vec![thesis_vehicle()],
            })
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::THESIS_RUNS;

    fn flight() -> Flight {
        let t: Vec<f64> = (0..11).map(|k| f64::from(k) * 0.01).collect();
        let ramp = |a: f64| t.iter().map(|s| a * s).collect::<Vec<f64>>();
        Flight {
            x: [ramp(1.0), ramp(2.0), ramp(-3.0)],
            xd: [ramp(1.1), ramp(2.0), ramp(-3.0)],
            rpy: [ramp(0.1), ramp(0.2), ramp(0.3)],
            rpy_cmd: [ramp(0.1), ramp(0.2), ramp(0.3)],
            psi: ramp(0.01),
            thrust: [ramp(1.0), ramp(2.0), ramp(3.0), ramp(4.0)],
            t,
        }
    }

    #[test]
    fn the_page_holds_the_table_and_each_run_with_the_thesis_vehicle() {
        let f = flight();
        let row = f.indices();
        let comparison = Comparison::new(&[(THESIS_RUNS[0], row), (THESIS_RUNS[1], row)]);
        let runs = vec![(THESIS_RUNS[0].label().to_string(), &f), (THESIS_RUNS[1].label().to_string(), &f)];
        let page = index_page("Report", "<p>intro</p>", &comparison, &runs);
        assert_eq!(page.flights.len(), 2);
        let table = &page.flights[0].table;
        assert_eq!(table.columns[table.index("plant.x[3]").unwrap()], f.x[2]);
        assert_eq!(table.columns[table.index("plant.rotor_thrust[4]").unwrap()], f.thrust[3]);
        assert_eq!(table.columns[table.index("ctrl.Psi").unwrap()], f.psi);
        // 19 indices, each with ours, the thesis' and the ratio per run.
        let html = table_html(&comparison);
        assert_eq!(html.matches("<tr><td>").count(), 19);
        let iaes = comparison.runs[0].1.iter().find(|c| c.index == "IAES").unwrap();
        assert!(html.contains(&format!("<td>{:.4}</td><td>{:.4}</td>", iaes.ours, iaes.thesis.unwrap())));
        let (text, messages) = page.html();
        assert!(messages.is_empty(), "{messages:?}");
        assert!(text.contains("table52") && text.contains(THESIS_RUNS[1].label()));
    }
}
