//! Figs. 11–13 (§5.2.3): the trained path-finder in workspaces it never saw — a new goal,
//! more obstacles, both — before and after a "light additional learning phase"; and the same
//! three changes drawn at random `--runs` times, for rates.

use super::maps::{Rates, behaviour_panels, circle, grid_rates, path_legend, valid_starts};
use super::{OutFile, Params, Report, Ticker, par_runs_sharded};
use crate::figures::svg::Figure;
use crate::pathfinder::agent::Agent;
use crate::pathfinder::paths::run_path;
use crate::rng::Rng;
use crate::training::model::Model;
use crate::training::trainer::{Reinit, Task, discover_stable_qo_path, start_criteria};
use crate::world::geometry::{Circle, Point};
use crate::world::workspace::Workspace;
use rand::RngExt;
use serde::{Deserialize, Serialize};
use std::fmt::Write;

/// The three kinds of change.
pub const FAMILIES: [&str; 3] = ["new goal", "more obstacles", "new goal and more obstacles"];

/// What the light additional learning did.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Relearning {
    pub steps: u64,
    pub qo_before: usize,
    pub qo_after: usize,
    pub starts: usize,
    /// No start's learning helped, so the original path-finder was kept.
    pub kept_original: bool,
}

fn qo_count(agent: &Agent, ws: &Workspace, starts: &[Point]) -> usize {
    let max = agent.constants.strategy.max_path_steps;
    starts
        .iter()
        .filter(|s| run_path(agent, ws, **s, max).qo(&start_criteria(ws, **s, &agent.constants)))
        .count()
}

/// The "light additional learning phase": Fig. 5 from each start without a qo-path, in turn,
/// starting from the trained path-finder (a reinitialisation restores it, as in §5.2), with
/// an equal share of `budget` steps each; a start's learning is kept only when the
/// path-finder then solves more of `starts` than before it.
pub fn relearn(
    agent: &Agent,
    ws: &Workspace,
    starts: &[Point],
    budget: u64,
    rng: &mut Rng,
) -> (Agent, Relearning) {
    let c = agent.constants;
    let max = c.strategy.max_path_steps;
    let before = qo_count(agent, ws, starts);
    let failing: Vec<Point> = starts
        .iter()
        .copied()
        .filter(|s| !run_path(agent, ws, *s, max).qo(&start_criteria(ws, *s, &c)))
        .collect();
    let share = budget / failing.len().max(1) as u64;
    let mut a = agent.clone();
    let mut steps = 0;
    let mut mastered = before;
    for s in failing {
        if run_path(&a, ws, s, max).qo(&start_criteria(ws, s, &c)) {
            continue;
        }
        let snapshot = a.clone();
        let task = Task {
            start: s,
            criteria: start_criteria(ws, s, &c),
            enough_experience: c.incremental.enough_experience,
            max_steps: share,
        };
        let run = discover_stable_qo_path(&mut a, ws, &task, Reinit::Restore(&snapshot), rng);
        steps += run.steps;
        let now = qo_count(&a, ws, starts);
        if now > mastered {
            mastered = now;
        } else {
            a = snapshot;
        }
    }
    let r = Relearning {
        steps,
        qo_before: before,
        qo_after: mastered,
        starts: starts.len(),
        kept_original: mastered == before,
    };
    (a, r)
}

/// The fixed workspaces of Figs. 11, 12 and 13.
pub fn scenarios(p: &Params) -> [Workspace; 3] {
    let g = &p.settings.generalization;
    let base = &p.workspace;
    let mut a = base.clone();
    a.name = "new goal".into();
    a.goal = Point::new(g.new_goal[0], g.new_goal[1]);
    let mut b = base.clone();
    b.name = "more obstacles".into();
    b.obstacles.extend(g.extra_obstacles.iter().map(circle));
    let mut c = base.clone();
    c.name = "new goal and more obstacles".into();
    c.goal = Point::new(g.both_goal[0], g.both_goal[1]);
    c.obstacles.extend(g.both_obstacles.iter().map(circle));
    [a, b, c]
}

fn random_goal(ws: &Workspace, rng: &mut Rng) -> Point {
    let r = ws.room;
    for _ in 0..1000 {
        let q = Point::new(
            rng.random_range(r.x0 + 1.0..r.x1 - 1.0),
            rng.random_range(r.y0 + 1.0..r.y1 - 1.0),
        );
        if ws.obstacles.iter().all(|o| o.edge_distance(q) >= 0.5) {
            return q;
        }
    }
    ws.goal
}

