//! Which master algorithm a run uses, and the decimation arithmetic of both. What each
//! algorithm does at initialisation, exchange and step is in `execution::scheme`; the
//! feedthrough graph of the default algorithm in `execution::plan`.
//!
//! Every unit has a decimation factor `f`: it is *due* at tick `k` when `k % f == 0`, and then
//! steps from `t_k` to `t_{k+f}` (the last step is cut at the stop time). See the crate
//! documentation for the timeline of each algorithm.

/// The master algorithm.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Algorithm {
    /// At each instant, inputs of due units are set in topological order of the direct-feedthrough
    /// graph and their feedthrough outputs read, so a sampled controller acts without delay;
    /// then every due unit steps.
    #[default]
    Default,
    /// libcosim's fixed-step algorithm: due units step in parallel (Jacobi) and a value crosses
    /// a connection only at ticks that are multiples of the lcm of both factors.
    Jacobi,
}

impl Algorithm {
    /// Parses `default` or `jacobi`.
    pub fn parse(s: &str) -> Option<Algorithm> {
        match s {
            "default" => Some(Algorithm::Default),
            "jacobi" => Some(Algorithm::Jacobi),
            _ => None,
        }
    }
}

/// Greatest common divisor.
pub fn gcd(a: u64, b: u64) -> u64 {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

/// Least common multiple.
pub fn lcm(a: u64, b: u64) -> u64 {
    if a == 0 || b == 0 {
        0
    } else {
        a / gcd(a, b) * b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimation_arithmetic() {
        assert_eq!(lcm(4, 6), 12);
        assert_eq!(gcd(12, 18), 6);
    }
}
