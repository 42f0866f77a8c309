//! Bridges the exact solver got wrong or refused, found by use (rows of a random batch,
//! `tools/random_capillary_batch.py 100000 1`, and nodes of the interpolated table), each solved
//! now and checked against its neighbours in θ.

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

/// A pair at unit R₁ and surface tension, as the interpolated table traces its nodes: R₂ = `r2`,
/// V/R₁³ = `volume`, one angle `theta_rad` on both spheres.
fn unit_pair(r2: f64, volume: f64, theta_rad: f64) -> Bridge {
    Bridge::new(
        Geometry::sphere_sphere(1.0, r2).unwrap(),
        volume,
        ContactAngle::from_radians(theta_rad).unwrap(),
        1.0,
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

/// Equal spheres at V/R³ = 10^-2.5, θ = 1.3717686844667532 rad (78.5966°, a node of the
/// table's grid, at unit radius and surface tension as the table traces it): the indicator λ of
/// the branch point jumps in sign near contact (gap 0.005 R) without passing through zero. That
/// jump was taken for a supercritical branch point, which ended the search, and the fold
/// (0.294 R) was returned as the rupture; the true, subcritical branch point lies at 0.2169 R,
/// as 0.01° on either side. (In degrees, or at R = 10 µm, the rounding differs and the jump does
/// not happen.)
#[test]
fn a_sign_jump_of_the_branch_indicator_is_not_a_branch_point() {
    let at = |theta_rad: f64| {
        let bridge = unit_pair(1.0, 10f64.powf(-2.5), theta_rad);
        let bp = solve_family(&bridge)
            .unwrap()
            .branch_point
            .expect("a branch point")
            .gap;
        (bp, YoungLaplace.rupture_distance_m(&bridge).unwrap())
    };
    let node = 1.371_768_684_466_753_2;
    let step = 0.01f64.to_radians();
    let ((lo, _), (mid, rupture), (hi, _)) = (at(node - step), at(node), at(node + step));
    assert!(
        lo < mid && mid < hi,
        "branch point {mid} outside [{lo}, {hi}]"
    );
    assert!((mid / 0.2169 - 1.0).abs() < 1e-3, "{mid}");
    assert_eq!(rupture, mid);
}

/// Equal spheres at V/R³ = 10^-1.2, θ = 79.5° (unit radius and surface tension): on the way to
/// its branch point the symmetric bridge passes through an exact cylinder, where the old
/// indicator (the raw tangent along the unit symmetric direction) flipped sign without a
/// crossing. The flip and the true crossing fell within one traced step, cancelled, and the fold
/// (0.879 R) was returned as the rupture, 47 % beyond the branch point (0.5998 R), which is
/// found at 79° and 80°. The indicator along the trace's own tangent does not flip there. At
/// V/R³ = 10^-1.222, θ = 79.81°, a step ended just short of the crossing and its located zero
/// kept |μ| at its noise, 1.5e-5 of the step's ends, which the jump check (then 1e-6) refused:
/// the fold again (0.867 R against 0.5895 R).
#[test]
fn a_branch_point_next_to_the_cylinder_is_not_missed() {
    let at = |log_v: f64, deg: f64| {
        let bridge = Bridge::new(
            Geometry::sphere_sphere(1.0, 1.0).unwrap(),
            10f64.powf(log_v),
            ContactAngle::from_degrees(deg).unwrap(),
            1.0,
        )
        .unwrap();
        let family = solve_family(&bridge).unwrap();
        let bp = family.branch_point.expect("a branch point").gap;
        (bp, YoungLaplace.rupture_distance_m(&bridge).unwrap())
    };
    for (log_v, deg, side) in [(-1.2, 79.5, 0.5), (-1.222, 79.81, 0.01)] {
        let ((lo, _), (mid, rupture), (hi, _)) =
            (at(log_v, deg - side), at(log_v, deg), at(log_v, deg + side));
        assert_eq!(rupture, mid);
        let between = 0.5 * (lo + hi);
        assert!((mid / between - 1.0).abs() < 1e-4, "{lo} {mid} {hi}");
    }
}

/// Two large near-equal bridges near 80° (nodes of the table's grid, unit R₁ and surface
/// tension): the family traced, but the corrector from the start of the traced step that holds
/// one gap failed at a point inside it, so the gap (and the whole node) was refused. Corrected
/// from the step's other end, the gap solves; its force lies between those 0.01° on either side.
#[test]
fn a_gap_inside_a_traced_step_is_solved_from_the_step_s_other_end() {
    use cohesion::forces::capillary::young_laplace::TracedFamily;
    for (r2, volume, theta_rad, gap) in [
        (
            1.027_749_229_188_078,
            0.01,
            1.346_980_937_146_500_2,
            0.037_071_005_813_649_79,
        ),
        (
            1.001_001_001_001_001,
            0.017_782_794_100_389_23,
            1.265_341_477_398_253_6,
            0.016_693_522_675_796_8,
        ),
    ] {
        let c = |theta: f64| {
            TracedFamily::new(&unit_pair(r2, volume, theta))
                .unwrap()
                .at_gap(gap)
                .unwrap()
                .expect("below rupture")
                .first_integral
        };
        let step = 0.01f64.to_radians();
        let (above, at, below) = (c(theta_rad - step), c(theta_rad), c(theta_rad + step));
        assert!(below < at && at < above, "{at} outside [{below}, {above}]");
    }
}

/// Two large unequal bridges near 80° (nodes of the table's grid, unit R₁ and surface tension)
/// whose contact the angle homotopy did not reach in steps of 2.5° or 1°: with steps that halve
/// where one fails, it does, and the contact force and the rupture gap lie between those 0.01°
/// on either side (which the fixed steps reach).
#[test]
fn a_contact_the_fixed_step_homotopies_missed_is_found_with_adaptive_steps() {
    use cohesion::forces::capillary::young_laplace::TracedFamily;
    for (r2, volume, theta_rad) in [
        (2.049_180_327_868_853, 0.01, 1.346_980_937_146_500_2),
        (
            1.199_580_146_948_568,
            0.003_162_277_660_168_379_4,
            1.371_768_684_466_753_2,
        ),
    ] {
        let family = |theta: f64| {
            let f = TracedFamily::new(&unit_pair(r2, volume, theta)).unwrap();
            (f.family().contact.first_integral, f.family().rupture_gap())
        };
        let step = 0.01f64.to_radians();
        let ((c_lo, h_lo), (c, h), (c_hi, h_hi)) = (
            family(theta_rad + step),
            family(theta_rad),
            family(theta_rad - step),
        );
        assert!(c_lo < c && c < c_hi, "contact {c} outside [{c_lo}, {c_hi}]");
        let (h_min, h_max) = (h_lo.min(h_hi), h_lo.max(h_hi));
        assert!(
            h_min <= h && h <= h_max,
            "rupture {h} outside [{h_min}, {h_max}]"
        );
    }
}

/// Equal 10 µm spheres at V = 5.924758569620668e-21 m³ (V/R³ = 5.9e-6), θ = 13.665°, row 16 796
/// of the random batch: the fold located from the seed table stopped where the indicator D̂ (the
/// cosine between the curve's tangent and ∇H, from a forward-difference Jacobian) was within its
/// tolerance of 1e-7 by its own noise, far from the fold along a family whose gap is very flat
/// there, and the check of D's sign a step to either side passed by the same noise: the rupture
/// distance came out 1.4e-5 short of the traced fold (1e-6 on either side of the volume, the
/// check failed and the trace answered). The fold is now also checked on the curve itself (the
/// gaps a step along the tangent on either side, corrected back onto the curve, and the
/// parabola through the three), and the rupture distance is the traced one.
#[test]
fn a_fold_located_by_the_noise_of_its_indicator_is_refused() {
    use cohesion::forces::capillary::young_laplace::TracedFamily;
    let deg = 13.665_237_661_539_58;
    for v in [
        5.924_758_569_620_668e-21,
        5.924_758_569_620_668e-21 * (1.0 - 1e-6),
    ] {
        let bridge = equal_spheres(10e-6, v, deg);
        let traced = TracedFamily::new(&bridge).unwrap().rupture_distance_m();
        let seeded = YoungLaplace.rupture_distance_m(&bridge).unwrap();
        assert!(
            (seeded / traced - 1.0).abs() < 1e-9,
            "V {v:e}: {seeded:e} against the traced {traced:e}"
        );
    }
}
