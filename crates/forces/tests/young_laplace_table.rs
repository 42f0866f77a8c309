//! The interpolated exact solver: its table is the solver's own, it keeps its measured promise,
//! and where it declines the exact solver answers.
//!
//! The 896 000-point check on points the bounds were not measured on:
//! `cargo test --release -p cohesion-forces --test young_laplace_table -- --ignored --nocapture`.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use cohesion_forces::capillary::auto::Auto;
use cohesion_forces::capillary::model::CapillaryModelKind;
use cohesion_forces::capillary::young_laplace::YoungLaplace;
use cohesion_forces::capillary::young_laplace_table::bounds::{
    Bounds, GAP_BANDS, Region, SAFETY_FACTOR,
};
use cohesion_forces::capillary::young_laplace_table::builder::{node_bridge, node_of, trace_node};
use cohesion_forces::capillary::young_laplace_table::grid::{
    CURVE_LEN, NODES, TableData, node_index,
};
use cohesion_forces::capillary::young_laplace_table::measure::{
    SplitMix, bridge_at, measure_region,
};
use cohesion_forces::capillary::young_laplace_table::order::Order;
use cohesion_forces::capillary::young_laplace_table::{YoungLaplaceTable, committed, serve};
use cohesion_forces::capillary::{Bridge, CapillaryModel};
use cohesion_forces::{ContactAngle, Geometry};

fn table() -> &'static TableData {
    committed().expect("the committed table is this build's")
}

/// Re-traced nodes equal the committed ones (the committed file is the solver's own output;
/// regenerate with the example named in the module docs if the solver changes).
#[test]
fn the_committed_table_is_the_solvers_own() {
    let data = table();
    let mut rng = SplitMix::new(11);
    let mut checked = 0;
    for _ in 0..12 {
        let k = (rng.next_f64() * NODES as f64) as usize;
        let (iw, ix, it) = node_of(k);
        match trace_node(iw, ix, it) {
            None => assert_eq!(
                data.kind[k], 0,
                "node {k} traces now but was stored untraced"
            ),
            Some(n) => {
                checked += 1;
                let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * a.abs().max(1.0);
                assert!(close(n.rupture_v13, data.rupture_v13[k]), "node {k}");
                let stored = &data.curve[k * CURVE_LEN..(k + 1) * CURVE_LEN];
                for (a, b) in n.curve.iter().zip(stored) {
                    assert!(close(*a, *b), "node {k}: {a} vs {b}");
                }
            }
        }
    }
    assert!(checked >= 10);
}

/// Re-traced rupture-gap nodes equal the committed ones, and on every curve node the rupture
/// gaps hold the curve table's own rupture gap bit for bit (the same bridge, traced the same
/// way; the curve node that did not trace is stored as 0 there).
#[test]
fn the_committed_rupture_gaps_are_the_solvers_own() {
    use cohesion_forces::capillary::young_laplace_table::crossover;
    use cohesion_forces::capillary::young_laplace_table::grid::{THETA_AXIS, W_AXIS, X_AXIS};
    use cohesion_forces::capillary::young_laplace_table::rupture_gaps::{
        self, DENSITY, NODES as GAP_NODES,
    };
    let gaps = rupture_gaps::committed().expect("the committed rupture gaps are this build's");
    let mut rng = SplitMix::new(13);
    for _ in 0..24 {
        let k = (rng.next_f64() * GAP_NODES as f64) as usize;
        let (iw, ix, it) = rupture_gaps::node_of(k);
        assert_eq!(rupture_gaps::node_index(iw, ix, it), k);
        let traced = rupture_gaps::trace_gap(iw, ix, it);
        let h = traced.map_or(0.0, |t| t.0);
        assert_eq!(h.to_bits(), gaps.gap_v13[k].to_bits(), "node {k}");
    }
    // The equal spheres' split: re-traced fold gaps equal, and roots where a branch point is
    // the rupture.
    for _ in 0..12 {
        let k = (rng.next_f64() * crossover::SLAB as f64) as usize;
        let (ix, it) = (
            k / rupture_gaps::SIGMA_AXIS.count,
            k % rupture_gaps::SIGMA_AXIS.count,
        );
        let (_, split) = rupture_gaps::trace_gap(0, ix, it).unwrap();
        let c = &gaps.crossover;
        let fold = split.fold.unwrap_or(f64::NAN);
        assert_eq!(
            fold.to_bits(),
            c.fold_v13[k].to_bits(),
            "equal-sphere node {k}"
        );
        if let (Some(f), Some(b)) = (split.fold, split.branch) {
            assert_eq!((f - b).max(0.0).sqrt().to_bits(), c.root[k].to_bits());
        }
    }
    let data = table();
    let mut shared = 0;
    for iw in 0..W_AXIS.count {
        for ix in 0..X_AXIS.count {
            for it in 0..THETA_AXIS.count {
                let curve = data.rupture_v13[node_index(iw, ix, it)];
                let dense = gaps.gap_v13[rupture_gaps::node_index(iw, ix, DENSITY * it)];
                if curve > 0.0 {
                    assert_eq!(curve.to_bits(), dense.to_bits(), "node {iw} {ix} {it}");
                    shared += 1;
                }
            }
        }
    }
    assert_eq!(shared, data.kind.iter().filter(|k| **k != 0).count());
}

