//! The DEM engine a command is running, so that Ctrl-C (or SIGTERM, SIGHUP) stops the engine
//! cleanly (its launcher gets SIGTERM and passes it to every MPI rank) and the command ends
//! itself, reporting where the run stopped, instead of exiting under it.

use std::sync::atomic::{AtomicBool, AtomicI32, Ordering};

/// The running engine's process id (0: none).
static ENGINE_PID: AtomicI32 = AtomicI32::new(0);
/// Set once a signal has stopped the engine.
static STOPPED: AtomicBool = AtomicBool::new(false);

/// The engine `pid` is running until [`finished`].
pub fn running(pid: u32) {
    STOPPED.store(false, Ordering::SeqCst);
    ENGINE_PID.store(i32::try_from(pid).unwrap_or(0), Ordering::SeqCst);
}

/// The engine has ended; true if a signal stopped it.
pub fn finished() -> bool {
    ENGINE_PID.store(0, Ordering::SeqCst);
    STOPPED.load(Ordering::SeqCst)
}

/// From the signal handler: sends SIGTERM to the running engine and returns true, or returns
/// false when there is none or it was already stopped once (the handler then exits).
pub fn stop_running_engine() -> bool {
    let pid = ENGINE_PID.load(Ordering::SeqCst);
    if pid <= 0 || STOPPED.swap(true, Ordering::SeqCst) {
        return false;
    }
    terminate(pid);
    true
}

#[cfg(unix)]
fn terminate(pid: i32) {
    use nix::sys::signal::{Signal, kill};
    let _ = kill(nix::unistd::Pid::from_raw(pid), Signal::SIGTERM);
}

#[cfg(not(unix))]
fn terminate(_pid: i32) {}
