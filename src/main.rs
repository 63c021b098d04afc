//! The `munav` command-line tool: a thin shell over the library.
//!
//! ```text
//! munav presets                                   list the scenario generators
//! munav preset NAME [--set KEY=VALUE]...          print a generated scenario (JSON)
//! munav run FILE|- --algo ALGO [--max-steps N] [--json]
//!                                                 run one scenario
//! munav bench [--json]                            steps/s and closest-obstacle queries/s
//! munav experiments [--quick] [--family NAME] [--out DIR] [--json]
//!                                                 the paper's experiments
//! munav import FILE [--cell M] [--scen FILE --index K | --start C,R --goal C,R]
//!                                                 a scenario on a MovingAI, ROS or picture map
//! munav validate FILE|-                           check a scenario or map file
//! munav run FILE --algo ALGO --trace FILE.csv     ...and write every step's state
//! munav scen MAP SCEN [--algo ALGO]... [--buckets LIST] [--every N] [--json]
//!                                                 a MovingAI benchmark: success, path ÷ optimal
//! munav completions SHELL                         a shell completion script
//! munav help [COMMAND], munav COMMAND --help, munav --version
//! ```
//!
//! Exit status: 0 when the command ran (for `run`, whatever the outcome),
//! 2 with a one-line message on stderr for bad input.
//!
//! The command line is parsed by `clap` (derive) in [`cli`], the binary's own
//! module tree under `src/cli/` (not part of the library): one file per
//! subcommand. The CLI is native-only; a wasm32 build of the crate (which
//! compiles every binary for its integration tests) gets an empty `main`.

#[cfg(not(target_arch = "wasm32"))]
mod cli;

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    cli::main()
}

#[cfg(target_arch = "wasm32")]
fn main() {}
