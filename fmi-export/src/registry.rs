//! The instances this library has handed out and not freed. Every exported function looks its
//! instance pointer up here before reading through it, so a pointer that was freed (or never
//! was an instance) is refused without touching its memory: a second `FreeInstance` is a
//! no-op, and any call on a freed instance an Error.
//!
//! The loggers of the last few freed instances are kept so that such a call is still reported
//! to the importer that made the mistake. Once no instance is live the registry holds no heap
//! memory: a heap block that only a static points to would be lost when the importer unloads
//! the library.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Mutex, PoisonError};

use crate::logger::{Logger, Recalled};

/// How many freed instances keep their logger for the message of a later misuse.
const FREED_KEPT: usize = 16;

struct Registry {
    /// Addresses of live instances.
    live: Vec<usize>,
    /// Addresses of recently freed instances with their loggers, a ring.
    freed: [Option<(usize, Recalled)>; FREED_KEPT],
    /// Where the ring is written next.
    next: usize,
}

static REGISTRY: Mutex<Registry> =
    Mutex::new(Registry { live: Vec::new(), freed: [const { None }; FREED_KEPT], next: 0 });

/// The live instance found by the last lookup (0 for none); written only under the lock and
/// cleared there when that instance is freed.
static LAST_FOUND: AtomicUsize = AtomicUsize::new(0);

/// Records a new instance at `address`.
pub fn register(address: usize) {
    let mut registry = REGISTRY.lock().unwrap_or_else(PoisonError::into_inner);
    for slot in &mut registry.freed {
        if slot.is_some_and(|(freed, _)| freed == address) {
            *slot = None;
        }
    }
    registry.live.push(address);
}

/// Whether `address` is a live instance of this library.
#[inline]
pub fn is_live(address: usize) -> bool {
    // Saves the lock on the calls that follow one on the same instance (most of a run).
    address != 0 && LAST_FOUND.load(Ordering::Acquire) == address || look_up(address)
}

#[inline(never)]
fn look_up(address: usize) -> bool {
    let registry = REGISTRY.lock().unwrap_or_else(PoisonError::into_inner);
    let live = registry.live.contains(&address);
    if live {
        LAST_FOUND.store(address, Ordering::Release);
    }
    live
}

/// Records that the instance at `address`, which logged through `logger`, is being freed;
/// false if it was not live (then nothing may be freed).
pub fn unregister(address: usize, logger: &Logger) -> bool {
    let mut registry = REGISTRY.lock().unwrap_or_else(PoisonError::into_inner);
    let Some(at) = registry.live.iter().position(|&live| live == address) else {
        return false;
    };
    registry.live.swap_remove(at);
    if registry.live.is_empty() {
        registry.live = Vec::new();
    }
    if LAST_FOUND.load(Ordering::Acquire) == address {
        LAST_FOUND.store(0, Ordering::Release);
    }
    let next = registry.next;
    registry.freed[next] = Some((address, logger.recall()));
    registry.next = (next + 1) % FREED_KEPT;
    true
}

/// The logger of the freed instance that was at `address`, if it is among the recent ones.
#[cold]
pub fn freed_logger(address: usize) -> Option<Logger> {
    let registry = REGISTRY.lock().unwrap_or_else(PoisonError::into_inner);
    registry.freed.iter().flatten().find(|(freed, _)| *freed == address).map(|(_, recalled)| recalled.logger())
}
