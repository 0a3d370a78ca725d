//! `halfcar fmu`: the vehicle as an FMI 2.0 FMU for other tools (Simulink, Dymola,
//! OpenModelica, FMPy).

use std::path::{Path, PathBuf};

use halfcar_core::error::Num;
use halfcar_core::{Method, SimOptions};
use halfcar_fmi::Fmu;

use super::flags::seconds;
use crate::error::{CliError, CliResult};
use crate::output::{Console, check_apart, emit};
use crate::vehicle::VehicleArgs;

/// File name of the FMI library every FMU of this command runs (the `halfcar-fmi-runtime`
/// crate's cdylib).
pub const LIBRARY: &str = "libhalfcar_fmi_runtime.so";

/// Environment variable naming that library's path, over the default next to `halfcar`.
pub const LIBRARY_ENV: &str = "HALFCAR_FMI_LIB";

/// The model identifier: the library's name inside the FMU, `binaries/linux64/halfcar.so`.
pub const IDENTIFIER: &str = "halfcar";

/// Export a vehicle as an FMI 2.0 FMU (Model Exchange and Co-Simulation, Linux x86-64).
///
/// The FMU is a zip: modelDescription.xml, binaries/linux64/halfcar.so (the runtime model,
/// any number of axles) and resources/vehicle.toml (the vehicle's values, also the parameters'
/// start values). The importer owns the road: it feeds the height under each wheel, delays
/// included.
///
/// Variables (SI units, names as in `simulate`'s CSV): inputs zr1..zrN (m); outputs bounce
/// (m), pitch (rad), zw1..zwN (m), defl1..deflN (m), ftyre1..ftyreN (N), bounce_accel (m/s^2),
/// pitch_accel (rad/s^2); parameters mb (kg), iy (kg m^2), kb1.. (N/m), cb1.. (N s/m), kw1..
/// (N/m), mw1.. (kg), settable until the end of initialisation. The run starts at rest in
/// static equilibrium on the inputs' road heights at initialisation. Co-Simulation steps by RK4
/// in substeps of at most --dt, the inputs held over each communication step.
///
/// Nonlinear model: the parameter contact (Enumeration, fmi2SetInteger: 0 unilateral, the
/// default, 1 linear) sets the tyre law; under unilateral contact ftyre1.. is floored at minus
/// the static load. A vehicle file's stops and rebound damping become the parameters
/// cb_rebound1.. (N s/m), bump_gap1.., bump_k1.., rebound_gap1.., rebound_k1.. (m, N/m), for
/// the elements it gives only (give a stop with bump_k = 0 to have its parameters without a
/// stop). tyre_radius is refused: the FMU's road is its input, known only up to now, and the
/// envelope needs the road ahead (feed the enveloped profile as zr1.. instead).
///
/// The library is found next to this halfcar binary (target/release or target/debug), or at
/// $HALFCAR_FMI_LIB; build it with `cargo build --release -p halfcar-fmi-runtime`.
///
/// Examples:
///   halfcar fmu --vehicle 8x8 -o apc.fmu
///   halfcar fmu --vehicle vehicles/6x6.toml -o 6x6.fmu --dt 5e-4
///   halfcar fmu --axles=2.4,0.8,-0.8,-2.4 -o custom.fmu
///
/// Exit status: 0 done; 2 bad input (a flag, a vehicle file, the library missing); 1 the FMU
/// could not be written.
#[derive(Clone, Debug, clap::Args)]
#[command(verbatim_doc_comment)]
// The FMU always carries the runtime model (the same equations as the generated presets):
// `--model`, which chooses between the two, has nothing to choose here.
#[command(mut_arg("model", |a| a.hide(true)))]
pub struct Args {
    /// The vehicle and its model kind (`--vehicle`, `--model`).
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    /// The FMU to write, e.g. apc.fmu (needed; replaced atomically; `-`: stdout).
    // Optional to clap, needed by `run`: clap's refusal names the flag on a second line, which
    // the CLI's one-line errors drop.
    #[arg(long, short, value_name = "NAME.fmu")]
    pub output: Option<PathBuf>,
    /// Largest Co-Simulation substep in s (RK4; at least 1e-9 s and below the model's RK4
    /// stability limit).
    #[arg(long, value_name = "S", default_value = "1e-3", value_parser = seconds, allow_hyphen_values = true)]
    pub dt: f64,
}

