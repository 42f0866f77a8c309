//! Running the `cohesion` binary from the CLI integration tests.

#![allow(dead_code, clippy::unwrap_used, clippy::panic)]

use std::io::Write;
use std::process::{Command, Output, Stdio};

/// Runs `cohesion ARGS` in the repository root, with `stdin` piped in (or closed).
pub fn cohesion_with_input(args: &[&str], stdin: Option<&str>) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_cohesion"))
        .args(args)
        .current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    if let Some(input) = stdin {
        child
            .stdin
            .take()
            .unwrap()
            .write_all(input.as_bytes())
            .unwrap();
    } else {
        drop(child.stdin.take());
    }
    child.wait_with_output().unwrap()
}

/// Runs `cohesion ARGS` in the repository root with stdin closed.
pub fn cohesion(args: &[&str]) -> Output {
    cohesion_with_input(args, None)
}

/// Output bytes as text.
pub fn text(b: &[u8]) -> String {
    String::from_utf8(b.to_vec()).unwrap()
}

/// Whether `liggghts` is on PATH; with COHESION_REQUIRE_LIGGGHTS set (`.ci/run`), a missing
/// engine fails the test instead of skipping it.
pub fn engine_available() -> bool {
    let found = std::env::var_os("PATH").is_some_and(|p| {
        std::env::split_paths(&p).any(|d| std::path::Path::new(&d).join("liggghts").is_file())
    });
    if !found && std::env::var_os("COHESION_REQUIRE_LIGGGHTS").is_some() {
        panic!("COHESION_REQUIRE_LIGGGHTS is set but liggghts is not on PATH");
    }
    if !found {
        eprintln!("liggghts not on PATH: engine test skipped");
    }
    found
}
