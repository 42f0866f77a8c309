//! The jammed-packing generator: isostatic frictionless packings, no overlaps beyond the contact
//! tolerance, classes as asked, determinism across thread counts, input errors.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

use cohesion::packing::PackingError;
use cohesion::packing::contacts::{ContactOptions, contact_statistics, find_contacts};
use cohesion::packing::jamming::{JammingOptions, generate_jammed_packing};

fn generate(
    o: &JammingOptions,
) -> (
    cohesion::packing::io::Packing,
    cohesion::packing::jamming::JammingReport,
) {
    generate_jammed_packing(o, &mut |_| {}).unwrap()
}

/// Largest overlap of any pair, relative to the smaller diameter (brute force, minimum image).
fn max_overlap(p: &cohesion::packing::io::Packing) -> f64 {
    let l = p.lengths_m();
    let mut worst = 0.0f64;
    for i in 0..p.radii.len() {
        for j in i + 1..p.radii.len() {
            let mut d2 = 0.0;
            for a in 0..3 {
                let mut d = p.centres[j][a] - p.centres[i][a];
                d -= l[a] * (d / l[a]).round();
                d2 += d * d;
            }
            let gap = d2.sqrt() - p.radii[i] - p.radii[j];
            worst = worst.max(-gap / (2.0 * p.radii[i].min(p.radii[j])));
        }
    }
    worst
}

#[test]
fn monosize_packings_jam_near_0_64_and_are_isostatic_at_low_pressure() {
    for seed in [1, 2] {
        let mut o = JammingOptions::monosize(300, 1e-4, seed);
        o.target_pressure = 1e-5;
        o.force_tolerance = 1e-3;
        let (p, r) = generate(&o);
        assert!(r.converged, "{r:?}");
        assert!((0.62..0.66).contains(&r.packing_fraction), "{r:?}");
        // Isostatic backbone: Z = 6 − 4/N_b up to the √p excess (≈ 0.02 at p = 1e-5).
        assert!(
            (r.backbone_coordination - r.isostatic_coordination).abs() < 0.06,
            "{r:?}"
        );
        assert!(r.rattler_fraction < 0.05, "{r:?}");
        assert!((r.pressure / 1e-5 - 1.0).abs() <= 1e-3, "{r:?}");
        assert!(r.residual_force <= 1e-3, "{r:?}");
        // The file agrees with the report.
        let s = contact_statistics(&p, &ContactOptions::default()).unwrap();
        assert!((s.packing_fraction - r.packing_fraction).abs() < 1e-9);
        assert!((5.9..6.4).contains(&s.mechanical_coordination), "{s:?}");
        assert!(max_overlap(&p) < 1e-3);
    }
}

#[test]
fn default_pressure_gives_the_square_root_excess_and_tiny_overlaps() {
    let (p, r) = generate(&JammingOptions::monosize(500, 50e-6, 7));
    assert!(r.converged, "{r:?}");
    assert!((0.62..0.66).contains(&r.packing_fraction), "{r:?}");
    // Z − Z_iso ≈ 7.8 √(φ − φ_J) with φ − φ_J ≈ p: about 0.08 at p = 1e-4 (O'Hern et al. 2003).
    let excess = r.backbone_coordination - r.isostatic_coordination;
    assert!((0.0..0.2).contains(&excess), "{r:?}");
    // Mean overlap ≈ π p / (Z φ).
    let predicted = std::f64::consts::PI * 1e-4 / (r.backbone_coordination * r.packing_fraction);
    assert!(
        (r.mean_relative_overlap / predicted - 1.0).abs() < 0.1,
        "{r:?}"
    );
    assert!(r.max_relative_overlap < 1e-3 && max_overlap(&p) < 1e-3);
    assert!(p.radii.iter().all(|&x| x == 25e-6));
    assert!(
        p.centres
            .iter()
            .flatten()
            .all(|&x| (0.0..=p.box_max[0]).contains(&x))
    );
}

#[test]
fn bimodal_packings_have_the_requested_classes_and_jam_denser() {
    // 45 + 130 µm, 50 wt% fines, as number fractions.
    let (s, l) = (45e-6f64, 130e-6f64);
    let (ns, nl) = (0.5 / s.powi(3), 0.5 / l.powi(3));
    let o = JammingOptions::new(800, 3, vec![(s, ns / (ns + nl)), (l, nl / (ns + nl))]);
    let (p, r) = generate(&o);
    assert!(r.converged, "{r:?}");
    let large = p.radii.iter().filter(|&&x| x == 0.5 * l).count();
    let expected = (800.0 * nl / (ns + nl)).round() as usize;
    assert_eq!(large, expected);
    assert_eq!(p.radii.len(), 800);
    // Bimodal mixtures pack denser than monosize spheres.
    assert!((0.64..0.75).contains(&r.packing_fraction), "{r:?}");
    assert!(
        (r.backbone_coordination - r.isostatic_coordination).abs() < 0.2,
        "{r:?}"
    );
    assert!(max_overlap(&p) < 1e-3);
    let stats = contact_statistics(&p, &ContactOptions::default()).unwrap();
    assert_eq!(stats.classes.len(), 2);
}

