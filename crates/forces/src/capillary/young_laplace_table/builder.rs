//! Building the table: every node's family traced by the exact solver
//! (`cargo run --release -p cohesion-forces --example young_laplace_table`).

use super::coords::{AngleMap, ForceMap, GapMap};
use super::grid::{CURVE_LEN, NodeValues, PER_U, THETA_AXIS, U_AXIS, W_AXIS, X_AXIS};
use crate::angle::ContactAngle;
use crate::capillary::Bridge;
use crate::capillary::young_laplace::TracedFamily;
use crate::geometry::Geometry;

/// The bridge of node (w, x, θ) at unit R₁ and unit surface tension.
pub fn node_bridge(iw: usize, ix: usize, it: usize) -> Option<Bridge> {
    node_bridge_at_sigma(iw, ix, THETA_AXIS.node(it))
}

/// The bridge of nodes iw, ix of the ω and x axes and angle coordinate σ, at unit R₁ and unit
/// surface tension (the curves' nodes and the denser rupture gaps' share it).
pub fn node_bridge_at_sigma(iw: usize, ix: usize, sigma: f64) -> Option<Bridge> {
    let omega = W_AXIS.node(iw);
    let geometry = if iw == W_AXIS.count - 1 {
        Geometry::sphere_plane(1.0)
    } else if iw == 0 {
        Geometry::sphere_sphere(1.0, 1.0)
    } else {
        Geometry::sphere_sphere(1.0, 1.0 / (1.0 - omega.powi(3)))
    }
    .ok()?;
    let volume = 10f64.powf(X_AXIS.node(ix));
    let theta = ContactAngle::from_radians(AngleMap::new(volume).theta_rad(sigma)).ok()?;
    Bridge::new(geometry, volume, theta, 1.0).ok()
}

/// The node's family traced by the solver; `None` where the trace or a gap on it fails.
pub fn trace_node(iw: usize, ix: usize, it: usize) -> Option<NodeValues> {
    let bridge = node_bridge(iw, ix, it)?;
    let volume = bridge.volume_m3();
    let family = TracedFamily::new(&bridge).ok()?;
    let rupture = family.family().rupture_gap();
    let gaps = GapMap::new(volume);
    let forces = ForceMap::new(volume);
    let mut curve = vec![0.0; CURVE_LEN];
    for k in 0..U_AXIS.count {
        let g = gaps.gap_fraction(U_AXIS.node(k));
        let state = if k == 0 {
            family.family().branch_point.unwrap_or(family.family().fold)
        } else if k == U_AXIS.count - 1 {
            family.family().contact
        } else {
            family.at_gap(g * rupture).ok()??
        };
        curve[PER_U * k] = forces.coordinate(state.first_integral);
        curve[PER_U * k + 1] = state.beta1_rad * volume.powf(-0.25);
    }
    curve.iter().all(|v| v.is_finite()).then_some(NodeValues {
        rupture_v13: rupture * volume.powf(-1.0 / 3.0),
        ruptures_at_fold: family.family().branch_point.is_none(),
        curve,
    })
}

/// (w, x, θ) indices of flat node k.
pub fn node_of(k: usize) -> (usize, usize, usize) {
    let it = k % THETA_AXIS.count;
    let ix = (k / THETA_AXIS.count) % X_AXIS.count;
    (k / (THETA_AXIS.count * X_AXIS.count), ix, it)
}

/// Every node `0 … count − 1` traced by `trace` on every core (the result does not depend on
/// the thread count), with the flat indices of the nodes that did not trace and the seconds it
/// took: what both table-writing examples do.
pub fn trace_all<T: Send>(
    count: usize,
    trace: impl Fn(usize) -> Option<T> + Sync,
) -> (Vec<Option<T>>, Vec<usize>, f64) {
    use rayon::prelude::*;
    let start = std::time::Instant::now();
    let nodes: Vec<Option<T>> = (0..count).into_par_iter().map(&trace).collect();
    let failed = (0..count).filter(|k| nodes[*k].is_none()).collect();
    (nodes, failed, start.elapsed().as_secs_f64())
}

/// Writes `bytes` to `path` through `path.partial` and a rename, so that no partly written
/// table is ever left under the committed name.
///
/// # Errors
/// The I/O error of the write or the rename.
pub fn write_whole(path: &str, bytes: &[u8]) -> std::io::Result<()> {
    let tmp = format!("{path}.partial");
    std::fs::write(&tmp, bytes).and_then(|()| std::fs::rename(&tmp, path))
}
