//! The CoGiRo application of the engine: the plant and controller FMUs
//! joined by the connection list `master/connections/cogiro.txt`, the paper's
//! scenarios (Case A, Case B), their summaries, and the `cosim` command line.

pub mod cli;
pub mod compare;
pub mod docs;
pub mod scenario;
pub mod summary;

use crate::engine::{parse_connections, Connection};

/// The CoGiRo closed loop as a connection list (array form, before
/// expansion): the file `master/connections/cogiro.txt`, built in.
pub const CONNECTIONS: &str = include_str!("../../connections/cogiro.txt");

/// The CoGiRo closed loop ([`CONNECTIONS`], parsed).
pub fn connections() -> Vec<Connection> {
    parse_connections(CONNECTIONS, "master/connections/cogiro.txt")
        .expect("built-in connection list parses")
}

/// The loop through the sensors FMU (instances plant, sensors, controller):
/// the file `master/connections/cogiro-sensors.txt`, built in.
pub const SENSORS_CONNECTIONS: &str = include_str!("../../connections/cogiro-sensors.txt");

/// The loop through the sensors FMU ([`SENSORS_CONNECTIONS`], parsed).
pub fn sensors_connections() -> Vec<Connection> {
    parse_connections(SENSORS_CONNECTIONS, "master/connections/cogiro-sensors.txt")
        .expect("built-in connection list parses")
}
