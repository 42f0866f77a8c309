//! Contact detection (cell lists, periodic minimum image) and contact statistics.

use crate::PackingError;
pub use crate::contact_search::find_contacts;
use crate::io::Packing;
use crate::mixture::contact_fractions;

/// Options of the contact analysis.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactOptions {
    /// A gap below this fraction of the smaller diameter of a pair is a contact (default 1e-3).
    pub gap_tolerance: f64,
    /// Class edges (diameters, m) for continuous distributions; None: distinct radii.
    pub class_edges_m: Option<Vec<f64>>,
    /// Overlap (fraction of the smaller diameter) beyond which the packing is refused (0.1).
    pub max_overlap: f64,
    /// The rule that tells the load-bearing spheres (the backbone of the contact report) from the
    /// rattlers: frictionless (the default) or frictional.
    pub backbone_rule: crate::mechanics::BackboneRule,
}

impl Default for ContactOptions {
    fn default() -> Self {
        Self {
            gap_tolerance: 1e-3,
            class_edges_m: None,
            max_overlap: 0.1,
            backbone_rule: crate::mechanics::BackboneRule::Frictionless,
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

/// The statistics of `cohesion contacts`. Serialized as its report (`contacts --format json`):
/// the fields in order, `contact_fractions` and `fabric_by_pair` as maps keyed "i-j", the
/// fabric of every contact as `fabric_tensor`, `fabric_eigenvalues` and
/// `fabric_deviatoric_anisotropy`.
#[derive(Debug, Clone, PartialEq)]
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
    /// The fabric tensor of every contact (None without contacts).
    pub fabric: Option<crate::fabric::Fabric>,
    /// The fabric of the contacts between each pair of classes, keyed "i-j" (i ≤ j).
    pub fabric_by_pair: Vec<(String, crate::fabric::Fabric)>,
}

pub(crate) fn assign_classes(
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
            if e.len() + 1 > crate::psd::MAX_CLASSES {
                return Err(PackingError::Invalid {
                    parameter: "classes",
                    reason: format!(
                        "{} class edges make {} classes, more than the limit of {}",
                        e.len(),
                        e.len() + 1,
                        crate::psd::MAX_CLASSES
                    ),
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

/// The fabric of the contacts between classes i ≤ j, for every pair that has contacts.
fn fabric_by_pair(
    p: &Packing,
    contacts: &[(usize, usize)],
    class: &[usize],
    k: usize,
) -> Vec<(String, crate::fabric::Fabric)> {
    let mut by_pair: Vec<Vec<(usize, usize)>> = vec![Vec::new(); k * k];
    for &(i, j) in contacts {
        let (a, b) = (class[i].min(class[j]), class[i].max(class[j]));
        by_pair[a * k + b].push((i, j));
    }
    let mut out = Vec::new();
    for a in 0..k {
        for b in a..k {
            if let Some(f) = crate::fabric::fabric(p, &by_pair[a * k + b]) {
                out.push((format!("{a}-{b}"), f));
            }
        }
    }
    out
}

/// Whether each particle is counted: on periodic axes all, else those at least one largest
/// diameter from every wall (the walls' layer has too few neighbours).
pub(crate) fn counted_particles(p: &Packing) -> Vec<bool> {
    let r_max = p.radii.iter().cloned().fold(0.0, f64::max);
    p.centres
        .iter()
        .map(|c| {
            (0..3).all(|a| {
                p.periodic[a]
                    || (c[a] - p.box_min[a] >= 2.0 * r_max && p.box_max[a] - c[a] >= 2.0 * r_max)
            })
        })
        .collect()
}

/// Coordination histograms overall and per class, and the sums behind the mean coordinations.
struct Tally {
    histogram: Vec<usize>,
    classes: Vec<ClassInfo>,
    sum_deg: usize,
    mech_sum: usize,
    mech_n: usize,
    rattlers: usize,
}

fn tally(p: &Packing, counted: &[bool], degree: &[usize], class: &[usize], k: usize) -> Tally {
    let n = degree.len();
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
    Tally {
        histogram,
        classes,
        sum_deg,
        mech_sum,
        mech_n,
        rattlers,
    }
}

/// Z_ij: contact ends of class i with class j per counted particle of class i (0 for an
/// empty class).
fn partial_coordination(pair_ends: &[Vec<usize>], classes: &[ClassInfo]) -> Vec<Vec<f64>> {
    pair_ends
        .iter()
        .zip(classes)
        .map(|(ends, c)| {
            ends.iter()
                .map(|&e| {
                    if c.count > 0 {
                        e as f64 / c.count as f64
                    } else {
                        0.0
                    }
                })
                .collect()
        })
        .collect()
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
    let counted = counted_particles(p);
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
    let Tally {
        histogram,
        classes,
        sum_deg,
        mech_sum,
        mech_n,
        rattlers,
    } = tally(p, &counted, &degree, &class, k);
    let z = partial_coordination(&pair_ends, &classes);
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
        fabric: crate::fabric::fabric(p, &contacts),
        fabric_by_pair: fabric_by_pair(p, &contacts, &class, k),
    })
}

/// One contact of a packing: the two spheres (0-based, in file order) and their gap.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactPair {
    /// Index of the first sphere (the lower).
    pub i: usize,
    /// Index of the second sphere.
    pub j: usize,
    /// Surface-to-surface gap h = |x_j − x_i| − r_i − r_j (m), minimum image on periodic axes;
    /// negative where soft spheres overlap.
    pub gap_m: f64,
}

/// Every contact of `p` by the rule of [`find_contacts`], with its gap, ordered by (i, j).
///
/// # Formula
/// h_ij = |x_j − x_i| − r_i − r_j, x_j − x_i by minimum image on periodic axes
/// ([`Packing::branch_vector`]).
///
/// # Errors
/// Those of [`find_contacts`].
///
/// ```
/// # use cohesion_packing::{io::read_packing, contacts::{contact_pairs, ContactOptions}};
/// let text = "# box 0 1 0 1 0 1 periodic\n0.25 0.5 0.5 0.125\n0.5 0.5 0.5 0.125\n";
/// let p = read_packing(text.as_bytes()).unwrap();
/// let pairs = contact_pairs(&p, &ContactOptions::default()).unwrap();
/// assert_eq!((pairs[0].i, pairs[0].j), (0, 1));
/// assert!(pairs[0].gap_m.abs() < 1e-15);
/// ```
pub fn contact_pairs(p: &Packing, opts: &ContactOptions) -> Result<Vec<ContactPair>, PackingError> {
    let mut pairs: Vec<ContactPair> = find_contacts(p, opts)?
        .into_iter()
        .map(|(a, b)| {
            let (i, j) = (a.min(b), a.max(b));
            let d = p.branch_vector(i, j);
            let distance = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
            ContactPair {
                i,
                j,
                gap_m: distance - p.radii[i] - p.radii[j],
            }
        })
        .collect();
    pairs.sort_by_key(|c| (c.i, c.j));
    Ok(pairs)
}
/// Pairs keyed "i-j", serialized as a map.
pub(crate) struct KeyedPairs<'a, T>(pub(crate) &'a [(String, T)]);

impl<T: serde::Serialize> serde::Serialize for KeyedPairs<'_, T> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_map(self.0.iter().map(|(k, v)| (k, v)))
    }
}

