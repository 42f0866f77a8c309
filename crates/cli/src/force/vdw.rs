//! `cohesion force vdw`: van der Waals force and energy, named by geometry.

use super::{Common, PairArgs, check_radii, drive, num, number_field, opt_num};
use crate::error::CliError;
use crate::input::{Row, Schema};
use crate::output::Value;
use crate::warn_once::WarnOnce;
use clap::Args;
use cohesion_forces::plausible::Quantity;
use cohesion_forces::vdw::roughness::{Roughness, rabinovich_rough_sphere_plane};
use cohesion_forces::vdw::{VdwForm, VdwGeometry, evaluate_vdw};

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

/// Runs `force vdw`.
pub fn run(a: VdwArgs, warn: &WarnOnce) -> Result<(), CliError> {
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
    drive(
        &a.common,
        &flags,
        &VDW_IN,
        &|_| wanted.clone(),
        warn,
        |row, w| {
            let values = vdw_row(row, form, defaults, w)?;
            Ok(VDW_OUT
                .iter()
                .zip(values)
                .filter(|(c, _)| wanted.contains(c))
                .map(|(_, v)| v)
                .collect())
        },
    )
}

/// The input columns of `force vdw --input`.
const VDW_IN: Schema<'static> = Schema {
    required: &["geometry", "hamaker_j", "separation_m"],
    optional: &["r1_m", "r2_m", "roughness_rms_m", "asperity_spacing_m"],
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
pub(crate) fn vdw_quantities(geometry: &str) -> [&'static str; 2] {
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
/// The geometry of a row, with the radii it needs.
fn vdw_geometry(
    row: &Row<'_>,
    name: &str,
    r1: Option<f64>,
    r2: Option<f64>,
) -> Result<VdwGeometry, CliError> {
    let need = |v: Option<f64>, n: &str| {
        v.ok_or_else(|| {
            row.context(CliError::input(format!(
                "{n} is required for geometry {name}"
            )))
        })
    };
    Ok(match name {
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
    })
}

/// The interaction of a smooth or (sphere-plane, Rabinovich) rough pair.
fn vdw_interaction(
    row: &Row<'_>,
    geometry: VdwGeometry,
    form: VdwForm,
    (a, h): (f64, f64),
    roughness: (Option<f64>, Option<f64>),
) -> Result<cohesion_forces::vdw::VdwInteraction, CliError> {
    let ctx = |e: cohesion_forces::ForceError| row.context(e);
    match roughness {
        (None, None) => evaluate_vdw(geometry, form, a, h).map_err(ctx),
        (Some(rms), Some(spacing)) => match geometry {
            VdwGeometry::SpherePlane { radius_m } => {
                let roughness = Roughness::new(rms, spacing).map_err(ctx)?;
                rabinovich_rough_sphere_plane(a, radius_m, roughness, h).map_err(ctx)
            }
            other => Err(row.context(CliError::input(format!(
                "roughness_rms_m: the Rabinovich roughness model applies to sphere-plane, not {}",
                other.name()
            )))),
        },
        (Some(_), None) => Err(row.context(CliError::input(
            "asperity_spacing_m is required with roughness_rms_m",
        ))),
        (None, Some(_)) => Err(row.context(CliError::input(
            "roughness_rms_m is required with asperity_spacing_m",
        ))),
    }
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
    let geometry = vdw_geometry(row, name, r1, r2)?;
    let rms = row.optional_number("roughness_rms_m")?.or(rms_default);
    let spacing = row
        .optional_number("asperity_spacing_m")?
        .or(spacing_default);
    if let Some(v) = rms {
        warn.check(Quantity::surface_length("roughness_rms_m"), v, row.line());
    }
    if let Some(v) = spacing {
        warn.check(
            Quantity::surface_length("asperity_spacing_m"),
            v,
            row.line(),
        );
    }
    let form_name = match (geometry, form, rms) {
        (_, _, Some(_)) => "rabinovich-rough",
        (VdwGeometry::PlatePlate, _, None) => "exact",
        (_, VdwForm::Full, None) => "full",
        (_, VdwForm::Derjaguin, None) => "derjaguin",
    };
    let interaction = vdw_interaction(row, geometry, form, (a, h), (rms, spacing))?;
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
