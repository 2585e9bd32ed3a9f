//! The node's `follow_path` action (nav2_msgs/action/FollowPath, issue 10 §5) against a
//! Cyclone DDS peer speaking rmw_cyclonedds' action conventions (tests/py/action_peer.py):
//! a robot the peer simulates follows a path to its end with feedback and result NONE; a
//! canceled goal stops the robot and ends canceled; a new goal preempts the running one
//! (aborted, as Nav2's controller_server); an empty path ends INVALID_PATH (103); the status
//! topic is transient local.

mod common;

use common::node_proc::{NodeProc, trained_model};
use common::pyenv;
use serde_json::Value;
use std::path::Path;
use std::process::Command;

const SUCCEEDED: i64 = 4;
const CANCELED: i64 = 5;
const ABORTED: i64 = 6;

fn action_peer(node: &NodeProc, scenario: &str) -> Value {
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/py/action_peer.py");
    let out = Command::new(pyenv::python())
        .arg(&script)
        .arg(scenario)
        .env("ROS_DOMAIN_ID", node.domain.to_string())
        .output()
        .expect("run action_peer.py");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "action_peer.py {scenario} failed:\n{stdout}\n{}\nnode log:\n{}",
        String::from_utf8_lossy(&out.stderr),
        node.log_text()
    );
    serde_json::from_str(stdout.trim()).unwrap_or_else(|e| panic!("peer JSON: {e}: {stdout}"))
}

fn i(v: &Value) -> i64 {
    v.as_i64().unwrap_or_else(|| panic!("not an integer: {v}"))
}

#[test]
fn follow_path_over_the_cyclone_mapping_reaches_cancels_preempts_and_refuses_an_empty_path() {
    let dir = tempfile::tempdir().unwrap();
    let model_path = trained_model(dir.path());
    let node = NodeProc::start(
        83,
        dir.path(),
        &["-p", &format!("model_path:={}", model_path.display())],
        &[],
    );
    let out = action_peer(&node, "follow_path");

    let reach = &out["reach"];
    assert_eq!(reach["accepted"], true);
    assert_eq!(i(&reach["status"]), SUCCEEDED, "{out}");
    assert_eq!(i(&reach["error_code"]), 0);
    let fb = reach["feedback"].as_array().unwrap();
    assert!(fb.len() >= 5, "feedback at the control rate: {fb:?}");
    let dist = |k: usize| fb[k][0].as_f64().unwrap();
    assert!(
        dist(0) > dist(fb.len() - 1) + 0.5,
        "distance to goal falls: {fb:?}"
    );
    assert!(fb.iter().any(|f| f[1].as_f64().unwrap() > 0.1), "speed");
    let at = &reach["at"];
    let (x, y) = (at[0].as_f64().unwrap(), at[1].as_f64().unwrap());
    assert!(
        ((x - 4.2).powi(2) + (y - 2.2).powi(2)).sqrt() < 0.5,
        "at the path's end: {at}"
    );

    let cancel = &out["cancel"];
    assert_eq!(i(&cancel["return_code"]), 0, "{cancel}");
    assert_eq!(cancel["canceling"][0], cancel["id"]);
    assert_eq!(i(&cancel["status"]), CANCELED);
    assert!(i(&cancel["feedback"]) > 0);
    let after = cancel["twists_after"].as_array().unwrap();
    assert!(!after.is_empty(), "a twist after the cancel");
    for t in after {
        assert_eq!(
            (t[0].as_f64(), t[1].as_f64()),
            (Some(0.0), Some(0.0)),
            "{after:?}"
        );
    }

    let pre = &out["preempt"];
    assert_eq!(i(&pre["first"]["status"]), ABORTED, "{pre}");
    assert!(
        pre["first"]["error_msg"]
            .as_str()
            .unwrap()
            .contains("preempted")
    );
    assert_eq!(i(&pre["second_cancel"]["return_code"]), 0);
    assert_eq!(i(&pre["second"]["status"]), CANCELED);

    let empty = &out["empty"];
    assert_eq!(empty["accepted"], true);
    assert_eq!(i(&empty["status"]), ABORTED);
    assert_eq!(i(&empty["error_code"]), 103, "{empty}");

    let st = &out["status"];
    assert_eq!(i(&st["reach"]), SUCCEEDED, "{st}");
    assert_eq!(i(&st["cancel"]), CANCELED);
    assert_eq!(i(&st["preempted"]), ABORTED);
    assert_eq!(i(&st["empty"]), ABORTED);
}

#[test]
fn ros_discovery_info_lists_the_nodes_services_and_action() {
    let dir = tempfile::tempdir().unwrap();
    let node = NodeProc::start(84, dir.path(), &[], &[]);
    let out = action_peer(&node, "graph");
    let has = |side: &str, topic: &str| {
        out[side]
            .as_array()
            .unwrap()
            .iter()
            .any(|t| t.as_str() == Some(topic))
    };
    for r in [
        "rq/follow_path/_action/send_goalRequest",
        "rq/follow_path/_action/cancel_goalRequest",
        "rq/follow_path/_action/get_resultRequest",
        "rq/reflex_nav/get_parametersRequest",
        "rq/reflex_nav/set_learningRequest",
        "rt/pose",
    ] {
        assert!(has("readers", r), "{r} not among the node's readers: {out}");
    }
    for w in [
        "rr/follow_path/_action/send_goalReply",
        "rr/follow_path/_action/get_resultReply",
        "rt/follow_path/_action/feedback",
        "rt/follow_path/_action/status",
        "rr/reflex_nav/save_modelReply",
        "rt/cmd_vel",
    ] {
        assert!(has("writers", w), "{w} not among the node's writers: {out}");
    }
}
