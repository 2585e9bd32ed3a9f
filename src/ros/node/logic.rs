//! The node's behaviour without DDS: messages in, step commands and twists out.
//!
//! [`NodeLogic`] holds the last good inputs (goal or plan, pose, obstacles), the path-finder
//! ([`Agent`]) and the mode. The DDS task feeds it messages and calls [`NodeLogic::tick`] on
//! every new pose and on a watchdog timer at `control_rate_hz`; at most one command goes
//! out per control period. Time is passed in (seconds), so tests are exact.
//!
//! Each step: the five signals of the robot's situation (eqs. 2, 28–40), the step from the
//! deterministic units (or the stochastic ones while learning, eqs. 7–10), the step's
//! reinforcement once the next pose shows where the robot went (eqs. 5–6, D6), and while
//! learning the AS rule (eq. 11) and the critic (eq. 15) on it.

use super::params::{Drive, NodeParams, ParamError, ParamValue};
use crate::pathfinder::agent::{Agent, Decision};
use crate::pathfinder::escape::{Escape, EscapeAction, EscapeParams};
use crate::pathfinder::output::StepBound;
use crate::pathfinder::reinforcement::reinforce;
use crate::rng::{self, Rng};
pub use crate::robot::motion::wrap_angle;
use crate::robot::shielded_command;
use crate::ros::wire::adapters::{self, InputError, PoseUnits};
use crate::ros::wire::messages::{self as m, LearningEvent, StepCommand, Twist};
use crate::training::model::Model;
use crate::training::online_learning::{OnlineLearner, Phase};
use crate::world::geometry::{Circle, Point, Room};
use crate::world::planner::Subgoals;
use crate::world::scene::{Obstacles, Scene};
use crate::world::simulated_world::Velocity;
use shielding::ShieldAction;
pub use shielding::{ShieldVerdict, VerdictKind};
use std::collections::BTreeMap;
use std::path::PathBuf;

mod final_approach;
mod goal_hooks;
pub use goal_hooks::PathTracking;
mod shielding;
mod sources;
mod visible;
pub use visible::Health;

/// Shortest interval between two reports of rejected messages on one topic (s).
pub const REJECT_REPORT_PERIOD_S: f64 = 1.0;

/// While the robot is held (stopped, goal reached) and no new pose comes in, the same
/// hold is repeated at most this often (s), not at the full control rate.
pub const HOLD_REPEAT_PERIOD_S: f64 = 1.0;

/// The reason of a learning node's steps after an episode ended at the step limit or by the
/// shield: the best model drives, without learning, until a new goal.
pub const AFTER_EPISODE_REASON: &str =
    "on-line learning: the episode ended; the best model drives until a new goal";

/// The reason of the step the node sends as it shuts down.
pub const SHUTDOWN_REASON: &str = "node shutting down";

/// What one tick publishes.
#[derive(Debug, Clone, PartialEq)]
pub struct Output {
    pub step: StepCommand,
    /// In the robot's base frame; zero whenever the robot must not move.
    pub twist: Twist,
    /// Set on ticks that learned from the previous step.
    pub learning: Option<LearningEvent>,
}

/// A message that was not used, and whether to report it now (throttled per topic).
#[derive(Debug, Clone, PartialEq)]
pub struct Rejection {
    pub topic: &'static str,
    pub error: InputError,
    /// Messages rejected on this topic so far.
    pub count: u64,
    pub report: bool,
}

impl std::fmt::Display for Rejection {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "rejected a message on `{}`: {} ({} rejected so far)",
            self.topic, self.error, self.count
        )
    }
}

/// Why no step is decided from the inputs.
enum Hold {
    /// Stop the robot: (mode, reason).
    Stop(u8, String),
    /// No new pose since the last step.
    Unchanged,
}

#[derive(Debug, Clone)]
struct Received<T> {
    value: T,
    at: f64,
}

/// Where a step is decided from (metres for `pose` and `obstacles_m`, workspace units for
/// the rest). The obstacles are grown by the robot's body (configuration space).
struct Here<'a> {
    now: f64,
    pose: &'a PoseUnits,
    robot: Point,
    subgoal: Point,
    goal: Point,
    obstacles: Scene<'a>,
    obstacles_m: Scene<'a>,
    /// Why the robot counts as stuck (`stuck_timeout_s`), if it does.
    stuck: Option<String>,
}

/// The previous step, kept until the next pose tells where it led.
#[derive(Debug, Clone)]
struct Previous {
    /// Workspace units.
    from: Point,
    goal: Point,
    decision: Decision,
    learning: bool,
    /// The path-finder's own target (workspace units) when the shield changed its step:
    /// learning judges the step it proposed (`online_learning`'s module doc).
    proposed: Option<Point>,
    /// The shield slid the step (`proposed` is then set): the robot went where the
    /// path-finder did not ask, and the episode's goal is not its own.
    slid: bool,
}

