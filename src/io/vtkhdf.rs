//! Particle time series in VTK's HDF5 layout, VTKHDF (built only with the `hdf5` cargo feature).
//!
//! One file holds every Part of a run: ParaView (5.12 or newer, VTK ≥ 9.3) opens a `.vtkhdf` file as a
//! single time-dependent data set, with the Part times on its time axis. The layout follows VTKHDF 2.0,
//! `Type = "UnstructuredGrid"` with `Steps` (VTK's `vtkhdf_specifications.md`, "Unstructured grid" and
//! "Temporal Data"):
//! ```text
//! /VTKHDF                      attrs Version = [2, 0] (int64), Type = "UnstructuredGrid" (fixed ASCII)
//!   NumberOfPoints [S]         int64, one entry per step (one partition per step)
//!   NumberOfCells [S]          int64, = NumberOfPoints
//!   NumberOfConnectivityIds [S] int64, = NumberOfPoints
//!   Points [N, 3]              float64, all steps one after the other (N = sum of NumberOfPoints)
//!   Types [N]                  uint8, 1 = VTK_VERTEX: one vertex cell per particle
//!   Connectivity [N]           int64, point ids local to their step: 0..n-1
//!   Offsets [N + S]            int64, per step 0..=n (a partition has n + 1 offsets)
//!   PointData/<Name> [N] or [N, 3]  the PartVTK arrays (Idp uint32, Vel float32×3, Rhop float32, ...)
//!   Steps                      attr NSteps (int64)
//!     Values [S]               float64, the Part times [s]
//!     PartOffsets [S]          int64, = step index
//!     NumberOfParts [S]        int64, = 1
//!     PointOffsets [S], CellOffsets [S], ConnectivityIdOffsets [S]   int64, first row of the step
//!     PointDataOffsets/<Name> [S]   int64, = PointOffsets
//! ```
//! Why these choices:
//! - one vertex cell per particle, as in the `.vtk`/`.vtp` output, so that cell-based filters (Threshold,
//!   Extract Selection) keep or drop single particles;
//! - `Points` in double precision because Part files may store `Posd`; a float position widens exactly;
//! - the particle count changes from Part to Part (particles leave the domain), so every step carries its
//!   own geometry: the datasets are chunked and grow at each [`VtkHdfWriter::append`];
//! - the file is written as `<path>.tmp` and renamed by [`VtkHdfWriter::finish`], so a reader never sees a
//!   half-written file and a failed run leaves any previous `<path>` untouched.

use std::mem::{discriminant, Discriminant};
use std::path::{Path, PathBuf};

use hdf5::types::FixedAscii;
use hdf5::{Dataset, File, Group, H5Type};
use ndarray::ArrayView2;
use thiserror::Error;

use super::vtk::{VtkArray, VtkData};

/// VTKHDF version written: 2.0 is the first with temporal data; nothing newer is used.
pub const VERSION: [i64; 2] = [2, 0];
/// VTK cell type of a single point.
const VTK_VERTEX: u8 = 1;
/// Chunk rows of per-particle datasets (16384 × 3 doubles = 384 KiB, within HDF5's 1 MiB chunk cache).
const CHUNK_ROWS: usize = 16384;
/// Chunk rows of per-step datasets.
const CHUNK_STEPS: usize = 256;

#[derive(Debug, Error)]
pub enum VtkHdfError {
    // The cause is in the message and not a #[source]: `{:#}` would print it twice.
    #[error("{file}: {err}")]
    Hdf5 {
        file: String,
        err: hdf5::Error,
    },
    #[error("{file}: {err}")]
    Io {
        file: String,
        err: std::io::Error,
    },
    #[error("{file}: {msg}")]
    Layout { file: String, msg: String },
}

