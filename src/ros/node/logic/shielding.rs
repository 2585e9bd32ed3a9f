//! The safety shield in the node (issue 10 §4): every twist the path-finder's step gives is
//! checked by [`crate::robot::safety_shield::Shield`] against the live obstacles and the room's
//! walls, in metres, before it goes out. Its decisions are in the step command (mode and
//! reason, shortened displacement), so the bag log has them and replay, which runs this same
//! logic, reproduces them.

use super::{Drive, NodeLogic, StepCommand, Twist};
use crate::robot::safety_shield::{Limiter, Shield, StepAction};
use crate::robot::shielded_command::{self, CommandParams};
use crate::ros::wire::adapters;
use crate::world::geometry::{Point, Room};
use crate::world::scene::Scene;
use crate::world::simulated_world::{Drive as SimDrive, Velocity};

/// What the shield did to a step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShieldAction {
    /// Nothing: the step goes out as the path-finder proposed it.
    Kept,
    /// Shortened or slowed down (same direction).
    Changed,
    /// Slid along what blocked it (a new direction), perhaps shortened or slowed too.
    Slid,
    /// Held (zero twist, `MODE_STOPPED`).
    Held,
}

/// What the shield did to the last step, in words a display shows (`~/step_markers`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VerdictKind {
    /// The shield is off (`safety_shield: false`).
    Off,
    /// The step went out as proposed.
    Passed,
    /// Slowed by the time to collision (same step).
    Slowed,
    /// Shortened so that the whole step keeps the margin.
    Shortened,
    /// Slid along what blocked it.
    Slid,
    /// Held: zero step.
    Held,
}

impl VerdictKind {
    pub fn name(self) -> &'static str {
        match self {
            VerdictKind::Off => "shield off",
            VerdictKind::Passed => "passed",
            VerdictKind::Slowed => "slowed",
            VerdictKind::Shortened => "shortened",
            VerdictKind::Slid => "slid",
            VerdictKind::Held => "held",
        }
    }
}

/// The shield's verdict on the last step: the strongest thing it did, and its own notes in
/// the step's reason (the cause; empty when it passed the step).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ShieldVerdict {
    pub kind: VerdictKind,
    pub cause: String,
}

impl NodeLogic {
    /// How long (s) the shield has held the robot without a break, at `now`.
    pub fn blocked_for(&self, now: f64) -> Option<f64> {
        self.blocked_since.map(|t| now - t)
    }

    /// How the node makes a command ([`shielded_command::command`]): its drive, period,
    /// limits, tracking law and shield (`safety_margin`, `safety_ttc_s`; None when
    /// `safety_shield` is off).
    pub(super) fn command_params(&self) -> CommandParams {
        let p = &self.params;
        CommandParams {
            drive: match p.drive {
                Drive::Holonomic => SimDrive::Holonomic,
                Drive::Differential => SimDrive::Differential,
            },
            period: self.period(),
            limits: self.limits(),
            tracking: p.tracking(),
            shield: p.safety_shield.then_some(Shield {
                margin: p.safety_margin,
                ttc_s: p.safety_ttc_s,
            }),
        }
    }

