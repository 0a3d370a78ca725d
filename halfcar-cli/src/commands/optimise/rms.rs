//! `halfcar optimise` on a random road: RMS objectives in the frequency domain, their report and
//! figures, and the Pareto front between two of them.

use halfcar_core::error::Num;
use halfcar_core::units::report_kmh;
use halfcar_core::{LinearModel, from_kmh};
use halfcar_modal::optimise::{
    Figure, Front, RmsReport, Settings, optimise_rms_until, pareto_front,
};
use halfcar_modal::{RandomOptions, random_response};

use super::args::Args;
use super::shared::{history_chart, optimise_error, with_progress};
use crate::commands::write_report;
use crate::error::{CliError, CliResult};
use crate::output::{Console, OutDir, write_file};
use crate::plot::{Panel, Scale, Series, svg};
use crate::vehicle::Loaded;

/// Runs an RMS optimisation: the report, and exit 1 if a constraint cannot be met or the
/// time-domain check disagrees with the frequency domain.
pub(super) fn run(
    con: &mut Console<'_>,
    args: &Args,
    loaded: &Loaded,
    out: Option<OutDir<'_>>,
    settings: &Settings,
) -> CliResult {
    let result = with_progress(con, "RMS", settings.objective.unit(), |show| {
        optimise_rms_until(&loaded.vehicle, settings, show)
    });
    let report = result.map_err(optimise_error)?;
    let text = args.report.format.render(&report, || {
        let mut md = crate::report::rms::markdown(&report, &loaded.label);
        if args.report.out.is_some() {
            md.push_str("\n## Figures\n\n![RMS, step and trust radius per iteration](history.svg)\n\n![PSDs before and after](psd.svg)\n");
        }
        md
    })?;
    let figures = match &args.report.out {
        Some(_) => Some((
            history_chart(
                &report.history,
                "RMS",
                &report.objective,
                &report.unit,
                report.starts.best,
            )?,
            psd_svg(&loaded.vehicle, settings, &report)?,
        )),
        None => None,
    };
    write_report(con, out, args.report.format, &text, |con, d| {
        let (history, psd) = figures.as_ref().expect("drawn when there is a folder");
        write_file(con, &d.join("history.svg"), history.as_bytes())?;
        write_file(con, &d.join("psd.svg"), psd.as_bytes())
    })?;
    let mut failures: Vec<String> = report
        .constraints
        .iter()
        .filter(|c| !c.holds)
        .map(|c| {
            // A ratio's unit, "1", would read as a second number.
            let unit = if c.unit == "1" {
                String::new()
            } else {
                format!(" {}", c.unit)
            };
            format!(
                "infeasible: --{} {}{unit} (the best point found reaches {}{unit}) cannot be met",
                c.name,
                Num(c.limit),
                Num::sig(c.value, 4),
            )
        })
        .collect();
    let v = &report.verified;
    if !v.agrees {
        failures.push(format!(
            "the simulated record gives {} {unit} against {} {unit} in the frequency domain, more than {} spreads ({} {unit}) apart",
            Num::sig(v.time_domain, 5),
            Num::sig(v.frequency_domain, 5),
            halfcar_modal::optimise::AGREE_SIGMAS,
            Num::sig(v.spread, 2),
            unit = report.unit
        ));
    }
    if failures.is_empty() {
        Ok(())
    } else {
        Err(CliError::Failed(format!(
            "{}; the report gives the best point found",
            failures.join("; ")
        )))
    }
}

