//! Hardening (issue "the guarantees of docs/robustness.md under hostile input, concurrent use and
//! resource abuse"): one regression test per defect found, each failing on the code before it.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

mod common;

use common::{cohesion_with_input as cohesion, text};
use std::path::Path;
use std::process::{Command, Output};

fn stderr(o: &Output) -> String {
    text(&o.stderr)
}

fn refused(o: &Output, needles: &[&str]) {
    let e = stderr(o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    for n in needles {
        assert!(e.contains(n), "{e:?} lacks {n:?}");
    }
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

const HUGE_DUMP: &str = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1000000000000000000\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\nITEM: ATOMS id type x y z radius\n1 1 0.5 0.5 0.5 0.1\n";

#[test]
fn an_absurd_atom_count_is_an_error_not_a_panic_also_through_a_scene() {
    let dir = tempfile::tempdir().unwrap();
    let dump = dir.path().join("huge.dump");
    std::fs::write(&dump, HUGE_DUMP).unwrap();
    let o = cohesion(&["contacts", "--format-in", "lammps-dump", s(&dump)], None);
    refused(&o, &["line 9", "ends before its 1000000000000000000 atoms"]);
    let scene = dir.path().join("s.toml");
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/oiled_glass_beads.toml"
    ))
    .unwrap()
    .replace("[packing]", "[packing]\ncontacts_file = \"huge.dump\"");
    std::fs::write(&scene, text).unwrap();
    let o = cohesion(&["strength", s(&scene)], None);
    refused(&o, &["huge.dump", "line 9"]);
}

#[test]
fn output_to_special_files_writes_through_and_symlinks_are_followed_deliberately() {
    let dir = tempfile::tempdir().unwrap();
    // A FIFO is written through, not replaced.
    let fifo = dir.path().join("f");
    assert!(
        Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap()
            .success()
    );
    let reader = std::thread::spawn({
        let fifo = fifo.clone();
        move || std::fs::read_to_string(fifo).unwrap()
    });
    let o = cohesion(&["strength", "--format", "csv", "--output", s(&fifo)], None);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(reader.join().unwrap().starts_with("fc_pa,"));
    use std::os::unix::fs::FileTypeExt;
    assert!(
        std::fs::symlink_metadata(&fifo)
            .unwrap()
            .file_type()
            .is_fifo()
    );
    // A device node (where one can be made: root) stays a device.
    let node = dir.path().join("mynull");
    let made = Command::new("mknod")
        .args([s(&node), "c", "1", "3"])
        .status()
        .is_ok_and(|st| st.success());
    if made {
        let o = cohesion(&["strength", "--output", s(&node)], None);
        assert!(o.status.success(), "{}", stderr(&o));
        let kind = std::fs::symlink_metadata(&node).unwrap().file_type();
        assert!(kind.is_char_device(), "the node was replaced");
    }
    // A symlink: its target is replaced, the link stays.
    let target = dir.path().join("target.csv");
    std::fs::write(&target, "old\n").unwrap();
    let link = dir.path().join("link.csv");
    std::os::unix::fs::symlink(&target, &link).unwrap();
    let o = cohesion(&["strength", "--format", "csv", "--output", s(&link)], None);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert!(
        std::fs::read_to_string(&target)
            .unwrap()
            .starts_with("fc_pa,")
    );
    // A dangling link and a directory are refused.
    let dangling = dir.path().join("dangling.csv");
    std::os::unix::fs::symlink(dir.path().join("missing.csv"), &dangling).unwrap();
    refused(
        &cohesion(&["strength", "--output", s(&dangling)], None),
        &["does not exist"],
    );
    refused(
        &cohesion(&["strength", "--output", s(dir.path())], None),
        &["is a directory"],
    );
    // A long but valid name is not refused for its temporary file's sake.
    let long = dir.path().join(format!("{}.csv", "a".repeat(250)));
    let o = cohesion(&["strength", "--output", s(&long)], None);
    assert!(o.status.success(), "{}", stderr(&o));
}

const GRID: [&str; 4] = [
    "--vary",
    "packing.shear_layers=1:20:40",
    "--vary",
    "stress.yield_locus_angle_deg=10:40:50",
];

fn sweep(scene: Option<&str>, extra: &[&str]) -> Output {
    let mut args = vec!["sweep"];
    args.extend(scene);
    args.extend(GRID);
    args.extend(extra);
    cohesion(&args, None)
}

