//! The reproduction as files: the figures (SVG, and PNG when asked), the data files, `summary.md`
//! and `index.html`. One way through: [`tables`] builds the cells once, [`markdown`] and
//! [`html`] lay them out, [`figures`] draws, [`data`] serialises; only [`write_into`] writes.

pub mod data;
pub mod figures;
pub mod html;
pub mod markdown;
pub mod tables;

use std::path::Path;

use halfcar_paper::Reproduction;
use rayon::prelude::*;

use crate::error::{CliError, CliResult};
use crate::output::interrupt;

/// Writes every file of the report on `r` into `dir`, which must exist (the files are rendered
/// in parallel); with `png`, a PNG beside each SVG figure.
pub fn write_into(r: &Reproduction, dir: &Path, png: bool) -> CliResult {
    let write = |name: &str, bytes: &[u8]| {
        interrupt::check()?;
        std::fs::write(dir.join(name), bytes)
            .map_err(|e| CliError::io(format!("cannot write {name}"), e))
    };
    let figures = figures::all(r);
    let rendered: Vec<(String, String, Option<Vec<u8>>)> = figures
        .par_iter()
        .map(|f| -> CliResult<_> {
            let svg = f
                .svg()
                .map_err(|e| CliError::Failed(format!("{}: {e}", f.stem)))?;
            let png = if png {
                Some(
                    crate::plot::svg_to_png(&svg, figures::PNG_SCALE)
                        .map_err(|e| CliError::Failed(format!("{}: {e}", f.stem)))?,
                )
            } else {
                None
            };
            Ok((f.stem.clone(), svg, png))
        })
        .collect::<CliResult<_>>()?;
    for (stem, svg, png) in &rendered {
        write(&format!("{stem}.svg"), svg.as_bytes())?;
        if let Some(png) = png {
            write(&format!("{stem}.png"), png)?;
        }
    }
    let json = |v: &serde_json::Value| {
        let mut s = serde_json::to_string_pretty(v).expect("JSON values serialise");
        s.push('\n');
        s
    };
    write("summary.json", json(&data::summary_json(r)).as_bytes())?;
    write("summary.md", markdown::summary(r).as_bytes())?;
    write(
        "claims.json",
        json(&data::claims_json(&r.claims)).as_bytes(),
    )?;
    write("sweep.json", json(&data::sweep_json(r)).as_bytes())?;
    write("sweep.csv", data::sweep_csv(r).as_bytes())?;
    let svgs: Vec<(&figures::Figure, &str)> = figures
        .iter()
        .zip(&rendered)
        .map(|(f, (_, svg, _))| (f, svg.as_str()))
        .collect();
    write("index.html", html::page(r, &svgs, png).as_bytes())?;
    Ok(())
}
