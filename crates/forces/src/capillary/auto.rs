//! Tolerance-driven model choice: the cheapest closed form whose measured error in the region of
//! a point is within the requested tolerance (with a safety factor), else the exact solver.
//!
//! The region map is data, not judgement: `cohesion accuracy --region-map FILE` measures, for
//! every region and closed-form model, the largest relative error against the exact
//! Young–Laplace solution over sample points at the region's corners and interior; the committed
//! map is `crates/forces/data/auto_region_map.csv`.
//!
//! Regions: geometry (equal spheres, unequal spheres, sphere–plane) × decade of V/R*³ in
//! [1e-6, 1e-1] × 10° band of θ in [0°, 70°] × band of H/S_c (S_c Lian's rupture distance, a
//! cheap model-free estimate): {0}, (0, 0.25], (0.25, 0.5], (0.5, 0.75], (0.75, 0.9]. Points
//! outside every region go to the exact solver.

use super::model::CapillaryModelKind;
use super::rupture::lian_rupture_distance_m;
use super::{Bridge, CapillaryForce, CapillaryModel, check_separation};
use crate::error::{ForceError, Result};
use crate::geometry::Geometry;
use std::sync::OnceLock;

/// The tolerance of `auto` when none is given: 0.1 %, below every closed form's measured error
/// nearly everywhere, so the default answer is exact unless a closed form is measured to be that
/// close (docs/accuracy.md).
pub const DEFAULT_TOLERANCE: f64 = 1e-3;
/// Errors in the map are multiplied by this before comparing with the tolerance.
pub const SAFETY_FACTOR: f64 = 2.0;
/// Gap bands (upper edges, as fractions of Lian's rupture distance); 0 is its own band.
pub const GAP_BANDS: [f64; 5] = [0.0, 0.25, 0.5, 0.75, 0.9];
/// Closed-form candidates from the cheapest up (by measured time per evaluation).
pub const CANDIDATES: [CapillaryModelKind; 6] = [
    CapillaryModelKind::Rabinovich,
    CapillaryModelKind::LaplaceConstantVolume,
    CapillaryModelKind::WillettSimple,
    CapillaryModelKind::Willett,
    CapillaryModelKind::ToroidalBoundary,
    CapillaryModelKind::Toroidal,
];

/// One region of the map.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Region {
    /// 0 equal spheres, 1 unequal spheres, 2 sphere–plane.
    pub geometry: u8,
    /// Decade index: V/R*³ in [10^(k−6), 10^(k−5)), k = 0..5.
    pub volume_decade: u8,
    /// θ band index: [10j°, 10(j+1)°), j = 0..7 (70° included in the last).
    pub angle_band: u8,
    /// Gap band index into [`GAP_BANDS`].
    pub gap_band: u8,
}

/// Regions of the dense index: 3 geometries × 5 volume decades × 7 angle bands × 5 gap bands.
const REGIONS: usize = 3 * 5 * 7 * GAP_BANDS.len();

impl Region {
    /// The region's place in the dense index, None outside the mapped classes and bands.
    fn index(self) -> Option<usize> {
        let Self {
            geometry: g,
            volume_decade: v,
            angle_band: a,
            gap_band: b,
        } = self;
        (g < 3 && v < 5 && a < 7 && usize::from(b) < GAP_BANDS.len()).then(|| {
            ((usize::from(g) * 5 + usize::from(v)) * 7 + usize::from(a)) * GAP_BANDS.len()
                + usize::from(b)
        })
    }
}

/// The geometry class of a bridge.
pub fn geometry_class(geometry: Geometry) -> u8 {
    match geometry {
        Geometry::SpherePlane { .. } => 2,
        Geometry::SphereSphere { r2_m, .. } if r2_m.is_infinite() => 2,
        Geometry::SphereSphere { r1_m, r2_m } if (r1_m / r2_m - 1.0).abs() < 1e-9 => 0,
        Geometry::SphereSphere { .. } => 1,
    }
}

