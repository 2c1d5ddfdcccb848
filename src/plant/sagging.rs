//! The plant with sagging cables (`cable_model` = 2): the start, where the
//! unstretched lengths are set so that the catenaries hold the platform at
//! `pose_start`, and the integration of \[x; x_dot; q; q_dot\] over one step.

use nalgebra::{SMatrix, SVector, Vector6};

use super::elastic::{start_winch_state, winch_state, winch_vector};
use super::{Plant, PlantConfig, PlantError, PlantState, WinchStateVector, MIN_ORIENTATION_MARGIN};
use crate::dynamics::{
    platform_force, sagging_dynamics, sagging_forces, CatenaryGuesses, ForwardModel, Inputs,
    PlatformState, SaggingDynamics,
};
use crate::kinematics::{CableState, PreparedGeometry};
use crate::ode::IntegrationError;
use crate::preset::{CableVector, CABLES};

/// The integrator's state with sagging cables: \[x; x_dot; q; q_dot\].
type SaggingState = SVector<f64, 28>;

/// Newton iterations of the start equilibrium before it gives up.
const START_ITERATIONS: usize = 20;

/// The start with sagging cables.
pub(super) struct SaggingStart {
    /// \[q; q_dot\].
    pub winches: WinchStateVector,
    /// The catenaries' end forces at the start.
    pub guesses: CatenaryGuesses,
    /// The motor torques r t_A that hold the platform there \[N m\].
    pub torques: CableVector,
}

/// The start: from the elastic model's pre-stretch (the rigid holding
/// tensions along the chords), Newton's method with minimum-norm steps in
/// the eight unstretched lengths L0 until the catenaries' wrench balances
/// the platform's weight at `pose_start` to 1e-9 of it; the winches at
/// r q = L0 with the elastic model's speeds; the torques r t_A (t_A the
/// tension at the exit point) hold the winches.
pub(super) fn start(config: &PlantConfig) -> Result<SaggingStart, PlantError> {
    let robot = &config.robot;
    let platform = if config.payload.enabled
        && 0.0 >= config.payload.attach_time
        && 0.0 < config.payload.release_time
    {
        &robot.platform_with_payload
    } else {
        &robot.platform
    };
    let geometry = PreparedGeometry::from(&robot.geometry);
    let pose = config.pose_start;
    let cables = CableState::from_prepared(&geometry, &pose);
    let zero = Vector6::zeros();
    let weight = platform_force(platform, &cables, &zero, &zero, &robot.gravity);
    let at_rest = PlatformState::new(&cables, &zero);
    let position = pose.fixed_rows::<3>(0).into_owned();
    let winches = winch_state(&start_winch_state(config));
    let r = &robot.winches.ratio;
    let mut l0 = winches.angle.component_mul(r);
    let mut guesses: CatenaryGuesses = [None; CABLES];
    let residual = |l0: &CableVector, guesses: &mut CatenaryGuesses| {
        let f = sagging_forces(
            robot,
            &geometry,
            &position,
            &at_rest,
            l0,
            &CableVector::zeros(),
            guesses,
        )?;
        Ok::<_, PlantError>((
            crate::dynamics::generalised_force(&cables, &f.wrench) - weight,
            f,
        ))
    };
    let scale = weight.norm().max(1.0);
    for _ in 0..START_ITERATIONS {
        let (res, forces) = residual(&l0, &mut guesses)?;
        if res.norm() <= 1e-9 * scale {
            return Ok(SaggingStart {
                winches: winch_vector(&crate::dynamics::WinchState {
                    angle: l0.component_div(r),
                    speed: winches.speed,
                }),
                guesses,
                torques: r.component_mul(&forces.exit_tensions),
            });
        }
        // d residual / d L0 by central differences (1 um), each column from
        // the current solutions as warm starts.
        let mut g = SMatrix::<f64, 6, CABLES>::zeros();
        for i in 0..CABLES {
            let step = 1e-6;
            let mut plus = l0;
            plus[i] += step;
            let mut minus = l0;
            minus[i] -= step;
            let (rp, _) = residual(&plus, &mut guesses.clone())?;
            let (rm, _) = residual(&minus, &mut guesses.clone())?;
            g.set_column(i, &((rp - rm) / (2.0 * step)));
        }
        let normal = (g * g.transpose())
            .cholesky()
            .ok_or(PlantError::SaggingStart {
                residual: res.norm(),
            })?;
        l0 -= g.transpose() * normal.solve(&res);
    }
    let (res, _) = residual(&l0, &mut guesses)?;
    Err(PlantError::SaggingStart {
        residual: res.norm(),
    })
}

