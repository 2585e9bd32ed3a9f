//! §5.1: the 25 versions of the AS rule learning a stable qo-path from (3, 3). Table 3 (mean
//! steps), Table 4 (mean reinitialisations), Appendix B's Table 6 (standard deviations) and
//! Table 7 (significance degrees, eq. 41), and the effect of `limit_of_iterations` (D11).

use super::stats::{mean, median, significance, std_dev};
use super::{OutFile, Params, Report, Ticker, fmt_num, ratio};
use crate::pathfinder::constants::Constants;
use crate::pathfinder::version::{Baseline, Eligibility, Version};
use crate::training::trainer::train_single_start;
use crate::world::geometry::Point;
use serde::{Deserialize, Serialize};
use std::fmt::Write;

/// Table 3 of the paper: mean steps, [baseline − 1][eligibility − 1].
pub const PAPER_TABLE3: [[f64; 5]; 5] = [
    [34939.0, 46122.0, 15559.0, 14527.0, 10457.0],
    [59599.0, 66791.0, 48753.0, 24810.0, 32332.0],
    [31870.0, 52202.0, 28379.0, 17494.0, 27645.0],
    [25997.0, 27999.0, 12675.0, 13839.0, 8473.0],
    [21362.0, 22840.0, 16301.0, 11789.0, 17907.0],
];

/// The paper's nine "most promising" versions (baselines 1, 4, 5 × eligibilities 3, 4, 5)
/// in the rank order of Table 7: v45, v15, v54, v43, v44, v14, v13, v53, v55.
pub const PAPER_RANKING: [(u8, u8); 9] = [
    (4, 5),
    (1, 5),
    (5, 4),
    (4, 3),
    (4, 4),
    (1, 4),
    (1, 3),
    (5, 3),
    (5, 5),
];

/// Table 4: mean reinitialisations of the nine versions, (baseline, eligibility, value).
pub const PAPER_TABLE4: [(u8, u8, f64); 9] = [
    (1, 3, 1.5),
    (1, 4, 1.4),
    (1, 5, 1.1),
    (4, 3, 1.4),
    (4, 4, 1.4),
    (4, 5, 0.9),
    (5, 3, 1.6),
    (5, 4, 1.3),
    (5, 5, 1.5),
];

/// Table 6: standard deviations of the steps of the nine versions.
pub const PAPER_TABLE6: [(u8, u8, f64); 9] = [
    (1, 3, 15654.0),
    (1, 4, 11477.0),
    (1, 5, 5249.0),
    (4, 3, 9541.0),
    (4, 4, 9814.0),
    (4, 5, 8655.0),
    (5, 3, 9145.0),
    (5, 4, 9318.0),
    (5, 5, 10948.0),
];

/// Table 7, row by row in [`PAPER_RANKING`] order: the paper's significance degrees (%) of
/// "μ_row < μ_col" for col > row.
pub const PAPER_TABLE7: [[f64; 9]; 9] = [
    [0.0, 80.23, 87.08, 92.07, 96.25, 96.64, 95.73, 99.65, 99.84],
    [0.0, 0.0, 70.54, 81.06, 90.66, 91.92, 90.99, 99.20, 99.62],
    [0.0, 0.0, 0.0, 61.03, 74.54, 78.81, 81.59, 93.32, 96.78],
    [0.0, 0.0, 0.0, 0.0, 64.43, 70.54, 75.49, 88.49, 94.18],
    [0.0, 0.0, 0.0, 0.0, 0.0, 57.53, 65.54, 78.81, 88.49],
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 59.10, 69.85, 82.12],
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 56.75, 70.19],
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 68.79],
    [0.0; 9],
];

/// The §5.1 start.
pub fn paper_start() -> Point {
    Point::new(3.0, 3.0)
}

