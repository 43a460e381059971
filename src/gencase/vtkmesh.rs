//! Triangle meshes from legacy VTK POLYDATA files (`drawfilevtk`), read with the vtkio crate;
//! polygons are fanned into triangles, triangle strips unrolled.

use std::path::Path;

use glam::DVec3;
use vtkio::model::{DataSet, Piece, VertexNumbers};

use super::stl::Tri;

pub fn read_vtk_mesh(path: &Path) -> Result<Vec<Tri>, String> {
    let polys = read_vtk_polys(path)?;
    Ok(polys.iter().flat_map(|v| (2..v.len()).map(move |k| [v[0], v[k - 1], v[k]])).collect())
}

/// The polygons of a legacy VTK POLYDATA file as written (triangle strips unrolled into
/// their triangles), for drawing and for `shapeout`, which keeps polygons whole.
pub fn read_vtk_polys(path: &Path) -> Result<Vec<Vec<DVec3>>, String> {
    if path.extension().is_some_and(|e| e == "vtk") {
        let bytes = std::fs::read(path).map_err(|e| format!("cannot read VTK file {}: {e}", path.display()))?;
        check_legacy_counts(&bytes).map_err(|e| format!("{}: {e}", path.display()))?;
    }
    let vtk = vtkio::Vtk::import(path).map_err(|e| format!("cannot read VTK file {}: {e}", path.display()))?;
    let DataSet::PolyData { pieces, .. } = vtk.data else {
        return Err(format!("{}: not a POLYDATA file (drawfilevtk needs surface polygons)", path.display()));
    };
    let mut polys = Vec::new();
    for piece in pieces {
        let Piece::Inline(p) = piece else {
            return Err(format!("{}: pieces stored in other files are not supported", path.display()));
        };
        let pts: Vec<f64> = p.points.cast_into::<f64>().ok_or_else(|| format!("{}: points are not numeric", path.display()))?;
        let vert = |i: u32| -> Result<DVec3, String> {
            let i = i as usize * 3;
            pts.get(i..i + 3).map(|v| DVec3::new(v[0], v[1], v[2])).ok_or_else(|| format!("{}: a cell names point {} of {}", path.display(), i / 3, pts.len() / 3))
        };
        for (cells, strips) in [(&p.polys, false), (&p.strips, true)] {
            let Some(cells) = cells else { continue };
            for cell in cell_lists(cells) {
                let v: Vec<DVec3> = cell.iter().map(|&i| vert(i)).collect::<Result<_, _>>()?;
                if strips {
                    for k in 2..v.len() {
                        polys.push(vec![v[k - 2], v[k - 1], v[k]]);
                    }
                } else if v.len() >= 3 {
                    polys.push(v);
                }
            }
        }
    }
    if polys.is_empty() {
        return Err(format!("{}: no polygons", path.display()));
    }
    Ok(polys)
}

