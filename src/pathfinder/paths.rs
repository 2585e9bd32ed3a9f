//! Paths of the point robot in a workspace (§5): the loop "perceive, step, reinforce, learn"
//! until the goal, a collision, or `max_path_steps` (D11). Moving obstacles and a moving goal
//! advance by their velocity after every step (Fig. 14).

use crate::pathfinder::agent::{Agent, Decision};
use crate::pathfinder::constants::PathCriteria;
use crate::pathfinder::encoding::Signals;
use crate::pathfinder::escape::{Escape, EscapeParams};
use crate::pathfinder::network::{StepGenerator, Units};
use crate::pathfinder::reinforcement::{StepOutcome, reinforce};
use crate::rng::Rng;
use crate::world::geometry::{Circle, Point, Room};
use crate::world::planner::Subgoals;
use crate::world::scene::Scene;
use crate::world::workspace::Workspace;
use serde::{Deserialize, Serialize};
use std::borrow::Cow;

/// How a path ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Outcome {
    Goal,
    Collision,
    Timeout,
}

/// When the step generator learns along a path (§4.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Learning {
    /// After every step (the stochastic phase).
    Immediate,
    /// Summed over the path, applied at its end if it is not a qo-path (the deterministic
    /// phase). The critic still learns after every step.
    Delayed,
    /// No learning at all (verification, evaluation, `run`).
    Off,
}

/// A perturbation of what the robot perceives (Fig. 10, D13), applied at every step.
pub trait Perception {
    fn perceive(&mut self, robot: Point, goal: Point, obstacles: Scene<'_>) -> Signals;
}

/// A finished path.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PathResult {
    pub outcome: Outcome,
    pub steps: usize,
    /// Sum of the step lengths.
    pub length: f64,
    /// The smallest step clearance (0 on collision).
    pub min_clearance: f64,
    /// Start–goal distance d of eqs. 12–13 (the goal at the start).
    pub start_distance: f64,
    /// Visited points, start first (empty unless recorded).
    #[serde(default)]
    pub points: Vec<Point>,
}

impl PathResult {
    /// eq. 12 (D7): reached the goal, length < k_acc_length·d and clearance > k_acc_clear.
    pub fn acceptable(&self, c: &PathCriteria) -> bool {
        self.outcome == Outcome::Goal
            && self.length < c.k_acc_length * self.start_distance
            && self.min_clearance > c.k_acc_clear
    }

    /// A path at `start`, before its first step, towards `goal`; `record` keeps the visited
    /// points.
    pub fn begin(start: Point, goal: Point, record: bool) -> PathResult {
        PathResult {
            outcome: Outcome::Timeout,
            steps: 0,
            length: 0.0,
            min_clearance: f64::INFINITY,
            start_distance: (goal - start).norm(),
            points: if record { vec![start] } else { Vec::new() },
        }
    }

    /// Counts the step `from` → `to` whose reinforcement was `outcome` (eqs. 5–6); `last`:
    /// the robot headed for the goal itself, not a subgoal. True when the path ends there
    /// (a collision, or the goal).
    #[inline]
    pub fn add_step(&mut self, from: Point, to: Point, outcome: &StepOutcome, last: bool) -> bool {
        self.steps += 1;
        self.length += (to - from).norm();
        // min by comparison for a clearance > 0 (not NaN, not a zero): the running minimum
        // is never NaN (it starts at +∞ and f64::min keeps the non-NaN operand), so the two
        // operands are not NaN and identical when equal; other clearances take f64::min.
        let c = outcome.clearance;
        self.min_clearance = if c > 0.0 {
            if c < self.min_clearance {
                c
            } else {
                self.min_clearance
            }
        } else {
            self.min_clearance.min(c)
        };
        if !self.points.is_empty() {
            self.points.push(to);
        }
        if outcome.collision {
            self.outcome = Outcome::Collision;
        } else if outcome.goal_reached && last {
            self.outcome = Outcome::Goal;
        }
        self.outcome != Outcome::Timeout
    }

    /// The path as it ended: a path of no step has clearance 0.
    pub fn end(mut self) -> PathResult {
        if self.steps == 0 {
            self.min_clearance = 0.0;
        }
        self
    }

