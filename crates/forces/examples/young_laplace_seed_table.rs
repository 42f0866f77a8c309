//! Writes the exact solver's seed table (CSV) to standard output: every node's family is traced
//! by the solver itself.
//!
//! `cargo run --release -p cohesion-forces --example young_laplace_seed_table > crates/forces/data/young_laplace_seeds.csv`

use cohesion_forces::capillary::young_laplace_seeds::SeedTable;

fn main() {
    print!("{}", SeedTable::build().to_csv());
}
