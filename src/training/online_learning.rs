//! On-line learning on a robot that follows Fig. 5 (§4.2) across episodes, so that learning
//! improves the model instead of destroying it.
//!
//! An *episode* is one goal: it ends at the goal, at a collision, at the step limit
//! (`strategy.max_path_steps`), by the safety shield (it held the robot, or cut a step that
//! would have collided: [`OnlineLearner::hold`], [`OnlineLearner::learn_shielded`]), or when
//! it is interrupted (a new goal, an input hold, learning switched off). After the step
//! limit or the shield the best model drives, without learning, until a new goal.
//!
//! With a shield (on a robot, issue 10 §4) a step the shield changed is learnt from as the
//! path-finder proposed it: its reinforcement (eqs. 5–6) is judged on the known obstacles
//! where the proposed step would have ended, not where the shortened one did. Otherwise a
//! step into an obstacle that the shield cut short would be rewarded, and the learnt
//! path-finder would rely on the shield instead of avoiding the obstacle by itself. A *situation* is a start and a goal (each within
//! [`OnlineConfig::situation_radius`] of one seen before). In every situation:
//!
//! - the deterministic units run first ("deterministic phase", delayed learning): the summed
//!   AS-rule changes are applied at the end of a path that is not a qo-path (eq. 13), never
//!   after a qo-path, as [`crate::training::trainer::deterministic_phase`] does;
//! - only after `deterministic_episodes` failing deterministic episodes does the situation
//!   explore with stochastic units and immediate learning ("stochastic phase"), σ starting at
//!   `sigma_initial` around the trained model (ĥ = σ/k_σ, not ĥ(0) = 0.5) and capped at
//!   `sigma_max`, until an acceptable path (eq. 12) sends it back to the deterministic phase;
//!   `stochastic_episodes` exploring episodes without one are a failed alternation (D11);
//! - after `strategy.limit_of_iterations` alternations the learner is reinitialised to the
//!   best model ("a new state at least as good as the initial one").
//!
//! Two path-finders are kept: the *best* model and the *learner* (the best plus what was
//! learnt since). Situations where the best model scores at least `learn_below` (by
//! default: it reaches the goal) are driven by the best model and not learnt from. When the
//! learner produces a qo-path where the best model does not, or reaches the goal where the
//! best model does not, it becomes a *candidate* on probation: it drives (frozen,
//! deterministic) every situation the best model has a score for; it replaces the best
//! model only if none scores lower than the best model did there. A refused candidate keeps
//! its weights but drives only the situations the best model fails (where it did better),
//! and is not tried again until it has learnt more. A learner's deterministic episode that
//! scores lower than the best model in the same situation returns it to the best model.
//!
//! Episode score (stated in README's "How the paper is read"): 1 for a qo-path, 0.5 for the
//! goal reached otherwise, 0 for the step limit, a shield hold or an interruption, −1 for a
//! collision (the path-finder's, whether the shield prevented it or not); a learner's or
//! candidate's episode in which the shield slid a step scores at most 0 (the goal was the
//! shield's, not the learner's), the best model's as driven. The
//! best model's scores per situation only rise. No I/O, no clock; randomness is passed in.

use crate::pathfinder::agent::{Agent, Decision};
use crate::pathfinder::network::StepGenerator;
use crate::pathfinder::paths::{Outcome, PathResult};
use crate::pathfinder::reinforcement::StepOutcome;
use crate::rng::Rng;
use crate::training::relearn::{Baseline, CheckSet, Limits, Perceived, relearn, score_from};
use crate::world::geometry::Point;
use serde::Serialize;

/// The settings of on-line learning (the node's `online_*` parameters).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OnlineConfig {
    /// σ at the start of every exploring episode (eq. 19: ĥ := σ/k_σ; at most `sigma_max`).
    pub sigma_initial: f64,
    /// σ never exceeds this while exploring on line (ĥ is capped at σ_max/k_σ).
    pub sigma_max: f64,
    /// Starts and goals within this distance (model units) are one situation.
    pub situation_radius: f64,
    /// Failing deterministic episodes of a situation before it explores.
    pub deterministic_episodes: usize,
    /// Exploring episodes without an acceptable path that make a failed alternation.
    pub stochastic_episodes: usize,
    /// Most episodes a candidate is tested for before it replaces the best model.
    pub probation_episodes: usize,
    /// The learner drives (and learns) a situation only while the best model's score there
    /// is below this: 0.5 learns where the best model collides or times out, 1 also where it
    /// reaches the goal without a qo-path (exploring there may collide where it did not).
    pub learn_below: f64,
    /// Situations remembered (the oldest is forgotten first).
    pub max_situations: usize,
    /// Steps of re-learning in the internal simulation after an episode in which the best
    /// model failed ([`crate::training::relearn`], beyond the paper's on-line rule); 0 (the
    /// default): none, the on-line rule alone.
    pub relearn_steps: u64,
    /// Re-learnings of one situation at most (default 3).
    pub relearn_tries: usize,
    /// Re-learning's path length criterion: a path shorter than this × the start's distance
    /// to the goal (and the qo clearance) counts (default 3; the paper's acceptable: 1.5).
    pub relearn_length: f64,
    /// The room of the internal simulation, in model units (None, the default: no walls).
    pub room: Option<crate::world::geometry::Room>,
}

impl Default for OnlineConfig {
    fn default() -> Self {
        OnlineConfig {
            sigma_initial: 0.2,
            sigma_max: 0.5,
            situation_radius: 0.25,
            deterministic_episodes: 1,
            stochastic_episodes: 2,
            probation_episodes: 20,
            learn_below: 0.5,
            max_situations: 64,
            relearn_steps: 0,
            relearn_tries: 3,
            relearn_length: 3.0,
            room: None,
        }
    }
}

/// Which path-finder drives an episode, and how it learns.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Phase {
    /// The best model, deterministic, no learning (it solves the situation, or is measured).
    Best,
    /// The learner, deterministic units, delayed learning (§4.2).
    Deterministic,
    /// The learner, stochastic units, immediate learning (exploration).
    Stochastic,
    /// A candidate under test: deterministic, no learning.
    Probation,
}

impl Phase {
    pub fn name(self) -> &'static str {
        match self {
            Phase::Best => "best",
            Phase::Deterministic => "deterministic",
            Phase::Stochastic => "stochastic",
            Phase::Probation => "probation",
        }
    }
}

/// How an episode ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Ending {
    Goal,
    Collision,
    /// The proposed step would have collided; the shield shortened it.
    #[serde(rename = "prevented_collision")]
    PreventedCollision,
    /// The shield held the robot (what was left of the step would not keep the margin).
    Held,
    StepLimit,
    Interrupted,
}

