//! Where output goes: stdout, an atomic file, a special file, or a resumable sweep file.
//!
//! - A regular `--output FILE` is written to a temporary sibling (created exclusively, so a
//!   planted file or link at its name is never written through) and renamed into place only when
//!   the command succeeds, after `sync_all` so that a full disk is reported, not a truncated file
//!   left behind: a failed or interrupted run leaves the old file (or none), never a partial one.
//! - A symlink is followed deliberately: the file it points to is replaced atomically and the
//!   link stays; a link to a missing file is refused.
//! - A FIFO, a device (`/dev/null`, `/dev/stdout`) or a socket is written through, never
//!   replaced (no rename is possible there, so such an output is not atomic).
//! - A sweep's `FILE.partial` is locked exclusively while a run writes it (a second run on the
//!   same output is refused) and carries a fingerprint of the sweep beside it
//!   (`FILE.partial.fingerprint`: version, scene, grid, shard), so `--resume` refuses the rows of
//!   another sweep.

use crate::error::CliError;
use std::fs::{File, OpenOptions};
use std::io::{self, BufRead, BufReader, BufWriter, Read, Seek, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Temporary output files not yet renamed into place: removed if the process is interrupted.
static UNFINISHED: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

fn track(tmp: &Path) {
    if let Ok(mut v) = UNFINISHED.lock() {
        v.push(tmp.to_path_buf());
    }
}

fn untrack(tmp: &Path) {
    if let Ok(mut v) = UNFINISHED.lock() {
        v.retain(|p| p != tmp);
    }
}

/// Installs (once) the handler that, on Ctrl-C, SIGTERM or SIGHUP, removes the temporary files
/// of unfinished outputs and exits with code 130, so an interrupted command leaves the old output
/// file or none, and no temporary file. A sweep's resumable `FILE.partial` is kept. While a DEM
/// engine runs ([`crate::engine_process`]), the first signal stops the engine instead and the
/// command ends itself; a second one exits at once.
pub fn remove_unfinished_outputs_on_interrupt() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let _ = ctrlc::set_handler(|| {
            if crate::engine_process::stop_running_engine() {
                return;
            }
            if let Ok(v) = UNFINISHED.lock() {
                for p in v.iter() {
                    let _ = std::fs::remove_file(p);
                }
            }
            std::process::exit(130);
        });
    });
}

/// What an output path is.
enum Destination {
    /// A regular file (or none yet) at this path, the symlinks resolved: replaced atomically.
    Regular(PathBuf),
    /// A FIFO, device or socket: written through.
    Special(PathBuf),
}

/// Resolves `path` for writing (see the module docs).
fn destination(flag: &str, path: &Path) -> Result<Destination, CliError> {
    let what = || format!("{flag} {}", path.display());
    match std::fs::symlink_metadata(path) {
        Err(e) if e.kind() == io::ErrorKind::NotFound => Ok(Destination::Regular(path.into())),
        Err(e) => Err(CliError::io(&what(), e)),
        Ok(m) if m.file_type().is_symlink() => match std::fs::canonicalize(path) {
            Ok(target) => match std::fs::metadata(&target) {
                Ok(t) if t.is_dir() => Err(CliError::input(format!(
                    "{}: is a link to a directory, not a file",
                    what()
                ))),
                Ok(t) if !t.is_file() => Ok(Destination::Special(target)),
                _ => Ok(Destination::Regular(target)),
            },
            Err(_) => Err(CliError::input(format!(
                "{}: is a symbolic link to a file that does not exist; give the target itself",
                what()
            ))),
        },
        Ok(m) if m.is_dir() => Err(CliError::input(format!(
            "{}: is a directory, not a file",
            what()
        ))),
        Ok(m) if m.is_file() => Ok(Destination::Regular(path.into())),
        Ok(_) => Ok(Destination::Special(path.into())),
    }
}

/// A fresh temporary name in the directory of `dest` (short, whatever the length of the
/// destination's name).
fn temporary_beside(dest: &Path) -> PathBuf {
    static COUNTER: AtomicUsize = AtomicUsize::new(0);
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    dest.with_file_name(format!(".cohesion-{}-{n}.tmp", std::process::id()))
}

/// Where output goes: stdout, or a temporary file renamed into place at the end.
pub struct Sink {
    writer: BufWriter<Box<dyn Write>>,
    /// The file behind `writer`, to sync before the rename.
    file: Option<File>,
    /// (temporary, destination) of a file renamed into place at the end.
    target: Option<(PathBuf, PathBuf)>,
    /// A resumable partial file is kept when the command stops early.
    keep_partial: bool,
    /// The fingerprint file of a resumable partial, removed with it at the end.
    fingerprint: Option<PathBuf>,
    /// The option that named the file, for errors (`--output`, `--plot`).
    flag: String,
    /// Set by a successful [`Sink::finish`].
    finished: bool,
}

