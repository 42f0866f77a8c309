//! `cohesion force ...` end to end: formats, batches, exit codes, atomic output.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

mod common;

use common::cohesion_with_input as cohesion;
use std::process::Output;

fn stdout(o: &Output) -> String {
    common::text(&o.stdout)
}

fn stderr(o: &Output) -> String {
    common::text(&o.stderr)
}

/// `force capillary` on a CSV batch from stdin, CSV out: the output lines (the run must succeed).
fn capillary_batch(input: &str) -> Vec<String> {
    let o = cohesion(
        &["force", "capillary", "--input", "-", "--format", "csv"],
        Some(input),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    stdout(&o).lines().map(str::to_owned).collect()
}

const POINT: &[&str] = &[
    "force",
    "capillary",
    "--geometry",
    "sphere-sphere",
    "--r1-m",
    "25e-6",
    "--r2-m",
    "25e-6",
    "--volume-m3",
    "1e-18",
    "--contact-angle-deg",
    "10",
    "--surface-tension-n-m",
    "0.03",
    "--separation-m",
    "0",
];

#[test]
fn single_capillary_point_as_json_has_the_contract_fields() {
    let mut args = POINT.to_vec();
    args.extend(["--format", "json"]);
    let o = cohesion(&args, None);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    for key in [
        "geometry",
        "r1_m",
        "r2_m",
        "volume_m3",
        "contact_angle_deg",
        "surface_tension_n_m",
        "separation_m",
        "force_n",
        "half_filling_angle_rad",
        "rupture_distance_m",
        "model",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    let f = v["force_n"].as_f64().unwrap();
    let derjaguin = 2.0 * std::f64::consts::PI * 25e-6 * 0.03 * 10f64.to_radians().cos();
    // The default (auto at 1e-3) is the interpolated exact solver here: just below the
    // Derjaguin limit.
    assert!(f > 0.9 * derjaguin && f < derjaguin, "{f}");
    assert_eq!(v["model"], "young-laplace-table");
}

#[test]
fn batch_csv_keeps_row_order_and_gives_zero_beyond_rupture() {
    let input = "geometry,r1_m,r2_m,volume_m3,contact_angle_deg,surface_tension_n_m,separation_m\n\
                 sphere-sphere,25e-6,25e-6,1e-18,10,0.03,0\n\
                 sphere-plane,25e-6,,1e-18,10,0.03,1e-7\n\
                 sphere-sphere,25e-6,5e-6,1e-18,10,0.03,1e-3\n";
    let lines = capillary_batch(input);
    assert_eq!(
        lines[0],
        "geometry,r1_m,r2_m,volume_m3,contact_angle_deg,surface_tension_n_m,separation_m,force_n,half_filling_angle_rad,rupture_distance_m,model"
    );
    assert_eq!(lines.len(), 4);
    assert!(lines[1].starts_with("sphere-sphere,"));
    assert!(lines[2].starts_with("sphere-plane,"));
    let last: Vec<&str> = lines[3].split(',').collect();
    assert_eq!(last[7].parse::<f64>().unwrap(), 0.0, "beyond rupture");
}

#[test]
fn bad_row_exits_2_naming_line_and_parameter() {
    let input = "geometry,r1_m,r2_m,volume_m3,contact_angle_deg,surface_tension_n_m,separation_m\n\
                 sphere-sphere,25e-6,25e-6,1e-18,10,0.03,0\n\
                 sphere-sphere,25e-6,25e-6,1e-18,195,0.03,0\n";
    let o = cohesion(
        &["force", "capillary", "--input", "-", "--format", "csv"],
        Some(input),
    );
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert_eq!(e.lines().count(), 1, "{e}");
    assert!(
        e.contains("line 3") && e.contains("contact_angle_deg") && e.contains("[0, 180]"),
        "{e}"
    );

    let o = cohesion(
        &["force", "capillary", "--input", "-"],
        Some("geometry,r1_m\nsphere-plane,1e-6\n"),
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("missing column"), "{}", stderr(&o));

    let o = cohesion(
        &[
            "force",
            "vdw",
            "--geometry",
            "sphere-plane",
            "--r1-m",
            "1e-6",
            "--hamaker-j",
            "1e-19",
            "--separation-m",
            "nan",
        ],
        None,
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("separation_m"), "{}", stderr(&o));

    let mut negative = POINT.to_vec();
    negative[5] = "-1";
    let o = cohesion(&negative, None);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("r1_m = -1 is out of range"),
        "{}",
        stderr(&o)
    );

    // A flag clap refuses keeps clap's explanation (here the usage line), still exit 2.
    let o = cohesion(&["force", "capillary", "--nonsense"], None);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).starts_with("cohesion: unexpected argument '--nonsense'")
            && stderr(&o).contains("Usage: cohesion force capillary"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn missing_input_file_is_an_io_failure() {
    let o = cohesion(
        &["force", "capillary", "--input", "/nonexistent/points.csv"],
        None,
    );
    assert_eq!(o.status.code(), Some(1));
}

#[test]
fn output_file_is_written_atomically() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("out.csv");
    std::fs::write(&path, "old contents\n").unwrap();
    // A failing run leaves the old file untouched and no temporary behind.
    let bad = "geometry,r1_m,r2_m,volume_m3,contact_angle_deg,surface_tension_n_m,separation_m\n\
               sphere-sphere,25e-6,25e-6,1e-18,10,0.03,0\n\
               sphere-sphere,-1,25e-6,1e-18,10,0.03,0\n";
    let p = path.to_str().unwrap();
    let o = cohesion(
        &[
            "force",
            "capillary",
            "--input",
            "-",
            "--format",
            "csv",
            "--output",
            p,
        ],
        Some(bad),
    );
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(std::fs::read_to_string(&path).unwrap(), "old contents\n");
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    // A good run replaces it.
    let mut args = POINT.to_vec();
    args.extend(["--format", "csv", "--output", p]);
    let o = cohesion(&args, None);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        std::fs::read_to_string(&path)
            .unwrap()
            .starts_with("geometry,")
    );
    assert!(stdout(&o).is_empty());
}

