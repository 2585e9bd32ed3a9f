//! Re-learning a failing start in the node's own simulation of what it perceived (beyond the
//! paper's on-line rule, issue 24 part 2). The paper's robot learns in simulation: §5's
//! strategy (Fig. 5, [`discover_stable_qo_path`]) re-learns from a start with tens of
//! thousands of steps, where a robot's episode gives a few. So at the end of an episode in
//! which the best model failed, the on-line learner runs Fig. 5 from that start, in a
//! workspace made of the obstacles it perceived while driving there, with a step budget; a
//! path-finder so learnt replaces the best model only when, in that simulation, it reaches
//! the goal from the failing start and is no worse ([`no_worse`]) from the other starts
//! seen there and on a small fixed check set ([`CheckSet`]). Deterministic given the RNG
//! passed in; no I/O, no clock.

use crate::pathfinder::agent::{Agent, LearningState};
use crate::pathfinder::paths::{Outcome, PathResult, run_path};
use crate::rng::Rng;
use crate::training::trainer::{Reinit, Task, discover_stable_qo_path};
use crate::world::geometry::{Circle, Point, Room};
use crate::world::random_workspace::evaluation_spec;
use crate::world::scene::Scene;
use crate::world::segment::Segment;
use crate::world::workspace::Workspace;

/// Two perceived obstacles closer than this (centres or ends, and radii; model units) are
/// one.
const SAME_OBSTACLE: f64 = 0.05;

/// The obstacles perceived while driving towards one goal, each kept once.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Perceived {
    pub circles: Vec<Circle>,
    pub segments: Vec<Segment>,
    /// The goal they were perceived on the way to.
    pub goal: Option<Point>,
}

impl Perceived {
    /// Adds what one decision saw (at most `max` obstacles are kept: the first seen).
    pub fn add(&mut self, scene: Scene, max: usize) {
        for c in scene.circles {
            let same = |k: &Circle| {
                (k.center - c.center).norm() < SAME_OBSTACLE
                    && (k.radius - c.radius).abs() < SAME_OBSTACLE
            };
            if self.len() < max && !self.circles.iter().any(same) {
                self.circles.push(*c);
            }
        }
        for s in scene.segments {
            let same = |k: &Segment| {
                (k.a - s.a).norm() < SAME_OBSTACLE
                    && (k.b - s.b).norm() < SAME_OBSTACLE
                    && (k.radius - s.radius).abs() < SAME_OBSTACLE
            };
            if self.len() < max && !self.segments.iter().any(same) {
                self.segments.push(*s);
            }
        }
    }

    pub fn len(&self) -> usize {
        self.circles.len() + self.segments.len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The internal simulation: the perceived obstacles (standing still) in `room`, towards
    /// `goal`, with `starts` as its training starts.
    pub fn workspace(&self, room: Room, goal: Point, starts: Vec<Point>) -> Workspace {
        let mut circles = self.circles.clone();
        circles.iter_mut().for_each(|c| c.velocity = Point::zeros());
        Workspace {
            name: "perceived".into(),
            room,
            goal,
            goal_velocity: Point::zeros(),
            obstacles: circles,
            segments: self.segments.clone(),
            solids: Vec::new(),
            training_starts: starts,
        }
    }
}

/// The score of a path (the on-line learner's episode score: 1 qo-path, 0.5 goal, 0 step
/// limit, −1 collision).
pub fn path_score(p: &PathResult, agent: &Agent) -> f64 {
    match p.outcome {
        Outcome::Goal if p.qo(&agent.constants.criteria) => 1.0,
        Outcome::Goal => 0.5,
        Outcome::Timeout => 0.0,
        Outcome::Collision => -1.0,
    }
}

/// `agent`'s deterministic path from `start` in `ws`, scored.
pub fn score_from(agent: &Agent, ws: &Workspace, start: Point) -> f64 {
    let p = run_path(agent, ws, start, agent.constants.strategy.max_path_steps);
    path_score(&p, agent)
}

/// The rule of "no worse" for one start: where the best model reaches the goal the candidate
/// must too (a qo-path may become a longer path to the goal), and where the best model stops
/// at the step limit the candidate must not collide.
pub fn no_worse(candidate: f64, best: f64) -> bool {
    candidate >= best.min(0.5)
}

/// A small fixed set of (workspace, start) the re-learnt path-finder must be no worse on:
/// the paper's workspace's 14 training starts and 64 workspaces of the evaluation's generator
/// (config/experiments.yaml `evaluate`, one start each) with seeds 700000–700063 (neither
/// trained on, validated on nor held out; docs/evaluate-notes.md names those ranges).
#[derive(Clone, Debug)]
pub struct CheckSet {
    pub cases: Vec<(Workspace, Point)>,
}

/// The first seed of the check set's random workspaces.
pub const CHECK_SEEDS: std::ops::Range<u64> = 700_000..700_064;

impl CheckSet {
    pub fn standard() -> CheckSet {
        let paper = Workspace::paper();
        let mut cases: Vec<(Workspace, Point)> = paper
            .training_starts
            .iter()
            .map(|s| (paper.clone(), *s))
            .collect();
        let spec = evaluation_spec(paper.room, 1);
        for seed in CHECK_SEEDS {
            let w = crate::world::random_workspace::for_seed(&spec, seed).workspace;
            if let Some(s) = w.training_starts.first().copied() {
                cases.push((w, s));
            }
        }
        CheckSet { cases }
    }

