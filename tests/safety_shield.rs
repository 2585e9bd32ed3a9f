//! The node's safety shield in closed loop (issue 10 §4): the node's logic drives a simulated
//! robot that integrates its `cmd_vel` (the world's exact unicycle / holonomic integration),
//! in the paper's workspace, with the shipped model.
//!
//! The regression: measured before the shield, `drive:=differential`, `max_speed:=2.0`, a
//! unicycle integrating `cmd_vel` from (3, 3) facing +x collided with the obstacle at (6, 6)
//! at (5.31, 5.71). With the shield on (the default) it must not collide and must keep
//! `safety_margin` from every obstacle.

use reflex_nav::ros::node::logic::NodeLogic;
use reflex_nav::ros::node::params::{Drive, NodeParams};
use reflex_nav::ros::wire::messages::*;
use reflex_nav::training::model::Model;
use reflex_nav::world::geometry::Point;
use reflex_nav::world::simulated_world::{self, Event, Velocity, World};
use reflex_nav::world::workspace::Workspace;
use std::path::Path;

const PERIOD: f64 = 0.05;

struct Run {
    event: Event,
    /// Where the robot was when the run ended.
    at: Point,
    /// Smallest distance from the robot to an obstacle's edge over the run (m).
    min_obstacle_clearance: f64,
    /// Steps whose reason names the shield.
    shielded: usize,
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
    )
}

/// [`run`] with the model at `model` (relative to the crate root).
fn run_model(model: &str, drive: Drive, max_speed: f64, shield: bool) -> Run {
    let model = Model::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join(model))
        .unwrap_or_else(|e| panic!("{e}"));
    let params = NodeParams {
        drive,
        max_speed,
        safety_shield: shield,
        ..Default::default()
    };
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
    };
    for k in 0..1200 {
        let t = k as f64 * PERIOD;
        let mut p = PoseStamped {
            header: header(t),
            ..Default::default()
        };
        p.pose.position = wire(w.position.x, w.position.y);
        p.pose.orientation = Quaternion::from_yaw(w.heading);
        node.on_pose(&p, t).unwrap();
        let Some(out) = node.tick(t) else { continue };
        if out.step.mode == StepCommand::MODE_GOAL_REACHED {
            r.event = Event::GoalReached;
            return r;
        }
        if out.step.reason.contains("shield") || out.step.reason.contains("blocked") {
            r.shielded += 1;
        }
        let cmd = Velocity {
            vx: out.twist.linear.x,
            vy: out.twist.linear.y,
            wz: out.twist.angular.z,
        };
        let e = w.integrate(cmd, PERIOD);
        r.at = w.position;
        for c in &ws.obstacles {
            r.min_obstacle_clearance = r
                .min_obstacle_clearance
                .min((w.position - c.center).norm() - c.radius);
        }
        if e != Event::Moving {
            r.event = e;
            if e == Event::Collision {
                r.at = w.position + w.displacement(cmd, PERIOD);
            }
            return r;
        }
    }
    r
}

#[test]
fn without_the_shield_the_fast_differential_robot_hits_the_obstacle_at_6_6() {
    // The measurement of issue 10, reproduced: the robot stops where the collision is.
    let r = run_model(MEASURED_MODEL, Drive::Differential, 2.0, false);
    assert_eq!(r.event, Event::Collision, "ended at {:?}", r.at);
    let to_obstacle = (r.at - Point::new(6.0, 6.0)).norm();
    assert!(to_obstacle < 0.75 + 0.1, "collided at {:?}", r.at);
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
