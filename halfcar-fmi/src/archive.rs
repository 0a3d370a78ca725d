//! The FMU file: a zip of `modelDescription.xml`, `binaries/linux64/<id>.so` and `resources/`.
//!
//! A minimal zip writer (deflate, no zip64: an FMU here is a few MB), so that writing an FMU
//! adds no crate to the build beyond flate2, which the workspace already builds.

use std::io::{self, Write};

use flate2::Crc;
use flate2::write::DeflateEncoder;
use halfcar_core::Model;

use crate::FmiError;
use crate::description::model_description;
use crate::resources::{VEHICLE_FILE, Vehicle};

/// An FMU to be written: the vehicle and the shared library that runs it.
///
/// ```
/// let car = halfcar_core::RuntimeModel::paper(&[2.38, -2.38]).unwrap();
/// let fmu = halfcar_fmi::Fmu::new("4x4", &car, 1e-3, "halfcar", b"not really a library".to_vec());
/// let mut bytes = Vec::new();
/// fmu.write(&mut bytes).unwrap();
/// assert_eq!(&bytes[..4], b"PK\x03\x04");
/// assert!(fmu.model_description().contains(&fmu.vehicle.guid));
/// ```
#[derive(Clone, Debug)]
pub struct Fmu {
    /// The vehicle (`resources/vehicle.toml`, the parameters' start values).
    pub vehicle: Vehicle,
    /// The model identifier: the library's file name without `.so`, a C identifier.
    pub identifier: String,
    /// The shared library's bytes (`binaries/linux64/<identifier>.so`).
    pub library: Vec<u8>,
}

impl Fmu {
    /// An FMU of `model` named `name`, Co-Simulation substep at most `dt` s, run by `library`
    /// (the bytes of a `.so` that exports the FMI functions for this kind of model).
    pub fn new<M: Model>(
        name: &str,
        model: &M,
        dt: f64,
        identifier: &str,
        library: Vec<u8>,
    ) -> Self {
        Fmu {
            vehicle: Vehicle::new(name, model, dt),
            identifier: identifier.to_string(),
            library,
        }
    }

    /// The `modelDescription.xml`.
    pub fn model_description(&self) -> String {
        model_description(&self.vehicle, &self.identifier)
    }

    /// Writes the zip to `out`.
    pub fn write(&self, out: &mut dyn Write) -> io::Result<()> {
        let mut zip = ZipWriter::new(out);
        zip.file("modelDescription.xml", self.model_description().as_bytes())?;
        zip.file(
            &format!("binaries/linux64/{}.so", self.identifier),
            &self.library,
        )?;
        zip.file(
            &format!("resources/{VEHICLE_FILE}"),
            self.vehicle.to_toml().as_bytes(),
        )?;
        zip.finish()
    }
}

/// Checks that `model` can be an FMU: everything but the tyre envelope can (an FMU's road is
/// its input, one height per wheel up to now, and the envelope of a roller needs the road
/// ahead of each wheel; an importer that has the road can feed its envelope as the input).
///
/// ```
/// let mut car = halfcar_core::RuntimeModel::paper(&[2.38, -2.38]).unwrap();
/// assert!(halfcar_fmi::check_exportable(&car).is_ok());
/// let mut p = halfcar_core::Model::params(&car);
/// p.nonlinear.tyre_radius = Some(vec![0.5; 2]);
/// halfcar_core::Model::set_params(&mut car, &p).unwrap();
/// let e = halfcar_fmi::check_exportable(&car).unwrap_err();
/// assert!(e.to_string().starts_with("tyre_radius: "));
/// ```
pub fn check_exportable<M: Model>(model: &M) -> Result<(), FmiError> {
    if model.params().nonlinear.tyre_radius.is_some() {
        return Err(FmiError::Envelope);
    }
    Ok(())
}

/// Writes zip entries one after another, then the central directory.
struct ZipWriter<'a> {
    out: &'a mut dyn Write,
    offset: u64,
    entries: Vec<Entry>,
}

struct Entry {
    name: String,
    crc: u32,
    compressed: u32,
    size: u32,
    offset: u32,
}

