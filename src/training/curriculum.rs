//! Beyond the paper: one path-finder for many workspaces (`reflex-nav train --curriculum`).
//!
//! The five signals do not depend on the number of obstacles, so §5.2's incremental training
//! can go on across workspaces. Phase 1: the two-layer path-finder learns (Fig. 5) the
//! unobstructed starts; phase 2: the hidden-layer one (D12) learns each obstructed start in
//! turn, workspace after workspace. §4.2's remedy for bad states is kept across workspaces:
//! after every new start the path-finder is verified on every start of every workspace seen
//! so far (its *memory*) and kept only when its score there is at least as good as before,
//! else the state from before the start is restored. Each new start gets `candidates`
//! independent Fig. 5 runs (derived seeds) on rayon's pool; the best-scoring one is kept,
//! lowest index on ties, so the result is the same bit for bit whatever the thread count.

use crate::pathfinder::agent::Agent;
use crate::pathfinder::constants::Encoding;
use crate::pathfinder::constants::{Constants, PathCriteria, Phase};
use crate::pathfinder::escape::EscapeParams;
use crate::pathfinder::network::Principle;
use crate::pathfinder::paths::{Outcome, PathResult};
use crate::pathfinder::version::Version;
use crate::rng::{derive_seed, seeded};
use crate::training::robot_curriculum::{RawRobotWorlds, RobotWorlds};
use crate::training::trainer::{
    Progress, Reinit, Task, deterministic_phase, discover_stable_qo_path, start_criteria, verify,
};
use crate::world::geometry::{Point, Room};
use crate::world::random_workspace::{BlockedStarts, GeneratorSpec, RandomWorkspace, for_seed};
use crate::world::workspace::Workspace;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// A curriculum file as written, before validation.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCurriculum {
    seed: u64,
    #[serde(default)]
    version: Option<Version>,
    #[serde(default)]
    principle: Option<String>,
    hidden_units: usize,
    #[serde(default)]
    generator: Option<RawGenerator>,
    #[serde(default)]
    workspaces: Option<Vec<PathBuf>>,
    candidates: usize,
    passes: usize,
    recovery_rounds: usize,
    qo_length_over_shortest: f64,
    max_start_steps: u64,
    max_total_steps: u64,
    #[serde(default)]
    collision_cost: Option<f64>,
    #[serde(default)]
    encoding: Encoding,
    #[serde(default)]
    step_over_clearance: Option<f64>,
    #[serde(default)]
    slide_at_edge: bool,
    #[serde(default)]
    body_radius: f64,
    #[serde(default)]
    escape: Option<EscapeParams>,
    #[serde(default)]
    robot_worlds: Option<RawRobotWorlds>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawGenerator {
    room: [f64; 4],
    obstacles: [usize; 2],
    radius: [f64; 2],
    min_endpoint_clearance: f64,
    min_start_goal: f64,
    starts: usize,
    free_margin: f64,
    grid: f64,
    max_draws: usize,
    /// First workspace seed and number of workspaces.
    seeds: [u64; 2],
    #[serde(default)]
    blocked_starts: Option<RawBlocked>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawBlocked {
    share: f64,
    ahead: [f64; 2],
    offset: f64,
}

/// Where the curriculum's workspaces come from: workspace files first (their training
/// starts being the starts), then the random generator's.
#[derive(Clone, Debug, PartialEq)]
pub struct Source {
    pub files: Vec<PathBuf>,
    /// Workspaces `seeds.0 .. seeds.0 + seeds.1` of the random generator.
    pub generator: Option<(GeneratorSpec, (u64, u64))>,
}

/// A validated curriculum.
#[derive(Clone, Debug, PartialEq)]
pub struct Curriculum {
    /// Seed of the learning (the workspaces have their own).
    pub seed: u64,
    pub version: Option<Version>,
    pub principle: Principle,
    /// Hidden units of the second step generator (D12; at most MAX_UNITS).
    pub hidden_units: usize,
    pub source: Source,
    /// Independent Fig. 5 runs per new start.
    pub candidates: usize,
    /// Passes over the workspaces: the first learns each start on arrival, the next ones
    /// learn again every training start that still has no qo-path (memory: all of them).
    pub passes: usize,
    /// An obstructed start's qo-criterion asks for length < max(k_qo_length_obstructed,
    /// this × shortest path) / d (a detour the workspace forces is not held against it).
    pub qo_length_over_shortest: f64,
    /// Rounds of §5.2's recovery of the memory starts a new start's learning broke.
    pub recovery_rounds: usize,
    pub max_start_steps: u64,
    pub max_total_steps: u64,
    /// What one collision costs in the keep-rule's score (Σ SPL − this × collisions, §4.2's
    /// "at least as good"); 1 when not given. Above 1 a run that buys one start's qo-path
    /// with another start's collision is refused, and turning a collision into a timeout
    /// counts as a gain.
    pub collision_cost: f64,
    /// What the networks' inputs hold (`encoding`, default the paper's; constants
    /// `signals.encoding` of the trained model).
    pub encoding: Encoding,
    /// The bound on a step by the robot's clearance (`step_over_clearance`, default none):
    /// constants `signals.step_over_clearance` of the trained model, which drives with it;
    /// the training itself runs without it, and the final score is the bounded model's.
    pub step_over_clearance: Option<f64>,
    /// Whether that bound slides a step along an obstacle's edge where it leaves none
    /// (`slide_at_edge`, default false; needs `step_over_clearance`): constants
    /// `signals.slide_at_edge` of the trained model, like the bound.
    pub slide_at_edge: bool,
    /// Beyond the paper: the robot's radius (`body_radius`, default 0: the paper's point
    /// robot). The path-finder learns in configuration space: every training workspace's
    /// obstacles grown by it and its room shrunk ([`Workspace::grown_by`]), as the node
    /// grows what it perceives by `robot_radius`; starts that the body cannot stand on are
    /// left out.
    pub body_radius: f64,
    /// Beyond the paper (issue 24): the escape from sinks and cycles (`escape`, default
    /// none): constants `strategy.escape` of the trained model, which drives with it; like
    /// the step bound, the training runs without it and the final score is the model's.
    pub escape: Option<EscapeParams>,
    /// Beyond the paper (issue 22): robot worlds after the other workspaces (`robot_worlds`,
    /// default none: today's curriculum bit for bit), each in its body's configuration
    /// space ([`crate::training::robot_curriculum`]).
    pub robot_worlds: Option<RobotWorlds>,
}

/// Why a curriculum was refused.
#[derive(Debug, thiserror::Error)]
pub enum CurriculumError {
    #[error("cannot read {origin}: {error}")]
    Io {
        origin: String,
        error: std::io::Error,
    },
    #[error("{origin}: {message}")]
    Parse { origin: String, message: String },
    #[error("{origin}: `{key}`: {reason}")]
    Invalid {
        origin: String,
        key: &'static str,
        reason: String,
    },
    #[error("{origin}: workspace {path}: {message}")]
    Workspace {
        origin: String,
        path: String,
        message: String,
    },
}

impl Curriculum {
    pub fn load(path: &Path) -> Result<Curriculum, CurriculumError> {
        let origin = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|error| CurriculumError::Io {
            origin: origin.clone(),
            error,
        })?;
        let mut c = Curriculum::from_yaml_str(&text, &origin)?;
        // Workspace files are relative to the curriculum file.
        let base = path.parent().unwrap_or(Path::new(""));
        for f in c.source.files.iter_mut() {
            if f.is_relative() {
                *f = base.join(&*f);
            }
        }
        Ok(c)
    }

    pub fn from_yaml_str(text: &str, origin: &str) -> Result<Curriculum, CurriculumError> {
        let raw: RawCurriculum =
            serde_yaml::from_str(text).map_err(|e| CurriculumError::Parse {
                origin: origin.into(),
                message: e.to_string(),
            })?;
        validate(raw, origin)
    }

    /// The workspace seeds this curriculum trains on (empty for workspace files).
    pub fn training_seeds(&self) -> std::ops::Range<u64> {
        match &self.source.generator {
            Some((_, seeds)) => seeds.0..seeds.0.saturating_add(seeds.1),
            None => 0..0,
        }
    }

    /// The training workspaces, in order: the files', then the generator's.
    pub fn workspaces(&self) -> Result<Vec<RandomWorkspace>, CurriculumError> {
        let mut out: Vec<RandomWorkspace> = self
            .source
            .files
            .iter()
            .map(|f| {
                let ws = Workspace::load(f).map_err(|e| CurriculumError::Workspace {
                    origin: "curriculum".into(),
                    path: f.display().to_string(),
                    message: e.to_string(),
                })?;
                // The straight line stands for the shortest path (§5.2's own criteria).
                let shortest = ws
                    .training_starts
                    .iter()
                    .map(|s| (ws.goal - s).norm())
                    .collect();
                Ok(RandomWorkspace {
                    seed: 0,
                    workspace: ws,
                    shortest,
                    draws: 1,
                })
            })
            .collect::<Result<_, CurriculumError>>()?;
        if let Some((spec, _)) = &self.source.generator {
            let seeds: Vec<u64> = self.training_seeds().collect();
            out.extend(
                seeds
                    .par_iter()
                    .map(|s| for_seed(spec, *s))
                    .collect::<Vec<_>>(),
            );
        }
        if self.body_radius > 0.0 {
            out.iter_mut().for_each(|w| for_body(w, self.body_radius));
        }
        // Drawn for their body and grown by it once (`body_radius`, if set, is the same).
        if let Some(r) = &self.robot_worlds {
            out.extend(r.workspaces());
        }
        Ok(out)
    }
}

