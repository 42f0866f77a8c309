//! The exact fixed-volume solver over wide scans of its domain: how many families it refuses,
//! whether the fold or the branch point jumps between neighbouring contact angles. Heavy (a few
//! seconds in release), so ignored by default; the figures in docs/forces.md come from it:
//!
//! ```sh
//! cargo test --release --test young_laplace_scans -- --ignored --nocapture
//! ```

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

use cohesion::forces::capillary::young_laplace::{Family, solve_family};
use cohesion::forces::{Bridge, ContactAngle, Geometry};

fn family(r2: f64, v: f64, deg: f64) -> Result<Family, String> {
    let g = if r2.is_infinite() {
        Geometry::sphere_plane(1.0).unwrap()
    } else {
        Geometry::sphere_sphere(1.0, r2).unwrap()
    };
    let b = Bridge::new(g, v, ContactAngle::from_degrees(deg).unwrap(), 1.0).unwrap();
    solve_family(&b).map_err(|e| e.to_string())
}

/// The family, or `None` after counting and printing why it was refused.
fn solved(r2: f64, v: f64, deg: i32, refused: &mut usize) -> Option<Family> {
    family(r2, v, f64::from(deg))
        .inspect_err(|e| {
            *refused += 1;
            eprintln!("R2/R1 {r2} V/R^3 {v:e} {deg}°: {e}");
        })
        .ok()
}

/// Relative second differences above `tolerance` in a sequence over equally spaced angles
/// (refused families break the sequence).
fn kinks(values: &[Option<f64>], tolerance: f64) -> usize {
    values
        .windows(3)
        .filter(|w| match (w[0], w[1], w[2]) {
            (Some(a), Some(b), Some(c)) => (a - 2.0 * b + c).abs() / b > tolerance,
            _ => false,
        })
        .count()
}

#[test]
#[ignore = "heavy scan: cargo test --release --test young_laplace_scans -- --ignored --nocapture"]
fn scans_of_the_domain() {
    // 0–80° in 1° steps over six geometries and seven volumes: the fold has no kink (the
    // session-4 scan: 6 refused and 1 kink; before session 4's step control, 296 kinks).
    let (mut refused, mut fold_kinks, mut n) = (0, 0, 0);
    for r2 in [f64::INFINITY, 1.0, 1.001, 2.0, 4.0, 100.0] {
        for v in [1e-8, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1] {
            let folds: Vec<Option<f64>> = (0..=80)
                .map(|k| {
                    n += 1;
                    // A fold the trace did not reach (beyond a branch point) is no fold.
                    solved(r2, v, k, &mut refused)
                        .and_then(|f| f.fold_located.then_some(f.fold.gap))
                })
                .collect();
            fold_kinks += kinks(&folds, 3e-3);
        }
    }
    eprintln!("0-80°: {refused} of {n} families refused, {fold_kinks} kinks in H_fold");
    assert!(refused <= 2 && fold_kinks == 0);

    // Equal spheres, 35–120°: the rupture (branch point) located and smooth.
    let (mut refused, mut unlocated, mut bp_kinks, mut n) = (0, 0, 0, 0);
    for v in [1e-6, 1e-4, 1e-3, 1e-2, 1e-1, 0.3] {
        let bps: Vec<Option<f64>> = (35..=120)
            .map(|k| {
                n += 1;
                let f = solved(1.0, v, k, &mut refused)?;
                if f.branch_point.is_none() {
                    unlocated += 1;
                    eprintln!("equal spheres V/R^3 {v:e} {k}°: no branch point");
                }
                f.branch_point.map(|b| b.gap)
            })
            .collect();
        bp_kinks += kinks(&bps, 1e-3);
    }
    eprintln!(
        "equal spheres 35-120°: {refused} of {n} refused, branch point not located at {unlocated}, {bp_kinks} kinks"
    );
    assert!(refused <= 1 && unlocated <= 2 && bp_kinks == 0);

    // Near 90°: unequal spheres and the plane.
    let (mut refused, mut fold_kinks, mut n) = (0, 0, 0);
    for r2 in [2.0, 4.0, f64::INFINITY] {
        for v in [1e-6, 1e-5, 1e-4, 1e-3, 1e-2] {
            let folds: Vec<Option<f64>> = (80..=100)
                .map(|k| {
                    n += 1;
                    solved(r2, v, k, &mut refused).map(|f| f.fold.gap)
                })
                .collect();
            fold_kinks += kinks(&folds, 1e-3);
        }
    }
    eprintln!("80-100°: {refused} of {n} refused, {fold_kinks} kinks in H_fold");
    assert!(refused <= 2 && fold_kinks == 0);
}
