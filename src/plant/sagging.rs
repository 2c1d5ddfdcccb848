//! The plant with sagging cables (`cable_model` = 2): the start, where the
//! unstretched lengths are set so that the catenaries hold the platform at
//! `pose_start`, and the dynamics now (the step is `step`'s).

use nalgebra::{SMatrix, Vector6};

use super::elastic::{start_winch_state, winch_state, winch_vector};
use super::{Plant, PlantConfig, PlantError, WinchStateVector};
use crate::dynamics::{
    platform_force, sagging_dynamics, sagging_forces, CatenaryGuesses, ForwardModel, Inputs,
    PlatformState, SaggingDynamics,
};
use crate::kinematics::{CableState, PreparedGeometry};
use crate::preset::{CableVector, CABLES};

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

/// How well the start balances the platform \[N, N m\]: to 1e-9 of its
/// weight `weight` \[N\] (at least 1 N), or to what the catenaries resolve
/// when that is coarser: a span residual the Newton solve leaves (up to
/// CATENARY_TOLERANCE x max(L0, 1 m) in metres) is a force error of EA / L0
/// per metre, so the largest EA_i x CATENARY_TOLERANCE x max(L0_i, 1) /
/// L0_i. With the default rope the first bound holds; with a rope ten
/// times stiffer the second (the first was then out of reach and the start
/// failed).
fn start_tolerance(weight: f64, stiffness: &CableVector, l0: &CableVector) -> f64 {
    let resolution = (0..CABLES)
        .map(|i| stiffness[i] * crate::dynamics::CATENARY_TOLERANCE * l0[i].max(1.0) / l0[i])
        .fold(0.0, f64::max);
    (1e-9 * weight.max(1.0)).max(resolution)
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
            None,
        )?;
        Ok::<_, PlantError>((
            crate::dynamics::generalised_force(&cables, &f.wrench) - weight,
            f,
        ))
    };
    let tolerance = start_tolerance(weight.norm(), &robot.cables.stiffness, &l0);
    for _ in 0..START_ITERATIONS {
        let (res, forces) = residual(&l0, &mut guesses)?;
        if res.norm() <= tolerance {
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
    /// (warm-started from the stored solutions, which it does not change),
    /// and the catenaries' solutions there.
    pub(super) fn sagging_now(
        &self,
        torque: &CableVector,
        disturbance: &Vector6<f64>,
    ) -> Result<(SaggingDynamics, CatenaryGuesses), PlantError> {
        let model = ForwardModel {
            robot: &self.config.robot,
            factors: self.factors(),
            platform: self.platform_at(self.time),
        };
        // The cables of the kinematic outputs (the same J and J x_dot).
        let kinematics = self.kinematics();
        let mut guesses = self.catenary_guesses;
        let d = sagging_dynamics(
            &model,
            self.geometry(),
            &kinematics.outputs.pose,
            &kinematics.platform_state(),
            &winch_state(&self.winch_state),
            &Inputs {
                torque,
                disturbance,
            },
            &mut guesses,
        )?;
        Ok((d, guesses))
    }

    /// The sagging cables' mid-span sags at the current state \[m\].
    fn sagging_sags_now(&self) -> Result<CableVector, PlantError> {
        let kinematics = self.kinematics();
        let w = winch_state(&self.winch_state);
        let r = &self.config.robot.winches.ratio;
        let mut sags = CableVector::zeros();
        sagging_forces(
            &self.config.robot,
            self.geometry(),
            &kinematics.outputs.pose.fixed_rows::<3>(0).into_owned(),
            &kinematics.platform_state(),
            &w.angle.component_mul(r),
            &w.speed.component_mul(r),
            &mut self.catenary_guesses.clone(),
            Some(&mut sags),
        )?;
        Ok(sags)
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
        self.sagging_sags_now()
            .unwrap_or_else(|_| CableVector::zeros())
    }
}
