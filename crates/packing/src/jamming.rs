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

use crate::PackingError;
use crate::io::Packing;
use rayon::prelude::*;

/// Options of the jamming generator.
#[derive(Debug, Clone, PartialEq)]
pub struct JammingOptions {
    /// Number of spheres.
    pub count: usize,
    /// Random seed: the same seed gives the same packing.
    pub seed: u64,
    /// Size classes: (diameter m, number fraction); fractions are normalised.
    pub classes: Vec<(f64, f64)>,
    /// Target pressure p = P d_min / k (dimensionless; mean relative overlap ≈ 0.8 p).
    pub target_pressure: f64,
    /// Largest net force on any particle, as a fraction of the mean contact force, at the end.
    pub force_tolerance: f64,
    /// Largest relative deviation of the pressure from the target at the end.
    pub pressure_tolerance: f64,
    /// Packing fraction of the random start.
    pub initial_packing_fraction: f64,
    /// FIRE iterations allowed.
    pub max_iterations: usize,
}

impl JammingOptions {
    /// Defaults for `count` spheres of the given classes.
    pub fn new(count: usize, seed: u64, classes: Vec<(f64, f64)>) -> Self {
        Self {
            count,
            seed,
            classes,
            target_pressure: 1e-4,
            force_tolerance: 1e-2,
            pressure_tolerance: 1e-3,
            initial_packing_fraction: 0.6,
            max_iterations: 2_000_000,
        }
    }

    /// Defaults for `count` monosize spheres of diameter `diameter_m`.
    pub fn monosize(count: usize, diameter_m: f64, seed: u64) -> Self {
        Self::new(count, seed, vec![(diameter_m, 1.0)])
    }

    /// Checks every option (counts, classes, pressure, tolerances).
    ///
    /// # Errors
    /// The first option out of its range, named.
    pub fn validate(&self) -> Result<(), PackingError> {
        if !(2..=5_000_000).contains(&self.count) {
            return Err(PackingError::OutOfRange {
                parameter: "n (number of spheres)",
                value: self.count as f64,
                valid: "an integer in [2, 5e6]",
            });
        }
        crate::psd::check_classes(&self.classes, "classes (number fractions)")?;
        let (lo, hi) = self
            .classes
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(lo, hi), c| {
                (lo.min(c.0), hi.max(c.0))
            });
        if hi / lo > 20.0 + 1e-12 {
            return Err(PackingError::OutOfRange {
                parameter: "size ratio (largest/smallest diameter)",
                value: hi / lo,
                valid: "<= 20",
            });
        }
        let checks: [(&'static str, f64, f64, f64, &'static str); 4] = [
            (
                "target pressure",
                self.target_pressure,
                1e-9,
                1e-2,
                "in [1e-9, 1e-2]",
            ),
            (
                "force tolerance",
                self.force_tolerance,
                1e-9,
                0.1,
                "in [1e-9, 0.1]",
            ),
            (
                "pressure tolerance",
                self.pressure_tolerance,
                1e-9,
                0.1,
                "in [1e-9, 0.1]",
            ),
            (
                "initial packing fraction",
                self.initial_packing_fraction,
                0.05,
                0.9,
                "in [0.05, 0.9]",
            ),
        ];
        for (parameter, value, lo, hi, valid) in checks {
            if !(value.is_finite() && (lo..=hi).contains(&value)) {
                return Err(PackingError::OutOfRange {
                    parameter,
                    value,
                    valid,
                });
            }
        }
        if self.max_iterations == 0 {
            return Err(PackingError::OutOfRange {
                parameter: "max iterations",
                value: 0.0,
                valid: ">= 1",
            });
        }
        Ok(())
    }
}

