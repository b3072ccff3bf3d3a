//! `quadfmi-fmu-package`: builds the project's FMU crates in release mode and packs each as an
//! FMI 2.0 archive, an FMI 3.0 archive with arrays and an FMI 3.0 archive with one scalar per
//! element (for FMI 3.0 importers without array support).
//!
//! The modelDescription.xml of each archive is taken from the very library it packs
//! (through the `fmi_export_model_description` symbol every FMU crate exports), so the
//! description and the binary cannot disagree.
#![deny(missing_docs)]

mod archive;
mod cargo;
mod description;
mod error;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Parser;

use error::PackageError;

/// The FMU crates, built together and packed one by one.
const FMU_CRATES: [&str; 4] =
    ["quadfmi-fmu-plant", "quadfmi-fmu-geometric", "quadfmi-fmu-pid", "quadfmi-fmu-reference"];

/// Builds the FMUs (release profile) and writes `<ModelName>-fmi2.fmu`, `<ModelName>-fmi3.fmu`
/// (FMI 3.0 arrays) and `<ModelName>-fmi3-scalar.fmu` (FMI 3.0, one scalar variable per element,
/// for importers without array support) for each into the output folder.
#[derive(Parser, Debug)]
#[command(version, about, long_about)]
struct Args {
    /// Output folder [default: `dist/` at the workspace root].
    #[arg(long)]
    out: Option<PathBuf>,
    /// Pack the libraries already in the target directory instead of building them first.
    #[arg(long)]
    no_build: bool,
    /// Link the libraries against this glibc version's symbols (e.g. 2.17, for manylinux2014)
    /// with `cargo zigbuild`, so that they load on older Linux distributions too.
    #[arg(long, value_parser = cargo::Glibc::parse)]
    glibc: Option<cargo::Glibc>,
}

fn run(args: Args) -> Result<(), PackageError> {
    let layout = cargo::Layout::from_metadata()?;
    if !args.no_build {
        cargo::build_release(&FMU_CRATES, args.glibc.as_ref())?;
    }
    let out = args.out.unwrap_or_else(|| layout.workspace_root.join("dist"));
    std::fs::create_dir_all(&out).map_err(|source| PackageError::Io {
        action: "creating",
        path: out.clone(),
        source,
    })?;
    for name in FMU_CRATES {
        let library = layout.release_library(name, args.glibc.as_ref());
        let descriptions = description::from_library(&library)?;
        for fmu in archive::write_all(&library, &descriptions, &out)? {
            println!("wrote {}", fmu.display());
        }
    }
    Ok(())
}

fn main() -> ExitCode {
    match run(Args::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("quadfmi-fmu-package: {message}");
            ExitCode::FAILURE
        }
    }
}
