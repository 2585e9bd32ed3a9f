//! Training: the strategy for discovering a stable qo-path (§4.2, Fig. 5, SPEC.md D11) and
//! the incremental multi-start training of §5.2.

use crate::pathfinder::agent::Agent;
use crate::pathfinder::constants::{
    Constants, PathCriteria, Phase, ReinitRule, RevertRule, StartOrder,
};
use crate::pathfinder::network::{Principle, Units};
use crate::pathfinder::paths::{Learning, PathOptions, PathResult, generate_path};
use crate::rng::Rng;
use crate::world::geometry::Point;
use crate::world::workspace::Workspace;
use serde::{Deserialize, Serialize};

/// The counts of one run of Fig. 5 (what Tables 3 and 4 report).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RunStats {
    /// Every robot step of every path, through all reinitialisations (Table 3).
    pub steps: u64,
    pub paths: u64,
    pub stochastic_paths: u64,
    pub deterministic_paths: u64,
    /// Times both networks were reinitialised (Table 4).
    pub reinitialisations: u32,
    /// Deterministic/stochastic phase alternations, in all.
    pub alternations: u32,
    /// Alternations whose stochastic phase found no acceptable path (D11).
    pub failed_stochastic_phases: u32,
    /// A stable qo-path was found within the step budget.
    pub success: bool,
}

impl RunStats {
    fn add_path(&mut self, p: &PathResult, units: Units) {
        self.steps += p.steps as u64;
        self.paths += 1;
        match units {
            Units::Stochastic => self.stochastic_paths += 1,
            Units::Deterministic => self.deterministic_paths += 1,
        }
    }

    fn absorb(&mut self, o: &RunStats) {
        self.steps += o.steps;
        self.paths += o.paths;
        self.stochastic_paths += o.stochastic_paths;
        self.deterministic_paths += o.deterministic_paths;
        self.reinitialisations += o.reinitialisations;
        self.alternations += o.alternations;
        self.failed_stochastic_phases += o.failed_stochastic_phases;
    }
}

/// What to do when `limit_of_iterations` alternations found no qo-path.
pub enum Reinit<'a> {
    /// §5.1: zero step generator, fresh random critic.
    Fresh,
    /// §5.2: go back to the path-finder as it was when this start's learning began.
    Restore(&'a Agent),
}

/// The per-start settings of Fig. 5.
#[derive(Clone, Copy, Debug)]
pub struct Task {
    pub start: Point,
    pub criteria: PathCriteria,
    /// Acceptable paths that end a stochastic phase.
    pub enough_experience: usize,
    /// Step budget of this task.
    pub max_steps: u64,
}

fn path_opts(agent: &Agent, units: Units, learning: Learning) -> PathOptions {
    PathOptions {
        units,
        learning,
        record: false,
        max_steps: agent.constants.strategy.max_path_steps,
    }
}

/// The deterministic phase (§4.2): deterministic units, delayed learning, until a qo-path,
/// a path of `max_path_steps` steps or `max_deterministic_paths` paths without a qo-path.
/// Returns true when a qo-path was generated (the weights then stay as they are).
pub fn deterministic_phase(
    agent: &mut Agent,
    ws: &Workspace,
    task: &Task,
    stats: &mut RunStats,
    rng: &mut Rng,
) -> bool {
    let st = agent.constants.strategy;
    let mut best = f64::INFINITY;
    let mut since_best = 0;
    for _ in 0..st.max_deterministic_paths {
        if stats.steps >= task.max_steps {
            return false;
        }
        let opts = path_opts(agent, Units::Deterministic, Learning::Delayed);
        let (path, delta) = generate_path(agent, ws, task.start, opts, rng);
        stats.add_path(&path, Units::Deterministic);
        if path.qo(&task.criteria) {
            return true;
        }
        let shortfall = qo_shortfall(&path, &task.criteria);
        if shortfall < best {
            best = shortfall;
            since_best = 0;
        } else {
            since_best += 1;
        }
        if st.deterministic_patience > 0 && since_best >= st.deterministic_patience {
            return false;
        }
        if let Some(d) = delta {
            agent.generator.add(&d);
        }
        if path.steps >= st.max_path_steps {
            return false;
        }
    }
    false
}

