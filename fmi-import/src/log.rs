//! Routing of FMU log messages: every instance keeps its recent lines (quoted in errors) and
//! forwards each message, tagged with the instance name, to an optional process-wide sink.
//! A message longer than [`MESSAGE_CHARS`] is cut, both where it is kept and where it goes.

use std::borrow::Cow;
use std::collections::VecDeque;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};

/// The status an FMU attaches to a log message (the FMI status codes).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum LogStatus {
    /// fmiOK.
    Ok,
    /// fmiWarning.
    Warning,
    /// fmiDiscard.
    Discard,
    /// fmiError.
    Error,
    /// fmiFatal.
    Fatal,
    /// fmi2Pending or an unknown code.
    Other,
}

impl LogStatus {
    /// Maps an FMI status code.
    pub fn from_code(code: i32) -> LogStatus {
        match code {
            0 => LogStatus::Ok,
            1 => LogStatus::Warning,
            2 => LogStatus::Discard,
            3 => LogStatus::Error,
            4 => LogStatus::Fatal,
            _ => LogStatus::Other,
        }
    }

    /// Short name, as in the FMI standard.
    pub fn as_str(&self) -> &'static str {
        match self {
            LogStatus::Ok => "OK",
            LogStatus::Warning => "Warning",
            LogStatus::Discard => "Discard",
            LogStatus::Error => "Error",
            LogStatus::Fatal => "Fatal",
            LogStatus::Other => "?",
        }
    }
}

/// One message from an FMU.
#[derive(Debug, Clone)]
pub struct LogRecord<'a> {
    /// The instance name the master gave.
    pub instance: &'a str,
    /// The status the FMU attached.
    pub status: LogStatus,
    /// The FMU's log category.
    pub category: &'a str,
    /// The formatted message.
    pub message: &'a str,
}

/// A receiver of FMU log messages, shared by all instances of a run (or of many runs).
pub type LogSink = Arc<dyn Fn(&LogRecord<'_>) + Send + Sync>;

/// How many recent lines an instance keeps for error reports.
const RECENT_LINES: usize = 20;

/// The most characters of one FMU log message that are kept or passed on.
pub const MESSAGE_CHARS: usize = 2000;

/// The most characters of a log category that are kept or passed on.
const CATEGORY_CHARS: usize = 100;

/// `text` cut after `chars` characters, saying how many bytes were left out.
pub fn cut(text: &str, chars: usize) -> Cow<'_, str> {
    match text.char_indices().nth(chars) {
        None => Cow::Borrowed(text),
        Some((end, _)) => {
            let more = text.len() - end;
            Cow::Owned(format!("{}… ({more} byte{} more)", &text[..end], if more == 1 { "" } else { "s" }))
        }
    }
}

/// The log of one instance: its recent lines and where to forward messages.
pub struct InstanceLog {
    instance: String,
    recent: Mutex<VecDeque<String>>,
    /// Whether `recent` may hold lines: after a successful call the buffer is cleared, and
    /// this spares the lock when the FMU said nothing (the usual case, once per call).
    has_recent: AtomicBool,
    sink: Option<LogSink>,
}

impl InstanceLog {
    /// A log for `instance` forwarding to `sink`.
    pub fn new(instance: &str, sink: Option<LogSink>) -> Self {
        InstanceLog {
            instance: instance.to_string(),
            recent: Mutex::new(VecDeque::new()),
            has_recent: AtomicBool::new(false),
            sink,
        }
    }

    /// Records a message from the FMU (cut to [`MESSAGE_CHARS`]).
    pub fn push(&self, status: LogStatus, category: &str, message: &str) {
        let (category, message) = (cut(category, CATEGORY_CHARS), cut(message, MESSAGE_CHARS));
        let (category, message) = (category.as_ref(), message.as_ref());
        if let Ok(mut recent) = self.recent.lock() {
            if recent.len() == RECENT_LINES {
                recent.pop_front();
            }
            recent.push_back(format!("[{}] {}: {}", status.as_str(), category, message));
            self.has_recent.store(true, Ordering::Release);
        }
        if let Some(sink) = &self.sink {
            sink(&LogRecord { instance: &self.instance, status, category, message });
        }
    }

    /// Takes the recent lines (for an error report), leaving the buffer empty.
    pub fn take_recent(&self) -> Vec<String> {
        self.recent
            .lock()
            .map(|mut r| {
                self.has_recent.store(false, Ordering::Release);
                r.drain(..).collect()
            })
            .unwrap_or_default()
    }

    /// Forgets recent lines (after a successful call they explain nothing). Inlined: after
    /// nearly every call there is nothing to forget, and finding that out is one load.
    #[inline]
    pub fn clear(&self) {
        if self.has_recent.load(Ordering::Acquire) {
            self.clear_lines();
        }
    }

    #[cold]
    #[inline(never)]
    fn clear_lines(&self) {
        if let Ok(mut r) = self.recent.lock() {
            r.clear();
            self.has_recent.store(false, Ordering::Release);
        }
    }
}

/// A sink that prints messages at or above `min` to standard error as `[instance] status: message`.
pub fn stderr_sink(min: LogStatus) -> LogSink {
    Arc::new(move |r: &LogRecord<'_>| {
        if r.status >= min {
            eprintln!("[{}] {} {}: {}", r.instance, r.status.as_str(), r.category, r.message);
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeps_the_last_lines_and_forwards_with_instance_name() {
        let seen = Arc::new(Mutex::new(Vec::<String>::new()));
        let seen2 = seen.clone();
        let sink: LogSink = Arc::new(move |r: &LogRecord<'_>| {
            seen2.lock().expect("lock").push(format!("{}:{}", r.instance, r.message));
        });
        let log = InstanceLog::new("ball", Some(sink));
        for i in 0..(RECENT_LINES + 5) {
            log.push(LogStatus::Warning, "cat", &format!("m{i}"));
        }
        let recent = log.take_recent();
        assert_eq!(recent.len(), RECENT_LINES);
        assert_eq!(recent[0], "[Warning] cat: m5");
        assert!(log.take_recent().is_empty());
        assert_eq!(seen.lock().expect("lock").len(), RECENT_LINES + 5);
        assert_eq!(seen.lock().expect("lock")[0], "ball:m0");
    }

    #[test]
    fn a_long_message_is_cut_on_a_character_boundary_where_it_is_kept_and_where_it_goes() {
        let seen = Arc::new(Mutex::new(Vec::<String>::new()));
        let seen2 = seen.clone();
        let sink: LogSink = Arc::new(move |r: &LogRecord<'_>| seen2.lock().expect("lock").push(r.message.to_string()));
        let log = InstanceLog::new("ref", Some(sink));
        let long = "é".repeat(MESSAGE_CHARS + 10);
        log.push(LogStatus::Error, &"c".repeat(1000), &long);
        let expected = format!("{}… (20 bytes more)", "é".repeat(MESSAGE_CHARS));
        assert_eq!(*seen.lock().expect("lock"), vec![expected.clone()]);
        let recent = log.take_recent();
        assert_eq!(recent, [format!("[Error] {}… (900 bytes more): {expected}", "c".repeat(CATEGORY_CHARS))]);
        assert_eq!(cut("short", 5), "short");
        assert_eq!(cut("short", 4), "shor… (1 byte more)");
    }
}