#[test]
fn vdw_and_viscous_points() {
    let o = cohesion(
        &[
            "force",
            "vdw",
            "--geometry",
            "sphere-sphere",
            "--r1-m",
            "5e-6",
            "--r2-m",
            "5e-6",
            "--hamaker-j",
            "1e-19",
            "--separation-m",
            "400e-9",
            "--format",
            "json",
        ],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let full: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let o = cohesion(
        &[
            "force",
            "vdw",
            "--geometry",
            "sphere-sphere",
            "--r1-m",
            "5e-6",
            "--r2-m",
            "5e-6",
            "--hamaker-j",
            "1e-19",
            "--separation-m",
            "400e-9",
            "--form",
            "derjaguin",
            "--format",
            "json",
        ],
        None,
    );
    let derj: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let ratio = full["force_n"].as_f64().unwrap() / derj["force_n"].as_f64().unwrap();
    assert!((ratio - 0.854).abs() < 5e-4, "{ratio}");
    assert!(full["energy_j"].as_f64().unwrap() < 0.0);

    let input = "geometry,r1_m,r2_m,viscosity_pa_s,speed_m_s,separation_m\nsphere-plane,25e-6,,5e-3,50e-6,1e-9\nsphere-sphere,25e-6,25e-6,5e-3,-50e-6,1e-9\n";
    let o = cohesion(
        &["force", "viscous", "--input", "-", "--format", "json"],
        Some(input),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let rows: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let rows = rows.as_array().unwrap();
    assert_eq!(rows.len(), 2);
    let sp = rows[0]["force_n"].as_f64().unwrap();
    let ss = rows[1]["force_n"].as_f64().unwrap();
    assert!(sp > 0.0 && ss < 0.0);
    assert!((sp / -ss - 4.0).abs() < 1e-12, "R_eff^2 ratio");
}

#[test]
fn unknown_and_unimplemented_models_are_input_errors() {
    let mut args = POINT.to_vec();
    args.extend(["--model", "bogus"]);
    let o = cohesion(&args, None);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("rabinovich"), "{}", stderr(&o));
    let mut args = POINT.to_vec();
    args.extend(["--model", "laplace-constant-volume", "--format", "csv"]);
    let o = cohesion(&args, None);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("laplace-constant-volume"));
}

