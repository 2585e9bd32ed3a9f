//! The velocity command the node sends for one step (issue 10 §4, issue 22): the tracking
//! law's twist ([`crate::robot::motion`]) from the current velocity, then the safety shield
//! ([`Shield::shield_step`]) with its margin grown by the stopping distance at the current
//! speed. Pure: the node (src/ros/node/logic/shielding.rs) and `experiment evaluate`'s
//! differential rows both call [`command`], so the evaluation drives as the node does.

use crate::robot::motion::{self, Limits, Tracking};
use crate::robot::safety_shield::{Motion, Shield, ShieldedStep, StepAction};
use crate::world::geometry::{Point, Room};
use crate::world::scene::Scene;
use crate::world::simulated_world::{Drive, Velocity};

/// A differential robot's twist is checked over this many control periods (the arc it draws
/// until a command after the next one would correct it); a holonomic step over one.
pub const DIFFERENTIAL_HORIZON_PERIODS: f64 = 2.0;

/// How the node turns a step into a command (its parameters `drive`, `control_rate_hz`,
/// the limits, the tracking law, `safety_shield`, `safety_margin`, `safety_ttc_s`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CommandParams {
    pub drive: Drive,
    /// Control period (s): 1 / `control_rate_hz` (node default 0.05).
    pub period: f64,
    pub limits: Limits,
    pub tracking: Tracking,
    /// The shield's margin (beyond the body) and time to collision; None: no shield.
    pub shield: Option<Shield>,
}

/// A command and what the shield did to it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Command {
    /// The velocity to send (robot frame).
    pub velocity: Velocity,
    /// The shield's verdict (None without a shield).
    pub shielded: Option<ShieldedStep>,
    /// The shield's settings at this speed (margin grown by the stopping distance).
    pub settings: Option<Shield>,
    /// The tracking law's twist for the slid step, when the shield tried one.
    pub slid_velocity: Option<Velocity>,
}

/// The twist (robot frame) that tracks `step` over one period from a robot heading `yaw`,
/// changed from `current` within the acceleration limits.
pub fn track(p: &CommandParams, step: Point, yaw: f64, current: Velocity) -> Velocity {
    let target = match p.drive {
        Drive::Holonomic => motion::holonomic(step, yaw, p.period, &p.limits),
        Drive::Differential => motion::differential(step, yaw, p.period, &p.limits, &p.tracking),
    };
    motion::accelerate(current, target, p.period, &p.limits)
}

/// The motion `v` (robot frame) draws from a robot heading `yaw`, in the world frame.
pub fn motion_of(drive: Drive, v: Velocity, yaw: f64) -> Motion {
    match drive {
        Drive::Holonomic => {
            let (s, c) = yaw.sin_cos();
            Motion::Straight {
                velocity: Point::new(c * v.vx - s * v.vy, s * v.vx + c * v.vy),
            }
        }
        Drive::Differential => Motion::Arc {
            yaw,
            v: v.vx,
            w: v.wz,
        },
    }
}

/// The shield at `speed`: its margin plus the distance the robot needs to stop at
/// `max_decel`, v² / 2a (issue 22: a margin kept only at the edge lets a robot that cannot
/// stop at once overrun it); an unlimited deceleration adds nothing.
pub fn at_speed(shield: Shield, speed: f64, max_decel: f64) -> Shield {
    let stopping = if max_decel.is_finite() && max_decel > 0.0 {
        speed * speed / (2.0 * max_decel)
    } else {
        0.0
    };
    Shield {
        margin: shield.margin + stopping,
        ..shield
    }
}

/// The time over which a twist is checked: one period (holonomic) or
/// [`DIFFERENTIAL_HORIZON_PERIODS`].
pub fn horizon(p: &CommandParams) -> f64 {
    match p.drive {
        Drive::Holonomic => p.period,
        Drive::Differential => DIFFERENTIAL_HORIZON_PERIODS * p.period,
    }
}

/// The command for `step` (world frame, as `obstacles`) of a robot at `robot` heading `yaw`
/// moving at `current`: the tracked twist, through the shield when there is one. Slid: the
/// slid step's twist; held: no linear speed, a differential robot turning in place as the
/// slid step (else the proposed one) asks; otherwise scaled (linear and angular alike, the
/// arc's shape kept) by the verdict's scale.
pub fn command(
    p: &CommandParams,
    robot: Point,
    yaw: f64,
    step: Point,
    current: Velocity,
    obstacles: Scene<'_>,
    room: &Room,
) -> Command {
    let twist = track(p, step, yaw, current);
    let Some(base) = p.shield else {
        return Command {
            velocity: twist,
            shielded: None,
            settings: None,
            slid_velocity: None,
        };
    };
    let settings = at_speed(base, current.vx.hypot(current.vy), p.limits.max_decel);
    let motion = |s: Point| motion_of(p.drive, track(p, s, yaw, current), yaw);
    let r = settings.shield_step(robot, step, &motion, horizon(p), obstacles, room);
    let slid_velocity = r.slid.map(|s| track(p, s, yaw, current));
    let velocity = if r.action == StepAction::Held {
        let turn = slid_velocity.map_or(twist.wz, |t| t.wz);
        let turning = p.drive == Drive::Differential;
        Velocity {
            wz: if turning { turn } else { 0.0 },
            ..Velocity::default()
        }
    } else {
        let t = match (r.slid_taken, slid_velocity) {
            (true, Some(t)) => t,
            _ => twist,
        };
        slowed(
            p,
            &settings,
            t,
            r.verdict.scale,
            robot,
            yaw,
            obstacles,
            room,
        )
    };
    Command {
        velocity,
        shielded: Some(r),
        settings: Some(settings),
        slid_velocity,
    }
}

