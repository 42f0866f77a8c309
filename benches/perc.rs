//! Scene evaluations per second, single thread and with rayon.
//!
//! `cargo bench --bench perc`. Targets: ≥ 10⁶ basic-PERC evaluations per second per core and
//! ≥ 1.8× on 2 threads.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

use cohesion::perc::chain::BasicPerc;
use cohesion::perc::plan::{evaluate_scene, evaluate_terms};
use cohesion::perc::scene::{DEFAULT_SCENE_TOML, Scene};
use cohesion::perc::sweep::{Axis, Grid, evaluate_points};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;

fn perc(c: &mut Criterion) {
    let scene = Scene::from_toml_str(DEFAULT_SCENE_TOML).unwrap();
    let mut basic = Scene::from_toml_str(&format!(
        "{DEFAULT_SCENE_TOML}\n[model]\nstrength = \"perc\"\n"
    ))
    .unwrap();
    let mut g = c.benchmark_group("perc");
    g.throughput(Throughput::Elements(1));
    let chain = BasicPerc::seed_default();
    g.bench_function("basic_chain", |b| b.iter(|| black_box(&chain).fc_pa()));
    g.bench_function("scene_basic_terms", |b| {
        b.iter(|| evaluate_terms(black_box(&basic)))
    });
    g.bench_function("scene_extended_terms", |b| {
        b.iter(|| evaluate_terms(black_box(&scene)))
    });
    g.bench_function("scene_full_report", |b| {
        b.iter(|| evaluate_scene(black_box(&scene)))
    });
    g.finish();

    let grid = Grid::new(vec![
        Axis::parse("binder.mass_fraction=0.001:0.05:100:log").unwrap(),
        Axis::parse("particles.diameter_m=10e-6:100e-6:100").unwrap(),
    ])
    .unwrap();
    let indices: Vec<usize> = (0..grid.len()).collect();
    basic.model.strength = Some(cohesion::perc::scene::StrengthModel::Perc);
    let mut g = c.benchmark_group("sweep_10k_points");
    g.throughput(Throughput::Elements(grid.len() as u64));
    g.sample_size(20);
    for threads in [1usize, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        g.bench_function(format!("basic_{threads}_threads"), |b| {
            b.iter(|| pool.install(|| evaluate_points(&basic, &grid, &indices).unwrap()))
        });
    }
    g.finish();
}

criterion_group!(benches, perc);
criterion_main!(benches);
