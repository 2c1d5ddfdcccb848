//! The engine (`src/engine/`) is generic: it names no CoGiRo model, variable
//! or scenario, so that any FMU set runs on it; the CoGiRo application lives
//! in `src/cogiro/`.

use std::path::Path;

#[test]
fn the_engine_names_nothing_of_cogiro() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/engine");
    let mut files = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let text = std::fs::read_to_string(&path).unwrap().to_lowercase();
        for word in ["cogiro", "plant", "payload", "case-a", "case-b", "tension"] {
            assert!(
                !text.contains(word),
                "{} mentions '{word}': CoGiRo belongs in src/cogiro/",
                path.display()
            );
        }
        files += 1;
    }
    assert!(files >= 8, "the engine's files are read ({files})");
}
