//! What the peak and the RMS optimisations share on the command line: how a failure reaches
//! the user, the progress spinner and callback, and the history figure.

use std::ops::ControlFlow;
use std::time::Duration;

use halfcar_modal::optimise::{HistoryEntry, OptimiseError, Progress};
use indicatif::{ProgressBar, ProgressStyle};

use crate::error::{CliError, CliResult};
use crate::output::Console;
use crate::plot::{Panel, Scale, Series, svg};

/// How an optimisation failure reaches the user: settings are theirs to fix (exit 2), a solver
/// failure is not (exit 1).
pub(crate) fn optimise_error(e: OptimiseError) -> CliError {
    e.into()
}

/// A spinner on stderr showing start, iteration, peak and trust radius; hidden when stderr is
/// not a terminal.
fn spinner(con: &Console<'_>, what: &str, unit: &str) -> ProgressBar {
    if !con.terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new_spinner();
    bar.set_style(
        ProgressStyle::with_template("{spinner} optimise: {msg} ({elapsed})")
            .expect("valid template"),
    );
    bar.enable_steady_tick(Duration::from_millis(120));
    bar.set_message(format!("starting ({what} in {unit})"));
    bar
}

/// The progress callback of a run: shows start, iteration, the objective (`what`, in `unit`) and
/// the trust radius on `bar`, and stops every start at its next iteration after SIGINT.
fn show_progress<'a>(
    bar: &'a ProgressBar,
    what: &'a str,
    unit: &'a str,
) -> impl FnMut(&Progress) -> ControlFlow<()> + Send + 'a {
    move |p: &Progress| {
        bar.set_message(format!(
            "start {}/{} · iteration {} · {what} {:.6} {unit} · trust radius {:.0} N·s/m",
            p.start, p.starts, p.iteration, p.peak, p.radius
        ));
        if crate::output::interrupt::interrupted() {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        }
    }
}

/// The history figure of a run: its objective (`what`: `Peak`, `RMS`) per iteration, then the
/// accepted steps and the trust radius.
pub(crate) fn history_chart(
    history: &[HistoryEntry],
    what: &str,
    objective: &str,
    unit: &str,
    best: usize,
) -> CliResult<String> {
    let it: Vec<f64> = history.iter().map(|h| h.iteration as f64).collect();
    let peak: Vec<f64> = history.iter().map(|h| h.peak).collect();
    let radius: Vec<f64> = history.iter().map(|h| h.radius).collect();
    let steps: Vec<(f64, f64)> = history
        .iter()
        .filter(|h| h.accepted && h.step > 0.0)
        .map(|h| (h.iteration as f64, h.step))
        .collect();
    let top = Panel::new(
        format!("{what} {objective} per iteration (start {best})"),
        "iteration",
        format!("{} ({unit})", what.to_lowercase()),
    )
    .with(Series::new(what.to_lowercase(), &it, &peak));
    let mut bottom = Panel::new("Step and trust radius", "iteration", "N·s/m")
        .with(Series {
            name: "accepted step".into(),
            points: steps,
        })
        .with(Series::new("trust radius", &it, &radius));
    bottom.y_scale = Scale::Log;
    svg(&[top, bottom], 900).map_err(|e| CliError::Failed(format!("cannot draw history.svg: {e}")))
}

/// Runs `optimise` with [`show_progress`] on a [`spinner`] as its progress callback, and clears
/// the spinner after: what every optimisation of the command does around its run.
pub(crate) fn with_progress<T>(
    con: &Console<'_>,
    what: &str,
    unit: &str,
    optimise: impl FnOnce(&mut (dyn FnMut(&Progress) -> ControlFlow<()> + Send)) -> T,
) -> T {
    let bar = spinner(con, what, unit);
    let mut show = show_progress(&bar, what, unit);
    let result = optimise(&mut show);
    bar.finish_and_clear();
    result
}
