//! The FMI 2.0 C functions, generic over the model: [`crate::export_fmu!`] exports one
//! `#[no_mangle] extern "C"` function per prototype of `fmi2Functions.h`, each calling the
//! function of the same name here with `M` fixed.
//!
//! Every function catches panics (none may cross into the importer's C code), checks its
//! pointers, and reports every error through the importer's logger (category
//! `logStatusError`) before returning `fmi2Error`.
#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]

use std::ffi::{CStr, CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};

use halfcar_core::Model;

use crate::FmiError;
use crate::ffi::*;
use crate::instance::{Instance, Interface, Snapshot};
use crate::resources::{Loader, folder_of_uri};

/// The importer's logger and the instance's name, to report through.
#[derive(Debug)]
pub struct Logger {
    name: CString,
    callbacks: Option<fmi2CallbackFunctions>,
    /// Debug messages on (errors are always reported).
    pub on: bool,
}

impl Logger {
    /// Sends `message` with `status` (category `logStatusError` for errors, `logAll`
    /// otherwise). The message is the format itself with every `%` doubled and no arguments:
    /// a logger that formats (as FMI asks) prints it as it is, and one that does not (FMPy's
    /// Python callbacks without its C proxy) still gets the text, not a bare `%s`.
    pub fn log(&self, status: fmi2Status, message: &str) {
        let Some(cb) = self.callbacks else { return };
        let Some(logger) = cb.logger else { return };
        let category: &CStr = if status == fmi2Status::fmi2OK {
            c"logAll"
        } else {
            c"logStatusError"
        };
        let text =
            CString::new(message.replace('\0', " ").replace('%', "%%")).expect("NULs replaced");
        // SAFETY: the importer gave this logger for this instance; every string is
        // NUL-terminated and lives across the call.
        unsafe {
            logger(
                cb.componentEnvironment,
                self.name.as_ptr(),
                status,
                category.as_ptr(),
                text.as_ptr(),
            );
        }
    }
}

/// What the importer's `fmi2Component` points to.
#[derive(Debug)]
pub struct Component<M: Model> {
    /// Where messages go.
    pub logger: Logger,
    /// The instance.
    pub instance: Instance<M>,
}

fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic without a message".into())
}

/// Runs `f` on the instance behind `c`: null `c` is an error (with no logger to tell), a
/// panic is caught and logged, an error is logged; both return `fmi2Error`.
unsafe fn with<M: Model>(
    c: fmi2Component,
    function: &'static str,
    f: impl FnOnce(&mut Component<M>) -> Result<(), FmiError>,
) -> fmi2Status {
    if c.is_null() {
        return fmi2Status::fmi2Error;
    }
    // SAFETY: a non-null fmi2Component is one fmi2Instantiate returned (FMI 2.0 requires
    // it), a Box<Component<M>> not yet freed.
    let comp = unsafe { &mut *(c as *mut Component<M>) };
    match catch_unwind(AssertUnwindSafe(|| f(comp))) {
        Ok(Ok(())) => fmi2Status::fmi2OK,
        Ok(Err(e)) => {
            comp.logger.log(fmi2Status::fmi2Error, &e.to_string());
            fmi2Status::fmi2Error
        }
        Err(p) => {
            let e = FmiError::Panic {
                function,
                message: panic_message(&*p),
            };
            comp.logger.log(fmi2Status::fmi2Error, &e.to_string());
            fmi2Status::fmi2Error
        }
    }
}

/// `n` items at `p` (null allowed when `n` is 0).
unsafe fn slice<'a, T>(function: &'static str, p: *const T, n: usize) -> Result<&'a [T], FmiError> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(FmiError::Argument {
            function,
            message: format!("a null array for {n} values"),
        });
    }
    // SAFETY: the importer passes arrays of n items (FMI 2.0).
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// `n` writable items at `p` (null allowed when `n` is 0).
unsafe fn slice_mut<'a, T>(
    function: &'static str,
    p: *mut T,
    n: usize,
) -> Result<&'a mut [T], FmiError> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(FmiError::Argument {
            function,
            message: format!("a null array for {n} values"),
        });
    }
    // SAFETY: as in `slice`, and the importer does not alias output arrays.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

