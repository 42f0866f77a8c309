//! The numerically hard cases of physics.md §5, each against a value computed in 150-digit
//! arithmetic by `tools/oracles/forces_hard_cases.py` (data in `tests/data/`), with the
//! tolerance stated per case. Regenerate the data with
//! `python3 tools/oracles/forces_hard_cases.py > tests/data/forces_hard_cases.csv`.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

use cohesion::forces::capillary::droplet::{contact_angle_from_jump_in, sessile_cap_volume_m3};
use cohesion::forces::capillary::energy_route::{
    sphere_plane_energy_route, sphere_sphere_energy_route,
};
use cohesion::forces::capillary::kelvin::{Condensate, kelvin_radius_m};
use cohesion::forces::capillary::kelvin_meniscus::kelvin_meniscus_force_n;
use cohesion::forces::capillary::pressure_difference::{
    Boundary, PressureDifference, constant_volume_contact_radius_ratio,
    sphere_plate_pressure_force_n,
};
use cohesion::forces::vdw::hamaker::{Dielectric, hamaker_tabor_winterton_j};
use cohesion::forces::vdw::roughness::{Roughness, roughness_factor};
use cohesion::forces::vdw::sphere_plane::sphere_plane_full;
use cohesion::forces::vdw::sphere_sphere::{sphere_sphere_derjaguin, sphere_sphere_full};
use cohesion::forces::{Bridge, CapillaryModel, ContactAngle, Geometry};

const DATA: &str = include_str!("data/forces_hard_cases.csv");

fn angle(deg: f64) -> ContactAngle {
    ContactAngle::from_degrees(deg).unwrap()
}

fn evaluate(law: &str, a: &[f64]) -> f64 {
    match law {
        "energy_route_sp" => {
            sphere_plane_energy_route(a[0], a[1], angle(a[2]), a[3], a[4])
                .unwrap()
                .0
        }
        "energy_route_ss" => {
            sphere_sphere_energy_route(a[0], a[1], a[2], angle(a[3]), a[4], a[5])
                .unwrap()
                .0
        }
        "vdw_ss_full_f" => sphere_sphere_full(a[0], a[1], a[2], a[3]).unwrap().force_n,
        "vdw_ss_full_w" => sphere_sphere_full(a[0], a[1], a[2], a[3]).unwrap().energy_j,
        "vdw_sp_full_f" => sphere_plane_full(a[0], a[1], a[2]).unwrap().force_n,
        "vdw_sp_full_w" => sphere_plane_full(a[0], a[1], a[2]).unwrap().energy_j,
        "kelvin_sp" => kelvin_meniscus_force_n(
            Geometry::sphere_plane(a[0]).unwrap(),
            a[1],
            angle(a[2]),
            a[3],
            a[4],
        )
        .unwrap(),
        "cap_volume" => sessile_cap_volume_m3(a[0], angle(a[1])).unwrap(),
        "jump_in_deg" => contact_angle_from_jump_in(a[0], a[1]).unwrap().degrees(),
        "laplace_cv_sp" => {
            let (r, v, t, g, h) = (a[0], a[1], angle(a[2]), a[3], a[4]);
            let x =
                constant_volume_contact_radius_ratio(v / (std::f64::consts::PI * r.powi(3)), h / r)
                    .unwrap();
            sphere_plate_pressure_force_n(r, g, t, t.cos(), x, h / r).unwrap()
        }
        "laplace_cr_sp" => {
            let bridge = Bridge::new(
                Geometry::sphere_plane(a[0]).unwrap(),
                a[1],
                angle(a[2]),
                a[3],
            )
            .unwrap();
            PressureDifference::new(Boundary::ConstantRadiusFromContactVolume)
                .unwrap()
                .force(&bridge, a[4])
                .unwrap()
                .force_n
        }
        "vdw_ratio_equal" => {
            sphere_sphere_full(a[0], a[1], a[1], a[2]).unwrap().force_n
                / sphere_sphere_derjaguin(a[0], a[1], a[1], a[2])
                    .unwrap()
                    .force_n
        }
        "tabor_winterton" => hamaker_tabor_winterton_j(
            Dielectric::new(a[0], a[1]).unwrap(),
            Dielectric::new(a[2], a[3]).unwrap(),
            Dielectric::new(a[4], a[5]).unwrap(),
            a[6],
            a[7],
        )
        .unwrap(),
        "roughness_k" => roughness_factor(a[0], Roughness::new(a[1], a[2]).unwrap(), a[3]).unwrap(),
        "kelvin_radius" => {
            kelvin_radius_m(Condensate::new(a[0], a[1]).unwrap(), a[2], a[3]).unwrap()
        }
        other => panic!("unknown law {other} in the hard-case data"),
    }
}

