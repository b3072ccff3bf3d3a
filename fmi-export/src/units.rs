//! The unit catalogue: every SI unit a variable may name, with its base-unit exponents and
//! the display units importers may offer (FMI: `display = factor * value + offset`).

/// A display unit of an SI unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DisplayUnit {
    /// Name, e.g. `"rpm"`.
    pub name: &'static str,
    /// `display = factor * si + offset`.
    pub factor: f64,
    /// See `factor`.
    pub offset: f64,
}

/// An SI unit with its exponents of kg, m, s, A, K, mol, cd, rad.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Unit {
    /// Name as written in modelDescription.xml, e.g. `"rad/s"`.
    pub name: &'static str,
    /// FMI `BaseUnit` exponents in the order kg, m, s, A, K, mol, cd, rad.
    pub base: [i32; 8],
    /// Display units that importers may offer.
    pub display: &'static [DisplayUnit],
}

const RAD_TO_DEG: f64 = 180.0 / std::f64::consts::PI;
const RAD_S_TO_RPM: f64 = 60.0 / (2.0 * std::f64::consts::PI);
const MS_TO_KNOT: f64 = 3600.0 / 1852.0;

const fn u(name: &'static str, base: [i32; 8], display: &'static [DisplayUnit]) -> Unit {
    Unit { name, base, display }
}

const fn d(name: &'static str, factor: f64) -> DisplayUnit {
    DisplayUnit { name, factor, offset: 0.0 }
}

/// Every unit a variable may use. `[kg, m, s, A, K, mol, cd, rad]`.
pub const UNITS: &[Unit] = &[
    u("s", [0, 0, 1, 0, 0, 0, 0, 0], &[d("ms", 1e3)]),
    u("kg", [1, 0, 0, 0, 0, 0, 0, 0], &[]),
    u("m", [0, 1, 0, 0, 0, 0, 0, 0], &[d("ft", 1.0 / 0.3048)]),
    u("m/s", [0, 1, -1, 0, 0, 0, 0, 0], &[d("kn", MS_TO_KNOT)]),
    u("m/s2", [0, 1, -2, 0, 0, 0, 0, 0], &[]),
    u("m/s3", [0, 1, -3, 0, 0, 0, 0, 0], &[]),
    u("m/s4", [0, 1, -4, 0, 0, 0, 0, 0], &[]),
    u("1/s", [0, 0, -1, 0, 0, 0, 0, 0], &[]),
    u("1/s2", [0, 0, -2, 0, 0, 0, 0, 0], &[]),
    u("rad", [0, 0, 0, 0, 0, 0, 0, 1], &[d("deg", RAD_TO_DEG)]),
    u("rad/s", [0, 0, -1, 0, 0, 0, 0, 1], &[d("rpm", RAD_S_TO_RPM), d("deg/s", RAD_TO_DEG)]),
    u("rad/s2", [0, 0, -2, 0, 0, 0, 0, 1], &[d("deg/s2", RAD_TO_DEG)]),
    u("N", [1, 1, -2, 0, 0, 0, 0, 0], &[]),
    u("N.m", [1, 2, -2, 0, 0, 0, 0, 0], &[]),
    u("N.s", [1, 1, -1, 0, 0, 0, 0, 0], &[]),
    u("N/m", [1, 0, -2, 0, 0, 0, 0, 0], &[]),
    u("N.s/m", [1, 0, -1, 0, 0, 0, 0, 0], &[]),
    u("N.m/rad", [1, 2, -2, 0, 0, 0, 0, -1], &[]),
    u("N.m.s/rad", [1, 2, -1, 0, 0, 0, 0, -1], &[]),
    u("kg.m2", [1, 2, 0, 0, 0, 0, 0, 0], &[]),
    // Rotor coefficients: thrust and torque per squared rotor speed.
    u("N.s2/rad2", [1, 1, 0, 0, 0, 0, 0, -2], &[]),
    u("N.m.s2/rad2", [1, 2, 0, 0, 0, 0, 0, -2], &[]),
    // Quadratic drag coefficient: force per squared relative airspeed.
    u("N.s2/m2", [1, -1, 0, 0, 0, 0, 0, 0], &[]),
    // Rotor drag per rotor speed and airspeed (N per rad/s per m/s), and the flapping moment's
    // (N m per rad/s per m/s).
    u("kg/rad", [1, 0, 0, 0, 0, 0, 0, -1], &[]),
    u("kg.m/rad", [1, 1, 0, 0, 0, 0, 0, -1], &[]),
    u("N2", [2, 2, -4, 0, 0, 0, 0, 0], &[]),
];

/// Looks a unit up by name.
pub fn find(name: &str) -> Option<&'static Unit> {
    UNITS.iter().find(|unit| unit.name == name)
}
