//! The study file: TOML read with spans, so that every error names the file and the line.
//! See `study/README.md` for the format. What is checked here is the file alone; the
//! factors and signals are checked against the systems when the study loads them.

use std::collections::BTreeMap;
use std::fmt;
use std::path::{Path, PathBuf};

use quadfmi_fmi_import::variables::Value;
use quadfmi_fmi_import::{Error, Result};
use quadfmi_system::line_of;
use serde::de::{self, Deserializer, MapAccess, SeqAccess, Visitor};
use serde::Deserialize;
use toml::Spanned;

use crate::distribution::Distribution;
use crate::factor::{Factor, Levels, Target};
use crate::metric::{Condition, Metric, MetricKind, ThesisIndex};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawStudy {
    /// One system file, or a list of them (then the system is a grid factor).
    system: Spanned<toml::Value>,
    seed: Option<Spanned<i64>>,
    samples: Option<Spanned<i64>>,
    latin_hypercube: Option<Spanned<bool>>,
    stop: Option<Spanned<f64>>,
    warm_up: Option<Spanned<f64>>,
    from_state: Option<Spanned<String>>,
    keep_series: Option<Vec<Spanned<i64>>>,
    #[serde(default)]
    factors: BTreeMap<String, Spanned<Node>>,
    #[serde(default)]
    metrics: BTreeMap<String, Spanned<RawMetric>>,
}

/// The most levels a grid factor may have: they are held as values (24 bytes each).
pub const MAX_LEVELS: u64 = 100_000_000;

/// The keys of a factor's table; any other key is an instance (`plant.m = [...]` is read by
/// TOML as `plant = { m = [...] }`).
const FACTOR_KEYS: [&str; 10] =
    ["values", "linspace", "from", "to", "step", "uniform", "normal", "lognormal", "integers", "scales"];

/// A value under `[factors]`: a list of values, a factor's table, or an instance's table of
/// factors (from a dotted key).
#[derive(Debug)]
enum Node {
    List(Vec<Spanned<toml::Value>>),
    Spec(BTreeMap<String, Spanned<toml::Value>>),
    Nested(BTreeMap<String, Spanned<Node>>),
}

