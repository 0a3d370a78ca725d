//! Every chart the CLI draws, parsed back (roxmltree): titles and legends inside the canvas and
//! off the data, every series inside its plot area, marker labels clear of marker lines, tick
//! labels readable (>= 14 px) with one number of decimals per linear axis, log axes labelled at
//! every decade. `HALFCAR_BLESS_GALLERY=1` also renders them to `docs/gallery/*.png`.

use std::path::Path;

use halfcar_cli::plot::{TICK_PX, svg_to_png, text_width};

use crate::support::{halfcar_in, workspace_root};

/// A box, px: left, top, right, bottom.
#[derive(Clone, Copy, Debug)]
struct Bounds(f64, f64, f64, f64);

impl Bounds {
    fn overlaps(&self, o: &Bounds) -> bool {
        self.0 < o.2 && o.0 < self.2 && self.1 < o.3 && o.1 < self.3
    }
    fn inside(&self, o: &Bounds, slack: f64) -> bool {
        self.0 >= o.0 - slack
            && self.1 >= o.1 - slack
            && self.2 <= o.2 + slack
            && self.3 <= o.3 + slack
    }
}

fn num(n: roxmltree::Node, attr: &str) -> f64 {
    n.attribute(attr)
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("{attr} of {n:?}"))
}

/// The box of a text element, from its anchor, size, baseline shift (`dy`, as plotters writes
/// it) and [`text_width`] (the estimate the layout used; DejaVu Sans is narrower).
fn text_bounds(t: roxmltree::Node) -> Bounds {
    let (x, y, px) = (num(t, "x"), num(t, "y"), num(t, "font-size"));
    let dy = t.attribute("dy").map_or(0.0, |d| {
        let (v, unit_px) = if let Some(v) = d.strip_suffix("em") {
            (v, px)
        } else if let Some(v) = d.strip_suffix("ex") {
            (v, px / 2.0) // as resvg reads it
        } else {
            (d, 1.0)
        };
        v.parse::<f64>().unwrap_or_else(|_| panic!("dy {d}")) * unit_px
    });
    let w = text_width(text_of(t), px);
    let left = match t.attribute("text-anchor") {
        Some("middle") => x - w / 2.0,
        Some("end") => x - w,
        _ => x,
    };
    let baseline = y + dy;
    Bounds(left, baseline - px, left + w, baseline + 0.25 * px)
}

/// The text of a text element, without the line breaks plotters writes around it.
fn text_of<'a>(t: roxmltree::Node<'a, '_>) -> &'a str {
    t.text().unwrap_or("").trim()
}

/// The points of a `polyline`, scaled by the `scale(k)` transforms of its groups.
fn points(line: roxmltree::Node) -> Vec<(f64, f64)> {
    let k: f64 = line
        .ancestors()
        .filter_map(|a| a.attribute("transform"))
        .map(|t| {
            t.strip_prefix("scale(")
                .and_then(|t| t.strip_suffix(')'))
                .and_then(|t| t.parse::<f64>().ok())
                .unwrap_or_else(|| panic!("transform {t}"))
        })
        .product();
    line.attribute("points")
        .unwrap_or("")
        .split_whitespace()
        .map(|pair| {
            let (x, y) = pair.split_once(',').expect("x,y");
            (
                k * x.parse::<f64>().expect("x"),
                k * y.parse::<f64>().expect("y"),
            )
        })
        .collect()
}

/// The box of a `rect`.
fn rect_bounds(r: roxmltree::Node) -> Bounds {
    Bounds(
        num(r, "x"),
        num(r, "y"),
        num(r, "x") + num(r, "width"),
        num(r, "y") + num(r, "height"),
    )
}

/// The box around every line, polyline and circle under `n` (texts left out).
fn shapes_bounds(n: roxmltree::Node) -> Bounds {
    let mut b = Bounds(f64::MAX, f64::MAX, f64::MIN, f64::MIN);
    let mut add = |x: f64, y: f64, r: f64| {
        b = Bounds(
            b.0.min(x - r),
            b.1.min(y - r),
            b.2.max(x + r),
            b.3.max(y + r),
        );
    };
    for d in n.descendants() {
        match d.tag_name().name() {
            "polyline" => points(d).into_iter().for_each(|(x, y)| add(x, y, 0.0)),
            "line" => {
                add(num(d, "x1"), num(d, "y1"), 0.0);
                add(num(d, "x2"), num(d, "y2"), 0.0);
            }
            "circle" => add(num(d, "cx"), num(d, "cy"), num(d, "r")),
            _ => {}
        }
    }
    b
}

