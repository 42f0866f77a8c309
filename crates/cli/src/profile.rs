//! `cohesion profile capillary|vdw`: force against separation for one configuration.

use crate::error::CliError;
use crate::force::PairArgs;
use crate::output::{Format, RecordWriter, Sink, Value};
use crate::plot::{AxisSpec, Series, line_plot};
use clap::{Args, Subcommand};
use cohesion_forces::capillary::model::CapillaryModelKind;
use cohesion_forces::capillary::young_laplace::TracedFamily;
use cohesion_forces::vdw::{VdwForm, VdwGeometry, evaluate_vdw};
use cohesion_forces::{Bridge, CapillaryModel, ContactAngle, Geometry};
use std::path::PathBuf;

/// The two profile families.
#[derive(Debug, Subcommand)]
pub enum ProfileCommand {
    /// Capillary force from contact to rupture, one column per model.
    Capillary(CapillaryProfileArgs),
    /// van der Waals force over a (log-spaced) range of separations.
    Vdw(VdwProfileArgs),
}

/// Output options of profiles.
#[derive(Debug, Args)]
pub struct ProfileOutput {
    /// Number of separations.
    #[arg(long, default_value_t = 101)]
    pub points: usize,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Csv)]
    pub format: Format,
    /// Write the table to FILE (atomically) instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// Draw the profiles into an SVG file.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
}

/// `cohesion profile capillary`.
#[derive(Debug, Args)]
pub struct CapillaryProfileArgs {
    #[command(flatten)]
    pub pair: PairArgs,
    /// Liquid bridge volume (m^3).
    #[arg(long = "volume-m3")]
    pub volume_m3: f64,
    /// Contact angle (degrees); with --contact-angle-2-deg, on the first solid.
    #[arg(long = "contact-angle-deg")]
    pub contact_angle_deg: f64,
    /// Contact angle on the second solid (r2, or the plane), when it differs (degrees); only
    /// the exact models take one angle per solid.
    #[arg(long = "contact-angle-2-deg")]
    pub contact_angle_2_deg: Option<f64>,
    /// Surface tension (N/m).
    #[arg(long = "surface-tension-n-m")]
    pub surface_tension_n_m: f64,
    /// Comma-separated models (default: rabinovich,willett,young-laplace).
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "rabinovich,willett,young-laplace"
    )]
    pub model: Vec<String>,
    /// Largest separation (m); default: the largest rupture distance of the models.
    #[arg(long = "max-separation-m")]
    pub max_separation_m: Option<f64>,
    #[command(flatten)]
    pub out: ProfileOutput,
}

/// `cohesion profile vdw`.
#[derive(Debug, Args)]
pub struct VdwProfileArgs {
    #[command(flatten)]
    pub pair: PairArgs,
    /// Hamaker constant (J).
    #[arg(long = "hamaker-j")]
    pub hamaker_j: f64,
    /// Smallest separation (m).
    #[arg(long = "min-separation-m", default_value_t = 0.3e-9)]
    pub min_separation_m: f64,
    /// Largest separation (m).
    #[arg(long = "max-separation-m", default_value_t = 1e-6)]
    pub max_separation_m: f64,
    #[command(flatten)]
    pub out: ProfileOutput,
}

fn pair_geometry(pair: &PairArgs) -> Result<Geometry, CliError> {
    let r1 = pair.r1_m.ok_or_else(|| CliError::input("missing --r1-m"))?;
    match pair.geometry.as_deref() {
        Some("sphere-plane") => Ok(Geometry::sphere_plane(r1)?),
        Some("sphere-sphere") => Ok(Geometry::sphere_sphere(
            r1,
            pair.r2_m
                .ok_or_else(|| CliError::input("missing --r2-m (required for sphere-sphere)"))?,
        )?),
        Some(other) => Err(CliError::input(format!(
            "geometry = '{other}' is not valid: must be sphere-sphere or sphere-plane"
        ))),
        None => Err(CliError::input("missing --geometry")),
    }
}

/// One profile column, evaluated point by point: a model's force at each gap, or the exact
/// solver's traced family.
enum Column {
    Closed(CapillaryModelKind),
    Exact(Box<TracedFamily>),
}

