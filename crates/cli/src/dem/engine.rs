//! Finding and running LIGGGHTS: the executable on PATH or given, a missing engine named with
//! the Debian packages that provide it.

use crate::error::CliError;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The Debian packages of the engine and of its MPI launcher.
pub const DEBIAN_PACKAGES: &str = "apt-get install --no-install-recommends liggghts openmpi-bin";

/// The LIGGGHTS executable: `given`, else `liggghts` on PATH.
pub fn find_liggghts(given: Option<&Path>) -> Result<PathBuf, CliError> {
    if let Some(p) = given {
        return if p.is_file() {
            Ok(p.to_path_buf())
        } else {
            Err(CliError::input(format!(
                "--liggghts {}: no such file",
                p.display()
            )))
        };
    }
    on_path("liggghts").ok_or_else(|| {
        CliError::Failure(format!(
            "LIGGGHTS was not found on PATH: install it ({DEBIAN_PACKAGES}) or give --liggghts PATH"
        ))
    })
}

/// The first `name` on PATH.
fn on_path(name: &str) -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|dir| dir.join(name))
        .find(|p| p.is_file())
}

/// OpenMPI's launcher `mpirun` on PATH.
pub fn find_mpirun() -> Result<PathBuf, CliError> {
    on_path("mpirun").ok_or_else(|| {
        CliError::Failure(format!(
            "mpirun was not found on PATH (needed for --np above 1): install it ({DEBIAN_PACKAGES})"
        ))
    })
}

/// The command that runs `deck` in `dir` on one process, the engine's log in
/// `dir/log.liggghts`.
pub fn engine_command(liggghts: &Path, dir: &Path, deck: &str) -> Command {
    let mut cmd = Command::new(liggghts);
    cmd.args(["-in", deck, "-log", "log.liggghts", "-nocite"])
        .current_dir(dir);
    cmd
}

/// The command that runs `deck` in `dir` on `np` MPI ranks: `mpirun -np K liggghts ...`. As
/// root (containers, CI) OpenMPI refuses to start without its two allow-run-as-root variables,
/// which are set; more ranks than cores are allowed (`oversubscribe`), the caller warns.
pub fn mpi_command(mpirun: &Path, liggghts: &Path, np: usize, dir: &Path, deck: &str) -> Command {
    let mut cmd = Command::new(mpirun);
    cmd.arg("-np")
        .arg(np.to_string())
        .arg(liggghts)
        .args(["-in", deck, "-log", "log.liggghts", "-nocite"])
        .env("OMPI_ALLOW_RUN_AS_ROOT", "1")
        .env("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
        .env("OMPI_MCA_rmaps_base_oversubscribe", "1")
        .current_dir(dir);
    cmd
}

/// The engine's last ERROR line in its screen output, or a pointer to the output.
pub fn last_error_line(screen_text: &str) -> &str {
    screen_text
        .lines()
        .rev()
        .find(|l| l.contains("ERROR"))
        .map_or("no ERROR line; see the screen output", str::trim)
}

/// Runs `cmd` to the end, its output kept in `dir/screen.liggghts`; an engine error is a
/// failure quoting the engine's last ERROR line.
pub fn run_engine(mut cmd: Command, dir: &Path) -> Result<(), CliError> {
    let screen = dir.join("screen.liggghts");
    let file = std::fs::File::create(&screen)
        .map_err(|e| CliError::io(&screen.display().to_string(), e))?;
    let err = file
        .try_clone()
        .map_err(|e| CliError::io(&screen.display().to_string(), e))?;
    let status = cmd
        .stdout(file)
        .stderr(err)
        .status()
        .map_err(|e| CliError::Failure(format!("LIGGGHTS could not be started: {e}")))?;
    if status.success() {
        return Ok(());
    }
    let text = std::fs::read_to_string(&screen).unwrap_or_default();
    Err(CliError::Failure(format!(
        "LIGGGHTS failed ({status}): {} ({})",
        last_error_line(&text),
        screen.display()
    )))
}
