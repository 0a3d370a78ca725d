//! The Pareto front (`halfcar optimise --front A,B`) as a markdown table.

use std::fmt::Write;

use halfcar_core::error::Num;
use halfcar_modal::optimise::{Front, FrontPoint};

/// `front` of the vehicle `label` as markdown, the vehicle's own damping first.
///
/// ```
/// use halfcar_core::Paper4x4;
/// use halfcar_modal::optimise::{pareto_front, OptimiseRoad, Output, Settings};
/// let s = Settings { road_input: OptimiseRoad::from_spec("iso8608:C".parse().unwrap()), speeds: vec![halfcar_core::kmh(60.0)], starts: 1, ..Default::default() };
/// let f = pareto_front(&Paper4x4::paper(), &s, [Output::AccelWkRms, Output::TyreLoadRms], 3).unwrap();
/// let md = halfcar_cli::report::front::markdown(&f, "4x4");
/// assert!(md.starts_with("# Pareto front: 4x4\n"));
/// assert_eq!(md.lines().filter(|l| l.starts_with("| ")).count(), 2 + f.front.len());
/// ```
pub fn markdown(front: &Front, label: &str) -> String {
    let (a, b) = (&front.names[0], &front.names[1]);
    let (ua, ub) = (&front.units[0], &front.units[1]);
    let mut s = format!(
        "# Pareto front: {label}\n\n{a} ({ua}) minimised with {b} ({ub}) bounded, {} points (epsilon-constraint; {} of the sweep dropped as dominated or over their bound). Each point is checked on a simulated record of the road: {a} from the record, with its 1σ spread.\n\n| point | damping (N·s/m) | {a} ({ua}) | {b} ({ub}) | {a} on the record ({ua}) |\n|---|---|---:|---:|---:|\n",
        front.front.len(),
        front.dropped
    );
    let damping = |p: &FrontPoint| {
        p.damping
            .iter()
            .map(|c| Num::sig(*c, 5).to_string())
            .collect::<Vec<_>>()
            .join(", ")
    };
    let record = |p: &FrontPoint| match &p.verified {
        Some(v) if v.agrees => {
            format!("{} ± {}", Num::sig(v.time_domain, 5), Num::sig(v.spread, 2))
        }
        Some(v) => format!(
            "**{} ± {}** (disagrees)",
            Num::sig(v.time_domain, 5),
            Num::sig(v.spread, 2)
        ),
        None => "not checked".into(),
    };
    let v = &front.vehicle;
    let _ = writeln!(
        s,
        "| the vehicle's | {} | {} | {} | {} |",
        damping(v),
        Num::sig(v.values[0], 5),
        Num::sig(v.values[1], 5),
        record(v)
    );
    for (k, p) in front.front.iter().enumerate() {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} |",
            k + 1,
            damping(p),
            Num::sig(p.values[0], 5),
            Num::sig(p.values[1], 5),
            record(p)
        );
    }
    s
}
