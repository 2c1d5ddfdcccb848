//! modelDescription.xml of the example model: structure check by parsing it
//! back, and the checked-in copy `examples/oscillator.xml` is up to date
//! (regenerate with `UPDATE_XML=1 cargo test -p fmi2-export --test xml`).

mod common;

use common::faulty::Faulty;
use common::oscillator::Oscillator;
use fmi2_export::{model_description_xml, validate_model};
use quick_xml::events::Event;
use quick_xml::Reader;

/// (element name, attributes) of every start/empty element, in order.
fn elements(xml: &str) -> Vec<(String, Vec<(String, String)>)> {
    let mut reader = Reader::from_str(xml);
    let mut out = Vec::new();
    loop {
        match reader.read_event().expect("well-formed XML") {
            Event::Start(e) | Event::Empty(e) => {
                let name = e.name().0.to_owned();
                let attrs = e
                    .attributes()
                    .map(|a| {
                        let a = a.unwrap();
                        (
                            a.key.0.to_owned(),
                            a.normalized_value(quick_xml::XmlVersion::Implicit1_0)
                                .unwrap()
                                .into_owned(),
                        )
                    })
                    .collect();
                out.push((name, attrs));
            }
            Event::Eof => break,
            _ => {}
        }
    }
    out
}

fn attr<'a>(e: &'a (String, Vec<(String, String)>), key: &str) -> Option<&'a str> {
    e.1.iter().find(|(k, _)| k == key).map(|(_, v)| v.as_str())
}

/// Children `Unknown` of `section` (Outputs / InitialUnknowns) as (index, dependencies).
fn unknowns(xml: &str, section: &str) -> Vec<(usize, Option<String>, Option<String>)> {
    let start = xml
        .find(&format!("<{section}>"))
        .unwrap_or_else(|| panic!("no {section}"));
    let end = xml.find(&format!("</{section}>")).unwrap();
    elements(&xml[start..end + section.len() + 3])
        .iter()
        .filter(|e| e.0 == "Unknown")
        .map(|e| {
            (
                attr(e, "index").unwrap().parse().unwrap(),
                attr(e, "dependencies").map(str::to_owned),
                attr(e, "dependenciesKind").map(str::to_owned),
            )
        })
        .collect()
}

#[test]
fn example_models_are_valid() {
    validate_model::<Oscillator>().unwrap();
    validate_model::<Faulty>().unwrap();
}

