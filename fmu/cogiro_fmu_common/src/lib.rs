//! What the CoGiRo plant and controller FMUs declare alike: units, the
//! geometry parameters, pose-like arrays with per-element units, the
//! parameter-vector names, and a GUID derived from the variable table.
//!
//! Safe code only; the FMU crates use these builders so that a variable
//! common to both sides is declared once.
#![forbid(unsafe_code)]

use cogiro::preset::{CableVector, Geometry, ParameterVector, RobotParameters, CABLES, PARAMETERS};
use fmi2_export::{
    BaseUnit, Causality, DefaultExperiment, ModelInfo, UnitDefinition, Values, Var, Variability,
    VariableTable, VrRange,
};
use nalgebra::{Vector3, Vector6};

/// Degrees per radian, for the `deg` display units.
pub const DEG_PER_RAD: f64 = 57.29577951308232;

/// Units used by the CoGiRo FMUs, with `deg` display units for angles.
pub fn units() -> Vec<UnitDefinition> {
    let u = |kg, m, s, rad| BaseUnit {
        kg,
        m,
        s,
        rad,
        ..BaseUnit::default()
    };
    vec![
        UnitDefinition::new("m", u(0, 1, 0, 0)),
        UnitDefinition::new("m/s", u(0, 1, -1, 0)),
        UnitDefinition::new("m/s2", u(0, 1, -2, 0)),
        UnitDefinition::new("rad", u(0, 0, 0, 1)).with_display("deg", DEG_PER_RAD, 0.0),
        UnitDefinition::new("rad/s", u(0, 0, -1, 1)).with_display("deg/s", DEG_PER_RAD, 0.0),
        UnitDefinition::new("rad/s2", u(0, 0, -2, 1)).with_display("deg/s2", DEG_PER_RAD, 0.0),
        UnitDefinition::new("s", u(0, 0, 1, 0)),
        UnitDefinition::new("N", u(1, 1, -2, 0)),
        UnitDefinition::new("N.m", u(1, 2, -2, 0)),
        UnitDefinition::new("N.m.s/rad", u(1, 2, -1, -1)),
        UnitDefinition::new("kg", u(1, 0, 0, 0)),
        UnitDefinition::new("kg.m", u(1, 1, 0, 0)),
        UnitDefinition::new("kg.m2", u(1, 2, 0, 0)),
        UnitDefinition::new("m/rad", u(0, 1, 0, -1)),
    ]
}

/// Which physical quantity a 6-vector over the pose DOFs holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PoseQuantity {
    /// x y z \[m\], phi theta psi \[rad\].
    Pose,
    /// Their time derivatives.
    Rate,
    /// Their second time derivatives.
    Acceleration,
    /// A generalised force: force \[N\], torque \[N.m\].
    Wrench,
    /// No unit (e.g. the sliding variable, which mixes units).
    None,
}

impl PoseQuantity {
    fn unit(self, rotational: bool) -> Option<&'static str> {
        match (self, rotational) {
            (PoseQuantity::Pose, false) => Some("m"),
            (PoseQuantity::Pose, true) => Some("rad"),
            (PoseQuantity::Rate, false) => Some("m/s"),
            (PoseQuantity::Rate, true) => Some("rad/s"),
            (PoseQuantity::Acceleration, false) => Some("m/s2"),
            (PoseQuantity::Acceleration, true) => Some("rad/s2"),
            (PoseQuantity::Wrench, false) => Some("N"),
            (PoseQuantity::Wrench, true) => Some("N.m"),
            (PoseQuantity::None, _) => None,
        }
    }

    fn display(self, rotational: bool) -> Option<&'static str> {
        match (self, rotational) {
            (PoseQuantity::Pose, true) => Some("deg"),
            (PoseQuantity::Rate, true) => Some("deg/s"),
            (PoseQuantity::Acceleration, true) => Some("deg/s2"),
            _ => None,
        }
    }
}

/// Names of the pose DOFs, for descriptions.
pub const DOF_NAMES: [&str; 6] = ["x", "y", "z", "phi", "theta", "psi"];

