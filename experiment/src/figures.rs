//! The thesis' figures for one run, as SVG drawn by plotters (no system fonts needed: the
//! SVG carries text elements): the 3D path and its three projections against the desired
//! path, x/y/z against time, the position errors, roll/pitch/yaw with their commands, Ψ, the
//! four rotor thrusts and the U1..U4 rearrangement. As in the thesis, the desired path is red
//! and the flown one blue.

use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::error::{ExperimentError, Result};
use crate::flight::Flight;
use nalgebra::{Vector3, Vector4};

/// One curve of a panel.
struct Curve<'a> {
    label: &'a str,
    values: Vec<f64>,
    color: RGBColor,
}

/// One panel: a title, the vertical axis' label and curves against time.
struct Panel<'a> {
    title: String,
    unit: &'a str,
    curves: Vec<Curve<'a>>,
}

const FLOWN: RGBColor = RGBColor(31, 90, 200);
const DESIRED: RGBColor = RGBColor(210, 40, 40);

fn figure_error(path: &Path, e: impl std::fmt::Display) -> ExperimentError {
    ExperimentError::Figure { path: path.to_path_buf(), message: e.to_string() }
}

/// Range of the finite values with a margin; a flat signal gets a unit-wide band.
fn padded_range<'a>(series: impl Iterator<Item = &'a f64>) -> (f64, f64) {
    let (lo, hi) = series
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(*v), hi.max(*v)));
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    let span = hi - lo;
    let pad = if span > 1e-9 { 0.05 * span } else { 0.5 * lo.abs().max(1.0) };
    (lo - pad, hi + pad)
}

fn draw_panel(area: &DrawingArea<SVGBackend, Shift>, t: &[f64], panel: &Panel, path: &Path) -> Result<()> {
    let err = |e| figure_error(path, e);
    let (t0, t1) = (t.first().copied().unwrap_or(0.0), t.last().copied().unwrap_or(1.0).max(1e-9));
    let (lo, hi) = padded_range(panel.curves.iter().flat_map(|c| c.values.iter()));
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, ("sans-serif", 16))
        .margin(8)
        // Room for the half of the last time label that lies right of the axis' end.
        .margin_right(24)
        .x_label_area_size(32)
        .y_label_area_size(56)
        .build_cartesian_2d(t0..t1, lo..hi)
        .map_err(err)?;
    chart.configure_mesh().x_desc("t (s)").y_desc(panel.unit).light_line_style(WHITE).draw().map_err(err)?;
    for c in &panel.curves {
        let color = c.color;
        chart
            .draw_series(LineSeries::new(
                t.iter().copied().zip(c.values.iter().copied()).filter(|(_, v)| v.is_finite()),
                color.stroke_width(1),
            ))
            .map_err(err)?
            .label(c.label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2)));
    }
    if panel.curves.len() > 1 {
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()
            .map_err(err)?;
    }
    Ok(())
}

/// Draws panels in a grid of `rows` x `cols` into an SVG file.
fn panels(path: &Path, t: &[f64], grid: (usize, usize), panels: &[Panel]) -> Result<()> {
    let size = (560 * grid.1 as u32, 260 * grid.0 as u32);
    let root = SVGBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(|e| figure_error(path, e))?;
    for (area, panel) in root.split_evenly(grid).iter().zip(panels) {
        draw_panel(area, t, panel, path)?;
    }
    root.present().map_err(|e| figure_error(path, e))
}

fn degrees(v: &[f64]) -> Vec<f64> {
    v.iter().map(|r| r.to_degrees()).collect()
}

fn altitude(z: &[f64]) -> Vec<f64> {
    z.iter().map(|z| -z).collect()
}