#[test]
fn the_same_seed_gives_the_same_packing_for_any_thread_count() {
    // 5 000 spheres take the parallel path; a few hundred iterations are enough to compare.
    let mut o = JammingOptions::monosize(5000, 1e-4, 11);
    o.max_iterations = 150;
    let run = |threads: usize, o: &JammingOptions| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| generate_jammed_packing(o, &mut |_| {}).unwrap())
    };
    let (a, ra) = run(1, &o);
    let (b, rb) = run(2, &o);
    assert!(!ra.converged);
    assert_eq!(ra, rb);
    assert_eq!(a, b);
    // A different seed gives a different packing.
    o.seed = 12;
    let (c, _) = run(2, &o);
    assert_ne!(a.centres, c.centres);
}

#[test]
fn invalid_options_name_the_parameter() {
    let bad = |o: JammingOptions, name: &str| {
        let e = generate_jammed_packing(&o, &mut |_| {}).unwrap_err();
        assert!(e.to_string().contains(name), "{e} should name {name}");
    };
    bad(JammingOptions::monosize(1, 1e-4, 1), "number of spheres");
    bad(JammingOptions::monosize(100, -1.0, 1), "diameter");
    bad(JammingOptions::monosize(100, f64::NAN, 1), "diameter");
    let mut o = JammingOptions::monosize(100, 1e-4, 1);
    o.target_pressure = 0.5;
    bad(o, "target pressure");
    let mut o = JammingOptions::monosize(100, 1e-4, 1);
    o.force_tolerance = 0.0;
    bad(o, "force tolerance");
    bad(
        JammingOptions::new(100, 1, vec![(1e-6, 0.5), (1e-4, 0.5)]),
        "size ratio",
    );
    bad(JammingOptions::new(100, 1, vec![]), "classes");
    // Too few spheres for the box to hold the largest one twice over.
    let e = generate_jammed_packing(
        &JammingOptions::new(20, 1, vec![(1e-5, 0.9), (1e-4, 0.1)]),
        &mut |_| {},
    )
    .unwrap_err();
    assert!(matches!(e, PackingError::Invalid { .. }), "{e}");
}

#[test]
fn contacts_of_a_generated_packing_are_found_by_the_cell_list() {
    let (p, r) = generate(&JammingOptions::monosize(400, 1e-4, 5));
    // Every force-bearing contact (overlap > 0) is within the default gap tolerance.
    let found = find_contacts(&p, &ContactOptions::default()).unwrap();
    assert!(
        found.len() >= r.contacts,
        "{} < {}",
        found.len(),
        r.contacts
    );
}

#[test]
#[ignore = "timing and large-size check: cargo test --release --test jamming -- --ignored"]
fn speed_targets() {
    let t = std::time::Instant::now();
    let (_, r) = generate(&JammingOptions::monosize(5000, 1e-4, 1));
    eprintln!("5000 monosize: {:?}, {r:?}", t.elapsed());
    let (s, l) = (45e-6f64, 130e-6f64);
    let (ns, nl) = (0.5 / s.powi(3), 0.5 / l.powi(3));
    let t = std::time::Instant::now();
    let (_, r) = generate(&JammingOptions::new(
        10_000,
        1,
        vec![(s, ns / (ns + nl)), (l, nl / (ns + nl))],
    ));
    eprintln!("10^4 bimodal 45/130: {:?}, {r:?}", t.elapsed());
}

#[test]
fn ten_to_one_size_ratio_jams_with_the_fines_loose_in_the_coarse_skeleton() {
    // 3 000 spheres, 1 % coarse by number: the 30 coarse spheres carry the load (a backbone at
    // the isostatic count), the fines sit loose in its voids (rattlers), nothing overlaps.
    let t = std::time::Instant::now();
    let (p, r) = generate(&JammingOptions::new(
        3000,
        1,
        vec![(1e-5, 0.99), (1e-4, 0.01)],
    ));
    eprintln!("3000 at 10:1: {:?}, {r:?}", t.elapsed());
    assert!(r.converged && max_overlap(&p) < 1e-3);
    assert!(r.rattler_fraction > 0.9, "{r:?}");
    assert!(
        (r.backbone_coordination - r.isostatic_coordination).abs() < 0.5,
        "{r:?}"
    );
    let coarse = p.radii.iter().filter(|&&x| x > 2e-5).count();
    assert_eq!(coarse, 30);
}

