//! `data/Part_NNNN.rsph`: the solver state beside each Part ([`crate::solver::state`]), so a
//! run restarted from that Part continues bit for bit. It completes its Part (velocities and
//! densities are read from there) and is of no use without it. The container is the `.bi4` one
//! (JBinaryData) under its own code; DualSPHysics and its tools look only at `.bi4` names and
//! ignore it.

use std::path::{Path, PathBuf};

use anyhow::{anyhow, Context, Result};

use crate::io::bi4::{self, Array, ArrayData, Item, Value};
use crate::solver::state::{GroupState, State};

const CODE: &str = "RsphSolverState";
/// Raised when what the file holds changes meaning; older files are then refused by name.
const VERSION: u32 = 2;

/// The state file of `part` (a `Part_NNNN.bi4` path).
pub fn beside(part: &Path) -> PathBuf {
    part.with_extension("rsph")
}

fn group_item(name: &str, g: GroupState) -> Item {
    let mut it = Item::new(name);
    let flat = |t: Vec<[f32; 6]>| t.into_iter().flatten().collect::<Vec<f32>>();
    it.arrays = vec![
        Array::new("Idp", ArrayData::Uint(g.idp)),
        Array::new("Pos", ArrayData::Double3(g.pos)),
        Array::new("VelM", ArrayData::Float3(g.vel_m)),
        Array::new("RhoM", ArrayData::Float(g.rho_m)),
        Array::new("Tau", ArrayData::Float(flat(g.tau))),
    ];
    it
}

/// Writes `st` atomically (temporary file, fsync, rename, folder sync).
pub fn write(path: &Path, st: State) -> Result<()> {
    let root = Item::new("SolverState")
        .with_value("Version", Value::Uint(VERSION))
        .with_value("Time", Value::Double(st.time))
        .with_value("Nstep", Value::Ullong(st.nstep))
        .with_value("VerletCount", Value::Uint(st.verlet_count))
        .with_value("DtPre", Value::Double(st.dt_pre))
        .with_value("DtError", Value::Double(st.dt_error));
    let mut root = root;
    root.items = vec![group_item("Fluid", st.fluid), group_item("Bound", st.bound)];
    bi4::write_file(path, CODE, &[root]).with_context(|| format!("writing the solver state {}", path.display()))
}

fn group_of(root: &Item, name: &str) -> Result<GroupState> {
    let it = root.child(name).ok_or_else(|| anyhow!("no {name} item"))?;
    let arr = |a: &str| it.array(a).map(|a| &a.data).ok_or_else(|| anyhow!("{name}: no array {a}"));
    let bad = |a: &str| anyhow!("{name}: array {a} has another type");
    let f3 = |a: &str| match arr(a)? {
        ArrayData::Float3(v) => Ok(v.clone()),
        _ => Err(bad(a)),
    };
    let f1 = |a: &str| match arr(a)? {
        ArrayData::Float(v) => Ok(v.clone()),
        _ => Err(bad(a)),
    };
    let tau = f1("Tau")?;
    if tau.len() % 6 != 0 {
        return Err(anyhow!("{name}: {} SPS stress values, not a multiple of 6", tau.len()));
    }
    Ok(GroupState {
        idp: match arr("Idp")? {
            ArrayData::Uint(v) => v.clone(),
            _ => return Err(bad("Idp")),
        },
        pos: match arr("Pos")? {
            ArrayData::Double3(v) => v.clone(),
            _ => return Err(bad("Pos")),
        },
        vel_m: f3("VelM")?,
        rho_m: f1("RhoM")?,
        tau: tau.chunks_exact(6).map(|c| [c[0], c[1], c[2], c[3], c[4], c[5]]).collect(),
    })
}

/// Reads a state file written by [`write`].
pub fn read(path: &Path) -> Result<State> {
    let f = bi4::read_file(path, Some(CODE))?;
    let r = f.root().ok_or_else(|| anyhow!("{}: empty file", path.display()))?;
    let inner = || -> Result<State> {
        let version = r.get_u32("Version").ok_or_else(|| anyhow!("no Version"))?;
        if version != VERSION {
            return Err(anyhow!("version {version}, this rsph reads version {VERSION}"));
        }
        let num = |n: &str| r.get_f64(n).ok_or_else(|| anyhow!("no {n}"));
        Ok(State {
            time: num("Time")?,
            nstep: r.get_u64("Nstep").ok_or_else(|| anyhow!("no Nstep"))?,
            verlet_count: r.get_u32("VerletCount").ok_or_else(|| anyhow!("no VerletCount"))?,
            dt_pre: num("DtPre")?,
            dt_error: num("DtError")?,
            fluid: group_of(r, "Fluid")?,
            bound: group_of(r, "Bound")?,
        })
    };
    inner().with_context(|| format!("{}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_state_reads_back_as_written() {
        let g = |k: u32| GroupState {
            idp: vec![k + 2, k, k + 1],
            pos: vec![[0.1, 0.2, 1.0 / 3.0]; 3],
            vel_m: if k == 0 { vec![[0.5; 3]; 3] } else { Vec::new() },
            rho_m: if k == 0 { vec![998.0; 3] } else { Vec::new() },
            tau: if k == 0 { vec![[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]; 3] } else { Vec::new() },
        };
        let st = State { time: 0.1 + 0.2, nstep: 12345, verlet_count: 7, dt_pre: 1e-4 / 3.0, dt_error: f64::MIN, fluid: g(0), bound: g(10) };
        let dir = std::env::temp_dir().join(format!("rsph_state_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = beside(&dir.join("Part_0003.bi4"));
        assert_eq!(p.file_name().unwrap(), "Part_0003.rsph");
        write(&p, st.clone()).unwrap();
        assert_eq!(read(&p).unwrap(), st);
        // A Part is not a state file.
        std::fs::write(&p, b"not a bi4").unwrap();
        assert!(read(&p).is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
