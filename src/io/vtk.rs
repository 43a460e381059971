//! Point-cloud VTK writers: legacy binary POLYDATA exactly as PartVTK writes it (spec §4.3, §4.4 and the
//! "Confirmed against real files" note), and an ASCII XML `.vtp` variant.
//!
//! Legacy layout, checked byte for byte against `PartFluid_0000.vtk` of the dambreak2d reference run:
//! ```text
//! # vtk DataFile Version 3.0\n vtk output\n BINARY\n DATASET POLYDATA\n
//! POINTS <n> float\n <n*3 f32 BE>\n
//! VERTICES <n> <2n>\n <n pairs i32 BE: 1, i>\n
//! POINT_DATA <n>\n
//! SCALARS <first> <type>[ <ncomp>]\n LOOKUP_TABLE default\n <data BE>\n
//! FIELD FieldData <k>\n  then per array: <Name> <ncomp> <n> <type>\n <data BE>\n
//! ```
//! Every binary block is followed by a `\n`. Type names follow the element type (`unsigned_int`,
//! `unsigned_char`, `float`, ...), as PartVTK does; an empty point set ends after `POINTS 0 float`.

use std::fmt::Write as _;
use std::io::Write;
use std::path::Path;

use thiserror::Error;

#[derive(Debug, Error)]
pub enum VtkError {
    // Io errors are in the message and not a #[source]: `{:#}` would print them twice.
    #[error("{file}: {err}")]
    Io {
        file: String,
        err: std::io::Error,
    },
    #[error("{file}: array {name:?} has {len} tuples but there are {n} points")]
    Length {
        file: String,
        name: String,
        len: usize,
        n: usize,
    },
    #[error("{file}: array name {name:?} must be non-empty and free of whitespace")]
    BadName { file: String, name: String },
    #[error("{file}: {n} points exceed the int32 vertex ids of the format")]
    TooMany { file: String, n: usize },
}

/// Per-point data of one array. `F32x3` is a 3-component vector; everything else has one component.
#[derive(Debug, Clone, PartialEq)]
pub enum VtkData {
    I8(Vec<i8>),
    U8(Vec<u8>),
    I16(Vec<i16>),
    U16(Vec<u16>),
    I32(Vec<i32>),
    U32(Vec<u32>),
    F32(Vec<f32>),
    F64(Vec<f64>),
    F32x3(Vec<[f32; 3]>),
}

impl VtkData {
    /// Number of tuples (points covered).
    pub fn len(&self) -> usize {
        match self {
            VtkData::I8(v) => v.len(),
            VtkData::U8(v) => v.len(),
            VtkData::I16(v) => v.len(),
            VtkData::U16(v) => v.len(),
            VtkData::I32(v) => v.len(),
            VtkData::U32(v) => v.len(),
            VtkData::F32(v) => v.len(),
            VtkData::F64(v) => v.len(),
            VtkData::F32x3(v) => v.len(),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    pub fn ncomp(&self) -> usize {
        match self {
            VtkData::F32x3(_) => 3,
            _ => 1,
        }
    }

    /// Legacy VTK type name.
    fn legacy_type(&self) -> &'static str {
        match self {
            VtkData::I8(_) => "char",
            VtkData::U8(_) => "unsigned_char",
            VtkData::I16(_) => "short",
            VtkData::U16(_) => "unsigned_short",
            VtkData::I32(_) => "int",
            VtkData::U32(_) => "unsigned_int",
            VtkData::F32(_) | VtkData::F32x3(_) => "float",
            VtkData::F64(_) => "double",
        }
    }

    /// XML VTK type name.
    fn xml_type(&self) -> &'static str {
        match self {
            VtkData::I8(_) => "Int8",
            VtkData::U8(_) => "UInt8",
            VtkData::I16(_) => "Int16",
            VtkData::U16(_) => "UInt16",
            VtkData::I32(_) => "Int32",
            VtkData::U32(_) => "UInt32",
            VtkData::F32(_) | VtkData::F32x3(_) => "Float32",
            VtkData::F64(_) => "Float64",
        }
    }

