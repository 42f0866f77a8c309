//! `cohesion force vdw`: van der Waals force and energy, named by geometry.

use super::{Common, PairArgs, check_radii, drive, num, number_field, opt_num};
use crate::error::CliError;
use crate::input::{ColumnAt, Header, Row, Schema};
use crate::output::Value;
use crate::warn_once::WarnOnce;
use clap::Args;
use cohesion_forces::plausible::Quantity;
use cohesion_forces::vdw::named::{evaluate_named_vdw, vdw_law_name};
use cohesion_forces::vdw::{VdwForm, VdwGeometry};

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
        VdwColumns::of,
        |at, row, w, values| {
            let first = values.len();
            vdw_row(row, at, form, defaults, w, values)?;
            // This row's values (after the labels) are VDW_OUT's; the unwanted are dropped.
            let mut k = 0;
            values.retain(|_| {
                let keep = k < first || wanted.contains(&VDW_OUT[k - first]);
                k += 1;
                keep
            });
            Ok(())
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
/// Where a van der Waals row's columns are, found once per header.
struct VdwColumns {
    geometry: ColumnAt<'static>,
    hamaker: ColumnAt<'static>,
    separation: ColumnAt<'static>,
    r1: ColumnAt<'static>,
    r2: ColumnAt<'static>,
    roughness: ColumnAt<'static>,
    spacing: ColumnAt<'static>,
}

impl VdwColumns {
    fn of(header: &Header) -> Self {
        Self {
            geometry: header.column("geometry"),
            hamaker: header.column("hamaker_j"),
            separation: header.column("separation_m"),
            r1: header.column("r1_m"),
            r2: header.column("r2_m"),
            roughness: header.column("roughness_rms_m"),
            spacing: header.column("asperity_spacing_m"),
        }
    }
}

fn vdw_row(
    row: &Row<'_>,
    at: &VdwColumns,
    form: VdwForm,
    (rms_default, spacing_default): (Option<f64>, Option<f64>),
    warn: &WarnOnce,
    values: &mut Vec<Value>,
) -> Result<(), CliError> {
    let name = row.required_text_at(at.geometry)?;
    let a = row.number_at(at.hamaker)?;
    let h = row.number_at(at.separation)?;
    let r1 = row.optional_number_at(at.r1)?;
    let r2 = row.optional_number_at(at.r2)?;
    warn.check(Quantity::hamaker("hamaker_j"), a, row.line());
    warn.check(Quantity::separation("separation_m"), h, row.line());
    if name != "plate-plate"
        && let Some(r1) = r1
    {
        check_radii(row, r1, r2.filter(|_| name != "sphere-plane"), warn);
    }
    let geometry = VdwGeometry::from_name(name, r1, r2).map_err(|e| row.context(e))?;
    let rms = row.optional_number_at(at.roughness)?.or(rms_default);
    let spacing = row.optional_number_at(at.spacing)?.or(spacing_default);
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
    let form_name = vdw_law_name(geometry, form, rms.is_some());
    let interaction =
        evaluate_named_vdw(geometry, form, a, h, (rms, spacing)).map_err(|e| row.context(e))?;
    // Radii a geometry does not use are not echoed (plate-plate has none, sphere-plane one).
    let (r1, r2) = match geometry {
        VdwGeometry::PlatePlate => (None, None),
        VdwGeometry::SpherePlane { .. } => (r1, None),
        _ => (r1, r2),
    };
    values.extend([
        Value::Str(name.into()),
        Value::Name(form_name),
        opt_num(r1),
        opt_num(r2),
        num(a),
        num(h),
        opt_num(rms),
        opt_num(spacing),
    ]);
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
    Ok(())
}
