//! examples/cluster: the Slurm array script run as its tasks would be, one index after the
//! other, and the merge script; the merged file is byte for byte the unsharded sweep.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn script(name: &str, conf: &Path, task: Option<usize>) -> std::process::Output {
    let mut c = Command::new("bash");
    c.arg(root().join("examples/cluster").join(name))
        .env("SWEEP_CONF", conf)
        .env("COHESION", env!("CARGO_BIN_EXE_cohesion"))
        .env("SLURM_SUBMIT_DIR", root())
        .env("SLURM_CPUS_PER_TASK", "2");
    if let Some(k) = task {
        c.env("SLURM_ARRAY_TASK_ID", k.to_string());
    }
    c.output().unwrap()
}

#[test]
fn the_array_tasks_merge_to_the_unsharded_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let conf = dir.path().join("sweep.conf");
    let vary = [
        "particles.diameter_m=20e-6:80e-6:7",
        "binder.mass_fraction=0.002:0.04:5:log",
    ];
    std::fs::write(
        &conf,
        format!(
            "SCENE=examples/oiled_glass_beads.toml\nVARY=(\n  \"{}\"\n  \"{}\"\n)\nSHARDS=3\nOUT={}\n",
            vary[0],
            vary[1],
            out.display()
        ),
    )
    .unwrap();
    for k in 1..=3 {
        let o = script("sweep_array.slurm", &conf, Some(k));
        assert!(
            o.status.success(),
            "task {k}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
    let o = script("merge.sh", &conf, None);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let whole = Command::new(env!("CARGO_BIN_EXE_cohesion"))
        .current_dir(root())
        .args([
            "sweep",
            "examples/oiled_glass_beads.toml",
            "--vary",
            vary[0],
            "--vary",
            vary[1],
            "--format",
            "csv",
        ])
        .output()
        .unwrap();
    assert!(whole.status.success());
    let merged = std::fs::read(out.join("sweep.csv")).unwrap();
    assert_eq!(merged, whole.stdout);
    assert_eq!(merged.iter().filter(|&&b| b == b'\n').count(), 36);
    // A task index outside the array is refused, naming the range.
    let o = script("sweep_array.slurm", &conf, Some(4));
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("outside 1..3"));
}
