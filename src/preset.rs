//! The CoGiRo preset: every number of the paper's Tables 1-6 and every
//! default of the plant and the controller, in one home.
//!
//! [`plant_config`] and [`controller_config`] are the defaults whole: the
//! FMUs take their start values from them (through their one variable
//! declaration each), the generated modelDescription.xml files carry them to
//! the outside world, and the tests, benches and scripts read them from here
//! or from those files. `presets/paper.txt` (Table 6 by the controller's
//! names) is checked equal to [`cogiro_paper_gains`] by the controller FMU's
//! tests.

use nalgebra::{SVector, Vector3, Vector6};
use serde::{Deserialize, Serialize};

use crate::control::{
    law_code, ComputedTorqueGains, ControllerConfig, Law, LawConfig, SlidingModeGains,
};
use crate::dynamics::parameter_vector;
use crate::feedback::{feedback_code, FeedbackConfig, FeedbackSource};
use crate::ode::Solver;
use crate::ode::Tolerance;
use crate::plant::{PayloadSchedule, PlantConfig};
use crate::trajectory::Trajectory;

/// Number of cables (and winches) of CoGiRo.
pub const CABLES: usize = 8;
/// Degrees of freedom of the platform.
pub const DOF: usize = 6;
/// Number of platform inertial parameters, eq. (13).
pub const PLATFORM_PARAMETERS: usize = 10;
/// Number of dynamic parameters chi = \[chi_p; I_a; F_v; F_c\] (10 + 3 * 8).
pub const PARAMETERS: usize = PLATFORM_PARAMETERS + 3 * CABLES;

/// Vector of the 8 cable (or winch) quantities.
pub type CableVector = SVector<f64, CABLES>;
/// Vector of the 34 dynamic parameters chi.
pub type ParameterVector = SVector<f64, PARAMETERS>;

/// Cable attach points (Table 1).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Geometry {
    /// Exit points A_i of the cables on the base, in the base frame R_b \[m\].
    pub base_points: [Vector3<f64>; CABLES],
    /// Attach points B_i on the platform, in the platform frame R_p \[m\].
    pub platform_points: [Vector3<f64>; CABLES],
}

/// Platform inertial parameters in the order of eq. (13):
/// chi_p = \[XX XY XZ YY YZ ZZ MX MY MZ M\].
///
/// The inertia tensor is taken about the origin of R_p and expressed in R_p
/// \[kg m^2\]; MS = M S is the first moment \[kg m\]; M is the mass \[kg\].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct InertialParameters(pub SVector<f64, PLATFORM_PARAMETERS>);

impl InertialParameters {
    /// Builds chi_p from the columns in the order Table 2 prints them
    /// (XX YY ZZ XY XZ YZ MX MY MZ M), which differs from eq. (13).
    pub fn from_table2(row: [f64; 10]) -> Self {
        let [xx, yy, zz, xy, xz, yz, mx, my, mz, m] = row;
        Self(SVector::from([xx, xy, xz, yy, yz, zz, mx, my, mz, m]))
    }

    /// Inertia tensor I_p about the platform origin, in R_p \[kg m^2\].
    pub fn inertia(&self) -> nalgebra::Matrix3<f64> {
        let c = &self.0;
        nalgebra::Matrix3::new(c[0], c[1], c[2], c[1], c[3], c[4], c[2], c[4], c[5])
    }

    /// First moment MS = M S in R_p \[kg m\].
    pub fn first_moment(&self) -> Vector3<f64> {
        Vector3::new(self.0[6], self.0[7], self.0[8])
    }

    /// Mass M \[kg\].
    pub fn mass(&self) -> f64 {
        self.0[9]
    }
}

/// Winch parameters, one entry per cable (Table 3).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WinchParameters {
    /// Inertia of motor, drum and other rotating parts, I_a \[kg m^2\].
    pub inertia: CableVector,
    /// Viscous friction coefficient F_v \[N m s / rad\].
    pub viscous: CableVector,
    /// Coulomb (dry) friction torque F_c \[N m\].
    pub coulomb: CableVector,
    /// Transmission ratio r = l / q from winch angle to cable length \[m/rad\].
    pub ratio: CableVector,
}

/// Admissible cable tensions t_min <= t <= t_max \[N\].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TensionLimits {
    /// Lower limit t_min \[N\].
    pub min: f64,
    /// Upper limit t_max \[N\].
    pub max: f64,
}