impl Ending {
    /// For the logs.
    pub fn describe(self) -> &'static str {
        match self {
            Ending::Goal => "at the goal",
            Ending::Collision => "by a collision",
            Ending::PreventedCollision => "by a collision the safety shield prevented",
            Ending::Held => "by the safety shield holding the robot",
            Ending::StepLimit => "at the step limit",
            Ending::Interrupted => "interrupted",
        }
    }

    /// Ended by the shield: the best model drives on without learning.
    pub fn by_shield(self) -> bool {
        matches!(self, Ending::PreventedCollision | Ending::Held)
    }
}

/// The score of an episode that reached the goal without a qo-path.
const GOAL_SCORE: f64 = 0.5;

/// The episode score (see the module doc).
pub fn score(ending: Ending, qo: bool) -> f64 {
    match ending {
        Ending::Goal if qo => 1.0,
        Ending::Goal => GOAL_SCORE,
        Ending::StepLimit | Ending::Held | Ending::Interrupted => 0.0,
        Ending::Collision | Ending::PreventedCollision => -1.0,
    }
}

/// What an episode was and what the learner made of it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EpisodeReport {
    /// 1 for the first episode since learning began.
    pub index: u64,
    pub situation: usize,
    pub phase: Phase,
    pub ending: Ending,
    pub score: f64,
    pub steps: usize,
    pub length: f64,
    pub min_clearance: f64,
    pub qo: bool,
    pub acceptable: bool,
    /// What the learner did (applied changes, promoted, reverted, ...), for the logs.
    pub note: String,
}

/// Counts since learning began.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize)]
pub struct OnlineStats {
    pub episodes: u64,
    pub goals: u64,
    pub collisions: u64,
    pub exploring_episodes: u64,
    /// Collisions of exploring (stochastic) episodes (real: the shield did not prevent them).
    pub exploration_collisions: u64,
    /// Episodes with a collision the shield prevented (of them, while exploring).
    pub prevented_collisions: u64,
    pub exploration_prevented_collisions: u64,
    /// Episodes ended by the shield holding the robot (of them, while exploring).
    pub holds: u64,
    pub exploration_holds: u64,
    /// Steps learnt from as proposed because the shield changed them.
    pub shielded_steps: u64,
    pub delayed_updates: u64,
    pub promotions: u64,
    pub reverts: u64,
    pub reinitialisations: u64,
    /// Re-learnings run in the internal simulation, their steps, and how many replaced the
    /// best model.
    pub relearn_runs: u64,
    pub relearn_steps: u64,
    pub relearn_promotions: u64,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Status {
    Deterministic,
    Stochastic,
}

#[derive(Clone, Debug)]
struct Situation {
    start: Point,
    goal: Point,
    /// The best model's score here, when known.
    best_score: Option<f64>,
    status: Status,
    deterministic_failures: usize,
    stochastic_failures: usize,
    alternations: usize,
    /// Re-learnings run here.
    relearns: usize,
}

#[derive(Clone, Debug)]
struct Episode {
    situation: usize,
    phase: Phase,
    start: Point,
    goal: Point,
    steps: usize,
    length: f64,
    min_clearance: f64,
    delayed: Option<StepGenerator>,
    /// Proposed steps that would have collided (the shield cut them short).
    prevented: usize,
    /// Steps the shield slid along what blocked them: with any, a goal is not the
    /// path-finder's own (it went where the path-finder did not ask).
    slid: usize,
}

#[derive(Clone, Debug)]
struct Probation {
    /// The situation where the candidate scored above the best model.
    origin: usize,
    /// The candidate's score there.
    origin_score: f64,
    /// Situations with a best-model score not yet driven by the candidate.
    remaining: Vec<usize>,
    /// (situation, candidate's score).
    scores: Vec<(usize, f64)>,
    episodes: usize,
}

/// The on-line learner (module doc).
#[derive(Clone, Debug)]
pub struct OnlineLearner {
    config: OnlineConfig,
    best: Agent,
    learner: Agent,
    /// The learner's step generator differs from the best model's.
    pending: bool,
    /// The learner failed its probation and has not changed since: it keeps driving the
    /// situations the best model fails (where it did better) but is not tried again.
    refused: bool,
    probation: Option<Probation>,
    situations: Vec<Situation>,
    episode: Option<Episode>,
    /// An episode ended at the step limit or by the shield: no new one until
    /// [`OnlineLearner::new_goal`].
    awaiting_goal: bool,
    stats: OnlineStats,
    notes: Vec<String>,
    /// What re-learning knows: the perceived obstacles, the check set, the situation due.
    relearning: Relearning,
}

/// The state of re-learning in the internal simulation ([`crate::training::relearn`]).
#[derive(Clone, Debug, Default)]
struct Relearning {
    perceived: Perceived,
    /// Built at the first re-learning.
    check: Option<CheckSet>,
    /// The best model's scores on the check set (None: to be computed).
    check_best: Option<Vec<f64>>,
    /// The situation whose episode failed, to be re-learnt before the next decision.
    due: Option<usize>,
}

impl OnlineLearner {
    /// Learning from `agent` (its weights are the first best model).
    pub fn new(agent: Agent, config: OnlineConfig) -> OnlineLearner {
        OnlineLearner {
            config,
            best: agent.clone(),
            learner: agent,
            pending: false,
            refused: false,
            probation: None,
            situations: Vec::new(),
            episode: None,
            awaiting_goal: false,
            stats: OnlineStats::default(),
            notes: Vec::new(),
            relearning: Relearning::default(),
        }
    }

    /// The best model seen (what `~/save_model` saves).
    pub fn best(&self) -> &Agent {
        &self.best
    }

    /// The path-finder that learns.
    pub fn learner(&self) -> &Agent {
        &self.learner
    }

    pub fn stats(&self) -> &OnlineStats {
        &self.stats
    }

    pub fn config(&self) -> &OnlineConfig {
        &self.config
    }

    /// The phase of the running episode.
    pub fn phase(&self) -> Option<Phase> {
        self.episode.as_ref().map(|e| e.phase)
    }

    /// The number of the running (or last) episode.
    pub fn episode_index(&self) -> u64 {
        self.stats.episodes + u64::from(self.episode.is_some())
    }

    /// What the learner did since the last call (episode ends, promotions, reverts).
    pub fn take_notes(&mut self) -> Vec<String> {
        std::mem::take(&mut self.notes)
    }

    /// The agent that drives `phase`.
    fn driver(&self, phase: Phase) -> &Agent {
        match phase {
            Phase::Best => &self.best,
            _ => &self.learner,
        }
    }

    /// σ of a decision made in `phase` (0 for deterministic units).
    pub fn sigma_of(&self, decision: &Decision, phase: Option<Phase>) -> f64 {
        match phase {
            Some(Phase::Stochastic) => decision.activity.sigma,
            _ => 0.0,
        }
    }

    /// h(t) of the last learning step.
    pub fn last_heuristic_reinforcement(&self) -> f64 {
        self.learner.last_heuristic_reinforcement()
    }

