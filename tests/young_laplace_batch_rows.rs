//! Rows of a random batch (`tools/random_capillary_batch.py 100000 1`) that the exact solver
//! refused, each solved now and checked against its neighbours in θ.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

use cohesion::forces::capillary::young_laplace::{YoungLaplace, solve_family};
use cohesion::forces::{Bridge, CapillaryModel, ContactAngle, Geometry};

fn equal_spheres(r_m: f64, v_m3: f64, deg: f64) -> Bridge {
    Bridge::new(
        Geometry::sphere_sphere(r_m, r_m).unwrap(),
        v_m3,
        ContactAngle::from_degrees(deg).unwrap(),
        0.072,
    )
    .unwrap()
}

/// Equal spheres at V/R³ = 3.46e-3, 71.31°: the contact pressure is near 0 there, and with the
/// pressure scaled by its estimate every step of the trace was a tiny change of P (the trace
/// stalled at a fifth of the rupture gap). Traced again with a floored pressure scale.
#[test]
fn a_bridge_whose_contact_pressure_is_near_zero_traces() {
    let (r, v, deg) = (1e-5, 3.460606982658916e-18, 71.31045689638785);
    let row = equal_spheres(r, v, deg);
    let family = solve_family(&row).unwrap();
    let bp = family.branch_point.expect("a branch point at 71°").gap;
    let (below, above) = (
        solve_family(&equal_spheres(r, v, 71.0)).unwrap(),
        solve_family(&equal_spheres(r, v, 72.0)).unwrap(),
    );
    let (lo, hi) = (
        below.branch_point.unwrap().gap,
        above.branch_point.unwrap().gap,
    );
    assert!(lo < bp && bp < hi, "branch point {bp} outside [{lo}, {hi}]");
    let h = 5.0640379307827e-7;
    let f = YoungLaplace.force(&row, h).unwrap().force_n;
    let (f_lo, f_hi) = (
        YoungLaplace
            .force(&equal_spheres(r, v, 72.0), h)
            .unwrap()
            .force_n,
        YoungLaplace
            .force(&equal_spheres(r, v, 71.0), h)
            .unwrap()
            .force_n,
    );
    assert!(f_lo < f && f < f_hi, "force {f} outside [{f_lo}, {f_hi}]");
}

/// R₂/R₁ = 1.062, V/R₁³ = 4.23e-3, 77.314°: the contact homotopy in steps of 2.5° failed (77° and
/// 78° did not); it is retried in steps of 1°. The contact lies between its neighbours'.
#[test]
fn a_contact_the_coarse_homotopy_missed_is_found_with_finer_steps() {
    let pair = |deg: f64| {
        Bridge::new(
            Geometry::sphere_sphere(1e-5, 1.0620088562584504e-5).unwrap(),
            4.2284349042016265e-18,
            ContactAngle::from_degrees(deg).unwrap(),
            0.072,
        )
        .unwrap()
    };
    let fold = |deg: f64| solve_family(&pair(deg)).unwrap().fold.gap;
    let (lo, row, hi) = (fold(77.0), fold(77.31404913976644), fold(78.0));
    assert!(lo < row && row < hi, "fold {row} outside [{lo}, {hi}]");
    let h = 9.153712274754436e-8;
    let force = |deg: f64| YoungLaplace.force(&pair(deg), h).unwrap().force_n;
    let (f_hi, f, f_lo) = (force(77.0), force(77.31404913976644), force(78.0));
    assert!(f_lo < f && f < f_hi, "force {f} outside [{f_lo}, {f_hi}]");
}
