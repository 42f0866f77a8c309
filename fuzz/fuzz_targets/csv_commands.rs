//! Every CSV-reading command (batch forces per model, shear-test, fit perc, fit afm, merge, sweep --resume); the first byte picks it.
//! The body and its checks live in `cohesion_cli::fuzzing`, shared with the regression test.

#![no_main]

use cohesion_cli::fuzzing::{Target, run_in_process_scratch};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Err(violation) = run_in_process_scratch(Target::CsvCommands, data) {
        panic!("{violation}");
    }
});
