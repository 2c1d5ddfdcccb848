//! `modelDescription.xml` from [`ModelInfo`] and the [`VariableTable`],
//! serialized with serde + quick-xml (attributes are `@`-renamed fields).

use serde::Serialize;

use crate::log::Category;
use crate::model::{CoSimModel, ModelInfo};
use crate::variables::{Causality, Initial, Start, VarType, Variable, VariableTable};

/// Shortest text that reads back as the same f64 (`1.0`, `0.001`, `1e-12`).
fn num(x: f64) -> String {
    format!("{x:?}")
}

#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
struct Fmd<'a> {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'static str,
    #[serde(rename = "@modelName")]
    model_name: &'a str,
    #[serde(rename = "@guid")]
    guid: &'a str,
    #[serde(rename = "@description", skip_serializing_if = "str::is_empty")]
    description: &'a str,
    #[serde(rename = "@author", skip_serializing_if = "str::is_empty")]
    author: &'a str,
    #[serde(rename = "@version", skip_serializing_if = "str::is_empty")]
    version: &'a str,
    #[serde(rename = "@copyright", skip_serializing_if = "Option::is_none")]
    copyright: Option<&'a str>,
    #[serde(rename = "@license", skip_serializing_if = "Option::is_none")]
    license: Option<&'a str>,
    #[serde(rename = "@generationTool")]
    generation_tool: &'a str,
    #[serde(rename = "@generationDateAndTime")]
    generation_date_and_time: &'a str,
    #[serde(rename = "@variableNamingConvention")]
    variable_naming_convention: &'static str,
    #[serde(rename = "@numberOfEventIndicators")]
    number_of_event_indicators: u32,
    #[serde(rename = "CoSimulation")]
    co_simulation: CoSimulation<'a>,
    #[serde(rename = "UnitDefinitions", skip_serializing_if = "Option::is_none")]
    unit_definitions: Option<UnitDefinitions>,
    #[serde(rename = "LogCategories")]
    log_categories: LogCategories,
    #[serde(rename = "DefaultExperiment", skip_serializing_if = "Option::is_none")]
    default_experiment: Option<DefaultExperiment>,
    #[serde(rename = "ModelVariables")]
    model_variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    model_structure: ModelStructure,
}

#[derive(Serialize)]
struct CoSimulation<'a> {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'a str,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    can_handle_variable_communication_step_size: bool,
    #[serde(rename = "@canInterpolateInputs")]
    can_interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: u32,
    #[serde(rename = "@canRunAsynchronuously")]
    can_run_asynchronuously: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    can_not_use_memory_management_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    provides_directional_derivative: bool,
}

#[derive(Serialize)]
struct UnitDefinitions {
    #[serde(rename = "Unit")]
    units: Vec<Unit>,
}

#[derive(Serialize)]
struct Unit {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "BaseUnit")]
    base_unit: BaseUnit,
    #[serde(rename = "DisplayUnit", skip_serializing_if = "Vec::is_empty")]
    display_units: Vec<DisplayUnit>,
}

#[derive(Serialize)]
struct BaseUnit {
    #[serde(rename = "@kg", skip_serializing_if = "Option::is_none")]
    kg: Option<i32>,
    #[serde(rename = "@m", skip_serializing_if = "Option::is_none")]
    m: Option<i32>,
    #[serde(rename = "@s", skip_serializing_if = "Option::is_none")]
    s: Option<i32>,
    #[serde(rename = "@A", skip_serializing_if = "Option::is_none")]
    a: Option<i32>,
    #[serde(rename = "@K", skip_serializing_if = "Option::is_none")]
    k: Option<i32>,
    #[serde(rename = "@mol", skip_serializing_if = "Option::is_none")]
    mol: Option<i32>,
    #[serde(rename = "@cd", skip_serializing_if = "Option::is_none")]
    cd: Option<i32>,
    #[serde(rename = "@rad", skip_serializing_if = "Option::is_none")]
    rad: Option<i32>,
    #[serde(rename = "@factor", skip_serializing_if = "Option::is_none")]
    factor: Option<String>,
    #[serde(rename = "@offset", skip_serializing_if = "Option::is_none")]
    offset: Option<String>,
}

#[derive(Serialize)]
struct DisplayUnit {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@factor")]
    factor: String,
    #[serde(rename = "@offset", skip_serializing_if = "Option::is_none")]
    offset: Option<String>,
}

#[derive(Serialize)]
struct LogCategories {
    #[serde(rename = "Category")]
    categories: Vec<LogCategory>,
}

#[derive(Serialize)]
struct LogCategory {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
}

