//! SVG line plots (plotters, SVG backend only), written atomically.
//!
//! Axes come from [`ticks`]: SI prefixes in the labels and the axis title (kPa, µm, mN/m), one
//! label per decade on a log axis with minor ticks between, 1-2-5 steps on a linear one. A log
//! axis is drawn on coordinates linear in log₁₀ of the value, so every tick is where `ticks`
//! puts it. The legend sits in its own panel right of the plot, never over a curve.

pub mod ticks;

use crate::error::CliError;
use plotters::prelude::*;
use std::path::Path;

/// One named curve.
pub struct Series {
    /// Legend label.
    pub name: String,
    /// Points (x, y), in drawing order.
    pub points: Vec<(f64, f64)>,
    /// Draw markers only (measured points), no connecting line.
    pub markers_only: bool,
}

impl Series {
    /// A line series.
    pub fn line(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self {
            name: name.into(),
            points,
            markers_only: false,
        }
    }

    /// A scatter series.
    pub fn markers(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self {
            name: name.into(),
            points,
            markers_only: true,
        }
    }
}

/// Axis description.
pub struct AxisSpec {
    /// The quantity ("unconfined yield strength"); the unit follows in parentheses.
    pub label: String,
    /// The SI unit of the values ("Pa", "m", "N/m"): labels then carry an SI prefix chosen from
    /// the data (kPa, µm, mN/m). Empty for a dimensionless quantity or for values already
    /// scaled by the caller (whose unit is then part of `label`).
    pub unit: &'static str,
    /// Logarithmic scale.
    pub log: bool,
}

impl AxisSpec {
    /// An axis of `label` in the SI `unit` (prefixed in the drawing).
    pub fn si(label: impl Into<String>, unit: &'static str, log: bool) -> Self {
        Self {
            label: label.into(),
            unit,
            log,
        }
    }

    /// An axis whose values and label are used as given.
    pub fn plain(label: impl Into<String>, log: bool) -> Self {
        Self::si(label, "", log)
    }

    /// The axis of a scene key or column name, its unit read from the name's SI suffix
    /// (`particles.diameter_m` → m, `stress.major_principal_stress_pa` → Pa).
    pub fn of_key(key: &str, log: bool) -> Self {
        let suffixes: [(&str, &'static str); 12] = [
            ("_n_m", "N/m"),
            ("_pa_s", "Pa s"),
            ("_kg_m3", "kg/m³"),
            ("_m_s", "m/s"),
            ("_1_s", "1/s"),
            ("_m3", "m³"),
            ("_deg", "°"),
            ("_pa", "Pa"),
            ("_m", "m"),
            ("_n", "N"),
            ("_j", "J"),
            ("_k", "K"),
        ];
        for (suffix, unit) in suffixes {
            if let Some(base) = key.strip_suffix(suffix) {
                let prefixed = matches!(unit, "N/m" | "Pa" | "m" | "N" | "J" | "Pa s");
                return Self {
                    label: base.to_owned(),
                    unit: if prefixed { unit } else { "" },
                    log,
                }
                .with_fixed_unit((!prefixed).then_some(unit));
            }
        }
        Self::plain(key, log)
    }

    /// Appends a unit that takes no prefix (°, K, m³) to the label.
    fn with_fixed_unit(mut self, unit: Option<&str>) -> Self {
        if let Some(u) = unit {
            self.label = format!("{} ({u})", self.label);
        }
        self
    }

    fn ticks(&self, lo: f64, hi: f64) -> ticks::Ticks {
        let prefixed = !self.unit.is_empty();
        if self.log {
            ticks::log(lo, hi, prefixed)
        } else {
            ticks::linear(lo, hi, prefixed)
        }
    }

    /// The axis title: the label with the (prefixed) unit.
    fn title(&self, t: &ticks::Ticks) -> String {
        if self.unit.is_empty() {
            return self.label.clone();
        }
        format!("{} ({}{})", self.label, t.prefix.unwrap_or(""), self.unit)
    }
}

const COLOURS: [RGBColor; 12] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
    RGBColor(0, 0, 0),
    RGBColor(255, 187, 120),
];

/// The data range of `values` (positive only on a log axis), padded a little on a linear axis.
fn range(values: impl Iterator<Item = f64>, log: bool) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite() && (!log || *v > 0.0)) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !(lo.is_finite() && hi.is_finite()) {
        return None;
    }
    if lo == hi {
        let pad = if lo == 0.0 { 1.0 } else { 0.1 * lo.abs() };
        return Some(if log {
            (lo / 2.0, hi * 2.0)
        } else {
            (lo - pad, hi + pad)
        });
    }
    Some(if log {
        // A little room at both ends (2 % of the span in log space).
        let pad = 10f64.powf(0.02 * (hi / lo).log10());
        (lo / pad, hi * pad)
    } else {
        let pad = 0.04 * (hi - lo);
        // Non-negative data keep 0 as the floor of the axis.
        let floor = if lo >= 0.0 {
            (lo - pad).max(0.0)
        } else {
            lo - pad
        };
        (floor, hi + pad)
    })
}

/// A value in plot coordinates (log₁₀ on a log axis).
fn to_plot(v: f64, log: bool) -> f64 {
    if log { v.log10() } else { v }
}

/// Width of the legend panel for these names (px).
fn legend_width(series: &[Series]) -> u32 {
    let longest = series
        .iter()
        .map(|s| s.name.chars().count())
        .max()
        .unwrap_or(0);
    (50 + 7 * longest as u32).clamp(120, 560)
}

