//! Beyond the paper: the trained path-finder and two baselines, a Khatib potential field and
//! a sampling controller of the DWA/DWB kind (src/baselines/dwa.rs), on seeded random non-maze-like
//! workspaces (src/world/random_workspace.rs: 3–12 obstacles of mixed radii; start and goal at
//! least 0.5 from every obstacle; a workspace with no collision-free path is drawn again),
//! each reactive alone and following the global planner's subgoals (§6 hybrid). Success,
//! collision, timeout and qo rates, length over straight-line distance, minimum clearance
//! and SPL (success weighted by shortest-path length over path length, Anderson et al.
//! 2018). Evaluation workspace seeds are `evaluate.first_seed` and up; a model trained on
//! random workspaces whose seeds overlap them is refused ([`check_seeds`]). Apart from those
//! rows, the path-finder with the node's safety shield ([`run_shielded`], issue 10 §4): what a
//! robot running the node gets, with the shield's interventions counted.

use super::stats::mean;
use super::{OutFile, Params, Report, Ticker, par_runs_sharded};
use crate::baselines::drive::drive_until;
use crate::figures::svg::{Figure, Panel, colour};
use crate::pathfinder::agent::Agent;
use crate::pathfinder::paths::{EscapingDriver, PathResult};
use crate::rng::Rng;
use crate::robot::safety_shield::{Holonomic, Shield, StepAction};
use crate::training::model::Model;
use crate::training::robot_curriculum;
use crate::world::geometry::Point;
use crate::world::planner::Subgoals;
use crate::world::random_workspace::{GeneratorSpec, RandomWorkspace, draw, for_seed};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::fmt::Write;

pub use super::controllers::{
    Baselines, Controller, Episode, Metrics, metrics, row_name, run_controller, subgoals,
};

/// The generator of the evaluation: `evaluate`'s settings in the workspace's room, one start.
pub fn spec(p: &Params) -> GeneratorSpec {
    spec_in(&p.settings.evaluate, p.workspace.room)
}

/// The evaluation's generator from its settings `e`, in `room`, one start per workspace
/// (also what the diagnostic examples draw their validation workspaces from).
pub fn spec_in(
    e: &crate::experiments::settings::EvaluateSettings,
    room: crate::world::geometry::Room,
) -> GeneratorSpec {
    GeneratorSpec {
        room,
        obstacles: e.obstacles,
        radius: e.radius,
        min_endpoint_clearance: e.min_endpoint_clearance,
        min_start_goal: e.min_start_goal,
        starts: 1,
        free_margin: e.free_margin,
        grid: e.grid,
        max_draws: e.max_draws,
        blocked: None,
    }
}

fn episode_of(w: RandomWorkspace) -> Episode {
    Episode {
        seed: w.seed,
        start: w.workspace.training_starts[0],
        shortest: w.shortest[0],
        draws: w.draws,
        workspace: w.workspace,
    }
}

/// Draws one episode of the evaluation's generator from `rng`.
pub fn draw_episode(p: &Params, rng: &mut Rng) -> Episode {
    episode_of(draw(&spec(p), rng))
}

/// Episode `i` of the evaluation: workspace seed `first_seed + i`.
pub fn episode(p: &Params, i: usize) -> Episode {
    episode_of(for_seed(
        &spec(p),
        p.settings.evaluate.first_seed + i as u64,
    ))
}

/// The workspace seeds of the evaluation and of the model's training.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Seeds {
    /// [first, count].
    pub evaluation: [u64; 2],
    /// [first, count] of the model's training workspaces (None: not trained on random ones).
    pub training: Option<[u64; 2]>,
    pub disjoint: bool,
}

/// Why an evaluation was refused.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum EvaluateError {
    #[error(
        "the model was trained on workspace seeds {0:?} ([first, count]), which overlap the \
         evaluation's {1:?}: held-out data must never be trained on"
    )]
    SeedsOverlap([u64; 2], [u64; 2]),
    #[error(
        "the model was trained on robot-world seeds {0:?} ([first, count]), which overlap the \
         evaluation's robot worlds {1:?}: held-out data must never be trained on"
    )]
    RobotSeedsOverlap([u64; 2], [u64; 2]),
}