    /// A new goal: the running episode (if any) ends as interrupted.
    pub fn new_goal(&mut self) -> Option<EpisodeReport> {
        self.awaiting_goal = false;
        self.interrupt()
    }

    /// The running episode ends as interrupted (an input hold, learning switched off).
    pub fn interrupt(&mut self) -> Option<EpisodeReport> {
        self.episode.as_ref()?;
        Some(self.finish(Ending::Interrupted))
    }

    /// The safety shield holds the robot: the running episode ends (its held step is not
    /// learnt from: the robot did not make it, and what blocks it is inside the margin, not
    /// a collision), and the best model drives on without learning until a new goal.
    pub fn hold(&mut self) -> Option<EpisodeReport> {
        self.episode.as_ref()?;
        self.awaiting_goal = true;
        Some(self.finish(Ending::Held))
    }

    fn situation_of(&mut self, start: Point, goal: Point) -> usize {
        let r = self.config.situation_radius;
        if let Some(i) = self
            .situations
            .iter()
            .position(|s| (s.start - start).norm() <= r && (s.goal - goal).norm() <= r)
        {
            return i;
        }
        if self.situations.len() >= self.config.max_situations.max(1) {
            self.forget_oldest();
        }
        self.situations.push(Situation {
            start,
            goal,
            best_score: None,
            status: Status::Deterministic,
            deterministic_failures: 0,
            stochastic_failures: 0,
            alternations: 0,
            relearns: 0,
        });
        self.situations.len() - 1
    }

    fn forget_oldest(&mut self) {
        self.situations.remove(0);
        if let Some(p) = &mut self.probation {
            if p.origin == 0 {
                self.probation = None;
            } else {
                p.origin -= 1;
                p.remaining.retain(|&s| s != 0);
                p.remaining.iter_mut().for_each(|s| *s -= 1);
                p.scores.retain(|(s, _)| *s != 0);
                p.scores.iter_mut().for_each(|(s, _)| *s -= 1);
            }
        }
    }

    fn choose_phase(&self, s: usize) -> Phase {
        if self.probation.is_some() {
            return Phase::Probation;
        }
        let sit = &self.situations[s];
        match sit.best_score {
            Some(b) if b >= self.config.learn_below.min(1.0) => Phase::Best,
            None if self.pending => Phase::Best,
            _ => match sit.status {
                Status::Deterministic => Phase::Deterministic,
                Status::Stochastic => Phase::Stochastic,
            },
        }
    }

    fn begin(&mut self, robot: Point, goal: Point) {
        let s = self.situation_of(robot, goal);
        let phase = self.choose_phase(s);
        let l = self.learner.constants.learning;
        if phase == Phase::Stochastic {
            let sigma = self.config.sigma_initial.min(self.config.sigma_max);
            self.learner.state.h_hat = sigma / l.k_sigma;
        }
        let delayed = (phase == Phase::Deterministic).then(|| self.learner.generator.zeroed_like());
        self.learner.begin_path();
        self.episode = Some(Episode {
            situation: s,
            phase,
            start: robot,
            goal,
            steps: 0,
            length: 0.0,
            min_clearance: f64::INFINITY,
            delayed,
            prevented: 0,
            slid: 0,
        });
    }

    /// The step from `robot` towards `subgoal` (`goal` is the episode's final goal); begins
    /// an episode when none is running. `None` when no episode runs (after the step limit,
    /// until a new goal): the caller drives the best model without learning.
    pub fn decide<'a>(
        &mut self,
        robot: Point,
        subgoal: Point,
        goal: Point,
        obstacles: impl Into<crate::world::scene::Scene<'a>>,
        rng: &mut Rng,
    ) -> Option<Decision> {
        let obstacles = obstacles.into();
        if self.config.relearn_steps > 0 {
            self.relearn_pending(rng);
            self.perceive(goal, obstacles);
        }
        if self.episode.is_none() {
            if self.awaiting_goal {
                return None;
            }
            self.begin(robot, goal);
        }
        let phase = self.phase()?;
        Some(match phase {
            Phase::Stochastic => {
                let l = self.learner.constants.learning;
                let cap = self.config.sigma_max / l.k_sigma;
                self.learner.state.h_hat = self.learner.state.h_hat.min(cap);
                self.learner.explore(robot, subgoal, obstacles, rng)
            }
            _ => self.driver(phase).decide(robot, subgoal, obstacles),
        })
    }

    /// The step `from` → `to` that followed `decision` got `outcome` (eqs. 5–6): learns as
    /// the phase says and ends the episode at the goal (within goal_ε of the final goal), a
    /// collision or the step limit.
    pub fn learn(
        &mut self,
        decision: &Decision,
        outcome: &StepOutcome,
        from: Point,
        to: Point,
    ) -> Option<EpisodeReport> {
        self.learn_step(decision, outcome, from, to, None)
    }

    /// [`OnlineLearner::learn`] for a step the shield changed: `to` and `outcome` are the
    /// proposed step's (the module doc), and a collision there ends the episode as
    /// prevented by the shield; the best model drives on until a new goal. `slid`: the
    /// shield slid the step along what blocked it (a new direction, not only a shorter or
    /// slower step); the episode then scores no goal (the module doc).
    pub fn learn_shielded(
        &mut self,
        decision: &Decision,
        outcome: &StepOutcome,
        from: Point,
        to: Point,
        slid: bool,
    ) -> Option<EpisodeReport> {
        self.learn_step(decision, outcome, from, to, Some(slid))
    }

    fn learn_step(
        &mut self,
        decision: &Decision,
        outcome: &StepOutcome,
        from: Point,
        to: Point,
        shielded: Option<bool>,
    ) -> Option<EpisodeReport> {
        // `shielded`: the shield changed the step (Some), sliding it (Some(true)).
        self.stats.shielded_steps += u64::from(shielded.is_some() && self.episode.is_some());
        let ep = self.episode.as_mut()?;
        ep.slid += usize::from(shielded == Some(true));
        ep.steps += 1;
        ep.length += (to - from).norm();
        ep.min_clearance = ep.min_clearance.min(outcome.clearance);
        match ep.phase {
            Phase::Deterministic => {
                self.learner.learn(decision, outcome, ep.delayed.as_mut());
            }
            Phase::Stochastic => {
                self.learner.learn(decision, outcome, None);
            }
            Phase::Best | Phase::Probation => {}
        }
        let k = self.learner.constants;
        let prevented = outcome.collision && shielded.is_some();
        ep.prevented += usize::from(prevented);
        // Exploring goes on under the shield (more to learn from in one episode); the
        // deterministic phases end there, as a path ends at a collision (§4.2).
        let ending = if prevented && ep.phase != Phase::Stochastic {
            Some(Ending::PreventedCollision)
        } else if prevented {
            None
        } else if outcome.collision {
            Some(Ending::Collision)
        } else if (ep.goal - to).norm() < k.signals.goal_epsilon {
            Some(Ending::Goal)
        } else if ep.steps >= k.strategy.max_path_steps {
            Some(Ending::StepLimit)
        } else {
            None
        };
        let ending = ending?;
        if ending == Ending::StepLimit || ending.by_shield() {
            self.awaiting_goal = true;
        }
        Some(self.finish(ending))
    }

