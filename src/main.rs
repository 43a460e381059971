fn main() {
    // Rust ignores SIGPIPE, so a closed stdout (`rsph gencase ... | head`) made the next
    // println! panic with a backtrace. Back to the default, the process ends quietly there, as
    // other command-line tools do; every file is written atomically, so nothing is left half
    // written.
    #[cfg(unix)]
    // SAFETY: called first, before any thread exists; SIG_DFL is a valid disposition.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    match rsph::cli::main_with(std::env::args().collect()) {
        Ok(code) => std::process::exit(code),
        Err(e) => {
            eprintln!("rsph: error: {e:#}");
            std::process::exit(1);
        }
    }
}
