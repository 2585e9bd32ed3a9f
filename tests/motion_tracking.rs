//! Issue 22, "Motion that follows the commands", measured: the node's logic drives a
//! differential base with the body of the third-party run (0.5 m/s, 1.5 rad/s, its
//! own acceleration limits 1 m/s² and 3 rad/s²: the base reaches a command only as fast as
//! they allow) from every training start of the paper's workspace to its goal, with the
//! shipped model and the shield off (the tracking law alone). The base reports its measured
//! twist on `odom` every control period.
//!
//! Compared: the law before issue 22 (ω = heading error / period, the speed capped after the
//! cos factor) against the node's law with the base's limits set (`max_accel`, `max_decel`,
//! `max_angular_accel`). Measured per run: sign flips of the commanded ω (bang-bang) and
//! path length over the straight distance from start to where the run ended (wobbles and
//! loops). The numbers are printed (`--nocapture`).

mod common;

use reflex_nav::ros::node::logic::NodeLogic;
use reflex_nav::ros::node::params::{Drive, NodeParams};
use reflex_nav::ros::wire::messages::*;
use reflex_nav::training::model::{DEFAULT_MODEL, Model};
use reflex_nav::world::geometry::Point;
use reflex_nav::world::simulated_world::Velocity;
use reflex_nav::world::workspace::Workspace;
use std::path::Path;

const RATE_HZ: f64 = 20.0;
/// The base's own limits (the IR-SIM body).
const ACCEL: f64 = 1.0;
const ANGULAR_ACCEL: f64 = 3.0;
/// Integration sub-steps per control period.
const SUBSTEPS: usize = 10;
/// |ω| below this (rad/s) has no sign.
const OMEGA_EPS: f64 = 1e-3;

/// A unicycle whose velocity follows the command within its acceleration limits.
struct Base {
    at: Point,
    yaw: f64,
    v: f64,
    w: f64,
}

/// `from` moved towards `to` by at most `rate` · dt.
fn approach(from: f64, to: f64, rate: f64, dt: f64) -> f64 {
    from + (to - from).clamp(-rate * dt, rate * dt)
}

impl Base {
    /// One control period under `cmd`; the path length driven, or None on a collision.
    fn drive(&mut self, cmd: Velocity, period: f64, ws: &Workspace) -> Option<f64> {
        let h = period / SUBSTEPS as f64;
        let mut length = 0.0;
        for _ in 0..SUBSTEPS {
            self.v = approach(self.v, cmd.vx, ACCEL, h);
            self.w = approach(self.w, cmd.wz, ANGULAR_ACCEL, h);
            self.yaw += self.w * h;
            let d = Point::new(self.yaw.cos(), self.yaw.sin()) * (self.v * h);
            self.at += d;
            length += d.norm();
            let hit = ws
                .obstacles
                .iter()
                .any(|c| (self.at - c.center).norm() < c.radius);
            let r = &ws.room;
            let out = self.at.x < r.x0 || self.at.y < r.y0 || self.at.x > r.x1 || self.at.y > r.y1;
            if hit || out {
                return None;
            }
        }
        Some(length)
    }

    fn odom(&self, t: f64) -> Odometry {
        let mut o = Odometry {
            header: Header {
                stamp: Time::from_secs_f64(1000.0 + t),
                frame_id: "map".into(),
            },
            child_frame_id: "base_link".into(),
            ..Default::default()
        };
        o.pose.pose.position = reflex_nav::ros::wire::messages::Point {
            x: self.at.x,
            y: self.at.y,
            z: 0.0,
        };
        o.pose.pose.orientation = Quaternion::from_yaw(self.yaw);
        o.twist.twist.linear.x = self.v;
        o.twist.twist.angular.z = self.w;
        o
    }
}

#[derive(Debug, Default)]
struct Tally {
    reached: usize,
    collided: usize,
    flips: usize,
    /// Path length over straight distance, summed over the runs.
    ratio: f64,
    worst_ratio: f64,
    seconds: f64,
    runs: usize,
}

