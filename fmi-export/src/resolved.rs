//! Value references resolved once. A master passes the same value references call after call,
//! so an instance keeps what the references of its last two gets and of its last set stood
//! for, and looks them up again only when they change.

use crate::failure::CallResult;
use crate::model::Elements;
use crate::variable::{Causality, VarType, Variable};

/// The elements one value reference stands for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Span {
    /// The independent variable.
    Time,
    /// Elements `first..first + count` of table entry `var`.
    Elements {
        /// Index into [`crate::Model::variables`].
        var: usize,
        /// First element (row-major).
        first: usize,
        /// Number of elements.
        count: usize,
    },
}

impl Span {
    /// Number of values it stands for.
    pub fn len(&self) -> usize {
        match *self {
            Span::Time => 1,
            Span::Elements { count, .. } => count,
        }
    }

    /// Whether it stands for no value (an empty array).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Values `from..from + len` of a model's block of Float64 outputs or inputs (see
/// [`crate::Model::f64_outputs`]), the next `len` values of a call.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Run {
    /// First value in the block.
    pub from: usize,
    /// Number of values.
    pub len: usize,
}

/// What a list of value references of one type stands for, with what a get or set of it
/// needs to know, worked out once per list.
#[derive(Clone, Debug)]
pub struct Resolved<V> {
    vrs: Vec<u32>,
    ty: Option<VarType>,
    spans: Vec<Span>,
    /// The spans as the model sees them, if `time` is not among them.
    elements: Vec<Elements<V>>,
    has_time: bool,
    count: usize,
    /// The set phases (bits of the instance's settability table) in which every variable may
    /// be set.
    settable_in: u8,
    inputs_only: bool,
    /// Whether a variable declares a range its values must be checked against.
    ranged: bool,
    /// The spans as runs of the model's block, if every one is in it.
    runs: Vec<Run>,
    in_block: bool,
}

impl<V> Default for Resolved<V> {
    fn default() -> Self {
        Resolved {
            vrs: Vec::new(),
            ty: None,
            spans: Vec::new(),
            elements: Vec::new(),
            has_time: false,
            count: 0,
            settable_in: 0,
            inputs_only: false,
            ranged: false,
            runs: Vec::new(),
            in_block: false,
        }
    }
}

