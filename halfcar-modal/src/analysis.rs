//! A complete modal analysis of one model: undamped and damped modes, residual warnings, and the
//! notes a vehicle engineer reads off them.

use halfcar_core::{LinearModel, Params};

use crate::cluster::{CLUSTER_TOLERANCE, Mirror};
use crate::damped::{DampedModes, damped_modes_of};
use crate::error::ModalError;
use crate::kind::{ModeKind, axle_list};
use crate::modes::{UndampedMode, undamped_modes_of};

/// A mode whose relative residual exceeds this is reported with a warning.
pub const RESIDUAL_WARNING: f64 = 1e-9;

/// A wheel whose mass-weighted amplitude in a mode is below this share of the mode's largest is
/// "still" in that mode: road input under it cannot excite the mode.
pub const STILL_WHEEL: f64 = 1e-8;

/// How far (relative) damping may move the hull's highest and the wheels' lowest natural
/// frequency before the notes stop reading the undamped gap between them as an isolation band:
/// Table 1's dampers move them by 4 to 10 %, Cb = 1e5 N·s/m on the 4x4 by 140 %.
pub const DAMPED_SHIFT: f64 = 0.25;

/// Undamped and damped modes of one model, with its layout and parameters.
///
/// ```
/// use halfcar_core::RuntimeModel;
/// use halfcar_modal::ModalAnalysis;
/// let a = ModalAnalysis::of(&RuntimeModel::paper(&[2.38, 0.0, -2.38]).unwrap()).unwrap();
/// assert!(a.warnings().is_empty());
/// assert!(a.notes().iter().any(|n| n.starts_with("Axle 2 sits at the centre of gravity")));
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ModalAnalysis {
    /// Axle positions, m from the centre of gravity, front positive.
    pub positions: Vec<f64>,
    /// The model's parameters.
    pub params: Params,
    /// Undamped modes, ascending in frequency.
    pub undamped: Vec<UndampedMode>,
    /// Damped modes and real eigenvalues.
    pub damped: DampedModes,
    /// Whether the layout and parameters are symmetric front to rear.
    pub mirror_symmetric: bool,
}

impl ModalAnalysis {
    /// Runs both eigenproblems on `model`.
    pub fn of(model: &impl LinearModel) -> Result<Self, ModalError> {
        let matrices = model.matrices();
        Ok(ModalAnalysis {
            positions: model.positions().to_vec(),
            params: model.params(),
            undamped: undamped_modes_of(&matrices)?,
            damped: damped_modes_of(&matrices)?,
            mirror_symmetric: Mirror::of(
                matrices.dofs(),
                &[&matrices.mass, &matrices.stiffness, &matrices.damping],
            )
            .is_some(),
        })
    }

    /// The largest relative residual over every mode.
    pub fn max_residual(&self) -> f64 {
        let u = self.undamped.iter().map(|m| m.residual);
        let d = self.damped.pairs.iter().map(|m| m.residual);
        let r = self.damped.real.iter().map(|m| m.residual);
        u.chain(d).chain(r).fold(0.0, f64::max)
    }

    /// One line per mode whose residual exceeds [`RESIDUAL_WARNING`].
    pub fn warnings(&self) -> Vec<String> {
        let mut out = Vec::new();
        let warn = |what: String, r: f64, out: &mut Vec<String>| {
            if r.is_nan() || r > RESIDUAL_WARNING {
                out.push(format!(
                    "{what}: relative residual {r:.2e} exceeds {RESIDUAL_WARNING:.0e}; its frequency and shape may be inaccurate"
                ));
            }
        };
        for (i, m) in self.undamped.iter().enumerate() {
            warn(format!("undamped mode {}", i + 1), m.residual, &mut out);
        }
        for (i, m) in self.damped.pairs.iter().enumerate() {
            warn(format!("damped mode {}", i + 1), m.residual, &mut out);
        }
        for (i, m) in self.damped.real.iter().enumerate() {
            warn(format!("real eigenvalue {}", i + 1), m.residual, &mut out);
        }
        out
    }

    /// Undamped modes (0-based) in which wheel `axle` (0-based) stays still, so that road input
    /// under that axle cannot excite them (its modal force `Kw_i φ_wi` vanishes).
    ///
    /// ```
    /// use halfcar_core::RuntimeModel;
    /// let a = halfcar_modal::ModalAnalysis::of(&RuntimeModel::paper(&[2.38, 0.0, -2.38]).unwrap()).unwrap();
    /// let still: Vec<String> = a.unexcitable_by(1).iter().map(|&k| a.undamped[k].kind.to_string()).collect();
    /// assert_eq!(still, ["pitch", "wheel-hop (axles 1, 3, out of phase: 1 against 3)"]);
    /// ```
    pub fn unexcitable_by(&self, axle: usize) -> Vec<usize> {
        let sqrt_mw = self.params.mw[axle].sqrt();
        (0..self.undamped.len())
            .filter(|&k| {
                let s = &self.undamped[k].shape;
                s.wheels[axle].abs() * sqrt_mw <= STILL_WHEEL * self.largest_weighted(k)
            })
            .collect()
    }

