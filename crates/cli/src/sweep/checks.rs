//! What a sweep says beside its rows: ffc and its class per row, and warnings about its axes.

use crate::output::Value;
use cohesion_perc::sweep::Grid;

/// ffc, its class and whether the point is a valid Mohr state (f_c ≤ σ₁), as `strength` gives
/// them.
pub fn flow_values(sigma1_pa: Option<f64>, fc_pa: f64) -> [Value; 3] {
    let Some(s1) = sigma1_pa else {
        return [Value::Missing, Value::Missing, Value::Missing];
    };
    let (ffc, class, valid) = cohesion_perc::sweep::flow_state(s1, fc_pa);
    [
        ffc.map_or(Value::Missing, Value::Num),
        Value::Str(class),
        Value::Str(valid.to_string()),
    ]
}

/// Warnings on stderr, before the sweep ([`cohesion_perc::sweep::axis_warnings`]).
pub fn warn_about_axes(scene: &cohesion_perc::scene::Scene, grid: &Grid) {
    for w in cohesion_perc::sweep::axis_warnings(scene, grid) {
        eprintln!("cohesion: warning: {w}");
    }
}
