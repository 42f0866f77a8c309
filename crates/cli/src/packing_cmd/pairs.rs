//! `contacts --pairs FILE`: every contact of a packing as a row `force --input` reads.

use crate::error::CliError;
use crate::output::{Format, RecordWriter, Sink, Value};
use cohesion_packing::contacts::{ContactOptions, contact_pairs};
use cohesion_packing::io::Packing;
use std::path::Path;

/// The bridge columns `--pairs` adds for `force capillary --input` (all or none).
#[derive(Debug, Clone, Copy)]
pub(crate) struct BridgeColumns {
    pub(crate) volume_m3: f64,
    pub(crate) contact_angle_deg: f64,
    pub(crate) surface_tension_n_m: f64,
}

/// Writes the contacts of `p` to `path` (atomically) as CSV: `i,j,geometry,r1_m,r2_m,
/// separation_m` (sphere indices from 0 in file order; overlapping soft spheres at separation 0),
/// then the bridge columns if given. Returns (pairs, overlapping pairs, deepest overlap as a
/// fraction of the smaller diameter).
pub(crate) fn write_pairs(
    path: &Path,
    p: &Packing,
    opts: &ContactOptions,
    bridge: Option<BridgeColumns>,
) -> Result<(usize, usize, f64), CliError> {
    let pairs = contact_pairs(p, opts).map_err(|e| CliError::input(e.to_string()))?;
    let mut columns = vec!["i", "j", "geometry", "r1_m", "r2_m", "separation_m"];
    if bridge.is_some() {
        columns.extend(["volume_m3", "contact_angle_deg", "surface_tension_n_m"]);
    }
    let mut sink = Sink::open_for("--pairs", Some(path))?;
    let mut out = RecordWriter::new(sink.writer(), Format::Csv, columns, false)?;
    let (mut overlapping, mut deepest) = (0, 0.0f64);
    for c in &pairs {
        let (ri, rj) = (p.radii[c.i], p.radii[c.j]);
        if c.gap_m < 0.0 {
            overlapping += 1;
            deepest = deepest.max(-c.gap_m / (2.0 * ri.min(rj)));
        }
        let mut row = vec![
            Value::Int(c.i as i64),
            Value::Int(c.j as i64),
            Value::Str("sphere-sphere".into()),
            Value::Num(ri),
            Value::Num(rj),
            Value::Num(c.gap_m.max(0.0)),
        ];
        if let Some(b) = bridge {
            row.extend([
                Value::Num(b.volume_m3),
                Value::Num(b.contact_angle_deg),
                Value::Num(b.surface_tension_n_m),
            ]);
        }
        out.write(&row)?;
    }
    out.finish()?;
    sink.finish()?;
    Ok((pairs.len(), overlapping, deepest))
}
