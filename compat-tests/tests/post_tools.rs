//! The post-processing tools against the real DualSPHysics v5.4 ones, on the real runs kept in
//! `../shared/refdata/dsph-runs/`:
//! - `rsph partvtk` vs PartVTK's `post/particles/PartFluid_NNNN.vtk` (2D dam break Parts 0 and 150, 3D dam
//!   break dp 0.02 Parts 0 and 10), run with PartVTK's command line from PROVENANCE.md;
//! - `rsph measure` vs MeasureTool's `post/measuretool/*.csv` of the 3D dam break, run with the command
//!   lines of the DamBreak example script (the run's Part files 0, 5 and 10 are kept, so those rows are
//!   compared);
//! - written `.vtk` and `.vtp` files read back by the independent `vtkio` crate;
//! - `rsph partvtk -vars:+vor` vs the real PartVTK's vorticity on the 2D and 3D dam breaks
//!   (`data/partvtk_vor`);
//! - `rsph partvtkout` vs the real PartVTKOut's files for the 2D dam break's excluded particles
//!   (`data/partvtkout`, PROVENANCE.md there);
//! - `rsph compare` of a run with itself and with a perturbed copy.
//!
//! Every test prints what it measured (`cargo test -p compat-tests --release --test post_tools --
//! --nocapture`) and skips with a message where `../shared` is absent.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use compat_tests::shared_or_skip;
use vtkio::model::{Attribute, DataSet, IOBuffer, Piece};

