//! The simulator's behaviour without DDS: the pure [`World`] behind ROS 2 messages.
//!
//! [`SimLogic`] turns the world's state into the messages a robot publishes (`pose`, `odom`,
//! `obstacles`, `goal_pose`, `plan`, `/clock`) and the node's commands into motion: in step
//! mode a `StepCommand` moves the robot to its target in one step period, as in the paper's
//! simulations (§5); in cmd_vel mode twists are integrated (holonomic or differential
//! drive, `world::Drive`). Obstacles and the goal move with their velocities (Fig. 14).
//!
//! A step is applied only if it was computed from the state the simulator published last
//! (its stamp is that pose's stamp, which is the simulation time of the state) and for the
//! goal or plan of the current episode: late or duplicated steps are ignored, so a run is
//! the same sequence of decisions whatever the network timing.

use crate::pathfinder::paths::Outcome;
use crate::ros::wire::messages::{
    self as m, CircleObstacle, CircleObstacleArray, Header, Odometry, Path, PoseStamped,
    PoseWithCovariance, Quaternion, StepCommand, Time, Twist, TwistWithCovariance, Vector3,
};
use crate::ros::wire::sim_messages::Clock;
use crate::world::geometry::{Circle, Point, Room};
use crate::world::planner::{PlanError, PlannerParams, plan};
use crate::world::simulated_world::{Event, Velocity, World};
use serde::Serialize;

/// How the robot is moved.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SimMode {
    /// To the target of each `step` (reflex_nav_msgs/StepCommand), one step period each.
    Step,
    /// By integrating `cmd_vel` (geometry_msgs/Twist) at the simulator's rate.
    CmdVel,
}

impl std::str::FromStr for SimMode {
    type Err = String;
    fn from_str(s: &str) -> Result<SimMode, String> {
        match s {
            "step" => Ok(SimMode::Step),
            "cmd_vel" => Ok(SimMode::CmdVel),
            _ => Err(format!("mode `{s}`: expected step or cmd_vel")),
        }
    }
}

/// Settings that do not change during a run.
#[derive(Clone, Debug, PartialEq)]
pub struct SimSettings {
    /// Frame of poses, obstacles, goal and plan (REP-105 `map`).
    pub frame_id: String,
    /// The robot's body frame (odometry's child frame).
    pub base_frame_id: String,
    pub mode: SimMode,
    /// Added to the simulation time in stamps: 0 with `/clock` (sim time), the wall-clock
    /// start time otherwise, so that stamps look current to tools on wall time.
    pub stamp_offset_s: f64,
    /// A twist older than this (s, wall clock) no longer moves the robot.
    pub cmd_vel_timeout_s: f64,
    /// When set, goals are reached through the planner's waypoints, published as `plan`.
    pub planner: Option<PlannerParams>,
}

impl Default for SimSettings {
    fn default() -> Self {
        SimSettings {
            frame_id: "map".into(),
            base_frame_id: "base_link".into(),
            mode: SimMode::Step,
            stamp_offset_s: 0.0,
            cmd_vel_timeout_s: 0.5,
            planner: None,
        }
    }
}

/// What became of a `step` message.
#[derive(Clone, Debug, PartialEq)]
pub enum StepVerdict {
    /// The robot moved (or collided trying).
    Applied(Event),
    /// Computed from an older state than the one published last.
    Stale,
    /// For another goal or plan than the current one (e.g. the previous episode's).
    OtherGoal,
    /// A mode in which the robot must not move (stopped, goal reached), with the reason.
    Halt { mode: u8, reason: String },
    /// Not usable: wrong frame or non-finite target.
    Rejected(String),
    /// In cmd_vel mode steps only confirm the goal; the twist moves the robot.
    NotDriving,
    /// The episode has ended (goal or collision): nothing moves until a new one.
    Ended,
}

/// What became of a `cmd_vel` message.
#[derive(Clone, Debug, PartialEq)]
pub enum TwistVerdict {
    Accepted,
    Rejected(String),
}

/// The messages of one published state.
#[derive(Clone, Debug, PartialEq)]
pub struct StateMessages {
    pub pose: PoseStamped,
    pub odom: Odometry,
    pub obstacles: CircleObstacleArray,
    pub clock: Clock,
}