/// The region of a point, or None outside the mapped domain (which has one contact angle on
/// both solids).
pub fn region_of(bridge: &Bridge, separation_m: f64) -> Option<Region> {
    // The map measures one angle on both solids.
    if !bridge.has_one_contact_angle() {
        return None;
    }
    let g = bridge.geometry();
    // Nearly equal spheres (1e-9 ≤ 1 − R₁/R₂ < 0.1) lie between the measured classes: their
    // rupture moves from the equal spheres' branch point towards the unequal spheres' fold
    // (physics.md §2.7, `tests/young_laplace_near_equal.rs`), which the closed forms' map,
    // measured at R₂/R₁ = 1, 2, 4 and 10, has not seen. The table or the exact solver answers.
    if let Geometry::SphereSphere { r1_m, r2_m } = g {
        let asymmetry = 1.0 - r1_m.min(r2_m) / r1_m.max(r2_m);
        if (1e-9..0.1).contains(&asymmetry) {
            return None;
        }
    }
    let r_star = g.harmonic_radius_m();
    let v = bridge.volume_m3() / r_star.powi(3);
    let lv = v.log10();
    if !(-6.0..=-1.0).contains(&lv) {
        return None;
    }
    let volume_decade = ((lv + 6.0).floor() as u8).min(4);
    let deg = bridge.contact_angle().degrees();
    if !(0.0..=70.0).contains(&deg) {
        return None;
    }
    let angle_band = ((deg / 10.0).floor() as u8).min(6);
    let s_c = lian_rupture_distance_m(bridge.volume_m3(), bridge.contact_angle()).ok()?;
    let f = separation_m / s_c;
    let gap_band = if f == 0.0 {
        0
    } else {
        GAP_BANDS.iter().position(|&e| e > 0.0 && f <= e)? as u8
    };
    Some(Region {
        geometry: geometry_class(g),
        volume_decade,
        angle_band,
        gap_band,
    })
}

/// Maximum measured relative error per (region, model).
#[derive(Debug, Clone, PartialEq)]
pub struct RegionMap {
    entries: std::collections::BTreeMap<(Region, &'static str), f64>,
    /// The errors of [`CANDIDATES`] per region (infinite where unmapped), indexed by
    /// [`Region::index`]: what `auto` reads for every point (a BTreeMap lookup keyed by the
    /// model's name for each of the six candidates was 5 % of an `auto` batch, perf).
    candidates: Vec<[f64; CANDIDATES.len()]>,
    /// The smallest error of any candidate in any region: below SAFETY_FACTOR × this, no closed
    /// form qualifies anywhere, and `auto` goes to the table without locating the point's region
    /// (decided once per map; locating it took 1.9 % of an `auto` batch's instructions at 1e-3,
    /// callgrind: 20 481 a row against 20 098).
    smallest: f64,
}

impl RegionMap {
    /// Parses the CSV written by `cohesion accuracy --region-map`.
    pub fn parse(text: &str) -> Result<Self> {
        let mut entries = std::collections::BTreeMap::new();
        for (i, line) in text.lines().enumerate() {
            if line.starts_with('#') || line.starts_with("geometry") || line.trim().is_empty() {
                continue;
            }
            let f: Vec<&str> = line.split(',').collect();
            let bad = || ForceError::OutsideDomain {
                model: "auto",
                reason: format!("region map line {}: malformed", i + 1),
            };
            if f.len() != 6 {
                return Err(bad());
            }
            let num = |s: &str| s.parse::<u8>().map_err(|_| bad());
            let region = Region {
                geometry: num(f[0])?,
                volume_decade: num(f[1])?,
                angle_band: num(f[2])?,
                gap_band: num(f[3])?,
            };
            let model = CapillaryModelKind::from_name(f[4]).map_err(|_| bad())?;
            let err: f64 = f[5].parse().map_err(|_| bad())?;
            entries.insert((region, model.name()), err);
        }
        Ok(Self::indexed(entries))
    }

