//! A derivative of the commanded attitude without the reference's jerk and snap: Rc through
//! a critically damped second-order filter on SO(3),
//!
//! ```text
//! dΩf/dt = ωn² log(Rfᵀ Rc) − 2 ωn Ωf,   dRf/dt = Rf Ωf^,
//! ```
//!
//! advanced once per sample (semi-implicit Euler: Ωf first, then Rf along the new Ωf). The
//! attitude loop then tracks Rf, whose rate Ωf and acceleration dΩf are exact, so its
//! feed-forward carries no differencing noise; Rf follows Rc with the filter's lag (2/ωn − Ts
//! behind a constant rate). Against the thesis' raw differences, whose second difference of Rc is the
//! vehicle's own motion fed back one to two samples late with a gain of up to 4/Ts² (10⁴ /s²
//! at 50 Hz), the filter's gain is bounded by ωn².
//!
//! Choice of ωn: above the position loop (√kx = 3.5 rad/s for the thesis' gains) so its
//! phase lag there stays moderate (about 2 ωc/ωn), and low enough that sensor noise, which
//! reaches Rc through Kv ev and is amplified by up to ωn² in dΩf, does not drive the loop
//! unstable; the semi-implicit update of a critically damped filter has real poles for
//! ωn Ts below about 0.6 and is stable to ωn Ts = 1. Measured with the thesis' gains at 50 Hz
//! (`quadfmi sweep` on the SR condition, 20 seeds): 40 rad/s diverges on every seed, 20 rad/s
//! on 12 of 20, 10 rad/s on none, while the ideal flight of Table 5.1 stays within 2x of the
//! analytic rates' IAES. The default is 10 rad/s (1.6 Hz, ωn Ts = 0.2).

use super::attitude_command::AttitudeCommand;
use super::rate_difference::log_so3;
use nalgebra::{Matrix3, Rotation3, Vector3};

/// Default natural frequency, rad/s.
pub const DEFAULT_BANDWIDTH: f64 = 10.0;

/// The filter's constants.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CommandFilter {
    /// Natural frequency ωn, rad/s.
    pub bandwidth: f64,
    /// Sample period, s.
    pub period: f64,
}

impl CommandFilter {
    /// The state one sample after (rf, wf), driven by the command rc of the new sample: the new
    /// attitude and rate, and the acceleration that led there (so that Ωf changes by exactly
    /// Ts dΩf from sample to sample, and a steady rate shows no acceleration).
    pub fn advance(&self, rf: &Matrix3<f64>, wf: &Vector3<f64>, rc: &Matrix3<f64>) -> AttitudeCommand {
        let (wn, h) = (self.bandwidth, self.period);
        let omega_dot = log_so3(&(rf.transpose() * rc)) * (wn * wn) - wf * (2.0 * wn);
        let omega = wf + omega_dot * h;
        AttitudeCommand { rc: rf * Rotation3::new(omega * h).into_inner(), omega, omega_dot }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::so3::from_euler_zyx;

    fn run(filter: &CommandFilter, command: impl Fn(f64) -> Matrix3<f64>, samples: usize) -> Vec<AttitudeCommand> {
        let mut state = AttitudeCommand { rc: command(0.0), omega: Vector3::zeros(), omega_dot: Vector3::zeros() };
        let mut out = vec![state];
        for k in 1..=samples {
            state = filter.advance(&state.rc, &state.omega, &command(k as f64 * filter.period));
            out.push(state);
        }
        out
    }

    #[test]
    fn a_step_is_reached_without_overshoot() {
        let filter = CommandFilter { bandwidth: DEFAULT_BANDWIDTH, period: 0.02 };
        let target = from_euler_zyx(&Vector3::new(0.5, 0.0, 0.0));
        let states = run(&filter, |t| if t > 0.0 { target } else { Matrix3::identity() }, 250);
        let roll: Vec<f64> = states.iter().map(|s| log_so3(&s.rc).x).collect();
        assert!(roll.iter().all(|r| *r <= 0.5 + 1e-12), "overshoot");
        // Critically damped at 10 rad/s: within 1 % after 1.2 s (12 time constants of 1/ωn).
        assert!((roll[60] - 0.5).abs() < 5e-3, "{}", roll[60]);
        assert!(log_so3(&(states[250].rc.transpose() * target)).norm() < 1e-9);
    }

    #[test]
    fn a_constant_rate_is_followed_with_a_fixed_lag_and_exact_rate() {
        // Rc(t) = exp(t w^): after the transient, Ωf = w, dΩf = 0 and Rf lags by 2/ωn − Ts
        // (2/ωn continuous; the update moves Rf along the new rate, a sample ahead).
        let w = Vector3::new(0.3, -0.2, 0.5);
        let filter = CommandFilter { bandwidth: DEFAULT_BANDWIDTH, period: 0.02 };
        let states = run(&filter, |t| Rotation3::new(w * t).into_inner(), 250);
        let last = states[250];
        assert!((last.omega - w).norm() < 1e-6, "{}", last.omega);
        assert!(last.omega_dot.norm() < 1e-4);
        let lag = log_so3(&(last.rc.transpose() * Rotation3::new(w * 5.0).into_inner()));
        assert!((lag - w * (2.0 / DEFAULT_BANDWIDTH - 0.02)).norm() < 1e-6, "{lag}");
    }
}