/// Everything the physics of the robot needs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RobotParameters {
    /// Cable attach points.
    pub geometry: Geometry,
    /// Platform without payload (Table 2, chi_PNL).
    pub platform: InertialParameters,
    /// Platform with its payload (Table 2, chi_PL).
    pub platform_with_payload: InertialParameters,
    /// The 8 winches.
    pub winches: WinchParameters,
    /// Tension limits.
    pub tension_limits: TensionLimits,
    /// Gravity acceleration vector in R_b \[m/s^2\] (-9.81 along z).
    pub gravity: Vector3<f64>,
    /// Width of the smooth Coulomb friction sign, in winch speed \[rad/s\]:
    /// sign(q_dot) is replaced by tanh(q_dot / friction_speed). See docs/model.md.
    pub friction_speed: f64,
    /// How the plant models the cables, and their elasticity.
    pub cables: CableParameters,
}

/// How the plant models the cables (its `cable_model` parameter).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum CableModel {
    /// Rigid massless cables: the winch angles follow the pose, q = l / r
    /// (the paper's model; `cable_model` = 0).
    Rigid,
    /// Axial Kelvin-Voigt springs: the winch angles are states of their own,
    /// r q = L0 the unstretched length out of the drum (`cable_model` = 1).
    Elastic,
    /// Sagging cables: the elastic cables' winches, each cable a quasi-static
    /// elastic catenary with its own weight (`cable_model` = 2;
    /// `dynamics::catenary_3d`).
    Sagging,
}

/// The cables' model and their axial elasticity (read by
/// [`CableModel::Elastic`] only), one entry per cable.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CableParameters {
    /// The cable model.
    pub model: CableModel,
    /// Axial stiffness EA \[N\]: tension per unit strain.
    pub stiffness: CableVector,
    /// Kelvin-Voigt damping \[N s\]: tension per unit strain rate.
    pub damping: CableVector,
    /// Mass per unit unstretched length \[kg/m\] (read by
    /// [`CableModel::Sagging`] only).
    pub linear_mass: CableVector,
}

/// Cross-section of the cables \[m^2\] in CASPR's CoGiRo model.
pub const CABLE_SECTION: f64 = 8.2051e-6;

/// Young's modulus \[Pa\] of the default cables: inside the 17 to 120 GPa
/// of CASPR's CoGiRo model, towards its stiff end (docs/model.md, section 11).
pub const CABLE_YOUNG_MODULUS: f64 = 100e9;

/// Retardation time \[s\] of the default cables' Kelvin-Voigt damping,
/// cable_damping / EA: a few percent of critical damping on the platform's
/// cable modes (docs/model.md, section 11).
pub const CABLE_RETARDATION_TIME: f64 = 2e-3;

/// Density \[kg/m^3\] of the default cables: steel, the material whose
/// Young's modulus [`CABLE_YOUNG_MODULUS`] is (docs/model.md, section 12).
pub const CABLE_DENSITY: f64 = 7850.0;

/// The default cables: rigid (the paper's model), with the elasticity of a
/// CoGiRo-like rope ready for `cable_model` = 1.
pub fn cogiro_cables() -> CableParameters {
    let stiffness = CABLE_SECTION * CABLE_YOUNG_MODULUS;
    CableParameters {
        model: CableModel::Rigid,
        stiffness: CableVector::repeat(stiffness),
        damping: CableVector::repeat(stiffness * CABLE_RETARDATION_TIME),
        linear_mass: CableVector::repeat(CABLE_SECTION * CABLE_DENSITY),
    }
}

/// The plant FMU's `cable_model` numbers: 0 = rigid, 1 = elastic, 2 = sagging; `None`
/// for any other number.
pub fn cable_model_from_code(code: i32) -> Option<CableModel> {
    match code {
        0 => Some(CableModel::Rigid),
        1 => Some(CableModel::Elastic),
        2 => Some(CableModel::Sagging),
        _ => None,
    }
}

/// The number of `model` in the plant FMU's `cable_model` parameter (the
/// inverse of [`cable_model_from_code`]).
pub fn cable_model_code(model: CableModel) -> i32 {
    match model {
        CableModel::Rigid => 0,
        CableModel::Elastic => 1,
        CableModel::Sagging => 2,
    }
}

/// Gains of the adaptive non-singular terminal sliding mode controller (Table 6).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ControllerGains {
    /// beta > 0 of the sliding surface (36) \[s^gamma / m^(gamma-1), per DOF unit\].
    pub beta: f64,
    /// gamma in (1, 2) of the sliding surface (36).
    pub gamma: f64,
    /// rho in (0, 1) of the reaching law (51).
    pub rho: f64,
    /// K1 = diag(k1) of the reaching law \[N/m or N m/rad\].
    pub k1: Vector6<f64>,
    /// K2 = diag(k2) of the reaching law \[N/m^rho or N m/rad^rho\].
    pub k2: Vector6<f64>,
    /// Adaptation gains Lambda = diag(lambda), in the order of chi.
    pub lambda: ParameterVector,
}

