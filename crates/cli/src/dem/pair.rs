//! `cohesion dem pair`: two spheres with a liquid bridge pulled apart in LIGGGHTS with its
//! `easo/capillary/viscous` cohesion model, and the engine's force set beside ours: the closed
//! form it implements (Soulié et al. 2006, `--model soulie`) and the exact Young–Laplace
//! solution.
//!
//! What the engine computes (LIGGGHTS-PUBLIC 3.8, read from its source and confirmed by these
//! runs): the bridge volume is ½c·V₁(1 − √(1 − R₂²/(R₁+R₂)²)) + ½c·V₂(1 − √(1 − R₁²/(R₁+R₂)²))
//! with c each sphere's liquid content (a volume fraction of the solid, Vᵢ = 4/3 πRᵢ³, 4/3 written
//! 1.333333333); the contact angle is given per atom type in degrees and the law takes
//! θ = ½θ₁θ₂ in radians (the manual says the mean ½(θ₁ + θ₂)): 20° on both acts as 3.5°. The
//! deck sets the per-type angle to √(2θ) so that the engine's θ is the one asked for. The
//! engine hands the liquid content to its transport equation through printf's `%e` (7
//! significant digits), so the deck gives it rounded so, and ours is evaluated at the volume of
//! the rounded content.

use super::engine::{engine_command, find_liggghts, run_engine};
use super::engine_law::{
    ENGINE_FOUR_THIRDS, bond_volume_per_content, engine_rounded_content, type_angle_deg,
};
use crate::error::CliError;
use crate::output::Sink;
use clap::Args;
use cohesion_forces::capillary::model::CapillaryModelKind;
use cohesion_forces::{Bridge, CapillaryModel, ContactAngle, Geometry};
use std::path::PathBuf;

/// `cohesion dem pair`.
#[derive(Debug, Args)]
pub struct DemPairArgs {
    /// Radius of the first sphere (m).
    #[arg(long = "r1-m")]
    pub r1_m: f64,
    /// Radius of the second sphere (m).
    #[arg(long = "r2-m")]
    pub r2_m: f64,
    /// Liquid bridge volume (m^3); each sphere carries the liquid content that gives it.
    #[arg(long = "volume-m3")]
    pub volume_m3: f64,
    /// Contact angle (degrees, 0..90 for the fit).
    #[arg(long = "contact-angle-deg")]
    pub contact_angle_deg: f64,
    /// Surface tension of the liquid (N/m).
    #[arg(long = "surface-tension-n-m")]
    pub surface_tension_n_m: f64,
    /// Output rows along the pull (about).
    #[arg(long, default_value_t = 200)]
    pub points: usize,
    /// Directory of the deck (in.pair) and, with --run, the engine's output and
    /// pair_vs_cohesion.csv.
    #[arg(long, value_name = "DIR")]
    pub output: PathBuf,
    /// Run the deck in LIGGGHTS and compare (without it, only the deck is written).
    #[arg(long)]
    pub run: bool,
    /// The LIGGGHTS executable (default: `liggghts` on PATH).
    #[arg(long, value_name = "PATH")]
    pub liggghts: Option<PathBuf>,
    /// Draw the three force curves into an SVG file.
    #[arg(long, value_name = "FILE.svg", requires = "run")]
    pub plot: Option<PathBuf>,
}

/// Pull speed (m/s): slow enough to be quasi-static, with no viscous force (η = 0).
const SPEED_M_S: f64 = 1e-3;

/// A checked pair: its bridge, Lian's rupture distance, the liquid content of the spheres and
/// the volume the engine will see.
struct Pair {
    r1_m: f64,
    r2_m: f64,
    theta: ContactAngle,
    surface_tension_n_m: f64,
    /// Liquid volume per solid volume of each sphere (dimensionless).
    liquid_content: f64,
    engine_volume_m3: f64,
    rupture_m: f64,
}

