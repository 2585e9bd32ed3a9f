//! The node's safety shield in closed loop (issue 10 §4): the node's logic drives a simulated
//! robot that integrates its `cmd_vel` (the world's exact unicycle / holonomic integration),
//! in the paper's workspace, with the shipped model.
//!
//! The regression: measured before the shield, `drive:=differential`, `max_speed:=2.0`, a
//! unicycle integrating `cmd_vel` from (3, 3) facing +x collided with the obstacle at (6, 6)
//! at (5.31, 5.71). With the shield on (the default) it must not collide and must keep
//! `safety_margin` from every obstacle.
//!
//! Issue 26: at 600 Hz and more the shield held every step, naming "nothing" as the cause
//! (a period's step, short by the speed limit, was compared with the blocked threshold).
//! The same inputs must give the same path at any control rate.
//!
//! Issue 22: that collision needed the differential law of its day (the speed capped after
//! the cos factor); it is reproduced with that law, and the node's law reaches the goal
//! without the shield.

mod common;

use reflex_nav::ros::node::logic::NodeLogic;
use reflex_nav::ros::node::params::{Drive, NodeParams};
use reflex_nav::ros::wire::messages::*;
use reflex_nav::training::model::Model;
use reflex_nav::world::geometry::Point;
use reflex_nav::world::simulated_world::{self, Event, Velocity, World};
use reflex_nav::world::workspace::Workspace;
use std::path::Path;

/// The node's default control rate (Hz).
const DEFAULT_RATE_HZ: f64 = 20.0;

struct Run {
    event: Event,
    /// Where the robot was when the run ended.
    at: Point,
    /// Smallest distance from the robot to an obstacle's edge over the run (m).
    min_obstacle_clearance: f64,
    /// Steps whose reason names the shield.
    shielded: usize,
    /// Where the robot was after each control period.
    path: Vec<Point>,
    /// The reasons of the steps the shield held.
    holds: Vec<String>,
    /// Simulated time when the run ended (s).
    t_end: f64,
}

fn header(t: f64) -> Header {
    Header {
        stamp: Time::from_secs_f64(1000.0 + t),
        frame_id: "map".into(),
    }
}

fn obstacles(ws: &Workspace) -> CircleObstacleArray {
    CircleObstacleArray {
        header: header(0.0),
        obstacles: ws
            .obstacles
            .iter()
            .map(|c| CircleObstacle {
                center: wire(c.center.x, c.center.y),
                radius: c.radius,
                velocity: Vector3::default(),
            })
            .collect(),
    }
}

/// A wire point in the plane.
fn wire(x: f64, y: f64) -> reflex_nav::ros::wire::messages::Point {
    reflex_nav::ros::wire::messages::Point { x, y, z: 0.0 }
}

/// The paper model issue 10 measured the collision with (before the §5.2 readings).
const MEASURED_MODEL: &str = "tests/data/paper-before-5.2.yaml";

/// Drives the robot from (3, 3) facing +x to the paper's goal (8, 8) for at most 60 s, with
/// the node's default model.
fn run(drive: Drive, max_speed: f64, shield: bool) -> Run {
    run_model(
        reflex_nav::training::model::DEFAULT_MODEL,
        drive,
        max_speed,
        shield,
        DEFAULT_RATE_HZ,
    )
}

/// [`run`] with the model at `model` (relative to the crate root), the node at
/// `control_rate_hz` `rate_hz` and the robot given a pose every control period.
fn run_model(model: &str, drive: Drive, max_speed: f64, shield: bool, rate_hz: f64) -> Run {
    let params = NodeParams {
        drive,
        max_speed,
        safety_shield: shield,
        control_rate_hz: rate_hz,
        ..Default::default()
    };
    run_params(model, params, false)
}

