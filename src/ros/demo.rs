//! The one-command demo: the node (its [`NodeLogic`] and DDS task, in a thread of this
//! process) and the simulator ([`SimNode`]) on one DDS domain, talking only through the
//! topics and services of SPEC §4, as a robot and the node would. One episode per start:
//! the simulator puts the robot there, publishes the goal (or the planner's plan), and moves
//! the robot by each `step` until the goal, a collision or the step limit.
//!
//! With [`DemoOptions::bag_dir`] the run is recorded as a rosbag2 MCAP bag (what the
//! simulator sends and the steps it receives, [`BagRecorder`]); [`run_demo_recorded`] takes
//! any other [`Recorder`].

use crate::ros::node::bag_log::params_custom_data;
use crate::ros::node::dds_task::{self, NodeSetup};
use crate::ros::node::logic::NodeLogic;
use crate::ros::node::params::NodeParams;
use crate::ros::sim::dds_task::{Recorder, RunLimits, SimError, SimNode, SimSetup};
use crate::ros::sim::logic::{EpisodeSummary, SimLogic, SimMode, SimSettings};
use crate::ros::sim::recording::{BagRecorder, SharedBag};
use crate::ros::wire::ros_args::{Names, RosArgs, RosArgsError};
use crate::training::model::Model;
use crate::world::geometry::Point;
use crate::world::planner::{PlanError, PlannerParams};
use crate::world::simulated_world::{Drive, World};
use crate::world::workspace::Workspace;
use ros2_client::log::LogLevel;
use std::path::PathBuf;
use std::time::{Duration, Instant};

/// Default node name of the demo's node (SPEC §1) and of its simulator.
pub const NODE_NAME: &str = "reflex_nav";
pub const SIM_NAME: &str = "reflex_sim";

/// What the demo runs.
#[derive(Debug, Clone)]
pub struct DemoOptions {
    pub workspace: Workspace,
    pub starts: Vec<Point>,
    pub model: Model,
    /// Where the model came from (the node's `model_path`).
    pub model_path: PathBuf,
    pub domain_id: u16,
    /// Reach the goal through the planner's waypoints (§6 hybrid).
    pub planner: Option<PlannerParams>,
    /// Switch the node to on-line learning (`~/set_learning`) before the first episode.
    pub learning: bool,
    /// The node's `online_relearn_steps` (default 0: none).
    pub relearn_steps: u64,
    pub control_rate_hz: f64,
    pub max_steps: usize,
    /// Times the starts are run in turn (more than one shows on-line learning at work).
    pub rounds: usize,
    pub subgoal_tolerance: f64,
    pub log_level: LogLevel,
    /// The node's `save_model_path` (where `~/save_model` would write).
    pub save_model_path: Option<PathBuf>,
    /// Record the run as a rosbag2 MCAP bag directory here (must not exist, or be empty).
    pub bag_dir: Option<PathBuf>,
    /// The node's own log (its `log_path`: what it received and sent, learning events).
    pub node_log: Option<PathBuf>,
    /// The node on TF and a laser (`pose_source: tf`, `obstacle_source: scan`) against the
    /// simulator's `--scan` mode.
    pub scan: bool,
}

impl DemoOptions {
    /// The paper's workspace from `starts` with `model`, deterministic, 50 Hz.
    pub fn new(
        workspace: Workspace,
        starts: Vec<Point>,
        model: Model,
        model_path: PathBuf,
    ) -> Self {
        DemoOptions {
            workspace,
            starts,
            model,
            model_path,
            domain_id: 0,
            planner: None,
            learning: false,
            relearn_steps: 0,
            control_rate_hz: 50.0,
            max_steps: 500,
            rounds: 1,
            subgoal_tolerance: 0.5,
            log_level: LogLevel::Warn,
            save_model_path: None,
            bag_dir: None,
            node_log: None,
            scan: false,
        }
    }
}

/// What happened.
#[derive(Debug, Clone)]
pub struct DemoReport {
    /// One per start and round, round after round.
    pub episodes: Vec<EpisodeSummary>,
    /// Wall time of the episodes (after the node and the simulator were up), s.
    pub episodes_s: f64,
    /// Wall time of the whole run, discovery and shutdown included, s.
    pub total_s: f64,
    /// The node's answer to `~/set_learning`.
    pub learning_answer: Option<String>,
    /// After learning: where `~/save_model` wrote the learned model.
    pub saved_model: Option<String>,
    /// The bag written, if one was asked for.
    pub bag: Option<BagReport>,
}

/// What went into the bag.
#[derive(Debug, Clone)]
pub struct BagReport {
    pub dir: PathBuf,
    pub messages: u64,
    /// (topic, messages).
    pub topics: Vec<(String, u64)>,
    /// Topics not recorded, with the reason.
    pub skipped: Vec<String>,
}

