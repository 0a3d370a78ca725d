//! Process-level tests of the `halfcar` binary: every command as a user runs it, its files, its
//! refusals (`docs/errors.md` is rendered from these cases) and its behaviour under signals and
//! closed pipes. One test binary, one module per concern.

mod cases;
mod errors_commands;
mod errors_csv;
mod errors_flags;
mod errors_macro;
mod errors_numeric;
mod errors_toml;
mod errors_validity;
mod examples;
mod fmu;
mod golden;
mod initial;
mod memory;
mod modes;
mod numbers;
mod optimise;
mod output_dirs;
mod output_files;
mod output_inputs;
mod output_stdout;
mod paper;
mod plots;
mod ride;
mod ride_limit;
mod roads;
mod shock_limit;
mod sigint_sigterm;
mod sigkill_and_closed_pipe;
mod simulate;
mod speed_table;
mod support;
mod validity;
