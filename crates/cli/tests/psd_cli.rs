//! Measured size distributions (`--psd FILE`) through `mixture` and `pack`.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

mod common;

use common::{cohesion, text};

fn json(args: &[&str]) -> serde_json::Value {
    let o = cohesion(args);
    assert!(o.status.success(), "{args:?}: {}", text(&o.stderr));
    serde_json::from_str(&text(&o.stdout)).unwrap()
}

#[test]
fn a_two_bin_file_is_the_same_two_classes() {
    let dir = tempfile::tempdir().unwrap();
    let psd = dir.path().join("two.csv");
    std::fs::write(
        &psd,
        "# sieve fractions\ndiameter_um,mass_percent\n45,60\n130,40\n",
    )
    .unwrap();
    let from_file = json(&[
        "mixture",
        "--psd",
        psd.to_str().unwrap(),
        "--format",
        "json",
    ]);
    let given = json(&[
        "mixture",
        "--class",
        "45e-6:0.6",
        "--class",
        "130e-6:0.4",
        "--format",
        "json",
    ]);
    for key in [
        "packing_fraction",
        "mean_coordination",
        "partial_coordination",
        "contact_fractions",
        "number_fractions",
    ] {
        assert_eq!(from_file[key], given[key], "{key}");
    }
    assert_eq!(from_file["size_distribution"]["classes"], 2);
    assert!(given["size_distribution"].is_null());
    // pack --psd writes the same packing as pack --class.
    let (a, b) = (dir.path().join("a.txt"), dir.path().join("b.txt"));
    for (out, sizes) in [
        (&a, vec!["--psd", psd.to_str().unwrap()]),
        (&b, vec!["--class", "45e-6:0.6", "--class", "130e-6:0.4"]),
    ] {
        let mut args = vec![
            "pack",
            "--n",
            "200",
            "--seed",
            "2",
            "--output",
            out.to_str().unwrap(),
        ];
        args.extend(sizes);
        let o = cohesion(&args);
        assert!(o.status.success(), "{}", text(&o.stderr));
    }
    assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
    // contacts --psd bins the packing into the file's classes: here its two sizes.
    let binned = json(&[
        "contacts",
        a.to_str().unwrap(),
        "--psd",
        psd.to_str().unwrap(),
        "--format",
        "json",
    ]);
    let distinct = json(&["contacts", a.to_str().unwrap(), "--format", "json"]);
    assert_eq!(
        binned["partial_coordination"],
        distinct["partial_coordination"]
    );
    assert_eq!(binned["classes"].as_array().unwrap().len(), 2);
}

