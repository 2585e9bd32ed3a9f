//! What a Nav2, RViz or Foxglove user sees of the node (issue 23, "visible"):
//!
//! - `local_plan` (nav_msgs/Path): the robot's pose, the step taken, then the steps the
//!   deterministic path-finder would take next from there (`local_plan_steps`), on every
//!   step while someone reads it; Nav2's controllers (DWB) publish theirs under this name;
//! - `received_global_plan` (nav_msgs/Path): the goal or plan followed, once each time one is
//!   accepted (`goal_pose`, `plan` or a FollowPath goal), as Nav2's controllers republish
//!   the path controller_server hands them;
//! - `~/step_markers` (visualization_msgs/MarkerArray): an arrow from the pose to the step's
//!   target and a text, coloured by the shield's verdict (passed, slowed, shortened, slid,
//!   held) with its cause; reflex-nav's own, so under the node's name as `~/scan_markers`;
//! - `/diagnostics` (diagnostic_msgs/DiagnosticArray, absolute as diagnostic_updater's), about
//!   once a second: one status for the node, OK, WARN (a stale input) or ERROR (no pose).
//!
//! The messages are built by the pure functions below; [`Visible`] holds the publishers and
//! the counts (steps per second, shield holds).

use super::logic::{Health, NodeLogic, ShieldVerdict, VerdictKind};
use crate::ros::wire::diagnostic_messages::{DiagnosticArray, DiagnosticStatus, KeyValue};
use crate::ros::wire::endpoints::{EndpointError, Publisher, advertise, reliable};
use crate::ros::wire::messages::{self as m, Path, PoseStamped, StepCommand};
use crate::ros::wire::ros_args::Names;
use crate::ros::wire::tf_scan_messages::{ColorRGBA, Marker, MarkerArray};
use crate::world::geometry::Point;
use ros2_client::Node;
use std::time::Instant;

impl ros2_client::Message for DiagnosticArray {}

/// Seconds between two `/diagnostics` messages (diagnostic_updater's default period).
pub const DIAGNOSTICS_PERIOD_S: f64 = 1.0;

/// The publishers, and what the diagnostics count between two messages.
pub struct Visible {
    local_plan: Publisher<Path>,
    global_plan: Publisher<Path>,
    markers: Publisher<MarkerArray>,
    diagnostics: Publisher<DiagnosticArray>,
    /// The status's name: `<node>: path-finder`.
    name: String,
    /// When the plan last republished was accepted.
    plan_shown: Option<f64>,
    /// The last step's mode and reason.
    last_step: Option<(u8, String)>,
    /// Steps published since `since`.
    steps: u64,
    since: Instant,
    /// Shield holds so far (a hold counted once however long it lasts), and whether the
    /// last step was held.
    holds: u64,
    held: bool,
}

impl Visible {
    /// The four publishers (reliable: RViz's and Foxglove's readers match whatever
    /// reliability they ask for).
    pub fn advertise(node: &mut Node, names: &Names) -> Result<Visible, EndpointError> {
        Ok(Visible {
            local_plan: advertise(node, names, "local_plan", reliable(1))?,
            global_plan: advertise(node, names, "received_global_plan", reliable(1))?,
            markers: advertise(node, names, "~/step_markers", reliable(5))?,
            diagnostics: advertise(node, names, "/diagnostics", reliable(1))?,
            name: format!("{}: path-finder", names.node),
            plan_shown: None,
            last_step: None,
            steps: 0,
            since: Instant::now(),
            holds: 0,
            held: false,
        })
    }

    /// After a tick that published `step`: the local plan (only while `local_plan` has a
    /// reader, as Nav2's DWB: its look-ahead costs 20 steps of the path-finder) and the
    /// step's markers. `node`: the node of the publishers.
    pub fn on_step(&mut self, node: &Node, logic: &NodeLogic, step: &StepCommand) {
        self.steps += 1;
        self.last_step = Some((step.mode, step.reason.clone()));
        let verdict = logic.shield_verdict();
        let held = verdict.is_some_and(|v| v.kind == VerdictKind::Held);
        self.holds += u64::from(held && !self.held);
        self.held = held;
        let Some(pose) = logic.tracking().map(|t| t.position) else {
            return;
        };
        let steps = logic.params().local_plan_steps;
        if steps > 0 && self.local_plan.subscription_count(node) > 0 {
            let points = local_plan_points(logic, pose, step, steps);
            let _ = self.local_plan.publish(path_message(&points, &step.header));
        }
        let _ = self.markers.publish(step_markers(pose, step, verdict));
    }

