//! Shear-cell analysis against synthetic Mohr–Coulomb data.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

use cohesion::perc::comparators::mohr_coulomb::{
    fc_from_cohesion_pa, fc_from_tensile_pa, tensile_from_cohesion_pa,
};
use cohesion::perc::shear_cell::{ShearPoint, analyse, analyse_consolidation, preshear_circle};
use proptest::prelude::*;

/// A consolidation with locus τ = c + σ tanφ and its σ₁ circle centred at s. The preshear point
/// lies on that circle at 75° from the σ axis, right of the tangent point (at 90° + φ) and so
/// just below the locus, as in a real test; exactly at the tangent point σ₁ would depend on the
/// square root of rounding errors. Failure points at fractions of the tangent point's σ.
fn synthetic(
    c: f64,
    phi_deg: f64,
    s: f64,
    fractions: &[f64],
    noise: &[f64],
) -> (Vec<ShearPoint>, f64) {
    let m = phi_deg.to_radians().tan();
    let r = (c + m * s) / (1.0 + m * m).sqrt();
    let sin = phi_deg.to_radians().sin();
    let psi = 75f64.to_radians();
    let (sigma_p, tau_p) = (s + r * psi.cos(), r * psi.sin());
    let sigma_t = s - r * sin;
    let mut pts: Vec<ShearPoint> = fractions
        .iter()
        .enumerate()
        .map(|(i, f)| ShearPoint {
            normal_stress_pa: f * sigma_t,
            shear_stress_pa: c + m * f * sigma_t + noise.get(i).copied().unwrap_or(0.0),
            preshear: false,
            line: i as u64 + 2,
        })
        .collect();
    pts.push(ShearPoint {
        normal_stress_pa: sigma_p,
        shear_stress_pa: tau_p,
        preshear: true,
        line: 99,
    });
    (pts, s + r)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn recovers_cohesion_angle_fc_and_sigma1(c in 10.0..5000.0f64, phi in 15.0..50.0f64, scale in 1.5..20.0f64) {
        let s = scale * c / phi.to_radians().tan().max(0.1) + 3.0 * c;
        let (pts, sigma1) = synthetic(c, phi, s, &[0.2, 0.4, 0.6, 0.8], &[]);
        let r = analyse_consolidation("1", &pts).unwrap();
        prop_assert!((r.cohesion_pa / c - 1.0).abs() < 1e-9);
        prop_assert!((r.yield_locus_angle_deg / phi - 1.0).abs() < 1e-9);
        let fc = fc_from_cohesion_pa(c, phi.to_radians());
        prop_assert!((r.fc_pa / fc - 1.0).abs() < 1e-9);
        prop_assert!((r.sigma1_pa / sigma1 - 1.0).abs() < 1e-9, "{} vs {}", r.sigma1_pa, sigma1);
        prop_assert!(r.effective_angle_deg > r.yield_locus_angle_deg);
        prop_assert!((r.ffc.unwrap() - sigma1 / fc).abs() < 1e-9 * sigma1 / fc);
    }

    #[test]
    fn mohr_coulomb_identities(c in 1.0..1e5f64, phi in 0.0..1.4f64) {
        let fc = fc_from_cohesion_pa(c, phi);
        let st = tensile_from_cohesion_pa(c, phi);
        prop_assert!((fc / st - (1.0 + phi.sin()) / (1.0 - phi.sin())).abs() < 1e-9 * fc / st);
        prop_assert!((fc_from_tensile_pa(st, phi) / fc - 1.0).abs() < 1e-12);
        // The circle through the origin tangent to the locus has diameter f_c.
        let m = phi.tan();
        let distance = (c + m * fc / 2.0) / (1.0 + m * m).sqrt();
        prop_assert!((distance / (fc / 2.0) - 1.0).abs() < 1e-9);
    }

    #[test]
    fn invariant_to_row_order_and_scaling(c in 10.0..5000.0f64, phi in 15.0..50.0f64, k in 0.01..100.0f64, seed in 0u64..1000) {
        let s = 4.0 * c / phi.to_radians().tan() + 3.0 * c;
        let noise = [0.01 * c, -0.02 * c, 0.015 * c, -0.005 * c, 0.0];
        let (pts, _) = synthetic(c, phi, s, &[0.15, 0.35, 0.55, 0.7, 0.85], &noise);
        let base = analyse_consolidation("a", &pts).unwrap();
        let mut shuffled = pts.clone();
        let n = shuffled.len();
        for i in 0..n { shuffled.swap(i, (seed as usize * 7 + i * 3) % n); }
        let again = analyse_consolidation("a", &shuffled).unwrap();
        prop_assert!((again.fc_pa / base.fc_pa - 1.0).abs() < 1e-12);
        prop_assert!((again.sigma1_pa / base.sigma1_pa - 1.0).abs() < 1e-12);
        let scaled: Vec<ShearPoint> = pts.iter().map(|p| ShearPoint { normal_stress_pa: k * p.normal_stress_pa, shear_stress_pa: k * p.shear_stress_pa, ..*p }).collect();
        let sc = analyse_consolidation("a", &scaled).unwrap();
        prop_assert!((sc.fc_pa / (k * base.fc_pa) - 1.0).abs() < 1e-9);
        prop_assert!((sc.ffc.unwrap() / base.ffc.unwrap() - 1.0).abs() < 1e-9);
        prop_assert!((sc.yield_locus_angle_deg - base.yield_locus_angle_deg).abs() < 1e-9);
    }
}

