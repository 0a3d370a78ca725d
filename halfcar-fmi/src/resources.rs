//! `resources/vehicle.toml` inside an FMU: the vehicle the instance runs (layout, parameters,
//! substep), written by [`crate::Fmu`] and read at `fmi2Instantiate`.

use std::path::{Path, PathBuf};

use halfcar_core::{Model, Params, RuntimeModel};
use serde::{Deserialize, Serialize};

use crate::FmiError;

/// Name of the vehicle file in the FMU's `resources/` folder.
pub const VEHICLE_FILE: &str = "vehicle.toml";

/// The substep of Co-Simulation when nothing says otherwise, s (the paper's RK4 step).
pub const DEFAULT_DT: f64 = 1e-3;

/// The contents of `resources/vehicle.toml`, SI units.
///
/// ```
/// use halfcar_fmi::resources::Vehicle;
/// let v = Vehicle::new("4x4", &halfcar_core::RuntimeModel::paper(&[2.38, -2.38]).unwrap(), 1e-3);
/// let back = Vehicle::parse(&v.to_toml(), "vehicle.toml").unwrap();
/// assert_eq!(back.guid, v.guid);
/// assert_eq!(back.kb, vec![200_000.0; 2]);
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Vehicle {
    /// The FMU's GUID (the modelDescription's `guid`): an instance checks it against the one
    /// the importer passes.
    pub guid: String,
    /// The vehicle's name (the preset or the vehicle file's `name`).
    pub name: String,
    /// Largest Co-Simulation substep, s.
    pub dt: f64,
    /// Axle positions, m from the centre of gravity, front positive, front to rear.
    pub axles: Vec<f64>,
    /// Hull mass, kg.
    pub mb: f64,
    /// Hull pitch inertia, kg·m².
    pub iy: f64,
    /// Suspension stiffness per axle, N/m.
    pub kb: Vec<f64>,
    /// Suspension damping per axle, N·s/m.
    pub cb: Vec<f64>,
    /// Tyre stiffness per axle, N/m.
    pub kw: Vec<f64>,
    /// Wheel mass per axle, kg.
    pub mw: Vec<f64>,
}

impl Vehicle {
    /// The resource for `model` under `name` with substep `dt` (s); the GUID is a hash of
    /// everything else, so the same vehicle always gives the same FMU.
    pub fn new<M: Model>(name: &str, model: &M, dt: f64) -> Self {
        let p = model.params();
        let mut v = Vehicle {
            guid: String::new(),
            name: name.to_string(),
            dt,
            axles: model.positions().to_vec(),
            mb: p.mb,
            iy: p.iy,
            kb: p.kb,
            cb: p.cb,
            kw: p.kw,
            mw: p.mw,
        };
        v.guid = guid(&v.to_toml());
        v
    }

    /// The parameters.
    pub fn params(&self) -> Params {
        Params {
            mb: self.mb,
            iy: self.iy,
            kb: self.kb.clone(),
            cb: self.cb.clone(),
            kw: self.kw.clone(),
            mw: self.mw.clone(),
            nonlinear: Default::default(),
        }
    }

    /// As TOML (floats written to round-trip exactly).
    pub fn to_toml(&self) -> String {
        format!(
            "# The vehicle of this FMU, SI units (m, kg, kg m^2, N/m, N s/m, s), written by halfcar.\n{}",
            toml::to_string(self).expect("plain numbers and strings serialise")
        )
    }

    /// Reads the TOML of [`Vehicle::to_toml`]; `path` is for messages.
    pub fn parse(text: &str, path: &str) -> Result<Self, FmiError> {
        let v: Vehicle = toml::from_str(text).map_err(|e| FmiError::Resources {
            path: path.to_string(),
            message: e.message().to_string(),
        })?;
        halfcar_core::check::positive("dt", v.dt, "s").map_err(|e| FmiError::Resources {
            path: path.to_string(),
            message: e.to_string(),
        })?;
        Ok(v)
    }

    /// Reads `dir/vehicle.toml`.
    pub fn read(dir: &Path) -> Result<Self, FmiError> {
        let path = dir.join(VEHICLE_FILE);
        let shown = path.display().to_string();
        let text = std::fs::read_to_string(&path).map_err(|e| FmiError::Resources {
            path: shown.clone(),
            message: format!("cannot read: {e}"),
        })?;
        Self::parse(&text, &shown)
    }
}