    /// On every event: `received_global_plan` when a goal or plan was accepted since the
    /// last one shown; `/diagnostics` when the period has passed. `now`: the node's time.
    pub fn after_event(&mut self, logic: &NodeLogic, now: f64) {
        if logic.plan_at() != self.plan_shown
            && let Some(w) = logic.waypoints()
        {
            self.plan_shown = logic.plan_at();
            let header = m::Header {
                stamp: m::Time::from_secs_f64(now),
                frame_id: logic.params().frame_id.clone(),
            };
            let _ = self.global_plan.publish(path_message(w, &header));
        }
        let elapsed = self.since.elapsed().as_secs_f64();
        if elapsed < DIAGNOSTICS_PERIOD_S {
            return;
        }
        let counts = Counts {
            rate_hz: self.steps as f64 / elapsed,
            holds: self.holds,
        };
        let status = status(
            &self.name,
            &logic.health(now),
            self.last_step.as_ref(),
            counts,
        );
        let msg = DiagnosticArray {
            header: m::Header {
                stamp: m::Time::from_secs_f64(now),
                frame_id: String::new(),
            },
            status: vec![status],
        };
        let _ = self.diagnostics.publish(msg);
        (self.steps, self.since) = (0, Instant::now());
    }
}

/// The local plan of a step: the pose, the step's target, then `steps − 1` deterministic
/// steps from there. A step that does not move (held, stopped, goal reached) gives the pose
/// alone.
pub fn local_plan_points(
    logic: &NodeLogic,
    pose: Point,
    step: &StepCommand,
    steps: usize,
) -> Vec<Point> {
    let target = Point::new(step.target.x, step.target.y);
    let moving = matches!(
        step.mode,
        StepCommand::MODE_DETERMINISTIC | StepCommand::MODE_LEARNING | StepCommand::MODE_STUCK
    );
    if !moving || target == pose {
        return vec![pose];
    }
    let mut points = vec![pose, target];
    points.extend(logic.local_plan(target, steps - 1).points);
    points
}

/// A nav_msgs/Path through `points`, each pose facing the next (the last as the one before).
pub fn path_message(points: &[Point], header: &m::Header) -> Path {
    let yaw = |i: usize| {
        let (a, b) = match (points.get(i), points.get(i + 1)) {
            (Some(a), Some(b)) => (a, b),
            _ if i > 0 => (&points[i - 1], &points[i]),
            _ => return 0.0,
        };
        (b.y - a.y).atan2(b.x - a.x)
    };
    let poses = (points.iter().enumerate())
        .map(|(i, p)| {
            let mut ps = PoseStamped {
                header: header.clone(),
                ..Default::default()
            };
            ps.pose.position = crate::ros::wire::adapters::to_point(*p, 1.0);
            ps.pose.orientation = m::Quaternion::from_yaw(yaw(i));
            ps
        })
        .collect();
    Path {
        header: header.clone(),
        poses,
    }
}

/// The colour of a verdict: green passed, yellow slowed, orange shortened, blue slid, red
/// held; grey with the shield off or no step decided (a stop for the inputs' sake).
pub fn verdict_colour(kind: Option<VerdictKind>) -> ColorRGBA {
    let (r, g, b) = match kind {
        Some(VerdictKind::Passed) => (0.1, 0.8, 0.1),
        Some(VerdictKind::Slowed) => (0.9, 0.8, 0.1),
        Some(VerdictKind::Shortened) => (1.0, 0.5, 0.0),
        Some(VerdictKind::Slid) => (0.2, 0.5, 1.0),
        Some(VerdictKind::Held) => (0.9, 0.1, 0.1),
        Some(VerdictKind::Off) | None => (0.6, 0.6, 0.6),
    };
    ColorRGBA { r, g, b, a: 1.0 }
}

/// What the text marker says: the verdict and its cause, or the step's reason when no step
/// was decided.
pub fn verdict_text(step: &StepCommand, verdict: Option<&ShieldVerdict>) -> String {
    match verdict {
        Some(v) if v.cause.is_empty() => format!("shield: {}", v.kind.name()),
        Some(v) => format!("shield: {} ({})", v.kind.name(), v.cause),
        None => step.reason.clone(),
    }
}

