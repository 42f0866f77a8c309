//! Contact detection (cell lists, periodic minimum image) and contact statistics.

use crate::PackingError;
use crate::io::Packing;
use crate::mixture::contact_fractions;
use rayon::prelude::*;

/// Options of the contact analysis.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactOptions {
    /// A gap below this fraction of the smaller diameter of a pair is a contact (default 1e-3).
    pub gap_tolerance: f64,
    /// Class edges (diameters, m) for continuous distributions; None: distinct radii.
    pub class_edges_m: Option<Vec<f64>>,
    /// Overlap (fraction of the smaller diameter) beyond which the packing is refused (0.1).
    pub max_overlap: f64,
}

impl Default for ContactOptions {
    fn default() -> Self {
        Self {
            gap_tolerance: 1e-3,
            class_edges_m: None,
            max_overlap: 0.1,
        }
    }
}

/// One size class.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ClassInfo {
    /// Mean radius of the class's counted particles (m).
    pub radius_m: f64,
    /// Number of counted particles.
    pub count: usize,
    /// Histogram: `coordination_histogram[k]` particles with k contacts.
    pub coordination_histogram: Vec<usize>,
}

/// The statistics of `cohesion contacts`.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ContactStats {
    /// Particles counted in the statistics (those not within one largest diameter of a wall).
    pub particles: usize,
    /// All particles in the file.
    pub particles_total: usize,
    /// Σ sphere volumes / box volume.
    pub packing_fraction: f64,
    /// 2C/N over counted particles, rattlers included.
    pub mean_coordination: f64,
    /// Mean over counted particles with at least 2 contacts (Thornton).
    pub mechanical_coordination: f64,
    /// Fraction of counted particles with 0 or 1 contacts.
    pub rattler_fraction: f64,
    /// Contacts found (pairs).
    pub contacts: usize,
    /// Size classes.
    pub classes: Vec<ClassInfo>,
    /// Z_ij: mean number of class-j neighbours of a counted class-i particle.
    pub partial_coordination: Vec<Vec<f64>>,
    /// f_ij over unordered class pairs, keyed "i-j", summing to 1.
    pub contact_fractions: Vec<(String, f64)>,
    /// Histogram over all counted particles.
    pub coordination_histogram: Vec<usize>,
}

fn assign_classes(
    radii: &[f64],
    edges: Option<&[f64]>,
) -> Result<(Vec<usize>, usize), PackingError> {
    match edges {
        Some(edges) => {
            let mut e = edges.to_vec();
            if e.iter().any(|v| !(v.is_finite() && *v > 0.0)) {
                return Err(PackingError::Invalid {
                    parameter: "classes",
                    reason: "class edges must be positive diameters".into(),
                });
            }
            e.sort_by(f64::total_cmp);
            let idx = radii
                .iter()
                .map(|r| e.partition_point(|&edge| edge <= 2.0 * r))
                .collect();
            Ok((idx, e.len() + 1))
        }
        None => {
            let mut sorted: Vec<f64> = radii.to_vec();
            sorted.sort_by(f64::total_cmp);
            let mut reps: Vec<f64> = Vec::new();
            for r in sorted {
                if reps.last().is_none_or(|&l| (r - l) > 1e-6 * l) {
                    reps.push(r);
                    if reps.len() > 64 {
                        return Err(PackingError::Invalid {
                            parameter: "classes",
                            reason: "more than 64 distinct radii: give class edges (--classes D1,D2,...) for a continuous distribution".into(),
                        });
                    }
                }
            }
            let idx = radii
                .iter()
                .map(|r| {
                    let k = reps.partition_point(|&l| l < *r * (1.0 - 1e-6));
                    k.min(reps.len() - 1)
                })
                .collect();
            Ok((idx, reps.len()))
        }
    }
}

