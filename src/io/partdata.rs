//! Particle-level view of the DualSPHysics binary files (spec §5.4, §5.5), on top of the generic tree of
//! [`super::bi4`]:
//! - [`PartData`]: `Case.bi4` (GenCase) and `Part_NNNN.bi4` (solver), read and written with the exact value
//!   names, types and order of the real files, so that read + write reproduces them byte for byte;
//! - [`PartHead`]: `Part_Head.ibi4`; [`PartInfo`]: `PartInfo.ibi4`; [`PartOut`]: `PartOut_NNN.obi4`.
//!
//! Values are looked up by name (spec §5.3); the physics constants are required, bookkeeping values that an
//! older or foreign writer may omit default to zero/empty.

use std::path::Path;

use super::bi4::{self, Array, ArrayData, Bi4Error, Bi4File, Item, Result, Value};

/// File codes of spec §5.2.
pub const CODE_PART: &str = "JPartDataBi4";
pub const CODE_INFO: &str = "JPartDataBi4_Info";
pub const CODE_HEAD: &str = "JPartDataHead";
pub const CODE_OUT: &str = "JPartOutBi4";

/// Root values of a `JPartDataBi4` file (Case.bi4 / Part_NNNN.bi4 / PartInfo.ibi4), spec §5.4.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PartHeader {
    pub piece: u32,
    pub npiece: u32,
    pub run_code: String,
    pub date: String,
    pub app_name: String,
    pub case_name: String,
    pub data2d: bool,
    pub data2d_posy: f64,
    pub map_pos_min: [f64; 3],
    pub map_pos_max: [f64; 3],
    /// Periodic mode bit set (older files call it `PeriActive`).
    pub peri_mode: i32,
    pub peri_xinc: [f64; 3],
    pub peri_yinc: [f64; 3],
    pub peri_zinc: [f64; 3],
    pub axis_div: i32,
    pub case_np: u64,
    pub case_nfixed: u64,
    pub case_nmoving: u64,
    pub case_nfloat: u64,
    pub case_nfluid: u64,
    pub case_pos_min: [f64; 3],
    pub case_pos_max: [f64; 3],
    pub np_dynamic: bool,
    pub reuse_ids: bool,
    pub dp: f64,
    pub h: f64,
    pub b: f64,
    pub rhop0: f64,
    pub gamma: f64,
    pub mass_bound: f64,
    pub mass_fluid: f64,
    /// `Symmetry` and `Splitting` are written by the solver but not by GenCase (seen in the real Case.bi4
    /// files): `None` = absent, and the writer then omits them.
    pub symmetry: Option<bool>,
    pub splitting: Option<bool>,
}

/// Per-particle rheology arrays rsph adds to the Part files of a multiphase run (float, one
/// value per particle): effective kinematic viscosity η (m²/s), shear rate γ̇ = sqrt(2 D:D)
/// (1/s), shear stress ρ·η·γ̇ (Pa). DualSPHysics' readers look arrays up by name and skip them.
pub const RHEOLOGY_ARRAYS: [&str; 3] = ["ViscEff", "StrainRate", "Stress"];

/// Positions in the precision a Part file holds them: `Pos` (single, DualSPHysics' solver
/// default) or `Posd` (double: GenCase, `SavePosDouble`).
#[derive(Debug, Clone)]
pub enum PartPos {
    Single(Vec<[f32; 3]>),
    Double(Vec<[f64; 3]>),
}

impl PartPos {
    /// `p` as the file holds it: kept in double precision when `double`, else rounded.
    pub fn of(p: Vec<[f64; 3]>, double: bool) -> PartPos {
        if double {
            PartPos::Double(p)
        } else {
            PartPos::Single(p.iter().map(|p| p.map(|c| c as f32)).collect())
        }
    }
    /// Empty, with room for `n` positions in the precision `double` selects.
    pub fn with_capacity(n: usize, double: bool) -> PartPos {
        if double {
            PartPos::Double(Vec::with_capacity(n))
        } else {
            PartPos::Single(Vec::with_capacity(n))
        }
    }
    /// Appends `p` in this list's precision.
    pub fn push(&mut self, p: [f64; 3]) {
        match self {
            PartPos::Single(v) => v.push(p.map(|c| c as f32)),
            PartPos::Double(v) => v.push(p),
        }
    }
    pub fn len(&self) -> usize {
        match self {
            PartPos::Single(p) => p.len(),
            PartPos::Double(p) => p.len(),
        }
    }
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// Position `i` (exact for `Double`).
    pub fn f64(&self, i: usize) -> [f64; 3] {
        match self {
            PartPos::Single(p) => p[i].map(f64::from),
            PartPos::Double(p) => p[i],
        }
    }
    /// Position `i` in single precision (as VTK and CSV files write it).
    pub fn f32(&self, i: usize) -> [f32; 3] {
        match self {
            PartPos::Single(p) => p[i],
            PartPos::Double(p) => p[i].map(|c| c as f32),
        }
    }
}

/// One particle snapshot: the root values plus the `PART_NNNN` child with its arrays (spec §5.4).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PartData {
    pub header: PartHeader,
    pub cpart: u32,
    /// `TimeStep`, the simulated time in s.
    pub time: f64,
    pub step: u32,
    /// Particles excluded since the previous PART. The spec says "excluded so far", but in the real files
    /// it is per interval: Npok(k-1) - Npok(k) = Nout(k), and Part_0150 of dambreak2d has Nout 0 after 413
    /// exclusions in total.
    pub nout: u32,
    pub run_time: f64,
    pub domain_min: [f64; 3],
    pub domain_max: [f64; 3],
    /// PART values after `DomainMax` (solver statistics such as `NpTotal`, `dtmean`, `npsim`, ...), in file order.
    pub extra_values: Vec<(String, Value)>,
    /// Particle ids (`Idp`; `Idpd` files are accepted while every id fits in 32 bits).
    pub idp: Vec<u32>,
    /// Positions (`Posd` double3 or `Pos` float3 in the file).
    pub pos: Vec<[f64; 3]>,
    pub vel: Vec<[f32; 3]>,
    pub rhop: Vec<f32>,
    /// Arrays other than Idp/Pos/Vel/Rhop, e.g. `BoundNor`. Their length need not be Npok: in the real
    /// GenCase files `BoundNor` only covers the boundary particles.
    pub extra: Vec<Array>,
}

