//! `speed-table`: both curves in one report, each the number its own command gives.

use crate::support::halfcar_ok;

fn json(args: &[&str]) -> serde_json::Value {
    serde_json::from_str(&halfcar_ok(args)).expect("JSON")
}

const SHOCK: &[&str] = &["--heights", "0.2,0.25,0.3", "--seat", "1.2", "--vmax", "60"];

/// The shock half is `shock-limit`'s report to the bit and the ride half `ride-limit`'s on the
/// same sweep; the CSV has one row per roughness and per height, with the same speeds.
#[test]
fn both_curves_are_their_commands_numbers() {
    let table = json(
        &[
            &["speed-table", "--format", "json", "--roughness", "4,5"][..],
            SHOCK,
        ]
        .concat(),
    );
    let shock = json(&[&["shock-limit", "--format", "json"][..], SHOCK].concat());
    assert_eq!(table["shock"], shock);
    let ride = json(&[
        "ride-limit",
        "--format",
        "json",
        "--roughness",
        "4,5",
        "--seat",
        "1.2",
        "--vmin",
        "5",
        "--vmax",
        "60",
        "--step",
        "1",
    ]);
    assert_eq!(table["ride"], ride);
    let csv = halfcar_ok(
        &[
            &["speed-table", "--format", "csv", "--roughness", "4,5"][..],
            SHOCK,
        ]
        .concat(),
    );
    let rows: Vec<Vec<&str>> = csv.lines().map(|l| l.split(',').collect()).collect();
    assert_eq!(rows[0], ["curve", "input", "unit", "speed_kmh", "bound"]);
    assert_eq!(rows.len(), 1 + 2 + 3);
    for (row, l) in rows[3..].iter().zip(shock["limits"].as_array().unwrap()) {
        assert_eq!(row[0], "shock");
        assert_eq!(
            row[1].parse::<f64>().unwrap(),
            l["height_m"].as_f64().unwrap()
        );
        assert_eq!(row[4], l["bound"].as_str().unwrap());
        match l["speed_kmh"].as_f64() {
            Some(v) => assert_eq!(row[3].parse::<f64>().unwrap(), v),
            None => assert!(row[3].is_empty()),
        }
    }
    for (row, l) in rows[1..3].iter().zip(ride["limits"].as_array().unwrap()) {
        assert_eq!((row[0], row[2]), ("ride", "cm_rms"));
        let v = row[3].parse::<f64>().unwrap();
        assert!(
            (v - l["speed_kmh"].as_f64().unwrap()).abs() < 1e-9,
            "{row:?} {l}"
        );
    }
}

#[test]
fn the_folder_holds_every_format_and_the_figure() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("table");
    halfcar_ok(&[&["speed-table", "--out", out.to_str().unwrap()][..], SHOCK].concat());
    for f in [
        "report.md",
        "report.json",
        "speed-table.csv",
        "speed-table.svg",
    ] {
        assert!(out.join(f).is_file(), "{f}");
    }
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(md.contains("## Ride-limited speed against roughness"));
    assert!(md.contains("## Shock-limited speed against obstacle height"));
    assert!(md.contains("![Ride- and shock-limited speed](speed-table.svg)"));
    let svg = std::fs::read_to_string(out.join("speed-table.svg")).unwrap();
    assert_eq!(svg.matches("class=\"plot-area\"").count(), 2, "two panels");
}

/// `docs/gallery.md` shows the speed table of the 8x8 under its figure: its rows are the
/// command's own, row for row, so the page cannot drift from what the command prints.
#[test]
fn the_gallerys_table_is_the_commands() {
    let md = halfcar_ok(&["speed-table", "--vehicle", "8x8", "--seat", "1.2"]);
    let rows = |text: &str| -> Vec<String> {
        text.lines()
            .filter(|l| l.starts_with('|'))
            .map(str::to_string)
            .collect()
    };
    let gallery =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/gallery.md"))
            .unwrap();
    let section = gallery
        .split("\n## ")
        .find(|s| s.starts_with("`speed-table --out`"))
        .expect("the gallery's speed-table section");
    assert!(section.contains("`halfcar speed-table --vehicle 8x8 --seat 1.2 --out speed-table`"));
    let want = rows(&md);
    assert_eq!(
        want.len(),
        2 * 2 + 7 + 15,
        "two headers, 7 roughnesses, 15 heights"
    );
    assert_eq!(rows(section), want);
}
