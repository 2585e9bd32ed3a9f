//! §5.2.2: the hidden layer under the extension-and-homogeneity (EH) and the modular-and-
//! functionality (MF) principles. Table 5 (steps to qo-paths from a symmetric pair of
//! obstructed starts) and Fig. 8 (the behaviour of one path-finder of each).
//!
//! A run trains the first path-finder on the workspace's unobstructed starts, then adds the
//! hidden layer and learns the pair incrementally (§5.2). EH and MF runs with the same index
//! share their seed, hence their first phase: the comparison is paired.

use super::maps::{behaviour_panels, path_legend};
use super::stats::{mean, std_dev};
use super::{OutFile, Params, Report, Ticker, fmt_num, ratio};
use crate::figures::svg::Figure;
use crate::pathfinder::agent::Agent;
use crate::pathfinder::network::Principle;
use crate::training::trainer::{IncrementalOptions, IncrementalStats, Quiet, train_incremental};
use crate::world::geometry::Point;
use crate::world::workspace::Workspace;
use serde::Serialize;
use std::fmt::Write;

/// Table 5 of the paper: mean steps, EH and MF.
pub const PAPER_TABLE5: [(&str, f64); 2] = [("EH", 3487.0), ("MF", 3307.0)];

/// One run of one principle.
#[derive(Clone, Debug, Serialize)]
pub struct PrincipleRun {
    pub phase1_steps: u64,
    /// Steps of the hidden-layer phase (what Table 5 counts).
    pub phase2_steps: u64,
    /// Starts of the pair with a qo-path at the end.
    pub pair_qo: usize,
    /// All training starts (unobstructed ones and the pair) with a qo-path at the end.
    pub qo_starts: usize,
    pub starts: usize,
    pub budget_exhausted: bool,
}

/// Both principles over `runs` runs; the path-finders of run 0 are kept for Fig. 8.
#[derive(Clone, Debug)]
pub struct Principles {
    pub runs: usize,
    pub pair: [Point; 2],
    pub workspace: Workspace,
    pub eh: Vec<PrincipleRun>,
    pub mf: Vec<PrincipleRun>,
    pub eh_agent: Agent,
    pub mf_agent: Agent,
}

/// The workspace of the experiment: the unobstructed training starts plus the pair.
pub fn pair_workspace(p: &Params) -> (Workspace, [Point; 2]) {
    let mut ws = p.workspace.clone();
    let k = p.constants.criteria.k_qo_clear;
    let pair = p.settings.table5.pair.map(|s| Point::new(s[0], s[1]));
    let mut starts: Vec<Point> = ws
        .training_starts
        .iter()
        .copied()
        .filter(|s| !ws.obstructed(*s, k))
        .collect();
    starts.extend(pair);
    ws.training_starts = starts;
    (ws, pair)
}

fn summarise(stats: &IncrementalStats, pair: &[Point; 2]) -> PrincipleRun {
    let pair_qo = stats
        .starts
        .iter()
        .filter(|s| s.qo && pair.iter().any(|q| q.x == s.start[0] && q.y == s.start[1]))
        .count();
    PrincipleRun {
        phase1_steps: stats.phase1_steps,
        phase2_steps: stats.total_steps - stats.phase1_steps,
        pair_qo,
        qo_starts: stats.qo_starts,
        starts: stats.starts.len(),
        budget_exhausted: stats.budget_exhausted,
    }
}

/// Runs both principles `p.runs` times (ticks twice per run).
pub fn run(p: &Params, tick: Ticker<'_>) -> Principles {
    let (ws, pair) = pair_workspace(p);
    let jobs: Vec<(Principle, usize)> = [
        Principle::ExtensionHomogeneity,
        Principle::ModularFunctionality,
    ]
    .into_iter()
    .flat_map(|pr| (0..p.runs).map(move |i| (pr, i)))
    .collect();
    // Job j of batch `principles` (shardable: docs/scale-out.md).
    let out: Vec<(Agent, IncrementalStats)> =
        super::shard::run_jobs(&p.jobs, "principles", jobs.len(), &|_| 0.0, &|j| {
            let (principle, i) = &jobs[j];
            let mut rng = p.rng(500, *i);
            let r = train_incremental(
                &ws,
                p.constants.strategy.version,
                p.constants,
                IncrementalOptions {
                    principle: *principle,
                    first_phase_only: false,
                },
                &mut rng,
                &mut Quiet,
            );
            tick(1);
            r
        });
    let (eh, mf) = out.split_at(p.runs);
    Principles {
        runs: p.runs,
        pair,
        eh: eh.iter().map(|(_, s)| summarise(s, &pair)).collect(),
        mf: mf.iter().map(|(_, s)| summarise(s, &pair)).collect(),
        eh_agent: eh[0].0.clone(),
        mf_agent: mf[0].0.clone(),
        workspace: ws,
    }
}

fn steps(v: &[PrincipleRun]) -> Vec<f64> {
    v.iter().map(|r| r.phase2_steps as f64).collect()
}

