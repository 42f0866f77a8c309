//! Contact angles stored with their cosine and sine computed accurately.
//!
//! `cos θ` from degrees loses all relative accuracy near 90° if computed as `cos(θ·π/180)`,
//! because `π/2` is not representable. Here `cos θ = sin(90° − θ)`, where the subtraction is exact,
//! so `cos(89.9999999°)` keeps its full precision. The same trick gives `sin θ` near 180°.

use crate::error::{ForceError, Result};

/// A solid–liquid contact angle θ in `[0°, 180°]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactAngle {
    radians: f64,
    cos: f64,
    sin: f64,
}

impl ContactAngle {
    /// θ = 0 (perfect wetting).
    pub const ZERO: Self = Self {
        radians: 0.0,
        cos: 1.0,
        sin: 0.0,
    };

    /// From degrees, accurate near 0°, 90° and 180°.
    ///
    /// ```
    /// # use cohesion_forces::ContactAngle;
    /// let a = ContactAngle::from_degrees(89.9999999).unwrap();
    /// // 90 − θ is exact in f64 (Sterbenz), so this is cos θ to full precision:
    /// let exact = (90.0 - 89.9999999_f64).to_radians().sin();
    /// assert_eq!(a.cos(), exact);
    /// // The naive form keeps only about nine digits here.
    /// let naive = 89.9999999_f64.to_radians().cos();
    /// assert!((naive - exact).abs() > 1e-9 * exact);
    /// assert!(ContactAngle::from_degrees(181.0).is_err());
    /// ```
    pub fn from_degrees(degrees: f64) -> Result<Self> {
        if !(degrees.is_finite() && (0.0..=180.0).contains(&degrees)) {
            return Err(ForceError::OutOfRange {
                parameter: "contact_angle_deg",
                value: degrees,
                valid: "in [0, 180]",
            });
        }
        let complement = (90.0 - degrees).to_radians();
        let cos = complement.sin();
        let sin = if degrees <= 90.0 {
            degrees.to_radians().sin()
        } else {
            (180.0 - degrees).to_radians().sin()
        };
        Ok(Self {
            radians: degrees.to_radians(),
            cos,
            sin,
        })
    }

    /// From radians in `[0, π]`.
    pub fn from_radians(radians: f64) -> Result<Self> {
        if !(radians.is_finite() && (0.0..=core::f64::consts::PI).contains(&radians)) {
            return Err(ForceError::OutOfRange {
                parameter: "contact_angle_rad",
                value: radians,
                valid: "in [0, pi]",
            });
        }
        let half_pi = core::f64::consts::FRAC_PI_2;
        Ok(Self {
            radians,
            cos: (half_pi - radians).sin(),
            sin: if radians <= half_pi {
                radians.sin()
            } else {
                (core::f64::consts::PI - radians).sin()
            },
        })
    }

    /// θ in radians.
    pub fn radians(self) -> f64 {
        self.radians
    }

    /// θ in degrees.
    pub fn degrees(self) -> f64 {
        self.radians.to_degrees()
    }

    /// cos θ.
    pub fn cos(self) -> f64 {
        self.cos
    }

    /// sin θ.
    pub fn sin(self) -> f64 {
        self.sin
    }

    /// sin(θ + α) by the addition theorem, for a filling angle α.
    pub fn sin_plus(self, alpha: f64) -> f64 {
        self.sin * alpha.cos() + self.cos * alpha.sin()
    }

    /// cos(θ + α) by the addition theorem, for a filling angle α.
    pub fn cos_plus(self, alpha: f64) -> f64 {
        self.cos * alpha.cos() - self.sin * alpha.sin()
    }

    /// 1 − cos θ = 2 sin²(θ/2), without cancellation at small θ.
    pub fn one_minus_cos(self) -> f64 {
        let s = (0.5 * self.radians).sin();
        2.0 * s * s
    }
}
