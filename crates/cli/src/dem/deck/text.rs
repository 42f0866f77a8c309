//! The LIGGGHTS deck of a [`DeckPlan`]: a commented parameter block with every number, then the
//! commands, which use only those variables.

use super::plan::DeckPlan;
use std::fmt::Write;

/// The whole deck.
pub fn deck(plan: &DeckPlan, scene_name: &str) -> String {
    let mut s = header(plan, scene_name);
    s.push_str(&parameters(plan));
    s.push_str(BOX);
    s.push_str(&classes(plan));
    s.push_str(&contact_model(plan));
    s.push_str(COMPRESSION);
    s
}

/// What the deck is, and the notes of the plan.
fn header(plan: &DeckPlan, scene_name: &str) -> String {
    let mut s =
        format!(
        "# cohesion dem deck: a frictional{} packing of {} spheres of {scene_name} (LIGGGHTS 3.8).
# Written by `cohesion dem deck`; run it with `cohesion dem run DIR --np K`, or by hand with
# `mpirun -np K liggghts -in in.cohesion`. Protocol: insertion at packing fraction {:.3} in a
# periodic cube, isotropic compression (fast while the spheres barely touch, then quasi-static
# at inertial number 1e-3, then finer near the target) until the pressure reaches the target,
# relaxation at constant volume, again if the pressure fell below 90 % of it; the last frame is
# dump.final (id type x y z radius), for `cohesion contacts --format-in lammps-dump`.
#
",
        if plan.cohesion.is_some() { ", cohesive" } else { "" },
        plan.n,
        plan.insertion_packing_fraction,
    );
    for n in &plan.notes {
        comment(&mut s, n);
    }
    for w in &plan.warnings {
        comment(&mut s, &format!("WARNING: {w}"));
    }
    s
}

/// `text` as `#` comment lines of at most about 96 characters.
fn comment(s: &mut String, text: &str) {
    let mut line = String::from("#");
    for word in text.split_whitespace() {
        if line.len() + word.len() > 95 && line.len() > 1 {
            let _ = writeln!(s, "{line}");
            line = String::from("#  ");
        }
        line.push(' ');
        line.push_str(word);
    }
    let _ = writeln!(s, "{line}");
}

