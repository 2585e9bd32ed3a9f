//! Behaviour figures: paths from the training starts and the situation-action map (the step
//! the deterministic path-finder takes at each point of a grid), as in Figs. 6, 8 and 9; and
//! the rates (goal / qo / collision) over a grid of starts used by the later experiments.

use super::stats::mean;
use super::{OutFile, Params, Report, Ticker, fmt_num, par_runs_sharded, ratio};
use crate::figures::svg::{Figure, Panel, colour};
use crate::pathfinder::agent::Agent;
use crate::pathfinder::network::Principle;
use crate::pathfinder::paths::{Outcome, PathOptions, PathResult, generate_path_with, run_path};
use crate::training::model::Model;
use crate::training::trainer::{
    IncrementalOptions, IncrementalStats, Quiet, start_criteria, train_incremental,
};
use crate::world::geometry::{Circle, Point};
use crate::world::scene::step_clearance;
use crate::world::workspace::Workspace;
use serde::{Deserialize, Serialize};
use std::fmt::Write;

/// Fig. 6's cost in the paper: 515 steps.
pub const PAPER_FIG6_STEPS: f64 = 515.0;
/// Fig. 9's cost in the paper: 77,315 steps.
pub const PAPER_FIG9_STEPS: f64 = 77315.0;

/// The colour of a path by its outcome.
pub fn outcome_colour(o: Outcome) -> &'static str {
    match o {
        Outcome::Goal => colour::GOAL,
        Outcome::Collision => colour::COLLISION,
        Outcome::Timeout => colour::TIMEOUT,
    }
}

/// Points of a grid of pitch `step` inside the room, at least `min_clear` from every
/// obstacle's edge and `min_goal` from the goal.
pub fn grid_points(ws: &Workspace, step: f64, min_clear: f64, min_goal: f64) -> Vec<Point> {
    let r = ws.room;
    let nx = ((r.x1 - r.x0) / step).floor() as i64;
    let ny = ((r.y1 - r.y0) / step).floor() as i64;
    let mut v = Vec::new();
    for j in 1..ny {
        for i in 1..nx {
            let p = Point::new(r.x0 + i as f64 * step, r.y0 + j as f64 * step);
            let clear = ws.obstacles.iter().all(|o| o.edge_distance(p) >= min_clear);
            if clear && (p - ws.goal).norm() >= min_goal {
                v.push(p);
            }
        }
    }
    v
}

/// The training starts of `ws` that are still valid starts in it (outside the obstacles by
/// the map's clearance, away from the goal).
pub fn valid_starts(ws: &Workspace, p: &Params) -> Vec<Point> {
    let m = &p.settings.map;
    ws.training_starts
        .iter()
        .copied()
        .filter(|s| {
            ws.room.contains(*s)
                && ws
                    .obstacles
                    .iter()
                    .all(|o| o.edge_distance(*s) >= m.min_start_clearance)
                && (s - ws.goal).norm() >= m.min_goal_distance
        })
        .collect()
}

/// Draws the situation-action map: at each grid point, an arrow along the step the
/// deterministic path-finder takes there (length ∝ step length; red when the step collides).
pub fn draw_map(panel: &mut Panel, agent: &Agent, ws: &Workspace, p: &Params) {
    let m = &p.settings.map;
    let k = agent.constants.signals;
    for q in grid_points(ws, m.grid_step, 0.05, 0.3) {
        let d = agent.decide(q, ws.goal, &ws.obstacles);
        let len = d.displacement.norm();
        if len == 0.0 {
            continue;
        }
        let drawn = d.displacement / k.perception_range * m.arrow_length;
        let c = if step_clearance(q, d.target, &ws.obstacles, &ws.room).is_none() {
            colour::COLLISION
        } else {
            colour::ARROW
        };
        panel.arrow(q, q + drawn, c);
    }
}

/// Deterministic paths from `starts`, drawn into `panel` with the starts as triangles.
pub fn draw_paths(
    panel: &mut Panel,
    agent: &Agent,
    ws: &Workspace,
    starts: &[Point],
) -> Vec<PathResult> {
    let max = agent.constants.strategy.max_path_steps;
    starts
        .iter()
        .map(|s| {
            let r = run_path(agent, ws, *s, max);
            panel.path(&r.points, outcome_colour(r.outcome), false);
            panel.start(*s);
            r
        })
        .collect()
}

/// A deterministic path without learning, with an optional perception and recording.
pub fn path_with(
    agent: &Agent,
    ws: &Workspace,
    start: Point,
    perception: Option<&mut dyn crate::pathfinder::paths::Perception>,
) -> PathResult {
    let mut a = agent.clone();
    let mut rng = crate::rng::seeded(0);
    let opts = PathOptions::deterministic(agent.constants.strategy.max_path_steps);
    generate_path_with(&mut a, ws, start, opts, &mut rng, perception, &mut |_| {}).0
}

