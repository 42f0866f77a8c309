//! The fuzz targets' bodies (`fuzz/`, `tools/fuzz.sh`), kept in the library so that the committed
//! crash inputs replay through exactly the same code in `cargo test`
//! (`crates/cli/tests/fuzz_regressions.rs`).
//!
//! Each target runs commands in-process on a file made of the fuzz input and checks the contract:
//! the outcome is success or an input error (never a panic, never an I/O-class failure on the
//! target's own scratch files); an input error is one line and leaves no output file; a success
//! wrote an output without NaN or infinity.

use crate::{CliError, run_args};
use cohesion_packing::PackingError;
use cohesion_packing::contacts::{ContactOptions, contact_statistics};
use cohesion_packing::io::{Packing, read_lammps_dump, read_packing};
use std::path::Path;

/// What a fuzz input is fed to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Target {
    /// Scene TOML (first byte: strength as csv, as json, or a one-key sweep).
    Scene,
    /// Every CSV-reading command (first byte: which command and model).
    CsvCommands,
    /// Packing files: the library reader and `cohesion contacts`.
    PackingFile,
    /// LAMMPS/LIGGGHTS text dumps: the library reader and `cohesion contacts`.
    LammpsDump,
}

impl Target {
    /// Every target, with the directory name of its seeds and regression inputs.
    pub const ALL: [(Target, &'static str); 4] = [
        (Target::Scene, "scene"),
        (Target::CsvCommands, "csv_commands"),
        (Target::PackingFile, "packing_file"),
        (Target::LammpsDump, "lammps_dump"),
    ];
}

/// Runs `data` through `target` using files in `scratch`; `Err` describes a contract violation.
pub fn run(target: Target, data: &[u8], scratch: &Path) -> Result<(), String> {
    match target {
        Target::Scene => scene(data, scratch),
        Target::CsvCommands => csv_commands(data, scratch),
        Target::PackingFile => packing(data, scratch, |b| read_packing(b), "packing.txt", "csv"),
        Target::LammpsDump => packing(
            data,
            scratch,
            |b| read_lammps_dump(b),
            "dump.lammpstrj",
            "json",
        ),
    }
}

/// [`run`] with a scratch directory of this process (`cohesion-fuzz-PID` in the temporary
/// directory, made once): what the fuzz targets call.
pub fn run_in_process_scratch(target: Target, data: &[u8]) -> Result<(), String> {
    static DIR: std::sync::OnceLock<Result<std::path::PathBuf, String>> =
        std::sync::OnceLock::new();
    let dir = DIR.get_or_init(|| {
        let d = std::env::temp_dir().join(format!("cohesion-fuzz-{}", std::process::id()));
        std::fs::create_dir_all(&d)
            .map(|()| d)
            .map_err(|e| format!("scratch directory: {e}"))
    });
    run(target, data, dir.as_ref().map_err(Clone::clone)?)
}

fn input_file(scratch: &Path, name: &str, bytes: &[u8]) -> Result<String, String> {
    let p = scratch.join(name);
    std::fs::write(&p, bytes).map_err(|e| format!("scratch file {}: {e}", p.display()))?;
    Ok(p.to_string_lossy().into_owned())
}

/// A word of program output that is not a finite number: NaN or an infinity in any spelling.
fn is_non_finite_word(w: &str) -> bool {
    let w = w.trim_start_matches(['+', '-']).to_ascii_lowercase();
    w == "nan" || w == "inf" || w == "infinity"
}

/// Runs `cohesion ARGS... --output OUT` and checks the contract on the outcome.
fn run_checked(scratch: &Path, args: &[&str]) -> Result<(), String> {
    let out = scratch.join("out");
    let _ = std::fs::remove_file(&out);
    let out_text = out.to_string_lossy().into_owned();
    let mut full = vec!["cohesion"];
    full.extend_from_slice(args);
    full.extend_from_slice(&["--output", &out_text]);
    match run_args(&full) {
        Ok(()) | Err(CliError::BrokenPipe) => {
            let text = std::fs::read_to_string(&out)
                .map_err(|e| format!("{args:?} succeeded but its output is unreadable: {e}"))?;
            let words = text.split(|c: char| c.is_whitespace() || ",:\"[]{}()=;|".contains(c));
            match words.into_iter().find(|w| is_non_finite_word(w)) {
                Some(w) => Err(format!("non-finite value {w:?} in the output of {args:?}")),
                None => Ok(()),
            }
        }
        Err(CliError::Input(m)) if out.exists() => {
            Err(format!("{args:?} failed ({m}) but left its output file"))
        }
        Err(CliError::Input(m)) if m.is_empty() || m.contains('\n') => {
            Err(format!("{args:?}: the error is not one line: {m:?}"))
        }
        Err(CliError::Input(_)) => Ok(()),
        Err(CliError::Usage(m)) => Err(format!(
            "{args:?}: the target's command line was refused: {m}"
        )),
        Err(CliError::Interrupted(m)) => Err(format!("{args:?}: interrupted: {m}")),
        Err(CliError::Failure(m)) => Err(format!(
            "{args:?}: an I/O-class failure (exit 1) on readable scratch files: {m}"
        )),
    }
}

fn scene(data: &[u8], scratch: &Path) -> Result<(), String> {
    let Some((&selector, text)) = data.split_first() else {
        return Ok(());
    };
    let scene = input_file(scratch, "scene.toml", text)?;
    match selector % 3 {
        0 => run_checked(scratch, &["strength", &scene, "--format", "csv"]),
        1 => run_checked(scratch, &["strength", &scene, "--format", "json"]),
        _ => run_checked(
            scratch,
            &[
                "sweep",
                &scene,
                "--vary",
                "binder.mass_fraction=0.001:0.05:3:log",
                "--threads",
                "1",
                "--format",
                "csv",
            ],
        ),
    }
}

fn csv_commands(data: &[u8], scratch: &Path) -> Result<(), String> {
    let Some((&selector, text)) = data.split_first() else {
        return Ok(());
    };
    let csv = input_file(scratch, "input.csv", text)?;
    let capillary = |model: &str, extra: &[&str]| {
        let mut a = vec![
            "force",
            "capillary",
            "--input",
            &csv,
            "--format",
            "csv",
            "--model",
            model,
        ];
        a.extend_from_slice(extra);
        run_checked(scratch, &a)
    };
    // A command on the input file, with CSV output.
    let as_csv = |args: &[&str]| run_checked(scratch, &[args, &["--format", "csv"]].concat());
    match selector % 14 {
        0 => capillary("rabinovich", &[]),
        1 => capillary("auto", &["--tolerance", "1e-2"]),
        2 => capillary("willett", &[]),
        3 => capillary("toroidal", &[]),
        4 => capillary("laplace-constant-volume", &[]),
        5 => capillary("laplace-constant-radius", &[]),
        6 => capillary("young-laplace", &[]),
        7 => as_csv(&["force", "vdw", "--input", &csv]),
        8 => as_csv(&["force", "vdw", "--input", &csv, "--form", "derjaguin"]),
        9 => as_csv(&["force", "viscous", "--input", &csv]),
        10 => as_csv(&["shear-test", &csv]),
        11 => as_csv(&["fit", "perc", &csv]),
        12 => as_csv(&[
            "fit",
            "afm",
            &csv,
            "--radius-m",
            "1e-5",
            "--contact-angle-deg",
            "20",
        ]),
        _ => merge_and_resume(scratch, &csv, text),
    }
}

/// The same bytes as one sweep shard to merge, and as a sweep's partial file to resume.
fn merge_and_resume(scratch: &Path, csv: &str, text: &[u8]) -> Result<(), String> {
    run_checked(scratch, &["merge", csv])?;
    let partial = scratch.join("out.partial");
    std::fs::write(&partial, text).map_err(|e| format!("scratch partial file: {e}"))?;
    let r = run_checked(
        scratch,
        &[
            "sweep",
            "--vary",
            "particles.diameter_m=1e-5:1e-4:4:log",
            "--threads",
            "1",
            "--format",
            "csv",
            "--resume",
        ],
    );
    let _ = std::fs::remove_file(&partial);
    r
}

fn packing(
    data: &[u8],
    scratch: &Path,
    read: fn(&[u8]) -> Result<Packing, PackingError>,
    name: &str,
    format: &str,
) -> Result<(), String> {
    if let Ok(p) = read(data)
        && let Ok(s) = contact_statistics(&p, &ContactOptions::default())
        && !s.mean_coordination.is_finite()
    {
        return Err(format!("mean coordination {}", s.mean_coordination));
    }
    let file = input_file(scratch, name, data)?;
    run_checked(scratch, &["contacts", &file, "--format", format])
}
