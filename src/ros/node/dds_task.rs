//! The thin DDS task of `reflex-nav node`: ros2-client subscriptions and publishers on the
//! names and QoS of SPEC §4, the node's services and parameter services (answered in
//! [`super::services`]), the FollowPath action, /rosout, and a watchdog timer. Every message
//! goes to [`NodeLogic`]; every output it returns is published. Nothing here decides anything.

use super::bag_log::{LogTopics, NodeClock, NodeLog, secs};
use super::follow_path::FollowPath;
use super::follow_path_dds::ActionEndpoints;
use super::lifecycle_dds::{Gate, LifecycleIo, stop_output};
use super::logic::{NodeLogic, Output, Rejection};
use super::node_error::{NodeError, dds};
use super::param_events::ParamEvents;
use super::params::{MappingChoice, SPECS};
use super::services::{Services, bad_request, reply};
use super::sim_time::SimTime;
use super::tf_scan_task::{TfScanIo, TfScanSubs};
use super::visible::Visible;
use crate::ros::wire::action_messages::{CancelGoalRequest, SendGoalRequest};
use crate::ros::wire::dual_service::{Mappings, ReplyTo};
use crate::ros::wire::endpoints::{Publisher, advertise, best_effort, join, reliable, subscribe};
use crate::ros::wire::logging::Logger;
use crate::ros::wire::messages::{
    CircleObstacleArray, FollowPathCancelGoal, FollowPathSendGoal, Header, LearningEvent, Odometry,
    Path, PoseStamped, RosMessage, StepCommand, Twist, TwistStamped,
};
use crate::ros::wire::ros_args::Names;
use crate::ros::wire::sim_messages::Clock;
use futures::{FutureExt, StreamExt};
use ros2_client::dds::rustdds::GUID;
use ros2_client::log::LogLevel;
use ros2_client::{Context, Node, Subscription};
use std::time::Duration;

// ros2-client's services and clients want its `Message` marker on their types.
macro_rules! ros2_message {
    ($($t:ident),*) => { $(impl ros2_client::Message for crate::ros::wire::messages::$t {})* };
}
ros2_message!(
    Time,
    Header,
    Point,
    Vector3,
    Quaternion,
    Pose,
    PoseStamped,
    PoseWithCovariance,
    Twist,
    TwistStamped,
    TwistWithCovariance,
    Odometry,
    Path,
    CircleObstacle,
    CircleObstacleArray,
    SegmentObstacle,
    SegmentObstacleArray,
    StepCommand,
    LearningEvent,
    SetBoolRequest,
    SuccessResponse,
    TriggerRequest
);

/// What the node needs besides its logic.
#[derive(Debug, Clone)]
pub struct NodeSetup {
    pub names: Names,
    pub domain_id: u16,
    /// Least severe level printed and sent to /rosout.
    pub log_level: LogLevel,
}

/// The service mappings for a choice, reading `RMW_IMPLEMENTATION` for `auto`.
pub fn mappings_for(choice: MappingChoice, rmw_implementation: Option<&str>) -> Mappings {
    match choice {
        MappingChoice::FastRtps => Mappings::Enhanced,
        MappingChoice::CycloneDds => Mappings::Cyclone,
        MappingChoice::Both => Mappings::Both,
        MappingChoice::Auto => match rmw_implementation {
            Some("rmw_cyclonedds_cpp") => Mappings::Cyclone,
            Some(s) if s.starts_with("rmw_fastrtps") => Mappings::Enhanced,
            _ => Mappings::Both,
        },
    }
}

/// Parses `--log-level`.
pub fn parse_log_level(s: &str) -> Option<LogLevel> {
    Some(match s.to_ascii_lowercase().as_str() {
        "debug" => LogLevel::Debug,
        "info" => LogLevel::Info,
        "warn" | "warning" => LogLevel::Warn,
        "error" => LogLevel::Error,
        "fatal" => LogLevel::Fatal,
        _ => return None,
    })
}

enum CmdVel {
    Plain(Publisher<Twist>),
    Stamped(Publisher<TwistStamped>),
}

struct Outputs {
    step: Publisher<StepCommand>,
    cmd_vel: CmdVel,
    learning_events: Publisher<LearningEvent>,
    /// The node's MCAP log (`log_path`), with the resolved topic names it logs under.
    bag: Option<NodeLog>,
    names: LogNames,
    /// The time of every event the logic sees, and of its log entries.
    clock: NodeClock,
    /// When the log was last checked for a disk error, and whether one was reported.
    log_watch: std::cell::Cell<(f64, bool)>,
}