#[derive(Serialize)]
struct DefaultExperiment {
    #[serde(rename = "@startTime")]
    start_time: String,
    #[serde(rename = "@stopTime")]
    stop_time: String,
    #[serde(rename = "@tolerance", skip_serializing_if = "Option::is_none")]
    tolerance: Option<String>,
    #[serde(rename = "@stepSize")]
    step_size: String,
}

#[derive(Serialize)]
struct ModelVariables {
    #[serde(rename = "ScalarVariable")]
    variables: Vec<ScalarVariable>,
}

#[derive(Serialize)]
struct ScalarVariable {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@description", skip_serializing_if = "String::is_empty")]
    description: String,
    #[serde(rename = "@causality")]
    causality: &'static str,
    #[serde(rename = "@variability")]
    variability: &'static str,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    initial: Option<&'static str>,
    #[serde(rename = "$value")]
    ty: TypeElement,
}

#[derive(Serialize)]
enum TypeElement {
    Real(RealAttrs),
    Integer(StartAttr),
    Boolean(StartAttr),
}

#[derive(Serialize)]
struct RealAttrs {
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    unit: Option<&'static str>,
    #[serde(rename = "@displayUnit", skip_serializing_if = "Option::is_none")]
    display_unit: Option<&'static str>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<String>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<String>,
}

#[derive(Serialize)]
struct StartAttr {
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
}

#[derive(Serialize)]
struct ModelStructure {
    #[serde(rename = "Outputs", skip_serializing_if = "Option::is_none")]
    outputs: Option<Unknowns>,
    #[serde(rename = "InitialUnknowns", skip_serializing_if = "Option::is_none")]
    initial_unknowns: Option<Unknowns>,
}

#[derive(Serialize)]
struct Unknowns {
    #[serde(rename = "Unknown")]
    unknowns: Vec<Unknown>,
}

#[derive(Serialize)]
struct Unknown {
    #[serde(rename = "@index")]
    index: usize,
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    dependencies: Option<String>,
    #[serde(rename = "@dependenciesKind", skip_serializing_if = "Option::is_none")]
    dependencies_kind: Option<String>,
}

fn scalar(v: &Variable) -> ScalarVariable {
    let start = v.start.map(|s| match s {
        Start::Real(x) => num(x),
        Start::Integer(i) => i.to_string(),
        Start::Boolean(b) => b.to_string(),
    });
    let ty = match v.ty {
        VarType::Real => TypeElement::Real(RealAttrs {
            start,
            unit: v.unit,
            display_unit: v.display_unit,
            min: v.min.map(num),
            max: v.max.map(num),
        }),
        VarType::Integer => TypeElement::Integer(StartAttr { start }),
        VarType::Boolean => TypeElement::Boolean(StartAttr { start }),
    };
    ScalarVariable {
        name: v.name.clone(),
        value_reference: v.value_reference,
        description: v.description.clone(),
        causality: v.causality.as_str(),
        variability: v.variability.as_str(),
        initial: v.initial.map(Initial::as_str),
        ty,
    }
}

/// An `<Unknown>` with its dependencies (1-based indices, each "dependent");
/// no attributes when they are not stated.
fn unknown(index: usize, deps: Option<&[u32]>) -> Unknown {
    Unknown {
        index,
        dependencies: deps.map(|d| {
            d.iter()
                .map(|&vr| (vr as usize + 1).to_string())
                .collect::<Vec<_>>()
                .join(" ")
        }),
        dependencies_kind: deps
            .filter(|d| !d.is_empty())
            .map(|d| vec!["dependent"; d.len()].join(" ")),
    }
}

/// `<ModelStructure>`: outputs with their direct dependencies (inputs);
/// initial unknowns (outputs with initial approx/calculated, calculated
/// parameters) with their dependencies on the knowns of initialization
/// (inputs and initial="exact" variables) where the table states them (no
/// attribute otherwise, which means "may depend on every known").
fn structure(table: &VariableTable) -> ModelStructure {
    let vars = table.variables();
    let outputs: Vec<Unknown> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, v)| unknown(i + 1, Some(v.depends_on.as_deref().unwrap_or_default())))
        .collect();
    let initial: Vec<Unknown> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.is_initial_unknown())
        .map(|(i, v)| unknown(i + 1, v.initial_depends_on.as_deref()))
        .collect();
    ModelStructure {
        outputs: (!outputs.is_empty()).then_some(Unknowns { unknowns: outputs }),
        initial_unknowns: (!initial.is_empty()).then_some(Unknowns { unknowns: initial }),
    }
}

