//! Reading scene files.

use crate::error::CliError;
use cohesion_perc::PercError;
use cohesion_perc::scene::{DEFAULT_SCENE_TOML, Scene};
use std::path::Path;

/// Reads and validates a scene (or the embedded default when `path` is None).
pub fn load_scene(path: Option<&Path>) -> Result<Scene, CliError> {
    match path {
        None => {
            Scene::from_toml_str(DEFAULT_SCENE_TOML).map_err(|e| scene_error("default scene", e))
        }
        Some(p) => {
            let text = crate::error::read_utf8_file(p, "scene")?;
            let name = p.display().to_string();
            let mut scene = Scene::from_toml_str(&text).map_err(|e| scene_error(&name, e))?;
            // Files named by the scene (size distribution, packing) are read once, from its
            // directory.
            scene
                .load_referenced_files(p.parent())
                .map_err(|e| scene_error(&name, e))?;
            Ok(scene)
        }
    }
}

/// A perc error as a one-line input error prefixed with the file.
pub fn scene_error(file: &str, e: PercError) -> CliError {
    CliError::input(format!("{file}: {}", e.to_string().replace('\n', " ")))
}
