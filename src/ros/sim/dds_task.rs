//! The thin DDS task of `reflex-nav sim`: ros2-client publishers and subscriptions around
//! [`SimLogic`]. Publishes `pose`, `odom`, `obstacles`, `goal_pose` or `plan`, and `/clock`
//! when asked; subscribes `step`, `cmd_vel` and `goal_pose`. Collisions are logged on the
//! terminal and on `/rosout`. Nothing here decides anything.
//!
//! QoS: the simulator's writers are reliable (a reliable writer matches the node's
//! best-effort `pose`/`odom`/`obstacles` readers and also RViz's and `ros2 topic echo`'s
//! reliable ones); `goal_pose` and `plan` are reliable, volatile, depth 5 and 1 (SPEC §4);
//! the readers of `step` and `cmd_vel` are reliable, depth 10, as the node's writers.

use super::laser_tf::{static_tf, tf_and_scan};
use super::logic::{SimLogic, SimMode, StepVerdict, TwistVerdict, collision_cause};
use crate::pathfinder::paths::Outcome;
use crate::ros::node::bag_log::cdr_bytes;
use crate::ros::node::tf_scan_task::tf_qos;
use crate::ros::wire::endpoints::{Publisher, advertise, join, reliable, subscribe};
use crate::ros::wire::messages::Time;
use crate::ros::wire::messages::{
    CircleObstacleArray, Odometry, Path, PoseStamped, RosMessage, SetBoolRequest, StepCommand,
    SuccessResponse, TriggerRequest, Twist,
};
use crate::ros::wire::ros_args::{Names, RosArgsError};
use crate::ros::wire::sim_messages::Clock;
use crate::ros::wire::tf_scan_messages::{LaserScan, TFMessage};
use crate::world::simulated_world::Event;
use futures::{FutureExt, StreamExt};
use ros2_client::log::LogLevel;
use ros2_client::{Context, Name, Node, ServiceMapping, ServiceTypeName, Subscription};
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

/// How long [`SimNode::call`] waits for a reply before it sends the request again.
pub const CALL_RETRY: Duration = Duration::from_millis(500);

/// How often [`SimNode::call`] looks for a reply.
const CALL_POLL: Duration = Duration::from_millis(5);

/// Why the simulator could not start or had to stop.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    #[error("DDS: {0}")]
    Dds(String),
    #[error(transparent)]
    Name(#[from] RosArgsError),
    #[error("no response from the node for {0:.1} s (last word: {1})")]
    NoResponse(f64, String),
    #[error("interrupted")]
    Interrupted,
    #[error("service {0}: {1}")]
    Service(String, String),
}

impl From<crate::ros::wire::endpoints::EndpointError> for SimError {
    fn from(e: crate::ros::wire::endpoints::EndpointError) -> SimError {
        match e {
            crate::ros::wire::endpoints::EndpointError::Dds(m) => SimError::Dds(m),
            crate::ros::wire::endpoints::EndpointError::Name(n) => SimError::Name(n),
        }
    }
}

fn dds<E: std::fmt::Display>(what: &str) -> impl Fn(E) -> SimError + '_ {
    move |e| SimError::Dds(format!("{what}: {e}"))
}

use crate::ros::wire::logging::Logger;
pub use crate::ros::wire::logging::now_s;

/// Where the simulator's traffic can be recorded: every message it publishes and every
/// `step` and `cmd_vel` it receives, as it is on the wire. The MCAP bag layer plugs in here
/// (a `TopicSpec` from `topic`, `type_name` and `ros::wire::schema::ros2msg_schema`, then each
/// message's bytes).
pub trait Recorder: Send {
    /// One message: the resolved ROS topic (e.g. `/pose`), its type (`pkg/msg/Type`), the
    /// depth of its writer's reliable, volatile, keep-last QoS, the time it was sent or
    /// received (ns since the epoch), and its CDR bytes with the 4-byte encapsulation
    /// header (little endian, `00 01 00 00`).
    fn record(&mut self, topic: &str, type_name: &str, qos_depth: u32, time_ns: u64, cdr: &[u8]);
}

fn now_ns() -> u64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos() as u64)
}

/// What the simulator needs besides its logic.
#[derive(Debug, Clone)]
pub struct SimSetup {
    pub names: Names,
    pub domain_id: u16,
    /// Publish `/clock` (simulation time, for nodes with `use_sim_time`).
    pub clock: bool,
    /// Which of `pose` and `odom` carry the robot's pose (a node that listens to both
    /// takes each as a new pose).
    pub publish_pose: bool,
    pub publish_odom: bool,
    pub log_level: LogLevel,
    /// `--scan`: a laser and TF instead of `pose`, `odom` and `obstacles`.
    pub laser: Option<LaserSetup>,
}