/// The datasets of the file, dropped (closing their HDF5 handles) before the file is closed.
struct Handles {
    steps: Group,
    point_data: Group,
    point_data_offsets: Group,
    number_of_points: Dataset,
    number_of_cells: Dataset,
    number_of_connectivity_ids: Dataset,
    points: Dataset,
    types: Dataset,
    connectivity: Dataset,
    offsets: Dataset,
    values: Dataset,
    part_offsets: Dataset,
    number_of_parts: Dataset,
    point_offsets: Dataset,
    cell_offsets: Dataset,
    connectivity_id_offsets: Dataset,
    /// Per array: name, element kind (checked against later steps), data and offset datasets.
    arrays: Vec<(String, Discriminant<VtkData>, Dataset, Dataset)>,
}

/// Writes the Parts of a run, one [`append`](Self::append) per Part, into one VTKHDF file.
pub struct VtkHdfWriter {
    path: PathBuf,
    tmp: PathBuf,
    file: Option<File>,
    h: Option<Handles>,
    nsteps: usize,
    /// Rows of `Points` so far (all steps).
    npoints: usize,
}

impl VtkHdfWriter {
    /// Starts `<path>.tmp`; nothing appears at `path` before [`finish`](Self::finish).
    pub fn create(path: impl AsRef<Path>) -> Result<Self, VtkHdfError> {
        let path = path.as_ref().to_path_buf();
        let tmp = super::tmp_sibling(&path);
        let file = File::create(&tmp).map_err(|e| err(&path, e))?;
        let h = layout(&file).map_err(|e| {
            let _ = std::fs::remove_file(&tmp);
            err(&path, e)
        })?;
        Ok(VtkHdfWriter {
            path,
            tmp,
            file: Some(file),
            h: Some(h),
            nsteps: 0,
            npoints: 0,
        })
    }

    /// Adds one time step: `points` and per-point `arrays` (the same names and types at every step).
    pub fn append(
        &mut self,
        time: f64,
        points: &[[f64; 3]],
        arrays: &[VtkArray],
    ) -> Result<(), VtkHdfError> {
        let n = points.len();
        for a in arrays {
            if a.data.len() != n {
                return Err(self.layout_err(format!(
                    "array {:?} has {} tuples but there are {n} points",
                    a.name,
                    a.data.len()
                )));
            }
            if a.name.is_empty() || a.name.contains(['/', '.']) {
                // HDF5 paths cannot hold these (VTKHDF spec, "Limitations").
                return Err(self.layout_err(format!("array name {:?} is not allowed", a.name)));
            }
        }
        if self.nsteps == 0 {
            self.create_arrays(arrays)?;
        } else {
            self.check_same_arrays(arrays)?;
        }
        let (step, first) = (self.nsteps, self.npoints);
        let h = self.h.as_ref().expect("open until finish");
        let r = (|| -> hdf5::Result<()> {
            let count = [n as i64];
            let start = [first as i64];
            append1(&h.number_of_points, &count)?;
            append1(&h.number_of_cells, &count)?;
            append1(&h.number_of_connectivity_ids, &count)?;
            append2(&h.points, points.as_flattened(), 3)?;
            append1(&h.types, &vec![VTK_VERTEX; n])?;
            let ids: Vec<i64> = (0..n as i64).collect();
            append1(&h.connectivity, &ids)?;
            let offs: Vec<i64> = (0..=n as i64).collect();
            append1(&h.offsets, &offs)?;
            append1(&h.values, &[time])?;
            append1(&h.part_offsets, &[step as i64])?;
            append1(&h.number_of_parts, &[1i64])?;
            append1(&h.point_offsets, &start)?;
            append1(&h.cell_offsets, &start)?;
            append1(&h.connectivity_id_offsets, &start)?;
            for (a, (_, _, data, offs)) in arrays.iter().zip(&h.arrays) {
                append_data(data, &a.data)?;
                append1(offs, &start)?;
            }
            Ok(())
        })();
        r.map_err(|e| err(&self.path, e))?;
        self.nsteps += 1;
        self.npoints += n;
        Ok(())
    }