/// One version's runs.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Cell {
    pub baseline: u8,
    pub eligibility: u8,
    pub runs: usize,
    /// Mean over all runs of the steps to a stable qo-path (a failed run counts the steps it
    /// spent before its budget ran out).
    pub mean_steps: f64,
    /// Standard deviation with divisor n (Appendix B, eq. 41).
    pub std_steps: f64,
    /// The median: the step counts are heavy-tailed, so it is steadier than the mean.
    pub median_steps: f64,
    pub mean_reinits: f64,
    /// Runs that exhausted `strategy.max_run_steps` without a stable qo-path.
    pub failures: usize,
    pub mean_paths: f64,
    pub mean_failed_stochastic_phases: f64,
    pub paper_mean_steps: f64,
    pub steps: Vec<u64>,
    pub reinits: Vec<u32>,
}

impl Cell {
    pub fn version(&self) -> Version {
        Version {
            baseline: Baseline::from_number(self.baseline).unwrap_or(Baseline::Null),
            eligibility: Eligibility::from_number(self.eligibility).unwrap_or(Eligibility::Hebbian),
        }
    }
}

/// The results of a grid of versions.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Grid {
    pub start: [f64; 2],
    pub limit_of_iterations: usize,
    pub max_run_steps: u64,
    pub seed: u64,
    pub cells: Vec<Cell>,
}

impl Grid {
    pub fn cell(&self, b: u8, e: u8) -> Option<&Cell> {
        self.cells
            .iter()
            .find(|c| c.baseline == b && c.eligibility == e)
    }
}

/// The seed stream of a version: the same for every `--runs` and every `limit_of_iterations`,
/// so that run i of a version is the same run in table3 and in the limit sweep (common
/// random numbers).
fn stream(v: Version) -> u64 {
    u64::from(v.baseline.number()) * 10 + u64::from(v.eligibility.number())
}

/// Runs `p.runs` fresh path-finders of each of `versions` from `start` (§5.1), with the
/// constants `c`. Ticks once per run.
pub fn run_grid(p: &Params, versions: &[Version], c: Constants, tick: Ticker<'_>) -> Grid {
    let start = paper_start();
    let jobs: Vec<(Version, usize)> = versions
        .iter()
        .flat_map(|v| (0..p.runs).map(move |i| (*v, i)))
        .collect();
    let ws = &p.workspace;
    // Longest expected first (the paper's mean steps of the version: a fixed prior, so the
    // order, like the results, depends on nothing but the jobs), one job at a time per
    // thread: both cores stay busy to the end. Job j is shard j mod N's (`--shard`).
    let expected = |j: usize| {
        let v = jobs[j].0;
        PAPER_TABLE3[usize::from(v.baseline.number()) - 1][usize::from(v.eligibility.number()) - 1]
    };
    let batch = format!("grid-limit{}", c.strategy.limit_of_iterations);
    let results = super::shard::run_jobs(&p.jobs, &batch, jobs.len(), &expected, &|j| {
        let (v, i) = jobs[j];
        let mut rng = p.rng(stream(v), i);
        let (_, s) = train_single_start(ws, start, v, c, &mut rng);
        tick(1);
        s
    });
    let cells = versions
        .iter()
        .enumerate()
        .map(|(k, v)| {
            let runs = &results[k * p.runs..(k + 1) * p.runs];
            let steps: Vec<u64> = runs.iter().map(|r| r.steps).collect();
            let reinits: Vec<u32> = runs.iter().map(|r| r.reinitialisations).collect();
            let sf: Vec<f64> = steps.iter().map(|s| *s as f64).collect();
            let rf: Vec<f64> = reinits.iter().map(|r| f64::from(*r)).collect();
            let pf: Vec<f64> = runs.iter().map(|r| r.paths as f64).collect();
            let ff: Vec<f64> = runs
                .iter()
                .map(|r| f64::from(r.failed_stochastic_phases))
                .collect();
            let (b, e) = (v.baseline.number(), v.eligibility.number());
            Cell {
                baseline: b,
                eligibility: e,
                runs: p.runs,
                mean_steps: mean(&sf),
                std_steps: std_dev(&sf),
                median_steps: median(&sf),
                mean_reinits: mean(&rf),
                failures: runs.iter().filter(|r| !r.success).count(),
                mean_paths: mean(&pf),
                mean_failed_stochastic_phases: mean(&ff),
                paper_mean_steps: PAPER_TABLE3[usize::from(b) - 1][usize::from(e) - 1],
                steps,
                reinits,
            }
        })
        .collect();
    Grid {
        start: [start.x, start.y],
        limit_of_iterations: c.strategy.limit_of_iterations,
        max_run_steps: c.strategy.max_run_steps,
        seed: p.seed,
        cells,
    }
}

