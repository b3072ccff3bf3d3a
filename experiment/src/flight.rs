//! The recorded signals of one run, taken from the recorder's columns by name, and what is
//! derived from them: position errors, attitude commands, Ψ, the thrust rearrangement
//! U1..U4 and the Table 5.2 row.
//!
//! Columns (as the master names them): `plant.x[i]`, `plant.rpy[i]`,
//! `plant.rotor_thrust[i]`, `ref.xd[i]`; the attitude command is `ctrl.Rc[i,j]` (geometric)
//! or `ctrl.rpy_cmd[i]` (PID); `ctrl.Psi` is used when recorded, else Ψ is computed from the
//! command and the true attitude.

use nalgebra::{Matrix3, Vector3};
use quadfmi_quadrotor::metrics::Table52Row;
use quadfmi_quadrotor::so3::{euler_zyx, from_euler_zyx};

use crate::error::{ExperimentError, Result};

/// A run as recorded, column by column: names, times and the values of each column. It is the
/// run's observer, and keeps the values by column because everything after the run reads whole
/// columns (a case of a study some thirty of them): each is one contiguous copy, and a row
/// costs no allocation of its own.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Record {
    /// Column names, without the time column.
    pub columns: Vec<String>,
    /// Row times, s.
    pub times: Vec<f64>,
    /// The values of each column of `columns`, one per row.
    pub values: Vec<Vec<f64>>,
}

impl Record {
    /// The record of `rows`, one value per column each (NaN where a row is short).
    pub fn from_rows(columns: Vec<String>, times: Vec<f64>, rows: &[Vec<f64>]) -> Record {
        let values =
            (0..columns.len()).map(|c| rows.iter().map(|r| r.get(c).copied().unwrap_or(f64::NAN)).collect()).collect();
        Record { columns, times, values }
    }

    /// The column `name`, if recorded.
    pub fn series(&self, name: &str) -> Option<Vec<f64>> {
        let c = self.columns.iter().position(|n| n == name)?;
        Some(self.values[c].clone())
    }
}

impl quadfmi_master::Observer for Record {
    fn start(&mut self, columns: &quadfmi_master::ColumnNames) -> quadfmi_fmi_import::Result<()> {
        self.columns = columns.to_vec();
        self.values = vec![Vec::new(); columns.len()];
        Ok(())
    }

    fn record(&mut self, time: f64, values: &[f64]) -> quadfmi_fmi_import::Result<()> {
        self.times.push(time);
        for (c, column) in self.values.iter_mut().enumerate() {
            column.push(values.get(c).copied().unwrap_or(f64::NAN));
        }
        Ok(())
    }

    fn finish(&mut self) -> quadfmi_fmi_import::Result<()> {
        Ok(())
    }
}

/// Three series, one per axis or angle.
pub type Triple = [Vec<f64>; 3];

/// The signals of one flight the report and the indices need.
#[derive(Clone, Debug, PartialEq)]
pub struct Flight {
    /// Sample times, s.
    pub t: Vec<f64>,
    /// True position, m (inertial, z down).
    pub x: Triple,
    /// Desired position, m.
    pub xd: Triple,
    /// True roll, pitch, yaw, rad.
    pub rpy: Triple,
    /// Commanded roll, pitch, yaw, rad.
    pub rpy_cmd: Triple,
    /// Attitude error function Ψ = ½ tr(I − Rcᵀ R).
    pub psi: Vec<f64>,
    /// Rotor thrusts T1..T4, N.
    pub thrust: [Vec<f64>; 4],
}

fn column(record: &Record, run: &str, name: &str) -> Result<Vec<f64>> {
    record.series(name).ok_or_else(|| ExperimentError::MissingColumn { run: run.to_string(), column: name.to_string() })
}

fn triple(record: &Record, run: &str, base: &str) -> Result<Triple> {
    Ok([
        column(record, run, &format!("{base}[1]"))?,
        column(record, run, &format!("{base}[2]"))?,
        column(record, run, &format!("{base}[3]"))?,
    ])
}

fn matrix_at(m: &[Vec<f64>; 9], k: usize) -> Matrix3<f64> {
    Matrix3::from_fn(|i, j| m[3 * i + j][k])
}

/// Ψ = ½ tr(I − Rcᵀ R) = ½ (3 − Σ Rc_ij R_ij).
pub fn attitude_error_function(rc: &Matrix3<f64>, r: &Matrix3<f64>) -> f64 {
    0.5 * (3.0 - rc.component_mul(r).sum())
}

