//! `halfcar paper`: de Carvalho et al. (CNMAC 2017) reproduced into one folder. The numbers and
//! the verdicts are [`halfcar_paper`]'s ([`halfcar_paper::compute_with`]); this module shows its
//! progress, checks what it will hold in memory, and hands the result to [`render`], which writes
//! the files, replacing the output folder as a whole.

pub mod render;

use halfcar_core::error::Num;
use halfcar_paper::{PaperError, Progress, Reproduction, Settings};
use indicatif::ProgressBar;

use crate::error::{CliError, CliResult};
use crate::output::{Console, OutDir, interrupt};

pub use render::write_into;

/// The sweep's progress on a bar (advanced by RK4 steps), stopped by SIGINT or SIGTERM.
struct Bar<'a>(&'a ProgressBar);

impl Progress for Bar<'_> {
    fn advance(&self, work: u64) {
        crate::progress::advance(self.0, work);
    }

    fn stopped(&self) -> bool {
        interrupt::interrupted()
    }
}

/// The CLI's message for a reproduction that could not be computed.
fn cli_error(e: PaperError) -> CliError {
    match e {
        PaperError::Sim(e) => e.into(),
        PaperError::Stopped => CliError::Interrupted,
        PaperError::InvalidSettings {
            field: "dt", value, ..
        } => CliError::input(format!("--dt {value}: allowed is finite and > 0 s")),
        PaperError::InvalidSettings {
            field,
            value,
            allowed,
        } => CliError::input(format!(
            "{} {value}: allowed is {allowed}",
            field.replace('_', " ")
        )),
        e => CliError::Failed(e.to_string()),
    }
}

/// Computes the reproduction, with a progress bar for the sweep when `progress` (shown only
/// when stderr is a terminal), and stops at SIGINT or SIGTERM. A step above half the RK4
/// stability limit of one of its models is said on stderr first, as `simulate` says it.
pub fn compute(
    con: &mut Console<'_>,
    settings: &Settings,
    progress: bool,
) -> CliResult<Reproduction> {
    settings.validate().map_err(cli_error)?;
    check_memory(settings)?;
    for w in halfcar_paper::rk4_warnings(settings.dt) {
        crate::output::warn(con, w);
    }
    let bar = if progress {
        crate::progress::bar(con, settings.sweep_work(), "paper: speed sweep (RK4 steps)")
    } else {
        ProgressBar::hidden()
    };
    let r = halfcar_paper::compute_with(settings, &Bar(&bar));
    bar.finish_and_clear();
    interrupt::check()?;
    r.map_err(cli_error)
}

/// Computes the reproduction and writes it to `out` (PNGs beside the SVGs when `png`), replacing
/// any folder there only once the new one is complete (see [`OutDir::replace`]).
pub fn run(
    con: &mut Console<'_>,
    out: OutDir<'_>,
    settings: &Settings,
    png: bool,
) -> CliResult<Reproduction> {
    let r = compute(con, settings, true)?;
    out.replace(|dir| write_into(&r, dir, png))?;
    Ok(r)
}

/// Refuses settings whose nine cases would not fit in [`crate::commands::MAX_KEPT_BYTES`]:
/// each keeps every RK4 sample of every channel (the exact run is compared as it comes, the
/// sweep keeps only peaks).
fn check_memory(settings: &Settings) -> CliResult {
    let values: f64 = halfcar_core::cases::paper_cases()
        .iter()
        .map(|c| {
            let samples = c.options(halfcar_core::Method::Rk4, settings.dt).steps() as f64 + 1.0;
            let channels = halfcar_core::channels(c.layout.axles()).len() as f64;
            samples * channels
        })
        .sum();
    crate::commands::check_values(
        values,
        &format!(
            "paper keeps every sample of its nine cases in memory (every channel, at --dt {} s)",
            Num(settings.dt)
        ),
        "raise --dt",
    )
}

#[cfg(test)]
mod progress_tests {
    use std::sync::atomic::{AtomicBool, Ordering};
    use std::time::Duration;

    use halfcar_core::PaperLayout;
    use indicatif::{ProgressBar, ProgressDrawTarget};

    use halfcar_paper::sweep::{run_sweep, work};

    use super::Bar;

    /// The bar counts RK4 steps, so its estimate of the whole sweep, read once a tenth is done
    /// (when [`crate::progress::advance`] first shows it), is within a factor 2 of the time the
    /// sweep takes (the paper's sweep: 1 to 120 km/h, 360 runs).
    #[test]
    fn the_sweep_estimate_settles_by_a_tenth_of_the_work() {
        let speeds: Vec<f64> = (1..=120)
            .map(|v| halfcar_core::from_kmh(f64::from(v)))
            .collect();
        let dt = 1e-3;
        let total: u64 = PaperLayout::ALL
            .iter()
            .flat_map(|&v| speeds.iter().map(move |s| work(v, *s, dt)))
            .sum();
        let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::hidden());
        let done = AtomicBool::new(false);
        let (samples, elapsed) = std::thread::scope(|s| {
            let sampler = s.spawn(|| {
                let mut seen = Vec::new();
                while !done.load(Ordering::Relaxed) {
                    seen.push((bar.position(), bar.elapsed(), bar.eta(), bar.prefix()));
                    std::thread::sleep(Duration::from_millis(2));
                }
                seen
            });
            run_sweep(&speeds, dt, &Bar(&bar)).expect("sweep");
            let elapsed = bar.elapsed();
            done.store(true, Ordering::Relaxed);
            (sampler.join().expect("sampler"), elapsed)
        });
        let shown = samples
            .iter()
            .find(|(_, _, _, prefix)| !prefix.is_empty())
            .expect("the estimate is shown during the sweep");
        assert!(shown.0 * 10 >= total, "shown at {} of {total}", shown.0);
        let predicted = (shown.1 + shown.2).as_secs_f64();
        let actual = elapsed.as_secs_f64();
        assert!(
            (0.5..=2.0).contains(&(predicted / actual)),
            "at {:.0} % done the estimate is {predicted:.2} s for a sweep of {actual:.2} s",
            100.0 * shown.0 as f64 / total as f64
        );
    }
}
