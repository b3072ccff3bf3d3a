//! Random factors: the sample mean and variance of 10,000 draws of each distribution lie
//! within 4 standard errors of the distribution's (a false alarm has probability below 1e-4
//! per check); a Latin hypercube hits each of its strata once.

mod common;

use common::{shared_fmu, Scratch};
use quadfmi_study::Study;

const N: u64 = 10_000;

/// Draws of every factor of a study of `N` samples.
fn draws(dir: &Scratch, factors: &str, latin: bool) -> Vec<Vec<f64>> {
    let fmu = shared_fmu("fmi3-reference/Dahlquist.fmu");
    let instances: String = ["a", "b", "c", "d"]
        .iter()
        .map(|i| format!("[instances.{i}]\nfmu = \"{}\"\nperiod = 0.1\n", fmu.display()))
        .collect();
    dir.write("system.toml", &format!("[master]\nstop = 1.0\n{instances}"));
    let path = dir.write(
        "study.toml",
        &format!("system = \"system.toml\"\nseed = 99\nsamples = {N}\nlatin_hypercube = {latin}\n[factors]\n{factors}"),
    );
    let study = Study::load(&path).unwrap();
    assert_eq!(study.case_count(), N);
    let mut columns = vec![Vec::new(); study.factors().len()];
    for i in 0..N {
        for (k, v) in study.case(i).unwrap().values.iter().enumerate() {
            columns[k].push(v.as_f64().unwrap());
        }
    }
    columns
}

/// Checks the sample mean and variance against the mean `mu`, variance `var` and fourth
/// central moment `m4` of the distribution: the standard error of the mean is sqrt(var/n),
/// that of the sample variance sqrt((m4 - var²)/n).
fn check(name: &str, x: &[f64], mu: f64, var: f64, m4: f64) {
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    let s2 = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0);
    assert!((mean - mu).abs() < 4.0 * (var / n).sqrt(), "{name}: mean {mean}, expected {mu}");
    assert!((s2 - var).abs() < 4.0 * ((m4 - var * var) / n).sqrt(), "{name}: variance {s2}, expected {var}");
}

#[test]
fn sample_moments_are_within_their_statistical_bounds() {
    let dir = Scratch::new("moments");
    for latin in [false, true] {
        let d = draws(
            &dir,
            "a.k = { uniform = [-1.0, 3.0] }\nb.k = { normal = [2.0, 0.5] }\nc.k = { lognormal = [0.0, 0.5] }\nd = { integers = [1, 6], scales = { \"d.k\" = 1.0 } }\n",
            latin,
        );
        let w: f64 = 4.0;
        check("uniform", &d[0], 1.0, w * w / 12.0, w.powi(4) / 80.0);
        check("normal", &d[1], 2.0, 0.25, 3.0 * 0.25 * 0.25);
        // Log-normal: mean e^{σ²/2}, variance (e^{σ²} - 1) e^{σ²}, kurtosis e^{4σ²} + 2e^{3σ²} + 3e^{2σ²} - 3.
        let s2: f64 = 0.25;
        let var = (s2.exp() - 1.0) * s2.exp();
        let kurtosis = (4.0 * s2).exp() + 2.0 * (3.0 * s2).exp() + 3.0 * (2.0 * s2).exp() - 3.0;
        check("lognormal", &d[2], (s2 / 2.0).exp(), var, kurtosis * var * var);
        // A die: variance (m² - 1)/12, fourth moment (m² - 1)(3m² - 7)/240 for m = 6 faces.
        let m: f64 = 6.0;
        check("integers", &d[3], 3.5, (m * m - 1.0) / 12.0, (m * m - 1.0) * (3.0 * m * m - 7.0) / 240.0);
        assert!(d[3].iter().all(|v| v.fract() == 0.0 && (1.0..=6.0).contains(v)));
    }
}

#[test]
fn latin_hypercube_strata_are_each_hit_once() {
    let dir = Scratch::new("lhs");
    let d = draws(&dir, "a.k = { uniform = [0.0, 2.0] }\nb.k = { uniform = [10.0, 20.0] }\n", true);
    for (column, (lo, hi)) in d.iter().zip([(0.0, 2.0), (10.0, 20.0)]) {
        let mut hits = vec![0u32; N as usize];
        for v in column {
            hits[((v - lo) / (hi - lo) * N as f64) as usize] += 1;
        }
        assert!(hits.iter().all(|&h| h == 1), "every stratum once");
    }
}