    /// Writes the step count, closes the file and renames it to its final path.
    pub fn finish(mut self) -> Result<PathBuf, VtkHdfError> {
        let h = self.h.take().expect("open until finish");
        h.steps
            .new_attr::<i64>()
            .create("NSteps")
            .and_then(|a| a.write_scalar(&(self.nsteps as i64)))
            .map_err(|e| err(&self.path, e))?;
        drop(h);
        let file = self.file.take().expect("open until finish");
        file.close().map_err(|e| err(&self.path, e))?;
        std::fs::rename(&self.tmp, &self.path).map_err(|err| VtkHdfError::Io {
            file: self.path.display().to_string(),
            err,
        })?;
        Ok(self.path.clone())
    }

    fn create_arrays(&mut self, arrays: &[VtkArray]) -> Result<(), VtkHdfError> {
        let h = self.h.as_mut().expect("open until finish");
        let r = (|| -> hdf5::Result<()> {
            for a in arrays {
                let data = match &a.data {
                    VtkData::I8(_) => rows::<i8>(&h.point_data, &a.name, 1, CHUNK_ROWS)?,
                    VtkData::U8(_) => rows::<u8>(&h.point_data, &a.name, 1, CHUNK_ROWS)?,
                    VtkData::I16(_) => rows::<i16>(&h.point_data, &a.name, 1, CHUNK_ROWS)?,
                    VtkData::U16(_) => rows::<u16>(&h.point_data, &a.name, 1, CHUNK_ROWS)?,
                    VtkData::I32(_) => rows::<i32>(&h.point_data, &a.name, 1, CHUNK_ROWS)?,
                    VtkData::U32(_) => rows::<u32>(&h.point_data, &a.name, 1, CHUNK_ROWS)?,
                    VtkData::F32(_) => rows::<f32>(&h.point_data, &a.name, 1, CHUNK_ROWS)?,
                    VtkData::F64(_) => rows::<f64>(&h.point_data, &a.name, 1, CHUNK_ROWS)?,
                    VtkData::F32x3(_) => rows::<f32>(&h.point_data, &a.name, 3, CHUNK_ROWS)?,
                };
                let offs = rows::<i64>(&h.point_data_offsets, &a.name, 1, CHUNK_STEPS)?;
                h.arrays
                    .push((a.name.clone(), discriminant(&a.data), data, offs));
            }
            Ok(())
        })();
        r.map_err(|e| err(&self.path, e))
    }

    fn check_same_arrays(&self, arrays: &[VtkArray]) -> Result<(), VtkHdfError> {
        let h = self.h.as_ref().expect("open until finish");
        let same = arrays.len() == h.arrays.len()
            && arrays
                .iter()
                .zip(&h.arrays)
                .all(|(a, (name, kind, _, _))| &a.name == name && discriminant(&a.data) == *kind);
        if same {
            Ok(())
        } else {
            Err(self.layout_err(
                "every step must have the arrays of the first step (same names and types)".into(),
            ))
        }
    }

    fn layout_err(&self, msg: String) -> VtkHdfError {
        VtkHdfError::Layout {
            file: self.path.display().to_string(),
            msg,
        }
    }
}

impl Drop for VtkHdfWriter {
    /// A writer dropped before `finish` (an error in the caller) removes its temporary file.
    fn drop(&mut self) {
        if let Some(file) = self.file.take() {
            self.h = None;
            let _ = file.close();
            let _ = std::fs::remove_file(&self.tmp);
        }
    }
}

fn err(path: &Path, err: hdf5::Error) -> VtkHdfError {
    VtkHdfError::Hdf5 {
        file: path.display().to_string(),
        err,
    }
}