/// `w` as the body of radius `r` meets it ([`Workspace::grown_by`]), without the starts the
/// body cannot stand on (inside a grown obstacle or outside the shrunk room).
fn for_body(w: &mut RandomWorkspace, r: f64) {
    let grown = w.workspace.grown_by(r);
    let keep: Vec<bool> = (grown.training_starts.iter())
        .map(|&p| grown.room.contains(p) && !grown.occupied(p))
        .collect();
    let mut k = keep.iter();
    w.shortest.retain(|_| *k.next().unwrap_or(&false));
    w.workspace = grown;
    let mut k = keep.iter();
    (w.workspace.training_starts).retain(|_| *k.next().unwrap_or(&false));
}

fn validate(raw: RawCurriculum, origin: &str) -> Result<Curriculum, CurriculumError> {
    let bad = |key: &'static str, reason: &str| {
        Err(CurriculumError::Invalid {
            origin: origin.into(),
            key,
            reason: reason.into(),
        })
    };
    let principle = match raw.principle.as_deref() {
        None | Some("eh") | Some("EH") => Principle::ExtensionHomogeneity,
        Some("mf") | Some("MF") => Principle::ModularFunctionality,
        Some(_) => return bad("principle", "must be eh or mf"),
    };
    if raw.hidden_units == 0 || raw.hidden_units > crate::pathfinder::units::MAX_UNITS {
        return bad("hidden_units", "must lie in 1..=8 (MAX_UNITS)");
    }
    if raw.candidates == 0 || raw.candidates > 64 {
        return bad("candidates", "must lie in 1..=64");
    }
    if raw.passes == 0 || raw.passes > 100 {
        return bad("passes", "must lie in 1..=100");
    }
    if !(raw.qo_length_over_shortest.is_finite() && raw.qo_length_over_shortest >= 1.0) {
        return bad("qo_length_over_shortest", "must be >= 1");
    }
    if raw.max_start_steps == 0 || raw.max_total_steps == 0 {
        return bad("max_start_steps", "step budgets must be at least 1");
    }
    if raw
        .step_over_clearance
        .is_some_and(|v| !(v > 0.0 && v < 1.0))
    {
        return bad("step_over_clearance", "must lie in (0, 1)");
    }
    if raw.slide_at_edge && raw.step_over_clearance.is_none() {
        return bad("slide_at_edge", "needs step_over_clearance");
    }
    if let Some(e) = raw.escape
        && let Err(reason) = e.check()
    {
        return bad("escape", reason);
    }
    if !(raw.body_radius.is_finite() && (0.0..1.0).contains(&raw.body_radius)) {
        return bad("body_radius", "must lie in [0, 1)");
    }
    let collision_cost = raw.collision_cost.unwrap_or(1.0);
    if !(collision_cost.is_finite() && (0.0..=100.0).contains(&collision_cost)) {
        return bad("collision_cost", "must lie in 0..=100");
    }
    let files = raw.workspaces.unwrap_or_default();
    let generator = raw.generator.map(|g| generator(g, origin)).transpose()?;
    let robot_worlds = match raw
        .robot_worlds
        .map(crate::training::robot_curriculum::validate)
    {
        Some(Err((key, reason))) => return bad(key, &reason),
        Some(Ok(r)) => Some(r),
        None => None,
    };
    if files.is_empty() && generator.is_none() && robot_worlds.is_none() {
        return bad(
            "generator",
            "give a `generator`, a list of `workspaces`, `robot_worlds`, or several",
        );
    }
    if (robot_worlds.as_ref()).is_some_and(|r| raw.body_radius > 0.0 && r.body != raw.body_radius) {
        return bad(
            "robot_worlds.body",
            "one body: must equal body_radius when both are set",
        );
    }
    let source = Source { files, generator };
    Ok(Curriculum {
        seed: raw.seed,
        version: raw.version,
        principle,
        hidden_units: raw.hidden_units,
        source,
        candidates: raw.candidates,
        passes: raw.passes,
        recovery_rounds: raw.recovery_rounds,
        qo_length_over_shortest: raw.qo_length_over_shortest,
        max_start_steps: raw.max_start_steps,
        max_total_steps: raw.max_total_steps,
        collision_cost,
        encoding: raw.encoding,
        step_over_clearance: raw.step_over_clearance,
        slide_at_edge: raw.slide_at_edge,
        body_radius: raw.body_radius,
        escape: raw.escape,
        robot_worlds,
    })
}

