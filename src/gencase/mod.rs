//! The GenCase replacement: replays a case's drawing commands on the dp lattice and turns the
//! painted cells into particles (ids, mk blocks, initial density and velocity) and the
//! resolved constants.

pub mod boxes;
pub mod collect;
pub mod fill;
pub mod floats;
pub mod free_round;
pub mod freedraw;
pub mod lattice;
pub mod line;
pub mod normals;
pub mod output;
pub mod raster;
pub mod round;
pub mod shapes;
pub mod solid;
pub mod stl;
pub mod transform;
pub mod vtkmesh;

use std::time::Instant;

use crate::case::commands::{CmdKind, DpCtes, DrawMode, MeshFormat, MkSel, Shape};
use crate::case::{Case, CaseError, Constants, Loc, Stage, Warning};
use crate::particles::ParticleSet;
use crate::resources::Budget;
use lattice::{Canvas, Lattice};
use transform::MatrixState;

/// What gencase produced.
pub struct Generated {
    pub particles: ParticleSet,
    /// The constants as written to CASE.xml (11 significant digits), which the solver uses.
    pub constants: Constants,
    /// The same before rounding, as GenCase stores them in CASE.bi4.
    pub exact: Constants,
    pub lattice: Lattice,
    /// Lines for the `.out` log (commands run, counts).
    pub log: Vec<String>,
    /// The `shapeout` files, written next to CASE.xml as `CASE_<name>`.
    pub shapes: Vec<shapes::ShapeFile>,
    /// Commands that made nothing, mk blocks drawn and then drawn over entirely: what
    /// GenCase passes over in silence and a user would want to know.
    pub warnings: Vec<Warning>,
    pub seconds: f64,
}

/// The drawing state GenCase keeps between commands.
pub struct Painter {
    pub canvas: Canvas,
    pub sel: MkSel,
    pub mode: DrawMode,
    pub mat: MatrixState,
    /// `setactive drawpoints="false"` turns particle creation off.
    pub active: bool,
    /// GenCase's free drawing mode is on (shapes become free particles, see `freedraw`).
    pub free_draw: bool,
    /// `setactive drawshapes="false"` stops recording shapes for `shapeout`.
    pub record_shapes: bool,
    pub shapes: shapes::ShapeRecord,
    pub log: Vec<String>,
    pub warnings: Vec<Warning>,
    /// The mks that a draw or fill painted, with where it was first done.
    painted: Vec<(MkSel, Loc)>,
}

impl Painter {
    fn warn(&mut self, at: &Loc, msg: String) {
        self.warnings.push(Warning { at: at.clone(), msg });
    }

    /// What a draw or fill of the current mk made: a warning when nothing, else the mk is
    /// one that was painted (erasing with mkvoid is neither).
    fn record(&mut self, made: bool, at: &Loc, nothing: impl FnOnce() -> String) {
        if self.sel == MkSel::Void {
            return;
        }
        if !made {
            self.warn(at, nothing());
        } else if !self.painted.iter().any(|(m, _)| *m == self.sel) {
            self.painted.push((self.sel, at.clone()));
        }
    }

    /// A draw or fill of the current mk on the lattice.
    fn paint_new(&mut self, cells: &[usize], at: &Loc, nothing: impl FnOnce() -> String) {
        self.record(!cells.is_empty(), at, nothing);
        self.paint(cells);
    }

    fn paint(&mut self, cells: &[usize]) {
        let code = self.canvas.code(self.sel);
        for &c in cells {
            self.canvas.cells[c] = code;
        }
    }
}

