//! One communication step: the integration of \[x; x_dot\] over it, cut at
//! the payload's attach and release instants.

use nalgebra::Vector6;

use super::{state_derivative, Plant, PlantError, PlantState, MIN_ORIENTATION_MARGIN};
use crate::dynamics::{forward_acceleration, ForwardModel, Inputs, PlatformState};
use crate::kinematics::CableState;
use crate::ode::{IntegrationError, Integrator};
use crate::preset::{CableModel, CableVector};

/// The error for the first input of `torque`, `disturbance` that is not
/// finite (out of line: only a refused step builds the name).
#[cold]
pub(super) fn non_finite_input(torque: &CableVector, disturbance: &Vector6<f64>) -> PlantError {
    let torques = torque.iter().enumerate().map(|(i, &v)| ("torque", i, v));
    let wrench = (disturbance.iter().enumerate()).map(|(i, &v)| ("wrench_disturbance", i, v));
    let (input, i, value) = torques
        .chain(wrench)
        .find(|(_, _, v)| !v.is_finite())
        .expect("an input is not finite");
    PlantError::NonFiniteInput {
        name: format!("{input}[{}]", i + 1),
        value,
    }
}

impl Plant {
    /// A copy of the plant's integrator: a step works on it, so that a
    /// refused step changes nothing.
    pub(super) fn integrator(&self) -> Integrator {
        Integrator {
            solver: self.config.solver,
            tolerance: self.config.tolerance,
            step_hint: self.step_hint,
            statistics: self.stats,
        }
    }

    /// The ends of the pieces of the step from now to `t_end` \[s\]: the
    /// payload's switching instants inside it, in time order, then `t_end`
    /// (attach and release are not NaN: `Plant::new` checks).
    pub(super) fn segment_ends(&self, t_end: f64) -> std::iter::Take<std::array::IntoIter<f64, 3>> {
        let t = self.time;
        let p = &self.config.payload;
        let mut cuts = [t_end; 3];
        let mut n = 0;
        for s in [
            p.attach_time.min(p.release_time),
            p.attach_time.max(p.release_time),
        ] {
            if p.enabled && s > t && s < t_end {
                cuts[n] = s;
                n += 1;
            }
        }
        cuts.into_iter().take(n + 1)
    }

    /// Advances from the current time by `h` \[s\] with the inputs held constant.
    /// On error the plant is left unchanged.
    pub fn step(
        &mut self,
        torque: &CableVector,
        disturbance: &Vector6<f64>,
        h: f64,
    ) -> Result<(), PlantError> {
        if !torque.iter().chain(disturbance).all(|v| v.is_finite()) {
            return Err(non_finite_input(torque, disturbance));
        }
        if self.config.robot.cables.model == CableModel::Elastic {
            return self.step_elastic(torque, disturbance, h);
        }
        if self.config.robot.cables.model == CableModel::Sagging {
            return self.step_sagging(torque, disturbance, h);
        }
        let t_end = self.time + h;
        let mut t = self.time;
        let mut state = self.state;
        // Works on a copy of the integrator: a refused step changes nothing.
        let mut integrator = self.integrator();
        for cut in self.segment_ends(t_end) {
            if cut <= t {
                continue;
            }
            let platform = *self.platform_at(0.5 * (t + cut));
            let robot = &self.config.robot;
            // The fields, not `self.geometry()`: the memo below is borrowed mutably.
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
            let rhs = |_t: f64, y: &PlantState| -> Result<PlantState, PlantError> {
                let pose = y.fixed_rows::<6>(0).into_owned();
                let velocity = y.fixed_rows::<6>(6).into_owned();
                let cables = CableState::from_prepared(geometry, &pose);
                // |cos theta| from the cables' sines and cosines (one cos less).
                if cables.trig.ct.abs() < MIN_ORIENTATION_MARGIN {
                    return Err(PlantError::NearSingularOrientation { theta: pose[4] });
                }
                let acceleration =
                    forward_acceleration(&model, &PlatformState::new(&cables, &velocity), &inputs)?;
                Ok(state_derivative(&velocity, &acceleration))
            };
            // Same evaluation as in `outputs` (the same acceleration from
            // the same arguments), so reusing it changes no bit of the
            // result; the memo's key (time and state) fails after a payload cut.
            let start = self
                .derivative_memo
                .get(t, &state, torque, disturbance, &platform);
            let integrated = integrator.integrate(rhs, t, cut, &state, start.as_ref());
            state = integrated.map_err(|e| match e {
                IntegrationError::RightHandSide { source, .. } => source,
                other => PlantError::Integration(other.to_string()),
            })?;
            t = cut;
        }
        self.set_state(state);
        self.time = t_end;
        self.step_hint = integrator.step_hint;
        self.stats = integrator.statistics;
        Ok(())
    }
}