/// Trajectory specification (Tables 4 and 5).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrajectorySpec {
    /// Poses x_0 .. x_11 \[m, rad\] visited in order, at rest at each one.
    pub poses: Vec<Vector6<f64>>,
    /// Maximum velocity per DOF, K_v \[m/s, rad/s\].
    pub max_velocity: Vector6<f64>,
    /// Maximum acceleration per DOF, K_a \[m/s^2, rad/s^2\].
    pub max_acceleration: Vector6<f64>,
}

/// Table 1 (base points A_i, platform points B_i).
pub fn cogiro_geometry() -> Geometry {
    let a = |x, y, z| Vector3::new(x, y, z);
    Geometry {
        base_points: [
            a(-7.5, -5.5, 6.0),
            a(-7.5, -5.5, 6.0),
            a(-7.5, 5.5, 6.0),
            a(-7.5, 5.5, 6.0),
            a(7.5, 5.5, 6.0),
            a(7.5, 5.5, 6.0),
            a(7.5, -5.5, 6.0),
            a(7.5, -5.5, 6.0),
        ],
        platform_points: [
            a(0.5, -0.5, 0.0),
            a(-0.5, 0.5, 1.0),
            a(-0.5, -0.5, 0.0),
            a(0.5, 0.5, 1.0),
            a(-0.5, 0.5, 0.0),
            a(0.5, -0.5, 1.0),
            a(0.5, 0.5, 0.0),
            a(-0.5, -0.5, 1.0),
        ],
    }
}

/// Table 2, first row: the platform without payload (chi_PNL).
pub fn cogiro_platform() -> InertialParameters {
    InertialParameters::from_table2([62.0, 60.0, 22.0, -0.32, -0.02, 4.50, 0.0, -7.50, 0.0, 79.0])
}

/// Table 2, second row: the platform with its payload (chi_PL).
pub fn cogiro_platform_with_payload() -> InertialParameters {
    InertialParameters::from_table2([
        132.0, 135.0, 45.0, 0.0, -3.0, -2.0, -28.0, -7.50, 0.0, 200.0,
    ])
}

/// Table 3, the same for each of the 8 winches.
pub fn cogiro_winches() -> WinchParameters {
    WinchParameters {
        inertia: CableVector::repeat(0.0311),
        viscous: CableVector::repeat(0.0200),
        coulomb: CableVector::repeat(3.0000),
        ratio: CableVector::repeat(0.0225),
    }
}

/// Default width of the smooth Coulomb sign \[rad/s\] (about 1.1 mm/s of cable).
pub const DEFAULT_FRICTION_SPEED: f64 = 0.05;

/// The plant's parameters: Tables 1-3, t in \[0, 5000\] N, g = 9.81 m/s^2 along -z.
pub fn cogiro_robot() -> RobotParameters {
    RobotParameters {
        geometry: cogiro_geometry(),
        platform: cogiro_platform(),
        platform_with_payload: cogiro_platform_with_payload(),
        winches: cogiro_winches(),
        tension_limits: TensionLimits {
            min: 0.0,
            max: 5000.0,
        },
        gravity: Vector3::new(0.0, 0.0, -9.81),
        friction_speed: DEFAULT_FRICTION_SPEED,
        cables: cogiro_cables(),
    }
}

/// Adaptation gain of the mass M, which Table 6 does not give.
///
/// Chosen equal to the first-moment gains Lambda_MS = 200: M enters the
/// regressor through the same accelerations (gravity included) as MS does
/// through lever arms of about 1 m, so equal gains give comparable rates.
pub const LAMBDA_MASS: f64 = 200.0;

