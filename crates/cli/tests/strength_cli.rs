//! `cohesion strength`, `sweep` and `merge` end to end.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

mod common;

use common::{cohesion, text};

#[test]
fn default_scene_json_has_the_contract_fields() {
    let o = cohesion(&["strength", "--format", "json"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: serde_json::Value = serde_json::from_str(&text(&o.stdout)).unwrap();
    assert!(v["fc_pa"].as_f64().unwrap() > 0.0);
    for t in ["capillary_pa", "van_der_waals_pa", "friction_pa"] {
        assert!(v["terms"][t].is_number(), "{t}");
    }
    assert!(v["models_used"].is_array() && v["skipped"].is_array() && v["warnings"].is_array());
    assert!(v["skipped"][0]["term"].is_string() && v["skipped"][0]["why"].is_string());
    assert!(v["ffc"].is_number());
    assert!(v["flowability"].as_str().unwrap().contains("Jenike"));
    let sum: f64 = [
        "capillary_pa",
        "van_der_waals_pa",
        "friction_pa",
        "viscous_pa",
    ]
    .iter()
    .map(|t| v["terms"][t].as_f64().unwrap())
    .sum();
    assert!((sum / v["fc_pa"].as_f64().unwrap() - 1.0).abs() < 1e-12);
}

#[test]
fn every_example_scene_evaluates() {
    for f in std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples")).unwrap() {
        let path = f.unwrap().path();
        if path.extension().is_some_and(|e| e == "toml") {
            let o = cohesion(&["strength", path.to_str().unwrap(), "--format", "csv"]);
            assert!(
                o.status.success(),
                "{}: {}",
                path.display(),
                text(&o.stderr)
            );
        }
    }
}

#[test]
fn bad_scenes_exit_2_with_path_and_line() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("bad.toml");
    let good = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/oiled_glass_beads.toml"
    ))
    .unwrap();
    std::fs::write(&p, good.replace("[packing]", "[packing]\nwidth = 3")).unwrap();
    let o = cohesion(&["strength", p.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let e = text(&o.stderr);
    assert!(
        e.contains("packing.width") && e.contains("line") && e.lines().count() == 1,
        "{e}"
    );
    std::fs::write(&p, good.replace("shear_layers = 3.3", "shear_layers = -1")).unwrap();
    let o = cohesion(&["strength", p.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("packing.shear_layers = -1"),
        "{}",
        text(&o.stderr)
    );
    let o = cohesion(&["strength", "/nonexistent.toml"]);
    assert_eq!(o.status.code(), Some(1));
}

#[test]
fn sweep_rows_are_identical_for_any_thread_count_and_shards_merge_back() {
    let args = |threads: &str| {
        vec![
            "sweep".to_owned(),
            "--vary".into(),
            "binder.mass_fraction=0.001:0.05:7:log".into(),
            "--vary".into(),
            "particles.diameter_m=10e-6:100e-6:5".into(),
            "--threads".into(),
            threads.into(),
        ]
    };
    let run = |a: Vec<String>| {
        let refs: Vec<&str> = a.iter().map(String::as_str).collect();
        let o = cohesion(&refs);
        assert!(o.status.success(), "{}", text(&o.stderr));
        text(&o.stdout)
    };
    let one = run(args("1"));
    let two = run(args("2"));
    assert_eq!(one, two);
    let lines: Vec<&str> = one.lines().collect();
    assert_eq!(
        lines[0],
        "binder.mass_fraction,particles.diameter_m,fc_pa,capillary_pa,van_der_waals_pa,friction_pa,viscous_pa,ffc,flowability,valid"
    );
    assert_eq!(lines.len(), 36);
    assert!(lines[1].starts_with("0.001,1e-5,"));
    assert!(lines[2].starts_with("0.001,3.25e-5,"), "{}", lines[2]);

    let dir = tempfile::tempdir().unwrap();
    let mut files = Vec::new();
    for k in 1..=3 {
        let f = dir.path().join(format!("part{k}.csv"));
        let mut a = args("2");
        a.extend([
            "--shard".into(),
            format!("{k}/3"),
            "--output".into(),
            f.to_str().unwrap().into(),
        ]);
        run(a);
        files.push(f);
    }
    let mut merge = vec!["merge".to_owned()];
    merge.extend(files.iter().rev().map(|f| f.to_str().unwrap().to_owned()));
    assert_eq!(run(merge), one);
    // A missing shard is an error.
    let o = cohesion(&[
        "merge",
        files[0].to_str().unwrap(),
        files[2].to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("missing"), "{}", text(&o.stderr));
}

#[test]
fn sweep_plot_is_an_svg_and_bad_axes_are_input_errors() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("fc.svg");
    let o = cohesion(&[
        "sweep",
        "--vary",
        "binder.mass_fraction=0.001:0.05:9",
        "--plot",
        svg.to_str().unwrap(),
        "--output",
        dir.path().join("fc.csv").to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let s = std::fs::read_to_string(&svg).unwrap();
    assert!(
        s.starts_with("<svg") && s.contains("polyline"),
        "{}",
        &s[..100.min(s.len())]
    );
    for bad in [
        "binder.nothing=0:1:3",
        "binder.mass_fraction=0:1",
        "binder.mass_fraction=-1:1:3",
    ] {
        let o = cohesion(&["sweep", "--vary", bad]);
        assert_eq!(o.status.code(), Some(2), "{bad}: {}", text(&o.stderr));
        assert_eq!(text(&o.stderr).lines().count(), 1);
    }
}

#[test]
fn shear_test_reports_consolidations_and_feeds_fit_perc() {
    let o = cohesion(&[
        "shear-test",
        "examples/shear_test_glass_beads.csv",
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: serde_json::Value = serde_json::from_str(&text(&o.stdout)).unwrap();
    let c = &v["consolidations"];
    assert_eq!(c.as_array().unwrap().len(), 3);
    for key in [
        "id",
        "yield_locus_angle_deg",
        "cohesion_pa",
        "tensile_strength_pa",
        "fc_pa",
        "sigma1_pa",
        "effective_angle_deg",
        "ffc",
        "flowability",
    ] {
        assert!(!c[0][key].is_null(), "{key}");
    }
    assert!(
        v["flow_function"]["slope"].is_number() && v["flow_function"]["intercept_pa"].is_number()
    );
    // kPa input is converted: f_c is of order kPa.
    let fc = c[0]["fc_pa"].as_f64().unwrap();
    assert!(fc > 1000.0 && fc < 3000.0, "{fc}");

    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("st.csv");
    let o = cohesion(&[
        "shear-test",
        "examples/shear_test_glass_beads.csv",
        "--format",
        "csv",
        "--output",
        csv.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    let o = cohesion(&["fit", "perc", csv.to_str().unwrap(), "--format", "json"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let fit: serde_json::Value = serde_json::from_str(&text(&o.stdout)).unwrap();
    assert_eq!(fit["points"], 3);
    assert!(fit["ci_low"].as_f64().unwrap() < fit["shear_layers"].as_f64().unwrap());

    // One file per consolidation gives the same results, ids from the file names.
    let single = text(
        &cohesion(&[
            "shear-test",
            "examples/shear_test_glass_beads.csv",
            "--format",
            "csv",
        ])
        .stdout,
    );
    let all = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/shear_test_glass_beads.csv"
    ))
    .unwrap();
    let mut files = Vec::new();
    for k in 1..=3 {
        let f = dir.path().join(format!("{k}.csv"));
        let rows: Vec<&str> = all
            .lines()
            .filter(|l| l.starts_with(&format!("{k},")))
            .map(|l| &l[2..])
            .collect();
        std::fs::write(
            &f,
            format!(
                "normal_stress_kpa,shear_stress_kpa,kind\n{}\n",
                rows.join("\n")
            ),
        )
        .unwrap();
        files.push(f.to_str().unwrap().to_owned());
    }
    let mut args = vec!["shear-test"];
    args.extend(files.iter().map(String::as_str));
    args.extend(["--format", "csv"]);
    let split = text(&cohesion(&args).stdout);
    assert_eq!(split, single);

    // Each stress column has its own unit (one spelling rule, any case): normal stresses in
    // kPa and shear stresses in Pa give the same analysis.
    let mixed = dir.path().join("mixed.csv");
    let mut lines = vec!["Consolidation_ID,Normal_Stress_kPa,shear_stress_Pa,kind".to_owned()];
    for l in all.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let f: Vec<&str> = l.split(',').collect();
        let shear_pa = f[2].parse::<f64>().unwrap() * 1000.0;
        lines.push(format!("{},{},{shear_pa},{}", f[0], f[1], f[3]));
    }
    std::fs::write(&mixed, lines.join("\n")).unwrap();
    let o = cohesion(&["shear-test", mixed.to_str().unwrap(), "--format", "csv"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_eq!(text(&o.stdout), single);

    // A stress without a unit and unknown kinds are input errors naming the place.
    let bad = dir.path().join("bad.csv");
    std::fs::write(
        &bad,
        "consolidation_id,normal_stress,shear_stress_pa,kind\n1,2,1000,preshear\n",
    )
    .unwrap();
    let o = cohesion(&["shear-test", bad.to_str().unwrap()]);
    assert!(text(&o.stderr).contains("no unit"), "{}", text(&o.stderr));
    std::fs::write(&bad, "consolidation_id,normal_stress_pa,shear_stress_pa,kind\n1,2000,1000,preshear\n1,500,400,fail\n").unwrap();
    let o = cohesion(&["shear-test", bad.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("line 3") && text(&o.stderr).contains("kind"),
        "{}",
        text(&o.stderr)
    );
}

#[test]
fn fit_perc_recovers_the_layer_count_of_model_data() {
    let dir = tempfile::tempdir().unwrap();
    let data = dir.path().join("m.csv");
    let o = cohesion(&[
        "sweep",
        "--vary",
        "binder.mass_fraction=0.002:0.04:6:log",
        "--vary",
        "packing.shear_layers=7:7:1",
    ]);
    let rows: Vec<String> = text(&o.stdout)
        .lines()
        .skip(1)
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            format!("{},{}", f[0], f[2])
        })
        .collect();
    std::fs::write(
        &data,
        format!("binder.mass_fraction,fc_pa\n{}\n", rows.join("\n")),
    )
    .unwrap();
    let o = cohesion(&["fit", "perc", data.to_str().unwrap(), "--format", "json"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let fit: serde_json::Value = serde_json::from_str(&text(&o.stdout)).unwrap();
    assert!((fit["shear_layers"].as_f64().unwrap() - 7.0).abs() < 1e-9);
}

/// `--parameters shear_layers,friction_wet`: both recovered from a sweep of the model itself over
/// binder content and size, in every format, and a misspelt parameter is refused.
#[test]
fn fit_perc_recovers_layers_and_wet_friction_jointly() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("truth.toml");
    let body = cohesion_perc::scene::DEFAULT_SCENE_TOML
        .replace("shear_layers = 3.3", "shear_layers = 6.5")
        .replace("friction_wet = 0.05", "friction_wet = 0.2");
    std::fs::write(&scene, body).unwrap();
    let o = cohesion(&[
        "sweep",
        scene.to_str().unwrap(),
        "--vary",
        "binder.mass_fraction=0.002:0.04:5:log",
        "--vary",
        "particles.diameter_m=20e-6:120e-6:3",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let rows: Vec<String> = text(&o.stdout)
        .lines()
        .skip(1)
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            format!("{},{},{}", f[0], f[1], f[2])
        })
        .collect();
    let data = dir.path().join("m.csv");
    std::fs::write(
        &data,
        format!(
            "binder.mass_fraction,particles.diameter_m,fc_pa\n{}\n",
            rows.join("\n")
        ),
    )
    .unwrap();
    let d = data.to_str().unwrap();
    let both = "shear_layers,friction_wet";
    let o = cohesion(&["fit", "perc", d, "--parameters", both, "--format", "json"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let fit: serde_json::Value = serde_json::from_str(&text(&o.stdout)).unwrap();
    let p = &fit["parameters"];
    assert_eq!(p[0]["parameter"], "shear_layers");
    assert!(
        (p[0]["value"].as_f64().unwrap() / 6.5 - 1.0).abs() < 1e-6,
        "{fit}"
    );
    assert!(
        (p[1]["value"].as_f64().unwrap() / 0.2 - 1.0).abs() < 1e-6,
        "{fit}"
    );
    let o = cohesion(&["fit", "perc", d, "--parameters", both, "--format", "csv"]);
    let csv = text(&o.stdout);
    let header = csv.lines().next().unwrap();
    assert!(
        header.ends_with("correlation_shear_layers,correlation_friction_wet"),
        "{header}"
    );
    assert_eq!(csv.lines().count(), 3);
    let o = cohesion(&["fit", "perc", d, "--parameters", both]);
    assert!(text(&o.stdout).contains("Correlation of the estimates"));
    let o = cohesion(&["fit", "perc", d, "--parameters", "shear_layers,fricton_wet"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("'fricton_wet' cannot be fitted"),
        "{}",
        text(&o.stderr)
    );
}

#[test]
fn contacts_and_mixture_commands() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("sc.txt");
    let mut body = String::from("# box 0 4e-5 0 4e-5 0 4e-5 periodic\n");
    for i in 0..4 {
        for j in 0..4 {
            for k in 0..4 {
                body += &format!(
                    "{:e} {:e} {:e} 5e-6\n",
                    (i as f64 + 0.5) * 1e-5,
                    (j as f64 + 0.5) * 1e-5,
                    (k as f64 + 0.5) * 1e-5
                );
            }
        }
    }
    std::fs::write(&f, body).unwrap();
    let o = cohesion(&["contacts", f.to_str().unwrap(), "--format", "json"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: serde_json::Value = serde_json::from_str(&text(&o.stdout)).unwrap();
    assert_eq!(v["mean_coordination"], 6.0);
    assert_eq!(v["contact_fractions"]["0-0"], 1.0);
    for key in [
        "particles",
        "packing_fraction",
        "mechanical_coordination",
        "rattler_fraction",
        "classes",
        "partial_coordination",
        "coordination_histogram",
    ] {
        assert!(!v[key].is_null(), "{key}");
    }
    std::fs::write(&f, "# box 0 1 0 1 0 1 periodic\n0.5 0.5 nan 0.1\n").unwrap();
    let o = cohesion(&["contacts", f.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("line 2"), "{}", text(&o.stderr));

    let o = cohesion(&[
        "mixture",
        "--class",
        "45e-6:0.6",
        "--class",
        "130e-6:0.4",
        "--coordination",
        "6",
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: serde_json::Value = serde_json::from_str(&text(&o.stdout)).unwrap();
    let f: f64 = ["0-0", "0-1", "1-1"]
        .iter()
        .map(|k| v["contact_fractions"][k].as_f64().unwrap())
        .sum();
    assert!((f - 1.0).abs() < 1e-12);
    let models = v["models"].to_string();
    assert!(models.contains("shell-area"), "{models}");
    assert!(models.contains("compressible packing model"), "{models}");
    // The linear packing model, named in the output; its value is the library's.
    let o = cohesion(&[
        "mixture",
        "--class",
        "45e-6:0.5",
        "--class",
        "130e-6:0.5",
        "--packing-model",
        "yu-standish",
        "--model",
        "surface-area",
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: serde_json::Value = serde_json::from_str(&text(&o.stdout)).unwrap();
    // tools/oracles/yu_standish.py
    assert!((v["packing_fraction"].as_f64().unwrap() - 0.700_278_406_327_721_2).abs() < 1e-13);
    let models = v["models"].to_string();
    assert!(
        models.contains("linear packing model") && models.contains("surface-area"),
        "{models}"
    );
    // The Furnas limit bounds a binary mixture's packing fraction; Furnas's peak is at 0.8704.
    let bound = v["furnas_limit"].as_f64().unwrap();
    assert!(bound >= v["packing_fraction"].as_f64().unwrap() && bound <= 0.64 + 0.36 * 0.64);
    let o = cohesion(&["mixture", "--class", "45e-6"]);
    assert_eq!(o.status.code(), Some(2));
    let o = cohesion(&["mixture", "--class", "45e-6:1", "--model", "bogus"]);
    assert_eq!(o.status.code(), Some(2));
    let e = text(&o.stderr);
    assert!(
        e.contains("--model bogus") && e.contains("shell-area, surface-area, number"),
        "{e}"
    );
    let o = cohesion(&[
        "mixture",
        "--class",
        "45e-6:1",
        "--packing-model",
        "furnace",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("--packing-model"),
        "{}",
        text(&o.stderr)
    );
}

#[test]
fn interrupted_sweeps_resume_without_recomputing_and_give_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let full = dir.path().join("full.csv");
    let out = dir.path().join("out.csv");
    let vary = [
        "--vary",
        "binder.mass_fraction=0.001:0.05:40:log",
        "--vary",
        "particles.diameter_m=10e-6:100e-6:30",
    ];
    let mut args = vec!["sweep"];
    args.extend(vary);
    args.extend(["--output", full.to_str().unwrap()]);
    assert!(cohesion(&args).status.success());
    let text = std::fs::read_to_string(&full).unwrap();
    // An interrupted run (exit 130): its partial file and fingerprint stay, no output file.
    let partial = dir.path().join("out.csv.partial");
    let interrupt = || {
        let _ = std::fs::remove_file(&out);
        let mut args = vec!["sweep"];
        args.extend(vary);
        args.extend([
            "--output",
            out.to_str().unwrap(),
            "--interrupt-after-rows",
            "400",
        ]);
        let o = cohesion(&args);
        assert_eq!(o.status.code(), Some(130), "{}", text_of(&o.stderr));
        assert!(!out.exists());
    };
    interrupt();
    // ... cut in the middle of a row, as a kill would leave it.
    let written = std::fs::read(&partial).unwrap();
    std::fs::write(&partial, &written[..written.len() - 7]).unwrap();
    let mut args = vec!["sweep"];
    args.extend(vary);
    args.extend(["--output", out.to_str().unwrap(), "--resume"]);
    let o = cohesion(&args);
    assert!(o.status.success(), "{}", text_of(&o.stderr));
    assert_eq!(std::fs::read_to_string(&out).unwrap(), text);
    assert!(!partial.exists());
    assert!(!dir.path().join("out.csv.partial.fingerprint").exists());
    // A partial file without this sweep's fingerprint is refused.
    std::fs::write(&partial, "a,b\n1,2\n").unwrap();
    let o = cohesion(&args);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text_of(&o.stderr).contains("another sweep"),
        "{}",
        text_of(&o.stderr)
    );
    // So is one with this sweep's header but a damaged row, or rows of another grid, or bytes
    // that are not text (found by fuzzing): the error names the line, nothing is written.
    let lines: Vec<&str> = text.lines().collect();
    let damaged = format!(
        "{}\n{}\n{}\n",
        lines[0],
        lines[1],
        lines[2].replacen('.', "x", 1)
    );
    let shifted = format!("{}\n{}\n", lines[0], lines[2]);
    for (partial, says) in [
        (damaged.into_bytes(), "line 3: "),
        (shifted.into_bytes(), "is not this sweep's grid value"),
        (b"\xff\xfe\n".to_vec(), "line 1: not valid UTF-8"),
    ] {
        interrupt();
        std::fs::write(dir.path().join("out.csv.partial"), &partial).unwrap();
        let o = cohesion(&args);
        assert_eq!(o.status.code(), Some(2), "{}", text_of(&o.stderr));
        assert!(text_of(&o.stderr).contains(says), "{}", text_of(&o.stderr));
        assert!(!out.exists() || std::fs::read_to_string(&out).unwrap() == text);
    }
}

#[test]
fn an_interrupted_shard_resumes_to_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let full = dir.path().join("full.csv");
    let out = dir.path().join("out.csv");
    let base = [
        "sweep",
        "--vary",
        "binder.mass_fraction=0.001:0.05:30:log",
        "--vary",
        "particles.diameter_m=10e-6:100e-6:20",
        "--shard",
        "2/3",
    ];
    let with_output = |path: &std::path::Path, resume: bool| {
        let mut a = base.to_vec();
        a.extend(["--output", path.to_str().unwrap()]);
        if resume {
            a.push("--resume");
        }
        cohesion(&a)
    };
    assert!(with_output(&full, false).status.success());
    let text = std::fs::read_to_string(&full).unwrap();
    assert!(text.starts_with("grid_index,"));
    let interrupted = |shard: &str| {
        let mut a = base.to_vec();
        a[6] = shard;
        a.extend([
            "--output",
            out.to_str().unwrap(),
            "--interrupt-after-rows",
            "50",
        ]);
        assert_eq!(cohesion(&a).status.code(), Some(130));
    };
    interrupted("2/3");
    let o = with_output(&out, true);
    assert!(o.status.success(), "{}", text_of(&o.stderr));
    assert_eq!(std::fs::read_to_string(&out).unwrap(), text);
    // The partial file of shard 2 does not resume shard 3: its fingerprint differs.
    interrupted("2/3");
    let mut a = base.to_vec();
    a[6] = "3/3";
    a.extend(["--output", out.to_str().unwrap(), "--resume"]);
    let o = cohesion(&a);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text_of(&o.stderr).contains("another sweep"),
        "{}",
        text_of(&o.stderr)
    );
}

#[test]
fn a_killed_command_leaves_neither_output_nor_temporary_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x.json");
    // A 2·10⁶-point JSON sweep takes seconds; it is stopped by SIGTERM once its temporary file
    // exists.
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_cohesion"))
        .args([
            "sweep",
            "--vary",
            "binder.mass_fraction=0.001:0.05:2000:log",
            "--vary",
            "particles.diameter_m=1e-5:1e-4:1000",
            "--format",
            "json",
            "--output",
            out.to_str().unwrap(),
        ])
        .spawn()
        .unwrap();
    let started = std::time::Instant::now();
    while std::fs::read_dir(dir.path()).unwrap().count() == 0 {
        assert!(
            started.elapsed().as_secs() < 60,
            "no temporary file appeared"
        );
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    let killed = std::process::Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    let status = child.wait().unwrap();
    if status.success() {
        // It finished before the signal arrived: the output is complete, nothing else is left.
        assert!(out.exists());
    } else {
        assert_eq!(status.code(), Some(130));
        assert!(!out.exists());
    }
    let left: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .filter(|n| n != "x.json")
        .collect();
    assert!(left.is_empty(), "left behind: {left:?}");
}

fn text_of(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

#[test]
fn fit_afm_recovers_the_bridge_of_a_model_curve() {
    let dir = tempfile::tempdir().unwrap();
    let o = cohesion(&[
        "profile",
        "capillary",
        "--geometry",
        "sphere-plane",
        "--r1-m",
        "10e-6",
        "--volume-m3",
        "2e-19",
        "--contact-angle-deg",
        "10",
        "--surface-tension-n-m",
        "0.03",
        "--model",
        "rabinovich",
        "--points",
        "25",
    ]);
    assert!(o.status.success());
    let rows: Vec<String> = text(&o.stdout)
        .lines()
        .skip(1)
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            format!("{},{}", f[0], f[1])
        })
        .collect();
    let curve = dir.path().join("curve.csv");
    std::fs::write(
        &curve,
        format!("separation_m,force_n\n{}\n", rows.join("\n")),
    )
    .unwrap();
    let o = cohesion(&[
        "fit",
        "afm",
        curve.to_str().unwrap(),
        "--radius",
        "10e-6",
        "--contact-angle-deg",
        "10",
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: serde_json::Value = serde_json::from_str(&text(&o.stdout)).unwrap();
    assert!(
        (v["volume_m3"].as_f64().unwrap() / 2e-19 - 1.0).abs() < 1e-4,
        "{v}"
    );
    assert!((v["surface_tension_n_m"].as_f64().unwrap() / 0.03 - 1.0).abs() < 1e-4);
}

#[test]
fn a_scene_reads_its_packing_file_from_its_own_directory() {
    // pack writes a packing of the bimodal scene; a copy of the scene without packing fraction
    // and coordination names it by a relative path, from another working directory.
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("scene_with_packing");
    std::fs::create_dir_all(&dir).unwrap();
    let packing = dir.join("bimodal_packing.txt");
    let examples = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/bimodal_glass_beads.toml"
    );
    let o = cohesion(&[
        "pack",
        "--scene",
        examples,
        "--n",
        "600",
        "--seed",
        "3",
        "--output",
        packing.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let scene: String = std::fs::read_to_string(examples)
        .unwrap()
        .lines()
        .filter(|l| !l.starts_with("packing_fraction") && !l.starts_with("coordination"))
        .map(|l| {
            if l == "[packing]" {
                "[packing]\ncontacts_file = \"bimodal_packing.txt\"\n".to_owned()
            } else {
                format!("{l}\n")
            }
        })
        .collect();
    let scene_path = dir.join("scene.toml");
    std::fs::write(&scene_path, scene).unwrap();
    let o = cohesion(&["strength", scene_path.to_str().unwrap(), "--format", "json"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let used: Vec<String> = v["models_used"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m.as_str().unwrap().to_owned())
        .collect();
    for what in [
        "packing fraction",
        "coordination",
        "partial coordination numbers",
    ] {
        assert!(
            used.iter()
                .any(|m| m.starts_with(what) && m.contains("measured in bimodal_packing.txt")),
            "{what}: {used:?}"
        );
    }
    assert!(v["fc_pa"].as_f64().unwrap() > 0.0);
    // A scene naming a file that is not there: exit 2 naming the key.
    std::fs::remove_file(&packing).unwrap();
    let o = cohesion(&["strength", scene_path.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("packing.contacts_file"),
        "{}",
        text(&o.stderr)
    );
}
