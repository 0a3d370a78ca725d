//! The FMI 2.0 library inside every FMU that `halfcar fmu` writes
//! (`binaries/linux64/halfcar.so`): the runtime model, of any number of axles, built at
//! `fmi2Instantiate` from the FMU's `resources/vehicle.toml`. See `halfcar-fmi` for the
//! functions and variables.
//!
//! Built with `cargo build --release -p halfcar-fmi-runtime` (or without `--release` for
//! `target/debug`), next to the `halfcar` binary, where `halfcar fmu` looks for it.
//!
//! ```
//! // The exported functions are plain Rust functions too.
//! let version = unsafe { std::ffi::CStr::from_ptr(halfcar_fmi_runtime::fmi2::fmi2GetVersion()) };
//! assert_eq!(version.to_str().unwrap(), "2.0");
//! ```

halfcar_fmi::export_fmu!(
    halfcar_core::RuntimeModel,
    halfcar_fmi::resources::load_runtime
);
