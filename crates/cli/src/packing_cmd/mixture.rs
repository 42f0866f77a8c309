//! `cohesion mixture`: predicted contact statistics of a size distribution (no simulation).

use super::*;

/// `cohesion mixture`.
#[derive(Debug, Args)]
pub struct MixtureArgs {
    /// A size class D:MASS_FRACTION (repeatable), D in m.
    #[arg(
        long = "class",
        value_name = "D:MASS_FRACTION",
        required_unless_present_any = ["psd", "accuracy"],
        conflicts_with_all = ["psd", "accuracy"]
    )]
    pub classes: Vec<String>,
    /// A measured size distribution (PSD CSV file, docs/cli.md), discretised into classes.
    #[arg(long, value_name = "FILE", conflicts_with = "accuracy")]
    pub psd: Option<PathBuf>,
    /// Measure every mixture and packing-fraction model against jammed packings of a grid of
    /// binary (size ratios 1.5-5 at 10-90 % fines, 1:10 at 10 %) and three-class mixtures
    /// (Markdown report).
    #[arg(long)]
    pub accuracy: bool,
    /// With --accuracy: the simulations, read from FILE, or packed and written there when it is
    /// absent (JSON).
    #[arg(long, value_name = "FILE", requires = "accuracy")]
    pub simulations: Option<PathBuf>,
    /// With --accuracy: pack the simulations again even if --simulations exists.
    #[arg(long, requires = "accuracy")]
    pub regenerate: bool,
    /// With --accuracy --simulations FILE: pack the grid mixtures FILE lacks (a grid grown since
    /// it was written) and write FILE back with them, in grid order.
    #[arg(long, requires = "simulations")]
    pub pack_missing: bool,
    /// With --accuracy: also write the default model's measured error map (CSV) to FILE, the
    /// table the planner reads (crates/packing/data/mixture_model_error.csv).
    #[arg(long, value_name = "FILE", requires = "accuracy")]
    pub error_map: Option<PathBuf>,
    /// With --accuracy: the most spheres of one packing (default 20 000).
    #[arg(long, requires = "accuracy")]
    pub n_max: Option<usize>,
    /// At most this many classes from --psd (default: the fewest that keep d32, d43 and the
    /// span within 1 %).
    #[arg(long, value_name = "K", requires = "psd")]
    pub psd_classes: Option<usize>,
    /// Mixture model for the partial coordination numbers: shell-area-rattlers (the load-bearing
    /// spheres of a frictionless jammed packing), shell-area, surface-area or number.
    #[arg(long, default_value = "shell-area-rattlers")]
    pub model: String,
    /// Packing fraction (default: predicted by --packing-model).
    #[arg(long)]
    pub packing_fraction: Option<f64>,
    /// Model that predicts the packing fraction when --packing-fraction is absent.
    #[arg(long, value_enum, default_value_t = PackingModel::Cpm)]
    pub packing_model: PackingModel,
    /// Mean coordination, as of a monosize packing; shell-area-rattlers gives it to the
    /// load-bearing spheres and the rattlers none (default: Rumpf Zε = π at the packing
    /// fraction).
    #[arg(long)]
    pub coordination: Option<f64>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
    /// Write the result to FILE (atomically) instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub output: Option<PathBuf>,
}

/// Parses `D:MASS_FRACTION`.
pub fn parse_class(spec: &str) -> Result<(f64, f64), CliError> {
    let bad = || {
        CliError::input(format!(
            "--class {spec}: expected D:MASS_FRACTION with D > 0 (m) and a fraction >= 0"
        ))
    };
    let (d, x) = spec.split_once(':').ok_or_else(bad)?;
    let d: f64 = d.trim().parse().map_err(|_| bad())?;
    let x: f64 = x.trim().parse().map_err(|_| bad())?;
    if !(d.is_finite() && d > 0.0 && x.is_finite() && x >= 0.0) {
        return Err(bad());
    }
    Ok((d, x))
}

