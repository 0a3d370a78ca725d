//! Numerical faults reach the user as one line with the time and the state component named, exit
//! 1 for a run that failed, 2 for input refused up front. The table in `docs/errors.md` (section
//! `errors_numeric`) is rendered from [`CASES`]; the library side is in halfcar-core's tests.

use crate::cases::{Case, check_cases, check_doc_section, render};

const CASES: &[Case] = &[
    Case {
        id: "state-overflow",
        class: "absurd but finite input that overflows during the run (exit 1: the run failed)",
        args: &["simulate", "--road", "step:h=1e303", "--format", "summary"],
        files: &[],
        shown: "",
        code: 1,
        message: "halfcar: state d(vw1)/dt became inf at t = 1 s",
    },
    Case {
        id: "dopri5-tolerance",
        class: "dopri5 tolerance below what f64 can meet (exit 1)",
        args: &[
            "simulate",
            "--method",
            "dopri5",
            "--rtol",
            "1e-300",
            "--atol",
            "1e-300",
            "--format",
            "summary",
        ],
        files: &[],
        shown: "",
        code: 1,
        message: "halfcar: dopri5 step size fell to 7.503e-15 s at t = 1 s: the tolerance cannot be met",
    },
    Case {
        id: "model-overflow",
        class: "finite parameters whose ratios overflow (refused before the run)",
        args: &["simulate", "--vehicle", "stiff.toml"],
        files: &[(
            "stiff.toml",
            b"axles = [2.38, -2.38]\nmb = 11000.0\niy = 57499.2\nkb = 1e308\ncb = 28000.0\nkw = 1250000.0\nmw = 190.0\n",
        )],
        shown: "kb = 1e308",
        code: 2,
        message: "halfcar: --vehicle stiff.toml: vehicle parameters overflow: the state matrix entry of d(bounce_rate)/dt in bounce is NaN: allowed is masses, inertia, stiffnesses, damping and positions whose ratios (kb/mw, kw/mw, kb·l²/iy, cb/mb, ...) are finite",
    },
];

#[test]
fn numerical_faults_end_the_run_with_their_message() {
    check_cases(CASES);
}

#[test]
fn docs_table_lists_every_case() {
    check_doc_section("errors_numeric", &render("errors_numeric", CASES));
}