/// Fully qualified names of the logged topics.
use LogTopics as LogNames;

impl Outputs {
    /// Logs a message at `t_ns`, the node's time of the event (input or tick).
    fn logged<M: RosMessage>(&self, topic: &str, msg: &M, t_ns: u64) {
        if let Some(b) = &self.bag {
            b.log_at(topic, msg, t_ns);
        }
    }

    /// Logs a FollowPath goal at the node's time of its handling, now; returns that time.
    fn logged_follow_path_goal(&self, req: &SendGoalRequest) -> u64 {
        let t = self.clock.next();
        if let Some(fp) = &self.names.follow_path {
            self.logged(&fp.send_goal, &FollowPathSendGoal::from(req), t);
        }
        t
    }

    /// Logs a FollowPath cancel request at the node's time of its handling, now.
    fn logged_follow_path_cancel(&self, req: &CancelGoalRequest) {
        let t = self.clock.next();
        if let Some(fp) = &self.names.follow_path {
            self.logged(&fp.cancel_goal, &FollowPathCancelGoal::from(req), t);
        }
    }

    /// Logs an input at the node's time of its handling, now; returns that time (s).
    fn logged_now<M: RosMessage>(&self, topic: &str, msg: &M) -> f64 {
        let t = self.clock.next();
        self.logged(topic, msg, t);
        secs(t)
    }

    /// Publishes first and logs after, so that logging adds nothing to the pose → command
    /// latency (the log only needs a copy). `t_ns`: the tick that produced `out`.
    fn publish(&self, out: Output, base_frame: &str, log: &Logger, t_ns: u64) {
        let stamp = out.step.header.stamp;
        let r = match &self.cmd_vel {
            CmdVel::Plain(p) => {
                let r = p.publish(out.twist).map_err(|e| e.to_string());
                self.logged(&self.names.cmd_vel, &out.twist, t_ns);
                r
            }
            CmdVel::Stamped(p) => {
                let msg = TwistStamped {
                    header: Header {
                        stamp,
                        frame_id: base_frame.into(),
                    },
                    twist: out.twist,
                };
                let copy = self.bag.as_ref().map(|_| msg.clone());
                let r = p.publish(msg).map_err(|e| e.to_string());
                if let Some(m) = copy {
                    self.logged(&self.names.cmd_vel, &m, t_ns);
                }
                r
            }
        };
        if let Err(e) = r {
            log.warn(&format!("cannot publish cmd_vel: {e}"));
        }
        let step_copy = self.bag.as_ref().map(|_| out.step.clone());
        if let Err(e) = self.step.publish(out.step) {
            log.warn(&format!("cannot publish step: {e}"));
        }
        if let Some(s) = step_copy {
            self.logged(&self.names.step, &s, t_ns);
        }
        if let Some(ev) = out.learning {
            // What on-line learning decided (episode ends, promotions, reverts) goes to rosout.
            if !ev.note.is_empty() {
                log.info(&ev.note);
            }
            self.logged(&self.names.learning_events, &ev, t_ns);
            if let Err(e) = self.learning_events.publish(ev) {
                log.warn(&format!("cannot publish a learning event: {e}"));
            }
        }
    }
}

/// Opens the MCAP log at `path` with every topic the node reads or writes.
fn open_log(path: &std::path::Path, logic: &NodeLogic, n: &LogNames) -> Result<NodeLog, NodeError> {
    let stamped = logic.params().cmd_vel_stamped;
    NodeLog::open_for_node(path, logic.params(), n, stamped)
        .map_err(|e| NodeError::Log(e.to_string()))
}

/// One tick, with a last line of defence: should the core ever panic on some input, the
/// robot is stopped and the node stays up (the input checks are meant to make this
/// unreachable).
fn guarded_tick(logic: &mut NodeLogic, log: &Logger, t_ns: u64) -> Option<Output> {
    let now = secs(t_ns);
    let before = logic.clone();
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| logic.tick(now))) {
        Ok(out) => out,
        Err(_) => {
            *logic = before;
            let reason = "internal error computing the step; holding still".to_string();
            log.log(LogLevel::Error, &reason);
            let mut step = StepCommand {
                mode: StepCommand::MODE_STOPPED,
                reason,
                ..Default::default()
            };
            step.header.frame_id = logic.params().frame_id.clone();
            step.header.stamp = crate::ros::wire::messages::Time::from_secs_f64(now);
            Some(Output {
                step,
                twist: Twist::default(),
                learning: None,
            })
        }
    }
}