/// One episode (a start, a goal, a path), as the demo reports it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EpisodeSummary {
    pub start: Point,
    pub outcome: Outcome,
    /// Steps applied (step mode) or control ticks integrated (cmd_vel mode).
    pub steps: usize,
    /// Sum of the step lengths, the colliding one included (as `simulator::PathResult`).
    pub length: f64,
    /// Start–goal distance (the goal at the start).
    pub straight: f64,
    /// Smallest step clearance (D6) along the path; 0 on collision.
    pub min_clearance: f64,
    /// Positions, start first.
    pub path: Vec<Point>,
    /// The target of the step that collided.
    pub collision_at: Option<Point>,
    /// The planner's waypoints (the goal alone without a planner).
    pub waypoints: Vec<Point>,
    /// Obstacles at the start and at the end (they differ when they move).
    pub obstacles_start: Vec<Circle>,
    pub obstacles_end: Vec<Circle>,
    pub goal_start: Point,
    pub goal_end: Point,
    /// Steps received in `MODE_LEARNING` (stochastic units: on-line exploration).
    pub exploring_steps: usize,
    /// Steps applied that the node's safety shield changed (reason `shield: ...`).
    pub shield_steps: usize,
    /// Holds of the node's safety shield received (reason `blocked: ...`).
    pub shield_holds: usize,
}

impl EpisodeSummary {
    /// Path length over the straight-line distance (1 for a straight path).
    pub fn length_ratio(&self) -> f64 {
        if self.straight > 0.0 {
            self.length / self.straight
        } else {
            f64::NAN
        }
    }
}

/// Why a collision happened, for the log.
pub fn collision_cause(from: Point, to: Point, obstacles: &[Circle], room: &Room) -> String {
    if let Some((i, o)) = obstacles
        .iter()
        .enumerate()
        .find(|(_, o)| o.segment_clearance(from, to) < 0.0)
    {
        return format!(
            "the step ({:.3}, {:.3}) → ({:.3}, {:.3}) enters obstacle {i} at ({:.3}, {:.3}), radius {:.3}",
            from.x, from.y, to.x, to.y, o.center.x, o.center.y, o.radius
        );
    }
    if !room.contains(to) || room.segment_clearance(from, to).is_none() {
        return format!(
            "the step ({:.3}, {:.3}) → ({:.3}, {:.3}) leaves the room",
            from.x, from.y, to.x, to.y
        );
    }
    format!(
        "the step ({:.3}, {:.3}) → ({:.3}, {:.3}) collided",
        from.x, from.y, to.x, to.y
    )
}

fn finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

fn same_point(a: &m::Point, b: Point) -> bool {
    (a.x - b.x).abs() <= 1e-9 && (a.y - b.y).abs() <= 1e-9
}

/// The simulator without DDS.
#[derive(Clone, Debug)]
pub struct SimLogic {
    pub world: World,
    settings: SimSettings,
    /// The current goal's waypoints; the last is the goal.
    waypoints: Vec<Point>,
    /// Goals published in this episode (the goal may move).
    episode_goals: Vec<Point>,
    /// The stamp of the state published last, and whether a step may still move from it.
    last_stamp: Option<Time>,
    published_stamp: Option<Time>,
    confirmed: bool,
    summary: EpisodeSummary,
    twist: Option<(Velocity, f64)>,
    outcome: Option<Outcome>,
}

impl SimLogic {
    /// A simulator of `world` with the robot where the world has it, heading for its goal.
    pub fn new(world: World, settings: SimSettings) -> Result<SimLogic, PlanError> {
        let start = world.position;
        let goal = world.goal();
        let obstacles = world.obstacles().to_vec();
        let mut s = SimLogic {
            world,
            settings,
            waypoints: vec![goal],
            episode_goals: vec![],
            last_stamp: None,
            published_stamp: None,
            confirmed: false,
            summary: EpisodeSummary {
                start,
                outcome: Outcome::Timeout,
                steps: 0,
                length: 0.0,
                straight: (goal - start).norm(),
                min_clearance: f64::INFINITY,
                path: vec![start],
                collision_at: None,
                waypoints: vec![],
                obstacles_start: obstacles.clone(),
                obstacles_end: obstacles,
                goal_start: goal,
                goal_end: goal,
                exploring_steps: 0,
                shield_steps: 0,
                shield_holds: 0,
            },
            twist: None,
            outcome: None,
        };
        s.start_episode(start, goal)?;
        Ok(s)
    }