#[test]
fn accuracy_report_and_exact_model() {
    let o = cohesion(&["accuracy", "--format", "json"], None);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["grid"]["families"], 144);
    assert!(v["grid"]["exact_failures"].as_u64().unwrap() < 15);
    let rows = v["rows"].as_array().unwrap();
    let willett_mid = rows
        .iter()
        .find(|r| r["model"] == "willett" && r["regime"] == "mid-range")
        .unwrap();
    assert!(willett_mid["median_relative_error"].as_f64().unwrap() < 0.05);
    let mut args = POINT.to_vec();
    args.extend(["--model", "young-laplace", "--format", "json"]);
    let o = cohesion(&args, None);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["model"], "young-laplace");
    let mut args = POINT.to_vec();
    args.extend(["--model", "willett"]);
    args[9] = "1e-25"; // V/R*^3 = 6.4e-11: outside Willett's fit, refused with a reason
    let o = cohesion(&args, None);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("fitted only"), "{}", stderr(&o));
}

#[test]
fn profiles_of_capillary_and_vdw_forces() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("p.svg");
    let o = cohesion(
        &[
            "profile",
            "capillary",
            "--geometry",
            "sphere-plane",
            "--r1-m",
            "10e-6",
            "--volume-m3",
            "1e-19",
            "--contact-angle-deg",
            "20",
            "--surface-tension-n-m",
            "0.072",
            "--model",
            "rabinovich,young-laplace",
            "--points",
            "21",
            "--plot",
            svg.to_str().unwrap(),
        ],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 22);
    assert!(lines[0].starts_with(
        "separation_m,force_n_rabinovich,force_per_radius_mn_m_rabinovich,force_n_young-laplace"
    ));
    let last: Vec<f64> = lines[21].split(',').map(|v| v.parse().unwrap()).collect();
    assert_eq!(
        last[3], 0.0,
        "beyond the exact rupture (the range ends at 1.05 x the largest)"
    );
    let first: Vec<f64> = lines[1].split(',').map(|v| v.parse().unwrap()).collect();
    // force / R* at contact is close to 2πγ cosθ = 425 mN/m for a small bridge
    assert!(
        (first[4] / (2.0 * std::f64::consts::PI * 72.0 * 20f64.to_radians().cos()) - 1.0).abs()
            < 0.1,
        "{}",
        first[4]
    );
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
    let o = cohesion(
        &[
            "profile",
            "vdw",
            "--geometry",
            "sphere-sphere",
            "--r1-m",
            "5e-6",
            "--r2-m",
            "5e-6",
            "--hamaker-j",
            "1e-19",
            "--points",
            "5",
            "--format",
            "json",
        ],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v.as_array().unwrap().len(), 5);
    assert!(v[0]["force_n_full"].as_f64().unwrap() < v[0]["force_n_derjaguin"].as_f64().unwrap());
}

/// A family whose trace is refused (R₂/R₁ = 2, V/R₁³ = 1e-3, 79°) still has an exact profile:
/// the seeded solver serves every gap, and the force falls to 0 beyond the located rupture.
#[test]
fn an_exact_profile_where_the_trace_is_refused_comes_from_the_seed_table() {
    let o = cohesion(
        &[
            "profile",
            "capillary",
            "--geometry",
            "sphere-sphere",
            "--r1-m",
            "1e-5",
            "--r2-m",
            "2e-5",
            "--volume-m3",
            "1e-18",
            "--contact-angle-deg",
            "79",
            "--surface-tension-n-m",
            "0.072",
            "--model",
            "young-laplace",
            "--points",
            "22",
        ],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    let forces: Vec<f64> = out
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(1).unwrap().parse().unwrap())
        .collect();
    assert_eq!(forces.len(), 22);
    // The range ends at 1.05 x the rupture distance: the last point is beyond it.
    assert_eq!(forces[21], 0.0);
    assert!(
        forces[..20].windows(2).all(|p| p[0] > p[1] && p[1] > 0.0),
        "{forces:?}"
    );
}