impl<'de> Deserialize<'de> for Node {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> std::result::Result<Node, D::Error> {
        struct NodeVisitor;
        impl<'de> Visitor<'de> for NodeVisitor {
            type Value = Node;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a list of values or a table such as { uniform = [1.0, 2.0] }")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> std::result::Result<Node, A::Error> {
                let mut items = Vec::new();
                while let Some(item) = seq.next_element::<Spanned<toml::Value>>()? {
                    items.push(item);
                }
                Ok(Node::List(items))
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> std::result::Result<Node, A::Error> {
                let (mut spec, mut nested) = (BTreeMap::new(), BTreeMap::new());
                while let Some(key) = map.next_key::<String>()? {
                    if FACTOR_KEYS.contains(&key.as_str()) {
                        spec.insert(key, map.next_value::<Spanned<toml::Value>>()?);
                    } else {
                        nested.insert(key, map.next_value::<Spanned<Node>>()?);
                    }
                }
                match (spec.is_empty(), nested.is_empty()) {
                    (false, false) => Err(de::Error::custom(format!(
                        "a factor's table takes only {}, not {:?}",
                        FACTOR_KEYS.join(", "),
                        nested.keys().collect::<Vec<_>>()
                    ))),
                    (true, false) => Ok(Node::Nested(nested)),
                    _ => Ok(Node::Spec(spec)),
                }
            }
        }
        deserializer.deserialize_any(NodeVisitor)
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawMetric {
    #[serde(rename = "final")]
    final_value: Option<Spanned<String>>,
    min: Option<Spanned<String>>,
    max: Option<Spanned<String>>,
    mean: Option<Spanned<String>>,
    rms: Option<Spanned<String>>,
    integral_abs: Option<Spanned<String>>,
    first_time: Option<Spanned<String>>,
    thesis: Option<Spanned<String>>,
}

/// Where the cases start, as the study file says.
#[derive(Debug, Clone, PartialEq)]
pub enum StartAt {
    /// After one run of each system to this time (s).
    WarmUp(f64),
    /// From the state saved in this file.
    FromState(PathBuf),
}

/// A study file as read: everything but the systems' own contents.
#[derive(Debug)]
pub struct Definition {
    /// The system files (relative to the study file resolved), with their lines.
    pub systems: Vec<(PathBuf, usize)>,
    /// The study seed.
    pub seed: u64,
    /// Samples of the random factors per grid point.
    pub samples: u64,
    /// Whether the samples are a Latin hypercube.
    pub latin_hypercube: bool,
    /// Stop time instead of the systems'.
    pub stop: Option<f64>,
    /// The line of `stop`.
    pub stop_line: Option<usize>,
    /// Where every case starts, if not at the start time (`warm_up`, `from_state`), with the
    /// line that says so.
    pub start: Option<(StartAt, usize)>,
    /// Cases whose full time series are kept.
    pub keep_series: Vec<u64>,
    /// The factors, in file order, the system first when there are several.
    pub factors: Vec<Factor>,
    /// The metrics, in file order.
    pub metrics: Vec<Metric>,
}

/// Reads a study from `text`; `path` names it in errors and locates the systems.
pub fn parse(path: &Path, text: &str) -> Result<Definition> {
    let raw: RawStudy = toml::from_str(text).map_err(|e| {
        let line = e.span().map(|s| line_of(text, s.start));
        Error::config(path, line, e.message().trim().to_string())
    })?;
    let at = |span: std::ops::Range<usize>| line_of(text, span.start);
    let err = |span: std::ops::Range<usize>, message: String| Error::config(path, Some(at(span)), message);
    let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();

    let system_line = at(raw.system.span());
    let names: Vec<String> = match raw.system.get_ref() {
        toml::Value::String(s) => vec![s.clone()],
        toml::Value::Array(items) if !items.is_empty() => items
            .iter()
            .map(|i| i.as_str().map(str::to_string))
            .collect::<Option<Vec<_>>>()
            .ok_or_else(|| err(raw.system.span(), "system is a file name or a list of file names".into()))?,
        _ => return Err(err(raw.system.span(), "system is a file name or a non-empty list of file names".into())),
    };
    let systems: Vec<(PathBuf, usize)> = names.iter().map(|n| (dir.join(n), system_line)).collect();

    let seed = match &raw.seed {
        None => 0,
        Some(s) if *s.get_ref() >= 0 => *s.get_ref() as u64,
        Some(s) => return Err(err(s.span(), format!("seed {} must be >= 0", s.get_ref()))),
    };
    let samples = match &raw.samples {
        None => 1,
        Some(s) if *s.get_ref() >= 1 => *s.get_ref() as u64,
        Some(s) => return Err(err(s.span(), format!("samples {} must be >= 1", s.get_ref()))),
    };
    let latin_hypercube = raw.latin_hypercube.as_ref().is_some_and(|l| *l.get_ref());
    let stop = match &raw.stop {
        Some(s) if !(*s.get_ref() > 0.0 && s.get_ref().is_finite()) => {
            return Err(err(s.span(), format!("stop {} must be a time > 0", s.get_ref())))
        }
        s => s.as_ref().map(|s| *s.get_ref()),
    };
    let stop_line = raw.stop.as_ref().map(|s| at(s.span()));
    let start = match (&raw.warm_up, &raw.from_state) {
        (Some(_), Some(f)) => return Err(err(f.span(), "warm_up and from_state exclude each other".into())),
        (Some(w), None) if !(*w.get_ref() > 0.0 && w.get_ref().is_finite()) => {
            return Err(err(w.span(), format!("warm_up {} must be a time > 0 (s)", w.get_ref())))
        }
        (Some(w), None) => Some((StartAt::WarmUp(*w.get_ref()), at(w.span()))),
        (None, Some(f)) if names.len() > 1 => {
            return Err(err(f.span(), "from_state is the state of one system: the study must have one".into()))
        }
        (None, Some(f)) => Some((StartAt::FromState(dir.join(f.get_ref())), at(f.span()))),
        (None, None) => None,
    };
    let mut keep_series = Vec::new();
    for k in raw.keep_series.iter().flatten() {
        if *k.get_ref() < 0 {
            return Err(err(k.span(), format!("keep_series lists case numbers >= 0, not {}", k.get_ref())));
        }
        keep_series.push(*k.get_ref() as u64);
    }

    let mut factors = Vec::new();
    if names.len() > 1 {
        let values = names.iter().map(|n| Value::Str(n.clone())).collect();
        factors.push(Factor {
            name: "system".into(),
            levels: Levels::Grid(values),
            target: Target::System,
            line: system_line,
        });
    }
    let mut flat = Vec::new();
    flatten(&raw.factors, "", &mut flat);
    flat.sort_by_key(|(_, node)| node.span().start);
    for (name, node) in flat {
        factors.push(factor(&name, node, text, path)?);
    }
    if latin_hypercube && !factors.iter().any(|f| matches!(f.levels, Levels::Random(_))) {
        let span = raw.latin_hypercube.as_ref().map(|l| l.span()).unwrap_or_default();
        return Err(err(span, "latin_hypercube needs at least one random factor".into()));
    }

    let mut metrics: Vec<(usize, Metric)> = Vec::new();
    for (name, m) in &raw.metrics {
        metrics.push((m.span().start, metric(name, m, text, path)?));
    }
    metrics.sort_by_key(|(start, _)| *start);
    Ok(Definition {
        systems,
        seed,
        samples,
        latin_hypercube,
        stop,
        stop_line,
        start,
        keep_series,
        factors,
        metrics: metrics.into_iter().map(|(_, m)| m).collect(),
    })
}

/// Every factor of a `[factors]` table with its full name (`plant.m`), dotted keys joined.
fn flatten<'a>(table: &'a BTreeMap<String, Spanned<Node>>, prefix: &str, out: &mut Vec<(String, &'a Spanned<Node>)>) {
    for (key, node) in table {
        let name = if prefix.is_empty() { key.clone() } else { format!("{prefix}.{key}") };
        match node.get_ref() {
            Node::Nested(inner) => flatten(inner, &name, out),
            _ => out.push((name, node)),
        }
    }
}

fn factor(name: &str, node: &Spanned<Node>, text: &str, path: &Path) -> Result<Factor> {
    let line = line_of(text, node.span().start);
    let at = |span: std::ops::Range<usize>| Some(line_of(text, span.start));
    let err = |span: std::ops::Range<usize>, m: String| Error::config(path, at(span), format!("factor '{name}': {m}"));
    let (levels, scales) = match node.get_ref() {
        Node::List(items) => (Levels::Grid(grid_values(items, text, path, name)?), None),
        Node::Spec(spec) => {
            let scales = spec.get("scales");
            let rest: Vec<(&String, &Spanned<toml::Value>)> = spec.iter().filter(|(k, _)| *k != "scales").collect();
            let levels = levels_of(name, &rest, node.span(), text, path)?;
            (levels, scales)
        }
        Node::Nested(_) => unreachable!("flattened"),
    };
    if let Levels::Grid(values) = &levels {
        if values.is_empty() {
            return Err(err(node.span(), "has no values (an empty grid makes an empty study)".into()));
        }
    }
    let target = match scales {
        Some(s) => {
            let toml::Value::Table(table) = s.get_ref() else {
                return Err(err(s.span(), "scales is a table of variables and their base values".into()));
            };
            let mut bases = Vec::new();
            for (variable, base) in table {
                let mut values = Vec::new();
                quadfmi_system::to_values(base, &mut values).map_err(|m| err(s.span(), m))?;
                let numbers: Option<Vec<f64>> = values.iter().map(Value::as_f64).collect();
                let numbers =
                    numbers.ok_or_else(|| err(s.span(), format!("the base of '{variable}' must be numbers")))?;
                bases.push((variable.clone(), numbers));
            }
            if bases.is_empty() {
                return Err(err(s.span(), "scales names no variable".into()));
            }
            Target::Scaled(bases)
        }
        None if name.contains('.') => Target::Variable(name.to_string()),
        None => {
            return Err(err(
                node.span(),
                "names no variable: write instance.variable, or give `scales = { ... }` for a named factor".into(),
            ))
        }
    };
    Ok(Factor { name: name.to_string(), levels, target, line })
}

fn grid_values(items: &[Spanned<toml::Value>], text: &str, path: &Path, name: &str) -> Result<Vec<Value>> {
    let mut values = Vec::new();
    for item in items {
        let value = match item.get_ref() {
            toml::Value::Float(x) => Value::Float(*x),
            toml::Value::Integer(i) => Value::Int(*i),
            toml::Value::Boolean(b) => Value::Bool(*b),
            toml::Value::String(s) => Value::Str(s.clone()),
            other => {
                return Err(Error::config(
                    path,
                    Some(line_of(text, item.span().start)),
                    format!("factor '{name}': a level is one number, Boolean or string, not a {}", other.type_str()),
                ))
            }
        };
        values.push(value);
    }
    Ok(values)
}

/// The levels of a factor's table (without `scales`).
fn levels_of(
    name: &str,
    spec: &[(&String, &Spanned<toml::Value>)],
    span: std::ops::Range<usize>,
    text: &str,
    path: &Path,
) -> Result<Levels> {
    let err = |span: std::ops::Range<usize>, m: String| {
        Error::config(path, Some(line_of(text, span.start)), format!("factor '{name}': {m}"))
    };
    let get = |key: &str| spec.iter().find(|(k, _)| k.as_str() == key).map(|(_, v)| *v);
    let keys: Vec<&str> = spec.iter().map(|(k, _)| k.as_str()).collect();
    let numbers = |v: &Spanned<toml::Value>, n: usize, what: &str| -> Result<Vec<f64>> {
        let list = v.get_ref().as_array().filter(|a| a.len() == n);
        let parsed: Option<Vec<f64>> =
            list.and_then(|a| a.iter().map(|x| x.as_float().or(x.as_integer().map(|i| i as f64))).collect());
        parsed.ok_or_else(|| err(v.span(), format!("{} is [{what}]", keys.join(", "))))
    };
    let integer = |v: &Spanned<toml::Value>, key: &str| -> Result<i64> {
        v.get_ref().as_integer().ok_or_else(|| err(v.span(), format!("{key} must be an integer")))
    };
    let random = |d: Distribution, v: &Spanned<toml::Value>| -> Result<Levels> {
        d.check().map_err(|m| err(v.span(), m))?;
        Ok(Levels::Random(d))
    };
    match keys.as_slice() {
        ["values"] => {
            let v = get("values").expect("present");
            let items: Vec<Spanned<toml::Value>> = match v.get_ref().as_array() {
                Some(a) => a.iter().map(|x| Spanned::new(v.span(), x.clone())).collect(),
                None => return Err(err(v.span(), "values is a list".into())),
            };
            Ok(Levels::Grid(grid_values(&items, text, path, name)?))
        }
        ["linspace"] => {
            let v = get("linspace").expect("present");
            let [lo, hi, n] = numbers(v, 3, "first, last, count")?[..] else { unreachable!() };
            if !(lo.is_finite() && hi.is_finite()) || n < 1.0 || n.fract() != 0.0 {
                return Err(err(v.span(), format!("linspace needs finite ends and a count >= 1, not [{lo}, {hi}, {n}]")));
            }
            if n > MAX_LEVELS as f64 {
                return Err(err(v.span(), format!("a grid of {n} levels, more than the limit of {MAX_LEVELS}")));
            }
            let n = n as usize;
            let at = |k: usize| if n == 1 { lo } else { lo + (hi - lo) * k as f64 / (n - 1) as f64 };
            Ok(Levels::Grid((0..n).map(|k| Value::Float(at(k))).collect()))
        }
        ["from", "to"] | ["from", "step", "to"] => {
            let from = integer(get("from").expect("present"), "from")?;
            let to_v = get("to").expect("present");
            let to = integer(to_v, "to")?;
            let step = match get("step") {
                Some(s) => integer(s, "step")?,
                None => 1,
            };
            if step < 1 {
                return Err(err(get("step").expect("given").span(), format!("step {step} must be >= 1")));
            }
            if to < from {
                return Err(err(to_v.span(), format!("the range from {from} to {to} is empty")));
            }
            // In 128 bits: the span of two 64-bit ends does not fit in 64.
            let levels = (to as i128 - from as i128) / step as i128 + 1;
            if levels > MAX_LEVELS as i128 {
                return Err(err(span, format!("a grid of {levels} levels, more than the limit of {MAX_LEVELS}")));
            }
            Ok(Levels::Grid((from..=to).step_by(step as usize).map(Value::Int).collect()))
        }
        ["uniform"] => {
            let v = get("uniform").expect("present");
            let [low, high] = numbers(v, 2, "low, high")?[..] else { unreachable!() };
            random(Distribution::Uniform { low, high }, v)
        }
        ["normal"] => {
            let v = get("normal").expect("present");
            let [mean, std] = numbers(v, 2, "mean, standard deviation")?[..] else { unreachable!() };
            random(Distribution::Normal { mean, std }, v)
        }
        ["lognormal"] => {
            let v = get("lognormal").expect("present");
            let [mu, sigma] = numbers(v, 2, "mu, sigma of the logarithm")?[..] else { unreachable!() };
            random(Distribution::LogNormal { mu, sigma }, v)
        }
        ["integers"] => {
            let v = get("integers").expect("present");
            let ints: Option<Vec<i64>> =
                v.get_ref().as_array().filter(|a| a.len() == 2).and_then(|a| a.iter().map(|x| x.as_integer()).collect());
            let Some([low, high]) = ints.as_deref().map(|i| [i[0], i[1]]) else {
                return Err(err(v.span(), "integers is [lowest, highest], both integers".into()));
            };
            random(Distribution::Integers { low, high }, v)
        }
        _ => Err(err(
            span,
            format!(
                "give one of: a list, values = [...], linspace = [first, last, count], from/to(/step), uniform, normal, lognormal, integers (found {})",
                if keys.is_empty() { "nothing".to_string() } else { keys.join(", ") }
            ),
        )),
    }
}

fn metric(name: &str, m: &Spanned<RawMetric>, text: &str, path: &Path) -> Result<Metric> {
    let r = m.get_ref();
    let line = line_of(text, m.span().start);
    let err = |span: std::ops::Range<usize>, message: String| {
        Error::config(path, Some(line_of(text, span.start)), format!("metric '{name}': {message}"))
    };
    let given: Vec<(&str, &Spanned<String>)> = [
        ("final", &r.final_value),
        ("min", &r.min),
        ("max", &r.max),
        ("mean", &r.mean),
        ("rms", &r.rms),
        ("integral_abs", &r.integral_abs),
        ("first_time", &r.first_time),
        ("thesis", &r.thesis),
    ]
    .into_iter()
    .filter_map(|(k, v)| v.as_ref().map(|v| (k, v)))
    .collect();
    let [(kind, value)] = given.as_slice() else {
        return Err(err(
            m.span(),
            "give exactly one of final, min, max, mean, rms, integral_abs, first_time, thesis".into(),
        ));
    };
    let signal = value.get_ref().trim().to_string();
    let kind = match *kind {
        "final" => MetricKind::Final,
        "min" => MetricKind::Min,
        "max" => MetricKind::Max,
        "mean" => MetricKind::Mean,
        "rms" => MetricKind::Rms,
        "integral_abs" => MetricKind::IntegralAbs,
        "first_time" => {
            let condition = Condition::parse(&signal).map_err(|m| err(value.span(), m))?;
            return Ok(Metric {
                name: name.to_string(),
                signal: condition.signal.clone(),
                kind: MetricKind::FirstTime(condition),
                line,
            });
        }
        _ => {
            let index = ThesisIndex::parse(&signal).map_err(|m| err(value.span(), m))?;
            return Ok(Metric { name: name.to_string(), signal: String::new(), kind: MetricKind::Thesis(index), line });
        }
    };
    Ok(Metric { name: name.to_string(), signal, kind, line })
}
