//! The solver's binary files in `data/` (spec §5.4, §5.5), with the value names, types and
//! order of the real DualSPHysics v5.4 files: `Part_NNNN.bi4`, `Part_Head.ibi4`,
//! `PartInfo.ibi4` (root + one hidden values-only item per PART) and `PartOut_000.obi4` (root
//! + one hidden item per PART that had exclusions).

use crate::io::bi4::{Array, ArrayData, Item, Value};
use crate::io::partdata::{PartData, PartHeader, CODE_PART};
use crate::particles::{BlockKind, Blocks};
use crate::scene::{Dim, Scene};
use crate::solver::exclusion::OutParticle;

/// Identity of the run written into every file.
#[derive(Debug, Clone)]
pub struct RunId {
    pub app_name: String,
    pub run_code: String,
    pub date: String,
    /// `-nortimes` (DualSPHysics' default): Part files carry RunCode 00000000, Date ???, and
    /// zero run times, so two runs compare byte for byte.
    pub nortimes: bool,
}

/// DualSPHysics' periodic bit set: 1 x, 2 y, 4 z (the real NN Poiseuille Part_Head has 1 with
/// PeriXinc = (−2.025, 0, 0), the shift of a particle leaving through x max).
fn peri_mode(scene: &Scene) -> i32 {
    (0..3).filter(|&k| scene.periodic[k].is_some()).map(|k| 1 << k).sum()
}

/// The root values shared by Part, PartInfo and (partly) PartOut.
pub fn header(scene: &Scene, blocks: &Blocks, id: &RunId, placeholder: bool) -> PartHeader {
    PartHeader {
        piece: 0,
        npiece: 1,
        run_code: if placeholder { "00000000".into() } else { id.run_code.clone() },
        date: if placeholder { "???".into() } else { id.date.clone() },
        app_name: id.app_name.clone(),
        case_name: scene.case_name.clone(),
        data2d: scene.dim == Dim::D2,
        data2d_posy: scene.posy2d,
        map_pos_min: scene.domain_min,
        map_pos_max: scene.domain_max,
        peri_mode: peri_mode(scene),
        peri_xinc: scene.periodic[0].unwrap_or_default(),
        peri_yinc: scene.periodic[1].unwrap_or_default(),
        peri_zinc: scene.periodic[2].unwrap_or_default(),
        axis_div: 0,
        case_np: blocks.case_np(),
        case_nfixed: blocks.count(BlockKind::Fixed),
        case_nmoving: blocks.count(BlockKind::Moving),
        case_nfloat: blocks.count(BlockKind::Floating),
        case_nfluid: blocks.count(BlockKind::Fluid),
        case_pos_min: scene.case_min,
        case_pos_max: scene.case_max,
        np_dynamic: false,
        reuse_ids: false,
        dp: scene.dp,
        h: scene.h,
        b: scene.b,
        rhop0: scene.rho0,
        gamma: scene.gamma,
        // DualSPHysics stores the masses as float, widened to double.
        mass_bound: scene.mass_bound as f32 as f64,
        mass_fluid: scene.mass_fluid as f32 as f64,
        symmetry: Some(false),
        splitting: Some(false),
    }
}