/// Seat acceleration and the worst wheel's tyre force PSDs before and after, at the speed where
/// the optimum is worst.
fn psd_svg<M: LinearModel>(model: &M, s: &Settings, r: &RmsReport) -> CliResult<String> {
    let worst = r
        .per_speed
        .iter()
        .max_by(|a, b| a.value.total_cmp(&b.value))
        .map_or(from_kmh(60.0), |p| p.speed);
    let psd = s
        .road_input
        .psd()
        .expect("RMS objectives run on random roads");
    let response = |cb: &[f64]| {
        let mut m = model.clone();
        m.set_damping(cb)
            .map_err(|e| CliError::Failed(e.to_string()))?;
        let opts = RandomOptions {
            speed: worst,
            seat: s.seat,
            points: halfcar_modal::optimise::RMS_POINTS,
        };
        random_response(&m, &psd, &opts).map_err(|e| CliError::Failed(e.to_string()))
    };
    let (before, after) = (response(&r.initial_damping)?, response(&r.damping)?);
    let wheel = (0..after.tyre_force.len())
        .max_by(|&i, &j| after.rms.tyre_force[i].total_cmp(&after.rms.tyre_force[j]))
        .unwrap_or(0);
    let f = &before.f_hz;
    let mut seat = Panel::new(
        format!(
            "Vertical acceleration PSD at the seat ({} m) at {} km/h",
            s.seat,
            report_kmh(worst)
        ),
        "f (Hz)",
        "PSD ((m/s^2)^2/Hz)",
    )
    .with(Series::new("before", f, &before.accel_seat))
    .with(Series::new("after", f, &after.accel_seat));
    let mut tyre = Panel::new(
        format!(
            "Tyre force PSD of wheel {} at {} km/h",
            wheel + 1,
            report_kmh(worst)
        ),
        "f (Hz)",
        "PSD (N^2/Hz)",
    )
    .with(Series::new("before", f, &before.tyre_force[wheel]))
    .with(Series::new("after", f, &after.tyre_force[wheel]));
    for p in [&mut seat, &mut tyre] {
        p.x_scale = Scale::Log;
        p.y_scale = Scale::Log;
    }
    svg(&[seat, tyre], 900).map_err(|e| CliError::Failed(format!("cannot draw psd.svg: {e}")))
}

/// Most points a --front takes.
const MAX_POINTS: usize = 200;

/// Runs `--front A,B`: the Pareto front, as JSON or markdown, with front.csv and front.svg
/// under --out.
pub(super) fn run_front(
    con: &mut Console<'_>,
    args: &Args,
    loaded: &Loaded,
    out: Option<OutDir<'_>>,
    settings: &Settings,
    pair: &str,
) -> CliResult {
    let names: Vec<&str> = pair.split(',').map(str::trim).collect();
    let allowed = "two different RMS objectives, e.g. accel_wk_rms,tyre_load_rms (bounce_rms, pitch_rms, accel_rms, accel_wk_rms, tyre_load_rms, travel_rms)";
    let outputs: Vec<Figure> = names
        .iter()
        .filter_map(|n| Figure::from_name(n))
        .filter(|o| o.is_rms())
        .collect();
    if names.len() != 2 || outputs.len() != 2 || outputs[0] == outputs[1] {
        return Err(CliError::input(format!(
            "--front {pair}: allowed is {allowed}"
        )));
    }
    if settings.road_input.psd().is_none() {
        return Err(CliError::input(format!(
            "--front {pair}: allowed only on a random road (--road iso8608:CLASS)"
        )));
    }
    if args.objective.is_some() {
        return Err(CliError::input(
            "--objective: not with --front (the front's objectives are its two names)",
        ));
    }
    if !(2..=MAX_POINTS).contains(&args.points) {
        return Err(CliError::input(format!(
            "--points {}: allowed is 2 to {MAX_POINTS}",
            args.points
        )));
    }
    let pair = [outputs[0], outputs[1]];
    let front =
        pareto_front(&loaded.vehicle, settings, pair, args.points).map_err(optimise_error)?;
    let text = args.report.format.render(&front, || {
        let mut md = crate::report::front::markdown(&front, &loaded.label);
        if args.report.out.is_some() {
            md.push_str("\n## Figure\n\n![The front](front.svg)\n\nThe points: front.csv.\n");
        }
        md
    })?;
    let figure = match &args.report.out {
        Some(_) => Some(front_svg(&front)?),
        None => None,
    };
    write_report(con, out, args.report.format, &text, |con, d| {
        write_file(
            con,
            &d.join("front.csv"),
            crate::report::front::csv(&front).as_bytes(),
        )?;
        write_file(
            con,
            &d.join("front.svg"),
            figure.as_ref().expect("drawn with a folder").as_bytes(),
        )
    })?;
    // Each point checked on the road's record, as a single optimum is.
    let failures = front_disagreements(&front);
    if failures.is_empty() {
        Ok(())
    } else {
        Err(CliError::Failed(format!(
            "{}; the report gives every point",
            failures.join("; ")
        )))
    }
}

