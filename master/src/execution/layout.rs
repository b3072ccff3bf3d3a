//! How the values of a run are laid out: per unit and direction, one buffer of value
//! references and values per type (feedthrough outputs first, so reading them is one call on
//! a prefix), the element copies along connections merged into runs ([`Link`]), and the
//! recorded columns ([`Columns`]). Everything here is decided by the builder; the loop only
//! copies numbers and calls units with these slices.

use super::setup::Affine;
use quadfmi_fmi_import::description::{ModelDescription, VarType};
use quadfmi_fmi_import::error::{Error, ErrorKind, Result};
use quadfmi_fmi_import::slave::Slave;
use quadfmi_fmi_import::variables::{self, Value};

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub(super) enum Ty {
    F64,
    I32,
    Bool,
    Str,
}

pub(super) fn ty_of(t: VarType) -> Option<Ty> {
    match t {
        VarType::Float64 => Some(Ty::F64),
        VarType::Int32 => Some(Ty::I32),
        VarType::Boolean => Some(Ty::Bool),
        VarType::String => Some(Ty::Str),
        VarType::Unsupported(_) => None,
    }
}

/// Value references and values of one type; the first `ft_vrs` references (`ft_values`
/// values) are the feedthrough outputs.
#[derive(Debug, Default, Clone)]
pub(super) struct Typed<T> {
    pub(super) vrs: Vec<u32>,
    pub(super) values: Vec<T>,
    pub(super) ft_vrs: usize,
    pub(super) ft_values: usize,
}

/// Where a value lies in a unit's buffers: the buffer of its type and its index there.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) struct Slot {
    pub(super) ty: Ty,
    pub(super) at: usize,
}

/// The buffers of one unit in one direction.
#[derive(Debug, Default, Clone)]
pub(super) struct Ports {
    pub(super) f: Typed<f64>,
    pub(super) i: Typed<i32>,
    pub(super) b: Typed<bool>,
    pub(super) s: Typed<String>,
    // Where each variable's values start, by variable index: a table as long as the
    // description once anything is added (a map cost a tenth of a 10^6-output set-up).
    pub(super) offsets: Vec<Option<Slot>>,
}

impl Ports {
    pub(super) fn is_empty(&self) -> bool {
        self.f.vrs.is_empty() && self.i.vrs.is_empty() && self.b.vrs.is_empty() && self.s.vrs.is_empty()
    }

    /// Whether `part` of the buffers holds anything.
    pub(super) fn has(&self, part: Part) -> bool {
        match part {
            Part::All => !self.is_empty(),
            Part::Feedthrough => self.f.ft_vrs + self.i.ft_vrs + self.b.ft_vrs + self.s.ft_vrs > 0,
            Part::Rest => {
                self.f.vrs.len() > self.f.ft_vrs
                    || self.i.vrs.len() > self.i.ft_vrs
                    || self.b.vrs.len() > self.b.ft_vrs
                    || self.s.vrs.len() > self.s.ft_vrs
            }
        }
    }

    /// Adds variable `var` (all its elements) with its initial values; returns nothing if present.
    pub(super) fn add(&mut self, md: &ModelDescription, var: usize, feedthrough: bool) -> Result<()> {
        if self.offsets.get(var).is_some_and(Option::is_some) {
            return Ok(());
        }
        let v = &md.variables[var];
        let n = md.element_count(var)?;
        let ty = ty_of(v.ty).ok_or_else(|| {
            Error::new(
                ErrorKind::Config,
                format!("variable '{}' has type {}, which the master does not exchange", v.name, v.ty),
            )
        })?;
        macro_rules! push {
            ($typed:expr, $parse:expr) => {{
                let t = &mut $typed;
                let offset = t.values.len();
                t.vrs.push(v.vr);
                for e in 0..n {
                    t.values.push($parse(v.start.get(e).or(v.start.first())));
                }
                if feedthrough {
                    t.ft_vrs = t.vrs.len();
                    t.ft_values = t.values.len();
                }
                offset
            }};
        }
        let offset = match ty {
            Ty::F64 => push!(self.f, variables::parse_start_f64),
            Ty::I32 => push!(self.i, variables::parse_start_i32),
            Ty::Bool => push!(self.b, variables::parse_start_bool),
            Ty::Str => push!(self.s, |s: Option<&String>| s.cloned().unwrap_or_default()),
        };
        if self.offsets.len() <= var {
            self.offsets.resize(md.variables.len().max(var + 1), None);
        }
        self.offsets[var] = Some(Slot { ty, at: offset });
        Ok(())
    }

