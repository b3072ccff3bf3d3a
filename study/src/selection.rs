//! Which cases a run takes: a range (`--cases 100..200`, end excluded as in Rust; `..=`
//! includes it) and a shard (`--shard K/N`: cases K, K + N, K + 2N, ... so that shards of
//! a study whose cost varies along the grid get similar work), from the command line or from
//! a batch system's array job: Slurm's `SLURM_ARRAY_TASK_ID` (less `SLURM_ARRAY_TASK_MIN`)
//! of `SLURM_ARRAY_TASK_COUNT`, or Kubernetes' indexed Jobs' `JOB_COMPLETION_INDEX` with the
//! count given separately.

/// A range of cases and a shard of it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Selection {
    /// Cases `start..end`.
    pub range: Option<(u64, u64)>,
    /// Shard `k` of `n` (0 <= k < n).
    pub shard: Option<(u64, u64)>,
}

/// Reads `A..B` or `A..=B`.
pub fn parse_range(text: &str) -> Result<(u64, u64), String> {
    let (a, b, inclusive) = match text.split_once("..=") {
        Some((a, b)) => (a, b, true),
        None => match text.split_once("..") {
            Some((a, b)) => (a, b, false),
            None => return Err(format!("'{text}' is not a range like 100..200")),
        },
    };
    let number = |s: &str| s.trim().parse::<u64>().map_err(|_| format!("'{s}' in '{text}' is not a case number"));
    let (a, b) = (number(a)?, number(b)?);
    let end = if inclusive { b.checked_add(1).ok_or("the range is too large")? } else { b };
    if end <= a {
        return Err(format!("the range {text} is empty"));
    }
    Ok((a, end))
}

/// Reads `K/N` (0 <= K < N).
pub fn parse_shard(text: &str) -> Result<(u64, u64), String> {
    let (k, n) = text.split_once('/').ok_or_else(|| format!("'{text}' is not a shard like 2/8"))?;
    let number = |s: &str| s.trim().parse::<u64>().map_err(|_| format!("'{s}' in '{text}' is not a number"));
    let (k, n) = (number(k)?, number(n)?);
    if n == 0 || k >= n {
        return Err(format!("shard {k}/{n}: need 0 <= K < N (shards are numbered from 0)"));
    }
    Ok((k, n))
}

/// The shard an array job's environment names, if it names one; `count` is the number of
/// shards when the environment does not say (`JOB_COMPLETION_INDEX` never does).
pub fn shard_from_env(var: impl Fn(&str) -> Option<String>, count: Option<u64>) -> Result<Option<(u64, u64)>, String> {
    let number = |name: &str| -> Result<Option<u64>, String> {
        var(name).map(|v| v.trim().parse::<u64>().map_err(|_| format!("{name}='{v}' is not a number"))).transpose()
    };
    let (index, n) = if let Some(id) = number("SLURM_ARRAY_TASK_ID")? {
        let min = number("SLURM_ARRAY_TASK_MIN")?.unwrap_or(0);
        let n = number("SLURM_ARRAY_TASK_COUNT")?.or(count);
        (id.checked_sub(min).ok_or("SLURM_ARRAY_TASK_ID is below SLURM_ARRAY_TASK_MIN")?, n)
    } else if let Some(index) = number("JOB_COMPLETION_INDEX")? {
        (index, count)
    } else {
        return Ok(None);
    };
    let n = n.ok_or("the array job's index is known but not the number of shards: give --shard-count N")?;
    if index >= n {
        return Err(format!("array task {index} is not below the {n} shards"));
    }
    Ok(Some((index, n)))
}

/// The case numbers of a selection, made one by one as they are taken (a study may have
/// 10^9 cases): `next`, `next + step`, ... below `end`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Cases {
    next: u64,
    end: u64,
    step: u64,
}

impl Cases {
    /// Cases `0..count`.
    pub fn all(count: u64) -> Cases {
        Cases { next: 0, end: count, step: 1 }
    }

    /// How many are left.
    pub fn len(&self) -> u64 {
        if self.next >= self.end {
            0
        } else {
            (self.end - self.next).div_ceil(self.step)
        }
    }