/// Rates of a set of paths.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Rates {
    pub paths: usize,
    pub goal: f64,
    pub collision: f64,
    pub timeout: f64,
    /// Quasi-optimal by §5.2's criteria (eq. 13, k_qo_length 1.05 / 1.15).
    pub qo: f64,
    /// Acceptable (eq. 12).
    pub acceptable: f64,
}

impl Rates {
    /// The rates of `paths`, each judged with the criteria of its start in `ws`.
    pub fn of(ws: &Workspace, agent: &Agent, paths: &[(Point, PathResult)]) -> Rates {
        let n = paths.len();
        if n == 0 {
            return Rates::default();
        }
        let f = |pred: &dyn Fn(&Point, &PathResult) -> bool| {
            paths.iter().filter(|(s, r)| pred(s, r)).count() as f64 / n as f64
        };
        let c = &agent.constants;
        Rates {
            paths: n,
            goal: f(&|_, r| r.outcome == Outcome::Goal),
            collision: f(&|_, r| r.outcome == Outcome::Collision),
            timeout: f(&|_, r| r.outcome == Outcome::Timeout),
            qo: f(&|s, r| r.qo(&start_criteria(ws, *s, c))),
            acceptable: f(&|s, r| r.acceptable(&start_criteria(ws, *s, c))),
        }
    }

    /// Pools several rate sets, weighting by their paths.
    pub fn pool(all: &[Rates]) -> Rates {
        let n: usize = all.iter().map(|r| r.paths).sum();
        if n == 0 {
            return Rates::default();
        }
        let w = |g: &dyn Fn(&Rates) -> f64| {
            all.iter().map(|r| g(r) * r.paths as f64).sum::<f64>() / n as f64
        };
        Rates {
            paths: n,
            goal: w(&|r| r.goal),
            collision: w(&|r| r.collision),
            timeout: w(&|r| r.timeout),
            qo: w(&|r| r.qo),
            acceptable: w(&|r| r.acceptable),
        }
    }

    /// `| paths | goal | qo | acceptable | collision | timeout |` cells.
    pub fn md_cells(&self) -> String {
        format!(
            "{} | {:.0} % | {:.0} % | {:.0} % | {:.0} % | {:.0} % |",
            self.paths,
            100.0 * self.goal,
            100.0 * self.qo,
            100.0 * self.acceptable,
            100.0 * self.collision,
            100.0 * self.timeout
        )
    }
}

/// The Markdown header matching [`Rates::md_cells`].
pub const RATES_HEADER: &str = "paths | goal | qo | acceptable | collision | timeout |";

/// Deterministic paths of `agent` from the sample grid of `ws`, and their rates.
pub fn grid_rates(agent: &Agent, ws: &Workspace, p: &Params) -> Rates {
    let m = &p.settings.map;
    let starts = grid_points(
        ws,
        m.sample_step,
        m.min_start_clearance,
        m.min_goal_distance,
    );
    let max = agent.constants.strategy.max_path_steps;
    let paths: Vec<(Point, PathResult)> = starts
        .iter()
        .map(|s| {
            let mut r = run_path(agent, ws, *s, max);
            r.points.clear();
            (*s, r)
        })
        .collect();
    Rates::of(ws, agent, &paths)
}

/// A two-panel behaviour figure: A, paths from `starts`; B, the situation-action map.
pub fn behaviour_panels(
    label: &str,
    agent: &Agent,
    ws: &Workspace,
    starts: &[Point],
    p: &Params,
) -> (Panel, Panel, Vec<PathResult>) {
    let mut a = Panel::workspace(
        format!("{label} A: paths from the training starts"),
        ws.room,
        &ws.obstacles,
        ws.goal,
    );
    let paths = draw_paths(&mut a, agent, ws, starts);
    let qo = starts
        .iter()
        .zip(&paths)
        .filter(|(s, r)| r.qo(&start_criteria(ws, **s, &agent.constants)))
        .count();
    a.note(format!("qo-paths from {qo} of {} starts", starts.len()));
    let mut b = Panel::workspace(
        format!("{label} B: situation-action map"),
        ws.room,
        &ws.obstacles,
        ws.goal,
    );
    draw_map(&mut b, agent, ws, p);
    b.note("arrow: the step taken there (red: it collides)");
    (a, b, paths)
}