/// The node's subscriptions (SPEC §4 names and QoS).
struct Inputs {
    goal: Subscription<PoseStamped>,
    odom: Subscription<Odometry>,
    pose: Subscription<PoseStamped>,
    obstacles: Subscription<CircleObstacleArray>,
    plan: Subscription<Path>,
    /// nav2_msgs/SpeedLimit, as controller_server subscribes to it (QoS depth 10, reliable).
    speed_limit: Subscription<crate::ros::wire::messages::SpeedLimit>,
}

impl Inputs {
    fn subscribe(node: &mut Node, names: &Names) -> Result<Inputs, NodeError> {
        Ok(Inputs {
            goal: subscribe(node, names, "goal_pose", reliable(5))?,
            odom: subscribe(node, names, "odom", best_effort(5))?,
            pose: subscribe(node, names, "pose", best_effort(5))?,
            obstacles: subscribe(node, names, "obstacles", best_effort(5))?,
            plan: subscribe(node, names, "plan", reliable(1))?,
            speed_limit: subscribe(node, names, "speed_limit", reliable(10))?,
        })
    }
}

/// The logged topics' names as `names` resolves them.
fn resolve_log_names(names: &Names) -> Result<LogNames, NodeError> {
    Ok(LogNames {
        goal: names.resolve("goal_pose")?,
        odom: names.resolve("odom")?,
        pose: names.resolve("pose")?,
        obstacles: names.resolve("obstacles")?,
        plan: names.resolve("plan")?,
        tf: names.resolve("/tf")?,
        tf_static: names.resolve("/tf_static")?,
        scan: names.resolve("scan")?,
        costmap: names.resolve("costmap")?,
        step: names.resolve("step")?,
        cmd_vel: names.resolve("cmd_vel")?,
        learning_events: names.resolve("~/learning_events")?,
        follow_path: Some(super::bag_log::FollowPathLogTopics {
            send_goal: names.resolve("~/follow_path_goal")?,
            cancel_goal: names.resolve("~/follow_path_cancel")?,
            speed_limit: names.resolve("speed_limit")?,
        }),
    })
}

impl Outputs {
    /// The node's publishers, and its MCAP log when `log_path` is set.
    fn advertise(node: &mut Node, names: &Names, logic: &NodeLogic) -> Result<Outputs, NodeError> {
        let step = advertise(node, names, "step", reliable(10))?;
        let cmd_vel = if logic.params().cmd_vel_stamped {
            CmdVel::Stamped(advertise(node, names, "cmd_vel", reliable(10))?)
        } else {
            CmdVel::Plain(advertise(node, names, "cmd_vel", reliable(10))?)
        };
        let learning_events = advertise(node, names, "~/learning_events", reliable(10))?;
        let log_names = resolve_log_names(names)?;
        let bag = match logic.params().log_path.clone() {
            Some(path) => Some(open_log(&path, logic, &log_names)?),
            None => None,
        };
        Ok(Outputs {
            step,
            cmd_vel,
            learning_events,
            bag,
            names: log_names,
            clock: if logic.params().use_sim_time {
                NodeClock::sim()
            } else {
                NodeClock::default()
            },
            log_watch: std::cell::Cell::new((0.0, false)),
        })
    }

    /// Reports, once and when it happens (checked once a second, or now if `force`), a
    /// disk error that stopped the log: the writer thread stops on it, the control loop
    /// goes on.
    fn watch_log(&self, log: &Logger, force: bool) {
        let (checked, reported) = self.log_watch.get();
        let now = secs(self.clock.next());
        if reported || (!force && now - checked < 1.0) {
            return;
        }
        let failure = self.bag.as_ref().and_then(NodeLog::failure);
        self.log_watch.set((now, failure.is_some()));
        if let Some(e) = failure {
            log.error(&format!(
                "logging stopped: {e}; the robot is still driven, nothing more is logged"
            ));
        }
    }

