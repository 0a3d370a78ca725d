//! `index.html`: the whole report as one self-contained page (figures inline as SVG, no scripts,
//! no network): claims, tables, figures, the sweep and its explanation, model and assumptions.

use std::fmt::Write;

use halfcar_paper::Reproduction;
use halfcar_paper::judge::explain;

use super::figures::Figure;
use super::tables::{case_cells, timescale_cells};

/// Escapes `&`, `<`, `>` and `"` for HTML text and attributes.
///
/// ```
/// assert_eq!(halfcar_cli::paper::render::html::escape("a < b & \"c\""), "a &lt; b &amp; &quot;c&quot;");
/// ```
pub fn escape(text: &str) -> String {
    let mut s = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => s.push_str("&amp;"),
            '<' => s.push_str("&lt;"),
            '>' => s.push_str("&gt;"),
            '"' => s.push_str("&quot;"),
            c => s.push(c),
        }
    }
    s
}

/// An SVG document as an element to inline: without an XML declaration.
fn inline_svg(doc: &str) -> &str {
    let doc = doc.trim_start();
    match doc.strip_prefix("<?xml") {
        Some(rest) => rest
            .split_once("?>")
            .map_or(doc, |(_, body)| body.trim_start()),
        None => doc,
    }
}

const STYLE: &str = "body{font-family:system-ui,sans-serif;max-width:980px;margin:2em auto;\
padding:0 1em;line-height:1.45;color:#222}table{border-collapse:collapse;margin:1em 0;\
font-size:0.9em}th,td{border:1px solid #ccc;padding:0.25em 0.5em;text-align:right}\
th{background:#f3f3f3}td.l,th.l{text-align:left}.holds{color:#106b21;font-weight:bold}\
.fails{color:#b00020;font-weight:bold}figure{margin:1.5em 0}figure svg{max-width:100%;\
height:auto}figcaption{font-style:italic}pre{background:#f7f7f7;padding:0.5em;overflow:auto;\
font-size:0.8em}code{background:#f3f3f3}details summary{cursor:pointer}";

/// The page; `figures` are the report's figures with their SVG documents, in order, and `png`
/// whether a PNG was written beside each.
pub fn page(r: &Reproduction, figures: &[(&Figure, &str)], png: bool) -> String {
    let mut s = String::new();
    let _ = write!(
        s,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>halfcar: the paper reproduced</title>\n<style>{STYLE}</style>\n</head>\n<body>\n"
    );
    s.push_str(
        "<h1>Effects of the number of axles on vehicle behaviour traversing bump terrain — \
         reproduced</h1>\n<p>De Carvalho, Caldeira, da Costa Neto &amp; Campos (CNMAC 2017) \
         simulate a longitudinal half-car with 2, 3 and 4 axles (the 4x4, 6x6 and 8x8 of their \
         Table 1) crossing a 0.1 m step at 10, 40 and 60 km/h. This page is what \
         <code>halfcar paper</code> computes from the same model: the nine cases, the six \
         figures, each claim of the paper judged against the numbers, and a speed sweep.</p>\n",
    );
    let _ = writeln!(
        s,
        "<p>Integration: classic RK4 as in the paper, dt = {} s, t = 0..10 s, steps split where a \
         wheel meets the step; the exact (matrix-exponential) solution runs beside every case, and \
         the largest RK4-exact difference over the nine cases, compared at every sample, is \
         {:.1e} m in bounce and {:.1e} rad in pitch. That is the integration error: every \
         verdict below counts two numbers as different only beyond it (twice it, one for each \
         run), and an identity holds to within it.</p>",
        r.settings.dt, r.resolution.bounce, r.resolution.pitch
    );
    s.push_str("<h2 id=\"claims\">The paper's claims</h2>\n");
    claims(&mut s, r);
    s.push_str("<h2 id=\"cases\">The nine cases</h2>\n");
    cases(&mut s, r);
    s.push_str("<h2 id=\"figures\">Figures 1-6</h2>\n");
    for (f, doc) in figures.iter().filter(|(f, _)| f.stem != "sweep") {
        figure(&mut s, f, doc, png);
    }
    s.push_str("<h2 id=\"sweep\">Beyond the paper: speed sweep</h2>\n");
    for (f, doc) in figures.iter().filter(|(f, _)| f.stem == "sweep") {
        figure(&mut s, f, doc, png);
    }
    sweep(&mut s, r);
    model(&mut s);
    files(&mut s, figures, png);
    s.push_str("</body>\n</html>\n");
    s
}

/// Links to the figure's files: its SVG, and its PNG when `png` (written only then).
fn figure_links(stem: &str, png: bool) -> String {
    let mut links = format!("<a href=\"{stem}.svg\">{stem}.svg</a>");
    if png {
        let _ = write!(links, ", <a href=\"{stem}.png\">{stem}.png</a>");
    }
    links
}