/// The simulated laser and the seed of its noise.
#[derive(Debug, Clone, Copy)]
pub struct LaserSetup {
    pub params: crate::world::laser::LaserParams,
    pub seed: u64,
}

/// The laser's and TF's publishers (`--scan`).
struct ScanIo {
    laser: LaserSetup,
    tf: Publisher<TFMessage>,
    tf_static: Publisher<TFMessage>,
    scan: Publisher<LaserScan>,
    rng: std::sync::Mutex<crate::rng::Rng>,
}

/// How long a run lasts and how it paces itself.
#[derive(Debug, Clone, Copy)]
pub struct RunLimits {
    /// End when the goal is reached or a collision happens (the demo); otherwise keep
    /// publishing and wait for a new goal (`reflex-nav sim`).
    pub end_on_outcome: bool,
    /// End as a timeout after this many steps (or cmd_vel ticks).
    pub max_steps: usize,
    /// cmd_vel mode: integration rate; step mode: how often the state is published again
    /// while no step comes (a heartbeat that also covers a lost best-effort message).
    pub rate_hz: f64,
    /// Give up when nothing moved the robot for this long (wall clock, s); 0: never.
    pub idle_timeout_s: f64,
}

/// The simulator's DDS side.
pub struct SimNode {
    _ctx: Context,
    node: Node,
    log: Logger,
    setup: SimSetup,
    pose: Publisher<PoseStamped>,
    odom: Publisher<Odometry>,
    obstacles: Publisher<CircleObstacleArray>,
    goal: Publisher<PoseStamped>,
    plan: Publisher<Path>,
    clock: Option<Publisher<Clock>>,
    step: Subscription<StepCommand>,
    cmd_vel: Subscription<Twist>,
    goal_in: Subscription<PoseStamped>,
    recorder: Option<std::sync::Mutex<Box<dyn Recorder>>>,
    scan_io: Option<ScanIo>,
}

fn publish<M: RosMessage>(p: &Publisher<M>, m: M, what: &str, log: &Logger) {
    if let Err(e) = p.publish(m) {
        log.log(LogLevel::Warn, &format!("cannot publish {what}: {e}"));
    }
}

impl SimNode {
    /// Joins the domain and creates the simulator's topics.
    pub fn new(setup: SimSetup) -> Result<SimNode, SimError> {
        let names = setup.names.clone();
        let (ctx, mut node, log) = join(setup.domain_id, &names, setup.log_level)?;
        let pose = advertise(&mut node, &names, "pose", reliable(5))?;
        let odom = advertise(&mut node, &names, "odom", reliable(5))?;
        let obstacles = advertise(&mut node, &names, "obstacles", reliable(5))?;
        let goal = advertise(&mut node, &names, "goal_pose", reliable(5))?;
        let plan = advertise(&mut node, &names, "plan", reliable(1))?;
        let clock = if setup.clock {
            Some(advertise(&mut node, &names, "/clock", reliable(1))?)
        } else {
            None
        };
        let step = subscribe(&mut node, &names, "step", reliable(10))?;
        let cmd_vel = subscribe(&mut node, &names, "cmd_vel", reliable(10))?;
        let goal_in = subscribe(&mut node, &names, "goal_pose", reliable(5))?;
        let scan_io = match setup.laser {
            Some(laser) => Some(ScanIo {
                laser,
                tf: advertise(&mut node, &names, "/tf", tf_qos(false))?,
                tf_static: advertise(&mut node, &names, "/tf_static", tf_qos(true))?,
                scan: advertise(&mut node, &names, "scan", reliable(5))?,
                rng: std::sync::Mutex::new(crate::rng::seeded(laser.seed)),
            }),
            None => None,
        };
        let spinner = node.spinner().map_err(dds("spinner"))?;
        smol::spawn(spinner.spin()).detach();
        Ok(SimNode {
            _ctx: ctx,
            node,
            log,
            setup,
            pose,
            odom,
            obstacles,
            goal,
            plan,
            clock,
            step,
            cmd_vel,
            goal_in,
            recorder: None,
            scan_io,
        })
    }

    /// Records the simulator's traffic from now on.
    pub fn set_recorder(&mut self, r: Box<dyn Recorder>) {
        self.recorder = Some(std::sync::Mutex::new(r));
    }

