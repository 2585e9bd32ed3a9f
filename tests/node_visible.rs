//! What the node shows of itself, without DDS (issue 23, "visible"): the local plan is the
//! pose, the step taken and the core's look-ahead from there; the step markers carry the
//! shield's verdict; the diagnostics status goes ERROR without a pose and WARN with stale
//! obstacles. Times are given explicitly.

use reflex_nav::pathfinder::lookahead::look_ahead;
use reflex_nav::ros::node::logic::{NodeLogic, VerdictKind};
use reflex_nav::ros::node::params::{NodeParams, PoseSource};
use reflex_nav::ros::node::visible::{
    Counts, local_plan_points, path_message, status, step_markers, verdict_colour,
};
use reflex_nav::ros::wire::diagnostic_messages::DiagnosticStatus;
use reflex_nav::ros::wire::messages::*;
use reflex_nav::ros::wire::tf_scan_messages::Marker;
use reflex_nav::training::model::{DEFAULT_MODEL, Model};
use reflex_nav::world::geometry::{Circle, Point, Room};
use reflex_nav::world::planner::Subgoals;
use reflex_nav::world::scene::Scene;

fn model() -> Model {
    Model::load(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(DEFAULT_MODEL)).unwrap()
}

fn stamped(x: f64, y: f64, t: f64) -> PoseStamped {
    let mut p = PoseStamped::default();
    p.header.frame_id = "map".into();
    p.header.stamp = Time::from_secs_f64(t);
    p.pose.position = Point3 { x, y, z: 0.0 };
    p.pose.orientation = Quaternion::from_yaw(0.0);
    p
}

type Point3 = reflex_nav::ros::wire::messages::Point;

fn circles(list: &[(f64, f64, f64)]) -> CircleObstacleArray {
    CircleObstacleArray {
        header: stamped(0.0, 0.0, 0.0).header,
        obstacles: (list.iter())
            .map(|&(x, y, r)| CircleObstacle {
                center: Point3 { x, y, z: 0.0 },
                radius: r,
                velocity: Vector3::default(),
            })
            .collect(),
    }
}

const PAPER: [(f64, f64, f64); 3] = [(3.0, 6.0, 0.75), (6.0, 6.0, 0.75), (6.0, 3.0, 0.75)];

/// A node at `start`, goal (8, 8), the paper's obstacles, `units_per_metre` 2.
fn node_at(start: (f64, f64)) -> NodeLogic {
    let params = NodeParams {
        units_per_metre: 2.0,
        room: Some(Room::PAPER),
        ..Default::default()
    };
    let mut n = NodeLogic::new(params, model());
    n.on_goal(&stamped(8.0, 8.0, 0.0), 0.0).unwrap();
    n.on_obstacles(&circles(&PAPER), 0.0).unwrap();
    n.on_pose(&stamped(start.0, start.1, 0.0), 0.0).unwrap();
    n
}

#[test]
fn the_local_plan_is_the_pose_the_step_taken_and_the_cores_look_ahead_from_it() {
    let mut n = node_at((2.0, 2.0));
    let out = n.tick(0.0).expect("a step");
    assert_eq!(
        out.step.mode,
        StepCommand::MODE_DETERMINISTIC,
        "{:?}",
        out.step
    );
    let pose = Point::new(2.0, 2.0);
    let points = local_plan_points(&n, pose, &out.step, 20);
    let target = Point::new(out.step.target.x, out.step.target.y);
    assert_eq!(points[..2], [pose, target]);
    // The core in workspace units (metres × 2), from the step's target.
    let u = 2.0;
    let obs: Vec<Circle> = (PAPER.iter())
        .map(|&(x, y, r)| Circle::new(u * x, u * y, u * r))
        .collect();
    let plan = Subgoals::new(vec![Point::new(u * 8.0, u * 8.0)], u * 0.5);
    let room = n.params().room_units();
    let core = look_ahead(
        n.agent(),
        target * u,
        &plan,
        Scene::new(&obs, &[]),
        &room,
        19,
    );
    let want: Vec<Point> = core.points.iter().map(|p| p / u).collect();
    assert_eq!(points[2..], want[..]);
    assert_eq!(
        points.len(),
        21,
        "the pose and 20 steps from (2, 2): {points:?}"
    );
    let path = path_message(&points, &out.step.header);
    assert_eq!(path.header.frame_id, "map");
    assert_eq!(
        (path.poses[0].pose.position.x, path.poses[0].pose.position.y),
        (2.0, 2.0)
    );
    assert_eq!(path.poses[1].pose.position.x, out.step.target.x);
}

