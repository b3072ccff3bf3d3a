//! The threads a run of several components steps on (see `apart.rs`): started the first time
//! a stretch is stepped on more than one thread, parked between stretches, ended and joined
//! when the run ends, fails or is dropped.
//!
//! The components live in slots the threads share. A stretch begins with [`Pool::start`]: the
//! workers wake and take the free slots one by one until none is left, each from its own
//! block first (so that a component steps on the same core from stretch to stretch, its
//! data in that core's cache), then from the others' (so that none idles). The calling thread
//! meanwhile does what only it may do (join the rows of the stretch before), then in
//! [`Pool::finish`] steps the slots pinned to it and takes free slots like the workers, and
//! waits for them. Between stretches every worker is parked and the slots are the caller's.

use std::any::Any;
use std::panic::{self, AssertUnwindSafe};
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard, PoisonError};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

/// How long a thread waiting for a stretch to begin or end spins before it parks: about what
/// one small component's stretch takes (a vehicle's 200 ticks, 30 µs), the longest a thread
/// waits for the others at the end of a balanced stretch, and shorter than waking a parked
/// thread on an idle core of a virtual machine can take. Longer waits park, so that a loaded
/// machine loses little to spinning.
const SPIN: Duration = Duration::from_micros(50);

/// A pool of threads stepping slots of type `T` to a tick with `work`.
pub(super) struct Pool<T: Send + 'static> {
    shared: Arc<Shared<T>>,
    workers: Vec<JoinHandle<()>>,
    /// Threads to step on, the calling one among them.
    threads: usize,
    /// The slots only the calling thread may step.
    pinned: Vec<usize>,
    /// The tick the stretch under way steps to, if one is.
    to: Option<u64>,
}

struct Shared<T> {
    slots: Vec<Mutex<T>>,
    /// The slots any thread may step, taken in this order.
    free: Vec<usize>,
    /// `free` cut into one block per thread: each thread takes from the front of its own,
    /// then from the back of the others', so that a component mostly steps on the same
    /// thread (its units' data in that core's cache) and no thread idles while one is left.
    blocks: Vec<Block>,
    work: fn(&mut T, u64),
    /// Stretches begun so far (changed with `control` held).
    stretch: AtomicU64,
    /// The tick the stretch under way steps to.
    to: AtomicU64,
    /// Workers not yet done with the stretch under way.
    busy: AtomicUsize,
    control: Mutex<Control>,
    /// A stretch began, or the workers are to end.
    go: Condvar,
    /// Every worker is done with the stretch.
    done: Condvar,
}

/// What changes with the lock held: parking and waking depend on it.
#[derive(Default)]
struct Control {
    quit: bool,
    /// The first panic of a worker, raised again on the calling thread.
    panic: Option<Box<dyn Any + Send>>,
}

fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    // A panic while a slot was stepped is raised again by `finish`; what it left is the
    // caller's to judge (the run it belongs to cannot go on).
    m.lock().unwrap_or_else(PoisonError::into_inner)
}

/// The slots `start..end` of `free` of one thread, of which those from `front` to `back`
/// (packed into one word, `back` high) are still to step in the stretch under way.
struct Block {
    start: usize,
    end: usize,
    left: AtomicU64,
}

impl Block {
    fn reset(&self) {
        self.left.store(((self.end as u64) << 32) | self.start as u64, Ordering::Relaxed);
    }

    /// The next slot to step: the front one for the block's own thread, else the back one.
    fn take(&self, own: bool) -> Option<usize> {
        let mut left = self.left.load(Ordering::Relaxed);
        loop {
            let (front, back) = (left & 0xffff_ffff, left >> 32);
            if front >= back {
                return None;
            }
            let (taken, next) = if own { (front, left + 1) } else { (back - 1, left - (1 << 32)) };
            match self.left.compare_exchange_weak(left, next, Ordering::Relaxed, Ordering::Relaxed) {
                Ok(_) => return Some(taken as usize),
                Err(now) => left = now,
            }
        }
    }
}

impl<T> Shared<T> {
    /// Thread `me` (0: the calling one) takes free slots one by one and steps each to `to`,
    /// until none is left: its own block's first, then the others'.
    fn take_all(&self, me: usize, to: u64) {
        let n = self.blocks.len();
        for b in (0..n).map(|j| (me + j) % n) {
            while let Some(i) = self.blocks[b].take(b == me % n) {
                (self.work)(&mut lock(&self.slots[self.free[i]]), to);
            }
        }
    }

    fn reset(&self) {
        self.blocks.iter().for_each(Block::reset);
    }
}

/// Spins up to [`SPIN`] until `ready`; whether it became so.
fn spin_until(ready: impl Fn() -> bool) -> bool {
    let since = Instant::now();
    loop {
        for _ in 0..64 {
            if ready() {
                return true;
            }
            std::hint::spin_loop();
        }
        if since.elapsed() > SPIN {
            return ready();
        }
    }
}