/// Table 6 exactly as printed, plus [`LAMBDA_MASS`] for the mass.
pub fn cogiro_paper_gains() -> ControllerGains {
    let mut lambda = ParameterVector::zeros();
    lambda.fixed_rows_mut::<6>(0).fill(1000.0); // Lambda_Ip
    lambda.fixed_rows_mut::<3>(6).fill(200.0); // Lambda_MS
    lambda[9] = LAMBDA_MASS;
    lambda.fixed_rows_mut::<CABLES>(10).fill(0.10); // Lambda_Ia
    lambda.fixed_rows_mut::<CABLES>(18).fill(0.01); // Lambda_Fv
    lambda.fixed_rows_mut::<CABLES>(26).fill(0.10); // Lambda_Fc
    ControllerGains {
        beta: 1.0,
        gamma: 1.5,
        rho: 0.33,
        k1: Vector6::new(70.0, 70.0, 105.0, 105.0, 105.0, 70.0),
        k2: Vector6::new(25.0, 25.0, 37.5, 25.0, 25.0, 30.0),
        lambda,
    }
}

/// Table 4 (angles converted from degrees) and Table 5.
pub fn cogiro_trajectory() -> TrajectorySpec {
    let p = |x, y, z, phi_deg: f64, theta_deg: f64, psi_deg: f64| {
        Vector6::new(
            x,
            y,
            z,
            phi_deg.to_radians(),
            theta_deg.to_radians(),
            psi_deg.to_radians(),
        )
    };
    TrajectorySpec {
        poses: vec![
            p(0.000, 0.000, 1.296, 0.0, 0.0, 0.0),
            p(0.000, 0.000, 2.296, 0.0, 0.0, 0.0),
            p(-3.850, 1.200, 2.296, 0.0, 0.0, -45.840),
            p(-3.850, 1.200, 1.307, 0.0, 0.0, -45.840),
            p(-3.000, 2.000, 1.307, 0.0, 0.0, -45.840),
            p(-3.000, 2.000, 1.796, 0.0, 0.0, -45.840),
            p(4.000, -1.000, 1.796, 0.0, 0.0, 11.460),
            p(4.000, -1.000, 1.307, 0.0, 0.0, 11.460),
            p(4.300, -2.000, 1.307, 0.0, 0.0, 11.460),
            p(4.300, -2.000, 2.296, 0.0, 0.0, 11.460),
            p(0.000, 0.000, 2.296, 0.0, 0.0, 0.0),
            p(0.000, 0.000, 1.296, 0.0, 0.0, 0.0),
        ],
        // Table 5 prints 1.5708 rad/s, not pi/2: keep the printed value.
        #[allow(clippy::approx_constant)]
        max_velocity: Vector6::new(1.0, 1.0, 1.0, 1.5708, 1.5708, 1.5708),
        max_acceleration: Vector6::new(0.1, 0.1, 0.1, 0.1571, 0.1571, 0.1571),
    }
}

/// Default error tolerances of the plant's integrator, relative and absolute
/// \[m, rad, m/s, rad/s\]. Chosen for the default solver: 1 um (or 1 urad,
/// 1 um/s) per step on the estimate of the embedded second-order solution
/// lets Kutta 3(2) take the 1 ms communication step whole, and the
/// third-order solution it keeps stays within a few um of a Dormand-Prince
/// reference at 1e-10 over Case B, where the closed loop is sensitive to
/// round-off (docs/model.md, section 5).
pub const DEFAULT_TOLERANCE: Tolerance = Tolerance {
    relative: 1e-6,
    absolute: 1e-6,
};

/// Default integrator of the plant: Kutta's third-order method with error control.
pub const DEFAULT_SOLVER: Solver = Solver::Kutta32;

/// Default largest substep \[s\] of the fixed-step solver
/// ([`Solver::Kutta3`]), when it is chosen.
pub const DEFAULT_MAX_STEP: f64 = 1e-3;

/// Fraction of the true no-load parameters the controller's estimate starts
/// from: the paper's 20 % parametric error.
pub const ESTIMATE_START_FACTOR: f64 = 0.8;

/// The plant FMU's `solver` numbers: 1 = Dormand-Prince 5(4), 2 = Kutta's
/// third order in fixed substeps of at most `max_step` \[s\], 3 = Kutta 3(2);
/// `None` for any other number.
pub fn solver_from_code(code: i32, max_step: f64) -> Option<Solver> {
    match code {
        1 => Some(Solver::DormandPrince),
        2 => Some(Solver::Kutta3 { max_step }),
        3 => Some(Solver::Kutta32),
        _ => None,
    }
}

/// The number of `solver` in the plant FMU's `solver` parameter (the inverse
/// of [`solver_from_code`]).
pub fn solver_code(solver: Solver) -> i32 {
    match solver {
        Solver::DormandPrince => 1,
        Solver::Kutta3 { .. } => 2,
        Solver::Kutta32 => 3,
    }
}

