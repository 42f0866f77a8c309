//! `cohesion force viscous`: the Reynolds lubrication force of the bridge liquid.

use super::{
    Common, PairArgs, PairColumns, check_radii, drive, num, number_field, opt_num, sphere_geometry,
};
use crate::error::CliError;
use crate::input::{ColumnAt, Header, Row, Schema};
use crate::output::Value;
use crate::warn_once::WarnOnce;
use clap::Args;
use cohesion_forces::plausible::Quantity;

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

/// Runs `force viscous`.
pub fn run(a: ViscousArgs, warn: &WarnOnce) -> Result<(), CliError> {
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
        warn,
        ViscousColumns::of,
        viscous_row,
    )
}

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

const VISCOUS_OUT: [&str; 7] = [
    "geometry",
    "r1_m",
    "r2_m",
    "viscosity_pa_s",
    "speed_m_s",
    "separation_m",
    "force_n",
];

/// Where a viscous row's columns are, found once per header.
struct ViscousColumns {
    pair: PairColumns,
    viscosity: ColumnAt<'static>,
    speed: ColumnAt<'static>,
    separation: ColumnAt<'static>,
}

impl ViscousColumns {
    fn of(header: &Header) -> Self {
        Self {
            pair: PairColumns::of(header),
            viscosity: header.column("viscosity_pa_s"),
            speed: header.column("speed_m_s"),
            separation: header.column("separation_m"),
        }
    }
}

fn viscous_row(
    at: &ViscousColumns,
    row: &Row<'_>,
    warn: &WarnOnce,
    values: &mut Vec<Value>,
) -> Result<(), CliError> {
    let (geometry, name, r1, r2) = sphere_geometry(row, &at.pair)?;
    let eta = row.number_at(at.viscosity)?;
    let v = row.number_at(at.speed)?;
    let h = row.number_at(at.separation)?;
    check_radii(row, r1, r2, warn);
    warn.check(Quantity::viscosity("viscosity_pa_s"), eta, row.line());
    warn.check(Quantity::separation("separation_m"), h, row.line());
    let f = cohesion_forces::viscous::viscous_force_n(geometry, eta, v, h)
        .map_err(|e| row.context(e))?;
    values.extend([
        Value::Name(name),
        num(r1),
        opt_num(r2),
        num(eta),
        num(v),
        num(h),
        num(f),
    ]);
    Ok(())
}
