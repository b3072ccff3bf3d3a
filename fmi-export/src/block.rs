//! The one block mechanism: a model may keep its Float64 outputs, and lend its Float64 inputs,
//! as one `[f64]` block each, holding the variables of that causality one after another in
//! table order, each one's elements row-major. Where each variable sits comes from the table
//! alone ([`BlockLayout`]); the layer computes it once per instance and hands it to the model with
//! every block call, so neither side writes an offset or a length by hand.

use std::ops::Range;

use crate::variable::{Causality, VarType, Variable};

/// Where the Float64 variables of one causality sit in a block of them in table order.
#[derive(Clone, Debug)]
pub struct BlockLayout<V: 'static> {
    /// The variables in the block, in table order, each with its values' place.
    parts: Vec<(V, Range<usize>)>,
    /// Per table entry, where its values start, if it is in the block.
    offsets: Vec<Option<usize>>,
    len: usize,
}

impl<V: Copy + PartialEq + 'static> BlockLayout<V> {
    /// The block of the Float64 variables of `causality` in `variables`.
    pub fn new(variables: &[Variable<V>], causality: Causality) -> Self {
        let mut layout = BlockLayout { parts: Vec::new(), offsets: Vec::with_capacity(variables.len()), len: 0 };
        for var in variables {
            let in_block = var.ty == VarType::Float64 && var.causality == causality;
            layout.offsets.push(in_block.then_some(layout.len));
            if in_block {
                layout.parts.push((var.id, layout.len..layout.len + var.len()));
                layout.len += var.len();
            }
        }
        layout
    }

    /// How many values the block holds.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether the block holds no value.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Per table entry, where its values start in the block, if it is in it.
    pub fn offsets(&self) -> &[Option<usize>] {
        &self.offsets
    }

    /// Where the values of `var` sit, if it is in the block.
    pub fn range(&self, var: V) -> Option<Range<usize>> {
        self.parts.iter().find(|(id, _)| *id == var).map(|(_, range)| range.clone())
    }

    /// The parts of `block` (which must be [`BlockLayout::len`] long) to read in table order
    /// (see [`InOrder`]).
    pub fn in_order<'a>(&'a self, block: &'a [f64]) -> InOrder<'a, V, &'a [f64]> {
        InOrder { parts: self.parts.iter(), block, known: false }
    }

    /// [`BlockLayout::in_order`] for a model that found its list to be the layout's before
    /// ([`InOrder::is_done`] after taking every part): the parts are taken one after another
    /// without checking each again.
    pub fn in_order_known<'a>(&'a self, block: &'a [f64]) -> InOrder<'a, V, &'a [f64]> {
        InOrder { parts: [].iter(), block, known: true }
    }

    /// [`BlockLayout::in_order`] to fill.
    pub fn in_order_mut<'a>(&'a self, block: &'a mut [f64]) -> InOrder<'a, V, &'a mut [f64]> {
        InOrder { parts: self.parts.iter(), block, known: false }
    }

    /// Each variable of the block with its values in `block` (which must be [`BlockLayout::len`]
    /// long), in table order.
    pub fn parts<'a>(&'a self, block: &'a [f64]) -> impl Iterator<Item = (V, &'a [f64])> + 'a {
        self.parts.iter().map(move |(var, range)| (*var, &block[range.clone()]))
    }

    /// [`BlockLayout::parts`] to fill.
    pub fn parts_mut<'a>(&'a self, block: &'a mut [f64]) -> impl Iterator<Item = (V, &'a mut [f64])> + 'a {
        let mut rest = block;
        self.parts.iter().map(move |(var, range)| {
            let (values, tail) = std::mem::take(&mut rest).split_at_mut(range.len());
            rest = tail;
            (*var, values)
        })
    }

    /// `block` made [`BlockLayout::len`] long (keeping its allocation), for the model to fill.
    pub fn sized<'a>(&self, block: &'a mut Vec<f64>) -> &'a mut [f64] {
        block.resize(self.len, 0.0);
        block
    }
}

/// The parts of a block, taken in table order by a model that lists the block's variables in
/// that order in straight-line code: each take names the variable and the length the model
/// expects next and gets that part where the layout puts it. The model's list is checked as it
/// is walked, and its copies, each of a length known where it is written, need no loop whose
/// dispatch the processor would have to predict.
pub struct InOrder<'a, V: 'static, B> {
    parts: std::slice::Iter<'a, (V, Range<usize>)>,
    block: B,
    /// Whether the parts are known to be the ones taken, the next at the front of `block`.
    known: bool,
}

