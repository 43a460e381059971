//! Disk and folder faults (issue 18, item 3): a run whose output folder cannot be written, or
//! whose disk fills up part way, stops with an error that names the file and the cause, leaves
//! every file written before whole, and goes on from its newest Part with `-partbegin` to the
//! end the unbroken run reaches, bit for bit.
//!
//! The faults are real: a 1 MiB tmpfs that the run fills, and that tmpfs remounted read-only.
//! Mounting needs root (CI runs as root); elsewhere the full-disk case is skipped with a
//! message and the read-only one uses a folder without write permission instead.

use std::path::{Path, PathBuf};
use std::process::Command;

fn rsph_exit(args: &[String]) -> (i32, String) {
    compat_tests::rsph_exit(&args.iter().map(String::as_str).collect::<Vec<_>>())
}

/// A size-limited tmpfs at `dir`, unmounted on drop.
struct Tmpfs(PathBuf);
impl Tmpfs {
    fn mount(dir: &Path, size: &str) -> Option<Tmpfs> {
        std::fs::create_dir_all(dir).ok()?;
        let ok = Command::new("mount").args(["-t", "tmpfs", "-o", &format!("size={size}"), "tmpfs"]).arg(dir).status().is_ok_and(|s| s.success());
        ok.then(|| Tmpfs(dir.to_path_buf()))
    }
    fn remount_read_only(&self) -> bool {
        Command::new("mount").args(["-o", "remount,ro"]).arg(&self.0).status().is_ok_and(|s| s.success())
    }
}
impl Drop for Tmpfs {
    fn drop(&mut self) {
        let _ = Command::new("umount").arg(&self.0).status();
    }
}

fn base(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rsph-disk-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("base");
    d
}

/// Every file under `dir` with its bytes, sorted by path.
fn files(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).expect("folder").filter_map(|e| e.ok()) {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else {
                out.push((p.clone(), std::fs::read(&p).expect("file")));
            }
        }
    }
    out.sort();
    out
}

#[test]
fn a_full_disk_stops_the_run_with_the_file_named_and_it_goes_on_from_its_last_part() {
    let b = base("full");
    let Some(fs) = Tmpfs::mount(&b.join("disk"), "1m") else {
        eprintln!("skipping: cannot mount a size-limited tmpfs here (needs root)");
        return;
    };
    let out = fs.0.join("run");
    let (code, err) = rsph_exit(&compat_tests::dambreak2d_coarse_args(&out, 0.1));
    println!("exit code {code}: {err}");
    assert_ne!(code, 0, "a run on a full disk ended with exit code 0");
    assert!(err.contains("No space left on device"), "the cause is not named: {err}");
    assert!(err.contains(&out.display().to_string()), "the file is not named: {err}");
    compat_tests::assert_run_folder_whole(&out);
    let leftovers: Vec<_> = files(&out).into_iter().map(|f| f.0).filter(|p| p.to_string_lossy().ends_with(".tmp")).collect();
    assert!(leftovers.is_empty(), "temporary files left on the full disk: {leftovers:?}");
    let last = *compat_tests::part_numbers(&out).last().expect("a Part was written before the disk filled");
    assert!(err.contains(&format!("-partbegin:{last} ")), "the error does not say to go on from Part {last}: {err}");

    // Go on from that Part elsewhere; the end is the unbroken run's, bit for bit.
    let (rest, full) = (b.join("rest"), b.join("unbroken"));
    let mut args = compat_tests::dambreak2d_coarse_args(&rest, 0.1);
    args.extend([format!("-partbegin:{last}"), out.join("data").display().to_string()]);
    assert_eq!(rsph_exit(&args), (0, String::new()), "the restart from Part {last}");
    assert_eq!(rsph_exit(&compat_tests::dambreak2d_coarse_args(&full, 0.1)).0, 0, "the unbroken run");
    let n = *compat_tests::part_numbers(&full).last().expect("Parts");
    let read = |d: &Path| rsph::io::partdata::PartData::read(d.join(format!("data/Part_{n:04}.bi4"))).expect("Part");
    let (a, r) = (read(&full), read(&rest));
    assert!(a.time == r.time && a.step == r.step && a.idp == r.idp && a.pos == r.pos && a.vel == r.vel && a.rhop == r.rhop, "Part {n} of the restart differs from the unbroken run's");
    println!("disk full after Part {last}; the restart from it ends at Part {n}, t = {:.6} s, {} steps, as the unbroken run", r.time, r.step);
    drop(fs);
    let _ = std::fs::remove_dir_all(&b);
}

#[test]
fn a_folder_that_cannot_be_written_is_refused_by_name_and_its_files_stay_intact() {
    let b = base("ro");
    let fs = Tmpfs::mount(&b.join("disk"), "16m");
    let out = match &fs {
        Some(f) => f.0.join("run"),
        None => b.join("run"),
    };
    // An earlier run in the folder, then the folder made read-only and the case run into it again.
    assert_eq!(rsph_exit(&compat_tests::dambreak2d_coarse_args(&out, 0.02)).0, 0, "the first run");
    let before = files(&out);
    let made_read_only = match &fs {
        Some(f) => f.remount_read_only(),
        None => {
            use std::os::unix::fs::PermissionsExt;
            let ro = |p: &Path| std::fs::set_permissions(p, std::fs::Permissions::from_mode(0o555)).is_ok();
            ro(&out) && ro(&out.join("data"))
        }
    };
    assert!(made_read_only, "could not make {} read-only", out.display());
    let (code, err) = rsph_exit(&compat_tests::dambreak2d_coarse_args(&out, 0.02));
    println!("exit code {code}: {err}");
    if fs.is_none() && code == 0 {
        eprintln!("skipping the rest: this user writes into folders without write permission (root without a tmpfs)");
        return;
    }
    assert_ne!(code, 0, "a run into a read-only folder ended with exit code 0");
    assert!(err.contains("Read-only file system") || err.contains("Permission denied"), "the cause is not named: {err}");
    assert!(err.contains(&out.display().to_string()), "the file is not named: {err}");
    assert!(files(&out) == before, "files of the earlier run changed");
    println!("{} files of the earlier run intact", before.len());
    drop(fs);
    let _ = std::fs::remove_dir_all(&b);
}