/// Adds `name[1..6]` over the pose DOFs with per-element units (m or rad, ...).
/// `configure` finishes each element (causality-specific settings).
#[allow(clippy::too_many_arguments)] // a declaration: every argument is one attribute of the variables
pub fn add_dof_array(
    table: &mut VariableTable,
    name: &str,
    causality: Causality,
    variability: Variability,
    quantity: PoseQuantity,
    start: Option<&Vector6<f64>>,
    description: &str,
    configure: impl Fn(Var) -> Var,
) -> VrRange {
    let first = table.len() as u32;
    for i in 0..6 {
        let rotational = i >= 3;
        let mut v = Var::real(&format!("{name}[{}]", i + 1), causality, variability)
            .description(&format!("{description} ({})", DOF_NAMES[i]));
        if let Some(u) = quantity.unit(rotational) {
            v = v.unit(u);
        }
        if let Some(d) = quantity.display(rotational) {
            v = v.display_unit(d);
        }
        if let Some(s) = start {
            v = v.start(s[i]);
        }
        table.add(configure(v));
    }
    VrRange {
        start: first,
        len: 6,
        cols: 6,
    }
}

/// Unit of each entry of chi = [XX XY XZ YY YZ ZZ MX MY MZ M, Ia\[8\], Fv\[8\], Fc\[8\]].
pub fn parameter_unit(i: usize) -> &'static str {
    match i {
        0..=5 => "kg.m2",
        6..=8 => "kg.m",
        9 => "kg",
        10..=17 => "kg.m2",
        18..=25 => "N.m.s/rad",
        _ => "N.m",
    }
}

/// Name of each entry of chi, for descriptions.
pub fn parameter_name(i: usize) -> String {
    const P: [&str; 10] = ["XX", "XY", "XZ", "YY", "YZ", "ZZ", "MX", "MY", "MZ", "M"];
    match i {
        0..=9 => P[i].to_owned(),
        10..=17 => format!("Ia[{}]", i - 9),
        18..=25 => format!("Fv[{}]", i - 17),
        _ => format!("Fc[{}]", i - 25),
    }
}

/// Adds `name[1..n]` over (a prefix of) the parameter vector chi with per-element units.
#[allow(clippy::too_many_arguments)]
pub fn add_parameter_array(
    table: &mut VariableTable,
    name: &str,
    causality: Causality,
    variability: Variability,
    start: Option<&[f64]>,
    n: usize,
    with_units: bool,
    description: &str,
    configure: impl Fn(Var) -> Var,
) -> VrRange {
    let first = table.len() as u32;
    for i in 0..n {
        let mut v = Var::real(&format!("{name}[{}]", i + 1), causality, variability)
            .description(&format!("{description} ({})", parameter_name(i)));
        if with_units {
            v = v.unit(parameter_unit(i));
        }
        if let Some(s) = start {
            v = v.start(s[i]);
        }
        table.add(configure(v));
    }
    VrRange {
        start: first,
        len: n as u32,
        cols: n as u32,
    }
}

/// Value references of the geometry parameters.
#[derive(Clone, Copy, Debug)]
pub struct GeometryVrs {
    /// `base_point[i,k]`: exit point A_i on the frame, R_b \[m\].
    pub base_point: VrRange,
    /// `platform_point[i,k]`: attach point B_i on the platform, R_p \[m\].
    pub platform_point: VrRange,
    /// `r[i]`: winch transmission ratio \[m/rad\].
    pub ratio: VrRange,
    /// `g`: gravity acceleration along -z \[m/s2\].
    pub gravity: u32,
    /// `friction_speed`: width of the smooth Coulomb sign \[rad/s\].
    pub friction_speed: u32,
}

