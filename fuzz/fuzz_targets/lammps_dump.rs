//! LAMMPS/LIGGGHTS text dumps: the library reader + contact analysis, and `cohesion contacts`.
//! The body and its checks live in `cohesion_cli::fuzzing`, shared with the regression test.

#![no_main]

use cohesion_cli::fuzzing::{Target, run};
use libfuzzer_sys::fuzz_target;
use std::path::PathBuf;
use std::sync::OnceLock;

fn scratch() -> &'static PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let d = std::env::temp_dir().join(format!("cohesion-fuzz-{}", std::process::id()));
        std::fs::create_dir_all(&d).expect("scratch directory");
        d
    })
}

fuzz_target!(|data: &[u8]| {
    if let Err(violation) = run(Target::LammpsDump, data, scratch()) {
        panic!("{violation}");
    }
});
