//! `rsph gencase CASE_Def[.xml] OUTDIR/CASE [-save:all]`

use std::path::PathBuf;

use anyhow::Context;

use crate::case::Case;
use crate::gencase::{generate_with, output};
use crate::particles::BlockKind;
use crate::resources::Budget;

#[derive(clap::Args, Debug)]
pub struct Args {
    /// The case definition (`.xml` may be left off, as GenCase allows).
    pub def: PathBuf,
    /// Output path without extension: writes OUT.xml, OUT.bi4, OUT_All.vtk, OUT_Bound.vtk,
    /// OUT_Fluid.vtk, OUT.out and the `<shapeout>` files OUT_<name>_Dp.vtk / _Actual.vtk.
    pub out: PathBuf,
    /// GenCase's `-save:` list; rsph always writes the files above, so this is accepted for
    /// script compatibility (`all`, `+/-vtkall`, ... are recognised and otherwise ignored).
    #[arg(long)]
    pub save: Option<String>,
    /// GenCase's `-dp:`: the distance between particles, replacing `<definition dp>`.
    #[arg(long)]
    pub dp: Option<f64>,
    /// Refuse a case of more particles than this (0: no limit), rsph's guard against a
    /// mistyped dp; the memory the machine has available is checked too.
    #[arg(long, default_value_t = crate::resources::DEFAULT_MAX_PARTICLES)]
    pub maxparticles: u64,
}

pub fn run(a: Args) -> anyhow::Result<i32> {
    let case = Case::load_as(&a.def, a.dp, Some(&a.out))?;
    for w in &case.warnings {
        eprintln!("{w}");
    }
    let g = generate_with(&case, &Budget::gencase(a.maxparticles))?;
    for w in &g.warnings {
        eprintln!("{w}");
    }
    for l in g.log.iter().filter(|l| l.contains("not written")) {
        eprintln!("note: {l}");
    }
    let files = output::write_all(&case, &g, &a.out).with_context(|| format!("writing {}", a.out.display()))?;
    // GenCase's per-mk list, so that a wrong count shows at once.
    for l in output::points_list(&g.particles) {
        println!("{l}");
    }
    println!(
        "{}: {} particles ({} bound, {} fluid) in {:.3} s",
        case.name,
        g.particles.len(),
        g.particles.nbound(),
        g.particles.count(BlockKind::Fluid),
        g.seconds
    );
    for f in files {
        println!("  {}", f.display());
    }
    Ok(0)
}