/// Runs `profile`.
pub fn run(command: ProfileCommand) -> Result<(), CliError> {
    match command {
        ProfileCommand::Capillary(a) => capillary(a),
        ProfileCommand::Vdw(a) => vdw(a),
    }
}

fn check_points(n: usize) -> Result<(), CliError> {
    if (2..=1_000_000).contains(&n) {
        Ok(())
    } else {
        Err(CliError::input(format!(
            "--points = {n} is out of range: must be in [2, 1e6]"
        )))
    }
}

/// One column per `--model`: the traced exact family where it traces, else the model point by
/// point; with the models' names and the largest rupture distance among them (m).
fn model_columns(
    models: &[String],
    bridge: &Bridge,
) -> Result<(Vec<Column>, Vec<&'static str>, f64), CliError> {
    let mut columns = Vec::new();
    let mut names = Vec::new();
    let mut max_rupture: f64 = 0.0;
    for name in models {
        let kind = CapillaryModelKind::from_name(name)
            .map_err(|e| CliError::input(format!("--model: {e}")))?;
        let col = if kind == CapillaryModelKind::YoungLaplace {
            match TracedFamily::new(bridge) {
                Ok(t) => {
                    max_rupture = max_rupture.max(t.rupture_distance_m());
                    Column::Exact(Box::new(t))
                }
                // Where the trace is refused the seeded solver may still serve the family
                // (its rupture located from the seed table), point by point.
                Err(refused) => match kind.rupture_distance_m(bridge) {
                    Ok(r) => {
                        max_rupture = max_rupture.max(r);
                        Column::Closed(kind)
                    }
                    Err(_) => return Err(refused.into()),
                },
            }
        } else {
            match kind.rupture_distance_m(bridge) {
                Ok(r) => max_rupture = max_rupture.max(r),
                Err(e) => return Err(CliError::input(format!("--model {name}: {e}"))),
            }
            Column::Closed(kind)
        };
        columns.push(col);
        names.push(kind.name());
    }
    Ok((columns, names, max_rupture))
}

fn capillary(a: CapillaryProfileArgs) -> Result<(), CliError> {
    check_points(a.out.points)?;
    let geometry = pair_geometry(&a.pair)?;
    let mut bridge = Bridge::new(
        geometry,
        a.volume_m3,
        ContactAngle::from_degrees(a.contact_angle_deg)?,
        a.surface_tension_n_m,
    )?;
    if let Some(deg) = a.contact_angle_2_deg {
        let second = ContactAngle::from_degrees(deg).map_err(|_| {
            CliError::input(format!(
                "--contact-angle-2-deg = {deg} is out of range: must be in [0, 180]"
            ))
        })?;
        bridge = bridge.with_second_contact_angle(second);
    }
    let (columns, names, max_rupture) = model_columns(&a.model, &bridge)?;
    let h_max = match a.max_separation_m {
        Some(h) if h.is_finite() && h > 0.0 => h,
        Some(h) => {
            return Err(CliError::input(format!(
                "--max-separation-m = {h} is out of range: must be > 0"
            )));
        }
        None => 1.05 * max_rupture,
    };
    let r_norm = geometry.reduced_radius_m() * 2.0; // R* (R for equal spheres, 2R on a plane)
    let mut header = vec!["separation_m".to_owned()];
    for n in &names {
        header.push(format!("force_n_{n}"));
        header.push(format!("force_per_radius_mn_m_{n}"));
    }
    let mut series: Vec<Series> = names.iter().map(|n| Series::line(*n, Vec::new())).collect();
    let mut sink = Sink::open(a.out.output.as_deref())?;
    {
        let mut w = RecordWriter::new(sink.writer(), a.out.format, header, false)?;
        for i in 0..a.out.points {
            let h = h_max * i as f64 / (a.out.points - 1) as f64;
            let mut row = vec![Value::Num(h)];
            for (k, col) in columns.iter().enumerate() {
                let f = match col {
                    Column::Closed(m) => m.force(&bridge, h)?.force_n,
                    Column::Exact(t) => t.force_n(bridge.surface_tension_n_m(), h)?,
                };
                row.push(Value::Num(f));
                row.push(Value::Num(1e3 * f / r_norm));
                series[k].points.push((h * 1e9, 1e3 * f / r_norm));
            }
            w.write(&row)?;
        }
        w.finish()?;
    }
    if let Some(p) = &a.out.plot {
        let x = AxisSpec::plain("separation H (nm)", false);
        let y = AxisSpec::plain("force / R* (mN/m)", false);
        line_plot(p, "Capillary force against separation", &x, &y, &series)?;
    }
    sink.finish()
}