/// Finds all contacts (i < j) of a packing.
///
/// # Formula
/// Gap h_ij = |x_i − x_j| − r_i − r_j (minimum image on periodic axes); a contact when
/// h_ij < tol·2min(r_i, r_j). Overlaps deeper than `max_overlap`·2min(r) and coincident centres
/// are errors. Cell lists of edge ≥ the largest contact distance: O(N).
pub fn find_contacts(
    p: &Packing,
    opts: &ContactOptions,
) -> Result<Vec<(usize, usize)>, PackingError> {
    p.validate()?;
    if !(opts.gap_tolerance.is_finite() && opts.gap_tolerance >= 0.0) {
        return Err(PackingError::OutOfRange {
            parameter: "gap_tolerance",
            value: opts.gap_tolerance,
            valid: ">= 0 and finite",
        });
    }
    let n = p.radii.len();
    if n < 2 {
        return Ok(Vec::new());
    }
    let r_max = p.radii.iter().cloned().fold(0.0, f64::max);
    let reach = 2.0 * r_max * (1.0 + opts.gap_tolerance);
    let len = p.lengths_m();
    for a in 0..3 {
        if p.periodic[a] && len[a] < 2.0 * reach {
            return Err(PackingError::Invalid {
                parameter: "box",
                reason: format!(
                    "periodic axis {a} is {} m long, less than twice the largest contact distance {reach} m: images would be ambiguous",
                    len[a]
                ),
            });
        }
    }
    let mut cells: [usize; 3] =
        [0, 1, 2].map(|a| ((len[a] / reach).floor() as usize).clamp(1, 1 << 10));
    // A sparse packing in a huge box: coarser cells keep memory O(N) (cells only grow).
    while cells.iter().product::<usize>() > 8 * n + 64 {
        for c in &mut cells {
            *c = c.div_ceil(2);
        }
    }
    let wrap = |a: usize, v: f64| -> f64 {
        if p.periodic[a] {
            let t = (v - p.box_min[a]).rem_euclid(len[a]);
            p.box_min[a] + t
        } else {
            v
        }
    };
    let cell_of = |c: &[f64; 3]| -> [usize; 3] {
        [0, 1, 2].map(|a| {
            let t = (wrap(a, c[a]) - p.box_min[a]) / len[a] * cells[a] as f64;
            (t.floor().max(0.0) as usize).min(cells[a] - 1)
        })
    };
    let flat = |c: [usize; 3]| (c[0] * cells[1] + c[1]) * cells[2] + c[2];
    let total_cells = cells[0] * cells[1] * cells[2];
    // Counting sort of particles into cells.
    let particle_cells: Vec<usize> = p.centres.iter().map(|c| flat(cell_of(c))).collect();
    let mut start = vec![0usize; total_cells + 1];
    for &c in &particle_cells {
        start[c + 1] += 1;
    }
    for i in 0..total_cells {
        start[i + 1] += start[i];
    }
    let mut fill = start.clone();
    let mut order = vec![0usize; n];
    for (i, &c) in particle_cells.iter().enumerate() {
        order[fill[c]] = i;
        fill[c] += 1;
    }
    let min_image = |a: usize, d: f64| -> f64 {
        if p.periodic[a] {
            d - len[a] * (d / len[a]).round()
        } else {
            d
        }
    };
    let per_particle: Vec<Result<Vec<(usize, usize)>, PackingError>> = (0..n)
        .into_par_iter()
        .map(|i| {
            let ci = cell_of(&p.centres[i]);
            let mut found = Vec::new();
            let mut offsets: [Vec<usize>; 3] = Default::default();
            for a in 0..3 {
                let mut v: Vec<usize> = Vec::with_capacity(3);
                for d in [-1i64, 0, 1] {
                    let k = ci[a] as i64 + d;
                    let k = if p.periodic[a] {
                        k.rem_euclid(cells[a] as i64)
                    } else if k < 0 || k >= cells[a] as i64 {
                        continue;
                    } else {
                        k
                    };
                    if !v.contains(&(k as usize)) {
                        v.push(k as usize);
                    }
                }
                offsets[a] = v;
            }
            for &x in &offsets[0] {
                for &y in &offsets[1] {
                    for &z in &offsets[2] {
                        let c = flat([x, y, z]);
                        for &j in &order[start[c]..start[c + 1]] {
                            if j <= i {
                                continue;
                            }
                            let mut d2 = 0.0;
                            for a in 0..3 {
                                let d = min_image(a, p.centres[j][a] - p.centres[i][a]);
                                d2 += d * d;
                            }
                            let dist = d2.sqrt();
                            let smaller = 2.0 * p.radii[i].min(p.radii[j]);
                            let gap = dist - p.radii[i] - p.radii[j];
                            if gap < opts.gap_tolerance * smaller {
                                if dist == 0.0 {
                                    return Err(PackingError::Parse {
                                        line: p.lines.get(j).copied().unwrap_or(0),
                                        reason: format!("duplicate particle: same centre as the particle of line {}", p.lines.get(i).copied().unwrap_or(0)),
                                    });
                                }
                                if -gap > opts.max_overlap * smaller {
                                    return Err(PackingError::Parse {
                                        line: p.lines.get(j).copied().unwrap_or(0),
                                        reason: format!(
                                            "overlap of {:.3} of the smaller diameter with the particle of line {} exceeds {} (no DEM packing leaves that)",
                                            -gap / smaller,
                                            p.lines.get(i).copied().unwrap_or(0),
                                            opts.max_overlap
                                        ),
                                    });
                                }
                                found.push((i, j));
                            }
                        }
                    }
                }
            }
            Ok(found)
        })
        .collect();
    let mut all = Vec::new();
    for r in per_particle {
        all.extend(r?);
    }
    Ok(all)
}