    pub fn settings(&self) -> &SimSettings {
        &self.settings
    }

    /// The goal's waypoints (planner subgoals, the goal last).
    pub fn waypoints(&self) -> &[Point] {
        &self.waypoints
    }

    /// Whether the node has shown (in a `step`) that it follows the current goal or plan.
    pub fn goal_confirmed(&self) -> bool {
        self.confirmed
    }

    /// How the episode ended, once it has.
    pub fn outcome(&self) -> Option<Outcome> {
        self.outcome
    }

    fn replan(&mut self, goal: Point) -> Result<(), PlanError> {
        self.waypoints = match &self.settings.planner {
            Some(p) => plan(
                &self.world.workspace.room,
                self.world.scene(),
                self.world.position,
                goal,
                p,
            )?,
            None => vec![goal],
        };
        Ok(())
    }

    /// A new episode: the robot at `start` (collision cleared, time advanced by one step
    /// period so that no earlier step matches), heading for `goal` (through the planner's
    /// waypoints when there is a planner).
    pub fn start_episode(&mut self, start: Point, goal: Point) -> Result<(), PlanError> {
        self.world.reset(start);
        self.world.workspace.goal = goal;
        let d = goal - start;
        if d.norm() > 0.0 {
            self.world.heading = d.y.atan2(d.x);
        }
        self.world.time += self.world.step_period;
        self.replan(goal)?;
        self.episode_goals = vec![goal];
        self.confirmed = false;
        self.twist = None;
        self.outcome = None;
        let obstacles = self.world.obstacles().to_vec();
        self.summary = EpisodeSummary {
            start,
            outcome: Outcome::Timeout,
            steps: 0,
            length: 0.0,
            straight: d.norm(),
            min_clearance: f64::INFINITY,
            path: vec![start],
            collision_at: None,
            waypoints: self.waypoints.clone(),
            obstacles_start: obstacles.clone(),
            obstacles_end: obstacles,
            goal_start: goal,
            goal_end: goal,
            exploring_steps: 0,
            shield_steps: 0,
            shield_holds: 0,
        };
        Ok(())
    }

    /// A goal from outside (e.g. RViz's "2D Goal Pose" on `goal_pose`): the robot heads
    /// there from where it is, and a collision is cleared. Returns false for the goal it
    /// already has (the simulator's own goal message coming back).
    pub fn on_goal(&mut self, msg: &PoseStamped) -> Result<bool, String> {
        self.check_frame(&msg.header)?;
        let p = msg.pose.position;
        if !finite(&[p.x, p.y]) {
            return Err("goal position is not finite".into());
        }
        let goal = Point::new(p.x, p.y);
        if self.episode_goals.iter().any(|g| same_point(&p, *g)) {
            return Ok(false);
        }
        let here = self.world.position;
        self.start_episode(here, goal).map_err(|e| e.to_string())?;
        Ok(true)
    }

    fn check_frame(&self, h: &Header) -> Result<(), String> {
        let got = h.frame_id.trim_start_matches('/');
        let want = self.settings.frame_id.trim_start_matches('/');
        if got == want {
            Ok(())
        } else {
            Err(format!(
                "frame `{got}` is not the simulator's frame `{want}`"
            ))
        }
    }

    fn stamp(&self) -> Time {
        Time::from_secs_f64(self.settings.stamp_offset_s + self.world.time)
    }

    /// Stamps from now on at the wall clock `now` (s) for the current simulation time (a
    /// TF listener judges a transform's age by its stamp); never backwards.
    pub fn restamp(&mut self, now: f64) {
        let offset = now - self.world.time;
        if offset > self.settings.stamp_offset_s {
            self.settings.stamp_offset_s = offset;
        }
    }

    fn header(&self) -> Header {
        Header {
            stamp: self.stamp(),
            frame_id: self.settings.frame_id.clone(),
        }
    }

