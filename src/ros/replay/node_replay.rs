//! Offline replay (`reflex-nav replay BAG --out DIR`): the recorded goal, pose, odometry,
//! obstacle and plan messages go through [`NodeLogic`] in log-time order at full speed,
//! without DDS. Time is the recorded log time, so a replay is deterministic. The output bag
//! holds the inputs, the new `step`/`cmd_vel`/learning events, and the recorded outputs
//! under `/recorded/...`; the report says how the run went and how far the new step
//! commands are from the recorded ones.

use crate::bag::{
    BagDirWriter, BagMessage, BagReader, BagWriterOptions, QosProfile, ReadTopic, TopicSpec,
};
pub use crate::ros::node::bag_log::secs;
use crate::ros::node::bag_log::{LOG_TIMES_KEY, PROCESSING_TIMES, cdr_bytes, from_cdr_bytes};
use crate::ros::node::follow_path::FollowPath;
use crate::ros::node::logic::{NodeLogic, Output, SHUTDOWN_REASON};
use crate::ros::node::params::{NodeParams, ParamValue};
use crate::ros::node::tf_scan::TfScanInputs;
use crate::ros::wire::action_messages::{CancelGoalRequest, SendGoalRequest};
use crate::ros::wire::messages::{
    CircleObstacleArray, FollowPathCancelGoal, FollowPathSendGoal, LearningEvent, Odometry,
    Path as PathMsg, PoseStamped, RosMessage, StepCommand, Time, Twist, TwistStamped,
};
use crate::ros::wire::schema::ros2msg_schema;
use crate::ros::wire::tf_scan_messages::{LaserScan, OccupancyGrid, TFMessage};
use crate::world::geometry::{Circle, Point, Room};
use crate::world::scene::step_clearance;
use serde::Serialize;
use std::collections::{BTreeMap, HashMap};
use std::path::Path;

/// What a recorded topic is to the node, from its last name component and type.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Role {
    Goal,
    Pose,
    Odom,
    Obstacles,
    Plan,
    /// `/tf`, `/tf_static`, `scan`, `costmap` (`pose_source: tf`, `obstacle_source` with
    /// scan or costmap).
    Tf,
    TfStatic,
    Scan,
    Costmap,
    Step,
    CmdVel,
    LearningEvents,
    /// The FollowPath goals and cancel requests the node took (its log of the action).
    FollowPathGoal,
    FollowPathCancel,
    /// nav2_msgs/SpeedLimit.
    SpeedLimit,
}

impl Role {
    /// The role of `topic` with type `type_name`, if the node reads or writes it.
    pub fn of(topic: &str, type_name: &str) -> Option<Role> {
        let last = topic.rsplit('/').next().unwrap_or(topic);
        let t = type_name.replace("/msg/", "/");
        Some(match (last, t.as_str()) {
            ("goal_pose", "geometry_msgs/PoseStamped") => Role::Goal,
            ("pose", "geometry_msgs/PoseStamped") => Role::Pose,
            ("odom", "nav_msgs/Odometry") => Role::Odom,
            ("obstacles", "reflex_nav_msgs/CircleObstacleArray") => Role::Obstacles,
            ("plan", "nav_msgs/Path") => Role::Plan,
            ("tf", "tf2_msgs/TFMessage") => Role::Tf,
            ("tf_static", "tf2_msgs/TFMessage") => Role::TfStatic,
            ("scan", "sensor_msgs/LaserScan") => Role::Scan,
            ("costmap" | "map", "nav_msgs/OccupancyGrid") => Role::Costmap,
            ("step", "reflex_nav_msgs/StepCommand") => Role::Step,
            ("cmd_vel", "geometry_msgs/Twist" | "geometry_msgs/TwistStamped") => Role::CmdVel,
            ("learning_events", "reflex_nav_msgs/LearningEvent") => Role::LearningEvents,
            ("follow_path_goal", "reflex_nav_msgs/FollowPathSendGoal") => Role::FollowPathGoal,
            ("follow_path_cancel", "reflex_nav_msgs/FollowPathCancelGoal") => {
                Role::FollowPathCancel
            }
            ("speed_limit", "nav2_msgs/SpeedLimit") => Role::SpeedLimit,
            _ => return None,
        })
    }

    pub fn is_input(self) -> bool {
        matches!(
            self,
            Role::Goal
                | Role::Pose
                | Role::Odom
                | Role::Obstacles
                | Role::Plan
                | Role::Tf
                | Role::TfStatic
                | Role::Scan
                | Role::Costmap
                | Role::FollowPathGoal
                | Role::FollowPathCancel
                | Role::SpeedLimit
        )
    }
}

