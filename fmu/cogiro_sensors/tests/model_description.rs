//! The checked-in modelDescription/cogiro_sensors.xml is what the code generates.
//! Regenerate with `UPDATE_MODEL_DESCRIPTION=1 cargo test -p cogiro_sensors --test model_description`.

use cogiro_sensors::SensorsFmu;

#[test]
fn variable_table_is_valid() {
    fmi2_export::validate_model::<SensorsFmu>().unwrap();
}

#[test]
fn checked_in_model_description_matches_the_code() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../modelDescription/cogiro_sensors.xml");
    fmi2_export::check_committed_model_description::<SensorsFmu>(
        &path,
        std::env::var_os("UPDATE_MODEL_DESCRIPTION").is_some(),
        "UPDATE_MODEL_DESCRIPTION=1 cargo test -p cogiro_sensors --test model_description",
    )
    .unwrap_or_else(|e| panic!("{e}"));
}
