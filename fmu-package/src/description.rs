//! Takes the three modelDescription.xml texts (FMI 2.0, FMI 3.0 with arrays, FMI 3.0 with one
//! scalar per element) out of a built FMU library and reads the two names the archive needs.

use std::ffi::{c_char, c_int, CStr};
use std::path::Path;

use crate::error::PackageError;

/// The descriptions of one FMU and the names read from them.
#[derive(Debug, Clone, PartialEq)]
pub struct Descriptions {
    /// FMI 2.0 modelDescription.xml.
    pub fmi2: String,
    /// FMI 3.0 modelDescription.xml with arrays.
    pub fmi3: String,
    /// FMI 3.0 modelDescription.xml with one scalar per element (for importers without arrays).
    pub fmi3_scalar: String,
    /// `modelName`, used for the archive file names.
    pub model_name: String,
    /// `modelIdentifier`, the name of the binary inside the archive.
    pub model_identifier: String,
}

type DescriptionFn = unsafe extern "C" fn(code: c_int) -> *const c_char;

/// The codes `fmi_export_model_description` takes: FMI 2.0, FMI 3.0 arrays, FMI 3.0 scalars.
const CODES: [(c_int, &str); 3] = [(2, "FMI 2.0"), (3, "FMI 3.0"), (30, "FMI 3.0 scalar")];

/// Loads the library and asks it for its three descriptions.
pub fn from_library(library: &Path) -> Result<Descriptions, PackageError> {
    let failed = |why: String| PackageError::Library { path: library.to_path_buf(), why };
    if !library.is_file() {
        return Err(failed("does not exist; build it first".into()));
    }
    // SAFETY: the library is one of this project's FMU crates: loading runs no initialisers
    // beyond Rust's, and the symbol has the signature `export_fmu!` gives it.
    let texts = unsafe {
        let lib = libloading::Library::new(library).map_err(|e| failed(format!("cannot be loaded: {e}")))?;
        let describe: libloading::Symbol<DescriptionFn> = lib
            .get(b"fmi_export_model_description\0")
            .map_err(|e| failed(format!("exports no model description: {e}")))?;
        let mut texts = Vec::new();
        for (code, what) in CODES {
            let ptr = describe(code);
            if ptr.is_null() {
                return Err(failed(format!("gave no {what} description")));
            }
            let text = CStr::from_ptr(ptr).to_str().map_err(|e| failed(format!("{what} description: {e}")))?;
            texts.push(text.to_owned());
        }
        // The library stays loaded: unloading Rust libraries is not worth the risk here.
        std::mem::forget(lib);
        texts
    };
    let [fmi2, fmi3, fmi3_scalar]: [String; 3] =
        texts.try_into().map_err(|_| failed("did not give three descriptions".into()))?;
    Descriptions::new(fmi2, fmi3, fmi3_scalar)
}

impl Descriptions {
    /// Reads `modelName` and `modelIdentifier` from the three texts and checks they agree.
    pub fn new(fmi2: String, fmi3: String, fmi3_scalar: String) -> Result<Descriptions, PackageError> {
        let (name2, id2) = names(&fmi2).map_err(|why| PackageError::Description { flavour: "FMI 2.0", why })?;
        for (flavour, text) in [("FMI 3.0", &fmi3), ("FMI 3.0 scalar", &fmi3_scalar)] {
            let (name3, id3) = names(text).map_err(|why| PackageError::Description { flavour, why })?;
            if (&name2, &id2) != (&name3, &id3) {
                return Err(PackageError::Disagree { flavour, fmi2: (name2, id2), other: (name3, id3) });
            }
        }
        let safe = |s: &str| !s.is_empty() && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
        if !safe(&id2) || !safe(&name2) {
            return Err(PackageError::UnsafeName { model_name: name2, model_identifier: id2 });
        }
        Ok(Descriptions { fmi2, fmi3, fmi3_scalar, model_name: name2, model_identifier: id2 })
    }
}

/// `modelName` of the root and `modelIdentifier` of `<CoSimulation>`.
fn names(xml: &str) -> Result<(String, String), String> {
    use quick_xml::events::Event;
    let mut reader = quick_xml::Reader::from_str(xml);
    let (mut model_name, mut identifier) = (None, None);
    loop {
        match reader.read_event().map_err(|e| format!("not well-formed: {e}"))? {
            Event::Start(e) | Event::Empty(e) => {
                let key = match e.name().as_ref() {
                    "fmiModelDescription" => "modelName",
                    "CoSimulation" => "modelIdentifier",
                    _ => continue,
                };
                for attr in e.attributes() {
                    let attr = attr.map_err(|e| format!("bad attribute: {e}"))?;
                    if attr.key.as_ref() == key {
                        let value = attr
                            .normalized_value(quick_xml::XmlVersion::Implicit1_0)
                            .map_err(|e| format!("bad attribute value: {e}"))?
                            .into_owned();
                        if key == "modelName" {
                            model_name = Some(value);
                        } else {
                            identifier = Some(value);
                        }
                    }
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    Ok((model_name.ok_or("no modelName")?, identifier.ok_or("no <CoSimulation modelIdentifier>")?))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn xml(version: &str, name: &str, id: &str) -> String {
        format!(
            "<?xml version=\"1.0\"?>\n<fmiModelDescription fmiVersion=\"{version}\" modelName=\"{name}\">\n  <CoSimulation modelIdentifier=\"{id}\"/>\n</fmiModelDescription>\n"
        )
    }

    #[test]
    fn names_are_read_and_must_agree() {
        let three = |a: (&str, &str), b: (&str, &str), c: (&str, &str)| {
            Descriptions::new(xml("2.0", a.0, a.1), xml("3.0", b.0, b.1), xml("3.0", c.0, c.1))
        };
        let plant = ("Plant", "Plant_so");
        let d = three(plant, plant, plant).unwrap();
        assert_eq!((d.model_name.as_str(), d.model_identifier.as_str()), plant);
        assert!(three(("A", "A"), ("B", "B"), ("A", "A")).is_err());
        let err = three(("A", "A"), ("A", "A"), ("A", "B")).unwrap_err().to_string();
        assert!(err.contains("FMI 3.0 scalar"), "{err}");
        assert!(three(("../x", "x"), ("../x", "x"), ("../x", "x")).is_err());
        let bad = Descriptions::new("<a>".into(), xml("3.0", "A", "A"), xml("3.0", "A", "A"));
        assert!(bad.is_err());
    }
}
