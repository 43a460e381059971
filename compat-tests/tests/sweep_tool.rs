//! `tools/sweep.py --self-test` on xml-cases/Lituya2D at dp 32 to 2 s, two runs at a time: a
//! 2-value tau-y sweep whose table must have two rows of finite numbers, whose variant XMLs
//! must hold tau_yield = tau_y/rho and visco = mu_H/rho in the slide phase and nothing else
//! changed, and whose runs' Run.out must show the tau_yield they were given (the script prints
//! every check; `--nocapture` shows them).
//!
//! The script drives the rsph binary, which this crate does not build (it links rsph as a
//! library, so `CARGO_BIN_EXE_rsph` is not set here): the test takes
//! `$CARGO_TARGET_DIR/release/rsph`, else `target/release/rsph` of the workspace, and skips with
//! a message when it is absent (build it with `cargo build --release`; `cargo test --workspace
//! --release` builds it too) or when python3 is absent.

use std::path::PathBuf;
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn python3_or_skip() -> bool {
    match Command::new("python3").arg("--version").output() {
        Ok(o) if o.status.success() => true,
        _ => {
            eprintln!("skipping: python3 is absent");
            false
        }
    }
}

#[test]
fn sweep_self_test_on_lituya2d_dp32() {
    if !python3_or_skip() {
        return;
    }
    let Some(bin) = compat_tests::rsph_binary_or_skip() else { return };
    let modified = std::fs::metadata(&bin).and_then(|m| m.modified()).ok();
    println!("rsph binary: {} (modified {modified:?})", bin.display());
    let out = std::env::temp_dir().join(format!("rsph-sweep-selftest-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let o = Command::new("python3")
        .arg(root().join("tools/sweep.py"))
        .arg("--self-test")
        .arg(root().join("xml-cases/Lituya2D/Lituya2D_Def.xml"))
        .args(["--dp", "32", "--tmax", "2", "--jobs", "2", "--rsph"])
        .arg(&bin)
        .arg("--out")
        .arg(&out)
        .output()
        .expect("python3 tools/sweep.py");
    print!("{}", String::from_utf8_lossy(&o.stdout));
    eprint!("{}", String::from_utf8_lossy(&o.stderr));
    assert!(o.status.success(), "tools/sweep.py --self-test failed ({}); its files are in {}", o.status, out.display());
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(stdout.contains("checks passed") && !stdout.contains("FAIL"), "self-test output without its tally");
    let _ = std::fs::remove_dir_all(&out);
}