    /// The map with its dense index of the candidates' errors.
    fn indexed(entries: std::collections::BTreeMap<(Region, &'static str), f64>) -> Self {
        let mut candidates = vec![[f64::INFINITY; CANDIDATES.len()]; REGIONS];
        for (&(region, name), &err) in &entries {
            let slot = CANDIDATES.iter().position(|m| m.name() == name);
            if let (Some(i), Some(k)) = (region.index(), slot) {
                candidates[i][k] = err;
            }
        }
        let smallest = candidates
            .iter()
            .flatten()
            .copied()
            .fold(f64::INFINITY, f64::min);
        Self {
            entries,
            candidates,
            smallest,
        }
    }

    /// Whether some closed form qualifies somewhere at `tolerance` (SAFETY_FACTOR × its
    /// measured error within it).
    pub fn any_candidate_within(&self, tolerance: f64) -> bool {
        SAFETY_FACTOR * self.smallest <= tolerance
    }

    /// The measured errors of [`CANDIDATES`] (in their order) in `region`: infinite where
    /// unmapped.
    pub fn candidate_errors(&self, region: Region) -> [f64; CANDIDATES.len()] {
        region
            .index()
            .map_or([f64::INFINITY; CANDIDATES.len()], |i| self.candidates[i])
    }

    /// The committed map.
    pub fn committed() -> &'static Self {
        static MAP: OnceLock<RegionMap> = OnceLock::new();
        MAP.get_or_init(|| {
            RegionMap::parse(include_str!("../../data/auto_region_map.csv"))
                .unwrap_or_else(|_| RegionMap::indexed(Default::default()))
        })
    }

    /// The measured maximum error of `model` in `region`, if mapped.
    pub fn max_error(&self, region: Region, model: CapillaryModelKind) -> Option<f64> {
        self.entries.get(&(region, model.name())).copied()
    }

