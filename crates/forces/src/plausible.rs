//! Plausible ranges of physical inputs, beside their valid ranges.
//!
//! A value can be valid (the law is defined there) and still almost certainly a slip: a particle
//! diameter of 50 m meant as 50 µm, a surface tension of 30 N/m meant as 30 mN/m, a temperature
//! of 20 K meant as 20 °C. [`Quantity::check`] names such a value, the range in which the
//! quantity lies for powders and liquids met in practice, and the slip that would bring it there
//! ("50 m: did you mean 50e-6 m (µm)?"). It never changes the value: the caller reports the
//! warning next to the result.
//!
//! # References
//! The ranges are those of the handbooks the models come from: particle sizes of cohesive
//! powders (Schulze, *Powders and Bulk Solids*, 2008, ch. 1: below ~100 µm cohesive, powders
//! 0.1 µm–10 mm); surface tensions of liquids at room temperature (from ~10 mN/m for
//! fluorocarbons to 0.485 N/m for mercury, CRC Handbook); Hamaker constants of solids and liquids
//! (Israelachvili, *Intermolecular and Surface Forces*, 3rd ed., Table 13.2: 0.1–50 × 10⁻²⁰ J).

/// A physical input with a plausible range and the unit slips worth naming.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quantity {
    /// The parameter name as the user gave it (`particles.diameter_m`, `r1_m`).
    pub name: &'static str,
    /// The plausible range, in SI, of the magnitude (negative values are checked by magnitude
    /// where the quantity may be negative, e.g. a repulsive Hamaker constant).
    pub low: f64,
    /// Upper end of the plausible range (SI).
    pub high: f64,
    /// The SI unit, for messages (`m`, `N/m`).
    pub unit: &'static str,
    /// The slips to name: a value outside the range that `value × factor` brings inside was
    /// probably given in `unit_name`.
    pub slips: &'static [Slip],
    /// Whether the quantity may be negative (a repulsive Hamaker constant): its magnitude is
    /// checked then; otherwise a negative value is left to the range check that refuses it.
    pub signed: bool,
}

/// A unit slip: the value was probably given in another unit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Slip {
    /// Given in a unit that is `factor` SI units (µm: 1e-6; kPa: 1e3); `exponent` is the
    /// power of ten written in the suggestion (`50e-6`).
    Scale {
        /// SI units per given unit.
        factor: f64,
        /// The power of ten of `factor`, as written in the hint.
        exponent: i32,
        /// The unit the value was probably given in.
        unit_name: &'static str,
    },
    /// Degrees Celsius given for kelvin.
    Celsius,
}

/// Length slips: µm, mm, nm.
const LENGTH_SLIPS: &[Slip] = &[
    Slip::Scale {
        factor: 1e-6,
        exponent: -6,
        unit_name: "µm",
    },
    Slip::Scale {
        factor: 1e-3,
        exponent: -3,
        unit_name: "mm",
    },
    Slip::Scale {
        factor: 1e-9,
        exponent: -9,
        unit_name: "nm",
    },
];

impl Quantity {
    /// A particle diameter: 0.1 µm–10 mm.
    pub const fn particle_diameter(name: &'static str) -> Self {
        Self {
            name,
            low: 1e-7,
            high: 1e-2,
            unit: "m",
            slips: LENGTH_SLIPS,
            signed: false,
        }
    }

    /// A particle radius: 0.05 µm–5 mm.
    pub const fn particle_radius(name: &'static str) -> Self {
        Self {
            name,
            low: 5e-8,
            high: 5e-3,
            unit: "m",
            slips: LENGTH_SLIPS,
            signed: false,
        }
    }

    /// A surface roughness, asperity spacing or closest approach: 0.01 nm–10 µm.
    pub const fn surface_length(name: &'static str) -> Self {
        Self {
            name,
            low: 1e-11,
            high: 1e-5,
            unit: "m",
            slips: LENGTH_SLIPS,
            signed: false,
        }
    }

