//! The one error type of the library: a kind, a message and the context in which it happened
//! (file and line of the system description, instance, simulation time, FMI call, the FMU's own
//! log lines).

use std::fmt;
use std::path::{Path, PathBuf};

/// What went wrong, coarsely; the message says precisely.
#[non_exhaustive]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ErrorKind {
    /// Reading or writing a file failed.
    Io,
    /// The FMU archive is unreadable, unsafe or too large.
    Archive,
    /// The modelDescription.xml is malformed or lacks something the master needs.
    ModelDescription,
    /// The FMU's shared library could not be loaded or lacks a function.
    Library,
    /// The system description is invalid.
    Config,
    /// The system's connections form an algebraic loop.
    AlgebraicLoop,
    /// An FMU call returned Error or Fatal (or a status the master cannot continue from).
    Fmu,
    /// A CSV signal file is invalid.
    Signal,
    /// A caller broke the call order or passed inconsistent arguments.
    Usage,
    /// A value left the limit the system sets for it.
    Limit,
}

/// A failure, with everything known about where it happened. Boxed so that `Result`s stay small.
#[derive(Debug)]
pub struct Error(Box<Inner>);

#[derive(Debug)]
struct Inner {
    kind: ErrorKind,
    message: String,
    file: Option<PathBuf>,
    line: Option<usize>,
    instance: Option<String>,
    time: Option<f64>,
    call: Option<String>,
    log: Vec<String>,
    source: Option<Box<dyn std::error::Error + Send + Sync + 'static>>,
}

/// The library's result type.
pub type Result<T, E = Error> = std::result::Result<T, E>;

impl Error {
    /// A new error of `kind` saying `message`.
    pub fn new(kind: ErrorKind, message: impl Into<String>) -> Self {
        Error(Box::new(Inner {
            kind,
            message: message.into(),
            file: None,
            line: None,
            instance: None,
            time: None,
            call: None,
            log: Vec::new(),
            source: None,
        }))
    }

    /// An I/O error about `path`.
    pub fn io(path: &Path, what: &str, err: std::io::Error) -> Self {
        let mut e = Error::new(ErrorKind::Io, format!("{what} {}: {err}", path.display()));
        e.0.source = Some(Box::new(err));
        e
    }

    /// A configuration error at `file`:`line`.
    pub fn config(file: &Path, line: Option<usize>, message: impl Into<String>) -> Self {
        let mut e = Error::new(ErrorKind::Config, message);
        e.0.file = Some(file.to_path_buf());
        e.0.line = line;
        e
    }

    /// Adds the file (and line) the error is about.
    pub fn at_file(mut self, file: &Path, line: Option<usize>) -> Self {
        self.0.file = Some(file.to_path_buf());
        if line.is_some() {
            self.0.line = line;
        }
        self
    }

    /// Puts `prefix` (such as the element of a file the error is about) before the message.
    pub fn with_prefix(mut self, prefix: &str) -> Self {
        if !prefix.is_empty() {
            self.0.message.insert_str(0, prefix);
        }
        self
    }

    /// Adds the instance the error is about, unless one is already named.
    pub fn with_instance(mut self, name: &str) -> Self {
        if self.0.instance.is_none() {
            self.0.instance = Some(name.to_string());
        }
        self
    }

    /// Adds the simulation time, unless one is already known.
    pub fn at_time(mut self, t: f64) -> Self {
        if self.0.time.is_none() {
            self.0.time = Some(t);
        }
        self
    }

    /// Adds the FMI call that failed.
    pub fn in_call(mut self, call: &str) -> Self {
        if self.0.call.is_none() {
            self.0.call = Some(call.to_string());
        }
        self
    }

    /// Adds the FMU's recent log lines.
    pub fn with_log(mut self, lines: Vec<String>) -> Self {
        if self.0.log.is_empty() {
            self.0.log = lines;
        }
        self
    }

    /// Keeps `source` as the underlying cause.
    pub fn with_source(mut self, source: impl std::error::Error + Send + Sync + 'static) -> Self {
        self.0.source = Some(Box::new(source));
        self
    }

    /// The kind of failure.
    pub fn kind(&self) -> ErrorKind {
        self.0.kind
    }

    /// The message without context.
    pub fn message(&self) -> &str {
        &self.0.message
    }

    /// The system file the error is about.
    pub fn file(&self) -> Option<&Path> {
        self.0.file.as_deref()
    }

    /// The 1-based line in [`Error::file`].
    pub fn line(&self) -> Option<usize> {
        self.0.line
    }

    /// The instance the error is about.
    pub fn instance(&self) -> Option<&str> {
        self.0.instance.as_deref()
    }

    /// The simulation time at which it happened.
    pub fn time(&self) -> Option<f64> {
        self.0.time
    }

    /// The FMI call that failed.
    pub fn call(&self) -> Option<&str> {
        self.0.call.as_deref()
    }

    /// The FMU's log lines recorded before the failure.
    pub fn log(&self) -> &[String] {
        &self.0.log
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(file) = &self.0.file {
            write!(f, "{}", file.display())?;
            if let Some(line) = self.0.line {
                write!(f, ":{line}")?;
            }
            write!(f, ": ")?;
        }
        if let Some(instance) = &self.0.instance {
            write!(f, "instance '{instance}'")?;
            if let Some(t) = self.0.time {
                write!(f, " at t = {t}")?;
            }
            write!(f, ": ")?;
        } else if let Some(t) = self.0.time {
            write!(f, "at t = {t}: ")?;
        }
        if let Some(call) = &self.0.call {
            write!(f, "{call}: ")?;
        }
        write!(f, "{}", self.0.message)?;
        if !self.0.log.is_empty() {
            write!(f, "\nFMU log:")?;
            for line in &self.0.log {
                write!(f, "\n  {line}")?;
            }
        }
        Ok(())
    }
}

impl std::error::Error for Error {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        self.0.source.as_ref().map(|s| s.as_ref() as &(dyn std::error::Error + 'static))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn display_names_file_line_instance_time_call_and_log() {
        let e = Error::new(ErrorKind::Fmu, "returned Error")
            .with_instance("ball")
            .at_time(0.5)
            .in_call("fmi3DoStep")
            .with_log(vec!["[Error] bad".into()])
            .at_file(Path::new("sys.toml"), Some(3));
        let text = e.to_string();
        assert_eq!(text, "sys.toml:3: instance 'ball' at t = 0.5: fmi3DoStep: returned Error\nFMU log:\n  [Error] bad");
    }
}