    fn finish(&mut self, ending: Ending) -> EpisodeReport {
        let ep = match self.episode.take() {
            Some(e) => e,
            None => unreachable!("finish is called with a running episode"),
        };
        let criteria = self.learner.constants.criteria;
        let path = PathResult {
            outcome: match ending {
                Ending::Goal => Outcome::Goal,
                Ending::Collision | Ending::PreventedCollision => Outcome::Collision,
                _ => Outcome::Timeout,
            },
            steps: ep.steps,
            length: ep.length,
            min_clearance: if ep.steps == 0 { 0.0 } else { ep.min_clearance },
            start_distance: (ep.goal - ep.start).norm(),
            points: Vec::new(),
        };
        // A path the shield kept from colliding is the path-finder's collision. One it slid
        // round an obstacle reached no goal of the learner's own: a candidate must do by
        // itself what the best model may have done with the shield's help (the best model's
        // scores stand as driven, so that the shield's help does not make it learn).
        let slid = if ep.phase == Phase::Best { 0 } else { ep.slid };
        let own = ep.prevented == 0 && slid == 0;
        let qo = path.qo(&criteria) && own;
        let acceptable = path.acceptable(&criteria) && own;
        let sc = if ep.prevented > 0 {
            score(Ending::PreventedCollision, false)
        } else if slid > 0 {
            score(ending, false).min(0.0)
        } else {
            score(ending, qo)
        };
        self.stats.episodes += 1;
        self.stats.goals += u64::from(ending == Ending::Goal);
        self.stats.collisions += u64::from(ending == Ending::Collision);
        self.stats.prevented_collisions += u64::from(ep.prevented > 0);
        self.stats.holds += u64::from(ending == Ending::Held);
        if ep.phase == Phase::Stochastic {
            self.stats.exploring_episodes += 1;
            self.stats.exploration_collisions += u64::from(ending == Ending::Collision);
            self.stats.exploration_prevented_collisions += u64::from(ep.prevented > 0);
            self.stats.exploration_holds += u64::from(ending == Ending::Held);
        }
        let mut note = match ep.phase {
            _ if ending == Ending::Interrupted && ep.phase != Phase::Stochastic => {
                "interrupted: nothing learnt".to_string()
            }
            Phase::Best => self.after_best(ep.situation, sc),
            Phase::Deterministic => self.after_deterministic(&ep, sc, qo),
            Phase::Stochastic => self.after_stochastic(ep.situation, acceptable),
            Phase::Probation => self.after_probation(ep.situation, sc),
        };
        if ep.prevented > 0 {
            let n = ep.prevented;
            note.push_str(&format!("; {n} collision(s) prevented by the shield"));
        }
        if slid > 0 {
            let n = slid;
            note.push_str(&format!(
                "; {n} step(s) slid by the shield: no goal of the path-finder's own"
            ));
        }
        if ending.by_shield() {
            note.push_str("; the best model drives on, without learning, until a new goal");
        }
        self.mark_for_relearning(ep.situation, ending);
        let report = EpisodeReport {
            index: self.stats.episodes,
            situation: ep.situation,
            phase: ep.phase,
            ending,
            score: sc,
            steps: ep.steps,
            length: ep.length,
            min_clearance: path.min_clearance,
            qo,
            acceptable,
            note,
        };
        self.notes.push(format!(
            "learning: episode {} ({} phase, situation {}) ended: {:?}, {} steps, score {}; {}",
            report.index,
            report.phase.name(),
            report.situation,
            report.ending,
            report.steps,
            report.score,
            report.note
        ));
        report
    }

    fn after_best(&mut self, s: usize, sc: f64) -> String {
        self.situations[s].best_score = Some(sc);
        if sc >= 1.0 {
            "the best model solves this situation".into()
        } else {
            format!("the best model scores {sc} here: it will be learnt")
        }
    }

    fn after_deterministic(&mut self, ep: &Episode, sc: f64, qo: bool) -> String {
        let s = ep.situation;
        if !self.pending {
            // The learner is the best model: this is the best model's score too.
            self.situations[s].best_score = Some(sc);
        }
        let best = self.situations[s].best_score;
        if qo {
            self.situations[s].deterministic_failures = 0;
            self.situations[s].alternations = 0;
            if !self.pending {
                return "qo-path: weights kept".into();
            }
            if self.refused {
                return "qo-path by the refused candidate: it drives here, weights kept".into();
            }
            return self.start_probation(s, sc);
        }
        if self.pending && sc >= GOAL_SCORE && best.is_some_and(|b| b < GOAL_SCORE) {
            if self.refused {
                return "goal by the refused candidate: it drives here, weights kept".into();
            }
            // The learner reaches the goal where the best model does not: that is worth
            // more than any path quality (a qo-path may not exist there).
            self.situations[s].deterministic_failures = 0;
            self.situations[s].alternations = 0;
            return self.start_probation(s, sc);
        }
        if self.pending && best.is_some_and(|b| sc < b) {
            return self.revert(&format!(
                "the learner scored {sc} where the best model scores {}",
                best.unwrap_or(sc)
            ));
        }
        let mut note = "not a qo-path".to_string();
        if sc >= self.config.learn_below {
            note.push_str(&format!(
                ": score {sc} is not below learn_below {}, the best model keeps it",
                self.config.learn_below
            ));
            return note;
        }
        if ep.steps > 0
            && let Some(d) = &ep.delayed
        {
            self.learner.generator.add(d);
            self.pending = true;
            self.refused = false;
            self.stats.delayed_updates += 1;
            note.push_str(": delayed weight changes applied");
        }
        let sit = &mut self.situations[s];
        sit.deterministic_failures += 1;
        if sit.deterministic_failures >= self.config.deterministic_episodes {
            sit.deterministic_failures = 0;
            sit.status = Status::Stochastic;
            sit.alternations += 1;
            note.push_str("; next episode here explores (stochastic units)");
            note.push_str(&self.check_alternations(s));
        }
        note
    }

    fn after_stochastic(&mut self, s: usize, acceptable: bool) -> String {
        self.pending = true;
        self.refused = false;
        let sit = &mut self.situations[s];
        if acceptable {
            sit.status = Status::Deterministic;
            sit.stochastic_failures = 0;
            return "acceptable path: back to the deterministic units".into();
        }
        sit.stochastic_failures += 1;
        if sit.stochastic_failures < self.config.stochastic_episodes {
            return "not acceptable: keeps exploring".into();
        }
        sit.stochastic_failures = 0;
        sit.alternations += 1;
        let n = self.config.stochastic_episodes;
        let reinit = self.check_alternations(s);
        format!("{n} exploring episodes without an acceptable path: a failed alternation{reinit}")
    }

