//! The vocabulary of the FMI 2.0 and FMI 3.0 standards, defined once for the exporting and
//! the importing side: the [`FmiVersion`], a variable's [`Causality`], [`Variability`],
//! [`Initial`] and value type ([`VarType`]), the [`Status`] of a call, and the C typedefs of
//! `fmi2FunctionTypes.h` / `fmi2TypesPlatform.h` ([`fmi2`]) and `fmi3FunctionTypes.h` /
//! `fmi3PlatformTypes.h` ([`fmi3`]), and the escaping of attribute text both sides' XML
//! files need ([`xml`]). No logic beyond naming: the rules of the standard live with the side
//! that applies them.
//!
//! Switching an importer to this crate: its version enum becomes [`FmiVersion`] (`V2` is
//! [`FmiVersion::Fmi2`], `V3` is [`FmiVersion::Fmi3`]; `Display` gives "2.0"/"3.0"); its
//! causality and variability enums become [`Causality`] and [`Variability`], whose
//! [`Causality::from_name`] / [`Variability::from_name`] read the XML attribute (an importer
//! that treats an unknown causality as `local` writes `.unwrap_or(Causality::Local)`) and
//! `as_str` writes it; a value type the importer lists but does not exchange stays its own
//! (e.g. `enum Type { Known(VarType), Unsupported(&'static str) }`), found with
//! [`VarType::from_fmi2_name`] / [`VarType::from_fmi3_name`]; the statuses it receives are
//! the C integers [`fmi2::Fmi2Status`] / [`fmi3::Fmi3Status`] turned into [`Status`] with
//! `Status::from_c`; the callback structs and function-pointer types replace its private
//! copies of the headers.
#![deny(missing_docs)]

pub mod fmi2;
pub mod fmi3;
mod status;
mod variable;
mod version;
pub mod xml;

pub use status::Status;
pub use variable::{Causality, Initial, VarType, Variability};
pub use version::FmiVersion;