fn random_obstacles(ws: &Workspace, p: &Params, rng: &mut Rng) -> Vec<Circle> {
    let g = &p.settings.generalization;
    let n = rng.random_range(g.random_obstacles[0]..=g.random_obstacles[1]);
    let r = ws.room;
    let mut v = Vec::new();
    while v.len() < n {
        let rad = rng.random_range(g.random_radius[0]..g.random_radius[1]);
        let c = Point::new(
            rng.random_range(r.x0 + 1.0..r.x1 - 1.0),
            rng.random_range(r.y0 + 1.0..r.y1 - 1.0),
        );
        if (c - ws.goal).norm() - rad >= 0.5 {
            v.push(Circle::new(c.x, c.y, rad));
        }
    }
    v
}

/// A random workspace of `family` (0: goal, 1: obstacles, 2: both).
pub fn random_variant(p: &Params, family: usize, rng: &mut Rng) -> Workspace {
    let mut ws = p.workspace.clone();
    if family != 1 {
        ws.goal = random_goal(&ws, rng);
    }
    if family != 0 {
        let extra = random_obstacles(&ws, p, rng);
        ws.obstacles.extend(extra);
    }
    ws
}

/// One of Figs. 11–13: a changed workspace, with the trained path-finder's rates in it before
/// and after the light additional learning phase.
#[derive(Clone, Debug)]
pub struct Scenario {
    /// 11, 12 or 13.
    pub figure: usize,
    /// The changed workspace, with its valid training starts.
    pub workspace: Workspace,
    pub before: Rates,
    pub relearning: Relearning,
    pub after: Rates,
    /// The path-finder after the relearning.
    pub relearned: Agent,
}

/// One kind of random change, its rates pooled over the runs (no learning).
#[derive(Clone, Debug)]
pub struct Family {
    pub kind: &'static str,
    pub rates: Rates,
}

/// What Figs. 11–13 and the random variants measure.
#[derive(Clone, Debug)]
pub struct Generalization {
    pub runs: usize,
    pub scenarios: Vec<Scenario>,
    /// The rates in the unchanged training workspace, for comparison.
    pub training_workspace: Rates,
    pub random: Vec<Family>,
}

/// Figs. 11–13 and the random variants.
pub fn run(p: &Params, model: &Model, tick: Ticker<'_>) -> Report {
    let agent = model.to_agent();
    let g = measure(p, &agent, tick);
    Report {
        name: "generalization".into(),
        json: json(&g),
        markdown: markdown(&g, p),
        files: files(&g, &agent, p),
    }
}

/// The fixed scenarios (relearned), the random variants and the training workspace's rates.
pub fn measure(p: &Params, agent: &Agent, tick: Ticker<'_>) -> Generalization {
    Generalization {
        runs: p.runs,
        scenarios: relearned_scenarios(p, agent, tick),
        random: random_families(p, agent, tick),
        training_workspace: grid_rates(agent, &p.workspace, p),
    }
}

/// Figs. 11–13's workspaces, each before and after the light relearning. Ticks once per
/// workspace.
fn relearned_scenarios(p: &Params, agent: &Agent, tick: Ticker<'_>) -> Vec<Scenario> {
    let budget = p.settings.generalization.relearn_steps;
    let workspaces: Vec<Workspace> = scenarios(p)
        .into_iter()
        .map(|mut ws| {
            ws.training_starts = valid_starts(&ws, p);
            ws
        })
        .collect();
    // Job i of batch `relearn`: scenario i's rates and relearning (shardable).
    let learned = super::shard::run_jobs(&p.jobs, "relearn", workspaces.len(), &|_| 0.0, &|i| {
        let ws = &workspaces[i];
        let before = grid_rates(agent, ws, p);
        let mut rng = p.rng(1300, i);
        let (a2, rl) = relearn(agent, ws, &ws.training_starts, budget, &mut rng);
        let after = grid_rates(&a2, ws, p);
        tick(1);
        (before, rl, after, a2)
    });
    workspaces
        .into_iter()
        .zip(learned)
        .enumerate()
        .map(
            |(i, (workspace, (before, relearning, after, relearned)))| Scenario {
                figure: 11 + i,
                workspace,
                before,
                relearning,
                after,
                relearned,
            },
        )
        .collect()
}

/// `p.runs` random workspaces of each family, their rates pooled. Ticks twice per run.
fn random_families(p: &Params, agent: &Agent, tick: Ticker<'_>) -> Vec<Family> {
    let variants = par_runs_sharded(p, 1400, p.runs, tick, |_, rng| {
        let r: Vec<Rates> = (0..3)
            .map(|f| {
                let ws = random_variant(p, f, rng);
                grid_rates(agent, &ws, p)
            })
            .collect();
        tick(2);
        r
    });
    FAMILIES
        .iter()
        .enumerate()
        .map(|(f, kind)| Family {
            kind,
            rates: Rates::pool(&variants.iter().map(|v| v[f].clone()).collect::<Vec<_>>()),
        })
        .collect()
}

