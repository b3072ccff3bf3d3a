//! A figure per metric and factor: the metric of every ok case against the factor's value,
//! as SVG (plotters; no fonts needed). Text factors (the system) are drawn at their level's
//! position. At most [`POINTS`] cases are drawn, the first by case number.

use std::path::{Path, PathBuf};

use plotters::prelude::*;
use quadfmi_fmi_import::variables::Value;
use quadfmi_fmi_import::{Error, ErrorKind, Result};

use crate::table::{Status, Table};

/// Cases drawn per figure at most, so that a million-case study still gives small files.
pub const POINTS: usize = 20_000;

/// A file name part from a column name: `plant.x[3]` → `plant.x_3_`.
fn file_part(name: &str) -> String {
    name.chars().map(|c| if c.is_ascii_alphanumeric() || c == '.' || c == '-' { c } else { '_' }).collect()
}

/// Range of finite values with a margin; a flat one gets a unit band.
fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) =
        values.filter(|v| v.is_finite()).fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| (l.min(v), h.max(v)));
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    let pad = if hi - lo > 1e-12 { 0.05 * (hi - lo) } else { 0.5 * lo.abs().max(1.0) };
    (lo - pad, hi + pad)
}

/// Writes `<metric>-vs-<factor>.svg` into `dir` for every metric and factor; returns the files.
pub fn write_all(table: &Table, dir: &Path) -> Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, "cannot create", e))?;
    let ok: Vec<_> = table.rows.iter().filter(|r| r.status == Status::Ok).take(POINTS).collect();
    let mut written = Vec::new();
    for (f, (factor, _)) in table.columns.factors.iter().enumerate() {
        // Text levels are placed at their index among the distinct levels, in case order.
        let mut levels: Vec<String> = Vec::new();
        let x_of = |v: &Value, levels: &mut Vec<String>| match v {
            Value::Str(s) => Some(match levels.iter().position(|l| l == s) {
                Some(k) => k as f64,
                None => {
                    levels.push(s.clone());
                    (levels.len() - 1) as f64
                }
            }),
            Value::Bool(b) => Some(*b as u8 as f64),
            other => other.as_f64(),
        };
        let xs: Vec<f64> =
            ok.iter().map(|r| r.parameters.get(f).and_then(|v| x_of(v, &mut levels)).unwrap_or(f64::NAN)).collect();
        for (m, metric) in table.columns.metrics.iter().enumerate() {
            let points: Vec<(f64, f64)> = xs
                .iter()
                .zip(&ok)
                .map(|(x, r)| (*x, r.metrics.get(m).copied().unwrap_or(f64::NAN)))
                .filter(|(x, y)| x.is_finite() && y.is_finite())
                .collect();
            let path = dir.join(format!("{}-vs-{}.svg", file_part(metric), file_part(factor)));
            draw(&path, factor, metric, &points, &levels)?;
            written.push(path);
        }
    }
    Ok(written)
}

fn draw(path: &Path, factor: &str, metric: &str, points: &[(f64, f64)], levels: &[String]) -> Result<()> {
    let err = |e: &dyn std::fmt::Display| Error::new(ErrorKind::Io, format!("figure {}: {e}", path.display()));
    let root = SVGBackend::new(path, (640, 420)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let (x0, x1) = range(points.iter().map(|p| p.0));
    let (y0, y1) = range(points.iter().map(|p| p.1));
    let mut chart = ChartBuilder::on(&root)
        .caption(format!("{metric} against {factor}"), ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(36)
        .y_label_area_size(64)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| err(&e))?;
    let label = |x: &f64| match levels.get(x.round() as usize) {
        Some(l) if (x - x.round()).abs() < 1e-9 => l.clone(),
        Some(_) => String::new(),
        None => format!("{x:.3}"),
    };
    let mut mesh = chart.configure_mesh();
    mesh.x_desc(factor).y_desc(metric).light_line_style(WHITE);
    if !levels.is_empty() {
        mesh.x_label_formatter(&label);
    }
    mesh.draw().map_err(|e| err(&e))?;
    let blue = RGBColor(31, 90, 200);
    chart.draw_series(points.iter().map(|p| Circle::new(*p, 2, blue.filled()))).map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))?;
    Ok(())
}