    /// `agent`'s score on every case.
    pub fn scores(&self, agent: &Agent) -> Vec<f64> {
        let score = |(w, s): &(Workspace, Point)| score_from(agent, w, *s);
        self.cases.iter().map(score).collect()
    }
}

/// What one re-learning did.
#[derive(Clone, Debug, PartialEq)]
pub struct Relearnt {
    /// The path-finder that passed the checks (None: the best model stays).
    pub agent: Option<Agent>,
    /// Training steps spent (every step of every Fig. 5 path).
    pub steps: u64,
    /// Fig. 5 runs that ended with a stable path from the failing start.
    pub successes: u32,
    /// Why the last success was refused (empty when none was).
    pub refused: String,
}

/// The best model and its scores where the candidate is checked.
#[derive(Clone, Copy, Debug)]
pub struct Baseline<'a> {
    pub best: &'a Agent,
    /// The best model's scores from the other starts seen in `ws`.
    pub others: &'a [f64],
    /// The best model's scores on the check set.
    pub check: &'a [f64],
}

/// How much one re-learning may do.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// Training steps (every step of every path of Fig. 5).
    pub steps: u64,
    /// A path of Fig. 5 counts (as acceptable, eq. 12, and as the stable path, eq. 13) when
    /// shorter than this × the start's distance to the goal, with the qo clearance.
    pub length: f64,
}

/// Fig. 5 from `failing` in `ws` (the internal simulation) within `limits.steps` steps, from
/// the best model's weights, with the length criterion `limits.length` in place of eqs. 12
/// and 13's (a path that short may not exist past the obstacle that made the best model
/// fail). Each stable result is checked ([`refusal`]); one refused starts Fig. 5 again from
/// the best model, while steps are left.
pub fn relearn(
    base: Baseline,
    ws: &Workspace,
    failing: Point,
    others: &[Point],
    check: &CheckSet,
    limits: Limits,
    rng: &mut Rng,
) -> Relearnt {
    let budget = limits.steps;
    let c = base.best.constants;
    let mut criteria = c.criteria;
    criteria.k_qo_length = limits.length;
    criteria.k_acc_length = limits.length;
    let mut out = Relearnt {
        agent: None,
        steps: 0,
        successes: 0,
        refused: String::new(),
    };
    while out.steps < budget {
        let mut cand = base.best.clone();
        cand.state = LearningState::new(&c.learning);
        let task = Task {
            start: failing,
            criteria,
            enough_experience: c.strategy.enough_experience,
            max_steps: budget - out.steps,
        };
        let run = discover_stable_qo_path(&mut cand, ws, &task, Reinit::Restore(base.best), rng);
        out.steps += run.steps.max(1);
        if !run.success {
            break;
        }
        out.successes += 1;
        match refusal(&cand, base, ws, failing, others, check) {
            None => {
                cand.state = LearningState::new(&c.learning);
                out.agent = Some(cand);
                out.refused.clear();
                break;
            }
            Some(why) => out.refused = why,
        }
    }
    out
}