#[test]
fn resume_refuses_the_partial_file_of_another_scene() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("m.csv");
    let dry = "examples/dry_glass_beads.toml";
    let quartz = "examples/humid_quartz.toml";
    let o = sweep(
        Some(dry),
        &["--output", s(&out), "--interrupt-after-rows", "300"],
    );
    assert_eq!(o.status.code(), Some(130), "{}", stderr(&o));
    let o = sweep(Some(quartz), &["--output", s(&out), "--resume"]);
    refused(&o, &["another sweep"]);
    assert!(!out.exists());
    // The same scene resumes to the bytes of an uninterrupted run.
    let o = sweep(Some(dry), &["--output", s(&out), "--resume"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let full = dir.path().join("full.csv");
    assert!(sweep(Some(dry), &["--output", s(&full)]).status.success());
    assert_eq!(std::fs::read(&out).unwrap(), std::fs::read(&full).unwrap());
}

#[test]
fn a_second_sweep_on_the_same_output_is_refused_while_the_first_runs() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("big.csv");
    // A sweep long enough to be running when the second starts (10^6 points on one thread).
    let mut first = Command::new(env!("CARGO_BIN_EXE_cohesion"))
        .args([
            "sweep",
            "--vary",
            "packing.shear_layers=1:20:1000",
            "--vary",
            "stress.yield_locus_angle_deg=10:40:1000",
            "--threads",
            "1",
            "--output",
            s(&out),
        ])
        .current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let partial = dir.path().join("big.csv.partial");
    for _ in 0..200 {
        if partial.exists() {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    let o = cohesion(
        &[
            "sweep",
            "--vary",
            "packing.shear_layers=1:20:1000",
            "--vary",
            "stress.yield_locus_angle_deg=10:40:1000",
            "--output",
            s(&out),
        ],
        None,
    );
    let still_running = first.try_wait().unwrap().is_none();
    first.kill().ok();
    first.wait().unwrap();
    assert!(
        still_running,
        "the first sweep (seconds of work) ended before the second began"
    );
    refused(&o, &["another cohesion run is writing it"]);
}

#[test]
fn merge_refuses_truncated_missing_and_foreign_shards() {
    let dir = tempfile::tempdir().unwrap();
    let shard = |scene: Option<&str>, k: usize| {
        let f = dir
            .path()
            .join(format!("{}-{k}.csv", scene.map_or("default", |_| "dry")));
        let o = sweep(scene, &["--shard", &format!("{k}/3"), "--output", s(&f)]);
        assert!(o.status.success(), "{}", stderr(&o));
        f
    };
    let parts: Vec<_> = (1..=3).map(|k| shard(None, k)).collect();
    let merged = cohesion(&["merge", s(&parts[0]), s(&parts[1]), s(&parts[2])], None);
    assert!(merged.status.success(), "{}", stderr(&merged));
    let unsharded = sweep(None, &[]);
    assert_eq!(merged.stdout, unsharded.stdout);
    // The last shard cut by one row.
    let text = std::fs::read_to_string(&parts[2]).unwrap();
    let cut: Vec<&str> = text.lines().collect();
    let truncated = dir.path().join("cut.csv");
    std::fs::write(&truncated, cut[..cut.len() - 1].join("\n")).unwrap();
    let o = cohesion(&["merge", s(&parts[0]), s(&parts[1]), s(&truncated)], None);
    refused(&o, &["truncated"]);
    // A shard of another scene.
    let foreign = shard(Some("examples/dry_glass_beads.toml"), 3);
    let o = cohesion(&["merge", s(&parts[0]), s(&parts[1]), s(&foreign)], None);
    refused(&o, &["do not merge"]);
    // A shard given twice instead of another.
    let o = cohesion(&["merge", s(&parts[0]), s(&parts[1]), s(&parts[1])], None);
    refused(&o, &["shard 2/3 is given 2 times"]);
}

#[test]
fn a_planted_link_at_the_partial_file_is_refused_and_its_target_untouched() {
    let dir = tempfile::tempdir().unwrap();
    let victim = dir.path().join("victim.txt");
    std::fs::write(&victim, "precious\n").unwrap();
    let out = dir.path().join("o.csv");
    std::os::unix::fs::symlink(&victim, dir.path().join("o.csv.partial")).unwrap();
    let o = sweep(None, &["--output", s(&out)]);
    refused(&o, &["not a regular file"]);
    assert_eq!(std::fs::read_to_string(&victim).unwrap(), "precious\n");
}

#[test]
fn non_finite_results_and_inputs_are_errors_naming_the_input() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("s.toml");
    let base = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/oiled_glass_beads.toml"
    ))
    .unwrap();
    for (from, to, key) in [
        (
            "shear_layers = 3.3",
            "shear_layers = 1e300",
            "packing.shear_layers",
        ),
        (
            "coordination = 6",
            "coordination = 1e300",
            "packing.coordination",
        ),
        (
            "diameter_m = 50e-6",
            "diameter_m = 1e-300",
            "particles.diameter_m",
        ),
        (
            "mass_fraction = 0.01",
            "mass_fraction = 1e308",
            "binder.mass_fraction",
        ),
    ] {
        std::fs::write(&scene, base.replace(from, to)).unwrap();
        for format in ["csv", "json"] {
            let o = cohesion(&["strength", s(&scene), "--format", format], None);
            refused(&o, &[key]);
            assert!(o.stdout.is_empty(), "{}", text(&o.stdout));
        }
    }
    let o = cohesion(&["sweep", "--vary", "packing.shear_layers=1:1e308:3"], None);
    refused(&o, &["packing.shear_layers", "not a finite number"]);
    let fc = dir.path().join("fc.csv");
    std::fs::write(&fc, "binder.mass_fraction,fc_pa\n0.01,2000\n0.02,1e-155\n").unwrap();
    refused(
        &cohesion(&["fit", "perc", s(&fc)], None),
        &["not a finite number", "1e-155"],
    );
    // Ignored or infinite inputs are not echoed: refused.
    let point = [
        "force",
        "capillary",
        "--geometry",
        "sphere-plane",
        "--r1-m",
        "1e-5",
        "--volume-m3",
        "1e-20",
        "--contact-angle-deg",
        "20",
        "--surface-tension-n-m",
        "0.072",
        "--separation-m",
        "0",
    ];
    let mut nan = point.to_vec();
    nan.extend(["--r2-m", "NaN"]);
    refused(
        &cohesion(&nan, None),
        &["r2_m = 'NaN' is not a finite number"],
    );
    let input = "geometry,r1_m,r2_m,hamaker_j,separation_m\nsphere-sphere,1e-5,inf,6.5e-20,1e-9\n";
    refused(
        &cohesion(&["force", "vdw", "--input", "-"], Some(input)),
        &["line 2", "r2_m = 'inf'"],
    );
    // A subnormal radius is refused like 1e-300, not turned into a zero force.
    let mut tiny = point.to_vec();
    tiny[5] = "1e-310";
    refused(&cohesion(&tiny, None), &["r1_m = 1e-310", "not subnormal"]);
    // -0 is echoed as 0, not -0.0.
    let mut zero = point.to_vec();
    zero[13] = "-0";
    zero.extend(["--format", "csv"]);
    let o = cohesion(&zero, None);
    assert!(o.status.success());
    assert!(!text(&o.stdout).contains("-0.0"), "{}", text(&o.stdout));
}