/// The constants of a §5.1 run: the experiment's step budget (settings `table3`).
pub fn table3_constants(p: &Params) -> Constants {
    let mut c = p.constants;
    c.strategy.max_run_steps = p.settings.table3.max_run_steps;
    c
}

/// All 25 versions.
pub fn run_table3(p: &Params, tick: Ticker<'_>) -> Grid {
    let versions: Vec<Version> = Version::all().collect();
    run_grid(p, &versions, table3_constants(p), tick)
}

fn paper9() -> Vec<Version> {
    PAPER_RANKING
        .iter()
        .filter_map(|(b, e)| format!("{b},{e}").parse().ok())
        .collect()
}

/// The orderings of §5.1 that Table 3 supports, checked on a grid.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Findings {
    /// Mean of the discrepancy-based columns (3–5) over the mean of the intensity-based (1–2).
    #[serde(deserialize_with = "super::stats::nan_if_null")]
    pub discrepancy_over_intensity: f64,
    /// The same with every cell's median instead of its mean.
    #[serde(deserialize_with = "super::stats::nan_if_null")]
    pub discrepancy_over_intensity_median: f64,
    /// Rows where Hebbian (1) beats its trace (2).
    pub hebbian_beats_trace_rows: usize,
    /// Mean of rows 2–3 (short/long-term) over the mean of rows 4 (predicted).
    #[serde(deserialize_with = "super::stats::nan_if_null")]
    pub short_long_over_predicted: f64,
    /// The same with every cell's median instead of its mean.
    #[serde(deserialize_with = "super::stats::nan_if_null")]
    pub short_long_over_predicted_median: f64,
    /// The row whose mean is lowest (the paper: 4, predicted comparison).
    pub best_baseline: u8,
    /// The cell whose mean is lowest (the paper: 4,5).
    pub best_version: String,
    pub total_failures: usize,
}

/// The §5.1 orderings.
pub fn findings(g: &Grid) -> Findings {
    let m = |pred: &dyn Fn(&Cell) -> bool| {
        let v: Vec<f64> = g
            .cells
            .iter()
            .filter(|c| pred(c))
            .map(|c| c.mean_steps)
            .collect();
        mean(&v)
    };
    let md = |pred: &dyn Fn(&Cell) -> bool| {
        let v: Vec<f64> = g
            .cells
            .iter()
            .filter(|c| pred(c))
            .map(|c| c.median_steps)
            .collect();
        mean(&v)
    };
    let disc = m(&|c| c.eligibility >= 3);
    let int = m(&|c| c.eligibility <= 2);
    let hebb = (1..=5u8)
        .filter(|b| match (g.cell(*b, 1), g.cell(*b, 2)) {
            (Some(h), Some(t)) => h.mean_steps < t.mean_steps,
            _ => false,
        })
        .count();
    let sl = m(&|c| c.baseline == 2 || c.baseline == 3);
    let pr = m(&|c| c.baseline == 4);
    let best_baseline = (1..=5u8)
        .min_by(|a, b| {
            m(&|c| c.baseline == *a)
                .partial_cmp(&m(&|c| c.baseline == *b))
                .unwrap_or(std::cmp::Ordering::Equal)
        })
        .unwrap_or(1);
    let best = g
        .cells
        .iter()
        .min_by(|a, b| {
            a.mean_steps
                .partial_cmp(&b.mean_steps)
                .unwrap_or(std::cmp::Ordering::Equal)
        })
        .map(|c| format!("{},{}", c.baseline, c.eligibility))
        .unwrap_or_default();
    Findings {
        discrepancy_over_intensity: disc / int,
        discrepancy_over_intensity_median: md(&|c| c.eligibility >= 3)
            / md(&|c| c.eligibility <= 2),
        hebbian_beats_trace_rows: hebb,
        short_long_over_predicted: sl / pr,
        short_long_over_predicted_median: md(&|c| c.baseline == 2 || c.baseline == 3)
            / md(&|c| c.baseline == 4),
        best_baseline,
        best_version: best,
        total_failures: g.cells.iter().map(|c| c.failures).sum(),
    }
}

