//! What the binary-running test files share: the crate root and the real
//! `isocaster` executable run from it.

use std::path::PathBuf;
use std::process::{Command, Output};

/// The crate root (where `problems/` and `results/` are).
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The `isocaster` binary, to be run from the crate root.
pub fn bin() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_isocaster"));
    c.current_dir(root());
    c
}

/// Runs `isocaster ARGS` from the crate root.
pub fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("run isocaster")
}

/// [`run`] with extra environment variables.
pub fn run_env(args: &[&str], env: &[(&str, &str)]) -> Output {
    let mut c = bin();
    c.args(args);
    for (k, v) in env {
        c.env(k, v);
    }
    c.output().expect("run isocaster")
}

/// Standard error as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Standard output as text.
pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}
