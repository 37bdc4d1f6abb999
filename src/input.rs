//! Reading input files (SPEC 6): every file a command reads (problem,
//! design, result and catalogue files) comes through [`read_text`] and
//! [`parse_json`], so each gets the same guarantees:
//!
//! - only a regular file is read: a directory, FIFO, device or socket is
//!   refused before anything is read, and opening never blocks (a FIFO with
//!   no writer does not hang the command);
//! - at most [`MAX_FILE_BYTES`] are read, so a huge file (or `/dev/zero`)
//!   allocates no more than that;
//! - the text is UTF-8; a leading byte order mark is dropped;
//! - structs are read from JSON objects only ([`crate::strict`]);
//! - every error is one line naming the file and the dotted key.

use std::path::Path;

use serde::de::DeserializeOwned;

use crate::error::InputError;

/// Largest input file accepted [bytes]: no design, problem, result or
/// catalogue file comes near it, and it bounds what reading a file can
/// allocate.
pub const MAX_FILE_BYTES: u64 = 16 << 20;

/// The text of the regular file `path` (at most [`MAX_FILE_BYTES`], UTF-8).
/// `what` says what the file is in a message that cannot name a key
/// (`"catalogue"`: "cannot read catalogue: ..."; empty: "cannot read: ...").
///
/// # Errors
/// One line naming `path`: it cannot be opened, is not a regular file, is
/// too large, or is not UTF-8.
pub fn read_text(path: &Path, what: &str) -> Result<String, InputError> {
    use std::io::Read;
    use std::os::unix::fs::OpenOptionsExt;
    let read = if what.is_empty() {
        "cannot read".to_string()
    } else {
        format!("cannot read {what}")
    };
    let fail = |msg: &str| InputError::new(path, "", format!("{read}: {msg}"));
    let cannot = |e: std::io::Error| fail(&e.to_string());
    // O_NONBLOCK: opening a FIFO without a writer returns at once (then
    // refused below as not a regular file) instead of waiting forever.
    let f = std::fs::OpenOptions::new()
        .read(true)
        .custom_flags(libc::O_NONBLOCK)
        .open(path)
        .map_err(cannot)?;
    let ft = f.metadata().map_err(cannot)?.file_type();
    if ft.is_dir() {
        return Err(fail("it is a directory"));
    }
    if !ft.is_file() {
        use std::os::unix::fs::FileTypeExt;
        let kind = if ft.is_fifo() {
            "a FIFO"
        } else if ft.is_char_device() || ft.is_block_device() {
            "a device"
        } else if ft.is_socket() {
            "a socket"
        } else {
            "a special file"
        };
        return Err(fail(&format!("it is {kind}, not a regular file")));
    }
    let mut bytes = Vec::new();
    f.take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(cannot)?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(InputError::new(
            path,
            "",
            format!("too large (at most {} MiB)", MAX_FILE_BYTES >> 20),
        ));
    }
    String::from_utf8(bytes).map_err(|e| {
        InputError::new(
            path,
            "",
            format!(
                "not UTF-8 text (invalid byte at offset {})",
                e.utf8_error().valid_up_to()
            ),
        )
    })
}

/// Parses the JSON text of `file` into `T`: a leading byte order mark
/// dropped, structs from objects only ([`crate::strict::Strict`]), nothing
/// after the value. Errors name the key path (`design.b`,
/// `motors[2].stall_current`) and say what the file needs.
pub fn parse_json<T: DeserializeOwned>(text: &str, file: &Path) -> Result<T, InputError> {
    // A UTF-8 byte order mark (some Windows editors write one) is not JSON.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut de = serde_json::Deserializer::from_str(text);
    let parsed: Result<T, _> = serde_path_to_error::deserialize(crate::strict::Strict(&mut de));
    let v = match parsed {
        Ok(v) => v,
        Err(e) => {
            let path = e.path().to_string();
            let inner = e.into_inner();
            return Err(json_error(file, &path, &inner, text));
        }
    };
    // Trailing characters are caught by `end`.
    de.end().map_err(|e| json_error(file, "", &e, text))?;
    Ok(v)
}

/// An error of file `file` (its `text`) at key path `path` from
/// serde_json, in the file's words ([`crate::strict::humanize`]).
fn json_error(file: &Path, path: &str, e: &serde_json::Error, text: &str) -> InputError {
    use serde_json::error::Category;
    let mut key = if path == "." {
        String::new()
    } else {
        path.to_string()
    };
    let msg = crate::strict::humanize(&e.to_string());
    // Drop serde_json's " at line L column C" suffix for data errors: the key says where.
    let bare = match msg.rfind(" at line ") {
        Some(i) => msg[..i].to_string(),
        None => msg.clone(),
    };
    if e.classify() == Category::Syntax && !key.is_empty() && !key.contains('?') {
        // serde_json reports a type mismatch it meets before any visitor as
        // syntax: an array longer than its fixed length ("trailing
        // characters" inside `[lo, hi]`), or a value that is not a string
        // where a name is expected ("expected value" at `null`).
        if bare.starts_with("trailing characters") {
            return InputError::new(
                file,
                key,
                "expected an array of 2 numbers (got more elements)",
            );
        }
        if bare.starts_with("expected value") {
            let got = text
                .lines()
                .nth(e.line().saturating_sub(1))
                .and_then(|l| l.get(e.column().saturating_sub(1)..))
                .map(str::trim_start)
                .and_then(|t| {
                    ["null", "true", "false"]
                        .into_iter()
                        .find(|w| t.starts_with(w))
                        .or_else(|| {
                            t.starts_with(|c: char| c == '-' || c.is_ascii_digit())
                                .then_some("a number")
                        })
                        .or_else(|| t.starts_with('[').then_some("an array"))
                });
            if let Some(got) = got {
                return InputError::new(
                    file,
                    key,
                    format!("invalid type: {got}, expected a string"),
                );
            }
        }
    }
    match e.classify() {
        // Line and column say where; a key path that ends inside the broken
        // text (`motors[0].?`) says nothing more.
        Category::Syntax | Category::Eof | Category::Io => InputError::new(
            file,
            if key.contains('?') {
                String::new()
            } else {
                key
            },
            format!(
                "malformed JSON at line {}, column {}: {}",
                e.line(),
                e.column(),
                bare
            ),
        ),
        Category::Data => {
            // "missing field `b`" names the key one level down.
            if let Some(rest) = bare.strip_prefix("missing field `") {
                if let Some(name) = rest.strip_suffix('`') {
                    key = if key.is_empty() {
                        name.to_string()
                    } else {
                        format!("{key}.{name}")
                    };
                    return InputError::new(file, key, "missing (required)");
                }
            }
            if bare.starts_with("unknown field `") {
                // The path already ends in the unknown key.
                return InputError::new(file, key, format!("unknown key ({bare})"));
            }
            InputError::new(file, key, bare)
        }
    }
}
