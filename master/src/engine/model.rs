//! What the master needs to know about an FMU's variables, read from its
//! model description.

use std::collections::HashMap;

use fmi::fmi2::schema::{
    Causality as SchemaCausality, Fmi2ModelDescription, Initial, ScalarVariableElement, Variability,
};

use super::schedule::Feedthrough;
use super::value::VarKind;

/// Causality of a variable (FMI 2.0).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

impl Causality {
    pub fn name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        }
    }
}

/// One scalar variable of an FMU.
#[derive(Clone, Debug)]
pub struct VariableInfo {
    pub name: String,
    pub value_reference: u32,
    /// `None` for String and Enumeration variables (not exchanged by the master).
    pub kind: Option<VarKind>,
    pub causality: Causality,
    /// Whether a start value may be set in the instantiated state
    /// (variability != constant and input, or initial exact/approx).
    pub settable_at_start: bool,
    /// Declared start value as written in the model description, if any.
    pub start: Option<String>,
}

pub(crate) struct ModelInfo {
    pub vars: Vec<VariableInfo>,
    pub by_name: HashMap<String, usize>,
    /// Feedthrough of each output variable (keyed by position in `vars`).
    pub feedthrough: HashMap<usize, Feedthrough>,
    pub default_stop: Option<f64>,
    pub default_step: Option<f64>,
}

impl ModelInfo {
    pub fn from_description(md: &Fmi2ModelDescription, xml: Option<&str>) -> ModelInfo {
        let mut vars = Vec::new();
        let mut by_name = HashMap::new();
        for (i, sv) in md.model_variables.variables.iter().enumerate() {
            let causality = match sv.causality {
                SchemaCausality::Parameter => Causality::Parameter,
                SchemaCausality::CalculatedParameter => Causality::CalculatedParameter,
                SchemaCausality::Input => Causality::Input,
                SchemaCausality::Output => Causality::Output,
                SchemaCausality::Local => Causality::Local,
                SchemaCausality::Independent => Causality::Independent,
            };
            let (kind, start) = match &sv.elem {
                ScalarVariableElement::Real(r) => {
                    (Some(VarKind::Real), r.start.map(|v| v.to_string()))
                }
                ScalarVariableElement::Integer(r) => {
                    (Some(VarKind::Integer), r.start.map(|v| v.to_string()))
                }
                ScalarVariableElement::Boolean(r) => {
                    (Some(VarKind::Boolean), r.start.map(|v| v.to_string()))
                }
                ScalarVariableElement::String | ScalarVariableElement::Enumeration => (None, None),
            };
            let constant = sv.variability == Some(Variability::Constant);
            let initial_ok = match &sv.initial {
                Some(Initial::Exact) | Some(Initial::Approx) => true,
                Some(Initial::Calculated) => false,
                None => causality == Causality::Parameter,
            };
            let settable_at_start = !constant && (causality == Causality::Input || initial_ok);
            by_name.insert(sv.name.clone(), i);
            vars.push(VariableInfo {
                name: sv.name.clone(),
                value_reference: sv.value_reference,
                kind,
                causality,
                settable_at_start,
                start,
            });
        }

        // Feedthrough of outputs. fmi-schema turns both an absent and an empty
        // `dependencies` attribute into an empty list, so read the attribute's
        // presence from the XML text ourselves; fall back to fmi-schema's list.
        let raw = xml.and_then(output_dependencies);
        let listed: Vec<(u32, Option<Vec<u32>>)> = match raw {
            Some(list) => list,
            None => md
                .model_structure
                .outputs
                .unknowns
                .iter()
                .map(|u| (u.index, Some(u.dependencies.clone())))
                .collect(),
        };
        let mut feedthrough = HashMap::new();
        for (index, deps) in listed {
            let Some(pos) = (index as usize).checked_sub(1) else {
                continue;
            };
            if pos >= vars.len() {
                continue;
            }
            let ft = match deps {
                None => Feedthrough::All,
                Some(deps) => {
                    let inputs: Vec<String> = deps
                        .iter()
                        .filter_map(|&d| vars.get((d as usize).checked_sub(1)?))
                        .filter(|v| v.causality == Causality::Input)
                        .map(|v| v.name.clone())
                        .collect();
                    if inputs.is_empty() {
                        Feedthrough::None
                    } else {
                        Feedthrough::Inputs(inputs)
                    }
                }
            };
            feedthrough.insert(pos, ft);
        }
        // Outputs missing from ModelStructure: assume they depend on every input.
        for (pos, v) in vars.iter().enumerate() {
            if v.causality == Causality::Output {
                feedthrough.entry(pos).or_insert(Feedthrough::All);
            }
        }

        let de = md.default_experiment.as_ref();
        ModelInfo {
            vars,
            by_name,
            feedthrough,
            default_stop: de.and_then(|d| d.stop_time),
            default_step: de.and_then(|d| d.step_size),
        }
    }
}

/// `ModelStructure/Outputs/Unknown` entries as (index, dependencies), where
/// `None` means the `dependencies` attribute is absent (depends on everything).
/// Returns `None` when the XML cannot be read.
pub(crate) fn output_dependencies(xml: &str) -> Option<Vec<(u32, Option<Vec<u32>>)>> {
    use quick_xml::events::Event;
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut path: Vec<String> = Vec::new();
    let mut out = Vec::new();
    loop {
        let ev = reader.read_event().ok()?;
        let (e, empty) = match &ev {
            Event::Start(e) => (e, false),
            Event::Empty(e) => (e, true),
            Event::End(_) => {
                path.pop();
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let name = e.local_name().as_ref().to_owned();
        let in_outputs = path.len() >= 2
            && path[path.len() - 1] == "Outputs"
            && path[path.len() - 2] == "ModelStructure";
        if in_outputs && name == "Unknown" {
            let mut index = None;
            let mut deps = None;
            for a in e.attributes().flatten() {
                let v = a
                    .normalized_value(quick_xml::XmlVersion::Implicit1_0)
                    .ok()?;
                match a.key.local_name().as_ref() {
                    "index" => index = v.trim().parse::<u32>().ok(),
                    "dependencies" => {
                        deps = Some(
                            v.split_whitespace()
                                .map(|s| s.parse::<u32>().ok())
                                .collect::<Option<Vec<_>>>()?,
                        )
                    }
                    _ => {}
                }
            }
            out.push((index?, deps));
        }
        if !empty {
            path.push(name);
        }
    }
    Some(out)
}
