//! The safety shield in the node (issue 10 §4): every twist the path-finder's step gives is
//! checked by [`crate::safety_shield::Shield`] against the live obstacles and the room's
//! walls, in metres, before it goes out. Its decisions are in the step command (mode and
//! reason, shortened displacement), so the bag log has them and replay, which runs this same
//! logic, reproduces them.

use super::{Drive, NodeLogic, StepCommand, Twist};
use crate::geometry::{Circle, Point};
use crate::ros::wire::adapters;
use crate::safety_shield::{Limiter, Motion, Shield, TwistVerdict};

/// The outward part added to a slid step, as a share of its length (a 3° turn).
pub const SLIDE_OUTWARDS: f64 = 0.05;

/// What the shield did to a step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShieldAction {
    /// Nothing: the step goes out as the path-finder proposed it.
    Kept,
    /// Slid, shortened or slowed down.
    Changed,
    /// Held (zero twist, `MODE_STOPPED`).
    Held,
}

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
        let limiter = v.limiter?;
        let mut slid = shield.slide(robot_m, proposed, limiter, obstacles_m);
        if slid.norm() < crate::safety_shield::BLOCKED_BELOW {
            slid = around(robot_m, proposed, limiter, obstacles_m)?;
        }
        // The tangent of the margin's circle leaves it, but only just: rounding can make it
        // look inwards and hold the robot. A little outwards keeps it sliding.
        if let Some(n) = outward(robot_m, limiter, obstacles_m) {
            slid += n * (SLIDE_OUTWARDS * slid.norm());
        }
        let twist = self.twist(slid, yaw);
        let verdict = self.shield_verdict(robot_m, yaw, &twist, obstacles_m);
        Some((slid, twist, verdict))
    }

    /// Applies the shield to the step command and twist of the robot at `robot_m`: unchanged,
    /// scaled down (the step shortened alike), slid along what blocks it, or held (zero
    /// twist, `MODE_STOPPED`, reason `blocked`; a differential robot still turns in place
    /// towards the slid step). Held steps are not learned from (the robot did not make
    /// them). Also says what it did.
    pub(super) fn shield(
        &mut self,
        robot_m: Point,
        yaw: f64,
        obstacles_m: &[Circle],
        step: &mut StepCommand,
        twist: Twist,
        now: f64,
    ) -> (Twist, ShieldAction) {
        if !self.params.safety_shield {
            self.blocked_since = None;
            return (twist, ShieldAction::Kept);
        }
        let mut changed = false;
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
                    changed = true;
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
            return (held, ShieldAction::Held);
        }
        self.blocked_since = None;
        // A robot that follows step targets moves the whole step, not one period of the
        // twist: its segment must keep the margin too (issue 10 §4).
        let whole = Point::new(step.displacement.x, step.displacement.y);
        let seg = Shield {
            margin: self.params.safety_margin,
            ttc_s: self.params.safety_ttc_s,
        }
        .limit_step(robot_m, whole, obstacles_m, &self.params.room);
        if seg.fraction < 1.0 {
            changed = true;
            step.displacement = adapters::to_vector(seg.step, 1.0);
            let by = seg.limiter.map_or("nothing".to_string(), |l| l.to_string());
            append(
                &mut step.reason,
                format!("shield: step shortened to {:.3} of it ({by})", seg.fraction),
            );
        }
        let k = v.scale;
        if k < 1.0 {
            changed = true;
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
        let action = if changed {
            ShieldAction::Changed
        } else {
            ShieldAction::Kept
        };
        (t, action)
    }
}

/// A step straight at the centre of the obstacle that blocks it (nothing left to slide
/// along: the path-finder heading for a goal behind the obstacle's centre would be held
/// there for ever) turned a quarter counter-clockwise, so that the robot goes round it; a
/// fixed side, so that it does not dither between sides. None for walls and zero steps.
fn around(from: Point, step: Point, limiter: Limiter, obstacles: &[Circle]) -> Option<Point> {
    let n = outward(from, limiter, obstacles)?;
    if step.norm() < crate::safety_shield::BLOCKED_BELOW {
        return None;
    }
    Some(Point::new(-n.y, n.x) * step.norm())
}

/// The unit vector from the centre of the obstacle `limiter` to `from` (None for walls).
fn outward(from: Point, limiter: Limiter, obstacles: &[Circle]) -> Option<Point> {
    let Limiter::Obstacle(i) = limiter else {
        return None;
    };
    let away = from - obstacles.get(i)?.center;
    (away.norm() > 0.0).then(|| away.normalize())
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
