//! `cohesion dem deck` and `cohesion dem run`: the deck of a scene (always) and, with LIGGGHTS
//! installed, a small frictional cohesive packing end to end on 2 MPI ranks, and Ctrl-C.
//! `.ci/run` installs the engine and sets COHESION_REQUIRE_LIGGGHTS=1, so there a missing
//! engine fails instead of skipping.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

mod common;
use common::engine_available;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_cohesion");

fn cohesion(args: &[&str]) -> Output {
    Command::new(BIN)
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("cohesion did not start: {e}"))
}

fn example(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples")
        .join(name)
        .display()
        .to_string()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Writes a deck of `n` spheres of `scene` into a fresh directory.
fn deck(scene: &str, n: usize) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let o = cohesion(&[
        "dem",
        "deck",
        scene,
        "--n",
        &n.to_string(),
        "--output",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    (dir, out)
}

/// `dem run DIR --np 2 --format json EXTRA`, which must succeed: its report and its stderr.
fn run_json(dir: &Path, extra: &[&str]) -> (serde_json::Value, String) {
    let dir = dir.to_str().unwrap();
    let o = cohesion(
        &[
            &["dem", "run", dir, "--np", "2", "--format", "json"][..],
            extra,
        ]
        .concat(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    (serde_json::from_slice(&o.stdout).unwrap(), stderr(&o))
}

/// The value of `variable NAME equal VALUE` in the deck.
fn variable(deck: &str, name: &str) -> f64 {
    let prefix = format!("variable {name} equal ");
    let line = deck
        .lines()
        .find(|l| l.starts_with(&prefix))
        .unwrap_or_else(|| panic!("no variable {name}"));
    line[prefix.len()..]
        .split_whitespace()
        .next()
        .unwrap()
        .parse()
        .unwrap()
}

#[test]
fn the_deck_has_every_number_at_the_top_and_the_scene_liquid() {
    let (_d, out) = deck(&example("oiled_glass_beads.toml"), 2000);
    let text = std::fs::read_to_string(out.join("in.cohesion")).unwrap();
    let first_command = text
        .lines()
        .position(|l| l.starts_with("atom_style"))
        .unwrap();
    assert!(
        text.lines()
            .position(|l| l.starts_with("variable reach"))
            .unwrap()
            < first_command
    );
    // C rho_s / rho_l, 7 significant digits as the engine keeps it.
    let content = variable(&text, "content");
    assert_eq!(content, 2.631579e-2, "0.01 x 2500 / 950");
    // The per-type angle whose half product is the scene's 10 degrees.
    let angle = variable(&text, "angle").to_radians();
    assert!((0.5 * angle * angle - 10f64.to_radians()).abs() < 1e-14);
    assert_eq!(variable(&text, "friction"), 0.05, "binder.friction_wet");
    assert_eq!(
        variable(&text, "p_target"),
        2e4,
        "stress.major_principal_stress_pa"
    );
    assert_eq!(variable(&text, "n"), 2000.0);
    assert!(text.contains("cohesion easo/capillary/viscous"));
    assert!(
        text.contains("softened"),
        "the default modulus is said to be softened"
    );
    // The time step: 0.15 x the Rayleigh time of a 25 um sphere at E = 1e8 Pa, nu = 0.25.
    let g = 1e8 / 2.5;
    let rayleigh = std::f64::consts::PI * 25e-6 * (2500.0f64 / g).sqrt() / (0.1631 * 0.25 + 0.8766);
    assert!((variable(&text, "dt") / (0.15 * rayleigh) - 1.0).abs() < 1e-12);
    // The plan and the scene are there for `dem run`.
    let plan: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("deck.json")).unwrap()).unwrap();
    assert_eq!(plan["n"], 2000);
    assert_eq!(plan["settings"]["friction"]["from"], "binder.friction_wet");
    let again = cohesion(&[
        "strength",
        out.join("scene.toml").to_str().unwrap(),
        "--format",
        "json",
    ]);
    let original = cohesion(&[
        "strength",
        &example("oiled_glass_beads.toml"),
        "--format",
        "json",
    ]);
    assert!(again.status.success(), "{}", stderr(&again));
    let fc = |o: &Output| {
        serde_json::from_slice::<serde_json::Value>(&o.stdout).unwrap()["fc_pa"]
            .as_f64()
            .unwrap()
    };
    assert_eq!(fc(&again), fc(&original), "scene.toml is the scene");
}

#[test]
fn a_dry_scene_gets_no_bridges_and_says_so() {
    let (_d, out) = deck(&example("dry_glass_beads.toml"), 1000);
    let text = std::fs::read_to_string(out.join("in.cohesion")).unwrap();
    assert!(!text.contains("easo"), "{text}");
    assert!(text.contains("cohesion off: the scene is dry"));
    assert_eq!(variable(&text, "friction"), 0.2, "particles.friction_dry");
    assert_eq!(variable(&text, "p_target"), 5000.0);
}

#[test]
fn a_measured_size_distribution_becomes_inline_classes() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("psd.csv"),
        "diameter_um,mass_percent\n30,40\n60,60\n",
    )
    .unwrap();
    let scene = std::fs::read_to_string(example("oiled_glass_beads.toml"))
        .unwrap()
        .replace("diameter_m = 50e-6", "size_distribution_file = \"psd.csv\"");
    let scene_path = dir.path().join("scene.toml");
    std::fs::write(&scene_path, scene).unwrap();
    let (_d, out) = deck(scene_path.to_str().unwrap(), 3000);
    let text = std::fs::read_to_string(out.join("in.cohesion")).unwrap();
    assert!(text.contains("radius constant 1.5e-5"), "{text}");
    assert!(text.contains("radius constant 3e-5"), "{text}");
    assert!(text.contains("massbased"));
    assert!(
        text.contains(" class0 0.400000000 class1 0.600000000"),
        "{text}"
    );
    let own = std::fs::read_to_string(out.join("scene.toml")).unwrap();
    assert!(!own.contains("size_distribution_file"), "{own}");
    assert!(own.contains("[[particles.classes]]"), "{own}");
}