/// [`run_model`] with the node's parameters given whole; with `law_before_22` the robot is
/// driven by the differential law the node had before issue 22, from the node's steps.
fn run_params(model: &str, params: NodeParams, law_before_22: bool) -> Run {
    let model = Model::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join(model))
        .unwrap_or_else(|e| panic!("{e}"));
    let (drive, rate_hz) = (params.drive, params.control_rate_hz);
    let mut node = NodeLogic::new(params, model);
    let ws = Workspace::paper();
    let world_drive = match drive {
        Drive::Holonomic => simulated_world::Drive::Holonomic,
        Drive::Differential => simulated_world::Drive::Differential,
    };
    let mut w = World::new(ws.clone(), Point::new(3.0, 3.0), world_drive, 0.1, 0.05);
    w.heading = 0.0;
    let mut goal = PoseStamped {
        header: header(0.0),
        ..Default::default()
    };
    goal.pose.position = wire(8.0, 8.0);
    node.on_goal(&goal, 0.0).unwrap();
    node.on_obstacles(&obstacles(&ws), 0.0).unwrap();
    let mut r = Run {
        event: Event::Moving,
        at: w.position,
        min_obstacle_clearance: f64::INFINITY,
        shielded: 0,
        path: vec![w.position],
        holds: Vec::new(),
        t_end: 0.0,
    };
    let period = 1.0 / rate_hz;
    for k in 0..(60.0 * rate_hz) as usize {
        let t = k as f64 * period;
        r.t_end = t;
        let mut p = PoseStamped {
            header: header(t),
            ..Default::default()
        };
        p.pose.position = wire(w.position.x, w.position.y);
        p.pose.orientation = Quaternion::from_yaw(w.heading);
        node.on_pose(&p, t).unwrap();
        let heading = w.heading;
        let Some(out) = node.tick(t) else { continue };
        if out.step.mode == StepCommand::MODE_GOAL_REACHED {
            r.event = Event::GoalReached;
            return r;
        }
        if out.step.reason.contains("shield") || out.step.reason.contains("blocked") {
            r.shielded += 1;
        }
        if out.step.reason.contains("blocked:") {
            r.holds.push(out.step.reason.clone());
        }
        let mut cmd = Velocity {
            vx: out.twist.linear.x,
            vy: out.twist.linear.y,
            wz: out.twist.angular.z,
        };
        if law_before_22 {
            let d = out.step.displacement;
            let (v, w) = (node.params().max_speed, node.params().max_angular_speed);
            let step = Point::new(d.x, d.y);
            cmd = common::tracking_before_22::differential(step, heading, period, v, w);
        }
        let e = w.integrate(cmd, period);
        r.at = w.position;
        r.path.push(w.position);
        for c in &ws.obstacles {
            r.min_obstacle_clearance = r
                .min_obstacle_clearance
                .min((w.position - c.center).norm() - c.radius);
        }
        if e != Event::Moving {
            r.event = e;
            if e == Event::Collision {
                r.at = w.position + w.displacement(cmd, period);
            }
            return r;
        }
    }
    r
}

/// The fast differential robot without the shield, driven by the node's twist or by the law
/// before issue 22.
fn unshielded_fast_differential(law_before_22: bool) -> Run {
    let params = NodeParams {
        drive: Drive::Differential,
        max_speed: 2.0,
        safety_shield: false,
        ..Default::default()
    };
    run_params(MEASURED_MODEL, params, law_before_22)
}

#[test]
fn without_the_shield_the_fast_differential_robot_hits_the_obstacle_at_6_6() {
    // The measurement of issue 10, reproduced with the tracking law of its day (issue 22):
    // the robot stops where the collision is.
    let r = unshielded_fast_differential(true);
    assert_eq!(r.event, Event::Collision, "ended at {:?}", r.at);
    let to_obstacle = (r.at - Point::new(6.0, 6.0)).norm();
    assert!(to_obstacle < 0.75 + 0.1, "collided at {:?}", r.at);
}

/// Issue 22: the tracking law of issue 10's day (ω saturated by heading error / period,
/// the speed capped after the cos factor) drove the fast robot into the obstacle at (6, 6)
/// when the shield was off. With the default law it turns before it drives and reaches
/// the goal even without the shield.
#[test]
fn the_tracking_law_alone_no_longer_drives_the_fast_differential_robot_into_6_6() {
    let r = unshielded_fast_differential(false);
    assert_eq!(r.event, Event::GoalReached, "ended at {:?}", r.at);
}

#[test]
fn with_the_shield_the_fast_differential_robot_keeps_the_margin_and_reaches_the_goal() {
    let margin = NodeParams::default().safety_margin;
    let r = run(Drive::Differential, 2.0, true);
    assert_ne!(r.event, Event::Collision, "collided at {:?}", r.at);
    assert!(r.shielded > 0, "the shield never acted");
    // The arc is checked on chords: its sagitta (< 1 mm) is the only slack.
    assert!(
        r.min_obstacle_clearance >= margin - 1e-3,
        "came within {} m of an obstacle",
        r.min_obstacle_clearance
    );
    assert_eq!(r.event, Event::GoalReached, "ended at {:?}", r.at);
}