/// The node's control loop without DDS: inputs at given times (ns since the epoch), the
/// watchdog emulated at `control_rate_hz` from the first input on (as `ros::node::dds_task` ticks on
/// its timer), a tick after every pose. Shared by the simulated recordings and the replay,
/// so both step the logic at the same instants; times are integers so that a recording's
/// clock and its log times are the same numbers.
pub struct NodeDriver {
    pub logic: NodeLogic,
    period_ns: u64,
    next_watchdog: Option<u64>,
    /// The ticks are given ([`NodeDriver::tick_as_recorded`]): no watchdog, no tick after a
    /// pose.
    recorded_ticks: bool,
    /// The TF buffer and the waiting scan, fed as the live node feeds them.
    tf_scan: TfScanInputs,
    /// The FollowPath action's goals as the live node ran them (no replies to send).
    follow: FollowPath<()>,
}

impl NodeDriver {
    pub fn new(logic: NodeLogic) -> NodeDriver {
        let period_ns = (1e9 / logic.params().control_rate_hz).round().max(1.0) as u64;
        NodeDriver {
            logic,
            period_ns,
            next_watchdog: None,
            recorded_ticks: false,
            tf_scan: TfScanInputs::default(),
            follow: FollowPath::default(),
        }
    }

    /// A driver that ticks where a node log says the node ticked (its log times are the
    /// node's processing times, [`PROCESSING_TIMES`]).
    pub fn with_recorded_ticks(logic: NodeLogic) -> NodeDriver {
        NodeDriver {
            recorded_ticks: true,
            ..NodeDriver::new(logic)
        }
    }

    /// The tick behind a recorded step at `t_ns`: the node's shutdown message, or a tick
    /// of the logic.
    pub fn tick_as_recorded(&mut self, recorded: &StepCommand, t_ns: u64) -> Option<Output> {
        if recorded.mode == StepCommand::MODE_STOPPED && recorded.reason == SHUTDOWN_REASON {
            Some(self.logic.shutdown_output(secs(t_ns)))
        } else {
            self.tick(t_ns)
        }
    }

    /// Watchdog ticks due before `t_ns`.
    pub fn advance(&mut self, t_ns: u64) -> Vec<(u64, Output)> {
        let mut out = Vec::new();
        if self.recorded_ticks {
            return out;
        }
        let mut next = *self.next_watchdog.get_or_insert(t_ns + self.period_ns);
        while next < t_ns {
            let at = next;
            next += self.period_ns;
            if let Some(o) = self.tick(at) {
                out.push((at, o));
            }
        }
        self.next_watchdog = Some(next);
        out
    }

    /// A tick of the logic, after the live node's check of the TF pose and before its
    /// FollowPath goal's check (which may end the goal and halt the logic), as the live node.
    fn tick(&mut self, t_ns: u64) -> Option<Output> {
        self.tf_scan.check_pose(&mut self.logic, secs(t_ns));
        let out = self.logic.tick(secs(t_ns));
        let _ = self
            .follow
            .on_tick(out.as_ref(), secs(t_ns), &mut self.logic);
        out
    }

    /// A logged FollowPath request, taken as the live node took it; whether it decoded.
    fn follow_path_input(&mut self, role: Role, data: &[u8], t: f64) -> bool {
        let l = &mut self.logic;
        if role == Role::FollowPathGoal {
            let Ok(m) = from_cdr_bytes::<FollowPathSendGoal>(data) else {
                return false;
            };
            let _ = self.follow.send_goal(&SendGoalRequest::from(m), t, l);
        } else {
            let Ok(m) = from_cdr_bytes::<FollowPathCancelGoal>(data) else {
                return false;
            };
            let _ = self.follow.cancel(&CancelGoalRequest::from(m), l);
        }
        true
    }

    /// `/tf`, `/tf_static`, `scan` or `costmap`, as `tf_scan_task` hands them to the logic;
    /// whether a pose came (None: undecodable).
    fn tf_scan_input(&mut self, role: Role, data: &[u8], t: f64) -> Option<bool> {
        let l = &mut self.logic;
        Some(match role {
            Role::Tf | Role::TfStatic => {
                let m = from_cdr_bytes::<TFMessage>(data).ok()?;
                self.tf_scan.feed_tf(&m, role == Role::TfStatic, l, t).pose
            }
            Role::Costmap => {
                let m = from_cdr_bytes::<OccupancyGrid>(data).ok()?;
                self.tf_scan.feed_costmap(&m, l, t).pose
            }
            _ => {
                let m = from_cdr_bytes::<LaserScan>(data).ok()?;
                self.tf_scan.feed_scan(m, l, t).pose
            }
        })
    }

