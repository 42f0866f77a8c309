//! What a sweep says beside its rows: ffc and its class per row, and warnings about its axes.

use crate::output::Value;
use cohesion_perc::sweep::Grid;

/// ffc, its class and whether the point is a valid Mohr state (f_c ≤ σ₁), as `strength` gives
/// them.
pub fn flow_values(sigma1_pa: Option<f64>, fc_pa: f64) -> [Value; 3] {
    use cohesion_perc::comparators::jenike;
    use cohesion_perc::plan::model_flowability;
    let Some(s1) = sigma1_pa else {
        return [Value::Missing, Value::Missing, Value::Missing];
    };
    let ffc = jenike::flow_factor(s1, fc_pa);
    [
        ffc.map_or(Value::Missing, Value::Num),
        Value::Str(model_flowability(ffc)),
        Value::Str(ffc.is_none_or(|f| f >= 1.0).to_string()),
    ]
}

/// Warnings on stderr, before the sweep: axis values that look like unit slips, and a varied
/// key that changes nothing in this scene (same terms at both ends of its axis).
pub fn warn_about_axes(scene: &cohesion_perc::scene::Scene, grid: &Grid) {
    use cohesion_perc::plan::evaluate_terms;
    use cohesion_perc::plausibility::scene_warnings;
    let base = scene_warnings(scene);
    for w in &base {
        eprintln!("cohesion: warning: {w}");
    }
    for axis in &grid.axes {
        let (Some(&first), Some(&last)) = (axis.values.first(), axis.values.last()) else {
            continue;
        };
        let at = |v: f64| {
            let mut s = scene.clone();
            s.set_number(&axis.key, v).ok()?;
            Some(s)
        };
        let (Some(a), Some(b)) = (at(first), at(last)) else {
            continue;
        };
        let mut said = std::collections::HashSet::new();
        for s in [&a, &b] {
            for w in scene_warnings(s) {
                if !base.contains(&w) && said.insert(w.clone()) {
                    eprintln!("cohesion: warning: --vary {}: {w}", axis.key);
                }
            }
        }
        if first != last
            && let (Ok(ta), Ok(tb)) = (evaluate_terms(&a), evaluate_terms(&b))
            && ta == tb
        {
            let why = if axis.key.starts_with("environment.") && scene.binder.is_some() {
                "the scene has a binder, whose bridges fill the contacts: humidity and temperature enter no model it uses"
            } else {
                "the key enters no model this scene uses (`cohesion strength` lists the models used and the skipped terms)"
            };
            eprintln!(
                "cohesion: warning: --vary {}: changes nothing in this scene (f_c and its terms are the same at {first} and {last}): {why}",
                axis.key
            );
        }
    }
}