impl Flight {
    /// Extracts a flight from a record; `run` names it in errors.
    pub fn from_record(record: &Record, run: &str) -> Result<Flight> {
        let x = triple(record, run, "plant.x")?;
        let xd = triple(record, run, "ref.xd")?;
        let rpy = triple(record, run, "plant.rpy")?;
        let thrust = [1, 2, 3, 4].map(|i| column(record, run, &format!("plant.rotor_thrust[{i}]")));
        let [t1, t2, t3, t4] = thrust;
        let thrust = [t1?, t2?, t3?, t4?];
        let n = record.times.len();
        let r_at = |k: usize| from_euler_zyx(&Vector3::new(rpy[0][k], rpy[1][k], rpy[2][k]));
        let (rpy_cmd, rc_at): (Triple, Vec<Matrix3<f64>>) = if record.series("ctrl.Rc[1,1]").is_some() {
            let mut rc: [Vec<f64>; 9] = Default::default();
            for (e, slot) in rc.iter_mut().enumerate() {
                *slot = column(record, run, &format!("ctrl.Rc[{},{}]", e / 3 + 1, e % 3 + 1))?;
            }
            let mats: Vec<Matrix3<f64>> = (0..n).map(|k| matrix_at(&rc, k)).collect();
            let angles: Vec<Vector3<f64>> = mats.iter().map(euler_zyx).collect();
            ([0, 1, 2].map(|i| angles.iter().map(|a| a[i]).collect()), mats)
        } else {
            let cmd = triple(record, run, "ctrl.rpy_cmd")?;
            let mats = (0..n).map(|k| from_euler_zyx(&Vector3::new(cmd[0][k], cmd[1][k], cmd[2][k]))).collect();
            (cmd, mats)
        };
        let psi = match record.series("ctrl.Psi") {
            Some(p) => p,
            None => (0..n).map(|k| attitude_error_function(&rc_at[k], &r_at(k))).collect(),
        };
        Ok(Flight { t: record.times.clone(), x, xd, rpy, rpy_cmd, psi, thrust })
    }

    /// Position errors e = x − xd per axis, m.
    pub fn errors(&self) -> Triple {
        [0, 1, 2].map(|i| self.x[i].iter().zip(&self.xd[i]).map(|(a, b)| a - b).collect())
    }

    /// The thesis' rearrangement of the thrusts: U1 = T1+T2+T3+T4, U2 = T4−T2, U3 = T3−T1,
    /// U4 = T1−T2+T3−T4.
    pub fn u_terms(&self) -> [Vec<f64>; 4] {
        let [t1, t2, t3, t4] = &self.thrust;
        let n = self.t.len();
        let at = |f: &dyn Fn(usize) -> f64| (0..n).map(f).collect::<Vec<f64>>();
        [
            at(&|k| t1[k] + t2[k] + t3[k] + t4[k]),
            at(&|k| t4[k] - t2[k]),
            at(&|k| t3[k] - t1[k]),
            at(&|k| t1[k] - t2[k] + t3[k] - t4[k]),
        ]
    }

    /// The Table 5.2 indices of this flight (trapezoidal rule over the recorded samples).
    pub fn indices(&self) -> Table52Row {
        let e = self.errors();
        Table52Row::compute(
            &self.t,
            [&e[0], &e[1], &e[2]],
            [&self.thrust[0], &self.thrust[1], &self.thrust[2], &self.thrust[3]],
        )
    }

    /// The largest position error norm, m (NaN if any sample is not finite).
    pub fn max_error_norm(&self) -> f64 {
        let e = self.errors();
        (0..self.t.len()).map(|k| (e[0][k].powi(2) + e[1][k].powi(2) + e[2][k].powi(2)).sqrt()).fold(0.0, |m, v| {
            if v.is_nan() || m.is_nan() {
                f64::NAN
            } else {
                m.max(v)
            }
        })
    }

