//! From painted cells to particles: mk blocks in DualSPHysics' id order (fixed, moving,
//! floating, fluid; ascending mk within each), particle order inside a block, the resolved
//! constants, and the initial density and velocity.
//!
//! Every rule here was read off real GenCase v5.4 output (the gencase-corpus and dsph-runs
//! Case.bi4 files, bit for bit); each says which case shows it.

use std::collections::BTreeMap;

use glam::DVec3;

use crate::case::commands::{Geometry, MkSel};
use crate::case::constants::{FluidExtent, RhopGradient};
use crate::case::{Case, CaseError, Constants, Initial};
use crate::particles::{BlockKind, MkBlock, ParticleSet};

use super::lattice::{Canvas, CellMk, Lattice};

/// The gravity axis and which way is up along it (GenCase measures depth along gravity:
/// corpus 25 has g along -y, the Poiseuille case along +x).
struct Up {
    axis: usize,
    sign: i64,
}

impl Up {
    fn of(g: DVec3) -> Up {
        let a = g.abs();
        let axis = if a.z >= a.x && a.z >= a.y { 2 } else if a.x >= a.y { 0 } else { 1 };
        Up { axis, sign: if g[axis] > 0.0 { -1 } else { 1 } }
    }
    /// Height of a cell in cells (larger is higher).
    fn height(&self, c: [usize; 3]) -> i64 {
        self.sign * c[self.axis] as i64
    }
    /// The cell one step up, if inside the lattice.
    fn above(&self, lat: &Lattice, c: [usize; 3]) -> Option<[usize; 3]> {
        let v = c[self.axis] as i64 + self.sign;
        (v >= 0 && v < lat.n[self.axis] as i64).then(|| {
            let mut d = c;
            d[self.axis] = v as usize;
            d
        })
    }
    /// Column key: the two lattice coordinates across gravity.
    fn column(&self, c: [usize; 3]) -> (usize, usize) {
        match self.axis {
            0 => (c[1], c[2]),
            1 => (c[0], c[2]),
            _ => (c[0], c[1]),
        }
    }
}

/// GenCase's automatic depth (`hswl auto`). Each water cell has a run along every axis: the
/// consecutive water cells (any fluid mk) through it, one cell longer where a boundary
/// particle sits right after the run's upper end; the depth is the largest, over water cells,
/// of the length of the vector of those runs (in metres) each scaled by gravity's direction
/// cosine on its axis. With gravity along -z that is the tallest column of water; a tilted
/// gravity adds the rows' share. Cells, not positions: (zmax - zmin) in double misses B by an
/// ulp in corpus 07, 32, 38, 45.
///
/// Read off the real GenCase v5.4 on probes of a fluid box at dp 0.1
/// (compat-tests/data/gencase_probes/depth, README there). Gravity along -z: two boxes side
/// by side at different heights give the taller one's height, not the overall range (1 m,
/// not 2 m); a void row through the box splits it (0.4 m); a boundary row over its top row
/// gives 1 m and one under its bottom row 0.9 m; a boundary row through the middle 0.5 m (the
/// lower half's 0.4 m and the boundary cell on it). Gravity (0.855, 0, -9.773): a w x h box
/// gives sqrt((w gx)^2 + (h gz)^2)/|g| (w/h from 0.5 to 4, exactly proportional to h), a void
/// column splits the rows, a boundary column after the rows' +x end lengthens them and one
/// before their start does not; a wide thin box beside a 1 x 1 one does not combine with it.
/// The liquid-gas examples' tanks, closed at the top, are why the boundary cell matters (v50
/// CaseDambreak_LiquidGas: 0.996 m for fluid at -0.496..0.496 m), the open channel's tilted
/// gravity why the rows do (v50/v52 CaseOpenChannel_Re100: 1.18352 m for 8 x 0.96 m of water).
#[derive(Default)]
struct Depth {
    /// Every particle cell and whether it is water.
    cells: Vec<([usize; 3], bool)>,
}

impl Depth {
    fn add(&mut self, c: [usize; 3], water: bool) {
        self.cells.push((c, water));
    }