/// What the generator reached.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct JammingReport {
    /// Σ sphere volumes / box volume.
    pub packing_fraction: f64,
    /// Overlapping pairs (force-bearing contacts).
    pub contacts: usize,
    /// 2C/N over all spheres.
    pub mean_coordination: f64,
    /// Spheres removed as rattlers (fewer than 4 contacts, repeatedly), as a fraction of all.
    pub rattler_fraction: f64,
    /// Mean coordination of the backbone (rattlers removed): 6 at isostaticity.
    pub backbone_coordination: f64,
    /// Isostatic count for this backbone, 6 − 4/N_backbone (periodic box, N_b − 1 free bodies in
    /// 3D plus one pressure constraint).
    pub isostatic_coordination: f64,
    /// Mean overlap δ/(r_i + r_j) of the contacts.
    pub mean_relative_overlap: f64,
    /// Largest overlap δ/(2 min(r_i, r_j)).
    pub max_relative_overlap: f64,
    /// Final dimensionless pressure P d_min / k.
    pub pressure: f64,
    /// Largest net force on a particle / mean contact force.
    pub residual_force: f64,
    /// FIRE iterations.
    pub iterations: usize,
    /// Neighbour-list rebuilds.
    pub neighbour_rebuilds: usize,
    /// Whether the tolerances were met.
    pub converged: bool,
}

/// Progress of a running generation (sent every 500 iterations).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JammingProgress {
    /// Iterations so far.
    pub iteration: usize,
    /// Current packing fraction.
    pub packing_fraction: f64,
    /// Current pressure / target pressure.
    pub pressure_ratio: f64,
    /// Largest net force / mean contact force (∞ before contacts form).
    pub residual_force: f64,
}

/// splitmix64: seedable and portable.
struct SplitMix(u64);

