//! Unit slips in scenes: a valid scene with one value scaled by 10⁶ is refused or warned about,
//! never reported as a plain number; the default scene is a valid Mohr state.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

use cohesion::perc::plan::evaluate_scene;
use cohesion::perc::scene::{DEFAULT_SCENE_TOML, Scene};
use proptest::prelude::*;

const EXAMPLES: [&str; 4] = [
    "dry_glass_beads",
    "humid_quartz",
    "oiled_glass_beads",
    "bimodal_glass_beads",
];

fn example(i: usize) -> String {
    if i == EXAMPLES.len() {
        return DEFAULT_SCENE_TOML.to_owned();
    }
    let path = format!(
        "{}/examples/{}.toml",
        env!("CARGO_MANIFEST_DIR"),
        EXAMPLES[i]
    );
    std::fs::read_to_string(path).unwrap()
}

/// The scene's TOML with the number at dotted `key` multiplied by `factor`, if the scene has it.
fn scaled(text: &str, key: &str, factor: f64) -> Option<String> {
    let mut value: toml::Value = toml::from_str(text).unwrap();
    let mut node = &mut value;
    for part in key.split('.') {
        node = node.get_mut(part)?;
    }
    let x = match node {
        toml::Value::Float(x) => *x,
        toml::Value::Integer(i) => *i as f64,
        _ => return None,
    };
    *node = toml::Value::Float(x * factor);
    Some(toml::to_string(&value).unwrap())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn a_value_scaled_by_a_million_is_refused_or_warned_about(
        scene in 0..=EXAMPLES.len(),
        key in 0..Scene::NUMERIC_KEYS.len(),
        jitter in 0.5..2.0f64,
    ) {
        let key = Scene::NUMERIC_KEYS[key];
        let Some(text) = scaled(&example(scene), key, 1e6 * jitter) else {
            return Ok(());
        };
        let Ok(s) = Scene::from_toml_str(&text) else {
            return Ok(()); // refused by the range checks
        };
        let Ok(report) = evaluate_scene(&s) else {
            return Ok(()); // refused by the planner (saturation above 1, ...)
        };
        prop_assert!(
            report.warnings.iter().any(|w| w.contains(key)) || !report.invalid.is_empty(),
            "{key} x {}: f_c = {} Pa with no warning: {:?}",
            1e6 * jitter,
            report.fc_pa,
            report.warnings
        );
    }
}

#[test]
fn the_default_scene_is_a_valid_mohr_state() {
    let r = evaluate_scene(&Scene::default_scene().unwrap()).unwrap();
    let sigma1 = Scene::default_scene()
        .unwrap()
        .stress
        .major_principal_stress_pa
        .unwrap();
    assert!(r.fc_pa <= sigma1, "f_c {} > sigma1 {sigma1}", r.fc_pa);
    assert!(r.invalid.is_empty(), "{:?}", r.invalid);
    assert!(
        !r.warnings.iter().any(|w| w.contains("plausible range")),
        "{:?}",
        r.warnings
    );
    // The seed's own Eq. 5-8 with its n_l = 10 (a third of the chain's prefactor): 7.6 kPa.
    assert!(
        (r.terms.capillary_pa / 7557.7 - 1.0).abs() < 1e-4,
        "{}",
        r.terms.capillary_pa
    );
}

#[test]
fn an_fc_above_sigma1_is_flagged_invalid_not_reported_as_a_number() {
    let text = DEFAULT_SCENE_TOML.replace(
        "major_principal_stress_pa = 20000",
        "major_principal_stress_pa = 2000",
    );
    let r = evaluate_scene(&Scene::from_toml_str(&text).unwrap()).unwrap();
    assert!(
        r.invalid.iter().any(|s| s.contains("exceeds sigma1")),
        "{:?}",
        r.invalid
    );
    assert_eq!(
        r.flowability.as_deref(),
        Some("invalid: f_c exceeds sigma1")
    );
}

#[test]
fn more_binder_than_pore_space_is_refused_and_funicular_states_are_invalid() {
    let full = DEFAULT_SCENE_TOML.replace("mass_fraction = 0.01", "mass_fraction = 1");
    let e = evaluate_scene(&Scene::from_toml_str(&full).unwrap())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("binder.mass_fraction = 1")
            && e.contains("saturation above 1")
            && e.contains("at most 0.2137"),
        "{e}"
    );
    let funicular = DEFAULT_SCENE_TOML.replace("mass_fraction = 0.01", "mass_fraction = 0.1");
    let r = evaluate_scene(&Scene::from_toml_str(&funicular).unwrap()).unwrap();
    assert!(
        r.invalid.iter().any(|s| s.contains("pendular")),
        "{:?}",
        r.invalid
    );
}

#[test]
fn water_bridges_do_not_speak_of_oil() {
    let r = evaluate_scene(&Scene::from_toml_str(&example(1)).unwrap()).unwrap();
    let vdw = r
        .skipped
        .iter()
        .find(|s| s.term == "van_der_waals")
        .unwrap();
    assert!(
        !vdw.why.contains("oil") && vdw.why.contains("water"),
        "{}",
        vdw.why
    );
}

/// Every number in a report's JSON, with its path (a NaN or inf would be `null`).
fn non_finite_paths(v: &serde_json::Value, path: &str, out: &mut Vec<String>) {
    match v {
        serde_json::Value::Null => out.push(path.to_owned()),
        serde_json::Value::Number(n) if !n.as_f64().is_some_and(f64::is_finite) => {
            out.push(path.to_owned())
        }
        serde_json::Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                non_finite_paths(x, &format!("{path}[{i}]"), out);
            }
        }
        serde_json::Value::Object(m) => {
            for (k, x) in m {
                non_finite_paths(x, &format!("{path}.{k}"), out);
            }
        }
        _ => {}
    }
}

/// Every numeric key of every example at an extreme (1e-300, 1e300, 1e308, two subnormals): a
/// report whose every number is finite, or an error naming the key. The domain is finite
/// (5 scenes × 23 keys × 5 values), so it is checked whole.
#[test]
fn an_extreme_value_gives_finite_outputs_or_an_error_naming_its_key() {
    let mut checked = 0;
    for scene in 0..=EXAMPLES.len() {
        for key in Scene::NUMERIC_KEYS {
            for value in [1e-300, 1e300, 1e308, 5e-324, 2.2e-310] {
                let mut s = Scene::from_toml_str(&example(scene)).unwrap();
                if s.set_number(key, value).is_err() {
                    continue; // the scene has no table for the key
                }
                checked += 1;
                match s.validate().and_then(|()| evaluate_scene(&s)) {
                    Err(e) => {
                        let e = e.to_string();
                        assert!(
                            e.contains(key),
                            "{key} = {value:e}: the error does not name it: {e}"
                        );
                    }
                    Ok(report) => {
                        let json = serde_json::to_value(&report).unwrap();
                        let mut bad = Vec::new();
                        non_finite_paths(&json, "", &mut bad);
                        assert!(bad.is_empty(), "{key} = {value:e}: non-finite {bad:?}");
                    }
                }
            }
        }
    }
    assert!(checked > 400, "{checked}");
}
