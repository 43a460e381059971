//! Stopping a run cleanly: a `TERMINATE` file in the output folder (empty: stop at the next
//! PART; a number: the new TimeMax) and the interrupt flag a Ctrl-C sets. Every Part written
//! must stay readable and Run.out must say why the run stopped. And going on from a Part
//! (`-partbegin`), which must give the run that never stopped.

use std::path::{Path, PathBuf};
use std::sync::atomic::Ordering;

use rsph::io::partdata::PartData;
use rsph::runner::{run, RunOptions, RunSummary};
use rsph::scene::{load_input, Overrides, Scene};

fn case() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../xml-cases/CasePoiseuilleNN/CasePoiseuilleNN_Def.xml")
}

fn outdir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rsph-runctl-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("outdir");
    d
}

/// Runs the channel (TimeMax 5 s, a PART every 0.05 s) with `prepare` applied to the options.
fn run_case(dir: &Path, prepare: impl FnOnce(&RunOptions)) -> RunSummary {
    let input = load_input(&case()).expect("case");
    let scene = Scene::new(&input.case, &input.constants, &input.particles, &Overrides::default()).expect("scene");
    let opt = RunOptions::new(dir.to_path_buf());
    prepare(&opt);
    run(scene, input.particles.clone(), opt.clone()).expect("run")
}

/// Every Part file of the run reads back, with increasing times; returns their times.
fn parts_read_back(dir: &Path) -> Vec<f64> {
    let mut names: Vec<PathBuf> = std::fs::read_dir(dir.join("data"))
        .expect("data")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.file_name().and_then(|n| n.to_str()).is_some_and(|n| n.starts_with("Part_") && n.ends_with(".bi4")))
        .collect();
    names.sort();
    let times: Vec<f64> = names.iter().map(|p| PartData::read(p).unwrap_or_else(|e| panic!("{}: {e}", p.display())).time).collect();
    assert!(times.windows(2).all(|w| w[1] > w[0]), "times {times:?}");
    let leftovers: Vec<_> = std::fs::read_dir(dir.join("data")).expect("data").filter_map(|e| e.ok()).filter(|e| e.file_name().to_string_lossy().contains(".tmp")).collect();
    assert!(leftovers.is_empty(), "temporary files left: {leftovers:?}");
    times
}

#[test]
fn terminate_file_stops_at_the_next_part() {
    let dir = outdir("term");
    std::fs::write(dir.join("TERMINATE"), "").expect("TERMINATE");
    let s = run_case(&dir, |_| {});
    let times = parts_read_back(&dir);
    println!("stopped by {:?} at t = {:.4} s after {} PARTs; Part times {times:?}", s.stopped_by, s.time, s.parts);
    assert_eq!(s.stopped_by.as_deref(), Some("TERMINATE file"));
    assert!(s.time < 0.2 && times.len() <= 3, "ran on to {}", s.time);
    let log = std::fs::read_to_string(dir.join("Run.out")).expect("Run.out");
    assert!(log.contains("TERMINATE"), "Run.out does not say why it stopped");
}

#[test]
fn terminate_file_with_a_number_sets_the_new_time_max() {
    let dir = outdir("tmax");
    std::fs::write(dir.join("TERMINATE"), "0.2\n").expect("TERMINATE");
    let s = run_case(&dir, |_| {});
    let times = parts_read_back(&dir);
    println!("new TimeMax 0.2: ended at t = {:.4} s, {} PARTs, stopped_by {:?}", s.time, times.len(), s.stopped_by);
    assert!((0.2..0.2 + 0.01).contains(&s.time), "ended at {}", s.time);
    assert_eq!(times.len(), 5, "Parts at 0, 0.05, .., 0.2");
}

#[test]
fn interrupt_flag_writes_a_last_part_and_stops() {
    let dir = outdir("int");
    let d2 = dir.clone();
    let s = run_case(&dir, move |opt| {
        // The Ctrl-C handler only sets this flag; raise it once the first PART exists.
        let stop = opt.stop.clone();
        std::thread::spawn(move || {
            while !d2.join("data/Part_0001.bi4").exists() {
                std::thread::sleep(std::time::Duration::from_millis(5));
            }
            stop.store(true, Ordering::Relaxed);
        });
    });
    let times = parts_read_back(&dir);
    println!("interrupted: stopped by {:?} at t = {:.4} s; Part times {times:?}", s.stopped_by, s.time);
    assert_eq!(s.stopped_by.as_deref(), Some("interrupted (signal)"));
    assert!(s.time < 1.0, "ran on to {}", s.time);
    // The last Part is the state at the interrupt, not a PART boundary.
    assert!((times.last().copied().unwrap_or(0.0) - s.time).abs() < 1e-9);
}