unsafe fn string(p: fmi2String) -> Option<String> {
    // SAFETY: FMI strings are NUL-terminated.
    (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

/// `fmi2GetTypesPlatform`.
pub fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`.
pub fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate`: builds the model with `load` from the resource location, checks the
/// GUID; on any failure logs why and returns null.
pub unsafe fn fmi2Instantiate<M: Model>(
    load: Loader<M>,
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the importer's pointers, per FMI 2.0 (null allowed for the callbacks here).
        let name = unsafe { string(instanceName) }.unwrap_or_default();
        let logger = Logger {
            name: CString::new(name.replace('\0', " ")).expect("NULs replaced"),
            callbacks: unsafe { functions.as_ref() }.copied(),
            on: loggingOn != fmi2False,
        };
        let fail = |e: FmiError| {
            // The resources' errors do not name the function; the others do.
            let text = match e {
                FmiError::Resources { .. } => format!("fmi2Instantiate: {e}"),
                _ => e.to_string(),
            };
            logger.log(fmi2Status::fmi2Error, &text);
        };
        // `fmi2Type` is a C enum: read it as the integer it is, since an importer could
        // pass a value that is no variant.
        let raw: i32 = unsafe { *(&fmuType as *const fmi2Type as *const i32) };
        let interface = match raw {
            0 => Interface::ModelExchange,
            1 => Interface::CoSimulation,
            other => {
                fail(FmiError::Argument {
                    function: "fmi2Instantiate",
                    message: format!(
                        "fmuType = {other}: allowed is 0 (Model Exchange) or 1 (Co-Simulation)"
                    ),
                });
                return std::ptr::null_mut();
            }
        };
        let location = unsafe { string(fmuResourceLocation) };
        let dir = match location.as_deref().map(|l| (l, folder_of_uri(l))) {
            Some((l, None)) => {
                fail(FmiError::Resources {
                    path: l.to_string(),
                    message: "allowed is a file: URI of a local folder".into(),
                });
                return std::ptr::null_mut();
            }
            Some((_, Some(d))) => Some(d),
            None => None,
        };
        let setup = match load(dir.as_deref()) {
            Ok(s) => s,
            Err(e) => {
                fail(e);
                return std::ptr::null_mut();
            }
        };
        let guid = unsafe { string(fmuGUID) };
        if let (Some(expected), Some(given)) = (&setup.guid, &guid)
            && expected != given
        {
            fail(FmiError::Argument {
                function: "fmi2Instantiate",
                message: format!(
                    "fmuGUID {given}: the resources are for {expected} (a library and resources from different FMUs)"
                ),
            });
            return std::ptr::null_mut();
        }
        let comp = Box::new(Component {
            logger,
            instance: Instance::new(setup, interface),
        });
        Box::into_raw(comp) as fmi2Component
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// `fmi2FreeInstance`.
pub unsafe fn fmi2FreeInstance<M: Model>(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    // SAFETY: c came from Box::into_raw in fmi2Instantiate and is freed once (FMI 2.0).
    let _ = catch_unwind(AssertUnwindSafe(|| {
        drop(unsafe { Box::from_raw(c as *mut Component<M>) })
    }));
}

/// `fmi2SetDebugLogging`: turns debug messages on or off (the categories are not told apart:
/// there is one).
pub unsafe fn fmi2SetDebugLogging<M: Model>(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    _nCategories: usize,
    _categories: *const fmi2String,
) -> fmi2Status {
    unsafe {
        with::<M>(c, "fmi2SetDebugLogging", |comp| {
            comp.logger.on = loggingOn != fmi2False;
            Ok(())
        })
    }
}

/// `fmi2SetupExperiment`: the start time (tolerance and stop time are not needed).
pub unsafe fn fmi2SetupExperiment<M: Model>(
    c: fmi2Component,
    _toleranceDefined: fmi2Boolean,
    _tolerance: fmi2Real,
    startTime: fmi2Real,
    _stopTimeDefined: fmi2Boolean,
    _stopTime: fmi2Real,
) -> fmi2Status {
    unsafe {
        with::<M>(c, "fmi2SetupExperiment", |comp| {
            comp.instance.setup_experiment(startTime)
        })
    }
}

/// `fmi2EnterInitializationMode`.
pub unsafe fn fmi2EnterInitializationMode<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        with::<M>(c, "fmi2EnterInitializationMode", |comp| {
            comp.instance.enter_initialization()
        })
    }
}

/// `fmi2ExitInitializationMode`.
pub unsafe fn fmi2ExitInitializationMode<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        with::<M>(c, "fmi2ExitInitializationMode", |comp| {
            comp.instance.exit_initialization()
        })
    }
}

/// `fmi2Terminate`.
pub unsafe fn fmi2Terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe { with::<M>(c, "fmi2Terminate", |comp| comp.instance.terminate()) }
}

/// `fmi2Reset`.
pub unsafe fn fmi2Reset<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        with::<M>(c, "fmi2Reset", |comp| {
            comp.instance.reset();
            Ok(())
        })
    }
}

