//! What LIGGGHTS-PUBLIC 3.8's `easo/capillary/viscous` does with its inputs, as read from its
//! source and confirmed by `dem pair` (docs/liggghts.md): the bond volume of two spheres from
//! their liquid content, the contact angle it takes from the per-type angles, the rounding of
//! the content, and the smallest bridge it computes.

/// The 4/3 of the engine's sphere volume, as its source writes it (1333.333333 / 1000).
pub const ENGINE_FOUR_THIRDS: f64 = 1.333333333;

/// Bridges below this liquid volume (m³) get no force from the engine (its `volBond1000 <
/// 1e-14` in litres).
pub const ENGINE_SMALLEST_BRIDGE_M3: f64 = 1e-17;

/// Insertion regions below this volume (m³) are refused by the engine (`Region::volume_mc`'s
/// absolute `1e-10` in SI units: "Unable to calculate region volume").
pub const ENGINE_SMALLEST_REGION_M3: f64 = 1e-10;

/// The bridge volume (m³) of LIGGGHTS' `easo/capillary/viscous` per unit liquid content of the
/// spheres, with the sphere volume's 4/3 as given (`four_thirds`).
///
/// # Formula
/// V/c = ½V₁(1 − √(1 − R₂²/(R₁+R₂)²)) + ½V₂(1 − √(1 − R₁²/(R₁+R₂)²)), Vᵢ = (4/3)πRᵢ³: each
/// sphere gives half the liquid of the cap its neighbour subtends.
///
/// # References
/// Shi & McCarthy, Powder Technol. 184 (2008) 64 (the liquid-transfer split);
/// LIGGGHTS-PUBLIC 3.8, `cohesion_model_easo_capillary_viscous.h` (as implemented).
pub fn bond_volume_per_content(r1_m: f64, r2_m: f64, four_thirds: f64) -> f64 {
    let s = r1_m + r2_m;
    let part = |ri: f64, rj: f64| {
        0.5 * four_thirds
            * std::f64::consts::PI
            * ri.powi(3)
            * (1.0 - (1.0 - rj * rj / (s * s)).sqrt())
    };
    part(r1_m, r2_m) + part(r2_m, r1_m)
}

/// The per-type contact angle (degrees) that makes the engine use `theta_rad`: it takes
/// ½θ₁θ₂ of the per-type angles read in degrees and turned into radians (its manual says the
/// mean), so equal types need √(2θ).
pub fn type_angle_deg(theta_rad: f64) -> f64 {
    (2.0 * theta_rad).sqrt().to_degrees()
}

/// The liquid content as the engine keeps it: it hands the content to its transport equation
/// through printf's `%e`, 7 significant digits.
pub fn engine_rounded_content(content: f64) -> f64 {
    format!("{content:.6e}").parse().unwrap_or(content)
}

/// Lian's rupture distance (m) as the engine computes it: (1 + θ/2)·V^(1/3).
pub fn engine_rupture_m(volume_m3: f64, theta_rad: f64) -> f64 {
    (1.0 + 0.5 * theta_rad) * volume_m3.cbrt()
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn equal_spheres_bond_volume_is_the_cap_fraction_of_one_sphere() {
        // Equal spheres: each gives half of 1 - sqrt(3)/2 of its liquid, so together one such
        // share of one sphere's liquid.
        let r = 25e-6;
        let v = bond_volume_per_content(r, r, 4.0 / 3.0);
        let sphere = 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
        let expected = sphere * (1.0 - 3f64.sqrt() / 2.0);
        assert!((v / expected - 1.0).abs() < 1e-14, "{v} {expected}");
    }

    #[test]
    fn the_type_angle_gives_the_asked_angle_through_half_the_product() {
        for deg in [0.0f64, 10.0, 20.0, 40.0, 80.0] {
            let t = deg.to_radians();
            let a = type_angle_deg(t).to_radians();
            assert!((0.5 * a * a - t).abs() < 1e-15);
        }
    }

    #[test]
    fn the_content_keeps_seven_digits() {
        assert_eq!(engine_rounded_content(0.026315789473684), 0.02631579);
    }
}