#[derive(Debug, Clone, Default)]
struct RejectCount {
    count: u64,
    last_report: Option<f64>,
}

/// The pure node.
#[derive(Debug, Clone)]
pub struct NodeLogic {
    params: NodeParams,
    /// Shared: the logic is cloned for parameter trials and the panic guard.
    model: std::sync::Arc<Model>,
    agent: Agent,
    rng: Rng,
    /// The goal or plan: waypoints in metres, followed in order; the last is the goal.
    plan: Option<Subgoals>,
    /// Metres.
    pose: Option<Received<PoseUnits>>,
    /// Metres.
    obstacles: Option<Received<Vec<Circle>>>,
    pose_seq: u64,
    used_pose_seq: u64,
    last_output_at: Option<f64>,
    /// The last hold published: (mode, reason without numbers, pose_seq, time).
    last_hold: Option<(u8, String, u64, f64)>,
    previous: Option<Previous>,
    /// Set by a collision while learning; cleared by a new goal.
    halted: Option<String>,
    goal_reached: bool,
    /// The pose used last was answered "goal reached" by the latch alone, away from the
    /// goal (the robot was moved: a new episode's start heard before its goal).
    latched_away: bool,
    /// (best distance to the subgoal in metres, when it was reached).
    progress: Option<(f64, f64)>,
    rejections: BTreeMap<&'static str, RejectCount>,
    learning_steps: u64,
    last_z: f64,
    /// Why the pose cannot be had from TF (`pose_source: tf`), until it can.
    tf_hold: Option<String>,
    /// Metres, `frame_id`: the circles and walls of the last scan, tracked
    /// (`obstacle_source` with `scan`).
    scan_obstacles: Option<Received<Obstacles>>,
    /// Metres, `frame_id`: the circles and walls of the last occupancy grid
    /// (`obstacle_source` with `costmap`).
    costmap_obstacles: Option<Received<Obstacles>>,
    /// While learning: Fig. 5 across episodes (`online_learning`); holds the best model.
    online: Option<OnlineLearner>,
    /// Since when the safety shield has held the robot (None: not held).
    blocked_since: Option<f64>,
    /// The base's velocity (robot frame) measured by `odom`'s twist.
    measured: Option<Received<Velocity>>,
    /// The twist of the last output (robot frame): the current velocity when no fresh
    /// measured one is at hand.
    last_command: Velocity,
    /// With `use_sim_time`: the first tick (the first `/clock`) has happened.
    clock_started: bool,
    /// The escape's memory (workspace units) and the subgoal it is for.
    escape: Option<(Escape, Point)>,
    /// The last step was the escape's, not the path-finder's.
    escaping: bool,
    /// A FollowPath goal's last pose and goal checker (None: the model's `goal_epsilon`).
    final_goal: Option<final_approach::FinalGoal>,
    /// The last good `speed_limit` (None: none heard).
    speed_limit: Option<crate::robot::speed_limit::SpeedLimit>,
    /// When the goal or plan was last accepted (s).
    plan_at: Option<f64>,
    /// What the shield did to the last step decided (None: no step was decided).
    shield_verdict: Option<ShieldVerdict>,
}

impl NodeLogic {
    /// A node driving `model` with `params` (whose `version`, when set, replaces the model's
    /// learning-rule version).
    pub fn new(params: NodeParams, model: Model) -> NodeLogic {
        let mut agent = model.to_agent();
        if let Some(v) = params.version {
            agent.version = v;
        }
        let rng = rng::seeded(params.seed);
        NodeLogic {
            params,
            model: std::sync::Arc::new(model),
            agent,
            rng,
            plan: None,
            pose: None,
            obstacles: None,
            pose_seq: 0,
            used_pose_seq: 0,
            last_output_at: None,
            last_hold: None,
            previous: None,
            halted: None,
            goal_reached: false,
            latched_away: false,
            progress: None,
            escape: None,
            escaping: false,
            rejections: BTreeMap::new(),
            learning_steps: 0,
            last_z: 0.0,
            tf_hold: None,
            scan_obstacles: None,
            costmap_obstacles: None,
            online: None,
            blocked_since: None,
            measured: None,
            last_command: Velocity::default(),
            clock_started: false,
            final_goal: None,
            speed_limit: None,
            plan_at: None,
            shield_verdict: None,
        }
        .with_learner()
    }

    /// Starts the on-line learner when learning is on (from the start or switched on).
    fn with_learner(mut self) -> NodeLogic {
        if self.params.learning && self.online.is_none() {
            let config = self.params.online_config();
            self.online = Some(OnlineLearner::new(self.agent.clone(), config));
        }
        self
    }

    /// The on-line learner, while learning.
    pub fn online(&self) -> Option<&OnlineLearner> {
        self.online.as_ref()
    }