    /// The messages of the current state; steps computed from them are the ones applied.
    ///
    /// After a collision the robot is shown where the colliding motion ended (inside the
    /// obstacle or beyond the wall), as the paper's path ends: so the node, which judges
    /// each step from the poses it sees (D6), sees the collision and learns from it.
    pub fn state_messages(&mut self) -> StateMessages {
        let header = self.header();
        self.last_stamp = Some(header.stamp);
        self.published_stamp = Some(header.stamp);
        let w = &self.world;
        let shown = match self.outcome {
            Some(Outcome::Collision) => self.summary.collision_at.unwrap_or(w.position),
            _ => w.position,
        };
        let pose = m::Pose {
            position: m::Point {
                x: shown.x,
                y: shown.y,
                z: 0.0,
            },
            orientation: Quaternion::from_yaw(w.heading),
        };
        // Odometry's twist is in the child (body) frame.
        let (s, c) = w.heading.sin_cos();
        let body = Vector3 {
            x: c * w.velocity.x + s * w.velocity.y,
            y: -s * w.velocity.x + c * w.velocity.y,
            z: 0.0,
        };
        let odom = Odometry {
            header: header.clone(),
            child_frame_id: self.settings.base_frame_id.clone(),
            pose: PoseWithCovariance {
                pose,
                covariance: [0.0; 36],
            },
            twist: TwistWithCovariance {
                twist: Twist {
                    linear: body,
                    angular: Vector3 {
                        x: 0.0,
                        y: 0.0,
                        z: w.angular,
                    },
                },
                covariance: [0.0; 36],
            },
        };
        // Velocities per second (the world's are per step period).
        let per_s = 1.0 / w.step_period;
        let obstacles = CircleObstacleArray {
            header: header.clone(),
            obstacles: w
                .obstacles()
                .iter()
                .map(|o| CircleObstacle {
                    center: m::Point {
                        x: o.center.x,
                        y: o.center.y,
                        z: 0.0,
                    },
                    radius: o.radius,
                    velocity: Vector3 {
                        x: o.velocity.x * per_s,
                        y: o.velocity.y * per_s,
                        z: 0.0,
                    },
                })
                .collect(),
        };
        StateMessages {
            pose: PoseStamped {
                header: header.clone(),
                pose,
            },
            odom,
            obstacles,
            clock: Clock {
                clock: header.stamp,
            },
        }
    }

    fn pose_at(&self, p: Point) -> PoseStamped {
        PoseStamped {
            header: self.header(),
            pose: m::Pose {
                position: m::Point {
                    x: p.x,
                    y: p.y,
                    z: 0.0,
                },
                orientation: Quaternion::default(),
            },
        }
    }

    /// `goal_pose`: the goal.
    pub fn goal_message(&self) -> PoseStamped {
        self.pose_at(self.world.goal())
    }

    /// `plan`: the planner's waypoints, the goal last.
    pub fn plan_message(&self) -> Path {
        Path {
            header: self.header(),
            poses: self.waypoints.iter().map(|p| self.pose_at(*p)).collect(),
        }
    }

    /// Whether a step shows the node following the current goal or plan.
    fn follows_current_goal(&self, step: &StepCommand) -> bool {
        let n = self.waypoints.len();
        let i = step.subgoal_index as usize;
        if step.subgoal_count as usize != n || i >= n {
            return false;
        }
        if i + 1 == n {
            self.episode_goals
                .iter()
                .any(|g| same_point(&step.subgoal, *g))
        } else {
            same_point(&step.subgoal, self.waypoints[i])
        }
    }

    /// Whether `step` answers the state published last, for the current goal: the node
    /// has seen it (and learnt from the step that led there).
    pub fn answers_last_state(&self, step: &StepCommand) -> bool {
        self.published_stamp == Some(step.header.stamp) && self.follows_current_goal(step)
    }

