//! Parameter sweeps: cartesian grids over numeric scene keys, interleaved shards, and
//! deterministic parallel evaluation (rayon; the same rows, in grid order, for any thread count).

use crate::error::{PercError, Result};
use crate::extended::StrengthTerms;
use crate::plan::evaluate_terms;
use crate::scene::Scene;
use rayon::prelude::*;

/// One varied key: `KEY=START:STOP:N[:log]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// Dotted scene key.
    pub key: String,
    /// The values, in order.
    pub values: Vec<f64>,
}

impl Axis {
    /// Parses `KEY=START:STOP:N` (linear) or `KEY=START:STOP:N:log` (geometric).
    ///
    /// ```
    /// # use cohesion_perc::sweep::Axis;
    /// let a = Axis::parse("binder.mass_fraction=0.001:0.1:3:log").unwrap();
    /// assert_eq!(a.values, vec![0.001, 0.01, 0.1]);
    /// let b = Axis::parse("particles.diameter_m=10e-6:50e-6:5").unwrap();
    /// assert_eq!(b.values[1], 20e-6);
    /// ```
    pub fn parse(spec: &str) -> Result<Self> {
        Ok(AxisSpec::parse(spec)?.axis())
    }
}

/// The most values one axis may have (80 MB of values).
pub const MAX_AXIS_POINTS: usize = 10_000_000;
/// The most points a grid may have.
pub const MAX_GRID_POINTS: usize = 1_000_000_000;

/// A parsed `KEY=START:STOP:N[:log]`, before its values are made.
#[derive(Debug, Clone, PartialEq)]
struct AxisSpec {
    key: String,
    start: f64,
    stop: f64,
    n: usize,
    log: bool,
}

impl AxisSpec {
    fn parse(spec: &str) -> Result<Self> {
        let bad = |why: &str| PercError::Scene {
            location: String::new(),
            message: format!("--vary {spec}: {why} (expected KEY=START:STOP:N[:log])"),
        };
        let (key, range) = spec.split_once('=').ok_or_else(|| bad("missing '='"))?;
        let parts: Vec<&str> = range.split(':').collect();
        if !(parts.len() == 3 || parts.len() == 4) {
            return Err(bad("wrong number of ':' fields"));
        }
        let num = |s: &str, what: &str| -> Result<f64> {
            s.trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| bad(&format!("{what} '{s}' is not a finite number")))
        };
        let start = num(parts[0], "START")?;
        let stop = num(parts[1], "STOP")?;
        let n: usize = parts[2]
            .trim()
            .parse()
            .ok()
            .filter(|n| (1..=MAX_AXIS_POINTS).contains(n))
            .ok_or_else(|| {
                bad(&format!(
                    "N '{}' must be an integer in [1, {MAX_AXIS_POINTS}] (the limit of one axis)",
                    parts[2]
                ))
            })?;
        let log = match parts.get(3).map(|s| s.trim()) {
            None | Some("lin") => false,
            Some("log") => true,
            Some(other) => return Err(bad(&format!("step '{other}' must be 'log' or 'lin'"))),
        };
        if log && !(start > 0.0 && stop > 0.0) {
            return Err(bad("log steps need START > 0 and STOP > 0"));
        }
        let key = key.trim().to_owned();
        if !(Scene::NUMERIC_KEYS.contains(&key.as_str()) || key == "particles.fines_mass_fraction")
        {
            return Err(bad(&format!(
                "'{key}' is not a numeric scene key; expected one of {} or particles.fines_mass_fraction",
                Scene::NUMERIC_KEYS.join(", ")
            )));
        }
        Ok(Self {
            key,
            start,
            stop,
            n,
            log,
        })
    }

    fn axis(self) -> Axis {
        let Self {
            key,
            start,
            stop,
            n,
            log,
        } = self;
        let values = (0..n)
            .map(|i| {
                if n == 1 || i == 0 {
                    start
                } else if i == n - 1 {
                    stop
                } else {
                    let t = i as f64 / (n - 1) as f64;
                    let v = if log {
                        start * (stop / start).powf(t)
                    } else {
                        (start * (n - 1 - i) as f64 + stop * i as f64) / (n - 1) as f64
                    };
                    snap_to_15_digits(v)
                }
            })
            .collect();
        Axis { key, values }
    }
}

/// Rounds to 15 significant digits, so that 10e-6:100e-6:5 steps by 3.25e-5 and not by
/// 3.2500000000000004e-5: the value evaluated is the value printed.
fn snap_to_15_digits(v: f64) -> f64 {
    format!("{v:.14e}").parse().unwrap_or(v)
}

/// A cartesian grid; the last axis varies fastest.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    /// The axes in the order given.
    pub axes: Vec<Axis>,
}