/// vtkio sizes its buffers from the counts after each section keyword before it reads any
/// data, so `POINTS 1000000000 float` in a small file would allocate 12 GB. Every value takes at
/// least one byte, ASCII or binary, so no section of a sound legacy file declares more values
/// than the file has bytes; that is checked first. vtkio finds a keyword wherever the previous
/// section's data ends and needs no space before a count (`POLYGONS02 9` parses), so keywords
/// are looked for at every byte (in binary data too: a false match would also need a count
/// above the file size).
fn check_legacy_counts(bytes: &[u8]) -> Result<(), String> {
    const KEYS: &[&str] = &[
        "POINTS", "VERTICES", "LINES", "POLYGONS", "TRIANGLE_STRIPS", "CELLS", "CELL_TYPES", "X_COORDINATES", "Y_COORDINATES", "Z_COORDINATES", "POINT_DATA",
        "CELL_DATA", "SCALARS", "COLOR_SCALARS", "TEXTURE_COORDINATES", "VECTORS", "NORMALS", "TENSORS", "LOOKUP_TABLE", "FIELD", "INFORMATION",
    ];
    /// Data type names, which end a FIELD array's `name components tuples type`.
    const TYPES: &[&str] = &["bit", "char", "unsigned_char", "short", "unsigned_short", "int", "unsigned_int", "long", "unsigned_long", "float", "double", "vtktypeint64", "vtktypeuint64", "vtkidtype"];
    let ws = |c: u8| b" \t\r\n".contains(&c);
    let parse = |d: &[u8]| std::str::from_utf8(d).ok()?.parse::<u128>().ok();
    // After position `j`: a whitespace-separated word, or a number (sign and digits, as vtkio reads one).
    let word = |j: &mut usize| {
        while *j < bytes.len() && ws(bytes[*j]) {
            *j += 1;
        }
        while *j < bytes.len() && !ws(bytes[*j]) {
            *j += 1;
        }
    };
    let num = |j: &mut usize, newlines: bool| {
        while *j < bytes.len() && (bytes[*j] == b' ' || bytes[*j] == b'\t' || (newlines && ws(bytes[*j]))) {
            *j += 1;
        }
        let s = *j;
        if *j < bytes.len() && (bytes[*j] == b'+' || bytes[*j] == b'-') {
            *j += 1;
        }
        while *j < bytes.len() && bytes[*j].is_ascii_digit() {
            *j += 1;
        }
        parse(&bytes[s..*j])
    };
    // The number ending just before position `j` (whitespace skipped), read backwards.
    let num_before = |j: &mut usize| {
        while *j > 0 && ws(bytes[*j - 1]) {
            *j -= 1;
        }
        let e = *j;
        while *j > 0 && bytes[*j - 1].is_ascii_digit() {
            *j -= 1;
        }
        parse(&bytes[*j..e])
    };
    let len = bytes.len() as u128;
    let mut data_n: u128 = 0;
    let mut i = 0;
    while i < bytes.len() {
        if !bytes[i].is_ascii_alphabetic() {
            i += 1;
            continue;
        }
        let here = |k: &str| bytes.len() - i >= k.len() && bytes[i..i + k.len()].eq_ignore_ascii_case(k.as_bytes());
        // Longest match: COLOR_SCALARS, not SCALARS inside it.
        let (values, matched) = if let Some(k) = KEYS.iter().copied().filter(|k| here(k)).max_by_key(|k| k.len()) {
            let mut j = i + k.len();
            let v = match k {
                "POINTS" => num(&mut j, true).map(|n| n.saturating_mul(3)),
                "VERTICES" | "LINES" | "POLYGONS" | "TRIANGLE_STRIPS" | "CELLS" => num(&mut j, true).max(num(&mut j, true)),
                "POINT_DATA" | "CELL_DATA" => {
                    data_n = num(&mut j, true).unwrap_or(0);
                    Some(data_n)
                }
                "SCALARS" => {
                    word(&mut j);
                    word(&mut j);
                    // Optional, so only on the same line.
                    Some(data_n.saturating_mul(num(&mut j, false).unwrap_or(1)))
                }
                "COLOR_SCALARS" | "TEXTURE_COORDINATES" => {
                    word(&mut j);
                    Some(data_n.saturating_mul(num(&mut j, true).unwrap_or(1)))
                }
                "VECTORS" | "NORMALS" => Some(data_n.saturating_mul(3)),
                "TENSORS" => Some(data_n.saturating_mul(9)),
                // On the same line: after SCALARS' `LOOKUP_TABLE name` come the data.
                "LOOKUP_TABLE" | "FIELD" => {
                    word(&mut j);
                    num(&mut j, false).map(|n| n.saturating_mul(4))
                }
                _ => num(&mut j, true),
            };
            (v, k)
        } else if let Some(t) = TYPES.iter().copied().filter(|k| here(k)).max_by_key(|k| k.len()) {
            let mut j = i;
            let tuples = num_before(&mut j);
            (num_before(&mut j).zip(tuples).map(|(a, b)| a.saturating_mul(b)), t)
        } else {
            i += 1;
            continue;
        };
        if let Some(v) = values.filter(|&v| v > len) {
            return Err(format!("{matched} at byte {i} declares {v} values, more than a file of {len} bytes can hold"));
        }
        i += matched.len();
    }
    Ok(())
}

