/// The state of the vehicle at one output time, with what is derived from it.
///
/// `rate` is `ẋ` at `t` with the road as it is just after `t` (a right limit where a wheel is on a
/// step), so the accelerations jump exactly where the road does.
///
/// ```
/// use halfcar_core::{Sample, channels};
/// let x = [0.1, 0.0, 0.1, 0.1, 0.0, 0.0, 0.0, 0.0];
/// let dx = [0.0; 8];
/// let s = Sample { t: 1.0, state: &x, rate: &dx, road: &[0.1, 0.1], positions: &[1.0, -1.0], tyre_stiffness: &[1e6, 1e6] };
/// assert_eq!(s.deflection(0), 0.0);
/// let mut row = vec![0.0; channels(2).len()];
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
    /// Road height under each wheel, m.
    pub road: &'a [f64],
    /// Axle positions, m.
    pub positions: &'a [f64],
    /// Tyre stiffness per axle, N/m.
    pub tyre_stiffness: &'a [f64],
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
        self.state[0] + self.positions[i] * self.state[1] - self.state[2 + i]
    }
    /// Change of tyre force on wheel `i` from its static value, N: `Kw (z_r - Zw)`, positive when
    /// the tyre is loaded more.
    pub fn tyre_force(&self, i: usize) -> f64 {
        self.tyre_stiffness[i] * (self.road[i] - self.state[2 + i])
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

    /// Writes the values of [`channels`] in their order into `row`.
    #[track_caller]
    pub fn write_row(&self, row: &mut [f64]) {
        let n = self.axles();
        assert_eq!(row.len(), 5 + 4 * n, "one value per channel");
        // Split once so the per-axle loop runs on equal-length slices, free of index checks
        // (this runs once per output sample: 10^7 times in a long summary run).
        let (head, rest) = row.split_at_mut(3);
        let (zw, rest) = rest.split_at_mut(n);
        let (defl, rest) = rest.split_at_mut(n);
        let (ftyre, rest) = rest.split_at_mut(n);
        let (zr, tail) = rest.split_at_mut(n);
        let (zb, theta) = (self.bounce(), self.pitch());
        head.copy_from_slice(&[self.t, zb, theta]);
        let wheels = &self.state[2..2 + n];
        // One loop writes all four (a loop that only copies becomes a call to memmove).
        for ((((z, d), (f, zro)), (&w, &l)), (&k, &r)) in zw
            .iter_mut()
            .zip(defl.iter_mut())
            .zip(ftyre.iter_mut().zip(zr.iter_mut()))
            .zip(wheels.iter().zip(&self.positions[..n]))
            .zip(self.tyre_stiffness[..n].iter().zip(&self.road[..n]))
        {
            *z = w;
            *d = zb + l * theta - w;
            *f = k * (r - w);
            *zro = r;
        }
        tail.copy_from_slice(&[self.bounce_accel(), self.pitch_accel()]);
    }
}

/// One output column: its CSV/JSON name, unit and meaning.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Channel {
    /// Column name, e.g. `bounce`, `defl2`.
    pub name: String,
    /// SI unit, e.g. `m`, `rad/s^2`.
    pub unit: &'static str,
    /// What it is.
    pub description: String,
}

/// The output channels of an N-axle model, in CSV column order:
/// `t` (s), `bounce` (m), `pitch` (rad), `zw1..zwN` (m), `defl1..deflN` (m), `ftyre1..ftyreN` (N),
/// `zr1..zrN` (m), `bounce_accel` (m/s^2), `pitch_accel` (rad/s^2).
///
/// ```
/// let names: Vec<String> = halfcar_core::channels(2).into_iter().map(|c| c.name).collect();
/// assert_eq!(names, ["t", "bounce", "pitch", "zw1", "zw2", "defl1", "defl2", "ftyre1", "ftyre2", "zr1", "zr2", "bounce_accel", "pitch_accel"]);
/// ```
pub fn channels(axles: usize) -> Vec<Channel> {
    let ch = |name: String, unit, description: String| Channel {
        name,
        unit,
        description,
    };
    let mut v = vec![
        ch("t".into(), "s", "time".into()),
        ch("bounce".into(), "m", "hull bounce at the CG, up +".into()),
        ch("pitch".into(), "rad", "hull pitch, nose up +".into()),
    ];
    let per_axle: [(&str, &'static str, &str); 4] = [
        ("zw", "m", "displacement of wheel"),
        (
            "defl",
            "m",
            "suspension deflection Zb + l θ - Zw (extension +) of axle",
        ),
        (
            "ftyre",
            "N",
            "tyre force change Kw (zr - Zw) (more load +) of wheel",
        ),
        ("zr", "m", "road height under wheel"),
    ];
    for (prefix, unit, what) in per_axle {
        v.extend((1..=axles).map(|i| ch(format!("{prefix}{i}"), unit, format!("{what} {i}"))));
    }
    v.push(ch(
        "bounce_accel".into(),
        "m/s^2",
        "hull vertical acceleration at the CG".into(),
    ));
    v.push(ch(
        "pitch_accel".into(),
        "rad/s^2",
        "hull pitch acceleration".into(),
    ));
    v
}
