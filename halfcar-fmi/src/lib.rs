//! # halfcar-fmi
//!
//! FMI 2.0 for halfcar models, Model Exchange and Co-Simulation: the C functions of
//! `fmi2Functions.h` generic over [`halfcar_core::Model`] ([`glue`], exported by
//! [`export_fmu!`]), and what an FMU holds besides its library: `modelDescription.xml`
//! ([`model_description`]), `resources/vehicle.toml` ([`resources`]) and the zip ([`Fmu`]).
//!
//! Two libraries export these functions: `halfcar-fmi-runtime`, the runtime model of any
//! number of axles read from the FMU's resources (inside every FMU `halfcar fmu` writes), and
//! any user crate of type `cdylib` that puts `halfcar_fmi::export_fmu!(MyCar)` at its root for
//! a `halfcar!`-generated `MyCar` (the workspace's `halfcar-fmi-8x8` does that).
//!
//! Variables (SI units; see [`variables`]): inputs `zr1..zrN` (m, road height under each
//! wheel, held over a Co-Simulation step), outputs `bounce` (m), `pitch` (rad), `zw1..` (m),
//! `defl1..` (m), `ftyre1..` (N), `bounce_accel` (m/s²), `pitch_accel` (rad/s²), fixed
//! parameters `mb`, `iy`, `kb1..`, `cb1..`, `kw1..`, `mw1..`, those of the nonlinear elements
//! the vehicle has (`cb_rebound1..` N·s/m, `bump_gap1..` m, `bump_k1..` N/m, `rebound_gap1..`
//! m, `rebound_k1..` N/m: a vehicle without an element declares none of its parameters) and
//! the contact law `contact` (Enumeration: 0 unilateral, the default, 1 linear), all settable
//! until the end of initialisation, and the `2(N+2)` continuous states with their
//! derivatives. The tyre envelope (`tyre_radius`) cannot be in an FMU: its road is an input,
//! known only up to now, and the envelope needs the road ahead ([`check_exportable`]).
//!
//! ```
//! use halfcar_fmi::instance::{Instance, Interface};
//! let setup = halfcar_fmi::resources::load_fixed(halfcar_core::Paper8x8::paper(), None).unwrap();
//! let mut fmu = Instance::new(setup, Interface::CoSimulation);
//! fmu.enter_initialization().unwrap();
//! fmu.exit_initialization().unwrap();
//! for wheel in 0..4 {
//!     fmu.set_real(wheel, 0.1).unwrap(); // every wheel on a 0.1 m plateau from t = 0
//! }
//! for k in 0..5000 {
//!     fmu.do_step(k as f64 * 1e-3, 1e-3).unwrap();
//! }
//! let bounce = fmu.get_real(4).unwrap(); // value reference of `bounce` (after zr1..zr4)
//! assert!((bounce - 0.1).abs() < 1e-3);
//! ```

pub mod archive;
pub mod description;
mod error;
pub mod ffi;
pub mod glue;
pub mod instance;
pub mod resources;
pub mod variables;

pub use archive::{Fmu, check_exportable};
pub use description::model_description;
pub use error::FmiError;

