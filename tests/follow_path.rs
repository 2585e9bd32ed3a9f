//! The node's `follow_path` action (nav2_msgs/action/FollowPath, issue 10 §5) against a
//! Cyclone DDS peer speaking rmw_cyclonedds' action conventions (tests/py/action_peer.py):
//! a robot the peer simulates follows a path to its end with feedback and result NONE; a
//! canceled goal stops the robot and ends canceled; a new goal preempts the running one
//! (aborted, as Nav2's controller_server); an empty path ends INVALID_PATH (103); the status
//! topic is transient local. The same in Rolling's layout (`follow_path_layout:=rolling`,
//! the peer's `--rolling`): goals with `path_handler_id`, feedback a TrackingFeedback.
//! Nav2's checkers and speed limits (scenario `checkers`): a bt_navigator stand-in re-sending
//! the path every second; a robot that cannot move ends FAILED_TO_MAKE_PROGRESS (105) within
//! `movement_time_allowance`; a goal reached within the goal checker's tolerances, its last
//! pose's heading too; an unknown controller id answered INVALID_CONTROLLER (101); speed
//! limits of NaN and -1 refused, 40 % obeyed.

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
    action_peer_with(node, &[scenario])
}

fn action_peer_with(node: &NodeProc, args: &[&str]) -> Value {
    let scenario = args.join(" ");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/py/action_peer.py");
    let out = Command::new(pyenv::python())
        .arg(&script)
        .args(args)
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

/// Runs scenario `follow_path` (in `layout`) against a node on `domain`.
fn follow_path_scenario(domain: u16, layout: &str) -> Value {
    let dir = tempfile::tempdir().unwrap();
    let model_path = trained_model(dir.path());
    let node = NodeProc::start(
        domain,
        dir.path(),
        &[
            "-p",
            &format!("model_path:={}", model_path.display()),
            "-p",
            &format!("follow_path_layout:={layout}"),
        ],
        &[],
    );
    let rolling = layout == "rolling";
    action_peer_with(
        &node,
        if rolling {
            &["follow_path", "--rolling"]
        } else {
            &["follow_path"]
        },
    )
}

#[test]
fn follow_path_over_the_cyclone_mapping_reaches_cancels_preempts_and_refuses_an_empty_path() {
    check_follow_path(&follow_path_scenario(83, "jazzy"));
}

#[test]
fn rolling_layout_takes_path_handler_id_goals_and_sends_tracking_feedback() {
    let out = follow_path_scenario(97, "rolling");
    check_follow_path(&out);
    // [distance_to_goal, speed, remaining_path_length, current_path_index,
    //  position_tracking_error, heading_tracking_error, x, y, frame_id]
    let fb = out["reach"]["feedback"].as_array().unwrap();
    let f = |k: usize, j: usize| fb[k][j].as_f64().unwrap();
    for (k, e) in fb.iter().enumerate() {
        assert_eq!(e.as_array().unwrap().len(), 9, "{e}");
        assert_eq!(e[8], "map", "{e}");
        // Straight to the last pose (4.2, 2.2) from the pose it reports; never more than
        // the length left along the path; a two-pose path has one segment.
        let straight = (4.2 - f(k, 6)).hypot(2.2 - f(k, 7));
        assert!((f(k, 0) - straight).abs() < 1e-3, "{e}");
        assert!(f(k, 0) <= f(k, 2) + 1e-4, "{e}");
        assert_eq!(i(&e[3]), 0, "{e}");
        assert!(
            f(k, 4).abs() < 1.0 && f(k, 5).abs() <= std::f64::consts::PI,
            "{e}"
        );
    }
    // The first from near the start (3, 3): to pose 0 then along segment 0 (0.806 m).
    let seg = (0.7f64).hypot(0.4);
    let first = (3.5 - f(0, 6)).hypot(2.6 - f(0, 7)) + seg;
    assert!((f(0, 2) - first).abs() < 1e-3, "{:?}", fb[0]);
    let last = fb.len() - 1;
    assert!(f(0, 2) > f(last, 2) + 0.5, "remaining length falls: {fb:?}");
    let at = &out["reach"]["at"];
    let d = (at[0].as_f64().unwrap() - f(last, 6)).hypot(at[1].as_f64().unwrap() - f(last, 7));
    assert!(
        d < 0.2,
        "the last feedback's pose is the robot's: {at} vs {:?}",
        fb[last]
    );
}

fn check_follow_path(out: &Value) {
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

/// The progress checker's allowance in the checkers scenario (s; Nav2's default is 10).
const ALLOWANCE: f64 = 4.0;

#[test]
fn follow_path_has_nav2s_progress_and_goal_checkers_ids_and_speed_limits() {
    let dir = tempfile::tempdir().unwrap();
    let model_path = trained_model(dir.path());
    let node = NodeProc::start(
        201,
        dir.path(),
        &[
            "-p",
            &format!("model_path:={}", model_path.display()),
            "-p",
            "drive:=differential",
            "-p",
            &format!("movement_time_allowance:={ALLOWANCE}"),
        ],
        &[],
    );
    let out = action_peer(&node, "checkers");
    let f = |v: &Value| v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"));

    let bad = &out["unknown_controller"];
    assert_eq!(
        (i(&bad["status"]), i(&bad["error_code"])),
        (ABORTED, 101),
        "{bad}"
    );
    assert!(bad["error_msg"].as_str().unwrap().contains("DWB"), "{bad}");

    // Every goal but the last preempted (NONE); the last reached within 0.25 m and 0.25 rad
    // of its pose, facing +y, after turning in place (the approach headed about -0.6 rad).
    let heading = &out["heading"];
    let ends = heading["ends"].as_array().unwrap();
    let last = ends.last().unwrap();
    assert_eq!(
        (i(&last["status"]), i(&last["error_code"])),
        (SUCCEEDED, 0),
        "{heading}"
    );
    assert!(ends.len() >= 3, "the path was re-sent: {heading}");
    assert!(
        ends[..ends.len() - 1]
            .iter()
            .all(|e| i(&e["error_code"]) == 0)
    );
    // The peer's pose may be one control period (0.05 s at 0.5 m/s, 1.5 rad/s) past the
    // last one the node checked.
    let at = heading["at"].as_array().unwrap();
    let (x, y, yaw) = (f(&at[0]), f(&at[1]), f(&at[2]));
    assert!((x - 4.2).hypot(y - 2.2) <= 0.25 + 0.025, "{heading}");
    let off = std::f64::consts::FRAC_PI_2 - yaw;
    assert!(
        off.sin().atan2(off.cos()).abs() <= 0.25 + 0.075,
        "{heading}"
    );
    assert!(f(&heading["turned"]) > 0.5, "{heading}");

    // max_speed 0.5 m/s; NaN and -1 change nothing; 40 % caps it at 0.2 m/s.
    let speed = &out["speed"];
    assert!(f(&speed["none"]) > 0.45, "{speed}");
    assert!(f(&speed["bad"]) > 0.45, "{speed}");
    assert!(f(&speed["percent_40"]) <= 0.2 + 1e-6, "{speed}");
    assert!(f(&speed["percent_40"]) > 0.15, "{speed}");
    let log = node.log_text();
    assert!(log.contains("speed_limit NaN is not finite"), "{log}");
    assert!(log.contains("speed_limit -1 is below zero"), "{log}");

    // The robot cannot move; the path is re-sent every second: 105 after the allowance.
    let stuck = &out["stuck"];
    let ends = stuck["ends"].as_array().unwrap();
    let last = ends.last().unwrap();
    assert_eq!(
        (i(&last["status"]), i(&last["error_code"])),
        (ABORTED, 105),
        "{stuck}"
    );
    assert!(ends.len() >= 4, "re-sent all the while: {stuck}");
    let elapsed = f(&stuck["elapsed"]);
    assert!(
        (ALLOWANCE..ALLOWANCE + 1.0).contains(&elapsed),
        "105 after {elapsed} s, movement_time_allowance {ALLOWANCE}: {stuck}"
    );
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