fn scratch(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rsph-post-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

use compat_tests::rsph_cli as rsph;

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Points and arrays `(name, ncomp, buffer)` of a VTK file, read by vtkio.
struct Vtk {
    points: Vec<f32>,
    arrays: Vec<(String, usize, IOBuffer)>,
}

fn import(path: &Path) -> Vtk {
    let vtk = vtkio::Vtk::import(path)
        .unwrap_or_else(|e| panic!("vtkio cannot read {}: {e:?}", path.display()));
    let DataSet::PolyData { pieces, .. } = vtk.data else {
        panic!("{}: not POLYDATA", path.display())
    };
    let Some(Piece::Inline(p)) = pieces.into_iter().next() else {
        panic!("{}: no inline piece", path.display())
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
    Vtk {
        points: p.points.into_vec::<f32>().expect("float points"),
        arrays,
    }
}

fn f32s(b: &IOBuffer) -> Vec<f32> {
    match b {
        IOBuffer::F32(v) => v.clone(),
        IOBuffer::U32(v) => v.iter().map(|&x| x as f32).collect(),
        IOBuffer::U8(v) => v.iter().map(|&x| x as f32).collect(),
        IOBuffer::U16(v) => v.iter().map(|&x| x as f32).collect(),
        other => panic!("unexpected buffer {other:?}"),
    }
}


// ------------------------------------------------------------------------------------------------------------
// partvtk

#[test]
fn partvtk_reproduces_real_partvtk_files() {
    let Some(runs) = shared_or_skip("refdata/dsph-runs") else {
        return;
    };
    let out = scratch("partvtk");
    let cases = [
        ("dambreak2d_val_dp001", 0u32),
        ("dambreak2d_val_dp001", 150),
        ("dambreak3d_dp002", 0),
        ("dambreak3d_dp002", 10),
    ];
    println!("partvtk vs PartVTK v5.4 (-onlytype:-all,+fluid -vars:+vel,+rhop,+press):");
    for (run, part) in cases {
        let data = runs.join(run).join("run/data");
        let base = out.join(run).join("PartFluid");
        let n = part.to_string();
        let first = format!("-first:{n}");
        let last = format!("-last:{n}");
        // PROVENANCE.md: PartVTK -dirdata run/data -savevtk post/particles/PartFluid -onlytype:-all,+fluid
        //                -vars:+vel,+rhop,+press -first:N -last:N
        assert_eq!(
            rsph(&[
                "partvtk",
                "-dirdata",
                s(&data),
                "-savevtk",
                s(&base),
                "-onlytype:-all,+fluid",
                "-vars:+vel,+rhop,+press",
                &first,
                &last
            ]),
            0
        );
        let ours = out.join(run).join(format!("PartFluid_{part:04}.vtk"));
        let real = runs
            .join(run)
            .join(format!("post/particles/PartFluid_{part:04}.vtk"));
        let (a, b) = (std::fs::read(&real).unwrap(), std::fs::read(&ours).unwrap());
        assert_eq!(
            rsph::io::vtk::legacy_lines(&b).expect("our file layout"),
            rsph::io::vtk::legacy_lines(&a).expect("real file layout"),
            "{run} Part {part}: header lines"
        );
        // Values matched by Idp (independent of the particle order).
        let (r, o) = (import(&real), import(&ours));
        let names = |v: &Vtk| {
            v.arrays
                .iter()
                .map(|x| (x.0.clone(), x.1))
                .collect::<Vec<_>>()
        };
        assert_eq!(names(&o), names(&r), "{run} Part {part}: arrays");
        let idp = |v: &Vtk| match &v.arrays[0].2 {
            IOBuffer::U32(x) => x.clone(),
            b => panic!("Idp is {b:?}"),
        };
        let (ri, oi) = (idp(&r), idp(&o));
        assert_eq!(ri.len(), oi.len(), "{run} Part {part}: particle count");
        let at: HashMap<u32, usize> = oi.iter().enumerate().map(|(i, &id)| (id, i)).collect();
        let mut worst: Vec<(String, f64)> = vec![("Pos".into(), 0.0)];
        worst.extend(r.arrays[1..].iter().map(|x| (x.0.clone(), 0.0)));
        for (k, &id) in ri.iter().enumerate() {
            let j = *at
                .get(&id)
                .unwrap_or_else(|| panic!("{run} Part {part}: Idp {id} missing"));
            for c in 0..3 {
                worst[0].1 = worst[0]
                    .1
                    .max((r.points[3 * k + c] - o.points[3 * j + c]).abs() as f64);
            }
            for (w, (ra, oa)) in worst[1..]
                .iter_mut()
                .zip(r.arrays[1..].iter().zip(&o.arrays[1..]))
            {
                let (rv, ov) = (f32s(&ra.2), f32s(&oa.2));
                for c in 0..ra.1 {
                    let (x, y) = (rv[ra.1 * k + c] as f64, ov[oa.1 * j + c] as f64);
                    let rel = (x - y).abs() / x.abs().max(1e-30);
                    w.1 = w.1.max(if x == y { 0.0 } else { rel });
                }
            }
        }
        let identical = a == b;
        println!(
            "  {run} Part {part:04}: {} particles, byte-identical: {identical}; max diff by Idp: Pos {:e} (abs), {}",
            ri.len(),
            worst[0].1,
            worst[1..].iter().map(|(n, w)| format!("{n} {w:e} (rel)")).collect::<Vec<_>>().join(", ")
        );
        assert_eq!(worst[0].1, 0.0, "positions are copied from the Part file");
        for (n, w) in &worst[1..] {
            assert_eq!(*w, 0.0, "{run} Part {part}: {n} differs by {w:e} relative");
        }
        assert!(
            identical,
            "{run} Part {part}: same values but not the same bytes"
        );
    }
    std::fs::remove_dir_all(out).ok();
}

#[test]
fn partvtk_filters_csv_and_vtp() {
    let Some(runs) = shared_or_skip("refdata/dsph-runs/dambreak3d_dp002/run/data") else {
        return;
    };
    let out = scratch("partvtkcsv");
    let base = out.join("PartAll");
    // Boundaries (mk 10, 11 and 20 in this case's Part_Head) + mk, as CSV and .vtp, with the -dirin spelling.
    assert_eq!(
        rsph(&[
            "partvtk",
            "-dirin",
            s(&runs),
            "-savevtp",
            s(&base),
            "-savecsv",
            s(&base),
            "-onlytype:-all,+bound",
            "-vars:+mk",
            "-first:5",
            "-last:10"
        ]),
        0
    );
    assert!(
        !out.join("PartAll_0000.vtp").exists(),
        "-first:5 skips Part 0"
    );
    for n in [5, 10] {
        let vtp = import(&out.join(format!("PartAll_{n:04}.vtp")));
        let names: Vec<&str> = vtp.arrays.iter().map(|a| a.0.as_str()).collect();
        assert_eq!(names, ["Idp", "Vel", "Rhop", "Press", "Type", "Mk"]);
        let types = f32s(&vtp.arrays[4].2);
        assert!(
            types.iter().all(|&t| t == 0.0),
            "only fixed boundary particles"
        );
        assert_eq!(types.len(), 7846, "CaseNfixed of the run");
        let csv = std::fs::read_to_string(out.join(format!("PartAll_{n:04}.csv"))).unwrap();
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(
            lines[0],
            "TimeStep [s];Np;Nbound;Nfixed;Nmoving;Nfloat;Nfluid"
        );
        assert!(lines[1].ends_with(";7846;7846;7846;0;0;0"), "{}", lines[1]);
        assert_eq!(lines[2], "");
        assert_eq!(lines[3], "Pos.x [m];Pos.y [m];Pos.z [m];Idp;Vel.x [m/s];Vel.y [m/s];Vel.z [m/s];Rhop [kg/m^3];Press [Pa];Type;Mk;");
        assert_eq!(lines.len(), 4 + 7846);
        let f: Vec<&str> = lines[4].split(';').collect();
        assert_eq!(f.len(), 12, "11 fields each followed by ';'");
        assert_eq!(f[0].len(), 15, "%15.7E");
        let mk: u32 = f[10].parse().unwrap();
        assert!([10, 11, 20].contains(&mk), "boundary mk {mk}");
    }
    // -onlymk with a range: only the fluid (mk 1).
    let b2 = out.join("Mk1");
    assert_eq!(
        rsph(&[
            "partvtk",
            "-dirin",
            s(&runs),
            "-savevtk",
            s(&b2),
            "-onlymk:1-1",
            "-vars:-all,+mk",
            "-last:0"
        ]),
        0
    );
    let v = import(&out.join("Mk1_0000.vtk"));
    assert_eq!(v.arrays.len(), 1);
    let mk = f32s(&v.arrays[0].2);
    assert_eq!(mk.len(), 9600);
    assert!(mk.iter().all(|&m| m == 1.0));
    println!("partvtk filters: +bound -> 7846 fixed particles with Mk 10/11/20 (CSV and .vtp); -onlymk:1-1 -> 9600 fluid particles");
    std::fs::remove_dir_all(out).ok();
}

// ------------------------------------------------------------------------------------------------------------
// measure

/// A MeasureTool CSV: the 4 header lines and the rows by Part number.
fn read_measure_csv(p: &Path) -> (Vec<String>, HashMap<u32, Vec<f64>>) {
    let text = std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    let lines: Vec<String> = text
        .lines()
        .map(|l| l.trim_end_matches('\r').to_string())
        .collect();
    let rows = lines[4..]
        .iter()
        .filter(|l| !l.is_empty())
        .map(|l| {
            let f: Vec<f64> = l.split(';').map(|x| x.parse().unwrap()).collect();
            (f[0] as u32, f[1..].to_vec())
        })
        .collect();
    (lines[..4].to_vec(), rows)
}

#[test]
fn measure_reproduces_real_measuretool_csvs() {
    let Some(run) = shared_or_skip("refdata/dsph-runs/dambreak3d_dp002") else {
        return;
    };
    let out = scratch("measure");
    let data = run.join("run/data");
    // The DamBreak example script's MeasureTool lines (examples/main/01_DamBreak).
    let vel = out.join("_PointsVelocity");
    assert_eq!(
        rsph(&[
            "measure",
            "-dirin",
            s(&data),
            "-points",
            s(&run.join("CaseDambreak_PointsVelocity.txt")),
            "-onlytype:-all,+fluid",
            "-vars:-all,+vel.x,+vel.m",
            "-savevtk",
            s(&out.join("PointsVelocity")),
            "-savecsv",
            s(&vel)
        ]),
        0
    );
    let pre = out.join("_PointsPressure_Correct");
    assert_eq!(
        rsph(&[
            "measure",
            "-dirin",
            s(&data),
            "-points",
            s(&run.join("CaseDambreak_PointsPressure_Correct.txt")),
            "-onlytype:-all,+fluid",
            "-vars:-all,+press,+kcorr",
            "-kcusedummy:0",
            "-kclimit:0.5",
            "-savevtk",
            s(&out.join("PointsPressure_Correct")),
            "-savecsv",
            s(&pre),
        ]),
        0
    );
    println!("measure vs MeasureTool v5.4 (3D dam break dp 0.02, Parts 0, 5, 10 kept of 0..10):");
    // (file, absolute floor below which a difference is ignored, relative tolerance). MeasureTool prints
    // %g (6 significant digits), so rounding of the last digit alone gives up to 5e-6 relative.
    for (file, floor, tol) in [
        ("_PointsPressure_Correct_Press.csv", 0.0, 1e-5),
        ("_PointsPressure_Correct_Kcorr.csv", 0.0, 1e-5),
        ("_PointsVelocity_Vel.x.csv", 0.0, 1e-5),
        ("_PointsVelocity_Vel.m.csv", 0.0, 1e-5),
    ] {
        let (rh, rrows) = read_measure_csv(&run.join("post/measuretool").join(file));
        let (oh, orows) = read_measure_csv(&out.join(file));
        assert_eq!(oh, rh, "{file}: header lines");
        let mut parts: Vec<u32> = orows.keys().copied().collect();
        parts.sort();
        assert_eq!(parts, [0, 5, 10], "{file}: one row per Part file");
        let (mut max_rel, mut max_abs, mut where_) = (0.0f64, 0.0f64, String::new());
        for p in &parts {
            let (r, o) = (&rrows[p], &orows[p]);
            assert_eq!(r.len(), o.len(), "{file}: columns");
            assert!(
                (r[0] - o[0]).abs() <= 5e-6 * r[0].abs(),
                "{file}: time of Part {p}"
            );
            for (i, (x, y)) in r[1..].iter().zip(&o[1..]).enumerate() {
                let d = (x - y).abs();
                let rel = if d <= floor {
                    0.0
                } else {
                    d / x.abs().max(y.abs())
                };
                max_abs = max_abs.max(d);
                if rel > max_rel {
                    max_rel = rel;
                    where_ = format!("Part {p} point {i}: real {x} ours {y}");
                }
            }
        }
        println!("  {file}: header identical; max abs diff {max_abs:e}, max rel diff {max_rel:e} {where_}");
        assert!(
            max_rel <= tol,
            "{file}: max relative difference {max_rel:e} > {tol:e} ({where_})"
        );
    }
    // The points VTK per Part, read back by vtkio.
    for (name, arrays) in [
        ("PointsVelocity", vec!["Vel.x", "Vel.m"]),
        ("PointsPressure_Correct", vec!["Press", "Kcorr"]),
    ] {
        for n in [0, 5, 10] {
            let v = import(&out.join(format!("{name}_{n:04}.vtk")));
            assert_eq!(
                v.arrays.iter().map(|a| a.0.as_str()).collect::<Vec<_>>(),
                arrays
            );
        }
    }
    std::fs::remove_dir_all(out).ok();
}

/// `-elevation` against the solver's own SWL gauge `Swl_x02` of the 2D dam break (same column x = 0.2 from
/// z = -0.05 to 2.1 in steps of dp/2, mass threshold 0.4·MassFluid in 2D): the gauge rows at the times of
/// the six kept Part files.
#[test]
fn measure_elevation_matches_the_solver_swl_gauge() {
    let Some(run) = shared_or_skip("refdata/dsph-runs/dambreak2d_val_dp001") else {
        return;
    };
    let out = scratch("elev");
    let pts = out.join("pts.txt");
    // The gauge column, and a column at x = 3.5 (dry at t = 0).
    std::fs::write(&pts, "POINTSENDLIST\n0.2 0 -0.05\n0 0 0.005\n0.2 0 2.1\nPOINTSENDLIST\n3.5 0 0.01\n0 0 0.005\n3.5 0 2.5\n").unwrap();
    assert_eq!(
        rsph(&[
            "measure",
            "-dirin",
            s(&run.join("run")),
            "-points",
            s(&pts),
            "-onlytype:-all,+fluid",
            "-elevation",
            "-savecsv",
            s(&out.join("_Elev"))
        ]),
        0
    );
    let (head, rows) = read_measure_csv(&out.join("_Elev_Elevation.csv"));
    assert_eq!(head[3], "Part;Time [s];Elevation_0 [m];Elevation_1 [m]");
    let gauge = std::fs::read_to_string(run.join("post/GaugesSWL_Swl_x02.csv")).unwrap();
    let g: Vec<(f64, f64)> = gauge
        .lines()
        .skip(1)
        .map(|l| {
            let f: Vec<f64> = l.split(';').map(|x| x.parse().unwrap()).collect();
            (f[0], f[3])
        })
        .collect();
    let mut parts: Vec<u32> = rows.keys().copied().collect();
    parts.sort();
    assert_eq!(parts, [0, 25, 50, 75, 100, 150]);
    let (mut max_d, mut matched) = (0.0f64, 0);
    println!("elevation at x=0.2 vs the solver's GaugesSWL_Swl_x02 swlz:");
    for p in parts {
        let r = &rows[&p];
        let (t, z) = (r[0], r[1]);
        if p == 0 {
            assert_eq!(r[2], 0.01, "a dry column reports its lowest point");
        }
        // The gauge CSV ends at t = 1.490014 (its last buffer was not flushed at 1.5 s).
        let Some(&(_, gz)) = g.iter().find(|(gt, _)| (gt - t).abs() < 5e-6) else {
            println!("  Part {p:4} t={t:<9} rsph {z:<9} (no gauge row at this time)");
            continue;
        };
        matched += 1;
        println!(
            "  Part {p:4} t={t:<9} rsph {z:<9} gauge {gz:<9} diff {:.2e}",
            (z - gz).abs()
        );
        max_d = max_d.max((z - gz).abs());
    }
    println!("  max |diff| {max_d:.2e} m (dp 0.01) over {matched} Parts");
    assert_eq!(matched, 5);
    assert!(
        max_d < 1e-4,
        "elevation differs from the gauge by {max_d} m"
    );
    std::fs::remove_dir_all(out).ok();
}

// ------------------------------------------------------------------------------------------------------------
// vtkio

#[test]
fn written_vtk_and_vtp_open_with_vtkio() {
    let Some(data) = shared_or_skip("refdata/dsph-runs/dambreak2d_val_dp001/run/data") else {
        return;
    };
    let out = scratch("vtkio");
    let base = out.join("P");
    assert_eq!(
        rsph(&[
            "partvtk",
            "-dirin",
            s(&data),
            "-savevtk",
            s(&base),
            "-savevtp",
            s(&base),
            "-vars:+mk",
            "-first:25",
            "-last:25"
        ]),
        0
    );
    for ext in ["vtk", "vtp"] {
        let v = import(&out.join(format!("P_0025.{ext}")));
        let names: Vec<(&str, usize)> = v.arrays.iter().map(|a| (a.0.as_str(), a.1)).collect();
        assert_eq!(
            names,
            [
                ("Idp", 1),
                ("Vel", 3),
                ("Rhop", 1),
                ("Press", 1),
                ("Type", 1),
                ("Mk", 1)
            ],
            "{ext}"
        );
        let n = v.points.len() / 3;
        for a in &v.arrays {
            assert_eq!(f32s(&a.2).len(), n * a.1, "{ext} {}", a.0);
        }
        let types = f32s(&v.arrays[4].2);
        let nb = types.iter().filter(|&&t| t == 0.0).count();
        println!(
            "vtkio reads P_0025.{ext}: {n} points, arrays {names:?}, {nb} boundary + {} fluid",
            n - nb
        );
        assert_eq!(nb, 1001);
    }
    std::fs::remove_dir_all(out).ok();
}

// ------------------------------------------------------------------------------------------------------------
// compare

#[test]
fn partvtk_vorticity_matches_real_partvtk() {
    let Some(runs) = shared_or_skip("refdata/dsph-runs") else { return };
    let out = scratch("vor");
    let reference = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/partvtk_vor");
    for (run, part, file) in [("dambreak2d_val_dp001", 50u32, "dambreak2d_PartFluid_0050_vor.csv"), ("dambreak3d_dp002", 10, "dambreak3d_PartFluid_0010_vor.csv")] {
        let data = runs.join(run).join("run/data");
        let base = out.join(run).join("PartFluid");
        let (first, last) = (format!("-first:{part}"), format!("-last:{part}"));
        assert_eq!(rsph(&["partvtk", "-dirin", s(&data), &first, &last, "-savecsv", s(&base), "-onlytype:-all,+fluid", "-vars:+vor"]), 0);
        let text = std::fs::read_to_string(out.join(run).join(format!("PartFluid_{part:04}.csv"))).unwrap();
        let mut lines = text.lines().skip(3);
        let head: Vec<&str> = lines.next().unwrap().split(';').collect();
        let (ki, kv) = (head.iter().position(|h| *h == "Idp").unwrap(), head.iter().position(|h| h.starts_with("Vor.x")).expect("Vor columns"));
        let ours: HashMap<u32, [f64; 3]> = lines
            .map(|l| {
                let f: Vec<&str> = l.split(';').collect();
                (f[ki].parse().unwrap(), [0, 1, 2].map(|c| f[kv + c].trim().parse().unwrap()))
            })
            .collect();
        let (mut worst, mut n, mut big) = (0.0f64, 0, 0.0f64);
        for l in std::fs::read_to_string(reference.join(file)).unwrap().lines().skip(1) {
            let f: Vec<f64> = l.split(';').map(|x| x.trim().parse().unwrap()).collect();
            let o = ours[&(f[0] as u32)];
            for c in 0..3 {
                worst = worst.max((o[c] - f[1 + c]).abs() / (1e-2 + f[1 + c].abs()));
                big = big.max(f[1 + c].abs());
            }
            n += 1;
        }
        println!("{run} Part {part}: {n} particles, largest |Vor| {big:.1} 1/s, largest difference to PartVTK {worst:.2e} relative (+0.01 1/s)");
        // Both are single-precision outputs of sums in different orders.
        assert!(n > 1000 && worst < 1e-4, "vorticity differs from PartVTK's by {worst}");
    }
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn measure_point_order_and_pointsdef_follow_measuretool() {
    let Some(runs) = shared_or_skip("refdata/dsph-runs") else { return };
    let data = runs.join("dambreak3d_dp002/run/data");
    let reference = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/measure_order");
    let out = scratch("order");
    // A 2 x 2 x 2 POINTSLIST (z varies fastest, then y, then x) and the -pointsdef form with a
    // list and a single point; the real MeasureTool's CSVs (PROVENANCE.md) hold Part 0 and Part 10.
    assert_eq!(rsph(&["measure", "-dirin", s(&data), "-points", s(&reference.join("points_2x2x2.txt")), "-onlytype:-all,+fluid", "-vars:-all,+vel.x", "-savecsv", s(&out.join("a/_P"))]), 0);
    assert_eq!(rsph(&["measure", "-dirin", s(&data), "-first:10", "-last:10", "-pointsdef:ptls[x=0.754:0.1:2,y=0.31:0:1,z=0.02:0.02:3],pt=0.5:0.5:0.1", "-onlytype:-all,+fluid", "-vars:-all,+vel.x,+press", "-savecsv", s(&out.join("b/_P"))]), 0);
    for (ours, theirs) in [("a/_P_Vel.x.csv", "points_2x2x2_Vel.x.csv"), ("b/_P_Vel.x.csv", "pointsdef_part10_Vel.x.csv")] {
        let a = std::fs::read_to_string(out.join(ours)).unwrap();
        let b = std::fs::read_to_string(reference.join(theirs)).unwrap();
        let (la, lb): (Vec<&str>, Vec<&str>) = (a.lines().collect(), b.lines().collect());
        // Headers (the point coordinates, in order) exactly; the values of the rows MeasureTool wrote.
        assert_eq!(la[..4], lb[..4], "{ours}: point order differs from MeasureTool's");
        let mut worst = 0.0f64;
        for rb in &lb[4..] {
            let part = rb.split(';').next().unwrap();
            let ra = la[4..].iter().find(|l| l.split(';').next() == Some(part)).expect("same Part row");
            for (x, y) in ra.split(';').skip(2).zip(rb.split(';').skip(2)) {
                worst = worst.max((x.parse::<f64>().unwrap() - y.parse::<f64>().unwrap()).abs());
            }
        }
        println!("{ours}: {} points in MeasureTool's order, rows {}, largest value difference {worst:.1e}", la[0].split(';').count() - 2, lb.len() - 4);
        assert!(worst < 1e-5);
    }
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn partvtk_files_option_selects_as_partvtk() {
    let Some(runs) = shared_or_skip("refdata/dsph-runs") else { return };
    // The data folder holds Parts 0, 25, 50, 75, 100 and 150. What the real PartVTK v5.4.266
    // (under wine) wrote for each -files: list, with -onlytype:-all,+fixed: a list is taken in
    // order and stops at the first absent Part.
    let data = runs.join("dambreak2d_val_dp001/run/data");
    let out = scratch("files");
    for (list, want) in [("150", vec![150u32]), ("100-151", vec![100]), ("0-30", vec![0]), ("25", vec![25]), ("0,150", vec![0, 150])] {
        let dir = out.join(list.replace(',', "_"));
        let files = format!("-files:{list}");
        assert_eq!(rsph(&["partvtk", "-dirin", s(&data), "-savevtk", s(&dir.join("P")), "-onlytype:-all,+fixed", &files]), 0);
        let mut got: Vec<u32> = std::fs::read_dir(&dir).unwrap().flatten().map(|e| e.file_name().to_string_lossy()[2..6].parse().unwrap()).collect();
        got.sort();
        println!("-files:{list}: Parts {got:?} (PartVTK: {want:?})");
        assert_eq!(got, want);
    }
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn partvtkout_reproduces_real_partvtkout_files() {
    let Some(runs) = shared_or_skip("refdata/dsph-runs") else { return };
    let data = runs.join("dambreak2d_val_dp001/run/data");
    let xml = runs.join("dambreak2d_val_dp001/gencase/CaseDambreakVal2D.xml");
    let reference = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/partvtkout");
    let out = scratch("partvtkout");
    // The three command lines the reference files were made with (PROVENANCE.md).
    assert_eq!(rsph(&["partvtkout", "-dirdata", s(&data), "-savevtk", s(&out.join("a/PartFluidOut")), "-SaveResume", s(&out.join("a/_ResumeFluidOut"))]), 0);
    assert_eq!(rsph(&["partvtkout", "-dirdata", s(&data), "-savecsv", s(&out.join("b/PartOut")), "-onlynew", "-savevtk", s(&out.join("b/New"))]), 0);
    assert_eq!(
        rsph(&["partvtkout", "-dirdata", s(&data), "-filexml", s(&xml), "-first:112", "-last:114", "-savevtk", s(&out.join("c/M")), "-savecsv", s(&out.join("c/c.csv")), "-SaveResume", s(&out.join("c/r.csv")), "-onlypos:0:-1:0:3.9:1:9"]),
        0
    );
    let pairs = [
        ("a/_ResumeFluidOut.csv", "_ResumeFluidOut.csv"),
        ("a/PartFluidOut_0000.vtk", "PartFluidOut_0000.vtk"),
        ("a/PartFluidOut_0111.vtk", "PartFluidOut_0111.vtk"),
        ("a/PartFluidOut_0149.vtk", "PartFluidOut_0149.vtk"),
        ("b/PartOut.csv", "PartOut.csv"),
        ("b/New_0113.vtk", "New_0113.vtk"),
        ("c/M_0113.vtk", "M_0113.vtk"),
        ("c/r.csv", "M_resume.csv"),
        ("c/c.csv", "M_parts.csv"),
    ];
    for (ours, theirs) in pairs {
        let (a, b) = (std::fs::read(out.join(ours)).unwrap(), std::fs::read(reference.join(theirs)).unwrap());
        let first_diff = a.iter().zip(&b).position(|(x, y)| x != y);
        println!("{ours}: {} bytes, PartVTKOut's {theirs}: {} bytes, first difference at {first_diff:?}", a.len(), b.len());
        assert!(a == b, "{ours} differs from PartVTKOut's {theirs}");
    }
    // Every Part from 0 to the last with exclusions (149) has a file.
    assert_eq!(std::fs::read_dir(out.join("a")).unwrap().count(), 150 + 1);
    let _ = std::fs::remove_dir_all(&out);
}

fn copy_dir(a: &Path, b: &Path) {
    std::fs::create_dir_all(b).unwrap();
    for e in std::fs::read_dir(a).unwrap().flatten() {
        let p = e.path();
        let q = b.join(e.file_name());
        if p.is_dir() {
            copy_dir(&p, &q);
        } else {
            std::fs::copy(&p, &q).unwrap();
            // Reference files are read-only; the copy must be writable.
            let mut perm = std::fs::metadata(&q).unwrap().permissions();
            #[allow(clippy::permissions_set_readonly_false)]
            perm.set_readonly(false);
            std::fs::set_permissions(&q, perm).unwrap();
        }
    }
}

#[test]
fn compare_self_is_zero_and_perturbation_fails() {
    let Some(run) = shared_or_skip("refdata/dsph-runs/dambreak2d_val_dp001") else {
        return;
    };
    let out = scratch("compare");
    // A run folder: data/ plus the gauge CSVs beside it, as the solver writes them.
    let a = out.join("a");
    copy_dir(&run.join("run/data"), &a.join("data"));
    for g in ["GaugesSWL_Swl_x02.csv", "GaugesSWL_Swl_z003.csv"] {
        std::fs::copy(run.join("post").join(g), a.join(g)).unwrap();
    }
    let rep = rsph::post::compare::compare(&a, &a, &[("all".into(), 0.0)]).unwrap();
    print!("compare with itself:\n{}", rep.text());
    assert_eq!(rep.parts_compared, 6);
    assert_eq!(rep.csv_compared, 2);
    assert!(
        rep.rows.iter().all(|r| r.max == 0.0 && r.rms == 0.0),
        "self-comparison must be exactly zero"
    );
    assert_eq!(rsph(&["compare", s(&a), s(&a), "--tol", "all=0"]), 0);

    // Perturbed copy: rhop +0.5 on one particle of Part 100, swlz +1e-3 in one row of a gauge.
    let b = out.join("b");
    copy_dir(&a, &b);
    let f = b.join("data/Part_0100.bi4");
    let mut p = rsph::io::partdata::PartData::read(&f).unwrap();
    p.rhop[17] += 0.5;
    p.pos[3][0] += 1e-4;
    let id = p.idp[17];
    rsph::io::partdata::write_part(&f, p, false).unwrap();
    let g = b.join("GaugesSWL_Swl_x02.csv");
    let text = std::fs::read_to_string(&g).unwrap();
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let mut fields: Vec<String> = lines[10].split(';').map(String::from).collect();
    let z: f64 = fields[3].parse().unwrap();
    fields[3] = format!("{}", z + 1e-3);
    lines[10] = fields.join(";");
    std::fs::write(&g, lines.join("\n") + "\n").unwrap();

    let rep = rsph::post::compare::compare(
        &a,
        &b,
        &[
            ("rhop".into(), 0.1),
            ("swlz".into(), 1e-4),
            ("vel".into(), 0.0),
        ],
    )
    .unwrap();
    print!("compare with a perturbed copy:\n{}", rep.text());
    let row = |src: &str, var: &str| {
        rep.rows
            .iter()
            .find(|r| r.source == src && r.var == var)
            .unwrap_or_else(|| panic!("no row {src} {var}"))
    };
    let r = row("part", "rhop");
    assert!((r.max - 0.5).abs() < 1e-4, "rhop max {}", r.max);
    assert!(r.worst_at.contains(&format!("Idp {id}")), "{}", r.worst_at);
    assert!((row("part", "pos").max - 1e-4).abs() < 1e-6);
    assert_eq!(row("part", "vel").max, 0.0);
    assert!((row("GaugesSWL_Swl_x02.csv", "swlz [m]").max - 1e-3).abs() < 1e-6);
    assert_eq!(row("GaugesSWL_Swl_z003.csv", "swlz [m]").max, 0.0);
    assert!(!rep.ok());
    assert_eq!(rep.exceeded.len(), 2, "rhop and the swlz of one gauge");
    assert_eq!(rsph(&["compare", s(&a), s(&b), "--tol", "rhop=0.1"]), 1);
    assert_eq!(
        rsph(&[
            "compare",
            s(&a),
            s(&b),
            "--tol",
            "rhop=1",
            "--tol",
            "pos=1e-3",
            "--tol",
            "swlz=0.01"
        ]),
        0
    );
    std::fs::remove_dir_all(out).ok();
}
