//! Writes the table's rupture gaps on the dense angle axis: every node's family traced by the
//! exact solver itself (on every core; the result does not depend on the thread count).
//!
//! `cargo run --release -p cohesion-forces --example young_laplace_rupture_gaps -- crates/forces/data/young_laplace_rupture_gaps.bin`

use cohesion_forces::capillary::young_laplace_table::rupture_gaps::{
    NODES, RuptureGaps, node_of, trace_gap,
};
use rayon::prelude::*;

fn main() {
    let Some(path) = std::env::args().nth(1) else {
        eprintln!("usage: young_laplace_rupture_gaps OUTPUT.bin");
        std::process::exit(2);
    };
    let start = std::time::Instant::now();
    let nodes: Vec<_> = (0..NODES)
        .into_par_iter()
        .map(|k| {
            let (iw, ix, it) = node_of(k);
            trace_gap(iw, ix, it)
        })
        .collect();
    let failed: Vec<_> = (0..NODES)
        .filter(|k| nodes[*k].is_none())
        .map(node_of)
        .collect();
    eprintln!(
        "{} nodes traced in {:.1} s; {} did not trace: {:?}",
        NODES,
        start.elapsed().as_secs_f64(),
        failed.len(),
        failed
    );
    let bytes = RuptureGaps::from_nodes(&nodes).to_bytes();
    let tmp = format!("{path}.partial");
    std::fs::write(&tmp, &bytes)
        .and_then(|()| std::fs::rename(&tmp, &path))
        .unwrap_or_else(|e| {
            eprintln!("cannot write {path}: {e}");
            std::process::exit(1);
        });
    eprintln!("wrote {path} ({} bytes)", bytes.len());
}