/// Where the fold and the branch point cross (20–40°) the fine order's rupture distance is
/// within 1e-6 of the exact solver's on a plane, unequal and equal spheres at small and large
/// bridges (it was off by up to 1e-5 there, 9e-5 for equal spheres, when the rupture gaps had
/// the curves' angle spacing and no split of the equal spheres' corner).
#[test]
fn the_rupture_distance_is_exact_to_1e_6_across_the_crossover() {
    use cohesion_forces::capillary::young_laplace_table::Located;
    let mut rng = SplitMix::new(17);
    let mut worst: f64 = 0.0;
    for omega in [1.0, 0.75, 0.0] {
        for log_v in [-8.5, -6.2, -3.7, -1.6] {
            for _ in 0..6 {
                let theta = 20.0 + 20.0 * rng.next_f64();
                let bridge = bridge_at(omega, log_v, theta).unwrap();
                let exact = YoungLaplace.rupture_distance_m(&bridge).unwrap();
                let table = Located::at(&bridge).unwrap().rupture_distance_m();
                worst = worst.max((table / exact - 1.0).abs());
            }
        }
    }
    assert!(worst < 1e-6, "{worst:e}");
}

/// On a node of every axis (contact, the node's own V and θ) the table returns the traced
/// contact force: the Lagrange weights are exact there. (The last node of the grid lies beyond
/// 80°, where queries are not served; the last one at 80° stands for it.)
#[test]
fn a_node_returns_its_traced_contact_force() {
    for k in [0, 1234, 20_000, node_index(20, 32, 48)] {
        let (iw, ix, it) = node_of(k);
        if table().kind[k] == 0 {
            continue;
        }
        let bridge = node_bridge(iw, ix, it).unwrap();
        let point = cohesion_forces::capillary::young_laplace_table::interpolate(&bridge, 0.0)
            .expect("on the grid");
        let exact = YoungLaplace.force(&bridge, 0.0).unwrap();
        let rel = (point.force.force_n / exact.force_n - 1.0).abs();
        assert!(rel < 1e-12, "node {k}: {rel:e}");
    }
}

/// Large bridges near 90° push the spheres apart at contact: equal spheres at V/R₁³ = 10^−1.25
/// and the node at about 78.7° have C < 0 there. The table stores such nodes (its force
/// coordinate asinh(C/V^(1/3)) passes through zero smoothly; ln(C/cos θ) could not, and 368
/// nodes were refused) and returns the traced, repulsive contact force on the node.
#[test]
fn a_node_whose_bridge_pushes_at_contact_is_tabulated() {
    let k = node_index(0, 31, 47);
    assert_ne!(table().kind[k], 0, "the node is stored");
    let (iw, ix, it) = node_of(k);
    let bridge = node_bridge(iw, ix, it).unwrap();
    let exact = YoungLaplace.force(&bridge, 0.0).unwrap().force_n;
    assert!(exact < 0.0, "{exact}");
    let point = cohesion_forces::capillary::young_laplace_table::interpolate(&bridge, 0.0)
        .expect("on the grid");
    assert!((point.force.force_n / exact - 1.0).abs() < 1e-12);
}