/// One line for each front point whose simulated record disagrees with the frequency domain,
/// naming the point (1-based) and the first term off by more than the spreads allow.
fn front_disagreements(front: &Front) -> Vec<String> {
    front
        .front
        .iter()
        .enumerate()
        .filter_map(|(k, p)| Some((k, p.verified.as_ref()?)))
        .filter(|(_, v)| !v.agrees)
        .map(|(k, v)| {
            let off = v
                .terms
                .iter()
                .find(|t| {
                    (t.time_domain - t.frequency_domain).abs()
                        > halfcar_modal::optimise::AGREE_SIGMAS * t.spread
                })
                .map_or_else(
                    || (front.names[0].as_str(), v.time_domain, v.frequency_domain, v.spread),
                    |t| (t.name.as_str(), t.time_domain, t.frequency_domain, t.spread),
                );
            format!(
                "front point {}: the simulated record gives {} {} {} against {} in the frequency domain, more than {} spreads ({}) apart",
                k + 1,
                off.0,
                Num::sig(off.1, 5),
                unit_of(front, off.0),
                Num::sig(off.2, 5),
                halfcar_modal::optimise::AGREE_SIGMAS,
                Num::sig(off.3, 2),
            )
        })
        .collect()
}

/// The unit of the front's objective `name`.
fn unit_of<'a>(front: &'a Front, name: &str) -> &'a str {
    front
        .names
        .iter()
        .position(|n| n == name)
        .map_or("", |i| front.units[i].as_str())
}

/// The front with the vehicle's own damping marked.
fn front_svg(f: &Front) -> CliResult<String> {
    let (a, b) = (&f.names[0], &f.names[1]);
    let point = |p: &halfcar_modal::optimise::FrontPoint| (p.values[0], p.values[1]);
    let panel = Panel::new(
        format!("Pareto front: {a} against {b}"),
        format!("{a} ({})", f.units[0]),
        format!("{b} ({})", f.units[1]),
    )
    .with(Series {
        name: "front".into(),
        points: f.front.iter().map(point).collect(),
    })
    .with(Series {
        name: "the vehicle's damping".into(),
        points: vec![point(&f.vehicle)],
    });
    svg(&[panel], 900).map_err(|e| CliError::Failed(format!("cannot draw front.svg: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;
    use halfcar_core::Paper4x4;
    use halfcar_modal::optimise::{OptimiseRoad, Settings};

    /// A front whose records agree passes; one point's record pushed 4 spreads off is named,
    /// with its term, so the command exits 1 (`CliError::Failed`).
    #[test]
    fn a_front_point_off_its_record_is_named() {
        let settings = Settings {
            road_input: OptimiseRoad::from_spec("iso8608:C".parse().unwrap()),
            speeds: vec![halfcar_core::from_kmh(60.0)],
            starts: 1,
            ..Default::default()
        };
        let pair = [Figure::AccelWkRms, Figure::TyreLoadRms];
        let mut front = pareto_front(&Paper4x4::paper(), &settings, pair, 3).unwrap();
        assert_eq!(front_disagreements(&front), Vec::<String>::new());
        let v = front.front[1].verified.as_mut().unwrap();
        let t = &mut v.terms[1];
        t.time_domain = t.frequency_domain + 4.0 * t.spread;
        v.agrees = false;
        let name = t.name.clone();
        let lines = front_disagreements(&front);
        assert_eq!(lines.len(), 1, "{lines:?}");
        assert!(
            lines[0].starts_with(&format!(
                "front point 2: the simulated record gives {name} "
            )),
            "{}",
            lines[0]
        );
    }
}
