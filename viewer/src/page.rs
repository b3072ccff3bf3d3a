//! One HTML page: the scripts and styles inline, the data as one JSON element (columns as base64
//! doubles), a static skeleton the scripts fill. Nothing in it loads from anywhere.

use std::fmt::Write;

use crate::assets;
use crate::encode;
use crate::table::Table;
use crate::vehicles::{find_vehicles, Attitude, Layout, VehicleColumns, VehicleInfo};

/// A recorded flight (or any recorded run) and what is known of its vehicles.
#[derive(Debug, Clone, Default)]
pub struct Flight {
    /// Shown in the flight picker.
    pub name: String,
    /// The recorded series.
    pub table: Table,
    /// What the columns cannot tell of some vehicles.
    pub vehicles: Vec<VehicleInfo>,
}

/// How a summary chart draws its points.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ChartKind {
    /// One point per (x, y).
    Scatter,
    /// Bars: `x` the bin edges' left ends, `y` the counts.
    Histogram,
}

/// A chart above the flights (a study's metric against a factor, a histogram).
#[derive(Debug, Clone)]
pub struct Chart {
    /// Heading.
    pub title: String,
    /// Scatter or histogram.
    pub kind: ChartKind,
    /// Axis labels.
    pub x_label: String,
    /// Axis labels.
    pub y_label: String,
    /// Abscissae.
    pub x: Vec<f64>,
    /// Ordinates.
    pub y: Vec<f64>,
    /// For each point, the flight (index into [`Page::flights`]) a click on it opens.
    pub flight_of_point: Vec<Option<usize>>,
}

/// A page of flights, with an optional summary (HTML made by the caller) and charts above them.
#[derive(Debug, Clone, Default)]
pub struct Page {
    /// Title and heading.
    pub title: String,
    /// HTML shown above the flights (a table of results, a list of failed cases).
    pub summary_html: String,
    /// Charts shown above the flights.
    pub charts: Vec<Chart>,
    /// The flights; the picker shows them when there are several.
    pub flights: Vec<Flight>,
}

/// What may make a flight's page show less than it should: no rows, one row, no vehicle,
/// values that are not finite. Shown in the page and returned to the caller.
pub fn flight_messages(flight: &Flight, vehicles: &[VehicleColumns]) -> Vec<String> {
    let table = &flight.table;
    let mut messages = Vec::new();
    let rows = table.rows();
    let name = if flight.name.is_empty() { String::new() } else { format!("{}: ", flight.name) };
    match rows {
        0 => messages.push(format!("{name}no rows were recorded: there is nothing to replay or plot")),
        1 => messages.push(format!(
            "{name}one row was recorded (t = {} s): the replay shows that instant only and the plots a single point",
            table.times()[0]
        )),
        _ => {}
    }
    if vehicles.is_empty() {
        messages.push(format!(
            "{name}no position columns: a vehicle is an instance with columns NAME.x[1], NAME.x[2], NAME.x[3] \
             (the plant's x), and none of the {} columns is one; the plots show what was recorded",
            table.names.len().saturating_sub(1)
        ));
    }
    let bad_rows: Vec<usize> = (0..rows).filter(|&r| table.columns.iter().any(|c| !c[r].is_finite())).collect();
    if let Some(&first) = bad_rows.first() {
        let columns: Vec<&str> = table
            .columns
            .iter()
            .zip(&table.names)
            .filter(|(c, _)| !c[first].is_finite())
            .map(|(_, n)| n.as_str())
            .collect();
        let shown = columns.iter().take(5).copied().collect::<Vec<_>>().join(", ");
        let more = if columns.len() > 5 { format!(" and {} more", columns.len() - 5) } else { String::new() };
        let line = match table.lines[first] {
            0 => String::new(),
            line => format!(", line {line}"),
        };
        messages.push(format!(
            "{name}{} of {rows} rows hold values that are not finite (NaN or infinite), the first at t = {} s \
             (row {}{line}: {shown}{more}); a vehicle stays where it last had a finite position and the plots leave gaps",
            bad_rows.len(),
            table.times()[first],
            first + 1,
        ));
    }
    messages
}

fn indices(out: &mut String, columns: &[usize]) {
    out.push('[');
    for (i, c) in columns.iter().enumerate() {
        if i > 0 {
            out.push(',');
        }
        let _ = write!(out, "{c}");
    }
    out.push(']');
}

fn optional(out: &mut String, columns: Option<&[usize]>) {
    match columns {
        Some(c) => indices(out, c),
        None => out.push_str("null"),
    }
}

