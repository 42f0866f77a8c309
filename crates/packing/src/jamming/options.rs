//! Options, progress and report of the jamming generator.

use super::*;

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
    /// The minimiser's parameters (FIRE 2.0, tuned; see [`FireParameters`]).
    pub fire: FireParameters,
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
            fire: FireParameters::default(),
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
    /// The virial stress tensor of the final state and its principal values (units k/d_min,
    /// as `pressure`; its trace/3 is `pressure`).
    pub stress: crate::mechanics::VirialStress,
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
