//! Building the seed table: every node traced by the exact solver, and the CSV it is committed
//! as (`cargo run --release -p cohesion-forces --example young_laplace_seed_table`).

use super::*;
use crate::angle::ContactAngle;
use crate::capillary::Bridge;
use crate::capillary::young_laplace::TracedFamily;
use crate::geometry::Geometry;

/// The node's family traced at unit R₁; `None` where the trace fails or a gap is refused.
fn trace_node(w: f64, log_v: f64, theta_deg: f64) -> Option<Node> {
    let geometry = if w == 0.0 {
        Geometry::sphere_plane(1.0)
    } else {
        Geometry::sphere_sphere(1.0, 1.0 / w)
    }
    .ok()?;
    let volume = 10f64.powf(log_v);
    let theta = ContactAngle::from_degrees(theta_deg).ok()?;
    let bridge = Bridge::new(geometry, volume, theta, 1.0).ok()?;
    let family = TracedFamily::new(&bridge).ok()?;
    let rupture = family.family().rupture_gap();
    let mut node = [0.0; NODE_LEN];
    node[0] = 1.0;
    node[1] = f64::from(u8::from(family.contact_orientation_is_regular()));
    node[2] = f64::from(u8::from(family.family().branch_point.is_none()));
    node[3] = rupture * volume.powf(-1.0 / 3.0);
    for (k, u) in U_NODES.iter().enumerate() {
        let s = if *u == 0.0 {
            family.family().branch_point.unwrap_or(family.family().fold)
        } else {
            family.at_gap((1.0 - u * u) * rupture).ok()??
        };
        let r2 = if w == 0.0 {
            s.second
        } else {
            s.second.sin() / w
        };
        node[STATES + 3 * k] = s.beta1_rad * volume.powf(-0.25);
        node[STATES + 1 + 3 * k] = r2 * volume.powf(-0.25);
        node[STATES + 2 + 3 * k] = s.pressure * volume.sqrt();
    }
    Some(Node(node))
}

impl SeedTable {
    /// Traces every node (about 4 000 families; a few seconds in release).
    pub fn build() -> Self {
        let mut unequal = Vec::with_capacity(W_NODES.len() * LOG_V_COUNT * THETA_COUNT);
        for &w in &W_NODES {
            for i in 0..LOG_V_COUNT {
                for k in 0..THETA_COUNT {
                    let lv = LOG_V_FIRST + LOG_V_STEP * i as f64;
                    let th = THETA_STEP_DEG * k as f64;
                    unequal.push(Slot::parsed(trace_node(w, lv, th).unwrap_or(UNTRACED)));
                }
            }
        }
        let mut equal = Vec::with_capacity(LOG_V_COUNT * THETA_COUNT);
        for i in 0..LOG_V_COUNT {
            for k in 0..THETA_COUNT {
                let lv = LOG_V_FIRST + LOG_V_STEP * i as f64;
                let th = THETA_STEP_DEG * k as f64;
                equal.push(Slot::parsed(trace_node(1.0, lv, th).unwrap_or(UNTRACED)));
            }
        }
        Self { unequal, equal }
    }

    /// The table as CSV text (one node per line: w (1: the equal-sphere slab), log₁₀V, θ, then
    /// the node's values).
    pub fn to_csv(&self) -> String {
        let mut out = String::from(
            "# Seed table of the exact Young-Laplace solver (crates/forces/src/capillary/young_laplace_seeds/).\n\
             # Regenerate: cargo run --release -p cohesion-forces --example young_laplace_seed_table > crates/forces/data/young_laplace_seeds.csv\n\
             # w,log10_v,theta_deg,ok,regular,ruptures_at_fold,hrup_v13,(beta1_v14,r2_v14,p_v12) at u=1,0.9,0.8,0.65,0.5,0.35,0.2,0\n",
        );
        let mut row = |w: f64, i: usize, k: usize, node: &Node| {
            let lv = LOG_V_FIRST + LOG_V_STEP * i as f64;
            let th = THETA_STEP_DEG * k as f64;
            out.push_str(&format!("{w},{lv},{th}"));
            for v in node.0 {
                out.push_str(&format!(",{v:.6e}"));
            }
            out.push('\n');
        };
        for (a, &w) in W_NODES.iter().enumerate() {
            for i in 0..LOG_V_COUNT {
                for k in 0..THETA_COUNT {
                    row(
                        w,
                        i,
                        k,
                        self.unequal[(a * LOG_V_COUNT + i) * THETA_COUNT + k]
                            .get()
                            .unwrap_or(&UNTRACED),
                    );
                }
            }
        }
        for i in 0..LOG_V_COUNT {
            for k in 0..THETA_COUNT {
                row(
                    1.0,
                    i,
                    k,
                    self.equal[i * THETA_COUNT + k].get().unwrap_or(&UNTRACED),
                );
            }
        }
        out
    }

    /// The values of the node at (w, log₁₀V, θ) traced now (what [`Self::build`] stores),
    /// `None` where the family does not trace (stored as a node that is not ok).
    pub fn trace_node_values(w: f64, log_v: f64, theta_deg: f64) -> Option<Vec<f64>> {
        trace_node(w, log_v, theta_deg).map(|n| n.0.to_vec())
    }
}
