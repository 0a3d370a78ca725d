//! The trust region: accept a step or shrink, judged on the true peak against the QP's prediction.

/// What to do with a trial step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Verdict {
    Accept,
    Reject,
}

/// An ∞-norm trust radius in scaled damping units (fractions of `c_max - c_min`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct TrustRegion {
    pub radius: f64,
    max: f64,
}

/// A step whose actual decrease is below this fraction of the predicted one is rejected.
const ACCEPT: f64 = 0.01;
/// Below this ratio the radius shrinks even when the step is accepted.
const POOR: f64 = 0.25;
/// Above this ratio a step on the boundary doubles the radius.
const GOOD: f64 = 0.75;

impl TrustRegion {
    /// A region of `radius`, growing to at most `max`.
    pub fn new(radius: f64, max: f64) -> Self {
        TrustRegion {
            radius: radius.min(max),
            max,
        }
    }

    /// Judges a step of ∞-norm `step` that the model predicted to lower the merit by `predicted`
    /// (> 0) and that lowered it by `actual`; updates the radius.
    ///
    /// Rejected or poor steps shrink the radius to half the step; good steps on the
    /// boundary double it.
    pub fn judge(&mut self, predicted: f64, actual: f64, step: f64) -> Verdict {
        let ratio = actual / predicted;
        if ratio < POOR {
            self.radius = 0.5 * step.min(self.radius);
        } else if ratio > GOOD && step >= 0.9 * self.radius {
            self.radius = (2.0 * self.radius).min(self.max);
        }
        if ratio >= ACCEPT && actual > 0.0 {
            Verdict::Accept
        } else {
            Verdict::Reject
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn good_steps_grow_bad_steps_shrink() {
        let mut t = TrustRegion::new(0.1, 0.5);
        assert_eq!(t.judge(1.0, 0.9, 0.1), Verdict::Accept);
        assert_eq!(t.radius, 0.2);
        assert_eq!(t.judge(1.0, 0.5, 0.05), Verdict::Accept);
        assert_eq!(t.radius, 0.2); // inside the region: kept
        assert_eq!(t.judge(1.0, -0.1, 0.2), Verdict::Reject);
        assert_eq!(t.radius, 0.1);
        assert_eq!(t.judge(1.0, 0.1, 0.05), Verdict::Accept); // poor but a decrease
        assert_eq!(t.radius, 0.025);
        assert_eq!(t.judge(1.0, 0.001, 0.02), Verdict::Reject); // too little of the prediction
    }
}