#[test]
fn a_valid_bimodal_mixture_is_not_held_to_monosize_close_packing() {
    let o = cohesion(
        &[
            "mixture",
            "--class",
            "10e-6:0.3",
            "--class",
            "100e-6:0.7",
            "--format",
            "json",
        ],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&text(&o.stdout)).unwrap();
    assert!(v["packing_fraction"].as_f64().unwrap() > 0.7405);
    assert!(v["models"].to_string().contains("extrapolated"));
}

#[test]
fn limits_are_checked_before_allocating_and_name_the_limit() {
    let mut many = vec!["mixture".to_owned()];
    for i in 0..3000 {
        many.push("--class".into());
        many.push(format!("{}e-6:1", 10 + i));
    }
    let refs: Vec<&str> = many.iter().map(String::as_str).collect();
    refused(
        &cohesion(&refs, None),
        &["3000 size classes", "limit of 256"],
    );
    refused(
        &cohesion(
            &[
                "sweep",
                "--vary",
                "packing.shear_layers=1:20:10000000",
                "--vary",
                "stress.yield_locus_angle_deg=10:40:10000000",
            ],
            None,
        ),
        &["1e14 points", "limit of 1e9"],
    );
    refused(
        &cohesion(
            &["sweep", "--vary", "packing.shear_layers=1:20:100000000"],
            None,
        ),
        &["limit of one axis"],
    );
    refused(
        &cohesion(
            &[
                "sweep",
                "--vary",
                "packing.shear_layers=1:2:2",
                "--threads",
                "100000",
            ],
            None,
        ),
        &["--threads = 100000", "cores"],
    );
    // Endless input without line breaks: every reader stops at its line limit.
    let dir = tempfile::tempdir().unwrap();
    let zeros = dir.path().join("zeros");
    std::fs::write(&zeros, vec![b'0'; 3 << 20]).unwrap();
    let z = s(&zeros);
    refused(
        &cohesion(&["strength", "/dev/zero"], None),
        &["larger than 16 MiB"],
    );
    for args in [
        vec!["force", "vdw", "--input", z],
        vec!["shear-test", z],
        vec![
            "fit",
            "afm",
            z,
            "--radius-m",
            "1e-5",
            "--contact-angle-deg",
            "10",
        ],
        vec!["merge", z],
        vec!["contacts", z],
        vec!["contacts", "--format-in", "lammps-dump", z],
    ] {
        refused(&cohesion(&args, None), &["line 1", "longer than"]);
    }
}

