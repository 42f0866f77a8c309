//! The table's measured error per region: where it serves, and what it promises there.
//!
//! Regions: geometry (equal spheres ω = 0; near-equal 0 < ω ≤ 0.5, i.e. R₁/R₂ ≥ 0.875; unequal
//! 0.5 < ω < 1; sphere–plane ω = 1) × 10° band of θ in [0°, 80°] × band of log₁₀(V/R₁³) in
//! [−9, −7), [−7, −5), [−5, −3), [−3, −2), [−2, −1] × band of g = H/H_rup (the table's H_rup):
//! [0, 0.02), [0.02, 0.1), [0.1, 0.5), [0.5, 0.9), [0.9, 0.99), [0.99, 0.9999), [0.9999, 1]
//! (1 120 regions). For every region the largest
//! relative error of the force and of the rupture distance against the exact solver is measured
//! over 2 000 stratified random points each, a tenth on each edge of the gap band, for each order
//! of the interpolant (`cargo run --release -p cohesion-forces --example
//! young_laplace_table_bounds -- 2000 1 fine|coarse`), committed in
//! `crates/forces/data/young_laplace_table_bounds.csv` (fine) and
//! `young_laplace_table_bounds_coarse.csv`.
//!
//! `young-laplace-table` serves a point when [`SAFETY_FACTOR`] × its region's measured force
//! error is at most [`SERVED_TOLERANCE`]; `auto` uses it when that product is within the
//! requested tolerance and [`MAX_PROMISE`]. Beyond H_rup the table answers "ruptured" only
//! past its promised rupture error (at least [`RUPTURE_MARGIN`]: [`Bounds::certain_rupture_margin`]),
//! where it is certain; between the two the exact solver decides.

use super::order::Order;
use std::collections::BTreeMap;
use std::sync::OnceLock;

/// The committed bounds file of an order, in `crates/forces/data/`.
pub const fn file_name(order: Order) -> &'static str {
    match order {
        Order::Fine => "young_laplace_table_bounds.csv",
        Order::Coarse => "young_laplace_table_bounds_coarse.csv",
    }
}

/// Measured errors are multiplied by this before they are compared with a tolerance. Measured:
/// with 2 000 points per region, a fresh sample (800 per region, another seed) reached up to
/// 2.46 × a region's committed maximum where it is served (the closed forms' map uses 2; with 2
/// here three regions broke their promise, all within 1e-4).
pub const SAFETY_FACTOR: f64 = 3.0;
/// The largest promised force error with which `young-laplace-table` serves a point; above it
/// that model hands the point to the exact solver.
pub const SERVED_TOLERANCE: f64 = 1e-4;
/// The largest promise the table makes at all: `auto` with a tolerance T uses the table where
/// its promise is within min(T, this). Measured: in the 86 regions whose promise lies in
/// (1e-4, 1e-3] (mostly 70–80°, where the error is smooth and the same over a band), two fresh
/// samples of 800 points (seeds 99 and 7) reached at most 1.41 × the committed maximum, 0.47 of
/// the promise. (Before the exact solver kept nearly equal spheres on their own branch, this
/// tier held spikes that broke their promise, so the table served nothing above 1e-4.)
pub const MAX_PROMISE: f64 = 1e-3;
/// A region is served only if at least this many of its measured points were answered (the
/// rest declined at nodes that do not trace): a maximum over a handful of points is no bound.
/// (Found by use: at 70-80° and V/R₁³ > 1e-3, 11 of 800 points answered and a user's point
/// exceeded twice their maximum.)
pub const MIN_ANSWERED: usize = 100;
/// Relative margin beyond the table's rupture gap inside which the exact solver decides.
pub const RUPTURE_MARGIN: f64 = 1e-5;
/// Upper edges of the gap bands (g = H/H_rup).
///
/// ([0, 0.5) is split at 0.02 and 0.1: measured, a sphere on a plane at V/R₁³ < 1e-7 and large
/// bridges at 70–80° are within 4–5e-5 only near contact, g < 0.02, and within 2.5e-5 above it
/// (6e-6 above 0.1), so one band over [0, 0.5) kept the whole of it from being served: 1.8 % of
/// a random batch's rows.)
pub const GAP_BANDS: [f64; 7] = [0.02, 0.1, 0.5, 0.9, 0.99, 0.9999, 1.0];
/// Lower edges of the volume bands, log₁₀(V/R₁³).
/// ([−3, −1] is split at −2: at 60–80° the nodes above V/R₁³ ≈ 0.03 do not all trace, and one
/// band over both kept the traced part below from being served.)
pub const VOLUME_BANDS: [f64; 5] = [-9.0, -7.0, -5.0, -3.0, -2.0];

