//! Simulated runs recorded as the node would log them (`reflex-nav bags`): the simulated
//! world (`crate::world::simulated_world`) publishes `goal_pose` or `plan`, `obstacles` and `pose`; the node's
//! logic ([`NodeDriver`], the same loop the replay uses) answers with `step` and `cmd_vel`;
//! the robot moves to each step's target in one control period (the paper's simulation).
//! Everything is written with the node's own log writer ([`NodeLog`]), at simulated log
//! times, so the bags are what the node would have recorded and replay deterministically.
//!
//! Also the simulator's live [`Recorder`] onto the MCAP bag layer ([`BagRecorder`],
//! `reflex-nav sim --record`): each topic becomes a rosbag2 topic (its `ros2msg` schema
//! from `ros::wire::schema`, its writer's offered QoS) on first sight, each message is
//! queued to the non-blocking [`BagWriter`] as it was on the wire.

use crate::bag::{
    BagCreateError, BagSummary, BagWriteError, BagWriter, BagWriterOptions, QosProfile,
    TopicHandle, TopicSpec,
};
use crate::ros::node::bag_log::{LogTopics, NodeLog, NodeLogCloseError, NodeLogError, cdr_bytes};
use crate::ros::node::logic::{NodeLogic, Output};
use crate::ros::node::params::NodeParams;
use crate::ros::replay::node_replay::{NodeDriver, Role};
use crate::ros::sim::dds_task::Recorder;
use crate::ros::wire::messages::{
    self as m, CircleObstacle, CircleObstacleArray, Path as PathMsg, PoseStamped, RosMessage,
    StepCommand,
};
use crate::ros::wire::schema::ros2msg_schema;
use crate::training::model::Model;
use crate::world::geometry::Point;
use crate::world::planner::{self, PlannerParams};
use crate::world::simulated_world::{Drive, Event, World};
use crate::world::workspace::Workspace;
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::Path;
use std::sync::{Arc, Mutex};

/// First log time of a simulated recording (ns since the epoch): fixed, so runs repeat.
pub const SIM_EPOCH_NS: u64 = 1_700_000_000_000_000_000;

/// One simulated run.
#[derive(Debug, Clone)]
pub struct SimRun {
    pub workspace: Workspace,
    pub start: Point,
    /// Follow the global planner's waypoints (`plan`) instead of a bare `goal_pose`.
    pub use_planner: bool,
    pub max_steps: usize,
}

/// What a recording holds.
#[derive(Debug, Clone, Serialize)]
pub struct SimSummary {
    pub steps: usize,
    pub outcome: String,
    pub messages: u64,
    pub dropped: u64,
    pub waypoints: usize,
}