/// The same inputs give the same bits, whichever route (model, kind, auto) asks.
#[test]
fn evaluations_repeat_bit_for_bit() {
    let bridge = bridge_at(0.8, -4.3, 37.0).unwrap();
    let h = 0.3 * YoungLaplaceTable.rupture_distance_m(&bridge).unwrap();
    let a = YoungLaplaceTable.force(&bridge, h).unwrap();
    let b = CapillaryModelKind::YoungLaplaceTable
        .force(&bridge, h)
        .unwrap();
    assert_eq!(a.force_n.to_bits(), b.force_n.to_bits());
    assert_eq!(
        a.half_filling_angle_rad.to_bits(),
        b.half_filling_angle_rad.to_bits()
    );
}

/// Outside its domain (θ above 80°, V/R₁³ below 1e-9 or above 1e-1, one angle per solid) the
/// table declines and the model's answer is the exact solver's, bit for bit.
#[test]
fn outside_the_domain_the_exact_solver_answers() {
    let angle = |d: f64| ContactAngle::from_degrees(d).unwrap();
    let sp = Geometry::sphere_sphere(1.0, 2.0).unwrap();
    let cases = [
        Bridge::new(sp, 1e-4, angle(85.0), 1.0).unwrap(),
        Bridge::new(sp, 1e-10, angle(20.0), 1.0).unwrap(),
        Bridge::new(sp, 0.2, angle(20.0), 1.0).unwrap(),
        Bridge::new(sp, 1e-4, angle(20.0), 1.0)
            .unwrap()
            .with_second_contact_angle(angle(40.0)),
    ];
    for bridge in cases {
        let h = 0.5 * YoungLaplace.rupture_distance_m(&bridge).unwrap();
        assert!(serve(&bridge, h, 1.0).is_none());
        assert_eq!(
            YoungLaplaceTable.force(&bridge, h).unwrap(),
            YoungLaplace.force(&bridge, h).unwrap()
        );
        assert_eq!(
            YoungLaplaceTable.rupture_distance_m(&bridge).unwrap(),
            YoungLaplace.rupture_distance_m(&bridge).unwrap()
        );
    }
}

/// Seeded random points of the whole domain: where the table serves, its error is within its
/// promise; what it serves never exceeds 1e-4; auto never exceeds its tolerance.
#[test]
fn served_points_keep_the_promise_and_auto_its_tolerance() {
    let mut rng = SplitMix::new(2027);
    let (mut served, mut total) = (0, 0);
    for _ in 0..240 {
        let omega = [0.0, 0.4 * rng.next_f64(), 0.5 + 0.5 * rng.next_f64(), 1.0][total % 4];
        let bridge = bridge_at(omega, -9.0 + 8.0 * rng.next_f64(), 80.0 * rng.next_f64()).unwrap();
        let Ok(rupture) = YoungLaplace.rupture_distance_m(&bridge) else {
            continue;
        };
        let h = rupture * rng.next_f64();
        let Ok(exact) = YoungLaplace.force(&bridge, h) else {
            continue;
        };
        total += 1;
        let err = |f: f64| (f / exact.force_n - 1.0).abs();
        if let Some((f, promised)) = serve(&bridge, h, 1e-4) {
            served += 1;
            assert!(promised <= 1e-4);
            assert!(
                err(f.force_n) <= promised,
                "{:e} > {promised:e}",
                err(f.force_n)
            );
        }
        for tol in [1e-2, 1e-3, 1e-4] {
            let auto = Auto::new(tol).unwrap().force(&bridge, h).unwrap();
            assert!(
                err(auto.force_n) <= tol,
                "auto {tol}: {:e}",
                err(auto.force_n)
            );
        }
    }
    assert!(total > 200 && served > total / 4, "{served} of {total}");
}