/// The vertex index lists of each cell, from either vtkio layout.
fn cell_lists(v: &VertexNumbers) -> Vec<Vec<u32>> {
    match v {
        VertexNumbers::Legacy { vertices, .. } => {
            let mut out = Vec::new();
            let mut i = 0;
            while i < vertices.len() {
                let n = vertices[i] as usize;
                let end = (i + 1 + n).min(vertices.len());
                out.push(vertices[i + 1..end].to_vec());
                i = end;
            }
            out
        }
        VertexNumbers::XML { connectivity, offsets } => {
            let mut start = 0usize;
            offsets
                .iter()
                .map(|&o| {
                    let end = (o as usize).min(connectivity.len());
                    let c = connectivity[start.min(end)..end].iter().map(|&x| x as u32).collect();
                    start = end;
                    c
                })
                .collect()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_a_real_binary_polydata_mesh() {
        let p = std::path::PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/xml-corpus/data/46_AdvDrawFileTetrapod_v52/Tetrapod_sz1.vtk"));
        if !p.exists() {
            eprintln!("skipping: {} absent", p.display());
            return;
        }
        let t = read_vtk_mesh(&p).unwrap();
        assert!(t.len() > 500, "{} triangles", t.len());
        // A closed surface: the signed volume is far from zero.
        let vol: f64 = t.iter().map(|[a, b, c]| a.dot(b.cross(*c)) / 6.0).sum();
        assert!(vol.abs() > 1e-3, "volume {vol}");
    }

    #[test]
    fn missing_or_bad_files_are_errors() {
        assert!(read_vtk_mesh(Path::new("/nonexistent.vtk")).is_err());
        let tmp = std::env::temp_dir().join("rsph-bad-mesh.vtk");
        std::fs::write(&tmp, "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 1 float\n0 0 0\nPOLYGONS 1 4\n3 0 1 2\n").unwrap();
        assert!(read_vtk_mesh(&tmp).is_err());
    }

    #[test]
    fn counts_beyond_the_file_size_are_errors_before_any_allocation() {
        let head = "# vtk DataFile Version 3.0\nx\nBINARY\nDATASET POLYDATA\n";
        for body in [
            "POINTS 1000000000 float\n\0\0\0\0",
            "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4294967295\n",
            // A keyword right after binary data, on the same line.
            "POINTS 1 float\n\x01\x02\x03\x04\x05\x06\x07\x08\x09\x0a\x0bxPOLYGONS 2 2147483647\n",
            // A count glued to its keyword, as vtkio accepts it.
            "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS02 4294967295\n",
            "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nFIELD f 1\nVel 3 1000000000float\n",
            "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOINT_DATA 3\nSCALARS s float 100000000\n",
            "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nFIELD f 1\nVel 3 1000000000 float\n",
        ] {
            let e = check_legacy_counts(format!("{head}{body}").as_bytes()).unwrap_err();
            assert!(e.contains("more than a file of"), "{body}: {e}");
        }
        // Counts that fit, and ASCII data lines that look like field arrays, pass.
        let ok = "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n0 0 0 1 0 0 1 1 0 0 1 0\nPOLYGONS 1 5\n4 0 1 2 3\nPOINT_DATA 4\nFIELD f 1\nv 1 4 float\n1 2 3 4\nSCALARS s float\nLOOKUP_TABLE default\n100000 2 3 4\n";
        assert_eq!(check_legacy_counts(ok.as_bytes()), Ok(()));
        let tmp = std::env::temp_dir().join(format!("rsph-ok-mesh-{}.vtk", std::process::id()));
        std::fs::write(&tmp, ok).unwrap();
        assert_eq!(read_vtk_mesh(&tmp).unwrap().len(), 2);
        std::fs::remove_file(&tmp).ok();
    }
}