/// The model's robot-world training seeds against the robot rows' (issue 22; each range
/// against every kind's, the kinds sharing one seed space).
fn check_robot_seeds(p: &Params, model: &Model) -> Result<(), EvaluateError> {
    let r = &p.settings.robot_worlds;
    let evaluation = [r.clutter.first_seed, r.walls.first_seed].map(|f| [f, p.runs as u64]);
    let curriculum = model.training.curriculum.as_ref();
    for t in curriculum.iter().flat_map(|c| &c.robot_world_seeds) {
        if let Some(e) = evaluation
            .iter()
            .find(|e| robot_curriculum::overlap(*t, **e))
        {
            return Err(EvaluateError::RobotSeedsOverlap(*t, *e));
        }
    }
    Ok(())
}

/// The evaluation's and the training's seed ranges; an error when they overlap.
pub fn check_seeds(p: &Params, model: &Model) -> Result<Seeds, EvaluateError> {
    let evaluation = [p.settings.evaluate.first_seed, p.runs as u64];
    let training = model
        .training
        .curriculum
        .as_ref()
        .and_then(|c| c.workspace_seeds);
    check_robot_seeds(p, model)?;
    let disjoint = training.is_none_or(|t| {
        let (a0, a1) = (t[0], t[0].saturating_add(t[1]));
        let (b0, b1) = (evaluation[0], evaluation[0].saturating_add(evaluation[1]));
        a1 <= b0 || b1 <= a0
    });
    match training {
        Some(t) if !disjoint => Err(EvaluateError::SeedsOverlap(t, evaluation)),
        _ => Ok(Seeds {
            evaluation,
            training,
            disjoint,
        }),
    }
}

/// What the safety shield did in one episode or, summed, in a row's episodes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ShieldCounts {
    /// Steps the path-finder proposed.
    pub steps: usize,
    /// Steps the shield shortened or slowed down (not slid).
    pub shortened: usize,
    /// Blocked steps it slid along (or turned round) what blocked them.
    pub slid: usize,
    /// Episodes ended by a hold.
    pub held: usize,
}

impl ShieldCounts {
    fn add(mut self, o: &ShieldCounts) -> ShieldCounts {
        self.steps += o.steps;
        self.shortened += o.shortened;
        self.slid += o.slid;
        self.held += o.held;
        self
    }
}

/// The path-finder's deterministic steps through the node's safety shield, as the node
/// applies it for a robot that moves to each step's target ([`Shield::shield_step`] with the
/// node's defaults: [`Shield::NODE_DEFAULT`], a holonomic drive at [`Holonomic::NODE_DEFAULT`],
/// one metre per workspace unit, the room's walls). A hold ends the episode as a failure
/// (a timeout, counted in `held`): in a static workspace the deterministic path-finder
/// proposes the same step from the same place for ever, and the node would report it stuck.
pub fn run_shielded(
    agent: &Agent,
    e: &Episode,
    sg: Option<Subgoals>,
    shield: &Shield,
    drive: &Holonomic,
) -> (PathResult, ShieldCounts) {
    let k = agent.constants.signals;
    let ws = &e.workspace;
    let mut n = ShieldCounts::default();
    let motion_of = |s: Point| drive.motion(s);
    let mut driver = EscapingDriver::new(agent);
    let path = drive_until(
        ws,
        e.start,
        agent.constants.strategy.max_path_steps,
        &k,
        sg,
        &mut |r, g, o| {
            let proposed = driver.step(r, g, o, &ws.room);
            let v = shield.shield_step(r, proposed, &motion_of, drive.period, o, &ws.room);
            n.steps += 1;
            match v.action {
                StepAction::Held => {
                    n.held = 1;
                    return None;
                }
                StepAction::Changed if v.slid_taken => n.slid += 1,
                StepAction::Changed => n.shortened += 1,
                StepAction::Kept => {}
            }
            Some(v.step)
        },
    );
    (path, n)
}