#[test]
fn a_held_step_shows_the_pose_alone_a_red_text_with_the_cause_and_no_arrow() {
    let mut n = NodeLogic::new(NodeParams::default(), model());
    n.on_goal(&stamped(9.95, 9.95, 0.0), 0.0).unwrap();
    n.on_obstacles(&circles(&[]), 0.0).unwrap();
    n.on_pose(&stamped(9.85, 9.85, 0.0), 0.0).unwrap();
    let out = n.tick(0.0).expect("a step");
    let v = n.shield_verdict().expect("a verdict").clone();
    assert_eq!(v.kind, VerdictKind::Held);
    assert!(v.cause.starts_with("blocked: wall "), "{v:?}");
    let pose = Point::new(9.85, 9.85);
    assert_eq!(local_plan_points(&n, pose, &out.step, 20), vec![pose]);
    let m = step_markers(pose, &out.step, Some(&v));
    let [arrow, text] = &m.markers[..] else {
        panic!("{m:?}")
    };
    assert_eq!((arrow.type_, arrow.action), (Marker::ARROW, Marker::DELETE));
    assert_eq!(text.type_, Marker::TEXT_VIEW_FACING);
    assert!(
        text.text.starts_with("shield: held (blocked: wall "),
        "{}",
        text.text
    );
    assert_eq!(text.color, verdict_colour(Some(VerdictKind::Held)));
}

#[test]
fn a_step_shows_an_arrow_from_the_pose_to_its_target_in_its_verdicts_colour() {
    let mut n = node_at((2.0, 2.0));
    let out = n.tick(0.0).expect("a step");
    let v = n.shield_verdict().expect("a verdict").clone();
    assert_ne!(v.kind, VerdictKind::Held);
    let m = step_markers(Point::new(2.0, 2.0), &out.step, Some(&v));
    let arrow = &m.markers[0];
    assert_eq!((arrow.type_, arrow.action), (Marker::ARROW, Marker::ADD));
    assert_eq!((arrow.points[0].x, arrow.points[0].y), (2.0, 2.0));
    assert_eq!(arrow.points[1], out.step.target);
    assert_eq!(arrow.color, verdict_colour(Some(v.kind)));
    assert!(
        m.markers[1]
            .text
            .starts_with(&format!("shield: {}", v.kind.name()))
    );
    // A shield note in the reason is the verdict's cause.
    assert_eq!(
        v.cause.is_empty(),
        !out.step.reason.contains("shield: "),
        "{v:?} {:?}",
        out.step.reason
    );
}

fn level_at(n: &NodeLogic, now: f64) -> DiagnosticStatus {
    let counts = Counts {
        rate_hz: 20.0,
        holds: 0,
    };
    status("reflex_nav: path-finder", &n.health(now), None, counts)
}

fn value<'a>(s: &'a DiagnosticStatus, key: &str) -> &'a str {
    let kv = s.values.iter().find(|kv| kv.key == key);
    &kv.unwrap_or_else(|| panic!("no {key} in {s:?}")).value
}

#[test]
fn diagnostics_go_error_without_a_pose_and_warn_with_stale_obstacles() {
    let params = NodeParams {
        obstacles_timeout_s: 1.0,
        ..Default::default()
    };
    let mut n = NodeLogic::new(params, model());
    let s = level_at(&n, 0.0);
    assert_eq!(s.level, DiagnosticStatus::ERROR, "{s:?}");
    assert!(s.message.contains("no pose"), "{s:?}");
    assert_eq!(value(&s, "pose age (s)"), "never");
    assert_eq!(s.hardware_id, "");
    n.on_goal(&stamped(8.0, 8.0, 0.0), 0.0).unwrap();
    n.on_obstacles(&circles(&PAPER), 0.0).unwrap();
    n.on_pose(&stamped(2.0, 2.0, 0.2), 0.2).unwrap();
    let s = level_at(&n, 0.3);
    assert_eq!(s.level, DiagnosticStatus::OK, "{s:?}");
    assert_eq!(value(&s, "pose age (s)"), "0.100");
    assert_eq!(value(&s, "goal age (s)"), "0.300");
    assert_eq!(value(&s, "learning"), "off");
    // Obstacles older than obstacles_timeout_s, the pose fresh: WARN.
    n.on_pose(&stamped(2.0, 2.0, 1.2), 1.2).unwrap();
    let s = level_at(&n, 1.3);
    assert_eq!(s.level, DiagnosticStatus::WARN, "{s:?}");
    assert!(s.message.contains("obstacles are 1.300 s old"), "{s:?}");
    // The pose stops: older than pose_timeout_s (0.5), ERROR.
    let s = level_at(&n, 2.0);
    assert_eq!(s.level, DiagnosticStatus::ERROR, "{s:?}");
    assert!(s.message.contains("pose is 0.800 s old"), "{s:?}");
    assert!(s.values.iter().all(|kv| kv.key != "tf age (s)"), "{s:?}");
}