/// Every number, as LIGGGHTS variables.
fn parameters(plan: &DeckPlan) -> String {
    let st = &plan.settings;
    let c = plan.cohesion.as_ref();
    let [fast, slow, fine] = plan.strain_rates_1_s;
    format!(
        "
# ---- parameters (SI) -------------------------------------------------------------------
variable n equal {n}                  # spheres inserted
variable density equal {density:e}    # solid density (kg/m3)
variable youngs equal {youngs:e}      # Young's modulus (Pa)
variable poisson equal {poisson:e}    # Poisson ratio
variable restitution equal {restitution:e} # normal coefficient of restitution
variable friction equal {friction:e}  # sliding friction coefficient
variable p_target equal {pressure:e}  # target isotropic pressure (Pa)
variable p_low equal {p_low:e}        # after relaxation, below this: compress again
variable p_half equal {p_half:e}     # above this pressure the compression is finer
variable p_touch equal {p_touch:e}    # below this pressure the spheres barely touch
variable phi_fast equal 0.5           # and fast compression goes on to this packing fraction
variable L equal {box:e}              # edge of the periodic cube at insertion (m)
variable dt equal {dt:e}              # time step (s): {frac} x the Rayleigh time {rayleigh:e} s of the smallest sphere
variable rate_fast equal {fast:e}     # compression strain rates (1/s)
variable rate_slow equal {slow:e}     # inertial number 1e-3 at the target pressure, d32 = {d32:e} m
variable rate_fine equal {fine:e}
variable stage equal {stage}          # steps between pressure checks
variable relax equal {relax}          # steps of relaxation (20 inertial times d32 sqrt(rho/P))
variable max_stages equal {max_stages}
variable dump_every equal {dump_every}
variable skin equal {skin:e}          # neighbour skin (m)
variable seed equal {seed}            # insertion seed (a prime above 10000)
variable content equal {content:e}    # liquid volume per solid volume of each sphere
variable gamma equal {gamma:e}        # surface tension (N/m)
variable angle equal {angle:e}        # per-type contact angle (deg): the engine takes half the
                                      # product of two in radians, so this gives {theta} deg
variable viscosity equal {viscosity:e} # binder viscosity (Pa s)
variable reach equal {reach:e}        # bridge cut-off of the engine, in units of r_i + r_j
",
        n = plan.n,
        density = plan.density_kg_m3,
        youngs = st.youngs_modulus_pa.value,
        poisson = st.poisson_ratio.value,
        restitution = st.restitution.value,
        friction = st.friction.value,
        pressure = st.pressure_pa.value,
        p_low = 0.9 * st.pressure_pa.value,
        p_touch = 1e-2 * st.pressure_pa.value,
        p_half = 0.5 * st.pressure_pa.value,
        box = plan.box_m,
        dt = plan.timestep_s,
        frac = super::plan::RAYLEIGH_FRACTION,
        rayleigh = plan.rayleigh_time_s,
        d32 = plan.sauter_diameter_m,
        stage = plan.stage_steps,
        relax = plan.relax_steps,
        max_stages = plan.max_stages,
        dump_every = plan.dump_every,
        skin = 0.25 * plan.classes.iter().map(|c| c.diameter_m).fold(f64::INFINITY, f64::min),
        seed = engine_seed(st.seed, 0),
        content = c.map_or(0.0, |c| c.liquid_content),
        gamma = c.map_or(0.0, |c| c.surface_tension_n_m),
        angle = c.map_or(0.0, |c| c.type_angle_deg),
        theta = c.map_or(0.0, |c| c.contact_angle_deg),
        viscosity = c.map_or(0.0, |c| c.viscosity_pa_s),
        reach = c.map_or(1.0, |c| c.max_separation_ratio),
    )
}

/// A prime above 10 000 for seed `seed` and stream `k` (LIGGGHTS wants primes > 10 000).
fn engine_seed(seed: u32, k: u32) -> u64 {
    let mut candidate = 10_007 + 1_000 * u64::from(seed % 1_000_000) + 100 * u64::from(k);
    while !is_prime(candidate) {
        candidate += 1;
    }
    candidate
}

fn is_prime(n: u64) -> bool {
    n >= 2
        && (2..)
            .take_while(|d| d * d <= n)
            .all(|d| !n.is_multiple_of(d))
}

/// The size classes: one particle template each, mixed by mass.
fn classes(plan: &DeckPlan) -> String {
    let mut s = String::from(
        "
# ---- size classes: one template per class, mixed by mass fraction ----------------------
",
    );
    let mut mix = String::new();
    for (k, c) in plan.classes.iter().enumerate() {
        let _ = writeln!(
            s,
            "fix class{k} all particletemplate/sphere {seed} atom_type 1 volume_limit 1e-30 density constant ${{density}} radius constant {r:e}",
            seed = engine_seed(plan.settings.seed, k as u32 + 1),
            r = 0.5 * c.diameter_m,
        );
        let _ = write!(mix, " class{k} {:.9}", c.mass_fraction);
    }
    let _ = writeln!(
        s,
        "fix mix all particledistribution/discrete/massbased {seed} {count}{mix}",
        seed = engine_seed(plan.settings.seed, 999),
        count = plan.classes.len(),
    );
    s
}

/// The periodic box.
const BOX: &str = r#"
# ---- periodic box -------------------------------------------------------------------------
atom_style granular
atom_modify map array
boundary p p p
newton off
communicate single vel yes
units si
region box block 0 ${L} 0 ${L} 0 ${L} units box
create_box 1 box
neighbor ${skin} bin
neigh_modify delay 0
"#;

