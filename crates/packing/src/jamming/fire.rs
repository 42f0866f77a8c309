//! FIRE 2.0 on the enthalpy of soft spheres at a target pressure: the quench.

use super::*;

/// FIRE 2.0 on the centres and ln L (Guénolé et al. 2020, table 1 parameters but f_α = 0.96).
pub(crate) struct Quench {
    pub(crate) pos: Vec<[f64; 3]>,
    pub(crate) vel: Vec<[f64; 3]>,
    pub(crate) force: Vec<[f64; 3]>,
    pub(crate) radius: Vec<f64>,
    pub(crate) inv_mass: Vec<f64>,
    /// Original number of each sphere.
    pub(crate) id: Vec<usize>,
    pub(crate) box_len: f64,
    pub(crate) box_vel: f64,
    /// q = c ln L with unit mass, c = 20 V^½: the box responds on the time scale of the
    /// structure (lighter boxes ring and stall FIRE; measured on 2 000–5 000 spheres).
    pub(crate) box_scale: f64,
    pub(crate) sigma_max: f64,
    pub(crate) nb: Neighbours,
    /// Largest displacement² since the neighbour list was built (affine part removed).
    pub(crate) max_displacement2: f64,
    /// Neighbour-list builds so far.
    pub(crate) rebuilds: usize,
    /// Σ sphere volumes (for the packing fraction).
    pub(crate) volume_spheres: f64,
    pub(crate) iterations: usize,
    pub(crate) pressure: f64,
    pub(crate) residual: f64,
}

pub(crate) const SKIN: f64 = 0.1;

/// A centre, velocity or force.
pub(crate) type Vec3 = [f64; 3];

/// One FIRE move of a chunk of spheres.
#[derive(Clone, Copy)]
pub(crate) struct Move {
    pub(crate) dt: f64,
    pub(crate) alpha: f64,
    pub(crate) mix: f64,
    /// Half step back first (FIRE 2.0 correction after P ≤ 0).
    pub(crate) retreat: bool,
    /// Box scale of the half step back and of the step.
    pub(crate) back: f64,
    pub(crate) grow: f64,
    /// New box edge, and its ratio to the box the neighbour list was built in.
    pub(crate) box_len: f64,
    pub(crate) ratio_to_built: f64,
}

impl Quench {
    /// Numbers the spheres in cell order, then builds the first neighbour list.
    pub(crate) fn new(
        pos: Vec<[f64; 3]>,
        radius: Vec<f64>,
        box_len: f64,
        volume_spheres: f64,
    ) -> Result<Self, PackingError> {
        let order = cell_order(&pos, box_len);
        let pos = permuted(&pos, &order);
        let radius = permuted(&radius, &order);
        let nb = Neighbours::build(&pos, &radius, box_len)?;
        Ok(Self {
            vel: vec![[0.0; 3]; pos.len()],
            force: vec![[0.0; 3]; pos.len()],
            inv_mass: radius.iter().map(|r| 1.0 / (2.0 * r).powi(3)).collect(),
            id: order,
            sigma_max: 2.0 * radius.iter().copied().fold(0.0, f64::max),
            box_scale: 20.0 * box_len.powf(1.5),
            pos,
            radius,
            box_len,
            box_vel: 0.0,
            nb,
            max_displacement2: 0.0,
            rebuilds: 1,
            volume_spheres,
            iterations: 0,
            pressure: 0.0,
            residual: f64::INFINITY,
        })
    }

    /// Rebuilds the neighbour list if an unlisted pair could touch: displacements d (after
    /// removing the affine scaling s = L/L_built) allow it once 2 max|d| ≥ s·skin − (1 − s)σ_max.
    pub(crate) fn refresh(&mut self) -> Result<(), PackingError> {
        let s = self.box_len / self.nb.built_box;
        let shrink = if s < 1.0 {
            (1.0 - s) * self.sigma_max
        } else {
            0.0
        };
        if 2.0 * self.max_displacement2.sqrt() >= s * SKIN - shrink {
            self.sort_spatially();
            self.nb = Neighbours::build(&self.pos, &self.radius, self.box_len)?;
            self.rebuilds += 1;
            self.max_displacement2 = 0.0;
        }
        Ok(())
    }

    /// Renumbers the spheres in cell order, so that neighbours sit close in memory; `id` keeps
    /// the original numbering.
    pub(crate) fn sort_spatially(&mut self) {
        let order = cell_order(&self.pos, self.box_len);
        self.pos = permuted(&self.pos, &order);
        self.vel = permuted(&self.vel, &order);
        self.force = permuted(&self.force, &order);
        self.radius = permuted(&self.radius, &order);
        self.inv_mass = permuted(&self.inv_mass, &order);
        self.id = permuted(&self.id, &order);
    }