    /// The depth in metres for gravity `g` on a lattice of spacing `dp`; None without water.
    fn metres(mut self, g: DVec3, dp: f64) -> Option<f64> {
        // One entry per cell; water wins where a free particle shares a lattice cell.
        self.cells.sort_unstable_by(|a, b| a.0.cmp(&b.0).then(b.1.cmp(&a.1)));
        self.cells.dedup_by_key(|e| e.0);
        let unit = g / g.length();
        let mut sq = vec![0.0f64; self.cells.len()];
        let mut order: Vec<usize> = (0..self.cells.len()).collect();
        for axis in (0..3).filter(|&a| unit[a] != 0.0) {
            let (p, q) = ((axis + 1) % 3, (axis + 2) % 3);
            let key = |k: usize| {
                let c = self.cells[k].0;
                (c[p], c[q], c[axis])
            };
            order.sort_unstable_by_key(|&k| key(k));
            let mut i = 0;
            while i < order.len() {
                if !self.cells[order[i]].1 {
                    i += 1;
                    continue;
                }
                let start = i;
                let next_to = |a: usize, b: usize| {
                    let (ka, kb) = (key(order[a]), key(order[b]));
                    ka.0 == kb.0 && ka.1 == kb.1 && kb.2 == ka.2 + 1
                };
                while i + 1 < order.len() && self.cells[order[i + 1]].1 && next_to(i, i + 1) {
                    i += 1;
                }
                let lid = i + 1 < order.len() && next_to(i, i + 1);
                let run = (key(order[i]).2 - key(order[start]).2) as f64 + if lid { 1.0 } else { 0.0 };
                let part = run * dp * unit[axis];
                for &k in &order[start..=i] {
                    sq[k] += part * part;
                }
                i += 1;
            }
        }
        self.cells.iter().zip(&sq).filter(|(c, _)| c.1).map(|(_, &v)| v.sqrt()).reduce(f64::max)
    }
}

/// The order of particles inside a block: axes from slowest to fastest, each ascending or
/// descending. GenCase's default is x, y, z ascending (ids run up each column);
/// `<mkorientfluid orient="Xyz">` makes x descending (8 corpus cases).
#[derive(Clone, Copy)]
struct Orient {
    axes: [usize; 3],
    descending: [bool; 3],
}

impl Orient {
    const DEFAULT: Orient = Orient { axes: [0, 1, 2], descending: [false; 3] };

    fn parse(s: &str) -> Option<Orient> {
        let mut o = Orient::DEFAULT;
        let chars: Vec<char> = s.trim().chars().collect();
        if chars.len() != 3 {
            return None;
        }
        for (k, ch) in chars.iter().enumerate() {
            o.axes[k] = match ch.to_ascii_lowercase() {
                'x' => 0,
                'y' => 1,
                'z' => 2,
                _ => return None,
            };
            o.descending[k] = ch.is_ascii_uppercase();
        }
        let mut seen = o.axes;
        seen.sort();
        (seen == [0, 1, 2]).then_some(o)
    }

    fn key(&self, lat: &Lattice, c: [usize; 3]) -> [i64; 3] {
        let mut k = [0i64; 3];
        for s in 0..3 {
            let a = self.axes[s];
            let v = c[a] as i64;
            k[s] = if self.descending[s] { lat.n[a] as i64 - 1 - v } else { v };
        }
        k
    }
}

/// How close (in dp) to a free-drawn particle a lattice particle may be.
const FREE_CLEARANCE: f64 = 0.75;

fn free_key(p: DVec3, dp: f64) -> [i64; 3] {
    [(p.x / dp).floor() as i64, (p.y / dp).floor() as i64, (p.z / dp).floor() as i64]
}

