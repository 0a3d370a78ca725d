//! `halfcar`: ride dynamics of multi-axle wheeled vehicles from the command line.

mod commands;
mod error;
mod output;
mod plot;
mod progress;
mod vehicle;

use clap::{Parser, Subcommand};

/// Ride dynamics of multi-axle wheeled vehicles (4x4, 6x6, 8x8, any N) on a longitudinal
/// half-car model: hull bounce and pitch on N passive suspensions and tyres.
///
/// Units are SI everywhere (m, rad, s, N, N/m, N·s/m) except speeds, which are km/h as in the
/// paper this model comes from (de Carvalho et al., CNMAC 2017).
#[derive(Parser)]
#[command(
    name = "halfcar",
    version,
    propagate_version = true,
    max_term_width = 100
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    Simulate(commands::simulate::Args),
}

fn main() {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(
                e.kind(),
                ErrorKind::DisplayHelp
                    | ErrorKind::DisplayVersion
                    | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
            ) {
                let _ = e.print();
                std::process::exit(if e.use_stderr() { 2 } else { 0 });
            }
            // One line: clap's own text, without its usage block.
            let text = e.render().to_string();
            let first = text.lines().next().unwrap_or("invalid arguments");
            eprintln!(
                "halfcar: {} (see --help)",
                first.trim_start_matches("error: ")
            );
            std::process::exit(2);
        }
    };
    let result = match cli.command {
        Command::Simulate(args) => commands::simulate::run(args),
    };
    if let Err(e) = result {
        eprintln!("halfcar: {e}");
        std::process::exit(e.exit_code());
    }
}