    /// Where element `element` of variable `var` is, if the variable is laid out here.
    pub(super) fn slot(&self, var: usize, element: usize) -> Option<Slot> {
        self.offsets.get(var).copied().flatten().map(|start| Slot { ty: start.ty, at: start.at + element })
    }

    pub(super) fn set_value(&mut self, slot: Slot, value: &Value) {
        match slot.ty {
            Ty::F64 => self.f.values[slot.at] = value.as_f64().unwrap_or(0.0),
            Ty::I32 => self.i.values[slot.at] = value.as_i32().unwrap_or(0),
            Ty::Bool => self.b.values[slot.at] = matches!(value, Value::Bool(true)),
            Ty::Str => {
                if let Value::Str(s) = value {
                    self.s.values[slot.at] = s.clone();
                }
            }
        }
    }
}

// Inlined, as are `get_all`, `transfer` and the `Execution` methods that use them: they run for
// every unit at every event tick, where a call would cost about as much as their work.
#[inline(always)]
pub(super) fn set_all(slave: &mut dyn Slave, p: &Ports) -> Result<()> {
    if !p.f.vrs.is_empty() {
        slave.set_f64(&p.f.vrs, &p.f.values)?;
    }
    if !p.i.vrs.is_empty() {
        slave.set_i32(&p.i.vrs, &p.i.values)?;
    }
    if !p.b.vrs.is_empty() {
        slave.set_bool(&p.b.vrs, &p.b.values)?;
    }
    if !p.s.vrs.is_empty() {
        slave.set_string(&p.s.vrs, &p.s.values)?;
    }
    Ok(())
}

/// Which of a unit's outputs a read covers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Part {
    /// Every output.
    All,
    /// The feedthrough outputs (a prefix of the buffers).
    Feedthrough,
    /// The others (the rest of the buffers).
    Rest,
}

#[inline(always)]
pub(super) fn get_all(slave: &mut dyn Slave, p: &mut Ports, part: Part) -> Result<()> {
    macro_rules! get {
        ($typed:expr, $call:ident) => {{
            let t = &mut $typed;
            if !t.vrs.is_empty() {
                let (vrs, values) = match part {
                    Part::All => (0..t.vrs.len(), 0..t.values.len()),
                    Part::Feedthrough => (0..t.ft_vrs, 0..t.ft_values),
                    Part::Rest => (t.ft_vrs..t.vrs.len(), t.ft_values..t.values.len()),
                };
                if !vrs.is_empty() {
                    slave.$call(&t.vrs[vrs], &mut t.values[values])?;
                }
            }
        }};
    }
    get!(p.f, get_f64);
    get!(p.i, get_i32);
    get!(p.b, get_bool);
    get!(p.s, get_string);
    Ok(())
}

/// A copy of `len` consecutive values from a source unit's output buffer to a target unit's
/// input buffer: the element connections between two units that are consecutive on both
/// sides (a vector, or variables laid out in the same order) make one link. A link of Real
/// values may carry a transform, applied to each value; only links with equal transforms
/// (or none) are merged.
#[derive(Debug, Clone, Copy)]
pub(super) struct Link {
    pub(super) src: usize,
    pub(super) ty: Ty,
    pub(super) from: usize,
    pub(super) to: usize,
    pub(super) len: usize,
    pub(super) lcm: u64,
    pub(super) transform: Option<Affine>,
}

impl Link {
    /// Extends this link by `next` if `next` continues it on both sides.
    pub(super) fn absorb(&mut self, next: &Link) -> bool {
        let continues = next.src == self.src
            && next.ty == self.ty
            && next.lcm == self.lcm
            && next.transform == self.transform
            && next.from == self.from + self.len
            && next.to == self.to + self.len;
        if continues {
            self.len += next.len;
        }
        continues
    }
}

/// Element links merged into as few runs as possible. Every input element has one source, so
/// the order of the copies does not matter.
pub(super) fn merge_links(mut links: Vec<Link>) -> Vec<Link> {
    links.sort_by_key(|l| (l.src, l.ty, l.from));
    let mut merged: Vec<Link> = Vec::with_capacity(links.len());
    for l in links {
        if !merged.last_mut().is_some_and(|last| last.absorb(&l)) {
            merged.push(l);
        }
    }
    merged
}