    /// Shutting down: the robot stops first (a stopped step and a zero twist), then the log
    /// is closed.
    /// The three copies are logged at the instant the shutdown was decided (replay makes
    /// the same message from it).
    fn stop_robot(&mut self, logic: &NodeLogic, log: &Logger) {
        let t = self.clock.next();
        let step = logic.shutdown_output(secs(t)).step;
        let base = logic.params().base_frame_id.clone();
        // Three times, 50 ms apart, then a pause: the reliable writers get the zero twist
        // through even to a reader that matched late (ros2-client has no wait for acks).
        for _ in 0..3 {
            let out = Output {
                step: step.clone(),
                twist: Twist::default(),
                learning: None,
            };
            self.publish(out, &base, log, t);
            std::thread::sleep(Duration::from_millis(50));
        }
        log.info("shutting down: zero twist sent");
        std::thread::sleep(Duration::from_millis(200));
        self.watch_log(log, true);
        if let Some(bag) = self.bag.take() {
            match bag.close() {
                Ok(summary) => log.info(&summary.to_string()),
                Err(e) => log.warn(&e.to_string()),
            }
        }
    }
}

/// What the node rejected, per subscribed topic, for the log at shutdown.
fn rejection_summary(logic: &NodeLogic) -> String {
    let counts: Vec<String> = [
        "goal_pose",
        "pose",
        "odom",
        "obstacles",
        "plan",
        "speed_limit",
    ]
    .iter()
    .map(|t| format!("{t} {}", logic.rejected(t)))
    .collect();
    format!("rejected inputs: {}", counts.join(", "))
}

/// Reports a rejected input when the logic says it should be reported.
fn rejected(r: Rejection, log: &Logger) {
    if r.report {
        log.warn(&r.to_string());
    }
}

/// An input as read from DDS: handed to the logic (`accept`), logged under `logged_as` if it
/// passed, its rejection reported if not. Returns the message when it was accepted.
fn take_input<M: RosMessage, I, E: std::fmt::Display>(
    read: Result<(M, I), E>,
    topic: &'static str,
    accept: fn(&mut NodeLogic, &M, f64) -> Result<(), Rejection>,
    logic: &mut NodeLogic,
    outputs: &Outputs,
    logged_as: &str,
    log: &Logger,
) -> Option<M> {
    let t = outputs.clock.next();
    match read {
        Ok((msg, _)) => match accept(logic, &msg, secs(t)) {
            Ok(()) => {
                outputs.logged(logged_as, &msg, t);
                Some(msg)
            }
            Err(r) => {
                rejected(r, log);
                None
            }
        },
        Err(e) => {
            rejected(logic.on_unreadable(topic, e.to_string(), secs(t)), log);
            None
        }
    }
}

/// Runs the node until `shutdown` yields; then publishes a zero twist and returns.
pub fn run(
    setup: NodeSetup,
    mut logic: NodeLogic,
    shutdown: smol::channel::Receiver<()>,
) -> Result<(), NodeError> {
    let names = &setup.names;
    let (ctx, mut node, log) = join(setup.domain_id, names, setup.log_level)?;
    let inputs = Inputs::subscribe(&mut node, names)?;
    let (tf_scan, tf_scan_subs) = TfScanIo::new(&mut node, names, logic.params())?;
    let p = logic.params();
    let sim_time = SimTime::new(&mut node, names, p.use_sim_time, p.control_rate_hz)?;
    let mut outputs = Outputs::advertise(&mut node, names, &logic)?;
    let visible = Visible::advertise(&mut node, names)?;
    let events = ParamEvents::advertise(&ctx, &mut node, names)?;
    let all: Vec<&str> = SPECS.iter().map(|s| s.name).collect();
    events.publish(&all, &logic, true);
    let rmw = std::env::var("RMW_IMPLEMENTATION").ok();
    let mappings = mappings_for(logic.params().service_mapping, rmw.as_deref());
    let services = Services::new(&ctx, names, mappings)?;
    let lifecycle = LifecycleIo::new(&ctx, &mut node, names, mappings, logic.params())?;
    let action = ActionEndpoints::new(
        ctx.domain_participant(),
        &names.resolve("follow_path")?,
        mappings,
        logic.params().follow_path_layout,
    )?;
    let managed_guids = lifecycle
        .as_ref()
        .map(LifecycleIo::guids)
        .unwrap_or_default();
    advertise_in_graph(&ctx, names, &services, &action, managed_guids, &log)?;
    let spinner = node.spinner().map_err(dds("spinner"))?;
    smol::spawn(spinner.spin()).detach();

    log.info(&format!(
        "started on domain {}: model {}, frame {}, {} Hz, drive {:?}, service mapping {:?}, learning {}",
        setup.domain_id,
        logic.params().model_path.display(),
        logic.params().frame_id,
        logic.params().control_rate_hz,
        logic.params().drive,
        mappings,
        logic.learning()
    ));
    if lifecycle.is_some() {
        log.info("managed: unconfigured, waiting for a lifecycle manager's transitions");
    }
    let node_io = NodeIo {
        inputs,
        tf_scan,
        tf_scan_subs,
        sim_time,
        outputs: &outputs,
        services: &services,
        action: &action,
        events: &events,
        log: &log,
        lifecycle: lifecycle.as_ref(),
        gate: Gate::new(logic.params(), &names.node),
        visible,
        node: &node,
    };
    smol::block_on(serve(node_io, &mut logic, shutdown));
    outputs.stop_robot(&logic, &log);
    log.info(&rejection_summary(&logic));
    node.stop_spinner();
    Ok(())
}