/// Why the demo could not run.
#[derive(Debug, thiserror::Error)]
pub enum DemoError {
    #[error(transparent)]
    Sim(#[from] SimError),
    #[error(transparent)]
    Names(#[from] RosArgsError),
    #[error("planner: {0}")]
    Plan(#[from] PlanError),
    #[error("the node stopped: {0}")]
    Node(String),
    #[error("bag: {0}")]
    Bag(String),
    #[error("no starts given")]
    NoStarts,
}

/// The node's parameters for the demo.
pub fn node_params(o: &DemoOptions) -> NodeParams {
    let mut p = NodeParams {
        model_path: o.model_path.clone(),
        frame_id: "map".into(),
        control_rate_hz: o.control_rate_hz,
        subgoal_tolerance: o.subgoal_tolerance,
        room: Some(o.workspace.room),
        ..NodeParams::default()
    };
    if let Some(s) = &o.save_model_path {
        p.save_model_path = s.clone();
    }
    p.log_path = o.node_log.clone();
    p.online.relearn_steps = o.relearn_steps;
    if o.scan {
        p.pose_source = crate::ros::node::params::PoseSource::Tf;
        p.obstacle_source = crate::ros::node::params::ObstacleSource::SCAN;
    }
    p
}

/// Runs the demo: starts the node, then one episode per start, then stops the node.
pub fn run_demo(o: &DemoOptions) -> Result<DemoReport, DemoError> {
    run_demo_recorded(o, None)
}

/// [`run_demo`], with the simulator's traffic (what it publishes, the steps it receives)
/// handed to `recorder` (unless `bag_dir` asks for a bag).
pub fn run_demo_recorded(
    o: &DemoOptions,
    recorder: Option<Box<dyn Recorder>>,
) -> Result<DemoReport, DemoError> {
    let bag = match &o.bag_dir {
        Some(dir) => Some(SharedBag::new(
            BagRecorder::create_with(dir, params_custom_data(&node_params(o)))
                .map_err(|e| DemoError::Bag(e.to_string()))?,
        )),
        None => None,
    };
    let recorder: Option<Box<dyn Recorder>> = match (&bag, recorder) {
        (Some(b), _) => Some(Box::new(b.clone())),
        (None, r) => r,
    };
    let first = *o.starts.first().ok_or(DemoError::NoStarts)?;
    let t0 = Instant::now();
    let (stop_node, node_rx) = smol::channel::bounded::<()>(1);
    let setup = NodeSetup {
        names: Names::new(&RosArgs::default(), NODE_NAME)?,
        domain_id: o.domain_id,
        log_level: o.log_level,
    };
    let logic = NodeLogic::new(node_params(o), o.model.clone());
    let node = std::thread::Builder::new()
        .name("reflex_nav node".into())
        .spawn(move || dds_task::run(setup, logic, node_rx).map_err(|e| e.to_string()))
        .map_err(|e| DemoError::Node(e.to_string()))?;

    let result = run_episodes(o, first, recorder);
    let _ = stop_node.try_send(());
    let node_result = node
        .join()
        .map_err(|_| DemoError::Node("the node's thread panicked".into()))?;
    // The simulator (and its hold on the recorder) is gone: the bag can be closed.
    let bag = match bag.and_then(|b| b.take()) {
        Some(r) => {
            let skipped = r.skipped().to_vec();
            let s = r.close().map_err(|e| DemoError::Bag(e.to_string()))?;
            Some(BagReport {
                dir: s.dir,
                messages: s.message_count,
                topics: s.topics,
                skipped,
            })
        }
        None => None,
    };
    let (episodes, episodes_s, learning_answer, saved_model) = match (result, node_result) {
        (Ok(r), _) => r,
        (Err(e), Ok(())) => return Err(e),
        // The node's own error says more than the simulator's "no response".
        (Err(_), Err(e)) => return Err(DemoError::Node(e)),
    };
    Ok(DemoReport {
        episodes,
        episodes_s,
        total_s: t0.elapsed().as_secs_f64(),
        learning_answer,
        saved_model,
        bag,
    })
}

type Episodes = (Vec<EpisodeSummary>, f64, Option<String>, Option<String>);

fn run_episodes(
    o: &DemoOptions,
    first: Point,
    recorder: Option<Box<dyn Recorder>>,
) -> Result<Episodes, DemoError> {
    let (_never, stop) = smol::channel::bounded::<()>(1);
    let mut sim = SimNode::new(SimSetup {
        names: Names::new(&RosArgs::default(), SIM_NAME)?,
        domain_id: o.domain_id,
        clock: false,
        publish_pose: true,
        // The node takes every pose and odom message as a new pose: one source is enough.
        publish_odom: false,
        log_level: o.log_level,
        laser: o.scan.then(|| crate::ros::sim::dds_task::LaserSetup {
            params: crate::world::laser::LaserParams::default(),
            seed: 0,
        }),
    })?;
    if let Some(r) = recorder {
        sim.set_recorder(r);
    }
    let learning_answer = if o.learning {
        let service = format!("/{NODE_NAME}/set_learning");
        Some(sim.set_learning(&service, true, Duration::from_secs(20))?)
    } else {
        None
    };
    let period = 1.0 / o.control_rate_hz;
    let world = World::new(
        o.workspace.clone(),
        first,
        Drive::Holonomic,
        period,
        o.model.constants.signals.goal_epsilon,
    );
    let mut logic = SimLogic::new(
        world,
        SimSettings {
            mode: SimMode::Step,
            planner: o.planner,
            ..SimSettings::default()
        },
    )?;
    let limits = RunLimits {
        end_on_outcome: true,
        max_steps: o.max_steps,
        rate_hz: 4.0,
        idle_timeout_s: 15.0,
    };
    let t = Instant::now();
    let mut episodes = Vec::with_capacity(o.starts.len());
    for start in (0..o.rounds.max(1)).flat_map(|_| o.starts.iter()) {
        // Every episode starts in the workspace as configured (moving obstacles too).
        logic.world.workspace = o.workspace.clone();
        logic.start_episode(*start, o.workspace.goal)?;
        sim.run(&mut logic, limits, &stop)?;
        episodes.push(logic.finish());
    }
    let episodes_s = t.elapsed().as_secs_f64();
    let saved_model = if o.learning {
        let service = format!("/{NODE_NAME}/save_model");
        Some(sim.save_model(&service, Duration::from_secs(20))?)
    } else {
        None
    };
    Ok((episodes, episodes_s, learning_answer, saved_model))
}
