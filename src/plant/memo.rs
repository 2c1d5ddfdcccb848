//! What the plant keeps between calls without being part of its value:
//! caches that equality ignores and serialization leaves out.

use nalgebra::{SVector, Vector6};

use super::{KinematicOutputs, PlantState, WinchStateVector};
use crate::dynamics::{CatenaryGuesses, PlatformState, WinchFactors};
use crate::kinematics::{CableState, PreparedGeometry};
use crate::preset::{CableVector, InertialParameters, RobotParameters};

/// A cache, not part of the plant's value: equal to any other (the plant's
/// equality ignores it) and not serialized (a restored plant computes it
/// again).
#[derive(Clone, Debug)]
pub(super) struct Memo<T>(std::cell::OnceCell<T>);

impl<T> Default for Memo<T> {
    fn default() -> Self {
        Self(std::cell::OnceCell::new())
    }
}

impl<T> PartialEq for Memo<T> {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl<T> Memo<T> {
    /// The kept value, computed by `f` if there is none.
    pub(super) fn get_or_init(&self, f: impl FnOnce() -> T) -> &T {
        self.0.get_or_init(f)
    }

    /// Drops the kept value.
    pub(super) fn clear(&mut self) {
        self.0.take();
    }
}

impl Memo<PreparedGeometry> {
    /// The geometry of `robot` (always the plant's own) prepared.
    pub(super) fn geometry(&self, robot: &RobotParameters) -> &PreparedGeometry {
        self.0
            .get_or_init(|| PreparedGeometry::from(&robot.geometry))
    }
}

impl Memo<WinchFactors> {
    /// The winch factors of `robot` (always the plant's own).
    pub(super) fn factors(&self, robot: &RobotParameters) -> &WinchFactors {
        self.0.get_or_init(|| WinchFactors::new(robot))
    }
}

/// Cables and outputs of one state: what the state alone determines.
#[derive(Clone, Debug)]
pub(super) struct Kinematics {
    pub cables: CableState,
    pub outputs: KinematicOutputs,
}

impl Kinematics {
    /// The platform state every model's derivative at this state starts
    /// from: these cables, the velocity and its cable speeds J x_dot.
    pub fn platform_state(&self) -> PlatformState<'_> {
        PlatformState {
            cables: &self.cables,
            velocity: &self.outputs.velocity,
            cable_speeds: self.outputs.cable_speeds,
        }
    }
}

/// Where and for which inputs a state derivative was evaluated.
#[derive(Clone, Copy, Debug)]
pub(super) struct Evaluated {
    pub time: f64,
    pub state: PlantState,
    /// \[q; q_dot\] (zero with rigid cables).
    pub winch_state: WinchStateVector,
    pub torque: CableVector,
    pub disturbance: Vector6<f64>,
    pub platform: InertialParameters,
    /// d/dt \[x; x_dot\] (rigid cables, then zeros) or \[x; x_dot; q; q_dot\].
    pub derivative: SVector<f64, 28>,
    /// With sagging cables, the catenaries solved at this state (the warm
    /// start the evaluation leaves).
    pub guesses: CatenaryGuesses,
}

/// A cache, not part of the plant's value: ignored by equality and
/// serialization (a restored plant simply evaluates once more).
#[derive(Clone, Debug, Default)]
pub(super) struct DerivativeMemo(pub(super) std::cell::Cell<Option<Evaluated>>);

impl PartialEq for DerivativeMemo {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl DerivativeMemo {
    /// Keeps `evaluated` (through `&self`: the outputs are read from a
    /// shared plant), replacing what was kept.
    pub(super) fn keep(&self, evaluated: Evaluated) {
        self.0.set(Some(evaluated));
    }

    /// The derivative for exactly these arguments, if it is the one kept
    /// (`&mut self`: read in place, not copied out of the `Cell`).
    pub(super) fn get(
        &mut self,
        time: f64,
        state: &PlantState,
        winch_state: &WinchStateVector,
        torque: &CableVector,
        disturbance: &Vector6<f64>,
        platform: &InertialParameters,
    ) -> Option<&Evaluated> {
        self.0.get_mut().as_ref().filter(|e| {
            e.time == time
                && e.state == *state
                && e.winch_state == *winch_state
                && e.torque == *torque
                && e.disturbance == *disturbance
                && e.platform == *platform
        })
    }
}
