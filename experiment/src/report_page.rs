//! The report's `index.html`: Table 5.2 with the ratios, and each run's 3D replay and plots
//! (`quadfmi-viewer`), from the same signals as the report's CSV files (every 10th recorded
//! sample, as recorded); the recovery runs' table, figure (its SVG text inline) and each flip as
//! a flight of the page, from the values of its signals file; the open questions' tables when
//! they were measured.

use quadfmi_quadrotor::vehicle::{Layout, Vehicle};
use quadfmi_viewer::{Flight as ViewedFlight, Page, Table, VehicleInfo};

use crate::flight::Flight;
use crate::questions::{self, Answer};
use crate::recovery::{self, Recorded};
use crate::table::Comparison;

fn escape(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// The cells of a Markdown table row (`| a | b |`).
fn cells(line: &str) -> Vec<&str> {
    let inner = line.trim().trim_start_matches('|').trim_end_matches('|');
    inner.split('|').map(str::trim).collect()
}

/// Markdown as the report writes it (pipe tables, `###` headings, `-` lists, paragraphs) as
/// HTML, every text escaped; the k-th table gets the id `ids[k]`.
pub fn markdown_html(markdown: &str, ids: &[&str]) -> String {
    let mut out = String::new();
    let mut lines = markdown.lines().peekable();
    let mut tables = 0;
    while let Some(line) = lines.next() {
        let l = line.trim();
        if l.is_empty() {
            continue;
        }
        if l.starts_with('|') {
            let id_attr = ids.get(tables).map(|id| format!(" id=\"{}\"", escape(id))).unwrap_or_default();
            tables += 1;
            out.push_str(&format!("<table{id_attr}><thead><tr>"));
            for c in cells(l) {
                out.push_str(&format!("<th>{}</th>", escape(c)));
            }
            out.push_str("</tr></thead><tbody>\n");
            while let Some(next) = lines.peek().map(|n| n.trim()) {
                if !next.starts_with('|') {
                    break;
                }
                lines.next();
                // The rule under the header (`|---|---:|`).
                if cells(next).iter().all(|c| !c.is_empty() && c.chars().all(|ch| ch == '-' || ch == ':')) {
                    continue;
                }
                out.push_str("<tr>");
                for c in cells(next) {
                    out.push_str(&format!("<td>{}</td>", escape(c)));
                }
                out.push_str("</tr>\n");
            }
            out.push_str("</tbody></table>\n");
        } else if let Some(h) = l.strip_prefix("### ") {
            out.push_str(&format!("<h3>{}</h3>\n", escape(h)));
        } else if let Some(item) = l.strip_prefix("- ") {
            out.push_str("<ul>");
            out.push_str(&format!("<li>{}</li>", escape(item)));
            while let Some(next) = lines.peek().and_then(|n| n.trim().strip_prefix("- ")) {
                out.push_str(&format!("<li>{}</li>", escape(next)));
                lines.next();
            }
            out.push_str("</ul>\n");
        } else {
            out.push_str(&format!("<p>{}</p>\n", escape(l)));
        }
    }
    out
}

/// A figure of the report inline: its caption and its SVG text (as the report folder has it,
/// so that the page needs no file beside it).
pub fn figure_html(caption: &str, svg: &str) -> String {
    let svg = svg.trim_start();
    let svg = match svg.find("<svg") {
        Some(k) => &svg[k..],
        None => "",
    };
    format!("<section class=\"figure\"><h3>{}</h3>\n{svg}\n</section>\n", escape(caption))
}

/// A recovery run's samples as the master names them (`plant.x[1]`, `plant.q[1]`,
/// `ctrl.Psi`, ...), with the hover point (the origin) as `ref.xd`.
pub fn recovery_table(samples: &[Recorded]) -> Table {
    let mut names = vec!["time".to_string()];
    let mut columns = vec![samples.iter().map(|s| s.t).collect::<Vec<f64>>()];
    let mut add = |name: String, value: &dyn Fn(&Recorded) -> f64| {
        names.push(name);
        columns.push(samples.iter().map(value).collect());
    };
    for i in 0..3 {
        add(format!("plant.x[{}]", i + 1), &|s| s.x[i]);
    }
    for i in 0..3 {
        add(format!("ref.xd[{}]", i + 1), &|_| 0.0);
    }
    for i in 0..3 {
        add(format!("plant.v[{}]", i + 1), &|s| s.v[i]);
    }
    for i in 0..3 {
        add(format!("plant.rpy[{}]", i + 1), &|s| s.rpy[i]);
    }
    for i in 0..4 {
        add(format!("plant.q[{}]", i + 1), &|s| s.q[i]);
    }
    for i in 0..4 {
        add(format!("plant.rotor_speed[{}]", i + 1), &|s| s.rotor_speed[i]);
    }
    for i in 0..4 {
        add(format!("plant.rotor_thrust[{}]", i + 1), &|s| s.rotor_thrust[i]);
    }
    add("ctrl.Psi".into(), &|s| s.psi);
    let lines = vec![0; samples.len()];
    Table { names, columns, lines }
}

/// The label of a recovery run in the page's flight picker.
pub fn recovery_label(name: &str) -> String {
    format!("Recovery from {name}")
}

/// What the page shows below Table 5.2 besides the runs.
#[derive(Clone, Debug, Default)]
pub struct Extras<'a> {
    /// The recovery section, and the SVG text of its figure.
    pub recovery: Option<(&'a recovery::Section, Option<String>)>,
    /// The open questions' answers, when they were measured.
    pub answers: Option<&'a [Answer]>,
}

/// The ids of the questions' tables in the page: reference trajectory, desired rates, noise.
pub const QUESTION_TABLES: [&str; 3] = ["questions-reference", "questions-desired-rates", "questions-noise"];

fn extras_html(extras: &Extras) -> String {
    let mut s = String::new();
    if let Some((section, svg)) = &extras.recovery {
        s.push_str("<h2>Recovery from large attitude errors</h2>\n");
        s.push_str(&markdown_html(&section.table, &["recovery"]));
        for note in &section.notes {
            s.push_str(&format!("<p>{}</p>\n", escape(note)));
        }
        if let (Some((caption, _)), Some(svg)) = (&section.figure, svg) {
            s.push_str(&figure_html(caption, svg));
        }
        let names: Vec<String> = section.flights.iter().map(|(n, _)| escape(&recovery_label(n))).collect();
        s.push_str(&format!("<p>In the flight picker below: {}.</p>\n", names.join(", ")));
    }
    if let Some(answers) = extras.answers {
        s.push_str("<h2 id=\"questions\">The thesis' open questions, measured</h2>\n");
        s.push_str(&markdown_html(&questions::to_markdown(answers), &QUESTION_TABLES));
    }
    s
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

/// The viewer's drawing of a rotor layout.
pub fn viewer_layout(layout: Layout) -> quadfmi_viewer::Layout {
    match layout {
        Layout::Plus => quadfmi_viewer::Layout::Plus,
        Layout::X => quadfmi_viewer::Layout::X,
        Layout::XFrontLeft => quadfmi_viewer::Layout::XFrontLeft,
    }
}

/// The plant's default vehicle (the thesis') as the viewer draws it, for `instance`: what a
/// page shows when it knows no other build.
pub fn plant_vehicle(instance: &str) -> VehicleInfo {
    let v = Vehicle::default();
    VehicleInfo {
        instance: instance.into(),
        layout: viewer_layout(v.layout),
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

/// The page: `intro` (HTML) and the table above, the recovery runs and the open questions of
/// `extras`, then the runs (`(label, flight)`) and the recovery runs to pick from.
pub fn index_page(
    title: &str,
    intro: &str,
    comparison: &Comparison,
    runs: &[(String, &Flight)],
    extras: &Extras,
) -> Page {
    let mut flights: Vec<ViewedFlight> = runs
        .iter()
        .map(|(label, f)| ViewedFlight {
            name: label.clone(),
            table: flight_table(f),
            vehicles: vec![thesis_vehicle()],
        })
        .collect();
    if let Some((section, _)) = &extras.recovery {
        flights.extend(section.flights.iter().map(|(name, samples)| ViewedFlight {
            name: recovery_label(name),
            table: recovery_table(samples),
            vehicles: vec![thesis_vehicle()],
        }));
    }
    Page {
        title: title.into(),
        summary_html: format!(
            "{intro}<h2>Table 5.2: ours, the thesis', ratio</h2>\n{}{}",
            table_html(comparison),
            extras_html(extras)
        ),
        charts: Vec::new(),
        flights,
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
        let page = index_page("Report", "<p>intro</p>", &comparison, &runs, &Extras::default());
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

    fn recorded(k: u32) -> Recorded {
        let t = f64::from(k) * 0.02;
        let q = nalgebra::Vector4::new((0.5 * t).cos(), (0.5 * t).sin(), 0.0, 0.0);
        Recorded {
            t,
            psi: 1.0 - t.cos(),
            x: nalgebra::Vector3::new(0.1 * t, -0.2 * t, 3.0 * t * t),
            v: nalgebra::Vector3::new(0.1, -0.2, 6.0 * t),
            rpy: nalgebra::Vector3::new(t, 0.0, 0.0),
            q,
            rotor_speed: nalgebra::Vector4::new(100.0, 200.0, 300.0, 400.0 + t),
            rotor_thrust: nalgebra::Vector4::new(1.0, 2.0, 3.0, 4.0 + t),
        }
    }

    fn section() -> recovery::Section {
        recovery::Section {
            markdown: String::new(),
            table:
                "| start | time to Psi < 0.01 (s) |\n|---|---:|\n| roll 178 deg | 1.96 |\n| pitch 178 deg | never |\n"
                    .into(),
            notes: vec!["Settled: Psi < 0.01 & slower than 0.1 m/s.".into()],
            flights: vec![
                ("roll 178 deg".into(), (0..51).map(recorded).collect()),
                ("pitch 178 deg".into(), (0..7).map(recorded).collect()),
            ],
            figure: Some(("Recovery from roll 178 deg".into(), "flip_recovery.svg".into())),
        }
    }

    fn answer(question: questions::Question, label: &str, noise: Option<f64>, diverged: bool) -> Answer {
        Answer {
            variant: questions::Variant {
                question,
                scenario: THESIS_RUNS[2],
                label: label.into(),
                noise,
                options: crate::run::RunOptions::default(),
            },
            indices: if diverged { None } else { Some([0.25, 0.125, 3.5, 0.0625]) },
            diverged: diverged.then(|| ("x <diverged>".to_string(), Some(2.5))),
        }
    }

    #[test]
    fn each_recovery_run_is_a_flight_with_its_recorded_values_and_its_table_and_figure() {
        let f = flight();
        let comparison = Comparison::new(&[(THESIS_RUNS[0], f.indices())]);
        let runs = vec![(THESIS_RUNS[0].label().to_string(), &f)];
        let section = section();
        let svg = "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"10\"><polyline points=\"0,0 1,1\"/></svg>";
        let extras = Extras { recovery: Some((&section, Some(svg.to_string()))), answers: None };
        let page = index_page("Report", "", &comparison, &runs, &extras);
        assert_eq!(page.flights.len(), 3);
        for (flight, (name, samples)) in page.flights[1..].iter().zip(&section.flights) {
            assert_eq!(flight.name, format!("Recovery from {name}"));
            let t = &flight.table;
            assert_eq!(t.rows(), samples.len());
            let col = |n: &str| &t.columns[t.index(n).unwrap_or_else(|| panic!("{n}"))];
            assert_eq!(t.times(), samples.iter().map(|s| s.t).collect::<Vec<_>>());
            for i in 0..3 {
                assert_eq!(*col(&format!("plant.x[{}]", i + 1)), samples.iter().map(|s| s.x[i]).collect::<Vec<_>>());
                assert_eq!(*col(&format!("ref.xd[{}]", i + 1)), vec![0.0; samples.len()]);
            }
            for i in 0..4 {
                assert_eq!(*col(&format!("plant.q[{}]", i + 1)), samples.iter().map(|s| s.q[i]).collect::<Vec<_>>());
                let thrust = samples.iter().map(|s| s.rotor_thrust[i]).collect::<Vec<_>>();
                assert_eq!(*col(&format!("plant.rotor_thrust[{}]", i + 1)), thrust);
            }
            assert_eq!(*col("ctrl.Psi"), samples.iter().map(|s| s.psi).collect::<Vec<_>>());
            // The viewer finds the vehicle with its quaternion attitude and rotors.
            let found = quadfmi_viewer::find_vehicles(t, &flight.vehicles);
            assert_eq!(found.len(), 1);
        }
        let (html, messages) = page.html();
        assert!(messages.is_empty(), "{messages:?}");
        let summary = &page.summary_html;
        // The table as HTML, text escaped, one row per start.
        assert!(summary.contains("<table id=\"recovery\">"), "{summary}");
        assert!(summary.contains("<th>time to Psi &lt; 0.01 (s)</th>"));
        assert!(summary.contains("<tr><td>roll 178 deg</td><td>1.96</td></tr>"));
        assert!(summary.contains("<tr><td>pitch 178 deg</td><td>never</td></tr>"));
        assert!(summary.contains("Psi &lt; 0.01 &amp; slower"));
        // The figure inline, without its XML declaration, under its caption.
        assert!(summary.contains("<h3>Recovery from roll 178 deg</h3>\n<svg xmlns"), "{summary}");
        assert!(!summary.contains("<?xml"));
        // Nothing of the questions when they were not measured.
        assert!(!summary.contains("questions"));
        // Self-contained: no file of the folder is referenced.
        assert!(!html.contains("flip_recovery.svg") && !html.contains("href=") && !html.contains("src=\""));
    }

    #[test]
    fn the_questions_tables_are_shown_when_answered_and_not_otherwise() {
        use questions::Question::*;
        let answers = vec![
            answer(Reference, "trajectory = filtered", None, false),
            answer(DesiredRates, "desired_rates = raw_difference", None, true),
            answer(Noise, "geometric", Some(0.1), true),
            answer(Noise, "geometric", Some(0.05), false),
        ];
        let f = flight();
        let comparison = Comparison::new(&[(THESIS_RUNS[0], f.indices())]);
        let runs = vec![(THESIS_RUNS[0].label().to_string(), &f)];
        let page = index_page("R", "", &comparison, &runs, &Extras { recovery: None, answers: Some(&answers) });
        let s = &page.summary_html;
        assert_eq!(page.flights.len(), 1);
        assert!(s.contains("<h2 id=\"questions\">"));
        for id in QUESTION_TABLES {
            assert_eq!(s.matches(&format!("<table id=\"{id}\">")).count(), 1, "{id}");
        }
        assert_eq!(s.matches("<table").count(), 4, "Table 5.2 and one per question: {s}");
        let run = escape(THESIS_RUNS[2].label());
        assert!(s.contains(&format!("<tr><td>{run}</td><td>filtered</td><td>0.2500</td><td>0.1250</td><td>3.5000</td><td>0.0625</td><td>no</td></tr>")), "{s}");
        assert!(s.contains("<td>yes at t = 2.50 s</td>"));
        assert!(s.contains("<li>geometric: 0.1</li>"), "{s}");
        let without = index_page("R", "", &comparison, &runs, &Extras::default());
        assert!(!without.summary_html.contains("questions") && without.summary_html.matches("<table").count() == 1);
    }
}
