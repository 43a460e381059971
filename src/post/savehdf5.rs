//! `-savehdf5 FILE`: every selected Part in one VTKHDF file ([`crate::io::vtkhdf`]).
//!
//! The option exists in every build so that scripts and `--help` are the same; only a build with the
//! `hdf5` cargo feature (which links libhdf5) can write the file. Without it [`Series::create`] fails with
//! [`NO_FEATURE`] before any Part is read, and `Series` has no values, so nothing else can be reached.

use std::path::{Path, PathBuf};

use anyhow::Result;

use crate::io::vtk::VtkArray;

/// The error of `-savehdf5` in a build without the feature.
pub const NO_FEATURE: &str =
    "rsph was built without the hdf5 feature (cargo build --features hdf5)";

/// An open time series file (`<FILE>.tmp` until [`Series::finish`]).
#[cfg(feature = "hdf5")]
pub struct Series(crate::io::vtkhdf::VtkHdfWriter);

/// Cannot exist: without the `hdf5` feature [`Series::create`] always fails.
#[cfg(not(feature = "hdf5"))]
pub enum Series {}

#[cfg(feature = "hdf5")]
impl Series {
    pub fn create(path: &Path) -> Result<Series> {
        super::make_parent(path)?;
        Ok(Series(crate::io::vtkhdf::VtkHdfWriter::create(path)?))
    }

    /// One Part: its time, the selected positions and the PartVTK arrays.
    pub fn append(&mut self, time: f64, pos: &[[f64; 3]], arrays: &[VtkArray]) -> Result<()> {
        Ok(self.0.append(time, pos, arrays)?)
    }

    pub fn finish(self) -> Result<PathBuf> {
        Ok(self.0.finish()?)
    }
}

#[cfg(not(feature = "hdf5"))]
impl Series {
    pub fn create(_path: &Path) -> Result<Series> {
        anyhow::bail!(NO_FEATURE)
    }

    pub fn append(&mut self, _time: f64, _pos: &[[f64; 3]], _arrays: &[VtkArray]) -> Result<()> {
        match *self {}
    }

    pub fn finish(self) -> Result<PathBuf> {
        match self {}
    }
}

#[cfg(all(test, not(feature = "hdf5")))]
mod tests {
    /// Without the feature the option is known to the CLI and fails first, with the message that says how
    /// to get it (the data folder here does not even exist).
    #[test]
    fn savehdf5_without_feature_says_how_to_build() {
        let args = [
            "rsph",
            "partvtk",
            "-dirin",
            "/nonexistent/data",
            "-savehdf5",
            "/nonexistent/x.vtkhdf",
        ];
        let e = crate::cli::main_with(args.iter().map(|s| s.to_string()).collect()).unwrap_err();
        assert_eq!(e.to_string(), super::NO_FEATURE);
        assert!(!std::path::Path::new("/nonexistent").exists());
    }
}

/// `rsph partvtk -savehdf5` on a real DualSPHysics run, read back by h5py and by VTK's vtkHDFReader, against
/// the per-Part `.vtk` files of the same command and the real PartVTK's files.
#[cfg(all(test, feature = "hdf5"))]
mod tests {
    use std::path::Path;

    use vtkio::model::{Attribute, DataSet, IOBuffer, Piece};

    use crate::io::partdata::PartData;
    use crate::io::testutil::{files_in, runs_dir, scratch_dir};
    use crate::io::vtkhdf::readback::{h5py, vtk};

    /// `(name, ncomp, values as f64)` of a point array.
    type Array = (String, usize, Vec<f64>);

    /// Points and arrays of a legacy `.vtk` file, read by vtkio.
    fn import(path: &Path) -> (Vec<f32>, Vec<Array>) {
        let v = vtkio::Vtk::import(path).unwrap_or_else(|e| panic!("{}: {e:?}", path.display()));
        let DataSet::PolyData { pieces, .. } = v.data else {
            panic!("not POLYDATA")
        };
        let Some(Piece::Inline(p)) = pieces.into_iter().next() else {
            panic!("no inline piece")
        };
        let f64s = |b: IOBuffer| -> Vec<f64> {
            match b {
                IOBuffer::F32(v) => v.into_iter().map(f64::from).collect(),
                IOBuffer::U32(v) => v.into_iter().map(f64::from).collect(),
                IOBuffer::U16(v) => v.into_iter().map(f64::from).collect(),
                IOBuffer::U8(v) => v.into_iter().map(f64::from).collect(),
                other => panic!("unexpected buffer {other:?}"),
            }
        };
        let mut arrays = Vec::new();
        for a in p.data.point {
            match a {
                Attribute::DataArray(d) => {
                    arrays.push((d.name.clone(), d.num_comp(), f64s(d.data)))
                }
                Attribute::Field { data_array, .. } => {
                    for f in data_array {
                        arrays.push((f.name.clone(), f.num_comp(), f64s(f.data)))
                    }
                }
            }
        }
        (p.points.into_vec::<f32>().expect("float points"), arrays)
    }

