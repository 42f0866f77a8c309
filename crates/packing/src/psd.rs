//! Particle size distributions as discrete classes, with exact conversions between number, mass
//! (volume, for one density) and surface fractions.

use crate::PackingError;

/// A discrete size distribution: class diameters and number fractions (summing to 1).
#[derive(Debug, Clone, PartialEq)]
pub struct SizeDistribution {
    diameters_m: Vec<f64>,
    number_fractions: Vec<f64>,
}

/// The most size classes a distribution may have: pair quantities (Z_ij, f_ij) grow as the
/// square of the count.
pub const MAX_CLASSES: usize = 256;

/// Checks (diameter m, fraction) pairs: at least one, diameters finite and > 0, fractions finite
/// and ≥ 0 with a positive sum; `what` names the fractions in errors.
pub(crate) fn check_classes(pairs: &[(f64, f64)], what: &'static str) -> Result<(), PackingError> {
    if pairs.is_empty() {
        return Err(PackingError::Invalid {
            parameter: what,
            reason: "at least one size class is needed".into(),
        });
    }
    if pairs.len() > MAX_CLASSES {
        return Err(PackingError::Invalid {
            parameter: what,
            reason: format!(
                "{} size classes, more than the limit of {MAX_CLASSES} (a laser-diffraction distribution has about 100 bins; pair statistics grow as the square)",
                pairs.len()
            ),
        });
    }
    let mut sum = 0.0;
    for &(d, f) in pairs {
        // Number fractions divide by d³: beyond 1e±100 m it over- or underflows.
        if !(d.is_finite() && (1e-100..=1e100).contains(&d)) {
            return Err(PackingError::OutOfRange {
                parameter: "diameter_m",
                value: d,
                valid: "in [1e-100, 1e100] m",
            });
        }
        if !(f.is_finite() && f >= 0.0) {
            return Err(PackingError::OutOfRange {
                parameter: what,
                value: f,
                valid: ">= 0 and finite",
            });
        }
        sum += f;
    }
    if !(sum > 0.0) {
        return Err(PackingError::Invalid {
            parameter: what,
            reason: "the fractions sum to 0".into(),
        });
    }
    Ok(())
}

fn normalise(weights: Vec<f64>) -> Vec<f64> {
    let s: f64 = weights.iter().sum();
    weights.into_iter().map(|w| w / s).collect()
}

impl SizeDistribution {
    /// From (diameter, number fraction) pairs; fractions are normalised to sum to 1.
    ///
    /// # Formula
    /// n_i = w_i/Σw.
    ///
    /// # References
    /// T. Allen, *Particle Size Measurement* (5th ed.), ch. 4.
    ///
    /// ```
    /// # use cohesion_packing::psd::SizeDistribution;
    /// let d = SizeDistribution::from_number_fractions(&[(1e-6, 1.0), (2e-6, 1.0)]).unwrap();
    /// assert_eq!(d.number_fractions(), &[0.5, 0.5]);
    /// ```
    pub fn from_number_fractions(pairs: &[(f64, f64)]) -> Result<Self, PackingError> {
        check_classes(pairs, "number_fraction")?;
        Ok(Self {
            diameters_m: pairs.iter().map(|p| p.0).collect(),
            number_fractions: normalise(pairs.iter().map(|p| p.1).collect()),
        })
    }

    /// From (diameter, mass fraction) pairs of one solid density.
    ///
    /// # Formula
    /// n_i ∝ x_i/d_i³ (mass = volume × density, volume ∝ d³).
    ///
    /// # References
    /// T. Allen, *Particle Size Measurement*, ch. 4.
    ///
    /// ```
    /// # use cohesion_packing::psd::SizeDistribution;
    /// let d = SizeDistribution::from_mass_fractions(&[(1e-6, 0.5), (2e-6, 0.5)]).unwrap();
    /// assert!((d.number_fractions()[0] - 8.0 / 9.0).abs() < 1e-15);
    /// assert!((d.mass_fractions()[1] - 0.5).abs() < 1e-15);
    /// ```
    pub fn from_mass_fractions(pairs: &[(f64, f64)]) -> Result<Self, PackingError> {
        check_classes(pairs, "mass_fraction")?;
        Ok(Self {
            diameters_m: pairs.iter().map(|p| p.0).collect(),
            number_fractions: normalise(pairs.iter().map(|&(d, x)| x / (d * d * d)).collect()),
        })
    }

