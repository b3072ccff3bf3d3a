//! `quadfmi view`: a results CSV as one self-contained HTML page (3D replay and plots, see
//! `quadfmi-viewer`). What the columns cannot tell of a vehicle (rotor layout, arm length, rotor
//! limits, which reference is its desired path) comes from the system file when one is given,
//! else from the plant's defaults.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use quadfmi_experiment::report_page::viewer_layout;
use quadfmi_quadrotor::vehicle::{Layout, Vehicle};
use quadfmi_viewer::{flight_page, read_csv, Table, VehicleInfo};

use super::CommandResult;

/// Arguments of `quadfmi view`.
#[derive(clap::Args)]
#[command(after_help = "\
Examples:
  quadfmi view geometric_sr.csv -o flight.html
  quadfmi view geometric_sr.csv --system scenarios/geometric_sr.toml -o flight.html")]
pub struct Args {
    /// The results file (CSV, as `quadfmi run` writes it).
    result: PathBuf,
    /// The system file (TOML) of the run: rotor layout, arm length and rotor limits of each
    /// plant (its start values, with its parameter files), and which reference each one follows.
    #[arg(long, value_name = "SYSTEM.toml")]
    system: Option<PathBuf>,
    /// The page to write (default: the results file with the extension .html).
    #[arg(short, long, value_name = "FILE.html")]
    output: Option<PathBuf>,
}

/// Runs the command.
pub fn run(args: &Args) -> CommandResult {
    let output = args.output.clone().unwrap_or_else(|| args.result.with_extension("html"));
    if output == args.result {
        return Err(
            format!("{}: the page would replace the results file; name another with -o", output.display()).into()
        );
    }
    write_view(&args.result, args.system.as_deref(), &output)?;
    Ok(ExitCode::SUCCESS)
}

/// Writes the page of the results at `result` to `output`, printing what its messages say.
pub fn write_view(result: &Path, system: Option<&Path>, output: &Path) -> Result<(), Box<dyn std::error::Error>> {
    let table = read_csv(result)?;
    let infos = vehicle_infos(&table, system)?;
    let title = result.file_name().map_or_else(|| result.display().to_string(), |n| n.to_string_lossy().into_owned());
    let (html, messages) = flight_page(&title, table, infos).html();
    for message in &messages {
        eprintln!("warning: {}: {message}", result.display());
    }
    std::fs::write(output, &html).map_err(|e| format!("{}: cannot write: {e}", output.display()))?;
    eprintln!("view: {} ({:.1} MB)", output.display(), html.len() as f64 / 1e6);
    Ok(())
}

/// What is known of each vehicle of `table` (each instance with `x[1]`): the system file's
/// start values (with its parameter files) over the plant's defaults.
pub fn vehicle_infos(table: &Table, system: Option<&Path>) -> Result<Vec<VehicleInfo>, String> {
    let (system, starts) = match system {
        Some(path) => {
            let text = std::fs::read_to_string(path).map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
            let value: toml::Table = text.parse().map_err(|e| format!("{}: {e}", path.display()))?;
            let starts = start_values(path, &value);
            (Some(value), starts)
        }
        None => (None, BTreeMap::new()),
    };
    let defaults = Vehicle::default();
    let instances = table.names.iter().filter_map(|n| n.strip_suffix(".x[1]"));
    Ok(instances
        .map(|instance| {
            let start = starts.get(instance).cloned().unwrap_or_default();
            let number = |name: &str, default: f64| {
                start
                    .get(name)
                    .and_then(|v| v.as_float().or_else(|| v.as_integer().map(|i| i as f64)))
                    .unwrap_or(default)
            };
            let layout = match start.get("layout").and_then(toml::Value::as_integer) {
                // A code the plant would refuse is drawn as the plus layout.
                Some(code) => i32::try_from(code)
                    .ok()
                    .and_then(Layout::from_code)
                    .map_or(quadfmi_viewer::Layout::Plus, viewer_layout),
                None => viewer_layout(defaults.layout),
            };
            let c_t = number("cT", defaults.c_t);
            let (w_min, w_max) = (number("w_min", defaults.w_min), number("w_max", defaults.w_max));
            VehicleInfo {
                instance: instance.to_string(),
                layout,
                arm: number("d", defaults.arm),
                thrust_range: Some((c_t * w_min * w_min, c_t * w_max * w_max)),
                desired: system.as_ref().and_then(|s| desired_instance(s, instance)),
            }
        })
        .collect())
}

/// Each instance's start values in the system file `path` (read as `file`): its `start` table,
/// and, when an instance names parameter files, those files under it, read through the system
/// (which needs the FMUs, for the units of the files' values). Without the FMUs at hand, the
/// start tables alone, with a warning.
fn start_values(path: &Path, file: &toml::Table) -> BTreeMap<String, BTreeMap<String, toml::Value>> {
    let instances = file.get("instances").and_then(toml::Value::as_table).cloned().unwrap_or_default();
    let tables = || {
        let start = |i: &toml::Value| i.get("start").and_then(toml::Value::as_table).cloned().unwrap_or_default();
        instances.iter().map(|(name, i)| (name.clone(), start(i).into_iter().collect())).collect()
    };
    if !instances.values().any(|i| i.get("parameters").is_some()) {
        return tables();
    }
    match quadfmi_system::System::load(path) {
        Ok(system) => instances.keys().filter_map(|name| Some((name.clone(), system.start_values(name)?))).collect(),
        Err(e) => {
            eprintln!("warning: {e}; the vehicles are drawn from the start tables alone, without the parameter files");
            tables()
        }
    }
}

/// The instance whose `xd` feeds the controller that reads `plant`'s position, from the
/// system's connections (`[plant.x_meas, ctrl.x]` and `[ref.xd, ctrl.xd]`).
fn desired_instance(system: &toml::Table, plant: &str) -> Option<String> {
    let connections: Vec<(String, String)> = system
        .get("connections")?
        .as_array()?
        .iter()
        .filter_map(|c| {
            let pair = c.as_array()?;
            Some((pair.first()?.as_str()?.to_string(), pair.get(1)?.as_str()?.to_string()))
        })
        .collect();
    let instance = |path: &str| path.split_once('.').map(|(i, v)| (i.to_string(), v.to_string()));
    let controller = connections.iter().find_map(|(from, to)| {
        let (source, variable) = instance(from)?;
        let (sink, input) = instance(to)?;
        (source == plant && (variable == "x" || variable == "x_meas") && input == "x").then_some(sink)
    })?;
    connections.iter().find_map(|(from, to)| {
        let (source, variable) = instance(from)?;
        let (sink, input) = instance(to)?;
        (sink == controller && variable == "xd" && input == "xd").then_some(source)
    })
}
