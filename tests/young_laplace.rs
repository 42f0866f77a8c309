//! The exact Young–Laplace solver: independent ODE integration, refinement, limits.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

use cohesion::forces::capillary::model::CapillaryModelKind;
use cohesion::forces::capillary::rupture::lian_rupture_distance_m;
use cohesion::forces::capillary::young_laplace::{
    YoungLaplaceState, solve_at_gap, solve_family, solve_family_with_order,
};
use cohesion::forces::{Bridge, CapillaryModel, ContactAngle, Geometry};
use std::f64::consts::PI;

fn bridge(r2: f64, v: f64, deg: f64) -> Bridge {
    let g = if r2.is_infinite() {
        Geometry::sphere_plane(1.0).unwrap()
    } else {
        Geometry::sphere_sphere(1.0, r2).unwrap()
    };
    Bridge::new(g, v, ContactAngle::from_degrees(deg).unwrap(), 1.0).unwrap()
}

/// Integrates dr/ds = sinφ, dz/ds = cosφ, dφ/ds = cosφ/r − P (RK4, fine steps) from the contact
/// line on sphere 1 until the meridian reaches sphere 2 (or the plane), and returns
/// (gap, volume, force/(2πγR₁) at the far contact line, contact-angle error there).
fn integrate_meridian(s: &YoungLaplaceState, r2: f64, deg: f64) -> (f64, f64, f64, f64) {
    let th = deg.to_radians();
    let b1 = s.beta1_rad;
    let (mut r, mut z, mut phi) = (b1.sin(), -(1.0 - b1.cos()), th + b1 - PI / 2.0);
    let p = s.pressure;
    // Sphere 2's surface at radius r: z_s(r) = H + R₂ − √(R₂² − r²); the plane: z = H.
    let below_second = |r: f64, z: f64| {
        if r2.is_infinite() {
            z < s.gap
        } else {
            z < s.gap + r2 - (r2 * r2 - r * r).max(0.0).sqrt()
        }
    };
    let f = |r: f64, phi: f64| (phi.sin(), phi.cos(), phi.cos() / r - p);
    let mut volume_integral = 0.0;
    let ds = 2e-6 * (b1.sin() + s.gap);
    let mut steps = 0;
    while below_second(r, z) && steps < 20_000_000 {
        let (k1r, k1z, k1p) = f(r, phi);
        let (k2r, k2z, k2p) = f(r + 0.5 * ds * k1r, phi + 0.5 * ds * k1p);
        let (k3r, k3z, k3p) = f(r + 0.5 * ds * k2r, phi + 0.5 * ds * k2p);
        let (k4r, k4z, k4p) = f(r + ds * k3r, phi + ds * k3p);
        let dr = ds / 6.0 * (k1r + 2.0 * k2r + 2.0 * k3r + k4r);
        let dz = ds / 6.0 * (k1z + 2.0 * k2z + 2.0 * k3z + k4z);
        volume_integral += PI * (r + 0.5 * dr).powi(2) * dz;
        r += dr;
        z += dz;
        phi += ds / 6.0 * (k1p + 2.0 * k2p + 2.0 * k3p + k4p);
        steps += 1;
    }
    let cap = |radius: f64, beta: f64| {
        let h = radius * (1.0 - beta.cos());
        PI * h * h * (3.0 * radius - h) / 3.0
    };
    let (caps, angle_err) = if r2.is_infinite() {
        (cap(1.0, b1), (phi - (PI / 2.0 - th)).abs())
    } else {
        let beta2 = (r / r2).asin();
        (
            cap(1.0, b1) + cap(r2, beta2),
            (phi - (PI / 2.0 - th - beta2)).abs(),
        )
    };
    let c = r * phi.cos() - 0.5 * p * r * r;
    (z, volume_integral - caps, c, angle_err)
}

