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
    /// binary (size ratios 1.5-5, 10-90 % fines) and three-class mixtures (Markdown report).
    #[arg(long)]
    pub accuracy: bool,
    /// With --accuracy: the simulations, read from FILE, or packed and written there when it is
    /// absent (JSON).
    #[arg(long, value_name = "FILE", requires = "accuracy")]
    pub simulations: Option<PathBuf>,
    /// With --accuracy: pack the simulations again even if --simulations exists.
    #[arg(long, requires = "accuracy")]
    pub regenerate: bool,
    /// With --accuracy: the most spheres of one packing (default 20 000).
    #[arg(long, requires = "accuracy")]
    pub n_max: Option<usize>,
    /// At most this many classes from --psd (default: the fewest that keep d32, d43 and the
    /// span within 1 %).
    #[arg(long, value_name = "K", requires = "psd")]
    pub psd_classes: Option<usize>,
    /// Mixture model for the partial coordination numbers: shell-area, surface-area or number.
    #[arg(long, default_value = "shell-area-rattlers")]
    pub model: String,
    /// Packing fraction (default: predicted by --packing-model).
    #[arg(long)]
    pub packing_fraction: Option<f64>,
    /// Model that predicts the packing fraction when --packing-fraction is absent.
    #[arg(long, value_enum, default_value_t = PackingModel::Cpm)]
    pub packing_model: PackingModel,
    /// Mean coordination (default: Rumpf Zε = π at the packing fraction).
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
    if !a.accuracy && (a.simulations.is_some() || a.regenerate || a.n_max.is_some()) {
        return Err(CliError::input(
            "--simulations, --regenerate and --n-max go with --accuracy",
        ));
    }
    if a.accuracy {
        return super::mixture_accuracy::run(
            a.simulations.as_deref(),
            a.regenerate,
            a.n_max.unwrap_or(20_000),
            a.output.as_deref(),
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
    let psd = SizeDistribution::from_mass_fractions(&classes)
        .map_err(|e| CliError::input(e.to_string()))?;
    let model = MixtureModel::from_name(&a.model).map_err(|_| {
        CliError::input(format!(
            "--model {}: unknown mixture model; expected one of {}",
            a.model,
            MixtureModel::ALL.map(MixtureModel::name).join(", ")
        ))
    })?;
    let mut models = vec![format!("partial coordination: {}", model.name())];
    if let Some((path, d)) = &discretised {
        models.insert(0, super::psd::psd_note(path, d));
    }
    let phi = packing_fraction(&a, &classes, &mut models)?;
    let z = mean_coordination(&a, phi, &mut models)?;
    let m = predict_mixture_contacts(&psd, model, z).map_err(|e| CliError::input(e.to_string()))?;
    let upper_bound = furnas_upper_bound(&classes)?;
    let fractions: Vec<(String, f64)> = m
        .contact_fractions
        .iter()
        .map(|((i, j), f)| (format!("{i}-{j}"), *f))
        .collect();
    let v = json!({
        "packing_fraction": phi,
        "mean_coordination": m.mean_coordination,
        "class_coordination": m.class_coordination,
        "partial_coordination": m.partial_coordination,
        "contact_fractions": fractions_json(&fractions),
        "number_fractions": psd.number_fractions(),
        "rattler_fractions": m.rattler_fractions,
        "furnas_limit": upper_bound,
        "size_distribution": discretised.as_ref().map(|(p, d)| super::psd::psd_json(p, d)),
        "models": models,
    });
    let mut sink = Sink::open(a.output.as_deref())?;
    write_value(&mut sink, a.format, &v, |w| {
        writeln!(
            w,
            "Mixture of {} classes: packing fraction {phi}, mean coordination {:.4}",
            classes.len(),
            m.mean_coordination
        )?;
        for (i, (d, x)) in classes.iter().enumerate() {
            writeln!(
                w,
                "  class {i}: d = {d:e} m, mass {x}, number {:.5}, Z_i = {:.4}, Z_ij = {:?}{}",
                psd.number_fractions()[i],
                m.class_coordination[i],
                m.partial_coordination[i],
                m.rattler_fractions
                    .as_ref()
                    .map_or(String::new(), |r| format!(", rattlers {:.4}", r[i]))
            )?;
        }
        for (k, f) in &fractions {
            writeln!(w, "  f_{k} = {f:.5}")?;
        }
        if let Some(b) = upper_bound {
            writeln!(
                w,
                "  Furnas limit (infinite size ratio, monosize 0.64): packing fraction <= {b:.5}"
            )?;
        }
        for s in &models {
            writeln!(w, "  - {s}")?;
        }
        Ok(())
    })?;
    sink.finish()
}

/// The mixture's packing fraction: given, or by the chosen packing model (noted in `models`).
fn packing_fraction(
    a: &MixtureArgs,
    classes: &[(f64, f64)],
    models: &mut Vec<String>,
) -> Result<f64, CliError> {
    Ok(match a.packing_fraction {
        Some(p) => {
            if !(p.is_finite() && p > 0.0 && p < 0.7405) {
                return Err(CliError::input(format!(
                    "--packing-fraction = {p} is out of range: must be in (0, 0.7405)"
                )));
            }
            models.push("packing fraction: given".into());
            p
        }
        None => {
            use cohesion_packing::packing_fraction::{cpm, yu_standish};
            let (phi, name) = match a.packing_model {
                PackingModel::Cpm => (
                    cpm::cpm_packing_fraction(
                        classes,
                        MONOSIZE_PACKING_FRACTION,
                        cpm::COMPACTION_VIBRATED_COMPRESSED,
                    ),
                    "de Larrard's compressible packing model (monosize 0.64, K = 9)",
                ),
                PackingModel::YuStandish => (
                    yu_standish::yu_standish_packing_fraction(classes, MONOSIZE_PACKING_FRACTION),
                    "Yu and Standish's linear packing model (monosize 0.64)",
                ),
            };
            let phi = phi.map_err(|e| CliError::input(e.to_string()))?;
            models.push(format!("packing fraction: {name}"));
            phi
        }
    })
}

/// The mean coordination: given, or Rumpf's Z = π/porosity at `phi` (noted in `models`).
fn mean_coordination(a: &MixtureArgs, phi: f64, models: &mut Vec<String>) -> Result<f64, CliError> {
    Ok(match a.coordination {
        Some(z) => {
            // A mean coordination beyond 100 contacts per particle describes no packing (even a
            // 1:10 mixture's coarse class has about 300, its mean far below).
            if !(z.is_finite() && z > 0.0 && z <= 100.0) {
                return Err(CliError::input(format!(
                    "--coordination = {} is out of range: must be in (0, 100]",
                    cohesion_forces::error::brief(z)
                )));
            }
            models.push("mean coordination: given".into());
            z
        }
        None => {
            let c = MonosizeCoordination::Rumpf;
            models.push(format!("mean coordination: {}", c.name()));
            if phi > 0.7405 {
                models.push(format!("mean coordination: Rumpf's Z = pi/porosity extrapolated to the mixture's packing fraction {phi:.4}, above monosize close packing"));
            }
            c.coordination(phi)
                .map_err(|e| CliError::input(e.to_string()))?
        }
    })
}

/// The Furnas limit of a binary mixture (both classes at the monosize packing fraction), the
/// upper bound of its packing fraction at any size ratio; `None` for other than two classes.
fn furnas_upper_bound(classes: &[(f64, f64)]) -> Result<Option<f64>, CliError> {
    let [a, b] = classes else {
        return Ok(None);
    };
    let (fine, coarse) = if a.0 <= b.0 { (a, b) } else { (b, a) };
    let fines_fraction = fine.1 / (fine.1 + coarse.1);
    cohesion_packing::packing_fraction::furnas::furnas_binary_limit(
        MONOSIZE_PACKING_FRACTION,
        MONOSIZE_PACKING_FRACTION,
        fines_fraction,
    )
    .map(Some)
    .map_err(|e| CliError::input(e.to_string()))
}