    /// A surface-to-surface separation of two particles: 0 (contact) or 0.1 nm–1 mm.
    pub const fn separation(name: &'static str) -> Self {
        Self {
            name,
            low: 1e-10,
            high: 1e-3,
            unit: "m",
            slips: LENGTH_SLIPS,
            signed: false,
        }
    }

    /// A surface tension: 1 mN/m–0.6 N/m.
    pub const fn surface_tension(name: &'static str) -> Self {
        Self {
            name,
            low: 1e-3,
            high: 0.6,
            unit: "N/m",
            slips: &[Slip::Scale {
                factor: 1e-3,
                exponent: -3,
                unit_name: "mN/m",
            }],
            signed: false,
        }
    }

    /// A Hamaker constant (by magnitude: it may be negative): 1e-21–1e-18 J.
    pub const fn hamaker(name: &'static str) -> Self {
        Self {
            name,
            low: 1e-21,
            high: 1e-18,
            unit: "J",
            slips: &[
                Slip::Scale {
                    factor: 1e-20,
                    exponent: -20,
                    unit_name: "units of 1e-20 J",
                },
                Slip::Scale {
                    factor: 1e-21,
                    exponent: -21,
                    unit_name: "zJ",
                },
            ],
            signed: true,
        }
    }

    /// A temperature: 200–600 K.
    pub const fn temperature(name: &'static str) -> Self {
        Self {
            name,
            low: 200.0,
            high: 600.0,
            unit: "K",
            slips: &[Slip::Celsius],
            signed: false,
        }
    }

    /// A solid or liquid density: 500–25 000 kg/m³.
    pub const fn density(name: &'static str) -> Self {
        Self {
            name,
            low: 500.0,
            high: 25_000.0,
            unit: "kg/m3",
            slips: &[Slip::Scale {
                factor: 1e3,
                exponent: 3,
                unit_name: "g/cm3",
            }],
            signed: false,
        }
    }

    /// A dynamic viscosity of a binder liquid: 0.1 mPa s–10 kPa s.
    pub const fn viscosity(name: &'static str) -> Self {
        Self {
            name,
            low: 1e-4,
            high: 1e4,
            unit: "Pa s",
            slips: &[Slip::Scale {
                factor: 1e-3,
                exponent: -3,
                unit_name: "mPa s (cP)",
            }],
            signed: false,
        }
    }

    /// A consolidation stress of a shear test or a silo: 10 Pa–10 MPa.
    pub const fn stress(name: &'static str) -> Self {
        Self {
            name,
            low: 10.0,
            high: 1e7,
            unit: "Pa",
            slips: &[Slip::Scale {
                factor: 1e3,
                exponent: 3,
                unit_name: "kPa",
            }],
            signed: false,
        }
    }

    /// The warning for `value`, or `None` when it is plausible (0 counts as plausible for
    /// quantities whose valid range includes it, such as a separation at contact).
    ///
    /// ```
    /// use cohesion_forces::plausible::Quantity;
    /// let d = Quantity::particle_diameter("particles.diameter_m");
    /// assert!(d.check(50e-6).is_none());
    /// let w = d.check(50.0).unwrap();
    /// assert!(w.contains("particles.diameter_m = 50 m") && w.contains("did you mean 50e-6 m (µm)?"), "{w}");
    /// let t = Quantity::temperature("temperature_k").check(20.0).unwrap();
    /// assert!(t.contains("20 °C = 293.15 K"), "{t}");
    /// ```
    pub fn check(&self, value: f64) -> Option<String> {
        let magnitude = value.abs();
        // A negative value of a quantity that cannot be negative is the range check's to refuse.
        let negative_refused = value < 0.0 && !self.signed;
        if !value.is_finite() || magnitude == 0.0 || negative_refused || self.contains(magnitude) {
            return None;
        }
        let side = if magnitude < self.low {
            "below"
        } else {
            "above"
        };
        let unit = if self.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", self.unit)
        };
        let mut message = format!(
            "{} = {}{unit} is {side} the plausible range {} to {}{unit}",
            self.name,
            short(value),
            short(self.low),
            short(self.high),
        );
        if let Some(hint) = self.slip_hint(value) {
            message.push_str(": ");
            message.push_str(&hint);
        }
        Some(message)
    }

    fn contains(&self, magnitude: f64) -> bool {
        magnitude >= self.low && magnitude <= self.high
    }

    fn slip_hint(&self, value: f64) -> Option<String> {
        self.slips.iter().find_map(|slip| match *slip {
            Slip::Scale {
                factor,
                exponent,
                unit_name,
            } => self.contains((value * factor).abs()).then(|| {
                format!(
                    "did you mean {}e{exponent} {} ({unit_name})?",
                    short(value),
                    self.unit
                )
            }),
            Slip::Celsius => {
                let kelvin = value + 273.15;
                self.contains(kelvin)
                    .then(|| format!("did you mean {} °C = {kelvin} K?", short(value)))
            }
        })
    }
}