fn cells_json(g: &Grid) -> serde_json::Value {
    let cells: Vec<serde_json::Value> = g
        .cells
        .iter()
        .map(|c| {
            serde_json::json!({
                "baseline": c.baseline,
                "eligibility": c.eligibility,
                "runs": c.runs,
                "mean_steps": c.mean_steps,
                "std_steps": c.std_steps,
                "mean_reinits": c.mean_reinits,
                "failures": c.failures,
                "median_steps": c.median_steps,
                "paper_mean_steps": c.paper_mean_steps,
                "mean_paths": c.mean_paths,
                "steps": c.steps,
                "reinits": c.reinits,
            })
        })
        .collect();
    serde_json::Value::Array(cells)
}

/// A 5 × 5 Markdown table with "ours / paper (ratio)" in each cell.
fn grid_markdown(
    g: &Grid,
    value: &dyn Fn(&Cell) -> f64,
    paper: &dyn Fn(u8, u8) -> Option<f64>,
    digits: usize,
) -> String {
    let mut s = String::from(
        "| baseline \\ eligibility | 1 | 2 | 3 | 4 | 5 |\n|---|---|---|---|---|---|\n",
    );
    for b in 1..=5u8 {
        let _ = write!(s, "| **{b}** |");
        for e in 1..=5u8 {
            match g.cell(b, e) {
                Some(c) => {
                    let v = value(c);
                    let pv = paper(b, e);
                    let pt = pv.map_or("–".to_string(), |x| fmt_num(x, digits));
                    let _ = write!(s, " {} / {} ({}) |", fmt_num(v, digits), pt, ratio(v, pv));
                }
                None => s.push_str(" |"),
            }
        }
        s.push('\n');
    }
    s
}

fn paper4(b: u8, e: u8) -> Option<f64> {
    PAPER_TABLE4
        .iter()
        .find(|(pb, pe, _)| *pb == b && *pe == e)
        .map(|t| t.2)
}

fn paper6(b: u8, e: u8) -> Option<f64> {
    PAPER_TABLE6
        .iter()
        .find(|(pb, pe, _)| *pb == b && *pe == e)
        .map(|t| t.2)
}