/// Hertz with tangential history, and the liquid bridges when the scene has a wetting binder.
fn contact_model(plan: &DeckPlan) -> String {
    let mut s = String::from(
        "
# ---- contact model: Hertz, sliding friction with history --------------------------------
fix m1 all property/global youngsModulus peratomtype ${youngs}
fix m2 all property/global poissonsRatio peratomtype ${poisson}
fix m3 all property/global coefficientRestitution peratomtypepair 1 ${restitution}
fix m4 all property/global coefficientFriction peratomtypepair 1 ${friction}
",
    );
    if plan.cohesion.is_some() {
        s.push_str(
            "# liquid bridges (easo/capillary/viscous): formed at contact, Soulie's force up to Lian's
# rupture distance, liquid carried with the spheres
fix c1 all property/global minSeparationDistanceRatio scalar 1.01
fix c2 all property/global maxSeparationDistanceRatio scalar ${reach}
fix c3 all property/global surfaceLiquidContentInitial scalar ${content}
fix c4 all property/global surfaceTension scalar ${gamma}
fix c5 all property/global fluidViscosity scalar ${viscosity}
fix c6 all property/global contactAngle peratomtype ${angle}
pair_style gran model hertz tangential history cohesion easo/capillary/viscous
",
        );
    } else {
        s.push_str("pair_style gran model hertz tangential history\n");
    }
    s.push_str(
        "pair_coeff * *
timestep ${dt}
region everywhere block 0 ${L} 0 ${L} 0 ${L} units box
fix insert all insert/pack seed ${seed} distributiontemplate mix insert_every once overlapcheck yes all_in yes particles_in_region ${n} region everywhere
fix integrate all nve/sphere
",
    );
    s
}

/// Pressure-controlled compression, relaxation, the final dump.
const COMPRESSION: &str = r#"
# ---- measured quantities: packing fraction, pressure (virial of the contacts and bridges) --
compute radius all property/atom radius
variable r3 atom c_radius*c_radius*c_radius
compute sum_r3 all reduce sum v_r3
variable phi equal 4.18879020479*c_sum_r3/vol
compute p all pressure thermo_temp virial
variable press equal c_p
thermo_style custom step atoms ke v_phi v_press
thermo_modify lost error norm no
thermo ${stage}
dump snapshots all custom ${dump_every} dump.packing id type x y z radius

run 1
variable natoms equal atoms
print "cohesion-deck: inserted ${natoms} of ${n}"

# ---- compression to the target pressure, in stages of ${stage} steps ------------------------
variable stages equal 0
label compress
if "${phi} < ${phi_fast} && ${press} < ${p_touch}" then "variable rate equal ${rate_fast}" elif "${press} < ${p_half}" "variable rate equal ${rate_slow}" else "variable rate equal ${rate_fine}"
variable shrink equal -${rate}
fix squeeze all deform 1 x erate ${shrink} y erate ${shrink} z erate ${shrink} remap x
run ${stage} post no
unfix squeeze
variable stages equal ${stages}+1
if "${press} >= ${p_target}" then "jump SELF relax"
if "${phi} > 0.74" then "print 'cohesion-deck: stopped: packing fraction above 0.74 below the target pressure'" "jump SELF finish"
if "${stages} >= ${max_stages}" then "print 'cohesion-deck: stopped: ${max_stages} stages without reaching the target pressure'" "jump SELF finish"
jump SELF compress

# ---- relaxation at constant volume; compress again if the pressure fell below 90 % ---------
label relax
print "cohesion-deck: relaxing at phi ${phi}, pressure ${press}"
run ${relax} post no
if "${press} < ${p_low}" then "jump SELF compress"

label finish
print "cohesion-deck: done at phi ${phi}, pressure ${press}"
write_dump all custom dump.final id type x y z radius
"#;
