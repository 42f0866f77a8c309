//! Trust at the boundary (issue "no silently wrong answer"): every input column checked, negative
//! numbers reaching the range checks, clap's suggestions kept, every CSV output strict.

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

/// Runs and asserts exit 2 with every `needles` in stderr (a streamed batch may have printed
/// the rows before the bad one on stdout; `--output FILE` is written only on success).
fn refused(args: &[&str], stdin: Option<&str>, needles: &[&str]) {
    let o = cohesion(args, stdin);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {e}");
    for n in needles {
        assert!(e.contains(n), "{args:?}: {e:?} lacks {n:?}");
    }
}

#[test]
fn a_typo_in_a_batch_column_is_an_error_not_a_smooth_force() {
    // The typo used to be ignored: the smooth force came back, 13x too large, with exit 0.
    let input = "geometry,r1_m,hamaker_j,separation_m,roughnes_rms_m\n\
                 sphere-plane,25e-6,6.5e-20,0.3e-9,0.5e-9\n";
    refused(
        &["force", "vdw", "--input", "-", "--format", "csv"],
        Some(input),
        &[
            "line 1",
            "unknown column 'roughnes_rms_m'",
            "did you mean roughness_rms_m?",
            "accepted columns: geometry,",
        ],
    );
    let input = "geometry,r1_m,r2_m,volume_m3,contact_angle_deg,contact_angle2_deg,surface_tension_n_m,separation_m\n\
                 sphere-sphere,25e-6,25e-6,1e-18,10,40,0.03,0\n";
    refused(
        &["force", "capillary", "--input", "-"],
        Some(input),
        &["unknown column 'contact_angle2_deg'", "contact_angle_2_deg"],
    );
    // A column given twice (in two units) is refused too; the first no longer wins.
    let input =
        "geometry,r1_m,r1_um,hamaker_j,separation_m\nsphere-plane,25e-6,30,6.5e-20,0.3e-9\n";
    refused(
        &["force", "vdw", "--input", "-"],
        Some(input),
        &["column r1_m is given twice"],
    );
}

#[test]
fn unit_suffixes_follow_one_rule_in_every_batch() {
    let si = "geometry,r1_m,hamaker_j,separation_m\nsphere-plane,25e-6,6.5e-20,0.3e-9\n";
    let um = "Geometry,R1_um,hamaker_J,separation_m\nsphere-plane,25,6.5e-20,0.3e-9\n";
    let run = |input: &str| {
        let o = cohesion(
            &["force", "vdw", "--input", "-", "--format", "csv"],
            Some(input),
        );
        assert!(o.status.success(), "{}", stderr(&o));
        stdout(&o)
    };
    assert_eq!(run(si), run(um));
}

#[test]
fn line_numbers_are_right_after_comments_and_for_crlf_files() {
    let input = "# points by hand\r\ngeometry,r1_m,hamaker_j,separation_m\r\n\r\nsphere-plane,25e-6,6.5e-20,0.3e-9\r\n# next\r\nsphere-plane,x,6.5e-20,0.3e-9\r\n";
    refused(
        &["force", "vdw", "--input", "-"],
        Some(input),
        &["line 6", "r1_m = 'x'"],
    );
    // A header error names the header's own line, not line 1.
    refused(
        &["force", "vdw", "--input", "-"],
        Some("# comment\ngeometry,r1_m,separation_m\n"),
        &["line 2", "missing column hamaker_j", "required columns:"],
    );
}

#[test]
fn shear_test_and_fit_read_the_same_spelling_rule() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("loci.csv");
    // Without kind: the message lists every required column, not just "kind".
    std::fs::write(&f, "normal_stress_kPa,shear_stress_kPa\n2,1.6\n").unwrap();
    refused(
        &["shear-test", f.to_str().unwrap()],
        None,
        &[
            "missing column kind",
            "required columns: normal_stress_pa, shear_stress_pa, kind",
        ],
    );
    // fit perc takes f_c in kPa.
    let data = dir.path().join("fc.csv");
    std::fs::write(&data, "binder.mass_fraction,fc_kPa\n0.01,2.0\n0.02,2.6\n").unwrap();
    let o = cohesion(
        &["fit", "perc", data.to_str().unwrap(), "--format", "json"],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    std::fs::write(&data, "binder.mass_fractoin,fc_pa\n0.01,2000\n").unwrap();
    refused(
        &["fit", "perc", data.to_str().unwrap()],
        None,
        &[
            "unknown column 'binder.mass_fractoin'",
            "did you mean binder.mass_fraction?",
        ],
    );
}

