//! Element-wise access to what both controllers share: their input signals, their model of
//! the vehicle and the part of their output the plant reads, so each FMU adapter maps its
//! variables onto the same names and layout. Matrices are row-major, vectors in (x, y, z) order.

use super::{CascadeOutput, ControllerInput, GeometricOutput};
use crate::vehicle::Vehicle;
use nalgebra::Vector4;

/// One input signal of a controller.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InputSignal {
    /// Measured position `x[3]`, m.
    X,
    /// Measured velocity `v[3]`, m/s.
    V,
    /// Measured attitude `R[3,3]`.
    R,
    /// Measured body rates `Omega[3]`, rad/s.
    Omega,
    /// Desired position `xd[3]`, m.
    Xd,
    /// Desired velocity `vd[3]`, m/s.
    Vd,
    /// Desired acceleration `ad[3]`, m/s².
    Ad,
    /// Desired jerk `jd[3]`, m/s³.
    Jd,
    /// Desired snap `sd[3]`, m/s⁴.
    Sd,
    /// Desired heading `b1d[3]`.
    B1d,
    /// Its derivative `db1d[3]`, 1/s.
    Db1d,
    /// Its second derivative `d2b1d[3]`, 1/s².
    D2b1d,
    /// Desired yaw `yawd`, rad.
    Yawd,
}

impl InputSignal {
    /// Element `index` of this signal in `input`.
    pub fn get(self, input: &ControllerInput, index: usize) -> f64 {
        let r = &input.reference;
        let vector = |v: &nalgebra::Vector3<f64>| v[index.min(2)];
        match self {
            InputSignal::X => vector(&input.x),
            InputSignal::V => vector(&input.v),
            InputSignal::R => input.r[(index.min(8) / 3, index.min(8) % 3)],
            InputSignal::Omega => vector(&input.omega),
            InputSignal::Xd => vector(&r.x),
            InputSignal::Vd => vector(&r.v),
            InputSignal::Ad => vector(&r.a),
            InputSignal::Jd => vector(&r.j),
            InputSignal::Sd => vector(&r.s),
            InputSignal::B1d => vector(&r.b1),
            InputSignal::Db1d => vector(&r.db1),
            InputSignal::D2b1d => vector(&r.d2b1),
            InputSignal::Yawd => r.yaw,
        }
    }

    /// Elements `first..first + values.len()` of this signal in `input`, into `values`; a whole
    /// vector, as a block of inputs holds it, with three moves.
    #[inline]
    pub fn get_elements(self, input: &ControllerInput, first: usize, values: &mut [f64]) {
        let r = &input.reference;
        let vector = match self {
            InputSignal::X => &input.x,
            InputSignal::V => &input.v,
            InputSignal::Omega => &input.omega,
            InputSignal::Xd => &r.x,
            InputSignal::Vd => &r.v,
            InputSignal::Ad => &r.a,
            InputSignal::Jd => &r.j,
            InputSignal::Sd => &r.s,
            InputSignal::B1d => &r.b1,
            InputSignal::Db1d => &r.db1,
            InputSignal::D2b1d => &r.d2b1,
            InputSignal::R | InputSignal::Yawd => {
                for (k, value) in values.iter_mut().enumerate() {
                    *value = self.get(input, first + k);
                }
                return;
            }
        };
        if let (0, Ok(whole)) = (first, <&mut [f64; 3]>::try_from(&mut *values)) {
            *whole = [vector.x, vector.y, vector.z];
            return;
        }
        for (k, value) in values.iter_mut().enumerate() {
            *value = vector[(first + k).min(2)];
        }
    }

    /// Sets elements `first..first + values.len()` of this signal in `input`; a whole signal,
    /// as a master sets it, with one copy of fixed size.
    #[inline]
    pub fn set_elements(self, input: &mut ControllerInput, first: usize, values: &[f64]) {
        let r = &mut input.reference;
        let vector = match self {
            InputSignal::X => &mut input.x,
            InputSignal::V => &mut input.v,
            InputSignal::Omega => &mut input.omega,
            InputSignal::Xd => &mut r.x,
            InputSignal::Vd => &mut r.v,
            InputSignal::Ad => &mut r.a,
            InputSignal::Jd => &mut r.j,
            InputSignal::Sd => &mut r.s,
            InputSignal::B1d => &mut r.b1,
            InputSignal::Db1d => &mut r.db1,
            InputSignal::D2b1d => &mut r.d2b1,
            InputSignal::R if first == 0 && values.len() == 9 => {
                input.r = nalgebra::Matrix3::from_row_slice(values);
                return;
            }
            InputSignal::R | InputSignal::Yawd => {
                for (k, &value) in values.iter().enumerate() {
                    self.set(input, first + k, value);
                }
                return;
            }
        };
        if let (0, Ok(whole)) = (first, <[f64; 3]>::try_from(values)) {
            *vector = whole.into();
            return;
        }
        for (k, &value) in values.iter().enumerate().take(3usize.saturating_sub(first)) {
            vector[first + k] = value;
        }
    }