/// Table 3 as a report.
pub fn table3_report(g: &Grid) -> Report {
    let f = findings(g);
    let mut csv = String::from(
        "baseline,eligibility,runs,paper_mean_steps,mean_steps,ratio,std_steps,median_steps,mean_reinits,failures\n",
    );
    for c in &g.cells {
        let _ = writeln!(
            csv,
            "{},{},{},{},{:.1},{:.3},{:.1},{:.1},{:.2},{}",
            c.baseline,
            c.eligibility,
            c.runs,
            c.paper_mean_steps,
            c.mean_steps,
            c.mean_steps / c.paper_mean_steps,
            c.std_steps,
            c.median_steps,
            c.mean_reinits,
            c.failures
        );
    }
    let runs = g.cells.first().map_or(0, |c| c.runs);
    let mut md = format!(
        "Mean steps to a stable qo-path from ({}, {}), {runs} runs per version, \
         limit_of_iterations = {}, seed {}. Each cell: **ours / paper (ours ÷ paper)**.\n\n",
        g.start[0], g.start[1], g.limit_of_iterations, g.seed
    );
    md.push_str(&grid_markdown(
        g,
        &|c| c.mean_steps,
        &|b, e| Some(PAPER_TABLE3[usize::from(b) - 1][usize::from(e) - 1]),
        0,
    ));
    md.push_str(
        "\nThe step counts are heavy-tailed (a few runs need many reinitialisations), so here \
         are our **medians** beside the paper's means:\n\n",
    );
    md.push_str(&grid_markdown(
        g,
        &|c| c.median_steps,
        &|b, e| Some(PAPER_TABLE3[usize::from(b) - 1][usize::from(e) - 1]),
        0,
    ));
    let _ = write!(
        md,
        "\nFailures (runs that spent {} steps without a stable qo-path): {}.\n\n\
         The paper's orderings, measured on our grid:\n\n\
         - discrepancy-based eligibilities (3–5) vs intensity-based (1–2): mean steps ratio {:.2}, with medians {:.2} (paper: {:.2}; below 1 = discrepancy better)\n\
         - Hebbian (1) beats its trace (2) in {} of 5 rows (paper: 5 of 5)\n\
         - short/long-term baselines (rows 2–3) vs predicted (row 4): ratio {:.2}, with medians {:.2} (paper: {:.2}; above 1 = predicted better)\n\
         - best baseline row: {} (paper: 4); best version: {} (paper: 4,5)\n",
        g.max_run_steps,
        f.total_failures,
        f.discrepancy_over_intensity,
        f.discrepancy_over_intensity_median,
        paper_findings().discrepancy_over_intensity,
        f.hebbian_beats_trace_rows,
        f.short_long_over_predicted,
        f.short_long_over_predicted_median,
        paper_findings().short_long_over_predicted,
        f.best_baseline,
        f.best_version
    );
    let labels: Vec<String> = g
        .cells
        .iter()
        .map(|c| format!("{},{}", c.baseline, c.eligibility))
        .collect();
    let chart = crate::figures::svg::log_bar_chart(
        "Table 3: mean steps to a stable qo-path, by version B,E",
        "steps (log scale)",
        &labels,
        &[
            (
                "paper (mean)",
                "#999999",
                g.cells.iter().map(|c| c.paper_mean_steps).collect(),
            ),
            (
                "ours (mean)",
                crate::figures::svg::colour::GOAL,
                g.cells.iter().map(|c| c.mean_steps).collect(),
            ),
            (
                "ours (median)",
                crate::figures::svg::colour::TIMEOUT,
                g.cells.iter().map(|c| c.median_steps).collect(),
            ),
        ],
    );
    md.push_str("\n![Table 3]({dir}/table3.svg)\n");
    Report {
        name: "table3".into(),
        json: serde_json::json!({
            "cells": cells_json(g),
            "start": g.start,
            "limit_of_iterations": g.limit_of_iterations,
            "max_run_steps": g.max_run_steps,
            "seed": g.seed,
            "findings": f,
        }),
        markdown: md,
        files: vec![
            OutFile {
                name: "table3.csv".into(),
                contents: csv,
            },
            OutFile {
                name: "table3.svg".into(),
                contents: chart,
            },
        ],
    }
}

/// The paper's own Table 3 orderings (for comparison lines).
pub fn paper_findings() -> Findings {
    let cells = (1..=5u8)
        .flat_map(|b| {
            (1..=5u8).map(move |e| Cell {
                baseline: b,
                eligibility: e,
                runs: 20,
                mean_steps: PAPER_TABLE3[usize::from(b) - 1][usize::from(e) - 1],
                std_steps: f64::NAN,
                median_steps: PAPER_TABLE3[usize::from(b) - 1][usize::from(e) - 1],
                mean_reinits: f64::NAN,
                failures: 0,
                mean_paths: f64::NAN,
                mean_failed_stochastic_phases: f64::NAN,
                paper_mean_steps: PAPER_TABLE3[usize::from(b) - 1][usize::from(e) - 1],
                steps: vec![],
                reinits: vec![],
            })
        })
        .collect();
    findings(&Grid {
        start: [3.0, 3.0],
        limit_of_iterations: 0,
        max_run_steps: 0,
        seed: 0,
        cells,
    })
}