impl Sink {
    /// Opens stdout (`None`) or a temporary file next to `path` (errors name `--output`).
    pub fn open(path: Option<&Path>) -> Result<Self, CliError> {
        Self::open_for("--output", path)
    }

    /// [`Sink::open`] for the file of option `flag` (`--plot`), which errors name.
    pub fn open_for(flag: &str, path: Option<&Path>) -> Result<Self, CliError> {
        let Some(p) = path else {
            return Ok(Self::wrap(Box::new(io::stdout().lock()), None, None, flag));
        };
        if p.file_name().is_none() {
            return Err(CliError::input(format!(
                "{flag} {}: not a file name",
                p.display()
            )));
        }
        let what = format!("{flag} {}", p.display());
        match destination(flag, p)? {
            Destination::Special(dev) => {
                let file = OpenOptions::new()
                    .write(true)
                    .open(&dev)
                    .map_err(|e| CliError::io(&what, e))?;
                let handle = file.try_clone().ok();
                Ok(Self::wrap(Box::new(file), handle, None, flag))
            }
            Destination::Regular(dest) => {
                let tmp = temporary_beside(&dest);
                track(&tmp);
                let file = OpenOptions::new()
                    .write(true)
                    .create_new(true)
                    .open(&tmp)
                    .map_err(|e| {
                        untrack(&tmp);
                        CliError::io(&what, e)
                    })?;
                let handle = file.try_clone().ok();
                Ok(Self::wrap(Box::new(file), handle, Some((tmp, dest)), flag))
            }
        }
    }

    fn wrap(
        w: Box<dyn Write>,
        file: Option<File>,
        target: Option<(PathBuf, PathBuf)>,
        flag: &str,
    ) -> Self {
        Self {
            writer: BufWriter::with_capacity(1 << 16, w),
            file,
            target,
            keep_partial: false,
            fingerprint: None,
            flag: flag.to_owned(),
            finished: false,
        }
    }

    /// A resumable CSV output: rows go to `FILE.partial`, which survives an interrupted run and
    /// is renamed to FILE at the end; it is locked while this run writes it, and its sweep's
    /// `fingerprint` is kept beside it. With `resume`, an existing partial file of the same
    /// fingerprint whose header is `header` is continued after its last complete line; returns
    /// the sink and the number of complete rows already there (0 for a new file, whose header
    /// is written here). `check_row(i, line)` vets the i-th complete row (0-based, after the
    /// header) before it is kept: a damaged row is refused, naming the line.
    pub fn open_resumable(
        path: &Path,
        header: &str,
        fingerprint: &str,
        resume: bool,
        mut check_row: impl FnMut(usize, &str) -> Result<(), String>,
    ) -> Result<(Self, usize), CliError> {
        let what = format!("--output {}", path.display());
        let dest = match destination("--output", path)? {
            Destination::Regular(d) => d,
            Destination::Special(_) => {
                return Err(CliError::input(format!(
                    "{what}: a sweep written to a FIFO or device cannot be resumed; drop --resume or give a file"
                )));
            }
        };
        let partial = sibling(&dest, ".partial");
        let stamp = sibling(&dest, ".partial.fingerprint");
        for p in [&partial, &stamp] {
            if std::fs::symlink_metadata(p).is_ok_and(|m| !m.is_file()) {
                return Err(CliError::input(format!(
                    "{what}: {} is not a regular file (a link?); remove it",
                    p.display()
                )));
            }
        }
        let mut file = OpenOptions::new()
            .read(true)
            .write(true)
            .create(true)
            .truncate(false)
            .open(&partial)
            .map_err(|e| CliError::io(&what, e))?;
        lock(&file, &partial, &what)?;
        let done = if resume && file.metadata().map(|m| m.len()).unwrap_or(0) > 0 {
            let stored = std::fs::read_to_string(&stamp).unwrap_or_default();
            if stored.trim() != fingerprint.trim() {
                return Err(CliError::input(format!(
                    "--resume: {} was written by another sweep (scene, grid, shard or version differ: its fingerprint does not match this one's); remove it or drop --resume",
                    partial.display()
                )));
            }
            continue_partial(&mut file, &partial, header, &mut check_row, &what)?
        } else {
            file.set_len(0).map_err(|e| CliError::io(&what, e))?;
            writeln!(file, "{header}").map_err(|e| CliError::io(&what, e))?;
            write_stamp(&stamp, fingerprint, &what)?;
            0
        };
        let handle = file.try_clone().ok();
        let mut sink = Self::wrap(Box::new(file), handle, Some((partial, dest)), "--output");
        sink.keep_partial = true;
        sink.fingerprint = Some(stamp);
        Ok((sink, done))
    }

    /// The underlying writer.
    pub fn writer(&mut self) -> &mut dyn Write {
        &mut self.writer
    }