impl PartData {
    /// Reads `Case.bi4` or a `Part_NNNN.bi4`.
    pub fn read(path: impl AsRef<Path>) -> Result<PartData> {
        let path = path.as_ref();
        let f = bi4::read_file(path, Some(CODE_PART))?;
        PartData::from_file(f, &path.display().to_string())
    }

    /// Interprets an already parsed `JPartDataBi4` file (its arrays are moved, not copied); `file` names it in
    /// errors.
    pub fn from_file(f: Bi4File, file: &str) -> Result<PartData> {
        let mut root = f
            .items
            .into_iter()
            .next()
            .ok_or_else(|| content(file, "no root item".into()))?;
        let header = read_header(&Get { file, item: &root })?;
        let idx = root
            .items
            .iter()
            .position(|i| i.name.starts_with("PART_"))
            .ok_or_else(|| {
                content(
                    file,
                    format!("root item {:?} has no PART_NNNN child", root.name),
                )
            })?;
        let mut part = root.items.swap_remove(idx);
        let mut arrays = Arrays {
            file,
            item: part.name.clone(),
            list: std::mem::take(&mut part.arrays),
        };
        let g = Get { file, item: &part };
        let npok = g.u32("Npok")?;
        let known = [
            "Cpart",
            "TimeStep",
            "Npok",
            "Nout",
            "Step",
            "RunTime",
            "DomainMin",
            "DomainMax",
        ];
        let pd = PartData {
            header,
            cpart: g.u32("Cpart")?,
            time: g.f64("TimeStep")?,
            step: g.opt(|i| i.get_u32("Step"), 0),
            nout: g.opt(|i| i.get_u32("Nout"), 0),
            run_time: g.opt(|i| i.get_f64("RunTime"), 0.0),
            domain_min: g.opt(|i| i.get_f64x3("DomainMin"), [0.0; 3]),
            domain_max: g.opt(|i| i.get_f64x3("DomainMax"), [0.0; 3]),
            extra_values: part
                .values
                .iter()
                .filter(|(n, _)| !known.contains(&n.as_str()))
                .cloned()
                .collect(),
            idp: arrays.idp()?,
            pos: arrays.pos()?,
            vel: arrays.f32x3("Vel")?,
            rhop: arrays.f32s("Rhop")?,
            extra: arrays.list,
        };
        for (name, len) in [
            ("Idp", pd.idp.len()),
            ("Pos", pd.pos.len()),
            ("Vel", pd.vel.len()),
            ("Rhop", pd.rhop.len()),
        ] {
            g.check_len(name, len, npok)?;
        }
        Ok(pd)
    }

    pub fn npok(&self) -> usize {
        self.idp.len()
    }

    /// GenCase's mDBC normals (`BoundNor`, one float3 per boundary particle in file order), if
    /// the file has them.
    pub fn bound_nor(&self) -> std::result::Result<Option<&[[f32; 3]]>, String> {
        match self.extra.iter().find(|a| a.name == "BoundNor") {
            None => Ok(None),
            Some(a) => match &a.data {
                ArrayData::Float3(v) => Ok(Some(v)),
                _ => Err("BoundNor is not a float3 array".into()),
            },
        }
    }

    /// The root item as GenCase / the solver write it: header values, then `PART_NNNN` with Cpart, TimeStep,
    /// Npok, Nout, Step, RunTime, DomainMin, DomainMax, the extra values, and arrays Idp, Pos|Posd, Vel,
    /// Rhop, extra arrays. `pos_double` selects `Posd` (GenCase, SavePosDouble=1) over `Pos` (solver default).
    pub fn into_item(mut self, pos_double: bool) -> Result<Item> {
        let pos = PartPos::of(std::mem::take(&mut self.pos), pos_double);
        self.into_item_with(pos)
    }

    /// [`PartData::into_item`] with the positions given apart (`self.pos` is not read): the
    /// solver hands them over already in the file's precision.
    pub fn into_item_with(self, pos: PartPos) -> Result<Item> {
        let n = self.idp.len();
        for (name, len) in [
            ("Pos", pos.len()),
            ("Vel", self.vel.len()),
            ("Rhop", self.rhop.len()),
        ] {
            if len != n {
                return Err(Bi4Error::Encode {
                    file: "<part>".into(),
                    msg: format!("{name} has {len} elements, Idp has {n}"),
                });
            }
        }
        let npok = u32::try_from(n).map_err(|_| Bi4Error::Encode {
            file: "<part>".into(),
            msg: format!("{n} particles exceed u32"),
        })?;
        let mut root = Item::new(CODE_PART);
        root.values = header_values(&self.header);
        let mut part = Item::new(format!("PART_{:04}", self.cpart));
        part.values = vec![
            ("Cpart".into(), Value::Uint(self.cpart)),
            ("TimeStep".into(), Value::Double(self.time)),
            ("Npok".into(), Value::Uint(npok)),
            ("Nout".into(), Value::Uint(self.nout)),
            ("Step".into(), Value::Uint(self.step)),
            ("RunTime".into(), Value::Double(self.run_time)),
            ("DomainMin".into(), Value::Double3(self.domain_min)),
            ("DomainMax".into(), Value::Double3(self.domain_max)),
        ];
        part.values.extend(self.extra_values.iter().cloned());
        // The arrays move into the item: a Part is not copied on its way to the file.
        let pos = match pos {
            PartPos::Double(p) => Array::new("Posd", ArrayData::Double3(p)),
            PartPos::Single(p) => Array::new("Pos", ArrayData::Float3(p)),
        };
        part.arrays = vec![
            Array::new("Idp", ArrayData::Uint(self.idp)),
            pos,
            Array::new("Vel", ArrayData::Float3(self.vel)),
            Array::new("Rhop", ArrayData::Float(self.rhop)),
        ];
        part.arrays.extend(self.extra);
        root.items.push(part);
        Ok(root)
    }
}