    /// Number of (region, model) entries.
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    /// True when the map is empty.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }
}

/// The model `auto` uses at a point for a relative tolerance.
///
/// # Formula
/// The first of [`CANDIDATES`] with SAFETY_FACTOR × max_error(region) ≤ tolerance, else
/// `young-laplace-table` where its promised error (SAFETY_FACTOR × the error measured in its
/// own regions) is within the tolerance and 1e-3, else `young-laplace`.
///
/// # References
/// The measured map (`docs/accuracy.md`); physics.md §2.7.
///
/// ```
/// # use cohesion_forces::{Bridge, ContactAngle, Geometry, capillary::auto::choose_model};
/// let b = Bridge::new(Geometry::sphere_sphere(1.0, 1.0)?, 1e-3, ContactAngle::from_degrees(10.0)?, 1.0)?;
/// assert_eq!(choose_model(&b, 0.0, 1e-12).name(), "young-laplace");
/// assert_ne!(choose_model(&b, 0.0, 0.5).name(), "young-laplace");
/// # Ok::<(), cohesion_forces::ForceError>(())
/// ```
pub fn choose_model(bridge: &Bridge, separation_m: f64, tolerance: f64) -> CapillaryModelKind {
    choose(bridge, separation_m, tolerance).0
}

/// The model `auto` uses at a point and, when it is the table, the table's force (so that the
/// table is interpolated once, not once to choose and again to evaluate).
fn choose(
    bridge: &Bridge,
    separation_m: f64,
    tolerance: f64,
) -> (CapillaryModelKind, Option<CapillaryForce>) {
    let map = RegionMap::committed();
    if let Some(region) = map
        .any_candidate_within(tolerance)
        .then(|| region_of(bridge, separation_m))
        .flatten()
    {
        let errors = map.candidate_errors(region);
        if let Some(k) = errors.iter().position(|e| SAFETY_FACTOR * e <= tolerance) {
            return (CANDIDATES[k], None);
        }
    }
    // The interpolated exact solver, where its promised error is within the tolerance (it
    // promises at most MAX_PROMISE = 1e-3; where it serves, its bits are those of
    // `young-laplace-table`).
    match super::young_laplace_table::serve(bridge, separation_m, tolerance) {
        Some((force, _)) => (CapillaryModelKind::YoungLaplaceTable, Some(force)),
        None => (CapillaryModelKind::YoungLaplace, None),
    }
}

/// The model `auto` uses at a point and its force there (the force that model gives).
///
/// # Errors
/// The chosen model's (a separation < 0, a bridge the exact solver cannot solve).
pub fn evaluate(
    bridge: &Bridge,
    separation_m: f64,
    tolerance: f64,
) -> Result<(CapillaryModelKind, CapillaryForce)> {
    let h = check_separation(separation_m)?;
    match choose(bridge, h, tolerance) {
        (model, Some(force)) => Ok((model, force)),
        (model, None) => Ok((model, model.force(bridge, h)?)),
    }
}

/// The rupture distance (m) `auto` reports with a point it gave to `model` (the model
/// [`evaluate`] chose): the table's own where its promised rupture error is within the
/// tolerance (and 1e-3), as its force is; else the chosen model's (for `young-laplace-table`
/// the exact solver's where the table does not promise 1e-6).
///
/// # Formula
/// SAFETY_FACTOR × the rupture error measured in the bridge's table region ≤ min(T, 1e-3).
///
/// # Errors
/// The chosen model's (a bridge the exact solver cannot solve).
///
/// # References
/// The table's measured bounds (`crates/forces/data/young_laplace_table_bounds.csv`,
/// docs/forces.md).
///
/// ```
/// # use cohesion_forces::{Bridge, ContactAngle, Geometry, CapillaryModel};
/// # use cohesion_forces::capillary::{auto, young_laplace::YoungLaplace};
/// let b = Bridge::new(Geometry::sphere_plane(1e-5)?, 1e-19, ContactAngle::from_degrees(15.0)?, 0.072)?;
/// let (model, _) = auto::evaluate(&b, 2e-8, 1e-3)?;
/// let r = auto::rupture_distance_m(&b, model, 1e-3)?;
/// assert!((r / YoungLaplace.rupture_distance_m(&b)? - 1.0).abs() <= 1e-3);
/// # Ok::<(), cohesion_forces::ForceError>(())
/// ```
pub fn rupture_distance_m(
    bridge: &Bridge,
    model: CapillaryModelKind,
    tolerance: f64,
) -> Result<f64> {
    if model == CapillaryModelKind::YoungLaplaceTable
        && let Some(r) =
            super::young_laplace_table::serve_rupture_distance_within(bridge, tolerance)
    {
        return Ok(r);
    }
    model.rupture_distance_m(bridge)
}

/// The capillary model a caller asked for: one by name, or `auto` within a relative tolerance
/// (what a batch row of the command line or of Python evaluates).
///
/// ```
/// # use cohesion_forces::{Bridge, ContactAngle, Geometry};
/// # use cohesion_forces::capillary::{auto::ModelChoice, model::CapillaryModelKind};
/// let b = Bridge::new(Geometry::sphere_plane(1e-5)?, 1e-19, ContactAngle::from_degrees(15.0)?, 0.072)?;
/// let named = ModelChoice::Named(CapillaryModelKind::Rabinovich);
/// let (model, f) = named.evaluate(&b, 2e-8)?;
/// assert_eq!(model, CapillaryModelKind::Rabinovich);
/// assert!(f.force_n > 0.0 && named.rupture_distance_m(&b, model)? > 2e-8);
/// # Ok::<(), cohesion_forces::ForceError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ModelChoice {
    /// One model by name (`young-laplace-table` falls back to the exact solver where it
    /// declines, and says so in the model returned).
    Named(CapillaryModelKind),
    /// `auto` with this relative tolerance in (0, 1).
    Auto(f64),
}

impl ModelChoice {
    /// The model used at a point and its force there.
    ///
    /// # Errors
    /// The chosen model's (a separation < 0, a bridge the exact solver cannot solve).
    pub fn evaluate(
        self,
        bridge: &Bridge,
        separation_m: f64,
    ) -> Result<(CapillaryModelKind, CapillaryForce)> {
        match self {
            Self::Named(k) => k.evaluate(bridge, separation_m),
            Self::Auto(t) => evaluate(bridge, separation_m, t),
        }
    }