/// `t` slowed by the verdict's `scale` k. Holonomic, and whenever it is not safe
/// otherwise: linear and angular alike, k · t (the checked arc's shape kept). Differential:
/// the forward speed k · v with the turn rate kept, when that arc itself passes the shield
/// unchanged (scale 1) — a round body turning never comes closer to anything, and a robot
/// slowed to a standstill in front of an obstacle must still be able to turn away from it
/// (with ω scaled too it stood facing the obstacle, neither driving nor turning: issue 22).
#[allow(clippy::too_many_arguments)]
fn slowed(
    p: &CommandParams,
    shield: &Shield,
    t: Velocity,
    k: f64,
    robot: Point,
    yaw: f64,
    obstacles: Scene<'_>,
    room: &Room,
) -> Velocity {
    let scaled = Velocity {
        vx: t.vx * k,
        vy: t.vy * k,
        wz: t.wz * k,
    };
    if k >= 1.0 || p.drive != Drive::Differential {
        return scaled;
    }
    let turning = Velocity { wz: t.wz, ..scaled };
    let v = shield.limit_twist(
        robot,
        motion_of(p.drive, turning, yaw),
        horizon(p),
        obstacles,
        room,
    );
    if !v.blocked && v.scale >= 1.0 {
        turning
    } else {
        scaled
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::geometry::Circle;

    fn params() -> CommandParams {
        CommandParams {
            drive: Drive::Differential,
            period: 0.1,
            limits: Limits {
                max_accel: 1.0,
                max_decel: 1.0,
                max_angular_accel: 3.0,
                ..Limits::default()
            },
            tracking: Tracking::default(),
            shield: Some(Shield::NODE_DEFAULT),
        }
    }

    #[test]
    fn the_stopping_distance_grows_the_margin() {
        let s = at_speed(Shield::NODE_DEFAULT, 0.5, 1.0);
        assert!((s.margin - (0.2 + 0.125)).abs() < 1e-12);
        assert_eq!(
            at_speed(Shield::NODE_DEFAULT, 0.5, f64::INFINITY).margin,
            0.2
        );
    }

    #[test]
    fn far_from_everything_the_command_is_the_tracked_twist() {
        let p = params();
        let cur = Velocity {
            vx: 0.3,
            ..Velocity::default()
        };
        let c = command(
            &p,
            Point::new(2.0, 2.0),
            0.0,
            Point::new(0.5, 0.0),
            cur,
            Scene::default(),
            &Room::PAPER,
        );
        assert_eq!(c.velocity, track(&p, Point::new(0.5, 0.0), 0.0, cur));
        assert_eq!(c.shielded.map(|r| r.action), Some(StepAction::Kept));
    }

    #[test]
    fn a_robot_inside_the_margin_heading_into_a_disc_gets_no_linear_speed() {
        let p = params();
        let circles = [Circle::new(3.0, 2.0, 0.5)];
        // Edge at x = 2.5, the robot at 2.31: inside the margin, heading straight in.
        let c = command(
            &p,
            Point::new(2.31, 2.0),
            0.0,
            Point::new(0.5, 0.0),
            Velocity::default(),
            Scene::from(&circles),
            &Room::PAPER,
        );
        // Slid round it (a quarter turn): the robot turns in place, it does not drive in.
        assert_ne!(c.shielded.map(|r| r.action), Some(StepAction::Kept));
        assert_eq!((c.velocity.vx, c.velocity.vy), (0.0, 0.0));
        let no_shield = CommandParams { shield: None, ..p };
        let c = command(
            &no_shield,
            Point::new(2.31, 2.0),
            0.0,
            Point::new(0.5, 0.0),
            Velocity::default(),
            Scene::from(&circles),
            &Room::PAPER,
        );
        assert!(c.velocity.vx > 0.0);
    }

    #[test]
    fn a_differential_robot_slowed_by_the_shield_keeps_its_turn_where_that_is_safe() {
        // The regression: the shield scaled ω with v, so a robot slowed to a standstill
        // facing an obstacle could not turn away from it either.
        let p = params();
        let s = Shield::NODE_DEFAULT;
        let t = Velocity {
            vx: 0.4,
            vy: 0.0,
            wz: 1.2,
        };
        let at = Point::new(2.0, 2.0);
        let free = slowed(&p, &s, t, 0.5, at, 0.0, Scene::default(), &Room::PAPER);
        assert_eq!((free.vx, free.wz), (0.2, 1.2));
        let holonomic = CommandParams {
            drive: Drive::Holonomic,
            ..p
        };
        let h = slowed(
            &holonomic,
            &s,
            t,
            0.5,
            at,
            0.0,
            Scene::default(),
            &Room::PAPER,
        );
        assert_eq!((h.vx, h.wz), (0.2, 0.6));
        // Where the turning arc itself would break the margin, both are scaled.
        let circles = [Circle::new(2.5, 2.0, 0.3)];
        let near = slowed(&p, &s, t, 0.5, at, 0.0, Scene::from(&circles), &Room::PAPER);
        assert_eq!((near.vx, near.wz), (0.2, 0.6));
    }
}
