//! cogiro_controller FMU (placeholder).