/// Why `cand` may not replace the best model (None: it may).
fn refusal(
    cand: &Agent,
    base: Baseline,
    ws: &Workspace,
    failing: Point,
    others: &[Point],
    check: &CheckSet,
) -> Option<String> {
    if score_from(cand, ws, failing) < 0.5 {
        return Some("it does not reach the goal from the failing start".into());
    }
    let worse = |c: &[f64], b: &[f64]| c.iter().zip(b).filter(|(c, b)| !no_worse(**c, **b)).count();
    let seen: Vec<f64> = others.iter().map(|s| score_from(cand, ws, *s)).collect();
    let n = worse(&seen, base.others);
    if n > 0 {
        return Some(format!("it is worse from {n} other start(s) seen here"));
    }
    let n = worse(&check.scores(cand), base.check);
    (n > 0).then(|| format!("it is worse on {n} case(s) of the check set"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::seeded;
    use crate::training::model::Model;
    use crate::training::online_learning::{OnlineConfig, OnlineLearner, simulate_episode};

    fn general() -> Agent {
        let text = include_str!("../../config/models/general.yaml");
        match Model::from_yaml_str(text, std::path::Path::new("config/models/general.yaml")) {
            Ok(m) => m.to_agent(),
            Err(e) => panic!("{e}"),
        }
    }

    /// Validation workspace 600461 of the evaluation's generator with 4 starts (the first
    /// measurement of docs/online-learning.md): the default model fails from start 0 alone.
    fn failing_workspace() -> Workspace {
        let spec = evaluation_spec(Workspace::paper().room, 4);
        crate::world::random_workspace::for_seed(&spec, 600_461).workspace
    }

    /// Two rounds of the workspace's starts, learning on line with re-learning on.
    fn learnt(ws: &Workspace, seed: u64) -> OnlineLearner {
        let cfg = OnlineConfig {
            relearn_steps: 50_000,
            room: Some(ws.room),
            ..OnlineConfig::default()
        };
        let mut l = OnlineLearner::new(general(), cfg);
        let mut rng = seeded(seed);
        for _ in 0..2 {
            for s in &ws.training_starts {
                simulate_episode(&mut l, ws, *s, &mut rng);
            }
        }
        l
    }

    #[test]
    fn a_failing_start_is_repaired_by_relearning_and_nothing_checked_gets_worse() {
        let ws = failing_workspace();
        let before: Vec<f64> = (ws.training_starts.iter())
            .map(|s| score_from(&general(), &ws, *s))
            .collect();
        assert!(
            before[0] < 0.5 && before[1..].iter().all(|b| *b >= 0.5),
            "{before:?}"
        );
        let l = learnt(&ws, 1);
        assert!(l.stats().relearn_promotions >= 1, "{:?}", l.stats());
        assert!(l.stats().relearn_steps <= 3 * 50_000 + 3 * 500);
        let after: Vec<f64> = (ws.training_starts.iter())
            .map(|s| score_from(l.best(), &ws, *s))
            .collect();
        assert!(after[0] >= 0.5, "not repaired: {after:?}");
        assert!(
            after.iter().zip(&before).all(|(a, b)| no_worse(*a, *b)),
            "{after:?}"
        );
        let check = CheckSet::standard();
        let (old, new) = (check.scores(&general()), check.scores(l.best()));
        assert!(
            new.iter().zip(&old).all(|(n, o)| no_worse(*n, *o)),
            "{new:?} {old:?}"
        );
        // Deterministic given the seed.
        assert_eq!(learnt(&ws, 1).best(), l.best());
    }

    #[test]
    fn a_candidate_worse_on_the_check_set_is_refused() {
        let ws = failing_workspace();
        let best = general();
        // One check case, start 0, where the best model is said to reach the goal: the
        // candidate (the best model itself, which fails there) loses it and is refused,
        // though it reaches the goal from the start it re-learnt (start 1) and from the
        // other starts seen.
        let check = CheckSet {
            cases: vec![(ws.clone(), ws.training_starts[0])],
        };
        let others = [ws.training_starts[2]];
        let seen = [score_from(&best, &ws, others[0])];
        let base = Baseline {
            best: &best,
            others: &seen,
            check: &[0.5],
        };
        let why = refusal(&best, base, &ws, ws.training_starts[1], &others, &check);
        assert!(
            why.as_deref().is_some_and(|w| w.contains("check set")),
            "{why:?}"
        );
        let base = Baseline {
            check: &[score_from(&best, &ws, ws.training_starts[0])],
            ..base
        };
        assert_eq!(
            refusal(&best, base, &ws, ws.training_starts[1], &others, &check),
            None
        );
    }
}