pub fn collect(case: &Case, geo: &Geometry, canvas: &Canvas) -> Result<(ParticleSet, Constants), CaseError> {
    let lat = &canvas.lat;
    let moving = case.motion.moving_mkbounds();
    let floating: Vec<u16> = case.floatings.iter().flat_map(|f| f.mkbounds.iter().copied()).collect();
    let kind_of = |m: CellMk| match m {
        CellMk::Fluid(_) => BlockKind::Fluid,
        CellMk::Bound(mk) if floating.contains(&mk) => BlockKind::Floating,
        CellMk::Bound(mk) if moving.contains(&mk) => BlockKind::Moving,
        CellMk::Bound(_) => BlockKind::Fixed,
    };
    let mktype = |m: CellMk| match m {
        CellMk::Fluid(k) | CellMk::Bound(k) => k,
    };
    let mut groups: BTreeMap<(BlockKind, u16), Vec<usize>> = BTreeMap::new();
    // Lattice particles closer than 0.75 dp to a free-drawn particle are dropped (GenCase's
    // "Updating grid-points with free-particles"; 48: the water cells GenCase removed next
    // to the free-drawn beach are at most 0.7454 dp from it, those it kept at least 0.7524).
    let mut free_grid: std::collections::HashMap<[i64; 3], Vec<DVec3>> = std::collections::HashMap::new();
    for &(p, _) in &canvas.free {
        free_grid.entry(free_key(p, lat.dp)).or_default().push(p);
    }
    let near_free = |p: DVec3| -> bool {
        let k = free_key(p, lat.dp);
        (-1..=1).any(|dx| {
            (-1..=1).any(|dy| {
                (-1..=1).any(|dz| {
                    free_grid.get(&[k[0] + dx, k[1] + dy, k[2] + dz]).is_some_and(|v| v.iter().any(|q| (*q - p).length() < FREE_CLEARANCE * lat.dp))
                })
            })
        })
    };
    for i in 0..lat.n[0] {
        for j in 0..lat.n[1] {
            for k in 0..lat.n[2] {
                let c = lat.index(i, j, k);
                if !canvas.is_particle(canvas.cells[c]) || (!free_grid.is_empty() && near_free(lat.pos([i, j, k]))) {
                    continue;
                }
                if let Some(m) = canvas.mk_of(canvas.cells[c]) {
                    groups.entry((kind_of(m), mktype(m))).or_default().push(c);
                }
            }
        }
    }
    // Free-drawn particles (freedraw.rs), each with its nearest cell (clamped to the lattice)
    // for the depth and density rules, which work in cells. Inside a block they come after
    // the lattice cells, ordered by that cell (x slowest, z fastest) then by position:
    // GenCase's own order of ties is not reproduced (freedraw.rs).
    let nearest = |p: DVec3| -> usize {
        let mut c = [0usize; 3];
        for a in 0..3 {
            let k = lat.snap(a, p[a]).max(0.0).min(lat.n[a].max(1) as f64 - 1.0);
            c[a] = if lat.data2d && a == 1 { 0 } else { k as usize };
        }
        lat.index(c[0], c[1], c[2])
    };
    let mut free_groups: BTreeMap<(BlockKind, u16), Vec<(DVec3, usize)>> = BTreeMap::new();
    for &(p, m) in &canvas.free {
        free_groups.entry((kind_of(m), mktype(m))).or_default().push((p, nearest(p)));
    }
    for v in free_groups.values_mut() {
        v.sort_by(|a, b| {
            let (ca, cb) = (lat.coords(a.1), lat.coords(b.1));
            ca.cmp(&cb).then(a.0.x.total_cmp(&b.0.x)).then(a.0.y.total_cmp(&b.0.y)).then(a.0.z.total_cmp(&b.0.z))
        });
    }
    for k in free_groups.keys() {
        groups.entry(*k).or_default();
    }
    let mkc = case.mkconfig;
    for (kind, mk) in groups.keys() {
        let fluid = *kind == BlockKind::Fluid;
        let limit = if fluid { mkc.fluidcount } else { mkc.boundcount };
        if *mk >= limit {
            return Err(CaseError::Io(format!(
                "{}: {} {mk} is not below <mkconfig> {}count={limit}",
                case.file.display(),
                if fluid { "mkfluid" } else { "mkbound" },
                if fluid { "fluid" } else { "bound" }
            )));
        }
    }
    for (&(kind, mk), cells) in groups.iter_mut() {
        let orient = if kind == BlockKind::Fluid { case.mkconfig_orient.fluid.get(&mk) } else { case.mkconfig_orient.bound.get(&mk) };
        if let Some(s) = orient {
            let o = Orient::parse(s).ok_or_else(|| CaseError::Io(format!("{}: mkorient orient=\"{s}\" is not a permutation of x, y, z", case.file.display())))?;
            cells.sort_by_key(|&c| o.key(lat, lat.coords(c)));
        } else {
            debug_assert!(cells.windows(2).all(|w| Orient::DEFAULT.key(lat, lat.coords(w[0])) < Orient::DEFAULT.key(lat, lat.coords(w[1]))));
        }
    }

    let up = Up::of(case.ctes.gravity);
    // Floating bodies are part of the water column when the density follows it (rhopgradient
    // 2; corpus 18: depth 0.54 m to the body's top, while 42 with rhopgradient 3 gives 0.43 m).
    let with_floating = case.ctes.rhopgradient == RhopGradient::WaterColumn && !floating.is_empty();
    let mut depth = Depth::default();
    let mut ps = ParticleSet::default();
    let mut cell_of: Vec<usize> = Vec::new();
    for (&(kind, mk), cells) in &groups {
        let first = if kind == BlockKind::Fluid { mkc.mkfluidfirst() } else { mkc.mkboundfirst() };
        let block = ps.blocks.len() as u16;
        ps.blocks.push(MkBlock {
            kind,
            mktype: mk,
            mk: mk + first,
            begin: ps.pos.len() as u64,
            count: 0,
            refmotion: if kind == BlockKind::Moving { moving.iter().position(|m| *m == mk).map(|i| i as u32) } else { None },
        });
        // Body-centred lattice (`<lattice bound|fluid="2">`): each node gives two particles, a
        // quarter dp below and above it on every axis, in that order, so counts double
        // (corpus 39: 32,300 cells give GenCase's 64,600 fixed particles; positions from the
        // GenCase .bi4 of probe P3D_L2, compat-tests/data/floating2d/probes).
        let bcc = if kind == BlockKind::Fluid { case.ctes.lattice_fluid_bcc } else { case.ctes.lattice_bound_bcc };
        let quarter = if lat.data2d { DVec3::new(0.25, 0.0, 0.25) } else { DVec3::splat(0.25) } * lat.dp;
        for &c in cells {
            let cc = lat.coords(c);
            depth.add(cc, kind == BlockKind::Fluid || (with_floating && kind == BlockKind::Floating));
            let p = lat.pos(cc);
            for q in if bcc { vec![p - quarter, p + quarter] } else { vec![p] } {
                ps.idp.push(ps.pos.len() as u32);
                ps.pos.push(q.to_array());
                ps.block.push(block);
                cell_of.push(c);
            }
        }
        for &(p, c) in free_groups.get(&(kind, mk)).map(Vec::as_slice).unwrap_or(&[]) {
            depth.add(lat.coords(c), kind == BlockKind::Fluid || (with_floating && kind == BlockKind::Floating));
            ps.idp.push(ps.pos.len() as u32);
            ps.pos.push(p.to_array());
            ps.block.push(block);
            cell_of.push(c);
        }
        let b = ps.blocks.last_mut().expect("just pushed");
        b.count = ps.pos.len() as u64 - b.begin;
    }
    let n = ps.pos.len();
    // Grown by pushes: up to twice the particles' size, which the run would carry to its end.
    ps.idp.shrink_to_fit();
    ps.pos.shrink_to_fit();
    ps.block.shrink_to_fit();
    ps.vel = vec![[0.0; 3]; n];
    let ext = depth.metres(case.ctes.gravity, geo.dp).map(|d| FluidExtent { zmin: 0.0, zmax: d });
    let ctes = Constants::resolve(&case.ctes, geo.dp, geo.data2d, geo.pointmin.y, ext);
    ps.rhop = vec![ctes.rhop0 as f32; n];
    let fluid_of = |ps: &ParticleSet, i: usize, mk: Option<u16>| {
        let b = &ps.blocks[ps.block[i] as usize];
        b.kind == BlockKind::Fluid && mk.map_or(true, |m| b.mktype == m)
    };
    match case.ctes.rhopgradient {
        RhopGradient::Uniform => {}
        RhopGradient::WaterColumn => column_density(canvas, &up, &ctes, &mut ps, &cell_of, None, !floating.is_empty(), &floating),
        RhopGradient::MaxHeight => {
            let top = (0..n).filter(|&i| fluid_of(&ps, i, None)).map(|i| up.height(lat.coords(cell_of[i]))).max();
            if let Some(top) = top {
                let sel: Vec<usize> = (0..n).filter(|&i| fluid_of(&ps, i, None)).collect();
                for i in sel {
                    ps.rhop[i] = hydrostatic(&ctes, (top - up.height(lat.coords(cell_of[i]))) as f64 * geo.dp);
                }
            }
        }
    }
    // In the order given, each on the state the previous ones left (GenCase v5.4: a rotation
    // after <velocity> turns the velocity too; onlypos and gradients see moved positions).
    let in_sel = |ps: &ParticleSet, i: usize, sel: &MkSel| {
        let b = &ps.blocks[ps.block[i] as usize];
        match *sel {
            MkSel::Fluid(m) => b.kind == BlockKind::Fluid && b.mktype == m,
            MkSel::Bound(m) => b.kind != BlockKind::Fluid && b.mktype == m,
            MkSel::Void => false,
        }
    };
    let inside = |p: DVec3, onlypos: &Option<(DVec3, DVec3)>| onlypos.is_none_or(|(lo, hi)| p.cmpge(lo).all() && p.cmple(hi).all());
    for init in &case.initials {
        match init {
            Initial::DensityDepth { mkfluid } => {
                column_density(canvas, &up, &ctes, &mut ps, &cell_of, Some(*mkfluid), !floating.is_empty(), &floating)
            }
            Initial::Velocity { mkfluid, vel, onlypos } => {
                for i in (0..n).filter(|&i| fluid_of(&ps, i, Some(*mkfluid))).collect::<Vec<_>>() {
                    if inside(DVec3::from_array(ps.pos[i]), onlypos) {
                        ps.vel[i] = vel.as_vec3().to_array();
                    }
                }
            }
            Initial::DensityUniform { mkfluid, rhop, onlypos } => {
                for i in (0..n).filter(|&i| fluid_of(&ps, i, Some(*mkfluid))).collect::<Vec<_>>() {
                    if inside(DVec3::from_array(ps.pos[i]), onlypos) {
                        ps.rhop[i] = *rhop as f32;
                    }
                }
            }
            Initial::DensityGradient { mkfluid, p1, r1, p2, r2 } => {
                let axis = *p2 - *p1;
                let len2 = axis.length_squared();
                for i in (0..n).filter(|&i| fluid_of(&ps, i, Some(*mkfluid))).collect::<Vec<_>>() {
                    let t = if len2 > 0.0 { ((DVec3::from_array(ps.pos[i]) - *p1).dot(axis) / len2).clamp(0.0, 1.0) } else { 0.0 };
                    ps.rhop[i] = (r1 + (r2 - r1) * t) as f32;
                }
            }
            Initial::Move { sel, d, at } => {
                for i in (0..n).filter(|&i| in_sel(&ps, i, sel)).collect::<Vec<_>>() {
                    ps.pos[i] = (DVec3::from_array(ps.pos[i]) + *d).to_array();
                }
                check_domain(&ps, geo, at)?;
            }
            Initial::RotateAxis { sel, angle, p1, p2, at } => {
                // DualSPHysics' JMatrix4::MatrixRot: a right-hand rotation by −angle about p1→p2.
                let q = glam::DQuat::from_axis_angle((*p2 - *p1).normalize(), -angle);
                for i in (0..n).filter(|&i| in_sel(&ps, i, sel)).collect::<Vec<_>>() {
                    ps.pos[i] = (*p1 + q * (DVec3::from_array(ps.pos[i]) - *p1)).to_array();
                    ps.vel[i] = (q * DVec3::from_array(ps.vel[i].map(f64::from))).as_vec3().to_array();
                }
                check_domain(&ps, geo, at)?;
            }
        }
    }
    Ok((ps, ctes))
}

