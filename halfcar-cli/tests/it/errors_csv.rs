//! Every class of bad road profile file (`--road csv:FILE`), with the exact line it is refused
//! with: the file, the line and the column at fault, and what is allowed. A header line
//! `x_m,z_m` is optional (rows of two numbers are read as x and z in m), so a file without one
//! is accepted; a header with other names is refused at its line. The table in `docs/errors.md`
//! (section `errors_csv`) is rendered from [`CASES`] (`HALFCAR_BLESS_DOCS=1` rewrites it).

use crate::cases::{Case, check_cases, check_doc_section, render};

/// Each case writes its file into a fresh folder and runs
/// `halfcar simulate --road csv:FILE --t-end 0.1` there.
const CASES: &[Case] = &[
    Case {
        id: "non-numeric",
        class: "cell not a number",
        args: &[
            "simulate",
            "--road",
            "csv:non-numeric.csv",
            "--t-end",
            "0.1",
        ],
        files: &[("non-numeric.csv", b"x_m,z_m\n0,0\n1,abc\n2,0\n")],
        shown: "line 3: 1,abc",
        code: 2,
        message: "halfcar: invalid value 'csv:non-numeric.csv' for '--road <SPEC>': road csv `non-numeric.csv` line 3: z_m: allowed is a number (got `abc`) (see --help)",
    },
    Case {
        id: "nan",
        class: "NaN",
        args: &["simulate", "--road", "csv:nan.csv", "--t-end", "0.1"],
        files: &[("nan.csv", b"x_m,z_m\n0,0\n1,NaN\n")],
        shown: "line 3: 1,NaN",
        code: 2,
        message: "halfcar: invalid value 'csv:nan.csv' for '--road <SPEC>': road csv `nan.csv` line 3: z_m = NaN: allowed range is a finite height in m (see --help)",
    },
    Case {
        id: "inf",
        class: "infinite position",
        args: &["simulate", "--road", "csv:inf.csv", "--t-end", "0.1"],
        files: &[("inf.csv", b"x_m,z_m\n0,0\ninf,0\n")],
        shown: "line 3: inf,0",
        code: 2,
        message: "halfcar: invalid value 'csv:inf.csv' for '--road <SPEC>': road csv `inf.csv` line 3: x_m = inf: allowed range is a finite position in m (see --help)",
    },
    Case {
        id: "decreasing-x",
        class: "x decreasing",
        args: &[
            "simulate",
            "--road",
            "csv:decreasing-x.csv",
            "--t-end",
            "0.1",
        ],
        files: &[("decreasing-x.csv", b"x_m,z_m\n0,0\n2,0\n1,0\n")],
        shown: "lines 3-4: 2,0 then 1,0",
        code: 2,
        message: "halfcar: invalid value 'csv:decreasing-x.csv' for '--road <SPEC>': road csv `decreasing-x.csv` line 4: x_m = 1: allowed range is strictly greater than the previous row's x_m = 2 m (see --help)",
    },
    Case {
        id: "repeated-x",
        class: "x repeated",
        args: &["simulate", "--road", "csv:repeated-x.csv", "--t-end", "0.1"],
        files: &[("repeated-x.csv", b"x_m,z_m\n0,0\n1,0\n1,0.01\n")],
        shown: "lines 3-4: 1,0 then 1,0.01",
        code: 2,
        message: "halfcar: invalid value 'csv:repeated-x.csv' for '--road <SPEC>': road csv `repeated-x.csv` line 4: x_m = 1: allowed range is strictly greater than the previous row's x_m = 1 m (see --help)",
    },
    Case {
        id: "short-row",
        class: "row with one field",
        args: &["simulate", "--road", "csv:short-row.csv", "--t-end", "0.1"],
        files: &[("short-row.csv", b"x_m,z_m\n0,0\n1\n")],
        shown: "line 3: 1",
        code: 2,
        message: "halfcar: invalid value 'csv:short-row.csv' for '--road <SPEC>': road csv `short-row.csv` line 3: row of 1 field: allowed is exactly 2 fields, x_m,z_m (see --help)",
    },
    Case {
        id: "long-row",
        class: "row with three fields",
        args: &["simulate", "--road", "csv:long-row.csv", "--t-end", "0.1"],
        files: &[("long-row.csv", b"x_m,z_m\n0,0\n1,2,3\n")],
        shown: "line 3: 1,2,3",
        code: 2,
        message: "halfcar: invalid value 'csv:long-row.csv' for '--road <SPEC>': road csv `long-row.csv` line 3: row of 3 fields: allowed is exactly 2 fields, x_m,z_m (see --help)",
    },
    Case {
        id: "semicolons",
        class: "other separator",
        args: &["simulate", "--road", "csv:semicolons.csv", "--t-end", "0.1"],
        files: &[("semicolons.csv", b"x_m;z_m\n0;0\n1;0\n")],
        shown: "line 1: x_m;z_m",
        code: 2,
        message: "halfcar: invalid value 'csv:semicolons.csv' for '--road <SPEC>': road csv `semicolons.csv` line 1: row of 1 field: allowed is exactly 2 fields, x_m,z_m (see --help)",
    },
    Case {
        id: "wrong-header",
        class: "header with other names (units unknown)",
        args: &[
            "simulate",
            "--road",
            "csv:wrong-header.csv",
            "--t-end",
            "0.1",
        ],
        files: &[("wrong-header.csv", b"x,z\n0,0\n1,0\n")],
        shown: "line 1: x,z",
        code: 2,
        message: "halfcar: invalid value 'csv:wrong-header.csv' for '--road <SPEC>': road csv `wrong-header.csv` line 1: x_m: allowed is a number (got `x`) (see --help)",
    },
    Case {
        id: "swapped-header",
        class: "header in the other order",
        args: &[
            "simulate",
            "--road",
            "csv:swapped-header.csv",
            "--t-end",
            "0.1",
        ],
        files: &[("swapped-header.csv", b"z_m,x_m\n0,0\n1,0\n")],
        shown: "line 1: z_m,x_m",
        code: 2,
        message: "halfcar: invalid value 'csv:swapped-header.csv' for '--road <SPEC>': road csv `swapped-header.csv` line 1: x_m: allowed is a number (got `z_m`) (see --help)",
    },
    Case {
        id: "late-header",
        class: "header after data",
        args: &[
            "simulate",
            "--road",
            "csv:late-header.csv",
            "--t-end",
            "0.1",
        ],
        files: &[("late-header.csv", b"x_m,z_m\n0,0\nx_m,z_m\n1,0\n")],
        shown: "line 3: x_m,z_m",
        code: 2,
        message: "halfcar: invalid value 'csv:late-header.csv' for '--road <SPEC>': road csv `late-header.csv` line 3: x_m: allowed is a number (got `x_m`) (see --help)",
    },
    Case {
        id: "one-row",
        class: "fewer than 2 points",
        args: &["simulate", "--road", "csv:one-row.csv", "--t-end", "0.1"],
        files: &[("one-row.csv", b"x_m,z_m\n0,0\n")],
        shown: "one data row",
        code: 2,
        message: "halfcar: invalid value 'csv:one-row.csv' for '--road <SPEC>': road csv `one-row.csv` with 1 row: allowed is at least 2 rows of x_m,z_m (see --help)",
    },
    Case {
        id: "empty",
        class: "empty file",
        args: &["simulate", "--road", "csv:empty.csv", "--t-end", "0.1"],
        files: &[("empty.csv", b"")],
        shown: "(empty file)",
        code: 2,
        message: "halfcar: invalid value 'csv:empty.csv' for '--road <SPEC>': road csv `empty.csv` with 0 rows: allowed is at least 2 rows of x_m,z_m (see --help)",
    },
    Case {
        id: "missing-file",
        class: "file that does not exist",
        args: &["simulate", "--road", "csv:missing.csv"],
        files: &[],
        shown: "",
        code: 2,
        message: "halfcar: invalid value 'csv:missing.csv' for '--road <SPEC>': road csv `missing.csv`: allowed is a readable file (No such file or directory (os error 2)) (see --help)",
    },
    Case {
        id: "no-path",
        class: "no file named",
        args: &["simulate", "--road", "csv:"],
        files: &[],
        shown: "",
        code: 2,
        message: "halfcar: invalid value 'csv:' for '--road <SPEC>': road csv path: allowed is csv:PATH to a file of x_m,z_m rows (see --help)",
    },
    Case {
        id: "not-utf8",
        class: "not text (invalid UTF-8)",
        args: &["simulate", "--road", "csv:binary.csv"],
        files: &[("binary.csv", b"\xff\xfe")],
        shown: "bytes FF FE",
        code: 2,
        message: "halfcar: invalid value 'csv:binary.csv' for '--road <SPEC>': road csv `binary.csv`: allowed is a readable file (stream did not contain valid UTF-8) (see --help)",
    },
];

#[test]
fn every_bad_profile_is_refused_with_its_line() {
    check_cases(CASES);
}

#[test]
fn a_profile_without_header_is_read() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("p.csv"), "0,0\n1,0.01\n2,0\n").unwrap();
    let args = crate::support::owned(&[
        "simulate",
        "--road",
        "csv:p.csv",
        "--t-end",
        "0.5",
        "--format",
        "summary",
    ]);
    let o = crate::support::run_in(dir.path(), &args, std::time::Duration::from_secs(60));
    crate::support::assert_clean(&args, &o);
    assert_eq!(o.code, Some(0), "{}", o.stderr);
}

#[test]
fn docs_table_lists_every_case() {
    check_doc_section("errors_csv", &render("errors_csv", CASES));
}