    /// Fig. 5: after `limit_of_iterations` alternations, back to the best model.
    fn check_alternations(&mut self, s: usize) -> String {
        let limit = self.learner.constants.strategy.limit_of_iterations;
        if self.situations[s].alternations < limit {
            return String::new();
        }
        self.situations[s].alternations = 0;
        self.situations[s].status = Status::Deterministic;
        self.stats.reinitialisations += 1;
        self.restore_best();
        format!("; {limit} alternations: the learner is reinitialised to the best model")
    }

    /// The learner scored `sc` in `origin`, better than the best model there (a qo-path
    /// it lacks, or the goal where it has none): it becomes a candidate on probation.
    fn start_probation(&mut self, origin: usize, sc: f64) -> String {
        let remaining: Vec<usize> = (0..self.situations.len())
            .filter(|&i| i != origin && self.situations[i].best_score.is_some())
            .collect();
        self.probation = Some(Probation {
            origin,
            origin_score: sc,
            remaining,
            scores: Vec::new(),
            episodes: 0,
        });
        self.check_probation_done().unwrap_or_else(|| {
            format!(
                "the learner scores {sc} where the best model scores less: a candidate on probation"
            )
        })
    }

    /// A candidate must score no lower than the best model in every known situation: a
    /// qo-path traded for a longer path elsewhere refuses it too (measured: such trades
    /// also spoilt paths in situations the robot had not driven, stop 17).
    fn after_probation(&mut self, s: usize, sc: f64) -> String {
        let best = self.situations[s].best_score;
        if best.is_some_and(|b| sc < b) {
            return self.refuse(&format!(
                "the candidate scored {sc} where the best model scores {}",
                best.unwrap_or(sc)
            ));
        }
        if let Some(p) = &mut self.probation {
            p.episodes += 1;
            p.remaining.retain(|&i| i != s);
            p.scores.push((s, sc));
        }
        self.check_probation_done()
            .unwrap_or_else(|| format!("the candidate scores {sc}: probation goes on"))
    }

    fn check_probation_done(&mut self) -> Option<String> {
        let p = self.probation.as_ref()?;
        if !p.remaining.is_empty() && p.episodes < self.config.probation_episodes {
            return None;
        }
        let p = self.probation.take()?;
        self.situations[p.origin].best_score = Some(p.origin_score);
        self.situations[p.origin].status = Status::Deterministic;
        for (s, sc) in p.scores {
            self.situations[s].best_score = Some(sc);
        }
        self.best = self.learner.clone();
        self.pending = false;
        self.refused = false;
        self.stats.promotions += 1;
        Some(format!(
            "the candidate scores {} here and no lower anywhere: it is the new best model",
            p.origin_score
        ))
    }

    /// A failed probation: the best model stays; the learner keeps its weights but drives
    /// only where the best model fails, and is not tried again until it learns more.
    fn refuse(&mut self, why: &str) -> String {
        self.stats.reverts += 1;
        self.probation = None;
        self.refused = true;
        format!("{why}: the best model stays; the learner drives only where it fails")
    }

    fn revert(&mut self, why: &str) -> String {
        self.stats.reverts += 1;
        self.probation = None;
        self.restore_best();
        format!("{why}: back to the best model")
    }

    fn restore_best(&mut self) {
        self.learner = self.best.clone();
        self.learner.state =
            crate::pathfinder::agent::LearningState::new(&self.learner.constants.learning);
        self.pending = false;
        self.refused = false;
        self.probation = None;
    }
}

/// The internal simulation's room when none is configured: walls at infinity.
const NO_WALLS: crate::world::geometry::Room = crate::world::geometry::Room {
    x0: f64::NEG_INFINITY,
    y0: f64::NEG_INFINITY,
    x1: f64::INFINITY,
    y1: f64::INFINITY,
};

/// Obstacles kept for the internal simulation, at most.
const MAX_PERCEIVED: usize = 256;

/// Re-learning in the internal simulation ([`crate::training::relearn`]; on when
/// `relearn_steps` > 0).
impl OnlineLearner {
    /// The obstacles perceived, for the internal simulation (forgotten when the goal changes).
    fn perceive(&mut self, goal: Point, obstacles: crate::world::scene::Scene) {
        let p = &mut self.relearning.perceived;
        let r = self.config.situation_radius;
        if p.goal.is_none_or(|g| (g - goal).norm() > r) {
            *p = Perceived {
                goal: Some(goal),
                ..Perceived::default()
            };
        }
        p.add(obstacles, MAX_PERCEIVED);
    }

    /// After an episode where the best model fails: that situation is re-learnt next.
    fn mark_for_relearning(&mut self, s: usize, ending: Ending) {
        let sit = &self.situations[s];
        let fails = sit.best_score.is_some_and(|b| b < GOAL_SCORE);
        let on = self.config.relearn_steps > 0 && ending != Ending::Interrupted;
        if on && fails && sit.relearns < self.config.relearn_tries {
            self.relearning.due = Some(s);
        }
    }

    /// Runs the re-learning due (after an episode in which the best model failed), if any:
    /// `relearn_steps` steps of Fig. 5 from that start in the perceived obstacles. What it
    /// did, also in the notes. Called before the next decision at the latest.
    pub fn relearn_pending(&mut self, rng: &mut Rng) -> Option<String> {
        if self.episode.is_some() || self.config.relearn_steps == 0 {
            return None;
        }
        let s = self.relearning.due.take()?;
        let note = self.relearn_situation(s, rng);
        self.notes.push(format!(
            "learning: situation {s} re-learnt in the internal simulation: {note}"
        ));
        Some(note)
    }

    fn relearn_situation(&mut self, s: usize, rng: &mut Rng) -> String {
        self.situations[s].relearns += 1;
        let (start, goal) = (self.situations[s].start, self.situations[s].goal);
        let r = self.config.situation_radius;
        let others: Vec<Point> = (self.situations.iter().enumerate())
            .filter(|(i, o)| *i != s && (o.goal - goal).norm() <= r)
            .map(|(_, o)| o.start)
            .collect();
        let room = self.config.room.unwrap_or(NO_WALLS);
        let ws = self.relearning.perceived.workspace(room, goal, Vec::new());
        if score_from(&self.best, &ws, start) >= GOAL_SCORE {
            return "the best model reaches the goal there in the perceived obstacles: nothing \
                    to re-learn"
                .into();
        }
        let rl = &mut self.relearning;
        let check = rl.check.get_or_insert_with(CheckSet::standard);
        let check_best = rl
            .check_best
            .get_or_insert_with(|| check.scores(&self.best));
        let seen: Vec<f64> = others
            .iter()
            .map(|o| score_from(&self.best, &ws, *o))
            .collect();
        let base = Baseline {
            best: &self.best,
            others: &seen,
            check: check_best,
        };
        let limits = Limits {
            steps: self.config.relearn_steps,
            length: self.config.relearn_length,
        };
        let out = relearn(base, &ws, start, &others, check, limits, rng);
        self.stats.relearn_runs += 1;
        self.stats.relearn_steps += out.steps;
        let done = format!("{} steps, {} stable path(s)", out.steps, out.successes);
        match out.agent {
            Some(a) => {
                self.promote_relearnt(a);
                format!("{done}: it reaches the goal and is no worse elsewhere: the new best model")
            }
            None if out.refused.is_empty() => format!("{done}: the best model stays"),
            None => format!("{done}: refused ({}): the best model stays", out.refused),
        }
    }

