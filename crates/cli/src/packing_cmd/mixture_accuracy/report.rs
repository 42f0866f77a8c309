//! The analytic side of `mixture --accuracy`: every mixture model's contact fractions and every
//! packing-fraction model's φ against the simulations, as a Markdown report.

use super::simulate::Simulation;
use crate::error::CliError;
use cohesion_packing::mixture::{MixtureModel, predict_mixture_contacts};
use cohesion_packing::packing_fraction::{cpm, yu_standish};
use cohesion_packing::psd::SizeDistribution;
use std::fmt::Write as _;

/// The monosize packing fraction both packing models start from.
const MONOSIZE: f64 = 0.64;

/// Contact fractions keyed "i-j".
type Fractions = Vec<(String, f64)>;
/// Every model's errors against all and load-bearing contacts.
type ModelErrors = Vec<[FractionErrors; 2]>;

/// One model's errors on one simulation: the largest |Δf_ij| and the squares summed.
#[derive(Debug, Clone, Copy, Default)]
struct FractionErrors {
    max: f64,
    sum_sq: f64,
    count: usize,
}

impl FractionErrors {
    fn add(&mut self, e: &Self) {
        self.max = self.max.max(e.max);
        self.sum_sq += e.sum_sq;
        self.count += e.count;
    }

    fn rms(&self) -> f64 {
        (self.sum_sq / self.count.max(1) as f64).sqrt()
    }
}

/// Whether a simulation is among those `shell-area-rattlers`' constants were fitted to.
fn in_fit(s: &Simulation) -> bool {
    cohesion_packing::mixture::rattlers::in_fitted_set(&s.classes)
}

/// Whether most of the finest class rattles (a coarse skeleton with loose fines in its voids).
fn mostly_rattling(s: &Simulation) -> bool {
    s.backbone_fractions.first().is_some_and(|b| *b < 0.5)
}

/// The contact fractions (keyed like the simulation's) and, where the model predicts them, the
/// rattler fractions of a mixture model for a simulated mixture at its simulated mean
/// coordination (no model's fractions depend on it).
fn predicted(
    s: &Simulation,
    model: MixtureModel,
) -> Result<(Fractions, Option<Vec<f64>>), CliError> {
    let bad = |e: cohesion_packing::PackingError| CliError::Failure(e.to_string());
    let psd = SizeDistribution::from_mass_fractions(&s.classes).map_err(bad)?;
    let m = predict_mixture_contacts(&psd, model, s.mean_coordination.max(1e-9)).map_err(bad)?;
    let f = m
        .contact_fractions
        .iter()
        .map(|((i, j), f)| (format!("{i}-{j}"), *f))
        .collect();
    Ok((f, m.rattler_fractions))
}

fn errors(sim: &[(String, f64)], model: &[(String, f64)]) -> FractionErrors {
    let mut e = FractionErrors::default();
    for (k, f) in sim {
        let m = model.iter().find(|(km, _)| km == k).map_or(0.0, |x| x.1);
        let d = (m - f).abs();
        e.max = e.max.max(d);
        e.sum_sq += d * d;
        e.count += 1;
    }
    e
}

/// φ by CPM, LPM and the CPM refitted to jammed packings.
fn packing_fractions(s: &Simulation) -> Result<[f64; 3], CliError> {
    let bad = |e: cohesion_packing::PackingError| CliError::Failure(e.to_string());
    Ok([
        cpm::cpm_packing_fraction(&s.classes, MONOSIZE, cpm::COMPACTION_VIBRATED_COMPRESSED)
            .map_err(bad)?,
        yu_standish::yu_standish_packing_fraction(&s.classes, MONOSIZE).map_err(bad)?,
        cpm::cpm_packing_fraction_with(&s.classes, MONOSIZE, &cpm::JAMMED_FRICTIONLESS)
            .map_err(bad)?,
    ])
}

/// A mixture's name in the tables: `1:r at x % fines` or the three classes.
fn label(s: &Simulation) -> String {
    let coarse = s.classes.last().map_or(1.0, |c| c.0);
    match s.classes.as_slice() {
        [(d, x), _] => format!("1:{:.3} at {:.0} % fines", coarse / d, 100.0 * x),
        c => c
            .iter()
            .map(|(d, x)| format!("{:.3}:{:.0}%", d / coarse, 100.0 * x))
            .collect::<Vec<_>>()
            .join(" + "),
    }
}

fn f3(x: f64) -> String {
    format!("{x:.3}")
}