/// Check that every unit and display unit a variable uses is declared.
pub fn check_units(info: &ModelInfo, table: &VariableTable) -> Result<(), String> {
    let mut errors = Vec::new();
    for v in table.variables() {
        if let Some(u) = v.unit {
            match info.unit_definitions.iter().find(|d| d.name == u) {
                None => errors.push(format!(
                    "{}: unit {u} is not in the unit definitions",
                    v.name
                )),
                Some(d) => {
                    if let Some(du) = v.display_unit {
                        if !d.display_units.iter().any(|x| x.name == du) {
                            errors.push(format!(
                                "{}: display unit {du} is not declared under unit {u}",
                                v.name
                            ));
                        }
                    }
                }
            }
        }
    }
    if errors.is_empty() {
        Ok(())
    } else {
        Err(errors.join("\n"))
    }
}

/// Validate the whole model: the variable table and its units.
pub fn validate_model<M: CoSimModel>() -> Result<(), String> {
    let table = M::variables();
    table.validate()?;
    check_units(&M::info(), &table)
}

fn nonzero(x: i32) -> Option<i32> {
    (x != 0).then_some(x)
}

/// The text of `modelDescription.xml` for `info` and `table`.
pub fn model_description(info: &ModelInfo, table: &VariableTable) -> String {
    let fmd = Fmd {
        fmi_version: "2.0",
        model_name: &info.model_name,
        guid: &info.guid,
        description: &info.description,
        author: &info.author,
        version: &info.version,
        copyright: info.copyright.as_deref(),
        license: info.license.as_deref(),
        generation_tool: &info.generation_tool,
        generation_date_and_time: &info.generation_date_and_time,
        variable_naming_convention: "structured",
        number_of_event_indicators: 0,
        co_simulation: CoSimulation {
            model_identifier: info.model_identifier,
            needs_execution_tool: false,
            can_handle_variable_communication_step_size: true,
            can_interpolate_inputs: false,
            max_output_derivative_order: 0,
            can_run_asynchronuously: false,
            can_be_instantiated_only_once_per_process: false,
            can_not_use_memory_management_functions: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivative: false,
        },
        unit_definitions: (!info.unit_definitions.is_empty()).then(|| UnitDefinitions {
            units: info
                .unit_definitions
                .iter()
                .map(|u| {
                    let b = &u.base_unit;
                    Unit {
                        name: u.name,
                        base_unit: BaseUnit {
                            kg: nonzero(b.kg),
                            m: nonzero(b.m),
                            s: nonzero(b.s),
                            a: nonzero(b.a),
                            k: nonzero(b.k),
                            mol: nonzero(b.mol),
                            cd: nonzero(b.cd),
                            rad: nonzero(b.rad),
                            factor: (b.factor != 1.0).then(|| num(b.factor)),
                            offset: (b.offset != 0.0).then(|| num(b.offset)),
                        },
                        display_units: u
                            .display_units
                            .iter()
                            .map(|d| DisplayUnit {
                                name: d.name,
                                factor: num(d.factor),
                                offset: (d.offset != 0.0).then(|| num(d.offset)),
                            })
                            .collect(),
                    }
                })
                .collect(),
        }),
        log_categories: LogCategories {
            categories: Category::ALL
                .iter()
                .map(|c| LogCategory {
                    name: c.name(),
                    description: c.description(),
                })
                .collect(),
        },
        default_experiment: info.default_experiment.as_ref().map(|d| DefaultExperiment {
            start_time: num(d.start_time),
            stop_time: num(d.stop_time),
            tolerance: d.tolerance.map(num),
            step_size: num(d.step_size),
        }),
        model_variables: ModelVariables {
            variables: table.variables().iter().map(scalar).collect(),
        },
        model_structure: structure(table),
    };
    let mut body = String::new();
    let mut ser = quick_xml::se::Serializer::new(&mut body);
    ser.indent(' ', 2);
    // Serializing these plain structs into a String cannot fail; keep the
    // error visible in the output all the same rather than panicking.
    if let Err(e) = fmd.serialize(ser) {
        return format!("<!-- modelDescription.xml could not be written: {e} -->\n");
    }
    format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n")
}

/// `modelDescription.xml` of model `M`.
pub fn model_description_xml<M: CoSimModel>() -> String {
    model_description(&M::info(), &M::variables())
}

/// The drift check of a committed modelDescription.xml: `Ok` when the file
/// at `path` is what model `M` generates; with `update`, (re)writes it first.
/// The error says how to regenerate (`regenerate`: the command).
pub fn check_committed_model_description<M: CoSimModel>(
    path: &std::path::Path,
    update: bool,
    regenerate: &str,
) -> Result<(), String> {
    let generated = model_description_xml::<M>();
    if update {
        std::fs::write(path, &generated).map_err(|e| format!("{}: {e}", path.display()))?;
    }
    let on_disk = std::fs::read_to_string(path).unwrap_or_default();
    if on_disk == generated {
        Ok(())
    } else {
        Err(format!(
            "{} is out of date: run {regenerate}",
            path.display()
        ))
    }
}
