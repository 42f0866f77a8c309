//! The exact Young–Laplace solver: independent ODE integration, refinement, limits.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

use cohesion::forces::capillary::model::CapillaryModelKind;
use cohesion::forces::capillary::rupture::lian_rupture_distance_m;
use cohesion::forces::capillary::young_laplace::{
    SeededPoint, TracedFamily, YoungLaplaceState, solve_at_gap, solve_family,
    solve_family_with_order, solve_seeded_at_gap,
};
use cohesion::forces::capillary::young_laplace_pressure::{
    ConstantPressureFamily, ConstantPressureState,
};
use cohesion::forces::capillary::young_laplace_seeds::SeedTable;
use cohesion::forces::{Bridge, CapillaryModel, ContactAngle, Geometry};
use std::f64::consts::{FRAC_PI_2, PI};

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
    integrate_meridian_two_angles(s, r2, deg, deg)
}

/// [`integrate_meridian`] with the contact angle `deg2` on the second solid.
fn integrate_meridian_two_angles(
    s: &YoungLaplaceState,
    r2: f64,
    deg: f64,
    deg2: f64,
) -> (f64, f64, f64, f64) {
    let th = deg.to_radians();
    let th2 = deg2.to_radians();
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
        (cap(1.0, b1), (phi - (PI / 2.0 - th2)).abs())
    } else {
        let beta2 = (r / r2).asin();
        (
            cap(1.0, b1) + cap(r2, beta2),
            (phi - (PI / 2.0 - th2 - beta2)).abs(),
        )
    };
    let c = r * phi.cos() - 0.5 * p * r * r;
    (z, volume_integral - caps, c, angle_err)
}

/// The folds of the families of `bridge(r2, v, θ)` over the given angles (degrees).
fn folds_over(r2: f64, v: f64, degrees: impl Iterator<Item = i32>) -> Vec<f64> {
    degrees
        .map(|deg| {
            solve_family(&bridge(r2, v, f64::from(deg)))
                .unwrap_or_else(|e| panic!("R2 {r2} V {v} θ {deg}: {e}"))
                .fold
                .gap
        })
        .collect()
}

/// Relative second differences of `values` (sampled every `step` degrees from `first`) below
/// `tolerance`: no kink, no jump.
fn assert_smooth(values: &[f64], first: i32, step: i32, tolerance: f64, what: &str) {
    for (k, w) in values.windows(3).enumerate() {
        let kink = (w[0] - 2.0 * w[1] + w[2]).abs() / w[1];
        let at = first + step * k as i32;
        assert!(
            kink < tolerance,
            "{what}: {w:?} at {at}..{}° (second difference {kink:.1e})",
            at + 2 * step
        );
    }
}