/// GenCase refuses particles moved out of the case's pointmin..pointmax by the initials.
fn check_domain(ps: &ParticleSet, geo: &Geometry, at: &crate::case::Loc) -> Result<(), CaseError> {
    let (lo, hi) = (geo.pointmin, geo.pointmax);
    let out = ps.pos.iter().position(|p| {
        let p = DVec3::from_array(*p);
        let ok = |k: usize| geo.data2d && k == 1 || (p[k] >= lo[k] - 1e-9 && p[k] <= hi[k] + 1e-9);
        !(0..3).all(ok)
    });
    match out {
        None => Ok(()),
        Some(i) => Err(CaseError::bad(at.clone(), format!("particle {i} leaves the domain pointmin..pointmax ({:?}); GenCase refuses that too", ps.pos[i]))),
    }
}

/// Hydrostatic density below the top of each column (rhopgradient 2, and `densitydepth`
/// for one mk): the top is the highest fluid cell of the column (floating cells count when
/// the case has floatings: corpus 18), moved up one cell when a fixed or moving boundary
/// cell sits right on it (corpus 25 and 61). Depth is in whole cells; the top particle gets
/// exactly rho0.
#[allow(clippy::too_many_arguments)]
fn column_density(
    canvas: &Canvas,
    up: &Up,
    ctes: &Constants,
    ps: &mut ParticleSet,
    cell_of: &[usize],
    only_mk: Option<u16>,
    count_floating: bool,
    floating: &[u16],
) {
    let lat = &canvas.lat;
    let counts = |m: Option<CellMk>| match m {
        Some(CellMk::Fluid(mk)) => only_mk.map_or(true, |o| o == mk),
        Some(CellMk::Bound(mk)) => count_floating && floating.contains(&mk),
        None => false,
    };
    let mut top: BTreeMap<(usize, usize), ([usize; 3], i64)> = BTreeMap::new();
    for (idx, &code) in canvas.cells.iter().enumerate() {
        if !counts(canvas.mk_of(code)) {
            continue;
        }
        let c = lat.coords(idx);
        let h = up.height(c);
        let e = top.entry(up.column(c)).or_insert((c, h));
        if h > e.1 {
            *e = (c, h);
        }
    }
    for v in top.values_mut() {
        if let Some(a) = up.above(lat, v.0) {
            if matches!(canvas.mk_of(canvas.cells[lat.index(a[0], a[1], a[2])]), Some(CellMk::Bound(mk)) if !floating.contains(&mk)) {
                v.1 += 1;
            }
        }
    }
    for i in 0..ps.len() {
        let b = &ps.blocks[ps.block[i] as usize];
        if b.kind != BlockKind::Fluid || only_mk.is_some_and(|m| m != b.mktype) {
            continue;
        }
        let c = lat.coords(cell_of[i]);
        if let Some(&(_, t)) = top.get(&up.column(c)) {
            ps.rhop[i] = hydrostatic(ctes, (t - up.height(c)) as f64 * lat.dp);
        }
    }
}

