//! `cosim`: the command line of the co-simulation master (`cogiro::cli`).

fn main() -> std::process::ExitCode {
    cogiro_cosim::cogiro::cli::main()
}
