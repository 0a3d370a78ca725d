//! The elements of the model beyond the linear half-car: unilateral tyre contact, bump and
//! rebound stops, dampers stiffer in rebound, and a tyre that envelops the road.
//!
//! Everything is measured from static equilibrium, as the rest of the model is. With
//! `defl = Zb + l θ - Zw` (extension positive) and its rate `defl'`, the suspension force on the
//! hull of axle `i` (tension positive, as `F_i` of the linear model) is
//!
//! ```text
//! F_i = Kb defl + Cb defl'                       (defl' < 0, compression)
//!     = Kb defl + Cb_rebound defl'               (defl' > 0, extension)
//!       + rebound_k max(0, defl - rebound_gap)   (the rebound stop pulls hull and wheel together)
//!       - bump_k max(0, -defl - bump_gap)        (the bump stop pushes them apart)
//! ```
//!
//! and the tyre force change is `T_i = max(Kw (ze_i - Zw_i), -P_i)` with `P_i` the static tyre
//! load ([`static_loads`](crate::ride::static_loads)) under unilateral [`Contact`]: a wheel whose
//! tyre would pull feels only its share of the weight, `-P_i`, and flies until the geometry lands
//! it. `ze_i` is the road itself (point contact), or the effective profile of a rigid roller of
//! radius `tyre_radius` on it ([`road::Envelope`](crate::road::Envelope)).
//!
//! Each per-axle value is absent (`None`: no such element, the paper's model) or one value per
//! axle. Absent stops never touch; an absent `cb_rebound` is `cb` (a symmetric damper).
//!
//! ```
//! use halfcar_core::{Nonlinear, Params};
//! let mut p = Params::paper(4);
//! p.nonlinear = Nonlinear {
//!     cb_rebound: Some(vec![42e3; 4]),
//!     bump_gap: Some(vec![0.08; 4]),
//!     bump_k: Some(vec![2e6; 4]),
//!     ..Nonlinear::default()
//! };
//! p.validate().unwrap();
//! assert!(p.nonlinear.suspension_is_linear() == false);
//! ```

use crate::check::{OutOfRange, non_negative, positive};
use crate::error::ParamError;

/// How a tyre meets the road.
///
/// ```
/// use halfcar_core::Contact;
/// assert_eq!(Contact::default(), Contact::Unilateral);
/// assert_eq!("linear".parse::<Contact>(), Ok(Contact::Linear));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum Contact {
    /// The tyre pushes but never pulls: a wheel whose tyre force would fall below zero leaves
    /// the ground (its force change is floored at `-P_i`, the static load).
    #[default]
    Unilateral,
    /// The textbook linear spring, which pulls the wheel down when it would leave the ground.
    Linear,
}

impl Contact {
    /// The name as the CLI spells it.
    ///
    /// ```
    /// assert_eq!(halfcar_core::Contact::Unilateral.name(), "unilateral");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Contact::Unilateral => "unilateral",
            Contact::Linear => "linear",
        }
    }
}

impl core::str::FromStr for Contact {
    type Err = OutOfRange;
    fn from_str(s: &str) -> Result<Self, OutOfRange> {
        match s {
            "unilateral" => Ok(Contact::Unilateral),
            "linear" => Ok(Contact::Linear),
            _ => Err(OutOfRange::without_value("contact", "unilateral or linear")),
        }
    }
}

/// The nonlinear elements of every axle, SI units; `None` is the paper's linear element.
///
/// ```
/// let n = halfcar_core::Nonlinear::default();
/// assert!(n.is_none());
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(default))]
pub struct Nonlinear {
    /// Damping in extension (rebound), N·s/m per axle; `cb` then acts in compression only.
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub cb_rebound: Option<Vec<f64>>,
    /// Compression from static before the bump stop touches, m per axle (>= 0).
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub bump_gap: Option<Vec<f64>>,
    /// Bump-stop stiffness, N/m per axle (>= 0).
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub bump_k: Option<Vec<f64>>,
    /// Extension from static before the rebound stop touches, m per axle (>= 0).
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub rebound_gap: Option<Vec<f64>>,
    /// Rebound-stop stiffness, N/m per axle (>= 0).
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub rebound_k: Option<Vec<f64>>,
    /// Tyre radius, m per axle (> 0): the tyre rolls over the road as a rigid roller of this
    /// radius instead of touching it at a point.
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub tyre_radius: Option<Vec<f64>>,
}