/// How far a path is from a qo-path (eq. 13): the excess length over k_qo_length·d plus the
/// missing clearance, both relative; 0 for a qo-path, infinite when it misses the goal.
fn qo_shortfall(p: &PathResult, c: &PathCriteria) -> f64 {
    if p.outcome != crate::pathfinder::paths::Outcome::Goal {
        return f64::INFINITY;
    }
    let d = p.start_distance.max(f64::MIN_POSITIVE);
    (p.length / d - c.k_qo_length).max(0.0) + (c.k_qo_clear - p.min_clearance).max(0.0)
}

/// The stochastic phase: stochastic units, immediate learning, until `enough_experience`
/// acceptable paths; false when `max_stochastic_paths` paths in a row were not acceptable.
fn stochastic_phase(
    agent: &mut Agent,
    ws: &Workspace,
    task: &Task,
    stats: &mut RunStats,
    rng: &mut Rng,
) -> bool {
    let st = agent.constants.strategy;
    let mut acceptable = 0;
    let mut since_acceptable = 0;
    while stats.steps < task.max_steps {
        let opts = path_opts(agent, Units::Stochastic, Learning::Immediate);
        let (path, _) = generate_path(agent, ws, task.start, opts, rng);
        stats.add_path(&path, Units::Stochastic);
        if path.acceptable(&task.criteria) {
            acceptable += 1;
            since_acceptable = 0;
            if acceptable >= task.enough_experience {
                return true;
            }
        } else {
            since_acceptable += 1;
            if since_acceptable >= st.max_stochastic_paths {
                return false;
            }
        }
    }
    false
}

/// Fig. 5: `discover_stable_qo-path` from `task.start`. On success the agent's deterministic
/// step generator produces a qo-path from the start.
pub fn discover_stable_qo_path(
    agent: &mut Agent,
    ws: &Workspace,
    task: &Task,
    reinit: Reinit<'_>,
    rng: &mut Rng,
) -> RunStats {
    let mut stats = RunStats::default();
    let limit = agent.constants.strategy.limit_of_iterations;
    let mut first = true;
    while stats.steps < task.max_steps {
        if !first {
            match reinit {
                Reinit::Fresh => agent.reinitialise(rng),
                Reinit::Restore(snapshot) => restore(agent, snapshot),
            }
            stats.reinitialisations += 1;
        }
        first = false;
        for _ in 0..limit {
            stats.alternations += 1;
            if !stochastic_phase(agent, ws, task, &mut stats, rng) {
                stats.failed_stochastic_phases += 1;
                continue;
            }
            if deterministic_phase(agent, ws, task, &mut stats, rng) {
                stats.success = true;
                return stats;
            }
        }
    }
    stats
}

/// §5.2's reinitialisation (constants `incremental.reinit`): back to `snapshot`'s weights,
/// with its learning state or a fresh one.
fn restore(agent: &mut Agent, snapshot: &Agent) {
    *agent = snapshot.clone();
    if agent.constants.incremental.reinit == ReinitRule::RestoreWeights {
        agent.state = crate::pathfinder::agent::LearningState::new(&agent.constants.learning);
    }
}

/// The deterministic phase of the recovery of a previous start (§5.2: "using directly
/// deterministic units"). With `recovery_stops_when_stalled`, a path that repeats the
/// previous one exactly ends it at once. Returns true on a qo-path.
fn recovery_phase(
    agent: &mut Agent,
    ws: &Workspace,
    task: &Task,
    stats: &mut RunStats,
    rng: &mut Rng,
) -> bool {
    if agent.constants.incremental.recovery_learns_stochastically {
        let snapshot = agent.clone();
        let run = discover_stable_qo_path(agent, ws, task, Reinit::Restore(&snapshot), rng);
        stats.absorb(&run);
        return run.success;
    }
    if !agent.constants.incremental.recovery_stops_when_stalled {
        return deterministic_phase(agent, ws, task, stats, rng);
    }
    let st = agent.constants.strategy;
    let mut previous: Option<PathResult> = None;
    for _ in 0..st.max_deterministic_paths {
        if stats.steps >= task.max_steps {
            return false;
        }
        let opts = PathOptions {
            record: true,
            ..path_opts(agent, Units::Deterministic, Learning::Delayed)
        };
        let (path, delta) = generate_path(agent, ws, task.start, opts, rng);
        stats.add_path(&path, Units::Deterministic);
        if path.qo(&task.criteria) {
            return true;
        }
        if path.steps >= st.max_path_steps || previous.as_ref() == Some(&path) {
            return false;
        }
        if let Some(d) = delta {
            agent.generator.add(&d);
        }
        previous = Some(path);
    }
    false
}