#[test]
fn with_the_shield_a_fast_holonomic_robot_keeps_the_margin() {
    let margin = NodeParams::default().safety_margin;
    let r = run(Drive::Holonomic, 2.0, true);
    assert_ne!(r.event, Event::Collision, "collided at {:?}", r.at);
    assert!(r.min_obstacle_clearance >= margin - 1e-9);
    assert_eq!(r.event, Event::GoalReached, "ended at {:?}", r.at);
}

/// The largest distance from a point of `a` to the polyline `b` (m).
fn farthest_from(a: &[Point], b: &[Point]) -> f64 {
    let to_segment = |p: Point, s: Point, e: Point| {
        let d = e - s;
        let u = if d.norm_squared() > 0.0 {
            ((p - s).dot(&d) / d.norm_squared()).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (p - (s + d * u)).norm()
    };
    a.iter()
        .map(|&p| {
            b.windows(2)
                .map(|w| to_segment(p, w[0], w[1]))
                .fold(f64::INFINITY, f64::min)
        })
        .fold(0.0, f64::max)
}

/// Issue 26: at 600 Hz and more every step was held ("blocked: nothing within
/// safety_margin"). From (3, 3) to (8, 8) among the paper's obstacles, at the default
/// `max_speed`, the robot must follow the same path at 20, 50, 200 and 1000 Hz (up to a
/// 20 Hz period's 25 mm), reach the goal in the same time, and never be held for nothing.
#[test]
fn the_shield_does_not_hold_every_step_at_1_khz_the_path_does_not_depend_on_the_rate() {
    let speed = NodeParams::default().max_speed;
    let runs: Vec<(f64, Run)> = [20.0, 50.0, 200.0, 1000.0]
        .into_iter()
        .map(|hz| {
            let m = reflex_nav::training::model::DEFAULT_MODEL;
            (hz, run_model(m, Drive::Holonomic, speed, true, hz))
        })
        .collect();
    let (_, base) = &runs[0];
    for (hz, r) in &runs {
        assert_eq!(r.event, Event::GoalReached, "{hz} Hz: ended at {:?}", r.at);
        assert!(
            r.holds.iter().all(|h| !h.contains("nothing")),
            "{hz} Hz: {:?}",
            r.holds
        );
        let apart = farthest_from(&r.path, &base.path).max(farthest_from(&base.path, &r.path));
        eprintln!(
            "{hz} Hz: {} periods, {} held, {} shielded, goal at {:.2} s, {apart:.4} m from the 20 Hz path",
            r.path.len(),
            r.holds.len(),
            r.shielded,
            r.t_end
        );
        assert!(apart < 0.025, "{hz} Hz: {apart} m from the 20 Hz path");
        // The same path in the same time, up to a 20 Hz period per period the robot made
        // below max_speed (measured: 11 such periods at 20 Hz, where the margin cut a period
        // short or the step was shorter than 25 mm, none at 1 kHz; 0.31 s apart in all).
        let late = (r.t_end - base.t_end).abs();
        assert!(late < 0.5, "{hz} Hz: {} s vs {} s", r.t_end, base.t_end);
    }
}

/// Issue 26: a hold names what holds the robot and how near it is, never "nothing". At
/// (9.85, 9.85), 0.15 m from the walls x1 and y1 (inside `safety_margin` 0.2 m), with the
/// goal in the corner at (9.95, 9.95): every step goes into a wall, and sliding along it
/// goes into the other.
#[test]
fn a_hold_names_the_wall_that_holds_the_robot_and_how_near_it_is() {
    let model = Model::load(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join(reflex_nav::training::model::DEFAULT_MODEL),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let mut node = NodeLogic::new(NodeParams::default(), model);
    let mut goal = PoseStamped {
        header: header(0.0),
        ..Default::default()
    };
    goal.pose.position = wire(9.95, 9.95);
    node.on_goal(&goal, 0.0).unwrap();
    let none = CircleObstacleArray {
        header: header(0.0),
        obstacles: vec![],
    };
    node.on_obstacles(&none, 0.0).unwrap();
    let mut p = PoseStamped {
        header: header(0.0),
        ..Default::default()
    };
    p.pose.position = wire(9.85, 9.85);
    node.on_pose(&p, 0.0).unwrap();
    let out = node.tick(0.0).expect("a step");
    assert_eq!(out.step.mode, StepCommand::MODE_STOPPED, "{:?}", out.step);
    let r = &out.step.reason;
    assert!(r.starts_with("blocked: wall "), "{r}");
    assert!(
        r.ends_with(" at 0.150 m, within safety_margin 0.2 m"),
        "{r}"
    );
    assert_eq!((out.twist.linear.x, out.twist.linear.y), (0.0, 0.0));
}
