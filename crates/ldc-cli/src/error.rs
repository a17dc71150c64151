//! The one error type of the command line and its exit statuses.

/// An error that ends the program with a message and an exit status.
///
/// Exit statuses: 2 for bad arguments or bad input (nothing was computed),
/// 1 for a computation or output that failed, and [`CliError::closed_pipe`]
/// ends quietly when the reader of stdout went away (as `head` does).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CliError {
    /// One-line message (printed after `error: `); empty for a quiet exit.
    pub message: String,
    /// Exit status.
    pub code: i32,
}

/// Exit status of a usage error (bad argument or input).
pub const EXIT_USAGE: i32 = 2;
/// Exit status of a failed computation.
pub const EXIT_FAILURE: i32 = 1;

impl CliError {
    /// Bad argument or input (exit status 2).
    pub fn usage(message: impl Into<String>) -> Self {
        CliError {
            message: message.into(),
            code: EXIT_USAGE,
        }
    }

    /// The computation or the output failed (exit status 1).
    pub fn failure(message: impl Into<String>) -> Self {
        CliError {
            message: message.into(),
            code: EXIT_FAILURE,
        }
    }

    /// The reader of our output closed the pipe: stop quietly, exit 0.
    pub fn closed_pipe() -> Self {
        CliError {
            message: String::new(),
            code: 0,
        }
    }

    /// Whether this ends the program without a message.
    pub fn is_quiet(&self) -> bool {
        self.message.is_empty()
    }
}

impl From<std::io::Error> for CliError {
    fn from(e: std::io::Error) -> Self {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            CliError::closed_pipe()
        } else {
            CliError::failure(format!("cannot write the output: {e}"))
        }
    }
}

impl From<serde_json::Error> for CliError {
    fn from(e: serde_json::Error) -> Self {
        match e.io_error_kind() {
            Some(std::io::ErrorKind::BrokenPipe) => CliError::closed_pipe(),
            _ => CliError::failure(format!("cannot write the JSON output: {e}")),
        }
    }
}