impl SplitMix {
    fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Number of spheres per class: largest remainders of `count` × fraction.
fn class_counts(count: usize, fractions: &[f64]) -> Vec<usize> {
    let total: f64 = fractions.iter().sum();
    let exact: Vec<f64> = fractions.iter().map(|x| x / total * count as f64).collect();
    let mut counts: Vec<usize> = exact.iter().map(|e| e.floor() as usize).collect();
    let mut left = count - counts.iter().sum::<usize>();
    let mut order: Vec<usize> = (0..fractions.len()).collect();
    order.sort_by(|&a, &b| {
        let (ra, rb) = (exact[a] - exact[a].floor(), exact[b] - exact[b].floor());
        rb.total_cmp(&ra).then(a.cmp(&b))
    });
    for &k in order.iter().cycle() {
        if left == 0 {
            break;
        }
        counts[k] += 1;
        left -= 1;
    }
    counts
}

/// Minimum image of a separation |d| < l on a cube of edge `l` (centres are kept in [0, l)).
#[inline]
fn wrap(d: f64, l: f64) -> f64 {
    if d > 0.5 * l {
        d - l
    } else if d < -0.5 * l {
        d + l
    } else {
        d
    }
}

/// Puts a coordinate back into [0, l) after a move shorter than l.
#[inline]
fn into_box(x: f64, l: f64) -> f64 {
    if x >= l {
        x - l
    } else if x < 0.0 {
        x + l
    } else {
        x
    }
}

/// Verlet neighbour lists (full, CSR) with their build state.
struct Neighbours {
    start: Vec<usize>,
    list: Vec<u32>,
    built_at: Vec<[f64; 3]>,
    built_box: f64,
}

impl Neighbours {
    fn build(pos: &[[f64; 3]], radius: &[f64], l: f64) -> Result<Self, PackingError> {
        let skin = SKIN;
        let n = pos.len();
        let r_min = radius.iter().copied().fold(f64::INFINITY, f64::min);
        let r_max = radius.iter().copied().fold(0.0, f64::max);
        if l <= 2.0 * (2.0 * r_max + skin) {
            return Err(PackingError::Invalid {
                parameter: "n (number of spheres)",
                reason: format!(
                    "the box ({l:.3} smallest diameters) is less than two largest diameters wide: \
                     use more spheres (n = {n} is too few for this size ratio)"
                ),
            });
        }
        let edge = 2.0 * r_min + skin;
        let per_axis_cap = ((8 * n) as f64).cbrt().floor().max(1.0) as usize;
        let cells = ((l / edge).floor() as usize).clamp(1, per_axis_cap);
        let cell_len = l / cells as f64;
        let index = |x: f64| (((x / l).rem_euclid(1.0) * cells as f64) as usize).min(cells - 1);
        let cell_of: Vec<[usize; 3]> = pos
            .iter()
            .map(|p| [index(p[0]), index(p[1]), index(p[2])])
            .collect();
        let flat = |c: [usize; 3]| (c[0] * cells + c[1]) * cells + c[2];
        let mut head = vec![0usize; cells * cells * cells + 1];
        for c in &cell_of {
            head[flat(*c) + 1] += 1;
        }
        for k in 0..cells * cells * cells {
            head[k + 1] += head[k];
        }
        let mut fill = head.clone();
        let mut members = vec![0u32; n];
        for (i, c) in cell_of.iter().enumerate() {
            let f = flat(*c);
            members[fill[f]] = i as u32;
            fill[f] += 1;
        }
        // Half lists: each pair from its larger sphere (ties: from the lower index).
        let half: Vec<Vec<u32>> = (0..n)
            .into_par_iter()
            .map(|i| {
                let reach = 2.0 * radius[i] + skin;
                let m = (reach / cell_len).ceil() as usize;
                let offsets: Vec<usize> = if 2 * m + 1 >= cells {
                    (0..cells).collect()
                } else {
                    (0..=2 * m).map(|k| (k + cells - m) % cells).collect()
                };
                let c = cell_of[i];
                let mut out = Vec::new();
                for &ox in &offsets {
                    for &oy in &offsets {
                        for &oz in &offsets {
                            let cc = flat([
                                (c[0] + ox) % cells,
                                (c[1] + oy) % cells,
                                (c[2] + oz) % cells,
                            ]);
                            for &j in &members[head[cc]..head[cc + 1]] {
                                let ju = j as usize;
                                let mine =
                                    radius[ju] < radius[i] || (radius[ju] == radius[i] && ju > i);
                                if !mine {
                                    continue;
                                }
                                let cut = radius[i] + radius[ju] + skin;
                                let mut d2 = 0.0;
                                for a in 0..3 {
                                    let d = wrap(pos[ju][a] - pos[i][a], l);
                                    d2 += d * d;
                                }
                                if d2 < cut * cut {
                                    out.push(j);
                                }
                            }
                        }
                    }
                }
                out.sort_unstable();
                out
            })
            .collect();
        // Symmetrise into full lists (CSR), in a fixed order.
        let mut count = vec![0usize; n + 1];
        for (i, h) in half.iter().enumerate() {
            count[i + 1] += h.len();
            for &j in h {
                count[j as usize + 1] += 1;
            }
        }
        for k in 0..n {
            count[k + 1] += count[k];
        }
        let mut fill = count.clone();
        let mut list = vec![0u32; count[n]];
        for (i, h) in half.iter().enumerate() {
            for &j in h {
                list[fill[i]] = j;
                fill[i] += 1;
                list[fill[j as usize]] = i as u32;
                fill[j as usize] += 1;
            }
        }
        Ok(Self {
            start: count,
            list,
            built_at: pos.to_vec(),
            built_box: l,
        })
    }
}

/// Spheres per task of the parallel passes. Fixed, so that the partial sums, and hence the
/// result, do not depend on the thread count.
const CHUNK: usize = 512;

/// Below this many spheres the passes run on one thread (waking workers every iteration costs
/// more than it saves); the partial sums are the same either way.
const PARALLEL_FROM: usize = 4096;

/// Sums over the spheres of one force evaluation (pair sums carry ½ per sphere).
#[derive(Clone, Copy, Default)]
struct Sums {
    /// Σ_{i<j} f_ij r_ij.
    virial: f64,
    /// Σ_{i<j} f_ij.
    force_sum: f64,
    /// 2 × overlapping pairs.
    contact_ends: usize,
    /// max_i |F_i|².
    max_force2: f64,
    /// Σ F_i·v_i.
    power: f64,
    /// Σ |v_i|².
    v2: f64,
    /// Σ v_i·F_i/m_i.
    va: f64,
    /// Σ |F_i/m_i|².
    a2: f64,
    /// Σ |F_i|².
    f2: f64,
}

impl Sums {
    fn add(&mut self, o: &Sums) {
        self.virial += o.virial;
        self.force_sum += o.force_sum;
        self.contact_ends += o.contact_ends;
        self.max_force2 = self.max_force2.max(o.max_force2);
        self.power += o.power;
        self.v2 += o.v2;
        self.va += o.va;
        self.a2 += o.a2;
        self.f2 += o.f2;
    }
}

/// Pairs handled together by [`sphere_force`].
const LANES: usize = 16;

/// Net force on sphere i, its shares (½ each) of the pair virial and force sum, and its
/// contacts.
///
/// The listed pairs go through in blocks: separations first, then square roots and divisions for
/// the whole block without branches (independent, so they overlap or vectorise instead of
/// waiting on each other), then the sums in list order.
#[inline]
fn sphere_force(
    i: usize,
    pos: &[[f64; 3]],
    radius: &[f64],
    l: f64,
    nb: &Neighbours,
) -> ([f64; 3], f64, f64, usize) {
    let pi = pos[i];
    let ri = radius[i];
    let (mut fx, mut fy, mut fz, mut virial, mut fsum, mut contacts) =
        (0.0, 0.0, 0.0, 0.0, 0.0, 0usize);
    let mut d = [[0.0f64; LANES]; 3];
    let mut sigma = [0.0f64; LANES];
    let mut r = [0.0f64; LANES];
    let mut f = [0.0f64; LANES];
    let mut fr = [0.0f64; LANES];
    for block in nb.list[nb.start[i]..nb.start[i + 1]].chunks(LANES) {
        let m = block.len();
        for (k, &j) in block.iter().enumerate() {
            let j = j as usize;
            let pj = pos[j];
            sigma[k] = ri + radius[j];
            d[0][k] = wrap(pj[0] - pi[0], l);
            d[1][k] = wrap(pj[1] - pi[1], l);
            d[2][k] = wrap(pj[2] - pi[2], l);
        }
        for k in 0..m {
            let r2 = d[0][k] * d[0][k] + d[1][k] * d[1][k] + d[2][k] * d[2][k];
            r[k] = r2.sqrt();
            let overlap = (sigma[k] - r[k]).max(0.0);
            f[k] = sigma[k] * overlap;
            // Coincident centres (r = 0) exert no force rather than a NaN.
            fr[k] = f[k] / r[k].max(f64::MIN_POSITIVE);
        }
        for k in 0..m {
            fx -= fr[k] * d[0][k];
            fy -= fr[k] * d[1][k];
            fz -= fr[k] * d[2][k];
            virial += f[k] * r[k];
            fsum += f[k];
            contacts += usize::from(f[k] > 0.0);
        }
    }
    ([fx, fy, fz], 0.5 * virial, 0.5 * fsum, contacts)
}

/// The force-bearing contacts of a state and its backbone.
struct Network {
    /// Overlapping pairs.
    contacts: usize,
    /// Spheres left after removing, repeatedly, those with fewer than 4 contacts.
    backbone: usize,
    /// Contacts among the backbone spheres.
    backbone_contacts: usize,
    /// Mean δ/(r_i + r_j) over the contacts.
    mean_overlap: f64,
    /// Largest δ/(2 min(r_i, r_j)).
    max_overlap: f64,
}

/// Contacts of the final state and the backbone left after removing rattlers.
fn analyse(q: &Quench) -> Network {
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
    let mut incident: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (k, &(i, j)) in pairs.iter().enumerate() {
        incident[i].push(k);
        incident[j].push(k);
    }
    let mut degree: Vec<usize> = incident.iter().map(Vec::len).collect();
    let mut alive = vec![true; n];
    let mut alive_pairs = vec![true; pairs.len()];
    let mut stack: Vec<usize> = (0..n).filter(|&i| degree[i] < 4).collect();
    while let Some(i) = stack.pop() {
        if !alive[i] {
            continue;
        }
        alive[i] = false;
        for &k in &incident[i] {
            if alive_pairs[k] {
                alive_pairs[k] = false;
                let (a, b) = pairs[k];
                let other = if a == i { b } else { a };
                degree[other] -= 1;
                if alive[other] && degree[other] < 4 {
                    stack.push(other);
                }
            }
        }
    }
    Network {
        contacts: pairs.len(),
        backbone: alive.iter().filter(|&&a| a).count(),
        backbone_contacts: alive_pairs.iter().filter(|&&a| a).count(),
        mean_overlap: if pairs.is_empty() {
            0.0
        } else {
            overlap_sum / pairs.len() as f64
        },
        max_overlap: overlap_max,
    }
}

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
    let mut quench = Quench::new(pos, radius, l, volume_spheres)?;
    // Pressure schedule: jam at a high pressure first (fast: the spheres are pushed together
    // hard), then decompress by decades to the target, each stage starting from a jammed state.
    let mut stages = Vec::new();
    let mut p = 1e-2f64;
    while p > options.target_pressure * 1.0001 {
        stages.push(p);
        p /= 10.0;
    }
    stages.push(options.target_pressure);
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
        converged = quench.relax(p_stage, ftol, ptol, options.max_iterations, progress)?;
        if !converged {
            break;
        }
    }
    quench.refresh()?;
    let l = quench.box_len;
    let net = analyse(&quench);
    let backbone = net.backbone as f64;
    let report = JammingReport {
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
    };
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
    Ok((packing, report))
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

