//! `quadfmi fmus`: where the project's own FMUs are, and copies of them where a user asks.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use quadfmi_system::shipped;

use super::{print_out, CommandResult};

/// Arguments of `quadfmi fmus`.
#[derive(clap::Args)]
#[command(after_help = "\
Examples:
  quadfmi fmus                  the folder of the shipped FMUs and their files
  quadfmi fmus --out my-fmus    copies of every shipped FMU in my-fmus/

A system file names a shipped FMU without a path as fmu = \"quadfmi:QuadrotorPlant-fmi3.fmu\".")]
pub struct Args {
    /// Copy every shipped FMU into this folder (made if missing).
    #[arg(long, short)]
    out: Option<PathBuf>,
}

/// Runs the command.
pub fn run(args: &Args) -> CommandResult {
    let folders = shipped::fmu_folders();
    let Some((folder, files)) = folders.iter().find_map(|f| fmus_in(f).ok().filter(|l| !l.is_empty()).map(|l| (f, l)))
    else {
        // The resolver's message says where it looked and how to get FMUs.
        let why = shipped::resolve(&format!("{}QuadrotorPlant-fmi3.fmu", shipped::SCHEME))
            .and_then(Result::err)
            .unwrap_or_default();
        return Err(format!("no shipped FMUs: {why}").into());
    };
    let Some(out) = &args.out else {
        let mut text = format!("{}\n", folder.display());
        for file in &files {
            text.push_str(&format!("  {}\n", file.file_name().unwrap_or_default().to_string_lossy()));
        }
        print_out(&text)?;
        return Ok(ExitCode::SUCCESS);
    };
    std::fs::create_dir_all(out).map_err(|e| format!("cannot make the folder {}: {e}", out.display()))?;
    if same_folder(out, folder) {
        return Err(format!("{} is the folder of the shipped FMUs itself", out.display()).into());
    }
    for file in &files {
        let to = out.join(file.file_name().unwrap_or_default());
        std::fs::copy(file, &to).map_err(|e| format!("cannot copy {} to {}: {e}", file.display(), to.display()))?;
        println!("wrote {}", to.display());
    }
    Ok(ExitCode::SUCCESS)
}

/// The `.fmu` files of a folder, sorted.
fn fmus_in(folder: &Path) -> std::io::Result<Vec<PathBuf>> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(folder)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "fmu") && p.is_file())
        .collect();
    files.sort();
    Ok(files)
}

fn same_folder(a: &Path, b: &Path) -> bool {
    matches!((a.canonicalize(), b.canonicalize()), (Ok(a), Ok(b)) if a == b)
}
