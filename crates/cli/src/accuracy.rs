//! `cohesion accuracy`: the speed-against-error report of the capillary models.

use crate::error::CliError;
use crate::output::{Format, Sink, write_json_pretty};
use crate::plot::{AxisSpec, Series, line_plot};
use clap::Args;
use cohesion_forces::CapillaryModel;
use cohesion_forces::capillary::accuracy::{
    COMPARED, COMPARED_CONSTANT_RADIUS, FamilySpec, KelvinSpec, PointError, Regime, accuracy_grid,
    compare_family, compare_family_constant_pressure, compare_kelvin, kelvin_grid,
};
use cohesion_forces::capillary::model::CapillaryModelKind;
use rayon::prelude::*;
use serde_json::json;
use std::path::PathBuf;
use std::time::Instant;

/// `cohesion accuracy`.
#[derive(Debug, Args)]
pub struct AccuracyArgs {
    /// Draw median error against time per evaluation (a Pareto chart) into an SVG file.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
    /// Output format (text is a Markdown table).
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
    /// Write the report to FILE (atomically) instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// Worker threads for the exact solutions (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Instead of the report, measure the region map of `--model auto` and write it as CSV
    /// (the committed map is crates/forces/data/auto_region_map.csv).
    #[arg(long, value_name = "FILE.csv")]
    pub region_map: Option<PathBuf>,
}

struct Row {
    model: &'static str,
    /// The exact solution the model is measured against.
    reference: &'static str,
    regime: String,
    answered: usize,
    refused: usize,
    median: f64,
    max: f64,
}

fn summarise(points: &[&PointError]) -> (usize, usize, f64, f64) {
    let errs: Vec<f64> = points.iter().filter_map(|p| p.relative_error).collect();
    let (answered, median, max) = summarise_errors(errs);
    (answered, points.len() - answered, median, max)
}

