//! `tools/report.py` on its cheapest point: the HBP Bingham channel at dp 0.05 to 5 s, rsph
//! only. The table must hold the run with its particles, steps and time, and its error against
//! the analytic ideal Bingham profile must be the one a correct measure gives at this
//! resolution: 6.2 % relative L2 (the regularised law, m = 100, creeps in the plug; DBC's wall
//! 0.40 dp inside), so it must lie within 3 % to 10 % (a profile taken at the wrong wall, in
//! the wrong units or of the wrong Part is far outside).
//!
//! Like `sweep_tool`, it drives the release rsph binary (`$CARGO_TARGET_DIR/release/rsph`, else
//! `target/release/rsph`) and skips with a message when it or python3 is absent.

use std::path::PathBuf;
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

#[test]
fn report_channel_point_has_the_analytic_error() {
    if !Command::new("python3").arg("--version").output().is_ok_and(|o| o.status.success()) {
        eprintln!("skipping: python3 is absent");
        return;
    }
    let Some(bin) = compat_tests::rsph_binary_or_skip() else { return };
    let out = std::env::temp_dir().join(format!("rsph-report-test-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let st = Command::new("python3")
        .arg(root().join("tools/report.py"))
        .args(["--cases", "channel", "--dps", "0.05", "--no-dsph", "--threads", "2", "--rsph"])
        .arg(&bin)
        .arg("--out")
        .arg(&out)
        .status()
        .expect("python3 tools/report.py");
    assert!(st.success(), "report.py failed: {st}");
    let csv = std::fs::read_to_string(out.join("report.csv")).expect("report.csv");
    let row: Vec<&str> = csv.lines().nth(1).expect("one row").split(';').collect();
    println!("report row: {row:?}");
    assert_eq!(&row[..3], &["channel", "rsph", "0.05"]);
    let num = |k: usize| row[k].parse::<f64>().unwrap_or(f64::NAN);
    assert!(num(3) > 500.0 && num(4) > 1000.0 && num(5) > 0.0, "particles, steps, wall: {row:?}");
    let e = num(7);
    println!("relative L2 against the analytic Bingham profile: {:.2} % (3 % to 10 % expected)", 100.0 * e);
    assert!((0.03..0.10).contains(&e), "error {e}");
    assert!(out.join("report.md").is_file() && out.join("channel.png").is_file());
    let _ = std::fs::remove_dir_all(&out);
}