#[test]
fn the_default_mixture_model_is_the_closest_to_simulated_bimodal_packings() {
    // The rule, checked on small packings of the seed's 45 + 130 µm case (the full
    // table, 4 000 spheres and seven compositions, is docs/mixture_vs_simulation.md): the
    // default partition model has the smallest rms error of the contact fractions.
    use cohesion::packing::mixture::{MixtureModel, predict_mixture_contacts};
    use cohesion::packing::psd::SizeDistribution;
    let (s, l) = (45e-6f64, 130e-6f64);
    let mut squared = [0.0f64; MixtureModel::ALL.len()];
    for fines in [0.4, 0.6] {
        let psd = SizeDistribution::from_mass_fractions(&[(s, fines), (l, 1.0 - fines)]).unwrap();
        let n = psd.number_fractions();
        let (p, r) = generate(&JammingOptions::new(1500, 1, vec![(s, n[0]), (l, n[1])]));
        assert!(r.converged);
        let stats = contact_statistics(&p, &ContactOptions::default()).unwrap();
        let measured: Vec<f64> = stats.contact_fractions.iter().map(|f| f.1).collect();
        assert_eq!(measured.len(), 3);
        for (k, model) in MixtureModel::ALL.into_iter().enumerate() {
            let m = predict_mixture_contacts(&psd, model, stats.mean_coordination).unwrap();
            for (predicted, simulated) in m.contact_fractions.iter().zip(&measured) {
                squared[k] += (predicted.1 - simulated).powi(2);
            }
        }
    }
    let best = MixtureModel::ALL
        .into_iter()
        .zip(squared)
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap();
    assert_eq!(
        best.0,
        MixtureModel::default(),
        "squared errors {squared:?}"
    );
}

/// The backbone of a jammed packing is mechanically stable (Hessian positive definite); the
/// same packing decompressed below jamming (its overlaps reduced until contacts open) is not.
/// Its virial pressure is the generator's.
#[test]
fn jammed_backbones_are_stable_and_decompressed_ones_are_not() {
    use cohesion::packing::mechanics::{mechanical_stability, virial_stress};
    for classes in [vec![(1e-5, 1.0)], vec![(1e-5, 0.4), (1.4e-5, 0.6)]] {
        // Relaxed to a true minimum: at the default force tolerance (1e-2 of the mean contact
        // force) the state is close to, not at, a minimum, and the Hessian keeps negative
        // directions of the order of the pressure (measured: -2e-4 k at p = 1e-4).
        let options = JammingOptions {
            classes: classes.clone(),
            force_tolerance: 1e-6,
            pressure_tolerance: 1e-6,
            ..JammingOptions::monosize(400, 1e-4, 11)
        };
        let (packing, report) = generate_jammed_packing(&options, &mut |_| {}).unwrap();
        assert!(report.converged);
        let stress = virial_stress(&packing).unwrap();
        assert!(
            (stress.pressure / report.pressure - 1.0).abs() < 1e-9,
            "{stress:?}"
        );
        // Isotropic compression: the principal stresses agree to within finite-size noise.
        assert!(stress.deviatoric < 0.3 * stress.pressure, "{stress:?}");
        let s = mechanical_stability(&packing).unwrap();
        assert!(s.positive_definite, "{s:?}");
        assert!(s.failing_sphere.is_none() && s.backbone_spheres > 300);
        assert_eq!(s.degrees_of_freedom, 3 * (s.backbone_spheres - 1));
        // Decompress: every length × (1 + x⟨δ/σ⟩). A little opens contacts until the backbone
        // is hypostatic (floppy: the Hessian fails at a named sphere); more dissolves it.
        for (x, floppy) in [(0.1, true), (1.0, false)] {
            let stretch = 1.0 + x * report.mean_relative_overlap;
            let mut loose = packing.clone();
            for c in &mut loose.centres {
                *c = c.map(|v| v * stretch);
            }
            loose.box_max = loose.box_max.map(|v| v * stretch);
            let s = mechanical_stability(&loose).unwrap();
            eprintln!("{} classes, stretch {x}: {s:?}", classes.len());
            assert!(!s.positive_definite && !s.reason.is_empty(), "{s:?}");
            assert_eq!(s.failing_sphere.is_some(), floppy, "{s:?}");
            assert_eq!(s.backbone_spheres > 0, floppy, "{s:?}");
        }
    }
}
