//! docs/RESULTS.md: every experiment's section, and an account of where ours differ from the
//! paper whose numbers are read from the experiments' JSON (never typed by hand).

use super::Params;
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

fn f(v: &Value, path: &[&str]) -> f64 {
    let mut x = v;
    for k in path {
        x = match x.get(*k) {
            Some(y) => y,
            None => return f64::NAN,
        };
    }
    x.as_f64().unwrap_or(f64::NAN)
}

fn cell(cells: &Value, b: u64, e: u64) -> Option<&Value> {
    cells.as_array()?.iter().find(|c| {
        c.get("baseline").and_then(Value::as_u64) == Some(b)
            && c.get("eligibility").and_then(Value::as_u64) == Some(e)
    })
}

/// The Fig. 9 item of the differences: the cost, and which starts lack a qo-path and why.
fn fig9_difference(x: &Value) -> String {
    let r = f(x, &["mean_steps"]) / 77315.0;
    let starts = x["starts"].as_array().cloned().unwrap_or_default();
    let qo = starts.iter().filter(|v| v["qo"] == true).count();
    let goal = starts.iter().filter(|v| v["outcome"] == "goal").count();
    let misses: Vec<String> = starts
        .iter()
        .filter(|v| v["qo"] != true)
        .map(|v| {
            format!(
                "({}, {}) {}, {}, {:.3}·d",
                v["start"][0],
                v["start"][1],
                if v["obstructed"] == true {
                    "obstructed"
                } else {
                    "unobstructed"
                },
                v["outcome"].as_str().unwrap_or("?"),
                f(v, &["length_ratio"])
            )
        })
        .collect();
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
        f(x, &["mean_steps"]),
        starts.len(),
        if misses.is_empty() {
            "none".to_string()
        } else {
            misses.join("; ")
        }
    )
}

