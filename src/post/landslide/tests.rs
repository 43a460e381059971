//! End to end: a synthetic run folder written with the project's own bi4 writers, measured
//! through the command line, and the real DualSPHysics NN Poiseuille run read without a crash.

use std::path::Path;

use super::*;
use crate::post::fmt_g;
use crate::io::bi4::{self, Item, Value};
use crate::io::partdata::{write_part, PartHeader, CODE_HEAD};
use crate::io::testutil::{runs_dir, scratch_dir};

const DP: f64 = 0.01;
const NB: usize = 50;
const NW: usize = 1200;
const NS: usize = 80;

/// The case with `ny` particles across y (1: a 2D case).
fn header(ny: usize) -> PartHeader {
    PartHeader {
        app_name: "rsph landslide test".into(),
        case_name: "Slide".into(),
        data2d: ny == 1,
        map_pos_min: [0.0, 0.0, 0.0],
        map_pos_max: [2.0, (ny - 1) as f64 * DP, 1.0],
        case_np: ((NB + NW + NS) * ny) as u64,
        case_nfixed: (NB * ny) as u64,
        case_nfluid: ((NW + NS) * ny) as u64,
        dp: DP,
        h: 0.02,
        b: 1.0e5,
        rhop0: 1000.0,
        gamma: 7.0,
        mass_bound: 0.1,
        mass_fluid: 0.1,
        ..PartHeader::default()
    }
}

/// `Part_Head.ibi4` with three mk blocks: the slope wall (fixed, mk 11), the water (fluid mk 1)
/// and the slide (fluid mk 2), ids in that order.
fn write_head(data: &Path, ny: usize) {
    let h = header(ny);
    let mut it = Item::new("JPartDataHead");
    for (n, v) in [
        ("AppName", Value::Text(h.app_name.clone())),
        ("CaseName", Value::Text(h.case_name.clone())),
        ("Data2d", Value::Bool(h.data2d)),
        ("Dp", Value::Double(h.dp)),
        ("H", Value::Double(h.h)),
        ("B", Value::Double(h.b)),
        ("Gamma", Value::Double(h.gamma)),
        ("RhopZero", Value::Double(h.rhop0)),
        ("MassBound", Value::Double(h.mass_bound)),
        ("MassFluid", Value::Double(h.mass_fluid)),
        ("Gravity", Value::Float3([0.0, 0.0, -9.81])),
        ("CaseNp", Value::Ullong(h.case_np)),
        ("CaseNfixed", Value::Ullong(h.case_nfixed)),
        ("CaseNmoving", Value::Ullong(0)),
        ("CaseNfloat", Value::Ullong(0)),
        ("CaseNfluid", Value::Ullong(h.case_nfluid)),
    ] {
        it.set_value(n, v);
    }
    let mut mk = Item::new("MkBlocks");
    mk.set_value("Count", Value::Uint(3));
    for (i, (kind, m, mt, count)) in [("Fixed", 11, 0, NB * ny), ("Fluid", 1, 0, NW * ny), ("Fluid", 2, 1, NS * ny)].into_iter().enumerate() {
        let mut b = Item::new(format!("MkBlock_{i:03}"));
        b.values = vec![
            ("Type".into(), Value::Text(kind.into())),
            ("Mk".into(), Value::Uint(m)),
            ("MkType".into(), Value::Uint(mt)),
            ("Count".into(), Value::Uint(count as u32)),
        ];
        mk.items.push(b);
    }
    it.items.push(mk);
    bi4::write_file(data.join("Part_Head.ibi4"), CODE_HEAD, &[it]).unwrap();
}