    /// Keeps every `stride`-th sample (and the last), for writing and plotting.
    pub fn decimated(&self, stride: usize) -> Flight {
        let stride = stride.max(1);
        let n = self.t.len();
        let keep: Vec<usize> = (0..n).filter(|k| k % stride == 0 || k + 1 == n).collect();
        let pick = |v: &Vec<f64>| keep.iter().map(|&k| v[k]).collect::<Vec<f64>>();
        Flight {
            t: pick(&self.t),
            x: self.x.each_ref().map(pick),
            xd: self.xd.each_ref().map(pick),
            rpy: self.rpy.each_ref().map(pick),
            rpy_cmd: self.rpy_cmd.each_ref().map(pick),
            psi: pick(&self.psi),
            thrust: self.thrust.each_ref().map(pick),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A record of a hover 0.1 m off the reference in x, with constant thrusts.
    fn synthetic(with_rc: bool) -> Record {
        let mut columns: Vec<String> = Vec::new();
        for base in ["plant.x", "ref.xd", "plant.rpy"] {
            for i in 1..=3 {
                columns.push(format!("{base}[{i}]"));
            }
        }
        for i in 1..=4 {
            columns.push(format!("plant.rotor_thrust[{i}]"));
        }
        if with_rc {
            for i in 1..=3 {
                for j in 1..=3 {
                    columns.push(format!("ctrl.Rc[{i},{j}]"));
                }
            }
        } else {
            for i in 1..=3 {
                columns.push(format!("ctrl.rpy_cmd[{i}]"));
            }
        }
        let times: Vec<f64> = (0..=10).map(|k| k as f64 * 0.1).collect();
        let yaw_cmd: f64 = 0.3;
        let rows = times
            .iter()
            .map(|_| {
                let mut r = vec![0.1, 0.0, -1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 4.0];
                if with_rc {
                    let rc = from_euler_zyx(&Vector3::new(0.0, 0.0, yaw_cmd));
                    for i in 0..3 {
                        for j in 0..3 {
                            r.push(rc[(i, j)]);
                        }
                    }
                } else {
                    r.extend([0.0, 0.0, yaw_cmd]);
                }
                r
            })
            .collect::<Vec<_>>();
        Record::from_rows(columns, times, &rows)
    }

    #[test]
    fn a_record_is_kept_by_column() {
        let rows = [vec![1.0, 2.0], vec![3.0]];
        let r = Record::from_rows(vec!["a".into(), "b".into()], vec![0.0, 0.1], &rows);
        assert_eq!(r.series("a"), Some(vec![1.0, 3.0]));
        let b = r.series("b").expect("b");
        assert!(b[0] == 2.0 && b[1].is_nan(), "a short row reads as NaN: {b:?}");
        assert_eq!(r.series("c"), None);
        // The same, recorded as a run records it.
        use quadfmi_master::Observer;
        let mut observed = Record::default();
        observed.start(&r.columns.iter().collect()).unwrap();
        for (t, row) in r.times.iter().zip(&rows) {
            observed.record(*t, row).unwrap();
        }
        observed.finish().unwrap();
        assert_eq!((&observed.columns, &observed.times, &observed.values[0]), (&r.columns, &r.times, &r.values[0]));
        assert!(observed.values[1][0] == 2.0 && observed.values[1][1].is_nan());
    }

    #[test]
    fn errors_indices_and_u_terms_from_columns() {
        let f = Flight::from_record(&synthetic(false), "test").expect("flight");
        let row = f.indices();
        // e_x = 0.1 m for 1 s: IAE 0.1 m s, ISE 0.01 m² s, MAE 0.1 m; other axes zero.
        assert!((row.axes[0].iae - 0.1).abs() < 1e-12);
        assert!((row.axes[0].ise - 0.01).abs() < 1e-12);
        assert!((row.axes[0].mae - 0.1).abs() < 1e-12);
        assert_eq!(row.axes[2].iae, 0.0);
        // TPG_i = T_i × 1 s, constant thrust has no variance.
        for (i, r) in row.rotors.iter().enumerate() {
            assert!((r.tpg - (i + 1) as f64).abs() < 1e-12);
            assert!(r.tv.abs() < 1e-12);
        }
        let u = f.u_terms();
        assert_eq!([u[0][3], u[1][3], u[2][3], u[3][3]], [10.0, 2.0, 2.0, -2.0]);
        assert!((f.max_error_norm() - 0.1).abs() < 1e-12);
    }

    #[test]
    fn commands_and_psi_agree_between_rc_and_rpy_cmd() {
        // A pure yaw error of 0.3 rad: Ψ = ½ tr(I − Rz(0.3)) = 1 − cos 0.3.
        let from_rpy = Flight::from_record(&synthetic(false), "pid").expect("pid");
        let from_rc = Flight::from_record(&synthetic(true), "geo").expect("geo");
        let expected = 1.0 - 0.3f64.cos();
        assert!((from_rpy.psi[4] - expected).abs() < 1e-12);
        assert!((from_rc.psi[4] - expected).abs() < 1e-12);
        assert!((from_rc.rpy_cmd[2][4] - 0.3).abs() < 1e-12);
    }

    #[test]
    fn a_missing_column_is_named() {
        let mut r = synthetic(false);
        r.columns[11] = "plant.rotor_thrust_renamed".into();
        let err = Flight::from_record(&r, "pid_sr").expect_err("missing");
        assert!(err.to_string().contains("plant.rotor_thrust[3]") && err.to_string().contains("pid_sr"), "{err}");
    }

    #[test]
    fn decimation_keeps_the_last_sample() {
        let f = Flight::from_record(&synthetic(false), "pid").expect("flight").decimated(3);
        assert_eq!(f.t.len(), 5);
        assert!((f.t[4] - 1.0).abs() < 1e-12);
    }
}
