//! Finding and running LIGGGHTS: the executable on PATH or given, MPI ranks through `mpirun`
//! (allowed as root, where CI and the sessions run), a missing engine named with the Debian
//! packages that provide it.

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

/// The command that runs `deck` in `dir` on `np` ranks (`mpirun -np K liggghts ...` for K > 1;
/// the pair deck runs on one), the engine's log in `dir/log.liggghts`.
pub fn engine_command(
    liggghts: &Path,
    dir: &Path,
    deck: &str,
    np: usize,
) -> Result<Command, CliError> {
    let engine_args = ["-in", deck, "-log", "log.liggghts", "-nocite"];
    let mut cmd = if np > 1 {
        let mpirun = on_path("mpirun").ok_or_else(|| {
            CliError::Failure(format!(
                "--np {np} needs mpirun, which was not found on PATH: install it ({DEBIAN_PACKAGES})"
            ))
        })?;
        let mut c = Command::new(mpirun);
        c.arg("-np").arg(np.to_string()).arg(liggghts);
        // OpenMPI refuses to start as root unless told twice.
        c.env("OMPI_ALLOW_RUN_AS_ROOT", "1")
            .env("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1");
        c
    } else {
        Command::new(liggghts)
    };
    cmd.args(engine_args).current_dir(dir);
    Ok(cmd)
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
    let last_error = text
        .lines()
        .rev()
        .find(|l| l.contains("ERROR"))
        .unwrap_or("no ERROR line; see the screen output");
    Err(CliError::Failure(format!(
        "LIGGGHTS failed ({status}): {} ({})",
        last_error.trim(),
        screen.display()
    )))
}