#[test]
fn negative_numbers_in_any_notation_reach_the_range_checks() {
    // A negative Hamaker constant is valid (repulsion).
    let o = cohesion(
        &[
            "force",
            "vdw",
            "--geometry",
            "sphere-plane",
            "--r1-m",
            "25e-6",
            "--hamaker-j",
            "-6.5e-20",
            "--separation-m",
            "0.3e-9",
            "--format",
            "json",
        ],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert!(v["force_n"].as_f64().unwrap() < 0.0);
    refused(
        &[
            "force",
            "vdw",
            "--geometry",
            "sphere-plane",
            "--r1-m",
            "-1e-5",
            "--hamaker-j",
            "6.5e-20",
            "--separation-m",
            "0.3e-9",
        ],
        None,
        &["r1_m", "out of range"],
    );
    refused(
        &["mixture", "--class", "-45e-6:0.6", "--class", "130e-6:0.4"],
        None,
        &["--class -45e-6:0.6", "D > 0"],
    );
}

#[test]
fn clap_suggestions_and_possible_values_are_kept() {
    refused(
        &["strenght"],
        None,
        &["'strenght'", "similar subcommand", "'strength'"],
    );
    refused(
        &["strength", "--format", "yml"],
        None,
        &["'yml'", "possible values: text, json, csv"],
    );
    refused(
        &["force", "capillary", "--surface-tension", "0.07"],
        None,
        &["'--surface-tension-n-m'"],
    );
}

#[test]
fn vdw_output_names_its_form_roughness_and_quantity() {
    let point = |geometry: &str, extra: &[&str]| {
        let mut args = vec![
            "force",
            "vdw",
            "--geometry",
            geometry,
            "--r1-m",
            "25e-6",
            "--r2-m",
            "25e-6",
            "--hamaker-j",
            "6.5e-20",
            "--separation-m",
            "0.3e-9",
            "--format",
            "json",
        ];
        args.extend_from_slice(extra);
        let o = cohesion(&args, None);
        assert!(o.status.success(), "{}", stderr(&o));
        serde_json::from_str::<serde_json::Value>(&stdout(&o)).unwrap()
    };
    let smooth = point("sphere-plane", &[]);
    assert_eq!(smooth["form"], "full");
    let rough = point(
        "sphere-plane",
        &[
            "--roughness-rms-m",
            "0.5e-9",
            "--asperity-spacing-m",
            "100e-9",
        ],
    );
    assert_eq!(rough["form"], "rabinovich-rough");
    assert_eq!(rough["roughness_rms_m"], 0.5e-9);
    assert!(rough["force_n"].as_f64().unwrap() < smooth["force_n"].as_f64().unwrap() / 5.0);
    let plates = point("plate-plate", &[]);
    assert!(plates["pressure_pa"].as_f64().unwrap() > 0.0 && plates.get("force_n").is_none());
    assert!(plates["r1_m"].is_null(), "plates have no radius: {plates}");
    let cylinders = point("parallel-cylinders", &["--form", "derjaguin"]);
    assert!(cylinders["force_per_length_n_m"].as_f64().unwrap() > 0.0);
    assert!(cylinders.get("force_n").is_none());
}

/// Every cell of a CSV table, checked strictly: equal field counts, no JSON in a cell, counts and
/// indices written as integers.
fn assert_strict_csv(what: &str, text: &str) {
    let mut reader = csv::ReaderBuilder::new()
        .flexible(false)
        .from_reader(text.as_bytes());
    let header: Vec<String> = reader
        .headers()
        .unwrap_or_else(|e| panic!("{what}: {e}"))
        .iter()
        .map(str::to_owned)
        .collect();
    let integer_columns = ["points", "refused", "grid_index", "i", "j"];
    let mut rows = 0;
    for record in reader.records() {
        let record = record.unwrap_or_else(|e| panic!("{what}: not strict CSV: {e}\n{text}"));
        assert_eq!(record.len(), header.len(), "{what}");
        for (cell, column) in record.iter().zip(&header) {
            assert!(
                !cell.starts_with('{') && !cell.starts_with('['),
                "{what}: JSON in column {column}: {cell}"
            );
            if integer_columns.contains(&column.as_str()) && !cell.is_empty() {
                assert!(
                    cell.parse::<i64>().is_ok(),
                    "{what}: {column} = {cell} is not an integer"
                );
            }
        }
        rows += 1;
    }
    assert!(rows > 0, "{what}: no rows");
}

#[test]
fn every_commands_csv_output_is_strict() {
    let dir = tempfile::tempdir().unwrap();
    let path = |name: &str| dir.path().join(name).to_str().unwrap().to_owned();
    let pack = path("p.txt");
    let o = cohesion(
        &[
            "pack",
            "--n",
            "60",
            "--diameter",
            "50e-6",
            "--seed",
            "1",
            "--output",
            &pack,
        ],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let afm = path("afm.csv");
    std::fs::write(
        &afm,
        "separation_m,force_n\n0,2.1e-7\n2e-9,1.9e-7\n5e-9,1.6e-7\n1e-8,1.2e-7\n",
    )
    .unwrap();
    let fc = path("fc.csv");
    std::fs::write(&fc, "binder.mass_fraction,fc_pa\n0.01,2000\n0.02,2600\n").unwrap();
    let mut shards = Vec::new();
    for k in 1..=2 {
        let s = path(&format!("s{k}.csv"));
        let o = cohesion(
            &[
                "sweep",
                "--vary",
                "binder.mass_fraction=0.001:0.05:5:log",
                "--shard",
                &format!("{k}/2"),
                "--output",
                &s,
            ],
            None,
        );
        assert!(o.status.success(), "{}", stderr(&o));
        assert_strict_csv("sweep --shard", &std::fs::read_to_string(&s).unwrap());
        shards.push(s);
    }
    let commands: Vec<Vec<&str>> = vec![
        vec![
            "force",
            "capillary",
            "--geometry",
            "sphere-plane",
            "--r1-m",
            "10e-6",
            "--volume-m3",
            "1e-20",
            "--contact-angle-deg",
            "20",
            "--surface-tension-n-m",
            "0.072",
            "--separation-m",
            "5e-9",
        ],
        vec![
            "force",
            "vdw",
            "--geometry",
            "sphere-plane",
            "--r1-m",
            "25e-6",
            "--hamaker-j",
            "6.5e-20",
            "--separation-m",
            "0.3e-9",
        ],
        vec![
            "force",
            "viscous",
            "--geometry",
            "sphere-sphere",
            "--r1-m",
            "25e-6",
            "--r2-m",
            "25e-6",
            "--viscosity-pa-s",
            "5e-3",
            "--speed-m-s",
            "50e-6",
            "--separation-m",
            "1e-9",
        ],
        vec!["strength"],
        vec!["strength", "examples/bimodal_glass_beads.toml"],
        vec!["sweep", "--vary", "binder.mass_fraction=0.001:0.05:4:log"],
        vec!["merge", &shards[0], &shards[1]],
        vec![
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
            "rabinovich,willett",
        ],
        vec!["accuracy"],
        vec!["shear-test", "examples/shear_test_glass_beads.csv"],
        vec!["fit", "perc", &fc],
        vec![
            "fit",
            "afm",
            &afm,
            "--radius-m",
            "10e-6",
            "--contact-angle-deg",
            "10",
        ],
        vec!["contacts", &pack],
        vec!["mixture", "--class", "45e-6:0.6", "--class", "130e-6:0.4"],
    ];
    for mut args in commands {
        let what = args.join(" ");
        args.extend(["--format", "csv"]);
        if args[0] == "merge" {
            args.truncate(args.len() - 2);
        }
        let o = cohesion(&args, None);
        assert!(o.status.success(), "{what}: {}", stderr(&o));
        assert_strict_csv(&what, &stdout(&o));
    }
}

#[test]
fn unit_slips_are_warned_about_once_per_column_and_the_value_is_kept() {
    let o = cohesion(
        &[
            "force",
            "capillary",
            "--geometry",
            "sphere-plane",
            "--r1-m",
            "10",
            "--volume-m3",
            "1e-20",
            "--contact-angle-deg",
            "20",
            "--surface-tension-n-m",
            "72",
            "--separation-m",
            "5e-9",
            "--model",
            "rabinovich",
            "--format",
            "json",
        ],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.contains("r1_m = 10 m") && e.contains("did you mean 10e-6 m (µm)?"),
        "{e}"
    );
    assert!(e.contains("did you mean 72e-3 N/m (mN/m)?"), "{e}");
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["r1_m"], 10.0, "the value is kept, only named");
    // A batch names the first implausible row of a column, once.
    let mut input = "geometry,r1_m,hamaker_j,separation_m\n".to_owned();
    for _ in 0..50 {
        input.push_str("sphere-plane,25,6.5e-20,0.3e-9\n");
    }
    let o = cohesion(
        &["force", "vdw", "--input", "-", "--format", "csv"],
        Some(&input),
    );
    assert!(o.status.success());
    assert_eq!(
        stderr(&o).matches("r1_m = 25 m").count(),
        1,
        "{}",
        stderr(&o)
    );
    assert!(stderr(&o).contains("line 2"), "{}", stderr(&o));
}

#[test]
fn force_capillary_is_accurate_by_default_and_says_which_model() {
    let o = cohesion(
        &[
            "force",
            "capillary",
            "--geometry",
            "sphere-plane",
            "--r1-m",
            "10e-6",
            "--volume-m3",
            "1e-20",
            "--contact-angle-deg",
            "20",
            "--surface-tension-n-m",
            "0.072",
            "--separation-m",
            "5e-9",
            "--format",
            "json",
        ],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    // No closed form is within the default 1e-3 there: the interpolated exact solver answers
    // (its measured bound there is within 1e-4).
    assert_eq!(v["model"], "young-laplace-table");
}

#[test]
fn strength_flags_an_fc_above_sigma1_in_every_format() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("s.toml");
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/oiled_glass_beads.toml"
    ))
    .unwrap()
    .replace(
        "major_principal_stress_pa = 20000",
        "major_principal_stress_pa = 2000",
    );
    std::fs::write(&scene, text).unwrap();
    let s = scene.to_str().unwrap();
    let o = cohesion(&["strength", s], None);
    assert!(o.status.success());
    assert!(stdout(&o).contains("NOT A VALID RESULT") && stdout(&o).contains("Invalid:"));
    let o = cohesion(&["strength", s, "--format", "csv"], None);
    assert!(
        stdout(&o).contains(",invalid: f_c exceeds sigma1,false"),
        "{}",
        stdout(&o)
    );
    let o = cohesion(&["strength", s, "--format", "json"], None);
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert!(v["invalid"][0].as_str().unwrap().contains("exceeds sigma1"));
    // The default scene is valid.
    let o = cohesion(&["strength", "--format", "json"], None);
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["invalid"], serde_json::json!([]));
    assert!(v["fc_pa"].as_f64().unwrap() < 20000.0);
}

