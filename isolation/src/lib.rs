//! Running a simulation in a child process, so that an FMU that crashes, hangs or ends the
//! process costs the user nothing already computed.
//!
//! An FMU is foreign machine code in our address space: a segfault, an `abort()`, an `exit(0)`
//! or an endless loop inside one of its calls cannot be caught in-process. So the work runs in
//! a child process and a supervising parent keeps everything that must survive it:
//!
//! ```text
//!  parent (Supervisor)                       child (the run)
//!  ───────────────────                       ───────────────
//!  owns the results file, the temp folder    loads the FMUs, runs the execution
//!  drains the ring ◄──── shared memory ───── RingObserver pushes every recorded row
//!  watches the call ◄─── shared memory ───── Watched slaves note each FMI call (unit, call, t)
//!  on a bad end: names instance, call, time; removes the child's temp folder
//! ```
//!
//! The channel is one file mapped into both processes ([`Channel`]): a breadcrumb of the call
//! in progress and a single-producer/single-consumer ring of framed messages. A row written to
//! the mapping is in the kernel's page cache the moment it is written, so it outlives the
//! child whatever kills it, and no system call is made per row or per FMI call. The parent
//! formats the CSV on its own core while the child simulates.
//!
//! Why a whole child process rather than hosting each FMU in its own process (libcosim's
//! proxy-fmu): every FMI call would then cross a process boundary (two context switches
//! per call, about 40,000 calls per 30 s flight), while here the run's own calls stay
//! direct and only the rows cross, without a system call. What is lost is which FMU's crash
//! ended the run when several run at once — the breadcrumb names the one in its call.
//!
//! [`Channel`]: channel::Channel
#![deny(missing_docs)]
#![deny(clippy::undocumented_unsafe_blocks)]

pub mod allocator;
pub mod breadcrumb;
pub mod channel;
pub mod pool;
pub mod ring;
pub mod rows;
pub mod stale;
pub mod supervisor;
pub mod watched;

pub use breadcrumb::{Call, Crumb};
pub use channel::Channel;
pub use supervisor::{Ending, Flow, Input, Limits, Report, Supervisor};
pub use watched::Watched;
