//! The simulated world behind `reflex-nav sim` and the demo: a robot in a workspace,
//! driven either by the path-finder's step targets (as in the paper's simulations) or by
//! velocity commands integrated over time (holonomic or differential drive, optionally
//! within speed and acceleration limits); obstacles and the goal move with their velocities
//! (Fig. 14); collisions are detected on the swept segment. The robot is a point (the
//! paper's) or a round body: then collisions are judged in its configuration space, every
//! obstacle grown by its radius and the room shrunk by it. Pure: time and commands come in,
//! state and events come out.

use crate::world::geometry::{Circle, Point, Room};
use crate::world::scene::{Obstacles, Scene, step_clearance};
use crate::world::workspace::Workspace;
use serde::{Deserialize, Serialize};

/// How velocity commands move the robot.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Drive {
    /// vx, vy in the robot's frame; the heading follows ω.
    Holonomic,
    /// v along the heading and ω; vy is ignored.
    Differential,
}

impl std::str::FromStr for Drive {
    type Err = String;
    fn from_str(s: &str) -> Result<Drive, String> {
        match s {
            "holonomic" => Ok(Drive::Holonomic),
            "differential" => Ok(Drive::Differential),
            _ => Err(format!("drive `{s}`: expected holonomic or differential")),
        }
    }
}

/// A velocity command in the robot's frame (geometry_msgs/Twist's planar part).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Velocity {
    pub vx: f64,
    pub vy: f64,
    pub wz: f64,
}

/// Speed and acceleration limits of a velocity-driven robot (beyond the paper, whose robot
/// jumps to each step's target). A command beyond them is clamped: first to the speeds,
/// then to what the accelerations reach from the current velocity within the update.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotionLimits {
    /// Largest linear speed (units/s; for a holonomic robot the norm of (vx, vy)).
    pub max_speed: f64,
    /// Largest angular speed (rad/s).
    pub max_angular: f64,
    /// Largest linear acceleration (units/s²; holonomic: the norm of the change).
    pub max_accel: f64,
    /// Largest angular acceleration (rad/s²).
    pub max_angular_accel: f64,
}

impl MotionLimits {
    /// `cmd` within the limits, starting from the body-frame velocity `now`, over `dt`.
    pub fn apply(&self, now: Velocity, cmd: Velocity, dt: f64) -> Velocity {
        let v = clamp_norm(Point::new(cmd.vx, cmd.vy), self.max_speed);
        let from = Point::new(now.vx, now.vy);
        let v = from + clamp_norm(v - from, self.max_accel * dt);
        let w = cmd.wz.clamp(-self.max_angular, self.max_angular);
        let dw = self.max_angular_accel * dt;
        Velocity {
            vx: v.x,
            vy: v.y,
            wz: now.wz + (w - now.wz).clamp(-dw, dw),
        }
    }
}

/// `v` shortened to at most `max` long.
fn clamp_norm(v: Point, max: f64) -> Point {
    let n = v.norm();
    if n > max && n > 0.0 { v * (max / n) } else { v }
}

/// What happened during an update.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Event {
    Moving,
    /// The swept segment entered an obstacle or left the room; the robot stays where it was
    /// before the update and the world stops moving it until reset.
    Collision,
    /// Within goal_ε of the goal.
    GoalReached,
}

/// The world's state.
#[derive(Clone, Debug, PartialEq)]
pub struct World {
    pub workspace: Workspace,
    pub position: Point,
    /// Heading in radians, counter-clockwise from +x.
    pub heading: f64,
    /// Linear velocity in the world frame and angular velocity (for odometry).
    pub velocity: Point,
    pub angular: f64,
    pub time: f64,
    pub drive: Drive,
    /// The body's radius (0: a point, the paper's robot; set after [`World::new`]).
    pub body: f64,
    /// Speed and acceleration limits of velocity commands (None: a command is followed at
    /// once, as before limits existed).
    pub limits: Option<MotionLimits>,
    /// The body-frame velocity last applied (what the limits start from).
    pub twist: Velocity,
    /// Seconds per workspace "step": obstacle and goal velocities are per step (as in the
    /// workspace files) and move velocity/step_period per second.
    pub step_period: f64,
    pub goal_epsilon: f64,
    pub collided: bool,
    /// Smallest clearance seen so far, and the distance travelled.
    pub min_clearance: f64,
    pub travelled: f64,
}

impl World {
    /// A world at `start`, heading for the goal.
    pub fn new(
        workspace: Workspace,
        start: Point,
        drive: Drive,
        step_period: f64,
        goal_epsilon: f64,
    ) -> World {
        let d = workspace.goal - start;
        World {
            heading: d.y.atan2(d.x),
            workspace,
            position: start,
            velocity: Point::zeros(),
            angular: 0.0,
            time: 0.0,
            drive,
            body: 0.0,
            limits: None,
            twist: Velocity::default(),
            step_period,
            goal_epsilon,
            collided: false,
            min_clearance: f64::INFINITY,
            travelled: 0.0,
        }
    }

