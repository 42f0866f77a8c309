//! The accuracy report as data: [`Measured`] serializes as `cohesion accuracy --format json`
//! gives it (the grid, the rows, the times per evaluation, the failed exact families), so every
//! front end writes the same report.

use super::Measured;
use crate::capillary::accuracy::GAP_FRACTIONS;
use crate::capillary::model::CapillaryModelKind;
use serde::Serialize;
use serde::ser::{SerializeSeq, SerializeStruct, Serializer};

#[derive(Serialize)]
struct Grid {
    families: usize,
    exact_failures: usize,
    points_per_family: usize,
}

#[derive(Serialize)]
struct RowOut<'a> {
    model: &'a str,
    reference: &'a str,
    regime: &'a str,
    points: usize,
    refused: usize,
    median_relative_error: f64,
    max_relative_error: f64,
}

#[derive(Serialize)]
struct Time<'a> {
    model: &'a str,
    ns: f64,
}

#[derive(Serialize)]
struct FailureOut<'a> {
    geometry: &'a str,
    family: String,
    theta_deg: f64,
    error: &'a str,
}

/// The rows, in order.
struct Rows<'a>(&'a Measured);

impl Serialize for Rows<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut seq = s.serialize_seq(Some(self.0.rows.len()))?;
        for r in &self.0.rows {
            seq.serialize_element(&RowOut {
                model: r.model,
                reference: r.reference,
                regime: &r.regime,
                points: r.answered,
                refused: r.refused,
                median_relative_error: r.median,
                max_relative_error: r.max,
            })?;
        }
        seq.end()
    }
}

/// Every model's time, the two exact solvers last.
struct Times<'a>(&'a Measured);

impl Serialize for Times<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let m = self.0;
        let mut seq = s.serialize_seq(Some(m.times.len() + 2))?;
        for (model, ns, _) in &m.times {
            seq.serialize_element(&Time {
                model: model.name(),
                ns: *ns,
            })?;
        }
        for (model, ns) in [
            (CapillaryModelKind::YoungLaplace, m.exact_ns),
            (
                CapillaryModelKind::YoungLaplaceConstantPressure,
                m.exact_cp_ns,
            ),
        ] {
            seq.serialize_element(&Time {
                model: model.name(),
                ns,
            })?;
        }
        seq.end()
    }
}

/// The families whose exact solution failed.
struct Failures<'a>(&'a Measured);

impl Serialize for Failures<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut seq = s.serialize_seq(Some(self.0.failed.len()))?;
        for (f, error) in &self.0.failed {
            seq.serialize_element(&FailureOut {
                geometry: f.geometry,
                family: format!("{} ({})", f.parameter, f.solver),
                theta_deg: f.theta_deg,
                error,
            })?;
        }
        seq.end()
    }
}

impl Serialize for Measured {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_struct("AccuracyReport", 4)?;
        m.serialize_field(
            "grid",
            &Grid {
                families: self.families,
                exact_failures: self.failed.len(),
                points_per_family: GAP_FRACTIONS.len(),
            },
        )?;
        m.serialize_field("rows", &Rows(self))?;
        m.serialize_field("time_per_evaluation_ns", &Times(self))?;
        m.serialize_field("exact_failures", &Failures(self))?;
        m.end()
    }
}
