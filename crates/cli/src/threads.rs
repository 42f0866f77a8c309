//! The `--threads` flag shared by the parallel commands.

use crate::error::CliError;

/// The most threads a command starts: 4 × the cores this process may use (more only queue for
/// the same cores, and thousands of threads exhaust the machine).
pub fn max_threads() -> usize {
    4 * std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// A rayon pool of `threads` workers (all cores when `None`); 0 and more than
/// [`max_threads`] are refused.
pub fn pool(threads: Option<usize>) -> Result<rayon::ThreadPool, CliError> {
    let mut builder = rayon::ThreadPoolBuilder::new();
    if let Some(t) = threads {
        let max = max_threads();
        if t == 0 || t > max {
            return Err(CliError::input(format!(
                "--threads = {t} is out of range: must be in [1, {max}] (4 x the {} cores available)",
                max / 4
            )));
        }
        builder = builder.num_threads(t);
    }
    builder
        .build()
        .map_err(|e| CliError::Failure(format!("thread pool: {e}")))
}
