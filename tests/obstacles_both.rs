//! `obstacle_source: both` over DDS (issue 10 §2): the node (pose from TF) takes the circles
//! of `obstacles` and those built from `scan` together. A Cyclone DDS peer
//! (tests/py/robot_peer.py `both`) publishes a circle only on `obstacles` (0.3 m at
//! (3.75, 3)) besides a LaserScan of the paper's obstacles, and sends FollowPath goals
//! across each: the robot keeps clear of the topic's circle and of the obstacle
//! only the laser sees; with `obstacle_source: scan` it drives through the topic's circle
//! (so the first check cannot pass without the topic). Domains 217, 218.

mod common;

use common::node_proc::trained_model;
use common::robot_peer::{f, run};

fn drive(domain: u16, source: &str) -> (serde_json::Value, String) {
    let dir = tempfile::tempdir().unwrap();
    let model = format!("model_path:={}", trained_model(dir.path()).display());
    let source = format!("obstacle_source:={source}");
    let params = [
        "pose_source:=tf",
        source.as_str(),
        "drive:=holonomic",
        "stuck_timeout_s:=4.0",
        &model,
    ];
    let args: Vec<&str> = params.iter().flat_map(|p| ["-p", *p]).collect();
    run(domain, "both", &args)
}

#[test]
fn with_both_the_topics_and_the_scans_circles_are_avoided_and_with_scan_only_the_topics_are_not() {
    let (v, log) = drive(217, "both");
    let ctx = format!("{v}\nnode log:\n{log}");
    let a = &v["through_topic_circle"];
    assert!(
        f(&a["topic_clearance"]) > 0.1,
        "entered the topic's circle: {ctx}"
    );
    // It did move towards the path's end (from (3, 3)), around or up to the circle.
    assert!(f(&a["at"][0]) > 3.2, "never moved: {ctx}");
    let b = &v["through_scan_obstacle"];
    assert_eq!(b["collision"], serde_json::Value::Null, "{ctx}");
    assert!(f(&b["min_clearance"]) > 0.1, "{ctx}");
    assert!(f(&b["at"][0]) > 4.5, "never went towards (6, 3): {ctx}");

    let (v, log) = drive(218, "scan");
    let a = &v["through_topic_circle"];
    assert!(
        f(&a["topic_clearance"]) < 0.0,
        "with the scan alone the topic's circle is unknown, yet it was avoided: {v}\n{log}"
    );
}