    pub fn params(&self) -> &NodeParams {
        &self.params
    }

    pub fn agent(&self) -> &Agent {
        &self.agent
    }

    pub fn learning(&self) -> bool {
        self.params.learning
    }

    /// Messages rejected so far on `topic`.
    pub fn rejected(&self, topic: &str) -> u64 {
        self.rejections.get(topic).map_or(0, |r| r.count)
    }

    fn reject(&mut self, topic: &'static str, error: InputError, now: f64) -> Rejection {
        let r = self.rejections.entry(topic).or_default();
        r.count += 1;
        let report = r
            .last_report
            .is_none_or(|t| now - t >= REJECT_REPORT_PERIOD_S);
        if report {
            r.last_report = Some(now);
        }
        Rejection {
            topic,
            error,
            count: r.count,
            report,
        }
    }

    fn set_plan(&mut self, waypoints: Vec<Point>) {
        self.plan = Some(Subgoals::new(waypoints, self.params.subgoal_tolerance));
        self.final_goal = None;
        self.halted = None;
        self.goal_reached = false;
        if std::mem::take(&mut self.latched_away) {
            // That pose is answered again, for the new goal.
            self.used_pose_seq = self.pose_seq.wrapping_sub(1);
        }
        self.progress = None;
        self.previous = None;
        if let Some(l) = &mut self.online {
            l.new_goal();
        }
        self.blocked_since = None;
    }

    /// `goal_pose`: a new goal replaces the goal or plan.
    pub fn on_goal(&mut self, msg: &m::PoseStamped, now: f64) -> Result<(), Rejection> {
        match adapters::pose_stamped(msg, &self.params.frame_id, 1.0, "goal") {
            Ok(g) => {
                self.set_plan(vec![g.position]);
                self.plan_at = Some(now);
                Ok(())
            }
            Err(e) => Err(self.reject("goal_pose", e, now)),
        }
    }

    /// `plan`: waypoints followed in order as subgoals; the last is the goal.
    pub fn on_plan(&mut self, msg: &m::Path, now: f64) -> Result<(), Rejection> {
        match adapters::plan(msg, &self.params.frame_id, 1.0) {
            Ok(w) => {
                self.set_plan(w);
                self.plan_at = Some(now);
                Ok(())
            }
            Err(e) => Err(self.reject("plan", e, now)),
        }
    }

    /// A new pose. The same state heard twice (the same stamp and position on `pose` and on
    /// `odom`, as robots and the simulator publish both) is one pose, not two: answering it
    /// twice would pair a second decision with the first one's outcome while learning.
    fn set_pose(&mut self, p: PoseUnits, now: f64) {
        let repeated = self
            .pose
            .as_ref()
            .is_some_and(|last| last.value.stamp == p.stamp && last.value.position == p.position);
        self.pose = Some(Received { value: p, at: now });
        if !repeated {
            self.pose_seq += 1;
        }
    }

    /// `pose`.
    pub fn on_pose(&mut self, msg: &m::PoseStamped, now: f64) -> Result<(), Rejection> {
        match adapters::pose_stamped(msg, &self.params.frame_id, 1.0, "pose") {
            Ok(p) => {
                self.set_pose(p, now);
                Ok(())
            }
            Err(e) => Err(self.reject("pose", e, now)),
        }
    }

    /// `odom`: its pose, like `pose` (with `pose_source: topic`); its twist (in the base
    /// frame, `child_frame_id`) is the measured velocity the acceleration limits start
    /// from. With `pose_source: tf` only the twist is read: the pose is TF's, and odom's
    /// header frame is then usually `odom`, not `frame_id`.
    pub fn on_odom(&mut self, msg: &m::Odometry, now: f64) -> Result<(), Rejection> {
        let read = if self.pose_from_topics() {
            adapters::odometry(msg, &self.params.frame_id, 1.0).map(Some)
        } else {
            adapters::odometry_twist(msg).map(|_| None)
        };
        match read {
            Ok(pose) => {
                if let Some(p) = pose {
                    self.set_pose(p, now);
                }
                let t = &msg.twist.twist;
                let value = Velocity {
                    vx: t.linear.x,
                    vy: t.linear.y,
                    wz: t.angular.z,
                };
                self.measured = Some(Received { value, at: now });
                Ok(())
            }
            Err(e) => Err(self.reject("odom", e, now)),
        }
    }

    /// A message on `topic` that did not even decode (wrong layout, truncated CDR).
    pub fn on_unreadable(&mut self, topic: &'static str, error: String, now: f64) -> Rejection {
        self.reject(topic, InputError::Unreadable(error), now)
    }