    /// Hands a message to the recorder, if any.
    fn tap<M: RosMessage>(&self, name: &str, m: &M) {
        // The writers' QoS depths (the node's for `step` and `cmd_vel`).
        let depth = match name {
            "step" | "cmd_vel" => 10,
            "plan" | "/clock" => 1,
            "/tf" | "/tf_static" => 100,
            _ => 5,
        };
        let Some(r) = &self.recorder else { return };
        let topic = match self.setup.names.resolve(name) {
            Ok(t) => t,
            Err(_) => name.to_string(),
        };
        match (cdr_bytes(m), r.lock()) {
            (Ok(bytes), Ok(mut rec)) => {
                rec.record(&topic, &M::type_name(), depth, now_ns(), &bytes)
            }
            (Err(e), _) => self
                .log
                .log(LogLevel::Warn, &format!("cannot record {topic}: {e}")),
            (_, Err(_)) => {}
        }
    }

    fn send<M: RosMessage>(&self, p: &Publisher<M>, m: M, name: &str) {
        self.tap(name, &m);
        publish(p, m, name, &self.log);
    }

    /// Logs on the terminal and `/rosout`.
    pub fn info(&self, msg: &str) {
        self.log.log(LogLevel::Info, msg);
    }

    fn publish_state(&self, logic: &mut SimLogic) {
        if let Some(io) = &self.scan_io {
            return self.publish_tf_and_scan(io, logic);
        }
        let s = logic.state_messages();
        // Obstacles first: the node decides on the pose with the obstacles it has.
        self.send(&self.obstacles, s.obstacles, "obstacles");
        if let Some(c) = &self.clock {
            self.send(c, s.clock, "/clock");
        }
        if self.setup.publish_pose {
            self.send(&self.pose, s.pose, "pose");
        }
        if self.setup.publish_odom {
            self.send(&self.odom, s.odom, "odom");
        }
    }

    /// `--scan`: the state as TF (odom → base_link) and a scan, stamped now; `/tf_static`
    /// (transient local) with the first state of a run.
    fn publish_tf_and_scan(&self, io: &ScanIo, logic: &mut SimLogic) {
        logic.restamp(now_s());
        let s = logic.state_messages();
        let base = logic.settings().base_frame_id.clone();
        let (tf, scan) = match io.rng.lock() {
            Ok(mut rng) => tf_and_scan(&s, &logic.world, &base, &io.laser.params, &mut rng),
            Err(_) => return,
        };
        if let Some(c) = &self.clock {
            self.send(c, s.clock, "/clock");
        }
        self.send(&io.tf, tf, "/tf");
        self.send(&io.scan, scan, "scan");
    }

    fn publish_static_tf(&self, logic: &SimLogic) {
        if let Some(io) = &self.scan_io {
            let st = logic.settings();
            let msg = static_tf(
                &st.frame_id,
                &st.base_frame_id,
                Time::from_secs_f64(now_s()),
            );
            self.send(&io.tf_static, msg, "/tf_static");
        }
    }

    fn publish_goal(&self, logic: &SimLogic) {
        if logic.settings().planner.is_some() {
            self.send(&self.plan, logic.plan_message(), "plan");
        } else {
            self.send(&self.goal, logic.goal_message(), "goal_pose");
        }
    }

    fn report_collision(&self, logic: &SimLogic, from: crate::world::geometry::Point) {
        let why = match logic.summary().collision_at {
            Some(to) => collision_cause(
                from,
                to,
                logic.world.obstacles(),
                &logic.world.workspace.room,
            ),
            None => "collision".into(),
        };
        self.log.log(
            LogLevel::Warn,
            &format!("COLLISION: {why}; the robot stops until a new goal"),
        );
    }

    /// The episode's summary on reaching the goal.
    fn report_goal(&self, logic: &SimLogic) {
        let s = logic.summary();
        self.info(&format!(
            "goal reached in {} steps, length {:.3} ({:.3} × the straight line), min clearance {:.3}",
            s.steps,
            s.length,
            s.length_ratio(),
            s.min_clearance
        ));
    }

