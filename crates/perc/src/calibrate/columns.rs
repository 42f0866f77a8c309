//! The columns of calibration data: measured points (numeric scene keys and `fc_pa`) or a
//! shear-test result table (`shear-test --format csv`), whose yield-locus angle and σ₁ set each
//! consolidation's stress state. Decided here once for every front end.

use crate::scene::Scene;

/// The columns of a shear-test result table, in order (`shear-test --format csv` writes them;
/// `fit perc` reads them back).
pub const SHEAR_TEST_COLUMNS: [&str; 13] = [
    "consolidation_id",
    "yield_locus_angle_deg",
    "cohesion_pa",
    "tensile_strength_pa",
    "fc_pa",
    "fc_ci_low_pa",
    "fc_ci_high_pa",
    "sigma1_pa",
    "sigma2_pa",
    "effective_angle_deg",
    "ffc",
    "flowability",
    "r_squared",
];

/// The shear-test columns that set a scene key, and the key.
const SHEAR_TEST_KEYS: [(&str, &str); 2] = [
    ("yield_locus_angle_deg", "stress.yield_locus_angle_deg"),
    ("sigma1_pa", "stress.major_principal_stress_pa"),
];

/// The scene keys a measured point may set: every numeric key and the fines fraction.
pub fn point_keys() -> Vec<&'static str> {
    let mut keys: Vec<&'static str> = Scene::NUMERIC_KEYS.to_vec();
    keys.push("particles.fines_mass_fraction");
    keys
}

/// The scene key that data column `column` sets (not `fc_pa`, the measured value):
/// `Ok(None)` for a shear-test column that sets none. `shear_test` says whether the data has a
/// `consolidation_id` column (a shear-test table).
///
/// # Errors
/// A message naming the column when it fits neither form of data.
///
/// ```
/// # use cohesion_perc::calibrate::columns::point_key;
/// assert_eq!(point_key("sigma1_pa", true), Ok(Some("stress.major_principal_stress_pa")));
/// assert_eq!(point_key("r_squared", true), Ok(None));
/// assert_eq!(point_key("binder.mass_fraction", false), Ok(Some("binder.mass_fraction")));
/// assert!(point_key("sigma1_pa", false).is_err());
/// ```
pub fn point_key(column: &str, shear_test: bool) -> Result<Option<&'static str>, String> {
    if shear_test {
        return match SHEAR_TEST_KEYS.iter().find(|(c, _)| *c == column) {
            Some((_, key)) => Ok(Some(*key)),
            None if SHEAR_TEST_COLUMNS.contains(&column) => Ok(None),
            None => Err(format!(
                "column {column} cannot be mixed with shear-test output columns (consolidation_id, ...)"
            )),
        };
    }
    match point_keys().into_iter().find(|k| *k == column) {
        Some(key) => Ok(Some(key)),
        None if SHEAR_TEST_COLUMNS.contains(&column) => Err(format!(
            "column {column} is shear-test output, but the file has no consolidation_id column"
        )),
        None => Err(format!(
            "column {column} is neither a numeric scene key nor a shear-test column"
        )),
    }
}