    /// eq. 13 (D7): reached the goal, length < k_qo_length·d and clearance > k_qo_clear.
    pub fn qo(&self, c: &PathCriteria) -> bool {
        self.outcome == Outcome::Goal
            && self.length < c.k_qo_length * self.start_distance
            && self.min_clearance > c.k_qo_clear
    }
}

/// Options of one path.
#[derive(Clone, Copy, Debug)]
pub struct PathOptions {
    pub units: Units,
    pub learning: Learning,
    /// Keep the visited points.
    pub record: bool,
    pub max_steps: usize,
}

impl PathOptions {
    /// A recorded path of the deterministic step generator, learning nothing (what `run`,
    /// the maps and the evaluation draw).
    pub fn deterministic(max_steps: usize) -> PathOptions {
        PathOptions {
            units: Units::Deterministic,
            learning: Learning::Off,
            record: true,
            max_steps,
        }
    }
}

/// One step as it happened, for callers that watch a path (logs, figures).
pub struct StepRecord<'a> {
    pub from: Point,
    pub decision: &'a Decision,
    pub outcome: &'a StepOutcome,
    pub h: Option<f64>,
}

/// Generates one path from `start` (§5), learning as `opts.learning` says. With
/// [`Learning::Delayed`] the summed changes are returned for the caller to apply.
pub fn generate_path(
    agent: &mut Agent,
    ws: &Workspace,
    start: Point,
    opts: PathOptions,
    rng: &mut Rng,
) -> (PathResult, Option<StepGenerator>) {
    // The loop specialised for no observer (no per-step call through a `dyn` pointer).
    path_loop(agent, ws, start, opts, rng, None, None, &mut |_| {})
}