impl Pair {
    fn new(a: &DemPairArgs) -> Result<Self, CliError> {
        let theta = ContactAngle::from_degrees(a.contact_angle_deg)?;
        // The same checks as `force capillary` (radii, volume, surface tension).
        let bridge = Bridge::new(
            Geometry::sphere_sphere(a.r1_m, a.r2_m)?,
            a.volume_m3,
            theta,
            a.surface_tension_n_m,
        )?;
        if !(a.r2_m.is_finite()) {
            return Err(CliError::input(
                "--r2-m must be finite: the pair deck has two spheres",
            ));
        }
        if !(10..=100_000).contains(&a.points) {
            return Err(CliError::input(format!(
                "--points = {} is out of range: must be in [10, 100000]",
                a.points
            )));
        }
        // The engine passes the content on with printf's %e (7 significant digits): the deck
        // gives it so rounded, and the volume compared is the rounded content's.
        let exact_content = a.volume_m3 / bond_volume_per_content(a.r1_m, a.r2_m, 4.0 / 3.0);
        let content = engine_rounded_content(exact_content);
        let engine_volume_m3 =
            content * bond_volume_per_content(a.r1_m, a.r2_m, ENGINE_FOUR_THIRDS);
        let rupture_m = CapillaryModelKind::Soulie.rupture_distance_m(&bridge)?;
        Ok(Self {
            r1_m: a.r1_m,
            r2_m: a.r2_m,
            theta,
            surface_tension_n_m: a.surface_tension_n_m,
            liquid_content: content,
            engine_volume_m3,
            rupture_m,
        })
    }

    /// The bridge of the volume the engine uses.
    fn engine_bridge(&self) -> Result<Bridge, CliError> {
        Ok(Bridge::new(
            Geometry::sphere_sphere(self.r1_m, self.r2_m)?,
            self.engine_volume_m3,
            self.theta,
            self.surface_tension_n_m,
        )?)
    }
}

/// The deck: every number in the parameter block at the top ([`deck_parameters`]), then the
/// commands ([`DECK_BODY`]), each part commented.
fn deck(p: &Pair, points: usize) -> String {
    format!("{}{DECK_BODY}", deck_parameters(p, points))
}

/// The parameter block: the pair, the liquid, the pull and the box, as LIGGGHTS variables.
fn deck_parameters(p: &Pair, points: usize) -> String {
    // The engine's law takes ½θ₁θ₂ (radians) from per-type angles in degrees: √(2θ) gives θ.
    let type_angle_deg = type_angle_deg(p.theta.radians());
    let overlap = 1e-5 * p.r1_m.min(p.r2_m);
    let travel = 1.2 * p.rupture_m + overlap;
    let steps = 100 * points;
    let dt = travel / (SPEED_M_S * steps as f64);
    let ratio = 1.0 + (1.5 * p.rupture_m / (p.r1_m + p.r2_m)).max(0.1);
    let reach = 2.0 * (p.r1_m + p.r2_m) + 2.0 * travel;
    format!(
        "# cohesion dem pair: two spheres with a liquid bridge pulled apart (LIGGGHTS easo/capillary/viscous).
# Written by `cohesion dem pair`; `cohesion dem pair ... --run` runs it and compares the force
# with `cohesion force capillary --model soulie` (the law the engine implements) and the exact
# Young-Laplace solution.

# ---- parameters (SI) -------------------------------------------------------------------
variable r1 equal {r1:e}          # radius of sphere 1 (m), fixed
variable r2 equal {r2:e}          # radius of sphere 2 (m), pulled along +x
variable content equal {content:e} # liquid content of each sphere, volume fraction of its solid:
                                    # gives a bridge of {volume:e} m3 (the engine's bond volume)
variable angle equal {type_angle_deg:e} # per-type contact angle (deg): the engine takes half the
                                    # product of the two in radians, so this gives {theta_deg} deg
variable gamma equal {gamma:e}    # surface tension (N/m)
variable speed equal {speed:e}    # pull speed (m/s); viscosity 0, so no viscous force
variable overlap equal {overlap:e} # initial overlap (m): the engine forms a bridge at contact
variable dt equal {dt:e}          # time step (s): the pull advances speed*dt per step
variable steps equal {steps}       # to 1.2 x Lian's rupture distance ({rupture:e} m)
variable every equal 100           # steps between output rows
variable reach equal {ratio:e}     # bridge cut-off of the engine, in units of r1 + r2
variable lo equal {lo:e}          # box (m)
variable hi equal {hi:e}
variable skin equal {skin:e}      # neighbour skin (m): covers the cut-off
",
        r1 = p.r1_m,
        r2 = p.r2_m,
        content = p.liquid_content,
        volume = p.engine_volume_m3,
        theta_deg = p.theta.radians().to_degrees(),
        gamma = p.surface_tension_n_m,
        speed = SPEED_M_S,
        rupture = p.rupture_m,
        lo = -2.0 * p.r1_m.max(p.r2_m),
        hi = reach,
        skin = (ratio - 1.0) * (p.r1_m + p.r2_m) + overlap,
    )
}

