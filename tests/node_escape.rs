//! The node's escape (issue 24: "`stuck` only relabels the mode, nothing gets the robot
//! out"): on a validation workspace where the default model alone is stuck (a sink of its
//! learned field), the node with `escape_patience_s` (default 3 s) follows the obstacle's
//! boundary, says so in its steps' reasons, and reaches the goal; with 0 it stays stuck.

use reflex_nav::experiments::Params;
use reflex_nav::experiments::evaluate::{Episode, episode};
use reflex_nav::experiments::settings::Settings;
use reflex_nav::pathfinder::paths::{Outcome, run_path};
use reflex_nav::ros::node::logic::NodeLogic;
use reflex_nav::ros::node::params::{Drive, NodeParams};
use reflex_nav::ros::wire::messages::*;
use reflex_nav::training::model::{DEFAULT_MODEL, Model};
use reflex_nav::world::geometry::Point;
use reflex_nav::world::simulated_world::{self, Event, Velocity, World};
use std::path::Path;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn model() -> Model {
    Model::load(&root().join(DEFAULT_MODEL)).expect("default model")
}

/// The first validation episode (seeds 500000 and up) where the model alone times out.
fn stuck_episode() -> Episode {
    let mut p = Params::paper(1, 1);
    p.settings = Settings::load(&root().join("config/experiments.yaml")).expect("settings");
    p.settings.evaluate.first_seed = 500_000;
    let mut alone = model().to_agent();
    alone.constants.strategy.escape = None;
    (0..60)
        .map(|i| episode(&p, i))
        .find(|e| run_path(&alone, &e.workspace, e.start, 500).outcome == Outcome::Timeout)
        .expect("a stuck validation episode")
}

fn wire(p: Point) -> reflex_nav::ros::wire::messages::Point {
    reflex_nav::ros::wire::messages::Point {
        x: p.x,
        y: p.y,
        z: 0.0,
    }
}

fn header(t: f64) -> Header {
    Header {
        stamp: Time::from_secs_f64(1000.0 + t),
        frame_id: "map".into(),
    }
}

/// Drives the node (holonomic, 20 Hz, its shield on) in the simulated world for 120 s:
/// whether it reached the goal and how many steps said they were the escape's.
fn drive(e: &Episode, escape_patience_s: f64) -> (bool, usize) {
    let params = NodeParams {
        drive: Drive::Holonomic,
        escape_patience_s,
        ..Default::default()
    };
    let mut node = NodeLogic::new(params, model());
    let ws = &e.workspace;
    let mut w = World::new(
        ws.clone(),
        e.start,
        simulated_world::Drive::Holonomic,
        0.1,
        0.05,
    );
    w.heading = 0.0;
    let mut goal = PoseStamped {
        header: header(0.0),
        ..Default::default()
    };
    goal.pose.position = wire(ws.goal);
    node.on_goal(&goal, 0.0).expect("goal");
    let obstacles = CircleObstacleArray {
        header: header(0.0),
        obstacles: (ws.obstacles.iter())
            .map(|c| CircleObstacle {
                center: wire(c.center),
                radius: c.radius,
                velocity: Vector3::default(),
            })
            .collect(),
    };
    let mut escaping = 0;
    for k in 0..(120.0 * 20.0) as usize {
        let t = k as f64 / 20.0;
        let mut p = PoseStamped {
            header: header(t),
            ..Default::default()
        };
        p.pose.position = wire(w.position);
        p.pose.orientation = Quaternion::from_yaw(w.heading);
        node.on_pose(&p, t).expect("pose");
        node.on_obstacles(&obstacles, t).expect("obstacles");
        let Some(out) = node.tick(t) else { continue };
        if out.step.mode == StepCommand::MODE_GOAL_REACHED {
            return (true, escaping);
        }
        escaping += usize::from(out.step.reason.contains("escape:"));
        let cmd = Velocity {
            vx: out.twist.linear.x,
            vy: out.twist.linear.y,
            wz: out.twist.angular.z,
        };
        match w.integrate(cmd, 0.05) {
            Event::Collision => panic!("collision at {:?}", w.position),
            Event::GoalReached => return (true, escaping),
            _ => {}
        }
    }
    (false, escaping)
}

#[test]
fn the_node_stuck_in_a_sink_follows_the_boundary_out_to_the_goal() {
    let e = stuck_episode();
    let (reached, escaping) = drive(&e, 3.0);
    assert!(
        reached,
        "seed {}: the node with its escape did not reach the goal",
        e.seed
    );
    assert!(escaping > 0, "no step said it was the escape's");
    let (reached_without, _) = drive(&e, 0.0);
    assert!(
        !reached_without,
        "seed {}: not stuck without the escape",
        e.seed
    );
}
