//! The measurement behind the report: errors of every model against the exact solvers, and
//! times per evaluation, in one run.

use super::constant_radius::constant_radius_rows;
use super::*;
use cohesion_forces::capillary::accuracy::{
    COMPARED, COMPARED_CONSTANT_RADIUS, accuracy_grid, compare_family,
};
use rayon::prelude::*;

/// Everything the report shows, measured in one run.
pub(super) struct Measured {
    pub(super) families: usize,
    pub(super) rows: Vec<Row>,
    pub(super) failed: Vec<(Failed, String)>,
    /// (model, ns per evaluation, median relative error).
    pub(super) times: Vec<(CapillaryModelKind, f64, f64)>,
    pub(super) exact_ns: f64,
    pub(super) exact_cp_ns: f64,
}

/// Errors of every compared model against the exact solvers, and their times, on the grid.
pub(super) fn measure(pool: &rayon::ThreadPool) -> Measured {
    let grid = accuracy_grid();
    let results: Vec<Result<Vec<PointError>, String>> = pool.install(|| {
        grid.par_iter()
            .map(|spec| compare_family(*spec, &COMPARED).map_err(|e| e.to_string()))
            .collect()
    });
    let mut points: Vec<PointError> = Vec::new();
    let mut failed: Vec<(Failed, String)> = Vec::new();
    for (spec, r) in grid.iter().zip(results) {
        match r {
            Ok(p) => points.extend(p),
            Err(e) => failed.push((Failed::volume(spec, "young-laplace"), e)),
        }
    }
    // Timing on the grid points (single thread).
    let timing_points: Vec<(FamilySpec, f64)> = points
        .iter()
        .filter(|p| p.model == COMPARED[0])
        .map(|p| (p.spec, p.separation_m))
        .collect();
    let exact_subset: Vec<(FamilySpec, f64)> = timing_points.iter().step_by(23).copied().collect();
    let mut rows = Vec::new();
    let mut times = Vec::new();
    for model in COMPARED {
        let median = push_model_rows(&mut rows, &points, model);
        times.push((
            model,
            time_per_evaluation_ns(model, &timing_points, 5),
            median,
        ));
    }
    // Best of 3: the first pass also reads the exact solver's seed table (its rows, and each
    // node at first use).
    let exact_ns = time_per_evaluation_ns(CapillaryModelKind::YoungLaplace, &exact_subset, 3);
    let constant_radius = constant_radius_rows(&grid, pool);
    rows.extend(constant_radius.rows);
    failed.extend(constant_radius.failed);
    for model in COMPARED_CONSTANT_RADIUS {
        let median = rows
            .iter()
            .find(|r| r.model == model.name() && r.regime == "all")
            .map_or(f64::NAN, |r| r.median);
        times.push((
            model,
            time_per_evaluation_ns(model, &timing_points, 5),
            median,
        ));
    }
    let exact_cp_ns = time_per_evaluation_ns(
        CapillaryModelKind::YoungLaplaceConstantPressure,
        &exact_subset,
        1,
    );
    Measured {
        families: grid.len(),
        rows,
        failed,
        times,
        exact_ns,
        exact_cp_ns,
    }
}

/// The rows of one model against the exact fixed-volume solver (per regime and overall); its
/// overall median relative error.
fn push_model_rows(rows: &mut Vec<Row>, points: &[PointError], model: CapillaryModelKind) -> f64 {
    let mine: Vec<&PointError> = points.iter().filter(|p| p.model == model).collect();
    let row = |regime: &str, sel: &[&PointError]| {
        let (answered, refused, median, max) = summarise(sel);
        Row {
            model: model.name(),
            reference: "young-laplace",
            regime: regime.to_owned(),
            answered,
            refused,
            median,
            max,
        }
    };
    for regime in [Regime::Contact, Regime::MidRange, Regime::NearRupture] {
        let sel: Vec<&PointError> = mine
            .iter()
            .copied()
            .filter(|p| Regime::of(p.gap_fraction) == regime)
            .collect();
        rows.push(row(regime.name(), &sel));
    }
    let all = row("all", &mine);
    let median = all.median;
    rows.push(all);
    median
}
