//! SSP 1.0 (and 2.0, which keeps its namespaces) system structure files: an `.ssp` archive, a
//! folder holding `SystemStructure.ssd`, or a bare `.ssd`. The SSD is read (`read`, over the
//! element tree of `tree`) into the same model as a TOML system file, so that
//! [`crate::System`] validates and builds both alike, and a system is written back as an
//! archive ([`export`]); see `system/docs/system-file.md` for what is read and what is
//! refused. Every error names the file, the element and its line.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use quadfmi_fmi_import::error::{Error, ErrorKind, Result};
use quadfmi_fmi_import::extract::{extract, DEFAULT_SIZE_LIMIT};
use quadfmi_fmi_import::temp_dir::TempDir;

use crate::model::RawSystem;

pub mod export;
mod read;
mod tree;
mod units;
mod vocabulary;

pub(crate) use read::parameter_file;
pub use read::SspOptions;
pub use vocabulary::{OSP_ANNOTATION, QUADFMI_ANNOTATION, QUADFMI_NAMESPACE};

/// Whether `path` is read as SSP: a folder, an `.ssp` or `.ssd` file, or a file of another
/// name whose content is one (a ZIP archive, or XML), so that `-o system.zip` reads back.
pub fn is_ssp(path: &Path) -> bool {
    let ext = path.extension().map(|e| e.to_string_lossy().to_ascii_lowercase());
    match ext.as_deref() {
        _ if path.is_dir() => true,
        Some("ssp" | "ssd") => true,
        Some("toml") => false,
        _ => content_of(path).is_some(),
    }
}

/// What a file holds, by its first bytes: a ZIP archive or an XML document (an SSD).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Content {
    Archive,
    Xml,
}

fn content_of(path: &Path) -> Option<Content> {
    use std::io::Read;
    let mut head = [0u8; 64];
    let n = std::fs::File::open(path).and_then(|mut f| f.read(&mut head)).ok()?;
    let head = &head[..n];
    if head.starts_with(b"PK\x03\x04") {
        return Some(Content::Archive);
    }
    let text = head.strip_prefix(b"\xef\xbb\xbf").unwrap_or(head);
    text.iter().find(|b| !b.is_ascii_whitespace()).filter(|&&b| b == b'<').map(|_| Content::Xml)
}

/// An SSD read into a system description.
pub(crate) struct Ssd {
    /// The name errors give the SSD: its path, inside the archive as `archive.ssp/name.ssd`.
    pub display: PathBuf,
    pub text: String,
    pub raw: RawSystem,
    /// The element each recorded span starts, by offset, for error messages.
    pub elements: BTreeMap<usize, String>,
    /// The unpacked archive, kept as long as the system.
    pub unpacked: Option<TempDir>,
}

const DEFAULT_SSD: &str = "SystemStructure.ssd";

/// Reads the SSD of `path` (archive, folder or `.ssd`).
pub(crate) fn load(path: &Path, options: &SspOptions) -> Result<Ssd> {
    let plain = |message: String| Error::config(path, None, message);
    if !path.exists() {
        return Err(Error::new(ErrorKind::Io, format!("SSP not found: {}", path.display())));
    }
    let is_ssd = !path.is_dir()
        && match path.extension() {
            Some(e) if e.eq_ignore_ascii_case("ssd") => true,
            Some(e) if e.eq_ignore_ascii_case("ssp") => false,
            _ => content_of(path) == Some(Content::Xml),
        };
    let (unpacked, root) = if path.is_dir() {
        (None, path.to_path_buf())
    } else if is_ssd {
        if options.ssd.is_some() {
            return Err(plain("--ssd chooses an SSD in an archive or folder, but this is an SSD".into()));
        }
        (None, path.parent().map(Path::to_path_buf).unwrap_or_default())
    } else {
        let dir = extract(path, DEFAULT_SIZE_LIMIT)?;
        let root = dir.path().to_path_buf();
        (Some(dir), root)
    };
    // Sources resolve against absolute folders, so that a relative path to the SSP (or a
    // relative TMPDIR for an archive) is not joined twice when the system resolves its FMUs.
    let root = std::path::absolute(&root).map_err(|e| Error::io(path, "cannot resolve", e))?;
    let ssd_path = if is_ssd {
        std::path::absolute(path).map_err(|e| Error::io(path, "cannot resolve", e))?
    } else {
        let ssds: Vec<String> = std::fs::read_dir(&root)
            .map_err(|e| Error::io(path, "cannot list", e))?
            .filter_map(|e| e.ok())
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .filter(|n| n.to_ascii_lowercase().ends_with(".ssd"))
            .collect();
        let name = match &options.ssd {
            Some(name) => {
                let with_ext =
                    if name.to_ascii_lowercase().ends_with(".ssd") { name.clone() } else { format!("{name}.ssd") };
                if !ssds.contains(&with_ext) {
                    return Err(plain(format!("no SSD '{with_ext}' here; there are: {}", list(&ssds))));
                }
                with_ext
            }
            None if ssds.iter().any(|n| n == DEFAULT_SSD) => DEFAULT_SSD.to_string(),
            None if ssds.len() == 1 => ssds[0].clone(),
            None if ssds.is_empty() => return Err(plain(format!("no {DEFAULT_SSD} (no .ssd file at all)"))),
            None => return Err(plain(format!("no {DEFAULT_SSD}; choose one with --ssd: {}", list(&ssds)))),
        };
        root.join(name)
    };
    let display = match &unpacked {
        Some(_) => path.join(ssd_path.file_name().unwrap_or_default()),
        None => ssd_path.clone(),
    };
    let text = std::fs::read_to_string(&ssd_path).map_err(|e| Error::io(&display, "cannot read SSD", e))?;
    let dir = ssd_path.parent().map(Path::to_path_buf).unwrap_or_default();
    let reader = read::Reader::new(display.clone(), &text, dir, root, unpacked.is_some(), options);
    let read::Read { raw, elements, sets_seen } = reader.read()?;
    if let Some(set) = &options.parameter_set {
        if !sets_seen.contains(set) {
            return Err(Error::config(
                &display,
                None,
                format!("no parameter set named '{set}'; there are: {}", list(&sets_seen)),
            ));
        }
    }
    Ok(Ssd { display, text, raw, elements, unpacked })
}

fn list(names: &[String]) -> String {
    if names.is_empty() {
        return "none".into();
    }
    names.iter().map(|n| format!("'{n}'")).collect::<Vec<_>>().join(", ")
}

pub(crate) fn line_of(text: &str, offset: usize) -> usize {
    text.as_bytes()[..offset.min(text.len())].iter().filter(|&&b| b == b'\n').count() + 1
}