/// FIRE 2.0 on the centres and ln L (Guénolé et al. 2020, table 1 parameters but f_α = 0.96).
struct Quench {
    pos: Vec<[f64; 3]>,
    vel: Vec<[f64; 3]>,
    force: Vec<[f64; 3]>,
    radius: Vec<f64>,
    inv_mass: Vec<f64>,
    /// Original number of each sphere.
    id: Vec<usize>,
    box_len: f64,
    box_vel: f64,
    /// q = c ln L with unit mass, c = 20 V^½: the box responds on the time scale of the
    /// structure (lighter boxes ring and stall FIRE; measured on 2 000–5 000 spheres).
    box_scale: f64,
    sigma_max: f64,
    nb: Neighbours,
    /// Largest displacement² since the neighbour list was built (affine part removed).
    max_displacement2: f64,
    /// Neighbour-list builds so far.
    rebuilds: usize,
    /// Σ sphere volumes (for the packing fraction).
    volume_spheres: f64,
    iterations: usize,
    pressure: f64,
    residual: f64,
}

const SKIN: f64 = 0.1;

/// A centre, velocity or force.
type Vec3 = [f64; 3];

/// One FIRE move of a chunk of spheres.
#[derive(Clone, Copy)]
struct Move {
    dt: f64,
    alpha: f64,
    mix: f64,
    /// Half step back first (FIRE 2.0 correction after P ≤ 0).
    retreat: bool,
    /// Box scale of the half step back and of the step.
    back: f64,
    grow: f64,
    /// New box edge, and its ratio to the box the neighbour list was built in.
    box_len: f64,
    ratio_to_built: f64,
}