/// Lists the node's own services and action in `ros_discovery_info` (re-sent every
/// `discovery::REPUBLISH_PERIOD_S` by a background task).
fn advertise_in_graph(
    ctx: &Context,
    names: &Names,
    services: &Services,
    action: &ActionEndpoints,
    (managed_readers, managed_writers): (Vec<GUID>, Vec<GUID>),
    log: &Logger,
) -> Result<(), NodeError> {
    let (mut readers, mut writers) = services.guids();
    readers.extend(managed_readers);
    writers.extend(managed_writers);
    let (r, w) = action.guids();
    readers.extend(r);
    writers.extend(w);
    let info = super::discovery::DiscoveryInfo::new(
        ctx,
        &names.fully_qualified_node(),
        &readers,
        &writers,
    )
    .map_err(|e| NodeError::Dds(format!("ros_discovery_info: {e}")))?;
    if let Err(e) = info.publish() {
        log.warn(&format!("cannot publish ros_discovery_info: {e}"));
    }
    smol::spawn(async move {
        let period = Duration::from_secs_f64(super::discovery::REPUBLISH_PERIOD_S);
        loop {
            smol::Timer::after(period).await;
            // A failure here was reported by the first publication, or is transient.
            let _ = info.publish();
        }
    })
    .detach();
    Ok(())
}

/// What the event loop reads from and writes to.
struct NodeIo<'a> {
    inputs: Inputs,
    tf_scan: TfScanIo,
    tf_scan_subs: TfScanSubs,
    /// `use_sim_time`: the watchdog on `/clock`, and its subscription.
    sim_time: (SimTime, Option<Subscription<Clock>>),
    outputs: &'a Outputs,
    services: &'a Services,
    action: &'a ActionEndpoints,
    events: &'a ParamEvents,
    log: &'a Logger,
    /// `managed`: the lifecycle services and bond, and what the state allows.
    lifecycle: Option<&'a LifecycleIo>,
    gate: Gate,
    /// `local_plan`, `received_global_plan`, `~/step_markers`, `/diagnostics`.
    visible: Visible,
    /// For the publishers' matched readers.
    node: &'a Node,
}

