//! `cohesion force capillary|vdw|viscous`: one contact, from flags or a streamed CSV batch.

use crate::error::CliError;
use crate::input::{Fields, Header, Row, Schema, for_each_csv_row_with};
use crate::output::{Format, RecordWriter, Sink, Value};
use crate::warn_once::{WarnOnce, bridge_volume_warning};
use clap::{Args, Subcommand};
use cohesion_forces::capillary::model::CapillaryModelKind;
use cohesion_forces::plausible::Quantity;
use cohesion_forces::vdw::roughness::{Roughness, rabinovich_rough_sphere_plane};
use cohesion_forces::vdw::{VdwForm, VdwGeometry, evaluate_vdw};
use cohesion_forces::{Bridge, CapillaryModel, ContactAngle, Geometry};
use std::path::PathBuf;

/// The three force families.
#[derive(Debug, Subcommand)]
pub enum ForceCommand {
    /// Liquid-bridge force (columns geometry,r1_m,r2_m,volume_m3,contact_angle_deg,surface_tension_n_m,separation_m).
    Capillary(CapillaryArgs),
    /// van der Waals force and energy (columns geometry,r1_m,r2_m,hamaker_j,separation_m).
    Vdw(VdwArgs),
    /// Viscous (Reynolds lubrication) force (columns geometry,r1_m,r2_m,viscosity_pa_s,speed_m_s,separation_m).
    Viscous(ViscousArgs),
}

/// Options every force command shares.
#[derive(Debug, Args)]
pub struct Common {
    /// Read many points from a CSV file ('-' for stdin) instead of the flags.
    #[arg(long, value_name = "FILE|-")]
    pub input: Option<PathBuf>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
    /// Write the result to FILE (atomically) instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub output: Option<PathBuf>,
}

/// The two bodies, shared by every force command.
#[derive(Debug, Args)]
pub struct PairArgs {
    /// sphere-sphere or sphere-plane (vdw also: plate-plate, crossed-cylinders, parallel-cylinders).
    #[arg(long)]
    pub geometry: Option<String>,
    /// Radius of the first body (m); ignored for plate-plate.
    #[arg(long = "r1-m")]
    pub r1_m: Option<f64>,
    /// Radius of the second body (m); ignored for sphere-plane and plate-plate.
    #[arg(long = "r2-m")]
    pub r2_m: Option<f64>,
}

impl PairArgs {
    /// The flag values as named input fields.
    fn fields(&self) -> [(&'static str, Option<String>); 3] {
        [
            ("geometry", self.geometry.clone()),
            ("r1_m", self.r1_m.map(|v| v.to_string())),
            ("r2_m", self.r2_m.map(|v| v.to_string())),
        ]
    }
}

fn number_field(name: &'static str, v: Option<f64>) -> (&'static str, Option<String>) {
    (name, v.map(|v| v.to_string()))
}

/// `cohesion force capillary`.
#[derive(Debug, Args)]
pub struct CapillaryArgs {
    #[command(flatten)]
    pub pair: PairArgs,
    /// Liquid bridge volume (m^3).
    #[arg(long = "volume-m3")]
    pub volume_m3: Option<f64>,
    /// Contact angle on the solids (degrees, 0..180); with --contact-angle-2-deg, on the first one.
    #[arg(long = "contact-angle-deg")]
    pub contact_angle_deg: Option<f64>,
    /// Contact angle on the second solid (r2, or the plane), when it differs (degrees; also an
    /// optional input column contact_angle_2_deg). Only the exact models take one angle per
    /// solid; auto then uses young-laplace.
    #[arg(long = "contact-angle-2-deg")]
    pub contact_angle_2_deg: Option<f64>,
    /// Surface tension of the liquid (N/m).
    #[arg(long = "surface-tension-n-m")]
    pub surface_tension_n_m: Option<f64>,
    /// Surface-to-surface separation (m), 0 at contact.
    #[arg(long = "separation-m")]
    pub separation_m: Option<f64>,
    /// auto (default: the cheapest model within --tolerance), rabinovich (the seed's energy
    /// route), laplace-constant-volume, laplace-constant-radius, willett, willett-simple, toroidal,
    /// toroidal-boundary, young-laplace (exact) or young-laplace-constant-pressure (exact, Laplace
    /// pressure fixed at its contact value). The `model` output column names the one used.
    #[arg(long, default_value = "auto")]
    pub model: String,
    /// Relative tolerance for --model auto (default 1e-3): per point, the cheapest model whose
    /// measured error in that region (×2 safety) is within it, else the exact solver.
    #[arg(long)]
    pub tolerance: Option<f64>,
    #[command(flatten)]
    pub common: Common,
}

/// `cohesion force vdw`.
#[derive(Debug, Args)]
pub struct VdwArgs {
    #[command(flatten)]
    pub pair: PairArgs,
    /// Hamaker constant (J).
    #[arg(long = "hamaker-j")]
    pub hamaker_j: Option<f64>,
    /// Surface-to-surface separation (m), > 0.
    #[arg(long = "separation-m")]
    pub separation_m: Option<f64>,
    /// full (Hamaker integration) or derjaguin.
    #[arg(long, value_enum, default_value_t = FormArg::Full)]
    pub form: FormArg,
    /// rms roughness of the plane (m): switches sphere-plane to the Rabinovich rough model.
    #[arg(long = "roughness-rms-m")]
    pub roughness_rms_m: Option<f64>,
    /// Peak-to-peak asperity spacing of the plane (m), with --roughness-rms-m.
    #[arg(long = "asperity-spacing-m")]
    pub asperity_spacing_m: Option<f64>,
    #[command(flatten)]
    pub common: Common,
}

/// `--form` of `force vdw`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum FormArg {
    /// Full Hamaker integration.
    Full,
    /// Derjaguin approximation.
    Derjaguin,
}

