//! What the plant shows at one instant: the outputs the state alone
//! determines, and those that also depend on the inputs.

use nalgebra::{SVector, Vector6};

use super::elastic::winch_state;
use super::memo::{Evaluated, Kinematics};
use super::step::cable_model_derivative;
use super::{state_derivative, Plant, PlantError};
use crate::dynamics::{forward_dynamics, CatenaryGuesses, ForwardModel, Inputs, WinchFactors};
use crate::kinematics::{winch_angles, CableState, PreparedGeometry};
use crate::preset::{CableModel, CableVector};

/// What the plant shows the outside world at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantOutputs {
    /// Pose, rates, cable and winch positions and speeds: what the state
    /// alone determines.
    pub kinematic: KinematicOutputs,
    /// x_ddot \[m/s^2, rad/s^2\].
    pub acceleration: Vector6<f64>,
    /// Cable tensions t \[N\].
    pub tensions: CableVector,
    /// Number of slack cables: whose rigid-cable tension is negative (they
    /// would go slack), or with elastic cables whose spring would push (they
    /// carry nothing).
    pub slack_cables: u32,
}

/// The part of [`PlantOutputs`] that depends on the inputs, see
/// [`Plant::feedthrough_outputs`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FeedthroughOutputs {
    /// x_ddot \[m/s^2, rad/s^2\].
    pub acceleration: Vector6<f64>,
    /// Cable tensions t \[N\].
    pub tensions: CableVector,
    /// Number of cables whose rigid-cable tension is negative (they would go slack).
    pub slack_cables: u32,
}

/// The part of [`PlantOutputs`] that the state alone determines (no input).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KinematicOutputs {
    /// x \[m, rad\].
    pub pose: Vector6<f64>,
    /// x_dot \[m/s, rad/s\].
    pub velocity: Vector6<f64>,
    /// Cable lengths L \[m\].
    pub cable_lengths: CableVector,
    /// Cable speeds L_dot \[m/s\].
    pub cable_speeds: CableVector,
    /// Winch angles q \[rad\]: L / r with rigid cables, the winches' own
    /// state with elastic cables.
    pub winch_angles: CableVector,
    /// Winch speeds q_dot \[rad/s\].
    pub winch_speeds: CableVector,
    /// Unstretched cable lengths L0 = r q \[m\] (L with rigid cables).
    pub unstretched_lengths: CableVector,
    /// Cable stretch L - L0 \[m\] (0 with rigid cables; negative: slack).
    pub cable_stretches: CableVector,
}

impl Plant {
    /// Outputs at the current time for the inputs `torque` \[N m\] and `disturbance` \[N, N m\].
    pub fn outputs(
        &self,
        torque: &CableVector,
        disturbance: &Vector6<f64>,
    ) -> Result<PlantOutputs, PlantError> {
        let FeedthroughOutputs {
            acceleration,
            tensions,
            slack_cables,
        } = self.feedthrough_outputs(torque, disturbance)?;
        Ok(PlantOutputs {
            kinematic: *self.kinematic_outputs(),
            acceleration,
            tensions,
            slack_cables,
        })
    }

    /// The outputs that depend on the inputs: the same values as the
    /// corresponding fields of [`Plant::outputs`], without copying the
    /// [`Plant::kinematic_outputs`] (an FMU writes those from the reference).
    pub fn feedthrough_outputs(
        &self,
        torque: &CableVector,
        disturbance: &Vector6<f64>,
    ) -> Result<FeedthroughOutputs, PlantError> {
        if self.config.robot.cables.model == CableModel::Sagging {
            let (d, guesses) = self.sagging_now(torque, disturbance)?;
            self.keep_cable_model_derivative(
                torque,
                disturbance,
                &d.acceleration,
                &d.winch_acceleration,
                guesses,
            );
            return Ok(FeedthroughOutputs {
                acceleration: d.acceleration,
                tensions: d.forces.tensions,
                slack_cables: d.forces.slack_cables,
            });
        }
        if self.config.robot.cables.model == CableModel::Elastic {
            let d = self.elastic_now(torque, disturbance)?;
            self.keep_cable_model_derivative(
                torque,
                disturbance,
                &d.acceleration,
                &d.winch_acceleration,
                [None; 8],
            );
            return Ok(FeedthroughOutputs {
                acceleration: d.acceleration,
                tensions: d.forces.tensions,
                slack_cables: d.forces.slack_cables,
            });
        }
        let kinematics = self.kinematics();
        let kinematic = &kinematics.outputs;
        let platform = self.platform_at(self.time);
        let model = ForwardModel {
            robot: &self.config.robot,
            factors: self.factors(),
            platform,
        };
        // The cable speeds of the kinematic outputs: the same J x_dot.
        let state = kinematics.platform_state();
        let dynamics = forward_dynamics(
            &model,
            &state,
            &Inputs {
                torque,
                disturbance,
            },
        )?;
        let mut derivative = SVector::<f64, 28>::zeros();
        derivative
            .fixed_rows_mut::<12>(0)
            .copy_from(&state_derivative(
                &kinematic.velocity,
                &dynamics.acceleration,
            ));
        self.derivative_memo.keep(Evaluated {
            time: self.time,
            state: self.state,
            winch_state: self.winch_state,
            torque: *torque,
            disturbance: *disturbance,
            platform: *platform,
            derivative,
            guesses: [None; 8],
        });
        Ok(FeedthroughOutputs {
            acceleration: dynamics.acceleration,
            tensions: dynamics.tensions,
            slack_cables: dynamics.tensions.iter().filter(|&&t| t < 0.0).count() as u32,
        })
    }

