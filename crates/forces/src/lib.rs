//! # cohesion-forces: the forces between two particles of a cohesive powder
//!
//! Pure, fast `f64` laws for one contact, each with its formula, validity domain and reference
//! in its documentation:
//!
//! - [`vdw`]: van der Waals interactions of every Hamaker geometry (full and Derjaguin forms),
//!   the generic Derjaguin lift, Tabor–Winterton Hamaker constants and combining rules, and the
//!   Rabinovich roughness model with its factor K;
//! - [`capillary`]: liquid bridges: Kelvin radius and critical humidity, the Kelvin meniscus
//!   (constant radius), the pressure-difference formula (constant volume or constant radius),
//!   the energy-route fixed-volume forces for sphere–plane and unequal spheres, droplet caps and
//!   jump-in contact angles, rupture distance and work of separation;
//! - [`viscous`]: the Reynolds lubrication force of the bridge liquid.
//!
//! ## Conventions
//! SI units everywhere, named in parameters (`radius_m`, `surface_tension_n_m`); `H` is the
//! surface-to-surface separation. **Forces are positive when attractive**, energies negative when
//! binding. Capillary forces are exactly 0 beyond rupture. Every input is validated: a bad value
//! is a [`ForceError`] naming the parameter and its valid range, never a panic or a NaN.
//!
//! ```
//! use cohesion_forces::{Bridge, ContactAngle, Geometry, CapillaryModel};
//! use cohesion_forces::capillary::energy_route::EnergyRoute;
//!
//! // Two 50 µm glass beads, a 1e-18 m³ bridge of mineral oil (γ = 30 mN/m, θ = 10°).
//! let bridge = Bridge::new(
//!     Geometry::sphere_sphere(25e-6, 25e-6)?,
//!     1e-18,
//!     ContactAngle::from_degrees(10.0)?,
//!     0.030,
//! )?;
//! let at_contact = EnergyRoute.force(&bridge, 0.0)?;
//! assert!(at_contact.force_n > 0.9 * bridge.derjaguin_contact_force_n());
//! let beyond = EnergyRoute.force(&bridge, 2.0 * EnergyRoute.rupture_distance_m(&bridge)?)?;
//! assert_eq!(beyond.force_n, 0.0);
//! # Ok::<(), cohesion_forces::ForceError>(())
//! ```

pub mod angle;
pub mod capillary;
pub mod error;
pub mod geometry;
pub mod numeric;
pub mod plausible;
pub mod vdw;
pub mod viscous;

pub use angle::ContactAngle;
pub use capillary::{Bridge, CapillaryForce, CapillaryModel};
pub use error::{ForceError, Result};
pub use geometry::Geometry;
