//! `reflex-nav sim` as its users run it: a process on a DDS domain, driven by an
//! independent Cyclone DDS client (tests/py/sim_peer.py, in the node's place), and by
//! `reflex-nav node` in another process, by steps and by cmd_vel (holonomic and
//! differential drive). Each test has its own ROS_DOMAIN_ID (146–150).

mod common;

use common::pyenv;
use reflex_nav::pathfinder::paths::run_path;
use reflex_nav::training::model::{DEFAULT_MODEL, Model};
use reflex_nav::world::geometry::Point;
use reflex_nav::world::workspace::Workspace;
use serde_json::Value;
use std::path::Path;
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// A child process, killed on drop (a failed test leaves nothing running).
struct Proc(Option<Child>);

impl Drop for Proc {
    fn drop(&mut self) {
        if let Some(mut c) = self.0.take() {
            let _ = c.kill();
            let _ = c.wait();
        }
    }
}

fn reflex_nav(domain: u16, args: &[&str]) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_reflex-nav"));
    c.current_dir(root())
        .args(args)
        .env("ROS_DOMAIN_ID", domain.to_string())
        .env_remove("RMW_IMPLEMENTATION")
        .stdin(Stdio::null());
    c
}

/// Starts `reflex-nav node` with `params` (`name:=value`).
fn node(domain: u16, params: &[&str]) -> Proc {
    let mut args = vec!["node", "--ros-args"];
    for p in params {
        args.extend(["-p", p]);
    }
    let child = reflex_nav(domain, &args)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap_or_else(|e| panic!("start reflex-nav node: {e}"));
    Proc(Some(child))
}

