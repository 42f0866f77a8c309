//! `cohesion strength [SCENE]`.

use crate::error::CliError;
use crate::output::{Format, RecordWriter, Sink, Value, write_json_pretty};
use crate::scene_file::{load_scene, scene_error};
use clap::Args;
use cohesion_perc::plan::{StrengthReport, evaluate_scene};
use std::io::Write;
use std::path::PathBuf;

/// `cohesion strength`.
#[derive(Debug, Args)]
pub struct StrengthArgs {
    /// Scene file (TOML); the embedded default scene (50 um glass beads, 1 wt% mineral oil) when absent.
    pub scene: Option<PathBuf>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
    /// Write the result to FILE (atomically) instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub output: Option<PathBuf>,
}

/// Runs `strength`.
pub fn run(a: StrengthArgs) -> Result<(), CliError> {
    let scene = load_scene(a.scene.as_deref())?;
    let name = a
        .scene
        .as_ref()
        .map_or("default scene".to_owned(), |p| p.display().to_string());
    let report = evaluate_scene(&scene).map_err(|e| scene_error(&name, e))?;
    let mut sink = Sink::open(a.output.as_deref())?;
    match a.format {
        Format::Json => write_json_pretty(sink.writer(), &report)?,
        Format::Csv => {
            let columns = vec![
                "fc_pa",
                "capillary_pa",
                "van_der_waals_pa",
                "friction_pa",
                "viscous_pa",
                "ffc",
                "flowability",
                "valid",
            ];
            let mut w = RecordWriter::new(sink.writer(), Format::Csv, columns, true)?;
            w.write(&[
                Value::Num(report.fc_pa),
                Value::Num(report.terms.capillary_pa),
                Value::Num(report.terms.van_der_waals_pa),
                Value::Num(report.terms.friction_pa),
                Value::Num(report.terms.viscous_pa),
                report.ffc.map_or(Value::Missing, Value::Num),
                report
                    .flowability
                    .clone()
                    .map_or(Value::Missing, Value::Str),
                Value::Str(report.invalid.is_empty().to_string()),
            ])?;
            w.finish()?;
        }
        Format::Text => {
            write_text(sink.writer(), &name, &report).map_err(|e| CliError::io("output", e))?
        }
    }
    sink.finish()
}

fn write_text(w: &mut dyn Write, name: &str, r: &StrengthReport) -> std::io::Result<()> {
    let share = |x: f64| {
        if r.fc_pa > 0.0 {
            100.0 * x / r.fc_pa
        } else {
            0.0
        }
    };
    writeln!(w, "Unconfined yield strength of {name}")?;
    let flag = if r.invalid.is_empty() {
        ""
    } else {
        "  NOT A VALID RESULT (see Invalid below)"
    };
    writeln!(w, "  f_c              {:.4e} Pa{flag}", r.fc_pa)?;
    let t = &r.terms;
    for (term, pa) in [
        ("capillary", t.capillary_pa),
        ("van der Waals", t.van_der_waals_pa),
        ("friction", t.friction_pa),
        ("viscous", t.viscous_pa),
    ] {
        writeln!(w, "    {term:<15}{pa:.4e} Pa ({:.1} %)", share(pa))?;
    }
    if let (Some(ffc), Some(class)) = (r.ffc, &r.flowability) {
        writeln!(w, "  ffc              {ffc:.3}: {class}")?;
    } else if let Some(class) = &r.flowability {
        writeln!(w, "  ffc              -: {class}")?;
    }
    if let Some(f) = &r.flow_function {
        writeln!(
            w,
            "  flow function    f_c = {:.4e} Pa + {:.4} sigma1 (Tomas, kappa = {})",
            f.fc0_pa, f.slope, f.consolidation_coefficient
        )?;
    }
    writeln!(
        w,
        "  comparators      Rumpf f_c {:.4e} Pa{}",
        r.comparators.rumpf_fc_pa,
        r.comparators
            .schubert_fc_pa
            .map_or(String::new(), |s| format!(", Schubert f_c {s:.4e} Pa"))
    )?;
    if !r.invalid.is_empty() {
        writeln!(w, "Invalid:")?;
        for s in &r.invalid {
            writeln!(w, "  - {s}")?;
        }
    }
    writeln!(w, "Models used:")?;
    for m in &r.models_used {
        writeln!(w, "  - {m}")?;
    }
    if !r.skipped.is_empty() {
        writeln!(w, "Skipped:")?;
        for s in &r.skipped {
            writeln!(w, "  - {}: {}", s.term, s.why)?;
        }
    }
    if !r.warnings.is_empty() {
        writeln!(w, "Warnings:")?;
        for s in &r.warnings {
            writeln!(w, "  - {s}")?;
        }
    }
    writeln!(w, "Assumptions:")?;
    for s in &r.assumptions {
        writeln!(w, "  - {s}")?;
    }
    Ok(())
}
