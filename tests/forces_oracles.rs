//! The published oracle values of physics.md, to the digits they are given with.
//! (The same laws are pinned to 1e-11…1e-13 against 150-digit values in `hard_cases.rs`.)

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

use cohesion::forces::ContactAngle;
use cohesion::forces::capillary::kelvin::{
    Condensate, critical_relative_humidity, kelvin_radius_m,
};
use cohesion::forces::vdw::hamaker::{Dielectric, hamaker_tabor_winterton_j};
use cohesion::forces::vdw::roughness::{Roughness, roughness_factor};
use cohesion::forces::vdw::{VdwForm, VdwGeometry, evaluate_vdw};

/// |value − oracle| within half a unit of the oracle's last printed digit.
fn assert_rounds_to(value: f64, oracle: f64, last_digit: f64, what: &str) {
    assert!(
        (value - oracle).abs() <= 0.5 * last_digit,
        "{what}: {value} does not round to {oracle}"
    );
}

#[test]
fn full_to_derjaguin_ratio_of_equal_5um_spheres() {
    let g = VdwGeometry::SphereSphere {
        r1_m: 5e-6,
        r2_m: 5e-6,
    };
    for (h, oracle, digit) in [
        (0.4e-9, 0.99984, 1e-5),
        (4e-9, 0.9984, 1e-4),
        (40e-9, 0.984, 1e-3),
        (400e-9, 0.854, 1e-3),
    ] {
        let full = evaluate_vdw(g, VdwForm::Full, 1e-19, h).unwrap().force_n;
        let derj = evaluate_vdw(g, VdwForm::Derjaguin, 1e-19, h)
            .unwrap()
            .force_n;
        assert_rounds_to(full / derj, oracle, digit, &format!("ratio at {h} m"));
    }
}

#[test]
fn tabor_winterton_hamaker_constants() {
    let v = Dielectric::VACUUM;
    let cases = [
        (Dielectric::WATER, v, 3.0e15, 3.7e-20, "water"),
        (Dielectric::FUSED_QUARTZ, v, 3.2e15, 6.3e-20, "fused quartz"),
        (Dielectric::QUARTZ, v, 3.2e15, 8.8e-20, "quartz"),
        (
            Dielectric::FUSED_QUARTZ,
            Dielectric::WATER,
            3.2e15,
            0.63e-20,
            "fused quartz/water",
        ),
    ];
    for (solid, medium, nu, oracle, what) in cases {
        let a = hamaker_tabor_winterton_j(solid, medium, solid, 293.0, nu).unwrap();
        let digit = if oracle < 1e-20 { 0.01e-20 } else { 0.1e-20 };
        assert_rounds_to(a, oracle, digit, what);
    }
}

#[test]
fn roughness_factor_of_the_seed() {
    // Negligible asperity contact (λ² ≪ 58 R rms): K → (1 + 1.82 rms/H₀)² = 16.27.
    let k = roughness_factor(25e-6, Roughness::new(0.5e-9, 0.1e-9).unwrap(), 0.3e-9).unwrap();
    assert_rounds_to(k, 16.27, 0.01, "K");
    let exact_limit = (1.0_f64 + 1.82 * 0.5 / 0.3).powi(2);
    assert!((k / exact_limit - 1.0).abs() < 1e-6);
}

#[test]
fn kelvin_radii_and_critical_humidity_of_water() {
    let w = Condensate::WATER_20C;
    assert_rounds_to(
        w.kelvin_length_m(293.15).unwrap(),
        0.539e-9,
        0.001e-9,
        "γV_m/RT",
    );
    for (rh, oracle, digit) in [
        (0.3, 0.45e-9, 0.01e-9),
        (0.5, 0.78e-9, 0.01e-9),
        (0.7, 1.51e-9, 0.01e-9),
        (0.9, 5.1e-9, 0.1e-9),
    ] {
        let r = kelvin_radius_m(w, 293.15, rh).unwrap();
        assert!(r < 0.0, "concave meniscus");
        assert_rounds_to(-r, oracle, digit, &format!("|r_K| at RH {rh}"));
    }
    let rh_c =
        critical_relative_humidity(w, 293.15, ContactAngle::from_degrees(0.0).unwrap(), 0.5e-9)
            .unwrap();
    assert_rounds_to(rh_c, 0.31, 0.01, "RH_c");
    assert!(kelvin_radius_m(w, 293.15, 1.0).is_err());
    assert!(kelvin_radius_m(w, 293.15, 0.0).is_err());
}
