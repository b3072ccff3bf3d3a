//! Independent runs in parallel threads. Each job builds and runs its own execution (its own
//! instances) inside its thread; loaded FMU libraries are shared.

use std::sync::Mutex;

use quadfmi_fmi_import::error::{Error, ErrorKind, Result};

/// Runs `jobs` on up to `threads` threads and returns their results in job order.
pub fn run_parallel<T, F>(jobs: Vec<F>, threads: usize) -> Vec<Result<T>>
where
    T: Send,
    F: FnOnce() -> Result<T> + Send,
{
    let n = jobs.len();
    let queue = Mutex::new(jobs.into_iter().enumerate());
    let results: Mutex<Vec<Option<Result<T>>>> = Mutex::new((0..n).map(|_| None).collect());
    std::thread::scope(|scope| {
        for _ in 0..threads.clamp(1, n.max(1)) {
            scope.spawn(|| loop {
                let next = match queue.lock() {
                    Ok(mut q) => q.next(),
                    Err(_) => None,
                };
                let Some((i, job)) = next else { break };
                let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(job))
                    .unwrap_or_else(|_| Err(Error::new(ErrorKind::Usage, format!("run #{i} panicked"))));
                if let Ok(mut r) = results.lock() {
                    r[i] = Some(outcome);
                }
            });
        }
    });
    results
        .into_inner()
        .unwrap_or_default()
        .into_iter()
        .enumerate()
        .map(|(i, r)| r.unwrap_or_else(|| Err(Error::new(ErrorKind::Usage, format!("run #{i} did not finish")))))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn results_come_back_in_job_order() {
        let jobs: Vec<_> = (0..10u64).map(|i| move || -> Result<u64> { Ok(i * i) }).collect();
        let out = run_parallel(jobs, 3);
        let values: Vec<u64> = out.into_iter().map(|r| r.expect("ok")).collect();
        assert_eq!(values, (0..10u64).map(|i| i * i).collect::<Vec<_>>());
    }
}
