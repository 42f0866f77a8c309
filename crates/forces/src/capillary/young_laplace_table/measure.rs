//! Measuring the table against the exact solver: the points of a region and their errors
//! (what the committed bounds are made of, and what the tests check them with).

use super::bounds::{GAP_BANDS, Measured, Region, VOLUME_BANDS};
use super::coords::size_ratio_coordinate;
use super::order::Order;
use super::{CoarseLocated, Located, LocatedAt};
use crate::angle::ContactAngle;
use crate::capillary::young_laplace::YoungLaplace;
use crate::capillary::{Bridge, CapillaryModel};
use crate::geometry::Geometry;

/// A small deterministic generator (SplitMix64): the same points on every machine. (The
/// packing crate's jamming generator has the same one; forces and packing depend on no
/// sibling, and ten lines do not make a crate.)
pub struct SplitMix(u64);

impl SplitMix {
    /// A generator from a seed.
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    /// A uniform number in [0, 1).
    pub fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The bridge at (ω, log₁₀V, θ) with unit R₁ and surface tension.
pub fn bridge_at(omega: f64, log_v: f64, theta_deg: f64) -> Option<Bridge> {
    let w = 1.0 - omega.powi(3);
    let geometry = if omega >= 1.0 {
        Geometry::sphere_plane(1.0)
    } else if omega == 0.0 {
        Geometry::sphere_sphere(1.0, 1.0)
    } else {
        Geometry::sphere_sphere(1.0, 1.0 / w)
    }
    .ok()?;
    let theta = ContactAngle::from_degrees(theta_deg).ok()?;
    Bridge::new(geometry, 10f64.powf(log_v), theta, 1.0).ok()
}

/// One measured point of an order: the relative force and rupture errors, `None` where the
/// table declined. `gap_fraction` is H over that order's own rupture gap.
pub fn measure_point(bridge: &Bridge, gap_fraction: f64, order: Order) -> Option<(f64, f64)> {
    match order {
        Order::Coarse => measure_located(&CoarseLocated::at(bridge)?, bridge, gap_fraction),
        Order::Fine => measure_located(&Located::at(bridge)?, bridge, gap_fraction),
    }
}

fn measure_located<const P: usize, const G: usize>(
    located: &LocatedAt<P, G>,
    bridge: &Bridge,
    gap_fraction: f64,
) -> Option<(f64, f64)> {
    let table_rupture = located.rupture_distance_m();
    let h = gap_fraction * table_rupture;
    let table = located.force(bridge, h)?;
    let exact_rupture = YoungLaplace.rupture_distance_m(bridge).ok()?;
    let exact = YoungLaplace.force(bridge, h).ok()?;
    let force = if exact.ruptured || table.ruptured {
        if exact.ruptured == table.ruptured {
            0.0
        } else {
            1.0
        }
    } else {
        (table.force_n / exact.force_n - 1.0).abs()
    };
    Some((force, (table_rupture / exact_rupture - 1.0).abs()))
}

/// A point of a region: (ω, log₁₀V, θ°, g). One in ten lies on the lower edge of its gap band
/// and one in ten on its upper edge (the rupture itself for the last band).
pub fn point_in(region: Region, rng: &mut SplitMix, k: usize) -> (f64, f64, f64, f64) {
    let omega = match region.geometry {
        0 => 0.0,
        1 => 0.5 * (1.0 - rng.next_f64()),
        2 => 0.5 + 0.5 * rng.next_f64(),
        _ => size_ratio_coordinate(0.0),
    };
    let v0 = VOLUME_BANDS[region.volume_band as usize];
    let v1 = VOLUME_BANDS
        .get(region.volume_band as usize + 1)
        .copied()
        .unwrap_or(-1.0);
    let log_v = v0 + (v1 - v0) * rng.next_f64();
    let theta = (10.0 * (f64::from(region.angle_band) + rng.next_f64())).min(80.0);
    let band = region.gap_band as usize;
    let g0 = if band == 0 { 0.0 } else { GAP_BANDS[band - 1] };
    let g1 = GAP_BANDS[band];
    // The last band ends at the rupture itself; the others just below their upper edge (the
    // next band's first gap), where the error near rupture is largest.
    let upper = if band + 1 == GAP_BANDS.len() {
        g1
    } else {
        g1 * (1.0 - 1e-12)
    };
    let g = match k % 10 {
        0 => g0,
        5 => upper,
        _ => g0 + (g1 - g0) * rng.next_f64(),
    };
    (omega, log_v, theta, g)
}

/// The errors of an order over `count` points of a region (the same points for both orders).
pub fn measure_region(region: Region, count: usize, seed: u64, order: Order) -> Measured {
    let key = (u64::from(region.geometry) << 24)
        | (u64::from(region.angle_band) << 16)
        | (u64::from(region.volume_band) << 8)
        | u64::from(region.gap_band);
    let mut rng = SplitMix::new(seed.wrapping_mul(0x1000_0000_01B3) ^ key);
    let mut m = Measured {
        points: 0,
        declined: 0,
        force: 0.0,
        rupture: 0.0,
    };
    for k in 0..count {
        let (omega, log_v, theta, g) = point_in(region, &mut rng, k);
        let Some(bridge) = bridge_at(omega, log_v, theta) else {
            continue;
        };
        m.points += 1;
        match measure_point(&bridge, g, order) {
            Some((f, r)) => {
                m.force = m.force.max(f);
                m.rupture = m.rupture.max(r);
            }
            None => m.declined += 1,
        }
    }
    m
}