/// Part k (t = 0.5 k s): a wall along the slope z = x − 1 (x 1 .. 1.5); water filling the basin
/// left of the slope to row `levels[k]` (z = 0.005 + 0.01 j) plus one drop on the slope line up at
/// (1.355, 0.355); a 20 x 4 slide rectangle from x = 0.205 + 0.1 k, z = 0.105 − 0.02 k, moving
/// at vx = 0.1 (k + 1). In 3D (`ny` > 1) every particle but the drop is repeated at y = 0, dp, ...
fn write_run(data: &Path, ny: usize) {
    std::fs::create_dir_all(data).unwrap();
    write_head(data, ny);
    let levels = [9, 14, 11];
    for (k, &top) in levels.iter().enumerate() {
        let mut p = PartData { header: header(ny), cpart: k as u32, time: 0.5 * k as f64, ..PartData::default() };
        // Particle `n` of a block starting at id `first`, copy `c` across y.
        let mut add = |first: usize, n: usize, c: usize, x: f64, z: f64, v: [f32; 3]| {
            p.idp.push((first + n * ny + c) as u32);
            p.pos.push([x, c as f64 * DP, z]);
            p.vel.push(v);
            p.rhop.push(1000.0);
        };
        for c in 0..ny {
            for i in 0..NB {
                let x = 1.0 + i as f64 * DP;
                add(0, i, c, x, x - 1.0 - DP, [0.0; 3]);
            }
            let mut n = 0;
            for j in 0..=top {
                for i in 0..70 {
                    let (x, z) = (0.505 + i as f64 * DP, 0.005 + j as f64 * DP);
                    if x <= 1.0 + z {
                        add(NB * ny, n, c, x, z, [0.0; 3]);
                        n += 1;
                    }
                }
            }
            if c == 0 {
                add(NB * ny, n, 0, 1.355, 0.355, [0.0; 3]);
            }
            assert!(n < NW);
            let v = [0.1 * (k + 1) as f32, 0.0, 0.0];
            for n in 0..NS {
                let (x, z) = (0.205 + 0.1 * k as f64 + (n % 20) as f64 * DP, 0.105 - 0.02 * k as f64 + (n / 20) as f64 * DP);
                add((NB + NW) * ny, n, c, x, z, v);
            }
        }
        write_part(data.join(format!("Part_{k:04}.bi4")), p, false).unwrap();
    }
}

fn rsph(args: &[&str]) -> i32 {
    crate::cli::main_with(args.iter().map(|s| s.to_string()).collect()).unwrap()
}

fn read(p: &Path) -> Vec<String> {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display())).lines().map(String::from).collect()
}

#[test]
fn synthetic_run_through_the_cli() {
    synthetic_run(1);
}

/// The same case three particles deep: a 3D run, measured on its x-z projection.
#[test]
fn synthetic_3d_run_through_the_cli() {
    synthetic_run(3);
}