    /// The largest mass-weighted component `|φ_j| √m_j` of undamped mode `k`.
    fn largest_weighted(&self, k: usize) -> f64 {
        let s = self.undamped[k].shape.to_vec();
        let m = self.mass_diagonal();
        (0..s.len())
            .map(|j| s[j].abs() * m[j].sqrt())
            .fold(0.0, f64::max)
    }

    /// Undamped modes (0-based) in which axle `axle`'s wheel stays still and its suspension is
    /// not deflected either: the axle carries no force, so the mode is exactly a mode of the
    /// vehicle without it (the 6x6's pitch mode is the 4x4's).
    pub fn idle_axle_modes(&self, axle: usize) -> Vec<usize> {
        let l = self.positions[axle];
        let sqrt_mw = self.params.mw[axle].sqrt();
        self.unexcitable_by(axle)
            .into_iter()
            .filter(|&k| {
                let s = &self.undamped[k].shape;
                let largest = self.largest_weighted(k);
                (s.hull_at(l) - s.wheels[axle]).abs() * sqrt_mw <= STILL_WHEEL * largest
            })
            .collect()
    }

    /// Pitch moment on the hull of each axle's suspension spring in undamped mode `k`,
    /// `-l_i Kb_i (φ_b + l_i φ_θ - φ_wi)` (N·m per unit modal amplitude).
    ///
    /// ```
    /// use halfcar_core::RuntimeModel;
    /// let a = halfcar_modal::ModalAnalysis::of(&RuntimeModel::paper(&[2.38, 0.0, -2.38]).unwrap()).unwrap();
    /// assert_eq!(a.spring_moments(0)[1], 0.0); // the centre axle has no lever
    /// ```
    #[track_caller]
    pub fn spring_moments(&self, k: usize) -> Vec<f64> {
        let s = &self.undamped[k].shape;
        self.positions
            .iter()
            .enumerate()
            .map(|(i, &l)| -l * self.params.kb[i] * (s.hull_at(l) - s.wheels[i]))
            .collect()
    }

    /// Observations drawn from the layout and the modes, one sentence or two each.
    pub fn notes(&self) -> Vec<String> {
        let mut notes = Vec::new();
        let scale = self.positions.iter().map(|l| l.abs()).fold(0.0, f64::max);
        for (i, &l) in self.positions.iter().enumerate() {
            let still = self.unexcitable_by(i);
            let list = self.mode_list(&still);
            if l.abs() <= 1e-12 * scale {
                let idle = self.idle_axle_modes(i);
                let mut note = format!(
                    "Axle {a} sits at the centre of gravity (l = 0 m): its spring and damper have no pitch lever, so they put no moment on the hull (l_{a}·F_{a} = 0 in the pitch equation).",
                    a = i + 1
                );
                if !idle.is_empty() && idle == still {
                    note.push_str(&format!(
                        " Road input at this axle cannot excite {list}: its wheel stays still and its spring and damper carry no force in them, so these modes are exactly those of the vehicle without axle {}.",
                        i + 1
                    ));
                } else {
                    if !still.is_empty() {
                        note.push_str(&format!(
                            " Road input at this axle cannot excite {list}: its wheel stays still in them."
                        ));
                    }
                    if !idle.is_empty() {
                        note.push_str(&format!(
                            " In {} its spring and damper carry no force at all, so these modes are exactly those of the vehicle without axle {}.",
                            self.mode_list(&idle),
                            i + 1
                        ));
                    }
                }
                notes.push(note);
            } else if !still.is_empty() {
                notes.push(format!(
                    "Road input at axle {} cannot excite {list}: its wheel stays still in them.",
                    i + 1
                ));
            }
        }
        if self.mirror_symmetric {
            notes.push(
                "The layout and parameters are symmetric front to rear: every mode is either even (front and rear move alike: bounce, even wheel patterns) or odd (front against rear: pitch, odd wheel patterns), so bounce and pitch never mix.".into(),
            );
        } else {
            let p = &self.params;
            let kl: f64 = self.positions.iter().zip(&p.kb).map(|(l, k)| l * k).sum();
            notes.push(format!(
                "The layout is not symmetric front to rear: Σ Kb_i l_i = {} N couples bounce and pitch through the springs, so hull modes mix both.",
                halfcar_core::error::Num::sig(kl, 5)
            ));
        }
        let omegas: Vec<nalgebra::Complex<f64>> =
            self.undamped.iter().map(|m| m.omega.into()).collect();
        for group in crate::cluster::clusters(&omegas)
            .into_iter()
            .filter(|g| g.len() > 1)
        {
            notes.push(format!(
                "Undamped modes {} share f = {:.5} Hz (equal to {:.0e} relative): any combination of their shapes is a mode too; the shapes listed are a canonical basis{}.",
                axle_list(&group),
                self.undamped[group[0]].frequency_hz,
                CLUSTER_TOLERANCE,
                if self.mirror_symmetric { ", each even or odd" } else { "" }
            ));
        }
        let hull = self
            .undamped
            .iter()
            .filter(|m| matches!(m.kind, ModeKind::Bounce | ModeKind::Pitch));
        let hop = self
            .undamped
            .iter()
            .filter(|m| matches!(m.kind, ModeKind::WheelHop { .. }));
        let hull_max = hull.map(|m| m.frequency_hz).fold(f64::NAN, f64::max);
        let hop_min = hop.map(|m| m.frequency_hz).fold(f64::NAN, f64::min);
        if hull_max.is_finite() && hop_min.is_finite() {
            notes.push(self.isolation_note(hull_max, hop_min));
        }
        if self.damped.real.is_empty() {
            notes.push("No real eigenvalues: every mode oscillates (none is overdamped).".into());
        } else {
            notes.push(format!(
                "{} real eigenvalue(s): overdamped motion that decays without oscillating.",
                self.damped.real.len()
            ));
        }
        notes
    }