/// What one episode gives: every controller's reactive paths, then its paths with subgoals,
/// in [`Controller::ALL`]'s order, then the path-finder with the shield, reactive and with
/// subgoals, then (a model with `signals.step_over_clearance` only) its learned generator
/// reactive without that bound; the shield's counts of those two; and whether a plan was made.
type EpisodeRuns = (Vec<PathResult>, Vec<ShieldCounts>, bool);

/// `unbounded`: the path-finder without its step bound, when it has one.
fn run_episode(
    agent: &Agent,
    unbounded: Option<&Agent>,
    b: &Baselines,
    p: &Params,
    e: &Episode,
) -> EpisodeRuns {
    let sg = subgoals(p, &e.workspace, e.start);
    let mut out: Vec<PathResult> = Controller::ALL
        .iter()
        .map(|c| run_controller(*c, agent, b, e, None))
        .collect();
    for c in Controller::ALL {
        out.push(run_controller(c, agent, b, e, sg.clone()));
    }
    let mut counts = Vec::new();
    for with in [None, sg.clone()] {
        let (path, n) = run_shielded(
            agent,
            e,
            with,
            &Shield::NODE_DEFAULT,
            &Holonomic::NODE_DEFAULT,
        );
        out.push(path);
        counts.push(n);
    }
    if let Some(a) = unbounded {
        out.push(run_controller(Controller::PathFinder, a, b, e, None));
    }
    (out, counts, sg.is_some())
}

/// One row of the table.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Row {
    pub controller: String,
    pub key: String,
    pub subgoals: bool,
    pub metrics: Metrics,
    /// The shield's counts over the row's episodes (rows with the node's shield only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shield: Option<ShieldCounts>,
}

/// `p.runs` random episodes, every controller with and without subgoals; then `p.runs` of
/// each kind of robot world ([`super::evaluate_robot`]).
pub fn run(p: &Params, model: &Model, tick: Ticker<'_>) -> Report {
    let agent = model.to_agent();
    let unbounded = agent
        .constants
        .signals
        .step_over_clearance
        .map(|_| agent.without_step_bound());
    let b = Baselines::of(p);
    // The episodes are drawn from their seeds (the same everywhere); the controllers' paths
    // are the shardable jobs (batch `runs1700`).
    let eps: Vec<Episode> = (0..p.runs).into_par_iter().map(|i| episode(p, i)).collect();
    let runs: Vec<EpisodeRuns> = par_runs_sharded(p, 1700, p.runs, tick, |i, _| {
        run_episode(&agent, unbounded.as_ref(), &b, p, &eps[i])
    });
    let planned = runs.iter().filter(|r| r.2).count();
    let mut rows = Vec::new();
    let mut columns: Vec<Vec<PathResult>> = Vec::new();
    for (j, (c, with)) in Controller::ALL
        .iter()
        .map(|c| (*c, false))
        .chain(Controller::ALL.iter().map(|c| (*c, true)))
        .enumerate()
    {
        let paths: Vec<PathResult> = runs.iter().map(|r| r.0[j].clone()).collect();
        rows.push(Row {
            controller: row_name(c, model),
            key: c.key().into(),
            subgoals: with,
            metrics: metrics(&eps, &paths, p),
            shield: None,
        });
        columns.push(paths);
    }
    let shielded = 2 * Controller::ALL.len();
    for (j, with) in [false, true].into_iter().enumerate() {
        let paths: Vec<PathResult> = runs.iter().map(|r| r.0[shielded + j].clone()).collect();
        let counts = runs
            .iter()
            .fold(ShieldCounts::default(), |a, r| a.add(&r.1[j]));
        rows.push(Row {
            controller: format!(
                "{} + node's shield",
                row_name(Controller::PathFinder, model)
            ),
            key: format!("{}_shield", Controller::PathFinder.key()),
            subgoals: with,
            metrics: metrics(&eps, &paths, p),
            shield: Some(counts),
        });
    }
    if let Some(share) = agent.constants.signals.step_over_clearance {
        let paths: Vec<PathResult> = runs.iter().map(|r| r.0[shielded + 2].clone()).collect();
        rows.push(Row {
            controller: format!(
                "{} without its step bound ({share} × clearance)",
                row_name(Controller::PathFinder, model)
            ),
            key: format!("{}_unbounded", Controller::PathFinder.key()),
            subgoals: false,
            metrics: metrics(&eps, &paths, p),
            shield: None,
        });
    }
    let seeds = check_seeds(p, model).unwrap_or(Seeds {
        evaluation: [p.settings.evaluate.first_seed, p.runs as u64],
        training: None,
        disjoint: false,
    });
    let robot = super::evaluate_robot::run(p, model, &agent, &b, tick);
    let md = markdown(p, model, &rows, &eps, &seeds, planned) + "\n\n" + &robot.markdown;
    let csv = csv(&rows);
    let svg = figure(&eps, &columns);
    let mut json = serde_json::json!({
        "episodes": p.runs,
        "seeds": seeds,
        "planned": planned,
        "mean_draws": mean(&eps.iter().map(|e| e.draws as f64).collect::<Vec<_>>()),
        "rows": rows,
        "baselines": {"potential_field": b.potential_field, "dwa": b.dwa},
        "robot_worlds": robot.json,
    });
    // The reactive metrics under the controllers' keys (the shield's rows under
    // `path_finder_shield`, their counts under `<key>_counts`); with subgoals under
    // `<key>_subgoals`.
    for r in &rows {
        let k = if r.subgoals {
            format!("{}_subgoals", r.key)
        } else {
            r.key.clone()
        };
        if let Some(c) = r.shield {
            json[format!("{k}_counts")] = serde_json::to_value(c).unwrap_or_default();
        }
        json[k] = serde_json::to_value(&r.metrics).unwrap_or_default();
    }
    Report {
        name: "evaluate".into(),
        json,
        markdown: md,
        files: vec![
            OutFile {
                name: "evaluate.csv".into(),
                contents: csv,
            },
            OutFile {
                name: "evaluate.svg".into(),
                contents: svg,
            },
            OutFile {
                name: "evaluate-robot.csv".into(),
                contents: robot.csv,
            },
            OutFile {
                name: "evaluate-robot.svg".into(),
                contents: robot.svg,
            },
        ],
    }
}

