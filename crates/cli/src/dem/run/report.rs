//! The report of `dem run`: the engine's run (ranks, steps, speed, final pressure) and the last
//! frame read by `cohesion`: its contact statistics and, with `--strength`, the scene's f_c from
//! the measured packing.

use super::{DemRunArgs, EngineRun, PlanSummary, RunFormat};
use crate::dem::deck::{FINAL_DUMP, SCENE_FILE};
use crate::error::CliError;
use crate::output::{Sink, write_json_pretty};
use crate::scene_file::{load_scene, scene_error};
use cohesion_packing::contact_report::{ContactReport, contact_report};
use cohesion_packing::contacts::ContactOptions;
use cohesion_packing::io::read_lammps_dump;
use cohesion_packing::mechanics::BackboneRule;
use cohesion_perc::plan::{StrengthReport, evaluate_scene};
use serde::Serialize;
use std::io::Write;

/// The report (`dem run --format json`).
#[derive(Serialize)]
pub struct DemRunReport {
    /// The run's directory.
    pub directory: String,
    /// The engine's version line.
    pub engine: String,
    /// MPI ranks.
    pub np: usize,
    /// Spheres the deck asked for, and in the last frame.
    pub particles_asked: usize,
    /// Spheres in the last frame.
    pub particles: usize,
    /// Time steps run.
    pub steps: u64,
    /// Wall-clock time of the engine, start-up included (s).
    pub wall_time_s: f64,
    /// particles × steps / wall time.
    pub particle_steps_per_s: f64,
    /// The deck's target pressure (Pa).
    pub target_pressure_pa: f64,
    /// The engine's last pressure (Pa, its virial of contacts and bridges).
    pub engine_pressure_pa: Option<f64>,
    /// Packing fraction of the last frame (`cohesion contacts`).
    pub packing_fraction: f64,
    /// Mean coordination of the last frame (`cohesion contacts`, rattlers included).
    pub mean_coordination: f64,
    /// The `contacts` report of the last frame, its backbone by the deck's friction (the
    /// frictional rule for any friction > 0, as `contacts --backbone frictional`).
    pub contacts: ContactReport,
    /// With `--strength`: the scene's f_c (Pa) from the measured packing.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fc_pa: Option<f64>,
    /// With `--strength`: the `strength` report.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub strength: Option<StrengthReport>,
    /// The deck's messages (insertion, relaxation, end).
    pub engine_messages: Vec<String>,
    /// What may make the packing other than the deck meant.
    pub warnings: Vec<String>,
}

impl DemRunReport {
    /// Reads the last frame of DIR and builds the report.
    pub fn new(a: &DemRunArgs, plan: &PlanSummary, engine: &EngineRun) -> Result<Self, CliError> {
        let dump_path = a.dir.join(FINAL_DUMP);
        let name = dump_path.display().to_string();
        let file = std::fs::File::open(&dump_path).map_err(|e| CliError::io(&name, e))?;
        let packing = read_lammps_dump(std::io::BufReader::new(file))
            .map_err(|e| CliError::Failure(format!("{name}: {e}")))?;
        let opts = ContactOptions {
            backbone_rule: BackboneRule::for_friction(plan.settings.friction.value),
            ..ContactOptions::default()
        };
        let report = contact_report(&packing, &opts)
            .map_err(|e| CliError::Failure(format!("{name}: {e}")))?;
        let contacts = &report.stats;
        let target = plan.settings.pressure_pa.value;
        let mut warnings = Vec::new();
        if contacts.particles_total < plan.n {
            warnings.push(format!(
                "the engine inserted {} of the {} spheres asked for (the rest did not fit without overlap)",
                contacts.particles_total, plan.n
            ));
        }
        let pressure = engine.last.and_then(|r| r.pressure_pa);
        if pressure.is_none_or(|p| p < 0.9 * target) {
            warnings.push(format!(
                "the engine ended at {} Pa, below 90 % of the target {target:.3e} Pa",
                pressure.map_or("an unknown pressure".into(), |p| format!("{p:.3e}"))
            ));
        }
        warnings.extend(
            engine
                .messages
                .iter()
                .filter(|m| m.starts_with("stopped"))
                .cloned(),
        );
        let strength = if a.strength { Some(strength(a)?) } else { None };
        let steps = engine.last.map_or(0, |r| r.step);
        Ok(Self {
            directory: a.dir.display().to_string(),
            engine: engine.version.clone(),
            np: a.np,
            particles_asked: plan.n,
            particles: contacts.particles_total,
            steps,
            wall_time_s: engine.wall_time_s,
            particle_steps_per_s: contacts.particles_total as f64 * steps as f64
                / engine.wall_time_s.max(1e-9),
            target_pressure_pa: target,
            engine_pressure_pa: pressure,
            packing_fraction: contacts.packing_fraction,
            mean_coordination: contacts.mean_coordination,
            fc_pa: strength.as_ref().map(|s| s.fc_pa),
            strength,
            contacts: report,
            engine_messages: engine.messages.clone(),
            warnings,
        })
    }

