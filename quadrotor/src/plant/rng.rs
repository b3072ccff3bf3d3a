//! A small deterministic random number generator for the plant's noise sources.
//!
//! xoshiro256++ (Blackman and Vigna) seeded through splitmix64, so that a 32-bit seed and a
//! stream number give a well-mixed 256-bit state. Uniform numbers use the top 53 bits; normal
//! numbers use Marsaglia's polar method with a logarithm computed from `+ − × ÷` and `sqrt`
//! only, so the whole stream is bit-identical on every platform (it never calls the C
//! library's `log`, whose last bit differs between implementations). The state is plain data
//! and serialises with serde, which is what FMU state save/restore needs.

use serde::{Deserialize, Serialize};

/// xoshiro256++ with a cached second normal deviate.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Rng {
    s: [u64; 4],
    spare_normal: Option<f64>,
}

/// One step of splitmix64: advances `state` and returns the next output.
fn splitmix64(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

impl Rng {
    /// A generator for `stream` of `seed`: different streams of one seed are independent
    /// sequences (the plant uses one for the wind, one for the sensors).
    pub fn new(seed: i32, stream: u64) -> Rng {
        // Mix the stream into the seed through one splitmix round so that neighbouring
        // (seed, stream) pairs start far apart.
        let mut mix = (seed as i64 as u64) ^ stream.wrapping_mul(0xD1B5_4A32_D192_ED03);
        let mut sm = splitmix64(&mut mix);
        let s = [splitmix64(&mut sm), splitmix64(&mut sm), splitmix64(&mut sm), splitmix64(&mut sm)];
        // splitmix64 is a bijection of a counter, so four consecutive outputs are never all
        // zero: the state is valid for xoshiro.
        Rng { s, spare_normal: None }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        let s = &mut self.s;
        let result = s[0].wrapping_add(s[3]).rotate_left(23).wrapping_add(s[0]);
        let t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = s[3].rotate_left(45);
        result
    }

    /// Uniform on [0, 1), a multiple of 2⁻⁵³.
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform on [−a, a) for a ≥ 0.
    pub fn uniform_symmetric(&mut self, a: f64) -> f64 {
        a * (2.0 * self.uniform() - 1.0)
    }

    /// Standard normal deviate (polar method; every other call returns the cached spare).
    pub fn normal(&mut self) -> f64 {
        if let Some(z) = self.spare_normal.take() {
            return z;
        }
        loop {
            let u = 2.0 * self.uniform() - 1.0;
            let v = 2.0 * self.uniform() - 1.0;
            let s = u * u + v * v;
            if s > 0.0 && s < 1.0 {
                let factor = (-2.0 * ln(s) / s).sqrt();
                self.spare_normal = Some(v * factor);
                return u * factor;
            }
        }
    }
}

/// Natural logarithm of a positive normal number from basic arithmetic only (bit-identical
/// everywhere; within a few ulp of the true value).
///
/// x = 2^e m with m in [√½, √2); ln m = 2 atanh(s), s = (m − 1)/(m + 1), |s| < 0.172, summed
/// to s²¹ where the next term is below 1e-18.
fn ln(x: f64) -> f64 {
    const LN_2: f64 = std::f64::consts::LN_2;
    let bits = x.to_bits();
    let mut e = ((bits >> 52) & 0x7ff) as i64 - 1023;
    let mut m = f64::from_bits((bits & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000);
    if m > std::f64::consts::SQRT_2 {
        m *= 0.5;
        e += 1;
    }
    let s = (m - 1.0) / (m + 1.0);
    let s2 = s * s;
    // Horner on 1 + s²/3 + s⁴/5 + … + s²⁰/21.
    const INV_ODD: [f64; 11] = [
        1.0 / 21.0,
        1.0 / 19.0,
        1.0 / 17.0,
        1.0 / 15.0,
        1.0 / 13.0,
        1.0 / 11.0,
        1.0 / 9.0,
        1.0 / 7.0,
        1.0 / 5.0,
        1.0 / 3.0,
        1.0,
    ];
    let mut sum = 0.0;
    for c in INV_ODD {
        sum = sum * s2 + c;
    }
    e as f64 * LN_2 + 2.0 * s * sum
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn xoshiro_matches_the_reference_implementation() {
        // Reference values: the C reference xoshiro256plusplus.c started from s = {1, 2, 3, 4}.
        let mut rng = Rng { s: [1, 2, 3, 4], spare_normal: None };
        let expected: [u64; 4] = [41943041, 58720359, 3588806011781223, 3591011842654386];
        for e in expected {
            assert_eq!(rng.next_u64(), e);
        }
    }

    #[test]
    fn splitmix_matches_the_reference_implementation() {
        // splitmix64.c from seed 0: first output 0xE220A8397B1DCDAF.
        let mut state = 0u64;
        assert_eq!(splitmix64(&mut state), 0xE220_A839_7B1D_CDAF);
    }

    #[test]
    fn ln_agrees_with_the_library_logarithm() {
        for &x in &[1e-300, 1e-10, 0.1, 0.5, 0.7, 0.99999, 1.0, 1.5, 2.0, 3.0, 1e10, 1e300] {
            let err = (ln(x) - x.ln()).abs();
            assert!(err <= 4.0 * f64::EPSILON * x.ln().abs().max(1.0), "ln({x}): error {err}");
        }
    }

    #[test]
    fn streams_and_seeds_differ_and_repeat() {
        let draw = |seed, stream| {
            let mut r = Rng::new(seed, stream);
            (0..8).map(|_| r.next_u64()).collect::<Vec<_>>()
        };
        assert_eq!(draw(7, 1), draw(7, 1));
        assert_ne!(draw(7, 1), draw(7, 2));
        assert_ne!(draw(7, 1), draw(8, 1));
        assert_ne!(draw(0, 0), draw(-1, 0));
    }

    #[test]
    fn uniform_and_normal_moments() {
        let mut rng = Rng::new(42, 0);
        let n = 200_000;
        let (mut su, mut su2, mut sn, mut sn2, mut sn4) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for _ in 0..n {
            let u = rng.uniform_symmetric(2.0);
            assert!((-2.0..2.0).contains(&u));
            su += u;
            su2 += u * u;
            let z = rng.normal();
            sn += z;
            sn2 += z * z;
            sn4 += z * z * z * z;
        }
        let n = n as f64;
        // Uniform on [-2, 2): mean 0, variance 4/3; normal: mean 0, variance 1, kurtosis 3.
        // Tolerances are about 5 standard errors of the estimates at n = 2e5.
        assert!((su / n).abs() < 0.015);
        assert!((su2 / n - 4.0 / 3.0).abs() < 0.012);
        assert!((sn / n).abs() < 0.012);
        assert!((sn2 / n - 1.0).abs() < 0.016);
        assert!((sn4 / n - 3.0).abs() < 0.12);
    }
}
