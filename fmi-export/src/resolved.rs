//! Value references resolved once. A master passes the same value references call after call,
//! so an instance keeps what the references of its last get and of its last set stood for, and
//! looks them up again only when they change.

use crate::instance::CallResult;
use crate::variable::VarType;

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

/// What a list of value references of one type stands for.
#[derive(Clone, Debug, Default)]
pub struct Resolved {
    vrs: Vec<u32>,
    ty: Option<VarType>,
    spans: Vec<Span>,
    count: usize,
}

impl Resolved {
    /// Resolves `vrs` of type `ty`, one value reference at a time with `span`, unless they are
    /// the ones resolved last. Allocates only while the lists grow.
    pub fn resolve(
        &mut self,
        vrs: &[u32],
        ty: VarType,
        span: impl Fn(u32) -> CallResult<Span>,
    ) -> CallResult<()> {
        if self.ty == Some(ty) && self.vrs == vrs {
            return Ok(());
        }
        self.ty = None;
        self.spans.clear();
        self.count = 0;
        for &vr in vrs {
            let s = span(vr)?;
            self.count += s.len();
            // Consecutive elements of one variable (FMI 2.0 numbers every element) become one
            // span, read or written with one model call.
            match (self.spans.last_mut(), s) {
                (
                    Some(Span::Elements { var, first, count }),
                    Span::Elements { var: next_var, first: next_first, count: next_count },
                ) if *var == next_var && *first + *count == next_first => *count += next_count,
                _ => self.spans.push(s),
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

    /// Number of values behind all of them.
    pub fn count(&self) -> usize {
        self.count
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::instance::Failure;
    use std::cell::Cell;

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
        r.resolve(&[0, 2, 4], VarType::Float64, span).unwrap();
        assert_eq!(r.count(), 7);
        assert_eq!(r.spans()[1], Span::Elements { var: 2, first: 0, count: 3 });
        r.resolve(&[0, 2, 4], VarType::Float64, span).unwrap();
        assert_eq!(lookups.get(), 3);
        // Other references, or the same ones as another type, are looked up again.
        r.resolve(&[0, 2, 4], VarType::Int32, span).unwrap();
        r.resolve(&[2], VarType::Int32, span).unwrap();
        assert_eq!((lookups.get(), r.count()), (7, 3));
        // Consecutive elements of one variable are one span; others stay apart.
        let element = |vr: u32| Ok(Span::Elements { var: (vr / 10) as usize, first: (vr % 10) as usize, count: 1 });
        r.resolve(&[10, 11, 12, 14, 20, 21, 11], VarType::Float64, element).unwrap();
        let expected = [(1, 0, 3), (1, 4, 1), (2, 0, 2), (1, 1, 1)]
            .map(|(var, first, count)| Span::Elements { var, first, count });
        assert_eq!((r.spans(), r.count()), (&expected[..], 7));
        // A failure leaves nothing behind to reuse.
        assert!(r.resolve(&[2, 9], VarType::Int32, span).is_err());
        assert!(r.resolve(&[2, 9], VarType::Int32, span).is_err());
        assert_eq!(lookups.get(), 11);
    }
}
