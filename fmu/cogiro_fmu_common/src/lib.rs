//! What the CoGiRo FMUs declare alike: units, the robot model parameters,
//! pose-like arrays with per-element units, the parameter-vector names, the
//! winch encoders' start values, the model info and a GUID derived from the
//! variable table.
//!
//! Safe code only; the FMU crates use these builders so that a variable
//! common to both sides is declared once.
#![forbid(unsafe_code)]

use cogiro::kinematics::CableState;
use cogiro::preset::{controller_config, CableVector, RobotParameters, CABLES};
use fmi2_export::{
    Access, BaseUnit, Causality, Declaration, DefaultExperiment, ModelInfo, UnitDefinition, Var,
    Variability, VariableTable, Vars,
};
use nalgebra::Vector3;

/// Decimals of the start values of `winch_angle` \[rad\] (1e-9 rad, some
/// 2e-11 m of cable): the angles at the trajectory's first pose rounded, so
/// that round-off in the core's kinematics does not change the interface.
pub const START_ANGLE_DECIMALS: i32 = 9;

/// The start values of `winch_angle`: q = l / r at the trajectory's first
/// pose x0, rounded to [`START_ANGLE_DECIMALS`] decimals (the encoders of
/// rigid cables at rest at x0): the start values of the winch angles the
/// controller and the sensors read.
pub fn start_winch_angles() -> CableVector {
    let config = controller_config();
    let cables = CableState::new(&config.model.geometry, &config.trajectory.poses[0]);
    let scale = 10f64.powi(START_ANGLE_DECIMALS);
    cables
        .lengths
        .component_div(&config.model.winches.ratio)
        .map(|q| (q * scale).round() / scale)
}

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
        UnitDefinition::new("N.s", u(1, 1, -1, 0)),
        UnitDefinition::new("kg", u(1, 0, 0, 0)),
        UnitDefinition::new("kg.m", u(1, 1, 0, 0)),
        UnitDefinition::new("kg/m", u(1, -1, 0, 0)),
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

/// `name[1..6]` over the pose DOFs, each with its unit (m or rad, ...) and
/// the DOF's name in its description.
pub fn dof(
    name: &str,
    causality: Causality,
    variability: Variability,
    quantity: PoseQuantity,
    description: &str,
) -> Vars {
    let elements = (0..6)
        .map(|i| {
            let rotational = i >= 3;
            let mut v = Var::real(&format!("{name}[{}]", i + 1), causality, variability)
                .description(&format!("{description} ({})", DOF_NAMES[i]));
            if let Some(u) = quantity.unit(rotational) {
                v = v.unit(u);
            }
            if let Some(d) = quantity.display(rotational) {
                v = v.display_unit(d);
            }
            v
        })
        .collect();
    Vars::from_elements(name, elements, 6)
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

/// `name[1..n]` over (a prefix of) the parameter vector chi, each entry
/// named in its description and, `with_units`, with its unit.
pub fn chi(
    name: &str,
    causality: Causality,
    variability: Variability,
    n: usize,
    with_units: bool,
    description: &str,
) -> Vars {
    let elements = (0..n)
        .map(|i| {
            let v = Var::real(&format!("{name}[{}]", i + 1), causality, variability)
                .description(&format!("{description} ({})", parameter_name(i)));
            if with_units {
                v.unit(parameter_unit(i))
            } else {
                v
            }
        })
        .collect();
    Vars::from_elements(name, elements, n)
}

/// The names of the robot model parameters of [`declare_robot_model`]: what
/// everything computed from the robot model depends on.
pub const ROBOT_MODEL: [&str; 5] = ["base_point", "platform_point", "r", "g", "friction_speed"];

/// Declares what plant and controller both know of the robot, as fixed
/// parameters into the [`RobotParameters`] that `robot` reaches in `P`:
/// `base_point[8,3]`, `platform_point[8,3]`, `r[8]`, `g` and `friction_speed`.
pub fn declare_robot_model<P: Clone + 'static, I: Clone, M>(
    d: &mut Declaration<P, I, M>,
    robot: fn(&mut P) -> &mut RobotParameters,
) {
    use Causality::Parameter;
    use Variability::Fixed;
    // The points, row i = point i: the interface's matrix in the geometry's arrays.
    type Points = [Vector3<f64>; CABLES];
    let points = |d: &mut Declaration<P, I, M>,
                  name: &str,
                  description: &str,
                  of: fn(&mut RobotParameters) -> &mut Points| {
        let var = Var::real(name, Parameter, Fixed).unit("m");
        d.parameter(
            var.description(description).matrix(CABLES, 3),
            Access::converted(
                move |p: &P| {
                    of(robot(&mut p.clone()))
                        .iter()
                        .flat_map(|x| x.iter().copied())
                        .collect()
                },
                move |p: &mut P, v: &[f64]| {
                    for (x, row) in of(robot(p)).iter_mut().zip(v.chunks_exact(3)) {
                        *x = Vector3::new(row[0], row[1], row[2]);
                    }
                },
            ),
        );
    };
    points(
        d,
        "base_point",
        "Cable exit point A_i on the frame, base frame (Table 1)",
        |r| &mut r.geometry.base_points,
    );
    points(
        d,
        "platform_point",
        "Cable attach point B_i on the platform, platform frame (Table 1)",
        |r| &mut r.geometry.platform_points,
    );
    d.parameter(
        Var::real("r", Parameter, Fixed)
            .unit("m/rad")
            .min(0.0)
            .description("Winch transmission ratio r = cable length / winch angle (Table 3)")
            .array(CABLES),
        Access::reals(move |p| robot(p).winches.ratio.as_mut_slice()),
    );
    d.parameter(
        Var::real("g", Parameter, Fixed)
            .unit("m/s2")
            .description("Gravity acceleration, acting along -z"),
        Access::converted(
            move |p: &P| vec![-robot(&mut p.clone()).gravity.z],
            move |p, v| robot(p).gravity = Vector3::new(0.0, 0.0, -v[0]),
        ),
    );
    d.parameter(
        Var::real("friction_speed", Parameter, Fixed)
            .unit("rad/s")
            .min(0.0)
            .description(
                "Coulomb friction regularisation: sign(q_dot) is replaced by tanh(q_dot / friction_speed)",
            ),
        Access::real(move |p| &mut robot(p).friction_speed),
    );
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

/// The `ModelInfo` the FMUs share but for names, description and experiment.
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