    /// `obstacles`: replaces the obstacle set.
    pub fn on_obstacles(
        &mut self,
        msg: &m::CircleObstacleArray,
        now: f64,
    ) -> Result<(), Rejection> {
        match adapters::obstacles(msg, &self.params.frame_id, 1.0) {
            Ok(o) => {
                self.obstacles = Some(Received { value: o, at: now });
                Ok(())
            }
            Err(e) => Err(self.reject("obstacles", e, now)),
        }
    }

    /// `~/set_learning`: stochastic units and on-line learning on, or back to the
    /// deterministic units (with the weights learned so far). Returns what changed.
    pub fn set_learning(&mut self, on: bool) -> String {
        let was = self.params.learning;
        self.params.learning = on;
        self.previous = None;
        match (was, on) {
            (false, true) => {
                self.learning_steps = 0;
                let config = self.params.online_config();
                self.online = Some(OnlineLearner::new(self.agent.clone(), config));
                format!(
                    "learning on (version {}, Fig. 5 across episodes: deterministic units first, \
                     exploration with sigma from {} only where they fail, the best model kept)",
                    self.agent.version, config.sigma_initial
                )
            }
            (true, false) => {
                let stats = self.online.take().map(|l| {
                    self.agent = l.best().clone();
                    l.stats().clone()
                });
                format!(
                    "learning off after {} steps ({} episodes); deterministic units of the best model",
                    self.learning_steps,
                    stats.map_or(0, |s| s.episodes)
                )
            }
            // A retried call (the simulator's client asks again after 500 ms without a
            // reply) must read as the first answer did: the state, then that it held already.
            (_, true) => format!(
                "learning on (it already was; version {})",
                self.agent.version
            ),
            (_, false) => "learning off (it already was)".into(),
        }
    }

    /// Sets a parameter at run time (the parameter services). Side effects: `learning` as
    /// ~/set_learning; a new `frame_id` drops inputs given in the old frame.
    pub fn set_param(&mut self, name: &str, value: &ParamValue) -> Result<(), ParamError> {
        let old_frame = self.params.frame_id.clone();
        let was_learning = self.params.learning;
        self.params.set(name, value, true)?;
        if self.params.learning != was_learning {
            let on = self.params.learning;
            self.params.learning = was_learning;
            self.set_learning(on);
        }
        if self.params.frame_id != old_frame {
            self.plan = None;
            self.pose = None;
            self.obstacles = None;
            self.scan_obstacles = None;
            self.costmap_obstacles = None;
            self.previous = None;
        }
        Ok(())
    }

    /// `~/save_model`: writes the current weights atomically; returns the path.
    pub fn save_model(&self) -> Result<PathBuf, String> {
        let path = self.params.effective_save_path();
        let mut training = self.model.training.clone();
        training.command = format!("{} + reflex-nav node on-line learning", training.command);
        let agent = self.online.as_ref().map_or(&self.agent, |l| l.best());
        let model = Model::from_agent(agent, self.model.seed, training);
        model.save(&path).map_err(|e| e.to_string())?;
        Ok(path)
    }

    fn period(&self) -> f64 {
        1.0 / self.params.control_rate_hz
    }

    /// A managed node halted (its FollowPath goal ended) says its stop once and then nothing
    /// until the next goal, as controller_server publishes one zero twist when a goal ends:
    /// behavior_server's recoveries (spin, back up) drive on the same `cmd_vel_nav` then,
    /// and a stop per pose would be interleaved with them.
    fn quiet_after_halt(&self) -> bool {
        self.params.managed && self.halted.is_some()
    }

    /// One control tick at time `now` (s). Returns what to publish, if anything: at most
    /// one output per control period; a step only for a pose not used before.
    pub fn tick(&mut self, now: f64) -> Option<Output> {
        self.start_clock(now);
        self.plan.as_ref()?;
        if let Some(t) = self.last_output_at
            && now - t < 0.9 * self.period()
        {
            return None;
        }
        let seq = self.pose_seq;
        let out = self.decide_output(now)?;
        let mode = out.step.mode;
        if mode == StepCommand::MODE_STOPPED || mode == StepCommand::MODE_GOAL_REACHED {
            let cause: String = out
                .step
                .reason
                .chars()
                .filter(|c| !c.is_ascii_digit() && *c != '.')
                .collect();
            let quiet = self.quiet_after_halt();
            if let Some((m, c, s, t)) = &self.last_hold
                && *m == mode
                && *c == cause
                && (*s == seq || quiet)
                && (now - t < HOLD_REPEAT_PERIOD_S || quiet)
            {
                return None;
            }
            self.last_hold = Some((mode, cause, seq, now));
        } else {
            self.last_hold = None;
        }
        self.last_output_at = Some(now);
        self.last_command = Velocity {
            vx: out.twist.linear.x,
            vy: out.twist.linear.y,
            wz: out.twist.angular.z,
        };
        Some(out)
    }