impl Quench {
    /// Numbers the spheres in cell order, then builds the first neighbour list.
    fn new(
        pos: Vec<[f64; 3]>,
        radius: Vec<f64>,
        box_len: f64,
        volume_spheres: f64,
    ) -> Result<Self, PackingError> {
        let order = cell_order(&pos, box_len);
        let pos = permuted(&pos, &order);
        let radius = permuted(&radius, &order);
        let nb = Neighbours::build(&pos, &radius, box_len)?;
        Ok(Self {
            vel: vec![[0.0; 3]; pos.len()],
            force: vec![[0.0; 3]; pos.len()],
            inv_mass: radius.iter().map(|r| 1.0 / (2.0 * r).powi(3)).collect(),
            id: order,
            sigma_max: 2.0 * radius.iter().copied().fold(0.0, f64::max),
            box_scale: 20.0 * box_len.powf(1.5),
            pos,
            radius,
            box_len,
            box_vel: 0.0,
            nb,
            max_displacement2: 0.0,
            rebuilds: 1,
            volume_spheres,
            iterations: 0,
            pressure: 0.0,
            residual: f64::INFINITY,
        })
    }

    /// Rebuilds the neighbour list if an unlisted pair could touch: displacements d (after
    /// removing the affine scaling s = L/L_built) allow it once 2 max|d| ≥ s·skin − (1 − s)σ_max.
    fn refresh(&mut self) -> Result<(), PackingError> {
        let s = self.box_len / self.nb.built_box;
        let shrink = if s < 1.0 {
            (1.0 - s) * self.sigma_max
        } else {
            0.0
        };
        if 2.0 * self.max_displacement2.sqrt() >= s * SKIN - shrink {
            self.sort_spatially();
            self.nb = Neighbours::build(&self.pos, &self.radius, self.box_len)?;
            self.rebuilds += 1;
            self.max_displacement2 = 0.0;
        }
        Ok(())
    }