fn generator(
    g: RawGenerator,
    origin: &str,
) -> Result<(GeneratorSpec, (u64, u64)), CurriculumError> {
    let bad = |key: &'static str, reason: &str| {
        Err(CurriculumError::Invalid {
            origin: origin.into(),
            key,
            reason: reason.into(),
        })
    };
    let pos = |v: f64| v.is_finite() && v > 0.0;
    let [x0, y0, x1, y1] = g.room;
    if !(x0.is_finite() && y0.is_finite() && x1 - x0 > 1.0 && y1 - y0 > 1.0 && pos(x1 - x0)) {
        return bad("generator.room", "needs x1 - x0 > 1 and y1 - y0 > 1");
    }
    if g.obstacles[0] > g.obstacles[1] || g.obstacles[1] > 100 {
        return bad("generator.obstacles", "needs min <= max <= 100");
    }
    if !(pos(g.radius[0]) && g.radius[0] < g.radius[1] && g.radius[1].is_finite()) {
        return bad("generator.radius", "needs 0 < min < max");
    }
    if !(g.min_endpoint_clearance.is_finite() && g.min_endpoint_clearance >= 0.0) {
        return bad("generator.min_endpoint_clearance", "must be >= 0");
    }
    if !pos(g.min_start_goal) {
        return bad("generator.min_start_goal", "must be > 0");
    }
    if g.starts == 0 || g.starts > 100 {
        return bad("generator.starts", "must lie in 1..=100");
    }
    if !(pos(g.free_margin) && pos(g.grid)) {
        return bad("generator.grid", "grid and free_margin must be > 0");
    }
    if g.max_draws == 0 || g.seeds[1] == 0 || g.seeds[0].checked_add(g.seeds[1]).is_none() {
        return bad(
            "generator.seeds",
            "needs at least one workspace and max_draws >= 1",
        );
    }
    let blocked = match g.blocked_starts {
        None => None,
        Some(b) => {
            if !(b.share.is_finite() && (0.0..=1.0).contains(&b.share)) {
                return bad("generator.blocked_starts.share", "must lie in 0..=1");
            }
            if !(pos(b.ahead[0]) && b.ahead[0] <= b.ahead[1] && b.ahead[1].is_finite()) {
                return bad("generator.blocked_starts.ahead", "needs 0 < min <= max");
            }
            if !(b.offset.is_finite() && b.offset >= 0.0) {
                return bad("generator.blocked_starts.offset", "must be >= 0");
            }
            Some(BlockedStarts {
                share: b.share,
                ahead: b.ahead,
                offset: b.offset,
            })
        }
    };
    Ok((
        GeneratorSpec {
            room: Room { x0, y0, x1, y1 },
            obstacles: g.obstacles,
            radius: g.radius,
            min_endpoint_clearance: g.min_endpoint_clearance,
            min_start_goal: g.min_start_goal,
            starts: g.starts,
            free_margin: g.free_margin,
            grid: g.grid,
            max_draws: g.max_draws,
            blocked,
        },
        (g.seeds[0], g.seeds[1]),
    ))
}