    /// With `use_sim_time` the node's time starts at its first tick, the first `/clock`:
    /// inputs that arrived before it (timed at 0, the time of a clock not yet started) count
    /// as received then. They are the newest the node has, and were sent when the
    /// simulation's time began; timed at 0 the first step called a fresh pose 100 s old.
    fn start_clock(&mut self, now: f64) {
        if !self.params.use_sim_time || std::mem::replace(&mut self.clock_started, true) {
            return;
        }
        let retime = |at: &mut f64| *at = at.max(now);
        self.pose.iter_mut().for_each(|r| retime(&mut r.at));
        self.obstacles.iter_mut().for_each(|r| retime(&mut r.at));
        self.scan_obstacles
            .iter_mut()
            .for_each(|r| retime(&mut r.at));
        self.measured.iter_mut().for_each(|r| retime(&mut r.at));
    }

    /// The base's current velocity (robot frame) at `now`: `odom`'s measured twist while
    /// no older than `pose_timeout_s` (closed loop, as Nav2's velocity smoother), else the
    /// last command sent.
    fn current_velocity(&self, now: f64) -> Velocity {
        match &self.measured {
            Some(m) if now - m.at <= self.params.pose_timeout_s => m.value,
            _ => self.last_command,
        }
    }

    /// What the node sends when it shuts down at `now`: a stopped step with
    /// [`SHUTDOWN_REASON`] and a zero twist (the live node and the replay alike).
    pub fn shutdown_output(&self, now: f64) -> Output {
        let mut step = StepCommand {
            mode: StepCommand::MODE_STOPPED,
            reason: SHUTDOWN_REASON.into(),
            ..Default::default()
        };
        step.header.frame_id = self.params.frame_id.clone();
        step.header.stamp = m::Time::from_secs_f64(now);
        Output {
            step,
            twist: Twist::default(),
            learning: None,
        }
    }

    fn stopped(&self, now: f64, mode: u8, reason: String) -> Output {
        let mut step = self.base_step(now);
        step.mode = mode;
        step.reason = reason;
        Output {
            step,
            twist: Twist::default(),
            learning: None,
        }
    }

    fn base_step(&self, now: f64) -> StepCommand {
        let stamp = self
            .pose
            .as_ref()
            .map_or_else(|| m::Time::from_secs_f64(now), |p| p.value.stamp);
        let mut step = StepCommand {
            header: m::Header {
                stamp,
                frame_id: self.params.frame_id.clone(),
            },
            reinforcement: self.last_z,
            ..Default::default()
        };
        if let Some(p) = &self.plan {
            step.subgoal = adapters::to_point(p.waypoints[p.index], 1.0);
            step.subgoal_index = p.index as u32;
            step.subgoal_count = p.waypoints.len() as u32;
        }
        if let Some(p) = &self.pose {
            step.target = adapters::to_point(p.value.position, 1.0);
        }
        step
    }

    /// The pose and obstacles (metres, as perceived) to decide from, or why not: held (a
    /// reason to stop) or unchanged (no new pose since the last step).
    fn fresh_inputs(&mut self, now: f64) -> Result<(Received<PoseUnits>, Obstacles), Hold> {
        let stop = |reason: String| Hold::Stop(StepCommand::MODE_STOPPED, reason);
        if let Some(reason) = &self.halted {
            return Err(stop(reason.clone()));
        }
        if let Some(reason) = &self.tf_hold {
            self.previous = None;
            return Err(stop(reason.clone()));
        }
        let Some(pose) = self.pose.clone() else {
            return Err(stop(self.no_pose_reason()));
        };
        let age = now - pose.at;
        if age > self.params.pose_timeout_s {
            self.previous = None;
            return Err(stop(format!(
                "pose is {age:.3} s old (pose_timeout_s {})",
                self.params.pose_timeout_s
            )));
        }
        let obstacles_m = match &self.obstacle_input() {
            None if self.params.require_obstacles => {
                return Err(stop(self.no_obstacles_reason()));
            }
            None => Obstacles::default(),
            Some(o) => {
                let oage = now - o.at;
                if self.params.obstacles_timeout_s > 0.0 && oage > self.params.obstacles_timeout_s {
                    return Err(stop(format!(
                        "obstacles are {oage:.3} s old (obstacles_timeout_s {})",
                        self.params.obstacles_timeout_s
                    )));
                }
                o.value.clone()
            }
        };
        if self.pose_seq == self.used_pose_seq {
            return Err(Hold::Unchanged);
        }
        self.used_pose_seq = self.pose_seq;
        Ok((pose, obstacles_m))
    }

