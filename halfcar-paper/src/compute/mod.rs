//! The numbers: simulations and modal analyses of the paper's layouts, each returning typed
//! results that [`crate::judge`] reads. Nothing here judges or words anything.
//!
//! [`cases`] runs the nine cases (RK4 beside the exact solution), [`sweep`] the peaks against
//! speed, [`timescales`] the modal periods and the front wheel's swing, [`damping`] the
//! re-damped layouts that test the paper's explanation of the bounce result; [`resolution`] is
//! how far apart two numbers must be to differ, from the cases' integration error.

pub mod cases;
pub mod damping;
pub mod resolution;
pub mod sweep;
pub mod timescales;
