//! A differential-drive robot for `evaluate`'s robot worlds (issue 22): a controller's step
//! becomes a velocity command by a plain tracking law, and the simulated world integrates it
//! within the speed and acceleration limits, with the body's collisions judged in its
//! configuration space ([`crate::world::simulated_world`]). The law is this evaluation's,
//! not the node's: it slows with the heading error before it caps the speed, and turns in
//! proportion to the error, with a limit.

use crate::pathfinder::paths::{Outcome, PathResult};
use crate::robot::motion;
use crate::robot::safety_shield::Shield;
use crate::robot::shielded_command::{self, CommandParams};
use crate::world::geometry::Point;
use crate::world::planner::Subgoals;
use crate::world::scene::Scene;
use crate::world::simulated_world::{Drive, Event, MotionLimits, Velocity, World};
use crate::world::workspace::Workspace;
use serde::{Deserialize, Serialize};

/// The differential-drive robot of the robot worlds' drive rows.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DriveSettings {
    /// Seconds between commands (a step decided, a command held).
    pub period: f64,
    pub limits: MotionLimits,
    /// The node's tracking law's τ (s): ω = heading error / τ within max_angular
    /// ([`crate::robot::motion::Tracking`], the node's `heading_time_constant_s`).
    pub heading_time_constant: f64,
    /// No forward speed at or beyond this heading error (rad; the node's
    /// `rotate_to_heading_min_angle`).
    pub rotate_in_place_angle: f64,
    /// The goal is reached within this distance.
    pub goal_tolerance: f64,
    /// Simulated seconds before an episode is a timeout.
    pub time_limit: f64,
    /// The rows *as the node drives*: the node's shield and escape with its defaults.
    pub node: NodeDriveSettings,
}

/// What the node puts between the path-finder's step and the base, with the node's
/// defaults (`safety_margin` 0.2 m, `safety_ttc_s` 1 s, `escape_patience_s` 3 s; the
/// base's `max_decel` here that of the simulated robot).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NodeDriveSettings {
    /// The shield's clearance beyond the body (the node's `safety_margin`).
    pub safety_margin: f64,
    /// The shield's time to collision (s; `safety_ttc_s`).
    pub safety_ttc_s: f64,
    /// The deceleration the shield's stopping distance v² / 2a counts on (m/s²; `max_decel`).
    pub max_decel: f64,
    /// Seconds without progress before the escape follows a boundary (`escape_patience_s`).
    pub escape_patience_s: f64,
}

impl DriveSettings {
    /// The node's command settings for this robot ([`shielded_command::command`]): its
    /// limits, tracking law and, with `shield`, the node's shield.
    pub fn command_params(&self, shield: bool) -> CommandParams {
        let n = &self.node;
        CommandParams {
            drive: Drive::Differential,
            period: self.period,
            limits: motion::Limits {
                max_speed: self.limits.max_speed,
                max_angular_speed: self.limits.max_angular,
                max_accel: self.limits.max_accel,
                max_decel: n.max_decel,
                max_angular_accel: self.limits.max_angular_accel,
            },
            tracking: motion::Tracking {
                heading_time_constant: self.heading_time_constant,
                rotate_in_place_angle: self.rotate_in_place_angle,
            },
            shield: shield.then_some(Shield {
                margin: n.safety_margin,
                ttc_s: n.safety_ttc_s,
            }),
        }
    }
}

/// The tracking law: the node's ([`motion::differential`]), the command that follows
/// `step` (a displacement in the world frame) from `heading`: speed capped first, then
/// scaled down with the heading error e (none from `rotate_in_place_angle` on), ω = e / τ
/// within ±max_angular. The simulated base then reaches it within its accelerations.
pub fn command(step: Point, heading: f64, s: &DriveSettings) -> Velocity {
    let limits = motion::Limits {
        max_speed: s.limits.max_speed,
        max_angular_speed: s.limits.max_angular,
        ..motion::Limits::default()
    };
    let tracking = motion::Tracking {
        heading_time_constant: s.heading_time_constant,
        rotate_in_place_angle: s.rotate_in_place_angle,
    };
    motion::differential(step, heading, s.period, &limits, &tracking)
}

/// A controller: (robot, the goal it heads for, obstacles, room walls known to it) to a step.
pub type Stepper<'a> = dyn FnMut(Point, Point, Scene<'_>) -> Point + 'a;