    /// Runs the current episode of `logic` (its start and goal set): publishes the goal or
    /// plan until the node follows it, the state after every motion, and moves the robot
    /// by the node's steps or twists. Returns when the episode ends (`end_on_outcome`), at
    /// `max_steps`, or when `stop` yields.
    pub fn run(
        &self,
        logic: &mut SimLogic,
        limits: RunLimits,
        stop: &smol::channel::Receiver<()>,
    ) -> Result<(), SimError> {
        let tick = Duration::from_secs_f64(1.0 / limits.rate_hz);
        smol::block_on(async {
            let step_s = self.step.async_stream();
            let cmd_s = self.cmd_vel.async_stream();
            let goal_s = self.goal_in.async_stream();
            let mut timer = StreamExt::fuse(smol::Timer::interval(tick));
            let stop_f = stop.recv().fuse();
            futures::pin_mut!(step_s, cmd_s, goal_s, stop_f);
            let mut ep = Episode::begin(self, logic, limits);
            loop {
                let flow = futures::select! {
                    m = step_s.select_next_some() => ep.read("step", m, Episode::on_step),
                    m = cmd_s.select_next_some() => ep.read("cmd_vel", m, Episode::on_cmd_vel),
                    m = goal_s.select_next_some() => ep.read("goal_pose", m, Episode::on_goal),
                    _ = timer.select_next_some() => ep.on_tick(),
                    _ = stop_f => return Err(SimError::Interrupted),
                };
                if ep.after(flow)? == Flow::Over {
                    return Ok(());
                }
            }
        })
    }

    /// Calls a node's service (`service`, e.g. `/reflex_nav/set_learning`, of type
    /// `pkg/srv/ty`) in rmw_fastrtps' mapping, waiting up to `timeout` for the answer.
    ///
    /// The reply path may be discovered after the request path, so the request is sent
    /// again every [`CALL_RETRY`] until answered (the node's services are idempotent); a
    /// reply to any of the requests sent is the answer. (ros2-client's `async_call_service`
    /// waits for its own request's reply only and drops the others it reads, so retrying with
    /// it lost a first reply that came after the retry.)
    pub fn call<Req, Resp>(
        &mut self,
        service: &str,
        (pkg, ty): (&str, &str),
        request: Req,
        timeout: Duration,
    ) -> Result<Resp, SimError>
    where
        Req: ros2_client::Message + Clone + 'static,
        Resp: ros2_client::Message + 'static,
    {
        let name = Name::parse(service).map_err(dds(service))?;
        let client = self
            .node
            .create_client::<Req, Resp>(
                ServiceMapping::Enhanced,
                &name,
                &ServiceTypeName::new(pkg, ty),
                reliable(10),
                reliable(10),
            )
            .map_err(dds(service))?;
        let svc = service.to_string();
        let fail = |e: String| SimError::Service(svc.clone(), e);
        smol::block_on(async {
            let answer = async {
                client.wait_for_service(&self.node).await;
                let mut sent = Vec::new();
                let mut last_sent: Option<Instant> = None;
                loop {
                    if last_sent.is_none_or(|t| t.elapsed() >= CALL_RETRY) {
                        let id = client.async_send_request(request.clone()).await;
                        sent.push(id.map_err(|e| fail(format!("{e:?}")))?);
                        last_sent = Some(Instant::now());
                    }
                    while let Some((id, reply)) = client
                        .receive_response()
                        .map_err(|e| fail(format!("{e:?}")))?
                    {
                        if sent.contains(&id) {
                            return Ok(reply);
                        }
                    }
                    smol::Timer::after(CALL_POLL).await;
                }
            };
            let give_up = smol::Timer::after(timeout);
            futures::select! {
                r = Box::pin(answer).fuse() => r,
                _ = FutureExt::fuse(give_up) => Err(fail(format!("no answer within {timeout:?}"))),
            }
        })
    }

    /// `~/set_learning` (std_srvs/SetBool) of the node at `service`.
    pub fn set_learning(
        &mut self,
        service: &str,
        on: bool,
        timeout: Duration,
    ) -> Result<String, SimError> {
        let a: SuccessResponse = self.call(
            service,
            ("std_srvs", "SetBool"),
            SetBoolRequest { data: on },
            timeout,
        )?;
        if a.success {
            Ok(a.message)
        } else {
            Err(SimError::Service(service.into(), a.message))
        }
    }

    /// `~/save_model` (std_srvs/Trigger) of the node at `service`: the path it wrote.
    pub fn save_model(&mut self, service: &str, timeout: Duration) -> Result<String, SimError> {
        let a: SuccessResponse = self.call(
            service,
            ("std_srvs", "Trigger"),
            TriggerRequest::default(),
            timeout,
        )?;
        if a.success {
            Ok(a.message)
        } else {
            Err(SimError::Service(service.into(), a.message))
        }
    }
}

