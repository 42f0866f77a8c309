//! What makes a sweep's output its own: the fingerprint of its scene, grid, shard and version,
//! and the check of each row of a partial file against the grid.

use super::FLOW_COLUMNS;
use super::points::Points;
use cohesion_perc::scene::Scene;
use cohesion_perc::sweep::Grid;

/// FNV-1a, 64 bits: a stable hash (std's hasher may change between Rust releases, and a
/// fingerprint must be the same for the build that resumes a file as for the one that wrote it).
fn fnv1a(bytes: &[u8], mut h: u64) -> u64 {
    for b in bytes {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// The fingerprint of a sweep: this version of cohesion, the whole scene and every axis value
/// (bit for bit), as 16 hex digits; the same for all shards of one sweep (`merge` checks it),
/// so a partial file also records its shard (`resume_stamp`).
pub fn fingerprint(scene: &Scene, grid: &Grid) -> String {
    let mut h = 0xcbf2_9ce4_8422_2325;
    let version = concat!("cohesion ", env!("CARGO_PKG_VERSION"), "\n");
    h = fnv1a(version.as_bytes(), h);
    let toml = scene.to_toml().unwrap_or_else(|e| e.to_string());
    h = fnv1a(toml.as_bytes(), h);
    if let Some(file) = scene.measured_packing.as_ref() {
        h = fnv1a(format!("{file:?}").as_bytes(), h);
    }
    for axis in &grid.axes {
        h = fnv1a(axis.key.as_bytes(), h);
        for v in &axis.values {
            h = fnv1a(&v.to_bits().to_le_bytes(), h);
        }
    }
    format!("{h:016x}")
}

/// What a partial file must have been written by: the sweep's fingerprint and its points.
pub fn resume_stamp(fingerprint: &str, points: &Points) -> String {
    format!("sweep {fingerprint}, {}", points.describe())
}

/// Checks the `i`-th row of a partial file: its field count, the grid values of its point, and
/// that every number is finite.
pub fn check_row(
    i: usize,
    line: &str,
    columns: &[String],
    grid: &Grid,
    points: &Points,
) -> Result<(), String> {
    if i >= points.len() {
        return Err("the partial file has more rows than this sweep".into());
    }
    let index = points.get(i);
    let record = csv::ReaderBuilder::new()
        .has_headers(false)
        .from_reader(line.as_bytes())
        .records()
        .next()
        .and_then(Result::ok)
        .ok_or("not a CSV row")?;
    let fields: Vec<&str> = record.iter().collect();
    if fields.len() != columns.len() {
        return Err(format!(
            "{} fields where the header has {}",
            fields.len(),
            columns.len()
        ));
    }
    let mut expected = Vec::with_capacity(grid.axes.len() + 1);
    if points.is_shard() {
        expected.push(index as f64);
    }
    expected.extend(grid.point(index));
    for (k, (field, column)) in fields.iter().zip(columns).enumerate() {
        // The flow and shard columns are words (or empty ffc); they follow from the numbers,
        // which are checked, and from the fingerprint.
        if FLOW_COLUMNS.contains(&column.as_str())
            || super::SHARD_COLUMNS.contains(&column.as_str())
        {
            continue;
        }
        let v: f64 = field
            .parse()
            .ok()
            .filter(|v: &f64| v.is_finite())
            .ok_or_else(|| format!("{column} = '{field}' is not a finite number"))?;
        if let Some(&e) = expected.get(k)
            && v != e
        {
            return Err(format!(
                "{column} = {field} is not this sweep's grid value {e:?}"
            ));
        }
    }
    Ok(())
}
