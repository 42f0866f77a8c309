//! The jammed-packing generator and the contact analysis of its output.
//!
//! `cargo bench --bench packing`. The targets (5 000 monosize spheres ≤ 5 s, 10⁴ bimodal
//! 45/130 µm spheres ≤ 30 s on 2 cores) are timed by
//! `cargo test --release --test jamming -- --ignored --nocapture`; this bench tracks the cost of a
//! 1 000-sphere packing (1.5 s here) and of its contact analysis (0.5 ms), so that changes show.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

use cohesion::packing::contacts::{ContactOptions, contact_statistics};
use cohesion::packing::jamming::{JammingOptions, generate_jammed_packing};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

fn packing(c: &mut Criterion) {
    let mut g = c.benchmark_group("pack");
    g.sample_size(10);
    // Below 4 096 spheres the generator runs on one thread whatever the pool.
    let options = JammingOptions::monosize(1000, 50e-6, 1);
    g.bench_function("monosize_1000", |b| {
        b.iter(|| generate_jammed_packing(black_box(&options), &mut |_| {}))
    });
    let (packing, _) = generate_jammed_packing(&options, &mut |_| {}).unwrap();
    g.bench_function("contacts_of_1000", |b| {
        b.iter(|| contact_statistics(black_box(&packing), &ContactOptions::default()))
    });
    g.finish();
}

criterion_group!(benches, packing);
criterion_main!(benches);
