//! The simulated side of `mixture --accuracy`: frictionless jammed packings of a grid of
//! mixtures by `cohesion pack`'s generator, and their contact statistics.

use crate::error::CliError;
use cohesion_packing::contacts::{ContactOptions, contact_statistics};
use cohesion_packing::jamming::mixture_packing::pack_mixture;
use cohesion_packing::mechanics::{BackboneRule, backbone_statistics};
use serde::{Deserialize, Serialize};

/// The largest diameter of every simulated mixture (m); frictionless packings are scale-free.
pub(super) const COARSE_DIAMETER_M: f64 = 100e-6;
/// Size ratios of the binary mixtures at every fines fraction of [`FINES`].
pub(super) const RATIOS: [f64; 4] = [1.5, 2.0, 3.0, 5.0];
/// Fines mass fractions of the binary mixtures.
pub(super) const FINES: [f64; 9] = [0.1, 0.15, 0.2, 0.25, 0.4, 0.5, 0.6, 0.75, 0.9];
/// Binary mixtures of size ratio 10, (ratio, fines): only at 10 % fines. From 25 % fines on,
/// 150 coarse spheres need 50 000 fines or more, and the minimiser (masses ∝ d³, a mass ratio of
/// 1 000) had not jammed 20 000 of them after 15 minutes.
pub(super) const RATIO_10: [(f64, f64); 1] = [(10.0, 0.1)];
/// Three-class mixtures: diameters relative to the coarsest, and mass fractions.
pub(super) const TERNARY: [([f64; 3], [f64; 3]); 3] = [
    ([0.25, 0.5, 1.0], [1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0]),
    ([0.25, 0.5, 1.0], [0.5, 0.3, 0.2]),
    ([0.5, 0.75, 1.0], [0.2, 0.3, 0.5]),
];

/// One simulated packing and its statistics.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub(super) struct Simulation {
    /// (diameter m, mass fraction) of each class, finest first.
    pub(super) classes: Vec<(f64, f64)>,
    pub(super) spheres: usize,
    pub(super) seed: u64,
    /// Spheres of each class.
    pub(super) counts: Vec<usize>,
    pub(super) packing_fraction: f64,
    /// 2C/N, rattlers included.
    pub(super) mean_coordination: f64,
    pub(super) mechanical_coordination: f64,
    /// Z_ij.
    pub(super) partial_coordination: Vec<Vec<f64>>,
    /// f_ij keyed "i-j" (i ≤ j).
    pub(super) contact_fractions: Vec<(String, f64)>,
    /// b_i: the fraction of each class in the backbone (the 4-core of the force-bearing
    /// contacts, [`backbone_statistics`]; the rest rattle and carry no load).
    pub(super) backbone_fractions: Vec<f64>,
    /// Contacts per backbone sphere.
    pub(super) backbone_coordination: f64,
    /// Z_ij^b: backbone class-j neighbours per backbone class-i sphere.
    pub(super) backbone_partial_coordination: Vec<Vec<f64>>,
    /// f_ij of the backbone's (load-bearing) contacts, keyed "i-j" (i ≤ j).
    pub(super) backbone_contact_fractions: Vec<(String, f64)>,
    /// Wall-clock time of the packing (s).
    pub(super) seconds: f64,
}

/// The grid: every binary mixture, then the three-class ones, as (diameter, mass fraction).
pub(super) fn grid() -> Vec<Vec<(f64, f64)>> {
    let mut g = Vec::new();
    let binary = RATIOS
        .iter()
        .flat_map(|&r| FINES.iter().map(move |&x| (r, x)))
        .chain(RATIO_10);
    for (ratio, x) in binary {
        g.push(vec![
            (COARSE_DIAMETER_M / ratio, x),
            (COARSE_DIAMETER_M, 1.0 - x),
        ]);
    }
    for (d, x) in TERNARY {
        g.push((0..3).map(|i| (d[i] * COARSE_DIAMETER_M, x[i])).collect());
    }
    g
}

/// A grid mixture still to pack: its slot in the grid and its (diameter m, mass fraction)
/// classes.
pub(super) type ToPack = (usize, Vec<(f64, f64)>);

/// The grid's simulations in grid order, each taken from `known` where it has that mixture
/// (same classes to 1e-9 relative), and the (slot, classes) of those still to pack. Simulations
/// of `known` that are not in the grid (an older grid's) are kept after the grid's.
pub(super) fn complete(known: Vec<Simulation>) -> (Vec<Option<Simulation>>, Vec<ToPack>) {
    let same = |a: &[(f64, f64)], b: &[(f64, f64)]| {
        a.len() == b.len()
            && a.iter()
                .zip(b)
                .all(|(x, y)| (x.0 - y.0).abs() <= 1e-9 * y.0.abs() && (x.1 - y.1).abs() <= 1e-9)
    };
    let mut known: Vec<Option<Simulation>> = known.into_iter().map(Some).collect();
    let mut slots = Vec::new();
    let mut missing = Vec::new();
    for (k, classes) in grid().into_iter().enumerate() {
        let found = known
            .iter_mut()
            .find(|s| s.as_ref().is_some_and(|s| same(&s.classes, &classes)))
            .and_then(Option::take);
        if found.is_none() {
            missing.push((k, classes));
        }
        slots.push(found);
    }
    slots.extend(known.into_iter().flatten().map(Some));
    (slots, missing)
}

/// Packs one mixture (seed 1) and measures its contacts.
pub(super) fn simulate(classes: &[(f64, f64)], n_max: usize) -> Result<Simulation, CliError> {
    let bad =
        |e: cohesion_packing::PackingError| CliError::Failure(format!("mixture --accuracy: {e}"));
    let started = std::time::Instant::now();
    let (packing, _) = pack_mixture(classes, 1, n_max).map_err(bad)?;
    let spheres = packing.radii.len();
    let seconds = started.elapsed().as_secs_f64();
    let s = contact_statistics(&packing, &ContactOptions::default()).map_err(bad)?;
    let backbone = backbone_statistics(&packing, None, BackboneRule::Frictionless).map_err(bad)?;
    Ok(Simulation {
        classes: classes.to_vec(),
        spheres,
        seed: 1,
        counts: s.classes.iter().map(|c| c.count).collect(),
        packing_fraction: s.packing_fraction,
        mean_coordination: s.mean_coordination,
        mechanical_coordination: s.mechanical_coordination,
        partial_coordination: s.partial_coordination,
        contact_fractions: s.contact_fractions,
        backbone_fractions: backbone.backbone_fractions,
        backbone_coordination: backbone.coordination,
        backbone_partial_coordination: backbone.partial_coordination,
        backbone_contact_fractions: backbone.contact_fractions,
        seconds,
    })
}