/// Draws one shape into a list of cell indices.
pub fn rasterise(p: &Painter, shape: &Shape, at: &Loc) -> Result<Vec<usize>, CaseError> {
    let (lat, mat, mode) = (&p.canvas.lat, &p.mat, p.mode);
    let mut out = Vec::new();
    match shape {
        Shape::Box { fill, min, size, layers } => {
            // GenCase's solid and face modes of a box were found on axis-aligned 2D boxes only: in
            // 3D (a 1 x 1 x 0.3 box at dp 0.05, mode solid) GenCase keeps two of its four
            // vertical edges, (xmin, ymax) and (xmax, ymin), in the solid (1,815 points against
            // the 1,805 inside its faces), which rsph does not reproduce.
            if fill.solid && (mode == DrawMode::Wire || (mode != DrawMode::Full && (!mat.is_axis_aligned() || !lat.data2d))) {
                let how = if mode == DrawMode::Wire { "" } else if lat.data2d { " under a rotation" } else { " in 3D" };
                return Err(CaseError::bad(at.clone(), format!("unsupported: a solid <drawbox> in draw mode {mode:?}{how} (rsph draws a solid box as GenCase does in mode full, and in modes solid and face axis-aligned in 2D; GenCase draws mode solid by default and after <resetdraw/>); set <setdrawmode mode=\"full\"/> or tell us the case")));
            }
            boxes::draw_box(lat, mat, mode, *fill, *min, *min + *size, layers, &mut out)
        }
        Shape::Points(pts) => line::points(lat, mat, pts, &mut out),
        Shape::Lines(pts) => line::polyline(lat, mat, pts, &mut out),
        // Open surfaces are faces whatever the draw mode.
        Shape::Triangles(tris) => solid::surfaces(lat, mat, DrawMode::Face, tris, &mut out),
        Shape::Polygon(pts) => solid::surfaces(lat, mat, DrawMode::Face, &crate::case::commands::fan(pts).collect::<Vec<_>>(), &mut out),
        Shape::Solid { faces, mask, .. } => solid::faces_solid(lat, mat, mode, faces, *mask, &mut out),
        Shape::Cylinder { p1, p2, radius, mask, layers } => round::cylinder(lat, mat, mode, *p1, *p2, *radius, *mask, layers, &mut out),
        Shape::Sphere { centre, radius, layers } => round::sphere(lat, mat, mode, *centre, *radius, layers, &mut out),
        Shape::Beach { pts, mask } => solid::beach(lat, mat, mode, pts, *mask, &mut out),
        // A closed extrusion is drawn full whatever the draw mode.
        Shape::Extrude { pts, dir, closed, layers } => solid::extrude(lat, mat, DrawMode::Full, pts, *dir, *closed, layers, &mut out),
        Shape::FileMesh { path, format, transforms, autofill, advanced, depth } => {
            let tris = match format {
                MeshFormat::Stl => stl::read_stl(path),
                MeshFormat::Vtk => vtkmesh::read_vtk_mesh(path),
            }
            .map_err(|e| CaseError::bad(at.clone(), e))?;
            let m = transform::file_matrix(transforms);
            let tris: Vec<_> = tris.iter().map(|t| t.map(|v| m.transform_point3(v))).collect();
            solid::mesh(lat, mat, mode, &tris, *autofill, *advanced, *depth, &mut out)
        }
    }
    Ok(out)
}

/// Runs gencase on a case read from a `_Def.xml`, within `rsph gencase`'s default budget.
pub fn generate(case: &Case) -> Result<Generated, CaseError> {
    generate_with(case, &Budget::gencase(crate::resources::DEFAULT_MAX_PARTICLES))
}

