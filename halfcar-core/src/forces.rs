//! The forces of one axle beyond the linear spring and damper: the one formula of the
//! nonlinear suspension and of the tyre contact, which the generated equations (through
//! `__private`), the runtime model and their lanes all call, so that every model of a layout
//! computes them alike. The definitions are in [`crate::nonlinear`].

use crate::lanes::Lane;

/// The elements of one axle as the equations read them (see
/// [`Coefficients`](crate::batch::Coefficients)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Elements<T> {
    /// Rebound damping less compression damping, N·s/m.
    pub cb_extra: T,
    /// Bump-stop gap (m) and stiffness (N/m).
    pub bump: (T, T),
    /// Rebound-stop gap (m) and stiffness (N/m).
    pub rebound: (T, T),
}

/// Suspension force on the hull of one axle, N, tension positive (as `F_i` of the linear
/// model): spring `kb` and damper `cb` (compression; `cb + cb_extra` in extension) on the
/// deflection `defl` (m, extension positive) and its rate `rate` (m/s), and the stops.
///
/// ```
/// use halfcar_core::__private::{Elements, suspension_force};
/// let none = Elements { cb_extra: 0.0, bump: (f64::INFINITY, 0.0), rebound: (f64::INFINITY, 0.0) };
/// assert_eq!(suspension_force(2e5, 3e4, &none, 0.01, -0.1), 2e5 * 0.01 + 3e4 * -0.1);
/// let firm = Elements { cb_extra: 1e4, bump: (0.05, 1e6), ..none };
/// // Rebound: the damper works with cb + cb_extra; 0.06 m of compression: 1 cm into the stop.
/// assert_eq!(suspension_force(0.0, 3e4, &firm, 0.0, 0.5), 4e4 * 0.5);
/// assert!((suspension_force(0.0, 0.0, &firm, -0.06, 0.0) + 1e4).abs() < 1e-6);
/// ```
#[inline(always)]
pub fn suspension_force<T: Lane>(kb: T, cb: T, e: &Elements<T>, defl: T, rate: T) -> T {
    let zero = T::default();
    kb * defl
        + cb * rate
        + e.cb_extra * rate.at_least(zero)
        + e.rebound.1 * (defl - e.rebound.0).at_least(zero)
        - e.bump.1 * (-defl - e.bump.0).at_least(zero)
}

/// Change of tyre force from its static value, N, positive when loaded more: the spring `kw`
/// (N/m) between the road under the tyre `ze` (m) and the wheel `zw` (m), floored at `floor`
/// (`-P_i` under unilateral contact: the tyre never pulls).
///
/// ```
/// use halfcar_core::__private::tyre_force;
/// assert_eq!(tyre_force(1e6, 0.01, 0.0, -3e4), 1e4);
/// assert_eq!(tyre_force(1e6, 0.0, 0.05, -3e4), -3e4); // the wheel is in the air
/// assert_eq!(tyre_force(1e6, 0.0, 0.05, f64::NEG_INFINITY), -5e4); // a linear tyre pulls
/// ```
#[inline(always)]
pub fn tyre_force<T: Lane>(kw: T, ze: T, zw: T, floor: T) -> T {
    (kw * (ze - zw)).at_least(floor)
}
