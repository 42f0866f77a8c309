//! `cohesion contacts FILE`: the contact statistics of a packing, a dump (one frame or every
//! frame) or a data file, and its pairs for `force --input`.

use super::*;
use cohesion_packing::contact_report::{ContactReport, contact_report};
use cohesion_packing::mechanics::{BackboneRule, BackboneStats};

/// `cohesion contacts`.
#[derive(Debug, Args)]
pub struct ContactsArgs {
    /// Packing file or dump ('-' for stdin).
    pub file: PathBuf,
    /// Input format.
    #[arg(long, value_enum, default_value_t = InputFormat::Packing)]
    pub format_in: InputFormat,
    /// The frame of a lammps-dump: its index from 0, `last` (the default) or `all` (one
    /// report per frame, with its timestep).
    #[arg(long, value_name = "N|last|all")]
    pub frame: Option<String>,
    /// A gap below REL × the smaller diameter of a pair is a contact.
    #[arg(long, default_value_t = 1e-3)]
    pub gap_tolerance: f64,
    /// Which spheres carry load (the backbone_* statistics): frictionless (at least 4
    /// overlapping contacts, as `pack`'s packings) or frictional (at least 2: a DEM packing made
    /// with sliding friction).
    #[arg(long, value_enum, default_value_t = Backbone::Frictionless)]
    pub backbone: Backbone,
    /// Class edges as comma-separated diameters (m), for continuous distributions.
    #[arg(long, value_delimiter = ',', conflicts_with = "psd")]
    pub classes: Option<Vec<f64>>,
    /// Bin the spheres into the classes of a measured size distribution (PSD CSV file,
    /// docs/cli.md), as `mixture --psd` and `pack --psd` discretise it.
    #[arg(long, value_name = "FILE")]
    pub psd: Option<PathBuf>,
    /// At most this many classes from --psd.
    #[arg(long, value_name = "K", requires = "psd")]
    pub psd_classes: Option<usize>,
    /// Also write every contact to FILE (CSV, atomically), one row per pair in the columns
    /// `force --input` reads: i, j (sphere indices from 0), geometry, r1_m, r2_m, separation_m.
    #[arg(long, value_name = "FILE")]
    pub pairs: Option<PathBuf>,
    /// With --pairs: the bridge volume of every pair (m³), for `force capillary --input`.
    #[arg(long, requires_all = ["pairs", "contact_angle_deg", "surface_tension_n_m"])]
    pub volume_m3: Option<f64>,
    /// With --pairs: the contact angle of every bridge (degrees).
    #[arg(long, requires = "volume_m3")]
    pub contact_angle_deg: Option<f64>,
    /// With --pairs: the surface tension of every bridge (N/m).
    #[arg(long, requires = "volume_m3")]
    pub surface_tension_n_m: Option<f64>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
    /// Write the result to FILE (atomically) instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub output: Option<PathBuf>,
}

/// `contacts --backbone`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Backbone {
    /// At least d + 1 = 4 overlapping contacts.
    Frictionless,
    /// At least 2 overlapping contacts.
    Frictional,
}

impl From<Backbone> for BackboneRule {
    fn from(b: Backbone) -> Self {
        match b {
            Backbone::Frictionless => Self::Frictionless,
            Backbone::Frictional => Self::Frictional,
        }
    }
}

fn report_json(r: &ContactReport) -> Result<Value, CliError> {
    // The library's serialization is the report (field order and all), as the binding's.
    serde_json::to_value(r).map_err(|e| CliError::Failure(format!("contacts report: {e}")))
}

/// Whether a packing has contacts but no backbone (no sphere held by enough overlapping
/// contacts).
fn backbone_is_empty(r: &ContactReport) -> bool {
    r.stats.contacts > 0 && r.backbone.coordination == 0.0
}

/// Says (on stderr) why the load-bearing statistics of a packing with contacts are all zero:
/// they are a soft-sphere packing's, and this one has no sphere held by enough overlaps.
fn warn_empty_backbone(name: &str, timestep: Option<u64>, r: &ContactReport) {
    if backbone_is_empty(r) {
        let at = timestep.map_or(String::new(), |t| {
            format!(" (timestep {t}, the first such frame)")
        });
        eprintln!(
            "cohesion: warning: {name}{at}: the backbone is empty: {} contacts within the gap tolerance, but no sphere has {} or more overlapping ones; the backbone_* statistics are those of a jammed soft-sphere packing (a hard-sphere packing, whose spheres only touch, or an unjammed one has none); read the contacts within the gap tolerance instead",
            r.stats.contacts, r.backbone.min_contacts
        );
    }
}

/// The text lines of the backbone.
pub(crate) fn write_backbone_lines(w: &mut dyn Write, b: &BackboneStats) -> std::io::Result<()> {
    let rule = if b.min_contacts >= 4 {
        "frictionless"
    } else {
        "frictional"
    };
    writeln!(
        w,
        "  backbone ({}-core of the overlapping contacts, the {rule} criterion): coordination {:.4}",
        b.min_contacts, b.coordination
    )?;
    for (i, (f, z)) in b
        .backbone_fractions
        .iter()
        .zip(&b.partial_coordination)
        .enumerate()
    {
        writeln!(
            w,
            "    class {i}: {f:.4} of its particles load-bearing, Z^b_i{i} = {z:?}"
        )?;
    }
    for (k, f) in &b.contact_fractions {
        writeln!(w, "    f^b_{k} = {f:.5}")?;
    }
    Ok(())
}

