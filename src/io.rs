//! File output: every file a command writes appears whole or not at all,
//! nothing that is not a regular file is ever replaced, and a job owns its
//! output directory while it runs.

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};

use crate::error::{InputError, quote_path};

/// Writes `bytes` to `path`.
///
/// - A regular file (or none) is written atomically: to a temporary file in
///   the same directory, flushed and synced, then renamed over `path`; an
///   interrupted job never leaves a half-written file behind, and the
///   temporary file is removed on every error (and on a panic).
/// - A symbolic link is followed: its target is written as above (the link
///   stays a link). A dangling link is refused.
/// - A FIFO, device or socket is written through, never replaced
///   (`--out /dev/null`, `--out /dev/stdout`, a named pipe).
/// - A directory is refused.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let target = resolve_target(path)?;
    if let Ok(m) = std::fs::metadata(&target) {
        let ft = m.file_type();
        if ft.is_dir() {
            bail!("cannot write {}: it is a directory", quote_path(path));
        }
        if !ft.is_file() {
            // FIFO, character or block device, socket: write through.
            let mut f = std::fs::OpenOptions::new()
                .write(true)
                .open(&target)
                .with_context(|| format!("cannot open {}", quote_path(path)))?;
            f.write_all(bytes)
                .and_then(|()| f.flush())
                .with_context(|| format!("cannot write {}", quote_path(path)))?;
            return Ok(());
        }
    }
    let path = target.as_path();
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir)
        .with_context(|| format!("cannot create directory {}", quote_path(dir)))?;
    let tmp = TempFile(temp_path(path));
    // Messages name the file asked for; the temporary file is ours.
    let mut f = std::fs::File::create(&tmp.0)
        .with_context(|| format!("cannot write {}", quote_path(path)))?;
    f.write_all(bytes)
        .with_context(|| format!("cannot write {}", quote_path(path)))?;
    f.sync_all().ok();
    drop(f);
    std::fs::rename(&tmp.0, path).with_context(|| format!("cannot write {}", quote_path(path)))?;
    std::mem::forget(tmp);
    Ok(())
}

/// `path`, or the final target of the symbolic link at `path` (links to
/// links followed, at most 40 deep).
fn resolve_target(path: &Path) -> Result<PathBuf> {
    let mut p = path.to_path_buf();
    for _ in 0..40 {
        match std::fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => {
                let link = std::fs::read_link(&p)
                    .with_context(|| format!("cannot read link {}", quote_path(&p)))?;
                let next = match p.parent() {
                    Some(dir) if link.is_relative() => dir.join(link),
                    _ => link,
                };
                if std::fs::symlink_metadata(&next).is_err() {
                    // A dangling link: creating its target could land anywhere.
                    bail!(
                        "cannot write {}: it is a symbolic link to {}, which does not exist",
                        quote_path(path),
                        quote_path(&next)
                    );
                }
                p = next;
            }
            _ => return Ok(p),
        }
    }
    bail!(
        "cannot write {}: too many levels of symbolic links",
        quote_path(path)
    )
}

/// A temporary file that is removed unless [`std::mem::forget`] is called on
/// it (after the rename that publishes it).
struct TempFile(PathBuf);

