//! Tension distribution (being written).