/// One start of one workspace, with its shortest path (for the SPL of the memory score).
#[derive(Clone, Copy, Debug)]
struct Pair {
    ws: usize,
    start: Point,
    shortest: f64,
}

/// How the path-finder does on a set of starts.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Score {
    pub starts: usize,
    pub goal: usize,
    pub collision: usize,
    /// Σ SPL over the starts (success · shortest / max(length, shortest)).
    pub spl: f64,
}

impl Score {
    /// The value §4.2's rule keeps from falling: Σ SPL − `collision_cost` × collisions (the
    /// curriculum's `collision_cost`; 1: a collision costs one full success beyond its SPL).
    pub fn value(&self, collision_cost: f64) -> f64 {
        self.spl - collision_cost * self.collision as f64
    }
}

/// §5.2's criteria for a start, its length bound relative to the shortest path when the
/// start is obstructed.
fn criteria(cur: &Curriculum, ws: &Workspace, p: &Pair, c: &Constants) -> PathCriteria {
    let mut crit = start_criteria(ws, p.start, c);
    if ws.obstructed(p.start, c.criteria.k_qo_clear) {
        let d = (ws.goal - p.start).norm().max(1e-9);
        crit.k_qo_length = crit
            .k_qo_length
            .max(cur.qo_length_over_shortest * p.shortest / d);
    }
    crit
}