/// 896 000 points per order (800 per region) with a seed the committed bounds were not measured
/// with: every region's error is within its promise (SAFETY_FACTOR × the committed measurement)
/// wherever the order serves, for `young-laplace-table` (promises up to 1e-4) and for `auto`
/// (up to 1e-3); the same for the rupture distance.
#[test]
#[ignore = "1 792 000 exact solutions: about 3 min in release on 2 cores"]
fn the_bounds_hold_on_fresh_points() {
    let mut broken = Vec::new();
    for order in Order::ALL {
        let bounds = Bounds::committed_for(order);
        let mut worst_ratio: f64 = 0.0;
        for region in Region::all() {
            let force = bounds.promised_force_error(region);
            // The rupture distance is promised by the region of the rupture itself (the last
            // gap band), to 1e-6 for `young-laplace-table` and within the tolerance (to 1e-3)
            // for `auto`.
            let rupture = (usize::from(region.gap_band) == GAP_BANDS.len() - 1)
                .then(|| bounds.promised_rupture_error(region))
                .flatten();
            if force.is_none() && rupture.is_none() {
                continue;
            }
            let fresh = measure_region(region, 800, 99, order);
            for (what, promised, measured) in [
                ("force", force, fresh.force),
                ("rupture", rupture, fresh.rupture),
            ] {
                let Some(promised) = promised else { continue };
                let ratio = measured / promised;
                worst_ratio = worst_ratio.max(ratio);
                if ratio > 1.0 {
                    broken.push(format!(
                        "{order:?} {region:?} {what}: {measured:e} > {promised:e}"
                    ));
                }
            }
        }
        println!(
            "{order:?}: largest fresh error / promise {worst_ratio:.3} (SAFETY_FACTOR {SAFETY_FACTOR})"
        );
    }
    assert!(broken.is_empty(), "{}", broken.join("\n"));
}

/// A point a user's batch found (R₂/R₁ = 10, V/R₁³ = 1.3e-3, 70.4°, near contact): its region
/// had 11 answered points of 800, and the table missed by 1.3e-4 under a promise of 9.4e-5.
/// Regions answered on fewer than `MIN_ANSWERED` points are not served. Since the angle nodes
/// close in towards 90° (three of them beyond 80°) and the exact solver traces more of that
/// corner, the point's region (V/R₁³ in [1e-3, 1e-2), contact band) is answered on 1 719 of
/// 2 000 points with a largest error of 8.1e-5: the point is served at 1e-3 with a promise of
/// 2.4e-4, and is within it; every model is within 1e-4 of the exact solver.
#[test]
fn a_region_measured_on_few_points_keeps_its_promise() {
    let bridge = Bridge::new(
        Geometry::sphere_sphere(1e-5, 1e-4).unwrap(),
        1.2903097268429102e-18,
        ContactAngle::from_degrees(70.43822174296768).unwrap(),
        0.072,
    )
    .unwrap();
    let h = 2.727628745601968e-8;
    let exact = YoungLaplace.force(&bridge, h).unwrap().force_n;
    let (served, promised) = serve(&bridge, h, 1e-3).expect("served at 1e-3");
    assert!(
        (served.force_n / exact - 1.0).abs() <= promised,
        "{} against {exact}, promise {promised:e}",
        served.force_n
    );
    for tol in [1e-3, 1e-4] {
        let f = Auto::new(tol).unwrap().force(&bridge, h).unwrap().force_n;
        assert!((f / exact - 1.0).abs() <= 1e-4);
    }
    let f = YoungLaplaceTable.force(&bridge, h).unwrap().force_n;
    assert!((f / exact - 1.0).abs() <= 1e-4);
}

/// A bridge asked at many gaps keeps its collapsed curve: the answers are those of a fresh
/// evaluation, bit for bit, whatever was asked before and in whatever order.
#[test]
fn a_kept_bridge_answers_as_a_fresh_one() {
    use cohesion_forces::capillary::young_laplace_table::{Located, interpolate};
    let bridge = bridge_at(0.7, -5.2, 12.0).unwrap();
    let other = bridge_at(1.0, -3.0, 45.0).unwrap();
    let rupture = Located::at(&bridge).unwrap().rupture_distance_m();
    let gaps: Vec<f64> = (0..40).map(|k| rupture * f64::from(k) / 39.5).collect();
    let fresh: Vec<_> = gaps
        .iter()
        .map(|&h| Located::at(&bridge).unwrap().force(&bridge, h).unwrap())
        .collect();
    for order in [false, true] {
        interpolate(&other, 0.0);
        for k in 0..gaps.len() {
            let k = if order { gaps.len() - 1 - k } else { k };
            let kept = interpolate(&bridge, gaps[k]).unwrap().force;
            assert_eq!(
                kept.force_n.to_bits(),
                fresh[k].force_n.to_bits(),
                "gap {k}"
            );
            assert_eq!(
                kept.half_filling_angle_rad.to_bits(),
                fresh[k].half_filling_angle_rad.to_bits()
            );
        }
    }
}