    /// Reinforcement of the previous step, seen from where the robot is now (eqs. 5-6), and
    /// learning from it when learning is on; the event to publish. A collision while
    /// learning halts the robot (`halted`) until a new goal.
    fn reinforce_previous(
        &mut self,
        robot: Point,
        obstacles: Scene,
        room: &Room,
        stamp: m::Time,
    ) -> Option<LearningEvent> {
        let u = self.params.units_per_metre;
        let k = self.agent.constants.signals;
        let mut learning_event = None;
        if let Some(prev) = self.previous.take() {
            let made = reinforce(prev.from, robot, prev.goal, obstacles, room, &k);
            self.last_z = made.z;
            if prev.learning
                && self.params.learning
                && let Some(online) = self.online.as_mut()
            {
                // A step the shield changed is learnt as proposed (unless the robot collided
                // all the same, e.g. with an obstacle that moved).
                let proposed = prev.proposed.filter(|_| !made.collision);
                let (outcome, to) = match proposed {
                    Some(p) => (reinforce(prev.from, p, prev.goal, obstacles, room, &k), p),
                    None => (made, robot),
                };
                let report = match proposed {
                    Some(_) => {
                        online.learn_shielded(&prev.decision, &outcome, prev.from, to, prev.slid)
                    }
                    None => online.learn(&prev.decision, &outcome, prev.from, to),
                };
                if report.is_some() {
                    // The robot stands at the episode's end: re-learn there if it failed.
                    online.relearn_pending(&mut self.rng);
                }
                let note = online.take_notes().join("; ");
                let phase = report.as_ref().map(|r| r.phase).or(online.phase());
                self.learning_steps += 1;
                learning_event = Some(LearningEvent {
                    header: m::Header {
                        stamp,
                        frame_id: self.params.frame_id.clone(),
                    },
                    step_index: self.learning_steps,
                    start: adapters::to_point(prev.from, u),
                    end: adapters::to_point(to, u),
                    signals: prev.decision.signals.as_array(),
                    output: prev.decision.output,
                    reinforcement: outcome.z,
                    prediction: prev.decision.z_hat,
                    heuristic_reinforcement: online.last_heuristic_reinforcement(),
                    sigma: online.sigma_of(&prev.decision, phase),
                    clearance: outcome.clearance / u,
                    collision: outcome.collision,
                    goal_reached: outcome.goal_reached,
                    episode: online.episode_index(),
                    phase: phase.map_or("", |p| p.name()).to_string(),
                    note,
                });
                if made.collision {
                    self.halted =
                        Some("collision while learning: stopped until a new goal".to_string());
                }
            }
        }
        learning_event
    }

    fn decide_output(&mut self, now: f64) -> Option<Output> {
        self.shield_verdict = None;
        let (pose, perceived_m) = match self.fresh_inputs(now) {
            Ok(inputs) => inputs,
            Err(Hold::Stop(mode, reason)) => {
                // A hold ends the running learning episode (after a collision none runs).
                if let Some(l) = &mut self.online {
                    l.interrupt();
                }
                return Some(self.stopped(now, mode, reason));
            }
            Err(Hold::Unchanged) => return None,
        };
        let u = self.params.units_per_metre;
        let robot = pose.value.position * u;
        // The body counted once: every obstacle grown by it, the room shrunk by it.
        let obstacles_m = perceived_m.grown_by(self.params.body_radius());
        let obstacles = scaled(&obstacles_m, u);
        let room = self.params.room_units();
        let k = self.agent.constants.signals;

        let learning_event =
            self.reinforce_previous(robot, obstacles.scene(), &room, pose.value.stamp);
        if let Some(reason) = &self.halted {
            let mut out = self.stopped(now, StepCommand::MODE_STOPPED, reason.clone());
            out.learning = learning_event;
            return Some(out);
        }

        // Goal and subgoals.
        let plan = self.plan.as_ref()?;
        let goal = plan.waypoints[plan.waypoints.len() - 1] * u;
        if let Some(mut out) = self.final_approach(&pose.value, now) {
            out.learning = learning_event;
            return Some(out);
        }
        if self.final_goal.is_none()
            && (self.goal_reached || (goal - robot).norm() < k.goal_epsilon)
        {
            self.goal_reached = true;
            self.latched_away = (goal - robot).norm() >= k.goal_epsilon;
            let mut out = self.stopped(
                now,
                StepCommand::MODE_GOAL_REACHED,
                "within goal_epsilon of the goal".into(),
            );
            out.learning = learning_event;
            return Some(out);
        }
        let plan = self.plan.as_mut()?;
        plan.tolerance = self.params.subgoal_tolerance;
        let before = plan.index;
        let subgoal = plan.current(robot / u)? * u;
        let plan_index = plan.index;
        if plan_index != before {
            self.progress = None;
        }

        // No progress towards the subgoal for stuck_timeout_s.
        let dist_m = (subgoal - robot).norm() / u;
        let stuck_for = self.stuck_for(dist_m, now);

        let stuck = (self.params.stuck_timeout_s > 0.0 && stuck_for >= self.params.stuck_timeout_s)
            .then(|| {
                format!(
                    "no progress towards subgoal {} for {stuck_for:.1} s (stuck_timeout_s {})",
                    plan_index, self.params.stuck_timeout_s
                )
            });
        let at = Here {
            now,
            pose: &pose.value,
            robot,
            subgoal,
            goal,
            obstacles: obstacles.scene(),
            obstacles_m: obstacles_m.scene(),
            stuck,
        };
        let mut learning = learning_event;
        let (mut step, mut twist, action) = match self.propose(&at) {
            Ok(s) => s,
            Err(why) => return Some(self.stopped(now, StepCommand::MODE_STOPPED, why)),
        };
        // A shield hold ends a learning episode; the best model takes over from here.
        if action == ShieldAction::Held && self.end_by_hold(robot, pose.value.stamp, &mut learning)
        {
            match self.propose(&at) {
                Ok((s, t, _)) => (step, twist) = (s, t),
                Err(why) => {
                    let mut out = self.stopped(now, StepCommand::MODE_STOPPED, why);
                    out.learning = learning;
                    return Some(out);
                }
            }
        }
        Some(Output {
            step,
            twist,
            learning,
        })
    }

