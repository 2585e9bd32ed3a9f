//! `reflex-nav sim`: a simulated robot world on the node's topics (SPEC §3–4), configured by
//! a workspace file; runs until SIGINT/SIGTERM, or until the episode ends with `--once`.

use anyhow::{Context, Result};
use clap::Args;
use reflex_nav::pathfinder::paths::Outcome;
use reflex_nav::ros::node::dds_task::parse_log_level;
use reflex_nav::ros::sim::dds_task::{LaserSetup, RunLimits, SimError, SimNode, SimSetup, now_s};
use reflex_nav::ros::sim::logic::{SimLogic, SimMode, SimSettings};
use reflex_nav::ros::sim::recording::{BagRecorder, SharedBag};
use reflex_nav::ros::wire::ros_args::{self, Names};
use reflex_nav::world::geometry::Point;
use reflex_nav::world::laser::LaserParams;
use reflex_nav::world::planner::PlannerParams;
use reflex_nav::world::simulated_world::{Drive, World};
use reflex_nav::world::workspace::Workspace;
use ros2_client::log::LogLevel;
use std::path::PathBuf;
use std::process::ExitCode;

/// The node's parameters from its params file, as every bag of the product records them.
fn node_custom_data(
    file: Option<&std::path::Path>,
) -> Result<std::collections::BTreeMap<String, String>> {
    let Some(f) = file else {
        return Ok(Default::default());
    };
    let args = [
        "--ros-args".to_string(),
        "--params-file".to_string(),
        f.display().to_string(),
    ];
    let (_, params, _) = super::node::configure(&args)
        .with_context(|| format!("--node-params-file {}", f.display()))?;
    Ok(reflex_nav::ros::node::bag_log::params_custom_data(&params))
}

/// Default node name of the simulator.
pub const SIM_NAME: &str = "reflex_sim";

/// Which topics carry the robot's pose.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum PoseTopics {
    Both,
    Pose,
    Odom,
}

#[derive(Args, Debug)]
pub struct SimArgs {
    /// Workspace file (YAML): room, goal, obstacles (with velocities), training starts.
    #[arg(long, default_value = "config/workspaces/paper.yaml")]
    workspace: PathBuf,
    /// Start X,Y (default: the workspace's first training start).
    #[arg(long, value_parser = super::parse_point, allow_hyphen_values = true)]
    start: Option<Point>,
    /// Goal X,Y (default: the workspace's).
    #[arg(long, value_parser = super::parse_point, allow_hyphen_values = true)]
    goal: Option<Point>,
    /// step: move to each StepCommand's target (the paper's mode); cmd_vel: integrate Twist.
    #[arg(long, default_value = "step")]
    mode: SimMode,
    /// cmd_vel mode: integration and publishing rate (Hz, default 20); step mode: how often
    /// the state is published again while no step comes (default 4: well inside the node's
    /// pose_timeout_s, and slower than it answers, so a state is rarely answered twice).
    #[arg(long)]
    rate: Option<f64>,
    /// How cmd_vel moves the robot: holonomic or differential.
    #[arg(long, default_value = "holonomic")]
    drive: Drive,
    /// Seconds per step: obstacle and goal velocities in the workspace file are per step.
    #[arg(long, default_value_t = 0.05)]
    step_period: f64,
    /// Plan around obstacles (A* + line of sight) and publish `plan` instead of `goal_pose`.
    #[arg(long)]
    plan: bool,
    /// Publish /clock and stamp messages with the simulation time (for use_sim_time).
    #[arg(long)]
    clock: bool,
    /// Which topics carry the pose (a node listening to both takes each as a new pose).
    #[arg(long, value_enum, default_value_t = PoseTopics::Both)]
    pose_topics: PoseTopics,
    /// A laser and TF instead of `pose`, `odom` and `obstacles`: /tf_static (map -> odom,
    /// base_link -> laser), /tf (odom -> base_link), `scan` (sensor_msgs/LaserScan).
    #[arg(long)]
    scan: bool,
    /// --scan: beams over a full turn.
    #[arg(long, default_value_t = 720)]
    beams: usize,
    /// --scan: farthest range (m).
    #[arg(long, default_value_t = 12.0)]
    range_max: f64,
    /// --scan: standard deviation of the range noise (m).
    #[arg(long, default_value_t = 0.0)]
    range_noise: f64,
    /// --scan: seed of the range noise.
    #[arg(long, default_value_t = 0)]
    laser_seed: u64,
    /// Goal-reached distance (default: the paper's goal_epsilon).
    #[arg(long)]
    goal_epsilon: Option<f64>,
    /// End after the first episode (goal, collision or --max-steps); exit 0 at the goal.
    #[arg(long)]
    once: bool,
    /// Steps before an episode counts as a timeout (with --once).
    #[arg(long, default_value_t = 500)]
    max_steps: usize,
    /// With --once: print the episode as JSON.
    #[arg(long)]
    json: bool,
    /// Record what the simulator sends and the steps and twists it receives as a rosbag2
    /// MCAP bag in this directory (which must not exist yet); closed on exit.
    #[arg(long)]
    bag: Option<PathBuf>,
    /// The node's parameters file (as its `--params-file`): recorded in the bag's
    /// `custom_data` so that `reflex-nav replay` runs the node as it ran (without it, replay
    /// uses the defaults and warns when the bag's step rate shows they cannot match).
    #[arg(long, value_name = "FILE", requires = "bag")]
    node_params_file: Option<PathBuf>,
    /// ROS arguments: --ros-args [-r from:=to] [-r __node:=NAME] [-r __ns:=/NS] [--log-level L]
    #[arg(
        trailing_var_arg = true,
        allow_hyphen_values = true,
        value_name = "ROS_ARGS"
    )]
    ros_args: Vec<String>,
}

