//! Invariants of the force laws over wide log-uniform parameter ranges (proptest).

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

use cohesion::forces::capillary::energy_route::{
    EnergyRoute, sphere_plane_energy_route, sphere_sphere_energy_route,
};
use cohesion::forces::capillary::kelvin_meniscus::KelvinMeniscus;
use cohesion::forces::capillary::model::CapillaryModelKind;
use cohesion::forces::capillary::work::work_of_separation;
use cohesion::forces::vdw::sphere_plane::{sphere_plane_derjaguin, sphere_plane_full};
use cohesion::forces::vdw::sphere_sphere::{sphere_sphere_derjaguin, sphere_sphere_full};
use cohesion::forces::vdw::{VdwForm, VdwGeometry, evaluate_vdw};
use cohesion::forces::viscous::viscous_force_n;
use cohesion::forces::{Bridge, CapillaryModel, ContactAngle, Geometry};
use proptest::prelude::*;
use std::f64::consts::PI;

fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.log10()..hi.log10()).prop_map(|e| 10f64.powf(e))
}

fn angle(deg: f64) -> ContactAngle {
    ContactAngle::from_degrees(deg).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    /// H = 0, V → 0: sphere–sphere → 2πR*γcosθ, sphere–plane → 4πγRcosθ; the excess is the
    /// contact-line term, bounded by α(sinθ + α₁)/cosθ relative.
    #[test]
    fn derjaguin_limit_at_contact(
        r1 in log_uniform(1e-8, 1e-2), r2 in log_uniform(1e-8, 1e-2),
        v_rel in log_uniform(1e-20, 1e-12), deg in 0.0..80.0f64, gamma in log_uniform(1e-3, 0.1),
    ) {
        let t = angle(deg);
        let small = r1.min(r2);
        let v = v_rel * small.powi(3);
        let r_star = 2.0 * r1 * r2 / (r1 + r2);
        let (f, alpha1) = sphere_sphere_energy_route(r1, r2, v, t, gamma, 0.0).unwrap();
        let f0 = 2.0 * PI * r_star * gamma * t.cos();
        let alpha = alpha1 * small / r_star;
        let bound = alpha * (t.sin() + alpha1) / t.cos() + 1e-12;
        prop_assert!((f / f0 - 1.0).abs() <= bound, "ratio {} bound {}", f / f0, bound);
        prop_assert!(alpha1 < 1e-2);

        let (fp, _) = sphere_plane_energy_route(r1, v, t, gamma, 0.0).unwrap();
        let fp0 = 4.0 * PI * gamma * r1 * t.cos();
        prop_assert!((fp / fp0 - 1.0).abs() <= 0.02, "{}", fp / fp0);
        // Equal radii: sphere–plane / sphere–sphere → 2.
        let (fe, _) = sphere_sphere_energy_route(r1, r1, v, t, gamma, 0.0).unwrap();
        prop_assert!((fp / fe - 2.0).abs() <= 0.05, "{}", fp / fe);

        // The pressure-difference model has the same limits.
        let plane = Bridge::new(Geometry::sphere_plane(r1).unwrap(), v, t, gamma).unwrap();
        let pair = Bridge::new(Geometry::sphere_sphere(r1, r1).unwrap(), v, t, gamma).unwrap();
        let m = CapillaryModelKind::LaplaceConstantVolume;
        let lp = m.force(&plane, 0.0).unwrap().force_n;
        let ls = m.force(&pair, 0.0).unwrap().force_n;
        prop_assert!((lp / fp0 - 1.0).abs() <= 0.02);
        prop_assert!((ls / (2.0 * PI * gamma * r1 * t.cos()) - 1.0).abs() <= 0.02);
    }

    /// Exchanging R₁ and R₂ changes nothing, bit for bit.
    #[test]
    fn symmetric_in_the_two_radii(
        r1 in log_uniform(1e-9, 1e-2), r2 in log_uniform(1e-9, 1e-2),
        v_rel in log_uniform(1e-9, 1e-2), deg in 0.0..89.0f64, h_rel in 0.0..1.0f64,
    ) {
        let t = angle(deg);
        let v = v_rel * r1.min(r2).powi(3);
        let h = h_rel * v.cbrt();
        let a = sphere_sphere_energy_route(r1, r2, v, t, 0.03, h);
        let b = sphere_sphere_energy_route(r2, r1, v, t, 0.03, h);
        prop_assert_eq!(a, b);
        let hv = h.max(1e-10);
        prop_assert_eq!(sphere_sphere_full(1e-19, r1, r2, hv), sphere_sphere_full(1e-19, r2, r1, hv));
        prop_assert_eq!(sphere_sphere_derjaguin(1e-19, r1, r2, hv), sphere_sphere_derjaguin(1e-19, r2, r1, hv));
        let g1 = Geometry::sphere_sphere(r1, r2).unwrap();
        let g2 = Geometry::sphere_sphere(r2, r1).unwrap();
        prop_assert_eq!(viscous_force_n(g1, 1e-3, 1e-4, hv), viscous_force_n(g2, 1e-3, 1e-4, hv));
    }

    /// R₂ → ∞ tends continuously to the sphere–plane law (and equals it at R₂ = ∞).
    #[test]
    fn large_second_sphere_becomes_a_plane(
        r1 in log_uniform(1e-8, 1e-3), v_rel in log_uniform(1e-9, 1e-2),
        deg in 0.0..80.0f64, h_rel in 0.0..1.0f64,
    ) {
        let t = angle(deg);
        let v = v_rel * r1.powi(3);
        let h = h_rel * v.cbrt();
        let (plane, _) = sphere_plane_energy_route(r1, v, t, 0.03, h).unwrap();
        let (inf, _) = sphere_sphere_energy_route(r1, f64::INFINITY, v, t, 0.03, h).unwrap();
        prop_assert!((inf / plane - 1.0).abs() <= 1e-13, "{} vs {}", inf, plane);
        let mut previous = f64::INFINITY;
        for ratio in [1e3, 1e6, 1e9, 1e12] {
            let (f, _) = sphere_sphere_energy_route(r1, ratio * r1, v, t, 0.03, h).unwrap();
            let dev = (f / plane - 1.0).abs();
            prop_assert!(dev <= 4.0 / ratio, "ratio {}: {}", ratio, dev);
            prop_assert!(dev <= previous);
            previous = dev;
        }
        let hv = h.max(1e-3 * r1);
        let plane_vdw = sphere_plane_full(1e-19, r1, hv).unwrap();
        let big = sphere_sphere_full(1e-19, r1, 1e9 * r1, hv).unwrap();
        prop_assert!((big.force_n / plane_vdw.force_n - 1.0).abs() < 1e-7);
        prop_assert!((big.energy_j / plane_vdw.energy_j - 1.0).abs() < 1e-7);
    }

    /// A fixed-volume bridge pulls less the further the solids are apart, up to rupture.
    #[test]
    fn fixed_volume_force_does_not_increase_with_separation(
        r1 in log_uniform(1e-7, 1e-3), ratio in log_uniform(1e-3, 1.0),
        v_rel in log_uniform(1e-9, 1e-2), deg in 0.0..89.0f64, sphere_plane in any::<bool>(),
    ) {
        let t = angle(deg);
        let g = if sphere_plane { Geometry::sphere_plane(r1) } else { Geometry::sphere_sphere(r1, r1 * ratio) }.unwrap();
        let v = v_rel * g.smaller_radius_m().powi(3);
        let bridge = Bridge::new(g, v, t, 0.03).unwrap();
        let rupture = EnergyRoute.rupture_distance_m(&bridge).unwrap();
        let mut last = f64::INFINITY;
        for i in 0..=64 {
            let h = rupture * (i as f64 / 64.0);
            let f = EnergyRoute.force(&bridge, h).unwrap().force_n;
            prop_assert!(f <= last * (1.0 + 1e-12), "F rises at H = {}: {} > {}", h, f, last);
            prop_assert!(f > 0.0);
            last = f;
        }
        prop_assert_eq!(EnergyRoute.force(&bridge, rupture * 1.000001).unwrap().force_n, 0.0);
    }

    /// The work of separation is the integral of the force to rupture.
    #[test]
    fn work_of_separation_is_the_integral_of_the_force(
        r1 in log_uniform(1e-7, 1e-3), v_rel in log_uniform(1e-9, 1e-2),
        deg in 0.0..80.0f64, kelvin_nm in log_uniform(0.3, 20.0),
    ) {
        let t = angle(deg);
        let bridge = Bridge::new(Geometry::sphere_sphere(r1, r1).unwrap(), v_rel * r1.powi(3), t, 0.03).unwrap();
        let w = work_of_separation(&EnergyRoute, &bridge).unwrap();
        // Composite Simpson with 4000 panels as an independent estimate.
        let n = 4000;
        let step = w.rupture_distance_m / n as f64;
        let f = |h: f64| EnergyRoute.force(&bridge, h.min(w.rupture_distance_m)).unwrap().force_n;
        let mut s = f(0.0) + f(w.rupture_distance_m);
        for i in 1..n {
            s += f(i as f64 * step) * if i % 2 == 1 { 4.0 } else { 2.0 };
        }
        let simpson = s * step / 3.0;
        prop_assert!((w.work_j / simpson - 1.0).abs() < 1e-7, "{} vs {}", w.work_j, simpson);
        // Kelvin meniscus: E = 2πγR*·r·cos²θ exactly.
        let r = kelvin_nm * 1e-9;
        let wk = work_of_separation(&KelvinMeniscus::new(r).unwrap(), &bridge).unwrap();
        let exact = 2.0 * PI * 0.03 * r1 * r * t.cos().powi(2);
        prop_assert!((wk.work_j / exact - 1.0).abs() < 1e-9, "{} vs {}", wk.work_j, exact);
    }

    /// Full Hamaker forms tend to Derjaguin as H/R → 0: forces within 3H/R, energies within
    /// 3(H/R)(1 + |ln(H/R)|) (the energy's first correction is 2(H/R)ln(H/R)).
    #[test]
    fn full_vdw_tends_to_derjaguin(
        r1 in log_uniform(1e-8, 1e-2), r2 in log_uniform(1e-8, 1e-2), h_rel in log_uniform(1e-9, 1e-2),
    ) {
        let small = r1.min(r2);
        let h = h_rel * small;
        let full = sphere_sphere_full(1e-19, r1, r2, h).unwrap();
        let derj = sphere_sphere_derjaguin(1e-19, r1, r2, h).unwrap();
        prop_assert!((full.force_n / derj.force_n - 1.0).abs() <= 3.0 * h_rel);
        let log_bound = |x: f64| 3.0 * x * (1.0 + x.ln().abs());
        prop_assert!((full.energy_j / derj.energy_j - 1.0).abs() <= log_bound(h_rel));
        prop_assert!(full.force_n <= derj.force_n);
        let fp = sphere_plane_full(1e-19, r1, h).unwrap();
        let dp = sphere_plane_derjaguin(1e-19, r1, h).unwrap();
        prop_assert!((fp.force_n / dp.force_n - 1.0).abs() <= 3.0 * h / r1);
        prop_assert!((fp.energy_j / dp.energy_j - 1.0).abs() <= log_bound(h / r1));
    }

    /// Every finite valid input gives a finite output or a typed error; never NaN.
    #[test]
    fn outputs_are_finite_for_finite_inputs(
        r1 in log_uniform(1e-12, 1e3), r2 in log_uniform(1e-12, 1e3), v in log_uniform(1e-40, 1e3),
        deg in 0.0..=180.0f64, h in prop_oneof![Just(0.0), log_uniform(1e-300, 1e3)],
        a in -1e-18..1e-18f64, gamma in log_uniform(1e-4, 1.0),
    ) {
        let t = angle(deg);
        for g in [Geometry::sphere_plane(r1).unwrap(), Geometry::sphere_sphere(r1, r2).unwrap()] {
            let bridge = Bridge::new(g, v, t, gamma).unwrap();
            for m in CapillaryModelKind::ALL {
                if let Ok(f) = m.force(&bridge, h) {
                    prop_assert!(f.force_n.is_finite() && f.half_filling_angle_rad.is_finite());
                }
                if let Ok(s) = m.rupture_distance_m(&bridge) {
                    prop_assert!(s.is_finite() && s >= 0.0);
                }
            }
        }
        for geometry in [
            VdwGeometry::PlatePlate,
            VdwGeometry::SpherePlane { radius_m: r1 },
            VdwGeometry::SphereSphere { r1_m: r1, r2_m: r2 },
            VdwGeometry::CrossedCylinders { r1_m: r1, r2_m: r2 },
            VdwGeometry::ParallelCylinders { r1_m: r1, r2_m: r2 },
        ] {
            for form in [VdwForm::Full, VdwForm::Derjaguin] {
                if let Ok(w) = evaluate_vdw(geometry, form, a, h) {
                    prop_assert!(w.force_n.is_finite() && w.energy_j.is_finite());
                }
            }
        }
    }
}