#[test]
fn bad_dem_keys_and_decks_are_refused_with_the_parameter_named() {
    let dir = tempfile::tempdir().unwrap();
    let base = std::fs::read_to_string(example("oiled_glass_beads.toml")).unwrap();
    let cases = [
        ("[dem]\nyoungs_modulus_pa = -1\n", "dem.youngs_modulus_pa"),
        ("[dem]\npoisson_ratio = 0.7\n", "dem.poisson_ratio"),
        ("[dem]\nrestitution = 0\n", "dem.restitution"),
        ("[dem]\nyoung = 1e8\n", "dem.young"),
        // Soft enough for overlaps of more than 10 % of the radius at 20 kPa.
        ("[dem]\nyoungs_modulus_pa = 1e4\n", "dem.youngs_modulus_pa"),
    ];
    for (k, (extra, named)) in cases.iter().enumerate() {
        let scene = dir.path().join(format!("s{k}.toml"));
        std::fs::write(&scene, format!("{base}\n{extra}")).unwrap();
        let out = dir.path().join(format!("out{k}"));
        let o = cohesion(&[
            "dem",
            "deck",
            scene.to_str().unwrap(),
            "--n",
            "1000",
            "--output",
            out.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(2), "{extra}: {}", stderr(&o));
        assert!(stderr(&o).contains(named), "{extra}: {}", stderr(&o));
        assert!(!out.exists(), "nothing written for {extra}");
    }
    // Too few spheres for a periodic box of several diameters.
    let o = cohesion(&[
        "dem",
        "deck",
        "--n",
        "20",
        "--output",
        dir.path().join("few").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("--n = 20"), "{}", stderr(&o));
}

#[test]
fn a_soft_modulus_is_a_warning_naming_the_overlap() {
    let dir = tempfile::tempdir().unwrap();
    let base = std::fs::read_to_string(example("oiled_glass_beads.toml")).unwrap();
    let scene = dir.path().join("soft.toml");
    std::fs::write(&scene, format!("{base}\n[dem]\nyoungs_modulus_pa = 1e7\n")).unwrap();
    let o = cohesion(&[
        "dem",
        "deck",
        scene.to_str().unwrap(),
        "--n",
        "1000",
        "--output",
        dir.path().join("o").to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("warning") && stderr(&o).contains("% of the radius"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn run_refuses_a_directory_without_a_deck_and_names_the_missing_engine() {
    let dir = tempfile::tempdir().unwrap();
    let o = cohesion(&["dem", "run", dir.path().to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("cohesion dem deck"), "{}", stderr(&o));
    let (_d, out) = deck(&example("oiled_glass_beads.toml"), 500);
    let o = Command::new(BIN)
        .args(["dem", "run", out.to_str().unwrap(), "--np", "2"])
        .env("PATH", dir.path())
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("apt-get install --no-install-recommends liggghts openmpi-bin"),
        "{}",
        stderr(&o)
    );
    let o = cohesion(&["dem", "run", out.to_str().unwrap(), "--np", "0"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--np = 0"), "{}", stderr(&o));
}

#[test]
fn a_cohesive_frictional_packing_on_two_ranks_gives_contacts_and_strength() {
    if !engine_available() {
        return;
    }
    let (_d, out) = deck(&example("oiled_glass_beads.toml"), 400);
    let (r, progress) = run_json(&out, &["--strength"]);
    assert!(
        progress.contains("engine: done"),
        "progress shows the deck's end: {progress}"
    );
    assert_eq!(r["np"], 2);
    assert_eq!(r["particles"], 400);
    let phi = r["packing_fraction"].as_f64().unwrap();
    let z = r["mean_coordination"].as_f64().unwrap();
    assert!((0.55..0.70).contains(&phi), "packing fraction {phi}");
    assert!((5.0..8.0).contains(&z), "mean coordination {z}");
    let p = r["engine_pressure_pa"].as_f64().unwrap();
    assert!((0.9 * 2e4..1.5 * 2e4).contains(&p), "pressure {p}");
    let fc = r["fc_pa"].as_f64().unwrap();
    assert!(fc.is_finite() && fc > 0.0, "{fc}");
    let used = r["strength"]["models_used"].to_string();
    assert!(used.contains("measured in dump.final"), "{used}");
    assert!(
        r["warnings"].as_array().unwrap().is_empty(),
        "{}",
        r["warnings"]
    );
    // The last frame, read by `contacts`, is the report's.
    let c = cohesion(&[
        "contacts",
        out.join("dump.final").to_str().unwrap(),
        "--format-in",
        "lammps-dump",
        "--format",
        "json",
    ]);
    let c: serde_json::Value = serde_json::from_slice(&c.stdout).unwrap();
    assert_eq!(c["mean_coordination"], r["mean_coordination"]);
    // The deck is frictional: the report's backbone is the frictional one (2-core), the same
    // as `contacts --backbone frictional` of its last frame.
    let frictional = cohesion(&[
        "contacts",
        out.join("dump.final").to_str().unwrap(),
        "--format-in",
        "lammps-dump",
        "--backbone",
        "frictional",
        "--format",
        "json",
    ]);
    let frictional: serde_json::Value = serde_json::from_slice(&frictional.stdout).unwrap();
    assert_eq!(r["contacts"], frictional);
    assert_eq!(r["contacts"]["backbone_min_contacts"], 2);
    assert!(out.join("dump.packing").is_file() && out.join("log.liggghts").is_file());
}

#[test]
fn ctrl_c_stops_the_engine_and_every_rank() {
    if !engine_available() {
        return;
    }
    let (_d, out) = deck(&example("oiled_glass_beads.toml"), 4000);
    let child = Command::new(BIN)
        .args(["dem", "run", out.to_str().unwrap(), "--np", "2"])
        .stderr(std::process::Stdio::piped())
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap();
    // Until the engine has inserted its spheres (it runs by then).
    let screen = out.join("screen.liggghts");
    let started = std::time::Instant::now();
    while !std::fs::read_to_string(&screen)
        .unwrap_or_default()
        .contains("cohesion-deck: inserted")
    {
        assert!(started.elapsed().as_secs() < 60, "the engine did not start");
        std::thread::sleep(std::time::Duration::from_millis(100));
    }
    nix::sys::signal::kill(
        nix::unistd::Pid::from_raw(i32::try_from(child.id()).unwrap()),
        nix::sys::signal::Signal::SIGINT,
    )
    .unwrap();
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(130), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("stopped by a signal at step"),
        "{}",
        stderr(&o)
    );
    assert!(!out.join("dump.final").exists());
    // No rank left running in this deck's directory.
    let ours: Vec<String> = std::fs::read_dir("/proc")
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| std::fs::read_link(e.path().join("cwd")).is_ok_and(|cwd| cwd == out))
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    assert!(
        ours.is_empty(),
        "processes still running in the deck's directory: {ours:?}"
    );
}

#[test]
fn frictionless_liggghts_packings_meet_cohesion_pack() {
    if !engine_available() {
        return;
    }
    // 2 kPa: mean Hertz overlap about 1.1e-3 of the diameter; pack at the same overlap.
    let (d, out) = deck(&example("frictionless_glass_beads.toml"), 500);
    let (r, _) = run_json(&out, &[]);
    let packed = d.path().join("pack.txt");
    let p = cohesion(&[
        "pack",
        "--n",
        "500",
        "--diameter",
        "50e-6",
        "--seed",
        "1",
        "--pressure",
        "1.5e-3",
        "--output",
        packed.to_str().unwrap(),
    ]);
    assert!(p.status.success(), "{}", stderr(&p));
    let c = cohesion(&["contacts", packed.to_str().unwrap(), "--format", "json"]);
    let c: serde_json::Value = serde_json::from_slice(&c.stdout).unwrap();
    let get = |v: &serde_json::Value, k: &str| v[k].as_f64().unwrap();
    let (phi_l, phi_p) = (get(&r, "packing_fraction"), get(&c, "packing_fraction"));
    let (z_l, z_p) = (get(&r, "mean_coordination"), get(&c, "mean_coordination"));
    assert!(
        (phi_l - phi_p).abs() < 0.01,
        "phi: LIGGGHTS {phi_l}, pack {phi_p}"
    );
    assert!((z_l - z_p).abs() < 0.3, "Z: LIGGGHTS {z_l}, pack {z_p}");
    // Without friction the report's backbone is the frictionless one (4-core).
    assert_eq!(r["contacts"]["backbone_min_contacts"], 4);
}

#[test]
fn small_spheres_get_a_box_the_engine_accepts() {
    // 1000 spheres of 20 um hold 4.2e-12 m3: at packing fraction 0.15 the box less a radius at
    // each face would be below the engine's smallest insertion region (1e-10 m3).
    let (_d, out) = deck(&example("dry_glass_beads.toml"), 1000);
    let text = std::fs::read_to_string(out.join("in.cohesion")).unwrap();
    let edge = variable(&text, "L");
    assert!((edge - 20e-6).powi(3) >= 1e-10, "edge {edge}");
    let plan: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("deck.json")).unwrap()).unwrap();
    assert!(plan["insertion_packing_fraction"].as_f64().unwrap() < 0.15);
    if !engine_available() {
        return;
    }
    let (r, _) = run_json(&out, &[]);
    let (phi, z) = (
        r["packing_fraction"].as_f64().unwrap(),
        r["mean_coordination"].as_f64().unwrap(),
    );
    // Friction 0.2 (particles.friction_dry): looser and fewer contacts than frictionless.
    assert!((0.55..0.64).contains(&phi), "{phi}");
    assert!((4.0..6.2).contains(&z), "{z}");
}
