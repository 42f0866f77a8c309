//! `auto` never exceeds its tolerance against the exact solver (random points over the domain).

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

use cohesion::forces::capillary::auto::{self, RegionMap, choose_model};
use cohesion::forces::capillary::model::CapillaryModelKind;
use cohesion::forces::capillary::rupture::lian_rupture_distance_m;
use cohesion::forces::capillary::young_laplace::TracedFamily;
use cohesion::forces::capillary::young_laplace::YoungLaplace;
use cohesion::forces::{Bridge, CapillaryModel, ContactAngle, Geometry};
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(120))]

    #[test]
    fn auto_stays_within_its_tolerance(
        kind in 0u8..3, ratio in 1.5..10.0f64, lv in -6.0..-1.0f64, deg in 0.0..70.0f64, frac in prop_oneof![Just(0.0), 0.0..0.95f64],
    ) {
        let (g, r_star) = match kind {
            0 => (Geometry::sphere_sphere(1.0, 1.0).unwrap(), 1.0),
            1 => { let g = Geometry::sphere_sphere(1.0, ratio).unwrap(); (g, g.harmonic_radius_m()) }
            _ => (Geometry::sphere_plane(1.0).unwrap(), 2.0),
        };
        let b = Bridge::new(g, 10f64.powf(lv) * r_star.powi(3), ContactAngle::from_degrees(deg).unwrap(), 1.0).unwrap();
        let Ok(exact) = TracedFamily::new(&b) else { return Ok(()) };
        let h = frac * lian_rupture_distance_m(b.volume_m3(), b.contact_angle()).unwrap();
        let Ok(f_exact) = exact.force_n(1.0, h) else { return Ok(()) };
        for tol in [1e-2, 1e-3, 1e-4] {
            let model = choose_model(&b, h, tol);
            if model.name() == "young-laplace" {
                continue; // the exact solver itself
            }
            let f = model.force(&b, h).unwrap().force_n;
            let err = if f_exact == 0.0 { f.abs() } else { ((f - f_exact) / f_exact).abs() };
            prop_assert!(err <= tol, "{} at tol {}: error {} (V* 1e{}, θ {}, H/Sc {}, kind {})", model.name(), tol, err, lv, deg, frac, kind);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    /// Over the table's domain (θ to 80°, nearly equal spheres included), what `auto` answers —
    /// the force of `auto::evaluate` and the rupture distance of `auto::rupture_distance_m` —
    /// is within the tolerance of the exact solver wherever the table gave it (the closed forms'
    /// rupture distances are their own).
    #[test]
    fn auto_force_and_table_rupture_stay_within_the_tolerance(
        kind in 0u8..4, ratio in 1.0..10.0f64, near in -9.0..-1.0f64, lv in -8.0..-2.0f64,
        deg in 0.0..80.0f64, frac in 0.0..1.02f64,
    ) {
        let g = match kind {
            0 => Geometry::sphere_sphere(1.0, 1.0).unwrap(),
            1 => Geometry::sphere_sphere(1.0, 1.0 / (1.0 - 10f64.powf(near))).unwrap(),
            2 => Geometry::sphere_sphere(1.0, ratio).unwrap(),
            _ => Geometry::sphere_plane(1.0).unwrap(),
        };
        let b = Bridge::new(g, 10f64.powf(lv), ContactAngle::from_degrees(deg).unwrap(), 1.0).unwrap();
        let Ok(rupture) = YoungLaplace.rupture_distance_m(&b) else { return Ok(()) };
        let h = frac * rupture;
        let Ok(exact) = YoungLaplace.force(&b, h) else { return Ok(()) };
        for tol in [1e-2, 1e-3, 1e-4] {
            let (model, f) = auto::evaluate(&b, h, tol).unwrap();
            let err = if exact.force_n == 0.0 { f.force_n.abs() } else { (f.force_n / exact.force_n - 1.0).abs() };
            prop_assert!(err <= tol, "{} at tol {tol}: force error {err}", model.name());
            if model == CapillaryModelKind::YoungLaplaceTable {
                let r = auto::rupture_distance_m(&b, model, tol).unwrap();
                let err = (r / rupture - 1.0).abs();
                prop_assert!(err <= tol, "table at tol {tol}: rupture error {err}");
            }
        }
    }
}

#[test]
fn the_committed_map_is_measured_and_mostly_refers_to_the_exact_solver() {
    let map = RegionMap::committed();
    assert!(map.len() > 1000, "the map has {} entries", map.len());
    // Loose tolerances let a closed form in somewhere; tight ones leave only the exact solver.
    let b = Bridge::new(
        Geometry::sphere_sphere(1.0, 1.0).unwrap(),
        1e-3,
        ContactAngle::from_degrees(10.0).unwrap(),
        1.0,
    )
    .unwrap();
    assert_ne!(choose_model(&b, 0.0, 0.2).name(), "young-laplace");
    // At 1e-4 no closed form qualifies: the interpolated exact solver or the solver itself.
    assert!(matches!(
        choose_model(&b, 0.0, 1e-4).name(),
        "young-laplace-table" | "young-laplace"
    ));
    assert_eq!(choose_model(&b, 0.0, 1e-7).name(), "young-laplace");
}

/// Nearly equal spheres (1e-9 ≤ 1 − R₁/R₂ < 0.1) lie outside the closed forms' measured map:
/// even at a loose tolerance `auto` gives them to the table or the exact solver, while equal
/// spheres and R₂/R₁ = 2 may get a closed form.
#[test]
fn nearly_equal_spheres_get_no_closed_form() {
    let at = |r2: f64| {
        let b = Bridge::new(
            Geometry::sphere_sphere(1.0, r2).unwrap(),
            1e-3,
            ContactAngle::from_degrees(10.0).unwrap(),
            1.0,
        )
        .unwrap();
        choose_model(&b, 0.0, 0.5).name()
    };
    for r2 in [1.0 + 1e-8, 1.001, 1.1] {
        assert!(
            matches!(at(r2), "young-laplace-table" | "young-laplace"),
            "R2/R1 = {r2}: {}",
            at(r2)
        );
    }
    for r2 in [1.0, 2.0] {
        assert!(
            !matches!(at(r2), "young-laplace-table" | "young-laplace"),
            "R2/R1 = {r2}: {}",
            at(r2)
        );
    }
}