/// `cohesion force viscous`.
#[derive(Debug, Args)]
pub struct ViscousArgs {
    #[command(flatten)]
    pub pair: PairArgs,
    /// Dynamic viscosity of the bridge liquid (Pa s).
    #[arg(long = "viscosity-pa-s")]
    pub viscosity_pa_s: Option<f64>,
    /// Relative speed along the line of centres (m/s), > 0 separating.
    #[arg(long = "speed-m-s")]
    pub speed_m_s: Option<f64>,
    /// Surface-to-surface separation (m), > 0.
    #[arg(long = "separation-m")]
    pub separation_m: Option<f64>,
    #[command(flatten)]
    pub common: Common,
}

/// Runs one force command.
pub fn run(command: ForceCommand) -> Result<(), CliError> {
    let warn = WarnOnce::default();
    match command {
        ForceCommand::Capillary(a) => {
            let model = CapillaryChoice::parse(&a.model, a.tolerance)?;
            let mut flags = a.pair.fields().to_vec();
            flags.extend([
                number_field("volume_m3", a.volume_m3),
                number_field("contact_angle_deg", a.contact_angle_deg),
                number_field("surface_tension_n_m", a.surface_tension_n_m),
                number_field("separation_m", a.separation_m),
            ]);
            if a.contact_angle_2_deg.is_some() {
                flags.push(number_field("contact_angle_2_deg", a.contact_angle_2_deg));
            }
            drive(
                &a.common,
                &flags,
                &CAPILLARY_IN,
                &capillary_columns,
                |row| capillary_row(row, model, &warn),
            )
        }
        ForceCommand::Vdw(a) => {
            let form = match a.form {
                FormArg::Full => VdwForm::Full,
                FormArg::Derjaguin => VdwForm::Derjaguin,
            };
            let mut flags = a.pair.fields().to_vec();
            flags.extend([
                number_field("hamaker_j", a.hamaker_j),
                number_field("separation_m", a.separation_m),
            ]);
            let defaults = (a.roughness_rms_m, a.asperity_spacing_m);
            // A single point shows the quantities of its geometry; a batch (which may mix
            // geometries) has every quantity column, empty where it does not apply.
            let single = if a.common.input.is_none() {
                a.pair.geometry.clone()
            } else {
                None
            };
            let wanted = vdw_columns(single.as_deref());
            drive(&a.common, &flags, &VDW_IN, &|_| wanted.clone(), |row| {
                let values = vdw_row(row, form, defaults, &warn)?;
                Ok(VDW_OUT
                    .iter()
                    .zip(values)
                    .filter(|(c, _)| wanted.contains(c))
                    .map(|(_, v)| v)
                    .collect())
            })
        }
        ForceCommand::Viscous(a) => {
            let mut flags = a.pair.fields().to_vec();
            flags.extend([
                number_field("viscosity_pa_s", a.viscosity_pa_s),
                number_field("speed_m_s", a.speed_m_s),
                number_field("separation_m", a.separation_m),
            ]);
            drive(
                &a.common,
                &flags,
                &VISCOUS_IN,
                &|_| VISCOUS_OUT.to_vec(),
                |row| viscous_row(row, &warn),
            )
        }
    }
}

