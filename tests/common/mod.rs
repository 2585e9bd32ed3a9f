//! Shared test helpers.
#![allow(dead_code)]

pub mod node_proc;
pub mod pyenv;
pub mod robot_peer;
pub mod scene_bag;
pub mod test_msgs;
pub mod tracking_before_22;

use std::path::Path;
use std::process::Command;

/// Runs tests/py/bag_peer.py with `args` in the test venv; returns its JSON output.
pub fn bag_peer(args: &[&str]) -> serde_json::Value {
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/py/bag_peer.py");
    let out = Command::new(pyenv::python())
        .arg(&script)
        .args(args)
        .output()
        .expect("run bag_peer.py");
    assert!(
        out.status.success(),
        "bag_peer.py {args:?} failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("bag_peer.py printed JSON")
}

/// (topic, type, log_time, value) of each message in a peer's JSON output.
pub fn peer_messages(v: &serde_json::Value) -> Vec<(String, String, u64, serde_json::Value)> {
    v["messages"]
        .as_array()
        .expect("messages")
        .iter()
        .map(|m| {
            (
                m["topic"].as_str().expect("topic").to_string(),
                m["type"].as_str().expect("type").to_string(),
                m["log_time"].as_u64().expect("log_time"),
                m["value"].clone(),
            )
        })
        .collect()
}