#[test]
fn every_model_gives_zero_force_beyond_its_rupture_distance() {
    let bridge = Bridge::new(
        Geometry::sphere_sphere(25e-6, 25e-6).unwrap(),
        1e-18, // V/R³ = 6.4e-5: inside every model's domain (Willett starts at 1e-5)
        angle(15.0),
        0.03,
    )
    .unwrap();
    for m in CapillaryModelKind::ALL {
        let s = m
            .rupture_distance_m(&bridge)
            .unwrap_or_else(|e| panic!("{}: {e}", m.name()));
        assert!(s > 0.0);
        let f = m.force(&bridge, s * 1.001).unwrap();
        assert_eq!((f.force_n, f.ruptured), (0.0, true), "{}", m.name());
        assert!(m.force(&bridge, 0.0).unwrap().force_n > 0.0);
    }
}

fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        any::<f64>(),
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(0.0),
        Just(-0.0),
        Just(f64::MIN_POSITIVE),
        Just(5e-324),
        Just(f64::MAX),
        log_uniform(1e-12, 1e-3),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// Arbitrary f64 (NaN, ±inf, subnormals, ±0, extremes) into every law: Ok(finite) or a typed
    /// error, never a panic.
    #[test]
    fn arbitrary_inputs_never_panic_or_return_nan(
        x in proptest::collection::vec(any_f64(), 7),
    ) {
        let finite = |v: f64| -> Result<(), TestCaseError> {
            prop_assert!(v.is_finite(), "non-finite output {}", v);
            Ok(())
        };
        if let Ok(t) = ContactAngle::from_degrees(x[0]) {
            for g in [Geometry::sphere_plane(x[1]), Geometry::sphere_sphere(x[1], x[2])].into_iter().flatten() {
                if let Ok(b) = Bridge::new(g, x[3], t, x[4]) {
                    for m in CapillaryModelKind::ALL {
                        if let Ok(f) = m.force(&b, x[5]) { finite(f.force_n)?; finite(f.half_filling_angle_rad)?; }
                        if let Ok(s) = m.rupture_distance_m(&b) { finite(s)?; }
                    }
                    if let Ok(k) = KelvinMeniscus::new(x[6])
                        && let Ok(f) = k.force(&b, x[5])
                    {
                        finite(f.force_n)?;
                    }
                }
                if let Ok(f) = viscous_force_n(g, x[3], x[4], x[5]) { finite(f)?; }
            }
        }
        for geometry in [
            VdwGeometry::PlatePlate,
            VdwGeometry::SpherePlane { radius_m: x[1] },
            VdwGeometry::SphereSphere { r1_m: x[1], r2_m: x[2] },
            VdwGeometry::CrossedCylinders { r1_m: x[1], r2_m: x[2] },
            VdwGeometry::ParallelCylinders { r1_m: x[1], r2_m: x[2] },
        ] {
            for form in [VdwForm::Full, VdwForm::Derjaguin] {
                if let Ok(w) = evaluate_vdw(geometry, form, x[3], x[5]) {
                    finite(w.force_n)?;
                    finite(w.energy_j)?;
                }
            }
        }
    }
}