/// Table 4 as a report (all 25 cells; the paper gives nine).
pub fn table4_report(g: &Grid) -> Report {
    let mut csv = String::from("baseline,eligibility,runs,paper_mean_reinits,mean_reinits,ratio\n");
    let mut cells = Vec::new();
    for c in &g.cells {
        let p = paper4(c.baseline, c.eligibility);
        let _ = writeln!(
            csv,
            "{},{},{},{},{:.3},{}",
            c.baseline,
            c.eligibility,
            c.runs,
            p.map_or(String::new(), |x| x.to_string()),
            c.mean_reinits,
            ratio(c.mean_reinits, p)
        );
        cells.push(serde_json::json!({
            "baseline": c.baseline, "eligibility": c.eligibility, "runs": c.runs,
            "mean_reinits": c.mean_reinits, "paper_mean_reinits": p, "reinits": c.reinits,
        }));
    }
    let mut md = String::from(
        "Mean number of reinitialisations of both networks before a stable qo-path (Fig. 5's \
         outer loop). Each cell: **ours / paper (ratio)**; the paper reports only its nine most \
         promising versions.\n\n",
    );
    md.push_str(&grid_markdown(g, &|c| c.mean_reinits, &paper4, 2));
    Report {
        name: "table4".into(),
        json: serde_json::json!({ "cells": cells, "limit_of_iterations": g.limit_of_iterations, "seed": g.seed }),
        markdown: md,
        files: vec![OutFile {
            name: "table4.csv".into(),
            contents: csv,
        }],
    }
}