/// Writes a `JPartDataBi4` file (Case.bi4 layout with `pos_double`, Part_NNNN.bi4 layout without), atomically.
pub fn write_part(path: impl AsRef<Path>, mut part: PartData, pos_double: bool) -> Result<()> {
    let pos = PartPos::of(std::mem::take(&mut part.pos), pos_double);
    write_part_with(path, part, pos)
}

/// [`write_part`] with the positions given apart, in the precision they are written in.
pub fn write_part_with(path: impl AsRef<Path>, part: PartData, pos: PartPos) -> Result<()> {
    let path = path.as_ref();
    let item = part.into_item_with(pos).map_err(|e| match e {
        Bi4Error::Encode { msg, .. } => Bi4Error::Encode {
            file: path.display().to_string(),
            msg,
        },
        e => e,
    })?;
    bi4::write_file(path, CODE_PART, &[item])
}

fn read_header(g: &Get) -> Result<PartHeader> {
    let z3 = [0.0; 3];
    Ok(PartHeader {
        piece: g.opt(|i| i.get_u32("Piece"), 0),
        npiece: g.opt(|i| i.get_u32("Npiece"), 1),
        run_code: g.opt_text("RunCode"),
        date: g.opt_text("Date"),
        app_name: g.opt_text("AppName"),
        case_name: g.opt_text("CaseName"),
        data2d: g.bool("Data2d")?,
        data2d_posy: g.opt(|i| i.get_f64("Data2dPosY"), 0.0),
        map_pos_min: g.f64x3("MapPosMin")?,
        map_pos_max: g.f64x3("MapPosMax")?,
        peri_mode: g.opt(
            |i| i.get_i32("PeriMode").or_else(|| i.get_i32("PeriActive")),
            0,
        ),
        peri_xinc: g.opt(|i| i.get_f64x3("PeriXinc"), z3),
        peri_yinc: g.opt(|i| i.get_f64x3("PeriYinc"), z3),
        peri_zinc: g.opt(|i| i.get_f64x3("PeriZinc"), z3),
        axis_div: g.opt(|i| i.get_i32("AxisDiv"), 0),
        case_np: g.u64("CaseNp")?,
        case_nfixed: g.u64("CaseNfixed")?,
        case_nmoving: g.u64("CaseNmoving")?,
        case_nfloat: g.u64("CaseNfloat")?,
        case_nfluid: g.u64("CaseNfluid")?,
        case_pos_min: g.opt(|i| i.get_f64x3("CasePosMin"), z3),
        case_pos_max: g.opt(|i| i.get_f64x3("CasePosMax"), z3),
        np_dynamic: g.opt(|i| i.get_bool("NpDynamic"), false),
        reuse_ids: g.opt(|i| i.get_bool("ReuseIds"), false),
        dp: g.f64("Dp")?,
        h: g.f64("H")?,
        b: g.f64("B")?,
        rhop0: g.f64("Rhop0")?,
        gamma: g.f64("Gamma")?,
        mass_bound: g.f64("MassBound")?,
        mass_fluid: g.f64("MassFluid")?,
        symmetry: g.item.get_bool("Symmetry"),
        splitting: g.item.get_bool("Splitting"),
    })
}

/// Root values in the order of the real files (spec §5.4; Symmetry/Splitting only when present).
fn header_values(h: &PartHeader) -> Vec<(String, Value)> {
    use Value::*;
    let mut v: Vec<(&str, Value)> = vec![
        ("Piece", Uint(h.piece)),
        ("Npiece", Uint(h.npiece)),
        ("RunCode", Text(h.run_code.clone())),
        ("Date", Text(h.date.clone())),
        ("AppName", Text(h.app_name.clone())),
        ("CaseName", Text(h.case_name.clone())),
        ("Data2d", Bool(h.data2d)),
        ("Data2dPosY", Double(h.data2d_posy)),
        ("MapPosMin", Double3(h.map_pos_min)),
        ("MapPosMax", Double3(h.map_pos_max)),
        ("PeriMode", Int(h.peri_mode)),
        ("PeriXinc", Double3(h.peri_xinc)),
        ("PeriYinc", Double3(h.peri_yinc)),
        ("PeriZinc", Double3(h.peri_zinc)),
        ("AxisDiv", Int(h.axis_div)),
        ("CaseNp", Ullong(h.case_np)),
        ("CaseNfixed", Ullong(h.case_nfixed)),
        ("CaseNmoving", Ullong(h.case_nmoving)),
        ("CaseNfloat", Ullong(h.case_nfloat)),
        ("CaseNfluid", Ullong(h.case_nfluid)),
        ("CasePosMin", Double3(h.case_pos_min)),
        ("CasePosMax", Double3(h.case_pos_max)),
        ("NpDynamic", Bool(h.np_dynamic)),
        ("ReuseIds", Bool(h.reuse_ids)),
        ("Dp", Double(h.dp)),
        ("H", Double(h.h)),
        ("B", Double(h.b)),
        ("Rhop0", Double(h.rhop0)),
        ("Gamma", Double(h.gamma)),
        ("MassBound", Double(h.mass_bound)),
        ("MassFluid", Double(h.mass_fluid)),
    ];
    if let Some(s) = h.symmetry {
        v.push(("Symmetry", Bool(s)));
    }
    if let Some(s) = h.splitting {
        v.push(("Splitting", Bool(s)));
    }
    v.into_iter().map(|(n, x)| (n.to_string(), x)).collect()
}

