//! Packing: lattices, mixture-model invariants, dump parsing.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

use cohesion::packing::contacts::{ContactOptions, contact_statistics};
use cohesion::packing::io::{Packing, read_lammps_dump, read_packing};
use cohesion::packing::mixture::{MixtureModel, predict_mixture_contacts};
use cohesion::packing::psd::SizeDistribution;
use proptest::prelude::*;

/// A lattice of `cells`³ unit cells with the given basis (fractions of the cell edge `a`).
fn lattice(basis: &[[f64; 3]], cells: usize, a: f64, radius: f64) -> Packing {
    let mut centres = Vec::new();
    for i in 0..cells {
        for j in 0..cells {
            for k in 0..cells {
                for b in basis {
                    centres.push([
                        (i as f64 + b[0]) * a,
                        (j as f64 + b[1]) * a,
                        (k as f64 + b[2]) * a,
                    ]);
                }
            }
        }
    }
    let n = centres.len();
    let l = cells as f64 * a;
    Packing {
        box_min: [0.0; 3],
        box_max: [l; 3],
        periodic: [true; 3],
        radii: vec![radius; n],
        lines: (1..=n).collect(),
        centres,
    }
}

#[test]
fn exact_lattices_have_their_coordination_numbers() {
    let sc = lattice(&[[0.0, 0.0, 0.0]], 5, 1.0, 0.5);
    let bcc = lattice(
        &[[0.0, 0.0, 0.0], [0.5, 0.5, 0.5]],
        5,
        1.0,
        3f64.sqrt() / 4.0,
    );
    let fcc = lattice(
        &[
            [0.0, 0.0, 0.0],
            [0.5, 0.5, 0.0],
            [0.5, 0.0, 0.5],
            [0.0, 0.5, 0.5],
        ],
        5,
        1.0,
        2f64.sqrt() / 4.0,
    );
    for (p, z, phi) in [
        (sc, 6.0, std::f64::consts::PI / 6.0),
        (bcc, 8.0, std::f64::consts::PI * 3f64.sqrt() / 8.0),
        (fcc, 12.0, std::f64::consts::PI / (3.0 * 2f64.sqrt())),
    ] {
        let s = contact_statistics(&p, &ContactOptions::default()).unwrap();
        assert_eq!(s.mean_coordination, z);
        assert_eq!(s.mechanical_coordination, z);
        assert_eq!(s.rattler_fraction, 0.0);
        assert!((s.packing_fraction / phi - 1.0).abs() < 1e-12);
        assert_eq!(s.classes.len(), 1);
        assert_eq!(s.contact_fractions, vec![("0-0".to_owned(), 1.0)]);
        assert_eq!(s.coordination_histogram[z as usize], s.particles);
    }
    // HCP: orthohexagonal cell of 4 spheres (a, √3a, c = √(8/3)a), periodic.
    let a = 1.0;
    let (b, c) = (3f64.sqrt() * a, (8.0f64 / 3.0).sqrt() * a);
    let basis = [
        [0.0, 0.0, 0.0],
        [0.5, 0.5, 0.0],
        [0.5, 1.0 / 6.0, 0.5],
        [0.0, 2.0 / 3.0, 0.5],
    ];
    let mut centres = Vec::new();
    let m = 4;
    for i in 0..m {
        for j in 0..m {
            for k in 0..m {
                for q in &basis {
                    centres.push([
                        (i as f64 + q[0]) * a,
                        (j as f64 + q[1]) * b,
                        (k as f64 + q[2]) * c,
                    ]);
                }
            }
        }
    }
    let n = centres.len();
    let hcp = Packing {
        box_min: [0.0; 3],
        box_max: [m as f64 * a, m as f64 * b, m as f64 * c],
        periodic: [true; 3],
        radii: vec![0.5; n],
        lines: (1..=n).collect(),
        centres,
    };
    let s = contact_statistics(&hcp, &ContactOptions::default()).unwrap();
    assert_eq!(s.mean_coordination, 12.0);
}