impl serde::Serialize for ContactStats {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut m = s.serialize_struct("ContactStats", 15)?;
        m.serialize_field("particles", &self.particles)?;
        m.serialize_field("particles_total", &self.particles_total)?;
        m.serialize_field("packing_fraction", &self.packing_fraction)?;
        m.serialize_field("mean_coordination", &self.mean_coordination)?;
        m.serialize_field("mechanical_coordination", &self.mechanical_coordination)?;
        m.serialize_field("rattler_fraction", &self.rattler_fraction)?;
        m.serialize_field("contacts", &self.contacts)?;
        m.serialize_field("classes", &self.classes)?;
        m.serialize_field("partial_coordination", &self.partial_coordination)?;
        m.serialize_field("contact_fractions", &KeyedPairs(&self.contact_fractions))?;
        m.serialize_field("coordination_histogram", &self.coordination_histogram)?;
        let fabric = self.fabric.as_ref();
        m.serialize_field("fabric_tensor", &fabric.map(|f| f.tensor))?;
        m.serialize_field("fabric_eigenvalues", &fabric.map(|f| f.eigenvalues))?;
        m.serialize_field(
            "fabric_deviatoric_anisotropy",
            &fabric.map(|f| f.deviatoric_anisotropy),
        )?;
        m.serialize_field("fabric_by_pair", &KeyedPairs(&self.fabric_by_pair))?;
        m.end()
    }
}
