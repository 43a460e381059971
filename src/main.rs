fn main() {
    // Rust ignores SIGPIPE, so a closed stdout (`rsph gencase ... | head`) made the next
    // println! panic with a backtrace. Back to the default, the process ends quietly there, as
    // other command-line tools do; every file is written atomically, so nothing is left half
    // written.
    //
    // A file-size limit (`ulimit -f`) kills a process that writes past it with SIGXFSZ;
    // ignored, the write fails with EFBIG instead, and the run stops with the file named and
    // its last whole Part to go on from, as on a full disk.
    #[cfg(unix)]
    // SAFETY: called first, before any thread exists; SIG_DFL and SIG_IGN are valid dispositions.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
        libc::signal(libc::SIGXFSZ, libc::SIG_IGN);
    }
    match rsph::cli::main_with(std::env::args().collect()) {
        Ok(code) => std::process::exit(code),
        Err(e) => {
            eprintln!("rsph: error: {e:#}");
            std::process::exit(1);
        }
    }
}