#[test]
fn walls_exclude_the_boundary_layer_and_overlaps_are_errors() {
    let mut p = lattice(&[[0.25, 0.25, 0.25]], 8, 1.0, 0.5);
    p.periodic = [false; 3];
    let s = contact_statistics(&p, &ContactOptions::default()).unwrap();
    // Interior particles of a cubic lattice in a walled box still have 6 contacts.
    assert_eq!(s.mean_coordination, 6.0);
    assert!(s.particles < s.particles_total);
    let mut q = p.clone();
    q.centres[1] = q.centres[0];
    let e = contact_statistics(&q, &ContactOptions::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("duplicate"), "{e}");
    let mut q = p.clone();
    q.centres[1][2] = q.centres[0][2] + 0.8;
    let e = contact_statistics(&q, &ContactOptions::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("overlap"), "{e}");
    // A small overlap, as DEM leaves, is a contact.
    let mut q = p.clone();
    q.centres[1][2] -= 0.005;
    assert!(contact_statistics(&q, &ContactOptions::default()).is_ok());
}

#[test]
fn hand_written_lammps_dump_is_parsed() {
    let dump = "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\n\
                ITEM: ATOMS id type x y z radius\n1 1 0.1 0.1 0.1 0.1\n2 1 0.9 0.9 0.9 0.1\n\
                ITEM: TIMESTEP\n200\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS pp pp pp\n0 4\n0 4\n0 4\n\
                ITEM: ATOMS id type xs ys zs diameter vx\n1 1 0.125 0.5 0.5 1.0 0\n2 2 0.375 0.5 0.5 1.0 0\n3 2 0.625 0.5 0.5 1.0 0\n";
    let p = read_lammps_dump(dump.as_bytes()).unwrap();
    assert_eq!(p.radii, vec![0.5; 3]);
    assert_eq!(p.centres[1], [1.5, 2.0, 2.0]);
    let s = contact_statistics(&p, &ContactOptions::default()).unwrap();
    assert_eq!(s.contacts, 2);
    let bad = dump.replace("radius", "mass");
    assert!(
        read_lammps_dump(bad.as_bytes())
            .unwrap_err()
            .to_string()
            .contains("radius")
    );
    let short = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\nITEM: ATOMS id x y z radius\n1 0.5 0.5 0.5 0.1\n";
    assert!(
        read_lammps_dump(short.as_bytes())
            .unwrap_err()
            .to_string()
            .contains("ends before")
    );
    let text = "# box 0 1 0 1 0 1 walls\n0.5 0.5 0.5 0.7\n";
    assert!(
        read_packing(text.as_bytes())
            .unwrap_err()
            .to_string()
            .contains("larger than the box")
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn mixture_models_honour_pair_symmetry_and_sum_to_one(
        classes in proptest::collection::vec((1e-6..1e-3f64, 0.01..1.0f64), 1..6), z in 3.0..12.0f64,
    ) {
        let d = SizeDistribution::from_mass_fractions(&classes).unwrap();
        for model in MixtureModel::ALL {
            let m = predict_mixture_contacts(&d, model, z).unwrap();
            let n = d.number_fractions();
            for i in 0..n.len() {
                for j in 0..n.len() {
                    let (a, b) = (n[i] * m.partial_coordination[i][j], n[j] * m.partial_coordination[j][i]);
                    prop_assert!((a - b).abs() <= 1e-12 * a.max(b).max(1e-300));
                }
            }
            prop_assert!((m.contact_fractions.iter().map(|c| c.1).sum::<f64>() - 1.0).abs() < 1e-12);
            // Random mixing keeps the mean; the backbone model gives its rattlers none, relative
            // to the rattlers of a monosize packing (docs/packing.md).
            let expected = match &m.rattler_fractions {
                None => z,
                Some(r) => {
                    let mono = SizeDistribution::from_mass_fractions(&[(1e-4, 1.0)]).unwrap();
                    let b1 = 1.0 - predict_mixture_contacts(&mono, model, z).unwrap()
                        .rattler_fractions.unwrap()[0];
                    z * n.iter().zip(r).map(|(a, x)| a * (1.0 - x)).sum::<f64>() / b1
                }
            };
            // (1 − r loses digits where nearly a whole class rattles: compared to z, not to itself.)
            prop_assert!((m.mean_coordination - expected).abs() < 1e-12 * z, "{} {} {}", model.name(), m.mean_coordination, expected);
        }
    }

    #[test]
    fn splitting_a_monosize_mixture_changes_nothing(d in 1e-6..1e-3f64, x in 0.01..0.99f64, z in 3.0..12.0f64) {
        let one = SizeDistribution::from_mass_fractions(&[(d, 1.0)]).unwrap();
        let two = SizeDistribution::from_mass_fractions(&[(d, x), (d, 1.0 - x)]).unwrap();
        for model in MixtureModel::ALL {
            let a = predict_mixture_contacts(&one, model, z).unwrap();
            let b = predict_mixture_contacts(&two, model, z).unwrap();
            let zb = &b.partial_coordination;
            prop_assert!((zb[0][0] + zb[0][1] - a.partial_coordination[0][0]).abs() < 1e-12 * z);
            prop_assert!((b.class_coordination[1] - a.class_coordination[0]).abs() < 1e-12 * z);
        }
    }

    #[test]
    fn shell_area_mixing_has_its_closed_form_class_coordination(
        classes in proptest::collection::vec((1e-6..1e-3f64, 0.01..1.0f64), 1..6), z in 3.0..12.0f64,
    ) {
        let d = SizeDistribution::from_mass_fractions(&classes).unwrap();
        let m = predict_mixture_contacts(&d, MixtureModel::ShellArea, z).unwrap();
        let (m1, m2) = (d.moment(1), d.moment(2));
        for (zi, di) in m.class_coordination.iter().zip(d.diameters_m()) {
            let want = z * (di * di + 2.0 * di * m1 + m2) / (2.0 * (m2 + m1 * m1));
            prop_assert!((zi / want - 1.0).abs() < 1e-12, "{} against {}", zi, want);
        }
    }

    #[test]
    fn size_fractions_convert_exactly(classes in proptest::collection::vec((1e-6..1e-3f64, 0.01..1.0f64), 1..8)) {
        let d = SizeDistribution::from_mass_fractions(&classes).unwrap();
        let total: f64 = classes.iter().map(|c| c.1).sum();
        for (m, c) in d.mass_fractions().iter().zip(&classes) {
            prop_assert!((m - c.1 / total).abs() < 1e-12);
        }
        let s = SizeDistribution::from_surface_fractions(&classes).unwrap();
        for (m, c) in s.surface_fractions().iter().zip(&classes) {
            prop_assert!((m - c.1 / total).abs() < 1e-12);
        }
        prop_assert!(d.sauter_mean_diameter_m() >= d.number_mean_diameter_m() * (1.0 - 1e-12));
    }
}

#[test]
fn sparse_packings_in_huge_boxes_use_bounded_memory() {
    let p = Packing {
        box_min: [0.0; 3],
        box_max: [1e6; 3],
        periodic: [true; 3],
        centres: vec![[1.0, 1.0, 1.0], [2.0, 1.0, 1.0], [5e5, 5e5, 5e5]],
        radii: vec![0.5; 3],
        lines: vec![1, 2, 3],
    };
    let s = contact_statistics(&p, &ContactOptions::default()).unwrap();
    assert_eq!(s.contacts, 1);
}

mod packing_fraction_models {
    use cohesion::packing::packing_fraction::cpm::cpm_packing_fraction;
    use cohesion::packing::packing_fraction::furnas::furnas_binary_limit;
    use cohesion::packing::packing_fraction::yu_standish::yu_standish_packing_fraction;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(256))]

        #[test]
        fn cpm_reduces_to_monosize_and_stays_below_the_furnas_limit(
            d in 1e-6..1e-3f64, ratio in 1.0..50.0f64, x in 0.0..1.0f64, phi in 0.5..0.66f64, k in 4.0..12.0f64,
        ) {
            let mono = cpm_packing_fraction(&[(d, 1.0)], phi, k).unwrap();
            prop_assert!((mono - phi).abs() < 1e-12);
            let split = cpm_packing_fraction(&[(d, x), (d, 1.0 - x)], phi, k).unwrap();
            prop_assert!((split - phi).abs() < 1e-12);
            let bin = cpm_packing_fraction(&[(d * ratio, 1.0 - x), (d, x)], phi, k).unwrap();
            prop_assert!(bin >= phi - 1e-12, "a binary mixture packs at least as densely as its classes: {} < {}", bin, phi);
            prop_assert!(bin <= furnas_binary_limit(phi, phi, x).unwrap() + 1e-12);
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(256))]

        #[test]
        fn linear_packing_model_reduces_to_furnas_and_falls_with_the_size_ratio(
            d in 1e-6..1e-3f64, r in 1e-9..0.7408f64, x in 0.0..1.0f64, phi in 0.3..0.7f64, split in 0.01..0.99f64,
        ) {
            let mono = yu_standish_packing_fraction(&[(d, 1.0)], phi).unwrap();
            prop_assert_eq!(mono, phi);
            // Splitting a class into two identical ones changes nothing.
            let halves = yu_standish_packing_fraction(&[(d, x * split), (d / r, 1.0 - x), (d, x * (1.0 - split))], phi).unwrap();
            let whole = yu_standish_packing_fraction(&[(d, x), (d / r, 1.0 - x)], phi).unwrap();
            prop_assert!((halves - whole).abs() <= 1e-14);
            // φ₀ ≤ Φ(r) ≤ Φ(r/2) ≤ Furnas, and Φ → Furnas as r → 0.
            let finer = yu_standish_packing_fraction(&[(d * r * 0.5, x), (d, 1.0 - x)], phi).unwrap();
            let furnas = furnas_binary_limit(phi, phi, x).unwrap();
            prop_assert!(whole >= phi * (1.0 - 1e-15));
            prop_assert!(finer >= whole * (1.0 - 1e-15), "Φ(r/2) = {} < Φ(r) = {}", finer, whole);
            prop_assert!(finer <= furnas * (1.0 + 1e-15));
            let limit = yu_standish_packing_fraction(&[(d * 1e-9, x), (d, 1.0 - x)], phi).unwrap();
            prop_assert!((limit / furnas - 1.0).abs() < 1e-8, "r = 1e-9: {} against Furnas {}", limit, furnas);
            // No interaction from the root r = 1/1.35 of the interaction polynomial.
            for ratio in [1.0 / 1.35, 0.7409, 0.75] {
                let close = yu_standish_packing_fraction(&[(d * ratio, x), (d, 1.0 - x)], phi).unwrap();
                prop_assert_eq!(close, phi);
            }
        }
    }

    #[test]
    fn linear_packing_model_matches_its_oracle_and_refuses_bad_input() {
        // tools/oracles/yu_standish.py (exact rational arithmetic).
        let binary = [(130e-6, 0.5), (45e-6, 0.5)];
        let ternary = [(1000e-6, 0.5), (200e-6, 0.3), (40e-6, 0.2)];
        let cases = [
            (&binary[..], 0.64, 0.700_278_406_327_721_2),
            (&ternary[..], 0.6, 0.809_261_087_660_939_2),
        ];
        for (classes, phi, want) in cases {
            let got = yu_standish_packing_fraction(classes, phi).unwrap();
            assert!((got / want - 1.0).abs() < 1e-13, "{got} against {want}");
            // The order of the classes does not matter.
            let mut rev = classes.to_vec();
            rev.reverse();
            assert_eq!(yu_standish_packing_fraction(&rev, phi).unwrap(), got);
        }
        for (classes, phi, needle) in [
            (vec![(1e-4, 1.0)], 1.0, "packing_fraction"),
            (vec![(1e-4, 1.0)], f64::NAN, "packing_fraction"),
            (vec![], 0.6, "classes"),
            (vec![(-1e-4, 1.0)], 0.6, "classes"),
            (vec![(1e-4, 0.0)], 0.6, "classes"),
        ] {
            let e = yu_standish_packing_fraction(&classes, phi)
                .unwrap_err()
                .to_string();
            assert!(e.contains(needle), "{e}");
        }
    }

    #[test]
    fn furnas_limit_is_monosize_at_the_ends_and_peaks_in_between() {
        assert!((furnas_binary_limit(0.64, 0.6, 1.0).unwrap() - 0.6).abs() < 1e-15);
        let peak = (1..100)
            .map(|i| furnas_binary_limit(0.64, 0.64, i as f64 / 100.0).unwrap())
            .fold(0.0, f64::max);
        assert!((peak - (0.64 + 0.36 * 0.64)).abs() < 5e-3);
    }
}