/// The groups, attributes and empty growable datasets of the layout (module doc).
fn layout(file: &File) -> hdf5::Result<Handles> {
    let root = file.create_group("VTKHDF")?;
    root.new_attr::<i64>()
        .shape(2)
        .create("Version")?
        .write(&VERSION)?;
    let kind = FixedAscii::<16>::from_ascii(b"UnstructuredGrid").expect("16 ASCII bytes");
    root.new_attr::<FixedAscii<16>>()
        .create("Type")?
        .write_scalar(&kind)?;
    let steps = root.create_group("Steps")?;
    let per_step = |g: &Group, name: &str| rows::<i64>(g, name, 1, CHUNK_STEPS);
    Ok(Handles {
        number_of_points: per_step(&root, "NumberOfPoints")?,
        number_of_cells: per_step(&root, "NumberOfCells")?,
        number_of_connectivity_ids: per_step(&root, "NumberOfConnectivityIds")?,
        points: rows::<f64>(&root, "Points", 3, CHUNK_ROWS)?,
        types: rows::<u8>(&root, "Types", 1, CHUNK_ROWS)?,
        connectivity: rows::<i64>(&root, "Connectivity", 1, CHUNK_ROWS)?,
        offsets: rows::<i64>(&root, "Offsets", 1, CHUNK_ROWS)?,
        point_data: root.create_group("PointData")?,
        values: rows::<f64>(&steps, "Values", 1, CHUNK_STEPS)?,
        part_offsets: per_step(&steps, "PartOffsets")?,
        number_of_parts: per_step(&steps, "NumberOfParts")?,
        point_offsets: per_step(&steps, "PointOffsets")?,
        cell_offsets: per_step(&steps, "CellOffsets")?,
        connectivity_id_offsets: per_step(&steps, "ConnectivityIdOffsets")?,
        point_data_offsets: steps.create_group("PointDataOffsets")?,
        steps,
        arrays: Vec::new(),
    })
}

/// An empty dataset of `ncomp` columns (1: a 1-D dataset) that grows by rows.
fn rows<T: H5Type>(g: &Group, name: &str, ncomp: usize, chunk: usize) -> hdf5::Result<Dataset> {
    let b = g.new_dataset::<T>();
    if ncomp == 1 {
        b.chunk(chunk).shape(0..).create(name)
    } else {
        b.chunk((chunk, ncomp)).shape((0.., ncomp)).create(name)
    }
}

/// Appends `v` to a 1-D dataset.
fn append1<T: H5Type>(ds: &Dataset, v: &[T]) -> hdf5::Result<()> {
    let old = ds.shape()[0];
    ds.resize(old + v.len())?;
    ds.write_slice(v, old..old + v.len())
}

/// Appends `flat` (rows of `ncomp` values) to a 2-D dataset.
fn append2<T: H5Type>(ds: &Dataset, flat: &[T], ncomp: usize) -> hdf5::Result<()> {
    let old = ds.shape()[0];
    let n = flat.len() / ncomp;
    ds.resize((old + n, ncomp))?;
    let view = ArrayView2::from_shape((n, ncomp), flat).expect("length is n * ncomp");
    ds.write_slice(view, (old..old + n, ..))
}

fn append_data(ds: &Dataset, d: &VtkData) -> hdf5::Result<()> {
    match d {
        VtkData::I8(v) => append1(ds, v),
        VtkData::U8(v) => append1(ds, v),
        VtkData::I16(v) => append1(ds, v),
        VtkData::U16(v) => append1(ds, v),
        VtkData::I32(v) => append1(ds, v),
        VtkData::U32(v) => append1(ds, v),
        VtkData::F32(v) => append1(ds, v),
        VtkData::F64(v) => append1(ds, v),
        VtkData::F32x3(v) => append2(ds, v.as_flattened(), 3),
    }
}

/// Reading a file back with the independent readers of `tools/vtkhdf_dump.py`: h5py (every group,
/// attribute and dataset) and VTK's own `vtkHDFReader` (what ParaView shows at each time step).
#[cfg(test)]
pub(crate) mod readback {
    use std::collections::BTreeMap;
    use std::path::Path;
    use std::process::Command;

    /// One dataset as h5py read it.
    #[derive(Debug)]
    pub struct Ds {
        pub dtype: String,
        pub shape: Vec<usize>,
        pub values: Vec<String>,
    }

    impl Ds {
        pub fn f64s(&self) -> Vec<f64> {
            self.values
                .iter()
                .map(|v| v.parse().unwrap_or_else(|_| panic!("not a number: {v}")))
                .collect()
        }
        pub fn i64s(&self) -> Vec<i64> {
            self.values
                .iter()
                .map(|v| v.parse().unwrap_or_else(|_| panic!("not an integer: {v}")))
                .collect()
        }
    }