#[test]
fn sweeps_report_ffc_and_say_when_a_key_changes_nothing() {
    let o = cohesion(
        &["sweep", "--vary", "environment.relative_humidity=0.1:0.9:3"],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("--vary environment.relative_humidity: changes nothing")
            && stderr(&o).contains("binder"),
        "{}",
        stderr(&o)
    );
    let header = stdout(&o).lines().next().unwrap().to_owned();
    assert!(header.ends_with(",ffc,flowability,valid"), "{header}");
    // A varied sigma1 sets ffc per row.
    let o = cohesion(
        &[
            "sweep",
            "--vary",
            "stress.major_principal_stress_pa=1000:100000:3:log",
        ],
        None,
    );
    let rows: Vec<String> = stdout(&o).lines().skip(1).map(str::to_owned).collect();
    assert!(
        rows[0].ends_with(",invalid: f_c exceeds sigma1,false"),
        "{}",
        rows[0]
    );
    assert!(rows[2].ends_with(",true"), "{}", rows[2]);
}

#[test]
fn fit_perc_warns_about_a_fit_that_means_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let data = dir.path().join("fc.csv");
    std::fs::write(
        &data,
        "binder.mass_fraction,fc_kpa\n0.001,3\n0.005,1\n0.01,2.5\n0.02,1.2\n",
    )
    .unwrap();
    let o = cohesion(&["fit", "perc", data.to_str().unwrap()], None);
    assert!(o.status.success(), "{}", stderr(&o));
    let t = stdout(&o);
    assert!(t.contains("R² = -0.") && t.contains("< 0.5"), "{t}");
    assert!(t.contains("below one layer"), "{t}");
    let o = cohesion(
        &["fit", "perc", data.to_str().unwrap(), "--format", "json"],
        None,
    );
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert!(v["warnings"].as_array().unwrap().len() >= 2);
    assert!(stderr(&o).contains("warning"), "{}", stderr(&o));
}