#[test]
fn every_hard_case_matches_its_high_precision_value() {
    let mut checked = 0;
    let mut failures = Vec::new();
    for line in DATA.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let fields: Vec<&str> = line.splitn(6, ',').collect();
        let (name, law) = (fields[0], fields[1]);
        let args: Vec<f64> = fields[2]
            .split_whitespace()
            .map(|s| s.parse().unwrap())
            .collect();
        let expected: f64 = fields[3].parse().unwrap();
        let tol: f64 = fields[4].parse().unwrap();
        let got = evaluate(law, &args);
        let ok = if expected == 0.0 {
            got == 0.0
        } else {
            got.is_finite() && ((got - expected) / expected).abs() <= tol
        };
        if !ok {
            failures.push(format!(
                "{name}: got {got:e}, expected {expected:e} (rel err {:e}, tol {tol:e})",
                ((got - expected) / expected).abs()
            ));
        }
        checked += 1;
    }
    assert!(checked >= 55, "only {checked} hard cases read");
    assert!(
        failures.is_empty(),
        "hard cases failed:\n{}",
        failures.join("\n")
    );
}

#[test]
fn textbook_forms_really_fail_on_these_cases() {
    // The cases are hard: the naive f64 forms get them wrong, so the oracle test can fail.
    let (r, v, h) = (25e-6_f64, 1e-36_f64, 1e-6_f64);
    let naive_d = -h + (h * h + v / (std::f64::consts::PI * r)).sqrt();
    assert_eq!(naive_d, 0.0);
    let (a, rr, hh) = (1e-19_f64, 5e-6_f64, 5e3_f64);
    let naive_w = -(a / 6.0)
        * (2.0 * rr * rr / (hh * (4.0 * rr + hh))
            + 2.0 * rr * rr / (2.0 * rr + hh).powi(2)
            + (hh * (4.0 * rr + hh) / (2.0 * rr + hh).powi(2)).ln());
    let good = sphere_sphere_full(a, rr, rr, hh).unwrap().energy_j;
    assert!(((naive_w - good) / good).abs() > 0.5, "{naive_w} vs {good}");
    let naive_one_minus_cos = 1.0 - 1e-6_f64.to_radians().cos();
    let good = angle(1e-6).one_minus_cos();
    assert!(((naive_one_minus_cos - good) / good).abs() > 0.2);
}

#[test]
fn beyond_rupture_is_exactly_zero_and_large_bridges_are_refused() {
    use cohesion::forces::capillary::energy_route::EnergyRoute;
    let b = Bridge::new(
        Geometry::sphere_sphere(25e-6, 25e-6).unwrap(),
        1e-18,
        angle(20.0),
        0.03,
    )
    .unwrap();
    let rupture = EnergyRoute.rupture_distance_m(&b).unwrap();
    let at = EnergyRoute.force(&b, rupture).unwrap();
    assert!(at.force_n > 0.0 && !at.ruptured);
    let beyond = EnergyRoute.force(&b, rupture * (1.0 + 1e-12)).unwrap();
    assert_eq!((beyond.force_n, beyond.ruptured), (0.0, true));
    let far = EnergyRoute.force(&b, 1e300).unwrap();
    assert_eq!(far.force_n, 0.0);
    // A bridge far wider than the sphere: alpha is not small; the model refuses, never guesses.
    let huge = Bridge::new(
        Geometry::sphere_plane(1e-6).unwrap(),
        1e-16,
        angle(0.0),
        0.03,
    )
    .unwrap();
    assert!(EnergyRoute.force(&huge, 0.0).is_err());
    let huge_pd = PressureDifference::new(Boundary::ConstantVolume).unwrap();
    assert!(huge_pd.force(&huge, 0.0).is_err());
}

#[test]
fn reduced_radius_survives_walls_and_extreme_magnitudes() {
    use cohesion::forces::geometry::reduced_radius_m;
    assert_eq!(reduced_radius_m(3e-6, f64::INFINITY), 3e-6);
    assert_eq!(reduced_radius_m(1e300, 1e300), 5e299);
    assert_eq!(reduced_radius_m(1e-300, 1e-300), 5e-301);
    let r = reduced_radius_m(1e-9, 1.0);
    assert!((r / (1e-9 / (1.0 + 1e-9)) - 1.0).abs() < 1e-15);
}