/// A GUID-shaped FNV-1a hash (two 64-bit lanes) of `text`: stable across builds and platforms.
fn guid(text: &str) -> String {
    let mut h = [0xcbf2_9ce4_8422_2325_u64, 0x6c62_272e_07bb_0142_u64];
    for (lane, h) in h.iter_mut().enumerate() {
        for b in text.bytes().chain([lane as u8]) {
            *h ^= u64::from(b);
            *h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    let hex = format!("{:016x}{:016x}", h[0], h[1]);
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

/// What an instance starts from: its model, Co-Simulation substep and the GUID it accepts.
#[derive(Clone, Debug)]
pub struct Setup<M> {
    /// The model, with the FMU's parameters.
    pub model: M,
    /// Largest Co-Simulation substep, s.
    pub dt: f64,
    /// The GUID the importer must pass, if the resources name one.
    pub guid: Option<String>,
}

/// How an exported library builds its model at `fmi2Instantiate` from the FMU's `resources/`
/// folder (none if the importer gave no resource location).
pub type Loader<M> = fn(Option<&Path>) -> Result<Setup<M>, FmiError>;

/// The [`Loader`] of the runtime model: the layout and parameters of `resources/vehicle.toml`,
/// which must be there.
///
/// ```
/// let dir = std::env::temp_dir().join(format!("halfcar-fmi-doc-{}", std::process::id()));
/// std::fs::create_dir_all(&dir).unwrap();
/// let car = halfcar_core::RuntimeModel::paper(&[2.0, 0.0, -2.0]).unwrap();
/// let v = halfcar_fmi::resources::Vehicle::new("6x6", &car, 5e-4);
/// std::fs::write(dir.join("vehicle.toml"), v.to_toml()).unwrap();
/// let setup = halfcar_fmi::resources::load_runtime(Some(&dir)).unwrap();
/// assert_eq!((setup.model, setup.dt), (car, 5e-4));
/// assert!(halfcar_fmi::resources::load_runtime(None).is_err());
/// ```
pub fn load_runtime(dir: Option<&Path>) -> Result<Setup<RuntimeModel>, FmiError> {
    let dir = dir.ok_or_else(|| FmiError::Resources {
        path: "(none)".into(),
        message: "the runtime FMU needs its resources folder: fmuResourceLocation was null".into(),
    })?;
    let v = Vehicle::read(dir)?;
    let model =
        RuntimeModel::new(v.axles.clone(), v.params()).map_err(|e| FmiError::Resources {
            path: dir.join(VEHICLE_FILE).display().to_string(),
            message: e.to_string(),
        })?;
    Ok(Setup {
        model,
        dt: v.dt,
        guid: Some(v.guid),
    })
}

/// The [`Loader`] body for a model whose layout is compiled in (a `halfcar!` type): `model` as
/// given, with the parameters and substep of `resources/vehicle.toml` if the FMU has one (its
/// axles must then be the model's).
///
/// ```
/// let car = halfcar_core::Paper4x4::paper();
/// let setup = halfcar_fmi::resources::load_fixed(car.clone(), None).unwrap();
/// assert_eq!((setup.model, setup.dt, setup.guid), (car, 1e-3, None));
/// ```
pub fn load_fixed<M: Model>(mut model: M, dir: Option<&Path>) -> Result<Setup<M>, FmiError> {
    let Some(dir) = dir.filter(|d| d.join(VEHICLE_FILE).exists()) else {
        return Ok(Setup {
            model,
            dt: DEFAULT_DT,
            guid: None,
        });
    };
    let v = Vehicle::read(dir)?;
    let path = || dir.join(VEHICLE_FILE).display().to_string();
    if v.axles != model.positions() {
        return Err(FmiError::Resources {
            path: path(),
            message: format!(
                "axles {:?}: this library is compiled for axles {:?}",
                v.axles,
                model.positions()
            ),
        });
    }
    model
        .set_params(&v.params())
        .map_err(|e| FmiError::Resources {
            path: path(),
            message: e.to_string(),
        })?;
    Ok(Setup {
        model,
        dt: v.dt,
        guid: Some(v.guid),
    })
}

/// The folder an FMI resource location (a `file:` URI) names: `file:///a/b`, `file:/a/b` or
/// `file://localhost/a/b`, with `%XX` escapes decoded. `None` for anything else.
///
/// ```
/// use std::path::PathBuf;
/// use halfcar_fmi::resources::folder_of_uri;
/// assert_eq!(folder_of_uri("file:///tmp/my%20fmu/resources"), Some(PathBuf::from("/tmp/my fmu/resources")));
/// assert_eq!(folder_of_uri("file:/tmp/r/"), Some(PathBuf::from("/tmp/r/")));
/// assert_eq!(folder_of_uri("http://example.com/r"), None);
/// ```
pub fn folder_of_uri(uri: &str) -> Option<PathBuf> {
    let rest = uri.strip_prefix("file:")?;
    let path = if let Some(authority) = rest.strip_prefix("//") {
        // `file://host/path`: only the local host (empty or `localhost`) is a folder here.
        let slash = authority.find('/')?;
        let (host, path) = authority.split_at(slash);
        if !(host.is_empty() || host == "localhost") {
            return None;
        }
        path
    } else {
        rest
    };
    let bytes = path.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' && i + 2 < bytes.len() {
            let hex = std::str::from_utf8(&bytes[i + 1..i + 3]).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    use std::os::unix::ffi::OsStringExt;
    Some(PathBuf::from(std::ffi::OsString::from_vec(out)))
}