    /// Sets element `index` of this signal in `input`.
    pub fn set(self, input: &mut ControllerInput, index: usize, value: f64) {
        let i = index.min(2);
        let r = &mut input.reference;
        match self {
            InputSignal::X => input.x[i] = value,
            InputSignal::V => input.v[i] = value,
            InputSignal::R => input.r[(index.min(8) / 3, index.min(8) % 3)] = value,
            InputSignal::Omega => input.omega[i] = value,
            InputSignal::Xd => r.x[i] = value,
            InputSignal::Vd => r.v[i] = value,
            InputSignal::Ad => r.a[i] = value,
            InputSignal::Jd => r.j[i] = value,
            InputSignal::Sd => r.s[i] = value,
            InputSignal::B1d => r.b1[i] = value,
            InputSignal::Db1d => r.db1[i] = value,
            InputSignal::D2b1d => r.d2b1[i] = value,
            InputSignal::Yawd => r.yaw = value,
        }
    }
}

/// One real parameter of a controller's vehicle model (the layout is an integer of its own).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VehicleParameter {
    /// `m`, kg.
    Mass,
    /// `J[3,3]`, kg m².
    Inertia,
    /// `g`, m/s².
    Gravity,
    /// `d`, m.
    Arm,
    /// `cT`, N/(rad/s)².
    ThrustCoefficient,
    /// `cQ`, N m/(rad/s)².
    TorqueCoefficient,
    /// `w_min`, rad/s.
    MinSpeed,
    /// `w_max`, rad/s.
    MaxSpeed,
}

impl VehicleParameter {
    /// Element `index` of this parameter.
    pub fn get(self, v: &Vehicle, index: usize) -> f64 {
        match self {
            VehicleParameter::Mass => v.mass,
            VehicleParameter::Inertia => v.inertia[(index.min(8) / 3, index.min(8) % 3)],
            VehicleParameter::Gravity => v.gravity,
            VehicleParameter::Arm => v.arm,
            VehicleParameter::ThrustCoefficient => v.c_t,
            VehicleParameter::TorqueCoefficient => v.c_q,
            VehicleParameter::MinSpeed => v.w_min,
            VehicleParameter::MaxSpeed => v.w_max,
        }
    }

    /// Sets element `index` of this parameter.
    pub fn set(self, v: &mut Vehicle, index: usize, value: f64) {
        match self {
            VehicleParameter::Mass => v.mass = value,
            VehicleParameter::Inertia => v.inertia[(index.min(8) / 3, index.min(8) % 3)] = value,
            VehicleParameter::Gravity => v.gravity = value,
            VehicleParameter::Arm => v.arm = value,
            VehicleParameter::ThrustCoefficient => v.c_t = value,
            VehicleParameter::TorqueCoefficient => v.c_q = value,
            VehicleParameter::MinSpeed => v.w_min = value,
            VehicleParameter::MaxSpeed => v.w_max = value,
        }
    }
}

/// What every controller output carries: the rotor speed commands and whether a limit clipped them.
pub trait RotorCommand {
    /// Commanded rotor speeds, rad/s.
    fn rotor_speed_cmd(&self) -> &Vector4<f64>;
    /// True if a limit was hit on the way to the commands.
    fn saturated(&self) -> bool;
}

impl RotorCommand for GeometricOutput {
    fn rotor_speed_cmd(&self) -> &Vector4<f64> {
        &self.rotor_speed_cmd
    }
    fn saturated(&self) -> bool {
        self.saturated
    }
}

impl RotorCommand for CascadeOutput {
    fn rotor_speed_cmd(&self) -> &Vector4<f64> {
        &self.rotor_speed_cmd
    }
    fn saturated(&self) -> bool {
        self.saturated
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matrices_are_row_major_and_set_reads_back() {
        let mut input = ControllerInput::default();
        InputSignal::R.set(&mut input, 1, 0.5);
        assert_eq!(input.r[(0, 1)], 0.5);
        assert_eq!(InputSignal::R.get(&input, 1), 0.5);
        InputSignal::D2b1d.set(&mut input, 2, -3.0);
        assert_eq!(input.reference.d2b1.z, -3.0);
        let mut v = Vehicle::default();
        VehicleParameter::Inertia.set(&mut v, 5, 0.01);
        assert_eq!(v.inertia[(1, 2)], 0.01);
        assert_eq!(VehicleParameter::Inertia.get(&v, 8), 0.149);
    }

    #[test]
    fn setting_and_getting_elements_equal_setting_and_getting_each() {
        let signals = [
            InputSignal::X,
            InputSignal::V,
            InputSignal::R,
            InputSignal::Omega,
            InputSignal::Xd,
            InputSignal::Vd,
            InputSignal::Ad,
            InputSignal::Jd,
            InputSignal::Sd,
            InputSignal::B1d,
            InputSignal::Db1d,
            InputSignal::D2b1d,
            InputSignal::Yawd,
        ];
        let values: Vec<f64> = (1..=9).map(f64::from).collect();
        for signal in signals {
            let len = match signal {
                InputSignal::R => 9,
                InputSignal::Yawd => 1,
                _ => 3,
            };
            for (first, n) in (0..len).flat_map(|first| (1..=len - first).map(move |n| (first, n))) {
                let (mut whole, mut each) = (ControllerInput::default(), ControllerInput::default());
                signal.set_elements(&mut whole, first, &values[..n]);
                for (k, &value) in values[..n].iter().enumerate() {
                    signal.set(&mut each, first + k, value);
                }
                assert_eq!(format!("{whole:?}"), format!("{each:?}"), "{signal:?} from {first}");
                assert_eq!(signal.get(&whole, first), values[0], "{signal:?}");
                let mut read = vec![0.0; n];
                signal.get_elements(&whole, first, &mut read);
                assert_eq!(read, values[..n], "{signal:?} from {first}");
            }
        }
    }
}
