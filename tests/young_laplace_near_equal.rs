//! Nearly symmetric pairs (R₂ ≈ R₁, or θ₂ ≈ θ₁ on equal spheres): the unfolded pitchfork of the
//! equal spheres' symmetry-breaking branch point. The pair's own branch folds just below the
//! branch point (by the order of the asymmetry to the 2/3), and its forces tend to the equal
//! spheres'. Before the gap limit of the trace, pairs with 1 − R₁/R₂ = 1e-9 … 1e-4 jumped to the
//! other branch of the pitchfork and reported the far symmetric fold: ruptures 1.5–40 % too far
//! at 40–80°.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

use cohesion::forces::capillary::young_laplace::{YoungLaplace, solve_family};
use cohesion::forces::{Bridge, CapillaryModel, ContactAngle, Geometry};

fn angle(deg: f64) -> ContactAngle {
    ContactAngle::from_degrees(deg).unwrap()
}

fn pair(r2: f64, v: f64, deg: f64) -> Bridge {
    Bridge::new(
        Geometry::sphere_sphere(1.0, r2).unwrap(),
        v,
        angle(deg),
        1.0,
    )
    .unwrap()
}

/// Rupture and force at 0.98 of the equal spheres' branch point, of a pair against the equal
/// spheres of the same volume and angle.
fn assert_near_equal(b: &Bridge, equal: &Bridge, asymmetry: f64, what: &str) {
    let f = solve_family(equal).unwrap();
    let bp = f
        .branch_point
        .expect("equal spheres rupture at a branch point here");
    let m = YoungLaplace;
    let r = m.rupture_distance_m(b).unwrap();
    // The fold lies below the branch point by c·a^(2/3), c = 1.3–5.4 measured at 40–80°; below
    // a ≈ 1e-9 the trace locates it to a floor of 3e-7 (80°, V/R³ = 1e-2).
    let bound = 10.0 * asymmetry.powf(2.0 / 3.0) + 5e-7;
    assert!(
        (r / bp.gap - 1.0).abs() < bound,
        "{what}: rupture {r} vs the equal spheres' branch point {} (bound {bound:e})",
        bp.gap
    );
    let h = 0.98 * bp.gap.min(r);
    let (fp, fe) = (m.force(b, h).unwrap(), m.force(equal, h).unwrap());
    assert!(
        (fp.force_n / fe.force_n - 1.0).abs() < 1e-4,
        "{what}: force {} vs {} at 0.98 of rupture",
        fp.force_n,
        fe.force_n
    );
    assert!(m.force(b, 1.01 * bp.gap).unwrap().ruptured, "{what}");
}

#[test]
fn nearly_equal_spheres_fold_at_the_equal_spheres_branch_point() {
    for (deg, v) in [
        (40.0, 1e-6),
        (50.0, 1e-8),
        (60.0, 1e-4),
        (70.0, 1e-2),
        (80.0, 1e-2),
    ] {
        let equal = pair(1.0, v, deg);
        for eps in [1e-12, 1e-9, 1e-6, 1e-4, 1e-3] {
            let b = pair(1.0 / (1.0 - eps), v, deg);
            assert_near_equal(
                &b,
                &equal,
                eps,
                &format!("{deg}° V {v} 1 - R1/R2 = {eps:e}"),
            );
        }
    }
}

#[test]
fn equal_spheres_with_nearly_equal_angles_fold_at_the_branch_point() {
    let equal = pair(1.0, 1e-4, 60.0);
    for delta in [1e-9, 1e-6, 1e-3] {
        let second = ContactAngle::from_radians(angle(60.0).radians() + delta).unwrap();
        let b = equal.with_second_contact_angle(second);
        assert_near_equal(&b, &equal, delta, &format!("θ₂ − θ₁ = {delta:e} rad"));
    }
}
