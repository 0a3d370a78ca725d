//! `halfcar`: ride dynamics of multi-axle wheeled vehicles from the command line.

fn main() {
    halfcar_cli::main();
}