/// The smallest Co-Simulation substep `--dt` takes, s.
const MIN_SUBSTEP: f64 = 1e-9;

/// Where the FMI library is: `$HALFCAR_FMI_LIB` if set, else beside the running executable.
/// Missing: an input error that says which command builds it.
pub fn library() -> CliResult<PathBuf> {
    if let Some(p) = std::env::var_os(LIBRARY_ENV) {
        let p = PathBuf::from(p);
        if p.is_file() {
            return Ok(p);
        }
        return Err(CliError::input(format!(
            "{LIBRARY_ENV}={}: no such file; allowed is the path of {LIBRARY} (`cargo build --release -p halfcar-fmi-runtime` makes target/release/{LIBRARY})",
            p.display()
        )));
    }
    let exe = std::env::current_exe()
        .map_err(|e| CliError::io("cannot find the halfcar executable", e))?;
    let dir = exe.parent().unwrap_or(Path::new("."));
    let candidate = dir.join(LIBRARY);
    if candidate.is_file() {
        return Ok(candidate);
    }
    // The build that puts the library beside this binary: the profile folder it is in.
    let release = dir.file_name().is_some_and(|d| d != "debug");
    let command = if release {
        "cargo build --release -p halfcar-fmi-runtime"
    } else {
        "cargo build -p halfcar-fmi-runtime"
    };
    Err(CliError::input(format!(
        "the FMI library {} is missing: run `{command}` (or set {LIBRARY_ENV} to its path)",
        candidate.display()
    )))
}

/// Runs the command.
pub fn run(con: &mut Console<'_>, args: Args) -> CliResult {
    let output = args.output.as_deref().ok_or_else(|| {
        CliError::input(
            "fmu: --output NAME.fmu is needed: allowed is the FMU file to write (`-`: stdout)",
        )
    })?;
    let loaded = args.vehicle.load()?;
    // The name becomes the FMU's modelName: escaped, it is well-formed XML whatever it holds,
    // but a control character there is a mistake in the file, not a name a tool can show.
    if loaded.label.chars().any(char::is_control) {
        return Err(CliError::input(format!(
            "--vehicle: name {:?}: allowed is a name without control characters (it becomes the FMU's modelName)",
            loaded.label
        )));
    }
    check_apart(&args.vehicle.inputs(), &[("--output", output)], None)?;
    // An FMU has no t-end: the bound on the work is per host step, and below 1e-9 s a host
    // step of 1 ms is a million substeps or more.
    if args.dt < MIN_SUBSTEP {
        return Err(CliError::input(format!(
            "--dt = {}: allowed range is a substep of {} s or more (an FMU host step of 1 ms would take {} substeps)",
            Num(args.dt),
            Num(MIN_SUBSTEP),
            Num((1e-3 / args.dt).ceil())
        )));
    }
    // The same check `simulate --dt` makes: a substep the RK4 cannot take stably is refused
    // (over one substep: the FMU's run has no t-end of its own to quote).
    let check = SimOptions {
        dt: args.dt,
        t_end: args.dt,
        method: Method::Rk4,
        ..Default::default()
    };
    check.validate(&loaded.vehicle)?;
    // Allowed but inaccurate: said as `simulate` says it (the host's step is not ours to lower).
    if let Some(w) = halfcar_core::integrate::rk4_warning(&loaded.vehicle, args.dt) {
        crate::output::warn(con, format!("{w} (lower --dt)"));
    }
    halfcar_fmi::check_exportable(&loaded.vehicle).map_err(|e| {
        // Only a vehicle file can give a tyre radius: name it.
        let at = args
            .vehicle
            .file()
            .map(|p| format!("--vehicle {}: ", p.display()));
        CliError::input(format!("fmu: {}{e}", at.unwrap_or_default()))
    })?;
    let path = library()?;
    let library = std::fs::read(&path)
        .map_err(|e| CliError::input(format!("cannot read {}: {e}", path.display())))?;
    let fmu = Fmu::new(&loaded.label, &loaded.vehicle, args.dt, IDENTIFIER, library);
    emit(con, Some(output), |w| fmu.write(w))
}
