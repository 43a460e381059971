//! Stopping a run cleanly: a `TERMINATE` file in the output folder (empty: stop at the next
//! PART; a number: the new TimeMax) and the interrupt flag a Ctrl-C sets. Every Part written
//! must stay readable and Run.out must say why the run stopped.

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
    run(scene, &input.particles, &opt).expect("run")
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
