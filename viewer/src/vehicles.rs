//! Vehicles found by their column names: an instance `P` with `P.x[1]`, `P.x[2]`, `P.x[3]`
//! (position, inertial frame, z down) is a vehicle. Its attitude is `P.q[1..4]` (w, x, y, z),
//! else `P.R[i,j]` (body to inertial), else `P.rpy[1..3]` (ZYX Euler angles); its rotors are
//! `P.rotor_thrust[1..4]` and `P.rotor_speed[1..4]`; its desired position is `D.xd[1..3]` of the
//! instance `D` its [`VehicleInfo`] names, else of the only such instance when there is one
//! vehicle, else of the one whose name ends in the same number (`plant7` and `ref7`).

use crate::table::Table;

/// The rotor arrangement, seen from above with x forward.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Layout {
    /// Rotor 1 on +x, 2 on +y, 3 on -x, 4 on -y.
    #[default]
    Plus,
    /// The plus layout turned 45 degrees clockwise: 1 front-right, 2 back-right, 3 back-left, 4 front-left.
    X,
    /// The plus layout turned 45 degrees counter-clockwise: 1 front-left, 2 front-right,
    /// 3 back-right, 4 back-left (RotorPy's numbering).
    XFrontLeft,
}

/// What the columns of a vehicle cannot tell.
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleInfo {
    /// The instance whose columns are the vehicle's.
    pub instance: String,
    /// Rotor arrangement.
    pub layout: Layout,
    /// Centre of mass to rotor axis, m.
    pub arm: f64,
    /// Lowest and highest thrust of one rotor, N; a rotor there is drawn as at its limit.
    pub thrust_range: Option<(f64, f64)>,
    /// The instance whose `xd` is this vehicle's desired position.
    pub desired: Option<String>,
}

impl VehicleInfo {
    /// A vehicle of the plus layout with a 0.2 m arm, limits unknown.
    pub fn new(instance: &str) -> VehicleInfo {
        VehicleInfo { instance: instance.into(), layout: Layout::Plus, arm: 0.2, thrust_range: None, desired: None }
    }
}

/// Where a vehicle's attitude is recorded.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Attitude {
    /// Quaternion (w, x, y, z).
    Quaternion([usize; 4]),
    /// Rotation matrix body to inertial, row-major.
    Matrix([usize; 9]),
    /// Roll, pitch, yaw.
    Euler([usize; 3]),
    /// Not recorded: drawn level.
    None,
}

/// A vehicle's columns (indices into the table) and what its info says.
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleColumns {
    /// Layout, arm, limits and desired instance.
    pub info: VehicleInfo,
    /// Position x, y, z.
    pub position: [usize; 3],
    /// Attitude.
    pub attitude: Attitude,
    /// Rotor thrusts.
    pub thrust: Option<[usize; 4]>,
    /// Rotor speeds.
    pub speed: Option<[usize; 4]>,
    /// Desired position.
    pub desired: Option<[usize; 3]>,
}

fn indices<const N: usize>(table: &Table, names: [String; N]) -> Option<[usize; N]> {
    let mut out = [0; N];
    for (slot, name) in out.iter_mut().zip(&names) {
        *slot = table.index(name)?;
    }
    Some(out)
}

fn vector<const N: usize>(table: &Table, instance: &str, variable: &str) -> Option<[usize; N]> {
    indices(table, std::array::from_fn(|i| format!("{instance}.{variable}[{}]", i + 1)))
}

/// The instances that have `variable[1..3]`, in column order.
fn instances_with(table: &Table, variable: &str) -> Vec<String> {
    let suffix = format!(".{variable}[1]");
    table
        .names
        .iter()
        .filter_map(|n| n.strip_suffix(&suffix))
        .filter(|instance| vector::<3>(table, instance, variable).is_some())
        .map(str::to_string)
        .collect()
}

fn trailing_number(name: &str) -> &str {
    &name[name.trim_end_matches(|c: char| c.is_ascii_digit()).len()..]
}