fn class_is(n: &roxmltree::Node, class: &str) -> bool {
    n.attribute("class")
        .is_some_and(|c| c.split(' ').any(|c| c == class))
}

/// The groups of class `class` under `n`.
fn parts<'a, 'i>(
    n: roxmltree::Node<'a, 'i>,
    class: &'a str,
) -> impl Iterator<Item = roxmltree::Node<'a, 'i>> {
    n.descendants()
        .filter(move |d| d.has_tag_name("g") && class_is(d, class))
}

/// The texts in the groups of class `class` under `n`.
fn texts<'a, 'i>(
    n: roxmltree::Node<'a, 'i>,
    class: &'a str,
) -> impl Iterator<Item = roxmltree::Node<'a, 'i>> {
    parts(n, class).flat_map(|g| g.descendants().filter(|t| t.has_tag_name("text")))
}

/// Every chart's SVG: (name, document), from one run of each plotting command in `dir`.
fn charts(dir: &Path) -> Vec<(String, String)> {
    let runs: &[&[&str]] = &[
        &[
            "simulate",
            "--vehicle",
            "vehicles/6x6.toml",
            "--road",
            "bump:h=0.08,length=1.5,t=1",
            "--plot",
            "simulate.svg",
            "-o",
            "run.csv",
        ],
        &[
            "frf",
            "--vehicle",
            "8x8",
            "--speed",
            "40",
            "--plot",
            "frf.svg",
            "-o",
            "frf.csv",
        ],
        &[
            "ride",
            "--vehicle",
            "4x4",
            "--road",
            "iso8608:D",
            "--speed",
            "40",
            "--seat",
            "1.2",
            "--length",
            "400",
            "--out",
            "ride",
        ],
        &["ride-limit", "--vehicle", "8x8", "--out", "ride-limit"],
        &[
            "shock-limit",
            "--vehicle",
            "8x8",
            "--seat",
            "1.2",
            "--out",
            "shock-limit",
        ],
        &[
            "speed-table",
            "--vehicle",
            "8x8",
            "--seat",
            "1.2",
            "--out",
            "speed-table",
        ],
        &[
            "optimise",
            "--vehicle",
            "4x4",
            "--starts",
            "2",
            "--out",
            "optimise",
        ],
        &[
            "optimise",
            "--vehicle",
            "4x4",
            "--road",
            "iso8608:C,length=600",
            "--speed",
            "60",
            "--starts",
            "2",
            "--out",
            "optimise-rms",
        ],
        &[
            "optimise",
            "--vehicle",
            "4x4",
            "--road",
            "iso8608:C,length=600",
            "--speed",
            "60",
            "--front",
            "accel_wk_rms,tyre_load_rms",
            "--points",
            "5",
            "--out",
            "optimise-front",
        ],
        &["paper", "--out", "paper", "--no-png"],
        &["modes", "--vehicle", "8x8", "--out", "modes"],
    ];
    std::fs::create_dir(dir.join("vehicles")).expect("vehicles/");
    std::fs::copy(
        workspace_root().join("vehicles/6x6.toml"),
        dir.join("vehicles/6x6.toml"),
    )
    .expect("6x6.toml");
    for args in runs {
        let o = halfcar_in(dir, args);
        assert!(
            o.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
    let mut found = Vec::new();
    let mut visit = vec![dir.to_path_buf()];
    while let Some(d) = visit.pop() {
        for e in std::fs::read_dir(&d).expect("read dir") {
            let p = e.expect("entry").path();
            if p.is_dir() {
                visit.push(p);
            } else if p.extension().is_some_and(|e| e == "svg") {
                let name = p
                    .strip_prefix(dir)
                    .expect("under dir")
                    .to_string_lossy()
                    .replace(['/', '.'], "-")
                    .trim_end_matches("-svg")
                    .to_string();
                found.push((name, std::fs::read_to_string(&p).expect("svg")));
            }
        }
    }
    found.sort();
    found
}

#[track_caller]
fn check_chart(name: &str, doc: &str) {
    let svg = roxmltree::Document::parse(doc).unwrap_or_else(|e| panic!("{name}: {e}"));
    let root = svg.root_element();
    let canvas = Bounds(0.0, 0.0, num(root, "width"), num(root, "height"));
    let panels: Vec<_> = root.children().filter(|n| class_is(n, "panel")).collect();
    assert!(!panels.is_empty(), "{name}: no panel");
    for (k, panel) in panels.iter().enumerate() {
        let at = format!("{name}, panel {}", k + 1);
        let area = parts(*panel, "plot-area")
            .next()
            .unwrap_or_else(|| panic!("{at}: no plot area"));
        let frame = area
            .descendants()
            .find(|n| n.has_tag_name("rect"))
            .unwrap_or_else(|| panic!("{at}: no plot frame"));
        let plot = rect_bounds(frame);
        // The data: every point inside the plot area (to the 0.1 px the coordinates keep).
        let mut data = Bounds(f64::MAX, f64::MAX, f64::MIN, f64::MIN);
        let mut series = 0;
        for line in parts(*panel, "series").flat_map(|g| g.descendants()) {
            if !line.has_tag_name("polyline") {
                continue;
            }
            series += 1;
            for (x, y) in points(line) {
                let point = Bounds(x, y, x, y);
                assert!(
                    point.inside(&plot, 0.1),
                    "{at}: point {x},{y} outside {plot:?}"
                );
                data = Bounds(data.0.min(x), data.1.min(y), data.2.max(x), data.3.max(y));
            }
        }
        assert!(series > 0, "{at}: no data");
        // Titles, subtitles and the legend: inside the canvas, off the data.
        for t in texts(*panel, "title").chain(texts(*panel, "subtitle")) {
            let b = text_bounds(t);
            assert!(
                b.inside(&canvas, 0.0),
                "{at}: {:?} leaves the canvas {b:?}",
                text_of(t)
            );
            assert!(!b.overlaps(&data), "{at}: {:?} on the data", text_of(t));
        }
        assert!(texts(*panel, "title").count() == 1, "{at}: no title");
        if let Some(legend) = parts(*panel, "legend").next() {
            let b = rect_bounds(
                legend
                    .children()
                    .find(|n| n.has_tag_name("rect"))
                    .expect("legend box"),
            );
            assert!(
                b.inside(&canvas, 0.0),
                "{at}: legend {b:?} leaves the canvas"
            );
            assert!(
                !b.overlaps(&data),
                "{at}: legend {b:?} on the data {data:?}"
            );
            for text in legend.children().filter(|n| n.has_tag_name("text")) {
                assert!(
                    text_bounds(text).inside(&b, 1.0),
                    "{at}: legend text {:?} outside its box",
                    text_of(text)
                );
            }
        }
        // Marker labels never cross a marker line.
        let lines: Vec<Bounds> = parts(*panel, "marker").map(shapes_bounds).collect();
        for label in texts(*panel, "marker-label") {
            let b = text_bounds(label);
            assert!(
                b.inside(&canvas, 0.0),
                "{at}: marker label leaves the canvas"
            );
            for l in &lines {
                let widened = Bounds(l.0 - 1.0, l.1, l.2 + 1.0, l.3);
                assert!(
                    !b.overlaps(&widened),
                    "{at}: {:?} crosses a marker line",
                    text_of(label)
                );
            }
        }
        // Ticks: readable; one number of decimals per linear axis; every decade on a log axis.
        for (axis, range_attr, scale_attr) in [
            ("x", "data-x-range", "data-x-scale"),
            ("y", "data-y-range", "data-y-scale"),
        ] {
            let labels: Vec<roxmltree::Node> = parts(*panel, "axis")
                .filter(|g| class_is(g, axis))
                .flat_map(|g| g.descendants().filter(|t| t.has_tag_name("text")))
                .collect();
            assert!(
                labels.len() >= 2,
                "{at}: {} {axis} tick labels",
                labels.len()
            );
            for l in &labels {
                assert!(
                    num(*l, "font-size") >= TICK_PX.max(14.0),
                    "{at}: small tick label"
                );
                assert!(
                    text_bounds(*l).inside(&canvas, 0.0),
                    "{at}: tick label {:?} leaves the canvas",
                    text_of(*l)
                );
            }
            let texts: Vec<&str> = labels.iter().map(|l| text_of(*l)).collect();
            let (lo, hi) = area
                .attribute(range_attr)
                .and_then(|r| r.split_once(' '))
                .map(|(a, b)| (a.parse::<f64>().expect("lo"), b.parse::<f64>().expect("hi")))
                .expect("range");
            if area.attribute(scale_attr) == Some("log") {
                // What a reader sees: the labels' own numbers.
                let values: Vec<f64> = texts
                    .iter()
                    .map(|t| t.parse().unwrap_or_else(|_| panic!("{at}: label {t}")))
                    .collect();
                for k in (lo.log10().floor() as i32)..=(hi.log10().ceil() as i32) {
                    let decade = 10f64.powi(k);
                    if (lo..=hi).contains(&decade) {
                        assert!(
                            values.iter().any(|v| (v / decade - 1.0).abs() < 1e-9),
                            "{at}: decade {decade} of the {axis} axis has no label: {texts:?}"
                        );
                    }
                }
                for t in &texts {
                    assert!(t.len() <= 6, "{at}: long log label {t}");
                }
            } else {
                let decimals = |t: &str| {
                    t.split_once('.').map_or(0, |(_, d)| {
                        d.trim_end_matches(|c: char| !c.is_ascii_digit()).len()
                    })
                };
                let shown: Vec<usize> = texts
                    .iter()
                    .filter(|t| **t != "0")
                    .map(|t| decimals(t))
                    .collect();
                assert!(
                    shown.windows(2).all(|w| w[0] == w[1]),
                    "{at}: {axis} tick decimals differ: {texts:?}"
                );
            }
        }
    }
}

/// A mode-shape picture: title, subtitle and legend inside the canvas and off the drawing.
#[track_caller]
fn check_picture(name: &str, doc: &str) {
    let svg = roxmltree::Document::parse(doc).unwrap_or_else(|e| panic!("{name}: {e}"));
    let root = svg.root_element();
    let canvas = Bounds(0.0, 0.0, num(root, "width"), num(root, "height"));
    let drawing = shapes_bounds(parts(root, "drawing").next().expect("drawing"));
    assert!(
        drawing.inside(&canvas, 0.0),
        "{name}: drawing {drawing:?} leaves the canvas"
    );
    let mut boxes: Vec<(String, Bounds)> = texts(root, "title")
        .chain(texts(root, "subtitle"))
        .map(|t| (text_of(t).to_string(), text_bounds(t)))
        .collect();
    assert_eq!(texts(root, "title").count(), 1, "{name}: no title");
    let legend = parts(root, "legend").next().expect("legend");
    boxes.push((
        "legend".to_string(),
        rect_bounds(
            legend
                .children()
                .find(|n| n.has_tag_name("rect"))
                .expect("box"),
        ),
    ));
    for (what, b) in boxes {
        assert!(
            b.inside(&canvas, 0.0),
            "{name}: {what:?} leaves the canvas {b:?}"
        );
        assert!(
            !b.overlaps(&drawing),
            "{name}: {what:?} on the drawing {drawing:?}"
        );
    }
}

#[test]
fn every_chart_keeps_titles_legends_and_labels_off_the_data() {
    let dir = tempfile::tempdir().expect("temp dir");
    let charts = charts(dir.path());
    let names: Vec<&str> = charts.iter().map(|(n, _)| n.as_str()).collect();
    for want in [
        "simulate",
        "frf",
        "ride-psd",
        "ride-accel",
        "ride-limit-ride-limit",
        "shock-limit-shock-limit",
        "speed-table-speed-table",
        "optimise-history",
        "optimise-response",
        "optimise-rms-history",
        "optimise-rms-psd",
        "optimise-front-front",
        "paper-figure1",
        "paper-sweep",
    ] {
        assert!(names.contains(&want), "no chart {want} in {names:?}");
    }
    // The mode-shape pictures are drawings of the vehicle, not charts (no axes, no series).
    for (name, doc) in &charts {
        if name.starts_with("modes-mode") {
            check_picture(name, doc);
        } else {
            check_chart(name, doc);
        }
    }
    if std::env::var_os("HALFCAR_BLESS_GALLERY").is_some() {
        let gallery = workspace_root().join("docs/gallery");
        std::fs::create_dir_all(&gallery).expect("docs/gallery");
        for (name, doc) in &charts {
            let keep = [
                "simulate",
                "frf",
                "ride-psd",
                "ride-accel",
                "ride-limit-ride-limit",
                "speed-table-speed-table",
                "optimise-history",
                "optimise-response",
                "optimise-rms-psd",
                "optimise-front-front",
                "paper-figure1",
                "paper-figure2",
                "paper-sweep",
                "modes-mode-1",
                "modes-mode-2",
            ];
            if keep.contains(&name.as_str()) {
                let png = svg_to_png(doc, 1.0).expect("png");
                std::fs::write(gallery.join(format!("{name}.png")), png).expect("write png");
            }
        }
    }
}

#[test]
fn the_gallery_shows_every_chart_it_names() {
    let text =
        std::fs::read_to_string(workspace_root().join("docs/gallery.md")).expect("docs/gallery.md");
    let mut images = 0;
    for part in text.split("](").skip(1) {
        let path = part.split(')').next().unwrap_or("");
        if path.ends_with(".png") {
            images += 1;
            let file = workspace_root().join("docs").join(path);
            let bytes = std::fs::read(&file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
            assert!(bytes.starts_with(b"\x89PNG"), "{path}");
        }
    }
    assert!(images >= 7, "{images} images in docs/gallery.md");
}

/// The checks above fail on what they are there to catch: a legend moved onto the data, a
/// point outside the plot area (5 px from the corner, at the series' tenth-of-a-pixel scale), a
/// tick label set at 12 px, a title wider than the canvas.
#[test]
fn the_chart_checks_refuse_a_legend_on_the_data_a_stray_point_a_small_tick_and_a_wide_title() {
    let dir = tempfile::tempdir().expect("temp dir");
    let o = halfcar_in(dir.path(), &["paper", "--out", "paper", "--no-png"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let doc = std::fs::read_to_string(dir.path().join("paper/figure1.svg")).expect("figure1");
    check_chart("figure1", &doc);
    let legend_at = doc
        .find("<g class=\"legend\">\n<rect x=\"")
        .expect("legend")
        + 27;
    let legend_x_end = legend_at + doc[legend_at..].find('"').expect("x");
    let series_at = doc.find("class=\"series\"").expect("series");
    let points_at = series_at + doc[series_at..].find("points=\"").expect("points") + 8;
    let axis_at = doc.find("class=\"axis x\"").expect("x axis");
    let tick_px_at = axis_at + doc[axis_at..].find("font-size=\"14\"").expect("tick size") + 11;
    let spoilt = [
        format!("{}300{}", &doc[..legend_at], &doc[legend_x_end..]),
        format!("{}50,50 {}", &doc[..points_at], &doc[points_at..]),
        format!("{}12{}", &doc[..tick_px_at], &doc[tick_px_at + 2..]),
        doc.replacen(
            "\nFigure 1: Bounce (10 km/h)\n</text>",
            &format!("\n{}\n</text>", "Figure 1: Bounce ".repeat(8)),
            1,
        ),
    ];
    for (k, bad) in spoilt.iter().enumerate() {
        assert_ne!(bad, &doc, "spoilt version {k} is the original");
        let caught = std::panic::catch_unwind(|| check_chart("spoilt", bad));
        assert!(caught.is_err(), "spoilt version {k} passed the checks");
    }
}

/// The mode-shape check fails on a legend moved onto the drawing and on a title wider than the
/// picture.
#[test]
fn the_picture_checks_refuse_a_legend_on_the_drawing_and_a_wide_title() {
    let dir = tempfile::tempdir().expect("temp dir");
    let o = halfcar_in(dir.path(), &["modes", "--vehicle", "4x4", "--out", "modes"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let doc = std::fs::read_to_string(dir.path().join("modes/mode-1.svg")).expect("mode-1");
    check_picture("mode-1", &doc);
    let legend_at = doc
        .find("<g class=\"legend\">\n<rect x=\"")
        .expect("legend")
        + 27;
    let legend_x_end = legend_at + doc[legend_at..].find('"').expect("x");
    let title_at = doc.find("<g class=\"title\">").expect("title");
    let text_at = title_at + doc[title_at..].find(">\nMode 1").expect("title text") + 2;
    let spoilt = [
        format!("{}300{}", &doc[..legend_at], &doc[legend_x_end..]),
        format!("{}{}", &doc[..text_at], "Mode 1 ".repeat(12)) + &doc[text_at..],
    ];
    for (k, bad) in spoilt.iter().enumerate() {
        assert_ne!(bad, &doc, "spoilt version {k} is the original");
        let caught = std::panic::catch_unwind(|| check_picture("spoilt", bad));
        assert!(caught.is_err(), "spoilt version {k} passed the checks");
    }
}