/// The §5.1 experiment: a fresh path-finder of `version` learns a stable qo-path from `start`.
pub fn train_single_start(
    ws: &Workspace,
    start: Point,
    version: crate::pathfinder::version::Version,
    constants: Constants,
    rng: &mut Rng,
) -> (Agent, RunStats) {
    let mut agent = Agent::fresh(version, constants, rng);
    let task = Task {
        start,
        criteria: constants.criteria,
        enough_experience: constants.strategy.enough_experience,
        max_steps: constants.strategy.max_run_steps,
    };
    let stats = discover_stable_qo_path(&mut agent, ws, &task, Reinit::Fresh, rng);
    (agent, stats)
}

/// One training start of §5.2 and what became of it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StartReport {
    pub start: [f64; 2],
    pub obstructed: bool,
    /// 1: the two-layer phase; 2: the hidden-layer phase.
    pub phase: u8,
    /// Steps spent on this start's own learning (Fig. 5 from it).
    pub steps: u64,
    /// The final path-finder produces a qo-path from it (verification, not counted).
    pub qo: bool,
    /// It produced one right after its own learning and recovery of the previous starts.
    #[serde(default)]
    pub learned_qo: bool,
    /// Learning it cost more previous starts than it gained, so it was undone.
    #[serde(default)]
    pub reverted: bool,
    pub length: f64,
    pub min_clearance: f64,
    pub outcome: crate::pathfinder::paths::Outcome,
}

/// What the incremental training did (saved in the model file).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct IncrementalStats {
    /// Steps of the first phase (Fig. 6: the paper's is 515).
    pub phase1_steps: u64,
    /// Steps of both phases (Fig. 9: the paper's is 77,315).
    pub total_steps: u64,
    pub reinitialisations: u32,
    pub recovery_rounds: u32,
    pub starts: Vec<StartReport>,
    /// Training starts from which the final path-finder produces qo-paths.
    pub qo_starts: usize,
    /// Starts after which the path-finder mastered fewer starts and was restored.
    pub reverted_starts: u32,
    pub budget_exhausted: bool,
}

/// Options of the incremental training.
#[derive(Clone, Copy, Debug)]
pub struct IncrementalOptions {
    pub principle: Principle,
    /// Skip the hidden-layer phase (Fig. 6's first path-finder only).
    pub first_phase_only: bool,
}

/// The criteria of §5.2 for `start`: k_qo_length 1.05 when unobstructed, 1.15 otherwise.
pub fn start_criteria(ws: &Workspace, start: Point, c: &Constants) -> PathCriteria {
    let mut crit = c.criteria;
    crit.k_qo_length = if ws.obstructed(start, c.criteria.k_qo_clear) {
        c.incremental.k_qo_length_obstructed
    } else {
        c.incremental.k_qo_length_unobstructed
    };
    crit
}

/// Verifies a start: a deterministic path without learning, judged by the qo-criterion. Its
/// steps are not counted (§5.2). The path's points are not kept (no caller judges by them;
/// [`crate::pathfinder::paths::run_path`] records them): the same outcome, length and
/// clearance, without growing a vector per step.
pub fn verify(agent: &Agent, ws: &Workspace, start: Point) -> PathResult {
    let mut a = agent.clone();
    let opts = PathOptions {
        record: false,
        ..PathOptions::deterministic(agent.constants.strategy.max_path_steps)
    };
    // Deterministic units draw nothing: the generator is there for the signature only.
    generate_path(&mut a, ws, start, opts, &mut crate::rng::seeded(0)).0
}

