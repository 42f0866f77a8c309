//! The contact network of a quench: backbone, rattlers, coordination.

use super::*;

/// The force-bearing contacts of a state and its backbone.
pub(crate) struct Network {
    /// Overlapping pairs.
    pub(crate) contacts: usize,
    /// Spheres left after removing, repeatedly, those with fewer than 4 contacts.
    pub(crate) backbone: usize,
    /// Contacts among the backbone spheres.
    pub(crate) backbone_contacts: usize,
    /// Mean δ/(r_i + r_j) over the contacts.
    pub(crate) mean_overlap: f64,
    /// Largest δ/(2 min(r_i, r_j)).
    pub(crate) max_overlap: f64,
}

/// Contacts of the final state and the backbone left after removing rattlers.
pub(crate) fn analyse(q: &Quench) -> Network {
    let (pos, radius, l, nb) = (&q.pos, &q.radius, q.box_len, &q.nb);
    let n = pos.len();
    let mut pairs: Vec<(usize, usize)> = Vec::new();
    let (mut overlap_sum, mut overlap_max) = (0.0, 0.0f64);
    for i in 0..n {
        for &j in &nb.list[nb.start[i]..nb.start[i + 1]] {
            let j = j as usize;
            if j <= i {
                continue;
            }
            let sigma = radius[i] + radius[j];
            let d = [
                wrap(pos[j][0] - pos[i][0], l),
                wrap(pos[j][1] - pos[i][1], l),
                wrap(pos[j][2] - pos[i][2], l),
            ];
            let r = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
            if r < sigma {
                pairs.push((i, j));
                overlap_sum += (sigma - r) / sigma;
                overlap_max = overlap_max.max((sigma - r) / (2.0 * radius[i].min(radius[j])));
            }
        }
    }
    let alive = crate::mechanics::backbone(
        n,
        pairs.iter().copied(),
        crate::mechanics::BackboneRule::Frictionless.min_contacts(),
    );
    Network {
        contacts: pairs.len(),
        backbone: alive.iter().filter(|&&a| a).count(),
        backbone_contacts: pairs.iter().filter(|&&(i, j)| alive[i] && alive[j]).count(),
        mean_overlap: if pairs.is_empty() {
            0.0
        } else {
            overlap_sum / pairs.len() as f64
        },
        max_overlap: overlap_max,
    }
}