/// The commands of the deck (every number is a variable of [`deck_parameters`]).
const DECK_BODY: &str = r#"
# ---- box and spheres -------------------------------------------------------------------
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
region box block ${lo} ${hi} ${lo} ${hi} ${lo} ${hi} units box
create_box 1 box
neighbor ${skin} bin
neigh_modify delay 0
create_atoms 1 single 0 0 0 units box
variable x2 equal v_r1+v_r2-v_overlap
create_atoms 1 single ${x2} 0 0 units box
variable d1 equal 2*v_r1
variable d2 equal 2*v_r2
set atom 1 diameter ${d1} density 2500
set atom 2 diameter ${d2} density 2500

# ---- contact model: Hertz with history (overlap only), easo/capillary/viscous cohesion ----
fix m1 all property/global youngsModulus peratomtype 1e7
fix m2 all property/global poissonsRatio peratomtype 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.5
fix m4 all property/global coefficientFriction peratomtypepair 1 0.3
fix c1 all property/global minSeparationDistanceRatio scalar 1.01
fix c2 all property/global maxSeparationDistanceRatio scalar ${reach}
fix c3 all property/global surfaceLiquidContentInitial scalar ${content}
fix c4 all property/global surfaceTension scalar ${gamma}
fix c5 all property/global fluidViscosity scalar 0.0
fix c6 all property/global contactAngle peratomtype ${angle}
pair_style gran model hertz tangential history cohesion easo/capillary/viscous
pair_coeff * *

# ---- the pull: both spheres moved kinematically, sphere 2 at constant speed --------------
timestep ${dt}
group s1 id 1
group s2 id 2
fix hold s1 move linear 0 0 0
fix pull s2 move linear ${speed} 0 0
fix integrate all nve/sphere

# ---- output: gap and the force on sphere 1 along the line of centres (>0 attractive) ------
variable gap equal x[2]-x[1]-v_r1-v_r2
variable force equal fx[1]
fix out all print ${every} "${gap} ${force}" file force.txt screen no title "separation_m force_n"
thermo 10000
run ${steps}
"#;

/// Runs `dem pair`: writes the deck and, with `--run`, runs it and compares.
pub fn run(a: DemPairArgs) -> Result<(), CliError> {
    let pair = Pair::new(&a)?;
    let engine = if a.run {
        Some(find_liggghts(a.liggghts.as_deref())?)
    } else {
        None
    };
    std::fs::create_dir_all(&a.output)
        .map_err(|e| CliError::io(&a.output.display().to_string(), e))?;
    let deck_path = a.output.join("in.pair");
    let mut sink = Sink::open(Some(&deck_path))?;
    std::io::Write::write_all(sink.writer(), deck(&pair, a.points).as_bytes())
        .map_err(|e| CliError::io("in.pair", e))?;
    sink.finish()?;
    let Some(engine) = engine else {
        eprintln!("cohesion: deck written to {}", deck_path.display());
        return Ok(());
    };
    let _ = std::fs::remove_file(a.output.join("force.txt"));
    run_engine(engine_command(&engine, &a.output, "in.pair"), &a.output)?;
    let rows = super::pair_compare::read_force_table(&a.output.join("force.txt"))?;
    let compared = super::pair_compare::compare(&pair.engine_bridge()?, &rows)?;
    super::pair_compare::write_table(&a.output.join("pair_vs_cohesion.csv"), &compared)?;
    println!(
        "{}",
        super::pair_compare::summary(&compared, pair.rupture_m)
    );
    if let Some(path) = &a.plot {
        super::pair_compare::plot(path, &compared)?;
    }
    Ok(())
}
