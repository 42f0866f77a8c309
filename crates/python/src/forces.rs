//! `capillary_force`, `vdw_force` and `viscous_force`: the force laws over broadcast arrays,
//! element by element as `cohesion force ... --input` evaluates rows (the same library calls in
//! the same order, so the same bits), in parallel with the GIL released.

use crate::batch::{Column, Shape, array, evaluate, optional, say, slip, values};
use cohesion_forces::capillary::auto::{self, ModelChoice};
use cohesion_forces::capillary::model::CapillaryModelKind;
use cohesion_forces::plausible::{Quantity, bridge_volume_warning};
use cohesion_forces::vdw::named::evaluate_named_vdw;
use cohesion_forces::vdw::{VdwForm, VdwGeometry};
use cohesion_forces::{Bridge, ContactAngle, Geometry};
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Geometry names: one for every element, or one per element.
#[derive(Debug, FromPyObject)]
pub enum Names {
    /// The same geometry everywhere.
    One(String),
    /// One geometry per element.
    Many(Vec<String>),
}

impl Names {
    fn at(&self, i: usize) -> &str {
        match self {
            Self::One(s) => s,
            Self::Many(v) => &v[i],
        }
    }

    fn check(&self, shape: &Shape) -> PyResult<()> {
        match self {
            Self::Many(v) if v.len() != shape.len() => Err(PyValueError::new_err(format!(
                "{}: geometry has {} names for {} elements",
                shape.function,
                v.len(),
                shape.len()
            ))),
            _ => Ok(()),
        }
    }
}

/// The capillary model a call asked for (`model`, `tolerance`).
fn parse_choice(model: &str, tolerance: Option<f64>) -> PyResult<ModelChoice> {
    match (model, tolerance) {
        ("auto", None) => Ok(ModelChoice::Auto(auto::DEFAULT_TOLERANCE)),
        ("auto", Some(t)) if t.is_finite() && t > 0.0 && t < 1.0 => Ok(ModelChoice::Auto(t)),
        ("auto", Some(t)) => Err(PyValueError::new_err(format!(
            "tolerance = {t} is out of range: must be in (0, 1)"
        ))),
        (other, Some(_)) => Err(PyValueError::new_err(format!(
            "tolerance applies to model='auto', not model='{other}'"
        ))),
        (other, None) => CapillaryModelKind::from_name(other)
            .map(ModelChoice::Named)
            .map_err(|e| PyValueError::new_err(format!("model: {e}"))),
    }
}

/// One capillary element: force, half-filling angle, rupture distance, model code.
type CapillaryPoint = (f64, f64, f64, u8);

/// The capillary inputs of one call.
struct CapillaryInputs<'a> {
    geometry: &'a Names,
    r1: Column<'a>,
    r2: Option<Column<'a>>,
    volume: Column<'a>,
    theta: Column<'a>,
    theta2: Option<Column<'a>>,
    gamma: Column<'a>,
    h: Column<'a>,
}

impl CapillaryInputs<'_> {
    /// Element `i` as `force capillary` evaluates a row.
    fn point(&self, i: usize, choice: ModelChoice) -> cohesion_forces::Result<CapillaryPoint> {
        let r2 = Column::given_at(self.r2.as_ref(), i);
        let geometry = Geometry::from_name(self.geometry.at(i), self.r1.at(i), r2)?;
        let theta = ContactAngle::from_degrees(self.theta.at(i))?;
        let mut bridge = Bridge::new(geometry, self.volume.at(i), theta, self.gamma.at(i))?;
        if let Some(deg) = Column::given_at(self.theta2.as_ref(), i) {
            let second = ContactAngle::from_degrees(deg).map_err(|_| {
                cohesion_forces::ForceError::OutOfRange {
                    parameter: "contact_angle_2_deg",
                    value: deg,
                    valid: "in [0, 180]",
                }
            })?;
            bridge = bridge.with_second_contact_angle(second);
        }
        let h = self.h.at(i);
        let (model, force) = choice.evaluate(&bridge, h)?;
        let rupture = choice.rupture_distance_m(&bridge, model)?;
        let code = CapillaryModelKind::ALL
            .iter()
            .position(|k| *k == model)
            .unwrap_or_default() as u8;
        Ok((force.force_n, force.half_filling_angle_rad, rupture, code))
    }

    /// The unit slips of the call, one per column at most.
    fn warnings(&self, shape: &Shape) -> Vec<String> {
        let mut w: Vec<String> = [
            slip(shape, &self.r1, Quantity::particle_radius("r1_m")),
            self.r2
                .as_ref()
                .and_then(|c| slip(shape, c, Quantity::particle_radius("r2_m"))),
            slip(
                shape,
                &self.gamma,
                Quantity::surface_tension("surface_tension_n_m"),
            ),
            slip(shape, &self.h, Quantity::separation("separation_m")),
        ]
        .into_iter()
        .flatten()
        .collect();
        let n = shape.len().max(1);
        let volume = (0..n).find_map(|i| {
            let r1 = self.r1.at(i);
            let r = Column::given_at(self.r2.as_ref(), i)
                .filter(|_| self.geometry.at(i) == "sphere-sphere")
                .map_or(r1, |r2| r1.min(r2));
            bridge_volume_warning(self.volume.at(i), r)
                .map(|m| format!("{}{m}", shape.at(i, false)))
        });
        w.extend(volume);
        w
    }
}

