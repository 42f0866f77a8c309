//! The sweep plot: f_c and its terms against one key, or one curve per value of the first of
//! two keys.

use crate::error::CliError;
use crate::plot::{AxisSpec, Series, line_plot};
use cohesion_perc::sweep::Grid;

/// The outer-axis values drawn as curves of a two-key sweep plot: all of them up to
/// [`MAX_CURVES`], else that many spread evenly, always with the first and the last.
fn outer_selection(n: usize) -> Vec<usize> {
    if n <= MAX_CURVES {
        return (0..n).collect();
    }
    let mut picked: Vec<usize> = (0..MAX_CURVES)
        .map(|k| ((k * (n - 1)) as f64 / (MAX_CURVES - 1) as f64).round() as usize)
        .collect();
    picked.dedup();
    picked
}

/// The most curves a two-key sweep plot draws (the legend names each; the CSV has all rows).
const MAX_CURVES: usize = 10;

/// The points of a sweep plot: varied values, f_c and its four terms.
pub type PlotPoint = (Vec<f64>, f64, [f64; 4]);

/// Draws f_c (and its terms, for one key) against the last varied key; `log_x[i]` says whether
/// axis i has geometric steps.
pub fn plot_sweep(
    path: &std::path::Path,
    name: &str,
    grid: &Grid,
    log_x: &[bool],
    log_y: bool,
    points: &[PlotPoint],
) -> Result<(), CliError> {
    let is_log = |i: usize| log_x.get(i).copied().unwrap_or(false);
    let y = AxisSpec::si("unconfined yield strength f_c", "Pa", log_y);
    let series = if grid.axes.len() == 1 {
        let labels = ["capillary", "van der Waals", "friction", "viscous"];
        let mut s = vec![Series::line(
            "f_c",
            points.iter().map(|p| (p.0[0], p.1)).collect(),
        )];
        for (j, label) in labels.iter().enumerate() {
            if points.iter().any(|p| p.2[j] != 0.0) {
                s.push(Series::line(
                    *label,
                    points.iter().map(|p| (p.0[0], p.2[j])).collect(),
                ));
            }
        }
        s
    } else {
        let outer = &grid.axes[0];
        outer_selection(outer.values.len())
            .into_iter()
            .map(|i| {
                let v = outer.values[i];
                Series::line(
                    format!("{} = {}", outer.key, crate::plot::ticks::short_number(v)),
                    points
                        .iter()
                        .filter(|p| p.0[0] == v)
                        .map(|p| (p.0[1], p.1))
                        .collect(),
                )
            })
            .collect()
    };
    let x_axis = grid.axes.len() - 1;
    let x = AxisSpec::of_key(&grid.axes[x_axis].key, is_log(x_axis));
    let outer = grid.axes[0].values.len();
    let title = if grid.axes.len() == 2 && outer > MAX_CURVES {
        format!(
            "f_c of {name} ({} of {outer} values of {}, ends included)",
            series.len(),
            grid.axes[0].key
        )
    } else {
        format!("f_c of {name}")
    };
    line_plot(path, &title, &x, &y, &series)
}