    /// Big-endian bytes of all components (legacy BINARY is big-endian on every platform).
    fn write_be(&self, w: &mut dyn Write) -> std::io::Result<()> {
        match self {
            VtkData::I8(v) => be(w, v, i8::to_be_bytes),
            VtkData::U8(v) => w.write_all(v),
            VtkData::I16(v) => be(w, v, i16::to_be_bytes),
            VtkData::U16(v) => be(w, v, u16::to_be_bytes),
            VtkData::I32(v) => be(w, v, i32::to_be_bytes),
            VtkData::U32(v) => be(w, v, u32::to_be_bytes),
            VtkData::F32(v) => be(w, v, f32::to_be_bytes),
            VtkData::F64(v) => be(w, v, f64::to_be_bytes),
            VtkData::F32x3(v) => be(w, v.as_flattened(), f32::to_be_bytes),
        }
    }

    /// Space-separated ASCII values; `{}` prints the shortest text that parses back to the same value.
    fn write_ascii(&self, s: &mut String) {
        fn join<T: std::fmt::Display>(s: &mut String, v: &[T]) {
            for (i, x) in v.iter().enumerate() {
                let _ = write!(s, "{}{x}", if i == 0 { "" } else { " " });
            }
        }
        match self {
            VtkData::I8(v) => join(s, v),
            VtkData::U8(v) => join(s, v),
            VtkData::I16(v) => join(s, v),
            VtkData::U16(v) => join(s, v),
            VtkData::I32(v) => join(s, v),
            VtkData::U32(v) => join(s, v),
            VtkData::F32(v) => join(s, v),
            VtkData::F64(v) => join(s, v),
            VtkData::F32x3(v) => join(s, v.as_flattened()),
        }
    }
}

/// Writes `v` as big-endian bytes, `f` being the type's `to_be_bytes`.
fn be<T: Copy, const N: usize>(
    w: &mut dyn Write,
    v: &[T],
    f: impl Fn(T) -> [u8; N],
) -> std::io::Result<()> {
    let mut buf = Vec::with_capacity(v.len() * N);
    v.iter().for_each(|&x| buf.extend_from_slice(&f(x)));
    w.write_all(&buf)
}

/// A named per-point array. PartVTK names: Idp, Vel, Rhop, Press, Type, Mk (spec §4.4).
#[derive(Debug, Clone, PartialEq)]
pub struct VtkArray {
    pub name: String,
    pub data: VtkData,
}

impl VtkArray {
    pub fn new(name: impl Into<String>, data: VtkData) -> Self {
        VtkArray {
            name: name.into(),
            data,
        }
    }
}

fn check(file: &str, points: &[[f32; 3]], arrays: &[VtkArray]) -> Result<(), VtkError> {
    let n = points.len();
    if n > (i32::MAX / 2) as usize {
        return Err(VtkError::TooMany {
            file: file.into(),
            n,
        });
    }
    check_arrays(file, arrays, n)
}

/// Array names legacy VTK can hold, and `n` values (points or cells) in each.
fn check_arrays(file: &str, arrays: &[VtkArray], n: usize) -> Result<(), VtkError> {
    for a in arrays {
        if a.name.is_empty() || a.name.contains(char::is_whitespace) {
            return Err(VtkError::BadName {
                file: file.into(),
                name: a.name.clone(),
            });
        }
        if a.data.len() != n {
            return Err(VtkError::Length {
                file: file.into(),
                name: a.name.clone(),
                len: a.data.len(),
                n,
            });
        }
    }
    Ok(())
}