fn figure(s: &mut String, f: &Figure, doc: &str, png: bool) {
    let _ = writeln!(
        s,
        "<figure id=\"{stem}\">\n{svg}\n<figcaption>{caption} {description} \
         ({links})</figcaption>\n</figure>",
        stem = f.stem,
        svg = inline_svg(doc),
        caption = escape(&f.caption),
        description = escape(&f.description),
        links = figure_links(&f.stem, png),
    );
}

fn claims(s: &mut String, r: &Reproduction) {
    let held = r.claims.iter().filter(|c| c.holds).count();
    let _ = writeln!(
        s,
        "<p>{held} of {} claims hold. Each is judged strictly, for every configuration and speed \
         the paper names; where the model does not bear a claim out, it is marked as failing. \
         The deciding numbers are in <a href=\"claims.json\">claims.json</a> and below each \
         claim.</p>",
        r.claims.len()
    );
    s.push_str(
        "<table>\n<tr><th class=\"l\">id</th><th class=\"l\">verdict</th><th class=\"l\">the \
         paper says</th><th class=\"l\">the computation shows</th></tr>\n",
    );
    for c in &r.claims {
        let numbers = serde_json::to_string_pretty(&c.numbers).unwrap_or_default();
        let _ = writeln!(
            s,
            "<tr id=\"{id}\"><td class=\"l\"><code>{id}</code></td><td class=\"l {class}\">{verdict}\
             </td><td class=\"l\">{claim} <small>({source})</small></td><td class=\"l\">{finding}\
             <details><summary>numbers</summary><pre>{numbers}</pre></details></td></tr>",
            id = c.id,
            class = if c.holds { "holds" } else { "fails" },
            verdict = if c.holds { "holds" } else { "does not hold" },
            claim = escape(c.claim),
            source = escape(c.source),
            finding = escape(&c.finding),
            numbers = escape(&numbers),
        );
    }
    s.push_str("</table>\n");
}

fn cases(s: &mut String, r: &Reproduction) {
    s.push_str(
        "<p>Peaks over t = 0..10 s (<a href=\"summary.json\">summary.json</a>, \
         <a href=\"summary.md\">summary.md</a>). Bounce at the centre of gravity, up positive; \
         pitch nose up positive.</p>\n<table>\n<tr><th class=\"l\">vehicle</th><th>speed \
         (km/h)</th><th>max bounce (m)</th><th>at t (s)</th><th>max pitch (rad)</th><th>min \
         pitch (rad)</th><th>max |pitch| (rad)</th><th>at t (s)</th><th>max |bounce accel| \
         (m/s²)</th><th>|RK4 − exact| bounce (m)</th><th>|RK4 − exact| pitch (rad)</th></tr>\n",
    );
    for c in &r.cases {
        row(s, c.case.layout.name(), &case_cells(c));
    }
    s.push_str("</table>\n");
}

/// A table row: `first` left-aligned, then `cells`.
fn row(s: &mut String, first: &str, cells: &[String]) {
    let _ = write!(s, "<tr><td class=\"l\">{first}</td>");
    for c in cells {
        let _ = write!(s, "<td>{c}</td>");
    }
    s.push_str("</tr>\n");
}

fn sweep(s: &mut String, r: &Reproduction) {
    s.push_str("<h3>Why the pitch peaks where it does</h3>\n");
    for p in explain::pitch_peak(&r.sweep, &r.timescales, &r.resolution) {
        let _ = writeln!(s, "<p>{}</p>", escape(&p));
    }
    s.push_str(
        "<table>\n<tr><th class=\"l\">vehicle</th><th>wheelbase l₁ − l_N (m)</th><th>pitch f \
         (Hz)</th><th>pitch T (s)</th><th>pitch ζ</th><th>bounce f (Hz)</th><th>bounce ζ</th>\
         <th>speed where τ = T/2 (km/h)</th><th>largest pitch at (km/h)</th><th>τ at its top \
         speed (s)</th><th>τ/T there</th><th>front swing peaks after t_p (s)</th><th>speed where \
         the first rear wheel arrives at t_p (km/h)</th></tr>\n",
    );
    for (t, sw) in r.timescales.iter().zip(&r.sweep) {
        let (_, hi) = sw.pitch_plateau_kmh(&r.resolution);
        let at = sw
            .at(halfcar_core::from_kmh(hi))
            .expect("the plateau is on the sweep");
        let mut cells = timescale_cells(t, sw, &r.resolution);
        // After where the pitch is largest: the wheelbase delay at its top speed, and over T.
        cells.splice(
            8..8,
            [
                format!("{:.3}", at.wheelbase_delay),
                format!("{:.2}", at.wheelbase_delay / t.pitch_period),
            ],
        );
        row(s, t.vehicle.name(), &cells);
    }
    s.push_str(
        "</table>\n<p>Frequencies are the undamped natural frequencies of the hull-pitch and \
         hull-bounce modes (<code>K φ = ω² M φ</code>, halfcar-modal); ζ is the damping ratio of \
         the same mode from the eigenvalues of the state matrix; τ = (l₁ − l_N)/v is the \
         wheelbase delay; t_p is the time from the front wheel's step to the peak of the pitch it \
         causes alone. The numbers of the sweep are in \
         <a href=\"sweep.json\">sweep.json</a> and <a href=\"sweep.csv\">sweep.csv</a>.</p>\n",
    );
}

