//! Simulated runs recorded as the node would log them (`reflex-nav bags`): the simulated
//! world (`crate::world`) publishes `goal_pose` or `plan`, `obstacles` and `pose`; the node's
//! logic ([`NodeDriver`], the same loop the replay uses) answers with `step` and `cmd_vel`;
//! the robot moves to each step's target in one control period (the paper's simulation).
//! Everything is written with the node's own log writer ([`NodeLog`]), at simulated log
//! times, so the bags are what the node would have recorded and replay deterministically.

use crate::bag::QosProfile;
use crate::geometry::Point;
use crate::model::Model;
use crate::planner::{self, PlannerParams};
use crate::ros::node::bag_log::{NodeLog, NodeLogError, cdr_bytes, param_text};
use crate::ros::node::logic::{NodeLogic, Output};
use crate::ros::node::params::{NodeParams, SPECS};
use crate::ros::replay::node_replay::{NodeDriver, Role};
use crate::ros::wire::messages::{
    self as m, CircleObstacle, CircleObstacleArray, LearningEvent, Odometry, Path as PathMsg,
    PoseStamped, StepCommand, Twist,
};
use crate::workspace::Workspace;
use crate::world::{Drive, Event, World};
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::Path;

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
    #[error("{0}")]
    Close(String),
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

/// A node log with the node's topics and QoS (as `ros::node::dds_task` opens it).
pub fn open_node_log(dir: &Path, params: &NodeParams) -> Result<NodeLog, NodeLogError> {
    let custom: BTreeMap<String, String> = SPECS
        .iter()
        .filter_map(|s| {
            params
                .get(s.name)
                .map(|v| (format!("reflex_nav.{}", s.name), param_text(&v)))
        })
        .collect();
    let mut log = NodeLog::create(dir, custom)?;
    log.add::<PoseStamped>(GOAL, QosProfile::reliable(5))?;
    log.add::<Odometry>(ODOM, QosProfile::best_effort(5))?;
    log.add::<PoseStamped>(POSE, QosProfile::best_effort(5))?;
    log.add::<CircleObstacleArray>(OBSTACLES, QosProfile::best_effort(5))?;
    log.add::<PathMsg>(PLAN, QosProfile::reliable(1))?;
    log.add::<StepCommand>(STEP, QosProfile::reliable(10))?;
    log.add::<Twist>(CMD_VEL, QosProfile::reliable(10))?;
    log.add::<LearningEvent>(LEARNING_EVENTS, QosProfile::reliable(10))?;
    Ok(log)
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
    let log = open_node_log(dir, &params)?;
    let frame = params.frame_id.clone();
    let period = 1.0 / params.control_rate_hz;
    let period_ns = (1e9 / params.control_rate_hz).round() as u64;
    let eps = model.constants.signals.goal_epsilon;
    let mut world = World::new(
        run.workspace.clone(),
        run.start,
        Drive::Holonomic,
        period,
        eps,
    );
    let mut driver = NodeDriver::new(NodeLogic::new(params, model));
    let cdr = |b: Result<Vec<u8>, String>| b.map_err(SimRecordError::Cdr);

    let mut t = SIM_EPOCH_NS;
    let goal = world.goal();
    let mut waypoints = 1;
    if run.use_planner {
        let w = planner::plan(
            &world.workspace.room,
            world.obstacles(),
            run.start,
            goal,
            &PlannerParams::default(),
        )?;
        waypoints = w.len();
        let msg = PathMsg {
            header: header(t, &frame),
            poses: w.iter().map(|p| pose_msg(*p, 0.0, t, &frame)).collect(),
        };
        log.log_at(PLAN, &msg, t);
        driver.input(Role::Plan, &cdr(cdr_bytes(&msg))?, t);
    } else {
        let msg = pose_msg(goal, 0.0, t, &frame);
        log.log_at(GOAL, &msg, t);
        driver.input(Role::Goal, &cdr(cdr_bytes(&msg))?, t);
    }

    let mut outcome = "ended before the goal".to_string();
    let mut steps = 0;
    let mut finished = 0;
    for k in 1..=run.max_steps {
        t = SIM_EPOCH_NS + k as u64 * period_ns;
        for (at, o) in driver.advance(t) {
            log_output(&log, at, &o);
        }
        let obstacles = CircleObstacleArray {
            header: header(t, &frame),
            obstacles: world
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
                        x: c.velocity.x / period,
                        y: c.velocity.y / period,
                        z: 0.0,
                    },
                })
                .collect(),
        };
        log.log_at(OBSTACLES, &obstacles, t);
        driver.input(Role::Obstacles, &cdr(cdr_bytes(&obstacles))?, t);
        let pose = pose_msg(world.position, world.heading, t, &frame);
        log.log_at(POSE, &pose, t);
        let (_, out) = driver.input(Role::Pose, &cdr(cdr_bytes(&pose))?, t);
        let Some(o) = out else { continue };
        log_output(&log, t, &o);
        if finished > 0 {
            break;
        }
        match o.step.mode {
            StepCommand::MODE_GOAL_REACHED => {
                outcome = "goal reached".into();
                finished = 1;
            }
            StepCommand::MODE_STOPPED => {
                outcome = format!("stopped: {}", o.step.reason);
                finished = 1;
            }
            _ => {
                steps += 1;
                let target = Point::new(o.step.target.x, o.step.target.y);
                if world.step_to(target) == Event::Collision {
                    outcome = "collision".into();
                    finished = 1;
                }
            }
        }
    }
    let dropped = log.dropped();
    let summary = log.close().map_err(SimRecordError::Close)?;
    let messages = summary
        .rsplit(": ")
        .next()
        .and_then(|s| s.split_whitespace().next())
        .and_then(|n| n.parse().ok())
        .unwrap_or(0);
    Ok(SimSummary {
        steps,
        outcome,
        messages,
        dropped,
        waypoints,
    })
}
