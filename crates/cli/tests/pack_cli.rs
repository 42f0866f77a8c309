//! `cohesion pack` end to end: files, determinism, errors, and the contacts of what it writes.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

mod common;

use common::{cohesion, text};

#[test]
fn pack_writes_a_jammed_packing_that_contacts_reads() {
    let dir = tempfile::tempdir().unwrap();
    let f1 = dir.path().join("one.txt");
    let f2 = dir.path().join("two.txt");
    for (f, threads) in [(&f1, "1"), (&f2, "2")] {
        let o = cohesion(&[
            "pack",
            "--n",
            "250",
            "--seed",
            "3",
            "--diameter",
            "1e-4",
            "--threads",
            threads,
            "--output",
            f.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", text(&o.stderr));
        assert!(text(&o.stderr).contains("packing fraction"));
    }
    let a = std::fs::read(&f1).unwrap();
    assert_eq!(a, std::fs::read(&f2).unwrap(), "same seed, same file");
    let o = cohesion(&["contacts", f1.to_str().unwrap(), "--format", "json"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: serde_json::Value = serde_json::from_str(&text(&o.stdout)).unwrap();
    assert_eq!(v["particles"], 250);
    let phi = v["packing_fraction"].as_f64().unwrap();
    assert!((0.62..0.66).contains(&phi), "{phi}");
    let z = v["mechanical_coordination"].as_f64().unwrap();
    assert!((5.9..6.5).contains(&z), "{z}");
}

#[test]
fn pack_takes_classes_from_flags_and_scenes() {
    let o = cohesion(&[
        "pack",
        "--n",
        "300",
        "--class",
        "45e-6:0.5",
        "--class",
        "130e-6:0.5",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    assert!(out.contains("# box 0.0 "));
    let radii: std::collections::BTreeSet<String> = out
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| l.split_whitespace().nth(3).unwrap().to_owned())
        .collect();
    assert_eq!(radii.len(), 2);
    let o = cohesion(&[
        "pack",
        "--n",
        "200",
        "--scene",
        "examples/bimodal_glass_beads.toml",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    // 200 spheres of a 45/130 µm mixture leave few coarse ones: said on stderr.
    assert!(
        text(&o.stderr).contains("statistically thin"),
        "{}",
        text(&o.stderr)
    );
}

#[test]
fn pack_refuses_bad_input_and_writes_nothing_on_failure() {
    for (args, needle) in [
        (
            vec!["pack", "--n", "1", "--diameter", "1e-4"],
            "number of spheres",
        ),
        (vec!["pack", "--n", "100"], "exactly one of"),
        (
            vec![
                "pack",
                "--n",
                "100",
                "--diameter",
                "1e-4",
                "--class",
                "1e-4:1",
            ],
            "exactly one of",
        ),
        (vec!["pack", "--n", "100", "--diameter", "-1"], "--diameter"),
        (
            vec![
                "pack",
                "--n",
                "100",
                "--diameter",
                "1e-4",
                "--pressure",
                "1",
            ],
            "target pressure",
        ),
        (
            vec!["pack", "--n", "100", "--diameter", "1e-4", "--threads", "0"],
            "--threads",
        ),
    ] {
        let o = cohesion(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", text(&o.stderr));
        assert!(
            text(&o.stderr).contains(needle),
            "{args:?}: {}",
            text(&o.stderr)
        );
    }
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("never.txt");
    let o = cohesion(&[
        "pack",
        "--n",
        "100",
        "--diameter",
        "1e-4",
        "--max-iterations",
        "10",
        "--output",
        f.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o.stderr));
    assert!(text(&o.stderr).contains("--max-iterations"));
    assert!(!f.exists());
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
}

/// `--check-stability` on a packing relaxed to a true minimum: positive definite; the virial
/// stress line is in the header and on stderr.
#[test]
fn pack_checks_mechanical_stability_and_reports_the_virial_stress() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("p.txt");
    let o = cohesion(&[
        "pack",
        "--n",
        "200",
        "--diameter",
        "20e-6",
        "--force-tolerance",
        "1e-6",
        "--check-stability",
        "--output",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let err = text(&o.stderr);
    assert!(
        err.contains("mechanically stable: the backbone's Hessian is positive definite"),
        "{err}"
    );
    let file = std::fs::read_to_string(&out).unwrap();
    assert!(
        file.contains("# virial stress (k/d_min): principal"),
        "{file}"
    );
    assert!(file.contains("# mechanically stable"), "{file}");
}

#[test]
fn a_lammps_data_file_round_trips_through_contacts() {
    let dir = tempfile::tempdir().unwrap();
    let (packing, data) = (dir.path().join("p.txt"), dir.path().join("p.data"));
    for (out, extra) in [
        (&packing, vec![]),
        (&data, vec!["--format", "lammps-data", "--density", "2500"]),
    ] {
        let mut args = vec![
            "pack", "--n", "300", "--seed", "5", "--class", "4e-5:0.5", "--class", "8e-5:0.5",
            "--output",
        ];
        args.push(out.to_str().unwrap());
        args.extend(extra);
        let o = cohesion(&args);
        assert!(o.status.success(), "{}", text(&o.stderr));
    }
    let written = std::fs::read_to_string(&data).unwrap();
    assert!(written.contains("300 atoms") && written.contains("Atoms # sphere"));
    let from_packing = cohesion(&["contacts", packing.to_str().unwrap(), "--format", "json"]);
    let from_data = cohesion(&[
        "contacts",
        data.to_str().unwrap(),
        "--format-in",
        "lammps-data",
        "--format",
        "json",
    ]);
    assert!(from_data.status.success(), "{}", text(&from_data.stderr));
    assert_eq!(text(&from_packing.stdout), text(&from_data.stdout));
    // A data file needs a density; a packing file takes none.
    let o = cohesion(&[
        "pack",
        "--n",
        "100",
        "--diameter",
        "1e-4",
        "--format",
        "lammps-data",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("needs --density"));
    for bad in ["0", "-2500", "nan"] {
        let o = cohesion(&[
            "pack",
            "--n",
            "100",
            "--diameter",
            "1e-4",
            "--format",
            "lammps-data",
            "--density",
            bad,
        ]);
        assert_eq!(o.status.code(), Some(2), "{bad}");
    }
}

#[test]
fn every_contact_of_a_packing_goes_through_force_capillary() {
    let dir = tempfile::tempdir().unwrap();
    let (packing, pairs) = (dir.path().join("p.txt"), dir.path().join("pairs.csv"));
    let o = cohesion(&[
        "pack",
        "--n",
        "250",
        "--seed",
        "6",
        "--diameter",
        "1e-4",
        "--output",
        packing.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let o = cohesion(&[
        "contacts",
        packing.to_str().unwrap(),
        "--format",
        "json",
        "--pairs",
        pairs.to_str().unwrap(),
        "--volume-m3",
        "1e-15",
        "--contact-angle-deg",
        "10",
        "--surface-tension-n-m",
        "0.03",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let stats: serde_json::Value = serde_json::from_str(&text(&o.stdout)).unwrap();
    let csv = std::fs::read_to_string(&pairs).unwrap();
    let rows: Vec<&str> = csv.lines().collect();
    assert_eq!(
        rows[0],
        "i,j,geometry,r1_m,r2_m,separation_m,volume_m3,contact_angle_deg,surface_tension_n_m"
    );
    assert_eq!(rows.len() - 1, stats["contacts"].as_u64().unwrap() as usize);
    let o = cohesion(&[
        "force",
        "capillary",
        "--input",
        pairs.to_str().unwrap(),
        "--model",
        "rabinovich",
        "--format",
        "csv",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    let lines: Vec<&str> = out.lines().collect();
    assert!(lines[0].starts_with("i,j,geometry,"), "{}", lines[0]);
    assert_eq!(lines.len(), rows.len());
    // The labels are echoed as they were read.
    for (a, b) in rows.iter().zip(&lines).skip(1).take(20) {
        let ij = |s: &str| s.split(',').take(2).collect::<Vec<_>>().join(",");
        assert_eq!(ij(a), ij(b));
    }
    // Without the bridge columns the file is geometry only; a bad label is named.
    let bad = dir.path().join("bad.csv");
    std::fs::write(
        &bad,
        "i,j,geometry,r1_m,r2_m,separation_m,volume_m3,contact_angle_deg,surface_tension_n_m\n-1,2,sphere-sphere,5e-5,5e-5,0,1e-15,10,0.03\n",
    )
    .unwrap();
    let o = cohesion(&["force", "capillary", "--input", bad.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("i = '-1'") && text(&o.stderr).contains("line 2"));
    let o = cohesion(&[
        "contacts",
        packing.to_str().unwrap(),
        "--pairs",
        pairs.to_str().unwrap(),
        "--volume-m3",
        "1e-15",
    ]);
    assert_eq!(
        o.status.code(),
        Some(2),
        "the three bridge flags go together"
    );
}

#[test]
fn every_frame_of_a_dump_or_the_one_asked_for() {
    let dir = tempfile::tempdir().unwrap();
    let frame = |t: u32, r: f64| {
        format!(
            "ITEM: TIMESTEP\n{t}\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n0 2\n0 2\n0 2\nITEM: ATOMS id type x y z radius\n1 1 0.25 0.5 0.5 {r}\n2 1 0.75 0.5 0.5 {r}\n"
        )
    };
    // Apart at the first frame, touching at the second.
    let dump = dir.path().join("run.dump");
    std::fs::write(&dump, frame(0, 0.2) + &frame(2000, 0.25)).unwrap();
    let d = dump.to_str().unwrap();
    let json = |extra: &[&str]| {
        let mut args = vec![
            "contacts",
            d,
            "--format-in",
            "lammps-dump",
            "--format",
            "json",
        ];
        args.extend(extra);
        let o = cohesion(&args);
        assert!(o.status.success(), "{extra:?}: {}", text(&o.stderr));
        serde_json::from_str::<serde_json::Value>(&text(&o.stdout)).unwrap()
    };
    assert_eq!(json(&[])["contacts"], 1);
    assert_eq!(json(&["--frame", "last"])["contacts"], 1);
    assert_eq!(json(&["--frame", "0"])["contacts"], 0);
    let all = json(&["--frame", "all"]);
    let frames = all["frames"].as_array().unwrap();
    assert_eq!(frames.len(), 2);
    assert_eq!(
        (frames[0]["timestep"].clone(), frames[1]["timestep"].clone()),
        (0.into(), 2000.into())
    );
    assert_eq!(
        (frames[0]["contacts"].clone(), frames[1]["contacts"].clone()),
        (0.into(), 1.into())
    );
    let o = cohesion(&[
        "contacts",
        d,
        "--format-in",
        "lammps-dump",
        "--frame",
        "all",
        "--format",
        "csv",
    ]);
    assert!(text(&o.stdout).starts_with("timestep,quantity,i,j,value\n0,particles,,,2\n"));
    for (args, expected) in [
        (vec!["--frame", "2"], "frame 2 asked for, the dump has 2"),
        (
            vec!["--frame", "first"],
            "expected a frame index from 0, last or all",
        ),
    ] {
        let mut all_args = vec!["contacts", d, "--format-in", "lammps-dump"];
        all_args.extend(args);
        let o = cohesion(&all_args);
        assert_eq!(o.status.code(), Some(2));
        assert!(text(&o.stderr).contains(expected), "{}", text(&o.stderr));
    }
}

/// `contacts` reports the backbone: a small sphere touching one sphere of a squeezed lattice
/// has a contact within the gap tolerance but no load-bearing one (JSON, CSV and text agree).
#[test]
fn contacts_reports_the_load_bearing_backbone_per_class() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("cage.txt");
    let mut body = String::from("# box 0 3.96 0 3.96 0 3.96 periodic\n");
    for i in 0..4 {
        for j in 0..4 {
            for k in 0..4 {
                let (x, y, z) = (0.99 * i as f64, 0.99 * j as f64, 0.99 * k as f64);
                body += &format!("{x} {y} {z} 0.5\n");
            }
        }
    }
    let c = (0.5 + 0.1 - 1e-3) / 3f64.sqrt();
    body += &format!("{c} {c} {c} 0.1\n");
    std::fs::write(&file, body).unwrap();
    let run = |format: &str| {
        let o = cohesion(&["contacts", file.to_str().unwrap(), "--format", format]);
        assert!(o.status.success(), "{}", text(&o.stderr));
        text(&o.stdout)
    };
    let v: serde_json::Value = serde_json::from_str(&run("json")).unwrap();
    assert_eq!(v["backbone_fractions"], serde_json::json!([0.0, 1.0]));
    assert_eq!(v["backbone_coordination"], serde_json::json!(6.0));
    assert_eq!(
        v["backbone_contact_fractions"]["1-1"],
        serde_json::json!(1.0)
    );
    assert_eq!(v["partial_coordination"][0][1], serde_json::json!(1.0));
    let csv = run("csv");
    let mut r = csv::Reader::from_reader(csv.as_bytes());
    let rows: Vec<csv::StringRecord> = r.records().map(|x| x.unwrap()).collect();
    assert!(
        rows.iter().any(|x| &x[0] == "backbone_fractions"
            && &x[1] == "0"
            && x[3].parse::<f64>() == Ok(0.0)),
        "{csv}"
    );
    assert!(run("text").contains("class 0: 0.0000 of its particles"));
}

/// A packing whose spheres touch without overlapping (a hard-sphere packing: a simple cubic
/// lattice) has contacts but no backbone; `contacts` says so on stderr instead of leaving zeros
/// unexplained, and says nothing for a jammed soft-sphere packing.
#[test]
fn contacts_explains_an_empty_backbone() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("lattice.txt");
    let mut body = String::from("# box 0 4 0 4 0 4 periodic\n");
    for i in 0..4 {
        for j in 0..4 {
            for k in 0..4 {
                body += &format!("{}.5 {}.5 {}.5 0.5\n", i, j, k);
            }
        }
    }
    std::fs::write(&file, body).unwrap();
    let o = cohesion(&["contacts", file.to_str().unwrap(), "--format", "json"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["mean_coordination"], serde_json::json!(6.0));
    assert_eq!(v["backbone_coordination"], serde_json::json!(0.0));
    assert!(
        text(&o.stderr).contains("the backbone is empty: 192 contacts"),
        "{}",
        text(&o.stderr)
    );
    let jammed = dir.path().join("jammed.txt");
    let o = cohesion(&[
        "pack",
        "--n",
        "200",
        "--diameter",
        "1e-4",
        "--seed",
        "2",
        "--output",
        jammed.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let o = cohesion(&["contacts", jammed.to_str().unwrap()]);
    assert!(o.status.success());
    assert!(
        !text(&o.stderr).contains("backbone is empty"),
        "{}",
        text(&o.stderr)
    );
}

/// A squeezed ring of spheres (each overlapping two others) carries load only with friction:
/// `contacts` finds no frictionless backbone (and says why, naming the 4 contacts it needs) and
/// the whole ring with `--backbone frictional` (2 contacts), in the text and JSON reports.
#[test]
fn contacts_takes_the_frictional_backbone_rule() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("ring.txt");
    let mut body = String::from("# box 0 3.96 0 10 0 10 periodic\n");
    for i in 0..4 {
        body += &format!("{} 5 5 0.5\n", 0.99 * f64::from(i));
    }
    std::fs::write(&file, body).unwrap();
    let json = |extra: &[&str]| {
        let mut args = vec!["contacts", file.to_str().unwrap(), "--format", "json"];
        args.extend(extra);
        let o = cohesion(&args);
        assert!(o.status.success(), "{}", text(&o.stderr));
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        (v, text(&o.stderr))
    };
    let (v, stderr) = json(&[]);
    assert_eq!(v["backbone_min_contacts"], 4);
    assert_eq!(v["backbone_fractions"], serde_json::json!([0.0]));
    assert!(stderr.contains("no sphere has 4 or more"), "{stderr}");
    let (v, stderr) = json(&["--backbone", "frictional"]);
    assert_eq!(v["backbone_min_contacts"], 2);
    assert_eq!(v["backbone_fractions"], serde_json::json!([1.0]));
    assert_eq!(v["backbone_coordination"], serde_json::json!(2.0));
    assert!(!stderr.contains("backbone is empty"), "{stderr}");
    let o = cohesion(&[
        "contacts",
        file.to_str().unwrap(),
        "--backbone",
        "frictional",
    ]);
    let out = text(&o.stdout);
    assert!(
        out.contains("backbone (2-core of the overlapping contacts, the frictional criterion)"),
        "{out}"
    );
    let o = cohesion(&["contacts", file.to_str().unwrap(), "--backbone", "sticky"]);
    assert!(!o.status.success());
    assert!(
        text(&o.stderr).contains("frictionless, frictional"),
        "{}",
        text(&o.stderr)
    );
}