fn model(s: &mut String) {
    s.push_str(
        "<h2 id=\"model\">Model and assumptions</h2>\n\
<p>A rigid hull of mass m_b and pitch inertia I_y (bounce Z_b at the centre of gravity, up \
positive; pitch θ, nose up positive) rides on N independent passive suspensions (spring K_b, \
damper C_b) and wheels (mass m_w, tyre spring K_w, no tyre damping) at distances l_i from the \
centre of gravity, front positive. Roll is not modelled; the terrain is rigid; springs and \
dampers are linear. Displacements are measured from static equilibrium (gravity drops out), \
which is the initial state. With F_i = K_b (Z_b + l_i θ − Z_wi) + C_b (Ż_b + l_i θ̇ − Ż_wi):</p>\n\
<pre>m_b Z̈_b = −Σ F_i\nI_y θ̈   = −Σ l_i F_i\nm_w Z̈_wi = F_i − K_w (Z_wi − z_ri)\n\
z_r1(t) = 0.1 m for t ≥ 1 s, else 0\nz_ri(t) = z_r1(t − τ_i),   τ_i = (l_1 − l_i)/v</pre>\n\
<p>Table 1: m_b = 11 000 kg, I_y = 57 499.2 kg·m², K_b = 200 000 N/m, C_b = 28 000 N·s/m, \
K_w = 1 250 000 N/m, m_w = 190 kg; l = 2.38, 0.79, −0.79, −2.38 m. The 8x8 uses all four \
positions, the 6x6 uses l_1, 0 (the centre of gravity) and l_4, the 4x4 uses l_1 and l_4.</p>\n\
<p><b>Two typos of the seed text, and how halfcar reads them.</b></p>\n<ol>\n\
<li>In equations (1)-(3) the inertia terms carry a single dot (m_b Ż_b, I_y θ̇, m_wi Ż_wi), \
which would make them first-order equations with the damping terms beside them. They are \
Newton's second law: halfcar reads every inertia term as a <em>second</em> derivative, \
m_b Z̈_b, I_y θ̈, m_wi Z̈_wi.</li>\n\
<li>Equation (6) reads z_ri(t) = z_r1(t + τ_i) with τ_i = (l_1 − l_i)/v ≥ 0 (eq. 4). With a \
plus sign a rear wheel would meet the step <em>before</em> the front one. halfcar reads \
z_ri(t) = z_r1(t − τ_i): wheel i meets the step τ_i after the front wheel, at \
t = 1 s + (l_1 − l_i)/v.</li>\n</ol>\n\
<p>Also read as meant: “Z − r1(t)” in eq. (5) is z_r1(t), the step of height h = 0.1 m; \
“I_C.G.” in Table 1 is l_C.G. = 0, the position of the centre of gravity. The step is an \
instantaneous rise of the road under the tyre spring (no tyre envelope), and the tyre is a \
linear spring that never leaves the ground.</p>\n",
    );
}

fn files(s: &mut String, figures: &[(&Figure, &str)], png: bool) {
    s.push_str(
        "<h2 id=\"files\">Files</h2>\n<ul>\n<li><a href=\"summary.json\">summary.json</a>, \
         <a href=\"summary.md\">summary.md</a>: the nine cases</li>\n<li><a \
         href=\"claims.json\">claims.json</a>: every claim, its verdict and its numbers</li>\n\
         <li><a href=\"sweep.json\">sweep.json</a>, <a href=\"sweep.csv\">sweep.csv</a>: the \
         speed sweep</li>\n",
    );
    for (f, _) in figures {
        let _ = writeln!(
            s,
            "<li>{}: {}</li>",
            figure_links(&f.stem, png),
            escape(&f.caption)
        );
    }
    s.push_str(
        "</ul>\n<p>Made by <code>cargo run --release -p halfcar-cli -- paper --out \
         paper-output</code>.</p>\n",
    );
}

#[cfg(test)]
mod tests {
    #[test]
    fn png_links_only_when_pngs_are_written() {
        assert_eq!(
            super::figure_links("sweep", true),
            "<a href=\"sweep.svg\">sweep.svg</a>, <a href=\"sweep.png\">sweep.png</a>"
        );
        assert_eq!(
            super::figure_links("sweep", false),
            "<a href=\"sweep.svg\">sweep.svg</a>"
        );
    }
}