    /// Writes the report in the chosen format.
    pub fn write(&self, a: &DemRunArgs) -> Result<(), CliError> {
        for w in &self.warnings {
            eprintln!("cohesion: warning: {w}");
        }
        let mut sink = Sink::open(a.output.as_deref())?;
        match a.format {
            RunFormat::Json => write_json_pretty(sink.writer(), self)?,
            RunFormat::Text => self
                .write_text(sink.writer())
                .map_err(|e| CliError::io("output", e))?,
        }
        sink.finish()
    }

    fn write_text(&self, w: &mut dyn Write) -> std::io::Result<()> {
        writeln!(
            w,
            "LIGGGHTS packing in {} ({} ranks)",
            self.directory, self.np
        )?;
        writeln!(
            w,
            "  run                     {} spheres, {} steps in {:.1} s ({:.3e} particle-steps/s)",
            self.particles, self.steps, self.wall_time_s, self.particle_steps_per_s
        )?;
        writeln!(
            w,
            "  pressure                {} Pa (target {:.3e} Pa)",
            self.engine_pressure_pa
                .map_or("-".into(), |p| format!("{p:.4e}")),
            self.target_pressure_pa
        )?;
        crate::packing_cmd::contacts::write_contact_lines(w, &self.contacts.stats)?;
        crate::packing_cmd::contacts::write_backbone_lines(w, &self.contacts.backbone)?;
        if let Some(s) = &self.strength {
            writeln!(
                w,
                "  f_c                     {:.5e} Pa (capillary {:.4e}, van der Waals {:.4e}, friction {:.4e}, viscous {:.4e}){}",
                s.fc_pa,
                s.terms.capillary_pa,
                s.terms.van_der_waals_pa,
                s.terms.friction_pa,
                s.terms.viscous_pa,
                if s.invalid.is_empty() {
                    ""
                } else {
                    " NOT VALID: see --format json"
                }
            )?;
        }
        Ok(())
    }
}

/// The scene of the deck with the last frame as its measured packing: its packing fraction,
/// coordination and partial coordination numbers replace the scene's.
fn strength(a: &DemRunArgs) -> Result<StrengthReport, CliError> {
    let path = a.dir.join(SCENE_FILE);
    let name = path.display().to_string();
    let mut scene = load_scene(Some(&path))?;
    scene.packing.contacts_file = Some(FINAL_DUMP.to_owned());
    scene.packing.packing_fraction = None;
    scene.packing.coordination = None;
    scene.packing.tolerance = None;
    scene.packing_decision = None;
    scene.measured_packing = None;
    scene
        .load_measured_packing(Some(&a.dir))
        .map_err(|e| scene_error(&name, e))?;
    evaluate_scene(&scene).map_err(|e| scene_error(&name, e))
}