/// Progress of a long training, for a progress bar.
pub trait Progress {
    fn message(&mut self, _msg: &str) {}
    fn steps(&mut self, _total: u64) {}
}

/// No progress display.
pub struct Quiet;
impl Progress for Quiet {}

/// §5.2's "learn to generate a qo-path from the new starting configuration — recover the
/// ability to generate qo-paths from the previous starting configurations" for `start`, the
/// last of `learned`. Returns its steps, whether it then produced a qo-path, and whether the
/// path-finder went back to its state before it (it lost previous starts).
#[allow(clippy::too_many_arguments)]
fn learn_start(
    agent: &mut Agent,
    ws: &Workspace,
    start: Point,
    learned: &[Point],
    experience: usize,
    total: &mut RunStats,
    rng: &mut Rng,
    progress: &mut dyn Progress,
    stats: &mut IncrementalStats,
) -> (u64, bool, bool) {
    let c = agent.constants;
    let inc = c.incremental;
    let budget = inc.max_run_steps;
    let before = total.steps;
    // The step budget of this start ends here (with `start_budget_includes_recovery`, its
    // recovery counts against it too).
    let start_end = before.saturating_add(inc.max_start_steps).min(budget);
    let task = |s: Point, total: &RunStats| Task {
        start: s,
        criteria: start_criteria(ws, s, &c),
        enough_experience: experience,
        max_steps: if inc.start_budget_includes_recovery {
            start_end.saturating_sub(total.steps)
        } else {
            budget.saturating_sub(total.steps).min(inc.max_start_steps)
        },
    };
    let qo = |a: &Agent, s: Point| verify(a, ws, s).qo(&start_criteria(ws, s, &c));
    let snapshot = agent.clone();
    let previous: Vec<Point> = learned.iter().copied().filter(|s| *s != start).collect();
    let mastered_before: Vec<bool> = previous.iter().map(|s| qo(agent, *s)).collect();
    if !qo(agent, start) {
        let t = task(start, total);
        let run = discover_stable_qo_path(agent, ws, &t, Reinit::Restore(&snapshot), rng);
        total.absorb(&run);
    }
    progress.steps(total.steps);
    // With `keep_best_state`, the best path-finder seen after this start's learning and each
    // recovery (most starts mastered, the later on a tie) is the one kept (§4.2).
    let keep_best = inc.keep_best_state && inc.revert_on == RevertRule::FewerStarts;
    let mastered = |a: &Agent| learned.iter().filter(|s| qo(a, **s)).count();
    let mut best: Option<(usize, Agent)> = keep_best.then(|| (mastered(agent), agent.clone()));
    let remember = |a: &Agent, best: &mut Option<(usize, Agent)>| {
        if let Some((n, b)) = best {
            let m = mastered(a);
            if m >= *n {
                *n = m;
                *b = a.clone();
            }
        }
    };
    // Recover the previous starts "using directly deterministic units" (§5.2).
    let mut failing_before = usize::MAX;
    for _ in 0..inc.max_recovery_rounds {
        let failing: Vec<Point> = learned.iter().copied().filter(|s| !qo(agent, *s)).collect();
        let out_of_steps = task(start, total).max_steps == 0;
        if failing.is_empty() || total.steps >= budget || out_of_steps {
            break;
        }
        if inc.recovery_stops_when_stalled && failing.len() >= failing_before {
            break;
        }
        failing_before = failing.len();
        stats.recovery_rounds += 1;
        for s in failing {
            let t = task(s, total);
            let mut run = RunStats::default();
            recovery_phase(agent, ws, &t, &mut run, rng);
            total.absorb(&run);
            progress.steps(total.steps);
            remember(agent, &mut best);
        }
    }
    if let Some((_, b)) = best {
        // The learning state (ĥ, traces) goes on from where the training is.
        let state = agent.state.clone();
        *agent = b;
        agent.state = state;
    }
    // Keep a path-finder at least as good as before this start (§4.2's remedy for bad
    // states): go back to the snapshot if it lost what it mastered (`revert_on`).
    let learned_qo = qo(agent, start);
    let mastered_after: Vec<bool> = previous.iter().map(|s| qo(agent, *s)).collect();
    let count = |v: &[bool]| v.iter().filter(|b| **b).count();
    let reverted = match inc.revert_on {
        RevertRule::FewerStarts => {
            count(&mastered_after) + usize::from(learned_qo) < count(&mastered_before)
        }
        RevertRule::AnyLoss => {
            !learned_qo
                || mastered_before
                    .iter()
                    .zip(&mastered_after)
                    .any(|(b, a)| *b && !*a)
        }
    };
    if reverted {
        *agent = snapshot;
        stats.reverted_starts += 1;
    }
    (total.steps - before, learned_qo, reverted)
}