    /// The whole file as h5py read it.
    #[derive(Debug, Default)]
    pub struct H5 {
        pub groups: Vec<String>,
        /// `(object, name)` → `(dtype, values)` of numeric attributes.
        pub attrs: BTreeMap<(String, String), (String, Vec<String>)>,
        /// `(object, name)` → `[fixed|variable, pad, cset, value]` of string attributes.
        pub strings: BTreeMap<(String, String), [String; 4]>,
        pub datasets: BTreeMap<String, Ds>,
    }

    impl H5 {
        pub fn ds(&self, path: &str) -> &Ds {
            self.datasets
                .get(path)
                .unwrap_or_else(|| panic!("h5py sees no dataset {path}"))
        }
    }

    /// One time step as vtkHDFReader read it.
    #[derive(Debug)]
    pub struct VtkStep {
        pub time: f64,
        pub npoints: usize,
        pub ncells: usize,
        pub cell_types: Vec<u8>,
        pub points: Vec<f64>,
        /// name → (components, numpy dtype, values).
        pub arrays: BTreeMap<String, (usize, String, Vec<f64>)>,
    }

    fn run(args: &[&str]) -> String {
        let script = concat!(env!("CARGO_MANIFEST_DIR"), "/tools/vtkhdf_dump.py");
        // Tests run in parallel threads: a child spawned by one test inherits the descriptor of a
        // file another test is writing, and with it HDF5's flock, so h5py's own lock on an unrelated
        // file can fail with EAGAIN (seen: 1 run in ~10). The reader needs no lock.
        let out = Command::new("python3")
            .env("HDF5_USE_FILE_LOCKING", "FALSE")
            .arg(script)
            .args(args)
            .output()
            .unwrap_or_else(|e| panic!("cannot run python3 (needed to read HDF5 back): {e}"));
        assert!(
            out.status.success(),
            "python3 {script} {args:?} failed (the hdf5 tests need h5py and vtk: \
             python3 -m pip install h5py vtk):\n{}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8(out.stdout).expect("utf-8 dump")
    }

    fn words(s: &str) -> Vec<String> {
        s.split(' ')
            .filter(|w| !w.is_empty())
            .map(String::from)
            .collect()
    }

    fn nums(s: &str) -> Vec<f64> {
        words(s)
            .iter()
            .map(|w| w.parse().expect("number"))
            .collect()
    }

    pub fn h5py(path: &Path) -> H5 {
        let mut h = H5::default();
        for line in run(&[path.to_str().expect("utf-8 path")]).lines() {
            let f: Vec<&str> = line.split('\t').collect();
            let own = |i: usize| f[i].to_string();
            match f[0] {
                "G" => h.groups.push(own(1)),
                "A" => {
                    h.attrs.insert((own(1), own(2)), (own(3), words(f[5])));
                }
                "S" => {
                    h.strings
                        .insert((own(1), own(2)), [own(3), own(4), own(5), own(6)]);
                }
                "D" => {
                    let shape = words(&f[3].replace(',', " "))
                        .iter()
                        .map(|d| d.parse().expect("dimension"))
                        .collect();
                    h.datasets.insert(
                        own(1),
                        Ds {
                            dtype: own(2),
                            shape,
                            values: words(f[4]),
                        },
                    );
                }
                other => panic!("unexpected dump line kind {other:?}: {line}"),
            }
        }
        h
    }

    pub fn vtk(path: &Path) -> Vec<VtkStep> {
        let mut steps: Vec<VtkStep> = Vec::new();
        for line in run(&["--vtk", path.to_str().expect("utf-8 path")]).lines() {
            let f: Vec<&str> = line.split('\t').collect();
            match f[0] {
                "V" => steps.push(VtkStep {
                    time: f[2].parse().expect("time"),
                    npoints: f[3].parse().expect("npoints"),
                    ncells: f[4].parse().expect("ncells"),
                    cell_types: words(f[5])
                        .iter()
                        .map(|w| w.parse().expect("type"))
                        .collect(),
                    points: Vec::new(),
                    arrays: BTreeMap::new(),
                }),
                "VP" => steps.last_mut().expect("V first").points = nums(f[2]),
                "VA" => {
                    let ncomp = f[3].parse().expect("ncomp");
                    steps
                        .last_mut()
                        .expect("V first")
                        .arrays
                        .insert(f[2].to_string(), (ncomp, f[4].to_string(), nums(f[5])));
                }
                other => panic!("unexpected dump line kind {other:?}: {line}"),
            }
        }
        steps
    }
}

#[cfg(test)]
mod tests {
    use super::readback::{h5py, vtk};
    use super::*;
    use crate::io::testutil::scratch_dir;