fn rsph(args: &[&str]) {
    assert_eq!(compat_tests::rsph_cli(args), 0, "rsph {args:?}");
}

fn part(dir: &Path, n: u32) -> PartData {
    PartData::read(dir.join(format!("data/Part_{n:04}.bi4"))).expect("Part")
}

/// The two-phase channel (Symplectic, periodic, HBP) to 0.2 s in one go, and again from its
/// Part at 0.1 s in DualSPHysics' spelling: the restart writes the loaded state as its first
/// PART and, with the solver state rsph writes beside each Part, ends bit for bit where the
/// unbroken run ends. Without that state (`-svstate:0`, or a DualSPHysics Part) it restarts as
/// DualSPHysics does, says so in Run.out, and takes the same time steps (the Part carries
/// SymplecticDtPre) to the same end up to the single precision of the Part's positions.
#[test]
fn restart_from_a_part_continues_the_run() {
    let case = case();
    let case = case.to_str().expect("path");
    let common = ["-tmax:0.2", "-tout:0.1", "-ompthreads:2", "--quiet"];
    for with_state in [true, false] {
        let tag = if with_state { "" } else { "-nostate" };
        let (full, rest) = (outdir(&format!("full{tag}")), outdir(&format!("rest{tag}")));
        let svstate = if with_state { "-svstate:1" } else { "-svstate:0" };
        rsph(&[&["run", case, full.to_str().unwrap(), svstate][..], &common].concat());
        assert_eq!(full.join("data/Part_0001.rsph").exists(), with_state, "{svstate}: solver state beside Part 1");
        rsph(&[&["run", case, rest.to_str().unwrap(), "-partbegin:1", full.to_str().unwrap()][..], &common].concat());
        let head = rsph::io::partdata::PartHead::read(rest.join("data/Part_Head.ibi4")).expect("head");
        assert_eq!(head.first_part, 1, "Part_Head FirstPart");
        assert!(!rest.join("data/Part_0000.bi4").exists(), "the restart wrote a Part 0");
        let (a1, b1) = (part(&full, 1), part(&rest, 1));
        assert_eq!((a1.time, &a1.pos, &a1.vel, &a1.rhop), (b1.time, &b1.pos, &b1.vel, &b1.rhop), "the restart's first PART is not the loaded state");
        let (a, b) = (part(&full, 2), part(&rest, 2));
        let vmax = a.vel.iter().map(|v| f64::from(v[0].hypot(v[2]))).fold(0.0, f64::max);
        // `rsph compare`'s diff of the Parts both folders hold (1 and 2), matched by Idp:
        // nothing may differ with the state; without it, 1e-3 dp (dp = 0.025) is far above the
        // rounding of the Part's f32 positions and far below any difference in the physics.
        let tols: Vec<(String, f64)> = if with_state {
            ["pos", "vel", "rhop", "np"].map(|v| (v.to_string(), 0.0)).to_vec()
        } else {
            [("pos", 2.5e-5), ("vel", 1e-4 * vmax), ("rhop", 1e-2), ("np", 0.0)].map(|(v, t)| (v.to_string(), t)).to_vec()
        };
        let rep = rsph::post::compare::compare(&full, &rest, &tols).expect("compare");
        print!("{}", rep.text());
        // RunPARTs.csv: Steps (since the previous PART) of PART 2.
        let steps = |d: &Path| -> u64 {
            let csv = std::fs::read_to_string(d.join("RunPARTs.csv")).expect("csv");
            let row = csv.lines().find(|l| l.starts_with("2;")).expect("PART 2 row");
            row.split(';').nth(2).and_then(|s| s.parse().ok()).expect("steps")
        };
        println!(
            "{svstate}: restart at t = {:.6} s: Part_0002 at {:.9} / {:.9} s, steps {} / {} (peak speed {vmax:.4} m/s)",
            a1.time,
            a.time,
            b.time,
            steps(&full),
            steps(&rest)
        );
        assert_eq!(steps(&full), steps(&rest), "the restart took other time steps");
        if with_state {
            assert_eq!(a.time.to_bits(), b.time.to_bits(), "times {} and {}", a.time, b.time);
        } else {
            assert!((a.time - b.time).abs() < 1e-9, "times {} and {}", a.time, b.time);
        }
        assert_eq!(rep.parts_compared, 2, "Parts 1 and 2 compared");
        assert!(rep.ok(), "the restarted run went elsewhere");
        let log = std::fs::read_to_string(rest.join("Run.out")).expect("Run.out");
        assert!(log.contains("PartBegin=1") && log.contains("Restarting from"), "Run.out does not say it restarted");
        assert_eq!(log.contains("no solver state beside"), !with_state, "Run.out on the solver state");
    }
}