/// The 3D path (x, y, altitude = −z) and its projections on the x–y, x–altitude and
/// y–altitude planes.
fn path_figure(path: &Path, f: &Flight) -> Result<()> {
    let err = |e| figure_error(path, e);
    let root = SVGBackend::new(path, (1120, 900)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let areas = root.split_evenly((2, 2));
    let (h, hd) = (altitude(&f.x[2]), altitude(&f.xd[2]));
    let rx = padded_range(f.x[0].iter().chain(&f.xd[0]));
    let ry = padded_range(f.x[1].iter().chain(&f.xd[1]));
    let rh = padded_range(h.iter().chain(&hd));
    {
        let mut chart = ChartBuilder::on(&areas[0])
            .caption("3D path (altitude = -z)", ("sans-serif", 16))
            .margin(10)
            .build_cartesian_3d(rx.0..rx.1, rh.0..rh.1, ry.0..ry.1)
            .map_err(err)?;
        chart.with_projection(|mut p| {
            p.yaw = 0.7;
            p.pitch = 0.35;
            p.scale = 0.85;
            p.into_matrix()
        });
        chart.configure_axes().draw().map_err(err)?;
        for (xs, hs, ys, color, label) in
            [(&f.xd[0], &hd, &f.xd[1], DESIRED, "desired"), (&f.x[0], &h, &f.x[1], FLOWN, "flown")]
        {
            let points = (0..xs.len())
                .map(|k| (xs[k], hs[k], ys[k]))
                .filter(|(a, b, c)| a.is_finite() && b.is_finite() && c.is_finite());
            chart
                .draw_series(LineSeries::new(points, color.stroke_width(1)))
                .map_err(err)?
                .label(label)
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2)));
        }
        chart.configure_series_labels().border_style(BLACK).background_style(WHITE.mix(0.85)).draw().map_err(err)?;
    }
    let projections = [
        ("x-y plane", "x (m)", "y (m)", &f.x[0], &f.x[1], &f.xd[0], &f.xd[1], rx, ry),
        ("x-altitude plane", "x (m)", "altitude (m)", &f.x[0], &h, &f.xd[0], &hd, rx, rh),
        ("y-altitude plane", "y (m)", "altitude (m)", &f.x[1], &h, &f.xd[1], &hd, ry, rh),
    ];
    for (area, (title, xl, yl, a, b, ad, bd, ra, rb)) in areas[1..].iter().zip(projections) {
        let mut chart = ChartBuilder::on(area)
            .caption(title, ("sans-serif", 16))
            .margin(10)
            .x_label_area_size(32)
            .y_label_area_size(56)
            .build_cartesian_2d(ra.0..ra.1, rb.0..rb.1)
            .map_err(err)?;
        chart.configure_mesh().x_desc(xl).y_desc(yl).light_line_style(WHITE).draw().map_err(err)?;
        for (u, v, color) in [(ad, bd, DESIRED), (a, b, FLOWN)] {
            let points = u.iter().copied().zip(v.iter().copied()).filter(|(p, q)| p.is_finite() && q.is_finite());
            chart.draw_series(LineSeries::new(points, color.stroke_width(1))).map_err(err)?;
        }
    }
    root.present().map_err(err)
}

/// The tracking figures of a flight along a planned path, `<run>_path.svg` and
/// `<run>_error.svg` (the three axes' errors and the error's norm): (title, file) pairs.
pub fn write_tracking_figures(dir: &Path, run: &str, flight: &Flight) -> Result<Vec<(&'static str, PathBuf)>> {
    let file = dir.join(format!("{run}_path.svg"));
    path_figure(&file, flight)?;
    let mut out = vec![("3D path and projections", file)];
    let file = dir.join(format!("{run}_error.svg"));
    let e = flight.errors();
    let norm: Vec<f64> = (0..flight.t.len()).map(|k| (0..3).map(|i| e[i][k].powi(2)).sum::<f64>().sqrt()).collect();
    let mut curves: Vec<Panel> = ["x", "y", "z"]
        .iter()
        .zip(e)
        .map(|(axis, values)| Panel {
            title: format!("{axis} - {axis}d"),
            unit: "m",
            curves: vec![Curve { label: "error", values, color: FLOWN }],
        })
        .collect();
    curves.push(Panel {
        title: "position error |x - xd|".into(),
        unit: "m",
        curves: vec![Curve { label: "|e|", values: norm, color: FLOWN }],
    });
    panels(&file, &flight.t, (2, 2), &curves)?;
    out.push(("Tracking error", file));
    Ok(out)
}

/// Writes the run's figures into `dir` as `<run>_<figure>.svg` and returns (title, file) pairs
/// in report order.
pub fn write_figures(dir: &Path, run: &str, flight: &Flight) -> Result<Vec<(&'static str, PathBuf)>> {
    let f = flight;
    let t = &f.t;
    let name = |what: &str| dir.join(format!("{run}_{what}.svg"));
    let mut out = Vec::new();

    let file = name("path");
    path_figure(&file, f)?;
    out.push(("3D path and projections", file));

    let axes = ["x", "y", "z"];
    let file = name("position");
    let position: Vec<Panel> = (0..3)
        .map(|i| Panel {
            title: format!("{} position", axes[i]),
            unit: "m",
            curves: vec![
                Curve { label: "desired", values: f.xd[i].clone(), color: DESIRED },
                Curve { label: "flown", values: f.x[i].clone(), color: FLOWN },
            ],
        })
        .collect();
    panels(&file, t, (3, 1), &position)?;
    out.push(("Position against time", file));

    let file = name("errors");
    let e = f.errors();
    let errors: Vec<Panel> = (0..3)
        .map(|i| Panel {
            title: format!("{0} position error {0} - {0}d", axes[i]),
            unit: "m",
            curves: vec![Curve { label: "error", values: e[i].clone(), color: FLOWN }],
        })
        .collect();
    panels(&file, t, (3, 1), &errors)?;
    out.push(("Position errors", file));

    let file = name("attitude");
    let angles = ["roll", "pitch", "yaw"];
    let attitude: Vec<Panel> = (0..3)
        .map(|i| Panel {
            title: format!("{} and its command", angles[i]),
            unit: "deg",
            curves: vec![
                Curve { label: "command", values: degrees(&f.rpy_cmd[i]), color: DESIRED },
                Curve { label: "flown", values: degrees(&f.rpy[i]), color: FLOWN },
            ],
        })
        .collect();
    panels(&file, t, (3, 1), &attitude)?;
    out.push(("Roll, pitch, yaw and their commands", file));

    let file = name("psi");
    let psi = [Panel {
        title: "attitude error function Psi = 0.5 tr(I - Rc^T R)".into(),
        unit: "-",
        curves: vec![Curve { label: "Psi", values: f.psi.clone(), color: FLOWN }],
    }];
    panels(&file, t, (1, 1), &psi)?;
    out.push(("Attitude error function Psi", file));

    let file = name("thrusts");
    let thrusts: Vec<Panel> = (0..4)
        .map(|i| Panel {
            title: format!("rotor {} thrust", i + 1),
            unit: "N",
            curves: vec![Curve { label: "T", values: f.thrust[i].clone(), color: FLOWN }],
        })
        .collect();
    panels(&file, t, (2, 2), &thrusts)?;
    out.push(("Rotor thrusts", file));

    let file = name("u_terms");
    let names = ["U1 = T1+T2+T3+T4", "U2 = T4-T2", "U3 = T3-T1", "U4 = T1-T2+T3-T4"];
    let u = f.u_terms();
    let u_panels: Vec<Panel> = (0..4)
        .map(|i| Panel {
            title: names[i].into(),
            unit: "N",
            curves: vec![Curve { label: "U", values: u[i].clone(), color: FLOWN }],
        })
        .collect();
    panels(&file, t, (2, 2), &u_panels)?;
    out.push(("Rearrangement of thrusts U1..U4", file));
    Ok(out)
}

