//! Errors and exit codes (SPEC 6): 0 success, 2 bad input or usage, 1 any
//! other failure. Every error is one line naming the file and the key.

use std::fmt;
use std::path::{Path, PathBuf};

/// Exit codes of the `isocaster` binary.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExitCode {
    /// The command did what it was asked.
    Success = 0,
    /// Anything else went wrong (I/O, an infeasible optimisation, ...).
    Failure = 1,
    /// Bad input: a malformed or invalid file, or bad command-line usage.
    BadInput = 2,
}

/// A problem with an input: the file, the offending key (a dotted path such
/// as `design.b` or `wheels.placement.angles_deg[2]`, empty when the whole
/// file is at fault) and what is wrong with it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct InputError {
    pub file: PathBuf,
    pub key: String,
    pub message: String,
}

impl InputError {
    /// An error at `key` of `file`.
    pub fn new(file: impl AsRef<Path>, key: impl Into<String>, message: impl Into<String>) -> Self {
        InputError {
            file: file.as_ref().to_path_buf(),
            key: key.into(),
            message: message.into(),
        }
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.key.is_empty() {
            write!(f, "{}: {}", self.file.display(), self.message)
        } else {
            write!(f, "{}: {}: {}", self.file.display(), self.key, self.message)
        }
    }
}

impl std::error::Error for InputError {}

/// Any error of a command.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Bad input (exit 2).
    #[error("{0}")]
    Input(#[from] InputError),
    /// Bad command-line usage that clap could not catch (exit 2).
    #[error("{0}")]
    Usage(String),
    /// Anything else (exit 1).
    #[error("{0:#}")]
    Other(#[from] anyhow::Error),
}

impl Error {
    /// The process exit code for this error.
    #[must_use]
    pub fn exit_code(&self) -> ExitCode {
        match self {
            Error::Input(_) | Error::Usage(_) => ExitCode::BadInput,
            Error::Other(_) => ExitCode::Failure,
        }
    }
}

/// Result of a command.
pub type Result<T, E = Error> = std::result::Result<T, E>;