#[test]
fn a_plot_path_that_cannot_be_written_is_named_as_plot() {
    let o = cohesion(
        &[
            "sweep",
            "--vary",
            "binder.mass_fraction=0.001:0.01:3",
            "--plot",
            "/nonexistent/x.svg",
        ],
        None,
    );
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("--plot /nonexistent/x.svg") && !stderr(&o).contains("--output"),
        "{}",
        stderr(&o)
    );
}

/// The texts of an SVG (tick labels, titles, legend).
fn svg_texts(path: &std::path::Path) -> Vec<String> {
    let svg = std::fs::read_to_string(path).unwrap();
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let body = t.split_once('>')?.1;
            Some(body.split_once("</text>")?.0.trim().to_owned())
        })
        .collect()
}

#[test]
fn plots_have_prefixed_units_decade_labels_and_every_series() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("fc.svg");
    let o = cohesion(
        &[
            "sweep",
            "--vary",
            "particles.diameter_m=10e-6:200e-6:25:log",
            "--plot-log-y",
            "--plot",
            svg.to_str().unwrap(),
        ],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let texts = svg_texts(&svg);
    assert!(
        texts
            .iter()
            .any(|t| t == "unconfined yield strength f_c (kPa)"),
        "{texts:?}"
    );
    assert!(
        texts.iter().any(|t| t == "particles.diameter (µm)"),
        "{texts:?}"
    );
    // No raw scientific tick labels, and the decade labels of the x axis each once.
    assert!(
        !texts.iter().any(|t| t.contains("e4") || t.contains("e-5")),
        "{texts:?}"
    );
    for label in ["10", "20", "50", "100", "200"] {
        assert!(texts.iter().any(|t| t == label), "{label}: {texts:?}");
    }
    // Shards merged and drawn: a two-key sweep keeps both end values of the outer key.
    let mut shards = Vec::new();
    for k in 1..=2 {
        let s = dir.path().join(format!("s{k}.csv"));
        let o = cohesion(
            &[
                "sweep",
                "--vary",
                "binder.mass_fraction=0.001:0.05:16:log",
                "--vary",
                "particles.diameter_m=10e-6:200e-6:5:log",
                "--shard",
                &format!("{k}/2"),
                "--output",
                s.to_str().unwrap(),
            ],
            None,
        );
        assert!(o.status.success(), "{}", stderr(&o));
        shards.push(s.to_str().unwrap().to_owned());
    }
    let merged = dir.path().join("m.svg");
    let o = cohesion(
        &[
            "merge",
            &shards[0],
            &shards[1],
            "--plot",
            merged.to_str().unwrap(),
        ],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let texts = svg_texts(&merged);
    let curves: Vec<&String> = texts
        .iter()
        .filter(|t| t.starts_with("binder.mass_fraction = "))
        .collect();
    assert_eq!(curves.len(), 10, "{texts:?}");
    assert!(
        curves[0].ends_with("= 0.001") && curves[9].ends_with("= 0.05"),
        "{curves:?}"
    );
    assert!(
        texts.iter().any(|t| t.contains("10 of 16 values")),
        "{texts:?}"
    );
}