impl<V: Copy + 'static> Resolved<V> {
    /// Whether these are the resolved `vrs` of type `ty`.
    fn holds(&self, vrs: &[u32], ty: VarType) -> bool {
        self.ty == Some(ty) && self.vrs == vrs
    }

    /// Resolves `vrs` of type `ty`, one value reference at a time with `span`, unless they are
    /// the ones resolved last; `variables` is the model's table and `settable_in` its
    /// settability per variable and `block_offset` where each variable starts in the model's
    /// block of values (`None`, or no entry, if it is not in it). Allocates only while the
    /// lists grow.
    pub fn resolve(
        &mut self,
        vrs: &[u32],
        ty: VarType,
        span: impl Fn(u32) -> CallResult<Span>,
        variables: &[Variable<V>],
        settable_in: &[u8],
        block_offset: &[Option<usize>],
    ) -> CallResult<()> {
        if self.holds(vrs, ty) {
            return Ok(());
        }
        self.ty = None;
        self.spans.clear();
        self.count = 0;
        for &vr in vrs {
            let s = span(vr)?;
            self.count += s.len();
            // Consecutive elements of one variable (FMI 2.0 numbers every element) become one
            // span, one run of the model's block.
            match (self.spans.last_mut(), s) {
                (
                    Some(Span::Elements { var, first, count }),
                    Span::Elements { var: next_var, first: next_first, count: next_count },
                ) if *var == next_var && *first + *count == next_first => *count += next_count,
                _ => self.spans.push(s),
            }
        }
        self.elements.clear();
        self.has_time = false;
        self.settable_in = u8::MAX;
        self.inputs_only = true;
        self.ranged = false;
        self.runs.clear();
        self.in_block = true;
        for span in &self.spans {
            match *span {
                Span::Time => {
                    self.has_time = true;
                    self.settable_in = 0;
                    self.inputs_only = false;
                    self.in_block = false;
                }
                Span::Elements { var, first, count } => {
                    let variable = &variables[var];
                    self.elements.push(Elements { var: variable.id, first, len: count });
                    self.settable_in &= settable_in[var];
                    self.inputs_only &= variable.causality == Causality::Input;
                    self.ranged |= variable.min.is_some() || variable.max.is_some();
                    match (block_offset.get(var).copied().flatten(), self.runs.last_mut()) {
                        (None, _) => self.in_block = false,
                        // Variables that follow each other in the call and in the block make one run.
                        (Some(offset), Some(run)) if run.from + run.len == offset + first => run.len += count,
                        (Some(offset), _) => self.runs.push(Run { from: offset + first, len: count }),
                    }
                }
            }
        }
        self.vrs.clear();
        self.vrs.extend_from_slice(vrs);
        self.ty = Some(ty);
        Ok(())
    }

    /// The spans of the last [`Resolved::resolve`], in the order of its value references.
    pub fn spans(&self) -> &[Span] {
        &self.spans
    }

    /// The same as the model sees them, unless `time` is among them.
    pub fn elements(&self) -> Option<&[Elements<V>]> {
        (!self.has_time).then_some(&self.elements)
    }

    /// The same as runs of the model's block, if every one is in it.
    pub fn runs(&self) -> Option<&[Run]> {
        self.in_block.then_some(&self.runs)
    }

    /// Number of values behind all of them.
    pub fn count(&self) -> usize {
        self.count
    }

    /// Whether every variable may be set in the set phase with bit `phase_bit`.
    pub fn settable_in(&self, phase_bit: u8) -> bool {
        self.settable_in & phase_bit != 0
    }

    /// Whether every variable is an input.
    pub fn inputs_only(&self) -> bool {
        self.inputs_only
    }

    /// Whether some variable declares a range.
    pub fn ranged(&self) -> bool {
        self.ranged
    }
}

/// The last two lists used, a new list taking the place of the one used less recently. A
/// master whose algorithm reads a unit's feedthrough outputs apart from the others (after
/// setting its inputs) and the rest after the step alternates between two lists at every step;
/// with one list kept, every such call would look its references up again.
#[derive(Clone, Debug)]
pub struct LastTwo<V> {
    lists: [Resolved<V>; 2],
    /// Which of `lists` was used last.
    newest: usize,
}

impl<V> Default for LastTwo<V> {
    fn default() -> Self {
        LastTwo { lists: [Resolved::default(), Resolved::default()], newest: 0 }
    }
}