#[test]
fn a_laser_diffraction_export_is_discretised_and_its_mistakes_named() {
    let dir = tempfile::tempdir().unwrap();
    // A cumulative undersize curve, largest size first, as some instruments list it.
    let psd = dir.path().join("ld.csv");
    let mut text_csv = String::from("diameter_um,cumulative_volume_percent\n");
    let sizes: Vec<f64> = (0..40).map(|i| 5.0 * 1.15f64.powi(i)).collect();
    for d in sizes.iter().rev() {
        let p = 50.0 * (1.0 + libm_erf((d / 60.0f64).ln() / (0.5 * 2f64.sqrt())));
        text_csv.push_str(&format!("{d},{p}\n"));
    }
    std::fs::write(&psd, &text_csv).unwrap();
    let v = json(&[
        "mixture",
        "--psd",
        psd.to_str().unwrap(),
        "--format",
        "json",
    ]);
    let s = &v["size_distribution"];
    let classes = s["classes"].as_u64().unwrap();
    assert!((3..30).contains(&classes), "{s}");
    for m in ["d32_m", "d43_m", "span"] {
        let (kept, measured) = (
            s["kept"][m].as_f64().unwrap(),
            s["measured"][m].as_f64().unwrap(),
        );
        assert!(
            (kept / measured - 1.0).abs() <= 0.01,
            "{m}: {kept} vs {measured}"
        );
    }
    assert!(
        v["models"][0]
            .as_str()
            .unwrap()
            .contains("equal volume share")
    );
    // Asked for two classes: the moments are not kept, and the user is told.
    let o = cohesion(&[
        "mixture",
        "--psd",
        psd.to_str().unwrap(),
        "--psd-classes",
        "2",
    ]);
    assert!(o.status.success());
    assert!(
        text(&o.stderr).contains("keep the moments only within"),
        "{}",
        text(&o.stderr)
    );

    let bad = dir.path().join("bad.csv");
    for (content, expected) in [
        (
            "Size (µm),Volume Density (%)\n10,100\n",
            "unknown column 'Size (µm)'",
        ),
        (
            "diameter_um,volume_percent\n10,0.4\n20,0.6\n",
            "fractions, not per cent",
        ),
        ("diameter_um,volume_percent\n10,40\n20,-60\n", "line 3"),
    ] {
        std::fs::write(&bad, content).unwrap();
        let o = cohesion(&["mixture", "--psd", bad.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(2), "{content}");
        let e = text(&o.stderr);
        assert!(e.contains(expected) && e.contains("bad.csv"), "{e}");
        assert!(text(&o.stdout).is_empty());
    }
    let o = cohesion(&["mixture", "--psd", "no/such.csv"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("--psd no/such.csv"));
    let o = cohesion(&[
        "mixture",
        "--psd",
        psd.to_str().unwrap(),
        "--class",
        "1e-5:1",
    ]);
    assert_eq!(o.status.code(), Some(2));
    let o = cohesion(&[
        "pack",
        "--n",
        "100",
        "--psd",
        psd.to_str().unwrap(),
        "--diameter",
        "1e-5",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("exactly one of"));
}

/// erf (Abramowitz–Stegun 7.1.26, error below 1.5e-7): a smooth test distribution.
fn libm_erf(x: f64) -> f64 {
    let t = 1.0 / (1.0 + 0.327_591_1 * x.abs());
    let y = 1.0
        - (((((1.061_405_429 * t - 1.453_152_027) * t) + 1.421_413_741) * t - 0.284_496_736) * t
            + 0.254_829_592)
            * t
            * (-x * x).exp();
    y.copysign(x)
}

#[test]
fn a_scene_takes_its_classes_from_a_size_distribution_file() {
    let dir = tempfile::tempdir().unwrap();
    let example = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/bimodal_glass_beads.toml"
    ))
    .unwrap();
    let (a, b) = (
        example.find("[[particles.classes]]").unwrap(),
        example.find("[binder]").unwrap(),
    );
    let with_file = format!(
        "{}size_distribution_file = \"sieve.csv\"\n\n{}",
        &example[..a],
        &example[b..]
    );
    let scene = dir.path().join("scene.toml");
    std::fs::write(&scene, &with_file).unwrap();
    std::fs::write(
        dir.path().join("sieve.csv"),
        "diameter_um,mass_percent\n45,60\n130,40\n",
    )
    .unwrap();
    let from_file = json(&["strength", scene.to_str().unwrap(), "--format", "json"]);
    let classes = dir.path().join("classes.toml");
    std::fs::write(&classes, &example).unwrap();
    let given = json(&["strength", classes.to_str().unwrap(), "--format", "json"]);
    assert_eq!(from_file["fc_pa"], given["fc_pa"]);
    assert_eq!(from_file["terms"], given["terms"]);
    let used = from_file["models_used"].to_string();
    assert!(used.contains("2 bins of sieve.csv in 2 classes"), "{used}");
    // The scene's mistakes: a missing file, both classes and a file, varying the fines.
    std::fs::write(&scene, with_file.replace("sieve.csv", "nosuch.csv")).unwrap();
    let o = cohesion(&["strength", scene.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("particles.size_distribution_file")
            && text(&o.stderr).contains("nosuch.csv")
    );
    std::fs::write(
        &scene,
        example.replace(
            "friction_dry = 0.2\n",
            "friction_dry = 0.2\nsize_distribution_file = \"sieve.csv\"\n",
        ),
    )
    .unwrap();
    let o = cohesion(&["strength", scene.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr)
            .contains("particles.classes and particles.size_distribution_file are both given"),
        "{}",
        text(&o.stderr)
    );
    std::fs::write(&scene, &with_file).unwrap();
    let o = cohesion(&[
        "sweep",
        scene.to_str().unwrap(),
        "--vary",
        "particles.fines_mass_fraction=0:1:3",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("come from particles.size_distribution_file"));
    // pack --scene takes the file's classes too.
    let o = cohesion(&[
        "pack",
        "--n",
        "600",
        "--scene",
        scene.to_str().unwrap(),
        "--output",
        dir.path().join("p.txt").to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
}

#[test]
fn mixture_accuracy_reports_each_model_against_the_simulations_it_reads() {
    let dir = tempfile::tempdir().unwrap();
    let sims = dir.path().join("sims.json");
    // One simulated 45 + 130 µm mixture at 60 % fines (the numbers of a 4 000-sphere packing).
    std::fs::write(
        &sims,
        r#"[{"classes": [[4.5e-5, 0.6], [1.3e-4, 0.4]], "spheres": 4000, "seed": 1,
            "counts": [3900, 100], "packing_fraction": 0.6877, "mean_coordination": 6.064,
            "mechanical_coordination": 6.2,
            "partial_coordination": [[5.0, 0.8], [30.0, 10.0]],
            "contact_fractions": [["0-0", 0.779], ["0-1", 0.215], ["1-1", 0.006]],
            "backbone_fractions": [0.97, 1.0], "backbone_coordination": 6.064,
            "backbone_partial_coordination": [[5.1, 0.8], [31.0, 10.0]],
            "backbone_contact_fractions": [["0-0", 0.779], ["0-1", 0.215], ["1-1", 0.006]],
            "seconds": 9.0}]"#,
    )
    .unwrap();
    let o = cohesion(&[
        "mixture",
        "--accuracy",
        "--simulations",
        sims.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let report = text(&o.stdout);
    assert!(report.starts_with("# Mixture models against simulated packings"));
    // The report's errors are those of `mixture` itself at the simulated backbone coordination.
    for model in [
        "shell-area",
        "surface-area",
        "number",
        "shell-area-rattlers",
    ] {
        let v = json(&[
            "mixture",
            "--class",
            "45e-6:0.6",
            "--class",
            "130e-6:0.4",
            "--coordination",
            "6.064",
            "--model",
            model,
            "--format",
            "json",
        ]);
        let f = &v["contact_fractions"];
        let err = [("0-0", 0.779), ("0-1", 0.215), ("1-1", 0.006)]
            .iter()
            .map(|(k, s)| (f[*k].as_f64().unwrap() - s).abs())
            .fold(0.0, f64::max);
        let line = report
            .lines()
            .find(|l| l.starts_with(&format!("| {model} |")))
            .unwrap_or_else(|| panic!("{model}: {report}"));
        assert!(
            line.contains(&format!("{err:.3}")),
            "{model}: {err:.3} in {line}"
        );
    }
    std::fs::write(&sims, "[{\"classes\": 3}]").unwrap();
    let o = cohesion(&[
        "mixture",
        "--accuracy",
        "--simulations",
        sims.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("--regenerate packs them again"));
    let o = cohesion(&["mixture", "--accuracy", "--class", "1e-5:1"]);
    assert_eq!(o.status.code(), Some(2));
    for (args, expected) in [
        (
            vec!["--class", "1e-5:1", "--psd-classes", "3"],
            "--psd-classes needs --psd",
        ),
        (
            vec!["--class", "1e-5:1", "--regenerate"],
            "go with --accuracy",
        ),
    ] {
        let mut all = vec!["mixture"];
        all.extend(args);
        let o = cohesion(&all);
        assert_eq!(o.status.code(), Some(2));
        assert!(text(&o.stderr).contains(expected), "{}", text(&o.stderr));
    }
}

#[test]
fn the_committed_error_map_is_the_committed_simulations_own() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let dir = tempfile::tempdir().unwrap();
    let map = dir.path().join("map.csv");
    let o = cohesion(&[
        "mixture",
        "--accuracy",
        "--simulations",
        root.join("docs/data/mixture_simulations.json")
            .to_str()
            .unwrap(),
        "--error-map",
        map.to_str().unwrap(),
        "--output",
        dir.path().join("report.md").to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let committed =
        std::fs::read_to_string(root.join("crates/packing/data/mixture_model_error.csv")).unwrap();
    assert_eq!(std::fs::read_to_string(&map).unwrap(), committed);
    // Strict CSV: a header and 37 binary mixtures of 4 numbers.
    let mut r = csv::Reader::from_reader(committed.as_bytes());
    let rows: Vec<csv::StringRecord> = r.records().map(|x| x.unwrap()).collect();
    assert_eq!(rows.len(), 37);
    assert!(
        rows.iter()
            .all(|x| x.iter().all(|v| v.parse::<f64>().is_ok()))
    );
}