/// The finite points of a series that its axes can show (positive on a log axis), in plot
/// coordinates.
fn plotted_points(s: &Series, x: &AxisSpec, y: &AxisSpec) -> Vec<(f64, f64)> {
    s.points
        .iter()
        .filter(|p| (!x.log || p.0 > 0.0) && (!y.log || p.1 > 0.0))
        .filter(|p| p.0.is_finite() && p.1.is_finite())
        .map(|p| (to_plot(p.0, x.log), to_plot(p.1, y.log)))
        .collect()
}

/// Draws the series into an SVG file (temporary file + rename).
pub fn line_plot(
    path: &Path,
    title: &str,
    x: &AxisSpec,
    y: &AxisSpec,
    series: &[Series],
) -> Result<(), CliError> {
    let fail = |e: String| CliError::Failure(format!("--plot {}: {e}", path.display()));
    let xs = range(
        series.iter().flat_map(|s| s.points.iter().map(|p| p.0)),
        x.log,
    )
    .ok_or_else(|| fail("no finite x values to plot".into()))?;
    let ys = range(
        series.iter().flat_map(|s| s.points.iter().map(|p| p.1)),
        y.log,
    )
    .ok_or_else(|| fail("no finite (positive, on a log axis) y values to plot".into()))?;
    let (xt, yt) = (x.ticks(xs.0, xs.1), y.ticks(ys.0, ys.1));
    let label_of = |t: &ticks::Ticks, v: f64| -> String {
        t.major
            .iter()
            .find(|(p, _)| (p - v).abs() <= 1e-9 * p.abs().max(1.0))
            .map_or(String::new(), |(_, l)| l.clone())
    };
    let legend_w = legend_width(series);
    let (width, height) = (820 + legend_w, 600);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| fail(e.to_string()))?;
        let (plot_area, legend_area) = root.split_horizontally(width - legend_w);
        let x_range = TickedAxis::new(to_plot(xs.0, x.log), to_plot(xs.1, x.log), &xt);
        let y_range = TickedAxis::new(to_plot(ys.0, y.log), to_plot(ys.1, y.log), &yt);
        let mut chart = ChartBuilder::on(&plot_area)
            .caption(title, ("sans-serif", 22))
            .margin(15)
            .x_label_area_size(55)
            .y_label_area_size(75)
            .build_cartesian_2d(x_range, y_range)
            .map_err(|e| fail(e.to_string()))?;
        let x_title = x.title(&xt);
        let y_title = y.title(&yt);
        chart
            .configure_mesh()
            .x_desc(x_title.as_str())
            .y_desc(y_title.as_str())
            .axis_desc_style(("sans-serif", 16))
            .label_style(("sans-serif", 14))
            .x_label_formatter(&|v| label_of(&xt, *v))
            .y_label_formatter(&|v| label_of(&yt, *v))
            .bold_line_style(RGBColor(200, 200, 200))
            .light_line_style(RGBColor(238, 238, 238))
            .draw()
            .map_err(|e| fail(e.to_string()))?;
        for (i, s) in series.iter().enumerate() {
            let colour = COLOURS[i % COLOURS.len()];
            let pts = plotted_points(s, x, y);
            if !s.markers_only {
                chart
                    .draw_series(LineSeries::new(pts.clone(), colour.stroke_width(2)))
                    .map_err(|e| fail(e.to_string()))?;
            }
            if s.markers_only || pts.len() <= 60 {
                let r = if s.markers_only { 5 } else { 3 };
                chart
                    .draw_series(pts.iter().map(|&p| Circle::new(p, r, colour.filled())))
                    .map_err(|e| fail(e.to_string()))?;
            }
        }
        draw_legend(&legend_area, series).map_err(|e| fail(e.to_string()))?;
        root.present().map_err(|e| fail(e.to_string()))?;
    }
    let mut sink = crate::output::Sink::open_for("--plot", Some(path))?;
    sink.writer()
        .write_all(svg.as_bytes())
        .map_err(|e| CliError::io("--plot", e))?;
    sink.finish()
}

/// A linear plot coordinate whose ticks are exactly the given major (labelled, bold mesh line)
/// and minor (light mesh line) positions.
struct TickedAxis {
    lo: f64,
    hi: f64,
    major: Vec<f64>,
    minor: Vec<f64>,
}

impl TickedAxis {
    fn new(lo: f64, hi: f64, t: &ticks::Ticks) -> Self {
        Self {
            lo,
            hi,
            major: t.major.iter().map(|p| p.0).collect(),
            minor: t.minor.clone(),
        }
    }
}

impl plotters::coord::ranged1d::Ranged for TickedAxis {
    type FormatOption = plotters::coord::ranged1d::DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        let t = (value - self.lo) / (self.hi - self.lo);
        let pixel = f64::from(limit.0) + t * f64::from(limit.1 - limit.0);
        pixel
            .round()
            .clamp(f64::from(i32::MIN / 2), f64::from(i32::MAX / 2)) as i32
    }

    fn key_points<Hint: plotters::coord::ranged1d::KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            self.minor.clone()
        } else {
            self.major.clone()
        }
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.lo..self.hi
    }
}

/// The legend, one entry per series, in its own panel.
fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    series: &[Series],
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let top = 60;
    for (i, s) in series.iter().enumerate() {
        let colour = COLOURS[i % COLOURS.len()];
        let y = top + 24 * i as i32;
        if s.markers_only {
            area.draw(&Circle::new((18, y), 5, colour.filled()))?;
        } else {
            area.draw(&PathElement::new(
                vec![(6, y), (30, y)],
                colour.stroke_width(2),
            ))?;
        }
        area.draw(&Text::new(
            s.name.clone(),
            (38, y - 7),
            ("sans-serif", 14).into_font().color(&BLACK),
        ))?;
    }
    Ok(())
}