/// Contact statistics of a packing (see [`ContactStats`]).
///
/// ```
/// # use cohesion_packing::{io::read_packing, contacts::*};
/// // Simple cubic lattice, 4×4×4 in a periodic box: Z = 6.
/// let mut text = String::from("# box 0 4 0 4 0 4 periodic\n");
/// for i in 0..4 { for j in 0..4 { for k in 0..4 {
///     text += &format!("{}.5 {}.5 {}.5 0.5\n", i, j, k);
/// }}}
/// let s = contact_statistics(&read_packing(text.as_bytes()).unwrap(), &ContactOptions::default()).unwrap();
/// assert_eq!(s.mean_coordination, 6.0);
/// ```
pub fn contact_statistics(
    p: &Packing,
    opts: &ContactOptions,
) -> Result<ContactStats, PackingError> {
    let contacts = find_contacts(p, opts)?;
    let n = p.radii.len();
    let (class, k) = assign_classes(&p.radii, opts.class_edges_m.as_deref())?;
    let r_max = p.radii.iter().cloned().fold(0.0, f64::max);
    let counted: Vec<bool> = p
        .centres
        .iter()
        .map(|c| {
            (0..3).all(|a| {
                p.periodic[a]
                    || (c[a] - p.box_min[a] >= 2.0 * r_max && p.box_max[a] - c[a] >= 2.0 * r_max)
            })
        })
        .collect();
    let mut degree = vec![0usize; n];
    let mut pair_ends = vec![vec![0usize; k]; k];
    for &(i, j) in &contacts {
        degree[i] += 1;
        degree[j] += 1;
        if counted[i] {
            pair_ends[class[i]][class[j]] += 1;
        }
        if counted[j] {
            pair_ends[class[j]][class[i]] += 1;
        }
    }
    let counted_n = counted.iter().filter(|&&c| c).count();
    if counted_n == 0 {
        return Err(PackingError::Invalid {
            parameter: "packing",
            reason: "every particle lies within one largest diameter of a wall: nothing to count"
                .into(),
        });
    }
    let max_degree = degree.iter().copied().max().unwrap_or(0);
    let mut histogram = vec![0usize; max_degree + 1];
    let mut classes: Vec<ClassInfo> = (0..k)
        .map(|_| ClassInfo {
            radius_m: 0.0,
            count: 0,
            coordination_histogram: vec![0; max_degree + 1],
        })
        .collect();
    let (mut sum_deg, mut mech_sum, mut mech_n, mut rattlers) = (0usize, 0usize, 0usize, 0usize);
    for i in (0..n).filter(|&i| counted[i]) {
        let d = degree[i];
        histogram[d] += 1;
        let c = &mut classes[class[i]];
        c.count += 1;
        c.radius_m += p.radii[i];
        c.coordination_histogram[d] += 1;
        sum_deg += d;
        if d >= 2 {
            mech_sum += d;
            mech_n += 1;
        } else {
            rattlers += 1;
        }
    }
    for c in &mut classes {
        if c.count > 0 {
            c.radius_m /= c.count as f64;
        }
    }
    let z: Vec<Vec<f64>> = (0..k)
        .map(|i| {
            (0..k)
                .map(|j| {
                    if classes[i].count > 0 {
                        pair_ends[i][j] as f64 / classes[i].count as f64
                    } else {
                        0.0
                    }
                })
                .collect()
        })
        .collect();
    let number: Vec<f64> = classes
        .iter()
        .map(|c| c.count as f64 / counted_n as f64)
        .collect();
    let volume: f64 = p.lengths_m().iter().product();
    let solid: f64 = p
        .radii
        .iter()
        .map(|r| 4.0 / 3.0 * core::f64::consts::PI * r * r * r)
        .sum();
    Ok(ContactStats {
        particles: counted_n,
        particles_total: n,
        packing_fraction: solid / volume,
        mean_coordination: sum_deg as f64 / counted_n as f64,
        mechanical_coordination: if mech_n > 0 {
            mech_sum as f64 / mech_n as f64
        } else {
            0.0
        },
        rattler_fraction: rattlers as f64 / counted_n as f64,
        contacts: contacts.len(),
        contact_fractions: contact_fractions(&number, &z)
            .into_iter()
            .map(|((i, j), f)| (format!("{i}-{j}"), f))
            .collect(),
        partial_coordination: z,
        classes,
        coordination_histogram: histogram,
    })
}