/// [`generate`], refusing a case whose lattice or particles would not fit `budget` before
/// either is allocated.
pub fn generate_with(case: &Case, budget: &Budget) -> Result<Generated, CaseError> {
    let t0 = Instant::now();
    let geo = case
        .geometry
        .as_ref()
        .ok_or_else(|| CaseError::Io(format!("{}: the case has no <casedef><geometry>", case.file.display())))?;
    if let Some(u) = case.blockers(Stage::Gencase).next() {
        return Err(u.to_error());
    }
    let lat = Lattice::new(geo.dp, geo.pointref, geo.pointmin, geo.pointmax, geo.data2d);
    let too_big = |m: String| CaseError::Io(format!("{} (dp {}): {m}", case.file.display(), geo.dp));
    // The lattice's mk codes (2 bytes a point) and a fill's visited marks (1 byte).
    let drawing = format!("drawing on its lattice of {} x {} x {} points (check dp and <definition pointmin/pointmax>)", lat.n[0], lat.n[1], lat.n[2]);
    budget.check_bytes((lat.len() as u64).saturating_mul(3), &drawing).map_err(too_big)?;
    const MAX_CELLS: usize = 2_000_000_000;
    if lat.len() > MAX_CELLS {
        return Err(too_big(format!("{drawing}: {} points, more than rsph's limit of {MAX_CELLS}", lat.len())));
    }
    let mut p = Painter {
        canvas: Canvas::new(lat),
        sel: MkSel::Bound(0),
        // GenCase v5.4 draws `solid` until told otherwise, and `<resetdraw/>` goes back to it:
        // a 1 x 0.3 box at dp 0.05 with no <setdrawmode> gives 19 x 5 points (its surface
        // points left out), as with mode="solid", against 21 x 7 with mode="full".
        mode: DrawMode::Solid,
        mat: MatrixState::default(),
        active: true,
        free_draw: false,
        record_shapes: true,
        shapes: shapes::ShapeRecord::default(),
        log: Vec::new(),
        warnings: Vec::new(),
        painted: Vec::new(),
    };
    let mut shape_files = Vec::new();
    let l = &p.canvas.lat;
    p.log.push(format!("Lattice: dp {} cells {} x {} x {} = {}", l.dp, l.n[0], l.n[1], l.n[2], l.len()));
    let (mut last_bound, mut last_fluid) = (0u16, 0u16);
    let mut box_full = false;
    for cmd in &geo.commands {
        match &cmd.kind {
            CmdKind::SetMk(s) => {
                match s {
                    MkSel::Bound(m) => last_bound = *m,
                    MkSel::Fluid(m) => last_fluid = *m,
                    MkSel::Void => {}
                }
                p.sel = *s
            }
            CmdKind::MkNext { bound } => {
                p.sel = if *bound {
                    last_bound += 1;
                    MkSel::Bound(last_bound)
                } else {
                    last_fluid += 1;
                    MkSel::Fluid(last_fluid)
                };
            }
            CmdKind::ResetDraw => {
                p.mat = MatrixState::default();
                p.mode = DrawMode::Solid;
                p.active = true;
                p.free_draw = false;
                p.record_shapes = true;
            }
            CmdKind::SetFreeDraw(on) => p.free_draw = *on,
            CmdKind::SetBoxLimitFull(full) => box_full = *full,
            CmdKind::RedrawNear { target, border, times, bounds } => {
                let range = match bounds {
                    Some((lo, hi)) => match fill::near_box_range(&p.canvas.lat, &p.mat, *lo, *hi, box_full) {
                        Some(r) => Some(r),
                        None => continue,
                    },
                    None => None,
                };
                for _ in 0..*times {
                    let cells = fill::near_cells(&p.canvas, *target, *border, range);
                    p.paint(&cells);
                }
            }
            CmdKind::SetDrawMode(m) => p.mode = *m,
            CmdKind::SetActive { drawpoints, drawshapes } => {
                if let Some(a) = drawpoints {
                    p.active = *a
                }
                if let Some(a) = drawshapes {
                    p.record_shapes = *a
                }
            }
            CmdKind::Transform(t) => p.mat.apply(t).map_err(|m| CaseError::bad(cmd.at.clone(), m))?,
            CmdKind::Draw(shape) => {
                // Recorded whether or not it makes particles (23, 25, 30, 53 draw their
                // exported shapes with drawpoints="false").
                if p.record_shapes {
                    p.shapes.draw(&p.canvas.lat, &p.mat, p.sel, shape, &cmd.at)?;
                }
                if !p.active {
                    continue;
                }
                if p.free_draw {
                    let pts = freedraw::draw(&p.canvas.lat, &p.mat, p.mode, shape, &cmd.at)?;
                    // Drawn on the lattice too, so that fills stop at it (freedraw.rs).
                    let cells = match freedraw::round_cells(&p.canvas.lat, &p.mat, p.mode, shape) {
                        Some(cells) => cells,
                        None => rasterise(&p, shape, &cmd.at)?,
                    };
                    let code = p.canvas.code_free(p.sel);
                    for &c in &cells {
                        p.canvas.cells[c] = code;
                    }
                    p.log.push(format!("free drawing: {} free particles", pts.len()));
                    p.record(!pts.is_empty(), &cmd.at, || "this shape in free drawing mode makes no particles".into());
                    freedraw::add(&mut p.canvas, p.sel, &pts, &cmd.at)?;
                    continue;
                }
                let cells = rasterise(&p, shape, &cmd.at)?;
                if let Some(w) = solid::layer_warning(&p.mat, shape) {
                    p.warn(&cmd.at, w);
                }
                let dp = p.canvas.lat.dp;
                p.paint_new(&cells, &cmd.at, || format!("this shape makes no particles: it lies outside the domain (<definition pointmin/pointmax>) or between the points of the dp = {dp} lattice"));
            }
            CmdKind::Fill { seed, modes, bounds } => {
                let cells = fill::flood(&p.canvas, &p.mat, *seed, *modes, *bounds, box_full);
                p.log.push(format!("fill from {seed}: {} cells", cells.len()));
                p.paint_new(&cells, &cmd.at, || format!("this fill fills nothing: its seed point ({}, {}, {}) lies outside the domain or the fill's box, or on a point that the fill's modes do not fill", seed.x, seed.y, seed.z));
            }
            CmdKind::Redraw { only, bounds } => {
                let cells = fill::redraw_cells(&mut p.canvas, &p.mat, *only, *bounds);
                p.paint(&cells);
            }
            CmdKind::Print(t) => p.log.push(t.clone()),
            // Shape export: debug output, no particles change.
            CmdKind::SetNormalInvert(on) => p.shapes.invert = *on,
            CmdKind::DpCtes(DpCtes::Set { sphere_sides, cylinder_sides }) => {
                let s = &mut p.shapes.sides;
                s.sphere = sphere_sides.unwrap_or(s.sphere);
                s.cylinder = cylinder_sides.unwrap_or(s.cylinder);
            }
            CmdKind::DpCtes(DpCtes::Save) => p.shapes.saved_sides = p.shapes.sides,
            CmdKind::DpCtes(DpCtes::Load) => p.shapes.sides = p.shapes.saved_sides,
            CmdKind::SetShapeMode(t) => p.shapes.mode = shapes::ShapeMode::parse(t).map_err(|m| CaseError::bad(cmd.at.clone(), m))?,
            CmdKind::ShapeOut { file, reset } => {
                let (files, log) = p.shapes.shapeout(&p.canvas.lat, file, *reset);
                p.log.extend(log);
                shape_files.extend(files);
            }
        }
    }
    // Counted before the particles are allocated (lattice particles near free-drawn ones are
    // dropped later, so this is an upper bound).
    let c = &p.canvas;
    let n = c.cells.iter().filter(|&&code| c.is_particle(code)).count() + c.free.len();
    budget.check_particles(n as u64).map_err(too_big)?;
    let (mut particles, constants) = collect::collect(case, geo, &p.canvas)?;
    particles.floats = floats::bodies(case, &particles, &constants.as_written())?;
    if case.params.boundary == 2 || case.normals.is_some() {
        // The case .bi4 of an mDBC case carries BoundNor (DualSPHysics v5.4 refuses to run
        // mDBC without it), zero where <normals> gives none.
        let nb = particles.nbound() as usize;
        particles.bound_nor = vec![[0.0; 3]; nb];
        if let Some(g) = case.normals.as_ref().and_then(|n| n.geometry.as_ref()) {
            let polys = normals_surface(case, g, &shape_files)?;
            let dist = g.distanceh * constants.h;
            let (nor, t) = normals::from_surface(&polys, &particles.pos[..nb], dist);
            particles.bound_nor = nor;
            p.log.push(format!("Normals: {nb} boundary particles, {} faces of {} (distance {}x H = {dist})", t.faces, g.file, g.distanceh));
            p.log.push(format!("  computed {} candidate normals; particles without a normal: {}/{nb}", t.evaluated, t.zero));
            if t.zero > 0 {
                p.warnings.push(Warning { at: g.at.clone(), msg: format!("{} of {nb} boundary particles have no normal (none is within {}h behind a face of {})", t.zero, g.distanceh, g.file) });
            }
        }
    }
    for (sel, at) in &p.painted {
        let (fluid, k) = match *sel {
            MkSel::Fluid(k) => (true, k),
            MkSel::Bound(k) => (false, k),
            MkSel::Void => continue,
        };
        let kind_fluid = |b: &crate::particles::MkBlock| (b.kind == crate::particles::BlockKind::Fluid) == fluid;
        if !particles.blocks.iter().any(|b| kind_fluid(b) && b.mktype == k && b.count > 0) {
            let name = if fluid { "mkfluid" } else { "mkbound" };
            p.warnings.push(Warning { at: at.clone(), msg: format!("{name} {k}, drawn here, has no particles in the end: later commands drew over all of it") });
        }
    }
    Ok(Generated {
        particles,
        constants: constants.as_written(),
        exact: constants,
        lattice: p.canvas.lat,
        log: p.log,
        shapes: shape_files,
        warnings: p.warnings,
        seconds: t0.elapsed().as_secs_f64(),
    })
}