impl Plant {
    /// The motor torques \[N m\] that hold the platform at `pose_start`: the
    /// rigid holding torques (`robot::holding_torques`, the plant FMU's start
    /// torques) for rigid and elastic cables; with sagging cables r t_A, the
    /// tensions at the exit points of the start's catenaries, which differ
    /// from those by the cables' weight.
    pub fn start_torques(&self) -> Result<CableVector, PlantError> {
        match self.config.robot.cables.model {
            crate::preset::CableModel::Sagging => Ok(start(&self.config)?.torques),
            _ => {
                let c = &self.config;
                let platform = if c.payload.enabled
                    && 0.0 >= c.payload.attach_time
                    && 0.0 < c.payload.release_time
                {
                    &c.robot.platform_with_payload
                } else {
                    &c.robot.platform
                };
                Ok(crate::robot::holding_torques(&c.robot, platform, &c.pose_start).0)
            }
        }
    }

    /// The sagging dynamics at the current time and state for these inputs
    /// (warm-started from the stored solutions, which it does not change).
    pub(super) fn sagging_now(
        &self,
        torque: &CableVector,
        disturbance: &Vector6<f64>,
    ) -> Result<SaggingDynamics, PlantError> {
        let model = ForwardModel {
            robot: &self.config.robot,
            factors: self.factors(),
            platform: self.platform_at(self.time),
        };
        let pose = self.pose();
        let cables = CableState::from_prepared(self.geometry(), &pose);
        let velocity = self.velocity();
        Ok(sagging_dynamics(
            &model,
            self.geometry(),
            &pose,
            &PlatformState::new(&cables, &velocity),
            &winch_state(&self.winch_state),
            &Inputs {
                torque,
                disturbance,
            },
            &mut self.catenary_guesses.clone(),
        )?)
    }

    /// [`Plant::step`] with sagging cables.
    pub(super) fn step_sagging(
        &mut self,
        torque: &CableVector,
        disturbance: &Vector6<f64>,
        h: f64,
    ) -> Result<(), PlantError> {
        let t_end = self.time + h;
        let mut t = self.time;
        let mut y = SaggingState::zeros();
        y.fixed_rows_mut::<12>(0).copy_from(&self.state);
        y.fixed_rows_mut::<16>(12).copy_from(&self.winch_state);
        let mut integrator = self.integrator();
        let mut guesses = self.catenary_guesses;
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
            // Each stage warm-starts from the last solve, wherever it was.
            let rhs = |_t: f64, y: &SaggingState| -> Result<SaggingState, PlantError> {
                let pose = y.fixed_rows::<6>(0).into_owned();
                let velocity = y.fixed_rows::<6>(6).into_owned();
                let cables = CableState::from_prepared(geometry, &pose);
                if cables.trig.ct.abs() < MIN_ORIENTATION_MARGIN {
                    return Err(PlantError::NearSingularOrientation { theta: pose[4] });
                }
                let winches = winch_state(&y.fixed_rows::<16>(12).into_owned());
                let d = sagging_dynamics(
                    &model,
                    geometry,
                    &pose,
                    &PlatformState::new(&cables, &velocity),
                    &winches,
                    &inputs,
                    &mut guesses,
                )?;
                let mut dy = SaggingState::zeros();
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
        // The last stage's solutions: the next step's warm start.
        self.catenary_guesses = guesses;
        self.time = t_end;
        self.step_hint = integrator.step_hint;
        self.stats = integrator.statistics;
        Ok(())
    }

    /// The sagging cables' forces at the current state, and the solutions.
    pub(super) fn sagging_forces_now(
        &self,
    ) -> Result<(crate::dynamics::SaggingForces, CatenaryGuesses), PlantError> {
        let pose = self.pose();
        let cables = CableState::from_prepared(self.geometry(), &pose);
        let velocity = self.velocity();
        let w = winch_state(&self.winch_state);
        let r = &self.config.robot.winches.ratio;
        let mut guesses = self.catenary_guesses;
        let f = sagging_forces(
            &self.config.robot,
            self.geometry(),
            &pose.fixed_rows::<3>(0).into_owned(),
            &PlatformState::new(&cables, &velocity),
            &w.angle.component_mul(r),
            &w.speed.component_mul(r),
            &mut guesses,
        )?;
        Ok((f, guesses))
    }
}

impl Plant {
    /// The cables' mid-span sag below their chords \[m\] (`cable_sag`): zero
    /// unless the cables sag (`cable_model` = 2), and zero for a cable whose
    /// catenary fails to solve (the step that led there reports the fault).
    pub fn cable_sags(&self) -> CableVector {
        if self.config.robot.cables.model != crate::preset::CableModel::Sagging {
            return CableVector::zeros();
        }
        self.sagging_forces_now()
            .map(|(f, _)| f.sags)
            .unwrap_or_else(|_| CableVector::zeros())
    }
}
