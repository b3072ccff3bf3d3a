//! The report folder: `README.md` (the template `report-template.md` filled in, with the
//! analysis notes of `analysis.md`), `table52.md` and `table52.csv`, one CSV of signals and
//! the SVG figures per run, and optionally the answers to the open questions with the notes of
//! `questions-notes.md`; the recovery runs' table, figure and signals of the two flips; the
//! minimum-snap flights' table and tracking figures; beside
//! them `index.html`, the table and each run's 3D replay and plots, the recovery runs (table,
//! figure, each flip as a flight) and the open questions' tables, in one page that opens offline.

use std::path::{Path, PathBuf};

use crate::error::{ExperimentError, Result};
use crate::figures::write_figures;
use crate::flight::Flight;
use crate::minsnap::PathFlight;
use crate::questions::{self, Answer};
use crate::reproduction::{shape, thesis_style_tv, Reproduction};
use crate::thesis::thesis_row;

/// The prose of the report, with `{{name}}` placeholders.
pub const TEMPLATE: &str = include_str!("../report-template.md");

/// The analysis notes: explanations of the cells that differ from the thesis, written after
/// measuring.
pub const ANALYSIS: &str = include_str!("../analysis.md");

/// Notes on the open questions, included when they were measured.
pub const QUESTION_NOTES: &str = include_str!("../questions-notes.md");

/// Signals are written every this many recorded samples (1 ms → 10 ms).
const SIGNAL_STRIDE: usize = 10;

/// What the report says about how it was made.
#[derive(Clone, Debug, PartialEq)]
pub struct ReportContext {
    /// The command line that made it.
    pub command: String,
    /// "2.0" or "3.0".
    pub fmi: String,
    /// Duration of each run, s.
    pub duration: f64,
}

/// Replaces each `{{key}}` in `template` by its value.
pub fn fill(template: &str, values: &[(&str, String)]) -> String {
    let mut out = template.to_string();
    for (key, value) in values {
        out = out.replace(&format!("{{{{{key}}}}}"), value);
    }
    out
}

fn write(path: &Path, text: &str) -> Result<()> {
    std::fs::write(path, text).map_err(|e| ExperimentError::io(path, e))
}

/// The signals of a run as CSV.
pub fn signals_csv(f: &Flight) -> String {
    let mut s = String::from(
        "time,x,y,z,xd,yd,zd,ex,ey,ez,roll,pitch,yaw,roll_cmd,pitch_cmd,yaw_cmd,Psi,T1,T2,T3,T4,U1,U2,U3,U4\n",
    );
    let e = f.errors();
    let u = f.u_terms();
    for k in 0..f.t.len() {
        let mut row: Vec<f64> = vec![f.t[k]];
        row.extend(f.x.iter().chain(&f.xd).chain(&e).chain(&f.rpy).chain(&f.rpy_cmd).map(|v| v[k]));
        row.push(f.psi[k]);
        row.extend(f.thrust.iter().chain(&u).map(|v| v[k]));
        let line: Vec<String> = row.iter().map(|v| v.to_string()).collect();
        s.push_str(&line.join(","));
        s.push('\n');
    }
    s
}

/// The signals file of the recovery run `name` (`roll 178 deg` -> `recovery_roll_178_deg_signals.csv`).
pub fn recovery_signals_file(name: &str) -> String {
    let slug: String = name.chars().map(|c| if c.is_ascii_alphanumeric() { c } else { '_' }).collect();
    format!("recovery_{slug}_signals.csv")
}

/// A recovery run's samples as CSV (quaternion w, x, y, z; rotor speeds w1..w4 in rad/s).
pub fn recovery_signals_csv(samples: &[crate::recovery::Recorded]) -> String {
    let mut s = String::from("time,x,y,z,vx,vy,vz,roll,pitch,yaw,qw,qx,qy,qz,Psi,w1,w2,w3,w4,T1,T2,T3,T4\n");
    for r in samples {
        let mut row = vec![r.t];
        row.extend(r.x.iter().chain(r.v.iter()).chain(r.rpy.iter()).chain(r.q.iter()));
        row.push(r.psi);
        row.extend(r.rotor_speed.iter().chain(r.rotor_thrust.iter()));
        let line: Vec<String> = row.iter().map(|v| v.to_string()).collect();
        s.push_str(&line.join(","));
        s.push('\n');
    }
    s
}