/// The resolved elements of one axle: what the equations read.
///
/// ```
/// let a = halfcar_core::Nonlinear::default().axle(0, 28e3);
/// assert_eq!((a.cb_rebound, a.bump_k, a.bump_gap), (28e3, 0.0, f64::INFINITY));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxleElements {
    /// Rebound damping, N·s/m (`cb` when symmetric).
    pub cb_rebound: f64,
    /// Bump-stop gap, m (infinite: no stop).
    pub bump_gap: f64,
    /// Bump-stop stiffness, N/m (0: no stop).
    pub bump_k: f64,
    /// Rebound-stop gap, m (infinite: no stop).
    pub rebound_gap: f64,
    /// Rebound-stop stiffness, N/m (0: no stop).
    pub rebound_k: f64,
}

impl Nonlinear {
    /// Whether no element is given: the paper's linear suspension and point contact.
    pub fn is_none(&self) -> bool {
        *self == Nonlinear::default()
    }

    /// Whether the suspension forces are the linear spring and damper (no stop, no rebound
    /// damping of its own): the equations then take their linear path.
    ///
    /// ```
    /// let mut n = halfcar_core::Nonlinear::default();
    /// assert!(n.suspension_is_linear());
    /// n.tyre_radius = Some(vec![0.5; 2]); // an envelope changes the road, not the suspension
    /// assert!(n.suspension_is_linear());
    /// ```
    pub fn suspension_is_linear(&self) -> bool {
        self.cb_rebound.is_none()
            && self.bump_gap.is_none()
            && self.bump_k.is_none()
            && self.rebound_gap.is_none()
            && self.rebound_k.is_none()
    }

    /// The elements of axle `i` (0-based) whose compression damping is `cb`.
    #[track_caller]
    pub fn axle(&self, i: usize, cb: f64) -> AxleElements {
        let at = |v: &Option<Vec<f64>>, absent: f64| v.as_ref().map_or(absent, |v| v[i]);
        AxleElements {
            cb_rebound: at(&self.cb_rebound, cb),
            bump_gap: at(&self.bump_gap, f64::INFINITY),
            bump_k: at(&self.bump_k, 0.0),
            rebound_gap: at(&self.rebound_gap, f64::INFINITY),
            rebound_k: at(&self.rebound_k, 0.0),
        }
    }

    /// The tyre radius of axle `i`, m, if the tyre envelops the road.
    pub fn tyre_radius(&self, i: usize) -> Option<f64> {
        self.tyre_radius.as_ref().map(|r| r[i])
    }

    /// Checks every value for `axles` axles: lists one per axle, gaps and stiffnesses finite
    /// and >= 0, radii finite and > 0, and each stop given with both its gap and stiffness.
    ///
    /// ```
    /// let n = halfcar_core::Nonlinear { bump_gap: Some(vec![-0.01, 0.05]), bump_k: Some(vec![1e6; 2]), ..Default::default() };
    /// assert_eq!(n.validate(2).unwrap_err().to_string(), "bump_gap[1] = -0.01: allowed range is finite and >= 0 m");
    /// ```
    pub fn validate(&self, axles: usize) -> Result<(), ParamError> {
        type Check = fn(&'static str, f64, &str) -> Result<f64, OutOfRange>;
        let fields: [(&'static str, &Option<Vec<f64>>, Check, &str); 6] = [
            ("cb_rebound", &self.cb_rebound, non_negative, "N·s/m"),
            ("bump_gap", &self.bump_gap, non_negative, "m"),
            ("bump_k", &self.bump_k, non_negative, "N/m"),
            ("rebound_gap", &self.rebound_gap, non_negative, "m"),
            ("rebound_k", &self.rebound_k, non_negative, "N/m"),
            ("tyre_radius", &self.tyre_radius, positive, "m"),
        ];
        for (field, values, check, unit) in fields {
            let Some(values) = values else { continue };
            if values.len() != axles {
                return Err(ParamError::Length {
                    field,
                    expected: axles,
                    found: values.len(),
                });
            }
            for (i, &v) in values.iter().enumerate() {
                check(field, v, unit).map_err(|range| ParamError::OutOfRange {
                    axle: Some(i),
                    range,
                })?;
            }
        }
        for (gap, k, gap_name, k_name) in [
            (&self.bump_gap, &self.bump_k, "bump_gap", "bump_k"),
            (
                &self.rebound_gap,
                &self.rebound_k,
                "rebound_gap",
                "rebound_k",
            ),
        ] {
            let missing = match (gap.is_some(), k.is_some()) {
                (true, false) => Some((k_name, gap_name)),
                (false, true) => Some((gap_name, k_name)),
                _ => None,
            };
            if let Some((absent, given)) = missing {
                return Err(ParamError::OutOfRange {
                    axle: None,
                    range: OutOfRange::without_value(
                        absent,
                        format!("given with {given}: a stop needs both its gap and its stiffness"),
                    ),
                });
            }
        }
        Ok(())
    }
}