    /// Forces into `self.force` and the sums FIRE needs, summed chunk by chunk in order.
    pub(crate) fn evaluate(&mut self) -> Sums {
        let (pos, radius, nb, l) = (&self.pos, &self.radius, &self.nb, self.box_len);
        let (vel, inv_mass) = (&self.vel, &self.inv_mass);
        let work = |(c, part): (usize, &mut [[f64; 3]])| {
            let mut s = Sums::default();
            for (k, out) in part.iter_mut().enumerate() {
                let i = c * CHUNK + k;
                let (f, virial, fsum, contacts) = sphere_force(i, pos, radius, l, nb);
                *out = f;
                let (v, m) = (vel[i], inv_mass[i]);
                let fv = f[0] * v[0] + f[1] * v[1] + f[2] * v[2];
                let ff = f[0] * f[0] + f[1] * f[1] + f[2] * f[2];
                s.virial += virial;
                s.force_sum += fsum;
                s.contact_ends += contacts;
                s.max_force2 = s.max_force2.max(ff);
                s.power += fv;
                s.v2 += v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
                s.va += m * fv;
                s.a2 += m * m * ff;
                s.f2 += ff;
            }
            s
        };
        let partial: Vec<Sums> = if self.pos.len() >= PARALLEL_FROM {
            self.force
                .par_chunks_mut(CHUNK)
                .enumerate()
                .map(work)
                .collect()
        } else {
            self.force.chunks_mut(CHUNK).enumerate().map(work).collect()
        };
        let mut total = Sums::default();
        for p in &partial {
            total.add(p);
        }
        total
    }

    /// Moves every sphere (FIRE 2.0 semi-implicit Euler with mixing, optional half step back)
    /// and records the largest displacement since the list was built.
    pub(crate) fn step(&mut self, m: Move) {
        let (force, inv_mass, built) = (&self.force, &self.inv_mass, &self.nb.built_at);
        let work = |(c, (pos, vel)): (usize, (&mut [Vec3], &mut [Vec3]))| {
            let mut max2 = 0.0f64;
            for (k, (p, v)) in pos.iter_mut().zip(vel.iter_mut()).enumerate() {
                let i = c * CHUNK + k;
                let (f, w) = (force[i], inv_mass[i]);
                let mut d2 = 0.0;
                for a in 0..3 {
                    let mut x = p[a];
                    let mut u = v[a];
                    if m.retreat {
                        x = (x - 0.5 * m.dt * u) * m.back;
                        u = 0.0;
                    }
                    u += m.dt * f[a] * w;
                    u = (1.0 - m.alpha) * u + m.mix * f[a];
                    x = into_box((x + m.dt * u) * m.grow, m.box_len);
                    p[a] = x;
                    v[a] = u;
                    let d = wrap(x - m.ratio_to_built * built[i][a], m.box_len);
                    d2 += d * d;
                }
                max2 = max2.max(d2);
            }
            max2
        };
        let max2 = if self.pos.len() >= PARALLEL_FROM {
            self.pos
                .par_chunks_mut(CHUNK)
                .zip(self.vel.par_chunks_mut(CHUNK))
                .enumerate()
                .map(work)
                .reduce(|| 0.0, f64::max)
        } else {
            self.pos
                .chunks_mut(CHUNK)
                .zip(self.vel.chunks_mut(CHUNK))
                .enumerate()
                .map(work)
                .fold(0.0, f64::max)
        };
        self.max_displacement2 = max2;
    }

