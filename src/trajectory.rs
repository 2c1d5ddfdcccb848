//! Trajectory (being written).