/// The committed bounds are this table's: regions re-measured with the committed seed and
/// count give the committed rows exactly, at both orders (a table regenerated without its
/// bounds fails here), and each file is what its regeneration command writes.
#[test]
fn the_committed_bounds_are_the_committed_tables() {
    for (order, text) in [
        (
            Order::Fine,
            include_str!("../data/young_laplace_table_bounds.csv"),
        ),
        (
            Order::Coarse,
            include_str!("../data/young_laplace_table_bounds_coarse.csv"),
        ),
    ] {
        let bounds = Bounds::committed_for(order);
        assert_eq!(bounds.to_csv_for(order), text, "{order:?}");
        for region in [
            Region::of(1.0, -6.0, 15.0, 0.3),
            Region::of(0.7, -2.0, 45.0, 0.95),
            Region::of(0.0, -8.0, 35.0, 0.6),
            Region::of(1.0, -8.0, 25.0, 1.0),
        ] {
            let fresh = measure_region(region, 2000, 1, order);
            assert_eq!(Some(&fresh), bounds.get(region), "{order:?} {region:?}");
        }
    }
}

/// The coarse order serves where its own measured bound meets the tolerance: on a smooth
/// region (a sphere on a plane, 15°, V/R₁³ = 1e-6, mid-gap) `serve` at 1e-3 takes the coarse
/// order's answer, which differs from the fine order's in the last digits and is within the
/// coarse promise of the exact force.
#[test]
fn the_coarse_order_answers_where_its_bound_allows() {
    use cohesion_forces::capillary::young_laplace_table::{CoarseLocated, Located};
    let bridge = bridge_at(1.0, -6.0, 15.0).unwrap();
    let rupture = Located::at(&bridge).unwrap().rupture_distance_m();
    let h = 0.37 * rupture;
    let region = Region::of(1.0, -6.0, 15.0, 0.37);
    let coarse = Bounds::committed_for(Order::Coarse)
        .promised_force_error(region)
        .expect("the coarse order is measured to serve here");
    assert!(coarse <= 1e-3);
    let (served, promised) = serve(&bridge, h, 1e-3).unwrap();
    assert_eq!(promised, coarse);
    let coarse_force = CoarseLocated::at(&bridge)
        .unwrap()
        .force(&bridge, h)
        .unwrap();
    let fine_force = Located::at(&bridge).unwrap().force(&bridge, h).unwrap();
    assert_eq!(served.force_n.to_bits(), coarse_force.force_n.to_bits());
    assert_ne!(served.force_n.to_bits(), fine_force.force_n.to_bits());
    let exact = YoungLaplace.force(&bridge, h).unwrap().force_n;
    assert!((served.force_n / exact - 1.0).abs() <= promised);
    // Kept between calls, the coarse order's curve gives a fresh evaluation's bits, in either
    // order of the gaps (all within the mid-gap band it serves).
    let gaps: Vec<f64> = (0..12)
        .map(|k| (0.05 + 0.035 * f64::from(k)) * rupture)
        .collect();
    for reverse in [false, true] {
        serve(&another_bridge(), 0.0, 1e-3);
        for k in 0..gaps.len() {
            let h = gaps[if reverse { gaps.len() - 1 - k } else { k }];
            let (kept, _) = serve(&bridge, h, 1e-3).unwrap();
            let fresh = CoarseLocated::at(&bridge)
                .unwrap()
                .force(&bridge, h)
                .unwrap();
            assert_eq!(kept.force_n.to_bits(), fresh.force_n.to_bits(), "{h:e}");
            assert_eq!(
                kept.half_filling_angle_rad.to_bits(),
                fresh.half_filling_angle_rad.to_bits()
            );
        }
    }
}

/// Another bridge, asked between the rounds so that the prepared bridge is replaced.
fn another_bridge() -> Bridge {
    bridge_at(0.3, -3.5, 55.0).unwrap()
}
