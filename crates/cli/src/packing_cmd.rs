//! `cohesion contacts FILE` and `cohesion mixture`.

use crate::error::CliError;
use crate::output::{Format, Sink, write_json_pretty};
use clap::Args;
use cohesion_packing::contacts::{ContactOptions, ContactStats, contact_statistics};
use cohesion_packing::coordination::monosize::MonosizeCoordination;
use cohesion_packing::io::{read_lammps_dump, read_packing};
use cohesion_packing::mixture::{MixtureModel, predict_mixture_contacts};
use cohesion_packing::psd::SizeDistribution;
use serde_json::{Map, Value, json};
use std::io::Write;
use std::path::PathBuf;

/// `--format-in`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum InputFormat {
    /// `x y z r` lines with a `# box ...` header.
    Packing,
    /// LAMMPS/LIGGGHTS text dump (last frame).
    LammpsDump,
}

/// `mixture --packing-model`: how the packing fraction of a mixture is predicted.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum PackingModel {
    /// de Larrard's compressible packing model (monosize 0.64, compaction index K = 9).
    Cpm,
    /// Yu and Standish's linear packing model (monosize 0.64).
    YuStandish,
}

/// Monosize packing fraction both packing models start from: frictionless random close packing.
const MONOSIZE_PACKING_FRACTION: f64 = 0.64;

/// `cohesion contacts`.
#[derive(Debug, Args)]
pub struct ContactsArgs {
    /// Packing file or dump ('-' for stdin).
    pub file: PathBuf,
    /// Input format.
    #[arg(long, value_enum, default_value_t = InputFormat::Packing)]
    pub format_in: InputFormat,
    /// A gap below REL × the smaller diameter of a pair is a contact.
    #[arg(long, default_value_t = 1e-3)]
    pub gap_tolerance: f64,
    /// Class edges as comma-separated diameters (m), for continuous distributions.
    #[arg(long, value_delimiter = ',')]
    pub classes: Option<Vec<f64>>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
    /// Write the result to FILE (atomically) instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub output: Option<PathBuf>,
}

fn fractions_json(f: &[(String, f64)]) -> Value {
    Value::Object(
        f.iter()
            .map(|(k, v)| (k.clone(), json!(v)))
            .collect::<Map<String, Value>>(),
    )
}

fn stats_json(s: &ContactStats) -> Value {
    json!({
        "particles": s.particles,
        "particles_total": s.particles_total,
        "packing_fraction": s.packing_fraction,
        "mean_coordination": s.mean_coordination,
        "mechanical_coordination": s.mechanical_coordination,
        "rattler_fraction": s.rattler_fraction,
        "contacts": s.contacts,
        "classes": s.classes,
        "partial_coordination": s.partial_coordination,
        "contact_fractions": fractions_json(&s.contact_fractions),
        "coordination_histogram": s.coordination_histogram,
        "fabric_tensor": s.fabric.as_ref().map(|f| f.tensor),
        "fabric_eigenvalues": s.fabric.as_ref().map(|f| f.eigenvalues),
        "fabric_deviatoric_anisotropy": s.fabric.as_ref().map(|f| f.deviatoric_anisotropy),
        "fabric_by_pair": s
            .fabric_by_pair
            .iter()
            .map(|(k, f)| (k.clone(), json!(f)))
            .collect::<Map<String, Value>>(),
    })
}

fn write_value(
    sink: &mut Sink,
    format: Format,
    v: &Value,
    text: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), CliError> {
    let w = sink.writer();
    match format {
        Format::Json => write_json_pretty(w, v),
        Format::Csv => write_long_csv(w, v),
        Format::Text => text(w).map_err(|e| CliError::io("output", e)),
    }
}

/// The numbers of a report as a long table, one value per cell: `quantity,i,j,value`, where
/// `i` (and `j`) index the class (pair) of a per-class (per-pair) quantity and are empty for a
/// scalar; a histogram's `i` is the contact count. Text notes (the models used) are in the text
/// and JSON formats only.
fn write_long_csv(w: &mut dyn Write, v: &Value) -> Result<(), CliError> {
    use crate::output::{RecordWriter, Value as Cell};
    let mut out = RecordWriter::new(w, Format::Csv, ["quantity", "i", "j", "value"], false)?;
    let cell = |x: &Value| match x {
        Value::Number(n) => match (n.as_i64(), n.as_f64()) {
            (Some(i), _) => Some(Cell::Int(i)),
            (None, Some(f)) => Some(Cell::Num(f)),
            (None, None) => None,
        },
        Value::Null => Some(Cell::Missing),
        _ => None,
    };
    let index = |k: usize| Cell::Int(k as i64);
    for (name, value) in v.as_object().into_iter().flatten() {
        let q = || Cell::Str(name.clone());
        match value {
            Value::Array(items) => {
                for (i, item) in items.iter().enumerate() {
                    if let Value::Array(row) = item {
                        for (j, x) in row.iter().enumerate() {
                            if let Some(c) = cell(x) {
                                out.write(&[q(), index(i), index(j), c])?;
                            }
                        }
                    } else if let Value::Object(fields) = item {
                        // Per-class records (`classes`): `classes.radius_m` at i, a per-class
                        // histogram at (i, contact count).
                        for (field, x) in fields {
                            let fq = || Cell::Str(format!("{name}.{field}"));
                            match x {
                                Value::Array(xs) => {
                                    for (j, x) in xs.iter().enumerate() {
                                        if let Some(c) = cell(x) {
                                            out.write(&[fq(), index(i), index(j), c])?;
                                        }
                                    }
                                }
                                x => {
                                    if let Some(c) = cell(x) {
                                        out.write(&[fq(), index(i), Cell::Missing, c])?;
                                    }
                                }
                            }
                        }
                    } else if let Some(c) = cell(item) {
                        out.write(&[q(), index(i), Cell::Missing, c])?;
                    }
                }
            }
            Value::Object(pairs) => {
                for (key, x) in pairs {
                    let (i, j) = key.split_once('-').unwrap_or((key.as_str(), ""));
                    let parse = |t: &str| t.parse::<i64>().map_or(Cell::Missing, Cell::Int);
                    if let Some(c) = cell(x) {
                        out.write(&[q(), parse(i), parse(j), c])?;
                    }
                }
            }
            scalar => {
                if let Some(c) = cell(scalar) {
                    out.write(&[q(), Cell::Missing, Cell::Missing, c])?;
                }
            }
        }
    }
    out.finish()
}

