//! The CoGiRo application of the engine: the plant and controller FMUs
//! joined by the connection list `master/connections/cogiro.txt` (or
//! `cogiro-encoders.txt` with encoder feedback), the paper's
//! scenarios (Case A, Case B), their summaries, and the `cosim` command line.

pub mod cli;
pub mod compare;
pub mod docs;
pub mod scenario;
pub mod summary;

use crate::engine::{parse_connections, Connection, Result, System, Value};

/// The CoGiRo closed loop with pose feedback (array form, before expansion):
/// the file `master/connections/cogiro.txt`, built in.
pub const CONNECTIONS: &str = include_str!("../../connections/cogiro.txt");

/// The CoGiRo closed loop with encoder feedback (the controller's
/// `feedback` = 1): the file `master/connections/cogiro-encoders.txt`.
pub const ENCODER_CONNECTIONS: &str = include_str!("../../connections/cogiro-encoders.txt");

/// The CoGiRo closed loop with pose feedback ([`CONNECTIONS`], parsed).
pub fn connections() -> Vec<Connection> {
    parse_connections(CONNECTIONS, "master/connections/cogiro.txt")
        .expect("built-in connection list parses")
}

/// The CoGiRo closed loop with encoder feedback ([`ENCODER_CONNECTIONS`],
/// parsed).
pub fn encoder_connections() -> Vec<Connection> {
    parse_connections(
        ENCODER_CONNECTIONS,
        "master/connections/cogiro-encoders.txt",
    )
    .expect("built-in connection list parses")
}

/// Connect the `plant` and `controller` of `sys` as the CoGiRo loop their
/// start values ask for: [`encoder_connections`] when the controller's
/// `feedback` will start at 1, else [`connections`] (also for a controller
/// without a `feedback` parameter). Call it after the presets and start
/// values are applied: the pose loop does not carry the 16 encoder
/// signals a controller with pose feedback ignores.
pub fn connect_loop(sys: &mut System) -> Result<()> {
    let has_feedback = sys
        .variables("controller")?
        .iter()
        .any(|v| v.name == "feedback");
    let encoders = has_feedback
        && matches!(
            sys.start_value("controller", "feedback")?,
            Some(Value::Integer(1))
        );
    sys.add_connections(&if encoders {
        encoder_connections()
    } else {
        connections()
    })
}

/// The loop through the sensors FMU (instances plant, sensors, controller):
/// the file `master/connections/cogiro-sensors.txt`, built in.
pub const SENSORS_CONNECTIONS: &str = include_str!("../../connections/cogiro-sensors.txt");

/// The loop through the sensors FMU ([`SENSORS_CONNECTIONS`], parsed).
pub fn sensors_connections() -> Vec<Connection> {
    parse_connections(SENSORS_CONNECTIONS, "master/connections/cogiro-sensors.txt")
        .expect("built-in connection list parses")
}
