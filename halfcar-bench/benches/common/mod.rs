//! What the benchmarks share: one generated layout per N (the same positions serve the runtime
//! model and the `SMatrix` baseline), the road, a null observer, the RK4 step every right-hand
//! side is timed in, and the hand-written reference right-hand side.

#![allow(dead_code)]

mod layouts;
mod reference;

use std::hint::black_box;
use std::time::Duration;

use halfcar_core::road::Step;
use halfcar_core::{Observer, Sample};
#[allow(unused_imports)]
pub use layouts::{Gen2, Gen4, Gen8, Gen16, Gen32};
#[allow(unused_imports)]
pub use reference::Reference8x8;

/// The axle counts every benchmark runs.
pub const AXLES: [usize; 5] = [2, 4, 8, 16, 32];

/// Runs `$body` with `$m` bound to the generated model of `$n` axles (and `$s` = its state length
/// as a const for the `SMatrix` baseline), for each N in [`AXLES`].
#[macro_export]
macro_rules! for_each_layout {
    ($m:ident, $n:ident, $s:ident => $body:block) => {{
        {
            let $m = common::Gen2::paper();
            const $n: usize = 2;
            const $s: usize = 8;
            $body
        }
        {
            let $m = common::Gen4::paper();
            const $n: usize = 4;
            const $s: usize = 12;
            $body
        }
        {
            let $m = common::Gen8::paper();
            const $n: usize = 8;
            const $s: usize = 20;
            $body
        }
        {
            let $m = common::Gen16::paper();
            const $n: usize = 16;
            const $s: usize = 36;
            $body
        }
        {
            let $m = common::Gen32::paper();
            const $n: usize = 32;
            const $s: usize = 68;
            $body
        }
    }};
}

/// Speed of every run, m/s (the paper's 40 km/h).
pub const SPEED: f64 = 40.0 / 3.6;

/// The paper's road: a 0.1 m step met by the front wheel at t = 1 s.
pub fn road() -> Step {
    Step::builder().height(0.1).at_time(1.0, SPEED).unwrap()
}

/// Looks at one number per sample, so that the optimiser cannot drop the run.
#[derive(Default)]
pub struct Null(pub f64);

impl Observer for Null {
    #[inline]
    fn observe(&mut self, s: &Sample<'_>) {
        self.0 += s.state[0];
    }
}

/// Peak bounce and pitch: what a sweep or the optimiser keeps of a run.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Peaks {
    pub bounce: f64,
    pub pitch: f64,
}

impl Observer for Peaks {
    #[inline]
    fn observe(&mut self, s: &Sample<'_>) {
        self.bounce = self.bounce.max(s.state[0].abs());
        self.pitch = self.pitch.max(s.state[1].abs());
    }
}

/// A state a little off equilibrium, as after meeting a bump.
pub fn initial<S: AsMut<[f64]>>(mut x: S) -> S {
    for (i, v) in x.as_mut().iter_mut().enumerate() {
        *v = 1e-2 * ((i % 7) as f64 - 3.0);
    }
    x
}

/// One classic RK4 step of `f` from `x` over `h`, in the shape of the library's integrator:
/// `tmp = x + c h k` between stages, `x += h/6 (k1 + 2 (k2 + k3) + k4)`.
#[inline(always)]
pub fn rk4_step<S, F>(f: &F, x: &mut S, h: f64, k: &mut [S; 5])
where
    S: AsRef<[f64]> + AsMut<[f64]>,
    F: Fn(&S, &mut S),
{
    let [k1, k2, k3, k4, tmp] = k;
    f(x, k1);
    axpy(tmp, x, 0.5 * h, k1);
    f(tmp, k2);
    axpy(tmp, x, 0.5 * h, k2);
    f(tmp, k3);
    axpy(tmp, x, h, k3);
    f(tmp, k4);
    let h6 = h / 6.0;
    for ((((xi, a1), a2), a3), a4) in x
        .as_mut()
        .iter_mut()
        .zip(k1.as_ref())
        .zip(k2.as_ref())
        .zip(k3.as_ref())
        .zip(k4.as_ref())
    {
        *xi += h6 * (a1 + 2.0 * (a2 + a3) + a4);
    }
}

#[inline(always)]
fn axpy<S: AsRef<[f64]> + AsMut<[f64]>>(out: &mut S, x: &S, h: f64, k: &S) {
    for ((o, xi), ki) in out.as_mut().iter_mut().zip(x.as_ref()).zip(k.as_ref()) {
        *o = xi + h * ki;
    }
}

/// CPU time of the calling thread: on a shared machine, wall time also counts the time the
/// thread waits for a core.
pub fn cpu_now() -> Duration {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid, writable timespec.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    assert_eq!(rc, 0, "clock_gettime(CLOCK_THREAD_CPUTIME_ID)");
    Duration::new(ts.tv_sec as u64, ts.tv_nsec as u32)
}

/// Thread CPU time of `iters` calls of `f`, for `Bencher::iter_custom`.
pub fn cpu<T>(iters: u64, mut f: impl FnMut() -> T) -> Duration {
    let start = cpu_now();
    for _ in 0..iters {
        black_box(f());
    }
    cpu_now() - start
}

/// Times (thread CPU time) `iters` chained calls of `step` on a state that starts at `x0` and is put back there
/// every 1000 steps (0.1 s at dt = 1e-4: it never decays to subnormal numbers).
pub fn chained<S: Clone>(iters: u64, x0: &S, mut step: impl FnMut(&mut S)) -> Duration {
    let mut x = x0.clone();
    let start = cpu_now();
    for i in 0..iters {
        if i % 1000 == 0 {
            x = x0.clone();
        }
        step(black_box(&mut x));
    }
    black_box(&x);
    cpu_now() - start
}