fn pairs(f: &[(String, f64)]) -> String {
    f.iter()
        .map(|(k, f)| format!("{k} {}", f3(*f)))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Every model's errors on `s` against all contacts and the load-bearing ones, and the rattler
/// fractions of the model that predicts them.
fn model_errors(s: &Simulation) -> Result<(ModelErrors, Option<Vec<f64>>), CliError> {
    let lb = &s.backbone_contact_fractions;
    let mut out = Vec::new();
    let mut rattlers = None;
    for m in MixtureModel::ALL {
        let (f, r) = predicted(s, m)?;
        rattlers = rattlers.or(r);
        out.push([errors(&s.contact_fractions, &f), errors(lb, &f)]);
    }
    Ok((out, rattlers))
}

/// One table row of a simulation.
fn row(
    s: &Simulation,
    e: &[[FractionErrors; 2]],
    rattlers: Option<&[f64]>,
) -> Result<String, CliError> {
    let [cpm_phi, lpm_phi, jammed_phi] = packing_fractions(s)?;
    let jammed_fit = if cpm::in_jammed_fit_set(&s.classes) {
        " (fit)"
    } else {
        ""
    };
    let r = s
        .backbone_fractions
        .iter()
        .enumerate()
        .map(|(i, b)| match rattlers {
            Some(p) => format!("{} ({})", f3(1.0 - b), f3(p[i])),
            None => f3(1.0 - b),
        })
        .collect::<Vec<_>>()
        .join(" / ");
    let cells: Vec<String> = e
        .iter()
        .map(|x| format!("{}; {}", f3(x[0].max), f3(x[1].max)))
        .collect();
    Ok(format!(
        "| {}{} | {} ({}) | {:.4} | {cpm_phi:.4} | {lpm_phi:.4} | {jammed_phi:.4}{jammed_fit} | {:.3}; {:.3} | {r} | {}; {} | {} |",
        label(s),
        if in_fit(s) { " (fit)" } else { "" },
        s.spheres,
        s.counts.last().copied().unwrap_or(0),
        s.packing_fraction,
        s.mean_coordination,
        s.backbone_coordination,
        pairs(&s.contact_fractions),
        pairs(&s.backbone_contact_fractions),
        cells.join(" | ")
    ))
}

/// The report: one row per simulation, then every model's rms and worst cases.
pub(super) fn report(sims: &[Simulation], source: &str) -> Result<String, CliError> {
    let mut w = String::new();
    let models = MixtureModel::ALL;
    let _ = writeln!(w, "# Mixture models against simulated packings\n");
    let _ = writeln!(
        w,
        "Generated by `cohesion mixture --accuracy --simulations {source}` (the simulations: `--regenerate` packs them again, about 20 min on 2 cores). Every mixture is packed by `cohesion pack`'s generator (frictionless spheres jammed at p = 1e-4, seed 1, enough spheres for 150 of the coarsest class up to `--n-max`). All contacts: gaps below 1e-3 of the smaller diameter. Load-bearing contacts: those of the backbone, the 4-core of the force-bearing (overlapping) contacts, left after removing, repeatedly, every sphere with fewer than 4 (d + 1, the fewest a frictionless sphere can be held by); the spheres removed are the rattlers (O'Hern et al. 2003). Z: the mean coordination of all contacts; that of the backbone. Each mixture model predicts f_ij at the simulated mean coordination (no model's split depends on it: they are compared on how they split contacts between classes, not on Z); the packing models predict φ from the monosize 0.64. `shell-area-rattlers` predicts the backbone: its contacts and each class's rattlers; its four constants (`python3 tools/fit_backbone_mixing.py`) were fitted to the rows marked (fit), the others are held out. `cpm-jammed` (the CPM with de Larrard's K = 9 and its three exponents refitted, `python3 tools/fit_jammed_cpm.py`) was fitted to the rows marked (fit) in its column: 10, 40, 60 and 90 % fines at every ratio and the three-class mixture of equal masses; the 25, 50 and 75 % mixtures and the other two three-class ones are held out. The grid: size ratios 1.5, 2, 3 and 5 at 10, 15, 20, 25, 40, 50, 60, 75 and 90 % fines (15 and 20 % added after `shell-area-rattlers` was fitted, so held out at every ratio), 1:10 at 10 % fines only (from 25 % fines on, 150 coarse spheres need 50 000 fines or more, which the generator did not jam within 15 minutes), three three-class mixtures; `--simulations FILE --pack-missing` packs only the grid mixtures FILE lacks and writes it back with them.\n"
    );
    let _ = writeln!(
        w,
        "| mixture | spheres (coarsest) | φ sim | φ CPM | φ LPM | φ CPM-jammed | Z sim: all; backbone | rattlers by class, sim (predicted) | f_ij sim: all contacts; load-bearing | {} |",
        models
            .map(|m| format!("max \\|Δf\\| {} (all; load-bearing)", m.name()))
            .join(" | ")
    );
    let _ = writeln!(
        w,
        "|---|---|---|---|---|---|---|---|---|{}",
        "---|".repeat(models.len())
    );
    // Per model: all contacts, load-bearing, load-bearing on held-out mixtures; worst cases.
    let mut totals = vec![[FractionErrors::default(); 4]; models.len()];
    let mut worst: Vec<[(f64, String); 2]> = vec![Default::default(); models.len()];
    for s in sims {
        let (e, rattlers) = model_errors(s)?;
        for (k, ek) in e.iter().enumerate() {
            for x in 0..2 {
                totals[k][x].add(&ek[x]);
                if ek[x].max > worst[k][x].0 {
                    worst[k][x] = (ek[x].max, label(s));
                }
            }
            if !in_fit(s) {
                totals[k][2].add(&ek[1]);
                if !mostly_rattling(s) {
                    totals[k][3].add(&ek[1]);
                }
            }
        }
        let _ = writeln!(w, "{}", row(s, &e, rattlers.as_deref())?);
    }
    let _ = writeln!(
        w,
        "\n| mixture model | rms Δf, all contacts | max \\|Δf\\| | worst at | rms Δf, load-bearing | max \\|Δf\\| | worst at | load-bearing, held-out mixtures: rms; max | the same where fewer than half the fines rattle |\n|---|---|---|---|---|---|---|---|---|"
    );
    for (k, m) in models.iter().enumerate() {
        let t = &totals[k];
        let _ = writeln!(
            w,
            "| {} | {} | {} | {} | {} | {} | {} | {}; {} | {}; {} |",
            m.name(),
            f3(t[0].rms()),
            f3(t[0].max),
            worst[k][0].1,
            f3(t[1].rms()),
            f3(t[1].max),
            worst[k][1].1,
            f3(t[2].rms()),
            f3(t[2].max),
            f3(t[3].rms()),
            f3(t[3].max)
        );
    }
    packing_summary(&mut w, sims)?;
    let _ = writeln!(
        w,
        "\nTargets (issue 20): every f_ij within 0.03 (rms ≤ 0.015), φ within 0.01. Rows with fewer than 50 spheres of the coarsest class are statistically thin: their f_ij involving that class carry a sampling error of several hundredths."
    );
    Ok(w)
}

/// The packing-fraction models' rms and largest error, over every mixture and over those
/// `cpm-jammed` was not fitted to.
fn packing_summary(w: &mut String, sims: &[Simulation]) -> Result<(), CliError> {
    let mut dphi: [Vec<(f64, String, bool)>; 3] = Default::default();
    for s in sims {
        let held_out = !cpm::in_jammed_fit_set(&s.classes);
        for (k, phi) in packing_fractions(s)?.into_iter().enumerate() {
            dphi[k].push((phi - s.packing_fraction, label(s), held_out));
        }
    }
    let _ = writeln!(
        w,
        "\n| packing model | rms Δφ | largest \\|Δφ\\| | at | held out from `cpm-jammed`'s fit: rms Δφ | largest \\|Δφ\\| | at |\n|---|---|---|---|---|---|---|"
    );
    let summary = |d: &[&(f64, String, bool)]| {
        let rms = (d.iter().map(|x| x.0 * x.0).sum::<f64>() / d.len().max(1) as f64).sqrt();
        let (dmax, at) = d
            .iter()
            .max_by(|a, b| a.0.abs().total_cmp(&b.0.abs()))
            .map_or((0.0, String::new()), |x| (x.0, x.1.clone()));
        format!("{rms:.4} | {dmax:+.4} | {at}")
    };
    for (name, d) in [
        "CPM (`--packing-model cpm`)",
        "LPM (`--packing-model yu-standish`)",
        "CPM refitted (`--packing-model cpm-jammed`)",
    ]
    .into_iter()
    .zip(&dphi)
    {
        let all: Vec<_> = d.iter().collect();
        let held: Vec<_> = d.iter().filter(|x| x.2).collect();
        let _ = writeln!(w, "| {name} | {} | {} |", summary(&all), summary(&held));
    }
    Ok(())
}

/// The measured error map of the default mixture model (`--error-map FILE`, committed as
/// `crates/packing/data/mixture_model_error.csv`, which the planner reads): one row per binary
/// simulation, its largest |Δf_ij| over all contacts and over the load-bearing ones (the
/// backbone's, which the model predicts and the planner reads).
pub(super) fn error_map(sims: &[Simulation]) -> Result<String, CliError> {
    let mut w = csv::WriterBuilder::new()
        .terminator(csv::Terminator::Any(b'\n'))
        .from_writer(Vec::new());
    let fail = |e: csv::Error| CliError::Failure(format!("error map: {e}"));
    w.write_record([
        "size_ratio",
        "fines_mass_fraction",
        "max_abs_df",
        "max_abs_df_load_bearing",
    ])
    .map_err(fail)?;
    let default = MixtureModel::ALL
        .iter()
        .position(|&m| m == MixtureModel::default())
        .unwrap_or(0);
    for s in sims {
        let [(d_fine, fines), (d_coarse, _)] = s.classes.as_slice() else {
            continue;
        };
        let (e, _) = model_errors(s)?;
        let [all, load_bearing] = &e[default];
        w.write_record([
            format!("{:.6}", d_coarse / d_fine),
            format!("{fines}"),
            format!("{:.6}", all.max),
            format!("{:.6}", load_bearing.max),
        ])
        .map_err(fail)?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| CliError::Failure(format!("error map: {e}")))?;
    String::from_utf8(bytes).map_err(|e| CliError::Failure(format!("error map: {e}")))
}
