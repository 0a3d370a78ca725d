//! The 8x8 of the paper written out by hand, as one would in C: straight-line code, positions as
//! constants, reciprocal masses precomputed. The yardstick for the generated right-hand side.

use halfcar_core::Params;

const L: [f64; 4] = [2.38, 0.79, -0.79, -2.38];

/// Parameters of Table 1, reciprocals precomputed.
#[derive(Clone, Debug)]
pub struct Reference8x8 {
    kb: [f64; 4],
    cb: [f64; 4],
    kw: [f64; 4],
    inv_mw: [f64; 4],
    inv_mb: f64,
    inv_iy: f64,
}

impl Reference8x8 {
    pub fn paper() -> Self {
        let p = Params::paper(4);
        let a = |v: &[f64]| [v[0], v[1], v[2], v[3]];
        Reference8x8 {
            kb: a(&p.kb),
            cb: a(&p.cb),
            kw: a(&p.kw),
            inv_mw: a(&p.mw).map(|m| 1.0 / m),
            inv_mb: 1.0 / p.mb,
            inv_iy: 1.0 / p.iy,
        }
    }

    /// `ẋ` for state `x` and road heights `zr`.
    #[inline]
    pub fn rhs(&self, x: &[f64; 12], zr: &[f64; 4], dx: &mut [f64; 12]) {
        let (zb, th, vb, om) = (x[0], x[1], x[6], x[7]);
        let (kb, cb, kw, im) = (&self.kb, &self.cb, &self.kw, &self.inv_mw);
        let f1 = kb[0] * (zb + L[0] * th - x[2]) + cb[0] * (vb + L[0] * om - x[8]);
        let f2 = kb[1] * (zb + L[1] * th - x[3]) + cb[1] * (vb + L[1] * om - x[9]);
        let f3 = kb[2] * (zb + L[2] * th - x[4]) + cb[2] * (vb + L[2] * om - x[10]);
        let f4 = kb[3] * (zb + L[3] * th - x[5]) + cb[3] * (vb + L[3] * om - x[11]);
        dx[0] = vb;
        dx[1] = om;
        dx[2] = x[8];
        dx[3] = x[9];
        dx[4] = x[10];
        dx[5] = x[11];
        dx[6] = -(f1 + f2 + f3 + f4) * self.inv_mb;
        dx[7] = -(L[0] * f1 + L[1] * f2 + L[2] * f3 + L[3] * f4) * self.inv_iy;
        dx[8] = (f1 - kw[0] * (x[2] - zr[0])) * im[0];
        dx[9] = (f2 - kw[1] * (x[3] - zr[1])) * im[1];
        dx[10] = (f3 - kw[2] * (x[4] - zr[2])) * im[2];
        dx[11] = (f4 - kw[3] * (x[5] - zr[3])) * im[3];
    }
}
