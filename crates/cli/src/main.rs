//! The `cohesion` command: interparticle forces and the strength of cohesive powders.
//!
//! Exit codes: 0 success, 2 invalid input (one line on stderr naming the parameter), 1 any other
//! failure. Everything lives in the `cohesion_cli` library (see [`cohesion_cli::run_main`]).

fn main() {
    let code = cohesion_cli::run_main(std::env::args_os());
    if code != 0 {
        std::process::exit(code);
    }
}