/// The life of worker `me` (from 1): waits until a stretch after stretch `seen` begins,
/// steps, again.
fn worker<T>(shared: Arc<Shared<T>>, me: usize, mut seen: u64) {
    loop {
        if !spin_until(|| shared.stretch.load(Ordering::Acquire) != seen) {
            let mut c = lock(&shared.control);
            while shared.stretch.load(Ordering::Acquire) == seen && !c.quit {
                c = shared.go.wait(c).unwrap_or_else(PoisonError::into_inner);
            }
            if c.quit {
                return;
            }
        }
        seen = shared.stretch.load(Ordering::Acquire);
        let to = shared.to.load(Ordering::Relaxed);
        let stepped = panic::catch_unwind(AssertUnwindSafe(|| shared.take_all(me, to)));
        if let Err(payload) = stepped {
            lock(&shared.control).panic.get_or_insert(payload);
        }
        if shared.busy.fetch_sub(1, Ordering::AcqRel) == 1 {
            // The last one: the calling thread may be parked (it checks `busy` with the lock held).
            let _c = lock(&shared.control);
            shared.done.notify_all();
        }
    }
}

impl<T: Send + 'static> Pool<T> {
    /// A pool over `slots` (`pinned[i]`: slot `i` steps only on the calling thread), stepping
    /// on `threads` threads; none is started yet.
    pub(super) fn new(slots: Vec<T>, pinned: &[bool], threads: usize, work: fn(&mut T, u64)) -> Pool<T> {
        let free: Vec<usize> = (0..slots.len()).filter(|&i| !pinned[i]).collect();
        let pinned = (0..slots.len()).filter(|&i| pinned[i]).collect();
        let threads = threads.max(1);
        let n = threads.min(free.len()).max(1);
        let blocks = (0..n)
            .map(|b| Block { start: b * free.len() / n, end: (b + 1) * free.len() / n, left: AtomicU64::new(0) })
            .collect();
        let shared = Shared {
            slots: slots.into_iter().map(Mutex::new).collect(),
            free,
            blocks,
            work,
            stretch: AtomicU64::new(0),
            to: AtomicU64::new(0),
            busy: AtomicUsize::new(0),
            control: Mutex::default(),
            go: Condvar::new(),
            done: Condvar::new(),
        };
        Pool { shared: Arc::new(shared), workers: Vec::new(), threads, pinned, to: None }
    }

    pub(super) fn len(&self) -> usize {
        self.shared.slots.len()
    }

    /// Slot `i`, between stretches.
    pub(super) fn slot(&self, i: usize) -> MutexGuard<'_, T> {
        debug_assert!(self.to.is_none(), "a slot is the caller's only between stretches");
        lock(&self.shared.slots[i])
    }

    /// Begins a stretch to tick `to`: the workers (started now if none is) begin to step the
    /// free slots. [`Pool::finish`] must follow before anything else is asked of the pool.
    pub(super) fn start(&mut self, to: u64) {
        debug_assert!(self.to.is_none(), "a stretch is under way");
        self.to = Some(to);
        // The calling thread takes slots too; a free slot more than threads is never idle.
        let wanted = (self.threads - 1).min(self.shared.free.len().saturating_sub(1));
        while self.workers.len() < wanted {
            let shared = Arc::clone(&self.shared);
            let seen = self.shared.stretch.load(Ordering::Acquire);
            let me = self.workers.len() + 1;
            let spawned =
                std::thread::Builder::new().name(format!("quadfmi-step-{me}")).spawn(move || worker(shared, me, seen));
            match spawned {
                Ok(handle) => self.workers.push(handle),
                // No thread to be had: step on those there are (the calling one at least).
                Err(_) => break,
            }
        }
        if self.workers.is_empty() {
            return;
        }
        let _c = lock(&self.shared.control);
        self.shared.reset();
        self.shared.to.store(to, Ordering::Relaxed);
        self.shared.busy.store(self.workers.len(), Ordering::Relaxed);
        // Publishes the three above to a worker that sees the new stretch.
        self.shared.stretch.fetch_add(1, Ordering::Release);
        self.shared.go.notify_all();
    }

    /// Ends the stretch begun: the calling thread steps the pinned slots, then takes free
    /// slots as the workers do, then waits for them. A panic in a slot, on this thread or a
    /// worker, is raised again here once every worker is done with the stretch.
    pub(super) fn finish(&mut self) {
        let Some(to) = self.to else { return };
        let own = panic::catch_unwind(AssertUnwindSafe(|| {
            for &s in &self.pinned {
                (self.shared.work)(&mut lock(&self.shared.slots[s]), to);
            }
            if self.workers.is_empty() {
                // No worker took any: step them all.
                self.shared.reset();
            }
            self.shared.take_all(0, to);
        }));
        if let Err(payload) = own {
            self.to = None;
            self.wait_for_workers();
            panic::resume_unwind(payload);
        }
        self.wait();
    }

    /// Waits until every worker is done with the stretch begun (they step what is left of
    /// the free slots; the pinned ones are not stepped), then raises a worker's panic again.
    pub(super) fn wait(&mut self) {
        if self.to.take().is_none() {
            return;
        }
        self.wait_for_workers();
        let mut c = lock(&self.shared.control);
        if let Some(payload) = c.panic.take() {
            drop(c);
            panic::resume_unwind(payload);
        }
    }

    fn wait_for_workers(&self) {
        let idle = || self.shared.busy.load(Ordering::Acquire) == 0;
        if !spin_until(idle) {
            let mut c = lock(&self.shared.control);
            while !idle() {
                c = self.shared.done.wait(c).unwrap_or_else(PoisonError::into_inner);
            }
        }
    }

    /// Ends and joins every worker (they are parked: no stretch is under way).
    pub(super) fn stop(&mut self) {
        if self.to.take().is_some() {
            // Stepping ends first (not raising a worker's panic here: the caller is ending).
            self.wait_for_workers();
        }
        if self.workers.is_empty() {
            return;
        }
        lock(&self.shared.control).quit = true;
        self.shared.go.notify_all();
        for w in self.workers.drain(..) {
            // A worker catches every panic of a slot; one of its own leaves nothing to report.
            let _ = w.join();
        }
        lock(&self.shared.control).quit = false;
    }

    /// Threads started so far (besides the calling one).
    #[cfg(test)]
    pub(super) fn workers(&self) -> usize {
        self.workers.len()
    }
}

