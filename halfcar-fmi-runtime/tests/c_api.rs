//! The exported C functions called as an importer calls them (from Rust, through the rlib):
//! a whole Co-Simulation and Model Exchange start from an FMU's resources folder, errors
//! through the logger, and the refusals: a null instance, a GUID from another FMU, no
//! resources, unsupported calls.

use std::ffi::{CStr, CString, c_char, c_void};
use std::sync::Mutex;

use halfcar_core::RuntimeModel;
use halfcar_fmi::ffi::*;
use halfcar_fmi::resources::Vehicle;
use halfcar_fmi_runtime::fmi2::*;

static LOG: Mutex<Vec<String>> = Mutex::new(Vec::new());

/// A logger for the tests. Stable Rust cannot define a variadic function; the FMU calls its
/// logger with no variadic arguments (the message is the format), and on x86-64 System V a
/// call through a variadic pointer with only the fixed arguments reaches a function of those
/// arguments unchanged.
unsafe extern "C" fn logger(
    _env: fmi2ComponentEnvironment,
    _name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
) {
    let text = unsafe { CStr::from_ptr(message) }
        .to_string_lossy()
        .into_owned();
    let cat = unsafe { CStr::from_ptr(category) }
        .to_string_lossy()
        .into_owned();
    LOG.lock()
        .unwrap()
        .push(format!("{status:?} {cat}: {text}"));
}

type Plain =
    unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String);
type Variadic = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    ...
);

fn callbacks() -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        // SAFETY: see `logger`.
        logger: Some(unsafe { std::mem::transmute::<Plain, Variadic>(logger as Plain) }),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut::<c_void>(),
    }
}

fn logged() -> String {
    LOG.lock().unwrap().join("\n")
}

/// A resources folder for the 4x4, its URI and its GUID.
fn resources() -> (tempfile::TempDir, CString, CString) {
    let dir = tempfile::tempdir().unwrap();
    let v = Vehicle::new("4x4", &RuntimeModel::paper(&[2.38, -2.38]).unwrap(), 1e-3);
    std::fs::write(dir.path().join("vehicle.toml"), v.to_toml()).unwrap();
    let uri = CString::new(format!("file://{}", dir.path().display())).unwrap();
    (dir, uri, CString::new(v.guid).unwrap())
}

fn instantiate(
    kind: fmi2Type,
    guid: &CStr,
    uri: *const c_char,
    cb: &fmi2CallbackFunctions,
) -> fmi2Component {
    unsafe {
        fmi2Instantiate(
            c"test".as_ptr(),
            kind,
            guid.as_ptr(),
            uri,
            cb,
            fmi2False,
            fmi2False,
        )
    }
}

#[test]
fn co_simulation_through_the_c_functions() {
    let (_dir, uri, guid) = resources();
    let cb = callbacks();
    let c = instantiate(fmi2Type::fmi2CoSimulation, &guid, uri.as_ptr(), &cb);
    assert!(!c.is_null(), "{}", logged());
    use fmi2Status::fmi2OK;
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
            fmi2OK
        );
        // The parameters' values come from the resources: mb follows zr (2), the states and
        // their derivatives (2 x 8), defl and ftyre (2 x 2) and the two accelerations.
        let mb_vr: u32 = 2 + 2 * 8 + 2 * 2 + 2;
        let mut mb = 0.0;
        assert_eq!(fmi2GetReal(c, &mb_vr, 1, &mut mb), fmi2OK);
        assert_eq!(mb, 11_000.0);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        let road = [0.05, 0.05];
        assert_eq!(fmi2SetReal(c, [0, 1].as_ptr(), 2, road.as_ptr()), fmi2OK);
        for k in 0..3000 {
            assert_eq!(fmi2DoStep(c, k as f64 * 1e-3, 1e-3, fmi2True), fmi2OK);
        }
        let mut bounce = 0.0;
        assert_eq!(fmi2GetReal(c, &2, 1, &mut bounce), fmi2OK);
        assert!((bounce - 0.05).abs() < 5e-3, "{bounce}");
        // Roll back one step.
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut state), fmi2OK);
        assert_eq!(fmi2DoStep(c, 3.0, 1e-3, fmi2False), fmi2OK);
        assert_eq!(fmi2SetFMUstate(c, state), fmi2OK);
        let mut again = 0.0;
        assert_eq!(fmi2GetReal(c, &2, 1, &mut again), fmi2OK);
        assert_eq!(again, bounce);
        assert_eq!(fmi2FreeFMUstate(c, &mut state), fmi2OK);
        assert!(state.is_null());
        // Unsupported and wrong calls: fmi2Error, and the logger says why.
        let e = fmi2Status::fmi2Error;
        assert_eq!(fmi2SerializeFMUstate(c, state, std::ptr::null_mut(), 0), e);
        assert_eq!(fmi2DoStep(c, 7.0, 1e-3, fmi2False), e);
        // zr1 is no Integer; the one Integer is the Enumeration `contact`, last of the 35
        // variables of a 4x4: 0, unilateral.
        let mut contact = -1;
        assert_eq!(fmi2GetInteger(c, &0, 1, &mut contact), e);
        assert_eq!(fmi2GetInteger(c, &34, 1, &mut contact), fmi2OK);
        assert_eq!(contact, 0);
        assert_eq!(fmi2GetReal(c, std::ptr::null(), 1, &mut again), e);
        assert_eq!(
            fmi2GetReal(c, std::ptr::null(), 0, std::ptr::null_mut()),
            fmi2OK
        );
        assert_eq!(fmi2Terminate(c), fmi2OK);
        fmi2FreeInstance(c);
    }
    let said = logged();
    for needle in [
        "fmi2Error logStatusError: fmi2SerializeFMUstate is not supported by this FMU (canSerializeFMUstate is false)",
        "fmi2DoStep: currentCommunicationPoint = 7 s: allowed is the instance's time, 3 s",
        "fmi2GetInteger: no Integer variable has value reference 0",
        "fmi2GetReal: a null array for 1 values",
    ] {
        assert!(said.contains(needle), "no {needle:?} in\n{said}");
    }
}