impl<V: Copy + PartialEq, B> InOrder<'_, V, B> {
    /// Whether the next part is `var` with `len` values (skipping it).
    #[inline(always)]
    pub fn next_is(&mut self, var: V, len: usize) -> bool {
        self.next_range(var, len).is_some()
    }

    #[inline(always)]
    fn next_range(&mut self, var: V, len: usize) -> Option<Range<usize>> {
        let (id, range) = self.parts.next()?;
        (*id == var && range.len() == len).then(|| range.clone())
    }

    /// Whether every part has been taken.
    pub fn is_done(&self) -> bool {
        self.parts.len() == 0
    }
}

impl<'a, V: Copy + PartialEq> InOrder<'a, V, &'a [f64]> {
    /// The values of the next part, if it is `var` with `len` values.
    #[inline(always)]
    pub fn take(&mut self, var: V, len: usize) -> Option<&'a [f64]> {
        if self.known {
            let (values, rest) = self.block.split_at_checked(len)?;
            self.block = rest;
            return Some(values);
        }
        let range = self.next_range(var, len)?;
        self.block.get(range)
    }
}

impl<V: Copy + PartialEq> InOrder<'_, V, &mut [f64]> {
    /// The values of the next part to fill, if it is `var` with `len` values.
    #[inline(always)]
    pub fn take(&mut self, var: V, len: usize) -> Option<&mut [f64]> {
        let range = self.next_range(var, len)?;
        self.block.get_mut(range)
    }
}

/// Copies `from` into `to`, of the same length. The short arrays of a block (scalars, vectors
/// of three and four) are copied in place, where a library copy's set-up would cost more than
/// the copy.
#[inline(always)]
pub fn copy_values(from: &[f64], to: &mut [f64]) {
    match (to.len(), from.len()) {
        (1, 1) => to[0] = from[0],
        (3, 3) => to[..3].copy_from_slice(&from[..3]),
        (4, 4) => to[..4].copy_from_slice(&from[..4]),
        _ => to.copy_from_slice(from),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    static TABLE: &[Variable<char>] = &[
        Variable::float64('k', "k", Causality::Parameter),
        Variable::float64('u', "u", Causality::Input).shape(&[3]),
        Variable::float64('y', "y", Causality::Output).shape(&[2, 2]),
        Variable::of_type('n', "n", VarType::Int32, Causality::Output),
        Variable::float64('z', "z", Causality::Output),
    ];

    #[test]
    fn the_block_holds_the_variables_of_its_causality_in_table_order() {
        let outputs = BlockLayout::new(TABLE, Causality::Output);
        assert_eq!(outputs.len(), 5);
        assert_eq!(outputs.offsets(), &[None, None, Some(0), None, Some(4)]);
        assert_eq!((outputs.range('y'), outputs.range('z'), outputs.range('n')), (Some(0..4), Some(4..5), None));
        let mut block = Vec::new();
        for (var, values) in outputs.parts_mut(outputs.sized(&mut block)) {
            values.fill(var as u32 as f64);
        }
        let y = f64::from(b'y');
        assert_eq!(block, [y, y, y, y, f64::from(b'z')]);
        let mut in_order = outputs.in_order_mut(&mut block);
        assert_eq!(in_order.take('y', 4).map(|values| values.len()), Some(4));
        assert!(!in_order.is_done());
        assert_eq!(in_order.take('z', 2), None, "z has one value");
        assert!(in_order.is_done());
        let mut in_order = outputs.in_order(&block);
        assert_eq!((in_order.take('z', 1), in_order.take('y', 4)), (None, None), "y comes first");
        let mut in_order = outputs.in_order(&block);
        assert!(in_order.next_is('y', 4) && in_order.next_is('z', 1) && in_order.is_done());
        // Once known, the parts follow each other from the start.
        let mut known = outputs.in_order_known(&block);
        assert_eq!((known.take('y', 4), known.take('z', 1)), (Some(&block[..4]), Some(&block[4..])));
        assert_eq!(known.take('z', 1), None, "nothing is left");
        let lens: Vec<(char, usize)> = outputs.parts(&block).map(|(var, v)| (var, v.len())).collect();
        assert_eq!(lens, [('y', 4), ('z', 1)]);
        for len in 0..10 {
            let from: Vec<f64> = (0..len).map(f64::from).collect();
            let mut to = vec![-1.0; len as usize];
            copy_values(&from, &mut to);
            assert_eq!(to, from);
        }
        let inputs = BlockLayout::new(TABLE, Causality::Input);
        assert_eq!((inputs.len(), inputs.offsets()), (3, &[None, Some(0), None, None, None][..]));
    }
}
