//! Axis ticks a person can read: engineering prefixes (kPa, µm, mN/m), one label per decade on a
//! log axis with unlabelled minor ticks between, "nice" 1-2-5 steps on a linear one.
//!
//! Everything here works on plain numbers; `super` draws with plotters on coordinates in which
//! a log axis is linear in log₁₀ of the value, so that every tick is placed where this module
//! says and no library tick logic (which labels log axes at arbitrary points) is involved.

/// SI prefixes by power of ten, from atto to giga.
const PREFIXES: [(i32, &str); 10] = [
    (-18, "a"),
    (-15, "f"),
    (-12, "p"),
    (-9, "n"),
    (-6, "µ"),
    (-3, "m"),
    (0, ""),
    (3, "k"),
    (6, "M"),
    (9, "G"),
];

/// The power of ten (a multiple of 3) and prefix that show `max_abs` as 1 to 999.
pub fn prefix_for(max_abs: f64) -> (i32, &'static str) {
    if !(max_abs.is_finite() && max_abs > 0.0) {
        return (0, "");
    }
    let e = (max_abs.log10() + 1e-9).floor() as i32;
    let e3 = e.div_euclid(3) * 3;
    PREFIXES
        .iter()
        .copied()
        .min_by_key(|(p, _)| (p - e3).abs())
        .unwrap_or((0, ""))
}

/// A number written briefly: up to four significant digits, no trailing zeros, scientific
/// notation only outside 1e-3 … 1e5 (`50`, `2.5`, `0.001`, `1e-18`).
pub fn short_number(v: f64) -> String {
    if v == 0.0 {
        return "0".to_owned();
    }
    let a = v.abs();
    if (1e-3..1e5).contains(&a) {
        let digits = (3 - a.log10().floor() as i32).clamp(0, 6) as usize;
        let s = format!("{v:.digits$}");
        let s = if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_owned()
        } else {
            s
        };
        if s == "-0" { "0".to_owned() } else { s }
    } else {
        let s = format!("{v:.3e}");
        match s.split_once('e') {
            Some((m, e)) => {
                let m = if m.contains('.') {
                    m.trim_end_matches('0').trim_end_matches('.')
                } else {
                    m
                };
                format!("{m}e{e}")
            }
            None => s,
        }
    }
}

/// The ticks of one axis: positions in plot coordinates (log₁₀ of the value on a log axis),
/// the labelled ones with their text.
#[derive(Debug, Clone, PartialEq)]
pub struct Ticks {
    /// Labelled ticks: (position, label).
    pub major: Vec<(f64, String)>,
    /// Unlabelled minor ticks (positions).
    pub minor: Vec<f64>,
    /// The prefix of the axis title ("k", "µ", ""); `None` when each label carries its own
    /// (a log axis over many decades: "100µ", "1m", "10m").
    pub prefix: Option<&'static str>,
}

/// A 1-2-5 step giving about `target` intervals over `span`.
fn nice_step(span: f64, target: f64) -> f64 {
    let raw = span / target;
    let p = 10f64.powf(raw.log10().floor());
    let m = raw / p;
    let nice = if m < 1.5 {
        1.0
    } else if m < 3.5 {
        2.0
    } else if m < 7.5 {
        5.0
    } else {
        10.0
    };
    nice * p
}

/// Linear ticks over [lo, hi] (values), labels divided by 10^`power`.
fn linear_values(lo: f64, hi: f64) -> Vec<f64> {
    let step = nice_step(hi - lo, 6.0);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last)
        .map(|k| {
            let v = k as f64 * step;
            // Snap round-off (0.30000000000000004) to the step's decimals.
            if v.abs() < step * 1e-9 { 0.0 } else { v }
        })
        .collect()
}

fn label(v: f64, power: i32) -> String {
    short_number(v / 10f64.powi(power))
}

/// Ticks of a linear axis over [lo, hi]; `prefixed` chooses an SI prefix for the labels.
pub fn linear(lo: f64, hi: f64, prefixed: bool) -> Ticks {
    let (power, prefix) = if prefixed {
        prefix_for(lo.abs().max(hi.abs()))
    } else {
        (0, "")
    };
    let major = linear_values(lo, hi)
        .into_iter()
        .map(|v| (v, label(v, power)))
        .collect();
    Ticks {
        major,
        minor: Vec::new(),
        prefix: Some(prefix),
    }
}

/// Ticks of a log axis over the values [lo, hi] (> 0): positions are log₁₀ values. One label
/// per decade (every k-th decade when there are more than ten), minor ticks at 2–9 × 10ⁿ when
/// there are few decades; within less than two decades, labels at 1, 2 and 5 × 10ⁿ, or at every
/// integer multiple where that gives fewer than three, and linear labels within a narrow span.
pub fn log(lo: f64, hi: f64, prefixed: bool) -> Ticks {
    let (major, minor) = log_values(lo, hi);
    // One prefix for the axis while the labels stay short (none below 0.01 of the prefix),
    // else a prefix on each label.
    let (power, prefix) = if prefixed { prefix_for(hi) } else { (0, "") };
    let lowest = major.iter().copied().fold(f64::INFINITY, f64::min);
    let common = !prefixed || lowest / 10f64.powi(power) >= 0.5e-2;
    let major = major
        .into_iter()
        .map(|v| {
            let text = if common {
                label(v, power)
            } else {
                let (p, name) = prefix_for(v);
                format!("{}{name}", label(v, p))
            };
            (v.log10(), text)
        })
        .collect();
    Ticks {
        major,
        minor: minor.into_iter().map(f64::log10).collect(),
        prefix: common.then_some(prefix),
    }
}