#[test]
fn quadrature_solution_satisfies_the_ode_integrated_independently() {
    // θ > 0: the meridian crosses the solid surface (at θ = 0 it only touches it).
    for (r2, v, deg) in [
        (1.0, 1e-4, 5.0),
        (1.0, 1e-2, 30.0),
        (3.0, 1e-3, 20.0),
        (f64::INFINITY, 1e-3, 10.0),
    ] {
        let b = bridge(r2, v, deg);
        let family = solve_family(&b).unwrap();
        for h in [0.0, 0.5 * family.fold.gap] {
            let (_, s) = solve_at_gap(&b, h).unwrap();
            let s = s.unwrap();
            let (_z_end, vol, c_end, angle_err) = integrate_meridian(&s, r2, deg);
            // The first integral at the far contact line equals the solver's force.
            assert!(
                (c_end / s.first_integral - 1.0).abs() < 1e-5,
                "{r2} {v} {deg} H {h}: C {c_end} vs {}",
                s.first_integral
            );
            assert!((vol / v - 1.0).abs() < 1e-4, "volume {vol} vs {v}");
            assert!(angle_err < 1e-3, "contact angle error {angle_err}");
            assert!(s.volume_residual.abs() < 1e-12);
        }
    }
}

#[test]
fn refinement_of_the_quadrature_changes_nothing() {
    for (r2, v, deg) in [
        (1.0, 1e-6, 0.0),
        (1.0, 1e-2, 40.0),
        (5.0, 1e-3, 20.0),
        (f64::INFINITY, 1e-4, 0.0),
        (f64::INFINITY, 1e-1, 30.0),
    ] {
        let b = bridge(r2, v, deg);
        let a = solve_family_with_order(&b, 64).unwrap();
        let c = solve_family_with_order(&b, 128).unwrap();
        assert!(
            (a.contact.first_integral / c.contact.first_integral - 1.0).abs() < 1e-11,
            "{r2} {v} {deg}: {} vs {}",
            a.contact.first_integral,
            c.contact.first_integral
        );
        assert!(
            (a.fold.gap / c.fold.gap - 1.0).abs() < 1e-8,
            "fold {} vs {}",
            a.fold.gap,
            c.fold.gap
        );
    }
}

#[test]
fn small_volumes_tend_to_the_derjaguin_limit() {
    for deg in [0.0, 30.0, 60.0] {
        let mut last = 1.0;
        for v in [1e-3, 1e-5, 1e-7, 1e-9] {
            let ss = solve_family(&bridge(1.0, v, deg))
                .unwrap()
                .contact
                .first_integral;
            let dev = (ss / deg.to_radians().cos() - 1.0).abs();
            assert!(dev < last, "deg {deg} V {v}: {dev} !< {last}");
            last = dev;
            let sp = solve_family(&bridge(f64::INFINITY, v, deg))
                .unwrap()
                .contact
                .first_integral;
            assert!(
                (sp / ss - 2.0).abs() < 20.0 * dev.max(1e-4),
                "sphere-plane/sphere-sphere {}",
                sp / ss
            );
        }
        assert!(last < 5e-3, "deg {deg}: {last}");
    }
}

#[test]
fn large_second_sphere_becomes_the_plane_and_radii_commute() {
    let plane = solve_family(&bridge(f64::INFINITY, 1e-4, 10.0)).unwrap();
    let big = solve_family(&bridge(1e6, 1e-4, 10.0)).unwrap();
    assert!((big.contact.first_integral / plane.contact.first_integral - 1.0).abs() < 1e-5);
    assert!((big.fold.gap / plane.fold.gap - 1.0).abs() < 1e-5);
    let g12 = Bridge::new(
        Geometry::sphere_sphere(1.0, 3.0).unwrap(),
        1e-3,
        ContactAngle::from_degrees(20.0).unwrap(),
        1.0,
    )
    .unwrap();
    let g21 = Bridge::new(
        Geometry::sphere_sphere(3.0, 1.0).unwrap(),
        1e-3,
        ContactAngle::from_degrees(20.0).unwrap(),
        1.0,
    )
    .unwrap();
    assert_eq!(solve_family(&g12).unwrap(), solve_family(&g21).unwrap());
}

#[test]
fn rupture_is_close_to_lian_for_small_angles_and_the_force_falls_to_it() {
    for (v, deg) in [(1e-6, 0.0), (1e-3, 0.0), (1e-3, 20.0)] {
        let b = bridge(1.0, v, deg);
        let s = CapillaryModelKind::YoungLaplace
            .rupture_distance_m(&b)
            .unwrap();
        let lian = lian_rupture_distance_m(v, b.contact_angle()).unwrap();
        assert!(
            (s / lian - 1.0).abs() < 0.05,
            "V {v} θ {deg}: {s} vs Lian {lian}"
        );
        let m = CapillaryModelKind::YoungLaplace;
        let mut last = f64::INFINITY;
        for k in 0..=8 {
            let f = m.force(&b, s * k as f64 / 8.0).unwrap().force_n;
            assert!(f > 0.0 && f < last, "force must fall with the gap");
            last = f;
        }
        assert_eq!(m.force(&b, s * 1.0001).unwrap().force_n, 0.0);
    }
}

