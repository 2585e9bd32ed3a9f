//! `use_sim_time` (issue 10 §6) over DDS: a Cyclone DDS peer (tests/py/robot_peer.py
//! `sim_time`) publishes `/clock` at 0.4 × wall time from 1000 s, and `/tf`, `/tf_static`
//! and a LaserScan stamped with it; the node runs with `use_sim_time:=true` on TF and the
//! scan. Checked: no step before the first `/clock` (and the node says it waits); step
//! stamps in simulated time; `transform_tolerance`, `failure_tolerance` (FollowPath
//! TF_ERROR) and `movement_time_allowance` (FAILED_TO_MAKE_PROGRESS) measured in simulated seconds,
//! so 2.5 times as long in wall time. A /clock that goes back is reported and the node holds. And a sim-time run's `log_path` bag replays step for
//! step. Domains 214, 220, 221.

mod common;

use std::process::Command;

use common::node_proc::{binary, trained_model};
use common::robot_peer::{f, i, run};

const ABORTED: i64 = 6;
const SUCCEEDED: i64 = 4;

/// Runs the peer's `scenario` on `domain` against a node with `params` (each passed as
/// `-p`) and a model trained into `dir`.
fn run_with(
    dir: &std::path::Path,
    domain: u16,
    scenario: &str,
    params: &[&str],
) -> (serde_json::Value, String) {
    let model = format!("model_path:={}", trained_model(dir).display());
    let ros_args: Vec<&str> = params
        .iter()
        .copied()
        .chain([model.as_str()])
        .flat_map(|a| ["-p", a])
        .collect();
    run(domain, scenario, &ros_args)
}

#[test]
fn with_use_sim_time_stamps_and_timeouts_follow_clock_not_the_wall() {
    let dir = tempfile::tempdir().unwrap();
    let params = [
        "use_sim_time:=true",
        "pose_source:=tf",
        "obstacle_source:=scan",
        "drive:=holonomic",
        "failure_tolerance:=1.0",
        "movement_time_allowance:=2.0",
    ];
    let (v, log) = run_with(dir.path(), 214, "sim_time", &params);
    let ctx = format!("{v}\nnode log:\n{log}");

    // Before the first /clock: /tf, scan and a goal's worth of waiting, and no step.
    let before = &v["before_clock"];
    assert_eq!(i(&before["steps"]), 0, "stepped before /clock: {ctx}");
    assert_eq!(
        before["said"], true,
        "no 'waiting for /clock' on /rosout: {ctx}"
    );

    // On /clock the path is followed; every step is stamped in simulated time (1000 s on).
    let reach = &v["reach"];
    assert_eq!(i(&reach["status"]), SUCCEEDED, "{ctx}");
    assert!(i(&reach["feedback"]) > 3, "{ctx}");
    let end = f(&reach["clock_at_end"]);
    for s in reach["stamps"].as_array().unwrap() {
        assert!(
            (1000.0..=end).contains(&f(s)),
            "a stamp off the simulated clock: {s}: {ctx}"
        );
    }

    // /tf stops: the robot is stopped after transform_tolerance (0.5 s) of simulated time,
    // 1.25 s of wall time (on the wall clock it would have been 0.5 s).
    let tf = &v["tf_stops"];
    let first = &tf["first_stop"];
    assert!(first.is_object(), "no stopped step naming TF: {ctx}");
    let (sim, wall) = (f(&first["clock_after"]), f(&first["wall_after"]));
    assert!(
        (0.45..0.9).contains(&sim),
        "stopped {sim} s of /clock after /tf ended: {ctx}"
    );
    assert!(
        wall > 1.0,
        "stopped {wall} s of wall time after /tf ended: {ctx}"
    );
    // ... and the goal ends TF_ERROR (102) failure_tolerance (1 s) of simulated time later.
    assert_eq!(
        (i(&tf["status"]), i(&tf["error_code"])),
        (ABORTED, 102),
        "{ctx}"
    );
    let msg = tf["error_msg"].as_str().unwrap();
    assert!(msg.contains("no pose from TF"), "{msg}");
    let (sim, wall) = (f(&tf["clock_after"]), f(&tf["wall_after"]));
    assert!(
        (1.45..2.2).contains(&sim),
        "TF_ERROR {sim} s of /clock after /tf ended: {ctx}"
    );
    assert!(wall > 3.0, "TF_ERROR after {wall} s of wall time: {ctx}");

    // Wheels blocked: FAILED_TO_MAKE_PROGRESS after movement_time_allowance (2 s) of /clock,
    // 5 s wall.
    let stuck = &v["stuck"];
    assert_eq!(
        (i(&stuck["status"]), i(&stuck["error_code"])),
        (ABORTED, 105),
        "{ctx}"
    );
    let (sim, wall) = (f(&stuck["clock_after"]), f(&stuck["wall_after"]));
    assert!(
        (1.95..2.8).contains(&sim),
        "stuck after {sim} s of /clock: {ctx}"
    );
    assert!(wall > 4.5, "stuck after {wall} s of wall time: {ctx}");
}

#[test]
fn a_sim_time_run_replays_every_step_byte_for_byte() {
    let dir = tempfile::tempdir().unwrap();
    let bag = dir.path().join("live");
    let log_path = format!("log_path:={}", bag.display());
    let params = [
        "use_sim_time:=true",
        "pose_source:=tf",
        "obstacle_source:=scan",
        "drive:=holonomic",
        &log_path,
    ];
    let (v, log) = run_with(dir.path(), 220, "sim_time_drive", &params);
    assert_eq!(v["reached"], true, "{v}\n{log}");
    assert_eq!(i(&v["steps_before_clock"]), 0, "{v}");
    let out = Command::new(binary())
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .arg("replay")
        .arg(&bag)
        .arg("--out")
        .arg(dir.path().join("replayed"))
        .arg("--json")
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let rep: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(rep["outcome"], "goal reached", "{rep}");
    let s = &rep["steps"];
    eprintln!("replay of the live sim-time log: {s}");
    assert!(s["recorded"].as_u64().unwrap() >= 5, "{rep}");
    for k in ["new", "paired", "identical"] {
        assert_eq!(s[k], s["recorded"], "{k}: {rep}");
    }
    // The steps are stamped on /clock (from 1000 s), not the wall clock.
    assert!(log.contains("use_sim_time: first /clock 1000."), "{log}");
}

/// A `/clock` that went back (a simulation reset) froze the node without a word: its time
/// stood still at the latest `/clock`, so its output rate limit let no step out (and its
/// pose and obstacle timeouts could not have run out). It holds on purpose now and says so.
#[test]
fn a_clock_that_goes_back_holds_the_node_and_is_reported() {
    let dir = tempfile::tempdir().unwrap();
    let params = [
        "use_sim_time:=true",
        "obstacle_source:=scan",
        "drive:=holonomic",
    ];
    let (v, log) = run_with(dir.path(), 221, "sim_time_clock_back", &params);
    let ctx = format!("{v}\nnode log:\n{log}");
    assert!(i(&v["steps_before"]) > 5, "no steps on /clock: {ctx}");
    assert_eq!(v["said"], true, "no '/clock went back' on /rosout: {ctx}");
    assert_eq!(
        i(&v["steps_after"]),
        0,
        "stepped on a /clock behind the node's time: {ctx}"
    );
}
