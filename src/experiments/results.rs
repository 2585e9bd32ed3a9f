//! docs/RESULTS.md: every experiment's section, and an account of where ours differ from the
//! paper whose numbers are read from the experiments' JSON (never typed by hand).

use super::Params;
use super::evaluate::{Metrics, ShieldCounts};
use super::stats::nan_if_null;
use super::table3::Findings;
use serde::Deserialize;
use serde::de::DeserializeOwned;
use serde_json::{Map, Value};
use std::fmt::Write;

/// What the evaluation's numbers cannot say themselves (how the general model was made and
/// chosen, why targets are missed), written by hand beside the generator so that `experiment
/// all` keeps it under the generated table.
const EVALUATE_NOTES: &str = include_str!("../../docs/evaluate-notes.md");

/// Hand-written notes kept under an experiment's generated section (measurements over many
/// seeds, choices and their reasons), so that `experiment all` rewrites the report whole
/// without losing them: (experiment, notes).
const SECTION_NOTES: &[(&str, &str)] = &[
    ("table5", include_str!("../../docs/notes/table5.md")),
    ("fig9", include_str!("../../docs/notes/fig9.md")),
    ("evaluate", EVALUATE_NOTES),
];

/// Hand-written, after the differences: where the speed targets stand (issue 12).
const SPEED_NOTES: &str = include_str!("../../docs/notes/speed.md");

fn title(name: &str) -> &'static str {
    match name {
        "table3" => "Table 3: steps to a stable qo-path (§5.1)",
        "table4" => "Table 4: reinitialisations (§5.1.3)",
        "variance" => "Tables 6 and 7: analysis of variance (Appendix B)",
        "limits" => "The effect of limit_of_iterations (D11)",
        "table5" => "Table 5: EH vs MF (§5.2.2)",
        "fig8" => "Fig. 8: the EH and MF path-finders",
        "fig6" => "Fig. 6: the first path-finder (§5.2.1)",
        "fig9" => "Fig. 9: the final path-finder (§5.2.2)",
        "noise" => "Fig. 10: noise tolerance (§5.2.3, D13)",
        "generalization" => "Figs. 11–13: generalization (§5.2.3)",
        "dynamic" => "Fig. 14: dynamic obstacles and goal (§5.2.3)",
        "evaluate" => "Beyond the paper: random workspaces vs a potential field",
        _ => "experiment",
    }
}

/// An experiment's JSON read as `T` (None when the experiment was not run).
fn section<T: DeserializeOwned>(json: &Map<String, Value>, name: &str) -> Option<T> {
    T::deserialize(json.get(name)?).ok()
}

/// What the differences read of table3's JSON.
#[derive(Deserialize)]
struct Table3 {
    cells: Vec<Table3Cell>,
    findings: Findings,
    limit_of_iterations: usize,
}

#[derive(Deserialize)]
struct Table3Cell {
    baseline: u8,
    eligibility: u8,
    runs: u64,
    #[serde(deserialize_with = "nan_if_null")]
    mean_steps: f64,
    paper_mean_steps: f64,
}

impl Table3Cell {
    fn ratio(&self) -> f64 {
        self.mean_steps / self.paper_mean_steps
    }
}

impl Table3 {
    fn cell(&self, b: u8, e: u8) -> Option<&Table3Cell> {
        self.cells
            .iter()
            .find(|c| c.baseline == b && c.eligibility == e)
    }
}

/// What the differences read of a cell of the limits' JSON.
#[derive(Deserialize)]
struct LimitCell {
    limit_of_iterations: u64,
    #[serde(deserialize_with = "nan_if_null")]
    mean_steps: f64,
    #[serde(deserialize_with = "nan_if_null")]
    mean_reinits: f64,
}

#[derive(Deserialize)]
struct Limits {
    cells: Vec<LimitCell>,
}

/// What the differences read of fig6's JSON.
#[derive(Deserialize)]
struct Fig6 {
    runs: usize,
    #[serde(deserialize_with = "nan_if_null")]
    median_steps: f64,
    quartile_steps: [Option<f64>; 2],
    #[serde(deserialize_with = "nan_if_null")]
    within_2x_share: f64,
    #[serde(deserialize_with = "nan_if_null")]
    mean_steps: f64,
    unobstructed_starts: usize,
}

/// What the differences read of fig9's JSON.
#[derive(Deserialize)]
struct Fig9 {
    #[serde(deserialize_with = "nan_if_null")]
    mean_steps: f64,
    starts: Vec<Fig9Start>,
}

#[derive(Deserialize)]
struct Fig9Start {
    start: [f64; 2],
    obstructed: bool,
    outcome: String,
    #[serde(deserialize_with = "nan_if_null")]
    length_ratio: f64,
    qo: bool,
}