/// (count, median, max) of relative errors.
fn summarise_errors(mut errs: Vec<f64>) -> (usize, f64, f64) {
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
fn time_per_evaluation_ns(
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
struct Failed {
    geometry: &'static str,
    parameter: String,
    theta_deg: f64,
    solver: &'static str,
}

impl Failed {
    fn volume(s: &FamilySpec, solver: &'static str) -> Self {
        Self {
            geometry: s.geometry,
            parameter: format!("V/R*^3 = {:e}", s.volume_ratio),
            theta_deg: s.theta_deg,
            solver,
        }
    }

    fn kelvin(s: &KelvinSpec) -> Self {
        Self {
            geometry: s.geometry,
            parameter: format!("|r_K|/R1 = {:e}", s.kelvin_ratio),
            theta_deg: s.theta_deg,
            solver: "young-laplace-constant-pressure",
        }
    }
}

struct ConstantRadius {
    rows: Vec<Row>,
    failed: Vec<(Failed, String)>,
}

/// Rows of the constant-radius models against the exact constant-pressure family.
fn constant_radius_rows(grid: &[FamilySpec], pool: &rayon::ThreadPool) -> ConstantRadius {
    const REFERENCE: &str = "young-laplace-constant-pressure";
    let mut rows = Vec::new();
    let mut failed = Vec::new();
    let results: Vec<Result<Vec<PointError>, String>> = pool.install(|| {
        grid.par_iter()
            .map(|spec| {
                compare_family_constant_pressure(*spec, &COMPARED_CONSTANT_RADIUS)
                    .map_err(|e| e.to_string())
            })
            .collect()
    });
    let mut points = Vec::new();
    for (spec, r) in grid.iter().zip(results) {
        match r {
            Ok(p) => points.extend(p),
            Err(e) => failed.push((Failed::volume(spec, REFERENCE), e)),
        }
    }
    for model in COMPARED_CONSTANT_RADIUS {
        let mine: Vec<&PointError> = points.iter().filter(|p| p.model == model).collect();
        for regime in [
            Some(Regime::Contact),
            Some(Regime::MidRange),
            Some(Regime::NearRupture),
            None,
        ] {
            let sel: Vec<&PointError> = mine
                .iter()
                .copied()
                .filter(|p| regime.is_none_or(|r| Regime::of(p.gap_fraction) == r))
                .collect();
            let (answered, refused, median, max) = summarise(&sel);
            rows.push(Row {
                model: model.name(),
                reference: REFERENCE,
                regime: regime.map_or("all", Regime::name).to_owned(),
                answered,
                refused,
                median,
                max,
            });
        }
    }
    let kelvin = kelvin_grid();
    let results: Vec<Result<Vec<(f64, f64)>, String>> = pool.install(|| {
        kelvin
            .par_iter()
            .map(|spec| compare_kelvin(*spec).map_err(|e| e.to_string()))
            .collect()
    });
    let mut errors: Vec<(KelvinSpec, f64, f64)> = Vec::new();
    for (spec, r) in kelvin.iter().zip(results) {
        match r {
            Ok(p) => errors.extend(p.into_iter().map(|(frac, e)| (*spec, frac, e))),
            Err(e) => failed.push((Failed::kelvin(spec), e)),
        }
    }
    let regimes = [Regime::Contact, Regime::MidRange, Regime::NearRupture];
    let mut push = |regime: String, sel: Vec<f64>| {
        // Eq. 3-6 answers everywhere (zero force beyond its reach counts as an error).
        let (answered, median, max) = summarise_errors(sel);
        rows.push(Row {
            model: "kelvin-meniscus (Eq. 3-6)",
            reference: REFERENCE,
            regime,
            answered,
            refused: 0,
            median,
            max,
        });
    };
    for regime in regimes {
        push(
            regime.name().to_owned(),
            errors
                .iter()
                .filter(|(_, f, _)| Regime::of(*f) == regime)
                .map(|e| e.2)
                .collect(),
        );
    }
    push("all".to_owned(), errors.iter().map(|e| e.2).collect());
    for ratio in cohesion_forces::capillary::accuracy::KELVIN_RATIOS {
        for regime in regimes {
            let label = format!("{}, |r_K|/R1 = {ratio:e}", regime.name());
            push(
                label,
                errors
                    .iter()
                    .filter(|(s, f, _)| s.kelvin_ratio == ratio && Regime::of(*f) == regime)
                    .map(|e| e.2)
                    .collect(),
            );
        }
    }
    ConstantRadius { rows, failed }
}

/// Runs `accuracy`.
pub fn run(a: AccuracyArgs) -> Result<(), CliError> {
    let pool = crate::threads::pool(a.threads)?;
    if let Some(path) = &a.region_map {
        return write_region_map(path, &pool);
    }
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
        let mine: Vec<&PointError> = points.iter().filter(|p| p.model == model).collect();
        for regime in [Regime::Contact, Regime::MidRange, Regime::NearRupture] {
            let sel: Vec<&PointError> = mine
                .iter()
                .copied()
                .filter(|p| Regime::of(p.gap_fraction) == regime)
                .collect();
            let (answered, refused, median, max) = summarise(&sel);
            rows.push(Row {
                model: model.name(),
                reference: "young-laplace",
                regime: regime.name().to_owned(),
                answered,
                refused,
                median,
                max,
            });
        }
        let (answered, refused, median, max) = summarise(&mine);
        rows.push(Row {
            model: model.name(),
            reference: "young-laplace",
            regime: "all".to_owned(),
            answered,
            refused,
            median,
            max,
        });
        times.push((
            model,
            time_per_evaluation_ns(model, &timing_points, 5),
            median,
        ));
    }
    // Best of 3: the first pass also reads the exact solver's seed table (its rows, and each
    // node at first use).
    let exact_ns = time_per_evaluation_ns(CapillaryModelKind::YoungLaplace, &exact_subset, 3);
    let constant_radius = constant_radius_rows(&grid, &pool);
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
    let mut sink = Sink::open(a.output.as_deref())?;
    let w = sink.writer();
    let io = |e| CliError::io("output", e);
    match a.format {
        Format::Json => {
            let v = json!({
                "grid": {"families": grid.len(), "exact_failures": failed.len(), "points_per_family": cohesion_forces::capillary::accuracy::GAP_FRACTIONS.len()},
                "rows": rows.iter().map(|r| json!({"model": r.model, "reference": r.reference, "regime": r.regime, "points": r.answered, "refused": r.refused, "median_relative_error": r.median, "max_relative_error": r.max})).collect::<Vec<_>>(),
                "time_per_evaluation_ns": times.iter().map(|(m, t, _)| json!({"model": m.name(), "ns": t})).chain([json!({"model": "young-laplace", "ns": exact_ns}), json!({"model": "young-laplace-constant-pressure", "ns": exact_cp_ns})]).collect::<Vec<_>>(),
                "exact_failures": failed.iter().map(|(s, e)| json!({"geometry": s.geometry, "family": format!("{} ({})", s.parameter, s.solver), "theta_deg": s.theta_deg, "error": e})).collect::<Vec<_>>(),
            });
            write_json_pretty(w, &v)?;
        }
        Format::Csv => {
            use crate::output::{RecordWriter, Value};
            let columns = [
                "model",
                "regime",
                "points",
                "refused",
                "median_relative_error",
                "max_relative_error",
                "reference",
            ];
            let finite = |x: f64| {
                if x.is_finite() {
                    Value::Num(x)
                } else {
                    Value::Missing
                }
            };
            let mut out = RecordWriter::new(&mut *w, Format::Csv, columns, false)?;
            for r in &rows {
                out.write(&[
                    Value::Str(r.model.to_string()),
                    Value::Str(r.regime.to_string()),
                    Value::Int(r.answered as i64),
                    Value::Int(r.refused as i64),
                    finite(r.median),
                    finite(r.max),
                    Value::Str(r.reference.to_string()),
                ])?;
            }
            out.finish()?;
        }
        Format::Text => {
            let fixed_volume_failures = failed
                .iter()
                .filter(|(f, _)| f.solver == "young-laplace")
                .count();
            writeln!(w, "Grid: {} families (geometry x V/R*^3 x theta) x {} gaps; the exact fixed-volume solution failed for {} families, the constant-pressure one for {} (left out, listed below).\n", grid.len(), cohesion_forces::capillary::accuracy::GAP_FRACTIONS.len(), fixed_volume_failures, failed.len() - fixed_volume_failures).map_err(io)?;
            writeln!(
                w,
                "| model | regime | points | refused | median rel. error | max rel. error |"
            )
            .map_err(io)?;
            writeln!(w, "|---|---|---:|---:|---:|---:|").map_err(io)?;
            for r in rows.iter().filter(|r| r.reference == "young-laplace") {
                writeln!(
                    w,
                    "| {} | {} | {} | {} | {:.2e} | {:.2e} |",
                    r.model, r.regime, r.answered, r.refused, r.median, r.max
                )
                .map_err(io)?;
            }
            writeln!(
                w,
                "\nConstant radius (volatile liquids), against the exact constant-pressure family \
                 (young-laplace-constant-pressure): `laplace-constant-radius` on the same grid, its \
                 family through the exact contact bridge of each volume; the Kelvin meniscus of seed \
                 Eq. 3-6 over |r_K|/R1 = 1e-6 ... 1e-2 x theta x geometry (regimes also by |r_K|/R1).\n"
            )
            .map_err(io)?;
            writeln!(
                w,
                "| model | regime | points | refused | median rel. error | max rel. error |"
            )
            .map_err(io)?;
            writeln!(w, "|---|---|---:|---:|---:|---:|").map_err(io)?;
            for r in rows.iter().filter(|r| r.reference != "young-laplace") {
                writeln!(
                    w,
                    "| {} | {} | {} | {} | {:.2e} | {:.2e} |",
                    r.model, r.regime, r.answered, r.refused, r.median, r.max
                )
                .map_err(io)?;
            }
            writeln!(w, "\n| model | time per evaluation |").map_err(io)?;
            writeln!(w, "|---|---:|").map_err(io)?;
            for (m, t, _) in &times {
                writeln!(w, "| {} | {:.0} ns |", m.name(), t).map_err(io)?;
            }
            writeln!(
                w,
                "| young-laplace (exact, a new bridge per call: seeded, traced where the seed table does not serve it) | {:.0} µs |",
                exact_ns / 1000.0
            )
            .map_err(io)?;
            writeln!(
                w,
                "| young-laplace-constant-pressure (exact, contact + family per call) | {:.0} µs |",
                exact_cp_ns / 1000.0
            )
            .map_err(io)?;
            if !failed.is_empty() {
                writeln!(w, "\nExact-solver failures:").map_err(io)?;
                for (s, e) in &failed {
                    writeln!(
                        w,
                        "- {} {} ({}), theta = {}°: {e}",
                        s.geometry, s.parameter, s.solver, s.theta_deg
                    )
                    .map_err(io)?;
                }
            }
        }
    }
    if let Some(path) = &a.plot {
        let mut series: Vec<Series> = times
            .iter()
            .filter(|(_, t, m)| t.is_finite() && m.is_finite() && *m > 0.0)
            .map(|(model, t, median)| Series::markers(model.name(), vec![(*t, *median)]))
            .collect();
        series.push(Series::markers(
            "young-laplace (reference; quadrature refinement agrees to 1e-11)",
            vec![(exact_ns, 1e-11)],
        ));
        let x = AxisSpec::plain("time per evaluation (ns)", true);
        let y = AxisSpec::plain("median relative error against Young-Laplace", true);
        line_plot(
            path,
            "Capillary models: error against cost",
            &x,
            &y,
            &series,
        )?;
    }
    sink.finish()
}

/// Measures the `auto` region map: the largest relative error of every candidate per region.
fn write_region_map(path: &std::path::Path, pool: &rayon::ThreadPool) -> Result<(), CliError> {
    use cohesion_forces::capillary::accuracy::sample_regions;
    use cohesion_forces::capillary::auto::{CANDIDATES, Region};
    use cohesion_forces::capillary::rupture::lian_rupture_distance_m;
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
                        let mut worst: f64 = 0.0;
                        match &prepared {
                            None => worst = f64::INFINITY,
                            Some((bridge, exact)) => {
                                let s_c = lian_rupture_distance_m(
                                    bridge.volume_m3(),
                                    bridge.contact_angle(),
                                )
                                .unwrap_or(f64::NAN);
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
                                    worst =
                                        worst.max(if err.is_nan() { f64::INFINITY } else { err });
                                }
                            }
                        }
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