/// Tait's density at `depth` below the free surface: rho0 (1 + rho0 |g| depth / B)^(1/gamma),
/// in double and cast once to float, as GenCase does (0 float mismatches in 20 cases).
fn hydrostatic(c: &Constants, depth: f64) -> f32 {
    if c.b == 0.0 {
        return c.rhop0 as f32;
    }
    let g = c.gravity.length();
    (c.rhop0 * (1.0 + c.rhop0 * g * depth.max(0.0) / c.b).powf(1.0 / c.gamma)) as f32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn orient_parses_and_orders() {
        let lat = Lattice::new(1.0, None, DVec3::ZERO, DVec3::new(3.0, 0.0, 3.0), true);
        let o = Orient::parse("Xyz").unwrap();
        assert!(o.key(&lat, [2, 0, 0]) < o.key(&lat, [1, 0, 0]), "X descending");
        assert!(o.key(&lat, [1, 0, 0]) < o.key(&lat, [1, 0, 1]), "z ascending, fastest");
        assert!(Orient::parse("xxz").is_none());
        assert!(Orient::parse("ab").is_none());
    }

    #[test]
    fn up_follows_gravity() {
        let u = Up::of(DVec3::new(0.1, 0.0, 0.0));
        assert_eq!((u.axis, u.sign), (0, -1));
        assert!(u.height([0, 0, 0]) > u.height([1, 0, 0]));
        let u = Up::of(DVec3::new(0.0, 0.0, -9.81));
        assert_eq!((u.axis, u.sign), (2, 1));
    }
}
