//! `shear_test` and `fit_perc`: shear-cell analysis and calibration against measurements, with
//! the reports of `cohesion shear-test` and `cohesion fit perc` (the library's serializations).

use crate::scene::{PyScene, scene_error};
use cohesion_perc::calibrate::columns::point_key;
use cohesion_perc::calibrate::{FitParameter, Point, Weighting, fit_parameters, fit_shear_layers};
use cohesion_perc::shear_cell::{ShearPoint, analyse};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// A message of the shear-cell analysis with its "line N" (a file's line, data from line 2)
/// said as the row of the table the user gave ("row N-2", from 0).
fn with_rows(message: String) -> String {
    let Some(rest) = message.split_once("line ").map(|(_, r)| r) else {
        return message;
    };
    let digits: String = rest.chars().take_while(char::is_ascii_digit).collect();
    match digits.parse::<u64>() {
        Ok(line) if line >= 2 => {
            message.replacen(&format!("line {digits}"), &format!("row {}", line - 2), 1)
        }
        _ => message,
    }
}

/// The shear-test report of the rows (`consolidation_id`, `normal_stress_pa`,
/// `shear_stress_pa`, `kind`), as JSON text (`shear-test --format json`'s).
#[pyfunction]
pub fn shear_test_json(
    ids: Vec<String>,
    normal_stress_pa: Vec<f64>,
    shear_stress_pa: Vec<f64>,
    kind: Vec<String>,
) -> PyResult<String> {
    let n = ids.len();
    if [normal_stress_pa.len(), shear_stress_pa.len(), kind.len()] != [n, n, n] {
        return Err(PyValueError::new_err(
            "shear_test: the columns consolidation_id, normal_stress_pa, shear_stress_pa and kind must have the same length",
        ));
    }
    let mut points = Vec::with_capacity(n);
    for (i, id) in ids.into_iter().enumerate() {
        let preshear = match kind[i].as_str() {
            "preshear" => true,
            "shear" => false,
            other => {
                return Err(PyValueError::new_err(format!(
                    "shear_test: row {i}: kind = '{other}' is not valid: must be preshear or shear"
                )));
            }
        };
        points.push((
            id,
            ShearPoint {
                normal_stress_pa: normal_stress_pa[i],
                shear_stress_pa: shear_stress_pa[i],
                preshear,
                // As a file's line (data from line 2), said back as the row by `with_rows`.
                line: i as u64 + 2,
            },
        ));
    }
    let result = analyse(&points)
        .map_err(|e| PyValueError::new_err(format!("shear_test: {}", with_rows(e.to_string()))))?;
    serde_json::to_string(&result).map_err(|e| PyValueError::new_err(format!("shear_test: {e}")))
}

/// The fit of `parameters` to measured f_c (`fc_pa`) at points that set scene keys (`columns`:
/// name and values), as JSON text (`fit perc --format json`'s report). `shear_test` says
/// whether the columns are a shear-test result table.
#[pyfunction]
#[pyo3(signature = (scene, columns, fc_pa, shear_test, parameters, weighting))]
pub fn fit_perc_json(
    py: Python<'_>,
    scene: &PyScene,
    columns: Vec<(String, Vec<f64>)>,
    fc_pa: Vec<f64>,
    shear_test: bool,
    parameters: Vec<String>,
    weighting: &str,
) -> PyResult<String> {
    let f = "fit_perc";
    let err = |m: String| PyValueError::new_err(format!("{f}: {m}"));
    let weighting = match weighting {
        "relative" => Weighting::Relative,
        "absolute" => Weighting::Absolute,
        other => {
            return Err(err(format!(
                "weighting = '{other}' is not valid: must be relative or absolute"
            )));
        }
    };
    let parameters = parameters
        .iter()
        .map(|p| FitParameter::from_name(p.trim()))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| err(e.to_string()))?;
    let mut keyed: Vec<(&'static str, &[f64])> = Vec::new();
    for (name, values) in &columns {
        if values.len() != fc_pa.len() {
            return Err(err(format!(
                "column {name} has {} values for {} of fc_pa",
                values.len(),
                fc_pa.len()
            )));
        }
        if let Some(key) = point_key(name, shear_test).map_err(err)? {
            keyed.push((key, values));
        }
    }
    let points: Vec<Point> = fc_pa
        .iter()
        .enumerate()
        .map(|(i, &fc)| {
            let values = keyed.iter().map(|(k, v)| ((*k).to_owned(), v[i])).collect();
            (values, fc)
        })
        .collect();
    let base = &scene.scene;
    let origin = format!("{f} ({})", scene.origin);
    let text = py.detach(|| {
        if parameters == [FitParameter::ShearLayers] {
            fit_shear_layers(base, &points, weighting).map(|fit| serde_json::to_string(&fit))
        } else {
            fit_parameters(base, &points, &parameters, weighting)
                .map(|fit| serde_json::to_string(&fit))
        }
    });
    text.map_err(|e| scene_error(&origin, e))?
        .map_err(|e| err(e.to_string()))
}
