//! The variable table of a controller FMU: the entries every controller has, in the same
//! order and wording, around the entries a controller adds ([`OwnVariables`]).
//!
//! Order: vehicle model, sampling, allocation, own parameters, inputs, `rotor_speed_cmd`, own outputs,
//! `saturated`. Every output is computed at once from the inputs at a sample, so each
//! declares the same direct feedthrough.

use crate::ControllerVar;
use quadfmi_fmi_export::{Causality, VarType, Variable};
use quadfmi_quadrotor::control::{InputSignal as In, VehicleParameter as Veh};

/// What one controller adds to the shared entries.
pub struct OwnVariables<S: 'static> {
    /// The inputs every output feeds through from (those the law reads).
    pub feedthrough: &'static [ControllerVar<S>],
    /// Parameters, after the vehicle model and sampling.
    pub parameters: &'static [Variable<ControllerVar<S>>],
    /// Input descriptions that replace the shared wording, e.g. to say an input is unused.
    pub input_descriptions: &'static [(In, &'static str)],
    /// Outputs, after `rotor_speed_cmd`.
    pub outputs: &'static [Variable<ControllerVar<S>>],
    /// What sets `saturated`.
    pub saturated: &'static str,
}

/// The ids of the input `signals`, e.g. for [`OwnVariables::feedthrough`].
pub const fn inputs_named<S: Copy, const N: usize>(signals: [In; N]) -> [ControllerVar<S>; N] {
    let mut ids = [ControllerVar::Saturated; N];
    let mut k = 0;
    while k < N {
        ids[k] = ControllerVar::Input(signals[k]);
        k += 1;
    }
    ids
}

/// A Float64 parameter of the controller's own.
pub const fn parameter<S: Copy>(id: S, name: &'static str) -> Variable<ControllerVar<S>> {
    Variable::float64(ControllerVar::Own(id), name, Causality::Parameter)
}

/// A parameter of another type of the controller's own.
pub const fn parameter_of_type<S: Copy>(id: S, name: &'static str, ty: VarType) -> Variable<ControllerVar<S>> {
    Variable::of_type(ControllerVar::Own(id), name, ty, Causality::Parameter)
}

/// A Float64 output of the controller's own; [`assemble`] declares its feedthrough.
pub const fn output<S: Copy>(id: S, name: &'static str) -> Variable<ControllerVar<S>> {
    Variable::float64(ControllerVar::Own(id), name, Causality::Output)
}

/// How many variables the table assembled from `own` has: the shared entries and the own ones.
pub const fn table_len<S>(own: &OwnVariables<S>) -> usize {
    SHARED_PARAMETERS + INPUTS + SHARED_OUTPUTS + own.parameters.len() + own.outputs.len()
}

/// The parameters every controller has: its vehicle model, sampling and allocation.
const SHARED_PARAMETERS: usize = 9 + 2 + 1;
/// The inputs every controller has.
const INPUTS: usize = 13;
/// `rotor_speed_cmd` and `saturated`.
const SHARED_OUTPUTS: usize = 2;

/// The whole table, in modelDescription order, as an array that a `static` keeps: a heap
/// block that only a static of the library points to would be lost when an importer unloads
/// the library. `N` is [`table_len`] of `own`.
pub fn assemble_array<S: Copy + 'static, const N: usize>(own: &OwnVariables<S>) -> [Variable<ControllerVar<S>>; N] {
    let table = assemble(own);
    let len = table.len();
    table.try_into().unwrap_or_else(|_| panic!("the table has {len} variables, table_len says {N}"))
}

/// The whole table, in modelDescription order.
pub fn assemble<S: Copy + 'static>(own: &OwnVariables<S>) -> Vec<Variable<ControllerVar<S>>> {
    let mut table = Vec::new();
    table.extend(vehicle_model());
    table.extend(sampling());
    table.push(allocation());
    table.extend_from_slice(own.parameters);
    table.extend(inputs(own.input_descriptions));
    table.push(rotor_speed_cmd());
    table.extend_from_slice(own.outputs);
    table.push(
        Variable::of_type(ControllerVar::Saturated, "saturated", VarType::Boolean, Causality::Output)
            .describe(own.saturated),
    );
    for v in table.iter_mut().filter(|v| v.causality == Causality::Output) {
        v.depends_on = own.feedthrough;
    }
    table
}

