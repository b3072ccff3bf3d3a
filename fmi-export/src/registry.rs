//! The instances this library has handed out and not freed. Every exported function looks its
//! instance pointer up here before reading through it, so a pointer that was freed (or never
//! was an instance) is refused without touching its memory: a second `FreeInstance` is a
//! no-op, and any call on a freed instance an Error.
//!
//! The loggers of the last few freed instances are kept so that such a call is still reported
//! to the importer that made the mistake.

use std::sync::{Mutex, PoisonError};

use crate::logger::Logger;

/// How many freed instances keep their logger for the message of a later misuse.
const FREED_KEPT: usize = 64;

struct Registry {
    /// Addresses of live instances.
    live: Vec<usize>,
    /// Addresses of recently freed instances with their loggers, oldest first.
    freed: Vec<(usize, Logger)>,
}

static REGISTRY: Mutex<Registry> = Mutex::new(Registry { live: Vec::new(), freed: Vec::new() });

/// Records a new instance at `address`.
pub fn register(address: usize) {
    let mut registry = REGISTRY.lock().unwrap_or_else(PoisonError::into_inner);
    registry.freed.retain(|(freed, _)| *freed != address);
    registry.live.push(address);
}

/// Whether `address` is a live instance of this library.
#[inline]
pub fn is_live(address: usize) -> bool {
    REGISTRY.lock().unwrap_or_else(PoisonError::into_inner).live.contains(&address)
}

/// Records that the instance at `address`, which logged through `logger`, is being freed;
/// false if it was not live (then nothing may be freed).
pub fn unregister(address: usize, logger: &Logger) -> bool {
    let mut registry = REGISTRY.lock().unwrap_or_else(PoisonError::into_inner);
    let Some(at) = registry.live.iter().position(|&live| live == address) else {
        return false;
    };
    registry.live.swap_remove(at);
    if registry.freed.len() == FREED_KEPT {
        registry.freed.remove(0);
    }
    registry.freed.push((address, logger.clone()));
    true
}

/// The logger of the freed instance that was at `address`, if it is among the recent ones.
#[cold]
pub fn freed_logger(address: usize) -> Option<Logger> {
    let registry = REGISTRY.lock().unwrap_or_else(PoisonError::into_inner);
    registry.freed.iter().rev().find(|(freed, _)| *freed == address).map(|(_, logger)| logger.clone())
}