    /// Applies the shield ([`Shield::shield_step`]) to the step command and twist of the
    /// robot at `robot_m`: unchanged, scaled down (the step shortened alike), slid along
    /// what blocks it, or held (zero twist, `MODE_STOPPED`, reason `blocked`; a differential
    /// robot still turns in place towards the slid step). Held steps are not learned from
    /// (the robot did not make them). Also says what it did.
    pub(super) fn shield(
        &mut self,
        robot_m: Point,
        yaw: f64,
        obstacles_m: Scene,
        step: &mut StepCommand,
        twist: Twist,
        now: f64,
    ) -> (Twist, ShieldAction) {
        if !self.params.safety_shield {
            self.blocked_since = None;
            self.note_verdict(VerdictKind::Off, "");
            return (twist, ShieldAction::Kept);
        }
        let proposed = Point::new(step.displacement.x, step.displacement.y);
        let current = self.current_velocity(now);
        let room = self.params.free_room();
        let c = shielded_command::command(
            &self.command_params(),
            robot_m,
            yaw,
            proposed,
            current,
            obstacles_m,
            &room,
        );
        let (Some(r), Some(settings)) = (c.shielded, c.settings) else {
            self.note_verdict(VerdictKind::Off, "");
            return (twist, ShieldAction::Kept);
        };
        let margin = settings.margin;
        let cause = |l: Option<Limiter>| cause(l, robot_m, obstacles_m, &room, margin);
        let what = cause(r.first.limiter);
        let said = step.reason.len(); // what the shield adds comes after
        if r.action == StepAction::Held {
            self.hold(robot_m, step, c.velocity.wz, &what, now);
            self.note_verdict(VerdictKind::Held, &step.reason[said..]);
            return (to_twist(c.velocity), ShieldAction::Held);
        }
        self.blocked_since = None;
        if r.slid_taken && c.slid_velocity.is_some() {
            append(&mut step.reason, format!("shield: sliding along {what}"));
        }
        // A robot that follows step targets moves the whole step, not one period of the
        // twist: its segment must keep the margin too (issue 10 §4).
        if let Some(seg) = r.segment.filter(|s| s.fraction < 1.0) {
            let by = cause(seg.limiter);
            append(
                &mut step.reason,
                format!("shield: step shortened to {:.3} of it ({by})", seg.fraction),
            );
        }
        let k = r.verdict.scale;
        if k < 1.0 {
            append(
                &mut step.reason,
                format!(
                    "shield: speed x{k:.3} ({}; time to collision {:.2} s)",
                    cause(r.verdict.limiter.or(r.verdict.collides_with)),
                    r.verdict.time_to_collision
                ),
            );
        }
        if r.action == StepAction::Changed {
            step.displacement = adapters::to_vector(r.step, 1.0);
        }
        if k < 1.0 || step.reason.len() != said {
            step.target = adapters::to_point(
                robot_m + Point::new(step.displacement.x, step.displacement.y),
                1.0,
            );
        }
        let action = match r.action {
            StepAction::Kept => ShieldAction::Kept,
            _ if r.slid_taken => ShieldAction::Slid,
            _ => ShieldAction::Changed,
        };
        let shortened = r.segment.is_some_and(|s| s.fraction < 1.0);
        let kind = match (action, shortened, k < 1.0) {
            (ShieldAction::Slid, _, _) => VerdictKind::Slid,
            (_, true, _) => VerdictKind::Shortened,
            (_, _, true) => VerdictKind::Slowed,
            _ => VerdictKind::Passed,
        };
        self.note_verdict(kind, &step.reason[said..]);
        (to_twist(c.velocity), action)
    }

    /// Keeps the shield's verdict on this step; `notes` is what it added to the reason.
    fn note_verdict(&mut self, kind: VerdictKind, notes: &str) {
        let cause = notes.trim_start_matches("; ").to_string();
        self.shield_verdict = Some(ShieldVerdict { kind, cause });
    }

    /// Holds the robot: zero step, `MODE_STOPPED` (unless stuck), reason `blocked`; a
    /// differential robot turns in place at `turn` (the command says so).
    fn hold(&mut self, robot_m: Point, step: &mut StepCommand, turn: f64, what: &str, now: f64) {
        self.blocked_since.get_or_insert(now);
        self.previous = None;
        step.displacement = Default::default();
        step.target = adapters::to_point(robot_m, 1.0);
        let turning = self.params.drive == Drive::Differential && turn != 0.0;
        let note = format!(
            "blocked: {what}, within safety_margin {} m{}",
            self.params.safety_margin,
            if turning { "; turning in place" } else { "" }
        );
        if step.mode != StepCommand::MODE_STUCK {
            step.mode = StepCommand::MODE_STOPPED;
        }
        append(&mut step.reason, note);
    }
}

/// A command as a `Twist`.
fn to_twist(v: Velocity) -> Twist {
    let mut t = Twist::default();
    (t.linear.x, t.linear.y, t.angular.z) = (v.vx, v.vy, v.wz);
    t
}

/// What limits a step, for its reason: which obstacle or wall and how near the robot at
/// `robot_m` is to it (m). The shield only ever holds, shortens or slows a step for
/// something; the bare margin stands in should a verdict ever come without it.
fn cause(
    limiter: Option<Limiter>,
    robot_m: Point,
    obstacles_m: Scene,
    room: &Room,
    margin: f64,
) -> String {
    let Some(l) = limiter else {
        return format!("safety_margin {margin} m");
    };
    match l.clearance(robot_m, obstacles_m, room) {
        Some(d) => format!("{l} at {d:.3} m"),
        None => l.to_string(),
    }
}

/// Adds `note` to a step's reason.
pub(super) fn append(reason: &mut String, note: String) {
    if reason.is_empty() {
        *reason = note;
    } else {
        reason.push_str("; ");
        reason.push_str(&note);
    }
}
