//! The checked-in modelDescription/cogiro_plant.xml is what the code generates.
//! Regenerate with `UPDATE_MODEL_DESCRIPTION=1 cargo test -p cogiro_plant --test model_description`.

use cogiro_plant::PlantFmu;

#[test]
fn variable_table_is_valid() {
    fmi2_export::validate_model::<PlantFmu>().unwrap();
}

#[test]
fn checked_in_model_description_matches_the_code() {
    let generated = fmi2_export::model_description_xml::<PlantFmu>();
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../modelDescription/cogiro_plant.xml"
    );
    if std::env::var_os("UPDATE_MODEL_DESCRIPTION").is_some() {
        std::fs::write(path, &generated).unwrap();
    }
    let on_disk = std::fs::read_to_string(path).unwrap_or_default();
    assert!(
        on_disk == generated,
        "modelDescription/cogiro_plant.xml is out of date: run UPDATE_MODEL_DESCRIPTION=1 cargo test -p cogiro_plant --test model_description"
    );
}
