//! The measurement behind the accuracy report (`cohesion accuracy`, the Python package's
//! `accuracy()`): the errors of every capillary model against the exact solvers on the
//! accuracy grid, per regime, and each model's time per evaluation, in one run. The families
//! are measured in parallel on the current rayon pool; errors do not depend on the thread count
//! (times do, and on the machine).
//!
//! - this module: the rows, their summaries, the timing and the fixed-volume models;
//! - [`constant_radius`]: the constant-radius models against the exact constant-pressure family;
//! - [`report`]: the report as the command line's JSON gives it (serde).

pub mod constant_radius;
pub mod report;

use crate::CapillaryModel;
use crate::capillary::accuracy::{
    COMPARED, COMPARED_CONSTANT_RADIUS, FamilySpec, KelvinSpec, PointError, Regime, accuracy_grid,
    compare_family,
};
use crate::capillary::model::CapillaryModelKind;
use constant_radius::constant_radius_rows;
use rayon::prelude::*;
use std::time::Instant;

/// One row of the report: a model's errors against an exact reference over one regime.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// The model measured.
    pub model: &'static str,
    /// The exact solution the model is measured against.
    pub reference: &'static str,
    /// The regime (contact, mid-range, near-rupture, all, ...).
    pub regime: String,
    /// Points the model answered.
    pub answered: usize,
    /// Points it refused.
    pub refused: usize,
    /// Median relative error of the answered points.
    pub median: f64,
    /// Largest relative error of the answered points.
    pub max: f64,
}

/// (answered, refused, median, max) of the points' relative errors.
pub fn summarise(points: &[&PointError]) -> (usize, usize, f64, f64) {
    let errs: Vec<f64> = points.iter().filter_map(|p| p.relative_error).collect();
    let (answered, median, max) = summarise_errors(errs);
    (answered, points.len() - answered, median, max)
}

/// (count, median, max) of relative errors.
pub fn summarise_errors(mut errs: Vec<f64>) -> (usize, f64, f64) {
    errs.sort_by(f64::total_cmp);
    let median = if errs.is_empty() {
        f64::NAN
    } else if errs.len() % 2 == 1 {
        errs[errs.len() / 2]
    } else {
        0.5 * (errs[errs.len() / 2 - 1] + errs[errs.len() / 2])
    };
    (errs.len(), median, errs.last().copied().unwrap_or(f64::NAN))
}

/// Median time per force evaluation (ns) of `model` over the given points.
pub fn time_per_evaluation_ns(
    model: CapillaryModelKind,
    points: &[(FamilySpec, f64)],
    repeats: usize,
) -> f64 {
    let bridges: Vec<_> = points
        .iter()
        .filter_map(|(s, h)| s.bridge().ok().map(|b| (b, *h)))
        .collect();
    let mut best = f64::INFINITY;
    for _ in 0..repeats {
        let start = Instant::now();
        let mut sink = 0.0;
        for (b, h) in &bridges {
            if let Ok(f) = model.force(b, *h) {
                sink += f.force_n;
            }
        }
        let ns = start.elapsed().as_nanos() as f64 / bridges.len().max(1) as f64;
        std::hint::black_box(sink);
        best = best.min(ns);
    }
    best
}

/// A family whose exact solution failed: geometry, the family parameter, θ, and the solver.
#[derive(Debug, Clone, PartialEq)]
pub struct Failed {
    /// The geometry.
    pub geometry: &'static str,
    /// The family parameter (`V/R*^3 = ...`, `|r_K|/R1 = ...`).
    pub parameter: String,
    /// Its contact angle (degrees).
    pub theta_deg: f64,
    /// The exact solver that failed.
    pub solver: &'static str,
}

impl Failed {
    /// A fixed-volume family.
    pub fn volume(s: &FamilySpec, solver: &'static str) -> Self {
        Self {
            geometry: s.geometry,
            parameter: format!("V/R*^3 = {:e}", s.volume_ratio),
            theta_deg: s.theta_deg,
            solver,
        }
    }

    /// A Kelvin-meniscus family.
    pub fn kelvin(s: &KelvinSpec) -> Self {
        Self {
            geometry: s.geometry,
            parameter: format!("|r_K|/R1 = {:e}", s.kelvin_ratio),
            theta_deg: s.theta_deg,
            solver: "young-laplace-constant-pressure",
        }
    }
}

/// Everything the report shows, measured in one run.
#[derive(Debug, Clone, PartialEq)]
pub struct Measured {
    /// Families of the grid (geometry × V/R*³ × θ).
    pub families: usize,
    /// Every row, fixed-volume models first.
    pub rows: Vec<Row>,
    /// Families whose exact solution failed, with why.
    pub failed: Vec<(Failed, String)>,
    /// (model, ns per evaluation, median relative error).
    pub times: Vec<(CapillaryModelKind, f64, f64)>,
    /// ns per evaluation of the exact fixed-volume solver.
    pub exact_ns: f64,
    /// ns per evaluation of the exact constant-pressure solver.
    pub exact_cp_ns: f64,
}

/// Errors of every compared model against the exact solvers, and their times, on the grid.
pub fn measure() -> Measured {
    let grid = accuracy_grid();
    let results: Vec<Result<Vec<PointError>, String>> = grid
        .par_iter()
        .map(|spec| compare_family(*spec, &COMPARED).map_err(|e| e.to_string()))
        .collect();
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
    let constant_radius = constant_radius_rows(&grid);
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