/// The bridge columns of `--pairs`, checked (a value a bridge cannot have is refused here, not
/// on every row of a later batch).
fn bridge_columns(a: &ContactsArgs) -> Result<Option<pairs::BridgeColumns>, CliError> {
    let (Some(v), Some(theta), Some(gamma)) =
        (a.volume_m3, a.contact_angle_deg, a.surface_tension_n_m)
    else {
        return Ok(None);
    };
    let bad = |flag: &str, value: f64, valid: &str| {
        CliError::input(format!("{flag} = {value} is out of range: must be {valid}"))
    };
    if !(v.is_finite() && v >= 0.0) {
        return Err(bad("--volume-m3", v, "finite and >= 0 (m³)"));
    }
    if !(0.0..=180.0).contains(&theta) {
        return Err(bad("--contact-angle-deg", theta, "in [0, 180] (degrees)"));
    }
    if !(gamma.is_finite() && gamma > 0.0) {
        return Err(bad("--surface-tension-n-m", gamma, "finite and > 0 (N/m)"));
    }
    Ok(Some(pairs::BridgeColumns {
        volume_m3: v,
        contact_angle_deg: theta,
        surface_tension_n_m: gamma,
    }))
}

/// `--frame`, checked against the input format.
fn frame_choice(a: &ContactsArgs) -> Result<Frames, CliError> {
    let Some(text) = a.frame.as_deref() else {
        return Ok(Frames::Last);
    };
    if a.format_in != InputFormat::LammpsDump {
        return Err(CliError::input(
            "--frame applies to --format-in lammps-dump (a packing or data file has one frame)",
        ));
    }
    match text {
        "last" => Ok(Frames::Last),
        "all" => Ok(Frames::All),
        n => n.parse().map(Frames::Index).map_err(|_| {
            CliError::input(format!(
                "--frame {n}: expected a frame index from 0, last or all"
            ))
        }),
    }
}

/// The packing (or the chosen frames of a dump, with their timesteps) in the input.
fn read_frames(
    a: &ContactsArgs,
    reader: Box<dyn std::io::BufRead>,
    name: &str,
) -> Result<Vec<(Option<u64>, Packing)>, CliError> {
    let one = |p: Packing| vec![(None, p)];
    match a.format_in {
        InputFormat::Packing => read_packing(reader).map(one),
        InputFormat::LammpsData => cohesion_packing::io::read_lammps_data(reader).map(one),
        InputFormat::LammpsDump => read_lammps_dump_frames(reader, frame_choice(a)?)
            .map(|frames| frames.into_iter().map(|(t, p)| (Some(t), p)).collect()),
    }
    .map_err(|e| CliError::input(format!("{name}: {e}")))
}

/// One report per frame of a dump: JSON `frames` (each with its `timestep`), CSV with a
/// `timestep` column, text one line per frame.
fn write_frames(
    a: &ContactsArgs,
    name: &str,
    frames: &[(Option<u64>, Packing)],
    opts: &ContactOptions,
) -> Result<(), CliError> {
    let mut reports = Vec::with_capacity(frames.len());
    let mut warned = false;
    for (t, p) in frames {
        let r = contact_report(p, opts)
            .map_err(|e| CliError::input(format!("{name}: timestep {}: {e}", t.unwrap_or(0))))?;
        if !warned && backbone_is_empty(&r) {
            warn_empty_backbone(name, *t, &r);
            warned = true;
        }
        reports.push((*t, r));
    }
    let values: Vec<(Option<u64>, Value)> = reports
        .iter()
        .map(|(t, r)| Ok((*t, report_json(r)?)))
        .collect::<Result<_, CliError>>()?;
    let mut sink = Sink::open(a.output.as_deref())?;
    let w = sink.writer();
    match a.format {
        Format::Json => {
            let list: Vec<Value> = values
                .iter()
                .map(|(t, v)| {
                    let mut v = v.clone();
                    if let Value::Object(m) = &mut v {
                        m.insert("timestep".into(), json!(t));
                    }
                    v
                })
                .collect();
            write_json_pretty(w, &json!({ "frames": list }))?;
        }
        Format::Csv => {
            let tables: Vec<(Option<u64>, &Value)> = values.iter().map(|(t, v)| (*t, v)).collect();
            write_long_tables(w, &tables)?;
        }
        Format::Text => {
            let io = |e| CliError::io("output", e);
            writeln!(w, "Contacts of {name}, {} frames:", reports.len()).map_err(io)?;
            for (t, r) in &reports {
                let s = &r.stats;
                writeln!(
                    w,
                    "  timestep {}: {} particles, {} contacts, packing fraction {:.5}, mean coordination {:.4}, mechanical {:.4} (rattlers {:.4})",
                    t.unwrap_or(0), s.particles, s.contacts, s.packing_fraction, s.mean_coordination, s.mechanical_coordination, s.rattler_fraction
                )
                .map_err(io)?;
                let fractions: Vec<String> = r
                    .backbone
                    .backbone_fractions
                    .iter()
                    .map(|f| format!("{f:.4}"))
                    .collect();
                writeln!(
                    w,
                    "    backbone coordination {:.4}, load-bearing fraction per class [{}]",
                    r.backbone.coordination,
                    fractions.join(", ")
                )
                .map_err(io)?;
            }
        }
    }
    sink.finish()
}

