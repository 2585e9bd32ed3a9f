//! End-to-end latency of `reflex-nav node` over loopback DDS (issue 4, item 10): from a
//! `pose` message to the `step` it causes, p50 / p99 / max, at 100 Hz input with 3 and 1,000
//! obstacles; and the node process's CPU and resident memory, idle and busy.
//!
//! The peer is Eclipse Cyclone DDS through its Python binding (tests/py/node_peer.py
//! `latency`, in the test venv): the send time is taken just before the write, the receive
//! time in a DDS listener callback, so the numbers include the Python peer's own overhead
//! and are an upper bound on the node's. Run: `cargo bench --bench node_latency` (~40 s);
//! `-- --test` (or `cargo test --benches`) runs it once short: 20 poses per row.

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

const DOMAIN: u16 = 97;

/// Poses per row (measuring; smoke mode sends 20).
const POSES: usize = 1000;

fn main() {
    let smoke = smoke::smoke();
    let (poses, settle, idle) = if smoke {
        (20, Duration::from_millis(1500), Duration::from_secs(1))
    } else {
        (POSES, Duration::from_secs(2), Duration::from_secs(3))
    };
    let python = pyenv::python();
    let script = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/py/node_peer.py");
    // NODE_LATENCY_LOG=1: the node logs everything to a bag meanwhile (`--log`), to compare.
    let log_dir = tempfile::tempdir().expect("temp dir");
    let log_args: Vec<String> = if std::env::var("NODE_LATENCY_LOG").is_ok_and(|v| v == "1") {
        let d = log_dir.path().join("log");
        eprintln!("logging to {}", d.display());
        vec!["--log".into(), d.display().to_string()]
    } else {
        vec![]
    };
    let mut node = Command::new(env!("CARGO_BIN_EXE_reflex-nav"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .arg("node")
        .args(&log_args)
        .args([
            "--ros-args",
            "-p",
            "control_rate_hz:=1000.0",
            "-p",
            "pose_timeout_s:=5.0",
            "-p",
            "stuck_timeout_s:=0.0",
            "--log-level",
            "warn",
        ])
        .env("ROS_DOMAIN_ID", DOMAIN.to_string())
        .stdin(Stdio::null())
        .spawn()
        .expect("start the node");
    let pid = node.id();
    // The peer gives up after 30 s without a step; the bench after this.
    smoke::watchdog(
        Duration::from_secs(if smoke { 120 } else { 600 }),
        vec![pid],
    );
    std::thread::sleep(settle);
    let (c0, _) = proc_usage(pid);
    std::thread::sleep(idle);
    let (c1, rss_idle) = proc_usage(pid);
    let idle_cpu = 100.0 * (c1 - c0) / idle.as_secs_f64();

    let mut rows = Vec::new();
    for n in [3usize, 1000] {
        let mut peer = Command::new(&python)
            .arg(&script)
            .args([
                "latency",
                "--obstacles",
                &n.to_string(),
                "--poses",
                &poses.to_string(),
                "--rate",
                "100",
            ])
            .env("ROS_DOMAIN_ID", DOMAIN.to_string())
            .stdout(Stdio::piped())
            .spawn()
            .expect("start the peer");
        let mut lines = std::io::BufReader::new(peer.stdout.take().expect("stdout")).lines();
        let ready = lines.next().expect("ready line").expect("read");
        assert!(ready.contains("ready"), "{ready}");
        let (cpu0, _) = proc_usage(pid);
        let t0 = Instant::now();
        let mut rss_max = 0;
        let result = loop {
            // Sample RSS while the peer runs; its last line is the result.
            rss_max = rss_max.max(proc_usage(pid).1);
            if let Ok(Some(_)) = peer.try_wait() {
                break lines.next().expect("result line").expect("read");
            }
            std::thread::sleep(Duration::from_millis(200));
        };
        let (cpu1, _) = proc_usage(pid);
        let busy_cpu = 100.0 * (cpu1 - cpu0) / t0.elapsed().as_secs_f64();
        let v: serde_json::Value = serde_json::from_str(&result).expect("peer JSON");
        let mut lat: Vec<f64> = v["latencies_ms"]
            .as_array()
            .expect("latencies")
            .iter()
            .filter_map(|x| x.as_f64())
            .collect();
        lat.sort_by(f64::total_cmp);
        assert!(
            !lat.is_empty(),
            "{n} obstacles: no step answered a pose: {result}"
        );
        rows.push(serde_json::json!({
            "obstacles": n,
            "sent": v["sent"],
            "received": lat.len(),
            "p50_ms": percentile(&lat, 0.5),
            "p99_ms": percentile(&lat, 0.99),
            "max_ms": lat.last().copied().unwrap_or(f64::NAN),
            "busy_cpu_percent": busy_cpu,
            "busy_rss_kb": rss_max,
            "signals": v["signals"],
        }));
    }
    let _ = Command::new("kill")
        .arg("-TERM")
        .arg(pid.to_string())
        .status();
    let _ = node.wait();

    println!(
        "reflex-nav node: pose -> step over loopback DDS, 100 Hz input, {poses} poses per row (Cyclone DDS Python peer){}",
        if smoke {
            "; smoke mode, not a measurement"
        } else {
            ""
        }
    );
    println!(
        "| obstacles | received/sent | p50 ms | p99 ms | max ms | node CPU % | node RSS MiB |"
    );
    println!("| --- | --- | --- | --- | --- | --- | --- |");
    for r in &rows {
        println!(
            "| {} | {}/{} | {:.3} | {:.3} | {:.3} | {:.1} | {:.1} |",
            r["obstacles"],
            r["received"],
            r["sent"],
            r["p50_ms"].as_f64().unwrap_or(f64::NAN),
            r["p99_ms"].as_f64().unwrap_or(f64::NAN),
            r["max_ms"].as_f64().unwrap_or(f64::NAN),
            r["busy_cpu_percent"].as_f64().unwrap_or(f64::NAN),
            r["busy_rss_kb"].as_f64().unwrap_or(f64::NAN) / 1024.0
        );
    }
    println!(
        "| idle | - | - | - | - | {idle_cpu:.1} | {:.1} |",
        rss_idle as f64 / 1024.0
    );
    println!(
        "{}",
        serde_json::json!({"rows": rows, "idle_cpu_percent": idle_cpu, "idle_rss_kb": rss_idle})
    );
}
