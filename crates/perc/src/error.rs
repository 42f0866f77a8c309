//! The one error type of the strength models.

/// Errors of scenes, planning and the strength models.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PercError {
    /// An error of a contact force law.
    #[error(transparent)]
    Force(#[from] cohesion_forces::ForceError),
    /// An error of the packing models.
    #[error(transparent)]
    Packing(#[from] cohesion_packing::PackingError),
    /// A scene value is not finite or out of its range; `parameter` is the dotted TOML path.
    #[error("{parameter} = {} is out of range: must be {valid}", cohesion_forces::error::brief(*.value))]
    OutOfRange {
        /// Dotted scene path (`binder.mass_fraction`) or parameter name.
        parameter: String,
        /// The rejected value.
        value: f64,
        /// The valid range, in words.
        valid: &'static str,
    },
    /// The scene file does not parse or does not match the schema.
    #[error("{location}{message}")]
    Scene {
        /// `line N: ` (and the key path) when known, else empty.
        location: String,
        /// What is wrong.
        message: String,
    },
    /// The scene is valid but the chosen model cannot evaluate it.
    #[error("{model}: {reason}")]
    Unsupported {
        /// The model.
        model: &'static str,
        /// Why.
        reason: String,
    },
}

/// Result type of this crate.
pub type Result<T> = core::result::Result<T, PercError>;

pub(crate) fn out_of_range(parameter: &str, value: f64, valid: &'static str) -> PercError {
    PercError::OutOfRange {
        parameter: parameter.to_owned(),
        value,
        valid,
    }
}
