//! `cohesion pack`: a jammed packing, its report, virial stress and stability check.

use super::*;

/// `cohesion pack`.
#[derive(Debug, Args)]
pub struct PackArgs {
    /// Number of spheres.
    #[arg(long)]
    pub n: usize,
    /// Random seed: the same seed gives the same file, whatever the thread count.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Diameter of a monosize packing (m).
    #[arg(long)]
    pub diameter: Option<f64>,
    /// A size class D:MASS_FRACTION (repeatable), D in m.
    #[arg(long = "class", value_name = "D:MASS_FRACTION")]
    pub classes: Vec<String>,
    /// A measured size distribution (PSD CSV file, docs/cli.md), discretised into classes.
    #[arg(long, value_name = "FILE")]
    pub psd: Option<PathBuf>,
    /// At most this many classes from --psd (default: the fewest that keep d32, d43 and the
    /// span within 1 %).
    #[arg(long, value_name = "K", requires = "psd")]
    pub psd_classes: Option<usize>,
    /// Take the size classes from a scene file.
    #[arg(long, value_name = "SCENE.toml")]
    pub scene: Option<PathBuf>,
    /// Target pressure P·d_min/k (the mean relative overlap is ≈ 0.8 of it; Z − 6 ∝ √p).
    #[arg(long, default_value_t = 1e-4)]
    pub pressure: f64,
    /// Largest net force on a sphere at the end, as a fraction of the mean contact force.
    #[arg(long, default_value_t = 1e-2)]
    pub force_tolerance: f64,
    /// FIRE iterations allowed before giving up.
    #[arg(long, default_value_t = 2_000_000)]
    pub max_iterations: usize,
    /// Worker threads (default: all cores); the result does not depend on it.
    #[arg(long)]
    pub threads: Option<usize>,
    /// Test the backbone's mechanical stability: assemble its Hessian (rattlers removed,
    /// translations pinned) and factor it (sparse Cholesky); says whether it is positive
    /// definite, naming the first failing sphere otherwise.
    #[arg(long)]
    pub check_stability: bool,
    /// What to write: a packing file, or a LAMMPS/LIGGGHTS data file to start a DEM run from.
    #[arg(long, value_enum, default_value_t = PackingFormat::Packing)]
    pub format: PackingFormat,
    /// Solid density (kg/m³) of every sphere in a lammps-data file (default: the --scene's).
    #[arg(long, value_name = "KG_M3")]
    pub density: Option<f64>,
    /// Packing file to write (atomically); stdout when absent.
    #[arg(long, value_name = "FILE")]
    pub output: Option<PathBuf>,
}

/// Number fractions of the classes named by `pack`'s flags.
fn pack_classes(a: &PackArgs) -> Result<Vec<(f64, f64)>, CliError> {
    let given = usize::from(a.diameter.is_some())
        + usize::from(!a.classes.is_empty())
        + usize::from(a.scene.is_some())
        + usize::from(a.psd.is_some());
    if given != 1 {
        return Err(CliError::input(
            "give exactly one of --diameter D, --class D:MASS_FRACTION (repeatable), --psd FILE or --scene FILE",
        ));
    }
    let mass: Vec<(f64, f64)> = if let Some(path) = &a.psd {
        let (classes, d) = super::psd::psd_classes(path, a.psd_classes)?;
        eprintln!("cohesion: {}", super::psd::psd_note(path, &d));
        classes
    } else if let Some(d) = a.diameter {
        if !(d.is_finite() && d > 0.0) {
            return Err(CliError::input(format!(
                "--diameter = {d} is out of range: must be finite and > 0 (m)"
            )));
        }
        vec![(d, 1.0)]
    } else if let Some(path) = &a.scene {
        let scene = crate::scene_file::load_scene(Some(path))?;
        scene
            .particles
            .diameters_and_mass_fractions()
            .ok_or_else(|| {
                CliError::input(format!(
                    "--scene {}: [particles] gives neither diameter_m nor classes",
                    path.display()
                ))
            })?
    } else {
        a.classes
            .iter()
            .map(|s| parse_class(s))
            .collect::<Result<Vec<_>, _>>()?
    };
    let psd =
        SizeDistribution::from_mass_fractions(&mass).map_err(|e| CliError::input(e.to_string()))?;
    Ok(psd.number_classes())
}