/// The standard legend of path colours.
pub fn path_legend(f: &mut Figure) {
    f.legend(colour::GOAL, "reaches the goal")
        .legend(colour::COLLISION, "collides")
        .legend(colour::TIMEOUT, "500 steps");
}

/// One run of Fig. 6: the first path-finder, trained incrementally on the unobstructed starts.
fn first_pathfinder(p: &Params, rng: &mut crate::rng::Rng) -> (Agent, IncrementalStats) {
    train_incremental(
        &p.workspace,
        p.constants.strategy.version,
        p.constants,
        IncrementalOptions {
            principle: Principle::ExtensionHomogeneity,
            first_phase_only: true,
        },
        rng,
        &mut Quiet,
    )
}

/// Fig. 6: the first path-finder (two layers, §5.2.1) after learning qo-paths from the
/// unobstructed training starts; its cost in steps (the paper's: 515).
pub fn fig6(p: &Params, tick: Ticker<'_>) -> Report {
    let runs = par_runs_sharded(p, 600, p.runs, tick, |_, rng| first_pathfinder(p, rng));
    let ws = &p.workspace;
    let costs: Vec<f64> = runs.iter().map(|(_, s)| s.phase1_steps as f64).collect();
    let qo: Vec<f64> = runs
        .iter()
        .map(|(_, s)| s.starts.iter().filter(|x| x.qo).count() as f64)
        .collect();
    let n_unob = ws
        .training_starts
        .iter()
        .filter(|s| !ws.obstructed(**s, p.constants.criteria.k_qo_clear))
        .count();
    let median = super::stats::median(&costs);
    let (q1, q3) = (
        super::stats::quantile(&costs, 0.25),
        super::stats::quantile(&costs, 0.75),
    );
    let within_2x = costs
        .iter()
        .filter(|c| **c <= 2.0 * PAPER_FIG6_STEPS)
        .count() as f64
        / costs.len() as f64;
    let (agent, stats0) = &runs[0];
    let starts: Vec<Point> = stats0
        .starts
        .iter()
        .map(|s| Point::new(s.start[0], s.start[1]))
        .collect();
    let (a, b, _) = behaviour_panels("Fig. 6", agent, ws, &starts, p);
    let mut f = Figure::new(format!(
        "Fig. 6: the first path-finder (run 0, seed {}, {} steps; paper: 515)",
        p.seed, stats0.phase1_steps
    ));
    f.panels = vec![a, b];
    path_legend(&mut f);
    let mean_cost = mean(&costs);
    let mut md = format!(
        "The first path-finder (no hidden layer, version {}, k_σ = {}) trained incrementally \
         on the {n_unob} unobstructed training starts until it produces a qo-path (k_qo_length \
         {}) from each, {} runs. The paper reports one run; ours are a distribution, so \
         the median and quartiles say more than the mean.\n\n\
         | | paper (one run) | ours: mean | median | quartiles (25 %, 75 %) | runs within 2× of 515 | ratio (median) |\n|---|---|---|---|---|---|---|\n\
         | steps | 515 | {} | {} | {} – {} | {:.0} % | {} |\n\
         | unobstructed starts with a qo-path | all | {:.1} of {n_unob} | | | | |\n\n",
        p.constants.strategy.version,
        p.constants.incremental.k_sigma,
        p.constants.incremental.k_qo_length_unobstructed,
        p.runs,
        fmt_num(mean_cost, 0),
        fmt_num(median, 0),
        fmt_num(q1, 0),
        fmt_num(q3, 0),
        100.0 * within_2x,
        ratio(median, Some(PAPER_FIG6_STEPS)),
        mean(&qo)
    );
    let _ = writeln!(md, "![Fig. 6]({{dir}}/fig6.svg)");
    let mut csv = String::from("run,paper_steps,steps,ratio,qo_starts,unobstructed_starts\n");
    for (i, (c, q)) in costs.iter().zip(&qo).enumerate() {
        let _ = writeln!(
            csv,
            "{i},{PAPER_FIG6_STEPS},{c},{},{q},{n_unob}",
            ratio(*c, Some(PAPER_FIG6_STEPS))
        );
    }
    Report {
        name: "fig6".into(),
        json: serde_json::json!({
            "runs": p.runs, "paper_steps": PAPER_FIG6_STEPS, "mean_steps": mean_cost,
            "median_steps": median, "quartile_steps": [q1, q3], "within_2x_share": within_2x, "steps": costs, "qo_starts": qo, "unobstructed_starts": n_unob,
        }),
        markdown: md,
        files: vec![
            OutFile {
                name: "fig6.svg".into(),
                contents: f.render(),
            },
            OutFile {
                name: "fig6.csv".into(),
                contents: csv,
            },
        ],
    }
}