/// One recorded sample of a recovery, for the figure.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// Time, s.
    pub t: f64,
    /// Ψ.
    pub psi: f64,
    /// Position, m.
    pub x: Vector3<f64>,
    /// Velocity, m/s.
    pub v: Vector3<f64>,
    /// Rotor speeds, rad/s.
    pub rotor_speed: Vector4<f64>,
}

/// The recovery figure: Ψ, the height (−z) and the four rotor speeds (rpm) against time,
/// written to `path`.
pub fn write_recovery_figure(path: &Path, samples: &[Sample]) -> Result<()> {
    let t: Vec<f64> = samples.iter().map(|s| s.t).collect();
    let rpm = 60.0 / (2.0 * std::f64::consts::PI);
    let rotor_colors = [FLOWN, DESIRED, RGBColor(40, 160, 60), RGBColor(120, 60, 170)];
    let rotor_names = ["rotor 1", "rotor 2", "rotor 3", "rotor 4"];
    let figure = [
        Panel {
            title: "attitude error function Psi = 0.5 tr(I - Rc^T R)".into(),
            unit: "Psi",
            curves: vec![Curve { label: "Psi", values: samples.iter().map(|s| s.psi).collect(), color: FLOWN }],
        },
        Panel {
            title: "height -z".into(),
            unit: "m",
            curves: vec![Curve { label: "height", values: samples.iter().map(|s| -s.x.z).collect(), color: FLOWN }],
        },
        Panel {
            title: "rotor speeds".into(),
            unit: "rpm",
            curves: (0..4)
                .map(|i| Curve {
                    label: rotor_names[i],
                    values: samples.iter().map(|s| s.rotor_speed[i] * rpm).collect(),
                    color: rotor_colors[i],
                })
                .collect(),
        },
    ];
    panels(path, &t, (3, 1), &figure)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn figures_are_svg_files_with_the_curves() {
        let n = 200;
        let t: Vec<f64> = (0..n).map(|k| k as f64 * 0.05).collect();
        let s: Vec<f64> = t.iter().map(|t| t.sin()).collect();
        let c: Vec<f64> = t.iter().map(|t| t.cos()).collect();
        let flight = Flight {
            t: t.clone(),
            x: [s.clone(), c.clone(), t.iter().map(|t| -0.1 * t).collect()],
            xd: [c.clone(), s.clone(), t.iter().map(|t| -0.1 * t).collect()],
            rpy: [s.clone(), c.clone(), s.clone()],
            rpy_cmd: [c.clone(), s.clone(), c.clone()],
            psi: s.iter().map(|v| v * v).collect(),
            thrust: [s.clone(), c.clone(), s.clone(), vec![f64::NAN; n]],
        };
        let dir = std::env::temp_dir().join(format!("experiment-figures-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("dir");
        let files = write_figures(&dir, "demo", &flight).expect("figures");
        assert_eq!(files.len(), 7);
        for (_, f) in &files {
            let text = std::fs::read_to_string(f).expect("svg");
            assert!(text.starts_with("<svg") && text.contains("<polyline"), "{}", f.display());
        }
        let attitude = std::fs::read_to_string(dir.join("demo_attitude.svg")).expect("svg");
        assert!(attitude.contains("command") && attitude.contains("roll and its command"));
        let _ = std::fs::remove_dir_all(&dir);
    }
}
