//! An [`Fmu`] is a value and instances come from it: an archive is unpacked once per process,
//! however often it is loaded (while one [`Fmu`] of it lives, [`Fmu::load`] hands out that
//! one), and its shared library is loaded on the first instantiation and shared by all
//! instances, also from several threads. The unpacked folder goes with the last user (the
//! last `Arc<Fmu>`, instances included).

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, Weak};
use std::time::SystemTime;

use crate::description::{FmiVersion, ModelDescription};
use crate::error::{Error, ErrorKind, Result};
use crate::log::LogSink;
use crate::temp_dir::TempDir;

/// Options for one instance.
#[derive(Clone, Default)]
pub struct InstanceOptions {
    /// Ask the FMU for debug logging (`loggingOn`).
    pub debug_logging: bool,
    /// Where the FMU's messages go besides the instance's own recent-lines buffer.
    pub log_sink: Option<LogSink>,
}

/// The library of an FMU, loaded on its first instantiation.
pub(crate) enum LoadedApi {
    V2(Arc<crate::fmi2_api::Api>),
    V3(Arc<crate::fmi3_api::Api>),
}

/// An unpacked FMU: its folder, description and (once loaded) its library.
pub struct Fmu {
    // Declared before `dir` so the library is unloaded before its folder is removed.
    pub(crate) api: Mutex<Option<LoadedApi>>,
    source: PathBuf,
    pub(crate) dir: TempDir,
    // Dropped after `dir`: removing the folder first keeps its directory reads from sweeping
    // the allocator's lists of the description's freed strings (saves 0.7 s of 1.1 s for 10^6 variables).
    description: ModelDescription,
}

impl std::fmt::Debug for Fmu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Fmu").field("source", &self.source).field("dir", &self.dir.path()).finish()
    }
}

/// The description's place in an FMU.
const DESCRIPTION: &str = "modelDescription.xml";

/// Parses `xml`, the description of the FMU at `path` if it has one, naming the FMU in errors.
fn parse_description(path: &Path, xml: Option<&[u8]>) -> Result<ModelDescription> {
    let unreadable = |why: &dyn std::fmt::Display| {
        Error::new(ErrorKind::Archive, format!("{}: no readable modelDescription.xml ({why})", path.display()))
    };
    let xml = xml.ok_or_else(|| unreadable(&"the archive has none"))?;
    let xml = std::str::from_utf8(xml).map_err(|e| unreadable(&e))?;
    ModelDescription::parse(xml)
        .map_err(|e| Error::new(e.kind(), format!("{}: modelDescription.xml: {}", path.display(), e.message())))
}

/// The platform folder name under `binaries/` for the running platform.
fn platform_folder(version: FmiVersion) -> &'static str {
    match (version, std::env::consts::OS, std::env::consts::ARCH) {
        (FmiVersion::Fmi2, "linux", "x86_64") => "linux64",
        (FmiVersion::Fmi2, "linux", _) => "linux32",
        (FmiVersion::Fmi2, "macos", _) => "darwin64",
        (FmiVersion::Fmi2, "windows", "x86_64") => "win64",
        (FmiVersion::Fmi2, _, _) => "win32",
        (FmiVersion::Fmi3, "linux", "aarch64") => "aarch64-linux",
        (FmiVersion::Fmi3, "linux", _) => "x86_64-linux",
        (FmiVersion::Fmi3, "macos", "aarch64") => "aarch64-darwin",
        (FmiVersion::Fmi3, "macos", _) => "x86_64-darwin",
        (FmiVersion::Fmi3, _, _) => "x86_64-windows",
    }
}

fn library_extension() -> &'static str {
    match std::env::consts::OS {
        "macos" => "dylib",
        "windows" => "dll",
        _ => "so",
    }
}

/// An archive as the process has it unpacked: the file, its length and modification time (an
/// archive rewritten in place is a new archive) and the size limit it was unpacked under.
type ArchiveKey = (PathBuf, u64, Option<SystemTime>, u64);

