//! What a user's crate does to export its own `halfcar!` model as an FMU: the generated 8x8
//! of the paper, exported with [`halfcar_fmi::export_fmu!`]. Its library,
//! `libhalfcar_fmi_8x8.so`, goes into an FMU under the identifier `halfcar_fmi_8x8`
//! (see the tests).

halfcar_core::halfcar! {
    /// The 8x8 of the paper's Table 1: axles 2.38, 0.79, -0.79 and -2.38 m from the CG.
    pub struct Apc8x8 { axles: [2.38, 0.79, -0.79, -2.38] }
}

halfcar_fmi::export_fmu!(Apc8x8);