/// `s` (θ₁ on sphere 1, θ₂ on the second solid, volume `v`) satisfies the independently
/// integrated ODE: first integral at the far contact line, volume and contact angle.
fn assert_on_the_ode(s: &YoungLaplaceState, r2: f64, v: f64, deg: f64, deg2: f64) {
    let (_, vol, c_end, angle_err) = integrate_meridian_two_angles(s, r2, deg, deg2);
    assert!(
        (c_end - s.first_integral).abs() < 1e-5 * s.first_integral.abs().max(1e-2),
        "R2 {r2} V {v} {deg}°/{deg2}° at H {}: C {c_end} vs {}",
        s.gap,
        s.first_integral
    );
    assert!((vol / v - 1.0).abs() < 1e-4, "volume {vol} vs {v}");
    assert!(angle_err < 1e-3, "contact angle error {angle_err}");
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
        // The solver's default rule (20 points) against 128 points.
        let a = solve_family(&b).unwrap();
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

/// The toroidal volume: the expanded antiderivative where it is well conditioned, the cylinder
/// as the meridian straightens (β + θ → 90°), and no spurious bridge from rounding there.
#[test]
fn toroidal_volume_is_exact_and_stable_as_the_meridian_straightens() {
    use cohesion::forces::capillary::toroidal::toroidal_shape;
    let spheres = Geometry::sphere_sphere(1.0, 1.0).unwrap();
    let cap = |h: f64| PI * h * h * (3.0 - h) / 3.0;
    let gap = 0.05;
    let shape = |theta: f64, beta: f64| {
        toroidal_shape(
            spheres,
            ContactAngle::from_radians(theta).unwrap(),
            beta,
            gap,
        )
        .unwrap()
    };
    // Moderate shape: the textbook antiderivative of π∫(a − √(ρ² − u²))² du.
    let (theta, beta) = (20f64.to_radians(), 0.3);
    let s = shape(theta, beta);
    let (rho, a) = (s.meridian_radius_m, s.neck_radius_m + s.meridian_radius_m);
    let prim = |u: f64| {
        let f = 0.5 * u * (rho * rho - u * u).sqrt() + 0.5 * rho * rho * (u / rho).asin();
        (a * a + rho * rho) * u - 2.0 * a * f - u.powi(3) / 3.0
    };
    let u = rho * (beta + theta).cos();
    let textbook = PI * (prim(u) - prim(-u)) - 2.0 * cap(1.0 - beta.cos());
    assert!(
        (s.volume_m3 / textbook - 1.0).abs() < 1e-12,
        "{} vs {textbook}",
        s.volume_m3
    );
    // Almost straight: the cylinder of radius sinβ between the contact lines.
    let theta = 70f64.to_radians();
    let beta = (FRAC_PI_2 - theta) * (1.0 - 1e-9);
    let s = shape(theta, beta);
    let h_cap = 1.0 - beta.cos();
    let cylinder = PI * beta.sin().powi(2) * (gap + 2.0 * h_cap) - 2.0 * cap(h_cap);
    assert!(
        (s.volume_m3 / cylinder - 1.0).abs() < 1e-6,
        "{} vs {cylinder}",
        s.volume_m3
    );
    // A bridge too large for any toroidal shape at small gaps is refused there (rounding near
    // the cylinder used to give isolated spurious roots at H = 0.09 and 0.18 for 1:4 spheres,
    // V = 0.1 R*³, θ = 70°; genuine toroidal shapes appear from H ≈ 0.34 on).
    let b = Bridge::new(
        Geometry::sphere_sphere(1.0, 4.0).unwrap(),
        0.1 * 1.6f64.powi(3),
        ContactAngle::from_degrees(70.0).unwrap(),
        1.0,
    )
    .unwrap();
    for k in 0..=60 {
        let h = 0.005 * f64::from(k);
        assert!(
            CapillaryModelKind::Toroidal.force(&b, h).is_err(),
            "H = {h}"
        );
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

/// The fold (rupture of the traced family) is a smooth function of the contact angle: a step of
/// the continuation that jumps across the fold to a distant part of the curve shows up as a kink
/// of 5–50 % in H_fold(θ) (earlier versions had them in about 9 % of the families of this grid).
#[test]
fn the_fold_is_a_smooth_function_of_the_contact_angle() {
    for r2 in [1.0, 2.0, 100.0, f64::INFINITY] {
        for v in [1e-6, 1e-4, 1e-2] {
            let what = format!("R2 {r2} V {v}: H_fold");
            assert_smooth(&folds_over(r2, v, 0..=74), 0, 1, 3e-3, &what);
        }
    }
}

#[test]
fn near_90_degrees_unequal_spheres_and_the_plane_trace_smoothly_and_satisfy_the_ode() {
    // Within a few degrees of 90° a neck or bulge crosses a contact line on the way to rupture;
    // the meridian is integrated in its phase there, so the family passes through smoothly (this
    // grid failed at 24 of its 252 angles and had a silent 60 % jump in H_fold before).
    for r2 in [2.0, 4.0, f64::INFINITY] {
        for v in [1e-6, 1e-4, 1e-3, 1e-2] {
            let what = format!("R2 {r2} V {v}: H_fold");
            assert_smooth(&folds_over(r2, v, 80..=100), 80, 1, 1e-3, &what);
            for deg in [85.0, 90.0, 95.0] {
                let f = TracedFamily::new(&bridge(r2, v, deg)).unwrap();
                let s = f.at_gap(0.5 * f.rupture_distance_m()).unwrap().unwrap();
                assert_on_the_ode(&s, r2, v, deg, deg);
            }
        }
    }
    // Families where a long continuation step used to land on a nearby branch and report a
    // fold 14–41 % too long at one angle (now such steps have their midpoint checked).
    for (r2, v, from, to) in [
        (4.0, 1e-5, 74, 86),
        (2.0, 1e-4, 74, 84),
        (1.001, 0.3, 64, 76),
    ] {
        let what = format!("R2 {r2} V {v}: H_fold");
        assert_smooth(&folds_over(r2, v, from..=to), from, 1, 1e-3, &what);
    }
}

// ---- The exact constant-pressure (Kelvin) family ----

fn geometry(r2: f64) -> Geometry {
    if r2.is_infinite() {
        Geometry::sphere_plane(1.0).unwrap()
    } else {
        Geometry::sphere_sphere(1.0, r2).unwrap()
    }
}

fn kelvin_family(r2: f64, deg: f64, kelvin_over_r1: f64) -> ConstantPressureFamily {
    ConstantPressureFamily::from_kelvin_radius(geometry(r2), angle(deg), kelvin_over_r1).unwrap()
}

fn angle(deg: f64) -> ContactAngle {
    ContactAngle::from_degrees(deg).unwrap()
}

/// The constant-pressure state as the fixed-volume state type the ODE check takes.
fn as_state(s: &ConstantPressureState, pressure: f64) -> YoungLaplaceState {
    YoungLaplaceState {
        beta1_rad: s.beta1_rad,
        second: s.second,
        pressure,
        first_integral: s.first_integral,
        gap: s.gap,
        neck_radius: s.neck_radius,
        volume_residual: 0.0,
    }
}

#[test]
fn constant_pressure_bridges_satisfy_the_ode_integrated_independently() {
    for (r2, deg, rk) in [
        (1.0, 10.0, -0.05),
        (3.0, 20.0, -0.02),
        (f64::INFINITY, 30.0, -0.01),
        (f64::INFINITY, 60.0, -0.1),
    ] {
        let f = kelvin_family(r2, deg, rk);
        assert_family_satisfies_the_ode(&f, r2, deg, &[0.0, 0.5, 0.9]);
    }
}

/// The constant-pressure bridges of `f` at these fractions of its rupture distance against the
/// independent RK4 integration: first integral at the far contact line, volume, contact angle.
fn assert_family_satisfies_the_ode(f: &ConstantPressureFamily, r2: f64, deg: f64, fracs: &[f64]) {
    for &frac in fracs {
        let s = f.at_gap(frac * f.rupture_distance_m()).unwrap().unwrap();
        let (_z_end, vol, c_end, angle_err) =
            integrate_meridian(&as_state(&s, f.pressure()), r2, deg);
        assert!(
            (c_end / s.first_integral - 1.0).abs() < 1e-5,
            "R2 {r2} θ {deg} at H/Hr {frac}: C {c_end} vs {}",
            s.first_integral
        );
        assert!(
            (vol / s.volume - 1.0).abs() < 1e-4,
            "volume {vol} vs {}",
            s.volume
        );
        assert!(angle_err < 1e-3, "contact angle error {angle_err}");
    }
}

/// Large bridges at large angles have a positive Laplace pressure, and their constant-pressure
/// families live on a narrow window of filling angles next to contact (these three used to be
/// refused: no contact found by the scan, or the first step already past the fold). Each is
/// checked against the independent ODE integration and starts from the fixed-volume bridge.
#[test]
fn positive_pressure_families_through_large_bridges_satisfy_the_ode() {
    for (r2, v, deg) in [
        (1.0, 0.1, 60.0),
        (1.0, 0.1, 70.0),
        (4.0, 0.1 * 1.6f64.powi(3), 60.0),
    ] {
        let b = bridge(r2, v, deg);
        let fixed = solve_family(&b).unwrap().contact;
        assert!(fixed.pressure > 0.0);
        let f = ConstantPressureFamily::through_contact(&b)
            .unwrap_or_else(|e| panic!("{r2} {v} {deg}: {e}"));
        assert!((f.contact().first_integral / fixed.first_integral - 1.0).abs() < 1e-9);
        assert!(f.rupture_distance_m() > 0.0);
        assert_family_satisfies_the_ode(&f, r2, deg, &[0.0, 0.5, 0.9, 1.0]);
    }
}

#[test]
fn every_fixed_volume_bridge_near_contact_lies_on_the_constant_pressure_family_of_its_pressure() {
    for (r2, v, deg) in [
        (f64::INFINITY, 1e-3, 20.0),
        (1.0, 1e-2, 40.0),
        (3.0, 1e-3, 10.0),
        (1.0, 1e-5, 0.0),
    ] {
        let b = bridge(r2, v, deg);
        let fixed = TracedFamily::new(&b).unwrap();
        for frac in [0.0, 0.1, 0.3] {
            let h = frac * fixed.rupture_distance_m();
            let s = fixed.at_gap(h).unwrap().unwrap();
            let cp = ConstantPressureFamily::new(geometry(r2), angle(deg), s.pressure).unwrap();
            let q = cp.at_gap(h).unwrap().unwrap();
            assert!(
                (q.first_integral / s.first_integral - 1.0).abs() < 1e-9,
                "{r2} {v} {deg} at {frac}: C {} vs {}",
                q.first_integral,
                s.first_integral
            );
            assert!(
                (q.volume / v - 1.0).abs() < 1e-9,
                "volume {} vs {v}",
                q.volume
            );
        }
        // The model built from the bridge coincides with the fixed-volume solver at contact.
        let m = CapillaryModelKind::YoungLaplaceConstantPressure
            .force(&b, 0.0)
            .unwrap();
        let e = CapillaryModelKind::YoungLaplace.force(&b, 0.0).unwrap();
        assert!((m.force_n / e.force_n - 1.0).abs() < 1e-10);
    }
}

/// Relative errors of seed Eq. 3-6 (F = 2πγR*(cosθ − H/(2|r_K|)), rupture 2|r_K|cosθ) at
/// contact, at half the exact rupture distance, and of the rupture distance.
fn kelvin_errors(r2: f64, deg: f64, rk: f64) -> (f64, f64, f64) {
    let f = kelvin_family(r2, deg, rk);
    let r_star = geometry(r2).harmonic_radius_m();
    let c = angle(deg).cos();
    let eq36 = |h: f64| r_star * (c - h / (2.0 * rk.abs()));
    let half = 0.5 * f.rupture_distance_m();
    let mid = f.at_gap(half).unwrap().unwrap().first_integral;
    (
        2.0 * f.contact().first_integral / (2.0 * eq36(0.0)) - 1.0,
        2.0 * mid / (2.0 * eq36(half)) - 1.0,
        f.rupture_distance_m() / (2.0 * rk.abs() * c) - 1.0,
    )
}

#[test]
fn kelvin_menisci_tend_to_seed_eq_3_6_with_the_square_root_and_cube_root_rates() {
    // Derjaguin limit r_K/R → 0: the force error falls as (|r_K|/R)^(1/2) and the rupture
    // distance error as (|r_K|/R)^(1/3): ratios √10 and 10^(1/3) per decade.
    for (r2, deg) in [(f64::INFINITY, 0.0), (1.0, 30.0), (1000.0, 60.0)] {
        let (c6, m6, r6) = kelvin_errors(r2, deg, -1e-6);
        let (c7, m7, r7) = kelvin_errors(r2, deg, -1e-7);
        assert!(
            c7 < 0.0 && c7.abs() < 6e-4 && m7.abs() < 1e-3 && r7.abs() < 1e-2,
            "{c7} {m7} {r7}"
        );
        assert!(
            (c6 / c7 / 10f64.sqrt() - 1.0).abs() < 0.01,
            "contact rate {}",
            c6 / c7
        );
        assert!(
            (m6 / m7 / 10f64.sqrt() - 1.0).abs() < 0.05,
            "mid-range rate {}",
            m6 / m7
        );
        assert!(
            (r6 / r7 / 10f64.cbrt() - 1.0).abs() < 0.02,
            "rupture rate {}",
            r6 / r7
        );
    }
    // The force error in units of √(|r_K|/R*) is the same for a plane and for equal spheres.
    let (plane, _, _) = kelvin_errors(f64::INFINITY, 0.0, -1e-6);
    let (spheres, _, _) = kelvin_errors(1.0, 0.0, -1e-6);
    assert!((plane / (1e-6f64 / 2.0).sqrt() / (spheres / 1e-6f64.sqrt()) - 1.0).abs() < 0.01);
}

#[test]
fn constant_pressure_force_falls_as_the_gap_opens_and_radii_commute() {
    // (The volume need not fall: at θ = 40° between spheres 1:4 it first grows a little as the
    // meniscus lengthens faster than its contact lines retreat.)
    for (r2, deg, rk) in [
        (1.0, 0.0, -1e-3),
        (4.0, 40.0, -0.01),
        (f64::INFINITY, 70.0, -1e-4),
    ] {
        let f = kelvin_family(r2, deg, rk);
        let rupture = f.rupture_distance_m();
        let mut last = *f.contact();
        for k in 1..=20 {
            let s = f.at_gap(rupture * k as f64 / 20.0).unwrap().unwrap();
            assert!(
                s.first_integral < last.first_integral && s.volume > 0.0,
                "{r2} {deg} {rk} at {k}/20: C {} after {}",
                s.first_integral,
                last.first_integral,
            );
            last = s;
        }
        assert!(f.at_gap(rupture * 1.0001).unwrap().is_none());
    }
    let a = ConstantPressureFamily::from_kelvin_radius(
        Geometry::sphere_sphere(1.0, 3.0).unwrap(),
        angle(20.0),
        -0.01,
    )
    .unwrap();
    let b = ConstantPressureFamily::from_kelvin_radius(
        Geometry::sphere_sphere(3.0, 1.0).unwrap(),
        angle(20.0),
        -0.01,
    )
    .unwrap();
    assert_eq!(a, b);
}

#[test]
fn constant_pressure_hard_cases_and_errors() {
    // |r_K|/R = 1e-9 (P = −1e9), θ = 0 and 89°, R1/R2 = 1e-3: converged, finite, Eq. 3-6 close.
    for (r2, deg) in [(f64::INFINITY, 0.0), (f64::INFINITY, 89.0), (1000.0, 45.0)] {
        let f = kelvin_family(r2, deg, -1e-9);
        let c = f.contact().first_integral;
        let eq36 = geometry(r2).harmonic_radius_m() * angle(deg).cos();
        // The error coefficient grows towards 90° (3.8e-5 at 80°, see the rate test).
        let tolerance = if deg > 80.0 { 1e-3 } else { 1e-4 };
        assert!(
            (c / eq36 - 1.0).abs() < tolerance,
            "{r2} {deg}: {c} vs {eq36}"
        );
        // The edge of rupture: finite, positive, and within a few % of the fold's force.
        let s = f.at_gap(0.9999 * f.rupture_distance_m()).unwrap().unwrap();
        assert!(s.first_integral > 0.0);
        assert!(
            (s.first_integral - f.fold().first_integral).abs() < 0.02 * c,
            "{r2} {deg}: C(0.9999 H_rup) {} vs C(fold) {} (contact {c})",
            s.first_integral,
            f.fold().first_integral
        );
    }
    let g = Geometry::sphere_plane(1.0).unwrap();
    for rk in [0.0, f64::NAN, f64::INFINITY] {
        assert!(ConstantPressureFamily::from_kelvin_radius(g, angle(10.0), rk).is_err());
    }
    assert!(ConstantPressureFamily::from_kelvin_radius(g, angle(90.0), -1e-3).is_err());
    assert!(ConstantPressureFamily::from_kelvin_radius(g, angle(120.0), -1e-3).is_err());
    let f = kelvin_family(f64::INFINITY, 10.0, -1e-3);
    assert!(f.at_gap(-1e-9).is_err() && f.at_gap(f64::NAN).is_err());
    assert_eq!(f.force_n(0.07, 1.0).unwrap(), 0.0);
}

// ---- Symmetry breaking of equal spheres ----

#[test]
fn equal_spheres_at_large_angles_rupture_at_the_symmetry_breaking_point() {
    // (The 1.001 pairs at 70° V 1e-2 and 48° V 0.1 used to jump to the far symmetric fold: the
    // trace that may not reverse the raw tangent compared it with the tangent oriented towards
    // larger gaps, so it gave up at the first step whenever that orientation flipped it.)
    for (deg, v, below_lo, below_hi) in [
        (40.0, 1e-3, 0.01, 0.04),
        (48.0, 1e-1, 0.06, 0.08),
        (60.0, 1e-2, 0.10, 0.16),
        (70.0, 1e-2, 0.18, 0.22),
        (70.0, 1e-3, 0.16, 0.22),
        (80.0, 1e-4, 0.24, 0.30),
    ] {
        let b = bridge(1.0, v, deg);
        let f = solve_family(&b).unwrap();
        let bp = f.branch_point.expect("a branch point");
        let below = 1.0 - bp.gap / f.fold.gap;
        assert!(
            (below_lo..below_hi).contains(&below),
            "{deg}° V {v}: branch point {} vs fold {} ({below})",
            bp.gap,
            f.fold.gap
        );
        // The branch point is a symmetric bridge, of the right volume.
        assert!((bp.beta1_rad - bp.second).abs() < 1e-5 * bp.beta1_rad);
        assert!(bp.volume_residual.abs() < 1e-9);
        // It is the rupture: a force just before it, none just after.
        let m = CapillaryModelKind::YoungLaplace;
        // (The model locates it from the seed table: the same point to the noise of λ.)
        assert!((m.rupture_distance_m(&b).unwrap() / bp.gap - 1.0).abs() < 1e-9);
        assert!(m.force(&b, 0.999 * bp.gap).unwrap().force_n > 0.0);
        assert!(m.force(&b, 1.001 * bp.gap).unwrap().ruptured);
        // Independent check: a slightly unequal pair (the unfolded pitchfork) folds there.
        let near = solve_family(&bridge(1.001, v, deg)).unwrap();
        assert!(near.branch_point.is_none());
        assert!(
            (near.fold.gap / bp.gap - 1.0).abs() < 3e-3,
            "{deg}° V {v}: R2/R1 = 1.001 folds at {} vs branch point {}",
            near.fold.gap,
            bp.gap
        );
    }
}

#[test]
fn the_branch_point_is_located_and_smooth_up_to_and_beyond_90_degrees() {
    // Equal spheres: the rupture is the symmetry-breaking branch point from about 30° on; it is
    // refined on the symmetric curve (β₂ = β₁ imposed), past the exact-cylinder bridge near
    // 90° − β where the solver's variables are degenerate (this used to lose it for the larger
    // bridges at 70–90° and report the symmetric fold, 30–45 % too long).
    for v in [1e-4, 1e-2] {
        let bps: Vec<f64> = (30..=50)
            .map(|k| {
                let deg = f64::from(2 * k);
                let f = solve_family(&bridge(1.0, v, deg))
                    .unwrap_or_else(|e| panic!("V {v} θ {deg}: {e}"));
                f.branch_point
                    .unwrap_or_else(|| panic!("V {v} θ {deg}: no branch point"))
                    .gap
            })
            .collect();
        assert_smooth(&bps, 60, 2, 2e-3, &format!("V {v}: branch points"));
        for deg in [80.0, 88.0, 96.0] {
            let f = TracedFamily::new(&bridge(1.0, v, deg)).unwrap();
            let s = f.at_gap(0.5 * f.rupture_distance_m()).unwrap().unwrap();
            assert_on_the_ode(&s, 1.0, v, deg, deg);
        }
    }
}

#[test]
fn equal_spheres_at_small_angles_keep_the_symmetric_fold() {
    for v in [1e-4, 1e-3, 1e-2, 1e-1] {
        for deg in [0.0, 10.0, 20.0] {
            let f = solve_family(&bridge(1.0, v, deg)).unwrap();
            assert!(
                f.branch_point.is_none(),
                "{deg}° V {v}: {:?}",
                f.branch_point
            );
            assert_eq!(f.rupture_gap(), f.fold.gap);
        }
    }
}

#[test]
fn constant_pressure_work_is_the_integral_of_the_force_and_tends_to_eq_3_6() {
    use cohesion::forces::capillary::kelvin_meniscus::kelvin_meniscus_work_j;
    // Work against an independent midpoint rule on 4 000 gaps (from the asperity tops at 0.3 of
    // the rupture distance as well as from contact).
    let f = kelvin_family(f64::INFINITY, 20.0, -1e-3);
    let rupture = f.rupture_distance_m();
    for from in [0.0, 0.3 * rupture] {
        let n = 4000;
        let dh = (rupture - from) / n as f64;
        let midpoint: f64 = (0..n)
            .map(|k| f.force_n(1.0, from + (k as f64 + 0.5) * dh).unwrap() * dh)
            .sum();
        let w = f.work_of_separation_j(1.0, from).unwrap();
        assert!((w / midpoint - 1.0).abs() < 1e-4, "{w} vs {midpoint}");
    }
    assert_eq!(f.work_of_separation_j(1.0, 1.01 * rupture).unwrap(), 0.0);
    // Eq. 3-6 integrated overestimates the work, less and less as |r_K|/R → 0, as (|r_K|/R)^½.
    let mut last = f64::INFINITY;
    let mut excesses = Vec::new();
    for rk in [1e-4, 1e-6, 1e-8] {
        let g = geometry(f64::INFINITY);
        let exact = kelvin_family(f64::INFINITY, 0.0, -rk)
            .work_of_separation_j(1.0, 0.0)
            .unwrap();
        let eq36 = kelvin_meniscus_work_j(g, 1.0, angle(0.0), rk, 0.0).unwrap();
        let excess = eq36 / exact - 1.0;
        assert!(excess > 0.0 && excess < last, "|r_K|/R = {rk}: {excess}");
        last = excess;
        excesses.push(excess);
    }
    assert!(last < 1e-3, "{last}");
    // The coefficient the planner quotes for Eq. 3-6 (equal spheres, θ = 0: R* = R).
    let exact = kelvin_family(1.0, 0.0, -1e-6)
        .work_of_separation_j(1.0, 0.0)
        .unwrap();
    let eq36 = kelvin_meniscus_work_j(geometry(1.0), 1.0, angle(0.0), 1e-6, 0.0).unwrap();
    let coefficient = (eq36 / exact - 1.0) / 1e-6f64.sqrt();
    assert!(
        (coefficient / cohesion::perc::plan::EQ_3_6_WORK_EXCESS - 1.0).abs() < 0.05,
        "{coefficient}"
    );
    assert!(
        (excesses[1] / excesses[2] / 10.0 - 1.0).abs() < 0.05,
        "{excesses:?}"
    );
}

// ---- A different contact angle on each solid ----

#[test]
fn two_contact_angles_satisfy_the_ode_and_the_mirror_and_plane_limits() {
    // Independent RK4 integration with θ₁ on sphere 1 and θ₂ at the far contact line.
    for (r2, v, deg, deg2) in [
        (f64::INFINITY, 1e-3, 10.0, 50.0),
        (2.0, 1e-3, 40.0, 15.0),
        (1.0, 1e-2, 20.0, 60.0),
    ] {
        let b = bridge(r2, v, deg);
        let f = TracedFamily::with_second_angle(&b, angle(deg2)).unwrap();
        for frac in [0.0, 0.5] {
            let s = f.at_gap(frac * f.rupture_distance_m()).unwrap().unwrap();
            let (_, vol, c_end, angle_err) = integrate_meridian_two_angles(&s, r2, deg, deg2);
            assert!(
                (c_end / s.first_integral - 1.0).abs() < 1e-5,
                "{r2} {deg}/{deg2} at {frac}: C {c_end} vs {}",
                s.first_integral
            );
            assert!((vol / v - 1.0).abs() < 1e-4, "volume {vol} vs {v}");
            assert!(angle_err < 1e-3, "contact angle error {angle_err}");
        }
    }
    // A plane at θ₂ = 90° is the mirror plane of equal spheres (half the volume, half the gap):
    // the same contact force and half the fold, to the solvers' tolerance.
    let full = solve_family(&bridge(1.0, 2e-3, 20.0)).unwrap();
    let half = bridge(f64::INFINITY, 1e-3, 20.0);
    let mirror = TracedFamily::with_second_angle(&half, angle(90.0)).unwrap();
    let m = mirror.family();
    assert!(
        (m.contact.first_integral / full.contact.first_integral - 1.0).abs() < 1e-8,
        "{} vs {}",
        m.contact.first_integral,
        full.contact.first_integral
    );
    assert!(
        (2.0 * m.fold.gap / full.fold.gap - 1.0).abs() < 1e-8,
        "{} vs {}",
        m.fold.gap,
        full.fold.gap
    );
    // A very large second sphere tends to the plane, angles and all.
    let plane =
        TracedFamily::with_second_angle(&bridge(f64::INFINITY, 1e-4, 30.0), angle(60.0)).unwrap();
    let big = TracedFamily::with_second_angle(&bridge(1e4, 1e-4, 30.0), angle(60.0)).unwrap();
    assert!(
        (big.family().contact.first_integral / plane.family().contact.first_integral - 1.0).abs()
            < 1e-3
    );
    // Both solids hydrophobic (sphere 100°, plane 120°): the ODE holds there too. Above 150° the
    // solver refuses: a typed error.
    let wet = bridge(f64::INFINITY, 1e-3, 100.0);
    let hydrophobic = TracedFamily::with_second_angle(&wet, angle(120.0)).unwrap();
    let s = hydrophobic
        .at_gap(0.5 * hydrophobic.rupture_distance_m())
        .unwrap()
        .unwrap();
    let (_z, vol, c_end, angle_err) =
        integrate_meridian_two_angles(&s, f64::INFINITY, 100.0, 120.0);
    assert!(
        (c_end / s.first_integral - 1.0).abs() < 1e-5,
        "{c_end} vs {}",
        s.first_integral
    );
    assert!((vol / 1e-3 - 1.0).abs() < 1e-4 && angle_err < 1e-3);
    assert!(TracedFamily::with_second_angle(&half, angle(151.0)).is_err());
}

#[test]
fn a_wetting_and_a_non_wetting_solid_satisfy_the_ode() {
    // Angles on opposite sides of 90° (a hydrophilic sphere on a hydrophobic plane or sphere,
    // and the reverse): the meridian can pass a neck and then a bulge, or meet a solid at an
    // extremum on the way. Independent RK4 integration at contact, mid-range and near rupture.
    for (r2, v, deg, deg2) in [
        (f64::INFINITY, 1e-3, 20.0, 120.0),
        (f64::INFINITY, 1e-5, 5.0, 140.0),
        (2.0, 1e-3, 30.0, 110.0),
        (1.0, 1e-2, 10.0, 130.0),
        (1.0, 1e-3, 60.0, 120.0),
        (f64::INFINITY, 1e-2, 120.0, 20.0),
    ] {
        let b = bridge(r2, v, deg);
        let f = TracedFamily::with_second_angle(&b, angle(deg2))
            .unwrap_or_else(|e| panic!("{r2} {v} {deg}/{deg2}: {e}"));
        for frac in [0.0, 0.5, 0.95] {
            let s = f.at_gap(frac * f.rupture_distance_m()).unwrap().unwrap();
            assert_on_the_ode(&s, r2, v, deg, deg2);
        }
    }
}

#[test]
fn kelvin_menisci_with_two_angles_tend_to_the_mean_cosine_and_angles_follow_their_solids() {
    // Sphere at 20°, plate at 60°: Derjaguin limit 2πγR*((cos θ_s + cos θ_p)/2 − H/(2|r_K|)),
    // rupture at |r_K|(cos θ_s + cos θ_p) (physics.md §2.2's mean cosine).
    let (s, p) = (angle(20.0), angle(60.0));
    let mean = 0.5 * (s.cos() + p.cos());
    let f = ConstantPressureFamily::from_kelvin_radius_with_angles(
        geometry(f64::INFINITY),
        s,
        p,
        -1e-8,
    )
    .unwrap();
    let r_star = 2.0;
    assert!((f.contact().first_integral / (0.5 * r_star * 2.0 * mean) - 1.0).abs() < 3e-4);
    assert!((f.rupture_distance_m() / (1e-8 * 2.0 * mean) - 1.0).abs() < 1e-2);
    let half = 0.5 * f.rupture_distance_m();
    let expected = 0.5 * r_star * 2.0 * (mean - half / (2.0 * 1e-8));
    let got = f.at_gap(half).unwrap().unwrap().first_integral;
    assert!((got / expected - 1.0).abs() < 3e-3, "{got} vs {expected}");
    // Swapping the solids swaps the angles with them.
    let a = ConstantPressureFamily::from_kelvin_radius_with_angles(
        Geometry::sphere_sphere(1.0, 3.0).unwrap(),
        s,
        p,
        -1e-2,
    )
    .unwrap();
    let b = ConstantPressureFamily::from_kelvin_radius_with_angles(
        Geometry::sphere_sphere(3.0, 1.0).unwrap(),
        p,
        s,
        -1e-2,
    )
    .unwrap();
    assert_eq!(a, b);
    // Equal angles reproduce the one-angle family exactly.
    assert_eq!(
        ConstantPressureFamily::from_kelvin_radius_with_angles(geometry(1.0), s, s, -1e-3).unwrap(),
        kelvin_family(1.0, 20.0, -1e-3)
    );
}

/// One contact angle per solid through the `CapillaryModel` interface: the same answers as the
/// solver's explicit two-angle entry, the mean-cosine Derjaguin limit, the constant-pressure
/// family through the same contact bridge, closed forms refused, `auto` handing over.
#[test]
fn a_bridge_with_an_angle_per_solid_goes_to_the_exact_solvers() {
    use cohesion::forces::capillary::auto::choose_model;
    let exact = CapillaryModelKind::YoungLaplace;
    let plain = bridge(2.0, 1e-3, 20.0);
    // The same angle set twice changes nothing.
    let same = plain.with_second_contact_angle(angle(20.0));
    assert!(same.has_one_contact_angle());
    assert_eq!(
        exact.force(&same, 0.02).unwrap(),
        exact.force(&plain, 0.02).unwrap()
    );
    let two = plain.with_second_contact_angle(angle(50.0));
    let traced = TracedFamily::with_second_angle(&plain, angle(50.0)).unwrap();
    assert_eq!(
        exact.rupture_distance_m(&two).unwrap(),
        traced.rupture_distance_m()
    );
    for frac in [0.0, 0.3, 0.8] {
        let h = frac * traced.rupture_distance_m();
        let f = exact.force(&two, h).unwrap().force_n;
        let g = traced.force_n(1.0, h).unwrap();
        assert!((f / g - 1.0).abs() < 1e-9, "H/Hr {frac}: {f} vs {g}");
    }
    // The constant-pressure family through the same contact bridge starts at its force.
    let cp = CapillaryModelKind::YoungLaplaceConstantPressure;
    let f0 = cp.force(&two, 0.0).unwrap().force_n;
    assert!((f0 / traced.force_n(1.0, 0.0).unwrap() - 1.0).abs() < 1e-9);
    // Small bridges tend to the mean-cosine Derjaguin force 2πγR*(cosθ₁ + cosθ₂)/2, the error
    // falling as V^(1/4) (as with one angle): 3.2e-3 at V/R³ = 1e-8, 3.2e-4 at 1e-12.
    let derjaguin_error = |v: f64| {
        let tiny = bridge(f64::INFINITY, v, 20.0).with_second_contact_angle(angle(60.0));
        exact.force(&tiny, 0.0).unwrap().force_n / tiny.derjaguin_contact_force_n() - 1.0
    };
    let (e8, e12) = (derjaguin_error(1e-8), derjaguin_error(1e-12));
    assert!(
        e12.abs() < 5e-4 && (e8 / e12 - 10.0).abs() < 1.0,
        "{e8} {e12}"
    );
    // Closed forms take one angle and say so; auto with a tolerance hands over to the exact one.
    for m in CapillaryModelKind::ALL {
        if matches!(
            m,
            CapillaryModelKind::YoungLaplace | CapillaryModelKind::YoungLaplaceConstantPressure
        ) {
            continue;
        }
        if m == CapillaryModelKind::YoungLaplaceTable {
            // The table has one angle: it declines and the exact solver answers.
            assert_eq!(
                m.force(&two, 0.01).unwrap(),
                CapillaryModelKind::YoungLaplace.force(&two, 0.01).unwrap()
            );
            continue;
        }
        let e = m.force(&two, 0.01).unwrap_err().to_string();
        assert!(e.contains("20°") && e.contains("50°"), "{}: {e}", m.name());
        assert!(m.rupture_distance_m(&two).is_err());
    }
    assert_eq!(choose_model(&two, 0.01, 0.05), exact);
}

/// Contact angles above 90° (bulging, at contact repulsive bridges): the solution satisfies the
/// ODE, small bridges tend to the Derjaguin force 2πγR* cosθ (negative), and a slightly unequal
/// pair folds where equal spheres break symmetry.
#[test]
fn obtuse_contact_angles_satisfy_the_ode_and_the_limits() {
    for (r2, v, deg) in [
        (1.0, 1e-3, 100.0),
        (2.0, 1e-3, 120.0),
        (f64::INFINITY, 1e-3, 110.0),
        (1.0, 1e-2, 140.0),
    ] {
        let b = bridge(r2, v, deg);
        let family = TracedFamily::new(&b).unwrap_or_else(|e| panic!("{r2} {v} {deg}: {e}"));
        for frac in [0.0, 0.5, 0.95] {
            let h = frac * family.rupture_distance_m();
            let s = family.at_gap(h).unwrap().unwrap();
            let (_z_end, vol, c_end, angle_err) = integrate_meridian(&s, r2, deg);
            assert!(
                (c_end - s.first_integral).abs() < 1e-5 * s.first_integral.abs().max(1e-2),
                "{r2} {v} {deg} H/Hr {frac}: C {c_end} vs {}",
                s.first_integral
            );
            assert!((vol / v - 1.0).abs() < 1e-4, "volume {vol} vs {v}");
            assert!(angle_err < 1e-3, "contact angle error {angle_err}");
        }
    }
    for deg in [100.0, 120.0] {
        let c0 = |v: f64| {
            solve_family(&bridge(1.0, v, deg))
                .unwrap()
                .contact
                .first_integral
        };
        let derjaguin = f64::cos(deg.to_radians());
        let (e6, e10) = (c0(1e-6) / derjaguin - 1.0, c0(1e-10) / derjaguin - 1.0);
        assert!(
            e10.abs() < 1e-2 && e10.abs() < e6.abs(),
            "{deg}°: {e6} {e10}"
        );
        let eq = solve_family(&bridge(1.0, 1e-3, deg)).unwrap();
        let near = solve_family(&bridge(1.001, 1e-3, deg)).unwrap();
        let bp = eq.branch_point.expect("a branch point").gap;
        assert!(
            (near.fold.gap / bp - 1.0).abs() < 3e-3,
            "{deg}°: {} vs {bp}",
            near.fold.gap
        );
    }
}

/// The committed seed table is what the solver traces now (a stale table would only cost time,
/// but it should be regenerated with the solver: the command is in its header).
#[test]
fn the_committed_seed_table_is_the_solvers_own() {
    let table = SeedTable::committed().expect("the committed table parses");
    let nodes = [
        (0.0, -9.0, 0.0),
        (0.0, -4.0, 85.0),
        (0.01, -7.5, 40.0),
        (0.1, -5.0, 30.0),
        (0.5, -3.0, 45.0),
        (0.9, -1.0, 20.0),
        (0.2, -0.5, 70.0),
        (1.0, -6.0, 10.0),
        (1.0, -2.0, 50.0),
        (1.0, -9.0, 90.0),
        (0.0, -3.0, 120.0),
        (0.5, -6.0, 150.0),
    ];
    for (w, lv, deg) in nodes {
        let stored = table.node_values(w, lv, deg).unwrap();
        match SeedTable::trace_node_values(w, lv, deg) {
            None => assert_eq!(stored[0], 0.0, "node ({w}, {lv}, {deg}) no longer traces"),
            Some(now) => {
                for (k, (a, b)) in stored.iter().zip(&now).enumerate() {
                    assert!(
                        (a - b).abs() <= 1e-5 * a.abs().max(b.abs()) + 1e-9,
                        "node ({w}, {lv}, {deg}) value {k}: stored {a}, traced {b}"
                    );
                }
            }
        }
    }
    assert!(table.node_values(0.3, -3.0, 10.0).is_none());
}

/// Independent points solved from the seed table agree with the traced families to 1e-9, are
/// never a bridge beyond rupture nor ruptured below it, and serve most of the domain (random
/// points: plane, equal spheres, near-equal R₂/R₁ 1–1.11 up to 25°, unequal spheres R₂/R₁
/// 1.12–1000, V/R³ 1e-9 … 1, θ 0–80°, H from 0 to 1.1 H_rup).
#[test]
fn seeded_points_agree_with_the_traced_families_and_never_outlive_rupture() {
    let mut uniform = uniform_from(0x9e37_79b9_7f4a_7c15);
    let (mut total, mut served) = (0, 0);
    for _ in 0..300 {
        let g = uniform();
        let (r2, max_deg) = if g < 0.2 {
            (f64::INFINITY, 80.0)
        } else if g < 0.45 {
            (1.0, 80.0)
        } else if g < 0.55 {
            // Near-equal pairs: seeded below 25° (between the last unequal node and equal
            // spheres), where equal spheres have no branch point.
            (1.0 + 0.11 * uniform(), 25.0)
        } else {
            (10f64.powf(0.05 + 2.95 * uniform()), 80.0)
        };
        let geometry = geometry(r2);
        let v = 10f64.powf(-9.0 + 9.0 * uniform());
        let b = Bridge::new(geometry, v, angle(max_deg * uniform()), 1.0).unwrap();
        let Ok(traced) = TracedFamily::new(&b) else {
            continue;
        };
        total += 1;
        served += usize::from(seeded_agrees_with_trace(&b, &traced, 1.1 * uniform(), 0.0));
    }
    // Measured: 289 of 300 (the rest: equal spheres whose stable bridges pass the exact
    // cylinder, and nodes next to a family that does not trace).
    assert!(served * 100 >= 85 * total, "served {served} of {total}");
}

/// A uniform generator on [0, 1) (xorshift64) from `seed`.
fn uniform_from(mut state: u64) -> impl FnMut() -> f64 {
    move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Compares the seeded solver with the traced family at `fraction` of the rupture gap: the
/// force to 1e-9 (relative, with |C| floored at `c_floor`), β₁ to 1e-7, a located rupture to
/// 1e-9; never stable beyond rupture nor ruptured below it. Whether the point was served.
fn seeded_agrees_with_trace(
    b: &Bridge,
    traced: &TracedFamily,
    fraction: f64,
    c_floor: f64,
) -> bool {
    let h = fraction * traced.rupture_distance_m();
    match (
        solve_seeded_at_gap(b, h, 0.95).unwrap(),
        traced.at_gap(h).unwrap(),
    ) {
        (Some(SeededPoint::Stable(s)), Some(e)) => {
            assert!(
                (s.first_integral - e.first_integral).abs()
                    < 1e-9 * e.first_integral.abs().max(c_floor),
                "{b:?} at {fraction} H_rup: seeded {s:?}, traced {e:?}"
            );
            assert!((s.beta1_rad / e.beta1_rad - 1.0).abs() < 1e-7);
            true
        }
        (Some(SeededPoint::Ruptured { rupture_gap }), None) => {
            let traced_gap = traced.family().rupture_gap();
            assert!((rupture_gap / traced_gap - 1.0).abs() < 1e-9, "{b:?}");
            true
        }
        (None, _) => false,
        (seeded, exact) => panic!("{b:?} at {fraction} H_rup: seeded {seeded:?}, traced {exact:?}"),
    }
}

/// Hydrophobic solids (θ 90–150°): plane and unequal spheres are seeded too (the bridge
/// bulges, and pushes at contact), in agreement with the trace.
#[test]
fn seeded_points_at_hydrophobic_angles_agree_with_the_trace() {
    let mut uniform = uniform_from(0x2545_f491_4f6c_dd1d);
    let (mut total, mut served) = (0, 0);
    for _ in 0..80 {
        let r2 = if uniform() < 0.4 {
            f64::INFINITY
        } else {
            10f64.powf(0.05 + 2.95 * uniform())
        };
        let v = 10f64.powf(-9.0 + 9.0 * uniform());
        let b = Bridge::new(geometry(r2), v, angle(90.0 + 60.0 * uniform()), 1.0).unwrap();
        let Ok(traced) = TracedFamily::new(&b) else {
            continue;
        };
        total += 1;
        // The first integral changes sign at these angles: its error is taken relative to at
        // least 1e-3.
        served += usize::from(seeded_agrees_with_trace(&b, &traced, 1.1 * uniform(), 1e-3));
    }
    // Measured: 79 of 80.
    assert!(served * 100 >= 85 * total, "served {served} of {total}");
}

/// The model solves a point from the seed table where it can (near rupture after locating the
/// fold or branch point) and from the trace elsewhere; both give the traced family's force, a
/// repeated call gives the same bits, and the force at the model's rupture distance is that of
/// the last stable bridge.
#[test]
fn the_exact_model_seeds_points_and_locates_their_rupture() {
    let model = CapillaryModelKind::YoungLaplace;
    let b = Bridge::new(geometry(3.0), 2e-4, angle(35.0), 0.07).unwrap();
    let traced = TracedFamily::new(&b).unwrap();
    let rupture = traced.rupture_distance_m();
    assert!(
        solve_seeded_at_gap(&b, 0.4 * rupture, 0.95)
            .unwrap()
            .is_some()
    );
    for fraction in [0.4, 0.0, 0.7, 0.97, 1.01] {
        let h = fraction * rupture;
        let f = model.force(&b, h).unwrap();
        assert_eq!(model.force(&b, h).unwrap(), f);
        let exact = traced.force_n(0.07, h).unwrap();
        if fraction > 1.0 {
            assert!(f.ruptured && f.force_n == 0.0);
        } else {
            assert!(
                (f.force_n / exact - 1.0).abs() < 1e-10,
                "{fraction}: {f:?} vs {exact}"
            );
        }
    }
    // Equal spheres beyond their branch point: the seeded solver locates it.
    let equal = Bridge::new(geometry(1.0), 3e-4, angle(50.0), 0.07).unwrap();
    let traced = TracedFamily::new(&equal).unwrap();
    let bp = traced.family().branch_point.unwrap().gap;
    let Some(SeededPoint::Ruptured { rupture_gap }) =
        solve_seeded_at_gap(&equal, 1.02 * bp, 0.95).unwrap()
    else {
        panic!("not located");
    };
    assert!((rupture_gap / bp - 1.0).abs() < 1e-9);
    assert!(model.force(&equal, 1.02 * bp).unwrap().ruptured);
    let r = model.rupture_distance_m(&equal).unwrap();
    assert!(model.force(&equal, r).unwrap().force_n > 0.0);
    // Different angles on the two solids: declined, traced.
    let two = b.with_second_contact_angle(angle(50.0));
    let traced = TracedFamily::with_second_angle(&b, angle(50.0)).unwrap();
    let h = 0.5 * traced.rupture_distance_m();
    assert!(solve_seeded_at_gap(&two, h, 0.95).unwrap().is_none());
    assert_eq!(
        model.force(&two, h).unwrap().force_n,
        traced.force_n(0.07, h).unwrap()
    );
}

/// Two families whose trace was refused (a stalled continuation at R₂/R₁ = 2, V/R³ = 1e-3, 79°;
/// a failed corrector at R₂/R₁ = 4, V/R³ = 1e-5, 88°) are solved from the seed table: the model's
/// rupture distance is located, the force falls to it, and every bridge satisfies the ODE. Both
/// trace now (the first with the retry at a floored pressure scale, the second with the
/// adaptive contact homotopy) and agree with the seeds.
#[test]
fn families_the_trace_refused_are_solved_from_the_seed_table() {
    let model = CapillaryModelKind::YoungLaplace;
    for (r2, v, deg, traces) in [(2.0, 1e-3, 79.0, true), (4.0, 1e-5, 88.0, true)] {
        let b = bridge(r2, v, deg);
        let rupture = model.rupture_distance_m(&b).unwrap();
        match TracedFamily::new(&b) {
            Ok(traced) => {
                assert!(traces, "the trace now solves {r2} {v} {deg}");
                let r = traced.rupture_distance_m();
                assert!(
                    (r / rupture - 1.0).abs() < 1e-9,
                    "{r2} {v} {deg}: traced rupture {r} against the seeded {rupture}"
                );
            }
            Err(e) => assert!(!traces, "{r2} {v} {deg} no longer traces: {e}"),
        }
        let mut last = f64::INFINITY;
        for k in 0..=10 {
            let h = rupture * f64::from(k) / 10.0;
            let Some(SeededPoint::Stable(s)) = solve_seeded_at_gap(&b, h, 0.95).unwrap() else {
                panic!("{r2} {v} {deg} at {k}/10 of rupture: not served");
            };
            assert_on_the_ode(&s, r2, v, deg, deg);
            let f = model.force(&b, h).unwrap().force_n;
            assert!(
                f > 0.0 && f < last,
                "{r2} {v} {deg}: force must fall with the gap"
            );
            last = f;
        }
        assert!(model.force(&b, 1.001 * rupture).unwrap().ruptured);
    }
}

/// The hard case "H up to 0.9999 of rupture": the seeded solver serves the bridge at 0.999,
/// 0.9999 and 0.99999 of the rupture gap (after locating the fold or branch point, with the seed
/// anchored there) and agrees with the traced family.
#[test]
fn seeded_bridges_at_the_edge_of_rupture_agree_with_the_trace() {
    // (The last four were declined at 0.99999 in a random scan before the seed was anchored at
    // the located rupture — the table's seed alone is too far from the nearly folded bridge —
    // and the fourth still is without the anchoring; values rounded here.)
    for (r2, v, deg) in [
        (4.0, 1e-2, 40.0),
        (1000.0, 1e-8, 0.0),
        (1.0, 1e-3, 50.0),
        (f64::INFINITY, 1.36e-9, 38.3),
        (3.19, 0.173, 20.4),
        (1.0, 0.0252, 14.2),
        (f64::INFINITY, 0.0074, 42.65),
    ] {
        let b = bridge(r2, v, deg);
        let traced = TracedFamily::new(&b).unwrap();
        let rupture = traced.rupture_distance_m();
        for fraction in [0.999, 0.9999, 0.99999] {
            let h = fraction * rupture;
            let Some(SeededPoint::Stable(s)) = solve_seeded_at_gap(&b, h, 0.95).unwrap() else {
                panic!("{r2} {v} {deg} at {fraction} of rupture: not served");
            };
            let e = traced.at_gap(h).unwrap().unwrap();
            assert!(
                (s.first_integral / e.first_integral - 1.0).abs() < 1e-9,
                "{r2} {v} {deg} at {fraction}: {s:?} vs {e:?}"
            );
        }
    }
}
