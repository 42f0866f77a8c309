//! Joint calibration of n_l and friction: exact recovery from synthetic data and the coverage
//! of its 95 % intervals over noisy trials.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

use cohesion::perc::calibrate::{FitParameter, Point, Weighting, fit_parameters, fit_shear_layers};
use cohesion::perc::plan::evaluate_terms;
use cohesion::perc::scene::Scene;

const TRUE_LAYERS: f64 = 5.0;
const TRUE_MU: f64 = 0.12;

/// Points over binder content and size (the friction share of f_c changes with both).
fn truth() -> (Scene, Vec<Point>) {
    let base = Scene::default_scene().unwrap();
    let mut points = Vec::new();
    for c in [0.002, 0.005, 0.01, 0.02, 0.04] {
        for d in [30e-6, 60e-6, 120e-6] {
            let keys = vec![
                ("binder.mass_fraction".to_owned(), c),
                ("particles.diameter_m".to_owned(), d),
            ];
            let mut s = base.clone();
            for (k, v) in &keys {
                s.set_number(k, *v).unwrap();
            }
            s.set_number("packing.shear_layers", TRUE_LAYERS).unwrap();
            s.set_number("binder.friction_wet", TRUE_MU).unwrap();
            points.push((keys, evaluate_terms(&s).unwrap().total_pa()));
        }
    }
    (base, points)
}

const BOTH: [FitParameter; 2] = [FitParameter::ShearLayers, FitParameter::FrictionWet];

#[test]
fn recovers_both_parameters_from_exact_data() {
    let (base, points) = truth();
    for weighting in [Weighting::Relative, Weighting::Absolute] {
        let fit = fit_parameters(&base, &points, &BOTH, weighting).unwrap();
        assert!(
            (fit.parameters[0].value / TRUE_LAYERS - 1.0).abs() < 1e-6,
            "{fit:?}"
        );
        assert!(
            (fit.parameters[1].value / TRUE_MU - 1.0).abs() < 1e-6,
            "{fit:?}"
        );
        assert!(
            fit.r_squared > 1.0 - 1e-12 && fit.warnings.is_empty(),
            "{fit:?}"
        );
        assert_eq!(fit.correlation[0][0], 1.0);
        assert!((fit.correlation[0][1] - fit.correlation[1][0]).abs() < 1e-12);
    }
    // Asked in the other order, reported in that order.
    let rev = [FitParameter::FrictionWet, FitParameter::ShearLayers];
    let fit = fit_parameters(&base, &points, &rev, Weighting::Relative).unwrap();
    assert_eq!(fit.parameters[0].parameter, "friction_wet");
    assert!((fit.parameters[0].value / TRUE_MU - 1.0).abs() < 1e-6);
    // One parameter through the joint path is the classic fit (the scene's µ_wet held fixed).
    let one = fit_parameters(
        &base,
        &points,
        &[FitParameter::ShearLayers],
        Weighting::Relative,
    )
    .unwrap();
    let classic = fit_shear_layers(&base, &points, Weighting::Relative).unwrap();
    assert!((one.parameters[0].value / classic.shear_layers - 1.0).abs() < 1e-14);
    assert!((one.parameters[0].ci_low / classic.ci_low - 1.0).abs() < 1e-12);
}

/// A small deterministic generator: xorshift64* and Box–Muller.
struct Gaussian(u64);
impl Gaussian {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        ((self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
    fn normal(&mut self) -> f64 {
        let (u, v) = (self.uniform(), self.uniform());
        (-2.0 * u.ln()).sqrt() * (2.0 * std::f64::consts::PI * v).cos()
    }
}

#[test]
fn intervals_cover_the_truth_about_95_percent_of_the_time() {
    let (base, points) = truth();
    let mut rng = Gaussian(0x9E37_79B9_7F4A_7C15);
    let trials = 1000;
    let mut covered = [0usize; 2];
    for _ in 0..trials {
        // Additive noise of 2 % of the median strength, absolute weighting: the textbook model.
        let scale = 0.02 * points[points.len() / 2].1;
        let noisy: Vec<_> = points
            .iter()
            .map(|(k, f)| (k.clone(), f + scale * rng.normal()))
            .collect();
        let fit = fit_parameters(&base, &noisy, &BOTH, Weighting::Absolute).unwrap();
        for (j, truth) in [TRUE_LAYERS, TRUE_MU].iter().enumerate() {
            let p = &fit.parameters[j];
            if p.ci_low <= *truth && *truth <= p.ci_high {
                covered[j] += 1;
            }
        }
    }
    for (j, c) in covered.iter().enumerate() {
        let rate = *c as f64 / trials as f64;
        eprintln!("parameter {j}: 95 % interval coverage {rate} over {trials} trials");
        // Binomial standard error at 95 %, 1000 trials: 0.0069; allow 3 of them.
        assert!(
            (rate - 0.95).abs() < 0.021,
            "parameter {j}: coverage {rate}"
        );
    }
}

#[test]
fn parameters_that_cannot_be_fitted_are_named() {
    let (base, points) = truth();
    let e = fit_parameters(
        &base,
        &points,
        &[FitParameter::FrictionWet],
        Weighting::Relative,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("must include shear_layers"), "{e}");
    // Rumpf's force route has no friction term: the friction column is zero.
    let mut rumpf = base.clone();
    rumpf.model.strength = Some(cohesion::perc::scene::StrengthModel::Rumpf);
    let e = fit_parameters(&rumpf, &points, &BOTH, Weighting::Relative)
        .unwrap_err()
        .to_string();
    assert!(e.contains("friction_wet cannot be fitted"), "{e}");
    assert!(
        FitParameter::from_name("colour")
            .unwrap_err()
            .to_string()
            .contains("shear_layers, friction_wet and friction_dry")
    );
    let e = fit_parameters(&base, &points[..2], &BOTH, Weighting::Relative)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("at least 3 measured points for 2 parameters"),
        "{e}"
    );
}