/// A deterministic normal(0, 1) stream (xorshift + Box–Muller), so the test is reproducible.
struct Normal(u64);
impl Normal {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        ((self.0 >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
    fn next(&mut self) -> f64 {
        let (u, v) = (self.uniform(), self.uniform());
        (-2.0 * u.ln()).sqrt() * (2.0 * std::f64::consts::PI * v).cos()
    }
}

#[test]
fn confidence_intervals_cover_the_truth_at_their_stated_rate() {
    let (c, phi) = (800.0, 32.0_f64);
    let truth = fc_from_cohesion_pa(c, phi.to_radians());
    let mut rng = Normal(0x9E37_79B9_7F4A_7C15);
    let trials = 2000;
    let mut covered = 0;
    for _ in 0..trials {
        let noise: Vec<f64> = (0..6).map(|_| 25.0 * rng.next()).collect();
        let s = 6.0 * c;
        let (pts, _) = synthetic(c, phi, s, &[0.15, 0.3, 0.45, 0.6, 0.75, 0.9], &noise);
        let r = analyse_consolidation("1", &pts).unwrap();
        if r.fc_ci_pa[0] <= truth && truth <= r.fc_ci_pa[1] {
            covered += 1;
        }
    }
    let rate = covered as f64 / trials as f64;
    // 95 % nominal; the delta method is first order, and 2000 trials have a 0.5 % standard error.
    assert!((0.93..=0.97).contains(&rate), "coverage {rate}");
}

#[test]
fn bad_data_is_rejected_naming_the_row() {
    let (mut pts, _) = synthetic(500.0, 30.0, 4000.0, &[0.3, 0.6], &[]);
    pts[1].normal_stress_pa = 1e6;
    let e = analyse_consolidation("1", &pts).unwrap_err().to_string();
    assert!(
        e.contains("line 3") && e.contains("not below the preshear"),
        "{e}"
    );
    let (pts, _) = synthetic(500.0, 30.0, 4000.0, &[0.5], &[]);
    assert!(
        analyse_consolidation("1", &pts)
            .unwrap_err()
            .to_string()
            .contains("at least 2")
    );
    let (mut pts, _) = synthetic(500.0, 30.0, 4000.0, &[0.3, 0.5, 0.7], &[]);
    pts[2].shear_stress_pa = 0.0;
    let e = analyse_consolidation("1", &pts).unwrap_err().to_string();
    assert!(e.contains("line 4") && e.contains("non-monotone"), "{e}");
    let (mut pts, _) = synthetic(500.0, 30.0, 4000.0, &[0.3, 0.5], &[]);
    pts[0].shear_stress_pa = f64::NAN;
    assert!(
        analyse_consolidation("1", &pts)
            .unwrap_err()
            .to_string()
            .contains("finite")
    );
}

#[test]
fn flow_function_of_a_linear_synthetic_powder() {
    // Consolidations whose f_c = 0.2 σ₁ + 300 exactly are recovered.
    let mut all = Vec::new();
    let phi = 30.0f64;
    for (k, s) in [2000.0, 4000.0, 8000.0].iter().enumerate() {
        // Choose c so that f_c = 0.2 σ₁ + 300 for a circle centred at s.
        let m = phi.to_radians().tan();
        let g = 2.0 * phi.to_radians().cos() / (1.0 - phi.to_radians().sin());
        // σ₁ = s + (c + m s)/√(1+m²) and f_c = g c  →  g c = 0.2 (s + (c + m s)/√(1+m²)) + 300.
        let q = (1.0 + m * m).sqrt();
        let c = (0.2 * (s + m * s / q) + 300.0) / (g - 0.2 / q);
        let (pts, _) = synthetic(c, phi, *s, &[0.2, 0.5, 0.8], &[]);
        all.extend(pts.into_iter().map(|p| (format!("c{k}"), p)));
    }
    let r = analyse(&all).unwrap();
    let ff = r.flow_function.unwrap();
    assert!(
        (ff.slope - 0.2).abs() < 1e-9 && (ff.intercept_pa - 300.0).abs() < 1e-6,
        "{ff:?}"
    );
    assert_eq!(r.consolidations.len(), 3);
}

#[test]
fn preshear_point_on_the_locus_is_the_tangent_point() {
    let (c, m) = (100.0, 0.6_f64);
    let (s, r) = preshear_circle(c, m, 1000.0, c + m * 1000.0).unwrap();
    let sin: f64 = m / (1.0_f64 + m * m).sqrt();
    assert!(((s - r * sin) / 1000.0 - 1.0).abs() < 1e-9);
}