/// The account of differences, from the reports' JSON.
fn differences(json: &Map<String, Value>) -> String {
    let mut s = String::new();
    if let Some(t3) = json.get("table3") {
        let fd = &t3["findings"];
        let cells = &t3["cells"];
        let best = cell(cells, 4, 5);
        let r45 = best.map_or(f64::NAN, |c| {
            f(c, &["mean_steps"]) / f(c, &["paper_mean_steps"])
        });
        let mut ratios: Vec<f64> = cells
            .as_array()
            .map(|a| {
                a.iter()
                    .map(|c| f(c, &["mean_steps"]) / f(c, &["paper_mean_steps"]))
                    .collect()
            })
            .unwrap_or_default();
        ratios.sort_by(f64::total_cmp);
        let med = ratios.get(ratios.len() / 2).copied().unwrap_or(f64::NAN);
        let col3: Vec<f64> = [1u64, 2, 3, 4, 5]
            .iter()
            .filter_map(|b| {
                cell(cells, *b, 3).map(|c| f(c, &["mean_steps"]) / f(c, &["paper_mean_steps"]))
            })
            .collect();
        let col3m = col3.iter().sum::<f64>() / col3.len().max(1) as f64;
        let _ = writeln!(
            s,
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
            fd["best_version"].as_str().unwrap_or("?"),
            f(fd, &["discrepancy_over_intensity"]),
            super::table3::paper_findings().discrepancy_over_intensity,
            f(fd, &["total_failures"]),
            cells.as_array().map_or(0, |a| a
                .iter()
                .map(|c| c["runs"].as_u64().unwrap_or(0))
                .sum::<u64>())
        );
        let _ = writeln!(
            s,
            "- **Short- and long-term baselines** (rows 2–3) need {:.2}× the steps of predicted \
             comparison (row 4) here, the paper {:.2}×; Hebbian beats its trace in {} of 5 rows \
             (the paper: 5); the best baseline row is {} (the paper: 4).",
            f(fd, &["short_long_over_predicted"]),
            super::table3::paper_findings().short_long_over_predicted,
            f(fd, &["hebbian_beats_trace_rows"]),
            f(fd, &["best_baseline"])
        );
    }
    if let Some(l) = json.get("limits").and_then(|l| l["cells"].as_array()) {
        let mut by: Vec<(u64, f64, f64, f64)> = Vec::new();
        for c in l {
            let lim = c["limit_of_iterations"].as_u64().unwrap_or(0);
            let (st, re) = (f(c, &["mean_steps"]), f(c, &["mean_reinits"]));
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
        let _ = writeln!(
            s,
            "- **limit_of_iterations** (D11) is not in the paper; Table 3 uses {}. Mean steps over the \
             paper's nine best versions: {} (the paper's mean of the nine: {:.0}); the fewest \
             steps come with limit {best}. A small limit restarts from scratch sooner; a large \
             one keeps alternating phases around a poor weight state (§4.2).",
            json.get("table3")
                .and_then(|t| t["limit_of_iterations"].as_u64())
                .map_or("the configured value".to_string(), |l| l.to_string()),
            parts.join("; "),
            {
                let v: Vec<f64> = super::table3::PAPER_RANKING
                    .iter()
                    .map(|(b, e)| {
                        super::table3::PAPER_TABLE3[usize::from(*b) - 1][usize::from(*e) - 1]
                    })
                    .collect();
                super::stats::mean(&v)
            }
        );
    }
    if let Some(x) = json.get("fig6") {
        let _ = writeln!(
            s,
            "- **Fig. 6's cost**: the paper reports one run (515 steps); ours over {:.0} runs: \
             median {:.0} ({:.1}× the paper's), quartiles {:.0} – {:.0}, {:.0} % of the runs within \
             2× of 515, mean {:.0} (a few runs need many reinitialisations and dominate it). The \
             paper does not list its training starts (SPEC §2): ours are {} unobstructed starts \
             spread over the room, each of which must give a path within 1.05 of the straight line.",
            f(x, &["runs"]),
            f(x, &["median_steps"]),
            f(x, &["median_steps"]) / 515.0,
            x["quartile_steps"][0].as_f64().unwrap_or(f64::NAN),
            x["quartile_steps"][1].as_f64().unwrap_or(f64::NAN),
            100.0 * f(x, &["within_2x_share"]),
            f(x, &["mean_steps"]),
            f(x, &["unobstructed_starts"])
        );
    }
    if let Some(x) = json.get("fig9") {
        let _ = writeln!(s, "{}", fig9_difference(x));
    }
    if let Some(x) = json.get("table5") {
        let p = &x["principles"];
        let eh = f(&p[0], &["mean_steps"]);
        let mf = f(&p[1], &["mean_steps"]);
        let runs = f(&p[0], &["runs"]);
        let _ = writeln!(
            s,
            "- **Table 5**: EH {eh:.0} and MF {mf:.0} steps (the paper: 3,487 and 3,307); MF \
             needed fewer steps than EH in {} of {runs} paired runs ({}); at the end \
             {:.0} % (EH) and {:.0} % (MF) of the pair's starts have a qo-path. We count every \
             step of the hidden-layer phase, including the recovery of the unobstructed starts, \
             within constants.yaml's `incremental` budgets; the paper's pair of starts and \
             budgets are not given (ours are in config/experiments.yaml).",
            f(x, &["mf_wins"]),
            if 2.0 * f(x, &["mf_wins"]) > runs {
                "the paper's order"
            } else {
                "not the paper's order"
            },
            100.0 * f(&p[0], &["pair_qo_rate"]),
            100.0 * f(&p[1], &["pair_qo_rate"])
        );
    }
    if let Some(x) = json.get("evaluate") {
        let _ = writeln!(
            s,
            "- **Beyond the paper**: on held-out random workspaces the path-finder reaches the \
             goal in {:.0} % of the episodes reactive alone (SPL {:.2}) and {:.0} % with the \
             planner's subgoals; the potential field in {:.0} % (SPL {:.2}), the sampling \
             (DWA-kind) controller in {:.0} %. Both baselines were tuned on the training \
             workspaces. Through the node's safety shield (not the path-finder's own numbers) \
             it reaches the goal in {:.0} % reactive alone with {:.0} % collisions, {:.0} % of \
             the episodes ending held.",
            100.0 * f(x, &["path_finder", "success"]),
            f(x, &["path_finder", "spl"]),
            100.0 * f(x, &["path_finder_subgoals", "success"]),
            100.0 * f(x, &["potential_field", "success"]),
            f(x, &["potential_field", "spl"]),
            100.0 * f(x, &["dwa", "success"]),
            100.0 * f(x, &["path_finder_shield", "success"]),
            100.0 * f(x, &["path_finder_shield", "collision"]),
            100.0 * f(x, &["path_finder_shield_counts", "held"]) / f(x, &["episodes"]),
        );
    }
    s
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
