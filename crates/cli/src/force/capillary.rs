//! `cohesion force capillary`: the liquid-bridge force of one contact or of a batch.

use super::{
    Common, PairArgs, PairColumns, check_radii, drive, num, number_field, opt_num, sphere_geometry,
};
use crate::error::CliError;
use crate::input::{ColumnAt, Header, Row, Schema};
use crate::output::Value;
use crate::warn_once::WarnOnce;
use clap::Args;
use cohesion_forces::capillary::auto::ModelChoice;
use cohesion_forces::capillary::model::CapillaryModelKind;
use cohesion_forces::plausible::Quantity;
use cohesion_forces::plausible::bridge_volume_warning;
use cohesion_forces::{Bridge, CapillaryModel, ContactAngle};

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
    /// route), laplace-constant-volume, laplace-constant-radius, willett, willett-simple, soulie
    /// (Soulié et al. 2006, two spheres: LIGGGHTS' easo/capillary/viscous law), toroidal,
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

/// Runs `force capillary`.
pub fn run(a: CapillaryArgs, warn: &WarnOnce) -> Result<(), CliError> {
    let model = parse_choice(&a.model, a.tolerance)?;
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
        warn,
        CapillaryColumns::of,
        |at, row, w, values| capillary_row(row, at, model, w, values),
    )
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
/// The tolerance of `--model auto` when none is given (the library's).
pub const DEFAULT_AUTO_TOLERANCE: f64 = cohesion_forces::capillary::auto::DEFAULT_TOLERANCE;

/// The capillary model a command asked for (`--model`, `--tolerance`).
fn parse_choice(name: &str, tolerance: Option<f64>) -> Result<ModelChoice, CliError> {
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
        return Ok(ModelChoice::Auto(t));
    }
    match name {
        "auto" => Ok(ModelChoice::Auto(DEFAULT_AUTO_TOLERANCE)),
        other => CapillaryModelKind::from_name(other)
            .map(ModelChoice::Named)
            .map_err(|e| CliError::input(format!("--model: {e}"))),
    }
}

/// Where a capillary row's columns are, found once per header.
struct CapillaryColumns {
    pair: PairColumns,
    volume: ColumnAt<'static>,
    theta: ColumnAt<'static>,
    gamma: ColumnAt<'static>,
    separation: ColumnAt<'static>,
    second_angle: ColumnAt<'static>,
}

impl CapillaryColumns {
    fn of(header: &Header) -> Self {
        Self {
            pair: PairColumns::of(header),
            volume: header.column("volume_m3"),
            theta: header.column("contact_angle_deg"),
            gamma: header.column("surface_tension_n_m"),
            separation: header.column("separation_m"),
            second_angle: header.column(SECOND_ANGLE),
        }
    }
}

fn capillary_row(
    row: &Row<'_>,
    at: &CapillaryColumns,
    choice: ModelChoice,
    warn: &WarnOnce,
    values: &mut Vec<Value>,
) -> Result<(), CliError> {
    let (geometry, name, r1, r2) = sphere_geometry(row, &at.pair)?;
    let volume = row.number_at(at.volume)?;
    let theta_deg = row.number_at(at.theta)?;
    let gamma = row.number_at(at.gamma)?;
    let h = row.number_at(at.separation)?;
    let line = row.line();
    check_radii(row, r1, r2, warn);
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
    let second_deg = row.optional_number_at(at.second_angle)?;
    if let Some(deg) = second_deg {
        let second = ContactAngle::from_degrees(deg).map_err(|_| {
            row.context(CliError::input(format!(
                "{SECOND_ANGLE} = {deg} is out of range: must be in [0, 180]"
            )))
        })?;
        bridge = bridge.with_second_contact_angle(second);
    }
    let (model, force) = choice.evaluate(&bridge, h).map_err(ctx)?;
    let rupture = choice.rupture_distance_m(&bridge, model).map_err(ctx)?;
    let first = values.len();
    values.extend([
        Value::Name(name),
        num(r1),
        opt_num(r2),
        num(volume),
        num(theta_deg),
        num(gamma),
        num(h),
        num(force.force_n),
        num(force.half_filling_angle_rad),
        num(rupture),
        Value::Name(CapillaryModel::name(&model)),
    ]);
    if at.second_angle.is_present() {
        values.insert(first + SECOND_ANGLE_AT, opt_num(second_deg));
    }
    Ok(())
}
