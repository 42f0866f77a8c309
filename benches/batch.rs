//! Parallel batches against the machine's own scaling, measured in one run.
//!
//! `cargo bench --bench batch`. Two benches per thread count (1 and 2): a trivial compute loop
//! (`scaling/compute_loop_*`: what 2 threads can give on this machine, shared and noisy) and a
//! 10⁵-row random batch of capillary points at `auto --tolerance 1e-3`, drawn as the command
//! line's batch of docs/forces.md is
//! (`batch/auto_1e-3_100k_rows_*`, through `auto::evaluate` as `force capillary --input` does,
//! by chunks of 4 096 rows). The speed-up to compare is batch(1)/batch(2) against
//! loop(1)/loop(2).

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

use cohesion::forces::Bridge;
use cohesion::forces::capillary::auto::evaluate;
use cohesion::forces::capillary::young_laplace_table::measure::{SplitMix, bridge_at};
use criterion::{Criterion, criterion_group, criterion_main};
use rayon::prelude::*;
use std::hint::black_box;

const ROWS: usize = 100_000;
const CHUNK: usize = 4096;

/// 10⁵ seeded random bridges and gaps drawn as `tools/random_capillary_batch.py` draws the
/// command line's batch (docs/forces.md, "Speed"): a quarter sphere–plane, a quarter equal
/// spheres, half R₂/R₁ log-uniform in [1, 10]; V/R₁³ log-uniform in [1e-8, 1e-2]; θ uniform in
/// [0°, 80°]; the gap uniform up to Lian's rupture estimate.
fn rows() -> Vec<(Bridge, f64)> {
    let mut rng = SplitMix::new(17);
    let mut out = Vec::with_capacity(ROWS);
    while out.len() < ROWS {
        let ratio = 10f64.powf(rng.next_f64());
        let omega = match out.len() % 4 {
            0 => 1.0,
            1 => 0.0,
            _ => (1.0 - 1.0 / ratio).cbrt(),
        };
        let Some(bridge) = bridge_at(omega, -8.0 + 6.0 * rng.next_f64(), 80.0 * rng.next_f64())
        else {
            continue;
        };
        // Lian's estimate (1 + θ/2) V^(1/3) of the rupture gap keeps the setup cheap.
        let theta = bridge.contact_angle().radians();
        let rupture = (1.0 + 0.5 * theta) * bridge.volume_m3().cbrt();
        out.push((bridge, rupture * rng.next_f64()));
    }
    out
}

fn compute_loop(n: u64) -> f64 {
    let mut x = 1.0f64;
    for k in 0..n {
        x = (x * 1.000_000_1 + k as f64 * 1e-12).sqrt() + 0.5;
    }
    x
}

fn pool_of(threads: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
}

fn scaling(c: &mut Criterion) {
    let mut g = c.benchmark_group("scaling");
    g.sample_size(20);
    for threads in [1, 2] {
        let pool = pool_of(threads);
        g.bench_function(format!("compute_loop_{threads}_threads"), |b| {
            b.iter(|| {
                pool.install(|| {
                    (0..64u64)
                        .into_par_iter()
                        .map(|k| compute_loop(black_box(200_000 + k)))
                        .sum::<f64>()
                })
            })
        });
    }
    g.finish();
    let rows = rows();
    let mut g = c.benchmark_group("batch");
    g.sample_size(10);
    for threads in [1, 2] {
        let pool = pool_of(threads);
        g.bench_function(format!("auto_1e-3_100k_rows_{threads}_threads"), |b| {
            b.iter(|| {
                let mut sum = 0.0;
                for chunk in rows.chunks(CHUNK) {
                    let forces: Vec<f64> = pool.install(|| {
                        chunk
                            .par_iter()
                            .map(|(bridge, h)| {
                                evaluate(bridge, *h, 1e-3).map_or(0.0, |(_, f)| f.force_n)
                            })
                            .collect()
                    });
                    sum += forces.iter().sum::<f64>();
                }
                sum
            })
        });
    }
    g.finish();
}

criterion_group!(benches, scaling);
criterion_main!(benches);