/// One region of the table's domain.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Region {
    /// 0 equal spheres, 1 near-equal, 2 unequal, 3 sphere–plane.
    pub geometry: u8,
    /// θ band: [10k°, 10(k + 1)°), k = 0 … 7 (80° in the last).
    pub angle_band: u8,
    /// Index into [`VOLUME_BANDS`].
    pub volume_band: u8,
    /// Index into [`GAP_BANDS`].
    pub gap_band: u8,
}

impl Region {
    /// The region of (ω, log₁₀(V/R₁³), θ in degrees, g); the caller has checked the grid.
    pub fn of(omega: f64, log_v: f64, theta_deg: f64, g: f64) -> Self {
        let geometry = if omega == 0.0 {
            0
        } else if omega <= 0.5 {
            1
        } else if omega < 1.0 {
            2
        } else {
            3
        };
        let volume_band = VOLUME_BANDS.iter().rposition(|&e| log_v >= e).unwrap_or(0) as u8;
        let gap_band = GAP_BANDS
            .iter()
            .position(|&e| g < e)
            .unwrap_or(GAP_BANDS.len() - 1) as u8;
        Self {
            geometry,
            angle_band: ((theta_deg / 10.0).floor() as u8).min(7),
            volume_band,
            gap_band,
        }
    }

    /// Every region, in file order.
    pub fn all() -> impl Iterator<Item = Self> {
        (0..4u8).flat_map(|geometry| {
            (0..8u8).flat_map(move |angle_band| {
                (0..VOLUME_BANDS.len() as u8).flat_map(move |volume_band| {
                    (0..GAP_BANDS.len() as u8).map(move |gap_band| Self {
                        geometry,
                        angle_band,
                        volume_band,
                        gap_band,
                    })
                })
            })
        })
    }
}

/// What was measured in one region.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measured {
    /// Points measured.
    pub points: usize,
    /// Points where the table declined (a stencil node that did not trace).
    pub declined: usize,
    /// Largest relative force error over the points the table answered.
    pub force: f64,
    /// Largest relative rupture-distance error.
    pub rupture: f64,
}

/// The measured errors of every region, by region index ([`Region::all`] order: an O(1)
/// look-up on the query path).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Bounds {
    flat: Vec<Option<Measured>>,
}

/// Number of regions.
const REGIONS: usize = 4 * 8 * VOLUME_BANDS.len() * GAP_BANDS.len();

impl Region {
    /// The region's index in [`Region::all`] order; `None` for a region out of range.
    fn index(self) -> Option<usize> {
        let (g, a, v, b) = (
            usize::from(self.geometry),
            usize::from(self.angle_band),
            usize::from(self.volume_band),
            usize::from(self.gap_band),
        );
        (g < 4 && a < 8 && v < VOLUME_BANDS.len() && b < GAP_BANDS.len())
            .then_some(((g * 8 + a) * VOLUME_BANDS.len() + v) * GAP_BANDS.len() + b)
    }
}

/// The CSV header line of the bounds file.
pub const HEADER: &str =
    "geometry,angle_band,volume_band,gap_band,points,declined,max_force_error,max_rupture_error";

impl Bounds {
    /// Bounds from measurements.
    pub fn from_measured(regions: BTreeMap<Region, Measured>) -> Self {
        let mut flat = vec![None; REGIONS];
        for (r, m) in &regions {
            if let Some(k) = r.index() {
                flat[k] = Some(*m);
            }
        }
        Self { flat }
    }

    /// The measurement of a region.
    #[inline]
    pub fn get(&self, region: Region) -> Option<&Measured> {
        self.flat.get(region.index()?)?.as_ref()
    }