    /// Renumbers the spheres in cell order, so that neighbours sit close in memory; `id` keeps
    /// the original numbering.
    fn sort_spatially(&mut self) {
        let order = cell_order(&self.pos, self.box_len);
        self.pos = permuted(&self.pos, &order);
        self.vel = permuted(&self.vel, &order);
        self.force = permuted(&self.force, &order);
        self.radius = permuted(&self.radius, &order);
        self.inv_mass = permuted(&self.inv_mass, &order);
        self.id = permuted(&self.id, &order);
    }

    /// Forces into `self.force` and the sums FIRE needs, summed chunk by chunk in order.
    fn evaluate(&mut self) -> Sums {
        let (pos, radius, nb, l) = (&self.pos, &self.radius, &self.nb, self.box_len);
        let (vel, inv_mass) = (&self.vel, &self.inv_mass);
        let work = |(c, part): (usize, &mut [[f64; 3]])| {
            let mut s = Sums::default();
            for (k, out) in part.iter_mut().enumerate() {
                let i = c * CHUNK + k;
                let (f, virial, fsum, contacts) = sphere_force(i, pos, radius, l, nb);
                *out = f;
                let (v, m) = (vel[i], inv_mass[i]);
                let fv = f[0] * v[0] + f[1] * v[1] + f[2] * v[2];
                let ff = f[0] * f[0] + f[1] * f[1] + f[2] * f[2];
                s.virial += virial;
                s.force_sum += fsum;
                s.contact_ends += contacts;
                s.max_force2 = s.max_force2.max(ff);
                s.power += fv;
                s.v2 += v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
                s.va += m * fv;
                s.a2 += m * m * ff;
                s.f2 += ff;
            }
            s
        };
        let partial: Vec<Sums> = if self.pos.len() >= PARALLEL_FROM {
            self.force
                .par_chunks_mut(CHUNK)
                .enumerate()
                .map(work)
                .collect()
        } else {
            self.force.chunks_mut(CHUNK).enumerate().map(work).collect()
        };
        let mut total = Sums::default();
        for p in &partial {
            total.add(p);
        }
        total
    }

    /// Moves every sphere (FIRE 2.0 semi-implicit Euler with mixing, optional half step back)
    /// and records the largest displacement since the list was built.
    fn step(&mut self, m: Move) {
        let (force, inv_mass, built) = (&self.force, &self.inv_mass, &self.nb.built_at);
        let work = |(c, (pos, vel)): (usize, (&mut [Vec3], &mut [Vec3]))| {
            let mut max2 = 0.0f64;
            for (k, (p, v)) in pos.iter_mut().zip(vel.iter_mut()).enumerate() {
                let i = c * CHUNK + k;
                let (f, w) = (force[i], inv_mass[i]);
                let mut d2 = 0.0;
                for a in 0..3 {
                    let mut x = p[a];
                    let mut u = v[a];
                    if m.retreat {
                        x = (x - 0.5 * m.dt * u) * m.back;
                        u = 0.0;
                    }
                    u += m.dt * f[a] * w;
                    u = (1.0 - m.alpha) * u + m.mix * f[a];
                    x = into_box((x + m.dt * u) * m.grow, m.box_len);
                    p[a] = x;
                    v[a] = u;
                    let d = wrap(x - m.ratio_to_built * built[i][a], m.box_len);
                    d2 += d * d;
                }
                max2 = max2.max(d2);
            }
            max2
        };
        let max2 = if self.pos.len() >= PARALLEL_FROM {
            self.pos
                .par_chunks_mut(CHUNK)
                .zip(self.vel.par_chunks_mut(CHUNK))
                .enumerate()
                .map(work)
                .reduce(|| 0.0, f64::max)
        } else {
            self.pos
                .chunks_mut(CHUNK)
                .zip(self.vel.chunks_mut(CHUNK))
                .enumerate()
                .map(work)
                .fold(0.0, f64::max)
        };
        self.max_displacement2 = max2;
    }

