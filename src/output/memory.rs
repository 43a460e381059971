//! Run.out's memory report: what the solver's arrays hold, by what they hold, and the peak
//! resident memory of the process, each also per particle, so a run can be set against
//! DualSPHysics' "CPU Memory" and its process size on the same case.

use super::format::kint;

/// The process's peak resident set size in bytes, where the system tells it (Linux and the
/// BSDs through getrusage; `ru_maxrss` is in KiB there, in bytes on macOS).
pub fn peak_rss() -> Option<u64> {
    #[cfg(unix)]
    {
        let mut u: libc::rusage = unsafe { std::mem::zeroed() };
        // SAFETY: getrusage writes only into the struct it is given.
        if unsafe { libc::getrusage(libc::RUSAGE_SELF, &mut u) } != 0 || u.ru_maxrss <= 0 {
            return None;
        }
        let unit = if cfg!(target_os = "macos") { 1 } else { 1024 };
        Some(u.ru_maxrss as u64 * unit)
    }
    #[cfg(not(unix))]
    {
        None
    }
}

/// The report's lines: each array group in MiB and bytes per particle of `np` particles,
/// then the peak resident size.
pub fn report(arrays: &[(&str, usize)], np: u64, peak: Option<u64>) -> Vec<String> {
    let per = |b: u64| if np > 0 { b as f64 / np as f64 } else { 0.0 };
    let mib = |b: u64| b as f64 / 1048576.0;
    let mut l = vec![format!("Memory by array ({} particles at the start; capacity held at the last Part):", kint(np))];
    for &(name, b) in arrays.iter().filter(|e| e.1 > 0) {
        l.push(format!("  {name:.<38}: {:>9.2} MiB {:>7.1} B/particle", mib(b as u64), per(b as u64)));
    }
    let total: u64 = arrays.iter().map(|e| e.1 as u64).sum();
    l.push(format!("  {:.<38}: {:>9.2} MiB {:>7.1} B/particle", "arrays in all", mib(total), per(total)));
    match peak {
        Some(p) => l.push(format!("Peak memory (resident)...........: {} ({:.2} MiB, {:.1} B/particle)", kint(p), mib(p), per(p))),
        None => l.push("Peak memory (resident)...........: not known on this system".into()),
    }
    l
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn report_per_particle_and_peak() {
        let l = report(&[("positions (f64)", 2400), ("shifting sums", 0), ("hot f32 copy", 1600)], 100, Some(10_485_760));
        println!("{}", l.join("\n"));
        assert_eq!(l.len(), 5, "the empty array group is left out");
        assert!(l[1].contains("positions (f64)") && l[1].ends_with("24.0 B/particle"), "{}", l[1]);
        assert!(l[3].contains("arrays in all") && l[3].ends_with("40.0 B/particle"), "{}", l[3]);
        assert!(l[4].contains("10.00 MiB") && l[4].contains("104857.6 B/particle"), "{}", l[4]);
    }

    #[test]
    fn peak_rss_is_at_least_a_buffer_just_touched() {
        let Some(before) = peak_rss() else { return };
        let v = vec![1u8; 64 << 20];
        assert!(v.iter().step_by(4096).all(|&b| b == 1));
        let after = peak_rss().expect("known once");
        println!("peak RSS {before} -> {after} bytes");
        assert!(after >= 64 << 20 && after >= before, "{after}");
    }
}