/// Drives from `start` in `truth` (the true geometry; a body of radius `body`) with the
/// controller seeing `seen` (the configuration space), heading for `subgoals` in turn when
/// given. Each step becomes a command by the tracking law alone ([`command`]; `node` None)
/// or as the node makes it (`node`: [`shielded_command::command`], its shield on what the
/// controller sees, from the base's current velocity). The path's steps are commands, its
/// length the distance driven, its clearance the body's.
#[allow(clippy::too_many_arguments)]
pub fn drive_episode(
    truth: &Workspace,
    seen: &Workspace,
    body: f64,
    start: Point,
    s: &DriveSettings,
    node: Option<&CommandParams>,
    mut subgoals: Option<Subgoals>,
    controller: &mut Stepper<'_>,
) -> PathResult {
    let mut w = World::new(
        truth.clone(),
        start,
        Drive::Differential,
        s.period,
        s.goal_tolerance,
    );
    w.body = body;
    w.limits = Some(s.limits);
    let ticks = (s.time_limit / s.period).ceil() as usize;
    let mut points = vec![start];
    let mut outcome = Outcome::Timeout;
    for _ in 0..ticks {
        let target = match subgoals.as_mut() {
            Some(sg) => sg.heading(w.position, truth.goal).0,
            None => truth.goal,
        };
        let step = controller(w.position, target, seen.scene());
        let cmd = match node {
            None => command(step, w.heading, s),
            Some(p) => {
                let room = seen.room;
                let c = shielded_command::command(
                    p,
                    w.position,
                    w.heading,
                    step,
                    w.twist,
                    seen.scene(),
                    &room,
                );
                c.velocity
            }
        };
        let event = w.integrate(cmd, s.period);
        points.push(w.position);
        match event {
            Event::Moving => continue,
            Event::Collision => outcome = Outcome::Collision,
            Event::GoalReached => outcome = Outcome::Goal,
        }
        break;
    }
    PathResult {
        outcome,
        steps: points.len() - 1,
        length: w.travelled,
        min_clearance: if outcome == Outcome::Collision {
            0.0
        } else {
            w.min_clearance
        },
        start_distance: (truth.goal - start).norm(),
        points,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn settings() -> DriveSettings {
        DriveSettings {
            period: 0.1,
            limits: MotionLimits {
                max_speed: 0.5,
                max_angular: 1.5,
                max_accel: 1.0,
                max_angular_accel: 3.0,
            },
            heading_time_constant: 0.25,
            rotate_in_place_angle: 0.785,
            goal_tolerance: 0.1,
            time_limit: 60.0,
            node: NodeDriveSettings {
                safety_margin: 0.2,
                safety_ttc_s: 1.0,
                max_decel: 1.0,
                escape_patience_s: 3.0,
            },
        }
    }

    #[test]
    fn the_law_slows_with_the_heading_error_and_turns_within_its_limit() {
        let s = settings();
        let ahead = command(Point::new(2.0, 0.0), 0.0, &s);
        assert_eq!((ahead.vx, ahead.wz), (0.5, 0.0));
        let side = command(Point::new(0.0, 2.0), 0.0, &s);
        assert!(side.vx.abs() < 1e-12 && side.wz == 1.5, "{side:?}");
        let short = command(Point::new(0.02, 0.01), 0.0, &s);
        let e = 0.5f64.atan();
        let scale = (e.cos() - 0.785f64.cos()) / (1.0 - 0.785f64.cos());
        assert!((short.vx - 0.02f64.hypot(0.01) / 0.1 * scale).abs() < 1e-12);
        assert!(
            (short.wz - (e / 0.25).min(1.5)).abs() < 1e-12,
            "capped at 1.5 rad/s"
        );
        assert_eq!(command(Point::zeros(), 1.0, &s), Velocity::default());
    }

    #[test]
    fn straight_to_the_goal_within_the_limits_and_into_a_wall_collides() {
        let mut ws = Workspace::paper();
        ws.obstacles.clear();
        let s = settings();
        let mut to_goal = |r: Point, g: Point, _: Scene<'_>| g - r;
        let start = Point::new(2.0, 2.0);
        let r = drive_episode(&ws, &ws, 0.2, start, &s, None, None, &mut to_goal);
        assert_eq!(r.outcome, Outcome::Goal);
        // 8.5 units at ≤ 0.5 units/s: no sooner than 17 s.
        assert!(r.steps as f64 * s.period >= 8.4 / 0.5, "{}", r.steps);
        let mut walled = ws.clone();
        walled.segments = vec![crate::world::segment::Segment::new(
            Point::new(3.0, 5.0),
            Point::new(5.0, 3.0),
        )];
        let r = drive_episode(&walled, &walled, 0.2, start, &s, None, None, &mut to_goal);
        assert_eq!(r.outcome, Outcome::Collision);
        let end = r.points.last().copied().unwrap_or(start);
        assert!(walled.segments[0].edge_distance(end) >= 0.2, "{end:?}");
    }
}