fn markdown(
    p: &Params,
    model: &Model,
    rows: &[Row],
    eps: &[Episode],
    seeds: &Seeds,
    planned: usize,
) -> String {
    let e = &p.settings.evaluate;
    let s = p.settings.potential_field;
    let d = p.settings.dwa;
    let redraws = mean(&eps.iter().map(|e| e.draws as f64).collect::<Vec<_>>());
    let training = match seeds.training {
        Some(t) => format!(
            "the model was trained on workspace seeds {}–{}: disjoint from these",
            t[0],
            t[0] + t[1].saturating_sub(1)
        ),
        None => format!(
            "the model (`{}`) was not trained on random workspaces",
            model.training.kind
        ),
    };
    let slide = if model.constants.signals.slide_at_edge {
        ", and where that leaves no step it slides the step along the obstacle's edge \
         (`signals.slide_at_edge`)"
    } else {
        ""
    };
    let bound = match model.constants.signals.step_over_clearance {
        Some(share) => format!(
            " The path-finder's model also bounds each of its steps to {share} of its \
             clearance to the nearest obstacle (`signals.step_over_clearance`, beyond the \
             paper; it was trained without){slide}: the row *without its step bound* is its \
             learned step generator alone."
        ),
        None => String::new(),
    };
    let mut md = format!(
        "{} seeded random workspaces in the paper's 10 × 10 room, workspace seeds {}–{} \
         ({training}): {}–{} obstacles of radius {}–{}, start and goal at least {} from every \
         obstacle and {} apart; a workspace is drawn again until a path {} clear of obstacles \
         and walls exists on a {}-unit grid (mean draws {redraws:.2}). The path-finder and the \
         potential field see the goal and the obstacles (not the walls); the sampling \
         controller also knows the walls. All step through the same post-processing limits \
         (eqs. 3–4: at most min(perception range, d) per step) and end at the goal, a \
         collision or 500 steps.{bound} *Subgoals*: the global planner (A*, src/world/planner.rs) plans \
         with the first clearance margin of {:?} that gives a plan ({planned} of {} episodes; \
         otherwise the controller is reactive alone) and the controller heads for its \
         waypoints in turn (§6). Potential field: attraction {}, η = {}, ρ₀ = {}. Sampling: {} \
         directions × {} lengths, rollout {}, weights goal {} / clearance {} (cap {}) / heading \
         {}, safety {}. Both baselines' gains were tuned on the training curriculum's \
         workspaces only (`reflex-nav experiment tune`), never on these.\n\n\
         | controller | subgoals | success | collision | timeout | qo | length / d (successes) | min clearance (successes) | SPL | steps (successes) |\n\
         |---|---|---|---|---|---|---|---|---|---|\n",
        p.runs,
        seeds.evaluation[0],
        seeds.evaluation[0] + seeds.evaluation[1].saturating_sub(1),
        e.obstacles[0],
        e.obstacles[1],
        e.radius[0],
        e.radius[1],
        e.min_endpoint_clearance,
        e.min_start_goal,
        e.free_margin,
        e.grid,
        e.planner_margins,
        p.runs,
        s.attraction,
        s.repulsion,
        s.influence,
        d.directions,
        d.lengths,
        d.rollout,
        d.w_goal,
        d.w_clearance,
        d.clearance_cap,
        d.w_heading,
        d.safety,
    );
    for r in rows.iter().filter(|r| r.shield.is_none()) {
        let m = &r.metrics;
        let _ = writeln!(
            md,
            "| {} | {} | {:.1} % | {:.1} % | {:.1} % | {:.1} % | {:.3} | {:.3} | {:.3} | {:.1} |",
            r.controller,
            if r.subgoals { "yes" } else { "no" },
            100.0 * m.success,
            100.0 * m.collision,
            100.0 * m.timeout,
            100.0 * m.qo,
            m.length_ratio,
            m.min_clearance,
            m.spl,
            m.steps
        );
    }
    md.push_str(
        "\nSPL's shortest path is the grid's (an upper bound of the true one by a few per cent). \
         Length / d and clearance are over each controller's own successes.\n\n",
    );
    md.push_str(&shield_table(rows));
    md.push_str(&targets(rows));
    md.push_str("\n![evaluate]({dir}/evaluate.svg)");
    md
}