#[test]
fn a_contact_angle_per_solid_from_a_flag_or_a_column_goes_to_the_exact_solver() {
    let input = "geometry,r1_m,r2_m,volume_m3,contact_angle_deg,contact_angle_2_deg,surface_tension_n_m,separation_m\n\
                 sphere-plane,1e-5,,1e-18,20,60,0.03,1e-7\n\
                 sphere-plane,1e-5,,1e-18,20,,0.03,1e-7\n";
    let lines = capillary_batch(input);
    // The optional input column is echoed in its place.
    assert_eq!(
        lines[0],
        "geometry,r1_m,r2_m,volume_m3,contact_angle_deg,contact_angle_2_deg,surface_tension_n_m,separation_m,force_n,half_filling_angle_rad,rupture_distance_m,model"
    );
    let two: Vec<&str> = lines[1].split(',').collect();
    let one: Vec<&str> = lines[2].split(',').collect();
    // auto: the exact solver for two angles (neither a closed form nor the table takes them),
    // and for one angle at the default tolerance 1e-3, which no closed form meets here, the
    // interpolated exact solver.
    assert_eq!((two[5], two[11]), ("60.0", "young-laplace"));
    assert_eq!((one[5], one[11]), ("", "young-laplace-table"));
    // The flag gives the same point.
    let flag = cohesion(
        &[
            "force",
            "capillary",
            "--geometry",
            "sphere-plane",
            "--r1-m",
            "1e-5",
            "--volume-m3",
            "1e-18",
            "--contact-angle-deg",
            "20",
            "--contact-angle-2-deg",
            "60",
            "--surface-tension-n-m",
            "0.03",
            "--separation-m",
            "1e-7",
            "--format",
            "csv",
        ],
        None,
    );
    assert!(flag.status.success(), "{}", stderr(&flag));
    assert_eq!(stdout(&flag).lines().nth(1), Some(lines[1].as_str()));
    // A closed form refuses, naming both angles; an angle out of range names the column.
    let closed = cohesion(
        &["force", "capillary", "--input", "-", "--model", "willett"],
        Some(input),
    );
    assert_eq!(closed.status.code(), Some(2));
    assert!(
        stderr(&closed).contains("20° and 60°"),
        "{}",
        stderr(&closed)
    );
    let bad = cohesion(
        &["force", "capillary", "--input", "-"],
        Some(&input.replace(",60,", ",200,")),
    );
    assert_eq!(bad.status.code(), Some(2));
    assert!(
        stderr(&bad).contains("contact_angle_2_deg = 200") && stderr(&bad).contains("line 2"),
        "{}",
        stderr(&bad)
    );
}

