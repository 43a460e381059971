//! Restart from a Part file: DualSPHysics' `-partbegin:BEGIN[:FIRST] DIR` (JPartsLoad4,
//! JSph::RestartCheckData, JSph::InitRun). The case (GenCase `.xml` + `.bi4`) still gives the
//! configuration and the domain; the particles come from `DIR/Part_BEGIN.bi4`, which holds the
//! ones not excluded before it. The run's PARTs are numbered from FIRST (default BEGIN, so the
//! first one rewrites the loaded state) and its time starts at the Part's, unless FIRST is 0:
//! then the Part is a new initial state at t = 0, as in DualSPHysics.
//!
//! From rsph's own Parts the run continues bit for bit: the solver state beside the Part
//! (`Part_NNNN.rsph`, [`state_file`]) gives what the Part lacks. Without it (a DualSPHysics
//! run, or `-svstate:0`) the restart is DualSPHysics': single-precision positions, and the
//! Verlet scheme's memory taken from the Part's velocities and densities.

pub mod state_file;

use std::path::{Path, PathBuf};

use anyhow::{anyhow, bail, Context, Result};

use crate::io::bi4::Value;
use crate::io::partdata::{PartData, PartHead};
use crate::particles::ParticleSet;
use crate::solver::state::State;

/// What `-partbegin` asked for.
#[derive(Debug, Clone, PartialEq)]
pub struct PartBegin {
    pub part: u32,
    /// Number of the first PART this run writes.
    pub first: u32,
    /// The folder with the Part files (a run folder is accepted for its `data/`).
    pub dir: PathBuf,
}

/// The state a restarted run begins from.
#[derive(Debug, Clone)]
pub struct Restart {
    pub begin: PartBegin,
    /// The Part file read.
    pub file: PathBuf,
    pub particles: ParticleSet,
    pub time: f64,
    /// `SymplecticDtPre` of the Part: the dt its run would have taken next.
    pub symplectic_dt_pre: Option<f64>,
    /// The solver state written beside the Part, when there is one (and FIRST is not 0).
    pub state: Option<State>,
}

impl PartBegin {
    /// `BEGIN[:FIRST]` and the folder.
    pub fn parse(spec: &str, dir: &Path) -> Result<PartBegin> {
        let num = |s: &str| s.trim().parse::<u32>().map_err(|_| anyhow!("-partbegin:{spec}: {s:?} is not a PART number"));
        let (part, first) = match spec.split_once(':') {
            Some((a, b)) => (num(a)?, num(b)?),
            None => (num(spec)?, num(spec)?),
        };
        if part == 0 {
            bail!("-partbegin:{spec}: PART 0 is the initial state; run the case itself instead");
        }
        Ok(PartBegin { part, first, dir: dir.to_path_buf() })
    }

    /// Reads the Part and checks it belongs to `case` (the same mk blocks, as DualSPHysics
    /// checks against `Part_Head.ibi4`).
    pub fn load(&self, case: &ParticleSet) -> Result<Restart> {
        let dir = crate::post::data_dir(&self.dir).with_context(|| format!("-partbegin folder {}", self.dir.display()))?;
        let head_file = dir.join("Part_Head.ibi4");
        let head = PartHead::read(&head_file).with_context(|| format!("-partbegin needs the Part_Head.ibi4 of the run it restarts: {}", head_file.display()))?;
        check_blocks(&head, case).with_context(|| format!("{} does not belong to this case", head_file.display()))?;
        let file = dir.join(format!("Part_{:04}.bi4", self.part));
        let part = PartData::read(&file).context("reading the PART to restart from")?;
        let particles = crate::scene::particles_with_blocks(case.blocks.clone(), &part).with_context(|| format!("{}", file.display()))?;
        let symplectic_dt_pre = part.extra_values.iter().find(|(n, _)| n == "SymplecticDtPre").and_then(|(_, v)| match v {
            Value::Double(d) if *d > 0.0 => Some(*d),
            _ => None,
        });
        let state_path = state_file::beside(&file);
        let state = if self.first != 0 && state_path.exists() {
            Some(state_file::read(&state_path).context("the solver state beside the PART to restart from (delete it to restart as DualSPHysics does)")?)
        } else {
            None
        };
        Ok(Restart { begin: self.clone(), file, particles, time: if self.first == 0 { 0.0 } else { part.time }, symplectic_dt_pre, state })
    }
}

fn check_blocks(head: &PartHead, case: &ParticleSet) -> Result<()> {
    if head.mk_blocks.len() != case.blocks.len() {
        bail!("{} mk blocks, the case has {}", head.mk_blocks.len(), case.blocks.len());
    }
    for (i, (h, c)) in head.mk_blocks.iter().zip(&case.blocks).enumerate() {
        let same = h.kind.eq_ignore_ascii_case(c.kind.xml_name()) && h.mk == u32::from(c.mk) && h.mk_type == u32::from(c.mktype) && u64::from(h.count) == c.count;
        if !same {
            bail!(
                "mk block {i}: {} mk {} (mk type {}) of {} particles, the case has {} mk {} (mk type {}) of {}",
                h.kind,
                h.mk,
                h.mk_type,
                h.count,
                c.kind.xml_name(),
                c.mk,
                c.mktype,
                c.count
            );
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn begin_and_first() {
        let d = Path::new("run/data");
        assert_eq!(PartBegin::parse("80", d).unwrap(), PartBegin { part: 80, first: 80, dir: d.into() });
        assert_eq!(PartBegin::parse("80:0", d).unwrap().first, 0);
        assert!(PartBegin::parse("0", d).is_err());
        assert!(PartBegin::parse("x", d).unwrap_err().to_string().contains("not a PART number"));
    }
}
