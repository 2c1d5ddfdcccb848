//! Benchmark of the tension distribution (filled in below).
fn main() {}