impl<V: Copy + 'static> LastTwo<V> {
    /// The list that holds `vrs` of type `ty`, or else the one used less recently after
    /// `resolve` (a [`Resolved::resolve`] of them) filled it.
    pub fn find_or(
        &mut self,
        vrs: &[u32],
        ty: VarType,
        resolve: impl FnOnce(&mut Resolved<V>) -> CallResult<()>,
    ) -> CallResult<&Resolved<V>> {
        let at = match self.lists.iter().position(|list| list.holds(vrs, ty)) {
            Some(at) => at,
            None => {
                let older = 1 - self.newest;
                resolve(&mut self.lists[older])?;
                older
            }
        };
        self.newest = at;
        Ok(&self.lists[at])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::failure::Failure;
    use std::cell::Cell;

    const TABLE: &[Variable<char>] = &[
        Variable::float64('a', "a", Causality::Output),
        Variable::float64('b', "b", Causality::Input).shape(&[5]),
        Variable::float64('c', "c", Causality::Input).shape(&[3]),
        Variable::float64('d', "d", Causality::Output),
        Variable::float64('e', "e", Causality::Parameter).shape(&[3]).range(0.0, 1.0),
    ];
    const SETTABLE_IN: [u8; 5] = [0, 0b110, 0b111, 0, 0b011];
    const NOT_IN_A_BLOCK: [Option<usize>; 5] = [None; 5];

    #[test]
    fn repeated_references_are_resolved_once() {
        let lookups = Cell::new(0);
        let span = |vr: u32| {
            lookups.set(lookups.get() + 1);
            match vr {
                0 => Ok(Span::Time),
                9 => Err(Failure::error("unknown value reference 9")),
                _ => Ok(Span::Elements { var: vr as usize, first: 0, count: 3 }),
            }
        };
        let mut r = Resolved::default();
        r.resolve(&[0, 2, 4], VarType::Float64, span, TABLE, &SETTABLE_IN, &NOT_IN_A_BLOCK).unwrap();
        assert_eq!(r.count(), 7);
        assert_eq!(r.spans()[1], Span::Elements { var: 2, first: 0, count: 3 });
        assert_eq!(r.elements(), None, "time is not a model variable");
        r.resolve(&[0, 2, 4], VarType::Float64, span, TABLE, &SETTABLE_IN, &NOT_IN_A_BLOCK).unwrap();
        assert_eq!(lookups.get(), 3);
        // Other references, or the same ones as another type, are looked up again.
        r.resolve(&[0, 2, 4], VarType::Int32, span, TABLE, &SETTABLE_IN, &NOT_IN_A_BLOCK).unwrap();
        r.resolve(&[2], VarType::Int32, span, TABLE, &SETTABLE_IN, &NOT_IN_A_BLOCK).unwrap();
        assert_eq!((lookups.get(), r.count()), (7, 3));
        // Consecutive elements of one variable are one span; others stay apart.
        let element = |vr: u32| Ok(Span::Elements { var: (vr / 10) as usize, first: (vr % 10) as usize, count: 1 });
        r.resolve(&[10, 11, 12, 14, 20, 21, 11], VarType::Float64, element, TABLE, &SETTABLE_IN, &NOT_IN_A_BLOCK)
            .unwrap();
        let expected = [(1, 0, 3), (1, 4, 1), (2, 0, 2), (1, 1, 1)].map(|(var, first, count)| Span::Elements {
            var,
            first,
            count,
        });
        assert_eq!((r.spans(), r.count()), (&expected[..], 7));
        let model_sees =
            [('b', 0, 3), ('b', 4, 1), ('c', 0, 2), ('b', 1, 1)].map(|(var, first, len)| Elements { var, first, len });
        assert_eq!(r.elements(), Some(&model_sees[..]));
        // A failure leaves nothing behind to reuse.
        assert!(r.resolve(&[2, 9], VarType::Int32, span, TABLE, &SETTABLE_IN, &NOT_IN_A_BLOCK).is_err());
        assert!(r.resolve(&[2, 9], VarType::Int32, span, TABLE, &SETTABLE_IN, &NOT_IN_A_BLOCK).is_err());
        assert_eq!(lookups.get(), 11);
    }

    #[test]
    fn two_lists_taken_in_turns_are_resolved_once_each() {
        let lookups = Cell::new(0);
        let span = |vr: u32| {
            lookups.set(lookups.get() + 1);
            Ok(Span::Elements { var: vr as usize, first: 0, count: 1 })
        };
        let mut last = LastTwo::default();
        let mut count = |vrs: &[u32]| {
            last.find_or(vrs, VarType::Float64, |r| {
                r.resolve(vrs, VarType::Float64, span, TABLE, &SETTABLE_IN, &NOT_IN_A_BLOCK)
            })
            .map(|r| r.spans().len())
        };
        for _ in 0..10 {
            assert_eq!(count(&[0, 3]).unwrap(), 2);
            assert_eq!(count(&[1]).unwrap(), 1);
        }
        assert_eq!(lookups.get(), 3);
        // A third list takes the place of the one used less recently (here [0, 3]), which is
        // then looked up again; it replaces [2, 4, 1], as [1] was used after it.
        assert_eq!(count(&[2, 4, 1]).unwrap(), 3);
        assert_eq!(count(&[1]).unwrap(), 1);
        assert_eq!(lookups.get(), 6);
        assert_eq!(count(&[0, 3]).unwrap(), 2);
        assert_eq!(count(&[1]).unwrap(), 1);
        assert_eq!(lookups.get(), 8);
        assert_eq!(count(&[2, 4, 1]).unwrap(), 3);
        assert_eq!(lookups.get(), 11);
        // A failed list is not kept.
        let failing = |_: u32| Err(Failure::error("unknown value reference 9"));
        let resolve =
            |r: &mut Resolved<char>| r.resolve(&[9], VarType::Float64, failing, TABLE, &SETTABLE_IN, &NOT_IN_A_BLOCK);
        assert!(last.find_or(&[9], VarType::Float64, resolve).is_err());
        assert!(last.find_or(&[9], VarType::Float64, resolve).is_err());
    }

    #[test]
    fn variables_that_follow_each_other_in_the_block_are_one_run() {
        // a (1 element) at 0, d (1) at 1, b (5) at 2; c and e are elsewhere.
        let offsets = [Some(0), Some(2), None, Some(1), None];
        let span = |vr: u32| Ok(Span::Elements { var: vr as usize, first: 0, count: TABLE[vr as usize].len() });
        let mut r = Resolved::default();
        r.resolve(&[0, 3, 1], VarType::Float64, span, TABLE, &SETTABLE_IN, &offsets).unwrap();
        assert_eq!(r.runs(), Some(&[Run { from: 0, len: 7 }][..]));
        r.resolve(&[1, 0], VarType::Float64, span, TABLE, &SETTABLE_IN, &offsets).unwrap();
        assert_eq!(r.runs(), Some(&[Run { from: 2, len: 5 }, Run { from: 0, len: 1 }][..]));
        // Elements of a variable continue a run only where they continue it in the block.
        let element = |vr: u32| Ok(Span::Elements { var: (vr / 10) as usize, first: (vr % 10) as usize, count: 1 });
        r.resolve(&[30, 11, 12, 14], VarType::Float64, element, TABLE, &SETTABLE_IN, &offsets).unwrap();
        assert_eq!(r.runs(), Some(&[Run { from: 1, len: 1 }, Run { from: 3, len: 2 }, Run { from: 6, len: 1 }][..]));
        r.resolve(&[30, 10], VarType::Float64, element, TABLE, &SETTABLE_IN, &offsets).unwrap();
        assert_eq!(r.runs(), Some(&[Run { from: 1, len: 2 }][..]));
        // One variable elsewhere (or time) and the call is not read from the block.
        r.resolve(&[0, 2], VarType::Float64, span, TABLE, &SETTABLE_IN, &offsets).unwrap();
        assert_eq!(r.runs(), None);
        let time = |vr: u32| if vr == 9 { Ok(Span::Time) } else { span(vr) };
        r.resolve(&[0, 9], VarType::Float64, time, TABLE, &SETTABLE_IN, &offsets).unwrap();
        assert_eq!(r.runs(), None);
    }

    #[test]
    fn what_a_set_needs_is_worked_out_for_the_whole_list() {
        let span =
            |vr: u32| Ok(if vr == 0 { Span::Time } else { Span::Elements { var: vr as usize, first: 0, count: 1 } });
        let mut r = Resolved::default();
        r.resolve(&[1, 2], VarType::Float64, span, TABLE, &SETTABLE_IN, &NOT_IN_A_BLOCK).unwrap();
        assert!(r.inputs_only() && !r.ranged());
        assert_eq!([0b001, 0b010, 0b100].map(|bit| r.settable_in(bit)), [false, true, true]);
        r.resolve(&[2, 4], VarType::Float64, span, TABLE, &SETTABLE_IN, &NOT_IN_A_BLOCK).unwrap();
        assert!(!r.inputs_only() && r.ranged());
        assert_eq!([0b001, 0b010, 0b100].map(|bit| r.settable_in(bit)), [true, true, false]);
        r.resolve(&[2, 0], VarType::Float64, span, TABLE, &SETTABLE_IN, &NOT_IN_A_BLOCK).unwrap();
        assert!(!r.inputs_only());
        assert_eq!([0b001, 0b010, 0b100].map(|bit| r.settable_in(bit)), [false; 3]);
    }
}
