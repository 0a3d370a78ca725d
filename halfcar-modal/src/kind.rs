//! What a mode is, read off the share of its kinetic energy in each degree of freedom.

use core::fmt;

/// A mode whose hull bounce, hull pitch or wheels hold at least this share of the kinetic energy
/// is named after them; below it the mode is [`ModeKind::Coupled`].
pub const DOMINANT_SHARE: f64 = 0.8;

/// A wheel takes part in a wheel-hop mode when it holds at least this share of the wheels' energy.
pub const WHEEL_SHARE: f64 = 0.02;

/// Share of a mode's kinetic energy `½ ω² m_j |φ_j|²` in each degree of freedom; the shares sum to 1.
///
/// ```
/// use halfcar_modal::EnergyFractions;
/// let e = EnergyFractions::from_weights(&[3.0, 1.0, 0.0, 0.0]);
/// assert_eq!((e.bounce, e.pitch, e.wheels_total()), (0.75, 0.25, 0.0));
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct EnergyFractions {
    /// Share in hull bounce.
    pub bounce: f64,
    /// Share in hull pitch.
    pub pitch: f64,
    /// Share in each wheel, front to rear.
    pub wheels: Vec<f64>,
}

impl EnergyFractions {
    /// Shares from unnormalised non-negative weights `m_j |φ_j|²` over `[bounce, pitch, wheels..]`.
    #[track_caller]
    pub fn from_weights(weights: &[f64]) -> Self {
        assert!(weights.len() >= 2, "bounce, pitch and the wheels");
        let total: f64 = weights.iter().sum();
        let share = |w: f64| if total > 0.0 { w / total } else { 0.0 };
        EnergyFractions {
            bounce: share(weights[0]),
            pitch: share(weights[1]),
            wheels: weights[2..].iter().map(|&w| share(w)).collect(),
        }
    }

    /// Share in all the wheels together.
    pub fn wheels_total(&self) -> f64 {
        self.wheels.iter().sum()
    }
}

/// How the wheels of a wheel-hop mode move relative to one another.
#[derive(Clone, Debug, PartialEq)]
pub enum WheelPhase {
    /// One wheel only.
    Single,
    /// All taking part move the same way.
    InPhase,
    /// Two groups in opposition, 0-based axle indices.
    OutOfPhase {
        /// Axles moving with the dominant wheel.
        with: Vec<usize>,
        /// Axles moving against it.
        against: Vec<usize>,
    },
}

/// The kind of a mode.
///
/// Displayed as the reports spell it:
///
/// ```
/// use halfcar_modal::{ModeKind, WheelPhase};
/// assert_eq!(ModeKind::Bounce.to_string(), "bounce");
/// let hop = ModeKind::WheelHop { axles: vec![0, 1, 2, 3], phase: WheelPhase::InPhase };
/// assert_eq!(hop.to_string(), "wheel-hop (axles 1-4, in phase)");
/// let hop = ModeKind::WheelHop {
///     axles: vec![0, 1, 2, 3],
///     phase: WheelPhase::OutOfPhase { with: vec![0, 3], against: vec![1, 2] },
/// };
/// assert_eq!(hop.to_string(), "wheel-hop (axles 1-4, out of phase: 1, 4 against 2-3)");
/// let c = ModeKind::Coupled { bounce: 0.5, pitch: 0.4, wheels: 0.1 };
/// assert_eq!(c.to_string(), "coupled (bounce 50.0%, pitch 40.0%, wheels 10.0%)");
/// ```
#[derive(Clone, Debug, PartialEq)]
pub enum ModeKind {
    /// Hull bounce dominates.
    Bounce,
    /// Hull pitch dominates.
    Pitch,
    /// The wheels dominate; 0-based axles that take part.
    WheelHop {
        /// Axles whose wheel holds at least [`WHEEL_SHARE`] of the wheels' energy.
        axles: Vec<usize>,
        /// Relative motion of those wheels.
        phase: WheelPhase,
    },
    /// No group reaches [`DOMINANT_SHARE`]: the shares of bounce, pitch and all wheels.
    Coupled {
        /// Share in bounce.
        bounce: f64,
        /// Share in pitch.
        pitch: f64,
        /// Share in all wheels.
        wheels: f64,
    },
}