    /// The circles now.
    pub fn obstacles(&self) -> &[Circle] {
        &self.workspace.obstacles
    }

    /// Circles and segments now.
    pub fn scene(&self) -> Scene<'_> {
        self.workspace.scene()
    }

    pub fn goal(&self) -> Point {
        self.workspace.goal
    }

    fn advance_scene(&mut self, dt: f64) {
        let f = dt / self.step_period;
        for o in self.workspace.obstacles.iter_mut() {
            o.center += o.velocity * f;
        }
        self.workspace.goal += self.workspace.goal_velocity * f;
        self.time += dt;
    }

    /// The obstacles grown by the body and the room shrunk by it: where the body's centre
    /// may go (the configuration space; the workspace itself for a point).
    pub fn configuration_space(&self) -> (Obstacles, Room) {
        let o = self.workspace.scene().to_owned().grown_by(self.body);
        (o, self.workspace.room.shrunk(self.body))
    }

    /// eq. 5's clearance of the body moving from its position to `to`; None on collision.
    fn clearance_to(&self, to: Point) -> Option<f64> {
        if self.body == 0.0 {
            return step_clearance(
                self.position,
                to,
                self.workspace.scene(),
                &self.workspace.room,
            );
        }
        let (o, room) = self.configuration_space();
        step_clearance(self.position, to, &o, &room)
    }

    /// Moves to `to` unless the segment collides; `goal` is the goal that counts as reached.
    fn move_to(&mut self, to: Point, dt: f64, goal: Point) -> Event {
        if self.collided {
            self.stop();
            return Event::Collision;
        }
        match self.clearance_to(to) {
            None => {
                self.collided = true;
                self.min_clearance = 0.0;
                self.stop();
                Event::Collision
            }
            Some(c) => {
                self.min_clearance = self.min_clearance.min(c);
                self.travelled += (to - self.position).norm();
                if dt > 0.0 {
                    self.velocity = (to - self.position) / dt;
                }
                self.position = to;
                if (goal - to).norm() < self.goal_epsilon {
                    Event::GoalReached
                } else {
                    Event::Moving
                }
            }
        }
    }

    /// The paper's simulation: the robot moves to the step's target in one step period;
    /// obstacles and goal advance by one step. Collisions are judged against the obstacles
    /// where they have moved to; the goal counts as reached within goal_ε of the goal the
    /// step was decided for (where it was before it moved, as `simulator`'s paths judge it,
    /// Fig. 14B) or of where it is now.
    pub fn step_to(&mut self, target: Point) -> Event {
        let d = target - self.position;
        if d.norm() > 0.0 {
            self.heading = d.y.atan2(d.x);
        }
        let aimed = self.workspace.goal;
        self.advance_scene(self.step_period);
        let e = self.move_to(target, self.step_period, aimed);
        if e == Event::Moving && (self.workspace.goal - target).norm() < self.goal_epsilon {
            // Where the goal is now: what a node seeing the new pose and goal checks.
            return Event::GoalReached;
        }
        e
    }

    fn stop(&mut self) {
        self.velocity = Point::zeros();
        self.angular = 0.0;
        self.twist = Velocity::default();
    }

    /// Integrates a velocity command for `dt` seconds (exact for constant v and ω), within
    /// the limits when there are any.
    pub fn integrate(&mut self, cmd: Velocity, dt: f64) -> Event {
        let cmd = self.limited(cmd, dt);
        self.twist = cmd;
        let delta = self.displacement(cmd, dt);
        self.heading = wrap(self.heading + cmd.wz * dt);
        self.angular = cmd.wz;
        self.advance_scene(dt);
        let to = self.position + delta;
        let goal = self.workspace.goal;
        self.move_to(to, dt, goal)
    }

    /// The command the robot follows: `cmd` within [`World::limits`] from [`World::twist`]
    /// (a differential robot has no sideways velocity), or `cmd` itself without limits.
    pub fn limited(&self, cmd: Velocity, dt: f64) -> Velocity {
        let Some(l) = self.limits else { return cmd };
        let cmd = match self.drive {
            Drive::Holonomic => cmd,
            Drive::Differential => Velocity { vy: 0.0, ..cmd },
        };
        l.apply(self.twist, cmd, dt)
    }

    /// Where a velocity command held for `dt` seconds would move the robot (the world
    /// frame displacement from its position; exact for constant v and ω).
    pub fn displacement(&self, cmd: Velocity, dt: f64) -> Point {
        let vy = match self.drive {
            Drive::Holonomic => cmd.vy,
            Drive::Differential => 0.0,
        };
        let (s, c) = self.heading.sin_cos();
        let w = cmd.wz;
        // Body-frame velocity (vx, vy) rotating with the heading: closed form.
        if w.abs() < 1e-9 {
            Point::new(c * cmd.vx - s * vy, s * cmd.vx + c * vy) * dt
        } else {
            let h1 = self.heading + w * dt;
            let (s1, c1) = h1.sin_cos();
            let ix = Point::new((s1 - s) / w, (c - c1) / w); // ∫ (cos, sin)
            let iy = Point::new((c1 - c) / w, (s1 - s) / w); // ∫ (−sin, cos)
            ix * cmd.vx + iy * vy
        }
    }

    /// Back to `start`, obstacles where they are, collision cleared.
    pub fn reset(&mut self, start: Point) {
        self.position = start;
        self.collided = false;
        self.stop();
        self.min_clearance = f64::INFINITY;
        self.travelled = 0.0;
    }
}

