//! The independent check of issue 10 ("How it will be checked"), as it is written: a
//! Cyclone DDS peer (tests/py/robot_peer.py) publishes `/tf_static` map → odom before the
//! node starts, `/tf` odom → base_link of a robot it simulates and a LaserScan of the
//! paper's obstacles, never a pose or obstacle topic, and drives the robot by `cmd_vel`;
//! the node is started exactly as `reflex-nav node --ros-args -p pose_source:=tf -p
//! obstacle_source:=scan -p drive:=holonomic` (default model and parameters).
//!
//! - `drive_to_goal`: goal_pose (8, 8) from (3, 3), reached without a collision (it failed
//!   before the scan circles' defaults were fixed: the shield held the robot against the
//!   enlarged circles near (5.1, 5.2); docs/node.md "Scan circles").
//! - `follow_path_on_tf`: a FollowPath goal through `follow_path/_action/send_goal`
//!   (rmw_cyclonedds mapping) with feedback and result NONE, a second goal canceled (the
//!   robot stops), an empty path (INVALID_PATH, 103).
//!
//! Domains 215, 216.

mod common;

use common::robot_peer::{f, i, run};

const SUCCEEDED: i64 = 4;
const CANCELED: i64 = 5;
const ABORTED: i64 = 6;

const THE_CHECKS_COMMAND: [&str; 6] = [
    "-p",
    "pose_source:=tf",
    "-p",
    "obstacle_source:=scan",
    "-p",
    "drive:=holonomic",
];

#[test]
fn the_issue_10_check_tf_and_scan_alone_take_the_robot_to_the_goal() {
    let (d, log) = run(215, "drive_to_goal", &THE_CHECKS_COMMAND);
    let ctx = format!("{d}\nnode log:\n{log}");
    assert_eq!(d["confirmed"], true, "the goal was never taken: {ctx}");
    assert_eq!(d["collision"], serde_json::Value::Null, "{ctx}");
    assert_eq!(d["reached"], true, "{ctx}");
    let end = &d["end"];
    assert!((f(&end[0]) - 8.0).hypot(f(&end[1]) - 8.0) < 0.2, "{ctx}");
    assert!(f(&d["min_clearance"]) > 0.0, "{ctx}");
}

#[test]
fn the_issue_10_check_follow_path_on_tf_and_scan_reaches_cancels_and_refuses_an_empty_path() {
    let (v, log) = run(216, "follow_path_on_tf", &THE_CHECKS_COMMAND);
    let ctx = format!("{v}\nnode log:\n{log}");

    let reach = &v["reach"];
    assert_eq!(reach["accepted"], true);
    assert_eq!(
        (i(&reach["status"]), i(&reach["error_code"])),
        (SUCCEEDED, 0),
        "{ctx}"
    );
    let fb = reach["feedback"].as_array().unwrap();
    assert!(fb.len() >= 3, "feedback at the control rate: {ctx}");
    assert!(
        f(&fb[0][0]) > f(&fb[fb.len() - 1][0]) + 0.5,
        "distance falls: {fb:?}"
    );
    assert!(fb.iter().any(|x| f(&x[1]) > 0.1), "speed: {fb:?}");
    let (at, want) = (&reach["at"], &reach["end"]);
    let miss = (f(&at[0]) - f(&want[0])).hypot(f(&at[1]) - f(&want[1]));
    assert!(miss < 0.3, "{miss} m from the path's end: {ctx}");

    let c = &v["cancel"];
    assert_eq!(i(&c["return_code"]), 0, "{ctx}");
    assert_eq!(c["canceling"][0], c["id"]);
    assert_eq!(i(&c["status"]), CANCELED, "{ctx}");
    assert!(i(&c["feedback"]) > 0, "{ctx}");
    let after = c["twists_after"].as_array().unwrap();
    assert!(!after.is_empty(), "a twist after the cancel: {ctx}");
    assert!(
        after.iter().all(|t| f(&t[0]) == 0.0 && f(&t[1]) == 0.0),
        "moving after the cancel: {after:?}"
    );

    let e = &v["empty"];
    assert_eq!(e["accepted"], true);
    assert_eq!(
        (i(&e["status"]), i(&e["error_code"])),
        (ABORTED, 103),
        "{ctx}"
    );
}
