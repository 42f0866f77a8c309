//! The committed simulations against the grid and the refitted packing-fraction model.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use super::simulate::{Simulation, complete, grid};
use cohesion_packing::packing_fraction::cpm;

const COMMITTED: &str = include_str!("../../../../../docs/data/mixture_simulations.json");

fn committed() -> Vec<Simulation> {
    serde_json::from_str(COMMITTED).unwrap()
}

#[test]
fn the_committed_simulations_are_the_whole_grid_in_grid_order() {
    let sims = committed();
    let (slots, missing) = complete(sims.clone());
    assert!(missing.is_empty(), "{missing:?}");
    assert_eq!(slots.len(), grid().len());
    for (s, g) in slots.iter().zip(grid()) {
        assert_eq!(s.as_ref().unwrap().classes, g);
    }
}

#[test]
fn only_the_mixtures_a_file_lacks_are_packed_and_older_ones_are_kept() {
    let mut sims = committed();
    let dropped = sims.remove(28);
    let mut stranger = sims[0].clone();
    stranger.classes = vec![(1e-5, 0.5), (9e-5, 0.5)];
    sims.push(stranger);
    let (slots, missing) = complete(sims);
    assert_eq!(missing.len(), 1);
    assert_eq!(missing[0], (28, dropped.classes));
    assert!(slots[28].is_none());
    // The grid's, then the one that is not the grid's.
    assert_eq!(slots.len(), grid().len() + 1);
    assert_eq!(
        slots.last().unwrap().as_ref().unwrap().classes,
        vec![(1e-5, 0.5), (9e-5, 0.5)]
    );
}

/// (rms, largest |Δφ|) of `cpm-jammed` over the simulations `pick` selects.
fn jammed_error(pick: impl Fn(&Simulation) -> bool) -> (f64, f64) {
    let d: Vec<f64> = committed()
        .iter()
        .filter(|s| pick(s))
        .map(|s| {
            cpm::cpm_packing_fraction_with(&s.classes, 0.64, &cpm::JAMMED_FRICTIONLESS).unwrap()
                - s.packing_fraction
        })
        .collect();
    assert!(d.len() >= 14);
    let rms = (d.iter().map(|x| x * x).sum::<f64>() / d.len() as f64).sqrt();
    (rms, d.iter().fold(0.0, |m, x| f64::max(m, x.abs())))
}

#[test]
fn the_refitted_cpm_is_within_its_stated_error_on_fitted_and_held_out_mixtures() {
    // docs/packing.md: rms 0.0036 fitted; rms 0.0060, at most 0.0199 held out.
    let (rms, max) = jammed_error(|s| cpm::in_jammed_fit_set(&s.classes));
    assert!(rms < 0.0037 && max < 0.0062, "fitted: rms {rms}, max {max}");
    let (rms, max) = jammed_error(|s| !cpm::in_jammed_fit_set(&s.classes));
    assert!(
        rms < 0.0061 && max < 0.0200,
        "held out: rms {rms}, max {max}"
    );
    // De Larrard's constants on the same held-out mixtures: 0.045 (what the refit is for).
    let classic_max = committed()
        .iter()
        .filter(|s| !cpm::in_jammed_fit_set(&s.classes))
        .map(|s| {
            (cpm::cpm_packing_fraction(&s.classes, 0.64, 9.0).unwrap() - s.packing_fraction).abs()
        })
        .fold(0.0, f64::max);
    assert!(classic_max > 0.04, "{classic_max}");
}