/// 1980-01-01 00:00 in DOS time and date, the earliest a zip can say: a fixed time keeps the
/// same vehicle's FMU byte for byte the same.
const DOS_TIME: u16 = 0;
const DOS_DATE: u16 = (1 << 5) | 1;

fn too_big(what: &str) -> io::Error {
    io::Error::other(format!(
        "{what} is over 4 GiB, more than a zip without zip64 holds"
    ))
}

impl<'a> ZipWriter<'a> {
    fn new(out: &'a mut dyn Write) -> Self {
        ZipWriter {
            out,
            offset: 0,
            entries: Vec::new(),
        }
    }

    fn put(&mut self, bytes: &[u8]) -> io::Result<()> {
        self.out.write_all(bytes)?;
        self.offset += bytes.len() as u64;
        Ok(())
    }

    fn file(&mut self, name: &str, data: &[u8]) -> io::Result<()> {
        let mut crc = Crc::new();
        crc.update(data);
        let mut enc = DeflateEncoder::new(Vec::new(), flate2::Compression::default());
        enc.write_all(data)?;
        let packed = enc.finish()?;
        let entry = Entry {
            name: name.to_string(),
            crc: crc.sum(),
            compressed: u32::try_from(packed.len()).map_err(|_| too_big(name))?,
            size: u32::try_from(data.len()).map_err(|_| too_big(name))?,
            offset: u32::try_from(self.offset).map_err(|_| too_big("the FMU"))?,
        };
        let mut h = Vec::with_capacity(30 + name.len());
        h.extend(0x0403_4b50_u32.to_le_bytes());
        h.extend(20_u16.to_le_bytes()); // version needed: 2.0 (deflate)
        h.extend(0_u16.to_le_bytes()); // flags
        h.extend(8_u16.to_le_bytes()); // method: deflate
        h.extend(DOS_TIME.to_le_bytes());
        h.extend(DOS_DATE.to_le_bytes());
        h.extend(entry.crc.to_le_bytes());
        h.extend(entry.compressed.to_le_bytes());
        h.extend(entry.size.to_le_bytes());
        h.extend((name.len() as u16).to_le_bytes());
        h.extend(0_u16.to_le_bytes()); // extra field length
        h.extend(name.as_bytes());
        self.put(&h)?;
        self.put(&packed)?;
        self.entries.push(entry);
        Ok(())
    }

    fn finish(mut self) -> io::Result<()> {
        let start = u32::try_from(self.offset).map_err(|_| too_big("the FMU"))?;
        let mut dir = Vec::new();
        for e in &self.entries {
            dir.extend(0x0201_4b50_u32.to_le_bytes());
            dir.extend((0x0300_u16 | 20).to_le_bytes()); // made by: Unix, zip 2.0
            dir.extend(20_u16.to_le_bytes());
            dir.extend(0_u16.to_le_bytes());
            dir.extend(8_u16.to_le_bytes());
            dir.extend(DOS_TIME.to_le_bytes());
            dir.extend(DOS_DATE.to_le_bytes());
            dir.extend(e.crc.to_le_bytes());
            dir.extend(e.compressed.to_le_bytes());
            dir.extend(e.size.to_le_bytes());
            dir.extend((e.name.len() as u16).to_le_bytes());
            dir.extend([0; 6]); // extra, comment, disk number
            dir.extend(0_u16.to_le_bytes()); // internal attributes
            // External attributes: a regular file, rw-r--r-- (the library rwxr-xr-x).
            let mode: u32 = if e.name.ends_with(".so") {
                0o100755
            } else {
                0o100644
            };
            dir.extend((mode << 16).to_le_bytes());
            dir.extend(e.offset.to_le_bytes());
            dir.extend(e.name.as_bytes());
        }
        let size = u32::try_from(dir.len()).map_err(|_| too_big("the zip directory"))?;
        let count = self.entries.len() as u16;
        dir.extend(0x0605_4b50_u32.to_le_bytes());
        dir.extend([0; 4]); // this disk, disk with the directory
        dir.extend(count.to_le_bytes());
        dir.extend(count.to_le_bytes());
        dir.extend(size.to_le_bytes());
        dir.extend(start.to_le_bytes());
        dir.extend(0_u16.to_le_bytes()); // comment length
        self.put(&dir)?;
        self.out.flush()
    }
}
