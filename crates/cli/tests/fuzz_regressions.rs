//! Replays every committed fuzz finding (`tests/fuzz_regressions/<target>/`) and every fuzz seed
//! (`fuzz/seeds/<target>/`) through the fuzz targets' own bodies (`cohesion_cli::fuzzing`): each
//! must now meet the contract (success or a one-line input error, no output file on failure, no
//! NaN or infinity in an output).

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

use cohesion_cli::fuzzing::{Target, run};
use std::path::Path;

fn replay(dir: &Path, target: Target) -> usize {
    if !dir.exists() {
        return 0;
    }
    let scratch = tempfile::tempdir().unwrap();
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    for f in &files {
        let data = std::fs::read(f).unwrap();
        if let Err(violation) = run(target, &data, scratch.path()) {
            panic!("{}: {violation}", f.display());
        }
    }
    files.len()
}

#[test]
fn committed_fuzz_findings_meet_the_contract() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz_regressions");
    let n: usize = Target::ALL
        .iter()
        .map(|&(t, name)| replay(&root.join(name), t))
        .sum();
    assert!(n >= 2, "the regression inputs are missing ({n} found)");
}

#[test]
fn fuzz_seeds_meet_the_contract() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fuzz/seeds");
    for (t, name) in Target::ALL {
        assert!(
            replay(&root.join(name), t) >= 2,
            "seeds of {name} are missing"
        );
    }
}
