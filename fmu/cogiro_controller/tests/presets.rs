//! `presets/paper.txt` states Table 6 by the controller's names: exactly its
//! tunable parameters but the baseline laws' gains (`BASELINE_GAINS`), each
//! at its start value, which the declaration takes
//! from the core (`cogiro::preset::cogiro_paper_gains`). Applying the file
//! therefore changes nothing, and the file cannot drift from the core.

use std::collections::BTreeMap;

use cogiro_controller::{ControllerFmu, BASELINE_GAINS};
use fmi2_export::{Causality, CoSimModel, Start, Variability};

#[test]
fn the_paper_preset_is_the_default_gains() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../presets/paper.txt");
    let text = std::fs::read_to_string(path).unwrap();
    let entries: BTreeMap<String, f64> = text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .map(|l| {
            let (name, value) = l
                .split_once('=')
                .unwrap_or_else(|| panic!("not `name = value`: {l}"));
            let value = value
                .trim()
                .parse()
                .unwrap_or_else(|_| panic!("not a number: {l}"));
            (name.trim().to_owned(), value)
        })
        .collect();
    let table = ControllerFmu::variables();
    let tunable: BTreeMap<String, f64> = table
        .variables()
        .iter()
        .filter(|v| v.causality == Causality::Parameter && v.variability == Variability::Tunable)
        .filter(|v| {
            let base = v.name.split('[').next().unwrap_or_default();
            !BASELINE_GAINS.contains(&base)
        })
        .map(|v| match v.start {
            Some(Start::Real(x)) => (v.name.clone(), x),
            other => panic!("{} starts at {other:?}", v.name),
        })
        .collect();
    assert_eq!(
        entries, tunable,
        "presets/paper.txt differs from the controller's default gains"
    );
    assert_eq!(entries["K1[3]"], cogiro::preset::cogiro_paper_gains().k1[2]);
}