/// Writes a legacy binary POLYDATA file with one vertex cell per point (ParaView needs the cells to draw
/// points, spec §4.4). The first array becomes `SCALARS` + `LOOKUP_TABLE default`, the others `FIELD FieldData`
/// entries, as in PartVTK output. Atomic: written to `<path>.tmp`, then renamed.
pub fn write_points(
    path: impl AsRef<Path>,
    points: &[[f32; 3]],
    arrays: &[VtkArray],
) -> Result<(), VtkError> {
    let path = path.as_ref();
    let file = path.display().to_string();
    check(&file, points, arrays)?;
    super::write_atomic(path, |w| write_legacy(w, points, arrays))
        .map_err(|err| VtkError::Io { file, err })
}

fn write_legacy(
    w: &mut dyn Write,
    points: &[[f32; 3]],
    arrays: &[VtkArray],
) -> std::io::Result<()> {
    let n = points.len();
    write!(
        w,
        "# vtk DataFile Version 3.0\nvtk output\nBINARY\nDATASET POLYDATA\nPOINTS {n} float\n"
    )?;
    if n == 0 {
        return Ok(());
    }
    be(w, points.as_flattened(), f32::to_be_bytes)?;
    write!(w, "\nVERTICES {n} {}\n", 2 * n)?;
    // `check` bounded n so that every index fits in i32.
    let cells: Vec<i32> = (0..n as i32).flat_map(|i| [1, i]).collect();
    be(w, &cells, i32::to_be_bytes)?;
    w.write_all(b"\n")?;
    let Some((first, rest)) = arrays.split_first() else {
        return Ok(());
    };
    let ncomp = match first.data.ncomp() {
        1 => String::new(),
        c => format!(" {c}"),
    };
    write!(
        w,
        "POINT_DATA {n}\nSCALARS {} {}{ncomp}\nLOOKUP_TABLE default\n",
        first.name,
        first.data.legacy_type()
    )?;
    first.data.write_be(w)?;
    w.write_all(b"\n")?;
    if rest.is_empty() {
        return Ok(());
    }
    writeln!(w, "FIELD FieldData {}", rest.len())?;
    for a in rest {
        writeln!(
            w,
            "{} {} {n} {}",
            a.name,
            a.data.ncomp(),
            a.data.legacy_type()
        )?;
        a.data.write_be(w)?;
        w.write_all(b"\n")?;
    }
    Ok(())
}

/// Writes a legacy binary POLYDATA surface: `POINTS`, then `LINES` (2-point cells) and `POLYGONS` (cells of
/// 3 or more points), then the `cell_arrays` as `CELL_DATA` (one value per cell, lines first then polygons, the
/// order VTK numbers cells in). Used for GenCase's `shapeout` files. Atomic like [`write_points`].
pub fn write_surface(
    path: impl AsRef<Path>,
    points: &[[f32; 3]],
    lines: &[[u32; 2]],
    polys: &[Vec<u32>],
    cell_arrays: &[VtkArray],
) -> Result<(), VtkError> {
    let path = path.as_ref();
    let file = path.display().to_string();
    let ncells = lines.len() + polys.len();
    let nints = 3 * lines.len() + polys.iter().map(|p| p.len() + 1).sum::<usize>();
    if points.len() > i32::MAX as usize || nints > i32::MAX as usize {
        return Err(VtkError::TooMany { file, n: points.len().max(nints) });
    }
    check_arrays(&file, cell_arrays, ncells)?;
    super::write_atomic(path, |w| {
        write!(w, "# vtk DataFile Version 3.0\nvtk output\nBINARY\nDATASET POLYDATA\nPOINTS {} float\n", points.len())?;
        be(w, points.as_flattened(), f32::to_be_bytes)?;
        w.write_all(b"\n")?;
        if !lines.is_empty() {
            write!(w, "LINES {} {}\n", lines.len(), 3 * lines.len())?;
            let v: Vec<i32> = lines.iter().flat_map(|l| [2, l[0] as i32, l[1] as i32]).collect();
            be(w, &v, i32::to_be_bytes)?;
            w.write_all(b"\n")?;
        }
        if !polys.is_empty() {
            let n: usize = polys.iter().map(|p| p.len() + 1).sum();
            write!(w, "POLYGONS {} {n}\n", polys.len())?;
            let v: Vec<i32> = polys.iter().flat_map(|p| std::iter::once(p.len() as i32).chain(p.iter().map(|&i| i as i32))).collect();
            be(w, &v, i32::to_be_bytes)?;
            w.write_all(b"\n")?;
        }
        if ncells > 0 && !cell_arrays.is_empty() {
            writeln!(w, "CELL_DATA {ncells}")?;
            writeln!(w, "FIELD FieldData {}", cell_arrays.len())?;
            for a in cell_arrays {
                writeln!(w, "{} {} {ncells} {}", a.name, a.data.ncomp(), a.data.legacy_type())?;
                a.data.write_be(w)?;
                w.write_all(b"\n")?;
            }
        }
        Ok(())
    })
    .map_err(|err| VtkError::Io { file, err })
}

