//! The `--threads` flag shared by the parallel commands.

use crate::error::CliError;

/// A rayon pool of `threads` workers (all cores when `None`); 0 is refused.
pub fn pool(threads: Option<usize>) -> Result<rayon::ThreadPool, CliError> {
    let mut builder = rayon::ThreadPoolBuilder::new();
    if let Some(t) = threads {
        if t == 0 {
            return Err(CliError::input(
                "--threads = 0 is out of range: must be >= 1",
            ));
        }
        builder = builder.num_threads(t);
    }
    builder
        .build()
        .map_err(|e| CliError::Failure(format!("thread pool: {e}")))
}
