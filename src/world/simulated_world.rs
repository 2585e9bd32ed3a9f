//! The simulated world behind `reflex-nav sim` and the demo: a point robot in a workspace,
//! driven either by the path-finder's step targets (as in the paper's simulations) or by
//! velocity commands integrated over time (holonomic or differential drive); obstacles and
//! the goal move with their velocities (Fig. 14); collisions are detected on the swept
//! segment. Pure: time and commands come in, state and events come out.

use crate::world::geometry::{Circle, Point};
use crate::world::scene::{Scene, step_clearance};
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

    /// Moves to `to` unless the segment collides; `goal` is the goal that counts as reached.
    fn move_to(&mut self, to: Point, dt: f64, goal: Point) -> Event {
        if self.collided {
            self.velocity = Point::zeros();
            self.angular = 0.0;
            return Event::Collision;
        }
        match step_clearance(
            self.position,
            to,
            self.workspace.scene(),
            &self.workspace.room,
        ) {
            None => {
                self.collided = true;
                self.min_clearance = 0.0;
                self.velocity = Point::zeros();
                self.angular = 0.0;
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

    /// Integrates a velocity command for `dt` seconds (exact for constant v and ω).
    pub fn integrate(&mut self, cmd: Velocity, dt: f64) -> Event {
        let delta = self.displacement(cmd, dt);
        self.heading = wrap(self.heading + cmd.wz * dt);
        self.angular = cmd.wz;
        self.advance_scene(dt);
        let to = self.position + delta;
        let goal = self.workspace.goal;
        self.move_to(to, dt, goal)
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
        self.velocity = Point::zeros();
        self.angular = 0.0;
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
}
