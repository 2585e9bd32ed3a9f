//! The `reflex-nav` binary: one command with subcommands (SPEC.md §3).

mod cli;

use clap::Parser;

fn main() -> std::process::ExitCode {
    ignore_file_size_signal();
    let args = cli::Cli::parse();
    match cli::run(args) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            std::process::ExitCode::FAILURE
        }
    }
}

/// A file-size limit (`ulimit -f`, RLIMIT_FSIZE) must look like a full disk, not kill the
/// process: with SIGXFSZ ignored a write past the limit fails with EFBIG, and the node's
/// logging and `~/save_model` report it while the robot keeps being driven.
fn ignore_file_size_signal() {
    // SAFETY: setting a signal's disposition to SIG_IGN installs no handler code; it is
    // done first thing in main, before any other thread exists.
    unsafe {
        libc::signal(libc::SIGXFSZ, libc::SIG_IGN);
    }
}