/// The `CaseNp`..`CaseNfluid` values that close the Part_Head and PartOut roots.
fn case_counts(blocks: &Blocks) -> [(&'static str, Value); 5] {
    [
        ("CaseNp", Value::Ullong(blocks.case_np())),
        ("CaseNfixed", Value::Ullong(blocks.count(BlockKind::Fixed))),
        ("CaseNmoving", Value::Ullong(blocks.count(BlockKind::Moving))),
        ("CaseNfloat", Value::Ullong(blocks.count(BlockKind::Floating))),
        ("CaseNfluid", Value::Ullong(blocks.count(BlockKind::Fluid))),
    ]
}

/// `Part_Head.ibi4` root item (spec §5.5, order of the real file).
pub fn head_item(scene: &Scene, blocks: &Blocks, id: &RunId, first_part: u32) -> Item {
    use Value::*;
    let mut it = Item::new("JPartDataHead");
    let vals: Vec<(&str, Value)> = vec![
        ("FmtVersion", Uint(180324)),
        ("AppName", Text(id.app_name.clone())),
        ("Date", Text(id.date.clone())),
        ("RunCode", Text(id.run_code.clone())),
        ("CaseName", Text(scene.case_name.clone())),
        ("Data2d", Bool(scene.dim == Dim::D2)),
        ("Data2dPosY", Double(scene.posy2d)),
        ("Npiece", Uint(1)),
        ("FirstPart", Uint(first_part)),
        ("CasePosMin", Double3(scene.case_min)),
        ("CasePosMax", Double3(scene.case_max)),
        ("NpDynamic", Bool(false)),
        ("ReuseIds", Bool(false)),
        ("MapPosMin", Double3(scene.domain_min)),
        ("MapPosMax", Double3(scene.domain_max)),
        ("PeriMode", Int(peri_mode(scene))),
        ("PeriXinc", Double3(scene.periodic[0].unwrap_or_default())),
        ("PeriYinc", Double3(scene.periodic[1].unwrap_or_default())),
        ("PeriZinc", Double3(scene.periodic[2].unwrap_or_default())),
        ("ViscoType", Uint(scene.visco.code())),
        ("ViscoValue", Float(scene.visco.value() as f32)),
        ("ViscoBoundFactor", Float(scene.visco_bound_factor as f32)),
        ("Symmetry", Bool(false)),
        ("Splitting", Bool(false)),
        ("Dp", Double(scene.dp)),
        ("H", Double(scene.h)),
        ("B", Double(scene.b)),
        ("Gamma", Double(scene.gamma)),
        ("RhopZero", Double(scene.rho0)),
        ("MassBound", Double(scene.mass_bound as f32 as f64)),
        ("MassFluid", Double(scene.mass_fluid as f32 as f64)),
        ("Gravity", Float3(scene.gravity.map(|g| g as f32))),
    ];
    let vals = vals.into_iter().chain(case_counts(blocks));
    it.values = vals.map(|(n, v)| (n.to_string(), v)).collect();
    let mut mk = Item::new("MkBlocks");
    mk.set_value("Count", Uint(blocks.len() as u32));
    for (i, b) in blocks.iter().enumerate() {
        let kind = match b.kind {
            BlockKind::Fixed => "Fixed",
            BlockKind::Moving => "Moving",
            BlockKind::Floating => "Floating",
            BlockKind::Fluid => "Fluid",
        };
        let mut bi = Item::new(format!("MkBlock_{i:03}"));
        bi.values = vec![
            ("Type".into(), Text(kind.into())),
            ("Mk".into(), Uint(b.mk as u32)),
            ("MkType".into(), Uint(b.mktype as u32)),
            ("Count".into(), Uint(b.count as u32)),
        ];
        mk.items.push(bi);
    }
    it.items.push(mk);
    it
}

/// Per-PART statistics written as the extra values of a Part / PartInfo item.
#[derive(Debug, Clone, Default)]
pub struct PartStats {
    pub np_total: u64,
    pub dtmean: f64,
    pub dtmin: f64,
    pub dtmax: f64,
    /// DtFixed / DtFixedFile runs: the largest excess of the fixed dt over the variable one.
    pub dterror: Option<f64>,
    pub timesim: f64,
    pub nct: u32,
    pub nctsize: u32,
    pub npsim: u32,
    pub npnormal: u32,
    pub noutpos: u32,
    pub noutrho: u32,
    pub noutmov: u32,
    pub npbin: u32,
    pub npbout: u32,
    pub npf: u32,
    pub cpualloc: i64,
    /// Symplectic runs: the dt of the next step, which a restart needs.
    pub symplectic_dt_pre: Option<f64>,
}

impl PartStats {
    pub fn values(&self, nortimes: bool) -> Vec<(String, Value)> {
        use Value::*;
        let mut v: Vec<(&str, Value)> = vec![("NpTotal", Ullong(self.np_total))];
        // DualSPHysics puts it between NpTotal and the statistics (JSph::SavePartData).
        if let Some(dt) = self.symplectic_dt_pre {
            v.push(("SymplecticDtPre", Double(dt)));
        }
        v.extend([
            ("dtmean", Double(self.dtmean)),
            ("dtmin", Double(self.dtmin)),
            ("dtmax", Double(self.dtmax)),
        ]);
        if let Some(e) = self.dterror {
            v.push(("dterror", Double(e)));
        }
        v.extend([
            ("timesim", Double(if nortimes { 0.0 } else { self.timesim })),
            ("nct", Uint(self.nct)),
            ("nctsize", Uint(self.nctsize)),
            ("npsim", Uint(self.npsim)),
            ("npsize", Uint(self.npsim)),
            ("npnormal", Uint(self.npnormal)),
            ("npsave", Uint(self.npsim)),
            ("npnew", Uint(0)),
            ("noutpos", Uint(self.noutpos)),
            ("noutrho", Uint(self.noutrho)),
            ("noutmov", Uint(self.noutmov)),
            ("npbin", Uint(self.npbin)),
            ("npbout", Uint(self.npbout)),
            ("npf", Uint(self.npf)),
            ("npbper", Uint(0)),
            ("npfper", Uint(0)),
            ("cpualloc", Llong(self.cpualloc)),
        ]);
        v.into_iter().map(|(n, x)| (n.to_string(), x)).collect()
    }
}

/// Turns a PartData's root item into the PartInfo root (values only) or its PART child into
/// a hidden values-only PartInfo entry.
pub fn info_items(part: &PartData, real_header: PartHeader, run_time: f64, timesim: f64) -> crate::io::bi4::Result<(Item, Item)> {
    // The values only: the arrays are not copied.
    let mut p = PartData {
        header: real_header,
        run_time,
        extra_values: part.extra_values.clone(),
        idp: Vec::new(),
        pos: Vec::new(),
        vel: Vec::new(),
        rhop: Vec::new(),
        extra: Vec::new(),
        ..*part
    };
    for (n, v) in p.extra_values.iter_mut() {
        if n == "timesim" {
            *v = Value::Double(timesim);
        }
    }
    let mut root = p.into_item(false)?;
    let mut child = root.items.pop().unwrap_or_else(|| Item::new(format!("PART_{:04}", part.cpart)));
    child.arrays.clear();
    child.hide = true;
    debug_assert_eq!(root.name, CODE_PART);
    Ok((root, child))
}

/// PartOut root values (spec §5.5, order of the real file).
pub fn out_root(scene: &Scene, blocks: &Blocks, id: &RunId, app_placeholder: bool) -> Item {
    use Value::*;
    let mut it = Item::new("JPartOutBi4");
    let vals: Vec<(&str, Value)> = vec![
        ("Piece", Uint(0)),
        ("Npiece", Uint(1)),
        ("RunCode", Text(if app_placeholder { "00000000".into() } else { id.run_code.clone() })),
        ("Date", Text(if app_placeholder { "???".into() } else { id.date.clone() })),
        ("AppName", Text(id.app_name.clone())),
        ("Data2d", Bool(scene.dim == Dim::D2)),
        ("FmtVersion", Uint(180320)),
        ("Block", Uint(0)),
        ("MapPosMin", Double3(scene.domain_min)),
        ("MapPosMax", Double3(scene.domain_max)),
        ("RhopMin", Float(scene.rhop_out.0 as f32)),
        ("RhopMax", Float(scene.rhop_out.1 as f32)),
    ];
    let vals = vals.into_iter().chain(case_counts(blocks));
    it.values = vals.map(|(n, v)| (n.to_string(), v)).collect();
    it
}

/// One hidden `PART_NNNN` item of PartOut with the particles excluded during that PART.
pub fn out_item(cpart: u32, time: f64, out: &[OutParticle], pos_double: bool) -> Item {
    let mut it = Item::new(format!("PART_{cpart:04}"));
    it.hide = true;
    it.values = vec![
        ("Cpart".into(), Value::Uint(cpart)),
        ("TimeStep".into(), Value::Double(time)),
        ("Nout".into(), Value::Uint(out.len() as u32)),
    ];
    let pos = if pos_double {
        Array::new("Posd", ArrayData::Double3(out.iter().map(|o| o.pos).collect()))
    } else {
        Array::new("Pos", ArrayData::Float3(out.iter().map(|o| o.pos.map(|c| c as f32)).collect()))
    };
    it.arrays = vec![
        Array::new("Idp", ArrayData::Uint(out.iter().map(|o| o.idp).collect())),
        pos,
        Array::new("Vel", ArrayData::Float3(out.iter().map(|o| o.vel).collect())),
        Array::new("Rhop", ArrayData::Float(out.iter().map(|o| o.rho).collect())),
        Array::new("Motive", ArrayData::Uchar(out.iter().map(|o| o.motive).collect())),
    ];
    it
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::partdata::{PartOut, CODE_OUT, MOTIVE_DENSITY, MOTIVE_POSITION};

    #[test]
    fn partout_blocks_read_back() {
        let mut root = Item::new("JPartOutBi4");
        root.values = vec![("Block".into(), Value::Uint(0)), ("RhopMin".into(), Value::Float(700.0)), ("RhopMax".into(), Value::Float(1300.0))];
        let a = [OutParticle { idp: 7, pos: [1.0, 0.0, 4.6], vel: [1.0, 0.0, 2.0], rho: 1001.0, motive: MOTIVE_POSITION }];
        let b = [
            OutParticle { idp: 9, pos: [0.5, 0.0, 0.1], vel: [0.0; 3], rho: 1400.0, motive: MOTIVE_DENSITY },
            OutParticle { idp: 3, pos: [4.1, 0.0, 0.2], vel: [3.0, 0.0, 0.0], rho: 999.0, motive: MOTIVE_POSITION },
        ];
        let items = vec![root, out_item(111, 1.11, &a, false), out_item(112, 1.12, &b, false)];
        let dir = std::env::temp_dir().join(format!("rsph-partout-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("dir");
        let f = dir.join("PartOut_000.obi4");
        crate::io::bi4::write_file(&f, CODE_OUT, &items).expect("write");
        let po = PartOut::read(&f).expect("PartOut reads back");
        assert_eq!(po.count(), 3);
        assert_eq!(po.parts[1].cpart, 112);
        assert_eq!(po.parts[1].idp, vec![9, 3]);
        assert_eq!(po.parts[1].motive, vec![MOTIVE_DENSITY, MOTIVE_POSITION]);
        assert_eq!(po.rhop_max, 1300.0);
        let _ = std::fs::remove_dir_all(dir);
    }
}
