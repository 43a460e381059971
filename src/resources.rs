//! What the machine can hold, and the checks that refuse a case before it fills the memory. A
//! mistyped dp (0.0001 for 0.001) gives a 3D case a thousand times its particles: that must
//! be an error that says so before anything large is allocated, not a machine that swaps
//! until the kernel's OOM killer ends the process.
//!
//! The available memory is the kernel's own estimate (`MemAvailable` of /proc/meminfo),
//! capped by the cgroup v2 limit of the process (`memory.max` less `memory.current`): two
//! numbers read from text files, which a system-information crate would bring along with much
//! that is not needed here. On other systems it is unknown and only the particle limit holds.

use std::path::Path;

/// `-maxparticles`'s default: more particles than any case of this project's corpus by two
/// orders of magnitude, and already about 12 GiB for a Newtonian run. A case above it asks
/// for `-maxparticles:N` (or 0, no limit).
pub const DEFAULT_MAX_PARTICLES: u64 = 50_000_000;

/// Bytes per particle of `rsph gencase` with its output: the particle set (46), the per-mk
/// cell lists of the collection (16) and the output's copies on their way to the files.
pub const GENCASE_BYTES_PER_PARTICLE: u64 = 150;

/// Bytes per particle of a run, measured on this project's cases (Run.out's memory report and
/// the peak resident size less the process's 15.6 MiB floor, session 15): the 3D dam break
/// peaks at 153 B/particle at 871,855 particles and 163 at 224,353 (where the sort keeps
/// whole elements in its scratch); the Lituya section with two phases at 218,042 particles
/// peaks at 421 B/particle (session 23), 106 of them the SPH velocity gradients and the
/// neighbour lists they are computed on, which in 3D hold about five times the neighbours.
/// The case's particle set is dropped before the solver sorts, so the start stays below the
/// steady state.
pub fn run_bytes_per_particle(d3: bool, multiphase: bool) -> u64 {
    match (multiphase, d3) {
        (false, _) => 175,
        (true, false) => 420,
        (true, true) => 1100,
    }
}

/// [`run_bytes_per_particle`] of `case`: 3D unless its definition or GenCase output says 2D,
/// two-phase when it has `<nnphases>`.
pub fn case_bytes_per_particle(case: &crate::case::Case) -> u64 {
    let d3 = !case.geometry.as_ref().is_some_and(|g| g.data2d) && !case.constants.as_ref().is_some_and(|c| c.data2d);
    run_bytes_per_particle(d3, !case.special.phases.is_empty())
}

/// What a case may take.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Budget {
    /// 0: no limit.
    pub max_particles: u64,
    /// What each particle will cost the caller (gencase alone, or a run).
    pub bytes_per_particle: u64,
    /// Bytes the machine can give; None when unknown.
    pub available: Option<u64>,
}

impl Budget {
    /// `rsph gencase`'s budget on this machine.
    pub fn gencase(max_particles: u64) -> Budget {
        Budget { max_particles, bytes_per_particle: GENCASE_BYTES_PER_PARTICLE, available: available_memory() }
    }

    /// The budget of a run of `case` on this machine.
    pub fn run(max_particles: u64, case: &crate::case::Case) -> Budget {
        Budget { max_particles, bytes_per_particle: case_bytes_per_particle(case), available: available_memory() }
    }

    /// Refuses `bytes` for `what` when the machine does not have them.
    pub fn check_bytes(&self, bytes: u64, what: &str) -> Result<(), String> {
        match self.available {
            Some(a) if bytes > a => Err(format!("{what} needs about {}, and this machine has {} available", size(bytes), size(a))),
            _ => Ok(()),
        }
    }

    /// Refuses `n` particles above the limit or beyond the memory.
    pub fn check_particles(&self, n: u64) -> Result<(), String> {
        if self.max_particles > 0 && n > self.max_particles {
            return Err(format!(
                "the case makes {n} particles, more than -maxparticles ({}): check dp, or pass -maxparticles:{n} (0 for no limit) to go on",
                self.max_particles
            ));
        }
        self.check_bytes(n.saturating_mul(self.bytes_per_particle), &format!("{n} particles at about {} bytes each", self.bytes_per_particle))
    }
}

/// A byte count as people read it.
pub fn size(b: u64) -> String {
    let b = b as f64;
    if b >= 1024.0 * 1024.0 * 1024.0 {
        format!("{:.1} GiB", b / (1024.0 * 1024.0 * 1024.0))
    } else {
        format!("{:.1} MiB", b / (1024.0 * 1024.0))
    }
}

/// Bytes the machine can give this process now, if the system says.
pub fn available_memory() -> Option<u64> {
    let meminfo = std::fs::read_to_string("/proc/meminfo").ok().and_then(|t| mem_available(&t));
    let cgroup = cgroup_room(Path::new("/sys/fs/cgroup"));
    match (meminfo, cgroup) {
        (Some(a), Some(b)) => Some(a.min(b)),
        (a, b) => a.or(b),
    }
}

/// `MemAvailable:   123456 kB` of /proc/meminfo, in bytes.
fn mem_available(meminfo: &str) -> Option<u64> {
    let line = meminfo.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}

/// Room left under the cgroup v2 memory limit (`max` is no limit).
fn cgroup_room(dir: &Path) -> Option<u64> {
    let max: u64 = std::fs::read_to_string(dir.join("memory.max")).ok()?.trim().parse().ok()?;
    let used: u64 = std::fs::read_to_string(dir.join("memory.current")).ok().and_then(|t| t.trim().parse().ok()).unwrap_or(0);
    Some(max.saturating_sub(used))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn meminfo_and_cgroup_are_read() {
        assert_eq!(mem_available("MemTotal: 100 kB\nMemAvailable:    2048 kB\n"), Some(2 << 20));
        assert_eq!(mem_available("MemTotal: 100 kB\n"), None);
        let d = std::env::temp_dir().join(format!("rsph-cgroup-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        std::fs::write(d.join("memory.max"), "max\n").unwrap();
        assert_eq!(cgroup_room(&d), None, "no limit");
        std::fs::write(d.join("memory.max"), "1000000\n").unwrap();
        std::fs::write(d.join("memory.current"), "400000\n").unwrap();
        assert_eq!(cgroup_room(&d), Some(600000));
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn the_budget_refuses_by_count_and_by_memory() {
        let b = Budget { max_particles: 1000, bytes_per_particle: 100, available: Some(50_000) };
        assert!(b.check_particles(400).is_ok());
        let e = b.check_particles(1001).unwrap_err();
        assert!(e.contains("-maxparticles:1001"), "{e}");
        let e = b.check_particles(600).unwrap_err();
        assert!(e.contains("available"), "{e}");
        let unlimited = Budget { max_particles: 0, available: None, ..b };
        assert!(unlimited.check_particles(u64::MAX).is_ok());
    }
}
