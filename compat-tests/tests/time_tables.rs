//! Parameters that follow a table in a file, and `<savedt>`, against real DualSPHysics v5.4 runs
//! of the same cases (compat-tests/data/time_tables, see PROVENANCE.md there): DualSPHysics'
//! ExternalDtFile and ExternalViscoFile examples, at dp 0.02 to 0.03 s, with tables of their own.
//!
//! - DtTable2D: `DtFixedFile` (a ramp, a hold and a jump of dt) and `<savedt>` with fullinfo
//!   and alldt: every step's dt, the per-interval statistics, PartInfo's `dterror`;
//! - ViscoTable2D: `ViscoTime` (Visco ramped from 0.02 to 0.5, then dropped to 0.05), Symplectic:
//!   the particles at 0.03 s; and the same case without the table, which must differ.

use std::path::{Path, PathBuf};

use compat_tests::{assert_matches_reference, max_distance_by_id, rsph_cli, run_steps};
use rsph::io::partdata::PartInfo;

fn data() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/time_tables")
}

fn scratch(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rsph-tables-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("scratch dir");
    d
}

fn run(def: &Path, out: &Path) {
    assert_eq!(rsph_cli(&["run", def.to_str().unwrap(), out.to_str().unwrap(), "-ompthreads:2"]), 0);
}