    /// Keeps d/dt \[x; x_dot; q; q_dot\] of the elastic or sagging model at
    /// the current time and state for these inputs (with the catenaries'
    /// solutions there): the step's first stage when it starts here.
    fn keep_cable_model_derivative(
        &self,
        torque: &CableVector,
        disturbance: &Vector6<f64>,
        acceleration: &Vector6<f64>,
        winch_acceleration: &CableVector,
        guesses: CatenaryGuesses,
    ) {
        let winches = winch_state(&self.winch_state);
        self.derivative_memo.keep(Evaluated {
            time: self.time,
            state: self.state,
            winch_state: self.winch_state,
            torque: *torque,
            disturbance: *disturbance,
            platform: *self.platform_at(self.time),
            derivative: cable_model_derivative(
                &self.velocity(),
                acceleration,
                &winches,
                winch_acceleration,
            ),
            guesses,
        });
    }

    /// The outputs that depend on the state alone, not on the inputs: the
    /// same values as the corresponding fields of [`Plant::outputs`].
    pub fn kinematic_outputs(&self) -> &KinematicOutputs {
        &self.kinematics().outputs
    }

    /// The workspace test of [`crate::robot::outside_workspace`] for the
    /// current pose, from the kinematics the outputs use (no second
    /// rotation): `Some(j)` (0..3, the position coordinate at fault) when a
    /// cable attach point is outside the frame.
    pub fn outside_workspace(&self) -> Option<usize> {
        let Kinematics { cables, outputs } = self.kinematics();
        self.geometry().frame.attach_point_outside(
            &outputs.pose.fixed_rows::<3>(0).into_owned(),
            &cables.lever_arms,
        )
    }

    /// The winch constants inverted.
    pub(super) fn factors(&self) -> &WinchFactors {
        self.factors_memo.factors(&self.config.robot)
    }

    /// The geometry prepared for the per-pose computations.
    pub(super) fn geometry(&self) -> &PreparedGeometry {
        self.geometry_memo.geometry(&self.config.robot)
    }

    /// The kinematics of the current state, computed on first use (the
    /// cables and their speeds every model's derivative there starts from).
    pub(super) fn kinematics(&self) -> &Kinematics {
        self.kinematics_memo.get_or_init(|| {
            let robot = &self.config.robot;
            let pose = self.pose();
            let velocity = self.velocity();
            let cables = CableState::from_prepared(self.geometry(), &pose);
            let cable_speeds = cables.cable_speeds(&velocity);
            let ratio = &robot.winches.ratio;
            let (winch_angles, winch_speeds) = match robot.cables.model {
                CableModel::Rigid => (
                    winch_angles(&cables.lengths, ratio),
                    cable_speeds.component_div(ratio),
                ),
                CableModel::Elastic | CableModel::Sagging => {
                    let w = winch_state(&self.winch_state);
                    (w.angle, w.speed)
                }
            };
            let unstretched_lengths = match robot.cables.model {
                CableModel::Rigid => cables.lengths,
                CableModel::Elastic | CableModel::Sagging => winch_angles.component_mul(ratio),
            };
            let outputs = KinematicOutputs {
                pose,
                velocity,
                cable_lengths: cables.lengths,
                cable_speeds,
                winch_angles,
                winch_speeds,
                cable_stretches: cables.lengths - unstretched_lengths,
                unstretched_lengths,
            };
            Kinematics { cables, outputs }
        })
    }
}