/// Fig. 9: the final path-finder — the shipped model (`model`), or `p.runs` fresh §5.2
/// trainings when `model` is None — from every training start, and its map.
pub fn fig9(p: &Params, model: Option<&Model>, tick: Ticker<'_>) -> Report {
    let ws = &p.workspace;
    let (agent, costs, qos, source) = match model {
        Some(m) => {
            tick(1);
            let cost = m
                .training
                .incremental
                .as_ref()
                .map_or(f64::NAN, |s| s.total_steps as f64);
            (
                m.to_agent(),
                vec![cost],
                vec![],
                format!("the shipped model (seed {})", m.seed),
            )
        }
        None => {
            let runs = par_runs_sharded(p, 900, p.runs, tick, |_, rng| {
                train_incremental(
                    ws,
                    p.constants.strategy.version,
                    p.constants,
                    IncrementalOptions {
                        principle: Principle::ExtensionHomogeneity,
                        first_phase_only: false,
                    },
                    rng,
                    &mut Quiet,
                )
            });
            let costs = runs.iter().map(|(_, s)| s.total_steps as f64).collect();
            let qos = runs.iter().map(|(_, s)| s.qo_starts as f64).collect();
            (
                runs[0].0.clone(),
                costs,
                qos,
                format!("{} fresh trainings (figure: run 0)", p.runs),
            )
        }
    };
    let starts = ws.training_starts.clone();
    let (a, b, paths) = behaviour_panels("Fig. 9", &agent, ws, &starts, p);
    let rates = grid_rates(&agent, ws, p);
    let mut f = Figure::new("Fig. 9: the final path-finder (EH)");
    f.panels = vec![a, b];
    path_legend(&mut f);
    let mut csv = String::from(
        "start_x,start_y,obstructed,outcome,steps,length,length_ratio,min_clearance,qo\n",
    );
    let mut rows = String::new();
    let mut per_start = Vec::new();
    for (s, r) in starts.iter().zip(&paths) {
        let ob = ws.obstructed(*s, agent.constants.criteria.k_qo_clear);
        let qo = r.qo(&start_criteria(ws, *s, &agent.constants));
        let _ = writeln!(
            csv,
            "{},{},{ob},{:?},{},{:.4},{:.4},{:.4},{qo}",
            s.x,
            s.y,
            r.outcome,
            r.steps,
            r.length,
            r.length / r.start_distance,
            r.min_clearance
        );
        let _ = writeln!(
            rows,
            "| ({}, {}) | {} | {:?} | {:.3} | {:.3} | {} |",
            s.x,
            s.y,
            if ob { "obstructed" } else { "clear" },
            r.outcome,
            r.length / r.start_distance,
            r.min_clearance,
            if qo { "yes" } else { "no" }
        );
        per_start.push(serde_json::json!({"start": [s.x, s.y], "obstructed": ob, "outcome": r.outcome,
            "length_ratio": r.length / r.start_distance, "min_clearance": r.min_clearance, "qo": qo}));
    }
    let qo_n = per_start.iter().filter(|v| v["qo"] == true).count();
    let mean_cost = mean(&costs);
    let md = format!(
        "The final path-finder (hidden layer, EH principle), {source}.\n\n\
         | | paper | ours | ratio |\n|---|---|---|---|\n\
         | steps to train | 77,315 | {} | {} |\n\
         | training starts with a qo-path | \"almost all\" | {qo_n} of {} | |\n\n\
         Per training start (deterministic path, no learning):\n\n\
         | start | kind | outcome | length / d | min clearance | qo |\n|---|---|---|---|---|---|\n{rows}\n\
         From a grid of starts every {} units:\n\n| {RATES_HEADER}\n|---|---|---|---|---|---|\n| {}\n\n\
         ![Fig. 9]({{dir}}/fig9.svg)\n",
        fmt_num(mean_cost, 0),
        ratio(mean_cost, Some(PAPER_FIG9_STEPS)),
        starts.len(),
        p.settings.map.sample_step,
        rates.md_cells()
    );
    Report {
        name: "fig9".into(),
        json: serde_json::json!({"source": source, "paper_steps": PAPER_FIG9_STEPS, "steps": costs,
            "mean_steps": mean_cost, "qo_starts_per_run": qos, "starts": per_start, "grid": rates}),
        markdown: md,
        files: vec![
            OutFile {
                name: "fig9.svg".into(),
                contents: f.render(),
            },
            OutFile {
                name: "fig9.csv".into(),
                contents: csv,
            },
        ],
    }
}

/// A static obstacle from `[x, y, r]`.
pub fn circle(o: &[f64; 3]) -> Circle {
    Circle::new(o[0], o[1], o[2])
}
