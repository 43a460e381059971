//! The normal files DualSPHysics v5.4 writes at the start of an mDBC run, for a look in
//! ParaView: `CfgInit_Normals.vtk` (each boundary particle's normal, from it to the wall's
//! surface) and `CfgInit_NormalsGhost.vtk` (the same particles, the vector to their ghost
//! node: twice the normal). Both hold the particles' positions with `Idp`, `Mk`, `Normal` and
//! `NormalSize`, the layout of the real files (read off a v5.4.355 run of the mDBC tank of
//! `compat-tests/data/mdbc_still2d`).

use std::path::Path;

use crate::io::vtk::{write_points, VtkArray, VtkData, VtkError};
use crate::particles::Blocks;

/// Writes both files into `dir` from the boundary particles (`idp`, `pos`) and their ghost
/// vectors `ghost` (the solver's `Group::nor`, twice the normal), in id order.
pub fn write(dir: &Path, blocks: &Blocks, idp: &[u32], pos: &[[f64; 3]], ghost: &[[f32; 3]]) -> Result<(), VtkError> {
    let mut order: Vec<usize> = (0..idp.len()).collect();
    order.sort_by_key(|&i| idp[i]);
    let pts: Vec<[f32; 3]> = order.iter().map(|&i| pos[i].map(|v| v as f32)).collect();
    let mk: Vec<i16> = order.iter().map(|&i| blocks.block_of(idp[i]).map_or(0, |b| blocks[b].mk as i16)).collect();
    for (file, scale) in [("CfgInit_Normals.vtk", 0.5f32), ("CfgInit_NormalsGhost.vtk", 1.0)] {
        let nor: Vec<[f32; 3]> = order.iter().map(|&i| ghost[i].map(|v| v * scale)).collect();
        let size: Vec<f32> = nor.iter().map(|n| (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt()).collect();
        let arrays = [
            VtkArray::new("Idp", VtkData::I32(order.iter().map(|&i| idp[i] as i32).collect())),
            VtkArray::new("Mk", VtkData::I16(mk.clone())),
            VtkArray::new("Normal", VtkData::F32x3(nor)),
            VtkArray::new("NormalSize", VtkData::F32(size)),
        ];
        write_points(dir.join(file), &pts, &arrays)?;
    }
    Ok(())
}
