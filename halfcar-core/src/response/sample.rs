use super::scan::{Deflections, Group, TyreForces};

/// The state of the vehicle at one output time, with what is derived from it.
///
/// `rate` is `ẋ` at `t` with the road as it is just after `t` (a right limit where a wheel is on a
/// step), so the accelerations jump exactly where the road does.
///
/// ```
/// use halfcar_core::{Channel, Sample};
/// let x = [0.1, 0.0, 0.1, 0.1, 0.0, 0.0, 0.0, 0.0];
/// let dx = [0.0; 8];
/// let (road, floor) = ([0.1, 0.1], [f64::NEG_INFINITY; 2]);
/// let s = Sample { t: 1.0, state: &x, rate: &dx, road: &road, envelope: &road, positions: &[1.0, -1.0], tyre_stiffness: &[1e6, 1e6], tyre_floor: &floor };
/// assert_eq!(s.deflection(0), 0.0);
/// let mut row = vec![0.0; Channel::count(2)];
/// s.write_row(&mut row);
/// assert_eq!(&row[..3], &[1.0, 0.1, 0.0]);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Sample<'a> {
    /// Time, s.
    pub t: f64,
    /// State vector (see [`crate::model`] for its layout).
    pub state: &'a [f64],
    /// Its time derivative.
    pub rate: &'a [f64],
    /// Road height under each wheel, m: the road itself.
    pub road: &'a [f64],
    /// The road each tyre meets, m: `road` under point contact, the effective profile of a
    /// rigid roller where the tyre has a radius (see [`crate::nonlinear`]).
    pub envelope: &'a [f64],
    /// Axle positions, m.
    pub positions: &'a [f64],
    /// Tyre stiffness per axle, N/m.
    pub tyre_stiffness: &'a [f64],
    /// Floor of each tyre's force change, N: `-P_i` under unilateral contact, `-inf` under
    /// linear contact ([`Model::tyre_floor`](crate::Model::tyre_floor)).
    pub tyre_floor: &'a [f64],
}

impl Sample<'_> {
    /// Number of axles.
    pub fn axles(&self) -> usize {
        self.positions.len()
    }
    /// Hull bounce at the centre of gravity, m, up positive.
    pub fn bounce(&self) -> f64 {
        self.state[0]
    }
    /// Hull pitch, rad, nose up positive.
    pub fn pitch(&self) -> f64 {
        self.state[1]
    }
    /// Displacement of wheel `i` (0-based), m.
    pub fn wheel(&self, i: usize) -> f64 {
        self.state[2 + i]
    }
    /// Suspension deflection of axle `i`, m: hull above the axle minus wheel, `Zb + l θ - Zw`
    /// (positive in extension).
    pub fn deflection(&self, i: usize) -> f64 {
        Deflections::of(self).at(i)
    }
    /// Change of tyre force on wheel `i` from its static value, N: `Kw (z_e - Zw)`, positive when
    /// the tyre is loaded more, floored at [`Sample::tyre_floor`] (a wheel in the air).
    pub fn tyre_force(&self, i: usize) -> f64 {
        TyreForces::of(self).at(i)
    }
    /// Hull vertical acceleration at the centre of gravity, m/s².
    pub fn bounce_accel(&self) -> f64 {
        self.rate[self.axles() + 2]
    }
    /// Hull pitch acceleration, rad/s².
    pub fn pitch_accel(&self) -> f64 {
        self.rate[self.axles() + 3]
    }
    /// Vertical acceleration at `x` m ahead of the centre of gravity (a seat), m/s².
    pub fn accel_at(&self, x: f64) -> f64 {
        self.bounce_accel() + x * self.pitch_accel()
    }

    /// Writes the value of every [`Channel`](crate::Channel) into `row`, in column order
    /// ([`Channel::all`](crate::Channel::all)).
    #[track_caller]
    pub fn write_row(&self, row: &mut [f64]) {
        let n = self.axles();
        assert_eq!(row.len(), crate::Channel::count(n), "one value per channel");
        // Split once so the per-axle loop runs on equal-length slices (this runs once per
        // output sample of a recorded run).
        let (head, rest) = row.split_at_mut(3);
        let (zw, rest) = rest.split_at_mut(n);
        let (defl, rest) = rest.split_at_mut(n);
        let (ftyre, rest) = rest.split_at_mut(n);
        let (zr, tail) = rest.split_at_mut(n);
        head.copy_from_slice(&[self.t, self.bounce(), self.pitch()]);
        let (deflections, tyres) = (Deflections::of(self), TyreForces::of(self));
        for (j, (((z, d), f), r)) in zw.iter_mut().zip(defl).zip(ftyre).zip(zr).enumerate() {
            *z = self.wheel(j);
            *d = deflections.at(j);
            *f = tyres.at(j);
            *r = self.road[j];
        }
        tail.copy_from_slice(&[self.bounce_accel(), self.pitch_accel()]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Channel, Metrics, Observer};

    /// Deflection and tyre force from their definitions, on exactly representable numbers
    /// (the accessors, `write_row` and `Metrics`' pass share one formula, so each is checked
    /// against the physics, not against the others).
    #[test]
    fn deflection_and_tyre_force_are_their_definitions() {
        // Zb = 0.5 m, θ = 0.25 rad; wheels at 2 m and -1 m at 0.25 m and 0.5 m; road 0.5 m
        // under both; Kw = 1000 N/m and 4000 N/m.
        let state = [0.5, 0.25, 0.25, 0.5, 0.0, 0.0, 0.0, 0.0];
        let rate = [0.0; 8];
        let s = Sample {
            t: 0.0,
            state: &state,
            rate: &rate,
            road: &[0.5, 0.5],
            envelope: &[0.5, 0.5],
            positions: &[2.0, -1.0],
            tyre_stiffness: &[1000.0, 4000.0],
            tyre_floor: &[f64::NEG_INFINITY; 2],
        };
        // 0.5 + 2 · 0.25 - 0.25 and 0.5 - 0.25 - 0.5; 1000 (0.5 - 0.25) and 4000 (0.5 - 0.5).
        let (defl, ftyre) = ([0.75, -0.25], [250.0, 0.0]);
        let mut row = vec![0.0; Channel::count(2)];
        s.write_row(&mut row);
        let mut m = Metrics::default();
        m.observe(&s);
        m.finish();
        for i in 0..2 {
            assert_eq!(s.deflection(i), defl[i]);
            assert_eq!(s.tyre_force(i), ftyre[i]);
            assert_eq!(row[Channel::Deflection(i).index(2).unwrap()], defl[i]);
            assert_eq!(row[Channel::TyreForce(i).index(2).unwrap()], ftyre[i]);
            assert_eq!(m.channel(Channel::Deflection(i)).unwrap().last, defl[i]);
            assert_eq!(m.channel(Channel::TyreForce(i)).unwrap().last, ftyre[i]);
        }
    }
}