#[test]
fn oscillator_xml_structure() {
    let xml = model_description_xml::<Oscillator>();
    assert!(xml.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription"));
    let els = elements(&xml);
    let root = &els[0];
    assert_eq!(root.0, "fmiModelDescription");
    assert_eq!(attr(root, "fmiVersion"), Some("2.0"));
    assert_eq!(attr(root, "guid"), Some(common::oscillator::GUID));
    assert_eq!(attr(root, "variableNamingConvention"), Some("structured"));
    assert_eq!(attr(root, "numberOfEventIndicators"), Some("0"));
    assert_eq!(
        attr(root, "generationDateAndTime"),
        Some("2026-01-01T00:00:00Z")
    );
    let cs = els.iter().find(|e| e.0 == "CoSimulation").unwrap();
    for (k, v) in [
        ("modelIdentifier", "oscillator"),
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
        ("canNotUseMemoryManagementFunctions", "true"),
        ("canInterpolateInputs", "false"),
        ("canRunAsynchronuously", "false"),
        ("providesDirectionalDerivative", "false"),
        ("maxOutputDerivativeOrder", "0"),
    ] {
        assert_eq!(attr(cs, k), Some(v), "{k}");
    }
    // Element order required by the schema.
    let order: Vec<&str> = els
        .iter()
        .map(|e| e.0.as_str())
        .filter(|n| {
            [
                "CoSimulation",
                "UnitDefinitions",
                "LogCategories",
                "DefaultExperiment",
                "ModelVariables",
                "ModelStructure",
            ]
            .contains(n)
        })
        .collect();
    assert_eq!(
        order,
        [
            "CoSimulation",
            "UnitDefinitions",
            "LogCategories",
            "DefaultExperiment",
            "ModelVariables",
            "ModelStructure"
        ]
    );
    // Variables: 1-based index -> (name, causality).
    let vars: Vec<_> = els.iter().filter(|e| e.0 == "ScalarVariable").collect();
    let names: Vec<&str> = vars.iter().map(|v| attr(v, "name").unwrap()).collect();
    assert_eq!(names, ["F", "m", "k", "d", "x0", "x", "v", "a", "omega0"]);
    for (i, v) in vars.iter().enumerate() {
        assert_eq!(
            attr(v, "valueReference").unwrap().parse::<usize>().unwrap(),
            i
        );
    }
    let input = &vars[0];
    assert_eq!(attr(input, "initial"), None, "inputs have no initial");
    let real_f = els.iter().find(|e| e.0 == "Real").unwrap();
    assert_eq!(attr(real_f, "start"), Some("0.0"));
    assert_eq!(attr(real_f, "unit"), Some("N"));
    let omega_real = els.iter().filter(|e| e.0 == "Real").nth(8).unwrap();
    assert_eq!(attr(omega_real, "displayUnit"), Some("deg/s"));
    assert_eq!(attr(omega_real, "start"), None);
    let du = els.iter().find(|e| e.0 == "DisplayUnit").unwrap();
    assert_eq!(attr(du, "name"), Some("deg/s"));
    assert_eq!(
        attr(du, "factor").unwrap().parse::<f64>().unwrap(),
        57.29577951308232
    );
    let bu = els.iter().find(|e| e.0 == "BaseUnit").unwrap();
    assert_eq!(
        bu.1,
        [
            ("kg".to_owned(), "1".to_owned()),
            ("m".to_owned(), "1".to_owned()),
            ("s".to_owned(), "-2".to_owned())
        ]
    );
    // ModelStructure.
    let outputs: Vec<usize> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| attr(v, "causality") == Some("output"))
        .map(|(i, _)| i + 1)
        .collect();
    let o = unknowns(&xml, "Outputs");
    assert_eq!(o.iter().map(|u| u.0).collect::<Vec<_>>(), outputs);
    assert_eq!(
        o[0],
        (6, Some(String::new()), None),
        "x: no direct feedthrough"
    );
    assert_eq!(o[1], (7, Some(String::new()), None));
    assert_eq!(
        o[2],
        (8, Some("1".to_owned()), Some("dependent".to_owned())),
        "a depends on F"
    );
    let iu = unknowns(&xml, "InitialUnknowns");
    assert_eq!(iu.iter().map(|u| u.0).collect::<Vec<_>>(), [6, 7, 8, 9]);
    assert!(iu.iter().all(|u| u.1.is_none()));
    assert!(!xml.contains("<Derivatives"));
    assert!(!xml.contains("<Outputs/>"));
    let cats: Vec<&str> = els
        .iter()
        .filter(|e| e.0 == "Category")
        .map(|e| attr(e, "name").unwrap())
        .collect();
    assert_eq!(
        cats,
        [
            "logEvents",
            "logStatusWarning",
            "logStatusDiscard",
            "logStatusError",
            "logStatusFatal",
            "logAll"
        ]
    );
}

#[test]
fn checked_in_xml_is_up_to_date() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/oscillator.xml");
    let xml = model_description_xml::<Oscillator>();
    if std::env::var_os("UPDATE_XML").is_some() {
        std::fs::write(path, &xml).unwrap();
    }
    let on_disk = std::fs::read_to_string(path).unwrap_or_default();
    assert!(
        on_disk == xml,
        "{path} is stale: run UPDATE_XML=1 cargo test -p fmi2-export --test xml"
    );
}
