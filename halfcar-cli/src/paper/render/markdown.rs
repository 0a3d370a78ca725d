//! `summary.md`: the nine cases, the claims, the time scales and the explanation of the pitch
//! peak, as Markdown.

use std::fmt::Write;

use halfcar_paper::Reproduction;
use halfcar_paper::judge::explain;

use super::tables::{case_cells, timescale_cells};

/// The nine cases as a Markdown table.
pub fn cases_table(r: &Reproduction) -> String {
    let mut s = String::from(
        "| vehicle | axles | speed (km/h) | max bounce (m) | t (s) | max pitch (rad) | min pitch \
         (rad) | max abs pitch (rad) | t (s) | max bounce accel (m/s^2) | RK4-exact bounce (m) | \
         RK4-exact pitch (rad) |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for c in &r.cases {
        let _ = writeln!(
            s,
            "| {} | {} | {} |",
            c.case.layout,
            c.axles(),
            case_cells(c).join(" | ")
        );
    }
    s
}

/// `summary.md`: the cases, the claims and the time scales.
pub fn summary(r: &Reproduction) -> String {
    let mut s = String::from(
        "# halfcar paper: summary\n\nde Carvalho et al., *Effects of the number of axles on \
         vehicle behavior traversing bump terrain* (CNMAC 2017), reproduced by halfcar.\n\n",
    );
    let _ = writeln!(
        s,
        "RK4 at dt = {} s, t = 0..10 s; the front wheels meet the 0.1 m step at t = 1 s. The \
         exact (matrix-exponential) solution runs beside each case; its largest difference is in \
         the last two columns.\n",
        r.settings.dt
    );
    s.push_str("## The nine cases\n\n");
    s.push_str(&cases_table(r));
    s.push_str("\n## The paper's claims\n\n| id | holds | finding |\n|---|---|---|\n");
    for c in &r.claims {
        let _ = writeln!(
            s,
            "| `{}` | {} | {} |",
            c.id,
            if c.holds { "yes" } else { "**no**" },
            c.finding.replace('|', "\\|")
        );
    }
    s.push_str(
        "\n## Time scales\n\n| vehicle | wheelbase (m) | pitch f (Hz) | pitch T (s) | pitch ζ | \
         bounce f (Hz) | bounce ζ | speed where τ = T/2 (km/h) | largest pitch at (km/h) | front \
         swing t_p (s) | first rear wheel at t_p (km/h) |\n\
         |---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for (t, sw) in r.timescales.iter().zip(&r.sweep) {
        let _ = writeln!(
            s,
            "| {} | {} |",
            t.vehicle,
            timescale_cells(t, sw, &r.resolution).join(" | ")
        );
    }
    s.push_str("\n## Why the pitch peaks where it does\n\n");
    for p in explain::pitch_peak(&r.sweep, &r.timescales, &r.resolution) {
        s.push_str(&p);
        s.push_str("\n\n");
    }
    s
}
