//! The toroidal closed forms against an independent solution of the same model: the meridian's
//! volume by 20-point Gauss–Legendre quadrature of its definition, and the filling angle by a
//! 400-point scan from small β upwards and Brent's method (the model's former algorithm, 21-48
//! µs an evaluation). Every random bridge must give the same force to 1e-10, or be refused by
//! both (the largest difference seen, 3.6e-11, is near rupture, where the boundary force is a
//! difference of two terms and the filling angle's root nearly double).

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

use cohesion::forces::capillary::model::CapillaryModelKind;
use cohesion::forces::capillary::rupture::lian_rupture_distance_m;
use cohesion::forces::numeric::gauss_legendre::GaussLegendre;
use cohesion::forces::numeric::root::find_root_brent;
use cohesion::forces::{Bridge, CapillaryModel, ContactAngle, Geometry};
use std::f64::consts::{FRAC_PI_2, PI};

/// (ρ, r_n, V) of the circular meridian at β by quadrature of π∫r² dz, or None.
fn oracle_shape(r: f64, plane: bool, theta: f64, beta: f64, h: f64) -> Option<(f64, f64, f64)> {
    let h_cap = r * (1.0 - beta.cos());
    let psi_b = FRAC_PI_2 - theta - beta;
    let (rho, psi_lo) = if plane {
        (
            (h + h_cap) / (theta.cos() + psi_b.sin()),
            -(FRAC_PI_2 - theta),
        )
    } else {
        ((0.5 * h + h_cap) / psi_b.sin(), -psi_b)
    };
    if !(rho > 0.0 && psi_b.sin() > 0.0) {
        return None;
    }
    let neck = r * beta.sin() - rho * (1.0 - psi_b.cos());
    if !(neck > 0.0) {
        return None;
    }
    let gl = GaussLegendre::order_20();
    let width = psi_b - psi_lo;
    // z = ρ sinψ, r(ψ) = r_n + ρ(1 − cosψ), dz = ρ cosψ dψ.
    let body: f64 = gl
        .nodes
        .iter()
        .zip(&gl.weights)
        .map(|(&x, &w)| {
            let psi = psi_lo + width * x;
            let radius = neck + rho * (1.0 - psi.cos());
            w * PI * radius * radius * rho * psi.cos()
        })
        .sum::<f64>()
        * width;
    let caps = if plane { 1.0 } else { 2.0 } * PI * h_cap * h_cap * (3.0 * r - h_cap) / 3.0;
    Some((rho, neck, body - caps))
}

/// The toroidal force (gorge, boundary) by scan and Brent, or None where no shape holds V.
fn oracle_force(b: &Bridge, h: f64) -> Option<(f64, f64)> {
    let g = b.geometry();
    let plane = g.is_plane();
    let r = if plane {
        g.smaller_radius_m()
    } else {
        g.harmonic_radius_m()
    };
    let theta = b.contact_angle().radians();
    let v = b.volume_m3();
    let upper = (FRAC_PI_2 - theta) * (1.0 - 1e-9);
    let f = |beta: f64| oracle_shape(r, plane, theta, beta, h).map_or(f64::NAN, |s| s.2 - v);
    let n = 400;
    let start = upper * 1e-7;
    let mut previous: Option<(f64, f64)> = None;
    for k in 0..=n {
        let beta = start * (upper / start).powf(f64::from(k) / f64::from(n));
        let value = f(beta);
        if !value.is_finite() {
            previous = None;
            continue;
        }
        if let Some((pb, pv)) = previous
            && pv < 0.0
            && value >= 0.0
        {
            let beta = find_root_brent("oracle", f, pb, beta, 1e-15).unwrap();
            let (rho, rn, _) = oracle_shape(r, plane, theta, beta, h).unwrap();
            let gamma = b.surface_tension_n_m();
            let gorge = PI * gamma * rn * (1.0 + rn / rho);
            let contact = r * beta.sin();
            let boundary = 2.0 * PI * gamma * contact * (beta + theta).sin()
                - PI * contact * contact * gamma * (1.0 / rn - 1.0 / rho);
            return Some((gorge, boundary));
        }
        previous = Some((beta, value));
    }
    None
}

/// SplitMix64 in [0, 1).
struct Uniform(u64);

impl Uniform {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[test]
fn toroidal_forces_are_the_scanned_solution_on_random_bridges() {
    let mut u = Uniform(17);
    let (mut solved, mut refused) = (0, 0);
    for i in 0..3000 {
        let geometry = match i % 3 {
            0 => Geometry::sphere_sphere(1.0, 1.0).unwrap(),
            1 => Geometry::sphere_sphere(1.0, 10f64.powf(3.0 * u.next())).unwrap(),
            _ => Geometry::sphere_plane(1.0).unwrap(),
        };
        let theta = ContactAngle::from_degrees(89.0 * u.next()).unwrap();
        let r = if geometry.is_plane() {
            1.0
        } else {
            geometry.harmonic_radius_m()
        };
        let v = 10f64.powf(-9.0 + 8.0 * u.next()) * r * r * r;
        let b = Bridge::new(geometry, v, theta, 0.07).unwrap();
        let rupture = lian_rupture_distance_m(v, theta).unwrap();
        let h = rupture
            * match i % 4 {
                0 => 0.0,
                1 => 1.0 - 10f64.powf(-6.0 * u.next()),
                _ => u.next(),
            };
        let expected = oracle_force(&b, h);
        let gorge = CapillaryModelKind::Toroidal.force(&b, h);
        let boundary = CapillaryModelKind::ToroidalBoundary.force(&b, h);
        match (expected, gorge, boundary) {
            (Some((eg, eb)), Ok(g), Ok(bd)) => {
                solved += 1;
                for (what, got, want) in [("gorge", g.force_n, eg), ("boundary", bd.force_n, eb)] {
                    assert!(
                        (got / want - 1.0).abs() < 1e-10,
                        "{what}: {geometry:?} θ {:.3}° V {v:e} H {h:e}: {got:e} vs {want:e}",
                        theta.degrees()
                    );
                }
            }
            (None, Err(_), Err(_)) => refused += 1,
            (e, g, bd) => panic!(
                "{geometry:?} θ {:.3}° V {v:e} H {h:e}: oracle {e:?}, model {g:?} / {bd:?}",
                theta.degrees()
            ),
        }
    }
    // Both outcomes are exercised.
    assert!(
        solved > 2000 && refused > 10,
        "{solved} solved, {refused} refused"
    );
}