fn vehicle_json(out: &mut String, v: &VehicleColumns) {
    out.push_str("{\"instance\":");
    encode::string(out, &v.info.instance);
    out.push_str(",\"layout\":");
    out.push_str(match v.info.layout {
        Layout::Plus => "\"plus\"",
        Layout::X => "\"x\"",
        Layout::XFrontLeft => "\"x-front-left\"",
    });
    out.push_str(",\"arm\":");
    encode::number(out, v.info.arm);
    out.push_str(",\"thrustRange\":");
    match v.info.thrust_range {
        Some((lo, hi)) => {
            out.push('[');
            encode::number(out, lo);
            out.push(',');
            encode::number(out, hi);
            out.push(']');
        }
        None => out.push_str("null"),
    }
    out.push_str(",\"position\":");
    indices(out, &v.position);
    let (kind, columns): (&str, &[usize]) = match &v.attitude {
        Attitude::Quaternion(c) => ("q", c),
        Attitude::Matrix(c) => ("R", c),
        Attitude::Euler(c) => ("rpy", c),
        Attitude::None => ("none", &[]),
    };
    let _ = write!(out, ",\"attitude\":{{\"kind\":\"{kind}\",\"columns\":");
    indices(out, columns);
    out.push_str("},\"thrust\":");
    optional(out, v.thrust.as_ref().map(|c| c.as_slice()));
    out.push_str(",\"speed\":");
    optional(out, v.speed.as_ref().map(|c| c.as_slice()));
    out.push_str(",\"desired\":");
    optional(out, v.desired.as_ref().map(|c| c.as_slice()));
    out.push('}');
}

fn strings(out: &mut String, items: &[String]) {
    out.push('[');
    for (i, s) in items.iter().enumerate() {
        if i > 0 {
            out.push(',');
        }
        encode::string(out, s);
    }
    out.push(']');
}

fn chart_json(out: &mut String, chart: &Chart) {
    out.push_str("{\"title\":");
    encode::string(out, &chart.title);
    out.push_str(",\"kind\":");
    out.push_str(match chart.kind {
        ChartKind::Scatter => "\"scatter\"",
        ChartKind::Histogram => "\"histogram\"",
    });
    out.push_str(",\"xLabel\":");
    encode::string(out, &chart.x_label);
    out.push_str(",\"yLabel\":");
    encode::string(out, &chart.y_label);
    out.push_str(",\"x\":\"");
    encode::doubles(out, &chart.x);
    out.push_str("\",\"y\":\"");
    encode::doubles(out, &chart.y);
    out.push_str("\",\"flightOfPoint\":[");
    for (i, f) in chart.flight_of_point.iter().enumerate() {
        if i > 0 {
            out.push(',');
        }
        match f {
            Some(f) => {
                let _ = write!(out, "{f}");
            }
            None => out.push_str("null"),
        }
    }
    out.push_str("]}");
}

/// The page's data element's content, and the messages of its flights.
fn data_json(page: &Page) -> (String, Vec<String>) {
    let mut out = String::new();
    let mut all_messages = Vec::new();
    out.push_str("{\"title\":");
    encode::string(&mut out, &page.title);
    out.push_str(",\"summary\":");
    encode::string(&mut out, &page.summary_html);
    out.push_str(",\"charts\":[");
    for (i, chart) in page.charts.iter().enumerate() {
        if i > 0 {
            out.push(',');
        }
        chart_json(&mut out, chart);
    }
    out.push_str("],\"flights\":[");
    for (i, flight) in page.flights.iter().enumerate() {
        if i > 0 {
            out.push(',');
        }
        let vehicles = find_vehicles(&flight.table, &flight.vehicles);
        let messages = flight_messages(flight, &vehicles);
        out.push_str("{\"name\":");
        encode::string(&mut out, &flight.name);
        out.push_str(",\"rows\":");
        let _ = write!(out, "{}", flight.table.rows());
        out.push_str(",\"names\":");
        strings(&mut out, &flight.table.names);
        out.push_str(",\"columns\":[");
        for (c, column) in flight.table.columns.iter().enumerate() {
            if c > 0 {
                out.push(',');
            }
            out.push('"');
            encode::doubles(&mut out, column);
            out.push('"');
        }
        out.push_str("],\"vehicles\":[");
        for (k, v) in vehicles.iter().enumerate() {
            if k > 0 {
                out.push(',');
            }
            vehicle_json(&mut out, v);
        }
        out.push_str("],\"messages\":");
        strings(&mut out, &messages);
        out.push('}');
        all_messages.extend(messages);
    }
    out.push_str("]}");
    (out, all_messages)
}

