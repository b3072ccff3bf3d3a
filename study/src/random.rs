//! Counter-based random numbers: a draw is a pure function of a key (study seed, stream,
//! sample, factor), so case `i` gets the same numbers whichever process computes it, in any
//! order, without generating the draws of the cases before it.
//!
//! The function is SplitMix64's output mix (Steele, Lea and Flood 2014) applied to each word
//! of the key in turn: each word is spread by the golden-ratio increment and the state is
//! re-mixed, so nearby keys (sample 7 and 8) give unrelated numbers.

const GOLDEN: u64 = 0x9e37_79b9_7f4a_7c15;

/// SplitMix64's finaliser: a bijection of 64-bit words with full avalanche.
fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// 64 random bits for `key`.
pub fn bits(key: &[u64]) -> u64 {
    key.iter().fold(mix(GOLDEN), |state, &word| mix(state.wrapping_add(GOLDEN) ^ mix(word.wrapping_add(GOLDEN))))
}

/// A uniform number in the open interval (0, 1) for `key`: 53 random bits, offset by half a
/// step so that neither 0 nor 1 occurs (the inverse CDFs are infinite there).
pub fn uniform(key: &[u64]) -> f64 {
    ((bits(key) >> 11) as f64 + 0.5) * (1.0 / (1u64 << 53) as f64)
}

/// Streams: which use of the study seed a draw is for, so that the draws of the samples and
/// the shuffles of the Latin hypercube never share keys.
pub mod stream {
    /// The value of a random factor in a sample.
    pub const DRAW: u64 = 1;
    /// The Latin hypercube permutation of a factor.
    pub const PERMUTATION: u64 = 2;
}

/// A random permutation of `0..n` for `key` (Fisher–Yates, one counter-based draw per swap).
pub fn permutation(n: usize, key: &[u64]) -> Vec<u32> {
    let mut p: Vec<u32> = (0..n as u32).collect();
    let mut k = key.to_vec();
    k.push(0);
    for i in (1..n).rev() {
        *k.last_mut().expect("pushed") = i as u64;
        // Multiply-shift maps 64 bits onto 0..=i with a bias below 2^-32 for any n this holds.
        let j = ((bits(&k) as u128 * (i as u128 + 1)) >> 64) as usize;
        p.swap(i, j);
    }
    p
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uniforms_are_uniform_in_deciles_and_independent_of_neighbours() {
        // 100,000 draws in 10 bins: each count is binomial(n, 0.1), sd = sqrt(n 0.1 0.9) = 94.9;
        // a count more than 5 sd off the expected 10,000 has probability below 1e-6.
        let n = 100_000u64;
        let mut bins = [0u32; 10];
        let mut lag_product = 0.0;
        let mut previous = 0.5;
        for i in 0..n {
            let u = uniform(&[42, stream::DRAW, i, 0]);
            assert!(u > 0.0 && u < 1.0);
            bins[(u * 10.0) as usize] += 1;
            lag_product += (u - 0.5) * (previous - 0.5);
            previous = u;
        }
        for b in bins {
            assert!((b as f64 - 10_000.0).abs() < 5.0 * 94.9, "{bins:?}");
        }
        // The lag-1 correlation of independent uniforms: mean 0, sd (1/12) / sqrt(n) per term
        // sum / n; |r| = |Σ (u-½)(v-½) / n| / (1/12) has sd 1/sqrt(n) = 0.0032.
        let r = lag_product / n as f64 * 12.0;
        assert!(r.abs() < 5.0 / (n as f64).sqrt(), "lag-1 correlation {r}");
    }

    #[test]
    fn a_draw_depends_on_every_word_of_its_key() {
        let base = bits(&[1, 1, 5, 2]);
        for other in [[2, 1, 5, 2], [1, 2, 5, 2], [1, 1, 6, 2], [1, 1, 5, 3]] {
            assert_ne!(bits(&other), base);
        }
        assert_eq!(bits(&[1, 1, 5, 2]), base, "a pure function of the key");
    }

    #[test]
    fn permutations_hold_every_index_once() {
        let mut p = permutation(1000, &[7, stream::PERMUTATION, 0]);
        assert_ne!(p, (0..1000).collect::<Vec<u32>>(), "shuffled");
        p.sort_unstable();
        assert_eq!(p, (0..1000).collect::<Vec<u32>>());
    }
}
