//! Golden outputs: refactors must not change a bit of what users get. Each case runs a command and
//! compares its stdout with a committed file (`tests/golden/`), byte for byte; the accuracy report
//! is compared with its timings (`*_ns`, which measure the machine) removed.
//!
//! After a deliberate change of results, regenerate with `COHESION_BLESS=1 cargo test -p
//! cohesion-cli --test golden_cli` and say in the commit why the numbers moved.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

mod common;

use common::{cohesion, text};
use std::path::PathBuf;

fn golden(name: &str) -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden")).join(name)
}

/// Compares (or, with COHESION_BLESS=1, writes) one golden file.
fn check(name: &str, actual: &str) {
    let path = golden(name);
    if std::env::var_os("COHESION_BLESS").is_some() {
        std::fs::write(&path, actual).unwrap();
        return;
    }
    let expected = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{}: {e} (bless with COHESION_BLESS=1)", path.display()));
    if expected != actual {
        let line = expected
            .lines()
            .zip(actual.lines())
            .position(|(a, b)| a != b)
            .unwrap_or(expected.lines().count().min(actual.lines().count()));
        panic!(
            "{name} changed at line {}:\n  was {:?}\n  now {:?}",
            line + 1,
            expected.lines().nth(line),
            actual.lines().nth(line)
        );
    }
}

fn run(args: &[&str]) -> String {
    let o = cohesion(args);
    assert!(o.status.success(), "{args:?}: {}", text(&o.stderr));
    text(&o.stdout)
}

#[test]
fn strength_reports_of_every_example_are_unchanged() {
    check(
        "strength_default.json",
        &run(&["strength", "--format", "json"]),
    );
    for example in [
        "bimodal_glass_beads",
        "dry_glass_beads",
        "humid_quartz",
        "oiled_glass_beads",
    ] {
        let path = format!("examples/{example}.toml");
        check(
            &format!("strength_{example}.json"),
            &run(&["strength", &path, "--format", "json"]),
        );
    }
}

#[test]
fn sweeps_are_unchanged() {
    check(
        "sweep_default.csv",
        &run(&[
            "sweep",
            "--vary",
            "binder.mass_fraction=0.001:0.05:12",
            "--vary",
            "particles.diameter_m=20e-6:100e-6:5",
        ]),
    );
    check(
        "sweep_bimodal.csv",
        &run(&[
            "sweep",
            "examples/bimodal_glass_beads.toml",
            "--vary",
            "binder.mass_fraction=0.001:0.05:6",
        ]),
    );
}

#[test]
fn a_seeded_packing_and_its_contacts_are_unchanged() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("pack.txt");
    let f = file.to_str().unwrap();
    let args = [
        "pack",
        "--n",
        "300",
        "--seed",
        "3",
        "--class",
        "45e-6:0.4",
        "--class",
        "90e-6:0.6",
        "--output",
        f,
    ];
    run(&args);
    check("pack_seed3.txt", &std::fs::read_to_string(&file).unwrap());
    check(
        "contacts_seed3.json",
        &run(&["contacts", f, "--format", "json"]),
    );
}

/// The accuracy report's errors and counts (its timings removed: they measure the machine).
#[test]
fn the_accuracy_report_is_unchanged_but_for_its_timings() {
    let mut report: serde_json::Value =
        serde_json::from_str(&run(&["accuracy", "--format", "json"])).unwrap();
    fn strip(v: &mut serde_json::Value) {
        match v {
            serde_json::Value::Object(m) => {
                m.retain(|k, _| !k.ends_with("_ns") && k != "ns");
                m.values_mut().for_each(strip);
            }
            serde_json::Value::Array(a) => a.iter_mut().for_each(strip),
            _ => {}
        }
    }
    strip(&mut report);
    check(
        "accuracy.json",
        &(serde_json::to_string_pretty(&report).unwrap() + "\n"),
    );
}