#[test]
fn instantiation_refuses_what_does_not_fit() {
    let (_dir, uri, guid) = resources();
    let cb = callbacks();
    let other = c"{00000000-0000-0000-0000-000000000000}";
    assert!(instantiate(fmi2Type::fmi2ModelExchange, other, uri.as_ptr(), &cb).is_null());
    assert!(instantiate(fmi2Type::fmi2ModelExchange, &guid, std::ptr::null(), &cb).is_null());
    let nowhere = c"file:///nonexistent/halfcar/resources";
    assert!(instantiate(fmi2Type::fmi2ModelExchange, &guid, nowhere.as_ptr(), &cb).is_null());
    // Without a logger it still refuses, quietly.
    let silent = fmi2CallbackFunctions { logger: None, ..cb };
    assert!(instantiate(fmi2Type::fmi2CoSimulation, other, uri.as_ptr(), &silent).is_null());
    let said = logged();
    for needle in [
        "fmi2Error logStatusError: fmi2Instantiate: fmuGUID {00000000-0000-0000-0000-000000000000}: the resources are for",
        "fmi2Instantiate: resources (none): the runtime FMU needs its resources folder",
        "the runtime FMU needs its resources folder: fmuResourceLocation was null",
        "resources /nonexistent/halfcar/resources/vehicle.toml: cannot read",
    ] {
        assert!(said.contains(needle), "no {needle:?} in\n{said}");
    }
    // A null instance: an error, and nothing to crash on.
    unsafe {
        assert_eq!(
            fmi2EnterInitializationMode(std::ptr::null_mut()),
            fmi2Status::fmi2Error
        );
        fmi2FreeInstance(std::ptr::null_mut());
    }
}

#[test]
fn model_exchange_through_the_c_functions() {
    let (_dir, uri, guid) = resources();
    let cb = callbacks();
    let c = instantiate(fmi2Type::fmi2ModelExchange, &guid, uri.as_ptr(), &cb);
    assert!(!c.is_null(), "{}", logged());
    use fmi2Status::fmi2OK;
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2SetReal(c, &0, 1, &0.1), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        let mut info = fmi2EventInfo {
            newDiscreteStatesNeeded: fmi2True,
            ..Default::default()
        };
        assert_eq!(fmi2NewDiscreteStates(c, &mut info), fmi2OK);
        assert_eq!(info.newDiscreteStatesNeeded, fmi2False);
        assert_eq!(fmi2EnterContinuousTimeMode(c), fmi2OK);
        let mut x = [0.0; 8];
        let mut dx = [1.0; 8];
        assert_eq!(fmi2GetContinuousStates(c, x.as_mut_ptr(), 8), fmi2OK);
        assert_eq!(fmi2GetDerivatives(c, dx.as_mut_ptr(), 8), fmi2OK);
        // At rest on the initial road (front wheel up): nose up, velocities and accelerations 0.
        assert!(x[1] > 0.0 && x[4..].iter().all(|&v| v == 0.0), "{x:?}");
        assert!(dx.iter().all(|d| d.abs() < 1e-9), "{dx:?}");
        assert_eq!(
            fmi2GetDerivatives(c, dx.as_mut_ptr(), 7),
            fmi2Status::fmi2Error
        );
        assert_eq!(fmi2SetTime(c, 0.5), fmi2OK);
        let (mut enter, mut stop) = (fmi2True, fmi2True);
        assert_eq!(
            fmi2CompletedIntegratorStep(c, fmi2True, &mut enter, &mut stop),
            fmi2OK
        );
        assert_eq!((enter, stop), (fmi2False, fmi2False));
        assert_eq!(fmi2GetEventIndicators(c, std::ptr::null_mut(), 0), fmi2OK);
        fmi2FreeInstance(c);
    }
    assert!(logged().contains("fmi2GetDerivatives: nx = 7: this FMU has 8 continuous states"));
}
