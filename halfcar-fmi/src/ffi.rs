//! The C types of `fmi2TypesPlatform.h` and `fmi2FunctionTypes.h` (FMI 2.0), as the exported
//! functions take and return them. Names follow the headers so the prototypes can be checked
//! against them line by line.
#![allow(non_camel_case_types, non_snake_case, non_upper_case_globals)]

use core::ffi::{c_char, c_int, c_uint, c_void};

/// An instance of the FMU, as the importer holds it (`fmi2Component`).
pub type fmi2Component = *mut c_void;
/// The importer's own pointer, handed back to its callbacks.
pub type fmi2ComponentEnvironment = *mut c_void;
/// A saved copy of an instance's state (`fmi2GetFMUstate`).
pub type fmi2FMUstate = *mut c_void;
/// A value reference: which variable.
pub type fmi2ValueReference = c_uint;
/// A real number.
pub type fmi2Real = f64;
/// An integer.
pub type fmi2Integer = c_int;
/// A boolean: [`fmi2True`] or [`fmi2False`].
pub type fmi2Boolean = c_int;
/// A character of a string.
pub type fmi2Char = c_char;
/// A NUL-terminated string.
pub type fmi2String = *const fmi2Char;
/// A byte of a serialised state.
pub type fmi2Byte = c_char;

/// `fmi2True`.
pub const fmi2True: fmi2Boolean = 1;
/// `fmi2False`.
pub const fmi2False: fmi2Boolean = 0;

/// What a call did (`fmi2Status`).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum fmi2Status {
    /// Done.
    fmi2OK,
    /// Done, with something to report.
    fmi2Warning,
    /// Not done; the importer may retry differently.
    fmi2Discard,
    /// Not done; the instance must not be used further except to free or reset it.
    fmi2Error,
    /// The instance is unusable.
    fmi2Fatal,
    /// Asynchronous work still running (never returned here).
    fmi2Pending,
}

/// Which interface an instance is for (`fmi2Type`).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum fmi2Type {
    /// The importer integrates the derivatives.
    fmi2ModelExchange,
    /// The FMU steps itself.
    fmi2CoSimulation,
}

/// What `fmi2Get*Status` asks about (`fmi2StatusKind`).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum fmi2StatusKind {
    /// The status of an asynchronous `fmi2DoStep`.
    fmi2DoStepStatus,
    /// Which asynchronous work is pending.
    fmi2PendingStatus,
    /// The last time a step succeeded.
    fmi2LastSuccessfulTime,
    /// Whether the slave wants to stop.
    fmi2Terminated,
}

/// The importer's logger: a printf-style format and its arguments.
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        componentEnvironment: fmi2ComponentEnvironment,
        instanceName: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        ...
    ),
>;
/// The importer's allocator (unused: the FMU declares `canNotUseMemoryManagementFunctions`).
pub type fmi2CallbackAllocateMemory =
    Option<unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void>;
/// The importer's deallocator (unused, as above).
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(obj: *mut c_void)>;
/// Called when an asynchronous step ends (unused: steps are synchronous).
pub type fmi2StepFinished = Option<
    unsafe extern "C" fn(componentEnvironment: fmi2ComponentEnvironment, status: fmi2Status),
>;

/// The callbacks the importer gives `fmi2Instantiate`.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct fmi2CallbackFunctions {
    /// Where every message goes.
    pub logger: fmi2CallbackLogger,
    /// See [`fmi2CallbackAllocateMemory`].
    pub allocateMemory: fmi2CallbackAllocateMemory,
    /// See [`fmi2CallbackFreeMemory`].
    pub freeMemory: fmi2CallbackFreeMemory,
    /// See [`fmi2StepFinished`].
    pub stepFinished: fmi2StepFinished,
    /// Handed back to the logger.
    pub componentEnvironment: fmi2ComponentEnvironment,
}

/// What `fmi2NewDiscreteStates` reports (Model Exchange).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct fmi2EventInfo {
    /// Another round of `fmi2NewDiscreteStates` is needed.
    pub newDiscreteStatesNeeded: fmi2Boolean,
    /// The model wants the simulation to stop.
    pub terminateSimulation: fmi2Boolean,
    /// The nominal values of the states changed.
    pub nominalsOfContinuousStatesChanged: fmi2Boolean,
    /// The states jumped.
    pub valuesOfContinuousStatesChanged: fmi2Boolean,
    /// `nextEventTime` holds a time event.
    pub nextEventTimeDefined: fmi2Boolean,
    /// The next time event, s.
    pub nextEventTime: fmi2Real,
}