    /// One input message of `role` (CDR bytes) at `t_ns`; returns whether it was accepted
    /// (a rejection is counted by the logic) and the output it causes.
    pub fn input(&mut self, role: Role, data: &[u8], t_ns: u64) -> (bool, Option<Output>) {
        fn dec<M: RosMessage>(d: &[u8]) -> Result<M, String> {
            from_cdr_bytes::<M>(d)
        }
        let t = secs(t_ns);
        if matches!(role, Role::Tf | Role::TfStatic | Role::Scan | Role::Costmap) {
            let pose = self.tf_scan_input(role, data, t);
            let tick = pose == Some(true) && !self.recorded_ticks;
            return (pose.is_some(), if tick { self.tick(t_ns) } else { None });
        }
        if matches!(role, Role::FollowPathGoal | Role::FollowPathCancel) {
            return (self.follow_path_input(role, data, t), None);
        }
        let l = &mut self.logic;
        let (name, r): (&'static str, Result<Result<(), _>, String>) = match role {
            Role::Goal => (
                "goal_pose",
                dec::<PoseStamped>(data).map(|m| l.on_goal(&m, t)),
            ),
            Role::Pose => ("pose", dec::<PoseStamped>(data).map(|m| l.on_pose(&m, t))),
            Role::Odom => ("odom", dec::<Odometry>(data).map(|m| l.on_odom(&m, t))),
            Role::Obstacles => (
                "obstacles",
                dec::<CircleObstacleArray>(data).map(|m| l.on_obstacles(&m, t)),
            ),
            Role::Plan => ("plan", dec::<PathMsg>(data).map(|m| l.on_plan(&m, t))),
            Role::SpeedLimit => (
                "speed_limit",
                dec::<crate::ros::wire::messages::SpeedLimit>(data)
                    .map(|m| l.on_speed_limit(&m, t)),
            ),
            _ => return (false, None),
        };
        let accepted = match r {
            Ok(Ok(())) => true,
            Ok(Err(_)) => false,
            Err(e) => {
                l.on_unreadable(name, e, t);
                false
            }
        };
        // As the live node: with pose_source tf, odom gives only the measured twist.
        let tick = accepted
            && !self.recorded_ticks
            && matches!(role, Role::Pose | Role::Odom)
            && l.pose_from_topics();
        (accepted, if tick { self.tick(t_ns) } else { None })
    }
}

