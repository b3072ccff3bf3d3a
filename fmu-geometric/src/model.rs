//! The geometric controller's settings: the real-valued parameters of
//! [`GeometricParameters`] and the codes and names of its law choices, resolved into
//! parameters whenever the FMU builds the law.

use crate::table::{self, GeometricVar, Var};
use quadfmi_fmi_export::{ModelError, ModelInfo, ModelResult, Variable};
use quadfmi_fmu_controller::{controller_info, refused, ControllerSpec, SampledControllerFmu};
use quadfmi_quadrotor::control::allocation::AllocationMode;
use quadfmi_quadrotor::control::command_filter::DEFAULT_BANDWIDTH;
use quadfmi_quadrotor::control::geometric::{DesiredRates, GainConvention, MomentLaw, ThrustLaw};
use quadfmi_quadrotor::control::{GeometricController, GeometricParameters, Sampled};
use quadfmi_quadrotor::vehicle::{Layout, Vehicle};
use serde::{Deserialize, Serialize};
use GeometricVar::*;

/// The GeometricController FMU instance.
pub type GeometricControllerFmu = SampledControllerFmu<GeometricSettings>;

/// Names of the `desired_rates` modes.
const ANALYTIC: &str = "analytic";
const FINITE_DIFFERENCE: &str = "finite_difference";
const RAW_DIFFERENCE: &str = "raw_difference";

/// The geometric controller's settings, as set.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct GeometricSettings {
    /// Real-valued parameters; the enum-valued ones are resolved from the codes below.
    config: GeometricParameters,
    gain_convention: i32,
    moment_law: i32,
    thrust_law: i32,
    desired_rates: String,
    domega_max: f64,
    rate_bandwidth: f64,
}

impl Default for GeometricSettings {
    /// The thesis' controller (the codes select the defaults of [`GeometricParameters`]).
    fn default() -> Self {
        GeometricSettings {
            config: GeometricParameters::default(),
            gain_convention: 0,
            moment_law: 0,
            thrust_law: 0,
            desired_rates: ANALYTIC.to_string(),
            domega_max: 50.0,
            rate_bandwidth: DEFAULT_BANDWIDTH,
        }
    }
}

/// Element `i` of a 3×3 matrix in row-major order.
fn element(m: &nalgebra::Matrix3<f64>, i: usize) -> f64 {
    m[(i.min(8) / 3, i.min(8) % 3)]
}

impl ControllerSpec for GeometricSettings {
    type Var = GeometricVar;
    type Law = GeometricController;