/// Runs `mixture`.
pub fn mixture(a: MixtureArgs) -> Result<(), CliError> {
    // clap's `requires` is not enforced beside --class's conflicts: checked here.
    if a.psd_classes.is_some() && a.psd.is_none() {
        return Err(CliError::input("--psd-classes needs --psd FILE"));
    }
    if !a.accuracy
        && (a.simulations.is_some() || a.regenerate || a.pack_missing || a.n_max.is_some())
    {
        return Err(CliError::input(
            "--simulations, --regenerate, --pack-missing and --n-max go with --accuracy",
        ));
    }
    if a.accuracy {
        return super::mixture_accuracy::run(
            a.simulations.as_deref(),
            a.regenerate,
            a.pack_missing,
            a.n_max.unwrap_or(20_000),
            a.output.as_deref(),
            a.error_map.as_deref(),
        );
    }
    let (classes, discretised) = match &a.psd {
        Some(path) => {
            let (c, d) = super::psd::psd_classes(path, a.psd_classes)?;
            (c, Some((path, d)))
        }
        None => (
            a.classes
                .iter()
                .map(|s| parse_class(s))
                .collect::<Result<Vec<_>, _>>()?,
            None,
        ),
    };
    let model = MixtureModel::from_name(&a.model).map_err(|_| {
        CliError::input(format!(
            "--model {}: unknown mixture model; expected one of {}",
            a.model,
            MixtureModel::ALL.map(MixtureModel::name).join(", ")
        ))
    })?;
    let request = MixtureRequest {
        model,
        packing_fraction: a.packing_fraction,
        packing_model: match a.packing_model {
            PackingModel::Cpm => PackingFractionModel::Cpm,
            PackingModel::YuStandish => PackingFractionModel::YuStandish,
            PackingModel::CpmJammed => PackingFractionModel::CpmJammed,
        },
        coordination: a.coordination,
    };
    let mut report = mixture_report(&classes, &request).map_err(flag_error)?;
    if let Some((path, d)) = &discretised {
        report.models.insert(0, super::psd::psd_note(path, d));
    }
    let m = &report;
    let (phi, fractions, models) = (m.packing_fraction, &m.contact_fractions, &m.models);
    let upper_bound = m.furnas_limit;
    let mut v =
        serde_json::to_value(m).map_err(|e| CliError::Failure(format!("mixture report: {e}")))?;
    if let Some(o) = v.as_object_mut() {
        // The distribution read (with --psd) goes before the models, as it always has.
        let models = o.remove("models").unwrap_or(Value::Null);
        o.insert(
            "size_distribution".into(),
            discretised
                .as_ref()
                .map_or(Value::Null, |(p, d)| super::psd::psd_json(p, d)),
        );
        o.insert("models".into(), models);
    }
    let mut sink = Sink::open(a.output.as_deref())?;
    write_value(&mut sink, a.format, &v, |w| {
        writeln!(
            w,
            "Mixture of {} classes: packing fraction {phi}, mean coordination {:.4} over all its spheres (rattlers included)",
            classes.len(),
            m.mean_coordination
        )?;
        for (i, (d, x)) in classes.iter().enumerate() {
            writeln!(
                w,
                "  class {i}: d = {d:e} m, mass {x}, number {:.5}, Z_i = {:.4}, Z_ij = {:?}{}",
                m.number_fractions[i],
                m.class_coordination[i],
                m.partial_coordination[i],
                m.rattler_fractions
                    .as_ref()
                    .map_or(String::new(), |r| format!(", rattlers {:.4}", r[i]))
            )?;
        }
        for (k, f) in fractions {
            writeln!(w, "  f_{k} = {f:.5}")?;
        }
        if let Some(b) = upper_bound {
            writeln!(
                w,
                "  Furnas limit (infinite size ratio, monosize 0.64): packing fraction <= {b:.5}"
            )?;
        }
        for s in models {
            writeln!(w, "  - {s}")?;
        }
        Ok(())
    })?;
    sink.finish()
}

/// A library error, its parameter named as the flag that gave it (`--packing-fraction = 0.9
/// is out of range`).
fn flag_error(e: cohesion_packing::PackingError) -> CliError {
    use cohesion_packing::PackingError;
    match e {
        PackingError::OutOfRange { parameter, .. }
            if matches!(parameter, "packing_fraction" | "coordination") =>
        {
            CliError::input(format!(
                "--{}",
                e.to_string()
                    .replace(parameter, &parameter.replace('_', "-"))
            ))
        }
        other => CliError::input(other.to_string()),
    }
}