// ------------------------------------------------------------------------------------------------------------
// Part_Head.ibi4

/// One `MkBlock_NNN` of `Part_Head.ibi4`: a run of consecutive ids sharing a mk (spec §5.5).
#[derive(Debug, Clone, PartialEq)]
pub struct MkBlock {
    /// Type text code as written: "Fixed", "Moving", "Floating", "Fluid".
    pub kind: String,
    pub mk: u32,
    /// mkbound / mkfluid number.
    pub mk_type: u32,
    pub count: u32,
}

/// `Part_Head.ibi4` (spec §5.5): the fields the post-processing tools need, plus the raw root item for the rest.
#[derive(Debug, Clone, PartialEq)]
pub struct PartHead {
    pub fmt_version: u32,
    pub app_name: String,
    pub case_name: String,
    pub data2d: bool,
    pub data2d_posy: f64,
    pub npiece: u32,
    pub first_part: u32,
    pub dp: f64,
    pub h: f64,
    pub b: f64,
    pub gamma: f64,
    /// `RhopZero` here (the Part files call it `Rhop0`).
    pub rhop0: f64,
    pub mass_bound: f64,
    pub mass_fluid: f64,
    pub gravity: [f64; 3],
    pub visco_type: u32,
    pub visco_value: f64,
    pub case_np: u64,
    pub case_nfixed: u64,
    pub case_nmoving: u64,
    pub case_nfloat: u64,
    pub case_nfluid: u64,
    pub mk_blocks: Vec<MkBlock>,
    pub root: Item,
}

impl PartHead {
    pub fn read(path: impl AsRef<Path>) -> Result<PartHead> {
        let path = path.as_ref();
        let file = path.display().to_string();
        let f = bi4::read_file(path, Some(CODE_HEAD))?;
        let root = f
            .root()
            .ok_or_else(|| content(&file, "no root item".into()))?;
        let g = Get {
            file: &file,
            item: root,
        };
        let mut mk_blocks = Vec::new();
        if let Some(blocks) = root.child("MkBlocks") {
            let gb = Get {
                file: &file,
                item: blocks,
            };
            for b in &blocks.items {
                let gi = Get {
                    file: &file,
                    item: b,
                };
                mk_blocks.push(MkBlock {
                    kind: gi.text("Type")?,
                    mk: gi.u32("Mk")?,
                    mk_type: gi.u32("MkType")?,
                    count: gi.u32("Count")?,
                });
            }
            gb.check_len("MkBlock_NNN children", mk_blocks.len(), gb.u32("Count")?)?;
        }
        Ok(PartHead {
            fmt_version: g.opt(|i| i.get_u32("FmtVersion"), 0),
            app_name: g.opt_text("AppName"),
            case_name: g.opt_text("CaseName"),
            data2d: g.bool("Data2d")?,
            data2d_posy: g.opt(|i| i.get_f64("Data2dPosY"), 0.0),
            npiece: g.opt(|i| i.get_u32("Npiece"), 1),
            first_part: g.opt(|i| i.get_u32("FirstPart"), 0),
            dp: g.f64("Dp")?,
            h: g.f64("H")?,
            b: g.f64("B")?,
            gamma: g.f64("Gamma")?,
            rhop0: g.f64("RhopZero")?,
            mass_bound: g.f64("MassBound")?,
            mass_fluid: g.f64("MassFluid")?,
            gravity: g.f64x3("Gravity")?,
            visco_type: g.opt(|i| i.get_u32("ViscoType"), 0),
            visco_value: g.opt(|i| i.get_f64("ViscoValue"), 0.0),
            case_np: g.u64("CaseNp")?,
            case_nfixed: g.u64("CaseNfixed")?,
            case_nmoving: g.u64("CaseNmoving")?,
            case_nfloat: g.u64("CaseNfloat")?,
            case_nfluid: g.u64("CaseNfluid")?,
            mk_blocks,
            root: root.clone(),
        })
    }
}

// ------------------------------------------------------------------------------------------------------------
// PartInfo.ibi4

/// One appended `PART_NNNN` item of `PartInfo.ibi4` (values only).
#[derive(Debug, Clone, PartialEq)]
pub struct PartInfoEntry {
    pub cpart: u32,
    pub time: f64,
    pub step: u32,
    pub npok: u32,
    pub nout: u32,
    pub run_time: f64,
    /// All values (dtmean, dtmin, npsim, ... depend on the solver version).
    pub item: Item,
}

/// `PartInfo.ibi4` (spec §5.5): the root header item, then one entry per output PART.
#[derive(Debug, Clone, PartialEq)]
pub struct PartInfo {
    pub root: Item,
    pub parts: Vec<PartInfoEntry>,
}

impl PartInfo {
    pub fn read(path: impl AsRef<Path>) -> Result<PartInfo> {
        let path = path.as_ref();
        let file = path.display().to_string();
        let f = bi4::read_file(path, Some(CODE_INFO))?;
        let mut items = f.items.into_iter();
        let root = items
            .next()
            .ok_or_else(|| content(&file, "no root item".into()))?;
        let parts = items
            .map(|it| {
                let g = Get {
                    file: &file,
                    item: &it,
                };
                Ok(PartInfoEntry {
                    cpart: g.u32("Cpart")?,
                    time: g.f64("TimeStep")?,
                    step: g.opt(|i| i.get_u32("Step"), 0),
                    npok: g.u32("Npok")?,
                    nout: g.opt(|i| i.get_u32("Nout"), 0),
                    run_time: g.opt(|i| i.get_f64("RunTime"), 0.0),
                    item: it.clone(),
                })
            })
            .collect::<Result<_>>()?;
        Ok(PartInfo { root, parts })
    }
}

// ------------------------------------------------------------------------------------------------------------
// PartOut_NNN.obi4

