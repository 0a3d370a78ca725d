//! Claims on the pitch against the layout: the 8x8 pitches less than the 4x4; the 4x4 and the
//! 6x6 pitch the same.

use halfcar_core::PaperLayout;
use halfcar_core::cases::PaperSpeed;
use serde_json::{Map, Value, json};

use super::claim::Claim;
use super::numbers::{max_diff, table};
use super::words::list;
use crate::compute::cases::CaseRuns;
use crate::compute::resolution::Resolution;

/// The rounding part of the tolerance of the 4x4/6x6 pitch identity, rad: what is left when the
/// runs are exact. The rest is the runs' integration error ([`Resolution::pitch`], twice: each
/// run's own).
pub const PITCH_IDENTITY_ROUNDING: f64 = 1e-12;

pub(crate) fn more_axles_less_pitch_4x4_vs_8x8(cases: &CaseRuns, r: &Resolution) -> Claim {
    let mut failures = Vec::new();
    for speed in PaperSpeed::ALL {
        let s = speed.kmh();
        let (p4, p8) = (
            cases
                .get(PaperLayout::FourByFour, speed)
                .metrics
                .max_abs_pitch,
            cases
                .get(PaperLayout::EightByEight, speed)
                .metrics
                .max_abs_pitch,
        );
        if !r.pitch_exceeds(p4, p8) {
            failures.push(format!("{s} km/h: 4x4 {p4:.5}, 8x8 {p8:.5} rad"));
        }
    }
    let holds = failures.is_empty();
    Claim {
        id: "more-axles-less-pitch-4x4-vs-8x8",
        claim: "Comparing the configurations with 2 and 4 axles, the pitch is also reduced by the \
                extra axles.",
        source: "Section 3, on Figures 2, 4 and 6",
        holds,
        finding: if holds {
            "Yes: at 10, 40 and 60 km/h the 8x8's peak |pitch| is below the 4x4's.".into()
        } else {
            format!("No: {}.", list(&failures))
        },
        numbers: json!({ "max_abs_pitch": table(cases, |c| c.metrics.max_abs_pitch) }),
    }
}

/// The model's identity is exact (l_2 = 0: the centre axle has no moment arm); the two RK4 runs
/// are not the same computation (the 6x6's steps are split where its centre wheel meets the
/// step), so each is within its integration error of the exact pitch, and the two within both.
pub(crate) fn pitch_4x4_equals_6x6(cases: &CaseRuns, r: &Resolution) -> Claim {
    let mut by_speed = Map::new();
    let mut worst = 0.0f64;
    for speed in PaperSpeed::ALL {
        let s = speed.kmh();
        let [c4, c6, c8] = PaperLayout::ALL.map(|l| cases.get(l, speed));
        let d = max_diff(&c4.pitch, &c6.pitch);
        worst = worst.max(d);
        by_speed.insert(
            s.to_string(),
            json!({
                "max_abs_diff_pitch_4x4_6x6": d,
                "max_abs_diff_bounce_4x4_6x6": max_diff(&c4.bounce, &c6.bounce),
                "max_abs_diff_pitch_4x4_8x8": max_diff(&c4.pitch, &c8.pitch),
            }),
        );
    }
    let tolerance = PITCH_IDENTITY_ROUNDING + 2.0 * r.pitch;
    let holds = worst <= tolerance;
    Claim {
        id: "pitch-4x4-equals-6x6",
        claim: "The pitch of the 4x4 and the 6x6 is the same at each velocity: the central axle \
                is at the centre of gravity, so it does not influence the angular motion (eq. 2).",
        source: "Section 3, on Figures 2, 4 and 6; Section 4",
        holds,
        finding: if holds {
            format!(
                "Yes, equal to within the integration error: the largest difference in pitch \
                 over the three speeds is {worst:.1e} rad, within the RK4 runs' own error against \
                 the exact solution ({:.1e} rad each). With l_2 = 0 the centre axle's force has no \
                 moment, and with the outer axles at ±2.38 m and equal parameters the pitch \
                 equations do not see the bounce at all, so the identity is exact in the model \
                 while the bounce differs.",
                r.pitch
            )
        } else {
            format!(
                "No: the pitch differs by up to {worst:.3e} rad, beyond the runs' integration \
                 error ({:.1e} rad each).",
                r.pitch
            )
        },
        numbers: json!({
            "max_abs_diff_pitch": worst,
            "integration_error_pitch": r.pitch,
            "tolerance": tolerance,
            "by_speed": Value::Object(by_speed),
        }),
    }
}