fn synthetic_run(ny: usize) {
    let dir = scratch_dir("landslide");
    write_run(&dir.join("data"), ny);
    let prefix = dir.join("post/LS");
    let d = dir.to_str().unwrap();
    let p = prefix.to_str().unwrap();
    // DualSPHysics-style options, translated as for the other tools; the run folder, not data/.
    assert_eq!(rsph(&["rsph", "landslide", "-dirin", d, "-slidemk:2", "-watermk:1", "-runup:1,0,1.5,0.5", "-belowz:0.12", "-section:0.45", "-savecsv", p]), 0);

    // Run-up: the top water row next to the slope, the drop up the slope being spray.
    // (x of the row's last particle: 0.505 + 0.01 i <= 1 + z, rounded as %g prints it.)
    let r = read(&dir.join("post/LS_Runup.csv"));
    assert_eq!(r[0], "Part;Time [s];RunupZ [m];RunupX [m];Count");
    assert_eq!(r.len(), 4);
    for (row, z) in r[1..].iter().zip(["0.095", "0.145", "0.115"]) {
        let c: Vec<&str> = row.split(';').collect();
        assert_eq!(c[2], z, "{row}");
        let x: f64 = c[3].parse().unwrap();
        assert!((x - 1.0 - z.parse::<f64>().unwrap()).abs() <= DP, "{row}");
        assert!(c[4].parse::<usize>().unwrap() > 10, "{row}");
    }
    assert!(r[2].starts_with("1;0.5;0.145;"), "{}", r[2]);

    // Front: the rectangle 0.205 + 0.1 k .. 0.395 + 0.1 k, 4 rows (thickness 0.03) of 20.
    let f = read(&dir.join("post/LS_SlideFront.csv"));
    assert_eq!(f[0], "Part;Time [s];FrontX [m];FrontZ [m];RearX [m];Length [m];ThicknessMax [m];ThicknessMean [m];Count");
    let n = 80 * ny;
    assert_eq!(f[1], format!("0;0;0.395;0.135;0.205;0.19;0.03;0.03;{n}"));
    assert_eq!(f[3], format!("2;1;0.595;0.095;0.405;0.19;0.03;0.03;{n}"));

    // Below z = 0.12: rows 0.105, 0.115 of 4 at k = 0; all at k = 1, 2. Mass 0.1 each (kg/m
    // in 2D, kg in 3D).
    let b = read(&dir.join("post/LS_SlideBelow.csv"));
    let unit = if ny == 1 { "kg/m" } else { "kg" };
    let m = |f: usize| fmt_g(0.1 * (40 * f * ny) as f64);
    assert_eq!(
        b,
        [
            format!("Part;Time [s];FractionBelow [-];MassBelow [{unit}];Count"),
            format!("0;0;0.5;{};{}", m(1), n / 2),
            format!("1;0.5;1;{};{n}", m(2)),
            format!("2;1;1;{};{n}", m(2))
        ]
    );

    // Section x = 0.45 (±dp): columns 0.445 and 0.455 from k = 1; none at k = 0.
    let s = read(&dir.join("post/LS_SlideSection.csv"));
    assert_eq!(s[0], "Part;Time [s];VelMean [m/s];VelXMean [m/s];Count;SlideVelMean [m/s];SlideVelXMean [m/s];SlideCount");
    let ns = 8 * ny;
    assert_eq!(s[1], format!("0;0;nan;nan;0;0.1;0.1;{n}"));
    assert_eq!(s[2], format!("1;0.5;0.2;0.2;{ns};0.2;0.2;{n}"));
    assert_eq!(s[3], format!("2;1;0.3;0.3;{ns};0.3;0.3;{n}"));

    // The same through the library: the summary picks the peaks.
    let mut o = Options::new(&dir);
    o.slidemk = Some(MkFilter::parse("2").unwrap());
    o.watermk = Some(MkFilter::parse("1").unwrap());
    o.runup = Some(Slope { toe: [1.0, 0.0], top: [1.5, 0.5] });
    o.belowz = Some(0.12);
    o.section = Some(0.45);
    o.slidemass = Some(0.2);
    o.sel.last = Some(1);
    let rep = run(&o).unwrap();
    assert_eq!(rep.parts, [(0, 0.0), (1, 0.5)]);
    assert!((rep.below[0].mass - 8.0 * ny as f64).abs() < 1e-9, "-slidemass doubles the mass: {:?}", rep.below[0]);
    let sum = rep.summary(&o);
    assert!(sum.contains("run-up: max z = 0.145 m") && sum.contains("t = 0.5 s (Part 1)"), "{sum}");
    assert!(sum.contains("peak mean speed 0.2 m/s"), "{sum}");
    assert!(sum.contains("length = 0.19 m"), "{sum}");
    assert!(rep.files.is_empty(), "no -savecsv, no file");

    // Without the spray filter the drop on the slope sets the run-up (positions are float in
    // the Part files, hence the tolerance).
    o.runupmin = 0;
    assert!((run(&o).unwrap().runup[0].z - 0.355).abs() < 1e-6);

    // Slide measured backwards (-x): front and rear swap.
    o.slidedir = Dir::MinusX;
    let rep = run(&o).unwrap();
    assert!((rep.front[0].front_x - 0.205).abs() < 1e-6 && (rep.front[0].rear_x - 0.395).abs() < 1e-6, "{:?}", rep.front[0]);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn option_errors_name_the_problem() {
    let dir = scratch_dir("landslide-err");
    write_run(&dir.join("data"), 1);
    let mut o = Options::new(&dir);
    let e = |o: &Options| format!("{:#}", run(o).unwrap_err());
    assert!(e(&o).contains("nothing to measure"));
    o.runup = Some(Slope { toe: [1.0, 0.0], top: [1.5, 0.5] });
    assert!(e(&o).contains("-watermk"));
    o.watermk = Some(MkFilter::parse("1").unwrap());
    o.slidemk = Some(MkFilter::parse("1-2").unwrap());
    assert!(e(&o).contains("overlap"));
    o.slidemk = Some(MkFilter::parse("7").unwrap());
    let msg = e(&o);
    assert!(msg.contains("-slidemk: no particles of mk 7") && msg.contains("11, 1, 2"), "{msg}");
    o.slidemk = None;
    o.section = Some(0.3);
    assert!(e(&o).contains("-section needs the slide"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// The real DualSPHysics v5.0-NNewtonian run: its HBP phase (mk 2, the lower layer of the
/// channel) measured as a "slide" and the Newtonian layer (mk 1) as water on a "slope" along the
/// channel (the line from (0, 0) to (2, 0.5) through the mk 1 layer); there is no slide here,
/// this checks the real Part files are read and measured.
#[test]
fn real_nn_poiseuille_run_is_measured() {
    let Some(runs) = runs_dir() else { return };
    let run_dir = runs.join("nn_poiseuille/run");
    if !run_dir.is_dir() {
        eprintln!("skipping: {} is absent", run_dir.display());
        return;
    }
    let out = scratch_dir("landslide-nn");
    let prefix = out.join("NN");
    let xml = runs.join("nn_poiseuille/gencase/CasePoiseuilleNN.xml");
    let args = [
        "rsph", "landslide", "-dirin", run_dir.to_str().unwrap(), "-slidemk:2", "-watermk:1",
        "-runup:0,0,2,0.5", "-belowz:0.75", "-section:1", "-filexml", xml.to_str().unwrap(), "-savecsv", prefix.to_str().unwrap(),
    ];
    assert_eq!(rsph(&args), 0);
    let nparts = list_parts(&run_dir.join("data")).len();
    for name in ["Runup", "SlideFront", "SlideBelow", "SlideSection"] {
        let rows = read(&out.join(format!("NN_{name}.csv")));
        assert_eq!(rows.len(), nparts + 1, "{name}: a header and one row per Part");
        for r in &rows[1..] {
            let last: usize = r.rsplit(';').next().unwrap().parse().unwrap();
            assert!(last > 0, "{name}: counted particles in {r}");
        }
    }
    // Both phases have rhop 1000, so the phase mass is the Part's MassFluid.
    let mut o = Options::new(&run_dir);
    o.slidemk = Some(MkFilter::parse("2").unwrap());
    o.belowz = Some(0.75);
    o.sel.filexml = Some(xml);
    let rep = run(&o).unwrap();
    let h = PartData::read(&list_parts(&run_dir.join("data"))[0]).unwrap().header;
    let b = rep.below[0];
    assert!(b.count > 0 && (b.mass - b.count as f64 * h.dp * h.dp * 1000.0).abs() < 1e-9 * b.mass, "{b:?}");
    assert!(rep.mass_source.contains("nnphases"), "{}", rep.mass_source);
    let _ = std::fs::remove_dir_all(&out);
}

fn list_parts(d: &Path) -> Vec<PathBuf> {
    super::super::list_parts(d).unwrap().into_iter().map(|p| p.1).collect()
}

/// The real DualSPHysics 2D dam break, its water measured as a "slide": with the spray filter
/// off the front is the largest fluid x, which `post/front.csv` of the reference run holds (made
/// from every Part by an independent reader, `%f`); the filter changes the front of none of
/// the kept Parts.
#[test]
fn dam_break_front_matches_the_reference_front() {
    let Some(runs) = runs_dir() else { return };
    let run_dir = runs.join("dambreak2d_val_dp001");
    let reference = run_dir.join("post/front.csv");
    if !reference.is_file() {
        eprintln!("skipping: {} is absent", reference.display());
        return;
    }
    // Part → (FrontX, NpFluid).
    let refs: HashMap<u32, (f64, usize)> = read(&reference)[1..]
        .iter()
        .map(|r| {
            let c: Vec<&str> = r.split(';').collect();
            (c[0].parse().unwrap(), (c[4].parse().unwrap(), c[3].parse().unwrap()))
        })
        .collect();
    let mut o = Options::new(run_dir.join("run"));
    o.slidemk = Some(MkFilter::parse("1").unwrap());
    for slidemin in [0, 2] {
        o.slidemin = slidemin;
        let rep = run(&o).unwrap();
        assert!(rep.parts.len() >= 6, "{:?}", rep.parts);
        for ((num, _), f) in rep.parts.iter().zip(&rep.front) {
            let (x, np) = refs[num];
            assert!((f.front_x - x).abs() <= 5e-7, "Part {num}, -slidemin:{slidemin}: {} against {x}", f.front_x);
            if slidemin == 0 {
                assert_eq!(f.count, np, "Part {num}: every fluid particle of the Part");
            } else {
                assert!(f.count <= np);
            }
        }
    }
}
