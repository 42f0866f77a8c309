//! Time per evaluation of every force law (single thread).
//!
//! `cargo bench --bench forces`; target: each closed-form law ≤ 30 ns per evaluation.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

use cohesion::forces::capillary::energy_route::{
    EnergyRoute, sphere_plane_energy_route, sphere_sphere_energy_route,
};
use cohesion::forces::capillary::kelvin_meniscus::kelvin_meniscus_force_n;
use cohesion::forces::capillary::model::CapillaryModelKind;
use cohesion::forces::capillary::work::work_of_separation;
use cohesion::forces::capillary::young_laplace::TracedFamily;
use cohesion::forces::capillary::young_laplace_pressure::ConstantPressureFamily;
use cohesion::forces::vdw::cylinders::{crossed_cylinders, parallel_cylinders};
use cohesion::forces::vdw::hamaker::{Dielectric, hamaker_tabor_winterton_j};
use cohesion::forces::vdw::plates::plate_plate;
use cohesion::forces::vdw::roughness::{Roughness, rabinovich_rough_sphere_plane};
use cohesion::forces::vdw::sphere_plane::{sphere_plane_derjaguin, sphere_plane_full};
use cohesion::forces::vdw::sphere_sphere::{sphere_sphere_derjaguin, sphere_sphere_full};
use cohesion::forces::viscous::viscous_force_n;
use cohesion::forces::{Bridge, CapillaryModel, ContactAngle, Geometry};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

/// Separations cycled through so that branches (series/closed form, rupture) are all taken.
/// (Eight entries: the index wraps with a mask, not a division.)
const GAPS: [f64; 8] = [0.0, 1e-10, 1e-9, 3e-9, 1e-8, 5e-8, 2e-7, 1e-6];

fn vdw(c: &mut Criterion) {
    let mut g = c.benchmark_group("vdw");
    let mut i = 0usize;
    let mut next = || {
        i = (i + 1) & (GAPS.len() - 1);
        GAPS[i].max(1e-10) * 10.0
    };
    g.bench_function("plate_plate", |b| {
        b.iter(|| plate_plate(black_box(1e-19), next()))
    });
    g.bench_function("sphere_plane_derjaguin", |b| {
        b.iter(|| sphere_plane_derjaguin(black_box(1e-19), black_box(5e-6), next()))
    });
    g.bench_function("sphere_plane_full", |b| {
        b.iter(|| sphere_plane_full(black_box(1e-19), black_box(5e-6), next()))
    });
    g.bench_function("sphere_sphere_derjaguin", |b| {
        b.iter(|| {
            sphere_sphere_derjaguin(black_box(1e-19), black_box(5e-6), black_box(2e-6), next())
        })
    });
    g.bench_function("sphere_sphere_full", |b| {
        b.iter(|| sphere_sphere_full(black_box(1e-19), black_box(5e-6), black_box(2e-6), next()))
    });
    g.bench_function("sphere_sphere_full_far_field", |b| {
        b.iter(|| {
            sphere_sphere_full(
                black_box(1e-19),
                black_box(5e-6),
                black_box(2e-6),
                black_box(1e-4),
            )
        })
    });
    g.bench_function("crossed_cylinders", |b| {
        b.iter(|| crossed_cylinders(black_box(1e-19), black_box(5e-6), black_box(2e-6), next()))
    });
    g.bench_function("parallel_cylinders", |b| {
        b.iter(|| parallel_cylinders(black_box(1e-19), black_box(5e-6), black_box(2e-6), next()))
    });
    let rough = Roughness::new(0.5e-9, 100e-9).unwrap();
    g.bench_function("rabinovich_rough", |b| {
        b.iter(|| {
            rabinovich_rough_sphere_plane(black_box(6.5e-20), black_box(25e-6), rough, next())
        })
    });
    g.bench_function("tabor_winterton", |b| {
        b.iter(|| {
            hamaker_tabor_winterton_j(
                black_box(Dielectric::FUSED_QUARTZ),
                black_box(Dielectric::WATER),
                black_box(Dielectric::FUSED_QUARTZ),
                293.0,
                3.2e15,
            )
        })
    });
    g.finish();
}