fn score(agent: &Agent, wss: &[RandomWorkspace], pairs: &[Pair]) -> Score {
    score_of(pairs, &verified(agent, wss, pairs))
}

/// Every start's verification by `agent`, in `pairs`' order. A verification is a pure
/// function of the agent (deterministic units, no learning), so one set serves the score,
/// the qo flags and the recovery's check of the same agent: computed once, not per use.
fn verified(agent: &Agent, wss: &[RandomWorkspace], pairs: &[Pair]) -> Vec<PathResult> {
    pairs
        .par_iter()
        .map(|p| verify(agent, &wss[p.ws].workspace, p.start))
        .collect()
}

/// [`score`] from the starts' verifications (`paths[i]` of `pairs[i]`), summed in order.
fn score_of(pairs: &[Pair], paths: &[PathResult]) -> Score {
    let per = pairs.iter().zip(paths).map(|(p, r)| {
        let spl = if r.outcome == Outcome::Goal {
            p.shortest / r.length.max(p.shortest)
        } else {
            0.0
        };
        (r.outcome, spl)
    });
    let mut s = Score {
        starts: pairs.len(),
        ..Score::default()
    };
    for (o, spl) in per {
        s.goal += usize::from(o == Outcome::Goal);
        s.collision += usize::from(o == Outcome::Collision);
        s.spl += spl;
    }
    s
}

/// What became of one workspace.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WorkspaceReport {
    pub seed: u64,
    pub obstacles: usize,
    pub starts: usize,
    pub obstructed: usize,
    /// Starts that needed learning (no qo-path on arrival).
    pub learned: usize,
    /// Learned starts whose result was kept (the memory's score did not drop).
    pub kept: usize,
    pub steps: u64,
    /// The memory (every start so far) after this workspace.
    pub memory: Score,
}

/// What one later pass did.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PassReport {
    pub pass: usize,
    pub learned: usize,
    pub kept: usize,
    pub steps: u64,
    pub memory: Score,
}

/// Pass `pass` ≥ 2: every training start without a qo-path is learnt again, the memory being
/// every training start.
#[allow(clippy::too_many_arguments)] // the pass's state, and the memory's verifications
fn relearn_pass(
    agent: &mut Agent,
    cur: &Curriculum,
    wss: &[RandomWorkspace],
    all: &[Pair],
    pass: usize,
    total: &mut u64,
    known: &mut Option<Vec<PathResult>>,
    progress: &mut dyn Progress,
) -> PassReport {
    let c = agent.constants;
    let mut rep = PassReport {
        pass,
        learned: 0,
        kept: 0,
        steps: 0,
        memory: Score::default(),
    };
    for (i, p) in all.iter().enumerate() {
        let ws = &wss[p.ws].workspace;
        // Start i's verification by the current agent is the i-th of the memory's (`all`).
        let paths = known.get_or_insert_with(|| verified(agent, wss, all));
        if *total >= cur.max_total_steps || paths[i].qo(&criteria(cur, ws, p, &c)) {
            continue;
        }
        progress.message(&format!("pass {pass}: start {}/{}", i + 1, all.len()));
        rep.learned += 1;
        let stream = derive_seed(derive_seed(cur.seed, 1 + pass as u64), i as u64);
        let budget = cur.max_total_steps - *total;
        let (kept, steps, paths) =
            learn_start(agent, cur, wss, all, *p, budget, stream, known.take());
        *known = Some(paths);
        if let Some(a) = kept {
            *agent = a;
            rep.kept += 1;
        }
        rep.steps += steps;
        *total += steps;
        progress.steps(*total);
    }
    let paths = known.get_or_insert_with(|| verified(agent, wss, all));
    rep.memory = score_of(all, paths);
    rep
}

