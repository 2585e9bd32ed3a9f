//! The node over DDS in a third-party simulator (issue 22): IR-SIM (`ir-sim` from PyPI,
//! pinned in tests/py/requirements-irsim.txt, its own venv) bridged to `reflex-nav node` by
//! tests/py/irsim_bridge.py, a Cyclone DDS peer in lockstep simulated time (docs/irsim.md).
//! The bridge starts the node (this test's binary) with the parameters docs/node.md gives
//! for a robot, one process per world.
//!
//! - The node and IR-SIM talk: the node's `~/scan_obstacles` shows the box the laser sees,
//!   it steps on every period, and on the easy world (one box between start and goal, open
//!   around it) it drives the robot to the goal without a collision.
//! - The dynamic-window reference (`--controller dwa`, no node) reaches the goal on a few
//!   seeded `clutter` and `walls` worlds: the measuring rig's reference must work.
//! - The worlds keep their rules (docs/irsim.md), measured on IR-SIM's obstacles built
//!   from the world files: start and goal 6 m apart, 0.4 m clear, the line between blocked.
//!
//! Domain 231 (Cyclone DDS takes domain ids up to 232 with its default ports).

mod common;

use common::node_proc::binary;
use common::pyenv;
use serde_json::Value;
use std::path::Path;
use std::process::Command;

const DOMAIN: &str = "231";

/// Runs the bridge with `args`; returns its episode lines and its summary line.
fn bridge(args: &[&str], log_dir: &Path) -> (Vec<Value>, Value) {
    let mut lines = bridge_lines(args, log_dir);
    let summary = lines.pop().expect("no output");
    assert!(summary.get("summary").is_some(), "{summary}");
    (lines, summary)
}

/// Runs the bridge with `args`; returns its JSON lines.
fn bridge_lines(args: &[&str], log_dir: &Path) -> Vec<Value> {
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/py/irsim_bridge.py");
    let out = Command::new(pyenv::irsim_python())
        .arg(&script)
        .args(args)
        .arg("--log-dir")
        .arg(log_dir)
        .env("ROS_DOMAIN_ID", DOMAIN)
        .output()
        .expect("run irsim_bridge.py");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let ctx = format!("{stdout}\n{}", String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "bridge failed: {ctx}");
    stdout
        .lines()
        .map(|l| serde_json::from_str(l).unwrap_or_else(|e| panic!("{e}: {l}\n{ctx}")))
        .collect()
}

fn node_log(episode: &Value) -> String {
    episode["node_log"]
        .as_str()
        .and_then(|p| std::fs::read_to_string(p).ok())
        .unwrap_or_default()
}

#[test]
fn the_node_in_irsim_sees_the_box_and_drives_past_it_to_the_goal() {
    let dir = tempfile::tempdir().unwrap();
    let bin = binary();
    let args = [
        "--scenario",
        "single_box",
        "--controller",
        "node",
        "--node-bin",
        bin.to_str().unwrap(),
        "--time-limit",
        "60",
    ];
    let (episodes, _) = bridge(&args, dir.path());
    let e = &episodes[0];
    let ctx = format!("{e}\nnode log:\n{}", node_log(e));
    assert!(
        e["scan_circles_max"].as_u64().unwrap() >= 1,
        "no obstacle from the scan: {ctx}"
    );
    let moving = e["steps"]["deterministic"].as_u64().unwrap_or(0);
    assert!(moving >= 50, "the node hardly stepped: {ctx}");
    assert!(
        e["path_length"].as_f64().unwrap() >= 5.5,
        "the robot hardly moved: {ctx}"
    );
    assert_eq!(e["outcome"], "success", "{ctx}");
}

#[test]
fn the_dwa_reference_reaches_the_goal_in_clutter_and_walls_worlds() {
    let dir = tempfile::tempdir().unwrap();
    for scenario in ["clutter", "walls"] {
        let args = [
            "--scenario",
            scenario,
            "--worlds",
            "2",
            "--seed",
            "1",
            "--controller",
            "dwa",
        ];
        let (episodes, summary) = bridge(&args, dir.path());
        assert_eq!(episodes.len(), 2, "{summary}");
        for e in &episodes {
            assert_eq!(e["outcome"], "success", "{scenario}: {e}");
            let (path, line) = (e["path_length"].as_f64(), e["straight_line"].as_f64());
            assert!(
                line.unwrap() >= 6.0 && path.unwrap() >= line.unwrap() - 0.3,
                "{e}"
            );
        }
    }
}

#[test]
fn the_worlds_keep_their_rules_on_irsims_own_obstacles() {
    let dir = tempfile::tempdir().unwrap();
    for scenario in ["clutter", "walls"] {
        let args = ["--check-worlds", "--scenario", scenario, "--worlds", "8"];
        let worlds = bridge_lines(&args, dir.path());
        assert_eq!(worlds.len(), 8);
        for w in &worlds {
            let f = |k: &str| w[k].as_f64().unwrap_or_else(|| panic!("{k}: {w}"));
            assert!(f("start_goal") >= 6.0, "{w}");
            assert!(
                f("start_clearance") >= 0.4 && f("goal_clearance") >= 0.4,
                "{w}"
            );
            assert_eq!(w["line_blocked"], true, "{w}");
            assert!(w["obstacles"].as_u64().unwrap() >= 3, "{w}");
        }
    }
}