#[test]
fn degenerate_packings_are_refused_at_once() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("onepoint.txt");
    let mut t = String::from("# box 0 1 0 1 0 1 periodic\n");
    for _ in 0..100_000 {
        t.push_str("0.5 0.5 0.5 0.01\n");
    }
    std::fs::write(&f, t).unwrap();
    refused(
        &cohesion(&["contacts", s(&f)], None),
        &["duplicate particle"],
    );
    // Spheres outside a walled box, and a second box header.
    std::fs::write(
        &f,
        "# box 0 1 0 1 0 1 walls\n0.5 0.5 0.5 0.1\n3 0.5 0.5 0.1\n",
    )
    .unwrap();
    refused(
        &cohesion(&["contacts", s(&f)], None),
        &["line 3", "outside the walled box"],
    );
    // A dump cut in its last frame's header.
    let cut = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\nITEM: ATOMS id type x y z radius\n1 1 0.5 0.5 0.5 0.1\nITEM: TIMESTEP\n5\n";
    std::fs::write(&f, cut).unwrap();
    refused(
        &cohesion(&["contacts", "--format-in", "lammps-dump", s(&f)], None),
        &["line 11", "cut short"],
    );
}

#[test]
fn small_slips_of_the_low_list() {
    // No CSV header on stdout before an error.
    let o = cohesion(
        &[
            "force",
            "vdw",
            "--geometry",
            "sphere-plane",
            "--r1-m",
            "1e-5",
            "--hamaker-j",
            "1e-19",
            "--separation-m",
            "-1",
            "--format",
            "csv",
        ],
        None,
    );
    refused(&o, &["separation_m = -1"]);
    assert!(o.stdout.is_empty(), "{}", text(&o.stdout));
    // Errors name the input, not internal quantities, with brief numbers.
    let o = cohesion(&["pack", "--diameter", "1e308", "--n", "10"], None);
    refused(&o, &["diameter_m = 1e308"]);
    assert!(!stderr(&o).contains("number fractions"), "{}", stderr(&o));
    let o = cohesion(
        &[
            "mixture",
            "--class",
            "45e-6:0.6",
            "--class",
            "130e-6:0.4",
            "--coordination",
            "1e308",
        ],
        None,
    );
    refused(&o, &["--coordination = 1e308"]);
    // --plot and --output on one path.
    let o = cohesion(
        &[
            "sweep",
            "--vary",
            "binder.mass_fraction=0.01:0.02:2",
            "--plot",
            "x.svg",
            "--output",
            "x.svg",
        ],
        None,
    );
    refused(&o, &["same file"]);
}

#[test]
fn endless_input_is_refused_under_a_memory_limit() {
    // /dev/zero never ends and has no line break: with 2 GB of address space, every reader
    // must stop at its line limit (exit 2), not grow until it aborts.
    let bin = env!("CARGO_BIN_EXE_cohesion");
    for args in [
        "force vdw --input /dev/zero",
        "force capillary --input /dev/zero",
        "shear-test /dev/zero",
        "contacts /dev/zero",
        "contacts --format-in lammps-dump /dev/zero",
        "strength /dev/zero",
    ] {
        let o = Command::new("sh")
            .arg("-c")
            .arg(format!("ulimit -v 2000000; exec {bin} {args}"))
            .current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(2), "{args}: {}", stderr(&o));
        assert!(
            stderr(&o).contains("longer than") || stderr(&o).contains("larger than"),
            "{args}: {}",
            stderr(&o)
        );
    }
}