/// The path-finder's rows with the node's safety shield, apart from its own.
fn shield_table(rows: &[Row]) -> String {
    let s = Shield::NODE_DEFAULT;
    let h = Holonomic::NODE_DEFAULT;
    let mut md = format!(
        "**With the node's safety shield** (not the path-finder's own numbers: issue 10 §4). \
         The same path-finder's steps pass through the shield as `reflex-nav node` applies it \
         by default to a robot that moves to each step's target (`Shield::shield_step`: \
         `safety_margin` {} from obstacles and walls, `safety_ttc_s` {} s, a holonomic drive \
         at {} Hz and `max_speed` {} m/s, one metre per workspace unit): a step is slid along \
         what blocks it, shortened to keep the margin, slowed as the time to collision \
         shrinks, or held. The path-finder is deterministic and the workspace static, so a \
         hold repeats for ever: it ends the episode as a failure (*held*; the node would \
         report it stuck). *Timeout*: 500 steps without a hold.\n\n\
         | controller | subgoals | success | collision | held | timeout | SPL | length / d (successes) | min clearance (successes) | steps (successes) | steps shortened | steps slid |\n\
         |---|---|---|---|---|---|---|---|---|---|---|---|\n",
        s.margin,
        s.ttc_s,
        1.0 / h.period,
        h.max_speed
    );
    for r in rows {
        let Some(c) = r.shield else { continue };
        let m = &r.metrics;
        let n = m.episodes.max(1) as f64;
        let held = c.held as f64 / n;
        let share = |x: usize| format!("{x} ({:.1} %)", 100.0 * x as f64 / c.steps.max(1) as f64);
        let _ = writeln!(
            md,
            "| {} | {} | {:.1} % | {:.1} % | {:.1} % | {:.1} % | {:.3} | {:.3} | {:.3} | {:.1} | {} | {} |",
            r.controller,
            if r.subgoals { "yes" } else { "no" },
            100.0 * m.success,
            100.0 * m.collision,
            100.0 * held,
            100.0 * (m.timeout - held),
            m.spl,
            m.length_ratio,
            m.min_clearance,
            m.steps,
            share(c.shortened),
            share(c.slid),
        );
    }
    md.push_str(
        "\nSteps shortened / slid are out of all the steps proposed in the row's episodes.\n\n",
    );
    md
}