    /// Whether none are left.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The first case left, the end (excluded) and the step: what a results folder records of
    /// the selection that made it.
    pub fn bounds(&self) -> (u64, u64, u64) {
        (self.next, self.end, self.step)
    }

    /// The cases [`Cases::bounds`] gave.
    pub fn from_bounds(next: u64, end: u64, step: u64) -> Cases {
        Cases { next, end, step: step.max(1) }
    }

    /// Whether case `case` is among those left.
    pub fn contains(&self, case: u64) -> bool {
        case >= self.next && case < self.end && (case - self.next) % self.step == 0
    }
}

impl Iterator for Cases {
    type Item = u64;

    fn next(&mut self) -> Option<u64> {
        if self.next >= self.end {
            return None;
        }
        let case = self.next;
        self.next = case.saturating_add(self.step);
        Some(case)
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let n = usize::try_from(self.len()).unwrap_or(usize::MAX);
        (n, Some(n))
    }
}

impl Selection {
    /// The selected case numbers of a study of `count` cases, in order; a range that starts
    /// at or past the end is an error (it would run nothing), one that ends past it is cut.
    pub fn cases(&self, count: u64) -> Result<Cases, String> {
        let (start, end) = self.range.unwrap_or((0, count));
        if start >= count {
            return Err(format!(
                "the range {start}..{end} starts past the last case: the study has {count} cases (0..{count})"
            ));
        }
        let (k, n) = self.shard.unwrap_or((0, 1));
        // The first case of the range in shard k, then every n-th.
        let first = start + (k + n - start % n) % n;
        Ok(Cases { next: first, end: end.min(count), step: n })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_and_shards_parse() {
        assert_eq!(parse_range("100..199"), Ok((100, 199)));
        assert_eq!(parse_range("100..=199"), Ok((100, 200)));
        assert!(parse_range("5..5").unwrap_err().contains("empty"));
        assert_eq!(parse_shard("2/8"), Ok((2, 8)));
        assert!(parse_shard("8/8").unwrap_err().contains("0 <= K < N"));
    }

    #[test]
    fn shards_partition_the_cases() {
        let range = Some((3, 20));
        let mut all: Vec<u64> =
            (0..4).flat_map(|k| Selection { range, shard: Some((k, 4)) }.cases(17).expect("cases")).collect();
        all.sort_unstable();
        assert_eq!(all, (3..17).collect::<Vec<_>>());
        let shard = Selection { range: None, shard: Some((1, 4)) }.cases(10).expect("cases");
        assert_eq!((shard.len(), shard.contains(5), shard.contains(6)), (3, true, false));
        assert_eq!(shard.collect::<Vec<_>>(), vec![1, 5, 9]);
    }

    #[test]
    fn a_range_past_the_end_is_an_error_and_many_cases_cost_nothing() {
        let past = Selection { range: Some((5, 10)), shard: None }.cases(2).unwrap_err();
        assert_eq!(past, "the range 5..10 starts past the last case: the study has 2 cases (0..2)");
        let all = Selection::default().cases(1 << 62).expect("cases");
        assert_eq!(all.len(), 1 << 62);
        assert_eq!(all.clone().nth(3), Some(3));
    }

    #[test]
    fn array_jobs_name_their_shard() {
        let env = |pairs: &'static [(&'static str, &'static str)]| {
            move |k: &str| pairs.iter().find(|(n, _)| *n == k).map(|(_, v)| v.to_string())
        };
        let slurm =
            env(&[("SLURM_ARRAY_TASK_ID", "5"), ("SLURM_ARRAY_TASK_MIN", "1"), ("SLURM_ARRAY_TASK_COUNT", "8")]);
        assert_eq!(shard_from_env(slurm, None), Ok(Some((4, 8))));
        assert_eq!(shard_from_env(env(&[("JOB_COMPLETION_INDEX", "2")]), Some(3)), Ok(Some((2, 3))));
        assert!(shard_from_env(env(&[("JOB_COMPLETION_INDEX", "2")]), None).unwrap_err().contains("--shard-count"));
        assert_eq!(shard_from_env(env(&[]), Some(3)), Ok(None));
    }
}
