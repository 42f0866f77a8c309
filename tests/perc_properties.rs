//! PERC invariants and planner decisions (physics.md §3).

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

use cohesion::forces::ContactAngle;
use cohesion::forces::capillary::kelvin::{Condensate, critical_relative_humidity};
use cohesion::perc::chain::{BasicPerc, closed_form_fc_pa};
use cohesion::perc::plan::{StrengthReport, evaluate_scene, evaluate_terms};
use cohesion::perc::scene::{DEFAULT_SCENE_TOML, Scene};
use proptest::prelude::*;

fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.log10()..hi.log10()).prop_map(|e| 10f64.powf(e))
}

/// The report skipped `term` with a reason that mentions `why`.
/// The report names a model or choice containing `needle` among those it used.
fn assert_used(r: &StrengthReport, needle: &str) {
    assert!(
        r.models_used.iter().any(|m| m.contains(needle)),
        "{needle} not in {:?}",
        r.models_used
    );
}

fn assert_skipped(r: &StrengthReport, term: &str, why: &str) {
    assert!(
        r.skipped
            .iter()
            .any(|s| s.term == term && s.why.contains(why)),
        "{term} / {why}: {:?}",
        r.skipped
    );
}

fn scene(text: &str) -> Scene {
    Scene::from_toml_str(text).unwrap()
}