    /// Minimises the enthalpy at `p_target` until the tolerances hold, with FIRE 2.0 under
    /// `fire`; [`Relaxation::OutOfIterations`] when the iteration budget (shared by all stages)
    /// runs out first.
    pub(crate) fn relax(
        &mut self,
        fire: &FireParameters,
        p_target: f64,
        force_tolerance: f64,
        pressure_tolerance: f64,
        max_iterations: usize,
        progress: &mut dyn FnMut(JammingProgress),
    ) -> Result<Relaxation, PackingError> {
        let mut adaptive = Adaptive::new(fire);
        self.vel.iter_mut().for_each(|v| *v = [0.0; 3]);
        self.box_vel = 0.0;
        loop {
            self.refresh()?;
            let sums = self.evaluate();
            let volume = self.box_len.powi(3);
            self.pressure = sums.virial / (3.0 * volume);
            let box_force = 3.0 * volume * (self.pressure - p_target) / self.box_scale;
            let contacts = sums.contact_ends / 2;
            self.residual = if contacts > 0 && sums.force_sum > 0.0 {
                sums.max_force2.sqrt() / (sums.force_sum / contacts as f64)
            } else {
                f64::INFINITY
            };
            if self.iterations.is_multiple_of(500) {
                progress(JammingProgress {
                    iteration: self.iterations,
                    packing_fraction: self.volume_spheres / volume,
                    pressure_ratio: self.pressure / p_target,
                    residual_force: self.residual,
                });
            }
            if self.residual <= force_tolerance
                && (self.pressure - p_target).abs() <= pressure_tolerance * p_target
            {
                return Ok(Relaxation::Converged);
            }
            if self.iterations >= max_iterations {
                return Ok(Relaxation::OutOfIterations);
            }
            self.iterations += 1;
            let power = sums.power + box_force * self.box_vel;
            let retreat = power <= 0.0;
            adaptive.update(fire, retreat);
            let (dt, alpha) = (adaptive.dt, adaptive.alpha);
            // Velocities after the Euler kick, as sums: |v + dt a|² = v² + 2dt v·a + dt² a².
            let (back, v2_particles, box_v) = if retreat {
                let back = (-0.5 * dt * self.box_vel / self.box_scale).exp();
                (back, dt * dt * sums.a2, dt * box_force)
            } else {
                (
                    1.0,
                    sums.v2 + 2.0 * dt * sums.va + dt * dt * sums.a2,
                    self.box_vel + dt * box_force,
                )
            };
            let v2 = v2_particles.max(0.0) + box_v * box_v;
            let f2 = sums.f2 + box_force * box_force;
            let mix = if f2 > 0.0 {
                alpha * (v2 / f2).sqrt()
            } else {
                0.0
            };
            self.box_vel = (1.0 - alpha) * box_v + mix * box_force;
            let grow = (dt * self.box_vel / self.box_scale).exp();
            let box_len = self.box_len * back * grow;
            self.step(Move {
                dt,
                alpha,
                mix,
                retreat,
                back,
                grow,
                box_len,
                ratio_to_built: box_len / self.nb.built_box,
            });
            self.box_len = box_len;
        }
    }
}

/// FIRE 2.0's parameters (Guénolé et al. 2020, Table 1) as this generator uses them; the
/// default differs from the paper only in f_α = 0.96 instead of 0.99: measured over 72 runs
/// (monosize 2 000–5 000 spheres, bimodal 3 000 and 10⁴) it needs 9–13 % fewer iterations for
/// most monosize sizes (+3 % at 3 000) and about a third fewer for bimodal mixtures;
/// dt_max = 10 dt₀ is the optimum (7 dt₀: +40 %, 15 dt₀: unstable).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FireParameters {
    /// Steps after a restart before the time step may change (N_delay).
    pub n_delay: usize,
    /// Time-step growth after `n_delay` steps of positive power.
    pub f_inc: f64,
    /// Time-step cut at a retreat (power ≤ 0).
    pub f_dec: f64,
    /// Mixing α at a (re)start.
    pub alpha_start: f64,
    /// Decay of α with each step of positive power.
    pub f_alpha: f64,
    /// First time step (in the generator's reduced units).
    pub dt_start: f64,
    /// Largest time step, in units of `dt_start`.
    pub dt_max_factor: f64,
    /// Smallest time step, in units of `dt_start`.
    pub dt_min_factor: f64,
}

impl Default for FireParameters {
    fn default() -> Self {
        Self {
            n_delay: 20,
            f_inc: 1.1,
            f_dec: 0.5,
            alpha_start: 0.25,
            f_alpha: 0.96,
            dt_start: 0.05,
            dt_max_factor: 10.0,
            dt_min_factor: 0.02,
        }
    }
}

/// How a relaxation ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Relaxation {
    /// Forces and pressure within their tolerances.
    Converged,
    /// The iteration budget ran out first.
    OutOfIterations,
}

/// FIRE's adaptive time step and mixing.
struct Adaptive {
    dt: f64,
    alpha: f64,
    n_positive: usize,
    steps: usize,
}

impl Adaptive {
    fn new(fire: &FireParameters) -> Self {
        Self {
            dt: fire.dt_start,
            alpha: fire.alpha_start,
            n_positive: 0,
            steps: 0,
        }
    }

    /// One step of the adaptation: after a retreat the step is cut and the mixing reset (once
    /// `n_delay` steps have passed), after `n_delay` steps of positive power it grows.
    fn update(&mut self, fire: &FireParameters, retreat: bool) {
        self.steps += 1;
        let dt_max = fire.dt_max_factor * fire.dt_start;
        let dt_min = fire.dt_min_factor * fire.dt_start;
        if retreat {
            self.n_positive = 0;
            if self.steps > fire.n_delay {
                self.dt = (self.dt * fire.f_dec).max(dt_min);
                self.alpha = fire.alpha_start;
            }
        } else {
            self.n_positive += 1;
            if self.n_positive > fire.n_delay {
                self.dt = (self.dt * fire.f_inc).min(dt_max);
                self.alpha *= fire.f_alpha;
            }
        }
    }
}