    const INFO: &'static ModelInfo = &controller_info(
        "GeometricController",
        "{5b0d8f52-6a3c-4e1f-9d27-3c8a4e7b1f60}",
        "Geometric tracking controller on SE(3) (Lee, Leok, McClamroch 2010) in the thesis' normalised form, sampled with zero-order hold; outputs rotor speed commands",
    );

    fn variables() -> &'static [Variable<Var>] {
        table::variables()
    }

    fn vehicle_mut(&mut self) -> &mut Vehicle {
        &mut self.config.vehicle
    }

    fn sample_period_mut(&mut self) -> &mut f64 {
        &mut self.config.sample_period
    }

    fn law(&self, layout: Layout, allocation: AllocationMode) -> ModelResult<GeometricController> {
        let code = |name: &str, value: i32| ModelError::invalid_parameter(name, value, "must be 0 or 1");
        let mut p = self.config.clone();
        p.vehicle.layout = layout;
        p.allocation = allocation;
        p.gains = match self.gain_convention {
            0 => GainConvention::Normalised,
            1 => GainConvention::ForceTorque,
            other => return Err(code("gain_convention", other)),
        };
        p.moment_law = match self.moment_law {
            0 => MomentLaw::Lee,
            1 => MomentLaw::DesiredRate,
            other => return Err(code("moment_law", other)),
        };
        p.thrust = match self.thrust_law {
            0 => ThrustLaw::Projection,
            1 => ThrustLaw::CosineScaled,
            other => return Err(code("thrust_law", other)),
        };
        p.rates = match self.desired_rates.as_str() {
            ANALYTIC => DesiredRates::Analytic,
            FINITE_DIFFERENCE => DesiredRates::Filtered { bandwidth: self.rate_bandwidth },
            RAW_DIFFERENCE => DesiredRates::RawDifference { angular_accel_limit: self.domega_max },
            other => {
                return Err(ModelError::invalid_parameter(
                    "desired_rates",
                    format!("'{other}'"),
                    "must be 'analytic', 'finite_difference' or 'raw_difference'",
                ))
            }
        };
        p.validate().map_err(refused)?;
        Ok(GeometricController::new(p))
    }

    fn get_f64(&self, var: GeometricVar, i: usize, sampled: &mut Sampled<GeometricController>) -> ModelResult<f64> {
        let c = &self.config;
        Ok(match var {
            Kx => c.kx[i.min(2)],
            Kv => c.kv[i.min(2)],
            KR => c.kr[i.min(2)],
            KOmega => c.komega[i.min(2)],
            DOmegaMax => self.domega_max,
            RateBandwidth => self.rate_bandwidth,
            KIx => c.integral.kix[i.min(2)],
            C1 => c.integral.c1,
            SigmaX => c.integral.sigma_x,
            KIR => c.integral.kir[i.min(2)],
            C2 => c.integral.c2,
            SigmaR => c.integral.sigma_r,
            MaxSpeedHorizontal => c.shaping.max_speed_horizontal,
            MaxSpeedVertical => c.shaping.max_speed_vertical,
            MaxAccelHorizontal => c.shaping.max_accel_horizontal,
            ShapingKnee => c.shaping.knee,
            ShapingKneePsi => c.shaping.attitude_knee_psi,
            MaxTilt => c.limits.max_tilt,
            MinThrustFraction => c.limits.min_vertical,
            F => sampled.output().f,
            M => sampled.output().m[i.min(2)],
            FAlloc => sampled.output().f_alloc,
            MAlloc => sampled.output().m_alloc[i.min(2)],
            Rc => element(&sampled.output().rc, i),
            Omegac => sampled.output().omega_c[i.min(2)],
            DOmegac => sampled.output().omega_c_dot[i.min(2)],
            ER => sampled.output().e_r[i.min(2)],
            EOmega => sampled.output().e_omega[i.min(2)],
            Ex => sampled.output().e_x[i.min(2)],
            Ev => sampled.output().e_v[i.min(2)],
            Psi => sampled.output().psi,
            other => return Err(ModelError::error(format!("{other:?} is not a Float64 variable"))),
        })
    }

    fn set_f64(&mut self, var: GeometricVar, i: usize, value: f64) -> ModelResult<()> {
        let c = &mut self.config;
        match var {
            Kx => c.kx[i.min(2)] = value,
            Kv => c.kv[i.min(2)] = value,
            KR => c.kr[i.min(2)] = value,
            KOmega => c.komega[i.min(2)] = value,
            DOmegaMax => self.domega_max = value,
            RateBandwidth => self.rate_bandwidth = value,
            KIx => c.integral.kix[i.min(2)] = value,
            C1 => c.integral.c1 = value,
            SigmaX => c.integral.sigma_x = value,
            KIR => c.integral.kir[i.min(2)] = value,
            C2 => c.integral.c2 = value,
            SigmaR => c.integral.sigma_r = value,
            MaxSpeedHorizontal => c.shaping.max_speed_horizontal = value,
            MaxSpeedVertical => c.shaping.max_speed_vertical = value,
            MaxAccelHorizontal => c.shaping.max_accel_horizontal = value,
            ShapingKnee => c.shaping.knee = value,
            ShapingKneePsi => c.shaping.attitude_knee_psi = value,
            MaxTilt => c.limits.max_tilt = value,
            MinThrustFraction => c.limits.min_vertical = value,
            other => return Err(ModelError::error(format!("{other:?} cannot be set as Float64"))),
        }
        Ok(())
    }

    fn get_i32(&self, var: GeometricVar) -> ModelResult<i32> {
        match var {
            GainConvention => Ok(self.gain_convention),
            MomentLaw => Ok(self.moment_law),
            ThrustLaw => Ok(self.thrust_law),
            other => Err(ModelError::error(format!("{other:?} is not an Int32 variable"))),
        }
    }

    fn set_i32(&mut self, var: GeometricVar, value: i32) -> ModelResult<()> {
        match var {
            GainConvention => self.gain_convention = value,
            MomentLaw => self.moment_law = value,
            ThrustLaw => self.thrust_law = value,
            other => return Err(ModelError::error(format!("{other:?} is not an Int32 variable"))),
        }
        Ok(())
    }

    fn get_bool(&self, var: GeometricVar) -> ModelResult<bool> {
        match var {
            RecoveryShaping => Ok(self.config.shaping.enabled),
            ThrustLimits => Ok(self.config.limits.enabled),
            other => Err(ModelError::error(format!("{other:?} is not a Boolean variable"))),
        }
    }

    fn set_bool(&mut self, var: GeometricVar, value: bool) -> ModelResult<()> {
        match var {
            RecoveryShaping => self.config.shaping.enabled = value,
            ThrustLimits => self.config.limits.enabled = value,
            other => return Err(ModelError::error(format!("{other:?} is not a Boolean variable"))),
        }
        Ok(())
    }

    fn get_string(&self, var: GeometricVar) -> ModelResult<String> {
        match var {
            DesiredRates => Ok(self.desired_rates.clone()),
            other => Err(ModelError::error(format!("{other:?} is not a String variable"))),
        }
    }

    fn set_string(&mut self, var: GeometricVar, value: &str) -> ModelResult<()> {
        match var {
            DesiredRates => self.desired_rates = value.to_string(),
            other => return Err(ModelError::error(format!("{other:?} is not a String variable"))),
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use quadfmi_fmi_export::{BlockLayout, InstanceContext, Model};
    use quadfmi_quadrotor::control::{ControllerInput, DiscreteController};
    use quadfmi_quadrotor::reference::{analytic::Helix, FlatOutput};
    use std::path::Path;

    #[test]
    fn committed_model_description_is_current() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../modelDescription/GeometricController");
        quadfmi_fmi_export::description::check_committed::<GeometricControllerFmu>(&dir).unwrap();
    }

    fn initialised() -> GeometricControllerFmu {
        let mut fmu = GeometricControllerFmu::new(&InstanceContext::default()).unwrap();
        fmu.enter_initialization(0.0, None).unwrap();
        fmu.exit_initialization().unwrap();
        fmu
    }

    fn set_vector(fmu: &mut GeometricControllerFmu, var: Var, v: &[f64]) {
        for (i, x) in v.iter().enumerate() {
            fmu.set_f64(var, i, *x).unwrap();
        }
    }

    fn reference_inputs(fmu: &mut GeometricControllerFmu, f: &FlatOutput) {
        use quadfmi_quadrotor::control::InputSignal as In;
        for (signal, v) in [
            (In::Xd, f.x),
            (In::Vd, f.v),
            (In::Ad, f.a),
            (In::Jd, f.j),
            (In::Sd, f.s),
            (In::B1d, f.b1),
            (In::Db1d, f.db1),
            (In::D2b1d, f.d2b1),
        ] {
            set_vector(fmu, Var::Input(signal), v.as_slice());
        }
    }

    #[test]
    fn the_block_of_inputs_is_the_inputs_of_the_table_in_order() {
        let inputs: Vec<_> =
            table::variables().iter().filter(|v| v.causality == quadfmi_fmi_export::Causality::Input).collect();
        // Distinct values written element by element appear in the block in table order...
        let mut fmu = initialised();
        let mut expected = Vec::new();
        for v in &inputs {
            for i in 0..v.len() {
                let value = expected.len() as f64 + 0.5;
                fmu.set_f64(v.id, i, value).unwrap();
                expected.push(value);
            }
        }
        let layout = BlockLayout::new(table::variables(), quadfmi_fmi_export::Causality::Input);
        assert_eq!(fmu.f64_inputs(&layout).map(|block| block.to_vec()), Some(expected.clone()));
        // ... and values written into it reach the same elements.
        let mut lent = initialised();
        let block = lent.f64_inputs(&layout).unwrap();
        block.copy_from_slice(&expected);
        lent.f64_inputs_written(&layout).unwrap();
        for v in &inputs {
            for i in 0..v.len() {
                assert_eq!(lent.get_f64(v.id, i).unwrap(), fmu.get_f64(v.id, i).unwrap(), "{} [{i}]", v.name);
            }
        }
        let speeds = |f: &mut GeometricControllerFmu| {
            (0..4).map(|i| f.get_f64(Var::RotorSpeedCmd, i).unwrap()).collect::<Vec<_>>()
        };
        assert_eq!(speeds(&mut lent), speeds(&mut fmu));
    }

    #[test]
    fn outputs_read_before_do_step_are_the_control_of_the_inputs_just_set() {
        use quadfmi_quadrotor::control::InputSignal as In;
        let mut fmu = initialised();
        let reference = Helix.at(0.3);
        let reference_x = reference.x.x;
        reference_inputs(&mut fmu, &reference);
        set_vector(&mut fmu, Var::Input(In::X), &[0.1, -0.1, 0.2]);
        set_vector(&mut fmu, Var::Input(In::Omega), &[0.0, 0.1, 0.0]);
        let speeds: Vec<f64> = (0..4).map(|i| fmu.get_f64(Var::RotorSpeedCmd, i).unwrap()).collect();
        // The same law evaluated directly on the same inputs.
        let input = ControllerInput {
            x: nalgebra::Vector3::new(0.1, -0.1, 0.2),
            omega: nalgebra::Vector3::new(0.0, 0.1, 0.0),
            reference,
            ..Default::default()
        };
        let expected = GeometricController::new(GeometricParameters::default()).output(&input);
        assert_eq!(speeds.as_slice(), expected.rotor_speed_cmd.as_slice());
        assert_eq!(fmu.get_f64(Var::Own(Psi), 0).unwrap(), expected.psi);
        assert_eq!(fmu.get_f64(Var::Own(Rc), 5).unwrap(), expected.rc[(1, 2)]);
        // Half a sample later the output is held even if an input changes.
        fmu.do_step(0.0, 0.01).unwrap();
        fmu.set_f64(Var::Input(In::X), 0, 5.0).unwrap();
        assert_eq!(fmu.get_f64(Var::Own(F), 0).unwrap(), expected.f);
        assert_eq!(fmu.get_f64(Var::Own(Ex), 0).unwrap(), expected.e_x.x);
        // At the next sample instant it follows the inputs again.
        fmu.do_step(0.01, 0.01).unwrap();
        assert_eq!(fmu.get_f64(Var::Own(Ex), 0).unwrap(), 5.0 - reference_x);
    }

    #[test]
    fn block_writes_agree_with_element_access() {
        use quadfmi_quadrotor::control::InputSignal as In;
        let rotation = quadfmi_quadrotor::so3::from_euler_zyx(&nalgebra::Vector3::new(0.2, -0.1, 0.7));
        let row_major: Vec<f64> = (0..9).map(|i| rotation[(i / 3, i % 3)]).collect();
        let (mut whole, mut single) = (initialised(), initialised());
        for fmu in [&mut whole, &mut single] {
            reference_inputs(fmu, &Helix.at(0.3));
        }
        let layout = BlockLayout::new(table::variables(), quadfmi_fmi_export::Causality::Input);
        let block = whole.f64_inputs(&layout).unwrap();
        block[layout.range(Var::Input(In::R)).unwrap()].copy_from_slice(&row_major);
        block[layout.range(Var::Input(In::X)).unwrap()].copy_from_slice(&[0.0, -0.1, 0.2]);
        whole.f64_inputs_written(&layout).unwrap();
        set_vector(&mut single, Var::Input(In::R), &row_major);
        set_vector(&mut single, Var::Input(In::X), &[0.0, -0.1, 0.2]);
        let speeds: Vec<f64> = (0..4).map(|i| whole.get_f64(Var::RotorSpeedCmd, i).unwrap()).collect();
        let expected: Vec<f64> = (0..4).map(|i| single.get_f64(Var::RotorSpeedCmd, i).unwrap()).collect();
        assert_eq!(speeds.as_slice(), expected.as_slice());
        assert_eq!(whole.get_f64(Var::Input(In::R), 1).unwrap(), rotation[(0, 1)]);
        // A hover command would mean the rotation had not arrived.
        let hover = quadfmi_quadrotor::vehicle::Vehicle::default().hover_speed();
        assert!(speeds.iter().any(|w| (w - hover).abs() > 1.0), "{speeds:?}");
    }

    #[test]
    fn hover_commands_the_hover_speed() {
        let mut fmu = initialised();
        let hover = quadfmi_quadrotor::vehicle::Vehicle::default().hover_speed();
        for i in 0..4 {
            assert!((fmu.get_f64(Var::RotorSpeedCmd, i).unwrap() - hover).abs() < 1e-9);
        }
        assert!(!fmu.get_bool(Var::Saturated, 0).unwrap());
    }

    #[test]
    fn bad_parameters_are_refused_at_initialisation_by_name() {
        let mut fmu = GeometricControllerFmu::new(&InstanceContext::default()).unwrap();
        fmu.set_string(Var::Own(DesiredRates), 0, "numeric").unwrap();
        fmu.enter_initialization(0.0, None).unwrap();
        let e = fmu.exit_initialization().unwrap_err();
        assert!(e.message.contains("desired_rates"), "{e}");
        let mut fmu = GeometricControllerFmu::new(&InstanceContext::default()).unwrap();
        fmu.set_f64(Var::Vehicle(quadfmi_quadrotor::control::VehicleParameter::Mass), 0, 0.0).unwrap();
        let e = fmu.exit_initialization().unwrap_err();
        assert!(e.message.starts_with("parameter 'm' = 0"), "{e}");
        let mut fmu = GeometricControllerFmu::new(&InstanceContext::default()).unwrap();
        fmu.set_i32(Var::Own(MomentLaw), 0, 2).unwrap();
        assert!(fmu.exit_initialization().unwrap_err().message.contains("moment_law"));
    }

    #[test]
    fn model_mass_error_is_a_parameter() {
        // The controller believing 1.2 m commands 1.2 times the hover thrust.
        let mut fmu = GeometricControllerFmu::new(&InstanceContext::default()).unwrap();
        let v = quadfmi_quadrotor::vehicle::Vehicle::default();
        fmu.set_f64(Var::Vehicle(quadfmi_quadrotor::control::VehicleParameter::Mass), 0, 1.2 * v.mass).unwrap();
        fmu.enter_initialization(0.0, None).unwrap();
        fmu.exit_initialization().unwrap();
        assert!((fmu.get_f64(Var::Own(F), 0).unwrap() - 1.2 * v.mass * v.gravity).abs() < 1e-12);
    }
}
