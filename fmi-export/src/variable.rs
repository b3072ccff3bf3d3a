//! The variable table: one description per model variable, from which both the
//! FMI 2.0 and FMI 3.0 modelDescription.xml and the value-reference maps are derived.
//!
//! A variable may be a scalar, a vector (`shape = &[3]`) or a matrix (`shape = &[3, 3]`,
//! elements in row-major order). FMI 2.0 sees one scalar variable per element, named with the
//! structured convention (`R[1,1]`, `x[2]`); FMI 3.0 sees one array variable.

pub use quadfmi_fmi_types::{Causality, Initial, VarType, Variability};

/// One entry of a model's variable table. `V` is the model's own identifier type
/// (usually a fieldless enum), handed back to the model on every get and set.
#[derive(Clone, Debug)]
pub struct Variable<V: 'static> {
    /// The model's identifier for this variable.
    pub id: V,
    /// Name without index brackets, e.g. `"R"` or `"position"`.
    pub name: &'static str,
    /// One-line description.
    pub description: &'static str,
    /// Value type.
    pub ty: VarType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// `initial`; `None` leaves it to the standard's default for the causality/variability pair.
    pub initial: Option<Initial>,
    /// Array shape; empty for scalars. Matrices are row-major.
    pub shape: &'static [usize],
    /// SI unit name from [`crate::units`], e.g. `"rad/s"`; `None` for dimensionless or non-real.
    pub unit: Option<&'static str>,
    /// Display unit, e.g. `"rpm"` or `"deg"`; must be one the unit catalogue defines for `unit`.
    pub display_unit: Option<&'static str>,
    /// Lower bound (Float64 and Int32 only).
    pub min: Option<f64>,
    /// Upper bound (Float64 and Int32 only).
    pub max: Option<f64>,
    /// For outputs: the inputs (by id) this output depends on directly at the same instant.
    /// An empty list declares no direct feedthrough.
    pub depends_on: &'static [V],
}

impl<V: Copy + 'static> Variable<V> {
    /// Number of scalar elements (1 for a scalar).
    pub fn len(&self) -> usize {
        self.shape.iter().product()
    }

    /// True for a variable with no elements (never the case for a valid table).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// A scalar Float64 variable with default attributes; adjust with the builder methods.
    pub const fn float64(id: V, name: &'static str, causality: Causality) -> Self {
        let variability = match causality {
            Causality::Parameter | Causality::CalculatedParameter => Variability::Fixed,
            _ => Variability::Continuous,
        };
        Variable {
            id,
            name,
            description: "",
            ty: VarType::Float64,
            causality,
            variability,
            initial: None,
            shape: &[],
            unit: None,
            display_unit: None,
            min: None,
            max: None,
            depends_on: &[],
        }
    }

    /// A scalar variable of another type, with default attributes.
    pub const fn of_type(id: V, name: &'static str, ty: VarType, causality: Causality) -> Self {
        let mut v = Self::float64(id, name, causality);
        v.ty = ty;
        if !matches!(causality, Causality::Parameter | Causality::CalculatedParameter) {
            v.variability = Variability::Discrete;
        }
        v
    }

    /// Sets the description.
    pub const fn describe(mut self, description: &'static str) -> Self {
        self.description = description;
        self
    }

    /// Sets the array shape.
    pub const fn shape(mut self, shape: &'static [usize]) -> Self {
        self.shape = shape;
        self
    }

    /// Sets the SI unit.
    pub const fn unit(mut self, unit: &'static str) -> Self {
        self.unit = Some(unit);
        self
    }

    /// Sets the display unit.
    pub const fn display(mut self, display_unit: &'static str) -> Self {
        self.display_unit = Some(display_unit);
        self
    }

    /// Sets the bounds.
    pub const fn range(mut self, min: f64, max: f64) -> Self {
        self.min = Some(min);
        self.max = Some(max);
        self
    }

    /// Sets the lower bound.
    pub const fn min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }

    /// Sets the variability.
    pub const fn variability(mut self, variability: Variability) -> Self {
        self.variability = variability;
        self
    }

    /// Sets `initial`.
    pub const fn initial(mut self, initial: Initial) -> Self {
        self.initial = Some(initial);
        self
    }

    /// Declares the inputs this output depends on directly.
    pub const fn depends_on(mut self, inputs: &'static [V]) -> Self {
        self.depends_on = inputs;
        self
    }
}