fn wrap(a: f64) -> f64 {
    let t = std::f64::consts::TAU;
    let r = a.rem_euclid(t);
    if r > std::f64::consts::PI { r - t } else { r }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn world(drive: Drive) -> World {
        World::new(Workspace::paper(), Point::new(1.0, 1.0), drive, 0.1, 0.05)
    }

    #[test]
    fn straight_and_turning_motion_integrate_exactly() {
        let mut w = world(Drive::Differential);
        w.heading = 0.0;
        w.integrate(
            Velocity {
                vx: 1.0,
                vy: 5.0,
                wz: 0.0,
            },
            0.5,
        );
        assert!(
            (w.position - Point::new(1.5, 1.0)).norm() < 1e-12,
            "vy ignored by differential drive"
        );
        // A quarter circle of radius 1: v = 1, ω = π/2 for 1 s.
        let mut w = world(Drive::Differential);
        w.heading = 0.0;
        let h = std::f64::consts::FRAC_PI_2;
        for _ in 0..10 {
            w.integrate(
                Velocity {
                    vx: h,
                    vy: 0.0,
                    wz: h,
                },
                0.1,
            );
        }
        assert!(
            (w.position - Point::new(2.0, 2.0)).norm() < 1e-9,
            "{:?}",
            w.position
        );
        assert!((w.heading - h).abs() < 1e-12);
        // Holonomic: sideways in the body frame.
        let mut w = world(Drive::Holonomic);
        w.heading = h;
        w.integrate(
            Velocity {
                vx: 0.0,
                vy: 1.0,
                wz: 0.0,
            },
            1.0,
        );
        assert!((w.position - Point::new(0.0, 1.0)).norm() < 1e-12);
    }

    #[test]
    fn collisions_stop_the_robot_and_goal_is_detected() {
        let mut w = world(Drive::Holonomic);
        assert_eq!(w.step_to(Point::new(3.0, 3.0)), Event::Moving);
        assert_eq!(w.step_to(Point::new(6.0, 3.2)), Event::Collision);
        assert_eq!(w.position, Point::new(3.0, 3.0));
        assert_eq!(
            w.step_to(Point::new(4.0, 3.0)),
            Event::Collision,
            "stays stopped"
        );
        w.reset(Point::new(7.99, 7.9));
        assert_eq!(w.step_to(Point::new(7.99, 7.97)), Event::GoalReached);
    }

    #[test]
    fn obstacles_and_goal_move_per_step_period() {
        let mut ws = Workspace::paper();
        ws.obstacles[0].velocity = Point::new(-0.1, 0.1);
        ws.goal_velocity = Point::new(0.02, 0.02);
        let mut w = World::new(ws, Point::new(1.0, 1.0), Drive::Holonomic, 0.1, 0.05);
        w.integrate(Velocity::default(), 0.05); // half a step
        assert!((w.obstacles()[0].center - Point::new(2.95, 6.05)).norm() < 1e-12);
        assert!((w.goal() - Point::new(8.01, 8.01)).norm() < 1e-12);
        assert!((w.time - 0.05).abs() < 1e-15);
        // A step that ends where the goal was when it was decided reaches it, although the
        // goal has moved on beyond goal_ε.
        let mut ws = Workspace::paper();
        ws.goal_velocity = Point::new(0.2, 0.0);
        let mut w = World::new(ws, Point::new(7.5, 8.0), Drive::Holonomic, 0.1, 0.05);
        assert_eq!(w.step_to(Point::new(7.99, 8.0)), Event::GoalReached);
        assert!((w.goal() - Point::new(8.2, 8.0)).norm() < 1e-12);
        // And one that ends within goal_ε of where it is now, too.
        w.reset(Point::new(7.5, 8.0));
        assert_eq!(w.step_to(Point::new(8.38, 8.0)), Event::GoalReached);
        w.reset(Point::new(7.5, 8.0));
        assert_eq!(w.step_to(Point::new(8.3, 8.0)), Event::Moving);
    }

    #[test]
    fn a_body_collides_where_a_point_passes_and_keeps_off_the_walls() {
        // The paper's first obstacle is centred (3, 6) with radius 0.75: a step along y = 5.1
        // passes 0.15 from its edge.
        let mut w = world(Drive::Holonomic);
        w.reset(Point::new(1.0, 5.1));
        assert_eq!(w.step_to(Point::new(2.0, 5.1)), Event::Moving);
        assert_eq!(
            w.step_to(Point::new(4.0, 5.1)),
            Event::Moving,
            "a point passes"
        );
        let mut w = world(Drive::Holonomic);
        w.body = 0.2;
        w.reset(Point::new(1.0, 5.1));
        assert_eq!(w.step_to(Point::new(2.0, 5.1)), Event::Moving);
        assert_eq!(w.step_to(Point::new(4.0, 5.1)), Event::Collision);
        // The walls: 0.1 from the room's edge is out of a 0.2 body's room.
        w.reset(Point::new(1.0, 1.0));
        assert_eq!(w.step_to(Point::new(1.0, 0.1)), Event::Collision);
        // A thin wall (a segment) is grown too.
        let mut ws = Workspace::paper();
        ws.segments = vec![crate::world::segment::Segment::new(
            Point::new(8.0, 1.0),
            Point::new(8.0, 3.0),
        )];
        let mut w = World::new(ws, Point::new(7.0, 2.0), Drive::Holonomic, 0.1, 0.05);
        w.body = 0.2;
        assert_eq!(w.step_to(Point::new(7.85, 2.0)), Event::Collision);
        w.reset(Point::new(7.0, 2.0));
        assert_eq!(w.step_to(Point::new(7.75, 2.0)), Event::Moving);
        assert!(
            (w.min_clearance - 0.05).abs() < 1e-12,
            "{}",
            w.min_clearance
        );
    }

    fn limits() -> MotionLimits {
        MotionLimits {
            max_speed: 0.5,
            max_angular: 1.5,
            max_accel: 1.0,
            max_angular_accel: 3.0,
        }
    }

    #[test]
    fn differential_drive_ramps_up_within_its_accelerations_and_speeds() {
        let mut w = world(Drive::Differential);
        w.heading = 0.0;
        w.limits = Some(limits());
        let full = Velocity {
            vx: 2.0,
            vy: 1.0,
            wz: 0.0,
        };
        w.integrate(full, 0.1);
        assert_eq!(
            w.twist,
            Velocity {
                vx: 0.1,
                vy: 0.0,
                wz: 0.0
            }
        );
        assert!((w.position - Point::new(1.01, 1.0)).norm() < 1e-12);
        for _ in 0..9 {
            w.integrate(full, 0.1);
        }
        assert!((w.twist.vx - 0.5).abs() < 1e-12, "capped at max_speed");
        // Turning: 0.3 rad/s per 0.1 s up to 1.5 rad/s; braking at 1 m/s².
        let turn = Velocity {
            vx: 0.0,
            vy: 0.0,
            wz: -9.0,
        };
        w.integrate(turn, 0.1);
        assert!((w.twist.wz + 0.3).abs() < 1e-12 && (w.twist.vx - 0.4).abs() < 1e-12);
        for _ in 0..9 {
            w.integrate(turn, 0.1);
        }
        assert!((w.twist.wz + 1.5).abs() < 1e-12 && w.twist.vx.abs() < 1e-12);
    }

    #[test]
    fn holonomic_limits_bound_the_velocity_vector() {
        let mut w = world(Drive::Holonomic);
        w.heading = 0.0;
        w.limits = Some(limits());
        w.integrate(
            Velocity {
                vx: 3.0,
                vy: 4.0,
                wz: 0.0,
            },
            0.1,
        );
        // 0.1 s at 1 m/s² along (3, 4)/5.
        assert!((w.twist.vx - 0.06).abs() < 1e-12 && (w.twist.vy - 0.08).abs() < 1e-12);
        // Without limits a command is followed at once.
        let mut free = world(Drive::Holonomic);
        free.heading = 0.0;
        let cmd = Velocity {
            vx: 3.0,
            vy: 4.0,
            wz: 0.0,
        };
        free.integrate(cmd, 0.1);
        assert_eq!(free.twist, cmd);
        assert!((free.position - Point::new(1.3, 1.4)).norm() < 1e-12);
    }
}