/// The paper's Case B schedule: the payload is attached when the trajectory
/// reaches x3 and released when it reaches x6.
pub fn cogiro_payload_schedule() -> PayloadSchedule {
    let trajectory = Trajectory::new(&cogiro_trajectory()).expect("the preset trajectory is valid");
    PayloadSchedule {
        enabled: true,
        attach_time: trajectory.arrival_time(3),
        release_time: trajectory.arrival_time(6),
    }
}

/// Every default of the plant: Tables 1-3, Case B's payload schedule, at
/// rest at x0, the default integrator and tolerance.
pub fn plant_config() -> PlantConfig {
    PlantConfig {
        robot: cogiro_robot(),
        payload: cogiro_payload_schedule(),
        pose_start: cogiro_trajectory().poses[0],
        velocity_start: Vector6::zeros(),
        tolerance: DEFAULT_TOLERANCE,
        solver: DEFAULT_SOLVER,
    }
}

/// The computed-torque PID gains (law 1), tuned on Case B as
/// docs/controllers.md describes (presets/computed-torque.txt).
pub fn cogiro_computed_torque_gains() -> ComputedTorqueGains {
    ComputedTorqueGains {
        kp: Vector6::repeat(2700.0),
        ki: Vector6::repeat(27000.0),
        kd: Vector6::repeat(90.0),
    }
}

/// The sliding-mode gains (law 2), tuned on Case B as docs/controllers.md
/// describes (presets/sliding-mode.txt).
pub fn cogiro_sliding_mode_gains() -> SlidingModeGains {
    SlidingModeGains {
        lambda: Vector6::repeat(30.0),
        gain: Vector6::new(2000.0, 2000.0, 3000.0, 3000.0, 3000.0, 2000.0),
        boundary_layer: Vector6::repeat(0.1),
    }
}

/// Every default of the controller: the robot model of Tables 1 and 3,
/// the adaptive NTSM with Table 6's gains (and the baselines' gains), the
/// estimate at [`ESTIMATE_START_FACTOR`] times the true no-load parameters,
/// the trajectory of Tables 4 and 5, fed back the pose inputs (no encoders).
pub fn controller_config() -> ControllerConfig {
    let model = cogiro_robot();
    ControllerConfig {
        chi_hat_start: parameter_vector(&model.platform, &model.winches) * ESTIMATE_START_FACTOR,
        model,
        gains: cogiro_paper_gains(),
        trajectory: cogiro_trajectory(),
        feedback: FeedbackConfig {
            code: feedback_code(FeedbackSource::Pose),
            stretch_compensation: false,
            // Its model of EA for the stretch compensation: the plant's default rope.
            stiffness: cogiro_cables().stiffness,
        },
        law: LawConfig {
            code: law_code(Law::AdaptiveNtsm),
            computed_torque: cogiro_computed_torque_gains(),
            sliding_mode: cogiro_sliding_mode_gains(),
        },
    }
}

/// The sensors' defaults: every effect off (the measurement is the truth,
/// bit for bit), seed 0.
pub fn sensor_config() -> crate::sensors::SensorConfig {
    crate::sensors::SensorConfig::default()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solver_codes_are_inverse() {
        for code in 1..=3 {
            let solver = solver_from_code(code, DEFAULT_MAX_STEP).unwrap();
            assert_eq!(solver_code(solver), code);
        }
        assert_eq!(solver_from_code(0, 1e-3), None);
        assert_eq!(solver_from_code(4, 1e-3), None);
        assert_eq!(solver_code(DEFAULT_SOLVER), 3);
    }

    #[test]
    fn cable_model_codes_are_inverse() {
        for code in 0..=2 {
            let model = cable_model_from_code(code).unwrap();
            assert_eq!(cable_model_code(model), code);
        }
        assert_eq!(cable_model_from_code(-1), None);
        assert_eq!(cable_model_from_code(3), None);
        assert_eq!(cogiro_cables().model, CableModel::Rigid);
    }

    /// The schedule is the paper's: the platform is at rest at x3 when the
    /// payload comes and at x6 when it goes.
    #[test]
    fn the_payload_comes_at_x3_and_goes_at_x6() {
        let spec = cogiro_trajectory();
        let trajectory = Trajectory::new(&spec).unwrap();
        let payload = cogiro_payload_schedule();
        for (t, pose) in [(payload.attach_time, 3), (payload.release_time, 6)] {
            let sample = trajectory.sample(t);
            assert!((sample.position - spec.poses[pose]).amax() < 1e-12);
            assert!(sample.velocity.amax() < 1e-12);
        }
        assert!(payload.enabled && payload.attach_time < payload.release_time);
    }
}