/// The FMUs unpacked in this process, by archive; an entry lives as long as its `Fmu`.
static UNPACKED: Mutex<Option<HashMap<ArchiveKey, Weak<Fmu>>>> = Mutex::new(None);

impl Fmu {
    /// The FMU at `path`: unpacked into a temporary folder and its description read, unless
    /// this process holds it unpacked already.
    pub fn load(path: &Path) -> Result<Arc<Fmu>> {
        Fmu::load_with_limit(path, crate::extract::DEFAULT_SIZE_LIMIT)
    }

    /// Like [`Fmu::load`], refusing archives larger than `size_limit` bytes once unpacked.
    pub fn load_with_limit(path: &Path, size_limit: u64) -> Result<Arc<Fmu>> {
        if !path.is_file() {
            return Err(Error::new(ErrorKind::Io, format!("FMU not found: {}", path.display())));
        }
        let canonical = path.canonicalize().map_err(|e| Error::io(path, "cannot resolve", e))?;
        let meta = std::fs::metadata(&canonical).map_err(|e| Error::io(path, "cannot read", e))?;
        let key = (canonical, meta.len(), meta.modified().ok(), size_limit);
        // Held while unpacking, so that two threads loading one archive unpack it once.
        let mut unpacked = UNPACKED.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
        let unpacked = unpacked.get_or_insert_with(HashMap::new);
        if let Some(fmu) = unpacked.get(&key).and_then(Weak::upgrade) {
            return Ok(fmu);
        }
        unpacked.retain(|_, fmu| fmu.strong_count() > 0);
        let fmu = Fmu::unpack(path, size_limit)?;
        unpacked.insert(key, Arc::downgrade(&fmu));
        Ok(fmu)
    }

    fn unpack(path: &Path, size_limit: u64) -> Result<Arc<Fmu>> {
        let (dir, description) = crate::extract::extract_reading(path, size_limit, Path::new(DESCRIPTION), |xml| {
            parse_description(path, xml)
        })?;
        let description = description?;
        Ok(Arc::new(Fmu { api: Mutex::new(None), description, source: path.to_path_buf(), dir }))
    }

    /// The description of the FMU at `path`, read from the archive without unpacking it: for
    /// a tool that shows what an FMU is, not for instantiating it.
    pub fn read_description(path: &Path) -> Result<ModelDescription> {
        if !path.is_file() {
            return Err(Error::new(ErrorKind::Io, format!("FMU not found: {}", path.display())));
        }
        let xml = crate::extract::read_entry(path, Path::new(DESCRIPTION), crate::extract::DEFAULT_SIZE_LIMIT)?;
        parse_description(path, xml.as_deref())
    }

    /// The parsed modelDescription.xml.
    pub fn description(&self) -> &ModelDescription {
        &self.description
    }

    /// The archive it was unpacked from.
    pub fn source(&self) -> &Path {
        &self.source
    }

    /// The unpacked `resources/` folder (it may not exist when the FMU has no resources).
    pub fn resources_dir(&self) -> PathBuf {
        self.dir.path().join("resources")
    }

    /// The shared library for this platform.
    pub fn library_path(&self) -> Result<PathBuf> {
        let cs = self.cs()?;
        let folder = platform_folder(self.description.fmi_version);
        let path = self.dir.path().join("binaries").join(folder).join(format!(
            "{}.{}",
            cs.model_identifier,
            library_extension()
        ));
        if !path.is_file() {
            return Err(Error::new(
                ErrorKind::Library,
                format!(
                    "{}: no binary binaries/{folder}/{}.{} for this platform",
                    self.source.display(),
                    cs.model_identifier,
                    library_extension()
                ),
            ));
        }
        Ok(path)
    }

    pub(crate) fn cs(&self) -> Result<&crate::description::CoSimulation> {
        self.description.co_simulation.as_ref().ok_or_else(|| {
            Error::new(
                ErrorKind::ModelDescription,
                format!("{}: the FMU has no co-simulation interface", self.source.display()),
            )
        })
    }
}
