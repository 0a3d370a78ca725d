//! The Pareto front (`halfcar optimise --front A,B`) as a markdown table and as `front.csv`.

use std::fmt::Write;

use halfcar_core::error::Num;
use halfcar_modal::optimise::{Front, FrontPoint};

/// `front` of the vehicle `label` as markdown, the vehicle's own damping first.
///
/// ```
/// use halfcar_core::Paper4x4;
/// use halfcar_modal::optimise::{pareto_front, OptimiseRoad, Figure, Settings};
/// let s = Settings { road_input: OptimiseRoad::from_spec("iso8608:C".parse().unwrap()), speeds: vec![halfcar_core::from_kmh(60.0)], starts: 1, ..Default::default() };
/// let f = pareto_front(&Paper4x4::paper(), &s, [Figure::AccelWkRms, Figure::TyreLoadRms], 3).unwrap();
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

/// `front.csv`: one row per point, the damping per axle (N·s/m), the two objectives, then the
/// first objective on the simulated record and its 1σ spread (empty where not checked).
///
/// ```
/// use halfcar_core::Paper4x4;
/// use halfcar_modal::optimise::{pareto_front, OptimiseRoad, Figure, Settings};
/// let s = Settings { road_input: OptimiseRoad::from_spec("iso8608:C".parse().unwrap()), speeds: vec![halfcar_core::from_kmh(60.0)], starts: 1, ..Default::default() };
/// let f = pareto_front(&Paper4x4::paper(), &s, [Figure::AccelWkRms, Figure::TyreLoadRms], 3).unwrap();
/// let csv = halfcar_cli::report::front::csv(&f);
/// assert!(csv.starts_with("c1_ns_per_m,c2_ns_per_m,accel_wk_rms_m_per_s2,tyre_load_rms_N,"));
/// assert_eq!(csv.lines().count(), 1 + f.front.len());
/// ```
pub fn csv(front: &Front) -> String {
    let axles = front.vehicle.damping.len();
    let mut s: Vec<String> = (1..=axles).map(|i| format!("c{i}_ns_per_m")).collect();
    let columns: Vec<String> = front
        .names
        .iter()
        .zip(&front.units)
        .map(|(n, u)| format!("{n}_{}", u.replace('/', "_per_").replace('^', "")))
        .collect();
    s.extend(columns.iter().cloned());
    s.push(format!("{}_record", columns[0]));
    s.push(format!("{}_record_spread", columns[0]));
    let mut out = s.join(",") + "\n";
    for p in &front.front {
        let mut row: Vec<String> = p
            .damping
            .iter()
            .chain(&p.values)
            .map(|v| format!("{v}"))
            .collect();
        match &p.verified {
            Some(v) => row.extend([format!("{}", v.time_domain), format!("{}", v.spread)]),
            None => row.extend([String::new(), String::new()]),
        }
        out.push_str(&row.join(","));
        out.push('\n');
    }
    out
}
