//! `cohesion accuracy --region-map`: the largest relative error of every `auto` candidate per
//! region, measured against the exact solver.

use super::*;
use crate::output::Sink;
use rayon::prelude::*;

/// Measures the `auto` region map: the largest relative error of every candidate per region.
pub(super) fn write_region_map(
    path: &std::path::Path,
    pool: &rayon::ThreadPool,
) -> Result<(), CliError> {
    use cohesion_forces::capillary::accuracy::sample_regions;
    use cohesion_forces::capillary::auto::{CANDIDATES, Region};
    use cohesion_forces::capillary::young_laplace::TracedFamily;
    use std::collections::BTreeMap;
    let samples = sample_regions();
    // One exact family per distinct sample configuration.
    let mut specs: Vec<FamilySpec> = Vec::new();
    for (_, spec, _) in &samples {
        if !specs.contains(spec) {
            specs.push(*spec);
        }
    }
    let per_spec: Vec<Vec<(Region, &'static str, f64)>> = pool.install(|| {
        specs
            .par_iter()
            .map(|spec| {
                let mut out = Vec::new();
                let regions: Vec<&(Region, FamilySpec, Vec<f64>)> =
                    samples.iter().filter(|s| s.1 == *spec).collect();
                let prepared = spec
                    .bridge()
                    .ok()
                    .and_then(|b| TracedFamily::new(&b).ok().map(|t| (b, t)));
                for (region, _, gaps) in regions {
                    for model in CANDIDATES {
                        let worst = match &prepared {
                            None => f64::INFINITY,
                            Some((bridge, exact)) => worst_error(model, bridge, exact, gaps),
                        };
                        out.push((*region, model.name(), worst));
                    }
                }
                out
            })
            .collect()
    });
    let mut map: BTreeMap<(Region, &'static str), f64> = BTreeMap::new();
    for rows in per_spec {
        for (region, model, err) in rows {
            let e = map.entry((region, model)).or_insert(0.0);
            *e = e.max(err);
        }
    }
    let mut sink = Sink::open_for("--region-map", Some(path))?;
    let w = sink.writer();
    let io = |e| CliError::io("--region-map", e);
    writeln!(w, "# measured by `cohesion accuracy --region-map` against the exact Young-Laplace solver; do not edit").map_err(io)?;
    writeln!(
        w,
        "geometry,volume_decade,angle_band,gap_band,model,max_relative_error"
    )
    .map_err(io)?;
    for ((r, model), err) in &map {
        let e = if err.is_finite() {
            format!("{err:.6e}")
        } else {
            "inf".into()
        };
        writeln!(
            w,
            "{},{},{},{},{model},{e}",
            r.geometry, r.volume_decade, r.angle_band, r.gap_band
        )
        .map_err(io)?;
    }
    sink.finish()
}

/// The largest relative error of `model` against the traced exact family over the gaps (as
/// fractions of Lian's rupture distance); ∞ where either side fails or the error is not a
/// number.
fn worst_error(
    model: cohesion_forces::capillary::model::CapillaryModelKind,
    bridge: &cohesion_forces::Bridge,
    exact: &cohesion_forces::capillary::young_laplace::TracedFamily,
    gaps: &[f64],
) -> f64 {
    use cohesion_forces::capillary::rupture::lian_rupture_distance_m;
    let mut worst: f64 = 0.0;
    let s_c =
        lian_rupture_distance_m(bridge.volume_m3(), bridge.contact_angle()).unwrap_or(f64::NAN);
    for &frac in gaps {
        let h = frac * s_c;
        let e = match exact.force_n(1.0, h) {
            Ok(e) => e,
            Err(_) => {
                worst = f64::INFINITY;
                continue;
            }
        };
        let err = match model.force(bridge, h) {
            Err(_) => f64::INFINITY,
            Ok(f) if e == 0.0 => {
                if f.force_n == 0.0 {
                    0.0
                } else {
                    f64::INFINITY
                }
            }
            Ok(f) => ((f.force_n - e) / e).abs(),
        };
        worst = worst.max(if err.is_nan() { f64::INFINITY } else { err });
    }
    worst
}