fn vdw(a: VdwProfileArgs) -> Result<(), CliError> {
    check_points(a.out.points)?;
    let (lo, hi) = (a.min_separation_m, a.max_separation_m);
    if !(lo.is_finite() && lo > 0.0 && hi.is_finite() && hi > lo) {
        return Err(CliError::input(format!(
            "separations [{lo}, {hi}] are out of range: need 0 < min < max"
        )));
    }
    let r1 = a.pair.r1_m.unwrap_or(0.0);
    let r2 = a.pair.r2_m.unwrap_or(r1);
    let geometry = match a.pair.geometry.as_deref() {
        Some("plate-plate") => VdwGeometry::PlatePlate,
        Some("sphere-plane") => VdwGeometry::SpherePlane { radius_m: r1 },
        Some("sphere-sphere") => VdwGeometry::SphereSphere { r1_m: r1, r2_m: r2 },
        Some("crossed-cylinders") => VdwGeometry::CrossedCylinders { r1_m: r1, r2_m: r2 },
        Some("parallel-cylinders") => VdwGeometry::ParallelCylinders { r1_m: r1, r2_m: r2 },
        other => {
            return Err(CliError::input(format!(
                "geometry = '{}' is not valid: must be plate-plate, sphere-plane, sphere-sphere, crossed-cylinders or parallel-cylinders",
                other.unwrap_or("")
            )));
        }
    };
    let forms: Vec<(VdwForm, &str)> = if matches!(
        geometry,
        VdwGeometry::SpherePlane { .. } | VdwGeometry::SphereSphere { .. }
    ) {
        vec![(VdwForm::Full, "full"), (VdwForm::Derjaguin, "derjaguin")]
    } else {
        vec![(VdwForm::Derjaguin, "derjaguin")]
    };
    // The quantities are named by what they are for the geometry, as in `force vdw`.
    let [force_name, energy_name] = crate::force::vdw_quantities(geometry.name());
    let mut header = vec!["separation_m".to_owned()];
    for (_, n) in &forms {
        header.push(format!("{force_name}_{n}"));
        header.push(format!("{energy_name}_{n}"));
    }
    let mut series: Vec<Series> = forms
        .iter()
        .map(|(_, n)| Series::line(*n, Vec::new()))
        .collect();
    let mut sink = Sink::open(a.out.output.as_deref())?;
    {
        let mut w = RecordWriter::new(sink.writer(), a.out.format, header, false)?;
        for i in 0..a.out.points {
            let h = lo * (hi / lo).powf(i as f64 / (a.out.points - 1) as f64);
            let mut row = vec![Value::Num(h)];
            for (k, (form, _)) in forms.iter().enumerate() {
                let v = evaluate_vdw(geometry, *form, a.hamaker_j, h)?;
                row.push(Value::Num(v.force_n));
                row.push(Value::Num(v.energy_j));
                series[k].points.push((h, v.force_n.abs()));
            }
            w.write(&row)?;
        }
        w.finish()?;
    }
    if let Some(p) = &a.out.plot {
        let x = AxisSpec::si("separation H", "m", true);
        let y = match geometry {
            VdwGeometry::PlatePlate => AxisSpec::si("|pressure|", "Pa", true),
            VdwGeometry::ParallelCylinders { .. } => {
                AxisSpec::si("|force per length|", "N/m", true)
            }
            _ => AxisSpec::si("|force|", "N", true),
        };
        line_plot(p, "van der Waals force against separation", &x, &y, &series)?;
    }
    sink.finish()
}