fn tv_table(rep: &Reproduction, duration: f64) -> String {
    let mut s = String::from("| run | rotor 1 ours | thesis | rotor 2 ours | thesis | rotor 3 ours | thesis | rotor 4 ours | thesis |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for (scenario, _, row) in &rep.runs {
        let ours = thesis_style_tv(row, duration);
        let thesis = thesis_row(scenario).tv;
        s.push_str(&format!("| {} |", scenario.label()));
        for i in 0..4 {
            s.push_str(&format!(" {:.4} | {:.4} |", ours[i], thesis[i]));
        }
        s.push('\n');
    }
    s
}

/// Writes the report into `dir` (created if needed) and returns the path of its README.md.
/// `paths` are the minimum-snap flights ([`crate::minsnap::fly_paths`]).
pub fn write_report(
    dir: &Path,
    rep: &Reproduction,
    paths: &[PathFlight],
    context: &ReportContext,
    answers: Option<&[Answer]>,
) -> Result<PathBuf> {
    std::fs::create_dir_all(dir).map_err(|e| ExperimentError::io(dir, e))?;
    let table = rep.comparison.to_markdown();
    write(&dir.join("table52.md"), &table)?;
    write(&dir.join("table52.csv"), &rep.comparison.to_csv())?;

    let mut figures = String::new();
    let mut signal_files = Vec::new();
    let mut viewed = Vec::new();
    for (scenario, flight, _) in &rep.runs {
        let light = flight.decimated(SIGNAL_STRIDE);
        viewed.push((scenario.label().to_string(), light.clone()));
        let csv = format!("{}_signals.csv", scenario.name);
        write(&dir.join(&csv), &signals_csv(&light))?;
        signal_files.push(format!("[{csv}]({csv})"));
        figures.push_str(&format!("### {}\n\n", scenario.label()));
        for (title, file) in write_figures(dir, scenario.name, &light)? {
            let name = file.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
            figures.push_str(&format!("**{title}** ([{name}]({name}))\n\n![{title}]({name})\n\n"));
        }
    }

    let rows: Vec<_> = rep.runs.iter().map(|(s, _, r)| (*s, *r)).collect();
    let shape_text: String = shape(&rows)
        .iter()
        .map(|c| format!("- {}: {}\n", c.claim, if c.holds { "holds" } else { "**does not hold**" }))
        .collect();
    let outliers = rep.comparison.outliers(2.0);
    let outlier_text = if outliers.is_empty() {
        "None.\n".to_string()
    } else {
        outliers
            .iter()
            .map(|o| {
                let ratio = o.cell.ratio().map(|r| format!("{r:.2}")).unwrap_or_default();
                format!(
                    "- {}, {}: ours {:.4}, thesis {:.4}, ratio {ratio}\n",
                    o.run.label(),
                    o.cell.index,
                    o.cell.ours,
                    o.cell.thesis.unwrap_or(f64::NAN)
                )
            })
            .collect()
    };
    let questions_text = match answers {
        Some(a) => format!("## The thesis' open questions, measured\n\n{}\n{}\n", questions::to_markdown(a), QUESTION_NOTES.trim()),
        None => "The open questions (reference trajectories, desired rates, noise levels) are measured by `quadfmi thesis --questions`.".to_string(),
    };
    let recovery = crate::recovery::report_section(dir, 100)?;
    let mut recovery_files = Vec::new();
    for (name, samples) in &recovery.flights {
        let csv = recovery_signals_file(name);
        write(&dir.join(&csv), &recovery_signals_csv(samples))?;
        recovery_files.push(format!("[{csv}]({csv})"));
    }
    let recovery_markdown = format!(
        "{}\nSignals of the flips at the controller's samples: {}.\n",
        recovery.markdown,
        recovery_files.join(", ")
    );
    let minsnap = crate::minsnap::report_section(dir, paths, SIGNAL_STRIDE)?;
    let readme = fill(
        TEMPLATE,
        &[
            ("command", context.command.clone()),
            ("fmi", context.fmi.clone()),
            ("duration", format!("{}", context.duration)),
            ("wall_time", format!("{:.2} s", rep.wall_time.as_secs_f64())),
            ("table", table),
            ("signal_files", signal_files.join(", ")),
            ("shape", shape_text),
            ("tv_thesis_style", tv_table(rep, context.duration)),
            ("outliers", outlier_text),
            ("analysis", ANALYSIS.trim().to_string()),
            ("questions", questions_text),
            ("recovery", recovery_markdown),
            ("minsnap", minsnap),
            ("figures", figures),
        ],
    );
    let path = dir.join("README.md");
    write(&path, &readme)?;
    let intro = format!(
        "<p>Made by <code>{}</code>, FMI {}, {} s runs; the signals every {SIGNAL_STRIDE}th recorded sample, as \
         recorded. The Markdown report with its figures is README.md beside this page.</p>",
        context.command.replace('&', "&amp;").replace('<', "&lt;"),
        context.fmi,
        context.duration
    );
    let runs: Vec<(String, &Flight)> = viewed.iter().map(|(label, f)| (label.clone(), f)).collect();
    let figure_svg = match &recovery.figure {
        Some((_, file)) => {
            let path = dir.join(file);
            Some(std::fs::read_to_string(&path).map_err(|e| ExperimentError::io(&path, e))?)
        }
        None => None,
    };
    let extras = crate::report_page::Extras { recovery: Some((&recovery, figure_svg)), answers };
    let page =
        crate::report_page::index_page("Thesis reproduction: Table 5.2", &intro, &rep.comparison, &runs, &extras);
    write(&dir.join("index.html"), &page.html().0)?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_template_has_every_placeholder_filled() {
        let keys = [
            "command",
            "fmi",
            "duration",
            "wall_time",
            "table",
            "signal_files",
            "shape",
            "tv_thesis_style",
            "outliers",
            "analysis",
            "questions",
            "recovery",
            "minsnap",
            "figures",
        ];
        let values: Vec<(&str, String)> = keys.iter().map(|k| (*k, format!("<{k}>"))).collect();
        let text = fill(TEMPLATE, &values);
        assert!(!text.contains("{{"), "unfilled placeholder");
        for k in keys {
            assert!(text.contains(&format!("<{k}>")), "template lacks {{{{{k}}}}}");
        }
    }

    #[test]
    fn signals_csv_has_one_line_per_sample_and_the_u_terms() {
        let z = vec![0.0, 0.0];
        let f = Flight {
            t: vec![0.0, 1.0],
            x: [vec![1.0, 2.0], z.clone(), z.clone()],
            xd: [z.clone(), z.clone(), z.clone()],
            rpy: [z.clone(), z.clone(), z.clone()],
            rpy_cmd: [z.clone(), z.clone(), z.clone()],
            psi: z.clone(),
            thrust: [vec![1.0, 1.0], vec![2.0, 2.0], vec![3.0, 3.0], vec![4.0, 4.0]],
        };
        let csv = signals_csv(&f);
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), 3);
        let header: Vec<&str> = lines[0].split(',').collect();
        let last: Vec<&str> = lines[2].split(',').collect();
        assert_eq!(header.len(), last.len());
        let at = |name: &str| last[header.iter().position(|h| *h == name).expect(name)];
        assert_eq!((at("ex"), at("U1"), at("U2"), at("U3"), at("U4")), ("2", "10", "2", "2", "-2"));
    }
}