/// What the differences read of table5's JSON: EH, then MF.
#[derive(Deserialize)]
struct Table5 {
    principles: [Principle; 2],
    mf_wins: usize,
}

#[derive(Deserialize)]
struct Principle {
    #[serde(deserialize_with = "nan_if_null")]
    mean_steps: f64,
    runs: usize,
    #[serde(deserialize_with = "nan_if_null")]
    pair_qo_rate: f64,
}

/// What the differences read of evaluate's JSON.
#[derive(Deserialize)]
struct Evaluate {
    episodes: usize,
    path_finder: Metrics,
    path_finder_subgoals: Metrics,
    potential_field: Metrics,
    dwa: Metrics,
    path_finder_shield: Metrics,
    path_finder_shield_counts: ShieldCounts,
}

/// Table 3's magnitudes beside the paper's, and the likely cause of the largest gap.
fn table3_magnitudes(t: &Table3) -> String {
    let fd = &t.findings;
    let r45 = t.cell(4, 5).map_or(f64::NAN, Table3Cell::ratio);
    let mut ratios: Vec<f64> = t.cells.iter().map(Table3Cell::ratio).collect();
    ratios.sort_by(f64::total_cmp);
    let med = ratios.get(ratios.len() / 2).copied().unwrap_or(f64::NAN);
    let col3: Vec<f64> = [1, 2, 3, 4, 5]
        .iter()
        .filter_map(|b| t.cell(*b, 3).map(Table3Cell::ratio))
        .collect();
    let col3m = col3.iter().sum::<f64>() / col3.len().max(1) as f64;
    format!(
        "- **Table 3, magnitudes.** Across the 25 cells the median ratio ours ÷ paper is {med:.2}; \
         for the paper's best version 4,5 it is {r45:.2}. Our best version is {} (the paper's: 4,5) \
         and the discrepancy-based eligibilities beat the intensity-based ones by a factor \
         {:.2} in mean steps (the paper's Table 3: {:.2}). The largest disagreement is \
         eligibility 3 (eq. 21, s_i − f(μ_i)), which needs on average {col3m:.1}× the paper's \
         steps in its column. A likely cause: with β = 0.4, s_i − f(μ_i) ≈ (β/2)(a_i − μ_i), \
         about 0.2·σ times a standard normal, while rules 4 and 5 scale (a_i − μ_i) up by 1/σ \
         and 1/σ²; once σ is small, rule 3 barely moves the weights. Beyond that, the paper \
         gives no value for what D8 fixes (σ_min, ĥ(0)), for the critic's initial weights \
         (D10), or for `limit_of_iterations` and `max_stochastic_paths` (D11), and each moves \
         these counts. Every run reached a stable qo-path: {} failures out of {} runs.",
        fd.best_version,
        fd.discrepancy_over_intensity,
        super::table3::paper_findings().discrepancy_over_intensity,
        fd.total_failures,
        t.cells.iter().map(|c| c.runs).sum::<u64>()
    )
}

/// Table 3's orderings of the baselines beside the paper's.
fn table3_baselines(fd: &Findings) -> String {
    format!(
        "- **Short- and long-term baselines** (rows 2–3) need {:.2}× the steps of predicted \
         comparison (row 4) here, the paper {:.2}×; Hebbian beats its trace in {} of 5 rows \
         (the paper: 5); the best baseline row is {} (the paper: 4).",
        fd.short_long_over_predicted,
        super::table3::paper_findings().short_long_over_predicted,
        fd.hebbian_beats_trace_rows,
        fd.best_baseline
    )
}

/// The limit sweep (D11): mean steps and reinitialisations by limit, over the nine
/// versions; `table3_limit` is the limit Table 3 used.
fn limits_difference(l: &Limits, table3_limit: Option<usize>) -> String {
    // (limit, steps summed, reinitialisations summed, cells), in the order first met.
    let mut by: Vec<(u64, f64, f64, f64)> = Vec::new();
    for c in &l.cells {
        let (lim, st, re) = (c.limit_of_iterations, c.mean_steps, c.mean_reinits);
        match by.iter_mut().find(|x| x.0 == lim) {
            Some(x) => {
                x.1 += st;
                x.2 += re;
                x.3 += 1.0;
            }
            None => by.push((lim, st, re, 1.0)),
        }
    }
    let parts: Vec<String> = by
        .iter()
        .map(|(lim, st, re, n)| {
            format!(
                "limit {lim}: {:.0} steps, {:.1} reinitialisations",
                st / n,
                re / n
            )
        })
        .collect();
    let best = by
        .iter()
        .min_by(|a, b| (a.1 / a.3).total_cmp(&(b.1 / b.3)))
        .map_or(0, |x| x.0);
    let paper_nine: Vec<f64> = super::table3::PAPER_RANKING
        .iter()
        .map(|(b, e)| super::table3::PAPER_TABLE3[usize::from(*b) - 1][usize::from(*e) - 1])
        .collect();
    format!(
        "- **limit_of_iterations** (D11) is not in the paper; Table 3 uses {}. Mean steps over the \
         paper's nine best versions: {} (the paper's mean of the nine: {:.0}); the fewest \
         steps come with limit {best}. A small limit restarts from scratch sooner; a large \
         one keeps alternating phases around a poor weight state (§4.2).",
        table3_limit.map_or("the configured value".to_string(), |l| l.to_string()),
        parts.join("; "),
        super::stats::mean(&paper_nine)
    )
}