#[test]
fn random_mixing_refuses_inputs_it_cannot_weigh() {
    use cohesion::packing::mixture::random_mixing;
    let shell = |a: f64, b: f64| (a + b) * (a + b);
    for (n, d) in [
        (vec![], vec![]),
        (vec![1.0], vec![1.0, 2.0]),
        (vec![0.5, 0.5], vec![1.0, -2.0]),
        (vec![0.5, f64::NAN], vec![1.0, 2.0]),
        (vec![0.0, 0.0], vec![1.0, 2.0]),
    ] {
        let e = random_mixing(&n, &d, 6.0, shell).unwrap_err().to_string();
        assert!(e.starts_with("classes"), "{e}");
    }
    assert!(random_mixing(&[1.0], &[3e-5], 6.0, shell).unwrap()[0][0] == 6.0);
}

/// The backbone mixing model against the committed simulations (docs/mixture_vs_simulation.md,
/// docs/packing.md): every load-bearing (backbone) contact fraction within 0.025 on the fitted
/// mixtures and 0.05 on the held-out ones, except the held-out mixtures below the filling of the
/// coarse voids (size ratios 3 and more at 10-25 % fines), which are within 0.23 (0.224 at 1:5
/// and 20 % fines); the fines' rattler fraction within 0.03 on the fitted mixtures.
#[test]
fn shell_area_rattlers_meets_its_measured_error_on_fitted_and_held_out_simulations() {
    use cohesion::packing::mixture::{MixtureModel, predict_mixture_contacts};
    use cohesion::packing::psd::SizeDistribution;
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/docs/data/mixture_simulations.json"
    ))
    .unwrap();
    let sims: serde_json::Value = serde_json::from_str(&text).unwrap();
    let (mut fitted_n, mut held_n, mut filling_n) = (0, 0, 0);
    for s in sims.as_array().unwrap() {
        let classes: Vec<(f64, f64)> = s["classes"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| (c[0].as_f64().unwrap(), c[1].as_f64().unwrap()))
            .collect();
        let fitted = cohesion::packing::mixture::rattlers::in_fitted_set(&classes);
        let ratio = classes.last().unwrap().0 / classes[0].0;
        let near_filling = classes.len() == 2 && ratio >= 3.0 - 1e-9 && classes[0].1 <= 0.25 + 1e-9;
        let bound = match (fitted, near_filling) {
            (true, _) => 0.025,
            (false, false) => 0.05,
            (false, true) => 0.23,
        };
        let psd = SizeDistribution::from_mass_fractions(&classes).unwrap();
        let z = s["backbone_coordination"].as_f64().unwrap();
        let m = predict_mixture_contacts(&psd, MixtureModel::ShellAreaRattlers, z).unwrap();
        for pair in s["backbone_contact_fractions"].as_array().unwrap() {
            let key = pair[0].as_str().unwrap();
            let (i, j) = key.split_once('-').unwrap();
            let (i, j): (usize, usize) = (i.parse().unwrap(), j.parse().unwrap());
            let predicted = m
                .contact_fractions
                .iter()
                .find(|c| c.0 == (i, j))
                .unwrap()
                .1;
            let simulated = pair[1].as_f64().unwrap();
            assert!(
                (predicted - simulated).abs() < bound,
                "{classes:?} f_{key}: {predicted:.3} predicted, {simulated:.3} simulated (bound {bound})"
            );
        }
        if fitted {
            let rattlers = 1.0 - s["backbone_fractions"][0].as_f64().unwrap();
            let predicted = m.rattler_fractions.as_ref().unwrap()[0];
            assert!(
                (predicted - rattlers).abs() < 0.03,
                "{classes:?}: fines' rattlers {predicted:.3} predicted, {rattlers:.3} simulated"
            );
        }
        match (fitted, near_filling) {
            (true, _) => fitted_n += 1,
            (false, false) => held_n += 1,
            (false, true) => filling_n += 1,
        }
    }
    assert_eq!((fitted_n, held_n, filling_n), (15, 18, 7));
}