impl<T: Send + 'static> Drop for Pool<T> {
    fn drop(&mut self) {
        self.stop();
    }
}

#[cfg(test)]
mod tests {
    use super::Pool;
    use std::panic::{self, AssertUnwindSafe};
    use std::thread::ThreadId;

    /// A slot: the ticks it was stepped to, on which threads.
    #[derive(Default)]
    struct Counter {
        reached: Vec<u64>,
        on: Vec<ThreadId>,
        panics_at: Option<u64>,
    }

    fn step(c: &mut Counter, to: u64) {
        if c.panics_at == Some(to) {
            panic!("slot broke at {to}");
        }
        c.reached.push(to);
        c.on.push(std::thread::current().id());
    }

    #[test]
    fn every_slot_steps_once_per_stretch_the_pinned_ones_on_the_calling_thread() {
        let pinned: Vec<bool> = (0..10).map(|i| i == 3).collect();
        let mut pool = Pool::new((0..10).map(|_| Counter::default()).collect(), &pinned, 3, step);
        assert_eq!(pool.workers(), 0);
        for to in [5, 10, 15] {
            pool.start(to);
            pool.finish();
        }
        assert_eq!(pool.workers(), 2);
        let me = std::thread::current().id();
        for i in 0..10 {
            let s = pool.slot(i);
            assert_eq!(s.reached, [5, 10, 15], "slot {i}");
            assert!(i != 3 || s.on.iter().all(|&t| t == me), "slot {i}");
        }
        pool.stop();
        assert_eq!(pool.workers(), 0);
        // Started again, it steps as before.
        pool.start(20);
        pool.finish();
        assert!((0..10).all(|i| pool.slot(i).reached.last() == Some(&20)));
    }

    #[test]
    fn a_block_gives_its_own_thread_the_front_and_the_others_the_back_each_slot_once() {
        let block = super::Block { start: 2, end: 7, left: Default::default() };
        block.reset();
        let taken: Vec<Option<usize>> = [true, false, true, false, true, true, false].map(|own| block.take(own)).into();
        assert_eq!(taken, [Some(2), Some(6), Some(3), Some(5), Some(4), None, None]);
        block.reset();
        assert_eq!(block.take(false), Some(6));
    }

    #[test]
    fn a_panic_in_a_slot_is_raised_on_the_calling_thread_once_every_worker_is_done() {
        let mut slots: Vec<Counter> = (0..8).map(|_| Counter::default()).collect();
        slots[6].panics_at = Some(2);
        let mut pool = Pool::new(slots, &[false; 8], 4, step);
        pool.start(1);
        pool.finish();
        pool.start(2);
        let caught = panic::catch_unwind(AssertUnwindSafe(|| pool.finish()));
        let message = caught.expect_err("raised").downcast_ref::<String>().cloned().unwrap_or_default();
        assert_eq!(message, "slot broke at 2");
        // Every other slot was stepped, and the pool is between stretches again.
        assert!((0..8).filter(|&i| i != 6).all(|i| pool.slot(i).reached == [1, 2]));
        pool.stop();
    }
}