    /// The rupture distance (m) reported with a point that [`Self::evaluate`] gave to `model`:
    /// the named model's own, or [`rupture_distance_m`] under `auto`.
    ///
    /// # Errors
    /// The model's (a bridge the exact solver cannot solve).
    pub fn rupture_distance_m(self, bridge: &Bridge, model: CapillaryModelKind) -> Result<f64> {
        match self {
            Self::Named(_) => model.rupture_distance_m(bridge),
            Self::Auto(t) => rupture_distance_m(bridge, model, t),
        }
    }
}

/// `auto` as a model: the chosen model's force; the rupture distance of the exact solver (a
/// batch row reports [`rupture_distance_m`] instead, which takes the table's within the
/// tolerance).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Auto {
    tolerance: f64,
}

impl Auto {
    /// `auto` with a relative tolerance in (0, 1).
    pub fn new(tolerance: f64) -> Result<Self> {
        if !(tolerance.is_finite() && tolerance > 0.0 && tolerance < 1.0) {
            return Err(ForceError::OutOfRange {
                parameter: "tolerance",
                value: tolerance,
                valid: "in (0, 1)",
            });
        }
        Ok(Self { tolerance })
    }

    /// The model used at a point.
    pub fn model_at(&self, bridge: &Bridge, separation_m: f64) -> CapillaryModelKind {
        choose_model(bridge, separation_m, self.tolerance)
    }
}

impl CapillaryModel for Auto {
    fn name(&self) -> &'static str {
        "auto"
    }

    fn rupture_distance_m(&self, bridge: &Bridge) -> Result<f64> {
        CapillaryModelKind::YoungLaplace.rupture_distance_m(bridge)
    }

    fn force(&self, bridge: &Bridge, separation_m: f64) -> Result<CapillaryForce> {
        Ok(evaluate(bridge, separation_m, self.tolerance)?.1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The map's smallest candidate error is the smallest of its candidates' entries (so below
    /// twice it no closed form qualifies in any region, and skipping the region changes no
    /// choice); 1e-3 is below it, 1e-2 above.
    #[test]
    fn no_closed_form_qualifies_below_twice_the_smallest_measured_error() {
        let map = RegionMap::committed();
        let smallest = map
            .entries
            .iter()
            .filter(|((_, name), _)| CANDIDATES.iter().any(|m| m.name() == *name))
            .map(|(_, &e)| e)
            .fold(f64::INFINITY, f64::min);
        assert_eq!(map.smallest.to_bits(), smallest.to_bits());
        assert!(!map.any_candidate_within(1e-3) && map.any_candidate_within(1e-2));
        // A closed form that qualifies at 1e-2 exists (the skip does not hide the map there).
        let qualifies = |t: f64| {
            map.candidates
                .iter()
                .flatten()
                .any(|e| SAFETY_FACTOR * e <= t)
        };
        assert!(qualifies(1e-2) && !qualifies(1e-3));
    }

    #[test]
    fn the_dense_index_holds_every_candidate_entry_of_the_map() {
        let map = RegionMap::committed();
        let mut seen = 0;
        for (&(region, name), &err) in &map.entries {
            let Some(k) = CANDIDATES.iter().position(|m| m.name() == name) else {
                continue;
            };
            assert_eq!(map.candidate_errors(region)[k].to_bits(), err.to_bits());
            seen += 1;
        }
        assert!(seen > 1000, "{seen} candidate entries");
        // Every index is one region's: the mapped classes and bands fill it exactly.
        let mut hit = vec![false; REGIONS];
        for g in 0..3 {
            for v in 0..5 {
                for a in 0..7 {
                    for b in 0..GAP_BANDS.len() as u8 {
                        let r = Region {
                            geometry: g,
                            volume_decade: v,
                            angle_band: a,
                            gap_band: b,
                        };
                        let i = r.index().unwrap();
                        assert!(!hit[i]);
                        hit[i] = true;
                    }
                }
            }
        }
        assert!(hit.iter().all(|h| *h));
        let outside = Region {
            geometry: 3,
            volume_decade: 0,
            angle_band: 0,
            gap_band: 0,
        };
        assert_eq!(
            map.candidate_errors(outside),
            [f64::INFINITY; CANDIDATES.len()]
        );
    }
}