/// Why a replay could not run at all (a damaged bag is not one: its readable part is
/// replayed and the report says so).
#[derive(Debug, thiserror::Error)]
pub enum ReplayError {
    #[error(transparent)]
    Open(#[from] crate::bag::OpenError),
    #[error("{0}: the bag has no goal_pose or plan message, nothing to replay")]
    NoGoal(String),
    #[error("output bag: {0}")]
    Create(#[from] crate::bag::BagCreateError),
    #[error("output bag: {0}")]
    Topic(#[from] crate::bag::AddTopicError),
    #[error("output bag: {0}")]
    Write(#[from] crate::bag::BagWriteError),
    #[error("schema: {0}")]
    Schema(#[from] crate::ros::wire::schema::SchemaError),
    #[error("recorded parameter {name} = {value}: {reason}")]
    Param {
        name: String,
        value: String,
        reason: String,
    },
}

/// How far the new step commands are from the recorded ones. Steps are paired by their
/// header stamp (the pose they answer) and order among equal stamps.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct Divergence {
    pub recorded: usize,
    pub new: usize,
    pub paired: usize,
    /// Pairs whose CDR bytes are equal.
    pub identical: usize,
    /// max and mean |Δtarget| over the pairs (m).
    pub max_target_delta_m: f64,
    pub mean_target_delta_m: f64,
    /// Pairs with a different mode.
    pub mode_changes: usize,
}

/// The replay's report (`--json` prints it).
#[derive(Debug, Clone, Default, Serialize)]
pub struct ReplayReport {
    pub bag: String,
    pub out: String,
    /// goal reached, collision, stuck, stopped, or ended before the goal.
    pub outcome: String,
    /// The bag was damaged: only what precedes the damage was replayed.
    pub partial: bool,
    pub damage: Vec<String>,
    pub messages_read: usize,
    pub inputs: usize,
    pub inputs_rejected: usize,
    /// Topics the node neither reads nor writes, copied to the output bag as they are.
    pub other_topics: Vec<String>,
    /// Over the recorded poses (m).
    pub path_length_m: f64,
    pub min_clearance_m: f64,
    pub collisions: usize,
    pub final_distance_to_goal_m: f64,
    pub steps: Divergence,
    pub learning_events_recorded: usize,
    pub learning_events_new: usize,
    pub learning_events_identical: usize,
    /// Where the logic ticked: at the recorded steps (the node's processing times in its
    /// own log, else the log times of the steps) or, in a bag without the node's steps,
    /// emulated (after each pose and on a watchdog at control_rate_hz).
    pub ticks: String,
    /// Reasons to doubt the comparison (missing parameters, a step rate the replay's
    /// control_rate_hz cannot follow), each with how to fix it; also printed on stderr.
    pub warnings: Vec<String>,
}

/// The node's parameters as recorded in `custom_data` (`reflex_nav.<name>`), over `base`.
/// `log_path` is not restored (the replay writes its own bag). A bag without
/// `safety_shield` is from before the shield and replays without it.
pub fn recorded_params(
    custom: &BTreeMap<String, String>,
    mut base: NodeParams,
) -> Result<NodeParams, ReplayError> {
    for (k, v) in custom {
        let Some(name) = k.strip_prefix("reflex_nav.") else {
            continue;
        };
        if crate::ros::node::params::spec(name).is_none() || name == "log_path" {
            continue;
        }
        let err = |reason: String| ReplayError::Param {
            name: name.into(),
            value: v.clone(),
            reason,
        };
        let value = ParamValue::from_arg(v).map_err(err)?;
        base.set(name, &value, false)
            .map_err(|e| err(e.to_string()))?;
    }
    base.log_path = None;
    // A bag recorded before the safety shield existed (issue 10 §4) ran without it.
    if !custom.contains_key("reflex_nav.safety_shield") {
        base.safety_shield = false;
    }
    Ok(base)
}

fn spec_for<M: RosMessage>(topic: &str, qos: QosProfile) -> Result<TopicSpec, ReplayError> {
    Ok(TopicSpec {
        topic: topic.into(),
        type_name: M::type_name(),
        schema_text: ros2msg_schema(&M::type_name())?,
        offered_qos: vec![qos],
    })
}

/// Clearance of the robot moving `from` → `to` (m) from obstacles and walls; `None` is a
/// collision.
fn clearance(from: Point, to: Point, obstacles: &[Circle], room: &Room) -> Option<f64> {
    step_clearance(from, to, obstacles, room)
}

/// How many of the latest poses a step received late is looked up among.
const LATE_STEP_WINDOW: usize = 64;

/// The header stamp of a pose or odom input (the stamp the step answering it carries).
fn pose_stamp(m: &BagMessage, role: Option<Role>) -> Option<Time> {
    match role? {
        Role::Pose => from_cdr_bytes::<PoseStamped>(&m.data)
            .ok()
            .map(|p| p.header.stamp),
        Role::Odom => from_cdr_bytes::<Odometry>(&m.data)
            .ok()
            .map(|o| o.header.stamp),
        _ => None,
    }
}

/// The order in which the node handled a bag's messages when their log times are receipt
/// times (a simulator's recording), as (index, time) pairs. The node answers a pose before
/// it handles the next one, so a step (stamped with the pose it answers) received after the
/// next pose was logged goes just before that pose, at its time less 1 ns (not before the
/// message ahead of it). Everything else keeps its log order and time.
fn causal_order(msgs: &[BagMessage], roles: &[Option<Role>]) -> Vec<(usize, u64)> {
    let mut order: Vec<(usize, u64)> = Vec::with_capacity(msgs.len());
    // (position in `order`, stamp) of the poses so far.
    let mut poses: Vec<(usize, Time)> = Vec::new();
    for (i, m) in msgs.iter().enumerate() {
        let answered = (roles[i] == Some(Role::Step))
            .then(|| from_cdr_bytes::<StepCommand>(&m.data).ok())
            .flatten()
            .map(|s| s.header.stamp);
        let from = poses.len().saturating_sub(LATE_STEP_WINDOW);
        let late = answered.and_then(|st| {
            let k = from + poses[from..].iter().rposition(|(_, ps)| *ps == st)?;
            (k + 1 < poses.len()).then_some(k + 1)
        });
        if let Some(next) = late {
            let at = poses[next].0;
            let floor = at.checked_sub(1).map_or(0, |p| order[p].1);
            order.insert(at, (i, order[at].1.saturating_sub(1).max(floor)));
            poses[next..].iter_mut().for_each(|p| p.0 += 1);
            continue;
        }
        if let Some(st) = pose_stamp(m, roles[i]) {
            poses.push((order.len(), st));
        }
        order.push((i, m.log_time));
    }
    order
}

/// Replays `bag` through a node with `params` and `model`, writing the output bag `out`.
pub fn replay(
    bag: &Path,
    out: &Path,
    params: NodeParams,
    model: crate::training::model::Model,
) -> Result<ReplayReport, ReplayError> {
    let reader = BagReader::open(bag)?;
    let custom = reader
        .metadata()
        .and_then(|m| m.custom_data.clone())
        .unwrap_or_default();
    let processing_times = custom.get(LOG_TIMES_KEY).map(String::as_str) == Some(PROCESSING_TIMES);
    let mut read = reader.read_all();
    read.sort_by_log_time();
    let mut report = ReplayReport {
        bag: bag.display().to_string(),
        out: out.display().to_string(),
        partial: read.is_partial(),
        damage: read.damage.iter().map(|d| d.to_string()).collect(),
        messages_read: read.messages.len(),
        min_clearance_m: f64::INFINITY,
        ..Default::default()
    };
    let roles: Vec<Option<Role>> = read
        .messages
        .iter()
        .map(|m| Role::of(&m.topic.topic, &m.topic.type_name))
        .collect();
    if !roles
        .iter()
        .any(|r| matches!(r, Some(Role::Goal | Role::Plan | Role::FollowPathGoal)))
    {
        return Err(ReplayError::NoGoal(bag.display().to_string()));
    }
    let mut w = BagDirWriter::create(out, BagWriterOptions::default())?;
    w.set_custom_data("reflex_nav.replay_of", &bag.display().to_string());
    let copied = copy_topics(&read.topics, &mut w, &mut report)?;
    let mut outputs = NewOutputs::add(&read.topics, &params, &mut w)?;
    // The node's own steps are in the bag: tick where it ticked.
    let recorded_ticks = roles.contains(&Some(Role::Step));
    report.ticks = match (recorded_ticks, processing_times) {
        (true, true) => "recorded: the node's processing times",
        (true, false) => "recorded: the log times of the recorded steps",
        (false, _) => "emulated: after each pose and at control_rate_hz",
    }
    .into();
    let mut run = RunTrace::new(&params);
    let rate_hz = params.control_rate_hz;
    let logic = NodeLogic::new(params, model);
    let mut driver = if recorded_ticks {
        NodeDriver::with_recorded_ticks(logic)
    } else {
        NodeDriver::new(logic)
    };
    let mut recorded = RecordedOutputs::default();
    let order = if recorded_ticks && !processing_times {
        causal_order(&read.messages, &roles)
    } else {
        read.messages
            .iter()
            .map(|m| m.log_time)
            .enumerate()
            .collect()
    };
    for (k, t) in order {
        let (m, role) = (&read.messages[k], roles[k]);
        if let Some(&i) = copied.get(&(m.topic.topic.clone(), m.topic.type_name.clone())) {
            w.write(i, m.log_time, m.publish_time, &m.data)?;
        }
        let Some(role) = role else { continue };
        match role {
            Role::Step => {
                let Ok(s) = from_cdr_bytes::<StepCommand>(&m.data) else {
                    continue;
                };
                if recorded_ticks && let Some(o) = driver.tick_as_recorded(&s, t) {
                    outputs.judge(&o);
                    outputs.emit(&mut w, t, o)?;
                }
                recorded.step_times.push((t, s.mode));
                recorded.steps.push((s, m.data.clone()));
            }
            Role::LearningEvents => recorded.events.push(m.data.clone()),
            Role::CmdVel => {}
            _ => {
                for (at, o) in driver.advance(t) {
                    outputs.emit(&mut w, at, o)?;
                }
                report.inputs += 1;
                let (accepted, out) = driver.input(role, &m.data, t);
                if !accepted {
                    report.inputs_rejected += 1;
                    continue;
                }
                run.observe(role, &m.data, &mut report);
                if let Some(o) = out {
                    outputs.judge(&o);
                    outputs.emit(&mut w, t, o)?;
                }
            }
        }
    }
    w.close()?;
    run.finish(&mut report, outputs.flags);
    report.steps = divergence(&recorded.steps, &outputs.steps);
    report.warnings = rate_warnings(&custom, &recorded.step_times, rate_hz);
    report.learning_events_recorded = recorded.events.len();
    report.learning_events_new = outputs.events.len();
    report.learning_events_identical = recorded
        .events
        .iter()
        .zip(&outputs.events)
        .filter(|(a, b)| a == b)
        .count();
    Ok(report)
}

/// Adds every recorded topic to the output bag (inputs and other topics as recorded, the
/// node's recorded outputs under `/recorded`); returns the output index of each
/// (topic, type) and lists the topics the node neither reads nor writes in `report`.
fn copy_topics(
    topics: &[std::sync::Arc<ReadTopic>],
    w: &mut BagDirWriter,
    report: &mut ReplayReport,
) -> Result<HashMap<(String, String), usize>, ReplayError> {
    let mut index = HashMap::new();
    for t in topics {
        let role = Role::of(&t.topic, &t.type_name);
        let topic = match role {
            Some(r) if !r.is_input() => format!("/recorded{}", t.topic),
            _ => t.topic.clone(),
        };
        if role.is_none() {
            report.other_topics.push(t.topic.clone());
        }
        if index.contains_key(&(t.topic.clone(), t.type_name.clone())) {
            continue;
        }
        let i = w.add_topic(TopicSpec {
            topic,
            type_name: t.type_name.clone(),
            schema_text: t.schema_text.clone(),
            offered_qos: t.offered_qos.clone(),
        })?;
        index.insert((t.topic.clone(), t.type_name.clone()), i);
    }
    Ok(index)
}

/// What the recorded node published: its steps (with their log times and modes) and its
/// learning events, as CDR.
#[derive(Default)]
struct RecordedOutputs {
    step_times: Vec<(u64, u8)>,
    steps: Vec<(StepCommand, Vec<u8>)>,
    events: Vec<Vec<u8>>,
}

/// The replayed node's outputs: their topics in the output bag, and what was written.
struct NewOutputs {
    step_i: usize,
    cmd_i: usize,
    ev_i: usize,
    /// `cmd_vel_stamped`, and the frame of a stamped `cmd_vel`.
    stamped: bool,
    base_frame: String,
    steps: Vec<(StepCommand, Vec<u8>)>,
    events: Vec<Vec<u8>>,
    /// Goal reached so far, stuck last, stopped last ([`outcome_of`]).
    flags: (bool, bool, bool),
}

impl NewOutputs {
    /// The output topics, named as recorded if the bag has them, else the node's defaults.
    fn add(
        topics: &[std::sync::Arc<ReadTopic>],
        params: &NodeParams,
        w: &mut BagDirWriter,
    ) -> Result<NewOutputs, ReplayError> {
        let mut name_of = HashMap::new();
        for t in topics {
            if let Some(r) = Role::of(&t.topic, &t.type_name) {
                name_of.entry(r).or_insert_with(|| t.topic.clone());
            }
        }
        let name = |r: Role, default: &str| name_of.get(&r).cloned().unwrap_or(default.into());
        let qos = QosProfile::reliable(10);
        let step_i = w.add_topic(spec_for::<StepCommand>(&name(Role::Step, "/step"), qos)?)?;
        let cmd_topic = name(Role::CmdVel, "/cmd_vel");
        let cmd_spec = if params.cmd_vel_stamped {
            spec_for::<TwistStamped>(&cmd_topic, qos)?
        } else {
            spec_for::<Twist>(&cmd_topic, qos)?
        };
        let cmd_i = w.add_topic(cmd_spec)?;
        let ev_topic = name(Role::LearningEvents, "/reflex_nav/learning_events");
        let ev_i = w.add_topic(spec_for::<LearningEvent>(&ev_topic, qos)?)?;
        Ok(NewOutputs {
            step_i,
            cmd_i,
            ev_i,
            stamped: params.cmd_vel_stamped,
            base_frame: params.base_frame_id.clone(),
            steps: Vec::new(),
            events: Vec::new(),
            flags: (false, false, false),
        })
    }

    /// The outcome's flags after `o`, a step that answers an input (not a watchdog tick).
    fn judge(&mut self, o: &Output) {
        self.flags = outcome_of(self.flags, &o.step);
    }

    /// Writes one output of the logic at `tn` (cmd_vel, step, learning event) and keeps it.
    fn emit(&mut self, w: &mut BagDirWriter, tn: u64, o: Output) -> Result<(), ReplayError> {
        let cmd = if self.stamped {
            cdr_bytes(&TwistStamped {
                header: crate::ros::wire::messages::Header {
                    stamp: o.step.header.stamp,
                    frame_id: self.base_frame.clone(),
                },
                twist: o.twist,
            })
        } else {
            cdr_bytes(&o.twist)
        };
        if let Ok(b) = cmd {
            w.write(self.cmd_i, tn, tn, &b)?;
        }
        if let Ok(b) = cdr_bytes(&o.step) {
            w.write(self.step_i, tn, tn, &b)?;
            self.steps.push((o.step, b));
        }
        if let Some(ev) = &o.learning
            && let Ok(b) = cdr_bytes(ev)
        {
            w.write(self.ev_i, tn, tn, &b)?;
            self.events.push(b);
        }
        Ok(())
    }
}

/// The run as the accepted recorded inputs show it (metres, the node's frame): the goal,
/// the obstacles, the poses' path and clearance.
struct RunTrace {
    frame: String,
    room: Room,
    last_pose: Option<Point>,
    obstacles: Vec<Circle>,
    goal: Option<Point>,
}

impl RunTrace {
    fn new(params: &NodeParams) -> RunTrace {
        RunTrace {
            frame: params.frame_id.clone(),
            room: params.free_room(),
            last_pose: None,
            obstacles: Vec::new(),
            goal: None,
        }
    }

    /// One accepted input of `role`; a pose adds to the path and the clearance in `report`.
    fn observe(&mut self, role: Role, data: &[u8], report: &mut ReplayReport) {
        match role {
            Role::Goal => {
                if let Ok(g) = from_cdr_bytes::<PoseStamped>(data) {
                    self.goal = Some(Point::new(g.pose.position.x, g.pose.position.y));
                }
            }
            Role::Plan => {
                if let Ok(p) = from_cdr_bytes::<PathMsg>(data)
                    && let Some(g) = p.poses.last()
                {
                    self.goal = Some(Point::new(g.pose.position.x, g.pose.position.y));
                }
            }
            Role::FollowPathGoal => {
                if let Ok(p) = from_cdr_bytes::<FollowPathSendGoal>(data)
                    && let Some(g) = p.path.poses.last()
                {
                    self.goal = Some(Point::new(g.pose.position.x, g.pose.position.y));
                }
            }
            Role::Obstacles => {
                if let Ok(o) = from_cdr_bytes::<CircleObstacleArray>(data) {
                    self.obstacles = crate::ros::wire::adapters::obstacles(&o, &self.frame, 1.0)
                        .unwrap_or_default();
                }
            }
            Role::Pose | Role::Odom => {
                let p = if role == Role::Pose {
                    from_cdr_bytes::<PoseStamped>(data).map(|p| p.pose.position)
                } else {
                    from_cdr_bytes::<Odometry>(data).map(|o| o.pose.pose.position)
                };
                if let Ok(p) = p {
                    self.pose(Point::new(p.x, p.y), report);
                }
            }
            _ => {}
        }
    }

    fn pose(&mut self, p: Point, report: &mut ReplayReport) {
        let from = self.last_pose.unwrap_or(p);
        report.path_length_m += (p - from).norm();
        match clearance(from, p, &self.obstacles, &self.room) {
            Some(c) => report.min_clearance_m = report.min_clearance_m.min(c),
            None => {
                report.collisions += 1;
                report.min_clearance_m = 0.0;
            }
        }
        self.last_pose = Some(p);
    }

    /// The final distance to the goal and the outcome, from the new steps' `flags`.
    fn finish(&self, report: &mut ReplayReport, flags: (bool, bool, bool)) {
        report.final_distance_to_goal_m = match (self.last_pose, self.goal) {
            (Some(p), Some(g)) => (g - p).norm(),
            _ => f64::NAN,
        };
        report.outcome = if flags.0 {
            "goal reached"
        } else if report.collisions > 0 {
            "collision"
        } else if flags.1 {
            "stuck"
        } else if flags.2 {
            "stopped"
        } else {
            "ended before the goal"
        }
        .into();
    }
}

/// The run's flags (goal reached so far, stuck last, stopped last) after a new step.
fn outcome_of(f: (bool, bool, bool), step: &StepCommand) -> (bool, bool, bool) {
    (
        f.0 || step.mode == StepCommand::MODE_GOAL_REACHED,
        step.mode == StepCommand::MODE_STUCK,
        step.mode == StepCommand::MODE_STOPPED,
    )
}

/// Why the replay's parameters may not match the bag: it records none of the node's
/// parameters, or its moving steps (modes deterministic, learning, stuck) come faster than
/// a node at `rate_hz` takes poses (one per 0.9 control periods, `NodeLogic::tick`), so
/// the replay would drop poses the recorded node answered.
pub fn rate_warnings(
    custom: &BTreeMap<String, String>,
    recorded_steps: &[(u64, u8)],
    rate_hz: f64,
) -> Vec<String> {
    let mut out = Vec::new();
    if !custom.contains_key("reflex_nav.control_rate_hz") {
        out.push(
            "the bag records none of the node's parameters (no reflex_nav.* in metadata.yaml's \
             custom_data): the replay runs the node with its defaults and -p; give the \
             recorded node's parameters with -p NAME:=VALUE"
                .into(),
        );
    }
    let moving = |m: u8| {
        matches!(
            m,
            StepCommand::MODE_DETERMINISTIC | StepCommand::MODE_LEARNING | StepCommand::MODE_STUCK
        )
    };
    let times: Vec<u64> = recorded_steps
        .iter()
        .filter(|(_, m)| moving(*m))
        .map(|(t, _)| *t)
        .collect();
    let mut gaps: Vec<u64> = times
        .windows(2)
        .map(|w| w[1].saturating_sub(w[0]))
        .collect();
    gaps.sort_unstable();
    if let Some(&median) = gaps.get(gaps.len() / 2) {
        let gate_ns = 0.9e9 / rate_hz;
        if (median as f64) < gate_ns && median > 0 {
            let hz = 1e9 / median as f64;
            out.push(format!(
                "the bag's steps come every {:.1} ms (median of {} intervals, {hz:.1} Hz), but \
                 the replay runs the node at control_rate_hz {rate_hz}, which takes at most one \
                 pose per {:.1} ms and drops the others: the steps cannot match; rerun with \
                 -p control_rate_hz:={}",
                median as f64 * 1e-6,
                gaps.len(),
                gate_ns * 1e-6,
                hz.round()
            ));
        }
    }
    out
}

/// Pairs recorded and new steps by (stamp, occurrence) and compares them.
pub fn divergence(
    recorded: &[(StepCommand, Vec<u8>)],
    new: &[(StepCommand, Vec<u8>)],
) -> Divergence {
    let key = |s: &StepCommand| (s.header.stamp.sec, s.header.stamp.nanosec);
    let mut by_key: HashMap<(i32, u32), Vec<usize>> = HashMap::new();
    for (i, (s, _)) in new.iter().enumerate() {
        by_key.entry(key(s)).or_default().push(i);
    }
    let mut used: HashMap<(i32, u32), usize> = HashMap::new();
    let mut d = Divergence {
        recorded: recorded.len(),
        new: new.len(),
        ..Default::default()
    };
    let mut sum = 0.0;
    for (s, bytes) in recorded {
        let k = key(s);
        let n = used.entry(k).or_default();
        let Some(&j) = by_key.get(&k).and_then(|v| v.get(*n)) else {
            continue;
        };
        *n += 1;
        let (ns_, nb) = &new[j];
        d.paired += 1;
        if nb == bytes {
            d.identical += 1;
        }
        if ns_.mode != s.mode {
            d.mode_changes += 1;
        }
        let dt = Point::new(ns_.target.x - s.target.x, ns_.target.y - s.target.y).norm();
        d.max_target_delta_m = d.max_target_delta_m.max(dt);
        sum += dt;
    }
    if d.paired > 0 {
        d.mean_target_delta_m = sum / d.paired as f64;
    }
    d
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Arc;

    fn msg<M: RosMessage>(topic: &str, m: &M, t: u64) -> BagMessage {
        BagMessage {
            topic: Arc::new(ReadTopic {
                topic: topic.into(),
                type_name: M::type_name(),
                schema_encoding: "ros2msg".into(),
                schema_text: String::new(),
                message_encoding: "cdr".into(),
                offered_qos: Vec::new(),
                qos_error: None,
            }),
            log_time: t,
            publish_time: t,
            sequence: 0,
            data: cdr_bytes(m).unwrap_or_default(),
        }
    }

    fn pose(sec: i32) -> PoseStamped {
        let mut p = PoseStamped::default();
        p.header.stamp = Time { sec, nanosec: 0 };
        p
    }

    fn step(sec: i32) -> StepCommand {
        let mut s = StepCommand::default();
        s.header.stamp = Time { sec, nanosec: 0 };
        s
    }

    #[test]
    fn a_logged_costmap_under_nav2s_name_is_replayed_into_the_logic() {
        use crate::ros::node::params::{ObstacleSource, PoseSource};
        use crate::ros::wire::tf_scan_messages::{Transform, TransformStamped};
        let role = Role::of("/local_costmap/costmap", "nav_msgs/msg/OccupancyGrid");
        assert_eq!(role, Some(Role::Costmap));
        assert!(Role::Costmap.is_input());
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join(crate::training::model::DEFAULT_MODEL);
        let model = crate::training::model::Model::load(&path).expect("model");
        let params = NodeParams {
            pose_source: PoseSource::Tf,
            obstacle_source: ObstacleSource::COSTMAP,
            ..NodeParams::default()
        };
        let mut d = NodeDriver::with_recorded_ticks(NodeLogic::new(params, model));
        let mut goal = PoseStamped::default();
        goal.header.frame_id = "map".into();
        goal.pose.position.x = 8.0;
        goal.pose.position.y = 8.0;
        let t = 1_000_000_000;
        d.input(Role::Goal, &cdr_bytes(&goal).unwrap_or_default(), t);
        let mut grid = OccupancyGrid::default();
        grid.header.frame_id = "map".into();
        grid.info.resolution = 0.1;
        (grid.info.width, grid.info.height) = (2, 1);
        grid.data = vec![100, 0];
        let (taken, _) = d.input(Role::Costmap, &cdr_bytes(&grid).unwrap_or_default(), t);
        assert!(taken);
        let mut edge = TransformStamped {
            child_frame_id: "base_link".into(),
            transform: Transform::default(),
            ..Default::default()
        };
        edge.header.frame_id = "map".into();
        edge.header.stamp = Time { sec: 1, nanosec: 0 };
        edge.transform.translation.x = 3.0;
        edge.transform.translation.y = 3.0;
        let tf = TFMessage {
            transforms: vec![edge],
        };
        d.input(Role::Tf, &cdr_bytes(&tf).unwrap_or_default(), t + 1);
        let out = d.tick(t + 2).expect("a step");
        assert_eq!(
            out.step.mode,
            StepCommand::MODE_DETERMINISTIC,
            "{}",
            out.step.reason
        );
    }

    #[test]
    fn a_step_received_after_the_next_pose_goes_back_before_it() {
        let msgs = vec![
            msg("/pose", &pose(1), 100),
            msg("/step", &step(1), 110),
            msg("/pose", &pose(2), 200),
            msg("/obstacles", &CircleObstacleArray::default(), 205),
            msg("/step", &step(2), 230), // answered pose 2 before pose 3: received late
            msg("/step", &step(2), 231), // a watchdog hold on pose 2, also late
            msg("/pose", &pose(3), 220),
            msg("/step", &step(3), 240),
        ];
        let mut msgs = msgs;
        msgs.sort_by_key(|m| m.log_time);
        let roles: Vec<Option<Role>> = msgs
            .iter()
            .map(|m| Role::of(&m.topic.topic, &m.topic.type_name))
            .collect();
        let order = causal_order(&msgs, &roles);
        let names: Vec<(String, u64)> = order
            .iter()
            .map(|&(i, t)| (msgs[i].topic.topic.clone(), t))
            .collect();
        let want = [
            ("/pose", 100),
            ("/step", 110),
            ("/pose", 200),
            ("/obstacles", 205),
            ("/step", 219),
            ("/step", 219),
            ("/pose", 220),
            ("/step", 240),
        ];
        let want: Vec<(String, u64)> = want.iter().map(|(n, t)| (n.to_string(), *t)).collect();
        assert_eq!(names, want);
        // A step in its place stays where it is.
        let in_place = causal_order(&msgs[..2], &roles[..2]);
        assert_eq!(in_place, vec![(0, 100), (1, 110)]);
    }
}
