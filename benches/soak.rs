//! The soak (issue 11 §2): `reflex-nav node` for 10 minutes at 100 Hz pose with 1,000
//! obstacles (republished at 10 Hz), logging on (`log_path`, and the terminal log at its
//! default level). Reports, per minute: pose → step latency p50 / p99 / max and poses
//! unanswered, the node's CPU time per pose, and its resident memory; overall: resident
//! memory growth after a one-minute warm-up and the log's dropped-message count.
//!
//! The peer is Eclipse Cyclone DDS through its Python binding (tests/py/fault_peer.py
//! `soak`), so latencies include the peer's own overhead. Run (docs/soak.md):
//! `nice -n 10 cargo bench --bench soak` (SOAK_SECONDS=600 by default, SOAK_OBSTACLES=1000,
//! SOAK_RATE=100). Results also go to `target/soak/results.json`. `-- --test` (or `cargo test
//! --benches`) runs it once short: 5 s, results in `target/soak-smoke/`.

#[path = "common/proc_stats.rs"]
mod proc_stats;
#[path = "../tests/common/pyenv.rs"]
mod pyenv;
#[path = "common/smoke.rs"]
mod smoke;
use proc_stats::{percentile, proc_usage};

use std::io::BufRead;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const DOMAIN: u16 = 189;

fn env_or(name: &str, default: f64) -> f64 {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// One sample of the node's usage, `t` seconds after the peer started sending.
struct Sample {
    t: f64,
    cpu_s: f64,
    rss_kib: u64,
    /// Of `rss_kib`: anonymous pages (the heap, thread stacks) and file pages (the binary).
    anon_kib: u64,
    file_kib: u64,
}

/// Kills these processes (SIGKILL) when dropped; harmless for those already gone.
struct KillOnDrop(Vec<u32>);

impl Drop for KillOnDrop {
    fn drop(&mut self) {
        for pid in &self.0 {
            // SAFETY: kill(2) with a pid this bench started.
            unsafe { libc::kill(*pid as i32, libc::SIGKILL) };
        }
    }
}

/// A `/proc/PID/status` field in KiB (0 if absent).
fn status_kib(pid: u32, field: &str) -> u64 {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).unwrap_or_default();
    status
        .lines()
        .find(|l| l.starts_with(field))
        .and_then(|l| l.split_whitespace().nth(1))
        .and_then(|v| v.parse().ok())
        .unwrap_or(0)
}