/// The polygons of the surface `<normals>` names: a `<shapeout>` of this run
/// (`[CaseName]_<file>`, as GenCase writes it beside the case output), else a VTK file in
/// the output folder, where GenCase opens it.
fn normals_surface(case: &Case, g: &crate::case::NorGeometry, shapes: &[shapes::ShapeFile]) -> Result<Vec<Vec<glam::DVec3>>, CaseError> {
    if let Some(sf) = shapes.iter().find(|sf| format!("{}_{}", case.name, sf.name) == g.file) {
        let m = &sf.mesh;
        return Ok(m.cells.iter().filter(|c| c.len() >= 3).map(|c| c.iter().map(|&i| m.points[i as usize]).collect()).collect());
    }
    let path = case.out_dir.join(&g.file);
    if !path.exists() {
        return Err(CaseError::bad(g.at.clone(), format!("<normals>: {} is neither a <shapeout> of case {} nor a file in its output folder ({}), where GenCase looks for it", g.file, case.name, path.display())));
    }
    vtkmesh::read_vtk_polys(&path).map_err(|m| CaseError::bad(g.at.clone(), m))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::xml::Document;
    use std::path::Path;

    const DAMBREAK: &str = include_str!("../../xml-cases/CaseDambreakVal2D/CaseDambreakVal2D_Def.xml");

    fn generated(extra: &str) -> Generated {
        let xml = DAMBREAK.replace("                </mainlist>", &format!("{extra}\n                </mainlist>"));
        let case = Case::from_document(Document::parse(&xml, Path::new("t_Def.xml")).unwrap()).unwrap();
        generate_with(&case, &Budget { max_particles: 0, bytes_per_particle: 0, available: None }).unwrap()
    }

    #[test]
    fn commands_that_make_nothing_are_warned_with_their_place() {
        assert!(generated("").warnings.is_empty(), "the dam break draws everything it asks for");
        let g = generated(
            r#"<setmkfluid mk="1" />
               <drawbox><boxfill>solid</boxfill><point x="10" y="-1" z="0" /><size x="1" y="2" z="1" /></drawbox>
               <fillbox x="10" y="0" z="0.5"><modefill>void</modefill><point x="9" y="-1" z="0" /><size x="2" y="2" z="1" /></fillbox>
               <setmkbound mk="3" />
               <drawbox><boxfill>solid</boxfill><point x="2" y="-1" z="1" /><size x="0.1" y="2" z="0.1" /></drawbox>
               <setmkfluid mk="0" />
               <drawbox><boxfill>solid</boxfill><point x="1.9" y="-1" z="0.9" /><size x="0.3" y="2" z="0.3" /></drawbox>"#,
        );
        let w: Vec<String> = g.warnings.iter().map(|w| w.to_string()).collect();
        println!("{}", w.join("\n"));
        assert_eq!(w.len(), 3, "{w:?}");
        assert!(w[0].contains("t_Def.xml:") && w[0].contains("mainlist/drawbox[3]") && w[0].contains("makes no particles"), "{}", w[0]);
        assert!(w[1].contains("mainlist/fillbox") && w[1].contains("fills nothing") && w[1].contains("(10, 0, 0.5)"), "{}", w[1]);
        assert!(w[2].contains("mainlist/drawbox[4]") && w[2].contains("mkbound 3") && w[2].contains("no particles in the end"), "{}", w[2]);
    }

    #[test]
    fn a_case_beyond_the_budget_is_refused_before_its_particles_exist() {
        let case = Case::from_document(Document::parse(DAMBREAK, Path::new("t_Def.xml")).unwrap()).unwrap();
        let few = Budget { max_particles: 1000, bytes_per_particle: 100, available: None };
        let e = generate_with(&case, &few).err().expect("refused").to_string();
        assert!(e.contains("t_Def.xml") && e.contains("-maxparticles:") && e.contains("more than -maxparticles (1000)"), "{e}");
        let small_machine = Budget { max_particles: 0, bytes_per_particle: 100, available: Some(100_000) };
        let e = generate_with(&case, &small_machine).err().expect("refused").to_string();
        assert!(e.contains("lattice") && e.contains("available"), "{e}");
    }
}