/// Writes an XML PolyData `.vtp` file (ASCII DataArrays, one vertex cell per point). Readable by ParaView and
/// by readers that do not handle legacy binary. Atomic like [`write_points`].
pub fn write_vtp(
    path: impl AsRef<Path>,
    points: &[[f32; 3]],
    arrays: &[VtkArray],
) -> Result<(), VtkError> {
    let path = path.as_ref();
    let file = path.display().to_string();
    check(&file, points, arrays)?;
    let xml = vtp_text(points, arrays);
    super::write_atomic(path, |w| w.write_all(xml.as_bytes()))
        .map_err(|err| VtkError::Io { file, err })
}

fn vtp_text(points: &[[f32; 3]], arrays: &[VtkArray]) -> String {
    let n = points.len();
    let mut s = String::with_capacity(64 * n + 1024);
    s.push_str("<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n");
    let _ = writeln!(
        s,
        "  <PolyData>\n    <Piece NumberOfPoints=\"{n}\" NumberOfVerts=\"{n}\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">"
    );
    // Element order required by the schema: PointData, CellData, Points, Verts, Lines, Strips, Polys.
    match arrays.first() {
        Some(a) => {
            let _ = writeln!(s, "      <PointData Scalars=\"{}\">", xml_escape(&a.name));
        }
        None => s.push_str("      <PointData>\n"),
    }
    for a in arrays {
        data_array(
            &mut s,
            a.data.xml_type(),
            Some(&a.name),
            a.data.ncomp(),
            |s| a.data.write_ascii(s),
        );
    }
    s.push_str("      </PointData>\n      <CellData>\n      </CellData>\n      <Points>\n");
    let pts = VtkData::F32x3(points.to_vec());
    data_array(&mut s, "Float32", None, 3, |s| pts.write_ascii(s));
    s.push_str("      </Points>\n      <Verts>\n");
    let conn = VtkData::U32((0..n as u32).collect());
    let offs = VtkData::U32((1..=n as u32).collect());
    data_array(&mut s, "Int32", Some("connectivity"), 1, |s| {
        conn.write_ascii(s)
    });
    data_array(&mut s, "Int32", Some("offsets"), 1, |s| offs.write_ascii(s));
    s.push_str("      </Verts>\n    </Piece>\n  </PolyData>\n</VTKFile>\n");
    s
}