/// `v` written briefly: `50`, `0.5`, `1e-300` (no 300-digit decimals).
fn short(v: f64) -> String {
    crate::error::brief(v)
}

/// A bridge volume beside the particle: a bridge holds far less liquid than a particle
/// (V/R³ ≤ 0.1 over the exact solver's whole domain); a volume of the order of the particle's or
/// larger was probably given in µm³.
///
/// ```
/// # use cohesion_forces::plausible::bridge_volume_warning;
/// assert!(bridge_volume_warning(1e-18, 10e-6).is_none());
/// let w = bridge_volume_warning(5.0, 10e-6).unwrap();
/// assert!(w.contains("did you mean 5e-18 m3"), "{w}");
/// ```
pub fn bridge_volume_warning(volume_m3: f64, radius_m: f64) -> Option<String> {
    let ratio = volume_m3 / radius_m.powi(3);
    if !(ratio.is_finite() && ratio > 0.1) {
        return None;
    }
    let hint = if (1e-9..=0.1).contains(&(volume_m3 * 1e-18 / radius_m.powi(3))) {
        format!(": did you mean {volume_m3}e-18 m3 (µm³)?")
    } else {
        String::new()
    };
    Some(format!(
        "volume_m3 = {volume_m3:e} m3 is {ratio:.3e} times the cube of the smaller radius: a pendular bridge holds far less liquid than its particle (V/R³ <= 0.1){hint}"
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_slips_of_the_issue_are_named() {
        let gamma = Quantity::surface_tension("binder.surface_tension_n_m");
        let w = gamma.check(30.0).unwrap();
        assert!(w.contains("did you mean 30e-3 N/m (mN/m)?"), "{w}");
        assert!(gamma.check(0.072).is_none());
        let r = Quantity::particle_radius("r1_m").check(10.0).unwrap();
        assert!(
            r.contains("r1_m = 10 m is above") && r.contains("10e-6 m (µm)"),
            "{r}"
        );
        let a = Quantity::hamaker("hamaker_j");
        assert!(a.check(-6.5e-20).is_none(), "repulsion is plausible");
        assert!(a.check(6.5).unwrap().contains("6.5e-20 J"));
        let s = Quantity::stress("stress.major_principal_stress_pa");
        assert!(s.check(2.0).unwrap().contains("2e3 Pa (kPa)"));
        // No slip that fits: the range alone.
        let w = Quantity::temperature("t").check(5000.0).unwrap();
        assert!(
            w.ends_with("200 to 600 K") || w.contains("above the plausible range"),
            "{w}"
        );
        assert!(!w.contains("did you mean"), "{w}");
    }

    #[test]
    fn zero_and_non_finite_values_are_left_to_the_range_checks() {
        let h = Quantity::separation("separation_m");
        assert!(h.check(0.0).is_none());
        assert!(h.check(f64::NAN).is_none());
        assert!(h.check(1e-300).unwrap().contains("1e-300 m"));
    }
}