/// `capillary_force` after broadcasting (the Python layer's `cohesion.capillary_force`).
#[pyfunction]
#[pyo3(signature = (shape, geometry, r1_m, r2_m, volume_m3, contact_angle_deg, contact_angle_2_deg, surface_tension_n_m, separation_m, model, tolerance))]
#[allow(clippy::too_many_arguments)]
pub fn capillary_batch<'py>(
    py: Python<'py>,
    shape: Vec<usize>,
    geometry: Names,
    r1_m: PyReadonlyArray1<'py, f64>,
    r2_m: Option<PyReadonlyArray1<'py, f64>>,
    volume_m3: PyReadonlyArray1<'py, f64>,
    contact_angle_deg: PyReadonlyArray1<'py, f64>,
    contact_angle_2_deg: Option<PyReadonlyArray1<'py, f64>>,
    surface_tension_n_m: PyReadonlyArray1<'py, f64>,
    separation_m: PyReadonlyArray1<'py, f64>,
    model: &str,
    tolerance: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let shape = Shape {
        function: "capillary_force",
        dims: shape,
    };
    let choice = parse_choice(model, tolerance)?;
    let inputs = CapillaryInputs {
        geometry: &geometry,
        r1: Column::new("r1_m", values("r1_m", &r1_m)?),
        r2: optional("r2_m", &r2_m)?,
        volume: Column::new("volume_m3", values("volume_m3", &volume_m3)?),
        theta: Column::new(
            "contact_angle_deg",
            values("contact_angle_deg", &contact_angle_deg)?,
        ),
        theta2: optional("contact_angle_2_deg", &contact_angle_2_deg)?,
        gamma: Column::new(
            "surface_tension_n_m",
            values("surface_tension_n_m", &surface_tension_n_m)?,
        ),
        h: Column::new("separation_m", values("separation_m", &separation_m)?),
    };
    geometry.check(&shape)?;
    let mut columns = vec![
        &inputs.r1,
        &inputs.volume,
        &inputs.theta,
        &inputs.gamma,
        &inputs.h,
    ];
    columns.extend(inputs.r2.iter().chain(inputs.theta2.iter()));
    shape.check(&columns)?;
    let n = shape.len();
    let (result, warnings) = py.detach(|| {
        let result = evaluate(n, |i| inputs.point(i, choice).map_err(|e| e.to_string()));
        (result, inputs.warnings(&shape))
    });
    say(py, &warnings)?;
    let points = result.map_err(|(i, e)| shape.error(i, e))?;
    let out = PyDict::new(py);
    out.set_item("force_n", array(py, points.iter().map(|p| p.0).collect()))?;
    out.set_item(
        "half_filling_angle_rad",
        array(py, points.iter().map(|p| p.1).collect()),
    )?;
    out.set_item(
        "rupture_distance_m",
        array(py, points.iter().map(|p| p.2).collect()),
    )?;
    out.set_item(
        "model_code",
        PyArray1::from_vec(py, points.iter().map(|p| p.3).collect()),
    )?;
    out.set_item(
        "model_names",
        CapillaryModelKind::ALL
            .map(CapillaryModelKind::name)
            .to_vec(),
    )?;
    Ok(out)
}

/// The van der Waals quantity columns (force, energy), in the command line's order: between
/// bodies, per area between plates, per length between parallel cylinders.
const VDW_QUANTITIES: [[&str; 2]; 3] = [
    ["force_n", "energy_j"],
    ["pressure_pa", "energy_per_area_j_m2"],
    ["force_per_length_n_m", "energy_per_length_j_m"],
];

/// The index in [`VDW_LAWS`] of [`cohesion_forces::vdw::named::vdw_law_name`]'s name, without comparing strings per element
/// (the pytest suite checks every name against the command line's `form` column).
fn law_code(geometry: VdwGeometry, form: VdwForm, rough: bool) -> u8 {
    match (geometry, form, rough) {
        (_, _, true) => 3,
        (VdwGeometry::PlatePlate, _, false) => 2,
        (_, VdwForm::Full, false) => 0,
        (_, VdwForm::Derjaguin, false) => 1,
    }
}

