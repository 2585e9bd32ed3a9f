//! Replay of a live TF/scan run (issue 10, docs/replay.md): `reflex-nav node` with
//! `pose_source:=tf obstacle_source:=scan` and `log_path`, driven by the Cyclone DDS peer
//! tests/py/tf_scan_peer.py (`/tf_static` before the node starts, `/tf`, a LaserScan, the
//! goal in `odom`), stopped with SIGTERM; its bag holds `/tf`, `/tf_static` and `/scan` as
//! the node handled them, and `reflex-nav replay` of it gives every step again byte for
//! byte (the watchdog's holds before the first pose and the shutdown message included).
//! Domain 219.

mod common;

use common::node_proc::{NodeProc, binary};
use reflex_nav::bag::BagReader;
use std::io::Read;
use std::path::Path;
use std::process::Command;

#[test]
fn a_live_tf_and_scan_run_replays_every_step_byte_for_byte() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = tempfile::tempdir().unwrap();
    let bag = dir.path().join("live");
    let (mut peer, mut out) =
        common::robot_peer::start_static_peer("tf_scan_peer.py", &["--start", "3,3"], 219);
    let log_path = format!("log_path:={}", bag.display());
    let model = format!(
        "model_path:={}",
        root.join("tests/data/paper-before-5.2.yaml").display()
    );
    let params = [
        "pose_source:=tf",
        "obstacle_source:=scan",
        "drive:=holonomic",
        &model,
        &log_path,
    ];
    let args: Vec<&str> = params.iter().flat_map(|p| ["-p", *p]).collect();
    let mut node = NodeProc::start(219, dir.path(), &args, &[]);
    let mut report = String::new();
    out.read_to_string(&mut report).unwrap();
    assert!(peer.wait().unwrap().success(), "{report}");
    let peer_report: serde_json::Value = serde_json::from_str(report.trim()).unwrap();
    assert_eq!(
        peer_report["reached"],
        true,
        "{peer_report}\n{}",
        node.log_text()
    );
    assert_eq!(node.terminate(), Some(0), "{}", node.log_text());
    assert!(node.log_text().contains("0 dropped"), "{}", node.log_text());

    // The bag holds what the node handled.
    let read = BagReader::open(&bag).unwrap().read_all();
    let count = |t: &str| read.messages.iter().filter(|m| m.topic.topic == t).count();
    assert_eq!(count("/tf_static"), 1, "the late-joined static transforms");
    assert!(count("/tf") > 20 && count("/scan") > 10 && count("/goal_pose") >= 1);
    assert_eq!(count("/pose"), 0);

    let replayed = dir.path().join("replayed");
    let r = Command::new(binary())
        .current_dir(root)
        .arg("replay")
        .arg(&bag)
        .arg("--out")
        .arg(&replayed)
        .arg("--json")
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&r.stderr);
    assert!(r.status.success(), "{stderr}");
    let rep: serde_json::Value = serde_json::from_slice(&r.stdout).unwrap();
    assert_eq!(rep["outcome"], "goal reached", "{rep}");
    assert_eq!(rep["ticks"], "recorded: the node's processing times");
    let s = &rep["steps"];
    eprintln!("replay of the live TF/scan log: {s}");
    assert!(s["recorded"].as_u64().unwrap() >= 20, "{rep}");
    for k in ["new", "paired", "identical"] {
        assert_eq!(s[k], s["recorded"], "{k}: {rep}");
    }
}