    #[test]
    fn savehdf5_real_run_matches_vtk_files() {
        let Some(runs) = runs_dir() else { return };
        let run = runs.join("dambreak2d_val_dp001");
        let data = run.join("run/data");
        let out = scratch_dir("savehdf5");
        let h5 = out.join("fluid.vtkhdf");
        let base = out.join("PartFluid");
        // PartVTK's command line of the reference files (PROVENANCE.md), plus -savehdf5.
        let args = [
            "rsph",
            "partvtk",
            "-dirdata",
            data.to_str().unwrap(),
            "-savevtk",
            base.to_str().unwrap(),
            "-savehdf5",
            h5.to_str().unwrap(),
            "-onlytype:-all,+fluid",
            "-vars:+vel,+rhop,+press",
        ];
        assert_eq!(
            crate::cli::main_with(args.iter().map(|s| s.to_string()).collect()).unwrap(),
            0
        );

        let parts = files_in(&data, |n| n.starts_with("Part_") && n.ends_with(".bi4"));
        let vtks = files_in(&out, |n| n.ends_with(".vtk"));
        assert!(
            parts.len() >= 2 && vtks.len() == parts.len(),
            "{parts:?} {vtks:?}"
        );
        let h = h5py(&h5);
        let counts = h.ds("/VTKHDF/NumberOfPoints").i64s();
        let starts = h.ds("/VTKHDF/Steps/PointOffsets").i64s();
        let times = h.ds("/VTKHDF/Steps/Values").f64s();
        let points = h.ds("/VTKHDF/Points").f64s();
        assert_eq!((counts.len(), times.len()), (parts.len(), parts.len()));
        let seen = vtk(&h5);
        assert_eq!(seen.len(), parts.len(), "vtkHDFReader steps");
        let mut compared = 0;
        for (k, (part, file)) in parts.iter().zip(&vtks).enumerate() {
            let (n, start) = (counts[k] as usize, starts[k] as usize);
            assert_eq!(times[k], PartData::read(part).unwrap().time, "{part:?}");
            // What the .vtk of this Part holds (float32 positions), and the real PartVTK file where kept.
            let name = file.file_name().unwrap();
            let real = run.join("post/particles").join(name);
            let mut refs = vec![import(file)];
            if real.exists() {
                refs.push(import(&real));
            }
            for (pts, arrays) in &refs {
                assert_eq!(pts.len(), 3 * n, "{name:?}");
                let ours: Vec<f32> = points[3 * start..3 * (start + n)]
                    .iter()
                    .map(|&c| c as f32)
                    .collect();
                assert_eq!(&ours, pts, "{name:?} points");
                let names: Vec<&str> = arrays.iter().map(|a| a.0.as_str()).collect();
                assert_eq!(names, ["Idp", "Vel", "Rhop", "Press", "Type"], "{name:?}");
                for (aname, ncomp, values) in arrays {
                    let d = h.ds(&format!("/VTKHDF/PointData/{aname}"));
                    let all = d.f64s();
                    assert_eq!(
                        &all[ncomp * start..ncomp * (start + n)],
                        values.as_slice(),
                        "{name:?} {aname}"
                    );
                    compared += values.len();
                }
            }
            // ParaView's reader: the same time, count and arrays at this step.
            let v = &seen[k];
            assert_eq!((v.time, v.npoints, v.ncells), (times[k], n, n), "step {k}");
            assert_eq!(v.points, points[3 * start..3 * (start + n)], "step {k}");
            for (aname, ncomp, values) in &refs[0].1 {
                assert_eq!(
                    (&v.arrays[aname].0, &v.arrays[aname].2),
                    (ncomp, values),
                    "step {k} {aname}"
                );
            }
        }
        println!(
            "savehdf5: {} Parts, {} particles, {compared} array values equal to the .vtk files \
             (real PartVTK files included where kept)",
            parts.len(),
            counts.iter().sum::<i64>()
        );
        let _ = std::fs::remove_dir_all(out);
    }
}