/// Which pair of [`VDW_QUANTITIES`] a geometry's results are.
fn quantity_slot(geometry: VdwGeometry) -> u8 {
    match geometry {
        VdwGeometry::PlatePlate => 1,
        VdwGeometry::ParallelCylinders { .. } => 2,
        _ => 0,
    }
}

/// One van der Waals element: force, energy, the law (an index into [`VDW_LAWS`]) and the
/// quantity slot.
type VdwPoint = (f64, f64, u8, u8);

/// The names of the van der Waals laws, as [`cohesion_forces::vdw::named::vdw_law_name`] gives them.
const VDW_LAWS: [&str; 4] = ["full", "derjaguin", "exact", "rabinovich-rough"];

/// The van der Waals inputs of one call.
struct VdwInputs<'a> {
    geometry: &'a Names,
    r1: Option<Column<'a>>,
    r2: Option<Column<'a>>,
    hamaker: Column<'a>,
    h: Column<'a>,
    rms: Option<Column<'a>>,
    spacing: Option<Column<'a>>,
    form: VdwForm,
}

impl VdwInputs<'_> {
    /// Element `i` as `force vdw` evaluates a row.
    fn point(&self, i: usize) -> cohesion_forces::Result<VdwPoint> {
        let r1 = Column::given_at(self.r1.as_ref(), i);
        let r2 = Column::given_at(self.r2.as_ref(), i);
        let geometry = VdwGeometry::from_name(self.geometry.at(i), r1, r2)?;
        let rms = Column::given_at(self.rms.as_ref(), i);
        let spacing = Column::given_at(self.spacing.as_ref(), i);
        let interaction = evaluate_named_vdw(
            geometry,
            self.form,
            self.hamaker.at(i),
            self.h.at(i),
            (rms, spacing),
        )?;
        Ok((
            interaction.force_n,
            interaction.energy_j,
            law_code(geometry, self.form, rms.is_some()),
            quantity_slot(geometry),
        ))
    }

    fn warnings(&self, shape: &Shape) -> Vec<String> {
        let q =
            |c: Option<&Column<'_>>, quantity: Quantity| c.and_then(|c| slip(shape, c, quantity));
        [
            q(self.r1.as_ref(), Quantity::particle_radius("r1_m")),
            q(self.r2.as_ref(), Quantity::particle_radius("r2_m")),
            q(Some(&self.hamaker), Quantity::hamaker("hamaker_j")),
            q(Some(&self.h), Quantity::separation("separation_m")),
            q(
                self.rms.as_ref(),
                Quantity::surface_length("roughness_rms_m"),
            ),
            q(
                self.spacing.as_ref(),
                Quantity::surface_length("asperity_spacing_m"),
            ),
        ]
        .into_iter()
        .flatten()
        .collect()
    }
}

/// `vdw_force` after broadcasting.
#[pyfunction]
#[pyo3(signature = (shape, geometry, r1_m, r2_m, hamaker_j, separation_m, form, roughness_rms_m, asperity_spacing_m))]
#[allow(clippy::too_many_arguments)]
pub fn vdw_batch<'py>(
    py: Python<'py>,
    shape: Vec<usize>,
    geometry: Names,
    r1_m: Option<PyReadonlyArray1<'py, f64>>,
    r2_m: Option<PyReadonlyArray1<'py, f64>>,
    hamaker_j: PyReadonlyArray1<'py, f64>,
    separation_m: PyReadonlyArray1<'py, f64>,
    form: &str,
    roughness_rms_m: Option<PyReadonlyArray1<'py, f64>>,
    asperity_spacing_m: Option<PyReadonlyArray1<'py, f64>>,
) -> PyResult<Bound<'py, PyDict>> {
    let shape = Shape {
        function: "vdw_force",
        dims: shape,
    };
    let form = match form {
        "full" => VdwForm::Full,
        "derjaguin" => VdwForm::Derjaguin,
        other => {
            return Err(PyValueError::new_err(format!(
                "form = '{other}' is not valid: must be full or derjaguin"
            )));
        }
    };
    let inputs = VdwInputs {
        geometry: &geometry,
        r1: optional("r1_m", &r1_m)?,
        r2: optional("r2_m", &r2_m)?,
        hamaker: Column::new("hamaker_j", values("hamaker_j", &hamaker_j)?),
        h: Column::new("separation_m", values("separation_m", &separation_m)?),
        rms: optional("roughness_rms_m", &roughness_rms_m)?,
        spacing: optional("asperity_spacing_m", &asperity_spacing_m)?,
        form,
    };
    geometry.check(&shape)?;
    let mut columns = vec![&inputs.hamaker, &inputs.h];
    columns.extend(
        [&inputs.r1, &inputs.r2, &inputs.rms, &inputs.spacing]
            .into_iter()
            .flatten(),
    );
    shape.check(&columns)?;
    let n = shape.len();
    let (result, warnings) = py.detach(|| {
        let result = evaluate(n, |i| inputs.point(i).map_err(|e| e.to_string()));
        (result, inputs.warnings(&shape))
    });
    say(py, &warnings)?;
    let points = result.map_err(|(i, e)| shape.error(i, e))?;
    let out = PyDict::new(py);
    // The quantity columns of the geometries present, NaN where an element is of another.
    for (slot, columns) in VDW_QUANTITIES.iter().enumerate() {
        let slot = slot as u8;
        if !points.iter().any(|p| p.3 == slot) {
            continue;
        }
        let pick = |f: fn(&VdwPoint) -> f64| {
            points
                .iter()
                .map(|p| if p.3 == slot { f(p) } else { f64::NAN })
                .collect::<Vec<f64>>()
        };
        out.set_item(columns[0], array(py, pick(|p| p.0)))?;
        out.set_item(columns[1], array(py, pick(|p| p.1)))?;
    }
    // The law of each element as a code into `form_names` (no string object per element).
    let codes: Vec<u8> = points.iter().map(|p| p.2).collect();
    out.set_item("form_code", PyArray1::from_vec(py, codes))?;
    out.set_item("form_names", VDW_LAWS.to_vec())?;
    Ok(out)
}