/// The vehicles of `table`, in column order; `infos` gives what is known of some of them
/// (others get [`VehicleInfo::new`]).
pub fn find_vehicles(table: &Table, infos: &[VehicleInfo]) -> Vec<VehicleColumns> {
    let vehicles = instances_with(table, "x");
    let desired = instances_with(table, "xd");
    vehicles
        .iter()
        .filter_map(|instance| {
            let info =
                infos.iter().find(|i| &i.instance == instance).cloned().unwrap_or_else(|| VehicleInfo::new(instance));
            let position = vector(table, instance, "x")?;
            let attitude = if let Some(q) = vector(table, instance, "q") {
                Attitude::Quaternion(q)
            } else if let Some(r) =
                indices(table, std::array::from_fn(|k| format!("{instance}.R[{},{}]", k / 3 + 1, k % 3 + 1)))
            {
                Attitude::Matrix(r)
            } else if let Some(e) = vector(table, instance, "rpy") {
                Attitude::Euler(e)
            } else {
                Attitude::None
            };
            let desired_instance = match &info.desired {
                Some(d) => Some(d.clone()),
                None if vehicles.len() == 1 && desired.len() == 1 => Some(desired[0].clone()),
                None => {
                    let number = trailing_number(instance);
                    let same: Vec<&String> = desired.iter().filter(|d| trailing_number(d) == number).collect();
                    (!number.is_empty() && same.len() == 1).then(|| same[0].clone())
                }
            };
            Some(VehicleColumns {
                position,
                attitude,
                thrust: vector(table, instance, "rotor_thrust"),
                speed: vector(table, instance, "rotor_speed"),
                desired: desired_instance.and_then(|d| vector(table, &d, "xd")),
                info: VehicleInfo { desired: None, ..info },
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(names: &[&str]) -> Table {
        Table::from_rows(names.iter().map(|s| s.to_string()).collect(), &[vec![0.0; names.len()]])
    }

    fn xyz(instance: &str, variable: &str) -> Vec<String> {
        (1..=3).map(|i| format!("{instance}.{variable}[{i}]")).collect()
    }

    #[test]
    fn a_vehicle_is_an_instance_with_a_position_and_its_columns_are_found_by_name() {
        let mut names = vec!["time".to_string()];
        names.extend(xyz("plant", "x"));
        names.extend(xyz("plant", "rpy"));
        names.extend((1..=4).map(|i| format!("plant.rotor_thrust[{i}]")));
        names.extend(xyz("ref", "xd"));
        names.push("plant.v[1]".into());
        let t = Table::from_rows(names.clone(), &[vec![0.0; names.len()]]);
        let found = find_vehicles(&t, &[]);
        assert_eq!(found.len(), 1);
        let v = &found[0];
        assert_eq!(v.info.instance, "plant");
        assert_eq!(v.position, [1, 2, 3]);
        assert_eq!(v.attitude, Attitude::Euler([4, 5, 6]));
        assert_eq!(v.thrust, Some([7, 8, 9, 10]));
        assert_eq!(v.speed, None);
        assert_eq!(v.desired, Some([11, 12, 13]));
    }

    #[test]
    fn fleet_vehicles_take_the_desired_path_of_the_same_number_and_a_quaternion_over_euler() {
        let mut names = vec!["time".to_string()];
        for i in [0, 1, 10] {
            names.extend(xyz(&format!("plant{i}"), "x"));
            names.extend(xyz(&format!("ref{i}"), "xd"));
        }
        names.extend(["plant1.q[1]", "plant1.q[2]", "plant1.q[3]", "plant1.q[4]"].map(String::from));
        names.extend(xyz("plant1", "rpy"));
        let t = table(&names.iter().map(String::as_str).collect::<Vec<_>>());
        let found = find_vehicles(&t, &[]);
        let instances: Vec<&str> = found.iter().map(|v| v.info.instance.as_str()).collect();
        assert_eq!(instances, ["plant0", "plant1", "plant10"]);
        assert_eq!(found[2].desired, Some([t.index("ref10.xd[1]").unwrap(), 17, 18]));
        assert_eq!(found[1].attitude, Attitude::Quaternion([19, 20, 21, 22]));
        assert_eq!(found[0].attitude, Attitude::None);
        // A position with one element missing is no vehicle.
        assert!(find_vehicles(&table(&["time", "p.x[1]", "p.x[2]"]), &[]).is_empty());
    }
}
