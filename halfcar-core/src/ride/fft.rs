//! An in-place radix-2 complex FFT: enough for Welch estimates and for synthesising random roads
//! (lengths are padded to powers of two by the callers).

use core::f64::consts::PI;

use nalgebra::Complex;

/// Direction of a transform.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Direction {
    /// `X_k = Σ x_j e^{-2πi jk/N}`.
    Forward,
    /// `x_j = Σ X_k e^{+2πi jk/N}` (no 1/N factor).
    Inverse,
}

/// Transforms `data` in place; its length must be a power of two (1 included).
#[track_caller]
pub(crate) fn fft(data: &mut [Complex<f64>], direction: Direction) {
    let n = data.len();
    assert!(n.is_power_of_two(), "FFT length {n} is not a power of two");
    // Bit-reversal permutation.
    let mut j = 0;
    for i in 1..n {
        let mut bit = n >> 1;
        while j & bit != 0 {
            j ^= bit;
            bit >>= 1;
        }
        j |= bit;
        if i < j {
            data.swap(i, j);
        }
    }
    let sign = match direction {
        Direction::Forward => -1.0,
        Direction::Inverse => 1.0,
    };
    let mut len = 2;
    while len <= n {
        let step = Complex::from_polar(1.0, sign * 2.0 * PI / len as f64);
        for start in (0..n).step_by(len) {
            // Twiddles by recurrence, re-anchored every 64 steps to keep rounding small.
            let mut w = Complex::new(1.0, 0.0);
            for k in 0..len / 2 {
                if k % 64 == 0 {
                    w = Complex::from_polar(1.0, sign * 2.0 * PI * k as f64 / len as f64);
                }
                let a = data[start + k];
                let b = data[start + k + len / 2] * w;
                data[start + k] = a + b;
                data[start + k + len / 2] = a - b;
                w *= step;
            }
        }
        len <<= 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_the_direct_sum_and_inverts() {
        let n = 64;
        let x: Vec<Complex<f64>> = (0..n)
            .map(|j| Complex::new((j as f64 * 0.37).sin(), (j as f64 * 1.3).cos() * 0.5))
            .collect();
        let mut y = x.clone();
        fft(&mut y, Direction::Forward);
        for (k, yk) in y.iter().enumerate() {
            let direct: Complex<f64> = x
                .iter()
                .enumerate()
                .map(|(j, xj)| xj * Complex::from_polar(1.0, -2.0 * PI * (j * k) as f64 / n as f64))
                .sum();
            assert!((yk - direct).norm() < 1e-10);
        }
        fft(&mut y, Direction::Inverse);
        for (a, b) in x.iter().zip(&y) {
            assert!((a - b / n as f64).norm() < 1e-12);
        }
    }
}
