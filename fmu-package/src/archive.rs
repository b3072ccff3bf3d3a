//! Writes the FMU archives: `modelDescription.xml` plus the binary under the platform folder
//! of each version (FMI 2.0 `binaries/linux64/`, FMI 3.0 `binaries/x86_64-linux/`),
//! deflate-compressed, with fixed timestamps so the same inputs give the same bytes. The two
//! FMI 3.0 archives (arrays, and one scalar per element) hold the same binary.

use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};

use zip::write::SimpleFileOptions;

use crate::description::Descriptions;
use crate::error::PackageError;

/// One archive of an FMU: a version and, for FMI 3.0, a flavour.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Flavour {
    /// FMI 2.0, one scalar per element.
    Fmi2,
    /// FMI 3.0, vectors and matrices as arrays.
    Fmi3,
    /// FMI 3.0, one scalar per element (for importers without arrays).
    Fmi3Scalar,
}

impl Flavour {
    /// Every archive written per FMU, in this order.
    pub const ALL: [Flavour; 3] = [Flavour::Fmi2, Flavour::Fmi3, Flavour::Fmi3Scalar];

    /// What follows the model name in the archive's file name.
    pub fn suffix(self) -> &'static str {
        match self {
            Flavour::Fmi2 => "fmi2",
            Flavour::Fmi3 => "fmi3",
            Flavour::Fmi3Scalar => "fmi3-scalar",
        }
    }
}

/// The archive entries of one flavour: (path inside the zip, contents).
pub fn entries<'a>(flavour: Flavour, descriptions: &'a Descriptions, binary: &'a [u8]) -> Vec<(String, &'a [u8])> {
    let (platform, xml) = match flavour {
        Flavour::Fmi2 => ("linux64", &descriptions.fmi2),
        Flavour::Fmi3 => ("x86_64-linux", &descriptions.fmi3),
        Flavour::Fmi3Scalar => ("x86_64-linux", &descriptions.fmi3_scalar),
    };
    vec![
        ("modelDescription.xml".to_string(), xml.as_bytes()),
        (format!("binaries/{platform}/{}.so", descriptions.model_identifier), binary),
    ]
}

fn write_zip(path: &Path, entries: &[(String, &[u8])]) -> Result<(), PackageError> {
    let zip_failed = |source| PackageError::Zip { path: path.to_path_buf(), source };
    let io_failed = |source| PackageError::Io { action: "writing", path: path.to_path_buf(), source };
    let file = File::create(path).map_err(io_failed)?;
    let mut zip = zip::ZipWriter::new(file);
    for (name, contents) in entries {
        let mode = if name.ends_with(".so") { 0o755 } else { 0o644 };
        let options = SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated)
            .last_modified_time(zip::DateTime::default())
            .unix_permissions(mode);
        zip.start_file(name.as_str(), options).map_err(zip_failed)?;
        zip.write_all(contents).map_err(io_failed)?;
    }
    zip.finish().map_err(zip_failed)?;
    Ok(())
}

/// Writes `<out>/<ModelName>-fmi2.fmu`, `<out>/<ModelName>-fmi3.fmu` and
/// `<out>/<ModelName>-fmi3-scalar.fmu`; returns their paths.
pub fn write_all(library: &Path, descriptions: &Descriptions, out: &Path) -> Result<Vec<PathBuf>, PackageError> {
    if !cfg!(all(target_os = "linux", target_arch = "x86_64")) {
        return Err(PackageError::Platform);
    }
    let binary = std::fs::read(library).map_err(|source| PackageError::Io {
        action: "reading",
        path: library.to_path_buf(),
        source,
    })?;
    let mut written = Vec::new();
    for flavour in Flavour::ALL {
        let path = out.join(format!("{}-{}.fmu", descriptions.model_name, flavour.suffix()));
        write_zip(&path, &entries(flavour, descriptions, &binary))?;
        written.push(path);
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Read;

    #[test]
    fn archives_hold_the_description_and_the_binary_deflated() {
        let xml = |v: &str| {
            format!("<fmiModelDescription fmiVersion=\"{v}\" modelName=\"Toy\"><CoSimulation modelIdentifier=\"toy_id\"/></fmiModelDescription>")
        };
        // The scalar flavour's text differs from the array one's, so a swap would show.
        let scalar = xml("3.0").replace("<CoSimulation", "<!-- scalars --><CoSimulation");
        let descriptions = Descriptions::new(xml("2.0"), xml("3.0"), scalar.clone()).unwrap();
        let dir = std::env::temp_dir().join(format!("fmu-package-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let library = dir.join("libtoy.so");
        let binary: Vec<u8> = (0..20_000u32).map(|i| (i % 7) as u8).collect();
        std::fs::write(&library, &binary).unwrap();
        let written = write_all(&library, &descriptions, &dir).unwrap();
        let names = ["Toy-fmi2.fmu", "Toy-fmi3.fmu", "Toy-fmi3-scalar.fmu"];
        assert_eq!(written, names.map(|n| dir.join(n)));
        for (path, platform, description) in [
            (&written[0], "linux64", xml("2.0")),
            (&written[1], "x86_64-linux", xml("3.0")),
            (&written[2], "x86_64-linux", scalar),
        ] {
            let mut zip = zip::ZipArchive::new(File::open(path).unwrap()).unwrap();
            assert_eq!(zip.len(), 2);
            let mut text = String::new();
            zip.by_name("modelDescription.xml").unwrap().read_to_string(&mut text).unwrap();
            assert_eq!(text, description);
            let mut so = zip.by_name(&format!("binaries/{platform}/toy_id.so")).unwrap();
            assert_eq!(so.compression(), zip::CompressionMethod::Deflated);
            assert!(so.compressed_size() < so.size() / 4, "repetitive bytes compress");
            let mut bytes = Vec::new();
            so.read_to_end(&mut bytes).unwrap();
            assert_eq!(bytes, binary);
        }
        // Same inputs, same bytes.
        let first = std::fs::read(&written[0]).unwrap();
        write_all(&library, &descriptions, &dir).unwrap();
        assert_eq!(std::fs::read(&written[0]).unwrap(), first);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