    /// From (diameter, surface fraction) pairs.
    ///
    /// # Formula
    /// n_i ∝ s_i/d_i².
    ///
    /// # References
    /// T. Allen, *Particle Size Measurement*, ch. 4.
    ///
    /// ```
    /// # use cohesion_packing::psd::SizeDistribution;
    /// let d = SizeDistribution::from_surface_fractions(&[(1e-6, 0.5), (2e-6, 0.5)]).unwrap();
    /// assert!((d.surface_fractions()[0] - 0.5).abs() < 1e-15);
    /// ```
    pub fn from_surface_fractions(pairs: &[(f64, f64)]) -> Result<Self, PackingError> {
        check_classes(pairs, "surface_fraction")?;
        Ok(Self {
            diameters_m: pairs.iter().map(|p| p.0).collect(),
            number_fractions: normalise(pairs.iter().map(|&(d, s)| s / (d * d)).collect()),
        })
    }

    /// A bimodal mixture by weight fraction of fines.
    ///
    /// ```
    /// # use cohesion_packing::psd::SizeDistribution;
    /// let d = SizeDistribution::bimodal(45e-6, 130e-6, 0.6).unwrap();
    /// assert!((d.mass_fractions()[0] - 0.6).abs() < 1e-14);
    /// ```
    pub fn bimodal(
        fine_m: f64,
        coarse_m: f64,
        fines_mass_fraction: f64,
    ) -> Result<Self, PackingError> {
        if !(fines_mass_fraction.is_finite() && (0.0..=1.0).contains(&fines_mass_fraction)) {
            return Err(PackingError::OutOfRange {
                parameter: "fines_mass_fraction",
                value: fines_mass_fraction,
                valid: "in [0, 1]",
            });
        }
        Self::from_mass_fractions(&[
            (fine_m, fines_mass_fraction),
            (coarse_m, 1.0 - fines_mass_fraction),
        ])
    }

    /// A log-normal distribution by mass, discretised into `classes` geometric classes over
    /// ±`span` geometric standard deviations.
    ///
    /// # Formula
    /// Mass density in ln d: exp(−(ln(d/d₅₀))²/(2 ln²σ_g)); class i at
    /// ln d_i = ln d₅₀ + ln σ_g·span·(2i/(k−1) − 1), mass fraction ∝ the density there (equal
    /// steps in ln d).
    ///
    /// # References
    /// T. Allen, *Particle Size Measurement*, §4.8.
    ///
    /// ```
    /// # use cohesion_packing::psd::SizeDistribution;
    /// let d = SizeDistribution::log_normal_by_mass(50e-6, 1.5, 21, 3.0).unwrap();
    /// let m = d.mass_fractions();
    /// assert!((m[10] - m.iter().cloned().fold(0.0, f64::max)).abs() < 1e-15);
    /// assert!((d.diameters_m()[10] / 50e-6 - 1.0).abs() < 1e-12);
    /// ```
    pub fn log_normal_by_mass(
        median_m: f64,
        geometric_sd: f64,
        classes: usize,
        span: f64,
    ) -> Result<Self, PackingError> {
        if !(median_m.is_finite() && median_m > 0.0) {
            return Err(PackingError::OutOfRange {
                parameter: "median_m",
                value: median_m,
                valid: "> 0 and finite",
            });
        }
        if !(geometric_sd.is_finite() && geometric_sd > 1.0) {
            return Err(PackingError::OutOfRange {
                parameter: "geometric_sd",
                value: geometric_sd,
                valid: "> 1 and finite",
            });
        }
        if !(span.is_finite() && span > 0.0) {
            return Err(PackingError::OutOfRange {
                parameter: "span",
                value: span,
                valid: "> 0 and finite",
            });
        }
        let k = classes.max(1);
        let ls = geometric_sd.ln();
        let pairs: Vec<(f64, f64)> = (0..k)
            .map(|i| {
                let u = if k == 1 {
                    0.0
                } else {
                    span * (2.0 * i as f64 / (k - 1) as f64 - 1.0)
                };
                (median_m * (u * ls).exp(), (-0.5 * u * u).exp())
            })
            .collect();
        Self::from_mass_fractions(&pairs)
    }