const SKELETON: &str = r#"<header><h1 id="title"></h1><label id="flight-picker" hidden>Flight <select id="flight-select"></select></label></header>
<div id="messages" role="alert"></div>
<section id="summary"></section>
<section id="charts"></section>
<main id="flight">
<div id="replay-pane">
<div id="scene"></div>
<div id="controls">
<button id="play" type="button" title="Play or pause (space)">Play</button>
<button id="step-back" type="button" title="One recorded row back">&#9664;|</button>
<button id="step-forward" type="button" title="One recorded row on">|&#9654;</button>
<label>Speed <select id="speed"><option>0.1</option><option>0.25</option><option>0.5</option><option selected>1</option><option>2</option><option>5</option><option>10</option></select>x</label>
<label>Follow <select id="follow"><option value="">none</option></select></label>
<label>Vehicle <select id="vehicle"></select></label>
<input id="time-slider" type="range" min="0" max="1" step="any" value="0" aria-label="Replay time">
</div>
<div id="readout"></div>
<div id="legend"></div>
</div>
<div id="plots-pane">
<div id="picker"><label>Plot a recorded variable <select id="variable-picker"></select></label> <button id="add-plot" type="button">Add</button></div>
<div id="plots"></div>
</div>
</main>
"#;

impl Page {
    /// The page as one HTML document, and what its flights' messages say (also shown in it).
    pub fn html(&self) -> (String, Vec<String>) {
        let (data, messages) = data_json(self);
        let mut out = String::with_capacity(data.len() + assets::THREE.len() + assets::UPLOT.len() + 65536);
        out.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
        out.push_str("<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n");
        let _ = writeln!(out, "<title>{}</title>", encode::html(&self.title));
        let _ = writeln!(out, "<style>\n{}\n</style>\n<style>\n{}\n</style>", assets::UPLOT_CSS, assets::PAGE_CSS);
        out.push_str("</head>\n<body>\n<noscript>This page needs JavaScript to show its flights.</noscript>\n");
        out.push_str(SKELETON);
        out.push_str("<footer><details><summary>Licences of the libraries in this page</summary>\n");
        for (name, version, licence) in assets::LIBRARIES {
            let _ = writeln!(out, "<h3>{name} {version}</h3>\n<pre>{}</pre>", encode::html(licence));
        }
        out.push_str("</details></footer>\n");
        let _ = writeln!(out, "<script type=\"application/json\" id=\"quadfmi-data\">{data}</script>");
        for script in
            [assets::THREE, assets::UPLOT, assets::DATA_JS, assets::REPLAY_JS, assets::PLOTS_JS, assets::PAGE_JS]
        {
            let _ = writeln!(out, "<script>\n{script}\n</script>");
        }
        out.push_str("</body>\n</html>\n");
        (out, messages)
    }
}