/// Fig. 6's cost over many runs beside the paper's one run.
fn fig6_difference(x: &Fig6) -> String {
    format!(
        "- **Fig. 6's cost**: the paper reports one run (515 steps); ours over {} runs: \
         median {:.0} ({:.1}× the paper's), quartiles {:.0} – {:.0}, {:.0} % of the runs within \
         2× of 515, mean {:.0} (a few runs need many reinitialisations and dominate it). The \
         paper does not list its training starts (SPEC §2): ours are {} unobstructed starts \
         spread over the room, each of which must give a path within 1.05 of the straight line.",
        x.runs,
        x.median_steps,
        x.median_steps / 515.0,
        x.quartile_steps[0].unwrap_or(f64::NAN),
        x.quartile_steps[1].unwrap_or(f64::NAN),
        100.0 * x.within_2x_share,
        x.mean_steps,
        x.unobstructed_starts
    )
}

/// A training start without a qo-path: where, what kind, how its path ended and its length.
fn fig9_miss(v: &Fig9Start) -> String {
    // `{:?}` writes a coordinate as the JSON does (5.0, not 5).
    format!(
        "({:?}, {:?}) {}, {}, {:.3}·d",
        v.start[0],
        v.start[1],
        if v.obstructed {
            "obstructed"
        } else {
            "unobstructed"
        },
        v.outcome,
        v.length_ratio
    )
}

/// The Fig. 9 item of the differences: the cost, and which starts lack a qo-path and why.
fn fig9_difference(x: &Fig9) -> String {
    let r = x.mean_steps / 77315.0;
    let qo = x.starts.iter().filter(|v| v.qo).count();
    let goal = x.starts.iter().filter(|v| v.outcome == "goal").count();
    let misses: Vec<String> = x.starts.iter().filter(|v| !v.qo).map(fig9_miss).collect();
    format!(
        "- **Fig. 9's cost**: {:.0} steps, {r:.1}× the paper's 77,315; the final path-finder \
         reaches the goal from {goal} and gives qo-paths from {qo} of our {} training starts \
         (the paper: \"almost all\", failing where \"an obstacle lies in between the goal and \
         the current robot configuration and is very close to the latter\": (1, 5) and (5, 1), \
         whose straight line runs through the obstacle at (3, 6) / (6, 3) 1.5 units ahead, are \
         that case for us). Without a qo-path: {}. The paper gives neither its training \
         starts nor the incremental strategy's budgets; ours (constants.yaml's `incremental`, \
         README's \"How the paper is read\") are our readings: hidden units fed by the \
         repulsion signals only, recovery that stops when it stalls, a reinitialisation to the \
         start's weights with a fresh learning state, one step budget per new start, a second \
         pass, the obstructed starts nearest the goal first.",
        x.mean_steps,
        x.starts.len(),
        if misses.is_empty() {
            "none".to_string()
        } else {
            misses.join("; ")
        }
    )
}

/// Table 5: EH against MF, and whether ours keep the paper's order.
fn table5_difference(x: &Table5) -> String {
    let [eh, mf] = &x.principles;
    let runs = eh.runs;
    format!(
        "- **Table 5**: EH {:.0} and MF {:.0} steps (the paper: 3,487 and 3,307); MF \
         needed fewer steps than EH in {} of {runs} paired runs ({}); at the end \
         {:.0} % (EH) and {:.0} % (MF) of the pair's starts have a qo-path. We count every \
         step of the hidden-layer phase, including the recovery of the unobstructed starts, \
         within constants.yaml's `incremental` budgets; the paper's pair of starts and \
         budgets are not given (ours are in config/experiments.yaml).",
        eh.mean_steps,
        mf.mean_steps,
        x.mf_wins,
        if 2 * x.mf_wins > runs {
            "the paper's order"
        } else {
            "not the paper's order"
        },
        100.0 * eh.pair_qo_rate,
        100.0 * mf.pair_qo_rate
    )
}