/// The two tables: the fixed scenarios before and after, and the random families.
fn markdown(g: &Generalization, p: &Params) -> String {
    let mut md = String::from(
        "The trained path-finder in changed workspaces (no learning), then after the light \
         additional learning phase: Fig. 5 from each training start that lacks a qo-path, \
         starting from the trained path-finder, kept only when it then solves more training \
         starts. Rates from a grid of starts:\n\n| figure | workspace | when | ",
    );
    md.push_str(super::maps::RATES_HEADER);
    md.push_str(" learning steps | training starts with a qo-path |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
    for s in &g.scenarios {
        let (fig, name, rl) = (s.figure, &s.workspace.name, &s.relearning);
        let _ = writeln!(
            md,
            "| {fig} | {name} | before | {} – | {} of {} |",
            s.before.md_cells(),
            rl.qo_before,
            rl.starts
        );
        let _ = writeln!(
            md,
            "| {fig} | {name} | after | {} {} | {} of {} |",
            s.after.md_cells(),
            rl.steps,
            rl.qo_after,
            rl.starts
        );
    }
    let r = &p.settings.generalization;
    let _ = write!(
        md,
        "\n{} random workspaces of each kind (goal anywhere at least 0.5 from the obstacles; {}–{} \
         extra obstacles of radius {}–{}), no learning:\n\n| kind | {}\n|---|---|---|---|---|---|---|\n",
        g.runs,
        r.random_obstacles[0],
        r.random_obstacles[1],
        r.random_radius[0],
        r.random_radius[1],
        super::maps::RATES_HEADER
    );
    let _ = writeln!(
        md,
        "| the training workspace | {}",
        g.training_workspace.md_cells()
    );
    for f in &g.random {
        let _ = writeln!(md, "| {} | {}", f.kind, f.rates.md_cells());
    }
    md.push_str("\n![Fig. 11]({dir}/fig11.svg)\n\n![Fig. 12]({dir}/fig12.svg)\n\n![Fig. 13]({dir}/fig13.svg)\n");
    md
}

/// One CSV row of rates.
fn csv_row(csv: &mut String, figure: &str, workspace: &str, when: &str, r: &Rates) {
    let _ = writeln!(
        csv,
        "{figure},{workspace},{when},{},{:.4},{:.4},{:.4},{:.4},{:.4}",
        r.paths, r.goal, r.qo, r.acceptable, r.collision, r.timeout
    );
}

/// generalization.csv: the scenarios' rates before and after, then the random families'.
fn csv(g: &Generalization) -> String {
    let mut csv =
        String::from("figure,workspace,when,paths,goal,qo,acceptable,collision,timeout\n");
    for s in &g.scenarios {
        let fig = s.figure.to_string();
        csv_row(&mut csv, &fig, &s.workspace.name, "before", &s.before);
        csv_row(&mut csv, &fig, &s.workspace.name, "after", &s.after);
    }
    for f in &g.random {
        csv_row(&mut csv, "random", f.kind, "before", &f.rates);
    }
    csv
}

/// A scenario's figure: the trained path-finder's paths and map, and the relearned one's
/// paths.
fn figure(s: &Scenario, agent: &Agent, p: &Params) -> OutFile {
    let (fig, ws) = (s.figure, &s.workspace);
    let starts = ws.training_starts.clone();
    let (pa, pb, _) = behaviour_panels(&format!("Fig. {fig} before"), agent, ws, &starts, p);
    let (pc, _, _) = behaviour_panels(&format!("Fig. {fig} after"), &s.relearned, ws, &starts, p);
    let mut f = Figure::new(format!(
        "Fig. {fig}: {} (before and after light relearning)",
        ws.name
    ));
    f.panels = vec![pa, pb, pc];
    path_legend(&mut f);
    OutFile {
        name: format!("fig{fig}.svg"),
        contents: f.render(),
    }
}

/// Figs. 11–13 and generalization.csv.
fn files(g: &Generalization, agent: &Agent, p: &Params) -> Vec<OutFile> {
    let mut files: Vec<OutFile> = g.scenarios.iter().map(|s| figure(s, agent, p)).collect();
    files.push(OutFile {
        name: "generalization.csv".into(),
        contents: csv(g),
    });
    files
}

fn json(g: &Generalization) -> serde_json::Value {
    let fixed: Vec<serde_json::Value> = g
        .scenarios
        .iter()
        .map(|s| {
            let ws = &s.workspace;
            serde_json::json!({"figure": s.figure, "workspace": ws.name, "goal": [ws.goal.x, ws.goal.y],
                "obstacles": ws.obstacles.len(), "before": s.before, "after": s.after, "relearning": s.relearning})
        })
        .collect();
    let random: Vec<serde_json::Value> = g
        .random
        .iter()
        .map(|f| serde_json::json!({"kind": f.kind, "runs": g.runs, "rates": f.rates}))
        .collect();
    serde_json::json!({"fixed": fixed, "random": random, "training_workspace": g.training_workspace})
}