/// `fmi2GetReal`.
pub unsafe fn fmi2GetReal<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe { get_each::<M, _>(c, "fmi2GetReal", vr, nvr, value, Instance::get_real) }
}

/// `fmi2SetReal`.
pub unsafe fn fmi2SetReal<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe { set_each::<M, _>(c, "fmi2SetReal", vr, nvr, value, Instance::set_real) }
}

/// `fmi2GetInteger`: the one Integer (Enumeration) variable is `contact`.
pub unsafe fn fmi2GetInteger<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe { get_each::<M, _>(c, "fmi2GetInteger", vr, nvr, value, Instance::get_integer) }
}

/// `fmi2SetInteger`.
pub unsafe fn fmi2SetInteger<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    unsafe { set_each::<M, _>(c, "fmi2SetInteger", vr, nvr, value, Instance::set_integer) }
}

/// `fmi2Get<Type>`: each of the `nvr` value references read into `value`.
unsafe fn get_each<M: Model, T>(
    c: fmi2Component,
    function: &'static str,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    get: fn(&Instance<M>, u32) -> Result<T, FmiError>,
) -> fmi2Status {
    unsafe {
        with::<M>(c, function, |comp| {
            let vr = slice(function, vr, nvr)?;
            let value = slice_mut(function, value, nvr)?;
            for (v, &r) in value.iter_mut().zip(vr) {
                *v = get(&comp.instance, r)?;
            }
            Ok(())
        })
    }
}

/// `fmi2Set<Type>`: each of the `nvr` values written to its value reference.
unsafe fn set_each<M: Model, T: Copy>(
    c: fmi2Component,
    function: &'static str,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    set: fn(&mut Instance<M>, u32, T) -> Result<(), FmiError>,
) -> fmi2Status {
    unsafe {
        with::<M>(c, function, |comp| {
            let vr = slice(function, vr, nvr)?;
            let value = slice(function, value, nvr)?;
            for (&v, &r) in value.iter().zip(vr) {
                set(&mut comp.instance, r, v)?;
            }
            Ok(())
        })
    }
}

/// `fmi2Get/SetBoolean`, `String`: the FMU has no variables of these types, so
/// any value reference is an error (an empty list is fine).
pub unsafe fn no_variables<M: Model>(
    c: fmi2Component,
    function: &'static str,
    kind: &'static str,
    vr: *const fmi2ValueReference,
    nvr: usize,
) -> fmi2Status {
    unsafe {
        with::<M>(c, function, |_| match slice(function, vr, nvr)?.first() {
            None => Ok(()),
            Some(&vr) => Err(FmiError::UnknownReference { function, vr, kind }),
        })
    }
}

/// An optional function this FMU does not provide: logged, `fmi2Error`.
pub unsafe fn unsupported<M: Model>(
    c: fmi2Component,
    function: &'static str,
    why: &'static str,
) -> fmi2Status {
    unsafe {
        with::<M>(c, function, |_| {
            Err(FmiError::Unsupported { function, why })
        })
    }
}

/// `fmi2GetFMUstate`: a new snapshot into `*FMUstate`, or the one there overwritten.
pub unsafe fn fmi2GetFMUstate<M: Model>(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: &str = "fmi2GetFMUstate";
    unsafe {
        with::<M>(c, F, |comp| {
            let slot = FMUstate.as_mut().ok_or(FmiError::Argument {
                function: F,
                message: "FMUstate is a null pointer".into(),
            })?;
            let snap = comp.instance.get_fmu_state();
            if slot.is_null() {
                *slot = Box::into_raw(Box::new(snap)) as fmi2FMUstate;
            } else {
                // SAFETY: a non-null state is one this function made for this model type.
                *(*slot as *mut Snapshot<M>) = snap;
            }
            Ok(())
        })
    }
}

/// `fmi2SetFMUstate`.
pub unsafe fn fmi2SetFMUstate<M: Model>(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2SetFMUstate";
    unsafe {
        with::<M>(c, F, |comp| {
            // SAFETY: as in fmi2GetFMUstate.
            let snap = (FMUstate as *const Snapshot<M>)
                .as_ref()
                .ok_or(FmiError::Argument {
                    function: F,
                    message: "FMUstate is null: allowed is one fmi2GetFMUstate made".into(),
                })?;
            comp.instance.set_fmu_state(snap);
            Ok(())
        })
    }
}

/// `fmi2FreeFMUstate`: frees `*FMUstate` and sets it to null.
pub unsafe fn fmi2FreeFMUstate<M: Model>(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        with::<M>(c, "fmi2FreeFMUstate", |_| {
            if let Some(slot) = FMUstate.as_mut()
                && !slot.is_null()
            {
                // SAFETY: made by Box::into_raw in fmi2GetFMUstate, freed once.
                drop(Box::from_raw(*slot as *mut Snapshot<M>));
                *slot = std::ptr::null_mut();
            }
            Ok(())
        })
    }
}