/// The event loop: every input, request and watchdog tick goes to the logic; a pose, an
/// odometry or a tick publishes the step it computes. Returns when `shutdown` yields.
async fn serve(io: NodeIo<'_>, logic: &mut NodeLogic, shutdown: smol::channel::Receiver<()>) {
    let NodeIo {
        inputs,
        mut tf_scan,
        tf_scan_subs,
        sim_time: (mut sim, clock_sub),
        outputs,
        services,
        action,
        events,
        log,
        lifecycle,
        mut gate,
        mut visible,
        node,
    } = io;
    let mut follow: FollowPath<ReplyTo> = FollowPath::default();
    let send_goal_s = action.goals();
    let cancel_goal_s = action.cancel_goal.requests();
    let get_result_s = action.get_result.requests();
    let names = &outputs.names;
    let period = Duration::from_secs_f64(1.0 / logic.params().control_rate_hz);
    let goal_s = inputs.goal.async_stream();
    let odom_s = inputs.odom.async_stream();
    let pose_s = inputs.pose.async_stream();
    let obstacles_s = inputs.obstacles.async_stream();
    let plan_s = inputs.plan.async_stream();
    let speed_limit_s = inputs.speed_limit.async_stream();
    // TF and scan streams when subscribed (`pose_source`, `obstacle_source`), else never.
    let tf_s = optional(tf_scan_subs.tf.as_ref().map(|s| s.async_stream()));
    let tf_static_s = optional(tf_scan_subs.tf_static.as_ref().map(|s| s.async_stream()));
    let scan_s = optional(tf_scan_subs.scan.as_ref().map(|s| s.async_stream()));
    let costmap_s = optional(tf_scan_subs.costmap.as_ref().map(|s| s.async_stream()));
    let clock_s = optional(clock_sub.as_ref().map(|s| s.async_stream()));
    let calls_s = services.calls();
    let lifecycle_s = optional(lifecycle.map(LifecycleIo::calls));
    let mut timer = StreamExt::fuse(smol::Timer::interval(period));
    let stop = shutdown.recv().fuse();
    futures::pin_mut!(
        goal_s,
        odom_s,
        pose_s,
        obstacles_s,
        plan_s,
        speed_limit_s,
        tf_s,
        tf_static_s,
        scan_s,
        costmap_s,
        clock_s,
        calls_s,
        lifecycle_s,
        send_goal_s,
        cancel_goal_s,
        get_result_s,
        stop
    );
    loop {
        let mut ticked = false;
        futures::select! {
            m = goal_s.select_next_some() => if gate.goal_topic("goal_pose", logic, log) && let Some(msg) = take_input(tf_scan.goal(m, logic, log, secs(outputs.clock.next())), "goal_pose", NodeLogic::on_goal, logic, outputs, &names.goal, log) {
                log.info(&format!("new goal ({:.3}, {:.3})", msg.pose.position.x, msg.pose.position.y));
            },
            m = plan_s.select_next_some() => if gate.goal_topic("plan", logic, log) && let Some(msg) = take_input(tf_scan.plan(m, logic, log, secs(outputs.clock.next())), "plan", NodeLogic::on_plan, logic, outputs, &names.plan, log) {
                log.info(&format!("new plan of {} waypoints", msg.poses.len()));
            },
            m = speed_limit_s.select_next_some() => {
                let logged_as = names.follow_path.as_ref().map_or("speed_limit", |f| f.speed_limit.as_str());
                if take_input(m, "speed_limit", NodeLogic::on_speed_limit, logic, outputs, logged_as, log).is_some() {
                    log.info(&format!("speed limit: max_speed now {:.3} m/s", logic.max_speed_now()));
                }
            },
            m = pose_s.select_next_some() => ticked = logic.pose_from_topics() && take_input(m, "pose", NodeLogic::on_pose, logic, outputs, &names.pose, log).is_some(),
            // With pose_source tf, odom gives only the measured twist: no tick on it.
            m = odom_s.select_next_some() => ticked = take_input(m, "odom", NodeLogic::on_odom, logic, outputs, &names.odom, log).is_some() && logic.pose_from_topics(),
            m = obstacles_s.select_next_some() => {
                take_input(m, "obstacles", NodeLogic::on_obstacles, logic, outputs, &names.obstacles, log);
            },
            m = tf_s.select_next_some() => match m {
                Ok((msg, _)) => ticked = tf_scan.on_tf(&msg, false, logic, log, outputs.logged_now(&names.tf, &msg)),
                Err(e) => rejected(logic.on_unreadable("/tf", e.to_string(), secs(outputs.clock.next())), log),
            },
            m = tf_static_s.select_next_some() => match m {
                Ok((msg, _)) => ticked = tf_scan.on_tf(&msg, true, logic, log, outputs.logged_now(&names.tf_static, &msg)),
                Err(e) => rejected(logic.on_unreadable("/tf_static", e.to_string(), secs(outputs.clock.next())), log),
            },
            m = scan_s.select_next_some() => match m {
                Ok((msg, _)) => { let t = outputs.logged_now(&names.scan, &msg); tf_scan.on_scan(msg, logic, log, t) }
                Err(e) => rejected(logic.on_unreadable("scan", e.to_string(), secs(outputs.clock.next())), log),
            },
            m = costmap_s.select_next_some() => match m {
                Ok((msg, _)) => { let t = outputs.logged_now(&names.costmap, &msg); tf_scan.on_costmap(&msg, logic, log, t) }
                Err(e) => rejected(logic.on_unreadable("costmap", e.to_string(), secs(outputs.clock.next())), log),
            },
            m = clock_s.select_next_some() => ticked = matches!(m, Ok((c, _)) if sim.on_clock(&c, &outputs.clock, log)),
            _ = timer.select_next_some() => {
                ticked = sim.on_wall_timer(&outputs.clock, log);
                outputs.watch_log(log, false);
            }
            call = calls_s.select_next_some() => services.answer(call, logic, events, log),
            call = lifecycle_s.select_next_some() => if let (Some(io), Some(st)) = (lifecycle, gate.state())
                && let Some(why) = io.answer(call, st, log)
            {
                let t = outputs.clock.next();
                let fx = follow.abort_active(&why, logic);
                outputs.publish(stop_output(logic, &why, secs(t)), &logic.params().base_frame_id.clone(), log, t);
                action.apply(fx, || follow.status_array(), log);
            },
            r = send_goal_s.select_next_some() => if let Some((req, to)) = bad_request("follow_path send_goal", r, log) {
                if !gate.accepts_goals() {
                    log.warn(&format!("{} goal {} rejected: the managed node is not active", action.name, super::follow_path_dds::hex(&req.goal_id)));
                    let resp = crate::ros::wire::action_messages::SendGoalResponse { accepted: false, stamp: crate::ros::wire::messages::Time::from_secs_f64(secs(outputs.clock.next())) };
                    if let Err(e) = action.reply_goal(&to, &resp) {
                        log.warn(&e.to_string());
                    }
                    continue;
                }
                log.info(&format!("{} goal {}: a path of {} poses", action.name, super::follow_path_dds::hex(&req.goal_id), req.goal.path.poses.len()));
                let t = outputs.logged_follow_path_goal(&req);
                let (resp, fx) = follow.send_goal(&req, secs(t), logic);
                if let Err(e) = action.reply_goal(&to, &resp) {
                    log.warn(&e.to_string());
                }
                action.apply(fx, || follow.status_array(), log);
            },
            r = cancel_goal_s.select_next_some() => if let Some((req, to)) = bad_request("follow_path cancel_goal", r, log) {
                outputs.logged_follow_path_cancel(&req);
                let (resp, fx) = follow.cancel(&req, logic);
                reply(&action.cancel_goal, &to, resp, log);
                action.apply(fx, || follow.status_array(), log);
            },
            r = get_result_s.select_next_some() => if let Some((req, to)) = bad_request("follow_path get_result", r, log) {
                let fx = follow.get_result(&req, to);
                action.apply(fx, || follow.status_array(), log);
            },
            _ = stop => break,
        }
        // With use_sim_time, nothing steps before the first /clock, nor while /clock is
        // behind the latest time it gave (a reset: the node's time stands still).
        if ticked && gate.drives() && !outputs.clock.waiting_for_sim_time() && !sim.is_behind() {
            let t = outputs.clock.next();
            tf_scan.on_tick(logic, log, secs(t));
            let out = guarded_tick(logic, log, t);
            let fx = follow.on_tick(out.as_ref(), secs(t), logic);
            if let Some(out) = out {
                // Shown after the command went out: the look-ahead adds no latency to it.
                let step = out.step.clone();
                let base = logic.params().base_frame_id.clone();
                outputs.publish(out, &base, log, t);
                visible.on_step(node, logic, &step);
            }
            action.apply(fx, || follow.status_array(), log);
        }
        visible.after_event(logic, secs(outputs.clock.next()));
    }
}

/// A subscription's stream, or one that never yields when there is no subscription.
fn optional<'a, T: 'a>(
    s: Option<impl futures::Stream<Item = T> + 'a>,
) -> futures::stream::Fuse<futures::stream::LocalBoxStream<'a, T>> {
    match s {
        Some(s) => s.boxed_local().fuse(),
        None => futures::stream::pending().boxed_local().fuse(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn auto_mapping_follows_rmw_implementation() {
        assert_eq!(
            mappings_for(MappingChoice::Auto, Some("rmw_cyclonedds_cpp")),
            Mappings::Cyclone
        );
        assert_eq!(
            mappings_for(MappingChoice::Auto, Some("rmw_fastrtps_cpp")),
            Mappings::Enhanced
        );
        assert_eq!(
            mappings_for(MappingChoice::Auto, Some("rmw_fastrtps_dynamic_cpp")),
            Mappings::Enhanced
        );
        assert_eq!(mappings_for(MappingChoice::Auto, None), Mappings::Both);
        assert_eq!(
            mappings_for(MappingChoice::CycloneDds, Some("rmw_fastrtps_cpp")),
            Mappings::Cyclone
        );
    }
}
