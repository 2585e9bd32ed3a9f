//! What the step generator's own function class can do on random workspaces, found by a
//! cross-entropy search over its weights (not the paper's learning: a diagnostic bound for
//! issue 9, Part 2). Searched on workspace seeds 3000000.. (`experiment evaluate`'s
//! generator, neither trained on by the curriculum nor evaluated), reported on validation
//! seeds 500000–500399; the evaluation's seeds (1000000–1000199) are never drawn.
//!
//! ```sh
//! cargo run --release --example policy_bound -- config/models/general.yaml direct 400 60
//! cargo run --release --example policy_bound -- config/models/general.yaml hidden 400 60
//! ```
//!
//! `direct`: the 12 input→output weights (two-layer network, hidden layer removed);
//! `hidden`: those and the hidden layer's (repulsion-fed, as in the model). Arguments: the
//! model whose constants and layout are used, the mode, the search episodes, the iterations,
//! the cost of a collision in the objective (mean SPL − cost × collision share; default 2),
//! the search's own seed (default 7), and `fresh` to start from zero weights instead of the
//! model's.

use rand::RngExt;
use rand_distr::StandardNormal;
use rayon::prelude::*;
use reflex_nav::experiments::evaluate::spec_in;
use reflex_nav::experiments::settings::Settings;
use reflex_nav::pathfinder::network::StepGenerator;
use reflex_nav::pathfinder::paths::{Outcome, run_path};
use reflex_nav::rng::seeded;
use reflex_nav::training::model::Model;
use reflex_nav::world::geometry::Room;
use reflex_nav::world::random_workspace::{RandomWorkspace, for_seed};
use std::path::Path;

fn params(g: &StepGenerator) -> Vec<f64> {
    g.weights().collect()
}

fn set_params(g: &mut StepGenerator, p: &[f64]) {
    let mut it = p.iter().copied();
    for row in g.direct.iter_mut() {
        for w in row.iter_mut() {
            *w = it.next().unwrap_or(0.0);
        }
    }
    if let Some(h) = g.hidden.as_mut() {
        let mask = h.inputs.mask();
        for row in h.input.iter_mut() {
            for (w, m) in row.iter_mut().zip(mask) {
                *w = it.next().unwrap_or(0.0) * m;
            }
        }
        for row in h.output.iter_mut() {
            for w in row.iter_mut() {
                *w = it.next().unwrap_or(0.0);
            }
        }
    }
}

/// (success, collisions, mean SPL) over the workspaces' first starts.
fn evaluate(model: &Model, g: &StepGenerator, wss: &[RandomWorkspace]) -> (f64, f64, f64) {
    let mut m = model.clone();
    m.generator = g.clone();
    let agent = m.to_agent();
    let max = agent.constants.strategy.max_path_steps;
    let per: Vec<(u8, u8, f64)> = wss
        .par_iter()
        .map(|w| {
            let ws = &w.workspace;
            let r = run_path(&agent, ws, ws.training_starts[0], max);
            let goal = r.outcome == Outcome::Goal;
            let spl = if goal {
                w.shortest[0] / r.length.max(w.shortest[0])
            } else {
                0.0
            };
            (
                u8::from(goal),
                u8::from(r.outcome == Outcome::Collision),
                spl,
            )
        })
        .collect();
    let n = wss.len() as f64;
    (
        per.iter().map(|p| p.0 as f64).sum::<f64>() / n,
        per.iter().map(|p| p.1 as f64).sum::<f64>() / n,
        per.iter().map(|p| p.2).sum::<f64>() / n,
    )
}

/// Mean SPL − `cost` × collision share: `cost` trades success for fewer collisions.
fn objective(s: (f64, f64, f64), cost: f64) -> f64 {
    s.2 - cost * s.1
}

fn main() -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().collect();
    let model = Model::load(Path::new(
        args.get(1).map_or("config/models/general.yaml", |s| s),
    ))?;
    let mode = args.get(2).map_or("direct", |s| s);
    let n: u64 = args.get(3).map_or(Ok(400), |s| s.parse())?;
    let iters: usize = args.get(4).map_or(Ok(60), |s| s.parse())?;
    let cost: f64 = args.get(5).map_or(Ok(2.0), |s| s.parse())?;
    let search_seed: u64 = args.get(6).map_or(Ok(7), |s| s.parse())?;
    let spec = spec_in(&Settings::default_file().evaluate, Room::PAPER);
    let search: Vec<RandomWorkspace> = (3_000_000..3_000_000 + n)
        .map(|s| for_seed(&spec, s))
        .collect();
    let validation: Vec<RandomWorkspace> = (500_000..500_400).map(|s| for_seed(&spec, s)).collect();
    let mut g = model.generator.clone();
    if mode == "direct" {
        g.hidden = None;
    }
    let shipped = evaluate(&model, &model.generator, &validation);
    println!(
        "shipped model on validation: success {:.4}, collisions {:.4}, SPL {:.4}",
        shipped.0, shipped.1, shipped.2
    );
    // From the model's weights (sd 0.5), or with `fresh` from zero weights (sd 2): a
    // search not started near what the AS rule learnt.
    let fresh = args.get(7).is_some_and(|a| a == "fresh");
    let mut mean = params(&g);
    let dim = mean.len();
    if fresh {
        mean = vec![0.0; dim];
    }
    let mut sd = vec![if fresh { 2.0 } else { 0.5 }; dim];
    let mut rng = seeded(search_seed);
    let pop = 48;
    let elite = 8;
    let mut best = (f64::NEG_INFINITY, mean.clone());
    for it in 0..iters {
        let cands: Vec<Vec<f64>> = (0..pop)
            .map(|_| {
                (0..dim)
                    .map(|k| mean[k] + sd[k] * rng.sample::<f64, _>(StandardNormal))
                    .collect()
            })
            .collect();
        let mut scored: Vec<(f64, Vec<f64>)> = cands
            .into_iter()
            .map(|p| {
                let mut gg = g.clone();
                set_params(&mut gg, &p);
                (objective(evaluate(&model, &gg, &search), cost), p)
            })
            .collect();
        scored.sort_by(|a, b| b.0.total_cmp(&a.0));
        if scored[0].0 > best.0 {
            best = scored[0].clone();
        }
        for k in 0..dim {
            let m = scored[..elite].iter().map(|s| s.1[k]).sum::<f64>() / elite as f64;
            let v = scored[..elite]
                .iter()
                .map(|s| (s.1[k] - m).powi(2))
                .sum::<f64>()
                / elite as f64;
            mean[k] = m;
            sd[k] = v.sqrt().max(0.02);
        }
        if it % 5 == 4 || it + 1 == iters {
            let mut gg = g.clone();
            set_params(&mut gg, &best.1);
            let s = evaluate(&model, &gg, &search);
            let v = evaluate(&model, &gg, &validation);
            println!(
                "iter {:>3}: search success {:.4} coll {:.4} SPL {:.4} | validation success {:.4} coll {:.4} SPL {:.4}",
                it + 1,
                s.0,
                s.1,
                s.2,
                v.0,
                v.1,
                v.2
            );
        }
    }
    let mut m = model.clone();
    set_params(&mut g, &best.1);
    m.generator = g;
    m.training.command = format!(
        "cargo run --release --example policy_bound -- {}",
        args[1..].join(" ")
    );
    let out = format!("target/policy_bound_{mode}_{cost}_{search_seed}.yaml");
    m.save(Path::new(&out))?;
    println!("best weights written to {out} (a diagnostic, not a product model)");
    Ok(())
}
