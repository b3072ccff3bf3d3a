//! The PID cascade's settings: the parameters of [`CascadeParameters`], as set.

use crate::table::{self, PidVar, Var};
use quadfmi_fmi_export::{ModelError, ModelInfo, ModelResult, Variable};
use quadfmi_fmu_controller::{controller_info, refused, ControllerSpec, SampledControllerFmu};
use quadfmi_quadrotor::control::allocation::AllocationMode;
use quadfmi_quadrotor::control::pid::PidGains;
use quadfmi_quadrotor::control::{CascadeParameters, PidCascade, Sampled};
use quadfmi_quadrotor::vehicle::{Layout, Vehicle};
use serde::{Deserialize, Serialize};
use PidVar::*;

/// The PidController FMU instance.
pub type PidControllerFmu = SampledControllerFmu<PidSettings>;

/// The PID cascade's settings, as set.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct PidSettings {
    config: CascadeParameters,
}

fn gain(g: &PidGains, i: usize) -> f64 {
    [g.kp, g.ki, g.kd][i.min(2)]
}

fn set_gain(g: &mut PidGains, i: usize, value: f64) {
    match i {
        0 => g.kp = value,
        1 => g.ki = value,
        _ => g.kd = value,
    }
}

impl ControllerSpec for PidSettings {
    type Var = PidVar;
    type Law = PidCascade;

    const INFO: &'static ModelInfo = &controller_info(
        "PidController",
        "{c31f7a9e-2b48-4d6a-8e05-9f1b6d3a7c24}",
        "QuadSim cascaded PID (position PD, roll/pitch/yaw and altitude PID) with the thesis' gains, sampled with zero-order hold; outputs rotor speed commands",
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

    fn law(&self, layout: Layout, allocation: AllocationMode) -> ModelResult<PidCascade> {
        let mut p = self.config.clone();
        p.vehicle.layout = layout;
        p.allocation = allocation;
        p.validate().map_err(refused)?;
        Ok(PidCascade::new(p))
    }

    fn get_f64(&self, var: PidVar, i: usize, sampled: &mut Sampled<PidCascade>) -> ModelResult<f64> {
        let c = &self.config;
        Ok(match var {
            PositionKp => c.position_kp,
            PositionKd => c.position_kd,
            RollPid => gain(&c.roll, i),
            PitchPid => gain(&c.pitch, i),
            YawPid => gain(&c.yaw, i),
            AltitudePid => gain(&c.altitude, i),
            IntegralLimit => c.integral_limit[i.min(3)],
            MaxTilt => c.max_tilt,
            MaxThrust => c.max_thrust,
            F => sampled.output().f,
            M => sampled.output().m[i.min(2)],
            FAlloc => sampled.output().f_alloc,
            MAlloc => sampled.output().m_alloc[i.min(2)],
            RpyCmd => sampled.output().rpy_cmd[i.min(2)],
        })
    }

