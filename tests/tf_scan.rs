//! The node on a robot's TF and laser (issue 10, parts 1–3), over DDS:
//!
//! - a Cyclone DDS peer (tests/py/tf_scan_peer.py) that publishes `/tf_static` before the
//!   node starts, `/tf` odom → base_link of a robot it simulates, and a LaserScan of the
//!   paper's obstacles and walls from a laser mounted backwards — never a pose or obstacle
//!   topic — and drives the robot by the node's `cmd_vel`, with the goal given in `odom`;
//! - `demo --scan`: the node (pose_source tf, obstacle_source scan) against the
//!   simulator's laser and TF.
//!
//! Domains 171–173.

mod common;

use common::node_proc::{NodeProc, binary};
use reflex_nav::pathfinder::paths::Outcome;
use reflex_nav::ros::demo::{DemoOptions, run_demo};
use reflex_nav::training::model::Model;
use reflex_nav::world::workspace::Workspace;
use serde_json::Value;
use std::io::BufRead;
use std::path::Path;
use std::process::Command;

/// Starts the peer, waits for its `/tf_static`, starts the node with `params`, and returns
/// the peer's report and the node's log.
fn drive_with_peer(domain: u16, peer_args: &[&str], params: &[&str]) -> (Value, String) {
    let dir = tempfile::tempdir().unwrap();
    // The node joins after the static transforms were written (transient local).
    let (mut peer, mut out) =
        common::robot_peer::start_static_peer("tf_scan_peer.py", peer_args, domain);
    let mut args = vec![];
    for p in params {
        args.extend(["-p", p]);
    }
    let node = NodeProc::start(domain, dir.path(), &args, &[]);
    let mut rest = String::new();
    out.read_line(&mut rest).unwrap();
    let st = peer.wait().unwrap();
    let mut err = String::new();
    if let Some(mut e) = peer.stderr.take() {
        std::io::Read::read_to_string(&mut e, &mut err).unwrap();
    }
    let log = node.log_text();
    assert!(st.success(), "peer failed: {rest}\n{err}\nnode log:\n{log}");
    let v: Value = serde_json::from_str(rest.trim())
        .unwrap_or_else(|e| panic!("peer JSON: {e}: {rest}\n{err}\nnode log:\n{log}"));
    (v, log)
}

/// The model these tests drive with: the node's and the demo's default (left unset, as a
/// user on a robot leaves it), config/models/general.yaml.
const SCAN_MODEL: &str = reflex_nav::training::model::DEFAULT_MODEL;

/// issue 10's independent check: no model_path, the node's defaults but these.
const ON_A_ROBOT: [&str; 3] = [
    "pose_source:=tf",
    "obstacle_source:=scan",
    "drive:=holonomic",
];

#[test]
fn from_tf_and_a_scan_alone_the_node_drives_the_robot_to_the_goal_without_collision() {
    let (v, log) = drive_with_peer(171, &["--start", "3,3"], &ON_A_ROBOT);
    assert_eq!(v["collision"], Value::Null, "{v}\n{log}");
    assert_eq!(
        v["confirmed"], true,
        "the goal in odom was never followed: {v}\n{log}"
    );
    assert_eq!(v["reached"], true, "{v}\n{log}");
    let end = &v["end"];
    let d = (end[0].as_f64().unwrap() - 8.0).hypot(end[1].as_f64().unwrap() - 8.0);
    assert!(d < 0.1, "ended {d} m from the goal: {v}");
    assert!(v["min_clearance"].as_f64().unwrap() > 0.0, "{v}");
    // The circles built from the scan are published, in map, all on the paper's obstacles
    // (the walls the laser also sees are not obstacles).
    let c = &v["scan_obstacles"];
    assert!(c["messages"].as_u64().unwrap() > 0, "{c}");
    assert_eq!(c["frames"], serde_json::json!(["map"]), "{c}");
    assert_eq!(c["far"], serde_json::json!([]), "{c}");
}

#[test]
fn a_transform_that_goes_stale_stops_the_robot_with_the_reason_until_it_comes_back() {
    let (v, log) = drive_with_peer(172, &["--start", "1,9", "--pause", "2.0"], &ON_A_ROBOT);
    let p = &v["paused"];
    // During the pause (after 0.6 s without /tf) the robot does not move and every twist
    // is zero; the steps say why.
    assert_eq!(p["moved"].as_f64().unwrap(), 0.0, "{v}\n{log}");
    for t in p["twists"].as_array().unwrap() {
        assert!(
            t.as_array()
                .unwrap()
                .iter()
                .all(|x| x.as_f64() == Some(0.0)),
            "{t}"
        );
    }
    let reasons = p["steps"].as_array().unwrap();
    assert!(
        reasons.iter().any(|r| r.as_str().unwrap().contains("TF")),
        "no stopped step naming TF: {v}\n{log}"
    );
    assert!(
        v["rosout"]
            .as_array()
            .unwrap()
            .iter()
            .any(|m| m.as_str().unwrap().contains("no pose from TF")),
        "not on /rosout: {v}"
    );
    // And it goes on to the goal when /tf comes back.
    assert_eq!(v["collision"], Value::Null, "{v}");
    assert_eq!(v["reached"], true, "{v}\n{log}");
}

#[test]
fn demo_scan_reaches_the_goal_from_the_papers_starts_on_tf_and_the_laser() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let model_path = root.join(SCAN_MODEL);
    let model = Model::load(&model_path).unwrap();
    let ws = Workspace::paper();
    let starts = vec![
        reflex_nav::world::geometry::Point::new(3.0, 3.0),
        reflex_nav::world::geometry::Point::new(1.0, 9.0),
        reflex_nav::world::geometry::Point::new(9.0, 1.0),
        reflex_nav::world::geometry::Point::new(2.0, 8.0),
        reflex_nav::world::geometry::Point::new(4.5, 4.5),
    ];
    let mut o = DemoOptions::new(ws.clone(), starts.clone(), model, model_path);
    o.domain_id = 173;
    o.scan = true;
    let r = run_demo(&o).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(r.episodes.len(), starts.len());
    for (e, s) in r.episodes.iter().zip(&starts) {
        assert_eq!(e.outcome, Outcome::Goal, "from {s:?}: {e:?}");
        assert_eq!(e.collision_at, None);
        assert!(e.min_clearance > 0.0, "from {s:?}: {}", e.min_clearance);
        assert!((e.path.last().copied().unwrap_or(*s) - ws.goal).norm() < 0.05);
    }
    // The command line says so too.
    let out = Command::new(binary())
        .current_dir(root)
        .args(["demo", "--scan", "--no-bag", "--json", "--domain-id", "173"])
        .args(["--starts", "3,3", "--out"])
        .arg(tempfile::tempdir().unwrap().path())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}
