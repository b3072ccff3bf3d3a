//! The case plan: case `i` → one value per factor, computed from `i` alone.
//!
//! Cases are the grid points (the cartesian product of the grid factors, the first factor of
//! the file outermost) times the samples of the random factors, samples innermost: case `i`
//! is grid point `i / samples`, sample `i % samples`. Sample `s` draws factor `f` from the
//! counter-based generator keyed by (study seed, s, hash of f's name), so every grid point
//! gets the same draws (common random numbers: grid points are compared on the same seeds)
//! and adding a factor does not change the draws of the others. A Latin hypercube puts
//! sample `s` of factor `f` in stratum `π_f(s)` of `samples` equal-probability strata, with
//! one permutation `π_f` per factor drawn from the study seed.

use quadfmi_fmi_import::variables::Value;

use crate::factor::{Factor, Levels};
use crate::random::{permutation, stream, uniform};

/// Which values every case gets.
#[derive(Clone, Debug)]
pub struct Plan {
    factors: Vec<Factor>,
    samples: u64,
    seed: u64,
    /// Per factor: the stratum of each sample (Latin hypercube random factors only).
    strata: Vec<Option<Vec<u32>>>,
    count: u64,
}

/// A stable key for a factor's draws: FNV-1a of its name.
fn name_key(name: &str) -> u64 {
    name.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| (h ^ b as u64).wrapping_mul(0x100_0000_01b3))
}

/// The most cases a study may have: its table holds a row per case.
pub const MAX_CASES: u64 = 1_000_000_000;

/// The most strata a Latin hypercube may hold, samples times random factors (4 bytes each).
pub const MAX_STRATA: u64 = 100_000_000;

impl Plan {
    /// The plan of `factors` with `samples` samples per grid point; errs if the study has
    /// more than [`MAX_CASES`] cases or a Latin hypercube more than [`MAX_STRATA`] strata.
    pub fn new(factors: Vec<Factor>, samples: u64, seed: u64, latin_hypercube: bool) -> Result<Plan, String> {
        let mut count = samples;
        let mut sizes = Vec::new();
        for f in &factors {
            if let Levels::Grid(values) = &f.levels {
                count = count.saturating_mul(values.len() as u64);
                sizes.push(values.len().to_string());
            }
        }
        if count > MAX_CASES {
            sizes.push(format!("{samples} samples"));
            let total = if count == u64::MAX { "over 2^64".to_string() } else { count.to_string() };
            return Err(format!(
                "the study has {total} cases ({}), more than the limit of {MAX_CASES}",
                sizes.join(" x ")
            ));
        }
        let random = factors.iter().filter(|f| matches!(f.levels, Levels::Random(_))).count() as u64;
        if latin_hypercube && samples.saturating_mul(random) > MAX_STRATA {
            return Err(format!(
                "a Latin hypercube of {samples} samples of {random} random factor{} holds {} strata, more than the limit of {MAX_STRATA}",
                if random == 1 { "" } else { "s" },
                samples.saturating_mul(random)
            ));
        }
        let strata = factors
            .iter()
            .map(|f| match (&f.levels, latin_hypercube) {
                (Levels::Random(_), true) => {
                    Some(permutation(samples as usize, &[seed, stream::PERMUTATION, name_key(&f.name)]))
                }
                _ => None,
            })
            .collect();
        Ok(Plan { factors, samples, seed, strata, count })
    }

    /// Number of cases.
    pub fn count(&self) -> u64 {
        self.count
    }

    /// The factors, in column order.
    pub fn factors(&self) -> &[Factor] {
        &self.factors
    }