impl Drop for TempFile {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

/// The temporary file next to `path` used by [`write_atomic`]: hidden, with
/// the process id, ending in `.tmp`.
#[must_use]
pub fn temp_path(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".to_string());
    path.with_file_name(format!(".{name}.{}.tmp", std::process::id()))
}

/// Name of the lock file that marks an output directory as owned by a
/// running job.
pub const LOCK_FILE: &str = ".isocaster.lock";

/// Longest file or directory name accepted in an output path [bytes].
pub const MAX_NAME_BYTES: usize = 255;

/// An output directory owned by this job: checked, created and locked by
/// [`OutputDir::claim`], unlocked when dropped.
#[derive(Debug)]
pub struct OutputDir {
    dir: PathBuf,
    lock: PathBuf,
}

impl OutputDir {
    /// Checks `dir` before a job runs (every name at most
    /// [`MAX_NAME_BYTES`], not a file, creatable, writable) and takes its
    /// lock. `what` names the directory in messages (`--out` or the default
    /// it came from).
    ///
    /// # Errors
    /// [`crate::error::Error::Input`] (exit 2) when the directory cannot be
    /// used; [`crate::error::Error::Other`] (exit 1) when another running
    /// job holds its lock.
    pub fn claim(dir: &Path, what: &str) -> crate::error::Result<OutputDir> {
        let bad = |msg: String| -> crate::error::Error {
            InputError::new(dir, "", format!("{what}: {msg}")).into()
        };
        for c in dir.components() {
            let n = c.as_os_str().len();
            if n > MAX_NAME_BYTES {
                return Err(bad(format!(
                    "a name in the path is {n} bytes long (at most {MAX_NAME_BYTES})"
                )));
            }
        }
        if let Ok(m) = std::fs::metadata(dir) {
            if !m.is_dir() {
                return Err(bad("exists and is not a directory".into()));
            }
        }
        std::fs::create_dir_all(dir)
            .map_err(|e| bad(format!("cannot create the directory ({e})")))?;
        let lock = dir.join(LOCK_FILE);
        for _ in 0..2 {
            match std::fs::OpenOptions::new()
                .write(true)
                .create_new(true)
                .open(&lock)
            {
                Ok(mut f) => {
                    let _ = writeln!(f, "{}", std::process::id());
                    return Ok(OutputDir {
                        dir: dir.to_path_buf(),
                        lock,
                    });
                }
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                    let owner = std::fs::read_to_string(&lock)
                        .ok()
                        .and_then(|s| s.trim().parse::<u32>().ok());
                    match owner {
                        Some(pid) if pid_alive(pid) => {
                            return Err(anyhow::anyhow!(
                                "{}: another isocaster job (pid {pid}) is writing there; \
                                 wait for it to finish or choose another --out",
                                quote_path(dir)
                            )
                            .into());
                        }
                        // A lock left by a job that died: take it over.
                        _ => {
                            let _ = std::fs::remove_file(&lock);
                        }
                    }
                }
                Err(e) => {
                    return Err(bad(format!("the directory is not writable ({e})")));
                }
            }
        }
        Err(bad("cannot take the directory's lock".into()))
    }

    /// The directory.
    #[must_use]
    pub fn path(&self) -> &Path {
        &self.dir
    }

    /// Removes the outputs of an earlier run that this run did not write:
    /// every name of `known` (the files the command can write) that is not
    /// in `written`. Nothing else in the directory is touched.
    pub fn remove_stale(&self, known: &[&str], written: &[&str]) {
        for name in known.iter().filter(|n| !written.contains(n)) {
            let p = self.dir.join(name);
            if std::fs::symlink_metadata(&p).is_ok_and(|m| m.is_file()) {
                let _ = std::fs::remove_file(&p);
            }
        }
    }
}

impl OutputDir {
    /// Removes the outputs of an earlier run named by a pattern (e.g.
    /// `pareto`'s `point-NNN.json`): every regular file of the directory
    /// whose name satisfies `is_output` and is not in `written`.
    pub fn remove_stale_matching(&self, is_output: impl Fn(&str) -> bool, written: &[String]) {
        let Ok(entries) = std::fs::read_dir(&self.dir) else {
            return;
        };
        for e in entries.flatten() {
            let name = e.file_name();
            let Some(name) = name.to_str() else { continue };
            if is_output(name)
                && !written.iter().any(|w| w == name)
                && e.file_type().is_ok_and(|t| t.is_file())
            {
                let _ = std::fs::remove_file(e.path());
            }
        }
    }
}

impl Drop for OutputDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.lock);
    }
}

/// Whether the process `pid` is running (Linux: `/proc/<pid>` exists; other
/// systems: assumed running, so a stale lock must be removed by hand).
fn pid_alive(pid: u32) -> bool {
    if pid == std::process::id() {
        return true;
    }
    if Path::new("/proc/self").exists() {
        Path::new(&format!("/proc/{pid}")).exists()
    } else {
        true
    }
}

/// `v` as pretty-printed JSON with a final newline: the text of every
/// JSON file and `--json` output.
///
/// # Errors
/// When `v` cannot be serialised (a map with non-string keys).
pub fn json_text<T: serde::Serialize>(v: &T) -> Result<String> {
    let mut s = serde_json::to_string_pretty(v).context("cannot serialise to JSON")?;
    s.push('\n');
    Ok(s)
}

/// The text of a CSV writer that wrote into memory.
pub fn finish_csv(w: csv::Writer<Vec<u8>>) -> Result<String, csv::Error> {
    let bytes = w
        .into_inner()
        .map_err(|e| csv::Error::from(e.into_error()))?;
    Ok(String::from_utf8_lossy(&bytes).into_owned())
}