    /// The promised force error of a region: SAFETY_FACTOR × measured; `None` (the region is
    /// not served) in the last gap band, if fewer than [`MIN_ANSWERED`] points were answered or
    /// if the promise is above [`MAX_PROMISE`].
    #[inline]
    pub fn promised_force_error(&self, region: Region) -> Option<f64> {
        // The last gap band, within 1e-4 of the table's rupture gap, is never served: there an
        // error in the rupture gap decides whether the bridge exists at all. Its measured
        // maximum used to be 1 everywhere (a mismatch); once the angle nodes closed in towards
        // 90°, two regions (equal spheres, 60–80°, V/R₁³ in [1e-3, 1e-2)) had none in their
        // 2 000 points, and a fresh sample found one in each.
        if usize::from(region.gap_band) + 1 == GAP_BANDS.len() {
            return None;
        }
        self.get(region)
            .filter(|m| m.points >= m.declined + MIN_ANSWERED && m.force.is_finite())
            .map(|m| SAFETY_FACTOR * m.force)
            .filter(|p| *p <= MAX_PROMISE)
    }

    /// Whether these bounds serve, within `tolerance`, some gap band of a region's geometry,
    /// angle and volume, and every gap band there that `other` serves (the region's own gap band
    /// is ignored): where they do, an answer from these bounds' order is never given up for the
    /// other's.
    pub fn serves_every_gap_of(&self, other: &Self, region: Region, tolerance: f64) -> bool {
        let serves = |b: &Self, gap_band| {
            b.promised_force_error(Region { gap_band, ..region })
                .is_some_and(|p| p <= tolerance)
        };
        let mut bands = 0..GAP_BANDS.len() as u8;
        bands.clone().any(|g| serves(self, g))
            && bands.all(|g| !serves(other, g) || serves(self, g))
    }

    /// The promised relative error of the table's rupture distance in a region's volume and
    /// angle: p = SAFETY_FACTOR × the rupture error measured in its last gap band (the one that
    /// ends at the rupture); `None` where nothing was measured or p is above [`MAX_PROMISE`].
    pub fn promised_rupture_error(&self, region: Region) -> Option<f64> {
        let last = Region {
            gap_band: GAP_BANDS.len() as u8 - 1,
            ..region
        };
        self.get(last)
            .filter(|m| m.points > 0)
            .map(|m| SAFETY_FACTOR * m.rupture)
            .filter(|p| *p <= MAX_PROMISE)
    }

    /// How far beyond its own rupture gap (relative) the table may answer "ruptured" in a
    /// region's volume and angle: the promised rupture error p
    /// ([`Self::promised_rupture_error`]) as p/(1 − p) (then H > H_rup,table (1 + that) puts H
    /// past the exact rupture whatever the sign of the error), and at least
    /// [`RUPTURE_MARGIN`]; `None` where there is no promise (the exact solver decides).
    pub fn certain_rupture_margin(&self, region: Region) -> Option<f64> {
        self.promised_rupture_error(region)
            .map(|p| (p / (1.0 - p)).max(RUPTURE_MARGIN))
    }

    /// The CSV text of one order's bounds: how to regenerate it, [`HEADER`] and one row per
    /// region.
    pub fn to_csv_for(&self, order: Order) -> String {
        let mut out = format!(
            "# Measured errors of young-laplace-table read at {} points per axis ({}) against the exact solver, per region.\n\
             # Regenerate: cargo run --release -p cohesion-forces --example young_laplace_table_bounds -- 2000 1 {} > crates/forces/data/{}\n",
            order.points(),
            order.name(),
            order.name(),
            file_name(order)
        );
        out.push_str(HEADER);
        out.push('\n');
        for (r, m) in Region::all()
            .zip(&self.flat)
            .filter_map(|(r, m)| Some((r, m.as_ref()?)))
        {
            out.push_str(&format!(
                "{},{},{},{},{},{},{:e},{:e}\n",
                r.geometry,
                r.angle_band,
                r.volume_band,
                r.gap_band,
                m.points,
                m.declined,
                m.force,
                m.rupture
            ));
        }
        out
    }

    /// Parses [`Self::to_csv_for`]; `None` on any malformed row.
    pub fn parse(text: &str) -> Option<Self> {
        let mut regions = BTreeMap::new();
        for line in text.lines() {
            if line.starts_with('#') || line == HEADER || line.trim().is_empty() {
                continue;
            }
            let f: Vec<&str> = line.split(',').collect();
            if f.len() != 8 {
                return None;
            }
            let region = Region {
                geometry: f[0].parse().ok()?,
                angle_band: f[1].parse().ok()?,
                volume_band: f[2].parse().ok()?,
                gap_band: f[3].parse().ok()?,
            };
            let measured = Measured {
                points: f[4].parse().ok()?,
                declined: f[5].parse().ok()?,
                force: f[6].parse().ok()?,
                rupture: f[7].parse().ok()?,
            };
            region.index()?;
            regions.insert(region, measured);
        }
        Some(Self::from_measured(regions))
    }