    /// The value of every factor in case `case` (< [`Plan::count`]), in column order.
    pub fn values(&self, case: u64) -> Vec<Value> {
        let sample = case % self.samples;
        let mut grid = case / self.samples;
        let mut values = vec![Value::Int(0); self.factors.len()];
        // The last grid factor varies fastest.
        for (k, f) in self.factors.iter().enumerate().rev() {
            if let Levels::Grid(levels) = &f.levels {
                let n = levels.len() as u64;
                values[k] = levels[(grid % n) as usize].clone();
                grid /= n;
            }
        }
        for (k, f) in self.factors.iter().enumerate() {
            if let Levels::Random(d) = &f.levels {
                let u = uniform(&[self.seed, stream::DRAW, sample, name_key(&f.name)]);
                let u = match &self.strata[k] {
                    Some(strata) => (strata[sample as usize] as f64 + u) / self.samples as f64,
                    None => u,
                };
                values[k] = d.quantile(u);
            }
        }
        values
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::distribution::Distribution;
    use crate::factor::Target;

    fn grid(name: &str, values: &[i64]) -> Factor {
        let levels = Levels::Grid(values.iter().map(|v| Value::Int(*v)).collect());
        Factor { name: name.into(), levels, target: Target::Variable(name.into()), line: 1 }
    }

    fn random(name: &str, d: Distribution) -> Factor {
        Factor { name: name.into(), levels: Levels::Random(d), target: Target::Variable(name.into()), line: 1 }
    }

    #[test]
    fn the_grid_is_a_cartesian_product_with_samples_innermost() {
        let plan = Plan::new(vec![grid("a.p", &[1, 2]), grid("a.q", &[10, 20, 30])], 2, 7, false).expect("plan");
        assert_eq!(plan.count(), 12);
        let firsts: Vec<(Value, Value)> =
            (0..12).map(|i| plan.values(i)).map(|v| (v[0].clone(), v[1].clone())).collect();
        assert_eq!(firsts[0], (Value::Int(1), Value::Int(10)));
        assert_eq!(firsts[1], firsts[0], "two samples of each grid point");
        assert_eq!(firsts[2], (Value::Int(1), Value::Int(20)));
        assert_eq!(firsts[11], (Value::Int(2), Value::Int(30)));
    }

    #[test]
    fn draws_depend_on_the_sample_and_the_factor_name_only() {
        let d = Distribution::Uniform { low: 0.0, high: 1.0 };
        let a = Plan::new(vec![grid("a.p", &[1, 2]), random("a.r", d.clone())], 5, 3, false).expect("plan");
        let b = Plan::new(vec![random("b.s", d.clone()), random("a.r", d)], 5, 3, false).expect("plan");
        for s in 0..5 {
            assert_eq!(a.values(s)[1], a.values(5 + s)[1], "same draws at every grid point");
            assert_eq!(a.values(s)[1], b.values(s)[1], "another factor does not change them");
        }
        assert_ne!(a.values(0)[1], a.values(1)[1]);
    }

    #[test]
    fn latin_hypercube_strata_are_each_hit_once() {
        let n = 1000;
        let factors = vec![
            random("a.u", Distribution::Uniform { low: -2.0, high: 3.0 }),
            random("a.n", Distribution::Normal { mean: 1.0, std: 2.0 }),
        ];
        let plan = Plan::new(factors, n, 11, true).expect("plan");
        let mut uniform_hits = vec![0; n as usize];
        let mut normal_hits = vec![0; n as usize];
        for i in 0..n {
            let v = plan.values(i);
            let u = (v[0].as_f64().unwrap() + 2.0) / 5.0;
            uniform_hits[(u * n as f64) as usize] += 1;
            // Back to the probability through the normal CDF's inverse: the stratum is the
            // k with Φ⁻¹(k/n) <= z < Φ⁻¹((k+1)/n).
            let z = (v[1].as_f64().unwrap() - 1.0) / 2.0;
            let k = (0..n as usize)
                .find(|&k| {
                    let hi = crate::distribution::standard_normal_quantile((k + 1) as f64 / n as f64);
                    k + 1 == n as usize || z < hi
                })
                .unwrap();
            normal_hits[k] += 1;
        }
        assert!(uniform_hits.iter().all(|&h| h == 1), "uniform strata: {uniform_hits:?}");
        assert!(normal_hits.iter().all(|&h| h == 1), "normal strata");
    }

    #[test]
    fn too_many_cases_or_strata_are_refused_with_the_limit() {
        let d = Distribution::Uniform { low: 0.0, high: 1.0 };
        let e = Plan::new(vec![random("a.r", d.clone())], 1_000_000_000_000, 0, false).unwrap_err();
        assert_eq!(e, "the study has 1000000000000 cases (1000000000000 samples), more than the limit of 1000000000");
        let e = Plan::new(vec![grid("a.p", &[1, 2, 3, 4])], 1 << 62, 0, false).unwrap_err();
        assert_eq!(
            e,
            "the study has over 2^64 cases (4 x 4611686018427387904 samples), more than the limit of 1000000000"
        );
        let e = Plan::new(vec![random("a.r", d.clone()), random("a.s", d)], 400_000_000, 0, true).unwrap_err();
        assert_eq!(e, "a Latin hypercube of 400000000 samples of 2 random factors holds 800000000 strata, more than the limit of 100000000");
    }
}