/// `~/step_markers`: ns `step`, id 0 an arrow from `pose` to the step's target (deleted
/// when the step does not move), id 1 the verdict's text above the pose.
pub fn step_markers(
    pose: Point,
    step: &StepCommand,
    verdict: Option<&ShieldVerdict>,
) -> MarkerArray {
    let colour = verdict_colour(verdict.map(|v| v.kind));
    let base = Marker {
        header: step.header.clone(),
        ns: "step".into(),
        color: colour,
        ..Default::default()
    };
    let target =
        crate::ros::wire::adapters::to_point(Point::new(step.target.x, step.target.y), 1.0);
    let from = crate::ros::wire::adapters::to_point(pose, 1.0);
    let moves = (target.x, target.y) != (from.x, from.y);
    let mut arrow = Marker {
        id: 0,
        type_: Marker::ARROW,
        action: if moves { Marker::ADD } else { Marker::DELETE },
        points: vec![from, target],
        ..base.clone()
    };
    arrow.pose.orientation.w = 1.0;
    (arrow.scale.x, arrow.scale.y, arrow.scale.z) = (0.03, 0.08, 0.1);
    let mut text = Marker {
        id: 1,
        type_: Marker::TEXT_VIEW_FACING,
        action: Marker::ADD,
        text: verdict_text(step, verdict),
        ..base
    };
    text.pose.position = from;
    text.pose.position.z = 0.5;
    text.pose.orientation.w = 1.0;
    text.scale.z = 0.15;
    MarkerArray {
        markers: vec![arrow, text],
    }
}

/// What the diagnostics counted over the last period.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Counts {
    /// Steps published per second.
    pub rate_hz: f64,
    /// Shield holds so far.
    pub holds: u64,
}

/// The name of a step mode.
pub fn mode_name(mode: u8) -> &'static str {
    match mode {
        StepCommand::MODE_DETERMINISTIC => "deterministic",
        StepCommand::MODE_LEARNING => "learning",
        StepCommand::MODE_STOPPED => "stopped",
        StepCommand::MODE_GOAL_REACHED => "goal reached",
        StepCommand::MODE_STUCK => "stuck",
        _ => "unknown",
    }
}

/// The node's DiagnosticStatus: ERROR without a usable pose, WARN with stale or missing
/// obstacles, else OK; the message says why, the values give the inputs' ages (s), the
/// step rate, the shield's holds, learning and the stuck and escape state.
pub fn status(
    name: &str,
    h: &Health,
    last_step: Option<&(u8, String)>,
    counts: Counts,
) -> DiagnosticStatus {
    let mode = last_step.map_or("idle (no step yet)", |(m, _)| mode_name(*m));
    let (level, message) = match (&h.pose_problem, &h.obstacles_problem) {
        (Some(p), _) => (DiagnosticStatus::ERROR, p.clone()),
        (None, Some(o)) => (DiagnosticStatus::WARN, o.clone()),
        (None, None) => (DiagnosticStatus::OK, mode.to_string()),
    };
    let age = |a: Option<f64>| a.map_or("never".into(), |a| format!("{a:.3}"));
    let on = |b: bool| if b { "on" } else { "off" };
    let stuck = last_step.is_some_and(|(m, _)| *m == StepCommand::MODE_STUCK);
    let mut values = vec![
        ("mode", mode.to_string()),
        ("pose age (s)", age(h.pose_age)),
        ("goal age (s)", age(h.goal_age)),
        ("obstacles age (s)", age(h.obstacles_age)),
        ("step rate (Hz)", format!("{:.1}", counts.rate_hz)),
        ("shield holds", counts.holds.to_string()),
        ("learning", on(h.learning).into()),
        ("learning episodes", h.episodes.to_string()),
        ("stuck", on(stuck).into()),
        ("escape", on(h.escaping).into()),
        (
            "last reason",
            last_step.map_or(String::new(), |(_, r)| r.clone()),
        ),
    ];
    if h.tf_age.is_some() {
        values.insert(2, ("tf age (s)", age(h.tf_age)));
    }
    DiagnosticStatus {
        level,
        name: name.into(),
        message,
        hardware_id: String::new(),
        values: (values.into_iter())
            .map(|(k, v)| KeyValue {
                key: k.into(),
                value: v,
            })
            .collect(),
    }
}