#[test]
fn with_the_pose_from_tf_diagnostics_give_the_transforms_age() {
    let params = NodeParams {
        pose_source: PoseSource::Tf,
        ..Default::default()
    };
    let mut n = NodeLogic::new(params, model());
    let pose =
        reflex_nav::ros::wire::adapters::pose_stamped(&stamped(1.0, 1.0, 4.0), "map", 1.0, "tf")
            .unwrap();
    n.on_tf_pose(Ok(pose), 4.25);
    let s = level_at(&n, 4.5);
    assert_eq!(value(&s, "tf age (s)"), "0.500");
    assert_eq!(value(&s, "pose age (s)"), "0.250");
    n.on_tf_pose(Err("no chain".into()), 4.6);
    let s = level_at(&n, 4.7);
    assert_eq!(s.level, DiagnosticStatus::ERROR);
    assert!(s.message.contains("no pose from TF: no chain"), "{s:?}");
}

mod common;

use common::node_proc::NodeProc;
use serde_json::Value;

fn xy(v: &Value) -> (f64, f64) {
    (v[0].as_f64().unwrap(), v[1].as_f64().unwrap())
}

/// A Cyclone DDS peer (tests/py/visible_peer.py) drives the node and reads what RViz and
/// rqt_robot_monitor would: every local plan starts at the pose sent and its first step is
/// the step published; the goal and the plan are republished; the last markers are the last
/// step's arrow and verdict; /diagnostics is OK while driving and ERROR once the poses stop.
/// Domain 204.
#[test]
fn a_cyclone_peer_sees_the_local_plan_the_followed_plan_the_step_and_diagnostics() {
    let dir = tempfile::tempdir().unwrap();
    let node = NodeProc::start(204, dir.path(), &[], &[]);
    let v = node.peer_script("visible_peer.py", "drive", &["--steps", "20"]);
    let log = node.log_text();
    let steps = v["steps"].as_array().unwrap();
    let mut moving = 0;
    for s in steps {
        let plan = s["plan"]
            .as_array()
            .unwrap_or_else(|| panic!("no local plan for {s}\n{log}"));
        assert_eq!(s["plan_frame"], "map");
        assert_eq!(xy(&plan[0]), xy(&s["sent"]), "{s}");
        if s["mode"] == 0 && xy(&s["target"]) != xy(&s["sent"]) {
            moving += 1;
            assert_eq!(xy(&plan[1]), xy(&s["target"]), "{s}");
            assert!(plan.len() >= 3, "a look-ahead after the step: {s}");
        } else {
            assert_eq!(
                plan.len(),
                1,
                "a step that does not move: the pose alone: {s}"
            );
        }
    }
    assert!(moving >= 10, "{v}");
    let goals = v["global_goal"].as_array().unwrap();
    assert!(
        goals.iter().all(|g| g.as_array().unwrap().len() == 1),
        "{v}"
    );
    assert_eq!(
        xy(&goals.last().expect("the goal republished")[0]),
        (8.0, 8.0)
    );
    let plan: Vec<(f64, f64)> = v["global_plan"]
        .as_array()
        .unwrap()
        .iter()
        .map(xy)
        .collect();
    assert_eq!(
        (plan, &v["global_frame"]),
        (vec![(2.0, 8.0), (8.0, 8.0)], &Value::from("map"))
    );
    let m = v["markers"].as_array().unwrap();
    assert_eq!(
        (
            m[0]["ns"].as_str(),
            m[0]["id"].as_i64(),
            m[0]["type"].as_i64()
        ),
        (Some("step"), Some(0), Some(0))
    );
    assert_eq!(xy(&m[0]["points"][1]), xy(&v["last_target"]), "{v}");
    assert_eq!(m[1]["type"], 9);
    assert!(
        m[1]["text"].as_str().unwrap().starts_with("shield: "),
        "{v}"
    );
    let driving = v["diagnostics_driving"].as_array().unwrap();
    let d = &driving.last().expect("diagnostics while driving")[0];
    assert_eq!(
        (d["name"].as_str(), d["level"].as_i64()),
        (Some("reflex_nav: path-finder"), Some(0)),
        "{d}"
    );
    assert_eq!(
        (d["hardware_id"].as_str(), d["values"]["mode"].as_str()),
        (Some(""), Some("deterministic"))
    );
    let rate: f64 = d["values"]["step rate (Hz)"]
        .as_str()
        .unwrap()
        .parse()
        .unwrap();
    assert!(rate > 3.0 && rate <= 21.0, "{d}");
    let stopped = v["diagnostics_stopped"].as_array().unwrap();
    let d = &stopped.last().expect("diagnostics after the poses stopped")[0];
    assert_eq!(d["level"], 2, "{d}");
    assert!(
        d["message"].as_str().unwrap().starts_with("pose is "),
        "{d}"
    );
}
