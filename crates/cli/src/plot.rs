//! SVG line plots (plotters, SVG backend only), written atomically.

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
    /// Label with unit.
    pub label: String,
    /// Logarithmic scale.
    pub log: bool,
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
        (lo, hi)
    } else {
        (lo, hi + 0.05 * (hi - lo))
    })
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
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 600)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| fail(e.to_string()))?;
        macro_rules! draw {
            ($xr:expr, $yr:expr) => {{
                let mut chart = ChartBuilder::on(&root)
                    .caption(title, ("sans-serif", 22))
                    .margin(15)
                    .x_label_area_size(50)
                    .y_label_area_size(80)
                    .build_cartesian_2d($xr, $yr)
                    .map_err(|e| fail(e.to_string()))?;
                chart
                    .configure_mesh()
                    .x_desc(x.label.as_str())
                    .y_desc(y.label.as_str())
                    .x_label_formatter(&|v| format!("{v:.3e}"))
                    .y_label_formatter(&|v| format!("{v:.3e}"))
                    .draw()
                    .map_err(|e| fail(e.to_string()))?;
                for (i, s) in series.iter().enumerate() {
                    let colour = COLOURS[i % COLOURS.len()];
                    let pts: Vec<(f64, f64)> = s
                        .points
                        .iter()
                        .copied()
                        .filter(|p| (!x.log || p.0 > 0.0) && (!y.log || p.1 > 0.0))
                        .collect();
                    if s.markers_only {
                        chart
                            .draw_series(pts.iter().map(|&p| Circle::new(p, 5, colour.filled())))
                            .map_err(|e| fail(e.to_string()))?
                            .label(s.name.as_str())
                            .legend(move |(px, py)| Circle::new((px + 10, py), 5, colour.filled()));
                        continue;
                    }
                    chart
                        .draw_series(LineSeries::new(pts.clone(), colour.stroke_width(2)))
                        .map_err(|e| fail(e.to_string()))?
                        .label(s.name.as_str())
                        .legend(move |(px, py)| {
                            PathElement::new(vec![(px, py), (px + 20, py)], colour.stroke_width(2))
                        });
                    if pts.len() <= 60 {
                        chart
                            .draw_series(pts.iter().map(|&p| Circle::new(p, 3, colour.filled())))
                            .map_err(|e| fail(e.to_string()))?;
                    }
                }
                chart
                    .configure_series_labels()
                    .background_style(WHITE.mix(0.8))
                    .border_style(BLACK)
                    .draw()
                    .map_err(|e| fail(e.to_string()))?;
            }};
        }
        match (x.log, y.log) {
            (false, false) => draw!(xs.0..xs.1, ys.0..ys.1),
            (true, false) => draw!((xs.0..xs.1).log_scale(), ys.0..ys.1),
            (false, true) => draw!(xs.0..xs.1, (ys.0..ys.1).log_scale()),
            (true, true) => draw!((xs.0..xs.1).log_scale(), (ys.0..ys.1).log_scale()),
        }
        root.present().map_err(|e| fail(e.to_string()))?;
    }
    let mut sink = crate::output::Sink::open(Some(path))?;
    sink.writer()
        .write_all(svg.as_bytes())
        .map_err(|e| CliError::io("--plot", e))?;
    sink.finish()
}
