//! Scene TOML: parser, planner, `strength` (csv, json) and a one-key `sweep`; the first byte picks the command.
//! The body and its checks live in `cohesion_cli::fuzzing`, shared with the regression test.

#![no_main]

use cohesion_cli::fuzzing::{Target, run_in_process_scratch};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Err(violation) = run_in_process_scratch(Target::Scene, data) {
        panic!("{violation}");
    }
});