/// The pid of the child of `parent` whose command is `name` (heaptrack's child), waiting
/// for it up to 10 s; `parent` if none.
fn child_named(parent: u32, name: &str) -> u32 {
    let end = Instant::now() + Duration::from_secs(10);
    while Instant::now() < end {
        let found = std::fs::read_dir("/proc").ok().and_then(|d| {
            d.filter_map(|e| e.ok()?.file_name().to_str()?.parse::<u32>().ok())
                .find(|pid| {
                    let stat =
                        std::fs::read_to_string(format!("/proc/{pid}/stat")).unwrap_or_default();
                    let ppid = stat
                        .rsplit_once(')')
                        .and_then(|(_, r)| r.split_whitespace().nth(1));
                    stat.contains(&format!("({name})")) && ppid == Some(&parent.to_string())
                })
        });
        if let Some(pid) = found {
            return pid;
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    parent
}

fn main() {
    let smoke = smoke::smoke();
    let seconds = env_or("SOAK_SECONDS", if smoke { 5.0 } else { 600.0 });
    let rate = env_or("SOAK_RATE", 100.0);
    let obstacles = env_or("SOAK_OBSTACLES", 1000.0) as usize;
    let beams = env_or("SOAK_SCAN_BEAMS", 720.0) as usize;
    let python = pyenv::python();
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let out_dir = root.join(if smoke {
        "target/soak-smoke"
    } else {
        "target/soak"
    });
    let _ = std::fs::remove_dir_all(&out_dir);
    std::fs::create_dir_all(&out_dir).expect("target/soak");
    let log_dir = out_dir.join("node-log");
    let node_out = std::fs::File::create(out_dir.join("node.log")).expect("node.log");
    // SOAK_HEAPTRACK=FILE: the node runs under heaptrack (its own child; sampled as such).
    let heaptrack = std::env::var("SOAK_HEAPTRACK").ok();
    let mut node = match &heaptrack {
        Some(file) => {
            let mut c = Command::new("heaptrack");
            c.args(["-o", file]).arg(env!("CARGO_BIN_EXE_reflex-nav"));
            c
        }
        None => Command::new(env!("CARGO_BIN_EXE_reflex-nav")),
    };
    let obstacle_source = if beams > 0 { "both" } else { "topic" };
    let mut node = node
        .current_dir(root)
        .args(["node", "--ros-args", "-p"])
        .arg(format!("log_path:={}", log_dir.display()))
        .args([
            "-p",
            "control_rate_hz:=1000.0",
            "-p",
            "stuck_timeout_s:=0.0",
            "-p",
            "pose_timeout_s:=5.0",
            "-p",
        ])
        .arg(format!("obstacle_source:={obstacle_source}"))
        .env("ROS_DOMAIN_ID", DOMAIN.to_string())
        .stdout(node_out.try_clone().expect("log"))
        .stderr(node_out)
        .spawn()
        .expect("start the node");
    let pid = if heaptrack.is_some() {
        child_named(node.id(), "reflex-nav")
    } else {
        node.id()
    };
    let mut peer = Command::new(&python)
        .arg(root.join("tests/py/fault_peer.py"))
        .arg("soak")
        .args([
            "--seconds",
            &seconds.to_string(),
            "--rate",
            &rate.to_string(),
        ])
        .args(["--obstacles", &obstacles.to_string()])
        .args(["--scan-beams", &beams.to_string()])
        .env("ROS_DOMAIN_ID", DOMAIN.to_string())
        .stdout(Stdio::piped())
        .spawn()
        .expect("start the peer");
    // A panic below must not leave the node (and the peer) running on the soak's domain.
    let _guard = KillOnDrop(vec![pid, node.id(), peer.id()]);
    // The peer gives up after 30 s without a step; the bench a minute after the soak.
    let limit = Duration::from_secs_f64(seconds + 60.0);
    smoke::watchdog(limit, vec![pid, node.id(), peer.id()]);
    let mut lines = std::io::BufReader::new(peer.stdout.take().expect("stdout")).lines();
    let ready = lines.next().expect("peer ready line").expect("read");
    assert!(ready.contains("ready"), "{ready}");
    let start = Instant::now();
    eprintln!(
        "soak: {seconds} s at {rate} Hz, {obstacles} obstacles, {beams}-beam scan at 10 Hz; node pid {pid}"
    );

    // Sample the node every 5 s while the peer runs (its result is the next line).
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let line = lines.next().and_then(Result::ok).unwrap_or_default();
        let _ = tx.send(line);
    });
    let mut samples = Vec::new();
    let result = loop {
        let (cpu_s, rss_kib) = proc_usage(pid);
        samples.push(Sample {
            t: start.elapsed().as_secs_f64(),
            cpu_s,
            rss_kib,
            anon_kib: status_kib(pid, "RssAnon:"),
            file_kib: status_kib(pid, "RssFile:"),
        });
        if let Ok(line) = rx.recv_timeout(Duration::from_secs(5)) {
            break line;
        }
    };
    let _ = peer.wait();
    let _ = Command::new("kill")
        .args(["-INT", &pid.to_string()])
        .status();
    let _ = node.wait();
    let v: serde_json::Value = serde_json::from_str(&result).expect("peer JSON");
    report(&v, &samples, &out_dir, seconds, rate, obstacles);
}