/// Exports the FMI 2.0 functions for a model type from the `cdylib` this is invoked in (once,
/// at the crate root).
///
/// - `export_fmu!(MyCar)`: a `halfcar!`-generated type; the instance starts from
///   `MyCar::paper()`, with the parameters of the FMU's `resources/vehicle.toml` if it has one.
/// - `export_fmu!(Type, loader)`: any [`halfcar_core::Model`], built by `loader`, a
///   [`resources::Loader`] (e.g. [`resources::load_runtime`]).
///
/// The functions are also a module `fmi2` at the invocation site, for calling them from Rust.
/// The library then goes into an FMU made with [`Fmu`] under the identifier that is its file
/// name without `lib` and `.so`. In the user's `Cargo.toml`:
/// `[lib] crate-type = ["cdylib"]` and dependencies `halfcar-core` and `halfcar-fmi`.
///
/// ```no_run
/// halfcar_core::halfcar! {
///     /// An 8x8 carrier.
///     pub struct Apc8x8 { axles: [2.38, 0.79, -0.79, -2.38] }
/// }
/// halfcar_fmi::export_fmu!(Apc8x8);
/// # fn main() {} // items at module level, as in a crate root (the macro's `fmi2` module
/// #              // sees the model type through `super::*`)
/// ```
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        $crate::export_fmu!($model, |dir| $crate::resources::load_fixed(
            <$model>::paper(),
            dir
        ));
    };
    ($model:ty, $loader:expr) => {
        /// The FMI 2.0 functions of this library (exported under their C names; callable from
        /// Rust too, as an importer calls them).
        #[allow(non_snake_case)]
        pub mod fmi2 {
            #[allow(unused_imports)]
            use super::*;
            use ::core::ffi::c_char;
            use $crate::ffi::*;
            use $crate::glue;
            type M = $model;
            const LOAD: $crate::resources::Loader<M> = $loader;

            /// FMI 2.0 `fmi2GetTypesPlatform`.
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                glue::fmi2GetTypesPlatform()
            }
            /// FMI 2.0 `fmi2GetVersion`.
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                glue::fmi2GetVersion()
            }
            /// FMI 2.0 `fmi2SetDebugLogging`.
            /// # Safety
            /// Called by an FMI importer with the arguments FMI 2.0 prescribes.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                loggingOn: fmi2Boolean,
                nCategories: usize,
                categories: *const fmi2String,
            ) -> fmi2Status {
                unsafe { glue::fmi2SetDebugLogging::<M>(c, loggingOn, nCategories, categories) }
            }
            /// FMI 2.0 `fmi2Instantiate`.
            /// # Safety
            /// As for every function here: called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Instantiate(
                instanceName: fmi2String,
                fmuType: fmi2Type,
                fmuGUID: fmi2String,
                fmuResourceLocation: fmi2String,
                functions: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                loggingOn: fmi2Boolean,
            ) -> fmi2Component {
                unsafe {
                    glue::fmi2Instantiate::<M>(
                        LOAD,
                        instanceName,
                        fmuType,
                        fmuGUID,
                        fmuResourceLocation,
                        functions,
                        visible,
                        loggingOn,
                    )
                }
            }
            /// FMI 2.0 `fmi2FreeInstance`.
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                unsafe { glue::fmi2FreeInstance::<M>(c) }
            }
            /// FMI 2.0 `fmi2SetupExperiment`.
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                toleranceDefined: fmi2Boolean,
                tolerance: fmi2Real,
                startTime: fmi2Real,
                stopTimeDefined: fmi2Boolean,
                stopTime: fmi2Real,
            ) -> fmi2Status {
                unsafe {
                    glue::fmi2SetupExperiment::<M>(
                        c,
                        toleranceDefined,
                        tolerance,
                        startTime,
                        stopTimeDefined,
                        stopTime,
                    )
                }
            }
            /// FMI 2.0 `fmi2EnterInitializationMode`.
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                unsafe { glue::fmi2EnterInitializationMode::<M>(c) }
            }
            /// FMI 2.0 `fmi2ExitInitializationMode`.
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                unsafe { glue::fmi2ExitInitializationMode::<M>(c) }
            }
            /// FMI 2.0 `fmi2Terminate`.
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                unsafe { glue::fmi2Terminate::<M>(c) }
            }
            /// FMI 2.0 `fmi2Reset`.
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                unsafe { glue::fmi2Reset::<M>(c) }
            }
            /// FMI 2.0 `fmi2GetReal`.
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { glue::fmi2GetReal::<M>(c, vr, nvr, value) }
            }
            /// FMI 2.0 `fmi2GetInteger` (the Enumeration `contact`).
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Integer,
            ) -> fmi2Status {
                unsafe { glue::fmi2GetInteger::<M>(c, vr, nvr, value) }
            }
            /// FMI 2.0 `fmi2GetBoolean` (no Boolean variables).
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                _value: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe { glue::no_variables::<M>(c, "fmi2GetBoolean", "Boolean", vr, nvr) }
            }
            /// FMI 2.0 `fmi2GetString` (no String variables).
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                _value: *mut fmi2String,
            ) -> fmi2Status {
                unsafe { glue::no_variables::<M>(c, "fmi2GetString", "String", vr, nvr) }
            }
            /// FMI 2.0 `fmi2SetReal`.
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Real,
            ) -> fmi2Status {
                unsafe { glue::fmi2SetReal::<M>(c, vr, nvr, value) }
            }
            /// FMI 2.0 `fmi2SetInteger` (the Enumeration `contact`).
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Integer,
            ) -> fmi2Status {
                unsafe { glue::fmi2SetInteger::<M>(c, vr, nvr, value) }
            }
            /// FMI 2.0 `fmi2SetBoolean` (no Boolean variables).
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                _value: *const fmi2Boolean,
            ) -> fmi2Status {
                unsafe { glue::no_variables::<M>(c, "fmi2SetBoolean", "Boolean", vr, nvr) }
            }
            /// FMI 2.0 `fmi2SetString` (no String variables).
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                _value: *const fmi2String,
            ) -> fmi2Status {
                unsafe { glue::no_variables::<M>(c, "fmi2SetString", "String", vr, nvr) }
            }
            /// FMI 2.0 `fmi2GetFMUstate`.
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                FMUstate: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { glue::fmi2GetFMUstate::<M>(c, FMUstate) }
            }
            /// FMI 2.0 `fmi2SetFMUstate`.
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: fmi2Component,
                FMUstate: fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { glue::fmi2SetFMUstate::<M>(c, FMUstate) }
            }
            /// FMI 2.0 `fmi2FreeFMUstate`.
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                FMUstate: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { glue::fmi2FreeFMUstate::<M>(c, FMUstate) }
            }
            /// FMI 2.0 `fmi2SerializedFMUstateSize` (not supported).
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                _FMUstate: fmi2FMUstate,
                _size: *mut usize,
            ) -> fmi2Status {
                unsafe {
                    glue::unsupported::<M>(
                        c,
                        "fmi2SerializedFMUstateSize",
                        "canSerializeFMUstate is false",
                    )
                }
            }
            /// FMI 2.0 `fmi2SerializeFMUstate` (not supported).
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                _FMUstate: fmi2FMUstate,
                _serializedState: *mut fmi2Byte,
                _size: usize,
            ) -> fmi2Status {
                unsafe {
                    glue::unsupported::<M>(
                        c,
                        "fmi2SerializeFMUstate",
                        "canSerializeFMUstate is false",
                    )
                }
            }
            /// FMI 2.0 `fmi2DeSerializeFMUstate` (not supported).
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                _serializedState: *const fmi2Byte,
                _size: usize,
                _FMUstate: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe {
                    glue::unsupported::<M>(
                        c,
                        "fmi2DeSerializeFMUstate",
                        "canSerializeFMUstate is false",
                    )
                }
            }
            /// FMI 2.0 `fmi2GetDirectionalDerivative` (not supported).
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                _vUnknown_ref: *const fmi2ValueReference,
                _nUnknown: usize,
                _vKnown_ref: *const fmi2ValueReference,
                _nKnown: usize,
                _dvKnown: *const fmi2Real,
                _dvUnknown: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe {
                    glue::unsupported::<M>(
                        c,
                        "fmi2GetDirectionalDerivative",
                        "providesDirectionalDerivative is false",
                    )
                }
            }
            /// FMI 2.0 `fmi2EnterEventMode`.
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
                unsafe { glue::fmi2EnterEventMode::<M>(c) }
            }
            /// FMI 2.0 `fmi2NewDiscreteStates`.
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(
                c: fmi2Component,
                fmi2eventInfo: *mut fmi2EventInfo,
            ) -> fmi2Status {
                unsafe { glue::fmi2NewDiscreteStates::<M>(c, fmi2eventInfo) }
            }
            /// FMI 2.0 `fmi2EnterContinuousTimeMode`.
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
                unsafe { glue::fmi2EnterContinuousTimeMode::<M>(c) }
            }
            /// FMI 2.0 `fmi2CompletedIntegratorStep`.
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: fmi2Component,
                noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
                enterEventMode: *mut fmi2Boolean,
                terminateSimulation: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe {
                    glue::fmi2CompletedIntegratorStep::<M>(
                        c,
                        noSetFMUStatePriorToCurrentPoint,
                        enterEventMode,
                        terminateSimulation,
                    )
                }
            }
            /// FMI 2.0 `fmi2SetTime`.
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
                unsafe { glue::fmi2SetTime::<M>(c, time) }
            }
            /// FMI 2.0 `fmi2SetContinuousStates`.
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetContinuousStates(
                c: fmi2Component,
                x: *const fmi2Real,
                nx: usize,
            ) -> fmi2Status {
                unsafe { glue::fmi2SetContinuousStates::<M>(c, x, nx) }
            }
            /// FMI 2.0 `fmi2GetDerivatives`.
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetDerivatives(
                c: fmi2Component,
                derivatives: *mut fmi2Real,
                nx: usize,
            ) -> fmi2Status {
                unsafe { glue::fmi2GetDerivatives::<M>(c, derivatives, nx) }
            }
            /// FMI 2.0 `fmi2GetEventIndicators`.
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetEventIndicators(
                c: fmi2Component,
                eventIndicators: *mut fmi2Real,
                ni: usize,
            ) -> fmi2Status {
                unsafe { glue::fmi2GetEventIndicators::<M>(c, eventIndicators, ni) }
            }
            /// FMI 2.0 `fmi2GetContinuousStates`.
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetContinuousStates(
                c: fmi2Component,
                x: *mut fmi2Real,
                nx: usize,
            ) -> fmi2Status {
                unsafe { glue::fmi2GetContinuousStates::<M>(c, x, nx) }
            }
            /// FMI 2.0 `fmi2GetNominalsOfContinuousStates`.
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
                c: fmi2Component,
                x_nominal: *mut fmi2Real,
                nx: usize,
            ) -> fmi2Status {
                unsafe { glue::fmi2GetNominalsOfContinuousStates::<M>(c, x_nominal, nx) }
            }
            /// FMI 2.0 `fmi2SetRealInputDerivatives` (not supported: inputs are held).
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _nvr: usize,
                _order: *const fmi2Integer,
                _value: *const fmi2Real,
            ) -> fmi2Status {
                unsafe {
                    glue::unsupported::<M>(
                        c,
                        "fmi2SetRealInputDerivatives",
                        "canInterpolateInputs is false: inputs are held over a step",
                    )
                }
            }
            /// FMI 2.0 `fmi2GetRealOutputDerivatives` (not supported).
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _nvr: usize,
                _order: *const fmi2Integer,
                _value: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe {
                    glue::unsupported::<M>(
                        c,
                        "fmi2GetRealOutputDerivatives",
                        "maxOutputDerivativeOrder is 0",
                    )
                }
            }
            /// FMI 2.0 `fmi2DoStep`.
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                currentCommunicationPoint: fmi2Real,
                communicationStepSize: fmi2Real,
                noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
            ) -> fmi2Status {
                unsafe {
                    glue::fmi2DoStep::<M>(
                        c,
                        currentCommunicationPoint,
                        communicationStepSize,
                        noSetFMUStatePriorToCurrentPoint,
                    )
                }
            }
            /// FMI 2.0 `fmi2CancelStep` (not supported: steps are synchronous).
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                unsafe {
                    glue::unsupported::<M>(c, "fmi2CancelStep", "canRunAsynchronuously is false")
                }
            }
            /// FMI 2.0 `fmi2GetStatus` (not supported: steps are synchronous).
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                _s: fmi2StatusKind,
                _value: *mut fmi2Status,
            ) -> fmi2Status {
                unsafe {
                    glue::unsupported::<M>(c, "fmi2GetStatus", "canRunAsynchronuously is false")
                }
            }
            /// FMI 2.0 `fmi2GetRealStatus` (not supported).
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                _s: fmi2StatusKind,
                _value: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe {
                    glue::unsupported::<M>(c, "fmi2GetRealStatus", "canRunAsynchronuously is false")
                }
            }
            /// FMI 2.0 `fmi2GetIntegerStatus` (not supported).
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                _s: fmi2StatusKind,
                _value: *mut fmi2Integer,
            ) -> fmi2Status {
                unsafe {
                    glue::unsupported::<M>(
                        c,
                        "fmi2GetIntegerStatus",
                        "canRunAsynchronuously is false",
                    )
                }
            }
            /// FMI 2.0 `fmi2GetBooleanStatus` (not supported).
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                _s: fmi2StatusKind,
                _value: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe {
                    glue::unsupported::<M>(
                        c,
                        "fmi2GetBooleanStatus",
                        "canRunAsynchronuously is false",
                    )
                }
            }
            /// FMI 2.0 `fmi2GetStringStatus` (not supported).
            /// # Safety
            /// Called by an FMI importer per FMI 2.0.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                _s: fmi2StatusKind,
                _value: *mut fmi2String,
            ) -> fmi2Status {
                unsafe {
                    glue::unsupported::<M>(
                        c,
                        "fmi2GetStringStatus",
                        "canRunAsynchronuously is false",
                    )
                }
            }
        }
    };
}

// The README's Rust blocks are doctests of this crate, the one that depends on everything they
// use (core for the tour, this crate for `export_fmu!`): they must compile as pasted.
#[cfg(doctest)]
#[doc = include_str!("../../README.md")]
struct ReadmeDoctests;
