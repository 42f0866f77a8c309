//! # cohesion-perc: bulk strength of a cohesive powder
//!
//! The PERC model predicts the unconfined yield strength f_c of a powder from the energy its
//! shear zone spends breaking interparticle bonds (physics.md §3):
//!
//! - [`chain`]: the basic derivation chain, one function per step, and its closed form;
//! - [`extended`]: wet and dry contacts, roughness-reduced van der Waals, friction, viscous work;
//! - [`comparators`]: Rumpf, Schubert, Mohr–Coulomb, Jenike;
//! - [`scene`]: the TOML scene schema and its validation;
//! - [`plan`]: which terms a scene needs, and why; its evaluation into a [`plan::StrengthReport`];
//! - [`sweep`]: cartesian parameter grids, sharding, deterministic parallel evaluation.
//!
//! It builds on `cohesion-forces` (one contact) and `cohesion-packing` (many particles).
//!
//! ```
//! use cohesion_perc::{plan::evaluate_scene, scene::Scene};
//! let report = evaluate_scene(&Scene::default_scene()?)?;
//! assert!(report.fc_pa > 0.0);
//! assert!(report.models_used.iter().any(|m| m.contains("perc-extended")));
//! # Ok::<(), cohesion_perc::PercError>(())
//! ```

pub mod afm_fit;
pub mod calibrate;
pub mod chain;
pub mod comparators;
pub mod consolidation;
pub mod error;
pub mod extended;
pub mod measured_packing;
pub mod packing_on_demand;
pub mod plan;
pub mod plausibility;
pub mod scene;
pub mod shear_cell;
pub mod stats;
pub mod sweep;

pub use cohesion_forces as forces;
pub use cohesion_packing as packing;
pub use error::{PercError, Result};