    /// A Rosin–Rammler (Weibull) distribution by mass, discretised into `classes` classes.
    ///
    /// # Formula
    /// Cumulative mass finer R(d) = 1 − exp(−(d/d′)ⁿ); classes between the 0.5 % and 99.5 %
    /// points, equally spaced in ln d, each with the mass between its class edges.
    ///
    /// # References
    /// P. Rosin, E. Rammler, J. Inst. Fuel 7 (1933) 29.
    ///
    /// ```
    /// # use cohesion_packing::psd::SizeDistribution;
    /// let d = SizeDistribution::rosin_rammler(100e-6, 3.0, 30).unwrap();
    /// assert!((d.mass_fractions().iter().sum::<f64>() - 1.0).abs() < 1e-12);
    /// ```
    pub fn rosin_rammler(size_m: f64, spread: f64, classes: usize) -> Result<Self, PackingError> {
        if !(size_m.is_finite() && size_m > 0.0) {
            return Err(PackingError::OutOfRange {
                parameter: "size_m",
                value: size_m,
                valid: "> 0 and finite",
            });
        }
        if !(spread.is_finite() && spread > 0.0) {
            return Err(PackingError::OutOfRange {
                parameter: "spread",
                value: spread,
                valid: "> 0 and finite",
            });
        }
        let k = classes.max(1);
        let quantile = |p: f64| size_m * (-(1.0 - p).ln()).powf(1.0 / spread);
        let (lo, hi) = (quantile(0.005).ln(), quantile(0.995).ln());
        let cdf = |d: f64| 1.0 - (-(d / size_m).powf(spread)).exp();
        let pairs: Vec<(f64, f64)> = (0..k)
            .map(|i| {
                let a = lo + (hi - lo) * i as f64 / k as f64;
                let b = lo + (hi - lo) * (i + 1) as f64 / k as f64;
                (((a + b) / 2.0).exp(), cdf(b.exp()) - cdf(a.exp()))
            })
            .collect();
        Self::from_mass_fractions(&pairs)
    }

    /// Class diameters (m).
    pub fn diameters_m(&self) -> &[f64] {
        &self.diameters_m
    }

    /// Number fractions.
    pub fn number_fractions(&self) -> &[f64] {
        &self.number_fractions
    }

    /// (diameter m, number fraction) of every class: the classes a packing generator takes
    /// (`JammingOptions::classes`).
    ///
    /// ```
    /// # use cohesion_packing::psd::SizeDistribution;
    /// let d = SizeDistribution::from_mass_fractions(&[(1e-5, 0.5), (2e-5, 0.5)]).unwrap();
    /// let c = d.number_classes();
    /// assert_eq!(c[1].0, 2e-5);
    /// assert!((c[0].1 - 8.0 / 9.0).abs() < 1e-15);
    /// ```
    pub fn number_classes(&self) -> Vec<(f64, f64)> {
        self.diameters_m
            .iter()
            .copied()
            .zip(self.number_fractions.iter().copied())
            .collect()
    }

    /// Mass (volume) fractions, x_i ∝ n_i d_i³.
    pub fn mass_fractions(&self) -> Vec<f64> {
        normalise(
            self.diameters_m
                .iter()
                .zip(&self.number_fractions)
                .map(|(d, n)| n * d * d * d)
                .collect(),
        )
    }

    /// Surface fractions, s_i ∝ n_i d_i².
    pub fn surface_fractions(&self) -> Vec<f64> {
        normalise(
            self.diameters_m
                .iter()
                .zip(&self.number_fractions)
                .map(|(d, n)| n * d * d)
                .collect(),
        )
    }

    /// Moment M_k = Σ n_i d_iᵏ.
    pub fn moment(&self, k: i32) -> f64 {
        self.diameters_m
            .iter()
            .zip(&self.number_fractions)
            .map(|(d, n)| n * d.powi(k))
            .sum()
    }

    /// Number-mean diameter M₁ (m).
    pub fn number_mean_diameter_m(&self) -> f64 {
        self.moment(1)
    }

    /// Sauter mean diameter d₃₂ = M₃/M₂ (m).
    pub fn sauter_mean_diameter_m(&self) -> f64 {
        self.moment(3) / self.moment(2)
    }
}