/// The density a lammps-data file needs (None for a packing file): --density, else the scene's.
fn data_density(a: &PackArgs) -> Result<Option<f64>, CliError> {
    if a.format == PackingFormat::Packing {
        if a.density.is_some() {
            return Err(CliError::input(
                "--density is written only with --format lammps-data",
            ));
        }
        return Ok(None);
    }
    let density = match (a.density, &a.scene) {
        (Some(d), _) => d,
        (None, Some(path)) => {
            crate::scene_file::load_scene(Some(path))?
                .particles
                .density_kg_m3
        }
        (None, None) => {
            return Err(CliError::input(
                "--format lammps-data needs --density KG_M3 (the Atoms section gives each sphere's density) or --scene FILE",
            ));
        }
    };
    if !(density.is_finite() && density > 0.0) {
        return Err(CliError::input(format!(
            "--density = {density} is out of range: must be finite and > 0 (kg/m³)"
        )));
    }
    Ok(Some(density))
}

/// Warns of classes with fewer than 100 spheres: one line each, or one line for all when a
/// measured distribution gives many.
fn warn_thin_classes(classes: &[(f64, f64)], n: usize) {
    let thin: Vec<(f64, f64)> = classes
        .iter()
        .map(|&(d, x)| (d, x * n as f64))
        .filter(|&(_, count)| count > 0.0 && count < 100.0)
        .collect();
    if thin.len() <= 3 {
        for (d, count) in thin {
            eprintln!(
                "cohesion: warning: class {d:e} m gets about {count:.0} spheres of --n {n}: its contacts and the skeleton it forms are statistically thin; raise --n"
            );
        }
    } else if let Some(&(d, count)) = thin.iter().min_by(|a, b| a.1.total_cmp(&b.1)) {
        eprintln!(
            "cohesion: warning: {} of the {} classes get fewer than 100 spheres of --n {n} (the thinnest, {d:e} m, about {count:.0}): their contacts are statistically thin; raise --n or ask for fewer classes (--psd-classes)",
            thin.len(),
            classes.len()
        );
    }
}

/// Runs `pack`.
pub fn pack(a: PackArgs) -> Result<(), CliError> {
    use cohesion_packing::io::write_packing;
    use cohesion_packing::jamming::JammingOptions;
    let classes = pack_classes(&a)?;
    let density = data_density(&a)?;
    let mut options = JammingOptions::new(a.n, a.seed, classes.clone());
    options.target_pressure = a.pressure;
    options.force_tolerance = a.force_tolerance;
    options.max_iterations = a.max_iterations;
    // Refuse bad options before any warning, so that an error is the only line said.
    options
        .validate()
        .map_err(|e| CliError::input(e.to_string()))?;
    let pool = crate::threads::pool(a.threads)?;
    warn_thin_classes(&classes, a.n);
    let result = pool.install(|| generate_with_spinner(&options));
    let (packing, r) = result.map_err(|e| CliError::input(e.to_string()))?;
    if !r.converged {
        return Err(CliError::Failure(format!(
            "pack: not converged after --max-iterations = {} (residual force {:.2e} of the mean contact force, pressure {:.3e} for a target of {:.1e}); raise --max-iterations or --force-tolerance; nothing written",
            a.max_iterations, r.residual_force, r.pressure, a.pressure
        )));
    }
    let (summary, stress) = (summary_line(&r), stress_line(&r.stress));
    let stability = if a.check_stability {
        Some(stability_line(&packing, a.force_tolerance)?)
    } else {
        None
    };
    let mut sink = Sink::open(a.output.as_deref())?;
    let w = sink.writer();
    let written = match density {
        // A data file has no comment lines for the report: it goes to stderr only.
        Some(density) => cohesion_packing::io::write_lammps_data(&mut *w, &packing, density),
        None => {
            let mut header = format!(
                "# cohesion pack --n {} --seed {} --pressure {:e} --force-tolerance {:e}\n# {summary}\n# {stress}\n",
                a.n, a.seed, a.pressure, a.force_tolerance
            );
            if let Some(line) = &stability {
                header.push_str(&format!("# {line}\n"));
            }
            w.write_all(header.as_bytes())
                .and_then(|()| write_packing(&mut *w, &packing))
        }
    };
    written.map_err(|e| CliError::io("output", e))?;
    sink.finish()?;
    eprintln!("{summary}");
    eprintln!("{stress}");
    if let Some(line) = &stability {
        eprintln!("{line}");
    }
    Ok(())
}