/// §5.2: incremental training over the workspace's training starts. Phase 1: the two-layer
/// path-finder on the unobstructed starts (enough experience = strategy.enough_experience);
/// phase 2: the hidden-layer path-finder (D12) on the obstructed ones (enough experience =
/// 3), recovering all previous starts after each new one. k_σ = 1.0 throughout.
pub fn train_incremental(
    ws: &Workspace,
    version: crate::pathfinder::version::Version,
    constants: Constants,
    opts: IncrementalOptions,
    rng: &mut Rng,
    progress: &mut dyn Progress,
) -> (Agent, IncrementalStats) {
    let c = constants.for_phase(Phase::Incremental);
    let mut agent = Agent::fresh(version, c, rng);
    let mut stats = IncrementalStats::default();
    let budget = c.incremental.max_run_steps;
    let (unobstructed, mut obstructed): (Vec<Point>, Vec<Point>) = ws
        .training_starts
        .iter()
        .partition(|s| !ws.obstructed(**s, c.criteria.k_qo_clear));
    if c.incremental.obstructed_order == StartOrder::NearestFirst {
        // A stable sort: starts at the same distance keep the file's order.
        obstructed.sort_by(|a, b| (a - ws.goal).norm().total_cmp(&(b - ws.goal).norm()));
    }
    let mut learned: Vec<Point> = Vec::new();
    let mut total = RunStats::default();
    let mut per_start: Vec<(Point, u8, u64, bool, bool)> = Vec::new();
    for (phase, starts) in [(1u8, &unobstructed), (2u8, &obstructed)] {
        if phase == 2 {
            stats.phase1_steps = total.steps;
            if opts.first_phase_only || starts.is_empty() {
                break;
            }
            agent.add_hidden_layer(opts.principle, rng);
        }
        let experience = if phase == 1 {
            c.strategy.enough_experience
        } else {
            c.incremental.enough_experience
        };
        for pass in 0..c.incremental.passes {
            for &start in starts.iter() {
                let done = verify(&agent, ws, start).qo(&start_criteria(ws, start, &c));
                if pass > 0 && (done || total.steps >= budget) {
                    continue;
                }
                progress.message(&format!(
                    "phase {phase}: start ({:.1}, {:.1})",
                    start.x, start.y
                ));
                if pass == 0 {
                    learned.push(start);
                    per_start.push((start, phase, 0, false, false));
                }
                let (steps, learned_qo, reverted) = learn_start(
                    &mut agent, ws, start, &learned, experience, &mut total, rng, progress,
                    &mut stats,
                );
                // `per_start` is in the order of `learned`.
                let i = learned.iter().position(|s| *s == start).unwrap_or(0);
                let rec = &mut per_start[i];
                rec.2 += steps;
                rec.3 = learned_qo;
                rec.4 = reverted;
                if total.steps >= budget {
                    stats.budget_exhausted = true;
                }
            }
        }
    }
    if opts.first_phase_only || obstructed.is_empty() {
        stats.phase1_steps = total.steps;
    }
    stats.total_steps = total.steps;
    stats.reinitialisations = total.reinitialisations;
    for (start, phase, steps, learned_qo, reverted) in per_start {
        let crit = start_criteria(ws, start, &c);
        let p = verify(&agent, ws, start);
        stats.starts.push(StartReport {
            start: [start.x, start.y],
            obstructed: ws.obstructed(start, c.criteria.k_qo_clear),
            phase,
            steps,
            qo: p.qo(&crit),
            learned_qo,
            reverted,
            length: p.length,
            min_clearance: p.min_clearance,
            outcome: p.outcome,
        });
    }
    stats.qo_starts = stats.starts.iter().filter(|s| s.qo).count();
    (agent, stats)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pathfinder::agent::LearningState;
    use crate::pathfinder::paths::Outcome;
    use crate::pathfinder::version::Version;
    use crate::rng::seeded;

    /// A start 0.005 in front of the edge of the obstacle at (6, 6), on the line to the goal
    /// (8, 8): a zero step generator steps step_ε = 0.01 along it and collides at once.
    fn collision_task(c: &Constants) -> (Workspace, Task) {
        let ws = Workspace::paper();
        let d = (0.75 + 0.005) / 2f64.sqrt();
        let start = Point::new(6.0 - d, 6.0 - d);
        let task = Task {
            start,
            criteria: start_criteria(&ws, start, c),
            enough_experience: 1,
            max_steps: 1_000_000,
        };
        (ws, task)
    }

    #[test]
    fn a_stalled_recovery_ends_at_the_first_repeated_path() {
        // Zero weights: s = f(0) = 0, so the Hebbian Δw = α·h·x·s is 0 and every
        // deterministic path repeats the first (one step, a collision).
        let mut c = Constants::paper();
        c.incremental.recovery_learns_stochastically = false;
        for (stalled, paths) in [(true, 2), (false, c.strategy.max_deterministic_paths)] {
            c.incremental.recovery_stops_when_stalled = stalled;
            let (ws, task) = collision_task(&c);
            let mut agent = Agent::fresh(Version::BEST, c, &mut seeded(1));
            let mut stats = RunStats::default();
            assert!(!recovery_phase(
                &mut agent,
                &ws,
                &task,
                &mut stats,
                &mut seeded(2)
            ));
            assert_eq!(
                stats.deterministic_paths, paths as u64,
                "stalled = {stalled}"
            );
            assert_eq!(stats.steps, paths as u64);
        }
    }

    #[test]
    fn a_deterministic_phase_that_comes_no_closer_to_a_qo_path_ends_after_the_patience() {
        // Zero weights: every deterministic path is the same one-step collision, so no path
        // comes closer to a qo-path than the first (Table 3's phase, patience 0, runs all).
        let mut c = Constants::paper();
        for (patience, paths) in [(3, 3), (0, c.strategy.max_deterministic_paths)] {
            c.strategy.deterministic_patience = patience;
            let (ws, task) = collision_task(&c);
            let mut agent = Agent::fresh(Version::BEST, c, &mut seeded(1));
            let mut stats = RunStats::default();
            assert!(!deterministic_phase(
                &mut agent,
                &ws,
                &task,
                &mut stats,
                &mut seeded(2)
            ));
            assert_eq!(
                stats.deterministic_paths, paths as u64,
                "patience {patience}"
            );
        }
    }

    #[test]
    fn the_shortfall_is_zero_for_a_qo_path_and_grows_with_length_and_missing_clearance() {
        let c = Constants::paper().criteria;
        let path = |outcome, length: f64, min_clearance| PathResult {
            outcome,
            steps: 5,
            length,
            min_clearance,
            start_distance: 10.0,
            points: Vec::new(),
        };
        assert_eq!(qo_shortfall(&path(Outcome::Goal, 11.0, 0.5), &c), 0.0);
        let long = qo_shortfall(&path(Outcome::Goal, 12.0, 0.5), &c);
        assert!((long - (1.2 - c.k_qo_length)).abs() < 1e-12, "{long}");
        let near = qo_shortfall(&path(Outcome::Goal, 12.0, 0.1), &c);
        assert!((near - long - (c.k_qo_clear - 0.1)).abs() < 1e-12, "{near}");
        assert_eq!(
            qo_shortfall(&path(Outcome::Collision, 1.0, 0.0), &c),
            f64::INFINITY
        );
    }

    #[test]
    fn restore_weights_brings_back_the_weights_with_a_fresh_learning_state() {
        let mut c = Constants::paper();
        let mut rng = seeded(4);
        for rule in [ReinitRule::Restore, ReinitRule::RestoreWeights] {
            c.incremental.reinit = rule;
            let mut snapshot = Agent::fresh(Version::BEST, c, &mut rng);
            snapshot.generator.direct[0][0] = 0.25;
            snapshot.state.h_hat = 0.01;
            snapshot.state.bt = -0.3;
            let mut agent = snapshot.clone();
            agent.generator.direct[0][0] = -1.0;
            agent.critic = crate::pathfinder::critic::Critic::random(4, 0.5, &mut rng);
            agent.state.h_hat = 0.9;
            restore(&mut agent, &snapshot);
            assert_eq!(agent.generator, snapshot.generator);
            assert_eq!(agent.critic, snapshot.critic);
            let expected = match rule {
                ReinitRule::Restore => snapshot.state.clone(),
                ReinitRule::RestoreWeights => LearningState::new(&c.learning),
            };
            assert_eq!(agent.state, expected, "{rule:?}");
        }
    }

    #[test]
    fn nearest_first_learns_the_obstructed_starts_by_distance_to_the_goal_ties_in_file_order() {
        let ws = Workspace::paper();
        let opts = IncrementalOptions {
            principle: Principle::ExtensionHomogeneity,
            first_phase_only: false,
        };
        let file: Vec<[f64; 2]> = ws.training_starts.iter().map(|s| [s.x, s.y]).collect();
        for (order, expected) in [
            (
                StartOrder::File,
                vec![
                    [3.0, 3.0],
                    [1.0, 5.0],
                    [5.0, 1.0],
                    [1.0, 2.0],
                    [2.0, 1.0],
                    [4.5, 4.5],
                ],
            ),
            (
                StartOrder::NearestFirst,
                vec![
                    [4.5, 4.5],
                    [3.0, 3.0],
                    [1.0, 5.0],
                    [5.0, 1.0],
                    [1.0, 2.0],
                    [2.0, 1.0],
                ],
            ),
        ] {
            let mut c = Constants::paper();
            c.incremental.obstructed_order = order;
            c.incremental.passes = 1;
            c.incremental.max_start_steps = 500;
            let (_, stats) =
                train_incremental(&ws, Version::BEST, c, opts, &mut seeded(3), &mut Quiet);
            // `starts` is in the order learnt: the unobstructed ones in the file's order,
            // then the obstructed ones in `order`.
            let learnt: Vec<[f64; 2]> = stats.starts.iter().map(|s| s.start).collect();
            let (clear, obstructed) = learnt.split_at(8);
            assert!(
                stats.starts[..8]
                    .iter()
                    .all(|s| !s.obstructed && s.phase == 1)
            );
            assert_eq!(clear, &file[..8]);
            assert_eq!(obstructed, &expected[..], "{order:?}");
        }
    }

    #[test]
    fn a_new_start_and_its_recovery_share_one_budget_and_section_5_2_has_its_own_limit() {
        let mut c = Constants::paper();
        c.incremental.max_start_steps = 3000;
        c.incremental.limit_of_iterations = 3;
        assert!(c.incremental.start_budget_includes_recovery);
        let ws = Workspace::paper();
        let opts = IncrementalOptions {
            principle: Principle::ExtensionHomogeneity,
            first_phase_only: false,
        };
        let (agent, stats) =
            train_incremental(&ws, Version::BEST, c, opts, &mut seeded(3), &mut Quiet);
        assert_eq!(agent.constants.strategy.limit_of_iterations, 3);
        assert_eq!(agent.constants.learning.k_sigma, c.incremental.k_sigma);
        // Every phase checks the budget before each path, so a start overshoots it by less
        // than one path per phase (its own, and one per recovered start); each pass over
        // the starts gives an unsolved start a budget of its own.
        let slack = (ws.training_starts.len() * c.strategy.max_path_steps) as u64;
        let passes = c.incremental.passes as u64;
        for s in &stats.starts {
            assert!(
                s.steps < passes * (3000 + slack),
                "{:?}: {} steps",
                s.start,
                s.steps
            );
        }
    }
}
