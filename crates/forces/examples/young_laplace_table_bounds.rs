//! Measures the interpolated exact solver against the exact solver in every region of its
//! domain (stratified seeded random points, edges included) and writes the bounds CSV.
//!
//! `cargo run --release -p cohesion-forces --example young_laplace_table_bounds -- 2000 1 fine > crates/forces/data/young_laplace_table_bounds.csv`
//! `cargo run --release -p cohesion-forces --example young_laplace_table_bounds -- 2000 1 coarse > crates/forces/data/young_laplace_table_bounds_coarse.csv`
//!
//! The arguments: the points per region (default 2 000: 2 240 000 points in all), the seed
//! (default 1; a run with another seed is the check that the committed bounds hold on points
//! they were not measured on) and the order of the interpolant (`fine`, the default, or
//! `coarse`).

use cohesion_forces::capillary::young_laplace_table::bounds::{Bounds, Measured, Region};
use cohesion_forces::capillary::young_laplace_table::measure::measure_region;
use cohesion_forces::capillary::young_laplace_table::order::Order;
use rayon::prelude::*;
use std::collections::BTreeMap;

fn main() {
    let per_region: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(2000);
    let seed: u64 = std::env::args()
        .nth(2)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1);
    let order = match std::env::args().nth(3).as_deref() {
        None | Some("fine") => Order::Fine,
        Some("coarse") => Order::Coarse,
        Some(other) => {
            eprintln!("order = {other:?}: must be fine or coarse");
            std::process::exit(2);
        }
    };
    let start = std::time::Instant::now();
    let regions: Vec<Region> = Region::all().collect();
    let measured: BTreeMap<Region, Measured> = regions
        .par_iter()
        .map(|&r| (r, measure_region(r, per_region, seed, order)))
        .collect();
    let points: usize = measured.values().map(|m| m.points).sum();
    eprintln!(
        "{points} points in {} regions measured in {:.1} s",
        regions.len(),
        start.elapsed().as_secs_f64()
    );
    print!("{}", Bounds::from_measured(measured).to_csv_for(order));
}
