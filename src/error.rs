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

impl From<ExitCode> for std::process::ExitCode {
    fn from(c: ExitCode) -> Self {
        std::process::ExitCode::from(c as u8)
    }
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
        let file = quote_path(&self.file);
        if self.key.is_empty() {
            write!(f, "{file}: {}", self.message)
        } else {
            write!(f, "{file}: {}: {}", self.key, self.message)
        }
    }
}

impl std::error::Error for InputError {}

/// A path as messages show it: as is, unless it holds a control character
/// (a newline, a tab, an escape) or is not UTF-8; then escaped like a Rust
/// string (`a\nb`), so that every error stays one line.
#[must_use]
pub fn quote_path(p: &Path) -> String {
    quote(&p.to_string_lossy())
}

/// [`quote_path`] for any text taken from the user (a name, a flag's value).
#[must_use]
pub fn quote(s: &str) -> String {
    crate::format::printable(s).into_owned()
}

/// A number as messages and notes show it: the shortest form that reads
/// back exactly, in scientific notation below `1e-4` and from `1e9` in
/// magnitude (`1e-300`, not 300 zeros), `inf` / `NaN` as such.
#[must_use]
pub fn compact(v: f64) -> String {
    let a = v.abs();
    if v.is_finite() && v != 0.0 && !(1e-4..1e9).contains(&a) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// A bad value found by a check: the dotted key from the file root and
/// what is wrong with it (the caller adds the file).
pub type KeyError = (String, String);

/// `v` at `key` is finite and `holds` (what `rule` says of it, `"> 0"`);
/// the one form of every such message: `must be a finite number (got v)`,
/// `must be > 0 (got v)`.
pub fn check_value(key: &str, v: f64, holds: bool, rule: &str) -> Result<(), KeyError> {
    if !v.is_finite() {
        return Err((
            key.to_string(),
            format!("must be a finite number (got {})", compact(v)),
        ));
    }
    if holds {
        Ok(())
    } else {
        Err((
            key.to_string(),
            format!("must be {rule} (got {})", compact(v)),
        ))
    }
}

/// [`check_value`]: finite.
pub fn check_finite(key: &str, v: f64) -> Result<(), KeyError> {
    check_value(key, v, true, "finite")
}

/// [`check_value`]: `> 0`.
pub fn check_positive(key: &str, v: f64) -> Result<(), KeyError> {
    check_value(key, v, v > 0.0, "> 0")
}

/// [`check_value`]: `>= 0`.
pub fn check_non_negative(key: &str, v: f64) -> Result<(), KeyError> {
    check_value(key, v, v >= 0.0, ">= 0")
}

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