/// A batch longer than one chunk, evaluated on 1, 2 and 3 threads: the same bytes out, the same
/// warnings (each naming the first implausible line of its column), and a bad row's error is
/// the first in input order even when a later row of its chunk fails too.
#[test]
fn batches_do_not_depend_on_the_thread_count() {
    let mut input = String::from(
        "geometry,r1_m,r2_m,volume_m3,contact_angle_deg,surface_tension_n_m,separation_m\n",
    );
    for k in 0..5000 {
        let (geometry, r2) = if k % 3 == 0 {
            ("sphere-plane", String::new())
        } else {
            ("sphere-sphere", format!("{}e-6", 10 + k % 7))
        };
        let r1 = if k == 4500 { "10" } else { "10e-6" };
        let volume = 1e-21 * f64::from(1 + k % 97);
        let theta = f64::from(k % 80);
        let gap = 1e-9 * f64::from(k % 113);
        input.push_str(&format!(
            "{geometry},{r1},{r2},{volume:e},{theta},0.072,{gap:e}\n"
        ));
    }
    let run = |threads: &str, text: &str| {
        cohesion(
            &[
                "force",
                "capillary",
                "--input",
                "-",
                "--format",
                "csv",
                "--threads",
                threads,
            ],
            Some(text),
        )
    };
    let one = run("1", &input);
    assert!(one.status.success(), "{}", stderr(&one));
    assert_eq!(stdout(&one).lines().count(), 5001);
    assert!(
        stderr(&one).contains("line 4502: r1_m = 10 m"),
        "{}",
        stderr(&one)
    );
    for threads in ["2", "3"] {
        let other = run(threads, &input);
        assert_eq!(other.stdout, one.stdout, "--threads {threads}");
        assert_eq!(other.stderr, one.stderr, "--threads {threads}");
    }
    // Two bad rows in one chunk: the earlier one is named, whatever the threads.
    let mut lines: Vec<&str> = input.lines().collect();
    lines[3001] = "sphere-plane,10e-6,,1e-20,20,0.072,-1e-9";
    lines[3500] = "sphere-plane,10e-6,,-1e-20,20,0.072,1e-9";
    let bad = lines.join("\n") + "\n";
    let first = run("1", &bad);
    assert_eq!(first.status.code(), Some(2));
    assert!(stderr(&first).contains("line 3002"), "{}", stderr(&first));
    assert!(!stderr(&first).contains("line 3501"), "{}", stderr(&first));
    // Standard output streams (buffered) rows before the error, the same ones for any thread
    // count (a file --output is not written at all).
    assert!(stdout(&first).lines().count() <= 3001);
    let other = run("2", &bad);
    assert_eq!((other.stdout, other.stderr), (first.stdout, first.stderr));
    // A malformed record in the second chunk (read ahead while the first is evaluated): the
    // first chunk's rows, then its error, the same for any thread count; an --output file is
    // not written.
    let mut lines: Vec<&str> = input.lines().collect();
    lines[4200] = "sphere-plane,10e-6,,1e-20,20,0.072";
    let ragged = lines.join("\n") + "\n";
    let first = run("1", &ragged);
    assert_eq!(first.status.code(), Some(2));
    assert!(
        stderr(&first).contains("line 4201: 6 fields where the header has 7"),
        "{}",
        stderr(&first)
    );
    let other = run("2", &ragged);
    assert_eq!((other.stdout, other.stderr), (first.stdout, first.stderr));
    let dir = tempfile::tempdir().unwrap();
    let (input_path, output_path) = (dir.path().join("in.csv"), dir.path().join("out.csv"));
    std::fs::write(&input_path, &ragged).unwrap();
    let to_file = cohesion(
        &[
            "force",
            "capillary",
            "--input",
            input_path.to_str().unwrap(),
            "--format",
            "csv",
            "--output",
            output_path.to_str().unwrap(),
        ],
        None,
    );
    assert_eq!(to_file.status.code(), Some(2));
    assert!(!output_path.exists());
    // (No input to write: the command refuses the flag before it reads.)
    let zero = run("0", "");
    assert_eq!(zero.status.code(), Some(2));
    assert!(stderr(&zero).contains("--threads = 0"), "{}", stderr(&zero));
}

/// `--model young-laplace-table` names the model that answered each row: the table where it
/// serves, the exact solver (with its bits) where the table declines.
#[test]
fn the_table_says_when_the_exact_solver_answered() {
    let input = "geometry,r1_m,r2_m,volume_m3,contact_angle_deg,surface_tension_n_m,separation_m\n\
                 sphere-plane,1e-5,,1e-19,15,0.072,2e-8\n\
                 sphere-plane,1e-5,,1e-19,85,0.072,2e-8\n";
    let run = |model: &str| {
        let o = cohesion(
            &[
                "force",
                "capillary",
                "--input",
                "-",
                "--format",
                "csv",
                "--model",
                model,
            ],
            Some(input),
        );
        assert!(o.status.success(), "{}", stderr(&o));
        stdout(&o).lines().map(str::to_owned).collect::<Vec<_>>()
    };
    let table = run("young-laplace-table");
    let exact = run("young-laplace");
    assert!(table[1].ends_with(",young-laplace-table"), "{}", table[1]);
    assert_eq!(table[2], exact[2]);
    assert!(table[2].ends_with(",young-laplace"), "{}", table[2]);
}