    /// Minimises the enthalpy at `p_target` until the tolerances hold; false when the iteration
    /// budget (shared by all stages) runs out first.
    fn relax(
        &mut self,
        p_target: f64,
        force_tolerance: f64,
        pressure_tolerance: f64,
        max_iterations: usize,
        progress: &mut dyn FnMut(JammingProgress),
    ) -> Result<bool, PackingError> {
        // FIRE 2.0's parameters, except that the mixing α decays faster (f_α = 0.96 instead of
        // 0.99): measured over 72 runs (monosize 2 000–5 000 spheres, bimodal 3 000 and 10⁴) it
        // needs 9–13 % fewer iterations for most monosize sizes (+3 % at 3 000) and about a
        // third fewer for bimodal mixtures; dt_max = 10 dt₀ is the optimum (7 dt₀: +40 %,
        // 15 dt₀: unstable).
        let (n_delay, f_inc, f_dec, alpha_start, f_alpha): (usize, f64, f64, f64, f64) =
            (20, 1.1, 0.5, 0.25, 0.96);
        let dt_start: f64 = 0.05;
        let (dt_max, dt_min) = (10.0 * dt_start, 0.02 * dt_start);
        let mut dt = dt_start;
        let mut alpha = alpha_start;
        let mut n_positive = 0usize;
        let mut steps = 0usize;
        self.vel.iter_mut().for_each(|v| *v = [0.0; 3]);
        self.box_vel = 0.0;
        loop {
            self.refresh()?;
            let sums = self.evaluate();
            let volume = self.box_len.powi(3);
            self.pressure = sums.virial / (3.0 * volume);
            let box_force = 3.0 * volume * (self.pressure - p_target) / self.box_scale;
            let contacts = sums.contact_ends / 2;
            self.residual = if contacts > 0 && sums.force_sum > 0.0 {
                sums.max_force2.sqrt() / (sums.force_sum / contacts as f64)
            } else {
                f64::INFINITY
            };
            if self.iterations.is_multiple_of(500) {
                progress(JammingProgress {
                    iteration: self.iterations,
                    packing_fraction: self.volume_spheres / volume,
                    pressure_ratio: self.pressure / p_target,
                    residual_force: self.residual,
                });
            }
            if self.residual <= force_tolerance
                && (self.pressure - p_target).abs() <= pressure_tolerance * p_target
            {
                return Ok(true);
            }
            if self.iterations >= max_iterations {
                return Ok(false);
            }
            self.iterations += 1;
            steps += 1;
            let power = sums.power + box_force * self.box_vel;
            let retreat = power <= 0.0;
            if retreat {
                n_positive = 0;
                if steps > n_delay {
                    dt = (dt * f_dec).max(dt_min);
                    alpha = alpha_start;
                }
            } else {
                n_positive += 1;
                if n_positive > n_delay {
                    dt = (dt * f_inc).min(dt_max);
                    alpha *= f_alpha;
                }
            }
            // Velocities after the Euler kick, as sums: |v + dt a|² = v² + 2dt v·a + dt² a².
            let (back, v2_particles, box_v) = if retreat {
                let back = (-0.5 * dt * self.box_vel / self.box_scale).exp();
                (back, dt * dt * sums.a2, dt * box_force)
            } else {
                (
                    1.0,
                    sums.v2 + 2.0 * dt * sums.va + dt * dt * sums.a2,
                    self.box_vel + dt * box_force,
                )
            };
            let v2 = v2_particles.max(0.0) + box_v * box_v;
            let f2 = sums.f2 + box_force * box_force;
            let mix = if f2 > 0.0 {
                alpha * (v2 / f2).sqrt()
            } else {
                0.0
            };
            self.box_vel = (1.0 - alpha) * box_v + mix * box_force;
            let grow = (dt * self.box_vel / self.box_scale).exp();
            let box_len = self.box_len * back * grow;
            self.step(Move {
                dt,
                alpha,
                mix,
                retreat,
                back,
                grow,
                box_len,
                ratio_to_built: box_len / self.nb.built_box,
            });
            self.box_len = box_len;
        }
    }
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
