//! The node's own log (`log_path`): a rosbag2 MCAP bag of what the node received and sent,
//! written by `reflex_nav::bag`'s non-blocking writer. Inputs are logged as they passed the
//! checks (rejected ones are not), outputs as published. The control loop never waits on
//! the disk: a full queue drops messages and counts them (in `metadata.yaml`).

use super::params::{NodeParams, ParamValue, PoseSource, SPECS};
use crate::bag::{BagWriter, BagWriterOptions, QosProfile, TopicHandle, TopicSpec};
use crate::ros::wire::messages::{
    CircleObstacleArray, FollowPathCancelGoal, FollowPathSendGoal, LearningEvent, Odometry,
    Path as PathMsg, PoseStamped, RosMessage, StepCommand, Twist, TwistStamped,
};
use crate::ros::wire::schema::ros2msg_schema;
use crate::ros::wire::tf_scan_messages::{LaserScan, OccupancyGrid, TFMessage};
use ros2_client::dds::rustdds::serialization;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::{SystemTime, UNIX_EPOCH};

/// Why the log could not be started.
#[derive(Debug, thiserror::Error)]
pub enum NodeLogError {
    #[error("log_path {path}: {message}")]
    Create { path: String, message: String },
}

/// What a closed node log holds; shown as the one line the node logs at shutdown.
#[derive(Debug, Clone, PartialEq)]
pub struct NodeLogSummary {
    pub dir: PathBuf,
    pub messages: u64,
    /// Messages not logged (full queue).
    pub dropped: u64,
}

impl std::fmt::Display for NodeLogSummary {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "log {}: {} messages, {} dropped",
            self.dir.display(),
            self.messages,
            self.dropped
        )
    }
}

/// Why a node log could not be finished; `dropped` messages were not logged.
#[derive(Debug, thiserror::Error)]
pub enum NodeLogCloseError {
    /// A disk error stopped the writer earlier (reported when it was found).
    #[error(
        "log {}: incomplete, stopped at the disk error reported then; {dropped} messages not logged",
        dir.display()
    )]
    Incomplete { dir: PathBuf, dropped: u64 },
    #[error("log {}: {message}; {dropped} messages not logged", dir.display())]
    Failed {
        dir: PathBuf,
        message: String,
        dropped: u64,
    },
}

/// An open node log.
pub struct NodeLog {
    bag: BagWriter,
    topics: BTreeMap<String, TopicHandle>,
}

/// The CDR bytes of a message as ROS 2 sends them: encapsulation header `00 01 00 00`
/// (CDR, little endian), then the body.
pub fn cdr_bytes<M: RosMessage>(msg: &M) -> Result<Vec<u8>, String> {
    let body =
        serialization::to_vec::<M, byteorder::LittleEndian>(msg).map_err(|e| e.to_string())?;
    let mut out = Vec::with_capacity(body.len() + 4);
    out.extend_from_slice(&[0, 1, 0, 0]);
    out.extend_from_slice(&body);
    Ok(out)
}

/// Decodes CDR bytes with their 4-byte encapsulation header (little or big endian), as a
/// bag holds them.
pub fn from_cdr_bytes<M: RosMessage>(data: &[u8]) -> Result<M, String> {
    use ros2_client::dds::rustdds::RepresentationIdentifier as R;
    let rep = match data.get(..2) {
        Some([0, 1]) => R::CDR_LE,
        Some([0, 0]) => R::CDR_BE,
        Some(h) => return Err(format!("unsupported CDR encapsulation {h:02x?}")),
        None => return Err(format!("{} bytes: no CDR header", data.len())),
    };
    serialization::deserialize_from_cdr_with_rep_id::<M>(&data[4.min(data.len())..], rep)
        .map(|(m, _)| m)
        .map_err(|e| e.to_string())
}