/// `viscous_force` after broadcasting.
#[pyfunction]
#[pyo3(signature = (shape, geometry, r1_m, r2_m, viscosity_pa_s, speed_m_s, separation_m))]
#[allow(clippy::too_many_arguments)]
pub fn viscous_batch<'py>(
    py: Python<'py>,
    shape: Vec<usize>,
    geometry: Names,
    r1_m: PyReadonlyArray1<'py, f64>,
    r2_m: Option<PyReadonlyArray1<'py, f64>>,
    viscosity_pa_s: PyReadonlyArray1<'py, f64>,
    speed_m_s: PyReadonlyArray1<'py, f64>,
    separation_m: PyReadonlyArray1<'py, f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let shape = Shape {
        function: "viscous_force",
        dims: shape,
    };
    let r1 = Column::new("r1_m", values("r1_m", &r1_m)?);
    let r2 = optional("r2_m", &r2_m)?;
    let eta = Column::new("viscosity_pa_s", values("viscosity_pa_s", &viscosity_pa_s)?);
    let speed = Column::new("speed_m_s", values("speed_m_s", &speed_m_s)?);
    let h = Column::new("separation_m", values("separation_m", &separation_m)?);
    geometry.check(&shape)?;
    let mut columns = vec![&r1, &eta, &speed, &h];
    columns.extend(r2.iter());
    shape.check(&columns)?;
    let n = shape.len();
    let (result, warnings) = py.detach(|| {
        let result = evaluate(n, |i| {
            let r2_i = Column::given_at(r2.as_ref(), i);
            Geometry::from_name(geometry.at(i), r1.at(i), r2_i)
                .and_then(|g| {
                    cohesion_forces::viscous::viscous_force_n(g, eta.at(i), speed.at(i), h.at(i))
                })
                .map_err(|e| e.to_string())
        });
        let warnings: Vec<String> = [
            slip(&shape, &r1, Quantity::particle_radius("r1_m")),
            r2.as_ref()
                .and_then(|c| slip(&shape, c, Quantity::particle_radius("r2_m"))),
            slip(&shape, &eta, Quantity::viscosity("viscosity_pa_s")),
            slip(&shape, &h, Quantity::separation("separation_m")),
        ]
        .into_iter()
        .flatten()
        .collect();
        (result, warnings)
    });
    say(py, &warnings)?;
    let force = result.map_err(|(i, e)| shape.error(i, e))?;
    let out = PyDict::new(py);
    out.set_item("force_n", array(py, force))?;
    Ok(out)
}

/// The accuracy report of the capillary models as JSON text (`cohesion accuracy --format
/// json`'s): every model's errors against the exact solvers on the accuracy grid, and its time
/// per evaluation measured in this run.
#[pyfunction]
pub fn accuracy_json(py: Python<'_>) -> PyResult<String> {
    let measured = py.detach(cohesion_forces::capillary::accuracy_measure::measure);
    serde_json::to_string(&measured).map_err(|e| PyValueError::new_err(format!("accuracy: {e}")))
}