/// The text report's lines on φ, coordination, classes and contact fractions (also those of
/// `dem run`).
pub(crate) fn write_contact_lines(w: &mut dyn Write, s: &ContactStats) -> std::io::Result<()> {
    writeln!(w, "  packing fraction        {:.5}", s.packing_fraction)?;
    writeln!(
        w,
        "  mean coordination       {:.4} (rattlers included)",
        s.mean_coordination
    )?;
    writeln!(
        w,
        "  mechanical coordination {:.4} (rattler fraction {:.4})",
        s.mechanical_coordination, s.rattler_fraction
    )?;
    for (i, c) in s.classes.iter().enumerate() {
        writeln!(
            w,
            "  class {i}: radius {:.4e} m, {} particles, Z_i{} = {:?}",
            c.radius_m, c.count, i, s.partial_coordination[i]
        )?;
    }
    for (k, f) in &s.contact_fractions {
        writeln!(w, "  f_{k} = {f:.5}")?;
    }
    Ok(())
}

/// Runs `contacts`.
pub fn contacts(a: ContactsArgs) -> Result<(), CliError> {
    let name = a.file.display().to_string();
    let which = frame_choice(&a)?;
    let reader: Box<dyn std::io::BufRead> = if a.file.as_os_str() == "-" {
        Box::new(std::io::BufReader::new(std::io::stdin().lock()))
    } else {
        Box::new(std::io::BufReader::with_capacity(
            1 << 16,
            std::fs::File::open(&a.file).map_err(|e| CliError::io(&name, e))?,
        ))
    };
    let mut frames = read_frames(&a, reader, &name)?;
    if !(a.gap_tolerance.is_finite() && a.gap_tolerance >= 0.0) {
        return Err(CliError::input(format!(
            "--gap-tolerance = {} is out of range: must be >= 0",
            a.gap_tolerance
        )));
    }
    let class_edges_m = match &a.psd {
        Some(path) => Some(psd::psd_classes(path, a.psd_classes)?.1.class_edges_m),
        None => a.classes.clone(),
    };
    let opts = ContactOptions {
        gap_tolerance: a.gap_tolerance,
        class_edges_m,
        backbone_rule: a.backbone.into(),
        ..Default::default()
    };
    if which == Frames::All {
        if a.pairs.is_some() {
            return Err(CliError::input(
                "--pairs writes the contacts of one frame: give --frame N or last",
            ));
        }
        return write_frames(&a, &name, &frames, &opts);
    }
    let (_, packing) = frames.remove(0);
    let report =
        contact_report(&packing, &opts).map_err(|e| CliError::input(format!("{name}: {e}")))?;
    let s = &report.stats;
    warn_empty_backbone(&name, None, &report);
    if let Some(path) = &a.pairs {
        let bridge = bridge_columns(&a)?;
        let (n, overlapping, deepest) = pairs::write_pairs(path, &packing, &opts, bridge)?;
        eprintln!("cohesion: {n} contacts written to {}", path.display());
        if overlapping > 0 {
            eprintln!(
                "cohesion: {overlapping} of them overlap (soft spheres; the deepest by {deepest:.1e} of the smaller diameter): written at separation_m = 0"
            );
        }
    }
    let v = report_json(&report)?;
    let mut sink = Sink::open(a.output.as_deref())?;
    write_value(&mut sink, a.format, &v, |w| {
        writeln!(
            w,
            "Contacts of {name}: {} particles counted of {}, {} contacts",
            s.particles, s.particles_total, s.contacts
        )?;
        write_contact_lines(w, s)?;
        writeln!(w, "  histogram {:?}", s.coordination_histogram)?;
        write_backbone_lines(w, &report.backbone)?;
        if let Some(f) = &s.fabric {
            writeln!(
                w,
                "  fabric <n n>: eigenvalues {:.4} {:.4} {:.4}, deviatoric anisotropy {:.4} (0 isotropic, 0.5 planar, 1 uniaxial)",
                f.eigenvalues[0], f.eigenvalues[1], f.eigenvalues[2], f.deviatoric_anisotropy
            )?;
        }
        for (k, f) in &s.fabric_by_pair {
            writeln!(
                w,
                "  fabric {k}: eigenvalues {:.4} {:.4} {:.4}, anisotropy {:.4} ({} contacts)",
                f.eigenvalues[0],
                f.eigenvalues[1],
                f.eigenvalues[2],
                f.deviatoric_anisotropy,
                f.contacts
            )?;
        }
        Ok(())
    })?;
    sink.finish()
}