    /// `(time, points, arrays)` of a step. Positions are not float32-representable (1/3, 0.1), to show
    /// they are kept in double precision.
    type Step = (f64, Vec<[f64; 3]>, Vec<VtkArray>);

    /// Three steps of 5, 0 and 3 particles (a Part can lose all selected particles) with one array of
    /// every element type PartVTK's arrays can have.
    fn steps() -> Vec<Step> {
        [(0.0, 5usize), (0.25, 0), (0.5, 3)]
            .iter()
            .enumerate()
            .map(|(k, &(t, n))| {
                let k = k as f64;
                let pos = (0..n)
                    .map(|i| {
                        let i = i as f64;
                        [i / 3.0 + k, 0.1 * i - k, -i * 1e-3]
                    })
                    .collect();
                let r = |i: usize| (i as f32 + 1.0) * (k as f32 + 1.5);
                let arrays = vec![
                    VtkArray::new(
                        "Idp",
                        VtkData::U32((0..n).map(|i| (7 * i as u32 + 3) % 11).collect()),
                    ),
                    VtkArray::new(
                        "Vel",
                        VtkData::F32x3((0..n).map(|i| [r(i), -r(i) / 7.0, 0.1]).collect()),
                    ),
                    VtkArray::new(
                        "Rhop",
                        VtkData::F32((0..n).map(|i| 1000.0 + r(i) / 3.0).collect()),
                    ),
                    VtkArray::new("Type", VtkData::U8((0..n).map(|i| (i % 4) as u8).collect())),
                    VtkArray::new("Mk", VtkData::U16((0..n).map(|i| 300 + i as u16).collect())),
                    VtkArray::new("I8", VtkData::I8((0..n).map(|i| -(i as i8)).collect())),
                    VtkArray::new(
                        "I16",
                        VtkData::I16((0..n).map(|i| -300 * i as i16).collect()),
                    ),
                    VtkArray::new(
                        "I32",
                        VtkData::I32((0..n).map(|i| -70000 * i as i32).collect()),
                    ),
                    VtkArray::new(
                        "F64",
                        VtkData::F64((0..n).map(|i| i as f64 / 7.0 + k).collect()),
                    ),
                ];
                (t, pos, arrays)
            })
            .collect()
    }

    fn write(path: &Path, steps: &[Step]) {
        let mut w = VtkHdfWriter::create(path).unwrap();
        for (t, p, a) in steps {
            w.append(*t, p, a).unwrap();
        }
        assert_eq!(w.finish().unwrap(), path);
    }

    /// numpy's dtype string, and every value widened to f64 (exact for all these types).
    fn expected(d: &VtkData) -> (&'static str, Vec<f64>) {
        fn f<T: Copy + Into<f64>>(v: &[T]) -> Vec<f64> {
            v.iter().map(|&x| x.into()).collect()
        }
        match d {
            VtkData::I8(v) => ("|i1", f(v)),
            VtkData::U8(v) => ("|u1", f(v)),
            VtkData::I16(v) => ("<i2", f(v)),
            VtkData::U16(v) => ("<u2", f(v)),
            VtkData::I32(v) => ("<i4", f(v)),
            VtkData::U32(v) => ("<u4", f(v)),
            VtkData::F32(v) => ("<f4", f(v)),
            VtkData::F64(v) => ("<f8", v.clone()),
            VtkData::F32x3(v) => ("<f4", f(v.as_flattened())),
        }
    }

