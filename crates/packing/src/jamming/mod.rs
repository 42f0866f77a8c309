//! Random jammed packings of frictionless spheres in a periodic cube.
//!
//! # Formula
//! Soft spheres with the harmonic pair energy U_ij = ½ k_ij δ_ij², δ_ij = r_i + r_j − |x_i − x_j|
//! for δ_ij > 0 (minimum image), with k_ij ∝ r_i + r_j so that a given pressure gives the same
//! relative overlap δ/(r_i + r_j) whatever the size. The generator minimises the enthalpy
//!
//! H(x, L) = Σ_{i<j} U_ij + P_t L³
//!
//! over the centres and the box edge L at a small target pressure P_t (dimensionless
//! p = P_t d_min / k), starting from uniformly random centres (an infinite-temperature quench).
//! The internal pressure is the virial P = (1/3V) Σ_{i<j} f_ij |x_i − x_j|; ∂H/∂ln L = −3V(P − P_t).
//! The minimiser is FIRE 2.0 (inertial descent with velocity mixing, adaptive time step and the
//! half-step correction), on the centres and on ln L together. It stops when every particle's net
//! force is below `force_tolerance` × the mean contact force and |P − P_t| < `pressure_tolerance`
//! × P_t. The target is approached through pressure decades from p = 10⁻² (jamming hard first is
//! fast, and each later stage starts from a jammed state). At p → 0 this is the jamming point: frictionless monosize spheres jam at φ_J ≈ 0.64 and
//! the backbone (the particles left after removing, repeatedly, those with fewer than 4 contacts:
//! the rattlers) is isostatic, Z = 6 up to Z − 6 ∝ √p and finite-size terms of order 1/N.
//!
//! Neighbours: Verlet lists with a skin, built on a cell grid where each pair is found from its
//! larger sphere (so size ratios of 10:1 cost no more than the small spheres' own cells),
//! rebuilt when displacements or the box change could let an unlisted pair touch; the spheres are
//! renumbered in cell order at each rebuild (and put back in their original order at the end).
//! Forces are gathered per sphere from full lists in a fixed order, in parallel (rayon) over fixed
//! chunks of spheres whose partial sums are added in chunk order, so the result depends on the seed
//! only, not on the thread count.
//!
//! # References
//! C. S. O'Hern, L. E. Silbert, A. J. Liu, S. R. Nagel, Phys. Rev. E 68 (2003) 011306 (jamming of
//! soft frictionless spheres, φ_J and Z_c = 2d); E. Bitzek et al., Phys. Rev. Lett. 97 (2006)
//! 170201 (FIRE); J. Guénolé et al., Comput. Mater. Sci. 175 (2020) 109584 (FIRE 2.0);
//! C. P. Goodrich, A. J. Liu, S. R. Nagel, Phys. Rev. E 90 (2014) 022138 (enthalpy minimisation
//! at fixed pressure, finite-size isostaticity).

mod fire;
pub mod mixture_packing;
mod neighbours;
mod network;
mod options;
mod pair_forces;
mod random;

pub use fire::{FireParameters, Relaxation};
pub use options::{JammingOptions, JammingProgress, JammingReport};

use crate::periodic::{into_box, near_image as wrap};
use fire::*;
use neighbours::*;
use network::*;
use pair_forces::*;
use random::*;

use crate::PackingError;
use crate::io::Packing;
use rayon::prelude::*;

/// Generates a random jammed packing of frictionless spheres in a periodic cube.
///
/// Returns the packing (centres wrapped into the box, radii in metres) and what was reached;
/// `progress` is called every 500 iterations. Errors name the parameter; a run that does not meet
/// the tolerances within `max_iterations` returns its state with `converged = false`.
///
/// # Formula
/// Minimises H = Σ ½ k_ij δ_ij² + P_t V with FIRE 2.0 over centres and ln L (see the module
/// documentation); at convergence max_i |F_i| ≤ tol_F · ⟨f⟩ and |P − P_t| ≤ tol_P · P_t.
///
/// # References
/// O'Hern et al., Phys. Rev. E 68 (2003) 011306; Guénolé et al., Comput. Mater. Sci. 175
/// (2020) 109584.
///
/// ```
/// use cohesion_packing::jamming::{JammingOptions, generate_jammed_packing};
/// let (packing, report) =
///     generate_jammed_packing(&JammingOptions::monosize(64, 1e-4, 3), &mut |_| {}).unwrap();
/// assert_eq!(packing.centres.len(), 64);
/// assert!(report.converged);
/// assert!((0.55..0.70).contains(&report.packing_fraction));
/// ```
pub fn generate_jammed_packing(
    options: &JammingOptions,
    progress: &mut dyn FnMut(JammingProgress),
) -> Result<(Packing, JammingReport), PackingError> {
    options.validate()?;
    let n = options.count;
    let (mut quench, d_min_m, volume_spheres) = initial_state(options)?;
    let stages = pressure_stages(options.target_pressure);
    let last = stages.len() - 1;
    let mut converged = false;
    for (k, &p_stage) in stages.iter().enumerate() {
        let (ftol, ptol) = if k == last {
            (options.force_tolerance, options.pressure_tolerance)
        } else {
            (
                1e-2f64.max(options.force_tolerance),
                1e-2f64.max(options.pressure_tolerance),
            )
        };
        let outcome = quench.relax(
            &options.fire,
            p_stage,
            ftol,
            ptol,
            options.max_iterations,
            progress,
        )?;
        converged = outcome == Relaxation::Converged;
        if !converged {
            break;
        }
    }
    quench.refresh()?;
    let l = quench.box_len;
    let report = report_of(&quench, volume_spheres, converged);
    // Back to the generation order (classes in the order given), in metres.
    let scale = d_min_m;
    let mut centres = vec![[0.0; 3]; n];
    let mut radii = vec![0.0; n];
    for (k, &i) in quench.id.iter().enumerate() {
        centres[i] = quench.pos[k].map(|x| (x * scale).clamp(0.0, l * scale));
        radii[i] = quench.radius[k] * scale;
    }
    let packing = Packing {
        box_min: [0.0; 3],
        box_max: [l * scale; 3],
        periodic: [true; 3],
        centres,
        radii,
        lines: (1..=n).collect(),
    };
    let report = JammingReport {
        stress: crate::mechanics::virial_stress(&packing)?,
        ..report
    };
    Ok((packing, report))
}