/// One run from `start` facing +x for at most 60 s: (reached, collided, ω sign flips, path
/// length / straight distance, seconds).
fn run(start: Point, law_before_22: bool) -> (bool, bool, usize, f64, f64) {
    let ws = Workspace::paper();
    let model = Model::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join(DEFAULT_MODEL))
        .unwrap_or_else(|e| panic!("{e}"));
    let params = NodeParams {
        drive: Drive::Differential,
        safety_shield: false,
        control_rate_hz: RATE_HZ,
        max_accel: ACCEL,
        max_decel: ACCEL,
        max_angular_accel: ANGULAR_ACCEL,
        ..Default::default()
    };
    let (max_v, max_w) = (params.max_speed, params.max_angular_speed);
    let mut node = NodeLogic::new(params, model);
    let mut goal = PoseStamped::default();
    goal.header.frame_id = "map".into();
    goal.pose.position.x = ws.goal.x;
    goal.pose.position.y = ws.goal.y;
    node.on_goal(&goal, 0.0).unwrap();
    let mut obstacles = CircleObstacleArray::default();
    obstacles.header.frame_id = "map".into();
    for c in &ws.obstacles {
        let mut o = CircleObstacle::default();
        (o.center.x, o.center.y, o.radius) = (c.center.x, c.center.y, c.radius);
        obstacles.obstacles.push(o);
    }
    node.on_obstacles(&obstacles, 0.0).unwrap();
    let mut base = Base {
        at: start,
        yaw: 0.0,
        v: 0.0,
        w: 0.0,
    };
    let period = 1.0 / RATE_HZ;
    let (mut length, mut flips, mut last_sign) = (0.0, 0, 0.0);
    let (mut reached, mut collided, mut t) = (false, false, 0.0);
    for k in 0..(60.0 * RATE_HZ) as usize {
        t = k as f64 * period;
        node.on_odom(&base.odom(t), t).unwrap();
        let Some(out) = node.tick(t) else { continue };
        if out.step.mode == StepCommand::MODE_GOAL_REACHED {
            reached = true;
            break;
        }
        let mut cmd = Velocity {
            vx: out.twist.linear.x,
            vy: 0.0,
            wz: out.twist.angular.z,
        };
        if law_before_22 {
            let d = Point::new(out.step.displacement.x, out.step.displacement.y);
            cmd = common::tracking_before_22::differential(d, base.yaw, period, max_v, max_w);
        }
        if cmd.wz.abs() > OMEGA_EPS {
            let sign = cmd.wz.signum();
            flips += usize::from(last_sign != 0.0 && sign != last_sign);
            last_sign = sign;
        }
        match base.drive(cmd, period, &ws) {
            Some(l) => length += l,
            None => {
                collided = true;
                break;
            }
        }
    }
    let straight = (base.at - start).norm().max(1e-9);
    (reached, collided, flips, length / straight, t)
}

fn tally(law_before_22: bool) -> Tally {
    let mut s = Tally::default();
    for &start in &Workspace::paper().training_starts {
        let (reached, collided, flips, ratio, seconds) = run(start, law_before_22);
        eprintln!(
            "{} from ({}, {}): reached {reached}, collided {collided}, omega sign flips \
             {flips}, path / straight {ratio:.3}, {seconds:.2} s",
            if law_before_22 { "before" } else { "new" },
            start.x,
            start.y
        );
        s.reached += usize::from(reached);
        s.collided += usize::from(collided);
        s.flips += flips;
        s.ratio += ratio;
        s.worst_ratio = s.worst_ratio.max(ratio);
        s.seconds += seconds;
        s.runs += 1;
    }
    s
}

#[test]
fn the_new_law_neither_bangs_nor_loops_where_the_old_one_did() {
    let old = tally(true);
    let new = tally(false);
    for (name, s) in [("before issue 22", &old), ("new law", &new)] {
        eprintln!(
            "{name}: {}/{} reached, {} collided, omega sign flips {} in total ({:.1} a run), \
             path / straight {:.3} mean, {:.3} worst, {:.1} s driven a run",
            s.reached,
            s.runs,
            s.collided,
            s.flips,
            s.flips as f64 / s.runs as f64,
            s.ratio / s.runs as f64,
            s.worst_ratio,
            s.seconds / s.runs as f64
        );
    }
    assert_eq!(new.reached, new.runs, "{new:?}");
    assert_eq!(new.collided, 0, "{new:?}");
    assert!(new.flips * 2 <= old.flips, "{new:?}\n{old:?}");
    assert!(new.worst_ratio < 1.5, "{new:?}");
    assert!(new.ratio <= old.ratio, "{new:?}\n{old:?}");
}