/// What the curriculum training did (saved in the model file).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct CurriculumStats {
    /// The generated training workspaces' seeds [first, count] (none without a generator).
    pub workspace_seeds: Option<[u64; 2]>,
    pub phase1_steps: u64,
    pub total_steps: u64,
    pub hidden_units: usize,
    pub candidates: usize,
    pub workspaces: Vec<WorkspaceReport>,
    /// Passes 2, 3, ... over every training start.
    pub passes: Vec<PassReport>,
    /// The robot worlds' seeds [first, count], one range per kind (`robot_worlds`; none
    /// without, and then not written: the model files from before stay byte for byte).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub robot_world_seeds: Vec<[u64; 2]>,
    /// The final path-finder on every training start.
    pub memory: Score,
    pub budget_exhausted: bool,
}

/// Which memory starts have a qo-path, from their verifications (`paths[i]` of `memory[i]`).
fn qo_flags(
    c: &Constants,
    cur: &Curriculum,
    wss: &[RandomWorkspace],
    memory: &[Pair],
    paths: &[PathResult],
) -> Vec<bool> {
    memory
        .iter()
        .zip(paths)
        .map(|(p, r)| r.qo(&criteria(cur, &wss[p.ws].workspace, p, c)))
        .collect()
}

/// §5.2's recovery: the memory starts that had a qo-path before this start's learning and
/// lost it get deterministic phases (delayed learning), for `recovery_rounds` rounds.
/// Returns the memory's verifications by `a` as it ends, when its last check was of that
/// agent (no deterministic phase after it), for the caller's score.
#[allow(clippy::too_many_arguments)]
fn recover(
    a: &mut Agent,
    cur: &Curriculum,
    wss: &[RandomWorkspace],
    memory: &[Pair],
    was_qo: &[bool],
    task: &Task,
    st: &mut crate::training::trainer::RunStats,
    rng: &mut crate::rng::Rng,
) -> Option<Vec<PathResult>> {
    let c = a.constants;
    for _ in 0..cur.recovery_rounds {
        let paths = verified(a, wss, memory);
        let now = qo_flags(&c, cur, wss, memory, &paths);
        let broken: Vec<&Pair> = memory
            .iter()
            .zip(was_qo.iter().zip(&now))
            .filter(|(_, (b, n))| **b && !**n)
            .map(|(p, _)| p)
            .collect();
        if broken.is_empty() || st.steps >= task.max_steps {
            return Some(paths);
        }
        for p in broken {
            let ws = &wss[p.ws].workspace;
            let t = Task {
                start: p.start,
                criteria: criteria(cur, ws, p, &c),
                max_steps: task.max_steps,
                ..*task
            };
            deterministic_phase(a, ws, &t, st, rng);
        }
    }
    None
}

/// One new start: `candidates` Fig. 5 runs from `agent`; the best by the memory's score if
/// it is at least as good as `agent`'s, with the steps of all runs, and the memory's
/// verifications by the agent the caller keeps (the best, or `agent`). `known`: `agent`'s
/// verifications of `memory` when the caller has them (from the previous start).
#[allow(clippy::too_many_arguments)]
fn learn_start(
    agent: &Agent,
    cur: &Curriculum,
    wss: &[RandomWorkspace],
    memory: &[Pair],
    p: Pair,
    max_steps: u64,
    stream: u64,
    known: Option<Vec<PathResult>>,
) -> (Option<Agent>, u64, Vec<PathResult>) {
    let ws = &wss[p.ws].workspace;
    let c = agent.constants;
    let task = Task {
        start: p.start,
        criteria: criteria(cur, ws, &p, &c),
        enough_experience: c.incremental.enough_experience,
        max_steps: max_steps.min(cur.max_start_steps),
    };
    let paths = known.unwrap_or_else(|| verified(agent, wss, memory));
    let before = score_of(memory, &paths).value(cur.collision_cost);
    let was_qo = qo_flags(&c, cur, wss, memory, &paths);
    let runs: Vec<(Agent, u64, f64, Vec<PathResult>)> = (0..cur.candidates)
        .into_par_iter()
        .map(|i| {
            let mut a = agent.clone();
            let mut rng = seeded(derive_seed(stream, i as u64));
            let mut st =
                discover_stable_qo_path(&mut a, ws, &task, Reinit::Restore(agent), &mut rng);
            let last = recover(&mut a, cur, wss, memory, &was_qo, &task, &mut st, &mut rng);
            let paths = last.unwrap_or_else(|| verified(&a, wss, memory));
            let v = score_of(memory, &paths).value(cur.collision_cost);
            (a, st.steps, v, paths)
        })
        .collect();
    let steps = runs.iter().map(|r| r.1).sum();
    let best = runs
        .into_iter()
        .reduce(|b, r| if r.2 > b.2 { r } else { b })
        .filter(|b| b.2 >= before && b.0 != *agent);
    match best {
        Some(b) => (Some(b.0), steps, b.3),
        None => (None, steps, paths),
    }
}