/// A parameter value as `custom_data` holds it: YAML text that
/// [`ParamValue::from_arg`] reads back (so `replay` restores the node's parameters).
pub fn param_text(v: &ParamValue) -> String {
    match v {
        ParamValue::Bool(b) => b.to_string(),
        ParamValue::Integer(i) => i.to_string(),
        ParamValue::Double(d) => format!("{d:?}"),
        ParamValue::String(s) => format!("'{}'", s.replace('\'', "''")),
        ParamValue::DoubleArray(a) => format!(
            "[{}]",
            a.iter()
                .map(|d| format!("{d:?}"))
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

fn now_ns() -> u64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos() as u64)
}

/// Seconds for the logic from a log time (ns since the epoch): the one conversion the node,
/// the simulated recordings and the replay all use, so that the logic sees the same `f64`.
pub fn secs(t_ns: u64) -> f64 {
    t_ns as f64 * 1e-9
}

/// `custom_data` key saying how the log times of a node log were made; its value
/// [`PROCESSING_TIMES`] says: each input at the instant the node's thread handed it to the
/// logic, each output at the instant of the tick that produced it, strictly increasing in
/// the order the node processed them. Replay then processes the bag in that order and ticks
/// where the node ticked (docs/replay.md).
pub const LOG_TIMES_KEY: &str = "reflex_nav.log_times";
pub const PROCESSING_TIMES: &str = "node processing";

/// The node thread's clock for its logic and its log: wall-clock ns since the epoch, or
/// with `use_sim_time` the last `/clock` (0 before the first), made strictly increasing, so
/// that sorting the log by log time gives the processing order even when two events fall
/// in one clock tick or the clock steps back.
#[derive(Debug, Default)]
pub struct NodeClock {
    last: std::cell::Cell<u64>,
    /// `use_sim_time`: the last `/clock` (ns), None before the first.
    sim: Option<std::cell::Cell<Option<u64>>>,
}

impl NodeClock {
    /// A clock that follows `/clock` ([`set_sim_time`](Self::set_sim_time)).
    pub fn sim() -> NodeClock {
        NodeClock {
            sim: Some(std::cell::Cell::new(None)),
            ..NodeClock::default()
        }
    }

    /// The time of the next event (ns).
    pub fn next(&self) -> u64 {
        let base = match &self.sim {
            None => now_ns(),
            Some(c) => c.get().unwrap_or(0),
        };
        let t = base.max(self.last.get() + 1);
        self.last.set(t);
        t
    }

    pub fn is_sim(&self) -> bool {
        self.sim.is_some()
    }

    /// Simulated time with no `/clock` yet.
    pub fn waiting_for_sim_time(&self) -> bool {
        self.sim.as_ref().is_some_and(|c| c.get().is_none())
    }

    /// A `/clock` message (ns); ignored without `use_sim_time`.
    pub fn set_sim_time(&self, t_ns: u64) {
        if let Some(c) = &self.sim {
            c.set(Some(t_ns));
        }
    }
}

/// The node's parameters as every bag of the product records them in `custom_data`:
/// `reflex_nav.<name>` → YAML text of the value (what `replay` restores).
pub fn params_custom_data(params: &NodeParams) -> BTreeMap<String, String> {
    SPECS
        .iter()
        .filter_map(|s| {
            params
                .get(s.name)
                .map(|v| (format!("reflex_nav.{}", s.name), param_text(&v)))
        })
        .collect()
}

/// Fully qualified names of the topics the node logs.
#[derive(Debug, Clone)]
pub struct LogTopics {
    pub goal: String,
    pub odom: String,
    pub pose: String,
    pub obstacles: String,
    pub plan: String,
    /// Logged with `pose_source: tf` or an `obstacle_source` with scan or costmap.
    pub tf: String,
    pub tf_static: String,
    pub scan: String,
    /// Logged with an `obstacle_source` with costmap.
    pub costmap: String,
    pub step: String,
    pub cmd_vel: String,
    pub learning_events: String,
    /// The FollowPath goals and cancel requests the node took (send_goal, cancel_goal), for
    /// a node that serves the action; None for the simulated recordings.
    pub follow_path: Option<FollowPathLogTopics>,
}

/// Where the node logs the FollowPath requests it took, and the speed limits (what it
/// takes as Nav2's controller_server).
#[derive(Debug, Clone)]
pub struct FollowPathLogTopics {
    pub send_goal: String,
    pub cancel_goal: String,
    pub speed_limit: String,
}

impl NodeLog {
    /// The node's log at `path`: its parameters in `custom_data`, and every topic it reads
    /// or writes with the QoS it has on the wire (SPEC §4); `cmd_vel` as `TwistStamped`
    /// when `stamped_cmd_vel`. The node and the simulated recordings open it alike.
    pub fn open_for_node(
        path: &Path,
        params: &NodeParams,
        n: &LogTopics,
        stamped_cmd_vel: bool,
    ) -> Result<NodeLog, NodeLogError> {
        let mut custom = params_custom_data(params);
        custom.insert(LOG_TIMES_KEY.into(), PROCESSING_TIMES.into());
        let mut log = NodeLog::create(path, custom)?;
        log.add::<PoseStamped>(&n.goal, QosProfile::reliable(5))?;
        log.add::<Odometry>(&n.odom, QosProfile::best_effort(5))?;
        log.add::<PoseStamped>(&n.pose, QosProfile::best_effort(5))?;
        log.add::<CircleObstacleArray>(&n.obstacles, QosProfile::best_effort(5))?;
        log.add::<PathMsg>(&n.plan, QosProfile::reliable(1))?;
        let src = params.obstacle_source;
        if params.pose_source == PoseSource::Tf || src.scan || src.costmap {
            log.add::<TFMessage>(&n.tf, QosProfile::reliable(100))?;
            log.add::<TFMessage>(&n.tf_static, QosProfile::reliable(100).transient_local())?;
            log.add::<LaserScan>(&n.scan, QosProfile::best_effort(5))?;
        }
        if src.costmap {
            log.add::<OccupancyGrid>(&n.costmap, QosProfile::reliable(1).transient_local())?;
        }
        log.add::<StepCommand>(&n.step, QosProfile::reliable(10))?;
        if stamped_cmd_vel {
            log.add::<TwistStamped>(&n.cmd_vel, QosProfile::reliable(10))?;
        } else {
            log.add::<Twist>(&n.cmd_vel, QosProfile::reliable(10))?;
        }
        log.add::<LearningEvent>(&n.learning_events, QosProfile::reliable(10))?;
        if let Some(fp) = &n.follow_path {
            log.add::<FollowPathSendGoal>(&fp.send_goal, QosProfile::reliable(10))?;
            log.add::<FollowPathCancelGoal>(&fp.cancel_goal, QosProfile::reliable(10))?;
            log.add::<crate::ros::wire::messages::SpeedLimit>(
                &fp.speed_limit,
                QosProfile::reliable(10),
            )?;
        }
        Ok(log)
    }
    /// Creates the bag directory `path` (which must not exist or be empty), with the
    /// node's parameters in `custom_data`.
    pub fn create(
        path: &Path,
        custom_data: BTreeMap<String, String>,
    ) -> Result<NodeLog, NodeLogError> {
        let options = BagWriterOptions {
            custom_data,
            ..Default::default()
        };
        let bag = BagWriter::create(path, options).map_err(|e| NodeLogError::Create {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        Ok(NodeLog {
            bag,
            topics: BTreeMap::new(),
        })
    }

    /// Declares topic `topic` (fully qualified) of type `M` with the QoS it has on the wire.
    pub fn add<M: RosMessage>(&mut self, topic: &str, qos: QosProfile) -> Result<(), NodeLogError> {
        let err = |message: String| NodeLogError::Create {
            path: self.bag.dir().display().to_string(),
            message,
        };
        let type_name = M::type_name();
        let schema_text = ros2msg_schema(&type_name).map_err(|e| err(e.to_string()))?;
        let spec = TopicSpec {
            topic: topic.to_string(),
            type_name,
            schema_text,
            offered_qos: vec![qos],
        };
        let handle = self.bag.add_topic(spec).map_err(|e| err(e.to_string()))?;
        self.topics.insert(topic.to_string(), handle);
        Ok(())
    }

    /// Logs one message with log time `t_ns` (ns since the epoch): the node's processing
    /// time of the event ([`NodeClock`]; simulated for the runs of `reflex-nav bags`).
    /// False if it was not logged (unknown topic, full queue).
    pub fn log_at<M: RosMessage>(&self, topic: &str, msg: &M, t_ns: u64) -> bool {
        let (Some(handle), Ok(bytes)) = (self.topics.get(topic), cdr_bytes(msg)) else {
            return false;
        };
        self.bag.write(handle, t_ns, t_ns, bytes)
    }

    /// Messages dropped so far (full queue or failed disk).
    pub fn dropped(&self) -> u64 {
        self.bag.stats().dropped()
    }

    /// The disk error that stopped the log, if one did (the node goes on without it).
    pub fn failure(&self) -> Option<String> {
        self.bag.stats().error
    }

    /// Finishes the bag: what it holds, or why it is incomplete.
    pub fn close(self) -> Result<NodeLogSummary, NodeLogCloseError> {
        let dir = self.bag.dir().to_path_buf();
        let reported = self.failure().is_some();
        let counts = self.bag.sender();
        let closed = self.bag.close();
        let dropped = counts.stats().dropped();
        match closed {
            Ok(s) => Ok(NodeLogSummary {
                dir,
                messages: s.message_count,
                dropped,
            }),
            // The error itself was reported when it was found (dds_task's watch_log).
            Err(_) if reported => Err(NodeLogCloseError::Incomplete { dir, dropped }),
            Err(e) => Err(NodeLogCloseError::Failed {
                dir,
                message: e.to_string(),
                dropped,
            }),
        }
    }
}