/// Runs `contacts`.
pub fn contacts(a: ContactsArgs) -> Result<(), CliError> {
    let name = a.file.display().to_string();
    let reader: Box<dyn std::io::BufRead> = if a.file.as_os_str() == "-" {
        Box::new(std::io::BufReader::new(std::io::stdin().lock()))
    } else {
        Box::new(std::io::BufReader::with_capacity(
            1 << 16,
            std::fs::File::open(&a.file).map_err(|e| CliError::io(&name, e))?,
        ))
    };
    let packing = match a.format_in {
        InputFormat::Packing => read_packing(reader),
        InputFormat::LammpsDump => read_lammps_dump(reader),
    }
    .map_err(|e| CliError::input(format!("{name}: {e}")))?;
    if !(a.gap_tolerance.is_finite() && a.gap_tolerance >= 0.0) {
        return Err(CliError::input(format!(
            "--gap-tolerance = {} is out of range: must be >= 0",
            a.gap_tolerance
        )));
    }
    let opts = ContactOptions {
        gap_tolerance: a.gap_tolerance,
        class_edges_m: a.classes.clone(),
        ..Default::default()
    };
    let s =
        contact_statistics(&packing, &opts).map_err(|e| CliError::input(format!("{name}: {e}")))?;
    let v = stats_json(&s);
    let mut sink = Sink::open(a.output.as_deref())?;
    write_value(&mut sink, a.format, &v, |w| {
        writeln!(
            w,
            "Contacts of {name}: {} particles counted of {}, {} contacts",
            s.particles, s.particles_total, s.contacts
        )?;
        writeln!(w, "  packing fraction        {:.5}", s.packing_fraction)?;
        writeln!(
            w,
            "  mean coordination       {:.4} (rattlers included)",
            s.mean_coordination
        )?;
        writeln!(
            w,
            "  mechanical coordination {:.4} (rattler fraction {:.4})",
            s.mechanical_coordination, s.rattler_fraction
        )?;
        for (i, c) in s.classes.iter().enumerate() {
            writeln!(
                w,
                "  class {i}: radius {:.4e} m, {} particles, Z_i{} = {:?}",
                c.radius_m, c.count, i, s.partial_coordination[i]
            )?;
        }
        for (k, f) in &s.contact_fractions {
            writeln!(w, "  f_{k} = {f:.5}")?;
        }
        writeln!(w, "  histogram {:?}", s.coordination_histogram)?;
        if let Some(f) = &s.fabric {
            writeln!(
                w,
                "  fabric <n n>: eigenvalues {:.4} {:.4} {:.4}, deviatoric anisotropy {:.4} (0 isotropic, 0.5 planar, 1 uniaxial)",
                f.eigenvalues[0], f.eigenvalues[1], f.eigenvalues[2], f.deviatoric_anisotropy
            )?;
        }
        for (k, f) in &s.fabric_by_pair {
            writeln!(
                w,
                "  fabric {k}: eigenvalues {:.4} {:.4} {:.4}, anisotropy {:.4} ({} contacts)",
                f.eigenvalues[0],
                f.eigenvalues[1],
                f.eigenvalues[2],
                f.deviatoric_anisotropy,
                f.contacts
            )?;
        }
        Ok(())
    })?;
    sink.finish()
}