/// The report's one-line summary of a jammed packing.
fn summary_line(r: &cohesion_packing::jamming::JammingReport) -> String {
    format!(
        "jammed: packing fraction {:.5}, backbone coordination {:.4} (isostatic {:.4}), rattlers {:.2} %, {} contacts, mean/max relative overlap {:.1e}/{:.1e}, pressure {:.3e}, residual force {:.1e}, {} FIRE iterations",
        r.packing_fraction,
        r.backbone_coordination,
        r.isostatic_coordination,
        100.0 * r.rattler_fraction,
        r.contacts,
        r.mean_relative_overlap,
        r.max_relative_overlap,
        r.pressure,
        r.residual_force,
        r.iterations
    )
}

/// The report's line of the virial stress tensor (units of k/d_min).
fn stress_line(s: &cohesion_packing::mechanics::virial::VirialStress) -> String {
    format!(
        "virial stress (k/d_min): principal {:.4e} {:.4e} {:.4e}, deviatoric q/p {:.3}; tensor xx yy zz xy xz yz {:.6e} {:.6e} {:.6e} {:.6e} {:.6e} {:.6e}",
        s.principal[0],
        s.principal[1],
        s.principal[2],
        if s.pressure > 0.0 {
            s.deviatoric / s.pressure
        } else {
            0.0
        },
        s.tensor[0][0],
        s.tensor[1][1],
        s.tensor[2][2],
        s.tensor[0][1],
        s.tensor[0][2],
        s.tensor[1][2]
    )
}

/// Runs the generator with a spinner on an interactive stderr.
fn generate_with_spinner(
    options: &cohesion_packing::jamming::JammingOptions,
) -> Result<
    (
        cohesion_packing::io::Packing,
        cohesion_packing::jamming::JammingReport,
    ),
    cohesion_packing::PackingError,
> {
    use cohesion_packing::jamming::generate_jammed_packing;
    let bar = std::io::IsTerminal::is_terminal(&std::io::stderr()).then(|| {
        let bar = indicatif::ProgressBar::new_spinner();
        bar.set_style(
            indicatif::ProgressStyle::with_template("{spinner} {elapsed} {msg}")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_spinner()),
        );
        bar
    });
    let result = generate_jammed_packing(options, &mut |p| {
        if let Some(bar) = &bar {
            bar.set_message(format!(
                "iteration {}: packing fraction {:.4}, pressure/target {:.3}, residual force {:.1e}",
                p.iteration, p.packing_fraction, p.pressure_ratio, p.residual_force
            ));
            bar.tick();
        }
    });
    if let Some(bar) = &bar {
        bar.finish_and_clear();
    }
    result
}

/// The verdict of `--check-stability`, with the likely reason when it fails.
fn stability_line(
    packing: &cohesion_packing::io::Packing,
    force_tolerance: f64,
) -> Result<String, CliError> {
    let s = cohesion_packing::mechanics::mechanical_stability(packing)
        .map_err(|e| CliError::input(e.to_string()))?;
    if s.positive_definite {
        return Ok(format!(
            "mechanically stable: the backbone's Hessian is positive definite ({} spheres, {} contacts, {} unknowns)",
            s.backbone_spheres, s.backbone_contacts, s.degrees_of_freedom
        ));
    }
    let hint = if force_tolerance > 1e-5 {
        format!(
            " (relaxed only to --force-tolerance {force_tolerance:e}: the state is near, not at, an energy minimum, which leaves directions of negative curvature of the order of the pressure; relax with --force-tolerance 1e-6 and check again)"
        )
    } else {
        String::new()
    };
    Ok(format!(
        "NOT mechanically stable: {} ({} backbone spheres, {} contacts, {} unknowns){hint}",
        s.reason, s.backbone_spheres, s.backbone_contacts, s.degrees_of_freedom
    ))
}