impl ModeKind {
    /// Names a mode from its energy shares and the sign of each wheel's motion relative to the
    /// dominant degree of freedom (`wheel_sign[i] > 0`: with it).
    ///
    /// ```
    /// use halfcar_modal::{EnergyFractions, ModeKind};
    /// let e = EnergyFractions::from_weights(&[0.0, 0.01, 1.0, 1.0]);
    /// let k = ModeKind::classify(&e, &[1.0, -1.0]);
    /// assert_eq!(k.to_string(), "wheel-hop (axles 1-2, out of phase: 1 against 2)");
    /// ```
    #[track_caller]
    pub fn classify(energy: &EnergyFractions, wheel_sign: &[f64]) -> Self {
        assert_eq!(energy.wheels.len(), wheel_sign.len(), "one sign per wheel");
        let wheels = energy.wheels_total();
        if energy.bounce >= DOMINANT_SHARE {
            return ModeKind::Bounce;
        }
        if energy.pitch >= DOMINANT_SHARE {
            return ModeKind::Pitch;
        }
        if wheels < DOMINANT_SHARE {
            return ModeKind::Coupled {
                bounce: energy.bounce,
                pitch: energy.pitch,
                wheels,
            };
        }
        let axles: Vec<usize> = (0..energy.wheels.len())
            .filter(|&i| energy.wheels[i] >= WHEEL_SHARE * wheels)
            .collect();
        let phase = if axles.len() == 1 {
            WheelPhase::Single
        } else {
            let (with, against): (Vec<usize>, Vec<usize>) =
                axles.iter().partition(|&&i| wheel_sign[i] >= 0.0);
            if with.is_empty() || against.is_empty() {
                WheelPhase::InPhase
            } else {
                WheelPhase::OutOfPhase { with, against }
            }
        };
        ModeKind::WheelHop { axles, phase }
    }
}

impl fmt::Display for ModeKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModeKind::Bounce => f.write_str("bounce"),
            ModeKind::Pitch => f.write_str("pitch"),
            ModeKind::WheelHop { axles, phase } => {
                let noun = if axles.len() == 1 { "axle" } else { "axles" };
                write!(f, "wheel-hop ({noun} {}", axle_list(axles))?;
                match phase {
                    WheelPhase::Single => f.write_str(")"),
                    WheelPhase::InPhase => f.write_str(", in phase)"),
                    WheelPhase::OutOfPhase { with, against } => write!(
                        f,
                        ", out of phase: {} against {})",
                        axle_list(with),
                        axle_list(against)
                    ),
                }
            }
            ModeKind::Coupled {
                bounce,
                pitch,
                wheels,
            } => write!(
                f,
                "coupled (bounce {:.1}%, pitch {:.1}%, wheels {:.1}%)",
                100.0 * bounce,
                100.0 * pitch,
                100.0 * wheels
            ),
        }
    }
}

#[cfg(feature = "serde")]
impl serde::Serialize for ModeKind {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

/// 0-based axle indices written 1-based, consecutive runs joined by a dash: `1-4`, `1, 3`, `1-2, 5`.
///
/// ```
/// assert_eq!(halfcar_modal::kind::axle_list(&[0, 1, 2, 4, 6, 7]), "1-3, 5, 7-8");
/// ```
pub fn axle_list(axles: &[usize]) -> String {
    let mut parts = Vec::new();
    let mut i = 0;
    while i < axles.len() {
        let start = axles[i];
        let mut end = start;
        while i + 1 < axles.len() && axles[i + 1] == end + 1 {
            i += 1;
            end = axles[i];
        }
        parts.push(if end > start {
            format!("{}-{}", start + 1, end + 1)
        } else {
            format!("{}", start + 1)
        });
        i += 1;
    }
    parts.join(", ")
}