/// Phase 1 (two-layer, §5.1–5.2) on the unobstructed starts, in order, until one budget.
fn phase1(agent: &mut Agent, cur: &Curriculum, wss: &[RandomWorkspace], pairs: &[Pair]) -> u64 {
    let c = agent.constants;
    let mut steps = 0;
    for (i, p) in pairs.iter().enumerate() {
        let ws = &wss[p.ws].workspace;
        let crit = criteria(cur, ws, p, &c);
        if ws.obstructed(p.start, c.criteria.k_qo_clear) || verify(agent, ws, p.start).qo(&crit) {
            continue;
        }
        let task = Task {
            start: p.start,
            criteria: crit,
            enough_experience: c.strategy.enough_experience,
            max_steps: cur.max_start_steps,
        };
        let snapshot = agent.clone();
        let mut rng = seeded(derive_seed(derive_seed(cur.seed, 1), i as u64));
        let fresh = steps == 0;
        let reinit = if fresh {
            Reinit::Fresh
        } else {
            Reinit::Restore(&snapshot)
        };
        let st = discover_stable_qo_path(agent, ws, &task, reinit, &mut rng);
        steps += st.steps;
        if !fresh
            && score(agent, wss, pairs).value(cur.collision_cost)
                < score(&snapshot, wss, pairs).value(cur.collision_cost)
        {
            *agent = snapshot;
        }
    }
    steps
}

fn pairs_of(wss: &[RandomWorkspace], range: std::ops::Range<usize>) -> Vec<Pair> {
    range
        .flat_map(|w| {
            let ws = &wss[w];
            ws.workspace
                .training_starts
                .iter()
                .zip(&ws.shortest)
                .map(move |(s, d)| Pair {
                    ws: w,
                    start: *s,
                    shortest: *d,
                })
        })
        .collect()
}