    /// The committed bounds of the fine order.
    pub fn committed() -> &'static Self {
        Self::committed_for(Order::Fine)
    }

    /// The committed bounds of an order (empty, so that nothing is served, if its file does not
    /// parse).
    pub fn committed_for(order: Order) -> &'static Self {
        static FINE: OnceLock<Bounds> = OnceLock::new();
        static COARSE: OnceLock<Bounds> = OnceLock::new();
        match order {
            Order::Fine => FINE.get_or_init(|| {
                Self::parse(include_str!("../../../data/young_laplace_table_bounds.csv"))
                    .unwrap_or_default()
            }),
            Order::Coarse => COARSE.get_or_init(|| {
                Self::parse(include_str!(
                    "../../../data/young_laplace_table_bounds_coarse.csv"
                ))
                .unwrap_or_default()
            }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regions_classify_their_edges_and_round_trip_through_csv() {
        assert_eq!(Region::of(0.0, -9.0, 0.0, 0.0).geometry, 0);
        assert_eq!(Region::of(0.5, -9.0, 0.0, 0.0).geometry, 1);
        assert_eq!(Region::of(0.51, -9.0, 0.0, 0.0).geometry, 2);
        assert_eq!(Region::of(1.0, -9.0, 0.0, 0.0).geometry, 3);
        let r = Region::of(1.0, -1.0, 80.0, 1.0);
        assert_eq!((r.angle_band, r.volume_band, r.gap_band), (7, 4, 6));
        assert_eq!(Region::of(1.0, -2.0 - 1e-12, 80.0, 1.0).volume_band, 3);
        assert_eq!(Region::of(1.0, -7.0, 79.9, 0.9).volume_band, 1);
        assert_eq!(Region::of(1.0, -7.0, 79.9, 0.9).gap_band, 4);
        assert_eq!(Region::of(1.0, -7.0, 79.9, 0.0199).gap_band, 0);
        assert_eq!(Region::of(1.0, -7.0, 79.9, 0.02).gap_band, 1);
        assert_eq!(Region::all().count(), 4 * 8 * 5 * 7);
        let mut m = BTreeMap::new();
        let sparse = Region { gap_band: 1, ..r };
        m.insert(
            r,
            Measured {
                points: 800,
                declined: 1,
                force: 3.5e-6,
                rupture: 1e-9,
            },
        );
        m.insert(
            sparse,
            Measured {
                points: 800,
                declined: 800 - MIN_ANSWERED + 1,
                force: 3.5e-6,
                rupture: 1e-9,
            },
        );
        let near_contact = Region { gap_band: 0, ..r };
        m.insert(
            near_contact,
            Measured {
                points: 800,
                declined: 0,
                force: 3.5e-6,
                rupture: 1e-9,
            },
        );
        // A region whose promise would pass the largest promise.
        let loose = Region { gap_band: 2, ..r };
        let force = 1.01 * MAX_PROMISE / SAFETY_FACTOR;
        m.insert(
            loose,
            Measured {
                points: 800,
                declined: 0,
                force,
                rupture: 1e-9,
            },
        );
        let b = Bounds::from_measured(m);
        assert_eq!(Bounds::parse(&b.to_csv_for(Order::Fine)), Some(b.clone()));
        assert_eq!(b.promised_force_error(loose), None);
        assert_eq!(
            b.promised_force_error(near_contact),
            Some(SAFETY_FACTOR * 3.5e-6)
        );
        // The last gap band (r) is never served, however small its measured error.
        assert_eq!(b.promised_force_error(r), None);
        // Too few answered points: no promise, not served.
        assert_eq!(b.promised_force_error(sparse), None);
        let margin = b.certain_rupture_margin(Region { gap_band: 0, ..r });
        assert_eq!(margin, Some(RUPTURE_MARGIN));
        assert!(Bounds::parse("1,2,3\n").is_none());
    }
}