/// `cohesion mixture`.
#[derive(Debug, Args)]
pub struct MixtureArgs {
    /// A size class D:MASS_FRACTION (repeatable), D in m.
    #[arg(long = "class", value_name = "D:MASS_FRACTION", required = true)]
    pub classes: Vec<String>,
    /// Mixture model for the partial coordination numbers: shell-area, surface-area or number.
    #[arg(long, default_value = "shell-area")]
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
    let classes = a
        .classes
        .iter()
        .map(|s| parse_class(s))
        .collect::<Result<Vec<_>, _>>()?;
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
    let phi = match a.packing_fraction {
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
                        &classes,
                        MONOSIZE_PACKING_FRACTION,
                        cpm::COMPACTION_VIBRATED_COMPRESSED,
                    ),
                    "de Larrard's compressible packing model (monosize 0.64, K = 9)",
                ),
                PackingModel::YuStandish => (
                    yu_standish::yu_standish_packing_fraction(&classes, MONOSIZE_PACKING_FRACTION),
                    "Yu and Standish's linear packing model (monosize 0.64)",
                ),
            };
            let phi = phi.map_err(|e| CliError::input(e.to_string()))?;
            models.push(format!("packing fraction: {name}"));
            phi
        }
    };
    let z = match a.coordination {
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
    };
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
        "furnas_limit": upper_bound,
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
                "  class {i}: d = {d:e} m, mass {x}, number {:.5}, Z_i = {:.4}, Z_ij = {:?}",
                psd.number_fractions()[i],
                m.class_coordination[i],
                m.partial_coordination[i]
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
    /// Packing file to write (atomically); stdout when absent.
    #[arg(long, value_name = "FILE")]
    pub output: Option<PathBuf>,
}

/// Number fractions of the classes named by `pack`'s flags.
fn pack_classes(a: &PackArgs) -> Result<Vec<(f64, f64)>, CliError> {
    let given = usize::from(a.diameter.is_some())
        + usize::from(!a.classes.is_empty())
        + usize::from(a.scene.is_some());
    if given != 1 {
        return Err(CliError::input(
            "give exactly one of --diameter D, --class D:MASS_FRACTION (repeatable) or --scene FILE",
        ));
    }
    let mass: Vec<(f64, f64)> = if let Some(d) = a.diameter {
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
    Ok(psd
        .diameters_m()
        .iter()
        .copied()
        .zip(psd.number_fractions().iter().copied())
        .collect())
}

/// Runs `pack`.
pub fn pack(a: PackArgs) -> Result<(), CliError> {
    use cohesion_packing::io::write_packing;
    use cohesion_packing::jamming::{JammingOptions, generate_jammed_packing};
    let classes = pack_classes(&a)?;
    let mut options = JammingOptions::new(a.n, a.seed, classes.clone());
    options.target_pressure = a.pressure;
    options.force_tolerance = a.force_tolerance;
    options.max_iterations = a.max_iterations;
    // Refuse bad options before any warning, so that an error is the only line said.
    options
        .validate()
        .map_err(|e| CliError::input(e.to_string()))?;
    let pool = crate::threads::pool(a.threads)?;
    for &(d, x) in &classes {
        let count = x * a.n as f64;
        if x > 0.0 && count < 100.0 {
            eprintln!(
                "cohesion: warning: class {d:e} m gets about {count:.0} spheres of --n {}: its contacts and the skeleton it forms are statistically thin; raise --n",
                a.n
            );
        }
    }
    let bar = std::io::IsTerminal::is_terminal(&std::io::stderr()).then(|| {
        let bar = indicatif::ProgressBar::new_spinner();
        bar.set_style(
            indicatif::ProgressStyle::with_template("{spinner} {elapsed} {msg}")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_spinner()),
        );
        bar
    });
    let result = pool.install(|| {
        generate_jammed_packing(&options, &mut |p| {
            if let Some(bar) = &bar {
                bar.set_message(format!(
                    "iteration {}: packing fraction {:.4}, pressure/target {:.3}, residual force {:.1e}",
                    p.iteration, p.packing_fraction, p.pressure_ratio, p.residual_force
                ));
                bar.tick();
            }
        })
    });
    if let Some(bar) = &bar {
        bar.finish_and_clear();
    }
    let (packing, r) = result.map_err(|e| CliError::input(e.to_string()))?;
    if !r.converged {
        return Err(CliError::Failure(format!(
            "pack: not converged after --max-iterations = {} (residual force {:.2e} of the mean contact force, pressure {:.3e} for a target of {:.1e}); raise --max-iterations or --force-tolerance; nothing written",
            a.max_iterations, r.residual_force, r.pressure, a.pressure
        )));
    }
    let summary = format!(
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
    );
    let s = &r.stress;
    let stress = format!(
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
    );
    let stability = if a.check_stability {
        Some(stability_line(&packing, a.force_tolerance)?)
    } else {
        None
    };
    let mut sink = Sink::open(a.output.as_deref())?;
    let w = sink.writer();
    let mut header = format!(
        "# cohesion pack --n {} --seed {} --pressure {:e} --force-tolerance {:e}\n# {summary}\n# {stress}\n",
        a.n, a.seed, a.pressure, a.force_tolerance
    );
    if let Some(line) = &stability {
        header.push_str(&format!("# {line}\n"));
    }
    w.write_all(header.as_bytes())
        .and_then(|()| write_packing(&mut *w, &packing))
        .map_err(|e| CliError::io("output", e))?;
    sink.finish()?;
    eprintln!("{summary}");
    eprintln!("{stress}");
    if let Some(line) = &stability {
        eprintln!("{line}");
    }
    Ok(())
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