/// The page of one flight.
pub fn flight_page(title: &str, table: Table, vehicles: Vec<VehicleInfo>) -> Page {
    Page { title: title.into(), flights: vec![Flight { name: String::new(), table, vehicles }], ..Page::default() }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn decode_base64(text: &str) -> Vec<u8> {
        let value = |c: u8| match c {
            b'A'..=b'Z' => c - b'A',
            b'a'..=b'z' => c - b'a' + 26,
            b'0'..=b'9' => c - b'0' + 52,
            b'+' => 62,
            _ => 63,
        };
        let mut out = Vec::new();
        for chunk in text.as_bytes().chunks(4) {
            let n = chunk.iter().filter(|&&c| c != b'=').fold(0u32, |n, &c| n << 6 | u32::from(value(c)));
            let valid = chunk.iter().filter(|&&c| c != b'=').count();
            let n = n << (6 * (4 - valid));
            out.extend_from_slice(&n.to_be_bytes()[1..valid]);
        }
        out
    }

    fn flight_table() -> Table {
        let names = ["time", "plant.x[1]", "plant.x[2]", "plant.x[3]", "plant.rotor_thrust[1]", "ctrl.Psi"];
        let rows: Vec<Vec<f64>> = (0..5)
            .map(|i| {
                let t = f64::from(i) * 0.1;
                vec![t, t.sin(), 0.1 + t, -1.0 - t * t, 3.7 + 1e-13 * t, if i == 3 { f64::NAN } else { 1.0 / 3.0 }]
            })
            .collect();
        Table::from_rows(names.map(String::from).to_vec(), &rows)
    }

    /// The base64 strings of the data element's `columns`, in order.
    fn embedded_columns(html: &str) -> Vec<Vec<f64>> {
        let start = html.find("\"columns\":[").unwrap() + "\"columns\":[".len();
        let end = start + html[start..].find(']').unwrap();
        html[start..end]
            .split(',')
            .map(|s| {
                decode_base64(s.trim_matches('"'))
                    .chunks(8)
                    .map(|b| f64::from_le_bytes(b.try_into().unwrap()))
                    .collect()
            })
            .collect()
    }

    #[test]
    fn the_data_in_the_page_are_the_recorded_values_bit_for_bit() {
        let table = flight_table();
        let (html, messages) = flight_page("run", table.clone(), vec![]).html();
        let embedded = embedded_columns(&html);
        assert_eq!(embedded.len(), table.columns.len());
        for (got, want) in embedded.iter().zip(&table.columns) {
            let bits = |c: &[f64]| c.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(got), bits(want));
        }
        assert!(html
            .contains(r#""names":["time","plant.x[1]","plant.x[2]","plant.x[3]","plant.rotor_thrust[1]","ctrl.Psi"]"#));
        assert!(html.contains(r#""position":[1,2,3]"#), "the vehicle's columns are named");
        assert_eq!(messages.len(), 1, "{messages:?}");
        assert!(
            messages[0].contains("1 of 5 rows") && messages[0].contains("t = 0.30000000000000004 s"),
            "{messages:?}"
        );
        assert!(messages[0].contains("ctrl.Psi"), "{messages:?}");
    }

    #[test]
    fn the_libraries_and_scripts_are_inline_and_nothing_loads_from_outside() {
        let (html, _) = flight_page("run", flight_table(), vec![]).html();
        for asset in
            [assets::THREE, assets::UPLOT, assets::UPLOT_CSS, assets::PAGE_JS, assets::REPLAY_JS, assets::PLOTS_JS]
        {
            assert!(html.contains(asset), "an asset is not inlined");
        }
        for (_, _, licence) in assets::LIBRARIES {
            assert!(html.contains(&encode::html(licence)), "a licence is missing");
        }
        // Every script and style is inline: no element of the page names a source.
        for attribute in ["src=", "href=", "@import", "url(http", "<link", "<iframe"] {
            let outside_libraries =
                [html.replace(assets::THREE, "").replace(assets::UPLOT, "").replace(assets::UPLOT_CSS, "")];
            assert!(!outside_libraries[0].contains(attribute), "the page has {attribute}");
        }
        for script in [assets::PAGE_JS, assets::REPLAY_JS, assets::PLOTS_JS, assets::DATA_JS] {
            assert!(!script.contains("http://") && !script.contains("https://"), "a script names a URL");
            assert!(!script.contains("fetch(") && !script.contains("XMLHttpRequest") && !script.contains("import("));
        }
        // The vendored libraries name URLs only as text (an XML namespace, uPlot's home page).
        let urls: Vec<&str> = html.match_indices("http").map(|(i, _)| &html[i..(i + 40).min(html.len())]).collect();
        assert!(
            urls.iter().all(|u| u.starts_with("http://www.w3.org/") || u.starts_with("https://github.com/leeoniya")),
            "{urls:?}"
        );
        // A title cannot break out of its element.
        let (html, _) = flight_page("a</title><script>", flight_table(), vec![]).html();
        assert!(html.contains("<title>a&lt;/title&gt;&lt;script&gt;</title>"));
    }

    #[test]
    fn a_single_row_and_no_position_give_messages() {
        let single = Table::from_rows(
            ["time", "plant.x[1]", "plant.x[2]", "plant.x[3]"].map(String::from).to_vec(),
            &[vec![0.5, 1.0, 2.0, -3.0]],
        );
        let (_, messages) = flight_page("one", single, vec![]).html();
        assert_eq!(
            messages,
            ["one row was recorded (t = 0.5 s): the replay shows that instant only and the plots a single point"]
        );
        let no_position =
            Table::from_rows(["time", "ball.h", "ball.v"].map(String::from).to_vec(), &vec![vec![0.0, 1.0, 0.0]; 2]);
        let (html, messages) = flight_page("ball", no_position, vec![]).html();
        assert_eq!(messages.len(), 1);
        assert!(messages[0].starts_with("no position columns") && messages[0].contains("none of the 2 columns"));
        assert!(html.contains("\"messages\":[\"no position columns"));
    }
}