/// Waits (at most `secs`) for a process that ends by itself and returns its output.
fn finish(mut p: Proc, secs: u64) -> Output {
    let mut child = p.0.take().unwrap_or_else(|| panic!("no process"));
    let end = Instant::now() + Duration::from_secs(secs);
    while Instant::now() < end {
        if let Ok(Some(_)) = child.try_wait() {
            break;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let _ = child.kill();
    child
        .wait_with_output()
        .unwrap_or_else(|e| panic!("wait: {e}"))
}

/// Runs `reflex-nav sim --once --json ARGS` to its end and returns its episode.
fn sim_episode(domain: u16, args: &[&str], secs: u64) -> Value {
    let mut all = vec!["sim", "--once", "--json"];
    all.extend(args);
    let child = reflex_nav(domain, &all)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("start reflex-nav sim: {e}"));
    let out = finish(Proc(Some(child)), secs);
    let stdout = String::from_utf8_lossy(&out.stdout);
    serde_json::from_str(stdout.trim()).unwrap_or_else(|e| {
        panic!(
            "sim output is not JSON ({e}):\n{stdout}\n{}",
            String::from_utf8_lossy(&out.stderr)
        )
    })
}

fn point(v: &Value) -> Point {
    let x = v[0].as_f64().unwrap_or(f64::NAN);
    let y = v[1].as_f64().unwrap_or(f64::NAN);
    Point::new(x, y)
}

fn points(v: &Value) -> Vec<Point> {
    v.as_array()
        .map(|a| a.iter().map(point).collect())
        .unwrap_or_default()
}

/// Runs tests/py/sim_peer.py SCENARIO against the running simulator `sim`; returns the
/// peer's JSON and the simulator's output.
fn peer(scenario: &str, domain: u16, sim: Proc) -> (Value, Output) {
    let python = pyenv::python();
    let peer = Command::new(&python)
        .arg(root().join("tests/py/sim_peer.py"))
        .arg(scenario)
        .env("ROS_DOMAIN_ID", domain.to_string())
        .output()
        .unwrap_or_else(|e| panic!("run sim_peer.py: {e}"));
    let text = String::from_utf8_lossy(&peer.stdout).to_string();
    let out = finish(sim, 30);
    assert!(
        peer.status.success(),
        "peer: {text}\n{}\nsim: {}",
        String::from_utf8_lossy(&peer.stderr),
        String::from_utf8_lossy(&out.stderr)
    );
    let p = serde_json::from_str(text.trim()).unwrap_or_else(|e| panic!("{e}: {text}"));
    (p, out)
}

fn sim_process(domain: u16, args: &[&str]) -> Proc {
    let child = reflex_nav(domain, args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("start reflex-nav sim: {e}"));
    Proc(Some(child))
}

#[test]
fn a_collision_is_shown_reported_on_rosout_and_ends_the_motion() {
    let domain = 150;
    let sim = sim_process(domain, &["sim", "--once", "--json", "--start", "3,3"]);
    let (p, out) = peer("collide", domain, sim);
    assert_eq!(point(&p["start"]), Point::new(3.0, 3.0));
    // The robot is shown where the colliding step ended, inside the obstacle.
    assert_eq!(point(&p["hit"]), Point::new(6.0, 3.0));
    assert_eq!(p["log"]["name"], "reflex_sim");
    assert_eq!(p["log"]["level"], 30, "WARN");
    let msg = p["log"]["msg"].as_str().unwrap_or("");
    assert!(msg.contains("enters obstacle 2 at (6.000, 3.000)"), "{msg}");
    // The step after the collision moved nothing.
    assert!(
        points(&p["after"])
            .iter()
            .all(|q| *q == Point::new(6.0, 3.0)),
        "{p}"
    );
    let e: Value = serde_json::from_str(String::from_utf8_lossy(&out.stdout).trim())
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(e["outcome"], "collision");
    assert_eq!(point(&e["collision_at"]), Point::new(6.0, 3.0));
    assert_eq!(e["min_clearance"], 0.0);
    assert!(
        !out.status.success(),
        "exit status 1 when the goal was not reached"
    );
}

#[test]
fn an_independent_cyclone_client_drives_the_simulator_step_by_step() {
    let domain = 146;
    let sim = sim_process(
        domain,
        &[
            "sim", "--once", "--json", "--start", "1,9", "--clock", "--rate", "20",
        ],
    );
    let (p, out) = peer("drive", domain, sim);
    let sim_err = String::from_utf8_lossy(&out.stderr);

    // What the simulator published: the workspace's goal and obstacles, in `map`.
    assert_eq!(point(&p["goal"]), Point::new(8.0, 8.0));
    assert_eq!(p["frame"], "map");
    let obstacles: Vec<Vec<f64>> = p["obstacles"]
        .as_array()
        .map(|a| {
            a.iter()
                .map(|o| {
                    o.as_array()
                        .map(|v| v.iter().filter_map(Value::as_f64).collect())
                        .unwrap_or_default()
                })
                .collect()
        })
        .unwrap_or_default();
    assert_eq!(
        obstacles,
        vec![
            vec![3.0, 6.0, 0.75, 0.0, 0.0],
            vec![6.0, 6.0, 0.75, 0.0, 0.0],
            vec![6.0, 3.0, 0.75, 0.0, 0.0]
        ]
    );
    assert_eq!(point(&p["start"]), Point::new(1.0, 9.0));
    // Each step moved the robot exactly to its target; the late step was ignored.
    let targets = points(&p["targets"]);
    assert!(targets.len() >= 14, "{} steps", targets.len());
    assert_eq!(points(&p["observed"]), targets);
    // Stamps are simulation time, one step period (0.05 s) apart, and on /clock.
    let stamps: Vec<f64> = p["stamps"]
        .as_array()
        .map(|a| {
            a.iter()
                .map(|s| s[0].as_f64().unwrap_or(0.0) + s[1].as_f64().unwrap_or(0.0) * 1e-9)
                .collect()
        })
        .unwrap_or_default();
    assert!(stamps[0] < 1.0, "sim time starts near 0: {}", stamps[0]);
    for w in stamps.windows(2) {
        assert!((w[1] - w[0] - 0.05).abs() < 1e-6, "{w:?}");
    }
    let clock = p["clock"].as_array().cloned().unwrap_or_default();
    for s in p["stamps"].as_array().cloned().unwrap_or_default() {
        assert!(clock.contains(&s), "stamp {s} not on /clock");
    }
    // The simulator's own account: the goal, along the same points.
    let e: Value = serde_json::from_str(String::from_utf8_lossy(&out.stdout).trim())
        .unwrap_or_else(|e| panic!("{e}: {sim_err}"));
    assert_eq!(e["outcome"], "goal", "{e}");
    let path = points(&e["path"]);
    assert_eq!(path[0], Point::new(1.0, 9.0));
    assert_eq!(&path[1..], &targets[..]);
}

#[test]
fn node_and_simulator_processes_reach_the_goal_by_steps_as_the_core_does() {
    let domain = 147;
    // The core has no shield: with the general model's step bound the path passes within
    // the shield's 0.2 margin of (6, 6), where the shield would shorten its steps.
    let _node = node(domain, &["control_rate_hz:=50.0", "safety_shield:=false"]);
    let dir = tempfile::tempdir().unwrap_or_else(|e| panic!("{e}"));
    let bag = dir.path().join("sim-bag");
    let bag_s = bag.to_str().unwrap_or("");
    // Pose and odometry both published (the default): the node takes each as a new pose
    // and may answer a state twice; only the step from the current state moves the robot.
    let e = sim_episode(domain, &["--start", "3,3", "--clock", "--bag", bag_s], 40);
    assert_eq!(e["outcome"], "goal", "{e}");
    let model = Model::load(&root().join(DEFAULT_MODEL)).unwrap_or_else(|e| panic!("{e}"));
    let core = run_path(
        &model.to_agent(),
        &Workspace::paper(),
        Point::new(3.0, 3.0),
        500,
    );
    assert_eq!(points(&e["path"]), core.points);
}

#[test]
fn node_and_simulator_processes_reach_the_goal_by_cmd_vel_holonomic_and_differential() {
    for (domain, drive) in [(148, "holonomic"), (149, "differential")] {
        let _node = node(
            domain,
            &[
                "control_rate_hz:=50.0",
                "max_speed:=5.0",
                "max_angular_speed:=6.0",
                &format!("drive:={drive}"),
            ],
        );
        let e = sim_episode(
            domain,
            &[
                "--start",
                "3,3",
                "--mode",
                "cmd_vel",
                "--drive",
                drive,
                "--rate",
                "50",
                "--pose-topics",
                "odom",
                "--max-steps",
                "1500",
            ],
            60,
        );
        assert_eq!(e["outcome"], "goal", "{drive}: {e}");
        let clearance = e["min_clearance"].as_f64().unwrap_or(0.0);
        assert!(clearance > 0.1, "{drive}: clearance {clearance}");
        // Integrated motion: many small moves, a path not much longer than the core's.
        let length = e["length"].as_f64().unwrap_or(f64::INFINITY);
        let straight = e["straight"].as_f64().unwrap_or(0.0);
        assert!(e["steps"].as_u64() > Some(20), "{e}");
        assert!(length < 1.5 * straight, "{drive}: {length} vs {straight}");
    }
}
