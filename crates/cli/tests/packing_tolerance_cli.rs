//! `packing.tolerance`: the mixture model where its measured error meets the tolerance, a
//! simulated jammed packing of the scene's classes otherwise, cached by content.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

use std::process::{Command, Output};

/// A 1:1.5 mixture at 50 % fines (a 3000-sphere packing) with the given tolerance.
fn scene(dir: &std::path::Path, tolerance: f64) -> std::path::PathBuf {
    let path = dir.join(format!("scene_{tolerance}.toml"));
    std::fs::write(
        &path,
        format!(
            "[particles]\ndensity_kg_m3 = 2500\nhamaker_j = 6.5e-20\n\
             [[particles.classes]]\ndiameter_m = 60e-6\nmass_fraction = 0.5\n\
             [[particles.classes]]\ndiameter_m = 90e-6\nmass_fraction = 0.5\n\
             [binder]\nmass_fraction = 0.01\ndensity_kg_m3 = 950\nsurface_tension_n_m = 0.03\ncontact_angle_deg = 10\n\
             [packing]\nshear_layers = 3.3\ntolerance = {tolerance}\n\
             [stress]\nyield_locus_angle_deg = 30\n"
        ),
    )
    .unwrap();
    path
}

fn strength(scene: &std::path::Path, cache: &std::path::Path) -> (serde_json::Value, Output) {
    let o = Command::new(env!("CARGO_BIN_EXE_cohesion"))
        .args(["strength", scene.to_str().unwrap(), "--format", "json"])
        .env("COHESION_CACHE_DIR", cache)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    (serde_json::from_slice(&o.stdout).unwrap(), o)
}

fn used(v: &serde_json::Value) -> String {
    v["models_used"].to_string()
}

#[test]
fn a_loose_tolerance_keeps_the_model_and_a_tight_one_simulates_and_caches() {
    let dir = tempfile::tempdir().unwrap();
    let cache = dir.path().join("cache");
    // 1:1.5 at 50 % fines: the measured error is 0.0035-0.0092 around it.
    let (loose, _) = strength(&scene(dir.path(), 0.02), &cache);
    assert!(
        used(&loose).contains("meets it, no packing simulated"),
        "{}",
        used(&loose)
    );
    assert!(used(&loose).contains("shell-area-rattlers mixture model"));
    assert!(!cache.exists(), "nothing packed, nothing cached");

    let tight = scene(dir.path(), 0.001);
    let (first, _) = strength(&tight, &cache);
    let u = used(&first);
    assert!(u.contains("does not meet it, so a jammed packing"), "{u}");
    assert!(
        u.contains("3000 spheres, seed 1,") && u.contains(" s),"),
        "size and time: {u}"
    );
    assert!(
        u.contains("partial coordination numbers: measured in a simulated packing"),
        "{u}"
    );
    let files: Vec<_> = std::fs::read_dir(cache.join("packings")).unwrap().collect();
    assert_eq!(files.len(), 1);

    let (second, _) = strength(&tight, &cache);
    assert!(
        used(&second).contains("read from the cache"),
        "{}",
        used(&second)
    );
    assert_eq!(
        first["fc_pa"].as_f64(),
        second["fc_pa"].as_f64(),
        "the same packing"
    );
    assert_ne!(first["fc_pa"].as_f64(), loose["fc_pa"].as_f64());

    // A bad tolerance names the key and its range.
    let bad = scene(dir.path(), 1.5);
    let o = Command::new(env!("CARGO_BIN_EXE_cohesion"))
        .args(["strength", bad.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(
        e.contains("packing.tolerance") && e.contains("(0, 1)"),
        "{e}"
    );
}

#[test]
fn a_sweep_reuses_the_packing_of_its_scene() {
    let dir = tempfile::tempdir().unwrap();
    let cache = dir.path().join("cache");
    let s = scene(dir.path(), 0.001);
    let o = Command::new(env!("CARGO_BIN_EXE_cohesion"))
        .args([
            "sweep",
            s.to_str().unwrap(),
            "--vary",
            "binder.mass_fraction=0.005:0.02:4",
        ])
        .env("COHESION_CACHE_DIR", &cache)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let files: Vec<_> = std::fs::read_dir(cache.join("packings")).unwrap().collect();
    assert_eq!(files.len(), 1, "one packing for the four points");
}

/// With frictional contacts the tolerance's line says that its measured error (and any packing
/// it simulates) is frictionless jamming's, naming the friction's key; without, it does not.
#[test]
fn a_frictional_scene_is_told_what_the_tolerance_was_measured_against() {
    let dir = tempfile::tempdir().unwrap();
    let cache = dir.path().join("cache");
    let plain = scene(dir.path(), 0.02);
    let (v, _) = strength(&plain, &cache);
    assert!(!used(&v).contains("frictional contacts"), "{}", used(&v));
    let text = std::fs::read_to_string(&plain).unwrap().replace(
        "hamaker_j = 6.5e-20\n",
        "hamaker_j = 6.5e-20\nfriction_dry = 0.3\n",
    );
    let frictional = dir.path().join("frictional.toml");
    std::fs::write(&frictional, text).unwrap();
    let (v, _) = strength(&frictional, &cache);
    let u = used(&v);
    assert!(
        u.contains("meets it, no packing simulated (the measured error and the simulated packing are frictionless jamming's; with frictional contacts, particles.friction_dry = 0.3"),
        "{u}"
    );
    assert!(
        u.contains("shell-area-rattlers mixture model at mean coordination"),
        "{u}"
    );
}