    /// `step`: moves the robot to the target (step mode) if the step was computed from the
    /// last published state for the current goal.
    pub fn on_step(&mut self, step: &StepCommand) -> StepVerdict {
        if let Err(e) = self.check_frame(&step.header) {
            return StepVerdict::Rejected(e);
        }
        if !self.follows_current_goal(step) {
            return StepVerdict::OtherGoal;
        }
        self.confirmed = true;
        if self.outcome.is_some() {
            return StepVerdict::Ended;
        }
        let at_a_goal = self
            .episode_goals
            .iter()
            .any(|g| (g - self.world.position).norm() < self.world.goal_epsilon);
        match step.mode {
            StepCommand::MODE_DETERMINISTIC
            | StepCommand::MODE_LEARNING
            | StepCommand::MODE_STUCK => {}
            // A hold of the node's safety shield is a step of zero length (its target is
            // where the robot is): time goes on, as a robot's odometry does, so that the
            // node's stuck report and the step limit end the episode instead of a stall.
            StepCommand::MODE_STOPPED if step.reason.contains("blocked:") => {
                self.summary.shield_holds += 1;
            }
            // A moving goal: the node may judge with the goal message before the last one.
            StepCommand::MODE_GOAL_REACHED if at_a_goal => {
                self.outcome = Some(Outcome::Goal);
                self.summary.outcome = Outcome::Goal;
                return StepVerdict::Applied(Event::GoalReached);
            }
            mode => {
                return StepVerdict::Halt {
                    mode,
                    reason: step.reason.clone(),
                };
            }
        }
        if self.settings.mode == SimMode::CmdVel {
            return StepVerdict::NotDriving;
        }
        if self.last_stamp != Some(step.header.stamp) {
            return StepVerdict::Stale;
        }
        let t = step.target;
        if !finite(&[t.x, t.y]) {
            return StepVerdict::Rejected("step target is not finite".into());
        }
        let target = Point::new(t.x, t.y);
        if step.mode == StepCommand::MODE_LEARNING {
            self.summary.exploring_steps += 1;
        }
        if step.reason.contains("shield:") {
            self.summary.shield_steps += 1;
        }
        let event = self.world.step_to(target);
        self.last_stamp = None;
        self.after_motion(event, target);
        StepVerdict::Applied(event)
    }

    /// `cmd_vel`: the twist that moves the robot from now on (cmd_vel mode).
    pub fn on_twist(&mut self, t: &Twist, now_wall_s: f64) -> TwistVerdict {
        if !finite(&[t.linear.x, t.linear.y, t.angular.z]) {
            return TwistVerdict::Rejected("twist is not finite".into());
        }
        self.twist = Some((
            Velocity {
                vx: t.linear.x,
                vy: t.linear.y,
                wz: t.angular.z,
            },
            now_wall_s,
        ));
        TwistVerdict::Accepted
    }

    /// One control tick of `dt` seconds in cmd_vel mode: integrates the last twist (zero
    /// when it is older than `cmd_vel_timeout_s`) and moves obstacles and goal.
    pub fn tick_cmd_vel(&mut self, dt: f64, now_wall_s: f64) -> Event {
        if let Some(o) = self.outcome {
            return if o == Outcome::Goal {
                Event::GoalReached
            } else {
                Event::Collision
            };
        }
        let cmd = match self.twist {
            Some((v, at)) if now_wall_s - at <= self.settings.cmd_vel_timeout_s => v,
            _ => Velocity::default(),
        };
        let attempted = self.world.position + self.world.displacement(cmd, dt);
        let event = self.world.integrate(cmd, dt);
        let at = if event == Event::Collision {
            attempted
        } else {
            self.world.position
        };
        self.after_motion(event, at);
        event
    }

    fn after_motion(&mut self, event: Event, target: Point) {
        let w = &self.world;
        self.summary.steps += 1;
        self.summary.length = w.travelled;
        self.summary.min_clearance = w.min_clearance;
        self.summary.obstacles_end = w.obstacles().to_vec();
        self.summary.goal_end = w.goal();
        match event {
            Event::Collision => {
                // As the core's paths count it: the colliding step's length too.
                self.summary.length += (target - w.position).norm();
                self.summary.collision_at = Some(target);
                self.outcome = Some(Outcome::Collision);
            }
            Event::GoalReached => {
                self.summary.path.push(w.position);
                self.outcome = Some(Outcome::Goal);
            }
            Event::Moving => self.summary.path.push(w.position),
        }
        if let Some(o) = self.outcome {
            self.summary.outcome = o;
        }
        // A moving goal (Fig. 14B): the goal's waypoint follows it.
        let goal = self.world.goal();
        if let Some(last) = self.waypoints.last_mut()
            && *last != goal
        {
            *last = goal;
            self.episode_goals.push(goal);
            self.summary.waypoints = self.waypoints.clone();
        }
    }

    /// Whether the goal moved in the last motion (it must be published again).
    pub fn goal_moved(&self) -> bool {
        self.world.workspace.goal_velocity != Point::zeros()
    }

    /// The episode so far.
    pub fn summary(&self) -> &EpisodeSummary {
        &self.summary
    }