/// `fmi2EnterEventMode`.
pub unsafe fn fmi2EnterEventMode<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        with::<M>(c, "fmi2EnterEventMode", |comp| {
            comp.instance.enter_event_mode()
        })
    }
}

/// `fmi2NewDiscreteStates`: there are no discrete states or events; all flags false.
pub unsafe fn fmi2NewDiscreteStates<M: Model>(
    c: fmi2Component,
    info: *mut fmi2EventInfo,
) -> fmi2Status {
    const F: &str = "fmi2NewDiscreteStates";
    unsafe {
        with::<M>(c, F, |comp| {
            comp.instance.check_event_mode(F)?;
            let info = info.as_mut().ok_or(FmiError::Argument {
                function: F,
                message: "fmi2eventInfo is a null pointer".into(),
            })?;
            *info = fmi2EventInfo::default();
            Ok(())
        })
    }
}

/// `fmi2EnterContinuousTimeMode`.
pub unsafe fn fmi2EnterContinuousTimeMode<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        with::<M>(c, "fmi2EnterContinuousTimeMode", |comp| {
            comp.instance.enter_continuous_mode()
        })
    }
}

/// `fmi2CompletedIntegratorStep`: never asks for an event or for the end.
pub unsafe fn fmi2CompletedIntegratorStep<M: Model>(
    c: fmi2Component,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2CompletedIntegratorStep";
    unsafe {
        with::<M>(c, F, |comp| {
            comp.instance.check_continuous(F)?;
            for p in [enterEventMode, terminateSimulation] {
                if let Some(p) = p.as_mut() {
                    *p = fmi2False;
                }
            }
            Ok(())
        })
    }
}

/// `fmi2SetTime`.
pub unsafe fn fmi2SetTime<M: Model>(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    unsafe { with::<M>(c, "fmi2SetTime", |comp| comp.instance.set_time(time)) }
}

/// `fmi2SetContinuousStates`.
pub unsafe fn fmi2SetContinuousStates<M: Model>(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    const F: &str = "fmi2SetContinuousStates";
    unsafe { with::<M>(c, F, |comp| comp.instance.set_states(slice(F, x, nx)?)) }
}

/// `fmi2GetDerivatives`.
pub unsafe fn fmi2GetDerivatives<M: Model>(
    c: fmi2Component,
    derivatives: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    const F: &str = "fmi2GetDerivatives";
    unsafe {
        with::<M>(c, F, |comp| {
            comp.instance.derivatives(slice_mut(F, derivatives, nx)?)
        })
    }
}

/// `fmi2GetEventIndicators`: there are none (`numberOfEventIndicators="0"`).
pub unsafe fn fmi2GetEventIndicators<M: Model>(
    c: fmi2Component,
    _eventIndicators: *mut fmi2Real,
    ni: usize,
) -> fmi2Status {
    const F: &str = "fmi2GetEventIndicators";
    unsafe {
        with::<M>(c, F, |_| {
            if ni == 0 {
                Ok(())
            } else {
                Err(FmiError::Argument {
                    function: F,
                    message: format!("ni = {ni}: this FMU has no event indicators"),
                })
            }
        })
    }
}

/// `fmi2GetContinuousStates`.
pub unsafe fn fmi2GetContinuousStates<M: Model>(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    const F: &str = "fmi2GetContinuousStates";
    unsafe {
        with::<M>(c, F, |comp| {
            comp.instance.check_continuous(F)?;
            comp.instance.check_len(F, nx)?;
            slice_mut(F, x, nx)?.copy_from_slice(comp.instance.states());
            Ok(())
        })
    }
}

/// `fmi2GetNominalsOfContinuousStates`: 1 for each (m, rad and their rates are all of order
/// 0.01 to 1 here).
pub unsafe fn fmi2GetNominalsOfContinuousStates<M: Model>(
    c: fmi2Component,
    x_nominal: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    const F: &str = "fmi2GetNominalsOfContinuousStates";
    unsafe {
        with::<M>(c, F, |comp| {
            comp.instance.check_len(F, nx)?;
            slice_mut(F, x_nominal, nx)?.fill(1.0);
            Ok(())
        })
    }
}

/// `fmi2DoStep`.
pub unsafe fn fmi2DoStep<M: Model>(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with::<M>(c, "fmi2DoStep", |comp| {
            comp.instance
                .do_step(currentCommunicationPoint, communicationStepSize)
        })
    }
}