/// The major and minor tick values of [`log`], before labelling.
fn log_values(lo: f64, hi: f64) -> (Vec<f64>, Vec<f64>) {
    let (a, b) = (lo.log10(), hi.log10());
    let first = (a - 1e-9).ceil() as i32;
    let last = (b + 1e-9).floor() as i32;
    let decades: Vec<i32> = (first..=last).collect();
    let inside = |v: f64| v.log10() >= a - 1e-9 && v.log10() <= b + 1e-9;
    let mut major: Vec<f64> = Vec::new();
    let mut minor: Vec<f64> = Vec::new();
    if decades.len() >= 3 {
        let every = decades.len().div_ceil(10);
        for (i, &d) in decades.iter().enumerate() {
            let v = 10f64.powi(d);
            if i % every == 0 {
                major.push(v);
            } else {
                minor.push(v);
            }
        }
        if decades.len() <= 6 {
            for d in first - 1..=last {
                for m in 2..=9 {
                    let v = m as f64 * 10f64.powi(d);
                    if inside(v) {
                        minor.push(v);
                    }
                }
            }
        }
    } else {
        for d in first - 1..=last {
            for m in [1.0, 2.0, 5.0] {
                let v = m * 10f64.powi(d);
                if inside(v) {
                    major.push(v);
                }
            }
            for m in [3.0, 4.0, 6.0, 7.0, 8.0, 9.0] {
                let v = m * 10f64.powi(d);
                if inside(v) {
                    minor.push(v);
                }
            }
        }
        if major.len() < 3 {
            // Less than a decade: label every integer multiple inside.
            major = (first - 1..=last)
                .flat_map(|d| (1..=9).map(move |m| m as f64 * 10f64.powi(d)))
                .filter(|v| inside(*v))
                .collect();
            minor.clear();
        }
        if major.len() < 2 {
            major = linear_values(lo, hi)
                .into_iter()
                .filter(|v| *v > 0.0)
                .collect();
            minor.clear();
        }
    }
    (major, minor)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prefixes_and_numbers_read_as_a_person_writes_them() {
        assert_eq!(prefix_for(5e4), (3, "k"));
        assert_eq!(prefix_for(200e-6), (-6, "µ"));
        assert_eq!(prefix_for(0.072), (-3, "m"));
        assert_eq!(prefix_for(1.0), (0, ""));
        assert_eq!(short_number(50.0), "50");
        assert_eq!(short_number(2.5), "2.5");
        assert_eq!(short_number(0.30000000000000004), "0.3");
        assert_eq!(short_number(1e-18), "1e-18");
        assert_eq!(short_number(12345.0), "12345");
    }

    #[test]
    fn a_log_axis_has_one_label_per_decade_and_no_duplicates() {
        let t = log(1e-5, 2e-4, true);
        let labels: Vec<&str> = t.major.iter().map(|(_, l)| l.as_str()).collect();
        assert_eq!(labels, ["10", "20", "50", "100", "200"]);
        assert_eq!(t.prefix, Some("µ"));
        let t = log(3e2, 4e7, true);
        let labels: Vec<&str> = t.major.iter().map(|(_, l)| l.as_str()).collect();
        assert_eq!(labels, ["1k", "10k", "100k", "1M", "10M"]);
        assert_eq!(t.prefix, None);
        assert!(!t.minor.is_empty());
        let positions: Vec<f64> = t.major.iter().map(|p| p.0).collect();
        let mut dedup = positions.clone();
        dedup.dedup();
        assert_eq!(positions, dedup);
        // Thirty decades: at most ten labels.
        assert!(log(1e-20, 1e10, false).major.len() <= 11);
        // Within one decade: every integer multiple, or linear labels.
        let t = log(2.39e3, 16.9e3, true);
        let labels: Vec<&str> = t.major.iter().map(|(_, l)| l.as_str()).collect();
        assert_eq!(labels, ["3", "4", "5", "6", "7", "8", "9", "10"]);
        assert!(log(2.1, 2.9, false).major.len() >= 2);
    }

    #[test]
    fn a_linear_axis_steps_by_one_two_or_five() {
        let t = linear(0.0, 52_000.0, true);
        let labels: Vec<&str> = t.major.iter().map(|(_, l)| l.as_str()).collect();
        assert_eq!(labels, ["0", "10", "20", "30", "40", "50"]);
        assert_eq!(t.prefix, Some("k"));
    }
}