    /// Flushes and, for a file, syncs it and renames the temporary file into place.
    pub fn finish(mut self) -> Result<(), CliError> {
        let name = match &self.target {
            Some((_, dest)) => format!("{} {}", self.flag, dest.display()),
            None => "output".to_owned(),
        };
        self.writer.flush().map_err(|e| CliError::io(&name, e))?;
        self.finished = true;
        if let (Some(f), Some(_)) = (&self.file, &self.target) {
            // A full disk or a failed device shows here, before the old file is replaced.
            f.sync_all().map_err(|e| CliError::io(&name, e))?;
        }
        if let Some((tmp, dest)) = self.target.take() {
            let renamed = std::fs::rename(&tmp, &dest);
            untrack(&tmp);
            if let Err(e) = renamed {
                if !self.keep_partial {
                    let _ = std::fs::remove_file(&tmp);
                }
                return Err(CliError::io(&name, e));
            }
            if let Some(stamp) = self.fingerprint.take() {
                let _ = std::fs::remove_file(stamp);
            }
        }
        Ok(())
    }
}

impl Drop for Sink {
    fn drop(&mut self) {
        // Not finished: remove the temporary file so no partial output is left behind (a
        // resumable partial file is kept for `--resume`, under its own name), and drop what is
        // still buffered for stdout (a header with no rows after a failed first row).
        let Some((tmp, _)) = self.target.take() else {
            if !self.finished {
                let writer =
                    std::mem::replace(&mut self.writer, BufWriter::new(Box::new(io::sink())));
                let _ = writer.into_parts();
            }
            return;
        };
        if self.keep_partial {
            let _ = self.writer.flush();
        } else {
            let _ = std::fs::remove_file(&tmp);
            untrack(&tmp);
        }
    }
}

/// `dest` with `suffix` appended to its file name.
fn sibling(dest: &Path, suffix: &str) -> PathBuf {
    let mut name = dest.as_os_str().to_owned();
    name.push(suffix);
    PathBuf::from(name)
}

/// Takes the exclusive lock of a partial file (held until the file is closed), or refuses.
fn lock(file: &File, partial: &Path, what: &str) -> Result<(), CliError> {
    match file.try_lock() {
        Ok(()) => Ok(()),
        Err(std::fs::TryLockError::WouldBlock) => Err(CliError::input(format!(
            "{what}: another cohesion run is writing it ({} is locked); wait for it to finish or choose another --output",
            partial.display()
        ))),
        Err(std::fs::TryLockError::Error(e)) => Err(CliError::io(what, e)),
    }
}

/// Writes the fingerprint file of a new partial file.
fn write_stamp(stamp: &Path, fingerprint: &str, what: &str) -> Result<(), CliError> {
    let mut f = OpenOptions::new()
        .write(true)
        .create(true)
        .truncate(true)
        .open(stamp)
        .map_err(|e| CliError::io(what, e))?;
    writeln!(f, "{fingerprint}").map_err(|e| CliError::io(what, e))
}

/// Checks an existing partial file line by line (streamed: a partial file may be gigabytes),
/// cuts an interrupted last line and positions the file at its end; returns the rows kept.
fn continue_partial(
    file: &mut File,
    partial: &Path,
    header: &str,
    check_row: &mut impl FnMut(usize, &str) -> Result<(), String>,
    what: &str,
) -> Result<usize, CliError> {
    let reader = file.try_clone().map_err(|e| CliError::io(what, e))?;
    let mut reader = BufReader::with_capacity(1 << 16, reader);
    reader
        .seek(io::SeekFrom::Start(0))
        .map_err(|e| CliError::io(what, e))?;
    let mut complete: u64 = 0;
    let mut rows = 0;
    let mut line = Vec::new();
    for number in 1.. {
        line.clear();
        let n = (&mut reader)
            .take(crate::input::lines::MAX_LINE_BYTES as u64 + 1)
            .read_until(b'\n', &mut line)
            .map_err(|e| CliError::io(what, e))?;
        if n == 0 || line.last() != Some(&b'\n') {
            break; // the end, or an interrupted last line (dropped)
        }
        let refuse = |m: String| {
            CliError::input(format!(
                "--resume: {}: line {number}: {m}; remove the file or drop --resume",
                partial.display()
            ))
        };
        let text = std::str::from_utf8(&line[..line.len() - 1])
            .map_err(|_| refuse("not valid UTF-8".into()))?;
        if number == 1 {
            if text != header {
                return Err(CliError::input(format!(
                    "--resume: {} was written for a different sweep (its header differs); remove it or drop --resume",
                    partial.display()
                )));
            }
        } else {
            check_row(rows, text).map_err(refuse)?;
            rows += 1;
        }
        complete += n as u64;
    }
    file.set_len(complete).map_err(|e| CliError::io(what, e))?;
    file.seek(io::SeekFrom::End(0))
        .map_err(|e| CliError::io(what, e))?;
    Ok(rows)
}