fn capillary(c: &mut Criterion) {
    let mut g = c.benchmark_group("capillary");
    let theta = ContactAngle::from_degrees(20.0).unwrap();
    let mut i = 0usize;
    let mut next = || {
        i = (i + 1) & (GAPS.len() - 1);
        GAPS[i] * 0.1
    };
    g.bench_function("energy_route_sphere_plane", |b| {
        b.iter(|| {
            sphere_plane_energy_route(black_box(25e-6), black_box(1e-18), theta, 0.03, next())
        })
    });
    g.bench_function("energy_route_sphere_sphere", |b| {
        b.iter(|| {
            sphere_sphere_energy_route(
                black_box(25e-6),
                black_box(10e-6),
                black_box(1e-18),
                theta,
                0.03,
                next(),
            )
        })
    });
    let sp = Geometry::sphere_plane(25e-6).unwrap();
    g.bench_function("kelvin_meniscus", |b| {
        b.iter(|| kelvin_meniscus_force_n(black_box(sp), 0.0728, theta, black_box(1e-9), next()))
    });
    let bridge = Bridge::new(
        Geometry::sphere_sphere(25e-6, 25e-6).unwrap(),
        1e-18,
        theta,
        0.03,
    )
    .unwrap();
    for m in CapillaryModelKind::ALL {
        g.bench_function(format!("model_{}", m.name()), |b| {
            b.iter(|| m.force(black_box(&bridge), next()))
        });
    }
    young_laplace_table_random(&mut g);
    let exact = CapillaryModelKind::YoungLaplace;
    // A bridge of volume v (m³) between 25 µm spheres: a new one for each evaluation.
    let fresh = |v: f64| {
        Bridge::new(
            Geometry::sphere_sphere(25e-6, 25e-6).unwrap(),
            v,
            theta,
            0.03,
        )
        .unwrap()
    };
    g.bench_function("young_laplace_point_cold", |b| {
        // A new bridge each time: solved at the gap from the seed table, no trace.
        let mut v = 1e-18;
        b.iter(|| {
            v *= 1.000001;
            exact.force(black_box(&fresh(v)), 1e-8)
        })
    });
    g.bench_function("young_laplace_point_near_rupture_cold", |b| {
        // New bridges at 0.98 of their rupture gap: the fold is located (extended Newton from
        // the seed table), then the bridge solved at the gap.
        let h = 0.98 * exact.rupture_distance_m(&fresh(1e-18)).unwrap();
        let mut i = 0u32;
        b.iter(|| {
            i = (i + 1) % 1000;
            exact.force(black_box(&fresh(1e-18 * (1.0 + 1e-6 * f64::from(i)))), h)
        })
    });
    g.bench_function("young_laplace_point_near_rupture_same_bridge", |b| {
        // One bridge at gaps between 0.96 and 0.999 of rupture (a pair about to separate): the
        // located fold is kept for the bridge, each gap is one seeded solve.
        let bridge = fresh(1e-18);
        let r = exact.rupture_distance_m(&bridge).unwrap();
        let mut i = 0u32;
        b.iter(|| {
            i = (i + 1) % 8;
            exact.force(black_box(&bridge), r * (0.96 + 0.005 * f64::from(i)))
        })
    });
    g.bench_function("young_laplace_family_trace", |b| {
        // The full trace of a new bridge (contact, fold, branch point): what a point costs
        // where the seed table does not serve it.
        let mut v = 1e-18;
        b.iter(|| {
            v *= 1.000001;
            TracedFamily::new(black_box(&fresh(v))).map(|t| t.rupture_distance_m())
        })
    });
    g.bench_function("young_laplace_point_along_profile", |b| {
        // A profile: the family traced once, then one gap after another.
        let traced = TracedFamily::new(&bridge).unwrap();
        b.iter(|| traced.force_n(0.03, next()))
    });
    g.bench_function("kelvin_family_cold", |b| {
        // The exact constant-pressure family of a water meniscus (|r_K| ≈ 0.8 nm), new each time.
        let mut r = -0.78e-9;
        let plane = Geometry::sphere_plane(10e-6).unwrap();
        b.iter(|| {
            r *= 1.000001;
            ConstantPressureFamily::from_kelvin_radius(plane, theta, black_box(r))
                .map(|f| f.rupture_distance_m())
        })
    });
    g.bench_function("work_of_separation_rabinovich", |b| {
        b.iter(|| work_of_separation(&EnergyRoute, black_box(&bridge)))
    });
    let pair = Geometry::sphere_sphere(25e-6, 25e-6).unwrap();
    g.bench_function("viscous", |b| {
        b.iter(|| {
            viscous_force_n(
                black_box(pair),
                black_box(5e-3),
                black_box(50e-6),
                next().max(1e-10),
            )
        })
    });
    g.finish();
}

/// The interpolated exact solver on 1 024 seeded random bridges and gaps of its domain that it
/// serves (a new bridge each call: table look-ups that do not stay in cache), against the exact
/// solver on the same points.
fn young_laplace_table_random(
    g: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
) {
    use cohesion::forces::capillary::young_laplace_table::{measure, serve};
    let mut rng = measure::SplitMix::new(7);
    let mut points = Vec::new();
    while points.len() < 1024 {
        let omega = [0.0, 0.3 * rng.next_f64(), 0.5 + 0.5 * rng.next_f64(), 1.0][points.len() % 4];
        let log_v = -9.0 + 8.0 * rng.next_f64();
        let theta = 80.0 * rng.next_f64();
        let Some(bridge) = measure::bridge_at(omega, log_v, theta) else {
            continue;
        };
        let Ok(rupture) = CapillaryModelKind::YoungLaplaceTable.rupture_distance_m(&bridge) else {
            continue;
        };
        let h = rupture * rng.next_f64();
        if serve(&bridge, h, 1e-4).is_some() {
            points.push((bridge, h));
        }
    }
    for m in [
        CapillaryModelKind::YoungLaplaceTable,
        CapillaryModelKind::YoungLaplace,
    ] {
        let mut k = 0usize;
        g.bench_function(format!("{}_random_served_points", m.name()), |b| {
            b.iter(|| {
                k = (k + 1) & 1023;
                let (bridge, h) = &points[k];
                m.force(black_box(bridge), *h)
            })
        });
    }
}

criterion_group!(benches, vdw, capillary);
criterion_main!(benches);