const CAPILLARY_OUT: [&str; 11] = [
    "geometry",
    "r1_m",
    "r2_m",
    "volume_m3",
    "contact_angle_deg",
    "surface_tension_n_m",
    "separation_m",
    "force_n",
    "half_filling_angle_rad",
    "rupture_distance_m",
    "model",
];
/// The capillary output columns: [`CAPILLARY_OUT`], with `contact_angle_2_deg` after
/// `contact_angle_deg` when the input has that column (or the flag).
fn capillary_columns(header: &Header) -> Vec<&'static str> {
    let mut columns = CAPILLARY_OUT.to_vec();
    if header.has(SECOND_ANGLE) {
        columns.insert(SECOND_ANGLE_AT, SECOND_ANGLE);
    }
    columns
}

/// The optional input column (and flag) of a contact angle on the second solid.
const SECOND_ANGLE: &str = "contact_angle_2_deg";
/// Its place in the output: right after `contact_angle_deg` (index 4 of [`CAPILLARY_OUT`]).
const SECOND_ANGLE_AT: usize = 5;

/// The input columns of `force capillary --input`.
const CAPILLARY_IN: Schema<'static> = Schema {
    required: &[
        "geometry",
        "r1_m",
        "volume_m3",
        "contact_angle_deg",
        "surface_tension_n_m",
        "separation_m",
    ],
    optional: &["r2_m", SECOND_ANGLE],
};
/// The input columns of `force vdw --input`.
const VDW_IN: Schema<'static> = Schema {
    required: &["geometry", "hamaker_j", "separation_m"],
    optional: &["r1_m", "r2_m", "roughness_rms_m", "asperity_spacing_m"],
};
/// The input columns of `force viscous --input`.
const VISCOUS_IN: Schema<'static> = Schema {
    required: &[
        "geometry",
        "r1_m",
        "viscosity_pa_s",
        "speed_m_s",
        "separation_m",
    ],
    optional: &["r2_m"],
};

/// Every output column of `force vdw`; the quantities are named by what they are for each
/// geometry: a force and energy between bodies, per area between plates, per length between
/// parallel cylinders.
const VDW_OUT: [&str; 14] = [
    "geometry",
    "form",
    "r1_m",
    "r2_m",
    "hamaker_j",
    "separation_m",
    "roughness_rms_m",
    "asperity_spacing_m",
    "force_n",
    "energy_j",
    "pressure_pa",
    "energy_per_area_j_m2",
    "force_per_length_n_m",
    "energy_per_length_j_m",
];
/// Where the quantities start in [`VDW_OUT`].
const VDW_QUANTITIES_AT: usize = 8;

/// The quantity columns (force, energy) of a geometry.
fn vdw_quantities(geometry: &str) -> [&'static str; 2] {
    match geometry {
        "plate-plate" => ["pressure_pa", "energy_per_area_j_m2"],
        "parallel-cylinders" => ["force_per_length_n_m", "energy_per_length_j_m"],
        _ => ["force_n", "energy_j"],
    }
}

/// The output columns: all of [`VDW_OUT`] for a batch, the geometry's own quantities (and
/// roughness inputs only when given) for a single point.
fn vdw_columns(single: Option<&str>) -> Vec<&'static str> {
    match single {
        None => VDW_OUT.to_vec(),
        Some(g) => {
            let own = vdw_quantities(g);
            VDW_OUT
                .iter()
                .enumerate()
                .filter(|(i, c)| *i < VDW_QUANTITIES_AT || own.contains(c))
                .map(|(_, c)| *c)
                .collect()
        }
    }
}
const VISCOUS_OUT: [&str; 7] = [
    "geometry",
    "r1_m",
    "r2_m",
    "viscosity_pa_s",
    "speed_m_s",
    "separation_m",
    "force_n",
];