/// A Part of another case, one that is not there, or a restart into the run's own folder is
/// refused with the file named.
#[test]
fn restart_refuses_a_part_of_another_case() {
    let run = outdir("other");
    rsph(&["run", case().to_str().unwrap(), run.to_str().unwrap(), "-tmax:0.01", "-tout:0.01", "--quiet"]);
    let other = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../xml-cases/CaseDambreakVal2D/CaseDambreakVal2D_Def.xml");
    let args = |c: &Path, n: &str| -> Vec<String> {
        ["rsph", "run", c.to_str().unwrap(), outdir("refused").to_str().unwrap(), &format!("-partbegin:{n}"), run.to_str().unwrap(), "-tmax:0.02"].iter().map(|s| s.to_string()).collect()
    };
    let e = format!("{:#}", rsph::cli::main_with(args(&other, "1")).expect_err("another case's Part was taken"));
    println!("{e}");
    assert!(e.contains("Part_Head.ibi4") && e.contains("mk block"), "{e}");
    let e = format!("{:#}", rsph::cli::main_with(args(&case(), "7")).expect_err("a missing Part was taken"));
    println!("{e}");
    assert!(e.contains("Part_0007.bi4"), "{e}");
    // Into the folder of the run being restarted: refused, and nothing there is touched.
    let before = std::fs::read(run.join("Run.out")).expect("Run.out");
    let into_itself: Vec<String> = ["rsph", "run", case().to_str().unwrap(), run.to_str().unwrap(), "-partbegin:1", run.to_str().unwrap()].iter().map(|s| s.to_string()).collect();
    let e = format!("{:#}", rsph::cli::main_with(into_itself).expect_err("a restart over its own run was taken"));
    println!("{e}");
    assert!(e.contains("own OUTDIR"), "{e}");
    assert_eq!(std::fs::read(run.join("Run.out")).expect("Run.out"), before, "Run.out of the restarted run changed");
}

/// `-csvsep:1` (DualSPHysics' comma mode): Run.csv, RunPARTs.csv and the gauge CSVs use `,`
/// between fields, with as many fields per row as their headers.
#[test]
fn csv_separator_option() {
    let dir = outdir("csvsep");
    let case = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../xml-cases/CaseDambreakVal2D/CaseDambreakVal2D_Def.xml");
    rsph(&["run", case.to_str().unwrap(), dir.to_str().unwrap(), "-tmax:0.002", "-tout:0.001", "-csvsep:1", "--quiet"]);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir).expect("run folder").filter_map(|e| e.ok().map(|e| e.path())).filter(|p| p.extension().is_some_and(|x| x == "csv")).collect();
    files.sort();
    println!("{files:?}");
    assert!(files.len() >= 4, "Run.csv, RunPARTs.csv and the gauges: {files:?}");
    for f in &files {
        let text = std::fs::read_to_string(f).expect("csv");
        let rows: Vec<&str> = text.lines().filter(|l| !l.is_empty() && !l.starts_with("# ")).collect();
        let n = rows[0].split(',').count();
        // A `;` may remain inside a field: DualSPHysics swaps the thousands commas too (21;001).
        assert!(n > 2, "{}: not comma-separated", f.display());
        assert!(rows.iter().all(|r| r.split(',').count() == n), "{}: rows with other field counts than the header's {n}", f.display());
    }
}