    /// What the model's own step bound (`signals.step_over_clearance`, `slide_at_edge`) did
    /// to `decision`'s step, for its reason; None when it left eqs. 3–4's step alone.
    fn step_bound_note(&self, decision: &Decision) -> Option<String> {
        let share = self.agent.constants.signals.step_over_clearance?;
        let note = match decision.bound {
            StepBound::Kept => return None,
            StepBound::Shortened => format!("model: step shortened to {share} x clearance"),
            StepBound::Slid => "model: step slid along an obstacle's edge".into(),
            StepBound::Held => "model: no step at an obstacle's edge".into(),
        };
        Some(note)
    }

    /// The path-finder's step from `at`, through the shield: the step command, the twist and
    /// what the shield did; or, for a step that is not finite, why the robot is held. Keeps
    /// the decision as `previous` to learn from with the next pose.
    fn propose(&mut self, at: &Here) -> Result<(StepCommand, Twist, ShieldAction), String> {
        let u = self.params.units_per_metre;
        let (decision, learning, phase) =
            self.next_decision(at.robot, at.subgoal, at.goal, at.obstacles);
        // Inputs that are finite but extreme (a radius of 1e300) can overflow the encoding;
        // such a step is never sent.
        if !is_finite(&decision) {
            return Err("the step is not finite (inputs out of range); holding still".into());
        }
        self.previous = Some(Previous {
            from: at.robot,
            goal: at.subgoal,
            decision,
            learning,
            proposed: None,
            slid: false,
        });

        let mut step = self.base_step(at.now);
        step.header.stamp = at.pose.stamp;
        step.target = adapters::to_point(decision.target, u);
        step.displacement = adapters::to_vector(decision.displacement, u);
        step.signals = decision.signals.as_array();
        step.output = decision.output;
        // MODE_LEARNING: stochastic units (exploring); otherwise deterministic units.
        step.mode = if phase == Some(Phase::Stochastic) {
            StepCommand::MODE_LEARNING
        } else {
            StepCommand::MODE_DETERMINISTIC
        };
        if let Some(p) = phase {
            step.reason = format!("on-line learning: {} phase", p.name());
        } else if self.params.learning {
            step.reason = AFTER_EPISODE_REASON.into();
        }
        if let Some(why) = &at.stuck {
            step.mode = StepCommand::MODE_STUCK;
            step.reason = why.clone();
        }
        if self.escaping {
            shielding::append(
                &mut step.reason,
                "escape: following the nearest obstacle's boundary (no progress)".into(),
            );
        }
        if let Some(note) = self.step_bound_note(&decision) {
            shielding::append(&mut step.reason, note);
        }
        let twist = self.twist(
            decision.displacement / u,
            at.pose.yaw,
            self.current_velocity(at.now),
        );
        let (twist, action) = self.shield(
            at.pose.position,
            at.pose.yaw,
            at.obstacles_m,
            &mut step,
            twist,
            at.now,
        );
        if matches!(action, ShieldAction::Changed | ShieldAction::Slid)
            && let Some(p) = self.previous.as_mut()
        {
            p.proposed = Some(decision.target);
            p.slid = action == ShieldAction::Slid;
        }
        Ok((step, twist, action))
    }