    fn prefix(ns: &[usize]) -> Vec<i64> {
        ns.iter()
            .scan(0, |acc, &n| {
                let start = *acc;
                *acc += n as i64;
                Some(start)
            })
            .collect()
    }

    #[test]
    fn h5py_reads_back_every_dataset_and_attribute() {
        let dir = scratch_dir("vtkhdf-h5py");
        let path = dir.join("series.vtkhdf");
        let st = steps();
        write(&path, &st);
        assert!(
            !super::super::tmp_sibling(&path).exists(),
            "temporary file left"
        );

        let h = h5py(&path);
        let ns: Vec<usize> = st.iter().map(|s| s.1.len()).collect();
        let n_all: usize = ns.iter().sum();
        let counts: Vec<i64> = ns.iter().map(|&n| n as i64).collect();
        let starts = prefix(&ns);

        // Root attributes.
        let (dt, v) = &h.attrs[&("/VTKHDF".into(), "Version".into())];
        assert_eq!(
            (dt.as_str(), v.as_slice()),
            ("<i8", ["2".to_string(), "0".into()].as_slice())
        );
        let ty = &h.strings[&("/VTKHDF".into(), "Type".into())];
        assert_eq!(
            ty,
            &["fixed", "nullpad", "ascii", "UnstructuredGrid"].map(String::from)
        );
        let (dt, v) = &h.attrs[&("/VTKHDF/Steps".into(), "NSteps".into())];
        assert_eq!(
            (dt.as_str(), v.clone()),
            ("<i8", vec![st.len().to_string()])
        );

        // Exactly the datasets of the documented layout.
        let names: Vec<&str> = st[0].2.iter().map(|a| a.name.as_str()).collect();
        let mut want: Vec<String> = [
            "NumberOfPoints",
            "NumberOfCells",
            "NumberOfConnectivityIds",
            "Points",
            "Types",
            "Connectivity",
            "Offsets",
            "Steps/Values",
            "Steps/PartOffsets",
            "Steps/NumberOfParts",
            "Steps/PointOffsets",
            "Steps/CellOffsets",
            "Steps/ConnectivityIdOffsets",
        ]
        .iter()
        .map(|s| format!("/VTKHDF/{s}"))
        .collect();
        for n in &names {
            want.push(format!("/VTKHDF/PointData/{n}"));
            want.push(format!("/VTKHDF/Steps/PointDataOffsets/{n}"));
        }
        want.sort();
        let got: Vec<String> = h.datasets.keys().cloned().collect();
        assert_eq!(got, want);

        let i64s = |p: &str| {
            let d = h.ds(p);
            assert_eq!(d.dtype, "<i8", "{p}");
            d.i64s()
        };
        for p in ["NumberOfPoints", "NumberOfCells", "NumberOfConnectivityIds"] {
            assert_eq!(i64s(&format!("/VTKHDF/{p}")), counts, "{p}");
        }
        for p in ["PointOffsets", "CellOffsets", "ConnectivityIdOffsets"] {
            assert_eq!(i64s(&format!("/VTKHDF/Steps/{p}")), starts, "{p}");
        }
        let k: Vec<i64> = (0..st.len() as i64).collect();
        assert_eq!(i64s("/VTKHDF/Steps/PartOffsets"), k);
        assert_eq!(i64s("/VTKHDF/Steps/NumberOfParts"), vec![1; st.len()]);
        let times = h.ds("/VTKHDF/Steps/Values");
        assert_eq!(times.dtype, "<f8");
        assert_eq!(times.f64s(), st.iter().map(|s| s.0).collect::<Vec<_>>());

        let pts = h.ds("/VTKHDF/Points");
        assert_eq!(
            (pts.dtype.as_str(), pts.shape.clone()),
            ("<f8", vec![n_all, 3])
        );
        let want_pts: Vec<f64> = st
            .iter()
            .flat_map(|s| s.1.as_flattened().to_vec())
            .collect();
        assert_eq!(pts.f64s(), want_pts);
        let types = h.ds("/VTKHDF/Types");
        assert_eq!(
            (types.dtype.as_str(), types.i64s()),
            ("|u1", vec![1; n_all])
        );
        let conn: Vec<i64> = ns.iter().flat_map(|&n| 0..n as i64).collect();
        assert_eq!(i64s("/VTKHDF/Connectivity"), conn);
        let offs: Vec<i64> = ns.iter().flat_map(|&n| 0..=n as i64).collect();
        assert_eq!(i64s("/VTKHDF/Offsets"), offs);

        for (j, name) in names.iter().enumerate() {
            let d = h.ds(&format!("/VTKHDF/PointData/{name}"));
            let (dtype, _) = expected(&st[0].2[j].data);
            let values: Vec<f64> = st.iter().flat_map(|s| expected(&s.2[j].data).1).collect();
            let ncomp = st[0].2[j].data.ncomp();
            let shape = if ncomp == 1 {
                vec![n_all]
            } else {
                vec![n_all, ncomp]
            };
            assert_eq!((d.dtype.as_str(), &d.shape), (dtype, &shape), "{name}");
            assert_eq!(d.f64s(), values, "{name}");
            assert_eq!(
                i64s(&format!("/VTKHDF/Steps/PointDataOffsets/{name}")),
                starts,
                "{name}"
            );
        }
        println!(
            "h5py read {} datasets, {} steps, {n_all} points of {path:?}",
            h.datasets.len(),
            st.len()
        );
        let _ = std::fs::remove_dir_all(dir);
    }