fn vehicle_parameter<S: Copy>(id: Veh, name: &'static str) -> Variable<ControllerVar<S>> {
    Variable::float64(ControllerVar::Vehicle(id), name, Causality::Parameter)
}

/// The controller's own model of the vehicle.
fn vehicle_model<S: Copy>() -> [Variable<ControllerVar<S>>; 9] {
    [
        vehicle_parameter(Veh::Mass, "m").describe("vehicle mass the controller assumes").unit("kg").min(0.0),
        vehicle_parameter(Veh::Inertia, "J")
            .describe("inertia the controller assumes, body axes, row-major")
            .unit("kg.m2")
            .shape(&[3, 3]),
        vehicle_parameter(Veh::Gravity, "g").describe("gravitational acceleration").unit("m/s2").min(0.0),
        vehicle_parameter(Veh::Arm, "d").describe("arm length, centre to rotor").unit("m").min(0.0),
        vehicle_parameter(Veh::ThrustCoefficient, "cT")
            .describe("rotor thrust coefficient, T = cT w^2")
            .unit("N.s2/rad2")
            .min(0.0),
        vehicle_parameter(Veh::TorqueCoefficient, "cQ")
            .describe("rotor reaction-torque coefficient, Q = cQ w^2")
            .unit("N.m.s2/rad2")
            .min(0.0),
        vehicle_parameter(Veh::MinSpeed, "w_min").describe("lowest rotor speed").unit("rad/s").display("rpm").min(0.0),
        vehicle_parameter(Veh::MaxSpeed, "w_max").describe("highest rotor speed").unit("rad/s").display("rpm").min(0.0),
        Variable::of_type(ControllerVar::Layout, "layout", VarType::Int32, Causality::Parameter)
            .describe("rotor layout: 0 = plus, 1 = X (rotor 1 front-right), 2 = X from the front-left rotor (RotorPy's numbering)")
            .range(0.0, 2.0),
    ]
}

/// The sample grid.
fn sampling<S: Copy>() -> [Variable<ControllerVar<S>>; 2] {
    [
        Variable::float64(ControllerVar::SamplePeriod, "sample_period", Causality::Parameter)
            .describe("controller sample period")
            .unit("s")
            .min(0.0),
        Variable::of_type(ControllerVar::ComputationDelay, "computation_delay", VarType::Boolean, Causality::Parameter)
            .describe("publish each sample's output one sample later"),
    ]
}

/// How the rotor commands give way when the rotors cannot deliver f and M.
fn allocation<S: Copy>() -> Variable<ControllerVar<S>> {
    Variable::of_type(ControllerVar::Allocation, "allocation", VarType::Int32, Causality::Parameter)
        .describe(
            "when the mixer inverse of (f, M) leaves the rotor limits: 0 = each rotor clipped to its limits (the \
             thesis); 1 = moment priority (the moment kept first with the collective closest to f, yaw gives \
             first, then roll and pitch scaled together)",
        )
        .range(0.0, 1.0)
}

fn input<S: Copy>(id: In, name: &'static str) -> Variable<ControllerVar<S>> {
    Variable::float64(ControllerVar::Input(id), name, Causality::Input)
}