fn report(
    v: &serde_json::Value,
    samples: &[Sample],
    out_dir: &std::path::Path,
    seconds: f64,
    rate: f64,
    obstacles: usize,
) {
    let send: Vec<f64> = v["send_s"]
        .as_array()
        .expect("send_s")
        .iter()
        .map(|x| x.as_f64().unwrap_or(0.0))
        .collect();
    let lat: Vec<Option<f64>> = v["latency_ms"]
        .as_array()
        .expect("latency_ms")
        .iter()
        .map(|x| x.as_f64())
        .collect();
    assert!(lat.iter().any(Option::is_some), "no step answered a pose");
    let minutes = (seconds / 60.0).ceil().max(1.0) as usize;
    let usage_at = |t: f64| {
        samples
            .iter()
            .min_by(|a, b| (a.t - t).abs().total_cmp(&(b.t - t).abs()))
            .map(|s| (s.cpu_s, s.rss_kib))
            .unwrap_or((0.0, 0))
    };
    println!(
        "| minute | poses | unanswered | p50 ms | p99 ms | max ms | node CPU µs/pose | RSS MiB (end) |"
    );
    println!("| --- | --- | --- | --- | --- | --- | --- | --- |");
    let mut rows = Vec::new();
    for m in 0..minutes {
        let (t0, t1) = (m as f64 * 60.0, ((m + 1) as f64 * 60.0).min(seconds));
        let idx: Vec<usize> = (0..send.len())
            .filter(|&i| send[i] >= t0 && send[i] < t1)
            .collect();
        let mut l: Vec<f64> = idx.iter().filter_map(|&i| lat[i]).collect();
        l.sort_by(f64::total_cmp);
        let unanswered = idx.len() - l.len();
        let (c0, _) = usage_at(t0);
        let (c1, rss) = usage_at(t1);
        let cpu_per = if idx.is_empty() {
            f64::NAN
        } else {
            (c1 - c0) / idx.len() as f64 * 1e6
        };
        let row = serde_json::json!({
            "minute": m + 1, "poses": idx.len(), "unanswered": unanswered,
            "p50_ms": percentile(&l, 0.5), "p99_ms": percentile(&l, 0.99),
            "max_ms": l.last().copied().unwrap_or(f64::NAN),
            "cpu_us_per_pose": cpu_per, "rss_mib": rss as f64 / 1024.0,
        });
        println!(
            "| {} | {} | {} | {:.2} | {:.2} | {:.1} | {:.0} | {:.1} |",
            m + 1,
            idx.len(),
            unanswered,
            percentile(&l, 0.5),
            percentile(&l, 0.99),
            l.last().copied().unwrap_or(f64::NAN),
            cpu_per,
            rss as f64 / 1024.0
        );
        rows.push(row);
    }
    // Warm-up: the first minute (or the first sixth of a shorter run).
    let warm = (seconds / 6.0).min(60.0);
    let after: Vec<&Sample> = samples.iter().filter(|s| s.t >= warm).collect();
    let rss_first = after.first().map_or(0, |s| s.rss_kib);
    let rss_last = after.last().map_or(0, |s| s.rss_kib);
    let rss_max = after.iter().map(|s| s.rss_kib).max().unwrap_or(0);
    let node_log = std::fs::read_to_string(out_dir.join("node.log")).unwrap_or_default();
    let summary = node_log
        .lines()
        .rfind(|l| l.contains("messages,") && l.contains("dropped"))
        .unwrap_or("no log summary")
        .to_string();
    let metadata =
        std::fs::read_to_string(out_dir.join("node-log/metadata.yaml")).unwrap_or_default();
    let dropped_meta = metadata
        .lines()
        .find(|l| l.contains("reflex_nav.dropped_messages"))
        .map(|l| l.trim().to_string())
        .unwrap_or_else(|| "no dropped count in metadata.yaml".into());
    println!(
        "RSS after warm-up ({warm:.0} s): first {:.2} MiB, last {:.2} MiB, max {:.2} MiB: growth {:+.0} KiB (last - first), {:+.0} KiB (max - first)",
        rss_first as f64 / 1024.0,
        rss_last as f64 / 1024.0,
        rss_max as f64 / 1024.0,
        rss_last as f64 - rss_first as f64,
        rss_max as f64 - rss_first as f64
    );
    let (first, last) = (after.first(), after.last());
    let growth = |f: fn(&Sample) -> u64| match (first, last) {
        (Some(a), Some(b)) => f(b) as f64 - f(a) as f64,
        _ => f64::NAN,
    };
    println!(
        "of which anonymous (heap, stacks) {:+.0} KiB, file-backed (the binary's pages) {:+.0} KiB",
        growth(|s| s.anon_kib),
        growth(|s| s.file_kib)
    );
    // Settling (the allocator's arenas reaching their working size) shows as growth early
    // and none late; a leak grows the same in both halves.
    let mid = (warm + seconds) / 2.0;
    let half = |from: f64, to: f64| {
        let at = |t: f64| {
            after
                .iter()
                .min_by(|a, b| (a.t - t).abs().total_cmp(&(b.t - t).abs()))
                .map_or(0, |s| s.rss_kib)
        };
        at(to) as f64 - at(from) as f64
    };
    println!(
        "RSS growth by half: {warm:.0}-{mid:.0} s {:+.0} KiB, {mid:.0}-{seconds:.0} s {:+.0} KiB",
        half(warm, mid),
        half(mid, seconds)
    );
    println!("node log: {summary}");
    println!("metadata.yaml: {dropped_meta}");
    let all = serde_json::json!({
        "seconds": seconds, "rate_hz": rate, "obstacles": obstacles, "minutes": rows,
        "rss_after_warmup_kib": {"first": rss_first, "last": rss_last, "max": rss_max},
        "samples": samples.iter().map(|s| serde_json::json!([s.t, s.cpu_s, s.rss_kib, s.anon_kib, s.file_kib])).collect::<Vec<_>>(),
        "log_summary": summary, "metadata_dropped": dropped_meta,
    });
    let _ = std::fs::write(
        out_dir.join("results.json"),
        serde_json::to_string_pretty(&all).unwrap_or_default(),
    );
}
