//! One module per subcommand.

pub mod bench;
pub mod export;
pub mod fmus;
pub mod inspect;
pub mod run;
mod scenario_args;
pub mod study;
pub mod sweep;
pub mod thesis;
pub mod view;

/// What a subcommand returns: an exit code, or an error to print.
pub type CommandResult = Result<std::process::ExitCode, Box<dyn std::error::Error>>;

/// Writes `text` to standard output. A reader that stops reading early (`quadfmi inspect x.fmu |
/// head`) is no error, as for any Unix tool: what is left is not written, and the command goes on.
pub fn print_out(text: &str) -> std::io::Result<()> {
    use std::io::Write;
    match std::io::stdout().lock().write_all(text.as_bytes()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        written => written,
    }
}