    /// The episode's summary (a timeout unless the goal or a collision ended it), with the
    /// clearance of a path that never moved reported as 0.
    pub fn finish(&mut self) -> EpisodeSummary {
        let mut s = self.summary.clone();
        if s.min_clearance == f64::INFINITY {
            s.min_clearance = 0.0;
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::simulated_world::Drive;
    use crate::world::workspace::Workspace;

    fn logic(mode: SimMode) -> SimLogic {
        let w = World::new(
            Workspace::paper(),
            Point::new(3.0, 3.0),
            Drive::Holonomic,
            0.1,
            0.05,
        );
        SimLogic::new(
            w,
            SimSettings {
                mode,
                ..Default::default()
            },
        )
        .unwrap_or_else(|e| panic!("{e}"))
    }

    fn step_for(s: &StateMessages, target: Point, goal: Point) -> StepCommand {
        StepCommand {
            header: s.pose.header.clone(),
            target: m::Point {
                x: target.x,
                y: target.y,
                z: 0.0,
            },
            subgoal: m::Point {
                x: goal.x,
                y: goal.y,
                z: 0.0,
            },
            subgoal_index: 0,
            subgoal_count: 1,
            mode: StepCommand::MODE_DETERMINISTIC,
            ..Default::default()
        }
    }

    #[test]
    fn a_step_from_the_last_state_moves_the_robot_once() {
        let mut l = logic(SimMode::Step);
        let goal = Point::new(8.0, 8.0);
        let s = l.state_messages();
        assert_eq!(s.pose.header.frame_id, "map");
        assert_eq!(s.obstacles.obstacles.len(), 3);
        let step = step_for(&s, Point::new(3.5, 3.5), goal);
        assert_eq!(l.on_step(&step), StepVerdict::Applied(Event::Moving));
        assert!(l.goal_confirmed());
        assert_eq!(l.world.position, Point::new(3.5, 3.5));
        // The same step again is stale: the state it was computed from is gone.
        assert_eq!(l.on_step(&step), StepVerdict::Stale);
        let s2 = l.state_messages();
        assert_ne!(s2.pose.header.stamp, s.pose.header.stamp);
        assert_eq!(l.on_step(&step), StepVerdict::Stale, "old stamp");
        assert_eq!(l.summary().steps, 1);
        assert_eq!(
            l.summary().path,
            vec![Point::new(3.0, 3.0), Point::new(3.5, 3.5)]
        );
        // A step for another goal (e.g. the previous episode's) is ignored.
        let other = step_for(&s2, Point::new(4.0, 4.0), Point::new(1.0, 1.0));
        assert_eq!(l.on_step(&other), StepVerdict::OtherGoal);
        // Stopped: the robot stays.
        let mut halt = step_for(&s2, Point::new(4.0, 4.0), goal);
        halt.mode = StepCommand::MODE_STOPPED;
        halt.reason = "pose is old".into();
        assert!(matches!(
            l.on_step(&halt),
            StepVerdict::Halt { mode: 2, .. }
        ));
        let mut foreign = step_for(&s2, Point::new(4.0, 4.0), goal);
        foreign.header.frame_id = "odom".into();
        assert!(matches!(l.on_step(&foreign), StepVerdict::Rejected(_)));
        let mut nan = step_for(&s2, Point::new(4.0, 4.0), goal);
        nan.target.x = f64::NAN;
        assert!(matches!(l.on_step(&nan), StepVerdict::Rejected(_)));
        assert_eq!(l.world.position, Point::new(3.5, 3.5));
    }

    #[test]
    fn collisions_end_the_episode_and_name_the_obstacle() {
        let mut l = logic(SimMode::Step);
        let goal = Point::new(8.0, 8.0);
        let s = l.state_messages();
        let step = step_for(&s, Point::new(6.0, 3.0), goal);
        assert_eq!(l.on_step(&step), StepVerdict::Applied(Event::Collision));
        assert_eq!(l.outcome(), Some(Outcome::Collision));
        let sum = l.finish();
        assert_eq!(sum.outcome, Outcome::Collision);
        assert_eq!(sum.min_clearance, 0.0);
        assert_eq!(sum.length, 3.0, "the colliding step counts, as in the core");
        assert_eq!(sum.collision_at, Some(Point::new(6.0, 3.0)));
        assert_eq!(sum.path, vec![Point::new(3.0, 3.0)], "the robot stayed");
        // It is shown where the colliding step ended, so the node sees the collision.
        let s = l.state_messages();
        assert_eq!((s.pose.pose.position.x, s.pose.pose.position.y), (6.0, 3.0));
        let after = step_for(&s, Point::new(7.0, 3.0), goal);
        assert!(l.answers_last_state(&after));
        assert_eq!(l.on_step(&after), StepVerdict::Ended);
        let why = collision_cause(
            Point::new(3.0, 3.0),
            Point::new(6.0, 3.0),
            l.world.obstacles(),
            &l.world.workspace.room,
        );
        assert!(why.contains("obstacle 2"), "{why}");
        let why = collision_cause(
            Point::new(9.0, 9.0),
            Point::new(10.5, 9.0),
            l.world.obstacles(),
            &l.world.workspace.room,
        );
        assert!(why.contains("leaves the room"), "{why}");
        // A new episode clears it.
        l.start_episode(Point::new(1.0, 9.0), goal)
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(l.outcome(), None);
        assert!(!l.goal_confirmed());
        let s = l.state_messages();
        let step = step_for(&s, Point::new(1.5, 9.0), goal);
        assert_eq!(l.on_step(&step), StepVerdict::Applied(Event::Moving));
    }

    #[test]
    fn episodes_end_at_the_goal_with_their_length_and_clearance() {
        let mut l = logic(SimMode::Step);
        let goal = Point::new(8.0, 8.0);
        l.start_episode(Point::new(7.0, 8.0), goal)
            .unwrap_or_else(|e| panic!("{e}"));
        for x in [7.5, 7.99] {
            let s = l.state_messages();
            let _ = l.on_step(&step_for(&s, Point::new(x, 8.0), goal));
        }
        let sum = l.finish();
        assert_eq!(sum.outcome, Outcome::Goal);
        assert_eq!(sum.steps, 2);
        assert!((sum.length - 0.99).abs() < 1e-12);
        assert!((sum.length_ratio() - 0.99).abs() < 1e-12);
        // Clearance: the obstacle at (6, 6) is √5 − 0.75 from (7, 8), nearer than the wall.
        let want = 5f64.sqrt() - 0.75;
        assert!(
            (sum.min_clearance - want).abs() < 1e-12,
            "{}",
            sum.min_clearance
        );
    }

    #[test]
    fn the_planner_gives_the_plan_and_steps_must_follow_it() {
        let ws = Workspace::from_yaml_str(
            include_str!("../../../config/workspaces/maze.yaml"),
            "maze.yaml",
        )
        .unwrap_or_else(|e| panic!("{e}"));
        let start = ws.training_starts[0];
        let goal = ws.goal;
        let w = World::new(ws, start, Drive::Holonomic, 0.1, 0.05);
        let mut l = SimLogic::new(
            w,
            SimSettings {
                planner: Some(PlannerParams::default()),
                ..Default::default()
            },
        )
        .unwrap_or_else(|e| panic!("{e}"));
        let plan = l.plan_message();
        assert!(plan.poses.len() >= 2);
        let last = &plan.poses[plan.poses.len() - 1].pose.position;
        assert_eq!((last.x, last.y), (goal.x, goal.y));
        let s = l.state_messages();
        // A step towards the goal alone is not for this plan.
        let mut step = step_for(&s, start + Point::new(0.2, 0.0), goal);
        assert_eq!(l.on_step(&step), StepVerdict::OtherGoal);
        let first = l.waypoints()[0];
        step.subgoal = m::Point {
            x: first.x,
            y: first.y,
            z: 0.0,
        };
        step.subgoal_count = l.waypoints().len() as u32;
        assert_eq!(l.on_step(&step), StepVerdict::Applied(Event::Moving));
    }

    #[test]
    fn twists_are_integrated_and_time_out() {
        let mut l = logic(SimMode::CmdVel);
        l.world.heading = 0.0;
        let t = Twist {
            linear: Vector3 {
                x: 1.0,
                y: 0.0,
                z: 0.0,
            },
            ..Default::default()
        };
        assert_eq!(l.on_twist(&t, 100.0), TwistVerdict::Accepted);
        assert_eq!(l.tick_cmd_vel(0.1, 100.05), Event::Moving);
        assert!((l.world.position - Point::new(3.1, 3.0)).norm() < 1e-12);
        // Older than cmd_vel_timeout_s: no motion.
        assert_eq!(l.tick_cmd_vel(0.1, 101.0), Event::Moving);
        assert!((l.world.position - Point::new(3.1, 3.0)).norm() < 1e-12);
        let mut bad = t;
        bad.linear.x = f64::INFINITY;
        assert!(matches!(l.on_twist(&bad, 101.0), TwistVerdict::Rejected(_)));
        // Odometry reports the body-frame velocity.
        let _ = l.on_twist(&t, 101.0);
        l.tick_cmd_vel(0.1, 101.0);
        let s = l.state_messages();
        assert!((s.odom.twist.twist.linear.x - 1.0).abs() < 1e-9);
        assert_eq!(s.odom.child_frame_id, "base_link");
    }

    #[test]
    fn moving_obstacles_are_published_per_second_and_a_moving_goal_is_followed() {
        let mut ws = Workspace::paper();
        ws.obstacles[0].velocity = Point::new(-0.02, 0.02);
        ws.goal_velocity = Point::new(0.01, 0.0);
        let w = World::new(ws, Point::new(3.0, 3.0), Drive::Holonomic, 0.1, 0.05);
        let mut l = SimLogic::new(w, SimSettings::default()).unwrap_or_else(|e| panic!("{e}"));
        let s = l.state_messages();
        let v = s.obstacles.obstacles[0].velocity;
        assert!((v.x + 0.2).abs() < 1e-12 && (v.y - 0.2).abs() < 1e-12);
        let goal0 = l.world.goal();
        assert_eq!(
            l.on_step(&step_for(&s, Point::new(3.2, 3.2), goal0)),
            StepVerdict::Applied(Event::Moving)
        );
        assert!(l.goal_moved());
        assert!((l.world.goal() - Point::new(8.01, 8.0)).norm() < 1e-12);
        assert_eq!(l.waypoints(), &[l.world.goal()]);
        // Steps for the old or the new goal position both belong to this episode.
        let s = l.state_messages();
        assert_eq!(
            l.on_step(&step_for(&s, Point::new(3.4, 3.4), goal0)),
            StepVerdict::Applied(Event::Moving)
        );
        assert!((l.finish().obstacles_end[0].center - Point::new(2.96, 6.04)).norm() < 1e-12);
    }

    #[test]
    fn the_nodes_goal_reached_counts_at_any_goal_of_the_episode() {
        let mut ws = Workspace::paper();
        ws.goal_velocity = Point::new(-0.1, 0.0);
        let w = World::new(ws, Point::new(7.0, 8.0), Drive::Holonomic, 0.1, 0.05);
        let mut l = SimLogic::new(w, SimSettings::default()).unwrap_or_else(|e| panic!("{e}"));
        let g0 = l.world.goal();
        // Not near any goal: "goal reached" is a halt, nothing else.
        let s = l.state_messages();
        let mut done = step_for(&s, Point::new(7.0, 8.0), g0);
        done.mode = StepCommand::MODE_GOAL_REACHED;
        assert!(matches!(
            l.on_step(&done),
            StepVerdict::Halt { mode: 3, .. }
        ));
        assert_eq!(l.outcome(), None);
        // A step 0.06 short of where the goal is now: more than ε from it, and from where
        // it was (8, 8) too; the world does not call it reached.
        let s = l.state_messages();
        let _ = l.on_step(&step_for(&s, Point::new(7.84, 8.0), g0));
        assert_eq!(l.outcome(), None);
        // The node, judging with an older goal message ((8, 8), within ε of the robot
        // moved on to 7.96), says reached: that ends the episode at the goal.
        l.world.position = Point::new(7.96, 8.0);
        let s = l.state_messages();
        let mut done = step_for(&s, Point::new(7.96, 8.0), g0);
        done.mode = StepCommand::MODE_GOAL_REACHED;
        assert_eq!(l.on_step(&done), StepVerdict::Applied(Event::GoalReached));
        assert_eq!(l.finish().outcome, Outcome::Goal);
    }

    #[test]
    fn goals_from_outside_restart_from_where_the_robot_is() {
        let mut l = logic(SimMode::Step);
        let mut g = l.goal_message();
        assert_eq!(l.on_goal(&g), Ok(false), "its own goal");
        g.pose.position.x = 2.0;
        g.pose.position.y = 8.0;
        assert_eq!(l.on_goal(&g), Ok(true));
        assert_eq!(l.world.goal(), Point::new(2.0, 8.0));
        assert_eq!(l.summary().start, Point::new(3.0, 3.0));
        g.header.frame_id = "odom".into();
        assert!(l.on_goal(&g).is_err());
    }
}