    /// A re-learnt path-finder becomes the best model (and the learner); every situation's
    /// score is measured again by it.
    fn promote_relearnt(&mut self, agent: Agent) {
        self.best = agent;
        self.restore_best();
        for sit in &mut self.situations {
            sit.best_score = None;
            sit.status = Status::Deterministic;
            sit.deterministic_failures = 0;
            sit.stochastic_failures = 0;
            sit.alternations = 0;
        }
        self.relearning.check_best = None;
        self.stats.relearn_promotions += 1;
    }
}

/// One episode in a static workspace, as the demo's simulator runs it (the robot moves to
/// each step's target): for tests and for measuring the learner without DDS.
pub fn simulate_episode(
    learner: &mut OnlineLearner,
    ws: &crate::world::workspace::Workspace,
    start: Point,
    rng: &mut Rng,
) -> EpisodeReport {
    let k = learner.learner.constants.signals;
    learner.new_goal();
    let mut robot = start;
    loop {
        let Some(decision) = learner.decide(robot, ws.goal, ws.goal, &ws.obstacles, rng) else {
            unreachable!("a new goal always begins an episode");
        };
        let to = decision.target;
        let outcome = crate::pathfinder::reinforcement::reinforce(
            robot,
            to,
            ws.goal,
            &ws.obstacles,
            &ws.room,
            &k,
        );
        if let Some(report) = learner.learn(&decision, &outcome, robot, to) {
            return report;
        }
        robot = to;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pathfinder::paths::run_path;
    use crate::rng::seeded;
    use crate::training::model::Model;
    use crate::training::trainer::verify;
    use crate::world::geometry::Circle;
    use crate::world::workspace::Workspace;

    fn shipped() -> Agent {
        let text = include_str!("../../config/models/paper.yaml");
        match Model::from_yaml_str(text, std::path::Path::new("config/models/paper.yaml")) {
            Ok(m) => m.to_agent(),
            Err(e) => panic!("{e}"),
        }
    }

    fn changed() -> Workspace {
        let text = include_str!("../../config/workspaces/changed.yaml");
        Workspace::from_yaml_str(text, "changed.yaml").unwrap_or_else(|e| panic!("{e}"))
    }

    /// How a hand-made episode ends.
    #[derive(Clone, Copy)]
    enum End {
        /// At the goal in one straight step, clearance 1: a qo-path.
        Qo,
        /// At the goal, clearance 0.17: acceptable (> 0.15) but not qo (< 0.2).
        Acceptable,
        Collision,
    }

    const A: (Point, Point) = (Point::new(1.0, 1.0), Point::new(5.0, 1.0));
    const B: (Point, Point) = (Point::new(1.0, 9.0), Point::new(5.0, 9.0));

    /// One episode of one step with a made-up outcome; returns the decision and report.
    fn episode(
        l: &mut OnlineLearner,
        (start, goal): (Point, Point),
        end: End,
        rng: &mut Rng,
    ) -> (Decision, EpisodeReport) {
        l.new_goal();
        // An obstacle beside A's straight line: the shipped model's hidden units are fed by
        // the repulsion signals only (learning.hidden_inputs), so with nothing perceived
        // they are silent and the deterministic phase could change no weight.
        let obstacles = [Circle::new(2.5, 1.9, 0.5)];
        let d = l
            .decide(start, goal, goal, &obstacles, rng)
            .unwrap_or_else(|| panic!("an episode begins"));
        let (to, z, clearance, collision) = match end {
            End::Qo => (goal, 1.0, 1.0, false),
            End::Acceptable => (goal, 1.0, 0.17, false),
            End::Collision => (d.target, -1.0, 0.0, true),
        };
        let outcome = StepOutcome {
            z,
            clearance,
            collision,
            goal_reached: !collision,
            signals: d.signals,
        };
        let r = l
            .learn(&d, &outcome, start, to)
            .unwrap_or_else(|| panic!("the episode ends"));
        (d, r)
    }

    /// The steps of Fig. 5 across episodes, up to a candidate on probation: A fails with
    /// the deterministic units (delayed changes applied), B is solved by the best model,
    /// A explores with σ = sigma_initial, finds an acceptable path, then a qo-path.
    fn up_to_probation(rng: &mut Rng) -> (OnlineLearner, Agent) {
        let original = shipped();
        let mut l = OnlineLearner::new(original.clone(), OnlineConfig::default());
        let (_, r) = episode(&mut l, A, End::Collision, rng);
        assert_eq!((r.phase, r.score), (Phase::Deterministic, -1.0));
        assert!(
            r.note.contains("delayed weight changes applied"),
            "{}",
            r.note
        );
        assert_ne!(l.learner().generator, original.generator);
        assert_eq!(
            l.best().generator,
            original.generator,
            "the best model is kept"
        );
        let (_, r) = episode(&mut l, B, End::Qo, rng);
        assert_eq!((r.phase, r.score), (Phase::Best, 1.0), "{}", r.note);
        let (d, r) = episode(&mut l, A, End::Acceptable, rng);
        assert_eq!(r.phase, Phase::Stochastic, "explores only where it failed");
        assert!(
            (d.activity.sigma - 0.2).abs() < 1e-12,
            "σ starts at sigma_initial"
        );
        assert!(r.acceptable && !r.qo);
        let (_, r) = episode(&mut l, A, End::Qo, rng);
        assert_eq!(r.phase, Phase::Deterministic, "back to deterministic units");
        assert!(r.note.contains("probation"), "{}", r.note);
        (l, original)
    }

    #[test]
    fn a_candidate_worse_where_the_best_model_was_good_is_dropped() {
        let mut rng = seeded(3);
        let (mut l, original) = up_to_probation(&mut rng);
        let learnt = l.learner().generator.clone();
        let (_, r) = episode(&mut l, B, End::Collision, &mut rng);
        assert_eq!(r.phase, Phase::Probation);
        assert!(r.note.contains("the best model stays"), "{}", r.note);
        assert_eq!(l.best().generator, original.generator);
        assert_eq!(
            l.learner().generator,
            learnt,
            "the refused learner keeps what it learnt where the best model fails"
        );
        assert_eq!((l.stats().reverts, l.stats().promotions), (1, 0));
        assert_eq!(l.stats().exploring_episodes, 1);
        let (_, r) = episode(&mut l, B, End::Qo, &mut rng);
        assert_eq!(r.phase, Phase::Best);
        let (_, r) = episode(&mut l, A, End::Qo, &mut rng);
        assert_eq!(r.phase, Phase::Deterministic, "the learner drives A");
        assert!(r.note.contains("refused candidate"), "{}", r.note);
        assert_eq!(l.stats().promotions, 0, "not tried again unchanged");
    }

    #[test]
    fn a_candidate_that_trades_a_qo_path_for_a_longer_path_is_refused() {
        let mut rng = seeded(3);
        let (mut l, original) = up_to_probation(&mut rng);
        // B: the best model's qo-path (1) becomes a longer path to the goal (0.5).
        let (_, r) = episode(&mut l, B, End::Acceptable, &mut rng);
        assert_eq!(r.phase, Phase::Probation);
        assert!(r.note.contains("the best model stays"), "{}", r.note);
        assert_eq!(l.best().generator, original.generator);
    }

    #[test]
    fn the_goal_where_the_best_model_collides_makes_a_candidate() {
        let mut rng = seeded(3);
        let mut l = OnlineLearner::new(shipped(), OnlineConfig::default());
        episode(&mut l, A, End::Collision, &mut rng);
        let (_, r) = episode(&mut l, A, End::Acceptable, &mut rng);
        assert_eq!(r.phase, Phase::Stochastic);
        let (_, r) = episode(&mut l, A, End::Acceptable, &mut rng);
        assert_eq!(r.phase, Phase::Deterministic);
        // No other situation is known, so the probation is over at once.
        assert!(r.note.contains("scores 0.5 here"), "{}", r.note);
        assert_eq!(l.stats().promotions, 1);
        let (_, r) = episode(&mut l, A, End::Acceptable, &mut rng);
        assert_eq!(r.phase, Phase::Best, "the goal is the best model's now");
    }

    /// Stop 16: in the changed workspace the rounds reached the goal from (9, 1) but the
    /// saved model never did, in none of seeds 1–20: only a qo-path made a candidate, and
    /// the learner has none there. A goal where the best model collides makes one now.
    #[test]
    fn the_saved_model_never_gained_in_the_changed_workspace() {
        let ws = changed();
        let paper = Workspace::paper();
        let goals = |a: &Agent| goal_starts(a, &ws);
        let before = goals(&shipped());
        assert!(before < ws.training_starts.len());
        let mut gained = 0;
        for seed in 1..=20 {
            let mut l = OnlineLearner::new(shipped(), OnlineConfig::default());
            let per_round = rounds(&mut l, &ws, 10, &mut seeded(seed));
            assert!(
                per_round.iter().all(|g| *g >= per_round[0]),
                "{per_round:?}"
            );
            assert!(goals(l.best()) >= before, "seed {seed}");
            gained += usize::from(goals(l.best()) > before);
            assert_eq!(qo_starts(l.best(), &paper), paper.training_starts.len());
        }
        assert!(
            gained >= 2,
            "the saved model gained in {gained} of 20 seeds"
        );
    }

    #[test]
    fn a_candidate_no_worse_anywhere_becomes_the_best_model() {
        let mut rng = seeded(3);
        let (mut l, original) = up_to_probation(&mut rng);
        let learnt = l.learner().generator.clone();
        let (_, r) = episode(&mut l, B, End::Qo, &mut rng);
        assert_eq!(r.phase, Phase::Probation);
        assert!(r.note.contains("new best model"), "{}", r.note);
        assert_eq!(l.best().generator, learnt);
        assert_ne!(l.best().generator, original.generator);
        assert_eq!(l.stats().promotions, 1);
        let (_, r) = episode(&mut l, A, End::Qo, &mut rng);
        assert_eq!(r.phase, Phase::Best, "A is now solved by the best model");
    }

    #[test]
    fn exploration_goes_on_past_a_prevented_collision_and_the_path_does_not_count() {
        let mut rng = seeded(6);
        let mut l = OnlineLearner::new(shipped(), OnlineConfig::default());
        episode(&mut l, A, End::Collision, &mut rng);
        l.new_goal();
        let (start, goal) = A;
        let d = l
            .decide(start, goal, goal, &[], &mut rng)
            .unwrap_or_else(|| panic!());
        assert_eq!(l.phase(), Some(Phase::Stochastic));
        let hit = StepOutcome {
            z: -1.0,
            clearance: 0.0,
            collision: true,
            goal_reached: false,
            signals: d.signals,
        };
        let before = l.learner().generator.clone();
        assert!(l.learn_shielded(&d, &hit, start, d.target, false).is_none());
        assert_ne!(
            l.learner().generator,
            before,
            "learnt from the proposed step"
        );
        let d = l
            .decide(start, goal, goal, &[], &mut rng)
            .unwrap_or_else(|| panic!());
        let there = StepOutcome {
            z: 1.0,
            clearance: 1.0,
            collision: false,
            goal_reached: true,
            signals: d.signals,
        };
        let r = l
            .learn(&d, &there, start, goal)
            .unwrap_or_else(|| panic!("the episode ends at the goal"));
        assert_eq!((r.ending, r.score), (Ending::Goal, -1.0));
        assert!(!r.acceptable && !r.qo);
        assert!(r.note.contains("1 collision(s) prevented"), "{}", r.note);
        let s = l.stats();
        assert_eq!((s.collisions, s.exploration_collisions), (1, 0));
        assert_eq!(s.exploration_prevented_collisions, 1);
        // In a deterministic episode the same step ends it; the best model drives on.
        let mut l = OnlineLearner::new(shipped(), OnlineConfig::default());
        l.new_goal();
        let d = l
            .decide(start, goal, goal, &[], &mut rng)
            .unwrap_or_else(|| panic!());
        let r = l
            .learn_shielded(&d, &hit, start, d.target, false)
            .unwrap_or_else(|| panic!("a prevented collision ends it"));
        assert_eq!(
            (r.phase, r.ending),
            (Phase::Deterministic, Ending::PreventedCollision)
        );
        assert!(l.decide(start, goal, goal, &[], &mut rng).is_none());
    }

    /// Regression (stop 19): with the general model's step bound no proposed step reaches
    /// an obstacle, so the shield prevented no collision; it slid the learner's stalled
    /// steps round obstacles instead, and a candidate that reached goals only so became
    /// the best model (DDS demo, changed workspace: the saved model then reached 2 of 6
    /// goals alone, the shipped one 4).
    #[test]
    fn a_goal_reached_through_a_slid_step_is_not_the_learners_own() {
        let mut rng = seeded(6);
        // A deterministic episode of the learner: the best model fails A first, then A
        // explores, reaches an acceptable path, and is back to the deterministic units.
        let mut l = OnlineLearner::new(shipped(), OnlineConfig::default());
        episode(&mut l, A, End::Collision, &mut rng);
        episode(&mut l, A, End::Acceptable, &mut rng);
        let (phase, r) = slid_then_goal(&mut l, A, Point::new(3.0, 1.0), &mut rng);
        assert_eq!(phase, Phase::Deterministic);
        assert_eq!((r.ending, r.score), (Ending::Goal, 0.0), "{}", r.note);
        assert!(!r.qo && !r.acceptable);
        assert!(
            r.note.contains("1 step(s) slid by the shield"),
            "{}",
            r.note
        );
        assert_eq!(l.stats().promotions, 0, "no candidate from a slid goal");
        // The best model's episodes keep their scores as driven.
        let mut l = OnlineLearner::new(shipped(), OnlineConfig::default());
        episode(&mut l, B, End::Qo, &mut rng);
        let (phase, r) = slid_then_goal(&mut l, B, Point::new(3.0, 9.0), &mut rng);
        assert_eq!((phase, r.ending), (Phase::Best, Ending::Goal));
        assert!(r.score > 0.0, "{}", r.note);
    }

    /// A new episode from `start`: a safe step to `mid` that the shield slid, then a step to
    /// the goal. The episode's phase and its report.
    fn slid_then_goal(
        l: &mut OnlineLearner,
        (start, goal): (Point, Point),
        mid: Point,
        rng: &mut Rng,
    ) -> (Phase, EpisodeReport) {
        let safe = |d: &Decision, at_goal: bool| StepOutcome {
            z: if at_goal { 1.0 } else { 0.0 },
            clearance: 1.0,
            collision: false,
            goal_reached: at_goal,
            signals: d.signals,
        };
        l.new_goal();
        let d = l
            .decide(start, goal, goal, &[], rng)
            .unwrap_or_else(|| panic!("an episode begins"));
        let phase = l.phase().unwrap_or_else(|| panic!("an episode runs"));
        let slid = l.learn_shielded(&d, &safe(&d, false), start, mid, true);
        assert!(slid.is_none(), "the slid step ends nothing");
        let d = l
            .decide(mid, goal, goal, &[], rng)
            .unwrap_or_else(|| panic!("the episode goes on"));
        let r = l
            .learn(&d, &safe(&d, true), mid, goal)
            .unwrap_or_else(|| panic!("the episode ends at the goal"));
        (phase, r)
    }

    #[test]
    fn sigma_stays_below_sigma_max_while_exploring() {
        let mut rng = seeded(4);
        let config = OnlineConfig {
            sigma_max: 0.3,
            ..OnlineConfig::default()
        };
        let mut l = OnlineLearner::new(shipped(), config);
        episode(&mut l, A, End::Collision, &mut rng);
        l.new_goal();
        let (start, goal) = A;
        let mut sigmas = Vec::new();
        for _ in 0..5 {
            let d = l
                .decide(start, goal, goal, &[], &mut rng)
                .unwrap_or_else(|| panic!());
            sigmas.push(d.activity.sigma);
            // z = −1 without a collision: |h| is large and ĥ grows (eq. 20).
            let outcome = StepOutcome {
                z: -1.0,
                clearance: 1.0,
                collision: false,
                goal_reached: false,
                signals: d.signals,
            };
            assert!(l.learn(&d, &outcome, start, start).is_none());
        }
        assert_eq!(l.phase(), Some(Phase::Stochastic));
        assert!((sigmas[0] - 0.2).abs() < 1e-12, "{sigmas:?}");
        assert!(sigmas.iter().all(|s| *s <= 0.3 + 1e-12), "{sigmas:?}");
        assert!((sigmas[4] - 0.3).abs() < 1e-12, "the cap binds: {sigmas:?}");
    }

    #[test]
    fn the_deterministic_units_run_first_and_a_qo_path_changes_no_weight() {
        let ws = Workspace::paper();
        let original = shipped();
        let mut l = OnlineLearner::new(original.clone(), OnlineConfig::default());
        let mut rng = seeded(1);
        let start = Point::new(3.0, 3.0);
        let r = simulate_episode(&mut l, &ws, start, &mut rng);
        assert_eq!(
            (r.phase, r.ending, r.qo),
            (Phase::Deterministic, Ending::Goal, true)
        );
        let det = run_path(&original, &ws, start, 500);
        assert_eq!(
            (r.steps, r.length),
            (det.steps, det.length),
            "the deterministic path"
        );
        assert_eq!(l.learner().generator, original.generator);
        let r = simulate_episode(&mut l, &ws, start, &mut rng);
        assert_eq!(r.phase, Phase::Best);
    }

    /// Rounds of every start in turn; per round the goals reached.
    fn rounds(l: &mut OnlineLearner, ws: &Workspace, n: usize, rng: &mut Rng) -> Vec<usize> {
        (0..n)
            .map(|_| {
                ws.training_starts
                    .iter()
                    .filter(|s| simulate_episode(l, ws, **s, rng).ending == Ending::Goal)
                    .count()
            })
            .collect()
    }

    /// The training starts from which `agent`, driving alone, reaches the goal.
    fn goal_starts(agent: &Agent, ws: &Workspace) -> usize {
        ws.training_starts
            .iter()
            .filter(|s| verify(agent, ws, **s).outcome == crate::pathfinder::paths::Outcome::Goal)
            .count()
    }

    fn qo_starts(agent: &Agent, ws: &Workspace) -> usize {
        let c = agent.constants.criteria;
        ws.training_starts
            .iter()
            .filter(|s| verify(agent, ws, **s).qo(&c))
            .count()
    }

    #[test]
    fn rounds_never_fall_below_the_first_and_the_best_model_keeps_its_starts() {
        let paper = Workspace::paper();
        for ws in [paper.clone(), changed()] {
            let mut l = OnlineLearner::new(shipped(), OnlineConfig::default());
            let goals = rounds(&mut l, &ws, 4, &mut seeded(2));
            assert!(goals.iter().all(|g| *g >= goals[0]), "{goals:?}");
            assert!(qo_starts(l.best(), &paper) >= qo_starts(&shipped(), &paper));
            assert!(goal_starts(l.best(), &ws) >= goal_starts(&shipped(), &ws));
            assert!(qo_starts(l.best(), &ws) >= qo_starts(&shipped(), &ws));
        }
    }

    #[test]
    fn same_seed_and_inputs_give_the_same_learning_bit_for_bit() {
        let ws = changed();
        let run = || {
            let mut l = OnlineLearner::new(shipped(), OnlineConfig::default());
            let mut rng = seeded(5);
            let reports: Vec<EpisodeReport> = (0..3)
                .flat_map(|_| ws.training_starts.clone())
                .map(|s| simulate_episode(&mut l, &ws, s, &mut rng))
                .collect();
            (
                reports,
                l.learner().clone(),
                l.best().clone(),
                l.stats().clone(),
            )
        };
        let (a, b) = (run(), run());
        assert!(
            a.3.exploring_episodes > 0,
            "the changed workspace makes it explore"
        );
        assert_eq!(a, b);
    }
}
