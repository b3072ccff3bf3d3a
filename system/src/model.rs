//! The one system model that every format reads into: instances of FMUs, CSV signals, start
//! values, connections, recorded variables, limits and master options, each value with the
//! byte span it came from, so that an error found later names the file and the line. A TOML
//! system file is this model as written (serde); an SSD is read into it (`crate::ssp`).

use std::collections::BTreeMap;

use quadfmi_fmi_import::variables::Value;
use quadfmi_master::execution::{Affine, Limit};
use serde::Deserialize;
use toml::Spanned;

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawSystem {
    #[serde(default)]
    /// `[output, input]` pairs; read as lists so that a pair of another length is an error,
    /// not silently cut to two.
    pub(crate) connections: Vec<Spanned<Vec<Spanned<String>>>>,
    #[serde(default)]
    pub(crate) connection: Vec<Spanned<RawConnection>>,
    pub(crate) record: Option<Vec<Spanned<String>>>,
    /// `"instance.variable" = bound` or `= [min, max]`: see [`crate::Limit`].
    #[serde(default)]
    pub(crate) limits: BTreeMap<String, Spanned<toml::Value>>,
    pub(crate) output: Option<Spanned<String>>,
    pub(crate) master: Option<Spanned<RawMaster>>,
    #[serde(default)]
    pub(crate) instances: BTreeMap<String, Spanned<RawInstance>>,
    #[serde(default)]
    pub(crate) signals: BTreeMap<String, Spanned<RawSignal>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawConnection {
    pub(crate) from: Spanned<String>,
    pub(crate) to: Spanned<String>,
    /// The input is `factor * output + offset` (Real variables only); 1 and 0 if not given.
    pub(crate) factor: Option<Spanned<f64>>,
    pub(crate) offset: Option<Spanned<f64>>,
}

impl RawConnection {
    /// The transform of the connection, if a factor or an offset is given.
    pub(crate) fn transform(&self) -> Option<Affine> {
        if self.factor.is_none() && self.offset.is_none() {
            return None;
        }
        Some(Affine {
            factor: self.factor.as_ref().map_or(1.0, |f| *f.get_ref()),
            offset: self.offset.as_ref().map_or(0.0, |o| *o.get_ref()),
        })
    }
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawMaster {
    pub(crate) start: Option<Spanned<f64>>,
    pub(crate) stop: Option<Spanned<f64>>,
    pub(crate) base_step: Option<Spanned<f64>>,
    pub(crate) algorithm: Option<Spanned<String>>,
    pub(crate) record_interval: Option<Spanned<f64>>,
    pub(crate) tolerance: Option<Spanned<f64>>,
    pub(crate) threads: Option<Spanned<i64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawInstance {
    pub(crate) fmu: Spanned<String>,
    pub(crate) period: Option<Spanned<f64>>,
    /// SSV parameter files (a path or a list of them, relative to the system file), applied
    /// before `start`, which wins.
    pub(crate) parameters: Option<Spanned<toml::Value>>,
    #[serde(default)]
    pub(crate) start: BTreeMap<String, Spanned<toml::Value>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawSignal {
    pub(crate) file: Spanned<String>,
    pub(crate) time_column: Option<String>,
    pub(crate) interpolation: Option<Spanned<String>>,
    pub(crate) period: Option<Spanned<f64>>,
}

/// The 1-based line of byte `offset` in `text` (for errors that name a line of a file).
pub fn line_of(text: &str, offset: usize) -> usize {
    text.as_bytes()[..offset.min(text.len())].iter().filter(|&&b| b == b'\n').count() + 1
}

/// Converts a TOML value into values for consecutive elements (nested arrays row-major).
pub fn to_values(v: &toml::Value, out: &mut Vec<Value>) -> std::result::Result<(), String> {
    match v {
        toml::Value::Float(x) => out.push(Value::Float(*x)),
        toml::Value::Integer(i) => out.push(Value::Int(*i)),
        toml::Value::Boolean(b) => out.push(Value::Bool(*b)),
        toml::Value::String(s) => out.push(Value::Str(s.clone())),
        toml::Value::Array(items) => {
            for item in items {
                to_values(item, out)?;
            }
        }
        other => return Err(format!("a {} is not a variable value", other.type_str())),
    }
    Ok(())
}

/// A limit written as one number (a bound on the magnitude) or as `[min, max]`.
pub(crate) fn to_limit(value: &toml::Value) -> std::result::Result<Limit, String> {
    let number = |v: &toml::Value| match v {
        toml::Value::Float(x) => Some(*x),
        toml::Value::Integer(i) => Some(*i as f64),
        _ => None,
    };
    match value {
        toml::Value::Array(pair) => match pair.as_slice() {
            [min, max] => match (number(min), number(max)) {
                (Some(min), Some(max)) => Limit::new(min, max),
                _ => Err(format!("[min, max] must hold two numbers, got {value}")),
            },
            _ => Err(format!("a limit is one number or [min, max], got a list of {}", pair.len())),
        },
        other => match number(other) {
            Some(bound) => Limit::symmetric(bound),
            None => Err(format!("a limit is one number or [min, max], got {other}")),
        },
    }
}