#[test]
fn willett_fit_agrees_with_the_exact_solution_inside_its_fitted_range() {
    // Willett et al. fitted their closed form to numerical Young–Laplace bridges and report a few
    // per cent; an independent check of this solver.
    let m = CapillaryModelKind::Willett;
    for v in [1e-4, 1e-3, 1e-2] {
        for deg in [0.0, 20.0, 40.0] {
            let b = bridge(1.0, v, deg);
            let family = cohesion::forces::capillary::young_laplace::TracedFamily::new(&b).unwrap();
            for frac in [0.0, 0.25, 0.5] {
                let h = frac * family.rupture_distance_m();
                let exact = family.force_n(1.0, h).unwrap();
                let fit = m.force(&b, h).unwrap().force_n;
                assert!(
                    (fit / exact - 1.0).abs() < 0.05,
                    "V {v} θ {deg} H/Hr {frac}: Willett {fit} vs exact {exact}"
                );
            }
        }
    }
}

#[test]
fn toroidal_gorge_force_is_within_ten_per_cent_of_the_exact_solution_away_from_rupture() {
    let m = CapillaryModelKind::Toroidal;
    for (r2, v, deg) in [
        (1.0, 1e-5, 0.0),
        (1.0, 1e-3, 20.0),
        (1.0, 1e-2, 40.0),
        (f64::INFINITY, 1e-3, 10.0),
        (4.0, 1e-4, 30.0),
    ] {
        let b = bridge(r2, v, deg);
        let family = cohesion::forces::capillary::young_laplace::TracedFamily::new(&b).unwrap();
        for frac in [0.0, 0.25, 0.5, 0.75] {
            let h = frac * family.rupture_distance_m();
            let exact = family.force_n(1.0, h).unwrap();
            let t = m.force(&b, h).unwrap().force_n;
            assert!(
                (t / exact - 1.0).abs() < 0.10,
                "R2 {r2} V {v} θ {deg} H/Hr {frac}: toroidal {t} vs exact {exact}"
            );
        }
    }
}

#[test]
fn hard_cases_extreme_ratio_tiny_volume_and_the_edge_of_rupture() {
    let m = CapillaryModelKind::YoungLaplace;
    // R1/R2 = 1e-3: a fine on a coarse particle tends to the sphere-plane bridge.
    let fine = solve_family(&bridge(1000.0, 1e-4, 20.0)).unwrap();
    let plane = solve_family(&bridge(f64::INFINITY, 1e-4, 20.0)).unwrap();
    assert!((fine.contact.first_integral / plane.contact.first_integral - 1.0).abs() < 2e-3);
    // V/R³ = 1e-9: the Derjaguin limit within 0.3 %.
    let tiny = solve_family(&bridge(1.0, 1e-9, 10.0)).unwrap();
    assert!((tiny.contact.first_integral / 10f64.to_radians().cos() - 1.0).abs() < 3e-3);
    // H = 0.9999 of rupture: a finite force, and exactly 0 just beyond.
    for b in [
        bridge(1.0, 1e-3, 10.0),
        bridge(f64::INFINITY, 1e-3, 30.0),
        bridge(4.0, 1e-2, 20.0),
    ] {
        let s = m.rupture_distance_m(&b).unwrap();
        let near = m.force(&b, 0.9999 * s).unwrap();
        assert!(near.force_n > 0.0 && near.force_n.is_finite() && !near.ruptured);
        let fold = solve_family(&b).unwrap().fold.first_integral * 2.0 * std::f64::consts::PI;
        assert!(
            (near.force_n / fold - 1.0).abs() < 0.05,
            "F(0.9999 H_rup) {} vs F(fold) {fold}",
            near.force_n
        );
        assert_eq!(m.force(&b, 1.0001 * s).unwrap().force_n, 0.0);
    }
}
