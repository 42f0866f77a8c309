//! `pack`, `contacts`, `read_dump` and `mixture`: jammed packings, their contact statistics,
//! LAMMPS/LIGGGHTS dumps and the predicted statistics of a size distribution, with the reports
//! of `cohesion pack`, `contacts` and `mixture` (the library's serializations).

use cohesion_packing::contact_report::contact_report;
use cohesion_packing::contacts::ContactOptions;
use cohesion_packing::io::{Frames, Packing, read_lammps_dump_frames};
use cohesion_packing::jamming::{JammingOptions, generate_jammed_packing};
use cohesion_packing::mechanics::BackboneRule;
use cohesion_packing::mixture::MixtureModel;
use cohesion_packing::mixture::report::{MixtureRequest, PackingFractionModel, mixture_report};
use cohesion_packing::psd::SizeDistribution;
use numpy::{PyArray1, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::exceptions::{PyOSError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

fn value_error(function: &str, e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(format!("{function}: {e}"))
}

fn json(function: &str, v: &impl serde::Serialize) -> PyResult<String> {
    serde_json::to_string(v).map_err(|e| value_error(function, e))
}

/// A packing as arrays: centres (N, 3), radii (N,), box corners and periodicity.
fn packing_dict<'py>(py: Python<'py>, p: &Packing) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let flat: Vec<f64> = p.centres.iter().flatten().copied().collect();
    let positions = PyArray1::from_vec(py, flat).reshape([p.centres.len(), 3])?;
    d.set_item("positions", positions)?;
    d.set_item("radii", PyArray1::from_slice(py, &p.radii))?;
    let b = PyDict::new(py);
    b.set_item("min", p.box_min.to_vec())?;
    b.set_item("max", p.box_max.to_vec())?;
    b.set_item("periodic", p.periodic.to_vec())?;
    d.set_item("box", b)?;
    Ok(d)
}

/// A jammed packing of `n` spheres of the size classes `classes` (diameter m, mass fraction):
/// the packing, the JSON text of the generator's report, and a warning for each class of fewer
/// than 100 spheres.
#[pyfunction]
#[pyo3(signature = (n, classes, seed, pressure, force_tolerance, max_iterations))]
pub fn pack_batch<'py>(
    py: Python<'py>,
    n: usize,
    classes: Vec<(f64, f64)>,
    seed: u64,
    pressure: f64,
    force_tolerance: f64,
    max_iterations: usize,
) -> PyResult<(Bound<'py, PyDict>, String, Vec<String>)> {
    let f = "pack";
    let classes = SizeDistribution::from_mass_fractions(&classes)
        .map_err(|e| value_error(f, e))?
        .number_classes();
    let warnings: Vec<String> = classes
        .iter()
        .map(|&(d, x)| (d, x * n as f64))
        .filter(|&(_, count)| count > 0.0 && count < 100.0)
        .map(|(d, count)| format!("class {d:e} m gets about {count:.0} spheres of n = {n}: its contacts and the skeleton it forms are statistically thin; raise n"))
        .collect();
    let mut options = JammingOptions::new(n, seed, classes);
    options.target_pressure = pressure;
    options.force_tolerance = force_tolerance;
    options.max_iterations = max_iterations;
    options.validate().map_err(|e| value_error(f, e))?;
    let (packing, report) = py
        .detach(|| generate_jammed_packing(&options, &mut |_| {}))
        .map_err(|e| value_error(f, e))?;
    if !report.converged {
        return Err(PyRuntimeError::new_err(format!(
            "pack: not converged after max_iterations = {max_iterations} (residual force {:.2e} of the mean contact force, pressure {:.3e} for a target of {pressure:.1e}); raise max_iterations or force_tolerance",
            report.residual_force, report.pressure
        )));
    }
    Ok((packing_dict(py, &packing)?, json(f, &report)?, warnings))
}

/// The packing of arrays, validated as a packing file is.
fn packing_of(
    positions: &PyReadonlyArray2<'_, f64>,
    radii: &PyReadonlyArray1<'_, f64>,
    box_min: [f64; 3],
    box_max: [f64; 3],
    periodic: [bool; 3],
) -> PyResult<Packing> {
    let f = "contacts";
    let shape = positions.shape();
    if shape.len() != 2 || shape[1] != 3 {
        return Err(value_error(
            f,
            format!("positions must have shape (N, 3), not {shape:?}"),
        ));
    }
    let radii = radii
        .as_slice()
        .map_err(|e| value_error(f, format!("radii: {e}")))?
        .to_vec();
    if radii.len() != shape[0] {
        return Err(value_error(
            f,
            format!("{} positions but {} radii", shape[0], radii.len()),
        ));
    }
    let flat = positions
        .as_slice()
        .map_err(|e| value_error(f, format!("positions: {e}")))?;
    let centres: Vec<[f64; 3]> = flat.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
    let p = Packing {
        box_min,
        box_max,
        periodic,
        lines: (1..=centres.len()).collect(),
        centres,
        radii,
    };
    p.validate().map_err(|e| value_error(f, e))?;
    Ok(p)
}