    /// The band between the hull modes (up to `hull_max` Hz, undamped) and wheel hop (from
    /// `hop_min` Hz): isolated from the hull where the damped modes keep those frequencies
    /// (within [`DAMPED_SHIFT`]), said with the damped table's `f_n` where damping moves them or
    /// stops the wheels oscillating (heavy dampers tie the wheels to the hull: the hull then
    /// rides on the tyres, 2.24 Hz for the 4x4 with Cb = 1e5 N·s/m, inside the undamped gap).
    fn isolation_note(&self, hull_max: f64, hop_min: f64) -> String {
        let share = |m: &crate::DampedMode| m.energy.bounce + m.energy.pitch;
        let f = |m: &crate::DampedMode| m.natural_frequency_hz;
        let pairs = &self.damped.pairs;
        let damped_hull = pairs
            .iter()
            .filter(|m| share(m) >= 0.5)
            .map(f)
            .fold(f64::NAN, f64::max);
        let damped_hop = pairs
            .iter()
            .filter(|m| share(m) < 0.5)
            .map(f)
            .fold(f64::NAN, f64::min);
        let kept = |damped: f64, undamped: f64| (damped / undamped - 1.0).abs() <= DAMPED_SHIFT;
        if kept(damped_hull, hull_max) && kept(damped_hop, hop_min) {
            return format!(
                "Hull modes end at {hull_max:.3} Hz and wheel hop starts at {hop_min:.3} Hz (ratio {:.1}): road content between them is isolated from the hull.",
                hop_min / hull_max
            );
        }
        let hull = if damped_hull.is_finite() {
            format!("the hull modes reach {damped_hull:.3} Hz (f_n, damped table)")
        } else {
            "no hull mode oscillates".to_string()
        };
        let wheels = if damped_hop.is_finite() {
            format!("wheel hop starts at {damped_hop:.3} Hz")
        } else {
            format!(
                "no wheel mode oscillates ({} real eigenvalues: the wheels' motion is overdamped)",
                self.damped.real.len()
            )
        };
        format!(
            "Undamped, hull modes end at {hull_max:.3} Hz and wheel hop starts at {hop_min:.3} Hz, but the dampers move them: {hull} and {wheels}, so the undamped gap is not a band where road content is isolated from the hull."
        )
    }

    /// `mass` diagonal over `[Zb, θ, Zw..]`.
    fn mass_diagonal(&self) -> Vec<f64> {
        let mut m = vec![self.params.mb, self.params.iy];
        m.extend_from_slice(&self.params.mw);
        m
    }

    /// "mode 1 (pitch, 0.977 Hz) and mode 4 (...)".
    fn mode_list(&self, modes: &[usize]) -> String {
        let items: Vec<String> = modes
            .iter()
            .map(|&k| {
                let m = &self.undamped[k];
                format!("mode {} ({}, {:.3} Hz)", k + 1, m.kind, m.frequency_hz)
            })
            .collect();
        match items.len() {
            0 => "no mode".into(),
            1 => items[0].clone(),
            n => format!("{} and {}", items[..n - 1].join(", "), items[n - 1]),
        }
    }
}
