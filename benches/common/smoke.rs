//! Smoke mode for the benches with their own harness (`node_latency`, `soak`), as criterion
//! has it: `cargo bench --bench NAME` measures; `cargo bench --bench NAME -- --test` and
//! `cargo test --benches` (CI, `.ci/run`) run each bench once, short, so that a bench that
//! no longer runs fails when it breaks, not when someone next measures.

/// Whether to run short: cargo passes `--bench` to benches under `cargo bench` only.
pub fn smoke() -> bool {
    let args: Vec<String> = std::env::args().collect();
    !args.iter().any(|a| a == "--bench") || args.iter().any(|a| a == "--test")
}

/// Ends the bench as failed after `limit` (a peer or node that hangs), killing `pids`.
pub fn watchdog(limit: std::time::Duration, pids: Vec<u32>) {
    std::thread::spawn(move || {
        std::thread::sleep(limit);
        eprintln!("bench timed out after {} s", limit.as_secs());
        for pid in pids {
            // SAFETY: kill(2) with a pid this bench started.
            unsafe { libc::kill(pid as i32, libc::SIGKILL) };
        }
        std::process::exit(1);
    });
}