pub fn main(a: SimArgs) -> Result<ExitCode> {
    let ws = Workspace::load(&a.workspace).context("loading workspace")?;
    let rate = checked_rate(&a)?;
    let (start, goal) = start_and_goal(&a, &ws)?;
    let ra = ros_args::parse(&a.ros_args).context("reading --ros-args")?;
    let names = Names::new(&ra, SIM_NAME).context("node name")?;
    let log_level = match &ra.log_level {
        None => LogLevel::Info,
        Some(s) => parse_log_level(s).with_context(|| format!("--log-level `{s}`"))?,
    };
    let mut logic = sim_logic(&a, &ws, start, goal)?;
    let bag = match &a.bag {
        Some(d) => Some(SharedBag::new(
            BagRecorder::create_with(d, node_custom_data(a.node_params_file.as_deref())?)
                .with_context(|| format!("--bag {}", d.display()))?,
        )),
        None => None,
    };
    let mut sim = SimNode::new(sim_setup(&a, names, log_level)?)?;
    if let Some(b) = &bag {
        sim.set_recorder(Box::new(b.clone()));
    }
    sim.info(&format!(
        "workspace {} ({}), start ({:.3}, {:.3}), goal ({:.3}, {:.3}), mode {:?}, drive {:?}, {} waypoint(s)",
        ws.name,
        a.workspace.display(),
        start.x,
        start.y,
        goal.x,
        goal.y,
        a.mode,
        a.drive,
        logic.waypoints().len()
    ));
    let (tx, rx) = smol::channel::bounded::<()>(1);
    ctrlc::set_handler(move || {
        let _ = tx.try_send(());
    })
    .context("installing the SIGINT/SIGTERM handler")?;
    let limits = RunLimits {
        end_on_outcome: a.once,
        max_steps: if a.once { a.max_steps } else { usize::MAX },
        rate_hz: rate,
        idle_timeout_s: 0.0,
    };
    let ran = sim.run(&mut logic, limits, &rx);
    drop(sim);
    close_bag(bag)?;
    match ran {
        Ok(()) | Err(SimError::Interrupted) => {}
        Err(e) => return Err(e.into()),
    }
    let s = logic.finish();
    if a.json {
        println!("{}", serde_json::to_string(&s)?);
    }
    Ok(if s.outcome == Outcome::Goal || !a.once {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}

/// The publishing rate (the mode's default unless given), with the other numeric options
/// checked.
fn checked_rate(a: &SimArgs) -> Result<f64> {
    let positive = |v: f64| v.is_finite() && v > 0.0;
    let rate = a.rate.unwrap_or(match a.mode {
        SimMode::Step => 4.0,
        SimMode::CmdVel => 20.0,
    });
    anyhow::ensure!(positive(rate), "--rate must be > 0");
    anyhow::ensure!(positive(a.step_period), "--step-period must be > 0");
    anyhow::ensure!(a.beams >= 2, "--beams must be >= 2");
    anyhow::ensure!(positive(a.range_max), "--range-max must be > 0");
    anyhow::ensure!(
        a.range_noise.is_finite() && a.range_noise >= 0.0,
        "--range-noise must be >= 0"
    );
    Ok(rate)
}

/// `--start` (else the workspace's first training start) and `--goal` (else its goal),
/// each checked to lie in the room and outside the obstacles.
fn start_and_goal(a: &SimArgs, ws: &Workspace) -> Result<(Point, Point)> {
    let start = a
        .start
        .or_else(|| ws.training_starts.first().copied())
        .context("no --start and the workspace has no training_starts")?;
    super::check_start(ws, start, "start")?;
    let goal = a.goal.unwrap_or(ws.goal);
    super::check_start(ws, goal, "goal")?;
    Ok((start, goal))
}

/// The simulated world and its first episode.
fn sim_logic(a: &SimArgs, ws: &Workspace, start: Point, goal: Point) -> Result<SimLogic> {
    let eps = match a.goal_epsilon {
        Some(e) => e,
        None => {
            reflex_nav::pathfinder::constants::Constants::paper()
                .signals
                .goal_epsilon
        }
    };
    anyhow::ensure!(eps.is_finite() && eps > 0.0, "--goal-epsilon must be > 0");
    let world = World::new(ws.clone(), start, a.drive, a.step_period, eps);
    let settings = SimSettings {
        mode: a.mode,
        stamp_offset_s: if a.clock { 0.0 } else { now_s() },
        planner: a.plan.then(PlannerParams::default),
        ..SimSettings::default()
    };
    let mut logic = SimLogic::new(world, settings).context("planning")?;
    logic.start_episode(start, goal).context("planning")?;
    Ok(logic)
}

fn sim_setup(a: &SimArgs, names: Names, log_level: LogLevel) -> Result<SimSetup> {
    Ok(SimSetup {
        names,
        domain_id: super::node::domain_id()?,
        clock: a.clock,
        publish_pose: a.pose_topics != PoseTopics::Odom,
        publish_odom: a.pose_topics != PoseTopics::Pose,
        log_level,
        laser: a.scan.then_some(LaserSetup {
            params: LaserParams {
                beams: a.beams,
                range_max: a.range_max,
                noise_sd: a.range_noise,
                ..LaserParams::default()
            },
            seed: a.laser_seed,
        }),
    })
}

/// Closes the bag, if one was recorded, and says where it is.
fn close_bag(bag: Option<SharedBag>) -> Result<()> {
    if let Some(r) = bag.and_then(|b| b.take()) {
        for why in r.skipped() {
            eprintln!("bag: not recorded: {why}");
        }
        let s = r.close().context("closing the bag")?;
        eprintln!("bag: {} ({} messages)", s.dir.display(), s.message_count);
    }
    Ok(())
}