/// The evaluation beyond the paper: the path-finder against the baselines, and through the
/// node's shield.
fn evaluate_difference(x: &Evaluate) -> String {
    format!(
        "- **Beyond the paper**: on held-out random workspaces the path-finder reaches the \
         goal in {:.0} % of the episodes reactive alone (SPL {:.2}) and {:.0} % with the \
         planner's subgoals; the potential field in {:.0} % (SPL {:.2}), the sampling \
         (DWA-kind) controller in {:.0} %. Both baselines were tuned on the training \
         workspaces. Through the node's safety shield (not the path-finder's own numbers) \
         it reaches the goal in {:.0} % reactive alone with {:.0} % collisions, {:.0} % of \
         the episodes ending held.",
        100.0 * x.path_finder.success,
        x.path_finder.spl,
        100.0 * x.path_finder_subgoals.success,
        100.0 * x.potential_field.success,
        x.potential_field.spl,
        100.0 * x.dwa.success,
        100.0 * x.path_finder_shield.success,
        100.0 * x.path_finder_shield.collision,
        100.0 * x.path_finder_shield_counts.held as f64 / x.episodes as f64,
    )
}

/// The account of differences, from the reports' JSON: one item per experiment that was run
/// (two for Table 3).
fn differences(json: &Map<String, Value>) -> String {
    let table3: Option<Table3> = section(json, "table3");
    let items = [
        table3.as_ref().map(table3_magnitudes),
        table3.as_ref().map(|t| table3_baselines(&t.findings)),
        section(json, "limits")
            .map(|l| limits_difference(&l, table3.as_ref().map(|t| t.limit_of_iterations))),
        section(json, "fig6").map(|x| fig6_difference(&x)),
        section(json, "fig9").map(|x| fig9_difference(&x)),
        section(json, "table5").map(|x| table5_difference(&x)),
        section(json, "evaluate").map(|x| evaluate_difference(&x)),
    ];
    items.into_iter().flatten().map(|i| i + "\n").collect()
}

/// The whole report. `sections` holds (name, runs, Markdown) in order.
pub fn results_markdown(
    command: &str,
    p: &Params,
    sections: &[(String, usize, String)],
    json: &Map<String, Value>,
) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# Reproducing Millán & Torras (1992)\n\n\
         Everything below is generated by\n\n```sh\n{command}\n```\n\n\
         (seed {}; the paper's constants from config/constants.yaml; the experiments' own \
         settings from config/experiments.yaml; the trained path-finder of Figs. 9–14 is \
         config/models/paper.yaml, that of the evaluation config/models/general.yaml). Do not edit by hand: rerun the command. \
         Each section's Markdown, CSV, SVG and JSON are in the output directory too. The same \
         seed gives the same numbers on any number of threads.\n\n## Contents\n",
        p.seed
    );
    for (name, runs, _) in sections {
        let t = title(name);
        let anchor: String = t
            .to_lowercase()
            .chars()
            .filter(|c| c.is_alphanumeric() || *c == ' ' || *c == '-' || *c == '_')
            .map(|c| if c == ' ' { '-' } else { c })
            .collect();
        let _ = writeln!(s, "- [{t}](#{anchor}) — `{name}`, runs: {runs}");
    }
    s.push_str("- [Where ours differ from the paper, and why](#where-ours-differ-from-the-paper-and-why)\n\n");
    for (name, runs, md) in sections {
        let _ = writeln!(
            s,
            "## {}\n\n`reflex-nav experiment {name} --runs {runs} --seed {}`\n\n{}\n",
            title(name),
            p.seed,
            md.trim_end()
        );
        for (_, notes) in SECTION_NOTES.iter().filter(|(n, _)| n == name) {
            let _ = writeln!(s, "{}\n", notes.trim_end());
        }
    }
    s.push_str("## Where ours differ from the paper, and why\n\n");
    s.push_str(&differences(json));
    s.push_str(
        "\nReadings of the paper that these numbers rest on are SPEC.md §2, D1–D14; \
         everything the paper leaves open is a key in config/constants.yaml or \
         config/experiments.yaml.\n",
    );
    let _ = write!(s, "\n{}\n", SPEED_NOTES.trim_end());
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    /// The committed reports' JSON gives every item of the differences (none dropped for a
    /// key its reader no longer finds), and the committed report holds them as written here.
    #[test]
    fn differences_read_every_experiment_and_match_the_committed_report() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs");
        let mut json = Map::new();
        for name in ["table3", "limits", "fig6", "fig9", "table5", "evaluate"] {
            let path = root.join("results").join(format!("{name}.json"));
            let text = std::fs::read_to_string(&path).expect("committed JSON");
            let v: Value = serde_json::from_str(&text).expect("valid JSON");
            json.insert(name.into(), v);
        }
        let d = differences(&json);
        assert_eq!(d.lines().count(), 7, "{d}");
        let report = std::fs::read_to_string(root.join("RESULTS.md")).expect("RESULTS.md");
        assert!(report.contains(&d), "RESULTS.md's differences differ:\n{d}");
    }
}
