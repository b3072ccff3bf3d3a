//! The distributions of random factors, each drawn by its inverse CDF from one uniform
//! number, so that the Latin hypercube (a uniform per stratum) works for all of them alike.

use quadfmi_fmi_import::variables::Value;

/// A distribution of a random factor.
#[derive(Clone, Debug, PartialEq)]
pub enum Distribution {
    /// Uniform on [low, high).
    Uniform {
        /// Lower bound.
        low: f64,
        /// Upper bound.
        high: f64,
    },
    /// Normal with this mean and standard deviation.
    Normal {
        /// Mean.
        mean: f64,
        /// Standard deviation.
        std: f64,
    },
    /// exp(N(mu, sigma)): log-normal with the mean `mu` and standard deviation `sigma` of the
    /// logarithm.
    LogNormal {
        /// Mean of ln x.
        mu: f64,
        /// Standard deviation of ln x.
        sigma: f64,
    },
    /// Integers from `low` to `high`, both included, equally likely (seeds).
    Integers {
        /// Smallest value.
        low: i64,
        /// Largest value.
        high: i64,
    },
}

impl Distribution {
    /// Why the parameters are unusable, if they are.
    pub fn check(&self) -> Result<(), String> {
        let finite = |name: &str, v: f64| if v.is_finite() { Ok(()) } else { Err(format!("{name} {v} is not finite")) };
        match *self {
            Distribution::Uniform { low, high } => {
                finite("low", low)?;
                finite("high", high)?;
                if high <= low {
                    return Err(format!("uniform needs low < high, but [{low:?}, {high:?}]"));
                }
            }
            Distribution::Normal { mean, std } => {
                finite("mean", mean)?;
                finite("std", std)?;
                if std <= 0.0 {
                    return Err(format!("normal needs a standard deviation > 0, not {std:?}"));
                }
            }
            Distribution::LogNormal { mu, sigma } => {
                finite("mu", mu)?;
                finite("sigma", sigma)?;
                if sigma <= 0.0 {
                    return Err(format!("lognormal needs sigma > 0, not {sigma:?}"));
                }
            }
            Distribution::Integers { low, high } => {
                if high < low {
                    return Err(format!("integers needs low <= high, but [{low}, {high}]"));
                }
            }
        }
        Ok(())
    }

    /// The value at probability `u` in (0, 1): the inverse of the CDF.
    pub fn quantile(&self, u: f64) -> Value {
        match *self {
            Distribution::Uniform { low, high } => Value::Float(low + (high - low) * u),
            Distribution::Normal { mean, std } => Value::Float(mean + std * standard_normal_quantile(u)),
            Distribution::LogNormal { mu, sigma } => Value::Float((mu + sigma * standard_normal_quantile(u)).exp()),
            Distribution::Integers { low, high } => {
                let count = (high as i128 - low as i128 + 1) as f64;
                let k = ((u * count) as i128).min(high as i128 - low as i128);
                Value::Int((low as i128 + k) as i64)
            }
        }
    }
}

/// Φ⁻¹(p), the standard normal quantile, by Acklam's rational approximation (relative error
/// below 1.15e-9 over (0, 1)): far below the sampling error of any study.
pub fn standard_normal_quantile(p: f64) -> f64 {
    const A: [f64; 6] = [
        -3.969683028665376e+01,
        2.209460984245205e+02,
        -2.759285104469687e+02,
        1.38357751867269e+02,
        -3.066479806614716e+01,
        2.506628277459239e+00,
    ];
    const B: [f64; 5] = [
        -5.447609879822406e+01,
        1.615858368580409e+02,
        -1.556989798598866e+02,
        6.680131188771972e+01,
        -1.328068155288572e+01,
    ];
    const C: [f64; 6] = [
        -7.784894002430293e-03,
        -3.223964580411365e-01,
        -2.400758277161838e+00,
        -2.549732539343734e+00,
        4.374664141464968e+00,
        2.938163982698783e+00,
    ];
    const D: [f64; 4] = [7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00, 3.754408661907416e+00];
    const LOW: f64 = 0.02425;
    let tail = |q: f64| {
        (((((C[0] * q + C[1]) * q + C[2]) * q + C[3]) * q + C[4]) * q + C[5])
            / ((((D[0] * q + D[1]) * q + D[2]) * q + D[3]) * q + 1.0)
    };
    if p < LOW {
        tail((-2.0 * p.ln()).sqrt())
    } else if p > 1.0 - LOW {
        -tail((-2.0 * (1.0 - p).ln()).sqrt())
    } else {
        let q = p - 0.5;
        let r = q * q;
        (((((A[0] * r + A[1]) * r + A[2]) * r + A[3]) * r + A[4]) * r + A[5]) * q
            / (((((B[0] * r + B[1]) * r + B[2]) * r + B[3]) * r + B[4]) * r + 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normal_quantiles_match_tabulated_values() {
        // Φ⁻¹ at 0.5, 0.975, 0.01 and 1e-6 (scipy.stats.norm.ppf).
        for (p, z) in [(0.5, 0.0), (0.975, 1.959963984540054), (0.01, -2.3263478740408408), (1e-6, -4.753424308822899)]
        {
            let got = standard_normal_quantile(p);
            assert!((got - z).abs() <= 1.2e-9 * z.abs().max(1.0), "Φ⁻¹({p}) = {got}, not {z}");
        }
    }

    #[test]
    fn bad_parameters_are_refused() {
        assert!(Distribution::Uniform { low: 2.0, high: 1.0 }.check().is_err());
        assert!(Distribution::Normal { mean: 0.0, std: -1.0 }.check().is_err());
        assert!(Distribution::LogNormal { mu: 0.0, sigma: 0.0 }.check().is_err());
        assert!(Distribution::Integers { low: 5, high: 4 }.check().is_err());
        assert!(Distribution::Uniform { low: 0.0, high: f64::INFINITY }.check().is_err());
        assert!(Distribution::Integers { low: 4, high: 4 }.check().is_ok());
    }

    #[test]
    fn integers_reach_both_ends_and_no_further() {
        let d = Distribution::Integers { low: -2, high: 2 };
        assert_eq!(d.quantile(1e-12), Value::Int(-2));
        assert_eq!(d.quantile(1.0 - 1e-16), Value::Int(2));
        assert_eq!(d.quantile(0.5), Value::Int(0));
    }
}
