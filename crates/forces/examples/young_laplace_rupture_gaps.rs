//! Writes the table's rupture gaps on the dense angle axis: every node's family traced by the
//! exact solver itself (on every core; the result does not depend on the thread count).
//!
//! `cargo run --release -p cohesion-forces --example young_laplace_rupture_gaps -- crates/forces/data/young_laplace_rupture_gaps.bin`

use cohesion_forces::capillary::young_laplace_table::builder::{trace_all, write_whole};
use cohesion_forces::capillary::young_laplace_table::rupture_gaps::{
    NODES, RuptureGaps, node_of, trace_gap,
};

fn main() {
    let Some(path) = std::env::args().nth(1) else {
        eprintln!("usage: young_laplace_rupture_gaps OUTPUT.bin");
        std::process::exit(2);
    };
    let (nodes, failed, seconds) = trace_all(NODES, |k| {
        let (iw, ix, it) = node_of(k);
        trace_gap(iw, ix, it)
    });
    let failed: Vec<_> = failed.into_iter().map(node_of).collect();
    eprintln!(
        "{NODES} nodes traced in {seconds:.1} s; {} did not trace: {failed:?}",
        failed.len()
    );
    let bytes = RuptureGaps::from_nodes(&nodes).to_bytes();
    write_whole(&path, &bytes).unwrap_or_else(|e| {
        eprintln!("cannot write {path}: {e}");
        std::process::exit(1);
    });
    eprintln!("wrote {path} ({} bytes)", bytes.len());
}
