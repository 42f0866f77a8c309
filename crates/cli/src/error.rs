//! Errors of the command line and their exit codes.

use std::fmt;

/// A failure of one command: invalid input (exit 2) or anything else (exit 1).
#[derive(Debug)]
pub enum CliError {
    /// Bad flag, bad value, bad file content: exit code 2.
    Input(String),
    /// A command line clap refused, with its explanation (suggestions, possible values, usage),
    /// possibly on several lines: exit code 2.
    Usage(String),
    /// I/O and other failures: exit code 1.
    Failure(String),
    /// The reader of stdout went away (e.g. `| head`): stop quietly with success.
    BrokenPipe,
    /// The run was stopped before its end (exit code 130, as for Ctrl-C); resumable files kept.
    Interrupted(String),
}

impl CliError {
    /// The process exit code for this error.
    pub fn exit_code(&self) -> i32 {
        match self {
            Self::Input(_) | Self::Usage(_) => 2,
            Self::Failure(_) => 1,
            Self::BrokenPipe => 0,
            Self::Interrupted(_) => 130,
        }
    }

    /// An invalid-input error; control characters in it (a quoted CSV field may hold a line
    /// break) are escaped so that the message stays one line.
    pub fn input(message: impl Into<String>) -> Self {
        Self::Input(one_line(message.into()))
    }

    /// An I/O error on `what`.
    pub fn io(what: &str, e: std::io::Error) -> Self {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            Self::BrokenPipe
        } else {
            Self::Failure(format!("{what}: {e}"))
        }
    }
}

/// `text` with control characters escaped (`\n`, `\t`, `\u{..}`).
fn one_line(text: String) -> String {
    if text.chars().any(char::is_control) {
        text.chars()
            .map(|c| {
                if c.is_control() {
                    c.escape_default().to_string()
                } else {
                    c.to_string()
                }
            })
            .collect()
    } else {
        text
    }
}

/// The largest whole text file read into memory (a scene is a few kB).
pub const MAX_TEXT_FILE_BYTES: u64 = 16 << 20;

/// Reads a whole text file: an I/O failure is exit 1, bytes that are not UTF-8 are invalid input
/// (exit 2) naming the file and the line of the first bad byte.
pub fn read_utf8_file(path: &std::path::Path, what: &str) -> Result<String, CliError> {
    use std::io::Read;
    let io = |e| CliError::io(&format!("{what} {}", path.display()), e);
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .map_err(io)?
        .take(MAX_TEXT_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > MAX_TEXT_FILE_BYTES {
        return Err(CliError::input(format!(
            "{what} {}: larger than {} MiB (the limit of a scene file)",
            path.display(),
            MAX_TEXT_FILE_BYTES >> 20
        )));
    }
    String::from_utf8(bytes).map_err(|e| {
        let good = &e.as_bytes()[..e.utf8_error().valid_up_to()];
        let line = 1 + good.iter().filter(|&&b| b == b'\n').count();
        CliError::input(format!(
            "{what} {}: line {line}: not valid UTF-8 text",
            path.display()
        ))
    })
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Input(m) | Self::Usage(m) | Self::Failure(m) => f.write_str(m),
            Self::BrokenPipe => f.write_str("broken pipe"),
            Self::Interrupted(m) => f.write_str(m),
        }
    }
}

impl From<cohesion_forces::ForceError> for CliError {
    fn from(e: cohesion_forces::ForceError) -> Self {
        Self::input(e.to_string())
    }
}
