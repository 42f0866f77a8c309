//! `cohesion dem pair`: the deck (always) and, with LIGGGHTS installed, the engine's pull-off
//! curve against `--model soulie`. `.ci/run` installs the engine and sets
//! COHESION_REQUIRE_LIGGGHTS=1, so there a missing engine fails instead of skipping.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

mod common;
use common::engine_available;

use std::process::Command;

fn cohesion(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_cohesion"))
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("cohesion did not start: {e}"))
}

const PAIR: [&str; 10] = [
    "--r1-m",
    "25e-6",
    "--r2-m",
    "40e-6",
    "--volume-m3",
    "1e-16",
    "--surface-tension-n-m",
    "0.072",
    "--contact-angle-deg",
    "30",
];

#[test]
fn the_deck_is_written_with_its_parameters_at_the_top() {
    let dir = tempfile::tempdir().unwrap_or_else(|e| panic!("{e}"));
    let out = dir.path().join("deck");
    let o = cohesion(
        &[
            &["dem", "pair"],
            &PAIR[..],
            &["--output", out.to_str().unwrap_or("")],
        ]
        .concat(),
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let deck = std::fs::read_to_string(out.join("in.pair")).unwrap_or_default();
    let first_command = deck
        .lines()
        .position(|l| l.starts_with("atom_style"))
        .unwrap_or(0);
    let parameters = deck
        .lines()
        .position(|l| l.starts_with("variable r1 equal"))
        .unwrap_or(usize::MAX);
    assert!(parameters < first_command, "{deck}");
    assert!(deck.contains("cohesion easo/capillary/viscous"));
    // sqrt(2 x 30 deg in rad) in degrees: the engine's half product gives 30 deg.
    let angle = (2.0f64 * 30f64.to_radians()).sqrt().to_degrees();
    assert!(
        deck.contains(&format!("variable angle equal {angle:e}")),
        "{deck}"
    );
}

#[test]
fn bad_pair_inputs_are_refused_before_anything_is_written() {
    let dir = tempfile::tempdir().unwrap_or_else(|e| panic!("{e}"));
    let out = dir.path().join("bad");
    let mut args: Vec<&str> = vec!["dem", "pair"];
    args.extend(PAIR);
    args[7] = "-1e-16";
    args.extend(["--output", out.to_str().unwrap_or("")]);
    let o = cohesion(&args);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("volume_m3 = -1e-16"));
    assert!(!out.exists());
    let o = cohesion(
        &[
            &["dem", "pair"],
            &PAIR[..],
            &[
                "--output",
                out.to_str().unwrap_or(""),
                "--run",
                "--liggghts",
                "/no/such/liggghts",
            ],
        ]
        .concat(),
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("/no/such/liggghts"));
}

#[test]
fn the_engine_computes_the_soulie_law_to_round_off() {
    if !engine_available() {
        return;
    }
    let dir = tempfile::tempdir().unwrap_or_else(|e| panic!("{e}"));
    let out = dir.path().join("run");
    let o = cohesion(
        &[
            &["dem", "pair"],
            &PAIR[..],
            &[
                "--output",
                out.to_str().unwrap_or(""),
                "--run",
                "--points",
                "100",
            ],
        ]
        .concat(),
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(out.join("pair_vs_cohesion.csv")).unwrap_or_default();
    let mut rows = 0;
    for line in text.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let (engine, soulie): (f64, f64) = (
            f[1].parse().unwrap_or(f64::NAN),
            f[2].parse().unwrap_or(f64::NAN),
        );
        if engine != 0.0 && soulie != 0.0 {
            // The engine prints 15 significant digits.
            assert!(((engine - soulie) / soulie).abs() < 1e-13, "{line}");
            rows += 1;
        }
    }
    assert!(rows > 50, "{text}");
}
