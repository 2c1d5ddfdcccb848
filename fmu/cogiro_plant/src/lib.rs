//! cogiro_plant FMU (placeholder).