#[derive(Debug, thiserror::Error)]
pub enum SimRecordError {
    #[error(transparent)]
    Log(#[from] NodeLogError),
    #[error("planner: {0}")]
    Plan(#[from] planner::PlanError),
    #[error(transparent)]
    Close(#[from] NodeLogCloseError),
    #[error("cannot serialise a message: {0}")]
    Cdr(String),
}

/// Topic names of a node named `reflex_nav` in the root namespace.
pub const GOAL: &str = "/goal_pose";
pub const POSE: &str = "/pose";
pub const ODOM: &str = "/odom";
pub const OBSTACLES: &str = "/obstacles";
pub const PLAN: &str = "/plan";
pub const STEP: &str = "/step";
pub const CMD_VEL: &str = "/cmd_vel";
pub const LEARNING_EVENTS: &str = "/reflex_nav/learning_events";

/// The node's log topics under those names.
fn log_topics() -> LogTopics {
    LogTopics {
        goal: GOAL.into(),
        odom: ODOM.into(),
        pose: POSE.into(),
        obstacles: OBSTACLES.into(),
        plan: PLAN.into(),
        tf: "/tf".into(),
        tf_static: "/tf_static".into(),
        scan: "/scan".into(),
        costmap: "/costmap".into(),
        step: STEP.into(),
        cmd_vel: CMD_VEL.into(),
        learning_events: LEARNING_EVENTS.into(),
        follow_path: None,
    }
}

/// A node log with the node's topics and QoS (as `ros::node::dds_task` opens it).
pub fn open_node_log(dir: &Path, params: &NodeParams) -> Result<NodeLog, NodeLogError> {
    NodeLog::open_for_node(dir, params, &log_topics(), false)
}

fn header(t_ns: u64, frame: &str) -> m::Header {
    m::Header {
        stamp: m::Time {
            sec: (t_ns / 1_000_000_000) as i32,
            nanosec: (t_ns % 1_000_000_000) as u32,
        },
        frame_id: frame.into(),
    }
}

fn pose_msg(p: Point, yaw: f64, t: u64, frame: &str) -> PoseStamped {
    let mut ps = PoseStamped {
        header: header(t, frame),
        ..Default::default()
    };
    ps.pose.position = m::Point {
        x: p.x,
        y: p.y,
        z: 0.0,
    };
    ps.pose.orientation = m::Quaternion::from_yaw(yaw);
    ps
}

/// Logs the node's outputs as `ros::node::dds_task` publishes them: cmd_vel, step, learning event.
fn log_output(log: &NodeLog, tn: u64, o: &Output) {
    log.log_at(CMD_VEL, &o.twist, tn);
    log.log_at(STEP, &o.step, tn);
    if let Some(ev) = &o.learning {
        log.log_at(LEARNING_EVENTS, ev, tn);
    }
}

/// Runs `run` with the node's `params` (control period = simulation step) and `model`,
/// logging to the new bag directory `dir`.
pub fn record(
    run: &SimRun,
    params: NodeParams,
    model: Model,
    dir: &Path,
) -> Result<SimSummary, SimRecordError> {
    let mut r = Recording::open(run, params, model, dir)?;
    let waypoints = r.send_goal(run)?;
    let (steps, outcome) = r.drive(run.max_steps)?;
    let dropped = r.log.dropped();
    let closed = r.log.close()?;
    Ok(SimSummary {
        steps,
        outcome,
        messages: closed.messages,
        dropped,
        waypoints,
    })
}

/// The CDR bytes the driver is handed.
fn cdr<M: RosMessage>(msg: &M) -> Result<Vec<u8>, SimRecordError> {
    cdr_bytes(msg).map_err(SimRecordError::Cdr)
}

/// A recording under way: the node's log, the simulated world, and the node's logic
/// driven at simulated log times.
struct Recording {
    log: NodeLog,
    frame: String,
    /// The control period (s, ns): one simulation step.
    period: f64,
    period_ns: u64,
    world: World,
    driver: NodeDriver,
}

impl Recording {
    fn open(
        run: &SimRun,
        params: NodeParams,
        model: Model,
        dir: &Path,
    ) -> Result<Recording, SimRecordError> {
        let log = open_node_log(dir, &params)?;
        let period = 1.0 / params.control_rate_hz;
        let eps = model.constants.signals.goal_epsilon;
        let world = World::new(
            run.workspace.clone(),
            run.start,
            Drive::Holonomic,
            period,
            eps,
        );
        Ok(Recording {
            log,
            frame: params.frame_id.clone(),
            period,
            period_ns: (1e9 / params.control_rate_hz).round() as u64,
            world,
            driver: NodeDriver::new(NodeLogic::new(params, model)),
        })
    }

    /// Sends the goal at the first log time: the planner's waypoints as `plan`, or the
    /// bare `goal_pose`. Returns the number of waypoints (1: the goal alone).
    fn send_goal(&mut self, run: &SimRun) -> Result<usize, SimRecordError> {
        let (t, frame) = (SIM_EPOCH_NS, &self.frame);
        let goal = self.world.goal();
        if !run.use_planner {
            let msg = pose_msg(goal, 0.0, t, frame);
            self.log.log_at(GOAL, &msg, t);
            self.driver.input(Role::Goal, &cdr(&msg)?, t);
            return Ok(1);
        }
        let w = planner::plan(
            &self.world.workspace.room,
            self.world.scene(),
            run.start,
            goal,
            &PlannerParams::default(),
        )?;
        let msg = PathMsg {
            header: header(t, frame),
            poses: w.iter().map(|p| pose_msg(*p, 0.0, t, frame)).collect(),
        };
        self.log.log_at(PLAN, &msg, t);
        self.driver.input(Role::Plan, &cdr(&msg)?, t);
        Ok(w.len())
    }

    /// Control periods 1..=`max_steps`, until one period after the episode ended: the
    /// robot's steps and the outcome.
    fn drive(&mut self, max_steps: usize) -> Result<(usize, String), SimRecordError> {
        let mut outcome = "ended before the goal".to_string();
        let mut steps = 0;
        let mut finished = false;
        for k in 1..=max_steps {
            let Some(o) = self.period(k)? else { continue };
            if finished {
                break;
            }
            let end = match o.step.mode {
                StepCommand::MODE_GOAL_REACHED => Some("goal reached".to_string()),
                StepCommand::MODE_STOPPED => Some(format!("stopped: {}", o.step.reason)),
                _ => {
                    steps += 1;
                    let target = Point::new(o.step.target.x, o.step.target.y);
                    (self.world.step_to(target) == Event::Collision).then(|| "collision".into())
                }
            };
            if let Some(e) = end {
                outcome = e;
                finished = true;
            }
        }
        Ok((steps, outcome))
    }

    /// Control period `k`: the node's due outputs, then the world's obstacles and pose;
    /// the node's answer to the pose, if it gave one (all logged as the node would).
    fn period(&mut self, k: usize) -> Result<Option<Output>, SimRecordError> {
        let t = SIM_EPOCH_NS + k as u64 * self.period_ns;
        for (at, o) in self.driver.advance(t) {
            log_output(&self.log, at, &o);
        }
        let obstacles = self.obstacles_msg(t);
        self.log.log_at(OBSTACLES, &obstacles, t);
        self.driver.input(Role::Obstacles, &cdr(&obstacles)?, t);
        let pose = pose_msg(self.world.position, self.world.heading, t, &self.frame);
        self.log.log_at(POSE, &pose, t);
        let (_, out) = self.driver.input(Role::Pose, &cdr(&pose)?, t);
        if let Some(o) = &out {
            log_output(&self.log, t, o);
        }
        Ok(out)
    }

    /// The world's obstacles at `t`, their velocities per second.
    fn obstacles_msg(&self, t: u64) -> CircleObstacleArray {
        CircleObstacleArray {
            header: header(t, &self.frame),
            obstacles: self
                .world
                .obstacles()
                .iter()
                .map(|c| CircleObstacle {
                    center: m::Point {
                        x: c.center.x,
                        y: c.center.y,
                        z: 0.0,
                    },
                    radius: c.radius,
                    // Workspace velocities are per step; the message's are per second.
                    velocity: m::Vector3 {
                        x: c.velocity.x / self.period,
                        y: c.velocity.y / self.period,
                        z: 0.0,
                    },
                })
                .collect(),
        }
    }
}

/// A bag being recorded.
pub struct BagRecorder {
    writer: BagWriter,
    /// None: the topic cannot be recorded (no schema); the reason is in `skipped`.
    topics: BTreeMap<String, Option<TopicHandle>>,
    skipped: Vec<String>,
}

impl BagRecorder {
    /// Starts a bag directory at `dir` (which must not exist, or be empty, as rosbag2 asks).
    pub fn create(dir: &Path) -> Result<BagRecorder, BagCreateError> {
        BagRecorder::create_with(dir, BTreeMap::new())
    }

    /// The same, with `custom_data` for `metadata.yaml`: the node's parameters
    /// (`bag_log::params_custom_data`) so that `replay` runs the node as it ran.
    pub fn create_with(
        dir: &Path,
        custom_data: BTreeMap<String, String>,
    ) -> Result<BagRecorder, BagCreateError> {
        let options = BagWriterOptions {
            custom_data,
            ..Default::default()
        };
        Ok(BagRecorder {
            writer: BagWriter::create(dir, options)?,
            topics: BTreeMap::new(),
            skipped: Vec::new(),
        })
    }

    /// Topics left out, with the reason.
    pub fn skipped(&self) -> &[String] {
        &self.skipped
    }

    /// Finishes the bag (`metadata.yaml` and the last chunk).
    pub fn close(self) -> Result<BagSummary, BagWriteError> {
        self.writer.close()
    }
}

impl Recorder for BagRecorder {
    fn record(&mut self, topic: &str, type_name: &str, qos_depth: u32, time_ns: u64, cdr: &[u8]) {
        if !self.topics.contains_key(topic) {
            let handle = match ros2msg_schema(type_name) {
                Ok(schema_text) => match self.writer.add_topic(TopicSpec {
                    topic: topic.into(),
                    type_name: type_name.into(),
                    schema_text,
                    offered_qos: vec![QosProfile::reliable(qos_depth)],
                }) {
                    Ok(h) => Some(h),
                    Err(e) => {
                        self.skipped.push(format!("{topic}: {e}"));
                        None
                    }
                },
                Err(e) => {
                    self.skipped.push(format!("{topic}: {e}"));
                    None
                }
            };
            self.topics.insert(topic.to_string(), handle);
        }
        if let Some(Some(h)) = self.topics.get(topic) {
            self.writer.write(h, time_ns, time_ns, cdr.to_vec());
        }
    }
}

/// A [`BagRecorder`] the caller keeps a hold of while the simulator records into it.
#[derive(Clone)]
pub struct SharedBag(pub Arc<Mutex<Option<BagRecorder>>>);

impl SharedBag {
    pub fn new(r: BagRecorder) -> SharedBag {
        SharedBag(Arc::new(Mutex::new(Some(r))))
    }

    /// Takes the recorder back (to close it); None if taken already.
    pub fn take(&self) -> Option<BagRecorder> {
        self.0.lock().ok().and_then(|mut g| g.take())
    }
}

impl Recorder for SharedBag {
    fn record(&mut self, topic: &str, type_name: &str, qos_depth: u32, time_ns: u64, cdr: &[u8]) {
        if let Ok(mut g) = self.0.lock()
            && let Some(r) = g.as_mut()
        {
            r.record(topic, type_name, qos_depth, time_ns, cdr);
        }
    }
}
