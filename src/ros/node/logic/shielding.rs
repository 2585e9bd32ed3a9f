//! The safety shield in the node (issue 10 §4): every twist the path-finder's step gives is
//! checked by [`crate::safety_shield::Shield`] against the live obstacles and the room's
//! walls, in metres, before it goes out. Its decisions are in the step command (mode and
//! reason, shortened displacement), so the bag log has them and replay, which runs this same
//! logic, reproduces them.

use super::{Drive, NodeLogic, StepCommand, Twist};
use crate::geometry::{Circle, Point};
use crate::ros::wire::adapters;
use crate::safety_shield::{Motion, Shield, TwistVerdict};

/// A differential robot's twist is checked over this many control periods (the arc it draws
/// until a command after the next one would correct it); a holonomic step over one.
pub const DIFFERENTIAL_HORIZON_PERIODS: f64 = 2.0;

impl NodeLogic {
    /// How long (s) the shield has held the robot without a break, at `now`.
    pub fn blocked_for(&self, now: f64) -> Option<f64> {
        self.blocked_since.map(|t| now - t)
    }

    /// The motion `twist` (robot frame) draws from a robot heading `yaw`, in the map frame.
    fn motion(&self, twist: &Twist, yaw: f64) -> Motion {
        match self.params.drive {
            Drive::Holonomic => {
                let (s, c) = yaw.sin_cos();
                let (x, y) = (twist.linear.x, twist.linear.y);
                Motion::Straight {
                    velocity: Point::new(c * x - s * y, s * x + c * y),
                }
            }
            Drive::Differential => Motion::Arc {
                yaw,
                v: twist.linear.x,
                w: twist.angular.z,
            },
        }
    }

    /// The shield's verdict on `twist` for the robot at `robot_m` (metres).
    fn shield_verdict(
        &self,
        robot_m: Point,
        yaw: f64,
        twist: &Twist,
        obstacles_m: &[Circle],
    ) -> TwistVerdict {
        let shield = Shield {
            margin: self.params.safety_margin,
            ttc_s: self.params.safety_ttc_s,
        };
        let horizon = match self.params.drive {
            Drive::Holonomic => self.period(),
            Drive::Differential => DIFFERENTIAL_HORIZON_PERIODS * self.period(),
        };
        let motion = self.motion(twist, yaw);
        shield.limit_twist(robot_m, motion, horizon, obstacles_m, &self.params.room)
    }

    /// For a blocked step: the step slid along what blocked it ([`Shield::slide`]), its
    /// twist and that twist's verdict; None when nothing is left of it.
    fn slid(
        &self,
        robot_m: Point,
        yaw: f64,
        obstacles_m: &[Circle],
        proposed: Point,
        v: &TwistVerdict,
    ) -> Option<(Point, Twist, TwistVerdict)> {
        let shield = Shield {
            margin: self.params.safety_margin,
            ttc_s: self.params.safety_ttc_s,
        };
        let slid = shield.slide(robot_m, proposed, v.limiter?, obstacles_m);
        if slid.norm() < crate::safety_shield::BLOCKED_BELOW {
            return None;
        }
        let twist = self.twist(slid, yaw);
        let verdict = self.shield_verdict(robot_m, yaw, &twist, obstacles_m);
        Some((slid, twist, verdict))
    }

    /// Applies the shield to the step command and twist of the robot at `robot_m`: unchanged,
    /// scaled down (the step shortened alike), slid along what blocks it, or held (zero
    /// twist, `MODE_STOPPED`, reason `blocked`; a differential robot still turns in place
    /// towards the slid step). Held steps are not learned from (the robot did not make
    /// them).
    pub(super) fn shield(
        &mut self,
        robot_m: Point,
        yaw: f64,
        obstacles_m: &[Circle],
        step: &mut StepCommand,
        twist: Twist,
        now: f64,
    ) -> Twist {
        if !self.params.safety_shield {
            self.blocked_since = None;
            return twist;
        }
        let mut v = self.shield_verdict(robot_m, yaw, &twist, obstacles_m);
        let mut twist = twist;
        let what = v.limiter.map_or("nothing".to_string(), |l| l.to_string());
        let mut turn = twist.angular.z;
        if v.blocked {
            let proposed = Point::new(step.displacement.x, step.displacement.y);
            if let Some((slid, slid_twist, slid_v)) =
                self.slid(robot_m, yaw, obstacles_m, proposed, &v)
            {
                turn = slid_twist.angular.z;
                if !slid_v.blocked {
                    append(&mut step.reason, format!("shield: sliding along {what}"));
                    step.displacement = adapters::to_vector(slid, 1.0);
                    twist = slid_twist;
                    v = slid_v;
                }
            }
        }
        if v.blocked {
            self.blocked_since.get_or_insert(now);
            self.previous = None;
            step.displacement = Default::default();
            step.target = adapters::to_point(robot_m, 1.0);
            let turning = self.params.drive == Drive::Differential && turn != 0.0;
            let note = format!(
                "blocked: {what} within safety_margin {} m{}",
                self.params.safety_margin,
                if turning { "; turning in place" } else { "" }
            );
            if step.mode != StepCommand::MODE_STUCK {
                step.mode = StepCommand::MODE_STOPPED;
            }
            append(&mut step.reason, note);
            let mut held = Twist::default();
            if turning {
                held.angular.z = turn;
            }
            return held;
        }
        self.blocked_since = None;
        let k = v.scale;
        if k < 1.0 {
            step.displacement.x *= k;
            step.displacement.y *= k;
            append(
                &mut step.reason,
                format!(
                    "shield: speed x{k:.3} ({what}; time to collision {:.2} s)",
                    v.time_to_collision
                ),
            );
        }
        if k < 1.0 || !step.reason.is_empty() {
            step.target = adapters::to_point(
                robot_m + Point::new(step.displacement.x, step.displacement.y),
                1.0,
            );
        }
        let mut t = twist;
        t.linear.x *= k;
        t.linear.y *= k;
        t.angular.z *= k;
        t
    }
}

/// Adds `note` to a step's reason.
fn append(reason: &mut String, note: String) {
    if reason.is_empty() {
        *reason = note;
    } else {
        reason.push_str("; ");
        reason.push_str(&note);
    }
}