    fn set_f64(&mut self, var: PidVar, i: usize, value: f64) -> ModelResult<()> {
        let c = &mut self.config;
        match var {
            PositionKp => c.position_kp = value,
            PositionKd => c.position_kd = value,
            RollPid => set_gain(&mut c.roll, i, value),
            PitchPid => set_gain(&mut c.pitch, i, value),
            YawPid => set_gain(&mut c.yaw, i, value),
            AltitudePid => set_gain(&mut c.altitude, i, value),
            IntegralLimit => c.integral_limit[i.min(3)] = value,
            MaxTilt => c.max_tilt = value,
            MaxThrust => c.max_thrust = value,
            other => return Err(ModelError::error(format!("{other:?} cannot be set as Float64"))),
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use quadfmi_fmi_export::{InstanceContext, Model};
    use quadfmi_quadrotor::control::{ControllerInput, DiscreteController, InputSignal as In, VehicleParameter};
    use std::path::Path;

    #[test]
    fn committed_model_description_is_current() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../modelDescription/PidController");
        quadfmi_fmi_export::description::check_committed::<PidControllerFmu>(&dir).unwrap();
    }

    fn initialised() -> PidControllerFmu {
        let mut fmu = PidControllerFmu::new(&InstanceContext::default()).unwrap();
        fmu.enter_initialization(0.0, None).unwrap();
        fmu.exit_initialization().unwrap();
        fmu
    }

    #[test]
    fn outputs_read_before_do_step_are_the_control_of_the_inputs_just_set() {
        let mut fmu = initialised();
        fmu.set_f64(Var::Input(In::Xd), 0, 0.5).unwrap();
        fmu.set_f64(Var::Input(In::Xd), 2, -1.0).unwrap();
        fmu.set_f64(Var::Input(In::V), 1, 0.2).unwrap();
        let mut input = ControllerInput::default();
        input.reference.x = nalgebra::Vector3::new(0.5, 0.0, -1.0);
        input.v.y = 0.2;
        let expected = PidCascade::new(CascadeParameters::default()).output(&input);
        for i in 0..4 {
            assert_eq!(fmu.get_f64(Var::RotorSpeedCmd, i).unwrap(), expected.rotor_speed_cmd[i]);
        }
        // A forward target pitches the nose down by kp * 0.5 = 0.16 rad (less the damping term,
        // zero here as vd = v along x).
        assert!((fmu.get_f64(Var::Own(RpyCmd), 1).unwrap() + 0.16).abs() < 1e-15);
        assert_eq!(fmu.get_f64(Var::Own(F), 0).unwrap(), expected.f);
        // Between samples the output holds.
        fmu.do_step(0.0, 0.005).unwrap();
        fmu.set_f64(Var::Input(In::Xd), 0, 3.0).unwrap();
        assert_eq!(fmu.get_f64(Var::Own(RpyCmd), 1).unwrap(), expected.rpy_cmd.y);
    }

    #[test]
    fn gains_and_limits_are_parameters() {
        let mut fmu = PidControllerFmu::new(&InstanceContext::default()).unwrap();
        fmu.set_f64(Var::Own(MaxTilt), 0, 0.1).unwrap();
        fmu.set_f64(Var::Own(AltitudePid), 0, 2.0).unwrap();
        fmu.enter_initialization(0.0, None).unwrap();
        fmu.exit_initialization().unwrap();
        fmu.set_f64(Var::Input(In::Xd), 0, 10.0).unwrap();
        fmu.set_f64(Var::Input(In::Xd), 2, -1.0).unwrap();
        assert_eq!(fmu.get_f64(Var::Own(RpyCmd), 1).unwrap(), -0.1);
        assert!(fmu.get_bool(Var::Saturated, 0).unwrap());
        let v = quadfmi_quadrotor::vehicle::Vehicle::default();
        assert!((fmu.get_f64(Var::Own(F), 0).unwrap() - v.mass * (v.gravity + 2.0)).abs() < 1e-12);
    }

    #[test]
    fn bad_parameters_are_refused_at_initialisation_by_name() {
        let mut fmu = PidControllerFmu::new(&InstanceContext::default()).unwrap();
        fmu.set_f64(Var::Own(MaxTilt), 0, 2.0).unwrap();
        assert!(fmu.exit_initialization().unwrap_err().message.starts_with("parameter 'max_tilt' = 2"));
        let mut fmu = PidControllerFmu::new(&InstanceContext::default()).unwrap();
        fmu.set_f64(Var::Vehicle(VehicleParameter::MaxSpeed), 0, 0.0).unwrap();
        assert!(fmu.exit_initialization().unwrap_err().message.contains("'w_max'"));
        let mut fmu = PidControllerFmu::new(&InstanceContext::default()).unwrap();
        fmu.set_i32(Var::Layout, 0, 7).unwrap();
        assert!(fmu.exit_initialization().unwrap_err().message.contains("'layout'"));
    }
}