/// Tables 6 and 7 (Appendix B) as a report, over the paper's nine versions.
pub fn variance_report(g: &Grid) -> Report {
    let nine: Vec<&Cell> = PAPER_RANKING
        .iter()
        .filter_map(|(b, e)| g.cell(*b, *e))
        .collect();
    let (mut md, csv6) = table6(g);
    // Table 7 in the paper's rank order.
    let names: Vec<String> = nine
        .iter()
        .map(|c| format!("v{}{}", c.baseline, c.eligibility))
        .collect();
    let (sig, csv7) = significances(&nine, &names);
    md.push_str(&table7_markdown(&names, &sig));
    let mut ranked = nine.clone();
    ranked.sort_by(|a, b| {
        a.mean_steps
            .partial_cmp(&b.mean_steps)
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    let ours: Vec<String> = ranked
        .iter()
        .map(|c| format!("v{}{}", c.baseline, c.eligibility))
        .collect();
    let dev = eq41_on_the_papers_numbers();
    let _ = writeln!(
        md,
        "\nOur reading of eq. 41 (σ with divisor n, Φ exact) applied to the paper's own Tables 3 \
         and 6 (n = 20) reproduces its Table 7 to within {dev:.2} percentage points; the paper's \
         entries sit a little lower throughout, as from a printed normal table."
    );
    let _ = writeln!(
        md,
        "\nOur rank order of the nine: {} (paper: {}).",
        ours.join(", "),
        names.join(", ")
    );
    let t6: Vec<serde_json::Value> = nine
        .iter()
        .map(|c| serde_json::json!({"baseline": c.baseline, "eligibility": c.eligibility, "runs": c.runs,
            "mean_steps": c.mean_steps, "std_steps": c.std_steps, "paper_std_steps": paper6(c.baseline, c.eligibility)}))
        .collect();
    let mut t7 = Vec::new();
    for i in 0..nine.len() {
        for j in i + 1..nine.len() {
            t7.push(serde_json::json!({"sample1": names[i], "sample2": names[j],
                "significance": sig[i][j], "paper_significance": PAPER_TABLE7[i][j] / 100.0}));
        }
    }
    Report {
        name: "variance".into(),
        json: serde_json::json!({"table6": t6, "table7": t7, "ranking": ours, "paper_ranking": names}),
        markdown: md,
        files: vec![
            OutFile {
                name: "table6.csv".into(),
                contents: csv6,
            },
            OutFile {
                name: "table7.csv".into(),
                contents: csv7,
            },
        ],
    }
}

/// Table 6 (the steps' standard deviations) as Markdown and CSV.
fn table6(g: &Grid) -> (String, String) {
    let mut csv6 = String::from("baseline,eligibility,runs,paper_std_steps,std_steps,ratio\n");
    let mut md = String::from(
        "**Table 6**: standard deviation of the steps (divisor n, as eq. 41 needs). Each cell: \
         **ours / paper (ratio)**.\n\n| baseline \\ eligibility | 3 | 4 | 5 |\n|---|---|---|---|\n",
    );
    for b in [1u8, 4, 5] {
        let _ = write!(md, "| **{b}** |");
        for e in [3u8, 4, 5] {
            if let Some(c) = g.cell(b, e) {
                let p = paper6(b, e);
                let _ = write!(
                    md,
                    " {} / {} ({}) |",
                    fmt_num(c.std_steps, 0),
                    p.map_or("–".into(), |x| fmt_num(x, 0)),
                    ratio(c.std_steps, p)
                );
                let _ = writeln!(
                    csv6,
                    "{b},{e},{},{},{:.1},{}",
                    c.runs,
                    p.unwrap_or(f64::NAN),
                    c.std_steps,
                    ratio(c.std_steps, p)
                );
            }
        }
        md.push('\n');
    }
    (md, csv6)
}

/// Eq. 41's significance of "mean of row < mean of column" for each pair of `nine` (upper
/// triangle), and its CSV.
fn significances(nine: &[&Cell], names: &[String]) -> (Vec<Vec<f64>>, String) {
    let mut sig = vec![vec![f64::NAN; nine.len()]; nine.len()];
    let mut csv7 = String::from("sample1,sample2,paper_significance,significance,ratio\n");
    for (i, a) in nine.iter().enumerate() {
        for (j, b) in nine.iter().enumerate().skip(i + 1) {
            let s = significance(
                a.mean_steps,
                a.std_steps,
                a.runs,
                b.mean_steps,
                b.std_steps,
                b.runs,
            );
            sig[i][j] = s;
            let _ = writeln!(
                csv7,
                "{},{},{:.4},{:.4},{}",
                names[i],
                names[j],
                PAPER_TABLE7[i][j] / 100.0,
                s,
                ratio(s, Some(PAPER_TABLE7[i][j] / 100.0))
            );
        }
    }
    (sig, csv7)
}

/// Table 7 as Markdown: ours and the paper's significance degrees.
fn table7_markdown(names: &[String], sig: &[Vec<f64>]) -> String {
    let mut md = String::new();
    let _ = write!(
        md,
        "\n**Table 7**: significance degree of \"mean of row < mean of column\" by eq. 41 and \
         the normal distribution, rows and columns in the paper's rank order. Each cell: \
         **ours % / paper %**; ours below 50 % means the paper's order is reversed here.\n\n| |"
    );
    for n in names {
        let _ = write!(md, " {n} |");
    }
    md.push_str("\n|---|");
    for _ in names {
        md.push_str("---|");
    }
    md.push('\n');
    for i in 0..names.len() {
        let _ = write!(md, "| **{}** |", names[i]);
        for j in 0..names.len() {
            if j > i {
                let _ = write!(
                    md,
                    " {:.1} / {:.1} |",
                    100.0 * sig[i][j],
                    PAPER_TABLE7[i][j]
                );
            } else {
                md.push_str(" |");
            }
        }
        md.push('\n');
    }
    md
}

/// Our reading of eq. 41 applied to the paper's own Tables 3 and 6 (n = 20): the largest
/// difference to its Table 7, in percentage points.
fn eq41_on_the_papers_numbers() -> f64 {
    let mut dev = 0.0f64;
    for (i, (b1, e1)) in PAPER_RANKING.iter().enumerate() {
        for (j, (b2, e2)) in PAPER_RANKING.iter().enumerate().skip(i + 1) {
            let m = |b: &u8, e: &u8| PAPER_TABLE3[usize::from(*b) - 1][usize::from(*e) - 1];
            let sd = |b: &u8, e: &u8| paper6(*b, *e).unwrap_or(f64::NAN);
            let s = significance(m(b1, e1), sd(b1, e1), 20, m(b2, e2), sd(b2, e2), 20);
            dev = dev.max((100.0 * s - PAPER_TABLE7[i][j]).abs());
        }
    }
    dev
}

/// D11: the paper's nine versions with each `limit_of_iterations` of the settings.
pub fn run_limit_sweep(p: &Params, tick: Ticker<'_>) -> Vec<Grid> {
    let versions = paper9();
    p.settings
        .limit_sweep
        .iter()
        .map(|&l| {
            let mut c = table3_constants(p);
            c.strategy.limit_of_iterations = l;
            run_grid(p, &versions, c, tick)
        })
        .collect()
}

/// The limit sweep as a report.
pub fn limits_report(grids: &[Grid]) -> Report {
    let mut csv = String::from(
        "limit_of_iterations,baseline,eligibility,runs,mean_steps,std_steps,mean_reinits,failures,paper_mean_steps\n",
    );
    let mut md = String::from(
        "`limit_of_iterations` (phase alternations before both networks are reinitialised) is \
         not given by the paper (D11). Mean steps (and mean reinitialisations) of the paper's \
         nine most promising versions for each value, same seeds:\n\n| version | paper |",
    );
    for g in grids {
        let _ = write!(md, " limit {} |", g.limit_of_iterations);
    }
    md.push_str("\n|---|---|");
    for _ in grids {
        md.push_str("---|");
    }
    md.push('\n');
    let mut json = Vec::new();
    for (b, e) in PAPER_RANKING {
        let _ = write!(
            md,
            "| {b},{e} | {} |",
            PAPER_TABLE3[usize::from(b) - 1][usize::from(e) - 1]
        );
        for g in grids {
            if let Some(c) = g.cell(b, e) {
                let _ = write!(
                    md,
                    " {} ({:.1}) |",
                    fmt_num(c.mean_steps, 0),
                    c.mean_reinits
                );
                let _ = writeln!(
                    csv,
                    "{},{b},{e},{},{:.1},{:.1},{:.2},{},{}",
                    g.limit_of_iterations,
                    c.runs,
                    c.mean_steps,
                    c.std_steps,
                    c.mean_reinits,
                    c.failures,
                    c.paper_mean_steps
                );
                json.push(serde_json::json!({"limit_of_iterations": g.limit_of_iterations, "baseline": b,
                    "eligibility": e, "runs": c.runs, "mean_steps": c.mean_steps, "std_steps": c.std_steps,
                    "mean_reinits": c.mean_reinits, "failures": c.failures}));
            }
        }
        md.push('\n');
    }
    let _ = write!(md, "| **mean of the nine** | {:.0} |", {
        let v: Vec<f64> = PAPER_RANKING
            .iter()
            .map(|(b, e)| PAPER_TABLE3[usize::from(*b) - 1][usize::from(*e) - 1])
            .collect();
        mean(&v)
    });
    for g in grids {
        let v: Vec<f64> = g.cells.iter().map(|c| c.mean_steps).collect();
        let r: Vec<f64> = g.cells.iter().map(|c| c.mean_reinits).collect();
        let _ = write!(md, " {:.0} ({:.1}) |", mean(&v), mean(&r));
    }
    md.push('\n');
    Report {
        name: "limits".into(),
        json: serde_json::json!({ "cells": json }),
        markdown: md,
        files: vec![OutFile {
            name: "limits.csv".into(),
            contents: csv,
        }],
    }
}