/// Why a particle was excluded (`Motive` array of PartOut, spec §5.5).
pub const MOTIVE_POSITION: u8 = 1;
pub const MOTIVE_DENSITY: u8 = 2;
pub const MOTIVE_MOVEMENT: u8 = 3;

/// Particles excluded during one PART (an appended `PART_NNNN` item of PartOut).
#[derive(Debug, Clone, PartialEq)]
pub struct PartOutBlock {
    pub cpart: u32,
    pub time: f64,
    pub idp: Vec<u32>,
    pub pos: Vec<[f64; 3]>,
    pub vel: Vec<[f32; 3]>,
    pub rhop: Vec<f32>,
    /// 1 position out of domain, 2 density out of range, 3 excessive movement.
    pub motive: Vec<u8>,
}

/// `PartOut_NNN.obi4` (spec §5.5). A file with no exclusions holds only the root item.
#[derive(Debug, Clone, PartialEq)]
pub struct PartOut {
    pub root: Item,
    pub block: u32,
    pub rhop_min: f64,
    pub rhop_max: f64,
    pub parts: Vec<PartOutBlock>,
}

impl PartOut {
    pub fn read(path: impl AsRef<Path>) -> Result<PartOut> {
        let path = path.as_ref();
        let file = path.display().to_string();
        let f = bi4::read_file(path, Some(CODE_OUT))?;
        let mut items = f.items.into_iter();
        let root = items
            .next()
            .ok_or_else(|| content(&file, "no root item".into()))?;
        let g = Get {
            file: &file,
            item: &root,
        };
        let (block, rhop_min, rhop_max) = (
            g.opt(|i| i.get_u32("Block"), 0),
            g.opt(|i| i.get_f64("RhopMin"), 0.0),
            g.opt(|i| i.get_f64("RhopMax"), 0.0),
        );
        let parts = items
            .map(|mut it| {
                let mut arrays = Arrays {
                    file: &file,
                    item: it.name.clone(),
                    list: std::mem::take(&mut it.arrays),
                };
                let g = Get {
                    file: &file,
                    item: &it,
                };
                let nout = g.u32("Nout")?;
                let b = PartOutBlock {
                    cpart: g.u32("Cpart")?,
                    time: g.f64("TimeStep")?,
                    idp: arrays.idp()?,
                    pos: arrays.pos()?,
                    vel: arrays.f32x3("Vel")?,
                    rhop: arrays.f32s("Rhop")?,
                    motive: match arrays.take("Motive") {
                        Some(ArrayData::Uchar(v)) => v,
                        other => return Err(arrays.wrong("Motive", "a Uchar array", other)),
                    },
                };
                for (name, len) in [
                    ("Idp", b.idp.len()),
                    ("Pos", b.pos.len()),
                    ("Vel", b.vel.len()),
                    ("Rhop", b.rhop.len()),
                    ("Motive", b.motive.len()),
                ] {
                    g.check_len(name, len, nout)?;
                }
                Ok(b)
            })
            .collect::<Result<_>>()?;
        Ok(PartOut {
            block,
            rhop_min,
            rhop_max,
            parts,
            root,
        })
    }

    /// Total number of excluded particles in this file.
    pub fn count(&self) -> usize {
        self.parts.iter().map(|p| p.idp.len()).sum()
    }
}

// ------------------------------------------------------------------------------------------------------------
// Lookup helpers producing errors that name the file, the item and the value

fn content(file: &str, msg: String) -> Bi4Error {
    Bi4Error::Content {
        file: file.into(),
        msg,
    }
}

struct Get<'a> {
    file: &'a str,
    item: &'a Item,
}

impl Get<'_> {
    fn missing(&self, name: &str, want: &str) -> Bi4Error {
        let found = self
            .item
            .value(name)
            .map_or("no such value".to_string(), |v| {
                format!("a {} value", v.type_name())
            });
        content(
            self.file,
            format!(
                "item {:?}: {name:?} should be {want}, found {found}",
                self.item.name
            ),
        )
    }

    fn req<T>(&self, name: &str, want: &str, get: impl Fn(&Item) -> Option<T>) -> Result<T> {
        get(self.item).ok_or_else(|| self.missing(name, want))
    }

    /// An optional value: absent gives `default`.
    fn opt<T>(&self, get: impl Fn(&Item) -> Option<T>, default: T) -> T {
        get(self.item).unwrap_or(default)
    }

    fn opt_text(&self, name: &str) -> String {
        self.item.get_text(name).unwrap_or_default().to_string()
    }

    fn text(&self, name: &str) -> Result<String> {
        self.req(name, "a Text value", |i| {
            i.get_text(name).map(str::to_string)
        })
    }
    fn bool(&self, name: &str) -> Result<bool> {
        self.req(name, "a Bool value", |i| i.get_bool(name))
    }
    fn u32(&self, name: &str) -> Result<u32> {
        self.req(name, "an unsigned 32-bit value", |i| i.get_u32(name))
    }
    fn u64(&self, name: &str) -> Result<u64> {
        self.req(name, "an unsigned integer value", |i| i.get_u64(name))
    }
    fn f64(&self, name: &str) -> Result<f64> {
        self.req(name, "a Double value", |i| i.get_f64(name))
    }
    fn f64x3(&self, name: &str) -> Result<[f64; 3]> {
        self.req(name, "a Double3 value", |i| i.get_f64x3(name))
    }

    fn check_len(&self, what: &str, len: usize, expected: u32) -> Result<()> {
        if len as u64 != u64::from(expected) {
            return Err(content(
                self.file,
                format!(
                    "item {:?}: {what} has {len} elements, expected {expected}",
                    self.item.name
                ),
            ));
        }
        Ok(())
    }
}

/// The arrays of one PART item, moved out one by one (so multi-MB particle arrays are never copied).
struct Arrays<'a> {
    file: &'a str,
    item: String,
    list: Vec<Array>,
}

