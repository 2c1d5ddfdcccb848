//! The plant with elastic cables (`cable_model` = 1): the start, where the
//! cables are pre-stretched to hold the platform, and the integration of
//! \[x; x_dot; q; q_dot\] over one communication step.

use nalgebra::{SVector, Vector6};

use super::{Plant, PlantConfig, PlantError, PlantState, WinchStateVector, MIN_ORIENTATION_MARGIN};
use crate::dynamics::{
    elastic_dynamics, ElasticDynamics, ForwardModel, Inputs, PlatformState, WinchState,
};
use crate::kinematics::CableState;
use crate::ode::IntegrationError;
use crate::preset::CableVector;
use crate::robot::holding_torques;

/// The integrator's state with elastic cables: \[x; x_dot; q; q_dot\].
type ElasticState = SVector<f64, 28>;

/// \[q; q_dot\] from the winch angles and speeds.
pub(super) fn winch_vector(winches: &WinchState) -> WinchStateVector {
    let mut y = WinchStateVector::zeros();
    y.fixed_rows_mut::<8>(0).copy_from(&winches.angle);
    y.fixed_rows_mut::<8>(8).copy_from(&winches.speed);
    y
}

/// The winch angles and speeds of \[q; q_dot\].
pub(super) fn winch_state(y: &WinchStateVector) -> WinchState {
    WinchState {
        angle: y.fixed_rows::<8>(0).into_owned(),
        speed: y.fixed_rows::<8>(8).into_owned(),
    }
}

/// The winch state at the start: each cable stretched by the tension that
/// holds the platform at `pose_start` (the tension distribution of
/// [`holding_torques`], whose torques r t are the plant FMU's start torques),
/// L0 = l / (1 + t / EA), and paid out at the rate that keeps its strain
/// constant, L0_dot = l_dot / (1 + e). With the holding torques and
/// `velocity_start` = 0 the start is an equilibrium: r t = Gamma at the
/// winches, W t balances gravity at the platform.
pub(super) fn start_winch_state(config: &PlantConfig) -> WinchStateVector {
    let robot = &config.robot;
    let platform = if config.payload.enabled
        && 0.0 >= config.payload.attach_time
        && 0.0 < config.payload.release_time
    {
        &robot.platform_with_payload
    } else {
        &robot.platform
    };
    let (_, solution) = holding_torques(robot, platform, &config.pose_start);
    let cables = CableState::new(&robot.geometry, &config.pose_start);
    let speeds = cables.cable_speeds(&config.velocity_start);
    let r = &robot.winches.ratio;
    let mut winches = WinchState {
        angle: CableVector::zeros(),
        speed: CableVector::zeros(),
    };
    for i in 0..r.len() {
        let strain = solution.tensions[i].max(0.0) / robot.cables.stiffness[i];
        winches.angle[i] = cables.lengths[i] / (1.0 + strain) / r[i];
        winches.speed[i] = speeds[i] / (1.0 + strain) / r[i];
    }
    winch_vector(&winches)
}

impl Plant {
    /// The elastic dynamics at the current time and state for these inputs.
    pub(super) fn elastic_now(
        &self,
        torque: &CableVector,
        disturbance: &Vector6<f64>,
    ) -> Result<ElasticDynamics, PlantError> {
        let model = ForwardModel {
            robot: &self.config.robot,
            factors: self.factors(),
            platform: self.platform_at(self.time),
        };
        let cables = CableState::from_prepared(self.geometry(), &self.pose());
        let velocity = self.velocity();
        Ok(elastic_dynamics(
            &model,
            &PlatformState::new(&cables, &velocity),
            &winch_state(&self.winch_state),
            &Inputs {
                torque,
                disturbance,
            },
        )?)
    }

    /// [`Plant::step`] with elastic cables.
    pub(super) fn step_elastic(
        &mut self,
        torque: &CableVector,
        disturbance: &Vector6<f64>,
        h: f64,
    ) -> Result<(), PlantError> {
        let t_end = self.time + h;
        let mut t = self.time;
        let mut y = ElasticState::zeros();
        y.fixed_rows_mut::<12>(0).copy_from(&self.state);
        y.fixed_rows_mut::<16>(12).copy_from(&self.winch_state);
        let mut integrator = self.integrator();
        for cut in self.segment_ends(t_end) {
            if cut <= t {
                continue;
            }
            let platform = *self.platform_at(0.5 * (t + cut));
            let robot = &self.config.robot;
            let geometry = self.geometry_memo.geometry(robot);
            let factors = self.factors_memo.factors(robot);
            let model = ForwardModel {
                robot,
                factors,
                platform: &platform,
            };
            let inputs = Inputs {
                torque,
                disturbance,
            };
            let rhs = |_t: f64, y: &ElasticState| -> Result<ElasticState, PlantError> {
                let pose = y.fixed_rows::<6>(0).into_owned();
                let velocity = y.fixed_rows::<6>(6).into_owned();
                let cables = CableState::from_prepared(geometry, &pose);
                if cables.trig.ct.abs() < MIN_ORIENTATION_MARGIN {
                    return Err(PlantError::NearSingularOrientation { theta: pose[4] });
                }
                let winches = winch_state(&y.fixed_rows::<16>(12).into_owned());
                let d = elastic_dynamics(
                    &model,
                    &PlatformState::new(&cables, &velocity),
                    &winches,
                    &inputs,
                )?;
                let mut dy = ElasticState::zeros();
                dy.fixed_rows_mut::<6>(0).copy_from(&velocity);
                dy.fixed_rows_mut::<6>(6).copy_from(&d.acceleration);
                dy.fixed_rows_mut::<8>(12).copy_from(&winches.speed);
                dy.fixed_rows_mut::<8>(20).copy_from(&d.winch_acceleration);
                Ok(dy)
            };
            y = integrator
                .integrate(rhs, t, cut, &y, None)
                .map_err(|e| match e {
                    IntegrationError::RightHandSide { source, .. } => source,
                    other => PlantError::Integration(other.to_string()),
                })?;
            t = cut;
        }
        let state: PlantState = y.fixed_rows::<12>(0).into_owned();
        self.set_state(state);
        self.winch_state = y.fixed_rows::<16>(12).into_owned();
        self.time = t_end;
        self.step_hint = integrator.step_hint;
        self.stats = integrator.statistics;
        Ok(())
    }
}
