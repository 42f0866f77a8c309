//! `force ... --input --on-error record`: a row that cannot be evaluated is written with its
//! error and the batch goes on; `stop` (the default) ends the batch at it.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

mod common;

use common::{cohesion_with_input as cohesion, text};

const HEADER: &str =
    "i,j,geometry,r1_m,r2_m,volume_m3,contact_angle_deg,surface_tension_n_m,separation_m\n";

/// Three good rows around a negative volume, a typo in a number and an unknown geometry.
fn batch() -> String {
    format!(
        "{HEADER}\
         0,1,sphere-sphere,1e-5,1e-5,1e-19,20,0.072,1e-8\n\
         0,2,sphere-sphere,1e-5,1e-5,-1e-19,20,0.072,1e-8\n\
         1,2,sphere-plane,1e-5,,1e-19,20,0.072,2e-8\n\
         1,3,sphere-sphere,1e-5,1e-5,1e-19,2O,0.072,1e-8\n\
         2,3,sphere-cube,1e-5,1e-5,1e-19,20,0.072,1e-8\n\
         3,4,sphere-sphere,2e-5,1e-5,1e-19,40,0.072,0\n"
    )
}

fn records(csv_text: &str) -> Vec<csv::StringRecord> {
    csv::Reader::from_reader(csv_text.as_bytes())
        .records()
        .map(|r| r.unwrap())
        .collect()
}

#[test]
fn recorded_errors_keep_every_row_in_order_with_its_error() {
    let args = [
        "force",
        "capillary",
        "--model",
        "rabinovich",
        "--input",
        "-",
        "--format",
        "csv",
        "--on-error",
        "record",
    ];
    let o = cohesion(&args, Some(&batch()));
    assert!(o.status.success(), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    let header = csv::Reader::from_reader(out.as_bytes())
        .headers()
        .unwrap()
        .clone();
    assert_eq!(header.get(header.len() - 1), Some("error"));
    let force = header.iter().position(|c| c == "force_n").unwrap();
    let rows = records(&out);
    assert_eq!(rows.len(), 6, "one output row per input row");
    let error = |k: usize| rows[k].get(header.len() - 1).unwrap().to_string();
    for good in [0, 2, 5] {
        assert_eq!(error(good), "", "row {good}");
        assert!(rows[good][force].parse::<f64>().unwrap() > 0.0);
    }
    // Each bad row: its labels and input echoed, no result, the error naming line and value.
    for (bad, line, what) in [(1, 3, "volume"), (3, 5, "2O"), (4, 6, "sphere-cube")] {
        assert_eq!(rows[bad][force].to_string(), "", "row {bad}");
        let e = error(bad);
        assert!(e.contains(&format!("line {line}")), "{e}");
        assert!(e.contains(what), "{e}");
    }
    assert_eq!(&rows[1][0], "0");
    assert_eq!(&rows[1][1], "2");
    assert_eq!(&rows[4][2], "sphere-cube");
    // A value that is not a number is not echoed (the column stays numeric; the error quotes it).
    assert_eq!(&rows[3][6], "");
    assert_eq!(&rows[3][5], "1e-19");
    let err = text(&o.stderr);
    assert!(
        err.contains("3 of 6 rows could not be evaluated") && err.contains("line 3"),
        "{err}"
    );
    // The good rows are those of a batch without the bad ones, to the bit.
    let good: String = batch()
        .lines()
        .enumerate()
        .filter(|(k, _)| [0, 1, 3, 6].contains(k))
        .map(|(_, l)| format!("{l}\n"))
        .collect();
    let clean = cohesion(&args[..8], Some(&good));
    assert!(clean.status.success(), "{}", text(&clean.stderr));
    let clean_rows = records(&text(&clean.stdout));
    for (k, c) in [0, 2, 5].iter().zip(&clean_rows) {
        let recorded: Vec<&str> = rows[*k].iter().take(header.len() - 1).collect();
        assert_eq!(recorded, c.iter().collect::<Vec<_>>());
    }
    // The same bytes on 1 and 2 threads.
    let mut threaded = args.to_vec();
    threaded.extend(["--threads", "1"]);
    let one = cohesion(&threaded, Some(&batch()));
    threaded[11] = "2";
    let two = cohesion(&threaded, Some(&batch()));
    assert_eq!((&one.stdout, &one.stderr), (&two.stdout, &two.stderr));
    assert_eq!(one.stdout, o.stdout);
}

#[test]
fn stop_is_the_default_and_record_needs_a_batch() {
    let o = cohesion(
        &["force", "capillary", "--input", "-", "--format", "csv"],
        Some(&batch()),
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("line 3"), "{}", text(&o.stderr));
    let single = cohesion(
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
            "4e-10",
            "--on-error",
            "record",
        ],
        None,
    );
    assert_eq!(single.status.code(), Some(2));
    assert!(
        text(&single.stderr).contains("--on-error record goes with --input"),
        "{}",
        text(&single.stderr)
    );
}

#[test]
fn every_force_family_records_its_errors_in_json_too() {
    let input = "geometry,r1_m,r2_m,hamaker_j,separation_m\n\
                 sphere-plane,1e-5,,1e-19,4e-10\n\
                 sphere-plane,1e-5,,1e-19,-4e-10\n";
    let o = cohesion(
        &[
            "force",
            "vdw",
            "--input",
            "-",
            "--format",
            "json",
            "--on-error",
            "record",
        ],
        Some(input),
    );
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let rows = v.as_array().unwrap();
    assert_eq!(rows.len(), 2);
    assert!(rows[0]["error"].is_null());
    assert!(rows[0]["force_n"].as_f64().unwrap() > 0.0);
    assert!(rows[1]["force_n"].is_null());
    assert!(
        rows[1]["error"].as_str().unwrap().contains("separation_m"),
        "{}",
        rows[1]
    );
    assert_eq!(rows[1]["separation_m"].as_f64(), Some(-4e-10));
}