fn data_array(
    s: &mut String,
    ty: &str,
    name: Option<&str>,
    ncomp: usize,
    body: impl FnOnce(&mut String),
) {
    let _ = write!(s, "        <DataArray type=\"{ty}\"");
    if let Some(name) = name {
        let _ = write!(s, " Name=\"{}\"", xml_escape(name));
    }
    if ncomp != 1 {
        let _ = write!(s, " NumberOfComponents=\"{ncomp}\"");
    }
    s.push_str(" format=\"ascii\">\n          ");
    body(s);
    s.push_str("\n        </DataArray>\n");
}

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Text lines of a legacy binary VTK file: walks the header lines and skips each binary block by
/// the size its header line declares, checking a newline follows it. A small reader of the
/// layout, independent of the writers above, for tests comparing files with PartVTK's. `None`
/// for a file that is not legacy binary POLYDATA of that layout.
pub fn legacy_lines(b: &[u8]) -> Option<Vec<String>> {
    let size = |t: &str| match t {
        "unsigned_char" | "char" => 1,
        "short" | "unsigned_short" => 2,
        "double" => 8,
        _ => 4,
    };
    let num = |t: Option<&&str>| t?.parse::<usize>().ok();
    let mut lines = Vec::new();
    let (mut pos, mut n, mut scalar_size) = (0, 0, 0);
    while pos < b.len() {
        let end = pos + b[pos..].iter().position(|&c| c == b'\n')?;
        let line = String::from_utf8(b[pos..end].to_vec()).ok()?;
        pos = end + 1;
        let w: Vec<&str> = line.split(' ').collect();
        let block = match w[0] {
            "POINTS" => {
                n = num(w.get(1))?;
                n * 12
            }
            "VERTICES" => num(w.get(2))? * 4,
            "SCALARS" => {
                scalar_size = size(w.get(2)?) * if w.len() > 3 { num(w.get(3))? } else { 1 };
                0
            }
            "LOOKUP_TABLE" => n * scalar_size,
            _ if w.len() == 4 && w[2] == n.to_string() => num(w.get(1))? * n * size(w[3]),
            _ => 0,
        };
        lines.push(line);
        if block > 0 {
            if b.get(pos + block) != Some(&b'\n') {
                return None;
            }
            pos += block + 1;
        }
    }
    Some(lines)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::testutil::{runs_dir, scratch_dir};
    use vtkio::model::{Attribute, DataSet, IOBuffer, Piece, VertexNumbers};

    /// What an independent reader (vtkio) sees: points, vertex cells as (point list per cell), arrays.
    struct Seen {
        points: Vec<f32>,
        cells: Vec<Vec<u64>>,
        arrays: Vec<(String, usize, IOBuffer)>,
    }

    fn import(path: &Path) -> Seen {
        let vtk = vtkio::Vtk::import(path)
            .unwrap_or_else(|e| panic!("vtkio cannot read {}: {e:?}", path.display()));
        let DataSet::PolyData { pieces, .. } = vtk.data else {
            panic!("not POLYDATA")
        };
        let Some(Piece::Inline(p)) = pieces.into_iter().next() else {
            panic!("no inline piece")
        };
        let cells = match p.verts {
            Some(VertexNumbers::Legacy {
                num_cells,
                vertices,
            }) => {
                let mut cells = Vec::new();
                let mut it = vertices.into_iter();
                while let Some(k) = it.next() {
                    cells.push(it.by_ref().take(k as usize).map(u64::from).collect());
                }
                assert_eq!(cells.len(), num_cells as usize);
                cells
            }
            Some(VertexNumbers::XML {
                connectivity,
                offsets,
            }) => {
                let mut start = 0;
                offsets
                    .iter()
                    .map(|&end| {
                        let c = connectivity[start..end as usize].to_vec();
                        start = end as usize;
                        c
                    })
                    .collect()
            }
            None => Vec::new(),
        };
        let mut arrays = Vec::new();
        for a in p.data.point {
            match a {
                Attribute::DataArray(d) => arrays.push((d.name.clone(), d.num_comp(), d.data)),
                Attribute::Field { data_array, .. } => arrays.extend(
                    data_array
                        .into_iter()
                        .map(|f| (f.name.clone(), f.num_comp(), f.data)),
                ),
            }
        }
        Seen {
            points: p.points.into_vec::<f32>().expect("float points"),
            cells,
            arrays,
        }
    }

    fn sample() -> (Vec<[f32; 3]>, Vec<VtkArray>) {
        let points = vec![[0.0, 0.5, -1.25], [1e-3, 2.0, 3.5], [-7.0, 0.0, 1e6]];
        let arrays = vec![
            VtkArray::new("Idp", VtkData::U32(vec![1001, 7, u32::MAX])),
            VtkArray::new(
                "Vel",
                VtkData::F32x3(vec![[0.1, 0.2, 0.3], [-1.0, 0.0, 1.0], [9.5, -9.5, 0.0]]),
            ),
            VtkArray::new(
                "Rhop",
                VtkData::F32(vec![1000.0, 999.25, 1000.0 + 1.0 / 3.0]),
            ),
            VtkArray::new("Type", VtkData::U8(vec![3, 0, 1])),
        ];
        (points, arrays)
    }

    fn check_seen(seen: &Seen, points: &[[f32; 3]]) {
        assert_eq!(seen.points, points.as_flattened());
        assert_eq!(seen.cells, vec![vec![0], vec![1], vec![2]]);
        let names: Vec<(&str, usize)> = seen
            .arrays
            .iter()
            .map(|(n, c, _)| (n.as_str(), *c))
            .collect();
        assert_eq!(names, [("Idp", 1), ("Vel", 3), ("Rhop", 1), ("Type", 1)]);
        assert_eq!(seen.arrays[0].2, IOBuffer::U32(vec![1001, 7, u32::MAX]));
        assert_eq!(
            seen.arrays[1].2,
            IOBuffer::F32(vec![0.1, 0.2, 0.3, -1.0, 0.0, 1.0, 9.5, -9.5, 0.0])
        );
        assert_eq!(
            seen.arrays[2].2,
            IOBuffer::F32(vec![1000.0, 999.25, 1000.0 + 1.0 / 3.0])
        );
        assert_eq!(seen.arrays[3].2, IOBuffer::U8(vec![3, 0, 1]));
    }

    #[test]
    fn legacy_file_reads_back_with_vtkio() {
        let (points, arrays) = sample();
        let dir = scratch_dir("vtk");
        let f = dir.join("PartFluid_0001.vtk");
        write_points(&f, &points, &arrays).unwrap();
        assert!(!dir.join("PartFluid_0001.vtk.tmp").exists());
        check_seen(&import(&f), &points);
        std::fs::remove_dir_all(dir).ok();
    }

    #[test]
    fn vtp_file_reads_back_with_vtkio() {
        let (points, arrays) = sample();
        let dir = scratch_dir("vtp");
        let f = dir.join("PartFluid_0001.vtp");
        write_vtp(&f, &points, &arrays).unwrap();
        check_seen(&import(&f), &points);
        std::fs::remove_dir_all(dir).ok();
    }


    /// The real PartVTK output, read by vtkio and written again with our writer, is reproduced byte for byte.
    #[test]
    fn rewrites_real_partvtk_file_byte_identical() {
        let Some(runs) = runs_dir() else { return };
        let dir = scratch_dir("vtkreal");
        for rel in [
            "dambreak2d_val_dp001/post/particles/PartFluid_0000.vtk",
            "dambreak3d_dp002/post/particles/PartFluid_0010.vtk",
        ] {
            let real = runs.join(rel);
            let seen = import(&real);
            let points: Vec<[f32; 3]> = seen
                .points
                .chunks_exact(3)
                .map(|c| [c[0], c[1], c[2]])
                .collect();
            let arrays: Vec<VtkArray> = seen
                .arrays
                .into_iter()
                .map(|(name, ncomp, buf)| {
                    let data = match (ncomp, buf) {
                        (1, IOBuffer::U32(v)) => VtkData::U32(v),
                        (1, IOBuffer::F32(v)) => VtkData::F32(v),
                        (1, IOBuffer::U8(v)) => VtkData::U8(v),
                        (3, IOBuffer::F32(v)) => {
                            VtkData::F32x3(v.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect())
                        }
                        (c, b) => panic!("unexpected array {name}: {c} x {b:?}"),
                    };
                    VtkArray::new(name, data)
                })
                .collect();
            let names: Vec<&str> = arrays.iter().map(|a| a.name.as_str()).collect();
            assert_eq!(names, ["Idp", "Vel", "Rhop", "Press", "Type"]);
            let ours = dir.join("ours.vtk");
            write_points(&ours, &points, &arrays).unwrap();
            let (a, b) = (std::fs::read(&real).unwrap(), std::fs::read(&ours).unwrap());
            let n = points.len();
            let expected_lines = [
                "# vtk DataFile Version 3.0".to_string(),
                "vtk output".into(),
                "BINARY".into(),
                "DATASET POLYDATA".into(),
                format!("POINTS {n} float"),
                format!("VERTICES {n} {}", 2 * n),
                format!("POINT_DATA {n}"),
                "SCALARS Idp unsigned_int".into(),
                "LOOKUP_TABLE default".into(),
                "FIELD FieldData 4".into(),
                format!("Vel 3 {n} float"),
                format!("Rhop 1 {n} float"),
                format!("Press 1 {n} float"),
                format!("Type 1 {n} unsigned_char"),
            ];
            assert_eq!(legacy_lines(&a).expect("real file layout"), expected_lines, "{rel}: real header");
            assert_eq!(legacy_lines(&b).expect("our file layout"), expected_lines, "ours");
            assert!(
                a == b,
                "{rel}: bytes differ (len {} vs {})",
                a.len(),
                b.len()
            );
        }
        std::fs::remove_dir_all(dir).ok();
    }

    #[test]
    fn empty_point_set_stops_after_points_line() {
        let dir = scratch_dir("vtkempty");
        let f = dir.join("e.vtk");
        write_points(&f, &[], &[VtkArray::new("Idp", VtkData::U32(vec![]))]).unwrap();
        assert_eq!(
            std::fs::read_to_string(&f).unwrap(),
            "# vtk DataFile Version 3.0\nvtk output\nBINARY\nDATASET POLYDATA\nPOINTS 0 float\n"
        );
        std::fs::remove_dir_all(dir).ok();
    }

    #[test]
    fn first_vector_array_gets_component_count_and_no_field_block_when_alone() {
        let dir = scratch_dir("vtkvec");
        let f = dir.join("v.vtk");
        write_points(
            &f,
            &[[1.0, 2.0, 3.0]],
            &[VtkArray::new("Vel", VtkData::F32x3(vec![[4.0, 5.0, 6.0]]))],
        )
        .unwrap();
        let b = std::fs::read(&f).unwrap();
        // A block cut short is not the layout.
        assert_eq!(legacy_lines(&b[..b.len() - 2]), None);
        assert_eq!(
            legacy_lines(&b).expect("our file layout")[7..],
            [
                "SCALARS Vel float 3".to_string(),
                "LOOKUP_TABLE default".into()
            ]
        );
        let seen = import(&f);
        assert_eq!(
            seen.arrays,
            vec![("Vel".to_string(), 3, IOBuffer::F32(vec![4.0, 5.0, 6.0]))]
        );
        std::fs::remove_dir_all(dir).ok();
    }

    #[test]
    fn rejects_bad_input_without_touching_the_file() {
        let dir = scratch_dir("vtkbad");
        let f = dir.join("bad.vtk");
        let pts = [[0.0f32; 3]; 2];
        let short = [VtkArray::new("Idp", VtkData::U32(vec![1]))];
        assert!(matches!(
            write_points(&f, &pts, &short),
            Err(VtkError::Length { len: 1, n: 2, .. })
        ));
        let spaced = [VtkArray::new("My Var", VtkData::U8(vec![1, 2]))];
        assert!(matches!(
            write_vtp(&f, &pts, &spaced),
            Err(VtkError::BadName { .. })
        ));
        assert!(!f.exists());
        std::fs::remove_dir_all(dir).ok();
    }
}
