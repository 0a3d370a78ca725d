//! Where a ride record's numbers cannot be taken at face value: a wheel that left the ground
//! (the linear tyre pulled on the road there), or a crest factor above the range of ISO 2631-1's
//! basic method.

use std::fmt;

use super::record::RideMetrics;
use crate::num::Num;

/// ISO 2631-1 §6.2.1: above this crest factor (peak over RMS of the weighted acceleration) the
/// basic evaluation, `a_w`, underestimates occasional shocks; VDV or MTVV should be used.
pub const CREST_FACTOR_LIMIT: f64 = 9.0;

/// One reason to distrust part of a [`RideMetrics`]. `Display` gives the sentence a report
/// prints.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub enum RideWarning {
    /// A wheel's tyre load went below zero: the wheel would have left the ground, which the
    /// linear model (whose tyre can pull) does not represent.
    LiftOff {
        /// Axle number, 1 = front.
        axle: usize,
        /// Samples with a negative load.
        samples: usize,
        /// Time of the first of them, s.
        from_t: Option<f64>,
        /// Lowest tyre load over the static load (negative).
        min_load_ratio: f64,
    },
    /// The seat's Wk crest factor is above [`CREST_FACTOR_LIMIT`].
    CrestFactor {
        /// The crest factor.
        crest: f64,
    },
}

impl fmt::Display for RideWarning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RideWarning::LiftOff {
                axle,
                samples,
                from_t,
                min_load_ratio,
            } => write!(
                f,
                "wheel {axle} left the ground ({samples} samples from t = {} s; lowest load {} % of static): the run follows its flight (unilateral contact), the linear model and its frequency-domain figures, whose tyre can pull, do not hold there",
                Num::fixed(from_t.unwrap_or(0.0), 3),
                Num::fixed(100.0 * min_load_ratio, 0)
            ),
            RideWarning::CrestFactor { crest } => write!(
                f,
                "crest factor {} > {CREST_FACTOR_LIMIT}: ISO 2631-1 asks for VDV or MTVV rather than a_w",
                Num::fixed(*crest, 1)
            ),
        }
    }
}

