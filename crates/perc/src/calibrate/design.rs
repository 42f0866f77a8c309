//! The design matrix of a calibration: at each measured point, the strength the scene predicts
//! per unit of each fitted coefficient (n_l·p = 1, each fitted friction coefficient on its own).

use super::FitParameter;
use crate::error::{PercError, Result};
use crate::plan::evaluate_terms;
use crate::scene::Scene;

/// One measured point: the scene keys it sets and its measured f_c (Pa).
pub type Point = (Vec<(String, f64)>, f64);

/// Rows Xᵢ of the linear model f_c,i = Σⱼ Xᵢⱼβⱼ with β = (n_l·p, n_l·p·µ₁, …): column 0 is
/// f_c at n_l = p = 1 with every fitted friction coefficient 0, column k the extra f_c of
/// µ_k = 1 alone. PERC's terms are linear in n_l·p, and its friction term in n_l·p·µ.
pub(super) fn design(
    base: &Scene,
    points: &[Point],
    parameters: &[FitParameter],
) -> Result<(Vec<Vec<f64>>, Vec<f64>)> {
    let mut rows = Vec::with_capacity(points.len());
    let mut measured = Vec::with_capacity(points.len());
    for (i, (keys, fc)) in points.iter().enumerate() {
        if !(fc.is_finite() && *fc > 0.0) {
            return Err(crate::error::out_of_range(
                &format!("point {}: fc_pa", i + 1),
                *fc,
                "> 0 and finite",
            ));
        }
        let mut scene = base.clone();
        for (k, v) in keys {
            scene.set_number(k, *v)?;
        }
        scene.packing.shear_layers = 1.0;
        scene.packing.rupture_probability = 1.0;
        let frictions: Vec<&FitParameter> = parameters
            .iter()
            .filter(|p| **p != FitParameter::ShearLayers)
            .collect();
        for p in &frictions {
            scene.set_number(p.scene_key(), 0.0)?;
        }
        let unit = strength(&scene, i)?;
        let mut row = vec![unit];
        for p in &frictions {
            let mut s = scene.clone();
            s.set_number(p.scene_key(), 1.0)?;
            row.push(strength(&s, i)? - unit);
        }
        if !(row.iter().sum::<f64>() > 0.0) {
            return Err(PercError::Unsupported {
                model: "fit perc",
                reason: format!(
                    "point {}: the scene predicts no strength at all (f_c = 0); nothing to scale",
                    i + 1
                ),
            });
        }
        rows.push(row);
        measured.push(*fc);
    }
    Ok((rows, measured))
}

fn strength(scene: &Scene, i: usize) -> Result<f64> {
    scene.validate().map_err(|e| PercError::Scene {
        location: format!("point {}: ", i + 1),
        message: e.to_string(),
    })?;
    Ok(evaluate_terms(scene)?.total_pa())
}