/// Issue 9's targets for the path-finder, each with by how much it is met or missed.
fn targets(rows: &[Row]) -> String {
    let pf = |sub: bool| {
        rows.iter()
            .find(|r| r.key == Controller::PathFinder.key() && r.subgoals == sub)
            .map(|r| r.metrics.clone())
            .unwrap_or_default()
    };
    let (re, sg) = (pf(false), pf(true));
    let pct = |x: f64| format!("{:.1} %", 100.0 * x);
    let n = sg.episodes as f64;
    // (what, target, measured, margin: ≥ 0 met by, < 0 missed by; its text)
    let lines = [
        (
            "reactive: success",
            "≥ 90 %",
            pct(re.success),
            100.0 * (re.success - 0.90),
            1,
            " points",
        ),
        (
            "reactive: collisions",
            "≤ 3 %",
            pct(re.collision),
            100.0 * (0.03 - re.collision),
            1,
            " points",
        ),
        (
            "reactive: SPL",
            "≥ 0.85",
            format!("{:.3}", re.spl),
            re.spl - 0.85,
            3,
            "",
        ),
        (
            "subgoals: success",
            "≥ 98 %",
            pct(sg.success),
            100.0 * (sg.success - 0.98),
            1,
            " points",
        ),
        (
            "subgoals: collisions",
            "0",
            format!("{} of {}", (sg.collision * n).round(), n),
            -(sg.collision * n).round(),
            0,
            " episodes",
        ),
    ];
    let mut md = String::from(
        "Issue 9's targets for the path-finder:\n\n| | target | measured | met |\n|---|---|---|---|\n",
    );
    for (what, target, measured, margin, digits, unit) in lines {
        let met = if margin == 0.0 {
            "yes".to_string()
        } else if margin > 0.0 {
            format!("yes, by {margin:.digits$}{unit}")
        } else {
            format!("no, missed by {:.digits$}{unit}", -margin)
        };
        let _ = writeln!(md, "| {what} | {target} | {measured} | {met} |");
    }
    md
}

fn csv(rows: &[Row]) -> String {
    let mut csv = String::from(
        "controller,subgoals,episodes,success,collision,timeout,qo,length_ratio,min_clearance,spl,steps,shield_held,shield_steps,shield_shortened,shield_slid\n",
    );
    for r in rows {
        let m = &r.metrics;
        let shield = r.shield.map_or(",,,".to_string(), |c| {
            format!("{},{},{},{}", c.held, c.steps, c.shortened, c.slid)
        });
        let _ = writeln!(
            csv,
            "{},{},{},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{:.2},{shield}",
            r.controller,
            r.subgoals,
            m.episodes,
            m.success,
            m.collision,
            m.timeout,
            m.qo,
            m.length_ratio,
            m.min_clearance,
            m.spl,
            m.steps
        );
    }
    csv
}

/// The first episodes' reactive paths of the three controllers.
fn figure(eps: &[Episode], columns: &[Vec<PathResult>]) -> String {
    let mut f = Figure::new(
        "Random workspaces, reactive: path-finder (by outcome), potential field (green dashed), sampling (grey)",
    );
    for i in 0..eps.len().min(4) {
        let w = &eps[i].workspace;
        let mut panel = Panel::workspace(
            format!("seed {}", eps[i].seed),
            w.room,
            &w.obstacles,
            w.goal,
        );
        let ours = &columns[0][i];
        panel.path(
            &ours.points,
            super::maps::outcome_colour(ours.outcome),
            false,
        );
        panel.path(&columns[1][i].points, colour::BASELINE, true);
        panel.path(&columns[2][i].points, colour::ARROW, true);
        panel.start(eps[i].start);
        panel.note(format!(
            "path-finder {:?}, potential field {:?}, sampling {:?}",
            ours.outcome, columns[1][i].outcome, columns[2][i].outcome
        ));
        f.panels.push(panel);
    }
    f.legend(colour::GOAL, "path-finder reaches the goal")
        .legend(colour::COLLISION, "path-finder collides")
        .legend(colour::TIMEOUT, "path-finder 500 steps")
        .legend(colour::BASELINE, "potential field")
        .legend(colour::ARROW, "sampling (DWA/DWB kind)");
    f.render()
}

