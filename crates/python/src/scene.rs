//! `Scene`, `strength` and `sweep`: the scene file as an object, its strength report (the
//! command line's JSON, field for field) and f_c over a grid of keys (the rows of
//! `cohesion sweep`, in its grid order).

use crate::batch::array;
use cohesion_perc::PercError;
use cohesion_perc::plan::evaluate_scene;
use cohesion_perc::scene::{DEFAULT_SCENE_TOML, Scene};
use cohesion_perc::sweep::{Axis, Grid, axis_warnings, evaluate_points, flow_state};
use pyo3::exceptions::{PyOSError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The key of σ₁: a sweep gives ffc when it is known (the scene's or a varied one).
const SIGMA1_KEY: &str = "stress.major_principal_stress_pa";
/// Grid points evaluated together (as `cohesion sweep` does).
const SWEEP_CHUNK: usize = 1 << 15;

/// A perc error as a `ValueError` prefixed with where the scene came from.
pub fn scene_error(origin: &str, e: PercError) -> PyErr {
    PyValueError::new_err(format!("{origin}: {}", e.to_string().replace('\n', " ")))
}

/// `text` without its "line N: " locations.
fn without_line_numbers(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(at) = rest.find("line ") {
        let after = &rest[at + 5..];
        let digits = after.chars().take_while(char::is_ascii_digit).count();
        if digits > 0 && after[digits..].starts_with(": ") {
            out.push_str(&rest[..at]);
            rest = &after[digits + 2..];
        } else {
            out.push_str(&rest[..at + 5]);
            rest = after;
        }
    }
    out.push_str(rest);
    out
}

/// A validated scene (`cohesion strength SCENE.toml`'s input).
#[pyclass(name = "Scene", module = "cohesion._cohesion", from_py_object)]
#[derive(Debug, Clone)]
pub struct PyScene {
    /// The scene.
    pub scene: Scene,
    /// Where it came from, for messages.
    pub origin: String,
}

#[pymethods]
impl PyScene {
    /// The scene of TOML `text`; files it names are read relative to `base_dir` (default: the
    /// working directory).
    #[staticmethod]
    #[pyo3(signature = (text, base_dir=None, origin=None))]
    fn from_toml_text(
        text: &str,
        base_dir: Option<&str>,
        origin: Option<String>,
    ) -> PyResult<Self> {
        let origin = origin.unwrap_or_else(|| "scene".into());
        let mut scene = Scene::from_toml_str(text).map_err(|e| scene_error(&origin, e))?;
        scene
            .load_referenced_files(base_dir.map(std::path::Path::new))
            .map_err(|e| scene_error(&origin, e))?;
        Ok(Self { scene, origin })
    }

    /// The scene of JSON `text` (the Python layer's `from_dict`): the same keys and checks as
    /// a TOML file.
    #[staticmethod]
    #[pyo3(signature = (text, base_dir=None))]
    fn from_json_text(text: &str, base_dir: Option<&str>) -> PyResult<Self> {
        let origin = "scene dict";
        let value: serde_json::Value = serde_json::from_str(text)
            .map_err(|e| PyValueError::new_err(format!("{origin}: {e}")))?;
        let toml_text = toml::to_string(&value)
            .map_err(|e| PyValueError::new_err(format!("{origin}: not a scene table: {e}")))?;
        // The line numbers of a TOML error are those of the text made from the dict: not said.
        Self::from_toml_text(&toml_text, base_dir, Some(origin.into())).map_err(|e| {
            let text = e.to_string();
            let text = text.trim_start_matches("ValueError: ");
            PyValueError::new_err(without_line_numbers(text))
        })
    }

    /// The scene of file `path` (files it names are read from its directory).
    #[staticmethod]
    fn from_toml_file(path: &str) -> PyResult<Self> {
        let p = std::path::Path::new(path);
        let text = std::fs::read_to_string(p)
            .map_err(|e| PyOSError::new_err(format!("scene file {path}: {e}")))?;
        let base = p.parent().and_then(|d| d.to_str());
        Self::from_toml_text(&text, base, Some(path.to_owned()))
    }

    /// The embedded default scene (50 µm glass beads, 1 wt% mineral oil).
    #[staticmethod]
    fn default() -> PyResult<Self> {
        Self::from_toml_text(DEFAULT_SCENE_TOML, None, Some("default scene".into()))
    }

    /// The scene as TOML (every key it holds; `from_toml` reads it back to the same scene).
    fn to_toml(&self) -> PyResult<String> {
        self.scene
            .to_toml()
            .map_err(|e| scene_error(&self.origin, e))
    }

    /// The scene as JSON text (the Python layer's `to_dict`).
    fn to_json(&self) -> PyResult<String> {
        let text = self.to_toml()?;
        let value: serde_json::Value = toml::from_str(&text)
            .map_err(|e| PyValueError::new_err(format!("{}: {e}", self.origin)))?;
        Ok(value.to_string())
    }

    /// A copy with the numeric key `key` (dotted, as `--vary` takes it) set to `value`,
    /// validated.
    fn with_number(&self, key: &str, value: f64) -> PyResult<Self> {
        let mut out = self.clone();
        out.scene
            .set_number(key, value)
            .and_then(|()| out.scene.validate())
            .map_err(|e| scene_error(&self.origin, e))?;
        Ok(out)
    }

    fn __eq__(&self, other: &Self) -> bool {
        self.scene == other.scene
    }

    fn __repr__(&self) -> String {
        format!("Scene(<{}>)", self.origin)
    }
}

/// The strength report of a scene as JSON text: `cohesion strength --format json`'s.
#[pyfunction]
pub fn strength_json(py: Python<'_>, scene: &PyScene) -> PyResult<String> {
    let report = py
        .detach(|| evaluate_scene(&scene.scene))
        .map_err(|e| scene_error(&scene.origin, e))?;
    serde_json::to_string(&report).map_err(|e| PyValueError::new_err(format!("report: {e}")))
}

/// The rows of a sweep over `keys` (each with its values), in grid order (the last key varies
/// fastest), as columns.
#[pyfunction]
pub fn sweep_batch<'py>(
    py: Python<'py>,
    scene: &PyScene,
    keys: Vec<String>,
    values: Vec<Vec<f64>>,
) -> PyResult<Bound<'py, PyDict>> {
    let axes: Vec<Axis> = keys
        .iter()
        .zip(values)
        .map(|(key, values)| Axis {
            key: key.clone(),
            values,
        })
        .collect();
    if let Some(a) = axes.iter().find(|a| a.values.is_empty()) {
        return Err(PyValueError::new_err(format!(
            "sweep: {} has no values",
            a.key
        )));
    }
    let grid = Grid::new(axes).map_err(|e| scene_error(&scene.origin, e))?;
    let base = &scene.scene;
    let (rows, warnings) = py
        .detach(|| {
            let warnings = axis_warnings(base, &grid);
            let mut rows = Vec::with_capacity(grid.len());
            let mut from = 0;
            while from < grid.len() {
                let to = (from + SWEEP_CHUNK).min(grid.len());
                let indices: Vec<usize> = (from..to).collect();
                rows.extend(evaluate_points(base, &grid, &indices)?);
                from = to;
            }
            Ok::<_, PercError>((rows, warnings))
        })
        .map_err(|e| scene_error(&scene.origin, e))?;
    let out = PyDict::new(py);
    for (k, axis) in grid.axes.iter().enumerate() {
        out.set_item(
            &axis.key,
            array(py, rows.iter().map(|r| r.values[k]).collect()),
        )?;
    }
    let term = |f: fn(&cohesion_perc::extended::StrengthTerms) -> f64| {
        rows.iter().map(|r| f(&r.terms)).collect::<Vec<f64>>()
    };
    out.set_item("fc_pa", array(py, term(|t| t.total_pa())))?;
    out.set_item("capillary_pa", array(py, term(|t| t.capillary_pa)))?;
    out.set_item("van_der_waals_pa", array(py, term(|t| t.van_der_waals_pa)))?;
    out.set_item("friction_pa", array(py, term(|t| t.friction_pa)))?;
    out.set_item("viscous_pa", array(py, term(|t| t.viscous_pa)))?;
    let sigma1_axis = grid.axes.iter().position(|a| a.key == SIGMA1_KEY);
    let base_sigma1 = base.stress.major_principal_stress_pa;
    if sigma1_axis.is_some() || base_sigma1.is_some() {
        let states: Vec<(Option<f64>, String, bool)> = rows
            .iter()
            .map(|r| {
                let s1 = sigma1_axis.map_or(base_sigma1.unwrap_or(f64::NAN), |i| r.values[i]);
                flow_state(s1, r.terms.total_pa())
            })
            .collect();
        out.set_item(
            "ffc",
            array(py, states.iter().map(|s| s.0.unwrap_or(f64::NAN)).collect()),
        )?;
        out.set_item(
            "flowability",
            states.iter().map(|s| s.1.clone()).collect::<Vec<String>>(),
        )?;
        out.set_item("valid", states.iter().map(|s| s.2).collect::<Vec<bool>>())?;
    }
    out.set_item("warnings", warnings)?;
    Ok(out)
}