    #[test]
    fn vtk_reader_sees_every_step() {
        let dir = scratch_dir("vtkhdf-vtk");
        let path = dir.join("series.vtkhdf");
        let st = steps();
        write(&path, &st);
        let seen = vtk(&path);
        assert_eq!(seen.len(), st.len(), "time steps");
        for (k, ((t, pos, arrays), v)) in st.iter().zip(&seen).enumerate() {
            let n = pos.len();
            assert_eq!((v.time, v.npoints, v.ncells), (*t, n, n), "step {k}");
            assert_eq!(
                v.cell_types,
                if n > 0 { vec![1] } else { vec![] },
                "step {k}"
            );
            assert_eq!(v.points, pos.as_flattened(), "step {k}");
            assert_eq!(
                v.arrays.len(),
                arrays.len(),
                "step {k}: {:?}",
                v.arrays.keys()
            );
            for a in arrays {
                let (ncomp, dtype, values) = &v.arrays[&a.name];
                let (want_dtype, want) = expected(&a.data);
                assert_eq!(
                    (*ncomp, dtype.as_str()),
                    (a.data.ncomp(), want_dtype),
                    "{}",
                    a.name
                );
                assert_eq!(values, &want, "step {k} {}", a.name);
            }
        }
        println!("vtkHDFReader read {} steps of {path:?}", seen.len());
        let _ = std::fs::remove_dir_all(dir);
    }

    #[test]
    fn unfinished_writer_leaves_previous_file() {
        let dir = scratch_dir("vtkhdf-drop");
        let path = dir.join("series.vtkhdf");
        std::fs::write(&path, b"previous").unwrap();
        let st = steps();
        let mut w = VtkHdfWriter::create(&path).unwrap();
        w.append(st[0].0, &st[0].1, &st[0].2).unwrap();
        // A later step with other arrays is refused, and the caller drops the writer.
        let e = w.append(st[2].0, &st[2].1, &st[2].2[..2]).unwrap_err();
        assert!(e.to_string().contains("arrays of the first step"), "{e}");
        let short = vec![VtkArray::new("Rhop", VtkData::F32(vec![1.0]))];
        assert!(
            w.append(1.0, &st[0].1, &short).is_err(),
            "length mismatch accepted"
        );
        drop(w);
        assert_eq!(std::fs::read(&path).unwrap(), b"previous");
        assert!(
            !super::super::tmp_sibling(&path).exists(),
            "temporary file left"
        );
        let _ = std::fs::remove_dir_all(dir);
    }
}