impl Grid {
    /// A grid of the given axes (at least one, at most 10⁹ points).
    pub fn new(axes: Vec<Axis>) -> Result<Self> {
        if axes.is_empty() {
            return Err(PercError::Scene {
                location: String::new(),
                message: "sweep: give at least one --vary KEY=START:STOP:N[:log]".into(),
            });
        }
        let mut total: usize = 1;
        for a in &axes {
            total = total
                .checked_mul(a.values.len())
                .filter(|&t| t <= 1_000_000_000)
                .ok_or_else(|| PercError::Scene {
                    location: String::new(),
                    message: "sweep: the grid has more than 1e9 points".into(),
                })?;
        }
        for (i, a) in axes.iter().enumerate() {
            if axes[..i].iter().any(|b| b.key == a.key) {
                return Err(PercError::Scene {
                    location: String::new(),
                    message: format!("sweep: {} is varied twice", a.key),
                });
            }
        }
        Ok(Self { axes })
    }

    /// The grid of `--vary` specs, its size checked (at most [`MAX_GRID_POINTS`]) before any
    /// axis's values are made.
    ///
    /// ```
    /// # use cohesion_perc::sweep::Grid;
    /// let specs = ["packing.shear_layers=1:2:10000000", "binder.mass_fraction=0.01:0.02:10000000"];
    /// let e = Grid::parse(&specs).unwrap_err().to_string();
    /// assert!(e.contains("1e14") && e.contains("1e9"), "{e}");
    /// ```
    pub fn parse(specs: &[impl AsRef<str>]) -> Result<Self> {
        let parsed = specs
            .iter()
            .map(|s| AxisSpec::parse(s.as_ref()))
            .collect::<Result<Vec<_>>>()?;
        let total = parsed
            .iter()
            .try_fold(1usize, |t, a| t.checked_mul(a.n))
            .filter(|&t| t <= MAX_GRID_POINTS);
        if total.is_none() {
            let product: f64 = parsed.iter().map(|a| a.n as f64).product();
            return Err(PercError::Scene {
                location: String::new(),
                message: format!(
                    "sweep: the grid has {product:e} points, more than the limit of 1e9"
                ),
            });
        }
        Self::new(parsed.into_iter().map(AxisSpec::axis).collect())
    }

    /// Number of grid points.
    pub fn len(&self) -> usize {
        self.axes.iter().map(|a| a.values.len()).product()
    }

    /// True for an empty grid (never, by construction).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The values of point `index` (grid order, last axis fastest).
    pub fn point(&self, mut index: usize) -> Vec<f64> {
        let mut out = vec![0.0; self.axes.len()];
        for (slot, axis) in out.iter_mut().zip(&self.axes).rev() {
            let n = axis.values.len();
            *slot = axis.values[index % n];
            index /= n;
        }
        out
    }
}

/// `--shard K/N`: the K-th (1-based) of N interleaved parts: indices K−1, K−1+N, …
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// 1-based shard number.
    pub k: usize,
    /// Number of shards.
    pub n: usize,
}

impl Shard {
    /// Parses `K/N` with 1 ≤ K ≤ N.
    pub fn parse(spec: &str) -> Result<Self> {
        let bad = || PercError::Scene {
            location: String::new(),
            message: format!("--shard {spec}: expected K/N with 1 <= K <= N"),
        };
        let (k, n) = spec.split_once('/').ok_or_else(bad)?;
        let k: usize = k.trim().parse().map_err(|_| bad())?;
        let n: usize = n.trim().parse().map_err(|_| bad())?;
        if k == 0 || n == 0 || k > n {
            return Err(bad());
        }
        Ok(Self { k, n })
    }

    /// The grid indices of this shard.
    pub fn indices(self, total: usize) -> impl Iterator<Item = usize> {
        (self.k - 1..total).step_by(self.n)
    }
}

/// One evaluated grid point.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepRow {
    /// Grid index.
    pub index: usize,
    /// The varied values, in axis order.
    pub values: Vec<f64>,
    /// The strength terms (f_c is their sum).
    pub terms: StrengthTerms,
}