/// The measured state and the reference, named as the plant and the Reference FMU name them,
/// with the shared wording unless `descriptions` gives another.
fn inputs<S: Copy>(descriptions: &[(In, &'static str)]) -> [Variable<ControllerVar<S>>; INPUTS] {
    let shared = [
        input(In::X, "x").describe("measured position, inertial, z down").unit("m").shape(&[3]),
        input(In::V, "v").describe("measured inertial velocity").unit("m/s").shape(&[3]),
        input(In::R, "R").describe("measured attitude, body to inertial, row-major").shape(&[3, 3]),
        input(In::Omega, "Omega").describe("measured body angular velocity").unit("rad/s").shape(&[3]),
        input(In::Xd, "xd").describe("desired position").unit("m").shape(&[3]),
        input(In::Vd, "vd").describe("desired velocity").unit("m/s").shape(&[3]),
        input(In::Ad, "ad").describe("desired acceleration").unit("m/s2").shape(&[3]),
        input(In::Jd, "jd").describe("desired jerk").unit("m/s3").shape(&[3]),
        input(In::Sd, "sd").describe("desired snap").unit("m/s4").shape(&[3]),
        input(In::B1d, "b1d").describe("desired heading direction").shape(&[3]),
        input(In::Db1d, "db1d").describe("derivative of b1d").unit("1/s").shape(&[3]),
        input(In::D2b1d, "d2b1d").describe("second derivative of b1d").unit("1/s2").shape(&[3]),
        input(In::Yawd, "yawd").describe("desired yaw").unit("rad").display("deg"),
    ];
    shared.map(|mut v| {
        if let Some((_, description)) =
            descriptions.iter().find(|(s, _)| matches!(v.id, ControllerVar::Input(id) if id == *s))
        {
            v.description = description;
        }
        v
    })
}

/// The output the plant reads.
fn rotor_speed_cmd<S: Copy>() -> Variable<ControllerVar<S>> {
    Variable::float64(ControllerVar::RotorSpeedCmd, "rotor_speed_cmd", Causality::Output)
        .describe("commanded rotor speeds")
        .unit("rad/s")
        .display("rpm")
        .shape(&[4])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Clone, Copy, Debug, PartialEq)]
    enum Own {
        Gain,
        Error,
    }

    static OWN: OwnVariables<Own> = OwnVariables {
        feedthrough: &inputs_named([In::X, In::Xd]),
        parameters: &[parameter(Own::Gain, "k")],
        input_descriptions: &[(In::Ad, "desired acceleration (ignored)")],
        outputs: &[output(Own::Error, "e")],
        saturated: "never",
    };

    #[test]
    fn own_entries_sit_between_the_shared_ones_in_table_order() {
        let table = assemble(&OWN);
        let names: Vec<&str> = table.iter().map(|v| v.name).collect();
        let at = |name: &str| names.iter().position(|n| *n == name).unwrap();
        // 9 vehicle-model, 2 sampling parameters and the allocation come first, then the
        // controller's own.
        assert_eq!(at("allocation"), 11);
        assert_eq!(at("k"), 12);
        assert_eq!(at("x"), 13);
        assert_eq!(at("yawd"), 13 + 12);
        assert_eq!(&names[names.len() - 3..], &["rotor_speed_cmd", "e", "saturated"]);
        let mut unique = names.clone();
        unique.sort();
        unique.dedup();
        assert_eq!(unique.len(), names.len());
    }

    #[test]
    fn table_len_counts_the_assembled_table() {
        assert_eq!(table_len(&OWN), assemble(&OWN).len());
        let array: [Variable<ControllerVar<Own>>; table_len(&OWN)] = assemble_array(&OWN);
        assert_eq!(array.map(|v| v.name).to_vec(), assemble(&OWN).iter().map(|v| v.name).collect::<Vec<_>>());
    }

    #[test]
    fn every_output_declares_the_controllers_feedthrough_and_nothing_else_does() {
        for v in assemble(&OWN) {
            let expected: &[ControllerVar<Own>] = if v.causality == Causality::Output { OWN.feedthrough } else { &[] };
            assert_eq!(v.depends_on, expected, "{}", v.name);
        }
    }

    #[test]
    fn a_controller_rewords_only_the_inputs_it_names() {
        let table = assemble(&OWN);
        let description = |name: &str| table.iter().find(|v| v.name == name).unwrap().description;
        assert_eq!(description("ad"), "desired acceleration (ignored)");
        assert_eq!(description("jd"), "desired jerk");
        assert_eq!(description("saturated"), "never");
    }
}