/// The value a baseline is tuned for: its success rate, SPL breaking ties.
fn tuning_value(m: &Metrics) -> f64 {
    m.success + 1e-3 * m.spl
}

/// Tunes each baseline for its own best (reactive, [`tuning_value`]) on the training
/// workspaces `train` (never the evaluation's), over a fixed grid of gains; returns the best
/// gains and a Markdown table of what was tried.
pub fn tune(p: &Params, agent: &Agent, train: &[RandomWorkspace]) -> (Baselines, String) {
    let eps: Vec<Episode> = train
        .iter()
        .flat_map(|w| {
            w.workspace
                .training_starts
                .iter()
                .zip(&w.shortest)
                .map(|(s, d)| Episode {
                    seed: w.seed,
                    workspace: w.workspace.clone(),
                    start: *s,
                    shortest: *d,
                    draws: w.draws,
                })
        })
        .collect();
    let base = Baselines::of(p);
    let eval = |c: Controller, b: &Baselines| -> Metrics {
        let paths: Vec<PathResult> = eps
            .par_iter()
            .map(|e| run_controller(c, agent, b, e, None))
            .collect();
        metrics(&eps, &paths, p)
    };
    let mut md = format!(
        "Tuning on {} training episodes ({} workspaces), reactive, for success (SPL breaking ties).\n\n\
         | controller | gains | success | collision | SPL |\n|---|---|---|---|---|\n",
        eps.len(),
        train.len()
    );
    let mut best_pf = (f64::NEG_INFINITY, base.potential_field);
    for repulsion in [0.05, 0.1, 0.25, 0.5, 1.0, 2.0] {
        for influence in [0.5, 1.0, 1.5, 2.0, 3.0] {
            let mut b = base;
            b.potential_field.repulsion = repulsion;
            b.potential_field.influence = influence;
            let m = eval(Controller::PotentialField, &b);
            let _ = writeln!(
                md,
                "| potential field | η {repulsion}, ρ₀ {influence} | {:.3} | {:.3} | {:.3} |",
                m.success, m.collision, m.spl
            );
            if tuning_value(&m) > best_pf.0 {
                best_pf = (tuning_value(&m), b.potential_field);
            }
        }
    }
    let mut best_dwa = (f64::NEG_INFINITY, base.dwa);
    for rollout in [0, 1, 2] {
        for w_clearance in [0.0, 0.1, 0.3, 1.0] {
            for w_heading in [0.0, 0.2, 0.5] {
                for safety in [0.05, 0.1, 0.2] {
                    let mut b = base;
                    b.dwa.rollout = rollout;
                    b.dwa.w_clearance = w_clearance;
                    b.dwa.w_heading = w_heading;
                    b.dwa.safety = safety;
                    let m = eval(Controller::Dwa, &b);
                    let _ = writeln!(
                        md,
                        "| sampling | rollout {rollout}, clearance {w_clearance}, heading {w_heading}, safety {safety} | {:.3} | {:.3} | {:.3} |",
                        m.success, m.collision, m.spl
                    );
                    if tuning_value(&m) > best_dwa.0 {
                        best_dwa = (tuning_value(&m), b.dwa);
                    }
                }
            }
        }
    }
    let best = Baselines {
        potential_field: best_pf.1,
        dwa: best_dwa.1,
    };
    let _ = writeln!(
        md,
        "\nBest: potential field η {}, ρ₀ {}; sampling rollout {}, clearance {}, heading {}, safety {}.",
        best.potential_field.repulsion,
        best.potential_field.influence,
        best.dwa.rollout,
        best.dwa.w_clearance,
        best.dwa.w_heading,
        best.dwa.safety
    );
    (best, md)
}