/// How often the goal (or plan) goes out again until the node follows it.
const GOAL_EVERY: Duration = Duration::from_millis(200);

/// How long an ended episode waits for the node to answer its last state.
const DRAIN_FOR: Duration = Duration::from_millis(500);

/// What one event of an episode's loop led to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Flow {
    Idle,
    /// The robot moved: the state goes out again.
    Moved,
    /// The episode is over (the node has seen its end).
    Over,
}

impl Flow {
    fn moved_if(moved: bool) -> Flow {
        if moved { Flow::Moved } else { Flow::Idle }
    }
}

/// One episode of [`SimNode::run`]: the simulator, the logic it drives, and the loop's
/// state (when the goal and the state last went out, when the robot last moved, the node's
/// last word, whether the outcome was reported, the drain after the end).
struct Episode<'a> {
    sim: &'a SimNode,
    logic: &'a mut SimLogic,
    limits: RunLimits,
    mode: SimMode,
    /// The state's publishing period (cmd_vel mode: the integration period).
    tick: Duration,
    last_goal_pub: Option<Instant>,
    last_state_pub: Instant,
    last_motion: Instant,
    /// A hold's reason, for the error when the node goes silent.
    last_word: String,
    reported_outcome: bool,
    /// Set when the episode ended: wait (briefly) for the node to see the last state.
    draining: Option<Instant>,
}