/// Which of a unit's buffers a recorded column reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Place {
    Out,
    In,
    Extra,
}

/// Recorded columns: `len` consecutive values of one of a unit's buffers, in consecutive
/// columns of the row (columns that continue each other on both sides make one).
#[derive(Debug, Clone, Copy)]
pub(super) struct Columns {
    pub(super) unit: usize,
    pub(super) place: Place,
    pub(super) ty: Ty,
    pub(super) from: usize,
    pub(super) len: usize,
}

impl Columns {
    /// Extends these columns by the value at `next` if it is the next one of the same buffer.
    pub(super) fn absorb(&mut self, unit: usize, place: Place, Slot { ty, at }: Slot) -> bool {
        let continues = unit == self.unit && place == self.place && ty == self.ty && at == self.from + self.len;
        if continues {
            self.len += 1;
        }
        continues
    }

    /// The buffer these columns are part of, of the units' `outputs`, `inputs` and `extras`.
    pub(super) fn buffer<'a>(&self, outputs: &'a [Ports], inputs: &'a [Ports], extras: &'a [Ports]) -> &'a Ports {
        match self.place {
            Place::Out => &outputs[self.unit],
            Place::In => &inputs[self.unit],
            Place::Extra => &extras[self.unit],
        }
    }

    /// Writes the recorded values into `row` (as long as the columns), as numbers.
    pub(super) fn write(&self, ports: &Ports, row: &mut [f64]) {
        let values = self.from..self.from + self.len;
        match self.ty {
            Ty::F64 => row.copy_from_slice(&ports.f.values[values]),
            Ty::I32 => row.iter_mut().zip(&ports.i.values[values]).for_each(|(v, x)| *v = f64::from(*x)),
            Ty::Bool => row.iter_mut().zip(&ports.b.values[values]).for_each(|(v, x)| *v = f64::from(u8::from(*x))),
            Ty::Str => row.fill(f64::NAN),
        }
    }
}

/// Copies the values of `links` into `inputs`; with `tick`, only links due at that tick.
/// Returns whether any value changed (bit for bit, so that -0.0 and NaN payloads count).
#[inline(always)]
pub(super) fn transfer(links: &[Link], outputs: &[Ports], inputs: &mut Ports, tick: Option<u64>) -> bool {
    let mut changed = false;
    for l in links {
        if let Some(k) = tick {
            if k % l.lcm != 0 {
                continue;
            }
        }
        let src = &outputs[l.src];
        let (from, to) = (l.from..l.from + l.len, l.to..l.to + l.len);
        changed |= match l.ty {
            Ty::F64 => match &l.transform {
                None => copy_bits(&src.f.values[from], &mut inputs.f.values[to]),
                Some(a) => copy_transformed(a, &src.f.values[from], &mut inputs.f.values[to]),
            },
            Ty::I32 => copy_changed(&src.i.values[from], &mut inputs.i.values[to]),
            Ty::Bool => copy_changed(&src.b.values[from], &mut inputs.b.values[to]),
            Ty::Str => copy_strings(&src.s.values[from], &mut inputs.s.values[to]),
        };
    }
    changed
}

/// Copies `from` into `to` if they differ bit for bit; whether they did.
fn copy_bits(from: &[f64], to: &mut [f64]) -> bool {
    let changed = from.iter().zip(&*to).any(|(a, b)| a.to_bits() != b.to_bits());
    if changed {
        to.copy_from_slice(from);
    }
    changed
}

/// Writes `a` of each value of `from` into `to`; whether any changed, bit for bit.
fn copy_transformed(a: &Affine, from: &[f64], to: &mut [f64]) -> bool {
    let mut changed = false;
    for (x, y) in from.iter().zip(to) {
        let v = a.apply(*x);
        if v.to_bits() != y.to_bits() {
            changed = true;
            *y = v;
        }
    }
    changed
}

/// Copies `from` into `to` if they differ; whether they did.
fn copy_changed<T: Copy + PartialEq>(from: &[T], to: &mut [T]) -> bool {
    let changed = from != to;
    if changed {
        to.copy_from_slice(from);
    }
    changed
}

/// Copies the strings of `from` that differ into `to` (reusing its buffers); whether any did.
fn copy_strings(from: &[String], to: &mut [String]) -> bool {
    let mut changed = false;
    for (a, b) in from.iter().zip(to) {
        if a != b {
            changed = true;
            b.clone_from(a);
        }
    }
    changed
}
