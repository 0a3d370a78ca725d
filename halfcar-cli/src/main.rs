//! `halfcar`: ride dynamics of multi-axle wheeled vehicles from the command line.
#![warn(clippy::print_stdout, clippy::print_stderr)]

fn main() {
    halfcar_cli::main();
}
