//! Markdown for people: the reports that `modes` and `optimise` print or write as `report.md`.
//!
//! The numeric crates return typed results (serialised as they are for `--format json`); how
//! those read as tables and sentences is decided here, once per report, so that a library user
//! never gets the CLI's prose and the CLI never reaches into the numbers' code for it.

pub mod front;
pub mod modes;
pub mod optimise;
pub mod rms;
