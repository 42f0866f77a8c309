//! The moments of a circular meridian: Fₖ(ψ) = ∫₀^ψ sin²ᵏ(ψ′/2) cos ψ′ dψ′, k = 0, 1, 2.
//!
//! With r = r_n + 2ρ sin²(ψ/2) on the meridian, the toroidal bridge's body is
//! πρ∫r² cos ψ dψ = πρ[r_n²A₀ + 4r_nρA₁ + 4ρ²A₂], Aₖ the moment between the contact lines.
//!
//! # Formula
//! F₀ = sin ψ, F₁ = [sin ψ − (ψ + sin ψ cos ψ)/2]/2,
//! F₂ = [2 sin ψ − ψ − sin ψ cos ψ − sin³ψ/3]/4.
//! F₁ ≈ ψ³/12 and F₂ ≈ ψ⁵/80 for small ψ: the closed forms cancel there (F₂ loses a factor
//! ψ⁻⁴ of its digits, every digit as the meridian straightens, ψ → 0), so below |ψ| = 1/2 the
//! Taylor series are summed instead, from the expansions of cos ψ, cos 2ψ and cos 3ψ:
//! F₁ = Σ_{m≥1} (−1)ᵐ(1/2 − 4ᵐ⁻¹) ψ²ᵐ⁺¹/(2m+1)!,
//! F₂ = Σ_{m≥2} (−1)ᵐ(7/4 − 4ᵐ + 9ᵐ/4) ψ²ᵐ⁺¹/(4(2m+1)!).
//! Nine terms leave a relative truncation error below 3e-19 (F₁) and 3e-17 (F₂) at |ψ| = 1/2
//! (measured against mpmath quadrature at 40 digits); at |ψ| = 1/2 the closed forms lose at
//! most a factor 16 to cancellation.
//!
//! Why closed forms and not quadrature: the 10-point Gauss–Legendre volume took ten sines per
//! evaluation; these moments take the sine and cosine the meridian already needs, which brings
//! a toroidal force from 21-48 µs (a 400-point scan and Brent's method on the quadrature) to
//! a few hundred nanoseconds (criterion, `capillary/model_toroidal`).

/// Terms of each series.
const TERMS: usize = 9;
/// Below this |ψ| the series are summed.
pub(super) const SERIES_BELOW: f64 = 0.5;

/// (2m + 1)! in f64.
const fn odd_factorial(m: usize) -> f64 {
    let mut f = 1.0;
    let mut k = 2;
    while k <= 2 * m + 1 {
        f *= k as f64;
        k += 1;
    }
    f
}

/// x^m for small m.
const fn power(x: f64, m: usize) -> f64 {
    let mut p = 1.0;
    let mut k = 0;
    while k < m {
        p *= x;
        k += 1;
    }
    p
}

/// F₁ = ψ³ Σⱼ c[j] ψ²ʲ.
const F1_SERIES: [f64; TERMS] = {
    let mut c = [0.0; TERMS];
    let mut j = 0;
    while j < TERMS {
        let m = j + 1;
        let sign = if m % 2 == 0 { 1.0 } else { -1.0 };
        c[j] = sign * (0.5 - power(4.0, m - 1)) / odd_factorial(m);
        j += 1;
    }
    c
};

/// F₂ = ψ⁵ Σⱼ c[j] ψ²ʲ.
const F2_SERIES: [f64; TERMS] = {
    let mut c = [0.0; TERMS];
    let mut j = 0;
    while j < TERMS {
        let m = j + 2;
        let sign = if m % 2 == 0 { 1.0 } else { -1.0 };
        c[j] = sign * (1.75 - power(4.0, m) + 0.25 * power(9.0, m)) / (4.0 * odd_factorial(m));
        j += 1;
    }
    c
};

/// Σⱼ c[j] x ʲ by Horner's rule.
fn horner(c: &[f64; TERMS], x: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &cj| acc * x + cj)
}

/// [F₀, F₁, F₂] at ψ, given sin ψ and cos ψ.
pub(super) fn moments(psi: f64, sin_psi: f64, cos_psi: f64) -> [f64; 3] {
    if psi.abs() < SERIES_BELOW {
        let p2 = psi * psi;
        let p3 = p2 * psi;
        return [
            sin_psi,
            p3 * horner(&F1_SERIES, p2),
            p3 * p2 * horner(&F2_SERIES, p2),
        ];
    }
    let sc = sin_psi * cos_psi;
    [
        sin_psi,
        0.5 * (sin_psi - 0.5 * (psi + sc)),
        0.25 * (2.0 * sin_psi - psi - sc - sin_psi * sin_psi * sin_psi / 3.0),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Fₖ by composite Simpson quadrature of the definition (4 096 panels).
    fn quadrature(k: i32, psi: f64) -> f64 {
        let n = 4096;
        let h = psi / n as f64;
        let f = |x: f64| (0.5 * x).sin().powi(2 * k) * x.cos();
        let inner: f64 = (1..n)
            .map(|i| f(i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 })
            .sum();
        (f(0.0) + inner + f(psi)) * h / 3.0
    }

    #[test]
    fn series_coefficients_are_the_expansions() {
        assert_eq!(F1_SERIES[0], 1.0 / 12.0);
        assert!((F1_SERIES[1] + 7.0 / 240.0).abs() < 1e-18);
        assert_eq!(F2_SERIES[0], 1.0 / 80.0);
    }

    #[test]
    fn moments_match_quadrature_on_both_sides_of_the_switch() {
        for psi in [
            1e-6, 0.01, 0.3, 0.499_999, 0.5, 0.500_001, 1.0, 1.5, -0.2, -1.2,
        ] {
            let m = moments(psi, psi.sin(), psi.cos());
            for k in 1..3 {
                let q = quadrature(k as i32, psi);
                assert!(
                    (m[k] / q - 1.0).abs() < 1e-12,
                    "F{k}({psi}) = {} vs {q}",
                    m[k]
                );
            }
        }
    }

    #[test]
    fn the_straightening_meridian_keeps_its_leading_terms() {
        let psi = 1e-9;
        let m = moments(psi, psi.sin(), psi.cos());
        assert!((m[1] / (psi.powi(3) / 12.0) - 1.0).abs() < 1e-15);
        assert!((m[2] / (psi.powi(5) / 80.0) - 1.0).abs() < 1e-15);
    }
}