/// The random start: radii of the classes in reduced units (smallest diameter 1), centres
/// uniform in a box at the initial packing fraction; with the smallest diameter (m) and the
/// spheres' volume (reduced).
fn initial_state(options: &JammingOptions) -> Result<(Quench, f64, f64), PackingError> {
    let n = options.count;
    let d_min_m = options
        .classes
        .iter()
        .filter(|c| c.1 > 0.0)
        .map(|c| c.0)
        .fold(f64::INFINITY, f64::min);
    let counts = class_counts(n, &options.classes.iter().map(|c| c.1).collect::<Vec<_>>());
    // Reduced units: smallest diameter 1, k_ij = σ_ij, masses ∝ d³.
    let mut radius: Vec<f64> = Vec::with_capacity(n);
    for (c, &k) in options.classes.iter().zip(&counts) {
        radius.extend(std::iter::repeat_n(0.5 * c.0 / d_min_m, k));
    }
    let volume_spheres: f64 = radius
        .iter()
        .map(|r| 4.0 / 3.0 * std::f64::consts::PI * r.powi(3))
        .sum();
    let l = (volume_spheres / options.initial_packing_fraction).cbrt();
    let mut rng = SplitMix(options.seed ^ 0x5DEE_CE66_D1CE_4E5B);
    let pos: Vec<[f64; 3]> = (0..n)
        .map(|_| {
            let x = rng.next_f64();
            let y = rng.next_f64();
            let z = rng.next_f64();
            [x * l, y * l, z * l]
        })
        .collect();
    let quench = Quench::new(pos, radius, l, volume_spheres)?;
    Ok((quench, d_min_m, volume_spheres))
}

/// Pressure schedule: jam at a high pressure first (fast: the spheres are pushed together
/// hard), then decompress by decades to the target, each stage starting from a jammed state.
fn pressure_stages(target: f64) -> Vec<f64> {
    let mut stages = Vec::new();
    let mut p = 1e-2f64;
    while p > target * 1.0001 {
        stages.push(p);
        p /= 10.0;
    }
    stages.push(target);
    stages
}

/// The report of the final state (before the stress, which is measured on the packing).
fn report_of(quench: &Quench, volume_spheres: f64, converged: bool) -> JammingReport {
    let n = quench.pos.len();
    let l = quench.box_len;
    let net = analyse(quench);
    let backbone = net.backbone as f64;
    JammingReport {
        packing_fraction: volume_spheres / (l * l * l),
        contacts: net.contacts,
        mean_coordination: 2.0 * net.contacts as f64 / n as f64,
        rattler_fraction: (n - net.backbone) as f64 / n as f64,
        backbone_coordination: if net.backbone > 0 {
            2.0 * net.backbone_contacts as f64 / backbone
        } else {
            0.0
        },
        isostatic_coordination: if net.backbone > 0 {
            6.0 - 4.0 / backbone
        } else {
            0.0
        },
        mean_relative_overlap: net.mean_overlap,
        max_relative_overlap: net.max_overlap,
        pressure: quench.pressure,
        residual_force: quench.residual,
        iterations: quench.iterations,
        neighbour_rebuilds: quench.rebuilds,
        converged,
        stress: crate::mechanics::VirialStress::default(),
    }
}

/// Sphere indices sorted by cell (cells of about one smallest diameter, row-major), ties by index.
fn cell_order(pos: &[[f64; 3]], l: f64) -> Vec<usize> {
    let cells = (l.floor() as usize).clamp(1, 1 << 10);
    let index = |x: f64| (((x / l) * cells as f64) as usize).min(cells - 1);
    let mut keyed: Vec<(usize, usize)> = pos
        .iter()
        .enumerate()
        .map(|(i, p)| ((index(p[0]) * cells + index(p[1])) * cells + index(p[2]), i))
        .collect();
    keyed.sort_unstable();
    keyed.into_iter().map(|(_, i)| i).collect()
}

/// `v` reordered: element k of the result is `v[order[k]]`.
fn permuted<T: Copy>(v: &[T], order: &[usize]) -> Vec<T> {
    order.iter().map(|&i| v[i]).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn class_counts_add_up() {
        assert_eq!(class_counts(10, &[0.5, 0.5]), vec![5, 5]);
        assert_eq!(class_counts(10, &[1.0, 1.0, 1.0]).iter().sum::<usize>(), 10);
        assert_eq!(class_counts(7, &[0.0, 1.0]), vec![0, 7]);
    }
}