/// Table 5 as a report.
pub fn table5_report(x: &Principles) -> Report {
    let mut csv =
        String::from("principle,runs,paper_mean_steps,mean_steps,ratio,std_steps,pair_qo_rate\n");
    let mut md = format!(
        "Steps of the hidden-layer phase until the path-finder produces qo-paths from the \
         symmetric pair of obstructed starts ({}, {}) and ({}, {}) (and still from the \
         unobstructed starts learnt before), {} runs per principle; EH and MF run i share the \
         seed and so the first phase.\n\n\
         | principle | paper | ours (mean) | ratio | std | pair starts with a qo-path at the end | runs out of budget |\n\
         |---|---|---|---|---|---|---|\n",
        x.pair[0].x, x.pair[0].y, x.pair[1].x, x.pair[1].y, x.runs
    );
    let mut json = Vec::new();
    for ((name, paper), runs) in PAPER_TABLE5.iter().zip([&x.eh, &x.mf]) {
        let s = steps(runs);
        let m = mean(&s);
        let qo = runs.iter().map(|r| r.pair_qo).sum::<usize>() as f64 / (2 * runs.len()) as f64;
        let out = runs.iter().filter(|r| r.budget_exhausted).count();
        let _ = writeln!(
            md,
            "| {name} | {paper} | {} | {} | {} | {:.0} % | {out} |",
            fmt_num(m, 0),
            ratio(m, Some(*paper)),
            fmt_num(std_dev(&s), 0),
            100.0 * qo
        );
        let _ = writeln!(
            csv,
            "{name},{},{paper},{m:.1},{},{:.1},{qo:.3}",
            runs.len(),
            ratio(m, Some(*paper)),
            std_dev(&s)
        );
        json.push(serde_json::json!({"principle": name, "runs": runs.len(), "paper_mean_steps": paper,
            "mean_steps": m, "std_steps": std_dev(&s), "pair_qo_rate": qo, "budget_exhausted": out, "per_run": runs}));
    }
    let wins =
        x.eh.iter()
            .zip(&x.mf)
            .filter(|(e, m)| m.phase2_steps < e.phase2_steps)
            .count();
    let _ = writeln!(
        md,
        "\nMF needed fewer steps than EH in {wins} of {} paired runs (the paper: MF slightly better on average).",
        x.runs
    );
    Report {
        name: "table5".into(),
        json: serde_json::json!({"pair": [[x.pair[0].x, x.pair[0].y], [x.pair[1].x, x.pair[1].y]], "principles": json, "mf_wins": wins}),
        markdown: md,
        files: vec![OutFile {
            name: "table5.csv".into(),
            contents: csv,
        }],
    }
}

/// Fig. 8: run 0's EH and MF path-finders: paths from the training starts and their maps.
pub fn fig8_report(x: &Principles, p: &Params) -> Report {
    let ws = &x.workspace;
    let starts = ws.training_starts.clone();
    let (a_eh, b_eh, paths_eh) = behaviour_panels("EH", &x.eh_agent, ws, &starts, p);
    let (a_mf, b_mf, paths_mf) = behaviour_panels("MF", &x.mf_agent, ws, &starts, p);
    let mut f = Figure::new(
        "Fig. 8: path-finders with a hidden layer, EH (left pair) and MF (right pair), run 0",
    );
    f.panels = vec![a_eh, b_eh, a_mf, b_mf];
    path_legend(&mut f);
    let crit = |s: &Point| crate::training::trainer::start_criteria(ws, *s, &x.eh_agent.constants);
    let qo_eh = starts
        .iter()
        .zip(&paths_eh)
        .filter(|(s, r)| r.qo(&crit(s)))
        .count();
    let qo_mf = starts
        .iter()
        .zip(&paths_mf)
        .filter(|(s, r)| r.qo(&crit(s)))
        .count();
    let goal_eh = super::maps::grid_rates(&x.eh_agent, ws, p);
    let goal_mf = super::maps::grid_rates(&x.mf_agent, ws, p);
    let md = format!(
        "Run 0 of Table 5's experiment: qo-paths from {qo_eh} (EH) and {qo_mf} (MF) of the {} \
         training starts. On a grid of starts every {} units:\n\n\
         | principle | {} \n|---|---|---|---|---|---|---|\n| EH | {}\n| MF | {}\n\n\
         The paper's finding is that EH re-tunes the situation-action rules of the first \
         path-finder correctly while MF does not; compare the maps.\n\n![Fig. 8]({{dir}}/fig8.svg)\n",
        starts.len(),
        p.settings.map.sample_step,
        super::maps::RATES_HEADER,
        goal_eh.md_cells(),
        goal_mf.md_cells()
    );
    Report {
        name: "fig8".into(),
        json: serde_json::json!({"training_qo": {"EH": qo_eh, "MF": qo_mf}, "grid": {"EH": goal_eh, "MF": goal_mf}, "starts": starts.len()}),
        markdown: md,
        files: vec![OutFile {
            name: "fig8.svg".into(),
            contents: f.render(),
        }],
    }
}