/// Trains one path-finder over the curriculum's workspaces.
pub fn train_curriculum(
    cur: &Curriculum,
    wss: &[RandomWorkspace],
    version: Version,
    constants: Constants,
    progress: &mut dyn Progress,
) -> (Agent, CurriculumStats) {
    let mut c = constants.for_phase(Phase::Curriculum);
    c.learning.hidden_units = cur.hidden_units;
    c.signals.encoding = cur.encoding;
    // Trained without the bound: under it no step reaches an obstacle, so no collision's
    // z = −1 teaches the generator to keep away, and it learns to stall in front of them
    // (validation, learning seed 1: 86 % / 88 % goals with shares 0.5 / 0.8 against 94 % for
    // the same curriculum trained without and driven with the bound).
    c.signals.step_over_clearance = None;
    c.signals.slide_at_edge = false;
    c.strategy.escape = None;
    let mut rng = seeded(cur.seed);
    let mut agent = Agent::fresh(version, c, &mut rng);
    let all = pairs_of(wss, 0..wss.len());
    progress.message("phase 1: the two-layer path-finder on the unobstructed starts");
    let mut stats = CurriculumStats {
        workspace_seeds: cur.source.generator.map(|(_, s)| [s.0, s.1]),
        robot_world_seeds: (cur.robot_worlds.iter()).flat_map(|r| r.seeds()).collect(),
        phase1_steps: phase1(&mut agent, cur, wss, &all),
        hidden_units: cur.hidden_units,
        candidates: cur.candidates,
        ..CurriculumStats::default()
    };
    let mut total = stats.phase1_steps;
    progress.steps(total);
    // §5.2 (constants `learning.hidden_inputs`): with `repulsion` the hidden units are
    // silent where no obstacle is perceived, so learning an obstructed start cannot break
    // the unobstructed ones.
    agent.add_hidden_layer(cur.principle, &mut rng);
    // The memory's verifications by the current agent, carried from start to start while
    // the memory stays the same (within a workspace, and the passes' `all`).
    let mut known: Option<Vec<PathResult>> = None;
    for w in 0..wss.len() {
        let memory = pairs_of(wss, 0..w + 1);
        known = None;
        let ws = &wss[w].workspace;
        let mut rep = WorkspaceReport {
            seed: wss[w].seed,
            obstacles: ws.obstacles.len(),
            starts: ws.training_starts.len(),
            obstructed: 0,
            learned: 0,
            kept: 0,
            steps: 0,
            memory: Score::default(),
        };
        for (j, p) in pairs_of(wss, w..w + 1).into_iter().enumerate() {
            let obstructed = ws.obstructed(p.start, c.criteria.k_qo_clear);
            rep.obstructed += usize::from(obstructed);
            let crit = criteria(cur, ws, &p, &c);
            if verify(&agent, ws, p.start).qo(&crit) || total >= cur.max_total_steps {
                continue;
            }
            progress.message(&format!(
                "workspace {}/{} (seed {}), start ({:.1}, {:.1})",
                w + 1,
                wss.len(),
                wss[w].seed,
                p.start.x,
                p.start.y
            ));
            rep.learned += 1;
            let stream = derive_seed(derive_seed(cur.seed, 2), (w * 1000 + j) as u64);
            let budget = cur.max_total_steps - total;
            let (kept, steps, paths) =
                learn_start(&agent, cur, wss, &memory, p, budget, stream, known.take());
            known = Some(paths);
            if let Some(a) = kept {
                agent = a;
                rep.kept += 1;
            }
            rep.steps += steps;
            total += steps;
            progress.steps(total);
        }
        let paths = known.get_or_insert_with(|| verified(&agent, wss, &memory));
        rep.memory = score_of(&memory, paths);
        stats.workspaces.push(rep);
    }
    // The last workspace's memory is `all`: its verifications carry into the passes.
    for pass in 2..=cur.passes {
        let rep = relearn_pass(
            &mut agent, cur, wss, &all, pass, &mut total, &mut known, progress,
        );
        stats.passes.push(rep);
    }
    stats.total_steps = total;
    stats.budget_exhausted = total >= cur.max_total_steps;
    agent.constants.signals.step_over_clearance = cur.step_over_clearance;
    agent.constants.signals.slide_at_edge = cur.slide_at_edge;
    agent.constants.strategy.escape = cur.escape;
    stats.memory = score(&agent, wss, &all);
    (agent, stats)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_keep_rules_score_weighs_collisions_by_collision_cost() {
        // Two timeouts turned into successes (SPL 0.875 each) bought with a collision from a
        // start that had a path of SPL 0.75: kept at cost 1 (the value does not drop, §4.2's
        // "at least as good"), refused at cost 3.
        let before = Score {
            starts: 3,
            goal: 1,
            collision: 0,
            spl: 0.75,
        };
        let after = Score {
            starts: 3,
            goal: 2,
            collision: 1,
            spl: 1.75,
        };
        assert!(after.value(1.0) >= before.value(1.0));
        assert!(after.value(3.0) < before.value(3.0));
        assert!((after.value(3.0) - (1.75 - 3.0)).abs() < 1e-12);
        // A collision turned into a timeout (SPL unchanged) gains the cost.
        let timeout = Score {
            collision: 0,
            ..after
        };
        assert!((timeout.value(3.0) - after.value(3.0) - 3.0).abs() < 1e-12);
    }

    #[test]
    fn a_body_radius_trains_in_configuration_space_without_starts_the_body_cannot_take() {
        let text = |r: f64| {
            format!(
                "seed: 1\nhidden_units: 2\ncandidates: 1\npasses: 1\nrecovery_rounds: 0\n\
                 qo_length_over_shortest: 1.1\nmax_start_steps: 10\nmax_total_steps: 10\n\
                 body_radius: {r}\nworkspaces: [{}]\n",
                concat!(env!("CARGO_MANIFEST_DIR"), "/config/workspaces/paper.yaml")
            )
        };
        let plain = Curriculum::from_yaml_str(&text(0.0), "t").expect("valid");
        let body = Curriculum::from_yaml_str(&text(0.3), "t").expect("valid");
        let (p, b) = (
            &plain.workspaces().expect("ws")[0],
            &body.workspaces().expect("ws")[0],
        );
        assert_eq!(b.workspace.room.x0, 0.3);
        for (o, g) in p.workspace.obstacles.iter().zip(&b.workspace.obstacles) {
            assert_eq!(g.radius, o.radius + 0.3);
        }
        let lost = (p.workspace.training_starts.iter())
            .filter(|&&s| !b.workspace.training_starts.contains(&s))
            .count();
        assert_eq!(
            lost + b.workspace.training_starts.len(),
            p.workspace.training_starts.len()
        );
        assert_eq!(b.shortest.len(), b.workspace.training_starts.len());
        assert!(
            Curriculum::from_yaml_str(&text(-0.1), "t").is_err(),
            "negative radius"
        );
    }
}