/// Evaluates the given grid indices in parallel, returning rows in the order of `indices`.
///
/// A point whose scene is invalid (a value out of range) stops the sweep with an error naming
/// the point. Results do not depend on the number of threads.
pub fn evaluate_points(base: &Scene, grid: &Grid, indices: &[usize]) -> Result<Vec<SweepRow>> {
    indices
        .par_iter()
        // About 8 tasks per thread, not more: fewer scene clones and task hand-offs (a 10⁴-point
        // basic sweep scales 1.7–1.8× on 2 threads instead of 1.2–1.5×), yet small sweeps of
        // expensive points still spread over every thread.
        .with_min_len((indices.len() / (8 * rayon::current_num_threads())).max(1))
        // One scene per worker task, reused: every point overwrites all varied keys.
        .map_init(
            || base.clone(),
            |scene, &index| {
                let values = grid.point(index);
                for (axis, &v) in grid.axes.iter().zip(&values) {
                    scene.set_number(&axis.key, v)?;
                }
                let at = |e: PercError| {
                    let point: Vec<String> = grid
                        .axes
                        .iter()
                        .zip(&values)
                        .map(|(a, v)| format!("{}={v:?}", a.key))
                        .collect();
                    PercError::Scene {
                        location: format!("grid point {index} ({}): ", point.join(", ")),
                        message: e.to_string(),
                    }
                };
                scene.validate().map_err(at)?;
                scene.refresh_packing().map_err(at)?;
                let terms = evaluate_terms(scene).map_err(at)?;
                Ok(SweepRow {
                    index,
                    values,
                    terms,
                })
            },
        )
        .collect()
}

/// What a sweep says before its first row: the scene's unit slips, axis values that look like
/// unit slips (`--vary KEY: ...`), and a varied key that changes nothing in this scene (the
/// same terms at both ends of its axis), with why.
pub fn axis_warnings(scene: &Scene, grid: &Grid) -> Vec<String> {
    use crate::plausibility::scene_warnings;
    let base = scene_warnings(scene);
    let mut out = base.clone();
    for axis in &grid.axes {
        let (Some(&first), Some(&last)) = (axis.values.first(), axis.values.last()) else {
            continue;
        };
        let at = |v: f64| {
            let mut s = scene.clone();
            s.set_number(&axis.key, v).ok()?;
            Some(s)
        };
        let (Some(a), Some(b)) = (at(first), at(last)) else {
            continue;
        };
        let mut said = std::collections::HashSet::new();
        for s in [&a, &b] {
            for w in scene_warnings(s) {
                if !base.contains(&w) && said.insert(w.clone()) {
                    out.push(format!("--vary {}: {w}", axis.key));
                }
            }
        }
        if first != last
            && let (Ok(ta), Ok(tb)) = (evaluate_terms(&a), evaluate_terms(&b))
            && ta == tb
        {
            let why = if axis.key.starts_with("environment.") && scene.binder.is_some() {
                "the scene has a binder, whose bridges fill the contacts: humidity and temperature enter no model it uses"
            } else {
                "the key enters no model this scene uses (`cohesion strength` lists the models used and the skipped terms)"
            };
            out.push(format!(
                "--vary {}: changes nothing in this scene (f_c and its terms are the same at {first} and {last}): {why}",
                axis.key
            ));
        }
    }
    out
}

/// The flow state of a point whose σ₁ is known, as `strength` gives it: ffc (None without
/// cohesion), its flowability class, and whether it is a valid Mohr state (f_c ≤ σ₁).
pub fn flow_state(sigma1_pa: f64, fc_pa: f64) -> (Option<f64>, String, bool) {
    let ffc = crate::comparators::jenike::flow_factor(sigma1_pa, fc_pa);
    (
        ffc,
        crate::plan::model_flowability(ffc),
        ffc.is_none_or(|f| f >= 1.0),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_order_has_the_last_axis_fastest() {
        let g = Grid::new(vec![
            Axis::parse("packing.shear_layers=1:2:2").unwrap(),
            Axis::parse("binder.mass_fraction=0.01:0.03:3").unwrap(),
        ])
        .unwrap();
        assert_eq!(g.len(), 6);
        assert_eq!(g.point(0), vec![1.0, 0.01]);
        assert_eq!(g.point(2), vec![1.0, 0.03]);
        assert_eq!(g.point(3), vec![2.0, 0.01]);
    }

    #[test]
    fn shards_partition_the_grid() {
        let total = 10;
        let mut seen: Vec<usize> = (1..=3)
            .flat_map(|k| {
                Shard::parse(&format!("{k}/3"))
                    .unwrap()
                    .indices(total)
                    .collect::<Vec<_>>()
            })
            .collect();
        seen.sort_unstable();
        assert_eq!(seen, (0..total).collect::<Vec<_>>());
        assert!(Shard::parse("0/3").is_err() && Shard::parse("4/3").is_err());
    }

    #[test]
    fn bad_specs_are_errors() {
        for spec in [
            "x=1:2:3",
            "binder.mass_fraction=1:2",
            "binder.mass_fraction=0:1:3:log",
            "binder.mass_fraction=a:1:3",
            "binder.mass_fraction=0:1:0",
        ] {
            assert!(Axis::parse(spec).is_err(), "{spec}");
        }
    }
}