#[test]
fn dt_from_a_file_and_savedt_match_dualsphysics() {
    let out = scratch("dt");
    run(&data().join("DtTable2D_Def.xml"), &out);
    let reference = data().join("dsph54_dt");
    let (ours, theirs) = (run_steps(&out.join("Run.out")), run_steps(&reference.join("Run.out")));
    println!("steps: rsph {ours}, DualSPHysics {theirs}");
    assert_eq!(ours, theirs);
    // The dt of every step comes from the table: the same doubles. The limits dt1, dt2 and
    // the maxima behind them come from the flow (a few 1e-4 relative apart here).
    let tols = [
        ("DtAllInfo.csv:Dtf", 1e-18),
        ("Values", 0.0),
        ("Dtf_mean", 1e-18),
        ("Dtf_min", 1e-18),
        ("Dtf_max", 1e-18),
        ("Dt1_mean", 2e-6),
        ("Dt1_min", 2e-6),
        ("Dt2_mean", 2e-8),
        ("Dt2_min", 2e-8),
        ("AceMax_mean", 0.5),
        ("AceMax_max", 0.5),
    ];
    let rep = rsph::post::compare::compare(&out, &reference, &tols.map(|(v, t)| (v.to_string(), t))).expect("compare");
    print!("{}", rep.text());
    assert_eq!(rep.csv_compared, 2, "DtInfo.csv and DtAllInfo.csv");
    assert!(rep.unused_tols.is_empty(), "columns missing: {:?}", rep.unused_tols);
    assert!(rep.ok(), "dt statistics differ from DualSPHysics'");
    // DualSPHysics v5.4 writes the VelMax values under the FlexStrucDtMax header (and its 0s
    // under VelMax's); rsph writes them under their own.
    let column = |dir: &Path, name: &str| -> Vec<f64> {
        let t = std::fs::read_to_string(dir.join("DtInfo.csv")).expect("DtInfo.csv");
        let mut lines = t.lines();
        let k = lines.next().unwrap().split(';').position(|h| h == name).unwrap_or_else(|| panic!("no column {name}"));
        lines.map(|l| l.split(';').nth(k).unwrap().trim().parse().unwrap()).collect()
    };
    for stat in ["mean", "min", "max"] {
        let (a, b) = (column(&out, &format!("VelMax_{stat} [m/s]")), column(&reference, &format!("FlexStrucDtMax_{stat}")));
        let worst = a.iter().zip(&b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
        println!("VelMax_{stat}: rsph {a:?}, DualSPHysics {b:?}, largest difference {worst:.2e} m/s");
        assert!(worst < 1e-3 && a.len() == b.len(), "VelMax_{stat}");
        assert!(column(&reference, &format!("VelMax_{stat} [m/s]")).iter().all(|&x| x == 0.0));
    }
    // PartInfo's dterror: the largest excess of the table's dt over the variable one, per Part.
    let ours = PartInfo::read(out.join("data/PartInfo.ibi4")).expect("our PartInfo");
    let theirs = PartInfo::read(reference.join("data/PartInfo.ibi4")).expect("DualSPHysics' PartInfo");
    assert_eq!(ours.parts.len(), theirs.parts.len());
    for (a, b) in ours.parts.iter().zip(&theirs.parts) {
        let (ea, eb) = (a.item.get_f64("dterror").expect("our dterror"), b.item.get_f64("dterror").expect("their dterror"));
        println!("Part {}: dterror rsph {ea:e}, DualSPHysics {eb:e}", a.cpart);
        assert!((ea - eb).abs() <= 1e-4 * eb.abs().max(1e-9), "dterror of Part {}", a.cpart);
    }
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn visco_from_a_file_matches_dualsphysics() {
    let out = scratch("visco");
    run(&data().join("ViscoTable2D_Def.xml"), &out);
    let reference = data().join("dsph54_visco");
    let (ours, theirs) = (run_steps(&out.join("Run.out")), run_steps(&reference.join("Run.out")));
    println!("steps: rsph {ours}, DualSPHysics {theirs}");
    assert_eq!(ours, theirs);
    assert_matches_reference(&out, &reference, &[("pos", 1e-5), ("vel", 1e-3), ("np", 0.0)], 1);

    // Without the table the viscosity stays 0.02: the particles end up millimetres away.
    let dir = scratch("novisco");
    let text = std::fs::read_to_string(data().join("ViscoTable2D_Def.xml")).unwrap();
    let text: String = text.lines().filter(|l| !l.contains("ViscoTime")).map(|l| format!("{l}\n")).collect();
    let def = dir.join("NoTable_Def.xml");
    std::fs::write(&def, text).unwrap();
    let out2 = dir.join("out");
    run(&def, &out2);
    let worst = max_distance_by_id(&out2.join("data/Part_0006.bi4"), &reference.join("data/Part_0006.bi4"));
    println!("without ViscoTime: largest distance to DualSPHysics' particles {worst:.3e} m");
    assert!(worst > 1e-3, "the viscosity table makes no difference ({worst} m)");
    let _ = std::fs::remove_dir_all(&out);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn dt_fixed_and_its_file_together_are_refused() {
    let dir = scratch("both");
    let text = std::fs::read_to_string(data().join("DtTable2D_Def.xml")).unwrap();
    let text = text.replace("<parameter key=\"DtFixedFile\"", "<parameter key=\"DtFixed\" value=\"1e-5\" />\n            <parameter key=\"DtFixedFile\"");
    let def = dir.join("Both_Def.xml");
    std::fs::write(&def, text).unwrap();
    std::fs::copy(data().join("DtTable2D_dt.txt"), dir.join("DtTable2D_dt.txt")).unwrap();
    let v: Vec<String> = ["rsph", "run", def.to_str().unwrap(), dir.join("out").to_str().unwrap()].map(String::from).to_vec();
    let e = format!("{:#}", rsph::cli::main_with(v).expect_err("both given"));
    println!("{e}");
    assert!(e.contains("Both_Def.xml:") && e.contains("DtFixedFile") && e.contains("cannot be used at the same time"), "{e}");
    // A missing table names the file and the parameter's line.
    let text = std::fs::read_to_string(data().join("ViscoTable2D_Def.xml")).unwrap().replace("ViscoTable2D_visco.txt", "absent.txt");
    let def = dir.join("Missing_Def.xml");
    std::fs::write(&def, text).unwrap();
    let v: Vec<String> = ["rsph", "run", def.to_str().unwrap(), dir.join("out2").to_str().unwrap()].map(String::from).to_vec();
    let e = format!("{:#}", rsph::cli::main_with(v).expect_err("missing table"));
    println!("{e}");
    assert!(e.contains("Missing_Def.xml:") && e.contains("absent.txt") && e.contains("parameter["), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}