impl<'a> Episode<'a> {
    /// Starts the episode: `/tf_static` (`--scan`), the goal or plan, the first state.
    fn begin(sim: &'a SimNode, logic: &'a mut SimLogic, limits: RunLimits) -> Episode<'a> {
        let now = Instant::now();
        let mut ep = Episode {
            sim,
            mode: logic.settings().mode,
            logic,
            limits,
            tick: Duration::from_secs_f64(1.0 / limits.rate_hz),
            last_goal_pub: None,
            last_state_pub: now,
            last_motion: now,
            last_word: String::from("nothing yet"),
            reported_outcome: false,
            draining: None,
        };
        ep.sim.publish_static_tf(ep.logic);
        ep.publish_goal();
        ep.sim.publish_state(ep.logic);
        ep
    }

    /// A message from a subscription, handed `on`; an unreadable one is logged.
    fn read<M, I, E: std::fmt::Display>(
        &mut self,
        what: &str,
        m: Result<(M, I), E>,
        on: fn(&mut Self, M) -> Flow,
    ) -> Flow {
        match m {
            Ok((msg, _)) => on(self, msg),
            Err(e) => {
                let text = format!("unreadable {what} message: {e}");
                self.sim.log.log(LogLevel::Warn, &text);
                Flow::Idle
            }
        }
    }

    /// A `step` of the node: taken, or after the end, the node's answer to the last state.
    fn on_step(&mut self, step: StepCommand) -> Flow {
        self.sim.tap("step", &step);
        if self.draining.is_none() {
            Flow::moved_if(self.take_step(&step))
        } else if self.logic.answers_last_state(&step) {
            // The node has seen the end (and learnt from the last step).
            Flow::Over
        } else {
            Flow::Idle
        }
    }

    /// Moves the robot by a step of the node; true if it moved. A collision is reported
    /// (unless the episode's outcome was already); a hold's reason becomes the last word.
    fn take_step(&mut self, step: &StepCommand) -> bool {
        let from = self.logic.world.position;
        match self.logic.on_step(step) {
            StepVerdict::Applied(e) => {
                if e == Event::Collision && !self.reported_outcome {
                    self.sim.report_collision(self.logic, from);
                }
                return true;
            }
            StepVerdict::Halt { reason, .. } => self.last_word = reason,
            StepVerdict::Rejected(why) => {
                let text = format!("ignored a step: {why}");
                self.sim.log.log(LogLevel::Warn, &text);
            }
            StepVerdict::Stale
            | StepVerdict::OtherGoal
            | StepVerdict::NotDriving
            | StepVerdict::Ended => {}
        }
        false
    }

    /// A `cmd_vel` of the node: recorded; in cmd_vel mode, the twist to integrate.
    fn on_cmd_vel(&mut self, t: Twist) -> Flow {
        self.sim.tap("cmd_vel", &t);
        if self.mode == SimMode::CmdVel
            && let TwistVerdict::Rejected(why) = self.logic.on_twist(&t, now_s())
        {
            let text = format!("ignored cmd_vel: {why}");
            self.sim.log.log(LogLevel::Warn, &text);
        }
        Flow::Idle
    }

    /// A `goal_pose` from outside: a new goal starts a new outcome.
    fn on_goal(&mut self, g: PoseStamped) -> Flow {
        match self.logic.on_goal(&g) {
            Ok(true) => {
                let (x, y) = (g.pose.position.x, g.pose.position.y);
                self.sim
                    .info(&format!("new goal ({x:.3}, {y:.3}) from goal_pose"));
                self.reported_outcome = false;
                self.last_goal_pub = None;
                if self.logic.settings().planner.is_some() {
                    self.publish_goal();
                }
            }
            Ok(false) => {}
            Err(why) => {
                let text = format!("ignored a goal: {why}");
                self.sim.log.log(LogLevel::Warn, &text);
            }
        }
        Flow::Idle
    }

    /// The timer: cmd_vel mode integrates; step mode ends a drain that is over, or
    /// publishes the state again (the heartbeat); the goal again until the node follows it.
    fn on_tick(&mut self) -> Flow {
        let flow = if self.mode == SimMode::CmdVel {
            self.integrate()
        } else if self.draining.is_some_and(|t| t.elapsed() >= DRAIN_FOR) {
            return Flow::Over;
        } else {
            if self.draining.is_none() && self.last_state_pub.elapsed() >= self.tick {
                self.publish_state();
            }
            Flow::Idle
        };
        if !self.logic.goal_confirmed()
            && self
                .last_goal_pub
                .is_some_and(|t| t.elapsed() >= GOAL_EVERY)
        {
            self.publish_goal();
        }
        flow
    }

    /// cmd_vel mode: the last twist over one tick; a collision is reported.
    fn integrate(&mut self) -> Flow {
        let from = self.logic.world.position;
        let was = self.logic.outcome();
        let e = self.logic.tick_cmd_vel(1.0 / self.limits.rate_hz, now_s());
        if was.is_none() && e == Event::Collision {
            self.sim.report_collision(self.logic, from);
        }
        Flow::moved_if(was.is_none())
    }

    /// After each event: the state out again if the robot moved, the outcome reported
    /// once, the drain begun at the end or at the step limit; an error if the node has
    /// not moved the robot for too long.
    fn after(&mut self, flow: Flow) -> Result<Flow, SimError> {
        match flow {
            Flow::Over => return Ok(flow),
            Flow::Moved => self.moved(),
            Flow::Idle => {}
        }
        self.note_outcome();
        self.drain_at_step_limit();
        self.check_idle()?;
        Ok(flow)
    }

    /// The robot moved: a moving goal and the state go out again.
    fn moved(&mut self) {
        self.last_motion = Instant::now();
        if self.logic.goal_moved() && self.logic.settings().planner.is_none() {
            self.sim.publish_goal(self.logic);
        }
        self.publish_state();
    }

    /// The outcome, once: the goal's summary on the terminal, and the drain begins.
    fn note_outcome(&mut self) {
        if let Some(o) = self.logic.outcome()
            && !self.reported_outcome
        {
            self.reported_outcome = true;
            if o == Outcome::Goal {
                self.sim.report_goal(self.logic);
            }
            if self.limits.end_on_outcome {
                self.draining = Some(Instant::now());
            }
        }
    }

    /// At the step limit the node must see the last state too before the next episode's
    /// goal: it ends its own episode there (its step limit) and learns from it; a new goal
    /// first would interrupt it, and nothing would be learnt.
    fn drain_at_step_limit(&mut self) {
        if self.limits.end_on_outcome
            && self.logic.outcome().is_none()
            && self.draining.is_none()
            && self.logic.summary().steps >= self.limits.max_steps
        {
            self.draining = Some(Instant::now());
        }
    }

    /// Gives up when nothing moved the robot for `idle_timeout_s` before the outcome.
    fn check_idle(&self) -> Result<(), SimError> {
        let idle = self.last_motion.elapsed().as_secs_f64();
        if self.limits.idle_timeout_s > 0.0
            && idle > self.limits.idle_timeout_s
            && self.logic.outcome().is_none()
        {
            return Err(SimError::NoResponse(idle, self.last_word.clone()));
        }
        Ok(())
    }

    fn publish_goal(&mut self) {
        self.sim.publish_goal(self.logic);
        self.last_goal_pub = Some(Instant::now());
    }

    fn publish_state(&mut self) {
        self.sim.publish_state(self.logic);
        self.last_state_pub = Instant::now();
    }
}