/// The contact statistics of a packing given as arrays, as JSON text (`contacts --format
/// json`'s report).
#[pyfunction]
#[pyo3(signature = (positions, radii, box_min, box_max, periodic, gap_tolerance, class_edges_m, backbone))]
#[allow(clippy::too_many_arguments)]
pub fn contacts_json(
    py: Python<'_>,
    positions: PyReadonlyArray2<'_, f64>,
    radii: PyReadonlyArray1<'_, f64>,
    box_min: [f64; 3],
    box_max: [f64; 3],
    periodic: [bool; 3],
    gap_tolerance: f64,
    class_edges_m: Option<Vec<f64>>,
    backbone: &str,
) -> PyResult<String> {
    let f = "contacts";
    let backbone_rule = match backbone {
        "frictionless" => BackboneRule::Frictionless,
        "frictional" => BackboneRule::Frictional,
        other => {
            return Err(value_error(
                f,
                format!("backbone = '{other}' is not a rule: 'frictionless' or 'frictional'"),
            ));
        }
    };
    if !(gap_tolerance.is_finite() && gap_tolerance >= 0.0) {
        return Err(value_error(
            f,
            format!("gap_tolerance = {gap_tolerance} is out of range: must be >= 0"),
        ));
    }
    let p = packing_of(&positions, &radii, box_min, box_max, periodic)?;
    let opts = ContactOptions {
        gap_tolerance,
        class_edges_m,
        backbone_rule,
        ..Default::default()
    };
    let report = py
        .detach(|| contact_report(&p, &opts))
        .map_err(|e| value_error(f, e))?;
    json(f, &report)
}

/// The frames of a LAMMPS/LIGGGHTS text dump: `frame` an index from 0, -1 for the last, or
/// None for every frame; each as (timestep, packing).
#[pyfunction]
#[pyo3(signature = (path, frame))]
pub fn read_dump_frames<'py>(
    py: Python<'py>,
    path: &str,
    frame: Option<i64>,
) -> PyResult<Vec<(u64, Bound<'py, PyDict>)>> {
    let which = match frame {
        None => Frames::All,
        Some(-1) => Frames::Last,
        Some(i) if i >= 0 => Frames::Index(i as usize),
        Some(i) => {
            return Err(PyValueError::new_err(format!(
                "read_dump: frame = {i} is out of range: must be an index >= 0, 'last' or 'all'"
            )));
        }
    };
    let file = std::fs::File::open(path)
        .map_err(|e| PyOSError::new_err(format!("dump file {path}: {e}")))?;
    let frames = py
        .detach(|| read_lammps_dump_frames(std::io::BufReader::new(file), which))
        .map_err(|e| value_error(&format!("read_dump: {path}"), e))?;
    frames
        .iter()
        .map(|(t, p)| Ok((*t, packing_dict(py, p)?)))
        .collect()
}

/// The predicted contact statistics of a mixture, as JSON text (`mixture --format json`'s
/// report, without a size-distribution file).
#[pyfunction]
#[pyo3(signature = (classes, model, packing_fraction, packing_model, coordination))]
pub fn mixture_json(
    classes: Vec<(f64, f64)>,
    model: &str,
    packing_fraction: Option<f64>,
    packing_model: &str,
    coordination: Option<f64>,
) -> PyResult<String> {
    let f = "mixture";
    let request = MixtureRequest {
        model: MixtureModel::from_name(model).map_err(|e| value_error(f, e))?,
        packing_fraction,
        packing_model: PackingFractionModel::from_name(packing_model)
            .map_err(|e| value_error(f, e))?,
        coordination,
    };
    let report = mixture_report(&classes, &request).map_err(|e| value_error(f, e))?;
    let mut v = serde_json::to_value(&report).map_err(|e| value_error(f, e))?;
    if let Some(o) = v.as_object_mut() {
        // The command line's key for a distribution file (none here).
        o.insert("size_distribution".into(), serde_json::Value::Null);
    }
    Ok(v.to_string())
}