    /// The shield held the robot: a running learning episode ends, said in `event` (this
    /// tick's learning event, or a new one for the hold). True if one ended.
    fn end_by_hold(
        &mut self,
        robot: Point,
        stamp: m::Time,
        event: &mut Option<LearningEvent>,
    ) -> bool {
        let u = self.params.units_per_metre;
        let Some(online) = self.online.as_mut().filter(|_| self.params.learning) else {
            return false;
        };
        let Some(phase) = online.phase() else {
            return false;
        };
        let Some(report) = online.hold() else {
            return false;
        };
        let note = online.take_notes().join("; ");
        match event {
            Some(e) if !e.note.is_empty() => e.note = format!("{}; {note}", e.note),
            Some(e) => e.note = note,
            None => {
                *event = Some(LearningEvent {
                    header: m::Header {
                        stamp,
                        frame_id: self.params.frame_id.clone(),
                    },
                    step_index: self.learning_steps,
                    start: adapters::to_point(robot, u),
                    end: adapters::to_point(robot, u),
                    episode: report.index,
                    phase: phase.name().to_string(),
                    note,
                    ..Default::default()
                })
            }
        }
        true
    }

    /// The step: from the on-line learner while learning (its phase), else from the
    /// deterministic units. After a learning episode's step limit the best model drives,
    /// without learning, until a new goal.
    fn next_decision(
        &mut self,
        robot: Point,
        subgoal: Point,
        goal: Point,
        obstacles: Scene,
    ) -> (Decision, bool, Option<Phase>) {
        if let Some(online) = self.online.as_mut().filter(|_| self.params.learning) {
            if let Some(d) = online.decide(robot, subgoal, goal, obstacles, &mut self.rng) {
                return (d, true, online.phase());
            }
            return (online.best().decide(robot, subgoal, obstacles), false, None);
        }
        let mut d = self.agent.decide(robot, subgoal, obstacles);
        self.escaping = false;
        if let Some(step) = self.escape_step(robot, subgoal, obstacles, d.displacement) {
            d.displacement = step;
            d.target = robot + step;
        }
        (d, false, None)
    }

    /// The model's escape (`strategy.escape`, issue 24) on the deterministic step, with
    /// `escape_patience_s` and `stuck`'s clock in ticks: the step to take in place of
    /// `proposed` while following a boundary; None when the escape is off or the
    /// path-finder drives.
    fn escape_step(
        &mut self,
        robot: Point,
        subgoal: Point,
        obstacles: Scene,
        proposed: Point,
    ) -> Option<Point> {
        let model = self.agent.constants.strategy.escape?;
        let params = EscapeParams::in_ticks(
            model,
            self.params.escape_patience_s,
            self.params.control_rate_hz,
        )?;
        let fresh = self
            .escape
            .as_ref()
            .is_none_or(|(e, g)| e.params != params || *g != subgoal);
        if fresh {
            self.escape = Some((Escape::new(params), subgoal));
        }
        let room = self.params.room_units();
        let (e, _) = self.escape.as_mut()?;
        let (step, action) = e.step(robot, subgoal, obstacles, &room, proposed);
        self.escaping = action != EscapeAction::Reflex;
        self.escaping.then_some(step)
    }

    /// How long (s) the robot has made no progress towards the subgoal, now `dist_m` from
    /// it: progress is getting 10 % of `subgoal_tolerance` closer than the best so far.
    fn stuck_for(&mut self, dist_m: f64, now: f64) -> f64 {
        let min_progress_m = 0.1 * self.params.subgoal_tolerance;
        match self.progress {
            Some((best, since)) if dist_m > best - min_progress_m => now - since,
            _ => {
                self.progress = Some((dist_m, now));
                0.0
            }
        }
    }

    /// The twist (robot frame) that tracks the step (m) over one control period
    /// ([`motion`]'s laws), changed from `current` within the acceleration limits.
    fn twist(&self, step_m: Point, yaw: f64, current: Velocity) -> Twist {
        let v = shielded_command::track(&self.command_params(), step_m, yaw, current);
        let mut t = Twist::default();
        (t.linear.x, t.linear.y, t.angular.z) = (v.vx, v.vy, v.wz);
        t
    }
}

/// Obstacles in metres scaled to `u` workspace units per metre.
fn scaled(o: &Obstacles, u: f64) -> Obstacles {
    if u == 1.0 {
        return o.clone();
    }
    Obstacles {
        circles: (o.circles.iter())
            .map(|c| Circle {
                center: c.center * u,
                radius: c.radius * u,
                velocity: c.velocity * u,
            })
            .collect(),
        segments: (o.segments.iter())
            .map(|s| crate::world::segment::Segment {
                a: s.a * u,
                b: s.b * u,
                radius: s.radius * u,
            })
            .collect(),
    }
}

/// Whether every number of a decision is finite (extreme but finite inputs can overflow
/// the encoding; such a step is never sent).
fn is_finite(decision: &Decision) -> bool {
    decision
        .signals
        .as_array()
        .iter()
        .chain(&decision.output)
        .all(|v| v.is_finite())
        && decision
            .displacement
            .iter()
            .chain(decision.target.iter())
            .all(|v| v.is_finite())
}
