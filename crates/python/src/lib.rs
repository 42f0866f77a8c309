//! `cohesion._cohesion`: the extension module of the Python package `cohesion`
//! (`python/cohesion`). It calls the library crates exactly as the command line does, so a
//! Python result and a CLI result for the same inputs are the same bits; the Python layer
//! broadcasts arrays, turns reports into dicts and says the warnings.
//!
//! - [`batch`]: broadcast columns, ordered parallel evaluation, element-naming errors;
//! - [`forces`]: the capillary, van der Waals and viscous laws over arrays;
//! - [`scene`]: scenes, their strength report and sweeps;
//! - [`packing`]: jammed packings, contact statistics, dumps and mixtures;
//! - [`analysis`]: shear-cell analysis and calibration.

mod analysis;
mod batch;
mod forces;
mod packing;
mod scene;

use pyo3::prelude::*;

/// The module's functions (the Python layer wraps each one).
#[pymodule]
fn _cohesion(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(forces::capillary_batch, m)?)?;
    m.add_function(wrap_pyfunction!(forces::vdw_batch, m)?)?;
    m.add_function(wrap_pyfunction!(forces::viscous_batch, m)?)?;
    m.add_function(wrap_pyfunction!(forces::accuracy_json, m)?)?;
    m.add_class::<scene::PyScene>()?;
    m.add_function(wrap_pyfunction!(scene::strength_json, m)?)?;
    m.add_function(wrap_pyfunction!(scene::sweep_batch, m)?)?;
    m.add_function(wrap_pyfunction!(packing::pack_batch, m)?)?;
    m.add_function(wrap_pyfunction!(packing::contacts_json, m)?)?;
    m.add_function(wrap_pyfunction!(packing::read_dump_frames, m)?)?;
    m.add_function(wrap_pyfunction!(packing::mixture_json, m)?)?;
    m.add_function(wrap_pyfunction!(analysis::shear_test_json, m)?)?;
    m.add_function(wrap_pyfunction!(analysis::fit_perc_json, m)?)?;
    Ok(())
}