/// A wet monosize scene with the given parameters and strength model.
#[allow(clippy::too_many_arguments)]
fn wet_scene(
    model: &str,
    d: f64,
    c: f64,
    theta: f64,
    z: f64,
    phi: f64,
    layers: f64,
    angle: f64,
    friction: bool,
) -> Scene {
    let friction_line = if friction { "friction_wet = 0.05" } else { "" };
    scene(&format!(
        r#"
[particles]
density_kg_m3 = 2500
diameter_m = {d:e}
hamaker_j = 6.5e-20
[binder]
mass_fraction = {c:e}
density_kg_m3 = 950
surface_tension_n_m = 0.03
contact_angle_deg = {theta}
{friction_line}
[packing]
packing_fraction = {phi}
coordination = {z}
shear_layers = {layers}
[stress]
yield_locus_angle_deg = {angle}
[model]
strength = "{model}"
"#
    ))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// Basic PERC: f_c ∝ C^{1/2} and ∝ 1/D exactly, and the scene path equals the chain.
    #[test]
    fn basic_model_scales_with_root_c_and_inverse_d(
        d in log_uniform(1e-6, 1e-3), c in log_uniform(1e-5, 1e-3), k in log_uniform(1.01, 100.0),
        theta in 0.0..80.0f64, z in 3.0..12.0f64, phi in 0.4..0.7f64, layers in 1.0..30.0f64,
        angle in 10.0..60.0f64,
    ) {
        let f = |d: f64, c: f64| evaluate_terms(&wet_scene("perc", d, c, theta, z, phi, layers, angle, true)).unwrap().total_pa();
        let base = f(d, c);
        prop_assert!(base > 0.0);
        prop_assert!((f(d, c * k) / base / k.sqrt() - 1.0).abs() < 1e-9);
        prop_assert!((f(d * k, c) * k / base - 1.0).abs() < 1e-9);
        let chain = BasicPerc {
            radius_m: d / 2.0, binder_mass_fraction: c, solid_density_kg_m3: 2500.0,
            liquid_density_kg_m3: 950.0, surface_tension_n_m: 0.03,
            contact_angle: cohesion::forces::ContactAngle::from_degrees(theta).unwrap(),
            coordination: z, packing_fraction: phi, shear_layers: layers, rupture_probability: 1.0,
            yield_locus_angle_rad: angle.to_radians(),
        };
        prop_assert!((base / closed_form_fc_pa(&chain) - 1.0).abs() < 1e-12);
    }

    /// Extended, wet, with friction: still ∝ 1/D exactly (both parts), and between C⁰ and
    /// C^{1/2} in C (the friction part does not depend on C).
    #[test]
    fn extended_wet_model_scalings_hold_within_bounds(
        d in log_uniform(1e-6, 1e-3), c in log_uniform(1e-5, 1e-3), k in log_uniform(1.01, 100.0),
        theta in 0.0..80.0f64, angle in 10.0..60.0f64,
    ) {
        let f = |d: f64, c: f64| evaluate_terms(&wet_scene("perc-extended", d, c, theta, 6.0, 0.64, 10.0, angle, true)).unwrap();
        let base = f(d, c);
        prop_assert!(base.friction_pa > 0.0 && base.van_der_waals_pa == 0.0);
        let more_c = f(d, c * k).total_pa() / base.total_pa();
        prop_assert!(more_c > 1.0 && more_c < k.sqrt(), "{} not in (1, {})", more_c, k.sqrt());
        prop_assert!((f(d * k, c).total_pa() * k / base.total_pa() - 1.0).abs() < 1e-9);
        prop_assert!((f(d, c * k).friction_pa / base.friction_pa - 1.0).abs() < 1e-12);
    }

    /// Dry powders: van der Waals energy ∝ 1/D², friction ∝ 1/D, so f_c(D/k)/f_c(D) ∈ [k, k²].
    #[test]
    fn dry_model_scales_between_inverse_d_and_inverse_d_squared(
        d in log_uniform(1e-6, 1e-3), k in log_uniform(1.01, 100.0), mu in 0.0..0.5f64,
    ) {
        let text = |d: f64| format!("[particles]\ndensity_kg_m3 = 2500\ndiameter_m = {d:e}\nhamaker_j = 6.5e-20\nfriction_dry = {mu}\n[packing]\npacking_fraction = 0.6\ncoordination = 6\nshear_layers = 10\n[stress]\nyield_locus_angle_deg = 30\n");
        let f = |d: f64| evaluate_terms(&scene(&text(d))).unwrap();
        let (a, b) = (f(d), f(d / k));
        prop_assert!(a.capillary_pa == 0.0 && a.van_der_waals_pa > 0.0);
        let r = b.total_pa() / a.total_pa();
        prop_assert!(r >= k * (1.0 - 1e-12) && r <= k * k * (1.0 + 1e-12), "{} not in [{}, {}]", r, k, k * k);
        prop_assert!((b.van_der_waals_pa / a.van_der_waals_pa / (k * k) - 1.0).abs() < 1e-9);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// The contact-resolved model reduces exactly to the monosize model when every class is the
    /// same powder, wet or dry, with friction and van der Waals on.
    #[test]
    fn contact_resolved_reduces_to_monosize(
        d in log_uniform(1e-6, 1e-3), x in 0.05..0.95f64, c in prop_oneof![Just(0.0), log_uniform(1e-4, 2e-2)],
        z in 4.0..10.0f64, phi in 0.45..0.7f64, mu in 0.0..0.3f64,
    ) {
        let common = format!("hamaker_j = 6.5e-20\nroughness_rms_m = 0.5e-9\nfriction_dry = {mu}\n");
        let binder = if c > 0.0 { format!("[binder]\nmass_fraction = {c:e}\ndensity_kg_m3 = 950\nsurface_tension_n_m = 0.03\ncontact_angle_deg = 20\nfriction_wet = {mu}\n") } else { String::new() };
        let rest = format!("[packing]\npacking_fraction = {phi}\ncoordination = {z}\nshear_layers = 10\n[stress]\nyield_locus_angle_deg = 30\n");
        let mono = scene(&format!("[particles]\ndensity_kg_m3 = 2500\ndiameter_m = {d:e}\n{common}{binder}{rest}"));
        let split = scene(&format!(
            "[particles]\ndensity_kg_m3 = 2500\n{common}[[particles.classes]]\ndiameter_m = {d:e}\nmass_fraction = {x}\n[[particles.classes]]\ndiameter_m = {d:e}\nmass_fraction = {}\n{binder}{rest}",
            1.0 - x
        ));
        let a = evaluate_terms(&mono).unwrap();
        let b = evaluate_terms(&split).unwrap();
        prop_assert!((b.total_pa() / a.total_pa() - 1.0).abs() < 1e-12, "{} vs {}", b.total_pa(), a.total_pa());
        prop_assert!((b.friction_pa - a.friction_pa).abs() <= 1e-12 * a.total_pa());
    }
}

#[test]
fn dry_limit_leaves_only_the_dry_terms() {
    let text = DEFAULT_SCENE_TOML.replace("mass_fraction = 0.01", "mass_fraction = 0.0");
    let r = evaluate_scene(&scene(&text)).unwrap();
    assert_eq!(r.terms.capillary_pa, 0.0);
    assert!(r.terms.van_der_waals_pa > 0.0 && r.terms.friction_pa > 0.0);
    assert!(
        r.skipped
            .iter()
            .any(|s| s.term == "capillary" && s.why.contains("mass_fraction = 0"))
    );
}

#[test]
fn planner_decisions_for_each_kind_of_scene() {
    // Oil: constant volume, no dry vdW inside bridges, no viscous term without a rate.
    let oil = evaluate_scene(&scene(DEFAULT_SCENE_TOML)).unwrap();
    assert_used(&oil, "constant volume");
    assert!(oil.skipped.iter().any(|s| s.term == "van_der_waals"));
    assert!(oil.skipped.iter().any(|s| s.term == "viscous"));
    assert!(oil.ffc.is_some() && oil.flowability.as_deref().unwrap().contains("Jenike"));

    // A volatile binder: constant radius.
    let volatile = DEFAULT_SCENE_TOML.replace("volatile = false", "volatile = true");
    let r = evaluate_scene(&scene(&volatile)).unwrap();
    assert_used(&r, "constant radius");

    // Viscosity and a shear rate switch the viscous term on.
    let viscous = DEFAULT_SCENE_TOML
        .replace(
            "friction_wet = 0.05",
            "friction_wet = 0.05\nviscosity_pa_s = 5.0",
        )
        .replace(
            "major_principal_stress_pa = 2000",
            "major_principal_stress_pa = 2000\nshear_rate_1_s = 100.0",
        );
    let r = evaluate_scene(&scene(&viscous)).unwrap();
    assert!(r.terms.viscous_pa > 0.0 && !r.skipped.iter().any(|s| s.term == "viscous"));

    // Bond energy as the work of separation, with the capillary model chosen by tolerance.
    let wos = format!(
        "{DEFAULT_SCENE_TOML}\n[model]\nbridge_energy = \"work-of-separation\"\ncapillary = \"auto\"\ntolerance = 0.05\n"
    );
    let r = evaluate_scene(&scene(&wos)).unwrap();
    assert!(
        r.models_used
            .iter()
            .any(|m| m.contains("work of separation") && m.contains("auto (tolerance 0.05")),
        "{:?}",
        r.models_used
    );
    assert!(r.terms.capillary_pa > 0.0);
    let named = format!(
        "{DEFAULT_SCENE_TOML}\n[model]\nbridge_energy = \"work-of-separation\"\ncapillary = \"toroidal\"\n"
    );
    let r = evaluate_scene(&scene(&named)).unwrap();
    assert_used(&r, "toroidal model");

    // A volatile binder with a tolerance: the exact constant-pressure solver (no constant-radius
    // closed form has a measured error map).
    let volatile_tol = format!(
        "{}\n[model]\nbridge_energy = \"work-of-separation\"\ntolerance = 0.01\n",
        DEFAULT_SCENE_TOML.replace("volatile = false", "volatile = true")
    );
    let r = evaluate_scene(&scene(&volatile_tol)).unwrap();
    assert_used(&r, "young-laplace-constant-pressure (tolerance 0.01");

    // Humid quartz with a tolerance or the exact model named: the exact Kelvin meniscus, a few
    // per cent below Eq. 3-6 integrated (which overestimates), and the report says so.
    let humid = std::fs::read_to_string("examples/humid_quartz.toml").unwrap();
    let eq_3_6 = evaluate_scene(&scene(&humid)).unwrap();
    for model in [
        "tolerance = 0.01",
        "capillary = \"young-laplace-constant-pressure\"",
    ] {
        let r = evaluate_scene(&scene(&format!("{humid}\n[model]\n{model}\n"))).unwrap();
        assert!(
            r.models_used
                .iter()
                .any(|m| m.contains("exact Kelvin meniscus")
                    && m.contains("Eq. 3-6 integrated would give")),
            "{:?}",
            r.models_used
        );
        let ratio = r.terms.capillary_pa / eq_3_6.terms.capillary_pa;
        assert!(
            ratio > 0.9 && ratio < 1.0,
            "{model}: exact / Eq. 3-6 = {ratio}"
        );
    }

    // Dry glass: capillary skipped, vdW with roughness.
    let dry = std::fs::read_to_string("examples/dry_glass_beads.toml").unwrap();
    let r = evaluate_scene(&scene(&dry)).unwrap();
    assert!(r.skipped.iter().any(|s| s.term == "capillary"));
    assert_used(&r, "roughness factor K");
    assert!(r.details.roughness_factor > 1.0);

    // Humid quartz: water bridges above the critical humidity, none below.
    let humid = std::fs::read_to_string("examples/humid_quartz.toml").unwrap();
    let r = evaluate_scene(&scene(&humid)).unwrap();
    assert!(r.terms.capillary_pa > 0.0 && r.models_used.iter().any(|m| m.contains("Kelvin")));
    assert!((r.details.critical_relative_humidity.unwrap() - 0.31).abs() < 0.01);
    // ... and it is the forces crate's value for the scene's temperature, roughness and angle.
    let expected = critical_relative_humidity(
        Condensate::WATER_20C,
        293.15,
        ContactAngle::from_degrees(0.0).unwrap(),
        0.5e-9,
    )
    .unwrap();
    assert!((r.details.critical_relative_humidity.unwrap() / expected - 1.0).abs() < 1e-12);
    let dry_air = humid.replace("relative_humidity = 0.6", "relative_humidity = 0.2");
    let r = evaluate_scene(&scene(&dry_air)).unwrap();
    assert_eq!(r.terms.capillary_pa, 0.0);
    assert!(
        r.skipped
            .iter()
            .any(|s| s.term == "capillary" && s.why.contains("critical humidity"))
    );
    assert!(r.terms.van_der_waals_pa > 0.0);

    // Several classes: the contact-resolved model by default; the seed's weighted form on request,
    // with its known limitation stated.
    let bimodal = std::fs::read_to_string("examples/bimodal_glass_beads.toml").unwrap();
    let r = evaluate_scene(&scene(&bimodal)).unwrap();
    assert!(
        r.models_used[0].starts_with("perc-contact-resolved"),
        "{:?}",
        r.models_used
    );
    assert_used(&r, "shell-area-rattlers mixture model");
    assert_eq!(r.classes.len(), 2);
    let weighted = format!("{bimodal}\n[model]\nstrength = \"perc-weighted\"\n");
    let r = evaluate_scene(&scene(&weighted)).unwrap();
    assert!(r.models_used[0].starts_with("perc-weighted"));
    assert!(r.warnings.iter().any(|w| w.contains("60-80 % fines")));

    // Large bridges: the pendular model's limits are reported.
    let wet = DEFAULT_SCENE_TOML.replace("mass_fraction = 0.01", "mass_fraction = 0.2");
    let r = evaluate_scene(&scene(&wet)).unwrap();
    assert!(
        r.warnings.iter().any(|w| w.contains("funicular")),
        "{:?}",
        r.warnings
    );
}

#[test]
fn splitting_a_monosize_powder_into_identical_classes_changes_nothing() {
    let mono = evaluate_scene(&scene(DEFAULT_SCENE_TOML)).unwrap();
    let particles = "[particles]\ndensity_kg_m3 = 2500\ndiameter_m = 50e-6\nhamaker_j = 6.5e-20\nroughness_rms_m = 0.5e-9\nfriction_dry = 0.2\n";
    assert!(DEFAULT_SCENE_TOML.contains(particles));
    let split = DEFAULT_SCENE_TOML.replace(
        particles,
        "[particles]\ndensity_kg_m3 = 2500\nhamaker_j = 6.5e-20\nroughness_rms_m = 0.5e-9\nfriction_dry = 0.2\n\
         [[particles.classes]]\ndiameter_m = 50e-6\nmass_fraction = 0.3\n\
         [[particles.classes]]\ndiameter_m = 50e-6\nmass_fraction = 0.7\n",
    );
    let r = evaluate_scene(&scene(&split)).unwrap();
    assert_eq!(r.classes.len(), 2);
    assert!((r.fc_pa / mono.fc_pa - 1.0).abs() < 1e-12);
}

#[test]
fn scene_errors_name_the_path_and_line() {
    let e = Scene::from_toml_str(&DEFAULT_SCENE_TOML.replace("[stress]", "[stress]\nfoo = 1"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("stress.foo") && e.contains("line"), "{e}");
    let e = Scene::from_toml_str(
        &DEFAULT_SCENE_TOML.replace("contact_angle_deg = 10", "contact_angle_deg = 200"),
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("binder.contact_angle_deg") && e.contains("[0, 180]"),
        "{e}"
    );
    let e = Scene::from_toml_str(&DEFAULT_SCENE_TOML.replace("shear_layers = 3.3", ""))
        .unwrap_err()
        .to_string();
    assert!(e.contains("shear_layers"), "{e}");
    let e = Scene::from_toml_str(
        &DEFAULT_SCENE_TOML.replace("diameter_m = 50e-6", "diameter_m = \"big\""),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("particles.diameter_m"), "{e}");
    // `[model]` names are parsed with the scene: a misspelt one is refused with its line even
    // where the evaluation would never read it (a dry scene has no bridge energy).
    let dry = std::fs::read_to_string("examples/dry_glass_beads.toml").unwrap();
    for (line, named) in [
        ("strength = \"perc-extnded\"", "did you mean perc-extended?"),
        (
            "bridge_energy = \"work\"",
            "must be surface or work-of-separation",
        ),
        ("capillary = \"torodal\"", "did you mean toroidal?"),
    ] {
        let e = Scene::from_toml_str(&format!("{dry}\n[model]\n{line}\n"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("line ") && e.contains(named), "{e}");
    }
    // A capillary model with the surface-energy route has no effect, and the report says so.
    let r = evaluate_scene(&scene(&format!(
        "{DEFAULT_SCENE_TOML}\n[model]\ncapillary = \"toroidal\"\n"
    )))
    .unwrap();
    assert!(
        r.warnings
            .iter()
            .any(|w| w.contains("model.capillary = toroidal has no effect")),
        "{:?}",
        r.warnings
    );
}

/// A dry scene (van der Waals + friction) with σ₁ and Tomas's κ.
fn consolidating_scene(kappa: Option<f64>, sigma1: f64) -> Scene {
    let kappa_line = kappa.map_or(String::new(), |k| {
        format!("consolidation_coefficient = {k:e}")
    });
    scene(&format!(
        r#"
[particles]
density_kg_m3 = 2500
diameter_m = 20e-6
hamaker_j = 6.5e-20
roughness_rms_m = 0.5e-9
asperity_spacing_m = 100e-9
friction_dry = 0.2
[packing]
packing_fraction = 0.6
shear_layers = 10
[stress]
yield_locus_angle_deg = 30
major_principal_stress_pa = {sigma1:e}
{kappa_line}
"#
    ))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Tomas's load-dependent adhesion: f_c is the linear flow function f_c0 + a₁σ₁ it reports,
    /// κ = 0 is the load-independent model, the terms still add up to f_c, and the ffc follows.
    #[test]
    fn consolidation_gives_a_linear_flow_function(
        kappa in 0.01f64..2.0,
        s1 in log_uniform(10.0, 1e5),
        s2 in log_uniform(10.0, 1e5),
    ) {
        let plain = evaluate_scene(&consolidating_scene(None, s1)).unwrap();
        let none = evaluate_scene(&consolidating_scene(Some(0.0), s1)).unwrap();
        prop_assert!((none.fc_pa / plain.fc_pa - 1.0).abs() < 1e-12);
        let a = evaluate_scene(&consolidating_scene(Some(kappa), s1)).unwrap();
        let b = evaluate_scene(&consolidating_scene(Some(kappa), s2)).unwrap();
        let ff = a.flow_function.unwrap();
        prop_assert_eq!(ff.consolidation_coefficient, kappa);
        prop_assert!((ff.fc_at_pa(s1) / a.fc_pa - 1.0).abs() < 1e-9);
        prop_assert!((ff.fc_at_pa(s2) / b.fc_pa - 1.0).abs() < 1e-9);
        prop_assert!((a.terms.total_pa() / a.fc_pa - 1.0).abs() < 1e-12);
        // f_c0 is (1 + κ) times the unconsolidated dry strength; the slope is positive.
        prop_assert!((ff.fc0_pa / ((1.0 + kappa) * plain.fc_pa) - 1.0).abs() < 1e-9);
        prop_assert!(ff.slope > 0.0 && a.fc_pa > plain.fc_pa);
        prop_assert!((a.ffc.unwrap() - s1 / a.fc_pa).abs() <= 1e-12 * a.ffc.unwrap());
    }
}

#[test]
fn consolidation_is_skipped_where_no_dry_contact_can_consolidate_and_errors_name_the_key() {
    // Every contact of the oiled default scene is a liquid bridge: no load dependence.
    let text = DEFAULT_SCENE_TOML.replace("[stress]", "[stress]\nconsolidation_coefficient = 0.5");
    let wet = evaluate_scene(&scene(&text)).unwrap();
    let plain = evaluate_scene(&scene(DEFAULT_SCENE_TOML)).unwrap();
    assert_eq!(wet.fc_pa, plain.fc_pa);
    assert!(wet.flow_function.is_none());
    assert_skipped(&wet, "consolidation", "liquid bridges");
    // A negative coefficient is refused, naming the key and its range.
    let e = Scene::from_toml_str(&text.replace(
        "consolidation_coefficient = 0.5",
        "consolidation_coefficient = -0.5",
    ))
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("stress.consolidation_coefficient") && e.contains(">= 0"),
        "{e}"
    );
}

/// A simple cubic lattice (periodic, 8³ spheres of diameter 50 µm) whose spheres alternate
/// between two radii 1e-4 apart in relative terms: two classes, every contact between them
/// (Z_AB = 6, Z_AA = 0; the smaller spheres' gaps, 5e-5 of a diameter, are within the contact
/// tolerance). Written to a file under the target directory; returns its path.
fn checkerboard_packing_file(name: &str) -> std::path::PathBuf {
    let (n, r) = (8usize, 25e-6);
    let mut text = format!(
        "# box 0 {0:e} 0 {0:e} 0 {0:e} periodic\n",
        n as f64 * 2.0 * r
    );
    for i in 0..n {
        for j in 0..n {
            for k in 0..n {
                let radius = if (i + j + k) % 2 == 0 {
                    r
                } else {
                    r * (1.0 - 1e-4)
                };
                let c = |m: usize| (2 * m + 1) as f64 * r;
                text += &format!("{:e} {:e} {:e} {radius:e}\n", c(i), c(j), c(k));
            }
        }
    }
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"));
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn measured_partial_coordination_from_a_packing_file_drives_the_contact_resolved_model() {
    let path = checkerboard_packing_file("checkerboard_sc.txt");
    // The default scene without its packing fraction and coordination (the file's then count).
    let two_classes = DEFAULT_SCENE_TOML
        .replace("diameter_m = 50e-6", "")
        .replace("packing_fraction = 0.64\ncoordination = 6\n", "")
        .replace(
            "[packing]",
            &format!("[packing]\ncontacts_file = '{}'", path.display()),
        )
        + "\n[[particles.classes]]\ndiameter_m = 50e-6\nmass_fraction = 0.5\n\
           [[particles.classes]]\ndiameter_m = 49.995e-6\nmass_fraction = 0.5\n";
    let mut mixture = scene(&two_classes);
    // Named but not read: a clear error.
    let e = evaluate_scene(&mixture).unwrap_err().to_string();
    assert!(
        e.contains("packing.contacts_file") && e.contains("not read"),
        "{e}"
    );
    mixture.load_measured_packing(None).unwrap();
    let measured = mixture.measured_packing.clone().unwrap();
    assert_eq!(measured.particles, 512);
    assert!((measured.mean_coordination - 6.0).abs() < 1e-12);
    let r = evaluate_scene(&mixture).unwrap();
    assert_used(&r, "partial coordination numbers: measured");
    // The same powder as one class, at the lattice's packing fraction and coordination: every
    // contact is between the two classes in the file, but a contact is a contact (the classes
    // differ by 1e-4 in size; counting the cross contacts once too few or too many would be off
    // by a factor of 2).
    let mono = scene(&DEFAULT_SCENE_TOML.replace(
        "packing_fraction = 0.64",
        &format!("packing_fraction = {:e}", measured.packing_fraction),
    ));
    assert!((measured.packing_fraction / (std::f64::consts::PI / 6.0) - 1.0).abs() < 1e-3);
    assert!(
        r.models_used
            .iter()
            .any(|m| m.contains("packing fraction") && m.contains("measured")),
        "{:?}",
        r.models_used
    );
    let m = evaluate_scene(&mono).unwrap();
    assert!(
        (r.fc_pa / m.fc_pa - 1.0).abs() < 3e-4,
        "{} vs {}",
        r.fc_pa,
        m.fc_pa
    );
    // Classes that do not match the file's are refused, naming the key and both lists.
    let mut other = scene(&two_classes.replace("49.995e-6", "130e-6"));
    other.load_measured_packing(None).unwrap();
    let e = evaluate_scene(&other).unwrap_err().to_string();
    assert!(
        e.contains("packing.contacts_file") && e.contains("do not match"),
        "{e}"
    );
    // A missing file names the key.
    let mut missing = scene(&two_classes.replace("checkerboard_sc.txt", "no_such_file.txt"));
    let e = missing.load_measured_packing(None).unwrap_err().to_string();
    assert!(
        e.contains("packing.contacts_file") && e.contains("no_such_file"),
        "{e}"
    );
}

#[test]
fn a_binder_that_does_not_wet_the_particles_forms_no_bridges() {
    let text = DEFAULT_SCENE_TOML.replace("contact_angle_deg = 10", "contact_angle_deg = 120");
    let r = evaluate_scene(&scene(&text)).unwrap();
    assert_eq!(r.terms.capillary_pa, 0.0);
    assert!(r.terms.van_der_waals_pa > 0.0 && r.fc_pa > 0.0);
    assert_skipped(&r, "capillary", "does not wet");
    // The same for water from humid air on hydrophobic particles.
    let humid = include_str!("../examples/humid_quartz.toml").replace(
        "relative_humidity = 0.6",
        "relative_humidity = 0.6\nwater_contact_angle_deg = 100",
    );
    let r = evaluate_scene(&scene(&humid)).unwrap();
    assert_eq!(r.terms.capillary_pa, 0.0);
    assert_skipped(&r, "capillary", "does not wet");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Whatever the contact angle, no strength term is negative and f_c is finite.
    #[test]
    fn no_term_is_negative_for_any_contact_angle(theta in 0.0f64..=180.0, d in log_uniform(5e-6, 500e-6)) {
        let s = wet_scene("perc-extended", d, 0.01, theta, 6.0, 0.64, 10.0, 30.0, true);
        let r = evaluate_scene(&s).unwrap();
        let t = r.terms;
        prop_assert!(r.fc_pa.is_finite() && r.fc_pa >= 0.0);
        for x in [t.capillary_pa, t.van_der_waals_pa, t.friction_pa, t.viscous_pa] {
            prop_assert!(x >= 0.0, "{t:?} at {theta} degrees");
        }
    }
}

/// The terms-only evaluation (sweeps, calibration) skips what only the report reads: it must
/// give the report's f_c to the bit, for every example under every strength model it accepts.
#[test]
fn the_terms_alone_are_the_reports_terms_under_every_model() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/examples");
    let mut compared = 0;
    for file in [
        "bimodal_glass_beads",
        "dry_glass_beads",
        "humid_quartz",
        "oiled_glass_beads",
    ] {
        let text = std::fs::read_to_string(format!("{root}/{file}.toml")).unwrap();
        for model in [
            "",
            "perc",
            "perc-extended",
            "rumpf",
            "perc-weighted",
            "perc-contact-resolved",
        ] {
            let scene_text = if model.is_empty() {
                text.clone()
            } else {
                format!("{text}\n[model]\nstrength = \"{model}\"\n")
            };
            let Ok(s) = Scene::from_toml_str(&scene_text) else {
                continue;
            };
            let (Ok(terms), Ok(report)) = (evaluate_terms(&s), evaluate_scene(&s)) else {
                continue;
            };
            assert_eq!(terms, report.terms, "{file} {model}");
            assert_eq!(
                terms.total_pa().to_bits(),
                report.terms.total_pa().to_bits()
            );
            compared += 1;
        }
    }
    assert!(compared >= 10, "{compared} scene-model pairs compared");
}