impl Arrays<'_> {
    fn take(&mut self, name: &str) -> Option<ArrayData> {
        let i = self.list.iter().position(|a| a.name == name)?;
        Some(self.list.remove(i).data)
    }

    fn wrong(&self, name: &str, want: &str, found: Option<ArrayData>) -> Bi4Error {
        let found = found.map_or("no such array".to_string(), |d| {
            format!("a {} array", d.type_name())
        });
        content(
            self.file,
            format!(
                "item {:?}: array {name:?} should be {want}, found {found}",
                self.item
            ),
        )
    }

    /// `Idp` (Uint), or `Idpd` (Ullong) when every id fits in u32.
    fn idp(&mut self) -> Result<Vec<u32>> {
        match self.take("Idp") {
            Some(ArrayData::Uint(v)) => Ok(v),
            None => match self.take("Idpd") {
                Some(ArrayData::Ullong(v)) => v
                    .into_iter()
                    .map(|id| {
                        u32::try_from(id).map_err(|_| {
                            content(
                                self.file,
                                format!("item {:?}: Idpd {id} exceeds u32", self.item),
                            )
                        })
                    })
                    .collect(),
                other => Err(self.wrong("Idp", "a Uint array (or Idpd Ullong)", other)),
            },
            other => Err(self.wrong("Idp", "a Uint array", other)),
        }
    }

    /// `Posd` (Double3) or `Pos` (Float3, widened).
    fn pos(&mut self) -> Result<Vec<[f64; 3]>> {
        match self.take("Posd") {
            Some(ArrayData::Double3(v)) => Ok(v),
            None => match self.take("Pos") {
                Some(ArrayData::Float3(v)) => Ok(v.into_iter().map(|p| p.map(f64::from)).collect()),
                other => Err(self.wrong("Pos", "a Float3 array (or Posd Double3)", other)),
            },
            other => Err(self.wrong("Posd", "a Double3 array", other)),
        }
    }

    fn f32x3(&mut self, name: &str) -> Result<Vec<[f32; 3]>> {
        match self.take(name) {
            Some(ArrayData::Float3(v)) => Ok(v),
            other => Err(self.wrong(name, "a Float3 array", other)),
        }
    }

    fn f32s(&mut self, name: &str) -> Result<Vec<f32>> {
        match self.take(name) {
            Some(ArrayData::Float(v)) => Ok(v),
            other => Err(self.wrong(name, "a Float array", other)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::testutil::{files_in, runs_dir, scratch_dir, shared_dir};
    use std::path::PathBuf;

    /// Attribute `attr` of the first element whose text starts with `start` (e.g. `<particles np=`).
    fn xml_attr(xml: &str, start: &str, attr: &str) -> Option<String> {
        let el = &xml[xml.find(start)?..];
        let el = &el[..el.find('>')?];
        let key = format!(" {attr}=\"");
        let v = &el[el.find(&key)? + key.len()..];
        Some(v[..v.find('"')?].to_string())
    }

    fn xml_u64(xml: &str, start: &str, attr: &str) -> u64 {
        xml_attr(xml, start, attr).map_or(0, |s| s.parse().unwrap())
    }

    /// (Case.bi4, the GenCase XML written next to it) for every reference run and corpus case.
    fn gencase_pairs() -> Vec<(PathBuf, PathBuf)> {
        let mut dirs = Vec::new();
        if let Some(runs) = runs_dir() {
            dirs.extend(
                files_in(&runs, |_| true)
                    .into_iter()
                    .map(|r| r.join("gencase")),
            );
        }
        if let Some(s) = shared_dir() {
            dirs.extend(files_in(&s.join("refdata/gencase-corpus"), |_| true));
        }
        dirs.iter()
            .flat_map(|d| files_in(d, |n| n.ends_with(".bi4")))
            .map(|b| (b.clone(), b.with_extension("xml")))
            .filter(|(_, x)| x.is_file())
            .collect()
    }

    #[test]
    fn case_files_match_their_gencase_xml() {
        let pairs = gencase_pairs();
        if pairs.is_empty() {
            return;
        }
        assert!(
            pairs.len() >= 15,
            "only {} Case.bi4 files found",
            pairs.len()
        );
        for (bi4, xml) in &pairs {
            let name = bi4.display();
            let p = PartData::read(bi4).unwrap_or_else(|e| panic!("{e}"));
            let x = std::fs::read_to_string(xml).unwrap();
            let (np, nb, nbf) = (
                xml_u64(&x, "<particles np=", "np"),
                xml_u64(&x, "<particles np=", "nb"),
                xml_u64(&x, "<particles np=", "nbf"),
            );
            let h = &p.header;
            assert_eq!(h.case_np, np, "{name}");
            assert_eq!(h.case_nfixed, nbf, "{name}");
            assert_eq!(
                h.case_nmoving,
                xml_u64(&x, "<moving count=", "count"),
                "{name}"
            );
            assert_eq!(
                h.case_nfloat,
                xml_u64(&x, "<floating count=", "count"),
                "{name}"
            );
            assert_eq!(h.case_nfluid, np - nb, "{name}");
            assert_eq!(p.npok() as u64, np, "{name}: GenCase writes every particle");
            assert_eq!((p.cpart, p.time, p.step), (0, 0.0, 0), "{name}");
            assert_eq!(h.symmetry, None, "{name}: GenCase does not write Symmetry");
            // Ids are a permutation of 0..np.
            let mut ids = p.idp.clone();
            ids.sort_unstable();
            assert!(
                ids.iter().enumerate().all(|(i, &id)| id as usize == i),
                "{name}: Idp is not 0..np"
            );
            // The particle bounding box equals the summary's posmin/posmax (printed with few digits).
            let pos_xml = &x[x.find("<positions").unwrap()..];
            for (k, axis) in ["x", "y", "z"].into_iter().enumerate() {
                let lo: f64 = xml_attr(pos_xml, "<posmin", axis).unwrap().parse().unwrap();
                let hi: f64 = xml_attr(pos_xml, "<posmax", axis).unwrap().parse().unwrap();
                let min = p.pos.iter().map(|q| q[k]).fold(f64::INFINITY, f64::min);
                let max = p.pos.iter().map(|q| q[k]).fold(f64::NEG_INFINITY, f64::max);
                let tol = 1e-5 * (1.0 + lo.abs().max(hi.abs()));
                assert!(
                    (min - lo).abs() < tol && (max - hi).abs() < tol,
                    "{name} {axis}: [{min},{max}] vs [{lo},{hi}]"
                );
            }
            assert!(
                p.rhop
                    .iter()
                    .all(|r| (r - h.rhop0 as f32).abs() < 0.2 * h.rhop0 as f32),
                "{name}: Rhop"
            );
        }
    }

    #[test]
    fn case_and_part_files_rewrite_byte_identical() {
        let Some(runs) = runs_dir() else { return };
        let dir = scratch_dir("partrw");
        let cases = [
            ("dambreak2d_val_dp001/gencase/CaseDambreakVal2D.bi4", true),
            ("dambreak2d_val_dp001/run/data/Part_0025.bi4", false),
            ("dambreak2d_val_dp001/run/data/Part_0150.bi4", false),
            ("nn_poiseuille/run/data/Part_0100.bi4", false),
            ("dambreak3d_dp002/run/data/Part_0010.bi4", false),
        ];
        let mut files: Vec<(PathBuf, bool)> =
            cases.iter().map(|(f, d)| (runs.join(f), *d)).collect();
        if let Some(s) = shared_dir() {
            // Carries an extra BoundNor array covering only the boundary particles.
            files.push((
                s.join("refdata/gencase-corpus/25_INLVaneShear/VaneShear.bi4"),
                true,
            ));
        }
        for (src, pos_double) in files.iter().filter(|(f, _)| f.is_file()) {
            let p = PartData::read(src).unwrap();
            let out = dir.join("out.bi4");
            write_part(&out, p.clone(), *pos_double).unwrap();
            assert!(
                std::fs::read(&out).unwrap() == std::fs::read(src).unwrap(),
                "{}: rewrite differs",
                src.display()
            );
        }
        std::fs::remove_dir_all(dir).ok();
    }

    #[test]
    fn solver_part_files_hold_known_facts() {
        let Some(runs) = runs_dir() else { return };
        let p = PartData::read(runs.join("dambreak2d_val_dp001/run/data/Part_0025.bi4")).unwrap();
        assert_eq!(p.cpart, 25);
        assert!((p.time - 0.2500167).abs() < 1e-7, "{}", p.time);
        assert_eq!(p.step, 7912);
        assert_eq!(p.header.symmetry, Some(false));
        assert_eq!(p.header.case_name, "CaseDambreakVal2D");
        assert!(p.header.data2d);
        assert_eq!(
            p.extra_values.first().map(|(n, _)| n.as_str()),
            Some("NpTotal")
        );
        // 2D: every particle sits on y = Data2dPosY.
        assert!(p.pos.iter().all(|q| q[1] == p.header.data2d_posy));
        let last =
            PartData::read(runs.join("dambreak2d_val_dp001/run/data/Part_0150.bi4")).unwrap();
        assert_eq!(
            (last.npok(), last.nout),
            (20588, 0),
            "21001 - 413 excluded; Nout counts only the last interval"
        );
        assert!((last.time - 1.5000047).abs() < 1e-6);

        // Every solver Part file: header counts equal the GenCase XML, the file index equals Cpart.
        for run in files_in(&runs, |_| true) {
            let Some(xml) = files_in(&run.join("gencase"), |n| n.ends_with(".xml")).pop() else {
                continue;
            };
            let np = xml_u64(
                &std::fs::read_to_string(xml).unwrap(),
                "<particles np=",
                "np",
            );
            for f in files_in(&run.join("run/data"), |n| {
                n.starts_with("Part_0") && n.ends_with(".bi4")
            }) {
                let p = PartData::read(&f).unwrap();
                let stem = f.file_stem().unwrap().to_str().unwrap();
                assert_eq!(format!("Part_{:04}", p.cpart), stem);
                assert_eq!(p.header.case_np, np, "{}", f.display());
                assert!(p.npok() as u64 <= np, "{}", f.display());
                assert!(p.idp.iter().all(|&id| u64::from(id) < np));
            }
        }
    }

    #[test]
    fn part_head_blocks_add_up() {
        let Some(runs) = runs_dir() else { return };
        let h = PartHead::read(runs.join("dambreak2d_val_dp001/run/data/Part_Head.ibi4")).unwrap();
        assert_eq!(h.fmt_version, 180324);
        assert_eq!(h.case_np, 21001);
        assert_eq!(h.rhop0, 1000.0);
        assert_eq!(h.gravity, [0.0, 0.0, -9.81f32 as f64]);
        let blocks: Vec<(&str, u32, u32)> = h
            .mk_blocks
            .iter()
            .map(|b| (b.kind.as_str(), b.mk, b.count))
            .collect();
        assert_eq!(blocks, [("Fixed", 10, 1001), ("Fluid", 1, 20000)]);
        for run in ["dambreak3d_dp002", "nn_poiseuille"] {
            let h = PartHead::read(runs.join(run).join("run/data/Part_Head.ibi4")).unwrap();
            assert_eq!(
                h.mk_blocks.iter().map(|b| u64::from(b.count)).sum::<u64>(),
                h.case_np,
                "{run}"
            );
            // The same constants as the Part files of the run.
            let part = files_in(&runs.join(run).join("run/data"), |n| {
                n.starts_with("Part_0")
            })
            .remove(0);
            let p = PartData::read(part).unwrap();
            assert_eq!(
                (h.dp, h.h, h.b, h.rhop0),
                (p.header.dp, p.header.h, p.header.b, p.header.rhop0),
                "{run}"
            );
        }
        assert!(
            PartHead::read(runs.join("dambreak2d_val_dp001/run/data/PartInfo.ibi4")).is_err(),
            "wrong file code"
        );
    }

    #[test]
    fn part_info_lists_every_output() {
        let Some(runs) = runs_dir() else { return };
        let data = runs.join("dambreak2d_val_dp001/run/data");
        let info = PartInfo::read(data.join("PartInfo.ibi4")).unwrap();
        assert_eq!(info.parts.len(), 151);
        assert!(info
            .parts
            .iter()
            .enumerate()
            .all(|(i, e)| e.cpart as usize == i));
        assert!(info
            .parts
            .windows(2)
            .all(|w| w[1].time > w[0].time && w[1].step > w[0].step));
        // Cross-check against the Part files that were kept.
        for f in files_in(&data, |n| n.starts_with("Part_0")) {
            let p = PartData::read(&f).unwrap();
            let e = &info.parts[p.cpart as usize];
            assert_eq!(
                (e.time, e.step, e.npok, e.nout),
                (p.time, p.step, p.npok() as u32, p.nout),
                "{}",
                f.display()
            );
        }
        // Nout is per interval: each PART loses exactly its Nout particles.
        assert!(info
            .parts
            .windows(2)
            .all(|w| w[0].npok - w[1].npok == w[1].nout));
        assert_eq!(info.parts.iter().map(|e| e.nout).sum::<u32>(), 413);
        let nn = PartInfo::read(runs.join("nn_poiseuille/run/data/PartInfo.ibi4")).unwrap();
        assert_eq!(nn.parts.len(), 101);
    }

    #[test]
    fn part_out_holds_the_excluded_particles() {
        let Some(runs) = runs_dir() else { return };
        let data = runs.join("dambreak2d_val_dp001/run/data");
        let out = PartOut::read(data.join("PartOut_000.obi4")).unwrap();
        assert_eq!(out.count(), 413);
        assert_eq!((out.rhop_min, out.rhop_max), (700.0, 1300.0));
        assert!(out
            .parts
            .iter()
            .flat_map(|p| &p.motive)
            .all(|m| (MOTIVE_POSITION..=MOTIVE_MOVEMENT).contains(m)));
        // Excluded ids are fluid ids (>= CaseNfixed = 1001), distinct, and absent from the last Part file.
        let last = PartData::read(data.join("Part_0150.bi4")).unwrap();
        let alive: std::collections::HashSet<u32> = last.idp.iter().copied().collect();
        let mut gone: Vec<u32> = out
            .parts
            .iter()
            .flat_map(|p| p.idp.iter().copied())
            .collect();
        assert!(gone.iter().all(|id| *id >= 1001 && !alive.contains(id)));
        gone.sort_unstable();
        gone.dedup();
        assert_eq!(gone.len(), 413);
        // Each block matches the PartInfo entry of its PART.
        let info = PartInfo::read(data.join("PartInfo.ibi4")).unwrap();
        for b in &out.parts {
            let e = &info.parts[b.cpart as usize];
            assert_eq!(
                (e.nout, e.time),
                (b.idp.len() as u32, b.time),
                "PART {}",
                b.cpart
            );
        }
        let empty = PartOut::read(runs.join("nn_poiseuille/run/data/PartOut_000.obi4")).unwrap();
        assert_eq!(empty.count(), 0);
    }

    #[test]
    fn synthetic_part_round_trip_and_length_checks() {
        let mut p = PartData {
            header: PartHeader {
                case_name: "T".into(),
                dp: 0.1,
                case_np: 2,
                case_nfluid: 2,
                symmetry: Some(true),
                ..Default::default()
            },
            cpart: 7,
            time: 0.5,
            idp: vec![1, 0],
            pos: vec![[0.1, 0.2, 0.3], [1.0, 2.0, 3.0]],
            vel: vec![[1.0; 3], [2.0; 3]],
            rhop: vec![1000.0, 1001.0],
            extra: vec![Array::new("Mass", ArrayData::Float(vec![1.0, 2.0]))],
            ..Default::default()
        };
        let dir = scratch_dir("partsyn");
        let f = dir.join("Part_0007.bi4");
        write_part(&f, p.clone(), true).unwrap();
        let back = PartData::read(&f).unwrap();
        assert_eq!(back, p);
        assert!(read_file_root_names(&f).contains(&"PART_0007".to_string()));
        // Float positions: what comes back is the f32 rounding.
        write_part(&f, p.clone(), false).unwrap();
        assert_eq!(
            PartData::read(&f).unwrap().pos[0],
            [0.1f32 as f64, 0.2f32 as f64, 0.3f32 as f64]
        );
        p.rhop.pop();
        assert!(matches!(
            write_part(&f, p.clone(), true),
            Err(Bi4Error::Encode { .. })
        ));
        std::fs::remove_dir_all(dir).ok();
    }

    fn read_file_root_names(f: &Path) -> Vec<String> {
        bi4::read_file(f, Some(CODE_PART)).unwrap().items[0]
            .items
            .iter()
            .map(|i| i.name.clone())
            .collect()
    }

    #[test]
    fn missing_arrays_are_reported_by_name() {
        let mut root = PartData {
            idp: vec![0],
            pos: vec![[0.0; 3]],
            vel: vec![[0.0; 3]],
            rhop: vec![1.0],
            ..Default::default()
        }
        .into_item(false)
        .unwrap();
        root.items[0].arrays.retain(|a| a.name != "Vel");
        let f = Bi4File {
            code: CODE_PART.into(),
            little_endian: true,
            items: vec![root],
        };
        let e = PartData::from_file(f, "x.bi4").unwrap_err().to_string();
        assert!(
            e.contains("x.bi4") && e.contains("\"Vel\"") && e.contains("PART_0000"),
            "{e}"
        );
    }
}