/// [`generate_path`] with an optional perception perturbation and a per-step observer.
pub fn generate_path_with(
    agent: &mut Agent,
    ws: &Workspace,
    start: Point,
    opts: PathOptions,
    rng: &mut Rng,
    perception: Option<&mut dyn Perception>,
    observe: &mut dyn FnMut(StepRecord<'_>),
) -> (PathResult, Option<StepGenerator>) {
    path_loop(agent, ws, start, opts, rng, perception, None, observe)
}

/// The hybrid of §6: the path-finder heads for the planner's waypoints in turn (the last is
/// the workspace's goal); the path ends only at the goal itself.
pub fn generate_path_with_subgoals(
    agent: &mut Agent,
    ws: &Workspace,
    start: Point,
    opts: PathOptions,
    rng: &mut Rng,
    subgoals: &mut Subgoals,
    observe: &mut dyn FnMut(StepRecord<'_>),
) -> (PathResult, Option<StepGenerator>) {
    path_loop(agent, ws, start, opts, rng, None, Some(subgoals), observe)
}

#[allow(clippy::too_many_arguments)]
fn path_loop<O: FnMut(StepRecord<'_>) + ?Sized>(
    agent: &mut Agent,
    ws: &Workspace,
    start: Point,
    opts: PathOptions,
    rng: &mut Rng,
    mut perception: Option<&mut dyn Perception>,
    mut subgoals: Option<&mut Subgoals>,
    observe: &mut O,
) -> (PathResult, Option<StepGenerator>) {
    let k = agent.constants.signals;
    let dynamic = ws.is_dynamic();
    // Moving obstacles move a copy; static ones are read in place (no allocation per path).
    let mut obstacles: Cow<'_, [Circle]> = Cow::Borrowed(&ws.obstacles);
    let mut goal = ws.goal;
    let mut delayed = match opts.learning {
        Learning::Delayed => Some(agent.generator.zeroed_like()),
        _ => None,
    };
    let mut robot = start;
    let mut result = PathResult::begin(start, ws.goal, opts.record);
    agent.begin_path();
    // X(t+1) is the encoding that the reinforcement of step t already computed.
    let mut perceived: Option<Signals> = None;
    let mut decision = Agent::blank_decision(opts.units);
    let mut escape = escape_for(agent, &opts);
    while result.steps < opts.max_steps {
        // The path-finder's goal: the current subgoal, or the goal. A new subgoal makes the
        // previous step's encoding stale.
        let (target_goal, final_goal) = match subgoals.as_deref_mut() {
            Some(sg) => {
                let before = sg.index;
                let heading = sg.heading(robot, goal);
                if sg.index != before {
                    perceived = None;
                    escape.iter_mut().for_each(Escape::reset);
                }
                heading
            }
            None => (goal, true),
        };
        let scene = Scene::new(&obstacles, &ws.segments);
        let signals = match (perception.as_deref_mut(), perceived) {
            (Some(p), _) => p.perceive(robot, target_goal, scene),
            (None, Some(s)) => s,
            (None, None) => crate::pathfinder::encoding::encode(robot, target_goal, scene, &k),
        };
        // One decision, written over at every step, the first included (it is large;
        // building and moving a new one each step, or each path, cost more than its
        // arithmetic).
        agent.act_on_into(
            &mut decision,
            signals,
            robot,
            target_goal,
            scene,
            opts.units,
            rng,
        );
        let decision: &Decision = &decision;
        let to = match escape.as_mut() {
            Some(e) => {
                robot
                    + e.step(robot, target_goal, scene, &ws.room, decision.displacement)
                        .0
            }
            None => decision.target,
        };
        if dynamic {
            for o in obstacles.to_mut().iter_mut() {
                o.center += o.velocity;
            }
            goal += ws.goal_velocity;
        }
        let scene = Scene::new(&obstacles, &ws.segments);
        let outcome = reinforce(robot, to, target_goal, scene, &ws.room, &k);
        let h = match opts.learning {
            Learning::Immediate => Some(agent.learn(decision, &outcome, None)),
            Learning::Delayed => Some(agent.learn(decision, &outcome, delayed.as_mut())),
            Learning::Off => None,
        };
        observe(StepRecord {
            from: robot,
            decision,
            outcome: &outcome,
            h,
        });
        let ended = result.add_step(robot, to, &outcome, final_goal);
        robot = to;
        perceived = Some(outcome.signals);
        if ended {
            break;
        }
    }
    (result.end(), delayed)
}

/// The deterministic path-finder's step (`decide_step`) with its model's escape, for loops
/// other than the path loop (a baseline's drive, the shield's evaluation): the same steps
/// the path loop takes. The memory starts afresh whenever the goal it is given changes (a
/// new subgoal).
pub struct EscapingDriver<'a> {
    agent: &'a Agent,
    escape: Option<Escape>,
    goal: Option<Point>,
}

impl<'a> EscapingDriver<'a> {
    pub fn new(agent: &'a Agent) -> EscapingDriver<'a> {
        EscapingDriver::with_escape(agent, agent.constants.strategy.escape)
    }

    /// With these escape settings (None: the path-finder alone), e.g. the node's
    /// ([`EscapeParams::in_ticks`]).
    pub fn with_escape(agent: &'a Agent, escape: Option<EscapeParams>) -> EscapingDriver<'a> {
        EscapingDriver {
            agent,
            escape: escape.map(Escape::new),
            goal: None,
        }
    }

    /// The step at `robot` for `goal` among `obstacles` in `room`.
    pub fn step(&mut self, robot: Point, goal: Point, obstacles: Scene<'_>, room: &Room) -> Point {
        let proposed = self.agent.decide_step(robot, goal, obstacles);
        let Some(e) = self.escape.as_mut() else {
            return proposed;
        };
        if self.goal != Some(goal) {
            e.reset();
            self.goal = Some(goal);
        }
        e.step(robot, goal, obstacles, room, proposed).0
    }
}

/// The escape a path drives with: the model's `strategy.escape`, on paths that do not
/// learn (learning judges the path-finder's own steps).
fn escape_for(agent: &Agent, opts: &PathOptions) -> Option<Escape> {
    let params = agent.constants.strategy.escape?;
    (opts.learning == Learning::Off).then(|| Escape::new(params))
}

/// A deterministic path with no learning (what `reflex-nav run` prints).
pub fn run_path(agent: &Agent, ws: &Workspace, start: Point, max_steps: usize) -> PathResult {
    let mut a = agent.clone();
    let mut rng = crate::rng::seeded(0);
    generate_path(
        &mut a,
        ws,
        start,
        PathOptions::deterministic(max_steps),
        &mut rng,
    )
    .0
}