impl RideMetrics {
    /// What in these metrics the linear model or the ISO 2631-1 basic method does not cover:
    /// every axle that left the ground, front first, then a crest factor above the limit.
    ///
    /// ```
    /// use halfcar_core::{simulate, Model, RuntimeModel, SimOptions, road::Step};
    /// use halfcar_core::ride::{RideRecorder, RideWarning, static_loads, GRAVITY};
    /// let car = RuntimeModel::paper(&[2.38, -2.38]).unwrap();
    /// let loads = static_loads(car.positions(), &car.params(), GRAVITY);
    /// let run = |h: f64| {
    ///     let mut rec = RideRecorder::new(0.0, 0.0, loads.clone());
    ///     let opts = SimOptions { speed: 10.0, t_end: 4.0, ..Default::default() };
    ///     simulate(&car, &Step::builder().height(h).at_distance(10.0).unwrap(), &opts, &mut rec).unwrap();
    ///     rec.metrics().warnings()
    /// };
    /// let lifts = |w: &[RideWarning]| w.iter().any(|w| matches!(w, RideWarning::LiftOff { .. }));
    /// assert!(!lifts(&run(-0.01)));
    /// // A 0.1 m drop takes 125 kN off a tyre that carries 55 kN: the front wheel leaves the ground.
    /// let w = run(-0.1);
    /// assert!(matches!(w[0], RideWarning::LiftOff { axle: 1, .. }), "{w:?}");
    /// assert!(w[0].to_string().starts_with("wheel 1 left the ground"));
    /// ```
    pub fn warnings(&self) -> Vec<RideWarning> {
        let mut out: Vec<RideWarning> = self
            .axles
            .iter()
            .filter(|a| a.lift_off_samples > 0)
            .map(|a| RideWarning::LiftOff {
                axle: a.axle,
                samples: a.lift_off_samples,
                from_t: a.lift_off_at,
                min_load_ratio: a.min_load_ratio,
            })
            .collect();
        if self.seat_wk.crest > CREST_FACTOR_LIMIT {
            out.push(RideWarning::CrestFactor {
                crest: self.seat_wk.crest,
            });
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ride::{AxleHolding, Exposure};

    fn axle(axle: usize, lift_off_samples: usize) -> AxleHolding {
        AxleHolding {
            axle,
            static_load: 1.0,
            load_ratio_rms: 0.1,
            load_ratio_peak: 1.5,
            min_load_ratio: if lift_off_samples > 0 { -0.4 } else { 0.5 },
            lift_off_at: (lift_off_samples > 0).then_some(3.359),
            lift_off_samples,
            deflection_rms: 0.0,
            deflection_peak: 0.0,
        }
    }

    fn metrics(crest: f64, axles: Vec<AxleHolding>) -> RideMetrics {
        let exposure = |crest: f64| Exposure {
            a_w: 1.0,
            vdv: 1.0,
            mtvv: 1.0,
            peak: crest,
            crest,
            duration: 10.0,
        };
        RideMetrics {
            seat: 0.0,
            settle: 0.0,
            duration: 10.0,
            dt: 1e-3,
            bounce_rms: 0.0,
            pitch_rms: 0.0,
            accel_cg_rms: 0.0,
            accel_seat_rms: 0.0,
            pitch_accel_rms: 0.0,
            // Only the seat's crest factor counts.
            cg_wk: exposure(20.0),
            seat_wk: exposure(crest),
            pitch_we: exposure(20.0),
            seat_total: 1.0,
            verdict: String::new(),
            absorbed_power_seat: 0.0,
            absorbed_power_cg: 0.0,
            lift_off: axles.iter().any(|a| a.lift_off_samples > 0),
            axles,
        }
    }

    #[test]
    fn each_lifted_axle_then_the_crest_factor_in_that_order() {
        let m = metrics(9.5, vec![axle(1, 71), axle(2, 0), axle(3, 2)]);
        let text: Vec<String> = m.warnings().iter().map(ToString::to_string).collect();
        assert_eq!(
            text,
            [
                "wheel 1 left the ground (71 samples from t = 3.359 s; lowest load -40 % of static): the run follows its flight (unilateral contact), the linear model and its frequency-domain figures, whose tyre can pull, do not hold there",
                "wheel 3 left the ground (2 samples from t = 3.359 s; lowest load -40 % of static): the run follows its flight (unilateral contact), the linear model and its frequency-domain figures, whose tyre can pull, do not hold there",
                "crest factor 9.5 > 9: ISO 2631-1 asks for VDV or MTVV rather than a_w",
            ]
        );
    }

    /// A tyre pulling far below its static load (a linear tyre under a tiny load, a late
    /// lift-off of a long record) is written short, as every figure halfcar writes: `{:.0}` of
    /// -4e12 % spelled out thirteen digits, of 1e300 three hundred.
    #[test]
    fn huge_figures_are_written_short() {
        for (ratio, t, crest, shown) in [
            (-4e10, 3.359, 9.5, ["3.359", "-4e12", "9.5"]),
            (-1e298, 1e300, 1e200, ["1e300", "-1e300", "1e200"]),
            (-0.4, 2e6, 12.25, ["2e6", "-40", "12.2"]),
        ] {
            let mut a = axle(1, 5);
            a.min_load_ratio = ratio;
            a.lift_off_at = Some(t);
            let text: Vec<String> = metrics(crest, vec![a])
                .warnings()
                .iter()
                .map(ToString::to_string)
                .collect();
            assert!(
                text[0].contains(&format!("from t = {} s;", shown[0])),
                "{}",
                text[0]
            );
            assert!(
                text[0].contains(&format!("lowest load {} % of static", shown[1])),
                "{}",
                text[0]
            );
            assert!(
                text[1].starts_with(&format!("crest factor {} > 9", shown[2])),
                "{}",
                text[1]
            );
            assert!(text.iter().all(|t| t.len() < 260), "{text:?}");
        }
    }

    #[test]
    fn the_limit_itself_is_not_a_warning() {
        assert!(
            metrics(CREST_FACTOR_LIMIT, vec![axle(1, 0)])
                .warnings()
                .is_empty()
        );
        assert_eq!(metrics(9.01, vec![]).warnings().len(), 1);
    }
}