/// Evaluates the flag point or every CSV row and streams the records; `columns` gives the
/// output columns from the input's header (the flags' names for a single point).
fn drive(
    common: &Common,
    flags: &[(&'static str, Option<String>)],
    schema: &Schema<'_>,
    columns: &dyn Fn(&Header) -> Vec<&'static str>,
    eval: impl Fn(&Row<'_>) -> Result<Vec<Value>, CliError>,
) -> Result<(), CliError> {
    if common.input.is_some()
        && let Some((name, _)) = flags.iter().find(|(_, v)| v.is_some())
    {
        return Err(CliError::input(format!(
            "--{} cannot be combined with --input (give it as a column instead)",
            name.replace('_', "-")
        )));
    }
    let mut sink = Sink::open(common.output.as_deref())?;
    {
        let out = match &common.input {
            None => {
                let names: Vec<&str> = flags.iter().map(|(n, _)| *n).collect();
                let header = Header::canonical(&names);
                let fields =
                    Fields::from_texts(flags.iter().map(|(_, v)| v.as_deref().unwrap_or("")));
                let mut out =
                    RecordWriter::new(sink.writer(), common.format, columns(&header), true)?;
                let row = Row::new(&header, &fields, None);
                out.write(&eval(&row)?)?;
                out
            }
            Some(path) => {
                let progress = batch_progress();
                let out = for_each_csv_row_with(
                    path,
                    schema,
                    |header| {
                        RecordWriter::new(sink.writer(), common.format, columns(header), false)
                    },
                    |out, row| {
                        let values = eval(row)?;
                        if let Some(bar) = &progress {
                            bar.inc(1);
                        }
                        out.write(&values)
                    },
                )?;
                if let Some(bar) = progress {
                    bar.finish_and_clear();
                }
                out
            }
        };
        out.finish()?;
    }
    sink.finish()
}

/// A row counter on an interactive stderr (a long batch shows that it is working and how
/// fast); nothing when stderr is a file or a pipe.
fn batch_progress() -> Option<indicatif::ProgressBar> {
    use std::io::IsTerminal;
    std::io::stderr().is_terminal().then(|| {
        let bar = indicatif::ProgressBar::new_spinner();
        bar.set_style(
            indicatif::ProgressStyle::with_template(
                "{spinner} {human_pos} rows, {per_sec}, {elapsed}",
            )
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_spinner()),
        );
        bar.enable_steady_tick(std::time::Duration::from_millis(200));
        bar
    })
}

fn num(x: f64) -> Value {
    Value::Num(x)
}

fn opt_num(x: Option<f64>) -> Value {
    x.map_or(Value::Missing, Value::Num)
}

/// The tolerance of `--model auto` when none is given: 0.1 %, below every closed form's
/// measured error nearly everywhere, so the default answer is exact unless a closed form is
/// measured to be that close (docs/accuracy.md).
pub const DEFAULT_AUTO_TOLERANCE: f64 = 1e-3;

/// The capillary model a command asked for.
#[derive(Debug, Clone, Copy)]
enum CapillaryChoice {
    Named(CapillaryModelKind),
    /// The cheapest model whose measured error in the point's region is within the tolerance
    /// (the exact solver where none is, and for a bridge with an angle per solid).
    Tolerance(f64),
}

impl CapillaryChoice {
    fn parse(name: &str, tolerance: Option<f64>) -> Result<Self, CliError> {
        if let Some(t) = tolerance {
            if !(t.is_finite() && t > 0.0 && t < 1.0) {
                return Err(CliError::input(format!(
                    "--tolerance = {t} is out of range: must be in (0, 1)"
                )));
            }
            if name != "auto" {
                return Err(CliError::input(format!(
                    "--tolerance applies to --model auto, not --model {name}"
                )));
            }
            return Ok(Self::Tolerance(t));
        }
        match name {
            "auto" => Ok(Self::Tolerance(DEFAULT_AUTO_TOLERANCE)),
            other => CapillaryModelKind::from_name(other)
                .map(Self::Named)
                .map_err(|e| CliError::input(format!("--model: {e}"))),
        }
    }

    fn model(self, bridge: &Bridge, separation_m: f64) -> CapillaryModelKind {
        match self {
            Self::Named(k) => k,
            Self::Tolerance(t) => {
                cohesion_forces::capillary::auto::choose_model(bridge, separation_m, t)
            }
        }
    }
}

fn sphere_geometry(row: &Row<'_>) -> Result<(Geometry, &'static str, Option<f64>), CliError> {
    let name = row.required_text("geometry")?;
    let r1 = row.number("r1_m")?;
    match name {
        "sphere-plane" => Ok((
            Geometry::sphere_plane(r1).map_err(|e| row.context(e))?,
            "sphere-plane",
            row.optional_number("r2_m")?,
        )),
        "sphere-sphere" => {
            let r2 = row.number("r2_m")?;
            Ok((
                Geometry::sphere_sphere(r1, r2).map_err(|e| row.context(e))?,
                "sphere-sphere",
                Some(r2),
            ))
        }
        other => Err(row.context(CliError::input(format!(
            "geometry = '{other}' is not valid: must be sphere-sphere or sphere-plane"
        )))),
    }
}

/// Warns (once per column) about radii that look like unit slips.
fn check_radii(row: &Row<'_>, r1: f64, r2: Option<f64>, warn: &WarnOnce) {
    warn.check(Quantity::particle_radius("r1_m"), r1, row.line());
    if let Some(r2) = r2.filter(|r| r.is_finite()) {
        warn.check(Quantity::particle_radius("r2_m"), r2, row.line());
    }
}

fn capillary_row(
    row: &Row<'_>,
    choice: CapillaryChoice,
    warn: &WarnOnce,
) -> Result<Vec<Value>, CliError> {
    let (geometry, name, r2) = sphere_geometry(row)?;
    let volume = row.number("volume_m3")?;
    let theta_deg = row.number("contact_angle_deg")?;
    let gamma = row.number("surface_tension_n_m")?;
    let h = row.number("separation_m")?;
    let line = row.line();
    check_radii(row, row.number("r1_m")?, r2, warn);
    warn.check(
        Quantity::surface_tension("surface_tension_n_m"),
        gamma,
        line,
    );
    warn.check(Quantity::separation("separation_m"), h, line);
    if let Some(w) = bridge_volume_warning(volume, geometry.smaller_radius_m()) {
        warn.say("volume_m3", &w, line);
    }
    let ctx = |e: cohesion_forces::ForceError| row.context(e);
    let theta = ContactAngle::from_degrees(theta_deg).map_err(ctx)?;
    let mut bridge = Bridge::new(geometry, volume, theta, gamma).map_err(ctx)?;
    let second_deg = row.optional_number(SECOND_ANGLE)?;
    if let Some(deg) = second_deg {
        let second = ContactAngle::from_degrees(deg).map_err(|_| {
            row.context(CliError::input(format!(
                "{SECOND_ANGLE} = {deg} is out of range: must be in [0, 180]"
            )))
        })?;
        bridge = bridge.with_second_contact_angle(second);
    }
    let model = choice.model(&bridge, h);
    let force = model.force(&bridge, h).map_err(ctx)?;
    let rupture = model.rupture_distance_m(&bridge).map_err(ctx)?;
    let mut values = vec![
        Value::Str(name.into()),
        num(row.number("r1_m")?),
        opt_num(r2),
        num(volume),
        num(theta_deg),
        num(gamma),
        num(h),
        num(force.force_n),
        num(force.half_filling_angle_rad),
        num(rupture),
        Value::Str(CapillaryModel::name(&model).into()),
    ];
    if row.has_column(SECOND_ANGLE) {
        values.insert(SECOND_ANGLE_AT, opt_num(second_deg));
    }
    Ok(values)
}

fn vdw_row(
    row: &Row<'_>,
    form: VdwForm,
    (rms_default, spacing_default): (Option<f64>, Option<f64>),
    warn: &WarnOnce,
) -> Result<Vec<Value>, CliError> {
    let name = row.required_text("geometry")?;
    let a = row.number("hamaker_j")?;
    let h = row.number("separation_m")?;
    let r1 = row.optional_number("r1_m")?;
    let r2 = row.optional_number("r2_m")?;
    warn.check(Quantity::hamaker("hamaker_j"), a, row.line());
    warn.check(Quantity::separation("separation_m"), h, row.line());
    if name != "plate-plate"
        && let Some(r1) = r1
    {
        check_radii(row, r1, r2.filter(|_| name != "sphere-plane"), warn);
    }
    let need = |v: Option<f64>, n: &str| {
        v.ok_or_else(|| {
            row.context(CliError::input(format!(
                "{n} is required for geometry {name}"
            )))
        })
    };
    let geometry = match name {
        "plate-plate" => VdwGeometry::PlatePlate,
        "sphere-plane" => VdwGeometry::SpherePlane {
            radius_m: need(r1, "r1_m")?,
        },
        "sphere-sphere" => VdwGeometry::SphereSphere {
            r1_m: need(r1, "r1_m")?,
            r2_m: need(r2, "r2_m")?,
        },
        "crossed-cylinders" => VdwGeometry::CrossedCylinders {
            r1_m: need(r1, "r1_m")?,
            r2_m: need(r2, "r2_m")?,
        },
        "parallel-cylinders" => VdwGeometry::ParallelCylinders {
            r1_m: need(r1, "r1_m")?,
            r2_m: need(r2, "r2_m")?,
        },
        other => {
            return Err(row.context(CliError::input(format!(
                "geometry = '{other}' is not valid: must be plate-plate, sphere-plane, \
                 sphere-sphere, crossed-cylinders or parallel-cylinders"
            ))));
        }
    };
    let rms = row.optional_number("roughness_rms_m")?.or(rms_default);
    let spacing = row
        .optional_number("asperity_spacing_m")?
        .or(spacing_default);
    for (column, v) in [("roughness_rms_m", rms), ("asperity_spacing_m", spacing)] {
        if let Some(v) = v {
            let q = if column == "roughness_rms_m" {
                Quantity::surface_length("roughness_rms_m")
            } else {
                Quantity::surface_length("asperity_spacing_m")
            };
            warn.check(q, v, row.line());
        }
    }
    let ctx = |e: cohesion_forces::ForceError| row.context(e);
    let form_name = match (geometry, form, rms) {
        (_, _, Some(_)) => "rabinovich-rough",
        (VdwGeometry::PlatePlate, _, None) => "exact",
        (_, VdwForm::Full, None) => "full",
        (_, VdwForm::Derjaguin, None) => "derjaguin",
    };
    let interaction = match (rms, spacing) {
        (None, None) => evaluate_vdw(geometry, form, a, h).map_err(ctx)?,
        (Some(rms), Some(spacing)) => match geometry {
            VdwGeometry::SpherePlane { radius_m } => {
                let roughness = Roughness::new(rms, spacing).map_err(ctx)?;
                rabinovich_rough_sphere_plane(a, radius_m, roughness, h).map_err(ctx)?
            }
            other => {
                return Err(row.context(CliError::input(format!(
                    "roughness_rms_m: the Rabinovich roughness model applies to sphere-plane, not {}",
                    other.name()
                ))));
            }
        },
        (Some(_), None) => {
            return Err(row.context(CliError::input(
                "asperity_spacing_m is required with roughness_rms_m",
            )));
        }
        (None, Some(_)) => {
            return Err(row.context(CliError::input(
                "roughness_rms_m is required with asperity_spacing_m",
            )));
        }
    };
    // Radii a geometry does not use are not echoed (plate-plate has none, sphere-plane one).
    let (r1, r2) = match geometry {
        VdwGeometry::PlatePlate => (None, None),
        VdwGeometry::SpherePlane { .. } => (r1, None),
        _ => (r1, r2),
    };
    let mut values = vec![
        Value::Str(name.into()),
        Value::Str(form_name.into()),
        opt_num(r1),
        opt_num(r2),
        num(a),
        num(h),
        opt_num(rms),
        opt_num(spacing),
    ];
    let own = vdw_quantities(name);
    for column in &VDW_OUT[VDW_QUANTITIES_AT..] {
        values.push(if *column == own[0] {
            num(interaction.force_n)
        } else if *column == own[1] {
            num(interaction.energy_j)
        } else {
            Value::Missing
        });
    }
    Ok(values)
}

fn viscous_row(row: &Row<'_>, warn: &WarnOnce) -> Result<Vec<Value>, CliError> {
    let (geometry, name, r2) = sphere_geometry(row)?;
    let eta = row.number("viscosity_pa_s")?;
    let v = row.number("speed_m_s")?;
    let h = row.number("separation_m")?;
    check_radii(row, row.number("r1_m")?, r2, warn);
    warn.check(Quantity::viscosity("viscosity_pa_s"), eta, row.line());
    warn.check(Quantity::separation("separation_m"), h, row.line());
    let f = cohesion_forces::viscous::viscous_force_n(geometry, eta, v, h)
        .map_err(|e| row.context(e))?;
    Ok(vec![
        Value::Str(name.into()),
        num(row.number("r1_m")?),
        opt_num(r2),
        num(eta),
        num(v),
        num(h),
        num(f),
    ])
}