/// Declares what plant and controller both know of the robot, as fixed
/// parameters: `base_point[8,3]`, `platform_point[8,3]`, `r[8]`, `g` and
/// `friction_speed`.
pub fn add_robot_model(table: &mut VariableTable, robot: &RobotParameters) -> GeometryVrs {
    let geometry = &robot.geometry;
    let ratio = &robot.winches.ratio;
    use Causality::Parameter;
    use Variability::Fixed;
    let flat = |pts: &[Vector3<f64>; CABLES]| {
        pts.iter()
            .flat_map(|p| p.iter().copied())
            .collect::<Vec<_>>()
    };
    let base_point = table.add_real_matrix(
        Var::real("base_point", Parameter, Fixed)
            .unit("m")
            .description("Cable exit point A_i on the frame, base frame (Table 1)"),
        CABLES,
        3,
        &flat(&geometry.base_points),
    );
    let platform_point = table.add_real_matrix(
        Var::real("platform_point", Parameter, Fixed)
            .unit("m")
            .description("Cable attach point B_i on the platform, platform frame (Table 1)"),
        CABLES,
        3,
        &flat(&geometry.platform_points),
    );
    let ratio = table.add_real_array(
        Var::real("r", Parameter, Fixed)
            .unit("m/rad")
            .min(0.0)
            .description("Winch transmission ratio r = cable length / winch angle (Table 3)"),
        ratio.as_slice(),
    );
    let gravity = table.add(
        Var::real("g", Parameter, Fixed)
            .start(-robot.gravity.z)
            .unit("m/s2")
            .description("Gravity acceleration, acting along -z"),
    );
    let friction_speed = table.add(
        Var::real("friction_speed", Parameter, Fixed)
            .start(robot.friction_speed)
            .unit("rad/s")
            .min(0.0)
            .description(
                "Coulomb friction regularisation: sign(q_dot) is replaced by tanh(q_dot / friction_speed)",
            ),
    );
    GeometryVrs {
        base_point,
        platform_point,
        ratio,
        gravity,
        friction_speed,
    }
}

/// Reads what [`add_robot_model`] declared into `robot`.
pub fn read_robot_model(values: &Values, vrs: &GeometryVrs, robot: &mut RobotParameters) {
    let (geometry, ratio) = read_geometry(values, vrs);
    robot.geometry = geometry;
    robot.winches.ratio = ratio;
    robot.gravity = Vector3::new(0.0, 0.0, -values.real(vrs.gravity));
    robot.friction_speed = values.real(vrs.friction_speed);
}

fn read_geometry(values: &Values, vrs: &GeometryVrs) -> (Geometry, CableVector) {
    let point = |r: &VrRange, i: usize| {
        Vector3::new(
            values.real(r.at(i, 0)),
            values.real(r.at(i, 1)),
            values.real(r.at(i, 2)),
        )
    };
    let geometry = Geometry {
        base_points: std::array::from_fn(|i| point(&vrs.base_point, i)),
        platform_points: std::array::from_fn(|i| point(&vrs.platform_point, i)),
    };
    (geometry, read_cable_vector(values, vrs.ratio))
}

/// Reads 6 consecutive Reals.
pub fn read_vector6(values: &Values, range: VrRange) -> Vector6<f64> {
    Vector6::from_column_slice(values.reals(range.start, 6))
}

/// Reads 8 consecutive Reals.
pub fn read_cable_vector(values: &Values, range: VrRange) -> CableVector {
    CableVector::from_column_slice(values.reals(range.start, CABLES))
}

/// Reads the 34 consecutive Reals of a parameter vector.
pub fn read_parameter_vector(values: &Values, range: VrRange) -> ParameterVector {
    ParameterVector::from_column_slice(values.reals(range.start, PARAMETERS))
}

/// A GUID that changes whenever the variable table changes: two 64-bit
/// FNV-1a hashes of the table's debug text, formatted as a UUID.
pub fn guid_of(identifier: &str, table: &VariableTable) -> String {
    let text = format!("{identifier}{table:?}");
    let fnv = |seed: u64| {
        text.bytes().fold(seed, |h, b| {
            (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
        })
    };
    let (a, b) = (fnv(0xcbf2_9ce4_8422_2325), fnv(0x8422_2325_cbf2_9ce4));
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}

/// The `ModelInfo` both FMUs share but for names, description and experiment.
pub fn model_info(
    identifier: &'static str,
    model_name: &str,
    description: &str,
    table: &VariableTable,
    default_experiment: DefaultExperiment,
) -> ModelInfo {
    ModelInfo {
        model_identifier: identifier,
        model_name: model_name.to_owned(),
        guid: guid_of(identifier, table),
        description: description.to_owned(),
        author: "cogiro-fmi contributors".to_owned(),
        version: env!("CARGO_PKG_VERSION").to_owned(),
        copyright: None,
        license: Some("MIT OR Apache-2.0".to_owned()),
        generation_tool: format!("fmi2-export (cogiro-fmi {})", env!("CARGO_PKG_VERSION")),
        generation_date_and_time: "2026-12-14T00:00:00Z".to_owned(),
        default_experiment: Some(default_experiment),
        unit_definitions: units(),
    }
}
