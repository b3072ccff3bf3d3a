//! A whole run that starts from a saved state, or saves its state on the way, or both
//! ([`Execution::run_with_states`]): what `run --from-state` and `--save-state-at` do.

use super::run::Execution;
use super::summary::RunSummary;
use crate::observer::Observer;
use quadfmi_fmi_import::error::{Error, ErrorKind, Result};

/// What takes the bytes of a saved state (writes them to a file, say).
pub type SaveState<'a> = &'a mut dyn FnMut(&[u8]) -> Result<()>;

/// Where a run starts and when it saves its state.
#[derive(Default)]
pub struct StatePoints<'a> {
    /// The bytes of a state saved from a run of the same system: the run starts there (after
    /// initialising its units as usual), recording from that time on.
    pub from: Option<&'a [u8]>,
    /// At this time the run's state is handed, as bytes, to the function; then the run goes on.
    pub save_at: Option<(f64, SaveState<'a>)>,
}

impl Execution {
    /// Runs from the start (or the state `points.from`) to the stop time, saving the state at
    /// `points.save_at`, feeding `observers`. As [`Execution::run`], every observer's `finish`
    /// is called whatever happens.
    pub fn run_with_states(
        mut self,
        observers: &mut [&mut dyn Observer],
        points: StatePoints<'_>,
    ) -> Result<RunSummary> {
        let StatePoints { from, save_at } = points;
        let result = self.start(observers).and_then(|()| {
            if let Some(bytes) = from {
                let state = self.state_from_bytes(bytes)?;
                let restored = self.restore_state(&state);
                self.release_state(state)?;
                restored?;
            }
            if let Some((t, save)) = save_at {
                if !(t >= self.time() && t <= self.stop_time()) {
                    let message = format!(
                        "cannot save the state at t = {t}: the run goes from t = {} to t = {}",
                        self.time(),
                        self.stop_time()
                    );
                    return Err(Error::new(ErrorKind::Usage, message));
                }
                self.advance_to(t, observers)?;
                let state = self.save_state()?;
                let bytes = self.state_to_bytes(&state);
                self.release_state(state)?;
                save(&bytes?)?;
            }
            self.advance_to(self.stop_time(), observers)?;
            // Paused at the stop time: its last tick ends the run.
            self.advance_to(self.stop_time(), observers).map(|_| ())
        });
        self.finish(result, observers)
    }
}
